"""Characters: the lamp is physically consistent; broken URDFs are refused before pybullet."""

import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from luxogp.character import load_character
from luxogp.errors import CharacterError

ROOT = Path(__file__).resolve().parent.parent
LAMP = ROOT / "characters" / "lamp"


def test_lamp_is_a_desk_lamp(lamp):
    assert lamp.actuated == ("j0", "j1", "j2")
    assert lamp.link_order() == ["base", "lower_arm", "upper_arm", "head"]
    assert len(lamp.links) == 4 and lamp.base_link == "base"
    assert 0.5 < lamp.total_mass < 1.5
    base = lamp.links["base"].visuals[0]
    assert base.kind == "cylinder" and 2 * base.size[0] == pytest.approx(0.15)
    assert np.all(lamp.lower < lamp.neutral) and np.all(lamp.neutral < lamp.upper)
    assert set(lamp.fall_links) == {"lower_arm", "upper_arm", "head"}


def test_lamp_masses_match_geometry(lamp):
    # The generator derives masses from volumes and densities: check one by hand.
    arm = lamp.links["lower_arm"]
    assert arm.mass == pytest.approx(1200 * 0.018 * 0.018 * 0.20, rel=1e-4)


def copy_lamp(tmp_path: Path) -> Path:
    dest = tmp_path / "lamp"
    shutil.copytree(LAMP, dest)
    return dest


def broken(tmp_path, old, new):
    folder = copy_lamp(tmp_path)
    urdf = folder / "lamp.urdf"
    text = urdf.read_text()
    assert old in text
    urdf.write_text(text.replace(old, new, 1))
    return folder


@pytest.mark.parametrize(("old", "new", "message"), [
    ('<mass value="0.07776"/>', '<mass value="0"/>', "non-positive mass"),
    ('<mass value="0.07776"/>', '<mass value="-1"/>', "non-positive mass"),
    ('ixx="0.0002613"', 'ixx="-0.0002613"', "not positive definite"),
    ('izz="4.19904e-06"', 'izz="0.01"', "triangle inequality"),
    ('<cylinder radius="0.075" length="0.025"/></geometry>\n      <material',
     '<mesh filename="../../etc/passwd"/></geometry>\n      <material', "leaves the character's folder"),
    ('<cylinder radius="0.075" length="0.025"/></geometry>\n      <material',
     '<mesh filename="/etc/passwd"/></geometry>\n      <material', "must be relative"),
    ('<cylinder radius="0.075" length="0.025"/></geometry>\n    </collision>',
     '<mesh filename="../x.obj"/></geometry>\n    </collision>', "leaves the character's folder"),
    ('<robot name="lamp">', '<robot name="lamp"', "not a valid URDF"),
    ('<child link="head"/>', '<child link="nohead"/>', "is not defined"),
    ('<axis xyz="0 1 0"/>', '<axis xyz="0 0 0"/>', "zero axis"),
    ('<mass value="0.07776"/>', '<mass value="heavy"/>', "not a list of numbers"),
])
def test_broken_urdf_is_refused(tmp_path, old, new, message):
    folder = broken(tmp_path, old, new)
    with pytest.raises(CharacterError) as info:
        load_character(folder)
    assert message in str(info.value) and "\n" not in str(info.value)
    assert "lamp.urdf" in str(info.value)


def test_reversed_limits_are_refused(tmp_path):
    folder = copy_lamp(tmp_path)
    urdf = folder / "lamp.urdf"
    text = urdf.read_text()
    lower, upper = math.radians(-60.0), math.radians(85.0)
    old = f'lower="{lower:.9g}" upper="{upper:.9g}"'
    assert old in text
    urdf.write_text(text.replace(old, f'lower="{upper:.9g}" upper="{lower:.9g}"'))
    with pytest.raises(CharacterError, match="reversed"):
        load_character(folder)


def test_billion_laughs_is_refused(tmp_path):
    folder = copy_lamp(tmp_path)
    (folder / "lamp.urdf").write_text(
        '<?xml version="1.0"?><!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;">]>'
        "<robot name='x'><link name='a'/></robot>")
    with pytest.raises(CharacterError, match="not a valid URDF"):
        load_character(folder)


@pytest.mark.parametrize(("old", "new", "message"), [
    ("base_link: base", "base_link: nothing", "base_link"),
    ("actuated_joints: [j0, j1, j2]", "actuated_joints: [j0, j1, j9]", "j9"),
    ("fall_links: [lower_arm, upper_arm, head]", "fall_links: [hat]", "hat"),
    ("urdf: lamp.urdf", "urdf: ../lamp.urdf", "leaves the character's folder"),
    ("urdf: lamp.urdf", "urdf: missing.urdf", "does not exist"),
    ("  kp: 6.0", "  kp: -6.0", "pd.kp"),
    ("  kp: 6.0", "  kpp: 6.0", "pd.kpp"),
    ("neutral_deg: {j0: 30.0", "neutral_deg: {j0: 300.0", "outside its limits"),
])
def test_broken_sidecar_is_refused(tmp_path, old, new, message):
    folder = copy_lamp(tmp_path)
    side = folder / "character.yaml"
    text = side.read_text()
    assert old in text
    side.write_text(text.replace(old, new, 1))
    with pytest.raises(CharacterError) as info:
        load_character(folder)
    assert message in str(info.value)


def test_unknown_character_lists_known_ones():
    with pytest.raises(CharacterError, match="known: .*lamp"):
        load_character("teapot")


CYLINDER_VISUAL = '<cylinder radius="0.075" length="0.025"/></geometry>\n      <material'


def _mesh_symlink_out(folder: Path) -> None:
    (folder / "m.obj").symlink_to("/etc/hostname")
    _edit(folder, CYLINDER_VISUAL, '<mesh filename="m.obj"/></geometry>\n      <material')


def _edit(folder: Path, old: str, new: str) -> None:
    urdf = folder / "lamp.urdf"
    text = urdf.read_text()
    assert old in text
    urdf.write_text(text.replace(old, new, 1))


def _first_limits(folder: Path, make) -> None:
    import re

    text = (folder / "lamp.urdf").read_text()
    m = re.search(r'lower="([^"]+)" upper="([^"]+)"', text)
    _edit(folder, m.group(0), make(m.group(1), m.group(2)))


@pytest.mark.parametrize(("damage", "message"), [
    (_mesh_symlink_out, "leaves the character's folder"),
    (lambda f: _edit(f, CYLINDER_VISUAL, '<mesh filename="file:///etc/passwd"/></geometry>\n      <material'),
     "must be relative"),
    (lambda f: _edit(f, CYLINDER_VISUAL, '<mesh filename="package://x/m.obj"/></geometry>\n      <material'),
     "must be relative"),
    (lambda f: _edit(f, '<mass value="0.07776"/>', '<mass value="nan"/>'), "finite"),
    (lambda f: _edit(f, 'ixx="0.0002613"', 'ixx="inf"'), "finite"),
    (lambda f: (f / "lamp.urdf").write_text(""), "not a valid URDF"),
    (lambda f: (f / "lamp.urdf").write_bytes(bytes(range(256)) * 3), "not a valid URDF"),
    (lambda f: (f / "lamp.urdf").unlink(), "does not exist"),
    (lambda f: ((f / "lamp.urdf").unlink(), (f / "lamp.urdf").mkdir()), "is not a regular file"),  # a folder
    (lambda f: _first_limits(f, lambda lo, hi: f'lower="{lo}" upper="{lo}"'), "reversed or empty"),
    (lambda f: _first_limits(f, lambda lo, hi: f'lower="{lo}" upper="nan"'), "finite"),
])
def test_more_broken_urdfs_are_refused_in_one_line(tmp_path, damage, message):
    folder = copy_lamp(tmp_path)
    damage(folder)
    with pytest.raises(CharacterError) as info:
        load_character(folder)
    assert message in str(info.value) and "\n" not in str(info.value)


@pytest.mark.parametrize("what", ["fifo", "device", "alias_bomb", "huge"])
def test_a_hostile_sidecar_or_urdf_is_refused_in_one_line(tmp_path, what):
    import os
    import shutil

    from luxogp.character import load_character

    folder = tmp_path / "bot"
    shutil.copytree(Path(__file__).resolve().parent.parent / "characters" / "lamp", folder)
    sidecar = folder / "character.yaml"
    if what == "fifo":
        (folder / "lamp.urdf").unlink()
        os.mkfifo(folder / "lamp.urdf")  # would block a plain read for ever
    elif what == "device":
        sidecar.unlink()
        os.symlink("/dev/zero", sidecar)  # st_size 0, endless
    elif what == "alias_bomb":
        bomb = ['a: &a ["x","x","x","x","x","x","x","x","x"]']
        bomb += [f'{c}: &{c} [*{p},*{p},*{p},*{p},*{p},*{p},*{p},*{p},*{p}]' for p, c in zip("abcdefgh", "bcdefghi")]
        sidecar.write_text(sidecar.read_text() + "\n".join(f"x_{line}" for line in bomb) + "\n")
    else:
        sidecar.write_text(sidecar.read_text() + "# " + "x" * (2 << 20) + "\n")
    with pytest.raises(CharacterError) as err:
        load_character(folder)
    assert str(folder) in str(err.value) and "\n" not in str(err.value), str(err.value)


def test_the_shipped_characters_are_found_from_any_working_directory(tmp_path, monkeypatch):
    from luxogp.character import available_characters, resolve_character

    monkeypatch.chdir(tmp_path)  # no ./characters here: the bundled or the repository's ones
    assert resolve_character("lamp").name == "character.yaml"
    assert {"lamp", "hopper", "stool", "inchworm", "swivel_lamp"} <= set(available_characters())


def test_a_joint_the_sidecar_does_not_actuate_swings_freely_on_every_backend(tmp_path, capsys):
    # pybullet gives every joint a velocity motor that holds it like a brake, MuJoCo none: a joint left out of
    # actuated_joints must be passive on both, or one character moves two ways
    from luxogp.api import load_controller
    from luxogp.cli import main
    from luxogp.export import record_motions

    folder = copy_lamp(tmp_path)
    sidecar = folder / "character.yaml"
    text = sidecar.read_text()
    assert "actuated_joints: [j0, j1, j2]" in text
    sidecar.write_text(text.replace("actuated_joints: [j0, j1, j2]", "actuated_joints: [j0, j1]")
                       .replace(", j2: 100.0", "").replace(",j2: 100.0", ""))
    character = load_character(folder)
    assert character.actuated == ("j0", "j1") and character.passive == ("j2",)
    controller = tmp_path / "swing.sexp"
    controller.write_text(f"""(luxogp-controller (format 1) (character "{folder}")
  (terminals t a0 a1 s0 px py pz vx vy vz goal_met goal_dist)
  (task (name "hop") (duration 2.0))
  (joint j0 (* 20 (sin (* 8 t))))
  (joint j1 0))
""")
    swings = {}
    for backend in ("pybullet", "mujoco"):
        (motion,) = record_motions(load_controller(controller, backend=backend), [0.2], 24.0)
        w = np.abs(motion.local_quat[:, motion.links.index("head"), 3]).clip(0, 1)
        angle = np.degrees(2 * np.arccos(w))
        swings[backend] = float(angle.max() - angle.min())
    assert min(swings.values()) > 30.0, swings  # a brake would hold it within a degree
    config = tmp_path / "run.yaml"
    config.write_text(f"character: {folder}\ntask: {{name: hop}}\n")
    assert main(["check", str(config)]) == 0
    assert "not actuated, so swinging freely: j2" in capsys.readouterr().err


def test_a_link_without_inertial_is_a_massless_frame_on_a_fixed_joint_and_refused_where_it_moves(tmp_path):
    # pybullet gives a link without <inertial> 1 kg (a robot's camera and IMU frames: 4 kg on a Unitree G1),
    # MuJoCo none: on a fixed joint it is a frame of no mass on both; where a joint moves it, it is refused
    from luxogp.config import SimConfig
    from luxogp.sim.backend import make_world

    frame = ('<link name="lens"/>\n  <joint name="lens_mount" type="fixed">\n    <parent link="head"/>'
             '<child link="lens"/><origin xyz="0.1 0 0"/>\n  </joint>\n</robot>')
    folder = broken(tmp_path, "</robot>", frame)
    lamp = load_character(folder)
    assert lamp.links["lens"].mass == 0 and lamp.total_mass == pytest.approx(load_character(LAMP).total_mass)
    world = make_world(lamp, SimConfig(backend="pybullet"))
    try:
        import pybullet as pb

        masses = [pb.getDynamicsInfo(world.body, i, physicsClientId=world.cid)[0]
                  for i in range(-1, pb.getNumJoints(world.body, physicsClientId=world.cid))]
    finally:
        world.close()
    assert sum(masses) == pytest.approx(lamp.total_mass)
    moving = broken(tmp_path / "m", '<mass value="0.19792"/>', "")
    text = (moving / "lamp.urdf").read_text()
    start = text.index('<link name="head">')
    inertial = text[text.index("<inertial>", start):text.index("</inertial>", start) + len("</inertial>")]
    (moving / "lamp.urdf").write_text(text.replace(inertial, "", 1))
    with pytest.raises(CharacterError, match="link 'head' has no <inertial> but moves \\(revolute joint 'j2'\\)"):
        load_character(moving)
