"""BVH: the motion-capture format every animation package imports (Blender, Maya, MotionBuilder, Houdini).

One clip per file.  The hierarchy is the character's links, parent before child, each a joint named after
its link: the root (the URDF's root link) with position and rotation channels, every other link with
rotation channels, and position channels too for a link whose offset from its parent changes (a prismatic
joint).  A joint's ``OFFSET`` is its link frame's origin in its parent's frame (the URDF joint's ``xyz``);
its rotation at a frame is the link's rotation relative to its parent, as Euler angles in degrees in the
channel order ``Zrotation Xrotation Yrotation`` (R = Rz Rx Ry), unwrapped along time so that no angle jumps
by a turn.  The file is Y-up in metres, as BVH files and their importers expect: every offset and rotation
is luxogp's Z-up data in the Y-up basis ((x, y, z) -> (x, z, -y)), so that the rest pose (every rotation
zero) is the character as its URDF builds it, standing.  A leaf link ends in an ``End Site`` at its centre of mass (5 cm
along its z axis when that is at its origin), so that every bone has a length.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

import numpy as np

from luxogp.errors import LuxoError
from luxogp.export.formats import ExportOptions
from luxogp.export.motion import Motion
from luxogp.export.transforms import quat_to_matrix, z_up_to_y_up_points, z_up_to_y_up_quats

#: a link whose offset from its parent moves more than this (m) over the clip gets position channels
MOVING_OFFSET = 1e-6
ROTATIONS = ("Zrotation", "Xrotation", "Yrotation")


def euler_zxy(quats: np.ndarray) -> np.ndarray:
    """Unit quaternions (xyzw, ``(..., 4)``) as (z, x, y) Euler angles in radians with R = Rz(z) Rx(x) Ry(y)."""
    m = quat_to_matrix(quats)
    x = np.arcsin(np.clip(m[..., 2, 1], -1.0, 1.0))
    y = np.arctan2(-m[..., 2, 0], m[..., 2, 2])
    z = np.arctan2(-m[..., 0, 1], m[..., 1, 1])
    return np.stack([z, x, y], axis=-1)


def bone_name(link: str) -> str:
    """A link's name as a BVH joint name (letters, digits and underscores)."""
    return re.sub(r"[^A-Za-z0-9_]", "_", link) or "_"


def _number(v: float) -> str:
    text = f"{v:.6f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def bvh_text(motion: Motion) -> str:
    """One clip as BVH text."""
    links, parents = motion.links, motion.parents
    n = len(links)
    if n == 0 or parents[0] != -1:
        raise LuxoError(f"clip '{motion.name}': a BVH needs the root link first")
    names = [bone_name(link) for link in links]
    if len(set(names)) != n:
        raise LuxoError(f"clip '{motion.name}': two links have the same BVH name after cleaning")
    # every frame and offset in the Y-up basis (a change of basis, so the rest pose stands up in the file)
    local_pos = z_up_to_y_up_points(motion.local_pos)
    local_pos[:, 0] = z_up_to_y_up_points(motion.world_pos[:, 0])
    local_quat = z_up_to_y_up_quats(motion.local_quat)
    local_quat[:, 0] = z_up_to_y_up_quats(motion.world_quat[:, 0])
    angles = np.degrees(np.unwrap(euler_zxy(local_quat), axis=0))  # (F, L, 3): z, x, y
    offsets = local_pos[0]
    moving = [i > 0 and float(np.abs(local_pos[:, i] - offsets[i]).max()) > MOVING_OFFSET for i in range(n)]
    children: list[list[int]] = [[] for _ in range(n)]
    for i, p in enumerate(parents[1:], start=1):
        children[p].append(i)

    lines = ["HIERARCHY"]
    columns: list[np.ndarray] = []

    def joint(i: int, depth: int) -> None:
        pad = "  " * depth
        head = "ROOT" if i == 0 else "JOINT"
        offset = (0.0, 0.0, 0.0) if i == 0 else offsets[i]
        lines.append(f"{pad}{head} {names[i]}")
        lines.append(f"{pad}{{")
        lines.append(f"{pad}  OFFSET {' '.join(_number(v) for v in offset)}")
        if i == 0 or moving[i]:
            lines.append(f"{pad}  CHANNELS 6 Xposition Yposition Zposition {' '.join(ROTATIONS)}")
            columns.append(local_pos[:, i])
        else:
            lines.append(f"{pad}  CHANNELS 3 {' '.join(ROTATIONS)}")
        columns.append(angles[:, i])
        for c in children[i]:
            joint(c, depth + 1)
        if not children[i]:
            end = np.asarray(motion.character.links[links[i]].inertial_xyz, dtype=float)
            if float(np.linalg.norm(end)) < 1e-3:
                end = np.array([0.0, 0.0, 0.05])
            end = z_up_to_y_up_points(end)
            lines.append(f"{pad}  End Site")
            lines.append(f"{pad}  {{")
            lines.append(f"{pad}    OFFSET {' '.join(_number(v) for v in end)}")
            lines.append(f"{pad}  }}")
        lines.append(f"{pad}}}")

    joint(0, 0)
    values = np.concatenate(columns, axis=1)
    lines += ["MOTION", f"Frames: {motion.n_frames}", f"Frame Time: {1.0 / motion.fps:.8f}"]
    lines += [" ".join(_number(v) for v in row) for row in values]
    return "\n".join(lines) + "\n"


def bvh_bytes(motions: Sequence[Motion], options: ExportOptions) -> bytes:
    """The BVH exporter: one clip (a file holds one; an export of several writes a file per clip)."""
    if len(motions) != 1:
        raise LuxoError(f".bvh holds one clip; got {len(motions)}")
    return bvh_text(motions[0]).encode("ascii")


__all__ = ["bvh_bytes", "bvh_text", "euler_zxy"]
