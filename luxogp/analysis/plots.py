"""Figures 5-8 of GP-97 from a sweep: best-of-generation fitness against individuals examined."""

from __future__ import annotations

import io
from pathlib import Path

import pandas as pd

from luxogp.analysis.sweep import GOOD
from luxogp.errors import LuxoError
from luxogp.results import atomic_write

LABELS = {"best_fitness": "best-of-generation fitness (phased)",
          "best_final_fitness": "best of generation at full phase (phi = 1)",
          "best_main": "best-of-generation main goal"}


def plot_sweep(sweep_dir: str | Path, column: str = "best_fitness", title: str | None = None) -> list[Path]:
    """One curve per value (median over seeds, with the inter-quartile band when there are several)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sweep_dir = Path(sweep_dir)
    path = sweep_dir / "runs.csv"
    if not path.is_file():
        raise LuxoError("no runs.csv: run the sweep first (luxogp sweep SWEEP.yaml)", sweep_dir)
    runs = pd.read_csv(path)
    if runs.empty:
        raise LuxoError("runs.csv has no finished runs", path)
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
    written = []
    for suffix in ("png", "svg"):
        buf = io.BytesIO()
        fig.savefig(buf, format=suffix, dpi=110)
        stem = "fitness" if column == "best_fitness" else f"fitness_{column}"
        written.append(atomic_write(sweep_dir / f"{stem}.{suffix}", buf.getvalue()))
    plt.close(fig)
    return written
