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
from luxogp.gp.tree import Token, Var

_ANGLE = re.compile(r"a(\d+)")


def adapt_trees(source: Controller, joints: Sequence[str], terminals: Sequence[str]) -> list[tuple[Token, ...] | None]:
    """The source's trees for ``joints`` (None where it has none), over ``terminals``.

    Raises ValueError, saying why, when no joint is shared, or a tree reads a sensor the
    new run does not give its trees.
    """
    shared = [j for j in joints if j in source.joints]
    if not shared:
        raise ValueError(f"shares no joint with this character (its joints: {' '.join(source.joints)}; "
                         f"this one's: {' '.join(joints)})")
    rename: dict[str, str] = {}
    for i, joint in enumerate(source.joints):
        rename[f"a{i}"] = f"a{joints.index(joint)}" if joint in joints else ""
    allowed = set(terminals)
    out: list[tuple[Token, ...] | None] = []
    for joint in joints:
        if joint not in source.joints:
            out.append(None)
            continue
        tree = source.trees[source.joints.index(joint)]
        adapted = []
        for tok in tree:
            if isinstance(tok, Var):
                name = rename.get(tok.name, tok.name) if _ANGLE.fullmatch(tok.name) else tok.name
                if not name:
                    raise ValueError(f"joint {joint}'s tree reads {tok.name}, the angle of "
                                     f"{source.joints[int(tok.name[1:])]}, which this character does not have")
                if name not in allowed:
                    raise ValueError(f"joint {joint}'s tree reads '{tok.name}', which this run's trees may not "
                                     f"read (they read: {' '.join(terminals)})")
                tok = Var(name)
            adapted.append(tok)
        out.append(tuple(adapted))
    return out


__all__ = ["adapt_trees"]
