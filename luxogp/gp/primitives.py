"""The Table 1 function and terminal sets, as a DEAP primitive set.

Functions: ``+ - * %`` (protected division) and ``ifltz`` (a < 0 ? b : c), GP-97's
set; ``sin`` (of radians, the same bits on every CPU: :func:`luxogp.core.exact.sin`) may
be added with ``gp.functions``.  Each is a :class:`Function` in the ``functions`` registry
(:mod:`luxogp.registry`), so a plugin may add its own: its arity, its Python implementation,
and optionally the expression the compiled controller inlines.
Terminals: the task's sensor names, plus the ephemeral random constant ``R``.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from deap import gp

from luxogp.core.exact import sin
from luxogp.gp.rng import RNG

#: luxogp's own functions: name -> arity, in the order they are added to a primitive set (a plugin's come
#: after them, in the order ``gp.functions`` lists them); :func:`function` looks up any registered one.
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


@dataclass(frozen=True)
class Function:
    """A function a GP tree may use (the ``functions`` registry's contract).

    ``impl`` computes it on floats (constant folding, the plain evaluator); ``template``, a Python
    expression over ``{0}``, ``{1}``..., is what the compiled controller inlines instead of a call
    (None: a call to ``impl``).  Whatever the CPU, it must give the same bits for the same arguments
    (luxogp's own go through :mod:`luxogp.core.exact`), or a run is not reproducible.
    """

    arity: int
    impl: Callable[..., float]
    template: str | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.arity, int) or isinstance(self.arity, bool) or not 1 <= self.arity <= 8:
            raise ValueError(f"a function's arity is 1 to 8, not {self.arity!r}")
        if not callable(self.impl):
            raise ValueError("a function's impl must be callable")


ADD = Function(2, add, "{0} + {1}")
SUB = Function(2, sub, "{0} - {1}")
MUL = Function(2, mul, "{0} * {1}")
DIV = Function(2, protected_div, "{0} / {1} if {1} != 0.0 else 1.0")
IFLTZ = Function(3, ifltz, "{1} if {0} < 0.0 else {2}")
SIN = Function(1, sin, "_sin({0})")  # luxogp.core.exact.sin, in the namespace of luxogp.sim.program.compile_function


_OWN: dict[str, Function] = {"+": ADD, "-": SUB, "*": MUL, "%": DIV, "ifltz": IFLTZ, "sin": SIN}
_loaded: dict[int, tuple[object, Function]] = {}  # a plugin's, by its registry entry (compiles ask often)


def function(name: str) -> Function:
    """The registered function called ``name`` (:data:`luxogp.registry.functions`)."""
    own = _OWN.get(name)
    if own is not None:
        return own
    from luxogp.registry import functions

    entry = functions.entry(name)
    hit = _loaded.get(id(entry))
    if hit is None or hit[0] is not entry:
        hit = _loaded[id(entry)] = (entry, entry.load())
    return hit[1]


def known_function(name: str) -> bool:
    if name in _OWN:
        return True
    from luxogp.registry import functions

    return name in functions


def function_names() -> list[str]:
    """Every function a tree may use: luxogp's own, in their order, then the plugins'."""
    from luxogp.registry import functions

    return [*FUNCTIONS, *(n for n in functions.names() if n not in FUNCTIONS)]


def call_name(name: str) -> str:
    """The identifier a compiled controller calls a function without a template by."""
    return "_fn_" + name.encode().hex()


def random_constant(low: float, high: float) -> float:
    """The ephemeral random constant: uniform on [low, high] from the run's stream."""
    return RNG.uniform(low, high)


def make_pset(terminals: Sequence[str], constant_range: tuple[float, float] = (-30.0, 30.0),
              name: str = "controller", functions: Sequence[str] = TABLE1_FUNCTIONS) -> gp.PrimitiveSet:
    """A DEAP primitive set whose arguments are the named sensors and whose functions are
    ``functions`` (registered names): luxogp's own in the order of :data:`FUNCTIONS`, then a
    plugin's in the order given (the order decides the random trees, so it is fixed)."""
    unknown = [f for f in functions if not known_function(f)]
    if unknown or not functions:
        raise ValueError(f"functions must be some of {' '.join(function_names())}, "
                         f"got {' '.join(functions) or 'none'}")
    clash = sorted(set(functions) & set(terminals))
    if clash:
        raise ValueError(f"function {clash[0]!r} has the name of a terminal")
    pset = gp.PrimitiveSet(name, len(terminals))
    pset.renameArguments(**{f"ARG{i}": t for i, t in enumerate(terminals)})
    ordered = [f for f in FUNCTIONS if f in functions] + [f for f in dict.fromkeys(functions) if f not in FUNCTIONS]
    for fname in ordered:
        fn = function(fname)
        pset.addPrimitive(fn.impl, fn.arity, name=fname)
    low, high = constant_range
    # A module-level function in a partial pickles; a lambda would not.
    pset.addEphemeralConstant(CONSTANT, functools.partial(random_constant, low, high))
    return pset
