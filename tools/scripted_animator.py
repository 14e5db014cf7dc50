"""A scripted animator in the loop: does picking steer evolution towards what the fitness does not ask for?

    python tools/scripted_animator.py --out /tmp/animator [--config configs/lamp_hop_studio.yaml]
        [--seeds 1-5] [--arms none parents preference both] [--criterion apex] [--workers 2]

The animator prefers a hidden criterion the fitness does not contain, and sees only what a person sees: each
round's gallery (the candidates' motion on the round's goals). With ``--criterion apex`` it wants the
highest hop to the X: a round, its favourite is the highest hop (the base's apex, averaged over the shown
clips) among the candidates that end within 5 cm of the X on every shown goal, and its two rejects the lowest
hops of the others, three picks a round. ``--criterion two_hops`` wants exactly two hops to the farthest
shown goal: the favourite the closest to two landings there (among those near the X), the rejects the
farthest from it.

Arms, all at the config's simulation budget: ``none`` (no picks: the run as the fitness alone makes it),
``parents`` (favourites bred from, rejects out), ``preference`` (the preference term, rejects out), ``both``.
Each best of run is evaluated on held-out goals (``--heldout``): the criterion there, its mean final error,
ending within the hit tolerance, falls, and whether it is robust. Prints a Markdown table: per arm the
criterion's mean, its paired difference from ``none`` over the seeds with a 95 % t interval, the seeds on
which it is better, the error and the picks it took. Runs already in ``--out`` are kept (it resumes).
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import luxogp  # noqa: E402
from luxogp.analysis.evaluate import evaluate, is_robust, parse_goals  # noqa: E402
from luxogp.search.steer import Picks  # noqa: E402

ARMS = {"none": None, "parents": ["parents"], "preference": ["preference"], "both": ["parents", "preference"]}
#: Student's t at 97.5 % for 1-9 degrees of freedom (a 95 % two-sided interval)
T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262}


def landings_to(motion) -> int:
    """Landings before the base first comes within 1.5 cm of the goal, read off a clip (10 mm up is off)."""
    import numpy as np

    root = motion.parents.index(-1)
    z = motion.world_pos[:, root, 2]
    xy = motion.world_pos[:, root, :2]
    gx, gy, _ = motion.goal_point
    near = np.hypot(xy[:, 0] - gx, xy[:, 1] - gy) <= 0.015
    end = int(np.argmax(near)) if near.any() else len(z)
    up = (z[:end] - z[0]) > 0.01
    return int(np.sum(up[:-1] & ~up[1:]))


#: the animator wants a hop to the X: a motion ending farther than this from it (on a shown clip) is not liked
NEAR = 0.05


def chooser(criterion: str):
    """The scripted animator: the picks of a round from what it shows (:class:`luxogp.pipeline.studio.Seen`).

    As a person after a hop to the X would: its favourite is the candidate it likes most among those that end
    within 5 cm of the X on every shown goal (the closest to the X if none does), its two rejects those it likes
    least of the others."""

    def liking(seen) -> float:  # higher is liked more
        if criterion == "apex":
            return sum(seen.apexes) / len(seen.apexes)
        far = max(seen.motions, key=lambda m: m.goal)
        return -abs(landings_to(far) - 2)

    def choose(gallery, seen):
        slots = range(len(seen))
        near = [i for i in slots if max(seen[i].end_errors) <= NEAR]
        if near:
            favourite = max(near, key=lambda i: (liking(seen[i]), -i))
        else:
            favourite = min(slots, key=lambda i: (max(seen[i].end_errors), i))
        rest = sorted((i for i in slots if i != favourite), key=lambda i: (liking(seen[i]), i))
        return Picks(favourites=(favourite,), rejects=tuple(rest[:2]))

    return choose


def criterion_of(cases: pd.DataFrame, criterion: str, motions=None) -> float:
    if criterion == "apex":
        return float(cases["apex"].mean())
    return float(motions)


def held_two_hops(controller: Path, goals) -> float:
    """The share of held-out goals reached in exactly two hops (read off the recorded clips)."""
    from luxogp.analysis.replay import load_controller
    from luxogp.export.motion import record_motions

    ctx = load_controller(controller)
    motions = record_motions(ctx, goals, 60.0)
    return sum(landings_to(m) == 2 for m in motions) / len(motions)


def one_run(config: Path, arm: str, seed: int, out: Path, criterion: str, workers: int, heldout: str,
            settings: list[str] = ()) -> dict:
    folder = out / arm / f"seed{seed}"
    done = folder / "result.json"
    if done.is_file():
        return json.loads(done.read_text())
    over = [*settings, f"seed={seed}", f"workers={workers}", "output.report=false"]
    if ARMS[arm] is not None:
        over.append(f"interactive.favourites_as={json.dumps(ARMS[arm])}")
    cfg = luxogp.load_config(config, overrides=over)
    choose = chooser(criterion) if ARMS[arm] is not None else None
    result = luxogp.run(cfg, out=folder, force=True, choose=choose)
    goals = parse_goals(heldout)
    ev = evaluate(folder / "best_controller.sexp", goals)
    cases, summary = ev.cases, ev.summary
    picks = 0
    journal = folder / "picks.jsonl"
    if journal.is_file():
        for line in journal.read_text().splitlines():
            entry = json.loads(line)
            picks += len(entry["favourites"]) + len(entry["rejects"])
    value = (float(cases["apex"].mean()) if criterion == "apex"
             else held_two_hops(folder / "best_controller.sexp", goals))
    row = {"arm": arm, "seed": seed, "criterion": value, "mean_final_error_m": summary["mean_final_error_m"],
           "within_tolerance_at_end": summary["within_tolerance_at_end"], "goals": summary["goals"],
           "falls": summary["falls"], "robust": bool(is_robust(summary)), "hops": bool(summary["hops"]),
           "picks": picks, "simulations": int(result.log["simulations"].sum()),
           "best_generation": int(result.best_generation)}
    done.write_text(json.dumps(row))
    return row


def interval(diffs: list[float]) -> tuple[float, float, float]:
    m = statistics.fmean(diffs)
    if len(diffs) < 2:
        return m, math.nan, math.nan
    half = T975.get(len(diffs) - 1, 1.96) * statistics.stdev(diffs) / math.sqrt(len(diffs))
    return m, m - half, m + half


def merged(parts: list[str], criterion: str) -> pd.DataFrame:
    """The runs of several ``--out`` folders as one table: ``FOLDER`` or ``FOLDER=SUFFIX`` (the suffix goes on
    its arms' names, so that one setting's arms stand beside another's against the first folder's ``none``)."""
    frames = []
    for part in parts:
        folder, _, suffix = part.partition("=")
        done = sorted((Path(folder) / criterion).glob("*/seed*/result.json"))  # runs.csv once all have run
        frame = pd.DataFrame([json.loads(p.read_text()) for p in done]).sort_values(["seed", "arm"], kind="stable")
        if suffix:
            frame = frame[frame.arm != "none"].assign(arm=lambda f, s=suffix: f.arm + " " + s)
        frames.append(frame)
    return pd.concat(frames, ignore_index=True)


def paired(mine: pd.DataFrame, base: pd.DataFrame, column: str, scale: float) -> tuple[str, list[float]]:
    """The paired difference of ``column`` from the baseline over the seeds both have: mean and 95 % t interval."""
    both = mine.index.intersection(base.index)
    if not len(both):
        return "–", []
    d = [(mine.loc[s, column] - base.loc[s, column]) * scale for s in both]
    m, lo, hi = interval(d)
    return (f"{m:+.2f} [{lo:+.2f}, {hi:+.2f}]" if math.isfinite(lo) else f"{m:+.2f}"), d


def table(rows: pd.DataFrame, criterion: str) -> str:
    unit, scale = ("cm", 100.0) if criterion == "apex" else ("% of goals", 100.0)
    base = rows[rows.arm == "none"].set_index("seed")
    lines = [f"| arm | seeds | {criterion} on held-out goals (mean, {unit}) | {criterion}: difference from none, "
             f"paired (mean, 95 % t interval) | seeds better than none | mean final error (cm) | final error: "
             f"difference from none (cm) | robust | falls | picks a run | fitness cases simulated (mean) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    present = list(dict.fromkeys(rows.arm))
    for arm in [a for a in ARMS if a in present] + [a for a in present if a not in ARMS]:
        mine = rows[rows.arm == arm].set_index("seed")
        if arm == "none":
            diff = better = error = "–"
        else:
            diff, d = paired(mine, base, "criterion", scale)
            better = f"{sum(x > 0 for x in d)} of {len(d)}" if d else "–"
            error, _ = paired(mine, base, "mean_final_error_m", 100.0)
        lines.append(f"| {arm} | {len(mine)} | {scale * mine.criterion.mean():.2f} | {diff} | {better} "
                     f"| {100 * mine.mean_final_error_m.mean():.2f} | {error} | {int(mine.robust.sum())} of "
                     f"{len(mine)} | {int(mine.falls.sum())} | {mine.picks.mean():.0f} "
                     f"| {mine.simulations.mean():.0f} |")
    return "\n".join(lines)


def seeds_of(text: str) -> list[int]:
    if "-" in text:
        a, b = text.split("-")
        return list(range(int(a), int(b) + 1))
    return [int(s) for s in text.split(",")]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--config", type=Path, default=ROOT / "configs" / "lamp_hop_studio.yaml")
    ap.add_argument("--out", type=Path)
    ap.add_argument("--tables", nargs="+", metavar="FOLDER[=SUFFIX]",
                    help="print one table of the runs already in these --out folders, and run nothing")
    ap.add_argument("--seeds", default="1-5")
    ap.add_argument("--arms", nargs="+", default=list(ARMS), choices=list(ARMS))
    ap.add_argument("--criterion", default="apex", choices=["apex", "two_hops"])
    ap.add_argument("--heldout", default="0.10:0.40:10")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--set", dest="settings", action="append", default=[], metavar="KEY=VALUE",
                    help="a config setting for every run (as luxogp run --set)")
    args = ap.parse_args(argv)
    if args.tables:
        print(table(merged(args.tables, args.criterion), args.criterion))
        return 0
    if args.out is None:
        ap.error("give --out (or --tables)")
    rows = []
    for seed in seeds_of(args.seeds):
        for arm in args.arms:
            row = one_run(args.config, arm, seed, args.out / args.criterion, args.criterion, args.workers,
                          args.heldout, args.settings)
            print(json.dumps(row), flush=True)
            rows.append(row)
    frame = pd.DataFrame(rows)
    frame.to_csv(args.out / args.criterion / "runs.csv", index=False)
    text = table(frame, args.criterion)
    (args.out / args.criterion / "table.md").write_text(text + "\n")
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
