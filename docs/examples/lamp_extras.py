"""A luxogp plugin in one file: a task with a style term of its own and a selection method with a parameter
(entry point ``lamp_extras = "lamp_extras:register"``; checked by luxogp.testing in tests/test_example_plugin.py)."""

import math

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from luxogp.tasks import Episode, Task
from luxogp.tasks.fitness import Layout


class Glide(Task):
    """Come to rest on the X with the base bobbing as little as it can: a style term of its own, ``bob``."""

    name = "glide"
    layout = Layout(columns=("goal", "final_distance", "hit", "main", "failed", "end_speed", "fall", "bob"),
                    terms={"fall": 1.0, "bob": 0.5})
    TERMS_HELP = {"bob": "the base's up-and-down travel over the case, in distance units"}

    def __init__(self, character, task, fitness):
        super().__init__(character, task, fitness)
        self.terminals = ("t", *(f"a{i}" for i in range(character.n_joints)), "px", "goal_dist")

    def episode(self, case):
        return GlideEpisode(self, case)


class GlideEpisode(Episode):
    def __init__(self, task, case):
        super().__init__(task, case)  # self.case: a Case, here of one parameter, the goal
        ch = task.character
        self.goal_xy = self.gx, self.gy = task.goal_point(ch, self.case)[:2]
        self.neutral, self.min_up = [float(q) for q in ch.neutral], math.cos(ch.max_tilt)
        self.hit = self.fell = False
        self.bob, self.z, self.pos, self.speed = 0.0, None, None, math.nan

    def observe(self, state, t):
        x, y, z = state.base_pos
        if not all(map(math.isfinite, (x, y, z))):
            return False  # the simulation blew up: the case fails
        dist = math.hypot(x - self.gx, y - self.gy)
        self.hit |= dist <= self.task.task.hit_tolerance and t <= self.task.task.duration
        self.fell |= state.fall_contact or state.base_up_z < self.min_up
        self.bob += 0.0 if self.z is None else abs(z - self.z)
        self.z, self.pos, self.speed = z, (x, y), math.hypot(*state.base_vel)
        angles = (math.degrees(q - n) for q, n in zip(state.q, self.neutral, strict=True))
        self.sensors = (t, *angles, 100.0 * (x - self.gx), 100.0 * dist)
        return True

    def result(self, character):
        unit, penalty = self.task.fitness.distance_unit, self.task.fitness.failure_penalty
        if self.failed or self.pos is None:
            return np.array([self.case.goal, math.nan, 0.0, penalty, 1.0, math.nan, 1.0, 1.0])
        final = math.hypot(self.pos[0] - self.gx, self.pos[1] - self.gy)
        return np.array([self.case.goal, final, float(self.hit), final / unit, 0.0, self.speed, float(self.fell),
                         self.bob / unit])


class TruncationParams(BaseModel):
    model_config = ConfigDict(extra="forbid")
    share: float = Field(0.5, gt=0.0, le=1.0)  # of the population, the best, that parents come from


def truncation(population, k, run):
    """Parents drawn uniformly from the best ``gp.selection_params.share`` of the population."""
    order = sorted(range(len(population)), key=lambda i: population[i].fitness.values[0])
    best = order[: max(1, round(run.cfg.selection_params["share"] * len(population)))]
    return [population[best[run.rng.randrange(len(best))]] for _ in range(k)]


truncation.Params = TruncationParams


def register():
    from luxogp import registry

    registry.tasks.register("glide", "lamp_extras:Glide", "come to rest on the X, bobbing as little as it can")
    registry.selections.register("truncation", "lamp_extras:truncation", "uniform from the best share")
