"""After evolution: a controller replayed, its gait, its robustness on held-out goals; sweep tables, plots."""

from luxogp.analysis.evaluate import Evaluation, evaluate, parse_goals

__all__ = ["Evaluation", "evaluate", "parse_goals"]
