"""A process pool that survives its workers: segfaults in the engine, OOM kills, hangs.

``multiprocessing.Pool`` loses the task of a worker that dies, and its ``map``
then waits forever.  Here every worker is watched.  Work goes out in chunks and
comes back one item at a time, so the supervisor always knows which item a
worker is on:

* a worker that dies is replaced, and its unfinished items are sent again; the
  item it was on is tried at most ``retries`` more times, then given up;
* a worker that finishes no item for ``time_limit`` seconds is killed and
  replaced, and the item it was on is given up.  Time during which the
  supervisor itself did not run (the process group stopped by Ctrl-Z or
  ``kill -STOP``, a paused VM) does not count: the supervisor wakes at least
  every ``TICK`` seconds, and a wake-up that comes far later than asked moves
  every deadline on by the gap.

A given-up item's result is ``give_up(item, reason)`` (for evolution: every
fitness case failed).  Results come back in the order of the items, whichever
worker computed them, so they do not depend on deaths or on the number of
workers.  Workers ignore SIGINT and SIGTERM (Ctrl-C and ``kill`` of the whole
process group are the parent's to handle) and exit when the parent closes
their pipe or dies.
"""

from __future__ import annotations

import contextlib
import logging
import math
import multiprocessing as mp
import signal
import time
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from time import perf_counter
from typing import Any

log = logging.getLogger("luxogp.search.pool")

START_TIMEOUT = 300.0  # s a new worker may take to start (import, build its world)
MAX_START_FAILURES = 3  # workers that die while starting, in a row, before giving up
TICK = 1.0  # s the supervisor waits at most between looks at the clock
STALL = 5.0  # s a wake-up may come late before the supervisor counts itself as having been stopped


class WorkerError(RuntimeError):
    """The work itself failed (an exception in a worker), or workers cannot be started."""


def _serve(conn: Connection, work: Callable[[Any], Any], init: Callable[..., None] | None, init_args: tuple) -> None:
    """A worker's life: start, say so, then do chunks of items, answering one item at a time."""
    for sig in (signal.SIGINT, signal.SIGTERM):  # the parent decides when to stop; it closes the pipe
        signal.signal(sig, signal.SIG_IGN)
    try:
        if init is not None:
            init(*init_args)
    except Exception as exc:
        conn.send(("failed", None, f"{type(exc).__name__}: {exc}"))
        return
    conn.send(("ready", None, None))
    while True:
        try:
            chunk = conn.recv()
        except (EOFError, OSError):  # the supervisor is gone
            return
        if chunk is None:
            return
        round_, pairs = chunk
        for index, item in pairs:
            try:
                answer = ("done", (round_, index), work(item))
            except Exception as exc:
                answer = ("failed", (round_, index), f"{type(exc).__name__}: {exc}")
            try:
                conn.send(answer)
            except OSError:
                return


@dataclass
class _Slot:
    process: Any
    conn: Connection
    ready: bool = False
    todo: list[int] = field(default_factory=list)  # indices sent and not answered, the current one first
    deadline: float = 0.0


class SupervisedPool:
    def __init__(self, workers: int, work: Callable[[Any], Any], give_up: Callable[[Any, str], Any], *,
                 init: Callable[..., None] | None = None, init_args: tuple = (), time_limit: float | None = None,
                 retries: int = 2, context: str | None = None) -> None:
        methods = mp.get_all_start_methods()
        self.ctx = mp.get_context(context or ("forkserver" if "forkserver" in methods else "spawn"))
        if self.ctx.get_start_method() == "forkserver":
            # Workers fork from a server that has imported luxogp already: a replacement starts in ms.
            self.ctx.set_forkserver_preload(["luxogp._forkserver", "luxogp.search.parallel"])
        self.work, self.give_up, self.init, self.init_args = work, give_up, init, init_args
        self.time_limit, self.retries = time_limit, retries
        self.deaths = 0  # workers lost (died or killed), for the record
        self.given_up = 0
        self._start_failures = 0
        self._round = 0
        #: s the supervisor spent pickling and sending work (``send``) and receiving and unpickling answers
        #: (``receive``): its own share of a map, beside the waiting
        self.spent = {"send": 0.0, "receive": 0.0}
        self.slots = [self._spawn() for _ in range(workers)]

    # ------------------------------------------------------------------ workers

    def _spawn(self) -> _Slot:
        here, there = self.ctx.Pipe()
        process = self.ctx.Process(target=_serve, args=(there, self.work, self.init, self.init_args), daemon=True)
        process.start()
        there.close()
        return _Slot(process, here, deadline=time.monotonic() + START_TIMEOUT)

    def pids(self) -> list[int]:
        return [s.process.pid for s in self.slots]

    def busy_pids(self) -> list[int]:
        return [s.process.pid for s in self.slots if s.todo]

    def _replace(self, i: int) -> None:
        slot = self.slots[i]
        if slot.process.is_alive():
            slot.process.kill()
        slot.process.join(5)
        slot.conn.close()
        self.slots[i] = self._spawn()

    # ------------------------------------------------------------------ map

    def map(self, items: Sequence[Any], chunks: Sequence[Sequence[int]]) -> list[Any]:
        """``[work(item) for item in items]``, the items sent in the given chunks of indices."""
        self._round += 1
        for i, slot in enumerate(self.slots):
            if slot.todo:  # left over from a map that was interrupted
                self._replace(i)
        results: list[Any] = [None] * len(items)
        done = [False] * len(items)
        tries = [0] * len(items)
        queue: deque[list[int]] = deque(list(c) for c in chunks if c)
        left = sum(len(c) for c in queue)

        def finish(index: int, value: Any) -> None:
            nonlocal left
            if not done[index]:
                results[index], done[index] = value, True
                left -= 1

        while left:
            self._assign(queue, items)
            deadlines = [s.deadline for s in self.slots if (s.todo or not s.ready) and math.isfinite(s.deadline)]
            waited_from = time.monotonic()
            timeout = min(TICK, max(0.0, min(deadlines) - waited_from)) if deadlines else None
            ready = set(wait([s.conn for s in self.slots] + [s.process.sentinel for s in self.slots], timeout))
            if timeout is not None:
                self._skip_stall(time.monotonic() - waited_from - timeout)
            for i, slot in enumerate(list(self.slots)):
                if slot.conn in ready and not self._read(slot, finish):
                    ready.add(slot.process.sentinel)
                if slot.process.sentinel in ready or not slot.process.is_alive():
                    self._lost(i, f"worker {slot.process.pid} died ({_exit_reason(slot.process)})", finish,
                               queue, items, tries, retry=True)
                elif time.monotonic() > slot.deadline and (slot.todo or not slot.ready):
                    what = "made no progress" if slot.ready else "did not start"
                    self._lost(i, f"worker {slot.process.pid} {what} for {self._limit(slot):g} s", finish,
                               queue, items, tries, retry=not slot.ready)
        return results

    def _skip_stall(self, late: float) -> None:
        """The supervisor woke ``late`` seconds after it asked to: past :data:`STALL`, it was stopped."""
        if late > STALL:
            log.info("luxogp: evaluation was suspended for %.0f s; its time limits are moved on", late)
            for slot in self.slots:
                slot.deadline += late

    def _limit(self, slot: _Slot) -> float:
        return self.time_limit if slot.ready and self.time_limit is not None else START_TIMEOUT

    def _assign(self, queue: deque[list[int]], items: Sequence[Any]) -> None:
        for slot in self.slots:
            if slot.ready and not slot.todo and queue:
                chunk = queue.popleft()
                slot.todo = list(chunk)
                slot.deadline = time.monotonic() + (self.time_limit or float("inf"))
                # If it just died, its sentinel says so next and the chunk is sent again.
                begin = perf_counter()
                with contextlib.suppress(OSError):
                    slot.conn.send((self._round, [(i, items[i]) for i in chunk]))
                self.spent["send"] += perf_counter() - begin

    def _read(self, slot: _Slot, finish: Callable[[int, Any], None]) -> bool:
        """Take every answer waiting on the slot's pipe; False if the worker is gone."""
        try:
            while slot.conn.poll():
                begin = perf_counter()
                kind, tag, value = slot.conn.recv()
                self.spent["receive"] += perf_counter() - begin
                if kind == "ready":
                    slot.ready, self._start_failures = True, 0
                    continue
                if tag is not None and tag[0] != self._round:
                    continue
                if kind == "failed":
                    where = "while starting" if tag is None else f"on item {tag[1]}"
                    raise WorkerError(f"a worker failed {where}: {value}")
                else:
                    index = tag[1]
                    finish(index, value)
                    slot.todo.remove(index)
                    slot.deadline = time.monotonic() + (self.time_limit or float("inf"))
        except (EOFError, OSError):
            return False
        return True

    def _lost(self, i: int, reason: str, finish: Callable[[int, Any], None], queue: deque[list[int]],
              items: Sequence[Any], tries: list[int], retry: bool) -> None:
        """Replace worker ``i``; send its unfinished items again, or give up the one it was on."""
        slot = self.slots[i]
        self._read(slot, finish)  # answers it sent before it went
        self.deaths += 1
        if not slot.ready:
            self._start_failures += 1
            if self._start_failures > MAX_START_FAILURES:
                raise WorkerError(f"workers keep dying while starting ({reason})")
        todo = list(slot.todo)
        if todo:
            current = todo[0]
            tries[current] += 1
            if not retry or tries[current] > self.retries:
                self.given_up += 1
                log.warning("luxogp: %s; item %d given up after %d attempt(s)", reason, current, tries[current])
                finish(current, self.give_up(items[current], reason))
                todo = todo[1:]
            else:
                log.warning("luxogp: %s; its %d unfinished item(s) are sent again", reason, len(todo))
            if todo:
                queue.appendleft(todo)
        elif slot.ready:
            log.warning("luxogp: %s while idle; replaced", reason)
        self._replace(i)

    def close(self) -> None:
        for slot in self.slots:
            with contextlib.suppress(OSError):
                slot.conn.send(None)
        deadline = time.monotonic() + 1.0
        for slot in self.slots:
            slot.process.join(max(0.0, deadline - time.monotonic()))
            if slot.process.is_alive():
                slot.process.kill()
                slot.process.join(5)
            slot.conn.close()


def _exit_reason(process) -> str:
    process.join(1)
    code = process.exitcode
    if code is None:
        return "still running"
    if code < 0:
        try:
            return f"killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"killed by signal {-code}"
    return f"exit code {code}"

