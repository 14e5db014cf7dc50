"""Parameter sweeps: one base config, one parameter varied, several seeds (GP-97 §4).

A sweep file::

    name: population
    base: ../lamp_hop_table1.yaml      # relative to the sweep file
    set: {gp.generations: 35, cases.count: 3}
    vary: gp.population
    values: [10, 50, 100]              # or mappings: {label: t6, set: {gp.tournament_size: 6}}
    seeds: [1, 2, 3]
    heldout: "0.05:0.60:20"            # optional: score each finished run's best on these goals

Each (value, seed) run gets its own run folder under the sweep folder; a sweep
started again skips the runs that finished.  Several ``luxogp sweep`` processes
may share one sweep folder (one per core or per machine): each claims a run in
``.claims/`` before it starts it, and leaves the runs others have claimed.  Three
rules keep a sweep folder honest:

- a run is run by one process at a time: its claim is an OS lock
  (:func:`luxogp.results.folder.claim`), so of processes that find it free or dead at
  once exactly one gets it;
- the sweep's own values and seeds label the runs, so an override of a key it
  varies (or of ``seed``) is refused, and a run folder that holds evolved work
  (finished or checkpointed) under another config than the sweep now asks for
  is refused before anything runs, unless ``force`` reruns it;
- the tables are written from one read of the run folders, under the sweep
  folder's lock, so the last process to write them has seen every run finished
  before it.

The sweep writes ``runs.csv`` (every run's per-generation log, tagged by value and
seed), ``summary.csv`` (a row per run), ``by_value.csv`` (a row per value, over its
seeds) and, once two values have several seeds each, ``compare.csv`` (exact tests
between every such pair of values).  It rewrites them each time one of its runs
finishes, so a sweep that stops (or a machine that goes away) keeps the tables of every
run finished so far.

With ``heldout`` (goals in ``luxogp evaluate --goals`` form) each run's best controller
is scored on those goals as soon as the run finishes: ``heldout.csv``, ``.png`` and
``.json`` in the run folder, and a row per run in the sweep folder's ``heldout.csv``
(with ``heldout.png``), the table ``luxogp evaluate SWEEP_DIR`` writes.  Adding
``heldout`` to a sweep whose runs have finished scores them when the sweep is run
again, without running them.
"""

from __future__ import annotations

import contextlib
import json
import re
from collections.abc import Callable, Iterator
from itertools import combinations
from pathlib import Path
from typing import Any

import pandas as pd
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from luxogp.analysis.stats import cliffs_delta, computational_effort, fisher_p, holm, rank_sum_p
from luxogp.analysis.tables import GOOD, finished_runs, read_table
from luxogp.config import RunConfig, load_config, moved_key, read_yaml
from luxogp.core.schema import describe
from luxogp.errors import ConfigError, LuxoError
from luxogp.results.folder import BEST, CACHE_JOURNAL, CHECKPOINT, CONFIG, LOG, claim, exclusive, write_table


class Variant(BaseModel):
    model_config = ConfigDict(extra="forbid")
    label: str | None = None
    set: dict[str, Any] = Field(default_factory=dict)


class SweepConfig(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str = "sweep"
    base: str
    set: dict[str, Any] = Field(default_factory=dict)
    vary: str
    values: list[Variant | float | int | str | bool] = Field(min_length=1)
    seeds: list[int] = Field(default_factory=lambda: [1], min_length=1)
    heldout: str | None = None  # goals each finished run's best is scored on, as ``luxogp evaluate --goals``

    def heldout_goals(self) -> list | None:
        """The held-out goals, parsed; None without ``heldout``."""
        from luxogp.analysis.evaluate import parse_goals

        return None if self.heldout is None else parse_goals(self.heldout)

    def variants(self) -> list[tuple[str, dict[str, Any]]]:
        """(label, overrides) for each value."""
        out = []
        for value in self.values:
            if isinstance(value, Variant):
                overrides = dict(value.set)
                label = value.label or ",".join(f"{k}={v}" for k, v in overrides.items())
            else:
                overrides = {self.vary: value}
                label = str(value)
            out.append((label, overrides))
        labels = [label for label, _ in out]
        if len(set(labels)) != len(labels):
            raise ValueError("values must have distinct labels")
        return out


def load_sweep(path: str | Path) -> tuple[SweepConfig, Path]:
    path = Path(path)
    raw = read_yaml(path)
    try:
        sweep = SweepConfig.model_validate(raw)
        sweep.variants()
    except (ValidationError, ValueError) as exc:
        message = describe(exc, raw, SweepConfig) if isinstance(exc, ValidationError) else str(exc)
        raise ConfigError(message, path) from None
    try:
        sweep.heldout_goals()
    except LuxoError as exc:
        raise ConfigError(f"heldout: {exc.message.replace('--goals ', '')}", path) from None
    base = (path.parent / sweep.base).resolve()
    for _label, overrides in sweep.variants():  # every run's config must validate before anything runs
        for seed in sweep.seeds:
            run_config(sweep, base, overrides, seed)
    return sweep, base


def run_config(sweep: SweepConfig, base: Path, overrides: dict[str, Any], seed: int) -> RunConfig:
    merged = {**sweep.set, **overrides, "seed": seed, "export.enabled": False}
    return load_config(base, overrides=merged)


def slug(label: str) -> str:
    return re.sub(r"[^A-Za-z0-9._=-]+", "_", label).strip("_") or "value"


def run_folder(out: Path, label: str, seed: int) -> Path:
    """The run folder of one (value, seed) of a sweep folder."""
    return out / slug(str(label)) / f"seed{seed}"


def varied_keys(sweep: SweepConfig) -> list[str]:
    """The config keys the sweep sets itself for each run: what it varies, and ``seed``."""
    keys = {"seed"}
    for value in sweep.values:
        keys |= set(value.set) if isinstance(value, Variant) else {sweep.vary}
    return sorted(keys)


def check_overrides(sweep: SweepConfig, extra: dict[str, Any] | None, path: str | Path) -> None:
    """Refuse an override of a key the sweep varies: every run would be labelled with a value it did not run."""
    for given in extra or {}:
        key = moved_key(given)  # task.pace is task.params.pace
        for varied in map(moved_key, varied_keys(sweep)):
            if key == varied or key.startswith(f"{varied}.") or varied.startswith(f"{key}."):
                what = ("runs each of its seeds (seeds: in the sweep file)" if varied == "seed"
                        else f"varies {varied} over its values (values: in the sweep file)")
                raise ConfigError(f"--set {given}: the sweep {what}; change the sweep file, or run one config "
                                  f"with luxogp run", path)
        if key == "export" or key.startswith("export."):
            raise ConfigError(f"--set {key}: a sweep's runs do not export; export a run's best "
                              f"afterwards with luxogp export", path)


def changed_runs(sweep: SweepConfig, base: Path, out: Path,
                 extra: dict[str, Any] | None = None) -> list[tuple[Path, str]]:
    """Run folders holding evolved work (finished or checkpointed) under another config than the sweep asks for.

    Each with what differs (``gp.population 6, now 30``).  Settings that change how fast a
    run goes, not what it finds (``workers``, ``parallel``), do not count.
    """
    changed = []
    for label, overrides in sweep.variants():
        for seed in sweep.seeds:
            run_dir = run_folder(out, label, seed)
            if (run_dir / BEST).is_file() or (run_dir / CHECKPOINT).is_file():
                difference = config_difference(run_dir, run_config(sweep, base, {**overrides, **(extra or {})}, seed))
                if difference is not None:
                    changed.append((run_dir, difference))
    return changed


def refuse_changed(out: Path, changed: list[tuple[Path, str]]) -> None:
    """The one-line refusal of a sweep folder whose runs ran under other configs."""
    (first, difference), more = changed[0], len(changed) - 1
    raise LuxoError(f"{len(changed)} run(s) here ran with another config than the sweep now asks for "
                    f"({first.relative_to(out)}: {difference}{f'; and {more} more' if more else ''}): they are "
                    f"neither done nor rerun; rerun them with --force, or write this sweep to another --out", out)


def check_sweep(sweep: SweepConfig, base: Path, path: str | Path, out: Path, extra: dict[str, Any] | None,
                *, force: bool = False) -> None:
    """Refuse, before anything runs, what would mislabel a run: overrides of varied keys, runs of other configs."""
    check_overrides(sweep, extra, path)
    changed = changed_runs(sweep, base, Path(out), extra)
    if changed and not force:
        refuse_changed(Path(out), changed)


def run_sweep(path: str | Path, out: str | Path, *, extra: dict[str, Any] | None = None,
              on_run: Callable[[str, int, str], None] | None = None, hooks=(),
              stop: Callable[[], bool] | None = None, force: bool = False) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Run (or finish) every (value, seed) of the sweep; return the tidy log and the summary.

    ``stop`` is passed to each run (see :func:`luxogp.api.run`): when it turns true
    the run under way ends after its next checkpoint with :class:`~luxogp.errors.Interrupted`,
    and running the sweep again goes on from there.  ``extra`` overrides every run's config
    (not a key the sweep varies); run folders that ran under another config than the sweep
    now asks for are refused before anything runs (:class:`~luxogp.errors.LuxoError`), or
    with ``force`` run again with this one.
    """
    from luxogp.api import resume_run, run

    sweep, base = load_sweep(path)
    out = Path(out)
    check_sweep(sweep, base, path, out, extra, force=force)
    goals = sweep.heldout_goals()
    out.mkdir(parents=True, exist_ok=True)
    for label, overrides in sweep.variants():
        for seed in sweep.seeds:
            run_dir = run_folder(out, label, seed)
            config = run_config(sweep, base, {**overrides, **(extra or {})}, seed)
            with claim(out / CLAIMS / f"{run_dir.parent.name}__{run_dir.name}") as holder:
                finished = (run_dir / BEST).is_file()  # maybe just now by another process
                difference = config_difference(run_dir, config) if finished else None
                if finished and difference is None:
                    state = "done"
                elif holder is not None:
                    state = "taken"
                elif finished and not force:  # finished since we looked, by a sweep asking for another config
                    refuse_changed(out, [(run_dir, difference)])
                else:
                    resumable = (run_dir / CHECKPOINT).is_file() and not finished \
                        and config_difference(run_dir, config) is None
                    state = "resume" if resumable else "start"  # an interrupted run goes on where it stopped
                if on_run:
                    on_run(label, seed, state)
                if state == "resume":  # with this sweep's workers and engine: they do not change results
                    resume_run(run_dir, overrides=speed_overrides(config), hooks=hooks, stop=stop)
                elif state == "start":
                    run(config, out=run_dir, force=True, hooks=hooks, base_dir=base.parent, stop=stop)
                if goals is not None and state in ("resume", "start"):
                    score_heldout(run_dir, sweep.heldout, goals)
            # a run that finished before the sweep asked for these goals is scored, not run again
            rescored = state == "done" and goals is not None and heldout_of(run_dir, sweep.heldout) is None
            if rescored:
                score_heldout(run_dir, sweep.heldout, goals)
            if state in ("resume", "start") or rescored:
                collect(sweep, out)  # the tables stay current: nothing finished is lost if the sweep stops
    return collect(sweep, out)


def speed_overrides(config: RunConfig) -> list[str]:
    """``--set`` items giving a resumed run ``config``'s workers and parallel engine."""
    data = config.to_dict()
    items = [f"workers={json.dumps(data['workers'])}"]
    items += [f"parallel.{key}={json.dumps(value)}" for key, value in data["parallel"].items()]
    return items


HELDOUT = "heldout"  # a run folder's held-out evaluation: heldout.csv, heldout.png, heldout.json


def score_heldout(run_dir: Path, spec: str, goals: list) -> None:
    """Score a finished run's best controller on ``goals`` (parsed from ``spec``); write it into the run folder."""
    from luxogp.analysis.evaluate import evaluate
    from luxogp.results.folder import atomic_write

    evaluation = evaluate(run_dir / BEST, goals)
    evaluation.write(run_dir / HELDOUT)
    record = {"goals": spec, "summary": evaluation.summary}
    atomic_write(run_dir / f"{HELDOUT}.json", json.dumps(record, indent=1) + "\n")


def heldout_row(run, summary: dict[str, Any]) -> dict[str, Any]:
    """A row of a sweep folder's ``heldout.csv``: the run's keys in ``summary.csv`` and its evaluation summary."""
    return {"order": run.order, "value": run.value, "seed": run.seed,
            "best_of_run_fitness": run.best_of_run_fitness, **summary}


def heldout_of(run_dir: Path, spec: str) -> dict[str, Any] | None:
    """The summary of a run's held-out evaluation on the goals ``spec``; None if it has none for them."""
    try:
        record = json.loads((run_dir / f"{HELDOUT}.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(record, dict) or record.get("goals") != spec or not isinstance(record.get("summary"), dict):
        return None
    return record["summary"]


CLAIMS = ".claims"
TABLES = ".tables"  # in CLAIMS: the lock on the sweep folder's tables




def config_difference(run_dir: Path, config: RunConfig) -> str | None:
    """What differs between the config a run folder ran with and ``config`` (``key old, now new``); None if nothing.

    As a checkpoint is checked: ``workers`` and ``parallel`` change how fast a run goes, not what it finds.
    """
    from luxogp.results.checkpoint import UNHASHED, config_hash

    try:
        ran = load_config(run_dir / CONFIG)
    except ConfigError as exc:
        return f"its {CONFIG} does not load ({exc.message})"
    if config_hash(ran) == config_hash(config):
        return None
    old, new = _flat(ran.to_dict()), _flat(config.to_dict())
    keys = [k for k in sorted(old.keys() | new.keys())
            if k.split(".")[0] not in UNHASHED and old.get(k) != new.get(k)]
    if not keys:
        return "its config differs"
    shown = ", ".join(f"{k} {old.get(k)!r}, now {new.get(k)!r}" for k in keys[:2])
    return shown + (f" and {len(keys) - 2} more" if len(keys) > 2 else "")


def _flat(data: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    out = {}
    for key, value in data.items():
        if isinstance(value, dict) and value:
            out |= _flat(value, f"{prefix}{key}.")
        else:
            out[f"{prefix}{key}"] = value
    return out


def simulated_seconds(run_dir: Path) -> float | None:
    """The simulated time a run spent (s): every case in its evaluation journal, at the case's own length.

    Each distinct (individual, goal) case is simulated once and journalled, training, validation
    and tuning alike, so the journal is the run's whole cost.  A case lasts its allotment and the
    rest window; with hop's ``pace`` the allotment grows with the goal (the case's first parameter),
    so arms with different case lengths are compared in seconds, not in cases.  None without a
    journal (tables written before runs kept one).
    """
    journal = run_dir / CACHE_JOURNAL
    if not journal.is_file():
        return None
    task = load_config(run_dir / CONFIG).task
    seconds: dict[float, float] = {}  # a case's length by its goal distance (the task's allotment, once each)
    total = 0.0
    with open(journal, encoding="utf-8") as f:
        for line in f:
            if not line.strip():
                continue
            _key, cases = json.loads(line)
            for case in cases:
                goal = float(case[0])
                if goal not in seconds:
                    seconds[goal] = task.allotment(goal) + task.rest_time
                total += seconds[goal]
    return total


@contextlib.contextmanager
def tables_lock(out: Path) -> Iterator[None]:
    """The sweep folder's lock on its tables (``.claims/.tables``): one process at a time reads and writes them."""
    with exclusive(Path(out) / CLAIMS / TABLES):
        yield


def collect(sweep: SweepConfig, out: Path) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Gather the finished runs into ``runs.csv``, ``summary.csv`` and the tables made from them.

    All from one read of the run folders under :func:`tables_lock`, so that of processes that
    finish runs at once, the one that writes last has read every run finished before it.
    """
    with tables_lock(out):
        return _collect(sweep, Path(out))


def _collect(sweep: SweepConfig, out: Path) -> tuple[pd.DataFrame, pd.DataFrame]:
    logs, rows = [], []
    for order, (label, _) in enumerate(sweep.variants()):
        for seed in sweep.seeds:
            run_dir = run_folder(out, label, seed)
            if not (run_dir / BEST).is_file():
                continue
            log = pd.read_csv(run_dir / LOG)
            log.insert(0, "seed", seed)
            log.insert(0, "value", label)
            log.insert(0, "order", order)
            logs.append(log)
            good = log.loc[log["best_fitness"] < GOOD, "individuals"]
            good_final = log.loc[log["best_final_fitness"] < GOOD, "individuals"]
            rows.append({
                "order": order, "value": label, "seed": seed,
                # with validation goals the best of run is scored on them (best_of_run); before, on training
                "best_of_run_fitness": float(log["best_of_run"].iloc[-1] if "best_of_run" in log
                                             else log["best_final_fitness"].min()),
                "final_best_fitness": float(log["best_fitness"].iloc[-1]),
                "best_hits": int(log["best_hits"].iloc[-1]),
                "individuals": int(log["individuals"].iloc[-1]),
                "simulated": int(log["simulated"].sum()),  # examined less those known already
                # fitness cases simulated, validation included: the budget arms are compared at
                "simulations": int(log["simulations"].sum()) if "simulations" in log else None,
                "simulated_s": simulated_seconds(run_dir),  # the same, in simulated seconds
                "last_improvement": int(log["best_of_run_generation"].iloc[-1]) if "best_of_run" in log else None,
                "examined_to_good": int(good.iloc[0]) if len(good) else None,
                "examined_to_good_full_phase": int(good_final.iloc[0]) if len(good_final) else None,
                "wall_s": float(log["wall_s"].sum()),  # per generation, so a resumed run counts whole
            })
    tidy = pd.concat(logs, ignore_index=True) if logs else pd.DataFrame()
    summary = pd.DataFrame(rows)
    write_table(tidy, out / "runs.csv")
    write_table(summary, out / "summary.csv")
    if len(summary):
        write_table(by_value(summary), out / "by_value.csv")
        pairs = compare(summary)
        if len(pairs):
            write_table(pairs, out / "compare.csv")
    if sweep.heldout is not None:
        _collect_heldout(sweep, out, summary)
    return tidy, summary


def _collect_heldout(sweep: SweepConfig, out: Path, summary: pd.DataFrame) -> None:
    """The sweep folder's ``heldout.csv`` and plot, from the runs scored on the sweep's goals so far."""
    from luxogp.analysis.plots import plot_heldout

    rows = []
    for run in summary.itertuples():
        scored = heldout_of(run_folder(out, run.value, run.seed), sweep.heldout)
        if scored is not None:
            rows.append(heldout_row(run, scored))
    if rows:
        table = pd.DataFrame(rows)
        write_table(table, out / f"{HELDOUT}.csv")
        plot_heldout(table, out / f"{HELDOUT}.csv", title=out.name)


def uncollected_runs(sweep_dir: str | Path) -> list[Path]:
    """Finished run folders of a sweep folder that its ``summary.csv`` does not list yet.

    A sweep writes ``summary.csv`` when it ends, so runs that finished since (in
    another sweep process, or before an interrupted sweep's end) are missing from it.
    """
    sweep_dir = Path(sweep_dir)
    runs = read_table(sweep_dir / "summary.csv")
    listed = {run_folder(sweep_dir, run.value, run.seed) for run in runs.itertuples()}
    return sorted(p.parent for p in sweep_dir.glob(f"*/seed*/{BEST}") if p.parent not in listed)


def by_value(summary: pd.DataFrame) -> pd.DataFrame:
    """One row per value, over its seeds: medians and quartiles of what the paper compares.

    ``reached_good`` counts the seeds whose best at full phase fell below 0.5; the
    examined-to-good median is over those seeds only (the others never got there).
    ``effort_99`` is Koza's computational effort for that threshold: individuals to
    examine, in independent runs of this setting, to get below 0.5 with 99 %
    probability (empty when no seed got there).
    """
    rows = []
    for (_order, value), runs in summary.groupby(["order", "value"], sort=True):
        fit = runs["best_of_run_fitness"]
        good = runs["examined_to_good_full_phase"].dropna()
        effort = computational_effort([None if pd.isna(x) else int(x) for x in runs["examined_to_good_full_phase"]])
        rows.append({
            "value": value, "seeds": len(runs),
            "best_of_run_median": float(fit.median()), "best_of_run_q1": float(fit.quantile(0.25)),
            "best_of_run_q3": float(fit.quantile(0.75)), "best_of_run_min": float(fit.min()),
            "reached_good": int(len(good)),
            "examined_to_good_median": float(good.median()) if len(good) else None,
            "effort_99": effort[0] if effort else None,
            "best_hits_median": float(runs["best_hits"].median()),
            "individuals": int(runs["individuals"].median()),
            "simulated_median": float(runs["simulated"].median()),
            "wall_s_median": float(runs["wall_s"].median()),
        })
    return pd.DataFrame(rows)


def compare(summary: pd.DataFrame) -> pd.DataFrame:
    """Every pair of values that both have at least two seeds: is one better over its seeds?

    ``delta`` is Cliff's delta of the best-of-run fitness (φ = 1), positive when the
    first value's runs end lower (better); ``p_fitness`` the exact two-sided rank-sum
    p-value and ``p_fitness_holm`` the same Holm-adjusted over the sweep's pairs;
    ``p_good`` Fisher's exact test on the seeds that fell below 0.5.  An empty table
    when fewer than two values have two seeds.
    """
    groups = [(value, runs) for (_order, value), runs in summary.groupby(["order", "value"], sort=True)
              if len(runs) >= 2]
    rows = []
    for (first, a), (second, b) in combinations(groups, 2):
        fa, fb = a["best_of_run_fitness"].tolist(), b["best_of_run_fitness"].tolist()
        good_a = int(a["examined_to_good_full_phase"].notna().sum())
        good_b = int(b["examined_to_good_full_phase"].notna().sum())
        rows.append({
            "first": first, "second": second, "seeds_first": len(fa), "seeds_second": len(fb),
            "median_first": float(pd.Series(fa).median()), "median_second": float(pd.Series(fb).median()),
            "delta": cliffs_delta(fa, fb), "p_fitness": rank_sum_p(fa, fb),
            "good_first": good_a, "good_second": good_b, "p_good": fisher_p(good_a, len(fa), good_b, len(fb)),
        })
    table = pd.DataFrame(rows)
    if len(table):
        table.insert(table.columns.get_loc("p_fitness") + 1, "p_fitness_holm", holm(table["p_fitness"].tolist()))
    return table


def evaluate_sweep(sweep_dir: str | Path, goals: list[float], duration: float | None = None) -> pd.DataFrame:
    """Every finished run of a sweep folder, its best controller on ``goals``: a row per run.

    Written to ``heldout.csv`` in the sweep folder by the CLI; the columns are the
    sweep summary's keys (order, value, seed, best-of-run fitness) and the
    evaluation summary, with ``robust`` marking the runs that meet the target.
    """
    from luxogp.analysis.evaluate import evaluate
    from luxogp.results.folder import BEST

    sweep_dir = Path(sweep_dir)
    runs = finished_runs(sweep_dir / "summary.csv")
    rows = []
    for run in runs.itertuples():
        controller = run_folder(sweep_dir, run.value, run.seed) / BEST
        rows.append(heldout_row(run, evaluate(controller, goals, duration=duration).summary))
    return pd.DataFrame(rows)
