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

import contextlib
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
    """One fitness case: turns raw world states into sensors and running statistics.

    The per-step work lives in :meth:`kernel`, a generator whose statistics are
    fast local variables: the episode loop sends it each state
    ``(t, q, base_pos, base_vel, base_up_z, floor_force, fall_contact)`` and gets
    the sensor tuple back; sending ``None`` ends the case.
    """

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
        self.neutral_deg = [float(q) * DEG for q in ch.neutral]
        self.weight = ch.total_mass * 9.81
        self.min_up = math.cos(ch.max_tilt)
        self.time_to_goal: float | None = None
        self.after_goal_path = 0.0
        self.fell = False
        self.failed = False
        self.final_q: tuple[float, ...] | None = None
        self.final_pos: tuple[float, float, float] | None = None
        self.sensors: tuple[float, ...] = ()
        self._kernel = None

    def kernel(self):
        """The per-step generator (see the class docstring)."""
        gx, gy, tol, weight, min_up = self.gx, self.gy, self.tolerance, self.weight, self.min_up
        neutral_deg = self.neutral_deg
        sqrt = math.sqrt
        t_goal = None
        path = 0.0
        fell = False
        lx = ly = lz = 0.0
        q = pos = None
        raw = yield
        while raw is not None:
            t, q, pos, (vx, vy, vz), up_z, force, fall = raw
            x, y, z = pos
            if not (abs(vx) + abs(vy) + abs(vz) < MAX_SPEED and x - x == 0.0):
                self.failed = True
                break
            px, py = x - gx, y - gy
            dist = sqrt(px * px + py * py)
            if t_goal is None:
                if dist <= tol:
                    t_goal = t
            else:
                path += sqrt((x - lx) ** 2 + (y - ly) ** 2 + (z - lz) ** 2)
            if fall or up_z < min_up:
                fell = True
            lx, ly, lz = x, y, z
            raw = yield (t, *[a * DEG - n for a, n in zip(q, neutral_deg)], force / weight,
                         px * CM, py * CM, z * CM, vx * CM, vy * CM, vz * CM,
                         0.0 if t_goal is None else 1.0, dist * CM)
        self.time_to_goal, self.after_goal_path, self.fell = t_goal, path, fell
        self.final_q, self.final_pos = q, pos

    def start(self):
        """A primed kernel; its ``send`` is what the episode loop calls every step."""
        self._kernel = self.kernel()
        next(self._kernel)
        return self._kernel

    def observe(self, s: State, t: float) -> bool:
        """Feed one state (convenient outside the hot loop); False once the case has failed."""
        if self._kernel is None:
            self.start()
        try:
            self.sensors = self._kernel.send((t, s.q, s.base_pos, s.base_vel, s.base_up_z, s.floor_force,
                                              s.fall_contact))
        except StopIteration:
            return False
        return True

    def finish(self) -> None:
        """End the case: the kernel hands its statistics to the episode."""
        if self._kernel is not None:
            with contextlib.suppress(StopIteration):
                self._kernel.send(None)
            self._kernel = None

    def fail(self) -> None:
        self.failed = True

    def result(self, character: Character) -> np.ndarray:
        """The case's raw terms, in :data:`luxogp.fitness.CASE_COLUMNS` order."""
        self.finish()
        row = np.zeros(len(CASE_COLUMNS))
        row[COL["goal"]] = self.goal
        if self.failed or self.final_pos is None:
            row[COL["final_distance"]] = np.nan
            row[COL["time_to_goal"]] = np.nan
            row[COL["main"]] = self.penalty
            row[[COL["early"], COL["still"], COL["fall"], COL["neutral"]]] = 1.0
            row[COL["failed"]] = 1.0
            return row
        x, y, _ = self.final_pos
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
        row[COL["neutral"]] = float(np.mean(np.abs(np.asarray(self.final_q) - character.neutral) / span))
        return row
