"""A start for key poses: a hopping controller that first holds the keyed crouch.

A key pose asks for a shape at a time; a hopping controller has its own first swing, the same whatever the
key, and evolution bends it only a little (docs/results.md, *Key poses in hops*).  An animator would pose
the crouch and then let the hop go.  This tool does that to a controller file: every keyed joint holds the
first joint key's angle until ``--hold`` seconds (the key's own time by default), then follows its tree:

    (ifltz (- t HOLD) KEY_ANGLE TREE)

The result is written with the config's settings (task, simulation, fitness) as a controller file, a start
for evolution (``gp.start_from``) or a controller in its own right, with its cases beside it
(``<name>_cases.csv``, as a run's ``best_cases.csv``):

    python tools/key_start.py --config configs/lamp_keyframes_crouch.yaml \\
        --start docs/results/hop_aimed_seed3.sexp --out docs/results/key_start_crouch.sexp
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from luxogp.api import load_controller, replay
from luxogp.character import load_character, resolve_character
from luxogp.config import load_config
from luxogp.errors import LuxoError
from luxogp.gp.controller import Controller
from luxogp.gp.io import parse_tree, read_controller, tree_line, write_controller
from luxogp.gp.sexpr import parse
from luxogp.pipeline.problem import controller_meta
from luxogp.results.folder import write_table
from luxogp.tasks import make_task

CASE_GOALS = (0.1, 0.25, 0.4)  # the written controller's cases


def held_trees(start: Controller, key: dict[str, float], hold: float, terminals: set[str]) -> list[tuple]:
    """The start's trees, each keyed joint holding its key angle (degrees from neutral) until ``hold`` s."""
    trees = []
    for joint, tree in zip(start.joints, start.trees, strict=True):
        text = tree_line(tree)
        if joint in key:
            text = f"(ifltz (- t {hold:g}) {key[joint]:g} {text})"
        trees.append(tuple(parse_tree(parse(text)[0], terminals)))
    return trees


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", type=Path, required=True, help="a key-poses run config (task keyframes)")
    ap.add_argument("--start", type=Path, required=True, help="the hopping controller file to start from")
    ap.add_argument("--out", type=Path, required=True, help="controller file to write")
    ap.add_argument("--hold", type=float, default=None, help="s the key pose is held (default: the key's time)")
    args = ap.parse_args(argv)
    try:
        config = load_config(args.config)
        keys = [k for k in config.task.params.get("keys") or () if k.get("joints")]
        if config.task.name != "keyframes" or not keys:
            raise LuxoError(f"{args.config}: task.params.keys gives no joint key (a keyframes config is needed)")
        key = keys[0]
        hold = key["t"] if args.hold is None else args.hold
        character = load_character(resolve_character(config.character, args.config.parent))
        start = read_controller(args.start)
        if tuple(start.joints) != tuple(character.actuated):
            raise LuxoError(f"{args.start}: joints {' '.join(start.joints)} are not {config.character}'s "
                            f"({' '.join(character.actuated)})")
        unknown = sorted(set(key["joints"]) - set(character.actuated))
        if unknown:
            raise LuxoError(f"{args.config}: the key names {', '.join(unknown)}, not joints of {config.character}")
        terminals = make_task(character, config.task, config.fitness).terminals
        trees = held_trees(start, key["joints"], hold, set(terminals))
    except (LuxoError, OSError, ValueError) as exc:
        print(f"key_start: error: {exc}", file=sys.stderr)
        return 2
    meta = controller_meta(config, config.character, character, (None, None), str(args.config))
    meta["origin"] = {"run": "tools/key_start.py", "start": str(args.start), "hold": hold}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_controller(Controller(tuple(character.actuated), tuple(terminals), tuple(trees), meta), args.out)
    cases = replay(load_controller(args.out, base_dir=args.config.parent), list(CASE_GOALS), gait=True)
    table = write_table(cases, args.out.with_name(f"{args.out.stem}_cases.csv"))
    print(f"wrote {args.out} and {table}: the key pose held until {hold:g} s, then {args.start.name}")
    for r in cases.itertuples():
        print(f"  goal {r.goal:.2f} m: final distance {100 * r.final_distance:.1f} cm, {r.hops:.0f} hops, "
              f"keys {r.keys:.3f}, fall {r.fall:.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
