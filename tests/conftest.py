from __future__ import annotations

from pathlib import Path

import pytest
from helpers import tiny_config

from luxogp.character import load_character, resolve_character

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def lamp():
    return load_character("lamp")


@pytest.fixture(scope="session")
def lamp_sidecar() -> str:
    return str(resolve_character("lamp"))


@pytest.fixture
def tiny():
    return tiny_config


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
