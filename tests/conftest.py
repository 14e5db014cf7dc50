from __future__ import annotations

from pathlib import Path

import pytest

from luxogp.character import load_character, resolve_character
from luxogp.config import load_config

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def lamp():
    return load_character("lamp")


@pytest.fixture(scope="session")
def lamp_sidecar() -> str:
    return str(resolve_character("lamp"))


def tiny_config(**overrides):
    """A seconds-long evolution: 3 generations of 12 lamps, 2 short cases."""
    base = {
        "gp.population": 12, "gp.generations": 3, "cases.count": 2, "task.duration": 0.6,
        "workers": 1, "output.plots": False, "export.enabled": False,
    }
    base.update(overrides)
    return load_config(ROOT / "configs" / "lamp_hop_quick.yaml", overrides=base)


@pytest.fixture
def tiny():
    return tiny_config
