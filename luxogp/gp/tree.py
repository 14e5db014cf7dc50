"""A backend-neutral view of a GP tree: a prefix list of tokens.

DEAP trees, parsed controller text and the code generator all meet here, so a
tree can cross process boundaries as text and be compiled without DEAP.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass

from deap import gp

from luxogp.gp.primitives import CONSTANT, FUNCTIONS


@dataclass(frozen=True, slots=True)
class Op:
    name: str
    arity: int


@dataclass(frozen=True, slots=True)
class Var:
    name: str


@dataclass(frozen=True, slots=True)
class Const:
    value: float


Token = Op | Var | Const


_op = functools.cache(Op)  # one token per function and per sensor name: a frozen dataclass is slow to build,
_var = functools.cache(Var)  # and a batch of trees then pickles each such token once


def from_deap(tree: gp.PrimitiveTree) -> list[Token]:
    tokens: list[Token] = []
    for node in tree:
        if isinstance(node, gp.Primitive):
            tokens.append(_op(node.name, node.arity))
        elif isinstance(node.value, str):
            tokens.append(_var(node.value))
        else:
            tokens.append(Const(float(node.value)))
    return tokens


def to_deap(tokens: Sequence[Token], pset: gp.PrimitiveSet) -> gp.PrimitiveTree:
    """Rebuild a DEAP tree (for resuming evolution from text)."""
    by_name = {p.name: p for p in pset.primitives[pset.ret]}
    terms = {t.value: t for t in pset.terminals[pset.ret] if isinstance(getattr(t, "value", None), str)}
    eph = pset.mapping[CONSTANT]
    nodes = []
    for tok in tokens:
        if isinstance(tok, Op):
            nodes.append(by_name[tok.name])
        elif isinstance(tok, Var):
            nodes.append(terms[tok.name])
        else:
            node = eph.__new__(eph)
            node.value = tok.value
            nodes.append(node)
    return gp.PrimitiveTree(nodes)


def check(tokens: Sequence[Token]) -> None:
    """Raise ValueError unless the prefix list is exactly one well-formed tree."""
    need = 1
    for i, tok in enumerate(tokens):
        if need == 0:
            raise ValueError(f"extra input after a complete expression (token {i})")
        need += (tok.arity if isinstance(tok, Op) else 0) - 1
    if need != 0:
        raise ValueError("incomplete expression")


__all__ = ["CONSTANT", "FUNCTIONS", "Const", "Op", "Token", "Var", "check", "from_deap", "to_deap"]
