"""glTF 2.0 writer: Y-up, metres, one node per link, one named animation per clip.

Written directly as JSON plus one binary buffer (no library in between, so
every accessor, alignment and bound is ours to check).  Positions and
rotations are converted from luxogp's Z-up world: (x, y, z) -> (x, z, -y),
which is the -90 degree turn about X that glTF importers undo.

Nodes::

    lamp              the character (identity), children: the root link
      lamp_base       translation + rotation animated, mesh = its visuals (extras: luxogp:link = base)
        lamp_lower_arm  parent-relative, like the URDF tree ...
    lamp_body         (skeleton) the visuals as one skinned mesh, each vertex bound to its link's joint
    Ground            (optional) floor square
    GoalMarker        (optional) an X on the floor; each clip moves it to its goal

With ``skeleton`` the link nodes are the joints of a skin (inverse bind matrices of the first frame's pose,
which importers take as the rest pose) and carry no mesh; the visuals become one skinned mesh whose every
vertex has weight 1 on its own link, so the motion is the same rigid motion, but arrives in Blender as one
armature that can be retargeted.
"""

from __future__ import annotations

import base64
import json
import math
import struct
from collections.abc import Sequence
from typing import Any

import numpy as np

from luxogp._version import __version__
from luxogp.errors import LuxoError
from luxogp.export.environment import GROUND_RGBA, MARKER_RGBA, MARKER_SIZE, ground_square
from luxogp.export.formats import ExportOptions
from luxogp.export.geometry import TriMesh, box, cylinder, in_link_frame
from luxogp.export.motion import Motion, scene_name
from luxogp.export.transforms import (
    Z_UP_TO_Y_UP,
    normalize,
    quat_continuous,
    quat_to_matrix,
    z_up_to_y_up_points,
    z_up_to_y_up_quats,
)

FLOAT, UINT16, UINT32 = 5126, 5123, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963


def glb_bytes(motions: Sequence[Motion], options: ExportOptions) -> bytes:
    doc, binary = build_gltf(motions, options)
    doc["buffers"] = [{"byteLength": len(binary)}]
    text = json.dumps(doc, separators=(",", ":")).encode("utf-8")
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    total = 12 + 8 + len(text) + 8 + len(binary)
    return b"".join([
        struct.pack("<4sII", b"glTF", 2, total),
        struct.pack("<I4s", len(text), b"JSON"), text,
        struct.pack("<I4s", len(binary), b"BIN\0"), binary,
    ])


def gltf_bytes(motions: Sequence[Motion], options: ExportOptions) -> bytes:
    """JSON glTF with its buffer embedded as a data URI: one self-contained file."""
    doc, binary = build_gltf(motions, options)
    uri = "data:application/octet-stream;base64," + base64.b64encode(binary).decode("ascii")
    doc["buffers"] = [{"byteLength": len(binary), "uri": uri}]
    return (json.dumps(doc, indent=1) + "\n").encode("utf-8")


class _Buffer:
    """One binary buffer; one bufferView per accessor, each 4-byte aligned."""

    def __init__(self) -> None:
        self.chunks: list[bytes] = []
        self.size = 0
        self.views: list[dict[str, Any]] = []
        self.accessors: list[dict[str, Any]] = []

    def add(self, data: np.ndarray, kind: str, *, target: int | None = None, bounds: bool = False) -> int:
        data = np.ascontiguousarray(data)
        component = {np.dtype("float32"): FLOAT, np.dtype("uint16"): UINT16, np.dtype("uint32"): UINT32}[data.dtype]
        raw = data.tobytes()
        view: dict[str, Any] = {"buffer": 0, "byteOffset": self.size, "byteLength": len(raw)}
        if target is not None:
            view["target"] = target
        self.views.append(view)
        self.chunks.append(raw + b"\0" * (-len(raw) % 4))
        self.size += len(self.chunks[-1])
        count = len(data)
        accessor: dict[str, Any] = {"bufferView": len(self.views) - 1, "componentType": component,
                                    "count": count, "type": kind}
        if bounds:
            flat = data.reshape(count, -1)
            cast = float if component == FLOAT else int
            accessor["min"] = [cast(v) for v in flat.min(axis=0)]
            accessor["max"] = [cast(v) for v in flat.max(axis=0)]
        self.accessors.append(accessor)
        return len(self.accessors) - 1

    def bytes(self) -> bytes:
        return b"".join(self.chunks)


class _Materials:
    def __init__(self) -> None:
        self.items: list[dict[str, Any]] = []
        self.index: dict[tuple[str, tuple[float, ...]], int] = {}

    def get(self, name: str, rgba) -> int:
        key = (name, tuple(float(c) for c in rgba))
        if key not in self.index:
            material: dict[str, Any] = {
                "name": name or f"material_{len(self.items)}",
                "pbrMetallicRoughness": {"baseColorFactor": list(key[1]), "metallicFactor": 0.0,
                                         "roughnessFactor": 0.6},
            }
            if key[1][3] < 1.0:
                material["alphaMode"] = "BLEND"
            self.index[key] = len(self.items)
            self.items.append(material)
        return self.index[key]


def _primitive(buf: _Buffer, mesh: TriMesh, material: int, joint: int | None = None) -> dict[str, Any]:
    """A triangle primitive from a Z-up mesh, converted to Y-up; ``joint``: every vertex bound to that joint
    of the skin alone (weight 1)."""
    pos = z_up_to_y_up_points(mesh.positions).astype(np.float32)
    nrm = z_up_to_y_up_points(mesh.normals)
    nrm = normalize(nrm).astype(np.float32)
    index_type = np.uint16 if len(pos) < 65535 else np.uint32
    attributes = {
        "POSITION": buf.add(pos, "VEC3", target=ARRAY_BUFFER, bounds=True),
        "NORMAL": buf.add(nrm, "VEC3", target=ARRAY_BUFFER),
    }
    if joint is not None:
        joints = np.zeros((len(pos), 4), dtype=np.uint16)
        joints[:, 0] = joint
        weights = np.zeros((len(pos), 4), dtype=np.float32)
        weights[:, 0] = 1.0
        attributes["JOINTS_0"] = buf.add(joints, "VEC4", target=ARRAY_BUFFER)
        attributes["WEIGHTS_0"] = buf.add(weights, "VEC4", target=ARRAY_BUFFER)
    return {
        "attributes": attributes,
        "indices": buf.add(mesh.triangles.astype(index_type).ravel(), "SCALAR", target=ELEMENT_ARRAY_BUFFER),
        "material": material,
        "mode": 4,
    }


def _bind_pose(motion: Motion) -> tuple[np.ndarray, np.ndarray]:
    """Every link's world rotation matrix and position at the first frame, Z-up: the skin's bind pose."""
    return quat_to_matrix(motion.world_quat[0]), np.asarray(motion.world_pos[0], dtype=float)


def _skin(buf: _Buffer, motion: Motion, link_nodes: list[int]) -> dict[str, Any]:
    """The links as a skin's joints, with the inverse of each one's bind-pose world matrix (Y-up, column-major)."""
    rotation, position = _bind_pose(motion)
    to_y = Z_UP_TO_Y_UP
    inverse = np.zeros((len(link_nodes), 4, 4))
    for i in range(len(link_nodes)):
        world = np.eye(4)
        world[:3, :3] = to_y @ rotation[i] @ to_y.T
        world[:3, 3] = to_y @ position[i]
        inverse[i] = np.linalg.inv(world)
        inverse[i, 3] = (0.0, 0.0, 0.0, 1.0)  # exactly: glTF requires the last row of an inverse bind matrix
    column_major = np.transpose(inverse, (0, 2, 1)).reshape(len(link_nodes), 16).astype(np.float32)
    return {"name": scene_name(motion.character.name, "skeleton"), "joints": list(link_nodes),
            "skeleton": link_nodes[0], "inverseBindMatrices": buf.add(column_major, "MAT4")}


#: a link's node (and mesh) name, ``lamp_base``; the link's own name is in the node's ``extras``
node_name = scene_name


def _check_clips(motions: Sequence[Motion]) -> None:
    if not motions:
        raise LuxoError("nothing to export (no clip)")
    first = motions[0]
    for m in motions[1:]:
        if m.links != first.links or m.character.name != first.character.name:
            raise LuxoError("clips in one glTF file must animate the same character")
        if m.fps != first.fps:
            raise LuxoError(f"clips in one glTF file must share a frame rate ({first.fps:g} vs {m.fps:g} fps)")
    names = [m.name for m in motions]
    if len(set(names)) != len(names):
        raise LuxoError("clip names in one glTF file must be unique")


def build_gltf(motions: Sequence[Motion], options: ExportOptions) -> tuple[dict[str, Any], bytes]:
    """The glTF JSON document (without ``buffers``) and its binary buffer."""
    _check_clips(motions)
    first = motions[0]
    ch = first.character
    buf, materials = _Buffer(), _Materials()
    nodes: list[dict[str, Any]] = [{"name": ch.name, "children": []}]
    meshes: list[dict[str, Any]] = []
    link_nodes: list[int] = []
    pos0 = z_up_to_y_up_points(first.local_pos[0])
    quat0 = z_up_to_y_up_quats(first.local_quat[0])
    for i, (link, parent) in enumerate(zip(first.links, first.parents, strict=True)):
        name = node_name(ch.name, link)
        node: dict[str, Any] = {"name": name, "translation": _floats(pos0[i]), "rotation": _floats(quat0[i]),
                                "extras": {"luxogp:link": link}}
        visuals = ch.links[link].visuals
        if visuals and not options.skeleton:
            prims = [_primitive(buf, in_link_frame(v), materials.get(v.material, v.rgba)) for v in visuals]
            node["mesh"] = len(meshes)
            meshes.append({"name": name, "primitives": prims})
        link_nodes.append(len(nodes))
        nodes[0 if parent < 0 else link_nodes[parent]].setdefault("children", []).append(len(nodes))
        nodes.append(node)
    scene_nodes = [0]
    skins: list[dict[str, Any]] = []
    if options.skeleton:
        skins.append(_skin(buf, first, link_nodes))
        rotation, position = _bind_pose(first)  # each visual placed where its link stands in the bind pose
        prims = [_primitive(buf, in_link_frame(v).transformed(rotation[i], position[i]),
                            materials.get(v.material, v.rgba), joint=i)
                 for i, link in enumerate(first.links) for v in ch.links[link].visuals]
        if prims:
            meshes.append({"name": scene_name(ch.name, "body"), "primitives": prims})
            scene_nodes.append(len(nodes))  # a root node: a skinned mesh's own transform is ignored
            nodes.append({"name": scene_name(ch.name, "body"), "mesh": len(meshes) - 1, "skin": 0})

    if options.ground:
        cx, cy, half = ground_square(motions)
        quad = TriMesh(np.array([[cx - half, cy - half, 0], [cx + half, cy - half, 0],
                                 [cx + half, cy + half, 0], [cx - half, cy + half, 0]], dtype=float),
                       np.tile([0.0, 0.0, 1.0], (4, 1)), np.array([[0, 1, 2], [0, 2, 3]]))
        meshes.append({"name": "Ground", "primitives": [_primitive(buf, quad, materials.get("ground", GROUND_RGBA))]})
        scene_nodes.append(len(nodes))
        nodes.append({"name": "Ground", "mesh": len(meshes) - 1})
    marker = None
    if options.goal_marker:
        meshes.append({"name": "GoalMarker", "primitives": [
            _primitive(buf, _marker_mesh(), materials.get("goal", MARKER_RGBA))]})
        marker = len(nodes)
        scene_nodes.append(marker)
        nodes.append({"name": "GoalMarker", "mesh": len(meshes) - 1,
                      "translation": _floats(z_up_to_y_up_points(np.array(first.goal_point)))})

    prop_nodes: dict[str, int] = {}  # the task's props (limbo's pole): a node each, placed per clip
    for placed in first.props:
        prop = placed.prop
        mesh = cylinder(prop.size[0], prop.size[1]) if prop.shape == "cylinder" else box(prop.size)
        meshes.append({"name": prop.name, "primitives": [_primitive(buf, mesh, materials.get(prop.name, prop.rgba))]})
        prop_nodes[prop.name] = len(nodes)
        scene_nodes.append(len(nodes))
        nodes.append({"name": prop.name, "mesh": len(meshes) - 1,
                      "translation": _floats(z_up_to_y_up_points(np.array(placed.position))),
                      "rotation": _floats(normalize(z_up_to_y_up_quats(np.array(placed.quaternion))))})

    animations = [_animation(buf, m, link_nodes, marker, prop_nodes) for m in motions]
    doc: dict[str, Any] = {
        "asset": {"version": "2.0", "generator": f"luxogp {__version__}",
                  "extras": {"fps": first.fps, "character": ch.name, "up_axis": "Y (converted from Z-up)",
                             "clips": [{"name": m.name, "goal": m.goal, "case": dict(m.case), "frames": m.n_frames,
                                        "duration": m.duration} for m in motions]}},
        "scene": 0,
        "scenes": [{"name": ch.name, "nodes": scene_nodes}],
        "nodes": nodes,
        "meshes": meshes,
        "materials": materials.items,
        "animations": animations,
        **({"skins": skins} if skins else {}),
        "accessors": buf.accessors,
        "bufferViews": buf.views,
    }
    return doc, buf.bytes()


def _animation(buf: _Buffer, motion: Motion, link_nodes: list[int], marker: int | None,
               prop_nodes: dict[str, int] | None = None) -> dict[str, Any]:
    times = buf.add(motion.times.astype(np.float32), "SCALAR", bounds=True)
    samplers: list[dict[str, Any]] = []
    channels: list[dict[str, Any]] = []

    def channel(node: int, path: str, input_: int, values: np.ndarray, kind: str) -> None:
        samplers.append({"input": input_, "output": buf.add(values.astype(np.float32), kind),
                         "interpolation": "LINEAR"})
        channels.append({"sampler": len(samplers) - 1, "target": {"node": node, "path": path}})

    for i, node in enumerate(link_nodes):
        channel(node, "translation", times, z_up_to_y_up_points(motion.local_pos[:, i]), "VEC3")
        rot = quat_continuous(z_up_to_y_up_quats(motion.local_quat[:, i]))
        rot = normalize(rot)
        channel(node, "rotation", times, rot, "VEC4")
    if marker is not None:  # the goal moves with the clip; two keys hold it still
        ends = buf.add(np.array([0.0, max(motion.duration, 1.0 / motion.fps)], dtype=np.float32), "SCALAR",
                       bounds=True)
        goal = z_up_to_y_up_points(np.array([motion.goal_point, motion.goal_point]))
        channel(marker, "translation", ends, goal, "VEC3")
    for placed in motion.props:  # each prop where this clip's case put it, held by two keys
        node = (prop_nodes or {}).get(placed.prop.name)
        if node is None:
            raise LuxoError(f"clip {motion.name} has a prop {placed.prop.name!r} the first clip lacks")
        ends = buf.add(np.array([0.0, max(motion.duration, 1.0 / motion.fps)], dtype=np.float32), "SCALAR",
                       bounds=True)
        channel(node, "translation", ends, z_up_to_y_up_points(np.array([placed.position] * 2)), "VEC3")
        rot = normalize(z_up_to_y_up_quats(np.array([placed.quaternion] * 2)))
        channel(node, "rotation", ends, rot, "VEC4")
    return {"name": motion.name, "samplers": samplers, "channels": channels,
            "extras": {"goal": motion.goal, "case": dict(motion.case), "fps": motion.fps, "frames": motion.n_frames}}


def _marker_mesh() -> TriMesh:
    """Two crossed flat bars lying on the floor, in the marker's own frame (Z-up)."""
    parts = []
    for angle in (math.pi / 4, -math.pi / 4):
        c, s = math.cos(angle), math.sin(angle)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        parts.append(box(MARKER_SIZE).transformed(rot, (0.0, 0.0, MARKER_SIZE[2] / 2)))
    offset = len(parts[0].positions)
    return TriMesh(np.vstack([p.positions for p in parts]), np.vstack([p.normals for p in parts]),
                   np.vstack([parts[0].triangles, parts[1].triangles + offset]))


def _floats(values) -> list[float]:
    return [float(v) for v in np.asarray(values, dtype=np.float32)]
