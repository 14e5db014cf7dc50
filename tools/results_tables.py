"""Print a sweep folder's per-value table, its exact tests and, when `luxogp evaluate SWEEP_DIR`
has written it, its held-out table as Markdown, for docs/results.md.

    python tools/results_tables.py runs/sweeps/selection [runs/sweeps/crossover ...]

Runs ``luxogp``'s collection first, so the tables include every finished run.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from luxogp.errors import LuxoError  # noqa: E402
from luxogp.sweep import by_value, collect, compare, load_sweep  # noqa: E402


def _count(value) -> str:
    return "–" if pd.isna(value) else f"{int(value):,}"


#: (header, cell of a by_value.csv row)
COLUMNS = [
    ("value", lambda r: f"{r.value}"),
    ("seeds", lambda r: f"{int(r.seeds)}"),
    ("best-of-run fitness (φ=1): median [IQR]",
     lambda r: f"{r.best_of_run_median:.3f} [{r.best_of_run_q1:.3f}–{r.best_of_run_q3:.3f}]"),
    ("best", lambda r: f"{r.best_of_run_min:.3f}"),
    ("seeds below 0.5", lambda r: f"{int(r.reached_good)}"),
    ("individuals examined to < 0.5 (median)", lambda r: _count(r.examined_to_good_median)),
    ("effort to < 0.5, z = 99 %", lambda r: _count(r.effort_99)),
    ("hits of the best (median)", lambda r: f"{r.best_hits_median:g}"),
    ("simulated individuals (median)", lambda r: _count(r.simulated_median)),
    ("wall time per run (median)", lambda r: f"{r.wall_s_median / 60:.1f} min"),
]


#: the same for a compare.csv row
PAIR_COLUMNS = [
    ("values", lambda r: f"{r.first} vs {r.second}"),
    ("seeds", lambda r: f"{int(r.seeds_first)} / {int(r.seeds_second)}"),
    ("median best-of-run", lambda r: f"{r.median_first:.3f} / {r.median_second:.3f}"),
    ("Cliff's δ (+: first lower)", lambda r: f"{r.delta:+.2f}"),
    ("rank-sum p (Holm)", lambda r: f"{r.p_fitness:.3f} ({r.p_fitness_holm:.3f})"),
    ("seeds below 0.5", lambda r: f"{int(r.good_first)} / {int(r.good_second)}"),
    ("Fisher p", lambda r: f"{r.p_good:.3f}"),
]


#: the same for a heldout.csv row (luxogp evaluate SWEEP_DIR)
HELDOUT_COLUMNS = [
    ("value", lambda r: f"{r.value}"),
    ("seed", lambda r: f"{int(r.seed)}"),
    ("best-of-run fitness", lambda r: f"{r.best_of_run_fitness:.3f}"),
    ("held-out mean / median error",
     lambda r: f"{100 * r.mean_final_error_m:.2f} / {100 * r.median_final_error_m:.2f} cm"),
    ("hits", lambda r: f"{int(r.hits)}/{int(r.goals)}"),
    ("falls", lambda r: f"{int(r.falls)}"),
    ("target met", lambda r: "**yes**" if r.robust else "no"),
]


def markdown(table: pd.DataFrame, columns=COLUMNS) -> str:
    lines = ["| " + " | ".join(h for h, _ in columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(cell(row) for _, cell in columns) + " |" for row in table.itertuples()]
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
        pairs = compare(summary) if len(summary) else pd.DataFrame()
        if len(pairs):
            print(markdown(pairs, PAIR_COLUMNS))
            print()
        if (folder / "heldout.csv").is_file():
            held = pd.read_csv(folder / "heldout.csv")
            print(f"held-out ({int(held['robust'].sum())} of {len(held)} runs meet the target):\n")
            print(markdown(held, HELDOUT_COLUMNS))
            print()


if __name__ == "__main__":
    try:
        main()
    except LuxoError as exc:
        sys.exit(f"error: {exc}")
    except BrokenPipeError:  # piped into head: stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        sys.exit(141)
