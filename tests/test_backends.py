"""pybullet and MuJoCo side by side: one state read the same way, a known hop on both, each one's fast path.

The two engines differ (contact models, solvers), so motion differs; what must agree is what
the rest of luxogp reads: units, signs and frames of every sensor, the standing pose, and that
a controller evolved on one does what it was evolved to do, roughly, on the other.
"""

from __future__ import annotations

import math
import random
from pathlib import Path

import numpy as np
import pytest
from deap import gp

from luxogp.api import load_controller
from luxogp.character import load_character
from luxogp.config import FitnessConfig, SimConfig, TaskConfig, load_config
from luxogp.gp.controller import controller_code
from luxogp.gp.primitives import make_pset
from luxogp.gp.rng import stream
from luxogp.gp.tree import from_deap
from luxogp.sim import make_world, simulate
from luxogp.sim.program import build_program, callable_code
from luxogp.tasks import make_task
from luxogp.tasks.fitness import cases_frame

ROOT = Path(__file__).resolve().parent.parent
BACKENDS = ("pybullet", "mujoco")
HOP = ROOT / "docs" / "results" / "fall3_seed1.sexp"  # robust on pybullet: within 4.3 mm of 20 held-out goals


@pytest.fixture(scope="module")
def worlds(lamp):
    made = {b: make_world(lamp, SimConfig(backend=b)) for b in BACKENDS}
    yield made
    for w in made.values():
        w.close()


def test_the_start_state_reads_alike(lamp, worlds):
    states = {}
    for name, world in worlds.items():
        world.reset()
        states[name] = world.read()
    a, b = states["pybullet"], states["mujoco"]
    assert np.degrees(np.subtract(a.q, b.q)) == pytest.approx([0, 0, 0], abs=0.1)  # the same sag, in radians
    assert a.dq == pytest.approx(b.dq, abs=0.02)  # rad/s: both still settling at t = 0, alike
    assert a.base_pos == pytest.approx(b.base_pos, abs=2e-3)  # metres, the base's centre, world frame
    assert a.base_vel == pytest.approx(b.base_vel, abs=1e-2)
    assert a.base_up_z == pytest.approx(1.0, abs=1e-4) and b.base_up_z == pytest.approx(1.0, abs=1e-4)
    weight = 9.81 * lamp.total_mass
    assert a.floor_force == pytest.approx(weight, rel=0.03) and b.floor_force == pytest.approx(weight, rel=0.03)
    assert not a.fall_contact and not b.fall_contact
    for (pa, qa), (pb_, qb) in zip(worlds["pybullet"].link_poses(), worlds["mujoco"].link_poses(), strict=True):
        assert pa == pytest.approx(pb_, abs=2e-3)  # every link frame, in link_order, xyzw
        assert abs(float(np.dot(qa, qb))) == pytest.approx(1.0, abs=1e-5)


@pytest.mark.parametrize("backend", BACKENDS)
def test_signs_a_push_forward_and_a_tilt(lamp, worlds, backend):
    """A positive torque turns a joint the positive way; a base pushed along +x moves along +x and tilts."""
    world = worlds[backend]
    world.reset()
    for _ in range(12):
        world.step([1.0, 0.0, 0.0])
    s = world.read()
    assert s.dq[0] > 0.1 and s.q[0] > lamp.neutral[0]
    world.reset()
    start = world.read().base_pos[0]
    task = make_task(lamp, TaskConfig(duration=0.6), FitnessConfig())
    simulate(world, lambda *sensors: (45.0, 0.0, 0.0), task.episode(0.3), 0.6)  # lean the arm far forward
    s = world.read()
    assert s.base_up_z < 0.999  # the base tipped
    assert s.fall_contact or s.base_pos[0] != pytest.approx(start, abs=1e-4)


@pytest.mark.parametrize("backend", BACKENDS)
def test_a_known_hop_moves_the_lamp_forward_on_both(backend):
    ctx = load_controller(HOP)
    ctx.sim = ctx.sim.model_copy(update={"backend": backend})
    runner = ctx.runner((0.1, 0.3, 0.5))
    try:
        rows = cases_frame(runner.run(ctx.controller.trees, (0.1, 0.3, 0.5)), ctx.fitness, ctx.layout)
    finally:
        runner.close()
    assert (rows["fall"] == 0).all()
    # it hops to every goal: on pybullet within 4 mm (the published figures), on MuJoCo within a few cm
    limit = 0.005 if backend == "pybullet" else 0.05
    assert (rows["final_distance"] < limit).all(), rows[["goal", "final_distance"]]


@pytest.mark.parametrize("seed", [0, 1])
def test_mujoco_fast_path_is_bit_for_bit_its_plain_adapters(lamp, worlds, seed):
    world = worlds["mujoco"]
    task = make_task(lamp, load_config(overrides={"task.duration": 1.0}).task, FitnessConfig())
    pset = make_pset(task.terminals)
    with stream(random.Random(seed)):
        trees = tuple(tuple(from_deap(gp.PrimitiveTree(gp.genHalfAndHalf(pset, 2, 5)))) for _ in range(3))
    code = controller_code(trees, task.terminals)
    fast, plain = build_program(world, code, task), build_program(world, code, task, plain=True)
    assert "_qpos.tolist()" in fast.source() and "_read()" in plain.source()
    for goal in (0.1, 0.45):
        a = simulate(world, fast, task.episode(goal), 1.0)
        b = simulate(world, plain, task.episode(goal), 1.0)
        assert a.tobytes() == b.tobytes(), goal


def test_mujoco_holds_props_and_sees_a_touch():
    """The limbo pole through the standing lamp's elbow, on MuJoCo: touched, and it pushes the lamp."""
    def row(height: float, plain: bool = False):
        cfg = TaskConfig(name="limbo", duration=0.6, params=dict(pole_distance=0.1, height_range=(0.2, 0.3),
                                                                  contact_links=["upper_arm", "lower_arm"]))
        task = make_task(load_character("lamp"), cfg, FitnessConfig())
        world = make_world(task.character, SimConfig(backend="mujoco"), task.props)
        try:
            program = build_program(world, callable_code(lambda *s: (0.0, 0.0, 0.0), task.terminals, 3), task,
                                    plain=plain)
            return task, simulate(world, program, task.episode((0.4, height)), task.task.case_time)
        finally:
            world.close()

    task, touched = row(0.21)
    _, clear = row(0.30)
    pole = task.layout.index["pole"]
    assert touched[pole] == 1.0 and clear[pole] == 0.0
    assert row(0.21, plain=True)[1].tobytes() == touched.tobytes()


def test_a_mujoco_world_is_the_same_bits_in_two_worlds(lamp):
    task = make_task(lamp, TaskConfig(duration=0.8), FitnessConfig())

    def hop(t, *_):
        return (30.0, -20.0, 20.0) if math.fmod(t, 0.5) < 0.25 else (-10.0, 10.0, -10.0)

    rows = []
    for _ in range(2):
        world = make_world(lamp, SimConfig(backend="mujoco"))
        rows.append(simulate(world, hop, task.episode(0.3), 0.8))
        world.close()
    assert rows[0].tobytes() == rows[1].tobytes()


# --------------------------------------------------------------------------- runs, replays and exports on MuJoCo


def test_a_mujoco_run_is_the_same_with_two_workers_and_after_a_resume(tmp_path):
    from helpers import assert_same_with_two_workers_and_after_a_resume

    one = assert_same_with_two_workers_and_after_a_resume({"sim.backend": "mujoco"}, tmp_path)
    assert '(backend "mujoco")' in (one / "best_controller.sexp").read_text()  # the file says where it evolved


def test_replaying_on_another_backend_needs_the_flag_and_warns(tmp_path):
    import subprocess
    import sys

    def replay(*extra):
        return subprocess.run([sys.executable, "-m", "luxogp", "replay", str(HOP), "--goal", "0.3", "--json", *extra],
                              capture_output=True, text=True, cwd=ROOT)

    own, other = replay(), replay("--backend", "mujoco")
    assert own.returncode == 0 and other.returncode == 0, other.stderr
    assert "warning" not in own.stderr
    assert "was evolved on pybullet; on mujoco its motion will differ" in other.stderr
    assert own.stdout != other.stdout
    bad = replay("--backend", "mujocoo")
    assert bad.returncode == 2 and "did you mean 'mujoco'" in bad.stderr


def test_a_mujoco_motion_exports_cleanly(tmp_path):
    from export_helpers import gltf_reports

    from luxogp.export.cli import export_controller

    out = export_controller(HOP, [tmp_path / "m.glb", tmp_path / "m.usda"], [0.2, 0.4], backend="mujoco")
    (report,) = gltf_reports([out[0]])
    assert report["numErrors"] == 0 and report["numWarnings"] == 0, report["messages"]
    assert report["info"]["animationCount"] == 2
    from pxr import Usd

    assert Usd.Stage.Open(str(next(p for p in out if p.suffix == ".usda"))) is not None


def test_the_sidecars_mujoco_section_is_checked_and_applied(tmp_path):
    import shutil

    from luxogp.errors import CharacterError

    folder = tmp_path / "lamp"
    shutil.copytree(ROOT / "characters" / "lamp", folder)
    sidecar = folder / "character.yaml"
    text = sidecar.read_text()
    sidecar.write_text(text + "mujoco:\n  solref: [0.01, 1.0]\n  iterations: 20\n  integrator: implicitfast\n")
    world = make_world(load_character(str(sidecar)), SimConfig(backend="mujoco"))
    try:
        assert world.model.geom_solref.tolist() == [[0.01, 1.0]] * world.model.ngeom
        assert world.model.opt.iterations == 20
    finally:
        world.close()
    sidecar.write_text(text + "mujoco:\n  solrf: [0.01, 1.0]\n")
    with pytest.raises(CharacterError, match="unknown key 'mujoco.solrf'"):
        load_character(str(sidecar))


def test_a_base_whose_centre_of_mass_is_off_its_frame_reads_alike(tmp_path):
    """The base's position is its centre of mass on both (pybullet's convention), and its up axis that of
    the URDF's inertial frame, when that frame is not the link's."""
    import shutil

    folder = tmp_path / "lamp"
    shutil.copytree(ROOT / "characters" / "lamp", folder)
    urdf = folder / "lamp.urdf"
    text = urdf.read_text()
    base_inertial = '<origin xyz="0 0 0" rpy="0 0 0"/>\n      <mass value="0.485965"/>'
    assert base_inertial in text
    urdf.write_text(text.replace(base_inertial, '<origin xyz="0.012 -0.008 0.004" rpy="0 0 0.3"/>\n'
                                                '      <mass value="0.485965"/>'))
    character = load_character(str(folder / "character.yaml"))
    states, worlds = {}, {}
    for backend in BACKENDS:
        world = worlds[backend] = make_world(character, SimConfig(backend=backend))
        world.reset()
        states[backend] = world.read()
    a, b = states["pybullet"], states["mujoco"]
    assert a.base_pos == pytest.approx(b.base_pos, abs=2e-3) and a.base_pos[0] == pytest.approx(0.012, abs=2e-3)
    assert a.base_up_z == pytest.approx(b.base_up_z, abs=1e-4)
    import mujoco

    mj = worlds["mujoco"]
    base = mj.model.body(character.root).id
    positions, velocities = [], []
    for _ in range(40):  # a push: the base moves and turns; its centre's velocity against its centre's path
        mj.step([2.0, -1.5, 1.0])
        s = mj.read()
        mujoco.mj_kinematics(mj.model, mj.data)
        positions.append(mj.data.xipos[base].tolist())
        velocities.append(s.base_vel)
        assert list(s.base_pos) == pytest.approx(positions[-1], abs=1e-12)  # MuJoCo's own centre of mass
    speed = max(abs(v) for v in velocities[-1])
    assert speed > 0.01
    for k in range(1, len(positions)):
        moved = [(p - q) / mj.dt for p, q in zip(positions[k], positions[k - 1], strict=True)]
        assert moved == pytest.approx(velocities[k], abs=0.05 * speed)
    fast = dict(mj.engine_code().names)
    assert "_com_state" in fast and "World" not in repr(fast["_com_state"])  # no reference back to the world
    task = make_task(character, TaskConfig(duration=0.5), FitnessConfig())
    code = callable_code(lambda t, *_: (30.0 if t < 0.2 else -10.0, -20.0, 20.0), task.terminals, 3)
    rows = [simulate(mj, build_program(mj, code, task, plain=plain), task.episode(0.3), 0.5) for plain in (0, 1)]
    assert rows[0].tobytes() == rows[1].tobytes()  # the fast path's centre of mass is read()'s
    for world in worlds.values():
        world.close()


# --------------------------------------------------------------------------- tools/goal_sensitivity.py


def _tool(name: str):
    """A script of tools/ as a module (tools/ is not a package)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("backend", ["pybullet", "mujoco"])
def test_goal_sensitivity_moves_a_standing_lamps_distance_by_the_goals_own_move(backend):
    """A lamp that stands still ends where it started, so moving the goal by g * eps moves its
    final distance by exactly that: the tool scales the goals it says and reads the distance."""
    from luxogp.character import resolve_character
    from luxogp.gp.tree import Const
    from luxogp.search.parallel import CaseRunner, EvalSpec

    tool = _tool("goal_sensitivity")
    config = load_config(ROOT / "configs" / "lamp_hop.yaml", overrides={"sim.backend": backend})
    goals = [0.2, 0.4]
    runner = CaseRunner(EvalSpec(str(resolve_character(config.character)), config.sim, config.task, config.fitness,
                                 tuple(goals)))
    try:
        moved = tool.moves(runner, [((Const(0.0),),) * 3], goals, 1e-6)
    finally:
        runner.close()
    np.testing.assert_allclose(moved, [g * 1e-6 for g in goals], rtol=1e-3)


def test_goal_sensitivity_reports_both_backends_and_refuses_bad_input_in_one_line(tmp_path):
    import json
    import subprocess
    import sys

    from helpers import tiny_config

    import luxogp

    run = tmp_path / "run"
    luxogp.run(tiny_config(), out=run)
    tool = [sys.executable, str(ROOT / "tools" / "goal_sensitivity.py")]
    proc = subprocess.run([*tool, str(run), "--individuals", "3", "--goals", "0.2,0.4"],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    rows = [line.split("|")[1:-1] for line in proc.stdout.splitlines() if line.startswith(("| pybullet", "| mujoco"))]
    assert [r[0].strip() for r in rows] == ["pybullet", "mujoco"]
    assert all(r[1].strip() == "6" for r in rows)  # 3 individuals x 2 goals, none failed

    doc = json.loads((run / "checkpoint.json").read_text())
    doc["population"][0][0] = "(+ px"  # a tree cut short
    broken = tmp_path / "broken"
    broken.mkdir()
    (broken / "config.yaml").write_bytes((run / "config.yaml").read_bytes())
    (broken / "checkpoint.json").write_text(json.dumps(doc))
    for args in ([str(tmp_path / "nowhere")], [str(broken)], [str(run), "--backends", "bullet"],
                 [str(run), "--goals", "0.2;0.4"]):
        proc = subprocess.run([*tool, *args], capture_output=True, text=True, timeout=120)
        assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1, (args, proc.stderr)
        assert proc.stderr.startswith("goal_sensitivity: ") and "Traceback" not in proc.stderr


# --------------------------------------------------------------------------- tools/gait.py


def test_gait_sees_a_buzz_take_off_and_a_standing_lamp_stay_down():
    import dataclasses

    from luxogp.analysis.evaluate import evaluate
    from luxogp.gp.tree import Const

    tool = _tool("gait")
    ctx = load_controller(HOP)
    buzz = tool.gait(ctx, 0.3)
    assert buzz["take_offs_per_s"] > 5 and buzz["flights"] > 10 and buzz["hops"] == 0
    assert 0.002 < buzz["highest_flight_m"] < 0.015 and buzz["high_freq"] > 0.5
    assert buzz["final_distance"] == evaluate(HOP, [0.3]).cases["final_distance"].iloc[0]  # the same case
    still = dataclasses.replace(ctx, controller=dataclasses.replace(ctx.controller, trees=((Const(0.0),),) * 3))
    stand = tool.gait(still, 0.3)
    assert stand["flights"] == 0 and stand["longest_flight_s"] == 0.0 and stand["work_j"] < 0.05
    assert abs(stand["final_distance"] - 0.3) < 0.01  # it never left its start


def test_gait_refuses_bad_input_in_one_line(tmp_path):
    import subprocess
    import sys

    bad = tmp_path / "bad.sexp"
    bad.write_text("(luxogp-controller (format 1)")
    for args in ([str(bad)], [str(HOP), "--goals", "0.3;0.4"]):
        proc = subprocess.run([sys.executable, str(ROOT / "tools" / "gait.py"), *args],
                              capture_output=True, text=True, timeout=120)
        assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
        assert proc.stderr.startswith("gait: ")
