"""The fitness case as a record (luxogp.tasks.Case): named parameters, one boundary that builds it."""

from __future__ import annotations

import pickle
import subprocess
import sys

import pytest

from luxogp.character import load_character
from luxogp.config import CasesConfig, FitnessConfig, TaskConfig
from luxogp.errors import LuxoError
from luxogp.tasks import Case, case_schedule, held_out_cases, make_task


def test_a_case_reads_by_position_and_by_name():
    case = Case((0.4, 0.27), ("goal", "pole_height"))
    goal, height = case
    assert (goal, height) == (0.4, 0.27) and case[1] == case["pole_height"] == 0.27 and case.goal == 0.4
    assert len(case) == 2 and case.as_dict() == {"goal": 0.4, "pole_height": 0.27}
    assert case.text == "0.4@0.27" and case.json() == [0.4, 0.27] and Case((0.3,)).json() == 0.3
    with pytest.raises(KeyError, match="no 'bearing'"):
        case["bearing"]
    with pytest.raises(AttributeError):
        case.values = (1.0, 2.0)


def test_of_is_the_one_boundary_and_names_the_arity_it_wants():
    names = ("goal", "bearing")
    assert Case.of((0.3, 45), names) == Case((0.3, 45.0), names)
    assert Case.of(Case((0.3, 45.0), names), names) == Case((0.3, 45.0), names)
    assert Case.of(0.3) == Case((0.3,)) and Case.of([0.3]) == Case((0.3,))
    with pytest.raises(ValueError, match=r"2 parameters \(goal@bearing\); 1 given"):
        Case.of(0.3, names)
    with pytest.raises(ValueError, match="must be numbers"):
        Case.of("far")
    with pytest.raises(ValueError, match="goal@bearing where goal is wanted"):
        Case.of(Case((0.3, 45.0), names))


def test_cases_with_other_names_differ_and_sort_by_their_values():
    assert Case((0.3,), ("goal",)) != Case((0.3,), ("height",))
    assert Case((0.3,)) != 0.3  # a case is not its number: nothing compares a case with a float by accident
    assert sorted([Case((0.5,)), Case((0.1,)), Case((0.3,))]) == [Case((0.1,)), Case((0.3,)), Case((0.5,))]


def test_a_case_pickles_and_hashes_alike_in_every_process():
    case = Case((0.4, 0.27), ("goal", "pole_height"))
    assert pickle.loads(pickle.dumps(case)) == case
    code = ("from luxogp.tasks import Case; print(hash(Case((0.4, 0.27), ('goal', 'pole_height'))))")
    seen = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                           env={"PYTHONHASHSEED": str(seed)}).stdout for seed in (1, 2)}
    assert seen == {f"{hash(case)}\n"}  # not the names' string hash, which each process salts


def test_every_built_in_task_draws_its_schedule_as_cases_of_its_own_parameters():
    lamp = load_character("lamp")
    for name, params in [("hop", ("goal",)), ("limbo", ("goal", "pole_height")),
                         ("goal_in_plane", ("goal", "bearing"))]:
        task = make_task(lamp, TaskConfig(name=name), FitnessConfig())
        schedule = case_schedule(CasesConfig(count=4, validation=2, goal_range=(0.3, 0.5)), 1, task)
        assert all(isinstance(c, Case) and c.names == params for c in (*schedule.pool, *schedule.validation)), name
        assert task.episode(schedule.pool[0]).case == schedule.pool[0]


def test_held_out_cases_come_back_as_cases_or_as_one_line():
    lamp = load_character("lamp")
    limbo = make_task(lamp, TaskConfig(name="limbo"), FitnessConfig())
    assert held_out_cases(limbo, [(0.45, 0.3)]) == [Case((0.45, 0.3), ("goal", "pole_height"))]
    with pytest.raises(LuxoError, match=r"^export.clips 0.45@nan: a case's parameters must be finite"):
        held_out_cases(limbo, [(0.45, float("nan"))], "export.clips")
    with pytest.raises(LuxoError, match=r"takes cases of 2 parameters \(goal@pole_height\); --goals gave 3"):
        held_out_cases(limbo, [(0.45, 0.3, 1.0)])
