"""Time exporting one clip to every motion format: python tools/bench_export.py [--duration 3] [--repeat 5]

Simulates a small hand-written hopping controller for one goal (the same one
the export tests use), then writes .usda, .usdc, .usdz, .glb and .gltf into a
temporary folder, and prints the best of ``--repeat`` runs for each stage.
Previews (.gif, .png) are timed separately with ``--previews``.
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
    args = parser.parse_args()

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


if __name__ == "__main__":
    sys.exit(main())
