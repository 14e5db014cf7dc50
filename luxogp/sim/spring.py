"""The damped angular spring at every actuated joint, compiled once per character.

``torque = kp (desired - angle) - kd velocity``, the desired angle clamped to the
joint limits and the torque to the torque limit.  The function is generated
with the joints unrolled (this runs every physics step); its source contains
only numbers taken from the validated character.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

from luxogp.character import Character

Spring = Callable[[Sequence[float], Sequence[float], Sequence[float]], tuple[float, ...] | None]


def spring_source(character: Character) -> str:
    n = character.n_joints
    lines = ["def spring(desired, q, dq):", f"    {', '.join(f'd{i}' for i in range(n))}, = desired",
             f"    {', '.join(f'q{i}' for i in range(n))}, = q", f"    {', '.join(f'v{i}' for i in range(n))}, = dq",
             # x - x is 0.0 for every finite x and NaN for inf or NaN, and cannot overflow.
             f"    if {' + '.join(f'(d{i} - d{i})' for i in range(n))} != 0.0:", "        return None"]
    scale = math.pi / 180.0
    for i in range(n):
        neutral, lo, hi = (float(character.neutral[i]), float(character.lower[i]), float(character.upper[i]))
        kp, kd, lim = float(character.kp[i]), float(character.kd[i]), float(character.torque_limit[i])
        lines += [
            f"    a = {neutral!r} + d{i} * {scale!r}",
            f"    a = {lo!r} if a < {lo!r} else {hi!r} if a > {hi!r} else a",
            f"    t{i} = {kp!r} * (a - q{i}) - {kd!r} * v{i}",
            f"    t{i} = {-lim!r} if t{i} < {-lim!r} else {lim!r} if t{i} > {lim!r} else t{i}",
        ]
    lines.append(f"    return ({', '.join(f't{i}' for i in range(n))},)")
    return "\n".join(lines) + "\n"


def make_spring(character: Character) -> Spring:
    namespace: dict = {"__builtins__": {}}
    exec(compile(spring_source(character), f"<spring {character.name}>", "exec"), namespace)  # noqa: S102
    return namespace["spring"]
