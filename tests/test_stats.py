"""The sweep statistics are exact: checked against hand counts and a brute-force enumeration."""

from itertools import permutations

import pandas as pd
import pytest
from hypothesis import given
from hypothesis import strategies as st

from luxogp.analysis import stats
from luxogp.analysis.stats import cliffs_delta, computational_effort, fisher_p, holm, rank_sum_p
from luxogp.sweep import compare


def brute_rank_sum_p(a, b):
    """Every ordering of the pooled labels, ranks from pandas: a different road to the same p."""
    pooled = pd.Series([*a, *b]).rank(method="average").tolist()
    k = len(a)
    centre = k * (len(pooled) + 1) / 2
    observed = abs(sum(pooled[:k]) - centre)
    sums = [abs(sum(p[:k]) - centre) for p in permutations(pooled)]
    return sum(s >= observed - 1e-9 for s in sums) / len(sums)


def test_fully_separated_five_against_five():
    # Only the two extreme splits of C(10, 5) = 252 are as far from the centre.
    assert rank_sum_p([1, 2, 3, 4, 5], [6, 7, 8, 9, 10]) == pytest.approx(2 / 252)
    assert rank_sum_p([0.1, 0.2], [0.3, 0.4]) == pytest.approx(2 / 6)


def test_identical_samples_are_no_evidence():
    assert rank_sum_p([1.0, 1.0, 1.0], [1.0, 1.0]) == 1.0
    assert rank_sum_p([1, 2, 3], [1, 2, 3]) == 1.0


@pytest.mark.parametrize("a, b", [
    ([0.36, 1.79, 1.73], [1.49, 1.61]),
    ([1, 1, 2, 3], [2, 2, 4]),          # ties across the samples
    ([5.0], [1.0, 2.0, 3.0, 4.0]),
    ([0.5, 0.5], [0.5, 0.7, 0.1]),
])
def test_rank_sum_matches_brute_force(a, b):
    assert rank_sum_p(a, b) == pytest.approx(brute_rank_sum_p(a, b))


@given(st.lists(st.integers(0, 6), min_size=1, max_size=4), st.lists(st.integers(0, 6), min_size=1, max_size=4))
def test_rank_sum_is_symmetric_and_rank_invariant(a, b):
    p = rank_sum_p(a, b)
    assert 0 < p <= 1
    assert rank_sum_p(b, a) == pytest.approx(p)
    assert rank_sum_p([3 * x + 7 for x in a], [3 * x + 7 for x in b]) == pytest.approx(p)  # ranks only


def test_normal_approximation_past_the_exact_limit(monkeypatch):
    a = [0.1, 0.4, 0.5, 0.9, 1.2, 1.3, 1.6, 2.0, 2.2, 2.5]
    b = [0.7, 1.1, 1.5, 1.8, 1.9, 2.4, 2.6, 2.8, 3.0, 3.3]
    exact = rank_sum_p(a, b)
    monkeypatch.setattr(stats, "EXACT_LIMIT", 10)
    assert rank_sum_p(a, b) == pytest.approx(exact, abs=0.02)
    assert rank_sum_p([1.0] * 4, [1.0] * 4) == 1.0


def test_cliffs_delta():
    assert cliffs_delta([1, 2], [3, 4]) == 1.0
    assert cliffs_delta([3, 4], [1, 2]) == -1.0
    assert cliffs_delta([1, 3], [2, 2]) == 0.0
    assert cliffs_delta([1, 2], [2, 3]) == pytest.approx(0.75)  # pairs: +1, +1, 0, +1


def test_fisher_exact():
    # The lady tasting tea, 3 of 4 against 1 of 4: (1 + 16 + 16 + 1) / 70.
    assert fisher_p(3, 4, 1, 4) == pytest.approx(34 / 70)
    assert fisher_p(5, 5, 0, 5) == pytest.approx(2 / 252)
    assert fisher_p(1, 5, 1, 5) == 1.0
    with pytest.raises(ValueError):
        fisher_p(6, 5, 0, 5)


def test_holm():
    assert holm([0.01, 0.04, 0.03]) == pytest.approx([0.03, 0.06, 0.06])
    assert holm([0.5, 0.9]) == [1.0, 1.0]
    assert holm([]) == []


def test_compare_pairs_values_with_several_seeds():
    rows = [(0, "a", s, f, g) for s, f, g in [(1, 0.3, 100), (2, 0.4, 200), (3, 0.2, 300)]]
    rows += [(1, "b", s, f, None) for s, f in [(1, 1.5), (2, 1.7), (3, 1.6)]]
    rows += [(2, "c", 1, 0.1, 50)]  # one seed: left out of the pairs
    summary = pd.DataFrame(rows, columns=["order", "value", "seed", "best_of_run_fitness",
                                          "examined_to_good_full_phase"])
    table = compare(summary)
    assert len(table) == 1
    row = table.iloc[0]
    assert (row["first"], row["second"]) == ("a", "b")
    assert row["delta"] == 1.0 and row["p_fitness"] == pytest.approx(2 / 20)
    assert (row["good_first"], row["good_second"]) == (3, 0) and row["p_good"] == pytest.approx(2 / 20)
    assert compare(summary[summary["value"] != "b"]).empty


def test_computational_effort():
    # P = 1/4 by 1,000 examined: R = ceil(ln 0.01 / ln 0.75) = 17; P = 1/2 by 2,000: R = 7.
    assert computational_effort([1000, 2000, None, None]) == (14000, 2000)
    assert computational_effort([3000, 3000]) == (3000, 3000)  # every run succeeds: one run is enough
    assert computational_effort([None, None]) is None
    assert computational_effort([500, None], z=0.5) == (500, 500)
    with pytest.raises(ValueError):
        computational_effort([1], z=1.0)
