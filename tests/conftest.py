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
