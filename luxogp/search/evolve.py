"""The Koza-style GP loop (GP-97 §3.4, Table 1), with DEAP's tree operators.

Choices the paper leaves open, made here:

* An individual is a list of n trees, one per actuated joint.  Crossover picks
  one joint at random and swaps subtrees between the two parents' trees for
  that same joint (the other joints are copied), with Koza's 90 % bias towards
  internal crossover points.  An offspring deeper than ``gp.max_depth`` is
  replaced by its parent.
* Each generation is ``round(Pc * M)`` crossover offspring and the rest
  reproduction (copies), after ``gp.elitism`` best individuals (default 0).
* With ``gp.islands`` k > 1 the population is k consecutive blocks that breed
  apart (elitism, selection and crossover within a block), and every
  ``gp.migration_interval`` generations each block's ``gp.migrants`` best
  replace the next block's worst, in a ring: k starts in one run, with the
  best of them spreading.  The evaluation, the cache and the best of run stay
  those of the whole population.  With ``gp.cull_after`` c the islands race:
  after generation c each island's best is scored on the validation goals, and
  only the island of the best of them goes on (several full-size starts, the
  budget then spent on the one that found the most).  With ``gp.cull_by``
  best_so_far each island's ``validate_top`` best are validated in every
  generation of the race, and the island with the best of them over the race wins:
  one generation's champion on a few resampled goals is a noisy judge.
  Optional subtree mutation applies to each offspring with ``gp.mutation_rate``, then
  Gaussian constant mutation with ``gp.constant_mutation_rate``.
* With ``gp.layers`` L > 1 the population is an age-layered one (ALPS, Hornby 2006):
  L consecutive blocks holding ever older individuals, each bred from itself and the
  block below, and the bottom one started again at random every ``gp.age_gap``
  generations, so that new starts keep coming without having to beat the old ones.
* Fitness-proportionate selection uses Koza's adjusted fitness 1 / (1 + f).
* Best-of-run is judged on the fully phased fitness (phi = 1), the measure the
  run converges to, since the phased fitness of different generations is not
  comparable.
* Every random choice comes from the run's own ``random.Random(seed)``
  (:mod:`luxogp.gp.rng` points DEAP's operators at it); evaluation draws no
  random numbers, so results do not depend on the engine or worker count.
* The goals a generation is judged on come from a :class:`~luxogp.tasks.cases.CaseSchedule`:
  the same every generation (GP-97), or a subset of a pool drawn anew every few
  generations.  With validation goals the best of run is the individual with the
  best fully phased fitness on them, among each generation's ``validate_top``
  best on the training cases; the validation simulations count in ``simulations``.
* After the initial population and after every generation the loop hands an
  :class:`EvolutionState` to its ``checkpoint`` callback; :meth:`Evolution.run`
  can go on from such a state with the very same results (:mod:`luxogp.results.checkpoint`).
"""

from __future__ import annotations

import math
import random
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from deap import base, gp

from luxogp.config import FitnessConfig, GPConfig
from luxogp.core.exact import mean, median
from luxogp.errors import Interrupted
from luxogp.gp.rng import stream
from luxogp.gp.tree import Token, from_deap, to_deap
from luxogp.registry import selections
from luxogp.search.cache import CaseCache
from luxogp.search.populations import Islands, islands, structure_for
from luxogp.search.selection import mad_epsilons, select_proportionate
from luxogp.search.steer import Steering
from luxogp.search.tune import constants, tune_best, with_constants
from luxogp.tasks.case import Case
from luxogp.tasks.cases import CaseSchedule
from luxogp.tasks.fitness import (
    Layout,
    case_fitness,
    column_mean,
    fitness,
    hits,
    layout_of,
    phase,
    phase_at,
    style,
)


class Fitness(base.Fitness):
    """Minimised: lower is better."""

    weights = (-1.0,)


class Individual(list):
    """A list of PrimitiveTrees, one per actuated joint, plus its per-case raw terms.

    Its trees are edited only on a fresh :meth:`clone`, followed by :meth:`changed`;
    the key (the trees' text, which the evaluation cache and the diversity count
    look up several times a generation) is kept until then.
    """

    def __init__(self, trees: Sequence[gp.PrimitiveTree] = ()) -> None:
        super().__init__(trees)
        #: its fitness this generation (``fitness.values[0]``, lower is better: the phased sum over its cases)
        self.fitness: Fitness = Fitness()
        #: its rows, one per fitness case of the generation, in the columns of the task's layout (None: not judged)
        self.cases: np.ndarray | None = None
        #: generations since its oldest ancestor was made at random (gp.layers)
        self.age: int = 0
        self._key: str | None = None

    def key(self) -> str:
        """Its trees' text, one line per joint: what the evaluation cache and the diversity count know it by."""
        if self._key is None:
            self._key = "\n".join(str(t) for t in self)
        return self._key

    def changed(self) -> None:
        """Its trees were edited: forget the key, the per-case terms and the fitness."""
        self._key = None
        self.cases = None
        del self.fitness.values

    def tokens(self):
        """Its trees as :mod:`luxogp.gp.tree` tokens (what crosses to the workers and is compiled)."""
        return tuple(tuple(from_deap(t)) for t in self)

    @property
    def size(self) -> int:
        """Its nodes, over every tree."""
        return sum(len(t) for t in self)

    def clone(self) -> Individual:
        """A copy to edit (its trees copied; its key, cases, age and fitness kept until :meth:`changed`)."""
        other = Individual([gp.PrimitiveTree(t) for t in self])
        other.cases = self.cases
        other.age = self.age
        other._key = self._key
        if self.fitness.valid:
            other.fitness.values = self.fitness.values
        return other


@dataclass
class Generation:
    """What one generation reports to hooks and the log."""

    generation: int
    individuals: int  # examined so far: M * (g + 1)
    simulated: int  # individuals actually simulated this generation
    reused: float  # fraction of the population whose cases were already known
    phase: float
    best_fitness: float
    mean_fitness: float
    median_fitness: float
    best_main: float
    best_style: float
    best_hits: int
    best_final_fitness: float  # best individual's fitness at phi = 1
    mean_size: float
    failed_cases: int
    wall_s: float
    simulations: int = 0  # fitness cases simulated this generation, validation included
    distinct: float = 1.0  # fraction of the population that are distinct individuals
    best_validation: float = math.nan  # best fully phased fitness on the validation goals this generation
    best_of_run: float = math.inf  # the best-of-run score so far (validation, or training at phi = 1)
    best_of_run_generation: int = -1  # the generation it was found in: the last improvement
    islands: int = 1  # islands in the population (1 once a race is over)
    best: Individual = field(default=None, repr=False)

    def row(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if k != "best"}


@dataclass
class EvolutionState:
    """All the loop needs to go on at the start of ``next_generation`` (G once the run is over)."""

    next_generation: int
    population: list[Individual]  # to be assessed next (the final population once the run is over)
    rng: tuple  # random.Random.getstate() of the run's stream
    cache: CaseCache  # per-case raw terms by Individual.key() and goal
    best: Individual | None
    best_final: float
    best_generation: int
    spent: int = 0  # fitness cases simulated so far (gp.max_simulations stops the run once it is reached)
    island_best: tuple[float, ...] = ()  # gp.cull_by best_so_far: each island's best validation fitness so far


#: ``evaluate(batch, goals)``: per individual (token trees), its per-case rows for its goals
Evaluate = Callable[[list[tuple], list[tuple[float, ...]]], list[np.ndarray]]
Hook = Callable[[Generation, list[Individual]], None]
Checkpoint = Callable[[EvolutionState], None]


#: what :attr:`Evolution.wall` counts
WALL = ("evaluate", "cache", "fitness", "breed", "checkpoint", "hooks", "rounds")


class Evolution:
    """One GP run: initialise, then evaluate / record / breed for G generations."""

    def __init__(self, pset: gp.PrimitiveSet, n_trees: int, gp_cfg: GPConfig, fitness_cfg: FitnessConfig,
                 evaluate: Evaluate, seed: int, schedule: CaseSchedule, hooks: Sequence[Hook] = (),
                 checkpoint: Checkpoint | None = None, stop: Callable[[], bool] | None = None,
                 layout: Layout | None = None, starts: Sequence[Sequence[Sequence[Token] | None]] = (),
                 steering: Steering | None = None) -> None:
        self.pset = pset
        self.steering = steering  # the animator's rounds (interactive:), or None
        self.starts = [list(s) for s in starts]  # gp.start_from's trees per joint (None: keep a random one)
        self.n_trees = n_trees
        self.cfg = gp_cfg
        self.fitness_cfg = fitness_cfg
        self.evaluate = evaluate
        self.seed = seed
        self.schedule = schedule
        self.hooks = list(hooks)
        self.checkpoint = checkpoint
        self.stop = stop  # asked after every checkpoint: True ends the run with Interrupted
        self.layout = layout_of(layout)  # the task's per-case columns and style terms
        self.rng = random.Random(seed)
        self.cache = CaseCache(params=len(self.layout.params))
        self.best: Individual | None = None
        self.best_final = float("inf")
        self.best_generation = -1
        self.last_validation = math.nan
        self.spent = 0
        self.island_best: list[float] = []  # gp.cull_by best_so_far, during the race
        self._phi, self._lexicase = 0.0, None  # the generation being bred: its phase, its lexicase errors
        self._select = None  # the selection method, loaded on first use
        self.structure = structure_for(gp_cfg)  # islands (one: a single population) or age layers
        self.population: list[Individual] = []
        #: s of this process's wall time by what it did (``evaluate``: waiting for the cases; ``cache``, ``fitness``,
        #: ``breed``, ``checkpoint``, ``hooks``, ``rounds``: its own work), for the bench's run row
        self.wall: dict[str, float] = dict.fromkeys(WALL, 0.0)

    # ------------------------------------------------------------------ the loop

    def run(self, start: EvolutionState | None = None) -> Individual:
        """Evolve for G generations, or go on from a saved state; return the best of run."""
        if start is None:
            with stream(self.rng):
                population = self.initial_population()
            first = 0
            self.saved(population, 0)
        else:
            population, first = self.restore(start), start.next_generation
            if self.steering is not None:
                self.steering.restore(first, population)
        G = self.cfg.generations
        for g in range(first, G):
            begin = time.perf_counter()
            simulated, reused, simulations = self.assess(population, g)
            final = [self.judge(ind.cases, 1.0) for ind in population]  # each at phi = 1
            simulations += self.choose_best(population, final, g)
            last = g == G - 1 or self.budget_spent(simulations)
            if g == self.cfg.cull_after and not last:
                population, final, cost = self.cull(population, final)
                simulations += cost
            if last and self.cfg.tune_top:
                simulations += self.tune_best(population, final)
            record = self.record(population, final, g, simulated, reused, simulations, time.perf_counter() - begin)
            clock = time.perf_counter()
            for hook in self.hooks:
                hook(record, population)
            self.wall["hooks"] += time.perf_counter() - clock
            self.spent += simulations
            if last:
                self.saved(population, G)  # the last generation (of G, or of the budget)
                break
            clock = time.perf_counter()
            if self.steering is not None and self.steering.due(g):
                population = self.steering.round(self, population, final, g)
            self.wall["rounds"] += time.perf_counter() - clock
            clock = time.perf_counter()
            with stream(self.rng):
                parents, population = population, self.breed(population, g)
                if self.steering is not None:
                    population = self.steering.after_breed(self, parents, population)
            self.wall["breed"] += time.perf_counter() - clock
            self.saved(population, g + 1)
        assert self.best is not None
        self.best.cases, _ = self.case_rows([self.best], self.schedule.pool)[0]  # reported on every training goal
        return self.best

    def saved(self, population: list[Individual], next_generation: int) -> None:
        """The end of a step: hand the state to the checkpoint, then stop if asked to."""
        self.population = population
        if self.checkpoint is not None:
            clock = time.perf_counter()
            self.checkpoint(self.state(next_generation))
            self.wall["checkpoint"] += time.perf_counter() - clock
        if self.stop is not None and next_generation < self.cfg.generations and self.stop():
            raise Interrupted(next_generation)

    def state(self, next_generation: int) -> EvolutionState:
        return EvolutionState(next_generation, self.population, self.rng.getstate(), self.cache, self.best,
                              self.best_final, self.best_generation, self.spent, tuple(self.island_best))

    def restore(self, state: EvolutionState) -> list[Individual]:
        """Take over a saved state; return the population to assess next."""
        if not 0 <= state.next_generation <= self.cfg.generations:
            raise ValueError(f"cannot resume at generation {state.next_generation} of {self.cfg.generations}")
        self.rng.setstate(state.rng)
        self.cache = state.cache
        self.best, self.best_final, self.best_generation = state.best, state.best_final, state.best_generation
        self.spent = state.spent
        self.island_best = list(state.island_best)
        self.population = list(state.population)
        return self.population

    def initial_population(self) -> list[Individual]:
        """Ramped half-and-half, with duplicates redrawn (up to a limit) as Koza does; then
        ``gp.start_share`` of it replaced by copies of the ``gp.start_from`` controllers."""
        population = self.random_individuals(self.cfg.population)
        if self.starts:  # spread over the population, so that every island gets its share
            n = len(population)
            k = min(n, max(len(self.starts), round(self.cfg.start_share * n)))
            for j in range(k):
                pos = j * n // k
                source = self.starts[j % len(self.starts)]
                population[pos] = Individual([tree if tokens is None else to_deap(tokens, self.pset)
                                              for tokens, tree in zip(source, population[pos], strict=True)])
        return population

    def random_individuals(self, n: int) -> list[Individual]:
        """n new individuals by ramped half-and-half, a duplicate redrawn up to 20 times."""
        lo, hi = self.cfg.init_depth
        population, seen = [], set()
        for _ in range(n):
            for _attempt in range(20):
                ind = Individual([gp.PrimitiveTree(gp.genHalfAndHalf(self.pset, lo, hi))
                                  for _ in range(self.n_trees)])
                if ind.key() not in seen:
                    break
            seen.add(ind.key())
            population.append(ind)
        return population

    def case_rows(self, individuals: Sequence[Individual], goals: tuple[Case, ...]) -> list[tuple[np.ndarray, int]]:
        """Each individual's rows for ``goals`` (simulating only unknown ones) and the cases it cost."""
        clock = time.perf_counter()
        todo: dict[str, tuple[Individual, tuple[Case, ...]]] = {}
        for ind in individuals:
            key = ind.key()
            if key not in todo:
                missing = self.cache.missing(key, goals)
                if missing:
                    todo[key] = (ind, missing)
        keys = list(todo)
        batch = [todo[k][0].tokens() for k in keys]
        waited = time.perf_counter()
        results = self.evaluate(batch, [todo[k][1] for k in keys])
        done = time.perf_counter()
        for key, cases in zip(keys, results, strict=True):
            self.cache.add(key, cases)
        cost = {k: len(todo[k][1]) for k in keys}
        out = [(self.cache.get(key, goals), cost.pop(key, 0)) for key in (ind.key() for ind in individuals)]
        self.wall["evaluate"] += done - waited
        self.wall["cache"] += (waited - clock) + (time.perf_counter() - done)
        return out

    def assess(self, population: list[Individual], g: int) -> tuple[int, float, int]:
        """Fill in every individual's cases for generation g's goals and its phased fitness.

        Returns the individuals simulated, the fraction of the population whose cases
        were all known, and the fitness cases simulated.
        """
        goals = self.schedule.training(g)
        phi = self._phi = self.phase(g)
        known = sum(not self.cache.missing(ind.key(), goals) for ind in population)
        simulated = simulations = 0
        for ind, (cases, cost) in zip(population, self.case_rows(population, goals), strict=True):
            ind.cases = cases
            ind.fitness.values = (self.judge(cases, phi),)
            simulated += cost > 0
            simulations += cost
        return simulated, known / len(population), simulations

    def judge(self, cases: np.ndarray, phi: float, cfg: FitnessConfig | None = None) -> float:
        """An individual's fitness from its cases at phase ``phi``: the task's terms (``cfg``, default the run's),
        and the animator's preference term once a favourite was picked (:mod:`luxogp.search.steer`)."""
        clock = time.perf_counter()
        value = fitness(cases, cfg or self.fitness_cfg, phi, self.layout)
        if self.steering is not None and self.steering.active:
            value += self.steering.preference(cases)
        self.wall["fitness"] += time.perf_counter() - clock
        return value

    def rejudge_best(self) -> None:
        """The best of run judged again, by the preference as it now is (its cases are known: no simulation)."""
        if self.best is None:
            return
        if self.schedule.validation:
            (self.best_final,), _ = self.score([self.best], self.schedule.validation)
        else:
            self.best_final = self.judge(self.best.cases, 1.0)

    def phase(self, g: int) -> float:
        """phi for generation g: by generations (GP-97), or by the share of the budget spent before it."""
        budget = self.search_budget()
        if self.fitness_cfg.phase_clock == "simulations" and budget is not None:
            return phase_at(self.spent / budget, self.fitness_cfg.phase, self.fitness_cfg.phase_params)
        return phase(g, self.cfg.generations, self.fitness_cfg.phase, self.fitness_cfg.phase_params)

    def choose_best(self, population: list[Individual], final: list[float], g: int) -> int:
        """Update the best of run from generation g (``final``: fitness at phi = 1); returns the validation cases."""
        self.last_validation = math.nan
        if not self.schedule.validation:
            i = final.index(min(final))
            if final[i] < self.best_final:
                self.best_final, self.best, self.best_generation = final[i], population[i].clone(), g
            return 0
        racing = self.cfg.cull_by == "best_so_far" and self.cfg.cull_after is not None and g <= self.cfg.cull_after
        groups = islands(list(range(len(population))), self.cfg.islands) if racing else [range(len(population))]
        ranked, island_of = [], []
        for b, group in enumerate(groups):
            for i in self.top_distinct(population, final, group):
                ranked.append(population[i])
                island_of.append(b)
        scored = self.case_rows(ranked, self.schedule.validation)
        values = [self.judge(cases, 1.0) for cases, _ in scored]
        if racing:
            self.island_best = self.island_best or [math.inf] * len(groups)
            for b, value in zip(island_of, values, strict=True):
                self.island_best[b] = min(self.island_best[b], value)
        i = values.index(min(values))
        self.last_validation = values[i]
        if values[i] < self.best_final:
            self.best_final, self.best, self.best_generation = values[i], ranked[i].clone(), g
        return sum(cost for _, cost in scored)

    def top_distinct(self, population: list[Individual], final: list[float], group: Sequence[int]) -> list[int]:
        """The ``validate_top`` best distinct members of ``group`` (indices) by ``final``, best first."""
        top, seen = [], set()
        for i in sorted(group, key=final.__getitem__):
            if population[i].key() not in seen:
                seen.add(population[i].key())
                top.append(i)
            if len(top) == self.schedule.validate_top:
                break
        return top

    def cull(self, population: list[Individual], final: list[float]) -> tuple[list[Individual], list[float], int]:
        """The end of the islands' race (:meth:`luxogp.search.populations.Islands.cull`)."""
        return Islands(self.cfg).cull(self, population, final)

    def score(self, individuals: Sequence[Individual], goals: tuple[Case, ...]) -> tuple[list[float], int]:
        """Each one's fitness at phi = 1 on ``goals`` (simulating what the cache lacks), and the cases it cost."""
        rows = self.case_rows(individuals, goals)
        return [self.judge(cases, 1.0) for cases, _ in rows], sum(c for _, c in rows)

    def examined(self, g: int, size: int) -> int:
        """Individuals examined by the end of generation g, whose population has ``size`` members."""
        c = self.cfg.cull_after
        if c is None or g <= c:
            return self.cfg.population * (g + 1)
        return self.cfg.population * (c + 1) + size * (g - c)

    def search_budget(self) -> int | None:
        """The cases evolution may simulate: ``gp.max_simulations`` less tuning's share (None: no budget)."""
        cap = self.cfg.max_simulations
        return None if cap is None else cap - (self.cfg.tune_simulations if self.cfg.tune_top else 0)

    def budget_spent(self, simulations: int) -> bool:
        """After this generation's ``simulations`` the budget (less what tuning will take) is spent."""
        budget = self.search_budget()
        return budget is not None and self.spent + simulations >= budget

    def individual(self, trees) -> Individual:
        return Individual([to_deap(tree, self.pset) for tree in trees])

    def tune_best(self, population: list[Individual], final: list[float]) -> int:
        """Tune the best's constants at the end of the run (:func:`luxogp.search.tune.tune_best`)."""
        return tune_best(self, population, final)

    def record(self, population: list[Individual], final: list[float], g: int, simulated: int, reused: float,
               simulations: int, wall: float) -> Generation:
        values = [ind.fitness.values[0] for ind in population]
        best = population[values.index(min(values))]
        cases, failed = best.cases, self.layout.index["failed"]
        return Generation(
            generation=g, individuals=self.examined(g, len(population)), simulated=simulated, reused=reused,
            phase=self._phi,
            best_fitness=min(values), mean_fitness=mean(values), median_fitness=median(values),
            best_main=column_mean(cases, "main", self.layout),
            best_style=mean(style(cases, self.fitness_cfg, self.layout)), best_hits=hits(cases, self.layout),
            best_final_fitness=min(final), mean_size=sum(ind.size for ind in population) / len(population),
            failed_cases=sum(int(row[failed]) for ind in population for row in ind.cases.tolist()),
            wall_s=wall, simulations=simulations, distinct=len({ind.key() for ind in population}) / len(population),
            best_validation=self.last_validation, best_of_run=self.best_final,
            best_of_run_generation=self.best_generation, islands=Islands(self.cfg).demes(g), best=best,
        )

    # ------------------------------------------------------------------ breeding

    def breed(self, population: list[Individual], g: int = 0) -> list[Individual]:
        """The next generation, as the population strategy (:mod:`luxogp.search.populations`) groups it."""
        self._lexicase = None  # self._phi: the phase the population was assessed at
        return self.structure.breed(self, population, g)

    def breed_deme(self, population: list[Individual], size: int | None = None,
                   elite: list[Individual] | None = None) -> list[Individual]:
        """``size`` offspring (default: as many as ``population`` has members), bred from it alone,
        the ``gp.elitism`` best of ``elite`` (default: of ``population``) copied first."""
        cfg = self.cfg
        M = len(population) if size is None else size
        ranked = sorted(population if elite is None else elite, key=lambda ind: ind.fitness.values[0])
        offspring = [ind.clone() for ind in ranked[: cfg.elitism]]
        n_cross = round(cfg.crossover_rate * (M - cfg.elitism))
        made = 0
        while made < n_cross:
            a, b = self.select(population, 2)
            for child in self.crossover(a, b)[: n_cross - made]:
                offspring.append(child)
                made += 1
        offspring += [ind.clone() for ind in self.select(population, M - len(offspring))]
        if cfg.mutation_rate > 0:
            offspring = [self.mutate(ind) if i >= cfg.elitism and self.rng.random() < cfg.mutation_rate else ind
                         for i, ind in enumerate(offspring)]
        if cfg.constant_mutation_rate > 0:
            offspring = [self.mutate_constants(ind)
                         if i >= cfg.elitism and self.rng.random() < cfg.constant_mutation_rate else ind
                         for i, ind in enumerate(offspring)]
        return offspring

    def select(self, population: list[Individual], k: int) -> list[Individual]:
        """k parents by the configured selection method (:data:`luxogp.registry.selections`)."""
        if k <= 0:
            return []
        if self._select is None:
            self._select = selections.get(self.cfg.selection)
        return self._select(population, k, self)

    def case_errors(self, population: list[Individual]) -> tuple[list[list[float]], list[float]]:
        """Lexicase's per-case errors of ``population`` in the generation being bred, and their MAD epsilons.

        Kept while the same population list is being selected from.
        """
        if self._lexicase is None or self._lexicase[0] is not population:
            errors = [lexicase_errors(ind.cases, self.fitness_cfg, self._phi, self.layout) for ind in population]
            self._lexicase = (population, errors, mad_epsilons(errors))
        return self._lexicase[1], self._lexicase[2]

    def crossover(self, a: Individual, b: Individual) -> list[Individual]:
        c1, c2 = a.clone(), b.clone()
        j = self.rng.randrange(self.n_trees)
        t1, t2 = gp.cxOnePointLeafBiased(c1[j], c2[j], termpb=0.1)
        for child, tree, parent in ((c1, t1, a), (c2, t2, b)):
            child[j] = tree if tree.height <= self.cfg.max_depth else gp.PrimitiveTree(parent[j])
            child.age = max(a.age, b.age)
            child.changed()
        return [c1, c2]

    def mutate(self, ind: Individual) -> Individual:
        child = ind.clone()
        j = self.rng.randrange(self.n_trees)
        (tree,) = gp.mutUniform(child[j], expr=lambda pset, type_: gp.genGrow(pset, 0, 2, type_), pset=self.pset)
        # mutUniform edits the tree in place: one grown too deep is put back as the parent's
        child[j] = tree if tree.height <= self.cfg.max_depth else gp.PrimitiveTree(ind[j])
        child.changed()
        return child

    def mutate_constants(self, ind: Individual) -> Individual:
        """A copy whose constants in one tree (drawn among those that have any) each move by
        N(0, sigma * max(1, |c|)); ``ind`` itself when no tree has a constant."""
        trees = ind.tokens()
        candidates = [j for j, tree in enumerate(trees) if constants((tree,))]
        if not candidates:
            return ind
        j = candidates[self.rng.randrange(len(candidates))]
        sigma = self.cfg.constant_sigma
        moved = [c + self.rng.gauss(0.0, sigma * max(1.0, abs(c))) for c in constants((trees[j],))]
        child = ind.clone()
        child[j] = to_deap(with_constants((trees[j],), moved)[0], self.pset)
        child.changed()
        return child


def lexicase_errors(cases: np.ndarray, cfg: FitnessConfig, phi: float, layout: Layout | None = None) -> list[float]:
    """Lexicase's cases: per goal its phased fitness, then each of the task's ``lexicase`` terms per goal
    (for hop: falling, and moving on after the goal)."""
    layout = layout_of(layout)
    per_goal = case_fitness(cases, cfg, phi, layout)
    rows = cases.tolist()
    return [*per_goal, *(r[layout.index[term]] for term in layout.lexicase for r in rows)]


__all__ = ["Evolution", "EvolutionState", "Fitness", "Generation", "Individual", "islands",
           "select_proportionate"]  # islands: luxogp.search.populations's, as the loop uses it
