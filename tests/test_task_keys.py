"""keyframes: an animator's key poses as a style term, ghosts in the filmstrip, a report per key."""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers import ROOT

from luxogp.analysis import evaluate
from luxogp.api import load_controller, run
from luxogp.character import load_character
from luxogp.config import FitnessConfig, SimConfig, TaskConfig, load_config
from luxogp.errors import ConfigError, LuxoError
from luxogp.export.motion import pose_links, record_motions
from luxogp.gp.io import read_controller
from luxogp.gp.sexpr import data_form, form_data, parse
from luxogp.sim import make_world, simulate
from luxogp.tasks import make_task
from luxogp.tasks.keys import LAYOUT, KeyframesTask

CONFIG = ROOT / "configs" / "lamp_keyframes.yaml"


def keys_task(keys, duration=1.0, character="lamp", **params):
    cfg = TaskConfig(name="keyframes", duration=duration, params={"keys": keys, **params})
    return make_task(load_character(character), cfg, FitnessConfig())


def hold(q_deg):
    """A controller holding every joint at ``q_deg`` degrees from neutral."""
    return lambda *sensors: q_deg


def run_case(task, controller, goal=0.2):
    world = make_world(task.character, SimConfig())
    try:
        episode = task.episode(goal)
        row = simulate(world, controller, episode, task.task.case_time)
        return row, episode
    finally:
        world.close()


def col(row, name):
    return float(row[LAYOUT.index[name]])


def test_a_pose_held_from_the_start_meets_its_key_and_another_misses_it_by_its_angle():
    task = keys_task([{"t": 0.5, "joints": {"j0": 10.0, "j1": -10.0}}])
    row, _ = run_case(task, hold((10.0, -10.0, 0.0)))
    assert col(row, "key_angle") < 2.5 and col(row, "keys") < 0.1  # the springs hold it within a few degrees
    far, _ = run_case(task, hold((-10.0, 10.0, 0.0)))
    assert col(far, "key_angle") == pytest.approx(20.0, abs=3.0)  # 20 degrees off on both keyed joints
    assert col(far, "keys") == pytest.approx(col(far, "key_angle") / 30.0, abs=1e-9)  # over angle_scale, 30 deg
    assert 0.0 <= col(far, "keys") <= 1.0


def test_height_min_height_and_position_keys_read_the_base():
    standing = 0.0125  # the lamp's base centre at rest
    task = keys_task([{"t": 0.3, "height": 0.1}, {"t": 0.6, "min_height": 0.005},
                      {"t": 0.9, "position": "goal"}], distance_scale=0.2)
    row, episode = run_case(task, hold((0.0, 0.0, 0.0)), goal=0.15)
    devs = episode.deviations(task.character)
    assert devs[0]["height_m"] == pytest.approx(0.1 - standing, abs=0.003)
    assert devs[1]["height_m"] == 0.0  # above the minimum: no deviation
    assert devs[2]["position_m"] == pytest.approx(0.15, abs=0.005)  # it stood still, 15 cm short of the X
    assert devs[2]["deviation"] == pytest.approx(0.15 / 0.2, abs=0.03)
    assert col(row, "key_position") == pytest.approx(devs[2]["position_m"])
    ahead = keys_task([{"t": 0.5, "position": [0.0, 0.1]}])  # 10 cm to the left of the start
    _, ep = run_case(ahead, hold((0.0, 0.0, 0.0)))
    assert ep.deviations(ahead.character)[0]["position_m"] == pytest.approx(0.1, abs=0.005)


def test_the_keys_are_checked_against_the_character_and_the_case():
    with pytest.raises(LuxoError, match=r"lamp has no actuated joint 'j3' \(it has j0, j1, j2\)"):
        keys_task([{"t": 0.5, "joints": {"j3": 10.0}}])
    with pytest.raises(LuxoError, match="did you mean 'j1'"):
        keys_task([{"t": 0.5, "joints": {"j11": 10.0}}])
    with pytest.raises(LuxoError, match="after the case ends"):
        keys_task([{"t": 2.0, "height": 0.1}], duration=1.0)
    for keys, message in [([{"t": 0.5}], "gives no joints"), ([{"t": 0.5, "height": 0.1}, {"t": 0.4, "height": 0.1}],
                                                               "time order"),
                          ([{"t": 0.5, "height": 0.1, "min_height": 0.1}], "both height and min_height")]:
        with pytest.raises(Exception, match=message):
            keys_task(keys)


def test_a_bad_key_in_the_config_file_is_a_one_line_config_error(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(CONFIG.read_text().replace("min_height: 0.03", "min_hieght: 0.03"))
    with pytest.raises(ConfigError, match=r"task.params.keys.1.min_hieght: unknown key"):
        load_config(bad)


def test_a_list_of_keys_survives_the_controller_file():
    value = {"keys": [{"t": 0.4, "joints": {"j0": 20.0}, "height": None}, {"t": 0.7, "joints": {}, "min_height": 0.03},
                      {"t": 1.5, "position": "goal"}, {"t": 1.6, "position": [0.1, -0.2]}], "distance_scale": 0.1}
    back = form_data(parse(data_form("params", value))[0])
    assert back == {"keys": [{"t": 0.4, "joints": {"j0": 20.0}}, {"t": 0.7, "min_height": 0.03},
                             {"t": 1.5, "position": "goal"}, {"t": 1.6, "position": [0.1, -0.2]}],
                    "distance_scale": 0.1}
    one = form_data(parse(data_form("params", {"keys": [{"t": 0.4, "height": 0.1}]}))[0])
    assert one == {"keys": [{"t": 0.4, "height": 0.1}]}  # a list of one is still a list


def test_the_forward_kinematics_gives_the_recorded_link_frames():
    ch = load_character("lamp")
    world = make_world(ch, SimConfig())
    try:
        world.reset()
        for _ in range(30):
            world.step([0.5, -0.3, 0.2])
        poses = world.link_poses()
        state = world.read()
        pos, quat = pose_links(ch, poses[0][0], poses[0][1], state.q)
        assert np.abs(pos - np.array([p for p, _ in poses])).max() < 1e-6
        dots = np.abs(np.sum(quat * np.array([q for _, q in poses]), axis=1))
        assert dots.min() > 1 - 1e-9
    finally:
        world.close()


@pytest.fixture(scope="module")
def keyed_run(tmp_path_factory):
    cfg = load_config(CONFIG, overrides={
        "gp.population": 10, "gp.generations": 2, "gp.max_simulations": None, "gp.tune_top": 0, "cases.count": 2,
        "cases.validation": 2, "workers": 1, "output.plots": False, "export.formats": ["glb"],
        "export.clips": [0.2]})
    return run(cfg, tmp_path_factory.mktemp("keys") / "run")


def test_a_keyed_run_replays_and_reports_each_key_as_its_rows_say(keyed_run):
    path = keyed_run.run_dir / "best_controller.sexp"
    assert read_controller(path).meta["task"]["params"]["keys"][2] == {"t": 1.5, "position": "goal", "weight": 1.0}
    evaluation = evaluate(path, [0.15, 0.3])
    keys = evaluation.keys
    assert len(keys) == 2 * 3 and list(keys["t"].unique()) == [0.4, 0.7, 1.5]
    for goal, row in zip([0.15, 0.3], evaluation.cases.itertuples(), strict=True):
        angle = keys[(keys["goal"] == goal) & (keys["key"] == 0)]["angle_deg"].item()
        assert angle == pytest.approx(row.key_angle)  # the report is the rows' own reading
    assert evaluation.summary["mean_key_angle_deg"] == pytest.approx(keys["angle_deg"].mean())
    assert math.isfinite(evaluation.summary["mean_key_position_m"])


def test_the_motion_carries_the_keys_as_ghosts_and_the_filmstrip_draws_them(keyed_run, tmp_path):
    from luxogp.export.formats import ExportOptions
    from luxogp.export.preview import filmstrip_bytes

    ctx = load_controller(keyed_run.run_dir / "best_controller.sexp")
    (motion,) = record_motions(ctx, [0.25])
    assert [g.t for g in motion.ghosts] == [0.4, 0.7, 1.5]
    crouch, _, landed = motion.ghosts
    ch = ctx.character
    frame = round(0.4 * motion.fps)  # the motion's pose nearest the key: same base, other joints
    assert np.abs(crouch.world_pos[0] - motion.world_pos[frame, 0]).max() < 0.05
    expected, _ = pose_links(ch, crouch.world_pos[0], crouch.world_quat[0],
                             ch.neutral + np.radians([20.0, -25.0, 25.0]))
    assert np.abs(crouch.world_pos - expected).max() < 1e-9  # the keyed joint angles
    assert math.hypot(*(landed.world_pos[0, :2] - np.array(motion.goal_point[:2]))) < 0.02  # moved onto the X
    plain = filmstrip_bytes([motion.__class__(**{**motion.__dict__, "ghosts": ()})], ExportOptions())
    ghosted = filmstrip_bytes([motion], ExportOptions())
    from io import BytesIO

    from PIL import Image

    a = np.asarray(Image.open(BytesIO(plain)).convert("RGB"), dtype=float)
    b = np.asarray(Image.open(BytesIO(ghosted)).convert("RGB"), dtype=float)
    bluer = (b[..., 2] - b[..., 0]) - (a[..., 2] - a[..., 0])
    assert (bluer > 30).sum() > 500  # the ghosts are drawn, tinted blue


def test_the_keys_task_is_registered_with_its_term():
    assert KeyframesTask.layout.terms["keys"] == 1.0 and "keys" in KeyframesTask.TERMS_HELP
