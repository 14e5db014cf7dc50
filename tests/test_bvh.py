"""BVH export: a hierarchy of the links that plays back, by forward kinematics, the motion it was written from."""

from __future__ import annotations

import math

import numpy as np
import pytest
from export_helpers import axis_rotation, forward_kinematics, parse_bvh
from helpers import ROOT

from luxogp.api import load_controller
from luxogp.errors import LuxoError
from luxogp.export.bvh import bvh_text, euler_zxy
from luxogp.export.formats import export
from luxogp.export.motion import record_motions
from luxogp.export.transforms import quat_from_rpy, quat_to_matrix, y_up_to_z_up_points

RESULTS = ROOT / "docs" / "results"
#: a published controller per shipped character (the swivel lamp's turns about its base: three axes in use)
CONTROLLERS = ["hop_aimed_seed3", "hopper_quick", "stool_quick", "inchworm_quick", "swivel_lamp_quick", "plane_seed1"]


@pytest.fixture(scope="module")
def motions():
    out = {}
    for name in CONTROLLERS:
        ctx = load_controller(RESULTS / f"{name}.sexp")
        goal = (0.3, 30.0) if len(ctx.layout.params) == 2 else 0.3
        out[name] = record_motions(ctx, [goal])[0]
    return out


@pytest.mark.parametrize("name", CONTROLLERS)
def test_the_skeleton_plays_back_every_links_world_path(motions, name):
    motion = motions[name]
    joints, values, frame_time = parse_bvh(bvh_text(motion))
    assert [j["name"] for j in joints] == list(motion.links) and frame_time == pytest.approx(1.0 / motion.fps)
    assert len(values) == motion.n_frames and [j["parent"] for j in joints] == list(motion.parents)
    got = y_up_to_z_up_points(forward_kinematics(joints, values))
    assert np.abs(got - motion.world_pos).max() < 2e-5  # m: six decimals in the file, over a 0.5 m chain
    assert all(len(j["channels"]) == (6 if j["parent"] < 0 else 3) for j in joints)  # no prismatic joint shipped
    leaves = [j for k, j in enumerate(joints) if k not in {x["parent"] for x in joints}]
    assert leaves and all(j["end"] is not None and np.linalg.norm(j["end"]) > 1e-3 for j in leaves)


def test_the_rest_pose_stands_up_y_up(motions):
    joints, _, _ = parse_bvh(bvh_text(motions["hop_aimed_seed3"]))
    arm = next(j for j in joints if j["name"] == "upper_arm")
    assert arm["offset"][1] > 0.1 and abs(arm["offset"][2]) < 1e-9  # the lamp's 20 cm arm points up (+Y)


def test_euler_angles_rebuild_the_rotation():
    rng = np.random.default_rng(4)
    quats = np.array([quat_from_rpy(rng.uniform(-math.pi, math.pi, 3)) for _ in range(200)])
    z, x, y = np.moveaxis(np.degrees(euler_zxy(quats)), -1, 0)
    rebuilt = axis_rotation("Z", z) @ axis_rotation("X", x) @ axis_rotation("Y", y)
    assert np.abs(rebuilt - quat_to_matrix(quats)).max() < 1e-9


def test_an_export_of_several_clips_writes_a_file_per_clip(tmp_path):
    ctx = load_controller(RESULTS / "hop_aimed_seed3.sexp")
    written = export(record_motions(ctx, [0.2, 0.4]), tmp_path / "lamp.bvh")
    assert [p.name for p in written] == ["lamp_hop_flight_0.200m.bvh", "lamp_hop_flight_0.400m.bvh"]
    assert all(p.read_text().startswith("HIERARCHY\nROOT base\n") for p in written)
    with pytest.raises(LuxoError, match="holds one clip"):
        from luxogp.export.formats import export_bytes

        export_bytes(record_motions(ctx, [0.2, 0.4]), ".bvh")
