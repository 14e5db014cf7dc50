"""Print a sweep folder's per-value table (``by_value.csv``) as Markdown, for docs/results.md.

    python tools/results_tables.py runs/sweeps/selection [runs/sweeps/crossover ...]

Runs ``luxogp``'s collection first, so the tables include every finished run.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from luxogp.analysis.sweep import by_value, collect, load_sweep  # noqa: E402

COLUMNS = [
    ("value", "value", "{}"),
    ("seeds", "seeds", "{:d}"),
    ("best-of-run fitness (φ=1): median [IQR]", None, None),
    ("best", "best_of_run_min", "{:.3f}"),
    ("seeds below 0.5", "reached_good", "{:d}"),
    ("individuals examined to < 0.5 (median)", "examined_to_good_median", "{:,.0f}"),
    ("hits of the best (median)", "best_hits_median", "{:g}"),
    ("wall time per run (median)", "wall_s_median", None),
]


def cell(row: pd.Series, column: str | None, fmt: str | None, header: str) -> str:
    if header.startswith("best-of-run"):
        return f"{row.best_of_run_median:.3f} [{row.best_of_run_q1:.3f}–{row.best_of_run_q3:.3f}]"
    if column == "wall_s_median":
        return f"{row.wall_s_median / 60:.1f} min"
    value = row[column]
    return "–" if pd.isna(value) else fmt.format(int(value) if fmt in ("{:d}", "{:,.0f}") else value)


def markdown(table: pd.DataFrame) -> str:
    lines = ["| " + " | ".join(h for h, _, _ in COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    for _, row in table.iterrows():
        lines.append("| " + " | ".join(cell(row, c, f, h) for h, c, f in COLUMNS) + " |")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep_dirs", nargs="+", type=Path)
    parser.add_argument("--sweeps", type=Path, default=ROOT / "configs" / "sweeps",
                        help="folder of the sweep files (named as the sweep folders)")
    args = parser.parse_args()
    for folder in args.sweep_dirs:
        sweep, _ = load_sweep(args.sweeps / f"{folder.name}.yaml")
        _, summary = collect(sweep, folder)
        print(f"### {folder.name} ({len(summary)} runs)\n")
        print(markdown(by_value(summary)) if len(summary) else "(no finished runs)")
        print()


if __name__ == "__main__":
    main()
