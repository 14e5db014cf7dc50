"""pybullet backend: one DIRECT client per world, loaded once, restored per case.

Every case starts from the same state, whatever ran before it in the world.  pybullet's
``restoreState`` alone does not promise that for a link made of several collision shapes
(bullet3 #4387): the saved contacts of its parts are put back in an order that depends on
the world's history.  Such a character (or one with a mesh, which may be a compound of
hulls) is reset the complete way: its contacts dropped, the state it was loaded in
restored (it holds none) and the settling run again, step for step as in a fresh world.
A character of one primitive shape a link keeps the cheap way, restoring the settled state,
which gives the same bits (``tests/test_contracts.py`` runs cases alone, in order and
reversed on every character; ``tools/bench_reset.py`` measures the cost of each way).
"""

from __future__ import annotations

import contextlib
from collections.abc import Sequence

from luxogp.character import Character
from luxogp.config import SimConfig
from luxogp.sim.backend import GROUND_RANGE, EngineCode, Prop, State, World
from luxogp.sim.bullet import pb, quiet
from luxogp.sim.spring import make_spring

_joint_states = pb.getJointStates
_base_pose = pb.getBasePositionAndOrientation
_base_velocity = pb.getBaseVelocity
_contacts = pb.getContactPoints
_closest = pb.getClosestPoints
_set_torques = pb.setJointMotorControlArray
_step = pb.stepSimulation
_TORQUE = pb.TORQUE_CONTROL


_PARKED = 1.0e3  # m: a height no contact reaches
_NO_FILE = b"unknown_file"  # the file name pybullet reports for a mesh it made itself (a cylinder's hull)


def needs_complete_reset(body: int, cid: int) -> bool:
    """Whether ``restoreState`` may not give a case its start state back: a link of several collision
    shapes, or of a mesh file (which may hold several parts, each a convex hull of its own).  A cylinder,
    which pybullet turns into one hull (a mesh of no file), is a single shape."""
    for link in range(-1, pb.getNumJoints(body, physicsClientId=cid)):
        shapes = pb.getCollisionShapeData(body, link, physicsClientId=cid)
        if len(shapes) > 1 or any(s[2] == pb.GEOM_MESH and s[4] != _NO_FILE for s in shapes):
            return True
    return False


class PyBulletWorld(World):
    """A floor, one character and a task's props in a DIRECT-mode pybullet client."""

    takes_props = True
    measures_ground = True

    def __init__(self, character: Character, sim: SimConfig, props: Sequence[Prop] = ()) -> None:
        super().__init__(character, sim, props)
        self.cid = pb.connect(pb.DIRECT)
        self._closed = False
        try:
            self._build()
        except Exception:
            self.close()
            raise

    # ------------------------------------------------------------------ set-up

    def _build(self) -> None:
        cid, ch, sim = self.cid, self.character, self._sim
        pb.resetSimulation(physicsClientId=cid)
        pb.setPhysicsEngineParameter(
            fixedTimeStep=sim.dt, numSolverIterations=sim.solver_iterations, numSubSteps=0,
            deterministicOverlappingPairs=1, physicsClientId=cid,
        )
        pb.setGravity(0, 0, -sim.gravity, physicsClientId=cid)
        plane = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=cid)
        self.floor = pb.createMultiBody(0, plane, physicsClientId=cid)
        pb.changeDynamics(self.floor, -1, lateralFriction=sim.floor_friction, physicsClientId=cid)

        flags = pb.URDF_USE_INERTIA_FROM_FILE
        if sim.self_collision:
            flags |= pb.URDF_USE_SELF_COLLISION | pb.URDF_USE_SELF_COLLISION_EXCLUDE_PARENT
        orn = pb.getQuaternionFromEuler((0, 0, ch.start_yaw))
        # its "No inertial data" warning for each massless frame is answered below (no mass, not 1 kg)
        frames = any(link.mass == 0 for name, link in ch.links.items() if name != ch.root)
        with quiet() if frames else contextlib.nullcontext():
            self.body = pb.loadURDF(str(ch.urdf), ch.start_position, orn, useFixedBase=False,
                                    flags=flags, physicsClientId=cid)
        if self.body < 0:
            raise RuntimeError(f"pybullet could not load {ch.urdf}")

        names = {}
        link_index = {ch.root: -1}
        for i in range(pb.getNumJoints(self.body, physicsClientId=cid)):
            info = pb.getJointInfo(self.body, i, physicsClientId=cid)
            names[info[1].decode()] = i
            link_index[info[12].decode()] = i
        self.joint_ids = [names[n] for n in ch.actuated]
        self._link_ids = [link_index[n] for n in ch.link_order()]
        self._fall_ids = frozenset(link_index[n] for n in ch.fall_links)
        self._props: dict[str, int] = {}
        self._touch: list[tuple[int, frozenset[int]]] = []  # (prop body, the link ids whose contact counts)
        for prop in self.props:
            body = self._prop_body(prop)
            self._props[prop.name] = body
            if prop.touch_links:
                missing = [n for n in prop.touch_links if n not in link_index]
                if missing:
                    raise ValueError(f"{ch.name} has no link {', '.join(missing)} (touch_links of {prop.name})")
                self._touch.append((body, frozenset(link_index[n] for n in prop.touch_links)))

        for name, link in link_index.items():  # pybullet gives a link without <inertial> 1 kg; the URDF none
            if link >= 0 and ch.links[name].mass == 0:
                pb.changeDynamics(self.body, link, mass=0.0, physicsClientId=cid)
        for link in [-1, *range(pb.getNumJoints(self.body, physicsClientId=cid))]:
            pb.changeDynamics(self.body, link, linearDamping=0.0, angularDamping=0.0, jointDamping=0.0,
                              lateralFriction=sim.floor_friction,
                              activationState=pb.ACTIVATION_STATE_DISABLE_SLEEPING, physicsClientId=cid)
        # The default velocity motors would fight the PD springs: switch them off, and those of the joints the
        # sidecar does not actuate, which swing freely as MuJoCo's do (the motor would hold them like a brake).
        motors = self.joint_ids + [names[n] for n in ch.passive]
        pb.setJointMotorControlArray(self.body, motors, pb.VELOCITY_CONTROL, forces=[0.0] * len(motors),
                                     physicsClientId=cid)
        for jid, q in zip(self.joint_ids, ch.neutral, strict=True):
            pb.resetJointState(self.body, jid, float(q), 0.0, physicsClientId=cid)
        # Saved before any step, so it holds no contacts: the complete reset starts from it.
        self._loaded = pb.saveState(physicsClientId=cid)
        self._settle_steps = round(sim.settle_time / sim.dt)
        self.complete_reset = needs_complete_reset(self.body, cid)
        info = pb.getDynamicsInfo(self.body, -1, physicsClientId=cid)
        identity = info[3] == (0.0, 0.0, 0.0) and info[4] == (0.0, 0.0, 0.0, 1.0)
        self._base_inertial = None if identity else pb.invertTransform(info[3], info[4])
        self._settle(self._settle_steps)
        # Saved after at least one step, so the state carries its contact manifolds:
        # restoring it then replaces whatever contacts the previous case left behind
        # (a state saved before the first step lets them leak into the next case).
        self._start = pb.saveState(physicsClientId=cid)

    def _prop_body(self, prop: Prop) -> int:
        """A static body for a prop, parked out of reach until a case places it."""
        cid = self.cid
        if prop.shape == "box":
            half = [v / 2 for v in prop.size]
            col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=cid)
        elif prop.shape == "cylinder":
            col = pb.createCollisionShape(pb.GEOM_CYLINDER, radius=prop.size[0], height=prop.size[1],
                                          physicsClientId=cid)
        else:
            raise ValueError(f"prop {prop.name}: unknown shape {prop.shape!r} (box or cylinder)")
        body = pb.createMultiBody(0, col, basePosition=(0.0, 0.0, -10.0), physicsClientId=cid)
        pb.changeDynamics(body, -1, lateralFriction=self._sim.floor_friction, physicsClientId=cid)
        return body

    def place(self, name: str, position: Sequence[float], quaternion: Sequence[float]) -> None:
        """Put prop ``name`` at a pose (xyzw), for the case about to run."""
        pb.resetBasePositionAndOrientation(self._props[name], list(position), list(quaternion),
                                           physicsClientId=self.cid)

    def _settle(self, steps: int) -> None:
        """Let the character come to rest on the floor, its springs holding the neutral pose."""
        spring, neutral = make_spring(self.character), (0.0,) * self.character.n_joints
        for _ in range(max(1, steps)):
            state = pb.getJointStates(self.body, self.joint_ids, physicsClientId=self.cid)
            self.step(list(spring(neutral, [s[0] for s in state], [s[1] for s in state])))

    # ------------------------------------------------------------------ per case

    def reset(self) -> None:
        cid = self.cid
        if not self.complete_reset:
            pb.restoreState(self._start, physicsClientId=cid)
            return
        # Lifted out of reach, the character's contact points break on the next collision pass,
        # so none of them survives into the restored state (which holds none of its own).
        pb.resetBasePositionAndOrientation(self.body, (0.0, 0.0, _PARKED), (0.0, 0.0, 0.0, 1.0), physicsClientId=cid)
        pb.performCollisionDetection(physicsClientId=cid)
        pb.restoreState(self._loaded, physicsClientId=cid)
        self._settle(self._settle_steps)

    def read(self) -> State:
        # The same queries as engine_code's read lines; this one is for callers outside a
        # case program: recorders, tests.
        cid, body = self.cid, self.body
        q, dq, _, _ = zip(*_joint_states(body, self.joint_ids, cid))
        pos, orientation = _base_pose(body, cid)
        x, y = orientation[0], orientation[1]
        force, fall, grounded = 0.0, False, False
        for contact in _contacts(body, self.floor, -2, -2, cid):  # -2: any link
            grounded = True
            if contact[3] == -1:
                force += contact[9]
            elif contact[3] in self._fall_ids:
                fall = True
        touch = any(contact[3] in ids for prop, ids in self._touch for contact in _contacts(body, prop, -2, -1, cid))
        return State(q, dq, pos, _base_velocity(body, cid)[0], 1.0 - 2.0 * (x * x + y * y), force, fall, touch,
                     orientation, grounded)

    def engine_code(self) -> EngineCode:
        """This world's reads and writes of a step, as lines a case program inlines."""
        n = len(self.joint_ids)
        # Client 0 is the default: leaving the keyword out makes pybullet parse the call faster.
        client = "" if self.cid == 0 else ", physicsClientId=cid"
        read = (
            f"{', '.join(f'(q{i}, dq{i}, _, _)' for i in range(n))}, = _joint_states(body, ids, cid)",
            "(x, y, z), (ox, oy, oz, ow) = _base_pose(body, cid)",
            "up_z = 1.0 - 2.0 * (ox * ox + oy * oy)",
            "(vx, vy, vz), _ = _base_velocity(body, cid)",
            "force = 0.0",
            "fall = grounded = False",
            "for contact in _contacts(body, floor, -2, -2, cid):  # -2: any link",
            "    grounded = True",
            "    if contact[3] == -1:",
            "        force += contact[9]",
            "    elif contact[3] in fall_ids:",
            "        fall = True",
            "touch = False",
        )
        for k in range(len(self._touch)):  # each prop whose contact counts: one more query a step
            read += (f"for contact in _contacts(body, prop{k}, -2, -1, cid):",
                     f"    if contact[3] in touch_ids{k}:",
                     "        touch = True")
        apply = (f"_set_torques(body, ids, _TORQUE, forces=({', '.join(f'tau{i}' for i in range(n))},){client})",
                 "_step(cid)")
        names = {"_joint_states": _joint_states, "_base_pose": _base_pose, "_base_velocity": _base_velocity,
                 "_contacts": _contacts, "_set_torques": _set_torques, "_step": _step, "_TORQUE": _TORQUE,
                 "body": self.body, "ids": list(self.joint_ids), "cid": self.cid, "floor": self.floor,
                 "fall_ids": self._fall_ids}
        for k, (prop, ids) in enumerate(self._touch):
            names |= {f"prop{k}": prop, f"touch_ids{k}": ids}
        return EngineCode(read, apply, names)

    def step(self, torques: Sequence[float]) -> None:
        _set_torques(self.body, self.joint_ids, _TORQUE, forces=torques, physicsClientId=self.cid)
        _step(self.cid)

    def ground(self) -> float:
        """Height of the character's lowest point above the floor, m (at most :data:`GROUND_RANGE`;
        negative while it presses into it)."""
        points = _closest(self.body, self.floor, GROUND_RANGE, physicsClientId=self.cid)
        return min((p[8] for p in points), default=GROUND_RANGE)

    def link_poses(self):
        cid, body = self.cid, self.body
        base = pb.getBasePositionAndOrientation(body, physicsClientId=cid)
        if self._base_inertial is not None:  # report the link frame, not the centre of mass
            base = pb.multiplyTransforms(*base, *self._base_inertial)
        ids = [i for i in self._link_ids if i >= 0]
        states = pb.getLinkStates(body, ids, computeForwardKinematics=1, physicsClientId=cid) if ids else []
        by_id = {i: (s[4], s[5]) for i, s in zip(ids, states, strict=True)}
        return [base if i < 0 else by_id[i] for i in self._link_ids]

    def close(self) -> None:
        # Client ids are reused after a disconnect: disconnect only once, or a later
        # close (say from __del__) would cut off another world that got the same id.
        if not self._closed:
            self._closed = True
            pb.disconnect(self.cid)

    def __del__(self) -> None:  # pragma: no cover - best effort
        with contextlib.suppress(Exception):
            self.close()

