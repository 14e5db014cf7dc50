"""ε-lexicase and tournament selection on per-case errors (luxogp.search.selection)."""

import math
import random
from collections import Counter

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from luxogp.search.selection import mad_epsilons, select_lexicase, select_tournament

# --------------------------------------------------------------------------- strategies

# Small integer-valued errors: many ties, and all arithmetic on them is exact.
errors_st = st.integers(1, 4).flatmap(
    lambda m: st.lists(st.lists(st.integers(0, 6).map(float), min_size=m, max_size=m), min_size=1, max_size=8)
)


def reference_lexicase(errors, k, rng, epsilons):
    """The algorithm as written in the brief, literally and slowly."""
    n, m = len(errors), len(errors[0])
    out = []
    for _ in range(k):
        cases = list(range(m))
        rng.shuffle(cases)
        pool = list(range(n))
        for case in cases:
            if len(pool) == 1:
                break
            best = min(errors[i][case] for i in pool)
            pool = [i for i in pool if errors[i][case] <= best + epsilons[case]]
        out.append(pool[rng.randrange(len(pool))])
    return out


def dominates(a, b, eps):
    """a is no worse than b on every case, and better than b by more than eps on at least one."""
    return all(x <= y for x, y in zip(a, b)) and any(x + e < y for x, y, e in zip(a, b, eps))


# --------------------------------------------------------------------------- mad_epsilons


def test_mad_odd_population_by_hand():
    # column 0: median 3, |dev| = 2 1 0 1 97 -> sorted 0 1 1 2 97 -> 1
    # column 1: median 5, |dev| = 5 5 0 0 5  -> sorted 0 0 5 5 5  -> 5
    errors = [[1, 0], [2, 10], [3, 5], [4, 5], [100, 0]]
    assert mad_epsilons(errors) == [1.0, 5.0]


def test_mad_even_population_by_hand():
    # column 0: median (2+4)/2 = 3, |dev| = 2 1 1 7 -> sorted 1 1 2 7 -> (1+2)/2 = 1.5
    # column 1: median (0.5+0.5)/2 = 0.5, |dev| = 0.5 0 0 0.25 -> sorted 0 0 0.25 0.5 -> 0.125
    errors = [[1, 0.0], [2, 0.5], [4, 0.5], [10, 0.75]]
    assert mad_epsilons(errors) == [1.5, 0.125]


def test_mad_single_individual_and_constant_column_are_zero():
    assert mad_epsilons([[3.0, -2.0, 7.5]]) == [0.0, 0.0, 0.0]
    assert mad_epsilons([[1.0, 4.0], [1.0, 5.0], [1.0, 9.0]]) == [0.0, 1.0]


def test_mad_returns_python_floats_for_numpy_input():
    eps = mad_epsilons(np.array([[1, 2], [3, 4], [5, 9]]))
    assert eps == [2.0, 2.0]
    assert all(type(e) is float for e in eps)


@pytest.mark.parametrize("bad", [math.inf, -math.inf, math.nan])
def test_mad_rejects_non_finite(bad):
    with pytest.raises(ValueError, match="finite"):
        mad_epsilons([[1.0, 2.0], [3.0, bad]])


@pytest.mark.parametrize("errors", [[], [[]], [[1.0, 2.0], [3.0]]])
def test_mad_rejects_empty_or_ragged(errors):
    with pytest.raises(ValueError):
        mad_epsilons(errors)


@given(errors_st, st.randoms(use_true_random=False), st.integers(-5, 5), st.sampled_from([1.0, 2.0, 0.5]))
def test_mad_invariances(errors, rnd, shift, scale):
    """Row order does not matter; a shift leaves the MAD alone; a power-of-two scale scales it (all exact)."""
    eps = mad_epsilons(errors)
    assert all(e >= 0.0 for e in eps)
    shuffled = list(errors)
    rnd.shuffle(shuffled)
    assert mad_epsilons(shuffled) == eps
    assert mad_epsilons([[e + shift for e in row] for row in errors]) == eps
    assert mad_epsilons([[e * scale for e in row] for row in errors]) == [e * scale for e in eps]


# --------------------------------------------------------------------------- lexicase: classic properties


def test_exact_lexicase_always_picks_the_unique_best_on_every_case():
    errors = [[3, 4, 5], [2, 9, 1.5], [1, 0, 1], [4, 4, 4]]
    assert select_lexicase(errors, 300, random.Random(0), epsilons=[0.0] * 3) == [2] * 300


def test_exact_lexicase_never_picks_the_worst_everywhere_and_picks_specialists():
    # 0..3 are generalists; 4 is the unique best on case 0 only and has by far the worst mean error;
    # 5 is the worst on every case.
    errors = [
        [5, 2, 3, 4, 2],
        [5, 3, 2, 2, 4],
        [5, 4, 4, 3, 2],
        [5, 2, 4, 2, 3],
        [0, 90, 90, 90, 90],
        [99, 99, 99, 99, 99],
    ]
    picks = Counter(select_lexicase(errors, 3000, random.Random(1), epsilons=[0.0] * 5))
    assert picks[5] == 0
    # 4 wins exactly when case 0 comes first: probability 1/5 (600 expected, sd ~ 22).
    assert 500 < picks[4] < 700
    # tournament on the mean error (large tournaments) never picks the specialist
    means = [sum(row) / len(row) for row in errors]
    assert 4 not in select_tournament(means, 200, random.Random(1), size=100)


def test_large_epsilon_makes_selection_uniform():
    rnd = random.Random(2)
    errors = [[rnd.uniform(0, 10) for _ in range(4)] for _ in range(10)]
    picks = Counter(select_lexicase(errors, 5000, random.Random(3), epsilons=[10.0] * 4))
    assert set(picks) == set(range(10))
    assert all(400 < c < 600 for c in picks.values())  # 500 expected, sd ~ 21


def test_semi_dynamic_best_from_pool_epsilon_from_population():
    """Two cases; mad_epsilons gives eps = [0, 9].

    column 0: 0 0 0 1 2      -> median 0, |dev| 0 0 0 1 2     -> MAD 0
    column 1: 10 16 20 0 1   -> median 10, |dev| 0 6 10 10 9  -> MAD 9

    order (0, 1): case 0 keeps {0, 1, 2}; case 1's best *in the pool* is 10, limit 10 + 9 = 19,
                  keeps {0, 1}.  (Best from the whole population, 0 + 9, would keep nobody;
                  DEAP's dynamic ε, the pool's MAD of 10 16 20 = 4, would give limit 14 and drop 1.)
    order (1, 0): case 1 keeps {3, 4} (<= 0 + 9); case 0's best in the pool is 1, limit 1 + 0, keeps {3}.

    So exactly {0, 1, 3} can be selected; 2 and 4 never.
    """
    errors = [[0, 10], [0, 16], [0, 20], [1, 0], [2, 1]]
    assert mad_epsilons(errors) == [0.0, 9.0]
    picks = Counter(select_lexicase(errors, 2000, random.Random(4)))
    assert set(picks) == {0, 1, 3}
    # order (1, 0) has probability 1/2 and always gives 3; order (0, 1) splits 0 and 1 evenly
    assert 900 < picks[3] < 1100
    assert 400 < picks[0] < 600 and 400 < picks[1] < 600


def test_default_epsilons_are_mad_epsilons():
    rnd = random.Random(5)
    errors = [[rnd.uniform(0, 3) for _ in range(6)] for _ in range(40)]
    assert select_lexicase(errors, 200, random.Random(6)) == select_lexicase(
        errors, 200, random.Random(6), epsilons=mad_epsilons(errors)
    )


# --------------------------------------------------------------------------- lexicase: contract


@settings(max_examples=200)
@given(errors_st, st.integers(0, 20), st.integers(0, 2**32), st.sampled_from(["zero", "mad", "one"]))
def test_lexicase_matches_reference_and_draws_the_same_numbers(errors, k, seed, eps_kind):
    m = len(errors[0])
    eps = {"zero": [0.0] * m, "mad": mad_epsilons(errors), "one": [1.0] * m}[eps_kind]
    rng, ref_rng = random.Random(seed), random.Random(seed)
    got = select_lexicase(errors, k, rng, epsilons=eps)
    assert got == reference_lexicase(errors, k, ref_rng, eps)
    assert rng.getstate() == ref_rng.getstate()  # same random stream consumed: a run can resume from its rng


@settings(max_examples=200)
@given(errors_st, st.integers(0, 2**32), st.booleans())
def test_lexicase_never_selects_a_dominated_individual(errors, seed, exact):
    """Selected individuals are on the (ε-)Pareto front; each is within ε of the population best on some case."""
    m = len(errors[0])
    eps = [0.0] * m if exact else mad_epsilons(errors)
    picks = set(select_lexicase(errors, 30, random.Random(seed), epsilons=eps))
    for i in picks:
        assert not any(dominates(other, errors[i], eps) for other in errors)
        assert any(errors[i][j] <= min(row[j] for row in errors) + eps[j] for j in range(m))


@given(errors_st, st.integers(0, 50), st.integers(0, 2**32))
def test_lexicase_returns_k_indices_in_range(errors, k, seed):
    picks = select_lexicase(errors, k, random.Random(seed))
    assert len(picks) == k
    assert all(type(i) is int and 0 <= i < len(errors) for i in picks)


def test_k_zero_gives_empty_list():
    assert select_lexicase([[1.0], [2.0]], 0, random.Random(0)) == []
    assert select_tournament([1.0, 2.0], 0, random.Random(0), size=3) == []


def test_selection_depends_only_on_the_rng_passed():
    rnd = random.Random(7)
    errors = [[float(rnd.randrange(3)) for _ in range(3)] for _ in range(60)]  # many ties: final pools > 1
    fitness = [sum(row) for row in errors]
    random.seed(1)
    np.random.seed(1)
    lex = select_lexicase(errors, 100, random.Random(8))
    tour = select_tournament(fitness, 100, random.Random(8), size=4)
    random.seed(12345)
    np.random.seed(12345)
    assert select_lexicase(errors, 100, random.Random(8)) == lex
    assert select_tournament(fitness, 100, random.Random(8), size=4) == tour
    # and neither the global random module nor numpy's RNG is drawn from
    global_state, np_state = random.getstate(), np.random.get_state()
    select_lexicase(errors, 100, random.Random(9))
    select_tournament(fitness, 100, random.Random(9), size=4)
    assert random.getstate() == global_state
    assert all(np.array_equal(a, b) for a, b in zip(np.random.get_state(), np_state))


def test_different_seeds_differ():
    rnd = random.Random(10)
    errors = [[rnd.uniform(0, 5) for _ in range(8)] for _ in range(60)]
    assert select_lexicase(errors, 50, random.Random(1)) != select_lexicase(errors, 50, random.Random(2))


def test_lexicase_accepts_numpy_errors():
    rnd = random.Random(11)
    rows = [[rnd.uniform(0, 5) for _ in range(5)] for _ in range(30)]
    assert select_lexicase(np.array(rows), 50, random.Random(3)) == select_lexicase(rows, 50, random.Random(3))


@pytest.mark.parametrize(
    ("errors", "kwargs"),
    [
        ([], {}),
        ([[]], {}),
        ([[1.0, 2.0], [1.0]], {}),
        ([[1.0, math.nan], [1.0, 2.0]], {"epsilons": [0.0, 0.0]}),
        ([[1.0, math.inf], [1.0, 2.0]], {}),
        ([[1.0, 2.0], [1.0, 3.0]], {"epsilons": [0.0]}),
        ([[1.0, 2.0], [1.0, 3.0]], {"epsilons": [0.0, -1.0]}),
        ([[1.0, 2.0], [1.0, 3.0]], {"epsilons": [0.0, math.nan]}),
        ([[1.0, 2.0], [1.0, 3.0]], {"k": -1}),
    ],
)
def test_lexicase_rejects_bad_input(errors, kwargs):
    k = kwargs.pop("k", 3)
    with pytest.raises(ValueError):
        select_lexicase(errors, k, random.Random(0), **kwargs)


# --------------------------------------------------------------------------- tournament


def test_tournament_size_one_is_uniform_random():
    fitness = [float(i) for i in range(8)]
    picks = select_tournament(fitness, 8000, random.Random(12), size=1)
    # exactly one randrange per event, so the picks are the raw draws
    draws = random.Random(12)
    assert picks == [draws.randrange(8) for _ in range(8000)]
    assert all(850 < c < 1150 for c in Counter(picks).values())  # 1000 expected, sd ~ 30


def test_tournament_of_the_whole_population_usually_finds_the_unique_best():
    fitness = [5.0, 3.0, 0.5, 4.0, 9.0]
    # size = population size draws with replacement, so the best is not certain to be drawn ...
    picks = select_tournament(fitness, 1000, random.Random(13), size=5)
    assert Counter(picks).most_common(1)[0][0] == 2
    # ... but with a large tournament it is (the chance to miss it, (4/5)**200, is negligible)
    assert select_tournament(fitness, 200, random.Random(13), size=200) == [2] * 200


def test_tournament_winner_is_the_best_drawn_ties_to_the_first():
    fitness = [1.0, 0.0, 0.0, 1.0, 0.0, 2.0]
    rng, draws = random.Random(14), random.Random(14)
    picks = select_tournament(fitness, 500, rng, size=3)
    for pick in picks:
        aspirants = [draws.randrange(len(fitness)) for _ in range(3)]
        best = min(fitness[a] for a in aspirants)
        assert pick == next(a for a in aspirants if fitness[a] == best)
    assert rng.getstate() == draws.getstate()
    assert {1, 2, 4} <= set(picks)  # the tied best are all reachable, chosen by draw order


def test_tournament_all_tied_returns_the_first_drawn():
    picks = select_tournament([1.0] * 6, 300, random.Random(15), size=4)
    draws = random.Random(15)
    expected = []
    for _ in range(300):
        aspirants = [draws.randrange(6) for _ in range(4)]
        expected.append(aspirants[0])
    assert picks == expected


@pytest.mark.parametrize(
    ("fitness", "k", "size"),
    [([], 1, 2), ([1.0, math.nan], 1, 2), ([1.0, math.inf], 1, 2), ([1.0], 1, 0), ([1.0], -1, 2)],
)
def test_tournament_rejects_bad_input(fitness, k, size):
    with pytest.raises(ValueError):
        select_tournament(fitness, k, random.Random(0), size=size)


def test_tournament_draws_what_deaps_seltournament_drew_under_the_runs_stream():
    """Runs from before selection became a registry (DEAP's selTournament) evolve the same today."""
    from deap import tools

    from luxogp.gp.rng import stream
    from luxogp.search.evolve import Fitness

    class Ind(list):
        def __init__(self, value):
            super().__init__()
            self.fitness = Fitness()
            self.fitness.values = (value,)

    rnd = random.Random(11)
    population = [Ind(float(rnd.choice([0.5, 1.0, 1.5, rnd.random() * 3]))) for _ in range(60)]  # with ties
    with stream(random.Random(5)):
        deap_picks = [id(p) for p in tools.selTournament(population, 200, tournsize=6)]
    fitness = [p.fitness.values[0] for p in population]
    ours = [id(population[i]) for i in select_tournament(fitness, 200, random.Random(5), 6)]
    assert ours == deap_picks
