"""A strict S-expression reader and writer; no evaluation of any kind.

Atoms are numbers (finite decimal floats), double-quoted strings and symbols.
Limits on size, atom length and nesting keep hostile input from hanging or
exhausting the process.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Any

MAX_CHARS = 4_000_000
MAX_DEPTH = 256
MAX_ATOM = 400

_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d{1,4})?\Z")
_INTEGER = re.compile(r"[-+]?\d+\Z")
_SYMBOL = re.compile(r"[A-Za-z_+\-*/%<>=!?&][A-Za-z0-9_+\-*/%<>=!?&.:]*\Z")
_TOKEN = re.compile(r'\s+|;[^\n]*|(\()|(\))|("(?:[^"\\\n]|\\["\\n])*")|([^\s()";]+)|(.)')


class SexprError(ValueError):
    def __init__(self, message: str, line: int | None = None, col: int | None = None) -> None:
        self.line, self.col = line, col
        where = f"line {line}, column {col}: " if line is not None else ""
        super().__init__(where + message)


@dataclass(frozen=True, slots=True)
class Symbol:
    name: str

    def __str__(self) -> str:
        return self.name


def parse(text: str) -> list[Any]:
    """All top-level forms of ``text`` as nested lists of Symbol / float / int / str."""
    if len(text) > MAX_CHARS:
        raise SexprError(f"input is too long ({len(text)} characters, limit {MAX_CHARS})")
    stack: list[list[Any]] = [[]]
    opened: list[tuple[int, int]] = []
    line_starts = [0] + [m.end() for m in re.finditer("\n", text)]

    def where(pos: int) -> tuple[int, int]:
        lo, hi = 0, len(line_starts) - 1
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if line_starts[mid] <= pos:
                lo = mid
            else:
                hi = mid - 1
        return lo + 1, pos - line_starts[lo] + 1

    for m in _TOKEN.finditer(text):
        opener, closer, string, atom, bad = m.groups()
        if opener:
            if len(stack) > MAX_DEPTH:
                raise SexprError(f"nesting deeper than {MAX_DEPTH} levels", *where(m.start()))
            stack.append([])
            opened.append(where(m.start()))
        elif closer:
            if len(stack) == 1:
                raise SexprError("unbalanced ')'", *where(m.start()))
            done = stack.pop()
            opened.pop()
            stack[-1].append(done)
        elif string:
            stack[-1].append(string[1:-1].replace('\\"', '"').replace("\\n", "\n").replace("\\\\", "\\"))
        elif atom:
            stack[-1].append(_atom(atom, *where(m.start())))
        elif bad:
            raise SexprError(f"unexpected character {bad!r}", *where(m.start()))
    if len(stack) > 1:
        raise SexprError("unclosed '('", *opened[-1])
    return stack[0]


def _atom(text: str, line: int, col: int) -> Any:
    if len(text) > MAX_ATOM:
        raise SexprError(f"atom longer than {MAX_ATOM} characters", line, col)
    if _NUMBER.match(text):
        if _INTEGER.match(text):
            return int(text)
        value = float(text)
        if not math.isfinite(value):
            raise SexprError(f"number {text!r} is out of range", line, col)
        return value
    if _SYMBOL.match(text):
        return Symbol(text)
    raise SexprError(f"bad token {text!r}", line, col)


def quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def atom_text(value: Any) -> str:
    """How a plain value is written."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "nil"
    if isinstance(value, (int, float)):
        if not math.isfinite(float(value)):
            raise ValueError(f"cannot write non-finite number {value!r}")
        return repr(float(value)) if isinstance(value, float) else str(value)
    if isinstance(value, Symbol):
        return value.name
    return quote(str(value))


#: the head of a mapping that is an item of a list: ``(keys (- (t 0.4) ...) (- (t 0.7) ...))``
ITEM = "-"


def data_form(key: str, value: Any, indent: str = "  ") -> str:
    """``(key value)``, ``(key v1 v2 ...)`` for lists, nested forms for mappings.

    A list of mappings is written as ``(key (- ...) (- ...))``, an item's empty or nil
    fields left out (they read back as absent, so a model's defaults fill them in).
    """
    if isinstance(value, dict):
        inner = "\n".join(data_form(k, v, indent + "  ") for k, v in value.items())
        return f"{indent}({key}\n{inner})"
    if isinstance(value, (list, tuple)) and value and all(isinstance(v, dict) for v in value):
        items = []
        for item in value:
            kept = {k: v for k, v in item.items() if v is not None and v != {}}
            items.append(data_form(ITEM, kept, indent + "  ") if kept else f"{indent}  ({ITEM})")
        return f"{indent}({key}\n" + "\n".join(items) + ")"
    if isinstance(value, (list, tuple)):
        return f"{indent}({key} {' '.join(atom_text(v) for v in value)})".rstrip()
    return f"{indent}({key} {atom_text(value)})"


def form_data(form: list[Any]) -> Any:
    """Inverse of :func:`data_form` for the value part of ``(key ...)``."""
    rest = form[1:]
    if rest and all(isinstance(x, list) and x and x[0] == Symbol(ITEM) for x in rest):
        return [{y[0].name: form_data(y) for y in x[1:] if _keyed(y)} if all(_keyed(y) for y in x[1:])
                else _not_a_mapping() for x in rest]
    if rest and all(isinstance(x, list) and x and isinstance(x[0], Symbol) for x in rest):
        return {x[0].name: form_data(x) for x in rest}
    values = [_plain(x) for x in rest]
    return values[0] if len(values) == 1 else values


def _keyed(x: Any) -> bool:
    return isinstance(x, list) and bool(x) and isinstance(x[0], Symbol) and x[0].name != ITEM


def _not_a_mapping() -> Any:
    raise SexprError(f"a ({ITEM} ...) item must hold (key value) forms")


def _plain(x: Any) -> Any:
    if isinstance(x, Symbol):
        return {"true": True, "false": False, "nil": None}.get(x.name, x.name)
    if isinstance(x, list):
        raise SexprError("unexpected nested list in a data form")
    return x
