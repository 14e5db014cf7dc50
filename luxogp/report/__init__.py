"""Run reports in the browser: ``report.html`` in a run or sweep folder, and ``luxogp serve``.

A report is one self-contained HTML file: the best motion playing in a three.js viewer that
reads the run's own ``.glb`` (three.js ships inside the package, built from the npm registry
by ``npm run build-report``; no CDN), the fitness curves, the per-case table, the config, the
controller as text and the filmstrip.  It works opened from disk and served.
"""

from __future__ import annotations

from pathlib import Path

from luxogp.errors import LuxoError
from luxogp.report.folder import SUMMARY, find_runs, inside, is_run_folder, is_sweep_folder, read_run
from luxogp.report.page import run_page, sweep_page
from luxogp.results.folder import CONFIG, LOG, REPORT, atomic_write

__all__ = ["REPORT", "write_report", "write_run_report", "write_sweep_report"]


def write_run_report(run_dir: str | Path) -> Path:
    """Write ``report.html`` into a run folder; returns its path."""
    run_dir = Path(run_dir)
    return atomic_write(run_dir / REPORT, run_page(read_run(run_dir)))


def write_sweep_report(sweep_dir: str | Path) -> list[Path]:
    """Write ``report.html`` into a sweep folder and into each of its run folders; the sweep's first."""
    sweep_dir = Path(sweep_dir)
    runs = [read_run(p) for p in find_runs(sweep_dir) if p != sweep_dir]
    written = [atomic_write(run.path / REPORT, run_page(run)) for run in runs]  # each folder read once
    html = sweep_page(sweep_dir, runs, lambda run: f"{run.path.relative_to(sweep_dir).as_posix()}/{REPORT}")
    return [atomic_write(sweep_dir / REPORT, html), *written]


def write_report(folder: str | Path) -> list[Path]:
    """``report.html`` for a run folder, or for a sweep folder and its runs (``luxogp report``)."""
    folder = Path(folder)
    if not folder.is_dir():
        raise LuxoError("no such folder", folder)
    if is_run_folder(folder):
        return [write_run_report(folder)]
    if is_sweep_folder(folder):
        return write_sweep_report(folder)
    linked = [name for name in (CONFIG, LOG, SUMMARY) if (folder / name).exists() and inside(folder, name) is None]
    if linked:
        raise LuxoError(f"{linked[0]} is a link out of the folder or not a file (a report reads only what lies "
                        "inside the folder)", folder)
    raise LuxoError("is neither a run folder (config.yaml with log.csv) nor a sweep folder (summary.csv)", folder)
