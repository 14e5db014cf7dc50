"""The reliability levers: case pools and down-sampling, validation, lexicase, standing, the new log columns."""

from __future__ import annotations

import random

import numpy as np
import pandas as pd
import pytest
from helpers import ROOT, tiny_config

import luxogp
from luxogp.analysis.evaluate import is_robust
from luxogp.analysis.stats import wilson_interval
from luxogp.api import resume_run
from luxogp.config import FitnessConfig
from luxogp.errors import ConfigError, Interrupted
from luxogp.search.cache import CaseCache
from luxogp.search.evolve import lexicase_errors
from luxogp.tasks import Case
from luxogp.tasks.cases import CaseSchedule, case_schedule
from luxogp.tasks.fitness import case_fitness
from luxogp.tasks.hop import CASE_COLUMNS, COL

#: down-sampled, resampled every 2 generations, validated, lexicase
LEVERS = {"cases.count": 6, "cases.subset": 2, "cases.resample_every": 2, "cases.sampling": "stratified",
          "cases.validation": 3, "cases.validate_top": 2, "gp.selection": "lexicase", "fitness.must_stand": True,
          "gp.population": 10, "gp.generations": 4, "task.duration": 0.4}


# --------------------------------------------------------------------------- the schedule


def test_subsets_take_one_goal_per_stratum_and_change_every_block():
    pool = tuple(Case((0.05 + 0.05 * i,)) for i in range(12))
    schedule = CaseSchedule(pool, subset=4, resample_every=3, seed=7)
    subsets = [schedule.training(g) for g in range(12)]
    for subset in subsets:
        assert len(subset) == 4
        for k, goal in enumerate(subset):  # the k-th goal comes from the k-th quarter of the sorted pool
            assert pool.index(goal) // 3 == k
    assert subsets[0] == subsets[1] == subsets[2] and subsets[3] == subsets[4] == subsets[5]
    assert len({subsets[b * 3] for b in range(4)}) > 1  # new draws
    assert schedule.training(5) == CaseSchedule(pool, 4, 3, seed=7).training(5)  # no state: a resume draws the same
    assert CaseSchedule(pool, 4, 3, seed=8).training(0) != subsets[0] or CaseSchedule(pool, 4, 3, 8).training(3) \
        != subsets[3]


def test_without_subset_every_generation_sees_the_whole_pool():
    schedule = CaseSchedule.fixed([0.1, 0.3, 0.5])
    assert all(schedule.training(g) == tuple(Case((g,)) for g in (0.1, 0.3, 0.5)) for g in range(5))
    assert schedule.validation == ()


def test_validation_goals_are_their_own_stream_and_cover_the_range(tiny):
    cfg = tiny(**{"cases.count": 8, "cases.validation": 5, "cases.goal_range": [0.05, 0.60]}).cases
    schedule = case_schedule(cfg, seed=3)
    assert len(schedule.validation) == 5 and not set(schedule.validation) & set(schedule.pool)
    width = 0.55 / 5
    assert all(0.05 + i * width <= v.goal <= 0.05 + (i + 1) * width for i, v in enumerate(schedule.validation))
    assert case_schedule(cfg, seed=3) == schedule and case_schedule(cfg, seed=4).validation != schedule.validation


def test_subset_larger_than_the_pool_is_a_config_error():
    with pytest.raises(ConfigError, match="subset"):
        tiny_config(**{"cases.count": 3, "cases.subset": 4})


# --------------------------------------------------------------------------- the cache


def rows(goals, main=0.5):
    out = np.zeros((len(goals), len(CASE_COLUMNS)))
    out[:, COL["goal"]] = goals
    out[:, COL["main"]] = main
    return out


def test_the_cache_adds_goals_to_known_individuals_and_keeps_the_order():
    def cases(*goals):
        return tuple(Case((g,)) for g in goals)

    cache = CaseCache()
    cache.add("a", rows([0.1, 0.2]))
    assert cache.missing("a", cases(0.1, 0.2, 0.3)) == cases(0.3) and cache.missing("b", cases(0.1)) == cases(0.1)
    cache.add("a", rows([0.3], main=0.7))
    np.testing.assert_array_equal(cache.get("a", cases(0.3, 0.1))[:, COL["main"]], [0.7, 0.5])
    assert len(cache) == 2 and cache.individuals() == 1
    replayed = CaseCache(cache.added)
    np.testing.assert_array_equal(replayed.get("a", cases(0.1, 0.2, 0.3)), cache.get("a", cases(0.1, 0.2, 0.3)))


# --------------------------------------------------------------------------- standing on the X


def case(goal=0.3, final=0.01, fall=0.0, speed=0.0):
    row = rows([goal])[0]
    row[COL["final_distance"]], row[COL["main"]] = final, final / 0.1
    row[COL["fall"]], row[COL["end_speed"]] = fall, speed
    return row


def test_must_stand_a_lunge_near_the_x_cannot_outrank_a_hop_that_stands_short():
    lunge, sliding, short = case(final=0.005, fall=1.0), case(final=0.002, speed=0.3), case(final=0.2)
    plain, standing = FitnessConfig(), FitnessConfig(must_stand=True)
    assert case_fitness([lunge], plain, 0.0)[0] < case_fitness([short], plain, 0.0)[0]  # as before: it wins
    for unstable in (lunge, sliding):
        assert case_fitness([unstable], standing, 0.0)[0] > case_fitness([short], standing, 0.0)[0]
        assert case_fitness([unstable], standing, 1.0)[0] > case_fitness([short], standing, 1.0)[0]
    assert case_fitness([short], standing, 1.0) == case_fitness([short], plain, 1.0)  # standing: unchanged


def test_miss_weight_puts_a_step_at_the_x_and_leaves_the_default_fitness_as_it_was():
    on, edge, short, far = case(final=0.014), case(final=0.015), case(final=0.016), case(final=0.2)
    plain, stepped = FitnessConfig(), FitnessConfig(miss_weight=1.0)
    for phi in (0.0, 1.0):
        assert case_fitness([on, edge], stepped, phi) == case_fitness([on, edge], plain, phi)  # on the X: as before
        assert case_fitness([short, far], stepped, phi) == [v + 1.0 for v in case_fitness([short, far], plain, phi)]
    assert case_fitness([short], stepped, 1.0)[0] > case_fitness([on], stepped, 1.0)[0] + 1.0
    # the radius is the config's, and a failed case (no final distance) misses
    assert case_fitness([short], FitnessConfig(miss_weight=1.0, miss_radius=0.02), 1.0) == \
        case_fitness([short], plain, 1.0)
    failed = case(final=0.014)
    failed[COL["failed"]], failed[COL["main"]] = 1.0, 100.0
    assert case_fitness([failed], stepped, 0.0)[0] == 101.0
    # with must_stand the step is judged on where the case ended, not on the score it is given
    lunge = case(final=0.005, fall=1.0)
    both = FitnessConfig(miss_weight=1.0, must_stand=True)
    assert case_fitness([lunge], both, 0.0) == case_fitness([lunge], FitnessConfig(must_stand=True), 0.0)
    with pytest.raises(ConfigError, match="fitness.miss_weight"):
        tiny_config(**{"fitness.miss_weight": -1.0})


def test_a_run_with_a_step_at_the_x_is_the_same_with_two_workers_and_after_a_resume(tmp_path):
    from helpers import assert_same_with_two_workers_and_after_a_resume

    settings = {"fitness.miss_weight": 1.0, "fitness.miss_radius": 0.05}
    one = assert_same_with_two_workers_and_after_a_resume(settings, tmp_path)
    cases = pd.read_csv(one / "best_cases.csv")
    plain = case_fitness(cases[list(CASE_COLUMNS)].to_numpy(), FitnessConfig(), 1.0)
    missed = (cases["final_distance"] > 0.05).to_numpy()
    assert missed.any() and not missed.all()
    assert cases["fitness"].tolist() == pytest.approx([v + m for v, m in zip(plain, missed, strict=True)], rel=1e-12)


def test_lexicase_errors_are_fitness_then_falls_then_moving_on():
    cases = np.stack([case(fall=1.0), case(goal=0.5, final=0.1)])
    cases[1, COL["still"]] = 0.4
    errors = lexicase_errors(cases, FitnessConfig(), 0.5)
    assert errors[:2] == case_fitness(cases, FitnessConfig(), 0.5)
    assert errors[2:] == [1.0, 0.0, 0.0, 0.4]


# --------------------------------------------------------------------------- runs with the levers


@pytest.fixture(scope="module")
def lever_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("levers") / "run"
    luxogp.run(tiny_config(**LEVERS), out=out)
    return out


def test_a_run_with_every_lever_logs_its_budget_and_diversity(lever_run):
    log = pd.read_csv(lever_run / "log.csv")
    schedule = case_schedule(tiny_config(**LEVERS).cases, 1)
    for column in ("simulations", "distinct", "best_validation", "best_of_run", "best_of_run_generation"):
        assert column in log
    # each generation: at most 2 training goals per new individual, 3 validation goals for at most 2 individuals
    assert (log["simulations"] <= 2 * log["simulated"] + 3 * 2).all() and log["simulations"].iloc[0] >= 2 * 10
    assert log["best_validation"].notna().all()
    assert log["best_of_run"].is_monotonic_decreasing and log["best_of_run"].iloc[-1] == log["best_validation"].min()
    cases = pd.read_csv(lever_run / "best_cases.csv")
    assert tuple(cases["goal"]) == tuple(c.goal for c in schedule.pool)  # the best is reported on every training goal


def test_a_lever_run_is_the_same_with_two_workers_and_after_a_resume(lever_run, tmp_path):
    two = tmp_path / "two"
    luxogp.run(tiny_config(workers=2, **LEVERS), out=two)
    stopped = tmp_path / "stopped"
    calls = iter(range(100))
    with pytest.raises(Interrupted):
        luxogp.run(tiny_config(**LEVERS), out=stopped, stop=lambda: next(calls) == 2)
    resume_run(stopped)
    for other in (two, stopped):
        log_a, log_b = (pd.read_csv(d / "log.csv").drop(columns="wall_s") for d in (lever_run, other))
        pd.testing.assert_frame_equal(log_a, log_b, check_exact=True)
        for name in ("best_controller.sexp", "best_cases.csv", "cache.jsonl"):
            assert (lever_run / name).read_bytes() == (other / name).read_bytes(), (other.name, name)


def test_down_sampling_simulates_only_the_goals_an_individual_has_not_met():
    out = luxogp.run(tiny_config(**{**LEVERS, "gp.selection": "tournament", "cases.validation": 0,
                                    "gp.crossover_rate": 0.0}), write=False)
    # reproduction only: after generation 0 no new individual, so only goals new to known ones cost anything
    log = out.log
    assert (log["simulated"].iloc[1:] <= log["simulated"].iloc[0]).all()
    assert log.loc[1, "simulations"] == 0  # generation 1 reuses generation 0's subset (resample_every 2)


# --------------------------------------------------------------------------- the target and its statistics


def test_robust_needs_error_end_of_case_hits_and_few_falls():
    good = {"goals": 20, "mean_final_error_m": 0.02, "within_tolerance_at_end": 10, "falls": 2}
    assert is_robust(good)
    assert not is_robust({**good, "mean_final_error_m": 0.031})
    assert not is_robust({**good, "within_tolerance_at_end": 9})
    assert not is_robust({**good, "falls": 3})


def test_wilson_interval():
    low, high = wilson_interval(0, 5)
    assert low == 0.0 and high == pytest.approx(0.4345, abs=1e-4)
    low, high = wilson_interval(4, 5)
    assert low == pytest.approx(0.3755, abs=1e-4) and high == pytest.approx(0.9638, abs=1e-4)
    with pytest.raises(ValueError):
        wilson_interval(3, 2)


def test_lexicase_draws_only_from_the_runs_stream():
    a = luxogp.run(tiny_config(**{**LEVERS, "cases.validation": 0}), write=False)
    random.seed(12345)  # the global stream must not matter
    b = luxogp.run(tiny_config(**{**LEVERS, "cases.validation": 0}), write=False)
    pd.testing.assert_frame_equal(a.log.drop(columns="wall_s"), b.log.drop(columns="wall_s"), check_exact=True)


def test_a_simulation_budget_ends_the_run_and_a_resume_keeps_to_it(tmp_path):
    budget = {**LEVERS, "gp.generations": 50, "gp.max_simulations": 60}
    whole = luxogp.run(tiny_config(**budget), out=tmp_path / "whole")
    spent = whole.log["simulations"].cumsum()
    assert spent.iloc[-1] >= 60 and spent.iloc[-2] < 60 and len(whole.log) < 50
    stopped = tmp_path / "stopped"
    with pytest.raises(Interrupted):
        luxogp.run(tiny_config(**budget), out=stopped, stop=lambda: True)
    resumed = resume_run(stopped)
    pd.testing.assert_frame_equal(whole.log.drop(columns="wall_s"), resumed.log.drop(columns="wall_s"),
                                  check_exact=True)


def test_robust_table_reapplies_todays_target_to_published_sweeps():
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    sweeps = root / "docs" / "results" / "sweeps"
    proc = subprocess.run([sys.executable, str(root / "tools" / "robust_table.py"), str(sweeps / "generations"),
                           "--baseline", str(sweeps / "table1_vs_tuned"), "--baseline-value", "tuned"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[2].startswith("| baseline: tuned | 5 | 0/5 | 0%–43% |")
    g50 = next(line for line in lines if line.startswith("| generations: 50 |"))
    assert "| 1/1 |" in g50  # the one run that meets the target, by today's rule too


def test_goal_jitter_shows_a_published_controller_ending_centimetres_apart_for_goals_a_micrometre_apart():
    import subprocess
    import sys
    from pathlib import Path

    from luxogp.analysis.evaluate import evaluate

    root = Path(__file__).resolve().parent.parent
    controller = root / "docs" / "results" / "pace_seed5.sexp"
    proc = subprocess.run([sys.executable, str(root / "tools" / "goal_jitter.py"), str(controller),
                           "--goals", "0.1,0.3", "--repeats", "2"], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    rows = [line for line in proc.stdout.splitlines() if line.startswith("| 1 + ")]
    assert len(rows) == 2 and proc.stdout.rstrip().endswith("robust on 1 of 2 sets of goals")
    unmoved = evaluate(controller, [0.1, 0.3]).summary  # the first row is luxogp evaluate's
    assert f"| {100 * unmoved['mean_final_error_m']:.2f} / " in rows[0]
    moved = evaluate(controller, [0.1 * (1 + 1e-6), 0.3 * (1 + 1e-6)]).summary
    assert abs(moved["max_final_error_m"] - unmoved["max_final_error_m"]) > 0.05  # 8.4 cm against 0.4 cm at 0.1 m


def test_goal_jitter_refuses_bad_input_in_one_line(tmp_path):
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    bad = tmp_path / "bad.sexp"
    bad.write_text("(luxogp-controller (format 1)")
    for args in ([str(bad)], [str(root / "docs" / "results" / "pace_seed5.sexp"), "--eps", "0.5"]):
        proc = subprocess.run([sys.executable, str(root / "tools" / "goal_jitter.py"), *args],
                              capture_output=True, text=True, timeout=120)
        assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
        assert proc.stderr.startswith("goal_jitter: ")


# --------------------------------------------------------------------------- the goal sensor


@pytest.mark.parametrize(("mode", "seen"), [("allotment", 0.0), ("always", 1.0)])
def test_the_goal_sensor_sees_an_arrival_in_the_rest_window_only_when_asked(mode, seen):
    from luxogp.character import load_character
    from luxogp.config import TaskConfig
    from luxogp.sim.backend import State
    from luxogp.tasks.hop import HopTask

    lamp = load_character("lamp")
    task = HopTask(lamp, TaskConfig(duration=1.0, rest_time=1.0, goal_sensor=mode), FitnessConfig())
    episode = task.episode(0.2)
    x0, y0, z0 = lamp.start_position
    at = task.terminals.index("goal_met")
    q, dq = tuple(lamp.neutral.tolist()), (0.0,) * 3

    def state(x):
        return State(q, dq, (x, y0, z0), (0.0, 0.0, 0.0), 1.0, 8.0, False)

    assert episode.observe(state(x0), 0.5) and episode.sensors[at] == 0.0
    assert episode.observe(state(x0 + 0.2), 1.5)  # on the X, in the rest window
    assert episode.sensors[at] == seen
    episode.finish()
    assert episode.time_to_goal is None  # a hit counts only within the allotment, either way
    assert ("met = 1.0" in "\n".join(task.step_code.step)) == (mode == "always")


def test_the_phase_can_run_on_the_budget_so_it_reaches_one_when_the_budget_ends(tmp_path):
    budget = {**LEVERS, "gp.selection": "tournament", "gp.generations": 50, "gp.max_simulations": 60,
              "fitness.phase_clock": "simulations"}
    whole = luxogp.run(tiny_config(**budget), out=tmp_path / "whole")
    log = whole.log
    spent_before = log["simulations"].cumsum().shift(fill_value=0)
    assert log["phase"].iloc[0] == 0.0 and len(log) < 50
    assert (log["phase"] == (spent_before / 60).clip(upper=1.0) ** 0.5).all()  # sqrt of the share spent
    by_generation = luxogp.run(tiny_config(**{**budget, "fitness.phase_clock": "generations"}), write=False)
    assert by_generation.log["phase"].iloc[-1] < log["phase"].iloc[-1]  # the generation clock lags a budget
    stopped = tmp_path / "stopped"
    with pytest.raises(Interrupted):
        luxogp.run(tiny_config(**budget), out=stopped, stop=lambda: True)
    pd.testing.assert_frame_equal(log.drop(columns="wall_s"), resume_run(stopped).log.drop(columns="wall_s"),
                                  check_exact=True)
    with pytest.raises(ConfigError, match="phase_clock: 'simulations' needs gp.max_simulations"):
        tiny_config(**{"fitness.phase_clock": "simulations"})


# --------------------------------------------------------------------------- a fall ends the case


def test_a_fall_ends_the_case_where_it_happens_only_when_asked():
    from luxogp.character import load_character
    from luxogp.config import SimConfig, TaskConfig
    from luxogp.sim import make_world, simulate
    from luxogp.tasks.hop import HopTask

    lamp = load_character("lamp")
    topple = lambda *sensors: (50.0, 60.0, 60.0)  # noqa: E731 - leans the lamp over onto its shade
    stand = lambda *sensors: (0.0, 0.0, 0.0)  # noqa: E731
    world = make_world(lamp, SimConfig())
    steps = []
    try:
        rows = {}
        for end in (False, True):
            task = HopTask(lamp, TaskConfig(duration=1.5, rest_time=0.5, end_on_fall=end), FitnessConfig())
            rows[end] = simulate(world, topple, task.episode(0.3), 2.0,
                                 on_step=lambda k, w, end=end: steps.append((end, k)))
            assert simulate(world, stand, task.episode(0.3), 2.0)[COL["fall"]] == 0.0  # standing: nothing ends
    finally:
        world.close()
    on, off = rows[True], rows[False]
    assert on[COL["fall"]] == off[COL["fall"]] == 1.0 and on[COL["failed"]] == 0.0  # a fall, not a failure
    last_on = max(k for end, k in steps if end)
    last_off = max(k for end, k in steps if not end)
    assert last_on < last_off == 480  # the case stopped at the fall, the other ran its 2 s
    assert on[COL["final_distance"]] != off[COL["final_distance"]]  # read where it fell
    task = HopTask(lamp, TaskConfig(end_on_fall=True), FitnessConfig())
    assert "    break" in task.step_code.step[task.step_code.step.index("    fell = True") + 1]


# --------------------------------------------------------------------------- terminals left out


def population_terminals(run_dir) -> set[str]:
    """Every symbol the checkpointed population and the best controller's trees read."""
    import json
    import re

    doc = json.loads((run_dir / "checkpoint.json").read_text())
    lines = [line for trees in doc["population"] for line in trees] + doc["best"]["trees"]
    return {tok for line in lines for tok in re.findall(r"[A-Za-z_][A-Za-z_0-9]*", line)}


def test_excluded_terminals_never_appear_in_a_tree_and_the_controller_still_replays(tmp_path):
    settings = {"gp.population": 30, "gp.generations": 2, "gp.mutation_rate": 0.2}
    with_clock = tmp_path / "clock"
    luxogp.run(tiny_config(**settings), out=with_clock)
    assert "t" in population_terminals(with_clock)  # 90 random trees read the clock somewhere

    no_clock = tmp_path / "no_clock"
    result = luxogp.run(tiny_config(**settings, **{"gp.exclude_terminals": ["t", "goal_dist"]}), out=no_clock)
    used = population_terminals(no_clock)
    assert not used & {"t", "goal_dist"}
    assert used & {"px", "a0", "a1", "a2"}  # the others are still there
    # the controller file lists the task's terminals as ever, so it loads and replays as any other
    ctl = luxogp.read_controller(no_clock / "best_controller.sexp")
    assert "t" in ctl.terminals
    replay = luxogp.replay(no_clock / "best_controller.sexp", goals=[float(g) for g in result.best_cases["goal"]])
    np.testing.assert_array_equal(replay["final_distance"].to_numpy(), result.best_cases["final_distance"].to_numpy())


def test_an_unknown_excluded_terminal_is_a_config_error_before_the_run_folder_is_made(tmp_path):
    out = tmp_path / "run"
    with pytest.raises(ConfigError, match=r"gp.exclude_terminals: .* no terminal 'a7' \(its terminals: t a0"):
        luxogp.run(tiny_config(**{"gp.exclude_terminals": ["a7"]}), out=out)
    assert not out.exists()
    terminals = ["t", "a0", "a1", "a2", "s0", "px", "py", "pz", "vx", "vy", "vz", "goal_met", "goal_dist"]
    with pytest.raises(ConfigError, match="leaves the trees no terminal"):
        luxogp.run(tiny_config(**{"gp.exclude_terminals": terminals}), out=out)
    assert not out.exists()


def test_constant_mutation_is_the_same_with_two_workers_and_after_a_resume(tmp_path):
    from helpers import assert_same_with_two_workers_and_after_a_resume

    settings = {"gp.constant_mutation_rate": 0.5, "gp.constant_sigma": 0.2}
    one = assert_same_with_two_workers_and_after_a_resume(settings, tmp_path)
    plain = tmp_path / "plain"
    luxogp.run(tiny_config(), out=plain)
    assert pd.read_csv(one / "log.csv")["mean_fitness"].iloc[1:].tolist() != \
        pd.read_csv(plain / "log.csv")["mean_fitness"].iloc[1:].tolist()  # it does breed other offspring
    ctl = luxogp.read_controller(one / "best_controller.sexp")
    cases = pd.read_csv(one / "best_cases.csv")
    replay = luxogp.replay(one / "best_controller.sexp", goals=[float(g) for g in cases["goal"]])
    np.testing.assert_array_equal(replay["final_distance"].to_numpy(), cases["final_distance"].to_numpy())
    assert ctl.trees  # moved constants print and read back exactly


def test_constant_mutation_settings_are_checked():
    with pytest.raises(ConfigError, match="constant_sigma"):
        tiny_config(**{"gp.constant_mutation_rate": 0.2, "gp.constant_sigma": 0.0})
    with pytest.raises(ConfigError, match="constant_mutation_rate"):
        tiny_config(**{"gp.constant_mutation_rate": 1.5})


def test_sin_in_the_function_set_evolves_replays_and_is_the_same_with_two_workers_and_after_a_resume(tmp_path):
    from helpers import assert_same_with_two_workers_and_after_a_resume

    settings = {"gp.functions": ["+", "-", "*", "%", "ifltz", "sin"], "gp.population": 20}
    one = assert_same_with_two_workers_and_after_a_resume(settings, tmp_path)
    assert "(sin " in (one / "checkpoint.json").read_text().replace('"', " ")  # random trees use it
    cases = pd.read_csv(one / "best_cases.csv")
    replay = luxogp.replay(one / "best_controller.sexp", goals=[float(g) for g in cases["goal"]])
    np.testing.assert_array_equal(replay["final_distance"].to_numpy(), cases["final_distance"].to_numpy())
    plain = tmp_path / "plain"
    luxogp.run(tiny_config(**{"gp.population": 20}), out=plain)
    assert "(sin " not in (plain / "checkpoint.json").read_text().replace('"', " ")


def test_a_sin_controller_cannot_seed_a_run_without_sin(tmp_path):
    from helpers import ROOT

    from luxogp.gp.controller import Controller
    from luxogp.gp.io import controller_text, read_controller
    from luxogp.gp.tree import Const, Op, Var

    hop = read_controller(ROOT / "docs" / "results" / "fall3_seed1.sexp")
    tree = (Op("*", 2), Const(20.0), Op("sin", 1), Op("*", 2), Const(12.0), Var("t"))  # 20 sin(12 t)
    rhythm = Controller(hop.joints, hop.terminals, (tree, *hop.trees[1:]), meta=hop.meta)
    (tmp_path / "rhythm.sexp").write_text(controller_text(rhythm))
    assert read_controller(tmp_path / "rhythm.sexp").trees == rhythm.trees  # sin prints and reads back
    out = tmp_path / "run"
    with pytest.raises(ConfigError, match=r"rhythm.sexp.*uses the function 'sin', which is not in this run's "
                                          r"gp.functions"):
        luxogp.run(tiny_config(**{"gp.start_from": [str(tmp_path / "rhythm.sexp")]}), out=out)
    assert not out.exists()
    luxogp.run(tiny_config(**{"gp.start_from": [str(tmp_path / "rhythm.sexp")],
                              "gp.functions": ["+", "-", "*", "%", "ifltz", "sin"]}), out=out)


def test_an_unknown_or_repeated_function_is_a_config_error():
    with pytest.raises(ConfigError, match="gp.functions"):
        tiny_config(**{"gp.functions": ["+", "cos"]})
    with pytest.raises(ConfigError, match="twice"):
        tiny_config(**{"gp.functions": ["+", "+"]})
    with pytest.raises(ConfigError, match="gp.functions"):
        tiny_config(**{"gp.functions": []})


# --------------------------------------------------------------------------- an allotment that grows with the goal


def test_a_paced_case_gets_distance_over_pace_and_a_near_one_keeps_the_duration():
    import dataclasses

    from luxogp.api import load_controller, replay

    hop = load_controller(ROOT / "docs" / "results" / "gen50_seed1.sexp")
    assert hop.task.duration == 3.0 and hop.task.params["pace"] is None and hop.task.rest_time == 0.0

    def with_task(pace=None, **update):
        params = {**hop.task.params, "pace": pace}
        return dataclasses.replace(hop, task=hop.task.model_copy(update={**update, "params": params}))

    goals = [0.03125, 0.125, 0.1875]  # at 1/16 m/s: 0.5 s (the duration), 2 s and 3 s, all exact in floats
    published = replay(hop, goals)
    short = replay(with_task(duration=0.5), goals)
    paced = replay(with_task(duration=0.5, pace=0.0625), goals)
    pd.testing.assert_series_equal(paced.iloc[0], short.iloc[0], check_exact=True)  # near: the duration
    pd.testing.assert_series_equal(paced.iloc[2], published.iloc[2], check_exact=True)  # 3 s: as evolved
    mid = paced.iloc[1]
    assert not short.iloc[1]["hit"] and mid["hit"] and 0.5 < mid["time_to_goal"] < 2.0  # a hit after 0.5 s counts
    assert mid["early"] == mid["time_to_goal"] / 2.0  # lateness over the case's own allotment
    assert mid["final_distance"] != published.iloc[1]["final_distance"]  # read at 2 s, not 3 s


def test_a_paced_case_runs_its_own_time():
    from luxogp.character import load_character
    from luxogp.config import SimConfig, TaskConfig
    from luxogp.sim import make_world, simulate
    from luxogp.tasks.hop import HopTask

    lamp = load_character("lamp")
    task = HopTask(lamp, TaskConfig(duration=0.5, rest_time=0.25, pace=0.25), FitnessConfig())
    assert [task.episode(g).case_time for g in (0.1, 0.25)] == [0.75, 1.25]
    world = make_world(lamp, SimConfig())
    steps = []
    try:
        for goal in (0.1, 0.25):
            simulate(world, lambda *sensors: (0.0, 0.0, 0.0), task.episode(goal),
                     on_step=lambda k, w, goal=goal: steps.append((goal, k)))
    finally:
        world.close()
    assert [max(k for g, k in steps if g == goal) for goal in (0.1, 0.25)] == [180, 300]  # 0.75 s, 1.25 s at 240 Hz


def test_paced_clips_are_as_long_as_their_cases():
    import dataclasses

    from luxogp.api import load_controller
    from luxogp.export.motion import record_motions

    hop = load_controller(ROOT / "docs" / "results" / "gen50_seed1.sexp")
    params = {**hop.task.params, "pace": 0.125}
    paced = dataclasses.replace(hop, task=hop.task.model_copy(update={"duration": 0.5, "params": params}))
    near, far = record_motions(paced, [0.05, 0.125], fps=24.0)
    assert (near.duration, far.duration) == (0.5, 1.0) and (near.n_frames, far.n_frames) == (13, 25)


def test_pace_is_checked():
    from luxogp.config import TaskConfig

    assert TaskConfig(duration=3.0, pace=0.125).allotment(0.25) == 3.0
    assert TaskConfig(duration=3.0, pace=0.125).allotment(0.5) == 4.0
    assert TaskConfig(duration=3.0).allotment(5.0) == 3.0
    with pytest.raises(ConfigError, match="task.params.pace: 0 is outside"):
        tiny_config(**{"task.params.pace": 0.0})
    plane = tiny_config(**{"task.name": "goal_in_plane", "task.params.pace": 0.1}).task  # hop's kin read it
    assert plane.params["pace"] == 0.1 and plane.allotment(0.5) == 5.0
