"""A sweep folder's tables, read back: below the sweep that writes them and the plots that draw them."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from luxogp.errors import LuxoError

GOOD = 0.5  # GP-97: raw fitness below 0.5 "tended to correspond to good-looking motion"


def read_table(path: Path) -> pd.DataFrame:
    """A sweep table as written by :func:`collect`; one with no runs yet reads as empty."""
    try:
        return pd.read_csv(path)
    except pd.errors.EmptyDataError:  # written before any run had finished
        return pd.DataFrame()


def finished_runs(path: Path) -> pd.DataFrame:
    """A sweep table to report on: one-line errors for a missing one and for one with no runs yet."""
    if not path.is_file():
        raise LuxoError(f"no {path.name}: run the sweep first (luxogp sweep SWEEP.yaml)", path.parent)
    table = read_table(path)
    if table.empty:
        raise LuxoError(f"{path.name} has no finished runs", path)
    return table
