"""The circle of R⁴ = H through three distinct unit quaternions (homework step 1–2).

Conventions (see :mod:`quatsym.algebra`): quaternions are scalar first,
``(w, x, y, z)``, and H is identified with R⁴.

For distinct ``q₀, q₁, q₂ ∈ S³`` the circle through them is

    C(t) = C + cos t · u + sin t · v,     C(0) = q₀,  C(β) = q₁,  C(θ) = q₂,

with ``0 < β < θ < 2π`` (the arc from q₀ to q₂ *through* q₁; θ = 2π would put q₂ at q₀).  It lies in the
affine plane M of the three points and, because M ∩ S³ is a circle containing
them, on S³: ``|C(t)| = 1``.

Construction (homework step 1, **checked**): with midpoints ``M₁ = (q₀+q₁)/2``,
``M₂ = (q₁+q₂)/2``, chords ``v₁ = q₁ − q₀``, ``v₂ = q₂ − q₁`` and the
bisector directions ``d₁ = v₁ − (v₁·v₂/|v₂|²) v₂`` (⊥ v₂) and
``d₂ = v₂ − (v₁·v₂/|v₁|²) v₁`` (⊥ v₁) — the homework calls them w₁, w₂, the
names it uses again in step 2 for other vectors, so notebooks 05 and 06 call
them d₁, d₂ — the bisectors in M are ``M₁ + λ d₂`` and ``M₂ + μ d₁``.
Dotting ``M₁ + λ d₂ = M₂ + μ d₁`` with ``v₂`` gives

    λ = |v₁|² (v₁·v₂ + |v₂|²) / (2 (|v₁|²|v₂|² − (v₁·v₂)²)),   C = M₁ + λ d₂.

Orientation (homework step 2, **corrected**): ``u = q₀ − C``, ``uₖ = qₖ − C``,
``pₖ = uₖ − (uₖ·u/|u|²) u`` (the component of uₖ orthogonal to u; the
homework's ``wₖ`` is ``pₖ`` scaled to length |u|), ``αₖ = ∠(u, uₖ) ∈ (0, π]``.
In the plane M, ``p₁ = ±|p₁|/|p₂| p₂`` unless one of them is 0, which gives the
five cases of :class:`CircleCase`:

=========================  =====================  ===========  ===========
case                        v (length |u|)         β            θ
=========================  =====================  ===========  ===========
``Q1_OPPOSITE`` (u₁ = −u)   −w₂                    α₁ = π       2π − α₂
``Q2_OPPOSITE`` (u₂ = −u)   w₁                     α₁           α₂ = π
``OPPOSITE_SIDES``          w₁                     α₁           2π − α₂
``SAME_SIDE_Q1_NEARER``     w₁                     α₁           α₂
``SAME_SIDE_Q2_NEARER``     **−w₂** (= −w₁)        2π − α₁      2π − α₂
=========================  =====================  ===========  ===========

(Float input: in the three cases with ``p₁ ∥ p₂`` the same ``v`` is built from
the longer of ``p₁, p₂`` — better conditioned when q₁ or q₂ is nearly opposite q₀.)

The homework sets ``v = w₂`` in the last case; that puts q₂ at ``t = α₂``
before q₁, and ``C(2π − α₂)`` is then the mirror image of q₂, not q₂ — the
correct choice is ``v = −w₂`` (the table above; tested).

One implementation of this logic (``_construct``) serves both paths; only
the arithmetic *backend* differs:

* **exact** (rational / algebraic numbers, integer numpy arrays, sympy
  ``Quaternion`` or sequences): comparisons are decided by sympy (``is_zero``
  / ``is_positive`` after ``simplify``); results are exact sympy expressions,
  never Floats;
* **float** (any float input, float numpy arrays): comparisons use the relative
  tolerance :data:`CIRCLE_TOLERANCE`, the case logic runs on arrays of circles
  with ``np.where``-style selection (no Python loop per circle).

Which path a call takes is decided by :func:`quatsym.kinds.kind_of` (all
exact → exact, any float → float), as everywhere in quatsym.

Float input whose triangle is too degenerate for an accurate answer is refused
(see :data:`CONDITION_LIMIT`), never answered with a garbage circle.

For proofs of the construction itself, :func:`bisector_center` with
``check=False`` evaluates the step-1 formula on symbolic points (no
validation).  The tools that *check* the rules — the rule table for a given
case, the homework's literal rule, random triples on known circles — are in
:mod:`quatsym.circle_rules`.
Strings and bools are refused with a TypeError naming the point.
"""

from __future__ import annotations

import enum
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import numeric
from .kinds import Kind, QuaternionLike, Scalar, kind_of

if TYPE_CHECKING:
    import sympy
    from sympy.algebras.quaternion import Quaternion

    from .algebra import as_quaternion, components, require_unit
else:  # sympy and the exact algebra are imported on first exact use
    from ._lazy import Quaternion, lazy_function, sympy

    as_quaternion = lazy_function("quatsym.algebra", "as_quaternion")
    components = lazy_function("quatsym.algebra", "components")
    require_unit = lazy_function("quatsym.algebra", "require_unit")

__all__ = [
    "CIRCLE_TOLERANCE",
    "CONDITION_LIMIT",
    "CircleCase",
    "Circle",
    "CircleWorking",
    "circle_working",
    "circle_through",
    "bisector_center",
    "circumcenter",
    "stereographic",
]

#: Float comparisons of the case logic are relative to this: ``u₁ = −u`` when
#: ``|u₁ + u| ≤ CIRCLE_TOLERANCE·|u|``; two points coincide when
#: ``|qᵢ − qⱼ| ≤ CIRCLE_TOLERANCE``.
CIRCLE_TOLERANCE = 1e-9

#: Float input is refused when the condition number ``κ = 1 / (d_min · sin² φ)``
#: exceeds this — ``d_min`` the shortest of the three chords, ``φ`` the angle
#: between the chords v₁ and v₂ (φ → 0 or π as the triangle degenerates).
#: Measured on random circles of S³, accepted triples give center, β and θ
#: with relative error ≈ 4e-20·κ ≤ 1e-8 (tested in tests/test_circle.py).
CONDITION_LIMIT = 1e10


class CircleCase(enum.Enum):
    """The five cases of the orientation rule (homework step 2).

    ``w₁, w₂`` are the components of ``u₁ = q₁ − C`` and ``u₂ = q₂ − C``
    orthogonal to ``u = q₀ − C``, normalized to length |u|.

    >>> CircleCase.OPPOSITE_SIDES.description
    'w1 = -w2: q1 and q2 on opposite sides of the line through C along u'
    """

    Q1_OPPOSITE = 0
    Q2_OPPOSITE = 1
    OPPOSITE_SIDES = 2
    SAME_SIDE_Q1_NEARER = 3
    SAME_SIDE_Q2_NEARER = 4

    @property
    def description(self) -> str:
        return _DESCRIPTIONS[self.value]


_DESCRIPTIONS = (
    "u1 = -u: q1 is diametrically opposite q0 on the circle",
    "u2 = -u: q2 is diametrically opposite q0 on the circle",
    "w1 = -w2: q1 and q2 on opposite sides of the line through C along u",
    "w1 = w2 and |q0 - q1| < |q0 - q2|: same side, q1 nearer to q0",
    "w1 = w2 and |q0 - q1| > |q0 - q2|: same side, q2 nearer to q0",
)

# The orientation rule as data, indexed by CircleCase.value:
#   (v is built from p1 (True) or p2 (False), sign of v, β = α₁ (True) or 2π − α₁,
#    θ = α₂ (True) or 2π − α₂).
_V_FROM_P1 = (False, True, True, True, False)
_V_SIGN = (-1, 1, 1, 1, -1)
# In the cases 2–4, p₁ ∥ p₂ and v = w₁ = ∓w₂ can be built from either: the sign
# of v from p₂ (used by the float backend when |p₂| > |p₁|: better conditioned
# when q₁ is nearly opposite q₀, where p₁ is a difference of nearly equal vectors).
_V_SIGN_FROM_P2 = (-1, 0, -1, 1, -1)
_BETA_IS_ALPHA = (True, True, True, True, False)
_THETA_IS_ALPHA = (False, True, False, True, False)


# --------------------------------------------------------------------------
# the two arithmetic backends
# --------------------------------------------------------------------------


class _LazyPi:
    """``sympy.pi``, looked up on first use (a class attribute of :class:`_Exact`)."""

    def __get__(self, obj: object, owner: type) -> Any:
        return sympy.pi


class _Exact:
    """sympy arithmetic on 4×1 Matrices; comparisons decided exactly."""

    pi: Any = _LazyPi()

    @staticmethod
    def dot(a: Any, b: Any) -> Any:
        return _simp(a.dot(b))

    @staticmethod
    def scale(c: Any, a: Any) -> Any:
        return a * c

    @staticmethod
    def simp_vec(a: Any) -> Any:
        return a.applyfunc(_simp)

    @staticmethod
    def sqrt(x: Any) -> Any:
        return _simp(sympy.sqrt(x))

    @staticmethod
    def atan2(y: Any, x: Any) -> Any:
        return sympy.atan2(y, x)

    @staticmethod
    def vec_is_zero(a: Any, scale2: Any) -> Any:
        return all(_decide_zero(c) for c in a)

    @staticmethod
    def positive(x: Any) -> Any:
        return _decide_positive(x)

    @staticmethod
    def less(a: Any, b: Any) -> Any:
        return _decide_positive(b - a)

    @staticmethod
    def case_index(conditions: Any, default: Any) -> Any:
        for k, c in enumerate(conditions):
            if c:
                return k
        return default

    @staticmethod
    def lookup(table: Any, index: Any) -> Any:
        return table[index]

    @staticmethod
    def where(cond: Any, a: Any, b: Any) -> Any:
        return a if cond else b

    @staticmethod
    def v_from_p1(case: Any, pp1: Any, pp2: Any) -> Any:
        return _V_FROM_P1[case]  # the table as stated: exact values do not depend on the choice


class _Float:
    """numpy arithmetic on arrays (m, 4) of m circles; comparisons with tolerance."""

    pi = np.pi

    @staticmethod
    def dot(a: Any, b: Any) -> Any:
        return np.sum(a * b, axis=-1)

    @staticmethod
    def scale(c: Any, a: Any) -> Any:
        return np.asarray(c)[..., None] * a

    @staticmethod
    def simp_vec(a: Any) -> Any:
        return a

    sqrt = staticmethod(np.sqrt)
    atan2 = staticmethod(np.arctan2)

    @staticmethod
    def vec_is_zero(a: Any, scale2: Any) -> Any:
        return np.sum(a * a, axis=-1) <= CIRCLE_TOLERANCE**2 * scale2

    @staticmethod
    def positive(x: Any) -> Any:
        return x > 0

    @staticmethod
    def less(a: Any, b: Any) -> Any:
        return a < b

    @staticmethod
    def case_index(conditions: Any, default: Any) -> Any:
        return np.select(conditions, list(range(len(conditions))), default=default)

    @staticmethod
    def lookup(table: Any, index: Any) -> Any:
        return np.asarray(table)[index]

    @staticmethod
    def v_from_p1(case: Any, pp1: Any, pp2: Any) -> Any:
        """The table in cases 0, 1; in cases 2–4 the longer of p₁, p₂ (same v, better conditioned)."""
        case = np.asarray(case)
        return np.where(case == 0, False, np.where(case == 1, True, pp1 >= pp2))

    @staticmethod
    def where(cond: Any, a: Any, b: Any) -> Any:
        cond = np.asarray(cond)
        if np.ndim(a) > cond.ndim:
            cond = cond[..., None]
        return np.where(cond, a, b)


class _Symbolic(_Exact):
    """sympy arithmetic with no simplification and no decisions: the formulas on symbolic input."""

    @staticmethod
    def dot(a: Any, b: Any) -> Any:
        return a.dot(b)

    @staticmethod
    def simp_vec(a: Any) -> Any:
        return a

    @staticmethod
    def sqrt(x: Any) -> Any:
        return sympy.sqrt(x)


def _simp(x: Any) -> Any:
    x = sympy.sympify(x)
    if x.is_Rational:
        return x
    return sympy.radsimp(sympy.simplify(x))


def _decide_zero(x: Any) -> bool:
    x = sympy.sympify(x)
    z = x.is_zero
    if z is None:
        z = sympy.simplify(x).is_zero
    if z is None and x.is_number:
        z = x.equals(0)
    if z is None:
        raise ValueError(f"cannot decide whether {x} is zero (symbolic input?)")
    return bool(z)


def _decide_positive(x: Any) -> bool:
    x = sympy.sympify(x)
    p = x.is_positive
    if p is None:
        p = sympy.simplify(x).is_positive
    if p is None:
        raise ValueError(f"cannot decide the sign of {x} (symbolic input?)")
    return bool(p)


# --------------------------------------------------------------------------
# the construction, written once for both backends
# --------------------------------------------------------------------------


def _chords(B: Any, q0: Any, q1: Any, q2: Any) -> Any:
    """Chords v₁ = q₁ − q₀, v₂ = q₂ − q₁, their dot products and Gram determinant."""
    v1, v2 = q1 - q0, q2 - q1
    n1, n2, n12 = B.dot(v1, v1), B.dot(v2, v2), B.dot(v1, v2)
    gram = n1 * n2 - n12**2
    return v1, v2, n1, n2, n12, gram


def _center_from(B: Any, q0: Any, q1: Any, v1: Any, v2: Any, n1: Any, n2: Any, n12: Any, gram: Any) -> Any:
    w2 = v2 - B.scale(n12 / n1, v1)  # ⊥ v₁: direction of the bisector of q₀q₁
    s = n1 * (n12 + n2) / (2 * gram)
    return B.simp_vec((q0 + q1) / 2 + B.scale(s, w2))


def _frame(B: Any, u: Any, u1: Any, u2: Any) -> Any:
    """|u|², |u|² cos αₖ, pₖ = uₖ ⊥ u, |pₖ|² and αₖ = ∠(u, uₖ) ∈ (0, π] (either backend)."""
    r2 = B.dot(u, u)
    c1, c2 = B.dot(u, u1), B.dot(u, u2)  # |u|² cos αₖ
    p1 = B.simp_vec(u1 - B.scale(c1 / r2, u))  # component of u₁ orthogonal to u
    p2 = B.simp_vec(u2 - B.scale(c2 / r2, u))
    pp1, pp2 = B.dot(p1, p1), B.dot(p2, p2)  # |pₖ|² = |u|² sin² αₖ
    alpha1 = B.atan2(B.sqrt(r2 * pp1), c1)  # ∠(u, u₁) ∈ (0, π]
    alpha2 = B.atan2(B.sqrt(r2 * pp2), c2)
    return r2, p1, p2, pp1, pp2, alpha1, alpha2


def _orient(B: Any, case: Any, r2: Any, p1: Any, p2: Any, pp1: Any, pp2: Any, alpha1: Any, alpha2: Any) -> Any:
    """The corrected rule table (module docstring) applied to a decided ``case`` index."""
    from_p1 = B.v_from_p1(case, pp1, pp2)
    ref = B.where(from_p1, p1, p2)
    ref_n2 = B.where(from_p1, pp1, pp2)
    sign = B.where(from_p1, B.lookup(_V_SIGN, case), B.lookup(_V_SIGN_FROM_P2, case))
    v = B.simp_vec(B.scale(sign * B.sqrt(r2 / ref_n2), ref))
    beta = B.where(B.lookup(_BETA_IS_ALPHA, case), alpha1, 2 * B.pi - alpha1)
    theta = B.where(B.lookup(_THETA_IS_ALPHA, case), alpha2, 2 * B.pi - alpha2)
    return v, beta, theta


def _construct(B: Any, q0: Any, q1: Any, q2: Any, center: Any) -> Any:
    """The orientation rule of homework step 2 (corrected), for either backend.

    Returns ``(u, v, beta, theta, case_index, radius)``.
    """
    u, u1, u2 = B.simp_vec(q0 - center), B.simp_vec(q1 - center), B.simp_vec(q2 - center)
    r2, p1, p2, pp1, pp2, alpha1, alpha2 = _frame(B, u, u1, u2)

    q1_opposite = B.vec_is_zero(u1 + u, r2)
    q2_opposite = B.vec_is_zero(u2 + u, r2)
    opposite_sides = _not(B.positive(B.dot(p1, p2)))  # p₁ = −λ p₂, λ > 0
    q1_nearer = B.less(B.dot(q1 - q0, q1 - q0), B.dot(q2 - q0, q2 - q0))
    case = B.case_index([q1_opposite, q2_opposite, opposite_sides, q1_nearer], default=4)

    v, beta, theta = _orient(B, case, r2, p1, p2, pp1, pp2, alpha1, alpha2)
    return u, v, beta, theta, case, B.sqrt(r2)


def _not(x: Any) -> Any:
    """Logical not for a Python bool or a numpy boolean array."""
    return np.logical_not(x) if isinstance(x, np.ndarray) else (not x)


# --------------------------------------------------------------------------
# input handling
# --------------------------------------------------------------------------


def _leaves(obj: object) -> Iterator[object]:
    if isinstance(obj, (list, tuple)):
        for x in obj:
            yield from _leaves(x)
    else:
        yield obj


def _require_coordinates(q: object, name: str) -> None:
    """TypeError for input that is not made of numbers: strings, bools (not coordinates)."""
    if isinstance(q, (str, bytes)):
        raise TypeError(
            f"{name} must be a quaternion (sympy Quaternion, 4-sequence or array of shape (4,)), "
            f"got the string {q!r}"
        )
    items: Iterable[object]
    if isinstance(q, np.ndarray):
        if q.dtype.kind == "b":
            raise TypeError(f"{name} has bool components: bools are not coordinates, use numbers")
        items = q.ravel().tolist() if q.dtype.kind in "OUS" else ()
    elif isinstance(q, Quaternion):
        items = components(q)
    else:
        items = _leaves(q)
    for c in items:
        if isinstance(c, (bool, np.bool_, sympy.logic.boolalg.BooleanAtom)):
            raise TypeError(
                f"{name} has the bool component {c!r}: bools are not coordinates, use numbers"
            )
        if isinstance(c, (str, bytes)):
            raise TypeError(f"{name} has the string component {c!r}: coordinates must be numbers")


def _require_all_coordinates(q0: object, q1: object, q2: object) -> None:
    for name, q in (("q0", q0), ("q1", q1), ("q2", q2)):
        _require_coordinates(q, name)


def _float_input(*points: object) -> bool:
    """The path of a call: float if any point is float, else exact (symbolic points take the exact path)."""
    return kind_of(list(points)) is Kind.FLOAT


def _exact_points(q0: QuaternionLike, q1: QuaternionLike, q2: QuaternionLike) -> list[sympy.Matrix]:
    out = []
    for name, q in (("q0", q0), ("q1", q1), ("q2", q2)):
        q = require_unit(as_quaternion(q), name)
        if not all(sympy.sympify(c).is_number for c in components(q)):
            raise ValueError(
                f"{name} = {q} is symbolic: circle_through needs numeric points "
                "(the case depends on comparisons)"
            )
        out.append(sympy.Matrix(components(q)))
    for (a, na), (b, nb) in (((0, "q0"), (1, "q1")), ((1, "q1"), (2, "q2")), ((0, "q0"), (2, "q2"))):
        if all(_decide_zero(x) for x in out[a] - out[b]):
            raise ValueError(f"coincident points: {na} = {nb}; a circle needs three distinct points")
    return out


def _float_points(q0: QuaternionLike, q1: QuaternionLike, q2: QuaternionLike) -> list[NDArray[np.float64]]:
    return [numeric.require_unit(q, name) for name, q in (("q0", q0), ("q1", q1), ("q2", q2))]


def _float_checks(
    q0: NDArray[np.float64], q1: NDArray[np.float64], q2: NDArray[np.float64], index_offset: int | None = None
) -> None:
    """Refuse coincident or too-degenerate float triples (arrays (m, 4))."""

    def where(k: int) -> str:
        if index_offset is None:
            return ""
        return f" (keys {k + index_offset}..{k + index_offset + 2})"

    pairs = ((q0, q1, "q0", "q1"), (q1, q2, "q1", "q2"), (q0, q2, "q0", "q2"))
    dists = []
    for a, b, na, nb in pairs:
        d = np.linalg.norm(a - b, axis=-1)
        bad = np.flatnonzero(d <= CIRCLE_TOLERANCE)
        if bad.size:
            k = int(bad[0])
            raise ValueError(
                f"coincident points{where(k)}: |{na} - {nb}| = {d[k]:.3g} <= {CIRCLE_TOLERANCE:g}; "
                "a circle needs three distinct points"
            )
        dists.append(d)
    v1, v2 = q1 - q0, q2 - q1
    n1, n2 = np.sum(v1 * v1, -1), np.sum(v2 * v2, -1)
    sin2 = np.clip(1 - np.sum(v1 * v2, -1) ** 2 / (n1 * n2), 0, 1)
    dmin = np.minimum(np.minimum(dists[0], dists[1]), dists[2])
    with np.errstate(divide="ignore"):
        kappa = 1 / (dmin * sin2)
    bad = np.flatnonzero(~(kappa <= CONDITION_LIMIT))
    if bad.size:
        k = int(bad[0])
        raise ValueError(
            f"degenerate triangle{where(k)}: the points are too close to collinear for an "
            f"accurate float circle (condition {kappa[k]:.3g} > {CONDITION_LIMIT:g}); "
            "use exact input"
        )


def _float_circles(
    q0: NDArray[np.float64],
    q1: NDArray[np.float64],
    q2: NDArray[np.float64],
    index_offset: int | None = None,
    *,
    check: bool = True,
) -> dict[str, Any]:
    """All circles through rows of (m, 4) float arrays at once.

    ``check=True`` refuses coincident or too-degenerate triples; ``check=False``
    (the circular blend, which classifies its triples first and replaces the
    degenerate ones) computes every row, NaN for degenerate ones.
    """
    if check:
        _float_checks(q0, q1, q2, index_offset)
    B = _Float
    with np.errstate(divide="ignore", invalid="ignore"):
        v1, v2, n1, n2, n12, gram = _chords(B, q0, q1, q2)
        center = _center_from(B, q0, q1, v1, v2, n1, n2, n12, gram)
        u, v, beta, theta, case, radius = _construct(B, q0, q1, q2, center)
    return dict(center=center, u=u, v=v, beta=beta, theta=theta, case=case, radius=radius)


# --------------------------------------------------------------------------
# the public objects
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class Circle:
    """C(t) = center + cos t · u + sin t · v, with C(0) = q₀, C(β) = q₁, C(θ) = q₂.

    ``0 < beta < theta < 2π``; ``u ⊥ v``, ``|u| = |v| = radius``.  Exact
    circles hold sympy Quaternions and expressions, float circles numpy arrays
    of shape (4,) and floats.  Build one with :func:`circle_through`.

    >>> c = circle_through((1, 0, 0, 0), (0, 1, 0, 0), (-1, 0, 0, 0))
    >>> c.center, c.v, c.beta, c.theta, c.exact
    (0 + 0*i + 0*j + 0*k, 0 + 1*i + 0*j + 0*k, pi/2, pi, True)
    """

    center: Any
    u: Any
    v: Any
    beta: Any
    theta: Any
    case: CircleCase
    radius: Any

    @property
    def exact(self) -> bool:
        """True for a circle with exact sympy data."""
        return isinstance(self.center, Quaternion)

    def at(self, t: Scalar | ArrayLike) -> Any:
        """C(t) = center + cos t · u + sin t · v.

        Exact circle: a sympy Quaternion (``t`` may be a symbol).  Float
        circle: ``t`` a float or an array of shape (m,), giving (4,) or (m, 4).

        >>> c = circle_through(np.array([1., 0, 0, 0]), np.array([0., 1, 0, 0]),
        ...                    np.array([-1., 0, 0, 0]))
        >>> np.round(c.at([0.0, np.pi / 2]), 12) + 0.0
        array([[1., 0., 0., 0.],
               [0., 1., 0., 0.]])
        """
        if self.exact:
            t = sympy.sympify(t)
            return self.center + self.u * sympy.cos(t) + self.v * sympy.sin(t)
        t = np.asarray(t, dtype=float)
        return (
            self.center
            + np.cos(t)[..., None] * self.u
            + np.sin(t)[..., None] * self.v
        )

    def velocity(self, t: Scalar | ArrayLike) -> Any:
        """C′(t) = −sin t · u + cos t · v (same types as :meth:`at`).

        >>> c = circle_through(np.array([1., 0, 0, 0]), np.array([0., 1, 0, 0]),
        ...                    np.array([-1., 0, 0, 0]))
        >>> np.round(c.velocity(0.0), 12) + 0.0
        array([0., 1., 0., 0.])
        """
        if self.exact:
            t = sympy.sympify(t)
            return self.u * (-sympy.sin(t)) + self.v * sympy.cos(t)
        t = np.asarray(t, dtype=float)
        return -np.sin(t)[..., None] * self.u + np.cos(t)[..., None] * self.v


def circle_through(q0: QuaternionLike, q1: QuaternionLike, q2: QuaternionLike) -> Circle:
    r"""The circle C(t) = C + cos t u + sin t v through q₀ (t=0), q₁ (t=β), q₂ (t=θ).

    .. math::

        C(t) = C + \cos t\, u + \sin t\, v, \qquad
        C(0) = q_0, \quad C(\beta) = q_1, \quad C(\theta) = q_2, \qquad 0 < \beta < \theta < 2\pi

    The center is the homework's bisector construction (module docstring),
    the orientation the corrected case rule (:class:`CircleCase`).

    Parameters
    ----------
    q0, q1, q2 : Quaternion, sequence or numpy.ndarray
        Distinct unit quaternions (sympy Quaternions, 4-sequences or
        numpy arrays of shape (4,)).  All exact → exact sympy result; any
        float → float result.

    Returns
    -------
    Circle
        The circle, with :math:`0 < \beta < \theta < 2\pi`.

    Raises
    ------
    ValueError
        for coincident points, non-unit or non-finite points, a wrong shape,
        symbolic points, or (float) a triangle too degenerate for an accurate
        circle (:data:`CONDITION_LIMIT`).
    TypeError
        for strings or bools (not coordinates), naming the point.

    Examples
    --------
    >>> h = sympy.Rational(1, 2)
    >>> c = circle_through((h, h, h, h), (h, -h, h, h), (h, h, -h, h))
    >>> c.center, c.case
    (1/2 + 0*i + 0*j + 1/2*k, <CircleCase.OPPOSITE_SIDES: 2>)
    >>> c.u, c.v
    (0 + 1/2*i + 1/2*j + 0*k, 0 + (-1/2)*i + 1/2*j + 0*k)
    >>> c.beta, c.theta, c.radius
    (pi/2, 3*pi/2, sqrt(2)/2)
    >>> c.at(c.theta)
    1/2 + 1/2*i + (-1/2)*j + 1/2*k
    >>> circle_through((1, 0, 0, 0), (1, 0, 0, 0), (0, 1, 0, 0))
    Traceback (most recent call last):
    ...
    ValueError: coincident points: q0 = q1; a circle needs three distinct points
    >>> circle_through((True, False, False, False), (0, 1, 0, 0), (0, 0, 1, 0))
    Traceback (most recent call last):
    ...
    TypeError: q0 has the bool component True: bools are not coordinates, use numbers

    See also
    --------
    bisector_center, circumcenter
    """
    _require_all_coordinates(q0, q1, q2)
    if not _float_input(q0, q1, q2):
        p0, p1, p2 = _exact_points(q0, q1, q2)
        B = _Exact
        v1, v2, n1, n2, n12, gram = _chords(B, p0, p1, p2)
        if _decide_zero(gram):  # impossible for distinct points of S³; kept as a guard
            raise ValueError("collinear points: no circle through them")
        center = _center_from(B, p0, p1, v1, v2, n1, n2, n12, gram)
        u, v, beta, theta, case, radius = _construct(B, p0, p1, p2, center)
        return Circle(
            Quaternion(*center), Quaternion(*u), Quaternion(*v),
            beta, theta, CircleCase(case), radius,
        )
    a0, a1, a2 = _float_points(q0, q1, q2)
    if a0.shape != (4,) or a1.shape != (4,) or a2.shape != (4,):
        raise ValueError(
            f"circle_through takes three single quaternions of shape (4,), got "
            f"{a0.shape}, {a1.shape}, {a2.shape}"
        )
    d = _float_circles(a0[None], a1[None], a2[None])
    return Circle(
        d["center"][0], d["u"][0], d["v"][0], float(d["beta"][0]), float(d["theta"][0]),
        CircleCase(int(d["case"][0])), float(d["radius"][0]),
    )


def bisector_center(
    q0: QuaternionLike, q1: QuaternionLike, q2: QuaternionLike, *, check: bool = True
) -> Quaternion | NDArray[np.float64]:
    """C = M₁ + λ d₂: the intersection of the perpendicular bisectors in M (homework step 1).

    ``λ = |v₁|²(v₁·v₂ + |v₂|²) / (2(|v₁|²|v₂|² − (v₁·v₂)²))``, d₂ the component of v₂
    orthogonal to v₁ (the homework's step-1 w₂; see the module docstring).  This is the
    center :func:`circle_through` uses (the same code).

    Parameters
    ----------
    q0, q1, q2 : Quaternion, sequence or numpy.ndarray
        The three points (sympy Quaternions, 4-sequences or arrays (4,)).
    check : bool, default True
        ``True``: the points are validated as in :func:`circle_through`
        (unit, finite, distinct, numeric; float: not degenerate).
        ``False`` — *symbolic mode*: no validation at all, the formula is
        evaluated as it stands, with plain sympy arithmetic (no
        simplification) for non-float input — symbols allowed — and numpy for
        float input.  Unit length and distinctness of symbolic points cannot
        be decided, so they become assumptions of whoever uses the result; the
        formula needs ``|v₁| ≠ 0`` and ``|v₁|²|v₂|² ≠ (v₁·v₂)²`` (the points
        not collinear).

    Returns
    -------
    Quaternion or numpy.ndarray
        The center: a sympy Quaternion for non-float input, a numpy array (4,)
        for float input.

    Raises
    ------
    ValueError
        (``check=True``) as :func:`circle_through`.
    TypeError
        for strings or bools.

    Examples
    --------
    >>> h = sympy.Rational(1, 2)
    >>> bisector_center((h, h, h, h), (h, -h, h, h), (h, h, -h, h))
    1/2 + 0*i + 0*j + 1/2*k
    >>> x = sympy.Symbol('x', real=True)
    >>> bisector_center((0, 0, 0, 0), (2, 0, 0, 0), (0, x, 0, 0), check=False)
    1 + x/2*i + 0*j + 0*k
    """
    _require_all_coordinates(q0, q1, q2)
    if not check:
        if not _float_input(q0, q1, q2):
            p0, p1, p2 = (sympy.Matrix(components(as_quaternion(q))) for q in (q0, q1, q2))
            return Quaternion(*_center_from(_Symbolic, p0, p1, *_chords(_Symbolic, p0, p1, p2)))
        a0, a1, a2 = (numeric.as_quaternions(q, name) for q, name in ((q0, "q0"), (q1, "q1"), (q2, "q2")))
        return _center_from(_Float, a0, a1, *_chords(_Float, a0, a1, a2))
    if not _float_input(q0, q1, q2):
        p0, p1, p2 = _exact_points(q0, q1, q2)
        v1, v2, n1, n2, n12, gram = _chords(_Exact, p0, p1, p2)
        return Quaternion(*_center_from(_Exact, p0, p1, v1, v2, n1, n2, n12, gram))
    return circle_through(q0, q1, q2).center


def circumcenter(q0: QuaternionLike, q1: QuaternionLike, q2: QuaternionLike) -> Quaternion | NDArray[np.float64]:
    """C = q₀ + x e₁ + y e₂ with |C − q₀| = |C − q₁| = |C − q₂| (an independent construction).

    ``e₁ = q₁ − q₀``, ``e₂ = q₂ − q₀`` and ``(x, y)`` solves the 2×2 system
    ``[e₁·e₁ e₁·e₂; e₁·e₂ e₂·e₂] (x, y)ᵀ = (|e₁|²/2, |e₂|²/2)ᵀ`` — the
    equidistance conditions with C in the affine plane M.  No bisector, no
    case logic: used to check :func:`bisector_center`.

    >>> h = sympy.Rational(1, 2)
    >>> circumcenter((h, h, h, h), (h, -h, h, h), (h, h, -h, h))
    1/2 + 0*i + 0*j + 1/2*k
    >>> circumcenter(np.array([1., 0, 0, 0]), np.array([0., 1, 0, 0]), np.array([0., 0, 1, 0]))
    array([0.33333333, 0.33333333, 0.33333333, 0.        ])
    """
    _require_all_coordinates(q0, q1, q2)
    if not _float_input(q0, q1, q2):
        p0, p1, p2 = _exact_points(q0, q1, q2)
        e1, e2 = p1 - p0, p2 - p0
        A = sympy.Matrix([[e1.dot(e1), e1.dot(e2)], [e1.dot(e2), e2.dot(e2)]])
        x, y = A.LUsolve(sympy.Matrix([e1.dot(e1) / 2, e2.dot(e2) / 2]))
        return Quaternion(*(p0 + x * e1 + y * e2).applyfunc(_simp))
    a0, a1, a2 = _float_points(q0, q1, q2)
    _float_checks(a0[None], a1[None], a2[None])
    e1, e2 = a1 - a0, a2 - a0
    A = np.array([[e1 @ e1, e1 @ e2], [e1 @ e2, e2 @ e2]])
    x, y = np.linalg.solve(A, [e1 @ e1 / 2, e2 @ e2 / 2])
    return a0 + x * e1 + y * e2


def stereographic(q: QuaternionLike | ArrayLike) -> sympy.Matrix | NDArray[np.float64]:
    """σ(q) = Im q / (1 + Re q): stereographic projection S³ ∖ {−1} → R³ (from −1).

    It maps circles of S³ to circles (or lines, for circles through −1) of R³.
    Float input (arrays (..., 4), float sequences) → numpy (..., 3); exact
    or symbolic input (one quaternion) → a 3×1 sympy Matrix.

    >>> stereographic(np.array([[1., 0, 0, 0], [0., 1, 0, 0]]))
    array([[0., 0., 0.],
           [1., 0., 0.]])
    >>> stereographic((sympy.Rational(1, 2),) * 4).T
    Matrix([[1/3, 1/3, 1/3]])
    >>> stereographic(np.array([-1., 0, 0, 0]))
    Traceback (most recent call last):
    ...
    ValueError: stereographic projection from -1 is undefined at q = -1
    """
    if kind_of(q) is Kind.FLOAT:
        a = numeric.as_quaternions(q)
        den = 1 + a[..., 0]
        if np.any(np.abs(den) <= CIRCLE_TOLERANCE):
            raise ValueError("stereographic projection from -1 is undefined at q = -1")
        return a[..., 1:] / den[..., None]
    if not isinstance(q, Quaternion) and np.ndim(q) > 1:
        raise ValueError(
            f"exact input is one quaternion, got shape {np.shape(q)}; project many at once as a float array"
        )
    w, x, y, z = components(as_quaternion(q))
    den = 1 + w
    if sympy.sympify(den).is_zero:
        raise ValueError("stereographic projection from -1 is undefined at q = -1")
    return sympy.Matrix([x, y, z]).applyfunc(lambda c: _simp(c / den))


# --------------------------------------------------------------------------
# the working of steps 1–2 by hand, for a worked solution
# --------------------------------------------------------------------------


_RULES = (
    r"$u_1 = -u$: $v = -w_2$, $\beta = \pi$, $\theta = 2\pi - \alpha_2$",
    r"$u_2 = -u$: $v = w_1$, $\beta = \alpha_1$, $\theta = \alpha_2 = \pi$",
    r"$w_1 = -w_2$: $v = w_1$, $\beta = \alpha_1$, $\theta = 2\pi - \alpha_2$",
    r"$w_1 = w_2$, $\lvert q_0 - q_1\rvert < \lvert q_0 - q_2\rvert$: "
    r"$v = w_1$, $\beta = \alpha_1$, $\theta = \alpha_2$",
    r"$w_1 = w_2$, $\lvert q_0 - q_1\rvert > \lvert q_0 - q_2\rvert$: "
    r"$v = -w_2$ (corrected), $\beta = 2\pi - \alpha_1$, $\theta = 2\pi - \alpha_2$",
)


def _latex_quaternion(q: Quaternion) -> str:
    """``a + b i + c j + d k`` in LaTeX, zero components left out."""
    terms = []
    for c, unit in zip(components(q), ("", "i", "j", "k"), strict=True):
        c = sympy.nsimplify(c) if not isinstance(c, sympy.Basic) else c
        if c == 0:
            continue
        text = sympy.latex(c)
        if unit and c == 1:
            text = ""
        elif unit and c == -1:
            text = "-"
        elif unit and isinstance(c, sympy.Add):
            text = rf"\left({text}\right)"
        terms.append(text + (rf"\,{unit}" if unit and text not in ("", "-") else unit))
    if not terms:
        return "0"
    return " + ".join(terms).replace("+ - ", "- ").replace("+ -", "- ")


@dataclass(frozen=True)
class CircleWorking:
    """Every intermediate value of homework steps 1–2 for one exact triple q₀, q₁, q₂.

    Step 1: ``M₁, M₂`` (midpoints), ``d₁, d₂`` (bisector directions; the
    homework's step-1 w₁, w₂), ``lam`` (λ of ``C = M₁ + λ d₂``), ``center``.
    Step 2: ``u = q₀ − C``, ``u₁, u₂``, ``w₁, w₂`` (length |u|; ``None`` where
    ``uₖ = −u``), ``alpha1, alpha2`` (αₖ = ∠(u, uₖ)), ``dist1, dist2``
    (``|q₀ − qₖ|²``), the ``case``, and the corrected rule's ``v, beta, theta``
    (those of :func:`circle_through`).  :meth:`markdown` typesets it as a Markdown
    table, :meth:`latex` (the notebook display) as a LaTeX array.
    Build one with :func:`circle_working`.
    """

    q0: Quaternion
    q1: Quaternion
    q2: Quaternion
    M1: Quaternion
    M2: Quaternion
    d1: Quaternion
    d2: Quaternion
    lam: Any
    center: Quaternion
    u: Quaternion
    u1: Quaternion
    u2: Quaternion
    w1: Quaternion | None
    w2: Quaternion | None
    alpha1: Any
    alpha2: Any
    dist1: Any
    dist2: Any
    case: CircleCase
    v: Quaternion
    beta: Any
    theta: Any

    def markdown(self) -> str:
        """The working as a caption (the case) and a two-column Markdown table with LaTeX."""
        q = _latex_quaternion
        rows = [
            ("$q_0,\\ q_1,\\ q_2$", f"${q(self.q0)}$, ${q(self.q1)}$, ${q(self.q2)}$"),
            ("$M_1,\\ M_2$", f"${q(self.M1)}$, ${q(self.M2)}$"),
            ("$d_1,\\ d_2$", f"${q(self.d1)}$, ${q(self.d2)}$"),
            ("$\\lambda$, $C = M_1 + \\lambda d_2$", f"${sympy.latex(self.lam)}$, ${q(self.center)}$"),
            ("$u,\\ u_1,\\ u_2$", f"${q(self.u)}$, ${q(self.u1)}$, ${q(self.u2)}$"),
            ("$w_1,\\ w_2$", ", ".join("undefined ($u_k = -u$)" if w is None else f"${q(w)}$"
                                      for w in (self.w1, self.w2))),
            ("$\\alpha_1,\\ \\alpha_2$", f"${sympy.latex(self.alpha1)}$, ${sympy.latex(self.alpha2)}$"),
            ("$\\lvert q_0 - q_1\\rvert^2,\\ \\lvert q_0 - q_2\\rvert^2$",
             f"${sympy.latex(self.dist1)}$, ${sympy.latex(self.dist2)}$"),
            ("rule", _RULES[self.case.value]),
            ("$v$; $\\beta$, $\\theta$", f"${q(self.v)}$; ${sympy.latex(self.beta)}$, ${sympy.latex(self.theta)}$"),
        ]
        caption = "**Case " + _RULES[self.case.value].split(": ")[0] + "**\n\n"
        return caption + "| quantity | value |\n|---|---|\n" + "\n".join(f"| {a} | {b} |" for a, b in rows)

    def latex(self) -> str:
        r"""The working as a LaTeX display: a two-column ``array`` (quantity, value), one value a row."""
        q, lx = _latex_quaternion, sympy.latex
        case, rule = _RULES_LATEX[self.case.value]
        w = [r"\text{undefined: } u_k = -u" if wk is None else q(wk) for wk in (self.w1, self.w2)]
        rows = [
            (r"\text{case}", case), ("q_0", q(self.q0)), ("q_1", q(self.q1)), ("q_2", q(self.q2)),
            ("M_1", q(self.M1)), ("M_2", q(self.M2)), ("d_1", q(self.d1)), ("d_2", q(self.d2)),
            (r"\lambda", lx(self.lam)), (r"C = M_1 + \lambda d_2", q(self.center)),
            ("u", q(self.u)), ("u_1", q(self.u1)), ("u_2", q(self.u2)), ("w_1", w[0]), ("w_2", w[1]),
            (r"\alpha_1,\ \alpha_2", rf"{lx(self.alpha1)},\quad {lx(self.alpha2)}"),
            (r"|q_0 - q_1|^2,\ |q_0 - q_2|^2", rf"{lx(self.dist1)},\quad {lx(self.dist2)}"),
            (r"\text{rule}", rule), ("v", q(self.v)), (r"\beta,\ \theta", rf"{lx(self.beta)},\quad {lx(self.theta)}"),
        ]
        body = r" \\ ".join(f"{a} & {b}" for a, b in rows)
        return rf"$$\begin{{array}}{{r|l}} {body} \end{{array}}$$"

    def _repr_latex_(self) -> str:
        return self.latex()


_RULES_LATEX = (
    ("u_1 = -u", r"v = -w_2,\ \beta = \pi,\ \theta = 2\pi - \alpha_2"),
    ("u_2 = -u", r"v = w_1,\ \beta = \alpha_1,\ \theta = \alpha_2 = \pi"),
    ("w_1 = -w_2", r"v = w_1,\ \beta = \alpha_1,\ \theta = 2\pi - \alpha_2"),
    (r"w_1 = w_2,\ |q_0 - q_1| < |q_0 - q_2|", r"v = w_1,\ \beta = \alpha_1,\ \theta = \alpha_2"),
    (r"w_1 = w_2,\ |q_0 - q_1| > |q_0 - q_2|",
     r"v = -w_2\ \text{(corrected)},\ \beta = 2\pi - \alpha_1,\ \theta = 2\pi - \alpha_2"),
)


def circle_working(q0: QuaternionLike, q1: QuaternionLike, q2: QuaternionLike) -> CircleWorking:
    """The working of homework steps 1–2 for exact, distinct unit q₀, q₁, q₂.

    Step 1 by the homework's formulas (``dₖ``, ``λ``, ``C = M₁ + λ d₂``),
    step 2 by its definitions (``wₖ = |u| pₖ/|pₖ|``, ``αₖ = ∠(u, uₖ)``); the
    case, ``v``, β and θ are :func:`circle_through`'s (corrected rule).

    Parameters
    ----------
    q0, q1, q2 : exact distinct unit quaternions (as for :func:`circle_through`).

    Returns
    -------
    CircleWorking

    Raises
    ------
    ValueError
        for float input (the working is exact) and as :func:`circle_through`.

    Examples
    --------
    >>> h = sympy.Rational(1, 2)
    >>> W = circle_working((h, h, h, h), (h, -h, h, h), (h, h, -h, h))
    >>> W.lam, W.center, W.case.name
    (1/2, 1/2 + 0*i + 0*j + 1/2*k, 'OPPOSITE_SIDES')
    >>> W.w1, W.w2, W.alpha1, W.alpha2
    (0 + (-1/2)*i + 1/2*j + 0*k, 0 + 1/2*i + (-1/2)*j + 0*k, pi/2, pi/2)
    >>> W.latex().startswith('$$\\\\begin{array}{r|l} \\\\text{case} & w_1 = -w_2')
    True
    >>> W.markdown().splitlines()[0]
    '**Case $w_1 = -w_2$**'
    >>> W.markdown().splitlines()[7]
    '| $\\\\lambda$, $C = M_1 + \\\\lambda d_2$ | $\\\\frac{1}{2}$, $\\\\frac{1}{2} + \\\\frac{1}{2}\\\\,k$ |'
    """
    if _float_input(q0, q1, q2):
        raise ValueError("circle_working is exact: pass exact points (integers, Rationals, sympy numbers)")
    circle = circle_through(q0, q1, q2)
    p0, p1, p2 = (Quaternion(*components(as_quaternion(q))) for q in (q0, q1, q2))

    def dot(a: Quaternion, b: Quaternion) -> Any:
        return sympy.simplify(sum(x * y for x, y in zip(components(a), components(b), strict=True)))

    def simp(a: Quaternion) -> Quaternion:
        return Quaternion(*[sympy.simplify(c) for c in components(a)])

    v1, v2 = p1 - p0, p2 - p1
    g11, g22, g12 = dot(v1, v1), dot(v2, v2), dot(v1, v2)
    d1, d2 = simp(v1 - v2 * (g12 / g22)), simp(v2 - v1 * (g12 / g11))
    lam = sympy.simplify(g11 * (g12 + g22) / (2 * (g11 * g22 - g12**2)))
    M1, M2 = simp((p0 + p1) * sympy.Rational(1, 2)), simp((p1 + p2) * sympy.Rational(1, 2))
    center = simp(M1 + d2 * lam)
    u, u1, u2 = simp(p0 - center), simp(p1 - center), simp(p2 - center)
    r2 = dot(u, u)
    w: list[Quaternion | None] = []
    for uk in (u1, u2):
        pk = simp(uk - u * (dot(uk, u) / r2))
        w.append(None if dot(pk, pk) == 0 else simp(pk * sympy.sqrt(r2 / dot(pk, pk))))
    alpha1, alpha2 = (sympy.simplify(sympy.atan2(sympy.sqrt(sympy.simplify(r2 * dot(uk, uk) - dot(u, uk) ** 2)),
                                                 dot(u, uk))) for uk in (u1, u2))
    return CircleWorking(
        p0, p1, p2, M1, M2, d1, d2, lam, center, u, u1, u2, w[0], w[1], alpha1, alpha2,
        dot(v1, v1), dot(p2 - p0, p2 - p0), circle.case, circle.v, circle.beta, circle.theta,
    )
