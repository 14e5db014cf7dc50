"""The second hostile corpus (``pytest -m faults``): what a careless or hostile user types into the surfaces
added since the first one (task parameters, point goals, long allotments, previews), each input a real
``luxogp`` process under a cap of 1 GB of address space and 60 s.

Every input is refused with one line and exit 2 before anything is written, or handled; none may hang,
run out of memory, print a traceback, or lose a finished run.  The counts are printed at the end of the
session (``conftest.py``): ``inputs tried`` as in the first corpus, and ``capped inputs`` run under the cap.
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

pytestmark = pytest.mark.faults

ROOT = Path(__file__).resolve().parent.parent
MEMORY_CAP = 1 << 30  # bytes of address space per input
TIME_CAP = 60.0  # s per input
HOP = ROOT / "configs" / "lamp_hop_quick.yaml"
RECIPE = ROOT / "configs" / "lamp_hop.yaml"  # paced: the allotment grows with the goal
LIMBO = ROOT / "configs" / "lamp_limbo.yaml"
KEYS = ROOT / "configs" / "lamp_keyframes.yaml"
PLANE = ROOT / "configs" / "swivel_lamp_goal_in_plane.yaml"
RESULTS = ROOT / "docs" / "results"
TUNED = RESULTS / "tuned_seed1.sexp"
PACED = RESULTS / "recipe_seed1.sexp"
LIMBO_CTL = RESULTS / "limbo_from_hop_seed1.sexp"
PLANE_CTL = RESULTS / "plane_seed1.sexp"
TINY = ["--set", "gp.population=10", "--set", "gp.generations=2", "--set", "cases.count=2", "--set",
        "task.duration=0.4", "--set", "output.plots=false", "--set", "output.report=false", "--workers", "1",
        "--quiet"]


def _cap() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP, MEMORY_CAP))


def capped(*args, script: str | None = None, cwd: Path = ROOT) -> tuple[int, str]:
    """``luxogp ARGS`` (or ``python -c SCRIPT ARGS``) as its own process under the caps; (exit code, stderr)."""
    command = [sys.executable, "-c", script] if script else [sys.executable, "-m", "luxogp"]
    env = {**os.environ, "PYTHONPATH": str(ROOT), "OPENBLAS_NUM_THREADS": "1"}
    try:
        proc = subprocess.run([*command, *map(str, args)], cwd=cwd, env=env, capture_output=True, text=True,
                              timeout=TIME_CAP, preexec_fn=_cap)
    except subprocess.TimeoutExpired:
        pytest.fail(f"luxogp {' '.join(map(str, args))} ran past {TIME_CAP:g} s")
    return proc.returncode, proc.stderr


def refused(code: int, err: str, *needles: str) -> None:
    """One line, ``luxogp: error: ...``, exit 2, naming what was wrong."""
    assert code == 2, err
    assert err.count("\n") == 1 and err.startswith("luxogp: error: ") and "Traceback" not in err, err
    for needle in needles:
        assert needle in err, err


def count(fault_counts, n: int = 1) -> None:
    fault_counts["inputs tried"] += n
    fault_counts["capped inputs"] = fault_counts.get("capped inputs", 0) + n


# --------------------------------------------------------------------------- 1. every number finite and in range

KEY = "task.params.keys=[{{t: 0.4, {}}}]"
#: (config, --set override, what the one line must say); checked by `luxogp check`
NUMBERS = {
    "pole_length inf": (LIMBO, "task.params.pole_length=.inf", "task.params.pole_length: inf is outside 0.05–5 m"),
    "pole_length 1e9": (LIMBO, "task.params.pole_length=1.0e9", "task.params.pole_length: 1e9 is outside 0.05–5 m"),
    "pole height inf": (LIMBO, "task.params.height_range=[0.24, .inf]", "height_range.1: inf is outside"),
    "pole above reach": (LIMBO, "task.params.height_range=[0.24, 0.9]", "above lamp's reach"),
    "pole under the floor": (LIMBO, "task.params.height_range=[0.005, 0.3]", "pole above the floor"),
    "pole_radius true": (LIMBO, "task.params.pole_radius=true", "pole_radius: expected a number, got true"),
    "pole_radius nan": (LIMBO, "task.params.pole_radius=.nan", "pole_radius: nan is outside"),
    "pole behind the start": (LIMBO, "task.params.pole_distance=-0.2", "pole_distance: -0.2 is outside 0.01–5 m"),
    "goals before the pole": (LIMBO, "cases.goal_range=[0.1, 0.5]", "every goal must lie beyond the pole"),
    "contact link unknown": (LIMBO, "task.params.contact_links=[hed]", "did you mean 'head'"),
    "key joint inf": (KEYS, KEY.format("joints: {j0: .inf}"), "joints.j0: inf is outside -360 to 360°"),
    "key joint nan": (KEYS, KEY.format("joints: {j0: .nan}"), "joints.j0: nan is outside"),
    "key joint past its limit": (KEYS, KEY.format("joints: {j0: 120}"), "its limits are -90.0 to 55.0°"),
    "key height inf": (KEYS, KEY.format("height: .inf"), "height: inf is outside 0–5 m"),
    "key position inf": (KEYS, KEY.format("position: [.inf, 0]"), "position.0: inf is outside -10 to 10 m"),
    "key time inf": (KEYS, "task.params.keys=[{t: .inf, height: 0.1}]", "t: inf is outside 0.001–60 s"),
    "key after the case": (KEYS, "task.params.keys=[{t: 9, height: 0.1}]", "after the case ends"),
    "key weight true": (KEYS, KEY.format("height: 0.1, weight: true"), "weight: expected a number, got true"),
    "angle_scale inf": (KEYS, "task.params.angle_scale=.inf", "angle_scale: inf is outside 0.01–360°"),
    "bearing 720": (PLANE, "task.params.bearing_range=[-720, 60]", "bearing_range.0: -720 is outside -180 to 180°"),
    "bearing true": (PLANE, "task.params.bearing_range=[true, 60]", "expected a number, got true"),
    "goal_range 1e308": (HOP, "cases.goal_range=[0.1, 1.0e308]", "cases.goal_range.1: 1e308 is outside 0–10 m"),
    "duration 1e300": (HOP, "task.duration=1.0e300", "task.duration: 1e300 is outside 0.01–60 s"),
    "case over a minute": (HOP, "task.rest_time=59", "longer than the 60 s a fitness case may last"),
    "pace too slow for the goals": (RECIPE, "task.params.pace=0.001", "allotted 600 s; a case may last at most 60 s"),
    "pace too slow, the old key": (RECIPE, "task.pace=0.001", "allotted 600 s; a case may last at most 60 s"),
    "dt 1e-9": (HOP, "sim.dt=1.0e-9", "sim.dt: 1e-9 is outside 0.0001–0.05 s"),
    "gravity inf": (HOP, "sim.gravity=.inf", "sim.gravity: inf is outside 0–100 m/s²"),
    "weight true": (HOP, "fitness.weights.fall=true", "fitness.weights.fall: expected a number, got true"),
    "population true": (HOP, "gp.population=true", "gp.population: expected a number, got true"),
    "constants 1e300": (HOP, "gp.constant_range=[-1.0e300, 1]", "-1e300 is outside -10000 to 10000"),
    "time limit inf": (HOP, "parallel.time_limit=.inf", "parallel.time_limit: inf is outside"),
    "fps 1e6": (HOP, "export.fps=1.0e6", "export.fps: 1e6 is outside 1–240 frames/s"),
    "preview 4096": (HOP, "export.preview_size=[4096, 4096]", "export.preview_size.0: 4096 is outside 64–1280"),
    "clip 20 m": (HOP, "export.clips=[0.1, 20]", "export.clips.1: 20 is outside 0–10 m"),
    "clip bearing 720": (PLANE, "export.clips=[[0.3, 720]]", "export.clips 0.3@720: bearing 720° is outside"),
    "clip under the floor": (LIMBO, "export.clips=[[0.4, -0.1]]", "pole_height -0.1 m is outside 0.01–"),
}


@pytest.mark.parametrize("name", list(NUMBERS))
def test_a_number_out_of_its_range_is_one_line_at_check_time(name, fault_counts):
    config, override, message = NUMBERS[name]
    code, err = capped("check", config, f"--set={override}")
    refused(code, err, message, str(config))
    count(fault_counts)


@pytest.mark.parametrize("config", [HOP, RECIPE, LIMBO, KEYS, PLANE])
def test_the_shipped_configs_still_check(config, fault_counts):
    code, err = capped("check", config)
    assert code == 0, err
    count(fault_counts)


@pytest.mark.parametrize("override", ["task.params.pole_length=.inf", "task.params.height_range=[0.24, .inf]"])
def test_a_run_with_a_bad_task_number_is_refused_before_it_evolves(override, tmp_path, fault_counts):
    """These used to evolve to the end and then fail to write best_controller.sexp (or crash mid-run)."""
    out = tmp_path / "run"
    code, err = capped("run", LIMBO, "--out", out, f"--set={override}", *TINY)
    refused(code, err, "is outside")
    assert not out.exists()
    count(fault_counts)


def test_resume_of_a_run_whose_config_was_edited_to_inf_is_one_line(tmp_path, fault_counts):
    out = tmp_path / "run"
    code, err = capped("run", HOP, "--out", out, "--set", "export.enabled=false", *TINY)
    assert code == 0, err
    text = (out / "config.yaml").read_text()
    (out / "config.yaml").write_text(text.replace("duration: 0.4", "duration: .inf"))
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    code, err = capped("run", "--resume", out, "--quiet")
    refused(code, err, "task.duration: inf is outside")
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    count(fault_counts)


# --------------------------------------------------------------------------- 1. held-out points by the task's rules

#: (command and arguments, what the one line must say)
POINTS = {
    "limbo pole under the floor": (["replay", LIMBO_CTL, "--goal", "0.4@-0.1"], "pole_height -0.1 m is outside"),
    "limbo pole in the floor": (["evaluate", LIMBO_CTL, "--goals", "0.4@0.005"], "above the floor by its radius"),
    "limbo pole above reach": (["evaluate", LIMBO_CTL, "--goals", "0.4@0.24:0.9:3"], "within lamp's reach"),
    "limbo goal before the pole": (["evaluate", LIMBO_CTL, "--goals", "0.1@0.25"], "not beyond the pole"),
    "limbo negative goal": (["replay", LIMBO_CTL, "--goal=-0.4@0.25"], "goal -0.4 m is outside 0–10 m"),
    "bearing 720": (["evaluate", PLANE_CTL, "--goals", "0.3@720"], "bearing 720° is outside -180 to 180°"),
    "bearing grid past 180": (["evaluate", PLANE_CTL, "--goals", "0.3@-270:270:3"], "bearing -270° is outside"),
    "goals 1e300": (["evaluate", TUNED, "--goals", "1e300"], "finite numbers within ±1e6, got '1e300'"),
    "goal 1e300 for a paced controller": (["replay", PACED, "--goal", "1e300"], "1e300 is outside 0–10 m"),
    "goal 9 m for a paced controller": (["replay", PACED, "--goal", "9"], "allotted 90 s"),
    "goal 20 m": (["evaluate", TUNED, "--goals", "0.1,20"], "a goal distance is 0–10 m"),
    "negative distance": (["evaluate", TUNED, "--goals=-0.2"], "a goal distance is 0–10 m"),
    "goal nan": (["evaluate", TUNED, "--goals", "nan"], "finite numbers"),
    "a point for a distance task": (["evaluate", TUNED, "--goals", "0.3@45"], "takes cases of 1 parameter"),
    "duration 1e300": (["evaluate", TUNED, "--goals", "0.1", "--duration", "1e300"], "1e300 is outside 0.01–60 s"),
    "duration inf": (["evaluate", TUNED, "--goals", "0.1", "--duration", "inf"], "not a finite number"),
    "duration true": (["evaluate", TUNED, "--goals", "0.1", "--duration", "true"], "not a number"),
    "export a paced goal 1e300": (["export", PACED, "--goal", "1e300", "-o", "{tmp}/m.glb"], "outside 0–10 m"),
    "export a limbo pole underground": (["export", LIMBO_CTL, "--goal", "0.4@-0.2", "-o", "{tmp}/m.glb"],
                                        "pole_height -0.2 m is outside"),
}


@pytest.mark.parametrize("name", list(POINTS))
def test_a_held_out_point_against_the_task_rules_is_one_line(name, tmp_path, fault_counts):
    args, message = POINTS[name]
    args = [str(a).format(tmp=tmp_path) for a in args]
    code, err = capped(*args)
    refused(code, err, message)
    assert not list(tmp_path.iterdir())  # nothing written
    count(fault_counts)


def test_held_out_points_inside_the_rules_are_simulated(tmp_path, fault_counts):
    code, err = capped("evaluate", LIMBO_CTL, "--goals", "0.45@0.215:0.24:2", "--out", tmp_path / "ev", "--json")
    assert code == 0, err
    count(fault_counts)


# --------------------------------------------------------------------------- 2. bounds before work

#: a billion laughs: nine lists of nine aliases of the list before, 9**9 strings once expanded, as a value that
#: is walked (the error for `name`, which must be a string, used to print it)
BOMB = "[&a [" + ", ".join(["lol"] * 9) + "], " + ", ".join(
    f"&{b} [{', '.join([f'*{a}'] * 9)}]" for a, b in zip("abcdefgh", "bcdefghi", strict=True)) + "]"


def test_the_alias_bomb_is_small_and_a_billion_values():
    import yaml

    assert len(BOMB) < 900
    assert len(yaml.safe_load(BOMB)[-1]) == 9  # what PyYAML hands over: shared lists, 9**9 strings deep


@pytest.mark.parametrize("where", ["config", "--set", "recursive", "sweep"])
def test_a_yaml_alias_bomb_is_refused_at_once(where, tmp_path, fault_counts):
    path = tmp_path / "bomb.yaml"
    message = "its aliases expand to more than 100,000 values"
    if where == "config":
        path.write_text(f"name: {BOMB}\n")
        code, err = capped("check", path)
    elif where == "--set":
        code, err = capped("check", HOP, "--set", f"name={BOMB}")
    elif where == "recursive":
        path.write_text("name: &a [lol, *a]\n")
        code, err = capped("check", path)
        message = "an alias refers to the collection that contains it"
    else:
        path.write_text(f"name: {BOMB}\nbase: {HOP}\nvary: gp.population\nvalues: [10]\n")
        code, err = capped("sweep", path, "--out", tmp_path / "sweep", "--quiet")
        assert not (tmp_path / "sweep").exists()
    refused(code, err, message)
    count(fault_counts)


def test_a_grid_of_a_hundred_million_goals_is_counted_before_it_is_built(fault_counts):
    code, err = capped("evaluate", TUNED, "--goals", "0.05:0.6:10000@0:1:10000")
    refused(code, err, "more than 10,000 cases")
    code, err = capped("evaluate", TUNED, "--goals", "0.05:0.6:5001,0.1:0.2:5000")
    refused(code, err, "more than 10,000 cases")
    count(fault_counts, 2)


@pytest.mark.parametrize("kind", ["/dev/zero", "fifo", "huge", "folder"])
def test_files_are_read_within_a_limit_whatever_their_size_says(kind, tmp_path, fault_counts):
    if kind == "/dev/zero":
        path, message = Path("/dev/zero"), "is a device, not a regular file"
    elif kind == "fifo":
        path, message = tmp_path / "pipe", "is a FIFO, not a regular file"
        os.mkfifo(path)  # opened, it would block until a writer came
    elif kind == "huge":
        path, message = tmp_path / "huge", "too large"
        with open(path, "wb") as fh:
            fh.truncate(5_000_000)  # sparse: 5 MB of zeros
    else:
        path, message = tmp_path, "is a folder"
    for args in (["check", path], ["replay", path, "--goal", "0.3"], ["export", path, "--goal", "0.3", "-o",
                                                                          tmp_path / "m.glb"]):
        if kind == "folder" and args[0] != "check":
            continue  # a folder is a run folder to these: "has no best_controller.sexp"
        code, err = capped(*args)
        refused(code, err, message, str(path))
        count(fault_counts)


@pytest.mark.parametrize(("args", "message"), [
    (["--preview-size", "4096x4096"], "64–1280 pixels a side"),
    (["--fps", "1e6"], "1e6 is outside 1–240 frames/s"),
    (["--fps", "nan"], "not a finite number"),
    (["--goal", "0.3", "--goal", "1e300"], "1e300 is outside 0–10 m"),
])
def test_export_caps_are_one_line(args, message, tmp_path, fault_counts):
    code, err = capped("export", TUNED, "--goal", "0.3", *args, "-o", tmp_path / "m.gif")
    refused(code, err, message)
    assert not list(tmp_path.iterdir())
    count(fault_counts)


def test_the_largest_preview_frame_stays_within_the_caps(tmp_path, fault_counts):
    code, err = capped("export", TUNED, "--goal", "0.3", "--preview-size", "1280x720", "--fps", "8",
                       "-o", tmp_path / "m.gif")
    assert code == 0, err
    from PIL import Image

    with Image.open(tmp_path / "m.gif") as gif:
        assert gif.size == (1280, 720) and gif.n_frames == 25  # 3 s at 8 fps, every frame
    count(fault_counts)


THINNED = textwrap.dedent("""
    import sys
    import luxogp.export.preview as preview
    from luxogp.cli import main

    preview.MAX_GIF_PIXELS = 10 * 160 * 120  # ten frames of 160 x 120, as a long preview meets its budget
    sys.exit(main(sys.argv[1:]))
""")


def test_a_preview_past_its_pixel_budget_keeps_every_kth_frame_in_real_time(tmp_path, fault_counts):
    code, err = capped("export", TUNED, "--goal", "0.3", "--preview-size", "160x120", "--fps", "24",
                       "-o", tmp_path / "m.gif", script=THINNED)
    assert code == 0, err
    from PIL import Image

    with Image.open(tmp_path / "m.gif") as gif:
        durations = []
        for frame in range(gif.n_frames):
            gif.seek(frame)
            durations.append(gif.info["duration"])
    assert len(durations) == 10  # 3 s at 24 fps: 73 frames, every 8th kept
    assert sum(durations) == 3040 + 500  # still the clip's 73 / 24 s, then its pause
    count(fault_counts)


# --------------------------------------------------------------------------- 3. a run never loses what it found

EXPORT_FAILS = textwrap.dedent("""
    import sys
    import luxogp.export.run as export_run
    from luxogp.errors import LuxoError
    from luxogp.cli import main

    def broken(*args, **kwargs):
        raise LuxoError("cannot render the preview (injected)")

    export_run.export_run = broken
    sys.exit(main(sys.argv[1:]))
""")

UNRECORDABLE = textwrap.dedent("""
    import sys
    import luxogp.pipeline.problem as problem
    from luxogp.cli import main

    real = problem.controller_meta

    def meta(*args, **kwargs):  # settings a controller file cannot hold, however they got past validation
        out = real(*args, **kwargs)
        out["task"] = {**out["task"], "duration": float("inf")}
        return out

    problem.controller_meta = meta
    sys.exit(main(sys.argv[1:]))
""")


def test_a_failure_after_evolving_leaves_a_loadable_best_controller(tmp_path, fault_counts):
    from luxogp.api import load_controller, replay

    out = tmp_path / "run"
    code, err = capped("run", HOP, "--out", out, *TINY, script=EXPORT_FAILS)
    refused(code, err, "cannot render the preview (injected)", f"the best controller is saved: {out}")
    assert replay(load_controller(out / "best_controller.sexp"), [0.2])["final_distance"].notna().all()
    fault_counts["faults injected"] += 1
    count(fault_counts)


def test_settings_a_controller_file_cannot_hold_are_refused_before_evolving(tmp_path, fault_counts):
    out = tmp_path / "run"
    code, err = capped("run", HOP, "--out", out, *TINY, script=UNRECORDABLE)
    refused(code, err, "a controller file cannot record these settings", "non-finite")
    assert not out.exists()
    code, err = capped("check", HOP, script=UNRECORDABLE)
    refused(code, err, "a controller file cannot record these settings")
    fault_counts["faults injected"] += 2
    count(fault_counts, 2)
