import math
import pickle
import random

from deap import gp

from luxogp.gp.primitives import FUNCTIONS, ifltz, make_pset, protected_div
from luxogp.gp.rng import RNG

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


def test_function_set_is_table_1():
    assert FUNCTIONS == {"+": 2, "-": 2, "*": 2, "%": 2, "ifltz": 3}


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
    from luxogp.evolve import Individual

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
