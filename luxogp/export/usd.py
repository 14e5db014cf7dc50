"""USD writer: one clip per stage, Z-up, metres, kilograms, time codes = frames.

Layout (``/lamp`` is the default prim; referencing the file brings only it).  By default the character is a
UsdSkel asset, one armature in Blender that can be retargeted::

    /lamp                   SkelRoot, kind=component, doc names the tool
      lamp_skeleton         Skeleton: a joint per link (``base/lower_arm/...``, named after the URDF's links),
                            bind and rest pose the first frame's
        lamp_motion         SkelAnimation: a translation and rotation per joint per frame
      lamp_base_visual      Mesh (the URDF shape tessellated, as the glTF writer does; normals, extent), its
                            points in its link's frame, bound to that link's joint alone
                            (``primvars:skel:jointIndices``, weight 1, ``geomBindTransform`` the bind pose)
      lamp_<m>_material     UsdPreviewSurface materials from the URDF colours, beside the meshes (no scope:
                            an importer makes an empty object of one)
    /Environment            (optional) ground plane, the task's props (limbo_pole) and goal marker, as meshes

Without ``skeleton`` (and always with ``physics``) each link is an Xform carrying its own meshes::

    /lamp                   Xform
      lamp_base             Xform: xformOp:translate (double3) + xformOp:orient (quatd), time-sampled
                            (parent-relative; with physics, world transforms after !resetXformStack!)
        lamp_base_visual    Mesh, bound to its material
        lamp_lower_arm      Xform, child link, relative to its parent link ...
      Physics/<joint>       (optional) UsdPhysics joints
    /PhysicsScene           (optional) gravity

Every prim an importer makes an object of is named after the character first, as the glTF writer's nodes
are, so that two characters imported into one scene keep their names apart; the link's own name is its
``luxogp:link`` custom data (rigid) or its joint's name (skeleton).  Every piece of geometry is a Mesh:
Blender drops the material binding of a Cube or Cylinder gprim, so the character would arrive grey with
ten-sided cylinders.

Frame f is time code ``start_frame + f`` (0 by default; studios start shots at 1 or 1001);
``timeCodesPerSecond`` = ``framesPerSecond`` = fps.  With ``up_axis`` y (ARKit, a Y-up Maya or Houdini scene)
the stage is Y-up and ``/lamp`` and ``/Environment`` turn luxogp's Z-up world a quarter turn about x
(``xformOp:rotateX`` -90): every point lands where a Y-up reader expects it, the data below unchanged.
"""

from __future__ import annotations

import math
import tempfile
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from pxr import Gf, Kind, Sdf, Tf, Usd, UsdGeom, UsdPhysics, UsdShade, UsdSkel, Vt

from luxogp._version import __version__
from luxogp.character import Visual
from luxogp.errors import LuxoError
from luxogp.export.environment import GROUND_RGBA, MARKER_RGBA, MARKER_SIZE, ground_square
from luxogp.export.formats import ExportOptions
from luxogp.export.geometry import box, cylinder, in_link_frame, tessellate
from luxogp.export.motion import Motion, scene_name
from luxogp.export.transforms import quat_between, quat_from_rpy, quat_multiply

TOOL = f"luxogp {__version__}"


# --------------------------------------------------------------------------- public entry points


def usda_bytes(motions: Sequence[Motion], options: ExportOptions) -> bytes:
    stage = _stage(motions, options)  # keep the stage alive: layer handles are weak
    return stage.GetRootLayer().ExportToString().encode("utf-8")


def usdc_bytes(motions: Sequence[Motion], options: ExportOptions) -> bytes:
    with tempfile.TemporaryDirectory(prefix="luxogp-usd-") as tmp:
        path = Path(tmp) / "motion.usdc"
        _export_layer(_stage(motions, options), path)
        return path.read_bytes()


def usdz_bytes(motions: Sequence[Motion], options: ExportOptions) -> bytes:
    """A usdz package whose root layer is a binary crate (stored, 64-byte aligned)."""
    with tempfile.TemporaryDirectory(prefix="luxogp-usd-") as tmp:
        crate = Path(tmp) / f"{_identifier(motions[0].character.name)}.usdc"
        package = Path(tmp) / "motion.usdz"
        _export_layer(_stage(motions, options), crate)
        writer = Sdf.ZipFileWriter.CreateNew(str(package))
        writer.AddFile(str(crate), crate.name)
        if not writer.Save():
            raise RuntimeError("could not write the usdz package")
        return package.read_bytes()


def _stage(motions: Sequence[Motion], options: ExportOptions) -> Usd.Stage:
    """One clip's stage, or with ``options.motion_set`` and several clips a motion set: one stage whose ``clip``
    variant set (on the character, and on the environment for the goal marker) picks the clip."""
    if len(motions) == 1:
        return build_stage(motions[0], options)
    if not options.motion_set:
        raise LuxoError(f"a USD file holds one clip; got {len(motions)} (a motion set holds several)")
    return build_motion_set(motions, options)


def _export_layer(stage: Usd.Stage, path: Path) -> None:
    if not stage.GetRootLayer().Export(str(path)):
        raise RuntimeError(f"USD could not export {path.suffix}")


# --------------------------------------------------------------------------- the stage


def build_stage(motion: Motion, options: ExportOptions | None = None, animate: bool = True) -> Usd.Stage:
    """An in-memory stage holding the character, its motion and (optionally) its environment (``animate``
    False: the links' transforms left for a motion set's variants to author)."""
    options = options or ExportOptions()
    stage = Usd.Stage.CreateInMemory("motion.usda")
    y_up = options.up_axis == "y"
    if y_up and options.physics:
        raise LuxoError("a USD with physics is Z-up only (its rigid bodies carry world transforms)")
    if options.skeleton and options.physics:
        raise LuxoError("a USD skeleton and physics do not go together (physics needs a rigid body per link)")
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y if y_up else UsdGeom.Tokens.z)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    UsdPhysics.SetStageKilogramsPerUnit(stage, 1.0)
    stage.SetTimeCodesPerSecond(motion.fps)
    stage.SetFramesPerSecond(motion.fps)
    first = options.start_frame
    stage.SetStartTimeCode(first)
    stage.SetEndTimeCode(first + motion.n_frames - 1)
    stage.GetRootLayer().documentation = _doc(motion)

    ch = motion.character
    root_name = _identifier(ch.name)
    root = (UsdSkel.Root if options.skeleton else UsdGeom.Xform).Define(stage, f"/{root_name}")
    prim = root.GetPrim()
    stage.SetDefaultPrim(prim)
    Usd.ModelAPI(prim).SetKind(Kind.Tokens.component)
    prim.SetDocumentation(_doc(motion))
    if animate:  # a motion set's variants say which clip, goal and case
        _clip_metadata(prim, motion)
    prim.SetCustomDataByKey("luxogp:fps", motion.fps)
    prim.SetCustomDataByKey("luxogp:tool", TOOL)
    prim.SetCustomDataByKey("luxogp:start_frame", first)
    if y_up:  # luxogp's Z-up world turned into the stage's Y-up: a quarter turn about x at the top
        root.AddRotateXOp().Set(-90.0)

    names = _Names()
    looks = _Materials(stage, root.GetPath(), names, owner=ch.name)
    if options.skeleton:
        _define_skeleton(stage, motion, root.GetPath(), names, looks, first, animate=animate)
        link_paths = []
    else:
        link_paths = _define_links(stage, motion, root.GetPath(), names, looks, world=options.physics, first=first,
                                   animate=animate)
    if options.physics:
        _define_physics(stage, motion, root.GetPath(), link_paths, names)
    if options.ground or options.goal_marker or motion.props:
        _define_environment(stage, motion, options, root_name, place=animate)
    return stage


def _doc(motion: Motion) -> str:
    s = motion.summary
    extra = ""
    if s.get("final_distance") is not None:
        extra += f"; final distance {100 * s['final_distance']:.1f} cm"
    if s.get("fitness") is not None:
        extra += f", fitness {s['fitness']:.3f}"
    if motion.stopped_at is not None:
        extra += f"; the simulation failed at {motion.stopped_at:.3f} s and the last pose is held"
    return (f"{motion.character.name}: clip '{motion.name}' (goal {motion.goal:g} m), "
            f"{motion.n_frames} frames at {motion.fps:g} fps{extra}. Exported by {TOOL}.")


class _Names:
    """Valid, de-duplicated prim names per parent path."""

    def __init__(self) -> None:
        self.used: dict[Sdf.Path, set[str]] = {}

    def take(self, parent: Sdf.Path, wanted: str) -> str:
        used = self.used.setdefault(parent, set())
        base = _identifier(wanted)
        name, n = base, 1
        while name in used:
            name = f"{base}_{n}"
            n += 1
        used.add(name)
        return name


def _prefixed(motion: Motion, name: str) -> str:
    return scene_name(motion.character.name, name)


def _visual_name(motion: Motion, link: str, visual: Visual) -> str:
    return _prefixed(motion, f"{link}_{visual.name or 'visual'}")


def _identifier(text: str) -> str:
    name = Tf.MakeValidIdentifier(text or "_")
    return name if Sdf.Path.IsValidIdentifier(name) else "_" + name


def _gf_quatd(q) -> Gf.Quatd:
    x, y, z, w = (float(v) for v in q)
    return Gf.Quatd(w, Gf.Vec3d(x, y, z))


def _gf_quatf(q) -> Gf.Quatf:
    x, y, z, w = (float(v) for v in q)
    return Gf.Quatf(w, Gf.Vec3f(x, y, z))


# --------------------------------------------------------------------------- links and visuals


def _define_links(stage: Usd.Stage, motion: Motion, root: Sdf.Path, names: _Names,
                  looks: _Materials, world: bool = False, first: int = 0, animate: bool = True) -> list[Sdf.Path]:
    """One Xform per link, nested as the URDF tree; transforms parent-relative unless ``world``.

    UsdPhysics forbids a rigid body under another unless it resets the xform
    stack, so with physics every link resets it and carries its world transform.
    """
    paths: list[Sdf.Path] = []
    for link, parent in zip(motion.links, motion.parents, strict=True):
        parent_path = root if parent < 0 else paths[parent]
        path = parent_path.AppendChild(names.take(parent_path, _prefixed(motion, link)))
        paths.append(path)
        xf = UsdGeom.Xform.Define(stage, path)
        if _identifier(link) != link:
            xf.GetPrim().SetDisplayName(link)
        xf.GetPrim().SetCustomDataByKey("luxogp:link", link)
        xf.AddTranslateOp(UsdGeom.XformOp.PrecisionDouble)
        xf.AddOrientOp(UsdGeom.XformOp.PrecisionDouble)
        if world:
            xf.SetResetXformStack(True)
        for visual in motion.character.links[link].visuals:
            _define_visual(stage, path.AppendChild(names.take(path, _visual_name(motion, link, visual))), visual,
                           looks)
    if animate:
        _animate_links(stage, motion, paths, first, world)
    return paths


def _animate_links(stage: Usd.Stage, motion: Motion, paths: Sequence[Sdf.Path], first: int = 0,
                   world: bool = False) -> None:
    """Each link's translate and orient: the first frame as the default value, every frame as a time sample
    (authored where the stage's edit target is: the layer, or a motion set's variant)."""
    for i, path in enumerate(paths):
        translate, orient = UsdGeom.Xformable(stage.GetPrimAtPath(path)).GetOrderedXformOps()
        if world:
            pos, quat = motion.world_pos[:, i], motion.world_quat[:, i]
        else:
            pos, quat = motion.local_pos[:, i], motion.local_quat[:, i]
        translate.Set(Gf.Vec3d(*pos[0]))  # the default (static) value: the first frame
        orient.Set(_gf_quatd(quat[0]))
        t_attr, o_attr = translate.GetAttr(), orient.GetAttr()
        for f in range(motion.n_frames):
            t_attr.Set(Gf.Vec3d(*pos[f]), Usd.TimeCode(first + f))
            o_attr.Set(_gf_quatd(quat[f]), Usd.TimeCode(first + f))


def build_motion_set(motions: Sequence[Motion], options: ExportOptions) -> Usd.Stage:
    """Several clips of one character in one stage, to pick from: the character and its environment defined
    once, and a variant per clip (named by clip, so by goal) in a ``clip`` variant set on ``/lamp`` that
    authors the links' motion (with ``skeleton``, the SkelAnimation's samples) and the clip's metadata, with
    the same set on ``/Environment`` placing its goal marker and props.  The first clip is selected; the time
    range covers the longest."""
    first = motions[0]
    if options.physics:
        raise LuxoError("a USD motion set holds no physics (its rigid bodies would need a clip each)")
    for m in motions[1:]:
        if m.links != first.links or m.character.name != first.character.name or m.fps != first.fps:
            raise LuxoError("the clips of a motion set must animate one character at one frame rate")
    names = [_identifier(m.name) for m in motions]
    if len(set(names)) != len(names):
        raise LuxoError("the clips of a motion set must have distinct names")
    stage = build_stage(first, options, animate=False)
    start = options.start_frame
    stage.SetEndTimeCode(start + max(m.n_frames for m in motions) - 1)
    prim = stage.GetDefaultPrim()
    paths = [p.GetPath() for p in Usd.PrimRange(prim) if p.GetCustomDataByKey("luxogp:link")]
    anim = next((UsdSkel.Animation(p) for p in Usd.PrimRange(prim) if p.IsA(UsdSkel.Animation)), None)
    env = next((p for p in stage.GetPseudoRoot().GetChildren() if p.GetName().startswith("Environment")), None)
    sets = [prim.GetVariantSets().AddVariantSet("clip")]
    if env is not None:
        sets.append(env.GetVariantSets().AddVariantSet("clip"))
    for m, name in zip(motions, names, strict=True):
        for vset in sets:
            vset.AddVariant(name)
            vset.SetVariantSelection(name)
        with sets[0].GetVariantEditContext():
            if anim is not None:  # a skeleton: the clip's samples on its one SkelAnimation
                _animate_skeleton(anim, m, start)
            else:
                _animate_links(stage, m, paths, start)
            _clip_metadata(prim, m)
        if env is not None:
            with sets[1].GetVariantEditContext():
                _place_environment(stage, env, m)
    for vset in sets:
        vset.SetVariantSelection(names[0])
    prim.SetCustomDataByKey("luxogp:clips", Vt.StringArray(names))
    prim.SetDocumentation(f"{first.character.name}: a motion set of {len(motions)} clips (the 'clip' variant set: "
                          f"{', '.join(names)}), {first.fps:g} fps. Exported by {TOOL}.")
    return stage


def _clip_metadata(prim: Usd.Prim, motion: Motion) -> None:
    """Which clip the character's prim plays: its name, goal and every parameter of its case (the bearing, the
    pole height), as customData (authored where the edit target is: the layer, or a motion set's variant)."""
    prim.SetCustomDataByKey("luxogp:clip", motion.name)
    prim.SetCustomDataByKey("luxogp:goal", motion.goal)
    for key, value in motion.case.items():
        prim.SetCustomDataByKey(f"luxogp:case:{key}", float(value))


def _place_environment(stage: Usd.Stage, env: Usd.Prim, motion: Motion) -> None:
    """A clip's goal marker and props, where its case put them (in a motion set's variant)."""
    marker = env.GetChild("GoalMarker")
    if marker:
        (translate,) = UsdGeom.Xformable(marker).GetOrderedXformOps()
        translate.Set(Gf.Vec3d(*motion.goal_point))
    for placed in motion.props:
        child = env.GetChild(_identifier(placed.prop.name))
        if child:
            translate, orient = UsdGeom.Xformable(child).GetOrderedXformOps()
            translate.Set(Gf.Vec3d(*placed.position))
            orient.Set(_gf_quatd(placed.quaternion))


def _matrix(pos, quat) -> Gf.Matrix4d:
    return Gf.Matrix4d(Gf.Rotation(_gf_quatd(quat)), Gf.Vec3d(*(float(v) for v in pos)))


def _define_skeleton(stage: Usd.Stage, motion: Motion, root: Sdf.Path, names: _Names, looks: _Materials,
                     first: int = 0, animate: bool = True) -> UsdSkel.Skeleton:
    """The links as a UsdSkel Skeleton (a joint per link, named after it; bind and rest pose the first frame's),
    its motion a SkelAnimation, and every visual a mesh under the SkelRoot bound rigidly to its link's joint."""
    joint_names: list[str] = []
    taken = _Names()
    for link, parent in zip(motion.links, motion.parents, strict=True):
        above = Sdf.Path("/") if parent < 0 else Sdf.Path("/" + joint_names[parent])
        name = taken.take(above, link)
        joint_names.append(name if parent < 0 else f"{joint_names[parent]}/{name}")
    joints = Vt.TokenArray(joint_names)
    n = len(joint_names)
    skel = UsdSkel.Skeleton.Define(stage, root.AppendChild(names.take(root, _prefixed(motion, "skeleton"))))
    skel.CreateJointsAttr(joints)
    skel.CreateJointNamesAttr(Vt.TokenArray(list(motion.links)))  # the URDF's own names
    bind = [_matrix(motion.world_pos[0, i], motion.world_quat[0, i]) for i in range(n)]
    skel.CreateBindTransformsAttr(Vt.Matrix4dArray(bind))
    skel.CreateRestTransformsAttr(Vt.Matrix4dArray([_matrix(motion.local_pos[0, i], motion.local_quat[0, i])
                                                    for i in range(n)]))
    anim = UsdSkel.Animation.Define(stage, skel.GetPath().AppendChild(_identifier(_prefixed(motion, "motion"))))
    anim.CreateJointsAttr(joints)
    anim.CreateTranslationsAttr()
    anim.CreateRotationsAttr()
    anim.CreateScalesAttr(Vt.Vec3hArray([Gf.Vec3h(1.0, 1.0, 1.0)] * n))
    if animate:  # else a motion set's variants author each clip's samples
        _animate_skeleton(anim, motion, first)
    UsdSkel.BindingAPI.Apply(skel.GetPrim()).CreateAnimationSourceRel().SetTargets([anim.GetPath()])
    for i, link in enumerate(motion.links):
        for visual in motion.character.links[link].visuals:
            tri = in_link_frame(visual)
            mesh = _mesh(stage, root.AppendChild(names.take(root, _visual_name(motion, link, visual))),
                         tri.positions, tri.triangles, tri.normals)
            _finish_gprim(mesh, visual.rgba, looks.get(visual.material, visual.rgba))
            binding = UsdSkel.BindingAPI.Apply(mesh.GetPrim())
            binding.CreateSkeletonRel().SetTargets([skel.GetPath()])
            binding.CreateJointIndicesPrimvar(True, 1).Set(Vt.IntArray([i]))
            binding.CreateJointWeightsPrimvar(True, 1).Set(Vt.FloatArray([1.0]))
            binding.CreateGeomBindTransformAttr(bind[i])  # its points are in its link's frame
    return skel


def _animate_skeleton(anim: UsdSkel.Animation, motion: Motion, first: int = 0) -> None:
    """A clip's joint translations and rotations on a SkelAnimation, a time sample per frame from ``first``."""
    translations, rotations = anim.GetTranslationsAttr(), anim.GetRotationsAttr()
    for f in range(motion.n_frames):
        time = Usd.TimeCode(first + f)
        translations.Set(Vt.Vec3fArray([Gf.Vec3f(*(float(v) for v in p)) for p in motion.local_pos[f]]), time)
        rotations.Set(Vt.QuatfArray([_gf_quatf(q) for q in motion.local_quat[f]]), time)


def _define_visual(stage: Usd.Stage, path: Sdf.Path, visual: Visual, looks: _Materials) -> UsdGeom.Mesh:
    """The visual tessellated (:func:`luxogp.export.geometry.tessellate`: its scale applied), placed by its
    URDF origin."""
    tri = tessellate(visual)
    mesh = _mesh(stage, path, tri.positions, tri.triangles, tri.normals)
    if any(visual.xyz):
        mesh.AddTranslateOp(UsdGeom.XformOp.PrecisionDouble).Set(Gf.Vec3d(*visual.xyz))
    if any(visual.rpy):
        mesh.AddOrientOp(UsdGeom.XformOp.PrecisionDouble).Set(_gf_quatd(quat_from_rpy(visual.rpy)))
    _finish_gprim(mesh, visual.rgba, looks.get(visual.material, visual.rgba))
    return mesh


def _mesh(stage: Usd.Stage, path: Sdf.Path, points: np.ndarray, triangles: np.ndarray,
          normals: np.ndarray | None = None) -> UsdGeom.Mesh:
    mesh = UsdGeom.Mesh.Define(stage, path)
    mesh.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(np.asarray(points, dtype=np.float32)))
    mesh.CreateFaceVertexCountsAttr(Vt.IntArray.FromNumpy(np.full(len(triangles), 3, dtype=np.int32)))
    mesh.CreateFaceVertexIndicesAttr(Vt.IntArray.FromNumpy(np.asarray(triangles, dtype=np.int32).ravel()))
    mesh.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)  # polygonal, not a subdivision surface
    if normals is not None:
        mesh.CreateNormalsAttr(Vt.Vec3fArray.FromNumpy(np.asarray(normals, dtype=np.float32)))
        mesh.SetNormalsInterpolation(UsdGeom.Tokens.vertex)
    return mesh


def _finish_gprim(gprim: UsdGeom.Gprim, rgba, material: UsdShade.Material) -> None:
    """Extent, display colour/opacity and material binding."""
    extent = UsdGeom.Boundable.ComputeExtentFromPlugins(gprim, Usd.TimeCode.Default())
    gprim.CreateExtentAttr(extent)
    gprim.CreateDisplayColorPrimvar(UsdGeom.Tokens.constant).Set(Vt.Vec3fArray([Gf.Vec3f(*rgba[:3])]))
    if rgba[3] < 1.0:
        gprim.CreateDisplayOpacityPrimvar(UsdGeom.Tokens.constant).Set(Vt.FloatArray([float(rgba[3])]))
    UsdShade.MaterialBindingAPI.Apply(gprim.GetPrim()).Bind(material)


class _Materials:
    """One UsdPreviewSurface material per distinct (URDF material name, colour), as children of ``parent``
    named apart from its other children (``names``)."""

    def __init__(self, stage: Usd.Stage, parent: Sdf.Path, names: _Names, owner: str = "") -> None:
        self.stage, self.parent, self.names, self.owner = stage, parent, names, owner  # owner: the character
        self.cache: dict[tuple[str, tuple[float, ...]], UsdShade.Material] = {}

    def get(self, name: str, rgba) -> UsdShade.Material:
        key = (name, tuple(float(v) for v in rgba))
        if key not in self.cache:
            wanted = f"{name or 'material'}_material"
            path = self.parent.AppendChild(self.names.take(self.parent, scene_name(self.owner, wanted)
                                                           if self.owner else wanted))
            self.cache[key] = preview_material(self.stage, path, rgba)
        return self.cache[key]


def preview_material(stage: Usd.Stage, path: Sdf.Path, rgba, roughness: float = 0.6) -> UsdShade.Material:
    material = UsdShade.Material.Define(stage, path)
    shader = UsdShade.Shader.Define(stage, path.AppendChild("PreviewSurface"))
    shader.CreateIdAttr("UsdPreviewSurface")
    shader.CreateInput("diffuseColor", Sdf.ValueTypeNames.Color3f).Set(Gf.Vec3f(*(float(c) for c in rgba[:3])))
    shader.CreateInput("roughness", Sdf.ValueTypeNames.Float).Set(float(roughness))
    shader.CreateInput("metallic", Sdf.ValueTypeNames.Float).Set(0.0)
    if rgba[3] < 1.0:
        shader.CreateInput("opacity", Sdf.ValueTypeNames.Float).Set(float(rgba[3]))
    material.CreateSurfaceOutput().ConnectToSource(shader.ConnectableAPI(), "surface")
    return material


# --------------------------------------------------------------------------- physics


def _define_physics(stage: Usd.Stage, motion: Motion, root: Sdf.Path, link_paths: list[Sdf.Path],
                    names: _Names) -> None:
    """Rigid bodies, masses, joints with limits and the PD springs as drives."""
    ch = motion.character
    scene = UsdPhysics.Scene.Define(stage, "/PhysicsScene")
    scene.CreateGravityDirectionAttr(Gf.Vec3f(0.0, 0.0, -1.0))
    scene.CreateGravityMagnitudeAttr(float(motion.gravity))
    UsdPhysics.ArticulationRootAPI.Apply(stage.GetPrimAtPath(root))
    by_link = dict(zip(motion.links, link_paths, strict=True))
    for link, path in by_link.items():
        prim = stage.GetPrimAtPath(path)
        UsdPhysics.RigidBodyAPI.Apply(prim)
        if ch.links[link].mass > 0:
            UsdPhysics.MassAPI.Apply(prim).CreateMassAttr(float(ch.links[link].mass))
        for child in prim.GetChildren():
            if child.IsA(UsdGeom.Gprim):
                UsdPhysics.CollisionAPI.Apply(child)
                if child.IsA(UsdGeom.Mesh):
                    UsdPhysics.MeshCollisionAPI.Apply(child).CreateApproximationAttr(UsdPhysics.Tokens.convexHull)
    scope = root.AppendChild(names.take(root, "Physics"))
    UsdGeom.Scope.Define(stage, scope)
    actuated = {name: i for i, name in enumerate(ch.actuated)}
    for joint in ch.joints.values():
        path = scope.AppendChild(_identifier(joint.name))
        rot0 = quat_from_rpy(joint.rpy)
        if joint.type in ("revolute", "continuous", "prismatic"):
            align = quat_between((1.0, 0.0, 0.0), joint.axis)  # USD joints turn about their local X
            cls = UsdPhysics.PrismaticJoint if joint.type == "prismatic" else UsdPhysics.RevoluteJoint
            usd_joint = cls.Define(stage, path)
            usd_joint.CreateAxisAttr(UsdPhysics.Tokens.x)
            rot0, rot1 = quat_multiply(rot0, align), align
            if joint.type != "continuous":
                unit = 1.0 if joint.type == "prismatic" else 180.0 / math.pi
                usd_joint.CreateLowerLimitAttr(float(joint.lower * unit))
                usd_joint.CreateUpperLimitAttr(float(joint.upper * unit))
        else:
            usd_joint = UsdPhysics.FixedJoint.Define(stage, path)
            rot1 = np.array([0.0, 0.0, 0.0, 1.0])
        usd_joint.CreateBody0Rel().SetTargets([by_link[joint.parent]])
        usd_joint.CreateBody1Rel().SetTargets([by_link[joint.child]])
        usd_joint.CreateLocalPos0Attr(Gf.Vec3f(*joint.xyz))
        usd_joint.CreateLocalRot0Attr(_gf_quatf(rot0))
        usd_joint.CreateLocalPos1Attr(Gf.Vec3f(0.0, 0.0, 0.0))
        usd_joint.CreateLocalRot1Attr(_gf_quatf(rot1))
        if joint.name in actuated and joint.type != "prismatic":
            i = actuated[joint.name]
            drive = UsdPhysics.DriveAPI.Apply(usd_joint.GetPrim(), UsdPhysics.Tokens.angular)
            per_degree = math.pi / 180.0  # USD drives work in degrees
            drive.CreateTypeAttr(UsdPhysics.Tokens.force)
            drive.CreateStiffnessAttr(float(ch.kp[i] * per_degree))
            drive.CreateDampingAttr(float(ch.kd[i] * per_degree))
            drive.CreateMaxForceAttr(float(ch.torque_limit[i]))
            drive.CreateTargetPositionAttr(float(math.degrees(ch.neutral[i])))


# --------------------------------------------------------------------------- environment


def _define_environment(stage: Usd.Stage, motion: Motion, options: ExportOptions, root_name: str,
                        place: bool = True) -> None:
    """The ground, the task's props and the goal marker (``place`` False: the props and the marker left for a
    motion set's variants to place)."""
    env_name = "Environment" if root_name != "Environment" else "Environment_1"
    env = UsdGeom.Xform.Define(stage, f"/{env_name}")
    env.GetPrim().SetDocumentation("Floor and goal for looking at the motion; not part of the character asset.")
    if options.up_axis == "y":
        env.AddRotateXOp().Set(-90.0)
    env_path = env.GetPath()
    names = _Names()
    looks = _Materials(stage, env_path, names)
    if options.ground:
        cx, cy, half = ground_square(motion)
        points = np.array([[cx - half, cy - half, 0], [cx + half, cy - half, 0],
                           [cx + half, cy + half, 0], [cx - half, cy + half, 0]], dtype=float)
        ground = _mesh(stage, env_path.AppendChild(names.take(env_path, "Ground")), points,
                       np.array([[0, 1, 2], [0, 2, 3]]), np.array([[0.0, 0.0, 1.0]] * 4))
        _finish_gprim(ground, GROUND_RGBA, looks.get("ground", GROUND_RGBA))
        if options.physics:
            UsdPhysics.CollisionAPI.Apply(ground.GetPrim())
            UsdPhysics.MeshCollisionAPI.Apply(ground.GetPrim()).CreateApproximationAttr(UsdPhysics.Tokens.none)
    for placed in motion.props:  # the task's props (limbo's pole), where this clip's case put them: a mesh each
        prop = placed.prop
        tri = cylinder(*prop.size[:2]) if prop.shape == "cylinder" else box(prop.size)
        shape = _mesh(stage, env_path.AppendChild(names.take(env_path, prop.name)), tri.positions, tri.triangles,
                      tri.normals)
        shape.GetPrim().SetDocumentation(f"The task's prop {prop.name!r}, as the case placed it; it collides.")
        translate = shape.AddTranslateOp(UsdGeom.XformOp.PrecisionDouble)
        orient = shape.AddOrientOp(UsdGeom.XformOp.PrecisionDouble)
        if place:
            translate.Set(Gf.Vec3d(*placed.position))
            orient.Set(_gf_quatd(placed.quaternion))
        _finish_gprim(shape, prop.rgba, looks.get(prop.name, prop.rgba))
        if options.physics:
            UsdPhysics.CollisionAPI.Apply(shape.GetPrim())
            UsdPhysics.MeshCollisionAPI.Apply(shape.GetPrim()).CreateApproximationAttr(UsdPhysics.Tokens.convexHull)
    if options.goal_marker:
        marker = UsdGeom.Xform.Define(stage, env_path.AppendChild(names.take(env_path, "GoalMarker")))
        marker.GetPrim().SetDocumentation(f"The goal, {motion.goal:g} m from the start.")
        translate = marker.AddTranslateOp(UsdGeom.XformOp.PrecisionDouble)
        if place:
            translate.Set(Gf.Vec3d(*motion.goal_point))
        material = looks.get("goal", MARKER_RGBA)
        stroke = box(MARKER_SIZE)
        for k, angle in enumerate((45.0, -45.0)):
            bar = _mesh(stage, marker.GetPath().AppendChild(f"GoalMarker_stroke{k}"), stroke.positions,
                        stroke.triangles, stroke.normals)
            bar.AddTranslateOp(UsdGeom.XformOp.PrecisionDouble).Set(Gf.Vec3d(0, 0, MARKER_SIZE[2] / 2))
            bar.AddRotateZOp().Set(angle)
            _finish_gprim(bar, MARKER_RGBA, material)
