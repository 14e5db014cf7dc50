"""Fitness cases: goal distances spread over a range by Poisson-disk sampling."""

from __future__ import annotations

import numpy as np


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


def fitness_case_goals(count: int, goal_range: tuple[float, float], seed: int,
                       min_spacing: float | None = None) -> np.ndarray:
    """The run's fitness cases: sorted goal distances (m), reproducible from the seed."""
    rng = np.random.default_rng([seed, 0x60A1])  # a stream of its own, apart from evolution's
    return poisson_disk_1d(count, goal_range[0], goal_range[1], rng, min_spacing)
