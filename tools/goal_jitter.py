"""A controller's held-out figures when the goals move by a hair: is its verdict a property of it?

    python tools/goal_jitter.py CONTROLLER [--goals 0.05:0.60:20] [--eps 1e-6] [--repeats 6]

Evaluates CONTROLLER (as ``luxogp evaluate`` does) on the goals, then on the goals scaled by
1 + k * eps for k = 1 .. repeats - 1 (1e-6: a micrometre at a metre), and prints one Markdown
row per set (mean, median and max final error, goals ending within the hit tolerance, falls,
robust) and how many of the sets meet the target. A controller whose dynamics are smooth in
the goal gives nearly the same row every time; one that switches on the sign of a sensor near
a contact can end centimetres apart, and then a single evaluation says little about it.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from luxogp.analysis.evaluate import evaluate, is_robust, parse_goals  # noqa: E402
from luxogp.api import load_controller  # noqa: E402
from luxogp.errors import LuxoError  # noqa: E402


def jittered(goals: list[float], k: int, eps: float) -> list[float]:
    return [float(g * (1.0 + k * eps)) for g in goals]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("controller")
    parser.add_argument("--goals", default="0.05:0.60:20")
    parser.add_argument("--eps", type=float, default=1e-6, help="relative step of the goals (default 1e-6)")
    parser.add_argument("--repeats", type=int, default=6, help="sets of goals, the unmoved one included")
    args = parser.parse_args(argv)
    try:
        ctx = load_controller(args.controller)
        goals = parse_goals(args.goals)
        if not all(isinstance(g, float) for g in goals):
            raise LuxoError("goal_jitter moves goal distances: give --goals as distances", args.controller)
        if args.repeats < 1 or not 0 < args.eps < 0.01:
            raise LuxoError("--repeats must be at least 1 and --eps in (0, 0.01)")
        print(f"| goals x | mean / median / max final error | within {100 * ctx.task.hit_tolerance:g} cm at the end "
              "| falls | robust |")
        print("|---|---|---|---|---|")
        robust = 0
        for k in range(args.repeats):
            s = evaluate(ctx, jittered(goals, k, args.eps)).summary
            robust += is_robust(s)
            print(f"| 1 + {k} x {args.eps:g} | {100 * s['mean_final_error_m']:.2f} / "
                  f"{100 * s['median_final_error_m']:.2f} / {100 * s['max_final_error_m']:.2f} cm | "
                  f"{s['within_tolerance_at_end']}/{s['goals']} | {s['falls']} | {'yes' if is_robust(s) else 'no'} |",
                  flush=True)
        print(f"\nrobust on {robust} of {args.repeats} sets of goals")
    except LuxoError as exc:
        print(f"goal_jitter: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
