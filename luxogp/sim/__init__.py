"""Simulation: the backend contract (World), the pybullet and MuJoCo backends, PD springs and case programs."""

from luxogp.sim.backend import State, World, make_world, sim_for
from luxogp.sim.episode import simulate

__all__ = ["State", "World", "make_world", "sim_for", "simulate"]
