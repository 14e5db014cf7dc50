"""Each physics backend: PD springs, contacts, failures and case independence."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from luxogp.config import load_config
from luxogp.gp import controller_from_text
from luxogp.search.parallel import CaseRunner, EvalSpec
from luxogp.sim import make_world, simulate
from luxogp.tasks import make_task
from luxogp.tasks.hop import COL

BACKENDS = ["pybullet", "mujoco"]


@pytest.fixture(scope="module", params=BACKENDS)
def backend(request) -> str:
    return request.param


def spec_for(lamp_sidecar, backend, goals=(0.2,), **overrides):
    cfg = load_config(overrides={"task.duration": 1.0, "sim.backend": backend, **overrides})
    return EvalSpec(lamp_sidecar, cfg.sim, cfg.task, cfg.fitness, goals)


@pytest.fixture(scope="module")
def world(lamp, backend):
    cfg = load_config(overrides={"sim.backend": backend})
    w = make_world(lamp, cfg.sim)
    yield w, make_task(lamp, cfg.task, cfg.fitness)
    w.close()


def test_pd_spring_drives_joints_to_target(lamp, backend):
    cfg = load_config(overrides={"sim.gravity": 0.0, "sim.backend": backend})
    w = make_world(lamp, cfg.sim)
    offsets = (8.0, -10.0, 12.0)  # degrees from neutral
    simulate(w, lambda *s: offsets, make_task(lamp, cfg.task, cfg.fitness).episode(0.2), 2.0)
    q = np.degrees(np.asarray(w.read().q) - lamp.neutral)
    assert q == pytest.approx(offsets, abs=0.05)
    assert np.all(np.abs(w.read().dq) < 1e-3)
    w.close()


def test_pd_spring_under_gravity_sags_a_little(lamp, world):
    w, task = world
    offsets = (8.0, -10.0, 12.0)
    simulate(w, lambda *s: offsets, task.episode(0.2), 1.5)
    q = np.degrees(np.asarray(w.read().q) - lamp.neutral)
    assert q == pytest.approx(offsets, abs=5.0)
    assert np.all(np.abs(w.read().dq) < 0.05)


def test_desired_angles_are_clamped_to_limits(lamp, world):
    w, task = world
    simulate(w, lambda *s: (1e6, -1e6, 1e6), task.episode(0.2), 1.0)
    q = np.asarray(w.read().q)
    assert np.all(q <= lamp.upper + math.radians(3)) and np.all(q >= lamp.lower - math.radians(3))


def test_standing_lamp_stays_put(world):
    w, task = world
    row = simulate(w, lambda *s: (0.0, 0.0, 0.0), task.episode(0.3), 2.0)
    assert row[COL["final_distance"]] == pytest.approx(0.3, abs=1e-3)
    assert row[COL["fall"]] == 0.0 and row[COL["failed"]] == 0.0
    s = w.read()
    assert s.floor_force == pytest.approx(9.81 * w.character.total_mass, rel=0.02)


def test_head_hit_is_detected(world):
    w, task = world
    # Lean the lower arm far forward and fold the head down: the shade hits the floor.
    row = simulate(w, lambda *s: (55.0, 60.0, 60.0), task.episode(0.3), 2.0)
    assert row[COL["fall"]] == 1.0


def test_non_finite_output_fails_the_case_and_never_reaches_the_engine(world):
    w, task = world
    row = simulate(w, lambda t, *s: (0.0, math.nan if t > 0.1 else 0.0, 0.0), task.episode(0.3), 1.0)
    assert row[COL["failed"]] == 1.0 and np.isfinite(row[COL["main"]])
    # The world is not poisoned: the next case is normal.
    after = simulate(w, lambda *s: (0.0, 0.0, 0.0), task.episode(0.3), 1.0)
    assert after[COL["failed"]] == 0.0 and np.all(np.isfinite(w.read().base_pos))


WILD = """(luxogp-controller (format 1)
  (terminals t a0 a1 a2 s0 px py pz vx vy vz goal_met goal_dist)
  (joint j0 (* 40.0 (ifltz (- (% t 0.6) 0.3) -1.0 1.0)))
  (joint j1 (* -25.0 (ifltz (- (% t 0.45) 0.2) 1.0 -1.0)))
  (joint j2 (+ vx (* 3.0 a0))))"""


def test_case_does_not_depend_on_what_ran_before(lamp_sidecar, backend):
    wild = controller_from_text(WILD).trees
    calm = controller_from_text(WILD.replace("40.0", "4.0").replace("-25.0", "-5.0")).trees
    runner = CaseRunner(spec_for(lamp_sidecar, backend, goals=(0.15, 0.4)))
    first = runner.run(calm)
    runner.run(wild)
    runner.run(wild, goals=(0.55,))
    again = runner.run(calm)
    runner.close()
    assert np.array_equal(first, again, equal_nan=True)


def test_same_case_same_numbers_in_a_fresh_process(lamp_sidecar, backend):
    code = f"""
import json, sys
from luxogp.config import load_config
from luxogp.gp import controller_from_text
from luxogp.search.parallel import CaseRunner, EvalSpec
cfg = load_config(overrides={{"task.duration": 1.0, "sim.backend": {backend!r}}})
runner = CaseRunner(EvalSpec({lamp_sidecar!r}, cfg.sim, cfg.task, cfg.fitness, (0.15, 0.4)))
print(json.dumps([[float(x) for x in row] for row in runner.run(controller_from_text(sys.stdin.read()).trees)]))
"""
    out = subprocess.run([sys.executable, "-c", code], input=WILD, capture_output=True, text=True, check=True)
    fresh = np.array(json.loads(out.stdout.strip().splitlines()[-1]))
    runner = CaseRunner(spec_for(lamp_sidecar, backend, goals=(0.15, 0.4)))
    runner.run(controller_from_text(WILD.replace("40.0", "-20.0")).trees)  # something else first
    here = runner.run(controller_from_text(WILD).trees)
    runner.close()
    assert np.array_equal(fresh, here, equal_nan=True)


def test_link_poses_follow_link_order(lamp, world):
    w, _ = world
    w.reset()
    poses = w.link_poses()
    assert len(poses) == len(lamp.link_order())
    base_pos, base_q = poses[0]
    assert base_pos == pytest.approx(w.read().base_pos)
    assert sum(c * c for c in base_q) == pytest.approx(1.0)
