"""Contract tests a plugin package runs on its own plugins, as luxogp runs them on its built-ins.

Subclass the contract of your plugin's kind in a test module, name what you registered, and
pytest (or any runner that collects ``Test*`` classes) runs every promise luxogp relies on::

    # tests/test_contracts.py of a plugin package
    from luxogp.testing import SelectionContract, TaskContract, TermSetContract

    class TestMyTask(TaskContract):
        task = "my_task"                 # its registered name
        params = {"side_range": 0.2}     # task.params, if it needs some

    class TestMyTerm(TermSetContract):
        terms = ["my_term"]              # added to hop, on both backends

    class TestMyPick(SelectionContract):
        selection = "my_pick"
        params = {"k": 3}                # gp.selection_params

luxogp's own tests subclass the same classes for every built-in (``tests/test_contracts.py``).
Nothing here needs pytest: each check is a method that raises ``AssertionError`` when a promise
is broken.
"""

from __future__ import annotations

import math
import random
from collections.abc import Mapping, Sequence
from typing import Any, ClassVar

import numpy as np

__all__ = ["BackendContract", "CharacterContract", "EngineContract", "FunctionContract", "PhaseContract",
           "SamplerContract", "SelectionContract", "TaskContract", "TermSetContract", "random_trees", "simulate"]


def random_trees(terminals: Sequence[str], n_trees: int, seed: int) -> tuple:
    """A seeded random controller (ramped half-and-half trees of depth 2-4) as token trees."""
    from deap import gp

    from luxogp.gp import make_pset
    from luxogp.gp.rng import stream
    from luxogp.gp.tree import from_deap

    pset = make_pset(tuple(terminals))
    with stream(random.Random(seed)):
        return tuple(tuple(from_deap(gp.PrimitiveTree(gp.genHalfAndHalf(pset, 2, 4)))) for _ in range(n_trees))


def simulate(character: str, task, backend: str, cases: Sequence, seed: int = 7, plain: bool = False) -> np.ndarray:
    """The rows of ``cases`` for a seeded random controller, a fresh world for the call."""
    from luxogp.character import load_character, resolve_character
    from luxogp.config import FitnessConfig
    from luxogp.search.parallel import CaseRunner, EvalSpec
    from luxogp.sim import sim_for

    sidecar = resolve_character(character)
    spec = EvalSpec(str(sidecar), sim_for(load_character(sidecar), backend=backend), task, FitnessConfig(),
                    tuple(cases))
    runner = CaseRunner(spec)
    try:
        trees = random_trees(runner.task.terminals, runner.character.n_joints, seed)
        if not plain:
            return runner.run(trees, tuple(cases))
        from luxogp.gp.controller import controller_code
        from luxogp.sim import simulate as run_one
        from luxogp.sim.program import build_program

        program = build_program(runner.world, controller_code(trees, runner.task.terminals), runner.task, plain=True)
        return np.stack([run_one(runner.world, program, runner.task.episode(c)) for c in cases])
    finally:
        runner.close()


class TaskContract:
    """A task: its sensors and layout, finite terms, the same bits for a case whatever ran before it."""

    task: ClassVar[str] = ""
    #: its ``task.params`` (default: the task's ``example_params``)
    params: ClassVar[Mapping[str, Any] | None] = None
    #: terms added to it (``task.terms``)
    terms: ClassVar[Sequence[str]] = ()
    character: ClassVar[str] = "lamp"
    backends: ClassVar[Sequence[str]] = ("pybullet", "mujoco")
    duration: ClassVar[float] = 0.8

    def config(self, **changes):
        from luxogp import registry
        from luxogp.config import TaskConfig

        params = registry.tasks.get(self.task).example_params if self.params is None else self.params
        return TaskConfig(**{"name": self.task, "duration": self.duration, "params": dict(params),
                             "terms": list(self.terms), **changes})

    def made(self):
        from luxogp.character import load_character
        from luxogp.config import FitnessConfig
        from luxogp.tasks import make_task

        return make_task(load_character(self.character), self.config(), FitnessConfig())

    def cases(self) -> tuple:
        """Three cases: the probe case, and two more of its kind (a distance scaled, the rest kept)."""
        from luxogp.tasks import Case

        task = self.made()
        probe = task.case(task.probe_case)
        return tuple(Case((probe.goal * f, *probe.values[1:]), probe.names) for f in (1.0, 0.8, 1.2))

    def test_it_is_a_task_with_sensors_and_a_layout(self):
        from luxogp.tasks import Episode, Task
        from luxogp.tasks.fitness import Layout

        task = self.made()
        assert isinstance(task, Task), f"{type(task).__name__} must subclass luxogp.tasks.Task"
        assert isinstance(task.layout, Layout)
        assert len(task.terminals) == len(set(task.terminals)) and "t" in task.terminals
        assert all(f"a{i}" in task.terminals for i in range(task.character.n_joints)), task.terminals
        assert isinstance(task.episode(self.cases()[0]), Episode)

    def test_a_case_gives_a_row_of_finite_terms_that_names_its_case(self):
        from luxogp.config import FitnessConfig
        from luxogp.tasks.fitness import cases_frame, fitness

        task = self.made()
        for backend in self.backends:
            rows = simulate(self.character, self.config(), backend, self.cases())
            assert rows.shape == (3, len(task.layout.columns)), (backend, rows.shape)
            for row, case in zip(rows, self.cases(), strict=True):
                named = row[: len(task.layout.params)].tolist()
                assert named == list(case.values), (backend, named, case)
            frame = cases_frame(rows, FitnessConfig(), task.layout)
            base = fitness(rows, FitnessConfig(), 1.0, task.layout)
            assert math.isfinite(base), backend
            for term in task.layout.terms:  # each a finite, non-negative column that its weight scales
                assert np.isfinite(frame[term]).all() and (frame[term] >= 0).all(), (backend, term)
                assert fitness(rows, FitnessConfig(weights={term: 5.0}), 1.0, task.layout) >= base - 1e-12, term

    def test_a_case_gives_the_same_bits_alone_in_order_and_reversed(self):
        cases = self.cases()
        for backend in self.backends:
            in_order = simulate(self.character, self.config(), backend, cases)
            again = simulate(self.character, self.config(), backend, cases)
            reversed_ = simulate(self.character, self.config(), backend, cases[::-1])[::-1]
            alone = np.stack([simulate(self.character, self.config(), backend, (c,))[0] for c in cases])
            assert in_order.tobytes() == again.tobytes(), (backend, "twice")
            for i, case in enumerate(cases):
                assert in_order[i].tobytes() == alone[i].tobytes(), (backend, case, "after other cases")
                assert reversed_[i].tobytes() == alone[i].tobytes(), (backend, case, "in reverse order")

    def test_its_fast_path_gives_the_plain_paths_bits(self):
        if self.made().case_code() is None:
            return  # a plain-Python task has one path only
        for backend in self.backends:
            fast = simulate(self.character, self.config(), backend, self.cases())
            plain = simulate(self.character, self.config(), backend, self.cases(), plain=True)
            assert fast.tobytes() == plain.tobytes(), backend

    def test_a_failed_case_is_a_whole_row(self):
        from luxogp.search.parallel import failed_cases

        task = self.made()
        rows = failed_cases(task, task.character, self.cases())
        assert rows.shape == (3, len(task.layout.columns))
        assert (rows[:, task.layout.index["failed"]] == 1).all()


class TermSetContract(TaskContract):
    """A term set: added to a host task (hop by default), its columns follow the host's and weigh in fitness."""

    task = "hop"
    terms: ClassVar[Sequence[str]] = ()

    def test_its_terms_are_weighted_columns_after_the_hosts(self):
        from luxogp import registry
        from luxogp.config import FitnessConfig
        from luxogp.tasks.fitness import fitness

        host = registry.tasks.get(self.task)
        own, layout = host.layout_for(self.config(terms=[])), host.layout_for(self.config())
        added = [c for c in layout.columns if c not in own.columns]
        assert layout.columns[: len(own.columns)] == own.columns and set(self.terms) <= set(added)
        rows = simulate(self.character, self.config(), self.backends[0], self.cases())
        assert rows[:, : len(own.columns)].tobytes() == \
            simulate(self.character, self.config(terms=[]), self.backends[0], self.cases()).tobytes()
        for term in self.terms:
            heavier = FitnessConfig(weights={term: 5.0})
            assert fitness(rows, heavier, 1.0, layout) >= fitness(rows, FitnessConfig(), 1.0, layout) - 1e-12


class SelectionContract:
    """A selection method: k parents from the population, drawn from the run's own stream only."""

    selection: ClassVar[str] = ""
    params: ClassVar[Mapping[str, Any]] = {}

    class Run:
        """What a selection method may use: the run's stream, its gp section, lexicase's errors."""

        def __init__(self, seed: int, population, selection: str, params) -> None:
            from luxogp.config import FitnessConfig, GPConfig
            from luxogp.gp import make_pset
            from luxogp.search.evolve import Evolution
            from luxogp.tasks.cases import CaseSchedule

            self.rng = random.Random(seed)
            self.cfg = GPConfig(population=len(population), tournament_size=3, selection=selection,
                                selection_params=dict(params))
            self._evo = Evolution(make_pset(("t",)), 1, self.cfg, FitnessConfig(), lambda b, g: [], seed,
                                  CaseSchedule.fixed((0.1, 0.2)))

        def case_errors(self, population):
            return self._evo.case_errors(population)

    @staticmethod
    def population(n: int = 20) -> list:
        from deap import gp

        from luxogp.config import FitnessConfig
        from luxogp.gp import make_pset
        from luxogp.search.evolve import Individual
        from luxogp.tasks.fitness import default_layout, fitness

        layout = default_layout()
        pset = make_pset(("t",))
        out = []
        for i in range(n):
            ind = Individual([gp.PrimitiveTree([pset.mapping["t"]])])
            rows = np.zeros((2, len(layout.columns)))
            rows[:, layout.index["main"]] = [i / 3, (n - 1 - i) / 3 + (i % 3) / 7]  # trade-offs for lexicase
            ind.cases = rows
            ind.fitness.values = (fitness(rows, FitnessConfig(), 0.5),)
            out.append(ind)
        return out

    def draw(self, population, k: int, seed: int) -> list[int]:
        from luxogp import registry

        select = registry.selections.get(self.selection)
        chosen = select(population, k, self.Run(seed, population, self.selection, self.params))
        where = {id(ind): i for i, ind in enumerate(population)}
        assert all(id(p) in where for p in chosen), "a parent that is not in the population"
        return [where[id(p)] for p in chosen]

    def test_it_draws_k_parents_from_the_runs_stream_only(self):
        pop = self.population()
        random.seed(1)
        a = self.draw(pop, 30, 5)
        random.seed(2)  # the global stream must not matter
        state = random.getstate()
        b = self.draw(pop, 30, 5)
        assert random.getstate() == state, "it drew from the global random stream"
        assert a == b and len(a) == 30
        assert self.draw(pop, 30, 6) != a, "another stream gave the same parents"
        assert self.draw(pop, 0, 5) == []


class PhaseContract:
    """A phase function: from its start to 1 at the end of the run, never taking style weight back."""

    phase: ClassVar[str] = ""
    params: ClassVar[Mapping[str, Any]] = {}

    def test_it_runs_from_its_start_to_one(self):
        from luxogp import registry

        fn = registry.phases.get(self.phase)
        values = [fn(g / 9, **self.params) for g in range(10)]
        assert all(0.0 <= v <= 1.0 for v in values) and values[-1] == 1.0, values
        assert values == sorted(values), values


class SamplerContract:
    """A case sampler: seeded, and within the goal range."""

    sampler: ClassVar[str] = ""
    params: ClassVar[Mapping[str, Any]] = {}

    def test_it_is_seeded_and_stays_in_the_range(self):
        from luxogp import registry

        fn = registry.samplers.get(self.sampler)
        a = fn(8, (0.05, 0.60), np.random.default_rng(3), None, **self.params)
        b = fn(8, (0.05, 0.60), np.random.default_rng(3), None, **self.params)
        assert len(a) == 8 and np.array_equal(a, b) and ((a >= 0.05) & (a <= 0.60)).all()
        assert not np.array_equal(a, fn(8, (0.05, 0.60), np.random.default_rng(4), None, **self.params))


class CharacterContract:
    """A character: it stands in its neutral pose, and its cases give the same bits in any order."""

    character: ClassVar[str] = ""
    backends: ClassVar[Sequence[str]] = ("pybullet", "mujoco")

    def test_its_gains_hold_the_neutral_pose(self):
        from luxogp.character import load_character, resolve_character
        from luxogp.config import FitnessConfig, TaskConfig
        from luxogp.gp.tree import Const
        from luxogp.search.parallel import CaseRunner, EvalSpec
        from luxogp.sim import sim_for
        from luxogp.tasks.fitness import cases_frame

        sidecar = resolve_character(self.character)
        ch = load_character(sidecar)
        for backend in self.backends:
            runner = CaseRunner(EvalSpec(str(sidecar), sim_for(ch, backend=backend), TaskConfig(duration=2.0),
                                         FitnessConfig(), (0.1,)))
            try:
                rows = runner.run(tuple((Const(0.0),) for _ in range(ch.n_joints)), (0.1,))
            finally:
                runner.close()
            case = cases_frame(rows, FitnessConfig()).iloc[0]
            assert case["fall"] == 0 and not case["failed"], backend
            assert abs(case["final_distance"] - 0.1) < 0.005, (backend, "the base drifted")
            assert case["neutral"] < 0.02 and case["end_speed"] < 0.01, (backend, "the pose was not kept")

    def test_its_springs_are_stable_at_its_step(self):
        # an explicit spring too stiff or too damped for its lightest link grows a little each step: the stool
        # and the inchworm did at 1/240 s, so the stool tumbled and the inchworm chattered (sidecar max_dt)
        from luxogp.analysis.sidecar import explicit_radius, measure_pose
        from luxogp.character import load_character, parse_urdf, resolve_character
        from luxogp.sim import sim_for

        ch = load_character(resolve_character(self.character))
        pose = measure_pose(ch.urdf, parse_urdf(ch.urdf)[1], dict(zip(ch.actuated, ch.neutral, strict=True)))
        dt = sim_for(ch).dt
        radius = explicit_radius(pose, ch.actuated, dict(zip(ch.actuated, ch.kp, strict=True)),
                                 dict(zip(ch.actuated, ch.kd, strict=True)), dt)
        assert radius <= 1 + 1e-6, (f"one step at sim.dt = {dt:.6g} s grows the springs' motion {radius:.3g}-fold: "
                                    "lower kd (or kp), or give the sidecar a shorter max_dt")

    def test_a_case_gives_the_same_bits_alone_in_order_and_reversed(self):
        from luxogp.config import TaskConfig

        goals, task = (0.1, 0.3, 0.5), TaskConfig(duration=2.0)
        for backend in self.backends:
            for seed in (2, 4):
                in_order = simulate(self.character, task, backend, goals, seed)
                reversed_ = simulate(self.character, task, backend, goals[::-1], seed)[::-1]
                alone = np.stack([simulate(self.character, task, backend, (g,), seed)[0] for g in goals])
                assert in_order.tobytes() == simulate(self.character, task, backend, goals, seed).tobytes()
                for i, goal in enumerate(goals):
                    assert in_order[i].tobytes() == alone[i].tobytes(), (backend, seed, goal, "after other cases")
                    assert reversed_[i].tobytes() == alone[i].tobytes(), (backend, seed, goal, "reversed")


class BackendContract(CharacterContract):
    """A backend: a world of the contract's class, whose reset returns it to the same start."""

    backend: ClassVar[str] = ""
    character = "lamp"

    @property
    def backends(self):  # type: ignore[override]
        return (self.backend,)

    def test_it_is_a_world_that_reads_a_state(self):
        from luxogp.character import load_character
        from luxogp.sim import World, make_world, sim_for

        ch = load_character(self.character)
        world = make_world(ch, sim_for(ch, backend=self.backend))
        try:
            assert isinstance(world, World)
            world.reset()
            s = world.read()
            assert len(s.q) == len(s.dq) == ch.n_joints and len(s.base_pos) == len(s.base_vel) == 3
            assert len(world.link_poses()) == len(ch.link_order())
            world.step([0.0] * ch.n_joints)
            world.reset()
            again = world.read()
            assert all(np.array_equal(np.asarray(u), np.asarray(v)) for u, v in zip(again, s, strict=True)), \
                "reset did not return to the start state"
        finally:
            world.close()


class EngineContract:
    """An evaluation engine: each individual's rows as :class:`luxogp.search.parallel.CaseRunner` gives them,
    in the batch's order, whatever the number of workers, its own goals per individual or the spec's."""

    engine: ClassVar[str] = ""
    params: ClassVar[Mapping[str, Any]] = {}
    workers: ClassVar[tuple[int, ...]] = (1, 2)

    def spec(self):
        from luxogp.character import resolve_character
        from luxogp.config import FitnessConfig, SimConfig, TaskConfig
        from luxogp.search.parallel import EvalSpec
        from luxogp.tasks import Case

        return EvalSpec(str(resolve_character("lamp")), SimConfig(), TaskConfig(duration=0.4), FitnessConfig(),
                        (Case((0.2,)), Case((0.35,))))

    def test_it_gives_the_rows_a_case_runner_gives_in_order(self):
        from luxogp.character import load_character
        from luxogp.config import ParallelConfig
        from luxogp.search.parallel import CaseRunner, make_evaluator
        from luxogp.tasks import Case, make_task

        spec = self.spec()
        terminals = make_task(load_character(spec.character), spec.task, spec.fitness).terminals
        batch = [random_trees(terminals, 3, seed) for seed in range(5)]
        own = [None, (Case((0.1,)),), None, (Case((0.35,)), Case((0.2,))), None]
        runner = CaseRunner(spec)
        try:
            expected = [runner.run(trees, spec.goals if g is None else g) for trees, g in zip(batch, own, strict=True)]
        finally:
            runner.close()
        parallel = ParallelConfig(engine=self.engine, engine_params=dict(self.params))
        for workers in self.workers:
            evaluator = make_evaluator(spec, workers, parallel)
            try:
                got = evaluator.evaluate(batch, own)
                assert len(got) == len(batch), (workers, len(got))
                for i, (rows, want) in enumerate(zip(got, expected, strict=True)):
                    assert np.asarray(rows).tobytes() == want.tobytes(), (self.engine, workers, "individual", i)
                assert evaluator.evaluate([], []) == [], "an empty batch"
            finally:
                evaluator.close()


class FunctionContract:
    """A GP function: its compiled form (the template, or the call) gives its ``impl``'s bits on every argument,
    the awkward ones too (signed zeros, infinities, NaN), and a tree that uses it reads back from text."""

    function: ClassVar[str] = ""
    VALUES: ClassVar[tuple[float, ...]] = (0.0, -0.0, 1.0, -2.5, 1e-300, 3e8, math.inf, -math.inf, math.nan)

    def test_its_compiled_form_gives_its_impls_bits(self):
        import itertools
        import struct

        from luxogp.gp.controller import compile_trees
        from luxogp.gp.primitives import Function, function
        from luxogp.gp.tree import Op, Var

        fn = function(self.function)
        assert isinstance(fn, Function)
        names = tuple(f"x{i}" for i in range(fn.arity))
        compiled = compile_trees([[Op(self.function, fn.arity), *(Var(n) for n in names)]], names)
        for args in itertools.product(self.VALUES, repeat=fn.arity):
            want = float(fn.impl(*args))
            got = compiled(*args)[0]
            assert struct.pack("<d", got) == struct.pack("<d", want) or (math.isnan(got) and math.isnan(want)), \
                (self.function, args, got, want)

    def test_a_tree_with_it_reads_back_from_text(self):
        from luxogp.gp.io import parse_tree, tree_line
        from luxogp.gp.primitives import function
        from luxogp.gp.sexpr import parse
        from luxogp.gp.tree import Const, Op, Var

        arity = function(self.function).arity
        tokens = [Op(self.function, arity), Var("t"), *(Const(1.5) for _ in range(arity - 1))]
        assert parse_tree(parse(tree_line(tokens))[0], {"t"}) == tokens
