"""Shared pieces of the config schema: the base section and numbers within a physical range.

Every number a user gives is a :func:`Quantity` (a float) or a :func:`Count` (an int): finite,
within the range it names, and never a boolean (YAML's ``true`` is not 1.0).  The error says
the value and the range in one line, e.g. ``1e9 is outside 0.05–5 m``.
"""

from __future__ import annotations

import math
import re
from fractions import Fraction
from typing import Annotated, Any

from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict

#: the longest a fitness case may be simulated (allotment and rest window), s: a case of a minute is
#: 14,400 steps at 240 Hz; anything longer is a typo, and would hang a run or an export
MAX_CASE_TIME = 60.0
#: the farthest goal a case may have, m (the paper's are 5–60 cm)
MAX_GOAL = 10.0


def shown(value: float) -> str:
    """A number as short as it reads: ``1e9``, not ``1000000000.0``; ``0.05``; ``inf``."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return repr(value)[:40]
    if isinstance(value, int) and abs(value) < 10**15:
        return f"{value:,}" if abs(value) >= 100_000 else str(value)
    return re.sub(r"e\+?(-?)0*(\d)", r"e\1\2", f"{float(value):.6g}")


def span(low: float, high: float, unit: str = "") -> str:
    """``0.05–5 m``, or ``-180 to 180°`` when the low end is negative."""
    dash = " to " if low < 0 else "–"
    return f"{shown(low)}{dash}{shown(high)}" + (f" {unit}" if unit and unit != "°" else unit)


def _number(value: Any) -> Any:
    """Accept ``1/240``-style fractions wherever a float is expected; refuse booleans."""
    if isinstance(value, bool):
        raise ValueError(f"expected a number, got {str(value).lower()}")
    if isinstance(value, str) and "/" in value:
        try:
            return float(Fraction(value.strip()))
        except (ValueError, ZeroDivisionError):
            return value
    return value


def _within(low: float, high: float, unit: str):
    def check(value):
        if not (isinstance(value, int) or math.isfinite(value)) or not low <= value <= high:
            raise ValueError(f"{shown(value)} is outside {span(low, high, unit)}")
        return value

    return check


def Quantity(low: float, high: float, unit: str = "") -> Any:  # noqa: N802 - a type, as pydantic's
    """A float in [low, high] (``unit`` names what it measures): finite, and not a boolean."""
    return Annotated[float, BeforeValidator(_number), AfterValidator(_within(low, high, unit))]


def Count(low: int, high: int, unit: str = "") -> Any:  # noqa: N802
    """An int in [low, high], not a boolean (nor a float with a fraction)."""
    within = _within(low, high, unit)

    def whole(value: Any) -> Any:
        value = _number(value)
        if isinstance(value, float):
            within(value)  # inf, nan and 1e300 are out of range before they are not integers
            if not value.is_integer():
                raise ValueError(f"expected a whole number, got {shown(value)}")
        return value

    return Annotated[int, BeforeValidator(whole), AfterValidator(within)]


Probability = Quantity(0.0, 1.0)
#: a plain weight or scale without a unit of its own (style weights, penalties)
Weight = Quantity(0.0, 1000.0)
Seconds = Quantity(0.0, MAX_CASE_TIME, "s")


def _frozen(value: Any) -> Any:
    """A hashable copy of plain config data (dicts and lists inside)."""
    if isinstance(value, dict):
        return tuple((k, _frozen(v)) for k, v in value.items())
    if isinstance(value, (list, tuple)):
        return tuple(_frozen(v) for v in value)
    return value


class Section(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, strict=False)

    def __hash__(self) -> int:  # frozen; hashable even with dict fields (weights, task params)
        return hash(tuple((k, _frozen(v)) for k, v in self.__dict__.items()))
