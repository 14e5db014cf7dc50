"""Plugin kinds beside tasks: a GP function (registered, checked, in the config, the controller files and the
compiled code), and an exporter with settings of its own."""

from __future__ import annotations

import math

import pytest
from helpers import tiny_config

import luxogp
from luxogp import registry
from luxogp.config import GPConfig
from luxogp.gp.controller import compile_trees, controller_code
from luxogp.gp.io import parse_tree
from luxogp.gp.primitives import FUNCTIONS, Function, function_names, make_pset
from luxogp.gp.sexpr import parse
from luxogp.registry import RegistryError

TERMS = ("t", "a0")


def tree(text: str) -> list:
    return parse_tree(parse(text)[0], set(TERMS))


def test_a_plugin_function_joins_the_set_after_luxogps_own(test_plugin):
    assert function_names() == [*FUNCTIONS, "abs", "max"]
    assert GPConfig(functions=["+", "abs", "max"]).functions == ["+", "abs", "max"]
    pset = make_pset(TERMS, functions=["max", "abs", "+", "ifltz"])
    assert [p.name for p in pset.primitives[object]] == ["+", "ifltz", "max", "abs"]  # luxogp's first: fixed order


def test_its_trees_read_compile_and_inline_or_call_it(test_plugin):
    trees = [tree("(max (abs (- t 1.5)) (* a0 0.5))")]
    fn = compile_trees(trees, TERMS)
    for t, a0 in [(0.0, 1.0), (2.0, 9.0), (1.5, -4.0)]:
        assert fn(t, a0) == (max(abs(t - 1.5), a0 * 0.5),)
    assert math.isnan(fn(0.25, math.nan)[0])  # a if a >= b else b: NaN as the plugin's impl gives it
    code = controller_code(trees, TERMS)
    assert any(" >= " in line for line in code.lines)  # max: its template inlined
    assert list(code.names) == ["_fn_" + b"abs".hex()]  # abs: no template, called by a name of its own
    assert compile_trees([tree("(abs -2.5)")], TERMS)(0.0, 0.0) == (2.5,)  # folded with its impl


def test_a_run_uses_it_and_its_controller_reads_back(test_plugin, tmp_path):
    out = tmp_path / "run"
    luxogp.run(tiny_config(**{"gp.functions": ["+", "-", "*", "ifltz", "abs", "max"]}), out=out)
    text = (out / "best_controller.sexp").read_text()
    ctl = luxogp.load_controller(out / "best_controller.sexp")
    assert len(ctl.controller.trees) == 3 and "abs" in text.split("(trees")[0]  # the settings name the set


def test_an_unknown_function_in_a_controller_file_names_the_known_ones(clean_registries):
    from luxogp.errors import ControllerFormatError

    with pytest.raises(ControllerFormatError, match=r"unknown function 'abs' \(functions: \+ - \* % ifltz sin\)"):
        tree("(abs t)")


def test_a_function_entry_must_be_a_function(clean_registries):
    registry.functions.register("half", "luxogp.gp.primitives:protected_div", "not a Function")
    with pytest.raises(RegistryError, match="is not an instance of luxogp.gp.Function"):
        registry.functions.get("half")
    with pytest.raises(ValueError, match="arity is 1 to 8"):
        Function(0, abs)


# --------------------------------------------------------------------------- an exporter with settings of its own


def test_an_exporters_own_settings_are_checked_and_reach_it(test_plugin, tmp_path):
    from luxogp.config import load_config
    from luxogp.errors import ConfigError

    base = ["export.formats=[basecsv]", "export.preview=false"]
    cfg = tiny_config(**{"export.enabled": True, "export.formats": ["basecsv"], "export.preview": False,
                         "export.format_params": {"basecsv": {"precision": 3}}})
    assert cfg.export.format_params == {"basecsv": {"precision": 3}}
    out = tmp_path / "run"
    luxogp.run(cfg, out=out)
    rows = (out / "best_motion.basecsv").read_text().splitlines()
    assert rows[0] == "clip,frame,x,y,z" and all(len(v.split(".")[1]) == 3 for v in rows[1].split(",")[2:])
    with pytest.raises(ConfigError, match=r"export.format_params.basecsv.precison: unknown key \(did you mean "
                                          r"'export.format_params.basecsv.precision'\?\)"):
        load_config(overrides=[*base, "export.format_params={basecsv: {precison: 3}}"])
    with pytest.raises(ConfigError, match=r"export.format_params.glb: 'glb' is not among export.formats"):
        load_config(overrides=[*base, "export.format_params={glb: {}}"])
    with pytest.raises(ConfigError, match=r"exporter 'usda' takes no params"):
        load_config(overrides=["export.formats=[usda]", "export.format_params={usda: {up: y}}"])


# --------------------------------------------------------------------------- a sampler over a task's case space


def corners(count, goal_range, rng, min_spacing=None):
    """Goal distances: the range's ends, in turn."""
    return [goal_range[i % 2] for i in range(count)]


def corners_in_space(count, space, rng, min_spacing=None):
    """Over a case space: the first stratum's case, again and again (a sampler that is easy to recognise)."""
    first = space.stratum(0, 1, rng)
    return [first] * count


def test_a_sampler_draws_from_a_tasks_case_space_or_is_refused_for_it(clean_registries):
    from luxogp.character import load_character
    from luxogp.config import CasesConfig, FitnessConfig, TaskConfig
    from luxogp.errors import LuxoError
    from luxogp.tasks import case_schedule, make_task

    registry.samplers.register("corners", corners, "the range's ends")
    limbo = make_task(load_character("lamp"), TaskConfig(name="limbo"), FitnessConfig())
    cases = CasesConfig(count=4, goal_range=(0.35, 0.55), sampling="corners")
    with pytest.raises(LuxoError, match=r"cases.sampling: sampler 'corners' draws goal distances only, and task "
                                        r"'limbo' has cases of several parameters"):
        case_schedule(cases, 1, limbo)
    corners.in_space = corners_in_space
    try:
        pool = case_schedule(cases, 1, limbo).pool
    finally:
        del corners.in_space
    assert len(set(pool)) == 1 and len(pool) == 4 and 0.35 <= pool[0].goal <= 0.55
    assert 0.24 <= pool[0]["pole_height"] <= 0.32  # limbo's default height range
