"""Tasks: fitness cases, sensors, main goal, style terms and hits."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from luxogp.tasks.base import Episode, Task, TermSet
from luxogp.tasks.case import Case
from luxogp.tasks.cases import CaseSchedule, case_schedule, fitness_case_goals, poisson_disk_1d
from luxogp.tasks.hop import HopTask

if TYPE_CHECKING:
    from luxogp.character import Character
    from luxogp.config import FitnessConfig, TaskConfig

def held_out_cases(task: Task, values: Sequence, what: str = "--goals") -> list[Case]:
    r"""The cases a user gives (``--goals``, ``export.clips``, the API's goals) as the task's :class:`Case`\ s,
    each checked against what its cases are made of and against its own rules (``task.check_case``): a
    one-line error for the first it refuses, naming ``what`` gave it."""
    from luxogp.errors import LuxoError

    names = task.layout.params
    out = []
    for value in values:
        try:
            case = task.case(value)
        except ValueError:
            arity = 1 if isinstance(value, str) or not hasattr(value, "__len__") else len(value)
            form = "@".join(names)
            n = len(names)
            raise LuxoError(f"task '{task.name}' takes cases of {n} parameter{'s' if n > 1 else ''} ({form}); "
                            f"{what} gave {arity}" + (f": write each as {form}, e.g. " + "@".join(["LOW:HIGH:N"] * n)
                                                      if n > 1 else "")) from None
        try:
            if not case.finite:
                raise ValueError("a case's parameters must be finite numbers")
            task.check_case(case)
        except ValueError as exc:
            raise LuxoError(f"{what} {case.text}: {exc} (task '{task.name}')") from None
        out.append(case)
    return out


def make_task(character: Character, task: TaskConfig, fitness: FitnessConfig) -> Task:
    """The configured task (:data:`luxogp.registry.tasks`) for a character."""
    from luxogp.registry import tasks

    return tasks.get(task.name)(character, task, fitness)  # the registry checks it is a Task


__all__ = ["Case", "CaseSchedule", "Episode", "HopTask", "Task", "TermSet", "case_schedule",
           "held_out_cases", "fitness_case_goals", "make_task", "poisson_disk_1d"]
