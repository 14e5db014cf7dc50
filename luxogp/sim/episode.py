"""One fitness case: sensors -> controller -> PD springs -> physics step, every step."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from luxogp.sim.backend import World


def simulate(world: World, controller: Callable[..., tuple[float, ...]], episode, duration: float,
             on_step: Callable[[int, World], None] | None = None) -> np.ndarray:
    """Run one fitness case from the start state; return the episode's raw terms.

    Every step the controller gives each actuated joint's desired angle (degrees
    from neutral) and the joint's damped spring turns it into a torque (see
    :mod:`luxogp.sim.spring`).  A non-finite desired angle fails the case before
    it reaches the engine.  ``on_step(k, world)`` is called with the world after
    step k (k = 0 is the start state).  The loop itself is the backend's
    ``run_case``, so that it can inline its engine calls.
    """
    world.run_case(controller, episode, duration, on_step)
    return episode.result(world.character)
