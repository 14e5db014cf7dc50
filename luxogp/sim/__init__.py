"""Simulation: a backend protocol, the pybullet backend, and the episode loop."""

from luxogp.sim.backend import State, World, make_world
from luxogp.sim.episode import simulate

__all__ = ["State", "World", "make_world", "simulate"]
