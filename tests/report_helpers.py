"""Helpers of the report tests: a run folder that looks like a running run, and its log growing."""

from __future__ import annotations

import contextlib
import os
import shutil
import socket
import threading
from pathlib import Path

import pandas as pd

from luxogp.results.folder import RUNNING, write_table


def running_copy(finished: Path, dest: Path, generations: int = 1) -> Path:
    """A copy of ``finished``'s config and first log rows, marked as run by this (live) process."""
    dest.mkdir(parents=True)
    shutil.copy(finished / "config.yaml", dest / "config.yaml")
    log = pd.read_csv(finished / "log.csv")
    write_table(log.iloc[:generations], dest / "log.csv")
    (dest / RUNNING).write_text(f"{socket.gethostname()} {os.getpid()}\n")
    return dest


def add_generation(run_dir: Path) -> int:
    """Append a generation to a run folder's log as a run does (atomically); returns its number."""
    log = pd.read_csv(run_dir / "log.csv")
    row = log.iloc[[-1]].copy()
    row["generation"] += 1
    row["individuals"] += row["individuals"].iloc[0] // max(int(row["generation"].iloc[0]), 1)
    row["best_fitness"] *= 0.9
    write_table(pd.concat([log, row], ignore_index=True), run_dir / "log.csv")
    return int(row["generation"].iloc[0])


@contextlib.contextmanager
def serving(root: Path):
    """``luxogp serve`` of ``root`` on a free loopback port, in a thread, for the block: its URL."""
    from luxogp.report.serve import make_server

    server = make_server(root, "127.0.0.1", 0)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        yield server.url
    finally:
        server.shutdown()
        server.server_close()
