"""Fitness terms on scripted motion (no physics), the phase function and hits."""

import math

import numpy as np
import pytest

from luxogp.config import FitnessConfig, TaskConfig
from luxogp.sim.backend import State
from luxogp.tasks.fitness import case_fitness, fitness, hits, phase, style
from luxogp.tasks.hop import COL, HopTask


def at(lamp, x, *, q=None, fall=False, up=1.0, vel=(0.0, 0.0, 0.0), force=8.0):
    q = list(lamp.neutral) if q is None else q
    return State(q, [0.0] * len(q), (x, 0.0, 0.0135), vel, up, force, fall)


def play(lamp, xs, goal=0.3, duration=3.0, **state_kw):
    task = HopTask(lamp, TaskConfig(duration=duration), FitnessConfig())
    ep = task.episode(goal)
    dt = duration / (len(xs) - 1)
    for k, x in enumerate(xs):
        kw = {key: (v[k] if isinstance(v, list) and key != "q" else v) for key, v in state_kw.items()}
        assert ep.observe(at(lamp, x, **kw), k * dt)
    return ep, ep.result(lamp)


def test_standing_still(lamp):
    _, row = play(lamp, [0.0] * 31)
    assert row[COL["final_distance"]] == pytest.approx(0.3)
    assert row[COL["main"]] == pytest.approx(3.0)  # decimetres
    assert row[COL["hit"]] == 0
    assert row[COL["early"]] == 1.0  # never reached: no bonus
    assert row[COL["still"]] == 0.0
    assert row[COL["fall"]] == 0.0
    assert row[COL["neutral"]] == 0.0


def test_reaching_early_is_rewarded(lamp):
    early = [0.3] * 31
    early[0] = 0.0
    late = [0.0] * 30 + [0.3]
    _, fast = play(lamp, early)
    _, slow = play(lamp, late)
    assert fast[COL["hit"]] == slow[COL["hit"]] == 1
    assert fast[COL["time_to_goal"]] == pytest.approx(0.1)
    assert slow[COL["time_to_goal"]] == pytest.approx(3.0)
    assert fast[COL["early"]] == pytest.approx(0.1 / 3.0)
    assert fast[COL["early"]] < slow[COL["early"]]


def test_movement_after_goal_is_penalised(lamp):
    xs = [0.0, 0.3, 0.31, 0.29, 0.31, 0.30]
    _, row = play(lamp, xs)
    assert row[COL["still"]] == pytest.approx((0.01 + 0.02 + 0.02 + 0.01) / 0.1)
    # Movement before the goal was met does not count.
    _, before = play(lamp, [0.0, 0.1, 0.0, 0.1, 0.3, 0.3])
    assert before[COL["still"]] == pytest.approx(0.0)


def test_head_hit_and_tilt_count_as_falling(lamp):
    _, hit = play(lamp, [0.0] * 5, fall=[False, False, True, False, False])
    assert hit[COL["fall"]] == 1.0
    _, tilted = play(lamp, [0.0] * 5, up=[1.0, 0.9, math.cos(math.radians(70)), 1.0, 1.0])
    assert tilted[COL["fall"]] == 1.0
    _, fine = play(lamp, [0.0] * 5, up=math.cos(math.radians(30)))
    assert fine[COL["fall"]] == 0.0


def test_neutral_end_pose(lamp):
    span = lamp.upper - lamp.lower
    q = list(lamp.neutral + 0.5 * span * np.array([1, 0, 0]))
    task = HopTask(lamp, TaskConfig(), FitnessConfig())
    ep = task.episode(0.3)
    ep.observe(at(lamp, 0.0, q=q), 0.0)
    assert ep.result(lamp)[COL["neutral"]] == pytest.approx(0.5 / 3)


def test_hit_tolerance_is_1_5_cm(lamp):
    _, inside = play(lamp, [0.0, 0.286, 0.0])
    _, outside = play(lamp, [0.0, 0.284, 0.0])
    assert inside[COL["hit"]] == 1 and outside[COL["hit"]] == 0
    assert inside[COL["main"]] == pytest.approx(3.0)  # main goal is about the end, not the pass


def test_blow_up_is_a_failed_case(lamp):
    task = HopTask(lamp, TaskConfig(), FitnessConfig(failure_penalty=50.0))
    ep = task.episode(0.3)
    assert not ep.observe(at(lamp, 0.0, vel=(100.0, 0.0, 0.0)), 0.0)
    row = ep.result(lamp)
    assert row[COL["failed"]] == 1 and row[COL["main"]] == 50.0 and np.isfinite(row[COL["main"]])


def test_sensors_units(lamp):
    task = HopTask(lamp, TaskConfig(), FitnessConfig())
    ep = task.episode(0.3)
    q = list(lamp.neutral + np.radians([10.0, -5.0, 0.0]))
    ep.observe(State(q, [0, 0, 0], (0.1, 0.02, 0.05), (0.5, 0.0, -1.0), 1.0, lamp.total_mass * 9.81, False), 1.5)
    s = dict(zip(task.terminals, ep.sensors, strict=True))
    assert s["t"] == 1.5
    assert s["a0"] == pytest.approx(10.0) and s["a1"] == pytest.approx(-5.0)
    assert s["s0"] == pytest.approx(1.0)
    assert (s["px"], s["py"], s["pz"]) == pytest.approx((-20.0, 2.0, 5.0))
    assert (s["vx"], s["vz"]) == pytest.approx((50.0, -100.0))
    assert s["goal_met"] == 0.0
    assert s["goal_dist"] == pytest.approx(math.hypot(20.0, 2.0))


def test_phase():
    assert phase(0, 50) == 0.0
    assert phase(49, 50) == 1.0
    assert phase(12, 50) == pytest.approx(math.sqrt(12 / 49))
    assert phase(12, 50, "linear") == pytest.approx(12 / 49)
    assert phase(0, 50, "constant") == 1.0
    assert phase(0, 1) == 1.0
    values = [phase(g, 30) for g in range(30)]
    assert values == sorted(values)
    with pytest.raises(ValueError):
        phase(1, 10, "cubic")


def test_fitness_combines_main_and_phased_style():
    cfg = FitnessConfig()
    cases = np.zeros((2, len(COL)))
    cases[:, COL["main"]] = [1.0, 3.0]
    cases[:, COL["early"]] = [0.4, 1.0]
    cases[:, COL["fall"]] = [0.0, 1.0]
    cases[:, COL["hit"]] = [1, 0]
    expected_style = np.array([0.25 * 0.4, 0.25 * 1.0 + 1.0])
    assert style(cases, cfg) == pytest.approx(expected_style)
    assert case_fitness(cases, cfg, 0.5) == pytest.approx(cases[:, COL["main"]] + 0.5 * expected_style)
    assert fitness(cases, cfg, 0.0) == pytest.approx(2.0)
    assert hits(cases) == 1


def test_rest_window_reads_the_end_but_hits_only_count_in_the_allotment(lamp):
    task = HopTask(lamp, TaskConfig(duration=3.0, rest_time=1.0), FitnessConfig())
    dt = 0.1

    def run(xs):
        ep = task.episode(0.3)
        for k, x in enumerate(xs):
            assert ep.observe(at(lamp, x), k * dt)
        return ep.result(lamp)

    late = run([0.0] * 35 + [0.3] * 6)  # on the X only in the rest window
    assert late[COL["hit"]] == 0 and late[COL["final_distance"]] == pytest.approx(0.0, abs=1e-12)
    left = run([0.3] * 31 + [0.1] * 10)  # on the X during the allotment, then walks off in the rest window
    assert left[COL["hit"]] == 1 and left[COL["final_distance"]] == pytest.approx(0.2)
    assert left[COL["still"]] == pytest.approx(0.2 / 0.1)  # the walk off counts, in decimetres


def test_rest_window_is_simulated(lamp_sidecar):
    from luxogp.config import load_config
    from luxogp.search.parallel import CaseRunner, EvalSpec

    cfg = load_config(overrides={"task.duration": 0.5, "task.rest_time": 0.25})
    runner = CaseRunner(EvalSpec(lamp_sidecar, cfg.sim, cfg.task, cfg.fitness, (0.2,)))
    steps = []
    from luxogp.gp.tree import Const

    runner.run(((Const(0.0),),) * 3, on_step=lambda k, _w: steps.append(k))
    runner.close()
    assert steps[-1] == round(0.75 / cfg.sim.dt)
