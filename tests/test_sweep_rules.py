"""What a sweep refuses so that its tables never mislabel a run: overrides of what it varies, runs of other configs."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

import luxogp
from luxogp.errors import ConfigError, Interrupted, LuxoError
from luxogp.sweep import load_sweep, run_config, run_sweep

ROOT = Path(__file__).resolve().parent.parent
SMOKE = ROOT / "configs" / "sweeps" / "smoke.yaml"


def sweep_cli(*args) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "luxogp", "sweep", *map(str, args), "--quiet"], capture_output=True,
                          text=True, timeout=300, cwd=ROOT)


def one_line_error(proc: subprocess.CompletedProcess) -> str:
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
    return proc.stderr


@pytest.fixture(scope="module")
def finished(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("rules") / "smoke"
    run_sweep(SMOKE, out)
    return out


def snapshot(out: Path) -> dict[str, bytes]:
    return {str(p.relative_to(out)): p.read_bytes() for p in sorted(out.rglob("*")) if p.is_file()}


@pytest.mark.parametrize("item, varied", [("gp.population=30", "varies gp.population"),
                                          ("gp={population: 30}", "varies gp.population"),
                                          ("seed=5", "runs each of its seeds"),
                                          ("export.enabled=true", "do not export"),
                                          ("export.fps=30", "do not export")])
def test_set_on_a_key_the_sweep_varies_is_refused_in_one_line(item, varied, tmp_path):
    out = tmp_path / "smoke"
    err = one_line_error(sweep_cli(SMOKE, "--out", out, "--set", item))
    assert str(SMOKE) in err and f"--set {item.partition('=')[0]}" in err and varied in err
    assert not out.exists()  # nothing ran


def test_set_on_a_key_a_variant_sets_is_refused_and_others_are_not(tmp_path):
    sweep = tmp_path / "tournament.yaml"
    sweep.write_text(yaml.safe_dump({
        "name": "tournament", "base": str(ROOT / "configs" / "lamp_hop_quick_scratch.yaml"), "vary": "tournament",
        "values": [{"label": f"t{n}", "set": {"gp.tournament_size": n}} for n in (2, 3)],
    }))
    with pytest.raises(ConfigError, match="varies gp.tournament_size"):
        run_sweep(sweep, tmp_path / "out", extra={"gp.tournament_size": 7})
    assert not (tmp_path / "out").exists()
    with pytest.raises(ConfigError, match="varies gp.population"):
        run_sweep(SMOKE, tmp_path / "out", extra={"gp.population": 30})

    paced = tmp_path / "pace.yaml"  # hop's pace, varied under its new name and overridden under its old one
    paced.write_text(yaml.safe_dump({"name": "pace", "base": str(ROOT / "configs" / "lamp_hop_quick_scratch.yaml"),
                                     "vary": "task.params.pace", "values": [0.1, 0.2]}))
    with pytest.raises(ConfigError, match="--set task.pace: the sweep varies task.params.pace"):
        run_sweep(paced, tmp_path / "out", extra={"task.pace": 0.3})
    assert not (tmp_path / "out").exists()


def test_a_finished_sweep_asked_for_another_config_says_so_before_running_anything(finished, tmp_path):
    before = snapshot(finished)
    err = one_line_error(sweep_cli(SMOKE, "--out", finished, "--set", "cases.count=3"))
    assert "4 run(s) here ran with another config" in err and "6/seed1: cases.count 2, now 3; and 3 more" in err
    assert "--force" in err and "another --out" in err and "already done" not in err
    assert snapshot(finished) == before  # neither done nor rerun: nothing written
    # what does not change results may change: the runs are done
    states = []
    run_sweep(SMOKE, finished, extra={"workers": 2}, on_run=lambda label, seed, state: states.append(state))
    assert states == ["done"] * 4


def test_force_reruns_the_runs_of_another_config_with_the_new_one(finished, tmp_path):
    out = tmp_path / "smoke"
    out.mkdir()
    for run in ("6", "12"):
        shutil.copytree(finished / run, out / run)
    states = []
    _, summary = run_sweep(SMOKE, out, extra={"cases.count": 3}, force=True,
                           on_run=lambda label, seed, state: states.append(state))
    assert states == ["start"] * 4
    assert luxogp.api.run_config(out / "6" / "seed2").cases.count == 3
    alone = tmp_path / "alone"
    _, fresh = run_sweep(SMOKE, alone, extra={"cases.count": 3})
    pd.testing.assert_frame_equal(summary.drop(columns="wall_s"), fresh.drop(columns="wall_s"))
    with pytest.raises(LuxoError, match=r"cases.count 3, now 2"):  # and now the other way round
        run_sweep(SMOKE, out)


def test_an_interrupted_run_of_another_config_is_not_restarted_from_scratch(tmp_path):
    out = tmp_path / "smoke"
    sweep, base = load_sweep(SMOKE)
    run_dir = out / "12" / "seed1"
    calls = []
    with pytest.raises(Interrupted):  # stopped after its second checkpoint, as Ctrl-C would
        luxogp.run(run_config(sweep, base, {"gp.population": 12}, 1), out=run_dir, base_dir=base.parent,
                   stop=lambda: calls.append(1) or len(calls) >= 2)
    checkpoint = (run_dir / "checkpoint.json").read_bytes()
    with pytest.raises(LuxoError, match=r"1 run\(s\) here .*12/seed1: cases.count 2, now 3.*--force"):
        run_sweep(SMOKE, out, extra={"cases.count": 3})
    assert (run_dir / "checkpoint.json").read_bytes() == checkpoint and not (out / "6").exists()
    states = []
    run_sweep(SMOKE, out, extra={"workers": 2}, on_run=lambda label, seed, state: states.append(state))
    assert sorted(states) == ["resume", "start", "start", "start"]  # its own config goes on where it stopped
