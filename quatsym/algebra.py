"""Quaternion algebra over sympy's ``sympy.algebras.quaternion.Quaternion``.

Conventions, stated once for the whole package:

* A quaternion is ``q = w + x i + y j + z k``; components are always listed
  **scalar first**, ``(w, x, y, z)``, as in the homework's ``cos θ + sin θ v``.
* The product is Hamilton's: ``i² = j² = k² = ijk = −1``.
* ``Im H`` (pure quaternions, ``w = 0``) is identified with ``R³`` and ``H``
  with ``R⁴``; ``S³`` is the set of unit quaternions.
* "Unit" for **numeric** input is checked: exact numbers must satisfy
  ``|q|² = 1`` exactly, floats within :data:`UNIT_TOLERANCE`.  **Symbolic**
  input (components with free symbols) cannot be checked and is *taken* to be
  unit; state that assumption when you prove something with it (see
  :func:`quatsym.verify.unit`).

These are free functions, not a subclass: sympy rebuilds every result as a
plain ``Quaternion``, so a subclass would be lost after the first ``*``.

**The exact and the float path.**  Input is *exact* (integers, integer numpy
arrays, ``Rational``, ``sqrt(2)/2`` …), *symbolic* (free symbols) or *float*
(Python and numpy floats, float arrays, sympy ``Float``); one module,
:mod:`quatsym.kinds`, decides which, for every function that cares.  The rule:

* the exact maps that have a float twin in :mod:`quatsym.numeric` —
  ``exp``, ``log``, ``power``, ``polar``, ``slerp``, ``slerp_shortest`` — take
  exact or symbolic input and one value of their parameter; float input or an
  array of ``t`` raises ``TypeError`` naming the twin (``quatsym.slerp takes
  exact or symbolic input; got a float array for p — use
  quatsym.numeric.slerp for floats, or sympy.Rational for exact numbers``);
* the float twins take numbers of either kind — sympy ``Quaternion`` s and
  sequences of them included, converted to floats — and refuse symbolic
  input with a ``TypeError`` naming the exact function;
* dual-path functions (``circle_through``, ``bisector_center``,
  ``circumcenter``, ``stereographic``, ``case_rule``, ``homework_rule``,
  ``bezier``, ``cubic_bezier``) take both: all exact → exact sympy result,
  any float → numpy result; the curves (``CircularBlend``, ``SlerpChain``,
  ``Squad``, ``BezierS3``) take exact or float keys and evaluate in floats
  (``CircularBlend.segment_expr`` gives exact segments for exact keys);
* the arithmetic of this module (conversions, products, ``dot``, ``norm``,
  ``conjugate``, ``inverse``, ``require_unit`` …) computes with whatever sympy
  numbers it is given, ``Float`` included (``from_array`` makes them), since
  no transcendental function is evaluated on them.
"""

from __future__ import annotations

import numbers
from collections.abc import Sequence
from typing import Any

import numpy as np
import sympy
from numpy.typing import ArrayLike, NDArray
from sympy.algebras.quaternion import Quaternion

from .kinds import Kind, QuaternionLike, Scalar, VectorLike, float_array, kind_of

__all__ = [
    "UNIT_TOLERANCE",
    "Quaternion",
    "as_quaternion",
    "as_vector",
    "pure",
    "scalar_part",
    "vector_part",
    "components",
    "to_matrix",
    "to_tuple",
    "to_array",
    "from_array",
    "dot",
    "norm",
    "norm_squared",
    "angle",
    "vdot",
    "cross",
    "commutator",
    "conjugate",
    "inverse",
    "unit_vector",
    "symbolic_quaternion",
    "is_numeric",
    "require_finite",
    "require_unit",
]

#: Floats count as unit when ``abs(|q| - 1) <= UNIT_TOLERANCE``.
UNIT_TOLERANCE = 1e-9


# --------------------------------------------------------------------------
# conversions
# --------------------------------------------------------------------------


def _is_sequence(obj: object) -> bool:
    return isinstance(obj, (Sequence, np.ndarray, sympy.MatrixBase)) and not isinstance(
        obj, (str, bytes)
    )


def _flat(obj: Any) -> list[Any]:
    if isinstance(obj, sympy.MatrixBase):
        return list(obj)
    if isinstance(obj, np.ndarray):
        return list(obj.reshape(-1))
    return list(obj)


def as_quaternion(q: QuaternionLike | Scalar) -> Quaternion:
    """Return ``q`` as a sympy ``Quaternion`` (scalar first).

    Accepts a ``Quaternion``, a 4-sequence ``(w, x, y, z)`` (tuple, list,
    sympy Matrix or numpy array), or a real scalar ``w`` (giving ``w + 0``).

    Examples
    --------
    >>> as_quaternion((1, 2, 3, 4))
    1 + 2*i + 3*j + 4*k
    >>> as_quaternion(sympy.Rational(1, 2))
    1/2 + 0*i + 0*j + 0*k
    """
    if isinstance(q, Quaternion):
        return q
    if _is_sequence(q):
        items = _flat(q)
        if len(items) != 4:
            raise ValueError(
                f"a quaternion needs 4 components (w, x, y, z), got {len(items)}"
            )
        return Quaternion(*[sympy.sympify(c) for c in items])
    if isinstance(q, (numbers.Number, sympy.Expr)):
        return Quaternion(sympy.sympify(q), 0, 0, 0)
    raise TypeError(f"cannot interpret {type(q).__name__} as a quaternion")


def as_vector(v: VectorLike) -> sympy.Matrix:
    """Return a 3-vector (pure quaternion or 3-sequence) as a 3×1 sympy Matrix.

    Examples
    --------
    >>> as_vector(Quaternion(0, 1, 2, 3)).T
    Matrix([[1, 2, 3]])
    """
    if isinstance(v, Quaternion):
        if v.a.is_zero is False:
            raise ValueError(f"expected a pure quaternion (scalar part 0), got {v}")
        return sympy.Matrix([v.b, v.c, v.d])
    if _is_sequence(v):
        items = _flat(v)
        if len(items) != 3:
            raise ValueError(f"a vector in Im H needs 3 components, got {len(items)}")
        return sympy.Matrix([sympy.sympify(c) for c in items])
    raise TypeError(f"cannot interpret {type(v).__name__} as a 3-vector")


def pure(v: VectorLike) -> Quaternion:
    """The pure quaternion ``0 + v₁i + v₂j + v₃k`` of a 3-vector ``v``.

    Examples
    --------
    >>> pure((1, 0, 0))
    0 + 1*i + 0*j + 0*k
    """
    if isinstance(v, Quaternion):
        as_vector(v)  # validates the scalar part
        return v
    x, y, z = as_vector(v)
    return Quaternion(0, x, y, z)


def scalar_part(q: QuaternionLike) -> sympy.Expr:
    """Re q = w.

    >>> scalar_part((1, 2, 3, 4))
    1
    """
    return as_quaternion(q).a


def vector_part(q: QuaternionLike) -> sympy.Matrix:
    """Im q = (x, y, z) as a 3×1 Matrix.

    >>> vector_part((1, 2, 3, 4)).T
    Matrix([[2, 3, 4]])
    """
    q = as_quaternion(q)
    return sympy.Matrix([q.b, q.c, q.d])


def components(q: QuaternionLike | Scalar) -> tuple[sympy.Expr, sympy.Expr, sympy.Expr, sympy.Expr]:
    """``(w, x, y, z)`` as a tuple of sympy expressions.

    >>> components(Quaternion(1, 2, 3, 4))
    (1, 2, 3, 4)
    """
    q = as_quaternion(q)
    return (q.a, q.b, q.c, q.d)


to_tuple = components


def to_matrix(q: QuaternionLike) -> sympy.Matrix:
    """``q`` as a 4×1 sympy Matrix ``(w, x, y, z)ᵀ`` (a point of R⁴).

    >>> to_matrix((1, 2, 3, 4)).T
    Matrix([[1, 2, 3, 4]])
    """
    return sympy.Matrix(components(q))


def to_array(q: QuaternionLike) -> NDArray[np.float64]:
    """``q`` as a float numpy array of shape (4,), scalar first.

    >>> to_array(Quaternion(1, 0, 0, 0))
    array([1., 0., 0., 0.])
    """
    return float_array(components(q), "q", "quatsym.to_array", None)


def from_array(a: ArrayLike) -> Quaternion:
    """A float array of shape (4,) (scalar first) as a sympy Quaternion of Floats.

    >>> from_array([0.5, 0.5, 0.5, 0.5])
    0.5 + 0.5*i + 0.5*j + 0.5*k
    """
    a = float_array(a, "a", "quatsym.from_array", None)
    if a.shape != (4,):
        raise ValueError(f"expected shape (4,), got {a.shape}")
    return Quaternion(*[sympy.Float(float(c)) for c in a])


# --------------------------------------------------------------------------
# R⁴ and R³ geometry
# --------------------------------------------------------------------------


def dot(p: QuaternionLike, q: QuaternionLike) -> sympy.Expr:
    """Euclidean inner product in R⁴: ``⟨p, q⟩ = Re(p q̄)``.

    >>> dot((1, 2, 3, 4), (1, 0, 0, 1))
    5
    """
    return sum(a * b for a, b in zip(components(p), components(q), strict=True))


def norm_squared(q: QuaternionLike) -> sympy.Expr:
    """|q|² = w² + x² + y² + z².

    >>> norm_squared((1, 2, 3, 4))
    30
    """
    return dot(q, q)


def norm(q: QuaternionLike) -> sympy.Expr:
    """|q| = √(w² + x² + y² + z²).

    >>> norm((1, 1, 1, 1))
    2
    """
    return sympy.sqrt(norm_squared(q))


def angle(p: QuaternionLike, q: QuaternionLike) -> sympy.Expr:
    """Angle between p and q as vectors of R⁴, in [0, π].

    Computed as ``atan2(√(|p|²|q|² − ⟨p, q⟩²), ⟨p, q⟩)`` (Lagrange's identity
    gives the sine part), which stays accurate near 0 and π, unlike ``acos``.

    >>> angle((1, 0, 0, 0), (0, 1, 0, 0))
    pi/2
    >>> angle((1, 0, 0, 0), (1, 1, 0, 0))
    pi/4
    """
    c = dot(p, q)
    return sympy.atan2(sympy.sqrt(sympy.expand(norm_squared(p) * norm_squared(q) - c**2)), c)


def vdot(u: VectorLike, v: VectorLike) -> sympy.Expr:
    """Dot product of two vectors of Im H = R³ (pure quaternions or 3-sequences).

    >>> vdot((1, 2, 3), Quaternion(0, 1, 1, 1))
    6
    """
    return as_vector(u).dot(as_vector(v))


def cross(u: VectorLike, v: VectorLike) -> Quaternion | sympy.Matrix:
    """Cross product u × v in R³; a pure Quaternion if either input is one.

    For pure quaternions, ``u v = −u·v + u × v``.

    >>> cross(Quaternion(0, 1, 0, 0), Quaternion(0, 0, 1, 0))
    0 + 0*i + 0*j + 1*k
    >>> cross((1, 0, 0), (0, 1, 0)).T
    Matrix([[0, 0, 1]])
    """
    w = as_vector(u).cross(as_vector(v))
    if isinstance(u, Quaternion) or isinstance(v, Quaternion):
        return Quaternion(0, *w)
    return w


def commutator(p: QuaternionLike, q: QuaternionLike) -> Quaternion:
    """[p, q] = p q − q p  (= 2 Im p × Im q).

    >>> commutator((0, 1, 0, 0), (0, 0, 1, 0))
    0 + 0*i + 0*j + 2*k
    """
    p, q = as_quaternion(p), as_quaternion(q)
    return p * q - q * p


def conjugate(q: QuaternionLike) -> Quaternion:
    """q̄ = w − x i − y j − z k.

    >>> conjugate((1, 2, 3, 4))
    1 + (-2)*i + (-3)*j + (-4)*k
    """
    q = as_quaternion(q)
    return Quaternion(q.a, -q.b, -q.c, -q.d)


def inverse(q: QuaternionLike) -> Quaternion:
    """q⁻¹ = q̄ / |q|²; raises ``ValueError`` for q = 0.

    >>> inverse((0, 2, 0, 0))
    0 + (-1/2)*i + 0*j + 0*k
    """
    q = as_quaternion(q)
    n2 = norm_squared(q)
    if sympy.sympify(n2).is_zero:
        raise ValueError("the zero quaternion has no inverse")
    c = conjugate(q)
    return Quaternion(*[sympy.cancel(x / n2) for x in components(c)])


def unit_vector(phi: Scalar, psi: Scalar) -> Quaternion:
    """The pure unit quaternion with polar angle φ and azimuth ψ::

        v = sin φ cos ψ i + sin φ sin ψ j + cos φ k,

    so |v| = 1 holds identically (after ``trigsimp``), with no side condition.

    >>> phi, psi = sympy.symbols('phi psi', real=True)
    >>> v = unit_vector(phi, psi)
    >>> sympy.trigsimp(norm_squared(v))
    1
    """
    return Quaternion(
        0, sympy.sin(phi) * sympy.cos(psi), sympy.sin(phi) * sympy.sin(psi), sympy.cos(phi)
    )


def symbolic_quaternion(name: str) -> Quaternion:
    """A quaternion of four real symbols ``name_w, name_x, name_y, name_z``.

    >>> symbolic_quaternion('p')
    p_w + p_x*i + p_y*j + p_z*k
    """
    return Quaternion(*sympy.symbols(f"{name}_w {name}_x {name}_y {name}_z", real=True))


# --------------------------------------------------------------------------
# validation
# --------------------------------------------------------------------------


def is_numeric(q: QuaternionLike | Scalar) -> bool:
    """True when every component is a number: ``q`` is exact or float, not symbolic (:mod:`quatsym.kinds`).

    >>> is_numeric((1, 0, 0, 0)), is_numeric(symbolic_quaternion('q')), is_numeric((0.6, 0.8, 0, 0))
    (True, False, True)
    """
    return kind_of(components(q)) is not Kind.SYMBOLIC


def require_finite(q: QuaternionLike, what: str = "q") -> None:
    """Raise ``ValueError`` if a numeric component of ``q`` is NaN or infinite.

    >>> require_finite((1, 0, 0, 0))
    >>> require_finite((sympy.nan, 0, 0, 0), "p")
    Traceback (most recent call last):
    ...
    ValueError: p has a non-finite component (nan): (nan, 0, 0, 0)
    """
    for c in components(q):
        c = sympy.sympify(c)
        if c.is_number and (c.has(sympy.nan) or c.is_finite is False or c.has(sympy.zoo)):
            raise ValueError(f"{what} has a non-finite component ({c}): {components(q)}")


def require_unit(q: QuaternionLike, what: str = "q") -> Quaternion:
    """Return ``q`` as a Quaternion after checking that it lies on S³.

    Numeric input: exact numbers need ``|q|² = 1`` exactly; floats need
    ``abs(|q| − 1) ≤ UNIT_TOLERANCE``.  NaN/inf raise.  Symbolic input is
    taken to be unit (nothing can be checked) and returned unchanged.

    >>> require_unit((0, 0, 0, 1))
    0 + 0*i + 0*j + 1*k
    >>> require_unit((1, 1, 0, 0))
    Traceback (most recent call last):
    ...
    ValueError: q must be a unit quaternion, but |q|^2 = 2
    """
    q = as_quaternion(q)
    require_finite(q, what)
    if not is_numeric(q):
        return q
    n2 = sympy.sympify(norm_squared(q))
    if kind_of(q) is Kind.FLOAT:
        n = float(sympy.sqrt(n2))
        if abs(n - 1.0) > UNIT_TOLERANCE:
            raise ValueError(
                f"{what} must be a unit quaternion (|{what}| = 1 within {UNIT_TOLERANCE:g}), "
                f"but |{what}| = {n!r}"
            )
        return q
    d = sympy.nsimplify(n2 - 1) if not n2.is_Rational else n2 - 1
    zero = d.is_zero
    if zero is None:
        zero = abs(sympy.N(d, 50)) < sympy.Float("1e-40")
    if not zero:
        raise ValueError(f"{what} must be a unit quaternion, but |{what}|^2 = {n2}")
    return q
