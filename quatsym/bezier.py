"""Bézier curves by de Casteljau, and the parabolic blend (homework Problem 4).

* ``lin(a, b, t) = (1 − t) a + t b``, the straight line through a (t = 0) and
  b (t = 1);
* ``bezier(points, t)``: de Casteljau — repeated ``lin`` of neighbouring
  points until one is left (degree ``len(points) − 1``);
* ``parabolic_blend(P0, Q1, Q2, P3, t) =
  lin(lin(P0, P3, t), lin(Q1, Q2, t), 2(1 − t)t)``;
* ``parabolic_blend_controls``: the cubic control points
  ``P1 = (2Q1 + P3)/3``, ``P2 = (P0 + 2Q2)/3`` of the same curve, and its
  inverse ``parabolic_blend_corners``: ``Q1 = (3P1 − P3)/2``,
  ``Q2 = (3P2 − P0)/2``.  (Each inner control mixes a corner with the
  *far* end point: ``lin(P0, P3, t)`` carries P3 into the start of the
  curve.  The guess ``P1 = (P0 + 2Q1)/3`` is wrong; see notebook 04.)

Everything here uses only ``+`` and multiplication by a scalar, so one
implementation serves every kind of point (all control points of one call
must be of one kind):

* **scalars** — sympy expressions or real numbers (one coordinate);
* **sympy Matrix** points of one shape (points of Rⁿ, exact or symbolic);
* **sympy Quaternion** points (H as the vector space R⁴);
* **numpy** points: arrays (or lists/tuples of numbers) of one shape
  ``(..., dim)``, the last axis holding the coordinates.

Which of these kinds a point is, is its container; whether numbers are exact,
float or symbolic is decided by :mod:`quatsym.kinds` (numpy points must be
numbers: symbolic ones raise ``TypeError``, as does a symbolic ``t`` with them).

``t`` is a real scalar (number or sympy expression).  With numpy points ``t``
may also be an array: it gets a trailing axis, so ``t`` of shape ``(m,)``
with points of shape ``(dim,)`` (or ``(m, dim)``) gives ``(m, dim)``.  Numeric
input must be finite; bad input raises ``ValueError`` (empty list, mismatched
shapes, NaN/inf) or ``TypeError`` (mixed or unsupported kinds).

The spherical analogue — ``lin`` replaced by slerp on S³ — is Shoemake's
SQUAD; ``interpolate=`` in :func:`bezier` and :func:`parabolic_blend` makes
that substitution.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, TypeAlias

import numpy as np
from numpy.typing import ArrayLike

from .kinds import Kind, Scalar, kind_of, symbols_of

if TYPE_CHECKING:
    import sympy
    from sympy.algebras.quaternion import Quaternion

    from .algebra import require_finite
else:  # imported on first use: ``import quatsym`` does not load sympy
    from ._lazy import Quaternion, lazy_function, sympy

    require_finite = lazy_function("quatsym.algebra", "require_finite")

#: A control point: a scalar, a sympy Matrix or Quaternion, or a numpy point (array, list, tuple).
Point: TypeAlias = Any
#: The parameter: a real scalar, or for numpy points also an array.
Parameter: TypeAlias = Scalar | ArrayLike
#: ``f(a, b, t)`` used in place of :func:`lin`.
Interpolate: TypeAlias = Callable[[Any, Any, Any], Any]

__all__ = [
    "lin",
    "bezier",
    "cubic_bezier",
    "parabolic_blend",
    "parabolic_blend_controls",
    "parabolic_blend_corners",
]


# --------------------------------------------------------------------------
# validation: one kind of point per call, finite numbers, one shape
# --------------------------------------------------------------------------


def _nonfinite_number(x: Any) -> bool:
    """True when ``x`` is a number (Python, numpy or sympy) that is NaN or infinite."""
    if isinstance(x, numbers.Real) and not isinstance(x, sympy.Basic):
        return not math.isfinite(x)
    x = sympy.sympify(x)
    return bool(x.is_number and (x.has(sympy.nan, sympy.zoo) or x.is_finite is False))


def _kind(p: Point) -> str:
    """The container kind of a control point (the exact / float / symbolic kind is :func:`quatsym.kinds.kind_of`)."""
    if isinstance(p, Quaternion):
        return "quaternion"
    if isinstance(p, sympy.MatrixBase):
        return "matrix"
    if isinstance(p, (np.ndarray, list, tuple)):
        return "array"
    if isinstance(p, (sympy.Expr, numbers.Real)):
        return "scalar"
    raise TypeError(
        f"unsupported control point type {type(p).__name__}: use a number, a sympy "
        "expression, a sympy Matrix, a sympy Quaternion or a numpy array"
    )


def _kind_or_none(p: Point) -> Kind | None:
    try:
        return kind_of(p)
    except TypeError:  # strings, None, ...: reported by the caller
        return None


def _as_array(p: Point, name: str) -> np.ndarray:
    if _kind_or_none(p) is Kind.SYMBOLIC:
        syms = ", ".join(map(str, symbols_of(p)))
        raise TypeError(
            f"{name} has the symbols {syms}: numpy points must be numbers (use sympy.Matrix for "
            "symbolic points)"
        )
    if isinstance(p, np.ndarray) and p.dtype.kind not in "biuf":
        raise TypeError(
            f"{name} is a numpy array of dtype {p.dtype}: numpy points must be real "
            "numbers (use sympy.Matrix for symbolic points)"
        )
    try:
        a = np.asarray(p, dtype=float)
    except (TypeError, ValueError) as exc:
        raise TypeError(
            f"{name} = {p!r} is not an array of real numbers (use sympy.Matrix for "
            "symbolic points)"
        ) from exc
    if a.ndim == 0:
        raise ValueError(f"{name} must have shape (..., dim); pass a plain number for a scalar")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} contains NaN or infinite values")
    return a


def _check_points(points: Sequence[Point], names: Sequence[str]) -> tuple[str, list[Any]]:
    """Validate control points; return their common kind and the (converted) points."""
    points = list(points)
    if not points:
        raise ValueError("a Bézier curve needs at least one control point, got an empty list")
    kinds = [_kind(p) for p in points]
    if len(set(kinds)) > 1:
        found = ", ".join(f"{n}: {k}" for n, k in zip(names, kinds, strict=False))
        raise TypeError(f"control points must all be of one kind, got {found}")
    kind = kinds[0]
    if kind == "array":
        points = [_as_array(p, n) for p, n in zip(points, names, strict=False)]
    elif kind == "quaternion":
        for p, n in zip(points, names, strict=False):
            require_finite(p, n)
    else:
        for p, n in zip(points, names, strict=False):
            entries = list(p) if kind == "matrix" else [p]
            if any(_nonfinite_number(e) for e in entries):
                raise ValueError(f"{n} = {p} has a NaN or infinite entry")
            if isinstance(p, sympy.Basic) and any(
                sympy.sympify(e).is_real is False for e in entries
            ):
                raise ValueError(f"{n} = {p} is not real")
    if kind in ("array", "matrix"):
        shapes = [p.shape for p in points]
        if len(set(shapes)) > 1:
            found = ", ".join(f"{n}: {s}" for n, s in zip(names, shapes, strict=False))
            raise ValueError(f"control points have mismatched shapes ({found})")
    return kind, points


def _check_t(t: Parameter, kind: str, points: list[Any]) -> Any:
    """Validate ``t`` against the kind of the points; return it ready for ``lin``."""
    if isinstance(t, (np.ndarray, list, tuple)):
        if kind not in ("array", "scalar"):
            raise TypeError(f"an array of t needs numpy control points, not {kind} points")
        ta = _as_t_array(t)
        if kind == "scalar":
            if any(isinstance(p, sympy.Basic) for p in points):
                raise TypeError(
                    "an array of t needs numpy or plain-number control points, not sympy ones"
                )
            return ta
        if ta.ndim:
            ta = ta[..., None]
            try:
                np.broadcast_shapes(ta.shape, points[0].shape)
            except ValueError as exc:
                raise ValueError(
                    f"t of shape {ta.shape[:-1]} does not broadcast against control points of "
                    f"shape {points[0].shape} (expected (dim,) or t.shape + (dim,))"
                ) from exc
        return ta
    if not isinstance(t, (sympy.Expr, numbers.Real)) or isinstance(t, Quaternion):
        raise TypeError(f"t must be a real number or sympy expression, got {type(t).__name__}")
    if _nonfinite_number(t):
        raise ValueError(f"t must be finite, got {t}")
    if isinstance(t, sympy.Basic):
        if t.is_real is False:
            raise ValueError(f"t must be real, got {t}")
        if kind == "array":
            if kind_of(t) is Kind.SYMBOLIC:
                raise TypeError(
                    f"numpy control points need a numeric t, got {t} (use sympy points "
                    "for symbolic t)"
                )
            return float(t)
    return t


def _as_t_array(t: ArrayLike) -> np.ndarray:
    try:
        ta = np.asarray(t, dtype=float)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"an array of t must hold real numbers, got {t!r}") from exc
    if not np.all(np.isfinite(ta)):
        raise ValueError("t contains NaN or infinite values")
    return ta


def _lin(a: Any, b: Any, t: Any) -> Any:
    return (1 - t) * a + t * b


def _casteljau(points: list[Any], t: Any, interpolate: Interpolate) -> Any:
    while len(points) > 1:
        points = [interpolate(a, b, t) for a, b in zip(points[:-1], points[1:], strict=True)]
    return points[0]


def _require_callable(interpolate: object) -> None:
    if not callable(interpolate):
        raise TypeError(f"interpolate must be callable like lin(a, b, t), got {interpolate!r}")


# --------------------------------------------------------------------------
# the curves
# --------------------------------------------------------------------------


def lin(a: Point, b: Point, t: Parameter) -> Point:
    """lin(a, b, t) = (1 − t) a + t b.

    Parameters
    ----------
    a, b : scalar, sympy.Matrix, sympy.Quaternion or numpy.ndarray
        Control points of one kind (scalars, sympy Matrices of one shape,
        sympy Quaternions, or numpy arrays of one shape ``(..., dim)``).
    t : float, sympy.Expr or numpy.ndarray
        A real number or sympy expression; for numpy points also an array,
        broadcast as ``t[..., None]`` against the coordinate axis.

    Returns
    -------
    point
        The point on the line, of the same kind as ``a`` and ``b``.

    Raises
    ------
    ValueError
        mismatched shapes, NaN/inf, non-real input.
    TypeError
        mixed or unsupported kinds of point.

    Examples
    --------
    >>> t = sympy.Symbol('t', real=True)
    >>> a, b = sympy.symbols('a b', real=True)
    >>> sympy.expand(lin(a, b, t))
    -a*t + a + b*t
    >>> lin(sympy.Matrix([0, 2]), sympy.Matrix([4, 0]), sympy.Rational(1, 4)).T
    Matrix([[1, 3/2]])
    >>> lin(Quaternion(1, 0, 0, 0), Quaternion(0, 0, 0, 1), sympy.Rational(1, 2))
    1/2 + 0*i + 0*j + 1/2*k
    >>> lin(np.array([0.0, 0.0]), np.array([2.0, 4.0]), np.array([0.0, 0.5, 1.0]))
    array([[0., 0.],
           [1., 2.],
           [2., 4.]])

    See also
    --------
    bezier, quatsym.slerp
    """
    kind, (a, b) = _check_points([a, b], ["a", "b"])
    return _lin(a, b, _check_t(t, kind, [a, b]))


def bezier(points: Sequence[Point], t: Parameter, *, interpolate: Interpolate | None = None) -> Point:
    """B(t) by de Casteljau: [P₀, …, Pₙ] → [lin(Pₖ, Pₖ₊₁, t)]ₖ, repeated until one point is left.

    This is the Bézier curve ``B(t) = Σₖ C(n, k) (1 − t)ⁿ⁻ᵏ tᵏ Pₖ`` of degree
    ``n = len(points) − 1`` (the Bernstein form); ``B(0) = P₀``, ``B(1) = Pₙ``.

    Parameters
    ----------
    points : sequence of points
        A non-empty sequence of control points of one kind (see :func:`lin`).
    t : float, sympy.Expr or numpy.ndarray
        A real scalar, or for numpy points an array (see :func:`lin`).
    interpolate : callable, optional
        ``f(a, b, t)``, used in place of ``lin``
        (e.g. :func:`quatsym.numeric.slerp` for a spherical de Casteljau).  It
        does its own checking: the points and ``t`` are passed on unchanged.

    Returns
    -------
    point
        The point B(t), of the same kind as the control points.

    Raises
    ------
    ValueError
        empty ``points``, mismatched shapes, NaN/inf.
    TypeError
        mixed or unsupported kinds, non-callable ``interpolate``.

    Examples
    --------
    >>> t = sympy.Symbol('t', real=True)
    >>> p0, p1, p2 = sympy.symbols('p0 p1 p2', real=True)
    >>> sympy.factor(bezier([p0, p1, p2], t) - ((1 - t)**2*p0 + 2*t*(1 - t)*p1 + t**2*p2))
    0
    >>> bezier([(0, 0), (1, 2), (2, 0)], 0.5)
    array([1., 1.])
    >>> bezier([], t)
    Traceback (most recent call last):
    ...
    ValueError: a Bézier curve needs at least one control point, got an empty list

    See also
    --------
    cubic_bezier, lin
    """
    if interpolate is not None:
        _require_callable(interpolate)
        points = list(points)
        if not points:
            raise ValueError("a Bézier curve needs at least one control point, got an empty list")
        return _casteljau(points, t, interpolate)
    points = list(points)
    kind, points = _check_points(points, [f"P{k}" for k in range(len(points))])
    return _casteljau(points, _check_t(t, kind, points), _lin)


def cubic_bezier(
    P0: Point, P1: Point, P2: Point, P3: Point, t: Parameter, *, interpolate: Interpolate | None = None
) -> Point:
    """B(t) = (1 − t)³ P₀ + 3(1 − t)²t P₁ + 3(1 − t)t² P₂ + t³ P₃, by de Casteljau.

    The degree-3 case of :func:`bezier`; same parameters, kinds and errors.

    Examples
    --------
    >>> t = sympy.Symbol('t', real=True)
    >>> cubic_bezier(0, 0, 1, 1, t).expand()
    -2*t**3 + 3*t**2
    >>> cubic_bezier(sympy.Matrix([0, 0]), sympy.Matrix([0, 1]),
    ...              sympy.Matrix([1, 1]), sympy.Matrix([1, 0]), sympy.Rational(1, 2)).T
    Matrix([[1/2, 3/4]])

    See also
    --------
    bezier, parabolic_blend
    """
    return bezier([P0, P1, P2, P3], t, interpolate=interpolate)


def parabolic_blend(
    P0: Point, Q1: Point, Q2: Point, P3: Point, t: Parameter, *, interpolate: Interpolate | None = None
) -> Point:
    """γ(t) = lin(lin(P₀, P₃, t), lin(Q₁, Q₂, t), 2(1 − t)t).

    The chord P₀P₃ and the corner segment Q₁Q₂ are both traversed with
    parameter t, and the two moving points are blended with the parabolic
    weight 2(1 − t)t (0 at the ends, 1/2 at t = 1/2).  γ is the cubic Bézier
    curve with controls :func:`parabolic_blend_controls`.  With
    ``interpolate=quatsym.numeric.slerp`` and unit quaternions this is
    Shoemake's ``squad(P₀, P₃, Q₁, Q₂; t)`` on S³.

    Parameters
    ----------
    P0, P3 : point
        The end points.
    Q1, Q2 : point
        The corner points (all four of one kind, see :func:`lin`).
    t : float, sympy.Expr or numpy.ndarray
        A real scalar, or for numpy points an array (see :func:`lin`).
    interpolate : callable, optional
        ``f(a, b, t)``, used in place of ``lin``
        (passed the points and ``t`` unchanged; it does its own checking).

    Returns
    -------
    point
        The point γ(t), of the same kind as the inputs.

    Raises
    ------
    ValueError
        mismatched shapes, NaN/inf.
    TypeError
        mixed or unsupported kinds, non-callable ``interpolate``.

    Examples
    --------
    >>> t = sympy.Symbol('t', real=True)
    >>> p0, q1, q2, p3 = sympy.symbols('p0 q1 q2 p3', real=True)
    >>> sympy.expand(parabolic_blend(p0, q1, q2, p3, t)).subs(t, 0)
    p0
    >>> parabolic_blend(np.array([0.0, 0.0]), np.array([0.0, 2.0]),
    ...                 np.array([2.0, 2.0]), np.array([2.0, 0.0]), 0.5)
    array([1., 1.])

    See also
    --------
    parabolic_blend_controls, parabolic_blend_corners, cubic_bezier
    """
    if interpolate is not None:
        _require_callable(interpolate)
        tt: Any = np.asarray(t, dtype=float) if isinstance(t, (list, tuple)) else t
        return interpolate(interpolate(P0, P3, tt), interpolate(Q1, Q2, tt), 2 * (1 - tt) * tt)
    kind, (P0, Q1, Q2, P3) = _check_points([P0, Q1, Q2, P3], ["P0", "Q1", "Q2", "P3"])
    t = _check_t(t, kind, [P0, Q1, Q2, P3])
    return _lin(_lin(P0, P3, t), _lin(Q1, Q2, t), 2 * (1 - t) * t)


def parabolic_blend_controls(P0: Point, Q1: Point, Q2: Point, P3: Point) -> tuple[Point, Point]:
    """(P₁, P₂) = ((2Q₁ + P₃)/3, (P₀ + 2Q₂)/3): the cubic Bézier controls of the parabolic blend.

    ``cubic_bezier(P0, P1, P2, P3, t) == parabolic_blend(P0, Q1, Q2, P3, t)``
    identically in t (proven in ``notebooks/04_parabolic_blend.ipynb``).
    Inverse: :func:`parabolic_blend_corners`.

    Parameters
    ----------
    P0, Q1, Q2, P3 : point
        The end and corner points, of one kind (see :func:`lin`).

    Returns
    -------
    (P1, P2) : tuple
        The two inner cubic control points, of the same kind.

    Raises
    ------
    ValueError, TypeError
        as for :func:`lin`.

    Examples
    --------
    >>> p0, q1, q2, p3 = sympy.symbols('p0 q1 q2 p3', real=True)
    >>> parabolic_blend_controls(p0, q1, q2, p3)
    (p3/3 + 2*q1/3, p0/3 + 2*q2/3)
    >>> parabolic_blend_controls(np.array([0.0, 0.0]), np.array([3.0, 3.0]),
    ...                          np.array([6.0, 3.0]), np.array([9.0, 0.0]))
    (array([5., 2.]), array([4., 2.]))
    """
    _, (P0, Q1, Q2, P3) = _check_points([P0, Q1, Q2, P3], ["P0", "Q1", "Q2", "P3"])
    return (2 * Q1 + P3) / 3, (P0 + 2 * Q2) / 3


def parabolic_blend_corners(P0: Point, P1: Point, P2: Point, P3: Point) -> tuple[Point, Point]:
    """(Q₁, Q₂) = ((3P₁ − P₃)/2, (3P₂ − P₀)/2): the parabolic-blend corners of a cubic Bézier.

    The inverse of :func:`parabolic_blend_controls`; since it is defined for
    every ``P0, P1, P2, P3``, every cubic Bézier curve is a parabolic blend.

    Parameters
    ----------
    P0, P1, P2, P3 : point
        The cubic control points, of one kind (see :func:`lin`).

    Returns
    -------
    (Q1, Q2) : tuple
        The two corner points, of the same kind.

    Raises
    ------
    ValueError, TypeError
        as for :func:`lin`.

    Examples
    --------
    >>> p0, p1, p2, p3 = sympy.symbols('p0 p1 p2 p3', real=True)
    >>> parabolic_blend_corners(p0, p1, p2, p3)
    (3*p1/2 - p3/2, -p0/2 + 3*p2/2)
    >>> parabolic_blend_corners(0, 5, 4, 9)
    (3.0, 6.0)
    """
    _, (P0, P1, P2, P3) = _check_points([P0, P1, P2, P3], ["P0", "P1", "P2", "P3"])
    return (3 * P1 - P3) / 2, (3 * P2 - P0) / 2
