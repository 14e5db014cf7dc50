"""Every engine gives the serial path's results bit for bit, also after losing a worker."""

import os
import signal
import threading
import time

import pandas as pd
import pytest
from helpers import tiny_config

import luxogp
from luxogp.gp import controller_text
from luxogp.search.parallel import DaskEvaluator, split

pytest.importorskip("distributed")


def same(a, b):
    cols = [c for c in a.log.columns if c != "wall_s"]
    pd.testing.assert_frame_equal(a.log[cols], b.log[cols])
    assert controller_text(a.controller) == controller_text(b.controller)


def test_split_keeps_order_and_sizes():
    items = list(range(10))
    chunks = split(items, 4)
    assert [x for c in chunks for x in c] == items
    assert len(chunks) == 4 and max(map(len, chunks)) - min(map(len, chunks)) <= 2
    assert split([], 3) == []
    assert split(items, 100) == [[i] for i in items]


@pytest.fixture(scope="module")
def pool_run(tmp_path_factory):
    return luxogp.run(tiny_config(workers=2), write=False)


def test_dask_local_cluster_equals_local_pool(pool_run):
    same(pool_run, luxogp.run(tiny_config(workers=2, **{"parallel.engine": "dask"}), write=False))


def test_dask_on_mujoco_equals_the_serial_path():
    settings = {"sim.backend": "mujoco"}
    same(luxogp.run(tiny_config(workers=1, **settings), write=False),
         luxogp.run(tiny_config(workers=2, **{"parallel.engine": "dask", **settings}), write=False))


def test_dask_survives_a_worker_killed_mid_generation(pool_run, monkeypatch):
    original = DaskEvaluator.evaluate
    calls = {"n": 0, "killed": 0}

    def evaluate(self, batch, goals=None):
        calls["n"] += 1
        if calls["n"] == 2:  # generation 1: kill a worker while its tasks run
            pids = self.client.run(os.getpid)

            def kill():
                deadline = time.time() + 5
                while time.time() < deadline:
                    processing = self.client.processing()
                    busy = [w for w, tasks in processing.items() if tasks]
                    if busy:
                        os.kill(pids[busy[0]], signal.SIGKILL)
                        calls["killed"] += 1
                        return
                    time.sleep(0.01)

            threading.Thread(target=kill, daemon=True).start()
        return original(self, batch, goals)

    monkeypatch.setattr(DaskEvaluator, "evaluate", evaluate)
    result = luxogp.run(tiny_config(workers=2, **{"parallel.engine": "dask", "gp.population": 16}), write=False)
    assert calls["killed"] == 1
    same(luxogp.run(tiny_config(workers=2, **{"gp.population": 16}), write=False), result)
