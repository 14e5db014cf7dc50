"""A per-generation progress bar (tqdm) fed by the evolution hook."""

from __future__ import annotations

import sys

from luxogp.evolve import Generation


class ProgressBar:
    def __init__(self, generations: int, enabled: bool = True, label: str = "") -> None:
        self.bar = None
        if enabled:
            from tqdm import tqdm

            self.bar = tqdm(total=generations, desc=label or "generations", unit="gen", file=sys.stderr,
                            dynamic_ncols=True)

    def update(self, gen: Generation, _population) -> None:
        if self.bar is None:
            return
        self.bar.set_postfix_str(f"best {gen.best_fitness:.3f} mean {gen.mean_fitness:.2f} "
                                 f"hits {gen.best_hits}", refresh=False)
        self.bar.update(gen.generation + 1 - self.bar.n)  # a resumed run starts part way

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
