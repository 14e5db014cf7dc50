"""The hand-made hop that the hop recipe and the quick demo start from (tools/clock_hop.py)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import luxogp
from luxogp.analysis.evaluate import evaluate, parse_goals
from luxogp.analysis.gait import hopping_goals
from luxogp.api import load_controller
from luxogp.gp.io import read_controller
from luxogp.gp.tree import Const

ROOT = Path(__file__).resolve().parent.parent
CLOCK = ROOT / "docs" / "results" / "clock_hop_lamp.sexp"


def test_the_clock_hop_is_robust_and_hops_on_the_held_out_goals():
    # On its own, before any evolution, judged as every published controller is (20 held-out goals).
    ev = evaluate(load_controller(CLOCK), parse_goals("0.05:0.60:20"))
    assert ev.summary["robust"] and ev.summary["hops"], ev.summary
    assert ev.summary["falls"] == 0
    far = ev.cases[ev.cases["goal"] >= 0.15]
    assert hopping_goals(far).all() and (far["hops"] >= 2).all() and (far["highest_flight_m"] >= 0.03).all()


def test_the_clock_hop_is_a_square_wave_per_joint_gated_by_the_goal_distance():
    ctl = read_controller(CLOCK)
    assert ctl.meta["origin"]["run"] == "tools/clock_hop.py"
    names = {tok.name for tree in ctl.trees for tok in tree if not isinstance(tok, Const)}
    assert names == {"ifltz", "sin", "+", "-", "*", "goal_dist", "t"}  # a clock and the gate, no other sensor
    assert all(tree[0].name == "ifltz" and tree[2].name == "goal_dist" for tree in ctl.trees)


def test_clock_hop_writes_the_same_file_for_the_same_seed(tmp_path):
    # A seeded search: the same arguments write the same bytes (one generation a stage keeps it short).
    outs = []
    for name in ("a.sexp", "b.sexp"):
        out = tmp_path / name
        proc = subprocess.run([sys.executable, str(ROOT / "tools" / "clock_hop.py"), "--out", str(out),
                               "--generations", "1", "1", "--seed", "3"], capture_output=True, text=True,
                              cwd=ROOT, timeout=300)
        assert proc.returncode == 0, proc.stderr
        assert "stage 2: forward, in hops" in proc.stdout and f"wrote {out}" in proc.stdout
        outs.append(out.read_text())
    assert outs[0] == outs[1]
    written = read_controller(tmp_path / "a.sexp")
    assert all(tree[0].name == "ifltz" for tree in written.trees)  # every joint gated by the goal distance


def test_clock_hop_makes_a_clock_for_any_character(tmp_path):
    from luxogp.character import load_character

    out = tmp_path / "stool.sexp"
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "clock_hop.py"), "--out", str(out), "--character",
                           "stool", "--generations", "1", "1"], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr
    ctx = load_controller(out)  # it loads: its joints and terminals are the stool's
    stool = load_character("stool")
    assert ctx.controller.joints == stool.actuated and ctx.character.name == "stool"
    assert len(ctx.controller.trees) == stool.n_joints and (out.parent / "stool_cases.csv").is_file()


@pytest.mark.parametrize(("config", "start"), [("lamp_hop_quick.yaml", "clock_hop_lamp.sexp"),
                                               ("lamp_hop_flight.yaml", "clock_hop_lamp.sexp"),
                                               ("lamp_hop_aimed.yaml", "clock_hop_lamp_aimed.sexp")])
def test_the_demo_and_the_hop_recipes_start_from_a_clock_hop(config, start):
    cfg = luxogp.load_config(ROOT / "configs" / config)
    assert cfg.task.name == "hop_flight" and "sin" in cfg.gp.functions
    assert [Path(p).name for p in cfg.gp.start_from] == [start]
    assert cfg.sim.backend == "mujoco"


def test_the_aimed_recipe_is_the_aimed_arm_of_its_screening():
    # configs/lamp_hop_aimed.yaml and the sweeps' aimed arm (lamp_hop_flight.yaml with the aimed start) are one
    # config but for its name, which changes no bit of a run
    import yaml

    recipe = luxogp.load_config(ROOT / "configs" / "lamp_hop_aimed.yaml").to_dict()
    for name in ("hop_recipe_aimed.yaml", "hop_aimed.yaml"):
        sweep = yaml.safe_load((ROOT / "configs" / "sweeps" / name).read_text())
        assert sweep["base"] == "../lamp_hop_flight.yaml"
        (arm,) = [v["set"] for v in sweep["values"] if v["label"] == "aimed"]
        assert arm == {"gp.start_from": ["../docs/results/clock_hop_lamp_aimed.sexp"]}
    flight = luxogp.load_config(ROOT / "configs" / "lamp_hop_flight.yaml",
                                overrides={"gp.start_from": ["../docs/results/clock_hop_lamp_aimed.sexp"]}).to_dict()
    recipe.pop("name"), flight.pop("name")
    assert recipe == flight


def test_hop_table_counts_the_runs_that_are_robust_and_hop(tmp_path):
    import pandas as pd

    base = {"goals": 20, "hit_tolerance_m": 0.015, "median_final_error_m": 0.01, "max_final_error_m": 0.03,
            "hits": 5, "mean_take_offs_per_s": 2.5, "mean_hops": 4.0, "mean_hop_share": 0.9, "mean_high_freq": 0.5,
            "mean_work_j": 30.0, "hop_goals": 16}
    rows = [{"value": "start", "seed": 1, "mean_final_error_m": 0.012, "within_tolerance_at_end": 14, "falls": 1,
             "hopping_goals": 16},  # robust and hops
            {"value": "start", "seed": 2, "mean_final_error_m": 0.019, "within_tolerance_at_end": 9, "falls": 0,
             "hopping_goals": 16},  # hops, 9 of 20 within 1.5 cm: not robust
            {"value": "start", "seed": 3, "mean_final_error_m": 0.006, "within_tolerance_at_end": 19, "falls": 0,
             "hopping_goals": 15}]  # robust, one goal that does not hop
    sweep = tmp_path / "sweep"
    sweep.mkdir()
    pd.DataFrame([{**base, **r} for r in rows]).to_csv(sweep / "heldout.csv", index=False)
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "hop_table.py"), str(sweep), "--runs"],
                          capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "| sweep | start | 3 | 2 of 3 (21–94 %) | 2 of 3 (21–94 %) | **1 of 3 (6–79 %)** | – |" in proc.stdout
    assert "| start | 2 | 1.90 | 9/20 | 0 | no | 16/16 | yes |" in proc.stdout


AIMED = ROOT / "docs" / "results" / "clock_hop_lamp_aimed.sexp"


def clock_tool():
    import importlib.util

    spec = importlib.util.spec_from_file_location("clock_hop", ROOT / "tools" / "clock_hop.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_aimed_hop_is_the_clock_with_its_swing_shrinking_near_the_x():
    from luxogp.gp.io import tree_line

    tool, clock, aimed = clock_tool(), read_controller(CLOCK), read_controller(AIMED)
    origin = aimed.meta["origin"]
    assert origin["seed"] == clock.meta["origin"]["seed"] and {"s0", "reach", "stop"} <= set(origin)
    # the same clock (w, swings, centres, phases) as the published one, read back from its trees
    lines = [tree_line(t) for t in clock.trees]
    w = float(lines[0].split("(* ")[1].split()[0])
    x = [w]
    for j, line in enumerate(lines):
        lo, hi = (float(v) for v in line.rstrip(")").split()[-2:])
        phase = float(line.split("(sin (+ ")[1].split()[0])
        x += [(hi - lo) / 2, (lo + hi) / 2] + ([phase] if j else [])
    trees = tool.aimed_trees(__import__("numpy").array(x), origin["s0"], origin["reach"], origin["stop"])
    assert [tree_line(t) for t in aimed.trees] == [tree_line(t) for t in tool.Template("lamp").controller(trees).trees]


def test_the_aimed_hop_is_robust_and_hops_on_the_held_out_goals():
    ev = evaluate(load_controller(AIMED), parse_goals("0.05:0.60:20"))
    assert ev.summary["robust"] and ev.summary["hops"], ev.summary
    assert ev.summary["within_tolerance_at_end"] >= 13


def test_the_aim_is_chosen_by_its_neighbourhood_the_same_each_time(monkeypatch):
    import numpy as np

    tool = clock_tool()
    assert tool.aim_goals(*tool.RANGE)[::19] == (0.0625, 0.5875) and tool.case_goals(0.6) == (0.15, 0.3, 0.45, 0.6)
    assert tool.aim_grid(0.3)["reach"] == (15.0, 20.0, 25.0, 30.0)  # a range half the lamp's: half its reach
    monkeypatch.setattr(tool, "AIM_GRID", {"s0": (0.7, 0.75), "reach": (30.0,), "stop": (1.0, 1.2)})
    monkeypatch.setattr(tool, "aim_goals", lambda near, far: (0.1, 0.3))
    x = np.array([6.085, 20.35, 18.05, 0.0, -34.402, 0.54, 56.88, 8.77, 0.337])  # the published clock
    template = tool.Template("lamp")
    first = tool.aim(x, template, None)
    assert first == tool.aim(x, template, None) and first in {(a, 30.0, c) for a in (0.7, 0.75) for c in (1.0, 1.2)}


SWIVEL = ROOT / "docs" / "results" / "clock_hop_swivel_aimed.sexp"
PLANE_TEMPLATE = ROOT / "docs" / "results" / "plane_flight_seed1.sexp"


def test_the_swivel_clock_turns_on_the_bearing_and_hops_at_every_bearing():
    # The start of configs/swivel_lamp_goal_in_plane_aimed.yaml: the yaw joint held on the goal's bearing, the
    # pitch joints on one clock; on the plane's held-out grid it hops on every goal of 15 cm or more.
    from luxogp.gp.io import tree_line

    ctl = read_controller(SWIVEL)
    assert ctl.joints[0] == "swivel" and tree_line(ctl.trees[0]) == "goal_bearing"
    assert ctl.meta["origin"]["fixed"] == "swivel=goal_bearing" and ctl.meta["origin"]["bearings"] == "-45 0 45"
    ev = evaluate(load_controller(SWIVEL), parse_goals("0.10:0.50:5@-60:60:4"))
    assert ev.summary["hops"], ev.summary
    assert ev.summary["falls"] <= 2 and ev.summary["mean_final_error_m"] < 0.10


def test_clock_hop_holds_a_fixed_joint_and_tries_every_bearing(tmp_path):
    out = tmp_path / "swivel.sexp"
    cmd = [sys.executable, str(ROOT / "tools" / "clock_hop.py"), "--out", str(out), "--character", "swivel_lamp",
           "--template", str(PLANE_TEMPLATE), "--fixed", "swivel=goal_bearing", "--bearings", "-30", "30",
           "--generations", "1", "1"]
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr
    ctx = load_controller(out)
    assert ctx.controller.joints == ("swivel", "j0", "j1", "j2") and ctx.task.name == "goal_in_plane"
    cases = __import__("pandas").read_csv(tmp_path / "swivel_cases.csv")
    assert sorted(set(cases["bearing"])) == [-30.0, 30.0] and len(cases) == 8  # four goals at both bearings

    bad = subprocess.run([*cmd[:-6], "--fixed", "yaw=goal_bearing", "--generations", "1", "1"],
                         capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert bad.returncode != 0 and "--fixed: yaw not among swivel_lamp's joints" in bad.stderr
    assert "Traceback" not in bad.stderr


KEY_START = ROOT / "docs" / "results" / "key_start_crouch.sexp"
CROUCH = ROOT / "configs" / "lamp_keyframes_crouch.yaml"


def test_the_key_start_is_the_published_tool_output_and_meets_the_keys_in_hops(tmp_path):
    # tools/key_start.py writes the published start bit for bit; on its own it meets the key-pose target
    # (<= 10 degrees at the keys, ending within 3 cm) and hops
    out = tmp_path / "key_start_crouch.sexp"
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "key_start.py"), "--config", str(CROUCH),
                           "--start", "docs/results/hop_aimed_seed3.sexp", "--out", str(out)],
                          capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert out.read_text() == KEY_START.read_text()
    ev = evaluate(load_controller(KEY_START), parse_goals("0.10:0.40:20"))
    assert ev.summary["robust"] and ev.summary["hops"], ev.summary
    assert ev.summary["max_final_error_m"] <= 0.03 and ev.keys["angle_deg"].dropna().mean() <= 10.0


def test_key_start_refuses_a_config_without_a_joint_key_in_one_line(tmp_path):
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "key_start.py"), "--config",
                           str(ROOT / "configs" / "lamp_hop_aimed.yaml"), "--start", str(KEY_START),
                           "--out", str(tmp_path / "x.sexp")], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 2 and "gives no joint key" in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "x.sexp").exists()


def test_the_heading_clock_is_the_swivel_clock_read_back_and_steered_by_the_heading():
    # clock_hop.py --clock reads a published clock back from its trees (no search); the heading clock is the
    # swivel clock's rhythm with its yaw on the goal's bearing relative to where the base faces
    from luxogp.gp.io import tree_line

    tool = clock_tool()
    heading = read_controller(ROOT / "docs" / "results" / "clock_hop_swivel_heading.sexp")
    origin = heading.meta["origin"]
    assert origin["clock"] == "docs/results/clock_hop_swivel_aimed.sexp"
    assert tree_line(heading.trees[0]) == "(- goal_bearing heading)" and heading.terminals[-1] == "heading"
    x = tool.clock_of(SWIVEL, ["j0", "j1", "j2"])
    assert x[0] == 7.055 and len(x) == 9
    template = tool.Template("swivel_lamp", ROOT / "configs" / "swivel_lamp_goal_in_plane_heading.yaml",
                             {"swivel": "(- goal_bearing heading)"})
    trees = tool.aimed_trees(x, origin["s0"], origin["reach"], origin["stop"])
    assert [tree_line(t) for t in template.controller(trees).trees] == [tree_line(t) for t in heading.trees]
    with pytest.raises(SystemExit, match="is not one of this tool's clocks"):
        tool.clock_of(ROOT / "docs" / "results" / "plane_seed1.sexp", ["j0", "j1", "j2"])


def test_a_clock_for_a_character_runs_at_its_springs_step():
    # the stool's springs are stable at 1/480 s only (its sidecar's max_dt): a clock searched at 1/240 s tipped
    # it over on every seed, and the controller it wrote would now be refused
    tool = clock_tool()
    assert tool.Template("stool").meta["sim"]["dt"] == pytest.approx(1 / 480)
    assert tool.Template("lamp").meta["sim"]["dt"] == pytest.approx(1 / 240)


@pytest.mark.parametrize(("name", "goals"), [("gait_hopper", "0.10:0.40:20"), ("gait_stool", "0.05:0.25:20"),
                                             ("gait_inchworm", "0.04:0.16:20"), ("gait_solo", "0.10:0.50:20")])
def test_each_characters_own_gait_is_robust_and_hops(name, goals):
    # tools/gait_search.py's gaits, judged as every published controller is: the starts of their hop recipes
    ctx = load_controller(ROOT / "docs" / "results" / f"{name}.sexp")
    assert ctx.controller.meta["origin"]["run"].startswith("tools/gait_search.py")
    ev = evaluate(ctx, parse_goals(goals))
    assert ev.summary["robust"] and ev.summary["hops"] and ev.summary["falls"] == 0, ev.summary


def gait_tool():
    import importlib.util

    sys.path.insert(0, str(ROOT / "tools"))
    spec = importlib.util.spec_from_file_location("gait_search", ROOT / "tools" / "gait_search.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_gait_search_grades_a_fall_by_how_long_it_stood_and_counts_only_real_hops():
    import numpy as np

    tool = gait_tool()
    dt, n = 0.01, 300
    a = np.zeros((n, 6))
    a[:, 0] = np.linspace(0.0, 0.3, n)  # 30 cm forward
    a[100:120, 5] = 0.02  # a flight of 0.2 s, 2 cm up: a hop
    a[200:203, 5] = 0.02  # 0.03 s: a take-off, not a hop
    take_offs, hops, travel = tool.flights({"a": a, "dt": dt, "fall_step": None})
    assert (take_offs, hops) == (2, 1) and travel == pytest.approx(a[120, 0] - a[99, 0])
    # the signed stop holds every joint once within STOP cm of the X or past it; the distance gate only near it
    signed, gated = (tool.aimed(["(ifltz (sin (* 6.0 t))) -10.0 10.0)"], 0.5, 20.0, 1.5, signed=s)[0]
                     for s in (True, False))
    assert signed.startswith("(ifltz (+ px 1.5) ") and signed.endswith(" 0)")
    assert gated.startswith("(ifltz (- goal_dist 1.5) 0 ")


def test_the_gait_search_writes_the_same_clocks_for_the_same_seed(tmp_path):
    outs = []
    for name in ("a.json", "b.json"):
        proc = subprocess.run([sys.executable, str(ROOT / "tools" / "gait_search.py"), "search", "--character",
                               "hopper", "--goal", "0.2", "--box", "0.4", "--hops", "--generations", "1",
                               "--seeds", "2", "--out", str(tmp_path / name)], capture_output=True, text=True,
                              cwd=ROOT, timeout=300)
        assert proc.returncode == 0, proc.stderr
        outs.append((tmp_path / name).read_text())
    assert outs[0] == outs[1]


def test_the_biped_family_balances_both_legs_on_the_base_tilt_and_holds_the_rest():
    import numpy as np

    tool = gait_tool()
    lab = tool.Lab("g1", template=ROOT / "configs" / "g1_hop_balance.yaml", family="biped")
    low, high = lab.bounds(1.0, (5.0, 14.0))
    assert len(low) == len(high) == 13 and (low < high).all() and (low[0], high[0]) == (5.0, 14.0)
    trees = dict(zip(lab.template.clocked, lab.trees((low + high) / 2), strict=True))
    assert trees["left_knee_joint"] == trees["right_knee_joint"] and "pitch" in trees["left_ankle_pitch_joint"]
    assert "roll" in trees["right_hip_roll_joint"] and trees["left_shoulder_pitch_joint"] == "0"
    assert lab.context(lab.trees(low)).controller.terminals[-2:] == ("pitch", "roll")
    # it needs the attitude terminals, and the legs it names; one line each, no traceback
    for argv, message in ((["--character", "g1"], "attitude terminals"),
                          (["--character", "stool", "--template", "configs/g1_hop_balance.yaml"], "no joint")):
        proc = subprocess.run([sys.executable, str(ROOT / "tools" / "gait_search.py"), "search", *argv,
                               "--family", "biped", "--goal", "0.2", "--out", "unused.json"],
                              capture_output=True, text=True, cwd=ROOT, timeout=300)
        assert proc.returncode != 0 and message in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
    np.testing.assert_array_equal(low, lab.bounds(0.5, (5.0, 14.0))[0])  # the biped's box is its own


def test_the_latch_holds_every_joint_once_the_goal_was_met():
    import numpy as np

    tool = gait_tool()
    x = np.array([12.258369, 2.785382, -18.726468, 25.007408, 15.769904, 3.19303])  # the stool's published clock
    free, latched = tool.Lab("stool", [0, 0, 1, 1]), tool.Lab("stool", [0, 0, 1, 1], latch=True)
    for plain, held in zip(free.aimed(x, 1.0, 12.5, 2.5), latched.aimed(x, 1.0, 12.5, 2.5), strict=True):
        assert held == f"(ifltz (- goal_met 0.5) {plain} 0)"
    assert latched.context(latched.aimed(x, 1.0, 12.5, 2.5)).controller.joints == ("front_left_hip", "front_right_hip",
                                                                                     "back_left_hip", "back_right_hip")
