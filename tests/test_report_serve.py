"""`luxogp serve`: what it lists and serves, what it refuses, and that it never writes."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import urllib.error
import urllib.request
from pathlib import Path

import pytest
from report_helpers import add_generation, running_copy, serving

from luxogp.report.serve import is_loopback


def snapshot(root: Path) -> dict[str, tuple[int, int]]:
    return {str(p.relative_to(root)): (p.stat().st_mtime_ns, p.stat().st_size)
            for p in sorted(root.rglob("*")) if not p.is_symlink()}


@pytest.fixture
def served(demo_run, tmp_path):
    root = tmp_path / "runs"
    shutil.copytree(demo_run, root / "lamp_hop_quick")
    running_copy(demo_run, root / "sweep" / "50" / "seed1")
    (root / "sweep" / "summary.csv").write_text("order,value,seed\n")
    secret = tmp_path / "secret.txt"
    secret.write_text("not for the browser")
    os.symlink(secret, root / "lamp_hop_quick" / "leak.txt")
    os.symlink(tmp_path, root / "outside")
    with serving(root) as url:
        yield root, url


def get(url: str, method: str = "GET") -> tuple[int, bytes, str]:
    request = urllib.request.Request(url, method=method)
    try:
        with urllib.request.urlopen(request, timeout=30) as response:
            return response.status, response.read(), response.headers.get("Content-Type", "")
    except urllib.error.HTTPError as exc:
        return exc.code, b"", ""


def test_the_list_shows_each_run_with_its_state(served):
    root, url = served
    status, body, ctype = get(url + "api/runs")
    assert status == 200 and ctype.startswith("application/json")
    runs = {r["path"]: r for r in json.loads(body)["runs"]}
    assert set(runs) == {"lamp_hop_quick", "sweep/50/seed1"}
    done, live = runs["lamp_hop_quick"], runs["sweep/50/seed1"]
    assert done["state"] == "finished" and done["generation"] == 1 and done["last_generation"] == 1
    assert done["thumbnail"] == "/lamp_hop_quick/preview.gif" and done["best_of_run"] > 0
    assert live["state"] == "running" and live["generation"] == 0 and live["thumbnail"] is None
    status, body, _ = get(url)
    assert status == 200 and b'id="runs-body"' in body


def test_a_run_page_is_made_live_and_its_state_follows_the_log(served):
    root, url = served
    status, body, _ = get(url + "sweep/50/seed1/")
    assert status == 200 and b'"live":"/api/state/sweep/50/seed1"' in body
    state = json.loads(get(url + "api/state/sweep/50/seed1")[1])
    assert state["generation"] == 0 and state["state"] == "running" and state["motion"] is None
    add_generation(root / "sweep" / "50" / "seed1")
    state = json.loads(get(url + "api/state/sweep/50/seed1")[1])
    assert state["generation"] == 1 and len(state["log"]["generation"]) == 2
    finished = json.loads(get(url + "api/state/lamp_hop_quick")[1])
    assert finished["motion"] == {"url": "/lamp_hop_quick/best_motion.glb"}


def test_files_of_a_run_are_served_with_their_types(served):
    root, url = served
    status, body, ctype = get(url + "lamp_hop_quick/best_motion.glb")
    assert status == 200 and ctype == "model/gltf-binary"
    assert body == (root / "lamp_hop_quick" / "best_motion.glb").read_bytes()
    assert get(url + "lamp_hop_quick/best_controller.sexp")[2].startswith("text/plain")
    assert get(url + "lamp_hop_quick")[0] == 200  # redirected to the folder's page
    assert get(url + "sweep/")[0] == 200  # a sweep's page


@pytest.mark.parametrize("path", [
    "../secret.txt", "%2e%2e/secret.txt", "lamp_hop_quick/../../secret.txt", "lamp_hop_quick/%2E%2E/%2E%2E/secret.txt",
    "lamp_hop_quick/leak.txt", "outside/secret.txt", "lamp_hop_quick/.running", "sweep/50/seed1/.running",
    "api/state/../../secret.txt", "api/state/outside", "nothing/here", "lamp_hop_quick/%00",
    "lamp_hop_quick\\..\\..\\secret.txt",
])
def test_nothing_outside_the_folder_is_served(served, path):
    _, url = served
    status, body, _ = get(url + path)
    assert status == 404 and b"not for the browser" not in body


def test_only_reads(served):
    root, url = served
    before = snapshot(root)
    for path in ("", "api/runs", "lamp_hop_quick/", "sweep/", "sweep/50/seed1/", "api/state/sweep/50/seed1",
                 "lamp_hop_quick/best_motion.glb"):
        assert get(url + path)[0] == 200
    for method in ("POST", "PUT", "DELETE"):
        assert get(url + "lamp_hop_quick/report.html", method)[0] == 501
    assert snapshot(root) == before


def test_loopback_by_default_and_a_warning_for_anything_else():
    assert is_loopback("127.0.0.1") and is_loopback("::1") and is_loopback("localhost")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.4")


def test_serve_warns_when_it_binds_to_the_network(tmp_path):
    proc = subprocess.Popen([sys.executable, "-m", "luxogp", "serve", str(tmp_path), "--host", "0.0.0.0",
                             "--port", "0"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = proc.stdout.readline()
        assert "serving the runs in" in line and ":" in line
    finally:
        proc.terminate()
        _, err = proc.communicate(timeout=30)
    assert "warning: serving" in err and "anyone who can reach" in err


def test_serve_of_a_missing_folder_is_one_line(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "luxogp", "serve", str(tmp_path / "nope"), "--port", "0"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1 and "no such folder" in proc.stderr


def test_a_file_the_browser_has_is_not_sent_again(served):
    _, url = served
    with urllib.request.urlopen(url + "lamp_hop_quick/preview.gif", timeout=30) as response:
        tag = response.headers["ETag"]
        assert tag and response.headers["Cache-Control"] == "no-cache"
    request = urllib.request.Request(url + "lamp_hop_quick/preview.gif", headers={"If-None-Match": tag})
    with pytest.raises(urllib.error.HTTPError) as info:
        urllib.request.urlopen(request, timeout=30)
    assert info.value.code == 304
    with urllib.request.urlopen(url + "api/runs", timeout=30) as response:
        assert response.headers["Cache-Control"] == "no-store"
