"""The Table 1 function and terminal sets, as a DEAP primitive set.

Functions: ``+ - * %`` (protected division) and ``ifltz`` (a < 0 ? b : c), GP-97's
set; ``sin`` (of radians, the same bits on every CPU: :func:`luxogp.core.exact.sin`) may
be added with ``gp.functions``.
Terminals: the task's sensor names, plus the ephemeral random constant ``R``.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence

from deap import gp

from luxogp.core.exact import sin
from luxogp.gp.rng import RNG

#: every function a tree may use: name -> arity, in the order they are added to a primitive set.
FUNCTIONS: dict[str, int] = {"+": 2, "-": 2, "*": 2, "%": 2, "ifltz": 3, "sin": 1}
#: GP-97's function set (Table 1), the default of ``gp.functions``
TABLE1_FUNCTIONS: tuple[str, ...] = ("+", "-", "*", "%", "ifltz")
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


IMPLEMENTATIONS = {"+": add, "-": sub, "*": mul, "%": protected_div, "ifltz": ifltz, "sin": sin}


def random_constant(low: float, high: float) -> float:
    """The ephemeral random constant: uniform on [low, high] from the run's stream."""
    return RNG.uniform(low, high)


def make_pset(terminals: Sequence[str], constant_range: tuple[float, float] = (-30.0, 30.0),
              name: str = "controller", functions: Sequence[str] = TABLE1_FUNCTIONS) -> gp.PrimitiveSet:
    """A DEAP primitive set whose arguments are the named sensors and whose functions are
    ``functions`` (names of :data:`FUNCTIONS`), added in the order of :data:`FUNCTIONS`."""
    unknown = [f for f in functions if f not in FUNCTIONS]
    if unknown or not functions:
        raise ValueError(f"functions must be some of {' '.join(FUNCTIONS)}, got {' '.join(functions) or 'none'}")
    pset = gp.PrimitiveSet(name, len(terminals))
    pset.renameArguments(**{f"ARG{i}": t for i, t in enumerate(terminals)})
    for fname, arity in FUNCTIONS.items():
        if fname in functions:
            pset.addPrimitive(IMPLEMENTATIONS[fname], arity, name=fname)
    low, high = constant_range
    # A module-level function in a partial pickles; a lambda would not.
    pset.addEphemeralConstant(CONSTANT, functools.partial(random_constant, low, high))
    return pset
