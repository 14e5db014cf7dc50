"""One seeded random stream for evolution, isolated from everything else in the process.

DEAP's operators draw from the ``random`` module; so do other libraries (Dask's
client threads among them), which would make a run depend on what else ran.
DEAP's modules are pointed at :data:`RNG`, a proxy for the current run's own
``random.Random``; evolution code draws only from it.
"""

from __future__ import annotations

import random
from contextlib import contextmanager
from typing import Any


class _Proxy:
    """Forwards ``random``-module calls to the stream installed by :func:`stream`."""

    def __init__(self) -> None:
        self.current = random.Random(0)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.current, name)


RNG = _Proxy()


def _patch_deap() -> None:
    import deap.gp
    import deap.tools.crossover
    import deap.tools.mutation
    import deap.tools.selection

    for module in (deap.gp, deap.tools.crossover, deap.tools.mutation, deap.tools.selection):
        module.random = RNG  # type: ignore[attr-defined]


_patch_deap()


@contextmanager
def stream(rng: random.Random):
    """Make ``rng`` the stream DEAP and luxogp draw from, inside the block."""
    previous, RNG.current = RNG.current, rng
    try:
        yield rng
    finally:
        RNG.current = previous
