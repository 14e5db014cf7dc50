"""Figures of a sweep: GP-97's Figures 5-8 (best-of-generation fitness against individuals
examined) and, what one seed per setting cannot show, every run's best-of-run fitness."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pandas as pd

from luxogp.analysis.tables import GOOD, finished_runs
from luxogp.errors import LuxoError
from luxogp.results.folder import atomic_write

LABELS = {"best_fitness": "best-of-generation fitness (phased)",
          "best_final_fitness": "best of generation at full phase (phi = 1)",
          "best_main": "best-of-generation main goal"}


def plot_sweep(sweep_dir: str | Path, column: str = "best_fitness", title: str | None = None) -> list[Path]:
    """One curve per value (median over seeds, with the inter-quartile band when there are several)."""
    plt = _pyplot()
    sweep_dir = Path(sweep_dir)
    path = sweep_dir / "runs.csv"
    runs = finished_runs(path)
    if column not in runs.columns or column in ("order", "value", "seed", "individuals"):
        raise LuxoError(f"no log column {column!r} to plot (try best_fitness or best_final_fitness)", path)
    fig, ax = plt.subplots(figsize=(7, 4.5), constrained_layout=True)
    for (_, value), group in runs.groupby(["order", "value"], sort=True):
        stats = group.groupby("individuals")[column].quantile([0.25, 0.5, 0.75]).unstack()
        seeds = group["seed"].nunique()
        (line,) = ax.plot(stats.index, stats[0.5], label=f"{value}" + (f" ({seeds} seeds)" if seeds > 1 else ""))
        if seeds > 1:
            ax.fill_between(stats.index, stats[0.25], stats[0.75], color=line.get_color(), alpha=0.2, lw=0)
    ax.axhline(GOOD, color="grey", ls="--", lw=0.8, label="0.5: good-looking motion")
    ax.set_yscale("log")
    ax.set_xlabel("individuals examined (M x g)")
    ax.set_ylabel(LABELS.get(column, column) + (" (median, IQR)" if runs["seed"].nunique() > 1 else ""))
    ax.set_title(title or sweep_dir.name)
    ax.legend(fontsize=8, ncol=2)
    return _save(fig, sweep_dir, "fitness" if column == "best_fitness" else f"fitness_{column}")


def plot_best_of_run(sweep_dir: str | Path, title: str | None = None) -> list[Path]:
    """One dot per run: its best-of-run fitness at full phase, per value, with each value's median.

    The seed-to-seed spread is what decides whether two settings differ; the
    curves of :func:`plot_sweep` hide it behind a median.
    """
    sweep_dir = Path(sweep_dir)
    return _dots(finished_runs(sweep_dir / "summary.csv"), "best_of_run_fitness", sweep_dir, "best_of_run",
                 ylabel="best-of-run fitness at full phase (one dot per seed)",
                 line=(GOOD, "0.5: good-looking motion"), title=title)


def plot_heldout(table: pd.DataFrame, path: str | Path, title: str | None = None) -> list[Path]:
    """One dot per run: its best controller's mean final error on held-out goals.

    ``table`` is :func:`~luxogp.sweep.evaluate_sweep`'s; writes ``path``
    with the suffixes .png and .svg.
    """
    from luxogp.analysis.evaluate import ROBUST_ERROR_M

    path = Path(path)
    table = table.assign(mean_final_error_cm=100 * table["mean_final_error_m"])
    return _dots(table, "mean_final_error_cm", path.parent, path.stem,
                 ylabel="held-out mean final error, cm (one dot per seed)",
                 line=(100 * ROBUST_ERROR_M, f"{100 * ROBUST_ERROR_M:g} cm: robustness target"),
                 title=title or path.parent.name)


def _dots(table: pd.DataFrame, column: str, sweep_dir: Path, stem: str, *, ylabel: str,
          line: tuple[float, str], title: str | None) -> list[Path]:
    plt = _pyplot()
    values = table.drop_duplicates("order").sort_values("order")["value"].astype(str).tolist()
    fig, ax = plt.subplots(figsize=(max(4.0, 1.5 + 0.9 * len(values)), 4.5), constrained_layout=True)
    for x, (_, runs) in enumerate(table.groupby("order", sort=True)):
        y = runs.sort_values("seed")[column].to_numpy()
        offsets = (np.arange(len(y)) - (len(y) - 1) / 2) * min(0.08, 0.5 / max(len(y), 1))
        ax.scatter(x + offsets, y, s=22, color="C0", zorder=3)
        ax.hlines(np.median(y), x - 0.3, x + 0.3, color="C1", lw=2, zorder=2)
    ax.axhline(line[0], color="grey", ls="--", lw=0.8, label=line[1])
    ax.plot([], [], color="C1", lw=2, label="median over seeds")
    crowded = sum(map(len, values)) > 6 * len(values)
    ax.set_xticks(range(len(values)), values, rotation=30 if crowded else 0, ha="right" if crowded else "center")
    ax.set_ylim(0, None)
    ax.set_xlabel(sweep_dir.name)
    ax.set_ylabel(ylabel)
    ax.set_title(title or sweep_dir.name)
    ax.legend(fontsize=8)
    return _save(fig, sweep_dir, stem)


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, folder: Path, stem: str) -> list[Path]:
    plt = _pyplot()
    written = []
    for suffix in ("png", "svg"):
        buf = io.BytesIO()
        fig.savefig(buf, format=suffix, dpi=110)
        written.append(atomic_write(folder / f"{stem}.{suffix}", buf.getvalue()))
    plt.close(fig)
    return written
