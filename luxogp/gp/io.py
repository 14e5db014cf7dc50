"""Controller files: readable S-expression text, read back strictly.

A file records the character, the terminal order, the simulation, task and
fitness settings it was evolved with, and what produced it, so that a replay
needs nothing else.  Reading checks every symbol against the primitive set and
every joint against the character; nothing is ever evaluated.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from luxogp._version import __version__
from luxogp.core.files import read_user_text
from luxogp.errors import ControllerFormatError
from luxogp.gp.controller import Controller
from luxogp.gp.primitives import function, function_names, known_function
from luxogp.gp.sexpr import SexprError, Symbol, atom_text, data_form, form_data, parse
from luxogp.gp.tree import Const, Op, Token, Var, check

HEAD = "luxogp-controller"
FORMAT = 1
WIDTH = 88


def tree_text(tokens: list[Token] | tuple[Token, ...], indent: int = 0, width: int | None = WIDTH) -> str:
    """Prefix tokens as an S-expression, broken over lines when longer than ``width`` from column ``indent``
    (``width=None``: one line, as checkpoints and the evaluation cache hold trees).  The one tree writer."""
    node = _nested(tokens)

    def flat(node: Any) -> str:
        return node if isinstance(node, str) else "(" + " ".join(flat(n) for n in node) + ")"

    def pretty(node: Any, col: int) -> str:
        text = flat(node)
        if isinstance(node, str) or width is None or col + len(text) <= width:
            return text
        head = f"({node[0]} "
        inner = col + len(head)
        return head + ("\n" + " " * inner).join(pretty(child, inner) for child in node[1:]) + ")"

    return pretty(node, indent)


def tree_line(tokens: list[Token] | tuple[Token, ...]) -> str:
    """Prefix tokens as one line of S-expression text."""
    return tree_text(tokens, width=None)


def _nested(tokens) -> Any:
    """Prefix tokens as nested lists of atoms' texts (a function's name first), built without recursion."""
    stack: list[list] = [[]]
    due: list[int] = []  # arguments still due, per open form
    for tok in tokens:
        if isinstance(tok, Op):
            stack.append([tok.name])
            due.append(tok.arity)
            continue
        stack[-1].append(tok.name if isinstance(tok, Var) else atom_text(float(tok.value)))
        while due:
            due[-1] -= 1
            if due[-1]:
                break
            due.pop()
            done = stack.pop()
            stack[-1].append(done)
    return stack[0][0]


def controller_text(controller: Controller) -> str:
    meta = controller.meta
    lines = [
        ";; luxogp controller: one expression per actuated joint giving its desired angle",
        ";; in degrees relative to the joint's neutral angle, evaluated every time step.",
        ";; Read it back with luxogp.gp.io.read_controller (a strict parser; nothing is evaluated).",
        f"({HEAD}",
        f"  (format {FORMAT})",
        f"  (luxogp {atom_text(__version__)})",
    ]
    for key in ("character", "character_digest"):
        if key in meta:
            lines.append(data_form(key, meta[key]))
    lines.append(f"  (terminals {' '.join(controller.terminals)})")
    for key in ("task", "sim", "fitness", "origin"):
        if key in meta:
            lines.append(data_form(key, meta[key]))
    for joint, tokens in zip(controller.joints, controller.trees, strict=True):
        head = f"  (joint {joint} "
        lines.append(head + tree_text(tokens, len(head)) + ")")
    lines[-1] += ")"
    return "\n".join(lines) + "\n"


def write_controller(controller: Controller, path: str | Path) -> Path:
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    tmp.write_text(controller_text(controller), encoding="utf-8")
    os.replace(tmp, path)
    return path


def parse_tree(form: Any, terminals: set[str]) -> list[Token]:
    """One expression -> prefix tokens, against the function and terminal sets."""
    tokens: list[Token] = []
    stack = [form]
    while stack:
        node = stack.pop()
        if isinstance(node, list):
            if not node:
                raise ControllerFormatError("empty expression '()'")
            head, args = node[0], node[1:]
            if not isinstance(head, Symbol) or not known_function(head.name):
                shown = head.name if isinstance(head, Symbol) else repr(head)
                raise ControllerFormatError(f"unknown function '{shown}' (functions: {' '.join(function_names())})")
            arity = function(head.name).arity
            if len(args) != arity:
                raise ControllerFormatError(f"'{head.name}' takes {arity} arguments, got {len(args)}")
            tokens.append(Op(head.name, arity))
            stack.extend(reversed(args))
        elif isinstance(node, Symbol):
            if node.name not in terminals:
                raise ControllerFormatError(f"unknown symbol '{node.name}'")
            tokens.append(Var(node.name))
        elif isinstance(node, (int, float)) and not isinstance(node, bool):
            try:
                tokens.append(Const(float(node)))
            except OverflowError:  # an integer literal beyond the float range
                raise ControllerFormatError(f"number with {len(str(node))} digits is out of range") from None
        else:
            raise ControllerFormatError(f"unexpected {type(node).__name__} {node!r} in an expression")
    check(tokens)
    return tokens


#: the largest controller file read (an evolved one is a few kB; trees are depth-limited)
MAX_CONTROLLER_BYTES = 4_000_000


def read_controller(path: str | Path) -> Controller:
    """A controller file: a regular file of at most 4 MB, whatever its size claims, parsed strictly."""
    path = Path(path)
    text = read_user_text(path, MAX_CONTROLLER_BYTES, ControllerFormatError)
    try:
        return controller_from_text(text)
    except ControllerFormatError as exc:
        raise ControllerFormatError(exc.message, path) from None


def controller_from_text(text: str) -> Controller:
    try:
        forms = parse(text)
    except SexprError as exc:
        raise ControllerFormatError(str(exc)) from None
    if len(forms) != 1:
        raise ControllerFormatError(f"expected one ({HEAD} ...) form, found {len(forms)} top-level forms")
    doc = forms[0]
    if not (isinstance(doc, list) and doc and doc[0] == Symbol(HEAD)):
        raise ControllerFormatError(f"not a controller file: it must start with ({HEAD} ...)")
    meta: dict[str, Any] = {}
    terminals: list[str] | None = None
    joints: list[str] = []
    trees: list[list[Token]] = []
    for form in doc[1:]:
        if not (isinstance(form, list) and form and isinstance(form[0], Symbol)):
            raise ControllerFormatError(f"expected a (key ...) form, got {form!r:.60}")
        key = form[0].name
        if key == "joint":
            if len(form) != 3 or not isinstance(form[1], Symbol):
                raise ControllerFormatError("a joint form is (joint NAME EXPRESSION)")
            if terminals is None:
                raise ControllerFormatError("(terminals ...) must come before the joints")
            joints.append(form[1].name)
            try:
                trees.append(parse_tree(form[2], set(terminals)))
            except ControllerFormatError as exc:
                raise ControllerFormatError(f"joint {form[1].name}: {exc.message}") from None
            except ValueError as exc:
                raise ControllerFormatError(f"joint {form[1].name}: {exc}") from None
        elif key == "terminals":
            if not form[1:] or not all(isinstance(x, Symbol) for x in form[1:]):
                raise ControllerFormatError("(terminals ...) must list symbols")
            terminals = [x.name for x in form[1:]]
        elif key in ("format", "luxogp", "character", "character_digest", "task", "sim", "fitness", "origin"):
            try:
                meta[key] = form_data(form)
            except SexprError as exc:
                raise ControllerFormatError(f"({key} ...): {exc}") from None
        else:
            raise ControllerFormatError(f"unknown form ({key} ...)")
    if meta.get("format") != FORMAT:
        raise ControllerFormatError(f"unsupported format {meta.get('format')!r} (expected {FORMAT})")
    if not trees:
        raise ControllerFormatError("no (joint ...) forms")
    if len(set(joints)) != len(joints):
        raise ControllerFormatError("a joint appears twice")
    assert terminals is not None
    meta.pop("format")
    return Controller(tuple(joints), tuple(terminals), tuple(tuple(t) for t in trees), meta)
