"""Evaluators: simulate individuals' fitness cases serially or in a process pool.

Every evaluator has the same contract: ``evaluate(batch)`` takes a list of
individuals (each a tuple of token trees) and returns one array of raw
per-case terms per individual, in order.  Workers hold one world each, loaded
once; nothing random happens in them, so results do not depend on how the work
is split.
"""

from __future__ import annotations

import multiprocessing as mp
import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from luxogp.config import FitnessConfig, SimConfig, TaskConfig
from luxogp.gp.controller import compile_trees
from luxogp.gp.tree import Token

Trees = tuple[tuple[Token, ...], ...]


@dataclass(frozen=True)
class EvalSpec:
    """Everything a worker needs to build its world (picklable)."""

    character: str  # sidecar path
    sim: SimConfig
    task: TaskConfig
    fitness: FitnessConfig
    goals: tuple[float, ...]


class Evaluator(Protocol):
    def evaluate(self, batch: Sequence[Trees]) -> list[np.ndarray]: ...

    def close(self) -> None: ...


class CaseRunner:
    """A world, a task and the fitness cases: simulates controllers in this process."""

    def __init__(self, spec: EvalSpec) -> None:
        from luxogp.character import load_character
        from luxogp.sim import make_world
        from luxogp.tasks import make_task

        self.spec = spec
        self.character = load_character(spec.character)
        self.world = make_world(self.character, spec.sim)
        self.task = make_task(self.character, spec.task, spec.fitness)

    def run(self, trees: Trees, goals: Sequence[float] | None = None, on_step=None) -> np.ndarray:
        from luxogp.sim import simulate

        fn = compile_trees(trees, self.task.terminals)
        goals = self.spec.goals if goals is None else goals
        return np.stack([simulate(self.world, fn, self.task.episode(g), self.spec.task.duration, on_step)
                         for g in goals])

    def close(self) -> None:
        self.world.close()


class SerialEvaluator:
    def __init__(self, spec: EvalSpec) -> None:
        self.runner = CaseRunner(spec)

    def evaluate(self, batch: Sequence[Trees]) -> list[np.ndarray]:
        return [self.runner.run(trees) for trees in batch]

    def close(self) -> None:
        self.runner.close()


_RUNNER: CaseRunner | None = None


def _init_worker(spec: EvalSpec) -> None:
    global _RUNNER
    _RUNNER = CaseRunner(spec)


def _run_batch(batch: Sequence[Trees]) -> list[np.ndarray]:
    assert _RUNNER is not None
    return [_RUNNER.run(trees) for trees in batch]


class PoolEvaluator:
    """A local process pool; individuals are sent in batches to keep overhead low."""

    def __init__(self, spec: EvalSpec, workers: int, batches_per_worker: int = 4) -> None:
        self.workers = workers
        self.batches_per_worker = batches_per_worker
        ctx = mp.get_context("forkserver" if "forkserver" in mp.get_all_start_methods() else "spawn")
        self.pool = ctx.Pool(workers, initializer=_init_worker, initargs=(spec,))

    def evaluate(self, batch: Sequence[Trees]) -> list[np.ndarray]:
        if not batch:
            return []
        n = max(1, min(len(batch), self.workers * self.batches_per_worker))
        size = -(-len(batch) // n)
        chunks = [list(batch[i:i + size]) for i in range(0, len(batch), size)]
        out: list[np.ndarray] = []
        for part in self.pool.map(_run_batch, chunks, chunksize=1):
            out.extend(part)
        return out

    def close(self) -> None:
        self.pool.terminate()
        self.pool.join()


def default_workers() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def make_evaluator(spec: EvalSpec, workers: int) -> Evaluator:
    return SerialEvaluator(spec) if workers <= 1 else PoolEvaluator(spec, workers)
