"""A character's sidecar drafted from its URDF, and the test that a character stands.

``luxogp character init URDF`` writes ``character.yaml`` beside a URDF it has never seen:

* actuated joints: every revolute and continuous joint (fixed and prismatic ones are left alone),
  parent before child;
* the neutral pose: every joint at 0 (clamped into its limits), or, if that does not stand, at the
  middle of its limits;
* the start height: the lowest collision point of the neutral pose 1 mm above the floor;
* PD gains and torque limits from the masses: for each joint, the inertia it turns (the reduced
  inertia of what it carries and of the rest, about its axis) and the torque gravity needs at full
  stretch, or to hold up the body's share on a foot below it, whichever is more; ``kp`` lets gravity
  bend it by at most 0.2 rad, gives at least a 4 Hz swing and, on a leg, is twice the stiffness with
  which the body standing on it topples; ``kd`` damps it (damping ratio 0.7) within what an explicit
  spring stands at ``sim.dt`` = 1/240 s (kd dt / I at most 0.5, ``I`` the inertia the joint turns when
  every other joint gives, from the floating figure's mass matrix), less until every spring together is
  stable over a step (:func:`explicit_radius`), and at a shorter step (the sidecar's ``max_dt``) where
  no damping will do; the torque
  limit is the URDF's ``effort`` (or 3 x gravity's need without one, or for an effort that is a placeholder:
  100 N m or more and over 100 x the need, as xacro files' 1000);
* fall links: the root, unless it is a foot, and every link that is not on the way from it to a foot
  (the feet are the links on the floor in the neutral pose): a lamp's arms and head, a quadruped's trunk.

It then checks that the draft stands for 2 s on every backend (:func:`stands`: no fall, the base
where it started, the pose kept) and, if not, doubles kp and the torque limits, twice at most, then
tries the middle of the joint ranges; it says what it guessed and how the stand went.  ``luxogp check``
runs the same stand for a config's character.
"""

from __future__ import annotations

import contextlib
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from luxogp.character import CHARACTER_FILE, Joint, load_character, parse_urdf
from luxogp.errors import CharacterError, LuxoError
from luxogp.results.folder import atomic_write

GRAVITY = 9.81
STAND_TIME = 2.0  # s
MAX_SAG = 0.2  # rad gravity may bend a joint at full stretch
MIN_SWING_HZ = 4.0
DAMPING_RATIO = 0.7
DT = 1 / 240  # the default sim.dt, for the explicit spring's limit kd dt / I < 0.5
FOOT = 0.005  # m: a link whose lowest point is this close to the floor stands on it
#: an effort at least this (N m) and this many times what gravity needs is a URDF's placeholder (xacro files
#: often say 1000), not a motor's
PLACEHOLDER_EFFORT, PLACEHOLDER_RATIO = 100.0, 100.0
#: rad/s: a URDF velocity limit at least this is a placeholder (xacro files say 1000 as they do for effort)
PLACEHOLDER_SPEED = 100.0
#: kd dt / I, I the inertia a joint turns when the others give: the most tried first, then less until the
#: figure's springs are stable together (:func:`explicit_radius`)
KD_CAPS = (0.5, 0.35, 0.25, 0.18, 0.12, 0.08)
#: a leg's spring at least this many times the toppling stiffness of the body standing on it
TOPPLE_MARGIN = 2.0
STABLE_SLACK = 1e-6  # the free body's modes sit at 1 up to rounding
#: the steps a draft tries, longest first: the first at which its springs are stable is its max_dt
STEPS = (DT, DT / 2, DT / 4, DT / 8)


@dataclass(frozen=True)
class Standing:
    """How a character held its neutral pose for :data:`STAND_TIME` on one backend."""

    character: str  # its name
    backend: str
    stands: bool
    moved_m: float  # how far the base drifted
    joint_deviation: float  # mean distance from neutral at the end, per joint range
    fell: bool
    end_speed: float  # m/s of the base at the end

    def describe(self) -> str:
        if self.stands:
            return (f"stands for {STAND_TIME:g} s on {self.backend} (the base moved {1000 * self.moved_m:.1f} mm, "
                    f"the pose within {100 * self.joint_deviation:.1f} % of the joints' ranges)")
        why = ("falls (a fall link on the floor, or the base tipped over)" if self.fell
               else f"does not hold still (the base moved {100 * self.moved_m:.1f} cm, the pose "
                    f"{100 * self.joint_deviation:.0f} % off, {100 * self.end_speed:.1f} cm/s at the end)")
        return f"{why} on {self.backend} in its neutral pose"

    def sentence(self) -> str:
        return f"character '{self.character}' {self.describe()}"


def stands(sidecar: str | Path, backend: str = "pybullet", seconds: float = STAND_TIME) -> Standing:
    """Hold the neutral pose for ``seconds``: no fall, the base within 1 cm of its start, the joints within
    5 % of their ranges of neutral, the base at rest at the end."""
    from luxogp.config import FitnessConfig, TaskConfig
    from luxogp.gp.tree import Const
    from luxogp.search.parallel import CaseRunner, EvalSpec
    from luxogp.sim import sim_for
    from luxogp.tasks.fitness import cases_frame

    goal = 0.1
    sim = sim_for(load_character(Path(sidecar)), backend=backend)
    spec = EvalSpec(str(Path(sidecar)), sim, TaskConfig(duration=seconds), FitnessConfig(), (goal,))
    runner = CaseRunner(spec)
    ch = runner.character
    try:
        rows = runner.run(tuple((Const(0.0),) for _ in range(ch.n_joints)), (goal,))
    finally:
        runner.close()
    case = cases_frame(rows, FitnessConfig()).iloc[0]
    moved = abs(float(case["final_distance"]) - goal) if math.isfinite(case["final_distance"]) else math.inf
    ok = (not case["failed"] and case["fall"] == 0 and moved < 0.01 and case["neutral"] < 0.05
          and case["end_speed"] < 0.02)
    return Standing(ch.name, backend, bool(ok), moved, float(case["neutral"]), bool(case["fall"] or case["failed"]),
                    float(case["end_speed"]))


# --------------------------------------------------------------------------- the draft


@dataclass
class Pose:
    """The figure in one pose, fixed at the origin: per link its lowest point (m), the frames and masses."""

    lowest: dict[str, float]
    low_point: dict[str, np.ndarray]  # where each link comes lowest, world
    com: dict[str, np.ndarray]  # centre of mass, world
    mass: dict[str, float]
    inertia: dict[str, np.ndarray]  # the inertia tensor about the centre of mass, world axes, kg m^2
    joint_origin: dict[str, np.ndarray]
    joint_axis: dict[str, np.ndarray]
    #: the floating figure's joint-space mass matrix, the base's 6 coordinates first, then the moving joints
    mass_matrix: np.ndarray
    dof: dict[str, int]  # each moving joint's row in it

    def free_inertia(self, joint: str) -> float:
        """The inertia a joint turns when every other joint gives, the base included: 1 / (M^-1)_jj, the
        most a torque at it meets at the highest frequencies, where an explicit spring goes unstable first."""
        k = self.dof[joint]
        return float(1.0 / np.linalg.inv(self.mass_matrix)[k, k])


def measure_pose(urdf: Path, joints: dict[str, Joint], angles: dict[str, float]) -> Pose:
    """The figure at ``angles`` (rad), from pybullet's own reading of the URDF (meshes included)."""
    from luxogp.sim.bullet import pb, quiet

    cid = pb.connect(pb.DIRECT)
    try:
        link_mass = {link.name: link.mass for link in parse_urdf(urdf)[0].values()}
        # its "No inertial data" warning for each massless frame is answered below (no mass, not 1 kg)
        with quiet() if 0 in link_mass.values() else contextlib.nullcontext():
            body = pb.loadURDF(str(urdf), (0, 0, 0), useFixedBase=False, flags=pb.URDF_USE_INERTIA_FROM_FILE,
                               physicsClientId=cid)  # floating, as the figure is (nothing is stepped)
        if body < 0:
            raise CharacterError("pybullet cannot load it", urdf)
        floor = pb.createMultiBody(0, pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=cid),
                                   basePosition=(0, 0, -10.0), physicsClientId=cid)
        index, links = {}, {}
        root = pb.getBodyInfo(body, physicsClientId=cid)[0].decode()
        links[-1] = root
        moving = []  # the joints with a coordinate, in pybullet's order
        for i in range(pb.getNumJoints(body, physicsClientId=cid)):
            info = pb.getJointInfo(body, i, physicsClientId=cid)
            index[info[1].decode()] = i
            links[i] = info[12].decode()
            if info[2] != pb.JOINT_FIXED:
                moving.append(info[1].decode())
            if link_mass.get(links[i]) == 0:  # pybullet gives a link without <inertial> 1 kg, the backends none
                pb.changeDynamics(body, i, mass=0.0, physicsClientId=cid)
        for name, q in angles.items():
            pb.resetJointState(body, index[name], q, 0.0, physicsClientId=cid)
        dof = {name: 6 + k for k, name in enumerate(moving)}
        matrix = np.array(pb.calculateMassMatrix(body, [angles.get(n, 0.0) for n in moving], physicsClientId=cid))
        pb.performCollisionDetection(physicsClientId=cid)
        lowest, low_point, com, mass, inertia, origin, axis = {}, {}, {}, {}, {}, {}, {}
        for i, link in links.items():
            points = pb.getClosestPoints(body, floor, 20.0, linkIndexA=i, physicsClientId=cid)
            nearest = min(points, key=lambda p: p[8], default=None)
            lowest[link] = math.inf if nearest is None else nearest[8] - 10.0
            low_point[link] = np.array(nearest[5] if nearest is not None else (0.0, 0.0, math.inf))
            dyn = pb.getDynamicsInfo(body, i, physicsClientId=cid)
            if i < 0:
                pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=cid)
                at, frame = pb.multiplyTransforms(pos, orn, dyn[3], dyn[4])
            else:
                at, frame = pb.getLinkState(body, i, computeForwardKinematics=1, physicsClientId=cid)[:2]
            rot = np.array(pb.getMatrixFromQuaternion(frame)).reshape(3, 3)  # the principal axes, world
            mass[link], com[link] = float(dyn[0]), np.array(at)
            inertia[link] = rot @ np.diag(dyn[2]) @ rot.T
        for name, i in index.items():
            info = pb.getJointInfo(body, i, physicsClientId=cid)
            state = pb.getLinkState(body, i, computeForwardKinematics=1, physicsClientId=cid)
            origin[name] = np.array(state[4])  # the child link's frame: the joint
            rot = np.array(pb.getMatrixFromQuaternion(state[5])).reshape(3, 3)
            a = rot @ np.array(info[13])
            axis[name] = a / max(np.linalg.norm(a), 1e-12)
        return Pose(lowest, low_point, com, mass, inertia, origin, axis, matrix, dof)
    finally:
        pb.disconnect(cid)


def subtree(joints: dict[str, Joint], joint: str) -> list[str]:
    """The links a joint carries: its child and everything below it."""
    out, stack = [], [joints[joint].child]
    while stack:
        link = stack.pop()
        out.append(link)
        stack += [j.child for j in joints.values() if j.parent == link]
    return out


def gains(pose: Pose, joints: dict[str, Joint], actuated: Sequence[str],
          feet: Sequence[str]) -> tuple[dict, dict, dict, list[str]]:
    """kp, kd and torque limit per joint (see the module docstring), and what is worth saying about them."""
    kp, limit, notes = {}, {}, []
    free, ideal = {}, {}  # per joint: the inertia it turns when the others give; the damping ratio's kd
    share = sum(pose.mass.values()) * GRAVITY / max(len(feet), 1)  # N each foot bears, standing
    for name in actuated:
        carried = set(subtree(joints, name))
        a, o = pose.joint_axis[name], pose.joint_origin[name]

        def lever(point: np.ndarray, a=a, o=o) -> float:  # its distance from the joint's axis
            r = point - o
            return float(np.linalg.norm(r - (r @ a) * a))

        need, inertia = 0.0, {True: 0.0, False: 0.0}  # about the axis: what the joint carries, and the rest
        for link in pose.mass:
            if link in carried:
                need += pose.mass[link] * GRAVITY * lever(pose.com[link])
            inertia[link in carried] += pose.mass[link] * lever(pose.com[link]) ** 2 + a @ pose.inertia[link] @ a
        topple = 0.0  # N m / rad: how fast gravity's torque grows as the body standing on the joint leans
        for foot in carried.intersection(feet):  # a leg's joint also holds up the body standing on that foot
            need = max(need, share * lever(pose.low_point[foot]))
            rest = [link for link in pose.mass if link not in carried]
            mass = sum(pose.mass[link] for link in rest)
            if mass > 0:  # the rest on the joint is an inverted pendulum: the spring must be stiffer than it
                height = sum(pose.mass[link] * pose.com[link][2] for link in rest) / mass - o[2]
                topple = max(topple, share * max(height, 0.0) * math.sqrt(max(0.0, 1 - a[2] ** 2)))
        # A free-floating figure: the spring turns both sides against each other, so what it sees is the
        # reduced inertia of the two, at most the lighter side's.
        both = inertia[True] + inertia[False]
        felt = max(inertia[True] * inertia[False] / both if both > 0 else 0.0, 1e-7)
        k = max(need / MAX_SAG, TOPPLE_MARGIN * topple, felt * (2 * math.pi * MIN_SWING_HZ) ** 2)
        free[name] = max(pose.free_inertia(name), 1e-9)
        ideal[name] = 2 * DAMPING_RATIO * math.sqrt(k * felt)
        effort = joints[name].effort
        placeholder = effort >= PLACEHOLDER_EFFORT and effort > PLACEHOLDER_RATIO * need
        tau = effort if effort > 0 and not placeholder else 3 * need
        if placeholder:
            notes.append(f"joint {name}: the URDF's effort ({effort:g} N m) is {effort / max(need, 1e-9):.0f} x the "
                         f"{need:.3g} N m gravity needs at full stretch, a placeholder most likely: the torque limit "
                         "is 3 x that need (set the motor's)")
        if effort > 0 and effort < 1.2 * need:
            notes.append(f"joint {name}: the URDF's effort ({effort:g} N m) is below 1.2 x the {need:.3g} N m "
                         "gravity needs at full stretch")
        kp[name], limit[name] = _round(k), _round(max(tau, 1e-3))
    # The damping the explicit spring stands: kd dt / I at most 0.5 for the inertia the joint turns when the
    # others give; less where the joints together still go unstable (a leg's chain of light links); and a
    # shorter step where no damping will do (light feet on legs stiff enough to hold a humanoid up).
    for dt in STEPS:
        for cap in KD_CAPS:
            kd = {n: _round(min(ideal[n], cap * free[n] / dt)) for n in actuated}
            if explicit_radius(pose, actuated, kp, kd, dt) <= 1 + STABLE_SLACK:
                break
        else:
            continue
        break
    else:
        notes.append(f"the springs are unstable even at sim.dt = 1/{1 / dt:g} s: lower kp (the joints of the "
                     "lightest links first)")
    if dt < DT:
        notes.append(f"max_dt 1/{1 / dt:g} s: the springs are stable at that step, not at 1/{1 / DT:g} s (the "
                     f"lightest links on the stiffest joints); give configs sim.dt: 1/{1 / dt:g} or less")
    weak = [n for n in actuated if kd[n] < 0.5 * ideal[n]]
    if weak:
        notes.append(f"damped less than critically, as the explicit spring needs at sim.dt: {', '.join(weak)}")
    return kp, kd, limit, notes, dt


def explicit_radius(pose: Pose, actuated: Sequence[str], kp: dict[str, float], kd: dict[str, float],
                    dt: float = DT) -> float:
    """The spectral radius of one step of the springs on the floating figure, linearised about ``pose`` (no
    gravity, no floor): semi-implicit Euler, as both engines step, with the torques of the step before.
    At most 1 (the free body's own modes are 1) is stable; more, and the joints' velocities grow each step.
    (Checked in the neutral pose only: over random poses within the limits even the shipped lamp, which has
    hopped for thousands of runs, reads up to 1.4, so that check would refuse what works.)"""
    minv = np.linalg.inv(pose.mass_matrix)
    n = len(minv)
    stiff, damp = np.zeros((n, n)), np.zeros((n, n))
    for name in actuated:
        k = pose.dof[name]
        stiff[k, k], damp[k, k] = kp[name], kd[name]
    eye = np.eye(n)
    dv_q, dv_v = -dt * minv @ stiff, eye - dt * minv @ damp  # v' = dv_q q + dv_v v; q' = q + dt v'
    step = np.block([[eye + dt * dv_q, dt * dv_v], [dv_q, dv_v]])
    return float(np.abs(np.linalg.eigvals(step)).max())


def _round(x: float) -> float:
    return float(f"{x:.3g}")


def draft(urdf: Path, name: str | None = None, neutral: str = "zero") -> tuple[dict[str, Any], list[str]]:
    """A sidecar (as a mapping) for ``urdf``, and the notes on what was guessed; ``neutral``: "zero" or "middle"."""
    sidecar, notes, _, _ = _draft(urdf, name, neutral)
    return sidecar, notes


def _draft(urdf: Path, name: str | None, neutral: str) -> tuple[dict[str, Any], list[str], Pose, float]:
    """The draft, its notes, the pose it was measured in and the step its springs are stable at."""
    links, joints, root = parse_urdf(urdf)
    order = [root]
    for link in order:
        order += [j.child for j in joints.values() if j.parent == link]
    actuated = [j.name for link in order for j in joints.values() if j.parent == link
                and j.type in ("revolute", "continuous")]
    if not actuated:
        raise CharacterError("has no revolute or continuous joint to drive", urdf)
    angles = {}
    for n in actuated:
        j = joints[n]
        bounded = j.type == "revolute" and math.isfinite(j.lower) and math.isfinite(j.upper)
        if neutral == "middle" and bounded:
            angles[n] = (j.lower + j.upper) / 2
        else:
            angles[n] = min(max(0.0, j.lower), j.upper) if bounded else 0.0
    pose = measure_pose(urdf, joints, angles)
    bottom = min(pose.lowest.values())
    if not math.isfinite(bottom):
        raise CharacterError("has no collision geometry: nothing could stand on the floor", urdf)
    feet = sorted(link for link, z in pose.lowest.items() if z - bottom <= FOOT)
    parent = {j.child: j.parent for j in joints.values()}
    legs = set()  # the links on the way from the root to a foot, the root itself left out
    for foot in feet:
        link = foot
        while link != root:
            legs.add(link)
            link = parent[link]
    fall = [link for link in order if link not in feet and link not in legs]
    kp, kd, limit, notes, dt = gains(pose, joints, actuated, feet)
    skipped = [f"{j.name} ({j.type})" for j in joints.values() if j.name not in actuated]
    sidecar = {
        "name": name or urdf.stem,
        "description": f"drafted by luxogp character init from {urdf.name}: {len(actuated)} actuated joints",
        "urdf": urdf.name,
        "base_link": root,
        "actuated_joints": actuated,
        "neutral_deg": {n: _round(math.degrees(q)) if abs(q) > 1e-12 else 0.0 for n, q in angles.items()},
        "pd": {"kp": kp, "kd": kd, "torque_limit": limit},
        "fall_links": fall,
        "max_tilt_deg": 60.0,
        "start": {"base_position": [0.0, 0.0, _round(-bottom + 0.001)], "base_yaw_deg": 0.0},
    }
    if dt < DT:
        sidecar["max_dt"] = f"1/{1 / dt:g}"
    speeds = {n: joints[n].velocity for n in actuated}
    if all(0 < v < PLACEHOLDER_SPEED for v in speeds.values()):
        sidecar["pd"]["velocity_limit"] = {n: _round(v) for n, v in speeds.items()}
        notes.append("velocity limits from the URDF: each motor's torque falls to nothing at its joint's "
                     "<limit velocity> (a light link on a strong motor would otherwise spin up to hundreds of rad/s)")
    notes = [f"actuated joints: {', '.join(actuated)} (every revolute and continuous joint)"
             + (f"; left alone: {', '.join(skipped)}" if skipped else ""),
             f"neutral pose: {'the middle of each joint range' if neutral == 'middle' else 'every joint at 0'}",
             f"on the floor: {', '.join(feet)}; fall links (neither on the floor nor on the way to it): "
             f"{', '.join(fall) or 'none'}",
             f"start height: {100 * (-bottom + 0.001):.2f} cm (the lowest collision point 1 mm above the floor)",
             "PD gains from the masses: gravity bends a joint at most 0.2 rad, a swing of at least 4 Hz, "
             "a leg twice as stiff as the body toppling over it, damping ratio 0.7 within what the explicit "
             "spring stands (kd dt / I <= 0.5, I what a joint turns when the others give; all the springs "
             "checked stable together), torque limits from the URDF's effort",
             *notes]
    return sidecar, notes, pose, dt


@dataclass
class Initialised:
    path: Path
    notes: list[str]
    standing: list[Standing]


def init_character(urdf: str | Path, out: str | Path | None = None, name: str | None = None,
                   force: bool = False, backends: Sequence[str] = ("pybullet", "mujoco")) -> Initialised:
    """Write a drafted sidecar for ``urdf`` (``character.yaml`` beside it unless ``out`` says where) and test
    that it stands on ``backends``; stiffer springs (x2, x4) or the middle of the joint ranges if it does not."""
    urdf = Path(urdf)
    if not urdf.is_file():
        raise LuxoError("no such file", urdf)
    out = Path(out) if out is not None else urdf.parent / CHARACTER_FILE
    if out.is_dir():
        out = out / CHARACTER_FILE
    if out.exists() and not force:
        raise LuxoError("exists already (--force replaces it)", out)
    try:
        rel = os.path.relpath(urdf.resolve(), out.parent.resolve())
    except ValueError:
        rel = ".."
    if rel.startswith(".."):
        raise LuxoError(f"must be in {urdf.name}'s folder or above it (a sidecar's URDF path stays inside its folder)",
                        out)
    tried: list[Standing] = []
    for neutral in ("zero", "middle"):
        sidecar, notes, pose, step = _draft(urdf, name, neutral)
        sidecar["urdf"] = Path(rel).as_posix()
        pd = sidecar["pd"]
        for stiffer in (1, 2, 4):
            if stiffer > 1:  # kd stays: more would break the explicit spring's limit
                kp = {j: _round(v * 2) for j, v in pd["kp"].items()}
                if explicit_radius(pose, sidecar["actuated_joints"], kp, pd["kd"], step) > 1 + STABLE_SLACK:
                    break  # stiffer springs would go unstable at sim.dt
                pd["kp"], pd["torque_limit"] = kp, {j: _round(v * 2) for j, v in pd["torque_limit"].items()}
            write_sidecar(out, sidecar, notes)
            tried = [stands(out, b) for b in backends]
            if all(s.stands for s in tried):
                if stiffer > 1:
                    notes.append(f"springs stiffened x{stiffer} (kp and torque limits) to stand")
                    write_sidecar(out, sidecar, notes)
                return Initialised(out, notes, tried)
    notes.append("it does not stand: edit neutral_deg, pd and start, then run luxogp check")
    write_sidecar(out, sidecar, notes)
    return Initialised(out, notes, tried)


def write_sidecar(path: Path, sidecar: dict[str, Any], notes: Sequence[str]) -> Path:
    head = ["# Drafted by `luxogp character init`: what it guessed (check each, then `luxogp check`):",
            *(f"#   {line}" for line in notes)]
    body = yaml.safe_dump(sidecar, sort_keys=False, default_flow_style=None, width=100)
    return atomic_write(path, "\n".join(head) + "\n" + body)

