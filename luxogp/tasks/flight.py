"""Hop in hops: GP-97's hop, with two style terms that ask for flight and punish chatter.

Every controller evolved on ``hop`` so far reaches the X by buzzing or sliding: nothing in
its fitness asks for flight (``docs/results.md``, *The gait of the published controllers*).
``hop_flight`` adds to hop's terms, over the approach (until the base first comes within the
hit tolerance of the goal):

* ``chatter``: take-offs a second over ``task.params.max_take_offs`` (1 at that rate or more);
* ``shuffle``: 1 minus the share of the forward travel made in flights of at least
  ``task.params.min_flight`` seconds (1 for a lamp that slides all the way, or stays put).

What evolution sees is read from the step's own state.  With ``task.params.air: base`` (the
default) the character is *off the floor* when the floor pushes on its base no more, no fall
link touches it and the base is more than ``task.params.lift`` above its height at the start.
That fits a character that stands on its base (the lamp, the hopper), and no other: a
character on legs whose body never touches the floor (Solo, the inchworm) is "in the air"
whenever it stands a millimetre taller than it started, so evolution makes it stand tall and
shuffle (seed 1 of Solo's recipe: 94 % of its travel in flights by this test, 43 % by the gait
figures).  ``air: floor`` asks the backend instead whether any link touches the floor
(``grounded``, one contact sensor on MuJoCo, the contact list pybullet reads anyway): off it for
``task.params.min_air`` (10 ms) or more is in the air, a shorter loss of contact is flicker.  The gait
figures (:mod:`luxogp.analysis.gait`), measured on the character's lowest point, judge the
result.

The two terms are a :class:`~luxogp.tasks.base.TermSet` (:class:`FlightTerms`), so any built-in
task can take them: ``task.terms: [chatter, shuffle]`` with ``task.term_params`` for the
parameters above (limbo, goal in the plane and key poses, in hops).  ``hop_flight`` is hop with
them built in, its parameters in ``task.params``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict

from luxogp.core.schema import Quantity
from luxogp.sim.program import StepCode
from luxogp.tasks.base import Episode, Task, TermSet
from luxogp.tasks.fitness import Layout
from luxogp.tasks.hop import LAYOUT as HOP_LAYOUT
from luxogp.tasks.hop import GoalParams, HopTask

TERMS = {"chatter": 0.5, "shuffle": 0.5}  # with their default weights
LAYOUT = Layout(
    columns=(*HOP_LAYOUT.columns, *TERMS),
    terms={**HOP_LAYOUT.terms, **TERMS},
    lexicase=(*HOP_LAYOUT.lexicase, "shuffle"),
)
TERMS_HELP = {
    "chatter": "take-offs a second before arrival over max_take_offs (1 at that rate or more)",
    "shuffle": "1 - the share of the travel before arrival made in flights of at least min_flight",
}


class FlightParams(BaseModel):
    """The flight terms' parameters: hop_flight's ``task.params``, or ``task.term_params`` where they are added."""

    model_config = ConfigDict(extra="forbid")
    min_flight: Quantity(0.005, 5.0, "s") = 0.10  # a flight this long is a hop
    max_take_offs: Quantity(0.1, 240.0, "a second") = 10.0  # chatter is 1 at this rate
    lift: Quantity(0.0001, 0.5, "m") = 0.001  # above its start the base must rise to be off the floor
    # what is in the air: "base" (off the floor and above its start by lift: a character that stands on its
    # base) or "floor" (no link of the character touches the floor: any character)
    air: Literal["base", "floor"] = "base"
    # s: with air "floor", a stretch off the floor shorter than this is contact flicker, not a take-off
    min_air: Quantity(0.0, 1.0, "s") = 0.01


class FlightTerms(TermSet):
    """chatter and shuffle, over the approach (until the base first comes within the hit tolerance)."""

    columns = tuple(TERMS)
    terms = TERMS
    lexicase = ("shuffle",)
    Params = FlightParams
    TERMS_HELP = TERMS_HELP
    needs = ("x", "y", "z", "force", "fall", "grounded", "t", "gx", "gy", "t_goal")

    def __init__(self, task: Task, params: Mapping[str, Any]) -> None:
        super().__init__(task, FlightParams.model_validate(dict(params)).model_dump())
        p = self.params
        floor = p["air"] == "floor"
        if floor:  # off the floor: no link touches it, for min_air s at least (shorter is contact flicker)
            air = ("if grounded:", "    fl_off_t = -1.0", "elif fl_off_t < 0.0:", "    fl_off_t, fl_off_a = t, along",
                   "air = fl_off_t >= 0.0 and t - fl_off_t >= min_air")
        else:
            air = ("air = force <= 0.0 and not fall and z - z0 > lift",)
        step = (
            "if not started:",  # where the approach starts, and which way is forward
            "    started = True",
            "    sx, sy, z0 = x, y, z",
            "    hx, hy = gx - x, gy - y",
            "    hn = sqrt(hx * hx + hy * hy) or 1.0",
            "    hx, hy = hx / hn, hy / hn",
            "along = (x - sx) * hx + (y - sy) * hy",
            *air,
            "if not arrived:",
            "    if air and not was_air:",
            "        take_offs += 1",
            "        fl_t, fl_a = fl_off_t, fl_off_a" if floor else "        fl_t, fl_a = t, along",
            "    landed = was_air and not air",
            "    if t_goal is not None:",  # arriving now: a flight still in the air counts up to here
            "        arrived = True",
            "        landed = was_air",
            "    if landed and t - fl_t >= min_flight:",
            "        in_hops += along - fl_a",
            "    travel, approach = along, t",
            "was_air = air",
        )
        self._code = StepCode(
            args=(), consts={"lift": p["lift"], "min_flight": p["min_flight"],
                             **({"min_air": p["min_air"]} if floor else {})},
            init=("sx = sy = z0 = hx = hy = hn = along = fl_t = fl_a = travel = approach = in_hops = 0.0",
                  *(("fl_off_t, fl_off_a = -1.0, 0.0",) if floor else ()),
                  "take_offs = 0", "started = arrived = was_air = air = landed = False"),
            step=step, sensors={}, outputs=("take_offs", "in_hops", "travel", "approach"))

    def step_code(self) -> StepCode:
        return self._code

    def values(self, episode: Episode, outputs: tuple | None, failed: bool) -> list[float]:
        if failed:
            return [1.0, 1.0]
        take_offs, in_hops, travel, approach = outputs
        rate = take_offs / max(approach, 1e-9)
        chatter = min(1.0, rate / self.params["max_take_offs"])
        shuffle = 1.0 - (min(1.0, max(0.0, in_hops / travel)) if travel > 1e-3 else 0.0)
        return [chatter, shuffle]


class FlightHopParams(FlightParams, GoalParams):
    """``task.params`` of hop_flight: hop's and the flight terms'."""


class FlightHopTask(HopTask):
    """Hop to the X, and get there in hops: hop with the flight terms built in."""

    name = "hop_flight"
    layout = LAYOUT
    Params = FlightHopParams
    TERMS_HELP = {
        **HopTask.TERMS_HELP,
        "chatter": "take-offs a second before arrival over task.params.max_take_offs (1 at that rate or more)",
        "shuffle": "1 - the share of the travel before arrival made in flights of at least task.params.min_flight",
    }

    def __init__(self, character, task, fitness) -> None:
        super().__init__(character, task, fitness)
        own = {k: v for k, v in task.params.items() if k in FlightParams.model_fields}
        self.term_sets = (FlightTerms(self, own), *self.term_sets)  # its own, before any added
