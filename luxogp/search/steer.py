"""The animator's rounds (``interactive:``): a gallery of good and different candidates, and picks that steer.

Every ``interactive.every`` generations (never after the last) the loop stops between recording a generation
and breeding the next, and hands :meth:`Steering.round` its population with each one's fitness at phi = 1:

* **The gallery**: the last round's favourites still in the population first, then the best, then each time
  the one whose motion figures lie farthest from those chosen, among the ``pool`` best that move apart (two
  whose figures are the same are one motion, whatever their trees).  The figures are per-case columns
  (``apex``, ``landings``, ``airtime``: ``interactive.features``) averaged over the
  generation's cases, each scaled by its spread over the pool.  No random number is drawn: the same
  population gives the same gallery, which is what lets a journal of picks be replayed.
* **The picks** come from the run's journal when it has this round (a resume, or ``--picks``), else from the
  picker (the browser, a script), else there are none and nothing changes.  No answer in time is no picks.
* **Favourites** as ``parents``: right after the round ``parent_share`` of the next generation is copies of
  them and children of each with a mate chosen by the run's selection, and a copy of each stays in the
  population until a round picks others.  As a ``preference``: from the next generation on, every
  individual's fitness gains ``preference_weight`` times its figures' distance to the nearest of the latest
  favourites (each figure scaled as in their round), the best of run judged again by it.
* **Rejects** leave the population: every copy is replaced by a copy of a favourite (or, with none, of the
  best that is not rejected).  **Keeps** go to ``on_keep`` (the run folder exports them as skills).

A run without picks is bit for bit the run without this section.
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from luxogp.config.interactive import FALLBACK_FEATURES, FEATURES, InteractiveConfig
from luxogp.core.exact import mean
from luxogp.errors import LuxoError
from luxogp.tasks.fitness import Layout

if TYPE_CHECKING:
    from luxogp.search.evolve import Evolution, Individual

#: who gave a round's picks, as the journal says
SOURCES = ("browser", "script", "journal", "timeout")


def digest(key: str) -> str:
    """A short name for an individual's trees (its :meth:`~luxogp.search.evolve.Individual.key`)."""
    return hashlib.sha256(key.encode("utf-8")).hexdigest()[:16]


@dataclass(frozen=True)
class Candidate:
    """One motion of a gallery: its place, its trees, its fitness at phi = 1 and its figures."""

    slot: int
    key: str = field(repr=False)
    fitness: float
    figures: tuple[float, ...]

    @property
    def digest(self) -> str:
        return digest(self.key)


@dataclass(frozen=True)
class Gallery:
    """What a round shows: its candidates, the figures they are described by and the figures' scales."""

    round: int
    generation: int
    features: tuple[str, ...]
    scales: tuple[float, ...]
    candidates: tuple[Candidate, ...]
    earlier: int = 0  # the first this many are the last round's favourites, as they stand now

    @property
    def digests(self) -> list[str]:
        return [c.digest for c in self.candidates]


@dataclass(frozen=True)
class Picks:
    """An animator's answer to a gallery: slots liked, slots rejected, slots to keep as skills."""

    favourites: tuple[int, ...] = ()
    rejects: tuple[int, ...] = ()
    keep: tuple[int, ...] = ()
    by: str = "script"

    @classmethod
    def of(cls, data: Any, size: int, by: str) -> Picks:
        """Picks from plain data (a request's, a journal line's), checked against a gallery of ``size``:
        ValueError, one line, for anything else than lists of distinct slots, a favourite also rejected."""
        if not isinstance(data, dict):
            raise ValueError("the picks must be an object with favourites, rejects and keep")
        unknown = sorted(set(data) - {"favourites", "rejects", "keep"})
        if unknown:
            raise ValueError(f"unknown key {unknown[0]!r} in the picks (they have favourites, rejects, keep)")
        lists = {}
        for name in ("favourites", "rejects", "keep"):
            value = data.get(name, [])
            if not isinstance(value, list) or len(value) > size:
                raise ValueError(f"{name}: a list of at most {size} slots")
            if any(type(v) is not int or not 0 <= v < size for v in value):
                raise ValueError(f"{name}: slots are whole numbers from 0 to {size - 1}")
            if len(set(value)) != len(value):
                raise ValueError(f"{name}: a slot is listed twice")
            lists[name] = tuple(value)
        both = sorted(set(lists["favourites"]) & set(lists["rejects"]))
        if both:
            raise ValueError(f"slot {both[0]} is both a favourite and a reject")
        return cls(lists["favourites"], lists["rejects"], lists["keep"], by)

    def data(self) -> dict[str, Any]:
        return {"favourites": list(self.favourites), "rejects": list(self.rejects), "keep": list(self.keep)}

    @property
    def empty(self) -> bool:
        return not (self.favourites or self.rejects or self.keep)


#: ``picker(gallery, individuals)``: the picks for a round (its individuals in slot order), or None for none
Picker = Callable[[Gallery, list["Individual"]], Picks | None]
#: ``on_keep(gallery, slot, individual)``: a kept candidate (the run folder exports it)
OnKeep = Callable[[Gallery, int, "Individual"], None]


class Journal(Protocol):
    """Where a run's picks are kept (the run folder's ``picks.jsonl``, :class:`luxogp.results.picks.PicksJournal`):
    what :class:`Steering` reads and writes."""

    def entries(self) -> list[dict[str, Any]]: ...

    def append(self, entry: dict[str, Any]) -> None: ...


def feature_columns(cfg: InteractiveConfig, layout: Layout) -> tuple[str, ...]:
    """The figures a run's candidates are described by: the config's, or those of :data:`FEATURES` in its rows."""
    if cfg.features is not None:
        return tuple(cfg.features)
    return tuple(f for f in FEATURES if f in layout.columns) or tuple(f for f in FALLBACK_FEATURES
                                                                       if f in layout.columns)


def figures(cases: np.ndarray, index: Sequence[int]) -> tuple[float, ...]:
    """The mean of each of the columns ``index`` over an individual's cases (a column with no finite value: 0)."""
    rows = np.asarray(cases).tolist()
    out = []
    for i in index:
        values = [r[i] for r in rows if math.isfinite(r[i])]
        out.append(mean(values) if values else 0.0)
    return tuple(out)


def distance(a: Sequence[float], b: Sequence[float], scales: Sequence[float]) -> float:
    """The root mean square of the figures' differences, each over its scale."""
    return math.sqrt(mean(((x - y) / s) ** 2 for x, y, s in zip(a, b, scales, strict=True)))


def spread(values: Sequence[float]) -> float:
    """A figure's scale over a pool: its standard deviation, or 1 when it does not vary."""
    if len(values) < 2:
        return 1.0
    m = mean(values)
    sd = math.sqrt(mean((v - m) ** 2 for v in values))
    return sd if sd > 1e-12 * max(1.0, abs(m)) else 1.0


class Steering:
    """A run's rounds: the gallery, the picks (journal, picker, or none) and what they do to the search."""

    def __init__(self, cfg: InteractiveConfig, layout: Layout, picker: Picker | None = None,
                 journal: Journal | None = None, on_keep: OnKeep | None = None,
                 say: Callable[[str], None] | None = None, replay: Sequence[dict[str, Any]] = (),
                 source: str | None = None) -> None:
        self.cfg = cfg
        self.features = feature_columns(cfg, layout)
        missing = [f for f in self.features if f not in layout.columns]
        if missing:
            raise ValueError(f"interactive.features: the task's rows have no column {missing[0]!r} (they have: "
                             f"{', '.join(layout.columns)}; task.terms: [apex, landings, airtime] adds those)")
        self.index = [layout.index[f] for f in self.features]
        self.picker, self.journal, self.on_keep, self.say = picker, journal, on_keep, say
        self.source = source  # the file the known rounds were read from, for errors
        own = journal.entries() if journal is not None else []
        self.journaled = {int(e["round"]) for e in own}  # the rounds in the run's own journal
        #: the rounds whose picks are known: a journal to replay (``--picks``), and the run's own, which wins
        self.recorded = {int(e["round"]): e for e in [*replay, *own]}
        #: the favourites the preference term pulls towards: the latest round's that had any, (figures, scales)
        #: of each (an animator's taste moves on as the motion does; the earlier ones live on in their offspring)
        self.favourites: list[tuple[tuple[float, ...], tuple[float, ...]]] = []
        #: the latest favourites (``parents``): bred from right after their round, and kept in the population
        #: (a copy each) until a round picks others, so that the next gallery shows them as they stand
        self.parents: list[Individual] = []
        self._fresh = False  # a round picked them just now: breed from them
        self.recent: set[str] = set()  # the digests of the last round's favourites: shown first in the next
        self.last: Gallery | None = None

    # ------------------------------------------------------------------ when

    def due(self, g: int) -> bool:
        """Whether a round follows generation g (the loop asks only when another generation will be bred)."""
        return (g + 1) % self.cfg.every == 0

    def rounds_before(self, next_generation: int) -> list[dict[str, Any]]:
        """The journal's rounds of the generations before ``next_generation``, in order."""
        return [e for _, e in sorted(self.recorded.items()) if int(e["generation"]) < next_generation]

    def restore(self, next_generation: int, population: list[Individual]) -> None:
        """A resumed run: the favourites of the rounds its checkpoint has behind it, from the journal (and the
        favourites kept as parents from the population it goes on with, where they are kept)."""
        self.favourites, self.recent, self.parents, self._fresh = [], set(), [], False
        kept: set[str] = set()
        for entry in self.rounds_before(next_generation):
            if entry["favourites"] or entry["rejects"] or entry["keep"]:  # as round() does: no picks, no change
                self.add_favourites(entry)
                self.recent = self.favourite_digests(entry)
                kept = self.recent or kept
        if "parents" in self.cfg.favourites_as and kept:
            by_digest = {}
            for ind in population:
                by_digest.setdefault(digest(ind.key()), ind)
            order = [d for e in self.rounds_before(next_generation) for d in
                     (e["candidates"][s] for s in e["favourites"]) if d in kept]
            self.parents = [by_digest[d] for d in dict.fromkeys(order) if d in by_digest]

    @staticmethod
    def favourite_digests(entry: dict[str, Any]) -> set[str]:
        return {entry["candidates"][slot] for slot in entry["favourites"]}

    def add_favourites(self, entry: dict[str, Any]) -> None:
        """A round's favourites become those the preference pulls towards (a round without any changes nothing)."""
        if "preference" not in self.cfg.favourites_as or not entry["favourites"]:
            return
        scales = tuple(float(s) for s in entry["scales"])
        self.favourites = [(tuple(float(v) for v in entry["figures"][slot]), scales) for slot in entry["favourites"]]

    # ------------------------------------------------------------------ the preference term

    @property
    def active(self) -> bool:
        """Whether the preference term adds anything yet (a favourite picked, a weight above 0)."""
        return bool(self.favourites) and self.cfg.preference_weight > 0

    def preference(self, cases: np.ndarray) -> float:
        """The preference term of an individual's cases: the weight times the distance to the nearest favourite."""
        mine = figures(cases, self.index)
        nearest = min(distance(mine, fav, scales) for fav, scales in self.favourites)
        return self.cfg.preference_weight * nearest

    # ------------------------------------------------------------------ the gallery

    def gallery(self, population: list[Individual], final: list[float], g: int, number: int) -> Gallery:
        """The round's candidates: good and different (see the module's text); no random number drawn."""
        earlier, seen, moves = [], set(), set()  # the last round's favourites still in the population: first
        for i, ind in enumerate(population):
            key = ind.key()
            if key not in seen and digest(key) in self.recent and math.isfinite(final[i]) \
                    and len(earlier) < self.cfg.gallery - 1:
                seen.add(key)
                moves.add(figures(ind.cases, self.index))
                earlier.append(i)
        pool = list(earlier)  # then the best that move apart (two whose figures are the same are one motion)
        for i in sorted(range(len(population)), key=lambda i: (final[i], i)):
            key = population[i].key()
            if key in seen or not math.isfinite(final[i]):
                continue
            seen.add(key)
            move = figures(population[i].cases, self.index)
            if move not in moves:
                moves.add(move)
                pool.append(i)
            if len(pool) == len(earlier) + self.cfg.pool:
                break
        figs = {i: figures(population[i].cases, self.index) for i in pool}
        scales = tuple(spread([figs[i][j] for i in pool]) for j in range(len(self.index)))
        chosen = earlier + [pool[len(earlier)]] if len(pool) > len(earlier) else list(earlier)
        while len(chosen) < min(self.cfg.gallery, len(pool)):
            left = [i for i in pool if i not in chosen]
            far = [min(distance(figs[i], figs[c], scales) for c in chosen) for i in left]
            chosen.append(left[far.index(max(far))])  # the first of the farthest: the fitter, pool being sorted
        candidates = tuple(Candidate(slot, population[i].key(), final[i], figs[i]) for slot, i in enumerate(chosen))
        return Gallery(number, g, self.features, scales, candidates, len(earlier))

    # ------------------------------------------------------------------ a round

    def round(self, evo: Evolution, population: list[Individual], final: list[float], g: int) -> list[Individual]:
        """Generation g's round: show, get the picks, apply them; returns the population to breed from."""
        number = (g + 1) // self.cfg.every
        gallery = self.gallery(population, final, g, number)
        self.last = gallery
        by_key = {}
        for ind in population:
            by_key.setdefault(ind.key(), ind)
        shown = [by_key[c.key] for c in gallery.candidates]
        picks = self.picks(gallery, shown)
        if picks is None or picks.empty:
            return population
        self.recent = {gallery.candidates[s].digest for s in picks.favourites}
        for slot in picks.keep:
            if self.on_keep is not None:
                self.on_keep(gallery, slot, shown[slot])
        favourites = [shown[s] for s in picks.favourites]
        if "parents" in self.cfg.favourites_as and favourites:
            self.parents, self._fresh = favourites, True
        if picks.favourites:
            self.add_favourites(self.entry(gallery, picks))
            evo.rejudge_best()
        rejected = {gallery.candidates[s].key for s in picks.rejects}
        if rejected:
            kept = [ind for ind in population if ind.key() not in rejected]
            if not kept:
                return population  # every one rejected: nothing to breed from but them
            stand_ins = favourites or [min(kept, key=lambda ind: ind.fitness.values[0])]
            out, j = [], 0
            for ind in population:
                if ind.key() in rejected:
                    out.append(stand_ins[j % len(stand_ins)].clone())
                    j += 1
                else:
                    out.append(ind)
            population = out
        return population

    def picks(self, gallery: Gallery, shown: list[Individual]) -> Picks | None:
        """The round's picks: the journal's (checked against the gallery), else the picker's, journaled."""
        entry = self.recorded.get(gallery.round)
        if entry is not None:
            if entry.get("candidates") != gallery.digests or int(entry["generation"]) != gallery.generation:
                raise LuxoError(f"round {gallery.round} of the journal showed other candidates than this run "
                                f"does (it was made by another config, seed or journal)", self.source)
            if self.journal is not None and gallery.round not in self.journaled:  # a replayed journal's round
                self.journal.append({**entry, "by": "journal"})
                self.journaled.add(gallery.round)
            return Picks.of({k: entry[k] for k in ("favourites", "rejects", "keep")}, len(gallery.candidates),
                            "journal")
        if self.picker is None:
            return None
        picks = self.picker(gallery, shown)
        if picks is None:
            return None
        if self.journal is not None:
            entry = self.entry(gallery, picks)
            self.journal.append(entry)
            self.recorded[gallery.round] = entry
            self.journaled.add(gallery.round)
        if self.say is not None:
            self.say(f"round {gallery.round} (generation {gallery.generation}): {len(picks.favourites)} "
                     f"favourite(s), {len(picks.rejects)} reject(s), {len(picks.keep)} kept, by {picks.by}")
        return picks

    @staticmethod
    def entry(gallery: Gallery, picks: Picks) -> dict[str, Any]:
        """A journal line: the round, what it showed (names, figures, scales) and the picks."""
        return {"round": gallery.round, "generation": gallery.generation, "by": picks.by,
                "candidates": gallery.digests, "features": list(gallery.features), "scales": list(gallery.scales),
                "figures": [list(c.figures) for c in gallery.candidates], **picks.data()}

    def after_breed(self, evo: Evolution, parents: list[Individual], offspring: list[Individual]) -> list[Individual]:
        """Right after a round, ``parent_share`` of the offspring replaced by its favourites and their children
        (the run's random stream, as breeding's); in the generations after, a copy of each favourite."""
        favourites, fresh, self._fresh = self.parents, self._fresh, False
        if not favourites:
            return offspring
        M = len(offspring)
        k = min(M, max(len(favourites), round(self.cfg.parent_share * M))) if fresh else min(M, len(favourites))
        made: list[Individual] = [f.clone() for f in favourites][:k]
        while len(made) < k:
            favourite = favourites[len(made) % len(favourites)]
            mate = evo.select(parents, 1)[0]
            made.append(evo.crossover(favourite, mate)[0])
        out = list(offspring)
        for j, child in enumerate(made):
            out[M - 1 - (j * M) // k] = child  # spread from the end (the elites are first)
        return out


__all__ = ["SOURCES", "Candidate", "Gallery", "Journal", "Picker", "Picks", "Steering", "digest", "distance",
           "feature_columns", "figures", "spread"]
