"""How far a population's landings move when the goal moves by a hair, on each backend.

    python tools/goal_sensitivity.py RUN_DIR [--individuals 30] [--goals 0.15,0.27,0.42,0.55]
                                     [--eps 1e-6] [--backends pybullet,mujoco]

Takes the first N individuals of the run's last checkpointed population, simulates each on
the goals and on the goals scaled by 1 + eps, on every backend named (pybullet and MuJoCo by
default), and prints one Markdown row per backend: how many cases' final distance moved by
more than 1 mm and more than 1 cm, and the median move. The same trees on both engines: a
high count says the outcome of a case is a chaotic function of its state there (a landing
decided by the order of contacts), which makes the fitness landscape rugged for evolution
(docs/results.md, section 1, "The recipe").
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from luxogp.character import resolve_character  # noqa: E402
from luxogp.config import load_config  # noqa: E402
from luxogp.errors import LuxoError  # noqa: E402
from luxogp.gp.io import parse_tree  # noqa: E402
from luxogp.gp.sexpr import parse  # noqa: E402
from luxogp.results.checkpoint import read_checkpoint  # noqa: E402
from luxogp.search.parallel import CaseRunner, EvalSpec  # noqa: E402


def population(run_dir: Path, terminals: set[str], n: int) -> list[tuple]:
    """The first ``n`` individuals of the last checkpointed population, through the strict parser."""
    ck = read_checkpoint(run_dir)
    out = []
    try:
        for ind in ck.doc["population"][:n]:
            out.append(tuple(tuple(parse_tree(parse(text)[0], terminals)) for text in ind))
    except (KeyError, TypeError, IndexError, ValueError) as exc:
        raise LuxoError(f"its population cannot be read ({exc})", ck.path) from None
    if not out:
        raise LuxoError("holds no population", ck.path)
    return out


def moves(runner: CaseRunner, trees_list: list[tuple], goals: list[float], eps: float) -> list[float]:
    """|final distance at goal (1 + eps) - at goal|, m, for every individual and goal (failed cases left out)."""
    col = runner.task.layout.columns.index("final_distance")
    out = []
    for trees in trees_list:
        a = runner.run(trees, goals)[:, col]
        b = runner.run(trees, [g * (1.0 + eps) for g in goals])[:, col]
        out += [abs(float(y) - float(x)) for x, y in zip(a, b) if x == x and y == y]
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=Path)
    parser.add_argument("--individuals", type=int, default=30)
    parser.add_argument("--goals", default="0.15,0.27,0.42,0.55", help="goal distances, m, comma-separated")
    parser.add_argument("--eps", type=float, default=1e-6, help="relative move of the goals (default 1e-6)")
    parser.add_argument("--backends", default="pybullet,mujoco")
    args = parser.parse_args(argv)
    try:
        configs = {b: load_config(args.run_dir / "config.yaml", overrides={"sim.backend": b})
                   for b in args.backends.split(",")}
        try:
            goals = [float(g) for g in args.goals.split(",")]
        except ValueError:
            raise LuxoError(f"--goals must be distances separated by commas, not {args.goals!r}") from None
        if args.individuals < 1 or not 0 < args.eps < 0.01:
            raise LuxoError("--individuals must be at least 1 and --eps in (0, 0.01)")
        print(f"{args.run_dir}: the first {args.individuals} of the last population, "
              f"goals {goals} and x (1 + {args.eps:g})")
        print("| backend | cases | moved > 1 mm | moved > 1 cm | median move |")
        print("|---|---|---|---|---|")
        trees = None  # read once: the terminals are the task's, the same on every backend
        for backend, c in configs.items():
            runner = CaseRunner(EvalSpec(str(resolve_character(c.character)), c.sim, c.task, c.fitness, tuple(goals)))
            try:
                trees = trees or population(args.run_dir, set(runner.task.terminals), args.individuals)
                d = moves(runner, trees, goals, args.eps)
            finally:
                runner.close()
            n = len(d)
            print(f"| {backend} | {n} | {sum(x > 0.001 for x in d) / n:.0%} | {sum(x > 0.01 for x in d) / n:.0%} "
                  f"| {100 * statistics.median(d):.2g} cm |", flush=True)
    except LuxoError as exc:
        print(f"goal_sensitivity: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
