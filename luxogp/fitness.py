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
from luxogp.exact import dot, fsum, mean

#: Per-case columns, in order.  Distances in metres, times in seconds.
CASE_COLUMNS = ("goal", "final_distance", "hit", "time_to_goal", "main", "early", "still",
                "fall", "neutral", "failed")
STYLE_TERMS = ("early", "still", "fall", "neutral")
COL = {name: i for i, name in enumerate(CASE_COLUMNS)}
_STYLE_COLS = tuple(COL[t] for t in STYLE_TERMS)

Cases = np.ndarray | Sequence[Sequence[float]]


def phase(generation: int, generations: int, kind: str = "sqrt") -> float:
    """phi(g): 0 at the first generation, 1 at the last (``constant`` is always 1)."""
    if kind == "constant" or generations <= 1:
        return 1.0
    x = min(max(generation / (generations - 1), 0.0), 1.0)
    if kind == "sqrt":
        return math.sqrt(x)
    if kind == "linear":
        return x
    raise ValueError(f"unknown phase kind {kind!r}")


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


def case_fitness(cases: Cases, cfg: FitnessConfig, phi: float) -> list[float]:
    """main + phi * style of every case."""
    return [r[COL["main"]] + phi * case_style(r, cfg) for r in rows(cases)]


def fitness(cases: Cases, cfg: FitnessConfig, phi: float) -> float:
    """The individual's fitness: mean over its fitness cases."""
    return mean(case_fitness(cases, cfg, phi))


def column_mean(cases: Cases, name: str) -> float:
    """The mean of one per-case term over the cases."""
    return mean(r[COL[name]] for r in rows(cases))


def hits(cases: Cases) -> int:
    return int(fsum(r[COL["hit"]] for r in rows(cases)))
