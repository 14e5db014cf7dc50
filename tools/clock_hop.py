"""A hand-made hop for a character: a square-wave clock per joint, found by a small evolution strategy.

Evolution from random trees finds a buzz or a slide (docs/results.md, *The gait of the published
controllers*); a hop is a rhythm the joints keep together, and that is hard to stumble on.  This tool
searches a family of 9 numbers that always is one: every joint switches between two angles on one
clock, ``(ifltz (sin (+ phase (* w t))) low high)``, a shared frequency ``w`` and per joint a centre,
a half-swing and (but the first) a phase.  A (mu, lambda) evolution strategy on one long goal

1. first finds a rhythm that leaves the floor (any direction: hops counted, falls punished),
2. then, from there, one that carries the character forward in hops without falling,

and the tool writes the result *gated* by the goal distance: every joint holds its neutral angle once
the base is within ``--gate`` cm of the goal, so the hops stop at the X.  That file is a start for
evolution (``gp.start_from``; ``configs/lamp_hop_flight.yaml``), whose job is then to aim the hops.

A full-size hop carries the lamp about 12 cm, so where the last one lands is a lottery: within 1.5 cm
of the X on 8 to 13 of 20 goals, whatever the gate.  With ``--aim`` a third stage makes the hops
shrink as the X nears -- every joint's swing times ``k = min(1, s0 + goal_dist / reach)``, neutral
within ``stop`` cm -- the settle of an animator's last hops.  It chooses ``s0``, ``reach`` and
``stop`` on a grid (:data:`AIM_GRID`) by their ending within 1.5 cm of 20 goals set apart from the
held-out grid (:func:`aim_goals`), each cell scored with its neighbours so that the choice sits on a
plateau, not on a lucky cell.  ``--range`` makes the hop for another character's goals (the hopper's
0.10-0.40 m): the aim's goals, its reach and the written cases follow the range.

    python tools/clock_hop.py --out docs/results/clock_hop_lamp.sexp
    python tools/clock_hop.py --aim --out docs/results/clock_hop_lamp_aimed.sexp

For a task with a bearing (the goal in the plane), ``--template`` gives the settings, ``--fixed`` holds a joint
on a tree of its own instead of a clock (the swivel lamp's yaw on ``goal_bearing``: turn, then hop) and
``--bearings`` the bearings every goal is tried at, in the search and the aim alike:

    python tools/clock_hop.py --aim --character swivel_lamp --template docs/results/plane_flight_seed1.sexp \
        --fixed swivel=goal_bearing --bearings -45 0 45 --out docs/results/clock_hop_swivel_aimed.sexp

prints each generation's best, writes the controller and its cases on four goals beside it
(``clock_hop_lamp_cases.csv``, as a run's ``best_cases.csv``), and prints their gait.  The search is
seeded: the same arguments write the same file.
"""

from __future__ import annotations

import argparse
import itertools
import math
import re
import sys
from fractions import Fraction
from pathlib import Path

import numpy as np
import pandas as pd

from luxogp.api import load_controller, replay
from luxogp.character import load_character, resolve_character
from luxogp.config import FitnessConfig, TaskConfig, load_config
from luxogp.gp.controller import Controller
from luxogp.gp.io import parse_tree, read_controller, tree_line, write_controller
from luxogp.gp.sexpr import parse
from luxogp.pipeline.problem import controller_meta
from luxogp.results.folder import write_table
from luxogp.tasks import make_task

ROOT = Path(__file__).resolve().parents[1]
TEMPLATE = ROOT / "docs" / "results" / "recipe_seed3.sexp"  # the recipe's settings (MuJoCo, paced, a rest)
#: the goal range the hop is made for (m): the lamp's held-out grid, 0.05:0.60:20; ``--range`` for another
RANGE = (0.05, 0.6)
#: the written controller's cases, as shares of the range's far end
CASE_SHARES = (0.25, 0.5, 0.75, 1.0)
#: the aim's grid: the least share of the swing (s0), the distance (cm, for the lamp's range: it scales with
#: the far end) over which the swing grows back to full (reach), and the distance (cm) within which the joints
#: go neutral (stop)
AIM_GRID = {"s0": (0.65, 0.7, 0.75, 0.8), "reach": (30.0, 40.0, 50.0, 60.0), "stop": (1.0, 1.2, 1.4)}


def case_goals(far: float) -> tuple[float, ...]:
    """The written controller's cases: 0.15, 0.3, 0.45 and 0.6 m for the lamp."""
    return tuple(round(far * k, 4) for k in CASE_SHARES)


def aim_goals(near: float, far: float) -> tuple[float, ...]:
    """The goals the aim is chosen on: 20 across the range, set apart from its held-out grid's (for the lamp
    0.0625 ... 0.5875 m against 0.05 ... 0.60)."""
    inset = 0.0125 * (far - near) / (RANGE[1] - RANGE[0])
    return tuple(float(g) for g in np.round(np.linspace(near + inset, far - inset, 20), 4))


def aim_grid(far: float) -> dict[str, tuple[float, ...]]:
    """:data:`AIM_GRID` for a range ending at ``far``: the reach scaled with it."""
    scale = far / RANGE[1]
    return {**AIM_GRID, "reach": tuple(round(r * scale, 2) for r in AIM_GRID["reach"])}


def bounds(n_joints: int, share: float = 1.0, w: tuple[float, float] = (5.0, 14.0)) -> tuple[np.ndarray, np.ndarray]:
    """The search box: w (rad/s), then the first joint's half-swing A and centre B (degrees), then each other
    joint's A, B and phase (radians); the second joint swings up to 60 degrees, the later ones up to 70.
    ``share`` scales the angles (``--box``: a lighter character that every full swing throws over)."""
    low, high = [w[0], 0.0, -30.0 * share], [w[1], 40.0 * share, 30.0 * share]
    for j in range(1, n_joints):
        low += [0.0, -40.0 * share, 0.0]
        high += [(60.0 if j == 1 else 70.0) * share, 40.0 * share, 6.28]
    return np.array(low), np.array(high)


def clock_trees(x: np.ndarray) -> list[str]:
    w, values = float(x[0]), [float(v) for v in x[1:]]

    def tree(a: float, b: float, p: float) -> str:
        return f"(ifltz (sin (+ {p:.3f} (* {w:.3f} t))) {b - a:.3f} {b + a:.3f})"

    trees = [tree(values[0], values[1], 0.0)]
    for j in range(2, len(values), 3):
        trees.append(tree(*values[j:j + 3]))
    return trees


def aimed_tree(tree: str, s0: float, reach: float, stop: float, signed: bool = False) -> str:
    """One clock tree with its swing scaled by ``k = min(1, s0 + goal_dist / reach)`` and neutral within ``stop``
    cm of the X; ``signed``: neutral once within ``stop`` cm *or past the X* (the distance gate starts the clock
    again after an overshoot)."""
    k = swing_scale(s0, reach)
    clock, low, high = tree.removeprefix("(ifltz ").removesuffix(")").rsplit(" ", 2)
    b, a = (float(low) + float(high)) / 2, (float(high) - float(low)) / 2
    return stopped(f"(ifltz {clock} (- {b:.3f} (* {a:.3f} {k})) (+ {b:.3f} (* {a:.3f} {k})))", stop, signed)


def swing_scale(s0: float, reach: float) -> str:
    """The aim's share of the swing, ``k = min(1, s0 + goal_dist / reach)``, as a tree."""
    return f"(ifltz (- goal_dist {reach * (1 - s0):g}) (+ {s0:g} (% goal_dist {reach:g})) 1)"


def stopped(gait: str, stop: float, signed: bool = False) -> str:
    """A joint's tree held neutral within ``stop`` cm of the X (``signed``: or past it)."""
    return f"(ifltz (+ px {stop:g}) {gait} 0)" if signed else f"(ifltz (- goal_dist {stop:g}) 0 {gait})"


def aimed_trees(x: np.ndarray, s0: float, reach: float, stop: float) -> list[str]:
    """The clock with every swing scaled by ``k = min(1, s0 + goal_dist / reach)``, neutral within ``stop`` cm."""
    return [aimed_tree(tree, s0, reach, stop) for tree in clock_trees(x)]


def plateau(score: dict, grid: list) -> tuple:
    """The grid cell whose neighbourhood (itself and the cells one step away on each axis) scores best on
    average, itself breaking a tie, then grid order: a choice on a plateau, not on a lucky cell."""
    def neighbourhood(cell) -> float:
        near = [cell]
        for i, values in enumerate(grid):
            j = values.index(cell[i])
            near += [cell[:i] + (values[k],) + cell[i + 1:] for k in (j - 1, j + 1) if 0 <= k < len(values)]
        return sum(score[c] for c in near) / len(near)

    best = max(score, key=lambda c: (neighbourhood(c), score[c]))
    return best, neighbourhood(best)


def clock_of(path: Path, joints: list[str]) -> np.ndarray:
    """The clock (w, then each joint's half-swing, centre and, but the first, phase) of a file this tool wrote,
    read back from the trees of ``joints``: the gated clock's two angles, or the aimed clock's centre and swing."""
    ctl = read_controller(path)
    lines = dict(zip(ctl.joints, (tree_line(t) for t in ctl.trees), strict=True))
    x: list[float] = []
    for j, joint in enumerate(joints):
        line = lines[joint]
        found = re.search(r"\(sin \(\+ ([-\d.e]+) \(\* ([-\d.e]+) t\)\)\)", line)
        aimed = re.search(r"\(- ([-\d.e]+) \(\* ([-\d.e]+) ", line)
        if found is None:
            raise SystemExit(f"--clock: {path}: joint {joint}'s tree is not one of this tool's clocks")
        phase, w = float(found.group(1)), float(found.group(2))
        if aimed is not None:
            b, a = float(aimed.group(1)), float(aimed.group(2))
        else:
            low, high = (float(v) for v in line.rstrip(")").split()[-2:])
            b, a = (low + high) / 2, (high - low) / 2
        x += ([w] if j == 0 else []) + [a, b] + ([phase] if j else [])
    return np.array(x)


def aim(x: np.ndarray, template: Template, backend: str | None,
        goal_range: tuple[float, float] = RANGE) -> tuple[float, float, float]:
    """Stage 3: the grid cell (s0, reach, stop) whose neighbourhood ends within 1.5 cm of the most goals."""
    grid = aim_grid(goal_range[1])
    cells = list(itertools.product(*grid.values()))
    score = {}
    for cell in cells:
        ctx = load_controller(template.controller(aimed_trees(x, *cell)), base_dir=template.base_dir,
                              backend=backend)
        d = replay(ctx, template.goals(aim_goals(*goal_range)))
        on = int((d.final_distance <= 0.015).sum())
        score[cell] = (on - 3 * int(d.fall.sum())) * 20 / len(d)  # per 20 goals, whatever the bearings
        print(f"  s0 {cell[0]:g}, reach {cell[1]:g} cm, stop {cell[2]:g} cm: {on}/{len(d)} within 1.5 cm, "
              f"mean {100 * d.final_distance.mean():.2f} cm, {int(d.fall.sum())} falls", flush=True)
    best, near = plateau(score, list(grid.values()))
    print(f"  chosen: s0 {best[0]:g}, reach {best[1]:g} cm, stop {best[2]:g} cm "
          f"(neighbourhood {near:.2f}, itself {score[best]})")
    return best


class Template:
    """The settings a clock is simulated with (the recipe's: MuJoCo, paced, a rest window), for a character."""

    def __init__(self, character: str, path: Path = TEMPLATE, fixed: dict[str, str] | None = None,
                 bearings: tuple[float, ...] = ()) -> None:
        self.base_dir = path.parent
        ch = load_character(resolve_character(character, self.base_dir))
        self.character = character
        self.joints = ch.actuated
        if path.suffix in (".yaml", ".yml"):  # a run config: the settings of the run the clock is to start
            config = load_config(path)
            self.meta = controller_meta(config, character, ch, (None, None), str(path))
            self.terminals = make_task(ch, config.task, config.fitness).terminals
        else:  # a controller file's settings, for its own character or another
            base = read_controller(path)
            self.meta, self.terminals = base.meta, base.terminals
            if character != base.meta["character"]:
                self.meta = {**base.meta, "character": character, "character_digest": ch.digest}
                task = TaskConfig.model_validate(base.meta["task"])
                self.terminals = make_task(ch, task, FitnessConfig.model_validate(base.meta["fitness"])).terminals
        dt = float(Fraction(str(self.meta["sim"]["dt"])))
        if ch.max_dt is not None and dt > ch.max_dt:  # the character's springs need a shorter step
            self.meta = {**self.meta, "sim": {**self.meta["sim"], "dt": ch.max_dt}}
        self.fixed = dict(fixed or {})
        unknown = sorted(set(self.fixed) - set(self.joints))
        if unknown:
            raise SystemExit(f"--fixed: {', '.join(unknown)} not among {character}'s joints ({', '.join(self.joints)})")
        self.clocked = [j for j in self.joints if j not in self.fixed]  # the joints the clock drives
        self.bearings = tuple(bearings)

    def goals(self, distances) -> list:
        """Each distance at every bearing (or alone, for a task without one)."""
        return [(d, b) for d in distances for b in self.bearings] if self.bearings else list(distances)

    def controller(self, trees: list[str]) -> Controller:
        """The controller of the clocked joints' trees, the fixed joints' own trees in their places."""
        clocked = iter(trees)
        trees = [self.fixed[j] if j in self.fixed else next(clocked) for j in self.joints]
        tokens = tuple(tuple(parse_tree(parse(t)[0], set(self.terminals))) for t in trees)
        return Controller(tuple(self.joints), tuple(self.terminals), tokens, dict(self.meta))


def gait(trees: list[str], template: Template, goal: float, backend: str | None) -> pd.DataFrame:
    """The gait on the goal, a row per bearing (one row for a task without one)."""
    ctx = load_controller(template.controller(trees), base_dir=template.base_dir, backend=backend)
    return replay(ctx, template.goals([goal]), gait=True)


def score_any(r, goal: float) -> float:
    """Stage 1: leave the floor, whichever way."""
    return (0 if r.fall else 1) * (r.hop_share * max(goal - r.final_distance, 0) * 10 + min(r.hops, 6) * 0.2) \
        - r.fall - 0.05 * max(0.0, r.take_offs_per_s - 3)


def score_forward(r, goal: float) -> float:
    """Stage 2: forward, in hops, standing."""
    travel = goal - r.final_distance
    return (0 if r.fall else 1) * (r.hop_share * max(travel, 0) * 10 + (min(r.hops, 6) * 0.1 if travel > 0 else 0)
                                   + max(travel, -0.2)) - r.fall - 0.05 * max(0.0, r.take_offs_per_s - 3)


def score_all(score, rows: pd.DataFrame, goal: float) -> float:
    """A score over the bearings: their mean, so a clock that hops at every bearing wins."""
    return float(np.mean([score(r, goal) for r in rows.itertuples()]))


def worst(score, rows: pd.DataFrame, goal: float):
    """The row to report: the bearing scored lowest."""
    return min(rows.itertuples(), key=lambda r: score(r, goal))


def search(rng, start, sigma, generations, score, template, goal, backend, lam=12, mu=4, box=1.0):
    low, high = bounds(len(template.clocked), box)
    mean = start
    best = (-math.inf, None, None)
    for g in range(generations):
        xs = np.clip(mean + sigma * (high - low) * rng.standard_normal((lam, len(low))), low, high)
        rows = [gait(clock_trees(x), template, goal, backend) for x in xs]
        scores = [score_all(score, r, goal) for r in rows]
        rows = [worst(score, r, goal) for r in rows]
        order = np.argsort([-s for s in scores])
        if scores[order[0]] > best[0]:
            best = (scores[order[0]], xs[order[0]], rows[order[0]])
        mean = xs[order[:mu]].mean(axis=0)
        sigma *= 0.93
        r = best[2]
        print(f"  generation {g:2d}: best {best[0]:.3f} (travel {goal - r.final_distance:+.3f} m, "
              f"{r.hops:.0f} hops, {r.hop_share:.0%} in hops, fall {r.fall:.0f})", flush=True)
    return best[1]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, required=True, help="controller file to write")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--range", type=float, nargs=2, default=RANGE, metavar=("NEAR", "FAR"),
                    help="the goals the hop is made for, in metres (default: the lamp's, 0.05 0.6): the aim is "
                         "chosen on 20 of them and the cases written at four")
    ap.add_argument("--goal", type=float, default=None,
                    help="the long goal the search hops to (m; default: the range's far end)")
    ap.add_argument("--gate", type=float, default=5.0, help="cm from the goal where the hops stop")
    ap.add_argument("--generations", type=int, nargs=2, default=(30, 40), metavar=("FIRST", "SECOND"))
    ap.add_argument("--backend", default=None, help="physics backend (default: the template's, MuJoCo)")
    ap.add_argument("--character", default="lamp", help="a character's name or folder (default: the lamp)")
    ap.add_argument("--aim", action="store_true", help="a third stage: the hops shrink as the X nears")
    ap.add_argument("--template", type=Path, default=TEMPLATE,
                    help="a controller file or a run config whose settings (task, simulation, fitness) the clock "
                         "is tried with")
    ap.add_argument("--fixed", action="append", default=[], metavar="JOINT=TREE",
                    help="hold a joint on a tree of its own instead of a clock (e.g. swivel=goal_bearing)")
    ap.add_argument("--bearings", type=float, nargs="+", default=(), metavar="DEG",
                    help="for a task with a bearing: try every goal at these bearings")
    ap.add_argument("--box", type=float, default=1.0, metavar="SHARE",
                    help="scale the search box's angles (default 1: the lamp's; less for a character that "
                         "full swings throw over)")
    ap.add_argument("--clock", type=Path, default=None,
                    help="take the clock of a file this tool wrote instead of searching one (stages 1 and 2)")
    args = ap.parse_args(argv)
    goal_range = tuple(args.range)
    if not 0 < goal_range[0] < goal_range[1] <= 10:
        raise SystemExit("--range: give NEAR < FAR, in metres (0-10)")
    args.goal = goal_range[1] if args.goal is None else args.goal
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fixed = dict(f.split("=", 1) for f in args.fixed if "=" in f)
    if len(fixed) != len(args.fixed):
        raise SystemExit("--fixed: give JOINT=TREE")
    template = Template(args.character, args.template, fixed, tuple(args.bearings))
    if not 0 < args.box <= 2:
        raise SystemExit("--box: give a share of the lamp's box, 0-2")
    low, high = bounds(len(template.clocked), args.box)
    if args.clock is not None:
        x = clock_of(args.clock, template.clocked)
        origin = {"run": "tools/clock_hop.py", "clock": str(args.clock)}
    else:
        rng = np.random.default_rng(args.seed)
        print("stage 1: a rhythm that leaves the floor")
        x = search(rng, rng.uniform(low, high), 0.3, args.generations[0], score_any, template, args.goal,
                   args.backend, box=args.box)
        print("stage 2: forward, in hops")
        # stage 2 draws from a stream of its own, seeded alike
        x = search(np.random.default_rng(args.seed), x, 0.2, args.generations[1], score_forward, template,
                   args.goal, args.backend, box=args.box)
        origin = {"run": "tools/clock_hop.py", "seed": args.seed, "goal": args.goal}
        if args.box != 1.0:
            origin["box"] = args.box
    if goal_range != RANGE:
        origin["range"] = " ".join(f"{g:g}" for g in goal_range)
    if fixed:
        origin["fixed"] = " ".join(f"{j}={t}" for j, t in fixed.items())
    if args.bearings:
        origin["bearings"] = " ".join(f"{b:g}" for b in args.bearings)
    if args.aim:
        print("stage 3: aim, the hops shrinking as the X nears")
        s0, reach, stop = aim(x, template, args.backend, goal_range)
        trees = aimed_trees(x, s0, reach, stop)
        origin |= {"s0": s0, "reach": reach, "stop": stop}
    else:
        trees = [f"(ifltz (- goal_dist {args.gate:g}) 0 {t})" for t in clock_trees(x)]
        origin["gate"] = args.gate
    ctl = template.controller(trees)
    ctl.meta["origin"] = origin
    write_controller(ctl, args.out)
    # its cases beside it, as a run's best_cases.csv (the published controllers replay theirs bit for bit)
    cases = replay(load_controller(args.out), template.goals(case_goals(goal_range[1])), gait=True)
    table = write_table(cases, args.out.with_name(f"{args.out.stem}_cases.csv"))
    print(f"wrote {args.out} and {table}")
    for r in cases.itertuples():
        print(f"  goal {r.goal:.2f} m: final distance {100 * r.final_distance:.1f} cm, {r.hops:.0f} hops, "
              f"{r.hop_share:.0%} of the travel in hops, {r.take_offs_per_s:.1f} take-offs a second, "
              f"fall {r.fall:.0f}")  # NaN where a case failed (the gait cannot be measured)
    return 0


if __name__ == "__main__":
    sys.exit(main())
