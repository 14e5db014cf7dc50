"""`luxogp character init`: a sidecar drafted from a URDF alone, that loads and stands; `luxogp check`
runs the same stand and refuses a character that cannot hold its neutral pose."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from luxogp.analysis.sidecar import draft, init_character, stands
from luxogp.character import load_character
from luxogp.errors import LuxoError

ROOT = Path(__file__).resolve().parent.parent


def cli(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "luxogp", *map(str, args)], capture_output=True, text=True,
                          timeout=600, cwd=cwd)


def bare(tmp_path: Path, name: str) -> Path:
    """A shipped character's URDF alone in a folder, as a user brings one: no sidecar."""
    folder = tmp_path / name
    folder.mkdir()
    return Path(shutil.copy(ROOT / "characters" / name / f"{name}.urdf", folder))


@pytest.mark.parametrize("name", ["lamp", "hopper"])
def test_a_drafted_sidecar_loads_and_stands_on_both_backends(tmp_path, name):
    urdf = bare(tmp_path, name)
    made = init_character(urdf)
    assert made.path == urdf.parent / "character.yaml" and all(s.stands for s in made.standing)
    assert {s.backend for s in made.standing} == {"pybullet", "mujoco"}
    ch = load_character(made.path)
    assert ch.n_joints == 3 and ch.root == ch.base_link
    text = made.path.read_text()
    assert text.startswith("# Drafted by `luxogp character init`") and "actuated joints:" in text
    # The shipped sidecar's choices, found again from the URDF alone: the joints, what lies on the floor.
    shipped = yaml.safe_load((ROOT / "characters" / name / "character.yaml").read_text())
    assert list(ch.actuated) == shipped["actuated_joints"]
    assert set(shipped["fall_links"]) <= set(ch.fall_links)
    assert 0.0 < ch.start_position[2] < 0.03  # its lowest point just above the floor


def test_the_gains_suit_the_masses():
    sidecar, _ = draft(ROOT / "characters" / "lamp" / "lamp.urdf")
    kp, kd = sidecar["pd"]["kp"], sidecar["pd"]["kd"]
    assert kp["j0"] > kp["j1"] > kp["j2"] > 0  # the base joint carries the most
    assert all(0 < kd[j] < 0.2 for j in kd)  # an explicit spring at 240 Hz (the hand-made lamp: 0.12)
    assert sidecar["pd"]["torque_limit"] == {"j0": 6.0, "j1": 6.0, "j2": 6.0}  # the URDF's effort


def test_init_and_check_from_the_command_line(tmp_path):
    urdf = bare(tmp_path, "lamp")
    made = cli("character", "init", urdf)
    assert made.returncode == 0, made.stderr
    assert "ok: it stands for 2 s on pybullet" in made.stdout and "ok: it stands for 2 s on mujoco" in made.stdout
    config = tmp_path / "run.yaml"
    config.write_text("character: lamp/character.yaml\ngp: {population: 10, generations: 1}\n")  # the draft
    checked = cli("check", config)
    assert checked.returncode == 0, checked.stderr
    assert "character 'lamp' stands for 2 s" in checked.stderr and yaml.safe_load(checked.stdout)["gp"]
    again = cli("character", "init", urdf)  # never overwritten without --force
    assert again.returncode == 2 and "exists already (--force replaces it)" in again.stderr
    assert len(again.stderr.strip().splitlines()) == 1


def test_check_refuses_a_character_that_cannot_stand(tmp_path):
    urdf = bare(tmp_path, "lamp")
    made = init_character(urdf)
    side = yaml.safe_load(made.path.read_text())
    side["pd"]["kp"] = {j: 0.0 for j in side["pd"]["kp"]}  # no springs: it folds up
    made.path.write_text(yaml.safe_dump(side))
    assert not stands(made.path).stands
    config = tmp_path / "run.yaml"
    config.write_text(f"character: {urdf.parent}\n")
    checked = cli("check", config)
    assert checked.returncode == 2 and "Traceback" not in checked.stderr
    line = checked.stderr.strip().splitlines()[-1]
    assert "character.yaml" in line and "in its neutral pose" in line


@pytest.mark.parametrize("case", ["no_joint", "outside", "missing"])
def test_init_refuses_in_one_line(tmp_path, case):
    urdf = tmp_path / "a" / "thing.urdf"
    urdf.parent.mkdir()
    out = None
    if case == "no_joint":
        urdf.write_text('<robot name="b"><link name="b"><inertial><mass value="1"/>'
                        '<inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link></robot>')
        words = "no revolute or continuous joint"
    elif case == "outside":
        shutil.copy(ROOT / "characters" / "lamp" / "lamp.urdf", urdf)
        out = tmp_path / "elsewhere" / "character.yaml"
        words = "folder or above it"
    else:
        words = "no such file"
    with pytest.raises(LuxoError, match=words):
        init_character(urdf, out)


def test_an_effort_that_is_a_placeholder_gives_a_limit_from_the_masses(tmp_path):
    # robotics URDFs often say effort="1000" for every joint (Solo's do): a 2.5 kg quadruped with 1000 N m
    # motors would fling itself away, so the draft takes 3 x what gravity needs, and says so
    urdf = bare(tmp_path, "lamp")
    urdf.write_text(urdf.read_text().replace('effort="6"', 'effort="1000"'))
    sidecar, notes = draft(urdf)
    limits = sidecar["pd"]["torque_limit"]
    assert all(0 < v < 10 for v in limits.values()), limits
    assert any("effort (1000 N m)" in n and "placeholder" in n for n in notes)
    (tmp_path / "b").mkdir()
    assert draft(bare(tmp_path / "b", "lamp"))[0]["pd"]["torque_limit"] == {"j0": 6.0, "j1": 6.0, "j2": 6.0}
