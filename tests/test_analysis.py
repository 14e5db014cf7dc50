"""evaluate, sweep and plot: on a tiny run and the smoke sweep."""

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
from helpers import tiny_config

import luxogp
from luxogp.analysis import evaluate, parse_goals
from luxogp.analysis.plots import plot_best_of_run, plot_sweep
from luxogp.errors import ConfigError, LuxoError
from luxogp.sweep import load_sweep, run_sweep

ROOT = Path(__file__).resolve().parent.parent
SMOKE = ROOT / "configs" / "sweeps" / "smoke.yaml"


def test_parse_goals():
    assert parse_goals("0.05:0.60:12") == pytest.approx([0.05 + i * 0.05 for i in range(12)])
    assert parse_goals("0.1,0.25") == [0.1, 0.25]
    for bad in ("0.1:x:3", "0.1:0.2:0", "a,b", "-0.1", "nan", ""):
        with pytest.raises(LuxoError):
            parse_goals(bad)


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("eval") / "run"
    luxogp.run(tiny_config(), out=out)
    return out


def test_evaluate_summarises_per_goal_rows(tiny_run):
    result = evaluate(tiny_run / "best_controller.sexp", [0.1, 0.2, 0.3])
    cases, s = result.cases, result.summary
    assert list(cases["goal"]) == [0.1, 0.2, 0.3]
    assert s["goals"] == 3
    assert s["mean_final_error_m"] == pytest.approx(cases["final_distance"].mean())
    assert s["hits"] == int(cases["hit"].sum())
    assert s["robust"] == (s["mean_final_error_m"] <= 0.03 and s["hits"] >= 1.5)
    # The same goal evaluated here and replayed gives the same row.
    again = luxogp.replay(tiny_run / "best_controller.sexp", [0.2], gait=True)
    pd.testing.assert_frame_equal(again.reset_index(drop=True), cases.iloc[[1]].reset_index(drop=True))


def test_evaluate_cli_writes_csv_plot_and_json(tiny_run, tmp_path):
    stem = tmp_path / "new" / "folder" / "held_out"  # made if missing
    proc = subprocess.run([sys.executable, "-m", "luxogp", "evaluate", str(tiny_run), "--goals", "0.1:0.5:5",
                           "--out", str(stem), "--json"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    data = json.loads(proc.stdout)
    assert data["summary"]["goals"] == 5 and len(data["goals"]) == 5
    assert (stem.parent / "held_out.csv").is_file() and (stem.parent / "held_out.png").is_file()
    (tmp_path / "file").write_text("")
    proc = subprocess.run([sys.executable, "-m", "luxogp", "evaluate", str(tiny_run), "--goals", "0.1",
                           "--out", str(tmp_path / "file" / "held_out")], capture_output=True, text=True)
    assert proc.returncode != 0 and "Traceback" not in proc.stderr
    assert "cannot make the output folder" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1


def test_smoke_sweep_runs_resumes_and_plots(tmp_path):
    out = tmp_path / "smoke"
    seen = []
    tidy, summary = run_sweep(SMOKE, out, on_run=lambda label, seed, state: seen.append((label, seed, state)))
    assert [s for *_, s in seen] == ["start"] * 4
    assert set(summary["value"]) == {"6", "12"} and set(summary["seed"]) == {1, 2}
    assert {"best_of_run_fitness", "best_hits", "examined_to_good", "wall_s", "simulated_s"} <= set(summary.columns)
    assert (summary["simulated_s"] > 0).all()
    assert (summary["simulated"] <= summary["individuals"]).all() and (summary["simulated"] > 0).all()
    assert set(tidy.columns) >= {"value", "seed", "generation", "individuals", "best_fitness"}
    assert len(tidy) == 4 * 3
    assert (out / "runs.csv").is_file() and (out / "summary.csv").is_file()
    # Started again: nothing re-runs, same tables.
    seen.clear()
    tidy2, summary2 = run_sweep(SMOKE, out, on_run=lambda label, seed, state: seen.append(state))
    assert seen == ["done"] * 4
    pd.testing.assert_frame_equal(summary.drop(columns="wall_s"), summary2.drop(columns="wall_s"))
    per_value = pd.read_csv(out / "by_value.csv")
    assert per_value["value"].tolist() == [6, 12] and per_value["seeds"].tolist() == [2, 2]
    assert (per_value["best_of_run_min"] <= per_value["best_of_run_median"]).all()
    assert "effort_99" in per_value.columns
    pairs = pd.read_csv(out / "compare.csv")  # two values with two seeds each: one exact test
    assert pairs[["first", "second", "seeds_first", "seeds_second"]].values.tolist() == [[6, 12, 2, 2]]
    assert 0 < pairs["p_fitness"].iloc[0] <= 1 and -1 <= pairs["delta"].iloc[0] <= 1
    tables = subprocess.run([sys.executable, str(ROOT / "tools" / "results_tables.py"), str(out)],
                            capture_output=True, text=True, check=True).stdout
    assert "### smoke (4 runs)" in tables and "| 6 vs 12 | 2 / 2 |" in tables
    paths = plot_sweep(out)
    assert {p.suffix for p in paths} == {".png", ".svg"} and all(p.stat().st_size > 1000 for p in paths)
    full = plot_sweep(out, column="best_final_fitness")
    assert [p.name for p in full] == ["fitness_best_final_fitness.png", "fitness_best_final_fitness.svg"]
    with pytest.raises(LuxoError, match="no log column 'nope'"):
        plot_sweep(out, column="nope")
    dots = plot_best_of_run(out)
    assert [p.name for p in dots] == ["best_of_run.png", "best_of_run.svg"]
    assert all(p.stat().st_size > 1000 for p in dots)
    # Every run's best controller on held-out goals: a row per run, the same numbers as one by one.
    proc = subprocess.run([sys.executable, "-m", "luxogp", "evaluate", str(out), "--goals", "0.1,0.3"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "of 4 runs meet the robustness target" in proc.stdout
    held = pd.read_csv(out / "heldout.csv")
    assert held[["value", "seed"]].values.tolist() == summary[["value", "seed"]].astype({"value": int}).values.tolist()
    one = evaluate(out / "12" / "seed2" / "best_controller.sexp", [0.1, 0.3]).summary
    row = held[(held["value"] == 12) & (held["seed"] == 2)].iloc[0]
    assert row["mean_final_error_m"] == one["mean_final_error_m"] and row["hits"] == one["hits"]
    assert (out / "heldout.png").stat().st_size > 1000
    tables = subprocess.run([sys.executable, str(ROOT / "tools" / "results_tables.py"), str(out)],
                            capture_output=True, text=True, check=True).stdout
    assert "runs meet the target):" in tables and "| 12 | 2 |" in tables


def test_sweep_seeds_reproduce_plain_runs(tmp_path):
    out = tmp_path / "smoke"
    _, summary = run_sweep(SMOKE, out)
    sweep, base = load_sweep(SMOKE)
    cfg = luxogp.load_config(base, overrides={**sweep.set, "gp.population": 12, "seed": 2, "export.enabled": False})
    plain = luxogp.run(cfg, write=False)
    row = summary[(summary["value"] == "12") & (summary["seed"] == 2)].iloc[0]
    assert row["best_of_run_fitness"] == pytest.approx(plain.log["best_final_fitness"].min(), abs=0)


@pytest.mark.parametrize(("text", "message"), [
    ("base: ../lamp_hop_quick_scratch.yaml\nvary: gp.population\nvalues: [5]\nseedz: [1]\n", "seedz"),
    ("base: ../lamp_hop_quick_scratch.yaml\nvary: gp.population\nvalues: []\n", "values"),
    ("base: ../lamp_hop_quick_scratch.yaml\nvary: gp.populaton\nvalues: [5]\n", "gp.populaton"),
    ("base: ../lamp_hop_quick_scratch.yaml\nvary: gp.population\nvalues: [-5]\n", "gp.population"),
    ("base: ../missing.yaml\nvary: gp.population\nvalues: [5]\n", "no such file"),
    ("base: ../lamp_hop_quick_scratch.yaml\nvary: gp.population\nvalues: [5]\nheldout: '0.05:0.6'\n",
     "heldout: expects LOW:HIGH:N"),
    ("base: ../lamp_hop_quick_scratch.yaml\nvary: gp.population\nvalues: [5]\nheldout: '0.1,nan'\n",
     "heldout: must give"),
])
def test_bad_sweep_files(tmp_path, text, message):
    folder = tmp_path / "sweeps"
    folder.mkdir()
    base = "lamp_hop_quick_scratch.yaml"
    (tmp_path / base).write_text((ROOT / "configs" / base).read_text())
    path = folder / "bad.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError) as info:
        load_sweep(path)
    assert message in str(info.value)


@pytest.mark.parametrize("path", sorted((ROOT / "configs" / "sweeps").glob("*.yaml")), ids=lambda p: p.stem)
def test_shipped_sweeps_validate(path):
    sweep, _ = load_sweep(path)
    assert sweep.variants()


def test_plot_without_runs_is_a_clear_error(tmp_path):
    with pytest.raises(LuxoError, match="no summary.csv"):
        plot_best_of_run(tmp_path)
    with pytest.raises(LuxoError, match="no runs.csv"):
        plot_sweep(tmp_path)


def test_interrupted_sweep_run_resumes_from_its_checkpoint(tmp_path):
    from luxogp.errors import Interrupted
    from luxogp.sweep import run_config

    out = tmp_path / "smoke"
    _, first = run_sweep(SMOKE, out)
    # Run one of them again, stopped after its second checkpoint, as Ctrl-C would.
    sweep, base = load_sweep(SMOKE)
    run_dir = out / "12" / "seed1"
    calls = []
    with pytest.raises(Interrupted):
        luxogp.run(run_config(sweep, base, {"gp.population": 12}, 1), out=run_dir, force=True,
                   base_dir=base.parent, stop=lambda: calls.append(1) or len(calls) >= 2)
    assert not (run_dir / "best_controller.sexp").exists() and (run_dir / "checkpoint.json").exists()
    states = []
    _, again = run_sweep(SMOKE, out, on_run=lambda label, seed, state: states.append(state))
    assert sorted(states) == ["done", "done", "done", "resume"]
    pd.testing.assert_frame_equal(first.drop(columns="wall_s"), again.drop(columns="wall_s"))


def test_ctrl_c_stops_a_sweep_cleanly_and_it_goes_on(tmp_path):
    import signal
    import time

    out = tmp_path / "smoke"
    cmd = [sys.executable, "-m", "luxogp", "sweep", str(SMOKE), "--out", str(out), "--set", "gp.generations=3"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while not list(out.glob("*/seed*/checkpoint.json")) and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "Go on with: luxogp sweep" in err and "Traceback" not in err
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, again.stderr
    assert "resuming from its checkpoint" in again.stderr or "already done" in again.stderr
    assert len(pd.read_csv(out / "summary.csv")) == 4


def test_evaluate_with_another_allotment():
    controller = ROOT / "docs" / "results" / "tuned_seed1.sexp"
    goals = [0.1, 0.3]
    same = evaluate(controller, goals, duration=3.0).cases
    pd.testing.assert_frame_equal(same, evaluate(controller, goals).cases)
    longer = evaluate(controller, goals, duration=3.5).cases
    assert not longer["final_distance"].equals(same["final_distance"])
    with pytest.raises(LuxoError, match="outside 0.01–60 s"):
        evaluate(controller, goals, duration=0.0)


def test_a_run_claimed_by_a_live_process_is_left_to_it_and_a_stale_claim_is_taken_over(tmp_path):
    import os
    import socket

    out = tmp_path / "smoke"
    claims = out / ".claims"
    claims.mkdir(parents=True)
    live = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(120)"])
    gone = subprocess.Popen([sys.executable, "-c", "pass"])
    gone.wait()
    host = socket.gethostname()
    try:
        (claims / "6__seed1").write_text(f"{host} {live.pid}\n")
        (claims / "6__seed2").write_text(f"{host} {gone.pid}\n")  # its process ended: stale
        (claims / "12__seed1").write_text(f"elsewhere.example {os.getpid()}\n")  # another machine's
        states = {}
        _, summary = run_sweep(SMOKE, out, on_run=lambda label, seed, state: states.update({(label, seed): state}))
    finally:
        live.kill()
        live.wait()
    assert states == {("6", 1): "taken", ("6", 2): "start", ("12", 1): "taken", ("12", 2): "start"}
    assert sorted(zip(summary["value"], summary["seed"])) == [("12", 2), ("6", 2)]
    assert not (out / "6" / "seed1").exists()
    # The stale claim was taken over and released; the others are untouched.
    assert sorted(p.name for p in claims.iterdir()) == ["12__seed1", "6__seed1"]


def test_two_sweep_processes_share_one_folder_and_run_each_run_once(tmp_path):
    out = tmp_path / "smoke"
    cmd = [sys.executable, "-m", "luxogp", "sweep", str(SMOKE), "--out", str(out), "--quiet"]
    procs = [subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for _ in range(2)]
    errs = [p.communicate(timeout=300)[1] for p in procs]
    assert [p.returncode for p in procs] == [0, 0], errs
    assert sum(err.count(": running") for err in errs) == 4, errs  # no run started twice
    assert (out / "report.html").is_file() and (out / "6" / "seed1" / "report.html").is_file()
    _, summary = run_sweep(SMOKE, out)  # every run done: nothing runs, the tables are whole
    assert len(summary) == 4 and not list((out / ".claims").iterdir())
    alone = tmp_path / "alone"
    _, single = run_sweep(SMOKE, alone)
    pd.testing.assert_frame_equal(summary.drop(columns="wall_s"), single.drop(columns="wall_s"))


def test_sweep_cli_says_which_runs_another_machine_holds(tmp_path):
    out = tmp_path / "smoke"
    claims = out / ".claims"
    claims.mkdir(parents=True)
    for name in ("6__seed1", "6__seed2", "12__seed1", "12__seed2"):
        (claims / name).write_text("elsewhere.example 4242\n")
    proc = subprocess.run([sys.executable, "-m", "luxogp", "sweep", str(SMOKE), "--out", str(out), "--quiet"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "no finished runs yet" in proc.stdout and "Traceback" not in proc.stderr
    assert "4 run(s) are under way in another process" in proc.stderr
    assert proc.stderr.count("under way in another process, left to it") == 4
    for command in (["evaluate", str(out)], ["plot", str(out)], ["plot", str(out), "--best-of-run"]):
        proc = subprocess.run([sys.executable, "-m", "luxogp", *command], capture_output=True, text=True, timeout=120)
        assert proc.returncode == 2 and "has no finished runs" in proc.stderr, proc.stderr
        assert "Traceback" not in proc.stderr and len(proc.stderr.strip().splitlines()) == 1


def test_evaluate_sweep_names_finished_runs_its_summary_does_not_list(tmp_path):
    out = tmp_path / "smoke"
    run_sweep(SMOKE, out)
    summary = pd.read_csv(out / "summary.csv")
    summary[summary["seed"] == 1].to_csv(out / "summary.csv", index=False)  # as if seed 2 finished later
    proc = subprocess.run([sys.executable, "-m", "luxogp", "evaluate", str(out), "--goals", "0.2"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "2 finished run(s) are not in its summary.csv yet (12/seed2, 6/seed2)" in proc.stderr
    assert len(pd.read_csv(out / "heldout.csv")) == 2
    proc = subprocess.run([sys.executable, "-m", "luxogp", "plot", str(out), "--best-of-run"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0 and "then plot again" in proc.stderr, proc.stderr


def test_simulated_seconds_count_every_case_the_run_simulated(tmp_path):
    from luxogp.sweep import simulated_seconds

    # validation and tuning cases are simulated too: the journal holds them all
    cfg = tiny_config(**{"task.rest_time": 0.25, "cases.count": 4, "cases.validation": 2, "gp.tune_top": 1,
                         "gp.tune_simulations": 24, "gp.max_simulations": 400})
    result = luxogp.run(cfg, tmp_path / "run")
    spent = int(result.log["simulations"].sum())
    assert spent > 0
    assert simulated_seconds(tmp_path / "run") == pytest.approx(spent * (0.6 + 0.25))


def test_simulated_seconds_give_a_paced_case_its_own_allotment(tmp_path):
    from luxogp.config import dump_config
    from luxogp.sweep import simulated_seconds

    folder = tmp_path / "run"
    folder.mkdir()
    assert simulated_seconds(folder) is None  # no journal: a table from before runs kept one
    cfg = tiny_config(**{"task.duration": 3.0, "task.rest_time": 1.0, "task.pace": 0.1})
    (folder / "config.yaml").write_text(dump_config(cfg))
    nan = "nan"
    lines = [["a", [[0.05, 1, 0, nan], [0.45, 1, 0, nan]]], ["b", [[0.6, 1, 0, nan]]], ""]
    (folder / "cache.jsonl").write_text("\n".join(json.dumps(x) for x in lines[:-1]) + "\n")
    # 3 s + 1 (near goal: the duration), 4.5 s + 1, 6 s + 1
    assert simulated_seconds(folder) == pytest.approx(4.0 + 5.5 + 7.0)


def test_a_sweep_with_heldout_goals_scores_each_run_as_it_finishes(tmp_path):
    from luxogp.sweep import HELDOUT

    spec = "0.1:0.3:3"
    sweep_file = tmp_path / "held.yaml"
    base = "lamp_hop_quick_scratch.yaml"
    smoke = SMOKE.read_text().replace(f"../{base}", str(ROOT / "configs" / base))
    sweep_file.write_text(smoke + f"heldout: '{spec}'\n")
    out = tmp_path / "held"
    seen = []

    def on_run(label, seed, state):  # what the sweep folder holds when each run starts
        held = out / "heldout.csv"
        seen.append((state, len(pd.read_csv(out / "summary.csv")) if (out / "summary.csv").is_file() else 0,
                     len(pd.read_csv(held)) if held.is_file() else 0))

    _, summary = run_sweep(sweep_file, out, on_run=on_run)
    # the tables follow the runs: nothing finished is lost when a sweep stops early
    assert seen == [("start", 0, 0), ("start", 1, 1), ("start", 2, 2), ("start", 3, 3)]
    first = out / "6" / "seed1"
    assert {f"{HELDOUT}.csv", f"{HELDOUT}.png", f"{HELDOUT}.json"} <= {p.name for p in first.iterdir()}
    assert len(pd.read_csv(first / f"{HELDOUT}.csv")) == 3
    held = pd.read_csv(out / "heldout.csv")
    assert held[["value", "seed"]].values.tolist() == summary[["value", "seed"]].astype({"value": int}).values.tolist()
    assert (out / "heldout.png").stat().st_size > 1000
    # the same table luxogp evaluate writes for the sweep folder
    proc = subprocess.run([sys.executable, "-m", "luxogp", "evaluate", str(out), "--goals", spec,
                           "--out", str(tmp_path / "again")], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    pd.testing.assert_frame_equal(held, pd.read_csv(tmp_path / "again.csv"))
    # run again: nothing is run or scored again
    stamp = (first / f"{HELDOUT}.json").stat().st_mtime_ns
    seen.clear()
    run_sweep(sweep_file, out, on_run=on_run)
    assert [state for state, *_ in seen] == ["done"] * 4
    assert (first / f"{HELDOUT}.json").stat().st_mtime_ns == stamp
    # other goals for the finished sweep: its runs are scored on them, not run again
    sweep_file.write_text(smoke + "heldout: '0.2,0.4'\n")
    seen.clear()
    run_sweep(sweep_file, out, on_run=on_run)
    assert [state for state, *_ in seen] == ["done"] * 4
    again = pd.read_csv(out / "heldout.csv")
    assert len(again) == 4 and (again["goals"] == 2).all()
    one = evaluate(first / "best_controller.sexp", [0.2, 0.4]).summary
    row = again[(again["value"] == 6) & (again["seed"] == 1)].iloc[0]
    assert row["mean_final_error_m"] == one["mean_final_error_m"] and row["within_tolerance_at_end"] == one[
        "within_tolerance_at_end"]
