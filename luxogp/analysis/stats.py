"""Two-sample statistics for comparing sweep values over their seeds.

GP-97 ran one seed per setting. With a handful of seeds per value the useful
questions are "does one setting's runs tend to end lower?" and "does one setting
reach good motion more often?", and the tests for them must be exact at these
sizes, where normal approximations are poor:

* :func:`rank_sum_p` — Wilcoxon–Mann–Whitney rank-sum test, two-sided, by full
  enumeration of the label permutations (ties get mid-ranks, so tied runs are
  handled exactly); a normal approximation only past ``EXACT_LIMIT`` splits.
* :func:`cliffs_delta` — its effect size: P(first lower) − P(second lower).
* :func:`fisher_p` — Fisher's exact test on "reached the threshold" counts.
* :func:`wilson_interval` — the Wilson score interval of a success fraction (sound at 0/5 and 5/5).
* :func:`holm` — Holm's step-down adjustment when a sweep makes several pairs.
* :func:`computational_effort` — Koza's (1992) I(M, i, z): individuals to examine
  for a good individual with probability z, from the runs' success points.
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import combinations
from math import ceil, comb, erfc, log, sqrt

EXACT_LIMIT = 200_000  # label splits enumerated exactly: C(20, 10) = 184,756 fits


def _doubled_midranks(values: Sequence[float]) -> list[int]:
    """Twice the mid-rank of each value (1-based), an integer even for ties."""
    order = sorted(range(len(values)), key=values.__getitem__)
    ranks = [0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            ranks[order[k]] = i + j + 2  # 2 * mean of the 1-based ranks i+1 .. j+1
        i = j + 1
    return ranks


def rank_sum_p(a: Sequence[float], b: Sequence[float]) -> float:
    """Two-sided p-value of the rank-sum test that ``a`` and ``b`` come from one distribution."""
    if not a or not b:
        raise ValueError("both samples need at least one value")
    ranks = _doubled_midranks([*a, *b])
    n, k = len(ranks), len(a)
    centre = k * (n + 1)  # twice the expected rank sum of a
    observed = abs(sum(ranks[:k]) - centre)
    splits = comb(n, k)
    if splits <= EXACT_LIMIT:
        extreme = sum(1 for chosen in combinations(ranks, k) if abs(sum(chosen) - centre) >= observed)
        return extreme / splits
    ties = {}
    for r in ranks:
        ties[r] = ties.get(r, 0) + 1
    correction = sum(t**3 - t for t in ties.values()) / (n * (n - 1))
    variance = k * (n - k) / 12 * ((n + 1) - correction)  # of the (undoubled) rank sum
    if variance == 0:
        return 1.0
    return min(1.0, erfc(observed / 2 / sqrt(variance) / sqrt(2)))


def cliffs_delta(a: Sequence[float], b: Sequence[float]) -> float:
    """P(a < b) − P(a > b) over all pairs: +1 when every ``a`` is below every ``b``."""
    if not a or not b:
        raise ValueError("both samples need at least one value")
    score = sum((x < y) - (x > y) for x in a for y in b)
    return score / (len(a) * len(b))


def fisher_p(hits_a: int, n_a: int, hits_b: int, n_b: int) -> float:
    """Two-sided Fisher exact p-value for hits_a of n_a against hits_b of n_b."""
    if not (0 <= hits_a <= n_a and 0 <= hits_b <= n_b) or n_a == 0 or n_b == 0:
        raise ValueError("counts must satisfy 0 <= hits <= n, n > 0")
    total_hits, total = hits_a + hits_b, n_a + n_b
    weight = lambda x: comb(n_a, x) * comb(n_b, total_hits - x)  # integers: no rounding
    observed = weight(hits_a)
    low, high = max(0, total_hits - n_b), min(n_a, total_hits)
    extreme = sum(w for w in map(weight, range(low, high + 1)) if w <= observed)
    return extreme / comb(total, total_hits)


def wilson_interval(successes: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """The Wilson score interval (95 % by default) of ``successes`` out of ``n``."""
    if not 0 <= successes <= n or n == 0:
        raise ValueError("need 0 <= successes <= n and n > 0")
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def holm(pvalues: Sequence[float]) -> list[float]:
    """Holm–Bonferroni adjusted p-values, in the input's order."""
    m = len(pvalues)
    order = sorted(range(m), key=pvalues.__getitem__)
    adjusted = [0.0] * m
    running = 0.0
    for step, i in enumerate(order):
        running = max(running, min(1.0, (m - step) * pvalues[i]))
        adjusted[i] = running
    return adjusted


def computational_effort(successes: Sequence[int | None], z: float = 0.99) -> tuple[int, int] | None:
    """Koza's minimum computational effort over the runs of one setting.

    ``successes`` holds, per run, the individuals examined (M × generations so far)
    when it first reached the goal, or None if it never did.  With P(x) the fraction
    of runs that succeeded by x examined, independent runs needed R(x) =
    ceil(ln(1 − z) / ln(1 − P(x))), and the effort is the least x · R(x).  Returns
    (effort, x) or None when no run succeeded.  It is an estimate: with five runs
    P moves in steps of 0.2.
    """
    if not 0 < z < 1:
        raise ValueError("z must be in (0, 1)")
    reached = sorted(x for x in successes if x is not None)
    best = None
    for point in sorted(set(reached)):
        p = sum(x <= point for x in reached) / len(successes)
        runs = 1 if p >= 1 else ceil(log(1 - z) / log(1 - p))
        if best is None or point * runs < best[0]:
            best = (point * runs, point)
    return best
