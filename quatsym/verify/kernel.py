"""The proof kernel: a small checker of certificates, on exact terms of its own.

:func:`quatsym.verify.prove_zero` *searches* for a proof with anything that
helps (Gröbner bases, rewriting, sympy); a verdict ``PROVEN`` is printed only
after :func:`check` has accepted the :class:`Certificate` the search produced.

Size and trusted dependencies
-----------------------------
This module (about 1,600 lines, 1,250 of them code — more than the sympy-based
kernel it replaces, which left its arithmetic and its numbers to sympy) is the
whole trusted part.  It depends on FLINT through python-flint (``fmpq_mpoly``:
exact polynomials over ℚ, their factorization; ``arb``: rigorous balls; ``fmpz``
factorization of integers) and on Python's ``fractions`` and ``hashlib`` (term
fingerprints, used only to skip comparisons, never to accept one).  From sympy it only *reads*
trees (``type``, ``.args``, ``.p``/``.q`` of rationals, the *declared*
assumptions of symbols): it never calls a sympy constructor, ``xreplace``,
``expand``, a zero test or a sign — sympy's automatic evaluation (which
decides ``sign``, ``floor``, ``atan2`` branches numerically) is not trusted.
It imports nothing from the search or the assumptions modules.

Terms
-----
A claim is read into the kernel's terms: rationals, sums, products, integer
powers and *atoms*.  An atom is a symbol, π, e, a root ``b^(1/q)``, a function
``F(A, …)`` (sin, cos, …, sign, floor, Max …, and undefined ``f``), a
derivative of an undefined function (the variables sorted: mixed partials
commute, which assumes f is C² — stated in every verdict that has one), or an
opaque node (integrals, limits, Piecewise …; equal only to itself).  Two atoms
are equal when their heads are and their arguments have the same exact
canonical polynomial (arguments are compared exactly, never numerically).
Reading applies only these exact rules: ``sin``/``cos`` of ``B + mπ/2`` (the
shift laws), of ``−B`` (parity), and at ``kπ/12`` (radicals); ``|−A| = |A|``,
``|c·A| = |c|·|A|``; roots of rationals split into roots of primes
(``√12 = 2·√3``); ``exp 0 = 1``, ``log 1 = 0``.  Every other function is an
atom (``sign(u + log 4 − 2 log 2)`` stays ``sign(…)``).

Signs and nonzero-ness of closed terms: *zero* only when the canonical
polynomial is exactly 0 (roots of distinct primes are linearly independent);
*positive / negative / nonzero* only when an arb ball (64 to 800 bits)
excludes 0.  Anything else is undecided and the step is refused.

Certificate format
------------------
* ``constraints`` — polynomial assumptions ``gᵢ = 0``; ``ranges`` — intervals
  ``lo ≤ θ ≤ hi`` (objects with ``symbol``, ``lo``, ``hi``, ``open_lo``,
  ``open_hi``, read once: :class:`~quatsym.verify.AngleRange`; either end open).
* ``components`` — one :class:`ComponentCertificate` per claim component:
  ``rewrites`` (each replaces every occurrence of ``old`` by ``new`` outside
  opaque nodes, checked on the kernel's terms and licensed by ``rule``:
  ``ideal`` (numerator of old − new = Σ cⱼ rⱼ), ``abs`` / ``abs-sin`` /
  ``atan2`` (by range k, decided with arb), ``abs-nonneg`` (X ≥ 0 by its form),
  ``sin-add`` / ``cos-add`` (addition laws)); ``result`` (must equal the
  rewritten claim as a fraction); ``numerator`` N of the result; ``cofactors``
  with ``N = Σ cⱼ rⱼ``.  Relations: ``('constraint', i)``, ``('pythagoras', X)``
  (sin²X + cos²X − 1), ``('root', b**(1/q))`` ((b^(1/q))^q − b, b a polynomial).
* ``conditions`` — every denominator, printed (``D ≠ 0``) or dismissed:
  ``('positive',)`` by form and declared assumptions, ``('equals', P, N, M,
  cofactors)``, ``('same-as', E, λ, N, Nₑ, cofactors)``, ``('range', k)``.
* ``point`` — exact values of the symbols and undefined-function values where
  every constraint is exactly 0, every range, declared assumption and printed
  condition holds (decided as above): the assumptions are not vacuous.  Two
  values of one function at arguments that are not *decidably* different are
  refused.
* ``atoms`` — ``(stand-in, atom)``: Dummy symbols that stand for atoms in
  numerators and cofactors only.

Declared symbol assumptions understood (and printed by the verdict): real,
positive, negative, nonnegative, nonpositive, nonzero, integer, even, odd,
rational (and finite, complex, commutative=True).  A symbol declaring anything
else (polar, extended_*, zero, prime, commutative=False …) is refused; an
undefined function may declare only real, positive, negative or nonzero.

What stays checked by this kernel alone (not by the Coq export): the reading
of the claim, the rewrite licences other than ``ideal``, the side conditions and
the point.  The ring identities (every ``Σ cⱼ rⱼ``) are exported by
:func:`identities` to be re-checked by Coq's ``ring``.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import flint
import sympy
from sympy.core.function import AppliedUndef

__all__ = [
    "CertificateError", "Rewrite", "Relation", "Condition", "ComponentCertificate", "Certificate",
    "check", "explain", "identities", "read", "sign", "check_point", "check_counterexample", "value_text",
    "declared_facts", "refused_assumption", "equal_terms", "fraction_of", "compare", "is_polynomial",
]


class CertificateError(ValueError):
    """A certificate that the kernel does not accept; the message names the failed step."""


class _Undecided(Exception):
    """An arb ball that does not decide, or a value that is not a real number."""


@dataclass(frozen=True)
class Relation:
    """A generator of the ideal: ``('constraint', i)``, ``('pythagoras', X)`` or ``('root', b**(1/q))``."""

    kind: str
    arg: Any


@dataclass(frozen=True)
class Rewrite:
    """Replace every ``old`` by ``new``; ``rule`` and ``data`` say why that is true."""

    rule: str
    old: sympy.Expr
    new: sympy.Expr
    data: tuple = ()


@dataclass(frozen=True)
class Condition:
    """A denominator ``expr``: printed (``dismissal`` None) or dismissed (see the module docstring)."""

    expr: sympy.Expr
    dismissal: tuple | None = None


@dataclass(frozen=True)
class ComponentCertificate:
    """The proof of one component ``claim = 0``: rewrites, then ``numerator = Σ cofactor · relation``."""

    claim: sympy.Expr
    rewrites: tuple
    result: sympy.Expr
    numerator: sympy.Expr
    cofactors: tuple


@dataclass(frozen=True)
class Certificate:
    """Everything :func:`check` needs; see the module docstring for the format."""

    constraints: tuple
    ranges: tuple
    components: tuple
    conditions: tuple
    point: tuple
    atoms: tuple = ()

    def check(self) -> bool:
        """Run the kernel on this certificate: True, or :class:`CertificateError`."""
        return check(self)

    def __repr__(self) -> str:
        return explain(self)


# --------------------------------------------------------------------------
# terms: ('q', Fraction) | ('+', terms) | ('*', terms) | ('^', term, int) | Atom
# --------------------------------------------------------------------------

ZERO, ONE = ("q", Fraction(0)), ("q", Fraction(1))


class Atom:
    """An atom: ``kind`` (sym, pi, E, I, root, fn, undef, deriv, opaque), ``head`` and canonical argument keys."""

    __slots__ = ("kind", "head", "args", "key", "label", "_hash")

    def __init__(self, kind: str, head: Any, args: tuple = ()) -> None:
        self.kind, self.head, self.args = kind, head, args
        self.key = (kind, head, args)
        self._hash = hash(self.key)
        name = head.__name__ if isinstance(head, type) else str(head)
        self.label = name + ("(" + ", ".join(_key_label(a) for a in args) + ")" if args else "")

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Atom) and self._hash == other._hash and self.key == other.key

    def __hash__(self) -> int:
        return self._hash

    def __repr__(self) -> str:
        return self.label


# canonical polynomials (pure Python, for atom arguments): {monomial: Fraction}, a monomial a
# frozenset of (atom, exponent); a key is (numerator, denominator) frozen, denominator normalized

def _mono_mul(m1: frozenset, m2: frozenset) -> tuple[Fraction, frozenset]:
    d = dict(m1)
    for a, e in m2:
        d[a] = d.get(a, 0) + e
    c = Fraction(1)
    for a in list(d):
        if a.kind == "root" and a.head[1] == 1:  # a = p^(1/q), p prime: p^(e/q) with e < q
            p, q = a.head[0], a.head[2]
            if d[a] >= q:
                c *= Fraction(p) ** (d[a] // q)
                d[a] %= q
        if d[a] == 0:
            del d[a]
    return c, frozenset(d.items())


def _padd(p: dict, q: dict, s: Fraction = Fraction(1)) -> dict:
    out = dict(p)
    for m, c in q.items():
        v = out.get(m, 0) + s * c
        if v:
            out[m] = v
        else:
            out.pop(m, None)
    return out


def _pmul(p: dict, q: dict) -> dict:
    out: dict = {}
    for m1, c1 in p.items():
        for m2, c2 in q.items():
            c, m = _mono_mul(m1, m2)
            v = out.get(m, 0) + c * c1 * c2
            if v:
                out[m] = v
            else:
                out.pop(m, None)
    return out


def _ppow(p: dict, n: int) -> dict:
    out: dict = {frozenset(): Fraction(1)}
    for _ in range(n):
        out = _pmul(out, p)
    return out


def _mono_label(m: frozenset) -> str:
    return "·".join(sorted(f"{a.label}^{e}" for a, e in m))


def _poly_label(p: Any) -> str:
    return " + ".join(sorted(f"{c}*{_mono_label(m)}" for m, c in dict(p).items())) or "0"


def _key_label(k: tuple) -> str:
    n, d = k
    return _poly_label(n) if d == _ONE_KEY else f"({_poly_label(n)})/({_poly_label(d)})"


_ONE_KEY: frozenset = frozenset({(frozenset(), Fraction(1))})


def _pfrac(t: Any, memo: dict) -> tuple[dict, dict]:
    """(numerator, denominator) pure polynomials of a term."""
    if t in memo:
        return memo[t]
    if isinstance(t, Atom):
        r: tuple[dict, dict] = ({frozenset({(t, 1)}): Fraction(1)}, {frozenset(): Fraction(1)})
    elif t[0] == "q":
        r = ({frozenset(): t[1]} if t[1] else {}, {frozenset(): Fraction(1)})
    elif t[0] == "+":
        n: dict = {}
        d: dict = {frozenset(): Fraction(1)}
        for a in t[1]:
            an, ad = _pfrac(a, memo)
            n, d = (_padd(n, an), d) if ad == d else (_padd(_pmul(n, ad), _pmul(an, d)), _pmul(d, ad))
        r = (n, d)
    elif t[0] == "*":
        n, d = {frozenset(): Fraction(1)}, {frozenset(): Fraction(1)}
        for a in t[1]:
            an, ad = _pfrac(a, memo)
            n, d = _pmul(n, an), _pmul(d, ad)
        r = (n, d)
    else:
        bn, bd = _pfrac(t[1], memo)
        r = (_ppow(bn, t[2]), _ppow(bd, t[2])) if t[2] >= 0 else (_ppow(bd, -t[2]), _ppow(bn, -t[2]))
        if not r[1]:
            raise CertificateError(f"division by {_text(t[1])}, which is identically 0")
    memo[t] = r
    return r


_KEYS: dict = {}


def key(t: Any) -> tuple:
    """The canonical key of a term: (numerator, denominator) with the denominator's first term 1."""
    if t in _KEYS:
        return _KEYS[t]
    if len(_KEYS) > 200000:
        _KEYS.clear()
    _KEYS[t] = k = _key(t)
    return k


def _key(t: Any) -> tuple:
    n, d = _pfrac(t, {})
    if not d:
        raise CertificateError("division by 0")
    if not n:
        return (frozenset(), _ONE_KEY)
    lead = min(d, key=_mono_label)
    c = d[lead]
    return (frozenset((m, v / c) for m, v in n.items()), frozenset((m, v / c) for m, v in d.items()))


def _from_poly(p: Any) -> Any:
    terms = []
    for m, c in sorted(dict(p).items(), key=lambda mc: _mono_label(mc[0])):
        fs = [("^", a, e) if e != 1 else a for a, e in sorted(m, key=lambda ae: ae[0].label)]
        terms.append(("*", (("q", c), *fs)) if fs else ("q", c))
    return terms[0] if len(terms) == 1 else ("+", tuple(terms)) if terms else ZERO


def _from_key(k: tuple) -> Any:
    n, d = k
    return _from_poly(n) if d == _ONE_KEY else ("*", (_from_poly(n), ("^", _from_poly(d), -1)))


def _is_rational_key(k: tuple) -> Fraction | None:
    n, d = k
    if d == _ONE_KEY and all(not m for m in dict(n)):
        return dict(n).get(frozenset(), Fraction(0))
    return None


def equal_terms(a: Any, b: Any) -> bool:
    """Exact equality of two terms (canonical keys)."""
    return key(a) == key(b)


# ---- smart constructors: the kernel's only evaluation rules --------------------------------

_PI = Atom("pi", "pi")
_E = Atom("E", "E")


def _root(base: Any, q: int) -> Any:
    """``base^(1/q)`` (principal root); roots of positive rationals split into roots of primes."""
    k = key(base)
    r = _is_rational_key(k)
    if r is not None and r >= 0:
        if r == 0:
            return ZERO
        coeff, factors = Fraction(1), []
        num, den = r.numerator, r.denominator
        num *= den ** (q - 1)  # (n/d)^(1/q) = (n d^(q−1))^(1/q) / d
        coeff /= den
        for fp, fe in flint.fmpz(num).factor() if num > 1 else []:
            p, e = int(fp), int(fe)
            coeff *= Fraction(p) ** (e // q)
            if e % q:
                factors.append(("^", Atom("root", (p, 1, q)), e % q))
        return ("*", (("q", coeff), *factors)) if factors else ("q", coeff)
    n, d = k
    if d == _ONE_KEY and len(n) == 1:  # (c·Π aᵢ^eᵢ)^(1/q) = c^(1/q)·Π |aᵢ|^(eᵢ/q) for the factors aᵢ^eᵢ ≥ 0, q | eᵢ
        ((mono, c),) = tuple(n)
        out, rest = [], {}
        for a, e in mono:
            if e % q == 0 and is_real(a) and (e % 2 == 0 or is_nonneg(a)):
                m = e // q
                out.append(("^", a if m % 2 == 0 or is_nonneg(a) else function("Abs", [a]), m))
            else:
                rest[a] = e
        if out and c > 0:
            left = ("*", (("q", c), *[("^", a, e) for a, e in rest.items()]))
            return ("*", (_root(left, q), *out))
    return Atom("root", ("b", 0, q), (k,))


def _trig(name: str, arg: Any) -> Any:
    k = key(arg)
    n, d = k
    if d != _ONE_KEY:
        return Atom("fn", name, (k,))
    pi_mono = frozenset({(_PI, 1)})
    c = dict(n).get(pi_mono, Fraction(0))
    rest = {m: v for m, v in dict(n).items() if m != pi_mono}
    m = int((2 * c) // 1)
    c2 = c - Fraction(m, 2)
    if m and (rest or c2):  # shift laws: f(Y + mπ/2)
        y = ("+", (_from_poly(rest), ("*", (("q", c2), _PI))))
        s, fn = {0: (1, name), 1: (1 if name == "sin" else -1, "cos" if name == "sin" else "sin"),
                 2: (-1, name), 3: (-1 if name == "sin" else 1, "cos" if name == "sin" else "sin")}[m % 4]
        return ("*", (("q", Fraction(s)), _trig(fn, y)))
    if not rest:
        twelfths = 12 * c
        if twelfths.denominator == 1:
            j = int(twelfths) % 24  # f(jπ/12)
            s = _sin_twelfths(j if name == "sin" else (6 - j) % 24)
            return s
        if m:
            return _trig(name, ("*", (("q", c2), _PI)))
    lead = min(rest, key=_mono_label) if rest else None
    if lead is not None and not c and rest[lead] < 0:  # parity
        neg = _from_poly({mm: -v for mm, v in rest.items()})
        return ("*", (("q", Fraction(-1)), _trig(name, neg))) if name == "sin" else _trig(name, neg)
    return Atom("fn", name, (k,))


def _sin_twelfths(j: int) -> Any:
    """sin(jπ/12) in radicals (√2, √3)."""
    if j >= 12:
        return ("*", (("q", Fraction(-1)), _sin_twelfths(j - 12)))
    if j > 6:
        return _sin_twelfths(12 - j)
    r2, r3 = Atom("root", (2, 1, 2)), Atom("root", (3, 1, 2))
    q = lambda a, b: ("q", Fraction(a, b))  # noqa: E731
    return [ZERO, ("+", (("*", (q(1, 4), r2, r3)), ("*", (q(-1, 4), r2)))), q(1, 2), ("*", (q(1, 2), r2)),
            ("*", (q(1, 2), r3)), ("+", (("*", (q(1, 4), r2, r3)), ("*", (q(1, 4), r2)))), ONE][j]


def _abs(arg: Any) -> Any:
    k = key(arg)
    r = _is_rational_key(k)
    if r is not None:
        return ("q", abs(r))
    n, d = k
    if d == _ONE_KEY:
        lead = min(dict(n), key=_mono_label)
        c = dict(n)[lead]
        if c != 1:
            return ("*", (("q", abs(c)), Atom("fn", "Abs", (key(_from_poly({m: v / c for m, v in dict(n).items()})),))))
    return Atom("fn", "Abs", (k,))


#: Exact values of inverse functions at rationals, as multiples of π.
_INVERSE_VALUES = {("atan", Fraction(0)): Fraction(0), ("atan", Fraction(1)): Fraction(1, 4),
                   ("atan", Fraction(-1)): Fraction(-1, 4), ("asin", Fraction(0)): Fraction(0),
                   ("asin", Fraction(1)): Fraction(1, 2), ("asin", Fraction(-1)): Fraction(-1, 2),
                   ("asin", Fraction(1, 2)): Fraction(1, 6), ("asin", Fraction(-1, 2)): Fraction(-1, 6),
                   ("acos", Fraction(1)): Fraction(0), ("acos", Fraction(0)): Fraction(1, 2),
                   ("acos", Fraction(-1)): Fraction(1), ("acos", Fraction(1, 2)): Fraction(1, 3),
                   ("acos", Fraction(-1, 2)): Fraction(2, 3)}


def function(name: str, args: Sequence[Any]) -> Any:
    """The term ``name(*args)`` after the kernel's exact rules (see the module docstring)."""
    if name in ("sin", "cos") and len(args) == 1:
        return _trig(name, args[0])
    if name == "Abs" and len(args) == 1:
        return _abs(args[0])
    if name in ("atan", "asin", "acos") and len(args) == 1:
        r = _is_rational_key(key(args[0]))
        if r is not None and (name, r) in _INVERSE_VALUES:
            return ("*", (("q", _INVERSE_VALUES[name, r]), _PI))
    if name == "atan2" and len(args) == 2:
        y, x = (_is_rational_key(key(a)) for a in args)
        if y is not None and x is not None and (x, y) != (0, 0):
            if x > 0:
                return function("atan", [("q", y / x)])
            if x == 0:
                return ("*", (("q", Fraction(1 if y > 0 else -1, 2)), _PI))
            return ("+", (function("atan", [("q", y / x)]), ("*", (("q", Fraction(1 if y >= 0 else -1)), _PI))))
    if name in ("sign", "floor", "ceiling") and len(args) == 1:
        r = _is_rational_key(key(args[0]))
        if r is not None:
            return ("q", Fraction((r > 0) - (r < 0)) if name == "sign" else Fraction(
                r.numerator // r.denominator if name == "floor" else -(-r.numerator // r.denominator)))
    if name in ("exp", "log") and len(args) == 1:
        r = _is_rational_key(key(args[0]))
        if (name, r) in (("exp", 0), ("log", 1)):
            return ONE if name == "exp" else ZERO
    return Atom("fn", name, tuple(key(a) for a in args))


# ---- reading sympy trees (no construction, no evaluation) --------------------------------

_FUNCTIONS = {f: f.__name__ for f in (
    sympy.sin, sympy.cos, sympy.tan, sympy.cot, sympy.sec, sympy.csc, sympy.asin, sympy.acos, sympy.atan,
    sympy.acot, sympy.atan2, sympy.sinh, sympy.cosh, sympy.tanh, sympy.exp, sympy.log, sympy.Abs, sympy.sign,
    sympy.re, sympy.im, sympy.conjugate, sympy.arg, sympy.floor, sympy.ceiling, sympy.Min, sympy.Max)}
#: Declared symbol assumptions the kernel understands (the verdict prints them).
UNDERSTOOD = ("real", "positive", "negative", "nonnegative", "nonpositive", "nonzero", "integer", "even", "odd",
              "rational", "finite", "complex", "commutative")
_FUNCTION_FACTS_REFUSED = ("integer", "rational", "zero", "even", "odd", "prime", "composite", "algebraic",
                           "transcendental", "irrational", "polar", "imaginary", "infinite", "noninteger")


def refused_assumption(s: Any) -> str | None:
    """Why the declared assumptions of a symbol or undefined function are refused, or None."""
    if isinstance(s, sympy.Symbol):
        orig = getattr(s, "_assumptions_orig", {})
        for fact, value in sorted(orig.items()):
            if fact not in UNDERSTOOD:
                return f"the symbol {s} declares {fact}={value}, an assumption the kernel does not use"
            if value is not True:
                return f"the symbol {s} declares {fact}={value}: only assumptions set to True are understood"
        return None
    if isinstance(s, AppliedUndef):
        kw = dict(getattr(s.func, "_kwargs", {}) or {})
        for fact in _FUNCTION_FACTS_REFUSED:
            if kw.get(fact) is True:
                return (f"the function {s.func} declares {fact}: a point cannot give f and f′ values that "
                        f"honour it; declare only real, positive, negative or nonzero")
        if kw.get("commutative") is False:
            return f"the function {s.func} is not commutative"
        for fact in ("nonnegative", "nonpositive"):
            if kw.get(fact) and not kw.get("positive" if fact == "nonnegative" else "negative"):
                return (f"the function {s.func} declares {fact}: f(u) = 0 forces f′(u) = 0, which a point "
                        f"cannot honour; declare positive or negative")
        if any(kw.get(f"extended_{x}") for x in ("positive", "negative", "nonzero", "real", "nonnegative",
                                                 "nonpositive")) and not kw.get("finite"):
            return f"the function {s.func} declares an extended_* assumption (it may be infinite)"
    return None


def declared_facts(s: Any) -> frozenset:
    """The understood facts of a symbol or undefined function, closed under their implications."""
    if isinstance(s, sympy.Symbol):
        base = {f for f, v in getattr(s, "_assumptions_orig", {}).items() if v is True}
    else:
        kw = dict(getattr(s.func, "_kwargs", {}) or {})
        base = {f for f in ("real", "positive", "negative", "nonzero") if kw.get(f)}
    out = set(base)
    if out & {"even", "odd"}:
        out.add("integer")
    if "integer" in out:
        out.add("rational")
    if "positive" in out:
        out |= {"nonnegative", "nonzero"}
    if "negative" in out:
        out |= {"nonpositive", "nonzero"}
    if out & {"rational", "positive", "negative", "nonnegative", "nonpositive", "nonzero"}:
        out.add("real")
    return frozenset(out & {"real", "positive", "negative", "nonnegative", "nonpositive", "nonzero", "integer",
                            "even", "odd", "rational"})


def read(e: Any, alias: dict | None = None, forbid: Any = ()) -> Any:
    """A sympy expression as a kernel term, reading its tree only (CertificateError if it cannot);
    ``alias`` maps stand-in symbols to terms, ``forbid`` lists symbols that must not occur."""
    memo: dict = {}
    return _read(e, alias or {forbidden: None for forbidden in forbid}, memo)


def _read(e: Any, alias: dict, memo: dict) -> Any:
    if not isinstance(e, sympy.Basic):
        if isinstance(e, int) and not isinstance(e, bool):
            return ("q", Fraction(e))
        raise CertificateError(f"{e!r} is not a sympy expression")
    if e in memo:
        return memo[e]
    r = _read1(e, alias, memo)
    memo[e] = r
    return r


def _read1(e: Any, alias: dict, memo: dict) -> Any:
    rd = lambda x: _read(x, alias, memo)  # noqa: E731
    if isinstance(e, sympy.Rational):
        return ("q", Fraction(int(e.p), int(e.q)))
    if e is sympy.S.Pi:
        return _PI
    if e is sympy.S.Exp1:
        return _E
    if e is sympy.S.ImaginaryUnit:
        return Atom("I", "I")
    if isinstance(e, (sympy.Float, sympy.core.numbers.Infinity, sympy.core.numbers.NegativeInfinity,
                      sympy.core.numbers.ComplexInfinity, sympy.core.numbers.NaN, sympy.AccumBounds)):
        raise CertificateError(f"{e} is not an exact finite number (a Float, oo, zoo or nan)")
    if isinstance(e, sympy.Symbol):
        if e in alias:
            if alias[e] is None:
                raise CertificateError(f"the stand-in {e} of the atom table occurs outside numerators and cofactors")
            return alias[e]
        why = refused_assumption(e)
        if why:
            raise CertificateError(why)
        return Atom("sym", e)
    if isinstance(e, sympy.Add):
        return ("+", tuple(rd(a) for a in e.args))
    if isinstance(e, sympy.Mul):
        return ("*", tuple(rd(a) for a in e.args))
    if isinstance(e, sympy.Pow):
        b, x = e.args
        if isinstance(x, sympy.Integer):
            return ("^", rd(b), int(x))
        if isinstance(x, sympy.Rational):
            return ("^", _root(rd(b), int(x.q)), int(x.p))
        return Atom("fn", "Pow", (key(rd(b)), key(rd(x))))
    if isinstance(e, AppliedUndef):
        why = refused_assumption(e)
        if why:
            raise CertificateError(why)
        return Atom("undef", e.func, tuple(key(rd(a)) for a in e.args))
    if type(e) in _FUNCTIONS:
        return function(_FUNCTIONS[type(e)], [rd(a) for a in e.args])
    if isinstance(e, sympy.Derivative) and isinstance(e.expr, AppliedUndef):
        f = e.expr
        args = f.args
        if all(isinstance(a, sympy.Symbol) for a in args) and len(set(args)) == len(args) and all(
                v in args for v, _ in e.variable_count):
            why = refused_assumption(f)
            if why:
                raise CertificateError(why)
            counts: dict = {}
            for v, n in e.variable_count:
                counts[args.index(v)] = counts.get(args.index(v), 0) + int(n)
            return Atom("deriv", (f.func, tuple(sorted(counts.items()))), tuple(key(rd(a)) for a in args))
    if isinstance(e, (sympy.MatrixBase, sympy.MatrixExpr)) or not getattr(e, "is_commutative", True):
        raise CertificateError(f"{e} is a matrix or non-commutative expression: prove its components")
    bad = e.atoms(sympy.Float, sympy.core.numbers.Infinity, sympy.core.numbers.NaN,
                  sympy.core.numbers.ComplexInfinity)
    if bad:
        raise CertificateError(f"{e} contains {sorted(map(str, bad))[0]}: not exact and finite")
    for s in e.atoms(sympy.Symbol):
        why = refused_assumption(s)
        if why:
            raise CertificateError(why)
    return Atom("opaque", e)


# --------------------------------------------------------------------------
# rewriting on terms
# --------------------------------------------------------------------------

_TRANSPARENT = {"fn", "undef", "root"}


def _atom_args(a: Atom) -> list:
    return [_from_key(k) for k in a.args]


def _rebuild(a: Atom, args: list) -> Any:
    if a.kind == "fn":
        return function(a.head, args)
    if a.kind == "undef":
        return Atom("undef", a.head, tuple(key(x) for x in args))
    return _root(args[0], a.head[2])


_P = (1 << 61) - 1  # a prime: fingerprints of terms are their values mod P at pseudo-random atom values


def _fingerprint(t: Any, memo: dict) -> int | None:
    """The value of ``t`` mod P with each atom a value derived from its label (None: a division by 0 mod P).
    Different fingerprints mean different fractions (used only to skip comparisons, never to accept one)."""
    if isinstance(t, Atom):
        import hashlib

        return int.from_bytes(hashlib.sha256(t.label.encode()).digest()[:8], "big") % _P
    hit = memo.get(id(t))
    if hit is not None and hit[0] is t:  # the term is kept alive with its value: ids are not reused
        return hit[1]
    r: int | None
    if t[0] == "q":
        r = t[1].numerator * pow(t[1].denominator, -1, _P) % _P
    elif t[0] == "^":
        b = _fingerprint(t[1], memo)
        r = None if b is None or (b == 0 and t[2] < 0) else pow(b, t[2], _P)
    else:
        vals = [_fingerprint(x, memo) for x in t[1]]
        if any(v is None for v in vals):
            r = None
        else:
            r = 0 if t[0] == "+" else 1
            for v in vals:
                r = (r + v) % _P if t[0] == "+" else (r * v) % _P  # type: ignore[operator]
    memo[id(t)] = (t, r)
    return r


def substitute(t: Any, old: Any, new: Any) -> Any:
    """Replace every occurrence of ``old`` (exact equality) in ``t`` outside opaque atoms by ``new``."""
    ko = key(old)
    ko_neg = key(("*", (("q", Fraction(-1)), old)))  # −old → −new (the kernel's parity rules may flip signs)
    new_neg = ("*", (("q", Fraction(-1)), new))
    atom_old = old if isinstance(old, Atom) else None
    found: dict = {}
    _atoms_of(old, found)
    old_atoms = frozenset(found)
    memo: dict = {}
    atoms_memo: dict = {}
    fp_memo: dict = {}
    # prime roots reduce in keys (√2·√2 = 2) but not in fingerprints: no filter then
    filtering = not any(a.kind == "root" for a in old_atoms)
    fo, fo_neg = (_fingerprint(old, fp_memo), _fingerprint(("*", (("q", Fraction(-1)), old)), fp_memo))

    def same(u: Any, k: tuple, f: int | None) -> bool:
        if filtering and f is not None:
            fu = _fingerprint(u, fp_memo)
            if fu is not None and fu != f:
                return False
        return key(u) == k

    def atoms(u: Any) -> frozenset:
        if isinstance(u, Atom):
            return frozenset((u,))
        if u[0] == "q":
            return frozenset()
        if u not in atoms_memo:
            atoms_memo[u] = atoms(u[1]) if u[0] == "^" else frozenset().union(*(atoms(x) for x in u[1]))
        return atoms_memo[u]

    def go(u: Any) -> Any:
        if u in memo:
            return memo[u]
        hit_neg = False
        if atom_old is not None:
            hit = u == atom_old
        else:
            candidate = not isinstance(u, Atom) and u[0] != "q" and atoms(u) == old_atoms
            hit = candidate and same(u, ko, fo)
            hit_neg = candidate and not hit and same(u, ko_neg, fo_neg)
        if hit:
            r = new
        elif hit_neg:
            r = new_neg
        elif isinstance(u, Atom):
            r = _rebuild(u, [go(x) for x in _atom_args(u)]) if u.kind in _TRANSPARENT and u.args else u
        elif u[0] == "q":
            r = u
        elif u[0] == "^":
            r = ("^", go(u[1]), u[2])
        else:
            r = (u[0], tuple(go(x) for x in u[1]))
        memo[u] = r
        return r

    return go(t)


def denominators(t: Any) -> list:
    """Bases of the negative powers in ``t`` (inside transparent atoms too), each to be nonzero."""
    out: list = []
    seen: set = set()

    def go(u: Any) -> None:
        if id(u) in seen:
            return
        seen.add(id(u))
        if isinstance(u, Atom):
            if u.kind in _TRANSPARENT:
                for x in _atom_args(u):
                    go(x)
            if u.kind == "fn" and u.head == "Pow":
                out.append(_from_key(u.args[0]))
            return
        if u[0] == "q":
            return
        if u[0] == "^":
            r = _is_rational_key(key(u[1])) if u[2] < 0 else None
            if u[2] < 0 and r != 0 and r is not None:
                pass  # a nonzero rational
            elif u[2] < 0:  # a root is nonzero exactly where its base is
                b = u[1]
                out.append(_from_key(b.args[0]) if isinstance(b, Atom) and b.kind == "root" and b.args else b)
            go(u[1])
            return
        for x in u[1]:
            go(x)

    go(t)
    return out


# --------------------------------------------------------------------------
# the exact ring: fmpq_mpoly over the atoms
# --------------------------------------------------------------------------


def _atoms_of(t: Any, out: dict) -> None:
    if isinstance(t, Atom):
        out.setdefault(t, None)
    elif t[0] in ("+", "*"):
        for x in t[1]:
            _atoms_of(x, out)
    elif t[0] == "^":
        _atoms_of(t[1], out)


class Ring:
    """Fractions of fmpq_mpoly polynomials over the atoms of some terms (denominators combined as written)."""

    def __init__(self, terms: Iterable[Any]) -> None:
        found: dict = {}
        for t in terms:
            _atoms_of(t, found)
        self.atoms = sorted(found, key=lambda a: a.label)
        n = max(1, len(self.atoms))
        self.ctx = flint.fmpq_mpoly_ctx.get(tuple(f"v{i}" for i in range(n)), "degrevlex")
        gens = self.ctx.gens()
        self.gen = dict(zip(self.atoms, gens, strict=False))
        self.zero, self.one = self.ctx.from_dict({}), self.ctx.from_dict({(0,) * n: 1})

    def fraction(self, t: Any) -> tuple[Any, Any]:
        """(numerator, denominator) of ``t``; nothing is cancelled."""
        n, dens = self._frac(t, {})
        d = self.one
        for poly, k in dens.values():
            d *= poly**k
        return n, d

    def _frac(self, t: Any, memo: dict) -> tuple[Any, dict]:
        if isinstance(t, Atom):
            return self.gen[t], {}
        hit = memo.get(id(t))
        if hit is not None and hit[0] is t:
            return hit[1]
        if t[0] == "q":
            r: tuple = (self.one * flint.fmpq(t[1].numerator, t[1].denominator), {})
        elif t[0] == "+":
            parts = [self._frac(a, memo) for a in t[1]]
            lcm: dict = {}
            for _, dens in parts:
                for k, (poly, m) in dens.items():
                    if m > lcm.get(k, (poly, 0))[1]:
                        lcm[k] = (poly, m)
            n = self.zero
            for num, dens in parts:
                for k, (poly, m) in lcm.items():
                    miss = m - dens.get(k, (poly, 0))[1]
                    if miss:
                        num = num * poly**miss
                n += num
            r = (n, lcm)
        elif t[0] == "*":
            n = self.one
            out: dict = {}
            for a in t[1]:
                num, dens = self._frac(a, memo)
                n *= num
                for k, (poly, m) in dens.items():
                    out[k] = (poly, out.get(k, (poly, 0))[1] + m)
            r = (n, out)
        else:
            num, dens = self._frac(t[1], memo)
            k = t[2]
            if k >= 0:
                r = (num**k, {kk: (p, m * k) for kk, (p, m) in dens.items()})
            else:
                if num.is_zero():
                    raise CertificateError(f"division by {_text(t[1])}, which is identically 0")
                n = self.one
                for p, m in dens.values():
                    n *= p ** (m * -k)
                if num.is_constant():
                    r = (n * (1 / num.leading_coefficient()) ** -k, {})
                else:
                    r = (n, {_pkey(num): (num, -k)})
        memo[id(t)] = (t, r)
        return r

    def polynomial(self, t: Any, what: str) -> Any:
        n, d = self.fraction(t)
        if not d.is_constant():
            raise CertificateError(f"{what} is not a polynomial in its atoms")
        return n * (1 / d.leading_coefficient())


def _pkey(p: Any) -> tuple:
    return tuple(sorted(p.to_dict().items()))


def fraction_of(t: Any) -> tuple[Any, Any, Ring]:
    """The fmpq_mpoly fraction of one term, and its ring."""
    R = Ring([t])
    n, d = R.fraction(t)
    return n, d, R


# --------------------------------------------------------------------------
# signs: exact zero, or an arb ball that excludes 0
# --------------------------------------------------------------------------


def _ev(t: Any) -> Any:
    arb = flint.arb
    if isinstance(t, Atom):
        k = t.kind
        if k == "pi":
            return arb.pi()
        if k == "E":
            return arb.const_e()
        if k == "root":
            q = t.head[2]
            b = arb(t.head[0]) if t.head[1] == 1 else _ev(_from_key(t.args[0]))
            if not b > 0:
                raise _Undecided
            return (b.log() / q).exp()
        if k == "fn":
            xs = [_ev(_from_key(a)) for a in t.args]
            return _ev_fn(t.head, xs, t)
        raise _Undecided
    if t[0] == "q":
        return arb(flint.fmpq(t[1].numerator, t[1].denominator))
    if t[0] == "+":
        s = arb(0)
        for x in t[1]:
            s += _ev(x)
        return s
    if t[0] == "*":
        s = arb(1)
        for x in t[1]:
            s *= _ev(x)
        return s
    b = _ev(t[1])
    if t[2] < 0 and not (b > 0 or b < 0):
        raise _Undecided
    return b ** t[2]


def _ev_fn(name: str, xs: list, t: Atom) -> Any:
    arb = flint.arb
    x = xs[0]
    if name in ("sin", "cos", "exp", "atan", "sinh", "cosh", "tanh"):
        r = getattr(x, name)()
    elif name == "tan":
        c = x.cos()
        if not (c > 0 or c < 0):
            raise _Undecided
        r = x.sin() / c
    elif name == "log":
        if not x > 0:
            raise _Undecided
        r = x.log()
    elif name in ("asin", "acos"):
        if not (x > -1 and x < 1):
            raise _Undecided
        r = getattr(x, name)()
    elif name == "Abs":
        r = abs(x)
    elif name == "atan2":
        y, xx = xs
        if xx > 0:
            r = (y / xx).atan()
        elif y > 0:
            r = arb.pi() / 2 - (xx / y).atan()
        elif y < 0:
            r = -arb.pi() / 2 - (xx / y).atan()
        elif _is_rational_key(t.args[0]) == 0 and xx < 0:
            r = arb.pi()
        else:
            raise _Undecided
    elif name == "sign":
        if x > 0 or x < 0:
            r = arb(1) if x > 0 else arb(-1)
        elif _is_rational_key(t.args[0]) == 0:
            r = arb(0)
        else:
            raise _Undecided
    else:
        raise _Undecided
    if not r.is_finite():
        raise _Undecided
    return r


def sign(t: Any) -> int | None:
    """−1, 0 or 1 for a closed real term; None if undecided (0 only when exactly 0).

    >>> sign(read(sympy.pi - sympy.Rational(22, 7))), sign(read(sympy.sqrt(8) - 2 * sympy.sqrt(2)))
    (-1, 0)
    >>> print(sign(read(sympy.log(4) - 2 * sympy.log(2))))   # 0, but not exactly by the kernel's rules
    None
    """
    try:
        if _is_rational_key(key(t)) == 0:
            return 0
    except CertificateError:
        return None
    saved = flint.ctx.prec
    try:
        for bits in (64, 200, 800):
            flint.ctx.prec = bits
            try:
                v = _ev(t)
            except (_Undecided, ZeroDivisionError, ValueError):
                return None
            if v > 0:
                return 1
            if v < 0:
                return -1
    finally:
        flint.ctx.prec = saved
    return None


def _real_value(t: Any) -> bool:
    saved = flint.ctx.prec
    try:
        flint.ctx.prec = 64
        return bool(_ev(t).is_finite())
    except (_Undecided, ZeroDivisionError, ValueError):
        return False
    finally:
        flint.ctx.prec = saved


# ---- by form (declared assumptions) ---------------------------------------

def _facts(a: Atom) -> frozenset:
    if a.kind == "sym":
        return declared_facts(a.head)
    if a.kind == "undef":
        kw = dict(getattr(a.head, "_kwargs", {}) or {})
        return frozenset(f for f in ("real", "positive", "negative", "nonzero") if kw.get(f)) | (
            {"real"} if kw.get("positive") or kw.get("negative") else set())
    return frozenset()


def is_real(t: Any) -> bool:
    """Real by form: real symbols, rationals, π, e, +, ×, integer powers, sin, cos, exp, atan, atan2 …"""
    if isinstance(t, Atom):
        if t.kind in ("pi", "E"):
            return True
        if t.kind in ("sym", "undef"):
            return "real" in _facts(t)
        if t.kind == "root":
            return t.head[1] == 1 or is_nonneg(_from_key(t.args[0]))
        if t.kind == "fn":
            if t.head == "Abs":
                return True
            return t.head in ("sin", "cos", "exp", "atan", "atan2", "sinh", "cosh", "tanh") and all(
                is_real(_from_key(a)) for a in t.args)
        return False
    if t[0] == "q":
        return True
    if t[0] == "^":
        return is_real(t[1])
    return all(is_real(x) for x in t[1])


def is_nonneg(t: Any) -> bool:
    """≥ 0 by form: nonnegative rationals, π, e, declared symbols, |·|, even powers of reals, roots …"""
    if isinstance(t, Atom):
        if t.kind in ("pi", "E"):
            return True
        if t.kind in ("sym", "undef"):
            return "nonnegative" in _facts(t) or "positive" in _facts(t)
        if t.kind == "root":
            return t.head[1] == 1 or is_nonneg(_from_key(t.args[0]))
        if t.kind == "fn":
            if t.head == "Abs":
                return True
            if t.head in ("exp", "cosh"):
                return is_real(_from_key(t.args[0]))
            if t.head == "atan2":
                return is_nonneg(_from_key(t.args[0])) and is_real(_from_key(t.args[1]))
        return False
    if t[0] == "q":
        return t[1] >= 0
    if t[0] == "^":
        return (t[2] % 2 == 0 and is_real(t[1])) or is_nonneg(t[1])
    return all(is_nonneg(x) for x in t[1])


def is_positive(t: Any) -> bool:
    """> 0 by form: positive rationals, π, e, declared symbols, sums and products of positives, roots and
    powers of positives, even powers of nonzero real symbols, exp and cosh of reals."""
    if isinstance(t, Atom):
        if t.kind in ("pi", "E"):
            return True
        if t.kind in ("sym", "undef"):
            return "positive" in _facts(t)
        if t.kind == "root":
            return t.head[1] == 1 or is_positive(_from_key(t.args[0]))
        if t.kind == "fn" and t.head in ("exp", "cosh"):
            return is_real(_from_key(t.args[0]))
        return False
    if t[0] == "q":
        return t[1] > 0
    if t[0] == "^":
        b = t[1]
        return is_positive(b) or (t[2] % 2 == 0 and isinstance(b, Atom) and b.kind == "sym"
                                  and {"real", "nonzero"} <= _facts(b))
    return all(is_positive(x) for x in t[1])


# --------------------------------------------------------------------------
# the checks
# --------------------------------------------------------------------------


class _Context:
    """A normalized certificate: every field read once into kernel terms."""

    def __init__(self, cert: Any) -> None:
        if not isinstance(cert, Certificate):
            raise CertificateError(f"not a Certificate: {type(cert).__name__}")
        self.alias: dict = {}
        for s, a in tuple(cert.atoms):
            if type(s) is not sympy.Dummy or getattr(s, "_assumptions_orig", {}) or s in self.alias:
                raise CertificateError(f"bad atom table entry {s} = {a}")
            self.alias[s] = read(a)
        self.constraints = [self.pub(g, "a constraint") for g in tuple(cert.constraints)]
        self.ranges = []
        for r in tuple(cert.ranges):
            sym = self.pub(r.symbol, "a range")
            if not (isinstance(sym, Atom) and sym.kind in ("sym", "undef") and "real" in _facts(sym)):
                raise CertificateError(f"a range needs a real symbol or function value, got {r.symbol}")
            lo, hi = self.pub(r.lo, "a range"), self.pub(r.hi, "a range")
            s = sign(("+", (hi, ("*", (("q", Fraction(-1)), lo)))))
            if s is None or s < 0 or (s == 0 and (r.open_lo or r.open_hi)):
                raise CertificateError(f"the range [{r.lo}, {r.hi}] is empty or not decidably nonempty")
            self.ranges.append((sym, lo, hi, bool(r.open_lo), bool(r.open_hi)))

    def pub(self, e: Any, what: str) -> Any:
        """A field that must not contain stand-ins."""
        try:
            return read(e, forbid=self.alias)
        except CertificateError as exc:
            raise CertificateError(f"{what}: {exc}") from None

    def inner(self, e: Any, what: str) -> Any:
        """A numerator or cofactor, where stand-ins are read as their atoms."""
        try:
            return read(e, self.alias)
        except CertificateError as exc:
            raise CertificateError(f"{what}: {exc}") from None

    def relation(self, r: Any) -> Any:
        if type(r) is not Relation:
            raise CertificateError(f"{r!r} is not a Relation")
        if r.kind == "constraint":
            if not (type(r.arg) is int and 0 <= r.arg < len(self.constraints)):
                raise CertificateError(f"no constraint number {r.arg}")
            return self.constraints[r.arg]
        if r.kind == "pythagoras":
            x = self.pub(r.arg, "a relation")
            return ("+", (("^", function("sin", [x]), 2), ("^", function("cos", [x]), 2), ("q", Fraction(-1))))
        if r.kind == "root":
            a = r.arg
            if not (isinstance(a, sympy.Pow) and isinstance(a.args[1], sympy.Rational) and a.args[1].p == 1
                    and a.args[1].q >= 2):
                raise CertificateError(f"{a} is not a root b**(1/q)")
            root, base = self.pub(a, "a relation"), self.pub(a.args[0], "a relation")
            if key(base)[1] != _ONE_KEY:
                raise CertificateError(f"root relation for {a}: its base is not a polynomial")
            return ("+", (("^", root, int(a.args[1].q)), ("*", (("q", Fraction(-1)), base))))
        raise CertificateError(f"unknown relation {r.kind!r}")

    def combination(self, cofactors: Any, what: str) -> list:
        """[(cofactor term, relation term)]."""
        return [(self.inner(c, what), self.relation(r)) for r, c in tuple(cofactors)]


def _check_combination(R: Ring, target: Any, combo: list, what: str) -> list:
    total = R.zero
    polys = []
    for c, r in combo:
        cp, rp = R.polynomial(c, f"{what}: a cofactor"), R.polynomial(r, f"{what}: a relation")
        total += cp * rp
        polys.append((cp, rp))
    if target - total != R.zero:
        raise CertificateError(f"{what}: the cofactors do not combine to it")
    return polys


def _within(ctx: _Context, k: Any, lo: Any, hi: Any, *, open_lo: bool = False, strict: bool = False) -> Any:
    if not (type(k) is int and 0 <= k < len(ctx.ranges)):
        raise CertificateError(f"no range number {k}")
    sym, rlo, rhi, olo, ohi = ctx.ranges[k]
    neg = lambda u: ("*", (("q", Fraction(-1)), u))  # noqa: E731
    ok = True
    if lo is not None:
        s = sign(("+", (rlo, neg(lo))))
        ok &= s is not None and (s > 0 or (s == 0 and (olo or not (open_lo or strict))))
    if hi is not None:
        s = sign(("+", (hi, neg(rhi))))
        ok &= s is not None and (s > 0 or (s == 0 and (ohi or not strict)))
    return sym if ok else None


def _check_rewrite(ctx: _Context, rw: Rewrite, old: Any, new: Any, out: list) -> None:
    rule = str(rw.rule)
    data = tuple(rw.data)
    neg = lambda u: ("*", (("q", Fraction(-1)), u))  # noqa: E731
    if rule == "ideal":
        combo = ctx.combination(data, "an ideal rewrite")
        R = Ring([old, new] + [x for cr in combo for x in cr])
        (n1, d1), (n2, d2) = R.fraction(old), R.fraction(new)
        out.append((R, n1 * d2 - n2 * d1, _check_combination(R, n1 * d2 - n2 * d1, combo, "an ideal rewrite")))
        return
    if rule in ("sin-add", "cos-add"):
        a = ctx.pub(data[0], rule) if len(data) == 1 else None
        name = rule[:3]
        if a is None or not (isinstance(old, Atom) and old.kind == "fn" and old.head == name):
            raise CertificateError(f"{rule}: {rw.old} is not a {name}")
        x = _from_key(old.args[0])
        b = ("+", (x, neg(a)))
        sa, ca, sb, cb = function("sin", [a]), function("cos", [a]), function("sin", [b]), function("cos", [b])
        want = ("+", (("*", (sa, cb)), ("*", (ca, sb)))) if name == "sin" else ("+", (("*", (ca, cb)),
                                                                                     neg(("*", (sa, sb)))))
        if not _same_fraction(want, new):
            raise CertificateError(f"{rule}: {rw.old} → {rw.new} is not the addition law with A = {data[0]}")
        return
    if rule == "abs-nonneg":
        if not (isinstance(old, Atom) and old.kind == "fn" and old.head == "Abs"
                and key(new) == old.args[0] and is_nonneg(new)):
            raise CertificateError(f"abs-nonneg: {rw.old} → {rw.new}, but it is not nonnegative by its form")
        return
    k = data[0] if data else None
    if rule == "abs":
        if type(k) is int and 0 <= k < len(ctx.ranges):
            th = ctx.ranges[k][0]
            if old == function("Abs", [th]):
                if key(new) == key(th) and _within(ctx, k, ZERO, None):
                    return
                if key(new) == key(neg(th)) and _within(ctx, k, None, ZERO):
                    return
        raise CertificateError(f"abs: {rw.old} → {rw.new} is not licensed by range {k}")
    if rule == "abs-sin":
        if type(k) is int and 0 <= k < len(ctx.ranges):
            th = ctx.ranges[k][0]
            s = function("sin", [th])
            if old == function("Abs", [s]) and key(new) == key(s) and _within(ctx, k, ZERO, _PI):
                return
        raise CertificateError(f"abs-sin: {rw.old} → {rw.new} is not licensed by range {k}")
    if rule == "atan2":
        if type(k) is int and 0 <= k < len(ctx.ranges) and len(data) == 2:
            th = ctx.ranges[k][0]
            kk = ctx.pub(data[1], "atan2")
            if not is_positive(kk):
                raise CertificateError(f"atan2: the factor {data[1]} is not shown positive")
            want = function("atan2", [("*", (kk, function("sin", [th]))), ("*", (kk, function("cos", [th])))])
            if old == want and key(new) == key(th) and _within(ctx, k, neg(_PI), _PI, open_lo=True):
                return
        raise CertificateError(f"atan2: {rw.old} → {rw.new} is not licensed by range {k}")
    raise CertificateError(f"unknown rule {rule!r}")


def _same_fraction(a: Any, b: Any) -> bool:
    """a = b as fractions over the atoms (fmpq_mpoly), or else with roots of primes reduced (canonical keys)."""
    R = Ring([a, b])
    (n1, d1), (n2, d2) = R.fraction(a), R.fraction(b)
    if n1 * d2 - n2 * d1 == R.zero:
        return True
    return _is_rational_key(key(("+", (a, ("*", (("q", Fraction(-1)), b)))))) == 0


def _check_dismissal(ctx: _Context, c: Condition, d: Any, printed: list, out: list) -> None:
    why = tuple(c.dismissal or ())
    if why == ("positive",):
        if not is_positive(d):
            raise CertificateError(f"{c.expr} is not positive by its form and declared assumptions")
        return
    if why and why[0] == "equals" and len(why) == 5:
        _, value, n_s, m_s, cof = why
        v = ctx.pub(value, "a dismissal")
        r = _is_rational_key(key(v))
        if not ((r is not None and r != 0) or is_positive(v)):
            raise CertificateError(f"dismissal of {c.expr}: {value} is neither a nonzero rational nor positive")
        combo = ctx.combination(cof, "a dismissal")
        N, M = ctx.inner(n_s, "a dismissal"), ctx.inner(m_s, "a dismissal")
        R = Ring([d, N, M, v] + [x for cr in combo for x in cr])
        fn, fd = R.fraction(d)
        Np, Mp = R.polynomial(N, "N"), R.polynomial(M, "M")
        if not (_proportional(Np, fn) and Np * fd == Mp * fn):
            raise CertificateError(f"dismissal of {c.expr}: {n_s}/{m_s} is not its fraction")
        target = Np - R.polynomial(v, "P") * Mp
        out.append((R, target, _check_combination(R, target, combo, "a dismissal")))
        return
    if why and why[0] == "same-as" and len(why) == 6:
        _, other, lam, n_s, n_o, cof = why
        o = ctx.pub(other, "a dismissal")
        lam_t = ctx.pub(lam, "a dismissal")
        lr = _is_rational_key(key(lam_t))
        if not any(key(o) == key(p) for p in printed) or lr is None or lr == 0:
            raise CertificateError(f"dismissal of {c.expr}: {other} is not a printed condition, or λ = {lam}")
        combo = ctx.combination(cof, "a dismissal")
        N, No = ctx.inner(n_s, "a dismissal"), ctx.inner(n_o, "a dismissal")
        R = Ring([d, o, N, No] + [x for cr in combo for x in cr])
        Np, Nop = R.polynomial(N, "N"), R.polynomial(No, "Nₑ")
        if not (_proportional(Np, R.fraction(d)[0]) and _proportional(Nop, R.fraction(o)[0])):
            raise CertificateError(f"dismissal of {c.expr}: the stated numerators are not those of it and {other}")
        target = Np - Nop * flint.fmpq(lr.numerator, lr.denominator)
        out.append((R, target, _check_combination(R, target, combo, "a dismissal")))
        return
    if why and why[0] == "range" and len(why) == 2:
        k = why[1]
        inner = _from_key(d.args[0]) if isinstance(d, Atom) and d.kind == "fn" and d.head == "Abs" else d
        if type(k) is int and 0 <= k < len(ctx.ranges):
            th = ctx.ranges[k][0]
            if key(inner) == key(th) and (_within(ctx, k, ZERO, None, strict=True)
                                          or _within(ctx, k, None, ZERO, strict=True)):
                return
            s = function("sin", [th])
            neg_pi = ("*", (("q", Fraction(-1)), _PI))
            if key(inner) == key(s) and (_within(ctx, k, ZERO, _PI, strict=True)
                                         or _within(ctx, k, neg_pi, ZERO, strict=True)):
                return
        raise CertificateError(f"dismissal of {c.expr}: range {k} does not keep it away from 0")
    raise CertificateError(f"unknown dismissal {why!r}")


def _closed(t: Any) -> bool:
    """No symbols, function values or opaque nodes: a number."""
    found: dict = {}
    _atoms_of(t, found)
    return not any(a.kind in ("sym", "undef", "deriv", "opaque")
                   or (a.kind in ("fn", "root") and not all(_closed(_from_key(k)) for k in a.args)) for a in found)


def _nonzero_key(d: Any) -> tuple:
    """The key of the plainest term that is nonzero exactly where ``d`` is (|A|, c·Aⁿ, ⁿ√A ≠ 0 ⇔ A ≠ 0)."""
    for _ in range(100):
        if isinstance(d, Atom) and ((d.kind == "fn" and d.head == "Abs") or (d.kind == "root" and d.args)):
            d = _from_key(d.args[0])
            continue
        if isinstance(d, Atom):
            return key(d)
        n, den = key(d)
        terms = dict(n)
        if den == _ONE_KEY and len(terms) == 1:
            (m, c), = terms.items()
            if len(m) == 1 and c != 0:
                (a, _e), = m
                d = a
                continue
        return (n, den)
    raise CertificateError("a condition nested too deeply")


_FACTORS: dict = {}


def _factor_keys(d: Any) -> frozenset:
    """The irreducible factors (over ℚ, FLINT) of the numerator of the plainest form of ``d``, as keys
    independent of any ring: ``d ≠ 0`` exactly where every one of them is ≠ 0 (and its own denominators, which
    are conditions of their own, are)."""
    if d in _FACTORS:
        return _FACTORS[d]
    if len(_FACTORS) > 50000:
        _FACTORS.clear()
    plain = _from_key(_nonzero_key(d))
    R = Ring([plain])
    n = R.fraction(plain)[0]
    out = set()
    if not n.is_constant():
        for f, _ in n.factor()[1]:
            terms = {frozenset((R.atoms[i], e) for i, e in enumerate(m) if e): Fraction(int(c.p), int(c.q))
                     for m, c in f.to_dict().items()}
            lead = terms[min(terms, key=_mono_label)]
            out.add(frozenset((m, c / lead) for m, c in terms.items()))
    _FACTORS[d] = frozenset(out)
    return _FACTORS[d]


def _proportional(p: Any, q: Any) -> bool:
    if p.is_zero() or q.is_zero():
        return p.is_zero() and q.is_zero()
    return p * q.leading_coefficient() == q * p.leading_coefficient()


def check(cert: Certificate) -> bool:
    """Accept ``cert`` (return True) or raise :class:`CertificateError` naming the failed step."""
    _check(cert)
    return True


def identities(cert: Certificate) -> list:
    """Check ``cert`` and return its ring identities: ``(what, ring, target, [(cofactor, relation)])``,
    fmpq_mpoly polynomials with ``target = Σ cofactor·relation`` (for an independent checker)."""
    return _check(cert)


def _check(cert: Certificate) -> list:
    ctx = _Context(cert)
    found: list = []
    needed: list = []
    for j, comp in enumerate(tuple(cert.components)):
        if type(comp) is not ComponentCertificate:
            raise CertificateError(f"not a ComponentCertificate: {comp!r}")
        claim = ctx.pub(comp.claim, "the claim")
        cur = claim
        needed += denominators(cur)
        # a denominator of the rewritten form that is the image of an earlier one has its value there
        # (every rule replaces a term by one of equal value under the assumptions): it needs no new condition
        tracked = list(denominators(cur))
        for k, rw in enumerate(tuple(comp.rewrites)):
            if type(rw) is not Rewrite:
                raise CertificateError(f"not a Rewrite: {rw!r}")
            old, new = ctx.pub(rw.old, "a rewrite"), ctx.pub(rw.new, "a rewrite")
            nxt = substitute(cur, old, new)
            if nxt == cur:
                continue  # it does not occur outside opaque nodes (or old = new exactly): nothing changes
            start = len(found)
            try:
                _check_rewrite(ctx, rw, old, new, found)
            except CertificateError as exc:
                raise CertificateError(f"component {j}, rewrite {k} [{rw.rule}]: {exc}") from None
            for i in range(start, len(found)):
                found[i] = (f"component {j}: rewrite {k}", *found[i])
            tracked = [substitute(d, old, new) for d in tracked]
            covered = set().union(*(_factor_keys(d) for d in tracked))
            fresh = [d for d in denominators(nxt) if not _factor_keys(d) <= covered]
            needed += fresh
            tracked += fresh
            cur = nxt
        result = ctx.pub(comp.result, "a result")
        covered = set().union(*(_factor_keys(d) for d in tracked))
        needed += [d for d in denominators(result) if not _factor_keys(d) <= covered]
        if not _same_fraction(cur, result):
            raise CertificateError(f"the rewrites do not give the stated result {comp.result}")
        combo = ctx.combination(comp.cofactors, f"component {j}")
        stated = ctx.inner(comp.numerator, "a numerator")
        R = Ring([result, stated] + [x for cr in combo for x in cr])
        num, sp = R.fraction(result)[0], R.polynomial(stated, f"the numerator of component {j}")
        if not _proportional(num, sp):
            raise CertificateError(f"component {j}: the stated numerator is not the numerator of its result")
        found.append((f"component {j}: numerator", R, sp, _check_combination(R, sp, combo, f"component {j}")))
    for d in needed:
        if fraction_of(d)[0].is_zero():
            raise CertificateError(f"division by {_text(d)}, which is identically 0")
    conds = []
    for c in tuple(cert.conditions):
        if type(c) is not Condition:
            raise CertificateError(f"not a Condition: {c!r}")
        conds.append((c, ctx.pub(c.expr, "a condition")))
    needed = [d for d in needed if not (_closed(d) and sign(d) in (1, -1))]  # nonzero constants
    known = set().union(*(_factor_keys(d) for _, d in conds))
    missing = [d for d in needed if not _factor_keys(d) <= known]
    if missing:
        raise CertificateError(f"denominator(s) not among the conditions: {[_text(d) for d in missing[:3]]}")
    printed = [d for c, d in conds if c.dismissal is None]
    for i_c, (c, d) in enumerate(conds):
        if c.dismissal is not None:
            start = len(found)
            _check_dismissal(ctx, c, d, printed, found)
            for i in range(start, len(found)):
                found[i] = (f"dismissal {i_c}", *found[i])
    _point(ctx, tuple(cert.point), printed)
    return found


# --------------------------------------------------------------------------
# the point
# --------------------------------------------------------------------------


def _instantiate(t: Any, env: dict, fenv: dict) -> Any:
    if isinstance(t, Atom):
        if t.kind == "sym":
            if t not in env:
                raise CertificateError(f"the point gives no value to {t.label}")
            return env[t]
        if t.kind in ("undef", "deriv"):
            a = Atom(t.kind, t.head, tuple(key(_instantiate(_from_key(x), env, fenv)) for x in t.args))
            if a not in fenv:
                raise CertificateError(f"the point gives no value to {t.label}")
            return fenv[a]
        if t.kind in ("fn", "root") and t.args:
            return _rebuild(t, [_instantiate(_from_key(x), env, fenv) for x in t.args])
        if t.kind == "opaque":
            raise CertificateError(f"the point cannot evaluate {t.label}")
        return t
    if t[0] == "q":
        return t
    if t[0] == "^":
        return ("^", _instantiate(t[1], env, fenv), t[2])
    return (t[0], tuple(_instantiate(x, env, fenv) for x in t[1]))


def _holds(fact: str, v: Any) -> bool:
    s = sign(v)
    r = _is_rational_key(key(v))
    return {"real": _real_value(v), "positive": s == 1, "negative": s == -1, "nonnegative": s in (0, 1),
            "nonpositive": s in (0, -1), "nonzero": s in (1, -1), "rational": r is not None,
            "integer": r is not None and r.denominator == 1,
            "even": r is not None and r.denominator == 1 and r.numerator % 2 == 0,
            "odd": r is not None and r.denominator == 1 and r.numerator % 2 == 1}[fact]


def _environment(ctx: _Context, point: tuple) -> tuple[dict, dict]:
    env: dict = {}
    fenv: dict = {}
    heads: dict = {}
    entries = []
    for a, v in point:
        at, vt = ctx.pub(a, "the point"), ctx.pub(v, "the point")
        if not (isinstance(at, Atom) and at.kind in ("sym", "undef", "deriv")):
            raise CertificateError("the point may give values only to symbols and undefined functions f(…), f′(…)")
        _atoms: dict = {}
        _atoms_of(vt, _atoms)
        if any(x.kind in ("sym", "undef", "deriv", "opaque") for x in _atoms) or not _real_value(vt):
            raise CertificateError(f"the point's value {v} of {a} is not an exact real number")
        for fact in _facts(at):
            if not _holds(fact, vt):
                raise CertificateError(f"the point's value {v} of {a} is not {fact}")
        if at.kind == "sym":
            if at in env:
                raise CertificateError(f"the point gives {a} two values")
            env[at] = vt
        else:
            entries.append((at, vt, a))
    for at, vt, a in entries:
        args = [_instantiate(_from_key(x), env, fenv) for x in at.args]
        inst = Atom(at.kind, at.head, tuple(key(x) for x in args))
        if inst in fenv:
            if key(fenv[inst]) != key(vt):
                raise CertificateError(f"the point gives {a} two values at the same argument")
            continue
        for other_args, other in heads.get((at.kind, at.head), []):
            if not any(sign(("+", (x, ("*", (("q", Fraction(-1)), y))))) in (1, -1)
                       for x, y in zip(args, other_args, strict=True)):
                raise CertificateError(f"the point gives {a} and {other} values at arguments that are not "
                                       f"decidably different")
        heads.setdefault((at.kind, at.head), []).append((args, a))
        fenv[inst] = vt
    return env, fenv


def _point(ctx: _Context, point: tuple, printed: Sequence[Any]) -> None:
    env, fenv = _environment(ctx, point)
    for i, g in enumerate(ctx.constraints):
        if _is_rational_key(key(_instantiate(g, env, fenv))) != 0:
            raise CertificateError(f"the point does not satisfy constraint {i} exactly")
    neg = lambda u: ("*", (("q", Fraction(-1)), u))  # noqa: E731
    for sym, lo, hi, olo, ohi in ctx.ranges:
        v = _instantiate(sym, env, fenv)
        s1, s2 = sign(("+", (v, neg(lo)))), sign(("+", (hi, neg(v))))
        if s1 is None or s2 is None or s1 < 0 or s2 < 0 or (olo and s1 == 0) or (ohi and s2 == 0):
            raise CertificateError(f"the point does not satisfy the range of {sym.label}")
    for d in printed:
        if sign(_instantiate(d, env, fenv)) in (0, None):
            raise CertificateError(f"the point does not show {_text(d)} ≠ 0")


def check_point(cert: Certificate) -> bool:
    """Only the point of ``cert``: every constraint, range, declared assumption and printed condition holds."""
    ctx = _Context(cert)
    printed = [ctx.pub(c.expr, "a condition") for c in tuple(cert.conditions) if c.dismissal is None]
    _point(ctx, tuple(cert.point), printed)
    return True


def check_counterexample(cert: Certificate, lhs: Any, rhs: Any) -> tuple[Any, Any]:
    """A refutation: the point of ``cert`` satisfies the assumptions and ``lhs − rhs`` is decidably nonzero
    there (an arb ball that excludes 0).  Returns the two values (terms); CertificateError otherwise."""
    ctx = _Context(cert)
    env, fenv = _environment(ctx, tuple(cert.point))
    _point(ctx, tuple(cert.point), [])
    a, b = _instantiate(ctx.pub(lhs, "the left side"), env, fenv), _instantiate(ctx.pub(rhs, "the right side"),
                                                                              env, fenv)
    s = sign(("+", (a, ("*", (("q", Fraction(-1)), b)))))
    if s not in (1, -1):
        raise CertificateError("the two sides are not decidably different at the point")
    return a, b


def compare(a: Any, b: Any) -> int | None:
    """The sign of ``a − b`` for two closed sympy numbers, on the kernel's terms (None: undecided)."""
    return sign(("+", (read(a), ("*", (("q", Fraction(-1)), read(b))))))


def is_polynomial(e: Any) -> bool:
    """``e`` has no denominator other than a rational (read as the kernel reads it)."""
    return key(read(e))[1] == _ONE_KEY


def value_text(t: Any, digits: int = 12) -> str:
    """A closed term's value: exact if rational, else ``≈`` its first ``digits`` significant digits (arb)."""
    r = _is_rational_key(key(t))
    if r is not None:
        return str(r)
    saved = flint.ctx.prec
    try:
        flint.ctx.prec = 128
        v = _ev(t)
        return "≈ " + v.str(digits, radius=False)
    except (_Undecided, ZeroDivisionError, ValueError):
        return _text(t)
    finally:
        flint.ctx.prec = saved


# --------------------------------------------------------------------------
# printing (not trusted)
# --------------------------------------------------------------------------


def _text(t: Any) -> str:
    if isinstance(t, Atom):
        return t.label
    if t[0] == "q":
        return str(t[1])
    if t[0] == "^":
        return f"({_text(t[1])})^{t[2]}"
    return "(" + (" + " if t[0] == "+" else "·").join(_text(x) for x in t[1]) + ")"


def explain(cert: Certificate) -> str:
    """The certificate as text, to be read by hand: constraints, atoms, steps, conditions, point."""
    s = sympy.sstr
    lines = ["Certificate"]
    lines += [f"  constraint g{i} = {s(g)}  (assumed = 0)" for i, g in enumerate(cert.constraints)]
    lines += [f"  range {k}: {r.lo} {'<' if r.open_lo else '≤'} {r.symbol} {'<' if r.open_hi else '≤'} {r.hi}"
              for k, r in enumerate(cert.ranges)]
    lines += [f"  atom {a} = {s(b)}" for a, b in cert.atoms]
    for j, comp in enumerate(cert.components):
        lines.append(f"  component {j}: {s(comp.claim)} = 0")
        for rw in comp.rewrites:
            lines.append(f"    rewrite [{rw.rule}] {s(rw.old)} → {s(rw.new)}")
        lines.append(f"    numerator N = {s(comp.numerator)}")
        lines.append("    N = " + (" + ".join(f"({s(c)})·{r.kind}[{s(r.arg)}]" for r, c in comp.cofactors) or "0"))
    for c in cert.conditions:
        lines.append(f"  condition: {s(c.expr)} ≠ 0" + (f" ({c.dismissal[0]})" if c.dismissal else " (printed)"))
    if cert.point:
        lines.append("  a point where the assumptions hold: " + ", ".join(f"{a} = {s(v)}" for a, v in cert.point))
    return "\n".join(lines)
