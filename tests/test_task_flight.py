"""hop_flight: hop's cases and terms, and two more that ask for flight (shuffle) and punish chatter."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import luxogp
from luxogp.api import load_controller
from luxogp.character import load_character
from luxogp.config import FitnessConfig, TaskConfig
from luxogp.errors import ConfigError
from luxogp.sim.backend import State
from luxogp.tasks import make_task
from luxogp.tasks.flight import LAYOUT

RESULTS = Path(__file__).resolve().parent.parent / "docs" / "results"
DT = 1 / 240


def feed(states, goal: float = 0.3, **params) -> dict[str, float]:
    """A hop_flight case fed state by state (the plain path runs the same step code as the case program).

    A state is (x, z, force) or (x, z, force, grounded): whether any link touches the floor (None: not said)."""
    ch = load_character("lamp")
    task = make_task(ch, TaskConfig(name="hop_flight", duration=len(states) * DT, params=params), FitnessConfig())
    episode = task.episode(goal)
    for k, (x, z, force, *on) in enumerate(states):
        episode.observe(State(tuple(ch.neutral), (0.0,) * 3, (x, 0.0, z), (0.0, 0.0, 0.0), 1.0, force, False,
                              grounded=on[0] if on else None), k * DT)
    episode.finish()
    return dict(zip(LAYOUT.columns, episode.row(ch), strict=True))


def test_a_hop_that_carries_the_travel_neither_chatters_nor_shuffles():
    z0, n = 0.0125, 480  # 2 s; one hop: 0.3 s in the air, 10 cm up, 20 cm forward, then stands
    states = []
    for k in range(n):
        if k < 100:
            states.append((0.0, z0, 5.0))
        elif k < 172:
            s = (k - 100) / 72
            states.append((0.2 * s, z0 + 0.1 * np.sin(np.pi * s) + 0.002, 0.0))
        else:
            states.append((0.2, z0, 5.0))
    row = feed(states, goal=0.2)
    assert row["shuffle"] == pytest.approx(0.0, abs=0.05)  # nearly all of it in the hop, up to arrival
    assert 0 < row["chatter"] < 0.2  # one take-off in the approach


def test_a_buzz_chatters_and_a_slide_shuffles():
    z0, n = 0.0125, 480
    buzz = [(0.3 * k / n, z0 + (0.002 if k % 8 >= 4 else 0.0), 0.0 if k % 8 >= 4 else 5.0) for k in range(n)]
    row = feed(buzz)
    assert row["chatter"] == 1.0 and row["shuffle"] == 1.0  # 30 take-offs a second, none a hop
    slide = [(0.3 * k / n, z0, 5.0) for k in range(n)]
    row = feed(slide)
    assert row["chatter"] == 0.0 and row["shuffle"] == 1.0
    still = [(0.0, z0, 5.0)] * n
    assert feed(still)["shuffle"] == 1.0


def test_standing_tall_on_legs_is_a_flight_to_the_base_test_and_not_to_the_floor_test():
    # A character on legs whose body never touches the floor: it stands 5 mm taller than it started and slides
    # 30 cm, its feet on the floor throughout.  The base test (the default) sees one long flight; the floor
    # test (air: floor) sees none.  A real hop is one to both.
    z0, n = 0.0125, 480
    tall = [(0.3 * k / n, z0 + (0.005 if k else 0.0), 0.0, True) for k in range(n)]
    assert feed(tall)["shuffle"] == pytest.approx(0.0, abs=0.01)
    assert feed(tall, air="floor")["shuffle"] == 1.0
    hop = [(0.0, z0, 0.0, True)] * 100 + [(0.2 * (k / 72), z0 + 0.05, 0.0, False) for k in range(72)] + \
        [(0.2, z0, 0.0, True)] * 308
    assert feed(hop, goal=0.2)["shuffle"] == pytest.approx(0.0, abs=0.05)
    assert feed(hop, goal=0.2, air="floor")["shuffle"] == pytest.approx(0.0, abs=0.05)
    # a backend that does not say: the floor on the base, or a fall link, is the floor; a buzz off it for 4
    # steps in 8 (17 ms) chatters, contact lost for a step in two (4 ms, under min_air) is flicker
    buzz = [(0.3 * k / n, z0, 0.0 if k % 8 >= 4 else 5.0) for k in range(n)]
    assert feed(buzz, air="floor")["chatter"] == 1.0
    flicker = [(0.3 * k / n, z0, 5.0 if k % 2 else 0.0) for k in range(n)]
    assert feed(flicker, air="floor")["chatter"] == 0.0 and feed(flicker, air="floor", min_air=0.0)["chatter"] == 1.0


@pytest.mark.parametrize("backend", ["pybullet", "mujoco"])
def test_the_backends_say_when_any_link_is_on_the_floor(backend):
    # The lamp's clock hop: grounded (any link touching the floor) against the height of its lowest point, on
    # either backend, read() within the case program.
    from luxogp.gp.controller import controller_code
    from luxogp.sim import simulate
    from luxogp.sim.program import build_program

    ctx = load_controller(RESULTS / "clock_hop_lamp.sexp", backend=backend)
    runner = ctx.runner([0.3])
    try:
        world, task = runner.world, runner.task
        assert world.read().grounded is True  # standing at the start
        seen = []
        episode = task.episode(ctx.cases([0.3], "goal")[0])
        program = build_program(world, controller_code(ctx.controller.trees, task.terminals), task)
        simulate(world, program, episode, 1.5, lambda _k, w: seen.append((w.read().grounded, w.ground())))
    finally:
        runner.close()
    assert all(isinstance(g, bool) for g, _ in seen)
    assert sum(g for g, _ in seen) > 50 and sum(not g for g, _ in seen) > 50  # it both stands and flies
    # the contacts are the step's own, found before it moved the links: agreeing with the lowest point's
    # height after the step or before it (within pybullet's contact margin)
    for k in range(1, len(seen)):
        (g, low), before = seen[k], seen[k - 1][1]
        assert min(low, before) <= 0.005 if g else max(low, before) >= -1e-4, (k, g, low, before)


def test_the_floor_test_is_asked_for_by_name():
    with pytest.raises(ConfigError, match="air"):
        luxogp.load_config(Path(__file__).parent.parent / "configs" / "lamp_hop_quick.yaml",
                           overrides=["task.params.air=legs"])


def test_its_cases_are_hops_cases_bit_for_bit_with_two_terms_more():
    ctx = load_controller(RESULTS / "gen50_seed1.sexp")
    flight = dataclasses.replace(ctx, task=TaskConfig.model_validate({**ctx.task.model_dump(), "name": "hop_flight"}))
    hop, fly = luxogp.replay(ctx, [0.2, 0.4]), luxogp.replay(flight, [0.2, 0.4])
    for column in ("final_distance", "time_to_goal", "early", "still", "fall", "neutral", "end_speed"):
        np.testing.assert_array_equal(hop[column].to_numpy(), fly[column].to_numpy(), column)
    assert (fly["chatter"] == 1.0).all() and (fly["shuffle"] == 1.0).all()  # GP-97's lamp buzzes
    assert (fly["fitness"] > hop["fitness"]).all()


def test_its_params_are_checked():
    with pytest.raises(ConfigError, match="min_flight"):
        luxogp.load_config(Path(__file__).parent.parent / "configs" / "lamp_hop_quick.yaml",
                           overrides=["task.name=hop_flight", "task.params.min_flight=-1"])


@pytest.mark.parametrize("backend", ["pybullet", "mujoco"])
def test_the_floor_test_is_the_same_bits_on_the_fast_path_and_the_plain_one(backend):
    # The engine's own grounded read (a contact sensor on MuJoCo, pybullet's floor contacts) against read()'s,
    # through the case program and through plain_engine_code, on the lamp's clock hop with air: floor.
    from luxogp.gp.controller import controller_code
    from luxogp.sim import simulate
    from luxogp.sim.program import build_program

    ctx = load_controller(RESULTS / "clock_hop_lamp.sexp", backend=backend)
    params = {**ctx.task.params, "air": "floor"}
    ctx = dataclasses.replace(ctx, task=TaskConfig.model_validate({**ctx.task.model_dump(), "name": "hop_flight",
                                                                   "params": params}))
    runner = ctx.runner([0.3])
    try:
        world, task = runner.world, runner.task
        code = controller_code(ctx.controller.trees, task.terminals)
        fast, plain = build_program(world, code, task), build_program(world, code, task, plain=True)
        assert "grounded = _sd[" in fast.source() or "grounded = True" in fast.source()
        rows = [simulate(world, p, task.episode(ctx.cases([0.3], "goal")[0]), 3.0) for p in (fast, plain)]
    finally:
        runner.close()
    assert rows[0].tobytes() == rows[1].tobytes()
    row = dict(zip(task.layout.columns, rows[0], strict=True))
    assert row["chatter"] > 0.0 and row["shuffle"] < 1.0  # flights, by the floor test too
