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
    """A hop_flight case fed state by state (the plain path runs the same step code as the case program)."""
    ch = load_character("lamp")
    task = make_task(ch, TaskConfig(name="hop_flight", duration=len(states) * DT, params=params), FitnessConfig())
    episode = task.episode(goal)
    for k, (x, z, force) in enumerate(states):
        episode.observe(State(tuple(ch.neutral), (0.0,) * 3, (x, 0.0, z), (0.0, 0.0, 0.0), 1.0, force, False), k * DT)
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
