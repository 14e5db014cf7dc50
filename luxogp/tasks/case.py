"""The fitness case as a record: its parameters by name, in the order the task's layout names them.

A case of GP-97's hop is one goal distance; limbo's is ``(goal, pole_height)``, the goal in the plane's
``(goal, bearing)``.  Everywhere past the boundary -- the schedule, the cache, the evaluators, the
episodes, the exports, the API and the CLI -- a case is a :class:`Case`; the boundary is
:meth:`Case.of`, which takes what a user or a table writes (``0.3``, ``(0.4, 0.27)``, a row) and
checks its arity against the task's parameters.  Its JSON form is the number for a case of one
parameter and the list otherwise, as the files luxogp wrote before it had this record.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from typing import Any


class Case:
    """One fitness case: ``values`` in the order of ``names`` (the task's ``layout.params``).

    It reads as a tuple (``goal, height = case``, ``case[0]``) and by name (``case["bearing"]``);
    ``case.goal`` is the first parameter, the X's distance for every built-in task.  Two cases are equal
    when their values and names are; its hash is its values' (floats hash alike in every process).
    """

    __slots__ = ("names", "values")

    values: tuple[float, ...]
    names: tuple[str, ...]

    def __init__(self, values: Sequence[float], names: Sequence[str] = ("goal",)) -> None:
        values, names = tuple(float(v) for v in values), tuple(names)
        if len(values) != len(names):
            raise ValueError(f"a case of {'@'.join(names)} takes {len(names)} value(s), not {len(values)}")
        object.__setattr__(self, "values", values)
        object.__setattr__(self, "names", names)

    @classmethod
    def of(cls, value: Any, names: Sequence[str] = ("goal",)) -> Case:
        """A case from what a user, a config or a table gives: a number, a sequence of numbers (``0.4@0.27``
        as a pair), or a case with these names; ValueError (one line) for another arity or a non-number."""
        names = tuple(names)
        if isinstance(value, Case):
            if value.names != names:
                raise ValueError(f"a case of {'@'.join(value.names)} where {'@'.join(names)} is wanted")
            return value
        if isinstance(value, str) or not hasattr(value, "__len__"):
            value = (value,)
        try:
            values = tuple(float(v) for v in value)
        except (TypeError, ValueError):
            raise ValueError(f"a case's parameters must be numbers, not {value!r}") from None
        if len(values) != len(names):
            form = "@".join(names)
            raise ValueError(f"cases of this task have {len(names)} parameter{'s' if len(names) > 1 else ''} "
                             f"({form}); {len(values)} given")
        return cls(values, names)

    @classmethod
    def from_row(cls, row: Sequence[float], names: Sequence[str] = ("goal",)) -> Case:
        """The case a per-case row belongs to: its first columns are the case's parameters."""
        return cls(row[: len(names)], names)

    @property
    def goal(self) -> float:
        """The first parameter: how far the X lies (m) for every built-in task."""
        return self.values[0]

    def __getitem__(self, key: int | str | slice) -> Any:
        if isinstance(key, str):
            try:
                return self.values[self.names.index(key)]
            except ValueError:
                raise KeyError(f"a case of {'@'.join(self.names)} has no '{key}'") from None
        return self.values[key]

    def __iter__(self) -> Iterator[float]:
        return iter(self.values)

    def __len__(self) -> int:
        return len(self.values)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Case) and other.values == self.values and other.names == self.names

    def __lt__(self, other: Case) -> bool:
        return self.values < other.values

    def __hash__(self) -> int:
        return hash(self.values)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("a Case cannot be changed")

    def __reduce__(self) -> tuple:
        return (Case, (self.values, self.names))

    def __repr__(self) -> str:
        return f"Case({', '.join(f'{n}={v!r}' for n, v in zip(self.names, self.values, strict=True))})"

    def as_dict(self) -> dict[str, float]:
        return dict(zip(self.names, self.values, strict=True))

    def json(self) -> float | list[float]:
        """What a JSON file holds for it: the number for one parameter, else the list."""
        return self.values[0] if len(self.values) == 1 else list(self.values)

    @property
    def text(self) -> str:
        """As ``--goals`` writes it: ``0.3`` or ``0.3@45``."""
        from luxogp.core.schema import shown

        return "@".join(shown(v) for v in self.values)

    @property
    def finite(self) -> bool:
        return all(math.isfinite(v) for v in self.values)


__all__ = ["Case"]
