"""The command line end to end: run folder, replay, and clear errors."""

import json
import math
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parent.parent
TINY = ["--set", "gp.population=10", "--set", "gp.generations=2", "--set", "cases.count=2",
        "--set", "task.duration=0.5", "--set", "export.enabled=false", "--workers", "1", "--quiet"]


def luxogp(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "luxogp", *map(str, args)], capture_output=True, text=True,
                          cwd=cwd)


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "run"
    proc = luxogp("run", ROOT / "configs" / "lamp_hop_quick.yaml", "--out", out, *TINY)
    assert proc.returncode == 0, proc.stderr
    assert "run folder" in proc.stdout
    return out


def test_run_folder_contents(run_dir):
    names = {p.name for p in run_dir.iterdir()}
    assert {"config.yaml", "log.csv", "best_controller.sexp", "best_cases.csv", "fitness.png"} <= names
    log = pd.read_csv(run_dir / "log.csv")
    assert list(log["generation"]) == [0, 1]
    for column in ("individuals", "best_fitness", "mean_fitness", "median_fitness", "best_main", "best_style",
                   "best_hits", "mean_size", "wall_s", "reused"):
        assert column in log.columns
    text = (run_dir / "best_controller.sexp").read_text()
    assert '(character "lamp")' in text and "(terminals t a0 a1 a2 s0" in text
    assert text.count("(joint ") == 3


def test_replay_json_matches_best_cases(run_dir):
    cases = pd.read_csv(run_dir / "best_cases.csv")
    for _, row in cases.iterrows():
        proc = luxogp("replay", run_dir / "best_controller.sexp", "--goal", repr(row["goal"]), "--json")
        assert proc.returncode == 0, proc.stderr
        got = json.loads(proc.stdout)
        assert list(got) == list(cases.columns)
        for key, value in got.items():
            expected = row[key]
            if isinstance(expected, float) and math.isnan(expected):
                assert value is None
            else:
                assert value == expected, key


def test_replay_text_output(run_dir):
    proc = luxogp("replay", run_dir / "best_controller.sexp", "--goal", "0.25")
    assert proc.returncode == 0
    assert "final_distance" in proc.stdout and "fitness" in proc.stdout


def test_existing_run_folder_is_not_overwritten(run_dir):
    before = (run_dir / "log.csv").read_bytes()
    proc = luxogp("run", ROOT / "configs" / "lamp_hop_quick.yaml", "--out", run_dir, *TINY)
    assert proc.returncode == 2 and "already exists" in proc.stderr
    assert (run_dir / "log.csv").read_bytes() == before


def test_hostile_controller_file_is_refused(tmp_path):
    marker = tmp_path / "pwned"
    path = tmp_path / "evil.sexp"
    path.write_text(f"""(luxogp-controller (format 1) (character "lamp")
  (terminals t a0 a1 a2 s0 px py pz vx vy vz goal_met goal_dist)
  (joint j0 (__import__ "os"))
  (joint j1 (os.system "touch {marker}"))
  (joint j2 t))""")
    proc = luxogp("replay", path, "--goal", "0.3")
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr
    assert str(path) in proc.stderr and "__import__" in proc.stderr
    assert not marker.exists()

    python = tmp_path / "py.sexp"
    python.write_text(f"__import__('os').system('touch {marker}')\n")
    proc = luxogp("replay", python, "--goal", "0.3")
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1 and not marker.exists()


def test_controller_for_another_character_is_refused(run_dir, tmp_path):
    text = (run_dir / "best_controller.sexp").read_text().replace("(joint j2", "(joint elbow")
    path = tmp_path / "other.sexp"
    path.write_text(text)
    proc = luxogp("replay", path, "--goal", "0.3")
    assert proc.returncode == 2 and "do not match" in proc.stderr


def test_missing_files_and_bad_goal(tmp_path):
    proc = luxogp("replay", tmp_path / "nope.sexp", "--goal", "0.3")
    assert proc.returncode == 2 and "no such file" in proc.stderr
    proc = luxogp("run", tmp_path / "nope.yaml")
    assert proc.returncode == 2 and "no such file" in proc.stderr
    proc = luxogp("replay", tmp_path / "nope.sexp", "--goal", "nan")
    assert proc.returncode == 2 and "goal" in proc.stderr


def test_check_prints_resolved_config():
    proc = luxogp("check", ROOT / "configs" / "lamp_hop_table1.yaml", "--set", "gp.population=9")
    assert proc.returncode == 0 and "population: 9" in proc.stdout


def test_output_into_a_closed_pipe_stops_quietly():
    import os

    read, write = os.pipe()
    os.close(read)  # like `luxogp check ... | head -0`: the reader is gone before the first line
    try:
        proc = subprocess.run([sys.executable, "-m", "luxogp", "check", str(ROOT / "configs" / "lamp_hop_quick.yaml")],
                              stdout=write, stderr=subprocess.PIPE, text=True)
    finally:
        os.close(write)
    assert proc.returncode == 141 and proc.stderr == ""
