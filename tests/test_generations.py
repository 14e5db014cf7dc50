"""Each generation's best, kept by the run for the report's slider, and what a runs list reads of a run."""

from __future__ import annotations

import shutil

import pandas as pd
import pytest
from export_helpers import gltf_reports, load_gltf
from report_helpers import add_generation, running_copy

from luxogp.export.generations import kept_generations, middle_case
from luxogp.gp.io import read_controller
from luxogp.report.folder import read_run, sweep_of
from luxogp.results.folder import GENERATIONS_GLB


def test_the_run_keeps_each_generations_best_when_it_changed(demo_run):
    kept = kept_generations(demo_run)
    log = pd.read_csv(demo_run / "log.csv")
    assert kept and kept[0][0] == 0, "generation 0's best is always kept"
    assert {g for g, _ in kept} <= set(log["generation"])
    trees = [read_controller(path).trees for _, path in kept]  # the strict parser reads every one
    assert all(a != b for a, b in zip(trees, trees[1:], strict=False)), "a kept best repeats the one before"
    last = read_controller(kept[-1][1])
    assert last.meta["origin"]["generation"] == kept[-1][0]
    assert last.meta["origin"]["fitness"] == pytest.approx(float(log.set_index("generation").loc[kept[-1][0],
                                                                                                 "best_final_fitness"]))


def test_generations_glb_has_a_clip_per_kept_generation_on_the_middle_case(demo_run):
    doc, _ = load_gltf(demo_run / GENERATIONS_GLB)
    kept = kept_generations(demo_run)
    assert [a["name"] for a in doc["animations"]] == [f"generation {g}" for g, _ in kept]
    goals = pd.read_csv(demo_run / "best_cases.csv")["goal"].tolist()
    assert [a["extras"]["goal"] for a in doc["animations"]] == pytest.approx([middle_case(goals)] * len(kept))
    best, _ = load_gltf(demo_run / "best_motion.glb")
    assert [n["name"] for n in doc["nodes"]] == [n["name"] for n in best["nodes"]], \
        "the viewer plays these clips on the best motion's nodes"
    report = gltf_reports([demo_run / GENERATIONS_GLB])[0]
    assert report["numErrors"] == 0 and report["numWarnings"] == 0, report["messages"]


def test_middle_case_of_distances_and_of_cases_with_several_parameters():
    assert middle_case([0.4, 0.1, 0.25]) == 0.25
    assert middle_case([0.3, 0.1, 0.2, 0.4]) == 0.3
    assert tuple(middle_case([(0.3, 45.0), (0.1, 0.0), (0.2, -30.0)])) == (0.2, -30.0)


def test_a_run_folder_without_kept_generations_shows_no_slider(demo_run, tmp_path):
    from luxogp.report.page import run_page

    run = tmp_path / "old"
    shutil.copytree(demo_run, run)
    (run / GENERATIONS_GLB).unlink()
    html = run_page(read_run(run))
    assert '"generations":null' in html and 'id="evolution" class="controls" hidden' in html


def test_log_columns_add_the_wall_time_so_far(demo_run):
    log = pd.read_csv(demo_run / "log.csv")
    columns = read_run(demo_run).log_columns()
    assert columns["elapsed_s"] == pytest.approx(log["wall_s"].cumsum().tolist(), abs=1e-3)
    assert {"distinct", "mean_size", "generation", "individuals"} <= set(columns)


def test_a_running_runs_pace_eta_and_simulations_a_second(demo_run, tmp_path):
    run = running_copy(demo_run, tmp_path / "running")
    log = pd.read_csv(run / "log.csv")
    pace = read_run(run).pace()
    assert pace["sims_per_s"] == pytest.approx(log["simulations"].sum() / log["wall_s"].sum())
    last = int(pd.read_csv(demo_run / "log.csv")["generation"].iloc[-1])
    assert pace["eta_s"] == pytest.approx((last - 0) * log["wall_s"].mean())
    add_generation(run)
    assert read_run(run).pace()["eta_s"] == pytest.approx(0.0)  # the last generation is done
    assert read_run(demo_run).pace()["eta_s"] is None  # a finished run has nothing left


def test_a_runs_settings_and_its_sweep(demo_run, tmp_path):
    sweep = tmp_path / "runs" / "sweep"
    run = sweep / "gp.population=16" / "seed1"
    shutil.copytree(demo_run, run)
    (sweep / "summary.csv").write_text("order,value,seed\n")
    facts = read_run(run).facts()
    assert facts["sweep_depth"] == 2 and facts["motion"] is True
    assert facts["settings"]["population"] == 16 and facts["settings"]["task"] == "hop_flight"
    assert sweep_of(run) == sweep
    assert sweep_of(run, root=sweep / "gp.population=16") is None, "never above the folder served"
    assert read_run(demo_run).facts()["sweep_depth"] is None


def test_a_runs_settings_leave_out_what_json_or_a_list_cannot_show(demo_run, tmp_path):
    from luxogp.report.page import run_page

    run = tmp_path / "odd"
    shutil.copytree(demo_run, run)
    text = (run / "config.yaml").read_text()
    (run / "config.yaml").write_text(text.replace("seed: 1\n", "seed: .inf\n"))
    folder = read_run(run)
    settings = folder.settings()
    assert "seed" not in settings and settings["backend"] == "mujoco" and settings["population"] == 16
    html = run_page(folder)  # json.dumps(allow_nan=False) would raise on an infinite seed
    assert "seed <b>" not in html
    # a section that is not a mapping: the folder is unreadable, with its reason, and the page still renders
    (run / "config.yaml").write_text(text.replace("\nsim:\n", "\nsim_old:\n") + "sim: [1, 2]\n")
    folder = read_run(run)
    assert folder.state == "unreadable" and folder.settings() == {"task": "hop", "backend": "pybullet"}
    assert "config.yaml: sim is not a mapping" in run_page(folder)


def test_a_runs_page_links_to_its_sweep_from_disk_and_served(demo_run, tmp_path):
    from luxogp.report.page import run_page

    sweep = tmp_path / "sweep"
    run = sweep / "a" / "seed1"
    shutil.copytree(demo_run, run)
    (sweep / "summary.csv").write_text("order,value,seed\n")
    assert 'id="sweep-link" href="../../report.html"' in run_page(read_run(run))
    assert 'id="sweep-link" href="../../"' in run_page(read_run(run), live="/api/state/sweep/a/seed1")
    assert 'id="sweep-link"' not in run_page(read_run(demo_run))
    served_below = run_page(read_run(run), live="/api/state/seed1")  # `luxogp serve sweep/a`: the sweep is above
    assert 'id="sweep-link"' not in served_below and "sweep" not in served_below.split("<main>")[0].split("<h1>")[1]


class _Best:
    """A stand-in for a generation's best individual: its key and its trees."""

    def __init__(self, trees, key: str):
        self.trees, self._key = trees, key

    def key(self) -> str:
        return self._key

    def tokens(self):
        return self.trees


def test_a_resumed_run_does_not_keep_its_last_kept_best_twice(demo_run, tmp_path):
    from types import SimpleNamespace

    from luxogp.export.generations import KeepGenerationBests

    run = tmp_path / "resumed"
    shutil.copytree(demo_run, run)
    (last_generation, path), = kept_generations(run)[-1:]
    kept = read_controller(path)
    hook = KeepGenerationBests(run, kept.joints, kept.terminals, kept.meta)  # as after --resume
    same = SimpleNamespace(generation=last_generation + 1, best=_Best(kept.trees, "same"), best_final_fitness=1.0)
    hook(same, [])
    assert [g for g, _ in kept_generations(run)][-1] == last_generation, "the same best kept again"
    other = tuple(reversed(kept.trees)) if len(kept.trees) > 1 else (kept.trees[0][:1],)
    hook(SimpleNamespace(generation=last_generation + 2, best=_Best(other, "other"), best_final_fitness=0.5), [])
    assert [g for g, _ in kept_generations(run)][-1] == last_generation + 2
    assert read_controller(run / "generations" / f"gen{last_generation + 2:04d}.sexp").meta["origin"]["fitness"] == 0.5


def test_a_served_page_of_an_interrupted_run_does_not_tell_where_the_runs_folder_is(demo_run, tmp_path):
    from luxogp.report.page import run_page

    run = tmp_path / "stopped"
    shutil.copytree(demo_run, run)
    for name in ("best_controller.sexp", "best_motion.glb"):
        (run / name).unlink()
    assert read_run(run).state == "interrupted"
    assert str(tmp_path) not in run_page(read_run(run), live="/api/state/stopped")
    assert f"--resume {run}</code>" in run_page(read_run(run))  # from disk: the path to paste
