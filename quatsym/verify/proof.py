"""Proving identities: ``prove_zero`` / ``prove_equal``, whose PROVEN is checked by a kernel.

A claim ``expr = 0`` (a scalar, a Matrix, a Quaternion, or a list of them)
under assumptions (:class:`~quatsym.verify.Constraint`,
:class:`~quatsym.verify.AngleRange`) is **proven** when

1. the search (:mod:`quatsym.verify.search`) finds a certificate — rewrites
   licensed by the assumptions, then each component's numerator written as a
   combination of the constraint polynomials and ``sin²X + cos²X − 1``;
2. the kernel (:func:`quatsym.verify.kernel.check`: its own exact terms, FLINT
   polynomials and Arb balls, no sympy evaluation) accepts that certificate,
   including one exact real point where the assumptions hold and no printed
   denominator vanishes.

The verdict names everything the theorem needs: the assumptions (their text
derived from the expressions), every declared symbol assumption the kernel may
use (``r > 0``, ``n even``, ``f is C²`` for mixed partials), and every
denominator that was cleared and is not nonzero by the assumptions, as a line
``holds where D ≠ 0``.  Four verdicts (:attr:`Proof.verdict`):

* ``PROVEN`` — the kernel checked the certificate (``bool(proof)`` is True only
  then; :meth:`Proof.to_coq` exports its ring identities for ``coqc``);
* ``REFUTED`` — an exact point where the assumptions hold and the two sides
  differ, checked by the kernel with rigorous intervals, printed with both values
  (searched for when no certificate is found);
* ``TRIVIAL`` — sympy built every component as 0 before any check (``x/x`` is 1,
  ``Abs(x)**2`` is ``x**2``): nothing was checked, and it is not counted as proven;
* ``NOT PROVEN`` — undecided, with a hint to corroborate it with ``witness``.

Refused (``ValueError`` / ``TypeError``, never a verdict): Floats anywhere in
the claim or the assumptions (use ``sympy.Rational`` or ``sympy.nsimplify``),
assumptions that cannot be shown satisfiable ("assumptions could not be shown
satisfiable"), symbol assumptions the kernel does not state (polar,
extended_*, zero, prime …; undefined functions may declare only real,
positive, negative or nonzero), an empty claim, sides of different shapes or
kinds in :func:`prove_equal` (Quaternion, Matrix, numpy or sympy array, list),
Quaternions built with sympy's hidden ``norm=``, non-commuting symbols and
matrix expressions (``TypeError``), and values that are not finite (``oo``,
``zoo`` from a division by 0, ``nan``).  A claim whose denominator vanishes
wherever the assumptions hold is ``NOT PROVEN`` with the reason ``0/0``.
Set the environment variable ``QUATSYM_COQ_DIR`` to a directory and every
``PROVEN`` verdict writes its Coq file there (tests/test_coq.py).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy
from sympy.algebras.quaternion import Quaternion

from .assumptions import AngleRange, Constraint, _quaternion_norm_refused, equation_text, refuse_floats, text
from .kernel import Certificate, CertificateError, ComponentCertificate, check
from .search import Search

__all__ = ["Proof", "prove_zero", "prove_equal"]


@dataclass(frozen=True)
class Proof:
    """The outcome of :func:`prove_zero`: a verdict and, when PROVEN, the kernel-checked certificate.

    ``holds`` is True exactly when the kernel accepted :attr:`certificate`
    (``bool(proof)`` is ``holds``, so ``assert proof`` fails loudly).
    :meth:`check` re-runs the kernel.  :attr:`conditions` are the printed
    side conditions ``D ≠ 0``; :attr:`reason` says why a claim was not proven.
    """

    #: The claim's label, as printed on the verdict's first line.
    claim: str
    #: The assumptions it was proven under (:class:`~quatsym.verify.assumptions.Constraint` objects).
    given: tuple
    #: The residual of each component of ``lhs − rhs`` (all 0 when PROVEN).
    residuals: list
    #: The claim's shape: ``()`` for a scalar, ``("quaternion",)``, ``("matrix", rows, columns)`` …
    shape: tuple = ()
    #: The certificate the kernel accepted (None unless PROVEN).
    certificate: Certificate | None = None
    #: The side conditions ``D ≠ 0`` the proof needs (the denominators it divided by).
    conditions: tuple = ()
    #: The declared symbol assumptions the kernel could use, as text (``r > 0``, ``n even`` …).
    declared: tuple = ()
    #: Why the claim was not proven (None when it was).
    reason: str | None = None
    _accepted: object = field(default=None, repr=False, compare=False)
    _claimed: tuple = field(default=(), repr=False, compare=False)
    #: ``PROVEN``, ``REFUTED``, ``TRIVIAL`` or ``NOT PROVEN`` (see :attr:`verdict`).
    status: str = "NOT PROVEN"
    #: For REFUTED: ``((variable, value), …)``, the component index and the two sides' values (text).
    counterexample: tuple = ()

    @property
    def holds(self) -> bool:
        return self.certificate is not None and self._accepted is self.certificate

    @property
    def verdict(self) -> str:
        """``PROVEN`` (the kernel checked a certificate), ``REFUTED`` (a counterexample point, checked by the
        kernel with rigorous intervals), ``TRIVIAL`` (sympy built every component as 0 before any check:
        nothing was checked, not counted as proven) or ``NOT PROVEN`` (undecided)."""
        return "PROVEN" if self.holds else self.status if self.status != "PROVEN" else "NOT PROVEN"

    def to_coq(self) -> str:
        """The certificate's ring identities as a Coq file (``coqc`` checks them with ``ring``).

        See :mod:`quatsym.verify.coq` for what it states and what stays checked by the Python kernel alone.
        """
        from .coq import certificate_to_coq

        if not self.holds or self.certificate is None:
            raise CertificateError(f"no certificate to export: the claim is {self.verdict}")
        return certificate_to_coq(self.certificate, self.claim)

    def check(self) -> bool:
        """Re-run the kernel on the certificate: True, or :class:`~quatsym.verify.kernel.CertificateError`."""
        if self.certificate is None:
            raise CertificateError(f"no certificate: the claim was not proven ({self.reason})")
        return check(self.certificate)

    @property
    def residual(self) -> sympy.Expr | sympy.Matrix | Quaternion | tuple:
        """The reduced residual, shaped like the input (scalar, Matrix or Quaternion)."""
        if self.shape == ("quaternion",):
            return Quaternion(*self.residuals)
        if self.shape and self.shape[0] == "matrix":
            return sympy.Matrix(*self.shape[1:], self.residuals)
        return self.residuals[0] if len(self.residuals) == 1 else tuple(self.residuals)

    def __bool__(self) -> bool:
        return self.holds

    def _claim_text(self, limit: int = 150) -> str:
        """The claim as the proof saw it (after sympy built it): ``E = 0``, or the first of n components."""
        if self.certificate is not None:
            parts = [c.claim for c in self.certificate.components]
        else:
            parts = list(self._claimed)
        first = text(parts[0]) if parts else "?"
        first = first if len(first) <= limit else first[: limit - 1] + "…"
        return f"{first} = 0" if len(parts) == 1 else f"{len(parts)} components, the first {first} = 0"

    def __repr__(self) -> str:
        status = self.verdict
        given = [g.text for g in self.given] + [d if "(assumed" in d else f"{d} (declared)" for d in self.declared]
        lines = [f"{status}: {self.claim}", f"  claim: {self._claim_text()}",
                 f"  assumptions: {'; '.join(given) or 'none'}"]
        lines += [f"  holds where {condition_text(c)} ≠ 0" for c in self.conditions]
        if self.holds and self.certificate is not None:
            cert = self.certificate
            rewrites = sum(len(c.rewrites) for c in cert.components)
            dismissed = sum(1 for c in cert.conditions if c.dismissal is not None)
            parts = [f"{len(cert.components)} component(s)", f"{rewrites} rewrite(s)"]
            if dismissed:
                parts.append(f"{dismissed} denominator(s) nonzero by the assumptions")
            lines.append(f"  certificate checked by the kernel: {', '.join(parts)}")
        elif status == "TRIVIAL":
            lines.append("  note: sympy reduced every component to 0 as it built the claim, before any check: "
                         "nothing was checked (not counted as proven; state the claim so that sympy keeps it, "
                         "or witness it)")
        elif status == "REFUTED":
            point, j, lhs, rhs = self.counterexample
            lines.append(f"  reason: {self.reason}")
            lines.append("  counterexample: " + ", ".join(f"{a} = {text(v)}" for a, v in point))
            lines.append(f"  component {j}: left side = {lhs}, right side = {rhs}")
        if status not in ("PROVEN", "TRIVIAL"):
            if status != "REFUTED":
                lines.append(f"  reason: {self.reason}")
            left = [r for r in self.residuals if r != 0]
            if left:
                lines.append(f"  nonzero residual components: {len(left)} of {len(self.residuals)}")
                lines.append(f"  first: {text(left[0])[:400]}")
        return "\n".join(lines)


def condition_text(d: Any) -> str:
    """``D`` of a condition ``D ≠ 0`` in its plainest equivalent form (√A, Aⁿ, |A| ≠ 0 ⇔ A ≠ 0)."""
    d = sympy.sympify(d)
    while (d.is_Pow and d.exp.is_positive) or isinstance(d, sympy.Abs):
        d = d.args[0]
    return text(d)


# --------------------------------------------------------------------------
# input: components, shapes, refusals
# --------------------------------------------------------------------------


def _flatten(expr: Any) -> list:
    if isinstance(expr, Quaternion):
        _quaternion_norm_refused(expr, "a quaternion in the claim")
        return [sympy.sympify(c) for c in (expr.a, expr.b, expr.c, expr.d)]
    if isinstance(expr, sympy.MatrixBase):
        return list(expr)
    if isinstance(expr, (list, tuple)):
        out = []
        for e in expr:
            out.extend(_flatten(e))
        return out
    if isinstance(expr, (sympy.NDimArray, np.ndarray)):
        return _flatten(list(np.asarray(expr, dtype=object).reshape(-1)))
    e = None if isinstance(expr, (str, bytes)) else sympy.sympify(expr)
    if not isinstance(e, sympy.Expr):
        raise TypeError(f"expected a sympy expression, Matrix or Quaternion, got {type(expr).__name__}")
    return [e]


def _shape_of(expr: Any) -> tuple:
    if isinstance(expr, Quaternion):
        return ("quaternion",)
    if isinstance(expr, sympy.MatrixBase):
        return ("matrix", *expr.shape)
    return ()


def _structure(x: Any) -> Any:
    """The exact shape of a side of prove_equal: 'quaternion', ('matrix', r, c), [..] or 'scalar'."""
    if isinstance(x, Quaternion):
        return "quaternion"
    if isinstance(x, sympy.MatrixBase):
        return ("matrix", *x.shape)
    if isinstance(x, (np.ndarray, sympy.NDimArray)):  # numpy object arrays and sympy Arrays: their exact shape
        return ("array", *x.shape)
    if isinstance(x, (list, tuple)):
        return [_structure(e) for e in x]
    return "scalar"


def _describe(s: Any) -> str:
    if isinstance(s, list):
        return f"a list of {len(s)}: [" + ", ".join(_describe(e) for e in s[:4]) + (", …]" if len(s) > 4 else "]")
    if isinstance(s, tuple):
        return f"a {s[0]} of shape {s[1:]}"
    return f"a {s}"


def _forbidden(e: Any) -> str | None:
    """Why ``e`` cannot be proven about, or None: Floats, infinities, nan, AccumBounds,
    non-commutative symbols, matrix expressions, symbols that may be infinite."""
    if not isinstance(e, sympy.Basic):
        return f"{e!r} is not a sympy expression"
    if e.has(sympy.Float):
        return f"a Float in {e}: proofs are exact"
    if e.has(sympy.oo, -sympy.oo, sympy.zoo, sympy.nan) or e.atoms(sympy.AccumBounds):
        return f"{e} is not finite (oo, zoo, nan or AccumBounds; a division by 0?)"
    if isinstance(e, sympy.MatrixBase) or e.atoms(sympy.MatrixExpr) or isinstance(e, sympy.MatrixExpr):
        return f"{e} is a matrix expression: prove its components"
    if any(a.is_commutative is False for a in e.atoms()) or any(
            f.is_commutative is False for f in e.atoms(sympy.Function)):
        return f"{e} is not commutative: quaternions are proven by their components"
    if any(s.is_finite is False or s.is_infinite for s in e.free_symbols):
        return f"{e} has a symbol that may be infinite"
    return None


def _refuse_unsupported(e: Any) -> None:
    """TypeError for what the proof engine does not model (non-commuting symbols, matrix expressions),
    ValueError for values that are not finite numbers (oo, zoo from a division by 0, nan)."""
    why = _forbidden(e)
    if why is None:
        return
    if "not commutative" in why or "matrix" in why:
        raise TypeError(f"prove_zero: {why}")
    raise ValueError(f"prove_zero: {why}")


def _names(exprs: Iterable[Any]) -> list:
    from sympy.core.function import AppliedUndef

    names: set = set()
    for e in exprs:
        e = sympy.sympify(e)
        names |= e.free_symbols | e.atoms(AppliedUndef)
    return sorted(names, key=sympy.default_sort_key)


def _refuse_assumptions(exprs: Iterable[Any]) -> None:
    """ValueError naming a declared assumption the kernel does not understand (polar, extended_*, zero …)."""
    from .kernel import refused_assumption

    for s in _names(exprs):
        why = refused_assumption(s)
        if why:
            raise ValueError(f"prove_zero: {why} (refused: the proof could not state what it uses)")


def _declared(exprs: Iterable[Any]) -> tuple:
    """Every declared assumption of the symbols and undefined functions in ``exprs`` that the kernel may use,
    as text: ``r > 0``, ``n even``, ``f(t) > 0``, ``w ∈ ℂ`` (not declared real), and ``f is C²`` when a
    mixed partial derivative is read with its variables sorted."""
    from .kernel import declared_facts

    out = []
    exprs = [sympy.sympify(e) for e in exprs]
    for s in _names(exprs):
        facts = declared_facts(s)
        shown = []
        for fact, t in (("positive", "{} > 0"), ("negative", "{} < 0"), ("nonnegative", "{} ≥ 0"),
                        ("nonpositive", "{} ≤ 0")):
            if fact in facts:
                shown.append(t.format(s))
                break
        else:
            if "nonzero" in facts:
                shown.append(f"{s} ≠ 0")
        for fact, t in (("even", "{} even"), ("odd", "{} odd"), ("integer", "{} ∈ ℤ"), ("rational", "{} ∈ ℚ")):
            if fact in facts:
                shown.append(t.format(s))
                break
        if "real" not in facts:
            shown.append(f"{s} ∈ ℂ")
        elif not shown and isinstance(s, sympy.Symbol) is False:
            pass
        out += shown
    mixed = sorted({str(d.expr.func) for e in exprs for d in e.atoms(sympy.Derivative)
                    if isinstance(d.expr, sympy.core.function.AppliedUndef)
                    and len({v for v, _ in d.variable_count}) > 1}, key=str)
    out += [f"{f} is C² (assumed: its mixed partial derivatives commute)" for f in mixed]
    return tuple(out)


# a small cache: points of the same assumptions are found once per session
_POINTS: dict = {}


def prove_zero(expr: Any, given: Iterable[Constraint | AngleRange] = (), *, claim: str | None = None,
               _stated: Sequence[Any] = (), _sides: tuple = ()) -> Proof:
    r"""Prove ``expr ≡ 0`` (every component) under the assumptions ``given``.

    PROVEN means: after rewrites licensed by the assumptions, each component is
    :math:`N/D` with a numerator that the kernel checks to be a combination

    .. math::

        N = \sum_j c_j\, g_j, \qquad
        g_j \in \{\text{constraint polynomials}\} \cup \{\sin^2 X + \cos^2 X - 1\},

    so :math:`\mathrm{expr} = 0` wherever the assumptions hold and every cleared
    denominator :math:`D \neq 0` (the verdict's ``holds where D ≠ 0`` lines).

    Parameters
    ----------
    expr : sympy expression, Matrix, Quaternion, or a list of them
        No Floats (use ``sympy.Rational``); Quaternions without ``norm=``.
    given : iterable of Constraint and AngleRange
        The assumptions.  They must be shown satisfiable (one exact real
        point), else ``ValueError: assumptions could not be shown satisfiable``.
    claim : str, optional
        Text describing the claim, shown in the verdict.

    Returns
    -------
    Proof
        ``PROVEN`` only when the kernel accepted the certificate; the verdict
        lists the assumptions, declared symbol assumptions, and one line
        ``holds where D ≠ 0`` per side condition.

    Raises
    ------
    ValueError
        for Floats, unsatisfiable assumptions, an empty claim, ``norm=``.
    TypeError
        for assumptions that are not Constraint/AngleRange, non-expressions.

    Examples
    --------
    >>> from quatsym.algebra import symbolic_quaternion, conjugate
    >>> from quatsym.verify import unit
    >>> p = symbolic_quaternion('p')
    >>> prove_zero(p * conjugate(p) - 1, [unit(p, 'p')], claim='p p̄ = 1')
    PROVEN: p p̄ = 1
      claim: 4 components, the first p_w² + p_x² + p_y² + p_z² − 1 = 0
      assumptions: p_w² + p_x² + p_y² + p_z² = 1 [|p| = 1]
      certificate checked by the kernel: 4 component(s), 0 rewrite(s)
    >>> bool(prove_zero(p * conjugate(p) - 1))   # false without |p| = 1
    False
    >>> x, y = sympy.symbols('x y', real=True)
    >>> prove_zero((x**2 - y**2) / (x - y) - (x + y))
    PROVEN: expression ≡ 0
      claim: −x − y + (x² − y²)/(x − y) = 0
      assumptions: none
      holds where x − y ≠ 0
      certificate checked by the kernel: 1 component(s), 0 rewrite(s)
    """
    given = tuple(given)
    unknown = [g for g in given if not isinstance(g, (Constraint, AngleRange))]
    if unknown:
        raise TypeError(f"assumptions must be Constraint or AngleRange, got {unknown!r}")
    constraints = [g.expr for g in given if isinstance(g, Constraint)]
    ranges = [g for g in given if isinstance(g, AngleRange)]
    parts = _flatten(expr)
    if not parts:
        raise ValueError("nothing to prove: the expression has no components")
    refuse_floats(parts, "the claim")
    for e in parts + constraints:
        _refuse_unsupported(e)
    _refuse_assumptions(parts + constraints + [r.symbol for r in ranges] + list(_stated))
    label = claim or "expression ≡ 0"
    search = Search(constraints, ranges)
    key = (tuple(constraints), tuple(ranges))
    if key not in _POINTS:
        _POINTS[key] = search.point()
    if _POINTS[key] is None:
        shown = "; ".join(g.text for g in given)
        raise ValueError(f"assumptions could not be shown satisfiable: no exact real point found for {shown}")
    declared = _declared(parts + constraints + list(_stated))
    shape = _shape_of(expr)
    if all(e is sympy.S.Zero for e in parts):
        return Proof(label, given, list(parts), shape, declared=declared, _claimed=tuple(parts), status="TRIVIAL",
                     reason="sympy built every component as 0: nothing was checked")
    outcomes = [search.component(e) for e in parts]
    residuals = [o.residual if o.residual is not None else o.result for o in outcomes]
    sides = _sides if _sides else (parts, [sympy.S.Zero] * len(parts))
    if not all(o.proven for o in outcomes):
        refuted = _refute(search, parts, sides)
        if refuted is not None:
            return Proof(label, given, residuals, shape, declared=declared, _claimed=tuple(parts), status="REFUTED",
                         counterexample=refuted, reason="a counterexample: the assumptions hold at this exact point "
                         "and the two sides differ (checked by the kernel with rigorous intervals)")
        return Proof(label, given, residuals, shape, declared=declared, _claimed=tuple(parts),
                     reason="undecided: no certificate (the reduced numerator is not in the ideal of the "
                            "assumptions) and no counterexample found; corroborate it numerically with "
                            "quatsym.verify.witness")
    conditions = search.conditions(outcomes)
    kept = [c for c in conditions if c.dismissal is None]
    kept_exprs = tuple(c.expr for c in kept)
    point = _point_with(search, key, kept)
    if point is None:
        vanishing = [c.expr for c in kept if search.vanishes(c.expr)]
        if vanishing:
            reason = f"0/0: the denominator {condition_text(vanishing[0])} is 0 wherever the assumptions hold"
        else:
            reason = ("no exact point found where the assumptions hold and every denominator "
                      + ", ".join(condition_text(d) for d in kept_exprs) + " is nonzero")
        return Proof(label, given, residuals, shape, conditions=kept_exprs, declared=declared, reason=reason,
                     _claimed=tuple(parts))
    cert = Certificate(
        constraints=tuple(constraints),
        ranges=tuple(ranges),
        components=tuple(ComponentCertificate(o.claim, tuple(o.rewrites), o.result, o.numerator, o.cofactors)
                         for o in outcomes),
        conditions=tuple(conditions),
        point=point,
        atoms=search.atom_table(),
    )
    try:
        check(cert)
    except CertificateError as exc:
        refuted = _refute(search, parts, sides)
        if refuted is not None:
            return Proof(label, given, residuals, shape, declared=declared, _claimed=tuple(parts), status="REFUTED",
                         counterexample=refuted, reason="a counterexample: the assumptions hold at this exact point "
                         "and the two sides differ (checked by the kernel with rigorous intervals)")
        return Proof(label, given, residuals, shape, conditions=kept_exprs, declared=declared, _claimed=tuple(parts),
                     reason=f"undecided: the kernel rejected the search's certificate ({exc}) and no counterexample "
                            f"was found; corroborate it numerically with quatsym.verify.witness")
    proof = Proof(label, given, [sympy.S.Zero] * len(parts), shape, cert, kept_exprs, declared, None, cert,
                  tuple(parts), status="PROVEN")
    _export(proof)
    return proof


#: Set to a directory: every PROVEN verdict writes its Coq file there (tests/test_coq.py compiles them).
COQ_DIR_VARIABLE = "QUATSYM_COQ_DIR"


def _export(proof: Proof) -> None:
    import hashlib
    import os
    from pathlib import Path

    where = os.environ.get(COQ_DIR_VARIABLE)
    if not where:
        return
    text_v = proof.to_coq()
    name = "claim_" + hashlib.sha256(text_v.encode()).hexdigest()[:16] + ".v"
    Path(where).mkdir(parents=True, exist_ok=True)
    (Path(where) / name).write_text(text_v, encoding="utf-8")


def _refute(search: Search, parts: Sequence[Any], sides: tuple, tries: int = 3) -> tuple | None:
    """A counterexample: an exact point of the assumptions where some component's sides differ, as decided by
    the kernel (:func:`~quatsym.verify.kernel.check_counterexample`); None if none is found."""
    from .kernel import check_counterexample, value_text

    seen: set = set()
    for k in range(tries):
        point = search.point(extra=list(parts), attempts=8, skip=8 * k)
        if point is None or point in seen:
            continue
        seen.add(point)
        cert = Certificate(tuple(search.constraints), tuple(search.ranges), (), (), point)
        for j, (lhs, rhs) in enumerate(zip(*sides, strict=True)):
            if parts[j] is sympy.S.Zero:
                continue
            try:
                a, b = check_counterexample(cert, lhs, rhs)
            except CertificateError:
                continue
            return (point, j, value_text(a), value_text(b))
    return None


def _point_with(search: Search, key: tuple, kept: list) -> tuple | None:
    """A point of the assumptions where every kept condition is nonzero: the cached one if it works."""
    from .kernel import check_point

    if not kept:
        return _POINTS[key]
    candidate = _extend(search, _POINTS[key], kept)
    if candidate is not None:
        try:
            check_point(Certificate(tuple(search.constraints), tuple(search.ranges), (), tuple(kept), candidate))
            return candidate
        except CertificateError:
            pass
    return search.point(conditions=kept)


def _extend(search: Search, base: tuple, kept: list) -> tuple | None:
    """The cached point, with values for the conditions' other variables."""
    import random

    from .search import _pool, _trig_variables, _variables

    point = dict(base)
    exprs = [c.expr for c in kept]
    trig = _trig_variables(exprs + list(search.constraints))
    ranged = {r.symbol: r for r in search.ranges}
    rng = random.Random(0)
    for v in _variables(exprs):
        if v not in point:
            val = _pool(v, trig, ranged, rng)
            if val is None:
                return None
            point[v] = val
    return tuple(sorted(point.items(), key=lambda kv: sympy.default_sort_key(kv[0])))


def prove_equal(lhs: Any, rhs: Any, given: Iterable[Constraint | AngleRange] = (), *,
                claim: str | None = None) -> Proof:
    """Prove ``lhs ≡ rhs`` by :func:`prove_zero` of ``lhs − rhs``; the two sides must have the same shape.

    Shapes match exactly: a Quaternion with a Quaternion, a Matrix with a
    Matrix of the same shape (a row is not a column), a list with a list of
    the same length and shapes, a scalar with a scalar — else ``TypeError``.

    >>> t = sympy.Symbol('t', real=True)
    >>> prove_equal(sympy.sin(2*t), 2*sympy.sin(t)*sympy.cos(t), claim='sin 2t = 2 sin t cos t')
    PROVEN: sin 2t = 2 sin t cos t
      claim: −2·sin(t)·cos(t) + sin(2·t) = 0
      assumptions: none
      certificate checked by the kernel: 1 component(s), 1 rewrite(s)
    >>> a, b = sympy.symbols('a b', real=True)
    >>> prove_equal(Quaternion(a, b, 0, 0), sympy.Matrix([a, b, 0, 0]))
    Traceback (most recent call last):
    ...
    TypeError: prove_equal: the sides have different shapes: a quaternion and a matrix of shape (4, 1)
    """
    s1, s2 = _structure(lhs), _structure(rhs)
    # before subtracting: x + 1e-20·x − x would already be 0
    refuse_floats(_flatten(lhs), "the left side")
    refuse_floats(_flatten(rhs), "the right side")
    if s1 != s2:
        raise TypeError(f"prove_equal: the sides have different shapes: {_describe(s1)} and {_describe(s2)}")
    a, b = _flatten(lhs), _flatten(rhs)
    diff = [x - y for x, y in zip(a, b, strict=True)]
    if isinstance(lhs, Quaternion):
        diff = Quaternion(*diff)
    elif isinstance(lhs, sympy.MatrixBase):
        diff = sympy.Matrix(*lhs.shape, diff)
    elif len(diff) == 1 and s1 == "scalar":
        diff = diff[0]
    return prove_zero(diff, given, claim=claim or "lhs ≡ rhs", _stated=a + b, _sides=(a, b))


__all__ += ["condition_text", "equation_text"]
