"""Fitness = main goal + phase * style, averaged over the fitness cases (GP-97 §3.5).

Each case's raw terms are kept, so the fitness under any phase can be
recomputed without simulating again.  All terms are >= 0 and lower is better:
the bonus for reaching the goal early is expressed as a penalty that shrinks
the earlier the goal is met, which keeps fitness non-negative (as Koza's
fitness-proportionate selection needs).
"""

from __future__ import annotations

import math

import numpy as np

from luxogp.config import FitnessConfig

#: Per-case columns, in order.  Distances in metres, times in seconds.
CASE_COLUMNS = ("goal", "final_distance", "hit", "time_to_goal", "main", "early", "still",
                "fall", "neutral", "failed")
STYLE_TERMS = ("early", "still", "fall", "neutral")
COL = {name: i for i, name in enumerate(CASE_COLUMNS)}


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


def style(cases: np.ndarray, cfg: FitnessConfig) -> np.ndarray:
    """Weighted style sum per case; ``cases`` has shape (..., len(CASE_COLUMNS))."""
    w = cfg.weights
    weights = np.array([w.early, w.still, w.fall, w.neutral])
    idx = [COL[t] for t in STYLE_TERMS]
    return cases[..., idx] @ weights


def case_fitness(cases: np.ndarray, cfg: FitnessConfig, phi: float) -> np.ndarray:
    return cases[..., COL["main"]] + phi * style(cases, cfg)


def fitness(cases: np.ndarray, cfg: FitnessConfig, phi: float) -> float:
    """The individual's fitness: mean over its fitness cases."""
    return float(np.mean(case_fitness(cases, cfg, phi)))


def hits(cases: np.ndarray) -> int:
    return int(np.sum(cases[..., COL["hit"]]))
