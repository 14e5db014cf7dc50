"""The controllers published under docs/results replay their recorded cases bit for bit.

They were evolved by earlier versions of luxogp: this guards the simulation,
the controller compiler and the task against any change of semantics.
"""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from luxogp import api
from luxogp.tasks.fitness import table_cases

RESULTS = Path(__file__).resolve().parent.parent / "docs" / "results"
PUBLISHED = sorted(p.stem for p in RESULTS.glob("*.sexp"))


@pytest.mark.parametrize("name", PUBLISHED)
def test_published_controller_replays_exactly(name):
    recorded = pd.read_csv(RESULTS / f"{name}_cases.csv")
    ctx = api.load_controller(RESULTS / f"{name}.sexp")
    replayed = api.replay(ctx, table_cases(recorded, ctx.layout))  # cases of several parameters: all of them
    for column in ("final_distance", "time_to_goal", "still", "neutral", "fitness", *ctx.layout.terms):
        np.testing.assert_array_equal(replayed[column].to_numpy(float), recorded[column].to_numpy(float), column)
    assert replayed["hit"].tolist() == recorded["hit"].tolist()


def test_there_are_published_controllers():
    assert len(PUBLISHED) >= 2
