"""The search step of a run: the problem's evaluator on the configured engine, the loop, and the record's hooks."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence

from luxogp.pipeline.problem import Problem
from luxogp.pipeline.record import Hook, RunRecord
from luxogp.results.checkpoint import Checkpoint
from luxogp.search.evolve import Evolution, Individual
from luxogp.search.parallel import default_workers, make_evaluator
from luxogp.search.steer import Steering


def evolve(problem: Problem, record: RunRecord, hooks: Sequence[Hook] = (), resume: Checkpoint | None = None,
           stop: Callable[[], bool] | None = None, steering: Steering | None = None) -> tuple[Evolution, Individual]:
    """Evolve from the first generation, or from ``resume``'s checkpoint (checked before anything is written);
    the evaluator is closed however the search ends.  Returns the loop and its best of run.  ``steering``: the
    animator's rounds (:mod:`luxogp.pipeline.studio`)."""
    config, character, layout = problem.config, problem.character, problem.task.layout
    begin = time.perf_counter()
    evaluator = make_evaluator(problem.spec, config.workers or default_workers(), config.parallel)
    evolution = None
    try:
        pset = problem.pset()
        start = (resume.state(pset, character.n_joints, len(layout.columns), len(layout.params))
                 if resume is not None else None)  # checked before writing
        evolution = Evolution(pset, character.n_joints, config.gp, config.fitness, evaluator.evaluate, config.seed,
                              problem.schedule, hooks=[*record.hooks, *hooks], checkpoint=record.checkpoint(),
                              stop=stop, layout=layout, starts=problem.starts, steering=steering)
        return evolution, evolution.run(start)
    finally:
        if evolution is not None:  # the parent's share (tools/bench.py): the pool's pickling, and the whole
            evolution.wall.update(getattr(getattr(evaluator, "pool", None), "spent", {}))
            evolution.wall["total"] = time.perf_counter() - begin
        evaluator.close()
