"""One fitness case: sensors -> controller -> PD springs -> physics step, every step."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from luxogp.errors import LuxoError
from luxogp.sim.backend import World
from luxogp.sim.program import CaseProgram, ControllerCode, build_program, callable_code, run_case


def simulate(world: World, controller: ControllerCode | CaseProgram | Callable[..., Sequence[float]], episode,
             duration: float | None = None, on_step: Callable[[int, World], None] | None = None,
             deadline: float = math.inf) -> np.ndarray:
    """Run one fitness case from the start state; return the episode's raw terms.

    Every step the controller gives each actuated joint's desired angle (degrees
    from neutral) and the joint's damped spring turns it into a torque (see
    :mod:`luxogp.sim.spring`).  A non-finite desired angle fails the case before
    it reaches the engine.  ``on_step(k, world)`` is called with the world after
    step k (k = 0 is the start state).  ``controller`` is a compiled program, a
    controller's code (:func:`luxogp.gp.controller.controller_code`), or any
    callable ``f(*sensors)``; the loop runs as one fused case program.  ``duration``
    (s) defaults to the episode's ``case_time`` (:class:`luxogp.tasks.Episode`).
    """
    if duration is None:
        duration = episode.case_time
    if not isinstance(controller, CaseProgram):
        if not isinstance(controller, ControllerCode):
            controller = callable_code(controller, episode.task.terminals, world.character.n_joints)
        controller = build_program(world, controller, episode.task)
    run_case(world, controller, episode, duration, on_step, deadline)
    row = np.asarray(episode.row(world.character))
    layout = episode.task.layout
    if row.shape != (len(layout.columns),):
        raise LuxoError(f"task '{episode.task.name}': a case's result has "
                        f"shape {row.shape}, its layout names {len(layout.columns)} columns "
                        f"({', '.join(layout.columns)})")
    return row
