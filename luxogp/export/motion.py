"""Motion recording: simulate a controller for a goal and keep every link's pose per frame.

Frames are sampled on exact physics steps: frame f is the state after step
``round(f / fps / dt)``, so frame times never drift from the simulation however
long the clip is (truncating ``t * fps`` in a loop would).  Frames run from 0 to
the end of the time allotment.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from luxogp.character import Character
from luxogp.errors import LuxoError
from luxogp.export.transforms import (
    compose,
    quat_continuous,
    quat_from_rpy,
    quat_multiply,
    quat_normalize,
    quat_rotate,
    relative,
)
from luxogp.sim.backend import Prop

DEFAULT_FPS = 24.0


@dataclass(frozen=True, eq=False)
class Motion:
    """One clip: the world and parent-relative transform of every link at every frame.

    Arrays are indexed ``[frame, link]``; positions in metres, quaternions xyzw
    with a continuous sign along time.  ``parents[i]`` is the index of link i's
    parent link in ``links`` (-1 for the root).
    """

    name: str
    character: Character
    goal: float
    goal_point: tuple[float, float, float]
    fps: float
    dt: float
    steps: np.ndarray  # (F,) physics step of each frame
    links: tuple[str, ...]
    parents: tuple[int, ...]
    world_pos: np.ndarray  # (F, L, 3)
    world_quat: np.ndarray  # (F, L, 4)
    local_pos: np.ndarray  # (F, L, 3)
    local_quat: np.ndarray  # (F, L, 4)
    gravity: float = 9.81  # m/s^2, for physics-aware exports
    stopped_at: float | None = None  # sim time the case ended early (controller failure), else None
    summary: dict[str, Any] = field(default_factory=dict)
    ghosts: tuple[Ghost, ...] = ()  # poses to draw over the motion: a task's key poses
    props: tuple[PlacedProp, ...] = ()  # the task's static props where this clip's case put them (limbo's pole)
    case: dict[str, float] = field(default_factory=dict)  # the clip's fitness case, by parameter (goal, bearing...)

    @property
    def n_frames(self) -> int:
        return len(self.steps)

    @property
    def times(self) -> np.ndarray:
        """Presentation time of each frame, ``f / fps`` (s)."""
        return np.arange(self.n_frames) / self.fps

    @property
    def sim_times(self) -> np.ndarray:
        """Simulation time each frame was sampled at, ``step * dt`` (s)."""
        return self.steps * self.dt

    @property
    def duration(self) -> float:
        return (self.n_frames - 1) / self.fps

    @classmethod
    def from_world(cls, *, name: str, character: Character, goal: float, fps: float, dt: float,
                   steps: Sequence[int], world_pos: np.ndarray, world_quat: np.ndarray,
                   goal_point: tuple[float, float, float] = (0.0, 0.0, 0.0), **extra: Any) -> Motion:
        """Build a motion from world poses (in ``character.link_order()``); locals are derived."""
        links = tuple(character.link_order())
        parents = link_parents(character, links)
        pos = np.asarray(world_pos, dtype=float)
        quat = quat_continuous(quat_normalize(world_quat))
        local_pos = np.empty_like(pos)
        local_quat = np.empty_like(quat)
        for i, p in enumerate(parents):
            if p < 0:
                local_pos[:, i], local_quat[:, i] = pos[:, i], quat[:, i]
            else:
                local_pos[:, i], local_quat[:, i] = relative(pos[:, p], quat[:, p], pos[:, i], quat[:, i])
        local_quat = quat_continuous(local_quat)
        return cls(name=name, character=character, goal=float(goal), goal_point=tuple(map(float, goal_point)),
                   fps=float(fps), dt=float(dt), steps=np.asarray(steps, dtype=int), links=links,
                   parents=parents, world_pos=pos, world_quat=quat, local_pos=local_pos,
                   local_quat=local_quat, **extra)


@dataclass(frozen=True)
class PlacedProp:
    """A task's prop (:class:`luxogp.sim.backend.Prop`) at its pose for one clip (xyzw quaternion)."""

    prop: Prop
    position: tuple[float, float, float]
    quaternion: tuple[float, float, float, float]


@dataclass(frozen=True, eq=False)
class Ghost:
    """A pose drawn over a motion, not part of it: the key pose an animator asked for at time ``t``."""

    t: float
    label: str
    world_pos: np.ndarray  # (L, 3), links as in the motion
    world_quat: np.ndarray  # (L, 4)


def _axis_quat(axis: Sequence[float], angle: float) -> np.ndarray:
    a = np.asarray(axis, dtype=float)
    a = a / (np.linalg.norm(a) or 1.0)
    return np.array([*(a * math.sin(angle / 2)), math.cos(angle / 2)])


def pose_links(character: Character, root_pos: Sequence[float], root_quat: Sequence[float],
               q: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """Forward kinematics: every link frame (``character.link_order()``) for the root's frame and joint angles.

    ``q`` gives the actuated joints' angles (rad, absolute, in ``character.actuated`` order);
    other joints are held at 0.  Revolute and continuous joints turn about their axis,
    prismatic ones slide along it.
    """
    angles = dict(zip(character.actuated, (float(v) for v in q), strict=True))
    by_child = {j.child: j for j in character.joints.values()}
    frames: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    for link in character.link_order():
        if link == character.root:
            frames[link] = (np.asarray(root_pos, dtype=float), quat_normalize(np.asarray(root_quat, dtype=float)))
            continue
        joint = by_child[link]
        value = angles.get(joint.name, 0.0)
        offset, turn = np.asarray(joint.xyz, dtype=float), quat_from_rpy(joint.rpy)
        if joint.type in ("revolute", "continuous"):
            turn = quat_normalize(quat_multiply(turn, _axis_quat(joint.axis, value)))
        elif joint.type == "prismatic":
            offset = offset + quat_rotate(turn, np.asarray(joint.axis, dtype=float) * value)
        frames[link] = compose(*frames[joint.parent], offset, turn)
    order = character.link_order()
    return np.array([frames[n][0] for n in order]), np.array([frames[n][1] for n in order])


def link_parents(character: Character, links: Sequence[str]) -> tuple[int, ...]:
    parent_of = {j.child: j.parent for j in character.joints.values()}
    index = {name: i for i, name in enumerate(links)}
    return tuple(index[parent_of[name]] if name in parent_of else -1 for name in links)


def frame_steps(duration: float, dt: float, fps: float) -> np.ndarray:
    """The physics step of every frame from 0 to the end of the allotment."""
    if not (math.isfinite(fps) and fps > 0):
        raise LuxoError(f"fps must be a positive number, got {fps!r}")
    if fps * dt > 1.0 + 1e-9:
        raise LuxoError(f"fps {fps:g} is above the physics rate ({1 / dt:g} steps per second)")
    n = math.floor(duration * fps + 1e-9) + 1
    return np.array([round(f / fps / dt) for f in range(n)], dtype=int)


def record_motions(ctx, goals: Sequence, fps: float = DEFAULT_FPS,
                   names: Sequence[str] | None = None) -> list[Motion]:
    """Simulate ``ctx`` (a :class:`luxogp.api.ControllerContext`) for each fitness case and record it.

    A case is a :class:`luxogp.tasks.Case`, or what one is made from: a goal distance, or for a task whose
    cases have several parameters a tuple of them (each checked by the task's rules).
    """
    from luxogp.tasks.fitness import cases_frame

    if not len(goals):
        raise LuxoError("no goal to export (give at least one --goal)")
    goals = ctx.cases(list(goals), "--goal")
    dt = ctx.sim.dt
    task_cls = ctx.task_class
    names = list(names) if names is not None else unique_names([task_cls.case_name(g) for g in goals])

    runner = ctx.runner(goals)
    keyed = runner.task.ghost_poses if runner.task.draws_ghosts else None  # poses to draw over its motion
    motions = []
    try:
        n_links = len(ctx.character.link_order())
        for goal, name in zip(goals, names, strict=True):
            episode = runner.task.episode(goal)
            steps = frame_steps(episode.case_time, dt, fps)  # a clip as long as its case
            frames_at: dict[int, list[int]] = {}
            for f, k in enumerate(steps):
                frames_at.setdefault(int(k), []).append(f)
            pos = np.full((len(steps), n_links, 3), np.nan)
            quat = np.full((len(steps), n_links, 4), np.nan)
            last = [-1]
            states: list = []

            def on_step(k: int, world, pos=pos, quat=quat, last=last, states=states, frames_at=frames_at) -> None:
                for f in frames_at.get(k, ()):
                    poses = world.link_poses()
                    pos[f] = [p for p, _ in poses]
                    quat[f] = [q for _, q in poses]
                    last[0] = f
                if keyed is not None:
                    states.append((world.read(), world.link_poses()[0]))

            case = runner.run(ctx.controller.trees, [goal], on_step)
            stopped_at = None
            if last[0] < len(steps) - 1:  # the case ended early: hold the last pose to the end
                if last[0] < 0:
                    raise LuxoError(f"the simulation for {name} produced no frame")
                stopped_at = float(steps[last[0]] * dt)
                pos[last[0] + 1:] = pos[last[0]]
                quat[last[0] + 1:] = quat[last[0]]
            summary = {k: _plain(v) for k, v in cases_frame(case, ctx.fitness, ctx.layout).iloc[0].to_dict().items()}
            point = tuple(float(v) for v in task_cls.goal_point(ctx.character, goal))  # where its X lies
            x0, y0, _ = ctx.character.start_position
            distance = goal.goal if len(goal) == 1 else math.hypot(point[0] - x0, point[1] - y0)
            poses = episode.prop_poses()
            props = tuple(PlacedProp(p, *(tuple(map(float, v)) for v in poses[p.name]))
                          for p in runner.task.props if p.name in poses)
            ghosts = () if keyed is None else tuple(
                Ghost(t, label, *pose_links(ctx.character, root_pos, root_quat, q))
                for t, label, q, root_pos, root_quat in keyed(goal, states, dt))
            motions.append(Motion.from_world(
                name=name, character=ctx.character, goal=distance, fps=fps, dt=dt, steps=steps,
                world_pos=pos, world_quat=quat, goal_point=point,
                gravity=ctx.sim.gravity, stopped_at=stopped_at, summary=summary, ghosts=ghosts, props=props,
                case=goal.as_dict()))
    finally:
        runner.close()
    return motions




def scene_name(character: str, name: str) -> str:
    """The name of something an importer makes an object of (a link's node, a visual's mesh, the skeleton): the
    character's name before it (``lamp_base``), so that two characters imported into one scene keep theirs apart."""
    return f"{character}_{name}"


def unique_names(names: Sequence[str]) -> list[str]:
    """The names, a suffix ``_2``, ``_3``... added to repeats."""
    used: set[str] = set()
    out = []
    for name in names:
        unique, n = name, 1
        while unique in used:
            n += 1
            unique = f"{name}_{n}"
        used.add(unique)
        out.append(unique)
    return out


def _plain(value: Any) -> Any:
    if hasattr(value, "item"):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value
