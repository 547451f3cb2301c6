"""The search's polynomial view of sympy expressions (untrusted: the kernel re-checks everything).

Atoms, fractions over ℚ (sympy's sparse polynomial rings, with a block order for
elimination), opaque nodes, rewriting by ``xreplace``, signs of exact numbers by
``mpmath.iv`` and "by form" tests.  These use sympy's automatic evaluation and
heuristics and serve only to *find* certificates (:mod:`quatsym.verify.search`);
:mod:`quatsym.verify.kernel` decides on its own terms, with FLINT.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import mpmath
import sympy
from sympy.core.function import AppliedUndef
from sympy.polys.domains import QQ
from sympy.polys.orderings import MonomialOrder, grevlex
from sympy.polys.rings import PolyElement, ring

from .kernel import CertificateError, Relation

__all__ = ["Algebra", "Fraction", "TRANSPARENT_FUNCTIONS", "is_transparent", "mask_opaque", "apply_rewrite",
           "sign_of_number", "is_declared_positive", "is_real_by_form", "is_nonnegative_by_form", "denominators",
           "strictly_within"]

#: Functions whose value depends only on the values of their arguments: a rewrite may act inside
#: them.  Every other node (derivatives, integrals, limits, sums, transforms, Piecewise, …) is
#: opaque: it may be replaced as a whole, never inside.
TRANSPARENT_FUNCTIONS = (
    sympy.sin, sympy.cos, sympy.tan, sympy.cot, sympy.sec, sympy.csc, sympy.asin, sympy.acos, sympy.atan,
    sympy.acot, sympy.atan2, sympy.sinh, sympy.cosh, sympy.tanh, sympy.exp, sympy.log, sympy.Abs,
    sympy.sign, sympy.re, sympy.im, sympy.conjugate, sympy.arg, sympy.floor, sympy.ceiling, sympy.Min,
    sympy.Max,
)


def is_transparent(node: Any) -> bool:
    """A node a rewrite may act inside: an atom, +, ×, a power, f(…) for an undefined or listed function."""
    return (node.is_Atom or node.is_Add or node.is_Mul or node.is_Pow or isinstance(node, AppliedUndef)
            or node.func in TRANSPARENT_FUNCTIONS)


def mask_opaque(e: Any, keep: Any = None) -> tuple[Any, dict]:
    """``e`` with every maximal opaque node (other than ``keep``) replaced by a fresh symbol, and the way back."""
    hidden = {}
    for node in sympy.preorder_traversal(e):
        if not is_transparent(node) and node != keep and node not in hidden:
            hidden[node] = sympy.Dummy("opaque")
    masked = e.xreplace(hidden)
    return masked, {d: n for n, d in hidden.items()}


def apply_rewrite(e: Any, old: Any, new: Any) -> Any:
    """Replace every occurrence of ``old`` in ``e`` that is not inside an opaque node by ``new``."""
    masked, back = mask_opaque(e, keep=old)
    return masked.xreplace({old: new}).xreplace(back)


def _collect_atoms(e: Any, out: set, alias: dict | None = None) -> None:
    if e.is_Rational:
        return
    if e.is_Symbol:
        out.add(alias.get(e, e) if alias else e)
    elif e.is_Add or e.is_Mul:
        for a in e.args:
            _collect_atoms(a, out, alias)
    elif e.is_Pow and e.exp.is_Integer:
        _collect_atoms(e.base, out, alias)
    elif e.is_Pow and e.exp.is_Rational:
        out.add(sympy.Pow(e.base, sympy.Rational(1, e.exp.q)))
    else:
        out.add(e)


class _BlockGrevlex(MonomialOrder):
    """grevlex on the first k variables, then grevlex on the rest (an elimination order)."""

    alias = "block-grevlex"
    is_global = True

    def __init__(self, k: int) -> None:
        self.k = k

    def __call__(self, m: tuple) -> tuple:
        a, b = m[: self.k], m[self.k:]
        return (sum(a), tuple(-x for x in reversed(a)), sum(b), tuple(-x for x in reversed(b)))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, _BlockGrevlex) and other.k == self.k

    def __hash__(self) -> int:
        return hash(("block-grevlex", self.k))


@dataclass(frozen=True)
class Fraction:
    """``numer / denom``, two polynomials of one ring."""

    numer: Any
    denom: Any


class Algebra:
    """Expressions as fractions of polynomials over QQ in their atoms.

    ``stand_in`` maps atoms to the symbols that stand for them in a
    certificate's polynomials (``a₀ = sin(t)``); those symbols are read as the
    atoms.  Generators: function atoms, then symbols (the search's Gröbner
    bases use this block order to eliminate function atoms first).

    >>> x, y = sympy.symbols('x y')
    >>> A = Algebra([(x**2 - y**2) / (x - y)])
    >>> f = A.fraction((x**2 - y**2) / (x - y))
    >>> f.numer.as_expr(), f.denom.as_expr()
    (x**2 - y**2, x - y)
    """

    def __init__(self, exprs: Iterable[Any], *, first: Iterable[sympy.Expr] = (),
                 stand_in: dict | None = None) -> None:
        stand_in = {} if stand_in is None else stand_in
        alias = {s: a for a, s in stand_in.items() if s is not a}
        atoms: set = set()
        for e in exprs:
            _collect_atoms(sympy.sympify(e), atoms, alias)
        first = list(first)
        rest = sorted(atoms - set(first), key=sympy.default_sort_key)
        fns = [a for a in first if not a.is_Symbol] + [a for a in rest if not a.is_Symbol]
        syms = [a for a in first if a.is_Symbol] + [a for a in rest if a.is_Symbol]
        self.atoms = fns + syms
        for a in self.atoms:
            if a not in stand_in:
                stand_in[a] = a if a.is_Symbol else sympy.Dummy(f"a{len(stand_in)}")
        gens = [stand_in[a] for a in self.atoms] or [sympy.Dummy("one")]
        k = len(fns)
        order = grevlex if k in (0, len(self.atoms)) else _BlockGrevlex(k)
        self.ring, *self.gens = ring(gens, QQ, order)
        self.gen_of = dict(zip(self.atoms, self.gens, strict=False))
        for s, a in alias.items():
            if a in self.gen_of:
                self.gen_of[s] = self.gen_of[a]
        self.back = {stand_in[a]: a for a in self.atoms}

    def fraction(self, e: Any) -> Fraction:
        """``e`` as numerator/denominator polynomials, with the denominators combined as written.

        Nothing is cancelled: the denominator is a product of the numerators
        of the expression's own denominators (and of roots ``b^(1/q)`` in a
        denominator), so it is nonzero wherever they all are.
        """
        n, dens = self._fraction(sympy.sympify(e))
        d = self.ring.one
        for poly, k in dens.values():
            d *= poly**k
        return Fraction(n, d)

    def _fraction(self, e: Any) -> tuple[Any, dict]:
        R = self.ring
        if e.is_Rational:
            return R(QQ.convert(e)), {}
        if e in self.gen_of:
            return self.gen_of[e], {}
        if e.is_Add:
            parts = [self._fraction(a) for a in e.args]
            lcm: dict = {}
            for _, dens in parts:
                for key, (poly, k) in dens.items():
                    if k > lcm.get(key, (poly, 0))[1]:
                        lcm[key] = (poly, k)
            n = R.zero
            for num, dens in parts:
                for key, (poly, k) in lcm.items():
                    missing = k - dens.get(key, (poly, 0))[1]
                    if missing:
                        num = num * poly**missing
                n += num
            return n, lcm
        if e.is_Mul:
            n = R.one
            out: dict = {}
            for a in e.args:
                num, dens = self._fraction(a)
                n *= num
                for key, (poly, k) in dens.items():
                    out[key] = (poly, out.get(key, (poly, 0))[1] + k)
            return n, out
        if e.is_Pow and e.exp.is_Integer:
            num, dens = self._fraction(e.base)
            k = int(e.exp)
            if k >= 0:
                return num**k, {key: (poly, m * k) for key, (poly, m) in dens.items()}
            n = R.one
            for poly, m in dens.values():
                n *= poly ** (m * -k)
            if num == 0:
                raise CertificateError(f"division by {e.base}, which is identically 0")
            if num.is_ground:
                return n.quo_ground(num.LC ** -k), {}
            return n, {frozenset(num.items()): (num, -k)}
        if e.is_Pow and e.exp.is_Rational:
            root = self.gen_of.get(sympy.Pow(e.base, sympy.Rational(1, e.exp.q)))
            if root is not None:
                p = int(e.exp.p)
                return (root**p, {}) if p > 0 else (R.one, {frozenset(root.items()): (root, -p)})
        raise CertificateError(f"{e} is not in the algebra of these expressions")

    def difference_numerator(self, a: Any, b: Any) -> PolyElement:
        """The numerator of a − b from the fractions of a and b (not from sympy's a − b)."""
        fa, fb = self.fraction(a), self.fraction(b)
        return fa.numer * fb.denom - fb.numer * fa.denom

    def polynomial(self, e: Any) -> PolyElement:
        """``e`` as a polynomial; CertificateError if it has a non-constant denominator."""
        f = self.fraction(e)
        if not f.denom.is_ground:
            raise CertificateError(f"{e} is not a polynomial in its atoms")
        return f.numer.quo_ground(f.denom.LC)

    def relation(self, r: Relation, constraints: Sequence[sympy.Expr]) -> PolyElement:
        if r.kind == "constraint":
            if not (isinstance(r.arg, int) and 0 <= r.arg < len(constraints)):
                raise CertificateError(f"no constraint number {r.arg}")
            return self.polynomial(constraints[r.arg])
        if r.kind == "pythagoras":
            return self.polynomial(sympy.sin(r.arg) ** 2 + sympy.cos(r.arg) ** 2 - 1)
        if r.kind == "root":
            # only for a polynomial b: then some y solves y^q = b at every point, so the relation
            # says nothing about the other variables (with b = 1/x, x = 0 would admit no y)
            b = self.fraction(r.arg.base)
            if not b.denom.is_ground:
                raise CertificateError(f"root relation for {r.arg}: its base is not a polynomial")
            return self.fraction(r.arg).numer ** _root_index(r.arg) - b.numer.quo_ground(b.denom.LC)
        raise CertificateError(f"unknown relation {r.kind!r}")

    def to_expr(self, p: PolyElement) -> sympy.Expr:
        """A ring element as a sympy expression in the symbols and the atoms' stand-ins."""
        return p.as_expr()

    def to_atoms(self, p: PolyElement) -> sympy.Expr:
        """A ring element as a sympy expression in the atoms themselves (sympy may then simplify it)."""
        return p.as_expr().xreplace(self.back)


def _root_index(a: Any) -> int:
    """q for an atom ``b**(1/q)`` (q ≥ 2), else CertificateError."""
    if a.is_Pow and a.exp.is_Rational and a.exp.p == 1 and a.exp.q >= 2:
        return int(a.exp.q)
    raise CertificateError(f"{a} is not a root b**(1/q)")


# --------------------------------------------------------------------------
# exact numbers: signs by interval arithmetic
# --------------------------------------------------------------------------


def _interval(e: Any) -> Any:
    iv = mpmath.iv
    if e.is_Integer:
        return iv.mpf(int(e))
    if e.is_Rational:
        return iv.mpf(int(e.p)) / iv.mpf(int(e.q))
    if e is sympy.pi:
        return iv.pi
    if e is sympy.E:
        return iv.e
    if e.is_Add:
        out = iv.mpf(0)
        for a in e.args:
            out += _interval(a)
        return out
    if e.is_Mul:
        out = iv.mpf(1)
        for a in e.args:
            out *= _interval(a)
        return out
    if e.is_Pow:
        b = _interval(e.base)
        if e.exp.is_Integer:
            return b ** int(e.exp)
        if e.exp == sympy.S.Half and b.a >= 0:
            return iv.sqrt(b)
        if e.exp == -sympy.S.Half and b.a > 0:
            return 1 / iv.sqrt(b)
        if e.exp.is_Rational and b.a > 0:
            return iv.exp(iv.log(b) * _interval(e.exp))
        raise ValueError
    fns = {sympy.sin: iv.sin, sympy.cos: iv.cos, sympy.exp: iv.exp}
    if e.func in fns:
        return fns[e.func](_interval(e.args[0]))
    if e.func is sympy.log:
        a = _interval(e.args[0])
        if a.a > 0:
            return iv.log(a)
    if e.func is sympy.atan2:
        return iv.atan2(_interval(e.args[0]), _interval(e.args[1]))
    if e.func is sympy.Abs:
        a = _interval(e.args[0])
        return iv.mpf([max(0, a.a, -a.b), max(abs(a.a), abs(a.b))]) if not (a.a <= 0 <= a.b) else \
            iv.mpf([0, max(abs(a.a), abs(a.b))])
    raise ValueError


def sign_of_number(e: Any) -> int | None:
    """−1, 0 or 1 for an exact real number ``e``; None if it cannot be decided.

    0 only when ``expand(e)`` is literally 0; otherwise the sign of an interval
    enclosure (outward rounding) that excludes 0, at up to 400 bits.

    >>> sign_of_number(sympy.pi - sympy.Rational(22, 7)), sign_of_number(sympy.sqrt(2) ** 2 - 2)
    (-1, 0)
    """
    e = sympy.sympify(e)
    if e.free_symbols or e.has(sympy.nan, sympy.zoo, sympy.oo, -sympy.oo, sympy.I):
        return None
    if sympy.expand(e) == 0:
        return 0
    saved = mpmath.iv.prec
    try:
        for bits in (60, 150, 400):
            mpmath.iv.prec = bits
            try:
                v = _interval(e)
            except (ValueError, ZeroDivisionError, TypeError):
                return None
            if v.a > 0:
                return 1
            if v.b < 0:
                return -1
    finally:
        mpmath.iv.prec = saved
    return None


def is_declared_positive(e: Any) -> bool:
    """``e > 0`` by the form of ``e`` and the declared assumptions of its symbols alone.

    Positive rationals, π, e; symbols and function values declared positive;
    sums and products of positive terms; ``b**n`` with b positive, or n even and
    b a symbol declared real and nonzero; ``exp(real)``.

    >>> r = sympy.Symbol('r', positive=True)
    >>> is_declared_positive(r**2 + 1), is_declared_positive(sympy.Symbol('x', real=True) ** 2)
    (True, False)
    """
    e = sympy.sympify(e)
    if e.is_Rational:
        return bool(e > 0)
    if e is sympy.pi or e is sympy.E:
        return True
    if e.is_Symbol or isinstance(e, AppliedUndef):
        return e.is_positive is True
    if e.is_Add or e.is_Mul:
        return all(is_declared_positive(a) for a in e.args)
    if e.is_Pow:
        if is_declared_positive(e.base) and e.exp.is_real:
            return True
        return bool(e.exp.is_Integer and e.exp % 2 == 0 and e.base.is_Symbol and e.base.is_extended_real
                    and e.base.is_nonzero)
    if e.func is sympy.exp:
        return is_real_by_form(e.args[0])
    return False


def is_real_by_form(e: Any) -> bool:
    """``e`` is real by its form: real symbols, rationals, π, and +, ×, integer powers, sin, cos,
    exp, atan2 of real expressions, |·| of anything, √ of an expression nonnegative by form."""
    e = sympy.sympify(e)
    if e.is_Rational or e is sympy.pi or e is sympy.E:
        return True
    if e.is_Symbol or isinstance(e, AppliedUndef):
        return e.is_real is True
    if e.is_Add or e.is_Mul:
        return all(is_real_by_form(a) for a in e.args)
    if e.is_Pow:
        if e.exp.is_Integer:
            return is_real_by_form(e.base)
        return bool(e.exp.is_Rational and e.exp > 0 and is_nonnegative_by_form(e.base))
    if e.func in (sympy.sin, sympy.cos, sympy.exp, sympy.atan2):
        return all(is_real_by_form(a) for a in e.args)
    return e.func is sympy.Abs


def is_nonnegative_by_form(e: Any) -> bool:
    """``e ≥ 0`` by its form: nonnegative rationals, π, symbols declared nonnegative, |·|, even powers
    and √ of real expressions, sums and products of nonnegative terms, exp of a real, and
    atan2(Y, X) with Y nonnegative (its value then lies in [0, π]).

    >>> x = sympy.Symbol('x', real=True)
    >>> is_nonnegative_by_form(sympy.atan2(sympy.sqrt(x**2 + 1), x)), is_nonnegative_by_form(x)
    (True, False)
    """
    e = sympy.sympify(e)
    if e.is_Rational:
        return bool(e >= 0)
    if e is sympy.pi or e is sympy.E:
        return True
    if e.is_Symbol or isinstance(e, AppliedUndef):
        return e.is_nonnegative is True
    if e.is_Add or e.is_Mul:
        return all(is_nonnegative_by_form(a) for a in e.args)
    if e.is_Pow:
        if e.exp.is_Integer and e.exp % 2 == 0:
            return is_real_by_form(e.base)
        if e.exp.is_Rational:
            return is_nonnegative_by_form(e.base)
        return False
    if e.func is sympy.Abs:
        return True
    if e.func is sympy.exp:
        return is_real_by_form(e.args[0])
    if e.func is sympy.atan2:
        return is_nonnegative_by_form(e.args[0]) and is_real_by_form(e.args[1])
    return False


# --------------------------------------------------------------------------
# the rules
# --------------------------------------------------------------------------


def denominators(e: sympy.Basic) -> set:
    """The bases of the powers in ``e`` whose exponent is not known to be ≥ 0 (each must be nonzero
    for ``e`` to be defined), outside opaque nodes.

    >>> x, y, a = sympy.symbols('x y a', real=True)
    >>> sorted(denominators(1 / (x - y) + 1 / sympy.sqrt(x) + y**a), key=str)
    [x, x - y, y]
    """
    masked, back = mask_opaque(sympy.sympify(e))
    out = set()
    for p in sympy.preorder_traversal(masked):
        if p.is_Pow and p.exp.is_nonnegative is not True:
            out.add(p.base.xreplace(back))
    return out


def strictly_within(rng: Any, lo: Any, hi: Any) -> bool:
    """The range lies in the open interval (lo, hi) (±oo: no bound)."""
    if lo != -sympy.oo:
        s = sign_of_number(rng.lo - lo)
        if s is None or s < 0 or (s == 0 and not rng.open_lo):
            return False
    if hi != sympy.oo:
        s = sign_of_number(hi - rng.hi)
        if s is None or s < 0 or (s == 0 and not rng.open_hi):
            return False
    return True
