"""The float twin: quaternion operations on numpy arrays, vectorized.

Quaternions are arrays of shape ``(..., 4)``, **scalar first** ``(w, x, y, z)``;
pure quaternions / vectors of Im H are arrays of shape ``(..., 3)``.  Every
function broadcasts over the leading axes with no Python loop per element, and
follows the same rules as the exact path (:mod:`quatsym.exponential`):

* unit means ``abs(|q| − 1) ≤ UNIT_TOLERANCE`` (1e-9);
* NaN or infinite input raises ``ValueError``;
* ``log`` uses the principal branch θ ∈ [0, π]; ``log(−1)`` raises unless an
  ``axis`` is given;
* ``slerp`` never flips ``q`` to ``−q`` (that is :func:`slerp_shortest`).

Input may be any numbers (:mod:`quatsym.kinds`): float or integer arrays,
nested lists, sympy ``Quaternion`` s and sequences of them, sympy numbers —
converted to floats.  Symbolic input (free symbols) raises ``TypeError``
naming the exact function to use instead (``quatsym.numeric.slerp needs
numbers, but q has the symbols q_w, …: use quatsym.slerp for symbolic
input``).  ``exp`` takes the shapes the exact :func:`quatsym.exp` takes:
quaternions ``(..., 4)`` and pure vectors ``(..., 3)``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .kinds import float_array

#: unit means ``abs(|q| − 1) ≤ UNIT_TOLERANCE`` — the same value as
#: :data:`quatsym.algebra.UNIT_TOLERANCE` (tested), defined here so that the
#: float path does not import the exact algebra (and sympy).
UNIT_TOLERANCE = 1e-9

#: A float array of this module: quaternions (..., 4), vectors (..., 3) or scalars (...).
Floats = NDArray[np.float64]

__all__ = [
    "ANTIPODAL_TOLERANCE",
    "as_quaternions",
    "multiply",
    "conjugate",
    "inverse",
    "norm",
    "normalize",
    "exp",
    "log",
    "power",
    "polar",
    "slerp",
    "slerp_shortest",
    "slerp_weight",
    "slerp_weights",
    "slerp_derivative",
    "require_unit",
    "random_unit_quaternions",
]


#: ``slerp`` refuses (without an ``axis``) when ``|p + q| <= ANTIPODAL_TOLERANCE``.
ANTIPODAL_TOLERANCE = 1e-9


#: The exact function of the same name, for the message refusing symbolic input.
_EXACT_TWIN = {
    "as_quaternions": "quatsym.as_quaternion",
    "multiply": "the product p * q of sympy Quaternions",
    "conjugate": "quatsym.conjugate",
    "inverse": "quatsym.inverse",
    "norm": "quatsym.norm",
    "exp": "quatsym.exp",
    "log": "quatsym.log",
    "power": "quatsym.power",
    "polar": "quatsym.polar",
    "slerp": "quatsym.slerp",
    "slerp_shortest": "quatsym.slerp_shortest",
    "require_unit": "quatsym.require_unit",
}


def _floats(x: ArrayLike, what: str, function: str) -> Floats:
    """``x`` as a finite float array; symbolic input refused naming the exact twin of ``function``."""
    a = float_array(x, what, f"quatsym.numeric.{function}", _EXACT_TWIN.get(function))
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{what} contains NaN or infinite values")
    return a


def _quaternions(q: ArrayLike, what: str, function: str) -> Floats:
    a = _floats(q, what, function)
    if a.ndim == 0 or a.shape[-1] != 4:
        raise ValueError(f"{what} must have shape (..., 4) (scalar first), got {a.shape}")
    return a


def as_quaternions(q: ArrayLike, what: str = "q") -> Floats:
    """``q`` as a float array of shape (..., 4), checked finite.

    Accepts array-likes and sympy Quaternions (or sequences of them) with
    numeric components; symbolic ones raise ``TypeError``.

    Parameters
    ----------
    q : array_like or sympy.Quaternion
        Quaternions (..., 4), scalar first, with numeric components, or sympy
        Quaternions (or sequences of them).
    what : str, optional
        The argument's name, for messages.

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        ``q`` as floats.

    Examples
    --------
    >>> as_quaternions([1, 0, 0, 0])
    array([1., 0., 0., 0.])
    >>> from sympy import Quaternion, Rational
    >>> as_quaternions([Quaternion(1, 0, 0, 0), Quaternion(0, Rational(3, 5), 0, Rational(4, 5))])
    array([[1. , 0. , 0. , 0. ],
           [0. , 0.6, 0. , 0.8]])
    """
    return _quaternions(q, what, "as_quaternions")


def _vectors(v: ArrayLike, what: str, function: str) -> Floats:
    a = _floats(v, what, function)
    if a.ndim == 0 or a.shape[-1] != 3:
        raise ValueError(f"{what} must have shape (..., 3), got {a.shape}")
    return a


def _lengths(a: Floats, keepdims: bool = False) -> Floats:
    """Euclidean lengths along the last axis of a finite array, without overflow or underflow.

    The squares of components beyond about 1e154 (or below 1e-154) overflow (underflow);
    only then are the lengths computed again as m·|a/m| with m the largest |component|.

    >>> _lengths(np.array([[3e200, 4e200], [3e-170, 4e-170], [3., 4.]]))
    array([5.e+200, 5.e-170, 5.e+000])
    """
    with np.errstate(over="ignore", under="ignore"):
        n = np.linalg.norm(a, axis=-1, keepdims=True)
    if a.size == 0 or np.all(np.isfinite(n) & (n > 1e-150)):
        return n if keepdims else n[..., 0]
    m = np.max(np.abs(a), axis=-1, keepdims=True)
    n = m * np.linalg.norm(a / np.where(m > 0, m, 1.0), axis=-1, keepdims=True)
    return n if keepdims else n[..., 0]


def norm(q: ArrayLike) -> Floats:
    """|q| along the last axis.

    Parameters
    ----------
    q : array_like (..., 4)
        Quaternions, scalar first.

    Returns
    -------
    numpy.ndarray, shape (...)
        The lengths |q|.

    Examples
    --------
    >>> norm([[3, 4, 0, 0], [0, 0, 0, 2]])
    array([5., 2.])
    """
    return _lengths(_quaternions(q, "q", "norm"))


def require_unit(q: ArrayLike, what: str = "q") -> Floats:
    """Return ``q`` as an array after checking ``abs(|q| − 1) ≤ UNIT_TOLERANCE``.

    Parameters
    ----------
    q : array_like (..., 4)
        Quaternions, scalar first.
    what : str, optional
        The argument's name, for the message.

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        ``q`` as floats, unchanged.

    Examples
    --------
    >>> require_unit([0.6, 0.8, 0, 0])
    array([0.6, 0.8, 0. , 0. ])
    >>> require_unit([1, 1, 0, 0])
    Traceback (most recent call last):
    ...
    ValueError: q must be unit quaternions (abs(|q| - 1) <= 1e-09); worst |q| = 1.4142135623730951
    >>> require_unit(np.full((2, 3, 4), 0.5) * [[[1], [1], [2]], [[1], [1], [1]]])
    Traceback (most recent call last):
    ...
    ValueError: q must be unit quaternions (abs(|q| - 1) <= 1e-09); worst |q| = 2.0
    """
    return _unit(q, what, "require_unit")


def _unit(q: ArrayLike, what: str, function: str) -> Floats:
    a = _quaternions(q, what, function)
    n = _lengths(a)
    error = np.abs(n - 1.0)
    if np.any(error > UNIT_TOLERANCE):
        worst = float(np.ravel(n)[np.argmax(error)])  # argmax indexes the flattened array
        raise ValueError(
            f"{what} must be unit quaternions (abs(|{what}| - 1) <= {UNIT_TOLERANCE:g}); "
            f"worst |{what}| = {worst!r}"
        )
    return a


def normalize(q: ArrayLike) -> Floats:
    """q / |q|; raises ``ValueError`` for q = 0.

    Parameters
    ----------
    q : array_like (..., 4)
        Nonzero quaternions, scalar first.

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        The unit quaternions q / |q|.

    Examples
    --------
    >>> normalize([0, 0, 3, 4])
    array([0. , 0. , 0.6, 0.8])
    """
    a = _quaternions(q, "q", "normalize")
    n = _lengths(a, keepdims=True)
    if np.any(n == 0):
        raise ValueError("cannot normalize the zero quaternion")
    return a / n


def multiply(p: ArrayLike, q: ArrayLike) -> Floats:
    """Hamilton product p q, broadcasting over leading axes.

    Parameters
    ----------
    p, q : array_like (..., 4)
        Quaternions, scalar first; their leading axes broadcast.

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        The product p q.

    Examples
    --------
    >>> multiply([0, 1, 0, 0], [0, 0, 1, 0])   # i j = k
    array([0., 0., 0., 1.])
    """
    p = _quaternions(p, "p", "multiply")
    q = _quaternions(q, "q", "multiply")
    pw, px, py, pz = np.moveaxis(p, -1, 0)
    qw, qx, qy, qz = np.moveaxis(q, -1, 0)
    return np.stack(
        [
            pw * qw - px * qx - py * qy - pz * qz,
            pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx,
            pw * qz + px * qy - py * qx + pz * qw,
        ],
        axis=-1,
    )


def conjugate(q: ArrayLike) -> Floats:
    """q̄ = (w, −x, −y, −z).

    Parameters
    ----------
    q : array_like (..., 4)
        Quaternions, scalar first.

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        The conjugates q̄.

    Examples
    --------
    >>> conjugate([1, 2, 3, 4])
    array([ 1., -2., -3., -4.])
    """
    a = _quaternions(q, "q", "conjugate").copy()
    a[..., 1:] *= -1
    return a


def inverse(q: ArrayLike) -> Floats:
    """q⁻¹ = q̄ / |q|²; raises ``ValueError`` for q = 0.

    Parameters
    ----------
    q : array_like (..., 4)
        Nonzero quaternions, scalar first.

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        The inverses q⁻¹.

    Examples
    --------
    >>> inverse([0, 2, 0, 0])
    array([ 0. , -0.5, -0. , -0. ])
    """
    a = _quaternions(q, "q", "inverse")
    with np.errstate(over="ignore", under="ignore"):
        n2 = np.sum(a * a, axis=-1, keepdims=True)
    if np.all(np.isfinite(n2) & (n2 > 1e-300)):
        return conjugate(a) / n2
    n = _lengths(a, keepdims=True)  # |q|² over- or underflows long before q⁻¹ does
    if np.any(n == 0):
        raise ValueError("the zero quaternion has no inverse")
    with np.errstate(over="ignore", under="ignore"):
        inv = conjugate(a) / n / n
    if not np.all(np.isfinite(inv)):
        raise ValueError("q⁻¹ overflows: |q| is too small for floats")
    return inv


def _sinc(r: Floats) -> Floats:
    """sin(r)/r with the removable singularity filled (numpy's sinc is sin(πx)/(πx))."""
    return np.sinc(r / np.pi)


def exp(w: ArrayLike) -> Floats:
    """exp(w) = e^{Re w} (cos|Im w| + sin|Im w| · Im w/|Im w|), returned as (..., 4).

    ``w`` takes the shapes :func:`quatsym.exp` takes: quaternions ``(..., 4)``
    (scalar first), or pure quaternions given as vectors ``(..., 3)`` (then
    ``e^{Re w} = 1`` and this is ``cos θ + sin θ v`` for ``w = θv``).
    ``exp(0) = 1`` exactly.

    Parameters
    ----------
    w : array_like (..., 4) or (..., 3)
        Quaternions (scalar first), or pure quaternions given as vectors.

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        exp(w).

    Raises
    ------
    ValueError
        for a last axis other than 3 or 4, NaN/inf, or ``Re w`` so large that
        ``e^{Re w}`` overflows.

    Examples
    --------
    >>> exp([0, 0, 0])
    array([1., 0., 0., 0.])
    >>> np.round(exp([np.pi / 2, 0, 0]), 12)
    array([0., 1., 0., 0.])
    >>> np.round(exp([np.log(2), 0, 0, np.pi / 2]), 12)    # 2 (cos π/2 + sin π/2 k)
    array([0., 0., 0., 2.])
    """
    a = _floats(w, "w", "exp")
    if a.ndim == 0 or a.shape[-1] not in (3, 4):
        raise ValueError(
            f"w must have shape (..., 4) (a quaternion, scalar first) or (..., 3) (a pure one), got {a.shape}"
        )
    if a.shape[-1] == 4:
        with np.errstate(over="ignore"):
            scale = np.exp(a[..., :1])
        if not np.all(np.isfinite(scale)):
            raise ValueError(f"exp(w) overflows: Re w = {float(np.max(a[..., 0]))!r} is too large for floats")
        return scale * _pure_exp(a[..., 1:])
    return _pure_exp(a)


def _pure_exp(v: Floats) -> Floats:
    """cos|v| + sin|v| v/|v| for vectors (..., 3), with exp(0) = 1 exactly."""
    if not np.all(np.isfinite(v)):  # e.g. t · log q in power() for a huge t
        raise ValueError("exp(w): Im w is not finite (too large for floats)")
    r = _lengths(v)
    return np.concatenate([np.cos(r)[..., None], _sinc(r)[..., None] * v], axis=-1)


def polar(theta: ArrayLike, v: ArrayLike) -> Floats:
    """cos θ + sin θ v for unit vectors v (..., 3) and angles θ (...), broadcasting; (..., 4).

    The float twin of :func:`quatsym.polar`: ``v`` must be unit (within
    ``UNIT_TOLERANCE``).

    Parameters
    ----------
    theta : array_like (...)
        The angles θ.
    v : array_like (..., 3)
        Unit vectors; broadcast against ``theta``.

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        cos θ + sin θ v.

    Examples
    --------
    >>> np.round(polar(np.pi / 3, [0, 0, 1]), 12)
    array([0.5      , 0.       , 0.       , 0.8660254])
    >>> polar([0.0, np.pi], [1, 0, 0]).round(12) + 0.0
    array([[ 1.,  0.,  0.,  0.],
           [-1.,  0.,  0.,  0.]])
    >>> polar(1.0, [1, 1, 0])
    Traceback (most recent call last):
    ...
    ValueError: v must be unit vectors (abs(|v| - 1) <= 1e-09); worst |v| = 1.4142135623730951
    """
    th = _floats(theta, "theta", "polar")
    u = _vectors(v, "v", "polar")
    n = np.linalg.norm(u, axis=-1)
    error = np.abs(n - 1.0)
    if np.any(error > UNIT_TOLERANCE):
        raise ValueError(
            f"v must be unit vectors (abs(|v| - 1) <= {UNIT_TOLERANCE:g}); "
            f"worst |v| = {float(np.ravel(n)[np.argmax(error)])!r}"
        )
    return np.concatenate([np.cos(th)[..., None] + 0 * u[..., :1], np.sin(th)[..., None] * u], axis=-1)


def log(q: ArrayLike, *, axis: ArrayLike | None = None) -> Floats:
    """log q = θ v with θ = atan2(|Im q|, Re q) ∈ [0, π]; returns (..., 3) vectors.

    ``log(1) = 0``.  For q = −1 (vector part exactly zero, Re q < 0) the
    logarithm is not unique: ``ValueError`` unless ``axis`` (a unit 3-vector)
    is given, then ``π·axis``.

    Parameters
    ----------
    q : array_like (..., 4)
        Unit quaternions, scalar first.
    axis : array_like (3,), optional
        A unit 3-vector, used only for q = −1: then log(−1) = π·axis.

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        The vectors θ v (pure quaternions).

    Examples
    --------
    >>> log([1, 0, 0, 0])
    array([0., 0., 0.])
    >>> log([0, 0, 1, 0])
    array([0.        , 1.57079633, 0.        ])
    >>> log([-1, 0, 0, 0], axis=[1, 0, 0])
    array([3.14159265, 0.        , 0.        ])
    """
    a = _unit(q, "q", "log")
    w = a[..., 0]
    v = a[..., 1:]
    # |Im q| and the axis from v / max|vᵢ|: squaring a tiny (subnormal) vector
    # part directly would lose its digits and give an axis of the wrong length.
    m = np.max(np.abs(v), axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        u = v / np.where(m > 0, m, 1.0)[..., None]
    n = np.linalg.norm(u, axis=-1)
    s = m * n
    theta = np.arctan2(s, w)
    antipodal = (m == 0) & (w < 0)
    factor = np.where(m > 0, theta / np.where(m > 0, n, 1.0), 0.0)
    out = factor[..., None] * u
    if np.any(antipodal):
        if axis is None:
            raise ValueError(
                "log(-1) is not unique: every pi*v with |v| = 1 is a logarithm; "
                "pass axis=v to choose one"
            )
        ax = _vectors(axis, "axis", "log")
        if np.any(np.abs(np.linalg.norm(ax, axis=-1) - 1) > UNIT_TOLERANCE):
            raise ValueError("axis must be a unit 3-vector")
        out = np.where(antipodal[..., None], np.pi * ax, out)
    return out


def power(q: ArrayLike, t: ArrayLike, *, axis: ArrayLike | None = None) -> Floats:
    """qᵗ = exp(t log q), broadcasting q (..., 4) against real t (...).

    Parameters
    ----------
    q : array_like (..., 4)
        Unit quaternions, scalar first.
    t : array_like (...)
        Real exponents; broadcast against the leading axes of ``q``.
    axis : array_like (3,), optional
        As for :func:`log` (needed only for q = −1).

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        qᵗ.

    Examples
    --------
    >>> power([0, 0, 0, 1], 0.5)
    array([0.70710678, 0.        , 0.        , 0.70710678])
    """
    ta = _floats(t, "t", "power")
    with np.errstate(over="ignore"):  # an infinite t · log q is refused by _pure_exp
        w = ta[..., None] * log(q, axis=axis)
    return _pure_exp(w)


def slerp(p: ArrayLike, q: ArrayLike, t: ArrayLike, *, axis: ArrayLike | None = None) -> Floats:
    r"""Slerp(p, q; t) = p (p⁻¹ q)ᵗ, broadcasting; no flip to the shorter arc.

    For unit :math:`p, q` at angle :math:`\Omega = \angle(p, q) \in [0, \pi)` this is the sine form

    .. math::

        \operatorname{Slerp}(p, q; t) = \frac{\sin((1 - t)\Omega)\, p + \sin(t\Omega)\, q}{\sin\Omega}
        = (1 - t)\frac{\operatorname{sinc}((1 - t)\Omega)}{\operatorname{sinc}\Omega}\, p
        + t\,\frac{\operatorname{sinc}(t\Omega)}{\operatorname{sinc}\Omega}\, q,

    evaluated in the second form so that :math:`p = q`
    (:math:`\Omega = 0`) needs no special case;
    :math:`\Omega = 2\operatorname{atan2}(\lvert p - q\rvert, \lvert p + q\rvert)` is accurate
    at both ends.  For q = −p (Ω = π; in floats |p + q| ≤
    :data:`ANTIPODAL_TOLERANCE`) the arc is not unique: ``ValueError`` unless
    ``axis`` (a unit 3-vector) is given, then the product form p·exp(tπ·axis)
    is used, as in :func:`log`.

    Parameters
    ----------
    p, q : array_like (..., 4)
        Unit quaternions, scalar first.
    t : array_like (...)
        The parameter (t = 0 gives p, t = 1 gives q); all three broadcast.
    axis : array_like (3,), optional
        A unit 3-vector, used only where q = −p (as in :func:`log`).

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        Slerp(p, q; t).

    Examples
    --------
    >>> slerp([1, 0, 0, 0], [0, 0, 1, 0], 0.5)
    array([0.70710678, 0.        , 0.70710678, 0.        ])
    >>> slerp([1, 0, 0, 0], [-1, 0, 0, 0], 0.5, axis=[0, 0, 1])
    array([6.123234e-17, 0.000000e+00, 0.000000e+00, 1.000000e+00])
    """
    pa = _unit(p, "p", "slerp")
    qa = _unit(q, "q", "slerp")
    ta = _floats(t, "t", "slerp")
    return _slerp_unit(pa, qa, ta, axis=axis)


def _slerp_unit(p: Floats, q: Floats, t: Floats, *, axis: ArrayLike | None = None) -> Floats:
    """The arithmetic of :func:`slerp` for inputs already known to be finite and unit."""
    d = np.linalg.norm(p - q, axis=-1)
    e = np.linalg.norm(p + q, axis=-1)
    omega = 2.0 * np.arctan2(d, e)
    # Within ANTIPODAL_TOLERANCE of q = −p the arc is not unique and the
    # weights 1/sin Ω amplify rounding beyond any use: refuse, or use the axis.
    antipodal = e <= ANTIPODAL_TOLERANCE
    if np.any(antipodal):
        if axis is None:
            raise ValueError(
                "slerp between antipodal points (|p + q| <= "
                f"{ANTIPODAL_TOLERANCE:g}) has no unique arc (p^-1 q = -1, whose log is not unique); "
                "pass axis=v to choose one"
            )
        step = power(multiply(conjugate(p), q), t, axis=axis)
        return np.where(antipodal[..., None], multiply(p, step), _slerp_unit(p, np.where(
            antipodal[..., None], p, q), t))
    a, b = slerp_weights(omega, t)
    out = a[..., None] * p + b[..., None] * q
    # Near Ω = π the weights grow like 1/sin Ω and so does the rounding in |out|;
    # the exact result is unit, so restore the norm (the direction is unchanged).
    return out / np.linalg.norm(out, axis=-1, keepdims=True)


def slerp_weights(omega: ArrayLike, t: ArrayLike) -> tuple[Floats, Floats]:
    """The weights (a, b) of Slerp(p, q; t) = a p + b q for unit p, q at angle Ω ∈ [0, π).

    a = sin((1−t)Ω)/sin Ω, b = sin(tΩ)/sin Ω; Ω = 0 gives the limit (1 − t, t)
    with no 0/0.  This is the one place the slerp
    formula lives; callers that know ⟨p, q⟩ another way (e.g. the circular
    blend) use it directly.

    Parameters
    ----------
    omega : array_like
        Angles Ω = ∠(p, q) in [0, π).
    t : array_like
        The parameter; broadcast against ``omega``.

    Returns
    -------
    (a, b) : tuple of numpy.ndarray
        The weights of p and of q.

    Examples
    --------
    >>> a, b = slerp_weights(np.array([np.pi / 2, 0.0]), np.array([0.5, 0.25]))
    >>> a, b
    (array([0.70710678, 0.75      ]), array([0.70710678, 0.25      ]))
    """
    om = np.asarray(omega, dtype=float)
    ta = np.asarray(t, dtype=float)
    sin_omega = np.sin(om)
    nonzero = sin_omega > 0
    safe = np.where(nonzero, sin_omega, 1.0)
    # sin(cΩ)/sin Ω is accurate for tiny Ω > 0 too (a ratio of two small sines).
    a = np.where(nonzero, np.sin((1.0 - ta) * om) / safe, 1.0 - ta)
    b = np.where(nonzero, np.sin(ta * om) / safe, ta)
    return a, b


def slerp_weight(c: ArrayLike, omega: ArrayLike) -> Floats:
    """sin(cΩ)/sin Ω = c·sinc(cΩ)/sinc(Ω), with value c at Ω = 0 (no 0/0).

    Parameters
    ----------
    c : array_like
        The weight's parameter (t or 1 − t).
    omega : array_like
        Angles Ω in [0, π); broadcast against ``c``.

    Returns
    -------
    numpy.ndarray
        sin(cΩ)/sin Ω.

    Examples
    --------
    >>> round(float(slerp_weight(0.5, np.pi / 2)), 15)
    0.707106781186548
    >>> float(slerp_weight(0.3, 0.0))
    0.3
    """
    ca = np.asarray(c, dtype=float)
    om = np.asarray(omega, dtype=float)
    return ca * _sinc(ca * om) / _sinc(om)


def slerp_shortest(p: ArrayLike, q: ArrayLike, t: ArrayLike) -> Floats:
    """Slerp from p to whichever of ±q is nearer (rotation-style shortest path).

    Parameters
    ----------
    p, q : array_like (..., 4)
        Unit quaternions, scalar first.
    t : array_like (...)
        The parameter; all three broadcast.

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        Slerp(p, ±q; t), the sign making ⟨p, ±q⟩ ≥ 0.

    Examples
    --------
    >>> slerp_shortest([1, 0, 0, 0], [-1, 0, 0, 0], 1.0)
    array([1., 0., 0., 0.])
    """
    pa = _unit(p, "p", "slerp_shortest")
    qa = _unit(q, "q", "slerp_shortest")
    ta = _floats(t, "t", "slerp_shortest")
    sign = np.where(np.sum(pa * qa, axis=-1) < 0, -1.0, 1.0)[..., None]
    return _slerp_unit(pa, sign * qa, ta)


def random_unit_quaternions(n: int, seed: int = 0) -> Floats:
    """``n`` Haar-random unit quaternions (seeded), shape (n, 4).

    Parameters
    ----------
    n : int
        How many.
    seed : int, optional
        The seed of the random generator.

    Returns
    -------
    numpy.ndarray, shape (n, 4)
        Unit quaternions, scalar first.

    Examples
    --------
    >>> random_unit_quaternions(2, seed=1).shape
    (2, 4)
    """
    x = np.random.default_rng(seed).standard_normal((n, 4))
    return x / np.linalg.norm(x, axis=1, keepdims=True)


def slerp_derivative(
    p: Floats, dp: Floats, q: Floats, dq: Floats, c: ArrayLike, dc: ArrayLike
) -> tuple[Floats, Floats]:
    """(Slerp(p, q; c), d/dx Slerp(p, q; c)) for p(x), q(x) on S³ and c(x), by the chain rule.

    With Ω = ∠(p, q) and f(c, Ω) = sin(cΩ)/sin Ω, Slerp = f(1−c) p + f(c) q and

        d Slerp = f(1−c) p′ + f(c) q′ + c′ (∂_c f(c) q − ∂_c f(1−c) p)
                  + Ω′ (∂_Ω f(1−c) p + ∂_Ω f(c) q),

    Ω′ = (p − q)·(p′ − q′) / (|p − q| cos(Ω/2)) (0 where p = q, where
    ∂_Ω f = 0).  Arrays (m, 4) and (m,); p, q unit, not antipodal (the caller
    guarantees it).  The value is normalized; the derivative is the one of the
    exact formula.

    Parameters
    ----------
    p, q : numpy.ndarray, shape (m, 4)
        The end points p(x), q(x), unit, not antipodal.
    dp, dq : numpy.ndarray, shape (m, 4)
        Their derivatives p′(x), q′(x).
    c, dc : array_like (m,)
        The parameter c(x) and its derivative c′(x).

    Returns
    -------
    (value, derivative) : tuple of numpy.ndarray, shape (m, 4)
        Slerp(p, q; c) and its derivative in x.

    Examples
    --------
    >>> p, q, z = np.array([[1., 0, 0, 0]]), np.array([[0., 1, 0, 0]]), np.zeros((1, 4))
    >>> value, d = slerp_derivative(p, z, q, z, np.array([0.5]), np.array([1.0]))
    >>> bool(np.allclose(d, [[-np.pi / 4 * 2 ** 0.5, np.pi / 4 * 2 ** 0.5, 0, 0]]))
    True
    """
    c = np.asarray(c, dtype=float)
    dc = np.asarray(dc, dtype=float)
    diff, summ = p - q, p + q
    nd = np.sqrt(np.einsum("...c,...c->...", diff, diff))
    ns = np.sqrt(np.einsum("...c,...c->...", summ, summ))
    om = 2 * np.arctan2(nd, ns)
    with np.errstate(invalid="ignore", divide="ignore"):
        dom = np.where(nd > 0, np.einsum("...c,...c->...", diff, dp - dq) / (nd * ns / 2), 0.0)
    c0 = 1 - c
    # the trigonometry once: sin/cos of Ω, cΩ and (1 − c)Ω serve f, ∂_c f and ∂_Ω f of both weights
    so, co = np.sin(om), np.cos(om)
    s1, k1 = np.sin(c * om), np.cos(c * om)
    s0, k0 = np.sin(c0 * om), np.cos(c0 * om)
    zero = so == 0
    inv = 1.0 / np.where(zero, 1.0, so)
    f1 = np.where(zero, c, s1 * inv)
    f0 = np.where(zero, c0, s0 * inv)
    om_inv = np.where(zero, 1.0, om * inv)  # Ω / sin Ω
    fc1, fc0 = k1 * om_inv, k0 * om_inv
    inv2 = inv * inv
    fo1 = (c * k1 * so - s1 * co) * inv2
    fo0 = (c0 * k0 * so - s0 * co) * inv2
    small = om < 1e-2
    if small.any():  # two-term series (no cancellation)
        oms = om[small]
        for fo, cc in ((fo1, c), (fo0, c0)):
            cs = cc[small] if np.ndim(cc) else cc
            fo[small] = cs * ((1 - cs**2) * oms / 3 + 4 * (7 / 360 - cs**2 / 36 + cs**4 / 120) * oms**3)
    value = f0[..., None] * p + f1[..., None] * q
    value = value / np.sqrt(np.einsum("...c,...c->...", value, value))[..., None]
    d = (
        f0[..., None] * dp
        + f1[..., None] * dq
        + (dc * fc1)[..., None] * q
        - (dc * fc0)[..., None] * p
        + (fo0[..., None] * p + fo1[..., None] * q) * dom[..., None]
    )
    return value, d


def slerp_second_derivative(
    p: Floats,
    dp: Floats,
    ddp: Floats,
    q: Floats,
    dq: Floats,
    ddq: Floats,
    c: Floats,
    dc: ArrayLike = 1.0,
    ddc: ArrayLike = 0.0,
) -> tuple[Floats, Floats, Floats]:
    """(B, B′, B″) of B = Slerp(p, q; c) for p(x), q(x) on S³ and c(x) (default c = x: c′ = 1, c″ = 0).

    Written with u = Ω² (the weights f(c, Ω) = sin(cΩ)/sin Ω are even in Ω,
    so H(c, u) = f(c, √u) is smooth at u = 0, the knots, where p = q):

        B = H(1−c) p + H(c) q,   g(c) = H(c, u(x)),
        g′ = H_c c′ + H_u u′,   g″ = H_cc c′² + 2 H_cu c′u′ + H_uu u′² + H_c c″ + H_u u″
        (for the first weight, c → 1 − c),

    and u = U(y), y = |p − q|², U′ = Ω/sin Ω, U″ = (sin Ω − Ω cos Ω)/(2 sin³ Ω);
    two-term series below Ω = 1e-2.  Arrays (m, 4), c (m,).

    >>> p, q, z = np.array([[1., 0, 0, 0]]), np.array([[0., 1, 0, 0]]), np.zeros((1, 4))
    >>> B, d1, d2 = slerp_second_derivative(p, z, z, q, z, z, np.array([0.5]))
    >>> bool(np.allclose(d2, -(np.pi / 2) ** 2 * B))
    True
    """
    c = np.asarray(c, dtype=float)
    diff = p - q
    ddiff, dddiff = dp - dq, ddp - ddq
    y = np.einsum("...c,...c->...", diff, diff)
    summ = p + q
    om = 2 * np.arctan2(np.sqrt(y), np.sqrt(np.einsum("...c,...c->...", summ, summ)))
    dy = 2 * np.einsum("...c,...c->...", diff, ddiff)
    ddy = 2 * np.einsum("...c,...c->...", ddiff, ddiff) + 2 * np.einsum("...c,...c->...", diff, dddiff)
    so, co = np.sin(om), np.cos(om)
    small = om < 1e-2
    safe_s = np.where(small, 1.0, so)
    safe_o = np.where(small, 1.0, om)
    u1 = np.where(small, 1 + om**2 / 6, om / safe_s)  # U′ = Ω / sin Ω
    u2 = np.where(small, 1 / 6 + om**2 / 15, (so - om * co) / (2 * safe_s**3))  # U″
    du = u1 * dy
    ddu = u2 * dy**2 + u1 * ddy
    u = om**2

    def parts(cc: Floats) -> tuple[Floats, Floats, Floats, Floats, Floats, Floats]:
        """H, H_c, H_cc, H_u, H_cu, H_uu at (cc, u)."""
        sc, kc = np.sin(cc * om), np.cos(cc * om)
        h = np.where(small, cc * (1 + (1 - cc**2) * u / 6), sc / safe_s)
        hc = np.where(small, 1 + (1 - 3 * cc**2) * u / 6, om * kc / safe_s)
        hcc = -u * h
        k2 = cc**4 / 120 - cc**2 / 36 + 7 / 360
        # G_Ω, G_ΩΩ, G_cΩ (direct, Ω ≥ 1e-2), then H_u = G_Ω/(2Ω), H_cu = G_cΩ/(2Ω),
        # H_uu = (G_ΩΩ − G_Ω/Ω)/(4Ω²)
        g_o = (cc * kc * safe_s - sc * co) / safe_s**2
        g_oo = (1 - cc**2) * sc / safe_s - 2 * co * (cc * kc * safe_s - sc * co) / safe_s**3
        g_co = ((kc - cc * om * sc) * safe_s - om * kc * co) / safe_s**2
        hu = np.where(small, cc * ((1 - cc**2) / 6 + 2 * k2 * u), g_o / (2 * safe_o))
        hcu = np.where(small, (1 - 3 * cc**2) / 6 + 2 * u * (cc**4 / 24 - cc**2 / 12 + 7 / 360),
                       g_co / (2 * safe_o))
        huu = np.where(small, 2 * cc * k2, (g_oo - g_o / safe_o) / (4 * safe_o**2))
        return h, hc, hcc, hu, hcu, huu

    h0, hc0, hcc0, hu0, hcu0, huu0 = parts(1 - c)
    h1, hc1, hcc1, hu1, hcu1, huu1 = parts(c)
    g0, g1 = h0, h1
    c1, cc1 = np.asarray(dc, dtype=float), np.asarray(ddc, dtype=float)
    dg0 = -hc0 * c1 + hu0 * du
    dg1 = hc1 * c1 + hu1 * du
    ddg0 = hcc0 * c1**2 - 2 * hcu0 * c1 * du + huu0 * du**2 - hc0 * cc1 + hu0 * ddu
    ddg1 = hcc1 * c1**2 + 2 * hcu1 * c1 * du + huu1 * du**2 + hc1 * cc1 + hu1 * ddu
    def e(a: Floats) -> Floats:
        return a[..., None]

    value = e(g0) * p + e(g1) * q
    d1 = e(dg0) * p + e(g0) * dp + e(dg1) * q + e(g1) * dq
    d2 = e(ddg0) * p + 2 * e(dg0) * dp + e(g0) * ddp + e(ddg1) * q + 2 * e(dg1) * dq + e(g1) * ddq
    return value, d1, d2
