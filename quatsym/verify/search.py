"""The untrusted half of the proof engine: finding a certificate for the kernel.

Nothing here is trusted: :mod:`quatsym.verify.kernel` re-checks everything it
produces, on its own terms (it re-reads every expression and redoes every
rewrite; where sympy's evaluation changed a term in a way the kernel's exact
rules do not, the certificate is rejected and the claim stays unproven).  For each component of a claim the search

1. applies the :class:`~quatsym.verify.AngleRange` rewrites it can
   (``|θ| → θ``, ``|sin θ| → sin θ``, ``atan2(k sin θ, k cos θ) → θ``) and
   ``|X| → X`` for X nonnegative by its form;
2. replaces every rational part of a function's arguments (inside ``sqrt``,
   ``atan2``, ``cos`` …, never inside opaque nodes) by its normal form modulo
   a Gröbner basis of the constraints, ``sin²X + cos²X − 1`` and
   ``(√A)² − A`` (an ``ideal`` rewrite whose cofactors come from an *extended*
   Buchberger algorithm, which records how each basis element combines the
   original relations; when the relations are already a Gröbner basis, or for
   membership, division by them is enough);
3. if the numerator of the result is not in the ideal, expands sines and
   cosines of sums and of integer multiples (the addition laws) and tries again;
4. writes the numerator as ``Σ cⱼ rⱼ`` from the quotients of the division.

It also collects the denominators and dismisses those it can (positive by
their form, equal to a nonzero constant or a positive expression modulo the
ideal, a nonzero multiple of a printed one, kept from 0 by an open range),
and looks for one exact real point where the assumptions hold and the
remaining denominators are nonzero (exact values: nice angles ``kπ/12``
inside sines and cosines, small rationals or zeros elsewhere, and one
variable per constraint solved exactly).
"""

from __future__ import annotations

import dataclasses
import random
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import sympy
from sympy.core.function import AppliedUndef
from sympy.polys.monomials import monomial_div, monomial_lcm
from sympy.polys.rings import PolyElement

from .assumptions import AngleRange
from .kernel import CertificateError, Condition, Relation, Rewrite
from .polyview import (
    Algebra,
    apply_rewrite,
    denominators,
    is_declared_positive,
    is_nonnegative_by_form,
    is_transparent,
    mask_opaque,
)

__all__ = ["Search", "Outcome"]


# --------------------------------------------------------------------------
# extended Buchberger: a Gröbner basis that remembers its cofactors
# --------------------------------------------------------------------------


def _extended_groebner(F: list[PolyElement]) -> tuple[list[PolyElement], list[list[PolyElement]]]:
    """Gröbner basis G of the nonzero polynomials F, with ``G[j] = Σᵢ reps[j][i] F[i]``."""
    if not F:
        return [], []
    R = F[0].ring
    n = len(F)
    G, reps = [], []
    for i, f in enumerate(F):
        if f == 0:
            continue
        lc = f.LC
        G.append(f.quo_ground(lc))
        rep = [R.zero] * n
        rep[i] = R.one.quo_ground(lc)
        reps.append(rep)
    pairs = [(i, j) for i in range(len(G)) for j in range(i)]
    while pairs:
        pairs.sort(key=lambda ij: sum(monomial_lcm(G[ij[0]].LM, G[ij[1]].LM)))
        i, j = pairs.pop(0)
        mi, mj = G[i].LM, G[j].LM
        lcm = monomial_lcm(mi, mj)
        if sum(lcm) == sum(mi) + sum(mj):  # coprime leading monomials: the S-polynomial reduces to 0
            continue
        ui = R.term_new(monomial_div(lcm, mi), R.domain.one)
        uj = R.term_new(monomial_div(lcm, mj), R.domain.one)
        s = ui * G[i] - uj * G[j]
        rep = [ui * a - uj * b for a, b in zip(reps[i], reps[j], strict=True)]
        q, r = s.div(G)
        if r == 0:
            continue
        for k, qk in enumerate(q):
            if qk:
                rep = [x - qk * y for x, y in zip(rep, reps[k], strict=True)]
        lc = r.LC
        G.append(r.quo_ground(lc))
        reps.append([x.quo_ground(lc) for x in rep])
        pairs += [(len(G) - 1, k) for k in range(len(G) - 1)]
    return G, reps


def _coprime_leading_monomials(F: list[PolyElement]) -> bool:
    """Pairwise coprime leading monomials: then F is already a Gröbner basis (Buchberger's first criterion)."""
    lms = [f.LM for f in F]
    return all(not any(a and b for a, b in zip(lms[i], lms[j], strict=True))
               for i in range(len(lms)) for j in range(i))


class _Ideal:
    """The ideal of the relations (constraints, Pythagorean, roots), with normal forms and cofactors.

    The Gröbner basis is computed only when a normal form is needed and the
    relations are not already one; division by the relations themselves is
    tried first for membership.
    """

    def __init__(self, relations: list[Relation], relation_exprs: list, constraints: list, stand_in: dict) -> None:
        self.relations = relations
        self.constraints = constraints
        self.stand_in = stand_in
        self.base = Algebra(relation_exprs, stand_in=stand_in)
        self.F = [f for f in (self.base.relation(r, constraints) for r in relations)] if relations else []
        self._basis = None
        if all(f != 0 for f in self.F) and _coprime_leading_monomials(self.F):
            self._basis = _extended_groebner(self.F)  # no S-pairs to reduce: immediate
        self._moved: dict = {}

    @property
    def has_basis(self) -> bool:
        return self._basis is not None

    def basis(self) -> tuple:
        if self._basis is None:
            self._basis = _extended_groebner(self.F)
        return self._basis

    def algebra_for(self, exprs: Iterable[Any]) -> Algebra:
        """An algebra over the relations' atoms first, then the atoms of ``exprs``."""
        return Algebra(list(exprs), first=self.base.atoms, stand_in=self.stand_in)

    def _in(self, A: Algebra, which: str) -> tuple[list, list]:
        """The divisors and their cofactor matrix moved into the ring of A (cached per ring)."""
        key = (id(A.ring), which)
        if key not in self._moved:
            if which == "basis":
                G, reps = self.basis()
            else:
                G = [f for f in self.F if f != 0]
                idx = [i for i, f in enumerate(self.F) if f != 0]
                reps = [[self.base.ring.one if i == j else None for i in range(len(self.F))] for j in idx]
            self._moved[key] = ([g.set_ring(A.ring) for g in G],
                                [[x.set_ring(A.ring) if x else None for x in rep] for rep in reps], A.ring)
        return self._moved[key][:2]

    def _divide(self, A: Algebra, p: PolyElement, which: str) -> tuple[PolyElement, tuple]:
        G, reps = self._in(A, which)
        q, r = p.div(G)
        cof = [A.ring.zero] * len(self.relations)
        for k, qk in enumerate(q):
            if qk:
                for i, x in enumerate(reps[k]):
                    if x is not None:
                        cof[i] += qk * x
        return r, tuple((rel, A.to_expr(c)) for rel, c in zip(self.relations, cof, strict=True) if c)

    def reduce(self, A: Algebra, p: PolyElement, *, canonical: bool = True) -> tuple[PolyElement, tuple]:
        """(remainder, cofactors) of the polynomial p of algebra A, with ``p − r = Σ c·rel``.

        ``canonical``: the normal form modulo a Gröbner basis (computed if
        needed).  Otherwise division by the relations is tried first, and the
        basis used only if that leaves a remainder and the basis is available.
        """
        if not self.F:
            return p, ()
        if not canonical and not self.has_basis:
            r, cof = self._divide(A, p, "relations")
            if r == 0:
                return r, cof
        return self._divide(A, p, "basis")


# --------------------------------------------------------------------------
# the search
# --------------------------------------------------------------------------


def _function_nodes(e: Any) -> list:
    """The function nodes of ``e`` (roots, sin, atan2 …) outside opaque nodes, innermost first."""
    masked, back = mask_opaque(e)
    out = []
    for node in sympy.postorder_traversal(masked):
        if node.is_Pow and node.exp.is_Rational and not node.exp.is_Integer:
            out.append(node.xreplace(back))
        elif isinstance(node, sympy.Function) and not isinstance(node, AppliedUndef):
            out.append(node.xreplace(back))
    return out


def _is_generator(e: Any) -> bool:
    """A node the polynomial view treats as one variable."""
    return (e.is_Symbol or e.is_number or isinstance(e, sympy.Function) or not is_transparent(e)
            or (e.is_Pow and e.exp.is_Rational and not e.exp.is_Integer and e.exp > 0))


def _is_polynomial(e: Any) -> bool:
    if e.is_Rational or _is_generator(e):
        return True
    if e.is_Add or e.is_Mul:
        return all(_is_polynomial(a) for a in e.args)
    if e.is_Pow and e.exp.is_Integer and e.exp > 0:
        return _is_polynomial(e.base)
    return False


def _is_rational(e: Any) -> bool:
    if e.is_Rational or _is_generator(e):
        return True
    if e.is_Add or e.is_Mul:
        return all(_is_rational(a) for a in e.args)
    if e.is_Pow and e.exp.is_Integer:
        return _is_rational(e.base)
    return e.is_Pow and e.exp.is_Rational and _is_rational(e.base)


def _rational_parts(e: Any) -> list:
    """The maximal subexpressions of ``e`` built by +, ×, powers from variables (not single variables)."""
    if e.is_Atom or _is_generator(e) or not is_transparent(e):
        return []
    if _is_rational(e):
        return [e]
    out = []
    for a in (e.base,) if e.is_Pow else e.args:
        out += _rational_parts(a)
    return out


def _proportional_to(p: PolyElement, q: PolyElement) -> bool:
    return p != 0 and q != 0 and p * q.LC == q * p.LC


@dataclass
class Outcome:
    """What the search found for one component."""

    claim: sympy.Expr
    rewrites: list
    result: sympy.Expr
    numerator: sympy.Expr | None = None
    cofactors: tuple = ()
    residual: sympy.Expr | None = None
    trees: list = dataclasses.field(default_factory=list)

    @property
    def proven(self) -> bool:
        return self.numerator is not None


class Search:
    """Search for certificates under fixed constraints and angle ranges."""

    def __init__(self, constraints: Iterable[sympy.Expr], ranges: Iterable[AngleRange]) -> None:
        self.constraints = [sympy.expand(g) for g in constraints]
        self.ranges = list(ranges)
        self.stand_in: dict = {}
        self._ideals: dict = {}

    # ---- the ideal for a set of trigonometric arguments -----------------

    def ideal(self, exprs: Iterable[Any]) -> _Ideal:
        """The ideal of the constraints, sin²X + cos²X − 1 and (b^(1/q))^q − b for the atoms of ``exprs``."""
        args, roots = set(), set()
        for e in list(exprs) + self.constraints:
            e = sympy.sympify(e)
            args |= {f.args[0] for f in e.atoms(sympy.sin)} & {f.args[0] for f in e.atoms(sympy.cos)}
            for a in e.atoms(sympy.Pow):
                if a.exp.is_Rational and not a.exp.is_Integer and _is_polynomial(a.base):
                    roots.add(sympy.Pow(a.base, sympy.Rational(1, a.exp.q)))
        key = (frozenset(args), frozenset(roots))
        if key not in self._ideals:
            rels = [Relation("constraint", i) for i in range(len(self.constraints))]
            rels += [Relation("pythagoras", x) for x in sorted(args, key=sympy.default_sort_key)]
            rels += [Relation("root", r) for r in sorted(roots, key=sympy.default_sort_key)]
            rel_exprs = list(self.constraints)
            for x in sorted(args, key=sympy.default_sort_key):
                rel_exprs += [sympy.sin(x), sympy.cos(x)]
            for r in sorted(roots, key=sympy.default_sort_key):
                rel_exprs += [r, r.base]
            self._ideals[key] = _Ideal(rels, rel_exprs, self.constraints, self.stand_in)
        return self._ideals[key]

    # ---- rewriting ------------------------------------------------------

    def _apply(self, out: Outcome, rw: Rewrite) -> bool:
        new = apply_rewrite(out.result, rw.old, rw.new)
        if new != out.result:
            out.rewrites.append(rw)
            out.result = new
            out.trees.append(new)
            return True
        return False

    def _range_rewrites(self, out: Outcome) -> None:
        for _ in range(6):
            changed = False
            for node in sorted(out.result.atoms(sympy.Abs), key=sympy.default_sort_key):
                if is_nonnegative_by_form(node.args[0]):
                    changed |= self._apply(out, Rewrite("abs-nonneg", node, node.args[0]))
            for k, rng in enumerate(self.ranges):
                th = rng.symbol
                e = out.result
                for node in list(e.atoms(sympy.Abs)):
                    if node.args[0] == th:
                        lo_ok = rng.lo.is_nonnegative is True or (sympy.sympify(rng.lo) >= 0) is sympy.true
                        hi_ok = (sympy.sympify(rng.hi) <= 0) is sympy.true
                        if lo_ok:
                            changed |= self._apply(out, Rewrite("abs", node, th, (k,)))
                        elif hi_ok:
                            changed |= self._apply(out, Rewrite("abs", node, -th, (k,)))
                    elif node.args[0] == sympy.sin(th):
                        if (rng.lo >= 0) is sympy.true and (rng.hi <= sympy.pi) is sympy.true:
                            changed |= self._apply(out, Rewrite("abs-sin", node, sympy.sin(th), (k,)))
                for node in list(out.result.atoms(sympy.atan2)):
                    y, x = node.args
                    if not y.has(sympy.sin(th)):
                        continue
                    kk = sympy.cancel(y / sympy.sin(th))
                    if kk.has(th) or not is_declared_positive(kk):
                        continue
                    if sympy.expand(x - kk * sympy.cos(th)) != 0:
                        continue
                    changed |= self._apply(out, Rewrite("atan2", node, th, (k, kk)))
            if not changed:
                return

    def _normalize_arguments(self, out: Outcome) -> bool:
        """Ideal rewrites of the polynomial parts of the arguments of functions, innermost first."""
        changed_any = False
        for _ in range(8):
            ideal = self.ideal([out.result])
            candidates = []
            for node in _function_nodes(out.result):
                for a in (node.base,) if node.is_Pow else node.args:
                    for part in _rational_parts(a):
                        if part not in candidates:
                            candidates.append(part)
            changed = False
            A = ideal.algebra_for(candidates)
            for a in candidates:
                if not out.result.has(a):
                    continue
                f = A.fraction(a)
                num, den = (f.numer, f.denom) if f.denom.is_ground else f.numer.cancel(f.denom)
                rn, _ = ideal.reduce(A, num)
                rd, _ = ideal.reduce(A, den)
                if rd == 0:
                    continue
                new = A.to_atoms(rn) / A.to_atoms(rd)
                if new != a:
                    # sympy may simplify `new` as it is built (√A² → A): take the cofactors of old − new
                    B = ideal.algebra_for([a, new])
                    rest, cofactors = ideal.reduce(B, B.difference_numerator(a, new))
                    if rest == 0:
                        changed |= self._apply(out, Rewrite("ideal", a, new, cofactors))
            changed_any |= changed
            if not changed:
                break
        return changed_any

    def _expand_trig(self, out: Outcome) -> bool:
        changed_any = False
        for _ in range(40):
            changed = False
            for node in sorted(out.result.atoms(sympy.sin, sympy.cos), key=sympy.default_sort_key):
                x = node.args[0]
                a = None
                if x.is_Add:
                    a = x.args[0]
                else:
                    c, rest = x.as_coeff_Mul()
                    if c.is_Integer and abs(c) >= 2:
                        a = rest if c > 0 else -rest
                if a is None:
                    continue
                b = x - a
                if node.func is sympy.sin:
                    new = sympy.sin(a) * sympy.cos(b) + sympy.cos(a) * sympy.sin(b)
                    rule = "sin-add"
                else:
                    new = sympy.cos(a) * sympy.cos(b) - sympy.sin(a) * sympy.sin(b)
                    rule = "cos-add"
                if self._apply(out, Rewrite(rule, node, new, (a,))):
                    changed = True
                    break
            changed_any |= changed
            if not changed:
                break
        return changed_any

    def _numerator(self, out: Outcome) -> bool:
        ideal = self.ideal([out.result])
        A = ideal.algebra_for([out.result])
        f = A.fraction(out.result)
        r, cofactors = ideal.reduce(A, f.numer, canonical=False)
        if r == 0:
            out.numerator = A.to_expr(f.numer)
            out.cofactors = cofactors
            out.residual = sympy.S.Zero
            return True
        out.residual = A.to_atoms(r) / A.to_atoms(f.denom) if f.denom != 1 else A.to_atoms(r)
        return False

    def component(self, e: sympy.Expr) -> Outcome:
        """Search a certificate of ``e = 0``."""
        out = Outcome(claim=e, rewrites=[], result=_sorted_partials(e), trees=[e])
        self._range_rewrites(out)
        for _ in range(4):
            changed = self._normalize_arguments(out)
            self._range_rewrites(out)
            if not changed:
                break
        if self._numerator(out):
            return out
        if self._expand_trig(out):
            self._normalize_arguments(out)
            self._range_rewrites(out)
            self._numerator(out)
        return out

    def atom_table(self) -> tuple:
        """(stand-in, atom) for every atom that is not a symbol, as the certificate records them."""
        pairs = [(s, a) for a, s in self.stand_in.items() if s is not a]
        return tuple(sorted(pairs, key=lambda sa: sympy.default_sort_key(sa[0])))

    # ---- conditions -----------------------------------------------------

    def conditions(self, outcomes: Iterable[Outcome]) -> list[Condition]:
        """Every denominator of every tree (in order of appearance); dismissed where the search can.

        Dismissed: positive by declared assumptions; a nonzero constant modulo
        the ideal; or a nonzero multiple, modulo the ideal, of a condition
        printed before it (then only that one is printed).
        """
        found: set = set()
        for out in outcomes:
            for tree in out.trees:
                found |= denominators(tree)
        # simplest first, so that a printed condition is the plainest of its equivalents
        dens = sorted(found, key=lambda d: (len(denominators(d)), sympy.count_ops(d), sympy.default_sort_key(d)))
        result: list[Condition] = []
        printed: list = []
        for d in dens:
            if is_declared_positive(d):
                result.append(Condition(d, ("positive",)))
                continue
            k = self._range_keeping_from_zero(d)
            if k is not None:
                result.append(Condition(d, ("range", k)))
                continue
            ideal = self.ideal([d] + printed)
            A = ideal.algebra_for([d] + printed)
            f = A.fraction(d)
            rn, _ = ideal.reduce(A, f.numer, canonical=ideal.has_basis)
            rm, _ = ideal.reduce(A, f.denom, canonical=ideal.has_basis)
            why: tuple | None = None
            if rn != 0 and _proportional_to(rn, rm):
                lam = rn.LC / rm.LC
                _, cof = ideal.reduce(A, f.numer - f.denom.mul_ground(lam))
                why = ("equals", sympy.Rational(lam.numerator, lam.denominator), A.to_expr(f.numer),
                       A.to_expr(f.denom), cof)
            elif rn != 0 and rm.is_ground:
                value = A.to_atoms(rn.quo_ground(rm.LC))
                if is_declared_positive(value):
                    _, cof = ideal.reduce(A, f.numer - A.polynomial(value) * f.denom)
                    why = ("equals", value, A.to_expr(f.numer), A.to_expr(f.denom), cof)
            for e in printed if why is None and rn != 0 else ():
                ne = A.fraction(e).numer
                re_, _ = ideal.reduce(A, ne)
                if _proportional_to(rn, re_):
                    lam = rn.LC / re_.LC
                    _, cof = ideal.reduce(A, f.numer - ne.mul_ground(lam))
                    why = ("same-as", e, sympy.Rational(lam.numerator, lam.denominator), A.to_expr(f.numer),
                           A.to_expr(ne), cof)
                    break
            if why is None:
                printed.append(d)
            result.append(Condition(d, why))
        return result

    def _range_keeping_from_zero(self, d: sympy.Expr) -> int | None:
        """The index of an AngleRange that keeps d (θ, |θ|, sin θ, |sin θ|) away from 0, if any."""
        from .polyview import strictly_within as _strictly_within

        inner = d.args[0] if isinstance(d, sympy.Abs) else d
        for k, rng in enumerate(self.ranges):
            th = rng.symbol
            if inner == th and (_strictly_within(rng, 0, sympy.oo) or _strictly_within(rng, -sympy.oo, 0)):
                return k
            if inner == sympy.sin(th) and (_strictly_within(rng, 0, sympy.pi)
                                           or _strictly_within(rng, -sympy.pi, 0)):
                return k
        return None

    def vanishes(self, d: sympy.Expr) -> bool:
        """True if ``d`` reduces to 0 modulo the ideal (a denominator that is 0 wherever the assumptions hold)."""
        ideal = self.ideal([d])
        A = ideal.algebra_for([d])
        try:
            f = A.fraction(d)
        except CertificateError:
            return False
        r, _ = ideal.reduce(A, f.numer)
        return r == 0

    # ---- a point where the assumptions hold --------------------------------

    def point(self, conditions: Sequence[Condition] = (), extra: Iterable[Any] = (),
              attempts: int = 48, skip: int = 0) -> tuple | None:
        """Exact values for the variables of the assumptions (and ``conditions``) satisfying them, or None."""
        from .kernel import Certificate, CertificateError, check_point

        exprs = list(self.constraints) + [r.symbol for r in self.ranges] + [c.expr for c in conditions]
        exprs += list(extra)
        variables = _variables(exprs)
        trig = _trig_variables(exprs)
        ranged = {r.symbol: r for r in self.ranges}
        for seed in range(skip, skip + attempts):
            rng = random.Random(seed)
            sparsity = (0.0, 0.4, 0.7)[seed % 3]  # zeros satisfy many constraints at once
            assign = _attempt(self.constraints, variables, trig, ranged, rng, sparsity)
            if assign is None:
                continue
            cert = Certificate(tuple(self.constraints), tuple(self.ranges), (), tuple(conditions),
                               tuple(sorted(assign.items(), key=lambda kv: sympy.default_sort_key(kv[0]))))
            try:
                check_point(cert)
            except CertificateError:
                continue
            return cert.point
        return None


def _sorted_partials(e: Any) -> Any:
    """``e`` with the variables of each derivative of an undefined function in the order of its arguments
    (the kernel reads mixed partials that way: it assumes they commute, and the verdict says so)."""
    swap = {}
    for d in e.atoms(sympy.Derivative):
        f = d.expr
        if isinstance(f, AppliedUndef) and all(v in f.args for v, _ in d.variable_count):
            order = sorted(d.variable_count, key=lambda vc: f.args.index(vc[0]))
            if list(order) != list(d.variable_count):
                swap[d] = sympy.Derivative(f, *order)
    return e.xreplace(swap) if swap else e


# --------------------------------------------------------------------------
# points
# --------------------------------------------------------------------------

_NICE_ANGLES = [sympy.pi * sympy.Rational(k, 12) for k in (4, 3, 2, 8, 9, 10, 5, 7, 1, 11)]
_NICE_ANGLES += [-a for a in _NICE_ANGLES] + [a + sympy.pi for a in _NICE_ANGLES[:4]]
_RATIONALS = [sympy.Rational(n, d) for n, d in ((1, 3), (2, 5), (-3, 7), (5, 2), (-1, 4), (2, 1), (3, 4),
                                                   (-5, 3), (1, 2), (-2, 9), (7, 5), (-1, 1))]


def _variables(exprs: Iterable[Any]) -> list:
    """What a point must give values to: symbols, f(…) and f′(…) for undefined f, and the symbols in
    the arguments of those (the point where the functions are evaluated)."""
    out = set()
    for e in exprs:
        e = sympy.sympify(e)
        fn = {d for d in e.atoms(sympy.Derivative) if isinstance(d.expr, AppliedUndef)} | e.atoms(AppliedUndef)
        out |= fn
        for f in fn:
            out |= (f if isinstance(f, AppliedUndef) else f.expr).free_symbols
        masked = e.xreplace({f: sympy.Dummy() for f in fn})
        out |= {s for s in masked.free_symbols if not isinstance(s, sympy.Dummy)}
    return sorted(out, key=sympy.default_sort_key)


def _trig_variables(exprs: Iterable[Any]) -> set:
    out = set()
    for e in exprs:
        for f in sympy.sympify(e).atoms(sympy.sin, sympy.cos, sympy.tan, sympy.atan2):
            for a in f.args:
                out |= set(_variables([a]))
    return out


def _pool(v: Any, trig: set, ranged: dict, rng: random.Random, sparsity: float = 0.0) -> Any:
    if v not in ranged and rng.random() < sparsity and not (v.is_positive or v.is_negative or v.is_nonzero):
        return sympy.S.Zero
    if v in ranged:
        r = ranged[v]
        cands = [a for a in _NICE_ANGLES + _RATIONALS
                 if (a > r.lo if r.open_lo else a >= r.lo) is sympy.true
                 and (a < r.hi if r.open_hi else a <= r.hi) is sympy.true]
        cands += [(r.lo + r.hi) / 2, r.lo + (r.hi - r.lo) / 3]
    elif v in trig:
        cands = list(_NICE_ANGLES)
    elif v.is_integer:
        cands = [sympy.Integer(k) for k in (2, -1, 3, 1, -2, 5, 7, 4)]
    elif v.is_irrational:
        cands = [sympy.sqrt(2), -sympy.sqrt(3) / 2, sympy.sqrt(5) / 3]
    elif v.is_real is False or v.is_imaginary:
        return None  # the point is real
    else:
        cands = list(_RATIONALS)
    # keep the candidates with every declared fact of v (the kernel checks them all)
    for fact in ("even", "odd", "prime", "positive", "negative", "nonnegative", "nonpositive", "nonzero"):
        if getattr(v, f"is_{fact}"):
            cands = [c for c in cands if getattr(c, f"is_{fact}")]
    if not cands:
        return None
    return cands[0] if rng.random() < 0.3 else rng.choice(cands)


def _substitute(e: Any, assign: dict) -> Any:
    """``e`` at the values of ``assign``; a function value or derivative without a value stays as it
    is (f(t) does not become f(1/3) when only t has a value, nor f′(t) the derivative of a number)."""
    e = sympy.sympify(e)
    held: dict = {}
    for kinds in ((sympy.Derivative, sympy.Subs), (AppliedUndef,)):  # outer nodes first
        nodes = set().union(*(e.atoms(k) for k in kinds))
        step = {}
        for d in nodes:
            if d in assign:
                step[d] = assign[d]
            else:
                held[d] = step[d] = sympy.Dummy()
        e = e.xreplace(step)
    e = e.xreplace({a: v for a, v in assign.items() if a.is_Symbol})
    return e.xreplace({h: d for d, h in held.items()})


def _real_roots(poly_expr: Any, x: Any) -> list | None:
    """Exact real roots of a polynomial of degree ≤ 2 in x (None if it is not one)."""
    from .polyview import sign_of_number

    try:
        P = sympy.Poly(poly_expr, x)
    except sympy.PolynomialError:
        return None
    if P.degree() == 1:
        a, b = P.all_coeffs()
        return [-b / a]
    if P.degree() == 2:
        a, b, c = P.all_coeffs()
        disc = sympy.expand(b * b - 4 * a * c)
        s = sign_of_number(disc)
        if s is None or s < 0:
            return []
        root = sympy.sqrt(disc)
        return [(-b + root) / (2 * a), (-b - root) / (2 * a)]
    return None


def _may_be_zero(v: Any, ranged: dict) -> bool:
    if v.is_positive or v.is_negative or v.is_nonzero:
        return False
    r = ranged.get(v)
    return r is None or ((r.lo < 0 if r.open_lo else r.lo <= 0) is sympy.true
                         and (r.hi > 0 if r.open_hi else r.hi >= 0) is sympy.true)


def _zero_cover(g: Any, free: list, ranged: dict, assign: dict, rng: random.Random) -> bool:
    """Set some free variables to 0 so that every monomial of ``g`` vanishes; False if ``g`` has a constant."""
    dummies = {v: sympy.Dummy() for v in free}
    try:
        P = sympy.Poly(_substitute(g, dummies), *dummies.values())
    except sympy.PolynomialError:
        return False
    back = {d: v for v, d in dummies.items()}
    monomials = [[back[d] for d, k in zip(P.gens, m, strict=True) if k] for m in P.monoms()]
    if any(not m for m in monomials):
        return False
    zeros: set = set()
    for m in rng.sample(monomials, len(monomials)):
        if zeros & set(m):
            continue
        choices = [v for v in m if _may_be_zero(v, ranged)]
        if not choices:
            return False
        zeros.add(rng.choice(choices))
    for v in zeros:
        assign[v] = sympy.S.Zero
    return True


def _attempt(constraints: list, variables: list, trig: set, ranged: dict, rng: random.Random,
             sparsity: float = 0.0) -> dict | None:
    """One greedy try: for each constraint fix its other variables, solve for one exactly."""
    from .polyview import sign_of_number

    assign: dict = {}
    order = sorted(range(len(constraints)), key=lambda i: (len(_variables([constraints[i]])), i))
    for i in order:
        g = sympy.expand(_substitute(constraints[i], assign))
        if g == 0:
            continue
        free = [v for v in _variables([g]) if v not in assign]
        if not free:
            return None
        if rng.random() < 0.6 and _zero_cover(g, free, ranged, assign, rng):
            continue  # every monomial of g has a variable set to 0: the others stay free for later
        pivots = []
        for v in free:
            if v in trig or v.is_integer:
                continue
            x = sympy.Dummy("x")
            try:
                deg = sympy.Poly(g.xreplace({v: x}), x).degree()
            except sympy.PolynomialError:
                continue
            if 1 <= deg <= 2:
                pivots.append((deg, rng.random(), v))
        if not pivots:
            return None
        pivots.sort(key=lambda t: (t[0], t[1]))
        pivot = pivots[0][2]
        for v in free:
            if v != pivot:
                val = _pool(v, trig, ranged, rng, sparsity)
                if val is None:
                    return None
                assign[v] = val
        x = sympy.Dummy("x")
        g2 = sympy.expand(_substitute(constraints[i], assign).xreplace({pivot: x}))
        roots = _real_roots(g2, x)
        if not roots:
            return None
        good = []
        for r0 in roots:
            r0 = sympy.radsimp(r0) if r0.has(sympy.Pow) else r0
            if pivot in ranged:
                rg = ranged[pivot]
                s1, s2 = sign_of_number(r0 - rg.lo), sign_of_number(rg.hi - r0)
                if s1 is None or s2 is None or s1 < 0 or s2 < 0:
                    continue
            s = sign_of_number(r0)
            if (pivot.is_positive and s != 1) or (pivot.is_negative and s != -1) or (
                    pivot.is_nonzero and s == 0):
                continue
            good.append(r0)
        if not good:
            return None
        assign[pivot] = rng.choice(good)
    for v in variables:
        if v not in assign:
            val = _pool(v, trig, ranged, rng, sparsity)
            if val is None:
                return None
            assign[v] = val
    return assign
