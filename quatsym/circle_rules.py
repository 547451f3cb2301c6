"""Checking the circle rules: the corrected rule table and the homework's literal rule.

These are the tools notebooks 05 and 06 use to *check* the construction of
:mod:`quatsym.circle`, kept apart from the construction itself:

* :func:`case_rule` applies the corrected rule table (module docstring of
  :mod:`quatsym.circle`) for a *given* case, so ``u, u₁, u₂`` may be symbolic —
  this is how the rule is proven; :func:`homework_rule` applies the homework's
  rule as stated, slip included;
* :class:`RandomCircleTriples` samples triples on random circles of S³ (a
  :class:`~quatsym.verify.Sampler`), and :func:`circle_rule_errors` /
  :func:`homework_rule_errors` measure how far ``circle_through`` and the
  homework's rule are from the known circle of each triple.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import sympy
from numpy.typing import ArrayLike, NDArray
from sympy.algebras.quaternion import Quaternion

from . import numeric
from .algebra import as_quaternion, components
from .circle import (
    CIRCLE_TOLERANCE,
    CircleCase,
    _Float,
    _frame,
    _orient,
    _Symbolic,
    circle_through,
)
from .kinds import Kind, QuaternionLike, kind_of
from .verify import Sampler

__all__ = [
    "case_rule",
    "homework_rule",
    "RandomCircleTriples",
    "circle_rule_errors",
    "homework_rule_errors",
]


def _vectors_of(u: QuaternionLike, u1: QuaternionLike, u2: QuaternionLike) -> tuple[Any, list[Any]]:
    """Backend and column vectors for u, u₁, u₂ (exact or symbolic → sympy Matrices, float → arrays)."""
    if kind_of([u, u1, u2]) is not Kind.FLOAT:
        return _Symbolic, [sympy.Matrix(components(as_quaternion(x))) for x in (u, u1, u2)]
    return _Float, [numeric.as_quaternions(x, name) for x, name in ((u, "u"), (u1, "u1"), (u2, "u2"))]


def _as_output(B: Any, v: Any) -> Any:
    return Quaternion(*v) if B is _Symbolic else v


def case_rule(
    case: CircleCase | int, u: QuaternionLike, u1: QuaternionLike, u2: QuaternionLike
) -> tuple[Any, Any, Any]:
    """(v, β, θ) of the corrected rule for a *given* case: v = ±|u| pₖ/|pₖ|, β ∈ {α₁, 2π − α₁}, θ ∈ {α₂, 2π − α₂}.

    ``pₖ = uₖ − (uₖ·u/|u|²) u`` and ``αₖ = atan2(√(|u|²|pₖ|²), u·uₖ)``; which
    ``pₖ``, which sign and which branches is the table of the module docstring
    — the code :func:`circle_through` runs after it has *decided* the case.
    Here the case is given, so nothing is decided and ``u, u₁, u₂`` may be
    symbolic (plain sympy arithmetic, no simplification): this is how the rule
    itself is proven (notebook 05).  Float input → numpy.

    Parameters
    ----------
    case : CircleCase or int
        The case (or its value).
    u, u1, u2 : Quaternion, sequence or array
        The vectors q₀ − C, q₁ − C, q₂ − C.

    Returns
    -------
    tuple
        ``(v, beta, theta)``: v a sympy Quaternion (for non-float input) or an array (4,).

    Examples
    --------
    >>> case_rule(CircleCase.OPPOSITE_SIDES, (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, -1, 0))
    (0 + 0*i + 1*j + 0*k, pi/2, 3*pi/2)
    """
    case = CircleCase(case)
    B, (mu, m1, m2) = _vectors_of(u, u1, u2)
    r2, p1, p2, pp1, pp2, alpha1, alpha2 = _frame(B, mu, m1, m2)
    v, beta, theta = _orient(B, case.value, r2, p1, p2, pp1, pp2, alpha1, alpha2)
    if B is _Float:
        beta, theta = float(beta), float(theta)
    return _as_output(B, v), beta, theta


def homework_rule(
    case: CircleCase | int, u: QuaternionLike, u1: QuaternionLike, u2: QuaternionLike
) -> tuple[Any, Any]:
    """(v, θ) as the homework states them (slip included): for checking the homework, not for use.

    With ``wₖ = |u| pₖ/|pₖ|`` and ``α = ∠(u, u₂)``: u₁ = −u: ``(−w₂, 2π − α)``;
    u₂ = −u: ``(w₁, α)``; w₁ = −w₂: ``(w₁, 2π − α)``; w₁ = w₂ and q₁ nearer:
    ``(w₁, α)``; w₁ = w₂ and q₂ nearer: ``(w₂, 2π − α)`` — the last ``v`` is
    the homework's slip (:func:`case_rule` has ``−w₂``).

    Parameters
    ----------
    case : CircleCase or int
        The case the points are in (or its value).
    u, u1, u2 : Quaternion, sequence or array
        The vectors q₀ − C, q₁ − C, q₂ − C (symbols allowed; float input gives numpy results).

    Returns
    -------
    tuple
        ``(v, theta)``: v a sympy Quaternion (for non-float input) or an array (4,).

    Examples
    --------
    >>> homework_rule(CircleCase.SAME_SIDE_Q2_NEARER, (0, 1, 0, 0), (0, -1, 1, 0), (0, 0, 1, 0))
    (0 + 0*i + 1*j + 0*k, 3*pi/2)
    >>> case_rule(CircleCase.SAME_SIDE_Q2_NEARER, (0, 1, 0, 0), (0, -1, 1, 0), (0, 0, 1, 0))[0]
    0 + 0*i + (-1)*j + 0*k
    """
    case = CircleCase(case)
    B, (mu, m1, m2) = _vectors_of(u, u1, u2)
    r2, p1, p2, pp1, pp2, _, alpha = _frame(B, mu, m1, m2)
    w1 = None if case is CircleCase.Q1_OPPOSITE else B.scale(B.sqrt(r2 / pp1), p1)
    w2 = None if case is CircleCase.Q2_OPPOSITE else B.scale(B.sqrt(r2 / pp2), p2)
    v, theta_is_alpha = {
        CircleCase.Q1_OPPOSITE: (None if w2 is None else -w2, False),
        CircleCase.Q2_OPPOSITE: (w1, True),
        CircleCase.OPPOSITE_SIDES: (w1, False),
        CircleCase.SAME_SIDE_Q1_NEARER: (w1, True),
        CircleCase.SAME_SIDE_Q2_NEARER: (w2, False),
    }[case]
    theta = alpha if theta_is_alpha else 2 * B.pi - alpha
    if B is _Float:
        theta = float(theta)
    return _as_output(B, v), theta


class RandomCircleTriples(Sampler):
    """Rows (C, e₁, e₂, a₁, a₂) of 14 numbers: qₖ = C + r(cos aₖ e₁ + sin aₖ e₂) on a random circle of S³.

    ``C`` has a uniform direction and ``|C|`` uniform in ``[0, max_center]``;
    ``r = √(1 − |C|²)``; ``e₁, e₂`` orthonormal and ⊥ C (QR of Gaussians), so
    the circle lies on S³; ``q₀`` is at angle 0, ``a₁, a₂`` are uniform in
    ``[gap, 2π − gap]`` and at least ``gap`` apart, in either order (so both
    orientations occur).  In a fraction ``near_opposite`` of the rows one of
    ``a₁, a₂`` is set to π exactly, π + ``offset`` or π − ``offset`` (a third
    each): the opposite cases and their near misses.  :meth:`points` gives
    ``(q0, q1, q2)``.  A :class:`~quatsym.verify.Sampler` for :func:`~quatsym.verify.witness`.

    Parameters
    ----------
    max_center : float, optional
        The bound on |C|, in [0, 1).
    gap : float, optional
        The least angular distance between q₀, q₁, q₂, in (0, π/4).
    near_opposite : float, optional
        The fraction of rows with a₁ or a₂ at or near π, in [0, 1].
    offset : float, optional
        The near miss ``π ± offset``, in (0, gap).

    Raises
    ------
    ValueError
        for a parameter outside its range.

    Examples
    --------
    >>> rows = RandomCircleTriples().draw(np.random.default_rng(0), 5)
    >>> rows.shape, [q.shape for q in RandomCircleTriples.points(rows)]
    ((5, 14), [(5, 4), (5, 4), (5, 4)])
    >>> bool(np.allclose(np.linalg.norm(RandomCircleTriples.points(rows)[2], axis=1), 1))
    True
    """

    dim = 14

    def __init__(self, max_center: float = 0.9, gap: float = 0.05, near_opposite: float = 0.3,
                 offset: float = 1e-7) -> None:
        if not (0 <= max_center < 1):
            raise ValueError(f"max_center must lie in [0, 1), got {max_center}")
        if not (0 < gap < np.pi / 4):
            raise ValueError(f"gap must lie in (0, pi/4), got {gap}")
        if not (0 <= near_opposite <= 1):
            raise ValueError(f"near_opposite must lie in [0, 1], got {near_opposite}")
        if not (0 < offset < gap):
            raise ValueError(f"offset must lie in (0, gap), got {offset}")
        self.max_center, self.gap, self.near_opposite, self.offset = max_center, gap, near_opposite, offset
        self.description = (
            f"random circles of S³ (|C| ≤ {max_center:g}), angles ≥ {gap:g} apart, "
            f"{near_opposite:.0%} with a1 or a2 at π or π ± {offset:g}"
        )

    def draw(self, rng: np.random.Generator, n: int) -> NDArray[np.float64]:
        """``n`` rows of 14 numbers: a center C, an orthonormal pair e₁, e₂ ⊥ C, and the angles a₁, a₂.

        The circle is C + r(cos a e₁ + sin a e₂), r = √(1 − |C|²); q₀ is at a = 0, q₁ and q₂ at a₁
        and a₂ (:meth:`RandomCircleTriples.points` makes the three points of each row).
        """
        c = rng.standard_normal((n, 4))
        c *= rng.uniform(0, self.max_center, (n, 1)) / np.linalg.norm(c, axis=1, keepdims=True)
        frame = np.linalg.qr(np.concatenate([c[:, :, None], rng.standard_normal((n, 4, 2))], axis=2))[0]
        e1, e2 = frame[:, :, 1], frame[:, :, 2]
        lo, hi = self.gap, 2 * np.pi - self.gap
        a = rng.uniform(lo, hi, (n, 2))
        near = rng.random(n) < self.near_opposite
        which = rng.integers(0, 2, n)
        shift = np.array([0.0, self.offset, -self.offset])[rng.integers(0, 3, n)]
        rows = np.flatnonzero(near)
        a[rows, which[rows]] = np.pi + shift[rows]
        other = 1 - which
        while True:  # resample the free angle until the gaps hold
            bad = np.abs(a[:, 0] - a[:, 1]) < self.gap
            bad |= near & (np.abs(a[np.arange(n), other] - np.pi) < self.gap)
            if not bad.any():
                break
            idx = np.flatnonzero(bad)
            col = np.where(near[idx], other[idx], rng.integers(0, 2, idx.size))
            a[idx, col] = rng.uniform(lo, hi, idx.size)
        return np.column_stack([c, e1, e2, a])

    @staticmethod
    def points(rows: ArrayLike) -> tuple[NDArray[np.float64], ...]:
        """(q0, q1, q2), arrays (n, 4), from rows drawn by :meth:`RandomCircleTriples.draw`."""
        rows = np.asarray(rows, dtype=float)
        c, e1, e2 = rows[:, 0:4], rows[:, 4:8], rows[:, 8:12]
        r = np.sqrt(1 - np.sum(c * c, axis=1))[:, None]
        at = [np.zeros(len(rows)), rows[:, 12], rows[:, 13]]
        return tuple(c + r * (np.cos(a)[:, None] * e1 + np.sin(a)[:, None] * e2) for a in at)


def _case_by_definition(
    q0: NDArray[np.float64], q1: NDArray[np.float64], q2: NDArray[np.float64], center: NDArray[np.float64]
) -> CircleCase:
    """The case from its definition, on float points and a known center.

    ``u₁ = −u`` (resp. u₂) when ``|u₁ + u| ≤ CIRCLE_TOLERANCE·|u|`` (floats
    cannot decide equality); otherwise ``w₁ = −w₂`` or ``w₁ = w₂`` by which of
    ``|w₁ ± w₂|`` is smaller, then which of q₁, q₂ is nearer to q₀.
    """
    u, u1, u2 = q0 - center, q1 - center, q2 - center
    r = np.linalg.norm(u)
    if np.linalg.norm(u1 + u) <= CIRCLE_TOLERANCE * r:
        return CircleCase.Q1_OPPOSITE
    if np.linalg.norm(u2 + u) <= CIRCLE_TOLERANCE * r:
        return CircleCase.Q2_OPPOSITE
    w1, w2 = (uk - (uk @ u) / (u @ u) * u for uk in (u1, u2))
    w1, w2 = r * w1 / np.linalg.norm(w1), r * w2 / np.linalg.norm(w2)
    if np.linalg.norm(w1 + w2) < np.linalg.norm(w1 - w2):
        return CircleCase.OPPOSITE_SIDES
    if np.linalg.norm(q0 - q1) < np.linalg.norm(q0 - q2):
        return CircleCase.SAME_SIDE_Q1_NEARER
    return CircleCase.SAME_SIDE_Q2_NEARER


def circle_rule_errors(triples: ArrayLike) -> NDArray[np.float64]:
    """err = max(|c.center − C|, |c(β) − q₁|, |c(θ) − q₂|, |β − β*|, |θ − θ*|, |v − v*|) + penalties.

    Per row of :class:`RandomCircleTriples` (a triple built with center ``C``
    and angles ``a₁, a₂``) and ``c = circle_through(q₀, q₁, q₂)``: the maximum of
    ``|c.center − C|``, ``|c.at(β) − q₁|``, ``|c.at(θ) − q₂|``, ``|β − β*|``,
    ``|θ − θ*|``, ``|v − v*|`` — where ``(β*, θ*, v*) = (a₁, a₂, r e₂)`` if
    ``a₁ < a₂`` and ``(2π − a₁, 2π − a₂, −r e₂)`` otherwise (the arc from q₀
    through q₁ runs the other way) — plus 1 if ``0 < β < θ < 2π`` fails and
    plus 1 if ``c.case`` differs from the case computed from its definition
    (``u₁ = −u``, ``u₂ = −u``, ``w₁ = ∓w₂``, ``|q₀ − q₁| ≶ |q₀ − q₂|``, on the
    true center; ``uₖ = −u`` within ``CIRCLE_TOLERANCE·|u|``).

    Parameters
    ----------
    triples : array_like
        Rows (n, 14) drawn by :meth:`RandomCircleTriples.draw`.

    Returns
    -------
    numpy.ndarray
        The n errors, shape (n,).

    Examples
    --------
    >>> rows = RandomCircleTriples().draw(np.random.default_rng(1), 50)
    >>> bool(circle_rule_errors(rows).max() < 1e-12)
    True
    """
    rows = np.asarray(triples, dtype=float)
    q0s, q1s, q2s = RandomCircleTriples.points(rows)
    out = np.empty(len(rows))
    for k, row in enumerate(rows):
        q0, q1, q2 = q0s[k], q1s[k], q2s[k]
        center, e2, a1, a2 = row[0:4], row[8:12], row[12], row[13]
        r = np.sqrt(1 - center @ center)
        if a1 < a2:
            beta, theta, v = a1, a2, r * e2
        else:
            beta, theta, v = 2 * np.pi - a1, 2 * np.pi - a2, -r * e2
        c = circle_through(q0, q1, q2)
        err = max(
            np.linalg.norm(c.center - center), np.linalg.norm(c.at(c.beta) - q1),
            np.linalg.norm(c.at(c.theta) - q2), abs(c.beta - beta), abs(c.theta - theta),
            np.linalg.norm(c.v - v),
        )
        err += 0.0 if 0 < c.beta < c.theta < 2 * np.pi else 1.0
        err += 0.0 if c.case is _case_by_definition(q0, q1, q2, center) else 1.0
        out[k] = err
    return out


def homework_rule_errors(triples: ArrayLike) -> tuple[NDArray[np.float64], list[CircleCase]]:
    """|C_hw(θ_hw) − q₂|, |v_hw − v|, |C_hw(β) − q₁|, |C_hw(θ_hw) − q₂′|: the homework's rule per triple.

    With ``c = circle_through(q₀, q₁, q₂)`` and ``(v_hw, θ_hw) =
    homework_rule(c.case, c.u, q₁ − C, q₂ − C)``, ``C_hw(t) = C + cos t u + sin t v_hw``:

    Returns
    -------
    errors : array (n, 4)
        columns ``|C_hw(θ_hw) − q₂|``, ``|v_hw − c.v|``, ``|C_hw(c.β) − q₁|`` and
        ``|C_hw(θ_hw) − q₂′|``, ``q₂′ = C + 2(u₂·u/|u|²)u − u₂`` the mirror image of
        q₂ across the line through C along u.
    cases : list of CircleCase
        One per row.

    Examples
    --------
    >>> rows = RandomCircleTriples().draw(np.random.default_rng(1), 50)
    >>> errors, cases = homework_rule_errors(rows)
    >>> errors.shape, len(cases)
    ((50, 4), 50)
    """
    rows = np.asarray(triples, dtype=float)
    q0s, q1s, q2s = RandomCircleTriples.points(rows)
    errors, cases = np.empty((len(rows), 4)), []
    for k in range(len(rows)):
        c = circle_through(q0s[k], q1s[k], q2s[k])
        u1, u2 = q1s[k] - c.center, q2s[k] - c.center
        v_hw, theta_hw = homework_rule(c.case, c.u, u1, u2)
        end = c.center + np.cos(theta_hw) * c.u + np.sin(theta_hw) * v_hw
        mirror = c.center + 2 * (u2 @ c.u) / (c.u @ c.u) * c.u - u2
        at_beta = c.center + np.cos(c.beta) * c.u + np.sin(c.beta) * v_hw
        errors[k] = (
            np.linalg.norm(end - q2s[k]), np.linalg.norm(v_hw - c.v),
            np.linalg.norm(at_beta - q1s[k]), np.linalg.norm(end - mirror),
        )
        cases.append(c.case)
    return errors, cases
