"""The circular blending curve through n unit quaternions (homework, final section).

Conventions: quaternions scalar first ``(w, x, y, z)``; keys ``k₀, …, kₙ₋₁``
(0-based; the homework's ``q₁, …, qₙ``); the curve ``B(t)``, ``t ∈ [0, n−1]``,
passes through ``kᵢ`` at ``t = i``.

For ``j = 0, …, n−3`` let ``cⱼ`` be the circle through ``kⱼ, kⱼ₊₁, kⱼ₊₂``
(:func:`quatsym.circle.circle_through`): ``cⱼ(0) = kⱼ``, ``cⱼ(βⱼ) = kⱼ₊₁``,
``cⱼ(θⱼ) = kⱼ₊₂``.  Segment ``i`` (from ``kᵢ`` to ``kᵢ₊₁``, ``s = t − i ∈ [0, 1]``)
has two arcs from ``kᵢ`` to ``kᵢ₊₁``:

* the **left** arc, on ``cᵢ₋₁`` (through ``kᵢ₋₁, kᵢ, kᵢ₊₁``), circle parameter
  from ``βᵢ₋₁`` to ``θᵢ₋₁``: ``Lᵢ(s) = cᵢ₋₁((1 − s)βᵢ₋₁ + s θᵢ₋₁)``;
* the **right** arc, on ``cᵢ`` (through ``kᵢ, kᵢ₊₁, kᵢ₊₂``), parameter from
  ``0`` to ``βᵢ``: ``Rᵢ(s) = cᵢ(s βᵢ)``;

and ``Bᵢ(s) = Slerp(Lᵢ(s), Rᵢ(s); s)`` (homework: ``Slerp(Cᵢ(s), Cᵢ₊₁(s), s)``).
The homework writes the left arc as ``C₁((1 − s)β + sα)``; ``α`` (the angle
∠(u, u₂)) equals the parameter θ of q₂ only in two of the five cases, so that
formula does not end at ``kᵢ₊₁`` in general — the arc from ``kᵢ`` to ``kᵢ₊₁``
on that circle runs from ``β`` to ``θ``, which is what is used here.

**End segments** have only one circle; the homework does not say what to do
there, so the rule is this project's choice, the keyword ``end_condition``
(:data:`END_CONDITIONS`):

* ``"circle"`` (the default): segment 0 is the right arc ``R₀`` alone, segment
  ``n−2`` the left arc ``Lₙ₋₂`` alone (equivalently ``Slerp(X, X; s) = X``);
* ``"reflect"``: phantom keys by reflection, as Catmull–Rom splines extend
  their ends, ``k₋₁ = Double(k₁, k₀) = 2⟨k₁, k₀⟩k₀ − k₁`` and ``kₙ =
  Double(kₙ₋₂, kₙ₋₁)`` (the neighbour reflected through the end key along
  their great circle).  The circle through ``k₋₁, k₀, k₁`` is that great
  circle with ``β = θ/2``, so the missing arc is ``Slerp(k₀, k₁; s)`` (for both
  parametrizations) and the end segments blend like the interior ones:
  ``B₀(s) = Slerp(Slerp(k₀, k₁; s), R₀(s); s)``, ``Bₙ₋₂(s) = Slerp(Lₙ₋₂(s),
  Slerp(kₙ₋₂, kₙ₋₁; s); s)``.  G¹ (and C¹ with ``"c1"``) at every interior
  knot, as with ``"circle"``;
* ``"slerp"``: the end segments are ``Slerp(k₀, k₁; s)`` and ``Slerp(kₙ₋₂,
  kₙ₋₁; s)`` alone (the phantom arc alone).  Not G¹ at ``k₁`` and ``kₙ₋₂``.

``n = 2`` is plain slerp for every end condition.

The maps ``s ↦ circle parameter`` are a hook: ``parametrization="linear"``
(the default, the formulas above) names an entry of :data:`PARAMETRIZATIONS`,
one small function per arc side.

With ``"linear"`` the curve is G¹ but not C¹ at a knot ``kᵢ``: both one-sided
derivatives are multiples of the tangent ``cᵢ₋₁′(βᵢ₋₁)``, with factors
``βᵢ₋₁`` (left) and ``θᵢ₋₁ − βᵢ₋₁`` (right), because the slerp weight term
vanishes where the two arcs meet.  ``parametrization="c1"``
(:func:`c1_parametrization`) runs both arcs on ``cⱼ`` through its middle key
at the same rate ``dτ/ds = θⱼ/2`` (monotone rational maps), which makes the
curve C¹; the keys, the arcs' traces and |B| = 1 are unchanged.

**Signs.** The keys are points of S³, taken as given: ``kᵢ`` and ``−kᵢ`` are
the same rotation but different keys, and the blend through ``−kᵢ`` is another
curve.  ``shortest_path=True`` first flips signs so that ``⟨kᵢ, kᵢ₊₁⟩ ≥ 0``
(as scipy's rotation interpolators do; :func:`quatsym.interpolation.shortest_path_keys`),
and then ``B(i) = ±kᵢ``.  ``scalar_first=False`` declares keys given scalar
last, ``(x, y, z, w)`` (scipy's order and keyword).

**Input classes.** Holds, dense (nearly collinear) triples, reversals (nods,
A–B–A) and segments whose two arcs come near antipodal are decided at
construction and blended with great-circle arcs instead of the circles there
(each an option with the default ``"slerp"``, or ``"raise"``); the table is in
the :class:`CircularBlend` docstring, the replacements made in
``B.fallbacks``.  A constructed curve evaluates every ``t`` of its domain
without raising.  Rejected (``ValueError``, naming the keys by their index in
the user's sequence): fewer than 2 keys, wrong shape, non-finite or non-unit
keys (tolerance by dtype, :func:`quatsym.keys.unit_tolerance`), consecutive
antipodal keys ``kᵢ₊₁ = −kᵢ`` (the same rotation: the blend would make a full
turn between them; ``shortest_path=True`` makes them a hold), and a fallback
class whose option is ``"raise"``.  ``t`` that is not a real number or array
of real numbers (a string, ``None``, a complex number) raises ``TypeError``.

**Times.** ``times=`` gives key i the time ``tᵢ``; segment i runs over
``[tᵢ, tᵢ₊₁]`` with ``s = (t − tᵢ)/(tᵢ₊₁ − tᵢ)``, and ``"c1"`` matches the
rates in t (:func:`c1_parametrization`, ``share``), so the curve is C¹ in t
for any times.  :meth:`CircularBlend.derivative` is dq/dt;
:meth:`CircularBlend.angular_velocity` and
:meth:`CircularBlend.angular_acceleration` follow scipy's ``RotationSpline``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import numeric
from ._lazy import loaded_sympy
from .circle import CIRCLE_TOLERANCE, Circle, CircleCase, _float_circles, circle_through
from .interpolation import (
    EXTRAPOLATE,
    locate_parameter,
    segment_of,
)
from .interpolation import slerp as exact_slerp
from .keys import parse_keys

if TYPE_CHECKING:
    import sympy
    from sympy.algebras.quaternion import Quaternion

    from .algebra import components
else:  # sympy is imported on first exact use: float keys never need it
    from ._lazy import Quaternion, lazy_function, sympy

    components = lazy_function("quatsym.algebra", "components")
from .kinds import (
    QuaternionLike,
    Scalar,
    require_exact_or_symbolic,
    require_single_parameter,
)

Floats = NDArray[np.float64]
#: A map ``(s, beta, theta, side, share) → (τ, dτ/ds)`` (see :data:`PARAMETRIZATIONS`).
Parametrization = Callable[..., tuple[Any, Any]]

__all__ = [
    "ANTIPODAL_TOLERANCE",
    "ARC_ANGLE_LIMIT",
    "CircularBlend",
    "FALLBACKS",
    "Fallback",
    "HOLD_RATIO",
    "MAX_SPAN",
    "END_CONDITIONS",
    "PARAMETRIZATIONS",
    "linear_parametrization",
    "c1_parametrization",
    "rational_quadratic",
]


def linear_parametrization(s: Any, beta: Any, theta: Any, side: str, share: Any = None) -> tuple[Any, Any]:
    """τ(s) = (1 − s)β + sθ on the left arc, τ(s) = sβ on the right arc; returns (τ, dτ/ds).

    ``side`` is ``"left"`` (the circle through the key before, from its β to
    its θ) or ``"right"`` (the circle through the key after, from 0 to its β).
    ``share`` (the circle's share of time on its first arc, see
    :func:`c1_parametrization`) is ignored.  Works on numpy arrays and on
    sympy expressions alike.

    >>> linear_parametrization(0.5, 1.0, 3.0, "left")
    (2.0, 2.0)
    >>> s = sympy.Symbol('s')
    >>> linear_parametrization(s, sympy.pi / 2, sympy.pi, "right")
    (pi*s/2, pi/2)
    """
    if side == "left":
        return beta + s * (theta - beta), theta - beta
    if side == "right":
        return s * beta, beta
    raise ValueError(f"side must be 'left' or 'right', got {side!r}")


def _require_positive(x: Any, name: str) -> None:
    sp = loaded_sympy()
    if sp is not None and isinstance(x, sp.Basic):
        if x.is_positive is False:
            raise ValueError(f"{name} must be positive, got {x}")
    elif not np.all(np.asarray(x, dtype=float) > 0):
        raise ValueError(f"{name} must be positive, got {x}")


def rational_quadratic(s: Any, a: Any, b: Any) -> tuple[Any, Any]:
    """φ(s) = (s² + a s(1 − s)) / (1 + (a + b − 2) s(1 − s)); returns (φ, dφ/ds).

    The monotone rational quadratic of Gregory and Delbourgo on [0, 1]:
    ``φ(0) = 0``, ``φ(1) = 1``, ``φ′(0) = a``, ``φ′(1) = b`` and

        φ′(s) = (b s² + 2 s(1 − s) + a (1 − s)²) / (1 + (a + b − 2) s(1 − s))²,

    positive for ``a, b > 0`` (the denominator is ``(1 − s)² + s² + (a + b)
    s(1 − s) > 0``), so φ maps [0, 1] increasingly onto itself.  ``a = b = 1``
    gives ``φ(s) = s``.  Works on numpy arrays and sympy expressions.

    Parameters
    ----------
    s : float, numpy.ndarray or sympy.Expr
        The parameter, in [0, 1].
    a, b : float or sympy.Expr
        The end slopes φ′(0) and φ′(1); numeric values must be positive.

    Returns
    -------
    (φ(s), φ′(s)) : tuple
        The value and the derivative, of the kind of ``s``.

    Raises
    ------
    ValueError
        if a numeric ``a`` or ``b`` is not positive.

    Examples
    --------
    >>> rational_quadratic(0.5, 1.0, 1.0)
    (0.5, 1.0)
    >>> s = sympy.Symbol('s')
    >>> rational_quadratic(s, 2, 2)[0]
    (s**2 + 2*s*(1 - s))/(2*s*(1 - s) + 1)
    >>> rational_quadratic(0.5, 0.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: a must be positive, got 0.0
    """
    _require_positive(a, "a")
    _require_positive(b, "b")
    m = s * (1 - s)
    den = 1 + (a + b - 2) * m
    phi = (s**2 + a * m) / den
    dphi = (b * s**2 + 2 * m + a * (1 - s) ** 2) / den**2
    return phi, dphi


def c1_parametrization(s: Any, beta: Any, theta: Any, side: str, share: Any = None) -> tuple[Any, Any]:
    """τ(s) = β + (θ − β) φ(s; θ(1 − w)/(θ − β), 1) on the left arc, β φ(s; 1, θw/β) on the right.

    Returns ``(τ, dτ/ds)``; φ is :func:`rational_quadratic`; ``w = share``
    (default 1/2) is the circle's share of time on its first arc,
    ``hⱼ/(hⱼ + hⱼ₊₁)`` for segment durations hⱼ, hⱼ₊₁.  The ends are
    those of :func:`linear_parametrization` (left: β → θ, right: 0 → β), and
    both arcs on a circle pass its middle key ``c(β)`` at the same rate in
    time, ``dτ/dt = θ/(hⱼ + hⱼ₊₁)`` (for w = 1/2 and unit durations ``dτ/ds =
    θ/2``: right arc at s = 1, left arc at s = 0).  Since a blend's
    one-sided derivatives at knot ``kᵢ`` are ``τ′ · cᵢ₋₁′(βᵢ₋₁)`` of exactly
    these two arcs, the blend becomes C¹ (``CircularBlend(keys,
    parametrization="c1")``).  φ is monotone, so τ never leaves the arc; for
    ``β = θ/2`` both maps are linear.

    Parameters
    ----------
    s : float, numpy.ndarray or sympy.Expr
        The segment's parameter, in [0, 1].
    beta, theta : float or sympy.Expr
        The circle's parameters of its middle and last key,
        ``0 < beta < theta``.
    side : {"left", "right"}
        Which arc of the circle (as in :func:`linear_parametrization`).
    share : float or sympy.Expr, optional
        The circle's share of time on its first arc, ``w`` (default 1/2).

    Returns
    -------
    (τ(s), dτ/ds) : tuple
        The circle's parameter and its rate, of the kind of ``s``.

    Raises
    ------
    ValueError
        for an unknown ``side`` or (numeric) ``beta ≥ theta`` / ``beta ≤ 0``.

    Examples
    --------
    >>> c1_parametrization(1.0, 1.0, 3.0, "right")   # ends at β with rate θ/2
    (1.0, 1.5)
    >>> c1_parametrization(0.0, 1.0, 3.0, "left")    # starts at β with rate θ/2
    (1.0, 1.5)
    >>> c1_parametrization(0.5, 1.5, 3.0, "left")    # β = θ/2: linear
    (2.25, 1.5)

    In a blend, the one-sided derivatives at a knot then agree:

    >>> keys = np.array([[1., 0, 0, 0], [.8, .6, 0, 0], [0, .6, .8, 0], [0, 0, .6, .8]])
    >>> B, h = CircularBlend(keys, parametrization="c1"), 1e-7
    >>> bool(np.allclose((B(2.0) - B(2.0 - h)) / h, B.derivative(2.0), atol=1e-6))
    True
    >>> L = CircularBlend(keys)                       # the linear default: a jump
    >>> bool(np.allclose((L(2.0) - L(2.0 - h)) / h, L.derivative(2.0), atol=1e-6))
    False
    >>> c1_parametrization(0.5, 1.0, 3.0, "middle")
    Traceback (most recent call last):
    ...
    ValueError: side must be 'left' or 'right', got 'middle'
    >>> c1_parametrization(0.5, 3.0, 1.0, "left")
    Traceback (most recent call last):
    ...
    ValueError: theta - beta must be positive, got -2.0
    """
    _require_positive(beta, "beta")
    _require_positive(theta - beta, "theta - beta")
    if side == "left":
        a = theta / (2 * (theta - beta)) if share is None else theta * (1 - share) / (theta - beta)
        phi, dphi = rational_quadratic(s, a, 1)
        return beta + (theta - beta) * phi, (theta - beta) * dphi
    if side == "right":
        b = theta / (2 * beta) if share is None else theta * share / beta
        phi, dphi = rational_quadratic(s, 1, b)
        return beta * phi, beta * dphi
    raise ValueError(f"side must be 'left' or 'right', got {side!r}")


#: name → map ``(s, beta, theta, side) → (τ, dτ/ds)`` from ``s ∈ [0, 1]`` to the
#: circle parameter; must satisfy τ(0) = start, τ(1) = end of the arc.
PARAMETRIZATIONS: dict[str, Parametrization] = {"linear": linear_parametrization, "c1": c1_parametrization}


#: the rules for the first and last segment (module docstring): ``"circle"``
#: (the one circle's arc; the default), ``"reflect"`` (phantom keys by reflection,
#: blended like an interior segment), ``"slerp"`` (the phantom great-circle arc alone).
END_CONDITIONS = ("circle", "reflect", "slerp")


def _phantom_circle(p: Floats, q: Floats, first: bool) -> tuple[Floats, float, float]:
    """The great circle through p and q that carries a phantom key: (center, u, v), β, θ.

    With Ω = ∠(p, q) ∈ (0, π) and e the unit tangent at p towards q, the
    circle is C(τ) = cos(τ − a) p + sin(τ − a) e, i.e. center 0,
    u = cos a · p − sin a · e, v = sin a · p + cos a · e, β = Ω, θ = 2Ω:

    * ``first=True`` (p = k₀, q = k₁): a = Ω, so C(0) = k₋₁ = Double(k₁, k₀),
      C(β) = k₀, C(θ) = k₁ — the circle before the first key;
    * ``first=False`` (p = kₙ₋₂, q = kₙ₋₁): a = 0, so C(0) = kₙ₋₂,
      C(β) = kₙ₋₁, C(θ) = kₙ = Double(kₙ₋₂, kₙ₋₁) — the circle after the last.

    >>> cuv, beta, theta = _phantom_circle(np.array([1., 0, 0, 0]), np.array([0., 1, 0, 0]), False)
    >>> cuv.round(12) + 0.0, float(beta), float(theta)
    (array([[0., 0., 0., 0.],
           [1., 0., 0., 0.],
           [0., 1., 0., 0.]]), 1.5707963267948966, 3.141592653589793)
    >>> cuv, beta, theta = _phantom_circle(np.array([1., 0, 0, 0]), np.array([0., 1, 0, 0]), True)
    >>> (cuv[1] + cuv[2] * 0).round(12) + 0.0      # C(0) = k₋₁ = −k₁
    array([ 0., -1.,  0.,  0.])
    """
    d = q - p
    omega = 2 * np.arctan2(np.linalg.norm(d), np.linalg.norm(p + q))
    e = d - np.dot(d, p) * p
    e = e / np.linalg.norm(e)
    a = omega if first else 0.0
    ca, sa = np.cos(a), np.sin(a)
    cuv = np.stack([np.zeros(4), ca * p - sa * e, sa * p + ca * e])
    return cuv, omega, 2 * omega


def _tangents(p: Floats, q: Floats) -> tuple[Floats, Floats]:
    """Ω = ∠(p, q) and the unit tangent e at p towards q (rows; e = 0 where p = q).

    >>> om, e = _tangents(np.array([[1., 0, 0, 0]]), np.array([[0., 1, 0, 0]]))
    >>> float(om[0]), e[0] + 0.0
    (1.5707963267948966, array([0., 1., 0., 0.]))
    """
    d = q - p
    omega = 2 * np.arctan2(np.linalg.norm(d, axis=-1), np.linalg.norm(p + q, axis=-1))
    e = d - np.sum(d * p, axis=-1, keepdims=True) * p
    ne = np.linalg.norm(e, axis=-1, keepdims=True)
    e = np.where(ne > 0, e / np.where(ne > 0, ne, 1.0), 0.0)
    return omega, e


def _great_circle(p: Floats, e: Floats, start: Floats) -> Floats:
    """Tables (m, 3, 4) of C(τ) = cos(τ − start) p + sin(τ − start) e = 0 + cos τ u + sin τ v."""
    c, s = np.cos(start)[:, None], np.sin(start)[:, None]
    return np.stack([np.zeros_like(p), c * p - s * e, s * p + c * e], axis=1)


#: What the options ``hold=``, ``flat=``, ``reversal=``, ``antipodal=`` accept.
FALLBACKS = ("slerp", "raise")

#: A side kᵢ → kᵢ₊₁ is a **hold** when its chord is at most this times the longer
#: neighbouring chord, or at most 16 eps of the keys' dtype (:attr:`quatsym.keys.Keys.noise`).
HOLD_RATIO = 1e-3

#: An arc whose circle parameter spans more than this (rad) goes the long way
#: round its circle: the triple is a **reversal** (an outer angle of the triangle exceeds
#: MAX_SPAN/2 = 136.8°).  Deliberately not 3π/2: exact keys often have spans of exactly 3π/2,
#: and a limit there would classify them by rounding.
MAX_SPAN = 1.52 * np.pi

#: The two arcs of a segment may not be farther apart than this angle (rad), on a
#: grid of 65 values of s with a Lipschitz margin (else: an **antipodal** segment).
ARC_ANGLE_LIMIT = 0.9 * np.pi

_GRID = np.linspace(0.0, 1.0, 65)

#: the two arcs L, R of a segment count as antipodal when |L + R| ≤ this: the bound of
#: :func:`quatsym.numeric.slerp` (the same object).  Construction keeps every segment's
#: arcs within :data:`ARC_ANGLE_LIMIT` of each other, far from it.
ANTIPODAL_TOLERANCE = numeric.ANTIPODAL_TOLERANCE


def _rq(s: Floats, a: Floats, b: Floats) -> tuple[Floats, Floats]:
    """:func:`rational_quadratic` without its checks (a, b > 0 by construction)."""
    m = s * (1 - s)
    den = 1 + (a + b - 2) * m
    return (s * s + a * m) / den, (b * s * s + 2 * m + a * (1 - s) ** 2) / (den * den)


@dataclass(frozen=True)
class Fallback:
    """One decision taken at construction: arcs replaced by great-circle arcs, and why.

    Attributes
    ----------
    reason : {"hold", "flat", "reversal", "antipodal"}
        The input class (the table of :class:`CircularBlend`).
    keys : tuple of int
        The indices (in the user's sequence) of the keys concerned.
    segments : tuple of int
        The segments whose arcs were replaced.
    """

    reason: str
    keys: tuple[int, ...]
    segments: tuple[int, ...]

    def __str__(self) -> str:
        ks = ", ".join(map(str, self.keys))
        ss = ", ".join(map(str, self.segments))
        return f"{self.reason} at keys {ks}: segment(s) {ss} use great-circle arcs"


_REMEDY = {
    "hold": "a repeated or nearly repeated key (a hold); pass hold='slerp' (the default) to blend it "
    "as a pause, or remove the repeat",
    "flat": "three keys nearly collinear in R⁴ (dense keys: sin φ below ∛(eps/chord)), where the float "
    "circle would be inaccurate; pass flat='slerp' (the default) for its great-circle limit",
    "reversal": "the keys turn back (a nod or an A-B-A swing): the circle through them goes the long way "
    "round; pass reversal='slerp' (the default) for great-circle arcs there, or add a key at the turn",
    "antipodal": "the two arcs of the segment come close to antipodal; pass antipodal='slerp' (the "
    "default) for a slerp segment, or add a key in the segment",
}


def _rq2(s: Floats, a: Floats, b: Floats) -> tuple[Floats, Floats, Floats]:
    """(φ, φ′, φ″) of :func:`rational_quadratic` (no checks)."""
    m = s * (1 - s)
    den = 1 + (a + b - 2) * m
    num = b * s * s + 2 * m + a * (1 - s) ** 2
    dnum = 2 * b * s + 2 * (1 - 2 * s) - 2 * a * (1 - s)
    dden = (a + b - 2) * (1 - 2 * s)
    return (s * s + a * m) / den, num / den**2, (dnum * den - 2 * num * dden) / den**3


def _omega(q: Floats, dq: Floats, body: bool) -> Floats:
    """Im(q̄ dq) (body) or Im(dq q̄) (space), rows (m, 4) → (m, 3); the real part is dropped."""
    w, x, y, z = q[:, 0:1], q[:, 1], q[:, 2], q[:, 3]
    dw, dx, dy, dz = dq[:, 0:1], dq[:, 1], dq[:, 2], dq[:, 3]
    out = w * dq[:, 1:] - dw * q[:, 1:]
    sign = 1.0 if body else -1.0  # Im(q̄ dq) = w dv − dw v − v × dv; Im(dq q̄) = w dv − dw v + v × dv
    out[:, 0] -= sign * (y * dz - z * dy)
    out[:, 1] -= sign * (z * dx - x * dz)
    out[:, 2] -= sign * (x * dy - y * dx)
    return out


class CircularBlend:
    r"""B(t) on [t₀, tₙ₋₁]: Bᵢ(s) = Slerp(Lᵢ(s), Rᵢ(s); s) on segment i, s = (t − tᵢ)/(tᵢ₊₁ − tᵢ).

    .. math::

        B_i(s) = \operatorname{Slerp}\bigl(L_i(s), R_i(s); s\bigr), \qquad
        s = \frac{t - t_i}{t_{i+1} - t_i}, \qquad
        L_i(s) = c_{i-1}\bigl((1 - s)\beta_{i-1} + s\,\theta_{i-1}\bigr), \quad
        R_i(s) = c_i(s\,\beta_i),

    with :math:`c_j` the circle through keys :math:`j, j+1, j+2`, passing them at
    :math:`0, \beta_j, \theta_j` (module docstring, and the end rules there); these
    are the arcs of ``parametrization="linear"``, which ``"c1"`` reparametrizes
    (:func:`c1_parametrization`).

    Every input class is decided at construction (never at evaluation; a
    constructed curve evaluates every t of its domain without raising):

    =====================  =========================================================  ==============
    input class            what the curve does (option, default)                      with "raise"
    =====================  =========================================================  ==============
    generic keys           the circle arcs of the method: G¹, C¹ with ``"c1"``        —
    keys far apart         the same; consecutive keys with ‖kᵢ + kᵢ₊₁‖ ≤ 1e-9 (the    always refused
                           same rotation) are refused, remedy ``shortest_path=True``
    hold, near-duplicate   chord ≤ HOLD_RATIO × a neighbouring chord, or ≤ 16 eps     ValueError
                           of the dtype: both circles through that side become
                           great-circle arcs, a pause, C⁰ at its keys; an exact
                           repeat is constant (``hold="slerp"``)
    dense, near-collinear  chords collinear in R⁴ to sin φ ≤ ∛(eps/chord): the        ValueError
                           circle's great-circle limit, slerp arcs with matched
                           speeds; the tangent turns by φ (``flat="slerp"``)
    reversal, nod, A–B–A   an arc would span more than MAX_SPAN (274°), the long      ValueError
                           way round: both arcs of that circle become slerp arcs,
                           C⁰ at the turning key (``reversal="slerp"``)
    antipodal arcs         the two arcs of a segment come within 0.1π of antipodal    ValueError
                           (ARC_ANGLE_LIMIT): that segment becomes Slerp(kᵢ, kᵢ₊₁),
                           C⁰ at its ends (``antipodal="slerp"``)
    =====================  =========================================================  ==============

    ``B.fallbacks`` lists every replacement made (:class:`Fallback`), with the
    keys by their index in the user's sequence.  Each ``"raise"`` refusal is a
    ``ValueError`` naming the keys and the remedy.  Path length: every segment
    of an accepted curve is at most 4× the key-to-key angle (an arc spanning
    MAX_SPAN is ``(MAX_SPAN/2)/sin(MAX_SPAN/2)`` = 3.49× its chord's angle;
    tested on random sequences, hypothesis test in tests/test_blend_classes.py).

    Outputs are float64 and unit to a few ulps on every path (the formula is
    unit in exact arithmetic; the rounding is removed by normalizing).

    Parameters
    ----------
    keys : array_like, sequence of quaternions or scipy Rotation
        An (n, 4) array (float64, float32 or float16; integers and sympy
        numbers), a sequence of n unit quaternions (sympy Quaternions or
        4-sequences), or a scipy ``Rotation`` stack; n ≥ 2
        (:func:`quatsym.keys.parse_keys`).  Exact keys (no floats)
        additionally allow exact segment expressions (:meth:`segment_expr`);
        evaluation is always in floats.
    times : array_like or None, optional
        n strictly increasing key times (default ``0, 1, …, n − 1``).
    parametrization : str, optional
        A name in :data:`PARAMETRIZATIONS` (default ``"linear"``;
        ``"c1"`` makes the curve C¹ in t at the knots, for any times, see
        :func:`c1_parametrization`).
    end_condition : str, optional
        A name in :data:`END_CONDITIONS` (default ``"circle"``): the
        rule on the first and last segment (module docstring).
    scalar_first : bool, optional
        ``False`` declares 4-sequences and array rows as ``(x, y, z, w)``
        (scipy's order); default True.
    shortest_path : bool or None, optional
        ``True`` flips key signs first so that ⟨kᵢ, kᵢ₊₁⟩ ≥ 0 (the same
        rotations; then ``B(tᵢ) = ±kᵢ``); default None: True for a scipy
        Rotation, False otherwise.
    hold, flat, reversal, antipodal : {"slerp", "raise"}, optional
        The fallback for each input class of the table (default ``"slerp"``).
    extrapolate : {"raise", "clamp"}, optional
        ``"raise"`` (default: t outside the domain, beyond ``END_ULPS`` = 64
        ulps of the domain's scale, is a ValueError) or ``"clamp"`` (t is
        clamped to the domain: B is the end key there, its derivatives 0).

    Attributes
    ----------
    keys : numpy.ndarray, shape (n, 4)
        The keys as floats, scalar first (after any ``shortest_path`` flips).
    times : numpy.ndarray, shape (n,)
        The key times.
    domain : tuple of float
        ``(t₀, tₙ₋₁)``.
    circles : tuple of Circle
        The n − 2 float :class:`~quatsym.circle.Circle` objects
        (circle j through keys j, j+1, j+2; NaN entries for degenerate triples).
    fallbacks : tuple of Fallback
        Every replacement made (:class:`Fallback`).
    exact_keys : tuple of sympy.Quaternion or None
        The exact keys, or None for float keys.

    Raises
    ------
    ValueError
        for the keys listed in the table and the module docstring (each message
        names the keys), an unknown option.
    TypeError
        for unsupported objects (one short line), sympy Quaternions with
        ``scalar_first=False``.

    Examples
    --------
    >>> keys = np.array([[1., 0, 0, 0], [.8, .6, 0, 0], [0, .6, .8, 0], [0, 0, .6, .8]])
    >>> B = CircularBlend(keys)
    >>> bool(np.allclose(B([0.0, 1.0, 2.0, 3.0]), keys)), B(1.5).shape, B(np.linspace(0, 3, 7)).shape
    (True, (4,), (7, 4))
    >>> B(3.5)
    Traceback (most recent call last):
    ...
    ValueError: t must lie in [0, 3]; got values from 3.5 to 3.5

    A nod (keys 0°, 23°, 6°, 29°, 11° about one axis) turns back at every key:
    the great-circle arcs replace the long way round.

    >>> nod = np.array([[np.cos(a / 2), 0, 0, np.sin(a / 2)] for a in np.radians([0, 23, 6, 29, 11])])
    >>> N = CircularBlend(nod)
    >>> [str(f) for f in N.fallbacks][0]
    'reversal at keys 0, 1, 2: segment(s) 0, 1 use great-circle arcs'
    >>> CircularBlend(nod, reversal="raise")
    Traceback (most recent call last):
    ...
    ValueError: quatsym.CircularBlend: keys 0, 1, 2: the keys turn back (a nod or an A-B-A swing): ...

    Key times, and scalar-last input:

    >>> T = CircularBlend(keys, times=[0.0, 0.5, 2.0, 2.25], parametrization="c1")
    >>> T.domain, bool(np.allclose(T(2.0), keys[2]))
    ((0.0, 2.25), True)
    >>> bool(np.allclose(CircularBlend(np.roll(keys, -1, axis=1), scalar_first=False).keys, keys))
    True
    """

    def __init__(
        self,
        keys: ArrayLike | Sequence[QuaternionLike] | Any,
        *,
        times: ArrayLike | None = None,
        parametrization: str = "linear",
        end_condition: str = "circle",
        scalar_first: bool = True,
        shortest_path: bool | None = None,
        hold: str = "slerp",
        flat: str = "slerp",
        reversal: str = "slerp",
        antipodal: str = "slerp",
        extrapolate: str = "raise",
    ) -> None:
        function = "quatsym.CircularBlend"
        if not isinstance(parametrization, str) or parametrization not in PARAMETRIZATIONS:
            raise ValueError(
                f"unknown parametrization {parametrization!r}; "
                f"choose one of {sorted(PARAMETRIZATIONS)}"
            )
        if not isinstance(end_condition, str) or end_condition not in END_CONDITIONS:
            raise ValueError(
                f"unknown end_condition {end_condition!r}; choose one of {list(END_CONDITIONS)}"
            )
        self.options = {}
        for name, value in (("hold", hold), ("flat", flat), ("reversal", reversal), ("antipodal", antipodal)):
            if not isinstance(value, str) or value not in FALLBACKS:
                raise ValueError(f"{function}: {name} must be one of {list(FALLBACKS)}, got {value!r}")
            self.options[name] = value
        if not isinstance(extrapolate, str) or extrapolate not in EXTRAPOLATE:
            raise ValueError(f"{function}: extrapolate must be one of {list(EXTRAPOLATE)}, got {extrapolate!r}")
        parsed = parse_keys(keys, times=times, scalar_first=scalar_first, shortest_path=shortest_path,
                            function=function)
        self.parsed = parsed
        self.parametrization = parametrization
        self.end_condition = end_condition
        self.extrapolate = extrapolate
        self.shortest_path = parsed.shortest_path
        self._map = PARAMETRIZATIONS[parametrization]
        self.exact_keys: tuple[Quaternion, ...] | None = parsed.exact
        arr = parsed.values
        self.keys = arr
        self.n = arr.shape[0]
        self.times = parsed.times
        self._h = parsed.durations
        sums = np.linalg.norm(arr[1:] + arr[:-1], axis=1)
        if np.any(sums <= CIRCLE_TOLERANCE):
            i = int(np.flatnonzero(sums <= CIRCLE_TOLERANCE)[0])
            raise ValueError(
                f"keys[{i}] and keys[{i + 1}] are antipodal (keys[{i + 1}] = -keys[{i}], "
                f"|keys[{i}] + keys[{i + 1}]| = {sums[i]:.3g} <= {CIRCLE_TOLERANCE:g}): the same "
                "rotation, between which the blend would make a full turn; pass shortest_path=True "
                "(scipy's rule), remove the repeat or put a key between them"
            )
        self._exact_circles: tuple[Circle, ...] | None = None
        self._circles: tuple[Circle, ...] | None = None
        self._build(arr)

    # ---------------------------------------------------------------- construction

    def _refuse(self, reason: str, keys: Sequence[int]) -> None:
        ks = ", ".join(map(str, keys))
        raise ValueError(f"quatsym.CircularBlend: keys {ks}: {_REMEDY[reason]}")

    def _build(self, k: Floats) -> None:
        """Classify every side, triple and segment; build the per-segment arc tables."""
        n, h = self.n, self._h
        c1 = self.parametrization == "c1"
        omega, e = _tangents(k[:-1], k[1:])  # per segment: angle, tangent at kᵢ towards kᵢ₊₁
        chord = np.linalg.norm(k[1:] - k[:-1], axis=1)
        self._omega, self._e = omega, e
        noise = self.parsed.noise
        neighbour = np.zeros(n - 1)
        if n > 2:
            neighbour[1:] = chord[:-1]
            neighbour[:-1] = np.maximum(neighbour[:-1], chord[1:])
        hold = (chord <= 16 * noise) | ((neighbour > 0) & (chord <= HOLD_RATIO * neighbour))
        fallbacks: list[Fallback] = []
        # per segment i: left and right arc tables (3, 4), τ range [τ0, τ1] and slopes (a, b)
        m = n - 1
        seg = np.arange(m)
        gc = _great_circle(k[:-1], e, np.zeros(m))  # segment i's great circle, C(0) = kᵢ
        XL, XR = gc.copy(), gc.copy()
        L0, L1, R0, R1 = np.zeros(m), omega.copy(), np.zeros(m), omega.copy()
        LA, LB, RA, RB = np.ones(m), np.ones(m), np.ones(m), np.ones(m)
        # where each arc comes from, for the exact arcs (segment_arcs): ("circle", j, side),
        # ("great", j, side) (circle j's great-circle limit with "c1") or ("slerp", i, "")
        self._left_source: list[tuple[str, int, str]] = [("slerp", int(i), "") for i in seg]
        self._right_source: list[tuple[str, int, str]] = [("slerp", int(i), "") for i in seg]
        self._circle_class = np.zeros(max(n - 2, 0), dtype=int)  # 0 circle, 1 hold, 2 flat, 3 reversal
        if n >= 3:
            q0, q1, q2 = k[:-2], k[1:-1], k[2:]
            v1, v2 = q1 - q0, q2 - q1
            n1, n2 = chord[:-1], chord[1:]
            cos_phi = np.sum(v1 * v2, axis=1) / (n1 * n2 + (n1 * n2 == 0))
            sin_phi = np.sqrt(np.clip(1 - cos_phi**2, 0, 1))
            dmin = np.minimum(n1, n2)
            flat_limit = np.cbrt(noise / np.maximum(dmin, noise))
            is_hold = hold[:-1] | hold[1:]
            is_flat = ~is_hold & (sin_phi <= flat_limit)
            d = _float_circles(q0, q1, q2, check=False)
            self._arrays = d
            beta, theta = d["beta"], d["theta"]
            with np.errstate(invalid="ignore"):
                long_way = ~((beta <= MAX_SPAN) & (theta - beta <= MAX_SPAN) & (beta > 0) & (theta > beta))
            is_rev = ~is_hold & ((is_flat & (cos_phi < 0)) | (~is_flat & long_way))
            is_flat &= ~is_rev
            cls = np.where(is_hold, 1, np.where(is_rev, 3, np.where(is_flat, 2, 0)))
            self._circle_class = cls
            names = {1: "hold", 2: "flat", 3: "reversal"}
            for j in np.flatnonzero(cls):
                reason = names[int(cls[j])]
                if self.options[reason] == "raise":
                    self._refuse(reason, (int(j), int(j) + 1, int(j) + 2))
                fallbacks.append(Fallback(reason, (int(j), int(j) + 1, int(j) + 2), (int(j), int(j) + 1)))
            w = h[:-1] / (h[:-1] + h[1:])  # circle j's share of time on its first arc
            ok = cls == 0
            cuv = np.stack([d["center"], d["u"], d["v"]], axis=1)
            # circle j: right arc of segment j (0 → β), left arc of segment j + 1 (β → θ)
            bp = omega[:-1]
            tp = omega[:-1] + omega[1:]
            sb = np.where(ok, beta, bp)
            st = np.where(ok, theta, tp)
            R1[:-1] = sb
            L0[1:], L1[1:] = sb, st
            XR[:-1] = np.where(ok[:, None, None], cuv, gc[:-1])
            XL[1:] = np.where(ok[:, None, None], cuv, _great_circle(k[1:-1], e[1:], bp))
            smooth = c1 & ((cls == 0) | (cls == 2))
            with np.errstate(invalid="ignore", divide="ignore"):
                RB[:-1] = np.where(smooth, st * w / sb, 1.0)
                LA[1:] = np.where(smooth, st * (1 - w) / (st - sb), 1.0)
            for c in range(n - 2):
                if ok[c] or smooth[c]:
                    kind = "circle" if ok[c] else "great"
                    self._right_source[c] = (kind, c, "right")
                    self._left_source[c + 1] = (kind, c, "left")
        # end segments
        ends = [0, m - 1] if self.end_condition == "slerp" or n == 2 else []
        tables = [XL, XR, L0, L1, R0, R1, LA, LB, RA, RB]
        for i in ends:
            self._set_great(tables, i)
        if self.end_condition == "circle" and n > 2:
            XL[0], L0[0], L1[0], LA[0], LB[0] = XR[0], R0[0], R1[0], RA[0], RB[0]
            self._left_source[0] = self._right_source[0]
            XR[-1], R0[-1], R1[-1], RA[-1], RB[-1] = XL[-1], L0[-1], L1[-1], LA[-1], LB[-1]
            self._right_source[-1] = self._left_source[-1]
        elif self.end_condition == "reflect" and n > 2:
            XL[0], L0[0], L1[0], LA[0], LB[0] = gc[0], 0.0, omega[0], 1.0, 1.0
            self._left_source[0] = ("slerp", 0, "")
            XR[-1], R0[-1], R1[-1], RA[-1], RB[-1] = gc[-1], 0.0, omega[-1], 1.0, 1.0
            self._right_source[-1] = ("slerp", m - 1, "")
        self._tables = tables
        self._finish_tables()
        # antipodal arcs: check every segment on a grid (with a Lipschitz margin)
        far = self._arc_angle_bound() > ARC_ANGLE_LIMIT
        for i in np.flatnonzero(far):
            if self.options["antipodal"] == "raise":
                self._refuse("antipodal", (int(i), int(i) + 1))
            fallbacks.append(Fallback("antipodal", (int(i), int(i) + 1), (int(i),)))
            self._set_great(tables, int(i))
        if far.any():
            self._finish_tables()
        self.fallbacks: tuple[Fallback, ...] = tuple(fallbacks)

    def _set_great(self, tables: list[Floats], i: int) -> None:
        """Segment i becomes Slerp(kᵢ, kᵢ₊₁; s): both arcs on its great circle, linear."""
        XL, XR, L0, L1, R0, R1, LA, LB, RA, RB = tables
        gc = _great_circle(self.keys[i : i + 1], self._e[i : i + 1], np.zeros(1))[0]
        XL[i], XR[i] = gc, gc
        L0[i], R0[i], L1[i], R1[i] = 0.0, 0.0, self._omega[i], self._omega[i]
        LA[i], LB[i], RA[i], RB[i] = 1.0, 1.0, 1.0, 1.0
        self._left_source[i] = self._right_source[i] = ("slerp", i, "")

    def _finish_tables(self) -> None:
        XL, XR = self._tables[0], self._tables[1]
        self._x6 = np.concatenate([XL, XR], axis=1)
        self._gram = np.einsum("sic,sjc->sij", XL, XR)

    def _arc_angle_bound(self) -> Floats:
        """Per segment, a bound on max_s ∠(L(s), R(s)).

        First (len L + len R)/2 (both arcs join kᵢ to kᵢ₊₁, so going round
        through either end, 2∠(L(s), R(s)) ≤ len L + len R); where that exceeds
        :data:`ARC_ANGLE_LIMIT`, the maximum on a grid of 65 values of s plus
        (Δs/2)·1.25·max(|L′| + |R′|).
        """
        XL, XR, L0, L1, R0, R1 = self._tables[:6]
        length = 0.5 * (np.linalg.norm(XL[:, 1], axis=1) * np.abs(L1 - L0)
                        + np.linalg.norm(XR[:, 1], axis=1) * np.abs(R1 - R0))
        check = np.flatnonzero(length > ARC_ANGLE_LIMIT)
        if not check.size:
            return length
        g = _GRID.size
        seg = np.repeat(check, g)
        s = np.tile(_GRID, check.size)
        a, da, b, db = self._arcs(seg, s)
        ang = 2 * np.arctan2(np.linalg.norm(a - b, axis=1), np.linalg.norm(a + b, axis=1)).reshape(-1, g)
        speed = (np.linalg.norm(da, axis=1) + np.linalg.norm(db, axis=1)).reshape(-1, g)
        length[check] = ang.max(axis=1) + 0.5 * (_GRID[1] - _GRID[0]) * 1.25 * speed.max(axis=1)
        return length

    @property
    def circles(self) -> tuple[Circle, ...]:
        """The n − 2 float circles; circle j passes through keys j, j+1, j+2 (built on first use).

        >>> B = CircularBlend(np.array([[1., 0, 0, 0], [0, 1, 0, 0], [-1, 0, 0, 0]]))
        >>> B.circles[0].case, B.circles[0].theta
        (<CircleCase.Q2_OPPOSITE: 1>, 3.141592653589793)
        """
        if self._circles is None:
            if self.n < 3:
                self._circles = ()
            else:
                d = self._arrays
                self._circles = tuple(
                    Circle(
                        d["center"][j], d["u"][j], d["v"][j], float(d["beta"][j]),
                        float(d["theta"][j]), CircleCase(int(d["case"][j])),
                        float(d["radius"][j]),
                    )
                    for j in range(self.n - 2)
                )
        return self._circles

    @property
    def domain(self) -> tuple[float, float]:
        """(t₀, tₙ₋₁), the key times' range.

        >>> CircularBlend(np.array([[1., 0, 0, 0], [0, 1, 0, 0]]), times=[2, 5]).domain
        (2.0, 5.0)
        """
        return float(self.times[0]), float(self.times[-1])

    # ---------------------------------------------------------------- helpers

    def __repr__(self) -> str:
        ends = "" if self.end_condition == "circle" else f", end_condition={self.end_condition!r}"
        return f"CircularBlend(n={self.n}, parametrization={self.parametrization!r}{ends})"

    def _locate(self, t: ArrayLike) -> tuple[bool, NDArray[np.intp], Floats, Floats, NDArray[np.bool_]]:
        """(scalar, segment, s, 1/duration, outside) for t (clamped ends; see ``extrapolate``)."""
        a, scalar, outside = locate_parameter(t, self.times, self.extrapolate)
        seg, s, inv_h = segment_of(a, self.times)
        return scalar, seg, s, inv_h, outside

    #: samples are processed in chunks of this many (keeps temporaries in cache).
    CHUNK = 8192

    def _taus(self, seg: NDArray[np.intp], s: Floats) -> tuple[Floats, Floats, Floats, Floats]:
        """Circle parameters (τ_L, τ_R) of segments ``seg`` at ``s`` and their s-derivatives."""
        XL, XR, L0, L1, R0, R1, LA, LB, RA, RB = self._tables
        l0, lspan, r0, rspan = L0[seg], L1[seg] - L0[seg], R0[seg], R1[seg] - R0[seg]
        if self.parametrization == "linear":
            return l0 + s * lspan, r0 + s * rspan, lspan, rspan
        pl, dpl = _rq(s, LA[seg], LB[seg])
        pr, dpr = _rq(s, RA[seg], RB[seg])
        return l0 + lspan * pl, r0 + rspan * pr, lspan * dpl, rspan * dpr

    def _arcs(self, seg: NDArray[np.intp], s: Floats) -> tuple[Floats, Floats, Floats, Floats]:
        """(L, dL/ds, R, dR/ds) of segments ``seg`` at ``s`` (arrays (m, 4))."""
        tl, tr, dtl, dtr = self._taus(seg, s)
        m = s.size
        coef = np.empty((m, 12))  # (1, cos τ_L, sin τ_L, 1, cos τ_R, sin τ_R) and their s-derivatives
        coef[:, 0] = coef[:, 3] = 1.0
        coef[:, 6] = coef[:, 9] = 0.0
        np.cos(tl, out=coef[:, 1])
        np.sin(tl, out=coef[:, 2])
        np.cos(tr, out=coef[:, 4])
        np.sin(tr, out=coef[:, 5])
        coef[:, 7] = -coef[:, 2] * dtl
        coef[:, 8] = coef[:, 1] * dtl
        coef[:, 10] = -coef[:, 5] * dtr
        coef[:, 11] = coef[:, 4] * dtr
        out = np.empty((4, m, 4))
        groups = self._groups(seg)
        spans = ((0, 3, 0), (6, 9, 0), (3, 6, 3), (9, 12, 3))  # (coef columns, table rows from)
        if groups is None:
            x6 = self._x6[seg]
            for k, (lo, hi, r) in enumerate(spans):
                out[k] = np.einsum("mk,mkc->mc", coef[:, lo:hi], x6[:, r : r + 3])
        else:
            for i, a0, a1 in groups:
                x = self._x6[i]
                for k, (lo, hi, r) in enumerate(spans):
                    out[k, a0:a1] = coef[a0:a1, lo:hi] @ x[r : r + 3]
        return out[0], out[1], out[2], out[3]

    def _chunks(self, t: ArrayLike, evaluate: Callable[[NDArray[np.intp], Floats, Floats], Floats],
                order: int) -> Floats:
        scalar, seg, s, inv_h, outside = self._locate(t)
        out = np.empty((s.size, 4))
        for k in range(0, s.size, self.CHUNK):  # a loop over chunks, not samples
            sl = slice(k, k + self.CHUNK)
            out[sl] = evaluate(seg[sl], s[sl], inv_h[sl])
        if order and outside.any():
            out[outside] = 0.0
        return out[0] if scalar else out

    # ---------------------------------------------------------------- evaluation

    def __call__(self, t: ArrayLike) -> Floats:
        """B(t): shape (4,) for a float t, (m, 4) for t of shape (m,); float64, unit to a few ulps.

        >>> B = CircularBlend(np.array([[1., 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]))
        >>> np.round(B(2.0), 12) + 0.0
        array([0., 0., 1., 0.])
        """
        return self._chunks(t, self._value, 0)

    def _value(self, seg: NDArray[np.intp], s: Floats, inv_h: Floats) -> Floats:
        """Slerp(L, R; s) = a L + b R with the weights of :func:`quatsym.numeric.slerp_weights`.

        ⟨L, R⟩ comes from the segment's Gram matrix, so L and R are never
        formed: B = (a α, b γ) · X₆ — the same formula as
        ``numeric.slerp(L, R, s)``, with fewer passes over the samples.
        """
        tau_l, tau_r, _, _ = self._taus(seg, s)
        m = s.size
        alpha = np.empty((m, 6))
        alpha[:, 0] = 1.0
        np.cos(tau_l, out=alpha[:, 1])
        np.sin(tau_l, out=alpha[:, 2])
        alpha[:, 3] = 1.0
        np.cos(tau_r, out=alpha[:, 4])
        np.sin(tau_r, out=alpha[:, 5])
        groups = self._groups(seg)
        if groups is None:  # scattered segments: gather each sample's tables
            g = self._gram[seg]
            dot = np.einsum("mi,mij,mj->m", alpha[:, :3], g, alpha[:, 3:])
        else:  # runs of one segment (sorted t): one small matrix product per run
            dot = np.empty(m)
            for i, lo, hi in groups:
                dot[lo:hi] = np.einsum("mi,mi->m", alpha[lo:hi, :3] @ self._gram[i], alpha[lo:hi, 3:])
        # cos(Ω/2) = |L + R|/2 = √((1 + ⟨L, R⟩)/2), sin(Ω/2) = |L − R|/2 = √((1 − ⟨L, R⟩)/2)
        nd = np.sqrt(np.clip(1.0 - dot, 0.0, None))
        ns = np.sqrt(np.clip(1.0 + dot, 0.0, None))
        omega = 2.0 * np.arctan2(nd, ns)
        a, b = numeric.slerp_weights(omega, s)
        alpha[:, :3] *= a[:, None]
        alpha[:, 3:] *= b[:, None]
        if groups is None:
            out = np.einsum("mk,mkc->mc", alpha, self._x6[seg])
        else:
            out = np.empty((m, 4))
            for i, lo, hi in groups:
                out[lo:hi] = alpha[lo:hi] @ self._x6[i]
        out /= np.sqrt(np.einsum("mc,mc->m", out, out))[:, None]
        return out

    #: a run-per-segment evaluation pays off when runs average at least this many samples.
    MIN_RUN = 64

    def _groups(self, seg: NDArray[np.intp]) -> list[tuple[int, int, int]] | None:
        """``[(segment, start, stop), ...]`` if ``seg`` is in long sorted runs, else None."""
        starts = np.flatnonzero(np.diff(seg)) + 1
        if starts.size + 1 > seg.size / self.MIN_RUN:
            return None
        bounds = np.concatenate([[0], starts, [seg.size]])
        return [(int(seg[lo]), int(lo), int(hi)) for lo, hi in zip(bounds[:-1], bounds[1:], strict=True)]

    def derivative(self, t: ArrayLike) -> Floats:
        """dB/dt, the derivative of the quaternion (not ω), analytic: the chain rule through slerp.

        With ``a = Lᵢ(s)``, ``b = Rᵢ(s)`` and ``Ω = ∠(a, b)``, the same curve
        as ``Slerp(a, b; s)`` is ``f(1−s, Ω) a + f(s, Ω) b`` with
        ``f(c, Ω) = sin(cΩ)/sin Ω``, so

            dB/ds = f(1−s) a′ + f(s) b′ − ∂_c f(1−s) a + ∂_c f(s) b
                    + (∂_Ω f(1−s) a + ∂_Ω f(s) b) Ω′,

        ``Ω′ = (a − b)·(a′ − b′) / (|a − b| cos(Ω/2))``
        (:func:`quatsym.numeric.slerp_derivative`), and ``dB/dt = dB/ds /
        (tᵢ₊₁ − tᵢ)``.  At a knot ``t = tᵢ`` (0 < i < n−1) this is the
        derivative of segment i (the right-hand derivative).  The angular
        velocity is :meth:`angular_velocity`.

        >>> B = CircularBlend(np.array([[1., 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]))
        >>> h = 1e-6
        >>> fd = (B(0.7 + h) - B(0.7 - h)) / (2 * h)
        >>> bool(np.allclose(B.derivative(0.7), fd, atol=1e-8))
        True
        """
        return self._chunks(t, self._velocity, 1)

    def _velocity(self, seg: NDArray[np.intp], s: Floats, inv_h: Floats) -> Floats:
        a, da, b, db = self._arcs(seg, s)
        value, d = numeric.slerp_derivative(a, da, b, db, s, np.ones_like(s))
        d = d - np.sum(d * value, axis=1, keepdims=True) * value  # tangent to S³ at B
        return d * inv_h[:, None]

    def angular_velocity(self, t: ArrayLike, frame: str = "body") -> Floats:
        """ω(t): ``"body"`` 2 Im(B̄ B′), ``"space"`` 2 Im(B′ B̄) (rad per unit t), shape (3,) or (m, 3).

        scipy's conventions: the quaternion B is the rotation R (``qs.to_scipy``);
        ``frame="body"`` is the ω with R′ = R [ω]×, the one
        ``RotationSpline(times, rotations)(t, 1)`` returns (tested);
        ``frame="space"`` is R ω, with R′ = [ω]× R.  Analytic (from
        :meth:`derivative`); invariant under B → −B.

        >>> B = CircularBlend(np.array([[1., 0, 0, 0], [0, 0, 0, 1]]))   # a half-turn about z
        >>> B.angular_velocity(0.5).round(12) + 0.0
        array([0.        , 0.        , 3.14159265])
        """
        if frame not in ("body", "space"):
            raise ValueError(f"frame must be 'body' or 'space', got {frame!r}")
        scalar, seg, s, inv_h, outside = self._locate(t)
        out = np.empty((s.size, 3))
        for k in range(0, s.size, self.CHUNK):  # one pass: value and derivative together
            sl = slice(k, k + self.CHUNK)
            a, da, b, db = self._arcs(seg[sl], s[sl])
            value, d = numeric.slerp_derivative(a, da, b, db, s[sl], np.ones(a.shape[0]))
            w = _omega(value, d, frame == "body")
            out[sl] = w * (2 * inv_h[sl])[:, None]
        out[outside] = 0.0
        return out[0] if scalar else out

    def angular_acceleration(self, t: ArrayLike, frame: str = "body") -> Floats:
        """dω/dt, analytic: ``"body"`` 2 Im(B̄ B″) (RotationSpline's ``(t, 2)``), ``"space"`` 2 Im(B″ B̄).

        (B̄′B′ = |B′|² is real, so dω_body/dt = 2 Im(B̄ B″), and α_space = R α_body.)
        B″ is the second derivative through slerp and the arcs
        (``quatsym.numeric.slerp_second_derivative``), divided by the
        segment's duration squared; a knot uses segment i, like :meth:`derivative`.

        >>> B = CircularBlend(np.array([[1., 0, 0, 0], [0, 0, 0, 1]]))   # constant ω
        >>> bool(np.allclose(B.angular_acceleration(0.5), 0, atol=1e-12))
        True
        """
        if frame not in ("body", "space"):
            raise ValueError(f"frame must be 'body' or 'space', got {frame!r}")
        scalar, seg, s, inv_h, outside = self._locate(t)
        out = np.empty((s.size, 3))
        for k in range(0, s.size, self.CHUNK):
            sl = slice(k, k + self.CHUNK)
            a, da, dda, b, db, ddb = self._arcs2(seg[sl], s[sl])
            value, _, d2 = numeric.slerp_second_derivative(a, da, dda, b, db, ddb, s[sl])
            value = value / np.sqrt(np.einsum("mc,mc->m", value, value))[:, None]
            out[sl] = _omega(value, d2, frame == "body") * (2 * inv_h[sl] ** 2)[:, None]
        out[outside] = 0.0
        return out[0] if scalar else out

    def _arcs2(self, seg: NDArray[np.intp], s: Floats) -> tuple[Floats, Floats, Floats, Floats, Floats, Floats]:
        """(L, L′, L″, R, R′, R″) of segments ``seg`` at ``s`` (s-derivatives, arrays (m, 4))."""
        XL, XR, L0, L1, R0, R1, LA, LB, RA, RB = self._tables
        x6 = self._x6[seg]
        out = []
        for t0, t1, fa, fb, r in ((L0, L1, LA, LB, 0), (R0, R1, RA, RB, 3)):
            span = t1[seg] - t0[seg]
            if self.parametrization == "linear":
                phi, dphi, ddphi = s, np.ones_like(s), np.zeros_like(s)
            else:
                phi, dphi, ddphi = _rq2(s, fa[seg], fb[seg])
            tau, dtau, ddtau = t0[seg] + span * phi, span * dphi, span * ddphi
            c, si = np.cos(tau)[:, None], np.sin(tau)[:, None]
            u, v = x6[:, r + 1], x6[:, r + 2]
            tangent = -si * u + c * v
            out += [x6[:, r] + c * u + si * v, dtau[:, None] * tangent,
                    ddtau[:, None] * tangent - (dtau**2)[:, None] * (c * u + si * v)]
        return out[0], out[1], out[2], out[3], out[4], out[5]

    # ---------------------------------------------------------------- exact

    @property
    def exact_circles(self) -> tuple[Circle, ...]:
        """The n − 2 exact circles (only for exact keys; computed on first use).

        >>> B = CircularBlend([(1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0)])
        >>> B.exact_circles[0].beta, B.exact_circles[0].center
        (2*pi/3, 1/3 + 1/3*i + 1/3*j + 0*k)
        """
        if self.exact_keys is None:
            raise ValueError("exact circles need exact keys (no floats)")
        if self._exact_circles is None:
            k = self.exact_keys
            self._exact_circles = tuple(
                circle_through(k[j], k[j + 1], k[j + 2]) for j in range(self.n - 2)
            )
        return self._exact_circles

    def segment_arcs(self, i: int, s: Scalar) -> tuple[Quaternion, Quaternion]:
        """(Lᵢ(s), Rᵢ(s)): the exact left and right arcs of segment i as sympy Quaternions.

        On an end segment with one arc (``end_condition`` ``"circle"`` or
        ``"slerp"``) both are that arc; the phantom arcs of ``"reflect"`` and
        ``"slerp"`` are ``Slerp(k₀, k₁; s)`` and ``Slerp(kₙ₋₂, kₙ₋₁; s)``.

        >>> s = sympy.Symbol('s', real=True)
        >>> B = CircularBlend([(1, 0, 0, 0), (0, 1, 0, 0), (-1, 0, 0, 0)])
        >>> B.segment_arcs(0, s)[1]
        cos(pi*s/2) + sin(pi*s/2)*i + 0*j + 0*k
        >>> CircularBlend([(1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0)], end_condition="reflect").segment_arcs(0, s)[0]
        cos(pi*s/2) + sin(pi*s/2)*i + 0*j + 0*k
        """
        if not (isinstance(i, (int, np.integer)) and 0 <= i <= self.n - 2):
            raise ValueError(f"segment index must be an integer in [0, {self.n - 2}], got {i!r}")
        if self.n == 2:
            raise ValueError("a blend of 2 keys is plain slerp: it has no circle arcs")
        if self.exact_keys is None:
            raise ValueError("exact circles need exact keys (no floats)")
        return self._exact_arc(self._left_source[i], i, s), self._exact_arc(self._right_source[i], i, s)

    def _share(self, j: int) -> Any:
        """Circle j's share of time on its first arc, h_j/(h_j + h_{j+1}), exactly (1/2 without times)."""
        h0, h1 = self._h[j], self._h[j + 1]
        if h0 == h1:
            return sympy.Rational(1, 2)
        return sympy.nsimplify(h0 / (h0 + h1), rational=True)

    def _exact_arc(self, source: tuple[str, int, str], i: int, s: Scalar) -> Quaternion:
        """One arc of segment i exactly, from its source (see :meth:`_build`)."""
        kind, j, side = source
        k = self.exact_keys
        assert k is not None
        if kind == "slerp":
            return exact_slerp(k[i], k[i + 1], s)
        extra = {"share": self._share(j)} if self.parametrization == "c1" else {}
        if kind == "circle":
            c = self.exact_circles[j]
            return c.at(self._map(s, c.beta, c.theta, side, **extra)[0])
        # the great-circle limit of circle j: pseudo angles Ω_j, Ω_j + Ω_{j+1}, speeds matched
        from .algebra import norm

        def angle(p: Quaternion, q: Quaternion) -> Any:
            return 2 * sympy.atan2(norm(q - p), norm(q + p))

        beta = angle(k[j], k[j + 1])
        theta = beta + angle(k[j + 1], k[j + 2])
        tau = self._map(s, beta, theta, side, **extra)[0]
        if side == "right":
            return exact_slerp(k[j], k[j + 1], tau / beta)
        return exact_slerp(k[j + 1], k[j + 2], (tau - beta) / (theta - beta))

    def segment_expr(self, i: int, s: Scalar) -> Quaternion:
        """Bᵢ(s) = Slerp(Lᵢ(s), Rᵢ(s); s) exactly (sympy Quaternion, s may be a symbol).

        Built from the exact circles and :func:`quatsym.slerp`; end segments
        are their single arc (``end_condition`` ``"circle"``, ``"slerp"``) or
        blended with the phantom arc (``"reflect"``), ``n = 2`` is
        ``Slerp(k₀, k₁; s)``.  For symbolic
        ``s`` the slerp formula is built on generic quaternions and the arcs are
        substituted into it (unsimplified; a number ``s`` is evaluated exactly).
        At ``s = 0`` or ``1`` the symbolic formula is 0/0 — substitute numbers
        by calling ``segment_expr(i, value)`` instead.

        >>> s = sympy.Symbol('s', real=True)
        >>> B = CircularBlend([(1, 0, 0, 0), (0, 1, 0, 0), (-1, 0, 0, 0)])
        >>> B.segment_expr(1, sympy.Integer(1))
        (-1) + 0*i + 0*j + 0*k
        >>> B.segment_expr(0, s)
        cos(pi*s/2) + sin(pi*s/2)*i + 0*j + 0*k
        """
        if self.exact_keys is None:
            raise ValueError("segment_expr needs exact keys (no floats)")
        function, twin = "quatsym.CircularBlend.segment_expr", "quatsym.CircularBlend(keys)(t)"
        s = require_single_parameter(function, twin, "s", s)
        require_exact_or_symbolic(function, twin, s=s)
        value = sympy.sympify(s) if s is not None else None
        if not isinstance(value, sympy.Expr) or value.is_extended_real is False:
            raise TypeError(f"{function}: s must be one real number or sympy expression, got {s!r}")
        if self.n == 2:
            if not (isinstance(i, (int, np.integer)) and i == 0):
                raise ValueError(f"segment index must be 0 for 2 keys, got {i!r}")
            return exact_slerp(self.exact_keys[0], self.exact_keys[1], s)
        a, b = self.segment_arcs(i, s)
        if self._left_source[i] == self._right_source[i]:  # one arc: Slerp(X, X; s) = X
            return a
        if not sympy.sympify(s).free_symbols:
            return exact_slerp(a, b, s)
        # Slerp of two generic (symbolic, taken-unit) quaternions, then the arcs
        # substituted in: the same expression as exact_slerp(a, b, s) up to
        # simplification, but without trig-simplifying |Im(ā b)|² inside log,
        # which takes sympy minutes for these arcs.
        p = Quaternion(*sympy.symbols("p_w p_x p_y p_z", real=True, cls=sympy.Dummy))
        q = Quaternion(*sympy.symbols("q_w q_x q_y q_z", real=True, cls=sympy.Dummy))
        generic = exact_slerp(p, q, s)
        sub = dict(zip(components(p), components(a), strict=True))
        sub.update(zip(components(q), components(b), strict=True))
        return Quaternion(*[c.xreplace(sub) for c in components(generic)])
