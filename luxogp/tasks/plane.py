"""A goal anywhere on the floor: hop to an X at a distance and a bearing (GP-97's hop, turned).

A fitness case is ``(goal, bearing)``: ``goal`` metres from the start, ``bearing`` degrees
counter-clockwise from the character's start heading (left is positive, z up).  The cases
are spread over the annulus sector ``cases.goal_range`` x ``task.params.bearing_range`` by
Poisson-disk sampling over its area, so that near and far, left and right are all trained.
The sensors and terms are hop's, ``py`` and ``vy`` now carrying the sideways part of the way,
and one more sensor: ``goal_bearing``, the direction from the base centre to the X in degrees
from the start heading (counter-clockwise), which a turning character can steer by; with
``task.params.heading_sensor`` another, ``heading``, where the base faces, in the same degrees.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from pydantic import ConfigDict, model_validator

from luxogp.core.schema import Quantity, shown, span
from luxogp.tasks.cases import CaseSpace, space_cases
from luxogp.tasks.fitness import Layout
from luxogp.tasks.hop import LAYOUT as HOP_LAYOUT
from luxogp.tasks.hop import GoalParams, HopEpisode, HopTask

Bearing = Quantity(-180.0, 180.0, "°")  # degrees from the start heading, counter-clockwise

LAYOUT = Layout(
    columns=("goal", "bearing", *HOP_LAYOUT.columns[1:]),
    terms=dict(HOP_LAYOUT.terms),
    params=("goal", "bearing"),
    lexicase=HOP_LAYOUT.lexicase,
)


class PlaneParams(GoalParams):
    """``task.params`` of goal_in_plane: its own, and hop's (:class:`GoalParams`)."""

    model_config = ConfigDict(extra="forbid")
    # degrees from the start heading, counter-clockwise: the sector the goals are drawn in
    bearing_range: tuple[Bearing, Bearing] = (-60.0, 60.0)
    # one more sensor, "heading": where the base faces, degrees from the start heading (counter-clockwise), so
    # that a character whose base turns under it (the swivel lamp's, counter-rotating in its hops) can aim
    heading_sensor: bool = False

    @model_validator(mode="after")
    def _ordered(self) -> PlaneParams:
        low, high = self.bearing_range
        if low > high:  # each end lies in [-180, 180] already (Bearing)
            raise ValueError(f"bearing_range must be [low, high] degrees with -180 <= low <= high <= 180, "
                             f"got [{low:g}, {high:g}]")
        return self


def sector_point(r: float, bearing_deg: float) -> tuple[float, float]:
    """The offset (m) of a goal at distance ``r`` and ``bearing_deg`` from a start heading along +x."""
    b = math.radians(bearing_deg)
    return r * math.cos(b), r * math.sin(b)


def sector_area(goal_range: tuple[float, float], bearing_range: tuple[float, float]) -> float:
    (r0, r1), (b0, b1) = goal_range, bearing_range
    return 0.5 * (r1 * r1 - r0 * r0) * math.radians(b1 - b0)


def sector_space(goal_range: tuple[float, float], bearing_range: tuple[float, float]) -> CaseSpace:
    """The annulus sector as a case space: drawn uniformly over its area on the floor, cases apart by their
    distance on the floor (default spacing half the even one, sqrt(area / count) / 2), strata rings of equal
    area."""
    (r0, r1), (b0, b1) = goal_range, bearing_range

    def radius(u: float) -> float:  # area-uniform: r^2 uniform on [r0^2, r1^2]
        return math.sqrt(r0 * r0 + u * (r1 * r1 - r0 * r0))

    def draw(g: np.random.Generator) -> tuple[float, float]:
        return radius(float(g.uniform())), float(g.uniform(b0, b1))

    def apart(a: tuple[float, ...], b: tuple[float, ...]) -> float:
        (ax, ay), (bx, by) = sector_point(*a), sector_point(*b)
        return math.hypot(ax - bx, ay - by)

    def stratum(i: int, count: int, g: np.random.Generator) -> tuple[float, float]:
        return radius((i + float(g.uniform())) / count), float(g.uniform(b0, b1))

    def spacing(count: int, min_spacing: float | None) -> float:
        area = sector_area(goal_range, bearing_range)
        return 0.5 * math.sqrt(area / count) if min_spacing is None else min_spacing

    return CaseSpace(draw, apart, stratum, spacing)


def sector_cases(count: int, goal_range: tuple[float, float], bearing_range: tuple[float, float],
                 rng: np.random.Generator, sampling: str = "poisson",
                 min_spacing: float | None = None) -> list[tuple[float, float]]:
    """``count`` goals (distance m, bearing deg) over the sector, sorted by distance then bearing.

    ``poisson``: Poisson-disk over the sector's area, at least ``min_spacing`` metres apart
    on the floor (default: half the even spacing, sqrt(area / count) / 2).  ``stratified``:
    one goal in each of ``count`` rings of equal area, at a uniform bearing.
    """
    return space_cases(sector_space(goal_range, bearing_range), count, rng, sampling, min_spacing,
                       task="goal_in_plane")


class GoalInPlaneTask(HopTask):
    """Hop to an X at a distance and a bearing; fitness cases over an annulus sector."""

    name = "goal_in_plane"
    layout = LAYOUT
    Params = PlaneParams
    probe_case = (0.3, 30.0)  # the case luxogp.search.parallel.CaseRunner.fingerprint simulates

    def __init__(self, character, task, fitness) -> None:
        super().__init__(character, task, fitness)
        self.terminals = (*self.terminals, "goal_bearing")
        yaw_deg = math.degrees(character.start_yaw)

        def from_start(angle: str) -> str:  # an angle (rad, world) in degrees from the start heading, in (-180, 180]
            return f"({angle} * {180.0 / math.pi!r} - {yaw_deg!r} + 180.0) % 360.0 - 180.0"

        sensors = {"goal_bearing": from_start("_atan2(-py, -px)")}  # from the base to the X
        if self.task.params.get("heading_sensor"):
            self.terminals = (*self.terminals, "heading")
            # where the base faces: the yaw of its orientation (x, y, z, w)
            sensors["heading"] = from_start("_atan2(2.0 * (ow * oz + ox * oy), 1.0 - 2.0 * (oy * oy + oz * oz))")
        base = self.step_code
        self.step_code = dataclasses.replace(base, sensors={**base.sensors, **sensors},
                                             consts={**base.consts, "_atan2": math.atan2})

    def fitness_cases(self, cases, seed: int, stream: str) -> list[tuple[float, float]]:
        """The training cases (``cases.sampling`` over the sector) or the validation ones (stratified, a stream
        of their own)."""
        space = sector_space(cases.goal_range, tuple(self.task.params["bearing_range"]))
        if stream == "training":
            return space_cases(space, cases.count, np.random.default_rng([seed, 0x60A1]), cases.sampling,
                               cases.min_spacing, cases.sampling_params, self.name)
        return space_cases(space, cases.validation, np.random.default_rng([seed, 0x7A11D]), "stratified",
                           task=self.name)

    def check_case(self, case) -> None:
        """A held-out goal: its distance as hop's, its bearing within -180 to 180 degrees."""
        goal, bearing = (float(v) for v in case)
        self.task.check_goal(goal)
        if not (math.isfinite(bearing) and -180.0 <= bearing <= 180.0):
            raise ValueError(f"bearing {shown(bearing)}° is outside {span(-180.0, 180.0, '°')}")

    @staticmethod
    def goal_point(character, case) -> tuple[float, float, float]:
        x0, y0, _ = character.start_position
        dx, dy = sector_point(case[0], case[1] + math.degrees(character.start_yaw))
        return (x0 + dx, y0 + dy, 0.0)

    @staticmethod
    def case_name(case) -> str:
        return f"goal_in_plane_{case[0]:.3f}m_{case[1]:+.0f}deg"

    def episode(self, case) -> PlaneEpisode:
        return PlaneEpisode(self, case)


class PlaneEpisode(HopEpisode):
    """A hop case whose X lies at a bearing; its row carries the bearing after the distance."""

    def __init__(self, task: GoalInPlaneTask, case) -> None:
        super().__init__(task, case)
        self.bearing = self.case["bearing"]
        self.gx, self.gy, _ = task.goal_point(task.character, self.case)

    def result(self, character) -> np.ndarray:
        return np.insert(super().result(character), 1, self.bearing)
