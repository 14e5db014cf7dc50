"""Time exporting one clip to every motion format: python tools/bench_export.py [--duration 3] [--repeat 5]

Simulates a small hand-written hopping controller for one goal (the same one
the export tests use), then writes .usda, .usdc, .usdz, .glb and .gltf into a
temporary folder, and prints the best of ``--repeat`` runs for each stage.
Previews (.gif, .png) are timed separately with ``--previews``; ``--preview-workers`` times a run's preview,
the GIF of three clips, rendered in this process and on 2 processes, side by side (the same bytes).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

from export_helpers import controller_text  # noqa: E402

from luxogp.api import load_controller  # noqa: E402
from luxogp.export import export, record_motions  # noqa: E402
from luxogp.gp import controller_from_text  # noqa: E402

MOTION_FORMATS = (".usda", ".usdc", ".usdz", ".glb", ".gltf")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=3.0, help="clip length (s)")
    parser.add_argument("--fps", type=float, default=24.0)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--previews", action="store_true", help="also time preview.gif and filmstrip.png")
    parser.add_argument("--preview-workers", action="store_true",
                        help="a run's preview (3 clips) rendered here and on 2 processes, side by side")
    args = parser.parse_args()
    if args.preview_workers:
        return preview_workers(args)

    import pxr.Usd  # noqa: F401  - one-off import cost, not part of an export

    ctx = load_controller(controller_from_text(controller_text(args.duration)), character="lamp")
    suffixes = MOTION_FORMATS + ((".gif", ".png") if args.previews else ())
    best: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            motions = record_motions(ctx, [0.3], args.fps)
            times = {"record (simulate)": time.perf_counter() - t0}
            for suffix in suffixes:
                t = time.perf_counter()
                export(motions, Path(tmp) / f"motion{suffix}")
                times[suffix] = time.perf_counter() - t
            times["total, motion formats"] = times["record (simulate)"] + sum(times[s] for s in MOTION_FORMATS)
            for key, value in times.items():
                best[key] = min(best.get(key, float("inf")), value)
    print(f"one {args.duration:g} s clip at {args.fps:g} fps ({motions[0].n_frames} frames, "
          f"{len(motions[0].links)} links), best of {args.repeat}:")
    for key, value in best.items():
        print(f"  {key:<24} {1000 * value:8.1f} ms")
    return 0


def preview_workers(args) -> int:
    """The GIF of a run's three clips (0.15, 0.3, 0.45 m) rendered in one process and on 2, alternately."""
    from luxogp.export.formats import ExportOptions, export_bytes

    ctx = load_controller(controller_from_text(controller_text(args.duration)), character="lamp")
    motions = record_motions(ctx, [0.15, 0.3, 0.45], args.fps)
    best = {1: float("inf"), 2: float("inf")}
    out = {}
    for _ in range(max(1, args.repeat // 2)):
        for workers in (1, 2):
            t = time.perf_counter()
            out[workers] = export_bytes(motions, ".gif", ExportOptions(workers=workers))
            best[workers] = min(best[workers], time.perf_counter() - t)
    frames = sum(m.n_frames for m in motions)
    print(f"preview.gif of 3 clips ({frames} frames of 480 x 320), best of {max(1, args.repeat // 2)}:")
    print(f"  1 process    {best[1]:6.2f} s")
    print(f"  2 processes  {best[2]:6.2f} s   {best[1] / best[2]:.2f} x faster, the same bytes: {out[1] == out[2]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
