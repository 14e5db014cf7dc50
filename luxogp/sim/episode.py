"""The per-step loop: sensors -> controller -> PD springs -> physics step."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from luxogp.sim.backend import World

DEG_TO_RAD = math.pi / 180.0


class FailedCase(Exception):
    """A controller produced a non-finite desired angle."""


def simulate(world: World, controller: Callable[..., tuple[float, ...]], episode, duration: float,
             on_step: Callable[[int, World], None] | None = None) -> np.ndarray:
    """Run one fitness case from the start state; return the episode's raw terms.

    Each actuated joint is a damped angular spring: the controller gives the
    desired angle (degrees from neutral), clamped to the joint limits, and the
    torque ``kp (desired - angle) - kd velocity`` is clamped to the torque limit.
    ``on_step(k, world)`` is called after step k (k = 0 before the first step).
    """
    ch = world.character
    neutral = [float(v) for v in ch.neutral]
    lower = [float(v) for v in ch.lower]
    upper = [float(v) for v in ch.upper]
    kp = [float(v) for v in ch.kp]
    kd = [float(v) for v in ch.kd]
    limit = [float(v) for v in ch.torque_limit]
    joints = range(len(neutral))
    steps = round(duration / world.dt)
    dt = world.dt
    isfinite = math.isfinite

    world.reset()
    state = world.read()
    episode.observe(state, 0.0)
    if on_step is not None:
        on_step(0, world)
    for k in range(steps):
        desired = controller(*episode.sensors)
        q, dq = state.q, state.dq
        torques = []
        for i in joints:
            d = desired[i]
            if not isfinite(d):
                episode.fail()
                return episode.result(ch)
            target = neutral[i] + d * DEG_TO_RAD
            if target < lower[i]:
                target = lower[i]
            elif target > upper[i]:
                target = upper[i]
            tau = kp[i] * (target - q[i]) - kd[i] * dq[i]
            torques.append(-limit[i] if tau < -limit[i] else limit[i] if tau > limit[i] else tau)
        world.step(torques)
        state = world.read()
        if not episode.observe(state, (k + 1) * dt):
            return episode.result(ch)
        if on_step is not None:
            on_step(k + 1, world)
    return episode.result(ch)
