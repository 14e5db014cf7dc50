"""Export: motion recording, USD and glTF that validate and read back to the simulation."""

from __future__ import annotations

import base64
import json
import math
import os
from pathlib import Path

import numpy as np
import pybullet as pb
import pytest
from export_helpers import (
    assert_poses_close,
    controller_text,
    gltf_reports,
    gltf_world_poses,
    load_gltf,
    usd_errors,
    usd_world_poses,
)

from luxogp import registry
from luxogp.api import load_controller
from luxogp.cli import main
from luxogp.config.export import ExportConfig
from luxogp.errors import LuxoError
from luxogp.export import formats as formats_module
from luxogp.export.formats import ExportOptions, export, export_bytes, exporters, format_for
from luxogp.export.motion import Motion, frame_steps, record_motions
from luxogp.export.transforms import Z_UP_TO_Y_UP, compose, quat_angle, quat_from_rpy
from luxogp.gp import controller_from_text

FPS = 24.0
DURATION = 1.0
GOALS = (0.2, 0.35, 0.5)
USD_SUFFIXES = (".usda", ".usdc", ".usdz")
GLTF_SUFFIXES = (".glb", ".gltf")


def rigid(*names: str) -> str:
    """A prim's path in a rigid USD export of the lamp: each link an Xform named after the character first."""
    return "/lamp/" + "/".join(f"lamp_{n}" for n in names)


@pytest.fixture(scope="module")
def ctx():
    return load_controller(controller_from_text(controller_text(DURATION)), character="lamp")


@pytest.fixture(scope="module")
def motions(ctx) -> list[Motion]:
    return record_motions(ctx, GOALS, FPS)


@pytest.fixture(scope="module")
def usd_files(motions, tmp_path_factory) -> dict[tuple[str, bool], Path]:
    """Every USD flavour of the first clip, without and with physics schemas."""
    out = tmp_path_factory.mktemp("usd")
    files = {}
    for physics in (False, True):
        for suffix in USD_SUFFIXES:
            (path,) = export(motions[0], out / f"lamp_{int(physics)}{suffix}",
                             ExportOptions(physics=physics, skeleton=False))
            files[(suffix, physics)] = path
    return files


@pytest.fixture(scope="module")
def gltf_files(motions, tmp_path_factory) -> dict[str, Path]:
    """Both glTF flavours holding all three clips."""
    out = tmp_path_factory.mktemp("gltf")
    return {suffix: export(motions, out / f"lamp{suffix}")[0] for suffix in GLTF_SUFFIXES}


# --------------------------------------------------------------------------- recording


def test_frames_sit_on_exact_physics_steps_without_drift():
    steps = frame_steps(3.0, 1 / 240, 24.0)
    assert len(steps) == 73 and list(steps) == [10 * f for f in range(73)]
    # 25 fps is not a divisor of 240 Hz: each frame is the nearest step to f / fps, never accumulating error.
    steps = frame_steps(60.0, 1 / 240, 25.0)
    assert len(steps) == 1501 and steps[-1] == 14400
    assert np.max(np.abs(steps / 240 - np.arange(1501) / 25.0)) <= 0.5 / 240 + 1e-12
    assert len(frame_steps(1.0, 1 / 240, 30.0)) == 31
    with pytest.raises(LuxoError, match="above the physics rate"):
        frame_steps(1.0, 1 / 240, 480.0)


def test_motion_holds_every_frame_of_the_allotment(motions, ctx):
    m = motions[0]
    assert m.n_frames == round(DURATION * FPS) + 1
    assert m.links == ("base", "lower_arm", "upper_arm", "head")
    assert m.parents == (-1, 0, 1, 2)
    assert m.world_pos.shape == (m.n_frames, 4, 3) and m.world_quat.shape == (m.n_frames, 4, 4)
    assert np.all(np.isfinite(m.world_pos)) and m.stopped_at is None
    assert m.sim_times[-1] == pytest.approx(DURATION)
    assert [x.name for x in motions] == ["hop_0.200m", "hop_0.350m", "hop_0.500m"]
    assert m.goal_point == pytest.approx((0.2, 0.0, 0.0))
    assert np.ptp(m.world_pos[:, 3, 2]) > 0.02, "the test controller should move the lamp"


def test_recorded_frames_equal_the_simulation_at_their_steps(ctx, motions):
    m = motions[1]
    wanted = {int(k): f for f, k in enumerate(m.steps)}
    seen = {}

    def on_step(k, world):
        if k in wanted:
            seen[wanted[k]] = world.link_poses()

    runner = ctx.runner([m.goal])
    try:
        runner.run(ctx.controller.trees, [m.goal], on_step)
    finally:
        runner.close()
    assert sorted(seen) == list(range(m.n_frames))
    for f, poses in seen.items():
        assert np.array_equal(m.world_pos[f], [p for p, _ in poses])
        assert np.max(quat_angle(m.world_quat[f], np.array([q for _, q in poses]))) < 1e-12


def test_local_transforms_compose_to_world_and_stay_continuous(motions):
    m = motions[2]
    for i, p in enumerate(m.parents):
        if p < 0:
            continue
        pos, quat = compose(m.world_pos[:, p], m.world_quat[:, p], m.local_pos[:, i], m.local_quat[:, i])
        assert_poses_close(pos, quat, m.world_pos[:, i], m.world_quat[:, i], m.links[i])
    for q in (m.world_quat, m.local_quat):
        assert np.all(np.sum(q[1:] * q[:-1], axis=-1) >= 0), "quaternion sign flip between frames"
        assert np.allclose(np.linalg.norm(q, axis=-1), 1.0)


def test_rpy_matches_pybullet():
    for rpy in [(0.3, -1.2, 2.5), (0, 1.5707963, 0), (-3.0, 0.1, -0.4)]:
        ours = quat_from_rpy(rpy)
        theirs = np.array(pb.getQuaternionFromEuler(rpy))
        assert quat_angle(ours, theirs) < 1e-12


def test_a_controller_that_fails_holds_its_last_pose(ctx):
    overflow = "(joint j1 (ifltz (- t 0.25) (* 1e308 (* t 1e308))"  # infinite once t > 0
    text = controller_text(0.5).replace("(joint j1 (ifltz (- t 0.25) 25", overflow)
    bad = load_controller(controller_from_text(text), character="lamp")
    (m,) = record_motions(bad, [0.3], FPS)
    assert m.stopped_at is not None and m.stopped_at < 0.5
    assert m.n_frames == 13 and np.all(np.isfinite(m.world_pos))
    assert np.array_equal(m.world_pos[-1], m.world_pos[-2])


# --------------------------------------------------------------------------- USD


def test_exporters_are_keyed_by_suffix_and_cover_the_config_formats():
    assert set(exporters()) == {".usda", ".usdc", ".usdz", ".glb", ".gltf", ".bvh", ".gif", ".png"}
    for fmt in ExportConfig().formats:
        assert f".{fmt}" in exporters()
    assert ExportConfig(formats=["usdz", "gltf"]).formats == ["usdz", "gltf"]
    with pytest.raises(ValueError, match="unknown exporter 'glbb'.*did you mean 'glb'"):
        ExportConfig(formats=["glbb"])
    assert format_for("A.USDA").suffix == ".usda"


@pytest.mark.parametrize("physics", [False, True], ids=["plain", "physics"])
@pytest.mark.parametrize("suffix", USD_SUFFIXES)
def test_usd_passes_every_registered_validator(usd_files, suffix, physics):
    from pxr import Usd

    stage = Usd.Stage.Open(str(usd_files[(suffix, physics)]))
    assert usd_errors(stage) == []


def test_usd_validation_is_not_vacuous():
    from pxr import Usd, UsdGeom

    stage = Usd.Stage.CreateInMemory()
    UsdGeom.Cube.Define(stage, "/a")
    UsdGeom.Sphere.Define(stage, "/a/b")
    problems = " ".join(usd_errors(stage))
    for expected in ("MissingUpAxisMetadata", "MissingMetersPerUnitMetadata", "MissingDefaultPrim", "Nested"):
        assert expected in problems


@pytest.mark.parametrize("suffix", USD_SUFFIXES)
def test_usd_stage_metadata(usd_files, motions, suffix):
    from pxr import Kind, Usd, UsdGeom, UsdPhysics

    m = motions[0]
    stage = Usd.Stage.Open(str(usd_files[(suffix, False)]))
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.z
    assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    assert UsdPhysics.GetStageKilogramsPerUnit(stage) == 1.0
    assert stage.GetTimeCodesPerSecond() == FPS and stage.GetFramesPerSecond() == FPS
    assert stage.GetStartTimeCode() == 0 and stage.GetEndTimeCode() == m.n_frames - 1
    root = stage.GetDefaultPrim()
    assert root.GetPath() == "/lamp"
    assert Usd.ModelAPI(root).GetKind() == Kind.Tokens.component
    assert "luxogp" in root.GetDocumentation()
    assert root.GetCustomDataByKey("luxogp:goal") == m.goal


def test_usd_hierarchy_mirrors_the_link_tree(usd_files):
    from pxr import Usd

    stage = Usd.Stage.Open(str(usd_files[(".usda", False)]))
    for path, kind in [(rigid("base"), "Xform"), (rigid("base", "base_visual"), "Mesh"),
                       (rigid("base", "lower_arm"), "Xform"), (rigid("base", "lower_arm", "lower_arm_visual"), "Mesh"),
                       (rigid("base", "lower_arm", "upper_arm", "head"), "Xform"),
                       (rigid("base", "lower_arm", "upper_arm", "head", "head_visual"), "Mesh"),
                       ("/Environment/Ground", "Mesh"), ("/Environment/GoalMarker", "Xform")]:
        prim = stage.GetPrimAtPath(path)
        assert prim.IsValid(), path
        assert prim.GetTypeName() == kind, path
    assert not stage.GetPrimAtPath("/lamp/Environment").IsValid(), "environment must be off the character"
    # every piece of geometry a Mesh (an importer drops a Cube's or Cylinder's material), no Scope to become an
    # empty object, and every prim's name unique in the file (Blender names its objects after them)
    kinds = {p.GetTypeName() for p in stage.Traverse()}
    assert kinds <= {"Xform", "Mesh", "Material", "Shader"}, kinds
    geometry = [p.GetName() for p in stage.Traverse() if p.GetTypeName() == "Mesh"]
    assert len(geometry) == len(set(geometry)), geometry


@pytest.mark.parametrize("physics", [False, True], ids=["local", "world"])
@pytest.mark.parametrize("suffix", USD_SUFFIXES)
def test_usd_reads_back_to_the_simulation_at_every_frame(usd_files, motions, suffix, physics):
    from pxr import Usd

    m = motions[0]
    stage = Usd.Stage.Open(str(usd_files[(suffix, physics)]))
    paths = [rigid("base"), rigid("base", "lower_arm"), rigid("base", "lower_arm", "upper_arm"),
             rigid("base", "lower_arm", "upper_arm", "head")]
    for f in range(m.n_frames):
        pos, quat = usd_world_poses(stage, paths, f)
        assert_poses_close(pos, quat, m.world_pos[f], m.world_quat[f], f"frame {f}")


def test_usd_animation_is_translate_double3_and_orient_quat_time_samples(usd_files, motions):
    from pxr import Sdf, Usd, UsdGeom

    m = motions[0]
    stage = Usd.Stage.Open(str(usd_files[(".usdc", False)]))
    xf = UsdGeom.Xformable(stage.GetPrimAtPath(rigid("base", "lower_arm")))
    ops = xf.GetOrderedXformOps()
    assert [op.GetOpType() for op in ops] == [UsdGeom.XformOp.TypeTranslate, UsdGeom.XformOp.TypeOrient]
    assert ops[0].GetTypeName() == Sdf.ValueTypeNames.Double3
    assert ops[1].GetTypeName() in (Sdf.ValueTypeNames.Quatd, Sdf.ValueTypeNames.Quatf)
    for op in ops:
        assert op.GetAttr().GetTimeSamples() == [float(f) for f in range(m.n_frames)]
        assert op.GetAttr().Get(Usd.TimeCode.Default()) is not None  # a static default too
    for prim in stage.Traverse():
        for attr in prim.GetAttributes():
            if attr.GetVariability() == Sdf.VariabilityUniform:
                assert attr.GetNumTimeSamples() == 0, attr.GetPath()
            if attr.GetNumTimeSamples():
                assert attr.GetName() in ("xformOp:translate", "xformOp:orient"), attr.GetPath()


def test_usd_geometry_extents_and_materials(usd_files, ctx):
    from pxr import Gf, Usd, UsdGeom, UsdShade

    stage = Usd.Stage.Open(str(usd_files[(".usda", False)]))
    gprims = [p for p in stage.Traverse() if p.IsA(UsdGeom.Gprim)]
    assert len(gprims) >= 4 + 1 + 2  # four visuals, the ground, the two strokes of the X
    for prim in gprims:
        gprim = UsdGeom.Gprim(prim)
        authored = gprim.GetExtentAttr().Get()
        computed = UsdGeom.Boundable.ComputeExtentFromPlugins(UsdGeom.Boundable(prim), Usd.TimeCode.Default())
        assert authored is not None and list(authored) == list(computed), prim.GetPath()
        material, _ = UsdShade.MaterialBindingAPI(prim).ComputeBoundMaterial()
        assert material, prim.GetPath()
        shader = material.ComputeSurfaceSource()[0]
        assert shader.GetIdAttr().Get() == "UsdPreviewSurface"
        colour = shader.GetInput("diffuseColor").Get()
        assert Gf.IsClose(gprim.GetDisplayColorAttr().Get()[0], colour, 1e-6)
    arm = UsdGeom.Mesh(stage.GetPrimAtPath(rigid("base", "lower_arm", "lower_arm_visual")))
    lo, hi = (np.array(v) for v in arm.GetExtentAttr().Get())
    assert tuple(hi - lo) == pytest.approx((0.018, 0.018, 0.2), abs=1e-6)  # the box, tessellated at its size
    assert arm.GetNormalsInterpolation() == "vertex"
    assert len(arm.GetNormalsAttr().Get()) == len(arm.GetPointsAttr().Get())
    shade = UsdGeom.Mesh(stage.GetPrimAtPath(rigid("base", "lower_arm", "upper_arm", "head", "head_visual")))
    points = np.array(shade.GetPointsAttr().Get())
    assert np.hypot(points[:, 0], points[:, 1]).max() == pytest.approx(0.05, abs=1e-6)  # the shade's radius, about z
    colour = UsdGeom.Gprim(shade.GetPrim()).GetDisplayColorAttr().Get()[0]
    assert tuple(colour) == pytest.approx(ctx.character.links["head"].visuals[0].rgba[:3], abs=1e-6)


def test_usd_physics_describes_an_articulation(usd_files, ctx):
    from pxr import Usd, UsdPhysics

    stage = Usd.Stage.Open(str(usd_files[(".usda", True)]))
    load = getattr(UsdPhysics, "UsdPhysicsLoadStageFromPrimRange", None) or UsdPhysics.LoadUsdPhysicsFromRange
    parsed = {str(k).rsplit(".", 1)[-1]: v for k, v in load(stage, ["/"]).items()}
    assert len(parsed["RigidBody"][0]) == 4
    (articulation,) = parsed["Articulation"][1]
    assert len(articulation.articulatedBodies) == 4
    joints = dict(zip((str(p) for p in parsed["RevoluteJoint"][0]), parsed["RevoluteJoint"][1], strict=True))
    j1 = joints["/lamp/Physics/j1"]
    assert j1.limit.lower == pytest.approx(math.degrees(ctx.character.joints["j1"].lower), abs=1e-3)
    assert str(j1.body0) == rigid("base", "lower_arm") and str(j1.body1) == rigid("base", "lower_arm", "upper_arm")
    mass = UsdPhysics.MassAPI(stage.GetPrimAtPath(rigid("base"))).GetMassAttr().Get()
    assert mass == pytest.approx(ctx.character.links["base"].mass)
    assert stage.GetPrimAtPath("/PhysicsScene").IsA(UsdPhysics.Scene)


def test_several_goals_to_usd_write_one_file_per_clip(motions, tmp_path):
    paths = export(motions, tmp_path / "take.usda")
    assert [p.name for p in paths] == ["take_hop_0.200m.usda", "take_hop_0.350m.usda", "take_hop_0.500m.usda"]
    assert not (tmp_path / "take.usda").exists()


def test_environment_can_be_left_out(motions):
    from pxr import Sdf, Usd

    layer = Sdf.Layer.CreateAnonymous(".usda")
    text = export_bytes(motions[0], ".usda", ExportOptions(ground=False, goal_marker=False)).decode()
    layer.ImportFromString(text)
    stage = Usd.Stage.Open(layer)
    assert not stage.GetPrimAtPath("/Environment").IsValid()
    assert usd_errors(stage) == []


# --------------------------------------------------------------------------- glTF


@pytest.mark.parametrize("suffix", GLTF_SUFFIXES)
def test_gltf_passes_the_khronos_validator_with_no_warnings(gltf_files, suffix):
    (report,) = gltf_reports([gltf_files[suffix]])
    assert report["numErrors"] == 0 and report["numWarnings"] == 0, report["messages"]
    assert report["info"]["animationCount"] == len(GOALS)


def test_gltf_validation_is_not_vacuous(gltf_files, tmp_path):
    doc, binary = load_gltf(gltf_files[".glb"])
    del doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]["min"]
    doc["animations"][0]["samplers"][0]["interpolation"] = "CUBIC"
    uri = "data:application/octet-stream;base64," + base64.b64encode(binary).decode()
    doc["buffers"] = [{"byteLength": len(binary), "uri": uri}]
    bad = tmp_path / "bad.gltf"
    bad.write_text(json.dumps(doc))
    (report,) = gltf_reports([bad])
    assert report["numErrors"] > 0


@pytest.mark.parametrize("suffix", GLTF_SUFFIXES)
def test_gltf_reads_back_to_the_simulation_for_every_clip_and_frame(gltf_files, motions, suffix):
    doc, binary = load_gltf(gltf_files[suffix])
    assert [a["name"] for a in doc["animations"]] == [m.name for m in motions]
    for k, m in enumerate(motions):
        pos, quat = gltf_world_poses(doc, binary, k, m.links)
        assert pos.shape[0] == m.n_frames
        for f in range(m.n_frames):
            assert_poses_close(pos[f], quat[f], m.world_pos[f], m.world_quat[f], f"{m.name} frame {f}")


def test_gltf_animation_channels(gltf_files, motions):
    from export_helpers import accessor

    doc, binary = load_gltf(gltf_files[".glb"])
    assert doc["asset"]["version"] == "2.0" and doc["asset"]["extras"]["fps"] == FPS
    link_nodes = {i for i, n in enumerate(doc["nodes"]) if n.get("extras", {}).get("luxogp:link") in motions[0].links}
    assert {doc["nodes"][i]["name"] for i in link_nodes} == {f"lamp_{link}" for link in motions[0].links}
    for anim, m in zip(doc["animations"], motions, strict=True):
        targets = {(c["target"]["node"], c["target"]["path"]) for c in anim["channels"]}
        assert {(n, p) for n in link_nodes for p in ("translation", "rotation")} <= targets
        for ch in anim["channels"]:
            sampler = anim["samplers"][ch["sampler"]]
            assert sampler["interpolation"] == "LINEAR"
            acc = doc["accessors"][sampler["input"]]
            assert "min" in acc and "max" in acc
            times = accessor(doc, binary, sampler["input"])
            assert np.all(np.diff(times) > 0)
            if ch["target"]["path"] == "rotation":
                assert np.allclose(times, np.arange(m.n_frames) / FPS, atol=1e-6)
                q = accessor(doc, binary, sampler["output"]).astype(float)
                assert np.allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-6)
                assert np.all(np.sum(q[1:] * q[:-1], axis=1) >= 0), "quaternion sign flip"
    for node in doc["nodes"]:
        assert "matrix" not in node
    for mesh in doc["meshes"]:
        for prim in mesh["primitives"]:
            assert {"POSITION", "NORMAL"} <= set(prim["attributes"])
            assert "pbrMetallicRoughness" in doc["materials"][prim["material"]]


def test_glb_holds_a_single_clip_too(motions, tmp_path):
    (path,) = export(motions[1], tmp_path / "one.glb")
    (report,) = gltf_reports([path])
    assert report["numErrors"] == 0 and report["numWarnings"] == 0, report["messages"]


# --------------------------------------------------------------------------- meshes, spheres, odd names


def _odd_character(tmp_path: Path):
    """A two-link figure with a sphere, an OBJ and an STL visual, and a link name USD must rename."""
    from luxogp.character import load_character

    folder = tmp_path / "odd"
    folder.mkdir()
    (folder / "tet.obj").write_text("# a tetrahedron\nv 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\n"
                                    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
    (folder / "tri.stl").write_text("solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.1 0 0\n"
                                    "vertex 0 0.1 0\nendloop\nendfacet\nendsolid t\n")
    inertia = ('<inertial><mass value="0.5"/>'
               '<inertia ixx="1e-3" iyy="1e-3" izz="1e-3" ixy="0" ixz="0" iyz="0"/></inertial>')
    (folder / "odd.urdf").write_text(f"""<robot name="odd">
  <link name="body">{inertia}
    <visual><geometry><sphere radius="0.05"/></geometry>
      <material name="red"><color rgba="1 0 0 0.5"/></material></visual>
  </link>
  <link name="arm 2">{inertia}
    <visual><origin xyz="0 0 0.1" rpy="0.3 0.2 0.1"/>
      <geometry><mesh filename="tet.obj" scale="1 2 1"/></geometry></visual>
    <visual><geometry><mesh filename="tri.stl"/></geometry></visual>
  </link>
  <joint name="hinge" type="revolute"><parent link="body"/><child link="arm 2"/>
    <origin xyz="0 0 0.05" rpy="0 0 0.5"/><axis xyz="0 0.6 0.8"/><limit lower="-1" upper="1" effort="1"/></joint>
</robot>
""")
    (folder / "character.yaml").write_text("name: odd\nurdf: odd.urdf\nbase_link: body\nactuated_joints: [hinge]\n"
                                           "pd: {kp: 1, kd: 0.1, torque_limit: 1}\n")
    return load_character(folder)


def _synthetic_motion(character, frames: int = 12) -> Motion:
    rng = np.random.default_rng(3)
    n = len(character.link_order())
    pos = rng.normal(0, 0.2, (frames, n, 3))
    quat = rng.normal(size=(frames, n, 4))
    quat[::2] *= -1  # sign flips the exporter must remove
    return Motion.from_world(name="wiggle", character=character, goal=0.1, fps=12.0, dt=1 / 240,
                             steps=np.arange(frames) * 20, world_pos=pos, world_quat=quat, goal_point=(0.1, 0, 0))


def test_meshes_spheres_and_renamed_links_export_cleanly(tmp_path):
    from pxr import Usd, UsdGeom

    m = _synthetic_motion(_odd_character(tmp_path))
    for physics in (False, True):
        for suffix in USD_SUFFIXES:
            (path,) = export(m, tmp_path / f"odd{int(physics)}{suffix}", ExportOptions(physics=physics, skeleton=False))
            stage = Usd.Stage.Open(str(path))
            assert usd_errors(stage) == []
            assert stage.GetPrimAtPath("/odd/odd_body/odd_body_visual").GetTypeName() == "Mesh"
            arm = stage.GetPrimAtPath("/odd/odd_body/odd_arm_2")
            assert arm.GetDisplayName() == "arm 2"
            mesh = UsdGeom.Mesh(stage.GetPrimAtPath("/odd/odd_body/odd_arm_2/odd_arm_2_visual"))
            assert mesh.GetSubdivisionSchemeAttr().Get() == "none"
            for f in range(m.n_frames):
                p, q = usd_world_poses(stage, ["/odd/odd_body", "/odd/odd_body/odd_arm_2"], f)
                assert_poses_close(p, q, m.world_pos[f], m.world_quat[f], f"{suffix} frame {f}")
    paths = [export(m, tmp_path / f"odd{s}")[0] for s in GLTF_SUFFIXES]
    for report in gltf_reports(paths):
        assert report["numErrors"] == 0 and report["numWarnings"] == 0, report["messages"]
    doc, binary = load_gltf(paths[0])
    p, q = gltf_world_poses(doc, binary, 0, m.links)
    for f in range(m.n_frames):
        assert_poses_close(p[f], q[f], m.world_pos[f], m.world_quat[f], f"glb frame {f}")


# --------------------------------------------------------------------------- writes and mistakes


def test_a_failed_write_leaves_the_old_file_and_no_temporary(motions, tmp_path, monkeypatch):
    target = tmp_path / "motion.glb"
    target.write_bytes(b"the previous export")

    def full_disk(fd):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", full_disk)
    with pytest.raises(LuxoError, match="cannot write: No space left"):
        export(motions, target)
    assert target.read_bytes() == b"the previous export"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["motion.glb"]


def test_a_writer_that_fails_writes_no_file(motions, tmp_path, monkeypatch):
    failing = formats_module.Format(".glb", "export_helpers:failing_writer", True, "")
    monkeypatch.setitem(registry.exporters._entries, "glb", registry.Entry("exporters", "glb", failing, "", "test"))
    with pytest.raises(RuntimeError, match="half-way"):
        export(motions, tmp_path / "x.glb")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name, message", [
    ("motion.fbx", "cannot export to '.fbx'"),
    ("motion", "no suffix"),
])
def test_bad_suffix_is_one_clear_error(motions, tmp_path, name, message):
    with pytest.raises(LuxoError, match=message):
        export(motions, tmp_path / name)


def test_unwritable_output_is_one_clear_error(motions, tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    with pytest.raises(LuxoError, match="cannot create the output folder"):
        export(motions, blocker / "motion.glb")


def test_exports_name_no_path_of_this_machine(usd_files, gltf_files):
    home = str(Path(__file__).resolve().parent.parent).encode()
    for path in [*usd_files.values(), *gltf_files.values()]:
        assert home not in path.read_bytes(), path


# --------------------------------------------------------------------------- command line


@pytest.fixture
def controller_file(tmp_path) -> Path:
    path = tmp_path / "hop.sexp"
    path.write_text(controller_text(0.5))
    return path


def test_cli_exports_several_formats_and_clips(controller_file, tmp_path, capsys):
    out = tmp_path / "out"
    code = main(["export", str(controller_file), "--goal", "0.2", "--goal", "0.3", "-o", str(out / "hop.glb"),
                 "-o", str(out / "hop.usdz"), "--fps", "30", "--physics"])
    assert code == 0
    printed = capsys.readouterr().out
    assert "hop.glb" in printed and "hop_hop_0.300m.usdz" in printed
    doc, _ = load_gltf(out / "hop.glb")
    assert [a["name"] for a in doc["animations"]] == ["hop_0.200m", "hop_0.300m"]
    assert doc["asset"]["extras"]["fps"] == 30.0
    from pxr import Usd

    stage = Usd.Stage.Open(str(out / "hop_hop_0.200m.usdz"))
    assert stage.GetTimeCodesPerSecond() == 30.0 and stage.GetEndTimeCode() == 15


@pytest.mark.parametrize("flags, skeleton", [([], True), (["--no-skeleton"], False), (["--physics"], False),
                                             (["--skeleton"], True)], ids=["default", "no-skeleton", "physics", "on"])
def test_cli_exports_a_skeleton_unless_told_otherwise_or_physics_needs_bodies(controller_file, tmp_path, flags,
                                                                             skeleton):
    # the default is what a studio retargets: one armature (a UsdSkel Skeleton, a glTF skin); --no-skeleton
    # and --physics (a rigid body per link) give an Xform / node per link carrying its own meshes
    from pxr import Usd, UsdSkel

    out = tmp_path / "out"
    assert main(["export", str(controller_file), "--goal", "0.2", "-o", str(out / "m.usda"), "-o",
                 str(out / "m.glb"), *flags]) == 0
    stage = Usd.Stage.Open(str(out / "m.usda"))
    assert stage.GetDefaultPrim().IsA(UsdSkel.Root) == skeleton
    assert sum(p.IsA(UsdSkel.Skeleton) for p in stage.Traverse()) == int(skeleton)
    doc, _ = load_gltf(out / "m.glb")
    assert len(doc.get("skins", [])) == int(skeleton)
    assert ExportOptions().skeleton is True and ExportOptions(physics=True).skeleton is False
    assert ExportConfig().skeleton is None and ExportConfig(physics=True).physics


def test_cli_refuses_a_skeleton_with_physics_in_one_line(controller_file, tmp_path, capsys):
    assert main(["export", str(controller_file), "--goal", "0.2", "-o", str(tmp_path / "m.usda"), "--physics",
                 "--skeleton"]) == 2
    err = capsys.readouterr().err
    assert "a USD skeleton and physics do not go together" in err and err.count("\n") == 1
    assert not (tmp_path / "m.usda").exists()


def test_cli_takes_a_run_folder_and_its_fitness_cases(controller_file, tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    (run / "best_controller.sexp").write_text(controller_file.read_text())
    (run / "best_cases.csv").write_text("goal,final_distance\n0.15,0.01\n0.25,0.02\n")
    assert main(["export", str(run), "-o", str(run / "m.glb")]) == 0
    doc, _ = load_gltf(run / "m.glb")
    assert [a["name"] for a in doc["animations"]] == ["hop_0.150m", "hop_0.250m"]


@pytest.mark.parametrize("args, message", [
    (["{ctl}", "--goal", "0.2", "-o", "{tmp}/m.fbx"], "cannot export to '.fbx'"),
    (["{tmp}/missing.sexp", "--goal", "0.2", "-o", "{tmp}/m.glb"], "no such controller file"),
    (["{tmp}", "--goal", "0.2", "-o", "{tmp}/m.glb"], "run folder has no best_controller.sexp"),
    (["{ctl}", "-o", "{tmp}/m.glb"], "give at least one --goal"),
    (["{ctl}", "--goal", "0.2", "-o", "{tmp}/hop.sexp/m.glb"], "cannot create the output folder"),
])
def test_cli_mistakes_print_one_line(controller_file, tmp_path, capsys, args, message):
    args = [a.format(ctl=controller_file, tmp=tmp_path) for a in args]
    assert main(["export", *args]) == 2
    err = capsys.readouterr().err
    assert message in err
    assert err.count("\n") == 1 and "Traceback" not in err


def test_cli_refuses_a_bad_goal_or_fps(controller_file, capsys):
    for args, message in ((["--goal=-1"], "-1 is outside 0–10 m"),
                          (["--goal", "0.2", "--fps", "0"], "0 is outside 1–240"),
                          (["--goal", "0.2", "--fps", "1e6"], "1e6 is outside 1–240 frames/s"),
                          (["--goal", "0.2", "--preview-size", "4096x4096"], "64–1280 pixels a side")):
        assert main(["export", str(controller_file), *args, "-o", "x.glb"]) == 2
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1 and err.startswith("luxogp: error: export: argument")


# --------------------------------------------------------------------------- end of a run


def test_export_run_writes_the_configured_formats_and_previews(ctx, tmp_path):
    from luxogp.export.run import export_run

    settings = ExportConfig(formats=["usda", "glb"], preview_size=(96, 64))
    written = export_run(ctx, tmp_path, [0.2, 0.3], settings)
    names = sorted(p.name for p in written)
    assert names == sorted(["best_motion_hop_0.200m.usda", "best_motion_hop_0.300m.usda", "best_motion.glb",
                            "preview.gif", "filmstrip.png"])
    assert sorted(p.name for p in tmp_path.iterdir()) == names
    assert not any(p.name.startswith(".") for p in tmp_path.iterdir())


def test_run_exports_the_best_motion_into_its_folder(tiny, tmp_path):
    from luxogp.api import run

    config = tiny(**{"export.enabled": True, "export.formats": ["usdc", "gltf"], "export.preview": False,
                     "cases.count": 1})
    result = run(config, out=tmp_path / "run")
    files = {p.name for p in result.run_dir.iterdir()}
    assert {"best_motion.usdc", "best_motion.gltf", "best_controller.sexp"} <= files
    (report,) = gltf_reports([result.run_dir / "best_motion.gltf"])
    assert report["numErrors"] == 0 and report["numWarnings"] == 0, report["messages"]


# --------------------------------------------------------------------------- conventions: up axis, start frame


@pytest.mark.parametrize("skeleton", [False, True], ids=["rigid", "skeleton"])
@pytest.mark.parametrize("suffix", USD_SUFFIXES)
def test_a_y_up_usd_starting_at_1001_puts_every_link_where_a_y_up_reader_expects_it(motions, tmp_path, suffix,
                                                                                   skeleton):
    from pxr import Usd, UsdGeom, UsdSkel

    from luxogp.export.transforms import z_up_to_y_up_points

    m = motions[0]
    (path,) = export(m, tmp_path / f"y{suffix}", ExportOptions(up_axis="y", start_frame=1001, skeleton=skeleton))
    stage = Usd.Stage.Open(str(path))
    assert usd_errors(stage) == []
    assert UsdGeom.GetStageUpAxis(stage) == "Y"
    assert (stage.GetStartTimeCode(), stage.GetEndTimeCode()) == (1001, 1001 + m.n_frames - 1)
    assert stage.GetDefaultPrim().GetCustomDataByKey("luxogp:start_frame") == 1001
    links = [p for p in stage.Traverse() if p.GetCustomDataByKey("luxogp:link")]
    skel = next((UsdSkel.Skeleton(p) for p in stage.Traverse() if p.IsA(UsdSkel.Skeleton)), None)
    assert (skel is not None, len(links)) == ((True, 0) if skeleton else (False, len(m.links)))
    want = z_up_to_y_up_points(m.world_pos)
    for f in (0, m.n_frames // 2, m.n_frames - 1):
        if skeleton:
            query = UsdSkel.Cache().GetSkelQuery(skel)
            joints = query.ComputeJointWorldTransforms(UsdGeom.XformCache(1001 + f))
            got = [x.ExtractTranslation() for x in joints]
        else:
            got = [UsdGeom.Xformable(p).ComputeLocalToWorldTransform(1001 + f).ExtractTranslation() for p in links]
        assert np.abs(np.array(got) - want[f]).max() < 1e-6, f
    ground = UsdGeom.Xformable(stage.GetPrimAtPath("/Environment/Ground"))
    up = ground.ComputeLocalToWorldTransform(1001).TransformDir((0, 0, 1))
    assert tuple(up) == pytest.approx((0, 1, 0), abs=1e-12)  # the floor faces up the stage's Y


def test_y_up_and_physics_together_are_refused_in_one_line():
    with pytest.raises(ValueError, match="a USD with physics is Z-up only"):
        ExportConfig(physics=True, up_axis="y")
    assert ExportConfig(up_axis="y", start_frame=1).start_frame == 1


# --------------------------------------------------------------------------- a skeleton


def test_a_skinned_gltf_validates_and_moves_every_vertex_with_its_link(motions, tmp_path):
    from export_helpers import accessor

    from luxogp.export.geometry import in_link_frame
    from luxogp.export.transforms import quat_to_matrix

    (path,) = export(motions, tmp_path / "skin.glb", ExportOptions(skeleton=True))
    (report,) = gltf_reports([path])
    assert report["numErrors"] == 0 and report["numWarnings"] == 0, report["messages"][:3]
    assert report["info"]["hasSkins"] and report["info"]["animationCount"] == len(motions)
    doc, binary = load_gltf(path)
    (skin,) = doc["skins"]
    ch = motions[0].character
    assert [doc["nodes"][j]["extras"]["luxogp:link"] for j in skin["joints"]] == list(motions[0].links)
    assert not any("mesh" in doc["nodes"][j] for j in skin["joints"])  # the links carry no mesh of their own
    body = next(n for n in doc["nodes"] if n.get("skin") == 0)
    assert body["name"] == "lamp_body" and doc["nodes"].index(body) in doc["scenes"][0]["nodes"]
    ibm = accessor(doc, binary, skin["inverseBindMatrices"]).reshape(-1, 4, 4).transpose(0, 2, 1)
    # skinning by hand at a frame of each clip: joint world (the rigid export's reading) x IBM x bind vertex
    for a, m in enumerate(motions):
        p, q = gltf_world_poses(doc, binary, a, m.links)
        f = m.n_frames // 2
        prims = doc["meshes"][body["mesh"]]["primitives"]
        visuals = [(i, v) for i, link in enumerate(m.links) for v in ch.links[link].visuals]
        for prim, (i, visual) in zip(prims, visuals, strict=True):
            joints = accessor(doc, binary, prim["attributes"]["JOINTS_0"])
            weights = accessor(doc, binary, prim["attributes"]["WEIGHTS_0"])
            assert (joints[:, 0] == i).all() and (weights[:, 0] == 1.0).all() and (weights[:, 1:] == 0).all()
            bind = accessor(doc, binary, prim["attributes"]["POSITION"]).astype(float)
            world = np.eye(4)
            world[:3, :3] = Z_UP_TO_Y_UP @ quat_to_matrix(q[f, i]) @ Z_UP_TO_Y_UP.T
            world[:3, 3] = Z_UP_TO_Y_UP @ p[f, i]
            skinned = (world @ ibm[i] @ np.c_[bind, np.ones(len(bind))].T).T[:, :3]
            rigid = in_link_frame(visual).transformed(quat_to_matrix(m.world_quat[f, i]), m.world_pos[f, i])
            want = (Z_UP_TO_Y_UP @ rigid.positions.T).T
            assert np.abs(skinned - want).max() < 2e-5, (a, i)


@pytest.mark.parametrize("suffix", USD_SUFFIXES)
def test_a_usd_skeleton_validates_and_skins_every_visual_to_its_links_motion(motions, tmp_path, suffix):
    from pxr import Usd, UsdGeom, UsdSkel

    from luxogp.export.geometry import in_link_frame
    from luxogp.export.transforms import quat_to_matrix

    m = motions[0]
    (path,) = export(m, tmp_path / f"skel{suffix}", ExportOptions(skeleton=True, start_frame=1))
    stage = Usd.Stage.Open(str(path))
    assert usd_errors(stage) == []
    root = UsdSkel.Root(stage.GetDefaultPrim())
    assert root and stage.GetDefaultPrim().GetTypeName() == "SkelRoot"
    skel = UsdSkel.Skeleton(stage.GetPrimAtPath("/lamp/lamp_skeleton"))
    assert list(skel.GetJointNamesAttr().Get()) == list(m.links)
    assert not [p for p in stage.Traverse() if p.GetTypeName() == "Xform" and p.GetPath().HasPrefix("/lamp")]
    cache = UsdSkel.Cache()
    cache.Populate(root, Usd.TraverseInstanceProxies())
    (binding,) = cache.ComputeSkelBindings(root, Usd.TraverseInstanceProxies())
    query = cache.GetSkelQuery(binding.GetSkeleton())
    visuals = {f"lamp_{link}_visual": (i, v) for i, link in enumerate(m.links) for v in m.character.links[link].visuals}
    targets = binding.GetSkinningTargets()
    assert sorted(t.GetPrim().GetName() for t in targets) == sorted(visuals)
    for f in (0, m.n_frames // 2, m.n_frames - 1):
        time = Usd.TimeCode(1 + f)
        joints = query.ComputeJointWorldTransforms(UsdGeom.XformCache(time))
        got = np.array([tuple(x.ExtractTranslation()) for x in joints])
        assert np.abs(got - m.world_pos[f]).max() < 1e-6, f
        skinning = query.ComputeSkinningTransforms(time)
        for target in targets:
            i, visual = visuals[target.GetPrim().GetName()]
            points = UsdGeom.Mesh(target.GetPrim()).GetPointsAttr().Get()
            assert target.ComputeSkinnedPoints(skinning, points, time)
            rigid = in_link_frame(visual).transformed(quat_to_matrix(m.world_quat[f, i]), m.world_pos[f, i])
            assert np.abs(np.array(points) - rigid.positions).max() < 1e-5, (f, i)


def test_a_usd_skeleton_and_physics_are_refused_together():
    with pytest.raises(LuxoError, match="a USD skeleton and physics do not go together"):
        from luxogp.export.usd import build_stage

        build_stage(None, ExportOptions(skeleton=True, physics=True))  # refused before anything is read


def test_a_usd_motion_set_of_a_skeleton_holds_each_clip_on_its_skel_animation(motions, tmp_path):
    # with --skeleton, each clip's variant authors the joint samples of the one SkelAnimation: picking a
    # variant poses the skeleton as that clip, and the joints' world frames are the simulation's links
    from pxr import Usd, UsdGeom, UsdSkel

    (path,) = export(motions, tmp_path / "set.usda", ExportOptions(motion_set=True, skeleton=True, start_frame=1))
    stage = Usd.Stage.Open(str(path))
    assert usd_errors(stage) == []
    prim = stage.GetDefaultPrim()
    assert prim.IsA(UsdSkel.Root)
    clips = prim.GetVariantSets().GetVariantSet("clip")
    names = [m.name.replace(".", "_") for m in motions]
    assert clips.GetVariantNames() == sorted(names)
    skels = [p for p in stage.Traverse() if p.IsA(UsdSkel.Skeleton)]
    assert len(skels) == 1 and len([p for p in stage.Traverse() if p.IsA(UsdSkel.Animation)]) == 1
    for m, name in zip(motions, names, strict=True):
        clips.SetVariantSelection(name)
        query = UsdSkel.Cache().GetSkelQuery(UsdSkel.Skeleton(skels[0]))
        for f in range(0, m.n_frames, 7):
            world = query.ComputeJointWorldTransforms(UsdGeom.XformCache(1 + f))
            got = np.array([list(x.ExtractTranslation()) for x in world])
            assert np.abs(got - m.world_pos[f]).max() < 1e-5, (name, f)  # float samples
        assert prim.GetCustomDataByKey("luxogp:clip") == m.name
    with pytest.raises(LuxoError, match="holds no physics"):
        export(motions, tmp_path / "phys.usda", ExportOptions(motion_set=True, physics=True))


def test_a_usd_motion_set_holds_every_clip_as_a_variant(motions, tmp_path):
    from pxr import Usd, UsdGeom

    (path,) = export(motions, tmp_path / "set.usda", ExportOptions(motion_set=True, skeleton=False, start_frame=1))
    stage = Usd.Stage.Open(str(path))
    assert usd_errors(stage) == []
    prim, env = stage.GetDefaultPrim(), stage.GetPrimAtPath("/Environment")
    clips, places = (p.GetVariantSets().GetVariantSet("clip") for p in (prim, env))
    names = [m.name.replace(".", "_") for m in motions]
    assert clips.GetVariantNames() == sorted(names) and clips.GetVariantSelection() == names[0]
    assert stage.GetEndTimeCode() == max(m.n_frames for m in motions)
    links = [p for p in stage.Traverse() if p.GetCustomDataByKey("luxogp:link")]
    marker = UsdGeom.Xformable(stage.GetPrimAtPath("/Environment/GoalMarker"))
    for m, name in zip(motions, names, strict=True):
        clips.SetVariantSelection(name)
        places.SetVariantSelection(name)
        assert prim.GetCustomDataByKey("luxogp:clip") == m.name and prim.GetCustomDataByKey("luxogp:goal") == m.goal
        for f in range(0, m.n_frames, 7):
            got = [UsdGeom.Xformable(p).ComputeLocalToWorldTransform(1 + f).ExtractTranslation() for p in links]
            assert np.abs(np.array(got) - m.world_pos[f]).max() < 1e-9, (name, f)
        assert tuple(marker.ComputeLocalToWorldTransform(1).ExtractTranslation()) == pytest.approx(m.goal_point)
    assert len(export(motions, tmp_path / "apart.usda")) == len(motions)  # without the set: a file per clip
    from luxogp.export.formats import export_bytes

    with pytest.raises(LuxoError, match="holds one clip"):
        export_bytes(motions, ".usda")
