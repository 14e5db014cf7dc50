"""Motion figures of a case, as columns of its row: how high, how many hops, how long in the air.

Not style terms (no weight, nothing in the fitness): what the animator's rounds (``interactive:``) describe a
candidate's motion by, and what a table of cases shows.  Any task that hosts added terms takes them with
``task.terms: [apex, landings, airtime]``.  Over the whole case, rest window included:

* ``apex``: the base's greatest height above its start, m;
* ``landings``: the flights of ``min_hop`` s or more (no link on the floor), landed before the case ended;
* ``airtime``: the time in those flights, s.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from pydantic import BaseModel, ConfigDict

from luxogp.core.schema import Quantity
from luxogp.sim.program import StepCode
from luxogp.tasks.base import Episode, Task, TermSet

COLUMNS = ("apex", "landings", "airtime")
TERMS_HELP = {
    "apex": "a figure, not a style term: the base's greatest height above its start over the case (m)",
    "landings": "a figure, not a style term: flights of min_hop s or more, no link on the floor, landed",
    "airtime": "a figure, not a style term: the time in those flights (s)",
}


class MotionParams(BaseModel):
    """The figures' parameter (``task.term_params``)."""

    model_config = ConfigDict(extra="forbid")
    min_hop: Quantity(0.005, 5.0, "s") = 0.05  # s off the floor that make a hop (shorter is contact flicker)


class MotionFigures(TermSet):
    """apex, landings and airtime: columns of every row, weighing nothing."""

    columns = COLUMNS
    terms: Mapping[str, float] = {}
    Params = MotionParams
    TERMS_HELP = TERMS_HELP
    needs = ("z", "grounded", "t")

    def __init__(self, task: Task, params: Mapping[str, Any]) -> None:
        own = {k: v for k, v in params.items() if k in MotionParams.model_fields}
        super().__init__(task, MotionParams.model_validate(own).model_dump())
        self._code = StepCode(
            args=(), consts={"mf_min_hop": self.params["min_hop"]},
            init=("mf_z0 = mf_apex = mf_off = mf_airtime = 0.0", "mf_hops = 0", "mf_started = mf_up = False"),
            step=(
                "if not mf_started:",
                "    mf_started, mf_z0 = True, z",
                "if z - mf_z0 > mf_apex:",
                "    mf_apex = z - mf_z0",
                "if grounded:",
                "    if mf_up and t - mf_off >= mf_min_hop:",
                "        mf_hops += 1",
                "        mf_airtime += t - mf_off",
                "    mf_up = False",
                "elif not mf_up:",
                "    mf_up, mf_off = True, t",
            ),
            sensors={}, outputs=("mf_apex", "mf_hops", "mf_airtime"))

    def step_code(self) -> StepCode:
        return self._code

    def values(self, episode: Episode, outputs: tuple | None, failed: bool) -> list[float]:
        if failed or outputs is None:
            return [0.0, 0.0, 0.0]
        apex, hops, airtime = outputs
        return [float(apex), float(hops), float(airtime)]


__all__ = ["COLUMNS", "MotionFigures", "MotionParams"]
