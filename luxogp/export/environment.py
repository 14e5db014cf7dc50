"""The props shown with a motion, off the character: a floor square and an X at the goal."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from luxogp.export.motion import Motion

GROUND_RGBA = (0.55, 0.56, 0.58, 1.0)
MARKER_RGBA = (0.85, 0.1, 0.1, 1.0)
MARKER_SIZE = (0.08, 0.008, 0.002)  # each stroke of the X, m


def ground_square(motions: Motion | Sequence[Motion]) -> tuple[float, float, float]:
    """Centre x, y and half-width of a floor square holding the starts, the goals and the motion."""
    motions = [motions] if isinstance(motions, Motion) else list(motions)
    pts = np.vstack([m.world_pos[..., :2].reshape(-1, 2) for m in motions]
                    + [np.array([m.goal_point[:2] for m in motions])])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre = (lo + hi) / 2
    half = max(1.0, float(np.max(hi - lo)) / 2 + 0.5)
    return float(centre[0]), float(centre[1]), half
