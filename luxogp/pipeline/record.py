"""The record a run keeps in its folder, attached to the search as hooks.

At the start the resolved config (``config.yaml``); after every generation its row of ``log.csv``, a
checkpoint and, with an export, that generation's best (for the report's slider); at the end the best
controller first (nothing after it can lose it), its cases with their gait, the plot, the exported motion
and, once the folder is no longer marked as running, the report.  A run with no folder (``write=False``)
keeps the rows only.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pandas as pd

from luxogp.analysis.replay import ControllerContext, load_controller, with_gait
from luxogp.errors import LuxoError
from luxogp.gp.controller import Controller
from luxogp.gp.io import controller_text
from luxogp.pipeline.problem import Problem
from luxogp.results.checkpoint import Checkpoint, CheckpointWriter, RunIdentity
from luxogp.results.folder import BEST, BEST_CASES, CONFIG, LOG, PLOT, atomic_write, plot_log, write_table
from luxogp.search.evolve import EvolutionState, Generation, Individual
from luxogp.tasks.fitness import cases_frame

Hook = Callable[[Generation, list[Individual]], None]


class RunRecord:
    """What a run writes, and when: :meth:`start`, :attr:`hooks` and :attr:`checkpoint` during the search,
    :meth:`finish` with the best, :meth:`report` after the folder's mark is gone."""

    def __init__(self, problem: Problem, run_dir: Path | None, resume: Checkpoint | None = None) -> None:
        self.problem, self.run_dir, self.resume = problem, run_dir, resume
        self.rows: list[dict] = list(resume.rows) if resume is not None else []
        self.identity: RunIdentity | None = None

    def start(self) -> None:
        """A new run's resolved config, first of all."""
        if self.run_dir is not None and self.resume is None:
            from luxogp.config import dump_config

            atomic_write(self.run_dir / CONFIG, dump_config(self.problem.config))

    def identify(self, fingerprint: str) -> None:
        """What its checkpoints must match to be resumed, with how this machine simulates."""
        p = self.problem
        self.identity = RunIdentity.of(p.config, p.character.digest, p.source, p.base_dir, fingerprint)

    @property
    def hooks(self) -> list[Hook]:
        """The per-generation hooks: the log's row, and with an export each generation's best kept."""
        hooks: list[Hook] = [self.log_generation]
        p = self.problem
        if self.run_dir is not None and p.config.export.enabled:  # each generation's best, for the report's slider
            from luxogp.export.generations import KeepGenerationBests

            meta = p.meta((None, None))
            hooks.append(KeepGenerationBests(self.run_dir, p.character.actuated, p.task.terminals, meta))
        return hooks

    def log_generation(self, gen: Generation, _population: list[Individual]) -> None:
        self.rows.append(gen.row())
        if self.run_dir is not None:
            write_table(pd.DataFrame(self.rows), self.run_dir / LOG)

    def checkpoint(self) -> Callable[[EvolutionState], Path] | None:
        """What writes a checkpoint after every generation (a resumed run's journal is taken up where its last
        checkpoint left it); None for a run without a folder."""
        if self.run_dir is None:
            return None
        writer = self.resume.writer() if self.resume is not None else CheckpointWriter(self.run_dir, self.identity)
        return lambda state: writer(state, self.rows)

    def finish(self, controller: Controller, best: Individual) -> tuple[pd.DataFrame, pd.DataFrame, ControllerContext]:
        """The best controller first, then its cases (with their gait), the plot and the exports; a failure
        after the controller is written says it is saved.  Returns the log, the cases and the best, loaded."""
        p, run_dir = self.problem, self.run_dir
        if run_dir is not None:  # what the run found, first: nothing after it can lose it
            atomic_write(run_dir / BEST, controller_text(controller))
        try:
            log = pd.DataFrame(self.rows)
            found = load_controller(controller, character=str(p.sidecar))  # the best, ready to simulate
            cases = with_gait(cases_frame(best.cases, p.config.fitness, p.task.layout), found)
            if run_dir is not None:
                write_table(cases, run_dir / BEST_CASES)
                if p.config.output.plots:
                    plot_log(log, run_dir / PLOT, title=p.config.name)
                self.export(found)
        except LuxoError as exc:
            if run_dir is None:
                raise
            raise type(exc)(f"{exc.message} (the best controller is saved: {run_dir / BEST})", exc.source) from None
        return log, cases, found

    def export(self, found: ControllerContext) -> list[Path]:
        """The best's motion on the export's clips, and each kept generation's best (``generations.glb``)."""
        p, run_dir = self.problem, self.run_dir
        if run_dir is None or not p.config.export.enabled:
            return []
        from luxogp.export.generations import export_generations
        from luxogp.export.run import export_run
        from luxogp.search.parallel import default_workers

        goals = p.schedule.pool
        written = export_run(found, run_dir, goals, p.config.export, p.config.workers or default_workers())
        written += export_generations(run_dir, lambda path: load_controller(path, character=str(p.sidecar)),
                                      goals, p.config.export) or []
        return written

    def report(self) -> None:
        """``report.html``, once the folder is no longer marked as running."""
        if self.run_dir is not None and self.problem.config.output.report:
            from luxogp.report import write_run_report

            write_run_report(self.run_dir)


__all__ = ["Hook", "RunRecord"]
