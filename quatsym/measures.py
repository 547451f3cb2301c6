"""Measures of rotation curves sampled segment by segment: angular velocity, acceleration and their jumps.

For comparing interpolating curves ``q(t)`` through keys at ``t = 0, 1, …,
n − 1`` (the calling convention of :class:`quatsym.CircularBlend`, the curves
of :mod:`quatsym.interpolation` and :class:`quatsym.ScipyCurve`).  Each
segment ``[i, i + 1]`` is sampled at ``s = k/m``, ``k = 0 … m``
(:func:`segment_grid`, :func:`sample_segments`): an array of shape
``(..., n − 1, m + 1, 4)``, any leading axes (many key sequences, many
methods) carried along — every function here is vectorized over them, with no
Python loop per sample or per curve.  Only sign-invariant quantities are used
(``q`` and ``−q`` are the same rotation), so scipy's curves are measured like
the S³ curves.  With Δ = 1/m:

* **angular velocity** (body frame, ω = 2 q⁻¹q′) at the midpoints
  ``s = (k + ½)/m``: ``ω_{k+½} = 2 log(±q_k⁻¹ q_{k+1}) / Δ``, the sign chosen
  so that ``Re(±q_k⁻¹ q_{k+1}) ≥ 0`` — second order in Δ, and exact for a
  slerp segment; the differences never cross a knot, so the one-sided values
  at the knots are extrapolated from inside each segment (quadratic,
  ``ω(0⁺) ≈ (15 ω_{½} − 10 ω_{3/2} + 3 ω_{5/2})/8``);
* **angular acceleration** ω′ on the grid points: central differences of
  ω inside the segment, quadratic extrapolation at its ends.  Since the space
  frame ω_s = q ω q̄ has ``ω_s′ = q ω′ q̄``, ``|ω′|`` is the same in both frames;
* per segment: the **energy** ``∫|ω′|² ds`` (trapezoid rule, knots excluded —
  a jump of ω at a knot is measured separately), the **path length** in
  SO(3), ``∫|ω| ds`` (the sum of the rotation angles between consecutive
  samples), the **peak angular speed** ``max |ω|``;
* at the interior knots: the **speed ratio** ``|ω(i⁺)| / |ω(i⁻)|``, the
  **velocity jump** ``|ω(i⁺) − ω(i⁻)|`` and the **turn** ∠(ω(i⁻), ω(i⁺)).

:func:`rotation_angle` is the angle of the rotation between two orientations;
:func:`random_key_walks` draws seeded random key sequences with a given range
of rotation steps, for ensembles.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import numeric
from .interop import distance_up_to_sign
from .interpolation import Curve, _relative_log

Floats = NDArray[np.float64]

__all__ = [
    "segment_grid",
    "sample_segments",
    "rotation_angle",
    "random_key_walks",
    "midpoint_angular_velocity",
    "angular_acceleration",
    "CurveMeasures",
    "curve_measures",
]

#: the fewest intervals per segment (the end extrapolation of ω′ uses 3 inner points).
MIN_INTERVALS = 4


def _positive_int(value: object, name: str, least: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__} {value!r}")
    if value < least:
        raise ValueError(f"{name} must be at least {least}, got {value}")
    return int(value)


def segment_grid(n_keys: int, m: int = 32) -> Floats:
    """t[i, k] = i + k/m for segments i = 0 … n − 2 and k = 0 … m: both ends of every segment.

    Parameters
    ----------
    n_keys : int, ≥ 2
        The number of keys (the curve runs over ``[0, n_keys − 1]``).
    m : int, ≥ 4
        Intervals per segment.

    Returns
    -------
    numpy.ndarray, shape (n_keys − 1, m + 1)
        The parameter values t[i, k].

    Raises
    ------
    TypeError, ValueError
        for a non-integer or too small ``n_keys`` or ``m``.

    Examples
    --------
    >>> segment_grid(3, 4)
    array([[0.  , 0.25, 0.5 , 0.75, 1.  ],
           [1.  , 1.25, 1.5 , 1.75, 2.  ]])
    >>> segment_grid(3, 2)
    Traceback (most recent call last):
    ...
    ValueError: m must be at least 4, got 2
    """
    n_keys = _positive_int(n_keys, "n_keys", 2)
    m = _positive_int(m, "m", MIN_INTERVALS)
    return np.arange(n_keys - 1)[:, None] + np.arange(m + 1)[None, :] / m


def sample_segments(curve: Curve, n_keys: int, m: int = 32) -> Floats:
    """q(t) on :func:`segment_grid`: an array (n_keys − 1, m + 1, 4), segment by segment.

    ``curve`` is any t ↦ q(t) taking an array of t in ``[0, n_keys − 1]``
    (shape (k,) → (k, 4)).  A knot ``t = i`` appears twice (end of segment
    i − 1, start of segment i); both rows are ``curve(i)``, the same point for
    a continuous curve.

    Examples
    --------
    >>> from quatsym.interpolation import SlerpChain
    >>> q = sample_segments(SlerpChain([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]), 3, 4)
    >>> q.shape, bool(np.array_equal(q[0, -1], q[1, 0]))
    ((2, 5, 4), True)
    """
    t = segment_grid(n_keys, m)
    q = np.asarray(curve(t.ravel()), dtype=float)
    if q.shape != (t.size, 4):
        raise ValueError(f"curve(t) must return shape ({t.size}, 4) for {t.size} values of t, got {q.shape}")
    return q.reshape(*t.shape, 4)


def rotation_angle(p: ArrayLike, q: ArrayLike) -> Floats:
    """∠(p, q) = 4 arcsin(d/2), d = min(|p − q|, |p + q|): the angle of the rotation p⁻¹q, in [0, π].

    Sign-invariant (p, −p are the same rotation); the arcsine form keeps small
    angles accurate.  Broadcasts over leading axes; ``ValueError`` unless p and q
    are unit quaternions.

    Examples
    --------
    >>> float(rotation_angle([1, 0, 0, 0], numeric.exp([0, 0, 0.3])))   # exp(φ/2 · z): rotation by φ = 0.6
    0.6
    >>> float(rotation_angle([1, 0, 0, 0], [-1, 0, 0, 0]))
    0.0
    """
    d = distance_up_to_sign(numeric.require_unit(p, "p"), numeric.require_unit(q, "q"))
    return 4 * np.arcsin(np.minimum(d / 2, 1.0))


def random_key_walks(count: int, n_keys: int, step: tuple[float, float], seed: int = 0) -> Floats:
    """Seeded random key sequences qᵢ₊₁ = qᵢ exp(φᵢ aᵢ / 2): rotation steps φᵢ ~ U(step), axes aᵢ uniform.

    q₀ is uniform on S³; each step rotates the body by an angle φᵢ drawn
    uniformly from ``step = (lo, hi)`` (radians) about an axis aᵢ uniform on
    the unit sphere (in the body frame).  So ``rotation_angle(qᵢ, qᵢ₊₁) = φᵢ``
    and ``⟨qᵢ, qᵢ₊₁⟩ = cos(φᵢ/2) > 0``: the keys are sign-consistent.

    Parameters
    ----------
    count : int, ≥ 1
        Number of sequences.
    n_keys : int, ≥ 2
        Keys per sequence.
    step : (float, float)
        ``0 < lo ≤ hi < π``, the range of the rotation angle between keys.
    seed : int
        The seed of the random generator (the same walks for the same seed).

    Returns
    -------
    numpy.ndarray, shape (count, n_keys, 4)
        The key sequences, unit quaternions, scalar first.

    Raises
    ------
    TypeError, ValueError
        for bad counts or a step range outside (0, π).

    Examples
    --------
    >>> keys = random_key_walks(2, 4, (0.5, 0.5), seed=1)
    >>> keys.shape, rotation_angle(keys[:, :-1], keys[:, 1:]).round(12)
    ((2, 4, 4), array([[0.5, 0.5, 0.5],
           [0.5, 0.5, 0.5]]))
    >>> random_key_walks(2, 4, (0.5, 3.2))
    Traceback (most recent call last):
    ...
    ValueError: step must satisfy 0 < lo <= hi < pi, got (0.5, 3.2)
    """
    count = _positive_int(count, "count", 1)
    n_keys = _positive_int(n_keys, "n_keys", 2)
    try:
        lo, hi = (float(x) for x in step)
    except (TypeError, ValueError):
        raise TypeError(f"step must be a pair (lo, hi) of real numbers (radians), got {step!r}") from None
    if not (0 < lo <= hi < np.pi):
        raise ValueError(f"step must satisfy 0 < lo <= hi < pi, got {tuple(step)!r}")
    rng = np.random.default_rng(seed)
    first = rng.standard_normal((count, 4))
    axes = rng.standard_normal((count, n_keys - 1, 3))
    angles = rng.uniform(lo, hi, (count, n_keys - 1))
    first /= np.linalg.norm(first, axis=-1, keepdims=True)
    axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
    steps = numeric.exp(axes * (angles / 2)[..., None])
    keys = np.empty((count, n_keys, 4))
    keys[:, 0] = first
    for i in range(n_keys - 1):  # a loop over the keys of a sequence, vectorized over sequences
        keys[:, i + 1] = numeric.multiply(keys[:, i], steps[:, i])
    return keys


def _require_samples(samples: ArrayLike) -> Floats:
    q = numeric.as_quaternions(samples, "samples")
    if q.ndim < 3 or q.shape[-2] < MIN_INTERVALS + 1:
        raise ValueError(
            "samples must have shape (..., segments, m + 1, 4) with m >= "
            f"{MIN_INTERVALS} (from sample_segments), got {q.shape}"
        )
    return numeric.require_unit(q, "samples")


def midpoint_angular_velocity(samples: ArrayLike) -> Floats:
    """ω_{k+½} = 2 m log(±q_k⁻¹ q_{k+1}): body angular velocity at s = (k + ½)/m, shape (..., segments, m, 3).

    Parameters
    ----------
    samples : array (..., segments, m + 1, 4)
        From :func:`sample_segments` (unit segments in t, so Δ = 1/m).

    Examples
    --------
    >>> from quatsym.interpolation import SlerpChain
    >>> q = sample_segments(SlerpChain([[1, 0, 0, 0], [0, 0, 0, 1]]), 2, 4)
    >>> midpoint_angular_velocity(q)[0].round(12) + 0.0    # a half-turn about z per unit t
    array([[0.        , 0.        , 3.14159265],
           [0.        , 0.        , 3.14159265],
           [0.        , 0.        , 3.14159265],
           [0.        , 0.        , 3.14159265]])
    """
    q = _require_samples(samples)
    m = q.shape[-2] - 1
    return 2 * m * _relative_log(q[..., :-1, :], q[..., 1:, :])


def _knot_values(omega: Floats) -> Floats:
    """One-sided ω at s = 0⁺ and 1⁻ from the first / last three midpoints: shape (..., segments, 2, 3)."""
    start = (15 * omega[..., 0, :] - 10 * omega[..., 1, :] + 3 * omega[..., 2, :]) / 8
    end = (15 * omega[..., -1, :] - 10 * omega[..., -2, :] + 3 * omega[..., -3, :]) / 8
    return np.stack([start, end], axis=-2)


def angular_acceleration(omega: ArrayLike) -> Floats:
    """ω′ on the grid s = k/m, k = 0 … m, from midpoint velocities: shape (..., segments, m + 1, 3).

    Inside: ω′_k = m (ω_{k+½} − ω_{k−½}); at the segment ends the quadratic
    through the three nearest inner values, ω′₀ = 3ω′₁ − 3ω′₂ + ω′₃ (and
    mirrored at k = m), so nothing crosses a knot.

    Parameters
    ----------
    omega : array (..., segments, m, 3)
        From :func:`midpoint_angular_velocity`, m ≥ 4.

    Examples
    --------
    >>> w = np.arange(5.0)[:, None] * np.array([0, 0, 1.0])    # ω = 5s·z at s = (k + ½)/5
    >>> angular_acceleration(w[None])[0, :, 2]
    array([5., 5., 5., 5., 5., 5.])
    """
    w = np.asarray(omega, dtype=float)
    if w.ndim < 2 or w.shape[-1] != 3 or w.shape[-2] < MIN_INTERVALS:
        raise ValueError(f"omega must have shape (..., m, 3) with m >= {MIN_INTERVALS}, got {w.shape}")
    m = w.shape[-2]
    inner = m * (w[..., 1:, :] - w[..., :-1, :])  # k = 1 … m − 1
    start = 3 * inner[..., 0, :] - 3 * inner[..., 1, :] + inner[..., 2, :]
    end = 3 * inner[..., -1, :] - 3 * inner[..., -2, :] + inner[..., -3, :]
    return np.concatenate([start[..., None, :], inner, end[..., None, :]], axis=-2)


@dataclass(frozen=True)
class CurveMeasures:
    """The measures of sampled curves, from :func:`curve_measures`; ``...`` are the samples' leading axes.

    Attributes
    ----------
    omega : (..., segments, m, 3)
        Body angular velocity at the midpoints s = (k + ½)/m.
    knot_omega : (..., segments, 2, 3)
        One-sided ω at the start (s = 0⁺) and end (s = 1⁻) of each segment.
    acceleration : (..., segments, m + 1)
        |ω′| on the grid s = k/m.
    energy : (..., segments)
        ∫₀¹ |ω′|² ds per segment (inside the segment; jumps at knots excluded).
    path_length : (..., segments)
        ∫₀¹ |ω| ds per segment: the rotation angle travelled, in rad.
    peak_speed : (..., segments)
        max |ω| per segment (midpoints and one-sided knot values).
    speed_ratio : (..., segments − 1)
        |ω(i⁺)| / |ω(i⁻)| at the interior knots i = 1 … n − 2 (1 for a C¹ joint).
    velocity_jump : (..., segments − 1)
        |ω(i⁺) − ω(i⁻)| at the interior knots (0 for a C¹ joint).
    turn : (..., segments − 1)
        ∠(ω(i⁻), ω(i⁺)) in rad (0 for a G¹ joint).
    """

    omega: Floats
    knot_omega: Floats
    acceleration: Floats
    energy: Floats
    path_length: Floats
    peak_speed: Floats
    speed_ratio: Floats
    velocity_jump: Floats
    turn: Floats


def curve_measures(samples: ArrayLike) -> CurveMeasures:
    """Angular velocity, acceleration, energy ∫|ω′|², path length ∫|ω|, peak speed and knot jumps of sampled curves.

    See the module docstring for the formulas; all are second order in
    Δ = 1/m (the path length and the velocity of a slerp segment are exact).

    Parameters
    ----------
    samples : array (..., segments, m + 1, 4)
        From :func:`sample_segments` (stack several with ``np.stack``), m ≥ 4,
        unit quaternions; signs may differ between samples.

    Returns
    -------
    CurveMeasures
        The measures, one per sampled curve.

    Raises
    ------
    ValueError
        for a wrong shape, fewer than 4 intervals, non-unit or non-finite samples.

    Examples
    --------
    A slerp chain: constant ω on each segment (no energy), its speed ratio at
    the knot the ratio of the two step angles, 0.6 and 0.3 rad:

    >>> from quatsym.interpolation import SlerpChain
    >>> k1 = numeric.exp([0.3, 0, 0])
    >>> keys = [[1, 0, 0, 0], k1, numeric.multiply(k1, numeric.exp([0, 0.15, 0]))]
    >>> c = curve_measures(sample_segments(SlerpChain(keys), 3, 8))
    >>> c.path_length.round(12), c.energy.round(12), c.speed_ratio.round(12), np.degrees(c.turn).round(9)
    (array([0.6, 0.3]), array([0., 0.]), array([0.5]), array([90.]))
    """
    q = _require_samples(samples)
    omega = midpoint_angular_velocity(q)
    m = omega.shape[-2]
    ends = _knot_values(omega)
    acc = np.linalg.norm(angular_acceleration(omega), axis=-1)
    sq = acc**2
    energy = (sq[..., 1:-1].sum(axis=-1) + (sq[..., 0] + sq[..., -1]) / 2) / m
    speed = np.linalg.norm(omega, axis=-1)
    peak = np.maximum(speed.max(axis=-1), np.linalg.norm(ends, axis=-1).max(axis=-1))
    before, after = ends[..., :-1, 1, :], ends[..., 1:, 0, :]  # ω(i⁻), ω(i⁺) at knots 1 … n − 2
    n_before, n_after = np.linalg.norm(before, axis=-1), np.linalg.norm(after, axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(n_before > 0, n_after / n_before, np.nan)
    turn = np.arctan2(np.linalg.norm(np.cross(before, after), axis=-1), np.sum(before * after, axis=-1))
    return CurveMeasures(
        omega=omega,
        knot_omega=ends,
        acceleration=acc,
        energy=energy,
        path_length=speed.sum(axis=-1) / m,
        peak_speed=peak,
        speed_ratio=ratio,
        velocity_jump=np.linalg.norm(after - before, axis=-1),
        turn=turn,
    )
