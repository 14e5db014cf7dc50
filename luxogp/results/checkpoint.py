"""Checkpoints: the whole state of a run, after every generation, as plain JSON.

Reading a checkpoint runs no code.  Trees are the S-expression text of
controller files, read back by the strict parser; the RNG state is a list of
integers; per-case results are numbers (non-finite ones as the strings
``"nan"``, ``"inf"``, ``"-inf"``).

The evaluation cache (per-case results keyed by the individuals' tree text,
which is only ever compared, never parsed) grows to most of a run's state: it
goes to an append-only journal beside the checkpoint, ``cache.jsonl``, one
``[key, cases]`` line per entry, written and fsynced before the checkpoint
that counts it.  The checkpoint records how many entries and bytes of the
journal belong to it; resuming reads exactly those and cuts off anything a
killed run appended after them.

A checkpoint names what it belongs to: a hash of the resolved config (without
``workers`` and ``parallel``, which do not change results), the character's
digest and the versions of luxogp, DEAP, pybullet and numpy.  Resuming refuses
one that does not match.  It is written atomically (temporary file, fsync,
rename, fsync of the folder), so the run folder always holds the last complete
one.

Test hook: ``LUXOGP_FAULT_DELAY_CHECKPOINT=<seconds>`` sleeps between writing
the temporary file and the rename, to widen the window in which the
fault-injection tests kill a run during a checkpoint write.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import os
import time
from collections.abc import Sequence
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np
from deap import gp
from pydantic import BaseModel

from luxogp._version import __version__
from luxogp.config import RunConfig
from luxogp.errors import ControllerFormatError, LuxoError
from luxogp.gp.io import parse_tree, tree_line
from luxogp.gp.sexpr import SexprError, parse
from luxogp.gp.tree import from_deap, to_deap
from luxogp.results.folder import CACHE_JOURNAL, CHECKPOINT, atomic_write, output_error
from luxogp.search.cache import CaseCache
from luxogp.search.evolve import EvolutionState, Individual

FORMAT = 3  # 3: per-case rows carry end_speed; the cache journal may add goals to a known individual
KIND = "luxogp-checkpoint"
MAX_BYTES = 2_000_000_000
DELAY_ENV = "LUXOGP_FAULT_DELAY_CHECKPOINT"
#: Settings that change how fast a run goes, not what it finds; a resume may change them.
UNHASHED = ("workers", "parallel")


class CheckpointError(LuxoError):
    """A checkpoint that is missing, corrupt, or belongs to another config or library version."""


#: How checkpoints written before the hash left every default out (luxogp 0.1, up to 2026-12) hashed:
#: the whole config but these settings, added after checkpoints were first written, when at these
#: defaults.  Frozen: a setting added since needs no entry, :func:`config_hash` leaves it out at its default.
LATER = {("cases", "sampling"): "poisson", ("task", "rest_time"): 0.0, ("task", "goal_sensor"): "allotment",
         ("task", "params"): {}, ("fitness", "phase_clock"): "generations",
         ("gp", "islands"): 1, ("gp", "migration_interval"): 5, ("gp", "migrants"): 2,
         ("task", "end_on_fall"): False, ("output", "report"): True, ("gp", "cull_after"): None,
         ("task", "pace"): None, ("fitness", "miss_weight"): 0.0, ("fitness", "miss_radius"): 0.015,
         ("gp", "tune_miss_weight"): None, ("gp", "cull_by"): "champion", ("sim", "control_rate"): None,
         ("sim", "target_smoothing"): 0.0, ("task", "terms"): [], ("task", "term_params"): {},
         ("sim", "backend_params"): {}, ("cases", "sampling_params"): {}, ("fitness", "phase_params"): {},
         ("gp", "selection_params"): {}}

#: Settings whose default changed, with the default they had before: the hash compares them against that one
#: and takes the new default for it, so that a checkpoint whose resolved config spelled the old default out
#: still matches (``export.skeleton``: false until 2026-12-22, now unset, meaning a skeleton unless physics;
#: only an explicit ``true`` is hashed, as before).  Frozen, like :data:`LATER`.
DEFAULT_WAS = {("export", "skeleton"): (False, None)}

_ABSENT = object()


def _config_data(config: RunConfig) -> dict[str, Any]:
    """The config as plain data, a setting of :data:`DEFAULT_WAS` at its new default given its old one."""
    data = config.to_dict()
    for (section, key), (was, now) in DEFAULT_WAS.items():
        if data[section].get(key, _ABSENT) == now:
            data[section] = {**data[section], key: was}
    return data


def hashed_settings(config: RunConfig) -> dict[str, Any]:
    """What a checkpoint's config hash covers: every setting that is not at its default (a section's
    settings against that section's defaults, a plugin's ``*params`` against its model's), the speed
    settings (:data:`UNHASHED`) left out.

    So a setting luxogp or a plugin adds later, at a default that keeps the old behaviour, leaves the hash
    of a run checkpointed before it unchanged, and nothing has to be listed for it to resume."""
    out = _away_from_defaults(_config_data(config), _section_defaults(config))
    for section, value in out.items():
        for key, params in list(value.items()) if isinstance(value, dict) else ():
            if key.endswith("params") and isinstance(params, dict):
                filled = _filled_params(getattr(config, section), key)
                value[key] = {k: v for k, v in params.items() if filled.get(k, _ABSENT) != v}
                if not value[key]:
                    del value[key]
    return out


def _section_defaults(config: RunConfig) -> dict[str, Any]:
    """Each field's default: a section's as plain data, the rest as they are."""
    out = {}
    for key, field in type(config).model_fields.items():
        default = field.get_default(call_default_factory=True)
        out[key] = _plain_dump(default) if isinstance(default, BaseModel) else default
    for (section, key), (was, _) in DEFAULT_WAS.items():
        out[section] = {**out[section], key: was}
    return out


#: Sections added to the config since checkpoints began: one at its defaults was not in what an older checkpoint
#: hashed, so it is left out whole.  Frozen, like :data:`LATER`.
LATER_SECTIONS = ("interactive",)


def _away_from_defaults(data: dict[str, Any], defaults: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in data.items():
        if key in UNHASHED:
            continue
        default = defaults[key]
        if isinstance(value, dict) and isinstance(default, dict):
            out[key] = {k: v for k, v in value.items() if default.get(k, _ABSENT) != v}
            if key in LATER_SECTIONS and not out[key]:
                del out[key]
        elif value != default:
            out[key] = value
    return out


def _filled_params(section: BaseModel, key: str) -> dict[str, Any]:
    """What a section's ``key`` (a plugin's params) is when a config gives none: its model's defaults, filled
    in by the section's validation; {} when the model needs some (key poses' ``keys``)."""
    from luxogp.config import _plain

    try:
        empty = type(section).model_validate({**section.model_dump(mode="python"), key: {}})
    except ValueError:  # pydantic's ValidationError is one
        return {}
    return _plain(getattr(empty, key))


#: The task settings that became hop's own parameters (``task.params``) on 2026-12-22, with the defaults
#: they had as ``task.*`` keys.  Frozen, like :data:`LATER`.
MOVED = {"goal_sensor": "allotment", "end_on_fall": False, "pace": None}


#: The parameters each built-in task had at the move (besides :data:`MOVED`); one added since, at its default, was
#: not in the params an older checkpoint hashed.  Frozen, like :data:`LATER`.
PARAMS_AT_THE_MOVE = {
    "hop": (), "hop_flight": ("min_flight", "max_take_offs", "lift"),
    "limbo": ("pole_distance", "height_range", "pole_radius", "pole_length", "contact_links"),
    "goal_in_plane": ("bearing_range",), "keyframes": ("keys", "angle_scale", "distance_scale"),
}
#: The added term sets' parameters (``task.term_params``) at the move: the flight terms'.  Frozen, like :data:`LATER`.
TERM_PARAMS_AT_THE_MOVE = ("min_flight", "max_take_offs", "lift")


def _before_the_move(data: dict[str, Any]) -> dict[str, Any]:
    """A config's plain data as it was before :data:`MOVED` went into ``task.params`` (a built-in task's
    parameters added since left out, :data:`PARAMS_AT_THE_MOVE`)."""
    task = dict(data["task"])
    params = dict(task.get("params") or {})
    for key, default in MOVED.items():
        task[key] = params.pop(key, default)
    known = PARAMS_AT_THE_MOVE.get(task.get("name"))
    if known is not None:
        params = {k: v for k, v in params.items() if k in known}
    if isinstance(task.get("term_params"), dict):
        task["term_params"] = {k: v for k, v in task["term_params"].items() if k in TERM_PARAMS_AT_THE_MOVE}
    return {**data, "task": {**task, "params": params}}


def _defaults_before_the_move(config: RunConfig) -> dict[str, Any]:
    """:func:`_section_defaults` as they were before the move: :data:`MOVED` among the task's."""
    defaults = _section_defaults(config)
    return {**defaults, "task": {**defaults["task"], **MOVED}}


def moved_config_hash(config: RunConfig) -> str:
    """The hash a checkpoint written between :func:`hashed_settings` and the move of :data:`MOVED` recorded:
    every setting away from its section's default, the moved ones at the task's level, params whole."""
    data = _away_from_defaults(_before_the_move(_config_data(config)), _defaults_before_the_move(config))
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()


def config_hash(config: RunConfig) -> str:
    return hashlib.sha256(json.dumps(hashed_settings(config), sort_keys=True).encode()).hexdigest()


#: Every setting the config had when the older hash was frozen (luxogp 0.1, 2026-12-22), by section: a setting
#: added since was not in the config an older checkpoint hashed.  Frozen, like :data:`LATER`.
LEGACY_KEYS: dict[str, tuple[str, ...]] = {
    "": ("character", "name", "seed", "workers"),
    "task": ("duration", "end_on_fall", "goal_sensor", "hit_tolerance", "name", "pace", "params", "rest_time",
             "term_params", "terms"),
    "sim": ("backend", "backend_params", "control_rate", "dt", "floor_friction", "gravity", "self_collision",
            "settle_time", "solver_iterations", "target_smoothing"),
    "cases": ("count", "goal_range", "min_spacing", "resample_every", "sampling", "sampling_params", "subset",
              "validate_top", "validation"),
    "gp": ("age_gap", "constant_mutation_rate", "constant_range", "constant_sigma", "crossover_rate", "cull_after",
           "cull_by", "elitism", "exclude_terminals", "functions", "generations", "init_depth", "islands", "layers",
           "max_depth", "max_simulations", "migrants", "migration_interval", "mutation_rate", "population",
           "selection", "selection_params", "start_from", "start_share", "tournament_size", "tune_miss_weight",
           "tune_sigma", "tune_simulations", "tune_top"),
    "fitness": ("distance_unit", "failure_penalty", "miss_radius", "miss_weight", "must_stand", "phase",
                "phase_clock", "phase_params", "rest_speed", "weights"),
    "parallel": ("address", "batches_per_worker", "engine", "retries", "time_limit"),
    "output": ("dir", "plots", "report"),
    "export": ("basename", "clips", "enabled", "formats", "fps", "goal_marker", "ground", "physics", "preview",
               "preview_size"),
}


def legacy_config_hash(config: RunConfig) -> str | None:
    """The hash a checkpoint written before :func:`hashed_settings` recorded (see :data:`LATER`), over the
    settings the config had then (:data:`LEGACY_KEYS`); None when a setting added since is not at its default
    (no older checkpoint can have been made with it)."""
    data = {k: v for k, v in _before_the_move(_config_data(config)).items() if k not in UNHASHED}
    if any(key in hashed_settings(config) for key in LATER_SECTIONS):
        return None  # a section added since, away from its defaults: no older checkpoint can have it
    data = {k: v for k, v in data.items() if k not in LATER_SECTIONS}
    current = _away_from_defaults(data, _defaults_before_the_move(config))  # the settings away from their defaults
    for section, value in list(data.items()):
        known = LEGACY_KEYS.get(section if isinstance(value, dict) else "", ())
        if isinstance(value, dict):
            newer = [k for k in value if k not in known]
            if any(k in current.get(section, {}) for k in newer):
                return None
            data[section] = {k: v for k, v in value.items() if k in known}
        elif section not in known:
            if section in current:
                return None
            del data[section]
    for (section, key), default in LATER.items():
        if data.get(section, {}).get(key) == default:
            data[section] = {k: v for k, v in data[section].items() if k != key}
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()


def _plain_dump(model: BaseModel) -> dict[str, Any]:
    from luxogp.config import _plain

    return _plain(model.model_dump(mode="python"))


def library_versions() -> dict[str, str]:
    versions = {"luxogp": __version__, "numpy": np.__version__}
    for name in ("deap", "pybullet"):
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "unknown"
    return versions


@dataclass(frozen=True)
class RunIdentity:
    """What a checkpoint must match to be resumed, and how the run was started."""

    config_sha256: str
    versions: dict[str, str]
    character_digest: str
    source: str | None  # the config file the run was started from (recorded in the controller file)
    base_dir: str | None  # where relative character paths were resolved
    fingerprint: str | None = None  # how the machine that started the run simulates (CaseRunner.fingerprint)

    @classmethod
    def of(cls, config: RunConfig, character_digest: str, source: str | None = None,
           base_dir: Path | None = None, fingerprint: str | None = None) -> RunIdentity:
        return cls(config_hash(config), library_versions(), character_digest, source,
                   str(Path(base_dir).resolve()) if base_dir is not None else None, fingerprint)


# --------------------------------------------------------------------------- writing


class CheckpointWriter:
    """Writes a run's checkpoints: the cache entries new since the last one to the
    journal, then the rest of the state as ``checkpoint.json``, atomically."""

    def __init__(self, run_dir: Path, identity: RunIdentity, entries: int = 0, size: int = 0) -> None:
        self.run_dir, self.identity = Path(run_dir), identity
        self.entries, self.size = entries, size  # what the last checkpoint counts of the journal
        journal = self.run_dir / CACHE_JOURNAL
        try:
            with open(journal, "r+b" if size else "wb") as f:  # drop what a killed run wrote after it
                if f.seek(0, os.SEEK_END) < size:
                    raise CheckpointError(f"holds less than {CHECKPOINT} counts", journal)
                f.truncate(size)
        except OSError as exc:
            raise output_error(exc, journal) from None

    def __call__(self, state: EvolutionState, rows: Sequence[dict]) -> Path:
        self._append(state.cache)
        doc = {
            "kind": KIND, "format": FORMAT,
            "config_sha256": self.identity.config_sha256, "versions": self.identity.versions,
            "character_digest": self.identity.character_digest, "source": self.identity.source,
            "base_dir": self.identity.base_dir, "fingerprint": self.identity.fingerprint,
            "next_generation": state.next_generation,
            "rows": [{k: _number(v) for k, v in row.items()} for row in rows],
            "rng": _rng_data(state.rng),
            "population": [_trees(ind) for ind in state.population],
            **({"ages": [ind.age for ind in state.population]} if any(ind.age for ind in state.population) else {}),
            "best": None if state.best is None else {
                "trees": _trees(state.best), "cases": _array(state.best.cases),
                "fitness": _number(state.best.fitness.values[0]) if state.best.fitness.valid else None},
            "best_final": _number(state.best_final),
            "best_generation": state.best_generation,
            "simulations": state.spent,
            **({"island_best": [_number(v) for v in state.island_best]} if state.island_best else {}),
            "cache": {"journal": CACHE_JOURNAL, "entries": self.entries, "bytes": self.size},
        }
        text = json.dumps(doc, allow_nan=False, separators=(",", ":"))
        delay = float(os.environ.get(DELAY_ENV) or 0)
        return atomic_write(self.run_dir / CHECKPOINT, text,
                            before_rename=(lambda: time.sleep(delay)) if delay > 0 else None)

    def _append(self, cache: CaseCache) -> None:
        """Journal the entries added since the last checkpoint (the cache keeps the order they came in)."""
        if len(cache) < self.entries:
            raise ValueError("the evaluation cache lost entries")
        new = itertools.islice(cache.added, self.entries, None)
        data = "".join(json.dumps([key, _array(cases)], allow_nan=False, separators=(",", ":")) + "\n"
                       for key, cases in new).encode()
        if not data:
            return
        journal = self.run_dir / CACHE_JOURNAL
        try:
            with open(journal, "r+b") as f:
                f.seek(self.size)
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
        except OSError as exc:
            raise output_error(exc, journal) from None
        self.entries, self.size = len(cache), self.size + len(data)


def _trees(ind: Individual) -> list[str]:
    return [tree_line(from_deap(tree)) for tree in ind]


def _rng_data(state: tuple) -> list:
    version, internal, gauss = state
    return [version, list(internal), gauss]


def _number(value: Any) -> Any:
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")
    return value


def _array(cases: np.ndarray | None) -> list | None:
    if cases is None:
        return None
    cases = np.asarray(cases, dtype=float)
    if np.isfinite(cases).all():
        return cases.tolist()  # floats as repr: they read back bit for bit
    return [[_number(x) for x in row] for row in cases.tolist()]


# --------------------------------------------------------------------------- reading


@dataclass(frozen=True)
class Checkpoint:
    """A checkpoint as read from disk: checked plain data, turned into live state on demand."""

    path: Path
    identity: RunIdentity
    next_generation: int
    rows: list[dict]
    doc: dict

    def check(self, config: RunConfig, character_digest: str) -> None:
        """Refuse, with one line, a checkpoint made with another config, character or library version."""
        if self.identity.config_sha256 not in (config_hash(config), moved_config_hash(config),
                                               legacy_config_hash(config)):
            raise CheckpointError("was made with a different config (config.yaml was changed?); "
                                  "start a new run instead", self.path)
        if self.identity.character_digest != character_digest:
            raise CheckpointError("was made with a different character (its URDF or sidecar changed)", self.path)
        now = library_versions()
        diff = [f"{k} {v} (now {now.get(k)})" for k, v in sorted(self.identity.versions.items()) if now.get(k) != v]
        if diff or set(now) - set(self.identity.versions):
            raise CheckpointError(f"was made with other library versions: {', '.join(diff) or 'different set'}; "
                                  "resume it with those versions", self.path)

    def state(self, pset: gp.PrimitiveSet, n_trees: int, columns: int, params: int = 1) -> EvolutionState:
        """The evolution state, trees rebuilt through the strict parser against ``pset``.

        ``columns``: the width of the task's per-case rows, ``params`` how many of them name
        the case (:class:`luxogp.tasks.fitness.Layout`).
        """
        doc = self.doc
        terminals = {t.value for t in pset.terminals[pset.ret] if isinstance(getattr(t, "value", None), str)}
        try:
            population = [_individual(trees, pset, terminals, n_trees) for trees in _list(doc["population"])]
            ages = _list(doc.get("ages", [0] * len(population)))  # an age-layered population's (gp.layers)
            if len(ages) != len(population):
                raise ValueError(f"{len(ages)} ages for {len(population)} individuals")
            for ind, age in zip(population, ages, strict=True):
                ind.age = _int(age)
            best = doc["best"]
            best_ind = None
            if best is not None:
                best_ind = _individual(best["trees"], pset, terminals, n_trees)
                best_ind.cases = _cases(best["cases"], columns)
                if best["fitness"] is not None:
                    best_ind.fitness.values = (_float(best["fitness"]),)
            cache = self._cache(columns, params)
            return EvolutionState(
                next_generation=self.next_generation, population=population, rng=_rng(doc["rng"]), cache=cache,
                best=best_ind, best_final=_float(doc["best_final"]), best_generation=_int(doc["best_generation"]),
                spent=_int(doc["simulations"]),
                island_best=tuple(_float(v) for v in _list(doc.get("island_best", []))))
        except (KeyError, TypeError, ValueError, IndexError, ControllerFormatError, SexprError, RecursionError,
                UnicodeDecodeError) as exc:
            raise CheckpointError(f"is corrupt ({_reason(exc)})", self.path) from None


    def _journal(self) -> tuple[int, int]:
        journal = self.doc["cache"]
        if not isinstance(journal, dict) or journal.get("journal") != CACHE_JOURNAL:
            raise ValueError("the cache must name its journal")
        entries, size = _int(journal["entries"]), _int(journal["bytes"])
        if entries < 0 or size < 0:
            raise ValueError("negative journal counts")
        return entries, size

    def _cache(self, columns: int, params: int = 1) -> CaseCache:
        """The journal's entries that this checkpoint counts (what a killed run wrote after them is ignored)."""
        entries, size = self._journal()
        path = self.path.parent / CACHE_JOURNAL
        if size > MAX_BYTES:
            raise ValueError("the cache journal is too large")
        try:
            with open(path, "rb") as f:
                data = f.read(size)
        except OSError as exc:
            raise ValueError(f"{CACHE_JOURNAL}: {exc.strerror}") from None
        lines = data.split(b"\n")
        if len(data) != size or lines[-1] != b"" or len(lines) - 1 != entries:
            raise ValueError(f"{CACHE_JOURNAL} holds less than the checkpoint counts")
        cache = CaseCache(params=params)
        for line in lines[:-1]:
            key, cases = _list(json.loads(line.decode("utf-8"), parse_constant=_refuse_constant))
            if not isinstance(key, str):
                raise ValueError("a cache key is not text")
            cache.add(key, _cases(cases, columns))
        return cache

    def writer(self) -> CheckpointWriter:
        """A writer that goes on where this checkpoint left off."""
        entries, size = self._journal()
        return CheckpointWriter(self.path.parent, self.identity, entries, size)


def read_checkpoint(run_dir: Path) -> Checkpoint:
    """Read and check the structure of ``run_dir/checkpoint.json`` (no code runs)."""
    path = Path(run_dir) / CHECKPOINT
    try:
        if path.stat().st_size > MAX_BYTES:
            raise CheckpointError("is too large", path)
        doc = json.loads(path.read_text(encoding="utf-8"), parse_constant=_refuse_constant)
    except FileNotFoundError:
        raise CheckpointError("no checkpoint: the run stopped before its first one; start it again with --force",
                              path) from None
    except (OSError, UnicodeDecodeError, ValueError, RecursionError) as exc:
        raise CheckpointError(f"cannot be read ({_reason(exc)})", path) from None
    try:
        if not isinstance(doc, dict) or doc.get("kind") != KIND:
            raise ValueError("not a luxogp checkpoint")
        if doc.get("format") != FORMAT:
            raise ValueError(f"unsupported format {doc.get('format')!r} (expected {FORMAT})")
        versions = doc["versions"]
        if not (isinstance(versions, dict) and all(isinstance(v, str) for v in versions.values())):
            raise ValueError("versions must map names to strings")
        identity = RunIdentity(_str(doc["config_sha256"]), dict(versions), _str(doc["character_digest"]),
                               _opt_str(doc["source"]), _opt_str(doc["base_dir"]), _opt_str(doc.get("fingerprint")))
        rows = [dict(row) for row in _list(doc["rows"])]
        for row in rows:
            for key, value in row.items():
                row[key] = _float(value) if isinstance(value, str) else value
        return Checkpoint(path, identity, _int(doc["next_generation"]), rows, doc)
    except (KeyError, TypeError, ValueError) as exc:
        raise CheckpointError(f"is corrupt ({_reason(exc)})", path) from None


def _reason(exc: BaseException) -> str:
    text = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
    return text if len(text) <= 120 else text[:117] + "..."


def _refuse_constant(name: str) -> Any:
    raise ValueError(f"non-standard JSON constant {name}")


def _individual(trees: Any, pset: gp.PrimitiveSet, terminals: set[str], n_trees: int) -> Individual:
    trees = _list(trees)
    if len(trees) != n_trees:
        raise ValueError(f"an individual has {len(trees)} trees, expected {n_trees}")
    out = []
    for text in trees:
        forms = parse(_str(text))
        if len(forms) != 1:
            raise ValueError("a tree must be one expression")
        out.append(to_deap(parse_tree(forms[0], terminals), pset))
    return Individual(out)


def _cases(data: Any, columns: int) -> np.ndarray:
    rows = _list(data)
    if not all(isinstance(row, list) and all(type(x) is float or type(x) is int for x in row) for row in rows):
        rows = [[_float(x) for x in _list(row)] for row in rows]  # "nan", "inf", or an error
    array = np.array(rows, dtype=float)
    if array.ndim != 2 or array.shape[0] == 0 or array.shape[1] != columns:
        raise ValueError(f"per-case results must be a non-empty table of {columns} columns")
    return array


def _rng(data: Any) -> tuple:
    version, internal, gauss = _list(data)
    internal = tuple(_int(x) for x in _list(internal))
    return (_int(version), internal, None if gauss is None else _float(gauss))


def _list(value: Any) -> list:
    if not isinstance(value, list):
        raise TypeError(f"expected a list, got {type(value).__name__}")
    return value


def _str(value: Any) -> str:
    if not isinstance(value, str):
        raise TypeError(f"expected text, got {type(value).__name__}")
    return value


def _opt_str(value: Any) -> str | None:
    return None if value is None else _str(value)


def _int(value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(f"expected an integer, got {type(value).__name__}")
    return value


def _float(value: Any) -> float:
    if isinstance(value, str):
        if value not in ("nan", "inf", "-inf"):
            raise ValueError(f"bad number {value[:20]!r}")
        return float(value)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise TypeError(f"expected a number, got {type(value).__name__}")
    return float(value)
