"""Constant tuning: sep-CMA-ES in plain floats, and its place at the end of a run."""

from __future__ import annotations

import random

import pandas as pd
import pytest
from helpers import tiny_config

import luxogp
from luxogp.gp.tree import Const, Op, Var
from luxogp.search.tune import SepCMA, constants, tune, with_constants

TREES = ((Op("+", 2), Const(2.0), Op("*", 2), Var("t"), Const(-3.5)), (Const(7.0),))


def test_constants_in_prefix_order_and_back():
    assert constants(TREES) == [2.0, -3.5, 7.0]
    changed = with_constants(TREES, [1.0, 2.0, 3.0])
    assert constants(changed) == [1.0, 2.0, 3.0] and changed[0][0] == Op("+", 2) and changed[0][3] == Var("t")
    with pytest.raises(ValueError):
        with_constants(TREES, [1.0, 2.0, 3.0, 4.0])


def sphere(point):
    return sum((x - 0.25 * i) ** 2 for i, x in enumerate(point))


def test_sep_cma_minimises_a_quadratic_and_repeats_itself():
    def run(seed):
        es = SepCMA([3.0] * 8, [1.0] * 8, 0.5, random.Random(seed))
        for _ in range(150):
            points = es.ask()
            es.tell([sphere(p) for p in points])
        return es.mean

    assert sphere(run(1)) < 1e-8
    assert run(1) == run(1) and run(1) != run(2)


def test_tune_is_never_worse_and_keeps_to_its_candidates():
    calls = []

    def objective(batch):
        calls.append(len(batch))
        return [abs(c[0][1].value - 5.0) + abs(c[0][4].value + 1.0) for c in batch]

    trees, value = tune(TREES, objective, 60, random.Random(3), sigma=0.5)
    assert value < abs(2.0 - 5.0) + abs(-3.5 + 1.0)
    assert calls[0] == 1 and sum(calls[1:]) <= 60
    assert objective([trees]) == [value]
    untouched, same = tune(((Var("t"),),), lambda b: [1.0] * len(b), 60, random.Random(3))
    assert untouched == ((Var("t"),),) and same == 1.0


TUNED = {"gp.population": 10, "gp.generations": 3, "task.duration": 0.4, "gp.tune_top": 2,
         "gp.tune_simulations": 40}


def test_a_tuned_run_counts_its_cases_and_is_the_same_with_two_workers(tmp_path):
    plain = luxogp.run(tiny_config(**{**TUNED, "gp.tune_top": 0}), write=False)
    one = luxogp.run(tiny_config(**TUNED), out=tmp_path / "one")
    two = luxogp.run(tiny_config(workers=2, **TUNED), out=tmp_path / "two")
    pd.testing.assert_frame_equal(one.log.drop(columns="wall_s"), two.log.drop(columns="wall_s"), check_exact=True)
    for name in ("best_controller.sexp", "best_cases.csv"):
        assert (tmp_path / "one" / name).read_bytes() == (tmp_path / "two" / name).read_bytes()
    extra = one.log["simulations"].iloc[-1] - plain.log["simulations"].iloc[-1]
    assert 0 < extra <= 40 + 3 * 2  # the candidates, and the contenders scored once more
    assert one.log["best_of_run"].iloc[-1] <= plain.log["best_of_run"].iloc[-1]
    assert one.log.iloc[:-1].drop(columns="wall_s").equals(plain.log.iloc[:-1].drop(columns="wall_s"))


def test_tune_simulations_must_fit_in_the_budget():
    from luxogp.errors import ConfigError

    with pytest.raises(ConfigError, match="tune_simulations"):
        tiny_config(**{"gp.tune_top": 1, "gp.tune_simulations": 500, "gp.max_simulations": 400})


def stepped(result, radius, weight):
    """A run's best under a step at the X: its fitness over the training goals plus weight per miss."""
    cases = result.best_cases
    return cases["fitness"].mean() + weight * (cases["final_distance"] > radius).mean()


def test_tuning_with_its_own_step_at_the_x_leaves_the_search_alone():
    # tiny cases end 5-10 cm from the goal, so a 5 cm radius sets some candidates apart (no validation
    # goals here: the choice among the tuned is made on the training goals the best's cases report)
    radius = {"fitness.miss_radius": 0.05}
    plain = luxogp.run(tiny_config(**{**TUNED, **radius, "gp.tune_top": 0}), write=False)
    tuned = luxogp.run(tiny_config(**{**TUNED, **radius}), write=False)
    step = luxogp.run(tiny_config(**{**TUNED, **radius, "gp.tune_miss_weight": 5.0}), write=False)
    evolution = step.log.iloc[:-1].drop(columns="wall_s")
    assert evolution.equals(tuned.log.iloc[:-1].drop(columns="wall_s"))
    assert evolution.equals(plain.log.iloc[:-1].drop(columns="wall_s"))
    assert step.controller.trees != tuned.controller.trees  # the step changed what tuning kept
    # the choice is made with the step: never worse by it than the untuned best, which is a contender
    assert stepped(step, 0.05, 5.0) <= stepped(plain, 0.05, 5.0)
    assert stepped(step, 0.05, 5.0) < stepped(tuned, 0.05, 5.0)
    # the log keeps the run's own fitness (no step), comparable with the generations before
    assert step.log["best_of_run"].iloc[-1] == pytest.approx(step.best_cases["fitness"].mean())


def test_tune_miss_weight_needs_tuning():
    from luxogp.errors import ConfigError

    with pytest.raises(ConfigError, match="tune_miss_weight"):
        tiny_config(**{"gp.tune_top": 0, "gp.tune_miss_weight": 1.0})
