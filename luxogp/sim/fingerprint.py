"""How this process simulates, in 16 hex digits: the bits of one fixed, short fitness case.

luxogp's own arithmetic gives the same bits on every CPU (:mod:`luxogp.exact`), but
the physics engine's does not quite: pybullet's trigonometry goes through the C
library's maths functions, and glibc takes an FMA code path on CPUs with FMA and
AVX2 and another, which rounds differently, on older ones.  Two machines with the
same fingerprint simulate alike; a run whose workers differ would depend on which
worker ran what, so the Dask evaluator refuses that, and a resume on a machine
that simulates differently says so.
"""

from __future__ import annotations

import hashlib

import numpy as np

#: every joint crouches, then extends: a hop that exercises contacts, flight and landing
PROBE_TREE = "(ifltz (- t 0.25) -20 30)"
PROBE_GOAL = 0.3


def probe_trees(terminals, n_joints: int):
    from luxogp.gp.io import parse_tree
    from luxogp.gp.sexpr import parse

    tree = tuple(parse_tree(parse(PROBE_TREE)[0], set(terminals)))
    return (tree,) * n_joints


def fingerprint(runner) -> str:
    """The fingerprint of a :class:`luxogp.parallel.CaseRunner`'s world (one case, a few ms).

    A task whose fitness cases have several parameters names its probe case (``probe_case``).
    """
    trees = probe_trees(runner.task.terminals, runner.character.n_joints)
    cases = np.asarray(runner.run(trees, (getattr(runner.task, "probe_case", PROBE_GOAL),)), dtype="<f8")
    return hashlib.sha256(cases.tobytes()).hexdigest()[:16]
