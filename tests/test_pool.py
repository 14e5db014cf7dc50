"""Faults during evaluation: dying and hanging workers, controllers that run out of time or blow up."""

import os
import signal
import threading
import time
import types

import numpy as np
import pytest
from helpers import slow_echo, tiny_config

import luxogp
from luxogp.gp.controller import compile_trees  # noqa: F401  (the workers import it too)
from luxogp.gp.tree import Const, Op, Var
from luxogp.search import pool as pool_module
from luxogp.search.parallel import CaseRunner, EvalSpec, PoolEvaluator, SerialEvaluator
from luxogp.search.pool import SupervisedPool, WorkerError
from luxogp.tasks.hop import COL

pytestmark = pytest.mark.faults


def given_up(item, reason):
    return ("gave up", item[0], reason.split(" ", 2)[-1])


@pytest.fixture
def pool():
    pools = []

    def make(workers=2, **kw):
        p = SupervisedPool(workers, slow_echo, given_up, **kw)
        pools.append(p)
        return p

    yield make
    for p in pools:
        p.close()


def kill_when_busy(pool, sig, count=1):
    """Send ``sig`` to a busy worker, ``count`` times (each time to whichever worker is busy then)."""
    killed = []

    def run():
        deadline = time.time() + 20
        while len(killed) < count and time.time() < deadline:
            busy = pool.busy_pids()
            if busy and busy[0] not in killed:
                time.sleep(0.05)  # inside the item, not between items
                if busy[0] in pool.busy_pids():
                    os.kill(busy[0], sig)
                    killed.append(busy[0])
            time.sleep(0.005)

    thread = threading.Thread(target=run, daemon=True)
    thread.start()
    return thread, killed


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGSEGV])
def test_dead_worker_is_replaced_and_its_items_run_again(pool, sig, fault_counts):
    p = pool(2)
    items = [(i, 0.2) for i in range(6)]
    thread, killed = kill_when_busy(p, sig)
    assert p.map(items, [[0, 1, 2], [3, 4, 5]]) == list(range(6))
    thread.join()
    assert len(killed) == 1 and p.deaths == 1 and p.given_up == 0
    assert not set(killed) & set(p.pids())
    assert p.map([(7, 0.0)], [[0]]) == [7]  # the replacement works
    fault_counts["faults injected"] += len(killed)


def test_item_that_keeps_killing_its_worker_is_given_up_after_retries(pool, fault_counts):
    p = pool(1, retries=1)
    thread, killed = kill_when_busy(p, signal.SIGKILL, count=2)
    out = p.map([("a", 0.0), ("b", 1.0), ("c", 0.0)], [[0, 1, 2]])
    assert out == ["a", ("gave up", "b", "died (killed by SIGKILL)"), "c"]
    thread.join()
    assert p.deaths == 2 and p.given_up == 1
    fault_counts["faults injected"] += len(killed)


def test_hanging_worker_is_killed_and_its_item_given_up(pool, fault_counts):
    p = pool(2, time_limit=0.5)
    start = time.monotonic()
    out = p.map([(0, 0.0), ("hang", 60.0), (2, 0.0), (3, 0.1)], [[0, 1], [2, 3]])
    assert out[0] == 0 and out[2:] == [2, 3]
    assert out[1][:2] == ("gave up", "hang") and "no progress" in out[1][2]
    assert time.monotonic() - start < 10 and p.deaths == 1
    fault_counts["faults injected"] += 1


def test_time_the_supervisor_was_stopped_does_not_count_as_no_progress(pool, monkeypatch):
    """Ctrl-Z or a paused VM: the clock jumps while the supervisor waits; the worker is not killed for it."""
    p = pool(1, time_limit=3.0)
    real_wait, real_monotonic = pool_module.wait, time.monotonic
    jump = {"offset": 0.0, "done": False}

    def stopped_during_wait(objects, timeout=None):
        if not jump["done"] and any(s.todo for s in p.slots):  # stopped for 10 min while an item is being worked on
            jump.update(offset=600.0, done=True)
            return []
        return real_wait(objects, timeout)

    monkeypatch.setattr(pool_module, "wait", stopped_during_wait)
    monkeypatch.setattr(pool_module, "time", types.SimpleNamespace(monotonic=lambda: real_monotonic() + jump["offset"]))
    assert p.map([("a", 0.5), ("b", 0.0)], [[0, 1]]) == ["a", "b"]
    assert jump["done"] and p.deaths == 0 and p.given_up == 0


def test_an_exception_in_the_work_is_an_error_not_a_retry(pool):
    p = pool(1)
    with pytest.raises(WorkerError, match="asked to fail"):
        p.map([("raise", 0.0)], [[0]])


def test_workers_that_cannot_start_are_an_error():
    with pytest.raises(WorkerError, match="keep dying while starting|failed while starting"):
        p = SupervisedPool(1, slow_echo, given_up, init=os._exit, init_args=(3,))
        try:
            p.map([(1, 0.0)], [[0]])
        finally:
            p.close()


@pytest.fixture(scope="module")
def spec(lamp_sidecar):
    cfg = tiny_config()
    return EvalSpec(lamp_sidecar, cfg.sim, cfg.task, cfg.fitness, (0.2, 0.3))


def random_batch(n=12, seed=0):
    import random

    from deap import gp

    from luxogp.gp import make_pset
    from luxogp.gp.rng import RNG
    from luxogp.gp.tree import from_deap
    from luxogp.tasks import make_task

    task = make_task(luxogp.load_character("lamp"), tiny_config().task, tiny_config().fitness)
    pset = make_pset(task.terminals)
    RNG.current = random.Random(seed)
    return [tuple(tuple(from_deap(gp.PrimitiveTree(gp.genHalfAndHalf(pset, 2, 5)))) for _ in range(3))
            for _ in range(n)]


def test_pool_evaluator_survives_a_worker_killed_mid_batch(spec, fault_counts):
    batch = random_batch(48)  # chunks long enough (~0.7 s) that the killer finds a worker busy on a loaded machine
    serial = SerialEvaluator(spec)
    try:
        expected = serial.evaluate(batch)
    finally:
        serial.close()
    evaluator = PoolEvaluator(spec, 2, batches_per_worker=1)
    try:
        evaluator.evaluate(batch[:2])  # workers up
        thread, killed = kill_when_busy(evaluator.pool, signal.SIGKILL)
        got = evaluator.evaluate(batch)
        thread.join()
    finally:
        evaluator.close()
    assert len(killed) == 1 and evaluator.pool.deaths == 1
    for a, b in zip(expected, got, strict=True):
        np.testing.assert_array_equal(a, b)
    fault_counts["faults injected"] += 1


def blowing_up(value_tokens):
    return (value_tokens, (Var("t"),), (Const(0.0),))


@pytest.mark.parametrize("tokens", [
    (Op("*", 2), Const(1e300), Const(1e300)),  # inf
    (Op("-", 2), Op("*", 2), Const(1e300), Const(1e300), Op("*", 2), Const(1e300), Const(1e300)),  # nan
    (Op("%", 2), Const(1.0), Op("-", 2), Var("t"), Var("t")),  # protected: 1
])
def test_non_finite_controller_output_fails_the_case_not_the_run(spec, tokens):
    runner = CaseRunner(spec)
    try:
        cases = runner.evaluate(blowing_up(tokens), time_limit=30)
    finally:
        runner.close()
    assert np.isfinite(cases[:, COL["main"]]).all()
    if tokens[0].name != "%":
        assert cases[:, COL["failed"]].all() and (cases[:, COL["main"]] == spec.fitness.failure_penalty).all()


def test_controller_out_of_time_fails_its_cases(spec):
    runner = CaseRunner(spec)
    try:
        cases = runner.evaluate(random_batch(1)[0], time_limit=1e-9)
    finally:
        runner.close()
    assert cases[:, COL["failed"]].all()


def test_run_where_every_controller_times_out_finishes_and_counts_them():
    result = luxogp.run(tiny_config(**{"parallel.time_limit": 1e-6, "gp.generations": 2}), write=False)
    assert (result.log["failed_cases"] == 12 * 2).all()
    assert np.isfinite(result.log["best_fitness"]).all()
