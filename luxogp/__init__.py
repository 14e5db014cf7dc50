"""luxogp: evolve controllers for physically simulated characters with genetic programming.

The data flow, one module or package each: config -> character -> sim ->
gp (controller) -> tasks / fitness -> evolve -> parallel -> results -> export.
"""

__version__ = "0.1.0"

from luxogp.api import ControllerContext, RunResult, load_controller, replay, run  # noqa: E402
from luxogp.character import Character, load_character  # noqa: E402
from luxogp.config import RunConfig, load_config  # noqa: E402
from luxogp.errors import LuxoError  # noqa: E402
from luxogp.gp import Controller, read_controller, write_controller  # noqa: E402

__all__ = [
    "Character", "Controller", "ControllerContext", "LuxoError", "RunConfig", "RunResult", "__version__",
    "load_character", "load_config", "load_controller", "read_controller", "replay", "run",
    "write_controller",
]
