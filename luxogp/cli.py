"""Command line: a thin shell over :mod:`luxogp.api`.

A user's own mistake (bad config, broken character, malformed controller file)
prints one line ``luxogp: error: <file>: <problem>`` and exits with code 2.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shlex
import sys
from collections.abc import Sequence
from pathlib import Path

from luxogp._version import __version__
from luxogp.config.argtypes import allotment, goal_case
from luxogp.errors import LuxoError
from luxogp.export.cli import BACKEND_HELP, add_export_command, cmd_export


class Parser(argparse.ArgumentParser):
    """argparse with its usage errors as one line, as every other mistake: ``luxogp: error: ...``, exit 2."""

    def error(self, message: str):
        command = self.prog.removeprefix("luxogp").strip()
        raise LuxoError(f"{command + ': ' if command else ''}{message} (see {self.prog} --help)")


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(
        prog="luxogp", description="Evolve controllers for physically simulated characters with genetic programming.")
    parser.add_argument("--version", action="version", version=f"luxogp {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("run", help="evolve a controller as a YAML config describes")
    p.add_argument("config", type=Path, nargs="?", help="run configuration (YAML)")
    p.add_argument("--resume", type=Path, metavar="RUN_DIR",
                   help="go on with a stopped run from its last checkpoint (with the run's own config)")
    p.add_argument("--out", type=Path, help="run folder (default: output.dir/NAME-seedS-TIME)")
    p.add_argument("--seed", type=int, help="override the config's seed")
    p.add_argument("--workers", type=int, help="evaluation processes (default: the config's, else the cores)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY.PATH=VALUE",
                   help="override any config field, e.g. --set gp.population=100 (repeatable)")
    p.add_argument("--scheduler", metavar="ADDR",
                   help="evaluate on the Dask cluster at ADDR (tcp://host:8786); sets parallel.engine=dask")
    p.add_argument("--force", action="store_true", help="replace an existing run folder")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--interactive", action="store_true",
                   help="the animator in the loop: serve a gallery every interactive.every generations and wait "
                        "for picks (favourites, rejects, keeps) in the browser")
    p.add_argument("--host", default="127.0.0.1", help="with --interactive: the address to serve on (default loopback)")
    p.add_argument("--port", type=int, default=8765,
                   help="with --interactive: the port (default 8765; 0: any free one)")
    p.add_argument("--picks", type=Path, metavar="JOURNAL",
                   help="replay the picks of a journal (a run folder's picks.jsonl) without a person")

    p = sub.add_parser("replay", help="simulate a controller for one goal and print the case's result")
    p.add_argument("controller", type=Path, help="controller file (.sexp)")
    p.add_argument("--goal", type=goal_case, required=True,
                   help="goal distance (m), or a case of several parameters joined by @ (0.3@45)")
    p.add_argument("--character", help="character to use instead of the one the file names")
    p.add_argument("--backend", help=BACKEND_HELP)
    p.add_argument("--json", action="store_true", help="print JSON with the columns of best_cases.csv")

    p = sub.add_parser("check", help="validate a config, print it resolved, and check that its character stands")
    p.add_argument("config", type=Path)
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY.PATH=VALUE")

    p = sub.add_parser("character", help="characters: draft a sidecar from a URDF")
    csub = p.add_subparsers(dest="action", required=True, metavar="ACTION")
    init = csub.add_parser("init", help="write character.yaml for a URDF, and check that it stands on both backends")
    init.add_argument("urdf", type=Path)
    init.add_argument("-o", "--out", type=Path, help="where to write the sidecar (default: character.yaml beside it)")
    init.add_argument("--name", help="the character's name (default: the URDF's file name)")
    init.add_argument("--force", action="store_true", help="replace an existing sidecar")

    add_export_command(sub)

    from luxogp.registry import REGISTRIES

    p = sub.add_parser("list", help="the characters, tasks, terms, ... available, and where each comes from")
    p.add_argument("kind", nargs="?", choices=list(REGISTRIES), metavar="KIND",
                   help=f"one of: {', '.join(REGISTRIES)} (default: all)")

    p = sub.add_parser("evaluate", help="a controller on held-out goals: per-goal results, CSV and a plot")
    p.add_argument("controller", type=Path,
                   help="controller file (.sexp), a run folder, or a sweep folder (every run's best: heldout.csv)")
    p.add_argument("--goals", default="0.05:0.60:20",
                   help="LOW:HIGH:N or 0.1,0.2,... in metres (default %(default)s); for a task whose cases have "
                        "several parameters, points joined by @, each part a number or LOW:HIGH:N "
                        "(0.05:0.60:5@-60:60:4: a grid of 20 goals at distance@bearing)")
    p.add_argument("--out", type=Path, help="CSV and PNG path stem (default: beside the controller)")
    p.add_argument("--character", help="character to use instead of the one the file names")
    p.add_argument("--backend", help=BACKEND_HELP)
    p.add_argument("--duration", type=allotment, metavar="S",
                   help="allotment in seconds (default: the one the controller was evolved with)")
    p.add_argument("--json", action="store_true", help="print the per-goal rows and the summary as JSON")

    p = sub.add_parser("sweep", help="run a parameter sweep (one value list x seeds); resumes where it stopped")
    p.add_argument("sweep", type=Path, help="sweep file (YAML)")
    p.add_argument("--out", type=Path, help="sweep folder (default: runs/sweeps/NAME)")
    p.add_argument("--workers", type=int, help="evaluation processes per run")
    p.add_argument("--scheduler", metavar="ADDR", help="evaluate on the Dask cluster at ADDR")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY.PATH=VALUE",
                   help="override a field of every run (not one the sweep varies)")
    p.add_argument("--force", action="store_true",
                   help="run again the runs of the folder that ran with another config than the sweep asks for")
    p.add_argument("--quiet", action="store_true", help="no progress bar")

    p = sub.add_parser("report", help="write report.html for a run folder, or for a sweep folder and its runs")
    p.add_argument("folder", type=Path, metavar="RUN_OR_SWEEP_DIR")

    p = sub.add_parser("serve", help="the runs under a folder in the browser, updating as they run (read only)")
    p.add_argument("folder", type=Path, nargs="?", default=Path("runs"), metavar="RUNS_DIR",
                   help="the folder of run and sweep folders (default: runs)")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to listen on (default: loopback only; another address is warned about)")
    p.add_argument("--port", type=int, default=8000, help="port (default: 8000; 0 picks a free one)")

    p = sub.add_parser("plot", help="plot a sweep: fitness against individuals examined, one curve per value")
    p.add_argument("sweep_dir", type=Path)
    what = p.add_mutually_exclusive_group()
    what.add_argument("--column", default="best_fitness", help="log column to plot (default %(default)s)")
    what.add_argument("--best-of-run", action="store_true",
                      help="instead: every run's best-of-run fitness, one dot per seed, per value")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
        return COMMANDS[args.command](args)
    except LuxoError as exc:
        print(f"luxogp: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("luxogp: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into `head` and the like: stop quietly, as Unix tools do
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # no second error at exit
        return 141


def _load(args: argparse.Namespace):
    from luxogp.config import load_config

    overrides = list(args.overrides)
    if getattr(args, "seed", None) is not None:
        overrides.append(f"seed={args.seed}")
    return load_config(args.config, overrides + _speed_overrides(args))


def _speed_overrides(args: argparse.Namespace) -> list[str]:
    """--workers and --scheduler: they change how fast a run goes, not its results."""
    overrides = []
    if getattr(args, "workers", None) is not None:
        overrides.append(f"workers={args.workers}")
    if getattr(args, "scheduler", None):
        overrides += ["parallel.engine=dask", f"parallel.address={args.scheduler}"]
    return overrides


def cmd_run(args: argparse.Namespace) -> int:
    from luxogp.api import default_run_dir, resume_run, run, run_config
    from luxogp.errors import Interrupted
    from luxogp.results.folder import CHECKPOINT
    from luxogp.results.progress import ProgressBar
    from luxogp.results.signals import GracefulStop

    if args.resume is not None:
        if args.config is not None or args.overrides or args.seed is not None or args.out or args.force \
                or args.picks:
            raise LuxoError("--resume goes on with the run's own config and picks: give only the run folder "
                            "(and --workers, --scheduler, --quiet, --interactive)")
        out = args.resume
        config = run_config(out, _speed_overrides(args))
    elif args.config is None:
        raise LuxoError("give a config file to run, or --resume RUN_DIR")
    else:
        config = _load(args)
        out = args.out or default_run_dir(config)
    if args.interactive and args.picks:
        raise LuxoError("--interactive asks a person for the picks, --picks replays them: give one")
    if not 0 <= args.port <= 65535:
        raise LuxoError(f"--port {args.port}: a port is 0-65535")
    steer = {"studio": (args.host, args.port) if args.interactive else None, "picks": args.picks}
    bar = ProgressBar(config.gp.generations, enabled=not args.quiet, label=config.name)
    stop = GracefulStop()
    try:
        with stop:
            if args.resume is not None:
                result = resume_run(out, _speed_overrides(args), hooks=[bar.update], stop=stop, **steer)
            else:
                result = run(config, out=out, force=args.force, hooks=[bar.update], stop=stop,
                             base_dir=args.config.parent, source=str(args.config), **steer)
    except (Interrupted, KeyboardInterrupt):
        bar.close()
        if (Path(out) / CHECKPOINT).is_file():
            print(f"luxogp: interrupted; the last checkpoint is kept. Resume with: "
                  f"luxogp run --resume {shlex.quote(str(out))}", file=sys.stderr)
        else:
            print("luxogp: interrupted before the first checkpoint; start the run again with --force",
                  file=sys.stderr)
        return stop.exit_code
    finally:
        bar.close()
    best = result.best_cases
    print(f"best controller (generation {result.best_generation}): fitness {best['fitness'].mean():.4f}, "
          f"mean final distance {100 * best['final_distance'].mean():.1f} cm, "
          f"hits {int(best['hit'].sum())}/{len(best)}")
    print(f"run folder: {result.run_dir}")
    from luxogp.results.folder import REPORT

    report = Path(result.run_dir) / REPORT
    if report.is_file():
        print(f"report: {report} (open it in a browser; `luxogp serve` shows runs as they run)")
    return 0


def cmd_replay(args: argparse.Namespace) -> int:
    from luxogp.api import replay

    frame = replay(args.controller, [args.goal], character=args.character, backend=args.backend, gait=True)
    row = {k: _jsonable(v) for k, v in frame.iloc[0].to_dict().items()}
    if args.json:
        print(json.dumps(row))
    else:
        width = max(map(len, row))
        for key, value in row.items():
            print(f"{key:<{width}}  {value}")
    return 0


def cmd_check(args: argparse.Namespace) -> int:
    from luxogp.analysis.sidecar import stands
    from luxogp.api import check_config
    from luxogp.character import resolve_character
    from luxogp.config import dump_config

    config = _load(args)
    problem = check_config(config, args.config.parent, str(args.config))
    print(dump_config(config), end="", flush=True)
    sidecar = resolve_character(config.character, args.config.parent)
    standing = stands(sidecar, config.sim.backend)
    if not standing.stands:
        raise LuxoError(standing.sentence(), sidecar)
    print(f"# {standing.sentence()}", file=sys.stderr)
    passive = problem.character.passive
    if passive:
        print(f"# not actuated, so swinging freely: {', '.join(passive)} (list a joint in actuated_joints to drive "
              "it)", file=sys.stderr)
    return 0


def cmd_character(args: argparse.Namespace) -> int:
    from luxogp.analysis.sidecar import init_character

    made = init_character(args.urdf, args.out, name=args.name, force=args.force)
    print(f"wrote {made.path}; what it guessed:")
    for line in made.notes:
        print(f"  {line}")
    for standing in made.standing:
        print(f"  {'ok' if standing.stands else 'NO'}: it {standing.describe()}")
    if not all(s.stands for s in made.standing):
        raise LuxoError("the draft does not stand on every backend: edit it (see its notes), then luxogp check",
                        made.path)
    return 0


def _jsonable(value):
    if hasattr(value, "item"):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _controller_path(path: Path) -> Path:
    from luxogp.results.folder import BEST

    return path / BEST if path.is_dir() else path


def cmd_evaluate(args: argparse.Namespace) -> int:
    from luxogp.analysis import evaluate, parse_goals
    from luxogp.analysis.evaluate import robust_rule
    from luxogp.analysis.gait import hop_rule

    if args.controller.is_dir() and (args.controller / "summary.csv").is_file():
        return _evaluate_sweep(args)
    path = _controller_path(args.controller)
    evaluation = evaluate(path, parse_goals(args.goals), character=args.character, duration=args.duration,
                          backend=args.backend)
    stem = args.out or path.with_name(f"{path.stem}_evaluation")
    written = evaluation.write(stem)
    if args.json:
        rows = [{k: _jsonable(v) for k, v in row.items()} for row in evaluation.cases.to_dict("records")]
        print(json.dumps({"summary": {k: _jsonable(v) for k, v in evaluation.summary.items()}, "goals": rows}))
        return 0
    layout = evaluation.layout
    columns = [c for c in (*layout.params, "final_distance", "hit", "time_to_goal", *layout.terms, "fitness",
                           "take_offs_per_s", "hops", "hop_share") if c in evaluation.cases]
    print(evaluation.cases[columns].to_string(index=False, float_format=lambda v: f"{v:.4f}"))
    s = evaluation.summary
    print(f"\n{s['goals']} goals: mean final error {100 * s['mean_final_error_m']:.2f} cm "
          f"(median {100 * s['median_final_error_m']:.2f}, max {100 * s['max_final_error_m']:.2f}), "
          f"hits {s['hits']}/{s['goals']} within the allotment, {s['within_tolerance_at_end']}/{s['goals']} "
          f"within {100 * s['hit_tolerance_m']:g} cm at the end, falls {s['falls']}")
    print(f"robust: {'yes' if s['robust'] else 'no'} ({robust_rule()})")
    print(f"hops: {'yes' if s['hops'] else 'no'} ({hop_rule()}): on {s['hopping_goals']} of {s['hop_goals']}; "
          f"mean {s['mean_take_offs_per_s']:.1f} take-offs a second, {s['mean_hops']:.1f} hops, "
          f"{s['mean_hop_share']:.0%} of the travel in hops, {s['mean_high_freq']:.0%} of the joints' motion "
          f"above 8 Hz, {s['mean_work_j']:.1f} J of work")
    for column, what in evaluation.task_class.counts.items():
        print(f"{what} on {s[f'{column}_count']}/{s['goals']}")
    audit = evaluation.task_class.audit or {"counts": {}}
    for column, what in audit["counts"].items():
        if f"{column}_audit_count" in s:
            shown = ", ".join(f"{k}: {v}" for k, v in audit["params"].items())
            print(f"{what} on {s[f'{column}_audit_count']}/{s['goals']} (replayed with {shown}; the controller's "
                  f"own settings count fewer)")
    if evaluation.keys is not None:
        _print_keys(evaluation)
    print("wrote " + ", ".join(str(p) for p in written))
    return 0


def _print_keys(evaluation) -> None:
    """The deviation at each key: per key over the goals, then overall."""
    keys = evaluation.keys
    per_key = keys.groupby(["key", "t"], sort=True).agg(
        weight=("weight", "first"), deviation=("deviation", "mean"), angle_deg=("angle_deg", "mean"),
        height_cm=("height_m", lambda v: 100 * v.mean()), position_cm=("position_m", lambda v: 100 * v.mean()))
    print("\nkey poses, mean over the goals (deviation in [0, 1]; joints in degrees, base in cm; "
          "NaN: the key does not say):")
    print(per_key.reset_index().to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    s = evaluation.summary
    print(f"mean joint deviation at the keys {s['mean_key_angle_deg']:.1f} deg, base off its keyed height "
          f"{100 * s['mean_key_height_m']:.1f} cm, off its keyed position {100 * s['mean_key_position_m']:.1f} cm")


def _evaluate_sweep(args: argparse.Namespace) -> int:
    from luxogp.analysis import parse_goals
    from luxogp.analysis.plots import plot_heldout
    from luxogp.results.folder import write_table
    from luxogp.sweep import HELDOUT, evaluate_sweep

    if args.character:
        raise LuxoError("--character applies to one controller, not to a sweep folder", args.controller)
    table = evaluate_sweep(args.controller, parse_goals(args.goals), duration=args.duration)
    path = (args.out or args.controller / HELDOUT).with_suffix(".csv")
    path.parent.mkdir(parents=True, exist_ok=True)
    written = [write_table(table, path), *plot_heldout(table, path, title=args.controller.name)]
    if args.json:
        print(json.dumps([{k: _jsonable(v) for k, v in row.items()} for row in table.to_dict("records")]))
        return 0
    _print_heldout(table)
    print("wrote " + ", ".join(str(p) for p in written))
    _warn_uncollected(args.controller, "evaluate")
    return 0


def _print_heldout(table) -> None:
    """A sweep's held-out table: a line per run, then how many meet the robustness target."""
    from luxogp.analysis.evaluate import robust_rule
    from luxogp.analysis.gait import hop_rule
    from luxogp.analysis.stats import wilson_interval

    shown = table.assign(value=table["value"].astype(str), mean_error_cm=100 * table["mean_final_error_m"])[
        ["value", "seed", "best_of_run_fitness", "mean_error_cm", "hits", "within_tolerance_at_end", "falls",
         "robust", *(["hops"] if "hops" in table else [])]].rename(columns={"within_tolerance_at_end": "at_end"})
    print(shown.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    goals = int(table["goals"].iloc[0])
    robust = int(table["robust"].sum())
    low, high = wilson_interval(robust, len(table))
    print(f"\n{robust} of {len(table)} runs meet the robustness target on {goals} goals ({robust_rule()}); "
          f"95 % Wilson interval {low:.0%}-{high:.0%}")
    if "hops" in table:
        both = int((table["robust"].astype(bool) & table["hops"].eq(True)).sum())  # NaN: scored before hops
        low, high = wilson_interval(both, len(table))
        print(f"{both} of {len(table)} are robust and hop ({hop_rule()}); 95 % Wilson interval {low:.0%}-{high:.0%}")


def _warn_uncollected(sweep_dir: Path, command: str) -> None:
    """Say so when runs finished after the sweep folder's tables were written."""
    from luxogp.sweep import uncollected_runs

    missing = uncollected_runs(sweep_dir) if (sweep_dir / "summary.csv").is_file() else []
    if missing:
        print(f"luxogp: {sweep_dir}: {len(missing)} finished run(s) are not in its summary.csv yet "
              f"({', '.join(str(p.relative_to(sweep_dir)) for p in missing[:3])}"
              f"{', ...' if len(missing) > 3 else ''}); run the sweep command again to collect them "
              f"(it skips finished runs), then {command} again", file=sys.stderr)


def cmd_sweep(args: argparse.Namespace) -> int:
    from luxogp.config import parse_overrides
    from luxogp.errors import Interrupted
    from luxogp.results.folder import BEST
    from luxogp.results.progress import SweepProgress
    from luxogp.results.signals import GracefulStop
    from luxogp.sweep import CLAIMS, HELDOUT, check_sweep, load_sweep, run_config, run_folder, run_sweep

    sweep, base = load_sweep(args.sweep)
    extra = dict(parse_overrides(args.overrides, str(args.sweep)))
    if args.workers is not None:
        extra["workers"] = args.workers
    if args.scheduler:
        extra |= {"parallel.engine": "dask", "parallel.address": args.scheduler}
    out = args.out or Path("runs") / "sweeps" / sweep.name
    check_sweep(sweep, base, args.sweep, out, extra, force=args.force)  # refusals come before the progress bar
    generations = {(label, seed): run_config(sweep, base, {**overrides, **extra}, seed).gp.generations
                   for label, overrides in sweep.variants() for seed in sweep.seeds}
    bar = SweepProgress(generations, enabled=not args.quiet, name=sweep.name)
    stop = GracefulStop()
    taken = []

    def on_run(label: str, seed: int, state: str) -> None:
        bar.start_run((label, seed), f"{sweep.vary}={label} seed {seed}", state)
        if state == "taken":
            taken.append((label, seed))

    try:
        with stop:
            _, summary = run_sweep(args.sweep, out, extra=extra, stop=stop, hooks=[bar.update], on_run=on_run,
                                   force=args.force)
    except (Interrupted, KeyboardInterrupt):
        bar.close()
        print(f"luxogp: sweep interrupted; finished runs and the last checkpoint are kept. Go on with: "
              f"luxogp sweep {shlex.quote(str(args.sweep))} --out {shlex.quote(str(out))}", file=sys.stderr)
        return stop.exit_code
    finally:
        bar.close()
    print(summary.to_string(index=False) if len(summary) else "no finished runs yet")
    held = out / f"{HELDOUT}.csv"
    if sweep.heldout is not None and held.is_file():
        import pandas as pd

        print(f"\nheld out ({sweep.heldout}), each run's best:")
        _print_heldout(pd.read_csv(held))
    from luxogp.report import write_sweep_report
    from luxogp.sweep import tables_lock

    with tables_lock(out):  # from the tables as they are, not as another process rewrites them
        report = write_sweep_report(out)[0]
    print(f"sweep folder: {out} (report: {report})")
    taken = [run for run in taken if not (run_folder(out, *run) / BEST).exists()]  # some finished meanwhile
    if taken:
        print(f"luxogp: {len(taken)} run(s) are under way in another process and are not in these tables yet; "
              f"the last process to finish writes them whole (a claim left by a dead process of another "
              f"machine stays in {shlex.quote(str(out / CLAIMS))}: delete it to run that run here)",
              file=sys.stderr)
    return 0


def cmd_plot(args: argparse.Namespace) -> int:
    from luxogp.analysis.plots import plot_best_of_run, plot_sweep

    paths = plot_best_of_run(args.sweep_dir) if args.best_of_run else plot_sweep(args.sweep_dir, column=args.column)
    for path in paths:
        print(f"wrote {path}")
    _warn_uncollected(args.sweep_dir, "plot")
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    from luxogp.report import write_report

    for path in write_report(args.folder):
        print(f"wrote {path}")
    return 0


def cmd_serve(args: argparse.Namespace) -> int:
    from luxogp.report.serve import serve

    serve(args.folder, args.host, args.port)
    return 0


def cmd_list(args: argparse.Namespace) -> int:
    from luxogp.character import available_characters
    from luxogp.registry import REGISTRIES, task_terms, tolerating

    def catalog(kind: str):
        if kind == "characters":
            return [e for _, e in sorted(available_characters().items())]
        return task_terms() if kind == "terms" else REGISTRIES[kind].entries()

    kinds = [args.kind] if args.kind else list(REGISTRIES)
    with tolerating() as broken:  # a broken plugin is said at the end; what works is listed
        for n, kind in enumerate(kinds):
            entries = catalog(kind)
            if len(kinds) > 1:
                print(("\n" if n else "") + f"{kind}:")
            width = max((len(e.name) for e in entries), default=0)
            for e in entries:
                print(f"  {e.name:<{width}}  {e.description or '-'}  [{e.origin}]")
            if not entries:
                print("  (none)")
        for line in broken:
            print(f"luxogp: error: {line}", file=sys.stderr)
    return 2 if broken else 0


COMMANDS = {"run": cmd_run, "list": cmd_list, "replay": cmd_replay, "check": cmd_check, "character": cmd_character,
            "export": cmd_export,
            "evaluate": cmd_evaluate, "sweep": cmd_sweep, "plot": cmd_plot, "report": cmd_report, "serve": cmd_serve}

if __name__ == "__main__":
    sys.exit(main())
