"""The Table 1 function and terminal sets, as a DEAP primitive set.

Functions: ``+ - * %`` (protected division) and ``ifltz`` (a < 0 ? b : c).
Terminals: the task's sensor names, plus the ephemeral random constant ``R``.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence

from deap import gp

from luxogp.gp.rng import RNG

#: name -> arity, in the order they are added to the primitive set.
FUNCTIONS: dict[str, int] = {"+": 2, "-": 2, "*": 2, "%": 2, "ifltz": 3}
CONSTANT = "R"


def protected_div(a: float, b: float) -> float:
    """Koza's protected division: a / b, or 1 where b is zero."""
    return a / b if b != 0.0 else 1.0


def ifltz(a: float, b: float, c: float) -> float:
    """b if a < 0 else c."""
    return b if a < 0.0 else c


def add(a: float, b: float) -> float:
    return a + b


def sub(a: float, b: float) -> float:
    return a - b


def mul(a: float, b: float) -> float:
    return a * b


IMPLEMENTATIONS = {"+": add, "-": sub, "*": mul, "%": protected_div, "ifltz": ifltz}


def random_constant(low: float, high: float) -> float:
    """The ephemeral random constant: uniform on [low, high] from the run's stream."""
    return RNG.uniform(low, high)


def make_pset(terminals: Sequence[str], constant_range: tuple[float, float] = (-30.0, 30.0),
              name: str = "controller") -> gp.PrimitiveSet:
    """A DEAP primitive set whose arguments are the named sensors."""
    pset = gp.PrimitiveSet(name, len(terminals))
    pset.renameArguments(**{f"ARG{i}": t for i, t in enumerate(terminals)})
    for fname, arity in FUNCTIONS.items():
        pset.addPrimitive(IMPLEMENTATIONS[fname], arity, name=fname)
    low, high = constant_range
    # A module-level function in a partial pickles; a lambda would not.
    pset.addEphemeralConstant(CONSTANT, functools.partial(random_constant, low, high))
    return pset
