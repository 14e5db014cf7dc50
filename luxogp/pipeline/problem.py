"""The problem a run poses: its character, task, terminals, fitness cases and starting trees, every one checked
before anything is spent, and the evaluation spec its workers simulate from."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from deap import gp

from luxogp._version import __version__
from luxogp.analysis.replay import load_controller
from luxogp.character import Character, load_character, resolve_character
from luxogp.config import RunConfig
from luxogp.errors import ConfigError, LuxoError
from luxogp.gp.controller import Controller
from luxogp.gp.io import controller_from_text, controller_text, read_controller
from luxogp.gp.primitives import make_pset
from luxogp.gp.transfer import adapt_trees
from luxogp.search.parallel import EvalSpec
from luxogp.tasks import Task, case_schedule, held_out_cases, make_task
from luxogp.tasks.cases import CaseSchedule


@dataclass(frozen=True)
class Problem:
    """What a run evolves for: read from its config, checked, and ready to be evaluated."""

    config: RunConfig
    base_dir: Path | None  # where the config's relative paths are read from
    source: str | None  # the config file, named in errors and recorded in controller files
    spec_name: str  # the character as the config names it (and controller files record it)
    sidecar: Path
    character: Character
    task: Task
    terminals: tuple[str, ...]  # the task's, less gp.exclude_terminals
    starts: tuple  # gp.start_from's trees, adapted to this character (none on a resume: they are checkpointed)
    schedule: CaseSchedule

    @classmethod
    def pose(cls, config: RunConfig, base_dir: Path | None = None, source: str | None = None,
             resume: Any = None) -> Problem:
        """Every check :func:`luxogp.api.run` makes before it evolves, in order; a user's mistake is one line
        naming the config file (``resume``: a checkpoint, checked against the config and the character)."""
        with named(source):
            spec_name, sidecar, character = character_of(config, base_dir)
            if resume is not None:
                resume.check(config, character.digest)
            task = make_task(character, config.task, config.fitness)
            terminals = allowed_terminals(config, task, source)
            starts = start_trees(config, character, terminals, base_dir) if resume is None else []
            schedule = case_schedule(config.cases, config.seed, task)
            check_outputs(config, spec_name, sidecar, character, task, source)  # before anything is spent
        return cls(config, base_dir, source, spec_name, sidecar, character, task, terminals, tuple(starts), schedule)

    @property
    def spec(self) -> EvalSpec:
        """What every worker builds its world from."""
        c = self.config
        return EvalSpec(str(self.sidecar), c.sim, c.task, c.fitness, self.schedule.pool)

    def pset(self) -> gp.PrimitiveSet:
        return make_pset(self.terminals, self.config.gp.constant_range, functions=self.config.gp.functions)

    def meta(self, best: tuple[int | None, float | None]) -> dict[str, Any]:
        """A controller file's settings and origin for the best found at ``best`` (generation, fitness)."""
        return controller_meta(self.config, self.spec_name, self.character, best, self.source)

    def controller(self, tokens: Sequence, best: tuple[int | None, float | None]) -> Controller:
        return Controller(self.character.actuated, self.task.terminals, tuple(tokens), self.meta(best))


def character_of(config: RunConfig, base_dir: Path | None = None) -> tuple[str, Path, Character]:
    """(spec as recorded in controller files, sidecar path, Character)."""
    sidecar = resolve_character(config.character, base_dir)
    return config.character, sidecar, load_character(sidecar)


def allowed_terminals(config: RunConfig, task: Any, source: str | None) -> tuple[str, ...]:
    """The task's terminals less ``gp.exclude_terminals``; a name the task does not have is a config error."""
    excluded = config.gp.exclude_terminals
    for name in excluded:
        if name not in task.terminals:
            raise ConfigError(f"gp.exclude_terminals: task '{config.task.name}' on this character has no terminal "
                              f"'{name}' (its terminals: {' '.join(task.terminals)})", source)
    allowed = tuple(t for t in task.terminals if t not in excluded)
    if not allowed:
        raise ConfigError("gp.exclude_terminals leaves the trees no terminal to read", source)
    return allowed


def start_trees(config: RunConfig, character: Character, terminals: Sequence[str],
                base_dir: Path | None) -> list[list]:
    """``gp.start_from``'s trees, adapted to this character and terminals."""
    starts = []
    for name in config.gp.start_from:
        path = Path(name)
        if not path.is_absolute() and base_dir is not None and (base_dir / path).is_file():
            path = base_dir / path
        if not path.is_file():
            raise ConfigError(f"gp.start_from: no controller file '{name}'"
                              + (f" (relative to {base_dir})" if base_dir is not None else ""))
        source = read_controller(path)  # a ControllerFormatError names the file
        try:
            starts.append(adapt_trees(source, character.actuated, terminals, config.gp.functions))
        except ValueError as exc:
            raise ConfigError(f"gp.start_from: {exc}", path) from None
    return starts


@contextlib.contextmanager
def named(source: str | None) -> Iterator[None]:
    """A user's mistake found in the block names the config file it came from, if it names no file itself."""
    try:
        yield
    except LuxoError as exc:
        if exc.source is not None or source is None:
            raise
        raise type(exc)(exc.message, source) from None


def check_outputs(config: RunConfig, spec_name: str, sidecar: Path, character: Character, task: Any,
                  source: str | None) -> None:
    """Before a run spends anything: its export clips obey the task's rules, and a controller file with its
    settings can be written and read back (else a finished run could not save what it found)."""
    from luxogp.gp.tree import Const
    from luxogp.registry import RegistryError, backends, engines, exporters, functions, phases, samplers, selections

    # every plugin the run will use, imported now: a misspelt module:attr is found before a generation is spent
    used = [(selections, config.gp.selection), (phases, config.fitness.phase), (samplers, config.cases.sampling),
            (backends, config.sim.backend), (engines, config.parallel.engine)]
    used += [(functions, f) for f in config.gp.functions]
    used += [(exporters, f) for f in config.export.formats] if config.export.enabled else []
    for kind, name in used:
        try:
            kind.get(name)
        except RegistryError as exc:
            raise ConfigError(exc.message, source) from None
    clips = config.export.clips
    if config.export.enabled and clips != "cases":
        held_out_cases(task, clips, "export.clips")
    meta = controller_meta(config, spec_name, character, (0, 0.0), source)
    trial = Controller(character.actuated, task.terminals, tuple((Const(0.0),) for _ in character.actuated), meta)
    try:
        load_controller(controller_from_text(controller_text(trial)), character=str(sidecar))
    except (LuxoError, ValueError) as exc:
        raise ConfigError(f"a controller file cannot record these settings: {exc}", source) from None


def controller_meta(config: RunConfig, spec_name: str, character: Character, best: tuple[int | None, float | None],
                    source: str | None) -> dict[str, Any]:
    """A controller file's settings and origin; ``best`` is the (generation, fitness) it was found with."""
    dump = config.to_dict()
    origin = {
        "run": config.name, "seed": config.seed, "generation": best[0],
        "fitness": _finite(best[1]), "population": config.gp.population,
        "generations": config.gp.generations, "luxogp": __version__,
    }
    if source:
        origin["config"] = source
    if config.gp.start_from:
        origin["start_from"] = list(config.gp.start_from)
    task = {k: v for k, v in dump["task"].items()  # hop has no params, most tasks no added terms
            if not (k in ("params", "terms", "term_params") and not v)}
    sim = {k: v for k, v in dump["sim"].items() if not (k == "backend_params" and not v)}
    fitness = {k: v for k, v in dump["fitness"].items() if not (k == "phase_params" and not v)}
    return {"character": spec_name, "character_digest": character.digest, "task": task,
            "sim": sim, "fitness": fitness, "origin": origin}


def _finite(value: Any) -> Any:
    """A number a controller file can hold (nil for a non-finite one: a run is never lost to its record)."""
    return value if not isinstance(value, float) or np.isfinite(value) else None
