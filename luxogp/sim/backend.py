"""The small interface every physics backend implements: reset, read, step, link poses, close.

A task may put static props in the world (:class:`Prop`: the limbo pole); a backend that
takes ``props`` builds them once and moves them per case with ``place``, and reports in
``State.touch`` whether any of a prop's ``touch_links`` touches it.

A backend is plain Python, a subclass of :class:`World`: :func:`luxogp.sim.program.build_program`
runs any world through its ``read`` and ``step``, one call each per physics step.  A backend may
also offer ``engine_code()`` (:class:`luxogp.sim.program.EngineCode`), its reads and writes as
lines the case program inlines; both built-in backends do, and that is their fast path.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar, NamedTuple

from luxogp.errors import CharacterError

if TYPE_CHECKING:
    from luxogp.character import Character
    from luxogp.config import SimConfig


#: m: how far above the floor a backend's ``ground()`` looks for the character's lowest point
GROUND_RANGE = 1.0


def sim_for(character: Character, **settings: Any) -> SimConfig:
    """Simulation settings (the defaults, and ``settings``) at a step the character's springs stand: ``sim.dt``
    at most its sidecar's ``max_dt`` (a humanoid's light feet on stiff legs need a shorter step than 1/240 s)."""
    from luxogp.config import SimConfig

    sim = SimConfig(**settings)
    if character.max_dt is not None and sim.dt > character.max_dt:
        sim = sim.model_copy(update={"dt": character.max_dt})
    return sim


class State(NamedTuple):
    """What the world reports after a step (SI units, world frame); a tuple, cheap to make."""

    q: Sequence[float]  # actuated joint angles, rad
    dq: Sequence[float]  # actuated joint velocities, rad/s
    base_pos: Sequence[float]  # base link centre, m
    base_vel: Sequence[float]  # base linear velocity, m/s
    base_up_z: float  # z component of the base's up axis (1 = upright)
    floor_force: float  # normal force of the floor on the base, N
    fall_contact: bool  # a fall link touches the floor
    touch: bool = False  # a prop's touch link touches that prop
    #: the base's orientation, a quaternion (x, y, z, w), world frame; NaN from a backend that does not say
    base_orientation: Sequence[float] = (math.nan, math.nan, math.nan, math.nan)
    #: any link of the character touches the floor; None from a backend that does not say (then taken as the
    #: floor pushing on the base or a fall link touching it, :func:`grounded`)
    grounded: bool | None = None


def grounded(s: State) -> bool:
    """Whether the character touches the floor: the backend's word, or the base and fall contacts it gives."""
    return s.grounded if s.grounded is not None else bool(s.floor_force > 0.0 or s.fall_contact)


@dataclass(frozen=True)
class EngineCode:
    """A backend's per-step engine calls as source lines, and the names they use (its fast path; the names
    the lines must define are listed in :mod:`luxogp.sim.program`)."""

    read: tuple[str, ...]
    apply: tuple[str, ...]
    names: Mapping[str, Any]


class Prop(NamedTuple):
    """A static obstacle a task puts in the world, posed anew for every case.

    ``shape`` is "box" (``size``: full extents x, y, z) or "cylinder" (``size``: radius,
    length, along its local z).  Contact of any of ``touch_links`` (character links) with
    it sets ``State.touch``.
    """

    name: str
    shape: str
    size: tuple[float, ...]
    rgba: tuple[float, float, float, float] = (0.8, 0.55, 0.2, 1.0)
    touch_links: tuple[str, ...] = ()


@dataclass(frozen=True)
class Actuator:
    """How the controller's desired angles reach the springs (``sim.control_rate``, ``sim.target_smoothing``).

    ``period``: the trees are evaluated every ``period`` steps and their angles held in between
    (1: every step, GP-97's way); ``alpha``: each step the springs' target moves this share of the
    way to the desired angle, a first-order low-pass of time constant tau = dt (1 - alpha) / alpha
    starting from the neutral pose (1: no filter).
    """

    period: int = 1
    alpha: float = 1.0

    @classmethod
    def of(cls, sim) -> Actuator:
        rate, tau = sim.control_rate, sim.target_smoothing
        period = 1 if rate is None else max(1, round(1.0 / (rate * sim.dt)))
        return cls(period, 1.0 if not tau else sim.dt / (tau + sim.dt))


EVERY_STEP = Actuator()


class World:
    """One simulated world holding one character, reset to its start for every case: the backend contract.

    A backend subclasses it and implements ``__init__(character, sim_cfg)`` (and ``props=`` if it sets
    ``takes_props``), :meth:`reset`, :meth:`read`, :meth:`step`, :meth:`link_poses` and :meth:`close`;
    the rest are optional, with the defaults here.
    """

    #: the character it holds
    character: Character
    #: s, one physics step
    dt: float
    #: it builds a task's props (``__init__(..., props=...)``) and moves them with :meth:`place`
    takes_props: ClassVar[bool] = False
    #: it answers :meth:`ground` (the gait figures, :mod:`luxogp.analysis.gait`, are measured only then)
    measures_ground: ClassVar[bool] = False
    #: how the case programs built for it hold and filter the desired angles (:func:`make_world` sets it)
    actuator: Actuator = EVERY_STEP

    def __init__(self, character: Character, sim: SimConfig, props: Sequence[Prop] = ()) -> None:
        """What every world keeps: the character, the step, the sim settings and the props (a backend's own
        ``__init__`` calls this first, then builds its engine's world)."""
        if character.max_dt is not None and sim.dt > character.max_dt * (1 + 1e-9):
            raise CharacterError(f"its springs are unstable at sim.dt = {sim.dt:.6g} s: it needs sim.dt at most "
                                 f"1/{1 / character.max_dt:.4g} s (max_dt in its sidecar)",
                                 character.folder / "character.yaml")
        self.character = character
        self.dt = sim.dt
        self._sim = sim
        self.props = tuple(props)

    def reset(self) -> None:
        """Return to the start state, independent of anything simulated before."""
        raise NotImplementedError

    def read(self) -> State:
        """The current state."""
        raise NotImplementedError

    def step(self, torques: Sequence[float]) -> None:
        """Apply joint torques (N m) for one time step and advance."""
        raise NotImplementedError

    def link_poses(self) -> list[tuple[tuple[float, float, float], tuple[float, float, float, float]]]:
        """World position and xyzw quaternion of every link frame, in ``character.link_order()``."""
        raise NotImplementedError

    def close(self) -> None:
        """Release the engine."""

    def place(self, name: str, position: Sequence[float], quaternion: Sequence[float]) -> None:
        """Put prop ``name`` there (after a reset); a backend that ``takes_props`` implements it."""
        raise NotImplementedError(f"{type(self).__name__} holds no props")

    def ground(self) -> float:
        """How high the character's lowest point is above the floor, m (at most :data:`GROUND_RANGE`; negative
        while it presses into it); a backend that ``measures_ground`` implements it."""
        raise NotImplementedError(f"{type(self).__name__} cannot say where the floor is")

    def engine_code(self) -> EngineCode | None:
        """Its reads and writes as source lines the case program inlines (the fast path), or None: the program
        then calls :meth:`read` and :meth:`step`, one call each a step."""
        return None


def make_world(character: Character, sim: SimConfig, props: Sequence[Prop] = ()) -> World:
    """Build the configured backend's world (imported lazily, so pybullet is loaded only when used)."""
    from luxogp.errors import LuxoError
    from luxogp.registry import backends

    make = backends.get(sim.backend)
    if props and not make.takes_props:
        raise LuxoError(f"sim.backend: backend '{sim.backend}' cannot hold props "
                        f"({', '.join(p.name for p in props)}), which this task needs")
    world = make(character, sim, props=tuple(props)) if props else make(character, sim)
    world.actuator = Actuator.of(sim)  # how the case programs built for it hold and filter the desired angles
    return world
