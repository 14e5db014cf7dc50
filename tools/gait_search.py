"""A hand-made gait for a character the lamp's clock search cannot serve: the hopper, the stool, the inchworm, Solo.

``tools/clock_hop.py`` searches square-wave clocks with a score that is flat for every candidate that falls, so
a character whose clocks all fall at first (the hopper somersaults forward, the stool tips over) never climbs
out.  This tool keeps its family of clocks, ``(ifltz (sin (+ phase (* w t))) low high)`` per joint on one
frequency, and changes what the search sees:

* **a graded fall**: a candidate that falls at ``t_fall`` of ``T`` seconds scores ``-1 + 0.5 t_fall / T`` plus
  0.2 x the distance it had made (at most 0.3 m), read from a trace of every step, so surviving longer is
  progress; one that stands scores its travel up to ``speed x T``, less an overshoot and any sideways drift, and
  with ``--hops`` the travel made in hops (flights of 0.1 s, 1.5 cm up) on top;
* **tied joints** (``--tie 0 0 1 1``: the stool's left and right hips on one clock each), so a bound does not
  drift sideways;
* **a signed stop**: the aimed gait holds every joint neutral once the character is within ``stop`` cm of the
  goal *or past it*, ``(ifltz (+ px stop) GAIT 0)``, where the distance gate of ``clock_hop.py`` would start
  again after an overshoot;
* **an aim grid scored on the whole verdict**: goals ending within 1.5 cm, less 3 a fall, less one a goal of
  15 cm or more that does not hop, less half the mean error beyond 2.5 cm; the cell chosen with its neighbours;
* **a refinement** of the clock and the aim together on the aim's goals (``refine``).

Each step is seeded and repeatable. The four published gaits (``docs/results/gait_*.sexp``; the best of
seeds 1, 4-7 for the hopper, 1-4 for the stool, 11-13 for the inchworm and 1-5 for Solo, searched as below)::

    python tools/gait_search.py search --character hopper --goal 0.4 --box 0.4 --hops --speed 0.12 \
        --seeds 6 --generations 60 --out runs/gaits/hopper.json
    python tools/gait_search.py aim --character hopper --clock runs/gaits/hopper.json:0 --range 0.10 0.40 \
        --distance-gate --hop-weight 0 --out docs/results/gait_hopper.sexp

    python tools/gait_search.py search --character stool --tie 0 0 1 1 --goal 0.25 --hops --speed 0.1 \
        --seeds 3 --generations 40 --out runs/gaits/stool.json
    python tools/gait_search.py aim --character stool --tie 0 0 1 1 --clock runs/gaits/stool.json:0 \
        --range 0.05 0.25 --s0 0.5 0.6 0.7 0.85 1.0 --reach 12.5 25 --stop 0.5 1 1.5 2 2.5 3 \
        --out runs/gaits/stool_aim.sexp        # chooses s0 1, reach 12.5 cm, stop 2.5 cm
    python tools/gait_search.py refine --character stool --tie 0 0 1 1 --clock runs/gaits/stool.json:0 \
        --aim 1.0 12.5 2.5 --range 0.05 0.25 --generations 14 --out docs/results/gait_stool.sexp

    python tools/gait_search.py search --character inchworm --goal 0.16 --w 3 12 --hops --speed 0.05 \
        --seeds 13 --generations 30 --out runs/gaits/inchworm.json
    python tools/gait_search.py aim --character inchworm --clock runs/gaits/inchworm.json:0 --range 0.04 0.16 \
        --s0 0.6 0.8 1.0 --reach 8 16 --stop 0.5 1 2 3 --out docs/results/gait_inchworm.sexp

    python tools/gait_search.py search --character solo --tie 0 0 1 1 2 2 3 3 --goal 0.5 --hops --speed 0.12 \
        --seeds 1 2 3 4 5 --generations 40 --out runs/gaits/solo.json
    python tools/gait_search.py aim --character solo --tie 0 0 1 1 2 2 3 3 --clock runs/gaits/solo.json:0 \
        --range 0.10 0.50 --s0 0.5 0.7 0.85 1.0 --stop 0.5 1 1.5 2.5 4 --out docs/results/gait_solo.sexp

A humanoid needs balance: ``--family biped`` searches a two-footed hop whose ankles and hips also follow the
base's tilt (the attitude terminals, so ``--template`` must give them). For the G1 it finds bounces that stand
for the whole case, the first G1 motion that does not fall, but that travel mostly with the feet on the floor
(a quarter of the travel in hops at most), and that fall when stopped or swung smaller::

    python tools/gait_search.py search --character g1 --family biped --template configs/g1_hop_balance.yaml \
        --goal 0.3 --hops --speed 0.1 --seeds 1 2 3 4 --generations 40 --out runs/gaits/g1.json

The simulation settings are the recipe's (``clock_hop.TEMPLATE``, or ``--template``) at the character's step
(its sidecar's ``max_dt``).  ``luxogp evaluate FILE --goals NEAR:FAR:20`` judges what it writes.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from clock_hop import Template, aim_goals, aimed_tree, bounds, case_goals, clock_trees, plateau, stopped, swing_scale  # noqa: E402

from luxogp.analysis.gait import hopping_goals  # noqa: E402
from luxogp.api import load_controller, replay  # noqa: E402
from luxogp.gp.controller import controller_code  # noqa: E402
from luxogp.gp.io import write_controller  # noqa: E402
from luxogp.results.folder import write_table  # noqa: E402
from luxogp.sim import simulate  # noqa: E402
from luxogp.sim.program import build_program  # noqa: E402

AIR = 0.001  # m: the lowest point this far above the floor is a flight
HOP_TIME, HOP_HEIGHT = 0.1, 0.015  # s, m: a flight that long and that high is a hop


#: the biped family's joints, by role: both legs in phase (a two-footed hop), every other joint neutral
BIPED = {"hip": "{side}_hip_pitch_joint", "knee": "{side}_knee_joint", "ankle": "{side}_ankle_pitch_joint",
         "ankle_roll": "{side}_ankle_roll_joint", "hip_roll": "{side}_hip_roll_joint"}
#: its box after w: the hip's half-swing and centre, the knee's and the ankle's half-swing, centre and phase
#: (degrees, radians), then the gains (degrees a degree) of the pitch on the ankles and the hips and of the
#: roll on the ankles' and the hips' roll
BIPED_BOX = ((0.0, 15.0), (-15.0, 10.0), (0.0, 25.0), (-10.0, 15.0), (-0.5, 0.5), (0.0, 15.0), (-15.0, 10.0),
             (-0.5, 0.5), (-5.0, 5.0), (-5.0, 5.0), (-5.0, 5.0), (-5.0, 5.0))


class Lab:
    """One character's clocks: trees from parameters, simulated with a trace of every step.

    ``family`` "clock": clock_hop's square wave per joint (or per ``tie`` group).  "biped": a humanoid's two-footed
    hop with balance, for a template whose task gives the attitude terminals (``task.params.attitude``): the
    hips, knees and ankles on one square clock (the hips and ankles swinging against the knees), the ankles and
    the hips also following the base's pitch, their roll joints its roll, every other joint neutral.
    """

    def __init__(self, character: str, tie: list[int] | None = None, template: Path | None = None,
                 family: str = "clock", latch: bool = False) -> None:
        self.character, self.family, self.latch = character, family, latch
        self.template = Template(character) if template is None else Template(character, template)
        n = len(self.template.clocked)
        if family == "biped":
            if tie is not None:
                raise SystemExit("--tie: the biped family ties the legs itself")
            if not {"pitch", "roll"} <= set(self.template.terminals):
                raise SystemExit("--family biped: the template's task must give the attitude terminals "
                                 "(task.params.attitude: true)")
            names = [role.format(side=side) for role in BIPED.values() for side in ("left", "right")]
            missing = [name for name in names if name not in self.template.joints]
            if missing:
                raise SystemExit(f"--family biped: {character} has no joint {', '.join(missing)}")
            self.tie, self.groups = None, 0
            return
        self.tie = list(range(n)) if tie is None else list(tie)
        if len(self.tie) != n or sorted(set(self.tie)) != list(range(max(self.tie) + 1)):
            raise SystemExit(f"--tie: give a group 0, 1, ... for each of {character}'s {n} joints")
        self.groups = max(self.tie) + 1

    def bounds(self, box: float, w: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
        """clock_hop's box for one clock a group, ``box`` scaling the angles, ``w`` the frequency range (the biped's:
        :data:`BIPED_BOX`)."""
        if self.family == "biped":
            return np.array([w[0]] + [lo for lo, _ in BIPED_BOX]), np.array([w[1]] + [hi for _, hi in BIPED_BOX])
        return bounds(self.groups, box, w)

    def trees(self, x: np.ndarray) -> list[str]:
        """Each joint's tree: its group's clock (the biped's: see the class)."""
        if self.family == "biped":
            return self._biped(x)
        groups = clock_trees(x)
        return [groups[k] for k in self.tie]

    def aimed(self, x: np.ndarray, s0: float, reach: float, stop: float, signed: bool = True) -> list[str]:
        """The trees of clock ``x`` aimed: every swing scaled by clock_hop's ``k``, every joint neutral within
        ``stop`` cm of the X (or past it, ``signed``); the biped's balance terms stay on (a humanoid whose joints
        all go slack in mid-bounce falls)."""
        if self.family == "biped":
            trees = self._biped(x, swing_scale(s0, reach), lambda tree: stopped(tree, stop, signed))
        else:
            trees = aimed(self.trees(x), s0, reach, stop, signed)
        if self.latch:  # neutral for good once the base has been within the hit tolerance: no hunting about the X
            return [tree if tree == "0" else f"(ifltz (- goal_met 0.5) {tree} 0)" for tree in trees]
        return trees

    def _biped(self, x: np.ndarray, k: str | None = None, gate=lambda tree: tree) -> list[str]:
        w, hip_a, hip_b, knee_a, knee_b, knee_p, ankle_a, ankle_b, ankle_p, k_ankle, k_hip, k_roll, k_hip_roll = (
            float(v) for v in x)

        def clock(a: float, b: float, p: float) -> str:
            wave = f"(sin (+ {p:.3f} (* {w:.3f} t)))"
            if k is None:
                return gate(f"(ifltz {wave} {b - a:.3f} {b + a:.3f})")
            return gate(f"(ifltz {wave} (- {b:.3f} (* {a:.3f} {k})) (+ {b:.3f} (* {a:.3f} {k})))")

        trees = {}
        for side in ("left", "right"):
            role = {k: v.format(side=side) for k, v in BIPED.items()}
            trees[role["hip"]] = f"(+ {clock(-hip_a, hip_b, 0.0)} (* {k_hip:.3f} pitch))"
            trees[role["knee"]] = clock(knee_a, knee_b, knee_p)
            trees[role["ankle"]] = f"(+ {clock(-ankle_a, ankle_b, ankle_p)} (* {k_ankle:.3f} pitch))"
            trees[role["ankle_roll"]] = f"(* {k_roll:.3f} roll)"
            trees[role["hip_roll"]] = f"(* {k_hip_roll:.3f} roll)"
        return [trees.get(j, "0") for j in self.template.clocked]

    def context(self, trees: list[str]):
        return load_controller(self.template.controller(trees), base_dir=self.template.base_dir)

    def trace(self, trees: list[str], goal: float) -> dict:
        """Every step of one case: base x, y, z, up_z, fall contact, the lowest point's height."""
        ctx = self.context(trees)
        runner = ctx.runner([goal])
        try:
            world, task = runner.world, runner.task
            steps = []

            def on_step(_k, w):
                s = w.read()
                steps.append((*s.base_pos[:3], s.base_up_z, float(s.fall_contact), w.ground()))

            episode = task.episode(ctx.cases([goal], "goal")[0])
            program = build_program(world, controller_code(ctx.controller.trees, task.terminals), task)
            simulate(world, program, episode, episode.case_time, on_step)
        finally:
            runner.close()
        a = np.array(steps)
        fallen = np.flatnonzero((a[:, 4] > 0) | (a[:, 3] < math.cos(ctx.character.max_tilt)))
        return {"a": a, "dt": world.dt, "fall_step": int(fallen[0]) if len(fallen) else None}

    def save(self, trees: list[str], out: Path, origin: dict) -> None:
        ctl = self.template.controller(trees)
        ctl.meta["origin"] = origin
        out.parent.mkdir(parents=True, exist_ok=True)
        write_controller(ctl, out)


def flights(trace: dict) -> tuple[int, int, float]:
    """Take-offs, hops, and the travel (m) made in hops."""
    a, dt = trace["a"], trace["dt"]
    low, x = a[:, 5], a[:, 0] - a[0, 0]
    air = low > AIR
    n, k, count, hops, travel = len(a), 1, 0, 0, 0.0
    while k < n:
        if air[k] and not air[k - 1]:
            end = k
            while end < n and air[end]:
                end += 1
            count += 1
            if (end - k) * dt >= HOP_TIME and low[k:end].max() >= HOP_HEIGHT:
                hops += 1
                travel += x[min(end, n - 1)] - x[k - 1]
            k = end
        k += 1
    return count, hops, travel


def score(lab: Lab, x: np.ndarray, goal: float, hops: bool, speed: float) -> float:
    """The graded score of one clock on one goal (see the module docstring)."""
    tr = lab.trace(lab.trees(x), goal)
    a, dt = tr["a"], tr["dt"]
    span = len(a) * dt
    xs = a[:, 0] - a[0, 0]
    if tr["fall_step"] is not None:
        k = tr["fall_step"]
        return -1.0 + 0.5 * k * dt / span + 0.2 * max(0.0, min(xs[k], 0.3))
    travel, sideways = xs[-1], abs(a[-1, 1] - a[0, 1])
    take_offs, n_hops, in_hops = flights(tr)
    s = min(travel, speed * span) - 0.5 * max(0.0, travel - speed * span) - sideways
    if hops:
        s += 0.5 * max(0.0, min(in_hops, speed * span)) + 0.02 * min(n_hops, 10) - 0.03 * max(0.0, take_offs / span - 4)
    else:
        s -= 0.01 * max(0.0, take_offs / span - 5)
    return s


def search(lab: Lab, seed: int, args) -> tuple[float, np.ndarray]:
    """A (4, 12) evolution strategy from a random clock in the box; the best clock seen and its score."""
    rng = np.random.default_rng(seed)
    low, high = lab.bounds(args.box, tuple(args.w))
    mean, sigma, best = rng.uniform(low, high), 0.3, (-math.inf, None)
    for g in range(args.generations):
        xs = np.clip(mean + sigma * (high - low) * rng.standard_normal((12, len(low))), low, high)
        scores = [score(lab, x, args.goal, args.hops, args.speed) for x in xs]
        order = np.argsort(scores)[::-1]
        if scores[order[0]] > best[0]:
            best = (scores[order[0]], xs[order[0]].copy())
        mean, sigma = xs[order[:4]].mean(axis=0), sigma * 0.95
        if g % 5 == 0 or g == args.generations - 1:
            print(f"  seed {seed}, generation {g:2d}: best {best[0]:.3f}", flush=True)
    return best


def aimed(trees: list[str], s0: float, reach: float, stop: float, signed: bool = True) -> list[str]:
    """clock_hop's aim on every tree, the stop signed by default (see :func:`clock_hop.aimed_tree`)."""
    return [aimed_tree(tree, s0, reach, stop, signed) for tree in trees]


def verdict(lab: Lab, trees: list[str], goals: list[float], hop_weight: float) -> float:
    """Goals within 1.5 cm, less 3 a fall, ``hop_weight`` a goal of 15 cm or more that does not hop, and half the
    mean error (cm) beyond 2.5."""
    d = replay(lab.context(trees), goals, gait=hop_weight > 0)
    value = int((d.final_distance <= 0.015).sum()) - 3 * int(d.fall.sum())
    if hop_weight > 0:
        value -= hop_weight * int((~hopping_goals(d[d.goal >= 0.15])).sum())
    return value - 0.5 * max(0.0, 100 * float(d.final_distance.mean()) - 2.5)


def read_clock(spec: str) -> np.ndarray:
    """``FILE:INDEX`` of a ``search`` result (best first), or a JSON list."""
    if spec.startswith("["):
        return np.array(json.loads(spec))
    path, _, index = spec.rpartition(":")
    return np.array(json.loads(Path(path).read_text())[int(index)]["clock"])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="step", required=True)
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--character", required=True)
    common.add_argument("--tie", type=int, nargs="+", default=None, metavar="GROUP",
                        help="a clock group per joint (default: one each)")
    common.add_argument("--box", type=float, default=1.0, help="scale of the search box's angles")
    common.add_argument("--w", type=float, nargs=2, default=(5.0, 14.0), metavar=("LOW", "HIGH"),
                        help="the clock's frequency range, rad/s")
    common.add_argument("--seed", type=int, default=1)
    common.add_argument("--family", choices=("clock", "biped"), default="clock",
                        help="the gaits searched: a clock per joint or group, or a humanoid's balanced hop")
    common.add_argument("--template", type=Path, default=None,
                        help="a run config (or controller) whose settings the gaits are simulated with "
                             "(default: the recipe's, clock_hop.TEMPLATE)")
    s = sub.add_parser("search", parents=[common], help="clocks that travel (and hop) without falling")
    s.add_argument("--goal", type=float, required=True, help="m: the long goal searched on")
    s.add_argument("--hops", action="store_true", help="reward the travel made in hops")
    s.add_argument("--speed", type=float, default=0.1, help="m/s the travel is scored up to")
    s.add_argument("--seeds", type=int, nargs="+", default=[1])
    s.add_argument("--generations", type=int, default=40)
    s.add_argument("--out", type=Path, required=True, help="JSON: the clocks found, best first")
    for name, helptext in (("aim", "choose s0, reach and stop on a grid"),
                           ("refine", "tune the clock and the aim together")):
        p = sub.add_parser(name, parents=[common], help=helptext)
        p.add_argument("--clock", required=True, help="FILE:INDEX of a search's JSON, or a JSON list")
        p.add_argument("--range", type=float, nargs=2, required=True, metavar=("NEAR", "FAR"))
        p.add_argument("--hop-weight", type=float, default=1.0)
        p.add_argument("--latch", action="store_true",
                       help="every joint neutral for good once the base has come within the hit tolerance "
                            "(goal_met), so that the gait does not hunt about the X")
        p.add_argument("--out", type=Path, required=True, help="the controller file to write")
    a = sub.choices["aim"]
    a.add_argument("--s0", type=float, nargs="+", default=[0.3, 0.45, 0.6, 0.75, 0.9])
    a.add_argument("--reach", type=float, nargs="+", default=None, help="cm (default: 25-100 %% of FAR)")
    a.add_argument("--stop", type=float, nargs="+", default=[0.5, 1.0, 1.5, 2.5, 4.0], help="cm")
    a.add_argument("--distance-gate", action="store_true",
                   help="stop within STOP cm of the X either side (clock_hop's gate), not once within or past it")
    r = sub.choices["refine"]
    r.add_argument("--aim", type=float, nargs=3, required=True, metavar=("S0", "REACH", "STOP"))
    r.add_argument("--generations", type=int, default=15)
    r.add_argument("--sigma", type=float, default=0.05)
    args = ap.parse_args(argv)
    lab = Lab(args.character, args.tie, args.template, args.family, getattr(args, "latch", False))
    origin = {"run": f"tools/gait_search.py {args.step}", "character": args.character}
    if args.family != "clock":
        origin["family"] = args.family
    if getattr(args, "latch", False):
        origin["latch"] = "goal_met"
    if args.tie is not None:
        origin["tie"] = " ".join(map(str, args.tie))

    if args.step == "search":
        found = []
        for seed in args.seeds:
            best, x = search(lab, seed, args)
            print(f"seed {seed}: score {best:.3f}", flush=True)
            found.append({"score": best, "seed": seed, "clock": x.tolist()})
        found.sort(key=lambda f: -f["score"])
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(found, indent=1))
        print(f"wrote {args.out}")
        return 0

    goals = list(aim_goals(*args.range))
    clock_x = read_clock(args.clock)
    if args.step == "aim":
        reach = args.reach or [round(100 * args.range[1] * k, 1) for k in (0.25, 0.5, 0.75, 1.0)]
        grid = [args.s0, reach, args.stop]
        value = {}
        for cell in itertools.product(*grid):
            value[cell] = verdict(lab, lab.aimed(clock_x, *cell, signed=not args.distance_gate), goals,
                                  args.hop_weight)
            print(f"  s0 {cell[0]:g}, reach {cell[1]:g} cm, stop {cell[2]:g} cm: {value[cell]:.2f}", flush=True)

        (s0, reach_cm, stop), _ = plateau(value, grid)
        trees = lab.aimed(clock_x, s0, reach_cm, stop, signed=not args.distance_gate)
        if args.distance_gate:
            origin["gate"] = "distance"
    else:
        low, high = lab.bounds(args.box, tuple(args.w))
        low = np.r_[low, 0.3, 5.0, 0.2]
        high = np.r_[high, 1.0, 100 * args.range[1], 5.0]

        def make(x):
            return lab.aimed(x[:-3], float(x[-3]), float(x[-2]), float(x[-1]))

        rng = np.random.default_rng(args.seed)
        mean = np.r_[read_clock(args.clock), args.aim]
        best = (verdict(lab, make(mean), goals, args.hop_weight), mean.copy())
        sigma = args.sigma
        for g in range(args.generations):
            xs = np.clip(mean + sigma * (high - low) * rng.standard_normal((10, len(low))), low, high)
            xs[0] = best[1]  # the best so far competes again
            values = [verdict(lab, make(x), goals, args.hop_weight) for x in xs]
            order = np.argsort([-v for v in values])
            if values[order[0]] > best[0]:
                best = (values[order[0]], xs[order[0]].copy())
            mean, sigma = xs[order[:3]].mean(axis=0), sigma * 0.93
            print(f"  generation {g:2d}: best {best[0]:.2f}", flush=True)
        s0, reach_cm, stop = (float(v) for v in best[1][-3:])
        trees = make(best[1])
    clock = read_clock(args.clock) if args.step == "aim" else best[1][:-3]
    origin |= {"clock": json.dumps([round(float(v), 6) for v in clock]),  # the numbers: --clock takes them back
               "range": " ".join(f"{g:g}" for g in args.range),
               "s0": round(s0, 4), "reach": round(reach_cm, 3), "stop": round(stop, 3)}
    lab.save(trees, args.out, origin)
    # its cases beside it, as a run's best_cases.csv (the published controllers replay theirs bit for bit)
    cases = replay(load_controller(args.out), list(case_goals(args.range[1])), gait=True)
    table = write_table(cases, args.out.with_name(f"{args.out.stem}_cases.csv"))
    print(f"chose s0 {s0:.3g}, reach {reach_cm:.3g} cm, stop {stop:.3g} cm; wrote {args.out} and {table}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
