"""The one-file example plugin (docs/examples/lamp_extras.py), checked as its author would: by luxogp.testing."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
from helpers import ROOT, tiny_config

import luxogp
from luxogp import registry
from luxogp.errors import ConfigError
from luxogp.testing import SelectionContract, TaskContract

EXAMPLE = ROOT / "docs" / "examples" / "lamp_extras.py"


@pytest.fixture(autouse=True)
def lamp_extras(clean_registries, monkeypatch):
    """The example registered as its entry point would register it, by a distribution of its own."""
    monkeypatch.syspath_prepend(str(EXAMPLE.parent))
    sys.modules.pop("lamp_extras", None)
    import lamp_extras

    with registry.registering_as("lamp-extras"):
        lamp_extras.register()
    yield
    sys.modules.pop("lamp_extras", None)


class TestGlide(TaskContract):
    task = "glide"


class TestTruncation(SelectionContract):
    selection = "truncation"
    params = {"share": 0.3}


def test_the_example_is_one_short_file_that_touches_nothing_of_luxogp():
    text = EXAMPLE.read_text()
    assert len(text.splitlines()) <= 80
    assert "luxogp." not in text.replace("from luxogp.", "").replace("import luxogp", "").replace("luxogp.testing", "")


def test_a_run_uses_the_plugins_task_term_and_selection_parameter(tmp_path):
    cfg = tiny_config(**{"task.name": "glide", "gp.selection": "truncation", "gp.selection_params": {"share": 0.25},
                         "fitness.weights": {"bob": 2.0}})
    assert cfg.gp.selection_params == {"share": 0.25}
    result = luxogp.run(cfg, out=tmp_path / "run")
    text = (tmp_path / "run" / "best_controller.sexp").read_text()
    assert '(name "glide")' in text and "(bob 2.0)" in text
    assert "bob" in result.best_cases.columns and (result.best_cases["bob"] >= 0).all()
    assert tiny_config(**{"gp.selection": "truncation"}).gp.selection_params == {"share": 0.5}  # its default


@pytest.mark.parametrize(("settings", "message"), [
    ({"gp.selection": "truncation", "gp.selection_params": {"shar": 0.3}},
     r"gp.selection_params.shar: unknown key \(did you mean 'gp.selection_params.share'\?\) "
     r"\(selection method 'truncation'\)"),
    ({"gp.selection": "truncation", "gp.selection_params": {"share": 2}}, r"gp.selection_params.share: "),
    ({"gp.selection_params": {"size": 3}}, r"gp.selection_params: selection method 'tournament' takes no params"),
    ({"fitness.phase_params": {"k": 1}}, r"fitness.phase_params: phase function 'sqrt' takes no params"),
    ({"cases.sampling_params": {"k": 1}}, r"cases.sampling_params: case sampler 'poisson' takes no params"),
    ({"sim.backend_params": {"k": 1}}, r"sim.backend_params: physics backend 'pybullet' takes no params"),
])
def test_a_plugins_parameters_are_checked_against_its_own_model(settings, message):
    with pytest.raises(ConfigError, match=message) as err:
        tiny_config(**settings)
    assert "\n" not in str(err.value)


def test_luxogp_lists_the_plugins_entries_with_their_origin():
    assert registry.tasks.entry("glide").origin == "lamp-extras"
    assert {e.name for e in registry.task_terms()} >= {"bob"}
    assert Path(registry.selections.entry("truncation").load().__code__.co_filename) == EXAMPLE
