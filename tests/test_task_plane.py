"""goal_in_plane: goals at a distance and a bearing, over an annulus sector."""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers import ROOT

from luxogp.analysis import evaluate, parse_goals
from luxogp.api import replay, run
from luxogp.character import load_character
from luxogp.config import CasesConfig, FitnessConfig, TaskConfig, load_config
from luxogp.errors import ConfigError, LuxoError
from luxogp.tasks import Case, held_out_cases, make_task
from luxogp.tasks.plane import LAYOUT, GoalInPlaneTask, sector_cases, sector_point

CONFIG = ROOT / "configs" / "swivel_lamp_goal_in_plane.yaml"


def plane_task(bearing_range=(-60.0, 60.0), character="swivel_lamp"):
    cfg = TaskConfig(name="goal_in_plane", params={"bearing_range": list(bearing_range)})
    return make_task(load_character(character), cfg, FitnessConfig())


@pytest.mark.parametrize("sampling", ["poisson", "stratified"])
def test_sector_cases_cover_the_sector_sorted_and_seeded(sampling):
    rng = lambda: np.random.default_rng(3)  # noqa: E731
    cases = sector_cases(40, (0.1, 0.5), (-60.0, 60.0), rng(), sampling)
    assert cases == sector_cases(40, (0.1, 0.5), (-60.0, 60.0), rng(), sampling)
    assert cases == sorted(cases) and len(cases) == 40
    r, b = np.array(cases).T
    assert r.min() >= 0.1 and r.max() <= 0.5 and b.min() >= -60 and b.max() <= 60
    assert (b < -20).sum() >= 5 and (b > 20).sum() >= 5  # both sides trained, not only straight ahead
    assert (r > 0.4).sum() >= 5  # the far end too (area-uniform: more goals far than near)


def test_poisson_cases_keep_their_spacing_on_the_floor():
    cases = sector_cases(12, (0.1, 0.5), (-60.0, 60.0), np.random.default_rng(1), min_spacing=0.08)
    points = [sector_point(*c) for c in cases]
    gaps = [math.dist(p, q) for i, p in enumerate(points) for q in points[i + 1:]]
    assert min(gaps) >= 0.08


def test_the_goal_lies_at_its_bearing_counter_clockwise_from_the_heading():
    task = plane_task()
    ch = task.character
    x0, y0, _ = ch.start_position
    assert task.goal_point(ch, (0.3, 0.0))[:2] == pytest.approx((x0 + 0.3, y0))
    assert task.goal_point(ch, (0.3, 90.0))[:2] == pytest.approx((x0, y0 + 0.3))  # left of the heading
    ep = task.episode((0.3, -90.0))
    assert (ep.gx, ep.gy) == pytest.approx((x0, y0 - 0.3))
    assert task.case_name((0.3, -45.0)) == "goal_in_plane_0.300m_-45deg"


def test_the_cases_of_a_run_come_from_the_sector_and_validation_from_a_stream_of_its_own():
    task = plane_task((-30.0, 30.0))
    cases = CasesConfig(count=6, goal_range=(0.1, 0.4), validation=4)
    train = task.fitness_cases(cases, 5, "training")
    assert train == task.fitness_cases(cases, 5, "training") != task.fitness_cases(cases, 6, "training")
    valid = task.fitness_cases(cases, 5, "validation")
    assert len(train) == 6 and len(valid) == 4 and not set(train) & set(valid)
    assert all(-30 <= b <= 30 for _, b in train + valid)


def test_bad_params_are_one_line_config_errors(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(CONFIG.read_text().replace("bearing_range: [-60, 60]", "bearing_range: [60, -60]"))
    with pytest.raises(ConfigError, match="bearing_range must be"):
        load_config(bad)
    bad.write_text(CONFIG.read_text().replace("bearing_range: [-60, 60]", "bearing: 3"))
    with pytest.raises(ConfigError, match="task.params.bearing: unknown key"):
        load_config(bad)


def test_held_out_points_parse_as_grids_and_lists():
    assert parse_goals("0.3@45") == [(0.3, 45.0)]
    grid = parse_goals("0.1:0.5:5@-60:60:4")
    assert len(grid) == 20 and grid[0] == (0.1, -60.0) and grid[-1] == (0.5, 60.0)
    assert parse_goals("0.3@45,0.2@-10") == [(0.3, 45.0), (0.2, -10.0)]
    for bad in ["0.3@", "0.3@x", "0.3@45,0.2", "0.1:0.5@1:2:0"]:
        with pytest.raises(LuxoError):
            parse_goals(bad)


def test_a_case_of_the_wrong_shape_is_named_with_the_form_the_task_wants():
    lamp = load_character("lamp")
    plane = make_task(lamp, TaskConfig(name="goal_in_plane"), FitnessConfig())
    with pytest.raises(LuxoError, match=r"takes cases of 2 parameters \(goal@bearing\); --goals gave 1"):
        held_out_cases(plane, [0.3])
    with pytest.raises(LuxoError, match="takes cases of 1 parameter"):
        held_out_cases(make_task(lamp, TaskConfig(), FitnessConfig()), [(0.3, 45.0)])
    assert held_out_cases(plane, [(0.3, 45)]) == [Case((0.3, 45.0), ("goal", "bearing"))]
    with pytest.raises(LuxoError, match=r"--goals 0.3@200: bearing 200° is outside"):
        held_out_cases(plane, [(0.3, 200)])


def test_a_short_run_trains_on_the_sector_and_replays_its_cases(tmp_path):
    cfg = load_config(CONFIG, overrides={
        "gp.population": 10, "gp.generations": 2, "gp.max_simulations": None, "gp.tune_top": 0,
        "cases.count": 3, "cases.subset": None, "cases.validation": 2, "task.duration": 0.5, "task.rest_time": 0.0,
        "workers": 1, "output.plots": False, "export.formats": ["glb"], "export.preview": False})
    result = run(cfg, tmp_path / "run")
    best = result.best_cases
    assert list(best.columns[:2]) == ["goal", "bearing"]
    again = replay(result.run_dir / "best_controller.sexp", list(zip(best["goal"], best["bearing"], strict=True)))
    assert again["final_distance"].tolist() == best["final_distance"].tolist()  # bit for bit
    evaluation = evaluate(result.run_dir / "best_controller.sexp", parse_goals("0.2:0.4:2@-30:30:2"))
    assert evaluation.summary["goals"] == 4 and sorted(set(evaluation.cases["bearing"])) == [-30.0, 30.0]
    csv, png = evaluation.write(tmp_path / "heldout")  # a map of the goals, coloured by their final error
    assert csv.is_file() and png.stat().st_size > 1000
    assert (result.run_dir / "best_motion.glb").is_file()


def test_the_task_is_a_hop_with_the_bearing_after_the_distance():
    from luxogp.tasks.hop import HopTask

    assert issubclass(GoalInPlaneTask, HopTask)
    assert plane_task().terminals[-3:] == ("goal_met", "goal_dist", "goal_bearing")


def test_the_goal_bearing_sensor_points_from_the_base_to_the_x():
    task = plane_task()
    seen = []
    kernel = task.kernel()(*task.episode((0.3, 40.0)).case_args())
    next(kernel)
    x0, y0, z0 = task.character.start_position
    for xy in [(x0, y0), (x0 + 0.3, y0 + 0.3)]:
        sensors = kernel.send((0.0, (0.0,) * 4, (0.0,) * 4, (*xy, z0), (0.0, 0.0, 0.0), 1.0, 0.0, False, False,
                               (0.0, 0.0, 0.0, 1.0)))
        seen.append(sensors[task.terminals.index("goal_bearing")])
    gx, gy, _ = task.goal_point(task.character, (0.3, 40.0))
    assert seen[0] == pytest.approx(40.0)  # from the start: the case's own bearing
    assert seen[1] == pytest.approx(math.degrees(math.atan2(gy - y0 - 0.3, gx - x0 - 0.3)))  # from elsewhere
    assert LAYOUT.params == ("goal", "bearing") and LAYOUT.columns[2:] == make_task(
        load_character("lamp"), TaskConfig(), FitnessConfig()).layout.columns[1:]


def test_every_case_parameter_is_in_the_exports_metadata(tmp_path):
    import json

    from pxr import Usd

    from luxogp.export.formats import export
    from luxogp.export.motion import record_motions

    ctx = load_controller_for_plane()
    motions = record_motions(ctx, [(0.3, 45.0)])
    (usda,) = export(motions, tmp_path / "p.usda")
    stage = Usd.Stage.Open(str(usda))  # kept: a prim outlives no stage
    assert stage.GetDefaultPrim().GetCustomDataByKey("luxogp:case") == {"goal": 0.3, "bearing": 45.0}
    (gltf,) = export(motions, tmp_path / "p.gltf")
    doc = json.loads(gltf.read_text())
    assert doc["animations"][0]["extras"]["case"] == {"goal": 0.3, "bearing": 45.0}


def load_controller_for_plane():
    from luxogp.api import load_controller

    return load_controller(ROOT / "docs" / "results" / "plane_seed1.sexp")


# --------------------------------------------------------------------------- the heading sensor


def heading_task(backend="pybullet"):
    from luxogp.config import SimConfig

    cfg = TaskConfig(name="goal_in_plane", duration=1.0, params={"heading_sensor": True})
    return make_task(load_character("swivel_lamp"), cfg, FitnessConfig()), SimConfig(backend=backend)


def turning_trees(terminals):
    from luxogp.gp.io import parse_tree
    from luxogp.gp.sexpr import parse

    texts = ("(* 80 (sin (* 9 t)))", "(ifltz (sin (* 7 t)) -20 30)", "(ifltz (sin (* 7 t)) 40 -30)", "heading")
    return tuple(tuple(parse_tree(parse(t)[0], set(terminals))) for t in texts)


def test_the_heading_sensor_is_asked_for_and_old_terminals_stay():
    assert "heading" not in plane_task().terminals  # controllers written without it still load
    task, _ = heading_task()
    assert task.terminals[-2:] == ("goal_bearing", "heading")
    with pytest.raises(ConfigError, match="task.params.heading_sensor: task 'hop' does not read it|unknown key"):
        load_config(overrides={"task.params.heading_sensor": True})


@pytest.mark.parametrize("backend", ["pybullet", "mujoco"])
def test_heading_is_the_yaw_of_the_base_and_the_fast_path_is_the_plain_one(backend):
    from luxogp.gp.controller import compile_trees, controller_code
    from luxogp.sim import make_world, simulate
    from luxogp.sim.program import build_program
    from luxogp.sim.spring import make_spring

    task, sim = heading_task(backend)
    world = make_world(task.character, sim)
    try:
        trees = turning_trees(task.terminals)
        code = controller_code(trees, task.terminals)
        fast, plain = build_program(world, code, task), build_program(world, code, task, plain=True)
        a = simulate(world, fast, task.episode((0.3, 40.0)), 1.0)
        b = simulate(world, plain, task.episode((0.3, 40.0)), 1.0)
        assert a.tobytes() == b.tobytes()
        # one step at a time: the sensor against the base's yaw from its orientation, worked out apart
        ep, spring, fn = task.episode((0.3, 40.0)), make_spring(world.character), compile_trees(trees, task.terminals)
        world.reset()
        seen = []
        for k in range(240):
            s = world.read()
            (px, py, pz, pw), = [world.link_poses()[0][1]]  # the base link's (x, y, z, w), another query
            assert np.allclose(s.base_orientation, (px, py, pz, pw), atol=1e-9)
            if not ep.observe(s, k * world.dt):
                break
            x, y, z, w = s.base_orientation
            rot_x = np.array([1 - 2 * (y * y + z * z), 2 * (x * y + w * z)])  # the base's x axis, seen from above
            yaw = math.degrees(math.atan2(rot_x[1], rot_x[0]))
            assert ep.sensors[-1] == pytest.approx(yaw, abs=1e-9)
            seen.append(yaw)
            world.step(spring(fn(*ep.sensors), s.q, s.dq))
        assert abs(seen[0]) < 0.05 and max(map(abs, seen)) > 1.0  # starts at the start heading (settled), then turns
    finally:
        world.close()
