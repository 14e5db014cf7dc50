"""Controller: one desired-angle expression per actuated joint, compiled once.

All of an individual's trees become a single straight-line Python function
(one assignment per node), generated here from validated tokens - never from
user text - so a step of control is one call.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from luxogp.gp.tree import Op, Token, Var, check

Compiled = Callable[..., tuple[float, ...]]


def _atom(tok: Token, names: dict[str, str]) -> str:
    if isinstance(tok, Var):
        return names[tok.name]
    value = float(tok.value)
    text = repr(value)
    return f"({text})" if value < 0 or text.startswith("-") else text


_TEMPLATES = {
    "+": "{0} + {1}",
    "-": "{0} - {1}",
    "*": "{0} * {1}",
    "%": "{0} / {1} if {1} != 0.0 else 1.0",
    "ifltz": "{1} if {0} < 0.0 else {2}",
}


def generate_source(trees: Sequence[Sequence[Token]], terminals: Sequence[str]) -> str:
    """Python source of ``def controller(<terminals>) -> tuple`` for the given trees."""
    names = {t: f"x{i}" for i, t in enumerate(terminals)}  # sensor names need not be identifiers
    lines = [f"def controller({', '.join(names.values())}):"]
    results = []
    counter = 0
    for tokens in trees:
        check(tokens)
        stack: list[str] = []
        for tok in reversed(tokens):
            if isinstance(tok, Op):
                args = [stack.pop() for _ in range(tok.arity)]
                var = f"v{counter}"
                counter += 1
                lines.append(f"    {var} = {_TEMPLATES[tok.name].format(*args)}")
                stack.append(var)
            else:
                if isinstance(tok, Var) and tok.name not in names:
                    raise ValueError(f"unknown terminal {tok.name!r}")
                stack.append(_atom(tok, names))
        results.append(stack.pop())
    lines.append(f"    return ({', '.join(results)},)")
    return "\n".join(lines) + "\n"


def compile_trees(trees: Sequence[Sequence[Token]], terminals: Sequence[str]) -> Compiled:
    namespace: dict[str, Any] = {"__builtins__": {}}
    exec(compile(generate_source(trees, terminals), "<luxogp controller>", "exec"), namespace)  # noqa: S102
    return namespace["controller"]


@dataclass
class Controller:
    """A list of trees, one per actuated joint, over a fixed terminal order."""

    joints: tuple[str, ...]
    terminals: tuple[str, ...]
    trees: tuple[tuple[Token, ...], ...]
    meta: dict[str, Any] = field(default_factory=dict)
    _fn: Compiled | None = field(default=None, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if len(self.trees) != len(self.joints):
            raise ValueError(f"{len(self.trees)} trees for {len(self.joints)} joints")

    @property
    def fn(self) -> Compiled:
        if self._fn is None:
            self._fn = compile_trees(self.trees, self.terminals)
        return self._fn

    def __call__(self, *sensors: float) -> tuple[float, ...]:
        return self.fn(*sensors)

    @property
    def size(self) -> int:
        return sum(len(t) for t in self.trees)
