"""gp.start_from: an evolved controller's trees seed the first generation of another run."""

from __future__ import annotations

import json

import pytest
from helpers import ROOT, assert_same_with_two_workers_and_after_a_resume, tiny_config

import luxogp
from luxogp.errors import ConfigError, ControllerFormatError
from luxogp.gp.io import read_controller
from luxogp.gp.transfer import adapt_trees
from luxogp.gp.tree import Var

LAMP_HOP = ROOT / "docs" / "results" / "fall3_seed1.sexp"  # a robust straight hop (docs/results.md section 1)
SWIVEL = ["swivel", "j0", "j1", "j2"]
PLANE_TERMINALS = ["t", "a0", "a1", "a2", "a3", "s0", "px", "py", "pz", "vx", "vy", "vz", "goal_met", "goal_dist",
                   "goal_bearing"]


def names(tree) -> set[str]:
    return {tok.name for tok in tree if isinstance(tok, Var)}


def test_trees_move_to_the_joints_of_the_same_name_and_their_angle_sensors_follow():
    lamp = read_controller(LAMP_HOP)
    trees = adapt_trees(lamp, SWIVEL, PLANE_TERMINALS)
    assert trees[0] is None  # the lamp has no swivel: the run keeps a random tree there
    for joint, tree in zip(SWIVEL[1:], trees[1:], strict=True):
        source = lamp.trees[lamp.joints.index(joint)]
        assert len(tree) == len(source)
        for new, old in zip(tree, source, strict=True):
            if isinstance(old, Var) and old.name in ("a0", "a1", "a2"):
                assert new == Var(f"a{int(old.name[1]) + 1}")  # the lamp's a0 (j0) is the swivel lamp's a1
            else:
                assert new == old
    assert "a3" in names(trees[3]) and "a0" not in set().union(*(names(t) for t in trees[1:]))


def test_a_controller_that_shares_no_joint_or_reads_what_the_run_may_not_is_refused():
    lamp = read_controller(LAMP_HOP)
    with pytest.raises(ValueError, match="shares no joint"):
        adapt_trees(lamp, ["ankle", "knee", "hip"], PLANE_TERMINALS)
    without_clock = [t for t in PLANE_TERMINALS if t != "t"]
    with pytest.raises(ValueError, match="reads 't', which this run's trees may not read"):
        adapt_trees(lamp, SWIVEL, without_clock)  # fall3_seed1's j2 reads t
    # a swivel-lamp tree that reads the swivel's angle cannot go onto the lamp, which has none
    swivel = read_controller(ROOT / "docs" / "results" / "swivel_lamp_quick.sexp")
    with pytest.raises(ValueError, match="reads a0, the angle of swivel, which this character does not have"):
        adapt_trees(swivel, ["j0", "j1", "j2"], PLANE_TERMINALS)


def plane_config(**overrides):
    base = {"gp.population": 20, "gp.generations": 1, "cases.count": 2, "cases.validation": 0, "gp.tune_top": 0,
            "task.duration": 0.5, "task.rest_time": 0.0, "workers": 1, "export.enabled": False,
            "output.plots": False, "output.report": False, "gp.start_from": [str(LAMP_HOP)]}
    return luxogp.load_config(ROOT / "configs" / "swivel_lamp_goal_in_plane.yaml", overrides={**base, **overrides})


def first_generation(run_dir) -> list[list[str]]:
    """The population a one-generation run examined, tree lines per individual."""
    return json.loads((run_dir / "checkpoint.json").read_text())["population"]


def test_the_start_share_of_the_first_generation_are_copies_spread_over_it(tmp_path):
    from luxogp.gp.io import tree_line

    expected = [tree_line(t) for t in adapt_trees(read_controller(LAMP_HOP), SWIVEL, PLANE_TERMINALS)[1:]]
    luxogp.run(plane_config(**{"gp.start_share": 0.2}), out=tmp_path / "seeded")
    population = first_generation(tmp_path / "seeded")
    seeded = [i for i, ind in enumerate(population) if ind[1:] == expected]
    assert seeded == [0, 5, 10, 15]  # 20 % of 20, evenly spaced (so each island would get its share)
    assert len({population[i][0] for i in seeded}) == 4  # each copy keeps its own random swivel tree
    luxogp.run(plane_config(**{"gp.start_from": []}), out=tmp_path / "plain")
    plain = first_generation(tmp_path / "plain")
    assert [ind for i, ind in enumerate(plain) if i not in seeded] == \
        [ind for i, ind in enumerate(population) if i not in seeded]  # the rest is the ordinary first generation
    text = (tmp_path / "seeded" / "best_controller.sexp").read_text()
    assert f'(start_from "{LAMP_HOP}")' in text  # the controller file says what it started from


def test_a_seeded_run_is_the_same_with_two_workers_and_after_a_resume(tmp_path):
    assert_same_with_two_workers_and_after_a_resume({"gp.start_from": [str(LAMP_HOP)]}, tmp_path)


def test_a_start_file_that_is_missing_or_malformed_is_named_and_nothing_is_written(tmp_path):
    out = tmp_path / "run"
    with pytest.raises(ConfigError, match="gp.start_from: no controller file 'nowhere.sexp'"):
        luxogp.run(plane_config(**{"gp.start_from": ["nowhere.sexp"]}), out=out)
    hostile = tmp_path / "hostile.sexp"
    hostile.write_text('(luxogp-controller (format 1) (joint j0 (__import__ "os")))\n')
    with pytest.raises(ControllerFormatError, match="hostile.sexp"):
        luxogp.run(plane_config(**{"gp.start_from": [str(hostile)]}), out=out)
    with pytest.raises(ConfigError, match=r"fall3_seed1.sexp: gp.start_from: joint j2's tree reads 't'"):
        luxogp.run(plane_config(**{"gp.exclude_terminals": ["t"]}), out=out)
    assert not out.exists()


def test_a_start_path_is_read_relative_to_the_config_file(tmp_path):
    config_dir = tmp_path / "configs"
    config_dir.mkdir()
    (config_dir / "hop.sexp").write_bytes(LAMP_HOP.read_bytes())
    luxogp.run(tiny_config(**{"gp.start_from": ["hop.sexp"], "gp.generations": 1}), out=tmp_path / "run",
               base_dir=config_dir)
    with pytest.raises(ConfigError, match="no controller file 'hop.sexp' \\(relative to"):
        luxogp.run(tiny_config(**{"gp.start_from": ["hop.sexp"]}), out=tmp_path / "other", base_dir=tmp_path)
