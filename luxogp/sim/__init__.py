"""Simulation: a backend protocol, the pybullet backend, and the episode loop."""

from luxogp.sim.backend import State, World, make_world
from luxogp.sim.episode import FailedCase, simulate

__all__ = ["FailedCase", "State", "World", "make_world", "simulate"]
