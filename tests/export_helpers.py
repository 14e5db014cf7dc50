"""Shared pieces of the export tests: a hand-written controller, validators, read-back."""

from __future__ import annotations

import base64
import fcntl
import json
import shutil
import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest

from luxogp.export.transforms import compose, quat_angle, y_up_to_z_up_points, y_up_to_z_up_quats

ROOT = Path(__file__).resolve().parent.parent
VALIDATE_GLTF = Path(__file__).resolve().parent / "tools" / "validate_gltf.js"
POSITION_TOL = 1e-5  # m
ANGLE_TOL = 1e-5  # rad

#: A small open-loop hop: crouch, extend at t = 0.25 s, tuck at 0.45 s.  Not evolved: tests need
#: a controller that moves every joint, not a good one.
CONTROLLER = """(luxogp-controller (format 1) (character lamp)
 (terminals t a0 a1 a2 s0 px py pz vx vy vz goal_met goal_dist)
 (task (duration {duration}))
 (joint j0 (ifltz (- t 0.25) -10 (ifltz (- t 0.45) 35 (* 0.5 px))))
 (joint j1 (ifltz (- t 0.25) 25 (ifltz (- t 0.45) -40 0)))
 (joint j2 (ifltz (- t 0.25) -20 (ifltz (- t 0.45) 30 (% vx 10)))))
"""


def controller_text(duration: float = 1.0) -> str:
    return CONTROLLER.format(duration=duration)


# --------------------------------------------------------------------------- USD


def usd_errors(stage) -> list[str]:
    """Every error any registered pxr.UsdValidation validator reports on the stage."""
    from pxr import UsdValidation

    validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
    assert len(validators) >= 25, "expected the full set of registered USD validators"
    errors = UsdValidation.ValidationContext(validators).Validate(stage)
    return [f"{e.GetName()}: {e.GetMessage()}" for e in errors
            if e.GetType() == UsdValidation.ValidationErrorType.Error]


def usd_world_poses(stage, prim_paths, frame: int) -> tuple[np.ndarray, np.ndarray]:
    """World position and xyzw quaternion of each prim at a time code."""
    from pxr import Usd, UsdGeom

    pos, quat = [], []
    for path in prim_paths:
        m = UsdGeom.Xformable(stage.GetPrimAtPath(path)).ComputeLocalToWorldTransform(Usd.TimeCode(frame))
        t = m.ExtractTranslation()
        q = m.ExtractRotationQuat()
        pos.append([t[0], t[1], t[2]])
        im = q.GetImaginary()
        quat.append([im[0], im[1], im[2], q.GetReal()])
    return np.array(pos), np.array(quat)


# --------------------------------------------------------------------------- glTF


_VALIDATOR: dict[str, str] = {}  # "node" once installed, or "error": why not (decided once per session)


def gltf_validator_installed() -> str:
    """Node's path, once ``node_modules`` holds the validator: ``npm ci`` is run here on first need.

    A fresh clone has no ``node_modules``; the README's test command must pass there
    as it is, so the tests install the pinned validator (``package-lock.json``) themselves.
    Without Node or npm, or when the install fails, every glTF test fails with the same one line.
    """
    if not _VALIDATOR:
        try:
            _VALIDATOR["node"] = _install_validator()
        except RuntimeError as exc:
            _VALIDATOR["error"] = str(exc)
    if "error" in _VALIDATOR:
        pytest.fail(_VALIDATOR["error"])
    return _VALIDATOR["node"]


def _install_validator() -> str:
    node = shutil.which("node")
    if node is None:
        raise RuntimeError("Node.js is not installed: the glTF tests need `node` and `npm` (package gltf-validator)")
    if node_tools_installed():
        return node
    npm = shutil.which("npm")
    if npm is None:
        raise RuntimeError("npm is not installed: the glTF tests need it to install gltf-validator (`npm ci`)")
    with open(ROOT / "node_modules.lock", "w") as lock:  # one install when test processes run side by side
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not node_tools_installed():
            proc = subprocess.run([npm, "ci", "--no-audit", "--no-fund", "--silent"], cwd=ROOT,
                                  capture_output=True, text=True, timeout=600)
            if proc.returncode != 0 or not node_tools_installed():
                last = (proc.stderr.strip() or proc.stdout.strip() or "no output").splitlines()[-1]
                raise RuntimeError(f"`npm ci` could not install gltf-validator (exit {proc.returncode}): {last}")
    return node


def node_tools_installed() -> bool:
    """Whether ``node_modules`` holds every package of ``package.json`` (a clone of before one was added may not)."""
    wanted = json.loads((ROOT / "package.json").read_text()).get("devDependencies", {})
    return all((ROOT / "node_modules" / name / "package.json").is_file() for name in wanted)


def gltf_reports(paths) -> list[dict]:
    """Run the Khronos glTF-Validator (Node) on files; fail clearly if it cannot be installed."""
    node = gltf_validator_installed()
    proc = subprocess.run([node, str(VALIDATE_GLTF), *map(str, paths)], capture_output=True, text=True,
                          cwd=ROOT, timeout=120)
    if proc.returncode != 0:
        pytest.fail(f"glTF validator did not run (exit {proc.returncode}): {proc.stderr.strip()}")
    return json.loads(proc.stdout)


def load_gltf(path: Path) -> tuple[dict, bytes]:
    """The JSON document and the binary buffer of a .glb or a .gltf with an embedded buffer."""
    data = Path(path).read_bytes()
    if data[:4] == b"glTF":
        magic, version, length = struct.unpack_from("<4sII", data, 0)
        assert version == 2 and length == len(data)
        json_len, json_type = struct.unpack_from("<I4s", data, 12)
        assert json_type == b"JSON"
        doc = json.loads(data[20:20 + json_len])
        bin_len, bin_type = struct.unpack_from("<I4s", data, 20 + json_len)
        assert bin_type == b"BIN\0"
        start = 28 + json_len
        return doc, data[start:start + bin_len]
    doc = json.loads(data)
    uri = doc["buffers"][0]["uri"]
    prefix = "data:application/octet-stream;base64,"
    assert uri.startswith(prefix)
    return doc, base64.b64decode(uri[len(prefix):])


_DTYPES = {5126: np.float32, 5123: np.uint16, 5125: np.uint32}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def accessor(doc: dict, binary: bytes, index: int) -> np.ndarray:
    acc = doc["accessors"][index]
    view = doc["bufferViews"][acc["bufferView"]]
    width = _WIDTH[acc["type"]]
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    arr = np.frombuffer(binary, dtype=_DTYPES[acc["componentType"]], count=acc["count"] * width, offset=start)
    return arr.reshape(acc["count"], width) if width > 1 else arr


def gltf_world_poses(doc: dict, binary: bytes, animation: int, link_names) -> tuple[np.ndarray, np.ndarray]:
    """Per frame and link, the world pose the animation gives (converted back to Z-up)."""
    nodes = doc["nodes"]
    parent = {c: i for i, n in enumerate(nodes) for c in n.get("children", [])}
    anim = doc["animations"][animation]
    keys: dict[tuple[int, str], np.ndarray] = {}
    n_frames = None
    for ch in anim["channels"]:
        sampler = anim["samplers"][ch["sampler"]]
        times = accessor(doc, binary, sampler["input"])
        keys[(ch["target"]["node"], ch["target"]["path"])] = accessor(doc, binary, sampler["output"]).astype(float)
        if ch["target"]["path"] == "rotation":
            n_frames = len(times)
    by_name = {n.get("extras", {}).get("luxogp:link", n["name"]): i for i, n in enumerate(nodes)}
    out_pos = np.zeros((n_frames, len(link_names), 3))
    out_quat = np.zeros((n_frames, len(link_names), 4))

    def local(i: int, f: int):
        t = keys.get((i, "translation"))
        r = keys.get((i, "rotation"))
        pos = t[f] if t is not None else np.array(nodes[i].get("translation", [0.0, 0.0, 0.0]))
        quat = r[f] if r is not None else np.array(nodes[i].get("rotation", [0.0, 0.0, 0.0, 1.0]))
        return pos, quat

    for f in range(n_frames):
        for k, name in enumerate(link_names):
            i = by_name[name]
            pos, quat = local(i, f)
            while i in parent:
                i = parent[i]
                ppos, pquat = local(i, f)
                pos, quat = compose(ppos, pquat, pos, quat)
            out_pos[f, k], out_quat[f, k] = y_up_to_z_up_points(pos), y_up_to_z_up_quats(quat)
    return out_pos, out_quat


def assert_poses_close(pos, quat, want_pos, want_quat, what: str) -> None:
    dp = float(np.max(np.linalg.norm(np.asarray(pos) - want_pos, axis=-1)))
    da = float(np.max(quat_angle(np.asarray(quat), want_quat)))
    assert dp <= POSITION_TOL, f"{what}: position off by {dp:.3g} m"
    assert da <= ANGLE_TOL, f"{what}: rotation off by {da:.3g} rad"


def failing_writer(motions, options) -> bytes:
    """An exporter that breaks down half-way (for the atomic-write tests)."""
    raise RuntimeError("writer failed half-way")


# --------------------------------------------------------------------------- BVH, read back as an importer does


def parse_bvh(text: str) -> tuple[list[dict], np.ndarray, float]:
    """Joints (name, parent, offset, channels) in file order, the motion's values (F, C), and the frame time."""
    tokens = text.split()
    joints: list[dict] = []
    stack: list[int] = []
    i = tokens.index("HIERARCHY") + 1
    while tokens[i] != "MOTION":
        tok = tokens[i]
        if tok in ("ROOT", "JOINT"):
            joints.append({"name": tokens[i + 1], "parent": stack[-1] if stack else -1, "end": None})
            i += 2
        elif tok == "End":  # End Site { OFFSET x y z }
            joints[stack[-1]]["end"] = [float(v) for v in tokens[i + 4:i + 7]]
            i += 8
        elif tok == "{":
            stack.append(len(joints) - 1)
            i += 1
        elif tok == "}":
            stack.pop()
            i += 1
        elif tok == "OFFSET":
            joints[-1]["offset"] = np.array([float(v) for v in tokens[i + 1:i + 4]])
            i += 4
        elif tok == "CHANNELS":
            n = int(tokens[i + 1])
            joints[-1]["channels"] = tokens[i + 2:i + 2 + n]
            i += 2 + n
        else:
            raise AssertionError(f"unexpected token {tok!r}")
    frames = int(tokens[i + 2])
    frame_time = float(tokens[i + 5])
    values = np.array([float(v) for v in tokens[i + 6:]]).reshape(frames, -1)
    return joints, values, frame_time


def axis_rotation(axis: str, degrees: np.ndarray) -> np.ndarray:
    a = np.radians(degrees)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    rows = {"X": [[o, z, z], [z, c, -s], [z, s, c]], "Y": [[c, z, s], [z, o, z], [-s, z, c]],
            "Z": [[c, -s, z], [s, c, z], [z, z, o]]}[axis]
    return np.moveaxis(np.array(rows), (0, 1), (-2, -1))


def forward_kinematics(joints: list[dict], values: np.ndarray) -> np.ndarray:
    """Every joint's world position at every frame, (F, J, 3), as an importer computes it."""
    frames = len(values)
    pos = np.zeros((frames, len(joints), 3))
    rot = np.zeros((frames, len(joints), 3, 3))
    column = 0
    for j, joint in enumerate(joints):
        local_pos = np.broadcast_to(joint["offset"], (frames, 3)).copy()
        local_rot = np.broadcast_to(np.eye(3), (frames, 3, 3)).copy()
        for name in joint["channels"]:
            v = values[:, column]
            column += 1
            if name.endswith("position"):
                local_pos[:, "XYZ".index(name[0])] = v
            else:
                local_rot = local_rot @ axis_rotation(name[0], v)
        p = joint["parent"]
        if p < 0:
            pos[:, j], rot[:, j] = local_pos, local_rot
        else:
            pos[:, j] = pos[:, p] + np.einsum("fij,fj->fi", rot[:, p], local_pos)
            rot[:, j] = rot[:, p] @ local_rot
    return pos
