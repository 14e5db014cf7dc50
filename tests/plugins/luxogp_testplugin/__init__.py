"""A plugin package as a third party writes one, found through the ``luxogp.plugins`` entry point.

The tests put ``tests/plugins`` on the path; ``luxogp_testplugin-0.1.dist-info`` there is
what ``pip install`` of a package with this in its ``pyproject.toml`` would leave::

    [project.entry-points."luxogp.plugins"]
    testplugin = "luxogp_testplugin:register"
"""

from __future__ import annotations

from pathlib import Path

from luxogp.tasks.hop import HopTask

HERE = Path(__file__).resolve().parent
CALLS = {"register": 0}


class StickHop(HopTask):
    """The hop task under another name (a plugin task may subclass a built-in one)."""

    name = "stick_hop"


def pick_random(population, k, run):
    """A selection method that draws parents uniformly from the run's own stream."""
    return [population[run.rng.randrange(len(population))] for _ in range(k)]


def half(generation, generations):
    """A phase function: style at half weight throughout."""
    return 0.5


def register():
    from luxogp import registry

    CALLS["register"] += 1
    registry.characters.register("stick", HERE / "stick", "a test character: a box with one actuated arm")
    registry.tasks.register("stick_hop", "luxogp_testplugin:StickHop", "hop, registered by a plugin")
    registry.selections.register("uniform", "luxogp_testplugin:pick_random", "parents drawn uniformly at random")
    registry.phases.register("half", "luxogp_testplugin:half", "phi = 0.5 throughout")
