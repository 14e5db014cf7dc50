"""The package face: a cheap ``import luxogp``, its public names, one version."""

from __future__ import annotations

import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
HEAVY = ("pandas", "deap", "pybullet", "mujoco", "numpy", "pydantic", "matplotlib", "pxr")


def python(code: str) -> str:
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout.strip()


def test_import_luxogp_imports_nothing_heavy():
    loaded = python(f"import sys, luxogp; print(' '.join(m for m in {HEAVY!r} if m in sys.modules))")
    assert loaded == ""
    assert python("import luxogp; print(luxogp.__version__)") == "0.1.0"


def test_the_public_names_load_on_first_use_and_submodules_as_before():
    import luxogp

    for name in luxogp.__all__:
        assert getattr(luxogp, name) is not None, name
    assert luxogp.replay is luxogp.api.replay and luxogp.load_config is luxogp.config.load_config
    assert set(luxogp.__all__) == {*luxogp._EXPORTS, "__version__"} and set(luxogp.__all__) <= set(dir(luxogp))
    with pytest.raises(AttributeError, match="no attribute 'not_a_name'"):
        luxogp.not_a_name  # noqa: B018


def test_one_version_for_the_package_and_its_metadata():
    from luxogp._version import __version__

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())
    assert project["project"]["dynamic"] == ["version"]
    assert project["tool"]["hatch"]["version"]["path"] == "luxogp/_version.py"
    from importlib.metadata import version

    assert version("luxogp") == __version__
