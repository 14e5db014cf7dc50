"""The evaluation cache: per-case results by individual and fitness case, so nothing is simulated twice.

Keyed by the individual's tree text and the fitness case (:class:`luxogp.tasks.Case`): the
case's parameters, the first columns of its row (:attr:`luxogp.tasks.fitness.Layout.params`;
hop has one, the goal distance; limbo two).  It serves both fixed fitness cases and cases that change between
generations: an individual judged on new goals is simulated only on the goals it
has not met yet.  It remembers the order in which results were added, which is
what the checkpoint journal (:mod:`luxogp.results.checkpoint`) appends and replays.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import numpy as np

from luxogp.tasks.case import Case


class CaseCache:
    """Per-case rows by ``(key, case)``; ``added`` lists every ``(key, rows)`` in the order added.

    A case is looked up by its parameters' values (a row's first ``params`` columns)."""

    def __init__(self, entries: Iterable[tuple[str, np.ndarray]] = (), params: int = 1) -> None:
        self._rows: dict[str, dict[tuple[float, ...], np.ndarray]] = {}
        self.added: list[tuple[str, np.ndarray]] = []
        self.params = params
        for key, rows in entries:
            self.add(key, rows)

    def add(self, key: str, rows: np.ndarray) -> None:
        rows = np.asarray(rows, dtype=float)
        known = self._rows.setdefault(key, {})
        n = self.params
        for row in rows:
            known[tuple(row[:n].tolist())] = row
        self.added.append((key, rows))

    def missing(self, key: str, goals: Sequence[Case]) -> tuple[Case, ...]:
        """The goals of ``goals`` that ``key`` has no result for yet."""
        known = self._rows.get(key, {})
        return tuple(g for g in goals if g.values not in known)

    def get(self, key: str, goals: Sequence[Case]) -> np.ndarray:
        """The rows of ``key`` for ``goals``, in that order (every one must be known)."""
        known = self._rows[key]
        return np.stack([known[g.values] for g in goals])

    def __contains__(self, key: str) -> bool:
        return key in self._rows

    def __len__(self) -> int:
        """Entries added (journal lines), not individuals."""
        return len(self.added)

    def individuals(self) -> int:
        return len(self._rows)
