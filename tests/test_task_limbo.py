"""limbo: a pole across the path that collides, a penalty for touching it, and the pole in every export."""

from __future__ import annotations

import math

import numpy as np
import pytest
from export_helpers import gltf_reports, load_gltf, usd_errors
from helpers import ROOT

from luxogp.api import ControllerContext, replay, run
from luxogp.character import load_character, resolve_character
from luxogp.config import FitnessConfig, SimConfig, TaskConfig, load_config
from luxogp.errors import ConfigError, LuxoError
from luxogp.export.formats import ExportOptions, export
from luxogp.export.motion import record_motions
from luxogp.export.transforms import quat_rotate
from luxogp.gp.controller import Controller
from luxogp.gp.tree import Const
from luxogp.sim import make_world, simulate
from luxogp.sim.program import build_program, callable_code
from luxogp.tasks import make_task
from luxogp.tasks.limbo import LAYOUT, POLE, box_cases

CONFIG = ROOT / "configs" / "lamp_limbo.yaml"


def limbo_task(**params):
    cfg = TaskConfig(name="limbo", duration=0.6, params=params)
    return make_task(load_character("lamp"), cfg, FitnessConfig())


def stand(*sensors):
    return (0.0, 0.0, 0.0)


def case_row(task, case, plain=False):
    world = make_world(task.character, SimConfig(), task.props)
    try:
        program = build_program(world, callable_code(stand, task.terminals, 3), task, plain=plain)
        return simulate(world, program, task.episode(case), task.task.case_time)
    finally:
        world.close()


def col(row, name):
    return float(row[LAYOUT.index[name]])


def test_box_cases_spread_over_distance_and_height_seeded_and_sorted():
    cases = box_cases(30, (0.35, 0.55), (0.24, 0.32), np.random.default_rng(2))
    assert cases == box_cases(30, (0.35, 0.55), (0.24, 0.32), np.random.default_rng(2)) == sorted(cases)
    g, h = np.array(cases).T
    assert g.min() >= 0.35 and g.max() <= 0.55 and h.min() >= 0.24 and h.max() <= 0.32
    assert (h < 0.26).sum() >= 3 and (h > 0.30).sum() >= 3  # low and high poles both trained


def test_the_pole_lies_across_the_heading_at_its_height_and_distance():
    task = limbo_task(pole_distance=0.2)
    (x, y, z), quat = task.pole_pose(0.27)
    x0, y0, _ = task.character.start_position
    assert (x, y, z) == pytest.approx((x0 + 0.2, y0, 0.27))
    axis = quat_rotate(np.array(quat), np.array([0.0, 0.0, 1.0]))  # the cylinder's own axis
    assert abs(axis[1]) == pytest.approx(1.0) and abs(axis[0]) < 1e-12  # across the path, level


def test_touching_the_pole_with_a_contact_link_is_the_penalty_and_the_pole_collides():
    # The standing lamp's elbow (upper_arm's frame) is 10 cm ahead and 21 cm up: a pole there touches it.
    through_elbow = dict(pole_distance=0.1, height_range=(0.2, 0.3), contact_links=["upper_arm", "lower_arm"])
    touched = case_row(limbo_task(**through_elbow), (0.4, 0.21))
    assert col(touched, "pole") == 1.0 and col(touched, "pole_height") == 0.21 and col(touched, "pole_distance") == 0.1
    head_only = case_row(limbo_task(**{**through_elbow, "contact_links": ["head"]}), (0.4, 0.21))
    assert col(head_only, "pole") == 0.0  # the same contact, but only the head's counts
    clear = case_row(limbo_task(**through_elbow), (0.4, 0.30))  # high above the lamp
    assert col(clear, "pole") == 0.0
    assert col(touched, "final_distance") != col(clear, "final_distance")  # the pole pushed the lamp: it collides


def test_the_plain_adapters_see_the_same_touch_as_the_fast_path():
    task = limbo_task(pole_distance=0.1, height_range=(0.2, 0.3), contact_links=["upper_arm"])
    fast, plain = case_row(task, (0.4, 0.21)), case_row(task, (0.4, 0.21), plain=True)
    assert fast.tobytes() == plain.tobytes()


def test_bad_limbo_settings_are_one_line_errors(tmp_path):
    with pytest.raises(LuxoError, match=r"lamp has no link 'hed' .*did you mean 'head'"):
        limbo_task(contact_links=["hed"])
    bad = tmp_path / "bad.yaml"
    bad.write_text(CONFIG.read_text().replace("height_range: [0.24, 0.32]", "height_range: [0.32, 0.24]"))
    with pytest.raises(ConfigError, match="height_range must be"):
        load_config(bad)
    task = limbo_task(pole_distance=0.4)
    with pytest.raises(LuxoError, match="every goal must lie beyond the pole"):
        task.fitness_cases(load_config(CONFIG).cases, 1, "training")


def test_a_backend_that_cannot_hold_props_says_so(monkeypatch):
    from luxogp import registry
    from luxogp.sim import World

    class NoProps(World):  # takes_props is False by default
        def __init__(self, character, sim):
            raise AssertionError("not reached")

    monkeypatch.setattr(registry.backends, "get", lambda name: NoProps)
    task = limbo_task()
    with pytest.raises(LuxoError, match="cannot hold props"):
        make_world(task.character, SimConfig(), task.props)


@pytest.fixture(scope="module")
def limbo_motions():
    sidecar = resolve_character("lamp")
    ch = load_character(sidecar)
    cfg = load_config(CONFIG)
    task = TaskConfig(name="limbo", duration=0.5, params=dict(cfg.task.params))
    terminals = make_task(ch, task, cfg.fitness).terminals
    ctl = Controller(ch.actuated, terminals, tuple((Const(0.0),) for _ in ch.actuated), {})  # stand still
    return record_motions(ControllerContext(ctl, ch, sidecar, cfg.sim, task, cfg.fitness), [(0.4, 0.25), (0.5, 0.3)])


def test_the_motion_carries_the_pole_where_its_case_put_it(limbo_motions):
    first, second = limbo_motions
    assert [p.prop.name for p in first.props] == [POLE]
    assert first.props[0].position[2] == pytest.approx(0.25) and second.props[0].position[2] == pytest.approx(0.3)
    assert first.name == "limbo_0.400m_pole25cm"


def test_the_pole_is_its_own_prim_and_node_and_the_files_validate(limbo_motions, tmp_path):
    from pxr import Usd, UsdGeom

    usds = export(limbo_motions, tmp_path / "limbo.usda", ExportOptions())
    stage = Usd.Stage.Open(str(usds[0]))
    assert usd_errors(stage) == []
    pole = stage.GetPrimAtPath(f"/Environment/{POLE}")
    assert pole.IsValid()
    world = UsdGeom.Xformable(pole).ComputeLocalToWorldTransform(0).ExtractTranslation()
    assert tuple(world) == pytest.approx(limbo_motions[0].props[0].position)
    shape = UsdGeom.Mesh(pole)  # the pole itself, a mesh named for what it is
    points = np.array(shape.GetPointsAttr().Get())
    assert np.hypot(points[:, 0], points[:, 1]).max() == pytest.approx(0.01, abs=1e-6)

    (glb,) = export(limbo_motions, tmp_path / "limbo.glb", ExportOptions())
    (report,) = gltf_reports([glb])
    assert report["numErrors"] == 0 and report["numWarnings"] == 0, report["messages"][:3]
    doc, _ = load_gltf(glb)
    node = next(i for i, n in enumerate(doc["nodes"]) if n["name"] == POLE)
    assert node in doc["scenes"][0]["nodes"]
    for animation in doc["animations"]:  # every clip places the pole at its own height
        assert {c["target"]["path"] for c in animation["channels"] if c["target"]["node"] == node} == {
            "translation", "rotation"}


def test_the_filmstrip_draws_the_pole(limbo_motions):
    from io import BytesIO

    from PIL import Image

    from luxogp.export.preview import filmstrip_bytes

    with_pole = np.asarray(Image.open(BytesIO(filmstrip_bytes(limbo_motions[:1], ExportOptions()))).convert("RGB"))
    bare = limbo_motions[0].__class__(**{**limbo_motions[0].__dict__, "props": ()})
    without = np.asarray(Image.open(BytesIO(filmstrip_bytes([bare], ExportOptions()))).convert("RGB"))
    orange = lambda a: (a[..., 0].astype(int) - a[..., 2].astype(int) > 80) & (a[..., 1] > 80)  # noqa: E731
    assert orange(with_pole).sum() > orange(without).sum() + 30


def test_a_short_limbo_run_lists_the_pole_per_case_and_replays(tmp_path):
    cfg = load_config(CONFIG, overrides={
        "gp.population": 10, "gp.generations": 2, "gp.max_simulations": None, "gp.tune_top": 0, "cases.count": 3,
        "cases.subset": None, "cases.validation": 2, "task.duration": 0.5, "task.rest_time": 0.0, "workers": 1,
        "output.plots": False, "export.formats": ["usda"], "export.preview": False})
    result = run(cfg, tmp_path / "run")
    best = result.best_cases
    assert list(best.columns[:2]) == ["goal", "pole_height"] and {"pole_distance", "pole"} <= set(best.columns)
    again = replay(result.run_dir / "best_controller.sexp", list(zip(best["goal"], best["pole_height"], strict=True)))
    assert again["final_distance"].tolist() == best["final_distance"].tolist()
    assert again["pole"].tolist() == best["pole"].tolist()
    from luxogp.analysis import evaluate

    evaluation = evaluate(result.run_dir / "best_controller.sexp", [(0.4, 0.25), (0.45, 0.3)])
    assert evaluation.summary["pole_count"] == int(evaluation.cases["pole"].sum())
    assert math.isfinite(float(best["fitness"].mean()))


def test_the_pole_term_counts_every_link_by_default_at_the_cliff():
    """Just below the poles it trained on (24-32 cm), limbo_from_hop_seed1's arms hit the pole and the lamp stops
    short of the X: the pole term saw it only if the head touched (touched 0 of the cases before)."""
    import dataclasses

    from luxogp.tasks.limbo import ALL_LINKS, LimboParams

    assert LimboParams().contact_links == [ALL_LINKS]
    recorded = load_controller_ctx("limbo_from_hop_seed1.sexp")
    assert recorded.task.params["contact_links"] == ["head"]  # what it was evolved with: kept when it is replayed
    params = {k: v for k, v in recorded.task.params.items() if k != "contact_links"}  # the default
    every = dataclasses.replace(recorded, task=recorded.task.model_copy(
        update={"params": LimboParams(**params).model_dump()}))
    assert every.task.params["contact_links"] == [ALL_LINKS]
    cases = [(0.45, 0.215), (0.45, 0.22), (0.45, 0.24)]
    head, all_links = replay(recorded, cases), replay(every, cases)
    below, above = slice(0, 2), 2
    assert (all_links["final_distance"][below] > 0.13).all()  # the arms hit the pole: far short of the X
    assert (head["pole"][below] == 0).all()  # the head alone never touched it
    assert (all_links["pole"][below] == 1).all()  # every link: the touch is counted
    assert all_links["pole"][above] == 0 and all_links["final_distance"][above] < 0.015  # a trained pole: clear
    assert head["final_distance"].tolist() == all_links["final_distance"].tolist()  # the same motion, counted right


def load_controller_ctx(name: str) -> ControllerContext:
    from luxogp.api import load_controller

    return load_controller(ROOT / "docs" / "results" / name)


def test_evaluate_also_counts_any_link_for_a_controller_evolved_with_the_head_alone(tmp_path, capsys):
    import dataclasses

    from luxogp.analysis import evaluate
    from luxogp.cli import main

    ctx = load_controller_ctx("limbo_from_hop_seed1.sexp")
    cases = [(0.45, 0.215), (0.45, 0.22), (0.45, 0.24)]
    summary = evaluate(ctx, cases).summary
    assert summary["pole_count"] == 0 and summary["pole_audit_count"] == 2  # the arms, under the lowest two
    every = dataclasses.replace(ctx, task=ctx.task.model_copy(
        update={"params": {**ctx.task.params, "contact_links": ["all"]}}))
    counted = evaluate(every, cases).summary
    assert counted["pole_count"] == 2 and "pole_audit_count" not in counted  # its own term counts them already
    path = ROOT / "docs" / "results" / "limbo_from_hop_seed1.sexp"
    assert main(["evaluate", str(path), "--goals", "0.45@0.215:0.22:2", "--out", str(tmp_path / "ev")]) == 0
    out = capsys.readouterr().out
    assert "touched the pole on 0/2" in out and "touched the pole with any link on 2/2" in out
