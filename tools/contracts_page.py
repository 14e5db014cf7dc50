"""Write docs/contracts.md, the plugin contracts' reference page, from the code's own docstrings.

Every kind of plugin has its contract in one place (a base class, or a contract test class); this
page is built from those classes, their ``#:`` attribute comments and their methods' docstrings, so
that it says what the code says.  ``tests/test_package.py`` checks that the page is up to date.

    python tools/contracts_page.py            # rewrites docs/contracts.md
    python tools/contracts_page.py --check    # exit 1 if it is not what the code would write
"""

from __future__ import annotations

import argparse
import ast
import importlib
import inspect
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "docs" / "contracts.md"

#: (heading, "module:Class") in the page's order: the data flow's
CONTRACTS = [
    ("A character (what a task and a backend read of it)", "luxogp.character:Character"),
    ("A backend", "luxogp.sim.backend:World"),
    ("A state (what a backend reads after each step)", "luxogp.sim.backend:State"),
    ("A task", "luxogp.tasks.base:Task"),
    ("An episode (one fitness case)", "luxogp.tasks.base:Episode"),
    ("A term set (style terms any task can take)", "luxogp.tasks.base:TermSet"),
    ("A task's row", "luxogp.tasks.fitness:Layout"),
    ("A fitness case", "luxogp.tasks.case:Case"),
    ("A task's case space (what a sampler's in_space draws from)", "luxogp.tasks.cases:CaseSpace"),
    ("A GP function", "luxogp.gp.primitives:Function"),
    ("An individual (what a selection method picks)", "luxogp.search.evolve:Individual"),
    ("An exporter", "luxogp.export.formats:Format"),
    ("Contract tests: a task", "luxogp.testing:TaskContract"),
    ("Contract tests: a term set", "luxogp.testing:TermSetContract"),
    ("Contract tests: a selection method", "luxogp.testing:SelectionContract"),
    ("Contract tests: a phase function", "luxogp.testing:PhaseContract"),
    ("Contract tests: a case sampler", "luxogp.testing:SamplerContract"),
    ("Contract tests: a character", "luxogp.testing:CharacterContract"),
    ("Contract tests: a backend", "luxogp.testing:BackendContract"),
    ("Contract tests: an evaluation engine", "luxogp.testing:EngineContract"),
    ("Contract tests: a GP function", "luxogp.testing:FunctionContract"),
]


def attribute_comments(cls: type) -> list[tuple[str, str, str]]:
    """The class's own annotated or assigned attributes with their ``#:`` comments: (name, annotation, comment)."""
    source = textwrap.dedent(inspect.getsource(cls))
    lines = source.splitlines()
    body = ast.parse(source).body[0].body
    out = []
    for node in body:
        if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            name, note = node.target.id, ast.unparse(node.annotation)
        elif isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name):
            name, note = node.targets[0].id, ""
        else:
            continue
        comment, k = [], node.lineno - 2
        while k >= 0 and lines[k].strip().startswith("#:"):
            comment.insert(0, lines[k].strip()[2:].strip())
            k -= 1
        if not comment and "  # " in lines[node.lineno - 1]:  # else a trailing comment says what it is
            comment = [lines[node.lineno - 1].rsplit("  # ", 1)[1].strip()]
        if name.startswith("_") or not comment and not note:
            continue
        out.append((name, note[len("ClassVar["):-1] if note.startswith("ClassVar[") else note, " ".join(comment)))
    init = next((n for n in body if isinstance(n, ast.FunctionDef) and n.name == "__init__"), None)
    for node in ast.walk(init) if init is not None else ():  # self.name: T = ... with a #: comment, in __init__
        if (isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Attribute)
                and isinstance(node.target.value, ast.Name) and node.target.value.id == "self"):
            comment, k = [], node.lineno - 2
            while k >= 0 and lines[k].strip().startswith("#:"):
                comment.insert(0, lines[k].strip()[2:].strip())
                k -= 1
            if comment:
                out.append((node.target.attr, ast.unparse(node.annotation), " ".join(comment)))
    return out


def cell(text: str) -> str:
    """Text for a markdown table's cell (a ``|`` would end it)."""
    return text.replace("|", "\\|")


def first_paragraph(doc: str | None) -> str:
    return " ".join(inspect.cleandoc(doc).split("\n\n")[0].split()) if doc else ""


def section(heading: str, target: str) -> str:
    module, _, name = target.partition(":")
    cls = getattr(importlib.import_module(module), name)
    parts = [f"## {heading}: `{module.replace('.base', '').replace('.backend', '')}.{name}`", "",
             inspect.cleandoc(cls.__doc__ or ""), ""]
    attrs = attribute_comments(cls)
    if attrs:
        parts += ["| attribute | type | what |", "|---|---|---|"]
        parts += [f"| `{n}` | `{cell(t)}` | {cell(c)} |" if t else f"| `{n}` | | {cell(c)} |" for n, t, c in attrs]
        parts.append("")
    methods = [(n, f) for n, f in cls.__dict__.items()
               if (callable(getattr(f, "__func__", f)) or isinstance(f, property)) and not n.startswith("_")]
    rows = []
    for n, f in methods:
        fn = f.fget if isinstance(f, property) else getattr(f, "__func__", f)
        if not inspect.isfunction(fn):
            continue
        signature = " (a property)" if isinstance(f, property) else str(inspect.signature(fn)).replace("'", "")
        rows.append(f"| `{cell(n + signature)}` | {cell(first_paragraph(fn.__doc__))} |")
    if rows:
        parts += ["| method | what |", "|---|---|", *rows, ""]
    return "\n".join(parts)


def page() -> str:
    head = ("# Plugin contracts\n\nWhat luxogp asks of each kind of plugin, and what it checks, built from the code "
            "(`python tools/contracts_page.py`; [plugins.md](plugins.md) tells how to write and register one). "
            "Every part a class does not list as required has the default shown in its code.\n")
    return head + "\n" + "\n".join(section(h, t) for h, t in CONTRACTS)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="exit 1 if docs/contracts.md is not up to date")
    args = ap.parse_args(argv)
    text = page()
    if args.check:
        if PAGE.read_text() != text:
            print(f"{PAGE.relative_to(ROOT)} is not what the code says: run python tools/contracts_page.py")
            return 1
        return 0
    PAGE.write_text(text)
    print(f"wrote {PAGE.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
