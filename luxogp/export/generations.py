"""Each generation's best, kept by the run so that its report can show the skill evolve.

While a run runs, the best individual of every generation whose trees differ from the last one
kept goes to ``generations/gen0007.sexp`` (the controller format, read back by the strict
parser).  When the run finishes, their motions on one of its fitness cases (the middle one of
the pool) go into ``generations.glb``, a clip a kept generation named ``generation 7``, which
the report's generation slider plays.  Nothing of this feeds the search: results are unchanged.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from luxogp.config.export import ExportConfig
from luxogp.results.folder import GENERATIONS, GENERATIONS_GLB, atomic_write

_KEPT = re.compile(r"^gen(\d{4,})\.sexp$")


class KeepGenerationBests:
    """A run hook: the best of each generation into ``run_dir/generations/`` when its trees changed."""

    def __init__(self, run_dir: Path, joints: Sequence[str], terminals: Sequence[str], meta: dict[str, Any]) -> None:
        self.folder = Path(run_dir) / GENERATIONS
        self.joints = tuple(joints)
        self.terminals = tuple(terminals)
        self.meta = meta
        self.last: str | None = None

    def __call__(self, gen, _population) -> None:
        from luxogp.gp.controller import Controller
        from luxogp.gp.io import controller_text

        best = gen.best
        if best is None or best.key() == self.last:
            return
        if self.last is None and self.kept_before(gen.generation) == best.tokens():
            self.last = best.key()  # a resumed run: its last kept generation's best again
            return
        self.last = best.key()
        origin = {**self.meta.get("origin", {}), "generation": gen.generation, "fitness": gen.best_final_fitness}
        controller = Controller(self.joints, self.terminals, best.tokens(), {**self.meta, "origin": origin})
        self.folder.mkdir(exist_ok=True)
        atomic_write(self.folder / f"gen{gen.generation:04d}.sexp", controller_text(controller))


    def kept_before(self, generation: int) -> tuple | None:
        """The trees of the last generation kept before ``generation`` (by a run resumed here), if any."""
        from luxogp.errors import LuxoError
        from luxogp.gp.io import read_controller

        earlier = [path for g, path in kept_generations(self.folder.parent) if g < generation]
        if not earlier:
            return None
        try:
            return read_controller(earlier[-1]).trees
        except (OSError, LuxoError):
            return None


def kept_generations(run_dir: Path) -> list[tuple[int, Path]]:
    """The kept controllers of a run folder, ``(generation, path)`` in generation order."""
    folder = Path(run_dir) / GENERATIONS
    if not folder.is_dir():
        return []
    found = [(int(m.group(1)), p) for p in folder.iterdir() if (m := _KEPT.match(p.name)) and p.is_file()]
    return sorted(found)


def middle_case(goals: Sequence) -> Any:
    """The fitness case the generations are shown on: the middle one of the pool, in order."""
    ordered = sorted(goals)
    return ordered[len(ordered) // 2]


def export_generations(run_dir: str | Path, load: Callable[[Path], Any], goals: Sequence,
                       settings: ExportConfig | None = None) -> list[Path]:
    """Write ``generations.glb``: every kept generation's best on the pool's middle case.

    ``load`` reads a kept controller file into what the motion recorder simulates (the run's
    ``luxogp.api.load_controller``, with the sidecar it was evolved with); nothing is written when
    the run kept no generation or its export has no binary glTF.
    """
    from luxogp.export.formats import ExportOptions, export
    from luxogp.export.motion import record_motions

    settings = settings or ExportConfig()
    run_dir = Path(run_dir)
    kept = kept_generations(run_dir)
    if not kept or "glb" not in settings.formats or not len(goals):
        return []
    goal = middle_case(goals)
    motions = []
    for generation, path in kept:
        ctx = load(path)
        motions += record_motions(ctx, [goal], settings.fps, names=[f"generation {generation}"])
    options = ExportOptions(physics=False, ground=settings.ground, goal_marker=settings.goal_marker,
                            skeleton=settings.skeleton)
    return export(motions, run_dir / GENERATIONS_GLB, options)
