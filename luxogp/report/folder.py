"""What a run or sweep folder holds, read for a report: never writes, never runs code.

A folder that is being written while it is read (a running run) is read as it is:
every luxogp file is replaced atomically, so a file is either its last version or absent.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from luxogp.results import BEST, BEST_CASES, CHECKPOINT, CONFIG, GENERATIONS_GLB, LOG, RUNNING, claim_holder

SUMMARY = "summary.csv"
COMPARE = "compare.csv"
HELDOUT = "heldout.csv"
MOTION_SUFFIXES = (".glb", ".gltf", ".usda", ".usdc", ".usdz")
#: the log columns a report draws or prints
LOG_COLUMNS = ("generation", "individuals", "best_fitness", "median_fitness", "best_final_fitness", "best_hits",
               "best_of_run", "best_of_run_generation", "phase", "simulations", "distinct", "mean_size", "wall_s")
#: how many of the last generations the pace of a running run is measured over
PACE_WINDOW = 5


@dataclass
class RunFolder:
    """A run folder as a report shows it."""

    path: Path
    state: str  # running, finished, interrupted, or new (nothing evolved yet)
    config: dict[str, Any]
    config_text: str
    log: pd.DataFrame
    holder: str | None = None
    files: list[str] = field(default_factory=list)

    @property
    def name(self) -> str:
        return str(self.config.get("name") or self.path.name)

    @property
    def generation(self) -> int | None:
        return int(self.log["generation"].iloc[-1]) if len(self.log) and "generation" in self.log else None

    @property
    def last_generation(self) -> int | None:
        """The number of the run's last generation (they count from 0)."""
        value = (self.config.get("gp") or {}).get("generations")
        return int(value) - 1 if isinstance(value, int) else None

    @property
    def best_of_run(self) -> float | None:
        for column in ("best_of_run", "best_final_fitness"):
            if column in self.log and len(self.log):
                values = self.log[column].dropna()
                if len(values):
                    return float(values.iloc[-1] if column == "best_of_run" else values.min())
        return None

    @property
    def updated(self) -> float:
        return max((self.path / f).stat().st_mtime for f in (LOG, CONFIG) if (self.path / f).is_file())

    def motion(self) -> str | None:
        """The file name of the run's binary glTF, if it was exported."""
        return next((f for f in self.files if f.endswith(".glb") and f != GENERATIONS_GLB), None)

    def file(self, name: str) -> str | None:
        return name if name in self.files else None

    def cases(self) -> pd.DataFrame | None:
        return read_csv(self.path / BEST_CASES) if BEST_CASES in self.files else None

    def controller_text(self) -> str | None:
        return read_text(self.path / BEST) if BEST in self.files else None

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

    def facts(self) -> dict[str, Any]:
        """What a list of runs shows beside a run's state: its settings, pace, motion and sweep."""
        sweep = sweep_of(self.path)
        return {"name": self.name, "settings": self.settings(), "pace": self.pace(),
                "motion": self.motion() is not None,
                "sweep_depth": len(self.path.relative_to(sweep).parts) if sweep is not None else None}

    def generations_motion(self) -> str | None:
        """``generations.glb``: the best of each kept generation on one case, if the run wrote it."""
        return self.file(GENERATIONS_GLB)


def is_run_folder(path: Path) -> bool:
    return (path / CONFIG).is_file() and ((path / LOG).is_file() or (path / CHECKPOINT).is_file()
                                          or (path / RUNNING).is_file() or (path / BEST).is_file())


def is_sweep_folder(path: Path) -> bool:
    return (path / SUMMARY).is_file() or (path / ".claims").is_dir()


def read_run(path: str | Path) -> RunFolder:
    """Read a run folder for a report (:class:`RunFolder`); raises ``OSError`` if it is not one."""
    path = Path(path)
    config_text = read_text(path / CONFIG) or ""
    try:
        config = yaml.safe_load(config_text) or {}
    except yaml.YAMLError:
        config = {}
    if not isinstance(config, dict):
        config = {}
    log = read_csv(path / LOG)
    log = log if log is not None else pd.DataFrame()
    holder = claim_holder(path / RUNNING)
    files = sorted(p.name for p in path.iterdir() if p.is_file() and not p.name.startswith("."))
    if holder is not None:
        state = "running"
    elif BEST in files:
        state = "finished"
    elif CHECKPOINT in files or len(log):
        state = "interrupted"
    else:
        state = "new"
    return RunFolder(path, state, config, config_text, log, holder, files)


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


def read_csv(path: Path) -> pd.DataFrame | None:
    try:
        return pd.read_csv(path)
    except (OSError, ValueError, pd.errors.ParserError):
        return None


def read_text(path: Path) -> str | None:
    try:
        return path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return None


def when(stamp: float) -> str:
    return time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(stamp))
