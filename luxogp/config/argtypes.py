"""argparse value types shared by the commands: a bad value is a one-line usage error naming its range."""

from __future__ import annotations

import argparse
import math

from luxogp.core.schema import MAX_CASE_TIME, MAX_GOAL, shown, span


def _number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text[:40]!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"not a finite number: {text[:40]!r}")
    return value


def _within(text: str, low: float, high: float, unit: str) -> float:
    value = _number(text)
    if not low <= value <= high:
        raise argparse.ArgumentTypeError(f"{shown(value)} is outside {span(low, high, unit)}")
    return value


def goal_distance(text: str) -> float:
    """A goal distance, 0–10 m (the task's own rules are checked when the controller is loaded)."""
    return _within(text, 0.0, MAX_GOAL, "m")


def goal_case(text: str) -> float | tuple[float, ...]:
    """A goal distance (m), or a case of several parameters joined by ``@`` (``0.3@45``)."""
    if "@" not in text:
        return goal_distance(text)
    parts = text.split("@")
    if len(parts) > 16:
        raise argparse.ArgumentTypeError(f"a case has at most 16 parameters, got {len(parts)}")
    values = tuple(_number(v) for v in parts)
    if not all(abs(v) <= 1e6 for v in values):
        raise argparse.ArgumentTypeError(f"a case's parameters must be numbers within ±1e6, got {text[:60]!r}")
    return values


def allotment(text: str) -> float:
    """A case's allotment in seconds: 0.01–60 s."""
    return _within(text, 0.01, MAX_CASE_TIME, "s")


def frame_rate(text: str) -> float:
    """Frames per second of an export: 1–240."""
    from luxogp.config.export import MAX_FPS

    return _within(text, 1.0, MAX_FPS, "frames/s")
