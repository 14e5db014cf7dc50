"""The Python API the CLI is a thin shell over.

    >>> import luxogp
    >>> config = luxogp.load_config("configs/lamp_hop_quick.yaml", overrides=["gp.generations=3"])
    >>> result = luxogp.run(config, out="runs/try")          # doctest: +SKIP
    >>> result.log.tail()                                    # doctest: +SKIP
    >>> luxogp.replay(result.controller, goal=0.3)           # doctest: +SKIP
"""

from __future__ import annotations

import contextlib
import logging
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from luxogp._version import __version__
from luxogp.analysis.replay import ControllerContext, load_controller, replay, with_gait
from luxogp.character import Character, load_character, resolve_character
from luxogp.config import RunConfig, dump_config, load_config
from luxogp.errors import ConfigError, LuxoError
from luxogp.gp.controller import Controller
from luxogp.gp.io import controller_from_text, controller_text, read_controller
from luxogp.gp.primitives import make_pset
from luxogp.gp.transfer import adapt_trees
from luxogp.results.checkpoint import Checkpoint, CheckpointWriter, RunIdentity, read_checkpoint
from luxogp.results.folder import (
    BEST,
    BEST_CASES,
    CONFIG,
    LOG,
    PLOT,
    RUNNING,
    atomic_write,
    claim,
    plot_log,
    prepare_run_dir,
    remove_temporaries,
    write_table,
)
from luxogp.search.evolve import Evolution, Generation, Individual
from luxogp.search.parallel import EvalSpec, default_workers, make_evaluator
from luxogp.tasks import case_schedule, check_cases_by_rules, make_task
from luxogp.tasks.fitness import cases_frame

__all__ = ["ControllerContext", "RunResult", "check_config", "load_controller", "replay", "resume_run", "run",
           "run_config"]

Hook = Callable[[Generation, list[Individual]], None]
logger = logging.getLogger("luxogp.api")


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


def allowed_terminals(config: RunConfig, task: Any, source: str | None) -> tuple[str, ...]:
    """The task's terminals less ``gp.exclude_terminals``; a name the task does not have is a config error."""
    excluded = config.gp.exclude_terminals
    for name in excluded:
        if name not in task.terminals:
            raise ConfigError(f"gp.exclude_terminals: task '{config.task.name}' on this character has no terminal "
                              f"'{name}' (its terminals: {' '.join(task.terminals)})", source)
    allowed = tuple(t for t in task.terminals if t not in excluded)
    if not allowed:
        raise ConfigError("gp.exclude_terminals leaves the trees no terminal to read", source)
    return allowed


def start_trees(config: RunConfig, character: Character, terminals: Sequence[str],
                base_dir: Path | None) -> list[list]:
    """``gp.start_from``'s trees, adapted to this character and terminals."""
    starts = []
    for name in config.gp.start_from:
        path = Path(name)
        if not path.is_absolute() and base_dir is not None and (base_dir / path).is_file():
            path = base_dir / path
        if not path.is_file():
            raise ConfigError(f"gp.start_from: no controller file '{name}'"
                              + (f" (relative to {base_dir})" if base_dir is not None else ""))
        source = read_controller(path)  # a ControllerFormatError names the file
        try:
            starts.append(adapt_trees(source, character.actuated, terminals, config.gp.functions))
        except ValueError as exc:
            raise ConfigError(f"gp.start_from: {exc}", path) from None
    return starts


def run(config: RunConfig, out: str | Path | None = None, *, force: bool = False, write: bool = True,
        hooks: Sequence[Hook] = (), base_dir: Path | None = None, source: str | None = None,
        resume: Checkpoint | None = None, stop: Callable[[], bool] | None = None) -> RunResult:
    """Evolve a controller as the config says; write the run folder unless ``write=False``.

    The run folder gets a checkpoint after every generation; ``resume`` goes on
    from one (see :func:`resume_run`).  ``stop`` is asked after each checkpoint
    whether to end there, raising :class:`~luxogp.errors.Interrupted`.
    """
    base_dir = base_dir if base_dir is not None else config.base_dir  # relative paths: from the config file
    with named(source):
        spec_name, sidecar, character = character_of(config, base_dir)
        if resume is not None:
            resume.check(config, character.digest)
        task = make_task(character, config.task, config.fitness)
        terminals = allowed_terminals(config, task, source)
        starts = start_trees(config, character, terminals, base_dir) if resume is None else []  # else: checkpointed
        schedule = case_schedule(config.cases, config.seed, task)
        check_outputs(config, spec_name, sidecar, character, task, source)  # before anything is spent
    goals = np.array(schedule.pool)
    spec = EvalSpec(str(sidecar), config.sim, config.task, config.fitness, schedule.pool)
    if resume is not None:
        run_dir: Path | None = resume.path.parent
    else:
        run_dir = (Path(out) if out else default_run_dir(config)) if write else None

    with running(run_dir, replace=None if resume is not None else force):
        if resume is None and run_dir is not None:
            atomic_write(run_dir / CONFIG, dump_config(config))
        rows: list[dict] = list(resume.rows) if resume is not None else []
        fingerprint = simulation_fingerprint(spec)
        if resume is not None and resume.identity.fingerprint not in (None, fingerprint):
            logger.warning("luxogp: this machine simulates differently from the one that started the run "
                           "(fingerprint %s, not %s): the resumed run is valid, but not the same bits as an "
                           "uninterrupted one", fingerprint, resume.identity.fingerprint)
        identity = RunIdentity.of(config, character.digest, source, base_dir, fingerprint)

        def log_generation(gen: Generation, _population: list[Individual]) -> None:
            rows.append(gen.row())
            if run_dir is not None:
                write_table(pd.DataFrame(rows), run_dir / LOG)

        keep = []
        if run_dir is not None and config.export.enabled:  # each generation's best, for the report's slider
            from luxogp.export.generations import KeepGenerationBests

            meta = controller_meta(config, spec_name, character, (None, None), source)
            keep.append(KeepGenerationBests(run_dir, character.actuated, task.terminals, meta))
        workers = config.workers or default_workers()
        evaluator = make_evaluator(spec, workers, config.parallel)
        try:
            pset = make_pset(terminals, config.gp.constant_range, functions=config.gp.functions)
            start = (resume.state(pset, character.n_joints, len(task.layout.columns), len(task.layout.params))
                     if resume is not None else None)  # checked before writing
            save = None
            if run_dir is not None:
                writer = resume.writer() if resume is not None else CheckpointWriter(run_dir, identity)
                save = lambda state: writer(state, rows)  # noqa: E731
            evolution = Evolution(pset, character.n_joints, config.gp, config.fitness, evaluator.evaluate, config.seed,
                                  schedule, hooks=[log_generation, *keep, *hooks], checkpoint=save, stop=stop,
                                  layout=task.layout, starts=starts)
            best = evolution.run(start)
        finally:
            evaluator.close()

        meta = controller_meta(config, spec_name, character, (evolution.best_generation, evolution.best_final),
                               source)
        controller = Controller(character.actuated, task.terminals, best.tokens(), meta)
        if run_dir is not None:  # what the run found, first: nothing after it can lose it
            atomic_write(run_dir / BEST, controller_text(controller))
        try:
            log = pd.DataFrame(rows)
            found = load_controller(controller, character=str(sidecar))  # the best, ready to simulate
            cases = with_gait(cases_frame(best.cases, config.fitness, task.layout), found)
            if run_dir is not None:
                write_table(cases, run_dir / BEST_CASES)
                if config.output.plots:
                    plot_log(log, run_dir / PLOT, title=config.name)
                if config.export.enabled:
                    from luxogp.export.generations import export_generations
                    from luxogp.export.run import export_run

                    export_run(found, run_dir, goals, config.export)
                    export_generations(run_dir, lambda path: load_controller(path, character=str(sidecar)),
                                       goals, config.export)
        except LuxoError as exc:
            if run_dir is None:
                raise
            raise type(exc)(f"{exc.message} (the best controller is saved: {run_dir / BEST})", exc.source) from None
        result = RunResult(config, run_dir, log, controller, cases, goals, evolution.best_generation,
                           extras={"population": evolution.population})
    if run_dir is not None and config.output.report:  # once the folder is no longer marked as running
        from luxogp.report import write_run_report

        write_run_report(run_dir)
    return result


def check_config(config: RunConfig, base_dir: Path | None = None, source: str | None = None) -> None:
    """Everything :func:`run` checks before it evolves, without running anything (``luxogp check``): the
    character, the task and its parameters against it, the cases by the task's rules, the export clips,
    ``gp.start_from`` and ``gp.exclude_terminals``, and that the controller file can record the settings."""
    base_dir = base_dir if base_dir is not None else config.base_dir
    with named(source):
        spec_name, sidecar, character = character_of(config, base_dir)
        task = make_task(character, config.task, config.fitness)
        terminals = allowed_terminals(config, task, source)
        start_trees(config, character, terminals, base_dir)
        case_schedule(config.cases, config.seed, task)
        check_outputs(config, spec_name, sidecar, character, task, source)


@contextlib.contextmanager
def named(source: str | None) -> Iterator[None]:
    """A user's mistake found in the block names the config file it came from, if it names no file itself."""
    try:
        yield
    except LuxoError as exc:
        if exc.source is not None or source is None:
            raise
        raise type(exc)(exc.message, source) from None


def check_outputs(config: RunConfig, spec_name: str, sidecar: Path, character: Character, task: Any,
                  source: str | None) -> None:
    """Before a run spends anything: its export clips obey the task's rules, and a controller file with its
    settings can be written and read back (else a finished run could not save what it found)."""
    from luxogp.gp.tree import Const
    from luxogp.registry import RegistryError, backends, exporters, phases, samplers, selections

    # every plugin the run will use, imported now: a misspelt module:attr is found before a generation is spent
    used = [(selections, config.gp.selection), (phases, config.fitness.phase), (samplers, config.cases.sampling),
            (backends, config.sim.backend)]
    used += [(exporters, f) for f in config.export.formats] if config.export.enabled else []
    for kind, name in used:
        try:
            kind.get(name)
        except RegistryError as exc:
            raise ConfigError(exc.message, source) from None
    clips = config.export.clips
    if config.export.enabled and clips != "cases":
        check_cases_by_rules(task, [tuple(c) if isinstance(c, (list, tuple)) else c for c in clips], "export.clips")
    meta = controller_meta(config, spec_name, character, (0, 0.0), source)
    trial = Controller(character.actuated, task.terminals, tuple((Const(0.0),) for _ in character.actuated), meta)
    try:
        load_controller(controller_from_text(controller_text(trial)), character=str(sidecar))
    except (LuxoError, ValueError) as exc:
        raise ConfigError(f"a controller file cannot record these settings: {exc}", source) from None


@contextlib.contextmanager
def running(run_dir: Path | None, replace: bool | None = None) -> Iterator[None]:
    """Mark ``run_dir`` as being run by this process (``.running``) for the block.

    A second process that tries to run the same folder at the same time gets a one-line
    error; the mark of a process that died is taken over.  ``luxogp serve`` reads it.
    With ``replace`` not None the folder is a new run's: created, and an existing one
    refused unless ``replace`` is true, when it is emptied, both under the mark.
    """
    if run_dir is None:
        yield
        return
    if replace is not None:
        if run_dir.exists() and not run_dir.is_dir():
            raise LuxoError("exists and is not a folder", run_dir)
        try:
            run_dir.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise LuxoError(f"cannot create run folder: {exc.strerror}", run_dir) from None
    with claim(run_dir / RUNNING) as holder:
        if holder is not None:
            raise LuxoError(f"is being run by another process ({holder}); wait for it, or stop it first", run_dir)
        if replace is not None:
            prepare_run_dir(run_dir, replace)
        yield


def simulation_fingerprint(spec: EvalSpec) -> str:
    """How this machine simulates the run's world (the simulation fingerprint: CaseRunner.fingerprint)."""
    from luxogp.search.parallel import CaseRunner

    runner = CaseRunner(spec)
    try:
        return runner.fingerprint
    finally:
        runner.close()


def resume_run(run_dir: str | Path, overrides: Sequence[str] = (), hooks: Sequence[Hook] = (),
               stop: Callable[[], bool] | None = None) -> RunResult:
    """Go on with the run in ``run_dir`` from its checkpoint, with the config it was started with.

    ``overrides`` may change only what does not change results (``workers``,
    ``parallel.*``); the checkpoint is refused if the config, the character or
    the library versions differ from those it was made with.
    """
    run_dir = Path(run_dir)
    config = run_config(run_dir, overrides)
    saved = read_checkpoint(run_dir)
    remove_temporaries(run_dir)
    base_dir = Path(saved.identity.base_dir) if saved.identity.base_dir else None
    return run(config, run_dir, hooks=hooks, base_dir=base_dir, source=saved.identity.source, resume=saved,
               stop=stop)


def run_config(run_dir: str | Path, overrides: Sequence[str] = ()) -> RunConfig:
    """The resolved config a run folder was started with (``config.yaml``)."""
    run_dir = Path(run_dir)
    if not (run_dir / CONFIG).is_file():
        raise LuxoError("not a run folder (it has no config.yaml)", run_dir)
    return load_config(run_dir / CONFIG, list(overrides))


def controller_meta(config: RunConfig, spec_name: str, character: Character, best: tuple[int | None, float | None],
                    source: str | None) -> dict[str, Any]:
    """A controller file's settings and origin; ``best`` is the (generation, fitness) it was found with."""
    dump = config.to_dict()
    origin = {
        "run": config.name, "seed": config.seed, "generation": best[0],
        "fitness": _finite(best[1]), "population": config.gp.population,
        "generations": config.gp.generations, "luxogp": __version__,
    }
    if source:
        origin["config"] = source
    if config.gp.start_from:
        origin["start_from"] = list(config.gp.start_from)
    task = {k: v for k, v in dump["task"].items()  # hop has no params, most tasks no added terms
            if not (k in ("params", "terms", "term_params") and not v)}
    sim = {k: v for k, v in dump["sim"].items() if not (k == "backend_params" and not v)}
    fitness = {k: v for k, v in dump["fitness"].items() if not (k == "phase_params" and not v)}
    return {"character": spec_name, "character_digest": character.digest, "task": task,
            "sim": sim, "fitness": fitness, "origin": origin}


def _finite(value: Any) -> Any:
    """A number a controller file can hold (nil for a non-finite one: a run is never lost to its record)."""
    return value if not isinstance(value, float) or np.isfinite(value) else None
