"""The animator in the loop: rounds, picks that steer, a journal that replays bit for bit, and a studio server
whose one writing endpoint refuses what is not the run's own page's."""

from __future__ import annotations

import http.client
import json
import math
import socket
import threading
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from deap import gp
from helpers import tiny_config
from test_evolve import make_evolution

import luxogp
from luxogp.api import resume_run
from luxogp.config.interactive import InteractiveConfig
from luxogp.errors import ConfigError, Interrupted, LuxoError
from luxogp.results.picks import PICKS, PicksJournal, check_entry
from luxogp.search.evolve import Individual
from luxogp.search.steer import Picks, Steering
from luxogp.tasks.fitness import Layout

STUDIO = {"task.terms": ["apex", "landings", "airtime"], "gp.generations": 4, "interactive.every": 1,
          "interactive.gallery": 4, "interactive.pool": 8, "interactive.goals": [0.2]}


def studio_config(**overrides):
    return tiny_config(**{**STUDIO, **overrides})


def highest(gallery, seen):
    """A scripted animator: the highest hop is its favourite (and kept), the lowest two its rejects."""
    order = sorted(range(len(seen)), key=lambda i: (-seen[i].apex, i))
    return Picks(favourites=(order[0],), rejects=tuple(order[-2:]), keep=(order[0],))


def same_run(a: Path, b: Path) -> None:
    log = pd.read_csv(a / "log.csv").drop(columns="wall_s")
    pd.testing.assert_frame_equal(log, pd.read_csv(b / "log.csv").drop(columns="wall_s"), check_exact=True)
    for name in ("best_controller.sexp", "best_cases.csv", "cache.jsonl"):
        assert (a / name).read_bytes() == (b / name).read_bytes(), (b.name, name)


def rounds_of(run: Path) -> list[dict]:
    return [json.loads(line) for line in (run / PICKS).read_text().splitlines()]


# --------------------------------------------------------------------------- the search side


def test_a_run_whose_rounds_get_no_picks_is_the_run_without_them(tmp_path):
    luxogp.run(studio_config(), out=tmp_path / "plain")
    luxogp.run(studio_config(), out=tmp_path / "asked", choose=lambda gallery, seen: Picks())
    same_run(tmp_path / "plain", tmp_path / "asked")
    assert [r["favourites"] for r in rounds_of(tmp_path / "asked")] == [[], [], []]  # asked, and journaled


def test_picks_steer_and_the_journal_replays_them_bit_for_bit_on_any_workers_and_after_a_resume(tmp_path):
    picked, plain = tmp_path / "picked", tmp_path / "plain"
    luxogp.run(studio_config(), out=picked, choose=highest)
    luxogp.run(studio_config(), out=plain)
    journal = rounds_of(picked)
    assert [r["round"] for r in journal] == [1, 2, 3] and [r["generation"] for r in journal] == [0, 1, 2]
    assert all(r["by"] == "script" and len(r["favourites"]) == 1 and len(r["rejects"]) == 2 for r in journal)
    # the picks changed the search: another population from the first round on
    assert (picked / "cache.jsonl").read_bytes() != (plain / "cache.jsonl").read_bytes()
    # kept candidates are skills: a controller and its clips
    kept = sorted((picked / "kept").iterdir())
    assert [k.name for k in kept] == [f"round-00{r}-slot-{j['favourites'][0]}" for r, j in zip((1, 2, 3), journal)]
    assert (kept[0] / "skill.sexp").is_file() and (kept[0] / "skill.glb").is_file()
    # a replay of the journal without anyone, on 2 workers
    replayed = tmp_path / "replayed"
    luxogp.run(studio_config(workers=2), out=replayed, picks=picked / PICKS)
    same_run(picked, replayed)
    assert [{**r, "by": "script"} for r in rounds_of(replayed)] == journal  # copied, by "journal"
    assert {r["by"] for r in rounds_of(replayed)} == {"journal"}
    # stopped at the third checkpoint (after rounds 1 and 2) and resumed with the animator back
    stopped = tmp_path / "stopped"
    calls = iter(range(1000))
    with pytest.raises(Interrupted):
        luxogp.run(studio_config(), out=stopped, choose=highest, stop=lambda: next(calls) == 2)
    assert len(rounds_of(stopped)) == 2
    resume_run(stopped, choose=highest)
    same_run(picked, stopped)
    assert rounds_of(stopped) == journal


def test_a_run_started_interactively_finishes_unattended_as_its_journal_replays(tmp_path):
    stopped = tmp_path / "stopped"
    calls = iter(range(1000))
    with pytest.raises(Interrupted):
        luxogp.run(studio_config(), out=stopped, choose=highest, stop=lambda: next(calls) == 1)
    resume_run(stopped)  # nobody there: round 1 behind the checkpoint, rounds 2 and 3 without picks
    assert len(rounds_of(stopped)) == 1
    replayed = tmp_path / "replayed"
    luxogp.run(studio_config(), out=replayed, picks=stopped / PICKS)
    same_run(stopped, replayed)


def test_a_journal_is_refused_by_a_run_it_was_not_made_by(tmp_path):
    luxogp.run(studio_config(), out=tmp_path / "picked", choose=highest)
    with pytest.raises(LuxoError, match="showed other candidates"):
        luxogp.run(studio_config(seed=7), out=tmp_path / "other", picks=tmp_path / "picked" / PICKS)
    with pytest.raises(LuxoError, match="no such file"):
        luxogp.run(studio_config(), out=tmp_path / "none", picks=tmp_path / "missing.jsonl")
    assert not (tmp_path / "none").exists()  # refused before anything was written
    (tmp_path / "bad.jsonl").write_text("{}\n")
    with pytest.raises(LuxoError, match="line 1"):
        luxogp.run(studio_config(), out=tmp_path / "bad", picks=tmp_path / "bad.jsonl")
    assert not (tmp_path / "bad").exists()


GOOD = {"round": 1, "generation": 0, "by": "browser", "candidates": ["0123456789abcdef", "fedcba9876543210"],
        "features": ["apex"], "scales": [0.5], "figures": [[0.1], [0.2]], "favourites": [0], "rejects": [1],
        "keep": []}


@pytest.mark.parametrize("bad, says", [
    ("[1, 2]", "a line is an object"),
    (json.dumps({**GOOD, "round": -1}), "round: a whole number"),
    (json.dumps({**GOOD, "by": "me"}), "by: one of"),
    (json.dumps({**GOOD, "favourites": [5]}), "favourites: distinct slots"),
    (json.dumps({**GOOD, "rejects": [0]}), "both a favourite and a reject"),
    (json.dumps({**GOOD, "scales": [0.0]}), "scales: above 0"),
    (json.dumps({**GOOD, "figures": [[0.1]]}), "figures: one list per candidate"),
    (json.dumps({**GOOD, "extra": 1}), "unknown key 'extra'"),
    (json.dumps(GOOD).replace("0.1", "NaN"), "NaN is not a number"),
    ("[" * 100_000, "not a round of picks"),
    (json.dumps({**GOOD, "candidates": ["../../etc/passwd", "x"]}), "candidates: the digests"),
])
def test_a_malformed_journal_line_is_one_line_naming_the_file_and_the_line(tmp_path, bad, says):
    path = tmp_path / PICKS
    path.write_text(json.dumps(GOOD) + "\n" + bad + "\n")
    with pytest.raises(LuxoError, match=says) as info:
        PicksJournal(path).entries()
    assert "line 2" in str(info.value) and str(path) in str(info.value) and "\n" not in str(info.value)


def test_a_journal_line_cut_short_by_a_crash_is_left_out_and_a_round_twice_is_refused(tmp_path):
    path = tmp_path / PICKS
    path.write_text(json.dumps(GOOD) + "\n" + json.dumps({**GOOD, "round": 2})[:40])
    assert [e["round"] for e in PicksJournal(path).entries()] == [1]
    path.write_text((json.dumps(GOOD) + "\n") * 2)
    with pytest.raises(LuxoError, match="journaled twice"):
        PicksJournal(path).entries()
    journal = PicksJournal(tmp_path / "new.jsonl")
    journal.append(GOOD)
    assert journal.entries() == [check_entry(GOOD)]


LAYOUT = Layout(columns=("goal", "final_distance", "hit", "fall", "failed", "end_speed", "main", "apex"),
                terms={"fall": 1.0})


def individual(evo, terminal: str, fit: float, apex: float) -> Individual:
    ind = Individual([gp.PrimitiveTree([evo.pset.mapping[terminal]]) for _ in range(evo.n_trees)])
    ind.fitness.values = (fit,)
    ind.cases = np.array([[0.3, 0.01, 1, 0, 0, 0, 0.1, apex]])
    return ind


def test_the_gallery_is_the_best_then_the_most_different_and_one_motion_is_shown_once():
    evo = make_evolution(population=6)
    steering = Steering(InteractiveConfig(gallery=3, pool=6, features=["apex"]), LAYOUT)
    names = ["t", "a0", "a1", "a2", "s0", "px"]
    apex = [0.05, 0.05, 0.06, 0.20, 0.10, 0.30]  # the first two move alike (one motion), the last is the worst
    population = [individual(evo, n, float(i), a) for i, (n, a) in enumerate(zip(names, apex, strict=True))]
    final = [ind.fitness.values[0] for ind in population]
    gallery = steering.gallery(population, final, 0, 1)
    shown = [c.figures[0] for c in gallery.candidates]
    assert shown == [0.05, 0.30, 0.20]  # the best, the farthest from it, the farthest from both
    # no 0.05 twice: the second moves as the best does
    assert gallery.candidates[0].key == population[0].key()


def test_rejects_leave_and_favourites_stay_and_pull():
    evo = make_evolution(population=6)
    steering = Steering(InteractiveConfig(gallery=3, pool=6, features=["apex"], parent_share=0.5), LAYOUT,
                        picker=lambda gallery, shown: Picks(favourites=(1,), rejects=(2,)))
    names = ["t", "a0", "a1", "a2", "s0", "px"]
    population = [individual(evo, n, float(i), 0.05 * (i + 1)) for i, n in enumerate(names)]
    final = [ind.fitness.values[0] for ind in population]
    after = steering.round(evo, population, final, 0)
    gallery = steering.last
    favourite, reject = gallery.candidates[1], gallery.candidates[2]
    assert reject.key not in {ind.key() for ind in after}
    assert [ind.key() for ind in after].count(favourite.key) == 2  # itself, and the reject's stand-in
    # the preference term: nothing for the favourite's motion, more the farther a motion is from it
    like = np.array([[0.3, 0.01, 1, 0, 0, 0, 0.1, favourite.figures[0]]])
    far = np.array([[0.3, 0.01, 1, 0, 0, 0, 0.1, favourite.figures[0] + 1.0]])
    assert steering.active and steering.preference(like) == 0.0 < steering.preference(far)
    evo.steering, evo.layout = steering, LAYOUT
    assert evo.judge(far, 1.0) > evo.judge(like, 1.0)


def test_interactive_settings_are_checked_with_one_line(tmp_path):
    with pytest.raises(ConfigError, match="interactive.gallery"):
        studio_config(**{"interactive.gallery": 9, "interactive.pool": 4})
    with pytest.raises(ConfigError, match="interactive.timeout"):
        studio_config(**{"interactive.timeout": -1})
    with pytest.raises(LuxoError, match="no column 'height'"):
        luxogp.run(studio_config(**{"interactive.features": ["height"]}), out=tmp_path / "x", choose=highest)


# --------------------------------------------------------------------------- the studio


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Served:
    """An interactive run in a thread, its studio on loopback."""

    def __init__(self, tmp_path: Path, **overrides) -> None:
        self.port = free_port()
        self.out = tmp_path / "run"
        self.error: BaseException | None = None
        config = studio_config(**{"interactive.timeout": 60, **overrides})

        def go():
            try:
                luxogp.run(config, out=self.out, studio=("127.0.0.1", self.port))
            except BaseException as exc:  # noqa: BLE001 - seen by the test
                self.error = exc

        self.thread = threading.Thread(target=go, daemon=True)
        self.thread.start()

    def get(self, path: str, headers: dict | None = None) -> tuple[int, bytes]:
        conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=10)
        conn.request("GET", path, headers=headers or {})
        reply = conn.getresponse()
        return reply.status, reply.read()

    def post(self, body: bytes | str | dict, headers: dict | None = None, path: str = "/api/picks") -> tuple[int, dict]:
        data = json.dumps(body).encode() if isinstance(body, dict) else body
        data = data.encode() if isinstance(data, str) else data
        conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=10)
        conn.request("POST", path, body=data, headers=headers or {})
        reply = conn.getresponse()
        text = reply.read()
        try:
            return reply.status, json.loads(text)
        except ValueError:
            return reply.status, {"text": text.decode()}

    def waiting(self, number: int, timeout: float = 60.0) -> dict:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if self.error is not None:
                raise self.error
            try:
                status, body = self.get("/api/round")
            except OSError:
                time.sleep(0.2)
                continue
            state = json.loads(body)
            if state["status"] == "waiting" and state["round"]["round"] == number:
                return state["round"]
            time.sleep(0.2)
        raise AssertionError(f"round {number} did not come")

    def token(self) -> str:
        status, page = self.get("/studio/")
        assert status == 200
        text = page.decode()
        start = text.index('"token":"') + len('"token":"')
        return text[start:text.index('"', start)]

    def headers(self, **extra) -> dict:
        return {"Content-Type": "application/json", "X-Luxogp-Token": self.token(), **extra}


def test_the_studio_takes_only_its_own_pages_picks_once_and_writes_inside_the_run(tmp_path):
    served = Served(tmp_path)
    first = served.waiting(1)
    assert len(first["candidates"]) == 4
    status, glb = served.get("/" + first["candidates"][0]["motion"])
    assert status == 200 and glb[:4] == b"glTF"
    good = {"round": 1, "favourites": [1], "rejects": [3], "keep": [1]}
    headers = served.headers()
    assert served.post(good, {"Content-Type": "application/json"})[0] == 403  # no token
    assert served.post(good, {**headers, "X-Luxogp-Token": "x" * 32})[0] == 403  # another token
    assert served.post(good, {**headers, "Origin": "http://evil.example"})[0] == 403  # another site's page
    assert served.post(good, {**headers, "Origin": "null"})[0] == 403
    assert served.post(good, {**headers, "Sec-Fetch-Site": "cross-site"})[0] == 403
    assert served.post(good, {**headers, "Host": "evil.example"})[0] == 403  # DNS rebinding
    assert served.post(good, {**headers, "Content-Type": "text/plain"})[0] == 415  # a form
    assert served.post("x" * 20_000, headers)[0] == 413
    assert served.post("{not json", headers)[0] == 400
    assert served.post('{"round": 1, "favourites": [NaN]}', headers)[0] == 400
    assert served.post({**good, "round": 2}, headers)[0] == 409  # not the round that waits
    assert served.post({**good, "favourites": [7]}, headers)[0] == 400
    assert served.post({**good, "favourites": [3]}, headers)[0] == 400  # a favourite also rejected
    assert served.post({**good, "path": "../../x"}, headers)[0] == 400
    assert served.post(good, headers, path="/api/picks/../../etc")[0] == 404
    before = {p for p in tmp_path.rglob("*")}
    status, reply = served.post(good, {**headers, "Origin": f"http://127.0.0.1:{served.port}"})
    assert status == 200 and reply["ok"]
    assert served.post(good, headers)[0] == 409  # replayed
    served.waiting(2)
    written = {p for p in tmp_path.rglob("*")} - before
    assert written and all(served.out in p.parents for p in written)  # nothing outside the run folder
    entry = rounds_of(served.out)[0]
    assert (entry["favourites"], entry["rejects"], entry["keep"], entry["by"]) == ([1], [3], [1], "browser")
    status, page = served.get("/")  # the run's report, as luxogp serve shows it, without the token
    assert status == 200 and served.token().encode() not in page
    for n in (2, 3):  # the rest without picks
        served.waiting(n)
        assert served.post({"round": n, "favourites": [], "rejects": [], "keep": []}, served.headers())[0] == 200
    served.thread.join(120)
    assert served.error is None and (served.out / "best_controller.sexp").is_file()


def test_a_round_nobody_answers_goes_on_after_the_timeout(tmp_path):
    served = Served(tmp_path, **{"interactive.timeout": 1.0, "gp.generations": 2})
    served.thread.join(120)
    assert served.error is None
    (entry,) = rounds_of(served.out)
    assert entry["by"] == "timeout" and entry["favourites"] == []
    assert math.isfinite(pd.read_csv(served.out / "log.csv")["best_of_run"].iloc[-1])


def test_the_command_line_refuses_mixed_ways_of_picking(tmp_path, capsys):
    from luxogp.cli import main

    config = Path(__file__).resolve().parent.parent / "configs" / "lamp_hop_studio.yaml"
    assert main(["run", str(config), "--interactive", "--picks", str(tmp_path / "p.jsonl")]) == 2
    assert "give one" in capsys.readouterr().err
    assert main(["run", "--resume", str(tmp_path), "--picks", str(tmp_path / "p.jsonl")]) == 2
    assert main(["run", str(config), "--interactive", "--port", "70000"]) == 2


def test_the_studio_config_without_picks_is_the_demo_bit_for_bit(tmp_path):
    root = Path(__file__).resolve().parent.parent / "configs"
    small = ["gp.population=20", "gp.generations=2", "workers=1", "export.enabled=false", "output.plots=false",
             "output.report=false"]
    for name in ("lamp_hop_quick", "lamp_hop_studio"):
        luxogp.run(luxogp.load_config(root / f"{name}.yaml", overrides=small), out=tmp_path / name)
    logs = [pd.read_csv(tmp_path / n / "log.csv").drop(columns="wall_s") for n in ("lamp_hop_quick", "lamp_hop_studio")]
    pd.testing.assert_frame_equal(*logs, check_exact=True)
    quick, studio = (pd.read_csv(tmp_path / n / "best_cases.csv") for n in ("lamp_hop_quick", "lamp_hop_studio"))
    pd.testing.assert_frame_equal(quick, studio[quick.columns], check_exact=True)  # and the figures besides
    assert {"apex", "landings", "airtime"} <= set(studio.columns)


def test_the_run_report_lists_the_rounds_and_shows_nothing_of_a_hostile_journal(tmp_path):
    from luxogp.report import write_run_report

    run = tmp_path / "picked"
    luxogp.run(studio_config(**{"gp.generations": 2, "output.report": True}), out=run, choose=highest)
    html = (run / "report.html").read_text()
    assert '<table id="rounds">' in html and 'href="kept/round-001-slot-' in html
    entry = rounds_of(run)[0]
    hostile = {**entry, "by": "<script>alert(1)</script>"}
    (run / PICKS).write_text(json.dumps(hostile) + "\n")
    write_run_report(run)
    html = (run / "report.html").read_text()
    assert "picks.jsonl cannot be read" in html and "alert(1)" not in html
