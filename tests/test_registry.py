"""The registries: names, did-you-mean, entry-point plugins loaded lazily, ``luxogp list``."""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from helpers import ROOT, tiny_config

import luxogp
from luxogp import registry
from luxogp.api import resume_run
from luxogp.character import available_characters, load_character, resolve_character
from luxogp.config import TaskConfig, load_config
from luxogp.errors import CharacterError, ConfigError, Interrupted
from luxogp.registry import REGISTRIES, RegistryError
from luxogp.tasks.fitness import Layout
from luxogp.tasks.hop import CASE_COLUMNS

PLUGINS = ROOT / "tests" / "plugins"


def cli(*args, env_extra=None, cwd=None):
    env = {**os.environ, **(env_extra or {})}
    return subprocess.run([sys.executable, "-m", "luxogp", *args], capture_output=True, text=True, env=env,
                          cwd=cwd, timeout=120)


# --------------------------------------------------------------------------- names


def test_every_kind_has_its_builtins_with_a_description():
    expected = {"tasks": {"hop", "goal_in_plane", "keyframes", "limbo", "hop_flight"},
                "terms": {"early", "still", "fall", "neutral", "keys", "pole", "chatter", "shuffle", "apex", "landings",
                              "airtime"},
                "selections": {"tournament", "proportionate", "lexicase"}, "phases": {"sqrt", "linear", "constant"},
                "samplers": {"poisson", "stratified"}, "backends": {"pybullet", "mujoco"},
                "exporters": {"usda", "usdc", "usdz", "glb", "gltf", "bvh", "gif", "png"}}
    for kind, names in expected.items():
        entries = registry.task_terms() if kind == "terms" else REGISTRIES[kind].entries()
        builtins = {e.name for e in entries if e.origin == "luxogp"}
        assert builtins == names, kind
        for name in names:
            entry = {e.name: e for e in entries}[name]
            assert entry.description and "\n" not in entry.description
            assert entry.load() is not None  # every target imports
    assert "lamp" in {e.name for e in available_characters().values()}


def test_an_unknown_name_lists_the_known_ones_with_a_did_you_mean():
    with pytest.raises(RegistryError, match=r"unknown selection method 'lexicas' \(known: .*lexicase.*\); "
                                            r"did you mean 'lexicase'\?"):
        registry.selections.get("lexicas")
    with pytest.raises(RegistryError, match="did you mean 'tasks'"):
        registry.registry("taks")


@pytest.mark.parametrize(("key", "value", "message"), [
    # the known names are what is registered: an installed plugin adds its own
    ("task.name", "hopp", ("task.name: unknown task 'hopp' (known: ",
                           "goal_in_plane, hop, hop_flight, keyframes, limbo", "); did you mean 'hop'?")),
    ("sim.backend", "bullet", ("sim.backend: unknown physics backend 'bullet' (known: ", "mujoco, pybullet")),
    ("gp.selection", "tournamnet", "did you mean 'tournament'?"),
    ("fitness.phase", "sqr", "did you mean 'sqrt'?"),
    ("cases.sampling", "stratify", "did you mean 'stratified'?"),
    ("export.formats", ["glbb"], "export.formats.0: unknown exporter 'glbb'"),
])
def test_the_config_is_validated_against_the_registries(key, value, message):
    with pytest.raises(ConfigError) as err:
        tiny_config(**{key: value})
    for part in (message,) if isinstance(message, str) else message:
        assert part in str(err.value)
    assert "\n" not in str(err.value) and "Value error" not in str(err.value)


def test_a_name_registered_twice_by_different_origins_is_an_error(clean_registries):
    with registry.registering_as("someone-else"):
        with pytest.raises(RegistryError, match="'tournament' is registered twice: by luxogp and by someone-else"):
            registry.selections.register("tournament", "elsewhere:select")
        registry.selections.register("mine", "elsewhere:select", "a selection method\nwith a long story")
    assert registry.selections.entry("mine").description == "a selection method"
    with pytest.raises(RegistryError, match=r"selection method 'mine' \(someone-else\) cannot be loaded from "
                                            r"elsewhere:select"):
        registry.selections.get("mine")


# --------------------------------------------------------------------------- entry-point plugins


def test_plugins_are_not_loaded_on_import():
    code = ("import sys, luxogp, luxogp.config, luxogp.registry as r; "
            "print(r._loaded, 'luxogp_testplugin' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60,
                         env={**os.environ, "PYTHONPATH": str(PLUGINS)})
    assert out.stdout.split() == ["False", "False"], out.stderr


def test_luxogp_list_shows_a_plugin_with_its_origin():
    out = cli("list", env_extra={"PYTHONPATH": str(PLUGINS)})
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    for kind in REGISTRIES:
        assert f"{kind}:" in lines
    assert any(line.split()[:1] == ["stick"] and "[luxogp-testplugin]" in line for line in lines)
    assert any(line.split()[:1] == ["stick_hop"] and "[luxogp-testplugin]" in line for line in lines)
    assert any(line.split()[:1] == ["uniform"] and "[luxogp-testplugin]" in line for line in lines)
    one = cli("list", "tasks", env_extra={"PYTHONPATH": str(PLUGINS)})
    names = [line.split()[0] for line in one.stdout.splitlines() if line.strip()]
    assert {"hop", "goal_in_plane"} <= set(names) and "stick" not in one.stdout.split()
    bad = cli("list", "taks")
    assert bad.returncode == 2 and "invalid choice: 'taks'" in bad.stderr


def test_a_run_uses_a_plugins_character_task_selection_and_phase(test_plugin, tmp_path):
    settings = {"character": "stick", "task.name": "stick_hop", "gp.selection": "uniform", "fitness.phase": "half"}
    one = luxogp.run(tiny_config(**settings), out=tmp_path / "one")
    assert (one.log["phase"] == 0.5).all()
    text = (tmp_path / "one" / "best_controller.sexp").read_text()
    assert '(character "stick")' in text and '(name "stick_hop")' in text and "(terminals t a0 s0" in text
    two = luxogp.run(tiny_config(workers=2, **settings), out=tmp_path / "two")  # the workers find it too
    pd.testing.assert_frame_equal(one.log.drop(columns="wall_s"), two.log.drop(columns="wall_s"), check_exact=True)
    assert len(one.controller.trees) == 1  # one tree: the stick has one actuated joint


def test_a_plugin_that_fails_is_one_line_naming_it(clean_registries, tmp_path, monkeypatch):
    dist = tmp_path / "broken_plugin-1.0.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: broken-plugin\nVersion: 1.0\n")
    (dist / "entry_points.txt").write_text("[luxogp.plugins]\nbroken = broken_plugin:register\n")
    (tmp_path / "broken_plugin.py").write_text("def register():\n    raise RuntimeError('no licence file')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.raises(RegistryError, match="plugin 'broken' of broken-plugin failed to register: "
                                            "RuntimeError: no licence file"):
        registry.load_plugins(force=True)
    sys.modules.pop("broken_plugin", None)
    out = cli("list", env_extra={"PYTHONPATH": str(tmp_path)})
    assert out.returncode == 2  # the built-ins are still listed, and the broken plugin said once at the end
    assert "  hop " in out.stdout and "  lamp " in out.stdout and "  tournament " in out.stdout
    assert out.stderr == ("luxogp: error: plugin 'broken' of broken-plugin failed to register: "
                          "RuntimeError: no licence file\n")
    assert cli("check", str(ROOT / "configs" / "lamp_hop_quick.yaml"), env_extra={"PYTHONPATH": str(tmp_path)}
               ).returncode == 0  # built-in names never read the entry points
    (tmp_path / "broken_plugin.py").write_text("import not_a_module_anywhere\n")
    with pytest.raises(RegistryError, match="plugin 'broken' of broken-plugin cannot be imported"):
        registry.load_plugins(force=True)
    with pytest.raises(RegistryError, match="cannot be imported"):  # said again each time plugins are needed
        registry.tasks.entries()
    with registry.tolerating() as broken:  # but what works is still there
        assert "hop" in registry.tasks.names() and len(broken) == 1
    sys.modules.pop("broken_plugin", None)
    out = cli("list", "tasks", env_extra={"PYTHONPATH": str(tmp_path)})
    assert out.returncode == 2 and "  hop " in out.stdout and "cannot be imported" in out.stderr


# --------------------------------------------------------------------------- characters by name


def test_characters_are_found_on_the_character_path(tmp_path, monkeypatch):
    shelf = tmp_path / "shelf"
    shutil.copytree(ROOT / "characters" / "lamp", shelf / "lamp2")
    with pytest.raises(CharacterError, match=r"no character 'lamp2' \(known: [a-z0-9_, ]*\blamp\b"):
        resolve_character("lamp2")
    monkeypatch.setenv("LUXOGP_CHARACTER_PATH", os.pathsep.join([str(tmp_path / "nowhere"), str(shelf)]))
    assert resolve_character("lamp2") == shelf / "lamp2" / "character.yaml"
    assert load_character("lamp2").n_joints == 3
    out = cli("list", "characters", env_extra={"LUXOGP_CHARACTER_PATH": str(shelf)})
    names = [line.split()[0] for line in out.stdout.splitlines()]
    assert "lamp2" in names and names == sorted(names) and "lamp" in names
    with pytest.raises(CharacterError, match="did you mean 'lamp'"):
        resolve_character("lamb")


def test_a_path_still_names_a_character(tmp_path):
    folder = tmp_path / "my lamp"
    shutil.copytree(ROOT / "characters" / "lamp", folder)
    assert resolve_character(str(folder)) == folder / "character.yaml"
    assert Path(resolve_character(str(folder / "character.yaml"))).name == "character.yaml"


def test_the_plugins_character_and_task_keep_the_contract(test_plugin):
    from test_contracts import simulate

    a = simulate("stick", TaskConfig(name="stick_hop", duration=0.8), "pybullet", (0.1, 0.3))
    b = simulate("stick", TaskConfig(name="stick_hop", duration=0.8), "pybullet", (0.1, 0.3))
    known = [i for i, c in enumerate(CASE_COLUMNS) if c != "time_to_goal"]  # NaN when the goal was not met
    assert a.tobytes() == b.tobytes() and np.isfinite(a[:, known]).all()


def test_a_plain_python_task_with_its_own_term_runs_and_is_listed(test_plugin, tmp_path):
    settings = {"task.name": "reach", "fitness.weights": {"tilt": 2.0}}
    one = luxogp.run(tiny_config(**settings), out=tmp_path / "one")
    two = luxogp.run(tiny_config(workers=2, **settings), out=tmp_path / "two")
    pd.testing.assert_frame_equal(one.log.drop(columns="wall_s"), two.log.drop(columns="wall_s"), check_exact=True)
    cases = pd.read_csv(tmp_path / "one" / "best_cases.csv")
    assert list(cases.columns[:8]) == ["goal", "final_distance", "hit", "main", "failed", "end_speed", "fall", "tilt"]
    assert np.isfinite(cases["tilt"]).all() and (cases["tilt"] >= 0).all()
    assert "(weights\n      (fall 1.0)\n      (tilt 2.0))" in (tmp_path / "one" / "best_controller.sexp").read_text()
    with pytest.raises(ConfigError, match="task 'reach' has no style term 'early'"):
        tiny_config(**{"task.name": "reach", "fitness.weights": {"early": 1.0}})
    out = cli("list", "terms", env_extra={"PYTHONPATH": str(PLUGINS)})
    assert any(line.split()[:1] == ["tilt"] and "[luxogp-testplugin]" in line for line in out.stdout.splitlines())


def test_a_task_whose_cases_all_take_the_same_time_refuses_a_pace(test_plugin):
    # pace is hop's own parameter: a task not built on hop says it does not read it, under either spelling
    for key in ("task.params.pace", "task.pace"):
        with pytest.raises(ConfigError, match="task.params.pace: task 'reach' does not read it"):
            tiny_config(**{"task.name": "reach", key: 0.1})
    reach = tiny_config(**{"task.name": "reach"}).task
    assert reach.allotment(5.0) == reach.allotment(0.1) == reach.duration  # every case the duration


def test_a_task_whose_cases_have_two_parameters_runs_resumes_and_exports(test_plugin, tmp_path):
    settings = {"task.name": "reach_aside", "cases.validation": 2, "export.enabled": True, "export.preview": False}
    luxogp.run(tiny_config(**settings), out=tmp_path / "one")
    cases = pd.read_csv(tmp_path / "one" / "best_cases.csv")
    assert list(cases.columns[:2]) == ["goal", "side"] and cases["side"].abs().max() <= 0.1
    assert len(set(zip(cases["goal"], cases["side"], strict=True))) == 2  # two cases, each its own cache entry
    stopped = tmp_path / "stopped"
    calls = iter(range(100))
    with pytest.raises(Interrupted):
        luxogp.run(tiny_config(**settings), out=stopped, stop=lambda: next(calls) == 1)
    resume_run(stopped)
    for name in ("best_controller.sexp", "best_cases.csv", "cache.jsonl"):
        assert (tmp_path / "one" / name).read_bytes() == (stopped / name).read_bytes(), name
    clips = sorted(p.name for p in (tmp_path / "one").glob("best_motion_reach_*.usda"))
    assert len(clips) == 2 and all(re.fullmatch(r"best_motion_reach_0\.\d{3}m_[+-]0\.\d{3}m\.usda", c) for c in clips)
    from luxogp.export.motion import record_motions

    ctx = luxogp.load_controller(tmp_path / "one" / "best_controller.sexp")
    case = (float(cases["goal"].iloc[0]), float(cases["side"].iloc[0]))
    (motion,) = record_motions(ctx, [case], fps=12)
    x0, y0, _ = ctx.character.start_position
    assert motion.goal_point == (x0 + case[0], y0 + case[1], 0.0)
    assert motion.goal == math.hypot(case[0], case[1]) and motion.name == f"reach_{case[0]:.3f}m_{case[1]:+.3f}m"


def test_a_task_brings_its_own_parameter_model(test_plugin, tmp_path):
    cfg = tiny_config(**{"task.name": "reach_aside", "task.params": {"side_range": 0.02}})
    assert cfg.task.params == {"side_range": 0.02}
    assert tiny_config(**{"task.name": "reach_aside"}).task.params == {"side_range": 0.1}  # the model's default
    run = luxogp.run(cfg, out=tmp_path / "narrow")
    assert run.best_cases["side"].abs().max() <= 0.02
    assert "(params\n      (side_range 0.02))" in (tmp_path / "narrow" / "best_controller.sexp").read_text()
    with pytest.raises(ConfigError, match=r"task\.params\.side_rang: unknown key \(did you mean "
                                          r"'task\.params\.side_range'\?\) \(task 'reach_aside'\)$"):
        tiny_config(**{"task.name": "reach_aside", "task.params": {"side_rang": 0.02}})
    with pytest.raises(ConfigError, match=r"task\.params\.side_range: Input should be less than or equal to 0\.5"):
        tiny_config(**{"task.name": "reach_aside", "task.params": {"side_range": 2}})
    with pytest.raises(ConfigError, match=r"task\.params\.side_range: unknown key \(task 'hop'\)$"):
        tiny_config(**{"task.params": {"side_range": 0.02}})


def test_a_misspelt_plugin_target_is_found_by_check_before_a_run(clean_registries, tmp_path):
    from luxogp.api import check_config

    with registry.registering_as("a-plugin"):
        registry.selections.register("typo", "luxogp.search.selection:tournamnet",
                                     "a selection whose target is misspelt")
        registry.phases.register("gone", "no_such_module_anywhere:phase", "a phase whose module is missing")
    for key, name in (("gp.selection", "typo"), ("fitness.phase", "gone")):
        # the config loads the plugin to check its parameters against its own model: one line, before any run
        with pytest.raises(ConfigError, match=f"'{name}' \\(a-plugin\\) cannot be loaded from") as err:
            tiny_config(**{key: name})
        assert str(err.value).startswith(str(ROOT / "configs")) and "\n" not in str(err.value)
        with pytest.raises(ConfigError, match="cannot be loaded from"):
            luxogp.run(luxogp.load_config(ROOT / "configs" / "lamp_hop_quick_scratch.yaml", overrides={key: name}),
                       out=tmp_path / name)
        assert not (tmp_path / name).exists()  # refused before a generation
    check_config(tiny_config(), source="run.yaml")  # what is registered and loads passes


def test_a_setting_a_task_does_not_read_is_refused(test_plugin):
    # reach is plain Python, not built on hop: goal_sensor and end_on_fall are not among its params
    assert tiny_config(**{"task.name": "reach"}).task.params == {}
    for key, value in (("end_on_fall", True), ("goal_sensor", "always")):
        for given in (f"task.params.{key}", f"task.{key}"):  # the old spelling is read as the new one
            with pytest.raises(ConfigError, match=f"task.params.{key}: task 'reach' does not read it"):
                tiny_config(**{"task.name": "reach", given: value})
            assert tiny_config(**{given: value}).task.params[key] == value  # hop (and its kin) read both
    assert tiny_config(**{"task.name": "stick_hop", "task.end_on_fall": True}).task.params["end_on_fall"]
    with pytest.raises(ConfigError, match="task.pace and task.params.pace differ"):  # a file that gives both
        load_config(data={"task": {"pace": 0.1, "params": {"pace": 0.2}}})
    assert tiny_config(**{"task.params.pace": 0.2, "task.pace": 0.1}).task.params["pace"] == 0.1  # --set: the last


def test_a_task_whose_result_does_not_match_its_layout_is_one_line(clean_registries):
    from luxogp.tasks.hop import HopEpisode, HopTask

    class ShortEpisode(HopEpisode):
        def result(self, character):
            return super().result(character)[:-1]  # one column short of the layout

    class ShortTask(HopTask):
        name = "short"

        def episode(self, goal):
            return ShortEpisode(self, goal)

    registry.tasks.register("short", ShortTask, "a task whose rows are one column short")
    cfg = tiny_config(**{"task.name": "short"})
    with pytest.raises(luxogp.LuxoError, match=r"task 'short': a case's result has shape \(10,\), its layout "
                                               r"names 11 columns \(goal, final_distance"):
        luxogp.run(cfg, write=False)


class NotATask:
    """A class with a task's parts that does not subclass luxogp.tasks.Task."""

    name = "not_a_task"
    layout = Layout(columns=("goal", "final_distance", "hit", "main", "failed", "end_speed", "fall"), terms={})


class NotAWorld:
    takes_props = False

    def __init__(self, character, sim):
        pass


def test_a_task_or_backend_outside_its_contract_is_refused_in_one_line(clean_registries):
    registry.tasks.register("not_a_task", NotATask, "a look-alike")
    with pytest.raises(ConfigError, match=r"task 'not_a_task' \(luxogp\): .*NotATask.* is not a subclass of "
                                          r"luxogp\.tasks\.Task"):
        tiny_config(**{"task.name": "not_a_task"})
    registry.backends.register("not_a_world", NotAWorld, "a look-alike")
    with pytest.raises(luxogp.LuxoError, match=r"physics backend 'not_a_world' .* is not a subclass of luxogp\.sim\."
                                               r"World"):
        from luxogp.sim import make_world
        make_world(load_character("lamp"), tiny_config().sim.model_copy(update={"backend": "not_a_world"}))


def test_a_task_gets_every_optional_part_from_the_contract():
    from luxogp.tasks import Episode, Task

    class Bare(Task):
        name = "bare"
        layout = Layout(columns=("goal", "final_distance", "hit", "main", "failed", "end_speed", "fall"), terms={})

    cfg = tiny_config()
    task = Bare(load_character("lamp"), cfg.task, cfg.fitness)
    assert task.step_code is None and task.props == () and task.Params is None and task.counts == {}
    assert task.fitness_cases(cfg.cases, 1, "training") is None  # goal distances drawn as cases says
    assert task.probe_case == 0.3 and task.case_name(task.case(0.25)) == "bare_0.250m"
    assert task.key_report(None, []) is None
    assert task.goal_point(task.character, task.case(0.25))[0] == pytest.approx(task.character.start_position[0] + 0.25)
    task.check_case(0.4)  # accepts anything
    episode = Episode(task, 0.4)
    assert episode.case_time == cfg.task.case_time and episode.prop_poses() == {} and episode.goal_xy is None
    with pytest.raises(NotImplementedError, match="Task.episode"):
        task.episode(0.4)
    with pytest.raises(NotImplementedError, match="Episode.observe"):
        episode.observe(None, 0.0)


def test_a_character_on_the_path_that_a_plugin_also_registers_is_a_clash(test_plugin, tmp_path, monkeypatch):
    stick = test_plugin / "luxogp_testplugin" / "stick"
    assert resolve_character("stick") == stick / "character.yaml"  # the plugin's
    shadow = tmp_path / "chars" / "stick"
    shutil.copytree(stick, shadow)
    monkeypatch.setenv("LUXOGP_CHARACTER_PATH", str(tmp_path / "chars"))
    with pytest.raises(CharacterError, match=r"character 'stick' is both .*chars/stick \(on the character path\) "
                                             r"and registered by luxogp-testplugin .*: rename one"):
        resolve_character("stick")
    assert resolve_character(str(shadow)) == shadow / "character.yaml"  # a path is not a name: no clash
    assert resolve_character("lamp").parent.name == "lamp"  # the others load as before
