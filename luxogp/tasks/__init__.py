"""Tasks: fitness cases, sensors, main goal, style terms and hits."""

from __future__ import annotations

from typing import TYPE_CHECKING

from luxogp.tasks.cases import CaseSchedule, case_schedule, fitness_case_goals, poisson_disk_1d
from luxogp.tasks.hop import HopTask

if TYPE_CHECKING:
    from luxogp.character import Character
    from luxogp.config import FitnessConfig, TaskConfig

def make_task(character: Character, task: TaskConfig, fitness: FitnessConfig) -> HopTask:
    """The configured task (:data:`luxogp.registry.tasks`) for a character."""
    from luxogp.registry import tasks

    return tasks.get(task.name)(character, task, fitness)


__all__ = ["CaseSchedule", "HopTask", "case_schedule", "fitness_case_goals", "make_task", "poisson_disk_1d"]
