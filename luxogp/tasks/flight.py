"""Hop in hops: GP-97's hop, with two style terms that ask for flight and punish chatter.

Every controller evolved on ``hop`` so far reaches the X by buzzing or sliding: nothing in
its fitness asks for flight (``docs/results.md``, *The gait of the published controllers*).
``hop_flight`` adds to hop's terms, over the approach (until the base first comes within the
hit tolerance of the goal):

* ``chatter``: take-offs a second over ``task.params.max_take_offs`` (1 at that rate or more);
* ``shuffle``: 1 minus the share of the forward travel made in flights of at least
  ``task.params.min_flight`` seconds (1 for a lamp that slides all the way, or stays put).

What evolution sees is cheap, read from the step's own state: the base is *off the floor*
when the floor pushes on it no more, no fall link touches it and the base is more than
``task.params.lift`` above its height at the start.  That fits a character that stands on
its base (the lamp, the hopper); the gait figures (:mod:`luxogp.analysis.gait`), measured on
the character's lowest point, judge the result.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from pydantic import BaseModel, ConfigDict

from luxogp.fitness import Layout
from luxogp.schema import Quantity
from luxogp.tasks.hop import LAYOUT as HOP_LAYOUT
from luxogp.tasks.hop import HopEpisode, HopTask

LAYOUT = Layout(
    columns=(*HOP_LAYOUT.columns, "chatter", "shuffle"),
    terms={**HOP_LAYOUT.terms, "chatter": 0.5, "shuffle": 0.5},
    lexicase=(*HOP_LAYOUT.lexicase, "shuffle"),
)


class FlightParams(BaseModel):
    """``task.params`` of hop_flight."""

    model_config = ConfigDict(extra="forbid")
    min_flight: Quantity(0.005, 5.0, "s") = 0.10  # a flight this long is a hop
    max_take_offs: Quantity(0.1, 240.0, "a second") = 10.0  # chatter is 1 at this rate
    lift: Quantity(0.0001, 0.5, "m") = 0.001  # above its start the base must rise to be off the floor


class FlightHopTask(HopTask):
    """Hop to the X, and get there in hops."""

    name = "hop_flight"
    layout = LAYOUT
    Params = FlightParams
    TERMS_HELP = {
        **HopTask.TERMS_HELP,
        "chatter": "take-offs a second before arrival over task.params.max_take_offs (1 at that rate or more)",
        "shuffle": "1 - the share of the travel before arrival made in flights of at least task.params.min_flight",
    }

    def _step_code(self):
        base = super()._step_code()
        p = self.task.params  # checked and completed by TaskConfig against FlightParams
        step = (
            "if not started:",  # where the approach starts, and which way is forward
            "    started = True",
            "    sx, sy, z0 = x, y, z",
            "    hx, hy = gx - x, gy - y",
            "    hn = sqrt(hx * hx + hy * hy) or 1.0",
            "    hx, hy = hx / hn, hy / hn",
            "along = (x - sx) * hx + (y - sy) * hy",
            "air = force <= 0.0 and not fall and z - z0 > lift",
            "if not arrived:",
            "    if air and not was_air:",
            "        take_offs += 1",
            "        fl_t, fl_a = t, along",
            "    landed = was_air and not air",
            "    if t_goal is not None:",  # arriving now: a flight still in the air counts up to here
            "        arrived = True",
            "        landed = was_air",
            "    if landed and t - fl_t >= min_flight:",
            "        in_hops += along - fl_a",
            "    travel, approach = along, t",
            "was_air = air",
        )
        return dataclasses.replace(
            base,
            consts={**base.consts, "lift": p["lift"], "min_flight": p["min_flight"]},
            init=(*base.init, "sx = sy = z0 = hx = hy = hn = along = fl_t = fl_a = travel = approach = in_hops = 0.0",
                  "take_offs = 0", "started = arrived = was_air = air = landed = False"),
            step=(*base.step, *step),
            outputs=(*base.outputs, "take_offs", "in_hops", "travel", "approach"),
        )

    def episode(self, goal: float) -> FlightEpisode:
        return FlightEpisode(self, goal)


class FlightEpisode(HopEpisode):
    """A hop case that also counts its take-offs and the travel it made in hops."""

    def __init__(self, task: FlightHopTask, goal: float) -> None:
        super().__init__(task, goal)
        self.take_offs, self.in_hops, self.travel, self.approach = 0, 0.0, 0.0, 0.0

    def finish_case(self, failed: bool, outputs: tuple) -> None:
        super().finish_case(failed, outputs[:-4])
        self.take_offs, self.in_hops, self.travel, self.approach = outputs[-4:]

    def result(self, character) -> np.ndarray:
        row = super().result(character)
        if row[HOP_LAYOUT.index["failed"]]:
            return np.concatenate([row, [1.0, 1.0]])
        rate = self.take_offs / max(self.approach, 1e-9)
        chatter = min(1.0, rate / self.task.task.params["max_take_offs"])
        shuffle = 1.0 - (min(1.0, max(0.0, self.in_hops / self.travel)) if self.travel > 1e-3 else 0.0)
        return np.concatenate([row, [chatter, shuffle]])
