"""After evolution: robustness of a controller on held-out goals, parameter sweeps, plots."""

from luxogp.analysis.evaluate import Evaluation, evaluate, parse_goals
from luxogp.analysis.sweep import SweepConfig, evaluate_sweep, load_sweep, run_sweep

__all__ = ["Evaluation", "SweepConfig", "evaluate", "evaluate_sweep", "load_sweep", "parse_goals", "run_sweep"]
