"""The ``interactive:`` section of a run config: the animator's rounds (``luxogp run --interactive``).

Every ``every`` generations the run shows a gallery of ``gallery`` candidates, good and unlike each other by
their motion figures, and waits up to ``timeout`` s for the animator's picks (favourites, rejects, keeps);
the picks steer what follows: favourites as parents and as a preference term, rejects out of the population.
A config without picks (no ``--interactive``, no journal) runs as if the section were not there.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from luxogp.core.schema import MAX_GOAL, Count, Probability, Quantity, Section

#: the motion figures a candidate is known by, when the config names none: the per-case columns the
#: ``motion`` term set adds (``task.terms: [apex, landings, airtime]``): how it moves, not how well it aims
#: (the fitness says that: a favourite that misses must not pull the others off the X)
FEATURES = ("apex", "landings", "airtime")
#: what a task without them is known by: how it ends (the figures then pull towards the favourites' ends)
FALLBACK_FEATURES = ("final_distance", "end_speed")
#: what favourites do: become parents of the next generation, and pull every candidate towards them
MECHANISMS = ("parents", "preference")


class InteractiveConfig(Section):
    every: Count(1, 10_000, "generations") = 5  # a round after every this many generations (never after the last)
    gallery: Count(2, 12, "candidates") = 6
    # the gallery is chosen among the pool best individuals that move apart (other figures): the best, then each
    # time the one least like those chosen (its motion figures), so that it is a handful of good and different ones
    pool: Count(2, 1000, "individuals") = 30
    # s the run waits for the picks; null: until they come
    timeout: Quantity(1.0, 86_400.0, "s") | None = 600.0
    # the goals (m) each candidate is shown on, the same for every one; null: the export's clips (its first 3
    # fitness cases if those are "cases")
    goals: Annotated[list[Quantity(0.0, MAX_GOAL, "m")], Field(min_length=1, max_length=6)] | None = None
    # the per-case columns a candidate's motion is described by (null: apex, landings and airtime, which
    # task.terms adds; a task without them: final_distance and end_speed)
    features: Annotated[list[str], Field(min_length=1, max_length=20)] | None = None
    favourites_as: Annotated[list[Literal["parents", "preference"]], Field(max_length=2)] = \
        Field(default_factory=lambda: list(MECHANISMS))
    # the preference term: this many fitness units per unit of a candidate's distance to its nearest favourite
    # (the figures each scaled by their spread over the round's pool); at 1 it cost the scripted animator's runs
    # 2-3 cm of aim for no more height than 0.3 gave (docs/results.md, section 6)
    preference_weight: Quantity(0.0, 1e6) = 0.3
    # the share of the next generation bred from the round's favourites (copies and children with the others)
    parent_share: Probability = 0.2

    @model_validator(mode="after")
    def _distinct(self) -> InteractiveConfig:
        if len(set(self.favourites_as)) != len(self.favourites_as):
            raise ValueError("interactive.favourites_as: a mechanism is listed twice")
        if self.features is not None and len(set(self.features)) != len(self.features):
            raise ValueError("interactive.features: a figure is listed twice")
        if self.gallery > self.pool:
            raise ValueError(f"interactive.gallery ({self.gallery}) cannot be more than interactive.pool "
                             f"({self.pool}), the individuals it is chosen from")
        return self


__all__ = ["FALLBACK_FEATURES", "FEATURES", "MECHANISMS", "InteractiveConfig"]
