"""Claims and sweep tables under concurrency (``pytest -m faults``; part of the default run).

Many processes released at once on one dead claim, a hundred times in a row: exactly one
gets it each time.  Sweep processes restarted together on a run that has no checkpoint
yet: one runs it, and it is the run an uninterrupted sweep makes.  Two processes writing a
sweep's tables at once: the tables end up with every finished run.  The counts join the
fault suite's (``conftest.py``).
"""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pandas as pd
import pytest

from luxogp.results.folder import CLAIMED, RUNNING, claim, claim_holder
from luxogp.sweep import run_sweep

pytestmark = pytest.mark.faults

ROOT = Path(__file__).resolve().parent.parent
SMOKE = ROOT / "configs" / "sweeps" / "smoke.yaml"
CONTENDERS = 16
ROUNDS = 100
HOST = socket.gethostname()


def count(fault_counts: dict[str, int], name: str, n: int = 1) -> None:
    fault_counts[name] = fault_counts.get(name, 0) + n


def dead_pid() -> int:
    """The pid of a process that has ended."""
    proc = mp.get_context("fork").Process(target=int)
    proc.start()
    proc.join()
    return proc.pid


def _contend(path: Path, rounds: int, start, tried, released, wins) -> None:
    import random

    import luxogp.results.folder

    alive = luxogp.results.folder.alive

    def slow_alive(holder: str) -> bool:  # widen the window between reading a claim and acting on it
        time.sleep(random.uniform(0, 0.005))
        return alive(holder)

    luxogp.results.folder.alive = slow_alive
    for n in range(rounds):
        start.wait()
        with claim(path) as holder:
            if holder is None:
                with wins.get_lock():
                    wins[n] += 1
            tried.wait()  # the winner keeps its claim until every contender has asked for it
        released.wait()


def test_many_processes_released_on_one_dead_claim_one_wins_every_time(tmp_path, fault_counts):
    ctx = mp.get_context("fork")
    path = tmp_path / ".claims" / "6__seed1"
    path.parent.mkdir()
    gone = dead_pid()
    # dead claims as this version leaves them (locked, so named pids are not asked) and as earlier ones did;
    # and one naming a live process (this one, as a reused pid would) whose lock is free: dead too
    dead = [f"{HOST} {gone}\n{CLAIMED}\n", f"{HOST} {gone}\n", f"{HOST} {os.getpid()}\n{CLAIMED}\n"]
    start, tried, released = (ctx.Barrier(CONTENDERS + 1) for _ in range(3))
    wins = ctx.Array("i", ROUNDS)
    procs = [ctx.Process(target=_contend, args=(path, ROUNDS, start, tried, released, wins))
             for _ in range(CONTENDERS)]
    began = time.monotonic()
    for proc in procs:
        proc.start()
    left = []  # rounds whose claim file was left behind
    try:
        for n in range(ROUNDS):
            path.write_text(dead[n % len(dead)])
            for barrier in (start, tried, released):
                barrier.wait(timeout=30)
            if path.exists():
                left.append(n)
    finally:
        for barrier in (start, tried, released):
            barrier.abort()  # a contender stuck on a failed round ends now
        for proc in procs:
            proc.join(timeout=5)
            if proc.is_alive():
                proc.kill()
    count(fault_counts, "claim races", ROUNDS)
    count(fault_counts, "faults injected", ROUNDS)
    winners = list(wins)
    count(fault_counts, "mismatches", sum(w != 1 for w in winners))
    assert winners == [1] * ROUNDS, {n: w for n, w in enumerate(winners) if w != 1}
    assert not left, f"the winner left its claim behind in rounds {left}"
    assert time.monotonic() - began < 30


def _hold(path: Path, ready) -> None:
    with claim(path) as holder:
        assert holder is None
        ready.set()
        time.sleep(600)


def test_a_claim_dies_with_its_holder_and_readers_never_take_it_from_a_live_one(tmp_path, fault_counts):
    ctx = mp.get_context("fork")
    path = tmp_path / RUNNING
    ready = ctx.Event()
    holder = ctx.Process(target=_hold, args=(path, ready))
    holder.start()
    try:
        assert ready.wait(30)
        assert claim_holder(path) == f"{HOST} {holder.pid}"
        with claim(path) as other:
            assert other == f"{HOST} {holder.pid}"
    finally:
        os.kill(holder.pid, signal.SIGKILL)
        holder.join()
    count(fault_counts, "faults injected")
    assert path.exists() and claim_holder(path) is None  # left behind, locked by nobody
    with claim(path) as other:
        assert other is None and claim_holder(path) == f"{HOST} {os.getpid()}"
    assert not path.exists()
    # `luxogp serve` reading the mark all the while never makes a run think another process has it
    stop = threading.Event()

    def read() -> None:
        while not stop.is_set():
            claim_holder(path)

    readers = [threading.Thread(target=read) for _ in range(2)]
    for thread in readers:
        thread.start()
    try:
        for _ in range(200):
            with claim(path) as other:
                assert other is None
    finally:
        stop.set()
        for thread in readers:
            thread.join()
    count(fault_counts, "claim races", 200)


def test_claims_of_other_hosts_and_of_earlier_versions_are_respected(tmp_path):
    live = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(120)"])
    try:
        for text in (f"elsewhere.example {os.getpid()}\n{CLAIMED}\n", f"elsewhere.example {os.getpid()}\n",
                     f"{HOST} {live.pid}\n"):
            path = tmp_path / "claim"
            path.write_text(text)
            with claim(path) as holder:
                assert holder == text.splitlines()[0]
            assert claim_holder(path) == text.splitlines()[0] and path.read_text() == text
    finally:
        live.kill()
        live.wait()


ONE_RUN = """\
name: one
base: {base}
set: {{gp.generations: 3, cases.count: 2, task.duration: 0.5, output.plots: false, output.report: false, workers: 1}}
vary: gp.population
values: [6]
seeds: [1]
"""


def _restart(sweep: Path, out: Path, start, states) -> None:
    import luxogp.results.folder

    alive = luxogp.results.folder.alive

    def slow_alive(holder: str) -> bool:  # widen the window between reading a claim and acting on it
        time.sleep(0.2)
        return alive(holder)

    luxogp.results.folder.alive = slow_alive
    start.wait()
    run_sweep(sweep, out, on_run=lambda label, seed, state: states.put(state))


def test_sweeps_restarted_together_on_a_run_with_no_checkpoint_yet_run_it_once(tmp_path, fault_counts):
    sweep = tmp_path / "one.yaml"
    sweep.write_text(ONE_RUN.format(base=ROOT / "configs" / "lamp_hop_quick_scratch.yaml"))
    alone = tmp_path / "alone"
    run_sweep(sweep, alone)
    # A crash after the run folder got its config and before its first checkpoint: dead claim, dead mark.
    out = tmp_path / "crashed"
    run_dir = out / "6" / "seed1"
    run_dir.mkdir(parents=True)
    (run_dir / "config.yaml").write_bytes((alone / "6" / "seed1" / "config.yaml").read_bytes())
    gone = dead_pid()
    (out / ".claims").mkdir()
    (out / ".claims" / "6__seed1").write_text(f"{HOST} {gone}\n")
    (run_dir / RUNNING).write_text(f"{HOST} {gone}\n")
    ctx = mp.get_context("forkserver")
    start, states = ctx.Barrier(4), ctx.Queue()
    procs = [ctx.Process(target=_restart, args=(sweep, out, start, states)) for _ in range(4)]
    for proc in procs:
        proc.start()
    for proc in procs:
        proc.join(timeout=300)
    count(fault_counts, "faults injected")
    count(fault_counts, "trials")
    assert [proc.exitcode for proc in procs] == [0] * 4
    said = sorted(states.get(timeout=5) for _ in procs)
    assert said.count("start") == 1 and set(said) <= {"start", "taken", "done"}, said
    mine, theirs = (pd.read_csv(d / "6" / "seed1" / "log.csv").drop(columns="wall_s") for d in (out, alone))
    pd.testing.assert_frame_equal(mine, theirs, check_exact=True)
    for name in ("best_controller.sexp", "cache.jsonl", "checkpoint.json"):
        same = (out / "6" / "seed1" / name).read_bytes() == (alone / "6" / "seed1" / name).read_bytes()
        assert same or name == "checkpoint.json", name  # the checkpoint's rows hold wall times
    assert not list((out / ".claims").iterdir()) and not (run_dir / RUNNING).exists()
    assert len(pd.read_csv(out / "summary.csv")) == 1


def _run_forced(out: Path, start, said) -> None:
    from helpers import tiny_config

    import luxogp
    import luxogp.pipeline.record as record

    write = record.atomic_write

    def slow_write(path, data, *args, **kwargs):  # widen the window between clearing the folder and marking it
        if Path(path).name == "config.yaml":
            time.sleep(0.3)
        return write(path, data, *args, **kwargs)

    record.atomic_write = slow_write
    start.wait()
    try:
        luxogp.run(tiny_config(**{"output.report": False}), out=out, force=True)
        said.put("ran")
    except luxogp.LuxoError as exc:
        said.put(exc.message)


def test_runs_forced_onto_one_folder_at_once_one_runs_it_the_others_are_refused(tmp_path, fault_counts):
    from helpers import tiny_config

    import luxogp

    out = tmp_path / "run"
    luxogp.run(tiny_config(**{"output.report": False, "seed": 2}), out=out)  # an old run, to be replaced
    alone = tmp_path / "alone"
    luxogp.run(tiny_config(**{"output.report": False}), out=alone)
    ctx = mp.get_context("forkserver")
    start, said = ctx.Barrier(3), ctx.Queue()
    procs = [ctx.Process(target=_run_forced, args=(out, start, said)) for _ in range(3)]
    for proc in procs:
        proc.start()
    for proc in procs:
        proc.join(timeout=300)
    count(fault_counts, "trials")
    assert [proc.exitcode for proc in procs] == [0] * 3
    messages = sorted(said.get(timeout=5) for _ in procs)
    assert messages[-1] == "ran" and all("is being run by another process" in m for m in messages[:-1]), messages
    mine, theirs = (pd.read_csv(d / "log.csv").drop(columns="wall_s") for d in (out, alone))
    pd.testing.assert_frame_equal(mine, theirs, check_exact=True)
    for name in ("config.yaml", "best_controller.sexp", "cache.jsonl"):
        assert (out / name).read_bytes() == (alone / name).read_bytes(), name
    assert not (out / RUNNING).exists()


COLLECT_PAUSED = """\
import sys, time
from pathlib import Path
import pandas as pd
import luxogp.sweep as sweep
out, seen = Path(sys.argv[2]), Path(sys.argv[3])
write = sweep.write_table
def paused(frame, path):
    # this process has read the run folders; it writes once the other one has written, or after 3 s
    if not seen.exists():
        seen.touch()
        deadline = time.monotonic() + 3
        while time.monotonic() < deadline:
            try:
                if len(pd.read_csv(out / "summary.csv")) == 4:
                    break
            except (OSError, ValueError):
                pass
            time.sleep(0.02)
    return write(frame, path)
sweep.write_table = paused
sweep.collect(sweep.load_sweep(sys.argv[1])[0], out)
"""
COLLECT = "import sys; from pathlib import Path; import luxogp.sweep as s; " \
          "s.collect(s.load_sweep(sys.argv[1])[0], Path(sys.argv[2]))"


def test_two_processes_finishing_at_once_leave_tables_with_every_run(tmp_path, fault_counts):
    out = tmp_path / "smoke"
    run_sweep(SMOKE, out)
    whole = pd.read_csv(out / "summary.csv")
    best = out / "12" / "seed2" / "best_controller.sexp"
    hidden = best.with_name("best.hidden")
    best.rename(hidden)  # 12/seed2 still under way when the first process reads the folders
    for name in ("runs.csv", "summary.csv", "by_value.csv", "compare.csv"):
        (out / name).unlink()
    seen = tmp_path / "first_has_read"
    first = subprocess.Popen([sys.executable, "-c", COLLECT_PAUSED, str(SMOKE), str(out), str(seen)],
                             stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not seen.exists() and first.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    hidden.rename(best)  # ... and finishes now: the second process collects
    second = subprocess.run([sys.executable, "-c", COLLECT, str(SMOKE), str(out)], capture_output=True, text=True,
                            timeout=120)
    assert second.returncode == 0, second.stderr
    assert first.wait(timeout=120) == 0, first.stderr.read()
    count(fault_counts, "trials")
    summary = pd.read_csv(out / "summary.csv")
    runs = pd.read_csv(out / "runs.csv")
    count(fault_counts, "mismatches", int(len(summary) != 4))
    pd.testing.assert_frame_equal(summary, whole, check_exact=True)
    assert sorted(set(zip(runs["value"], runs["seed"]))) == [(6, 1), (6, 2), (12, 1), (12, 2)]
    assert pd.read_csv(out / "by_value.csv")["seeds"].tolist() == [2, 2]
    assert not list((out / ".claims").iterdir())
