"""Robust *and* hopping: the runs of one or more evaluated sweeps and each arm's count, as Markdown.

    python tools/hop_table.py SWEEP_DIR [SWEEP_DIR ...] [--runs]

Each SWEEP_DIR needs ``heldout.csv`` (written as its runs finish when the sweep file has
``heldout:``, or by ``luxogp evaluate SWEEP_DIR``). Per arm (sweep value): seeds, the robust ones,
those that hop, those that do both, with 95 % Wilson intervals, and Fisher's exact p of the last
against the first arm listed. ``--runs`` adds a row per run: held-out mean error, goals within
1.5 cm, falls, hopping goals of those of 15 cm or more, and the mean gait figures. The rules are
luxogp's own (``luxogp.analysis.evaluate.is_robust``; ``hops``: every goal of 15 cm or more hops).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from luxogp.analysis.evaluate import is_robust  # noqa: E402
from luxogp.analysis.stats import fisher_p, wilson_interval  # noqa: E402


def heldout(sweep_dir: Path) -> pd.DataFrame:
    path = sweep_dir / "heldout.csv"
    if not path.is_file():
        sys.exit(f"{path}: no such file (luxogp evaluate {sweep_dir} writes it)")
    table = pd.read_csv(path)
    table["robust"] = [is_robust(row) for row in table.to_dict("records")]
    table["hops"] = (table["hop_goals"] > 0) & (table["hopping_goals"] == table["hop_goals"])
    table["both"] = table["robust"] & table["hops"]
    table.insert(0, "sweep", sweep_dir.name)
    return table


def share(k: int, n: int) -> str:
    lo, hi = wilson_interval(k, n)
    return f"{k} of {n} ({100 * lo:.0f}–{100 * hi:.0f} %)"


def arms_table(table: pd.DataFrame) -> str:
    lines = ["| sweep | arm | seeds | robust | hop | robust and hop | Fisher p (robust and hop, against the first) |",
             "|---|---|---|---|---|---|---|"]
    first = None
    for (sweep, value), runs in table.groupby(["sweep", "value"], sort=False):
        n, both = len(runs), int(runs["both"].sum())
        p = "–" if first is None else f"{fisher_p(both, n, *first):.3f}"
        first = first or (both, n)
        lines.append(f"| {sweep} | {value} | {n} | {share(int(runs['robust'].sum()), n)} | "
                     f"{share(int(runs['hops'].sum()), n)} | **{share(both, n)}** | {p} |")
    return "\n".join(lines)


def runs_table(table: pd.DataFrame) -> str:
    lines = ["| arm | seed | mean error (cm) | within 1.5 cm | falls | robust | goals ≥ 15 cm that hop | hops | "
             "take-offs a second | hops a case | travel in hops | motion above 8 Hz | work (J) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    yes = {True: "yes", False: "no"}
    for r in table.sort_values(["sweep", "value", "seed"], kind="stable").itertuples():
        lines.append(f"| {r.value} | {r.seed} | {100 * r.mean_final_error_m:.2f} | "
                     f"{r.within_tolerance_at_end}/{r.goals} | "
                     f"{r.falls} | {yes[r.robust]} | {r.hopping_goals}/{r.hop_goals} | {yes[r.hops]} | "
                     f"{r.mean_take_offs_per_s:.1f} | {r.mean_hops:.2f} | {100 * r.mean_hop_share:.0f} % | "
                     f"{100 * r.mean_high_freq:.0f} % | {r.mean_work_j:.0f} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("sweeps", nargs="+", type=Path)
    ap.add_argument("--runs", action="store_true", help="a row per run too")
    args = ap.parse_args(argv)
    table = pd.concat([heldout(d) for d in args.sweeps], ignore_index=True)
    print(arms_table(table))
    if args.runs:
        print()
        print(runs_table(table))
    return 0


if __name__ == "__main__":
    sys.exit(main())
