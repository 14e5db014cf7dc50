"""Rigid transforms for the exporters: xyzw quaternions, vectorised with numpy.

Quaternions are stored ``(x, y, z, w)`` as pybullet and glTF do; USD's
``Gf.Quat*`` takes the real part first, so the USD writer swaps at the border.

Only element-wise arithmetic is used (no ``@``, ``np.linalg.norm`` or ``np.sum``,
whose BLAS kernels and SIMD reductions round differently on different CPUs):
exported files are the same bytes on every machine.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np


def quat_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product ``a * b`` (rotate by b, then by a), broadcasting over leading axes."""
    ax, ay, az, aw = np.moveaxis(np.asarray(a, dtype=float), -1, 0)
    bx, by, bz, bw = np.moveaxis(np.asarray(b, dtype=float), -1, 0)
    return np.stack([
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ], axis=-1)


def quat_conjugate(q: np.ndarray) -> np.ndarray:
    q = np.asarray(q, dtype=float)
    return np.concatenate([-q[..., :3], q[..., 3:]], axis=-1)


def quat_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate vectors v by unit quaternions q (broadcasting)."""
    q = np.asarray(q, dtype=float)
    v = np.asarray(v, dtype=float)
    u, w = q[..., :3], q[..., 3:]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Inner product over the last axis, summed in index order (broadcasting)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    total = a[..., 0] * b[..., 0]
    for i in range(1, a.shape[-1]):
        total = total + a[..., i] * b[..., i]
    return total


def norm(v: np.ndarray) -> np.ndarray:
    """Euclidean length over the last axis (``np.linalg.norm`` in a fixed order)."""
    return np.sqrt(dot(v, v))


def normalize(v: np.ndarray) -> np.ndarray:
    """Unit vectors along the last axis."""
    v = np.asarray(v, dtype=float)
    return v / norm(v)[..., None]


def apply_matrix(matrix: np.ndarray, points: np.ndarray) -> np.ndarray:
    """``matrix @ p`` for every row p of ``points`` (N, 3), in a fixed order (not through BLAS)."""
    m, p = np.asarray(matrix, dtype=float), np.asarray(points, dtype=float)
    return np.stack([dot(p, m[i]) for i in range(m.shape[0])], axis=-1)


def quat_normalize(q: np.ndarray) -> np.ndarray:
    return normalize(q)


def quat_continuous(q: np.ndarray) -> np.ndarray:
    """Flip signs along axis 0 (time) so consecutive quaternions lie in one hemisphere.

    q and -q are the same rotation, but interpolating between them takes the
    long way round: exporters must never write a sign flip between two keys.
    """
    q = np.array(q, dtype=float, copy=True)
    for f in range(1, len(q)):
        flip = dot(q[f], q[f - 1]) < 0.0
        q[f][flip] *= -1.0
    return q


def quat_from_rpy(rpy: Sequence[float]) -> np.ndarray:
    """URDF roll-pitch-yaw (fixed axes X, then Y, then Z) -> xyzw quaternion."""
    r, p, y = (0.5 * float(a) for a in rpy)
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    ])


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """Unit quaternion(s) -> 3x3 rotation matrices (column vectors: v' = R v)."""
    x, y, z, w = np.moveaxis(np.asarray(q, dtype=float), -1, 0)
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], axis=-1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], axis=-1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], axis=-1),
    ], axis=-2)


def quat_between(a: Sequence[float], b: Sequence[float]) -> np.ndarray:
    """The shortest rotation taking unit vector a onto unit vector b."""
    a = normalize(a)
    b = normalize(b)
    d = float(dot(a, b))
    if d < -1.0 + 1e-12:  # opposite: any perpendicular axis will do
        axis = np.cross(a, (1.0, 0.0, 0.0))
        if norm(axis) < 1e-6:
            axis = np.cross(a, (0.0, 1.0, 0.0))
        return np.append(normalize(axis), 0.0)
    return quat_normalize(np.append(np.cross(a, b), 1.0 + d))


def quat_angle(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angle (rad) of the rotation between unit quaternions a and b."""
    d = quat_multiply(quat_conjugate(quat_normalize(a)), quat_normalize(b))
    return 2.0 * np.arctan2(norm(d[..., :3]), np.abs(d[..., 3]))  # exact for tiny angles


def relative(parent_pos: np.ndarray, parent_quat: np.ndarray, pos: np.ndarray, quat: np.ndarray):
    """(pos, quat) of a frame expressed in its parent's frame: ``parent^-1 * frame``."""
    inv = quat_conjugate(parent_quat)
    return quat_rotate(inv, np.asarray(pos) - parent_pos), quat_normalize(quat_multiply(inv, quat))


def compose(parent_pos: np.ndarray, parent_quat: np.ndarray, pos: np.ndarray, quat: np.ndarray):
    """``parent * frame``: a frame given in its parent's frame, expressed in the world."""
    return parent_pos + quat_rotate(parent_quat, pos), quat_normalize(quat_multiply(parent_quat, quat))


# --------------------------------------------------------------------------- axis conventions

#: glTF is Y-up; luxogp's world (and USD stage here) is Z-up.  The change of basis is
#: a -90 degree rotation about X: (x, y, z) -> (x, z, -y).
Z_UP_TO_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


def z_up_to_y_up_points(v: np.ndarray) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return np.stack([v[..., 0], v[..., 2], -v[..., 1]], axis=-1)


def z_up_to_y_up_quats(q: np.ndarray) -> np.ndarray:
    q = np.asarray(q, dtype=float)
    return np.stack([q[..., 0], q[..., 2], -q[..., 1], q[..., 3]], axis=-1)


def y_up_to_z_up_points(v: np.ndarray) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return np.stack([v[..., 0], -v[..., 2], v[..., 1]], axis=-1)


def y_up_to_z_up_quats(q: np.ndarray) -> np.ndarray:
    q = np.asarray(q, dtype=float)
    return np.stack([q[..., 0], -q[..., 2], q[..., 1], q[..., 3]], axis=-1)
