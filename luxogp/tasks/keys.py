"""Key poses: hop to the X while passing through the poses an animator keyed.

The config lists keys (``task.params.keys``): at time ``t``, joint angles by joint name
(degrees from neutral), and/or where the base is (its centre's ``height`` in metres, a
``min_height`` it must at least reach, or a ``position`` on the floor: ``goal`` for the X,
or ``[ahead, left]`` metres from the start), each key with a ``weight``.  The ``keys``
style term is the weighted mean deviation from the keys at their times, each part
normalised to [0, 1] (an angle over ``angle_scale``, a distance over ``distance_scale``,
each capped at 1), so evolution fills in physically plausible motion around them.

The hop step code records the state at the first step at or after each key time; the row
also reports the mean joint deviation in degrees (``key_angle``) and the base's distances
from its keyed height and position (``key_height``, ``key_position``, metres).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from luxogp.core.exact import fsum, mean
from luxogp.core.schema import MAX_CASE_TIME, MAX_GOAL, Quantity, Weight, shown
from luxogp.errors import LuxoError
from luxogp.sim.program import StepCode
from luxogp.tasks.case import Case
from luxogp.tasks.fitness import Layout
from luxogp.tasks.hop import LAYOUT as HOP_LAYOUT
from luxogp.tasks.hop import GoalParams, HopEpisode, HopTask

KEY_COLUMNS = ("keys", "key_angle", "key_height", "key_position")
LAYOUT = Layout(
    columns=(*HOP_LAYOUT.columns, *KEY_COLUMNS),
    terms={**HOP_LAYOUT.terms, "keys": 1.0},
    lexicase=HOP_LAYOUT.lexicase,
)


Angle = Quantity(-360.0, 360.0, "°")
Offset = Quantity(-MAX_GOAL, MAX_GOAL, "m")


class Key(BaseModel):
    """One key pose: what the character should be doing at time ``t``."""

    model_config = ConfigDict(extra="forbid")
    t: Quantity(0.001, MAX_CASE_TIME, "s")  # s from the start of the case
    joints: dict[str, Angle] = Field(default_factory=dict, max_length=1000)  # degrees from neutral, by joint name
    height: Quantity(0.0, 5.0, "m") | None = None  # m, of the base centre
    min_height: Quantity(0.0, 5.0, "m") | None = None  # m: the base centre at least this high ("in the air")
    # on the floor: the X, or [ahead, left] m
    position: Literal["goal"] | tuple[Offset, Offset] | None = None
    weight: Weight = 1.0

    @model_validator(mode="after")
    def _says_something(self) -> Key:
        if not self.joints and self.height is None and self.min_height is None and self.position is None:
            raise ValueError(f"the key at t = {self.t:g} s gives no joints, height, min_height or position")
        if self.height is not None and self.min_height is not None:
            raise ValueError(f"the key at t = {self.t:g} s gives both height and min_height")
        return self


class KeysParams(GoalParams):
    """``task.params`` of keyframes: its own, and hop's (:class:`GoalParams`)."""

    model_config = ConfigDict(extra="forbid")
    keys: list[Key] = Field(min_length=1, max_length=1000)
    angle_scale: Quantity(0.01, 360.0, "°") = 30.0  # degrees: a joint this far from its key counts as missing it
    distance_scale: Quantity(0.0001, MAX_GOAL, "m") = 0.1  # m: a base this far from its key counts as missing it

    @model_validator(mode="after")
    def _ordered(self) -> KeysParams:
        times = [k.t for k in self.keys]
        if times != sorted(times) or len(set(times)) != len(times):
            raise ValueError("keys must be listed in time order, one per time")
        if fsum(k.weight for k in self.keys) <= 0:
            raise ValueError("at least one key needs a weight above 0")
        return self


@dataclasses.dataclass(frozen=True)
class KeyPose:
    """A key resolved against a character: joint indices and absolute angles (rad)."""

    t: float
    joints: tuple[tuple[int, float], ...]  # (actuated joint index, angle in rad, absolute)
    height: float | None
    min_height: float | None
    position: Literal["goal"] | tuple[float, float] | None
    weight: float


def resolve_keys(character, params: dict, case_time: float) -> tuple[KeyPose, ...]:
    """The config's keys for ``character``: unknown joints and keys past the case are one-line errors."""
    from luxogp.registry import did_you_mean

    names = list(character.actuated)
    out = []
    for raw in params["keys"]:
        key = raw if isinstance(raw, Key) else Key.model_validate(raw)
        if key.t > case_time + 1e-9:
            raise LuxoError(f"task.params.keys: the key at t = {key.t:g} s is after the case ends "
                            f"({case_time:g} s: task.duration + task.rest_time)")
        joints = []
        for name, deg in key.joints.items():
            if name not in names:
                raise LuxoError(f"task.params.keys: {character.name} has no actuated joint {name!r} "
                                f"(it has {', '.join(names)}){did_you_mean(name, names)}")
            i = names.index(name)
            low, high = (math.degrees(v - character.neutral[i]) for v in (character.lower[i], character.upper[i]))
            if not low - 1e-6 <= deg <= high + 1e-6:
                raise LuxoError(f"task.params.keys: the key at t = {key.t:g} s asks {name} for {shown(deg)}°; "
                                f"its limits are {low:.1f} to {high:.1f}° from neutral")
            joints.append((i, float(character.neutral[i]) + math.radians(deg)))
        out.append(KeyPose(key.t, tuple(joints), key.height, key.min_height, key.position, key.weight))
    return tuple(out)


def key_deviation(key: KeyPose, q: Sequence[float], pos: Sequence[float], goal_xy: tuple[float, float],
                  start_xy: tuple[float, float], yaw: float, angle_scale: float, scale: float) -> dict:
    """How far a state is from a key: the normalised deviation and its parts in degrees and metres.

    ``angle_scale`` (rad) and ``scale`` (m) are the deviations that count as missing a part entirely.
    """
    parts, angle, height, where = [], math.nan, math.nan, math.nan
    if key.joints:
        errors = [abs(q[i] - target) for i, target in key.joints]
        angle = math.degrees(mean(errors))
        parts.append(mean(min(e / angle_scale, 1.0) for e in errors))
    x, y, z = pos
    if key.height is not None:
        height = abs(z - key.height)
    elif key.min_height is not None:
        height = max(0.0, key.min_height - z)
    if not math.isnan(height):
        parts.append(min(height / scale, 1.0))
    if key.position is not None:
        if key.position == "goal":
            px, py = goal_xy
        else:
            ahead, left = key.position
            px = start_xy[0] + ahead * math.cos(yaw) - left * math.sin(yaw)
            py = start_xy[1] + ahead * math.sin(yaw) + left * math.cos(yaw)
        where = math.hypot(x - px, y - py)
        parts.append(min(where / scale, 1.0))
    return {"deviation": mean(parts), "angle_deg": angle, "height_m": height, "position_m": where}


class KeyframesTask(HopTask):
    """Hop to the X through the animator's key poses (a style term of their deviation)."""

    name = "keyframes"
    layout = LAYOUT
    Params = KeysParams
    #: the smallest ``task.params`` worth running (the contract tests use it): a crouch, then a jump
    example_params = {"keys": [{"t": 0.3, "joints": {"j0": 20.0}}, {"t": 0.6, "min_height": 0.03}]}
    TERMS_HELP = {**HopTask.TERMS_HELP,
                  "keys": "weighted mean deviation from the key poses at their times, each part in [0, 1]"}

    def __init__(self, character, task, fitness) -> None:
        self.keys = resolve_keys(character, task.params, task.case_time)
        super().__init__(character, task, fitness)

    def _step_code(self) -> StepCode:
        """Hop's step code, and a snapshot of the joints and the base at the first step at or after each key."""
        base = super()._step_code()
        qs = ", ".join(f"q{i}" for i in range(self.character.n_joints))
        init, step = [], []
        for k, key in enumerate(self.keys):
            init.append(f"key{k} = None")
            step += [f"if key{k} is None and t >= {key.t - 1e-9!r}:", f"    key{k} = (({qs},), (x, y, z))"]
        snaps = ", ".join(f"key{k}" for k in range(len(self.keys)))
        return dataclasses.replace(base, init=(*base.init, *init), step=(*base.step, *step),
                                   outputs=(*base.outputs, f"({snaps},)"))

    def episode(self, case: Case) -> KeysEpisode:
        return KeysEpisode(self, case)

    @staticmethod
    def key_report(ctx, goals: Sequence[Case]):
        """Each goal's deviation at each key (:func:`key_report`): what ``luxogp evaluate`` prints."""
        return key_report(ctx, goals)

    draws_ghosts = True

    def ghost_poses(self, case: Case, states: Sequence, dt: float) -> list[tuple]:
        """Each key as a pose to draw over the motion of ``case``: ``(t, label, q, root_pos, root_quat)``.

        ``states[k]`` is step k's (:class:`~luxogp.sim.backend.State`, root link pose).  A key's pose
        is the motion's own at the key's step with the keyed joints set to their angles and the
        base moved to its keyed height or position; a key after the motion ended is left out.
        """
        episode = self.episode(case)
        gx, gy = episode.gx, episode.gy
        x0, y0, _ = self.character.start_position
        yaw = self.character.start_yaw
        out = []
        for key in self.keys:
            k = math.ceil(key.t / dt - 1e-6)
            if k >= len(states):
                continue
            state, (root_pos, root_quat) = states[k]
            q = list(state.q)
            for i, target in key.joints:
                q[i] = target
            x, y, z = state.base_pos
            shift = [0.0, 0.0, 0.0]
            if key.height is not None:
                shift[2] = key.height - z
            elif key.min_height is not None:
                shift[2] = max(0.0, key.min_height - z)
            if key.position is not None:
                if key.position == "goal":
                    px, py = gx, gy
                else:
                    ahead, left = key.position
                    px = x0 + ahead * math.cos(yaw) - left * math.sin(yaw)
                    py = y0 + ahead * math.sin(yaw) + left * math.cos(yaw)
                shift[0], shift[1] = px - x, py - y
            root = tuple(r + d for r, d in zip(root_pos, shift, strict=True))
            out.append((key.t, f"key {key.t:g} s", tuple(q), root, tuple(root_quat)))
        return out


class KeysEpisode(HopEpisode):
    """A hop case that also remembers the state at each key time."""

    def __init__(self, task: KeyframesTask, case: Case) -> None:
        super().__init__(task, case)
        self.snapshots: tuple = ()

    def finish_case(self, failed: bool, outputs: tuple) -> None:
        super().finish_case(failed, outputs[:-1])
        self.snapshots = outputs[-1]

    def deviations(self, character) -> list[dict]:
        """Per key: its deviation, in [0, 1], and the parts (a key the case never reached: NaN parts, 1)."""
        task = self.task
        x0, y0, _ = character.start_position
        params = task.task.params
        out = []
        for key, snap in zip(task.keys, self.snapshots or (None,) * len(task.keys), strict=True):
            if snap is None:  # the case ended (failed) before the key
                out.append({"deviation": 1.0, "angle_deg": math.nan, "height_m": math.nan, "position_m": math.nan})
                continue
            q, pos = snap
            out.append(key_deviation(key, q, pos, (self.gx, self.gy), (x0, y0), character.start_yaw,
                                     math.radians(params["angle_scale"]), params["distance_scale"]))
        return out

    def result(self, character) -> np.ndarray:
        row = super().result(character)
        if row[HOP_LAYOUT.index["failed"]]:
            return np.concatenate([row, [1.0, math.nan, math.nan, math.nan]])
        devs = self.deviations(character)
        weights = [k.weight for k in self.task.keys]
        term = fsum(w * d["deviation"] for w, d in zip(weights, devs, strict=True)) / fsum(weights)

        def mean_of(part: str) -> float:
            values = [d[part] for d in devs if not math.isnan(d[part])]
            return mean(values) if values else math.nan

        return np.concatenate([row, [term, mean_of("angle_deg"), mean_of("height_m"), mean_of("position_m")]])


def key_report(ctx, goals: Sequence[Case]):
    """Each goal's deviation at each key, a row per (goal, key): what ``luxogp evaluate`` prints.

    The cases are simulated again, as the row's own columns were, and read per key.
    """
    import pandas as pd

    from luxogp.gp.controller import controller_code
    from luxogp.sim import simulate
    from luxogp.sim.program import build_program

    runner = ctx.runner(goals)
    rows = []
    try:
        task = runner.task
        program = build_program(runner.world, controller_code(ctx.controller.trees, task.terminals), task)
        for case in goals:
            episode = task.episode(case)
            simulate(runner.world, program, episode)
            for k, (key, dev) in enumerate(zip(task.keys, episode.deviations(runner.character), strict=True)):
                rows.append({"goal": episode.case.goal, "key": k, "t": key.t, "weight": key.weight, **dev})
    finally:
        runner.close()
    return pd.DataFrame(rows)
