"""Shared test helpers (importable from any test module)."""

from __future__ import annotations

from pathlib import Path

from luxogp.config import load_config

ROOT = Path(__file__).resolve().parent.parent


def tiny_config(**overrides):
    """A seconds-long evolution: 3 generations of 12 lamps, 2 short cases, no export."""
    base = {
        "gp.population": 12, "gp.generations": 3, "cases.count": 2, "task.duration": 0.6,
        "workers": 1, "output.plots": False, "export.enabled": False,
    }
    base.update(overrides)
    return load_config(ROOT / "configs" / "lamp_hop_quick_scratch.yaml", overrides=base)


def slow_echo(item):
    """A pool work function for the fault tests: (value, seconds) -> value after sleeping."""
    import time

    value, seconds = item
    time.sleep(seconds)
    if value == "raise":
        raise ValueError("asked to fail")
    return value


def assert_same_with_two_workers_and_after_a_resume(settings: dict, tmp_path: Path, stop_after: int = 2) -> Path:
    """Run ``tiny_config(**settings)`` with 1 worker, with 2, and stopped after ``stop_after`` checkpoints then
    resumed: the logs (but for wall times), the best controller, its cases and the cache must be the same bits.
    Returns the 1-worker run folder."""
    import pandas as pd
    import pytest

    import luxogp
    from luxogp.api import resume_run
    from luxogp.errors import Interrupted

    one, two, stopped = tmp_path / "one", tmp_path / "two", tmp_path / "stopped"
    luxogp.run(tiny_config(**settings), out=one)
    luxogp.run(tiny_config(**{**settings, "workers": 2}), out=two)
    calls = iter(range(1000))
    with pytest.raises(Interrupted):
        luxogp.run(tiny_config(**settings), out=stopped, stop=lambda: next(calls) == stop_after)
    resume_run(stopped)
    log = pd.read_csv(one / "log.csv").drop(columns="wall_s")
    for other in (two, stopped):
        pd.testing.assert_frame_equal(log, pd.read_csv(other / "log.csv").drop(columns="wall_s"), check_exact=True)
        for name in ("best_controller.sexp", "best_cases.csv", "cache.jsonl"):
            assert (one / name).read_bytes() == (other / name).read_bytes(), (other.name, name)
    return one
