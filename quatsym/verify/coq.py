"""A second, independent checker: a certificate's ring identities exported to Coq.

:func:`certificate_to_coq` (``Proof.to_coq()``) writes one Coq lemma per ring
identity the kernel checked (:func:`quatsym.verify.kernel.identities`): every
component's ``N = Σ cⱼ rⱼ``, every ``ideal`` rewrite's ``numerator(old − new) =
Σ cⱼ rⱼ`` and every dismissal's identity.  The atoms (symbols, ``sin X``, roots,
``f(t)`` …) are universally quantified integers-valued variables: each identity
is cleared of denominators (every relation rⱼ times the least common denominator
of its coefficients, then the whole identity times the least common
denominator of the rest), so it is an identity of polynomials with integer
coefficients, which holds over ℤ exactly when it holds over ℚ (and then over ℝ);
Coq's ``ring`` tactic proves it.  A tampered certificate gives a false lemma
and ``coqc`` fails.

What stays checked by the Python kernel alone: the reading of the claim into
atoms, the rewrite licences other than ``ideal`` (ranges, addition laws,
nonnegativity by form), that the rewrites give the stated result, the side
conditions (which denominators are printed or dismissed) and the point where
the assumptions hold.

>>> import sympy
>>> from quatsym.verify import prove_zero, Constraint
>>> x = sympy.Symbol('x', real=True)
>>> print(prove_zero(x**2 - 1, [Constraint(x - 1)]).to_coq())  # doctest: +ELLIPSIS
(* quatsym certificate: expression ≡ 0 *)
Require Import ZArith.
Open Scope Z_scope.
(* v0 = x *)
Lemma component_0_numerator : forall v0 : Z,
  (v0*v0 - 1) = (v0 + 1) * (v0 - 1).
Proof. intros. ring. Qed.
"""

from __future__ import annotations

import math
from typing import Any

import flint

from .kernel import Certificate, identities

__all__ = ["certificate_to_coq"]


def _integer_scale(p: Any) -> int:
    """The least common denominator of the coefficients of an fmpq_mpoly."""
    d = 1
    for c in p.coeffs():
        d = math.lcm(d, int(flint.fmpq(c).q))
    return d


def _poly_text(p: Any, names: list) -> str:
    """An integer polynomial as a Coq Z expression (products written out, no powers)."""
    terms = []
    for monom, c in sorted(p.to_dict().items(), reverse=True):
        c = int(flint.fmpq(c).p)
        factors = [names[i] for i, e in enumerate(monom) for _ in range(e)]
        body = "*".join(factors)
        mag = abs(c)
        if not body:
            t = str(mag)
        elif mag == 1:
            t = body
        else:
            t = f"{mag}*{body}"
        terms.append(("-" if c < 0 else "+", t))
    if not terms:
        return "0"
    first_sign, first = terms[0]
    out = ("-" if first_sign == "-" else "") + first
    for sg, t in terms[1:]:
        out += f" {sg} {t}"
    return out


def _lemma_name(what: str, i: int) -> str:
    base = "".join(ch if ch.isalnum() else "_" for ch in what.split(":")[0].strip().lower())
    suffix = "numerator" if what.endswith("numerator") else f"identity_{i}"
    return f"{base}_{suffix}".replace("__", "_")


def certificate_to_coq(cert: Certificate, claim: str = "") -> str:
    """The ring identities of ``cert`` (checked by the kernel first) as the text of a ``.v`` file."""
    found = identities(cert)
    lines = [f"(* quatsym certificate: {claim.replace('*)', '* )')} *)", "Require Import ZArith.",
             "Open Scope Z_scope."]
    names_done: set = set()
    for i, (what, R, target, pairs) in enumerate(found):
        n = len(R.ctx.gens())
        names = [f"v{k}" for k in range(n)]
        for k, a in enumerate(R.atoms):
            if (k, a.label) not in names_done:
                names_done.add((k, a.label))
        rels = []
        for c, r in pairs:
            dr = _integer_scale(r)
            rels.append((c / dr, r * dr))
        scale = _integer_scale(target)
        for c, _ in rels:
            scale = math.lcm(scale, _integer_scale(c))
        lhs = _poly_text(target * scale, names)
        rhs = " + ".join(f"({_poly_text(c * scale, names)}) * ({_poly_text(r, names)})" for c, r in rels) or "0"
        used = [names[k] for k in range(len(R.atoms))] or ["v0"]
        lines.append("(* " + ", ".join(f"{names[k]} = {a.label.replace('*)', '* )')}"
                                       for k, a in enumerate(R.atoms)) + " *)")
        lines.append(f"Lemma {_lemma_name(what, i)} : forall {' '.join(used)} : Z,")
        lines.append(f"  ({lhs}) = {rhs}.")
        lines.append("Proof. intros. ring. Qed.")
    return "\n".join(lines) + "\n"
