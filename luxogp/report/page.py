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
from urllib.parse import quote

import numpy as np
import pandas as pd

from luxogp.report.folder import COMPARE, HELDOUT, MOTION_SUFFIXES, SUMMARY, RunFolder, inside, read_csv, when
from luxogp.results import BEST, BEST_CASES, CONFIG, FILMSTRIP, LOG, PLOT, PREVIEW

IMAGES = (PREVIEW, FILMSTRIP, PLOT)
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
    motion = run.motion()
    data: dict[str, Any] = {"kind": "run", "state": run.state, "generation": run.generation,
                            "log": run.log_columns(), "live": live, "interval": 2000, "motion": None}
    if motion is not None and live:
        data["motion"] = {"url": prefix + url_path(motion)}
    elif motion is not None:  # embedded: only a file inside the folder, and not past MOTION_LIMIT
        glb = run.read(motion)
        data["motion"] = None if glb is None else {"base64": base64.b64encode(glb).decode("ascii")}
        motion = None if glb is None else motion
    body = "\n".join([
        run_header(run),
        "<main>",
        problem_note(run),
        viewer_section(run, motion),
        charts_section(),
        cases_section(run),
        filmstrip_section(run, prefix),
        files_section(run, prefix),
        text_section("The best controller", run.controller_text(), "controller"),
        text_section("The resolved config", run.config_text, "config"),
        "</main>",
    ])
    return page(f"{run.name}: luxogp run report", body, data)


def problem_note(run: RunFolder) -> str:
    """The page's error box: shown with the reason when the run folder is unreadable."""
    if run.problem is None:
        return '<p id="page-error" hidden></p>'
    return f'<p id="page-error">This run folder is unreadable: {escape(run.problem)}</p>'


def run_header(run: RunFolder) -> str:
    config = run.config
    task = (config.get("task") or {}).get("name", "hop")
    generations = f" / {run.last_generation}" if run.last_generation is not None else ""
    best = "–" if run.best_of_run is None else f"{run.best_of_run:.3f}"
    facts = [("character", config.get("character", "?")), ("task", task), ("seed", config.get("seed", "?")),
             ("population", (config.get("gp") or {}).get("population", "?"))]
    items = "".join(f"<span>{escape(k)} <b>{escape(str(v))}</b></span>" for k, v in facts)
    return (f"<header><h1>{escape(run.name)} "
            f'<span id="run-state" class="state state-{run.state}">{run.state}</span></h1>'
            f'<div class="facts">{items}<span>generation <b id="generation">{run.generation}</b>{generations}</span>'
            f'<span>best of run <b id="best-fitness">{best}</b></span>'
            f"<span>updated <b>{when(run.updated)}</b></span></div></header>")


def viewer_section(run: RunFolder, motion: str | None) -> str:
    if motion is not None:
        waiting = "Loading the motion…"
    elif run.state == "running":
        waiting = "The best motion is exported when the run finishes; this page shows it then."
    elif run.state == "interrupted":
        waiting = (f"The run stopped after generation {run.generation}: <code>luxogp run --resume "
                   f"{escape(str(run.path))}</code> goes on from its checkpoint, and its motion is exported when "
                   "it finishes.")
    elif run.state == "new":
        waiting = "Nothing has been evolved in this run folder yet."
    else:
        waiting = "This run exported no binary glTF (<code>export.formats</code>)."
    hidden = "" if motion is not None else " hidden"
    return ('<section><h2>The best of run, every clip</h2><div id="viewer">'
            f'<div class="stage"><p class="waiting">{waiting}</p></div>'
            f'<div class="controls"{hidden}><label>clip <select id="clip"></select></label>'
            '<button id="play" type="button">Pause</button>'
            '<input id="scrubber" type="range" min="0" max="1000" value="0" aria-label="time">'
            '<span id="clock" class="clock">–</span></div></div>'
            '<p id="reload-note" class="note" hidden>The run has finished: reload the page for its cases and '
            'files.</p></section>')


def charts_section() -> str:
    return ('<section><h2>Fitness against individuals examined</h2><div class="charts">'
            '<svg id="fitness-chart"></svg><svg id="hits-chart"></svg></div></section>')


def cases_section(run: RunFolder) -> str:
    cases = run.cases()
    if cases is None:
        return ""
    return ('<section><h2>The best controller on every fitness case</h2>'
            f'<div class="table-wrap">{table(cases, "cases")}</div></section>')


def filmstrip_section(run: RunFolder, prefix: str) -> str:
    if run.file(FILMSTRIP) is None:
        return ""
    return ('<section><h2>Filmstrip</h2>'
            f'<img class="figure" src="{escape(prefix + FILMSTRIP)}" alt="poses of the best motion at intervals">'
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
    """The report of a sweep folder: its plots and tables, and a line per run linking to the run's report."""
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
        f'<tr data-state="{run.state}"><td><a href="{escape(link(run))}">{escape(str(run.path.relative_to(folder)))}'
        f'</a></td><td><span class="state state-{run.state}">{run.state}</span></td>'
        f'<td class="num">{run.generation if run.generation is not None else "–"}</td>'
        f'<td class="num">{"–" if run.best_of_run is None else f"{run.best_of_run:.3f}"}</td></tr>'
        for run in runs)
    body = (f"<header><h1>{escape(folder.name)} <span class=\"state\">sweep</span></h1>"
            f'<div class="facts"><span>runs <b>{len(runs)}</b></span>'
            f'<span>finished <b>{sum(r.state == "finished" for r in runs)}</b></span></div></header><main>'
            '<p id="page-error" hidden></p>'
            '<section><h2>Runs: each one\'s best motion is a click away</h2><div class="table-wrap">'
            '<table id="runs"><thead><tr><th>run</th><th>state</th><th>generation</th><th>best of run</th></tr>'
            f'</thead><tbody>{rows}</tbody></table></div></section>'
            + (f'<section><h2>Plots</h2><div class="charts">{figures}</div></section>' if figures else "")
            + "".join(tables) + "</main>")
    return page(f"{folder.name}: luxogp sweep report", body, {"kind": "sweep"})


# --------------------------------------------------------------------------- the runs of `luxogp serve`


def index_page(root: Path, runs: list[dict[str, Any]], live: str) -> str:
    body = (f"<header><h1>luxogp runs</h1><div class=\"facts\"><span>in <b>{escape(str(root))}</b></span>"
            "<span>read only; the list updates by itself</span></div></header><main>"
            '<p id="page-error" hidden></p><div class="table-wrap"><table id="runs"><thead><tr><th></th><th>run</th>'
            "<th>state</th><th>generation</th><th>best of run</th><th>updated</th></tr></thead>"
            '<tbody id="runs-body"></tbody></table></div></main>')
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
