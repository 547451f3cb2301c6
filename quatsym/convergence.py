"""Errors of interpolants against a known motion, in time and in shape, and their convergence order.

Keys kⱼ = q(tⱼ) of a :class:`quatsym.motions.RotationProduct` at spacing h
give a curve c; on a fine grid of t in a window of the span:

* **time error** e_t = maxₜ ∠(c(t), q(t)) — equal t;
* **shape error** e_s = maxₜ min_τ ∠(c(t), q(τ)) — the distance of each curve
  point to the nearest point of the motion (Newton on the analytic motion,
  :meth:`~quatsym.motions.RotationProduct.closest_time`), so a curve that
  traces the right path at the wrong speed has e_s ≈ 0;

with ∠ the rotation angle (sign-invariant).  From errors e(hₗ) at spacings
h, h/2, h/4, … :func:`convergence_order` fits log e = p log h + log C by least
squares: p is the measured order.  :func:`convergence_study` does all of this
for an ensemble of motions and every method of :data:`quatsym.methods.METHODS`
— the heavy sweep, as a library function, vectorized over samples (its
loops run over motions, methods and levels, i.e. over curve constructions).

The error over the whole span includes the end segments, where every method
uses an end condition that is only first- or second-order; the *interior*
window (default: the middle half of the span) shows the order away from the
ends.  Both are reported.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .measures import rotation_angle
from .methods import METHODS, Curve, Method
from .motions import RotationProduct, key_ladder

Floats = NDArray[np.float64]

#: errors at or below this (rad) count as roundoff: the curve reproduces the motion there.
EXACT = 1e-10

__all__ = [
    "time_errors",
    "shape_errors",
    "convergence_order",
    "ConvergenceStudy",
    "convergence_study",
    "EXACT",
]


def _curve_samples(curve: Curve, t: Floats) -> Floats:
    q = np.asarray(curve(t), dtype=float)
    if q.shape != (t.size, 4):
        raise ValueError(f"curve(t) must return shape ({t.size}, 4) for {t.size} values of t, got {q.shape}")
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def time_errors(curve: Curve, motion: RotationProduct, t: ArrayLike) -> Floats:
    """∠(c(t), q(t)) at each t (N,): the equal-t error of a curve against a single motion.

    >>> from quatsym.methods import METHODS
    >>> m = RotationProduct.steady([1.0, 0, 0, 0], [0, 0, 1.0], 1.0)
    >>> times = np.linspace(0, 2, 5)
    >>> float(time_errors(METHODS["slerp"](m(times), times), m, [0.3, 1.7]).max()) < 1e-14
    True
    """
    ta = np.atleast_1d(np.asarray(t, dtype=float))
    return rotation_angle(_curve_samples(curve, ta), motion(ta))


def shape_errors(curve: Curve, motion: RotationProduct, t: ArrayLike, span: tuple[float, float]) -> Floats:
    """min_τ ∠(c(t), q(τ)) over τ in ``span``, at each t (N,): the shape error, timing factored out.

    Examples
    --------
    A curve that runs along the motion's path at another speed has shape error 0:

    >>> m = RotationProduct.steady([1.0, 0, 0, 0], [0, 0, 1.0], 1.0)
    >>> slow = lambda t: m(np.asarray(t) ** 2 / 2)
    >>> t = np.array([0.5, 1.0, 1.5])
    >>> time_errors(slow, m, t).round(3), bool(shape_errors(slow, m, t, (0.0, 2.0)).max() < 1e-12)
    (array([0.375, 0.5  , 0.375]), True)
    """
    ta = np.atleast_1d(np.asarray(t, dtype=float))
    p = _curve_samples(curve, ta)
    tau = motion.closest_time(p, ta, span)
    return rotation_angle(p, _at(motion, tau))


def _at(motion: RotationProduct, tau: Floats) -> Floats:
    """q(τᵢ) for one time per point (a single motion)."""
    return motion._pointwise(tau).q


def convergence_order(h: ArrayLike, errors: ArrayLike) -> tuple[Floats, Floats]:
    """Least-squares fit log e = p log h + log C over the last axis: (p, C), vectorized over leading axes.

    Raises ``ValueError`` for non-positive or non-finite errors (an error of 0
    has no order: report it as exact instead) or fewer than two spacings.

    Examples
    --------
    >>> h = np.array([0.4, 0.2, 0.1])
    >>> p, C = convergence_order(h, 3 * h**4)
    >>> float(p.round(12)), float(C.round(12))
    (4.0, 3.0)
    >>> convergence_order(h, [1e-3, 0.0, 1e-5])
    Traceback (most recent call last):
    ...
    ValueError: errors must be positive and finite to fit an order (got 0 or NaN at 1 of 3 entries)
    """
    x = np.log(np.asarray(h, dtype=float))
    e = np.asarray(errors, dtype=float)
    if x.ndim != 1 or x.size < 2 or e.shape[-1] != x.size:
        raise ValueError(f"need at least two spacings and errors (..., {x.size}), got h {x.shape}, errors {e.shape}")
    bad = ~(np.isfinite(e) & (e > 0))
    if np.any(bad):
        raise ValueError(
            f"errors must be positive and finite to fit an order (got 0 or NaN at {int(bad.sum())} of {e.size} entries)"
        )
    y = np.log(e)
    xm = x - x.mean()
    p = (y * xm).sum(axis=-1) / (xm**2).sum()
    c = np.exp(y.mean(axis=-1) - p * x.mean())
    return np.asarray(p, dtype=float), np.asarray(c, dtype=float)


@dataclass(frozen=True)
class ConvergenceStudy:
    """Errors of every method on every motion at every spacing (from :func:`convergence_study`).

    Attributes
    ----------
    methods : tuple of str
        The methods' names, in the order of the arrays' first axis.
    spacings : numpy.ndarray, shape (levels,)
        The key spacing h at each level.
    time, shape : numpy.ndarray, shape (methods, motions, levels)
        Max error over the whole span (radians); NaN where the method refused the keys.
    time_interior, shape_interior : numpy.ndarray, shape (methods, motions, levels)
        The same over the interior window.
    refused : dict
        method ↦ list of ``(motion, level, message)``: the keys each method refused.
    window : tuple of float
        ``(lo, hi)``, the interior window.
    """

    methods: tuple[str, ...]
    spacings: Floats
    time: Floats
    shape: Floats
    time_interior: Floats
    shape_interior: Floats
    refused: dict[str, list[tuple[int, int, str]]]
    window: tuple[float, float]

    def orders(self, which: str = "time") -> Floats:
        """Measured order per (method, motion) for ``which`` in time, shape, time_interior, shape_interior.

        NaN where an error is missing (refused keys) or at roundoff level
        (≤ :data:`EXACT` rad at some spacing: the method reproduces the motion, no order to fit).
        """
        e = getattr(self, which)
        out = np.full(e.shape[:2], np.nan)
        ok = np.all(np.isfinite(e) & (e > EXACT), axis=-1)
        if np.any(ok):
            out[ok] = convergence_order(self.spacings, e[ok])[0]
        return out

    def summary(self) -> dict[str, dict[str, float]]:
        """Per method: median orders, and median / 95th percentile / worst time error (degrees).

        The errors are given at the coarsest and the finest level; the orders
        for each error kind (time, shape, and their interior versions).
        """
        out: dict[str, dict[str, float]] = {}
        for m, name in enumerate(self.methods):
            row: dict[str, float] = {}
            for which in ("time", "shape", "time_interior", "shape_interior"):
                row[f"order_{which}"] = float(np.nanmedian(self.orders(which)[m]))
            for level, tag in ((0, "coarse"), (-1, "fine")):
                e = np.degrees(self.time[m, :, level])
                row[f"median_{tag}"] = float(np.nanmedian(e))
                row[f"p95_{tag}"] = float(np.nanpercentile(e, 95))
                row[f"worst_{tag}"] = float(np.nanmax(e))
                s = np.degrees(self.shape[m, :, level])
                row[f"shape_median_{tag}"] = float(np.nanmedian(s))
            out[name] = row
        return out


def convergence_study(
    motions: RotationProduct,
    methods: Mapping[str, Method] | None = None,
    *,
    span: tuple[float, float] = (0.0, 4.0),
    segments: int = 8,
    levels: int = 4,
    samples_per_segment: int = 8,
    window: tuple[float, float] | None = None,
) -> ConvergenceStudy:
    """Time and shape errors of each method on each motion at spacings h = span/(segments·2ˡ).

    Parameters
    ----------
    motions : RotationProduct
        Motions with one batch axis (e.g. :func:`~quatsym.motions.random_motions`).
    methods : dict, optional
        name ↦ method (default :data:`~quatsym.methods.METHODS`).
    span, segments, levels
        As for :func:`~quatsym.motions.key_ladder`.
    samples_per_segment : int
        Error samples per segment of the *finest* level (the same t grid at every level).
    window : (lo, hi), optional
        The interior window (default the middle half of the span).

    Examples
    --------
    >>> from quatsym.motions import random_motions
    >>> from quatsym.methods import METHODS
    >>> study = convergence_study(random_motions(2, seed=0), {"squad": METHODS["squad"]}, levels=3)
    >>> study.time.shape, bool(np.all(study.time[..., 1:] < study.time[..., :-1]))
    ((1, 2, 3), True)
    """
    if not motions.shape or len(motions.shape) != 1:
        raise ValueError(f"motions must have one batch axis (count,), got shape {motions.shape}")
    chosen = dict(METHODS if methods is None else methods)
    lo, hi = float(span[0]), float(span[1])
    w = (lo + (hi - lo) / 4, hi - (hi - lo) / 4) if window is None else (float(window[0]), float(window[1]))
    ladder = key_ladder(motions, (lo, hi), segments, levels)
    t = np.linspace(lo, hi, segments * 2 ** (levels - 1) * samples_per_segment + 1)
    inner = (t >= w[0]) & (t <= w[1])
    count = len(motions)
    shape = (len(chosen), count, levels)
    et, es, eti, esi = (np.full(shape, np.nan) for _ in range(4))
    refused: dict[str, list[tuple[int, int, str]]] = {name: [] for name in chosen}
    truth = motions(t)  # (count, N, 4)
    for j in range(count):
        motion = motions[j]
        samples = np.full((len(chosen), levels, t.size, 4), np.nan)
        for m, (name, method) in enumerate(chosen.items()):
            for level in range(levels):
                try:
                    curve = method(ladder.keys[level][j], ladder.times[level])
                    samples[m, level] = _curve_samples(curve, t)
                except ValueError as err:
                    refused[name].append((j, level, str(err).split("\n")[0][:200]))
        ok = np.all(np.isfinite(samples), axis=(-2, -1))  # (methods, levels)
        p = samples[ok]  # (k, N, 4): one Newton solve for all curves of this motion
        e_time = rotation_angle(p, truth[j])
        tau = motion.closest_time(p, np.broadcast_to(t, p.shape[:-1]), (lo, hi))
        e_shape = rotation_angle(p, _at(motion, tau))
        for array, e, mask in (
            (et, e_time, slice(None)),
            (es, e_shape, slice(None)),
            (eti, e_time, inner),
            (esi, e_shape, inner),
        ):
            block = array[:, j, :]
            block[ok] = e[:, mask].max(axis=-1)
    return ConvergenceStudy(tuple(chosen), ladder.spacings, et, es, eti, esi, refused, w)
