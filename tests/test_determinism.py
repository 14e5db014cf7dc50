"""The same bits on every CPU: a run and the published replays under other BLAS kernels and SIMD paths.

OpenBLAS picks its kernel by CPU and numpy its SIMD loops; both change the
summation order, and so the last bit, of anything reduced through them.  Here
one machine imitates others: ``OPENBLAS_CORETYPE`` forces a BLAS kernel and
``NPY_DISABLE_CPU_FEATURES`` switches numpy's AVX2 / AVX-512 paths off.  Under
every setting a short run (its log, best controller, per-case table and
evaluation cache), the replay of every published controller and an export must
be the same bytes, and the replays must equal the published records.  The same
holds for a Dask cluster whose two workers run under different settings.
"""

from __future__ import annotations

import importlib
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PROBE = ROOT / "tests" / "tools" / "determinism_probe.py"
RESULTS = ROOT / "docs" / "results"
VARIABLES = ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES")

#: an OpenBLAS kernel runs only on CPUs with these /proc/cpuinfo flags
KERNEL_FLAGS = {
    "Prescott": {"pni"},
    "Haswell": {"avx2", "fma"},
    "Zen": {"avx2", "fma"},
    "SkylakeX": {"avx512f", "avx512bw", "avx512vl", "avx512dq", "avx512cd"},
}


def cpu_flags() -> set[str]:
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return set()
    return next((set(line.split(":", 1)[1].split()) for line in text.splitlines() if line.startswith("flags")), set())


def numpy_targets() -> tuple[list[str], list[str]]:
    """numpy's SIMD dispatch targets: (the AVX-512 ones, all of them, so that only the baseline is left)."""
    from numpy._core._multiarray_umath import __cpu_dispatch__

    every = list(__cpu_dispatch__)
    return [name for name in every if "512" in name or name == "X86_V4"], every


def settings() -> dict[str, dict[str, str]]:
    avx512, every = numpy_targets()
    out = {"default": {}}
    out |= {f"openblas-{kernel}": {"OPENBLAS_CORETYPE": kernel} for kernel in KERNEL_FLAGS}
    out["numpy-no-avx512"] = {"NPY_DISABLE_CPU_FEATURES": " ".join(avx512)}
    out["numpy-baseline"] = {"NPY_DISABLE_CPU_FEATURES": " ".join(every)}
    return out


def unsupported(name: str) -> str | None:
    """Why this machine cannot run a setting (a forced kernel the CPU lacks would crash)."""
    kernel = settings()[name].get("OPENBLAS_CORETYPE")
    missing = KERNEL_FLAGS.get(kernel, set()) - cpu_flags() if kernel else set()
    return f"this CPU lacks {' '.join(sorted(missing))} for the {kernel} kernel" if missing else None


def environment(setting: dict[str, str]) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in VARIABLES}
    return env | setting


def run_probe(name: str, out: Path) -> Path:
    proc = subprocess.run([sys.executable, str(PROBE), str(out)], env=environment(settings()[name]), cwd=ROOT,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, f"probe under {name} failed:\n{proc.stderr[-3000:]}"
    return out


@pytest.fixture(scope="session")
def probes(tmp_path_factory) -> dict[str, Path]:
    """Each runnable setting's probe folder (two at a time: one per core)."""
    base = tmp_path_factory.mktemp("determinism")
    names = [name for name in settings() if unsupported(name) is None]
    with ThreadPoolExecutor(2) as pool:
        return dict(zip(names, pool.map(lambda n: run_probe(n, base / n), names)))


def recorded_files(folder: Path) -> dict[str, bytes]:
    """The files a probe compares (the run folder's copies with timings dropped, not the folder itself)."""
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and p.parts[len(folder.parts)] != "run" and p.name != "platform.json"}


def platform(folder: Path) -> dict:
    return json.loads((folder / "platform.json").read_text())


@pytest.mark.parametrize("name", [n for n in settings() if n != "default"])
def test_the_same_bytes_under_every_setting(probes, name):
    if unsupported(name):
        pytest.skip(unsupported(name))
    expected, got = recorded_files(probes["default"]), recorded_files(probes[name])
    assert sorted(got) == sorted(expected)
    assert len(expected) >= 10  # log, controller, cases, cache, the published replays, two exports
    differ = [f for f in expected if got[f] != expected[f]]
    assert not differ, f"under {name} ({platform(probes[name])}) these differ from the default: {differ}"


def test_the_settings_took_effect(probes):
    """Each setting really changed the kernel or the SIMD paths the probe ran with."""
    cores = {name: platform(p)["blas_core"] for name, p in probes.items() if name.startswith("openblas-")}
    if all(core is None for core in cores.values()):
        pytest.skip("numpy's OpenBLAS does not say which kernel it uses")
    assert len(set(cores.values())) >= min(2, len(cores)), cores
    assert platform(probes["numpy-baseline"])["simd"] == []
    assert not any("512" in t for t in platform(probes["numpy-no-avx512"])["simd"])


@pytest.mark.parametrize("published", sorted(p.stem for p in RESULTS.glob("*.sexp")))
def test_replays_equal_the_published_records_under_every_setting(probes, published):
    record = (RESULTS / f"{published}_cases.csv").read_bytes()
    differ = [name for name, folder in probes.items()
              if (folder / "replay" / f"{published}_cases.csv").read_bytes() != record]
    assert not differ, f"{published} replays differently from its record under {differ}"


# --------------------------------------------------------------------------- a mixed Dask cluster


def dask_worker(address: str, setting: dict[str, str], folder: Path) -> subprocess.Popen:
    """A worker process started under ``setting`` (set before Python starts, as a real machine would be)."""
    log = open(folder / f"worker-{len(list(folder.iterdir()))}.log", "w")  # noqa: SIM115 - closed with the process
    return subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", address, "--nthreads", "1",
                             "--no-nanny", "--no-dashboard"], env=environment(setting), cwd=ROOT,
                            stdout=log, stderr=subprocess.STDOUT)


def test_a_dask_cluster_of_differently_set_workers_gives_the_same_run(probes, tmp_path):
    import pandas as pd
    from distributed import Client, LocalCluster
    from helpers import tiny_config

    import luxogp

    avx512, every = numpy_targets()
    kernels = [k for k in ("Haswell", "Prescott", "SkylakeX") if not KERNEL_FLAGS[k] - cpu_flags()]
    mixed = [{"OPENBLAS_CORETYPE": kernels[0], "NPY_DISABLE_CPU_FEATURES": " ".join(every)},
             {"OPENBLAS_CORETYPE": kernels[-1]}]
    logs = tmp_path / "workers"
    logs.mkdir()
    with LocalCluster(n_workers=0, processes=True, dashboard_address=None) as cluster, Client(cluster) as client:
        workers = [dask_worker(cluster.scheduler_address, setting, logs) for setting in mixed]
        try:
            client.wait_for_workers(2, timeout=120)
            config = tiny_config(workers=2, **{"gp.generations": 4, "gp.population": 16, "parallel.engine": "dask",
                                               "parallel.address": cluster.scheduler_address})
            luxogp.run(config, out=tmp_path / "run")
            # each worker's setting, and whether it simulated any of the individuals
            state = client.run(lambda: (os.environ.get("OPENBLAS_CORETYPE"),
                                        bool(importlib.import_module("luxogp.search.parallel")._DASK_RUNNERS)))
        finally:
            for worker in workers:
                worker.terminate()
            for worker in workers:
                worker.wait(timeout=60)
    assert sorted(core for core, _ in state.values()) == sorted(s["OPENBLAS_CORETYPE"] for s in mixed), state
    assert all(ran for _, ran in state.values()), f"a worker simulated nothing: {state}"
    log = pd.read_csv(tmp_path / "run" / "log.csv").drop(columns=["wall_s"]).to_csv(index=False)
    assert log.encode() == (probes["default"] / "log.csv").read_bytes()
    for name in ("best_controller.sexp", "best_cases.csv", "cache.jsonl"):
        assert (tmp_path / "run" / name).read_bytes() == (probes["default"] / name).read_bytes(), name


# --------------------------------------------------------------------------- what luxogp cannot make the same

#: glibc's maths functions take their FMA code path only with both FMA and AVX2; this switches it off
NO_FMA = {"GLIBC_TUNABLES": "glibc.cpu.hwcaps=-FMA,-AVX2"}
FINGERPRINT = ("import sys; sys.path.insert(0, 'tests'); from helpers import tiny_config; "
               "from luxogp.api import simulation_fingerprint; from luxogp.search.parallel import EvalSpec; "
               "from luxogp.character import resolve_character; c = tiny_config(**{{'sim.backend': '{backend}'}}); "
               "print(simulation_fingerprint(EvalSpec(str(resolve_character('lamp')), c.sim, c.task, c.fitness, ())))")


def fingerprint_under(setting: dict[str, str], backend: str = "pybullet") -> str:
    proc = subprocess.run([sys.executable, "-c", FINGERPRINT.format(backend=backend)], env=environment(setting),
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout.strip()


needs_fma = pytest.mark.skipif(not {"fma", "avx2"} <= cpu_flags(), reason="this CPU has no FMA path to switch off")


@needs_fma
@pytest.mark.parametrize("backend", ["pybullet", "mujoco"])
def test_the_engine_rounds_differently_without_fma_and_the_fingerprint_tells(backend):
    """The engines' libm calls differ on CPUs without FMA: not luxogp's to fix, but it must not go unnoticed."""
    here = fingerprint_under({}, backend)
    assert len(here) == 16 and fingerprint_under({}, backend) == here
    assert fingerprint_under(settings()["numpy-baseline"], backend) == here  # numpy's paths do not touch it
    assert fingerprint_under(NO_FMA, backend) != here
    if backend == "mujoco":
        assert here != fingerprint_under({}, "pybullet")  # and the backends tell each other apart


@needs_fma
def test_a_dask_cluster_whose_workers_simulate_differently_is_refused(tmp_path):
    from distributed import Client, LocalCluster
    from helpers import tiny_config

    import luxogp
    from luxogp.errors import LuxoError

    logs = tmp_path / "workers"
    logs.mkdir()
    with LocalCluster(n_workers=0, processes=True, dashboard_address=None) as cluster, Client(cluster) as client:
        workers = [dask_worker(cluster.scheduler_address, setting, logs) for setting in ({}, NO_FMA)]
        try:
            client.wait_for_workers(2, timeout=120)
            dask = {"parallel.engine": "dask", "parallel.address": cluster.scheduler_address}
            config = tiny_config(workers=2, **dask)
            with pytest.raises(LuxoError, match="simulates differently"):
                luxogp.run(config, write=False)
        finally:
            for worker in workers:
                worker.terminate()
            for worker in workers:
                worker.wait(timeout=60)


def test_a_resume_on_a_machine_that_simulates_differently_says_so(tmp_path, caplog):
    from helpers import tiny_config

    import luxogp
    from luxogp.api import resume_run
    from luxogp.errors import Interrupted

    out = tmp_path / "run"
    with pytest.raises(Interrupted):
        luxogp.run(tiny_config(), out=out, stop=lambda: True)
    doc = json.loads((out / "checkpoint.json").read_text())
    assert len(doc["fingerprint"]) == 16
    resume_run(out)  # the same machine: nothing to say
    assert "simulates differently" not in caplog.text
    with pytest.raises(Interrupted):
        luxogp.run(tiny_config(), out=tmp_path / "other", stop=lambda: True)
    doc = json.loads((tmp_path / "other" / "checkpoint.json").read_text())
    (tmp_path / "other" / "checkpoint.json").write_text(json.dumps({**doc, "fingerprint": "0123456789abcdef"}))
    resume_run(tmp_path / "other")
    assert "simulates differently" in caplog.text and "0123456789abcdef" in caplog.text
