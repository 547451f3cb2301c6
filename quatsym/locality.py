"""Locality: how far along the curve a change to one key propagates.

Key j of keys k is turned by a small rotation, kⱼ ← kⱼ exp(½ α a); the curve
is rebuilt and both curves are sampled on every segment.  The *profile* is,
per segment, the largest rotation angle between the two curves divided by α
(so 1 means "moves as much as the key").  Segments are counted by their
distance from the key: segments j − 1 and j touch it (distance 0), j − 2 and
j + 1 are at distance 1, …  The *reach* is the largest distance with a
profile above ``tol`` plus one: 1 for piecewise slerp (only the two segments
at the key move), 2 for Squad and Bézier (their control points use the
neighbours), n − 1 or so for a global interpolating spline (RotationSpline,
the cumulative B-spline), whose profile decays geometrically instead.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import numeric
from .methods import Method

Floats = NDArray[np.float64]

__all__ = ["Locality", "key_locality", "segment_distance"]


def segment_distance(n_keys: int, index: int) -> NDArray[np.intp]:
    """The distance of each segment i = 0 … n − 2 from key ``index``: 0 for the two segments touching it.

    >>> segment_distance(6, 2)
    array([1, 0, 0, 1, 2])
    """
    i = np.arange(n_keys - 1)
    return np.where(i < index - 1, index - 1 - i, np.where(i > index, i - index, 0)).astype(np.intp)


@dataclass(frozen=True)
class Locality:
    """The effect of turning one key (from :func:`key_locality`).

    Attributes
    ----------
    profile : (segments,)
        max angle between old and new curve on each segment, over the key's turn α.
    distance : (segments,)
        Each segment's distance from the key (:func:`segment_distance`).
    reach : int
        1 + the largest distance whose profile exceeds ``tol``.
    """

    profile: Floats
    distance: NDArray[np.intp]
    reach: int


def key_locality(
    method: Method,
    keys: ArrayLike,
    times: ArrayLike,
    index: int,
    *,
    angle: float = 1e-3,
    axis: ArrayLike = (0.0, 0.0, 1.0),
    m: int = 16,
    tol: float = 1e-6,
) -> Locality:
    """Turn key ``index`` by ``angle`` about ``axis`` (body frame) and measure how far the curve changes.

    Examples
    --------
    >>> from quatsym.methods import METHODS
    >>> from quatsym.keysets import stratified_keys
    >>> keys = stratified_keys(count=1, n_keys=9, seed=3).keys[1, 1, 0]
    >>> key_locality(METHODS["slerp"], keys, np.arange(9.0), 4).reach
    1
    >>> key_locality(METHODS["squad"], keys, np.arange(9.0), 4).reach
    2
    """
    k = np.asarray(keys, dtype=float)
    t = np.asarray(times, dtype=float)
    n = k.shape[0]
    if isinstance(index, bool) or not isinstance(index, (int, np.integer)) or not 0 <= index < n:
        raise ValueError(f"index must be a key index in 0 … {n - 1}, got {index!r}")
    if not (np.isfinite(angle) and angle > 0):
        raise ValueError(f"angle must be a positive number of radians, got {angle!r}")
    a = np.asarray(axis, dtype=float)
    moved = k.copy()
    moved[index] = numeric.multiply(k[index], numeric.exp(angle / 2 * a / np.linalg.norm(a)))
    s = np.arange(m + 1) / m
    grid = t[:-1, None] + s[None, :] * np.diff(t)[:, None]
    grid[:, -1] = t[1:]
    before = np.asarray(method(k, t)(grid.ravel())).reshape(n - 1, m + 1, 4)
    after = np.asarray(method(moved, t)(grid.ravel())).reshape(n - 1, m + 1, 4)
    d = np.minimum(np.linalg.norm(before - after, axis=-1), np.linalg.norm(before + after, axis=-1))
    profile = (4 * np.arcsin(np.minimum(d / 2, 1.0))).max(axis=-1) / angle
    dist = segment_distance(n, int(index))
    hit = dist[profile > tol]
    return Locality(profile=profile, distance=dist, reach=int(hit.max()) + 1 if hit.size else 0)
