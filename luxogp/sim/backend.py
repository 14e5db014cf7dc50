"""The small interface every physics backend implements: reset, read, step, link poses, close.

A backend is plain Python: :func:`luxogp.sim.program.build_program` runs any world through
its ``read`` and ``step``, one call each per physics step.  A backend may also offer
``engine_code()`` (:class:`luxogp.sim.program.EngineCode`), its reads and writes as lines
the case program inlines; the pybullet backend does, and that is its fast path.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, NamedTuple, Protocol

if TYPE_CHECKING:
    from luxogp.character import Character
    from luxogp.config import SimConfig


class State(NamedTuple):
    """What the world reports after a step (SI units, world frame); a tuple, cheap to make."""

    q: Sequence[float]  # actuated joint angles, rad
    dq: Sequence[float]  # actuated joint velocities, rad/s
    base_pos: Sequence[float]  # base link centre, m
    base_vel: Sequence[float]  # base linear velocity, m/s
    base_up_z: float  # z component of the base's up axis (1 = upright)
    floor_force: float  # normal force of the floor on the base, N
    fall_contact: bool  # a fall link touches the floor


class World(Protocol):
    """One simulated world holding one character; reset to its start for every case."""

    character: Character
    dt: float

    def reset(self) -> None:
        """Return to the start state, independent of anything simulated before."""

    def read(self) -> State:
        """The current state."""

    def step(self, torques: Sequence[float]) -> None:
        """Apply joint torques (N m) for one time step and advance."""

    def link_poses(self) -> list[tuple[tuple[float, float, float], tuple[float, float, float, float]]]:
        """World position and xyzw quaternion of every link frame, in ``character.link_order()``."""

    def close(self) -> None:
        """Release the engine."""


def make_world(character: Character, sim: SimConfig) -> World:
    """Build the configured backend's world (imported lazily, so pybullet is loaded only when used)."""
    from luxogp.registry import backends

    return backends.get(sim.backend)(character, sim)
