"""Tuning an evolved controller's constants with sep-CMA-ES, after its structure is found.

GP finds what a controller reads and how it combines it; its ephemeral constants
are drawn once and only recombined afterwards, so a controller that hops the
right way can still land a few centimetres off.  This tunes the constants of a
few of the best controllers with the separable CMA-ES (Ros & Hansen, "A simple
modification in CMA-ES achieving linear time and space complexity", PPSN 2008):
a diagonal covariance, so no eigendecomposition, and every step in plain Python
floats with exact sums and the run's own ``random.Random``, so the result is
the same bits on every CPU.  Each coordinate starts with a step of ``sigma``
times the constant's own size (at least 1), since a constant may be an angle in
degrees or a distance in centimetres.
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable, Sequence
from typing import Any, Protocol

from luxogp.core.exact import fsum
from luxogp.gp.tree import Const, Token

Trees = tuple[tuple[Token, ...], ...]


def constants(trees: Trees) -> list[float]:
    """Every constant of the trees, in prefix order, tree by tree."""
    return [tok.value for tree in trees for tok in tree if isinstance(tok, Const)]


def with_constants(trees: Trees, values: Sequence[float]) -> Trees:
    """The trees with their constants replaced, in the order of :func:`constants`."""
    it = iter(values)
    out = tuple(tuple(Const(float(next(it))) if isinstance(tok, Const) else tok for tok in tree) for tree in trees)
    if next(it, None) is not None:
        raise ValueError("more values than constants")
    return out


class SepCMA:
    """Separable CMA-ES minimising over R^n; ``ask`` then ``tell`` each iteration."""

    def __init__(self, mean: Sequence[float], scales: Sequence[float], sigma: float, rng: random.Random,
                 popsize: int | None = None) -> None:
        n = len(mean)
        if n == 0:
            raise ValueError("nothing to tune")
        self.n, self.rng, self.sigma = n, rng, float(sigma)
        self.mean = [float(m) for m in mean]
        self.var = [float(s) ** 2 for s in scales]  # the diagonal of C
        self.lam = popsize or 4 + int(3 * math.log(n))
        self.mu = self.lam // 2
        raw = [math.log(self.mu + 0.5) - math.log(i + 1) for i in range(self.mu)]
        total = fsum(raw)
        self.weights = [w / total for w in raw]
        self.mueff = 1.0 / fsum(w * w for w in self.weights)
        mueff = self.mueff
        self.cs = (mueff + 2) / (n + mueff + 5)
        self.ds = 1 + 2 * max(0.0, math.sqrt((mueff - 1) / (n + 1)) - 1) + self.cs
        self.cc = (4 + mueff / n) / (n + 4 + 2 * mueff / n)
        c1 = 2 / ((n + 1.3) ** 2 + mueff)
        cmu = min(1 - c1, 2 * (mueff - 2 + 1 / mueff) / ((n + 2) ** 2 + mueff))
        self.c1, self.cmu = min(1.0, c1 * (n + 2) / 3), min(1.0, cmu * (n + 2) / 3)  # sep: faster learning
        if self.c1 + self.cmu > 1:
            self.cmu = 1 - self.c1
        self.chi = math.sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n))
        self.ps = [0.0] * n
        self.pc = [0.0] * n
        self.t = 0
        self._steps: list[list[float]] = []

    def ask(self) -> list[list[float]]:
        """``popsize`` candidate points."""
        gauss = self.rng.gauss
        self._steps = [[math.sqrt(v) * gauss(0.0, 1.0) for v in self.var] for _ in range(self.lam)]
        return [[m + self.sigma * y for m, y in zip(self.mean, step, strict=True)] for step in self._steps]

    def tell(self, values: Sequence[float]) -> None:
        """The objective of each point of the last :meth:`ask`, in order (lower is better)."""
        if len(values) != self.lam:
            raise ValueError(f"{len(values)} values for {self.lam} points")
        order = sorted(range(self.lam), key=lambda i: (values[i], i))[: self.mu]
        best = [self._steps[i] for i in order]
        n = self.n
        yw = [fsum(w * step[j] for w, step in zip(self.weights, best, strict=True)) for j in range(n)]
        self.mean = [m + self.sigma * y for m, y in zip(self.mean, yw, strict=True)]
        a = math.sqrt(self.cs * (2 - self.cs) * self.mueff)
        self.ps = [(1 - self.cs) * p + a * y / math.sqrt(v) for p, y, v in zip(self.ps, yw, self.var, strict=True)]
        self.t += 1
        norm = math.sqrt(fsum(p * p for p in self.ps))
        hs = norm / math.sqrt(1 - (1 - self.cs) ** (2 * self.t)) < (1.4 + 2 / (n + 1)) * self.chi
        b = math.sqrt(self.cc * (2 - self.cc) * self.mueff) if hs else 0.0
        self.pc = [(1 - self.cc) * p + b * y for p, y in zip(self.pc, yw, strict=True)]
        keep = 1 - self.c1 - self.cmu
        correction = 0.0 if hs else self.cc * (2 - self.cc)
        self.var = [keep * v + self.c1 * (pc * pc + correction * v)
                    + self.cmu * fsum(w * step[j] * step[j] for w, step in zip(self.weights, best, strict=True))
                    for j, (v, pc) in enumerate(zip(self.var, self.pc, strict=True))]
        self.sigma *= math.exp(min(1.0, (self.cs / self.ds) * (norm / self.chi - 1)))


def tune(trees: Trees, objective: Callable[[list[Trees]], list[float]], candidates: int, rng: random.Random,
         sigma: float = 0.1) -> tuple[Trees, float]:
    """Tune ``trees``' constants trying at most ``candidates`` points; (best trees, their value).

    ``objective(batch)`` gives each candidate's value (lower is better), a batch per
    iteration so that a pool can simulate them side by side.  The given trees are scored
    too, so the result is never worse than what went in.
    """
    (best_value,) = objective([trees])
    best = trees
    start = constants(trees)
    if not start:
        return best, best_value
    es = SepCMA(start, [max(abs(c), 1.0) for c in start], sigma, rng)
    tried = 0
    while tried + es.lam <= candidates:
        batch = [with_constants(trees, point) for point in es.ask()]
        values = objective(batch)
        tried += len(batch)
        es.tell(values)
        i = min(range(len(values)), key=lambda k: (values[k], k))
        if values[i] < best_value:
            best, best_value = batch[i], values[i]
    return best, best_value


class TunedRun(Protocol):
    """What :func:`tune_best` asks of the GP loop (:class:`luxogp.search.evolve.Evolution` is one)."""

    cfg: Any  # its gp section: tune_top, tune_simulations, tune_sigma, tune_miss_weight
    fitness_cfg: Any
    layout: Any
    schedule: Any
    seed: int
    best: Any  # the best of run (an Individual), replaced by the best tuned contender
    best_final: float

    def case_rows(self, individuals: Sequence[Any], goals: tuple) -> list[tuple[Any, int]]: ...

    def individual(self, trees: Trees) -> Any: ...

    def judge(self, cases: Any, phi: float, cfg: Any = None) -> float: ...


def tune_best(run: TunedRun, population: list[Any], final: list[float]) -> int:
    """Tune the constants of the best of run and the next best of the last generation (``gp.tune_top``).

    Each is tuned on every training goal at phi = 1; the best of run is then chosen among
    them and the untuned best, on the validation goals if there are any, else on the
    training goals.  With ``gp.tune_miss_weight`` both the tuning and that choice pay its
    step at the X instead of the run's own; the best of run's value (the log's
    ``best_of_run``) stays in the run's fitness.  Returns the cases simulated.
    """
    assert run.best is not None
    cfg, pool, spent = run.cfg, run.schedule.pool, 0
    picks, seen = [run.best], {run.best.key()}
    for i in sorted(range(len(population)), key=final.__getitem__):
        if len(picks) == cfg.tune_top:
            break
        if population[i].key() not in seen:
            seen.add(population[i].key())
            picks.append(population[i])
    rng = random.Random(f"luxogp-tune:{run.seed}")
    per_pick = cfg.tune_simulations // (len(picks) * len(pool))

    step = cfg.tune_miss_weight
    objective = run.fitness_cfg if step is None else run.fitness_cfg.model_copy(update={"miss_weight": step})

    def rows_of(individuals, goals):
        nonlocal spent
        rows = run.case_rows(individuals, goals)
        spent += sum(cost for _, cost in rows)
        return [cases for cases, _ in rows]

    def scores(rows) -> list[float]:
        return [run.judge(cases, 1.0, objective) for cases in rows]

    contenders = [run.best]
    for ind in picks:
        trees, _ = tune(ind.tokens(), lambda batch: scores(rows_of([run.individual(t) for t in batch], pool)),
                        per_pick, rng, cfg.tune_sigma)
        contenders.append(run.individual(trees))
    judge = run.schedule.validation or pool
    judged = rows_of(contenders, judge)
    values = scores(judged)
    i = values.index(min(values))
    run.best, run.best_final = contenders[i].clone(), run.judge(judged[i], 1.0)
    run.best.cases = judged[i]
    return spent
