"""Islands: the population bred as separate demes, with ring migration of the best."""

from __future__ import annotations

import dataclasses
import json
import random

import numpy as np
import pandas as pd
import pytest
from deap import gp
from helpers import assert_same_with_two_workers_and_after_a_resume, tiny_config
from test_evolve import make_evolution

import luxogp
from luxogp.character import load_character
from luxogp.errors import ConfigError, Interrupted
from luxogp.gp import make_pset
from luxogp.gp.rng import RNG, stream
from luxogp.results.checkpoint import read_checkpoint
from luxogp.search.evolve import Individual, islands
from luxogp.tasks import make_task
from luxogp.tasks.cases import CaseSchedule
from luxogp.tasks.hop import CASE_COLUMNS, COL


def test_islands_are_consecutive_blocks_the_first_ones_larger():
    blocks = islands(list(range(10)), 3)
    assert blocks == [[0, 1, 2, 3], [4, 5, 6], [7, 8, 9]]
    assert islands(list(range(4)), 1) == [[0, 1, 2, 3]]


def tagged(evo, terminal: str, fit: float) -> Individual:
    """An individual whose every tree is one terminal, with a known fitness."""
    ind = Individual([gp.PrimitiveTree([evo.pset.mapping[terminal]]) for _ in range(evo.n_trees)])
    ind.fitness.values = (fit,)
    return ind


def population(evo, per_island: int = 6):
    """Island 0 is all ``t`` trees, island 1 all ``px`` trees; fitness rises with the index."""
    return [tagged(evo, "t", float(i)) for i in range(per_island)] + \
           [tagged(evo, "px", float(i)) for i in range(per_island)]


def test_without_migration_offspring_come_from_their_own_island_only():
    evo = make_evolution(population=12, islands=2, migration_interval=3, migrants=2)
    with stream(random.Random(1)):
        children = evo.breed(population(evo), g=0)  # (0 + 1) % 3: no migration
    assert len(children) == 12
    assert {str(t) for ind in children[:6] for t in ind} == {"t"}
    assert {str(t) for ind in children[6:] for t in ind} == {"px"}


def test_migration_sends_copies_of_the_best_around_the_ring_in_place_of_the_worst():
    evo = make_evolution(population=12, islands=2, migration_interval=3, migrants=2)
    pop = population(evo)
    demes = evo.structure.migrate(islands(pop, 2), g=2)  # (2 + 1) % 3 == 0
    for i, source in ((0, pop[6:8]), (1, pop[0:2])):
        deme = demes[i]
        assert [ind.fitness.values[0] for ind in deme[:4]] == [0.0, 1.0, 2.0, 3.0]  # the best 4 stay
        incoming = deme[4:]  # the worst two (fitness 4 and 5) were replaced
        assert [ind.key() for ind in incoming] == [ind.key() for ind in source]
        assert [ind.fitness.values[0] for ind in incoming] == [0.0, 1.0]
        assert all(a is not b for a, b in zip(incoming, source, strict=True))  # copies
    assert [ind.key() for ind in pop[:6]] == ["\n".join(["t"] * evo.n_trees)] * 6  # the old lists are untouched
    assert evo.structure.migrate(islands(pop, 2), g=1) == islands(pop, 2)


def test_one_island_breeds_as_before():
    """islands: 1 is the plain loop: the same offspring, drawn in the same order."""
    a, b = make_evolution(), make_evolution(islands=1, migrants=5)
    RNG.current = random.Random(0)
    pop = a.initial_population()
    for ind, fit in zip(pop, range(len(pop)), strict=True):
        ind.fitness.values = (float(fit % 7),)
    with stream(random.Random(4)):
        one = a.breed(pop, 0)
    with stream(random.Random(4)):
        two = b.breed(pop, 0)
    assert [ind.key() for ind in one] == [ind.key() for ind in two]


ISLANDS = {"gp.population": 12, "gp.generations": 4, "gp.islands": 3, "gp.migration_interval": 2,
           "gp.migrants": 1, "task.duration": 0.4, "cases.count": 2}


def test_an_island_run_is_the_same_with_two_workers_and_after_a_resume(tmp_path):
    one = assert_same_with_two_workers_and_after_a_resume(ISLANDS, tmp_path)
    plain = luxogp.run(tiny_config(**{**ISLANDS, "gp.islands": 1}), write=False)
    log = pd.read_csv(one / "log.csv")
    assert not log.drop(columns="wall_s").equals(plain.log.drop(columns="wall_s"))  # islands change the run


@pytest.mark.parametrize(("settings", "message"), [
    ({"gp.population": 5, "gp.islands": 3}, "too small for 3 islands"),
    ({"gp.population": 12, "gp.islands": 3, "gp.migrants": 4}, "migrants must be smaller"),
    ({"gp.population": 12, "gp.islands": 3, "gp.elitism": 4}, "of an island"),
])
def test_island_settings_that_cannot_work_are_config_errors(settings, message):
    with pytest.raises(ConfigError, match=message):
        tiny_config(**settings)


# --------------------------------------------------------------------------- the islands' race (gp.cull_after)

RACE = {"gp.population": 12, "gp.generations": 4, "gp.islands": 3, "gp.migrants": 0, "gp.cull_after": 1,
        "task.duration": 0.4, "cases.count": 4, "cases.validation": 2}


def test_the_race_keeps_the_island_whose_best_does_best_on_the_validation_goals():
    config = tiny_config(**RACE)
    result = luxogp.run(config, write=False)
    log = result.log
    # 12 individuals a generation up to the cull after generation 1, then the winner's 4
    assert log["individuals"].tolist() == [12, 24, 28, 32]
    assert log["islands"].tolist() == [3, 1, 1, 1]
    assert len(result.extras["population"]) == 4


def test_cull_picks_the_island_of_the_best_champion():
    evo = make_evolution(population=12, islands=3, migrants=0, cull_after=1, generations=4)
    pop = [tagged(evo, "t", 5.0 + i) for i in range(4)] + [tagged(evo, "px", 1.0 + i) for i in range(4)] + \
          [tagged(evo, "t", 3.0 + i) for i in range(4)]
    final = [ind.fitness.values[0] for ind in pop]
    kept, kept_final, cost = evo.cull(pop, final)  # no validation goals: judged on the training fitness
    assert kept == pop[4:8] and kept_final == [1.0, 2.0, 3.0, 4.0] and cost == 0
    assert evo.structure.demes(0) == 3 and evo.structure.demes(1) == 1 and evo.examined(3, 4) == 12 * 2 + 4 * 2


def test_cull_judges_the_champions_on_the_validation_goals_not_the_training_ones():
    def evaluate(batch, goals):  # on the validation goal only `t` trees do well
        rows = []
        for trees, case_goals in zip(batch, goals, strict=True):
            row = np.zeros((len(case_goals), len(CASE_COLUMNS)))
            row[:, COL["goal"]] = [case.goal for case in case_goals]
            row[:, COL["main"]] = 0.0 if "px" not in str(trees) else 1.0
            rows.append(row)
        return rows

    schedule = dataclasses.replace(CaseSchedule.fixed((0.2, 0.3)), validation=(0.5,))
    evo = make_evolution(evaluate, schedule, population=12, islands=3, migrants=0, cull_after=1, generations=4)
    pop = [tagged(evo, "t", 5.0 + i) for i in range(4)] + [tagged(evo, "px", 1.0 + i) for i in range(4)] + \
          [tagged(evo, "t", 3.0 + i) for i in range(4)]
    kept, _, cost = evo.cull(pop, [ind.fitness.values[0] for ind in pop])
    assert kept == pop[:4]  # the first `t` island: its champion ties with the third's, the lower island wins
    assert cost == 2  # the champions on the one validation goal; the two `t` champions are one individual


VALIDATION = {"t": 0.5, "px": 0.1, "py": 0.3, "pz": 0.9, "vx": 0.8}  # main on the validation goal, by terminal


def by_terminal(batch, goals):
    rows = []
    for trees, case_goals in zip(batch, goals, strict=True):
        row = np.zeros((len(case_goals), len(CASE_COLUMNS)))
        row[:, COL["goal"]] = [case.goal for case in case_goals]
        row[:, COL["main"]] = VALIDATION[trees[0][0].name]  # each tree one terminal (token Var)
        rows.append(row)
    return rows


def islands_of(evo, *terminals):
    """An island of 4 copies for each terminal, all with training fitness 1."""
    return [tagged(evo, terminal, 1.0) for terminal in terminals for _ in range(4)]


@pytest.mark.parametrize(("cull_by", "winner"), [("best_so_far", 1), ("champion", 0)])
def test_best_so_far_decides_the_race_on_every_generation_of_it_not_the_last_alone(cull_by, winner):
    schedule = dataclasses.replace(CaseSchedule.fixed((0.2, 0.3)), validation=(0.5,))
    evo = make_evolution(by_terminal, schedule, population=12, islands=3, migrants=0, cull_after=1,
                         generations=4, cull_by=cull_by)
    first = islands_of(evo, "t", "px", "py")  # validation 0.5, 0.1, 0.3: island 1 leads
    evo.choose_best(first, [1.0] * 12, 0)
    then = islands_of(evo, "py", "pz", "vx")  # validation 0.3, 0.9, 0.8: island 0 leads in the cull generation
    evo.choose_best(then, [1.0] * 12, 1)
    if cull_by == "best_so_far":
        assert evo.island_best == [0.3, 0.1, 0.3]  # island 2's best was 0.3 in generation 0 (py)
    kept, _, cost = evo.cull(then, [1.0] * 12)
    assert kept == then[4 * winner: 4 * winner + 4]
    assert cost == 0  # this generation's validation scored them already
    assert evo.best_final == 0.1 and str(evo.best[0]) == "px"  # the best of run: the whole population's
    assert evo.island_best == []  # the race is over


def test_best_so_far_carries_the_islands_records_across_a_resume():
    schedule = dataclasses.replace(CaseSchedule.fixed((0.2, 0.3)), validation=(0.5,))
    settings = {"population": 12, "islands": 3, "migrants": 0, "cull_after": 1, "generations": 4,
                "cull_by": "best_so_far"}
    evo = make_evolution(by_terminal, schedule, **settings)
    first = islands_of(evo, "t", "px", "py")
    evo.choose_best(first, [1.0] * 12, 0)
    evo.population = first
    again = make_evolution(by_terminal, schedule, **settings)
    again.restore(evo.state(1))
    assert again.island_best == [0.5, 0.1, 0.3]
    then = islands_of(again, "py", "pz", "vx")
    again.choose_best(then, [1.0] * 12, 1)
    assert again.cull(then, [1.0] * 12)[0] == then[4:8]


def test_best_so_far_scores_each_island_in_the_race_and_resumes_with_their_records(tmp_path):
    settings = {**RACE, "gp.cull_by": "best_so_far"}
    calls = iter(range(1000))
    with pytest.raises(Interrupted):  # stopped after generation 0, in the race
        luxogp.run(tiny_config(**settings), out=tmp_path / "stopped", stop=lambda: next(calls) == 1)
    doc = json.loads((tmp_path / "stopped" / "checkpoint.json").read_text())
    assert doc["next_generation"] == 1 and len(doc["island_best"]) == 3
    assert all(isinstance(v, float) for v in doc["island_best"])
    config = tiny_config(**settings)
    task = make_task(load_character("lamp"), config.task, config.fitness)
    state = read_checkpoint(tmp_path / "stopped").state(make_pset(task.terminals, config.gp.constant_range),
                                                        3, len(task.layout.columns), len(task.layout.params))
    assert list(state.island_best) == doc["island_best"]
    assert_same_with_two_workers_and_after_a_resume(settings, tmp_path / "same", stop_after=1)
    plain = luxogp.run(tiny_config(**RACE), write=False).log
    best = luxogp.run(tiny_config(**settings), write=False).log
    # each island's validate_top best validated in the race: more validation cases than the whole population's
    assert (best["simulations"][:2] >= plain["simulations"][:2]).all()


def test_a_race_is_the_same_with_two_workers_and_after_a_resume_past_the_cull(tmp_path):
    assert_same_with_two_workers_and_after_a_resume(RACE, tmp_path, stop_after=3)  # stopped after generation 2


@pytest.mark.parametrize(("settings", "message"), [
    ({"gp.cull_after": 2}, "needs islands"),
    ({"gp.population": 12, "gp.islands": 3, "gp.generations": 4, "gp.cull_after": 3}, "before the last generation"),
    ({"gp.cull_by": "best_so_far"}, "needs cull_after"),
    ({**RACE, "cases.validation": 0, "gp.cull_by": "best_so_far"}, "needs cases.validation"),
])
def test_race_settings_that_cannot_work_are_config_errors(settings, message):
    with pytest.raises(ConfigError, match=message):
        tiny_config(**settings)
