"""Style terms apart from tasks: a term set (luxogp.tasks.TermSet) added to any task with task.terms."""

from __future__ import annotations

import numpy as np
import pytest
from helpers import tiny_config

import luxogp
from luxogp.api import load_controller, replay
from luxogp.character import load_character, resolve_character
from luxogp.config import FitnessConfig, SimConfig, TaskConfig
from luxogp.errors import ConfigError
from luxogp.search.parallel import CaseRunner, EvalSpec

# a controller that hops (the hand-made clock of tools/clock_hop.py), so that chatter and shuffle move
CLOCK = ["(ifltz (sin (+ 0.0 (* 6.085 t))) -2.295 38.398)", "(ifltz (sin (+ 0.54 (* 6.085 t))) -34.402 -34.402)",
         "(ifltz (sin (+ 0.337 (* 6.085 t))) -48.107 65.655)"]


def rows(task: TaskConfig, goals, backend: str = "mujoco") -> tuple[np.ndarray, tuple[str, ...]]:
    from luxogp.gp.io import parse_tree
    from luxogp.gp.sexpr import parse

    spec = EvalSpec(str(resolve_character("lamp")), SimConfig(backend=backend), task, FitnessConfig(), tuple(goals))
    runner = CaseRunner(spec)
    try:
        trees = [tuple(parse_tree(parse(t)[0], set(runner.task.terminals))) for t in CLOCK]
        return runner.run(trees, goals), runner.task.layout.columns
    finally:
        runner.close()


@pytest.mark.parametrize("backend", ["pybullet", "mujoco"])
def test_hop_with_the_flight_terms_added_is_hop_flight_bit_for_bit(backend):
    goals = (0.2, 0.45)
    built_in, columns = rows(TaskConfig(name="hop_flight", duration=2.0), goals, backend)
    added, added_columns = rows(TaskConfig(name="hop", duration=2.0, terms=["chatter", "shuffle"]), goals, backend)
    assert added_columns == columns
    assert added.tobytes() == built_in.tobytes()
    assert (built_in[:, columns.index("shuffle")] < 1).all()  # it hops: the terms are not at their failure value


def test_a_directed_task_takes_the_flight_terms_after_its_own_columns():
    task = TaskConfig(name="limbo", duration=2.0, terms=["chatter", "shuffle"], term_params={"min_flight": 0.05})
    assert task.term_params == {"min_flight": 0.05, "max_take_offs": 10.0, "lift": 0.001, "air": "base",
                                "min_air": 0.01}  # completed
    got, columns = rows(task, ((0.4, 0.25),))
    assert columns[-4:] == ("pole_distance", "pole", "chatter", "shuffle")
    plain, plain_columns = rows(TaskConfig(name="limbo", duration=2.0), ((0.4, 0.25),))
    assert got[:, : len(plain_columns)].tobytes() == plain.tobytes()  # its own columns unchanged
    assert np.isfinite(got[:, -2:]).all() and (got[:, -2:] >= 0).all()
    layout = luxogp.registry.tasks.get("limbo").layout_for(task)
    assert {"chatter", "shuffle", "pole"} <= set(layout.terms) and "shuffle" in layout.lexicase


@pytest.mark.parametrize(("settings", "message"), [
    ({"task.terms": ["chatr"]}, r"task.terms: 'chatr' is not a term that can be added to a task .*did you mean "
                                r"'chatter'"),
    ({"task.terms": ["pole"]}, r"'pole' is not a term that can be added"),
    ({"task.terms": ["chatter"]}, r"task.terms: shuffle come\(s\) with chatter: list them too"),
    ({"task.terms": ["chatter", "shuffle"], "task.term_params": {"min_flite": 0.1}},
     r"task.term_params.min_flite: unknown key .*did you mean 'min_flight'"),
    ({"task.terms": ["chatter", "shuffle"], "task.term_params": {"lift": -1}}, r"task.term_params.lift: "),
    ({"task.name": "hop_flight", "task.terms": ["chatter", "shuffle"]}, r"has the column\(s\) chatter, shuffle"),
])
def test_a_wrong_added_term_is_one_line(settings, message):
    with pytest.raises(ConfigError, match=message) as err:
        tiny_config(**settings)
    assert "\n" not in str(err.value)


def test_a_plain_python_task_cannot_take_added_terms(test_plugin):
    with pytest.raises(ConfigError, match=r"task.terms: task 'reach' cannot take added terms"):
        tiny_config(**{"task.name": "reach", "task.terms": ["chatter", "shuffle"]})


def test_a_plugins_term_runs_on_a_built_in_task(test_plugin):
    got, columns = rows(TaskConfig(name="goal_in_plane", duration=1.0, terms=["lift"]), ((0.3, 20.0),))
    assert columns[-1] == "lift" and 0.0 <= got[0, -1] <= 1.0


def test_a_run_with_added_terms_writes_them_in_its_controller_and_replays_its_cases(tmp_path):
    cfg = tiny_config(**{"task.terms": ["chatter", "shuffle"], "task.term_params": {"max_take_offs": 4.0},
                         "fitness.weights": {"shuffle": 1.0}})
    luxogp.run(cfg, out=tmp_path / "run")
    text = (tmp_path / "run" / "best_controller.sexp").read_text()
    assert '(terms "chatter" "shuffle")' in text and "(max_take_offs 4.0)" in text
    ctx = load_controller(tmp_path / "run" / "best_controller.sexp")
    assert ctx.layout.columns[-2:] == ("chatter", "shuffle")
    recorded = __import__("pandas").read_csv(tmp_path / "run" / "best_cases.csv")
    again = replay(ctx, recorded["goal"].tolist())
    for column in ("final_distance", "chatter", "shuffle", "fitness"):
        assert again[column].tolist() == recorded[column].tolist()
    assert load_character("lamp").n_joints == 3


@pytest.mark.parametrize("backend", ["pybullet", "mujoco"])
def test_the_motion_figures_weigh_nothing_and_say_what_the_clip_shows(backend):
    goals = (0.2, 0.35)
    plain, plain_columns = rows(TaskConfig(name="hop", duration=2.0), goals, backend)
    figured, columns = rows(TaskConfig(name="hop", duration=2.0, terms=["apex", "landings", "airtime"]), goals,
                            backend)
    assert columns == (*plain_columns, "apex", "landings", "airtime")
    assert figured[:, : len(plain_columns)].tobytes() == plain.tobytes()  # the task's own columns, bit for bit
    apex, landings, airtime = (figured[:, columns.index(c)] for c in ("apex", "landings", "airtime"))
    assert (apex > 0.02).all() and (landings >= 2).all() and (airtime > 0.1).all()  # the clock hops
    assert (airtime < landings * 1.0).all()  # no flight of a hop lasts a second
