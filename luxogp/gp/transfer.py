"""Skills carried over: the trees of an earlier controller as a start for a new run.

GP-97 evolves a robust controller once and reuses it. ``gp.start_from`` goes one step
further: an evolved controller seeds the first generation of another run, on the same
character or one that shares joints with it (the swivel lamp has the lamp's three pitch
joints under another name order, plus its turntable).

Trees are matched to joints by name.  A joint angle sensor ``a<i>`` is the i-th actuated
joint of its own character, so it is renamed to the index that joint has in the new one;
every other sensor keeps its name and must be one the new run's trees may read.  Joints
the source does not have get no tree here: the caller keeps the ordinary random one.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from luxogp.gp.controller import Controller
from luxogp.gp.primitives import TABLE1_FUNCTIONS
from luxogp.gp.tree import Op, Token, Var

_ANGLE = re.compile(r"a(\d+)")


def adapt_trees(source: Controller, joints: Sequence[str], terminals: Sequence[str],
                functions: Sequence[str] = TABLE1_FUNCTIONS) -> list[tuple[Token, ...] | None]:
    """The source's trees for ``joints`` (None where it has none), over ``terminals``.

    Raises ValueError, saying why, when no joint is shared, or a tree reads a sensor the
    new run does not give its trees, or uses a function outside the run's ``functions``.
    """
    if not set(joints) & set(source.joints):
        raise ValueError(f"shares no joint with this character (its joints: {' '.join(source.joints)}; "
                         f"this one's: {' '.join(joints)})")
    rename = {f"a{i}": f"a{joints.index(j)}" for i, j in enumerate(source.joints) if j in joints}
    allowed = set(terminals)
    out: list[tuple[Token, ...] | None] = []
    for joint in joints:
        if joint not in source.joints:
            out.append(None)
            continue
        adapted = []
        for tok in source.trees[source.joints.index(joint)]:
            if isinstance(tok, Op) and tok.name not in functions:
                raise ValueError(f"joint {joint}'s tree uses the function '{tok.name}', which is not in this "
                                 f"run's gp.functions ({' '.join(functions)})")
            if isinstance(tok, Var):
                name = tok.name
                if _ANGLE.fullmatch(name):
                    if name not in rename:
                        raise ValueError(f"joint {joint}'s tree reads {name}, the angle of "
                                         f"{source.joints[int(name[1:])]}, which this character does not have")
                    name = rename[name]
                if name not in allowed:
                    raise ValueError(f"joint {joint}'s tree reads '{tok.name}', which this run's trees may not "
                                     f"read (they read: {' '.join(terminals)})")
                tok = Var(name)
            adapted.append(tok)
        out.append(tuple(adapted))
    return out


__all__ = ["adapt_trees"]
