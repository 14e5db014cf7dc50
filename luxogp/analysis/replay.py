"""A controller replayed: read back with the character and settings it was evolved with, and simulated.

``luxogp.api`` re-exports what is here (``load_controller``, ``replay``, ``ControllerContext``).
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
from pydantic import ValidationError

from luxogp.character import Character, load_character, resolve_character
from luxogp.config import FitnessConfig, SimConfig, TaskConfig
from luxogp.core.schema import describe
from luxogp.errors import ControllerFormatError
from luxogp.gp.controller import Controller
from luxogp.gp.io import read_controller
from luxogp.search.parallel import EvalSpec
from luxogp.tasks import Case, held_out_cases, make_task
from luxogp.tasks.fitness import Layout, cases_frame, table_cases

logger = logging.getLogger("luxogp.api")


@dataclass
class ControllerContext:
    """A controller with the character and settings it was evolved with."""

    controller: Controller
    character: Character
    sidecar: Path
    sim: SimConfig
    task: TaskConfig
    fitness: FitnessConfig

    @property
    def task_class(self):
        """The controller's task (:data:`luxogp.registry.tasks`)."""
        from luxogp.registry import tasks

        return tasks.get(self.task.name)

    @property
    def layout(self) -> Layout:
        """The per-case columns and style terms of the controller's task (and of the terms it adds)."""
        return self.task_class.layout_for(self.task)

    def cases(self, values: Sequence, what: str = "--goals") -> list[Case]:
        """The controller's task's cases from what a user gives (``0.3``, ``(0.4, 0.27)``), each checked
        against the task's rules (:func:`luxogp.tasks.held_out_cases`: one line for the first refused)."""
        return held_out_cases(make_task(self.character, self.task, self.fitness), values, what)

    def runner(self, goals: Sequence[Case] = ()):
        from luxogp.search.parallel import CaseRunner

        return CaseRunner(EvalSpec(str(self.sidecar), self.sim, self.task, self.fitness, tuple(goals)))


def load_controller(path_or_controller: str | Path | Controller, character: str | None = None,
                    base_dir: Path | None = None, backend: str | None = None) -> ControllerContext:
    """Read a controller file (strictly) and resolve what it needs to be simulated.

    It is simulated on the physics backend it was evolved on (its ``sim.backend``) unless
    ``backend`` names another, which is allowed with a warning: the motion will differ.
    """
    if isinstance(path_or_controller, Controller):
        ctl, source = path_or_controller, "<controller>"
    else:
        ctl, source = read_controller(path_or_controller), str(path_or_controller)
        base_dir = base_dir or Path(path_or_controller).parent
    meta = ctl.meta
    spec = character or meta.get("character")
    if not isinstance(spec, str):
        raise ControllerFormatError("does not name its character (use --character)", source)
    sidecar = resolve_character(spec, base_dir)
    ch = load_character(sidecar)
    recorded = meta.get("sim", {})
    sections = {"sim": (SimConfig, {**recorded, "backend": backend} if backend and isinstance(recorded, dict)
                        else recorded),
                "task": (TaskConfig, meta.get("task", {})), "fitness": (FitnessConfig, meta.get("fitness", {}))}
    settings = {}
    for name, (model, data) in sections.items():
        try:
            settings[name] = model.model_validate(data)
        except ValidationError as exc:
            raise ControllerFormatError(f"settings: {name}: {describe(exc, data, model)}", source) from None
    sim, task, fit = settings["sim"], settings["task"], settings["fitness"]
    evolved_on = recorded.get("backend", "pybullet") if isinstance(recorded, dict) else "pybullet"
    if backend and backend != evolved_on:
        logger.warning("luxogp: warning: %s was evolved on %s; on %s its motion will differ", source, evolved_on,
                       backend)
    if tuple(ctl.joints) != ch.actuated:
        raise ControllerFormatError(f"joints {list(ctl.joints)} do not match character "
                                    f"'{ch.name}' ({list(ch.actuated)})", source)
    expected = make_task(ch, task, fit).terminals
    if tuple(ctl.terminals) != expected:
        raise ControllerFormatError(f"terminals {' '.join(ctl.terminals)} do not match the task's "
                                    f"({' '.join(expected)})", source)
    return ControllerContext(ctl, ch, sidecar, sim, task, fit)


def replay(controller: str | Path | Controller | ControllerContext, goals: float | Sequence,
           character: str | None = None, backend: str | None = None, gait: bool = False) -> pd.DataFrame:
    """Simulate a controller for each goal; one row per goal, columns as in ``best_cases.csv``.

    A goal is a distance, or for a task whose cases have several parameters a tuple of them;
    a sequence is always a sequence of goals.  ``gait``: the gait figures too
    (:mod:`luxogp.analysis.gait`: take-offs, flights, hops, smoothness, work), from the same cases.
    """
    ctx = (controller if isinstance(controller, ControllerContext)
           else load_controller(controller, character, backend=backend))
    goals = ctx.cases([goals] if isinstance(goals, (int, float)) else list(goals), "goal")
    if gait:
        from luxogp.analysis.gait import gait_cases

        cases, figures = gait_cases(ctx, goals)
        return pd.concat([cases_frame(cases, ctx.fitness, ctx.layout), figures], axis=1)
    runner = ctx.runner(goals)
    try:
        cases = runner.run(ctx.controller.trees, goals)
    finally:
        runner.close()
    return cases_frame(cases, ctx.fitness, ctx.layout)


def with_gait(cases: pd.DataFrame, ctx: ControllerContext) -> pd.DataFrame:
    """The best's cases with their gait figures (:mod:`luxogp.analysis.gait`), from a replay of the same cases."""
    from luxogp.analysis.gait import gait_cases

    _, figures = gait_cases(ctx, table_cases(cases, ctx.layout))
    return pd.concat([cases, figures], axis=1)
