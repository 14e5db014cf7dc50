"""What a controller's gait looks like: how often the lamp leaves the floor, for how long, how high.

    python tools/gait.py CONTROLLER [--goals 0.15,0.3,0.5]

Simulates CONTROLLER (on the backend its file records) to each goal and prints one Markdown row
per goal: the take-offs of the base (the floor force on it going to zero) before it first comes
within the hit tolerance of the goal, per second of that approach; the longest time in the air;
how high the base rose above its start; and the final distance. Two controllers with the same
held-out figures can move quite differently: a few hops of a centimetre, or a buzz of thirty
tiny ones a second (docs/results.md, section 1, "The recipe").
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from luxogp.api import load_controller  # noqa: E402
from luxogp.errors import LuxoError  # noqa: E402


def gait(ctx, goal: float) -> dict[str, float]:
    """Take-offs before arrival (count and per second), longest airborne phase (s), rise (m), final distance (m)."""
    runner = ctx.runner([goal])
    force, x, z = [], [], []

    def on_step(k, world) -> None:
        s = world.read()
        force.append(s.floor_force)
        x.append(s.base_pos[0])
        z.append(s.base_pos[2])

    try:
        row = runner.run(ctx.controller.trees, [goal], on_step=on_step)[0]
    finally:
        runner.close()
    dt = ctx.sim.dt
    air = [f <= 0.0 for f in force]
    arrive = next((k for k, xk in enumerate(x) if abs(xk - x[0] - goal) < ctx.task.hit_tolerance), len(x))
    take_offs = sum(1 for k in range(1, arrive) if air[k] and not air[k - 1])
    longest = run = 0
    for a in air:
        run = run + 1 if a else 0
        longest = max(longest, run)
    final = float(row[ctx.layout.columns.index("final_distance")])
    return {"take_offs": take_offs, "per_s": take_offs / max(arrive * dt, dt), "approach_s": arrive * dt,
            "longest_air_s": longest * dt, "rise_m": max(z) - z[0], "final_m": final}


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
        print("| goal | take-offs before arriving | per second | longest in the air | base rose | final distance |")
        print("|---|---|---|---|---|---|")
        for goal in goals:
            g = gait(ctx, goal)
            print(f"| {goal:g} m | {g['take_offs']} in {g['approach_s']:.2f} s | {g['per_s']:.0f} | "
                  f"{1000 * g['longest_air_s']:.0f} ms | {1000 * g['rise_m']:.1f} mm | {100 * g['final_m']:.2f} cm |",
                  flush=True)
    except LuxoError as exc:
        print(f"gait: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
