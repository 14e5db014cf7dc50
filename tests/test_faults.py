"""Fault injection on real ``luxogp run`` processes (``pytest -m faults``; part of the default run).

SIGKILL at random points and during checkpoint writes, then ``--resume``, each
trial compared with an uninterrupted run; Ctrl-C / SIGTERM to the whole
process group; a pool worker killed mid-run.  The counts are printed at the
end of the session (see ``conftest.py``).
"""

from __future__ import annotations

import json
import os
import random
import shlex
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from luxogp.results.checkpoint import DELAY_ENV, UNHASHED, read_checkpoint

pytestmark = pytest.mark.faults

ROOT = Path(__file__).resolve().parent.parent
CONFIG = ROOT / "configs" / "lamp_hop_quick.yaml"
TINY = ["--set", "gp.population=10", "--set", "gp.generations=4", "--set", "cases.count=2",
        "--set", "task.duration=0.4", "--set", "export.enabled=false", "--set", "output.plots=false", "--quiet"]
TRIALS = 20


def start(*args, delay: float = 0.0, session: bool = False) -> subprocess.Popen:
    env = {**os.environ, DELAY_ENV: str(delay)}
    return subprocess.Popen([sys.executable, "-m", "luxogp", *map(str, args)], cwd=ROOT, env=env, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=session)


def finish(proc: subprocess.Popen, timeout: float = 120) -> tuple[int, str]:
    _out, err = proc.communicate(timeout=timeout)
    return proc.returncode, err


def new_run(out: Path, *extra, delay: float = 0.0, session: bool = False) -> subprocess.Popen:
    return start("run", CONFIG, "--out", out, "--workers", "1", *TINY, *extra, delay=delay, session=session)


def resume(out: Path, *extra, delay: float = 0.0) -> subprocess.Popen:
    return start("run", "--resume", out, "--quiet", *extra, delay=delay)


def wait_for(predicate, timeout: float = 60.0) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.002)
    return False


def next_generation(out: Path) -> int:
    try:
        return json.loads((out / "checkpoint.json").read_text())["next_generation"]
    except (OSError, ValueError):
        return -1


def kill(proc: subprocess.Popen) -> bool:
    """SIGKILL ``proc``; True if it was still running (a fault was injected)."""
    alive = proc.poll() is None
    if alive:
        proc.kill()
    proc.communicate()
    return alive


def differences(a: Path, b: Path) -> list[str]:
    """What differs between two finished run folders (wall time aside)."""
    out = []
    try:
        log_a, log_b = (pd.read_csv(d / "log.csv").drop(columns="wall_s") for d in (a, b))
        pd.testing.assert_frame_equal(log_a, log_b, check_exact=True)
    except (AssertionError, OSError) as exc:
        out.append(f"log.csv: {str(exc).splitlines()[0]}")
    for name in ("best_controller.sexp", "best_cases.csv", "cache.jsonl"):
        if not (b / name).is_file() or (a / name).read_bytes() != (b / name).read_bytes():
            out.append(name)
    config_a, config_b = (yaml.safe_load((d / "config.yaml").read_text()) for d in (a, b))
    if {k: v for k, v in config_a.items() if k not in UNHASHED} != {
            k: v for k, v in config_b.items() if k not in UNHASHED}:
        out.append("config.yaml")
    ca, cb = (json.loads((d / "checkpoint.json").read_text()) for d in (a, b))
    out += [f"checkpoint {key}" for key in ("next_generation", "population", "rng", "best", "best_final", "cache")
            if ca[key] != cb[key]]
    rows_a, rows_b = ([{k: v for k, v in r.items() if k != "wall_s"} for r in c["rows"]] for c in (ca, cb))
    if rows_a != rows_b:
        out.append("checkpoint rows")
    if list(b.glob(".*tmp*")):
        out.append("temporary files left")
    return out


def record(fault_counts, reference: Path, out: Path) -> None:
    fault_counts["trials"] += 1
    diff = differences(reference, out)
    if diff:
        fault_counts["mismatches"] += 1
    assert not diff, diff


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("faults") / "reference"
    code, err = finish(new_run(out))
    assert code == 0, err
    return out


@pytest.mark.parametrize("trial", range(TRIALS))
def test_sigkill_then_resume_is_identical(trial, reference, tmp_path, fault_counts):
    rng = random.Random(trial)
    mode = ("random", "checkpoint write", "twice", "random")[trial % 4]
    out = tmp_path / "run"
    proc = new_run(out, delay=0.15 if mode == "checkpoint write" else 0.03)
    assert wait_for(lambda: (out / "checkpoint.json").is_file() or proc.poll() is not None)
    if mode == "checkpoint write":
        # A later checkpoint's temporary file is on disk: kill between its write and its rename.
        time.sleep(rng.uniform(0.0, 0.3))
        wait_for(lambda: any(out.glob(".checkpoint.json.tmp*")) or proc.poll() is not None)
    else:
        time.sleep(rng.uniform(0.0, 0.7))
    injected = kill(proc)
    if injected:
        read_checkpoint(out)  # what a kill leaves is always a complete checkpoint
    fault_counts["faults injected"] += injected
    if mode == "twice":
        again = resume(out, delay=0.03)
        time.sleep(rng.uniform(0.3, 1.5))
        fault_counts["faults injected"] += kill(again)
    code, err = finish(resume(out))
    assert code == 0, err
    record(fault_counts, reference, out)


@pytest.mark.parametrize(("sig", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_signal_to_the_process_group_stops_cleanly_and_says_how_to_resume(sig, code, reference, tmp_path,
                                                                          fault_counts):
    out = tmp_path / "run"
    proc = start("run", CONFIG, "--out", out, "--workers", "2", *TINY, delay=0.3, session=True)
    assert wait_for(lambda: next_generation(out) >= 1, 120)
    os.killpg(proc.pid, sig)  # as Ctrl-C does: the parent, the fork server and the workers
    fault_counts["faults injected"] += 1
    returncode, err = finish(proc)
    assert returncode == code, err
    assert "Traceback" not in err and "died" not in err  # the workers leave stopping to the parent
    assert wait_for(lambda: _group_gone(proc.pid), 10), "processes left behind"
    line = next(x for x in err.splitlines() if "Resume with:" in x)
    command = shlex.split(line.split("Resume with: ", 1)[1])
    assert command[:3] == ["luxogp", "run", "--resume"] and Path(command[3]) == out
    assert 1 <= read_checkpoint(out).next_generation < 4
    returncode, err = finish(start(*command[1:], "--quiet"))
    assert returncode == 0, err
    record(fault_counts, reference, out)


def test_a_run_stopped_longer_than_its_time_limit_finds_the_same(tmp_path, fault_counts):
    """Ctrl-Z, ``kill -STOP`` or a paused VM: time stopped is no time spent, so no controller runs out of time."""
    slow = ["--set", "task.duration=2.0", "--set", "parallel.time_limit=1"]  # evaluation is most of the run
    reference = tmp_path / "reference"
    code, err = finish(new_run(reference, *slow))
    assert code == 0, err
    out = tmp_path / "run"
    proc = start("run", CONFIG, "--out", out, "--workers", "2", *TINY, *slow, session=True)
    assert wait_for(lambda: next_generation(out) >= 1, 120)
    for _ in range(2):
        os.killpg(proc.pid, signal.SIGSTOP)  # the parent, the fork server and the workers
        time.sleep(1.5)
        os.killpg(proc.pid, signal.SIGCONT)
        time.sleep(0.1)
    fault_counts["faults injected"] += 2
    code, err = finish(proc)
    assert code == 0, err
    assert "out of time" not in err and "no progress" not in err, err
    record(fault_counts, reference, out)


def _group_gone(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return True
    return False


def _children(pid: int) -> list[int]:
    kids = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                kids.append(int(entry.name))
    return kids


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc to find the workers")
def test_pool_worker_killed_in_a_real_run(reference, tmp_path, fault_counts):
    out = tmp_path / "run"
    proc = start("run", CONFIG, "--out", out, "--workers", "2", *TINY, delay=0.05, session=True)
    assert wait_for(lambda: next_generation(out) >= 1, 120)
    workers = [w for child in _children(proc.pid) for w in _children(child)]  # parent -> fork server -> workers
    assert workers
    os.kill(workers[0], signal.SIGKILL)
    fault_counts["faults injected"] += 1
    returncode, err = finish(proc)
    assert returncode == 0, err
    assert f"worker {workers[0]} died (killed by SIGKILL)" in err
    assert wait_for(lambda: _group_gone(proc.pid), 10)
    record(fault_counts, reference, out)


def test_sigkilled_parent_leaves_no_workers_behind_and_resumes(reference, tmp_path, fault_counts):
    out = tmp_path / "run"
    proc = start("run", CONFIG, "--out", out, "--workers", "2", *TINY, delay=0.05, session=True)
    assert wait_for(lambda: next_generation(out) >= 1, 120)
    fault_counts["faults injected"] += kill(proc)
    assert wait_for(lambda: _group_gone(proc.pid), 15), "the fork server or workers outlived their parent"
    code, err = finish(resume(out, "--workers", "2"))
    assert code == 0, err
    record(fault_counts, reference, out)


def test_existing_run_folder_is_never_overwritten_without_resume_or_force(reference, fault_counts):
    before = {p.name: p.read_bytes() for p in reference.iterdir()}
    code, err = finish(new_run(reference))
    assert code == 2 and "already exists" in err and err.count("\n") == 1
    code, err = finish(start("run", "--resume", reference, "--set", "gp.population=20"))
    assert code == 2 and "--resume goes on with the run's own config" in err
    assert {p.name: p.read_bytes() for p in reference.iterdir()} == before
    fault_counts["inputs tried"] += 2


def test_changed_config_yaml_is_refused_on_resume(reference, tmp_path, fault_counts):
    out = tmp_path / "copy"
    out.mkdir()
    for p in reference.iterdir():
        (out / p.name).write_bytes(p.read_bytes())
    text = (out / "config.yaml").read_text()
    (out / "config.yaml").write_text(text.replace("tournament_size: 6", "tournament_size: 5"))
    code, err = finish(resume(out))
    assert code == 2 and err.count("\n") == 1 and "different config" in err and "Traceback" not in err
    fault_counts["inputs tried"] += 1


# --------------------------------------------------------------------------- hostile and broken input


def cli(*args) -> tuple[int, str]:
    """``luxogp ARGS`` in this process (as fast as a function call); (exit code, stderr)."""
    import contextlib
    import io

    from luxogp.cli import main

    err, out = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        code = main([str(a) for a in args])
    return code, err.getvalue()


def assert_one_clear_line(code: int, err: str, *, exit_code: int = 2) -> None:
    assert code == exit_code, err
    assert err.count("\n") == 1 and err.startswith("luxogp: error: ") and "Traceback" not in err, err


def _tiny_config_data() -> dict:
    from helpers import tiny_config

    from luxogp.config import dump_config

    return yaml.safe_load(dump_config(tiny_config()))


def _paths(data, prefix=()):
    for key, value in data.items():
        yield (*prefix, key)
        if isinstance(value, dict):
            yield from _paths(value, (*prefix, key))


BASE = _tiny_config_data()
PATHS = list(_paths(BASE))
BAD = [None, float("nan"), float("inf"), -float("inf"), -1, 0, -(10**9), 10**30, -0.5, "abc", "", "1/0", "nan",
       [], {}, [1, 2, 3], [[1]], {"x": 1}, True, "\x00", "a" * 500]
CHARS = ":-[]{}&*!|>'\"%@`\t\n#?,\\ \x00\ufeff"


@st.composite
def mutated_config(draw) -> str:
    import copy

    data = copy.deepcopy(BASE)
    for _ in range(draw(st.integers(1, 3))):
        path = draw(st.sampled_from(PATHS))
        node = data
        for key in path[:-1]:
            node = node.get(key) if isinstance(node, dict) else None
        if not isinstance(node, dict):
            continue
        kind = draw(st.sampled_from(["bad value", "delete", "unknown key", "rename"]))
        if kind == "bad value":
            node[path[-1]] = draw(st.sampled_from(BAD))
        elif kind == "delete":
            node.pop(path[-1], None)
        elif kind == "unknown key":
            node[draw(st.text("abcxyz_", min_size=1, max_size=8))] = draw(st.sampled_from(BAD))
        elif path[-1] in node:
            node[path[-1] + draw(st.sampled_from(["s", "_", "X"]))] = node.pop(path[-1])
    text = yaml.safe_dump(data, sort_keys=False, allow_unicode=True)
    if draw(st.booleans()):  # damage the text itself
        for _ in range(draw(st.integers(1, 4))):
            at = draw(st.integers(0, len(text)))
            text = text[:at] + draw(st.text(CHARS, min_size=1, max_size=3)) + text[at + draw(st.integers(0, 3)):]
    return text


@settings(max_examples=250, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=mutated_config())
def test_mutated_configs_give_one_clear_line_and_exit_2(text, tmp_path, fault_counts):
    path = tmp_path / "mutated.yaml"
    path.write_text(text, encoding="utf-8")
    code, err = cli("check", path)
    fault_counts["inputs tried"] += 1
    if code != 0:
        assert_one_clear_line(code, err)
        assert str(path) in err


BROKEN_CONFIGS = {
    "unknown key": "gp:\n  populaton: 10\n",
    "missing section": "gp:\ncases:\n",
    "wrong type": "gp:\n  population: many\n",
    "NaN": "sim:\n  dt: .nan\n",
    "negative size": "cases:\n  count: -3\n",
    "python tag": "name: !!python/object/apply:os.system ['touch pwned']\n",
    "not a mapping": "- 1\n- 2\n",
    "bad YAML": "gp: [1, 2\n",
    "binary": "\x00\x01\x02\xff",
    "deep nesting": "[" * 5000,
    "unknown character": "character: teapot\n",
    "character outside": "character: ../../../etc\n",
}


@pytest.mark.parametrize("name", list(BROKEN_CONFIGS))
def test_broken_config_through_the_cli(name, tmp_path, fault_counts):
    path = tmp_path / "broken.yaml"
    path.write_bytes(BROKEN_CONFIGS[name].encode("utf-8", "surrogateescape"))
    out = tmp_path / "run"
    code, err = cli("run", path, "--out", out, "--quiet")
    assert_one_clear_line(code, err)
    assert not out.exists() and not (ROOT / "pwned").exists()
    fault_counts["inputs tried"] += 1


def test_broken_config_in_a_real_process(tmp_path, fault_counts):
    path = tmp_path / "broken.yaml"
    path.write_text("gp:\n  population: -4\n  generations: .nan\n")
    code, err = finish(start("run", path, "--out", tmp_path / "run"))
    assert_one_clear_line(code, err)
    assert "gp.population" in err
    fault_counts["inputs tried"] += 1


def _urdf_damages():
    from test_character import CYLINDER_VISUAL, _edit, _first_limits

    return {
        "missing file": lambda f: (f / "lamp.urdf").unlink(),
        "malformed XML": lambda f: _edit(f, '<robot name="lamp">', '<robot name="lamp"'),
        "mesh ../../": lambda f: _edit(f, CYLINDER_VISUAL, '<mesh filename="../../etc/passwd"/></geometry>\n'
                                                           '      <material'),
        "absolute mesh": lambda f: _edit(f, CYLINDER_VISUAL, '<mesh filename="/etc/passwd"/></geometry>\n'
                                                             '      <material'),
        "zero mass": lambda f: _edit(f, '<mass value="0.07776"/>', '<mass value="0"/>'),
        "negative mass": lambda f: _edit(f, '<mass value="0.07776"/>', '<mass value="-1"/>'),
        "inertia not positive definite": lambda f: _edit(f, 'ixx="0.0002613"', 'ixx="-0.0002613"'),
        "reversed limits": lambda f: _first_limits(f, lambda lo, hi: f'lower="{hi}" upper="{lo}"'),
    }


@pytest.mark.parametrize("name", list(_urdf_damages()))
def test_broken_urdf_through_the_cli_before_pybullet(name, tmp_path, fault_counts, monkeypatch):
    import shutil

    import pybullet

    folder = tmp_path / "lamp"
    shutil.copytree(ROOT / "characters" / "lamp", folder)
    _urdf_damages()[name](folder)
    config = tmp_path / "config.yaml"
    config.write_text(CONFIG.read_text() + f"\ncharacter: {folder}\n")
    monkeypatch.setattr(pybullet, "loadURDF", lambda *a, **k: pytest.fail("pybullet saw the URDF"))
    out = tmp_path / "run"
    code, err = cli("run", config, "--out", out, "--quiet", *TINY)
    assert_one_clear_line(code, err)
    assert "lamp.urdf" in err and not out.exists()
    fault_counts["inputs tried"] += 1


def test_hostile_controllers_through_the_cli(tmp_path, fault_counts):
    from test_controller_io import HOSTILE, PYTHON, TEMPLATE

    marker = tmp_path / "pwned"
    texts = [t.replace("{marker}", str(marker)) for t in HOSTILE]
    texts += [TEMPLATE.format(p).replace("a0", "a0 a1 a2 s0").replace("{marker}", str(marker)) for p in PYTHON]
    for i, text in enumerate(texts):
        path = tmp_path / f"c{i}.sexp"
        path.write_text(text)
        code, err = cli("replay", path, "--goal", "0.3")
        assert_one_clear_line(code, err)
        assert not marker.exists()
    fault_counts["inputs tried"] += len(texts)


@settings(max_examples=150, deadline=None)
@given(overrides=st.lists(st.tuples(st.sampled_from([".".join(p) for p in PATHS] + ["", ".", "gp..x", "a.b.c"]),
                                    st.sampled_from(["=", ""]),
                                    st.text(CHARS + "abc019.e-", max_size=8)).map("".join), min_size=1, max_size=3))
@example(overrides=["cases.sampling=0\n\t"])  # a plugin name with a line break, found by a run of this test
def test_random_overrides_give_one_clear_line(overrides, fault_counts):
    args = [f"--set={o}" for o in overrides]  # "--set -x" would be an argparse usage error, not ours
    code, err = cli("check", CONFIG, *args)
    fault_counts["inputs tried"] += 1
    if code != 0:
        assert_one_clear_line(code, err)


def test_unwritable_output_folder_through_the_cli(tmp_path, fault_counts):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    for out in (blocker / "run", "/proc/luxogp-run"):  # refused even for root
        code, err = cli("run", CONFIG, "--out", out, "--quiet", *TINY)
        assert_one_clear_line(code, err)
        assert "cannot create run folder" in err
        fault_counts["inputs tried"] += 1


def test_disk_full_mid_run_through_the_cli(tmp_path, fault_counts, monkeypatch):
    import errno

    from luxogp.results import folder as results

    out = tmp_path / "run"
    real_open = open
    writes = {"n": 0}

    def filling_open(path, mode="r", *args, **kw):
        if "w" in mode and Path(path).name.startswith(".checkpoint.json"):
            writes["n"] += 1
            if writes["n"] == 3:  # the third checkpoint finds the disk full
                raise OSError(errno.ENOSPC, "No space left on device", str(path))
        return real_open(path, mode, *args, **kw)

    monkeypatch.setattr(results, "open", filling_open, raising=False)
    code, err = cli("run", CONFIG, "--out", out, "--workers", "1", *TINY)
    assert_one_clear_line(code, err, exit_code=1)
    assert "No space left on device" in err and f"luxogp run --resume {out}" in err
    assert read_checkpoint(out).next_generation == 1 and (out / "config.yaml").is_file()
    fault_counts["faults injected"] += 1
