"""The gait of a case, measured from the simulation itself: take-offs, flights, hops, smoothness, effort.

An animator sees at once whether a character hops or buzzes; these figures say it in numbers.
A case is run once more with a recorder (:func:`gait_cases`): every step, the height of the
character's lowest point above the floor (the backend's ``ground()``: its own collision
queries), the base's position, the joints' velocities and the torques the PD springs apply.
Recording changes nothing of the motion: the case's row is bit for bit what a plain run gives
(``tests/test_gait.py``).

Per case (:data:`GAIT_COLUMNS`), over the approach (from the start until the base first comes
within the hit tolerance of the goal, or the whole case if it never does):

* ``take_offs_per_s``: take-offs a second, a take-off being the lowest point rising past
  :data:`AIR` (1 mm) above the floor (a contact force flickering at rest is not one);
* ``flights``: phases with the lowest point above :data:`AIR`, no link on the floor; ``hops``:
  flights of at least :data:`HOP_TIME` (0.10 s) whose lowest point rose at least
  :data:`HOP_RISE` (1.5 cm); ``longest_flight_s``, ``highest_flight_m`` (the highest the lowest
  point rose in a flight);
* ``hop_share``: the share of the forward travel (towards the goal) made in hops, from each
  hop's take-off to its landing;

and over the whole case:

* ``high_freq``: the share of the joints' angular motion (their velocities' power) above
  :data:`HIGH_FREQ` (8 Hz): near 0 for a smooth swing, large for a buzz;
* ``work_j``: the springs' mechanical work, the integral of |tau . omega| dt, in joules.

A controller **hops** (:func:`hops`) when on every goal of at least :data:`HOP_GOAL` (15 cm)
it makes at least one hop, at least half its travel in hops, and at most
:data:`MAX_TAKE_OFFS` (5) take-offs a second.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from luxogp.core.exact import fsum, mean
from luxogp.gp.controller import controller_code
from luxogp.sim import simulate
from luxogp.sim.program import build_program

AIR = 0.001  # m: the lowest point higher than this above the floor is in the air
HOP_TIME = 0.10  # s: a flight this long or longer ...
HOP_RISE = 0.015  # m: ... in which the lowest point rose this high is a hop
HIGH_FREQ = 8.0  # Hz: joint motion above this is buzz, not animation
HOP_GOAL = 0.15  # m: the goals on which a controller that hops must hop
MIN_HOP_SHARE = 0.5
MAX_TAKE_OFFS = 5.0  # a second

GAIT_COLUMNS = ("take_offs_per_s", "flights", "hops", "longest_flight_s", "highest_flight_m", "hop_share",
                "high_freq", "work_j")
GAIT_HELP = {
    "take_offs_per_s": "take-offs a second before arrival (the lowest point rising past 1 mm)",
    "flights": "phases before arrival with no link within 1 mm of the floor",
    "hops": "flights of at least 0.10 s in which the lowest point rose at least 1.5 cm",
    "longest_flight_s": "the longest flight before arrival, s",
    "highest_flight_m": "the highest the lowest point rose in a flight before arrival, m",
    "hop_share": "share of the forward travel before arrival made in hops",
    "high_freq": "share of the joints' motion (velocity power) above 8 Hz, whole case",
    "work_j": "mechanical work of the springs, integral of |tau . omega| dt, whole case, J",
}


@dataclasses.dataclass
class Trace:
    """What one case did, step by step (k = 0 is the start state)."""

    dt: float
    goal_xy: tuple[float, float]
    tolerance: float
    xy: np.ndarray  # (n, 2) base centre, m
    lowest: np.ndarray  # (n,) the character's lowest point above the floor, m
    dq: np.ndarray  # (n, joints) joint velocities, rad/s
    torque: np.ndarray  # (n - 1, joints) the springs' torques applied from step k to k + 1, N m


def figures(trace: Trace) -> dict[str, float]:
    """The gait figures of one case (:data:`GAIT_COLUMNS`)."""
    # Element-wise IEEE arithmetic and exact sums only (luxogp.core.exact): these figures are recorded results,
    # the same bits on every CPU, so no BLAS (@) and no SIMD reductions.
    n, dt = len(trace.lowest), trace.dt
    x, y = trace.xy[:, 0], trace.xy[:, 1]
    gx, gy = trace.goal_xy
    dist = np.sqrt((x - gx) * (x - gx) + (y - gy) * (y - gy))
    reached = np.flatnonzero(dist <= trace.tolerance)
    arrival = int(reached[0]) if len(reached) else n - 1
    hx, hy = gx - float(x[0]), gy - float(y[0])
    norm = max(math.sqrt(hx * hx + hy * hy), 1e-12)
    ahead = (x - x[0]) * (hx / norm) + (y - y[0]) * (hy / norm)  # m travelled towards the goal

    air = trace.lowest > AIR
    flights: list[tuple[int, int]] = []  # (first step in the air, first step down again), taken off before arrival
    k = 1
    while k < n:
        if air[k] and not air[k - 1] and k <= arrival:
            end = k
            while end < n and air[end]:
                end += 1
            flights.append((k, end))
            k = end
        k += 1
    hops = [(a, b) for a, b in flights if (b - a) * dt >= HOP_TIME and trace.lowest[a:b].max() >= HOP_RISE]
    travel = float(ahead[arrival] - ahead[0])
    in_hops = fsum(ahead[min(b, arrival)] - ahead[a - 1] for a, b in hops)
    share = min(1.0, max(0.0, in_hops / travel)) if travel > 1e-3 else 0.0
    approach = max(arrival * dt, dt)
    return {
        "take_offs_per_s": len(flights) / approach,
        "flights": float(len(flights)),
        "hops": float(len(hops)),
        "longest_flight_s": max(((b - a) * dt for a, b in flights), default=0.0),
        "highest_flight_m": max((float(trace.lowest[a:b].max()) for a, b in flights), default=0.0),
        "hop_share": share,
        "high_freq": high_frequency_share(trace.dq, dt),
        "work_j": fsum(np.abs(trace.torque * trace.dq[:-1]).ravel().tolist()) * dt,
    }


def high_frequency_share(dq: np.ndarray, dt: float, cutoff: float = HIGH_FREQ) -> float:
    """The share of the joints' velocity power above ``cutoff`` Hz (0 when nothing moves)."""
    if len(dq) < 4:
        return 0.0
    centred = dq - np.array([mean(dq[:, j].tolist()) for j in range(dq.shape[1])])
    spectrum = np.fft.rfft(centred, axis=0)  # pocketfft, built for numpy's baseline: not chosen by CPU
    # |F|^2 as re*re + im*im, element-wise products and sums (correctly rounded in any SIMD path); np.abs of a
    # complex array goes through a hypot whose vector and scalar loops round differently
    power = spectrum.real * spectrum.real + spectrum.imag * spectrum.imag
    freq = np.fft.rfftfreq(len(dq), dt)
    total = fsum(power[freq > 0].ravel().tolist())
    return fsum(power[freq > cutoff].ravel().tolist()) / total if total > 0 else 0.0


def record(ctx, runner, goal) -> tuple[np.ndarray, Trace | None]:
    """Run one case with the recorder: its row (as a plain run gives it) and its :class:`Trace`
    (None when the backend cannot say where the floor is, or the case failed)."""
    world, task = runner.world, runner.task
    ground = world.ground if world.measures_ground else None
    torques: list[tuple[float, ...]] = []
    xy, lowest, dq = [], [], []

    def on_step(k: int, w) -> None:
        s = w.read()
        xy.append(s.base_pos[:2])
        dq.append(s.dq)
        lowest.append(ground())

    episode = task.episode(goal)
    program = build_program(world, controller_code(ctx.controller.trees, task.terminals), task,
                            torque_probe=torques.append)
    row = simulate(world, program, episode, episode.case_time, on_step if ground else None)
    goal_xy = episode.goal_xy
    if (ground is None or goal_xy is None or len(torques) != len(xy) - 1
            or not all(math.isfinite(v) for v in lowest)):
        return row, None  # no floor to ask, no goal point, or a case that failed
    return row, Trace(world.dt, goal_xy, ctx.task.hit_tolerance, np.array(xy), np.array(lowest), np.array(dq),
                      np.array(torques, dtype=float).reshape(len(torques), ctx.character.n_joints))


def gait_cases(ctx, goals: Sequence[Any]) -> tuple[np.ndarray, pd.DataFrame]:
    """Each goal's case, recorded: the case rows (as ``CaseRunner.run`` gives them) and a frame of
    :data:`GAIT_COLUMNS`, a row per goal (NaN where the gait could not be measured)."""
    runner = ctx.runner(goals)
    rows, gaits = [], []
    try:
        for goal in goals:
            row, trace = record(ctx, runner, goal)
            rows.append(row)
            gaits.append(figures(trace) if trace is not None else dict.fromkeys(GAIT_COLUMNS, math.nan))
    finally:
        runner.close()
    return np.stack(rows), pd.DataFrame(gaits, columns=list(GAIT_COLUMNS))


def hop_rule() -> str:
    return (f"on every goal of at least {100 * HOP_GOAL:g} cm: a hop (a flight of {HOP_TIME:g} s or more, "
            f"{100 * HOP_RISE:g} cm up), at least {MIN_HOP_SHARE:.0%} of the travel in hops, at most "
            f"{MAX_TAKE_OFFS:g} take-offs a second")


def hopping_goals(cases: pd.DataFrame) -> pd.Series:
    """Per case: whether it hops as :func:`hops` asks (at least one hop, half the travel in hops,
    at most 5 take-offs a second); NaN gait figures do not hop."""
    return ((cases["hops"] >= 1) & (cases["hop_share"] >= MIN_HOP_SHARE)
            & (cases["take_offs_per_s"] <= MAX_TAKE_OFFS))


def hops(cases: pd.DataFrame, distance: str = "goal") -> bool:
    """Whether a controller hops: every case whose goal lies at least :data:`HOP_GOAL` away hops."""
    if distance not in cases or not set(GAIT_COLUMNS) <= set(cases):
        return False
    far = cases[cases[distance] >= HOP_GOAL]
    return bool(len(far)) and bool(hopping_goals(far).all())
