"""Fitness cases: goal distances spread over a range, and the schedule of which a generation is judged on."""

from __future__ import annotations

import itertools
import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from luxogp.tasks.case import Case


def poisson_disk_1d(count: int, low: float, high: float, rng: np.random.Generator,
                    min_spacing: float | None = None, max_tries: int = 10_000) -> np.ndarray:
    """``count`` samples on [low, high], each at least ``min_spacing`` from the others.

    A candidate too close to one already drawn is rejected.  The default spacing is
    half of the even spacing, so samples are well spread but not on a grid.  If the
    spacing cannot be met (after ``max_tries`` draws) it is halved, and so on.
    """
    if count < 1:
        raise ValueError("count must be at least 1")
    if high < low:
        raise ValueError("need low <= high")
    width = high - low
    spacing = 0.5 * width / count if min_spacing is None else min_spacing
    samples: list[float] = []
    tries = 0
    while len(samples) < count:
        candidate = float(rng.uniform(low, high)) if width > 0 else float(low)
        if width == 0 or all(abs(candidate - s) >= spacing for s in samples):
            samples.append(candidate)
        tries += 1
        if tries >= max_tries:
            spacing /= 2
            tries = 0
    return np.array(sorted(samples))


def poisson_disk(count: int, draw, distance, rng: np.random.Generator, spacing: float,
                 max_tries: int = 10_000) -> list[tuple[float, ...]]:
    """``count`` points from ``draw(rng)``, each at least ``spacing`` from the others by ``distance``.

    Dart throwing over any region: ``draw`` gives a candidate (uniform over the region's
    area, so the cases spread evenly), ``distance(a, b)`` compares two.  When the spacing
    cannot be met after ``max_tries`` candidates it is halved, as in :func:`poisson_disk_1d`.
    The points come back in the order they were accepted.
    """
    if count < 1:
        raise ValueError("count must be at least 1")
    points: list[tuple[float, ...]] = []
    tries = 0
    while len(points) < count:
        candidate = tuple(float(v) for v in draw(rng))
        if all(distance(candidate, p) >= spacing for p in points):
            points.append(candidate)
        tries += 1
        if tries >= max_tries:
            spacing /= 2
            tries = 0
    return points


def stratified_1d(count: int, low: float, high: float, rng: np.random.Generator) -> np.ndarray:
    """One sample drawn uniformly in each of ``count`` equal bins of [low, high] (a jittered grid).

    Unlike Poisson-disk samples, these always reach into both ends of the range:
    the first lies within one bin of ``low`` and the last within one bin of ``high``.
    """
    if count < 1:
        raise ValueError("count must be at least 1")
    if high < low:
        raise ValueError("need low <= high")
    width = (high - low) / count
    return np.array([low + (i + float(rng.uniform(0.0, 1.0))) * width for i in range(count)])


def fitness_case_goals(count: int, goal_range: tuple[float, float], seed: int,
                       min_spacing: float | None = None, sampling: str = "poisson",
                       params: dict | None = None) -> np.ndarray:
    """The run's fitness cases: sorted goal distances (m), reproducible from the seed; ``params`` are the
    sampler's own (``cases.sampling_params``), given as keywords."""
    from luxogp.registry import RegistryError, samplers

    rng = np.random.default_rng([seed, 0x60A1])  # a stream of its own, apart from evolution's
    try:
        sampler = samplers.get(sampling)
    except RegistryError as exc:
        raise ValueError(exc.message) from None
    return np.asarray(sampler(count, goal_range, rng, min_spacing, **(params or {})), dtype=float)


def poisson_goals(count: int, goal_range: tuple[float, float], rng: np.random.Generator,
                  min_spacing: float | None = None) -> np.ndarray:
    """The ``poisson`` case sampler."""
    return poisson_disk_1d(count, goal_range[0], goal_range[1], rng, min_spacing)


def stratified_goals(count: int, goal_range: tuple[float, float], rng: np.random.Generator,
                     min_spacing: float | None = None) -> np.ndarray:
    """The ``stratified`` case sampler (``min_spacing`` does not apply)."""
    return stratified_1d(count, goal_range[0], goal_range[1], rng)


# --------------------------------------------------------------------------- cases of several parameters


@dataclass(frozen=True)
class CaseSpace:
    """Where a task's cases of several parameters lie, as a sampler sees them (limbo's box of goal and pole
    height, the goal in the plane's annulus sector): what a sampler's ``in_space`` draws from."""

    #: one case, drawn uniformly over the space's measure (its area on the floor, its box)
    draw: Callable[[np.random.Generator], tuple[float, ...]]
    #: how far apart two cases are (the measure Poisson-disk spacing is in)
    distance: Callable[[tuple[float, ...], tuple[float, ...]], float]
    #: a case drawn within stratum ``i`` of ``count`` strata of equal measure (by the first parameter)
    stratum: Callable[[int, int, np.random.Generator], tuple[float, ...]]
    #: the Poisson-disk spacing for ``count`` cases, given ``cases.min_spacing`` (None: the space's default)
    spacing: Callable[[int, float | None], float]


def poisson_in_space(count: int, space: CaseSpace, rng: np.random.Generator,
                     min_spacing: float | None = None) -> list[tuple[float, ...]]:
    """The ``poisson`` sampler over a case space: dart throwing at the space's spacing."""
    return poisson_disk(count, space.draw, space.distance, rng, space.spacing(count, min_spacing))


def stratified_in_space(count: int, space: CaseSpace, rng: np.random.Generator,
                        min_spacing: float | None = None) -> list[tuple[float, ...]]:
    """The ``stratified`` sampler over a case space: one case in each of ``count`` strata of equal measure."""
    return [space.stratum(i, count, rng) for i in range(count)]


poisson_goals.in_space = poisson_in_space  # type: ignore[attr-defined]
stratified_goals.in_space = stratified_in_space  # type: ignore[attr-defined]


def space_cases(space: CaseSpace, count: int, rng: np.random.Generator, sampling: str = "poisson",
                min_spacing: float | None = None, params: dict | None = None,
                task: str = "") -> list[tuple[float, ...]]:
    """``count`` cases over ``space`` by the sampler ``sampling`` (its ``in_space``), sorted.

    A sampler draws from a task's case space through its ``in_space(count, space, rng, min_spacing,
    **params)`` attribute; one that has none draws goal distances only, and is refused for such a task.
    """
    from luxogp.errors import LuxoError
    from luxogp.registry import RegistryError, samplers

    try:
        sampler = samplers.get(sampling)
    except RegistryError as exc:
        raise LuxoError(f"cases.sampling: {exc.message}") from None
    in_space = getattr(sampler, "in_space", None)
    if in_space is None:
        raise LuxoError(f"cases.sampling: sampler '{sampling}' draws goal distances only, and task '{task}' has "
                        f"cases of several parameters (a sampler for it has an in_space function: docs/plugins.md)")
    return sorted(tuple(float(v) for v in case) for case in in_space(count, space, rng, min_spacing, **(params or {})))


@dataclass(frozen=True)
class CaseSchedule:
    """Which goals a run judges its population on, generation by generation.

    ``pool`` holds the training goals.  With ``subset`` each generation is judged on
    that many of them (down-sampling), one drawn in each of ``subset`` contiguous
    strata of the sorted pool, so that the near and the far end always appear; the
    draw is renewed every ``resample_every`` generations from a stream of its own
    (seed, block), so a resumed run draws the same subsets without saving any state.
    ``validation`` goals (never trained on) choose the best of run, scored for the
    ``validate_top`` best individuals of each generation.
    """

    pool: tuple[Case, ...]
    subset: int | None = None
    resample_every: int = 1
    seed: int = 0
    validation: tuple[Case, ...] = ()
    validate_top: int = 5
    names: tuple[str, ...] = ("goal",)  # the cases' parameters (the task's layout.params)

    def __post_init__(self) -> None:  # goals given as numbers (or tuples) become the task's cases
        object.__setattr__(self, "pool", tuple(Case.of(c, self.names) for c in self.pool))
        object.__setattr__(self, "validation", tuple(Case.of(c, self.names) for c in self.validation))

    @classmethod
    def fixed(cls, goals: Sequence, names: Sequence[str] = ("goal",)) -> CaseSchedule:
        """Every generation judged on the same goals, the best of run chosen on them (GP-97's scheme)."""
        return cls(tuple(goals), names=tuple(names))

    def training(self, generation: int) -> tuple[Case, ...]:
        """The goals generation ``generation`` is judged on, sorted."""
        n = len(self.pool)
        if self.subset is None or self.subset >= n:
            return self.pool
        rng = random.Random(f"luxogp-cases:{self.seed}:{generation // self.resample_every}")
        bounds = [round(i * n / self.subset) for i in range(self.subset + 1)]
        return tuple(self.pool[rng.randrange(lo, hi)] for lo, hi in itertools.pairwise(bounds))


def case_schedule(cases, seed: int, task=None) -> CaseSchedule:
    """The schedule a :class:`luxogp.config.CasesConfig` describes for a run's seed.

    A task whose cases have several parameters draws them itself: ``task.fitness_cases(cases,
    seed, stream)`` gives the training cases (``stream`` "training") or the validation ones
    ("validation"), each a tuple in the order of its ``layout.params``.
    """
    names = ("goal",) if task is None else task.layout.params
    drawn = None if task is None else task.fitness_cases(cases, seed, "training")
    if drawn is not None:
        validation = task.fitness_cases(cases, seed, "validation") if cases.validation else ()
    else:
        drawn = fitness_case_goals(cases.count, cases.goal_range, seed, cases.min_spacing, cases.sampling,
                                   cases.sampling_params).tolist()
        validation = ()
        if cases.validation:
            rng = np.random.default_rng([seed, 0x7A11D])  # apart from the training goals' stream
            validation = stratified_1d(cases.validation, *cases.goal_range, rng).tolist()
    return CaseSchedule(tuple(drawn), cases.subset, cases.resample_every, seed, tuple(validation), cases.validate_top,
                        tuple(names))
