"""An age-layered population (ALPS): layers by age, each bred from itself and the one below."""

from __future__ import annotations

import math
import random

import pytest
from deap import gp
from helpers import assert_same_with_two_workers_and_after_a_resume, tiny_config
from test_evolve import make_evolution

from luxogp.errors import ConfigError
from luxogp.gp.rng import stream
from luxogp.search.evolve import Individual


def test_layers_hold_hornbys_polynomial_ages():
    evo = make_evolution(population=50, layers=5, age_gap=5)
    assert evo.structure.age_limits() == [5, 10, 20, 45, math.inf]
    assert make_evolution(population=20, layers=2, age_gap=3).structure.age_limits() == [3, math.inf]


def tagged(evo, terminal: str, fit: float, age: int) -> Individual:
    ind = Individual([gp.PrimitiveTree([evo.pset.mapping[terminal]]) for _ in range(evo.n_trees)])
    ind.fitness.values = (fit,)
    ind.age = age
    return ind


def layered(evo, bottom_ages=(0, 0, 0, 0), bottom_fit=(5.0, 6.0, 7.0, 8.0)):
    """3 layers of 4: the bottom all ``t`` trees, the middle ``px``, the top ``vx``."""
    bottom = [tagged(evo, "t", f, a) for f, a in zip(bottom_fit, bottom_ages, strict=True)]
    middle = [tagged(evo, "px", float(i), 6) for i in (1, 2, 3, 4)]
    top = [tagged(evo, "vx", float(i), 30) for i in (0, 1, 2, 3)]
    return bottom + middle + top


def test_each_layer_breeds_from_itself_and_the_one_below_and_offspring_are_older_than_their_parents():
    evo = make_evolution(population=12, layers=3, age_gap=5)
    with stream(random.Random(1)):
        children = evo.breed(layered(evo), g=0)  # no new start: (0 + 1) % 5
    assert len(children) == 12
    bottom, middle, top = children[:4], children[4:8], children[8:]
    assert {str(t) for ind in bottom for t in ind} == {"t"}  # the bottom has no layer below it
    assert {str(t) for ind in middle for t in ind} <= {"t", "px"}
    assert {str(t) for ind in top for t in ind} <= {"px", "vx"}
    # one generation older than the oldest parent: t parents are 0, px 6, vx 30
    assert [c.age for c in bottom] == [1] * 4
    assert {c.age for c in middle} <= {1, 7} and {c.age for c in top} <= {7, 31}
    assert 31 in {c.age for c in top}
    for child in middle + top:  # a px tree means a px parent
        if "px" in {str(t) for t in child}:
            assert child.age >= 7


def test_the_too_old_move_up_only_when_better_than_the_worst_there():
    evo = make_evolution(population=12, layers=3, age_gap=5, elitism=1, crossover_rate=0.0)
    # the bottom's best (fitness 0.5) has reached its layer's limit of 5: it moves up and, better than
    # every px, becomes the middle layer's elite; the bottom's other old one (9.0) is worse than them all
    pop = layered(evo, bottom_ages=(5, 0, 0, 5), bottom_fit=(0.5, 6.0, 7.0, 9.0))
    with stream(random.Random(2)):
        children = evo.breed(pop, g=0)
    elite = children[4]
    assert [str(t) for t in elite] == ["t"] * 3 and elite.fitness.values == (0.5,) and elite.age == 6
    assert not any(c.fitness.values == (9.0,) for c in children)  # dropped: not better than the worst px
    assert all(c.fitness.values[0] in (6.0, 7.0) for c in children[:4])  # the bottom kept its young ones


def test_every_age_gap_generations_the_bottom_starts_again_at_random():
    evo = make_evolution(population=12, layers=3, age_gap=5)
    pop = layered(evo)
    with stream(random.Random(3)):
        children = evo.breed(pop, g=4)  # (4 + 1) % 5 == 0: a new start
    bottom = children[:4]
    assert all(c.age == 0 and not c.fitness.valid for c in bottom)
    assert all(str(t) not in ("t", "px", "vx") for c in bottom for t in c)  # new random trees, not copies
    # the old bottom moved up, and its best (5.0) did not beat the px it met there (1-4): the middle is px only
    assert {str(t) for ind in children[4:8] for t in ind} <= {"t", "px"}


def test_an_age_layered_run_is_the_same_with_two_workers_and_after_a_resume(tmp_path):
    one = assert_same_with_two_workers_and_after_a_resume({"gp.layers": 3, "gp.age_gap": 1}, tmp_path)
    assert '"ages"' in (one / "checkpoint.json").read_text()  # the ages are checkpointed


@pytest.mark.parametrize(("settings", "message"), [
    ({"gp.layers": 3, "gp.islands": 2}, "use one"),
    ({"gp.layers": 7}, "too small for 7 layers"),
    ({"gp.layers": 3, "gp.elitism": 4}, "elitism must be smaller than a layer"),
])
def test_layer_settings_that_cannot_work_are_config_errors(settings, message):
    with pytest.raises(ConfigError, match=message):
        tiny_config(**settings)
