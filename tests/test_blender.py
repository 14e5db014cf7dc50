"""The exports as Blender reads them: every character, every format, imported by Blender's own importers.

Blender's ``bpy`` module (the package registry's, Blender 4.5 LTS) pins numpy below 2, so it lives in a
Python of its own: ``LUXOGP_BPY_PYTHON``, or ``.venv-blender/bin/python`` in the repository (``.ci/run``
makes it).  Without one these tests are skipped, except in CI (``CI`` set), where they must run.  Each
file is imported into an empty scene by ``tests/blender_probe.py`` in that Python; what Blender made of it
-- objects, armatures and bones, actions and their frame ranges, material colours, the base's path -- is
checked against the character and the simulation, and for USD against pxr's reading of the same file.
"""

from __future__ import annotations

import json
import os
import subprocess
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from helpers import ROOT

BPY_ENV = "LUXOGP_BPY_PYTHON"
PROBE = Path(__file__).resolve().parent / "blender_probe.py"
CONTROLLERS = {  # a published controller per shipped character
    "lamp": "recipe_seed2.sexp", "swivel_lamp": "plane_seed1.sexp", "hopper": "hopper_quick.sexp",
    "stool": "stool_quick.sexp", "inchworm": "inchworm_quick.sexp", "solo": "solo_quick.sexp",
    "g1": "g1_quick.sexp",
}
GOAL = {"swivel_lamp": (0.3, 30.0)}  # a case per character (the swivel lamp's has a bearing)
TOLERANCE = 1e-5  # m: single-precision files (glTF, USD's float arrays), text with 6 decimals (BVH)


@cache
def bpy_python() -> str | None:
    given = os.environ.get(BPY_ENV)
    if given:
        return given
    local = ROOT / ".venv-blender" / "bin" / "python"
    return str(local) if local.is_file() else None


@pytest.fixture(scope="module")
def blender():
    exe = bpy_python()
    if exe is None:
        message = f"no Python with Blender's bpy ({BPY_ENV}, or .venv-blender/ as .ci/run makes it)"
        if os.environ.get("CI"):
            pytest.fail(message + ": CI must run the Blender tests")
        pytest.skip(message)
    return exe


def probe(exe: str, path: Path, *names: str) -> dict:
    proc = subprocess.run([exe, str(PROBE), str(path), *names], capture_output=True, text=True, timeout=300)
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("PROBE ")]
    assert proc.returncode == 0 and lines, proc.stdout[-3000:] + proc.stderr[-3000:]
    return json.loads(lines[-1][len("PROBE "):])


@pytest.fixture(scope="module", params=sorted(CONTROLLERS))
def exported(request, tmp_path_factory):
    """One clip of a character's published controller, written in every format, and its recorded motion."""
    from luxogp.api import load_controller
    from luxogp.export import export, record_motions
    from luxogp.export.formats import ExportOptions

    name = request.param
    ctx = load_controller(ROOT / "docs" / "results" / CONTROLLERS[name])
    assert ctx.character.name == name
    motion = record_motions(ctx, [GOAL.get(name, 0.2)])[0]
    out = tmp_path_factory.mktemp(name)
    files = {"glb": out / "rigid.glb", "usda": out / "rigid.usda", "bvh": out / f"{name}.bvh",
             "glb_skeleton": out / "skeleton.glb", "usda_skeleton": out / "skeleton.usda"}
    for key, path in files.items():
        export([motion], path, ExportOptions(skeleton=key.endswith("skeleton")))
    return name, motion, files


def link_colours(character) -> dict[str, set[tuple[float, ...]]]:
    return {name: {tuple(round(c, 6) for c in v.rgba) for v in link.visuals}
            for name, link in character.links.items() if link.visuals}


def close(path, expected) -> float:
    return float(np.max(np.linalg.norm(np.asarray(path) - np.asarray(expected), axis=1)))


def test_blender_imports_the_rigid_gltf_with_its_names_colours_clip_and_path(blender, exported):
    from luxogp.export.gltf import node_name

    name, motion, files = exported
    base = node_name(name, motion.links[0])
    seen = probe(blender, files["glb"], base)
    objects = seen["objects"]
    for link, parent in zip(motion.links, motion.parents, strict=True):
        node = node_name(name, link)
        # a link with a visual is a mesh; a frame without one (a G1's IMU) an empty that still moves its children
        assert objects[node]["type"] == ("MESH" if motion.character.links[link].visuals else "EMPTY"), node
        assert objects[node]["parent"] == (name if parent < 0 else node_name(name, motion.links[parent]))
    assert [a["range"] for a in seen["actions"]] == [[0, motion.n_frames - 1]]  # one clip, every frame
    for link, rgbas in link_colours(motion.character).items():
        got = {tuple(seen["materials"][m]) for m in objects[node_name(name, link)]["materials"]}
        assert got == rgbas, link
    assert close(seen["paths"][base], motion.world_pos[:, 0]) <= TOLERANCE


def test_blender_imports_the_skinned_gltf_as_one_armature_of_the_links(blender, exported):
    from luxogp.export.gltf import node_name

    name, motion, files = exported
    seen = probe(blender, files["glb_skeleton"], f"{name}:{node_name(name, motion.links[0])}")
    assert list(seen["armatures"].values()) == [[node_name(name, link) for link in motion.links]]
    skinned = [o for o, v in seen["objects"].items() if v["type"] == "MESH" and v["parent"] == name]
    assert skinned == [f"{name}_body"]  # one skinned mesh, bound to the armature
    colours = {tuple(seen["materials"][m]) for m in seen["objects"][skinned[0]]["materials"]}
    assert colours == set().union(*link_colours(motion.character).values())
    assert [a["range"] for a in seen["actions"]] == [[0, motion.n_frames - 1]]
    assert close(next(iter(seen["paths"].values())), motion.world_pos[:, 0]) <= TOLERANCE


def usd_base_path(path: Path, frames, skeleton: bool):
    """The base's world position at each time code, as pxr reads the file."""
    from pxr import Usd, UsdGeom, UsdSkel

    stage = Usd.Stage.Open(str(path))
    if skeleton:
        skel = next(UsdSkel.Skeleton(p) for p in stage.Traverse() if p.IsA(UsdSkel.Skeleton))
        query = UsdSkel.Cache().GetSkelQuery(skel)
        return [list(query.ComputeJointWorldTransforms(UsdGeom.XformCache(float(f)))[0].ExtractTranslation())
                for f in frames]
    root = stage.GetDefaultPrim()
    base = next(p for p in Usd.PrimRange(root) if p.GetParent() == root and p.IsA(UsdGeom.Xformable)
                and p.GetName() != "Environment")
    xf = UsdGeom.Xformable(base)
    return [list(xf.ComputeLocalToWorldTransform(float(f)).ExtractTranslation()) for f in frames]


@pytest.mark.parametrize("skeleton", [False, True], ids=["rigid", "skeleton"])
def test_blender_imports_the_usd_with_its_colours_range_and_the_path_pxr_reads(blender, exported, skeleton):
    name, motion, files = exported
    base, usd = motion.links[0], files["usda_skeleton" if skeleton else "usda"]
    seen = probe(blender, usd, f"{name}_skeleton:{base}" if skeleton else f"{name}_{base}")
    assert seen["scene_frames"] == [0, motion.n_frames - 1] and seen["fps"] == motion.fps
    meshes = {o: v for o, v in seen["objects"].items() if v["type"] == "MESH"}

    def owner(mesh: str) -> str | None:  # the link a visual is named after (a G1's pelvis_contour_link is not pelvis)
        return max((link for link in motion.links if mesh.startswith(f"{name}_{link}_")), key=len, default=None)

    for link, rgbas in link_colours(motion.character).items():
        got = {tuple(seen["materials"][m]) for o, v in meshes.items() if owner(o) == link for m in v["materials"]}
        assert got == rgbas, link  # every visual a coloured mesh, named after its character and link
    if skeleton:
        assert list(seen["armatures"].values()) == [list(motion.links)]
        assert [a["range"] for a in seen["actions"]] == [[0, motion.n_frames - 1]]
    else:
        assert seen["armatures"] == {}
    assert not [o for o, v in seen["objects"].items() if o.startswith("Looks")]  # no empty scopes
    pxr_path = usd_base_path(usd, seen["frames"], skeleton)
    assert close(next(iter(seen["paths"].values())), pxr_path) <= TOLERANCE


def test_blender_imports_the_bvh_as_one_armature_following_the_base(blender, exported):
    name, motion, files = exported
    seen = probe(blender, files["bvh"], f"{name}:{motion.links[0]}")
    assert list(seen["armatures"].values()) == [list(motion.links)]
    (action,) = seen["actions"]
    assert action["range"][1] - action["range"][0] + 1 == motion.n_frames
    path = seen["paths"][f"{name}:{motion.links[0]}"]
    first = seen["frames"].index(action["range"][0])
    assert close(path[first:first + motion.n_frames], motion.world_pos[:, 0]) <= TOLERANCE


def test_the_readme_export_gives_one_armature_and_coloured_meshes_in_every_format(blender, tmp_path):
    # the export a studio runs first, with no option: every file arrives in Blender as one armature of the
    # links, its meshes in the URDF's colours
    from luxogp.cli import main

    source = ROOT / "docs" / "results" / "recipe_seed2.sexp"
    files = [tmp_path / f"lamp{suffix}" for suffix in (".usda", ".glb", ".bvh")]
    assert main(["export", str(source), "--goal", "0.3", *(a for f in files for a in ("-o", str(f)))]) == 0
    from luxogp.api import load_controller

    character = load_controller(source).character
    links, colours = list(character.links), set().union(*link_colours(character).values())
    for path in files:
        seen = probe(blender, path)
        (bones,) = seen["armatures"].values()
        assert sorted(bones) == sorted(links) or sorted(bones) == sorted(f"lamp_{link}" for link in links), path
        meshes = [v for v in seen["objects"].values() if v["type"] == "MESH" and v["materials"]]
        got = {tuple(seen["materials"][m]) for v in meshes for m in v["materials"]}
        assert path.suffix == ".bvh" or colours <= got, (path, got)


@pytest.mark.parametrize("suffix", [".usda", ".glb"])
def test_two_characters_in_one_scene_keep_their_names(blender, tmp_path, suffix):
    # every object Blender makes is named after its character first, so a lamp and a hopper imported into
    # one scene keep their own names (no 'base.001')
    from luxogp.api import load_controller
    from luxogp.export import export, record_motions

    paths = []
    for name in ("lamp", "hopper"):
        ctx = load_controller(ROOT / "docs" / "results" / CONTROLLERS[name])
        paths += export(record_motions(ctx, [0.2]), tmp_path / f"{name}{suffix}")
    seen = probe(blender, paths[0], f"+{paths[1]}")
    # the props are the scene's, and the glTF importer's bone shapes (Icosphere) its own
    characters = [o for o in seen["objects"] if not o.startswith(("Ground", "GoalMarker", "Environment", "Icosphere"))]
    assert not [o for o in characters if "." in o], characters  # Blender renames a clash 'name.001'
    assert len(seen["armatures"]) == 2
    for name in ("lamp", "hopper"):
        assert any(o.startswith(f"{name}_") and seen["objects"][o]["type"] == "MESH" for o in characters), name


def test_every_shipped_character_has_a_controller_here():
    # the Blender tests are for every character: one shipped without a published controller here is not tested
    shipped = {p.name for p in (ROOT / "characters").iterdir() if (p / "character.yaml").is_file()}
    assert set(CONTROLLERS) == shipped
