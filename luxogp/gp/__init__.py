"""Genetic programming: primitive set, trees, compiled controllers, safe text I/O."""

from luxogp.gp.controller import Controller, compile_trees, generate_source
from luxogp.gp.io import controller_from_text, controller_text, read_controller, write_controller
from luxogp.gp.primitives import FUNCTIONS, ifltz, make_pset, protected_div

__all__ = [
    "FUNCTIONS", "Controller", "compile_trees", "controller_from_text", "controller_text",
    "generate_source", "ifltz", "make_pset", "protected_div", "read_controller", "write_controller",
]
