"""A controller on goals it was not trained on: per goal and overall (GP-97's "robust" claim)."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from luxogp.analysis.gait import HOP_GOAL, hopping_goals
from luxogp.analysis.replay import ControllerContext, load_controller, replay
from luxogp.core.exact import median, nanmean
from luxogp.core.schema import MAX_CASE_TIME, MAX_GOAL, shown, span
from luxogp.errors import LuxoError
from luxogp.gp.controller import Controller
from luxogp.results.folder import atomic_write, write_table
from luxogp.tasks.fitness import Layout

DEFAULT_GOALS = "0.05:0.60:20"
#: luxogp's reading of GP-97's "robust" claim: on held-out goals over [5, 60] cm, read at the
#: end of the case, a mean final error of at most 3 cm, at least half of them ending within the
#: hit tolerance of the goal, and falls on at most a tenth of them.
ROBUST_ERROR_M = 0.03
ROBUST_END_RATE = 0.5
ROBUST_FALL_RATE = 0.1


def is_robust(summary: dict) -> bool:
    """The target, from an evaluation summary (see :data:`ROBUST_ERROR_M`)."""
    n = summary["goals"]
    return bool(summary["mean_final_error_m"] <= ROBUST_ERROR_M
                and summary["within_tolerance_at_end"] >= ROBUST_END_RATE * n
                and summary["falls"] <= ROBUST_FALL_RATE * n)


def robust_rule() -> str:
    return (f"mean final error <= {100 * ROBUST_ERROR_M:g} cm, at least {ROBUST_END_RATE:.0%} of the goals ending "
            f"within the hit tolerance, falls on at most {ROBUST_FALL_RATE:.0%}")


GOALS_FORMS = ("LOW:HIGH:N (N evenly spaced), a comma-separated list, or for a task whose cases have "
               "several parameters points such as 0.3@45 (each parameter a number or LOW:HIGH:N, joined by @)")


MAX_CASES = 10_000  # held-out cases one --goals may give


def parse_goals(text: str) -> list[float | tuple[float, ...]]:
    """Held-out cases: goal distances (m), or points of several parameters.

    Items are separated by commas; an item is one field, or several joined by ``@`` (a
    case of several parameters, in the task's order: ``0.3@45`` is 0.3 m at 45 degrees for
    ``goal_in_plane``).  A field is a number or ``LOW:HIGH:N`` (N evenly spaced values); an
    item stands for every combination of its fields, so ``0.05:0.60:5@-60:60:4`` is a grid
    of 20 cases.  The number of cases is counted before any is made (at most 10,000); each
    is checked against the controller's task when it is replayed.
    """
    import itertools

    shown_text = text if len(text) <= 80 else text[:77] + "..."
    items = []
    total = 0
    try:
        for item in text.split(","):
            if not item.strip():
                continue
            fields = [_field(f) for f in item.split("@")]
            if len(fields) > 16:
                raise ValueError
            total += math.prod(n for _, _, n in fields)
            if total > MAX_CASES:
                raise LuxoError(f"--goals gives more than {MAX_CASES:,} cases (at most {MAX_CASES:,}): {shown_text!r}")
            items.append(fields)
    except ValueError:
        raise LuxoError(f"--goals expects {GOALS_FORMS}; got {shown_text!r}") from None
    if not items:
        raise LuxoError(f"--goals gives no goal: {shown_text!r}")
    if len({len(fields) for fields in items}) > 1:
        raise LuxoError(f"--goals mixes cases of different numbers of parameters: {shown_text!r}")
    cases: list[float | tuple[float, ...]] = []
    for fields in items:
        values = [np.linspace(low, high, n).tolist() for low, high, n in fields]
        cases += values[0] if len(values) == 1 else [tuple(c) for c in itertools.product(*values)]
    if len(items[0]) == 1:
        for goal in cases:
            if not 0.0 <= goal <= MAX_GOAL:
                raise LuxoError(f"--goals {shown(goal)}: a goal distance is {span(0.0, MAX_GOAL, 'm')}")
    return cases


def _field(text: str) -> tuple[float, float, int]:
    """``LOW:HIGH:N`` or a number (``X:X:1``), every number finite and within ±1e6."""
    parts = text.split(":")
    if len(parts) == 1:
        low = high = _finite(parts[0])
        n = 1
    elif len(parts) == 3:
        low, high = _finite(parts[0]), _finite(parts[1])
        n = int(parts[2])
    else:
        raise ValueError(text)
    if n < 1 or n > MAX_CASES:
        raise ValueError(text)
    return low, high, n


def _finite(text: str) -> float:
    value = float(text)
    if not (math.isfinite(value) and abs(value) <= 1e6):
        raise LuxoError(f"--goals must give finite numbers within ±1e6, got {text.strip()[:40]!r}")
    return value


@dataclass
class Evaluation:
    cases: pd.DataFrame  # one row per goal, columns as best_cases.csv
    summary: dict[str, float]
    layout: Layout | None = None  # the task's columns and terms
    keys: pd.DataFrame | None = None  # a task with key poses: the deviation at each key, a row per (goal, key)
    task_class: type | None = None  # the controller's task

    def write(self, stem: Path) -> list[Path]:
        """``<stem>.csv`` and ``<stem>.png`` (final error against goal distance); makes stem's folder."""
        try:
            stem.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise LuxoError(f"cannot make the output folder: {exc.strerror}", stem.parent) from None
        csv = write_table(self.cases, stem.with_suffix(".csv"))
        written = [csv, plot_errors(self, stem.with_suffix(".png"))]
        if self.keys is not None:
            written.append(write_table(self.keys, stem.with_name(f"{stem.name}_keys.csv")))
        return written


def evaluate(controller: str | Path | Controller | ControllerContext, goals: list,
             character: str | None = None, duration: float | None = None, backend: str | None = None) -> Evaluation:
    """Replay ``controller`` on ``goals``; ``duration`` (s) replaces the allotment it was evolved with, ``backend``
    the physics backend (with a warning: see :func:`luxogp.api.load_controller`)."""
    ctx = (controller if isinstance(controller, ControllerContext)
           else load_controller(controller, character, backend=backend))
    if duration is not None:
        if not (math.isfinite(duration) and 0.01 <= duration <= MAX_CASE_TIME):
            raise LuxoError(f"duration: {shown(duration)} s is outside {span(0.01, MAX_CASE_TIME, 's')}")
        ctx = dataclasses.replace(ctx, task=ctx.task.model_copy(update={"duration": float(duration)}))
    cases = replay(ctx, goals, gait=True)  # which checks the cases' shape against the task's
    tol = ctx.task.hit_tolerance
    col = lambda name: cases[name].to_numpy(float).tolist()  # noqa: E731 - plain floats, exact sums below
    summary = {
        "goals": len(cases),
        "hit_tolerance_m": float(tol),
        "mean_final_error_m": nanmean(col("final_distance")),
        "median_final_error_m": median(v for v in col("final_distance") if not math.isnan(v)),
        "max_final_error_m": float(cases["final_distance"].max()),
        "hits": int(cases["hit"].sum()),
        "hit_rate": int(cases["hit"].sum()) / len(cases),
        "within_tolerance_at_end": int((cases["final_distance"] <= tol).sum()),
        "mean_time_to_goal_s": nanmean(col("time_to_goal")) if cases["hit"].any() else math.nan,
        "falls": int(cases[ctx.layout.fall].sum()),
        "failed": int(cases["failed"].sum()),
        "mean_fitness": nanmean(col("fitness")),
    }
    for term in ctx.layout.terms:  # the task's style terms
        summary[f"mean_{term}"] = nanmean(col(term))
    for column in ctx.task_class.counts:  # cases a task counts (limbo: those that touched the pole)
        summary[f"{column}_count"] = int((cases[column] > 0).sum())
    audit = ctx.task_class.audit  # limbo: the pole touched by any link, not only the head
    if audit and any(ctx.task.params.get(k) != v for k, v in audit["params"].items()):
        wider = dataclasses.replace(ctx, task=ctx.task.model_copy(update={"params": {**ctx.task.params,
                                                                                     **audit["params"]}}))
        seen = replay(wider, goals)
        for column in audit["counts"]:
            summary[f"{column}_audit_count"] = int((seen[column] > 0).sum())
    summary["robust"] = is_robust(summary)
    distance = ctx.layout.params[0]
    far = cases[cases[distance] >= HOP_GOAL]
    summary["hop_goals"] = len(far)  # the goals on which a controller that hops must hop
    summary["hopping_goals"] = int(hopping_goals(far).sum())
    for column in ("take_offs_per_s", "hops", "hop_share", "high_freq", "work_j"):
        summary[f"mean_{column}"] = nanmean(col(column))
    summary["hops"] = bool(len(far)) and summary["hopping_goals"] == len(far)  # as luxogp.analysis.gait.hops
    keys = ctx.task_class.key_report(ctx, list(goals))  # a table of its own (key poses), or None
    if keys is not None:
        summary["mean_key_angle_deg"] = nanmean(keys["angle_deg"].to_numpy(float).tolist())
        summary["mean_key_height_m"] = nanmean(keys["height_m"].to_numpy(float).tolist())
        summary["mean_key_position_m"] = nanmean(keys["position_m"].to_numpy(float).tolist())
    return Evaluation(cases, summary, ctx.layout, keys, ctx.task_class)


def plot_errors(evaluation: Evaluation, path: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import io

    import matplotlib.pyplot as plt

    cases = evaluation.cases
    fig, ax = plt.subplots(figsize=(6.4, 4), constrained_layout=True)
    hit = cases["hit"].astype(bool)
    s = evaluation.summary
    params = evaluation.layout.params if evaluation.layout is not None else ("goal",)
    if len(params) > 1:  # cases of several parameters: the first two as axes, the final error as colour
        x, y = cases[params[0]], cases[params[1]]
        dots = ax.scatter(100 * x, y, c=100 * cases["final_distance"], cmap="viridis_r", s=60, zorder=3)
        ax.scatter(100 * x[hit], y[hit], facecolors="none", edgecolors="tab:green", s=140, label="hit", zorder=4)
        fig.colorbar(dots, ax=ax, label="final error (cm)")
        ax.set_xlabel(f"{params[0]} (cm)")
        ax.set_ylabel(params[1])
        ax.set_title(f"{s['goals']} goals: mean error {100 * s['mean_final_error_m']:.1f} cm, {s['hits']} hits")
        if hit.any():
            ax.legend(fontsize=8)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=110)
        plt.close(fig)
        return atomic_write(path, buf.getvalue())
    ax.plot(100 * cases["goal"], 100 * cases["final_distance"], color="grey", lw=0.8)
    ax.scatter(100 * cases["goal"][hit], 100 * cases["final_distance"][hit], color="tab:green", label="hit", zorder=3)
    ax.scatter(100 * cases["goal"][~hit], 100 * cases["final_distance"][~hit], color="tab:red", marker="x",
               label="miss", zorder=3)
    tol_cm = 100 * s["hit_tolerance_m"]
    ax.axhline(tol_cm, color="tab:green", ls="--", lw=0.8, label=f"hit tolerance {tol_cm:g} cm")
    ax.set_xlabel("goal distance (cm)")
    ax.set_ylabel("final error (cm)")
    ax.set_title(f"{s['goals']} goals: mean error {100 * s['mean_final_error_m']:.1f} cm, "
                 f"{s['hits']} hits")
    ax.legend(fontsize=8)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    return atomic_write(path, buf.getvalue())
