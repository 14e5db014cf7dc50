"""The GP loop: Koza's operators, seeded determinism with any number of workers."""

import random

import numpy as np
import pandas as pd
import pytest
from deap import gp

from luxogp.config import FitnessConfig, GPConfig
from luxogp.gp import make_pset
from luxogp.gp.rng import RNG, stream
from luxogp.search.evolve import Evolution, Individual, select_proportionate
from luxogp.tasks.cases import CaseSchedule
from luxogp.tasks.hop import CASE_COLUMNS, COL

TERMS = ("t", "a0", "a1", "a2", "s0", "px", "py", "pz", "vx", "vy", "vz", "goal_met", "goal_dist")


GOALS = (0.2, 0.3)


def fake_evaluate(batch, goals):
    """Deterministic stand-in for simulation: fitness from tree sizes."""
    out = []
    for trees, case_goals in zip(batch, goals, strict=True):
        size = sum(len(t) for t in trees)
        row = np.zeros((len(case_goals), len(CASE_COLUMNS)))
        row[:, COL["goal"]] = [case.goal for case in case_goals]
        row[:, COL["main"]] = abs(size - 20) / 10
        row[:, COL["hit"]] = size == 20
        out.append(row)
    return out


def make_evolution(evaluate=fake_evaluate, schedule=None, **gp_kw):
    cfg = GPConfig(**{"population": 40, "generations": 4, **gp_kw})
    return Evolution(make_pset(TERMS), 3, cfg, FitnessConfig(), evaluate, seed=3,
                     schedule=schedule or CaseSchedule.fixed(GOALS))


def test_initial_population_is_ramped_and_unique():
    evo = make_evolution()
    RNG.current = random.Random(0)
    pop = evo.initial_population()
    assert len(pop) == 40 and len({ind.key() for ind in pop}) == 40
    heights = [t.height for ind in pop for t in ind]
    assert min(heights) >= 2 and max(heights) <= 6
    assert len(set(heights)) > 2


def test_breeding_counts_and_depth_limit():
    evo = make_evolution(crossover_rate=0.75, max_depth=8)
    RNG.current = random.Random(1)
    pop = evo.initial_population()
    evo.assess(pop, 0)
    keys = {ind.key() for ind in pop}
    children = evo.breed(pop)
    assert len(children) == 40
    assert all(t.height <= 8 for ind in children for t in ind)
    copies = [c for c in children if c.cases is not None]  # reproduction keeps the known cases
    assert len(copies) == 10
    assert all(c.key() in keys for c in copies)


def test_reproduction_only_never_simulates_again():
    calls = []

    def counting(batch, goals):
        calls.append(len(batch))
        return fake_evaluate(batch, goals)

    evo = make_evolution(evaluate=counting, crossover_rate=0.0)
    evo.run()
    assert calls[0] == 40 and sum(calls[1:]) == 0


def test_tournament_beats_random_and_proportionate_prefers_fit():
    evo = make_evolution()
    RNG.current = random.Random(2)
    pop = evo.initial_population()
    for i, ind in enumerate(pop):
        ind.fitness.values = (float(i),)
    RNG.current = random.Random(3)
    chosen = [pop.index(i) for i in evo.select(pop, 400)]
    assert np.mean(chosen) < 10
    RNG.current = random.Random(4)
    roulette = [pop.index(i) for i in select_proportionate(pop, 4000, random.Random(4))]
    counts = np.bincount(roulette, minlength=40)
    assert counts[0] > counts[10] > counts[39] > 0


def test_mutation_optional():
    evo = make_evolution(mutation_rate=1.0, crossover_rate=0.0)
    RNG.current = random.Random(5)
    pop = evo.initial_population()
    evo.assess(pop, 0)
    children = evo.breed(pop)
    assert sum(c.cases is None for c in children) >= 30  # nearly all changed


def test_mutation_keeps_the_depth_limit():
    evo = make_evolution(mutation_rate=1.0, crossover_rate=0.0, max_depth=6)
    RNG.current = random.Random(6)
    pop = evo.initial_population()  # heights 2-6: a subtree grown at a deep leaf passes 6
    children = [evo.mutate(ind) for ind in pop * 10]
    assert all(t.height <= 6 for ind in children for t in ind)
    keys = {p.key() for p in pop}
    assert sum(c.key() not in keys for c in children) >= 300  # most still changed


def test_keys_follow_every_edit():
    """An individual's key is kept between edits; every operator's child gets its own."""
    evo = make_evolution(mutation_rate=0.3, constant_mutation_rate=0.3, crossover_rate=0.3)
    RNG.current = random.Random(7)
    pop = evo.initial_population()
    for g in range(3):
        evo.assess(pop, g)
        before = [ind.key() for ind in pop]
        pop = evo.breed(pop)
        assert all(ind.key() == "\n".join(str(t) for t in ind) for ind in pop)
    assert before  # the parents' keys were read before breeding, as the cache does


def test_constant_mutation_moves_the_constants_of_one_tree_and_nothing_else():
    from luxogp.gp.tree import Const, from_deap

    evo = make_evolution(constant_mutation_rate=1.0, constant_sigma=0.1)
    RNG.current = random.Random(6)
    pop = evo.initial_population()
    with_constants = [ind for ind in pop if sum(any(isinstance(t, Const) for t in from_deap(tr)) for tr in ind) >= 2]
    assert len(with_constants) >= 5
    for ind in with_constants:
        before = [from_deap(tree) for tree in ind]
        child = evo.mutate_constants(ind)
        after = [from_deap(tree) for tree in child]
        assert [from_deap(tree) for tree in ind] == before  # the parent is untouched
        assert child.cases is None and not child.fitness.valid
        changed = [j for j in range(3) if after[j] != before[j]]
        assert len(changed) == 1  # one tree of those with constants
        for b, a in zip(before[changed[0]], after[changed[0]], strict=True):
            if isinstance(b, Const):
                assert a != b and abs(a.value - b.value) < 8 * 0.1 * max(1.0, abs(b.value))
            else:
                assert a == b  # the structure and the sensors stay
    no_constants = Individual([gp.PrimitiveTree([evo.pset.mapping["px"]]) for _ in range(3)])
    assert evo.mutate_constants(no_constants) is no_constants


def test_constant_mutation_off_draws_nothing_from_the_stream():
    """The default breeds exactly as before the option existed: the same offspring from the same stream."""

    def offspring(**gp_kw) -> list[str]:
        evo = make_evolution(**gp_kw)
        RNG.current, evo.rng = random.Random(7), random.Random(8)
        pop = evo.initial_population()
        evo.assess(pop, 0)
        with stream(evo.rng):
            return [str(tree) for ind in evo.breed(pop) for tree in ind]

    default = offspring()
    assert offspring(constant_mutation_rate=0.0, constant_sigma=5.0) == default
    assert offspring(constant_mutation_rate=0.5) != default


def test_best_of_run_is_tracked_on_full_phase():
    evo = make_evolution()
    best = evo.run()
    assert isinstance(best, Individual)
    assert evo.best_final == pytest.approx(np.mean(best.cases[:, COL["main"]]))


def test_to_and_from_deap_tokens():
    from luxogp.gp.tree import from_deap, to_deap

    pset = make_pset(TERMS)
    RNG.current = random.Random(9)
    tree = gp.PrimitiveTree(gp.genHalfAndHalf(pset, 2, 5))
    assert str(to_deap(from_deap(tree), pset)) == str(tree)


def _run(tiny, tmp_path, name, **over):
    import luxogp

    cfg = tiny(**over)
    return luxogp.run(cfg, out=tmp_path / name)


def _same_run(a, b):
    cols = [c for c in a.log.columns if c != "wall_s"]
    pd.testing.assert_frame_equal(a.log[cols], b.log[cols])
    from luxogp.gp import controller_text

    assert controller_text(a.controller) == controller_text(b.controller)
    pd.testing.assert_frame_equal(a.best_cases, b.best_cases)


def test_seeded_evolution_is_identical_twice_and_with_two_workers(tiny, tmp_path):
    one = _run(tiny, tmp_path, "a")
    again = _run(tiny, tmp_path, "b")
    two = _run(tiny, tmp_path, "c", workers=2)
    _same_run(one, again)
    _same_run(one, two)
    other = _run(tiny, tmp_path, "d", seed=2)
    assert not other.log["best_fitness"].equals(one.log["best_fitness"])


def test_replay_reproduces_best_cases(tiny, tmp_path):
    import luxogp

    result = _run(tiny, tmp_path, "r")
    frame = luxogp.replay(tmp_path / "r" / "best_controller.sexp", list(result.goals), gait=True)
    pd.testing.assert_frame_equal(frame, result.best_cases)  # the gait figures too
    on_disk = pd.read_csv(tmp_path / "r" / "best_cases.csv")
    assert np.allclose(on_disk["fitness"], result.best_cases["fitness"], rtol=0, atol=0)
