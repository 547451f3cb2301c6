"""Spherical linear interpolation on S³ (exact / symbolic path).

``slerp(p, q, t) = p (p⁻¹ q)ᵗ``.  On S³ the points ``q`` and ``−q`` are
different: :func:`slerp` never flips ``q`` to take the shorter arc.  The
rotation-style variant that does (because ``q`` and ``−q`` are the same
rotation) is :func:`slerp_shortest`.  The float twins are
:func:`quatsym.numeric.slerp` and :func:`quatsym.numeric.slerp_shortest`.

Interpolating curves through keys q₀ … qₙ₋₁ (float path, vectorized over t,
built only from :func:`quatsym.numeric.slerp`, ``log``, ``exp`` and
``multiply``), all with the calling convention of
:class:`quatsym.CircularBlend`: keys parsed once by
:func:`quatsym.keys.parse_keys` (arrays of any float dtype, sympy numbers, a
scipy ``Rotation``), the parameter ``t`` runs over the key times ``[t₀,
tₙ₋₁]`` (``times=``, default ``0 … n − 1``) with ``q(tᵢ) = qᵢ``; a float
``t`` gives shape (4,), an array (m,) gives (m, 4); non-finite ``t`` or ``t``
outside the domain by more than ``END_ULPS`` = 64 ulps raises ``ValueError``
(``extrapolate="clamp"`` holds the end keys instead).  Each curve has
``domain``, ``derivative`` (dq/dt), ``angular_velocity(t, frame)`` and
``angular_acceleration(t, frame)``, all analytic (``angular_acceleration_of``
is the finite-difference reference they are tested against):

* :class:`SlerpChain` — piecewise slerp (C⁰ at the keys);
* :class:`Squad` — Shoemake's spherical quadrangle interpolation (C¹);
* :class:`BezierS3` — cubic Bézier on S³ by de Casteljau with slerp,
  Shoemake's (1985) control points (C¹).

By default none of them flips a key to −qᵢ: on S³ the keys are taken as
given.  ``shortest_path=True`` (scipy's behaviour for rotations) first flips
signs so that ⟨qᵢ, qᵢ₊₁⟩ ≥ 0 (:func:`shortest_path_keys`, the same as
:func:`quatsym.interop.sign_consistent`); ``scalar_first=False`` declares the
keys ``(x, y, z, w)`` (scipy's order) instead of ``(w, x, y, z)``.
Consecutive keys ``q, −q`` (the same rotation) are refused unless
``shortest_path=True`` turns them into a repeated key (a pause).  Curve diagnostics:
:func:`body_angular_velocity` (ω = 2 q⁻¹ q′ by finite differences, for any curve,
invariant under q → −q) and :func:`knot_continuity` (tangent-angle jump,
speed ratio and acceleration jump at the knots).
"""

from __future__ import annotations

import numbers
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, TypeAlias

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import numeric

if TYPE_CHECKING:
    import sympy
    from sympy.algebras.quaternion import Quaternion

    from .algebra import components, conjugate, dot, is_numeric, require_unit
    from .exponential import power
else:  # sympy and the exact algebra are imported on first exact use (the float curves need neither)
    from ._lazy import Quaternion, lazy_function, sympy

    components = lazy_function("quatsym.algebra", "components")
    conjugate = lazy_function("quatsym.algebra", "conjugate")
    dot = lazy_function("quatsym.algebra", "dot")
    is_numeric = lazy_function("quatsym.algebra", "is_numeric")
    require_unit = lazy_function("quatsym.algebra", "require_unit")
    power = lazy_function("quatsym.exponential", "power")
from .kinds import (
    QuaternionLike,
    Scalar,
    VectorLike,
    float_array,
    require_exact_or_symbolic,
    require_flag,
    require_single_parameter,
)

#: A curve t ↦ q(t): a float t gives shape (4,), an array (m,) gives (m, 4).
Curve: TypeAlias = Callable[[Any], NDArray[np.float64]]

__all__ = [
    "slerp",
    "slerp_shortest",
    "as_keys",
    "as_parameter",
    "shortest_path_keys",
    "SlerpChain",
    "Squad",
    "BezierS3",
    "body_angular_velocity",
    "KnotContinuity",
    "knot_continuity",
]


def slerp(p: QuaternionLike, q: QuaternionLike, t: Scalar, *, axis: VectorLike | None = None) -> Quaternion:
    r"""Slerp(p, q; t) = p (p⁻¹ q)ᵗ, the great-circle arc from p (t = 0) to q (t = 1).

    .. math::

        \operatorname{Slerp}(p, q; t) = p\,(p^{-1} q)^t, \qquad
        \operatorname{Slerp}(p, q; 0) = p, \quad \operatorname{Slerp}(p, q; 1) = q.

    :math:`p` and :math:`q` are unit quaternions (numeric input is checked).  For
    :math:`q = -p` the arc is not unique; pass ``axis`` (a unit 3-vector, used as
    in :func:`quatsym.log` for :math:`p^{-1}q = -1`) to choose one.

    Exact and symbolic input only: float input or an array of ``t`` raises
    ``TypeError`` (use :func:`quatsym.numeric.slerp`).

    Examples
    --------
    >>> t = sympy.Symbol('t', real=True)
    >>> slerp((1, 0, 0, 0), (0, 0, 1, 0), t)
    cos(pi*t/2) + 0*i + sin(pi*t/2)*j + 0*k
    >>> slerp((1, 0, 0, 0), (0, 0, 1, 0), sympy.Rational(1, 2))
    sqrt(2)/2 + 0*i + sqrt(2)/2*j + 0*k
    """
    t = require_single_parameter("quatsym.slerp", "quatsym.numeric.slerp", "t", t)
    require_exact_or_symbolic("quatsym.slerp", "quatsym.numeric.slerp", p=p, q=q, t=t, axis=axis)
    p = require_unit(p, "p")
    q = require_unit(q, "q")
    step = conjugate(p) * q
    return p * power(step, t, axis=axis)


def slerp_shortest(p: QuaternionLike, q: QuaternionLike, t: Scalar) -> Quaternion:
    """Slerp from p to whichever of ±q is nearer (⟨p, q⟩ ≥ 0): the shortest *rotation*.

    This is **not** a path on S³ from p to q when ⟨p, q⟩ < 0 — it ends at −q.
    Needs numeric p, q (the sign of ⟨p, q⟩ must be known), exact, like ``t``:
    float input raises ``TypeError`` (use :func:`quatsym.numeric.slerp_shortest`).

    >>> slerp_shortest((1, 0, 0, 0), (-1, 0, 0, 0), 1)
    1 + 0*i + 0*j + 0*k
    """
    t = require_single_parameter("quatsym.slerp_shortest", "quatsym.numeric.slerp_shortest", "t", t)
    require_exact_or_symbolic("quatsym.slerp_shortest", "quatsym.numeric.slerp_shortest", p=p, q=q, t=t)
    p = require_unit(p, "p")
    q = require_unit(q, "q")
    if not (is_numeric(p) and is_numeric(q)):
        raise ValueError("slerp_shortest needs numeric p and q (the sign of <p, q> decides)")
    if sympy.sympify(dot(p, q)).is_negative:
        q = Quaternion(*[-c for c in components(q)])
    return slerp(p, q, t)


# --------------------------------------------------------------------------
# float curves through keys
# --------------------------------------------------------------------------


def as_keys(
    keys: ArrayLike | Sequence[QuaternionLike],
    what: str = "keys",
    *,
    scalar_first: bool = True,
    function: str = "quatsym.interpolation.as_keys",
) -> NDArray[np.float64]:
    """Keys q₀ … qₙ₋₁ as a float array of shape (n, 4), scalar first, checked.

    Accepts an array-like of shape ``(n, 4)`` — scalar first ``(w, x, y, z)``,
    or scalar last ``(x, y, z, w)`` with ``scalar_first=False`` (scipy's
    keyword and order), reordered here — or a sequence of sympy Quaternions
    (converted with :func:`quatsym.to_array`; they name their scalar part, so
    ``scalar_first=False`` is refused for them).  The keys must be finite unit
    quaternions and there must be at least two.

    Parameters
    ----------
    keys : array_like (n, 4) or sequence of sympy.Quaternion
        The keys, n ≥ 2.
    what : str
        The name used in error messages.
    scalar_first : bool
        ``True`` (default): rows are ``(w, x, y, z)``; ``False``: ``(x, y, z, w)``.
    function : str
        The public name of the caller, for the message refusing symbolic keys.

    Returns
    -------
    numpy.ndarray, shape (n, 4)
        The keys as floats, scalar first.

    Raises
    ------
    ValueError
        for a wrong shape, fewer than 2 keys, NaN/inf or non-unit keys.
    TypeError
        for sympy Quaternions with ``scalar_first=False``, and symbolic keys.

    Examples
    --------
    >>> as_keys([Quaternion(1, 0, 0, 0), Quaternion(0, 0, 1, 0)])
    array([[1., 0., 0., 0.],
           [0., 0., 1., 0.]])
    >>> as_keys([[0, 0, 0, 1], [0, 1, 0, 0]], scalar_first=False)   # (x, y, z, w)
    array([[1., 0., 0., 0.],
           [0., 0., 1., 0.]])
    >>> as_keys([[1, 0, 0, 0]])
    Traceback (most recent call last):
    ...
    ValueError: keys: need at least 2 keys, got 1
    """
    scalar_first = require_flag(scalar_first, "scalar_first", function)
    order = "scalar first" if scalar_first else "scalar last"
    if isinstance(keys, Sequence) and any(isinstance(k, Quaternion) for k in keys):
        if not scalar_first:
            raise TypeError(
                f"{what}: scalar_first=False declares rows (x, y, z, w); sympy Quaternions "
                "already name their scalar part, pass them with scalar_first=True"
            )
    a = float_array(keys, what, function, None)
    if a.ndim != 2 or a.shape[1] != 4:
        raise ValueError(f"{what} must have shape (n, 4) ({order}), got {a.shape}")
    if a.shape[0] < 2:
        raise ValueError(f"{what}: need at least 2 keys, got {a.shape[0]}")
    if not scalar_first:
        a = np.roll(a, 1, axis=-1)
    return numeric.require_unit(a, what)


def shortest_path_keys(keys: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """σᵢqᵢ with σ₀ = 1, σᵢ₊₁ = σᵢ · sign⟨qᵢ, qᵢ₊₁⟩ (sign 0 → +1): neighbours in one hemisphere.

    Each key is replaced by ``±qᵢ`` — the same rotation — so that
    ``⟨σᵢqᵢ, σᵢ₊₁qᵢ₊₁⟩ ≥ 0``: what a rotation interpolator (scipy's
    ``Slerp``, ``RotationSpline``) effectively does.  The curves' option
    ``shortest_path=True`` and :func:`quatsym.interop.sign_consistent` use it.

    Parameters
    ----------
    keys : numpy.ndarray (n, 4)
        Checked keys (:func:`as_keys`).

    Returns
    -------
    (numpy.ndarray (n, 4), numpy.ndarray (n,))
        The flipped keys and the signs σ.

    Examples
    --------
    >>> flipped, signs = shortest_path_keys(np.array([[1., 0, 0, 0], [-0.6, -0.8, 0, 0], [0, -1, 0, 0]]))
    >>> flipped + 0.0, signs
    (array([[1. , 0. , 0. , 0. ],
           [0.6, 0.8, 0. , 0. ],
           [0. , 1. , 0. , 0. ]]), array([ 1., -1., -1.]))
    """
    dots = np.sum(keys[:-1] * keys[1:], axis=-1)
    signs = np.concatenate([[1.0], np.cumprod(np.where(dots < 0, -1.0, 1.0))])
    return keys * signs[:, None], signs


def as_parameter(t: ArrayLike, lo: float, hi: float) -> tuple[NDArray[np.float64], bool]:
    """The curve parameter ``t`` as a float array, checked to lie in [lo, hi].

    Parameters
    ----------
    t : float or array_like (m,)
        The parameter value(s).
    lo, hi : float
        The curve's domain.

    Returns
    -------
    (numpy.ndarray (m,), bool)
        ``t`` as a 1-D array and whether it was a single number (then a curve
        returns shape (4,), else (m, 4)).

    Raises
    ------
    TypeError
        if ``t`` is not a real number or array of them (``None``, a string,
        a complex number).
    ValueError
        if ``t`` is not a scalar or 1-D array, is NaN/inf, or lies outside [lo, hi].

    Examples
    --------
    >>> as_parameter(0.5, 0, 1)
    (array([0.5]), True)
    >>> as_parameter([0, 2], 0, 1)
    Traceback (most recent call last):
    ...
    ValueError: t must lie in [0, 1]; got values from 0.0 to 2.0
    >>> as_parameter(None, 0, 1)
    Traceback (most recent call last):
    ...
    TypeError: t must be a real number or a 1-D array of them, got NoneType None
    """
    def not_real(detail: str) -> TypeError:
        return TypeError(f"t must be a real number or a 1-D array of them, got {detail}")

    if t is None or isinstance(t, (str, bytes)):
        raise not_real(f"{type(t).__name__} {t!r}")
    raw = np.asarray(t)
    if raw.dtype.kind == "c":
        raise not_real(f"complex values (dtype {raw.dtype})")
    if raw.dtype.kind not in "biufO":  # strings, datetimes, ...
        raise not_real(f"dtype {raw.dtype} ({t!r})")
    if raw.dtype.kind == "O":
        if any(x is None for x in raw.flat):
            raise not_real(f"None in {t!r}")
        if any(isinstance(x, (str, bytes, complex, np.complexfloating)) for x in raw.flat):
            raise not_real(repr(t))
    try:
        a = np.asarray(raw, dtype=float)
    except (TypeError, ValueError) as exc:
        raise not_real(repr(t)) from exc
    if a.ndim > 1:
        raise ValueError(f"t must be a number or a 1-D array, got shape {a.shape}")
    scalar = a.ndim == 0
    a = np.atleast_1d(a)
    if not np.all(np.isfinite(a)):
        raise ValueError("t contains NaN or infinite values")
    if a.size and (a.min() < lo or a.max() > hi):
        raise ValueError(
            f"t must lie in [{lo:g}, {hi:g}]; "
            f"got values from {float(a.min())!r} to {float(a.max())!r}"
        )
    return a, scalar


#: What ``extrapolate=`` accepts: ``"raise"`` (t outside the domain is a ValueError)
#: or ``"clamp"`` (t is clamped to the domain: the end key, derivatives 0).
EXTRAPOLATE = ("raise", "clamp")

#: t within this many ulps of the domain's scale (max |t₀|, |tₙ₋₁|, tₙ₋₁ − t₀) of an
#: end is clamped to it: frame times from ``np.cumsum`` drift by about n·eps.
END_ULPS = 64


def locate_parameter(
    t: ArrayLike, times: NDArray[np.float64], extrapolate: str = "raise"
) -> tuple[NDArray[np.float64], bool, NDArray[np.bool_]]:
    """t as a checked float array clamped to [t₀, tₙ₋₁]: (t, scalar, outside).

    Values within :data:`END_ULPS` ulps of an end are clamped to it; values
    farther outside raise ``ValueError`` (``extrapolate="raise"``) or are
    clamped and flagged in ``outside`` (``extrapolate="clamp"``).

    >>> locate_parameter(np.cumsum(np.full(540, 1 / 60))[-1], np.array([0.0, 9.0]))[0]
    array([9.])
    >>> locate_parameter([-1.0, 0.5], np.array([0.0, 1.0]), "clamp")
    (array([0. , 0.5]), False, array([ True, False]))
    """
    lo, hi = float(times[0]), float(times[-1])
    scale = max(abs(lo), abs(hi), hi - lo)
    slack = END_ULPS * np.finfo(float).eps * scale
    a, scalar = as_parameter(t, -np.inf, np.inf)
    outside = (a < lo - slack) | (a > hi + slack)
    if extrapolate != "clamp" and outside.any():
        raise ValueError(
            f"t must lie in [{lo:g}, {hi:g}]; got values from {float(a.min())!r} to {float(a.max())!r}"
        )
    return np.clip(a, lo, hi), scalar, outside


def segment_of(
    a: NDArray[np.float64], times: NDArray[np.float64]
) -> tuple[NDArray[np.intp], NDArray[np.float64], NDArray[np.float64]]:
    """Segment index i (tᵢ ≤ t ≤ tᵢ₊₁, the last segment owning tₙ₋₁), s ∈ [0, 1] and 1/(tᵢ₊₁ − tᵢ).

    >>> segment_of(np.array([0.0, 1.0, 3.0]), np.array([0.0, 1.0, 3.0]))
    (array([0, 1, 1]), array([0., 0., 1.]), array([1. , 0.5, 0.5]))
    """
    n = times.size
    if times[0] == 0 and np.array_equal(times, np.arange(n, dtype=float)):
        i = np.minimum(np.floor(a).astype(np.intp), n - 2)
        return i, a - i, np.ones_like(a)
    i = np.clip(np.searchsorted(times, a, side="right") - 1, 0, n - 2).astype(np.intp)
    inv = 1.0 / (times[i + 1] - times[i])
    return i, np.clip((a - times[i]) * inv, 0.0, 1.0), inv


def angular_velocity_of(curve: Any, t: ArrayLike, frame: str = "body") -> NDArray[np.float64]:
    """ω of a curve with ``__call__`` and ``derivative``: body 2 Im(q̄ q′), space 2 Im(q′ q̄)."""
    if frame not in ("body", "space"):
        raise ValueError(f"frame must be 'body' or 'space', got {frame!r}")
    q, dq = curve(t), curve.derivative(t)
    w = numeric.multiply(numeric.conjugate(q), dq) if frame == "body" else numeric.multiply(dq, numeric.conjugate(q))
    return 2 * w[..., 1:]


#: the relative step of :func:`angular_acceleration_of` (× the segment's duration).
ACCELERATION_STEP = 1e-3


def angular_acceleration_of(curve: Any, t: ArrayLike, frame: str = "body") -> NDArray[np.float64]:
    """dω/dt by a 4th-order difference of the analytic ω inside each segment (a reference for tests).

    The stencil stays in the segment that owns t (as ``derivative`` does at a
    knot): t + kδ with k ∈ {−2, −1, 1, 2} for interior points, k ∈ {0 … 4}
    at the start of a segment, {−4 … 0} at its end; δ = 1e-3 × duration.
    """
    if frame not in ("body", "space"):
        raise ValueError(f"frame must be 'body' or 'space', got {frame!r}")
    a, scalar, outside = locate_parameter(t, curve.times, curve.extrapolate)
    seg, s, inv_h = segment_of(a, curve.times)
    d = ACCELERATION_STEP / inv_h
    lo, hi = curve.times[seg], curve.times[seg + 1]
    start = a - 2 * d < lo
    end = a + 2 * d > hi

    def w(x: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.asarray(angular_velocity_of(curve, np.clip(x, lo, hi), frame))

    central = (w(a - 2 * d) - 8 * w(a - d) + 8 * w(a + d) - w(a + 2 * d)) / (12 * d)[:, None]
    coeff = np.array([-25, 48, -36, 16, -3]) / 12.0
    fwd = sum(c * w(a + k * d) for k, c in enumerate(coeff)) / d[:, None]
    bwd = -sum(c * w(a - k * d) for k, c in enumerate(coeff)) / d[:, None]
    out = np.where(start[:, None], fwd, np.where(end[:, None], bwd, central))
    out[outside] = 0.0
    return out[0] if scalar else out


#: Two unit quaternions p, q count as antipodal when ``|p + q| <= ANTIPODAL_TOLERANCE``
#: (the threshold at which :func:`quatsym.numeric.slerp` refuses: the arc is not
#: unique and the slerp weights 1/sin Ω amplify rounding beyond any use).
ANTIPODAL_TOLERANCE = numeric.ANTIPODAL_TOLERANCE


def _antipodal_pairs(p: NDArray[np.float64], q: NDArray[np.float64]) -> NDArray[np.intp]:
    """Indices i where |pᵢ + qᵢ| <= ANTIPODAL_TOLERANCE (where numeric.slerp needs an axis)."""
    return np.flatnonzero(np.linalg.norm(p + q, axis=-1) <= ANTIPODAL_TOLERANCE)


def _require_not_antipodal(p: NDArray[np.float64], q: NDArray[np.float64], what: str) -> None:
    bad = _antipodal_pairs(p, q)
    if bad.size:
        i = int(bad[0])
        gap = float(np.linalg.norm(p[i] + q[i]))
        hint = (
            " (q and -q are the same rotation: shortest_path=True flips the sign of the second)"
            if what == "keys"
            else ""
        )
        raise ValueError(
            f"{what} {i} and {i + 1} are antipodal (|q_{i} + q_{i + 1}| = {gap:.3g} <= "
            f"{ANTIPODAL_TOLERANCE:g}): the arc between them is not unique{hint}"
        )


def _double(p: NDArray[np.float64], q: NDArray[np.float64]) -> NDArray[np.float64]:
    """Double(p, q) = 2⟨p, q⟩q − p, the reflection of p through q on S³ (Shoemake)."""
    return 2 * np.sum(p * q, axis=-1, keepdims=True) * q - p


def _bisect(p: NDArray[np.float64], q: NDArray[np.float64], what: str, first: int = 0) -> NDArray[np.float64]:
    """Bisect(p, q) = (p + q)/|p + q|, the midpoint of the arc pq on S³ (Shoemake).

    Rows are numbered from ``first`` in the error message.
    """
    m = p + q
    n = np.linalg.norm(m, axis=-1, keepdims=True)
    if np.any(n <= ANTIPODAL_TOLERANCE):
        i = int(np.flatnonzero(n[..., 0] <= ANTIPODAL_TOLERANCE)[0])
        raise ValueError(
            f"{what} for i = {i + first}: cannot bisect antipodal points "
            f"(|p + q| <= {ANTIPODAL_TOLERANCE:g})"
        )
    return m / n


class _KeyCurve:
    """Shared part of the curves through keys: parsed keys, times, locating t, ω and α."""

    def __init__(
        self,
        keys: ArrayLike | Sequence[QuaternionLike] | Any,
        *,
        times: ArrayLike | None = None,
        scalar_first: bool = True,
        shortest_path: bool | None = None,
        extrapolate: str = "raise",
    ) -> None:
        from .keys import parse_keys

        function = f"quatsym.{type(self).__name__}"
        if not isinstance(extrapolate, str) or extrapolate not in EXTRAPOLATE:
            raise ValueError(f"{function}: extrapolate must be one of {list(EXTRAPOLATE)}, got {extrapolate!r}")
        parsed = parse_keys(keys, times=times, scalar_first=scalar_first, shortest_path=shortest_path,
                            function=function, exact=False)
        self.parsed = parsed
        self.keys = parsed.values
        self.n = len(self.keys)
        self.times = parsed.times
        self.extrapolate = extrapolate
        self.shortest_path = parsed.shortest_path
        _require_not_antipodal(self.keys[:-1], self.keys[1:], "keys")

    @property
    def domain(self) -> tuple[float, float]:
        """The parameter interval ``(t₀, tₙ₋₁)`` (``(0, n − 1)`` without times).

        >>> SlerpChain([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]).domain
        (0.0, 2.0)
        """
        return (float(self.times[0]), float(self.times[-1]))

    def _locate(
        self, t: ArrayLike
    ) -> tuple[NDArray[np.intp], NDArray[np.float64], bool, NDArray[np.float64], NDArray[np.bool_]]:
        a, scalar, outside = locate_parameter(t, self.times, self.extrapolate)
        i, s, inv_h = segment_of(a, self.times)
        return i, s, scalar, inv_h, outside

    def __call__(self, t: ArrayLike) -> NDArray[np.float64]:
        i, s, scalar, _, _ = self._locate(t)
        out = self._segment(i, s)
        out = out / np.linalg.norm(out, axis=-1, keepdims=True)
        return out[0] if scalar else out

    def derivative(self, t: ArrayLike) -> NDArray[np.float64]:
        """dq/dt, the derivative of the quaternion (analytic: the chain rule through each slerp).

        ω is :meth:`angular_velocity`.  At a knot this is the right-hand derivative.

        >>> curve = SlerpChain([[1, 0, 0, 0], [0, 0, 0, 1]])
        >>> curve.derivative(0.0).round(6) + 0.0
        array([0.      , 0.      , 0.      , 1.570796])
        """
        i, s, scalar, inv_h, outside = self._locate(t)
        value, d = self._segment_derivative(i, s)
        d = d - np.sum(d * value, axis=-1, keepdims=True) * value
        d = d * inv_h[:, None]
        d[outside] = 0.0
        return d[0] if scalar else d

    def angular_velocity(self, t: ArrayLike, frame: str = "body") -> NDArray[np.float64]:
        """ω(t), ``"body"`` 2 Im(q̄ q′) (scipy's ``RotationSpline(t, 1)``) or ``"space"`` 2 Im(q′ q̄).

        >>> SlerpChain([[1, 0, 0, 0], [0, 0, 0, 1]]).angular_velocity(0.5, frame="space").round(8) + 0.0
        array([0.        , 0.        , 3.14159265])
        """
        return angular_velocity_of(self, t, frame)

    def angular_acceleration(self, t: ArrayLike, frame: str = "body") -> NDArray[np.float64]:
        """dω/dt, analytic: ``"body"`` 2 Im(q̄ q″) (RotationSpline's ``(t, 2)``), ``"space"`` 2 Im(q″ q̄).

        q″ by the chain rule through each slerp
        (:func:`quatsym.numeric.slerp_second_derivative`); a knot uses segment i.

        >>> bool(np.allclose(Squad([[1, 0, 0, 0], [0, 0, 0, 1]]).angular_acceleration(0.5), 0))
        True
        """
        if frame not in ("body", "space"):
            raise ValueError(f"frame must be 'body' or 'space', got {frame!r}")
        i, s, scalar, inv_h, outside = self._locate(t)
        value, _, d2 = self._segment_second(i, s)
        value = value / np.linalg.norm(value, axis=-1, keepdims=True)
        conj = numeric.conjugate(value)
        w = numeric.multiply(conj, d2) if frame == "body" else numeric.multiply(d2, conj)
        out = 2 * w[:, 1:] * (inv_h**2)[:, None]
        out[outside] = 0.0
        return out[0] if scalar else out

    def _segment_second(
        self, i: NDArray[np.intp], s: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:  # pragma: no cover
        raise NotImplementedError

    def _segment(self, i: NDArray[np.intp], s: NDArray[np.float64]) -> NDArray[np.float64]:  # pragma: no cover
        raise NotImplementedError

    def _segment_derivative(
        self, i: NDArray[np.intp], s: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:  # pragma: no cover
        raise NotImplementedError

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.n} keys)"


def _zeros(x: NDArray[np.float64]) -> NDArray[np.float64]:
    return np.zeros_like(x)


class SlerpChain(_KeyCurve):
    r"""q(t) = Slerp(qᵢ, qᵢ₊₁; t − i) for i ≤ t ≤ i + 1: piecewise slerp through the keys.

    .. math::

        q(t) = \operatorname{Slerp}(q_i, q_{i+1}; t - i), \qquad i \le t \le i + 1

    (for the default key times :math:`t_i = i`; with ``times=`` the local
    parameter is :math:`(t - t_i)/(t_{i+1} - t_i)`).

    Each piece is a great-circle arc travelled at constant speed; the curve is
    continuous but its tangent jumps at the keys (C⁰).  Computed with
    :func:`quatsym.numeric.slerp` (no flip to −qᵢ₊₁ unless ``shortest_path``).
    Slerp is from K. Shoemake, "Animating rotation with quaternion curves",
    SIGGRAPH 1985 (Computer Graphics 19(3), 245–254).

    Parameters
    ----------
    keys : array_like (n, 4) or sequence of sympy.Quaternion
        Unit quaternions, scalar first, n ≥ 2, no two consecutive keys antipodal.
    scalar_first : bool
        ``False`` declares array rows ``(x, y, z, w)`` (scipy's order).
    shortest_path : bool
        ``True`` flips signs first so that ⟨qᵢ, qᵢ₊₁⟩ ≥ 0 (:func:`shortest_path_keys`;
        the curve then interpolates the rotations, ``curve(i) = ±qᵢ``).

    Raises
    ------
    ValueError
        for non-unit, non-finite or fewer than two keys, consecutive antipodal
        keys, and (on a call) out-of-range or non-finite t.

    Examples
    --------
    >>> curve = SlerpChain([[1, 0, 0, 0], [0, 1, 0, 0], [0, 1, 0, 0]])
    >>> curve(0.5)
    array([0.70710678, 0.70710678, 0.        , 0.        ])
    >>> curve([0.0, 1.0, 2.0])
    array([[1., 0., 0., 0.],
           [0., 1., 0., 0.],
           [0., 1., 0., 0.]])
    >>> curve(2.5)
    Traceback (most recent call last):
    ...
    ValueError: t must lie in [0, 2]; got values from 2.5 to 2.5

    See also
    --------
    quatsym.numeric.slerp, Squad, BezierS3
    """

    def _segment(self, i: NDArray[np.intp], s: NDArray[np.float64]) -> NDArray[np.float64]:
        return numeric.slerp(self.keys[i], self.keys[i + 1], s)

    def _segment_derivative(
        self, i: NDArray[np.intp], s: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        p, q = self.keys[i], self.keys[i + 1]
        return numeric.slerp_derivative(p, _zeros(p), q, _zeros(q), s, np.ones_like(s))

    def angular_acceleration(self, t: ArrayLike, frame: str = "body") -> NDArray[np.float64]:
        """0, analytically: on segment i, q = qᵢ exp(s v) turns about the fixed axis v at a constant rate.

        >>> SlerpChain([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]).angular_acceleration([0.5, 1.5])
        array([[0., 0., 0.],
               [0., 0., 0.]])
        """
        if frame not in ("body", "space"):
            raise ValueError(f"frame must be 'body' or 'space', got {frame!r}")
        a, scalar, _ = locate_parameter(t, self.times, self.extrapolate)
        out = np.zeros((a.size, 3))
        return out[0] if scalar else out


class Squad(_KeyCurve):
    r"""Squad(qᵢ, qᵢ₊₁, sᵢ, sᵢ₊₁; h) = Slerp(Slerp(qᵢ, qᵢ₊₁; h), Slerp(sᵢ, sᵢ₊₁; h); 2h(1 − h)).

    .. math::

        \operatorname{Squad}(q_i, q_{i+1}, s_i, s_{i+1}; h) =
        \operatorname{Slerp}\bigl(\operatorname{Slerp}(q_i, q_{i+1}; h),
        \operatorname{Slerp}(s_i, s_{i+1}; h); 2h(1 - h)\bigr)

    Shoemake's spherical quadrangle interpolation, :math:`h = t - i` on segment :math:`i`,
    with inner control points

    .. math::

        s_i = q_i \exp\Bigl(-\frac{\log(q_i^{-1} q_{i+1}) + \log(q_i^{-1} q_{i-1})}{4}\Bigr)
        \quad (0 < i < n - 1), \qquad s_0 = q_0, \quad s_{n-1} = q_{n-1},

    chosen so that the tangent is continuous at the keys (C¹).  With two keys
    Squad is Slerp.  Squad is from K. Shoemake, "Quaternion calculus and fast
    animation", SIGGRAPH 1987 course notes (Computer Animation: 3-D Motion
    Specification and Control).

    Parameters
    ----------
    keys : array_like (n, 4) or sequence of sympy.Quaternion
        Unit quaternions, scalar first, n ≥ 2, no two consecutive keys antipodal.
    scalar_first : bool
        ``False`` declares array rows ``(x, y, z, w)`` (scipy's order).
    shortest_path : bool
        ``True`` flips signs first so that ⟨qᵢ, qᵢ₊₁⟩ ≥ 0 (:func:`shortest_path_keys`;
        the curve then interpolates the rotations, ``curve(i) = ±qᵢ``).

    Attributes
    ----------
    inner : numpy.ndarray, shape (n, 4)
        The control points sᵢ.

    Raises
    ------
    ValueError
        as :class:`SlerpChain`, and if two consecutive control points are antipodal.

    Examples
    --------
    >>> keys = [[1, 0, 0, 0], [0, 1, 0, 0]]
    >>> bool(np.allclose(Squad(keys)([0.25, 0.5]), SlerpChain(keys)([0.25, 0.5])))
    True
    >>> Squad([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]).inner[1].round(6)   # i exp(π(i+k)/8)
    array([-0.372822,  0.84971 , -0.372822,  0.      ])

    See also
    --------
    SlerpChain, BezierS3
    """

    def __init__(
        self,
        keys: ArrayLike | Sequence[QuaternionLike] | Any,
        *,
        times: ArrayLike | None = None,
        scalar_first: bool = True,
        shortest_path: bool | None = None,
        extrapolate: str = "raise",
    ) -> None:
        super().__init__(keys, times=times, scalar_first=scalar_first, shortest_path=shortest_path,
                         extrapolate=extrapolate)
        q = self.keys
        inner = q.copy()
        if self.n > 2:
            qc = numeric.conjugate(q[1:-1])
            step = numeric.log(numeric.multiply(qc, q[2:])) + numeric.log(
                numeric.multiply(qc, q[:-2])
            )
            inner[1:-1] = numeric.multiply(q[1:-1], numeric.exp(-step / 4))
        self.inner = inner
        _require_not_antipodal(inner[:-1], inner[1:], "control points")

    def _segment(self, i: NDArray[np.intp], s: NDArray[np.float64]) -> NDArray[np.float64]:
        q, c = self.keys, self.inner
        outer = numeric.slerp(q[i], q[i + 1], s)
        middle = numeric.slerp(c[i], c[i + 1], s)
        return numeric.slerp(outer, middle, 2 * s * (1 - s))

    def _segment_derivative(
        self, i: NDArray[np.intp], s: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        q, c = self.keys, self.inner
        one = np.ones_like(s)
        z = _zeros(q[i])
        outer, d_outer = numeric.slerp_derivative(q[i], z, q[i + 1], z, s, one)
        middle, d_middle = numeric.slerp_derivative(c[i], z, c[i + 1], z, s, one)
        return numeric.slerp_derivative(outer, d_outer, middle, d_middle, 2 * s * (1 - s), 2 - 4 * s)

    def _segment_second(
        self, i: NDArray[np.intp], s: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        q, c = self.keys, self.inner
        z = _zeros(q[i])
        o, do, ddo = numeric.slerp_second_derivative(q[i], z, z, q[i + 1], z, z, s)
        m, dm, ddm = numeric.slerp_second_derivative(c[i], z, z, c[i + 1], z, z, s)
        return numeric.slerp_second_derivative(o, do, ddo, m, dm, ddm, 2 * s * (1 - s), 2 - 4 * s, -4.0)


class BezierS3(_KeyCurve):
    r"""Cubic Bézier on S³ through the keys: de Casteljau with slerp on qᵢ, aᵢ, bᵢ₊₁, qᵢ₊₁.

    On segment :math:`i` (:math:`h = t - i`), with :math:`P_0, \dots, P_3 = q_i, a_i, b_{i+1}, q_{i+1}`,
    three rounds of :math:`P_j \leftarrow \operatorname{Slerp}(P_j, P_{j+1}; h)` leave the curve
    point (K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985).
    The control points follow Shoemake's construction with
    :math:`\operatorname{Double}(p, q) = 2\langle p, q\rangle q - p` and
    :math:`\operatorname{Bisect}(p, q) = (p + q)/\lvert p + q\rvert`:

    .. math::

        \bar a_i = \operatorname{Bisect}(\operatorname{Double}(q_{i-1}, q_i), q_{i+1}), \qquad
        a_i = \operatorname{Slerp}(q_i, \bar a_i; 1/3), \qquad
        b_i = \operatorname{Double}(a_i, q_i)

    (:math:`b_i` is :math:`a_i` reflected through :math:`q_i`),
    :math:`\bar a_i` fixing the tangent direction and the factor 1/3 its length: in
    :math:`\mathbb{R}^4` this gives the Bézier tangent
    :math:`3(a_i - q_i) = (q_{i+1} - q_{i-1})/2` of Catmull–Rom.  At
    the ends (reflecting the missing neighbour): a₀ = Slerp(q₀, q₁; 1/3),
    bₙ₋₁ = Slerp(qₙ₋₁, qₙ₋₂; 1/3).  Since bᵢ, qᵢ, aᵢ lie on one great circle
    with qᵢ in the middle, the curve is C¹ at the keys.  With two keys it is
    Slerp.

    Parameters
    ----------
    keys : array_like (n, 4) or sequence of sympy.Quaternion
        Unit quaternions, scalar first, n ≥ 2, no two consecutive keys antipodal.
    scalar_first : bool
        ``False`` declares array rows ``(x, y, z, w)`` (scipy's order).
    shortest_path : bool
        ``True`` flips signs first so that ⟨qᵢ, qᵢ₊₁⟩ ≥ 0 (:func:`shortest_path_keys`;
        the curve then interpolates the rotations, ``curve(i) = ±qᵢ``).

    Attributes
    ----------
    a, b : numpy.ndarray, shape (n, 4)
        The control points aᵢ (leaving qᵢ) and bᵢ (arriving at qᵢ); b₀ and
        aₙ₋₁ are unused and set to q₀, qₙ₋₁.

    Raises
    ------
    ValueError
        as :class:`SlerpChain`, if Double(qᵢ₋₁, qᵢ) = −qᵢ₊₁ (the bisection
        is undefined), if qᵢ₊₁ = qᵢ₋₁ with ⟨qᵢ₋₁, qᵢ⟩ < 0 (then āᵢ = −qᵢ and
        the tangent direction at key i is undefined) or if two consecutive
        control points are antipodal (all "antipodal" up to
        :data:`ANTIPODAL_TOLERANCE`).

    Examples
    --------
    >>> keys = [[1, 0, 0, 0], [0, 1, 0, 0]]
    >>> bool(np.allclose(BezierS3(keys)([0.25, 0.5]), SlerpChain(keys)([0.25, 0.5])))
    True
    >>> curve = BezierS3([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    >>> curve(1.0)
    array([0., 1., 0., 0.])

    See also
    --------
    Squad, SlerpChain
    """

    def __init__(
        self,
        keys: ArrayLike | Sequence[QuaternionLike] | Any,
        *,
        times: ArrayLike | None = None,
        scalar_first: bool = True,
        shortest_path: bool | None = None,
        extrapolate: str = "raise",
    ) -> None:
        super().__init__(keys, times=times, scalar_first=scalar_first, shortest_path=shortest_path,
                         extrapolate=extrapolate)
        q = self.keys
        a = q.copy()
        b = q.copy()
        third = 1.0 / 3.0
        a[0] = numeric.slerp(q[0], q[1], third)
        b[-1] = numeric.slerp(q[-1], q[-2], third)
        if self.n > 2:
            a_bar = _bisect(_double(q[:-2], q[1:-1]), q[2:], "Double(q[i-1], q[i]) = -q[i+1]", 1)
            # q[i+1] = q[i-1] with <q[i-1], q[i]> < 0 gives a_bar = -q[i] (a direction
            # made of rounding noise): no tangent direction at key i.
            flat = np.flatnonzero(
                np.linalg.norm(a_bar + q[1:-1], axis=-1) <= ANTIPODAL_TOLERANCE
            )
            if flat.size:
                i = int(flat[0]) + 1
                raise ValueError(
                    f"key {i}: keys {i - 1} and {i + 1} coincide (q_{i + 1} = q_{i - 1}) "
                    f"with <q_{i - 1}, q_{i}> < 0, so the tangent direction "
                    f"Bisect(Double(q_{i - 1}, q_{i}), q_{i + 1}) = -q_{i} is undefined"
                )
            a[1:-1] = numeric.slerp(q[1:-1], a_bar, third)
            b[1:-1] = _double(a[1:-1], q[1:-1])
        self.a, self.b = a, b
        for p0, p1 in ((q[:-1], a[:-1]), (a[:-1], b[1:]), (b[1:], q[1:])):
            _require_not_antipodal(p0, p1, "control points")

    @property
    def control_points(self) -> np.ndarray:
        """The Bézier control points of every segment, shape (n − 1, 4, 4): qᵢ, aᵢ, bᵢ₊₁, qᵢ₊₁.

        >>> BezierS3([[1, 0, 0, 0], [0, 1, 0, 0]]).control_points[0].round(3)
        array([[1.   , 0.   , 0.   , 0.   ],
               [0.866, 0.5  , 0.   , 0.   ],
               [0.5  , 0.866, 0.   , 0.   ],
               [0.   , 1.   , 0.   , 0.   ]])
        """
        q = self.keys
        return np.stack([q[:-1], self.a[:-1], self.b[1:], q[1:]], axis=1)

    def _segment(self, i: NDArray[np.intp], s: NDArray[np.float64]) -> NDArray[np.float64]:
        points = [self.keys[i], self.a[i], self.b[i + 1], self.keys[i + 1]]
        while len(points) > 1:
            points = [numeric.slerp(p, r, s) for p, r in zip(points[:-1], points[1:], strict=True)]
        return points[0]

    def _segment_derivative(
        self, i: NDArray[np.intp], s: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        points = [self.keys[i], self.a[i], self.b[i + 1], self.keys[i + 1]]
        jets = [(p, _zeros(p)) for p in points]
        one = np.ones_like(s)
        while len(jets) > 1:
            jets = [numeric.slerp_derivative(p, dp, r, dr, s, one)
                    for (p, dp), (r, dr) in zip(jets[:-1], jets[1:], strict=True)]
        return jets[0]

    def _segment_second(
        self, i: NDArray[np.intp], s: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        points = [self.keys[i], self.a[i], self.b[i + 1], self.keys[i + 1]]
        jets = [(p, _zeros(p), _zeros(p)) for p in points]
        while len(jets) > 1:
            jets = [numeric.slerp_second_derivative(p, dp, ddp, r, dr, ddr, s)
                    for (p, dp, ddp), (r, dr, ddr) in zip(jets[:-1], jets[1:], strict=True)]
        return jets[0]


# --------------------------------------------------------------------------
# diagnostics for any curve t ↦ q(t)
# --------------------------------------------------------------------------


def _relative_log(p: NDArray[np.float64], q: NDArray[np.float64]) -> NDArray[np.float64]:
    """log(±p⁻¹q), the sign chosen so that Re ≥ 0: invariant under p → −p, q → −q."""
    r = numeric.multiply(numeric.conjugate(p), q)
    r = np.where(r[..., :1] < 0, -r, r)
    return numeric.log(r)


def body_angular_velocity(curve: Curve, t: ArrayLike, *, side: str = "central", h: float = 1e-4) -> NDArray[np.float64]:
    """ω(t) = 2 q(t)⁻¹ q′(t), the body angular velocity (a vector of R³), by finite differences.

    (The space-frame ω = 2 q′ q̄ of a symbolic curve is
    :func:`quatsym.calculus.angular_velocity`; both have the same length.)

    With L(δ) = log(q(t)⁻¹ q(t + δ)) = δω/2 + O(δ²) (sign chosen so that
    Re q(t)⁻¹q(t + δ) ≥ 0), second-order formulas:

    * ``side="right"``: ω ≈ (4 L(h) − L(2h)) / h,
    * ``side="left"``:  ω ≈ −(4 L(−h) − L(−2h)) / h,
    * ``side="central"``: ω ≈ (L(h) − L(−h)) / h.

    |ω| = 2|q′| is the rotation's angular speed (rad per unit t); q′ = q ω/2,
    so the angle between two tangents q′ at the same point equals the angle
    between the ω's.  ω is unchanged by q → −q, so it works for rotation
    interpolators (scipy) too.  The one-sided formulas only use one side of t,
    which is what measuring a jump at a knot needs.

    Parameters
    ----------
    curve : callable
        t ↦ q(t), float → (4,), array (m,) → (m, 4).
    t : float or array_like (m,)
        The evaluation points need t ± h (or t ± 2h) inside the curve's domain.
    side : {"central", "left", "right"}
        Which difference formula (above): central, or one-sided from the left or the right.
    h : float
        Step, > 0.

    Returns
    -------
    numpy.ndarray, shape (3,) or (m, 3)
        ω at each t.

    Raises
    ------
    ValueError
        for an unknown ``side``, h ≤ 0 or non-finite, or (from the curve)
        points outside its domain.

    Examples
    --------
    >>> curve = SlerpChain([[1, 0, 0, 0], [0, 0, 0, 1]])   # a half-turn about z per unit t
    >>> body_angular_velocity(curve, 0.0, side="right").round(9)
    array([0.        , 0.        , 3.14159265])
    """
    if side not in ("central", "left", "right"):
        raise ValueError(f"side must be 'central', 'left' or 'right', got {side!r}")
    if not isinstance(h, numbers.Real) or isinstance(h, bool) or not (np.isfinite(h) and h > 0):
        raise ValueError(f"h must be a positive finite step (one real number), got {h!r}")
    a = float_array(t, "t", "quatsym.body_angular_velocity", None)
    q0 = curve(a)
    if side == "central":
        return (_relative_log(q0, curve(a + h)) - _relative_log(q0, curve(a - h))) / h
    sign = 1.0 if side == "right" else -1.0
    l1 = _relative_log(q0, curve(a + sign * h))
    l2 = _relative_log(q0, curve(a + 2 * sign * h))
    return sign * (4 * l1 - l2) / h


@dataclass(frozen=True)
class KnotContinuity:
    """One-sided measurements at the knots, from :func:`knot_continuity`.

    Attributes
    ----------
    knots : numpy.ndarray (k,)
        The knots measured.
    tangent_jump : numpy.ndarray (k,)
        Angle (rad) between the left and right tangents; 0 for a C¹ joint.
    speed_ratio : numpy.ndarray (k,)
        |ω₊| / |ω₋| (right speed over left speed); 1 for a C¹ joint.
    acceleration_jump : numpy.ndarray (k,)
        |ω′₊ − ω′₋| (rad per unit t²); 0 for a C² joint (meaningful only
        where the joint is C¹).

    Examples
    --------
    >>> k = knot_continuity(Squad([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]), [1.0])
    >>> bool(k.tangent_jump[0] < 1e-6), bool(abs(k.speed_ratio[0] - 1) < 1e-6)
    (True, True)
    """

    knots: NDArray[np.float64]
    tangent_jump: NDArray[np.float64]
    speed_ratio: NDArray[np.float64]
    acceleration_jump: NDArray[np.float64]


def knot_continuity(curve: Curve, knots: ArrayLike, *, h: float = 1e-4) -> KnotContinuity:
    """Jumps of the tangent direction, the speed and the acceleration of ``curve`` at ``knots``.

    With ω₋, ω₊ the left and right angular velocities at a knot
    (:func:`body_angular_velocity`, second-order one-sided differences with step h):
    tangent jump = ∠(ω₋, ω₊) = atan2(|ω₋ × ω₊|, ω₋·ω₊), speed ratio =
    |ω₊|/|ω₋| (NaN if |ω₋| = 0), and acceleration jump = |ω′₊ − ω′₋| with ω′
    by one-sided differences of ω with step 10h.  A C¹ joint gives jump ≈ 0 and
    ratio ≈ 1 (up to the O(h²) truncation error, ≈ 1e-8 for h = 1e-4); a C²
    joint also gives acceleration jump ≈ 0 (to ≈ 1e-5).

    Parameters
    ----------
    curve : callable
        t ↦ q(t) as for :func:`body_angular_velocity`.
    knots : array_like (k,)
        Interior parameter values (30h away from the ends of the domain).
    h : float
        The step of the one-sided differences, > 0.

    Returns
    -------
    KnotContinuity
        The jumps at each knot.

    Examples
    --------
    >>> keys = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]
    >>> k = knot_continuity(SlerpChain(keys), [1.0])
    >>> k.tangent_jump.round(6), k.speed_ratio.round(6)   # a right-angle turn, same speed
    (array([1.570796]), array([1.]))
    """
    t = np.atleast_1d(np.asarray(knots, dtype=float))
    left = body_angular_velocity(curve, t, side="left", h=h)
    right = body_angular_velocity(curve, t, side="right", h=h)
    cross = np.linalg.norm(np.cross(left, right), axis=-1)
    jump = np.arctan2(cross, np.sum(left * right, axis=-1))
    speed_left = np.linalg.norm(left, axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        speed_right = np.linalg.norm(right, axis=-1)
        ratio = np.where(speed_left > 0, speed_right / speed_left, np.nan)
    k = 10 * h
    acc = []
    for sign, w0, sd in ((1.0, right, "right"), (-1.0, left, "left")):
        w1 = body_angular_velocity(curve, t + sign * k, side=sd, h=h)
        w2 = body_angular_velocity(curve, t + 2 * sign * k, side=sd, h=h)
        acc.append(sign * (-3 * w0 + 4 * w1 - w2) / (2 * k))
    acc_jump = np.linalg.norm(acc[0] - acc[1], axis=-1)
    return KnotContinuity(t, jump, ratio, acc_jump)
