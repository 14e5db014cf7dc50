"""Sums and means whose last bit does not depend on the CPU.

numpy's ``@`` goes to BLAS, which picks its kernel by CPU, and ``np.sum`` /
``np.mean`` run SIMD loops chosen by CPU and by the data's alignment: their
summation order, and so the last bit of the result, change from machine to
machine (and even from call to call).  A tie in a tournament broken by one ulp
changes a run, so everything that feeds selection, the evaluation cache, a
checkpoint, a log or a recorded result is reduced here instead: in plain Python
floats with :func:`math.fsum`, which is correctly rounded and so independent of
the order of its terms.  Element-wise IEEE arithmetic (``+ - * /`` and
``sqrt``) is exact to the bit everywhere and needs no help; the C library's
``sin`` is not (glibc picks an FMA variant on CPUs that have it), so :func:`sin`
is made of that arithmetic alone.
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


_TWO_PI = 2.0 * math.pi
_HALF_PI = 0.5 * math.pi
#: Taylor coefficients of sin up to x**19: on [-pi/2, pi/2] the truncation error is below 1e-15
_SIN_TAYLOR = tuple((-1.0) ** k / math.factorial(2 * k + 1) for k in range(10))


def sin(x: float) -> float:
    """The sine of ``x`` radians from IEEE ``+ - *`` and the exact ``fmod`` only, so the same bits
    on every CPU: within a few 1e-16 for |x| < 2 pi, and far out as near as the float period
    allows.  0 for an infinite or NaN argument (a protected primitive, as ``%`` is)."""
    if not math.isfinite(x):
        return 0.0
    r = math.fmod(x, _TWO_PI)  # exact (IEEE remainder of the float period)
    if r > math.pi:
        r -= _TWO_PI
    elif r < -math.pi:
        r += _TWO_PI
    if r > _HALF_PI:
        r = math.pi - r
    elif r < -_HALF_PI:
        r = -math.pi - r
    r2 = r * r
    acc = 0.0
    for c in reversed(_SIN_TAYLOR):
        acc = acc * r2 + c
    return r * acc
