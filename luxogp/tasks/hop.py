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
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict

from luxogp.character import Character
from luxogp.config import FitnessConfig, TaskConfig
from luxogp.core.exact import mean
from luxogp.core.schema import Quantity
from luxogp.sim.backend import State, grounded
from luxogp.sim.program import StepCode, compile_function, kernel_source
from luxogp.tasks.base import Episode, Task
from luxogp.tasks.case import Case
from luxogp.tasks.fitness import Layout

DEG = 180.0 / math.pi
CM = 100.0
MAX_SPEED = 20.0  # m/s: a base faster than this means the simulation blew up

#: A case's row.  Distances in metres, times in seconds, ``end_speed`` (the base's speed when the
#: case is judged) in m/s.  The style terms (GP-97 §3.5), with their default weights:
LAYOUT = Layout(
    columns=("goal", "final_distance", "hit", "time_to_goal", "main", "early", "still", "fall", "neutral",
             "failed", "end_speed"),
    terms={"early": 0.25, "still": 0.5, "fall": 1.0, "neutral": 0.25},
    lexicase=("fall", "still"),  # falling and moving on after the goal are lexicase cases of their own
)
CASE_COLUMNS = LAYOUT.columns
COL = LAYOUT.index
TERMS_HELP = {  # what ``luxogp list terms`` shows
    "early": "lateness: time to first reach the goal, over the allotment (1 if never)",
    "still": "motion after the goal was first reached, in distance units",
    "fall": "1 if a fall link touched the floor or the base tipped past max_tilt",
    "neutral": "mean distance of the final pose from neutral, per joint range",
}


class GoalParams(BaseModel):
    """``task.params`` of hop, and of the tasks built on it (limbo, goal in the plane, key poses, hop_flight),
    whose models extend this one."""

    model_config = ConfigDict(extra="forbid")
    # when the goal_met sensor switches on: "allotment" once the goal was reached within the allotment
    # (as hits count), "always" whenever the base comes within the hit tolerance, rest window included
    goal_sensor: Literal["allotment", "always"] = "allotment"
    # a fall ends the case there and then: the final distance and pose are read at the fall (early
    # termination), so a crawl cannot slide onto the X while a hop that falls late keeps its distance
    end_on_fall: bool = False
    # m/s: the allotment grows with the goal's distance, a case whose goal lies farther than
    # duration * pace getting distance / pace s, so a far goal asks for no faster a gait than a near
    # one (null: every case gets duration)
    pace: Quantity(0.001, 10.0, "m/s") | None = None
    # the base's tilt as two more terminals, pitch (leaning forward) and roll (leaning left), degrees in the frame
    # of the start heading: what a controller needs to balance a character that can fall over its feet
    attitude: bool = False


def goal_params(task: TaskConfig) -> GoalParams:
    """Hop's own settings from a task config (their defaults where the task's model does not have them)."""
    return GoalParams.model_validate({k: task.params[k] for k in GoalParams.model_fields if k in task.params})


class HopTask(Task):
    """GP-97's hop: one episode per fitness case (a goal distance straight ahead)."""

    name = "hop"
    layout = LAYOUT
    TERMS_HELP = TERMS_HELP
    Params = GoalParams
    hosts_terms = True  # its step code has x y z, force, fall, t, gx gy and t_goal for task.terms' lines

    def __init__(self, character: Character, task: TaskConfig, fitness: FitnessConfig) -> None:
        super().__init__(character, task, fitness)
        self.settings = goal_params(task)
        self.terminals = ("t", *(f"a{i}" for i in range(character.n_joints)), "s0",
                          "px", "py", "pz", "vx", "vy", "vz", "goal_met", "goal_dist",
                          *(("pitch", "roll") if self.settings.attitude else ()))
        self.step_code = self._step_code()
        self._kernel = None

    @classmethod
    def allotment(cls, task: TaskConfig, distance: float) -> float:
        """``task.duration``, or with ``pace`` set, distance / pace for a goal farther than duration * pace."""
        pace = goal_params(task).pace
        return task.duration if pace is None else max(task.duration, distance / pace)

    def episode(self, case: Case) -> HopEpisode:
        return HopEpisode(self, case)

    def check_case(self, case) -> None:
        """Refuse (ValueError, one line) a held-out case the task's cases could not be: a goal outside
        0–10 m, or one whose allotment (``pace``) would exceed the longest a case may last.  A case of
        several parameters is checked by its first, the goal distance (a task of its own checks the rest)."""
        self.task.check_goal(self.case(case).goal)

    def _step_code(self) -> StepCode:
        """The per-step statistics and the sensors, as lines a case program inlines."""
        ch = self.character
        sensors = {"t": "t"}
        for i, q in enumerate(ch.neutral):
            sensors[f"a{i}"] = f"q{i} * {DEG!r} - {float(q) * DEG!r}"
        sensors |= {"s0": "force / weight", "px": f"px * {CM!r}", "py": f"py * {CM!r}", "pz": f"z * {CM!r}",
                    "vx": f"vx * {CM!r}", "vy": f"vy * {CM!r}", "vz": f"vz * {CM!r}",
                    "goal_met": "0.0 if t_goal is None else 1.0", "goal_dist": f"dist * {CM!r}"}
        always = self.settings.goal_sensor == "always"
        if always:  # the sensor also sees an arrival in the rest window (hits count only within the allotment)
            sensors["goal_met"] = "met"
        if self.settings.attitude:  # the base's up axis (from its quaternion x y z w) on the start heading's axes
            c, s = math.cos(ch.start_yaw), math.sin(ch.start_yaw)
            ux, uy = "2.0 * (ox * oz + ow * oy)", "2.0 * (oy * oz - ow * ox)"
            sensors["pitch"] = f"_asin(min(1.0, max(-1.0, {c!r} * {ux} + {s!r} * {uy}))) * {DEG!r}"
            sensors["roll"] = f"_asin(min(1.0, max(-1.0, {-s!r} * {ux} + {c!r} * {uy}))) * {DEG!r}"
        assert tuple(sensors) == self.terminals
        step = (
            # a base faster than MAX_SPEED, or a non-finite position, means the simulation blew up
            "if not (abs(vx) + abs(vy) + abs(vz) < max_speed and x - x == 0.0):",
            "    failed = True",
            "    break",
            "px = x - gx",
            "py = y - gy",
            "dist = sqrt(px * px + py * py)",
            *(("if dist <= tol:", "    met = 1.0") if always else ()),
            "if t_goal is None:",
            "    if dist <= tol and t <= hit_until:",
            "        t_goal = t",
            "else:",
            "    path += sqrt((x - lx) ** 2 + (y - ly) ** 2 + (z - lz) ** 2)",
            "if fall or up_z < min_up:",
            "    fell = True",
            *(("    break",) if self.settings.end_on_fall else ()),  # the case ends at the fall, not failed
            "lx = x",
            "ly = y",
            "lz = z",
        )
        qs = ", ".join(f"q{i}" for i in range(ch.n_joints))
        return StepCode(
            args=("gx", "gy", "hit_until"),  # hits count within the case's allotment
            consts={"tol": self.task.hit_tolerance, "weight": ch.total_mass * 9.81,
                    "min_up": math.cos(ch.max_tilt), "max_speed": MAX_SPEED, "sqrt": math.sqrt,
                    **({"_asin": math.asin} if self.settings.attitude else {})},
            init=("t_goal = None", "path = 0.0", "fell = False", "lx = ly = lz = 0.0",
                  *(("met = 0.0",) if always else ())),
            step=step, sensors=sensors,
            outputs=("t_goal", "path", "fell", f"({qs},)", "(x, y, z)", "sqrt(vx * vx + vy * vy + vz * vz)"),
        )

    def kernel(self):
        """The step code as a generator fed one state at a time (compiled on first use)."""
        if self._kernel is None:
            code = self.case_code()
            self._kernel = compile_function(kernel_source(code, self.character.n_joints), "kernel",
                                            code.consts, filename="<luxogp hop kernel>")
        return self._kernel


class HopEpisode(Episode):
    """One fitness case: the goal it is judged against, and the statistics of its motion.

    A case program (:mod:`luxogp.sim.program`) runs the task's step code inline
    and hands the statistics over with :meth:`finish_case`; :meth:`observe`
    feeds it states one at a time instead, through the same step code.
    """

    def __init__(self, task: HopTask, case: Case) -> None:
        super().__init__(task, case)
        ch = task.character
        self.goal = goal = self.case.goal
        self.allotment = type(task).allotment(task.task, goal)  # s (pace: it grows with the goal)
        self.case_time = self.allotment + task.task.rest_time  # s the case is simulated
        self.unit = task.fitness.distance_unit
        self.penalty = task.fitness.failure_penalty
        x0, y0, _ = ch.start_position
        self.gx = x0 + goal * math.cos(ch.start_yaw)
        self.gy = y0 + goal * math.sin(ch.start_yaw)
        self.time_to_goal: float | None = None
        self.after_goal_path = 0.0
        self.fell = False
        self.final_q: tuple[float, ...] | None = None
        self.final_pos: tuple[float, float, float] | None = None
        self.end_speed = math.nan  # m/s, of the base when the case is judged
        self._kernel = None

    @property
    def goal_xy(self) -> tuple[float, float]:
        return self.gx, self.gy

    def case_args(self) -> tuple[float, float, float]:
        """The values of the step code's ``args`` (the tolerance absorbs k * dt's rounding at the allotment's end)."""
        return self.gx, self.gy, self.allotment + 1e-9

    def finish_case(self, failed: bool, outputs: tuple) -> None:
        """Take the statistics a case program (or the kernel) ended with."""
        self.failed = self.failed or failed
        self.time_to_goal, self.after_goal_path, self.fell, self.final_q, self.final_pos, self.end_speed = outputs

    def observe(self, s: State, t: float) -> bool:
        """Feed one state (outside a case program); False once the case has failed."""
        if self._kernel is None:
            self._kernel = self.task.kernel()(*self.case_args())
            next(self._kernel)
        try:
            self.sensors = self._kernel.send((t, s.q, s.dq, s.base_pos, s.base_vel, s.base_up_z, s.floor_force,
                                              s.fall_contact, s.touch, s.base_orientation, grounded(s)))
        except StopIteration as end:
            self._kernel = None
            self.end_case(*end.value)
            return False
        return True

    def finish(self) -> None:
        """End a case fed by :meth:`observe`."""
        if self._kernel is not None:
            try:
                self._kernel.send(None)
            except StopIteration as end:
                self.end_case(*end.value)
            self._kernel = None

    def result(self, character: Character) -> np.ndarray:
        """The case's raw terms, in :data:`CASE_COLUMNS` order."""
        self.finish()
        row = np.zeros(len(CASE_COLUMNS))
        row[COL["goal"]] = self.goal
        if self.failed or self.final_pos is None:
            row[COL["final_distance"]] = np.nan
            row[COL["time_to_goal"]] = np.nan
            row[COL["main"]] = self.penalty
            row[[COL["early"], COL["still"], COL["fall"], COL["neutral"]]] = 1.0
            row[COL["failed"]] = 1.0
            row[COL["end_speed"]] = np.nan
            return row
        x, y, _ = self.final_pos
        final = math.hypot(x - self.gx, y - self.gy)
        met = self.time_to_goal is not None
        span = character.upper - character.lower
        row[COL["final_distance"]] = final
        row[COL["hit"]] = 1.0 if met else 0.0
        row[COL["time_to_goal"]] = self.time_to_goal if met else np.nan
        row[COL["main"]] = final / self.unit
        row[COL["early"]] = self.time_to_goal / self.allotment if met else 1.0
        row[COL["still"]] = self.after_goal_path / self.unit
        row[COL["fall"]] = 1.0 if self.fell else 0.0
        row[COL["end_speed"]] = self.end_speed
        row[COL["neutral"]] = mean(abs(q - n) / s for q, n, s in zip(self.final_q, character.neutral.tolist(),
                                                                      span.tolist(), strict=True))
        return row
