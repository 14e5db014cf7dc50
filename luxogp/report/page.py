"""The HTML of the report pages: one self-contained file each (styles, script and motion inline).

A report opened from disk can read nothing but itself (browsers refuse scripts' reads of
``file://``), so the run's ``.glb`` is embedded; images and downloads are relative links to
the files beside it, which work from disk and when ``luxogp serve`` serves the folder.
"""

from __future__ import annotations

import base64
import functools
import hashlib
import json
import math
import numbers
import os
from collections.abc import Callable, Sequence
from html import escape
from importlib import resources
from pathlib import Path
from typing import Any
from urllib.parse import quote, unquote

import numpy as np
import pandas as pd

from luxogp.report.folder import COMPARE, HELDOUT, MOTION_SUFFIXES, SUMMARY, RunFolder, inside, read_csv, sweep_of, when
from luxogp.results.folder import BEST, BEST_CASES, CONFIG, FILMSTRIP, LOG, PLOT, PREVIEW, REPORT

IMAGES = (PREVIEW, FILMSTRIP, PLOT)
#: the x-axes a page's curves can be drawn against: log column, label
X_AXES = (("individuals", "individuals examined"), ("generation", "generation"), ("elapsed_s", "wall time (s)"))
#: the charts of a page (their ids); js/main.js says what each draws
CHARTS = ("fitness", "hits", "diversity", "size")
#: the sortable columns of a list of runs: the key the script sorts on, the heading
RUN_COLUMNS = (("path", "run"), ("state", "state"), ("generation", "generation"), ("best_of_run", "best of run"),
               ("settings", "settings"), ("pace", "pace"), ("updated", "updated"))
TEXTS = (BEST, CONFIG, LOG, BEST_CASES)


def asset(name: str) -> str:
    """A file of the page's shipped assets (``luxogp/report/static``)."""
    return resources.files("luxogp.report").joinpath("static", name).read_text(encoding="utf-8")


@functools.cache
def inline_assets() -> tuple[str, str]:
    """The page's script and styles as they go inline (the text between their tags)."""
    return "\n" + asset("report.js").replace("</script", "<\\/script"), "\n" + asset("report.css")


def policy(*, header: bool = False) -> str:
    """The Content-Security-Policy of a report page: its own script and styles, images and reads of its own origin.

    In the page (a ``<meta>``, so ``report.html`` keeps it opened from disk) and, ``header``,
    as ``luxogp serve`` sends it, where it also forbids framing (a ``<meta>`` cannot).
    """
    script, style = (f"'sha256-{base64.b64encode(hashlib.sha256(t.encode()).digest()).decode()}'"
                     for t in inline_assets())
    rules = [f"default-src 'none'; script-src {script}; style-src {style}; img-src 'self' data: blob:",
             "connect-src 'self' data: blob:; base-uri 'none'; form-action 'none'"]
    return "; ".join(rules + (["frame-ancestors 'none'"] if header else []))


def embed_json(data: dict[str, Any]) -> str:
    """``data`` as JSON that can stand inside a ``<script>`` element whatever its strings hold.

    ``<``, ``>`` and ``&`` are written as ``\\u`` escapes, so no ``</script>``, ``<!--`` or
    ``<script`` can end the element early or send the HTML parser into a comment.
    """
    text = json.dumps(data, separators=(",", ":"), allow_nan=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def page(title: str, body: str, data: dict[str, Any]) -> str:
    """A complete page: the body, with the styles, the data and the script inline, under :func:`policy`.

    Text that came from undecodable file names (lone surrogates) is shown as U+FFFD.
    """
    script, style = inline_assets()
    html = ("<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            f'<meta http-equiv="Content-Security-Policy" content="{policy()}">\n'
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
            f"<title>{escape(title)}</title>\n<link rel=\"icon\" href=\"data:,\">\n"
            f"<style>{style}</style>\n</head>\n<body>\n{body}\n"
            f"<script type=\"application/json\" id=\"luxogp-data\">{embed_json(data)}</script>\n"
            f"<script>{script}</script>\n</body>\n</html>\n")
    return html.encode("utf-8", "surrogateescape").decode("utf-8", "replace")


def url_path(rel: str) -> str:
    """A relative path of the file system as a URL path: every byte but letters, digits, ``/`` and ``-._~`` encoded.

    File names that are not UTF-8 (lone surrogates in Python) keep their bytes, so the link
    names the file; ``:`` is encoded, so no name reads as a scheme (``javascript:``).
    """
    return quote(os.fsencode(rel), safe="/")


# --------------------------------------------------------------------------- a run


def run_page(run: RunFolder, *, live: str | None = None, prefix: str = "") -> str:
    """The report of one run folder.

    ``live``: the URL of the run's state (``luxogp serve``), which the page polls while the run
    runs; ``prefix`` goes before every link to a file of the folder.
    """
    motion, pace = run.motion(), run.pace()
    data: dict[str, Any] = {"kind": "run", "state": run.state, "generation": run.generation,
                            "last_generation": run.last_generation, "pace": pace,
                            "log": run.log_columns(), "live": live, "interval": 2000, "motion": None,
                            "generations": None}
    if motion is not None:
        data["motion"] = motion_source(run, motion, prefix, live)
        motion = motion if data["motion"] is not None else None
    kept = run.generations_motion()
    if motion is not None and kept is not None:
        data["generations"] = motion_source(run, kept, prefix, live)
    body = "\n".join([
        run_header(run, pace, sweep_link(run, live)),
        "<main>",
        problem_note(run),
        viewer_section(run, motion, served=live is not None),
        charts_section(),
        cases_section(run),
        rounds_section(run, prefix),
        filmstrip_section(run, prefix),
        files_section(run, prefix),
        text_section("The best controller", run.controller_text(), "controller"),
        text_section("The resolved config", run.config_text, "config"),
        "</main>",
    ])
    return page(f"{run.name}: luxogp run report", body, data)


def motion_source(run: RunFolder, name: str, prefix: str, live: str | None) -> dict[str, str]:
    """Where the page gets a motion file: its URL when served, its bytes inline in a file report (only a file
    inside the folder, and not past the motion limit; None otherwise)."""
    if live:
        return {"url": prefix + url_path(name)}
    glb = run.read(name)
    return None if glb is None else {"base64": base64.b64encode(glb).decode("ascii")}


def sweep_link(run: RunFolder, live: str | None) -> tuple[str, str] | None:
    """The relative link from a run's page to its sweep's, and the sweep's name, if the run is one of a sweep's.

    Served, the sweep must lie inside the folder served: the run's state URL (``…/api/state/REL``)
    says how deep the run lies in it.
    """
    root = None
    if live:
        root = run.path
        for _ in [p for p in unquote(live.rpartition("/api/state/")[2]).split("/") if p]:
            root = root.parent
    sweep = sweep_of(run.path, root)
    if sweep is None:
        return None
    up = "../" * len(run.path.relative_to(sweep).parts)
    return (up if live else up + REPORT), sweep.name


def problem_note(run: RunFolder) -> str:
    """The page's error box: shown with the reason when the run folder is unreadable."""
    if run.problem is None:
        return '<p id="page-error" hidden></p>'
    return f'<p id="page-error">This run folder is unreadable: {escape(run.problem)}</p>'


def run_header(run: RunFolder, pace: dict[str, float | None], sweep: tuple[str, str] | None = None) -> str:
    """The run's name, state and facts; ``pace`` as :meth:`RunFolder.pace`, ``sweep`` as :func:`sweep_link`."""
    generations = f" / {run.last_generation}" if run.last_generation is not None else ""
    best = "–" if run.best_of_run is None else f"{run.best_of_run:.3f}"
    items = "".join(f"<span>{escape(k)} <b>{escape(str(v))}</b></span>" for k, v in run.settings().items())
    back = (f'<span>one run of the sweep <a id="sweep-link" href="{escape(sweep[0])}">'
            f"{escape(sweep[1])}</a></span>" if sweep else "")
    return (f"<header><h1>{escape(run.name)} "
            f'<span id="run-state" class="state state-{run.state}">{run.state}</span></h1>'
            f'<div class="facts">{back}{items}'
            f'<span>generation <b id="generation">{run.generation}</b>{generations}</span>'
            f'<span>best of run <b id="best-fitness">{best}</b></span>'
            f'<span>wall time <b id="elapsed">{duration(pace["elapsed_s"])}</b></span>'
            f'<span>simulations/s <b id="sims-per-s">{rate(pace["sims_per_s"])}</b></span>'
            f'<span id="eta-box"{"" if pace["eta_s"] is not None else " hidden"}>left about '
            f'<b id="eta">{duration(pace["eta_s"])}</b></span>'
            f"<span>updated <b>{when(run.updated)}</b></span></div></header>")


def viewer_section(run: RunFolder, motion: str | None, served: bool = False) -> str:
    """The viewer and its controls; ``served``: the page goes to a browser, which is not told where the
    runs folder lies on this machine."""
    if motion is not None:
        waiting = "Loading the motion…"
    elif run.state == "running":
        waiting = "The best motion is exported when the run finishes; this page shows it then."
    elif run.state == "interrupted":
        waiting = (f"The run stopped after generation {run.generation}: <code>luxogp run --resume "
                   f"{escape(run.path.name if served else str(run.path))}</code> goes on from its checkpoint, "
                   "and its motion is exported when "
                   "it finishes.")
    elif run.state == "new":
        waiting = "Nothing has been evolved in this run folder yet."
    else:
        waiting = "This run exported no binary glTF (<code>export.formats</code>)."
    hidden = "" if motion is not None else " hidden"
    speeds = "".join(f'<option value="{v}"{" selected" if v == "1" else ""}>{v}×</option>'
                     for v in ("0.1", "0.25", "0.5", "1", "2"))
    return ('<section><h2>The best of run, every clip</h2><div id="viewer">'
            f'<div class="stage"><p class="waiting">{waiting}</p></div>'
            f'<div class="controls"{hidden}><label>clip <select id="clip"></select></label>'
            '<button id="play" type="button" title="play / pause (space)">Pause</button>'
            '<button id="step-back" type="button" title="one frame back (←)">◀|</button>'
            '<button id="step-forward" type="button" title="one frame on (→)">|▶</button>'
            '<input id="scrubber" type="range" min="0" max="1000" value="0" aria-label="time">'
            '<span id="clock" class="clock">–</span></div>'
            f'<div class="controls"{hidden}><label>speed <select id="speed">{speeds}</select></label>'
            '<label><input id="loop" type="checkbox" checked> loop</label>'
            '<label><input id="follow" type="checkbox"> follow</label>'
            '<button id="reset-camera" type="button" title="the first view again">Reset camera</button>'
            '<span class="note">grid: 10 cm squares; drag to orbit, wheel to zoom</span></div>'
            '<div id="evolution" class="controls" hidden><label for="generation-slider">generation</label>'
            '<input id="generation-slider" type="range" min="0" max="0" value="0" aria-label="generation">'
            '<span id="generation-label" class="clock">–</span></div></div>'
            '<p id="reload-note" class="note" hidden>The run has finished: reload the page for its cases and '
            'files.</p></section>')


def charts_section(title: str = "The curves, generation by generation") -> str:
    """The charts a page draws from run logs, with the choice of x-axis; the script fills them."""
    axes = "".join(f'<option value="{v}">{escape(label)}</option>' for v, label in X_AXES)
    charts = "".join(f'<figure class="chart"><svg id="{ident}-chart"></svg>'
                     f'<figcaption id="{ident}-readout" class="readout">&nbsp;</figcaption></figure>'
                     for ident in CHARTS)
    return (f'<section id="curves"><h2>{escape(title)}</h2><div class="chart-controls"><label>x-axis '
            f'<select id="x-axis">{axes}</select></label><span class="note">hover a chart for its values'
            f'</span></div><div class="charts">{charts}</div></section>')


def cases_section(run: RunFolder) -> str:
    cases = run.cases()
    if cases is None:
        return ""
    return ('<section><h2>The best controller on every fitness case</h2>'
            f'{gait_sentence(cases)}<div class="table-wrap">{table(cases, "cases")}</div></section>')


def gait_sentence(cases: pd.DataFrame) -> str:
    """How the best controller moves on its cases, in a sentence (the gait figures of best_cases.csv), or
    nothing for a run that did not record them."""
    from luxogp.analysis.gait import GAIT_COLUMNS, HOP_GOAL, hopping_goals
    from luxogp.core.exact import nanmean

    if not set(GAIT_COLUMNS) <= set(cases) or "goal" not in cases:
        return ""
    figures = cases[list(GAIT_COLUMNS)].apply(pd.to_numeric, errors="coerce")
    if figures.isna().all().all():
        return ""
    mean = lambda column: nanmean(figures[column].tolist())  # noqa: E731
    far = cases[pd.to_numeric(cases["goal"], errors="coerce") >= HOP_GOAL]
    hopping = int(hopping_goals(figures.loc[far.index]).sum())
    verdict = (f"{hopping} of its {len(far)} cases of {100 * HOP_GOAL:g} cm or more hop by the hop rule "
               "(a hop, half the travel in hops, at most 5 take-offs a second)" if len(far) else
               f"no case is {100 * HOP_GOAL:g} cm or more away, where the hop rule applies")
    return (f'<p class="gait">The gait: {mean("hops"):.1f} hops a case carrying {mean("hop_share"):.0%} of the '
            f'travel, {mean("take_offs_per_s"):.1f} take-offs a second, the highest flight '
            f'{100 * float(figures["highest_flight_m"].max()):.1f} cm up; {mean("high_freq"):.0%} of the joints\' '
            f'motion above 8 Hz, {mean("work_j"):.1f} J of work a case. {escape(verdict)}.</p>')


def rounds_section(run: RunFolder, prefix: str) -> str:
    """An interactive run's rounds (``picks.jsonl``): who picked what after which generation, and its kept skills."""
    rounds = run.rounds()
    if rounds is None:
        return ""
    if not rounds:
        return '<section><h2>The animator\'s rounds</h2><p class="problem">picks.jsonl cannot be read</p></section>'
    rows = []
    for e in rounds:
        slots = lambda key, e=e: ", ".join(str(s + 1) for s in e[key]) or "–"  # noqa: E731 - as the page counts
        number = e["round"]
        kept = " ".join(f'<a href="{escape(prefix + url_path(f"kept/round-{number:03d}-slot-{s}/skill.sexp"))}">'
                        f'{s + 1}</a>' for s in e["keep"]) or "–"
        rows.append(f"<tr><td>{e['round']}</td><td>{e['generation']}</td><td>{escape(e['by'])}</td>"
                    f"<td>{len(e['candidates'])}</td><td>{slots('favourites')}</td><td>{slots('rejects')}</td>"
                    f"<td>{kept}</td></tr>")
    return ('<section><h2>The animator\'s rounds</h2><p>Each round\'s gallery, and the picks that steered the run '
            '(candidates numbered as the studio showed them; <code>picks.jsonl</code> replays them).</p>'
            '<div class="table-wrap"><table id="rounds"><thead><tr><th>round</th><th>after generation</th>'
            '<th>picked by</th><th>shown</th><th>favourites</th><th>rejects</th><th>kept as skills</th></tr>'
            f'</thead><tbody>{"".join(rows)}</tbody></table></div></section>')


def filmstrip_section(run: RunFolder, prefix: str) -> str:
    if run.file(FILMSTRIP) is None:
        return ""
    return ('<section><h2>Filmstrip</h2>'
            f'<img class="figure" src="{escape(prefix + url_path(FILMSTRIP))}" '
            'alt="poses of the best motion at intervals">'
            '</section>')


def files_section(run: RunFolder, prefix: str) -> str:
    names = [f for f in run.files if f.endswith(MOTION_SUFFIXES)] + [f for f in (*IMAGES, *TEXTS) if run.file(f)]
    if not names:
        return ""
    items = "".join(f'<li><a href="{escape(prefix + url_path(name))}">{escape(name)}</a> '
                    f'<span class="note">{size(run.path / name)}</span></li>' for name in names)
    return f'<section><h2>Files</h2><ul class="files">{items}</ul></section>'


def text_section(title: str, text: str | None, ident: str) -> str:
    if not text:
        return ""
    return f'<section><h2>{escape(title)}</h2><pre id="{ident}">{escape(text)}</pre></section>'


# --------------------------------------------------------------------------- a sweep


def sweep_page(folder: Path, runs: Sequence[RunFolder], link: Callable[[RunFolder], str], prefix: str = "") -> str:
    """The report of a sweep folder: its plots and tables, its runs' curves side by side, and a line
    per run linking to the run's report (``link``: the run's relative link, not yet percent-encoded)."""
    images = sorted(p.name for p in folder.iterdir() if p.suffix == ".png" and inside(folder, p.name))
    figures = "".join(f'<img class="figure" src="{escape(prefix + url_path(name))}" alt="{escape(name)}">'
                      for name in images)
    tables = []
    for name, title in ((COMPARE, "Values compared"), (SUMMARY, "Every run"), (HELDOUT, "Held-out evaluation")):
        frame = read_csv(folder / name)
        if frame is not None and len(frame):
            tables.append(f'<section><h2>{title} (<a href="{escape(prefix + url_path(name))}">{name}</a>)</h2>'
                          f'<div class="table-wrap">{table(frame, name.removesuffix(".csv"))}</div></section>')
    rows = "".join(
        f'<tr data-state="{run.state}"><td></td><td></td><td><a href="{escape(url_path(link(run)))}">'
        f'{escape(run.path.relative_to(folder).as_posix())}</a></td>'
        f'<td><span class="state state-{run.state}">{run.state}</span></td>'
        f'<td class="num">{run.generation if run.generation is not None else "–"}</td>'
        f'<td class="num">{"–" if run.best_of_run is None else f"{run.best_of_run:.3f}"}</td></tr>'
        for run in runs)
    listed = [{"path": run.path.relative_to(folder).as_posix(), "href": url_path(link(run)), "state": run.state,
               "generation": run.generation, "last_generation": run.last_generation, "best_of_run": run.best_of_run,
               "updated": when(run.updated), **run.facts(sweep=False), "sweep_depth": None,
               "thumbnail": url_path(f"{run.path.relative_to(folder).as_posix()}/{PREVIEW}") if run.file(PREVIEW)
               else None,
               "log": run.log_columns()} for run in runs]
    body = (f"<header><h1>{escape(folder.name)} <span class=\"state\">sweep</span></h1>"
            f'<div class="facts"><span>runs <b>{len(runs)}</b></span>'
            f'<span>finished <b>{sum(r.state == "finished" for r in runs)}</b></span></div></header><main>'
            '<p id="page-error" hidden></p>'
            '<section><h2>Runs: each one\'s best motion is a click away</h2>'
            f'{runs_table(rows)}</section>'
            + charts_section("The runs ticked above, side by side")
            + (f'<section><h2>Plots</h2><div class="charts">{figures}</div></section>' if figures else "")
            + "".join(tables) + "</main>")
    return page(f"{folder.name}: luxogp sweep report", body, {"kind": "sweep", "runs": listed})


def runs_table(rows: str = "") -> str:
    """A list of runs that the script sorts, filters and groups; ``rows`` is what it shows without the script."""
    states = "".join(f'<option value="{s}">{s or "any state"}</option>'
                     for s in ("", "running", "finished", "interrupted", "new", "unreadable"))
    heads = "".join(f'<th data-sort="{key}" title="sort">{label}</th>' for key, label in RUN_COLUMNS)
    return ('<div class="list-controls"><input id="filter" type="search" placeholder="filter: name, setting, '
            f'state…" aria-label="filter the runs"><select id="state-filter" aria-label="state">{states}</select>'
            '<button id="select-all" type="button">tick all shown</button>'
            '<button id="select-none" type="button">untick all</button>'
            '<span id="runs-count" class="note"></span></div>'
            '<div class="table-wrap"><table id="runs"><thead><tr><th title="draw its curves">compare</th><th></th>'
            f'{heads}</tr></thead><tbody id="runs-body">{rows}</tbody></table></div>')


# --------------------------------------------------------------------------- the runs of `luxogp serve`


def index_page(root: Path, runs: list[dict[str, Any]], live: str) -> str:
    body = (f"<header><h1>luxogp runs</h1><div class=\"facts\"><span>in <b>{escape(root.name or str(root))}</b></span>"
            "<span>read only; the list updates by itself</span></div></header><main>"
            f'<p id="page-error" hidden></p><section>{runs_table()}</section>'
            + charts_section("The runs ticked above, side by side") + "</main>")
    return page("luxogp runs", body, {"kind": "index", "runs": runs, "live": live, "interval": 2000})


# --------------------------------------------------------------------------- helpers


def table(frame: pd.DataFrame, ident: str) -> str:
    head = "".join(f"<th>{escape(str(c))}</th>" for c in frame.columns)
    rows = "".join("<tr>" + "".join(cell(v) for v in row) + "</tr>" for row in frame.itertuples(index=False))
    return f'<table id="{escape(ident)}"><thead><tr>{head}</tr></thead><tbody>{rows}</tbody></table>'


def cell(value: Any) -> str:
    if isinstance(value, bool | np.bool_):
        return f"<td>{bool(value)}</td>"
    if isinstance(value, numbers.Integral):
        return f'<td class="num">{value}</td>'
    if isinstance(value, numbers.Real):
        text = "" if math.isnan(value) else f"{value:.4g}"
        return f'<td class="num">{text}</td>'
    return f"<td>{escape(str(value))}</td>"


def duration(seconds: float | None) -> str:
    """A wall time as people say it: 42 s, 3 min 05 s, 2 h 04 min."""
    if seconds is None:
        return "–"
    seconds = round(seconds)
    if seconds < 60:
        return f"{seconds} s"
    if seconds < 3600:
        return f"{seconds // 60} min {seconds % 60:02d} s"
    return f"{seconds // 3600} h {seconds % 3600 // 60:02d} min"


def rate(value: float | None) -> str:
    return "–" if value is None else f"{value:.3g}"


def size(path: Path) -> str:
    try:
        n = path.stat().st_size
    except OSError:
        return ""
    for unit in ("B", "KiB", "MiB", "GiB"):
        if n < 1024 or unit == "GiB":
            return f"{n:.0f} {unit}" if unit == "B" else f"{n:.1f} {unit}"
        n /= 1024
    return ""
