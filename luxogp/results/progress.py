"""A per-generation progress bar (tqdm) fed by the evolution hook."""

from __future__ import annotations

import sys

from luxogp.search.evolve import Generation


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


class SweepProgress:
    """One bar over a whole sweep: every run's generations, the run under way in its label."""

    def __init__(self, generations: dict[tuple[str, int], int], enabled: bool = True, name: str = "sweep") -> None:
        self.generations = generations
        self.bar = None
        self.offset = 0  # generations of the runs before the one under way
        self.current: tuple[str, int] | None = None
        if enabled:
            from tqdm import tqdm

            self.bar = tqdm(total=sum(generations.values()), desc=name, unit="gen", file=sys.stderr,
                            dynamic_ncols=True)

    STATES = {"done": "already done", "resume": "resuming from its checkpoint", "start": "running",
              "taken": "under way in another process, left to it"}

    def start_run(self, key: tuple[str, int], title: str, state: str) -> None:
        """Called as each run is reached: ``key`` is its (label, seed), ``state`` one of :attr:`STATES`."""
        if self.current is not None:
            self.offset += self.generations[self.current]
        self.current = key
        self.message(f"{title}: {self.STATES[state]}")
        if self.bar is not None:
            self.bar.set_description_str(title, refresh=False)
            self.bar.update(self.offset + (self.generations[key] if state in ("done", "taken") else 0) - self.bar.n)

    def update(self, gen: Generation, _population) -> None:
        if self.bar is None:
            return
        self.bar.set_postfix_str(f"best {gen.best_fitness:.3f} hits {gen.best_hits}", refresh=False)
        self.bar.update(self.offset + gen.generation + 1 - self.bar.n)

    def message(self, text: str) -> None:
        if self.bar is not None:
            self.bar.write(text, file=sys.stderr)
        else:
            print(text, file=sys.stderr, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
