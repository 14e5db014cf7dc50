"""A run, step by step: the problem it poses (:mod:`.problem`), and the record it keeps in its folder
(:mod:`.record`: the resolved config, the per-generation table, checkpoints, each generation's best, and at
the end the best controller, its cases, plots, exported motion and the report), attached to the search as
hooks.  :func:`luxogp.api.run` is the short list of these steps."""

from luxogp.pipeline.problem import Problem, controller_meta
from luxogp.pipeline.record import RunRecord

__all__ = ["Problem", "RunRecord", "controller_meta"]
