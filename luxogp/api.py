"""The Python API the CLI is a thin shell over.

    >>> import luxogp
    >>> config = luxogp.load_config("configs/lamp_hop_quick.yaml", overrides=["gp.generations=3"])
    >>> result = luxogp.run(config, out="runs/try")          # doctest: +SKIP
    >>> result.log.tail()                                    # doctest: +SKIP
    >>> luxogp.replay(result.controller, goal=0.3)           # doctest: +SKIP
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from pydantic import ValidationError

from luxogp import __version__
from luxogp.character import Character, load_character, resolve_character
from luxogp.config import FitnessConfig, RunConfig, SimConfig, TaskConfig, dump_config
from luxogp.errors import ControllerFormatError
from luxogp.evolve import Evolution, Generation, Individual
from luxogp.fitness import CASE_COLUMNS, case_fitness, style
from luxogp.gp.controller import Controller
from luxogp.gp.io import read_controller, write_controller
from luxogp.gp.primitives import make_pset
from luxogp.parallel import EvalSpec, SerialEvaluator, default_workers, make_evaluator
from luxogp.results import (
    BEST,
    BEST_CASES,
    CONFIG,
    LOG,
    PLOT,
    atomic_write,
    plot_log,
    prepare_run_dir,
    write_table,
)
from luxogp.tasks import fitness_case_goals, make_task

Hook = Callable[[Generation, list[Individual]], None]


@dataclass
class RunResult:
    config: RunConfig
    run_dir: Path | None
    log: pd.DataFrame
    controller: Controller
    best_cases: pd.DataFrame
    goals: np.ndarray
    best_generation: int
    extras: dict[str, Any] = field(default_factory=dict)


def default_run_dir(config: RunConfig) -> Path:
    stamp = time.strftime("%Y%m%d-%H%M%S")
    return Path(config.output.dir) / f"{config.name}-seed{config.seed}-{stamp}"


def character_of(config: RunConfig, base_dir: Path | None = None) -> tuple[str, Path, Character]:
    """(spec as recorded in controller files, sidecar path, Character)."""
    sidecar = resolve_character(config.character, base_dir)
    return config.character, sidecar, load_character(sidecar)


def run(config: RunConfig, out: str | Path | None = None, *, force: bool = False, write: bool = True,
        hooks: Sequence[Hook] = (), base_dir: Path | None = None, source: str | None = None) -> RunResult:
    """Evolve a controller as the config says; write the run folder unless ``write=False``."""
    spec_name, sidecar, character = character_of(config, base_dir)
    task = make_task(character, config.task, config.fitness)
    goals = fitness_case_goals(config.cases.count, config.cases.goal_range, config.seed,
                               config.cases.min_spacing)
    spec = EvalSpec(str(sidecar), config.sim, config.task, config.fitness, tuple(float(g) for g in goals))
    run_dir = prepare_run_dir(Path(out) if out else default_run_dir(config), force) if write else None
    if run_dir is not None:
        atomic_write(run_dir / CONFIG, dump_config(config))

    rows: list[dict] = []

    def log_generation(gen: Generation, _population: list[Individual]) -> None:
        rows.append(gen.row())
        if run_dir is not None:
            write_table(pd.DataFrame(rows), run_dir / LOG)

    workers = config.workers or default_workers()
    evaluator = make_evaluator(spec, workers, config.parallel)
    try:
        evolution = Evolution(make_pset(task.terminals, config.gp.constant_range), character.n_joints,
                              config.gp, config.fitness, evaluator.evaluate, config.seed,
                              hooks=[log_generation, *hooks])
        best = evolution.run()
    finally:
        evaluator.close()

    log = pd.DataFrame(rows)
    meta = controller_meta(config, spec_name, character, evolution, source)
    controller = Controller(character.actuated, task.terminals, best.tokens(), meta)
    cases = cases_frame(best.cases, config.fitness)
    if run_dir is not None:
        write_controller(controller, run_dir / BEST)
        write_table(cases, run_dir / BEST_CASES)
        if config.output.plots:
            plot_log(log, run_dir / PLOT, title=config.name)
        if config.export.enabled:
            from luxogp.export.cli import export_run

            export_run(controller, run_dir, goals, config.export, character=str(sidecar))
    return RunResult(config, run_dir, log, controller, cases, goals, evolution.best_generation)


def controller_meta(config: RunConfig, spec_name: str, character: Character, evolution: Evolution,
                    source: str | None) -> dict[str, Any]:
    dump = config.to_dict()
    origin = {
        "run": config.name, "seed": config.seed, "generation": evolution.best_generation,
        "fitness": evolution.best_final, "population": config.gp.population,
        "generations": config.gp.generations, "luxogp": __version__,
    }
    if source:
        origin["config"] = source
    return {"character": spec_name, "character_digest": character.digest, "task": dump["task"],
            "sim": dump["sim"], "fitness": dump["fitness"], "origin": origin}


def cases_frame(cases: np.ndarray, fitness_cfg: FitnessConfig) -> pd.DataFrame:
    """Per-case table: raw terms, the weighted style sum and the fully phased fitness."""
    frame = pd.DataFrame(cases, columns=list(CASE_COLUMNS))
    frame["hit"] = frame["hit"].astype(bool)
    frame["failed"] = frame["failed"].astype(bool)
    frame["style"] = style(cases, fitness_cfg)
    frame["fitness"] = case_fitness(cases, fitness_cfg, 1.0)
    return frame


# --------------------------------------------------------------------------- replay


@dataclass
class ControllerContext:
    """A controller with the character and settings it was evolved with."""

    controller: Controller
    character: Character
    sidecar: Path
    sim: SimConfig
    task: TaskConfig
    fitness: FitnessConfig

    def runner(self, goals: Sequence[float] = ()):
        from luxogp.parallel import CaseRunner

        return CaseRunner(EvalSpec(str(self.sidecar), self.sim, self.task, self.fitness, tuple(goals)))


def load_controller(path_or_controller: str | Path | Controller, character: str | None = None,
                    base_dir: Path | None = None) -> ControllerContext:
    """Read a controller file (strictly) and resolve what it needs to be simulated."""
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
    try:
        sim = SimConfig.model_validate(meta.get("sim", {}))
        task = TaskConfig.model_validate(meta.get("task", {}))
        fit = FitnessConfig.model_validate(meta.get("fitness", {}))
    except ValidationError as exc:
        err = exc.errors()[0]
        raise ControllerFormatError(f"settings: {'.'.join(map(str, err['loc']))}: {err['msg']}", source) from None
    if tuple(ctl.joints) != ch.actuated:
        raise ControllerFormatError(f"joints {list(ctl.joints)} do not match character "
                                    f"'{ch.name}' ({list(ch.actuated)})", source)
    expected = make_task(ch, task, fit).terminals
    if tuple(ctl.terminals) != expected:
        raise ControllerFormatError(f"terminals {' '.join(ctl.terminals)} do not match the task's "
                                    f"({' '.join(expected)})", source)
    return ControllerContext(ctl, ch, sidecar, sim, task, fit)


def replay(controller: str | Path | Controller | ControllerContext, goals: float | Sequence[float],
           character: str | None = None) -> pd.DataFrame:
    """Simulate a controller for each goal; one row per goal, columns as in ``best_cases.csv``."""
    ctx = controller if isinstance(controller, ControllerContext) else load_controller(controller, character)
    goals = [goals] if isinstance(goals, (int, float)) else list(goals)
    runner = ctx.runner(goals)
    try:
        cases = runner.run(ctx.controller.trees, goals)
    finally:
        runner.close()
    return cases_frame(cases, ctx.fitness)


def evaluate_serial(spec: EvalSpec, trees) -> np.ndarray:
    evaluator = SerialEvaluator(spec)
    try:
        return evaluator.evaluate([trees])[0]
    finally:
        evaluator.close()
