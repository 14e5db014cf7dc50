from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest
from helpers import tiny_config
from hypothesis import settings

from luxogp.character import load_character, resolve_character

ROOT = Path(__file__).resolve().parent.parent

# --------------------------------------------------------------------------- property tests: a gate, and a search
#
# By default every run of the suite tries the same examples (derandomized, no example database),
# so the suite passes or fails alike on every machine and in every fresh clone.  To look for new
# counterexamples, run it with LUXOGP_HYPOTHESIS=explore (fresh examples each run, failures kept in
# .hypothesis/), and pin each one found as an @example of its test.
settings.register_profile("gate", derandomize=True, database=None, print_blob=True)
settings.register_profile("explore", derandomize=False, print_blob=True)
settings.load_profile(os.environ.get("LUXOGP_HYPOTHESIS", "gate"))


@pytest.fixture(scope="session")
def lamp():
    return load_character("lamp")


@pytest.fixture(scope="session")
def lamp_sidecar() -> str:
    return str(resolve_character("lamp"))


@pytest.fixture
def tiny():
    return tiny_config


@pytest.fixture
def clean_registries():
    """Leave the registries as they were (a test may load the test plugin or register throw-away names)."""
    from luxogp import registry

    registry._builtins()
    saved = {kind: dict(reg._entries) for kind, reg in registry.REGISTRIES.items()}
    loaded, failures = registry._loaded, list(registry._failures)
    yield
    for kind, reg in registry.REGISTRIES.items():
        reg._entries.clear()
        reg._entries.update(saved[kind])
    registry._loaded = loaded
    registry._failures[:] = failures
    sys.modules.pop("luxogp_testplugin", None)


@pytest.fixture
def test_plugin(clean_registries, monkeypatch):
    """tests/plugins on the path, as if ``pip install`` had put luxogp-testplugin there."""
    from luxogp import registry

    plugins = ROOT / "tests" / "plugins"
    monkeypatch.syspath_prepend(str(plugins))
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(filter(None, [str(plugins), os.environ.get("PYTHONPATH")])))
    registry.load_plugins(force=True)
    return plugins


# --------------------------------------------------------------------------- fault-injection counts

FAULT_COUNTS = {"trials": 0, "faults injected": 0, "inputs tried": 0, "mismatches": 0}


@pytest.fixture(scope="session")
def fault_counts() -> dict[str, int]:
    """Counters the fault-injection suite adds to; printed at the end of the session."""
    return FAULT_COUNTS


def pytest_terminal_summary(terminalreporter):
    if any(FAULT_COUNTS.values()):
        terminalreporter.write_sep("-", "fault injection")
        terminalreporter.write_line(", ".join(f"{name} {count}" for name, count in FAULT_COUNTS.items()))


# --------------------------------------------------------------------------- a run folder as the quick demo leaves it

DEMO_SETTINGS = ["--set", "gp.population=16", "--set", "gp.generations=2", "--workers", "1", "--quiet"]


@pytest.fixture(scope="session")
def demo_run(tmp_path_factory) -> Path:
    """The quick demo's run folder (its config, smaller and shorter): exports, previews and report.html."""
    import subprocess
    import sys

    out = tmp_path_factory.mktemp("demo") / "lamp_hop_quick"
    proc = subprocess.run([sys.executable, "-m", "luxogp", "run", str(ROOT / "configs" / "lamp_hop_quick.yaml"),
                           "--out", str(out), *DEMO_SETTINGS], capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    return out
