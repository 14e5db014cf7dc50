"""An interactive run's rounds on its folder: who picks (a browser, a script, a journal), what they see, what
is kept.

* ``rounds/round-RRR/slot-S.glb``: each candidate's motion on the round's goals (the same for every one),
  what the studio page plays; ``rounds/round-RRR/round.json``: the round as the page shows it.
* ``kept/round-RRR-slot-S/``: a candidate kept as a skill: its controller (``skill.sexp``) and its clips in
  the export's formats.
* ``picks.jsonl``: the journal (:mod:`luxogp.results.picks`).

The search side (:mod:`luxogp.search.steer`) knows none of this: it is handed a picker, a journal and a keeper.
"""

from __future__ import annotations

import contextlib
import json
import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from luxogp.analysis.replay import load_controller
from luxogp.errors import LuxoError
from luxogp.export.formats import ExportOptions, export
from luxogp.export.motion import Motion, record_motions
from luxogp.gp.io import controller_text
from luxogp.pipeline.problem import Problem
from luxogp.results.folder import atomic_write
from luxogp.results.picks import PicksJournal
from luxogp.search.evolve import Individual
from luxogp.search.steer import Gallery, Picker, Picks, Steering

ROUNDS = "rounds"
KEPT = "kept"


def round_dir(run_dir: Path, number: int) -> Path:
    return Path(run_dir) / ROUNDS / f"round-{number:03d}"


@dataclass(frozen=True)
class Seen:
    """What an animator sees of one candidate: its motion on the round's goals, and figures read off it."""

    slot: int
    motions: tuple[Motion, ...]

    @property
    def apex(self) -> float:
        """The base's greatest height above its start over the clips, m."""
        return max(self.apexes)

    @property
    def apexes(self) -> tuple[float, ...]:
        """The base's greatest height above its start in each clip, m."""
        return tuple(_apex(m) for m in self.motions)

    @property
    def end_errors(self) -> tuple[float, ...]:
        """How far from the X the base ends each clip, m."""
        return tuple(_end_error(m) for m in self.motions)

    def figures(self) -> dict[str, float]:
        return {"apex_m": self.apex, "end_error_m": max(self.end_errors)}


def _root(m: Motion) -> int:
    return m.parents.index(-1)


def _apex(m: Motion) -> float:
    z = m.world_pos[:, _root(m), 2]
    z = z[np.isfinite(z)]
    return float(z.max() - z[0]) if len(z) else 0.0


def _end_error(m: Motion) -> float:
    pos = m.world_pos[:, _root(m), :2]
    pos = pos[np.all(np.isfinite(pos), axis=1)]
    if not len(pos):
        return math.inf
    gx, gy, _ = m.goal_point
    return float(math.hypot(pos[-1, 0] - gx, pos[-1, 1] - gy))


class RoundView:
    """The motion of a round's candidates, recorded on the round's goals, and (``write``) the files the page plays."""

    def __init__(self, problem: Problem, run_dir: Path | None) -> None:
        self.problem, self.run_dir = problem, run_dir
        cfg = problem.config
        if cfg.interactive.goals is not None:
            self.goals: list[Any] = list(cfg.interactive.goals)
        elif cfg.export.clips != "cases":
            self.goals = list(cfg.export.clips)[:3]
        else:
            self.goals = list(problem.schedule.pool)[:3]
        self.fps = min(cfg.export.fps, 24.0)

    def controller(self, gallery: Gallery, slot: int, individual: Individual):
        return self.problem.controller(individual.tokens(), (gallery.generation, gallery.candidates[slot].fitness))

    def see(self, gallery: Gallery, individuals: Sequence[Individual]) -> list[Seen]:
        out = []
        for slot, ind in enumerate(individuals):
            found = load_controller(self.controller(gallery, slot, ind), character=str(self.problem.sidecar))
            out.append(Seen(slot, tuple(record_motions(found, self.goals, self.fps))))
        return out

    def write(self, gallery: Gallery, seen: Sequence[Seen]) -> dict[str, Any]:
        """The round's files (a ``.glb`` per candidate, ``round.json``); returns what the page is sent."""
        assert self.run_dir is not None
        folder = round_dir(self.run_dir, gallery.round)
        folder.mkdir(parents=True, exist_ok=True)
        options = ExportOptions(goal_marker=True, ground=True)
        candidates = []
        for c, s in zip(gallery.candidates, seen, strict=True):
            path = folder / f"slot-{c.slot}.glb"
            export(list(s.motions), path, options)
            candidates.append({
                "slot": c.slot, "digest": c.digest, "fitness": _finite(c.fitness),
                "figures": {name: _finite(v) for name, v in zip(gallery.features, c.figures, strict=True)},
                "seen": {k: _finite(v) for k, v in s.figures().items()},
                "favourite_before": c.slot < gallery.earlier,
                "motion": path.relative_to(self.run_dir).as_posix(),
                "clips": [m.name for m in s.motions]})
        info = {"round": gallery.round, "generation": gallery.generation, "features": list(gallery.features),
                "goals": [float(getattr(g, "goal", g)) for g in self.goals], "candidates": candidates}
        atomic_write(folder / "round.json", json.dumps(info, indent=1, allow_nan=False))
        return info


def _finite(v: float) -> float | None:
    return float(v) if math.isfinite(v) else None


class Keeper:
    """A kept candidate as a skill: ``kept/round-RRR-slot-S/skill.sexp`` and its clips in the export's formats."""

    def __init__(self, view: RoundView) -> None:
        self.view = view

    def __call__(self, gallery: Gallery, slot: int, individual: Individual) -> None:
        view, run_dir = self.view, self.view.run_dir
        if run_dir is None:
            return
        folder = Path(run_dir) / KEPT / f"round-{gallery.round:03d}-slot-{slot}"
        folder.mkdir(parents=True, exist_ok=True)
        controller = view.controller(gallery, slot, individual)
        atomic_write(folder / "skill.sexp", controller_text(controller))
        found = load_controller(folder / "skill.sexp", character=str(view.problem.sidecar))
        settings = view.problem.config.export
        motions = record_motions(found, view.goals, settings.fps)
        options = ExportOptions(physics=settings.physics, ground=settings.ground, goal_marker=settings.goal_marker,
                                format_params=settings.format_params, up_axis=settings.up_axis,
                                start_frame=settings.start_frame, skeleton=settings.skeleton)
        for fmt in settings.formats:
            export(motions, folder / f"skill.{fmt}", options)


class BrowserPicker:
    """The animator at the studio page: each round written for it, then its picks waited for."""

    def __init__(self, view: RoundView, server, timeout: float | None, say: Callable[[str], None],
                 stop: Callable[[], bool] | None = None) -> None:
        self.view, self.server, self.timeout, self.say, self.stop = view, server, timeout, say, stop

    def __call__(self, gallery: Gallery, individuals: list[Individual]) -> Picks | None:
        seen = self.view.see(gallery, individuals)
        info = self.view.write(gallery, seen)
        wait = "" if self.timeout is None else f" (for {self.timeout:g} s at most)"
        self.say(f"round {gallery.round}: {len(individuals)} candidates at {self.server.studio_url}; waiting for "
                 f"picks{wait}")
        picks = self.server.ask(info, len(individuals), self.timeout, self.stop)
        return Picks(by="timeout") if picks is None else picks


class ScriptPicker:
    """A scripted animator: ``choose(gallery, seen)`` gives the picks, from what a person would see."""

    def __init__(self, view: RoundView, choose: Callable[[Gallery, list[Seen]], Picks]) -> None:
        self.view, self.choose = view, choose
        self.rounds = 0

    def __call__(self, gallery: Gallery, individuals: list[Individual]) -> Picks | None:
        self.rounds += 1
        picks = self.choose(gallery, self.view.see(gallery, individuals))
        return Picks(picks.favourites, picks.rejects, picks.keep, "script")


def steering_for(problem: Problem, run_dir: Path | None, picker: Picker | None = None,
                 replay: Path | None = None, say: Callable[[str], None] | None = None) -> Steering | None:
    """The rounds of a run: None when nothing can pick (no picker, no journal behind it, none to replay)."""
    journal = PicksJournal.of_run(run_dir) if run_dir is not None else None
    replayed = PicksJournal(replay, required=True).entries() if replay is not None else []
    own = journal.entries() if journal is not None else []
    if picker is None and not replayed and not own:
        return None
    try:
        return Steering(problem.config.interactive, problem.task.layout, picker, journal,
                        on_keep=Keeper(RoundView(problem, run_dir)) if run_dir is not None else None,
                        say=say, replay=replayed,
                        source=str(replay if replay is not None else journal.path if journal else "picks"))
    except ValueError as exc:
        raise LuxoError(str(exc), problem.source or "config") from None




def say(line: str) -> None:
    """A line in the terminal, above the progress bar if one is drawn."""
    import sys

    from tqdm import tqdm

    tqdm.write(f"luxogp: {line}", file=sys.stderr)


@contextlib.contextmanager
def rounds(problem: Problem, run_dir: Path | None, *, studio: tuple[str, int] | None = None,
           picks: str | Path | None = None, choose: Callable[[Gallery, list[Seen]], Picks] | None = None,
           stop: Callable[[], bool] | None = None) -> Iterator[Steering | None]:
    """A run's rounds for the block: the studio served (``studio``: host and port), or a scripted animator
    (``choose``), or a journal replayed (``picks``), or only the run's own journal (a resume); None if none."""
    server, picker = None, None
    if studio is not None or choose is not None:
        if run_dir is None:
            raise LuxoError("an interactive run needs a run folder (it writes the gallery and the journal there)",
                            problem.source or "config")
        view = RoundView(problem, run_dir)
        if studio is not None:
            from luxogp.report.serve import is_loopback
            from luxogp.report.studio import start_studio

            server = start_studio(run_dir, *studio)
            if not is_loopback(studio[0]):
                say(f"warning: the studio is open to the network on {studio[0]}: anyone who can reach this machine "
                    "and read its page can pick")
            say(f"the studio is at {server.studio_url} (a round every {problem.config.interactive.every} "
                "generations)")
            picker = BrowserPicker(view, server, problem.config.interactive.timeout, say, stop)
        else:
            picker = ScriptPicker(view, choose)
    try:
        yield steering_for(problem, run_dir, picker, Path(picks) if picks is not None else None, say)
    finally:
        if server is not None:
            server.finish()
            server.shutdown()
            server.server_close()


__all__ = ["KEPT", "ROUNDS", "BrowserPicker", "Keeper", "RoundView", "ScriptPicker", "Seen", "round_dir", "rounds",
           "steering_for"]
