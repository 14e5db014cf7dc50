"""The gait figures: what they count on traces made by hand, that recording them changes no bit of a
case, that both backends see the floor alike, and that they tell a hop from a buzz."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import luxogp
from luxogp.analysis.gait import Trace, figures, gait_cases, high_frequency_share, hops
from luxogp.api import cases_frame, load_controller
from luxogp.character import load_character
from luxogp.config import SimConfig

RESULTS = Path(__file__).resolve().parent.parent / "docs" / "results"
DT = 1 / 240


def trace(lowest, x, dq=None, torque=None, goal=1.0) -> Trace:
    n = len(lowest)
    dq = np.zeros((n, 1)) if dq is None else np.asarray(dq, float).reshape(n, -1)
    torque = np.zeros((n - 1, dq.shape[1])) if torque is None else np.asarray(torque, float)
    xy = np.stack([np.asarray(x, float), np.zeros(n)], axis=1)
    return Trace(DT, (goal, 0.0), 0.015, xy, np.asarray(lowest, float), dq, torque)


def test_a_buzz_takes_off_thirty_times_a_second_and_never_hops():
    t = np.arange(480) * DT  # 2 s
    lowest = np.where(np.sin(2 * math.pi * 30 * t) > 0, 0.002, 0.0)  # 2 mm up, 30 times a second
    f = figures(trace(lowest, 0.1 * t))
    assert f["take_offs_per_s"] == pytest.approx(30, abs=1)
    assert f["hops"] == 0 and f["hop_share"] == 0 and f["longest_flight_s"] <= 0.021
    assert f["highest_flight_m"] == pytest.approx(0.002)


def test_a_resting_contact_that_flickers_below_a_millimetre_is_not_a_take_off():
    lowest = np.tile([0.0, 0.0009, -0.0001], 160)
    f = figures(trace(lowest, np.zeros(len(lowest))))
    assert f["take_offs_per_s"] == 0 and f["flights"] == 0


def test_one_hop_that_carries_the_whole_travel():
    n = 480
    lowest, x = np.zeros(n), np.zeros(n)
    a, b = 100, 172  # 0.3 s in the air, 5 cm up at the apex, 20 cm forward
    arc = np.sin(np.linspace(0, math.pi, b - a))
    lowest[a:b] = 0.002 + 0.048 * arc
    x[a:b] = np.linspace(0, 0.2, b - a)
    x[b:] = 0.2
    f = figures(trace(lowest, x, goal=0.2))
    arrival = int(np.flatnonzero(x >= 0.2 - 0.015)[0])  # the approach ends on the way down
    assert f["flights"] == 1 and f["hops"] == 1 and f["take_offs_per_s"] == pytest.approx(1 / (arrival * DT))
    assert f["longest_flight_s"] == pytest.approx(0.3) and f["highest_flight_m"] == pytest.approx(0.05, abs=1e-4)
    assert f["hop_share"] == pytest.approx(1.0)


def test_a_flight_too_short_or_too_low_is_not_a_hop():
    n = 480
    for length, rise in ((20, 0.05), (60, 0.01)):  # 83 ms at 5 cm; 0.25 s at 1 cm
        lowest = np.zeros(n)
        lowest[100:100 + length] = rise
        f = figures(trace(lowest, np.linspace(0, 0.3, n)))
        assert f["flights"] == 1 and f["hops"] == 0 and f["hop_share"] == 0, (length, rise)


def test_the_share_above_eight_hertz_and_the_work():
    t = np.arange(720) * DT
    slow = np.sin(2 * math.pi * 2 * t)[:, None]
    fast = np.sin(2 * math.pi * 30 * t)[:, None]
    assert high_frequency_share(slow, DT) < 0.01 and high_frequency_share(fast, DT) > 0.99
    assert high_frequency_share(slow + fast, DT) == pytest.approx(0.5, abs=0.02)
    # a constant 2 N m against 3 rad/s for 3 s: 18 J
    f = figures(trace(np.zeros(720), np.zeros(720), dq=np.full(720, 3.0), torque=np.full((719, 1), -2.0)))
    assert f["work_j"] == pytest.approx(2 * 3 * 719 * DT)


@pytest.mark.parametrize("name", ["gen50_seed1", "recipe_seed3"])  # evolved on pybullet and on MuJoCo
def test_recording_the_gait_changes_no_bit_of_the_cases(name):
    ctx = load_controller(RESULTS / f"{name}.sexp")
    goals = [0.2, 0.45]
    rows, gait = gait_cases(ctx, goals)
    pd.testing.assert_frame_equal(cases_frame(rows, ctx.fitness, ctx.layout), luxogp.replay(ctx, goals))
    assert gait.notna().all().all()


@pytest.mark.parametrize("height", [0.0, 0.05])
def test_both_backends_see_the_floor_alike(height):
    from luxogp.sim.mujoco_backend import MuJoCoWorld
    from luxogp.sim.pybullet_backend import PyBulletWorld, pb

    ch = load_character("lamp")
    bullet, mujoco = PyBulletWorld(ch, SimConfig()), MuJoCoWorld(ch, SimConfig(backend="mujoco"))
    try:
        bullet.reset()
        mujoco.reset()
        pos, orn = pb.getBasePositionAndOrientation(bullet.body, physicsClientId=bullet.cid)
        pb.resetBasePositionAndOrientation(bullet.body, (pos[0], pos[1], pos[2] + height), orn,
                                           physicsClientId=bullet.cid)
        mujoco.data.qpos[mujoco._root_q + 2] += height
        a, b = bullet.ground(), mujoco.ground()
        assert abs(a - height) < 1e-3 and abs(b - height) < 1e-3 and abs(a - b) < 1e-3, (a, b)
    finally:
        bullet.close()
        mujoco.close()


def hand_hop(tmp_path) -> Path:
    """GP-97's lamp driven by a 1.6 Hz clock: it leaves the floor for real (no aim, no goal)."""
    text = (RESULTS / "gen50_seed1.sexp").read_text()
    head = text[:text.index("  (joint j0")]
    path = tmp_path / "clock_hop.sexp"
    path.write_text(head + "  (joint j0 (* 60.0 (sin (* 10.0 t))))\n  (joint j1 (* 40.0 (sin (* 10.0 t))))\n"
                    "  (joint j2 (ifltz (sin (* 10.0 t)) -50.0 50.0)))\n")
    return path


def test_a_clock_driven_lamp_flies_and_an_evolved_buzz_does_not(tmp_path):
    clock = luxogp.replay(hand_hop(tmp_path), [0.3], gait=True).iloc[0]
    assert clock["hops"] >= 1 and clock["longest_flight_s"] >= 0.1 and clock["highest_flight_m"] >= 0.015
    buzz = luxogp.replay(RESULTS / "recipe_seed3.sexp", [0.2, 0.4], gait=True)
    assert (buzz["hops"] == 0).all() and (buzz["high_freq"] > 0.5).all()
    assert not hops(buzz)
