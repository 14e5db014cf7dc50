"""Limbo (GP-97, Figure 4): hop to the X under a pole across the path, without touching it.

A fitness case is ``(goal, pole_height)``: the X ``goal`` metres ahead, and a pole (a
static cylinder across the heading, ``pole_distance`` metres from the start) whose axis is
``pole_height`` metres above the floor.  The cases are Poisson-disk samples over the box
``cases.goal_range`` x ``task.params.height_range``.  One style term is added to hop's, as
in the paper: ``pole``, 1 if any of ``contact_links`` (every link, by default: GP-97's head,
but also the arms that hit a low pole) touched the pole during the case, with a large default
weight.  The pole collides with the whole character, so squeezing through it is not free either.

A case's pole lies above the floor (its axis higher than its radius) and within the
character's :func:`reach`, and its goal beyond the pole: held-out cases are checked against
the same rules (:meth:`LimboTask.check_case`).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from pydantic import ConfigDict, Field, field_validator, model_validator

from luxogp.core.schema import Quantity, shown, span
from luxogp.errors import LuxoError
from luxogp.sim.backend import Prop
from luxogp.tasks.cases import CaseSpace, space_cases
from luxogp.tasks.fitness import Layout
from luxogp.tasks.hop import LAYOUT as HOP_LAYOUT
from luxogp.tasks.hop import GoalParams, HopEpisode, HopTask

POLE = "limbo_pole"
ALL_LINKS = "all"
Height = Quantity(0.002, 5.0, "m")
POLE_RGBA = (0.85, 0.55, 0.15, 1.0)

LAYOUT = Layout(
    columns=("goal", "pole_height", *HOP_LAYOUT.columns[1:], "pole_distance", "pole"),
    terms={**HOP_LAYOUT.terms, "pole": 5.0},  # GP-97: "a large penalty for hitting his head on the limbo pole"
    params=("goal", "pole_height"),
    lexicase=(*HOP_LAYOUT.lexicase, "pole"),
)


class LimboParams(GoalParams):
    """``task.params`` of limbo: its own, and hop's (:class:`GoalParams`)."""

    model_config = ConfigDict(extra="forbid")
    pole_distance: Quantity(0.01, 5.0, "m") = 0.18  # m from the start along the heading, to the pole's axis
    height_range: tuple[Height, Height] = (0.24, 0.32)  # m, the pole's axis above the floor
    pole_radius: Quantity(0.001, 0.5, "m") = 0.01  # m
    pole_length: Quantity(0.05, 5.0, "m") = 0.8  # m, across the path
    # whose touch counts: link names, or "all" (every link of the character)
    contact_links: list[str] = Field(default_factory=lambda: [ALL_LINKS], min_length=1, max_length=1000)

    @field_validator("contact_links", mode="before")
    @classmethod
    def _one_link(cls, value):  # a controller file writes a list of one as that one
        return [value] if isinstance(value, str) else value

    @model_validator(mode="after")
    def _ordered(self) -> LimboParams:
        low, high = self.height_range
        if high < low:
            raise ValueError(f"height_range must be [low, high] with low <= high, got [{low:g}, {high:g}]")
        if low <= self.pole_radius:
            raise ValueError("height_range must keep the pole above the floor (low > pole_radius)")
        return self


def reach(character) -> float:
    """How high (m) any point of ``character`` can be with its base at its start height: the base centre's
    height plus its longest chain of joint offsets and the farthest visual of the last link (an upper bound:
    every joint stretched upright).  A mesh visual counts by its origin only."""

    def extent(link: str) -> float:
        return max((math.dist(v.xyz, (0.0, 0.0, 0.0)) + _radius(v) for v in character.links[link].visuals),
                   default=0.0)

    def chain(link: str) -> float:
        return max([extent(link), *(math.dist(j.xyz, (0.0, 0.0, 0.0)) + chain(j.child)
                                    for j in character.children(link))])

    return float(character.start_position[2]) + chain(character.root)


def _radius(visual) -> float:
    size = visual.size
    if visual.kind == "box":
        return 0.5 * math.hypot(*size)
    if visual.kind == "cylinder":
        return math.hypot(size[0], 0.5 * size[1])
    if visual.kind == "sphere":
        return size[0]
    return 0.0


def box_space(goal_range: tuple[float, float], height_range: tuple[float, float]) -> CaseSpace:
    """The (goal, pole height) box as a case space: Poisson-disk spacing in units of the box's sides (half the
    even spacing, ``cases.min_spacing`` being in metres does not apply), strata along the goal distance."""
    (g0, g1), (h0, h1) = goal_range, height_range
    wg, wh = (g1 - g0) or 1.0, (h1 - h0) or 1.0

    def draw(g: np.random.Generator) -> tuple[float, float]:
        return float(g.uniform(g0, g1)), float(g.uniform(h0, h1))

    def apart(a: tuple[float, ...], b: tuple[float, ...]) -> float:  # in units of the box's sides
        return math.hypot((a[0] - b[0]) / wg, (a[1] - b[1]) / wh)

    def stratum(i: int, count: int, g: np.random.Generator) -> tuple[float, float]:
        return g0 + (i + float(g.uniform())) * (g1 - g0) / count, float(g.uniform(h0, h1))

    return CaseSpace(draw, apart, stratum, lambda count, _min_spacing: 0.5 / math.sqrt(count))


def box_cases(count: int, goal_range: tuple[float, float], height_range: tuple[float, float],
              rng: np.random.Generator, sampling: str = "poisson") -> list[tuple[float, float]]:
    """``count`` (goal, pole height) cases over the box, sorted: Poisson-disk, or one per goal stratum."""
    return space_cases(box_space(goal_range, height_range), count, rng, sampling, task="limbo")


class LimboTask(HopTask):
    """Hop to the X under the limbo pole; a large penalty for touching it."""

    name = "limbo"
    layout = LAYOUT
    Params = LimboParams
    probe_case = (0.4, 0.27)  # the case luxogp.search.parallel.CaseRunner.fingerprint simulates
    counts = {"pole": "touched the pole"}  # what luxogp evaluate counts over the held-out cases
    #: what luxogp evaluate counts again, replayed with these params, when a controller's differ: one evolved
    #: with the head as its only contact link also says how often any link touched the pole
    audit = {"params": {"contact_links": [ALL_LINKS]}, "counts": {"pole": "touched the pole with any link"}}
    TERMS_HELP = {**HopTask.TERMS_HELP, "pole": "1 if a contact link (every link by default) touched the limbo pole"}

    def __init__(self, character, task, fitness) -> None:
        from luxogp.registry import did_you_mean

        params = task.params
        links = params["contact_links"]
        for name in links:
            if name not in character.links and not (name == ALL_LINKS and len(links) == 1):
                raise LuxoError(f"task.params.contact_links: {character.name} has no link {name!r} "
                                f"(it has {', '.join(character.links)}; or write {ALL_LINKS})"
                                f"{did_you_mean(name, character.links)}")
        self.contact_links = tuple(character.links) if links == [ALL_LINKS] else tuple(links)
        self.reach = reach(character)
        high = params["height_range"][1]
        if high > self.reach:
            raise LuxoError(f"task.params.height_range: a pole {shown(high)} m up is above {character.name}'s "
                            f"reach ({shown(round(self.reach, 3))} m): it could never touch it")
        self.props = (Prop(POLE, "cylinder", (params["pole_radius"], params["pole_length"]), POLE_RGBA,
                           self.contact_links),)
        super().__init__(character, task, fitness)

    def check_case(self, case) -> None:
        """A held-out case by the training cases' rules: the goal beyond the pole, the pole above the floor
        (its axis higher than its radius) and within the character's reach."""
        goal, height = (float(v) for v in case)
        params = self.task.params
        self.task.check_goal(goal)
        if goal <= params["pole_distance"]:
            raise ValueError(f"goal {shown(goal)} m is not beyond the pole (task.params.pole_distance "
                             f"{shown(params['pole_distance'])} m)")
        low = params["pole_radius"]
        if not (math.isfinite(height) and low < height <= self.reach):
            raise ValueError(f"pole_height {shown(height)} m is outside {span(low, round(self.reach, 3), 'm')} "
                             f"(above the floor by its radius, within {self.character.name}'s reach)")

    def _step_code(self):
        base = super()._step_code()
        return dataclasses.replace(base, init=(*base.init, "touched = False"),
                                   step=(*base.step, "if touch:", "    touched = True"),
                                   outputs=(*base.outputs, "touched"))

    def fitness_cases(self, cases, seed: int, stream: str) -> list[tuple[float, float]]:
        """The training cases (``cases.sampling`` over the box) or the validation ones (stratified, a stream of
        their own)."""
        params = self.task.params
        if cases.goal_range[0] <= params["pole_distance"]:
            raise LuxoError(f"cases.goal_range: every goal must lie beyond the pole (task.params.pole_distance "
                            f"{params['pole_distance']:g} m), got [{cases.goal_range[0]:g}, {cases.goal_range[1]:g}]")
        space = box_space(cases.goal_range, tuple(params["height_range"]))
        if stream == "training":
            return space_cases(space, cases.count, np.random.default_rng([seed, 0x60A1]), cases.sampling,
                               cases.min_spacing, cases.sampling_params, self.name)
        return space_cases(space, cases.validation, np.random.default_rng([seed, 0x7A11D]), "stratified",
                           task=self.name)

    @staticmethod
    def case_name(case) -> str:
        return f"limbo_{case[0]:.3f}m_pole{100 * case[1]:.0f}cm"


    def pole_pose(self, height: float) -> tuple[tuple[float, float, float], tuple[float, float, float, float]]:
        """Where the pole is for a case: across the heading, its axis ``height`` above the floor."""
        ch = self.character
        x0, y0, _ = ch.start_position
        d, yaw = self.task.params["pole_distance"], ch.start_yaw
        # the cylinder's own z axis laid along the side: a quarter turn about x, then the start yaw about z
        cz, sz, c = math.cos(yaw / 2), math.sin(yaw / 2), math.sqrt(0.5)
        quat = (c * cz, c * sz, c * sz, c * cz)  # qz(yaw) * qx(pi/2), xyzw
        return (x0 + d * math.cos(yaw), y0 + d * math.sin(yaw), float(height)), quat

    def episode(self, case) -> LimboEpisode:
        return LimboEpisode(self, case)


class LimboEpisode(HopEpisode):
    """A hop case with the pole at its height; its row names the pole and whether it was touched."""

    def __init__(self, task: LimboTask, case) -> None:
        super().__init__(task, case)
        self.pole_height = self.case["pole_height"]
        self.touched = False

    def prop_poses(self) -> dict:
        return {POLE: self.task.pole_pose(self.pole_height)}

    def finish_case(self, failed: bool, outputs: tuple) -> None:
        super().finish_case(failed, outputs[:-1])
        self.touched = bool(outputs[-1])

    def result(self, character) -> np.ndarray:
        row = super().result(character)
        failed = bool(row[HOP_LAYOUT.index["failed"]])
        touched = 1.0 if failed or self.touched else 0.0
        return np.concatenate([[row[0], self.pole_height], row[1:], [self.task.task.params["pole_distance"], touched]])
