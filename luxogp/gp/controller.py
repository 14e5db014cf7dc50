"""Controller: one desired-angle expression per actuated joint, compiled once.

All of an individual's trees become a single straight-line Python function
(one assignment per distinct subexpression, constants folded), generated here
from validated tokens - never from user text - so a step of control is one call.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from luxogp.gp.primitives import call_name, function
from luxogp.gp.tree import Op, Token, Var, check
from luxogp.sim.program import ControllerCode, compile_function

Compiled = Callable[..., tuple[float, ...]]


_DIVIDE = "{0} / {1}"  # "/": a protected division by a non-zero constant, after folding


class _Graph:
    """The trees as one DAG: shared subexpressions once, constants folded.

    Every rewrite gives bit-for-bit the value the tree itself computes: constant
    subtrees are evaluated with the primitives' own float operations, an
    ``ifltz`` on a constant condition keeps only the branch it takes, and ``%``
    by a constant becomes a plain division or the constant 1.0.  (Algebraic
    identities such as x - x = 0 are not used: they fail for inf and NaN.)
    """

    def __init__(self, terminals: Sequence[str], arg: str = "x", node: str = "v") -> None:
        self.names = {t: f"{arg}{i}" for i, t in enumerate(terminals)}  # sensor names need not be identifiers
        self.node = node
        self.nodes: list[tuple] = []  # ("var", name) | ("const", value) | ("op", name, arg ids)
        self.index: dict[tuple, int] = {}

    def intern(self, node: tuple, key: tuple | None = None) -> int:
        key = key or node
        if key not in self.index:
            self.index[key] = len(self.nodes)
            self.nodes.append(node)
        return self.index[key]

    def const(self, value: float) -> int:
        return self.intern(("const", value), ("const", value.hex()))  # hex tells -0.0 from 0.0

    def value(self, i: int) -> float | None:
        node = self.nodes[i]
        return node[1] if node[0] == "const" else None

    def op(self, name: str, args: list[int]) -> int:
        consts = [self.value(a) for a in args]
        if all(c is not None for c in consts):
            return self.const(float(function(name).impl(*consts)))
        if name == "ifltz":
            if consts[0] is not None:
                return args[1] if consts[0] < 0.0 else args[2]
            if args[1] == args[2]:
                return args[1]
        if name == "%" and consts[1] is not None:
            return self.const(1.0) if consts[1] == 0.0 else self.intern(("op", "/", (args[0], args[1])))
        return self.intern(("op", name, tuple(args)))

    def add_tree(self, tokens: Sequence[Token]) -> int:
        check(tokens)
        stack: list[int] = []
        for tok in reversed(tokens):
            if isinstance(tok, Op):
                stack.append(self.op(tok.name, [stack.pop() for _ in range(tok.arity)]))
            elif isinstance(tok, Var):
                if tok.name not in self.names:
                    raise ValueError(f"unknown terminal {tok.name!r}")
                stack.append(self.intern(("var", tok.name)))
            else:
                stack.append(self.const(float(tok.value)))
        return stack.pop()

    def atom(self, i: int) -> str:
        node = self.nodes[i]
        if node[0] == "var":
            return self.names[node[1]]
        if node[0] == "const":
            text = repr(node[1])  # inf and nan are names in the function's namespace
            return f"({text})" if text.startswith("-") else text
        return f"{self.node}{i}"

    def reachable(self, outputs: list[int]) -> set[int]:
        """The ids of every node the outputs depend on."""
        seen: set[int] = set()
        stack = list(outputs)
        while stack:
            i = stack.pop()
            if i not in seen:
                seen.add(i)
                if self.nodes[i][0] == "op":
                    stack.extend(self.nodes[i][2])
        return seen

    def lines(self, outputs: list[int]) -> list[str]:
        """One assignment per live operation, in an order where arguments come first."""
        live = sorted(i for i in self.reachable(outputs) if self.nodes[i][0] == "op")
        # arguments always have smaller ids than their users
        return [f"{self.node}{i} = {self.template(self.nodes[i][1]).format(*(self.atom(a) for a in self.nodes[i][2]))}"
                for i in live]

    @staticmethod
    def template(name: str) -> str:
        if name == "/":
            return _DIVIDE
        fn = function(name)
        if fn.template is not None:
            return fn.template
        return f"{call_name(name)}({', '.join(f'{{{k}}}' for k in range(fn.arity))})"

    def namespace(self, outputs: list[int]) -> dict[str, Any]:
        """The implementations the lines call by name (a function registered without a template)."""
        used = {self.nodes[i][1] for i in self.reachable(outputs) if self.nodes[i][0] == "op"} - {"/"}
        return {call_name(n): function(n).impl for n in sorted(used) if function(n).template is None}

    def used(self, outputs: list[int]) -> list[str]:
        """The terminals the outputs depend on, in terminal order."""
        names = {self.nodes[i][1] for i in self.reachable(outputs) if self.nodes[i][0] == "var"}
        return [t for t in self.names if t in names]

    def source(self, outputs: list[int]) -> str:
        body = [*self.lines(outputs), f"return ({', '.join(self.atom(o) for o in outputs)},)"]
        return "\n".join([f"def controller({', '.join(self.names.values())}):", *(f"    {b}" for b in body)]) + "\n"


def generate_source(trees: Sequence[Sequence[Token]], terminals: Sequence[str]) -> str:
    """Python source of ``def controller(<terminals>) -> tuple`` for the given trees."""
    graph = _Graph(terminals)
    return graph.source([graph.add_tree(tokens) for tokens in trees])


def _compiled(trees: Sequence[Sequence[Token]], terminals: Sequence[str]) -> tuple[str, dict[str, Any]]:
    graph = _Graph(terminals)
    outputs = [graph.add_tree(tokens) for tokens in trees]
    return graph.source(outputs), graph.namespace(outputs)


def controller_code(trees: Sequence[Sequence[Token]], terminals: Sequence[str]) -> ControllerCode:
    """The trees as lines a case program inlines (:mod:`luxogp.sim.program`): only the
    terminals they read become sensors to compute."""
    graph = _Graph(terminals, arg="s", node="e")
    outputs = [graph.add_tree(tokens) for tokens in trees]
    return ControllerCode(tuple(graph.lines(outputs)), tuple(graph.atom(o) for o in outputs),
                          {t: graph.names[t] for t in graph.used(outputs)}, graph.namespace(outputs))


def compile_trees(trees: Sequence[Sequence[Token]], terminals: Sequence[str]) -> Compiled:
    source, names = _compiled(trees, terminals)
    return compile_function(source, "controller", names, filename="<luxogp controller>")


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
