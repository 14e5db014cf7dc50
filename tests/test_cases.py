import numpy as np
import pytest
from helpers import ROOT

from luxogp.tasks.cases import fitness_case_goals, poisson_disk_1d


def test_count_range_and_sorted():
    goals = fitness_case_goals(6, (0.05, 0.60), seed=3)
    assert len(goals) == 6
    assert np.all((goals >= 0.05) & (goals <= 0.60))
    assert np.all(np.diff(goals) > 0)


def test_spacing_respected():
    rng = np.random.default_rng(0)
    samples = poisson_disk_1d(8, 0.0, 1.0, rng, min_spacing=0.08)
    assert np.min(np.diff(np.sort(samples))) >= 0.08


def test_default_spacing_is_half_the_even_spacing():
    for seed in range(20):
        goals = fitness_case_goals(6, (0.05, 0.60), seed=seed)
        assert np.min(np.diff(goals)) >= 0.5 * 0.55 / 6 - 1e-12


def test_seeded_and_not_a_grid():
    a = fitness_case_goals(6, (0.05, 0.60), seed=11)
    b = fitness_case_goals(6, (0.05, 0.60), seed=11)
    c = fitness_case_goals(6, (0.05, 0.60), seed=12)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)
    steps = np.diff(a)
    assert np.ptp(steps) > 1e-3, "samples should not be a regular grid"


def test_impossible_spacing_still_returns():
    rng = np.random.default_rng(0)
    samples = poisson_disk_1d(10, 0.0, 0.1, rng, min_spacing=0.5, max_tries=50)
    assert len(samples) == 10


def test_degenerate_range():
    assert np.all(fitness_case_goals(3, (0.3, 0.3), seed=0) == 0.3)


def test_rejects_bad_arguments():
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError):
        poisson_disk_1d(0, 0, 1, rng)
    with pytest.raises(ValueError):
        poisson_disk_1d(3, 1, 0, rng)


def test_stratified_goals_cover_every_bin_and_both_ends():
    for seed in range(20):
        goals = fitness_case_goals(6, (0.05, 0.60), seed=seed, sampling="stratified")
        bins = np.floor((goals - 0.05) / (0.55 / 6)).astype(int)
        assert bins.tolist() == list(range(6)) and np.all(np.diff(goals) > 0)
    assert not np.array_equal(fitness_case_goals(6, (0.05, 0.60), seed=1, sampling="stratified"),
                              fitness_case_goals(6, (0.05, 0.60), seed=2, sampling="stratified"))


def test_poisson_goals_can_leave_an_end_uncovered():
    """Why stratified sampling exists: seed 1's Poisson-disk cases stop short of the range's far end."""
    goals = fitness_case_goals(6, (0.05, 0.60), seed=1)
    assert goals.max() < 0.60 - 0.55 / 6


def test_a_setting_added_later_keeps_old_checkpoints_resumable():
    """The config hash leaves out every setting at its default, so a new one (at a default that keeps the old
    behaviour) needs no entry anywhere; checkpoints hashed the older way (LATER, frozen) still resume."""
    import hashlib
    import json

    from luxogp.config import RunConfig, TaskConfig, load_config
    from luxogp.results.checkpoint import (
        LATER,
        LATER_SECTIONS,
        LEGACY_KEYS,
        MOVED,
        UNHASHED,
        config_hash,
        hashed_settings,
        legacy_config_hash,
    )

    config = load_config()
    assert hashed_settings(config)["task"] == {} and "workers" not in hashed_settings(config)
    assert config_hash(load_config(overrides={"cases.sampling": "stratified"})) != config_hash(config)
    assert config_hash(load_config(overrides={"task.rest_time": 0.5})) != config_hash(config)
    assert config_hash(load_config(overrides={"workers": 2})) == config_hash(config)

    class LaterTask(TaskConfig):  # a release that adds task.new_knob, at a default that changes nothing
        new_knob: float = 0.5

    class LaterRun(RunConfig):
        task: LaterTask = LaterTask()

    later = LaterRun.model_validate(config.to_dict())
    assert later.to_dict()["task"]["new_knob"] == 0.5 and config_hash(later) == config_hash(config)
    assert config_hash(LaterRun.model_validate({**config.to_dict(), "task": {"new_knob": 1.0}})) != config_hash(config)

    # a section added later (interactive:) at its defaults is left out whole; away from them it counts
    assert "interactive" not in hashed_settings(config)
    picked = load_config(overrides={"interactive.every": 2})
    assert config_hash(picked) != config_hash(config) and legacy_config_hash(picked) is None
    data = {k: v for k, v in config.to_dict().items() if k not in UNHASHED and k not in LATER_SECTIONS}
    params = dict(data["task"]["params"])  # hop's own settings were task.* keys then
    data["task"] = {**data["task"], **{k: params.pop(k) for k in MOVED}, "params": params}
    data = {k: ({kk: vv for kk, vv in v.items() if kk in LEGACY_KEYS[k]} if isinstance(v, dict) else v)
            for k, v in data.items() if isinstance(v, dict) or k in LEGACY_KEYS[""]}
    for section, key in LATER:
        del data[section][key]  # as the config was before the key existed
    assert legacy_config_hash(config) == hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()
    assert legacy_config_hash(load_config(overrides={"export.skeleton": True})) is None  # no older run had it
    # export.skeleton's default went from false to unset: a resolved config that spells false out (every run
    # folder's before the change) hashes as the default, and only true is hashed, as before
    hashes = {v: config_hash(load_config(overrides={"export.skeleton": v})) for v in (None, False, True)}
    assert hashes[None] == hashes[False] == config_hash(load_config()) != hashes[True]


def test_a_checkpoint_written_before_hops_settings_moved_into_its_params_still_matches():
    """The config of a run checkpointed with task.pace at the task's level (the hash leaving defaults out), and
    the hash its checkpoint recorded; the moved keys are read back into task.params."""
    from luxogp.config import load_config
    from luxogp.results.checkpoint import config_hash, moved_config_hash

    config = load_config(ROOT / "tests" / "fixtures" / "moved_run_config.yaml")
    assert config.task.params["pace"] == 0.1 and config.task.params["bearing_range"] == (-60.0, 60.0)
    assert moved_config_hash(config) == "9419768af4efc35cfa358df0cd062a0b25526712b839d1f81f20f78c7786f4e7"
    assert config_hash(config) != moved_config_hash(config)  # the new hash sees pace among the params
    moved_back = load_config(data={**config.to_dict(), "task": {**config.to_dict()["task"], "params": {
        "bearing_range": [-60.0, 60.0], "pace": 0.1}}})  # written the new way: the same run, the same hashes
    assert config_hash(moved_back) == config_hash(config) and moved_config_hash(moved_back) == moved_config_hash(config)


def test_a_checkpoint_the_older_code_wrote_still_matches_its_config():
    """The config of a run checkpointed by luxogp before the hash left its defaults out (a hop recipe seed,
    written 2026-12-22), and the hash that checkpoint recorded."""
    from luxogp.config import load_config
    from luxogp.results.checkpoint import legacy_config_hash

    config = load_config(ROOT / "tests" / "fixtures" / "legacy_run_config.yaml")
    assert legacy_config_hash(config) == "ad9ba7851edc75c2424d8a07347d2a2d172bb6aec037959ec144d2de4fa53715"
