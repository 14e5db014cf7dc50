"""Controller text: exact round trip, compiled semantics, and refusal of hostile input."""

import math
import random
import time
from pathlib import Path

import pytest
from deap import gp
from hypothesis import given, settings
from hypothesis import strategies as st

from luxogp.errors import ControllerFormatError
from luxogp.gp import Controller, controller_from_text, controller_text, make_pset
from luxogp.gp.primitives import IMPLEMENTATIONS
from luxogp.gp.rng import RNG
from luxogp.gp.sexpr import MAX_CHARS
from luxogp.gp.tree import Const, Op, Var, from_deap

TERMS = ("t", "a0", "a1", "a2", "s0", "px", "py", "pz", "vx", "vy", "vz", "goal_met", "goal_dist")
JOINTS = ("j0", "j1", "j2")
PSET = make_pset(TERMS)


def random_trees(seed: int, depth=(1, 6)):
    RNG.current = random.Random(seed)
    return tuple(tuple(from_deap(gp.PrimitiveTree(gp.genHalfAndHalf(PSET, *depth)))) for _ in JOINTS)


def interpret(tokens, env):
    """Reference semantics: recursive evaluation with the primitive functions."""
    pos = 0

    def ev():
        nonlocal pos
        tok = tokens[pos]
        pos += 1
        if isinstance(tok, Op):
            args = [ev() for _ in range(tok.arity)]
            return IMPLEMENTATIONS[tok.name](*args)
        return env[tok.name] if isinstance(tok, Var) else tok.value

    return ev()


def same(a, b):
    return (math.isnan(a) and math.isnan(b)) or a == b


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_round_trip_is_exact(seed):
    ctl = Controller(JOINTS, TERMS, random_trees(seed), {"character": "lamp", "origin": {"seed": seed}})
    back = controller_from_text(controller_text(ctl))
    assert back.trees == ctl.trees
    assert back.joints == ctl.joints and back.terminals == ctl.terminals
    assert back.meta["origin"] == {"seed": seed}
    assert controller_text(back) == controller_text(ctl)


@settings(max_examples=60, deadline=None)
@given(value=st.floats(allow_nan=False, allow_infinity=False))
def test_constants_round_trip_bit_for_bit(value):
    trees = ((Op("+", 2), Const(value), Var("t")), (Const(value),), (Var("a0"),))
    back = controller_from_text(controller_text(Controller(JOINTS, TERMS, trees)))
    assert back.trees[1][0].value == value
    assert math.copysign(1, back.trees[1][0].value) == math.copysign(1, value)


@settings(max_examples=80, deadline=None)
@given(seed=st.integers(0, 10**6),
       inputs=st.lists(st.sampled_from([0.0, -0.0, 1.0, -1.5, 30.0, 1e-9, 1e200, -1e200]) | st.floats(-100, 100),
                       min_size=len(TERMS), max_size=len(TERMS)))
def test_compiled_controller_matches_reference_semantics(seed, inputs):
    trees = random_trees(seed)
    ctl = Controller(JOINTS, TERMS, trees)
    env = dict(zip(TERMS, inputs, strict=True))
    out = ctl(*inputs)
    for tokens, value in zip(trees, out, strict=True):
        assert same(value, interpret(tokens, env))


HOSTILE = [
    "__import__('os').system('touch {marker}')",
    "(luxogp-controller (format 1) (terminals t) (joint j0 (__import__ \"os\")))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 (os.system \"touch {marker}\")))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 open))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 (+ t 9**9**9**9)))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 (+ t 1e999)))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 (+ t)))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 (+ t t t)))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 t t))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 ()))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 t)) (extra)",
    "(luxogp-controller (format 1) (terminals t) (joint j0 t)",
    "(luxogp-controller (format 1) (terminals t) (joint j0 t)))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 \"t\"))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 t.__class__))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 (lambda x x)))",
    "(luxogp-controller (format 2) (terminals t) (joint j0 t))",
    "(luxogp-controller (format 1) (terminals t) (evil 1) (joint j0 t))",
    "(luxogp-controller (format 1) (joint j0 t))",
    "(luxogp-controller (format 1) (terminals t))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 t) (joint j0 t))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 (+ t 0x10)))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 (+ t 1_000)))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 (+ t nan)))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 (+ t inf)))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 (+ t `x`)))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 (+ t #x)))",
    "import os; os.system('touch {marker}')",
    "(" * 100_000,
    ")" * 10,
    "(luxogp-controller (format 1) (terminals t) (joint j0 " + "(+ t " * 5000 + "t" + ")" * 5000 + "))",
    "(luxogp-controller (format 1) (terminals t) (joint j0 (+ t " + "9" * 5000 + ")))",
    "",
    "\x00\x01",
    "'(a b)",
]


@pytest.mark.parametrize("text", HOSTILE, ids=range(len(HOSTILE)))
def test_hostile_text_is_refused(text, tmp_path: Path):
    marker = tmp_path / "pwned"
    with pytest.raises(ControllerFormatError) as info:
        controller_from_text(text.replace("{marker}", str(marker)))
    assert "\n" not in str(info.value)
    assert not marker.exists()


def test_error_names_file_and_position(tmp_path: Path):
    path = tmp_path / "bad.sexp"
    path.write_text("(luxogp-controller (format 1)\n (terminals t)\n (joint j0 (+ t (os.system 1))))\n")
    with pytest.raises(ControllerFormatError) as info:
        from luxogp.gp import read_controller

        read_controller(path)
    message = str(info.value)
    assert str(path) in message and "os.system" in message


def test_huge_file_is_refused_without_reading(tmp_path: Path):
    from luxogp.gp import read_controller

    path = tmp_path / "huge.sexp"
    path.write_bytes(b" " * 5_000_000)
    with pytest.raises(ControllerFormatError, match="too large"):
        read_controller(path)


@settings(max_examples=200, deadline=None)
@given(st.text(alphabet=st.characters(codec="utf-8"), max_size=300)
       | st.text(alphabet="()+-*% ifltz tgoal_met0123456789.e\"\n;", max_size=300))
def test_random_text_never_crashes(text):
    try:
        controller_from_text(text)
    except ControllerFormatError as exc:
        assert str(exc)


@pytest.mark.parametrize("expr", [
    "(+ (* 2.0 3.0) (ifltz -1.0 t a0))",
    "(- (* 1e308 10.0) (* 1e308 10.0))",  # inf - inf folds to nan, as evaluated
    "(* (* 1e308 10.0) -1.0)",
    "(% t 0.0)", "(% t -0.0)", "(% 0.0 0.0)", "(% t 4.0)",
    "(ifltz (- 0.0 0.0) t a0)", "(ifltz -0.0 t a0)", "(ifltz (* -1e-300 1e-300) t a0)",
    "(ifltz t (+ a0 1.0) (+ a0 1.0))",
    "(- (* t a0) (* t a0))",  # not folded to 0: inf - inf is nan
])
def test_folding_and_sharing_keep_the_exact_value(expr):
    text = f"(luxogp-controller (format 1) (terminals t a0) (joint j0 {expr}) (joint j1 (* t a0)))"
    ctl = controller_from_text(text)
    for t, a0 in [(0.5, -2.0), (0.0, 0.0), (1e308, 1e308), (-1e308, 1e308), (3.0, -0.0)]:
        env = {"t": t, "a0": a0}
        assert same(ctl(t, a0)[0], interpret(ctl.trees[0], env))


# --------------------------------------------------------------------------- adversarial text (hypothesis)

PYTHON = ["__import__('os').system('touch {marker}')", "open('{marker}', 'w')", "().__class__.__bases__[0]",
          "lambda: 0", "eval('1')", "exec('import os')", "globals()", "[x for x in ()]", "9**9**9**9",
          "t.__class__", "os.system", "a0.real", "__builtins__", "x; import os", "`t`", "#t", "'t'", "\\x00"]
ATOMS = ["t", "a0", "1.5", "-2", "+", "ifltz", "%", "(", ")", "\"s\"", "nil", "true", ";c\n", " ", "\n"]
TEMPLATE = "(luxogp-controller (format 1) (terminals t a0) (joint j0 {}))"


def _nested(depth: int, leaf: str = "t") -> str:
    return "(+ t " * depth + leaf + ")" * depth


adversarial = st.one_of(
    st.lists(st.sampled_from(PYTHON + ATOMS), min_size=1, max_size=12).map(" ".join),
    st.integers(1, 10**6).map(lambda n: f"(+ t 1e{n})"),
    st.integers(1, 10**6).map(lambda n: f"(* t 9**{n})"),
    st.integers(1, 2000).map(lambda n: f"(+ t {'9' * n})"),
    st.integers(1, 3000).map(_nested),
    st.tuples(st.integers(1, 400), st.sampled_from(PYTHON)).map(lambda p: _nested(p[0], p[1])),
    st.integers(1, 20_000).map(lambda n: "(+ t " + "t " * n + ")"),
)


def _read_safely(text: str, marker: Path):
    """Parse; if it parses, compile and call it once.  Never executes input, never hangs."""
    start = time.monotonic()
    try:
        ctl = controller_from_text(text)
    except ControllerFormatError as exc:
        assert str(exc) and "\n" not in str(exc)
    else:
        assert all(math.isfinite(x) or math.isnan(x) or math.isinf(x) for x in ctl(*[0.5] * len(ctl.terminals)))
    assert time.monotonic() - start < 5
    assert not marker.exists()


@settings(max_examples=300, deadline=None)
@given(body=adversarial, wrap=st.booleans())
def test_adversarial_controller_text_never_executes_or_crashes(body, wrap, tmp_path_factory, fault_counts):
    marker = tmp_path_factory.getbasetemp() / "pwned-adversarial"
    text = (TEMPLATE.format(body) if wrap else body).replace("{marker}", str(marker))
    _read_safely(text, marker)
    fault_counts["inputs tried"] += 1


@pytest.mark.parametrize("size", [MAX_CHARS + 1, 10 * MAX_CHARS])
def test_very_long_text_is_refused_quickly(size, tmp_path):
    from luxogp.gp import read_controller

    start = time.monotonic()
    with pytest.raises(ControllerFormatError, match="too long|too large"):
        controller_from_text("(" * size)
    path = tmp_path / "long.sexp"
    path.write_text(TEMPLATE.format("t" + " " * size))
    with pytest.raises(ControllerFormatError, match="too large"):
        read_controller(path)
    assert time.monotonic() - start < 10
