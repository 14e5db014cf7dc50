"""Simulation: a backend protocol, the pybullet backend, and the episode loop."""

from luxogp.sim.backend import State, World, make_world
from luxogp.sim.episode import case_time, simulate

__all__ = ["State", "World", "case_time", "make_world", "simulate"]
