"""``luxogp export``: a thin shell over the exporters (the end of ``luxogp run``: :mod:`luxogp.export.run`).

    luxogp export runs/quick --goal 0.2 --goal 0.35 --goal 0.5 -o lamp.glb -o lamp.usda

The format comes from each output's suffix (see :func:`luxogp.export.formats.exporters`);
a run folder stands for its ``best_controller.sexp``.
"""

from __future__ import annotations

import argparse
import csv
from collections.abc import Sequence
from pathlib import Path

from luxogp.config.argtypes import frame_rate, goal_case
from luxogp.config.export import MAX_FPS, MAX_PREVIEW_SIDE
from luxogp.errors import LuxoError
from luxogp.export.formats import ExportOptions, check_writable, export, exporters, format_for
from luxogp.export.motion import DEFAULT_FPS

#: clips one export may hold (as ``export.clips``)
MAX_CLIPS = 100

# --------------------------------------------------------------------------- Python API


def resolve_source(source: str | Path) -> Path:
    """A controller file, or a run folder's best controller."""
    from luxogp.results.folder import BEST

    path = Path(source)
    if path.is_dir():
        if not (path / BEST).is_file():
            raise LuxoError(f"run folder has no {BEST}", path)
        return path / BEST
    if not path.exists():
        raise LuxoError("no such controller file or run folder", path)
    return path


def case_goals(controller_path: Path, params: Sequence[str] = ("goal",)) -> list:
    """The fitness cases of the run a controller came from (its folder's best_cases.csv), if any.

    A case is its goal, or for a task whose cases have several ``params`` a tuple of them.
    """
    from luxogp.results.folder import BEST_CASES

    table = controller_path.parent / BEST_CASES
    if not table.is_file():
        return []
    try:
        with open(table, newline="", encoding="utf-8") as fh:
            rows = list(csv.DictReader(fh))
        return [float(row[params[0]]) if len(params) == 1 else tuple(float(row[p]) for p in params) for row in rows]
    except (OSError, KeyError, ValueError) as exc:
        raise LuxoError(f"cannot read the fitness-case goals: {exc}", table) from None


def export_controller(source: str | Path, outputs: Sequence[str | Path], goals: Sequence[float] = (), *,
                      fps: float = DEFAULT_FPS, options: ExportOptions | None = None,
                      character: str | None = None, backend: str | None = None) -> list[Path]:
    """Simulate a controller (file or run folder) for each goal; write every output; return the files."""
    from luxogp.analysis.replay import load_controller
    from luxogp.export.motion import record_motions

    if not outputs:
        raise LuxoError("no output file given (-o FILE)")
    if not 1.0 <= fps <= MAX_FPS:
        raise LuxoError(f"fps must be 1–{MAX_FPS:g} frames/s, got {fps!r}")
    outputs = [Path(o) for o in outputs]
    seen = set()
    for out in outputs:
        format_for(out)
        if out.resolve() in seen:
            raise LuxoError("is given twice as an output", out)
        seen.add(out.resolve())
    path = resolve_source(source)
    ctx = load_controller(path, character=character, backend=backend)
    goals = list(goals) or case_goals(path, ctx.layout.params)
    if not goals:
        raise LuxoError("give at least one --goal D (metres); this controller has no run's fitness cases beside it",
                        path)
    if len(goals) > MAX_CLIPS:
        raise LuxoError(f"{len(goals)} goals: an export holds at most {MAX_CLIPS} clips")
    goals = ctx.cases(goals, "--goal")
    for out in outputs:
        check_writable(out)  # before the simulation: refuse an output folder that cannot be written
    motions = record_motions(ctx, goals, fps)
    written: list[Path] = []
    for out in outputs:
        written += export(motions, out, options)
    return written


# --------------------------------------------------------------------------- command line


def _size(text: str) -> tuple[int, int]:
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT in pixels, e.g. 480x320, got {text!r}") from None
    if not (64 <= width <= MAX_PREVIEW_SIDE and 64 <= height <= MAX_PREVIEW_SIDE):
        raise argparse.ArgumentTypeError(f"preview size must be 64–{MAX_PREVIEW_SIDE} pixels a side, got {text[:40]!r}")
    return width, height


def add_export_command(subparsers) -> argparse.ArgumentParser:
    """Register ``luxogp export`` on the main parser's subparsers."""
    formats = ", ".join(f"{s} ({f.description})" for s, f in exporters(plugins=False).items())
    p = subparsers.add_parser(
        "export", help="simulate a controller and write its motion as USD, glTF or a preview",
        description=f"Simulate a controller for each goal and write the motion. Formats, by suffix: {formats}; "
                    "plugins may add others (luxogp list exporters). "
                    "Formats that hold one clip (USD) write one file per goal, the clip's name added to the stem.")
    p.add_argument("source", type=Path, metavar="CONTROLLER_OR_RUN_DIR",
                   help="controller file (.sexp) or a run folder (its best_controller.sexp)")
    p.add_argument("--goal", type=goal_case, action="append", default=[], metavar="D",
                   help="goal distance in metres, or a case of several parameters joined by @ (0.3@45), one clip each "
                        "(repeatable; default: the run's fitness cases)")
    p.add_argument("--goals", metavar="GRID",
                   help="many goals at once, as luxogp evaluate takes them (0.1:0.5:5, 0.3@-45:45:3): a glTF holds "
                        "them all as clips named by goal, a motion set to pick from")
    p.add_argument("-o", "--output", type=Path, action="append", required=True, metavar="FILE",
                   help="output file; its suffix picks the format (repeatable)")
    p.add_argument("--fps", type=frame_rate, default=DEFAULT_FPS,
                   help=f"frames per second, 1-{MAX_FPS:g} (default {DEFAULT_FPS:g})")
    p.add_argument("--physics", action="store_true",
                   help="USD: add UsdPhysics rigid bodies, masses, joints and an articulation root")
    p.add_argument("--skeleton", action=argparse.BooleanOptionalAction, default=None,
                   help="glTF and USD: the links as a skeleton, the visuals bound to its joints (one armature in "
                        "Blender, to retarget); --no-skeleton: a node or Xform per link carrying its own meshes "
                        "(default: a skeleton, unless --physics)")
    p.add_argument("--motion-set", action="store_true",
                   help="USD: several goals in one file, a variant each of a 'clip' variant set (else a file per goal)")
    p.add_argument("--up-axis", choices=("z", "y"), default="z",
                   help="USD: the stage's up axis (default z; y for ARKit and Y-up scenes; not with --physics)")
    p.add_argument("--start-frame", type=int, default=0, metavar="N",
                   help="USD: the time code of the first frame (default 0; studios start at 1 or 1001)")
    p.add_argument("--no-ground", dest="ground", action="store_false", help="leave out the ground plane")
    p.add_argument("--no-goal-marker", dest="goal_marker", action="store_false", help="leave out the goal marker")
    p.add_argument("--preview-size", type=_size, default=(480, 320), metavar="WxH",
                   help=f"size of a .gif preview in pixels, 64-{MAX_PREVIEW_SIDE} a side (default 480x320; a .png "
                        "filmstrip is 1.6x as wide)")
    p.add_argument("--character", help="character to use instead of the one the controller file names")
    p.add_argument("--backend", help=BACKEND_HELP)
    return p


BACKEND_HELP = ("physics backend to simulate on instead of the one the controller was evolved on "
                "(allowed, with a warning: the motion will differ)")


def cmd_export(args: argparse.Namespace) -> int:
    width, height = args.preview_size
    if args.physics and args.up_axis != "z":
        raise LuxoError("--up-axis y: a USD with physics is Z-up only (its rigid bodies carry world transforms)")
    if args.physics and args.skeleton:
        raise LuxoError("--skeleton: a USD skeleton and physics do not go together (physics needs a body per link)")
    if abs(args.start_frame) > 1_000_000:
        raise LuxoError(f"--start-frame {args.start_frame} is outside -1000000–1000000")
    options = ExportOptions(physics=args.physics, ground=args.ground, goal_marker=args.goal_marker,
                            width=width, height=height, up_axis=args.up_axis, start_frame=args.start_frame,
                            skeleton=args.skeleton, motion_set=args.motion_set, workers=preview_workers())
    goals = list(args.goal)
    if args.goals:
        from luxogp.analysis.evaluate import parse_goals

        goals += parse_goals(args.goals)
    written = export_controller(args.source, args.output, goals, fps=args.fps, options=options,
                                character=args.character, backend=args.backend)
    for path in written:
        print(f"wrote {path} ({path.stat().st_size / 1024:.0f} KiB)")
    return 0


def preview_workers() -> int:
    """The processes a preview is rendered on: this machine's cores (the same pixels on any number)."""
    from luxogp.search.parallel import default_workers

    return default_workers()
