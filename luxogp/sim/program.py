"""Case programs: a whole fitness case fused into one generated Python function.

Every physics step a case reads the world, updates the task's statistics,
computes the sensors, evaluates the controller, turns its desired angles into
torques and steps.  Written as calls between separate objects, the Python
between the engine calls costs a third of the engine's own time.  So each part
hands over its per-step work as source lines over agreed local names, and
:func:`case_source` joins them into one loop of local-variable code:

* the backend (:class:`EngineCode`) reads the world into ``q0.. dq0..`` (joint
  angles and velocities, rad), ``x y z`` (base centre, m), ``vx vy vz`` (its
  velocity, m/s), ``ox oy oz ow`` (its orientation quaternion), ``up_z``, ``force``
  (floor on the base, N), ``fall`` and ``touch`` (a prop's touch link touches it),
  ``grounded`` (any link on the floor), and applies the torques ``tau0..``;
* the task (:class:`StepCode`) updates its statistics from those and ``t`` (s),
  and gives each sensor as an expression;
* the controller (:class:`ControllerCode`) maps the sensors it reads to the
  desired angles ``d0..`` (degrees from neutral);
* the character's springs (:func:`spring_case_lines`) map those to ``tau0..``.

The same :class:`StepCode` also builds a generator that takes states one at a
time (:func:`kernel_source`), for tests and for callers outside the loop.  All
source is generated from validated numbers and our own names, never from user
text.

:func:`build_program` assembles a case program outside any backend.  A backend
or task written as plain Python needs no source lines: a backend with only
``reset/read/step`` is called through :func:`plain_engine_code`, a task whose
episodes have a per-step ``observe(state, t)`` and an end-of-case ``result``
through :func:`plain_step_code`, one call per step each.  The built-ins keep
their hand-written fast path (``engine_code()``, ``step_code``).
"""

from __future__ import annotations

import dataclasses
import math
import time
import weakref
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from luxogp.core.exact import sin
from luxogp.sim.backend import EVERY_STEP, Actuator, EngineCode, State, grounded
from luxogp.sim.spring import spring_lines

#: How often (in steps) a case looks at the clock when it has a deadline.
CLOCK_EVERY = 64

#: The clock of deadlines: CPU time of this process.  A run that is suspended
#: (Ctrl-Z, ``kill -STOP``, a paused VM) or shares its cores spends none of it,
#: so neither makes a controller run out of time.
clock = time.process_time


class OutOfTime(Exception):
    """A case ran past its deadline."""


@dataclass(frozen=True)
class StepCode:
    """A task's per-step work as source lines (see the module docstring for the names).

    ``step`` lines may end the case as failed with ``failed = True`` and ``break``.
    ``outputs`` are expressions evaluated once the case has ended; ``args`` are
    the per-case parameters (say the goal point) and ``consts`` the task's
    constants, both visible to every line.
    """

    args: tuple[str, ...]
    consts: Mapping[str, Any]
    init: tuple[str, ...]
    step: tuple[str, ...]
    sensors: Mapping[str, str]  # terminal -> expression
    outputs: tuple[str, ...]


@dataclass(frozen=True)
class ControllerCode:
    """A controller as straight-line source: reads ``args[terminal]``, sets ``outputs``."""

    lines: tuple[str, ...]
    outputs: tuple[str, ...]
    args: Mapping[str, str]  # terminal -> local name, for the terminals the lines read
    names: Mapping[str, Any] = field(default_factory=dict)


def callable_code(fn: Callable[..., Sequence[float]], terminals: Sequence[str], n_joints: int) -> ControllerCode:
    """Any Python callable ``fn(*sensors) -> desired angles`` as a controller (for tests and scripts)."""
    args = {name: f"s{i}" for i, name in enumerate(terminals)}
    outs = tuple(f"o{j}" for j in range(n_joints))
    return ControllerCode((f"{', '.join(outs)}, = _controller({', '.join(args.values())})",), outs, args,
                          {"_controller": fn})


def _indent(lines: Sequence[str], depth: int) -> list[str]:
    return ["    " * depth + line for line in lines]


def case_source(engine: EngineCode, task: StepCode, controller: ControllerCode, spring: Sequence[str],
                hooked: bool, actuator: Actuator = EVERY_STEP) -> str:
    """Source of ``case(<task args>, steps, dt, deadline, on_step) -> (failed, outputs)``.

    ``on_step(k)`` is called after the state of step k has been read (k = 0 is
    the start state) only in the ``hooked`` variant; a case still running at the
    ``deadline`` (:data:`clock` seconds) raises :class:`OutOfTime`.  The ``actuator``
    holds and filters the desired angles on their way to the springs.
    """
    missing = set(controller.args) - set(task.sensors)
    if missing:
        raise ValueError(f"the controller reads unknown terminals {sorted(missing)}")
    sensors = [f"{local} = {task.sensors[name]}" for name, local in controller.args.items()]
    n = len(controller.outputs)
    filtered = actuator.alpha != 1.0
    aim = "r" if filtered else "d"  # the controller's own angles; d: what the springs aim at
    control = [*sensors, *controller.lines, *(f"{aim}{j} = {out}" for j, out in enumerate(controller.outputs))]
    if actuator.period > 1:  # evaluated every period steps, held in between
        control = [f"if not k % {actuator.period}:", *_indent(control, 1)]
    if filtered:
        control += [f"d{j} = d{j} + {actuator.alpha!r} * (r{j} - d{j})" for j in range(n)]
    init = [*task.init, "failed = False", *((f"d{j} = 0.0" for j in range(n)) if filtered else ())]
    lines = [f"def case({', '.join((*task.args, 'steps', 'dt', 'deadline', 'on_step'))}):",
             *_indent(init, 1), "    for k in range(steps + 1):",
             "        t = k * dt", *_indent(engine.read, 2), *_indent(task.step, 2)]
    if hooked:
        lines.append("        on_step(k)")
    lines += ["        if k == steps:", "            break",
              f"        if not k % {CLOCK_EVERY} and _clock() > deadline:", "            raise _OutOfTime",
              *_indent(control, 2), *_indent(spring, 2), *_indent(engine.apply, 2),
              f"    return failed, ({', '.join(task.outputs)},)"]
    return "\n".join(lines) + "\n"


def kernel_source(task: StepCode, n_joints: int) -> str:
    """Source of a generator ``kernel(<task args>)`` fed one raw state per step.

    It is sent ``(t, q, dq, base_pos, base_vel, up_z, force, fall, touch, base_orientation, grounded)`` (grounded
    may be left out: the floor on the base or a fall link then stands for it) and yields
    every sensor in the order of ``task.sensors``; sending ``None`` ends the
    case, and the generator returns ``(failed, outputs)`` as :func:`case_source` does.
    """
    qs = ", ".join(f"q{j}" for j in range(n_joints))
    dqs = ", ".join(f"dq{j}" for j in range(n_joints))
    lines = [f"def kernel({', '.join(task.args)}):", *_indent(task.init, 1), "    failed = False",
             "    raw = yield", "    while raw is not None:",
             f"        t, ({qs},), ({dqs},), (x, y, z), (vx, vy, vz), up_z, force, fall, touch, (ox, oy, oz, ow), "
             "*_said = raw",  # grounded last, or not said (a caller written before it): the base or a fall link down
             "        grounded = _said[0] if _said else (force > 0.0 or fall)",
             *_indent(task.step, 2), f"        raw = yield ({', '.join(task.sensors.values())},)",
             f"    return failed, ({', '.join(task.outputs)},)"]
    return "\n".join(lines) + "\n"


_BUILTINS = {"abs": abs, "range": range, "min": min, "max": max}


def compile_function(source: str, name: str, *namespaces: Mapping[str, Any], filename: str = "<luxogp case>"):
    namespace: dict[str, Any] = {"__builtins__": _BUILTINS, "inf": math.inf, "nan": math.nan,
                                 "_clock": clock, "_OutOfTime": OutOfTime, "_sin": sin}
    for names in namespaces:
        namespace.update(names)
    exec(compile(source, filename, "exec"), namespace)  # noqa: S102 - generated from our own parts
    return namespace[name]


def spring_case_lines(character) -> tuple[str, ...]:
    """The character's springs as case-program lines: a non-finite desired angle fails the case."""
    return tuple(spring_lines(character, fail=("failed = True", "break")))


class CaseProgram:
    """One controller fused with a world and a task; runs any of the task's fitness cases.

    ``plain``: the task's step code is :func:`plain_step_code`, so the case's argument is
    the episode itself and the episode is told how the case ended by :func:`run_case`.
    """

    def __init__(self, engine: EngineCode, task: StepCode, controller: ControllerCode, spring: Sequence[str],
                 plain: bool = False, actuator: Actuator = EVERY_STEP) -> None:
        self._parts = (engine, task, controller, spring)
        self._names = (engine.names, task.consts, controller.names)
        self._fns: dict[bool, Callable] = {}
        self.plain = plain
        self.actuator = actuator

    def source(self, hooked: bool = False) -> str:
        return case_source(*self._parts, hooked, self.actuator)

    def function(self, hooked: bool) -> Callable:
        if hooked not in self._fns:
            self._fns[hooked] = compile_function(self.source(hooked), "case", *self._names)
        return self._fns[hooked]

    def __call__(self, case_args: Sequence[Any], steps: int, dt: float, deadline: float = math.inf,
                 on_step: Callable[[int], None] | None = None):
        return self.function(on_step is not None)(*case_args, steps, dt, deadline, on_step)


# --------------------------------------------------------------------------- assembly, and the plain-Python path


def plain_engine_code(world) -> EngineCode:
    """A backend's ``read()`` and ``step(torques)`` as case-program lines: one call each per step."""
    n = world.character.n_joints
    qs, dqs = ", ".join(f"q{i}" for i in range(n)), ", ".join(f"dq{i}" for i in range(n))
    read = ("_s = _read()", f"({qs},) = _s.q", f"({dqs},) = _s.dq", "(x, y, z) = _s.base_pos",
            "(vx, vy, vz) = _s.base_vel", "(ox, oy, oz, ow) = _s.base_orientation", "up_z = _s.base_up_z",
            "force = _s.floor_force", "fall = _s.fall_contact", "touch = _s.touch", "grounded = _grounded(_s)")
    apply = (f"_apply(({', '.join(f'tau{i}' for i in range(n))},))",)
    return EngineCode(read, apply, {"_read": world.read, "_apply": world.step, "_grounded": grounded})


def plain_step_code(task) -> StepCode:
    """A task written as plain Python, as case-program lines: its episode's ``observe`` once per step.

    The case's argument is the episode (``task.episode(goal)``): ``observe(state, t)`` takes the
    step's :class:`~luxogp.sim.backend.State` and returns False when the case has failed; its
    ``sensors`` are then the task's terminals, in order.  :func:`run_case` ends the case with
    ``fail()`` (if it failed) and ``finish()``; the row is the episode's ``result(character)``.
    """
    n = task.character.n_joints
    qs, dqs = ", ".join(f"q{i}" for i in range(n)), ", ".join(f"dq{i}" for i in range(n))
    step = (f"if not _observe(_State(({qs},), ({dqs},), (x, y, z), (vx, vy, vz), up_z, force, fall, touch, "
            f"(ox, oy, oz, ow), grounded), t):",
            "    failed = True", "    break", "_sv = _ep.sensors")
    return StepCode(args=("_ep",), consts={"_State": State}, init=("_observe = _ep.observe",), step=step,
                    sensors={name: f"_sv[{i}]" for i, name in enumerate(task.terminals)}, outputs=("None",))


def build_program(world, controller: ControllerCode, task, plain: bool = False,
                  torque_probe: Callable[[tuple[float, ...]], Any] | None = None) -> CaseProgram:
    """The controller fused with the world's engine calls, the task's step code and the character's springs.

    Each side uses its fast path when it has one (a backend's ``engine_code()``, a task's
    ``step_code``) unless ``plain`` asks for the plain-Python adapters (to test them, or to
    measure what they cost).  The world's ``actuator`` (:func:`luxogp.sim.make_world` sets it from
    the sim config) holds and filters the desired angles.  ``torque_probe`` is handed the springs'
    torques every step (the gait figures' work), which changes nothing of the motion.
    """
    fast_engine, spring = _world_parts(world)
    engine = fast_engine if fast_engine is not None and not plain else plain_engine_code(world)
    fast_task = None if plain else task.case_code()
    steps = fast_task if fast_task is not None else plain_step_code(task)
    if torque_probe is not None:
        n = world.character.n_joints
        spring = (*spring, f"_torque_probe(({', '.join(f'tau{i}' for i in range(n))},))")
        controller = dataclasses.replace(controller, names={**controller.names, "_torque_probe": torque_probe})
    return CaseProgram(engine, steps, controller, spring, plain=fast_task is None,
                       actuator=world.actuator)


#: per world, made once (a program is built per controller): its fast engine lines, if it has them, and its
#: character's springs.  Neither refers back to the world, so an entry goes when its world does.
_PARTS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _world_parts(world) -> tuple[EngineCode | None, tuple[str, ...]]:
    if world not in _PARTS:
        _PARTS[world] = (world.engine_code(), spring_case_lines(world.character))
    return _PARTS[world]


def run_case(world, program: CaseProgram, episode, duration: float, on_step=None, deadline: float = math.inf) -> None:
    """Reset the world, place the case's props, run the case program for ``duration``, hand the statistics
    to the episode.

    ``on_step(k, world)`` is called after each read (k = 0 is the start state).
    """
    world.reset()
    for name, (position, quaternion) in episode.prop_poses().items():  # where this case puts the task's props
        world.place(name, position, quaternion)
    hook = None if on_step is None else (lambda k: on_step(k, world))
    steps = round(duration / world.dt)
    if program.plain:
        failed, _ = program((episode,), steps, world.dt, deadline, hook)
        if failed:
            episode.fail()
        episode.finish()
    else:
        failed, outputs = program(episode.case_args(), steps, world.dt, deadline, hook)
        episode.end_case(failed, outputs)
