"""The damped angular spring at every actuated joint, generated once per character.

``torque = kp (desired - angle) - kd velocity``, the desired angle clamped to the
joint limits and the torque to the torque limit; where the sidecar gives a velocity
limit, the torque that drives the joint along its motion falls linearly to nothing at
that speed (a motor's torque-speed line; braking keeps the full limit).  The joints are unrolled (this
runs every physics step) and the source contains only numbers taken from the
validated character.  :func:`spring_lines` is the body that case programs
(:mod:`luxogp.sim.program`) inline; :func:`make_spring` wraps it as a function.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

from luxogp.character import Character

Spring = Callable[[Sequence[float], Sequence[float], Sequence[float]], tuple[float, ...] | None]


def spring_lines(character: Character, fail: Sequence[str]) -> list[str]:
    """Lines from ``d0..`` (desired, degrees from neutral), ``q0..``, ``dq0..`` to torques ``tau0..``.

    A non-finite desired angle runs the ``fail`` lines instead (it must never reach the engine).
    """
    n = character.n_joints
    # x - x is 0.0 for every finite x and NaN for inf or NaN, and cannot overflow.
    lines = [f"if {' + '.join(f'(d{i} - d{i})' for i in range(n))} != 0.0:", *(f"    {line}" for line in fail)]
    scale = math.pi / 180.0
    for i in range(n):
        neutral, lo, hi = (float(character.neutral[i]), float(character.lower[i]), float(character.upper[i]))
        kp, kd, lim = float(character.kp[i]), float(character.kd[i]), float(character.torque_limit[i])
        lines += [
            f"u = {neutral!r} + d{i} * {scale!r}",
            f"u = {lo!r} if u < {lo!r} else {hi!r} if u > {hi!r} else u",
            f"tau{i} = {kp!r} * (u - q{i}) - {kd!r} * dq{i}",
        ]
        speed = math.inf if character.velocity_limit is None else float(character.velocity_limit[i])
        if math.isfinite(speed):  # the torque along the motion: lim (1 - |dq| / speed), none beyond it
            slope = lim / speed
            lines += [
                f"cap_hi = {lim!r} if dq{i} <= 0.0 else {lim!r} - {slope!r} * dq{i} if dq{i} < {speed!r} else 0.0",
                f"cap_lo = {-lim!r} if dq{i} >= 0.0 else {-lim!r} - {slope!r} * dq{i} if dq{i} > {-speed!r} else 0.0",
                f"tau{i} = cap_lo if tau{i} < cap_lo else cap_hi if tau{i} > cap_hi else tau{i}",
            ]
        else:
            lines.append(f"tau{i} = {-lim!r} if tau{i} < {-lim!r} else {lim!r} if tau{i} > {lim!r} else tau{i}")
    return lines


def spring_source(character: Character) -> str:
    n = character.n_joints
    names = {"d": "desired", "q": "q", "dq": "dq"}
    lines = ["def spring(desired, q, dq):",
             *(f"    {', '.join(f'{p}{i}' for i in range(n))}, = {arg}" for p, arg in names.items()),
             *(f"    {line}" for line in spring_lines(character, fail=("return None",))),
             f"    return ({', '.join(f'tau{i}' for i in range(n))},)"]
    return "\n".join(lines) + "\n"


def make_spring(character: Character) -> Spring:
    namespace: dict = {"__builtins__": {}}
    exec(compile(spring_source(character), f"<spring {character.name}>", "exec"), namespace)  # noqa: S102
    return namespace["spring"]
