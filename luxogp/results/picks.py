"""The journal of an interactive run's picks: ``picks.jsonl`` in the run folder, one round a line.

Each line is written whole, flushed and fsynced before the search goes on (the folder fsynced when the
file is made), as the checkpoint's journal is: a round the run has acted on is on disk.  A line says the
round, the generation it followed, who picked (``browser``, ``script``, ``journal``, ``timeout``), the
candidates shown (the digests of their trees, their figures and the figures' scales) and the picks
(``favourites``, ``rejects``, ``keep``: slots of the gallery).  ``--resume`` reads it so that the rounds
behind the checkpoint are not asked again, and ``luxogp run --picks FILE`` replays one without a person.
A line cut short by a crash (the last, not ended by a newline) is left out; anything else that is not
such a line is refused, with its file and line.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Any

from luxogp.core.files import read_user_text
from luxogp.errors import LuxoError
from luxogp.results.folder import fsync_folder
from luxogp.search.steer import SOURCES

PICKS = "picks.jsonl"


class PicksJournal:
    """The journal of one run folder (or a file of picks to replay: ``path``)."""

    def __init__(self, path: Path, required: bool = False) -> None:
        self.path = Path(path)
        self.required = required  # a file of picks a user names must exist; a run's own journal may not yet

    @classmethod
    def of_run(cls, run_dir: Path) -> PicksJournal:
        return cls(Path(run_dir) / PICKS)

    def entries(self) -> list[dict[str, Any]]:
        """Its rounds, checked (LuxoError naming the file and the line otherwise); none if it does not exist."""
        if not self.required and not self.path.exists():
            return []
        try:
            return parse_entries(read_user_text(self.path, 64 << 20, LuxoError))
        except ValueError as exc:
            raise LuxoError(str(exc), self.path) from None

    def append(self, entry: dict[str, Any]) -> None:
        """One round, on disk before this returns."""
        line = json.dumps(check_entry(entry), allow_nan=False, separators=(",", ":")) + "\n"
        new = not self.path.exists()
        try:
            with open(self.path, "a", encoding="utf-8") as fh:
                fh.write(line)
                fh.flush()
                os.fsync(fh.fileno())
        except OSError as exc:
            raise LuxoError(f"cannot write the picks journal: {exc.strerror or exc}", self.path) from None
        if new:
            fsync_folder(self.path.parent)


def parse_entries(text: str) -> list[dict[str, Any]]:
    """A journal's rounds from its text, each line checked; ValueError naming the line otherwise.  The last
    line, if no newline ends it, was cut short by a crash and is left out."""
    lines = text.split("\n")[:-1]
    out, seen = [], set()
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            entry = check_entry(json.loads(line, parse_constant=_refuse))
        except (ValueError, RecursionError) as exc:
            raise ValueError(f"line {number}: not a round of picks ({_reason(exc)})") from None
        if entry["round"] in seen:
            raise ValueError(f"line {number}: round {entry['round']} is journaled twice")
        seen.add(entry["round"])
        out.append(entry)
    return out


def _refuse(name: str) -> Any:
    raise ValueError(f"{name} is not a number")


def _reason(exc: BaseException) -> str:
    if isinstance(exc, RecursionError):
        return "nested too deeply"
    return str(exc).split("\n")[0][:200]


def _slots(entry: dict[str, Any], name: str, size: int) -> list[int]:
    value = entry.get(name)
    if not isinstance(value, list) or any(type(v) is not int or not 0 <= v < size for v in value) \
            or len(set(value)) != len(value):
        raise ValueError(f"{name}: distinct slots from 0 to {size - 1}")
    return value


def check_entry(entry: Any) -> dict[str, Any]:
    """A journal line's data, checked: its keys and their kinds, slots inside the gallery, finite figures."""
    if not isinstance(entry, dict):
        raise ValueError("a line is an object")
    need = {"round", "generation", "by", "candidates", "features", "scales", "figures", "favourites", "rejects",
            "keep"}
    missing, extra = sorted(need - set(entry)), sorted(set(entry) - need)
    if missing or extra:
        raise ValueError(f"{'no ' + missing[0] if missing else 'unknown key ' + repr(extra[0])}")
    for name in ("round", "generation"):
        if type(entry[name]) is not int or not 0 <= entry[name] < 10**9:
            raise ValueError(f"{name}: a whole number")
    if entry["by"] not in SOURCES:
        raise ValueError(f"by: one of {', '.join(SOURCES)}")
    candidates = entry["candidates"]
    if not isinstance(candidates, list) or not 1 <= len(candidates) <= 100 or any(
            not isinstance(c, str) or len(c) != 16 or any(ch not in "0123456789abcdef" for ch in c)
            for c in candidates):
        raise ValueError("candidates: the digests of the candidates shown")
    size, features = len(candidates), entry["features"]
    if not isinstance(features, list) or not all(isinstance(f, str) and len(f) < 100 for f in features):
        raise ValueError("features: the names of the figures")

    def numbers(values: Any, what: str) -> None:
        if not isinstance(values, list) or len(values) != len(features) or any(
                type(v) not in (int, float) or not math.isfinite(v) for v in values):
            raise ValueError(f"{what}: a finite number per figure")

    numbers(entry["scales"], "scales")
    if any(s <= 0 for s in entry["scales"]):
        raise ValueError("scales: above 0")
    if not isinstance(entry["figures"], list) or len(entry["figures"]) != size:
        raise ValueError("figures: one list per candidate")
    for values in entry["figures"]:
        numbers(values, "figures")
    favourites, rejects = _slots(entry, "favourites", size), _slots(entry, "rejects", size)
    _slots(entry, "keep", size)
    if set(favourites) & set(rejects):
        raise ValueError("a slot is both a favourite and a reject")
    return entry


__all__ = ["PICKS", "PicksJournal", "check_entry", "parse_entries"]
