"""Everything luxogp records for a short run and the published controllers, written to a folder.

Run as ``python tests/tools/determinism_probe.py OUT`` under different CPU settings
(``OPENBLAS_CORETYPE``, ``NPY_DISABLE_CPU_FEATURES``): ``tests/test_determinism.py``
compares the folders byte for byte.  ``OUT/platform.json`` says which BLAS kernel and
numpy SIMD targets the process actually ran with, so a setting that did not take
effect cannot pass unnoticed.
"""

from __future__ import annotations

import ctypes
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))

RESULTS = ROOT / "docs" / "results"
#: log.csv columns that are measurements of time, not results
TIMING = ("wall_s",)


def blas_core() -> str | None:
    """The OpenBLAS kernel this process uses (numpy's bundled OpenBLAS), if it can be asked."""
    libs = sorted({line.split()[-1] for line in Path("/proc/self/maps").read_text().splitlines()
                   if "openblas" in line.lower() and line.split()[-1].startswith("/")})
    for path in libs:
        lib = ctypes.CDLL(path)
        for name in ("scipy_openblas_get_corename64_", "scipy_openblas_get_corename", "openblas_get_corename"):
            fn = getattr(lib, name, None)
            if fn is not None:
                fn.restype = ctypes.c_char_p
                return fn().decode()
    return None


def simd_targets() -> list[str]:
    """numpy's dispatch targets that are switched on in this process."""
    from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__

    return [name for name in __cpu_dispatch__ if __cpu_features__.get(name)]


def short_run(out: Path) -> None:
    """A seconds-long evolution in this process; its log (less timings), best controller and cases."""
    import pandas as pd
    from helpers import tiny_config

    from luxogp import api

    run_dir = out / "run"
    api.run(tiny_config(**{"gp.generations": 4, "gp.population": 16}), out=run_dir)
    log = pd.read_csv(run_dir / "log.csv").drop(columns=list(TIMING))
    (out / "log.csv").write_text(log.to_csv(index=False))
    for name in ("best_controller.sexp", "best_cases.csv", "cache.jsonl"):
        (out / name).write_bytes((run_dir / name).read_bytes())


def replays(out: Path) -> None:
    """Every published controller on its recorded goals, as best_cases.csv would hold it (with its gait figures
    when the record has them)."""
    import pandas as pd

    from luxogp import api
    from luxogp.results.folder import write_table
    from luxogp.tasks.fitness import table_cases

    (out / "replay").mkdir()
    for controller in sorted(RESULTS.glob("*.sexp")):
        ctx = api.load_controller(controller)
        recorded = pd.read_csv(RESULTS / f"{controller.stem}_cases.csv")
        goals = table_cases(recorded, ctx.layout)
        gait = "take_offs_per_s" in recorded  # a record written since the gait is measured holds it too
        write_table(api.replay(ctx, goals, gait=gait), out / "replay" / f"{controller.stem}_cases.csv")


def exports(out: Path) -> None:
    """One published controller's motion as glTF and USD files."""
    from luxogp.export.cli import export_controller

    export_controller(RESULTS / "rest1_seed5.sexp", [out / "motion.glb", out / "motion.usda"], [0.3])


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    short_run(out)
    replays(out)
    exports(out)
    (out / "platform.json").write_text(json.dumps({"blas_core": blas_core(), "simd": simd_targets()}))


if __name__ == "__main__":
    main(Path(sys.argv[1]))
