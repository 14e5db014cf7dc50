"""What it costs to start every pybullet case from exactly the same state, measured side by side.

    python tools/bench_reset.py [--sims N] [--duration S] [CHARACTER ...]

For each character (every available one, and the test plugin's ``strider``, by default), the
same seeded random controllers on the same goals, three ways, interleaved so that the machine's
load falls on all of them alike:

  * restore: ``restoreState`` of the settled state (what a character of one primitive shape a
    link gets);
  * complete: contacts dropped, the loaded state restored, the settling run again (what a
    character with a link of several collision shapes, or a mesh, gets);
  * fresh world: a new pybullet client per case (connect, load the URDF, settle).

It prints ms per case and the ratios to restore, and which way the character gets.
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from pathlib import Path

from deap import gp

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "plugins"))  # the test plugin's strider

from luxogp.character import available_characters, load_character, resolve_character  # noqa: E402
from luxogp.config import FitnessConfig, SimConfig, TaskConfig  # noqa: E402
from luxogp.gp import make_pset  # noqa: E402
from luxogp.gp.controller import controller_code  # noqa: E402
from luxogp.gp.rng import stream  # noqa: E402
from luxogp.gp.tree import from_deap  # noqa: E402
from luxogp.search.parallel import CaseRunner, EvalSpec  # noqa: E402
from luxogp.sim import simulate  # noqa: E402
from luxogp.sim.program import build_program  # noqa: E402
from luxogp.sim.pybullet_backend import PyBulletWorld  # noqa: E402

GOALS = (0.15, 0.3, 0.45)
STRIDER = ROOT / "tests" / "plugins" / "luxogp_testplugin" / "strider"


def controllers(terminals, n_joints: int, n: int, seed: int = 11):
    pset = make_pset(terminals)
    with stream(random.Random(seed)):
        return [tuple(tuple(from_deap(gp.PrimitiveTree(gp.genHalfAndHalf(pset, 2, 5)))) for _ in range(n_joints))
                for _ in range(n)]


def timed(fn) -> float:
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def measure(character: str, sims: int, duration: float, rounds: int = 3) -> dict[str, float]:
    sidecar = resolve_character(character) if not Path(character).exists() else Path(character)
    spec = EvalSpec(str(resolve_character(str(sidecar))), SimConfig(), TaskConfig(duration=duration),
                    FitnessConfig(), GOALS)
    runner = CaseRunner(spec)
    ch, world, task = load_character(sidecar), runner.world, runner.task
    trees = controllers(task.terminals, ch.n_joints, max(1, sims // len(GOALS)))
    codes = [controller_code(t, task.terminals) for t in trees]
    programs = [build_program(world, code, task) for code in codes]
    natural = world.complete_reset

    def cases(way: str) -> None:
        for code, program in zip(codes, programs):
            for goal in GOALS:
                episode = task.episode(goal)
                if way == "fresh":
                    fresh = PyBulletWorld(ch, spec.sim)
                    try:
                        simulate(fresh, build_program(fresh, code, task), episode,
                                 episode.case_time)
                    finally:
                        fresh.close()
                else:
                    world.complete_reset = way == "complete"
                    simulate(world, program, episode, episode.case_time)

    best = {"restore": float("inf"), "complete": float("inf"), "fresh": float("inf")}
    try:
        for _ in range(rounds):
            for way in best:
                best[way] = min(best[way], timed(lambda w=way: cases(w)))
    finally:
        runner.close()
    n = len(programs) * len(GOALS)
    return {"natural": "complete" if natural else "restore", **{k: 1000 * v / n for k, v in best.items()}}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("characters", nargs="*", help="names or folders (default: all, and the strider)")
    parser.add_argument("--sims", type=int, default=30, help="cases per way and round (default 30)")
    parser.add_argument("--duration", type=float, default=3.0, help="allotment per case, s (default 3)")
    args = parser.parse_args()
    names = args.characters or [*available_characters(), str(STRIDER)]
    print(f"{'character':<14} {'gets':<9} {'restore':>9} {'complete':>9} {'fresh':>9} "
          f"{'complete/restore':>17} {'fresh/restore':>14}   (ms per {args.duration:g} s case, best of 3)")
    for name in names:
        f = measure(name, args.sims, args.duration)
        print(f"{Path(name).name:<14} {f['natural']:<9} {f['restore']:9.2f} {f['complete']:9.2f} {f['fresh']:9.2f} "
              f"{f['complete'] / f['restore']:17.2f} {f['fresh'] / f['restore']:14.2f}")


if __name__ == "__main__":
    main()
