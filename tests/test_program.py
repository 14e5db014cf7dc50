"""Case programs: the fused loop computes exactly what the parts compute one call at a time."""

import math
import random
import time

import numpy as np
import pytest
from deap import gp

from luxogp.config import load_config
from luxogp.gp.controller import compile_trees, controller_code
from luxogp.gp.io import parse_tree
from luxogp.gp.primitives import make_pset
from luxogp.gp.rng import stream
from luxogp.gp.sexpr import parse
from luxogp.gp.tree import from_deap
from luxogp.sim import make_world, simulate
from luxogp.sim.program import CLOCK_EVERY, ControllerCode, OutOfTime, build_program, callable_code, clock
from luxogp.sim.spring import make_spring
from luxogp.tasks import make_task
from luxogp.tasks.hop import COL

DURATION = 1.0


@pytest.fixture(scope="module")
def setup(lamp):
    cfg = load_config(overrides={"task.duration": DURATION})
    world = make_world(lamp, cfg.sim)
    yield world, make_task(lamp, cfg.task, cfg.fitness)
    world.close()


def step_by_step(world, task, fn, goal):
    """The case as separate calls: read, observe (the task's kernel), controller, spring, step."""
    ep, spring = task.episode(goal), make_spring(world.character)
    world.reset()
    steps = round(DURATION / world.dt)
    for k in range(steps + 1):
        s = world.read()
        if not ep.observe(s, k * world.dt) or k == steps:
            break
        torques = spring(fn(*ep.sensors), s.q, s.dq)
        if torques is None:
            ep.fail()
            break
        world.step(torques)
    return ep.result(world.character)


def ramped(terminals, n, seed):
    pset = make_pset(terminals)
    with stream(random.Random(seed)):
        return [tuple(tuple(from_deap(gp.PrimitiveTree(gp.genHalfAndHalf(pset, 1, 5)))) for _ in range(3))
                for _ in range(n)]


TERMINALS = {"t", "a0", "a1", "a2", "s0", "px", "py", "pz", "vx", "vy", "vz", "goal_met", "goal_dist"}


def trees_of(*texts):
    return tuple(tuple(parse_tree(parse(t)[0], TERMINALS)) for t in texts)


SPECIAL = [
    trees_of("0", "0", "0"),
    trees_of("(* a0 30)", "(- 0 (* vx 3))", "(ifltz s0 20 -20)"),  # reads some terminals only
    trees_of("(% 1 (- t 0.5))", "goal_dist", "(* px goal_met)"),
    trees_of("(ifltz (- t 0.3) 0 (% 1 0))", "0", "0"),  # % by zero is 1 (protected)
    trees_of("(* (* t 1e300) 1e300)", "0", "0"),  # inf once t > 0: fails the case
]


def test_fused_case_equals_the_calls_one_at_a_time(setup):
    world, task = setup
    population = ramped(task.terminals, 14, seed=3) + SPECIAL
    outcomes = set()
    for i, trees in enumerate(population):
        goal = 0.05 + 0.05 * (i % 10)
        fused = simulate(world, controller_code(trees, task.terminals), task.episode(goal), DURATION)
        ref = step_by_step(world, task, compile_trees(trees, task.terminals), goal)
        np.testing.assert_array_equal(fused, ref, err_msg=str(trees))
        outcomes.add(("failed" if fused[COL["failed"]] else "ran", bool(fused[COL["hit"]])))
    assert ("failed", False) in outcomes and ("ran", False) in outcomes  # both paths were exercised


def test_only_the_sensors_a_controller_reads_are_computed(setup):
    world, task = setup
    code = controller_code(trees_of("(* a1 2)", "vx", "(ifltz 1 s0 t)"), task.terminals)
    assert list(code.args) == ["t", "a1", "vx"]  # s0 sits in a branch that is never taken
    source = build_program(world, code, task).source()
    assert "force / weight" not in source and "vx * 100.0" in source


def test_a_python_callable_runs_as_a_controller(setup):
    world, task = setup
    seen = []

    def fn(*sensors):
        seen.append(sensors)
        return (0.0, 0.0, 0.0)

    row = simulate(world, fn, task.episode(0.2), DURATION)
    assert len(seen) == round(DURATION / world.dt) and len(seen[0]) == len(task.terminals)
    np.testing.assert_array_equal(row, simulate(world, callable_code(fn, task.terminals, 3), task.episode(0.2),
                                                DURATION))


def test_on_step_sees_every_step_and_the_world(setup):
    world, task = setup
    ks = []
    simulate(world, lambda *s: (0.0, 0.0, 0.0), task.episode(0.2), DURATION, on_step=lambda k, w: ks.append(k))
    assert ks == list(range(round(DURATION / world.dt) + 1))


def test_a_case_past_its_deadline_stops(setup):
    world, task = setup
    with pytest.raises(OutOfTime):
        simulate(world, lambda *s: (0.0, 0.0, 0.0), task.episode(0.2), DURATION, deadline=-math.inf)


def test_the_deadline_counts_cpu_time_not_time_stopped(setup):
    """A process that is stopped, or waits for a core, spends no CPU time: it runs no case out of time."""
    world, task = setup
    assert round(DURATION / world.dt) > 2 * CLOCK_EVERY  # the clock is read after the pause

    def pause(k, _world):
        if k == 1:
            time.sleep(0.6)

    def still(*_sensors):
        return (0.0, 0.0, 0.0)

    row = simulate(world, still, task.episode(0.2), DURATION, on_step=pause, deadline=clock() + 0.3)
    np.testing.assert_array_equal(row, simulate(world, still, task.episode(0.2), DURATION))


def test_a_controller_reading_an_unknown_terminal_is_refused(setup):
    world, task = setup
    code = ControllerCode(("o = s0",), ("o", "o", "o"), {"nope": "s0"})
    with pytest.raises(ValueError, match="nope"):
        build_program(world, code, task).source()


# --------------------------------------------------------------------------- the plain-Python path


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_hop_through_the_plain_python_adapters_is_bit_for_bit_its_fast_path(setup, seed):
    """The built-in task and backend, run through plain_step_code / plain_engine_code, one call per step."""
    world, task = setup
    pset = make_pset(task.terminals)
    with stream(random.Random(seed)):
        trees = tuple(tuple(from_deap(gp.PrimitiveTree(gp.genHalfAndHalf(pset, 2, 5)))) for _ in range(3))
    code = controller_code(trees, task.terminals)
    fast, plain = build_program(world, code, task), build_program(world, code, task, plain=True)
    assert "_observe(" in plain.source() and "_read()" in plain.source() and "_observe(" not in fast.source()
    for goal in (0.1, 0.35, 0.6):
        a = simulate(world, fast, task.episode(goal), DURATION)
        b = simulate(world, plain, task.episode(goal), DURATION)
        assert a.tobytes() == b.tobytes(), goal


def test_a_failing_case_fails_the_same_on_the_plain_path(setup):
    world, task = setup
    code = controller_code(trees_of("(* 1e300 (* 1e300 t))", "0", "0"), task.terminals)  # inf after t > 0
    fast, plain = build_program(world, code, task), build_program(world, code, task, plain=True)
    a = simulate(world, fast, task.episode(0.2), DURATION)
    b = simulate(world, plain, task.episode(0.2), DURATION)
    assert a[COL["failed"]] == 1.0 and a.tobytes() == b.tobytes()
