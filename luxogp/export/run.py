"""The export at the end of ``luxogp run``: the best-of-run motion into the run folder."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from luxogp.config.export import ExportConfig
from luxogp.export.formats import ExportOptions, export
from luxogp.export.motion import record_motions
from luxogp.results.folder import FILMSTRIP, PREVIEW


def export_run(ctx, run_dir: str | Path, goals: Sequence, settings: ExportConfig | None = None,
               workers: int = 1) -> list[Path]:
    """Write the best-of-run motion into a run folder, as the config's ``export:`` section says.

    ``ctx`` is the controller with what it needs to be simulated (a
    :class:`luxogp.api.ControllerContext`); ``goals`` are the run's fitness cases, used when
    ``settings.clips`` is "cases".  The preview is rendered on ``workers`` processes.
    """
    settings = settings or ExportConfig()
    run_dir = Path(run_dir)
    clips = list(goals) if settings.clips == "cases" else list(settings.clips)
    motions = record_motions(ctx, clips, settings.fps)
    width, height = settings.preview_size
    options = ExportOptions(physics=settings.physics, ground=settings.ground, goal_marker=settings.goal_marker,
                            width=width, height=height, format_params=settings.format_params,
                            up_axis=settings.up_axis, start_frame=settings.start_frame, skeleton=settings.skeleton,
                            workers=workers)
    written: list[Path] = []
    for fmt in settings.formats:
        written += export(motions, run_dir / f"{settings.basename}.{fmt}", options)
    if settings.preview:
        written += export(motions, run_dir / PREVIEW, options)
        written += export(motions, run_dir / FILMSTRIP, options)
    return written
