"""Shared pieces of the config schema: the base section and numbers within a physical range.

Every number a user gives is a :func:`Quantity` (a float) or a :func:`Count` (an int): finite,
within the range it names, and never a boolean (YAML's ``true`` is not 1.0).  The error says
the value and the range in one line, e.g. ``1e9 is outside 0.05–5 m``.
"""

from __future__ import annotations

import difflib
import math
import re
from fractions import Fraction
from typing import Annotated, Any

from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, ValidationError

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


# --------------------------------------------------------------------------- one line for a validation error


def describe(exc: ValidationError, raw: Any, model: type[BaseModel] | None = None) -> str:
    """One line for the first problem of ``exc``, raised validating ``raw`` (and a count of the others): every
    file luxogp reads (a run config, a sweep, a character's sidecar, a controller's settings) says it this way.
    ``model``: the model validated, for a did-you-mean on an unknown key."""
    errors = exc.errors()
    first = first_error(errors)
    loc = key_path(first["loc"], raw)
    key = ".".join(loc)
    if first["type"] == "extra_forbidden":
        hint = suggest_key(model, loc) if model is not None else None
        message = f"unknown key '{key}'" + (f" (did you mean '{hint}'?)" if hint else "")
    else:
        got = _lookup(raw, loc)
        msg = first["msg"].removeprefix("Value error, ")
        quoted = f"'{got}'" in msg or (isinstance(got, str) and repr(got) in msg) or _echoed(got, msg)
        given = f" (got {got!r})" if got is not _MISSING and not isinstance(got, dict) and not quoted else ""
        message = msg if not key or msg.startswith(f"{key}.") else f"{key}: {msg}{given}"
    if len(errors) > 1:
        message += f" [+{len(errors) - 1} more problem{'s' if len(errors) > 2 else ''}]"
    return message


def first_error(errors: list[dict]) -> dict:
    """The error to show: of a union's failed members, the one that says why (a range or a rule), if any; else
    an unknown key (a misspelt key also leaves its field missing: the misspelling is what to say)."""
    return next((e for e in errors if e["type"] == "value_error"),
                next((e for e in errors if e["type"] == "extra_forbidden"), errors[0]))


def key_path(loc, raw: Any) -> list[str]:
    """A key path without pydantic's names of union members (``literal['cases']``, ``list[...]``): a part
    that is not a key (or an index) of the data there and reads as such a name is left out."""
    path, node = [], raw
    for part in loc:
        is_key = isinstance(node, dict) and part in node
        if is_key or (isinstance(node, (list, tuple)) and isinstance(part, int) and 0 <= part < len(node)):
            node = node[part]
        elif isinstance(part, str) and part.endswith("]") and "[" in part:
            continue
        else:
            node = None
        path.append(str(part))
    return path


def suggest_key(model: type[BaseModel], loc: list[str]) -> str | None:
    """The closest valid key path of ``model`` for a misspelt one, or None; a key of a section written at the
    top level (``population`` for ``gp.population``) is found too."""
    prefix: list[str] = []
    node = model
    for part in loc[:-1]:
        field = node.model_fields.get(part)
        annotation = getattr(field, "annotation", None) if field else None
        if not (isinstance(annotation, type) and issubclass(annotation, BaseModel)):
            return None
        node = annotation
        prefix.append(part)
    if not loc:
        return None
    close = difflib.get_close_matches(loc[-1], list(node.model_fields), n=1, cutoff=0.6)
    if not close and len(loc) == 1:
        for name, field in model.model_fields.items():
            annotation = field.annotation
            if (isinstance(annotation, type) and issubclass(annotation, BaseModel)
                    and loc[-1] in annotation.model_fields):
                return f"{name}.{loc[-1]}"
        return None
    return ".".join(prefix + close) if close else None


def _echoed(got: Any, msg: str) -> bool:
    """Whether a range error (the types above) already shows the value it refuses."""
    if isinstance(got, bool):
        return f"got {str(got).lower()}" in msg
    try:
        value = float(got) if isinstance(got, str) else got
    except ValueError:
        return False
    return isinstance(value, (int, float)) and msg.startswith(f"{shown(value)} ")


_MISSING = object()


def _lookup(raw: Any, loc: list[str]) -> Any:
    node = raw
    for part in loc:
        if isinstance(node, dict) and part in node:
            node = node[part]
        elif isinstance(node, (list, tuple)) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        else:
            return _MISSING
    if isinstance(node, (dict, list)) and len(repr(node)) > 60:
        return _MISSING
    return node
