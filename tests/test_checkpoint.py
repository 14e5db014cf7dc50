"""Checkpoints: plain JSON, atomic, refused when they do not match; a resumed run equals an uninterrupted one."""

import errno
import io
import json
from pathlib import Path

import pandas as pd
import pytest
from helpers import tiny_config

import luxogp
from luxogp.api import resume_run
from luxogp.config import dump_config
from luxogp.errors import Interrupted, OutputError
from luxogp.gp import controller_text
from luxogp.results import folder as results
from luxogp.results.checkpoint import CheckpointError, config_hash, legacy_config_hash, read_checkpoint

TINY = {"gp.population": 10, "gp.generations": 4, "task.duration": 0.4}


def same_run(a: Path, b: Path) -> None:
    """Log (without wall time), best controller, best cases and final population are identical."""
    log_a, log_b = (pd.read_csv(d / "log.csv").drop(columns="wall_s") for d in (a, b))
    pd.testing.assert_frame_equal(log_a, log_b, check_exact=True)
    for name in ("best_controller.sexp", "best_cases.csv", "cache.jsonl"):
        assert (a / name).read_bytes() == (b / name).read_bytes(), name
    ca, cb = (json.loads((d / "checkpoint.json").read_text()) for d in (a, b))
    for key in ("next_generation", "population", "rng", "best", "best_final", "cache"):
        assert ca[key] == cb[key], key


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("ckpt") / "ref"
    luxogp.run(tiny_config(**TINY), out=out)
    return out


def stop_after(generations: int):
    calls = {"n": 0}

    def stop() -> bool:
        calls["n"] += 1
        return calls["n"] > generations  # asked after the initial checkpoint, then after each generation

    return stop


def test_checkpoint_is_plain_json_with_everything(reference):
    doc = json.loads((reference / "checkpoint.json").read_text(), parse_constant=lambda c: pytest.fail(c))
    assert doc["kind"] == "luxogp-checkpoint" and doc["next_generation"] == 4
    assert set(doc["versions"]) == {"luxogp", "deap", "pybullet", "numpy"}
    assert doc["config_sha256"] == config_hash(tiny_config(**TINY))
    assert len(doc["population"]) == 10 and all(len(ind) == 3 for ind in doc["population"])
    assert doc["population"][0][0].startswith("(") or doc["population"][0][0].isidentifier()
    assert len(doc["rows"]) == 4 and len(doc["rng"][1]) == 625
    assert not list(reference.glob(".*tmp*"))


@pytest.mark.parametrize("generations", [0, 1, 3])
def test_stopped_and_resumed_run_is_identical(reference, tmp_path, generations):
    out = tmp_path / "run"
    with pytest.raises(Interrupted) as info:
        luxogp.run(tiny_config(**TINY), out=out, stop=stop_after(generations))
    assert info.value.next_generation == generations
    assert read_checkpoint(out).next_generation == generations
    resumed = resume_run(out)
    same_run(reference, out)
    assert list(resumed.log["generation"]) == [0, 1, 2, 3]


def test_a_checkpoint_hashed_the_older_way_still_resumes(reference, tmp_path):
    """Checkpoints written before the hash left the defaults out recorded the LATER-table hash."""
    out = tmp_path / "old"
    with pytest.raises(Interrupted):
        luxogp.run(tiny_config(**TINY), out=out, stop=stop_after(1))
    path = out / "checkpoint.json"
    doc = json.loads(path.read_text())
    for sha, resumes in [(legacy_config_hash(tiny_config(**TINY)), True), ("0" * 64, False)]:
        path.write_text(json.dumps({**doc, "config_sha256": sha}))
        if resumes:
            read_checkpoint(out).check(tiny_config(**TINY), read_checkpoint(out).identity.character_digest)
        else:
            with pytest.raises(CheckpointError, match="different config"):
                read_checkpoint(out).check(tiny_config(**TINY), read_checkpoint(out).identity.character_digest)
    path.write_text(json.dumps({**doc, "config_sha256": legacy_config_hash(tiny_config(**TINY))}))
    resume_run(out)
    same_run(reference, out)


def test_resuming_a_finished_run_changes_nothing(reference, tmp_path):
    out = tmp_path / "done"
    luxogp.run(tiny_config(**TINY), out=out)
    resume_run(out)
    same_run(reference, out)


def test_resume_with_two_workers_is_identical(reference, tmp_path):
    out = tmp_path / "w2"
    with pytest.raises(Interrupted):
        luxogp.run(tiny_config(**TINY), out=out, stop=stop_after(2))
    resume_run(out, ["workers=2"])
    same_run(reference, out)


def test_changed_config_is_refused(tmp_path):
    out = tmp_path / "run"
    with pytest.raises(Interrupted):
        luxogp.run(tiny_config(**TINY), out=out, stop=stop_after(1))
    before = (out / "checkpoint.json").read_bytes()
    (out / "config.yaml").write_text(dump_config(tiny_config(**{**TINY, "gp.crossover_rate": 0.5})))
    with pytest.raises(CheckpointError, match="different config") as info:
        resume_run(out)
    assert "\n" not in str(info.value)
    assert (out / "checkpoint.json").read_bytes() == before


@pytest.mark.parametrize(("edit", "message"), [
    (lambda d: d["versions"].update(deap="0.0.1"), "other library versions: deap 0.0.1"),
    (lambda d: d.update(character_digest="0" * 16), "different character"),
    (lambda d: d.update(format=99), "unsupported format"),
    (lambda d: d.update(population=[["(__import__ 'os')", "t", "t"]]), "corrupt"),
    (lambda d: d.update(population=[["t"]]), "corrupt"),
    (lambda d: d.update(rng=[3, "x", None]), "corrupt"),
    (lambda d: d["cache"].update(entries=d["cache"]["entries"] + 1), "corrupt"),
    (lambda d: d["cache"].update(bytes=d["cache"]["bytes"] + 7), "corrupt"),
    (lambda d: d["cache"].update(journal="../elsewhere.jsonl"), "corrupt"),
    (lambda d: d.update(next_generation="1"), "corrupt"),
])
def test_tampered_checkpoint_is_refused(tmp_path, edit, message):
    out = tmp_path / "run"
    with pytest.raises(Interrupted):
        luxogp.run(tiny_config(**TINY), out=out, stop=stop_after(1))
    doc = json.loads((out / "checkpoint.json").read_text())
    edit(doc)
    (out / "checkpoint.json").write_text(json.dumps(doc))
    with pytest.raises(CheckpointError) as info:
        resume_run(out)
    assert message in str(info.value) and "\n" not in str(info.value)


@pytest.mark.parametrize("damage", ["garbage", "truncated", "missing"])
def test_damaged_cache_journal_is_refused_and_left_alone(tmp_path, damage):
    out = tmp_path / "run"
    with pytest.raises(Interrupted):
        luxogp.run(tiny_config(**TINY), out=out, stop=stop_after(1))
    journal = out / "cache.jsonl"
    data = journal.read_bytes()
    if damage == "garbage":
        journal.write_bytes(b'["k",[["x"]]]' + data[13:])
    elif damage == "truncated":
        journal.write_bytes(data[:-5])
    else:
        journal.unlink()
    before = journal.read_bytes() if journal.exists() else None
    with pytest.raises(CheckpointError, match="corrupt") as info:
        resume_run(out)
    assert "\n" not in str(info.value)
    assert (journal.read_bytes() if journal.exists() else None) == before


def test_what_a_killed_run_appended_after_its_checkpoint_is_dropped(tmp_path, reference):
    out = tmp_path / "run"
    with pytest.raises(Interrupted):
        luxogp.run(tiny_config(**TINY), out=out, stop=stop_after(2))
    with open(out / "cache.jsonl", "ab") as f:
        f.write(b'["(+ t t) t t",[[1.0,2.0')  # a torn line: the run died in the middle of an append
    resume_run(out)
    same_run(reference, out)


@pytest.mark.parametrize("text", ["", "{", "[1, 2]", '{"kind": "luxogp-checkpoint", "x": NaN}', "[" * 100000,
                                  "\xff\xfe"])
def test_garbage_checkpoint_is_refused(tmp_path, text):
    (tmp_path / "config.yaml").write_text(dump_config(tiny_config(**TINY)))
    (tmp_path / "checkpoint.json").write_text(text, encoding="latin-1")
    with pytest.raises(CheckpointError) as info:
        resume_run(tmp_path)
    assert "\n" not in str(info.value)


def test_folder_without_checkpoint_or_config(tmp_path):
    with pytest.raises(luxogp.LuxoError, match="not a run folder"):
        resume_run(tmp_path)
    (tmp_path / "config.yaml").write_text(dump_config(tiny_config(**TINY)))
    with pytest.raises(CheckpointError, match="--force"):
        resume_run(tmp_path)


class _FullDisk(io.RawIOBase):
    def writable(self) -> bool:
        return True

    def write(self, _data) -> int:
        raise OSError(errno.ENOSPC, "No space left on device")


def test_disk_full_keeps_the_last_checkpoint_and_resumes(reference, tmp_path, monkeypatch):
    out = tmp_path / "run"
    real_open = open
    full = {"on": False}

    def fake_open(path, mode="r", *args, **kw):
        if full["on"] and "w" in mode:
            real_open(path, mode, *args, **kw).close()  # the temporary file is created, then writing fails
            return _FullDisk()
        return real_open(path, mode, *args, **kw)

    def fill_disk(gen, _population):
        if gen.generation == 1:
            full["on"] = True

    monkeypatch.setattr(results, "open", fake_open, raising=False)
    with pytest.raises(OutputError) as info:
        luxogp.run(tiny_config(**TINY), out=out, hooks=[fill_disk])
    message = str(info.value)
    assert "No space left on device" in message and "checkpoint.json" in message and "--resume" in message
    assert "\n" not in message and info.value.exit_code == 1
    assert read_checkpoint(out).next_generation == 1  # the checkpoint of generation 2 could not be written
    assert len(pd.read_csv(out / "log.csv")) == 2
    assert not list(out.glob(".*tmp*"))
    monkeypatch.undo()
    resume_run(out)
    same_run(reference, out)


def test_unwritable_run_folder_is_a_clear_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    for out in (blocker / "run", Path("/proc/luxogp-run")):  # unwritable even for root
        with pytest.raises(luxogp.LuxoError) as info:
            luxogp.run(tiny_config(**TINY), out=out)
        assert "cannot create run folder" in str(info.value) and "\n" not in str(info.value)


def test_failed_write_leaves_the_old_file(tmp_path, monkeypatch):
    path = tmp_path / "f.txt"
    results.atomic_write(path, "old")

    def boom(*_a):
        raise OSError(errno.EIO, "Input/output error")

    monkeypatch.setattr(results.os, "replace", boom)
    with pytest.raises(OutputError, match="Input/output error"):
        results.atomic_write(path, "new")
    assert path.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["f.txt"]


def test_controller_text_of_resumed_run_names_the_original_config(reference, tmp_path):
    out = tmp_path / "run"
    with pytest.raises(Interrupted):
        luxogp.run(tiny_config(**TINY), out=out, stop=stop_after(2), source="configs/x.yaml")
    result = resume_run(out)
    assert '(config "configs/x.yaml")' in controller_text(result.controller)


def test_tree_line_reads_back_and_matches_the_controller_writer():
    import random as _random

    from deap import gp as dgp

    from luxogp.gp import make_pset
    from luxogp.gp.io import parse_tree, tree_line, tree_text
    from luxogp.gp.rng import RNG
    from luxogp.gp.sexpr import parse
    from luxogp.gp.tree import from_deap

    terms = ("t", "a0", "goal_met")
    pset = make_pset(terms)
    RNG.current = _random.Random(4)
    for _ in range(200):
        tokens = from_deap(dgp.PrimitiveTree(dgp.genHalfAndHalf(pset, 0, 7)))
        line = tree_line(tokens)
        assert "\n" not in line and line == " ".join(tree_text(tokens).split())
        assert parse_tree(parse(line)[0], set(terms)) == tokens
    known = parse_tree(parse("(ifltz (- t 0.25) (* a0 -2.5) goal_met)")[0], set(terms))
    assert tree_line(known) == "(ifltz (- t 0.25) (* a0 -2.5) goal_met)"
    assert tree_text(known, width=20) == "(ifltz (- t 0.25)\n       (* a0 -2.5)\n       goal_met)"
