"""The actuator: the trees evaluated at ``sim.control_rate``, their angles held between, and a first-order
low-pass (``sim.target_smoothing``) on their way to the springs; off, it changes no bit."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

import luxogp
from luxogp.api import load_controller
from luxogp.character import resolve_character
from luxogp.config import FitnessConfig, SimConfig, TaskConfig, load_config
from luxogp.errors import ConfigError
from luxogp.search.parallel import CaseRunner, EvalSpec
from luxogp.sim import simulate
from luxogp.sim.backend import Actuator
from luxogp.sim.program import build_program, callable_code

RESULTS = Path(__file__).resolve().parent.parent / "docs" / "results"
ROOT = Path(__file__).resolve().parent.parent


def run(sim: SimConfig, fn, duration: float = 0.5):
    """One lamp case driven by the Python callable ``fn(*sensors)``: its calls and the springs' torques."""
    runner = CaseRunner(EvalSpec(str(resolve_character("lamp")), sim, TaskConfig(duration=duration),
                                 FitnessConfig(), (0.2,)))
    calls, torques = [], []

    def controller(*sensors):
        calls.append(sensors[0])  # t
        return fn(*sensors)

    try:
        code = callable_code(controller, runner.task.terminals, 3)
        program = build_program(runner.world, code, runner.task, torque_probe=torques.append)
        episode = runner.task.episode(0.2)
        row = simulate(runner.world, program, episode, episode.case_time)
    finally:
        runner.close()
    return row, calls, np.array(torques)


def test_the_trees_are_evaluated_at_the_control_rate_and_held_in_between():
    steps = round(0.5 * 240)
    _, every, _ = run(SimConfig(), lambda *s: (10.0, 0.0, 0.0))
    _, held, torques = run(SimConfig(control_rate=30.0), lambda *s: (10.0 * math.sin(40 * s[0]), 0.0, 0.0))
    assert len(every) == steps and len(held) == math.ceil(steps / 8)  # 240 Hz / 30 Hz = every 8th step
    assert np.allclose(np.diff(held), 8 / 240)
    assert len(torques) == steps


def test_smoothing_eases_a_step_in_the_desired_angle():
    step = lambda *s: (40.0, 0.0, 0.0)  # noqa: E731 - a jump of 40 degrees at t = 0
    _, _, sharp = run(SimConfig(), step)
    _, _, soft = run(SimConfig(target_smoothing=0.1), step)
    # the spring's first pull: the whole jump, against 1/25 of it through a 0.1 s filter at 240 Hz
    assert abs(soft[0, 0]) < 0.1 * abs(sharp[0, 0])
    assert Actuator.of(SimConfig(target_smoothing=0.1)).alpha == pytest.approx((1 / 240) / (0.1 + 1 / 240))


def test_a_non_finite_angle_still_fails_the_case_through_the_filter_and_the_hold():
    for sim in (SimConfig(target_smoothing=0.05), SimConfig(control_rate=60.0)):
        row, _, _ = run(sim, lambda *s: (math.nan if s[0] > 0.1 else 0.0, 0.0, 0.0))
        assert row[list(luxogp.api.cases_frame(row[None], FitnessConfig()).columns).index("failed")] == 1.0, sim


def test_the_actuator_off_changes_no_bit_and_on_it_smooths_a_buzz():
    ctx = load_controller(RESULTS / "recipe_seed3.sexp")  # accurate, but a buzz: nearly all its motion above 8 Hz
    plain = luxogp.replay(ctx, [0.3], gait=True)
    explicit = dataclasses.replace(ctx, sim=ctx.sim.model_copy(update={"control_rate": None,
                                                                       "target_smoothing": 0.0}))
    assert luxogp.replay(explicit, [0.3], gait=True).equals(plain)
    smooth = dataclasses.replace(ctx, sim=ctx.sim.model_copy(update={"control_rate": 10.0,
                                                                     "target_smoothing": 0.1}))
    eased = luxogp.replay(smooth, [0.3], gait=True)
    assert plain["high_freq"].iloc[0] > 0.9 and eased["high_freq"].iloc[0] < 0.5 * plain["high_freq"].iloc[0]


@pytest.mark.parametrize("setting, words", [
    ("sim.control_rate=500", "must not exceed the physics rate"),
    ("sim.control_rate=0", "control_rate"),
    ("sim.control_rate=.inf", "control_rate"),
    ("sim.target_smoothing=-0.1", "target_smoothing"),
    ("sim.target_smoothing=.nan", "target_smoothing"),
])
def test_an_actuator_out_of_its_range_is_refused(setting, words):
    with pytest.raises(ConfigError, match=words):
        load_config(ROOT / "configs" / "lamp_hop_quick.yaml", overrides=[setting])
