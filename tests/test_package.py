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


#: the package's layers in the order of its data flow: a module may import only from its own layer or those
#: before it (errors, registry and plugins are the ground every layer may stand on)
LAYERS = ["errors", "plugins", "registry", "_version", "core", "config", "character", "sim", "gp", "tasks", "search",
          "results", "analysis", "export", "report", "pipeline", "api", "sweep", "testing", "cli", "__main__",
          "_forkserver"]


def imports_of(path: Path) -> set[str]:
    """The luxogp modules a file imports, anywhere in it (inside functions too)."""
    import ast

    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "luxogp":
            found |= {f"luxogp.{a.name}" for a in node.names} if node.module == "luxogp" else {node.module}
        elif isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.split(".")[0] == "luxogp"}
    return found


def layer(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def test_the_layers_import_one_way_in_the_order_of_the_data_flow():
    package = ROOT / "luxogp"
    upward = []
    for path in sorted(package.rglob("*.py")):
        mine = layer(".".join(path.relative_to(ROOT).with_suffix("").parts))
        if mine == "__init__":
            continue  # luxogp/__init__.py: the lazy public names, loaded on first use
        assert mine in LAYERS, f"{path.relative_to(ROOT)}: a layer the test does not know"
        for module in imports_of(path):
            theirs = layer(module)
            if theirs in LAYERS and LAYERS.index(theirs) > LAYERS.index(mine):
                upward.append(f"{path.relative_to(ROOT)} imports {module}")
    assert not upward, "\n".join(upward)
    assert len([p for p in package.glob("*.py")]) <= 12  # the rest lives in the folders of the data flow


def test_the_contracts_page_says_what_the_code_says():
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "contracts_page.py"), "--check"], capture_output=True,
                          text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
