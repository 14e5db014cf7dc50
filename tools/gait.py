"""What a controller's gait looks like: take-offs, flights, hops, smoothness and effort, goal by goal.

    python tools/gait.py CONTROLLER [--goals 0.15,0.3,0.5]

A thin shell over :mod:`luxogp.analysis.gait` (the figures ``luxogp evaluate`` reports and
``best_cases.csv`` records): one Markdown row per goal, simulated on the backend the controller
file records. Two controllers with the same held-out errors can move quite differently: two hops
of 10 cm, or a buzz of thirty tiny ones a second (docs/results.md, section 1, "The recipe").
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from luxogp.api import load_controller, replay  # noqa: E402
from luxogp.errors import LuxoError  # noqa: E402


def gait(ctx, goal: float) -> dict[str, float]:
    """The gait figures of the case to ``goal`` (:data:`luxogp.analysis.gait.GAIT_COLUMNS`) and its final distance."""
    return replay(ctx, [goal], gait=True).iloc[0].to_dict()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("controller")
    parser.add_argument("--goals", default="0.15,0.3,0.5", help="goal distances, m, comma-separated")
    args = parser.parse_args(argv)
    try:
        try:
            goals = [float(g) for g in args.goals.split(",")]
        except ValueError:
            raise LuxoError(f"--goals must be distances separated by commas, not {args.goals!r}") from None
        ctx = load_controller(args.controller)
        print("| goal | take-offs a second | flights | hops | longest flight | highest | travel in hops "
              "| motion above 8 Hz | work | final distance |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for goal in goals:
            g = gait(ctx, goal)
            print(f"| {goal:g} m | {g['take_offs_per_s']:.1f} | {g['flights']:.0f} | {g['hops']:.0f} | "
                  f"{1000 * g['longest_flight_s']:.0f} ms | {100 * g['highest_flight_m']:.1f} cm | "
                  f"{g['hop_share']:.0%} | {g['high_freq']:.0%} | {g['work_j']:.1f} J | "
                  f"{100 * g['final_distance']:.2f} cm |", flush=True)
    except LuxoError as exc:
        print(f"gait: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
