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
    return load_config(ROOT / "configs" / "lamp_hop_quick.yaml", overrides=base)


def slow_echo(item):
    """A pool work function for the fault tests: (value, seconds) -> value after sleeping."""
    import time

    value, seconds = item
    time.sleep(seconds)
    if value == "raise":
        raise ValueError("asked to fail")
    return value
