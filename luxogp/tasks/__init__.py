"""Tasks: fitness cases, sensors, main goal, style terms and hits."""

from __future__ import annotations

from typing import TYPE_CHECKING

from luxogp.tasks.base import Case, Episode, Task, TermSet
from luxogp.tasks.cases import CaseSchedule, case_schedule, fitness_case_goals, poisson_disk_1d
from luxogp.tasks.hop import HopTask

if TYPE_CHECKING:
    from luxogp.character import Character
    from luxogp.config import FitnessConfig, TaskConfig

def case_text(case) -> str:
    """A case as ``--goals`` writes it: ``0.3`` or ``0.3@45``."""
    from luxogp.core.schema import shown

    return "@".join(shown(float(v)) for v in case) if isinstance(case, (tuple, list)) else shown(float(case))


def check_cases_by_rules(task: Task, cases, what: str = "case") -> None:
    """Each held-out case against the task's own rules (``task.check_case``): a one-line error for the first
    it refuses, naming ``what`` gave it (``--goals``, ``export.clips``)."""
    from luxogp.errors import LuxoError

    for case in cases:
        try:
            task.check_case(case)
        except ValueError as exc:
            raise LuxoError(f"{what} {case_text(case)}: {exc} (task '{task.name}')") from None


def make_task(character: Character, task: TaskConfig, fitness: FitnessConfig) -> Task:
    """The configured task (:data:`luxogp.registry.tasks`) for a character."""
    from luxogp.registry import tasks

    return tasks.get(task.name)(character, task, fitness)  # the registry checks it is a Task


__all__ = ["Case", "CaseSchedule", "Episode", "HopTask", "Task", "TermSet", "case_schedule", "case_text",
           "check_cases_by_rules", "fitness_case_goals", "make_task", "poisson_disk_1d"]
