"""Contract tests: every registered plugin of each kind, built-in or not, keeps the same promises.

Parametrised over the registries, so a new built-in is covered by being registered; the
test plugin (``tests/plugins``) runs through the same checks in ``test_registry.py``.
"""

from __future__ import annotations

import random
from pathlib import Path

import numpy as np
import pytest
from deap import gp
from export_helpers import gltf_reports, usd_errors
from helpers import tiny_config

from luxogp import registry
from luxogp.api import ControllerContext, cases_frame
from luxogp.character import available_characters, load_character, resolve_character
from luxogp.config import FitnessConfig, SimConfig, TaskConfig
from luxogp.export.formats import ExportOptions, export
from luxogp.export.motion import record_motions
from luxogp.gp import make_pset
from luxogp.gp.controller import Controller
from luxogp.gp.rng import stream
from luxogp.gp.tree import from_deap
from luxogp.search.parallel import CaseRunner, EvalSpec
from luxogp.sim import sim_for
from luxogp.tasks import make_task
from luxogp.tasks.hop import CASE_COLUMNS
from luxogp.testing import (
    BackendContract,
    CharacterContract,
    EngineContract,
    FunctionContract,
    PhaseContract,
    SamplerContract,
    SelectionContract,
    TaskContract,
    TermSetContract,
)

BUILTIN = {kind: [e.name for e in reg.entries() if e.origin == registry.BUILTIN]
           for kind, reg in registry.REGISTRIES.items()}
BUILTIN["terms"] = [e.name for e in registry.task_terms() if e.origin == registry.BUILTIN]  # the tasks declare them
CHARACTERS = [e.name for e in available_characters().values()]
FUNCTION_NAMES = {"+": "add", "-": "sub", "*": "mul", "%": "div"}  # test class names for the operators
SIM = SimConfig()
TASK = TaskConfig(duration=0.8)


def random_trees(terminals, n_trees: int, seed: int):
    """A seeded random controller (ramped half-and-half trees) as token trees."""
    pset = make_pset(terminals)
    with stream(random.Random(seed)):
        return tuple(tuple(from_deap(gp.PrimitiveTree(gp.genHalfAndHalf(pset, 2, 4)))) for _ in range(n_trees))


def simulate(character: str, task: TaskConfig, backend: str, goals, seed: int = 7) -> np.ndarray:
    sidecar = resolve_character(character)
    ch = load_character(sidecar)
    spec = EvalSpec(str(sidecar), sim_for(ch, backend=backend), task, FitnessConfig(), tuple(goals))
    runner = CaseRunner(spec)
    try:
        trees = random_trees(runner.task.terminals, ch.n_joints, seed)
        return runner.run(trees, goals)
    finally:
        runner.close()


# --------------------------------------------------------------------------- characters, tasks, terms, backends


@pytest.mark.parametrize("character", CHARACTERS)
@pytest.mark.parametrize("backend", BUILTIN["backends"])
def test_a_character_simulates_a_random_controller_the_same_twice_with_finite_terms(character, backend):
    goals = (0.1, 0.3)
    a = simulate(character, TASK, backend, goals)
    b = simulate(character, TASK, backend, goals)
    assert a.shape == (2, len(CASE_COLUMNS))
    assert a.tobytes() == b.tobytes()
    frame = cases_frame(a, FitnessConfig())
    for term in make_task(load_character(character), TASK, FitnessConfig()).layout.terms:  # hop's
        assert np.isfinite(frame[term]).all() and (frame[term] >= 0).all(), term
    assert np.isfinite(frame["fitness"]).all()


#: the test plugin's characters, by folder: ``strider``'s links are of several collision shapes each
PLUGIN_CHARACTERS = [str(Path(__file__).parent / "plugins" / "luxogp_testplugin" / name)
                     for name in ("stick", "strider")]


def test_a_character_of_several_shapes_a_link_gets_the_complete_reset_and_the_others_the_cheap_one():
    from luxogp.sim.pybullet_backend import PyBulletWorld

    for character, complete in [("lamp", False), ("hopper", False), (PLUGIN_CHARACTERS[1], True)]:
        world = PyBulletWorld(load_character(character), SIM)
        try:
            assert world.complete_reset is complete, character
        finally:
            world.close()


# --------------------------------------------------------------------------- luxogp.testing, for every built-in
#
# The contract classes a plugin package subclasses (luxogp/testing.py), run here for luxogp's own plugins: a
# class per registered name, so a new built-in is covered by being registered.

CONTRACTS = [
    *((f"TestTask_{n}", TaskContract, {"task": n}) for n in BUILTIN["tasks"]),
    *((f"TestTerms_{'_'.join(c.columns)}", TermSetContract, {"terms": list(c.columns)})
      for c in dict.fromkeys(registry.terms.get(n) for n in BUILTIN["terms"] if n in registry.terms)),
    *((f"TestSelection_{n}", SelectionContract, {"selection": n}) for n in BUILTIN["selections"]),
    *((f"TestPhase_{n}", PhaseContract, {"phase": n}) for n in BUILTIN["phases"]),
    *((f"TestSampler_{n}", SamplerContract, {"sampler": n}) for n in BUILTIN["samplers"]),
    *((f"TestBackend_{n}", BackendContract, {"backend": n}) for n in BUILTIN["backends"]),
    *((f"TestEngine_{n}", EngineContract, {"engine": n, "workers": (1, 2) if n == "local" else (2,)})
      for n in BUILTIN["engines"]),
    *((f"TestFunction_{FUNCTION_NAMES.get(n, n)}", FunctionContract, {"function": n}) for n in BUILTIN["functions"]),
    *((f"TestCharacter_{n}", CharacterContract, {"character": n}) for n in CHARACTERS),
    # the test plugin's characters, by folder (strider's links are of several collision shapes each); they are
    # not made to stand
    *((f"TestCharacter_{Path(c).name}", CharacterContract,
       {"character": c, "test_its_gains_hold_the_neutral_pose": None}) for c in PLUGIN_CHARACTERS),
]
for _name, _base, _attrs in CONTRACTS:
    globals()[_name] = type(_name, (_base,), _attrs)


# --------------------------------------------------------------------------- exporters


@pytest.fixture(scope="module")
def short_motions():
    cfg = tiny_config()
    sidecar = resolve_character("lamp")
    ch = load_character(sidecar)
    terminals = make_task(ch, cfg.task, cfg.fitness).terminals
    ctl = Controller(ch.actuated, terminals, random_trees(terminals, ch.n_joints, 3), {})
    ctx = ControllerContext(ctl, ch, sidecar, cfg.sim, TaskConfig(duration=0.5), cfg.fitness)
    return record_motions(ctx, [0.2, 0.4], 24)


@pytest.mark.parametrize("name", BUILTIN["exporters"])
def test_an_exporters_files_pass_the_official_validators(name, short_motions, tmp_path):
    paths = export(short_motions, tmp_path / f"clip.{name}", ExportOptions())
    assert paths and all(p.stat().st_size > 0 for p in paths)
    if name.startswith("usd"):
        from pxr import Usd

        for path in paths:
            assert usd_errors(Usd.Stage.Open(str(path))) == [], path
    elif name in ("glb", "gltf"):
        for report in gltf_reports(paths):
            assert report["numErrors"] == 0 and report["numWarnings"] == 0, report["messages"][:3]
            assert report["info"]["animationCount"] == len(short_motions)
    elif name == "bvh":  # no official validator: read back as an importer does, every link's path replayed
        from export_helpers import forward_kinematics, parse_bvh

        from luxogp.export.transforms import y_up_to_z_up_points

        assert len(paths) == len(short_motions)
        for path, motion in zip(paths, short_motions, strict=True):
            joints, values, _ = parse_bvh(path.read_text())
            played = y_up_to_z_up_points(forward_kinematics(joints, values))
            assert np.abs(played - motion.world_pos).max() < 2e-5, path
    else:
        from PIL import Image

        for path in paths:
            with Image.open(path) as image:
                assert image.size[0] > 0 and image.format.lower() == name


@pytest.mark.parametrize("character", CHARACTERS)
def test_every_characters_motion_exports_cleanly_to_usd_and_gltf(character, tmp_path):
    from pxr import Usd

    sidecar = resolve_character(character)
    ch = load_character(sidecar)
    cfg = tiny_config()
    terminals = make_task(ch, cfg.task, cfg.fitness).terminals
    ctl = Controller(ch.actuated, terminals, random_trees(terminals, ch.n_joints, 5), {})
    sim = sim_for(ch, **cfg.sim.model_dump())
    motions = record_motions(ControllerContext(ctl, ch, sidecar, sim, TaskConfig(duration=0.5), cfg.fitness),
                             [0.2], 24)
    (usd,) = export(motions, tmp_path / f"{character}.usda")
    assert usd_errors(Usd.Stage.Open(str(usd))) == []
    (glb,) = export(motions, tmp_path / f"{character}.glb")
    (report,) = gltf_reports([glb])
    assert report["numErrors"] == 0 and report["numWarnings"] == 0, report["messages"][:3]
    assert report["info"]["animationCount"] == 1
