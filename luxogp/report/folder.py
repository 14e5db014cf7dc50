"""What a run or sweep folder holds, read for a report: never writes, never runs code.

A folder that is being written while it is read (a running run) is read as it is:
every luxogp file is replaced atomically, so a file is either its last version or absent.

Only what lies inside the folder is read: a file is read if, after its symbolic links are
resolved, it is a regular file of the folder (or of one below it) whose path there has no
hidden part, and it is not larger than its kind's limit.  A link out of the folder, to a
hidden file, a FIFO or a device reads as no file.  A folder whose files cannot be made
sense of reads as an ``unreadable`` run with a one-line reason, never as an exception.
"""

from __future__ import annotations

import functools
import io
import math
import os
import stat
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from luxogp.core.files import FileRefused, FileTooLarge, read_limited
from luxogp.results.folder import BEST, BEST_CASES, CHECKPOINT, CONFIG, GENERATIONS_GLB, LOG, RUNNING, claim_holder

SUMMARY = "summary.csv"
COMPARE = "compare.csv"
HELDOUT = "heldout.csv"
MOTION_SUFFIXES = (".glb", ".gltf", ".usda", ".usdc", ".usdz")
#: the log columns a report draws or prints
LOG_COLUMNS = ("generation", "individuals", "best_fitness", "median_fitness", "best_final_fitness", "best_hits",
               "best_of_run", "best_of_run_generation", "phase", "simulations", "distinct", "mean_size", "wall_s")
#: how many of the last generations the pace of a running run is measured over
PACE_WINDOW = 5
#: the largest file of each kind that a report reads (a larger one reads as unreadable)
TEXT_LIMIT = 4 << 20  # config, controller
TABLE_LIMIT = 64 << 20  # log, cases, a sweep's tables
MOTION_LIMIT = 256 << 20  # the .glb that report.html embeds
#: the top-level keys of a run config whose values are single values
CONFIG_SCALARS = ("name", "seed", "workers", "character")


class Unreadable(Exception):
    """A file of a folder that a report cannot use; the message is one line that names the file, not its path."""


def inside(folder: Path, name: str, *, hidden: bool = False) -> Path | None:
    """The real path of the file ``folder/name`` if it is a regular file inside ``folder`` once links are resolved.

    None for a link that leads out of ``folder``, for a hidden file or a link to one (unless
    ``hidden`` and ``name`` is that file itself, unlinked), anything that is not a regular file,
    or nothing.
    """
    base = os.path.realpath(folder)
    real = os.path.realpath(os.path.join(folder, name))
    if os.path.commonpath([base, real]) != base or real == base:
        return None
    rel = Path(os.path.relpath(real, base))
    if any(part.startswith(".") for part in rel.parts) and not (hidden and rel.as_posix() == name):
        return None
    try:
        return Path(real) if stat.S_ISREG(os.stat(real).st_mode) else None
    except (OSError, ValueError):
        return None


def read_bytes(folder: Path, name: str, limit: int, *, hidden: bool = False) -> bytes | None:
    """The bytes of ``folder/name`` if :func:`inside` the folder, else None; raises :class:`Unreadable` past ``limit``.

    Read as :func:`luxogp.core.files.read_limited` reads (opened without blocking and checked again once
    open), so a FIFO or device put in its place between the check and the read is not read.
    """
    real = inside(folder, name, hidden=hidden)
    if real is None:
        return None
    try:
        return read_limited(real, limit)
    except FileTooLarge:
        raise Unreadable(f"{name}: larger than {limit >> 20} MiB") from None
    except (FileRefused, OSError):
        return None


@dataclass
class RunFolder:
    """A run folder as a report shows it: ``config`` a mapping whose sections are mappings, ``log`` numbers only."""

    path: Path
    state: str  # running, finished, interrupted, new (nothing evolved yet), or unreadable (see ``problem``)
    config: dict[str, Any]
    config_text: str
    log: pd.DataFrame
    holder: str | None = None
    files: list[str] = field(default_factory=list)
    problem: str | None = None  # why the folder is unreadable: one line naming the file

    @property
    def name(self) -> str:
        return str(self.config.get("name") or self.path.name)

    @property
    def generation(self) -> int | None:
        values = self.log["generation"].dropna() if "generation" in self.log else ()
        return int(values.iloc[-1]) if len(values) else None

    @property
    def last_generation(self) -> int | None:
        """The number of the run's last generation (they count from 0)."""
        value = self.config.get("gp", {}).get("generations")
        return value - 1 if isinstance(value, int) and not isinstance(value, bool) else None

    @property
    def best_of_run(self) -> float | None:
        for column in ("best_of_run", "best_final_fitness"):
            if column in self.log and len(self.log):
                values = self.log[column].dropna()
                if len(values):
                    value = float(values.iloc[-1] if column == "best_of_run" else values.min())
                    return value if math.isfinite(value) else None
        return None

    @property
    def updated(self) -> float:
        stamps = [os.stat(real).st_mtime for f in (LOG, CONFIG) if (real := inside(self.path, f)) is not None]
        return max(stamps, default=0.0)

    def motion(self) -> str | None:
        """The file name of the run's binary glTF, if it was exported."""
        return next((f for f in self.files if f.endswith(".glb") and f != GENERATIONS_GLB), None)

    def file(self, name: str) -> str | None:
        return name if name in self.files else None

    def read(self, name: str, limit: int = MOTION_LIMIT) -> bytes | None:
        """The bytes of one of the folder's :attr:`files`; None if it is gone, never was one, or is past ``limit``."""
        try:
            return read_bytes(self.path, name, limit) if name in self.files else None
        except Unreadable:
            return None

    def cases(self) -> pd.DataFrame | None:
        return read_csv(self.path / BEST_CASES) if BEST_CASES in self.files else None

    def rounds(self) -> list[dict[str, Any]] | None:
        """An interactive run's journal of picks (``picks.jsonl``), each line checked; None if it has none, [] if it
        cannot be read (a line that is not a round: nothing of it is shown)."""
        from luxogp.results.picks import PICKS, parse_entries

        data = self.read(PICKS, TEXT_LIMIT)
        if data is None:
            return None
        try:
            return parse_entries(data.decode("utf-8"))
        except ValueError:  # UnicodeDecodeError is one
            return []

    def controller_text(self) -> str | None:
        try:
            return read_text(self.path / BEST) if BEST in self.files else None
        except Unreadable:
            return None

    def log_columns(self) -> dict[str, list]:
        """The log as columns of plain numbers (None for a missing value), for the page's charts.

        ``elapsed_s`` is added: the wall time since the run started, at the end of each generation
        (the sum of ``wall_s``, which the log keeps per generation).
        """
        columns = {c: [finite(v) for v in self.log[c].tolist()] for c in LOG_COLUMNS if c in self.log}
        if "wall_s" in columns:
            total, elapsed = 0.0, []
            for v in columns["wall_s"]:
                total += v if isinstance(v, int | float) else 0.0
                elapsed.append(round(total, 3))
            columns["elapsed_s"] = elapsed
        return columns

    def settings(self) -> dict[str, Any]:
        """The settings a list of runs shows to tell them apart."""
        config = self.config
        section = lambda name: config.get(name) if isinstance(config.get(name), dict) else {}  # noqa: E731
        gp, task, sim, cases = section("gp"), section("task"), section("sim"), section("cases")
        facts = {"task": task.get("name", "hop"), "character": config.get("character"), "seed": config.get("seed"),
                 "backend": sim.get("backend", "pybullet"), "population": gp.get("population"),
                 "generations": gp.get("generations"), "selection": gp.get("selection"), "cases": cases.get("count")}
        return {k: v for k, v in facts.items()
                if isinstance(v, str | int | float) and not isinstance(v, bool) and finite(v) is not None}

    def pace(self) -> dict[str, float | None]:
        """Wall time so far, simulations a second and (while it runs) the time left, from the log's last rows."""
        out: dict[str, float | None] = {"elapsed_s": None, "sims_per_s": None, "eta_s": None}
        if "wall_s" not in self.log or not len(self.log):
            return out
        wall = pd.to_numeric(self.log["wall_s"], errors="coerce")
        out["elapsed_s"] = finite(float(wall.sum()))
        recent = wall.tail(PACE_WINDOW)
        spent = float(recent.sum())
        if "simulations" in self.log and spent > 0:
            sims = float(pd.to_numeric(self.log["simulations"], errors="coerce").tail(PACE_WINDOW).sum())
            out["sims_per_s"] = finite(sims / spent)
        last, now = self.last_generation, self.generation
        if self.state == "running" and last is not None and now is not None and len(recent.dropna()):
            out["eta_s"] = finite(max(last - now, 0) * float(recent.mean()))
        return out

    def facts(self, *, sweep: bool = True) -> dict[str, Any]:
        """What a list of runs shows beside a run's state: its settings, pace, motion and (``sweep``) how deep
        it lies in its sweep (a sweep's own page knows that, and is not walked up for it)."""
        sweep = sweep_of(self.path) if sweep else None
        return {"name": self.name, "settings": self.settings(), "pace": self.pace(),
                "motion": self.motion() is not None,
                "sweep_depth": len(self.path.relative_to(sweep).parts) if sweep is not None else None}

    def generations_motion(self) -> str | None:
        """``generations.glb``: the best of each kept generation on one case, if the run wrote it."""
        return self.file(GENERATIONS_GLB)


def is_run_folder(path: Path) -> bool:
    return inside(path, CONFIG) is not None and any(inside(path, f, hidden=True) is not None
                                                     for f in (LOG, CHECKPOINT, RUNNING, BEST))


def is_sweep_folder(path: Path) -> bool:
    return inside(path, SUMMARY) is not None or (path / ".claims").is_dir()


def read_run(path: str | Path) -> RunFolder:
    """Read a run folder for a report (:class:`RunFolder`); what cannot be read makes it ``unreadable``."""
    path = Path(path)
    problems: list[str] = []
    try:
        files = sorted(p.name for p in path.iterdir() if not p.name.startswith(".") and inside(path, p.name))
    except OSError as exc:
        files, problems = [], [f"the folder cannot be listed ({exc.strerror or type(exc).__name__})"]
    config_text, config = "", {}
    try:
        config_text = read_text(path / CONFIG) or ""
        config = run_config(config_text)
    except Unreadable as exc:
        problems.append(str(exc))
    log = pd.DataFrame()
    try:
        log = run_log(read_table(path / LOG))
    except Unreadable as exc:
        problems.append(str(exc))
    running = inside(path, RUNNING, hidden=True)  # a regular file of the folder, not a FIFO or a link out
    holder = claim_holder(running) if running is not None else None
    if problems:
        state = "unreadable"
    elif holder is not None:
        state = "running"
    elif BEST in files:
        state = "finished"
    elif CHECKPOINT in files or len(log):
        state = "interrupted"
    else:
        state = "new"
    return RunFolder(path, state, config, config_text, log, holder, files, problems[0] if problems else None)


@functools.cache
def config_sections() -> tuple[str, ...]:
    """The top-level keys of a run config whose values are mappings (its sections)."""
    from luxogp.config import RunConfig, Section

    return tuple(name for name, f in RunConfig.model_fields.items()
                 if isinstance(f.annotation, type) and issubclass(f.annotation, Section))


class _NoAliases(yaml.SafeLoader):
    """YAML without anchors and aliases: a resolved config has none, and a few aliases can stand for a huge tree."""

    def compose_node(self, parent, index):  # type: ignore[no-untyped-def]  # PyYAML's signature
        if self.check_event(yaml.AliasEvent):
            raise yaml.YAMLError("aliases are not read")
        return super().compose_node(parent, index)


def run_config(text: str) -> dict[str, Any]:
    """A run folder's ``config.yaml`` read as a report needs it; raises :class:`Unreadable` with the reason."""
    try:
        config = yaml.load(text, Loader=_NoAliases) or {}  # noqa: S506 (a SafeLoader)
    except (yaml.YAMLError, ValueError, TypeError, RecursionError) as exc:
        reason = "aliases are not read" if "aliases" in str(exc) else "not valid YAML"
        raise Unreadable(f"{CONFIG}: {reason}") from None
    if not isinstance(config, dict):
        raise Unreadable(f"{CONFIG}: not a mapping of settings")
    for key in config_sections():
        if key in config and not isinstance(config[key], dict):
            raise Unreadable(f"{CONFIG}: {key} is not a mapping")
        config.setdefault(key, {})
    for key in CONFIG_SCALARS:
        if isinstance(config.get(key), dict | list):
            raise Unreadable(f"{CONFIG}: {key} is not a single value")
    return config


def run_log(log: pd.DataFrame | None) -> pd.DataFrame:
    """A run's log with its columns of numbers checked; raises :class:`Unreadable` naming the first bad cell."""
    if log is None:
        return pd.DataFrame()
    for column in LOG_COLUMNS:
        if column in log and not pd.api.types.is_numeric_dtype(log[column]):
            numbers = pd.to_numeric(log[column], errors="coerce")
            bad = numbers.isna() & log[column].notna()
            if bad.any():
                row = int(bad.to_numpy().nonzero()[0][0]) + 2  # the file's line: 1 is the header
                raise Unreadable(f"{LOG}: {column} is not a number on line {row}")
            log[column] = numbers
    if "generation" in log and not log["generation"].dropna().map(lambda v: math.isfinite(v)).all():
        raise Unreadable(f"{LOG}: generation is not a finite number")
    return log


def find_runs(root: Path, depth: int = 4) -> list[Path]:
    """The run folders under ``root`` (itself included), at most ``depth`` levels down, in path order.

    Symbolic links are not followed, so nothing outside ``root`` is listed.
    """
    found: list[Path] = []

    def walk(folder: Path, level: int) -> None:
        if is_run_folder(folder):
            found.append(folder)
            return
        if level >= depth:
            return
        try:
            children = sorted(p for p in folder.iterdir() if p.is_dir() and not p.is_symlink()
                              and not p.name.startswith("."))
        except OSError:
            return
        for child in children:
            walk(child, level + 1)

    walk(root, 0)
    return found


def sweep_of(run_dir: Path, root: Path | None = None, depth: int = 3) -> Path | None:
    """The sweep folder a run folder belongs to: the nearest folder above it with a sweep's files.

    Looks at most ``depth`` levels up, and never above ``root`` when one is given.
    """
    folder = run_dir
    for _ in range(depth):
        if root is not None and (folder == root or root not in folder.parents):
            return None
        folder = folder.parent
        if is_sweep_folder(folder):
            return folder
    return None


def finite(value: Any) -> Any:
    """``value``, or None for a float that is not finite (JSON has no NaN or infinity)."""
    return None if isinstance(value, float) and not math.isfinite(value) else value


def read_table(path: Path, limit: int = TABLE_LIMIT) -> pd.DataFrame | None:
    """The table ``path`` if it lies inside its folder (:func:`read_bytes`) and parses, else None.

    Raises :class:`Unreadable` for a file past ``limit``, or one that is there but not a table.
    """
    data = read_bytes(path.parent, path.name, limit)
    if data is None:
        return None
    try:
        return pd.read_csv(io.BytesIO(data))
    except pd.errors.EmptyDataError:
        return pd.DataFrame()
    except (ValueError, pd.errors.ParserError, UnicodeDecodeError):
        raise Unreadable(f"{path.name}: not a CSV table") from None


def read_csv(path: Path, limit: int = TABLE_LIMIT) -> pd.DataFrame | None:
    """The table ``path`` as :func:`read_table` reads it, or None whatever is wrong with it."""
    try:
        return read_table(path, limit)
    except Unreadable:
        return None


def read_text(path: Path, limit: int = TEXT_LIMIT) -> str | None:
    """The text ``path`` if it lies inside its folder (:func:`read_bytes`), undecodable bytes replaced."""
    data = read_bytes(path.parent, path.name, limit)
    return None if data is None else data.decode("utf-8", errors="replace")


def when(stamp: float) -> str:
    return time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(stamp)) if stamp else "–"
