"""Sums and means whose last bit does not depend on the CPU.

numpy's ``@`` goes to BLAS, which picks its kernel by CPU, and ``np.sum`` /
``np.mean`` run SIMD loops chosen by CPU and by the data's alignment: their
summation order, and so the last bit of the result, change from machine to
machine (and even from call to call).  A tie in a tournament broken by one ulp
changes a run, so everything that feeds selection, the evaluation cache, a
checkpoint, a log or a recorded result is reduced here instead: in plain Python
floats with :func:`math.fsum`, which is correctly rounded and so independent of
the order of its terms.  Element-wise IEEE arithmetic (``+ - * /`` and
``sqrt``) is exact to the bit everywhere and needs no help.
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Iterable, Sequence


def fsum(values: Iterable[float]) -> float:
    """The correctly rounded sum (the same bits whatever the order or the CPU)."""
    return math.fsum(float(v) for v in values)


def mean(values: Iterable[float]) -> float:
    """The correctly rounded sum divided by the count (``statistics.fmean``); NaN for no values."""
    items = [float(v) for v in values]
    return statistics.fmean(items) if items else math.nan


def nanmean(values: Iterable[float]) -> float:
    """:func:`mean` of the values that are not NaN (as pandas' ``Series.mean``)."""
    return mean(v for v in (float(x) for x in values) if not math.isnan(v))


def dot(values: Sequence[float], weights: Sequence[float]) -> float:
    """``sum(v * w)``: each product rounded, then summed exactly."""
    if len(values) != len(weights):
        raise ValueError(f"dot of {len(values)} values with {len(weights)} weights")
    return math.fsum(float(v) * float(w) for v, w in zip(values, weights))


def median(values: Iterable[float]) -> float:
    """``statistics.median`` (a selection and one halved addition: exact); NaN for no values."""
    items = [float(v) for v in values]
    return statistics.median(items) if items else math.nan
