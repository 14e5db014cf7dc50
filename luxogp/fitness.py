"""Fitness = main goal + phase * style, averaged over the fitness cases (GP-97 §3.5).

Each case's raw terms are kept, so the fitness under any phase can be
recomputed without simulating again.  All terms are >= 0 and lower is better:
the bonus for reaching the goal early is expressed as a penalty that shrinks
the earlier the goal is met, which keeps fitness non-negative (as Koza's
fitness-proportionate selection needs).

Fitness feeds selection, so it is reduced in plain floats with exact sums
(:mod:`luxogp.exact`), never through BLAS or numpy's SIMD reductions: the same
per-case terms give the same fitness to the bit on every CPU.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from luxogp.config import FitnessConfig
from luxogp.exact import dot, mean

#: Per-case columns, in order.  Distances in metres, times in seconds, ``end_speed`` (the base's
#: speed when the case is judged) in m/s.
CASE_COLUMNS = ("goal", "final_distance", "hit", "time_to_goal", "main", "early", "still",
                "fall", "neutral", "failed", "end_speed")
STYLE_TERMS = ("early", "still", "fall", "neutral")
COL = {name: i for i, name in enumerate(CASE_COLUMNS)}
_STYLE_COLS = tuple(COL[t] for t in STYLE_TERMS)

Cases = np.ndarray | Sequence[Sequence[float]]


def phase(generation: int, generations: int, kind: str = "sqrt") -> float:
    """phi(g) of the phase function ``kind`` (:data:`luxogp.registry.phases`): from 0 at the start to 1 at the end."""
    from luxogp.registry import RegistryError, phases

    try:
        fn = phases.get(kind)
    except RegistryError as exc:
        raise ValueError(exc.message) from None
    return float(fn(generation, generations))


def _progress(generation: int, generations: int) -> float:
    return 1.0 if generations <= 1 else min(max(generation / (generations - 1), 0.0), 1.0)


def phase_sqrt(generation: int, generations: int) -> float:
    return math.sqrt(_progress(generation, generations))


def phase_linear(generation: int, generations: int) -> float:
    return _progress(generation, generations)


def phase_constant(generation: int, generations: int) -> float:
    return 1.0


def rows(cases: Cases) -> list[list[float]]:
    """The per-case terms as lists of plain floats (one list per case)."""
    return cases.tolist() if isinstance(cases, np.ndarray) else [list(map(float, r)) for r in cases]


def weights(cfg: FitnessConfig) -> tuple[float, ...]:
    """The style weights in :data:`STYLE_TERMS` order."""
    w = cfg.weights
    return (w.early, w.still, w.fall, w.neutral)


def case_style(row: Sequence[float], cfg: FitnessConfig) -> float:
    """One case's weighted style sum."""
    return dot([row[i] for i in _STYLE_COLS], weights(cfg))


def style(cases: Cases, cfg: FitnessConfig) -> list[float]:
    """Weighted style sum of every case."""
    return [case_style(r, cfg) for r in rows(cases)]


def stood(row: Sequence[float], cfg: FitnessConfig) -> bool:
    """The case ended standing still: it did not fall and the base is slower than ``rest_speed``."""
    return not row[COL["fall"]] and row[COL["end_speed"]] <= cfg.rest_speed


def case_main(row: Sequence[float], cfg: FitnessConfig) -> float:
    """The main goal as selection sees it.

    With ``must_stand`` a case that fell, or is still moving when it is judged, scores no
    better than not having moved at all (the goal distance): whatever it lands near, it
    cannot outrank a case that stands anywhere nearer the X than the start.
    """
    main = row[COL["main"]]
    if cfg.must_stand and not row[COL["failed"]] and not stood(row, cfg):
        return max(main, row[COL["goal"]] / cfg.distance_unit)
    return main


def case_fitness(cases: Cases, cfg: FitnessConfig, phi: float) -> list[float]:
    """main + phi * style of every case."""
    return [case_main(r, cfg) + phi * case_style(r, cfg) for r in rows(cases)]


def fitness(cases: Cases, cfg: FitnessConfig, phi: float) -> float:
    """The individual's fitness: mean over its fitness cases."""
    return mean(case_fitness(cases, cfg, phi))


def column_mean(cases: Cases, name: str) -> float:
    """The mean of one per-case term over the cases."""
    return mean(r[COL[name]] for r in rows(cases))


def hits(cases: Cases) -> int:
    return sum(1 for r in rows(cases) if r[COL["hit"]])
