"""Fitness = main goal + phase * style, averaged over the fitness cases (GP-97 §3.5).

Each case's raw terms are kept, so the fitness under any phase can be
recomputed without simulating again.  All terms are >= 0 and lower is better:
the bonus for reaching the goal early is expressed as a penalty that shrinks
the earlier the goal is met, which keeps fitness non-negative (as Koza's
fitness-proportionate selection needs).

Fitness feeds selection, so it is reduced in plain floats with exact sums
(:mod:`luxogp.core.exact`), never through BLAS or numpy's SIMD reductions: the same
per-case terms give the same fitness to the bit on every CPU.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache, cached_property
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from luxogp.config import FitnessConfig
from luxogp.core.exact import dot, mean
from luxogp.tasks.case import Case

if TYPE_CHECKING:
    import pandas as pd

Cases = np.ndarray | Sequence[Sequence[float]]


@dataclass(frozen=True)
class Layout:
    """What a task's per-case rows hold, by name: the task declares it, fitness reads it.

    ``columns`` are the row's columns in order, the case's parameters first (``params``:
    what identifies a fitness case, the goal for hop); ``terms`` the style terms with their
    default weights, in the order they are summed.  Every task reports ``main`` (the main
    goal in distance units), ``hit``, ``failed`` and ``end_speed`` (m/s when judged);
    ``fall`` names the column that is 1 when the case fell and ``unmoved`` the column whose
    value over the distance unit is the main goal of not moving at all (``must_stand``).
    ``lexicase`` lists the terms lexicase selection treats as cases of their own.
    """

    columns: tuple[str, ...]
    terms: dict[str, float]
    params: tuple[str, ...] = ("goal",)
    fall: str = "fall"
    unmoved: str = "goal"
    lexicase: tuple[str, ...] = ()

    REQUIRED: ClassVar[tuple[str, ...]] = ("main", "hit", "failed", "end_speed")

    def __post_init__(self) -> None:
        if len(set(self.columns)) != len(self.columns):
            raise ValueError(f"a column is listed twice in {self.columns}")
        needed = (*self.REQUIRED, *self.terms, *self.lexicase, self.fall, self.unmoved)
        missing = [c for c in needed if c not in self.columns]
        if missing:
            raise ValueError(f"the layout lacks the column(s) {', '.join(missing)}")
        if self.columns[: len(self.params)] != self.params:
            raise ValueError(f"the case parameters {self.params} must be the first columns")

    @cached_property
    def index(self) -> dict[str, int]:
        return {name: i for i, name in enumerate(self.columns)}

    @cached_property
    def term_index(self) -> tuple[int, ...]:
        return tuple(self.index[t] for t in self.terms)


@cache
def default_layout() -> Layout:
    """The layout of the default task (what ``task.name`` is when a config does not say)."""
    from luxogp.config import TaskConfig
    from luxogp.registry import tasks

    return tasks.get(TaskConfig.model_fields["name"].default).layout


def layout_of(layout: Layout | None) -> Layout:
    return default_layout() if layout is None else layout


def phase(generation: int, generations: int, kind: str = "sqrt", params: Mapping[str, Any] | None = None) -> float:
    """phi at generation g of G: the phase function ``kind`` at the run's progress g / (G - 1)."""
    return phase_at(progress(generation, generations), kind, params)


def phase_at(x: float, kind: str = "sqrt", params: Mapping[str, Any] | None = None) -> float:
    """phi of the phase function ``kind`` (:data:`luxogp.registry.phases`) at progress x in [0, 1], given its own
    parameters (``fitness.phase_params``) as keywords."""
    from luxogp.registry import RegistryError, phases

    try:
        fn = phases.get(kind)
    except RegistryError as exc:
        raise ValueError(exc.message) from None
    return float(fn(min(max(x, 0.0), 1.0), **(params or {})))


def progress(generation: int, generations: int) -> float:
    """How far a run of G generations is at generation g: 0 at the first, 1 at the last."""
    return 1.0 if generations <= 1 else min(max(generation / (generations - 1), 0.0), 1.0)


# The built-in phase functions: phi(x) of the run's progress x, from 0 (its start) to 1 (its end).


def phase_sqrt(x: float) -> float:
    return math.sqrt(x)


def phase_linear(x: float) -> float:
    return x


def phase_constant(x: float) -> float:
    return 1.0


def rows(cases: Cases) -> list[list[float]]:
    """The per-case terms as lists of plain floats (one list per case)."""
    return cases.tolist() if isinstance(cases, np.ndarray) else [list(map(float, r)) for r in cases]


def weights(cfg: FitnessConfig, layout: Layout | None = None) -> tuple[float, ...]:
    """The style weights in the order of the layout's terms (a term the config leaves out: its default)."""
    layout = layout_of(layout)
    return tuple(float(cfg.weights.get(t, default)) for t, default in layout.terms.items())


def style(cases: Cases, cfg: FitnessConfig, layout: Layout | None = None) -> list[float]:
    """Weighted style sum of every case."""
    layout = layout_of(layout)
    w = weights(cfg, layout)
    return [dot([r[i] for i in layout.term_index], w) for r in rows(cases)]


def stood(row: Sequence[float], cfg: FitnessConfig, layout: Layout | None = None) -> bool:
    """The case ended standing still: it did not fall and the base is slower than ``rest_speed``."""
    layout = layout_of(layout)
    return not row[layout.index[layout.fall]] and row[layout.index["end_speed"]] <= cfg.rest_speed


def case_main(row: Sequence[float], cfg: FitnessConfig, layout: Layout | None = None) -> float:
    """The main goal as selection sees it.

    With ``must_stand`` a case that fell, or is still moving when it is judged, scores no
    better than not having moved at all (the goal distance): whatever it lands near, it
    cannot outrank a case that stands anywhere nearer the X than the start.  With
    ``miss_weight`` a case that does not end within ``miss_radius`` of the goal pays that
    much more: the robust target counts the goals that end on the X, not how near the others come.
    """
    layout = layout_of(layout)
    col = layout.index
    main = reached = row[col["main"]]
    if cfg.must_stand and not row[col["failed"]] and not stood(row, cfg, layout):
        main = max(main, row[col[layout.unmoved]] / cfg.distance_unit)
    if cfg.miss_weight and not reached <= cfg.miss_radius / cfg.distance_unit:  # NaN (failed) misses too
        main += cfg.miss_weight
    return main


def case_fitness(cases: Cases, cfg: FitnessConfig, phi: float, layout: Layout | None = None) -> list[float]:
    """main + phi * sum of w_k term_k, of every case."""
    layout = layout_of(layout)
    w = weights(cfg, layout)
    return [case_main(r, cfg, layout) + phi * dot([r[i] for i in layout.term_index], w) for r in rows(cases)]


def fitness(cases: Cases, cfg: FitnessConfig, phi: float, layout: Layout | None = None) -> float:
    """The individual's fitness: mean over its fitness cases."""
    return mean(case_fitness(cases, cfg, phi, layout))


def column_mean(cases: Cases, name: str, layout: Layout | None = None) -> float:
    """The mean of one per-case column over the cases."""
    i = layout_of(layout).index[name]
    return mean(r[i] for r in rows(cases))


def hits(cases: Cases, layout: Layout | None = None) -> int:
    i = layout_of(layout).index["hit"]
    return sum(1 for r in rows(cases) if r[i])


# --------------------------------------------------------------------------- the per-case table


def cases_frame(cases: np.ndarray, fitness_cfg: FitnessConfig, layout: Layout | None = None) -> pd.DataFrame:
    """Per-case table: raw terms (the task's columns), the weighted style sum and the fully phased fitness."""
    import pandas as pd

    layout = layout_of(layout)
    frame = pd.DataFrame(cases, columns=list(layout.columns))
    frame["hit"] = frame["hit"].astype(bool)
    frame["failed"] = frame["failed"].astype(bool)
    frame["style"] = style(cases, fitness_cfg, layout)  # plain floats summed exactly: the same bits on every CPU
    frame["fitness"] = case_fitness(cases, fitness_cfg, 1.0, layout)
    return frame


def table_cases(frame: pd.DataFrame, layout: Layout | None = None) -> list[Case]:
    """The fitness cases a per-case table (``best_cases.csv``) was recorded on: its first columns."""
    params = layout_of(layout).params
    return [Case(row, params) for row in frame[list(params)].itertuples(index=False, name=None)]
