"""MuJoCo backend: the character's URDF through MuJoCo's own compiler, with a floating base and a floor.

The model is built once per world from the same URDF and sidecar the pybullet backend
loads, made to behave as luxogp's pybullet world does:

* the URDF's inertias as given (no inertia from geoms, no balancing), every link a body;
* a free joint on the root link, placed at the sidecar's start pose;
* a floor plane; the character collides with it and the task's props, not with itself
  (unless ``sim.self_collision``, when only parent and child are exempt, as in pybullet);
* friction ``sim.floor_friction`` squared on every geom: Bullet multiplies the two
  frictions of a contact (both ``floor_friction`` there), MuJoCo takes the larger;
* no joint damping, armature or friction; joint limits from the URDF; torques written
  straight into ``qfrc_applied`` (the PD springs clamp them, as on pybullet).

What a URDF cannot say (contact softness, solver iterations, integrator, friction cone)
comes from the sidecar's optional ``mujoco:`` section; MuJoCo's defaults otherwise.  The
floor force and the fall-link and prop contacts are read from contact sensors, so a step's
reads are three ``tolist()`` calls (the fast path, :meth:`MuJoCoWorld.engine_code`).
"""

from __future__ import annotations

import functools
import math
import os
from collections.abc import Sequence

import numpy as np

from luxogp.character import Character
from luxogp.config import SimConfig
from luxogp.errors import CharacterError
from luxogp.sim.backend import GROUND_RANGE, EngineCode, Prop, State, World
from luxogp.sim.spring import make_spring

os.environ.setdefault("MUJOCO_GL", "disable")  # physics only: never look for an OpenGL context
try:
    import mujoco
except ImportError as exc:
    raise ImportError(f"MuJoCo is not installed ({exc}), a dependency of luxogp: pip install mujoco") from None

_step = mujoco.mj_step
ROOT_JOINT = "luxogp_root"
FLOOR = "luxogp_floor"
# Collision bits: the character (2) meets the world (1): floor and props.  (contype & conaffinity of the other)
CHARACTER_BITS, WORLD_BITS, SELF_BITS = (2, 1), (1, 2), (3, 3)
INTEGRATORS = {"euler": mujoco.mjtIntegrator.mjINT_EULER, "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
               "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT, "rk4": mujoco.mjtIntegrator.mjINT_RK4}
CONES = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}
_CONTACT = mujoco.mjtSensor.mjSENS_CONTACT
_FOUND, _NET_FORCE = [1, 0, 1], [3, 3, 1]  # contact sensor intprm: (data: found | force, reduce: netforce, num)


class MuJoCoWorld(World):
    """A floor, one character and a task's props in a MuJoCo model; one ``MjData``, restored per case."""

    takes_props = True
    measures_ground = True

    def __init__(self, character: Character, sim: SimConfig, props: Sequence[Prop] = ()) -> None:
        super().__init__(character, sim, props)
        self.model = self._compile(self._spec())
        self.data = mujoco.MjData(self.model)
        self._addresses()
        self._pose_neutral()
        self._settle(round(sim.settle_time / sim.dt))
        self._start_kind = mujoco.mjtState.mjSTATE_INTEGRATION
        self._start = self._state()

    # ------------------------------------------------------------------ the model

    def _spec(self) -> mujoco.MjSpec:
        ch, sim = self.character, self._sim
        try:
            spec = mujoco.MjSpec.from_file(str(ch.urdf))
        except Exception as exc:  # MuJoCo's own message, one line
            raise CharacterError(f"MuJoCo cannot read it: {str(exc).strip().splitlines()[0]}", ch.urdf) from None
        c = spec.compiler
        c.fusestatic = False
        c.discardvisual = True
        c.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
        c.balanceinertia = False
        c.boundmass = c.boundinertia = 0.0
        option = spec.option
        option.timestep = sim.dt
        option.gravity = [0.0, 0.0, -sim.gravity]
        extra = ch.mujoco
        if "iterations" in extra:
            option.iterations = extra["iterations"]
        if "integrator" in extra:
            option.integrator = INTEGRATORS[extra["integrator"]]
        if "cone" in extra:
            option.cone = CONES[extra["cone"]]
        for joint in spec.joints:
            joint.damping, joint.armature, joint.frictionloss = [0.0, 0.0, 0.0], 0.0, 0.0
        root = spec.body(ch.root)
        root.add_freejoint(name=ROOT_JOINT)
        root.pos = list(ch.start_position)
        root.quat = [math.cos(ch.start_yaw / 2), 0.0, 0.0, math.sin(ch.start_yaw / 2)]  # w x y z
        mu = sim.floor_friction ** 2
        bits = SELF_BITS if sim.self_collision else CHARACTER_BITS
        for geom in spec.geoms:
            geom.contype, geom.conaffinity = bits
            self._surface(geom, mu)
        floor = spec.worldbody.add_geom(name=FLOOR, type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0, 0, 1])
        floor.contype, floor.conaffinity = WORLD_BITS
        self._surface(floor, mu)
        for prop in self.props:
            self._prop_geom(spec, prop, mu)
        spec.add_sensor(name="floor_force", type=_CONTACT, objtype=mujoco.mjtObj.mjOBJ_BODY, objname=ch.root,
                        reftype=mujoco.mjtObj.mjOBJ_GEOM, refname=FLOOR, intprm=_NET_FORCE)
        for link in ch.fall_links:
            spec.add_sensor(name=f"fall_{link}", type=_CONTACT, objtype=mujoco.mjtObj.mjOBJ_BODY, objname=link,
                            reftype=mujoco.mjtObj.mjOBJ_GEOM, refname=FLOOR, intprm=_FOUND)
        for prop in self.props:
            missing = [n for n in prop.touch_links if n not in ch.links]
            if missing:
                raise ValueError(f"{ch.name} has no link {', '.join(missing)} (touch_links of {prop.name})")
            for link in prop.touch_links:
                spec.add_sensor(name=f"touch_{prop.name}_{link}", type=_CONTACT, objtype=mujoco.mjtObj.mjOBJ_BODY,
                                objname=link, reftype=mujoco.mjtObj.mjOBJ_GEOM, refname=prop.name, intprm=_FOUND)
        # the last sensor, so that every other keeps its slot: any body of the character (the subtree of its
        # root) on the floor
        spec.add_sensor(name="grounded", type=_CONTACT, objtype=mujoco.mjtObj.mjOBJ_XBODY, objname=ch.root,
                        reftype=mujoco.mjtObj.mjOBJ_GEOM, refname=FLOOR, intprm=_FOUND)
        return spec

    def _surface(self, geom, mu: float) -> None:
        geom.friction = [mu, 0.005, 0.0001]
        extra = self.character.mujoco
        if "solref" in extra:
            geom.solref = list(extra["solref"])
        if "solimp" in extra:
            geom.solimp = list(extra["solimp"])

    def _prop_geom(self, spec: mujoco.MjSpec, prop: Prop, mu: float) -> None:
        """A prop: a geom on a mocap body (static, but posed per case), parked out of reach until a case
        places it.  (A geom of the world body cannot move: MuJoCo's collision tree of it is built once.)"""
        if prop.shape == "box":
            kind, size = mujoco.mjtGeom.mjGEOM_BOX, [v / 2 for v in prop.size]
        elif prop.shape == "cylinder":
            kind, size = mujoco.mjtGeom.mjGEOM_CYLINDER, [prop.size[0], prop.size[1] / 2, 0.0]
        else:
            raise ValueError(f"prop {prop.name}: unknown shape {prop.shape!r} (box or cylinder)")
        body = spec.worldbody.add_body(name=prop.name, mocap=True, pos=[0.0, 0.0, -10.0])
        geom = body.add_geom(name=prop.name, type=kind, size=size, rgba=list(prop.rgba))
        geom.contype, geom.conaffinity = WORLD_BITS
        self._surface(geom, mu)

    def _compile(self, spec: mujoco.MjSpec) -> mujoco.MjModel:
        try:
            return spec.compile()
        except Exception as exc:
            raise CharacterError(f"MuJoCo cannot compile it: {str(exc).strip().splitlines()[0]}",
                                 self.character.urdf) from None

    def _addresses(self) -> None:
        m, ch = self.model, self.character
        root = m.joint(ROOT_JOINT)
        self._root_q, self._root_v = int(root.qposadr[0]), int(root.dofadr[0])
        self._qadr = [int(m.joint(n).qposadr[0]) for n in ch.actuated]
        self._dadr = [int(m.joint(n).dofadr[0]) for n in ch.actuated]
        self._bodies = [m.body(n).id for n in ch.link_order()]
        self._floor_id = m.geom(FLOOR).id
        mine = set(self._bodies)
        self._geoms = [g for g in range(m.ngeom) if int(m.geom_bodyid[g]) in mine]  # the character's, for ground()
        # pybullet reports the base's inertial frame as the URDF gives it (MuJoCo's body_iquat are the
        # principal axes it found, which may be turned): the centre of mass, and the URDF's rpy
        link = ch.links[ch.root]
        self._com = tuple(float(v) for v in link.inertial_xyz)
        self._com_frame = _quaternion_rpy(*link.inertial_rpy)
        self._prop_ids = {p.name: int(m.body(p.name).mocapid[0]) for p in self.props}
        self._touch_slots = [[m.sensor(f"touch_{p.name}_{n}").adr[0] for n in p.touch_links] for p in self.props]
        self._fall_slots = [int(m.sensor(f"fall_{n}").adr[0]) for n in ch.fall_links]
        # the sensor gives the contacts found, then the net force of the base on the floor, x y z (world)
        self._force_slot = int(m.sensor("floor_force").adr[0]) + 3
        self._grounded_slot = int(m.sensor("grounded").adr[0])

    def _pose_neutral(self) -> None:
        for adr, q in zip(self._qadr, self.character.neutral, strict=True):
            self.data.qpos[adr] = float(q)
        mujoco.mj_forward(self.model, self.data)

    def _settle(self, steps: int) -> None:
        """Let the character come to rest on the floor, its springs holding the neutral pose."""
        spring, neutral = make_spring(self.character), (0.0,) * self.character.n_joints
        for _ in range(max(1, steps)):
            s = self.read()
            self.step(list(spring(neutral, s.q, s.dq)))

    def _state(self) -> np.ndarray:
        state = np.empty(mujoco.mj_stateSize(self.model, self._start_kind))
        mujoco.mj_getState(self.model, self.data, state, self._start_kind)
        return state

    # ------------------------------------------------------------------ per case

    def reset(self) -> None:
        mujoco.mj_setState(self.model, self.data, self._start, self._start_kind)
        mujoco.mj_forward(self.model, self.data)  # contacts and sensors of the start, not of the last case

    def place(self, name: str, position: Sequence[float], quaternion: Sequence[float]) -> None:
        """Put prop ``name`` at a pose (xyzw), for the case about to run."""
        mocap = self._prop_ids[name]
        x, y, z, w = (float(v) for v in quaternion)
        self.data.mocap_pos[mocap] = [float(v) for v in position]
        self.data.mocap_quat[mocap] = [w, x, y, z]
        mujoco.mj_forward(self.model, self.data)

    def read(self) -> State:
        # The same reads as engine_code's lines; this one is for callers outside a case program.
        qpos, qvel, sd = self.data.qpos.tolist(), self.data.qvel.tolist(), self.data.sensordata.tolist()
        r, v = self._root_q, self._root_v
        pos, o, vel, w = qpos[r:r + 3], qpos[r + 3:r + 7], qvel[v:v + 3], qvel[v + 3:v + 6]
        up_z = 1.0 - 2.0 * (o[1] * o[1] + o[2] * o[2])
        if self._offset:
            pos, vel, up_z = self._com_state(pos, o, vel, w)
        return State(tuple(qpos[a] for a in self._qadr), tuple(qvel[a] for a in self._dadr), tuple(pos),
                     tuple(vel), up_z, -sd[self._force_slot], any(sd[a] > 0.0 for a in self._fall_slots),
                     any(sd[a] > 0.0 for slots in self._touch_slots for a in slots), (o[1], o[2], o[3], o[0]),
                     sd[self._grounded_slot] > 0.0)

    @property
    def _offset(self) -> bool:
        return any(self._com) or self._com_frame != (1.0, 0.0, 0.0, 0.0)

    def _com_state(self, pos, o, vel, w):
        return com_state(self._com, self._com_frame, pos, o, vel, w)

    def engine_code(self) -> EngineCode:
        """This world's reads and writes of a step, as lines a case program inlines."""
        n = len(self._qadr)
        qnames = ["_"] * self.model.nq
        r = self._root_q
        qnames[r:r + 7] = ["x", "y", "z", "ow", "ox", "oy", "oz"]
        for i, adr in enumerate(self._qadr):
            qnames[adr] = f"q{i}"
        vnames = ["_"] * self.model.nv
        r = self._root_v
        vnames[r:r + 6] = ["vx", "vy", "vz", "wx", "wy", "wz"]
        for i, adr in enumerate(self._dadr):
            vnames[adr] = f"dq{i}"
        read = [f"{', '.join(qnames)}, = _qpos.tolist()", f"{', '.join(vnames)}, = _qvel.tolist()",
                "_sd = _sensors.tolist()", "up_z = 1.0 - 2.0 * (ox * ox + oy * oy)",
                f"force = -_sd[{self._force_slot}]",
                f"fall = {' or '.join(f'_sd[{a}] > 0.0' for a in self._fall_slots) or 'False'}",
                f"touch = {' or '.join(f'_sd[{a}] > 0.0' for slots in self._touch_slots for a in slots) or 'False'}",
                f"grounded = _sd[{self._grounded_slot}] > 0.0"]
        if self._offset:  # one call a step, for a character whose base frame is not its inertial frame
            read.append("(x, y, z), (vx, vy, vz), up_z = _com_state((x, y, z), (ow, ox, oy, oz), (vx, vy, vz), "
                        "(wx, wy, wz))")
        taus = ", ".join(f"tau{i}" for i in range(n))
        if self._dadr == list(range(self._dadr[0], self._dadr[0] + n)):
            apply = [f"_qfrc[{self._dadr[0]}:{self._dadr[0] + n}] = ({taus},)"]
        else:
            apply = [f"_qfrc[{adr}] = tau{i}" for i, adr in enumerate(self._dadr)]
        apply.append("_step(_m, _d)")
        names = {"_qpos": self.data.qpos, "_qvel": self.data.qvel, "_sensors": self.data.sensordata,
                 "_qfrc": self.data.qfrc_applied, "_step": _step, "_m": self.model, "_d": self.data,
                 "_com_state": functools.partial(com_state, self._com, self._com_frame)}  # not self: see _PARTS
        return EngineCode(tuple(read), tuple(apply), names)

    def step(self, torques: Sequence[float]) -> None:
        for adr, tau in zip(self._dadr, torques, strict=True):
            self.data.qfrc_applied[adr] = float(tau)
        _step(self.model, self.data)

    def ground(self) -> float:
        """Height of the character's lowest point above the floor, m (at most :data:`GROUND_RANGE`;
        negative while it presses into it)."""
        m, d = self.model, self.data
        mujoco.mj_kinematics(m, d)  # geom poses of this state (a step leaves them one step behind)
        return min((mujoco.mj_geomDistance(m, d, g, self._floor_id, GROUND_RANGE, None) for g in self._geoms),
                   default=GROUND_RANGE)

    def link_poses(self):
        mujoco.mj_kinematics(self.model, self.data)
        pos, quat = self.data.xpos, self.data.xquat
        out = []
        for b in self._bodies:
            w, x, y, z = (float(v) for v in quat[b])
            out.append((tuple(float(v) for v in pos[b]), (x, y, z, w)))
        return out

    def close(self) -> None:
        self.data = None  # MuJoCo frees its buffers with the objects
        self.model = None


def com_state(com, frame, pos, o, vel, w):
    """The base's centre of mass, its velocity and the up axis of its inertial frame (as pybullet reports the
    base), from its link frame's position ``pos``, orientation ``o`` (wxyz), velocity ``vel`` (world) and
    angular velocity ``w`` (its own frame); ``com`` and ``frame`` are the inertial frame in the link's."""
    c = _rotate(o, com)
    spin = _rotate(o, _cross(w, com))
    inertial = _multiply(o, frame)
    up_z = 1.0 - 2.0 * (inertial[1] * inertial[1] + inertial[2] * inertial[2])
    return ([p + d for p, d in zip(pos, c, strict=True)], [u + d for u, d in zip(vel, spin, strict=True)], up_z)


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _rotate(q, v):
    """Vector ``v`` rotated by the unit quaternion ``q`` (w x y z)."""
    w, axis = q[0], q[1:]
    t = [2.0 * c for c in _cross(axis, v)]
    u = _cross(axis, t)
    return tuple(v[i] + w * t[i] + u[i] for i in range(3))


def _multiply(a, b):
    """The quaternion product a b (w x y z)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def _quaternion_rpy(roll: float, pitch: float, yaw: float) -> tuple[float, float, float, float]:
    """URDF's fixed-axis roll, pitch, yaw as a quaternion (w x y z)."""
    cr, sr, cp, sp = math.cos(roll / 2), math.sin(roll / 2), math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy)
