import math
import pickle
import random

import pytest
from deap import gp

from luxogp.core.exact import sin
from luxogp.gp.primitives import FUNCTIONS, TABLE1_FUNCTIONS, ifltz, make_pset, protected_div
from luxogp.gp.rng import RNG

PINNED_SIN = ['0x1.98eaecb8bcb2cp-4', '0x1.aed548f090ceep-1', '0x1.326af0dcfcaafp-1', '-0x1.a56adb62a27bap-1',
              '-0x1.04ede8c1cb1abp-6']
TERMS = ("t", "a0", "a1", "a2", "s0", "px", "py", "pz", "vx", "vy", "vz", "goal_met", "goal_dist")


def test_protected_division():
    assert protected_div(6.0, 3.0) == 2.0
    assert protected_div(5.0, 0.0) == 1.0
    assert protected_div(0.0, 0.0) == 1.0
    assert protected_div(-5.0, -0.0) == 1.0
    assert protected_div(1.0, 1e-300) == 1.0 / 1e-300  # tiny but non-zero: plain division


def test_ifltz():
    assert ifltz(-1.0, 2.0, 3.0) == 2.0
    assert ifltz(0.0, 2.0, 3.0) == 3.0
    assert ifltz(1.0, 2.0, 3.0) == 3.0
    assert ifltz(-0.0, 2.0, 3.0) == 3.0  # -0.0 is not below zero


def test_function_set_is_table_1_unless_asked():
    assert TABLE1_FUNCTIONS == ("+", "-", "*", "%", "ifltz")
    assert FUNCTIONS == {"+": 2, "-": 2, "*": 2, "%": 2, "ifltz": 3, "sin": 1}
    names = {p.name for p in make_pset(TERMS).primitives[object]}
    assert names == set(TABLE1_FUNCTIONS)
    assert {p.name for p in make_pset(TERMS, functions=["+", "sin"]).primitives[object]} == {"+", "sin"}
    # the config's choices are the registered functions, luxogp's own in this order
    from luxogp.config import GPConfig
    from luxogp.gp.primitives import function_names

    assert function_names()[: len(FUNCTIONS)] == list(FUNCTIONS)
    assert GPConfig().functions == list(TABLE1_FUNCTIONS)
    with pytest.raises(ValueError, match=r"unknown GP function 'sinn' \(known: .*\); did you mean 'sin'"):
        GPConfig(functions=["+", "sinn"])
    with pytest.raises(ValueError, match="functions must be some of"):
        make_pset(TERMS, functions=["cos"])


def test_sin_is_the_sine_from_exact_arithmetic():
    rng = random.Random(9)
    xs = [rng.uniform(-200.0, 200.0) for _ in range(20000)] + [0.0, math.pi / 2, -math.pi, 1e5, 7.5e-300]
    assert max(abs(sin(x) - math.sin(x)) for x in xs) < 1e-10  # 1e5 is 16,000 float periods out
    assert max(abs(sin(x) - math.sin(x)) for x in xs if abs(x) < 6.0) < 4e-15
    assert sin(0.0) == 0.0 and sin(-0.5) == -sin(0.5)
    assert sin(math.inf) == 0.0 and sin(-math.inf) == 0.0 and sin(math.nan) == 0.0  # protected
    # pinned bits: any change of the arithmetic (say, to the C library's sin, which picks an FMA
    # variant by CPU) shows here, since a controller's motion is a function of these bits
    assert [sin(x).hex() for x in (0.1, 1.0, 2.5, -7.25, 31.4)] == PINNED_SIN


def test_pset_terminals_and_constants():
    pset = make_pset(TERMS)
    names = {t.value for t in pset.terminals[pset.ret] if isinstance(getattr(t, "value", None), str)}
    assert names == set(TERMS)
    RNG.current = random.Random(0)
    values = []
    for _ in range(50):
        tree = gp.PrimitiveTree(gp.genFull(pset, 2, 4))
        values += [n.value for n in tree if isinstance(n, gp.Terminal) and not isinstance(n.value, str)]
    assert values, "no ephemeral constants drawn"
    assert all(-30.0 <= v <= 30.0 for v in values)


def test_individual_with_constants_pickles():
    from luxogp.search.evolve import Individual

    pset = make_pset(TERMS)
    RNG.current = random.Random(1)
    ind = Individual([gp.PrimitiveTree(gp.genFull(pset, 3, 3)) for _ in range(3)])
    ind.fitness.values = (1.5,)
    back = pickle.loads(pickle.dumps(ind))
    assert back.key() == ind.key()
    assert back.fitness.values == (1.5,)
    consts = [n for n in back[0] if isinstance(n, gp.Terminal) and not isinstance(n.value, str)]
    for node in consts:
        assert math.isfinite(node.value)
