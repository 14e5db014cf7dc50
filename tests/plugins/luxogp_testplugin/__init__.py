"""A plugin package as a third party writes one, found through the ``luxogp.plugins`` entry point.

It brings a character, three tasks (a subclass of hop; one in plain Python with a style term
of its own; and one whose fitness cases have two parameters), a style term any built-in task can
take, a selection method and a phase function.

The tests put ``tests/plugins`` on the path; ``luxogp_testplugin-0.1.dist-info`` there is
what ``pip install`` of a package with this in its ``pyproject.toml`` would leave::

    [project.entry-points."luxogp.plugins"]
    testplugin = "luxogp_testplugin:register"
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from luxogp.export.formats import Format
from luxogp.gp.primitives import Function
from luxogp.sim.program import StepCode
from luxogp.tasks import Episode, HopTask, Task, TermSet
from luxogp.tasks.fitness import Layout

HERE = Path(__file__).resolve().parent
CALLS = {"register": 0}


class StickHop(HopTask):
    """The hop task under another name (a plugin task may subclass a built-in one)."""

    name = "stick_hop"


class Reach(Task):
    """A task in plain Python, with a style term of its own: come to rest at the goal, staying upright.

    No source lines: ``luxogp.sim.program.plain_step_code`` calls ``observe`` once per step.  What is not
    written here (the case's duration, props, check_case, ...) is :class:`luxogp.tasks.Task`'s default.
    """

    name = "reach"
    layout = Layout(columns=("goal", "final_distance", "hit", "main", "failed", "end_speed", "fall", "tilt"),
                    terms={"fall": 1.0, "tilt": 0.5})

    def __init__(self, character, task, fitness):
        super().__init__(character, task, fitness)
        self.terminals = ("t", *(f"a{i}" for i in range(character.n_joints)), "px", "vx", "goal_dist")

    def episode(self, goal):
        return ReachEpisode(self, goal)


class ReachEpisode(Episode):
    def __init__(self, task, case):
        super().__init__(task, case)  # self.case: a luxogp.tasks.Case of the task's layout.params
        self.goal = goal = self.case.goal
        x0, y0, _ = task.character.start_position
        self.gx, self.gy = x0 + goal, y0
        self.neutral = [float(q) for q in task.character.neutral]
        self.min_up = math.cos(task.character.max_tilt)
        self.fell = self.hit = False
        self.tilt, self.pos, self.speed = 0.0, None, math.nan

    def observe(self, state, t):
        x, y, _ = state.base_pos
        vx, vy, vz = state.base_vel
        if not abs(vx) + abs(vy) + abs(vz) < 20.0:
            return False  # the simulation blew up
        dist = math.hypot(x - self.gx, y - self.gy)
        self.hit = self.hit or (dist <= self.task.task.hit_tolerance and t <= self.task.task.duration)
        self.fell = self.fell or state.fall_contact or state.base_up_z < self.min_up
        self.tilt = max(self.tilt, 1.0 - state.base_up_z)
        self.pos, self.speed = (x, y), math.sqrt(vx * vx + vy * vy + vz * vz)
        self.sensors = (t, *(math.degrees(q - n) for q, n in zip(state.q, self.neutral, strict=True)),
                        100.0 * (x - self.gx), 100.0 * vx, 100.0 * dist)
        return True

    def result(self, character):
        if self.failed or self.pos is None:
            return np.array([self.goal, math.nan, 0.0, self.task.fitness.failure_penalty, 1.0, math.nan, 1.0, 1.0])
        final = math.hypot(self.pos[0] - self.gx, self.pos[1] - self.gy)
        return np.array([self.goal, final, float(self.hit), final / self.task.fitness.distance_unit, 0.0,
                         self.speed, float(self.fell), self.tilt])


class ReachAside(Reach):
    """Reach with a fitness case of two parameters: a goal ``goal`` metres ahead and ``side`` to the left."""

    name = "reach_aside"
    layout = Layout(columns=("goal", "side", "final_distance", "hit", "main", "failed", "end_speed", "fall", "tilt"),
                    terms={"fall": 1.0, "tilt": 0.5}, params=("goal", "side"))
    probe_case = (0.3, 0.0)  # the case luxogp.search.parallel.CaseRunner.fingerprint simulates

    class Params(BaseModel):
        """The task's own parameters: ``task.params`` in a config."""

        model_config = ConfigDict(extra="forbid")
        side_range: float = Field(0.1, ge=0.0, le=0.5)  # m, the most a goal lies to either side

    def fitness_cases(self, cases, seed, stream):
        """A jittered grid over goal_range x [-side_range, side_range], a stream of its own per seed and use."""
        side = self.task.params["side_range"]  # checked against Params by the config
        rng = np.random.default_rng([seed, 0 if stream == "training" else 1])
        n = cases.count if stream == "training" else cases.validation
        low, high = cases.goal_range
        return [(float(low + (i + rng.uniform()) * (high - low) / n), float(rng.uniform(-side, side)))
                for i in range(n)]

    @staticmethod
    def goal_point(character, case):
        x0, y0, _ = character.start_position
        return (x0 + case[0], y0 + case[1], 0.0)

    @staticmethod
    def case_name(case):
        return f"reach_{case[0]:.3f}m_{case[1]:+.3f}m"

    def episode(self, case):
        return ReachAsideEpisode(self, case)


class ReachAsideEpisode(ReachEpisode):
    def __init__(self, task, case):
        super().__init__(task, case)
        self.gx, self.gy = task.goal_point(task.character, self.case)[:2]

    def result(self, character):
        row = super().result(character)
        return np.concatenate([[self.case.goal, self.case["side"]], row[1:]])


class Lift(TermSet):
    """A style term any built-in task can take (``task.terms: [lift]``): 1 - the highest the base rose, over 10 cm."""

    columns = ("lift",)
    terms = {"lift": 0.2}
    needs = ("z",)

    def step_code(self):
        return StepCode(args=(), consts={}, init=("_lift_z0 = None", "_lift_top = 0.0"),
                        step=("if _lift_z0 is None:", "    _lift_z0 = z", "_lift_top = max(_lift_top, z - _lift_z0)"),
                        sensors={}, outputs=("_lift_top",))

    def values(self, episode, outputs, failed):
        return [1.0 if failed else max(0.0, 1.0 - outputs[0] / 0.1)]


def pick_random(population, k, run):
    """A selection method that draws parents uniformly from the run's own stream."""
    return [population[run.rng.randrange(len(population))] for _ in range(k)]


def half(x):
    """A phase function: style at half weight throughout."""
    return 0.5


def absolute(a):
    """|a| by a sign flip: the same bits on every CPU."""
    return -a if a < 0.0 else a


def larger(a, b):
    return a if a >= b else b


class BaseCsvParams(BaseModel):
    model_config = ConfigDict(extra="forbid")
    precision: int = Field(6, ge=1, le=17)  # digits after the point


def base_csv(motions, options, precision):
    """An exporter with a setting of its own: the base's path of every clip, as CSV."""
    lines = ["clip,frame,x,y,z"]
    for m in motions:
        lines += [f"{m.name},{f}," + ",".join(f"{v:.{precision}f}" for v in m.world_pos[f, 0])
                  for f in range(len(m.world_pos))]
    return ("\n".join(lines) + "\n").encode()


BASE_CSV = Format(".basecsv", "luxogp_testplugin:base_csv", True, "the base's path as CSV", BaseCsvParams)
ABS = Function(1, absolute)  # no template: a compiled controller calls it
MAX = Function(2, larger, "{0} if {0} >= {1} else {1}")  # inlined, as luxogp's own are


def register():
    from luxogp import registry

    CALLS["register"] += 1
    registry.characters.register("stick", HERE / "stick", "a test character: a box with one actuated arm")
    registry.tasks.register("stick_hop", "luxogp_testplugin:StickHop", "hop, registered by a plugin")
    registry.selections.register("uniform", "luxogp_testplugin:pick_random", "parents drawn uniformly at random")
    registry.phases.register("half", "luxogp_testplugin:half", "phi = 0.5 throughout")
    registry.tasks.register("reach", "luxogp_testplugin:Reach", "come to rest on the goal, upright (plain Python)")
    registry.tasks.register("reach_aside", "luxogp_testplugin:ReachAside",
                            "reach, to a goal off the line: a fitness case of two parameters")
    registry.terms.register("lift", "luxogp_testplugin:Lift", "1 - the highest the base rose over 10 cm; any task")
    registry.functions.register("abs", "luxogp_testplugin:ABS", "|a|")
    registry.exporters.register("basecsv", "luxogp_testplugin:BASE_CSV", "the base's path as CSV")
    registry.functions.register("max", "luxogp_testplugin:MAX", "the larger of a and b")
