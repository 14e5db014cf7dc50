"""The attitude terminals (task.params.attitude): the base's pitch and roll, for a controller that balances."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

import luxogp
from luxogp.character import load_character
from luxogp.config import FitnessConfig, TaskConfig
from luxogp.errors import ConfigError
from luxogp.sim.backend import State
from luxogp.tasks import make_task

ROOT = Path(__file__).resolve().parent.parent


def sensors(quaternion, name: str = "hop", **params) -> dict[str, float]:
    """The terminals' values for one state of the lamp with the base at ``quaternion`` (x, y, z, w)."""
    ch = load_character("lamp")
    task = make_task(ch, TaskConfig(name=name, duration=1.0, params={"attitude": True, **params}),
                     FitnessConfig())
    episode = task.episode(task.case(0.3) if name == "hop" else task.case((0.3, 0.0)))
    episode.observe(State(tuple(ch.neutral), (0.0,) * 3, (0.0, 0.0, 0.05), (0.0, 0.0, 0.0), 1.0, 5.0, False,
                          base_orientation=quaternion), 0.0)
    return dict(zip(task.terminals, episode.sensors, strict=True))


def about(axis, degrees):
    h = math.radians(degrees) / 2
    return (*(math.sin(h) * a for a in axis), math.cos(h))


def test_pitch_is_leaning_forward_and_roll_leaning_left_in_degrees():
    upright = sensors((0.0, 0.0, 0.0, 1.0))
    assert upright["pitch"] == 0.0 and upright["roll"] == 0.0
    forward = sensors(about((0, 1, 0), 10.0))  # turned about the lateral axis: the up axis leans ahead (+x)
    assert forward["pitch"] == pytest.approx(10.0) and forward["roll"] == pytest.approx(0.0, abs=1e-9)
    right = sensors(about((1, 0, 0), 10.0))  # turned about the forward axis: the up axis leans right (-y)
    assert right["roll"] == pytest.approx(-10.0) and right["pitch"] == pytest.approx(0.0, abs=1e-9)
    turned = sensors(about((0, 0, 1), 90.0))  # a turn in place is no tilt
    assert turned["pitch"] == pytest.approx(0.0, abs=1e-9) and turned["roll"] == pytest.approx(0.0, abs=1e-9)


def test_they_are_terminals_only_when_asked_for_and_in_the_tasks_built_on_hop():
    lamp = load_character("lamp")
    plain = make_task(lamp, TaskConfig(name="hop", duration=1.0), FitnessConfig())
    assert "pitch" not in plain.terminals
    plane = make_task(lamp, TaskConfig(name="goal_in_plane", duration=1.0, params={"attitude": True}),
                      FitnessConfig())
    assert plane.terminals[-3:] == ("pitch", "roll", "goal_bearing")
    assert sensors(about((0, 1, 0), -20.0), name="goal_in_plane")["pitch"] == pytest.approx(-20.0)


@pytest.mark.parametrize("backend", ["pybullet", "mujoco"])
def test_a_controller_that_leans_on_them_moves_otherwise(backend):
    # The lamp's clock hop with its first joint also bending by half the base's pitch: read in the case
    # program on either backend, it changes the motion; times 0 it changes nothing.
    import dataclasses

    from luxogp.api import load_controller, replay
    from luxogp.gp.controller import Controller
    from luxogp.gp.io import parse_tree, tree_line
    from luxogp.gp.sexpr import parse

    base = load_controller(ROOT / "docs" / "results" / "clock_hop_lamp.sexp", backend=backend)
    task = TaskConfig.model_validate({**base.task.model_dump(), "params": {**base.task.params, "attitude": True}})
    terminals = (*base.controller.terminals, "pitch", "roll")
    lines = [tree_line(t) for t in base.controller.trees]

    def run(first: str):
        trees = tuple(tuple(parse_tree(parse(t)[0], set(terminals))) for t in (first, *lines[1:]))
        meta = {**base.controller.meta, "task": task.model_dump()}
        ctl = Controller(base.controller.joints, terminals, trees, meta)
        return replay(dataclasses.replace(base, controller=ctl, task=task), [0.3])

    same, leaning = run(f"(+ {lines[0]} (* 0.0 pitch))"), run(f"(+ {lines[0]} (* 0.5 pitch))")
    alone = replay(base, [0.3])
    assert same["final_distance"].tolist() == alone["final_distance"].tolist()
    assert leaning["final_distance"].tolist() != alone["final_distance"].tolist()
    assert not leaning["failed"].any()


def test_it_is_a_yes_or_no():
    with pytest.raises(ConfigError, match="attitude"):
        luxogp.load_config(ROOT / "configs" / "lamp_hop_quick.yaml", overrides=["task.params.attitude=tilted"])
