"""The hopping task of GP-97: bring the base to rest on the X at a goal distance.

Sensors (the Table 1 terminal set), in the units the controller sees:

=========  ==================================================  ==========
t          time since the start of the case                     s
a0..an-1   actuated joint angles relative to neutral            degrees
s0         normal force of the floor on the base                body weights
px py pz   base centre minus the goal point                     cm
vx vy vz   base velocity                                        cm/s
goal_met   1 once the base has been within the hit tolerance    -
goal_dist  horizontal distance from the base centre to the goal cm
=========  ==================================================  ==========

Degrees and centimetres put the interesting values in the range of the
ephemeral constants ([-30, 30]), as the paper's choice of range suggests.
"""

from __future__ import annotations

import math

import numpy as np

from luxogp.character import Character
from luxogp.config import FitnessConfig, TaskConfig
from luxogp.fitness import CASE_COLUMNS, COL
from luxogp.sim.backend import State

DEG = 180.0 / math.pi
CM = 100.0
MAX_SPEED = 20.0  # m/s: a base faster than this means the simulation blew up


class HopTask:
    """Factory of episodes, one per fitness case (goal distance)."""

    name = "hop"

    def __init__(self, character: Character, task: TaskConfig, fitness: FitnessConfig) -> None:
        self.character = character
        self.task = task
        self.fitness = fitness
        self.terminals = ("t", *(f"a{i}" for i in range(character.n_joints)), "s0",
                          "px", "py", "pz", "vx", "vy", "vz", "goal_met", "goal_dist")

    def episode(self, goal: float) -> HopEpisode:
        return HopEpisode(self, goal)


class HopEpisode:
    """Sensor values and the running statistics of one fitness case."""

    def __init__(self, task: HopTask, goal: float) -> None:
        ch = task.character
        self.goal = goal
        self.duration = task.task.duration
        self.tolerance = task.task.hit_tolerance
        self.unit = task.fitness.distance_unit
        self.penalty = task.fitness.failure_penalty
        x0, y0, _ = ch.start_position
        self.gx = x0 + goal * math.cos(ch.start_yaw)
        self.gy = y0 + goal * math.sin(ch.start_yaw)
        self.neutral = [float(q) for q in ch.neutral]
        self.weight = ch.total_mass * 9.81
        self.min_up = math.cos(ch.max_tilt)
        self.time_to_goal: float | None = None
        self.after_goal_path = 0.0
        self.fell = False
        self.failed = False
        self.last_pos: tuple[float, float, float] = (0.0, 0.0, 0.0)
        self.state: State | None = None
        self.sensors: tuple[float, ...] = ()

    def observe(self, s: State, t: float) -> bool:
        """Update from the state at time t; False if the simulation has failed."""
        q, _, (x, y, z), (vx, vy, vz), up_z, force, fall = s
        if not (abs(vx) + abs(vy) + abs(vz) < MAX_SPEED and x - x == 0.0):
            self.failed = True
            return False
        px, py = x - self.gx, y - self.gy
        dist = math.sqrt(px * px + py * py)
        if self.time_to_goal is None:
            if dist <= self.tolerance:
                self.time_to_goal = t
        else:
            lx, ly, lz = self.last_pos
            self.after_goal_path += math.sqrt((x - lx) ** 2 + (y - ly) ** 2 + (z - lz) ** 2)
        if fall or up_z < self.min_up:
            self.fell = True
        self.last_pos = (x, y, z)
        self.state = s
        self.sensors = (
            t, *[(a - n) * DEG for a, n in zip(q, self.neutral)], force / self.weight,
            px * CM, py * CM, z * CM, vx * CM, vy * CM, vz * CM,
            0.0 if self.time_to_goal is None else 1.0, dist * CM,
        )
        return True

    def fail(self) -> None:
        self.failed = True

    def result(self, character: Character) -> np.ndarray:
        """The case's raw terms, in :data:`luxogp.fitness.CASE_COLUMNS` order."""
        row = np.zeros(len(CASE_COLUMNS))
        row[COL["goal"]] = self.goal
        if self.failed or self.state is None:
            row[COL["final_distance"]] = np.nan
            row[COL["time_to_goal"]] = np.nan
            row[COL["main"]] = self.penalty
            row[[COL["early"], COL["still"], COL["fall"], COL["neutral"]]] = 1.0
            row[COL["failed"]] = 1.0
            return row
        x, y, _ = self.state.base_pos
        final = math.hypot(x - self.gx, y - self.gy)
        met = self.time_to_goal is not None
        span = character.upper - character.lower
        row[COL["final_distance"]] = final
        row[COL["hit"]] = 1.0 if met else 0.0
        row[COL["time_to_goal"]] = self.time_to_goal if met else np.nan
        row[COL["main"]] = final / self.unit
        row[COL["early"]] = self.time_to_goal / self.duration if met else 1.0
        row[COL["still"]] = self.after_goal_path / self.unit
        row[COL["fall"]] = 1.0 if self.fell else 0.0
        row[COL["neutral"]] = float(np.mean(np.abs(np.asarray(self.state.q) - character.neutral) / span))
        return row
