"""Previews: a GIF and a filmstrip PNG rendered headless with TinyRenderer."""

from __future__ import annotations

import io

import numpy as np
import pytest
from export_helpers import controller_text
from PIL import Image

from luxogp.api import load_controller
from luxogp.export.formats import ExportOptions, export_bytes
from luxogp.export.motion import record_motions
from luxogp.export.preview import (
    CLIP_PAUSE,
    _delays,
    apex_frames,
    goal_heading,
    pose_frames,
    pose_interval,
    side_camera,
)
from luxogp.gp import controller_from_text

SMALL = ExportOptions(width=120, height=80)


@pytest.fixture(scope="module")
def motions():
    ctx = load_controller(controller_from_text(controller_text(0.5)), character="lamp")
    return record_motions(ctx, [0.2, 0.4], 24.0)


def test_gif_plays_every_clip_in_real_time(motions):
    gif = Image.open(io.BytesIO(export_bytes(motions, ".gif", SMALL)))
    assert gif.format == "GIF" and gif.size == (120, 80)
    assert gif.n_frames == sum(m.n_frames for m in motions)
    total = 0
    for k in range(gif.n_frames):
        gif.seek(k)
        total += gif.info["duration"]
    # each clip lasts its frames' time (the last frame shown for one frame period) plus a pause
    expected = sum(1000 * m.n_frames / m.fps + 1000 * CLIP_PAUSE for m in motions)
    assert total == pytest.approx(expected, abs=10)


def test_gif_shows_the_lamp(motions):
    gif = Image.open(io.BytesIO(export_bytes(motions[:1], ".gif", SMALL)))
    frame = np.asarray(gif.convert("RGB"), dtype=int)
    yellow = (frame[..., 0] > 180) & (frame[..., 1] > 130) & (frame[..., 2] < 110)  # the shade
    assert yellow.sum() > 10


def test_gif_delays_add_up_without_drift():
    assert sum(_delays(100, 25.0)) == 4000
    delays = _delays(73, 24.0)
    assert sum(delays) == round(100 * 73 / 24) * 10 and set(delays) <= {40, 50}


def test_filmstrip_is_a_png_with_one_strip_per_clip(motions):
    one = Image.open(io.BytesIO(export_bytes(motions[:1], ".png", SMALL)))
    two = Image.open(io.BytesIO(export_bytes(motions, ".png", SMALL)))
    assert one.format == two.format == "PNG"
    assert two.size[1] > 1.5 * one.size[1]


def test_filmstrip_poses_are_at_whole_frame_round_intervals(motions):
    m = motions[0]  # 0.5 s at 24 fps: 13 frames
    assert pose_interval(m) == 3  # 0.125 s
    assert {0, 3, 6, 9, 12} <= set(pose_frames(m))  # and each flight's apex (below)


def test_a_filmstrip_poses_each_hop_at_its_apex(motions):
    import dataclasses

    m = motions[0]  # 13 frames, the base held at its start height; then lifted in two flights, 3 cm and 6 cm,
    pos = m.world_pos.copy()  # and a 5 mm wobble that is none
    pos[:, 0, 2] = pos[0, 0, 2]
    flat = dataclasses.replace(m, world_pos=pos.copy())
    lift = np.zeros(m.n_frames)
    lift[2:5] = [0.02, 0.03, 0.015]
    lift[7:10] = [0.04, 0.06, 0.05]
    lift[11] = 0.005
    pos[:, 0, 2] += lift
    hopping = dataclasses.replace(m, world_pos=pos)
    assert apex_frames(hopping) == [3, 8]
    assert pose_frames(hopping) == [0, 3, 6, 8, 9, 12]
    assert apex_frames(hopping, limit=1) == [8]  # the highest, when there are more than the limit
    assert apex_frames(flat) == [] and pose_frames(flat) == [0, 3, 6, 9, 12]
    assert apex_frames(m) == [8, 12]  # the fixture's lamp leaves the floor 7 cm up, and is rising at its end


def test_a_filmstrip_looks_across_the_way_to_each_clips_goal(motions):
    import dataclasses
    import math

    ahead = motions[0]
    assert goal_heading(ahead).tolist() == [1.0, 0.0, 0.0]  # straight ahead: the start heading itself
    b = math.radians(-60)
    turned = dataclasses.replace(ahead, goal_point=(0.4 * math.cos(b), 0.4 * math.sin(b), 0.0))
    np.testing.assert_allclose(goal_heading(turned), [math.cos(b), math.sin(b), 0.0])
    views, _, _, extent = side_camera([ahead, turned], 200)
    assert len(views) == 2 and views[0] != views[1]  # each clip its own camera, on one shared extent
    assert extent[1] >= 0.4  # the turned goal, 0.4 m along its own way, is in view
    png = Image.open(io.BytesIO(export_bytes([ahead, turned], ".png", SMALL)))
    assert png.format == "PNG"


def test_cli_writes_previews_at_the_asked_size(tmp_path):
    from luxogp.cli import main

    controller = tmp_path / "hop.sexp"
    controller.write_text(controller_text(0.25))
    gif, png = tmp_path / "hop.gif", tmp_path / "hop.png"
    assert main(["export", str(controller), "--goal", "0.2", "-o", str(gif), "-o", str(png),
                 "--preview-size", "96x64"]) == 0
    assert Image.open(gif).size == (96, 64)
    assert Image.open(png).format == "PNG"


def test_a_gif_rendered_on_two_processes_is_the_same_bytes(motions, monkeypatch):
    import luxogp.export.preview as preview

    monkeypatch.setattr(preview, "PARALLEL_FRAMES", 8)  # small frames: make the pool worth starting
    serial = export_bytes(motions, ".gif", SMALL)
    parallel = export_bytes(motions, ".gif", ExportOptions(width=120, height=80, workers=2))
    assert parallel == serial


def test_a_frame_a_rendering_process_could_not_render_is_rendered_here(motions, monkeypatch):
    import luxogp.export.preview as preview

    monkeypatch.setattr(preview, "PARALLEL_FRAMES", 8)
    monkeypatch.setattr(preview, "_render_frame", _broken_render)
    assert export_bytes(motions, ".gif", ExportOptions(width=120, height=80, workers=2)) == \
        export_bytes(motions, ".gif", SMALL)


def _broken_render(item):
    raise RuntimeError("a renderer that fails")
