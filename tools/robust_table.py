"""The robust fraction of each arm of one or more evaluated sweeps, against a baseline, as Markdown.

    python tools/robust_table.py SWEEP_DIR [SWEEP_DIR ...] \
        [--baseline docs/results/sweeps/table1_vs_tuned --baseline-value lamp_hop_tuned.yaml]

Each SWEEP_DIR needs ``heldout.csv`` (``luxogp evaluate SWEEP_DIR``) and ``summary.csv``.
Per arm (sweep value): seeds, robust controllers with the 95 % Wilson interval, Fisher's exact
p against the baseline arm, the median held-out mean error, end-of-case count and falls, the
median simulations spent (fitness cases, and simulated seconds where the runs kept their
evaluation journal: ``simulated_s``), the generation of the last improvement, and the distinct fraction of
the final population. The robustness rule is ``luxogp.analysis.evaluate.is_robust``,
re-applied to every row, so tables written before the rule changed read the same way.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from luxogp.analysis.evaluate import is_robust, robust_rule  # noqa: E402
from luxogp.analysis.stats import fisher_p, wilson_interval  # noqa: E402


def arms(sweep_dir: Path) -> pd.DataFrame:
    """One row per run: held-out summary, robust flag, and from the run logs the budget and diversity."""
    held = pd.read_csv(sweep_dir / "heldout.csv")
    held["robust"] = [is_robust(row) for row in held.to_dict("records")]
    held["sweep"] = sweep_dir.name
    summary = sweep_dir / "summary.csv"
    if summary.is_file():
        known = pd.read_csv(summary, nrows=0).columns
        extra = pd.read_csv(summary)[["value", "seed", "simulated", *[c for c in ("simulations", "simulated_s",
                                                                                  "last_improvement") if c in known]]]
        held = held.merge(extra, on=["value", "seed"], how="left")
    runs = sweep_dir / "runs.csv"
    if runs.is_file():
        log = pd.read_csv(runs)
        if "distinct" in log:
            last = log.sort_values("generation").groupby(["value", "seed"]).tail(1)[["value", "seed", "distinct"]]
            held = held.merge(last, on=["value", "seed"], how="left")
    held["value"] = held["value"].astype(str)
    return held


def _median(frame: pd.DataFrame, column: str, fmt: str) -> str:
    if column not in frame or frame[column].isna().all():
        return "–"
    return fmt.format(frame[column].median())


def table(rows: pd.DataFrame, baseline: pd.DataFrame | None) -> str:
    lines = ["| arm | seeds | robust | 95 % Wilson | Fisher p vs baseline | held-out mean error (median) "
             "| ending within 1.5 cm (median of 20) | falls (median) | individuals simulated (median) "
             "| fitness cases simulated (median) | simulated time (median) | last improvement (median generation) "
             "| distinct at the end |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    groups = [("baseline: " + baseline["value"].iloc[0], baseline)] if baseline is not None else []
    groups += [(f"{sweep}: {value}", group) for (sweep, value), group in rows.groupby(["sweep", "value"], sort=False)]
    for name, group in groups:
        n, k = len(group), int(group["robust"].sum())
        low, high = wilson_interval(k, n)
        p = "–"
        if baseline is not None and group is not baseline:
            p = f"{fisher_p(k, n, int(baseline['robust'].sum()), len(baseline)):.3f}"
        lines.append(f"| {name} | {n} | {k}/{n} | {low:.0%}–{high:.0%} | {p} "
                     f"| {_median(group.assign(cm=100 * group['mean_final_error_m']), 'cm', '{:.2f}')} cm "
                     f"| {_median(group, 'within_tolerance_at_end', '{:g}')} | {_median(group, 'falls', '{:g}')} "
                     f"| {_median(group, 'simulated', '{:,.0f}')} | {_median(group, 'simulations', '{:,.0f}')} "
                     f"| {_median(group, 'simulated_s', '{:,.0f} s')} | {_median(group, 'last_improvement', '{:g}')} "
                     f"| {_median(group, 'distinct', '{:.2f}')} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweeps", nargs="+", type=Path)
    parser.add_argument("--baseline", type=Path, help="an evaluated sweep folder holding the baseline arm")
    parser.add_argument("--baseline-value", help="the baseline arm's value in that sweep")
    args = parser.parse_args(argv)
    rows = pd.concat([arms(d) for d in args.sweeps], ignore_index=True)
    baseline = None
    if args.baseline:
        base = arms(args.baseline)
        baseline = base[base["value"] == args.baseline_value] if args.baseline_value else base
        if baseline.empty:
            print(f"{args.baseline}: no arm {args.baseline_value!r}", file=sys.stderr)
            return 2
    print(table(rows, baseline))
    print(f"\nrobust: {robust_rule()}, on {int(rows['goals'].iloc[0])} held-out goals")
    return 0


if __name__ == "__main__":
    sys.exit(main())
