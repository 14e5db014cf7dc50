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


def _box(name: str, mass: float, size: tuple[float, float, float], z: float) -> str:
    x, y, h = size
    ixx, iyy, izz = (mass * (y * y + h * h) / 12, mass * (x * x + h * h) / 12, mass * (x * x + y * y) / 12)
    return (f'<link name="{name}"><inertial><origin xyz="0 0 {z}"/><mass value="{mass}"/>'
            f'<inertia ixx="{ixx:.6g}" iyy="{iyy:.6g}" izz="{izz:.6g}" ixy="0" ixz="0" iyz="0"/></inertial>'
            f'<collision><origin xyz="0 0 {z}"/><geometry><box size="{x} {y} {h}"/></geometry></collision></link>')


def _joint(name: str, parent: str, child: str, xyz: str, axis: str) -> str:
    return (f'<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{xyz}"/><axis xyz="{axis}"/><limit lower="-1" upper="1" effort="200" velocity="20"/>'
            '</joint>')


def biped_urdf(folder: Path) -> Path:
    """A 30 kg biped whose ankles are a humanoid's (a Unitree G1's): a pitch and a roll joint with a 70 g link
    between them, and a flat 0.6 kg foot that turns about its roll axis with a tenth of its largest moment."""
    parts = [_box("trunk", 20.0, (0.2, 0.3, 0.4), 0.2)]
    for side, y in (("l", 0.1), ("r", -0.1)):
        parts += [_box(f"{side}_thigh", 3.0, (0.08, 0.08, 0.35), -0.175),
                  _box(f"{side}_shin", 2.0, (0.07, 0.07, 0.35), -0.175),
                  _box(f"{side}_ankle", 0.07, (0.03, 0.03, 0.03), 0.0),
                  _box(f"{side}_foot", 0.6, (0.2, 0.08, 0.03), -0.03),
                  _joint(f"{side}_hip", "trunk", f"{side}_thigh", f"0 {y} 0", "0 1 0"),
                  _joint(f"{side}_knee", f"{side}_thigh", f"{side}_shin", "0 0 -0.35", "0 1 0"),
                  _joint(f"{side}_ankle_pitch", f"{side}_shin", f"{side}_ankle", "0 0 -0.35", "0 1 0"),
                  _joint(f"{side}_ankle_roll", f"{side}_ankle", f"{side}_foot", "0 0 0", "1 0 0")]
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "biped.urdf"
    path.write_text('<?xml version="1.0"?><robot name="biped">' + "".join(parts) + "</robot>")
    return path


def test_the_drafted_springs_are_stable_on_a_humanoids_light_ankles(tmp_path):
    # The draft once bounded kd by the largest principal moment of what each joint carries, as if the joints
    # below were rigid: a G1's ankle roll got 5 x the damping its foot stands at 240 Hz, and its legs shook
    # apart within 0.1 s. Now the bound is the inertia a joint turns when the others give, and the figure's
    # springs are checked together (the step's spectral radius).
    import numpy as np

    from luxogp.analysis.sidecar import Pose, explicit_radius, measure_pose
    from luxogp.character import parse_urdf
    from luxogp.config import SimConfig
    from luxogp.sim.mujoco_backend import MuJoCoWorld
    from luxogp.sim.spring import make_spring

    urdf = biped_urdf(tmp_path / "biped")
    sidecar, notes = draft(urdf)
    actuated, pd = sidecar["actuated_joints"], sidecar["pd"]
    pose: Pose = measure_pose(urdf, parse_urdf(urdf)[1], {n: 0.0 for n in actuated})
    # legs stiff enough to hold the trunk up (the next test) on 0.6 kg feet: stable at a shorter step only,
    # which the sidecar says (max_dt), and which a world at a longer one refuses in one line
    assert sidecar["max_dt"] == "1/480" and any("max_dt 1/480 s" in n for n in notes)
    dt = 1 / 480
    assert explicit_radius(pose, actuated, pd["kp"], pd["kd"], dt) <= 1 + 1e-6
    assert explicit_radius(pose, actuated, pd["kp"], pd["kd"], 2 * dt) > 1.01
    # the foot turns about its roll axis with a small share of its largest moment: the bound is that one
    assert pd["kd"]["l_ankle_roll"] <= 0.5 * pose.free_inertia("l_ankle_roll") / dt * 1.01
    (urdf.parent / "character.yaml").write_text(yaml.safe_dump({**sidecar, "urdf": urdf.name}))
    ch = load_character(urdf.parent / "character.yaml")
    assert ch.max_dt == pytest.approx(dt)
    with pytest.raises(LuxoError, match=r"character.yaml: its springs are unstable at sim.dt = 0.00416667 s: it "
                                        r"needs sim.dt at most 1/480 s \(max_dt in its sidecar\)"):
        MuJoCoWorld(ch, SimConfig(backend="mujoco"))
    # and in the air, kicked at the ankles, the legs settle instead of shaking apart (MuJoCo, no gravity)
    world = MuJoCoWorld(ch, SimConfig(backend="mujoco", gravity=0.0, settle_time=0.0, dt=dt))
    world.data.qpos[2] = 2.0
    for name in ("l_ankle_roll", "r_ankle_pitch"):
        world.data.qvel[world._dadr[ch.actuated.index(name)]] = 2.0
    spring, hold = make_spring(ch), (0.0,) * ch.n_joints
    for _ in range(480):
        s = world.read()
        world.step(list(spring(hold, s.q, s.dq)))
    speeds = np.abs(world.data.qvel[world._dadr])
    world.close()
    assert speeds.max() < 0.5, dict(zip(ch.actuated, speeds.round(2)))


def test_a_leg_is_stiffer_than_the_body_toppling_over_it(tmp_path):
    # A humanoid on PD alone stands only if each leg's spring is stiffer than gravity tipping the body over
    # it (m g h per foot): the G1's drafted ankles were 60 N m/rad under a 215 N m/rad topple, and it fell.
    urdf = biped_urdf(tmp_path / "biped")
    sidecar, _ = draft(urdf)
    kp = sidecar["pd"]["kp"]
    weight = 9.81 * (20 + 2 * (3 + 2 + 0.07 + 0.6)) / 2  # N on each foot
    assert kp["l_ankle_pitch"] >= 2 * weight * 0.65  # the body's centre of mass about 0.65 m over the ankle
    assert kp["l_ankle_roll"] >= 2 * weight * 0.65


def test_a_velocity_limit_is_a_motors_torque_speed_line(tmp_path):
    # A G1's 25 N m wrist motor on a 0.3 kg link spins it past 500 rad/s where nothing limits its speed (no
    # rotor inertia in the model), and every case of a random controller blew up. The URDF's <limit velocity>
    # now bounds it: the torque along the motion falls linearly to nothing at that speed, braking keeps it all.
    import dataclasses

    import numpy as np

    from luxogp.sim.spring import make_spring

    urdf = biped_urdf(tmp_path / "biped")
    sidecar, notes = draft(urdf)
    assert sidecar["pd"]["velocity_limit"] == {n: 20.0 for n in sidecar["actuated_joints"]}
    assert any("velocity limits from the URDF" in n for n in notes)
    (urdf.parent / "character.yaml").write_text(yaml.safe_dump({**sidecar, "urdf": urdf.name}))
    ch = load_character(urdf.parent / "character.yaml")
    n, lim = ch.n_joints, ch.torque_limit
    spring = make_spring(ch)
    far = (1e3,) * n  # a target far ahead (clamped to the upper limit), from the lower limit
    at = tuple(ch.lower)
    asked = ch.kp * (ch.upper - ch.lower)  # what the spring asks for at rest, more than every limit here
    assert np.all(asked > lim)
    for speed, share in [(0.0, 1.0), (10.0, 0.5), (15.0, 0.25), (20.0, 0.0), (40.0, 0.0), (-10.0, 1.0)]:
        tau = np.array(spring(far, at, (speed,) * n))
        wanted = np.minimum(asked - ch.kd * speed, share * lim)
        np.testing.assert_allclose(tau, wanted, rtol=1e-12, atol=1e-12, err_msg=f"at {speed} rad/s")
    back = np.array(spring((-1e3,) * n, tuple(ch.upper), (10.0,) * n))  # braking against the motion: all of it
    np.testing.assert_allclose(back, -lim)
    # without the sidecar's limit the spring is what it always was (every shipped character's)
    plain = make_spring(dataclasses.replace(ch, velocity_limit=None))
    np.testing.assert_allclose(plain(far, at, (40.0,) * n), np.minimum(asked - ch.kd * 40.0, lim))
    urdf.write_text(urdf.read_text().replace('velocity="20"', 'velocity="1000"'))
    assert "velocity_limit" not in draft(urdf)[0]["pd"]  # a placeholder, as effort="1000" is
