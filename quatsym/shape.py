"""Shape distance between rotation curves: the closest point on the other curve, timing factored out.

Two curves that trace the same path at different speeds are far apart at
equal t but have shape distance 0.  For sampled curves (points pᵢ, and the
other curve as samples r₀ … r_M joined by great-circle arcs) the distance of
p to the arc from rⱼ to rⱼ₊₁ is the angle to the normalized projection of
±p onto span(rⱼ, rⱼ₊₁) when that projection lies between them, else to the
nearer end.  Against the true curve this is off by at most the arc–curve gap,
about κδ²/8 for samples δ apart on a curve of geodesic curvature κ — so
sample the other curve densely.  Angles are rotation angles (the angle of
p⁻¹q, sign-invariant, in [0, π]).

* :func:`directed_distances` — for every point, its distance to the other curve;
* :func:`shape_distance` — the symmetric (Hausdorff) distance
  max(max_p d(p, B), max_r d(r, A)).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .measures import rotation_angle

Floats = NDArray[np.float64]

__all__ = ["directed_distances", "shape_distance"]

#: points handled at once (bounds the (chunk, M) work arrays).
CHUNK = 256


def _as_samples(x: ArrayLike, name: str) -> Floats:
    a = np.asarray(x, dtype=float)
    if a.ndim != 2 or a.shape[-1] != 4 or a.shape[0] < 1:
        raise ValueError(f"{name} must have shape (N, 4) with N >= 1, got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} contains NaN or infinite values")
    n = np.linalg.norm(a, axis=-1)
    if np.any(np.abs(n - 1) > 1e-6):
        raise ValueError(f"{name} must be unit quaternions (| |q| - 1 | up to {np.max(np.abs(n - 1)):.3g})")
    return a / n[:, None]


def directed_distances(points: ArrayLike, samples: ArrayLike) -> Floats:
    """d(pᵢ, B) for each point: the rotation angle to the nearest point of the arcs through ``samples``.

    Parameters
    ----------
    points : array (N, 4)
        Unit quaternions.
    samples : array (M, 4)
        Consecutive samples of the other curve (signs may differ between samples).

    Returns
    -------
    numpy.ndarray (N,)
        The rotation angle d(pᵢ, B) of each point, in radians.

    Examples
    --------
    A point on the arc between two samples is at distance 0, whatever the timing:

    >>> arc = np.array([[1.0, 0, 0, 0], [np.cos(0.5), 0, 0, np.sin(0.5)]])
    >>> p = np.array([[np.cos(0.2), 0, 0, np.sin(0.2)], [np.cos(0.2), np.sin(0.2), 0, 0]])
    >>> directed_distances(p, arc).round(12)
    array([0. , 0.4])
    """
    p = _as_samples(points, "points")
    r = _as_samples(samples, "samples")
    if r.shape[0] == 1:
        r = np.concatenate([r, r])
    a = r[:-1].copy()
    b = r[1:] * np.where(np.sum(r[1:] * r[:-1], axis=-1) < 0, -1.0, 1.0)[:, None]  # same sign along the arc
    g = np.sum(a * b, axis=-1)  # ⟨a, b⟩
    det = np.maximum(1 - g**2, 1e-300)
    nearest = np.empty((p.shape[0], 4))
    for start in range(0, p.shape[0], CHUNK):  # chunks of points, vectorized over the arcs
        pc = p[start : start + CHUNK]
        pa, pb = pc @ a.T, pc @ b.T  # (chunk, M-1)
        sign = np.where(pa + pb < 0, -1.0, 1.0)
        pa, pb = pa * sign, pb * sign
        alpha = (pa - g * pb) / det
        beta = (pb - g * pa) / det
        inside = (alpha >= 0) & (beta >= 0) & (1 - g > 1e-15)
        proj2 = np.maximum(alpha * pa + beta * pb, 0.0)  # |projection|² = ⟨p, proj⟩
        cos_inside = np.where(inside, np.sqrt(np.minimum(proj2, 1.0)), -1.0)
        best = np.maximum(np.maximum(np.abs(pa), np.abs(pb)), cos_inside)
        j = best.argmax(axis=-1)  # the nearest arc, then its nearest point (accurately, below)
        rows = np.arange(pc.shape[0])
        al, be, ins = alpha[rows, j], beta[rows, j], inside[rows, j]
        x = np.where(ins[:, None], al[:, None] * a[j] + be[:, None] * b[j], 0.0)
        ends = np.where((np.abs(pa[rows, j]) >= np.abs(pb[rows, j]))[:, None], a[j], b[j])
        x = np.where(ins[:, None], x, ends)
        nearest[start : start + CHUNK] = x / np.linalg.norm(x, axis=-1, keepdims=True)
    return rotation_angle(p, nearest)


def shape_distance(a: ArrayLike, b: ArrayLike) -> float:
    """Hausdorff distance max(maxᵢ d(aᵢ, B), maxⱼ d(bⱼ, A)) between two sampled curves, radians.

    Examples
    --------
    The same great-circle arc at two speeds: shape distance 0 (equal-t distance is not).

    >>> s = np.linspace(0, 1, 21)
    >>> fast = np.stack([np.cos(s), 0 * s, 0 * s, np.sin(s)], axis=-1)
    >>> slow = np.stack([np.cos(s**2), 0 * s, 0 * s, np.sin(s**2)], axis=-1)
    >>> shape_distance(fast, slow) < 1e-12
    True
    """
    return float(max(directed_distances(a, b).max(), directed_distances(b, a).max()))
