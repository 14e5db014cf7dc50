"""Evaluators: simulate individuals' fitness cases serially or in a process pool.

Every evaluator has the same contract: ``evaluate(batch, goals)`` takes a list
of individuals (each a tuple of token trees) and, per individual, the goals to
simulate it on (``None``: the spec's goals); it returns one array of raw
per-case terms per individual, a row per goal, in order.  Workers hold one world each, loaded
once; nothing random happens in them, so results do not depend on how the work
is split.

Faults: an individual that uses more than ``parallel.time_limit`` seconds of CPU
fails all its cases (checked between physics steps; the process pool also kills
a worker stuck inside the engine).  A pool worker that dies is replaced and its
individuals are simulated again (:mod:`luxogp.search.pool`).  Dask reschedules the
tasks of lost workers itself.
"""

from __future__ import annotations

import logging
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from luxogp.config import FitnessConfig, ParallelConfig, SimConfig, TaskConfig
from luxogp.gp.controller import controller_code
from luxogp.gp.tree import Token
from luxogp.sim.program import OutOfTime, clock
from luxogp.tasks.case import Case

log = logging.getLogger("luxogp.search.parallel")

Trees = tuple[tuple[Token, ...], ...]
Goals = tuple[Case, ...]
Item = tuple[Trees, Goals | None]


def items(batch: Sequence[Trees], goals: Sequence[Goals | None] | None) -> list[Item]:
    return list(zip(batch, [None] * len(batch) if goals is None else goals, strict=True))


@dataclass(frozen=True)
class EvalSpec:
    """Everything a worker needs to build its world (picklable)."""

    character: str  # sidecar path
    sim: SimConfig
    task: TaskConfig
    fitness: FitnessConfig
    goals: tuple[Case, ...]


class Evaluator(Protocol):
    def evaluate(self, batch: Sequence[Trees], goals: Sequence[Goals | None] | None = None) -> list[np.ndarray]: ...

    def close(self) -> None: ...


#: the simulation fingerprint's case (CaseRunner.fingerprint): every joint crouches, then extends, a hop that
#: exercises contacts, flight and landing
PROBE_TREE = "(ifltz (- t 0.25) -20 30)"
PROBE_GOAL = 0.3


class CaseRunner:
    """A world, a task and the fitness cases: simulates controllers in this process."""

    def __init__(self, spec: EvalSpec) -> None:
        from luxogp.character import load_character
        from luxogp.sim import make_world
        from luxogp.tasks import make_task

        self.spec = spec
        self.character = load_character(spec.character)
        self.task = make_task(self.character, spec.task, spec.fitness)
        self.world = make_world(self.character, spec.sim, self.task.props)
        self._fingerprint: str | None = None

    @property
    def fingerprint(self) -> str:
        """How this process simulates, in 16 hex digits: the bits of one fixed, short fitness case, computed once.

        luxogp's own arithmetic gives the same bits on every CPU (:mod:`luxogp.core.exact`), but the physics
        engine's does not quite: pybullet's trigonometry goes through the C library's maths functions, and
        glibc takes an FMA code path on CPUs with FMA and AVX2 and another, which rounds differently, on older
        ones.  Two machines with the same fingerprint simulate alike; a run whose workers differ would depend
        on which worker ran what, so the Dask evaluator refuses that, and a resume on a machine that simulates
        differently says so.  A task whose fitness cases have several parameters names its probe case
        (``probe_case``).
        """
        if self._fingerprint is None:
            import hashlib

            from luxogp.gp.io import parse_tree
            from luxogp.gp.sexpr import parse

            trees = (tuple(parse_tree(parse(PROBE_TREE)[0], set(self.task.terminals))),) * self.character.n_joints
            cases = np.asarray(self.run(trees, (self.task.probe_case,)), dtype="<f8")
            self._fingerprint = hashlib.sha256(cases.tobytes()).hexdigest()[:16]
        return self._fingerprint

    def run(self, trees: Trees, goals: Sequence[Case] | None = None, on_step=None,
            deadline: float = math.inf) -> np.ndarray:
        from luxogp.sim import simulate
        from luxogp.sim.program import build_program

        program = build_program(self.world, controller_code(trees, self.task.terminals), self.task)
        goals = self.spec.goals if goals is None else goals
        rows = []
        for g in goals:
            episode = self.task.episode(g)
            rows.append(simulate(self.world, program, episode, episode.case_time, on_step, deadline))
        return np.stack(rows)

    def evaluate(self, trees: Trees, time_limit: float | None = None, goals: Goals | None = None) -> np.ndarray:
        """:meth:`run` over ``goals`` (the spec's by default); past ``time_limit`` s of CPU time every case fails."""
        goals = self.spec.goals if goals is None else goals
        if time_limit is None:
            return self.run(trees, goals)
        try:
            return self.run(trees, goals, deadline=clock() + time_limit)
        except OutOfTime:
            log.warning("luxogp: a controller ran out of time (%g s); its cases count as failed", time_limit)
            return failed_cases(self.task, self.character, goals)

    def close(self) -> None:
        self.world.close()


def failed_cases(task, character, goals: Sequence[Case]) -> np.ndarray:
    """Every case failed, as the task scores a simulation that blew up."""
    rows = []
    for goal in goals:
        episode = task.episode(goal)
        episode.fail()
        rows.append(episode.row(character))
    return np.stack(rows)


class SerialEvaluator:
    def __init__(self, spec: EvalSpec, time_limit: float | None = None) -> None:
        self.runner = CaseRunner(spec)
        self.time_limit = time_limit

    def evaluate(self, batch: Sequence[Trees], goals: Sequence[Goals | None] | None = None) -> list[np.ndarray]:
        return [self.runner.evaluate(trees, self.time_limit, g) for trees, g in items(batch, goals)]

    def close(self) -> None:
        self.runner.close()


_RUNNER: CaseRunner | None = None
_TIME_LIMIT: float | None = None


def _init_worker(spec: EvalSpec, time_limit: float | None = None) -> None:
    global _RUNNER, _TIME_LIMIT
    _RUNNER, _TIME_LIMIT = CaseRunner(spec), time_limit


def _run_one(item: Item) -> np.ndarray:
    assert _RUNNER is not None
    trees, goals = item
    return _RUNNER.evaluate(trees, _TIME_LIMIT, goals)


class PoolEvaluator:
    """A local process pool; individuals are sent in batches to keep overhead low.

    Supervised (:class:`luxogp.search.pool.SupervisedPool`): a worker that dies is
    replaced and its individuals run again, at most ``retries`` more times each;
    a worker stuck for well past ``time_limit`` is killed and its individual fails.
    """

    def __init__(self, spec: EvalSpec, workers: int, batches_per_worker: int = 4, time_limit: float | None = None,
                 retries: int = 2) -> None:
        from luxogp.character import load_character
        from luxogp.search.pool import SupervisedPool
        from luxogp.tasks import make_task

        self.workers = workers
        self.batches_per_worker = batches_per_worker
        character = load_character(spec.character)
        task = make_task(character, spec.task, spec.fitness)
        default = spec.goals

        def failed(item: Item, _why) -> np.ndarray:
            return failed_cases(task, character, default if item[1] is None else item[1])

        # Past the soft limit (CPU time) the worker fails the individual itself; the hard one (wall time,
        # the process's stops not counted) is for a stuck engine.
        hard_limit = None if time_limit is None else 1.5 * time_limit + 10.0
        self.pool = SupervisedPool(workers, _run_one, failed, init=_init_worker,
                                   init_args=(spec, time_limit), time_limit=hard_limit, retries=retries)

    def evaluate(self, batch: Sequence[Trees], goals: Sequence[Goals | None] | None = None) -> list[np.ndarray]:
        work = items(batch, goals)
        indices = split(range(len(work)), self.workers * self.batches_per_worker)
        return self.pool.map(work, indices)

    def close(self) -> None:
        self.pool.close()


_DASK_RUNNERS: dict[EvalSpec, CaseRunner] = {}


def _dask_run_batch(spec: EvalSpec, batch: Sequence[Item],
                    time_limit: float | None = None) -> tuple[str, str, list[np.ndarray]]:
    """Runs on a Dask worker: one world per worker process and spec, built on first use.

    Returns the worker's address and simulation fingerprint with the results.
    """
    from distributed import get_worker

    runner = _DASK_RUNNERS.get(spec)
    if runner is None:
        for old in _DASK_RUNNERS.values():
            old.close()
        _DASK_RUNNERS.clear()
        runner = _DASK_RUNNERS[spec] = CaseRunner(spec)
    results = [runner.evaluate(trees, time_limit, goals) for trees, goals in batch]
    return get_worker().address, runner.fingerprint, results


class DaskEvaluator:
    """Evaluation on a Dask cluster: an existing scheduler, or a local cluster of processes.

    Lost workers are survived by Dask itself: their tasks are rescheduled on the
    others (``retries`` more times on failure).  Workers need only luxogp installed.
    """

    def __init__(self, spec: EvalSpec, address: str | None = None, workers: int | None = None,
                 batches_per_worker: int = 4, retries: int = 3, time_limit: float | None = None) -> None:
        from distributed import Client, LocalCluster

        from luxogp.errors import LuxoError

        self.cluster = None
        try:
            if address:
                self.client = Client(address, timeout="10s")
            else:
                self.cluster = LocalCluster(n_workers=workers or default_workers(), threads_per_worker=1,
                                            processes=True, dashboard_address=None)
                self.client = Client(self.cluster)
        except OSError as exc:
            raise LuxoError(f"cannot reach the Dask scheduler: {exc}", address) from None
        if self.cluster is not None:  # a local cluster's workers come up after it: give each a copy of the spec
            self.client.wait_for_workers(workers or default_workers(), timeout=60)
        self.spec = spec  # as CaseRunner's; the workers' copies are self.scattered
        self.scattered = self.client.scatter(spec, broadcast=True)
        self.batches_per_worker = batches_per_worker
        self.retries = retries
        self.time_limit = time_limit
        self.fingerprint: str | None = None  # of the first worker that answered; every other must match it
        self.first_worker = ""

    @property
    def workers(self) -> int:
        return max(1, len(self.client.scheduler_info()["workers"]))

    def evaluate(self, batch: Sequence[Trees], goals: Sequence[Goals | None] | None = None) -> list[np.ndarray]:
        chunks = split(items(batch, goals), self.workers * self.batches_per_worker)
        parts = self._run(chunks)
        for address, fingerprint, _ in parts:
            if self.fingerprint is None:
                self.fingerprint, self.first_worker = fingerprint, address
            elif fingerprint != self.fingerprint:
                from luxogp.errors import LuxoError

                raise LuxoError(f"Dask worker {address} simulates differently from {self.first_worker} (fingerprint "
                                f"{fingerprint} against {self.fingerprint}): their CPUs' maths libraries round "
                                "differently, so the results would depend on which worker ran what; use workers "
                                "of one kind of CPU")
        return [cases for _, _, part in parts for cases in part]

    def _run(self, chunks: list) -> list:
        """Every chunk's result.  A chunk whose task the scheduler cancelled (it can forget a task whose
        worker died mid-run) is submitted again, up to ``retries`` times; results do not depend on where
        a chunk runs."""
        from concurrent.futures import CancelledError

        parts: list = [None] * len(chunks)
        for attempt in range(self.retries + 1):
            todo = [i for i, part in enumerate(parts) if part is None]
            if not todo:
                break
            futures = self.client.map(_dask_run_batch, [self.scattered] * len(todo), [chunks[i] for i in todo],
                                      [self.time_limit] * len(todo), pure=False, retries=self.retries)
            cancelled = False
            for i, future in zip(todo, futures, strict=True):
                try:
                    parts[i] = future.result()
                except CancelledError:
                    if attempt == self.retries:
                        raise
                    cancelled = True
            if cancelled:  # the copies of the spec may have died with their workers ("lost dependencies")
                self.scattered = self.client.scatter(self.spec, broadcast=True)
        return parts

    def close(self) -> None:
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()


def split(batch: Sequence[Trees], parts: int) -> list[list[Trees]]:
    """``batch`` in at most ``parts`` contiguous chunks of near-equal size, in order."""
    if not batch:
        return []
    n = max(1, min(len(batch), parts))
    size = -(-len(batch) // n)
    return [list(batch[i:i + size]) for i in range(0, len(batch), size)]


def default_workers() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def local_engine(spec: EvalSpec, workers: int, parallel: ParallelConfig) -> Evaluator:
    """The ``local`` engine: serial in this process for one worker, else a :class:`PoolEvaluator`."""
    if workers <= 1:
        return SerialEvaluator(spec, parallel.time_limit)
    return PoolEvaluator(spec, workers, parallel.batches_per_worker, parallel.time_limit, parallel.retries)


def dask_engine(spec: EvalSpec, workers: int, parallel: ParallelConfig) -> Evaluator:
    """The ``dask`` engine: :class:`DaskEvaluator` on ``parallel.address``, or on a local cluster."""
    return DaskEvaluator(spec, parallel.address, workers, parallel.batches_per_worker,
                         retries=parallel.retries, time_limit=parallel.time_limit)


def make_evaluator(spec: EvalSpec, workers: int, parallel: ParallelConfig | None = None) -> Evaluator:
    """The configured engine (:data:`luxogp.registry.engines`: ``local``, ``dask``, or a plugin's).

    An engine is a factory ``(spec, workers, parallel) -> Evaluator`` (``parallel.engine_params`` holds its
    own settings); whatever it is, it must give each individual the rows :class:`CaseRunner` gives, so that
    results do not depend on the engine or the number of workers (``luxogp.testing.EngineContract``)."""
    from luxogp.registry import engines

    parallel = parallel or ParallelConfig()
    return engines.get(parallel.engine)(spec, workers, parallel)
