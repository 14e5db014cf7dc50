"""luxogp: evolve controllers for physically simulated characters with genetic programming.

The data flow, one package each: core -> config -> character -> sim -> gp (controller) ->
tasks (and fitness) -> search (evolution) -> run (the run folder) -> export, report, analysis.

``import luxogp`` is cheap: the names below are imported when first used (PEP 562), so a
tool that needs only ``luxogp.__version__`` or one submodule does not pay for pandas, DEAP
and the physics engines.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from luxogp._version import __version__

#: the public names and the module each comes from
_EXPORTS = {
    "ControllerContext": "luxogp.api", "RunResult": "luxogp.api", "load_controller": "luxogp.api",
    "replay": "luxogp.api", "run": "luxogp.api",
    "Character": "luxogp.character", "load_character": "luxogp.character",
    "RunConfig": "luxogp.config", "load_config": "luxogp.config",
    "LuxoError": "luxogp.errors",
    "Controller": "luxogp.gp", "read_controller": "luxogp.gp", "write_controller": "luxogp.gp",
}

__all__ = [
    "Character", "Controller", "ControllerContext", "LuxoError", "RunConfig", "RunResult", "__version__",
    "load_character", "load_config", "load_controller", "read_controller", "replay", "run",
    "write_controller",
]


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        try:  # a submodule, as `import luxogp` followed by `luxogp.api` has always allowed
            return importlib.import_module(f"{__name__}.{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"{__name__}.{name}":
                raise
            raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value  # once imported, an ordinary attribute
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_EXPORTS})


if TYPE_CHECKING:  # what type checkers and IDEs see
    from luxogp.api import ControllerContext, RunResult, load_controller, replay, run
    from luxogp.character import Character, load_character
    from luxogp.config import RunConfig, load_config
    from luxogp.errors import LuxoError
    from luxogp.gp import Controller, read_controller, write_controller
