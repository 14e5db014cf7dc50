"""Contract tests: every registered plugin of each kind, built-in or not, keeps the same promises.

Parametrised over the registries, so a new built-in is covered by being registered; the
test plugin (``tests/plugins``) runs through the same checks in ``test_registry.py``.
"""

from __future__ import annotations

import math
import random
from pathlib import Path

import numpy as np
import pytest
from deap import gp
from export_helpers import gltf_reports, usd_errors
from helpers import tiny_config

from luxogp import registry
from luxogp.api import ControllerContext, cases_frame
from luxogp.character import available_characters, load_character, resolve_character
from luxogp.config import FitnessConfig, GPConfig, SimConfig, TaskConfig
from luxogp.evolve import Evolution, Individual
from luxogp.export.formats import ExportOptions, export
from luxogp.export.motion import record_motions
from luxogp.fitness import fitness
from luxogp.gp import make_pset
from luxogp.gp.controller import Controller
from luxogp.gp.rng import stream
from luxogp.gp.tree import from_deap
from luxogp.parallel import CaseRunner, EvalSpec
from luxogp.tasks import make_task
from luxogp.tasks.cases import CaseSchedule
from luxogp.tasks.hop import CASE_COLUMNS

BUILTIN = {kind: [e.name for e in reg.entries() if e.origin == registry.BUILTIN]
           for kind, reg in registry.REGISTRIES.items()}
BUILTIN["terms"] = [e.name for e in registry.task_terms() if e.origin == registry.BUILTIN]  # the tasks declare them
CHARACTERS = [e.name for e in available_characters().values()]
SIM = SimConfig()
TASK = TaskConfig(duration=0.8)


def random_trees(terminals, n_trees: int, seed: int):
    """A seeded random controller (ramped half-and-half trees) as token trees."""
    pset = make_pset(terminals)
    with stream(random.Random(seed)):
        return tuple(tuple(from_deap(gp.PrimitiveTree(gp.genHalfAndHalf(pset, 2, 4)))) for _ in range(n_trees))


def simulate(character: str, task: TaskConfig, backend: str, goals, seed: int = 7) -> np.ndarray:
    sidecar = resolve_character(character)
    ch = load_character(sidecar)
    spec = EvalSpec(str(sidecar), SimConfig(backend=backend), task, FitnessConfig(), tuple(goals))
    runner = CaseRunner(spec)
    try:
        trees = random_trees(runner.task.terminals, ch.n_joints, seed)
        return runner.run(trees, goals)
    finally:
        runner.close()


# --------------------------------------------------------------------------- characters, tasks, terms, backends


@pytest.mark.parametrize("character", CHARACTERS)
@pytest.mark.parametrize("backend", BUILTIN["backends"])
def test_a_character_simulates_a_random_controller_the_same_twice_with_finite_terms(character, backend):
    goals = (0.1, 0.3)
    a = simulate(character, TASK, backend, goals)
    b = simulate(character, TASK, backend, goals)
    assert a.shape == (2, len(CASE_COLUMNS))
    assert a.tobytes() == b.tobytes()
    frame = cases_frame(a, FitnessConfig())
    for term in make_task(load_character(character), TASK, FitnessConfig()).layout.terms:  # hop's
        assert np.isfinite(frame[term]).all() and (frame[term] >= 0).all(), term
    assert np.isfinite(frame["fitness"]).all()


#: the test plugin's characters, by folder: ``strider``'s links are of several collision shapes each
PLUGIN_CHARACTERS = [str(Path(__file__).parent / "plugins" / "luxogp_testplugin" / name)
                     for name in ("stick", "strider")]


@pytest.mark.parametrize("character", [*CHARACTERS, *PLUGIN_CHARACTERS], ids=lambda c: Path(c).name)
@pytest.mark.parametrize("backend", BUILTIN["backends"])
def test_a_case_gives_the_same_bits_alone_in_order_and_reversed(character, backend):
    """Each case starts from exactly the same state, whatever ran before it in the same world
    (pybullet's restoreState alone does not promise it for a link of several shapes: bullet3 #4387)."""
    goals, task = (0.1, 0.3, 0.5), TaskConfig(duration=2.0)
    for seed in (2, 4):  # controllers whose cases told the orders apart on the strider before the fix
        in_order = simulate(character, task, backend, goals, seed)
        reversed_ = simulate(character, task, backend, goals[::-1], seed)[::-1]
        alone = np.stack([simulate(character, task, backend, (g,), seed)[0] for g in goals])
        for i, goal in enumerate(goals):
            assert in_order[i].tobytes() == alone[i].tobytes(), (seed, goal, "after other cases")
            assert reversed_[i].tobytes() == alone[i].tobytes(), (seed, goal, "in reverse order")


def test_a_character_of_several_shapes_a_link_gets_the_complete_reset_and_the_others_the_cheap_one():
    from luxogp.sim.pybullet_backend import PyBulletWorld

    for character, complete in [("lamp", False), ("hopper", False), (PLUGIN_CHARACTERS[1], True)]:
        world = PyBulletWorld(load_character(character), SIM)
        try:
            assert world.complete_reset is complete, character
        finally:
            world.close()


@pytest.mark.parametrize("character", CHARACTERS)
def test_a_characters_pd_gains_hold_its_neutral_pose_against_gravity(character):
    """A controller that asks for the neutral pose stands still: no fall, no drift, the pose kept."""
    from luxogp.gp.tree import Const

    sidecar = resolve_character(character)
    ch = load_character(sidecar)
    runner = CaseRunner(EvalSpec(str(sidecar), SIM, TaskConfig(duration=2.0), FitnessConfig(), (0.1,)))
    try:
        rows = runner.run(tuple((Const(0.0),) for _ in range(ch.n_joints)), (0.1,))
    finally:
        runner.close()
    case = cases_frame(rows, FitnessConfig()).iloc[0]
    assert case["fall"] == 0 and not case["failed"]
    assert abs(case["final_distance"] - 0.1) < 0.005  # the base stayed where it started
    assert case["neutral"] < 0.02 and case["end_speed"] < 0.01  # within 2 % of each joint's range, at rest


@pytest.mark.parametrize("task", BUILTIN["tasks"])
def test_a_task_declares_its_sensors_and_gives_finite_fitness(task):
    params = getattr(registry.tasks.get(task), "example_params", {})  # a task that needs params gives an example
    cfg = TaskConfig(name=task, duration=0.8, params=params)
    ch = load_character("lamp")
    made = make_task(ch, cfg, FitnessConfig())
    assert len(made.terminals) == len(set(made.terminals)) and "t" in made.terminals
    assert all(f"a{i}" in made.terminals for i in range(ch.n_joints))
    case = getattr(made, "probe_case", 0.2)  # a task whose cases have several parameters names one
    rows = simulate("lamp", cfg, "pybullet", (case,))
    assert rows.shape == (1, len(made.layout.columns))
    params = rows[0, : len(made.layout.params)].tolist()
    assert params == pytest.approx(list(case) if isinstance(case, tuple) else [case])  # the row names its case
    assert math.isfinite(fitness(rows, FitnessConfig(), 1.0, made.layout))


@pytest.mark.parametrize("term", BUILTIN["terms"])
def test_every_term_is_a_weighted_column_of_each_case(term):
    task = {e.name: e for e in registry.task_terms()}[term].load()  # the task that declares it
    assert term in task.layout.terms and term in task.layout.columns
    cfg = TaskConfig(name=task.name, duration=0.8, params=getattr(task, "example_params", {}))
    rows = simulate("lamp", cfg, "pybullet", (getattr(task, "probe_case", 0.2),))
    heavier = FitnessConfig(weights={term: 5.0})
    frame = cases_frame(rows, FitnessConfig(), task.layout)
    assert fitness(rows, heavier, 1.0, task.layout) >= fitness(rows, FitnessConfig(), 1.0, task.layout) - 1e-12
    assert math.isfinite(float(frame[term].iloc[0]))


# --------------------------------------------------------------------------- selection, phases, samplers


class FakeRun:
    """What a selection method may use: the run's stream, its gp section, lexicase's errors."""

    def __init__(self, seed: int, population) -> None:
        self.rng = random.Random(seed)
        self.cfg = GPConfig(population=len(population), tournament_size=3)
        evo = Evolution(make_pset(("t",)), 1, self.cfg, FitnessConfig(), lambda b, g: [], seed,
                        CaseSchedule.fixed((0.1, 0.2)))
        self._evo = evo

    def case_errors(self, population):
        return self._evo.case_errors(population)


def population_of(n: int = 20):
    pset = make_pset(("t",))
    out = []
    for i in range(n):
        ind = Individual([gp.PrimitiveTree([pset.mapping["t"]])])
        rows = np.zeros((2, len(CASE_COLUMNS)))
        rows[:, CASE_COLUMNS.index("main")] = [i / 3, (n - 1 - i) / 3 + (i % 3) / 7]  # trade-offs for lexicase
        ind.cases = rows
        ind.fitness.values = (fitness(rows, FitnessConfig(), 0.5),)
        out.append(ind)
    return out


def indices(population, chosen) -> list[int]:
    """Where each chosen parent is in the population (by identity: the trees are all alike)."""
    where = {id(ind): i for i, ind in enumerate(population)}
    return [where[id(p)] for p in chosen]


@pytest.mark.parametrize("method", BUILTIN["selections"])
def test_a_selection_method_draws_only_from_the_runs_stream(method):
    select = registry.selections.get(method)
    pop = population_of()
    random.seed(1)
    a = indices(pop, select(pop, 30, FakeRun(5, pop)))
    random.seed(2)  # the global stream must not matter
    state = random.getstate()
    b = indices(pop, select(pop, 30, FakeRun(5, pop)))
    assert random.getstate() == state  # ... and must not be drawn from
    assert a == b and len(a) == 30
    c = indices(pop, select(pop, 30, FakeRun(6, pop)))
    assert c != a  # another stream, other parents


@pytest.mark.parametrize("name", BUILTIN["phases"])
def test_a_phase_function_runs_from_its_start_to_one(name):
    fn = registry.phases.get(name)
    values = [fn(g / 9) for g in range(10)]
    assert all(0.0 <= v <= 1.0 for v in values) and values[-1] == 1.0
    assert values == sorted(values)  # never takes style weight back


@pytest.mark.parametrize("name", BUILTIN["samplers"])
def test_a_case_sampler_is_seeded_and_stays_in_the_range(name):
    fn = registry.samplers.get(name)
    a = fn(8, (0.05, 0.60), np.random.default_rng(3), None)
    b = fn(8, (0.05, 0.60), np.random.default_rng(3), None)
    assert len(a) == 8 and np.array_equal(a, b) and ((a >= 0.05) & (a <= 0.60)).all()
    assert not np.array_equal(a, fn(8, (0.05, 0.60), np.random.default_rng(4), None))


# --------------------------------------------------------------------------- exporters


@pytest.fixture(scope="module")
def short_motions():
    cfg = tiny_config()
    sidecar = resolve_character("lamp")
    ch = load_character(sidecar)
    terminals = make_task(ch, cfg.task, cfg.fitness).terminals
    ctl = Controller(ch.actuated, terminals, random_trees(terminals, ch.n_joints, 3), {})
    ctx = ControllerContext(ctl, ch, sidecar, cfg.sim, TaskConfig(duration=0.5), cfg.fitness)
    return record_motions(ctx, [0.2, 0.4], 24)


@pytest.mark.parametrize("name", BUILTIN["exporters"])
def test_an_exporters_files_pass_the_official_validators(name, short_motions, tmp_path):
    paths = export(short_motions, tmp_path / f"clip.{name}", ExportOptions())
    assert paths and all(p.stat().st_size > 0 for p in paths)
    if name.startswith("usd"):
        from pxr import Usd

        for path in paths:
            assert usd_errors(Usd.Stage.Open(str(path))) == [], path
    elif name in ("glb", "gltf"):
        for report in gltf_reports(paths):
            assert report["numErrors"] == 0 and report["numWarnings"] == 0, report["messages"][:3]
            assert report["info"]["animationCount"] == len(short_motions)
    else:
        from PIL import Image

        for path in paths:
            with Image.open(path) as image:
                assert image.size[0] > 0 and image.format.lower() == name


@pytest.mark.parametrize("character", CHARACTERS)
def test_every_characters_motion_exports_cleanly_to_usd_and_gltf(character, tmp_path):
    from pxr import Usd

    sidecar = resolve_character(character)
    ch = load_character(sidecar)
    cfg = tiny_config()
    terminals = make_task(ch, cfg.task, cfg.fitness).terminals
    ctl = Controller(ch.actuated, terminals, random_trees(terminals, ch.n_joints, 5), {})
    motions = record_motions(ControllerContext(ctl, ch, sidecar, cfg.sim, TaskConfig(duration=0.5), cfg.fitness),
                             [0.2], 24)
    (usd,) = export(motions, tmp_path / f"{character}.usda")
    assert usd_errors(Usd.Stage.Open(str(usd))) == []
    (glb,) = export(motions, tmp_path / f"{character}.glb")
    (report,) = gltf_reports([glb])
    assert report["numErrors"] == 0 and report["numWarnings"] == 0, report["messages"][:3]
    assert report["info"]["animationCount"] == 1
