"""Fitness cases: goal distances spread over a range, by Poisson-disk or stratified sampling."""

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
                       min_spacing: float | None = None, sampling: str = "poisson") -> np.ndarray:
    """The run's fitness cases: sorted goal distances (m), reproducible from the seed."""
    rng = np.random.default_rng([seed, 0x60A1])  # a stream of its own, apart from evolution's
    if sampling == "stratified":
        return stratified_1d(count, goal_range[0], goal_range[1], rng)
    if sampling != "poisson":
        raise ValueError(f"unknown sampling {sampling!r}")
    return poisson_disk_1d(count, goal_range[0], goal_range[1], rng, min_spacing)
