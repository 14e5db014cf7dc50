"""Visual geometry: URDF primitives tessellated to triangles, and mesh files read safely.

Tessellations are centred in the visual's own frame (URDF conventions: a
cylinder's axis is Z, a box is centred), with outward unit normals and
counter-clockwise front faces, as glTF expects.  Mesh files are read by small
strict parsers (Wavefront OBJ, STL); nothing in them is executed or followed.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from luxogp.character import Visual
from luxogp.errors import LuxoError
from luxogp.export.transforms import apply_matrix, norm, normalize, quat_from_rpy, quat_to_matrix

SEGMENTS = 32  # around a cylinder or sphere
RINGS = 16  # pole to pole on a sphere
MAX_MESH_BYTES = 64_000_000


@dataclass(frozen=True)
class TriMesh:
    positions: np.ndarray  # (N, 3) float64
    normals: np.ndarray  # (N, 3) unit
    triangles: np.ndarray  # (M, 3) int

    def transformed(self, rotation: np.ndarray, translation=(0.0, 0.0, 0.0), scale=(1.0, 1.0, 1.0)) -> TriMesh:
        """``R (S v) + t`` for points; normals by the inverse transpose, renormalised."""
        s = np.asarray(scale, dtype=float)
        pos = apply_matrix(rotation, self.positions * s) + np.asarray(translation, dtype=float)
        nrm = normalize(apply_matrix(rotation, self.normals / s))
        tris = self.triangles if np.prod(np.sign(s)) > 0 else self.triangles[:, ::-1]  # a mirror flips winding
        return TriMesh(pos, nrm, tris)


# --------------------------------------------------------------------------- primitives


def box(size) -> TriMesh:
    half = np.asarray(size, dtype=float) / 2
    positions, normals, tris = [], [], []
    for axis in range(3):
        for sign in (1.0, -1.0):
            n = np.zeros(3)
            n[axis] = sign
            u = np.zeros(3)
            u[(axis + 1) % 3] = 1.0
            v = np.cross(n, u)
            base = len(positions)
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                positions.append((n + a * u + b * v) * half)
                normals.append(n)
            tris += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return TriMesh(np.array(positions), np.array(normals), np.array(tris))


def _circle(i: int, segments: int) -> tuple[float, float]:
    """(cos, sin) of the i-th of ``segments`` angles round a circle (libm, not numpy's CPU-chosen SIMD)."""
    angle = 2 * math.pi * i / segments
    return math.cos(angle), math.sin(angle)


def cylinder(radius: float, length: float, segments: int = SEGMENTS) -> TriMesh:
    ring = np.array([(*_circle(i, segments), 0.0) for i in range(segments)])
    h = length / 2
    positions = [ring * radius + (0, 0, -h), ring * radius + (0, 0, h)]
    normals = [ring, ring]
    tris = []
    for i in range(segments):
        j = (i + 1) % segments
        tris += [(i, j, segments + j), (i, segments + j, segments + i)]
    for sign in (1.0, -1.0):
        base = sum(len(p) for p in positions)
        centre = np.array([[0.0, 0.0, sign * h]])
        positions += [centre, ring * radius + (0, 0, sign * h)]
        normals += [np.tile((0.0, 0.0, sign), (segments + 1, 1))]
        for i in range(segments):
            j = (i + 1) % segments
            a, b = base + 1 + i, base + 1 + j
            tris.append((base, a, b) if sign > 0 else (base, b, a))
    return TriMesh(np.concatenate(positions), np.concatenate(normals), np.array(tris))


def sphere(radius: float, segments: int = SEGMENTS, rings: int = RINGS) -> TriMesh:
    normals = [np.array([[0.0, 0.0, 1.0]])]
    for r in range(1, rings):
        theta = math.pi * r / rings
        normals.append(np.array([(math.sin(theta) * c, math.sin(theta) * s, math.cos(theta))
                                 for c, s in (_circle(i, segments) for i in range(segments))]))
    normals.append(np.array([[0.0, 0.0, -1.0]]))
    nrm = np.concatenate(normals)
    tris = []
    last = len(nrm) - 1
    for i in range(segments):  # caps: fans round the poles, no degenerate triangles
        j = (i + 1) % segments
        tris.append((0, 1 + i, 1 + j))
        tris.append((last, 1 + (rings - 2) * segments + j, 1 + (rings - 2) * segments + i))
    for r in range(rings - 2):
        a0, b0 = 1 + r * segments, 1 + (r + 1) * segments
        for i in range(segments):
            j = (i + 1) % segments
            tris += [(a0 + i, b0 + i, b0 + j), (a0 + i, b0 + j, a0 + j)]
    return TriMesh(nrm * radius, nrm, np.array(tris))


# --------------------------------------------------------------------------- mesh files


def load_mesh(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Indexed triangles ``(points (N, 3), triangles (M, 3))`` from an OBJ or STL file."""
    path = Path(path)
    suffix = path.suffix.lower()
    try:
        if path.stat().st_size > MAX_MESH_BYTES:
            raise LuxoError(f"mesh file is larger than {MAX_MESH_BYTES // 1_000_000} MB", path)
        data = path.read_bytes()
    except OSError as exc:
        raise LuxoError(f"cannot read mesh: {exc.strerror}", path) from None
    if suffix == ".obj":
        points, tris = _parse_obj(data, path)
    elif suffix == ".stl":
        points, tris = _parse_stl(data, path)
    else:
        raise LuxoError(f"mesh format '{suffix}' is not supported for export (use .obj or .stl)", path)
    if len(tris) == 0:
        raise LuxoError("mesh has no triangles", path)
    if not np.all(np.isfinite(points)):
        raise LuxoError("mesh has non-finite coordinates", path)
    return points, tris


def _parse_obj(data: bytes, path: Path) -> tuple[np.ndarray, np.ndarray]:
    points: list[tuple[float, float, float]] = []
    tris: list[tuple[int, int, int]] = []
    for lineno, raw in enumerate(data.decode("utf-8", errors="replace").splitlines(), 1):
        parts = raw.split("#", 1)[0].split()
        if not parts:
            continue
        try:
            if parts[0] == "v":
                points.append((float(parts[1]), float(parts[2]), float(parts[3])))
            elif parts[0] == "f":
                idx = []
                for ref in parts[1:]:
                    i = int(ref.split("/", 1)[0])
                    i = i - 1 if i > 0 else len(points) + i
                    if not 0 <= i < len(points):
                        raise ValueError(f"vertex {ref} does not exist")
                    idx.append(i)
                if len(idx) < 3:
                    raise ValueError("a face needs 3 vertices")
                tris += [(idx[0], idx[k], idx[k + 1]) for k in range(1, len(idx) - 1)]
        except (ValueError, IndexError) as exc:
            raise LuxoError(f"line {lineno}: not valid OBJ ({exc})", path) from None
    return np.array(points, dtype=float).reshape(-1, 3), np.array(tris, dtype=int).reshape(-1, 3)


def _parse_stl(data: bytes, path: Path) -> tuple[np.ndarray, np.ndarray]:
    if len(data) >= 84:
        (count,) = struct.unpack_from("<I", data, 80)
        if len(data) == 84 + 50 * count:
            rec = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]),
                                count=count, offset=84)
            corners = rec["v"].astype(float).reshape(-1, 3)
            return corners, np.arange(len(corners)).reshape(-1, 3)
    text = data.decode("ascii", errors="replace")
    if not text.lstrip().startswith("solid"):
        raise LuxoError("not a valid STL file", path)
    corners = []
    for lineno, line in enumerate(text.splitlines(), 1):
        parts = line.split()
        if parts and parts[0] == "vertex":
            try:
                corners.append(tuple(float(v) for v in parts[1:4]))
            except ValueError:
                raise LuxoError(f"line {lineno}: not valid STL", path) from None
    if len(corners) % 3:
        raise LuxoError("STL facets must have three vertices", path)
    return np.array(corners, dtype=float).reshape(-1, 3), np.arange(len(corners)).reshape(-1, 3)


def flat_mesh(points: np.ndarray, triangles: np.ndarray) -> TriMesh:
    """Un-index triangles and give each one its face normal (degenerate ones dropped)."""
    corners = points[triangles]  # (M, 3, 3)
    n = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    length = norm(n)
    keep = length > 1e-12 * max(1.0, float(np.abs(points).max()) ** 2)
    corners, n = corners[keep], n[keep] / length[keep, None]
    m = len(corners)
    return TriMesh(corners.reshape(-1, 3), np.repeat(n, 3, axis=0), np.arange(3 * m).reshape(-1, 3))


# --------------------------------------------------------------------------- visuals


def tessellate(visual: Visual) -> TriMesh:
    """The visual's triangles in its own frame (URDF scale applied to meshes)."""
    if visual.kind == "box":
        return box(visual.size)
    if visual.kind == "cylinder":
        return cylinder(*visual.size)
    if visual.kind == "sphere":
        return sphere(visual.size[0])
    if visual.kind == "mesh":
        assert visual.mesh is not None
        mesh = flat_mesh(*load_mesh(visual.mesh))
        return mesh.transformed(np.eye(3), scale=visual.scale)
    raise LuxoError(f"cannot export a '{visual.kind}' visual")


def in_link_frame(visual: Visual) -> TriMesh:
    """The visual's triangles in its link's frame (its URDF origin applied)."""
    rotation = quat_to_matrix(quat_from_rpy(visual.rpy))
    return tessellate(visual).transformed(rotation, visual.xyz)
