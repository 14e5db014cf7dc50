"""The per-step loop: sensors -> controller -> PD springs -> physics step."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from luxogp.sim.backend import World
from luxogp.sim.spring import make_spring


def simulate(world: World, controller: Callable[..., tuple[float, ...]], episode, duration: float,
             on_step: Callable[[int, World], None] | None = None) -> np.ndarray:
    """Run one fitness case from the start state; return the episode's raw terms.

    Every step the controller gives each actuated joint's desired angle (degrees
    from neutral) and the joint's damped spring turns it into a torque (see
    :mod:`luxogp.sim.spring`).  A non-finite desired angle fails the case before
    it reaches the engine.  ``on_step(k, world)`` is called after step k (k = 0
    before the first step).
    """
    spring = getattr(world, "spring", None)
    if spring is None:
        spring = world.spring = make_spring(world.character)
    read, step, observe = world.read, world.step, episode.observe
    steps = round(duration / world.dt)
    dt = world.dt

    world.reset()
    state = read()
    observe(state, 0.0)
    if on_step is not None:
        on_step(0, world)
    for k in range(1, steps + 1):
        torques = spring(controller(*episode.sensors), state[0], state[1])
        if torques is None:
            episode.fail()
            break
        step(torques)
        state = read()
        if not observe(state, k * dt):
            break
        if on_step is not None:
            on_step(k, world)
    return episode.result(world.character)
