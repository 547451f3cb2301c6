"""Assumptions of a proof: polynomial constraints and angle ranges, and how they are printed.

A :class:`Constraint` is a polynomial equation ``expr = 0`` (``unit(q)`` is
``|q|² − 1 = 0``); an :class:`AngleRange` is ``lo ≤ θ ≤ hi`` (either end may be
open).  Their text in a verdict is always derived from the expression; a
label given by the user is shown beside it, never instead of it.  Floats are
refused: proofs are exact (use ``sympy.Rational`` or ``sympy.nsimplify``).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import sympy
from sympy.algebras.quaternion import Quaternion

from ..algebra import as_vector, components, norm_squared

__all__ = ["Constraint", "AngleRange", "unit", "unit_vector_constraint", "text", "equation_text", "refuse_floats"]

_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def text(e: Any) -> str:
    """A one-line, readable form of a sympy expression: ``x**2*y - 1`` → ``x²·y − 1``.

    >>> x, y = sympy.symbols('x y')
    >>> text(x**2 * y - 3 * sympy.sin(x) ** 2 / y)
    'x²·y − 3·sin(x)²/y'
    """
    s = sympy.sstr(e, order="grlex")
    s = re.sub(r"\*\*(-?\d+)", lambda m: m.group(1).translate(_SUPERSCRIPT), s)
    s = s.replace("*", "·").replace(" - ", " − ").replace("(-", "(−").replace("[-", "[−")
    return "−" + s[1:] if s.startswith("-") else s


def equation_text(e: Any) -> str:
    """``e = 0`` printed as ``P = c`` with the constant moved to the right.

    >>> x, y = sympy.symbols('x y')
    >>> equation_text(x**2 + y**2 - 1), equation_text(x - y)
    ('x² + y² = 1', 'x − y = 0')
    """
    e = sympy.expand(e)
    c = e.as_coeff_Add()[0] if e.is_Add else (e if e.is_number else sympy.S.Zero)
    rest = e - c
    if rest.could_extract_minus_sign() and c != 0:
        rest, c = -rest, -c
    return f"{text(rest)} = {text(-c)}"


def refuse_floats(e: Any, what: str) -> None:
    """Raise ValueError naming the first Float in ``e``: proofs and assumptions are exact."""
    items = e if isinstance(e, (list, tuple)) else [e]
    for item in items:
        floats = sorted(sympy.sympify(item).atoms(sympy.Float), key=sympy.default_sort_key)
        if floats:
            raise ValueError(
                f"{what} contains the Float {floats[0]}: proofs are exact "
                f"(use sympy.Rational or sympy.nsimplify)"
            )


@dataclass(frozen=True)
class Constraint:
    """The polynomial assumption ``expr = 0``, printed from ``expr`` (``label`` is shown beside it).

    >>> x, y = sympy.symbols('x y', real=True)
    >>> Constraint(x**2 + y**2 - 1, 'unit circle')
    Constraint(x² + y² = 1 [unit circle])
    >>> Constraint(x - sympy.Float(0.5))
    Traceback (most recent call last):
    ...
    ValueError: the constraint contains the Float -0.500000000000000: proofs are exact (use sympy.Rational or ...)
    """

    expr: sympy.Expr
    label: str | None = None

    def __post_init__(self) -> None:
        e = None if isinstance(self.expr, (str, bytes, sympy.MatrixBase, Quaternion)) else sympy.sympify(self.expr)
        if not isinstance(e, sympy.Expr) or isinstance(e, sympy.MatrixBase):
            raise TypeError(f"a Constraint needs a sympy expression, got {type(self.expr).__name__}")
        refuse_floats(e, "the constraint")
        from .kernel import CertificateError, is_polynomial

        try:
            polynomial = is_polynomial(e)
        except CertificateError as exc:
            raise ValueError(f"the constraint {e} cannot be read exactly: {exc}") from None
        if not polynomial:
            raise ValueError(f"a Constraint must be a polynomial, without division: multiply {e} = 0 by its "
                             f"denominator (and assume that it is nonzero)")
        object.__setattr__(self, "expr", e)

    @property
    def text(self) -> str:
        """``expr = 0`` as an equation, with the user's label beside it."""
        eq = equation_text(self.expr)
        return f"{eq} [{self.label}]" if self.label else eq

    def __repr__(self) -> str:
        return f"Constraint({self.text})"


@dataclass(frozen=True)
class AngleRange:
    """The assumption ``lo ≤ θ ≤ hi`` (``<`` at an end with ``open_lo`` / ``open_hi``) for θ real.

    θ is a real symbol or function value; ``lo`` and ``hi`` exact real numbers.
    It licenses exactly the rewrites listed in :mod:`quatsym.verify.kernel`
    (``|θ| = θ`` for ``lo ≥ 0``, ``|sin θ| = sin θ`` on ``[0, π]``,
    ``atan2(k sin θ, k cos θ) = θ`` on ``(−π, π]``, ``k > 0``).

    >>> theta = sympy.Symbol('theta', real=True)
    >>> AngleRange(theta, 0, sympy.pi), AngleRange(theta, 0, sympy.pi, open_lo=True, open_hi=True)
    (AngleRange(0 ≤ theta ≤ pi), AngleRange(0 < theta < pi))
    """

    symbol: sympy.Expr
    lo: sympy.Expr
    hi: sympy.Expr
    open_lo: bool = False
    open_hi: bool = False
    _label: str = field(default="", repr=False, compare=False)

    def __post_init__(self) -> None:
        lo, hi = sympy.sympify(self.lo), sympy.sympify(self.hi)
        refuse_floats([lo, hi], "the AngleRange bounds")
        if not (lo.is_number and hi.is_number and lo.is_real is not False and hi.is_real is not False):
            raise TypeError(f"AngleRange bounds must be real numbers, got [{self.lo}, {self.hi}]")
        from .kernel import CertificateError, compare

        try:
            s = compare(hi, lo)
        except CertificateError as exc:
            raise ValueError(f"AngleRange bounds [{self.lo}, {self.hi}] cannot be read exactly: {exc}") from None
        if s is None:
            raise ValueError(f"AngleRange bounds [{self.lo}, {self.hi}]: the kernel cannot decide whether lo < hi "
                             f"(rigorous intervals do not separate them)")
        if s < 0 or (s == 0 and (self.open_lo or self.open_hi)):
            raise ValueError(f"AngleRange needs lo < hi (lo ≤ hi if closed): [{self.lo}, {self.hi}] is empty")
        object.__setattr__(self, "lo", lo)
        object.__setattr__(self, "hi", hi)

    @property
    def label(self) -> str:
        left, right = ("<" if self.open_lo else "≤"), ("<" if self.open_hi else "≤")
        return f"{self.lo} {left} {self.symbol} {right} {self.hi}"

    text = label

    def __repr__(self) -> str:
        return f"AngleRange({self.label})"


def unit(q: Quaternion | Sequence[object], name: str | None = None) -> Constraint:
    """The constraint |q|² − 1 = 0 for a symbolic quaternion q.

    >>> from quatsym.algebra import symbolic_quaternion
    >>> unit(symbolic_quaternion('p'), 'p')
    Constraint(p_w² + p_x² + p_y² + p_z² = 1 [|p| = 1])
    """
    return Constraint(sympy.expand(norm_squared(q) - 1), f"|{name}| = 1" if name else None)


def unit_vector_constraint(v: Quaternion | Sequence[object], name: str | None = None) -> Constraint:
    """The constraint |v|² − 1 = 0 for a 3-vector or a *pure* quaternion v.

    A quaternion whose scalar part is not exactly 0 is refused (for |q| = 1
    use :func:`unit`): dropping a symbolic scalar part would prove things
    about a different vector.

    >>> x, y, z = sympy.symbols('x y z', real=True)
    >>> unit_vector_constraint((x, y, z), 'v')
    Constraint(x² + y² + z² = 1 [|v| = 1])
    >>> from quatsym.algebra import symbolic_quaternion
    >>> unit_vector_constraint(symbolic_quaternion('p'), 'p')
    Traceback (most recent call last):
    ...
    ValueError: unit_vector_constraint needs a pure quaternion, but the scalar part p_w is not 0 (for ...
    """
    if isinstance(v, Quaternion) and sympy.sympify(v.a).is_zero is not True:
        raise ValueError(
            f"unit_vector_constraint needs a pure quaternion, but the scalar part {v.a} is not 0 "
            f"(for |q| = 1 use unit(q))"
        )
    m = as_vector(v)
    return Constraint(sympy.expand(m.dot(m) - 1), f"|{name}| = 1" if name else None)


def _quaternion_norm_refused(q: Quaternion, what: str) -> None:
    if getattr(q, "_norm", None) is not None:
        raise ValueError(
            f"{what} is a Quaternion built with norm={q._norm}: sympy then reports that norm without "
            f"computing it, which a proof cannot see — build it without norm= and state |q| = 1 with unit(q)"
        )


def components_of(q: Quaternion) -> tuple:
    """The components of a Quaternion, refusing one that carries a hidden ``norm=``."""
    _quaternion_norm_refused(q, "a quaternion")
    return components(q)
