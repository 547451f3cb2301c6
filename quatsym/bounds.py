"""Printing roundoff-level measurements as bounds, so that a printout is the same on every machine.

A residual, an error or a spread of floating-point results depends on the
CPU, its math library and numpy's SIMD kernels in its last digits: ``8.1e-16``
on one machine is ``8.4e-16`` on another.  A stored notebook output (and any
verdict the library prints) therefore shows such a value only as a bound
``value < limit`` against a **fixed** limit chosen by the caller, with a
margin over the noise: :func:`bound` prints ``< 1e-13`` whatever the digits
were, and the printout changes only if the value crosses the limit — which
is then a finding, shown visibly as ``= 3.2e-11, NOT below 1e-13``.
:data:`EXCEEDED` (``NOT below``) is the marker ``quatsym verify`` looks for:
a printed bound that does not hold fails the notebook like a ``FAILED``
verdict (unless the cell is tagged as showing a failure on purpose, see
:mod:`quatsym.tools.runner`).

The limit is never derived from the value (a decade taken from the value
itself, ``< 1e-15`` for 8.1e-16, flips to ``< 1e-14`` on a machine that
measures 1.0e-15).
"""

from __future__ import annotations

import math
import numbers

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["EXCEEDED", "bound", "holds_below"]

#: What a printed bound says when the value is not below its limit (``quatsym verify`` fails on it).
EXCEEDED = "NOT below"


def _limit(limit: object) -> float:
    if not isinstance(limit, numbers.Real) or isinstance(limit, bool) or not (0 < float(limit) < math.inf):
        raise ValueError(f"bound: the limit must be a finite number > 0, got {limit!r}")
    return float(limit)


def _largest(value: ArrayLike) -> float:
    """The largest of ``value`` (a number or an array of them, each a size: real and >= 0; NaN kept)."""
    if isinstance(value, (str, bytes, bool)) or value is None:
        raise TypeError(f"bound: expected a real number or an array of them, got {type(value).__name__}")
    try:
        a = np.asarray(value)
    except Exception as exc:  # pragma: no cover - numpy refuses the object itself
        raise TypeError(f"bound: expected a real number or an array of them, got {type(value).__name__}") from exc
    if a.dtype.kind not in "iuf":
        raise TypeError(f"bound: expected real numbers, got an array of dtype {a.dtype}")
    if a.size == 0:
        raise ValueError("bound: no values (an empty array)")
    a = a.astype(float)
    if np.any(a < 0):
        raise ValueError(f"bound: an error or spread is >= 0, got {float(np.min(a))!r} (pass abs(...))")
    return float(np.nan) if np.isnan(a).any() else float(np.max(a))


def holds_below(value: ArrayLike, limit: float) -> bool:
    """``max(value) < limit``: whether :func:`bound` prints the bound (False for NaN).

    >>> holds_below(8.1e-16, 1e-13), holds_below([1e-15, 2e-13], 1e-13), holds_below(float('nan'), 1)
    (True, False, False)
    """
    return bool(_largest(value) < _limit(limit))


def bound(value: ArrayLike, limit: float) -> str:
    """``< limit`` if ``max(value) < limit``, else ``= value, NOT below limit``.

    Parameters
    ----------
    value : float or array_like
        A measured error, residual or spread (>= 0); for an array, its largest
        entry is bounded.  NaN never satisfies a bound.
    limit : float
        The fixed bound, chosen by the caller with a margin over the noise
        (not derived from ``value``); printed with ``:g``.  A one-digit
        limit (``1e-13``, ``5e-9``) prints as a bound that no reader (and
        no scan of stored outputs) mistakes for a measured figure.

    Returns
    -------
    str
        ``'< 1e-13'`` when the bound holds.  Otherwise the value with two
        digits and :data:`EXCEEDED`, e.g. ``'= 3.2e-11, NOT below 1e-13'``.

    Raises
    ------
    ValueError
        If ``limit`` is not a finite number > 0, ``value`` is negative or empty.
    TypeError
        If ``value`` is not real (a string, None, complex numbers).

    Examples
    --------
    >>> bound(8.1e-16, 1e-13), bound([2.1e-09, 2.4e-09], 1e-7)
    ('< 1e-13', '< 1e-07')
    >>> print(f'max error {bound(3.2e-11, 1e-13)}')
    max error = 3.2e-11, NOT below 1e-13
    >>> bound(float('nan'), 1e-13)
    '= nan, NOT below 1e-13'
    >>> bound(1e-15, 0)
    Traceback (most recent call last):
    ...
    ValueError: bound: the limit must be a finite number > 0, got 0
    """
    top, lim = _largest(value), _limit(limit)
    if top < lim:
        return f"< {lim:g}"
    return f"= {top:.1e}, {EXCEEDED} {lim:g}"
