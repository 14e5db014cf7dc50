"""report.html: what a run and a sweep folder's report holds, and `luxogp report`."""

from __future__ import annotations

import base64
import json
import os
import re
import shutil
import socket
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
from export_helpers import load_gltf
from report_helpers import running_copy

from luxogp.errors import LuxoError
from luxogp.report import write_report
from luxogp.report.folder import read_run
from luxogp.results.folder import RUNNING

ROOT = Path(__file__).resolve().parent.parent


def page_data(html: str) -> dict:
    match = re.search(r'<script type="application/json" id="luxogp-data">(.*?)</script>', html, re.S)
    assert match, "the page carries its data"
    return json.loads(match.group(1))


def test_a_run_writes_its_report(demo_run):
    html = (demo_run / "report.html").read_text()
    data = page_data(html)
    assert data["kind"] == "run" and data["state"] == "finished"
    motion = base64.b64decode(data["motion"]["base64"])
    assert motion == (demo_run / "best_motion.glb").read_bytes()  # the run's own glb, embedded
    cases = pd.read_csv(demo_run / "best_cases.csv")
    doc, _ = load_gltf(demo_run / "best_motion.glb")
    assert len(doc["animations"]) == len(cases) == 3  # a clip per fitness case
    log = pd.read_csv(demo_run / "log.csv")
    assert data["log"]["individuals"] == log["individuals"].tolist()
    assert data["log"]["best_final_fitness"] == pytest.approx(log["best_final_fitness"].tolist())
    for text in ("best_controller.sexp", "filmstrip.png", "best_motion.glb", "best_motion_hop_", ".usda",
                 'id="cases"', 'id="controller"', 'id="config"', 'id="fitness-chart"', 'id="scrubber"'):
        assert text in html
    assert "(character &quot;lamp&quot;)" in html  # the controller as text, escaped
    assert '<p class="gait">The gait: ' in html and "hop by the hop rule" in html  # how it moves, in a sentence


def test_the_gait_sentence_says_whether_the_cases_hop():
    from luxogp.report.page import gait_sentence

    gait = {"take_offs_per_s": [30.0, 2.0, 2.5], "flights": [90.0, 3.0, 4.0], "hops": [0.0, 3.0, 4.0],
            "longest_flight_s": [0.02, 0.2, 0.25], "highest_flight_m": [0.004, 0.05, 0.06],
            "hop_share": [0.0, 0.9, 0.8], "high_freq": [0.9, 0.4, 0.5], "work_j": [300.0, 30.0, 40.0]}
    text = gait_sentence(pd.DataFrame({"goal": [0.1, 0.3, 0.5], **gait}))
    assert "2.3 hops a case" in text and "6.0 cm up" in text and "2 of its 2 cases of 15 cm or more hop" in text
    buzz = pd.DataFrame({"goal": [0.2, 0.4], **{k: v[:1] * 2 for k, v in gait.items()}})
    assert "0 of its 2 cases of 15 cm or more hop" in gait_sentence(buzz)
    assert gait_sentence(pd.DataFrame({"goal": [0.3], "final_distance": [0.01]})) == ""  # no gait recorded


def test_the_report_is_self_contained(demo_run):
    html = (demo_run / "report.html").read_text()
    assert not re.search(r'<script[^>]+src=|<link[^>]+href="(?!data:)', html), "no script or style from outside"
    assert 'src="http' not in html and "src='http" not in html
    for match in re.finditer(r'(?:src|href)="([^"]+)"', html):
        target = match.group(1)
        assert target.startswith(("data:", "#")) or (demo_run / target).is_file(), target


def test_the_shipped_viewer_is_three_js_with_its_licence():
    static = ROOT / "luxogp" / "report" / "static"
    assert (static / "report.js").read_text().startswith("/* luxogp report: three.js r187")
    assert "MIT License" in (static / "THREE_LICENSE").read_text()


def test_a_hostile_config_or_controller_cannot_break_out_of_the_page(demo_run, tmp_path):
    run = tmp_path / "run"
    shutil.copytree(demo_run, run)
    with open(run / "config.yaml", "a") as fh:
        fh.write("# </script><script>alert(1)</script>\n")
    write_report(run)
    html = (run / "report.html").read_text()
    assert "<script>alert(1)" not in html
    assert "&lt;/script&gt;&lt;script&gt;alert(1)" in html


@pytest.mark.parametrize("marks, state", [
    ({"log": True, "best": True}, "finished"),
    ({"log": True}, "interrupted"),
    ({}, "new"),
    ({"log": True, "live": True}, "running"),
    ({"log": True, "dead": True}, "interrupted"),
])
def test_the_state_of_a_run_folder(demo_run, tmp_path, marks, state):
    run = tmp_path / "run"
    run.mkdir()
    shutil.copy(demo_run / "config.yaml", run)
    if marks.get("log"):
        shutil.copy(demo_run / "log.csv", run)
    if marks.get("best"):
        shutil.copy(demo_run / "best_controller.sexp", run)
    if marks.get("live"):
        (run / RUNNING).write_text(f"{socket.gethostname()} {os.getpid()}\n")
    if marks.get("dead"):
        proc = subprocess.Popen([sys.executable, "-c", "pass"])
        proc.wait()
        (run / RUNNING).write_text(f"{socket.gethostname()} {proc.pid}\n")  # a run that was killed
    assert read_run(run).state == state


def test_a_second_process_cannot_run_a_folder_that_is_running(demo_run, tmp_path, tiny):
    import luxogp

    run = running_copy(demo_run, tmp_path / "run")
    with pytest.raises(LuxoError, match="is being run by another process"):
        luxogp.run(tiny(), out=run, force=True)
    (run / RUNNING).unlink()


def test_a_finished_run_leaves_no_mark_of_running(demo_run):
    assert not (demo_run / RUNNING).exists()


def test_a_sweep_report_links_every_run(demo_run, tmp_path):
    sweep = tmp_path / "sweep"
    for label in ("100", "200"):
        shutil.copytree(demo_run, sweep / label / "seed1")
        (sweep / label / "seed1" / "report.html").unlink()
    pd.DataFrame({"order": [0, 1], "value": [100, 200], "seed": [1, 1], "best_of_run_fitness": [1.5, 0.7]}).to_csv(
        sweep / "summary.csv", index=False)
    pd.DataFrame({"a": [100], "b": [200], "p": [0.5]}).to_csv(sweep / "compare.csv", index=False)
    shutil.copy(demo_run / "fitness.png", sweep / "fitness_by_value.png")
    proc = subprocess.run([sys.executable, "-m", "luxogp", "report", str(sweep)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    html = (sweep / "report.html").read_text()
    for label in ("100", "200"):
        assert f'href="{label}/seed1/report.html"' in html
        assert (sweep / label / "seed1" / "report.html").is_file()
    assert 'id="compare"' in html and 'id="summary"' in html and 'src="fitness_by_value.png"' in html


def test_report_of_a_folder_that_is_not_a_run_is_one_line(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "luxogp", "report", str(tmp_path)], capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "neither a run folder" in proc.stderr and str(tmp_path) in proc.stderr
    missing = tmp_path / "nope"
    proc = subprocess.run([sys.executable, "-m", "luxogp", "report", str(missing)], capture_output=True, text=True)
    assert proc.returncode == 2 and "no such folder" in proc.stderr


def test_the_shipped_bundle_is_what_the_sources_build_to(tmp_path):
    """`luxogp/report/static/report.js` is `npm run build-report` of `luxogp/report/js` with the pinned three.js."""
    import shlex

    from export_helpers import gltf_validator_installed

    gltf_validator_installed()  # npm ci on first need: three.js and esbuild come with it
    script = json.loads((ROOT / "package.json").read_text())["scripts"]["build-report"]
    out = tmp_path / "report.js"
    command = script.replace("esbuild ", "", 1).replace("--outfile=luxogp/report/static/report.js", f"--outfile={out}")
    proc = subprocess.run([str(ROOT / "node_modules" / ".bin" / "esbuild"), *shlex.split(command)],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert out.read_bytes() == (ROOT / "luxogp" / "report" / "static" / "report.js").read_bytes(), \
        "the shipped bundle is stale: run `npm run build-report`"


def test_the_report_of_an_interrupted_run_says_how_to_go_on(demo_run, tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    for name in ("config.yaml", "log.csv", "checkpoint.json"):
        shutil.copy(demo_run / name, run)
    write_report(run)
    html = (run / "report.html").read_text()
    assert page_data(html)["state"] == "interrupted" and page_data(html)["motion"] is None
    assert f"luxogp run --resume {run}" in html and '<div class="controls" hidden>' in html
