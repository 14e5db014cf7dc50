"""The task contract: what luxogp asks of a task and of its episodes, every optional part with its default.

A **task** turns fitness cases into episodes and says how a case is judged; an **episode** is one
case being simulated.  A plugin task subclasses :class:`Task` and :class:`Episode` and overrides
what it needs: at least ``name``, ``layout``, ``terminals`` (set in ``__init__``), ``episode`` and,
on the episode, ``observe`` and ``result``.  Everything else has a default here, and nothing of
luxogp looks a task's parts up by name: what is not on this page is not part of the contract.

The simulation calls an episode either **plainly** -- ``observe(state, t)`` once a physics step,
then ``finish()`` and ``result(character)`` -- or, when the task offers its per-step work as
source lines (``step_code``, a :class:`luxogp.sim.program.StepCode` over the local names listed
in :mod:`luxogp.sim.program`), through the **fast path**: ``case_args()`` before the case and
``finish_case(failed, outputs)`` after it.  The fast path is an optional accelerator; the two give
the same bits for the built-in tasks (``tests/test_program.py``).

A fitness case is a :class:`luxogp.tasks.case.Case`: its parameters by the names ``layout.params``
gives (hop's one, the goal distance; limbo's goal and pole height), built at the boundary by
:meth:`Task.case` from what a user writes.

Style terms need not come with a task: a :class:`TermSet` (hop_flight's ``chatter`` and
``shuffle``, :mod:`luxogp.tasks.flight`) adds its terms to any task that ``hosts_terms`` --
``task.terms: [chatter, shuffle]`` in a config -- by appending its per-step lines to the task's
step code and its columns to every case's row.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from luxogp.tasks.case import Case
from luxogp.tasks.fitness import Layout

if TYPE_CHECKING:
    import pandas as pd
    from pydantic import BaseModel

    from luxogp.character import Character
    from luxogp.config import CasesConfig, FitnessConfig, TaskConfig
    from luxogp.sim.backend import State
    from luxogp.sim.program import StepCode

#: The case a task's simulation fingerprint runs unless it names its own (``Task.probe_case``).
PROBE_GOAL = 0.3


class Task:
    """A factory of episodes, one per fitness case, for a character and the run's task and fitness settings."""

    #: the name a config gives as ``task.name`` (the registry's name for it)
    name: ClassVar[str] = ""
    #: a case's row: its columns (the case's parameters first), style terms and their default weights
    layout: ClassVar[Layout]
    #: the task's own parameters (``task.params``), a pydantic model, or None for a task that takes none
    Params: ClassVar[type[BaseModel] | None] = None
    #: what ``luxogp list terms`` says of each of the layout's terms
    TERMS_HELP: ClassVar[Mapping[str, str]] = {}
    #: layout columns ``luxogp evaluate`` counts over the held-out cases (column -> what a case did), e.g. limbo's pole
    counts: ClassVar[Mapping[str, str]] = {}
    #: a replay with other ``task.params`` that ``luxogp evaluate`` also counts: ``{"params": {...}, "counts": {...}}``
    audit: ClassVar[Mapping[str, Mapping[str, Any]] | None] = None
    #: the case the simulation fingerprint runs (its parameters, in the layout's order)
    probe_case: ClassVar[float | tuple[float, ...]] = PROBE_GOAL
    #: a ``task.params`` that a task needing params can be tried with (the contract tests use it)
    example_params: ClassVar[Mapping[str, Any]] = {}
    #: the task's per-step work as source lines (the fast path), or None: episodes are then fed by ``observe``
    step_code: StepCode | None = None
    #: the rigid props its cases place in the world (limbo's pole), :class:`luxogp.character.Prop`
    props: tuple = ()
    #: its step code defines the names a :class:`TermSet`'s lines read (``TermSet.needs``), so ``task.terms``
    #: may add style terms to it
    hosts_terms: ClassVar[bool] = False

    def __init__(self, character: Character, task: TaskConfig, fitness: FitnessConfig) -> None:
        self.character = character
        self.task = task
        self.fitness = fitness
        #: the sensors the controller reads, in order (the GP terminal set besides the constants)
        self.terminals: tuple[str, ...] = ()
        #: the term sets ``task.terms`` adds, and the row's layout with their columns after the task's own
        self.term_sets: tuple[TermSet, ...] = tuple(cls(self, task.term_params) for cls in term_sets(task.terms))
        self.layout = type(self).layout_for(task)

    @classmethod
    def layout_for(cls, task: TaskConfig) -> Layout:
        """The row's layout for a task config: the task's own, and the columns of the terms it adds."""
        layout = cls.layout
        for added in term_sets(task.terms):
            clash = sorted(set(added.columns) & set(layout.columns))
            if clash:
                raise ValueError(f"task '{task.name}' has the column(s) {', '.join(clash)} already")
            layout = Layout(columns=(*layout.columns, *added.columns), terms={**layout.terms, **added.terms},
                            lexicase=(*layout.lexicase, *added.lexicase), params=layout.params,
                            fall=layout.fall, unmoved=layout.unmoved)
        return layout

    def case_code(self) -> StepCode | None:
        """The step code a case program runs: the task's own, then each added term set's lines."""
        code = self.step_code
        for added in self.term_sets:
            extra = added.step_code()
            code = dataclasses.replace(code, consts={**code.consts, **extra.consts}, init=(*code.init, *extra.init),
                                       step=(*code.step, *extra.step), outputs=(*code.outputs, *extra.outputs))
        return code

    @property
    def term_outputs(self) -> int:
        """How many of the case code's outputs are the added term sets' (the last ones)."""
        return sum(len(added.step_code().outputs) for added in self.term_sets)

    @classmethod
    def allotment(cls, task: TaskConfig, distance: float) -> float:
        """The allotment (s) of a case whose goal lies ``distance`` m from the start: ``task.duration`` unless
        the task grows it with the goal (hop's ``pace``); its episodes run this and ``task.rest_time``."""
        return task.duration

    def case(self, value: Any) -> Case:
        """A case of this task from what a user, a config or a table gives (``0.3``, ``(0.4, 0.27)``, a
        :class:`Case`): ValueError, one line, for the wrong number of parameters."""
        return Case.of(value, self.layout.params)

    def episode(self, case: Case) -> Episode:
        """A new episode for one fitness case."""
        raise NotImplementedError(f"task '{self.name}' must say how to make an episode (Task.episode)")

    def check_case(self, case: Case) -> None:
        """Refuse, with ValueError and a one-line reason, a held-out case this task's cases could not be."""

    def fitness_cases(self, cases: CasesConfig, seed: int, stream: str) -> list[tuple[float, ...]] | None:
        """The cases of ``stream`` ("training" or "validation") for a run's seed, or None: goal distances drawn
        as ``cases`` says (a task whose cases have several parameters draws them itself)."""
        return None

    @classmethod
    def case_name(cls, case: Case) -> str:
        """What a clip of ``case`` is called."""
        if len(case) > 1:
            return f"{cls.name}_" + "_".join(f"{v:.3f}" for v in case)
        return f"{cls.name}_{case.goal:.3f}m"

    @staticmethod
    def goal_point(character: Character, case: Case) -> tuple[float, float, float]:
        """Where the case's X lies on the floor: its first parameter ahead of the start, along its heading."""
        ahead = case.goal
        x0, y0, _ = character.start_position
        return (x0 + ahead * math.cos(character.start_yaw), y0 + ahead * math.sin(character.start_yaw), 0.0)

    def ghost_poses(self, case: Case, states: Sequence, dt: float) -> list[tuple]:
        """Poses to draw over a case's motion in the exports (key poses), each ``(t, label, q, root_pos,
        root_quat)``, from the states the export recorded; a task that draws some sets ``draws_ghosts``."""
        return []

    #: the exports record the states ``ghost_poses`` needs (a cost, so only for a task that draws ghosts)
    draws_ghosts: ClassVar[bool] = False

    @staticmethod
    def key_report(ctx, goals: Sequence[Case]) -> pd.DataFrame | None:
        """A table ``luxogp evaluate`` prints besides the cases (key poses' deviations), or None."""
        return None


class Episode:
    """One fitness case being simulated: what the controller senses, and the statistics of the motion.

    luxogp ends a case with :meth:`end_case` and reads its row with :meth:`row`, which hand the task's
    own part to :meth:`finish_case` and :meth:`result` and add the columns of ``task.terms``.
    """

    #: where on the floor the case's X lies, (x, y) in m (the gait figures measure travel towards it), or None
    goal_xy: tuple[float, float] | None = None

    def __init__(self, task: Task, case: Case) -> None:
        self.task = task
        self.case = task.case(case)
        #: s the case is simulated: by default the task config's allotment and rest window (a task whose
        #: allotment grows with the goal, hop with its ``pace``, sets its own); the one definition of a case's duration
        self.case_time: float = task.task.case_time
        self.failed = False
        #: the terminals' values after the last ``observe``, in ``task.terminals`` order
        self.sensors: tuple[float, ...] = ()
        self._term_outputs: tuple | None = None  # the added term sets' outputs, once the case has ended

    def prop_poses(self) -> dict[str, tuple[tuple[float, float, float], tuple[float, float, float, float]]]:
        """Where this case puts each of the task's props: name -> (position, quaternion xyzw)."""
        return {}

    def observe(self, state: State, t: float) -> bool:
        """Take one state (the plain path): update the statistics and ``sensors``; False once the case failed."""
        raise NotImplementedError(f"task '{self.task.name}': its episodes must observe states (Episode.observe)")

    def fail(self) -> None:
        """The simulation failed (blew up, ran out of time, or the controller gave a non-finite angle)."""
        self.failed = True

    def finish(self) -> None:
        """The case has ended (the plain path)."""

    def case_args(self) -> tuple:
        """The values of the task's ``step_code.args`` for this case (the fast path)."""
        return ()

    def finish_case(self, failed: bool, outputs: tuple) -> None:
        """Take the statistics the fast path ended with: ``failed`` and the values of ``step_code.outputs``."""
        raise NotImplementedError(f"task '{self.task.name}' has step code but its episodes cannot take its "
                                  f"outputs (Episode.finish_case)")

    def result(self, character: Character) -> np.ndarray:
        """The case's row, in the columns of the task's own ``layout``."""
        raise NotImplementedError(f"task '{self.task.name}': its episodes must give a result (Episode.result)")

    def end_case(self, failed: bool, outputs: tuple) -> None:
        """The fast path ended: the task's outputs to :meth:`finish_case`, the added term sets' kept for :meth:`row`."""
        n = len(outputs) - self.task.term_outputs
        self._term_outputs = outputs[n:]
        self.finish_case(failed, outputs[:n])

    def row(self, character: Character) -> np.ndarray:
        """The case's whole row (``task.layout``): :meth:`result`, then each added term set's columns."""
        row = np.asarray(self.result(character))
        if not self.task.term_sets:
            return row
        failed = bool(row[self.task.layout.index["failed"]])
        outputs, values = self._term_outputs, []
        for added in self.task.term_sets:
            n = len(added.step_code().outputs)
            mine, outputs = (None, outputs) if outputs is None else (outputs[:n], outputs[n:])
            values += added.values(self, mine, failed or mine is None)
        return np.concatenate([row, values])


class TermSet:
    """Style terms any task that ``hosts_terms`` can take (``task.terms``), with their per-step lines.

    Its lines read the host's step-code names listed in ``needs`` (the built-in tasks define ``x y z``,
    ``force``, ``fall``, ``grounded`` (any link on the floor), ``t``, the goal point ``gx gy`` and ``t_goal``,
    the first time the base came within the hit tolerance, or None) and must name their own locals apart (a
    prefix).
    """

    #: the columns it adds to every row, the style terms among them with their default weights, and those
    #: lexicase treats as cases of their own
    columns: ClassVar[tuple[str, ...]]
    terms: ClassVar[Mapping[str, float]]
    lexicase: ClassVar[tuple[str, ...]] = ()
    #: its own parameters (``task.term_params``), a pydantic model, or None
    Params: ClassVar[type[BaseModel] | None] = None
    #: what ``luxogp list terms`` says of each of its terms
    TERMS_HELP: ClassVar[Mapping[str, str]] = {}
    #: the host's step-code names its lines read
    needs: ClassVar[tuple[str, ...]] = ()

    def __init__(self, task: Task, params: Mapping[str, Any]) -> None:
        self.task = task
        self.params = dict(params)

    def step_code(self) -> StepCode:
        """Its lines (``consts``, ``init``, ``step`` and ``outputs``; no ``args`` or ``sensors``)."""
        raise NotImplementedError

    def values(self, episode: Episode, outputs: tuple | None, failed: bool) -> list[float]:
        """Its columns' values for a case, from its outputs (None, and ``failed``, for a case that failed)."""
        raise NotImplementedError


def term_sets(names: Sequence[str]) -> list[type[TermSet]]:
    """The term sets that give the terms ``names`` (``luxogp.registry.terms``), each once, in order."""
    from luxogp.registry import terms

    out: list[type[TermSet]] = []
    for name in names:
        cls = terms.get(name)
        if cls not in out:
            out.append(cls)
    return out


__all__ = ["PROBE_GOAL", "Case", "Episode", "Task", "TermSet", "term_sets"]
