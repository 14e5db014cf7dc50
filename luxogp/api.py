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

import pandas as pd

from luxogp.analysis.replay import ControllerContext, load_controller, replay
from luxogp.config import RunConfig, load_config
from luxogp.errors import LuxoError
from luxogp.gp.controller import Controller
from luxogp.pipeline import Problem, RunRecord
from luxogp.pipeline.evolution import evolve
from luxogp.pipeline.record import Hook
from luxogp.pipeline.studio import Seen, rounds
from luxogp.results.checkpoint import Checkpoint, read_checkpoint
from luxogp.results.folder import CONFIG, RUNNING, claim, prepare_run_dir, remove_temporaries
from luxogp.results.picks import PicksJournal
from luxogp.search.parallel import EvalSpec
from luxogp.search.steer import Gallery, Picks
from luxogp.tasks import Case
from luxogp.tasks.fitness import cases_frame

__all__ = ["ControllerContext", "RunResult", "cases_frame", "check_config", "load_controller", "replay", "resume_run",
           "run", "run_config"]

logger = logging.getLogger("luxogp.api")


@dataclass
class RunResult:
    config: RunConfig
    run_dir: Path | None
    log: pd.DataFrame
    controller: Controller
    best_cases: pd.DataFrame
    goals: tuple[Case, ...]  # the training cases
    best_generation: int
    extras: dict[str, Any] = field(default_factory=dict)


def default_run_dir(config: RunConfig) -> Path:
    stamp = time.strftime("%Y%m%d-%H%M%S")
    return Path(config.output.dir) / f"{config.name}-seed{config.seed}-{stamp}"


def run(config: RunConfig, out: str | Path | None = None, *, force: bool = False, write: bool = True,
        hooks: Sequence[Hook] = (), base_dir: Path | None = None, source: str | None = None,
        resume: Checkpoint | None = None, stop: Callable[[], bool] | None = None,
        studio: tuple[str, int] | None = None, picks: str | Path | None = None,
        choose: Callable[[Gallery, list[Seen]], Picks] | None = None) -> RunResult:
    """Evolve a controller as the config says; write the run folder unless ``write=False``.

    The run folder gets a checkpoint after every generation; ``resume`` goes on
    from one (see :func:`resume_run`).  ``stop`` is asked after each checkpoint
    whether to end there, raising :class:`~luxogp.errors.Interrupted`.

    The animator's rounds (``interactive:``): ``studio`` (host, port) serves the gallery and waits for a
    person's picks; ``choose(gallery, seen)`` is a scripted animator; ``picks`` replays a journal of them
    (``picks.jsonl``).  A resumed run reads its own journal, so it can finish unattended.
    """
    base_dir = base_dir if base_dir is not None else config.base_dir  # relative paths: from the config file
    problem = Problem.pose(config, base_dir, source, resume)  # every check, before anything is spent
    if picks is not None:
        PicksJournal(Path(picks), required=True).entries()  # a journal to replay is read before anything is written
    if resume is not None:
        run_dir: Path | None = resume.path.parent
    else:
        run_dir = (Path(out) if out else default_run_dir(config)) if write else None
    record = RunRecord(problem, run_dir, resume)
    with running(run_dir, replace=None if resume is not None else force):
        record.start()  # the resolved config, first
        record.identify(machine_fingerprint(problem, resume))
        with rounds(problem, run_dir, studio=studio, picks=picks, choose=choose, stop=stop) as steering:
            evolution, best = evolve(problem, record, hooks, resume, stop, steering)
        controller = problem.controller(best.tokens(), (evolution.best_generation, evolution.best_final))
        log, cases, _ = record.finish(controller, best)  # the best controller first, then its cases and exports
        result = RunResult(config, run_dir, log, controller, cases, problem.schedule.pool, evolution.best_generation,
                           extras={"population": evolution.population, "wall": dict(evolution.wall)})
    record.report()  # once the folder is no longer marked as running
    return result


def machine_fingerprint(problem: Problem, resume: Checkpoint | None) -> str:
    """How this machine simulates the run's world; a resume on one that simulates otherwise is warned of."""
    fingerprint = simulation_fingerprint(problem.spec)
    if resume is not None and resume.identity.fingerprint not in (None, fingerprint):
        logger.warning("luxogp: this machine simulates differently from the one that started the run "
                       "(fingerprint %s, not %s): the resumed run is valid, but not the same bits as an "
                       "uninterrupted one", fingerprint, resume.identity.fingerprint)
    return fingerprint


def check_config(config: RunConfig, base_dir: Path | None = None, source: str | None = None) -> Problem:
    """Everything :func:`run` checks before it evolves, without running anything (``luxogp check``): the
    character, the task and its parameters against it, the cases by the task's rules, the export clips,
    ``gp.start_from`` and ``gp.exclude_terminals``, and that the controller file can record the settings."""
    return Problem.pose(config, base_dir if base_dir is not None else config.base_dir, source)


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
               stop: Callable[[], bool] | None = None, **rounds_: Any) -> RunResult:
    """Go on with the run in ``run_dir`` from its checkpoint, with the config it was started with.

    ``rounds_`` (``studio``, ``picks``, ``choose``) as :func:`run` takes them; the run's own journal of picks is
    read either way.  ``overrides`` may change only what does not change results (``workers``,
    ``parallel.*``); the checkpoint is refused if the config, the character or
    the library versions differ from those it was made with.
    """
    run_dir = Path(run_dir)
    config = run_config(run_dir, overrides)
    saved = read_checkpoint(run_dir)
    remove_temporaries(run_dir)
    base_dir = Path(saved.identity.base_dir) if saved.identity.base_dir else None
    return run(config, run_dir, hooks=hooks, base_dir=base_dir, source=saved.identity.source, resume=saved,
               stop=stop, **rounds_)


def run_config(run_dir: str | Path, overrides: Sequence[str] = ()) -> RunConfig:
    """The resolved config a run folder was started with (``config.yaml``)."""
    run_dir = Path(run_dir)
    if not (run_dir / CONFIG).is_file():
        raise LuxoError("not a run folder (it has no config.yaml)", run_dir)
    return load_config(run_dir / CONFIG, list(overrides))
