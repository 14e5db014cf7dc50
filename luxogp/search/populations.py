"""How a population is structured while it breeds: the strategies the GP loop (:mod:`luxogp.search.evolve`) uses.

* :class:`Islands` -- the population in ``gp.islands`` consecutive blocks that breed apart, ``gp.migrants``
  of each island's best copied to the next one in a ring every ``gp.migration_interval`` generations;
  one island is GP-97's single population.  After ``gp.cull_after`` the race is over and one island
  is left (:meth:`Islands.cull` decides which).
* :class:`Layers` -- an age-layered population (ALPS, Hornby 2006), ``gp.layers`` of equal size.

A strategy decides who breeds with whom; the loop's :meth:`~luxogp.search.evolve.Evolution.breed_deme`
makes the offspring of one group (selection, crossover, mutation, from the run's own stream), so the
same generation bred by the same strategy gives the same bits.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, Protocol

if TYPE_CHECKING:
    from luxogp.config import GPConfig

#: an individual of the loop (:class:`luxogp.search.evolve.Individual`): its ``fitness``, ``age`` and ``clone()``
Individual = Any


class Loop(Protocol):
    """What a population strategy asks of the GP loop (:class:`luxogp.search.evolve.Evolution` is one)."""

    cfg: GPConfig
    schedule: Any  # the run's luxogp.tasks.CaseSchedule
    island_best: list[float]  # gp.cull_by best_so_far: each island's best validation fitness during the race

    def breed_deme(self, population: list[Individual], size: int | None = None,
                   elite: list[Individual] | None = None) -> list[Individual]:
        """Offspring of one group: selection, crossover and mutation from the run's own stream."""

    def random_individuals(self, n: int) -> list[Individual]:
        """n new individuals by ramped half-and-half."""

    def score(self, individuals: Sequence[Individual], goals: tuple) -> tuple[list[float], int]:
        """Each one's fitness at phi = 1 on ``goals``, and the cases that cost."""


def islands(population: list, k: int) -> list[list]:
    """The population's k islands: consecutive blocks, the first ``len % k`` one larger."""
    size, extra = divmod(len(population), k)
    bounds = list(itertools.accumulate([0] + [size + (i < extra) for i in range(k)]))
    return [population[a:b] for a, b in itertools.pairwise(bounds)]


class Structure:
    """Who breeds with whom: a population strategy."""

    def __init__(self, cfg: GPConfig) -> None:
        self.cfg = cfg

    def breed(self, run: Loop, population: list[Individual], g: int) -> list[Individual]:
        """The next generation after generation ``g``, bred by ``run`` group by group."""
        raise NotImplementedError


class Islands(Structure):
    """Islands in a ring with migration; one island is a single population."""

    def demes(self, g: int) -> int:
        """How many islands breed apart after generation g (one once the race is over)."""
        culled = self.cfg.cull_after is not None and g >= self.cfg.cull_after
        return 1 if culled else self.cfg.islands

    def migrate(self, demes: list[list[Individual]], g: int) -> list[list[Individual]]:
        """Every ``migration_interval`` generations, island i's best replace island i+1's worst (a ring).

        The migrants are copies taken before any island changes, with the fitness of the
        generation just assessed, so they compete at once in the island they join.
        """
        cfg, k = self.cfg, len(demes)
        if k == 1 or cfg.migrants == 0 or (g + 1) % cfg.migration_interval:
            return demes
        emigrants = [[ind.clone() for ind in sorted(deme, key=lambda ind: ind.fitness.values[0])[: cfg.migrants]]
                     for deme in demes]
        moved = []
        for i, deme in enumerate(demes):
            worst = sorted(range(len(deme)), key=lambda j: deme[j].fitness.values[0])[len(deme) - cfg.migrants:]
            deme = list(deme)
            for j, migrant in zip(sorted(worst), emigrants[(i - 1) % k], strict=True):
                deme[j] = migrant
            moved.append(deme)
        return moved

    def breed(self, run: Loop, population: list[Individual], g: int) -> list[Individual]:
        demes = self.migrate(islands(population, self.demes(g)), g)
        return [child for deme in demes for child in run.breed_deme(deme)]

    def cull(self, run: Loop, population: list[Individual],
             final: list[float]) -> tuple[list[Individual], list[float], int]:
        """The end of the islands' race (after ``gp.cull_after``): the island whose best does best on the
        validation goals is left alone.

        With ``gp.cull_by`` champion, each island's best at phi = 1 on the training goals is scored on the
        validation goals (on the training goals when there are none); with best_so_far, the island with the
        best validation fitness of any generation of the race wins (the loop's ``choose_best`` kept each
        island's in ``run.island_best``).  Ties go to the lower island.  Returns the winner's members, their
        ``final`` fitness and the cases the scoring cost.
        """
        blocks = islands(list(range(len(population))), self.cfg.islands)
        if self.cfg.cull_by == "best_so_far":  # every generation of the race has scored the islands already
            winner = blocks[run.island_best.index(min(run.island_best))]
            run.island_best = []
            return [population[i] for i in winner], [final[i] for i in winner], 0
        champions = [min(block, key=final.__getitem__) for block in blocks]
        cost = 0
        if run.schedule.validation:
            scores, cost = run.score([population[i] for i in champions], run.schedule.validation)
        else:
            scores = [final[i] for i in champions]
        winner = blocks[scores.index(min(scores))]
        return [population[i] for i in winner], [final[i] for i in winner], cost


class Layers(Structure):
    """An age-layered population (ALPS, Hornby 2006).

    An individual's age is the generations since its oldest ancestor was made at random; layer i
    holds ages up to ``age_gap * (1, 2, 4, 9, 16, ...)[i]`` (the top one any age).
    """

    def age_limits(self) -> list[float]:
        """The age at which a member leaves each layer for the next: age_gap * (1, 2, 4, 9, 16, ...), the top none."""
        scheme = [1, 2, *(i * i for i in range(2, self.cfg.layers))]
        return [self.cfg.age_gap * f for f in scheme[: self.cfg.layers - 1]] + [math.inf]

    def breed(self, run: Loop, population: list[Individual], g: int) -> list[Individual]:
        """Top layer first, each layer's members as old as its limit or older move up to the next one, where
        the best of its members and the newcomers keep its places; then each layer is bred from itself and
        the layer below (its elites from itself), every offspring one generation older than its oldest
        parent.  Every ``age_gap`` generations the bottom layer's members all move up and it starts again
        from random individuals of age 0."""
        layers = [list(layer) for layer in islands(population, self.cfg.layers)]
        sizes = [len(layer) for layer in layers]
        limits = self.age_limits()
        refresh = (g + 1) % self.cfg.age_gap == 0
        for i in reversed(range(len(layers) - 1)):
            old = [ind.age >= limits[i] or (i == 0 and refresh) for ind in layers[i]]
            movers = [ind for ind, o in zip(layers[i], old, strict=True) if o]
            if movers:
                layers[i] = [ind for ind, o in zip(layers[i], old, strict=True) if not o]
                merged = sorted(layers[i + 1] + movers, key=lambda ind: ind.fitness.values[0])  # stable
                layers[i + 1] = merged[: sizes[i + 1]]
        children: list[Individual] = []
        for i, size in enumerate(sizes):
            pool = layers[i] + (layers[i - 1] if i > 0 else [])
            if (i == 0 and refresh) or not pool:
                children += run.random_individuals(size)
                continue
            offspring = run.breed_deme(pool, size, elite=layers[i])
            for child in offspring:
                child.age += 1
            children += offspring
        return children


def structure_for(cfg: GPConfig) -> Structure:
    """The strategy a gp config asks for: age layers, or islands (one island: a single population)."""
    return Layers(cfg) if cfg.layers > 1 else Islands(cfg)


__all__ = ["Islands", "Layers", "Structure", "islands", "structure_for"]
