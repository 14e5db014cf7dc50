"""argparse value types shared by the commands: a bad value is a one-line usage error."""

from __future__ import annotations

import argparse
import math


def _number(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None


def goal_distance(text: str) -> float:
    value = _number(text)
    if not math.isfinite(value) or value < 0:
        raise argparse.ArgumentTypeError(f"goal distance must be a finite number >= 0 (m), got {text!r}")
    return value


def goal_case(text: str) -> float | tuple[float, ...]:
    """A goal distance (m), or a case of several parameters joined by ``@`` (``0.3@45``)."""
    if "@" not in text:
        return goal_distance(text)
    values = tuple(_number(v) for v in text.split("@"))
    if not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError(f"a case's parameters must be finite numbers, got {text!r}")
    return values


def positive_number(text: str) -> float:
    value = _number(text)
    if not math.isfinite(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"must be a positive number, got {text!r}")
    return value
