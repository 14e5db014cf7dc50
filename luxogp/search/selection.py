"""Parent selection on per-case errors (lower is better): ε-lexicase and tournament.

Lexicase selection filters the population case by case in a random order, so
specialists that solve a few cases well survive alongside generalists.  On
continuous errors exact lexicase rarely sees ties, so :func:`select_lexicase`
implements *semi-dynamic* ε-lexicase (La Cava, Helmuth, Spector & Moore, "A
probabilistic and multi-objective analysis of lexicase selection and
ε-lexicase selection", Evolutionary Computation 27(3), 2019): the best error is
taken from the current pool, ε per case is the whole population's median
absolute deviation, fixed for the generation.  DEAP's
``selAutomaticEpsilonLexicase`` is the *dynamic* variant (ε and best both from
the pool, with ``np.median``) and draws from the global ``random``, so it is not used.

Every random choice comes from the ``random.Random`` passed in, and all
arithmetic is plain Python floats (sorting, comparisons, one addition or
halving), so the selections are the same bits on every CPU (see :mod:`luxogp.core.exact`).
"""

from __future__ import annotations

import bisect
import itertools
import math
import operator
import random
from collections.abc import Sequence
from typing import Any

from luxogp.core.exact import median

__all__ = ["lexicase", "mad_epsilons", "proportionate", "select_lexicase", "select_proportionate",
           "select_tournament", "tournament"]


def _columns(errors: Sequence[Sequence[float]]) -> list[list[float]]:
    """The errors as one list of floats per case; ValueError if empty, ragged or not finite."""
    rows = [[float(e) for e in row] for row in errors]
    if not rows:
        raise ValueError("no individuals to select from")
    n_cases = len(rows[0])
    if n_cases < 1:
        raise ValueError("each individual needs at least one case error")
    for i, row in enumerate(rows):
        if len(row) != n_cases:
            raise ValueError(f"individual {i} has {len(row)} case errors, individual 0 has {n_cases}")
        for j, e in enumerate(row):
            if not math.isfinite(e):
                raise ValueError(f"error of individual {i} on case {j} is {e!r}; replace failures by a finite penalty")
    return [list(col) for col in zip(*rows)]


def _count(k: int) -> int:
    k = operator.index(k)
    if k < 0:
        raise ValueError(f"cannot select {k} individuals")
    return k


def _mad(col: list[float]) -> float:
    centre = median(col)
    return median([abs(e - centre) for e in col])


def mad_epsilons(errors: Sequence[Sequence[float]]) -> list[float]:
    """Per case j, ``median_i |e_ij - median_i e_ij|`` over the population (exact medians).

    ValueError if the population is empty, the rows differ in length or any error is not finite.
    """
    eps = [_mad(col) for col in _columns(errors)]
    for j, e in enumerate(eps):
        if not math.isfinite(e):  # only by overflow, with errors near the float range
            raise ValueError(f"median absolute deviation of case {j} overflows; use a smaller penalty")
    return eps


def select_lexicase(
    errors: Sequence[Sequence[float]],
    k: int,
    rng: random.Random,
    epsilons: Sequence[float] | None = None,
) -> list[int]:
    """``k`` indices into ``errors`` (with repetition) chosen by semi-dynamic ε-lexicase.

    ``errors[i][j]`` is individual i's error on case j.  ``epsilons`` defaults to
    :func:`mad_epsilons` of ``errors``; all zeros gives exact lexicase.  Each event
    draws ``rng.shuffle`` of the case order, then ``rng.randrange`` among the
    survivors (kept in ascending index order), and nothing else.
    """
    k = _count(k)
    cols = _columns(errors)
    n_cases, n = len(cols), len(cols[0])
    if epsilons is None:
        eps = [_mad(col) for col in cols]
    else:
        eps = [float(e) for e in epsilons]
        if len(eps) != n_cases:
            raise ValueError(f"{len(eps)} epsilons for {n_cases} cases")
    for j, e in enumerate(eps):
        if not (math.isfinite(e) and e >= 0.0):
            raise ValueError(f"epsilon of case {j} is {e!r}; it must be finite and >= 0")

    everyone = list(range(n))
    # The survivors of the first case depend on that case only: computed once per case, on first use.
    first: list[list[int] | None] = [None] * n_cases
    selected: list[int] = []
    for _ in range(k):
        order = list(range(n_cases))
        rng.shuffle(order)
        case = order[0]
        pool = first[case]
        if pool is None:
            col = cols[case]
            limit = min(col) + eps[case]
            pool = first[case] = [i for i in everyone if col[i] <= limit]
        for case in order[1:]:
            if len(pool) == 1:
                break
            col = cols[case]
            limit = min([col[i] for i in pool]) + eps[case]
            pool = [i for i in pool if col[i] <= limit]
        selected.append(pool[rng.randrange(len(pool))])
    return selected


def select_tournament(fitness: Sequence[float], k: int, rng: random.Random, size: int) -> list[int]:
    """``k`` winners of tournaments of ``size`` indices drawn with ``rng.randrange`` (with replacement).

    The lowest fitness wins; a tie goes to the aspirant drawn first.
    """
    k = _count(k)
    size = operator.index(size)
    if size < 1:
        raise ValueError(f"tournament size must be >= 1, not {size}")
    values = [float(f) for f in fitness]
    if not values:
        raise ValueError("no individuals to select from")
    for i, f in enumerate(values):
        if not math.isfinite(f):
            raise ValueError(f"fitness of individual {i} is {f!r}; replace failures by a finite penalty")
    n = len(values)
    draw = rng.randrange
    selected: list[int] = []
    for _ in range(k):
        best = draw(n)
        best_value = values[best]
        for _ in range(size - 1):
            i = draw(n)
            if values[i] < best_value:
                best, best_value = i, values[i]
        selected.append(best)
    return selected


# --------------------------------------------------------------------------- the registered methods
#
# A selection method (luxogp.registry.selections) is ``method(population, k, run)`` -> k parents, where
# ``run`` is the luxogp.search.evolve.Evolution breeding: ``run.rng`` is the only random stream it may draw
# from, ``run.cfg`` the gp section, ``run.case_errors(population)`` lexicase's per-case errors.


def tournament(population: list, k: int, run: Any) -> list:
    """The best of ``gp.tournament_size`` drawn with replacement, k times."""
    fitness = [ind.fitness.values[0] for ind in population]
    return [population[i] for i in select_tournament(fitness, k, run.rng, run.cfg.tournament_size)]


def proportionate(population: list, k: int, run: Any) -> list:
    return select_proportionate(population, k, run.rng)


def lexicase(population: list, k: int, run: Any) -> list:
    errors, eps = run.case_errors(population)
    return [population[i] for i in select_lexicase(errors, k, run.rng, eps)]


def select_proportionate(population: list, k: int, rng: random.Random) -> list:
    """Fitness-proportionate (roulette) selection on Koza's adjusted fitness 1 / (1 + f)."""
    adjusted = [1.0 / (1.0 + max(ind.fitness.values[0], 0.0)) for ind in population]
    cumulative = list(itertools.accumulate(adjusted))  # in order, in plain floats
    total = cumulative[-1]
    draw = rng.random
    return [population[min(bisect.bisect_left(cumulative, draw() * total), len(population) - 1)]
            for _ in range(k)]
