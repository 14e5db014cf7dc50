"""Config loading: defaults, overrides, and one clear line for every mistake."""

import subprocess
import sys
from pathlib import Path

import pytest

from luxogp.config import dump_config, load_config
from luxogp.errors import ConfigError

ROOT = Path(__file__).resolve().parent.parent
CONFIGS = sorted((ROOT / "configs").glob("*.yaml"))


@pytest.mark.parametrize("path", CONFIGS, ids=[p.stem for p in CONFIGS])
def test_shipped_configs_validate(path):
    cfg = load_config(path)
    assert cfg.gp.population >= 2


def test_table1_and_tuned_match_the_paper():
    t1 = load_config(ROOT / "configs" / "lamp_hop_table1.yaml")
    assert (t1.gp.population, t1.gp.generations, t1.gp.tournament_size, t1.gp.crossover_rate) == (400, 50, 6, 0.9)
    assert t1.gp.selection == "tournament"
    assert (t1.cases.count, t1.cases.goal_range) == (6, (0.05, 0.60))
    tuned = load_config(ROOT / "configs" / "lamp_hop_tuned.yaml")
    assert (tuned.gp.population, tuned.gp.generations, tuned.gp.tournament_size, tuned.gp.crossover_rate) == (
        250, 30, 6, 0.8)


def test_overrides_and_fractions():
    cfg = load_config(overrides=["gp.population=33", "sim.dt=1/120", "cases.goal_range=[0.1, 0.2]",
                                 "gp.selection=proportionate", "seed=7", "workers=2"])
    assert cfg.gp.population == 33 and cfg.sim.dt == pytest.approx(1 / 120)
    assert cfg.cases.goal_range == (0.1, 0.2) and cfg.gp.selection == "proportionate"
    assert (cfg.seed, cfg.workers) == (7, 2)


def test_resolved_config_round_trips(tmp_path):
    cfg = load_config(ROOT / "configs" / "lamp_hop_quick.yaml", overrides=["gp.population=17"])
    path = tmp_path / "config.yaml"
    path.write_text(dump_config(cfg))
    assert load_config(path) == cfg


@pytest.mark.parametrize(("data", "expected"), [
    ({"gp": {"populaton": 10}}, "unknown key 'gp.populaton' (did you mean 'gp.population'?)"),
    ({"population": 10}, "unknown key 'population' (did you mean 'gp.population'?)"),
    ({"gp": {"population": -3}}, "gp.population"),
    ({"gp": {"population": "many"}}, "gp.population"),
    ({"gp": {"selection": "roulette"}}, "gp.selection"),
    ({"gp": {"crossover_rate": 1.5}}, "gp.crossover_rate"),
    ({"cases": {"goal_range": [0.6, 0.05]}}, "goal_range"),
    ({"cases": {"count": 0}}, "cases.count"),
    ({"sim": {"dt": 0}}, "sim.dt"),
    ({"sim": {"dt": ".nan"}}, "sim.dt"),
    ({"task": {"duration": "long"}}, "task.duration"),
    ({"fitness": {"weights": {"fal": 1}}},
     "fitness.weights.fal: task 'hop' has no style term 'fal' (its terms: early, still, fall, neutral); "
     "did you mean 'fall'?"),
    ({"gp": 5}, "gp"),
    ({"seed": -1}, "seed"),
])
def test_mistakes_name_the_key(data, expected):
    with pytest.raises(ConfigError) as info:
        load_config(data=data)
    assert expected in str(info.value)
    assert "\n" not in str(info.value)


def test_nan_from_yaml_is_refused(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("sim:\n  dt: .nan\n")
    with pytest.raises(ConfigError, match="sim.dt"):
        load_config(path)


def test_file_errors(tmp_path):
    with pytest.raises(ConfigError, match="no such file"):
        load_config(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("gp: [1, 2\n")
    with pytest.raises(ConfigError, match="invalid YAML"):
        load_config(bad)
    listy = tmp_path / "list.yaml"
    listy.write_text("- 1\n- 2\n")
    with pytest.raises(ConfigError, match="mapping"):
        load_config(listy)
    tagged = tmp_path / "tag.yaml"
    tagged.write_text("name: !!python/object/apply:os.system ['echo hi']\n")
    with pytest.raises(ConfigError, match="invalid YAML"):
        load_config(tagged)


def test_bad_override_syntax():
    with pytest.raises(ConfigError, match="key.path=value"):
        load_config(overrides=["gp.population"])
    with pytest.raises(ConfigError, match="not a section"):
        load_config(data={"seed": 1}, overrides=["seed.x=1"])


def test_cli_misspelt_key_is_one_line_exit_2(tmp_path):
    path = tmp_path / "typo.yaml"
    path.write_text("gp:\n  populaton: 10\n")
    proc = subprocess.run([sys.executable, "-m", "luxogp", "run", str(path), "--out", str(tmp_path / "r")],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert str(path) in lines[0] and "gp.populaton" in lines[0] and "gp.population" in lines[0]
    assert "Traceback" not in proc.stderr
    assert not (tmp_path / "r").exists()


def test_the_recommended_config_is_the_arm_it_was_measured_as():
    """configs/lamp_hop.yaml runs what the recipe_mujoco sweep ran, so its results page holds for it;
    on pybullet it is the recipe_pace arm, the same settings screened there."""
    from luxogp.sweep import load_sweep, run_config

    def arm(sweep_file: str) -> dict:
        sweep, base = load_sweep(ROOT / "configs" / "sweeps" / sweep_file)
        ((_, overrides),) = sweep.variants()
        return run_config(sweep, base, overrides, seed=3).to_dict()

    recipe = load_config(ROOT / "configs" / "lamp_hop.yaml", overrides={"seed": 3}).to_dict()
    arms = {"mujoco": arm("recipe_mujoco.yaml"), "pybullet": arm("recipe_pace.yaml"),
            "recipe on pybullet": load_config(ROOT / "configs" / "lamp_hop.yaml",
                                              overrides={"seed": 3, "sim.backend": "pybullet"}).to_dict()}
    for config in (recipe, *arms.values()):
        for key in ("name", "export"):  # the run's label and what it exports after evolving
            config.pop(key)
    assert recipe["sim"]["backend"] == "mujoco"
    assert recipe == arms["mujoco"]
    assert arms["recipe on pybullet"] == arms["pybullet"]


def _numbers(data, prefix=()):
    """Every number in a resolved config: (key path, value)."""
    for key, value in data.items():
        if isinstance(value, dict):
            yield from _numbers(value, (*prefix, key))
        elif isinstance(value, (int, float)) and not isinstance(value, bool):
            yield (*prefix, key), value
        elif isinstance(value, list) and value and all(isinstance(v, (int, float)) for v in value):
            yield (*prefix, key, 0), value[0]


def _with(data, path, value):
    import copy

    out = copy.deepcopy(data)
    node = out
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return out


@pytest.mark.parametrize("name", ["lamp_hop.yaml", "lamp_limbo.yaml", "lamp_keyframes.yaml",
                                  "swivel_lamp_goal_in_plane.yaml"])
def test_every_number_refuses_a_boolean_and_a_non_finite_value_naming_its_range(name):
    import yaml

    from luxogp.config import validate

    data = yaml.safe_load(dump_config(load_config(ROOT / "configs" / name)))
    numbers = list(_numbers(data))
    assert len(numbers) > 40
    for path, _value in numbers:
        key = ".".join(map(str, path))
        for bad, said in ((True, "expected a number, got true"), (float("inf"), "inf is outside"),
                          (float("nan"), "nan is outside"), (-1e300, "-1e300 is outside")):
            with pytest.raises(ConfigError) as info:
                validate(_with(data, path, bad))
            message = str(info.value)
            assert key in message and said in message and message.count("\n") == 0, (key, bad, message)
