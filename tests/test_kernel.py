"""Tests of quatsym.verify.kernel: it accepts the search's certificates and rejects every tampered one."""

import dataclasses

import pytest
import sympy as sp

import quatsym as qs
from quatsym.verify import kernel
from quatsym.verify.kernel import CertificateError, Condition, Relation, Rewrite

x, y, t, th = sp.symbols("x y t theta", real=True)
r_pos = sp.Symbol("r", positive=True)
p = qs.symbolic_quaternion("p")
q = qs.symbolic_quaternion("q")


def unit_proof():
    return qs.prove_equal(qs.norm_squared(qs.slerp(p, q, t)), 1, [qs.unit(p, "p"), qs.unit(q, "q")])


def replace_component(cert, j=0, **changes):
    comps = list(cert.components)
    comps[j] = dataclasses.replace(comps[j], **changes)
    return dataclasses.replace(cert, components=tuple(comps))


class TestAccepts:
    def test_certificates_of_true_claims_check(self):
        for proof in (unit_proof(), qs.prove_equal(sp.sin(2 * t), 2 * sp.sin(t) * sp.cos(t)),
                      qs.prove_equal(sp.atan2(sp.sin(th), sp.cos(th)), th, [qs.AngleRange(th, 0, sp.pi)]),
                      qs.prove_equal((x**2 - y**2) / (x - y), x + y)):
            assert proof.holds and kernel.check(proof.certificate) and proof.certificate.check()

    def test_a_hand_made_certificate(self):
        g = x**2 + y**2 - 1
        comp = kernel.ComponentCertificate(claim=x**4 + x**2 * y**2 - x**2, rewrites=(),
                                           result=x**4 + x**2 * y**2 - x**2, numerator=x**4 + x**2 * y**2 - x**2,
                                           cofactors=((Relation("constraint", 0), x**2),))
        cert = kernel.Certificate((g,), (), (comp,), (), ((x, sp.Rational(3, 5)), (y, sp.Rational(4, 5))))
        assert kernel.check(cert)
        bad = dataclasses.replace(cert, point=((x, sp.Rational(1, 2)), (y, sp.Rational(1, 2))))
        with pytest.raises(CertificateError, match="does not satisfy constraint 0"):
            kernel.check(bad)


class TestRejectsTampering:
    def test_numerator(self):
        cert = qs.prove_equal(x * (x + 1), x**2 + x).certificate
        bad = replace_component(cert, numerator=x)
        with pytest.raises(CertificateError, match="is not the numerator"):
            kernel.check(bad)

    def test_cofactors(self):
        cert = qs.prove_equal(p * qs.conjugate(p), qs.Quaternion(1, 0, 0, 0), [qs.unit(p, "p")]).certificate
        (rel, c), = cert.components[0].cofactors
        bad = replace_component(cert, cofactors=((rel, 2 * c),))
        with pytest.raises(CertificateError, match="cofactors do not combine"):
            kernel.check(bad)
        bad = replace_component(cert, cofactors=())
        with pytest.raises(CertificateError, match="cofactors do not combine"):
            kernel.check(bad)

    def test_a_proof_whose_certificate_was_replaced_no_longer_holds(self):
        proof = qs.prove_equal(x * (x + 1), x**2 + x)
        forged = dataclasses.replace(proof, certificate=replace_component(proof.certificate, numerator=x))
        assert proof.holds and not forged.holds
        with pytest.raises(CertificateError):
            forged.check()

    def test_rewrite_rules(self):
        cert = qs.prove_equal(sp.atan2(sp.sin(th), sp.cos(th)), th, [qs.AngleRange(th, 0, sp.pi)]).certificate
        rw = cert.components[0].rewrites[0]
        wide = dataclasses.replace(cert, ranges=(qs.AngleRange(th, 0, 2 * sp.pi),))
        with pytest.raises(CertificateError, match="not licensed"):
            kernel.check(wide)
        with pytest.raises(CertificateError, match="not licensed by range 3"):
            kernel.check(replace_component(cert, rewrites=(dataclasses.replace(rw, data=(3, 1)),)))
        with pytest.raises(CertificateError, match="not shown positive"):
            kernel.check(replace_component(cert, rewrites=(dataclasses.replace(rw, data=(0, x)),)))
        with pytest.raises(CertificateError, match="unknown rule"):
            kernel.check(replace_component(cert, rewrites=(dataclasses.replace(rw, rule="simplify"),)))

    def test_a_rewrite_must_occur_and_results_must_agree(self):
        cert = qs.prove_equal(sp.sin(2 * t), 2 * sp.sin(t) * sp.cos(t)).certificate
        rw = cert.components[0].rewrites[0]
        # a rewrite that does not occur changes nothing: the result no longer agrees
        with pytest.raises(CertificateError, match="not give the stated result"):
            kernel.check(replace_component(cert, rewrites=(dataclasses.replace(rw, old=sp.sin(3 * t)),)))
        with pytest.raises(CertificateError, match="not the addition law"):
            kernel.check(replace_component(cert, rewrites=(dataclasses.replace(rw, new=2 * sp.sin(t)),)))
        with pytest.raises(CertificateError, match="not give the stated result"):
            kernel.check(replace_component(cert, result=sp.S.One))

    def test_ideal_rewrite_needs_its_cofactors(self):
        cert = qs.prove_equal(qs.exp(qs.log(q)), q, [qs.unit(q, "q")]).certificate
        rw = cert.components[0].rewrites[0]
        assert rw.rule == "ideal"
        with pytest.raises(CertificateError, match="cofactors do not combine"):
            kernel.check(replace_component(cert, rewrites=(dataclasses.replace(rw, data=()),)))

    def test_no_rewrite_inside_a_binding_node(self):
        rw = Rewrite("abs", sp.Abs(th), th, (0,))
        claim = sp.Integral(sp.Abs(th), (th, -1, 0)) - sp.Integral(th, (th, -1, 0))
        comp = kernel.ComponentCertificate(claim, (rw,), sp.S.Zero, sp.S.Zero, ())
        cert = kernel.Certificate((), (qs.AngleRange(th, 0, 1),), (comp,), (), ((th, sp.Rational(1, 2)),))
        with pytest.raises(CertificateError, match="not give the stated result"):
            kernel.check(cert)  # |θ| inside the integral is not replaced: the result 0 does not follow

    def test_conditions_cannot_be_dropped_or_dismissed_falsely(self):
        cert = qs.prove_equal((x**2 - y**2) / (x - y), x + y).certificate
        with pytest.raises(CertificateError, match="not among the conditions"):
            kernel.check(dataclasses.replace(cert, conditions=()))
        forged = (Condition(x - y, ("equals", sp.S.One, x - y, sp.S.One, ())),)
        with pytest.raises(CertificateError, match="cofactors do not combine"):
            kernel.check(dataclasses.replace(cert, conditions=forged))
        with pytest.raises(CertificateError, match="not positive"):
            kernel.check(dataclasses.replace(cert, conditions=(Condition(x - y, ("positive",)),)))

    def test_the_point_must_satisfy_everything(self):
        cert = unit_proof().certificate
        point = dict(cert.point)
        point[p.a] = point[p.a] + 1
        with pytest.raises(CertificateError, match="does not satisfy constraint"):
            kernel.check(dataclasses.replace(cert, point=tuple(point.items())))
        cert = qs.prove_equal((x**2 - y**2) / (x - y), x + y).certificate
        with pytest.raises(CertificateError, match="does not show"):
            kernel.check(dataclasses.replace(cert, point=((x, sp.S.One), (y, sp.S.One))))
        with pytest.raises(CertificateError, match="Float"):
            kernel.check(dataclasses.replace(cert, point=((x, sp.Float(1.5)), (y, sp.S.One))))

    def test_the_atom_table(self):
        cert = qs.prove_equal(sp.sin(2 * t), 2 * sp.sin(t) * sp.cos(t)).certificate
        s, a = cert.atoms[0]
        # a second name for the same atom is harmless (stand-ins are read as their atoms) …
        assert kernel.check(dataclasses.replace(cert, atoms=cert.atoms + ((sp.Dummy("z"), a),)))
        # … a name that is not a fresh Dummy, or one used twice, is not
        with pytest.raises(CertificateError, match="bad atom table"):
            kernel.check(dataclasses.replace(cert, atoms=cert.atoms + ((s, sp.cos(t)),)))
        with pytest.raises(CertificateError, match="bad atom table"):
            kernel.check(dataclasses.replace(cert, atoms=((x, a),)))

    def test_floats_are_rejected(self):
        cert = qs.prove_equal(x * (x + 1), x**2 + x).certificate
        with pytest.raises(CertificateError, match="Float"):
            kernel.check(replace_component(cert, claim=x * sp.Float(1.5) - x))


class TestForgedRelationsAndPoints:
    """Holes a certificate writer could try: each must be closed by the kernel."""

    def test_a_root_relation_of_a_rational_base_is_refused(self):
        # with x = 0 assumed, (√(1/x))²·x − 1 = 0 has no solution: it would prove 5 = 0
        y = sp.sqrt(1 / x)
        comp = kernel.ComponentCertificate(sp.Integer(5), (), sp.Integer(5), sp.Integer(5),
                                           ((Relation("constraint", 0), 5 * sp.Dummy("s") ** 2),
                                            (Relation("root", y), sp.Integer(-5))))
        cert = kernel.Certificate((x,), (), (comp,), (), ((x, sp.S.Zero),))
        with pytest.raises(CertificateError, match="not a polynomial"):
            kernel.check(cert)

    def test_a_stand_in_symbol_may_not_enter_the_claim(self):
        s = sp.Dummy("a0")
        rw = Rewrite("ideal", sp.sin(t), s, ())
        comp = kernel.ComponentCertificate(sp.sin(t) - s, (rw,), sp.S.Zero, sp.S.Zero, ())
        with pytest.raises(CertificateError, match="stand-in"):
            kernel.check(kernel.Certificate((), (), (comp,), (), (), ((s, sp.sin(t)),)))

    def test_the_point_gives_values_to_variables_only(self):
        comp = kernel.ComponentCertificate(sp.S.Zero, (), sp.S.Zero, sp.S.Zero, ())
        cert = kernel.Certificate((sp.sin(x) - 5,), (), (comp,), (), ((sp.sin(x), sp.Integer(5)),))
        with pytest.raises(CertificateError, match="only to symbols and undefined functions"):
            kernel.check(cert)

    def test_a_function_has_one_value_at_one_argument(self):
        f = sp.Function("f", real=True)
        comp = kernel.ComponentCertificate(sp.S.Zero, (), sp.S.Zero, sp.S.Zero, ())
        cons = (f(x) - 1, f(y) - 2)
        cert = kernel.Certificate(cons, (), (comp,), (),
                                  ((x, sp.S.One), (y, sp.S.One), (f(x), sp.S.One), (f(y), sp.Integer(2))))
        with pytest.raises(CertificateError, match="two values at the same argument"):
            kernel.check(cert)
        ok = dataclasses.replace(cert, point=((x, sp.S.One), (y, sp.Integer(2)), (f(x), sp.S.One),
                                              (f(y), sp.Integer(2))))
        assert kernel.check(ok)


class TestReviewHoles:
    """Forged certificates from the kernel review (each was accepted before its fix)."""

    def test_floats_in_rewrites(self):
        claim, g = x - 9999999999999999, x - 10**16
        new1 = sp.Float(-9999999999999999, 15)
        cur = claim.xreplace({sp.Integer(-9999999999999999): new1})
        r1 = Rewrite("ideal", sp.Integer(-9999999999999999), new1, ())
        r2 = Rewrite("ideal", [a for a in cur.args if a.is_Float][0], sp.Integer(-10**16), ())
        cur = cur.xreplace({r2.old: r2.new})
        comp = kernel.ComponentCertificate(claim, (r1, r2), cur, cur, ((Relation("constraint", 0), sp.S.One),))
        with pytest.raises(CertificateError, match="Float"):
            kernel.check(kernel.Certificate((g,), (), (comp,), (), ((x, sp.Integer(10**16)),)))

    def _zero_over_zero(self):
        A = sp.sin(x) ** 2 - (1 - sp.cos(x)) * (1 + sp.cos(x))
        B = sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1
        return A / B - 42, B

    def test_stand_ins_outside_numerators_and_cofactors(self):
        claim, B = self._zero_over_zero()
        a0, a1 = sp.Dummy("a0"), sp.Dummy("a1")
        N = sp.expand(claim.xreplace({sp.sin(x): a0, sp.cos(x): a1}) * (a0**2 + a1**2 - 1))
        comp = kernel.ComponentCertificate(claim, (), claim, N, ((Relation("pythagoras", x), sp.Integer(-41)),))
        E = a0**2 + a1**2 - 1
        conds = (Condition(E, None), Condition(B, ("same-as", E, sp.S.One, E, E, ())))
        cert = kernel.Certificate((), (), (comp,), conds, ((a0, sp.S.One), (a1, sp.S.One)),
                                  ((a0, sp.sin(x)), (a1, sp.cos(x))))
        with pytest.raises(CertificateError, match="outside numerators and cofactors"):
            kernel.check(cert)

    def test_a_stand_in_with_assumptions_or_for_a_sum(self):
        claim, B = self._zero_over_zero()
        s = sp.Dummy("p", positive=True)
        cert = kernel.Certificate((), (), (), (Condition(B, ("equals", s, B, sp.S.One, ())),), (), ((s, B),))
        with pytest.raises(CertificateError, match="bad atom table"):
            kernel.check(cert)
        plain = sp.Dummy("p")  # a stand-in for a sum is read as that sum; s itself is then a symbol
        with pytest.raises(CertificateError, match="cofactors do not combine"):
            kernel.check(dataclasses.replace(cert, atoms=((plain, B),)))

    def test_lying_containers_are_read_once(self):
        class Two(tuple):
            def __getitem__(self, i):
                return x

            def __len__(self):
                return 1

            def __iter__(self):
                return iter(())

        comp = kernel.ComponentCertificate(x, (), x, x, ((Relation("constraint", 0), sp.S.One),))
        with pytest.raises(CertificateError):
            kernel.check(kernel.Certificate(Two(), (), (comp,), (), ((x, sp.Integer(5)),)))

    def test_a_denominator_identically_zero_inside_a_function(self):
        D = (x + 1) ** 2 - x**2 - 2 * x - 1
        claim = D * sp.sin(1 / D)
        comp = kernel.ComponentCertificate(claim, (), claim, sp.S.Zero, ())
        cond = Condition(D, ("equals", sp.S.One, sp.S.Zero, sp.S.Zero, ()))
        with pytest.raises(CertificateError, match="identically 0"):
            kernel.check(kernel.Certificate((), (), (comp,), (cond,), ()))

    def test_one_value_per_function_argument_and_no_chain_rule_tricks(self):
        f, g = sp.Function("f", real=True), sp.Function("g", real=True)
        cons = (f(g(t)) - 5, f(sp.S.One) - 7, g(t) - 1)
        comp = kernel.ComponentCertificate(cons[0], (), cons[0], cons[0], ((Relation("constraint", 0), sp.S.One),))
        pt = ((t, sp.S.Zero), (g(t), sp.S.One), (f(g(t)), sp.Integer(5)), (f(sp.S.One), sp.Integer(7)))
        with pytest.raises(CertificateError, match="two values"):
            kernel.check(kernel.Certificate(cons, (), (comp,), (), pt))
        D2, D1 = sp.Derivative(f(2 * t), t), sp.Derivative(f(t), t)
        claim = D2 - 2 * D1 - 1
        comp = kernel.ComponentCertificate(claim, (), claim, claim, ((Relation("constraint", 0), sp.S.One),))
        pt = ((t, sp.S.Zero), (D2, sp.S.One), (D1, sp.S.Zero))
        with pytest.raises(CertificateError, match="only to symbols and undefined functions"):
            kernel.check(kernel.Certificate((claim, t), (), (comp,), (), pt))

    def test_every_declared_assumption_holds_at_the_point(self):
        n, m = sp.Symbol("n", even=True), sp.Symbol("m", integer=True)
        comp = kernel.ComponentCertificate(sp.S.Zero, (), sp.S.Zero, sp.S.Zero, ())
        cert = kernel.Certificate((n - 2 * m - 1,), (), (comp,), (), ((m, sp.S.Zero), (n, sp.S.One)))
        with pytest.raises(CertificateError, match="not even"):
            kernel.check(cert)
        cert = kernel.Certificate((x**2 + 1,), (), (comp,), (), ((x, sp.I),))
        with pytest.raises(CertificateError, match="real number"):
            kernel.check(cert)

    def test_non_finite_relations(self):
        comp = kernel.ComponentCertificate(sp.sin(sp.oo), (), sp.sin(sp.oo), sp.sin(sp.oo), ())
        with pytest.raises(CertificateError, match="not an exact finite number"):
            kernel.check(kernel.Certificate((), (), (comp,), (), ()))


class TestNumbersAndForms:
    def test_sign_is_exact_or_undecided(self):
        def s(e):
            return kernel.sign(kernel.read(e))

        assert s(sp.pi - sp.Rational(22, 7)) == -1 and s(sp.sqrt(2) - sp.Rational(7, 5)) == 1
        assert s(sp.sqrt(6) - sp.sqrt(2) * sp.sqrt(3)) == 0  # roots of primes: √6 = √2·√3 exactly
        assert s(sp.sin(sp.pi / 3, evaluate=False) - sp.sqrt(3) / 2) == 0  # the kernel's own value table
        # equal but not shown equal exactly: undecided, never "nonzero"
        assert s(sp.sqrt(2) + sp.sqrt(3) - sp.sqrt(5 + 2 * sp.sqrt(6))) is None
        assert s(sp.log(4) - 2 * sp.log(2)) is None and s(sp.cosh(1) ** 2 - sp.sinh(1) ** 2 - 1) is None
        assert s(x) is None and s(sp.acos(sp.Rational(1, 3)) - 1) == 1
        # atan2 on a ball around 0 is no enclosure of π: undecided (mpmath's iv gave [π, π])
        assert s(sp.atan2(0, sp.log(4) - 2 * sp.log(2), evaluate=False) - sp.pi) is None
        # atan2(0, 355/113 − π) is 0 (355/113 > π), but the kernel has no rule for it: undecided, never a wrong
        # sign; the difference to π is decided (its enclosure lies in [0, π], strictly below π + 0)
        assert s(sp.atan2(0, sp.Rational(355, 113) - sp.pi, evaluate=False)) is None
        assert s(sp.atan2(0, sp.Rational(355, 113) - sp.pi, evaluate=False) - sp.pi) == -1

    def test_sympy_evaluation_is_not_trusted(self):
        u = sp.Symbol("u", real=True)
        term = kernel.read(sp.sign(sp.sin(u + sp.log(4) - 2 * sp.log(2))))
        after = kernel.substitute(term, kernel.read(u), kernel.read(sp.S.Zero))
        assert isinstance(after, kernel.Atom) and after.head == "sign"  # not −1, as sympy's evalf made it
        assert kernel.sign(after) is None

    def test_positivity_and_nonnegativity_by_form(self):
        r = kernel.read
        assert kernel.is_positive(r(r_pos**2 + 1)) and kernel.is_positive(r(sp.exp(x)))
        assert not kernel.is_positive(r(x**2)) and not kernel.is_positive(r(x**2 + 1))
        assert kernel.is_nonneg(r(x**2 + sp.Abs(y))) and kernel.is_nonneg(r(sp.sqrt(x**2 + 1)))
        assert kernel.is_nonneg(r(sp.atan2(sp.sqrt(x**2 + 1), y)))
        assert not kernel.is_nonneg(r(sp.atan2(x, y))) and not kernel.is_nonneg(r(x))

    def test_denominators(self):
        ds = kernel.denominators(kernel.read(1 / (x - y) + x / sp.sqrt(y)))
        assert {kernel.key(d) for d in ds} == {kernel.key(kernel.read(x - y)), kernel.key(kernel.read(y))}
        assert kernel.denominators(kernel.read(x**2 + 1)) == []

    def test_fractions_keep_their_denominators(self):
        n, d, R = kernel.fraction_of(kernel.read((x**2 - y**2) / (x - y)))
        assert n.total_degree() == 2 and d.total_degree() == 1 and len(R.atoms) == 2
        with pytest.raises(CertificateError, match="not a polynomial"):
            R.polynomial(kernel.read(1 / (x - y)), "1/(x − y)")

    def test_declared_assumptions_understood_or_refused(self):
        assert kernel.refused_assumption(sp.Symbol("a", positive=True)) is None
        for flags in ({"polar": True}, {"extended_positive": True}, {"zero": True}, {"prime": True},
                      {"real": False}):
            why = kernel.refused_assumption(sp.Symbol("a", **flags))
            assert why and next(iter(flags)) in why
        assert kernel.refused_assumption(sp.Function("g", nonnegative=True)(t))
        assert kernel.refused_assumption(sp.Function("h", integer=True)(t))
        assert kernel.refused_assumption(sp.Function("f", positive=True)(t)) is None
        assert kernel.declared_facts(sp.Symbol("n", even=True)) >= {"even", "integer", "rational", "real"}

    def test_mixed_partials_are_one_atom(self):
        u, v = sp.symbols("u v", real=True)
        F = sp.Function("F", real=True)
        assert kernel.read(sp.Derivative(F(u, v), u, v)) == kernel.read(sp.Derivative(F(u, v), v, u))

    def test_the_kernel_imports_neither_the_search_nor_the_assumptions(self):
        import ast
        import inspect

        tree = ast.parse(inspect.getsource(kernel))
        imported = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
        imported |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        assert not any(m and ("search" in m or "assumptions" in m or "polyview" in m) for m in imported)

    def test_explain_reads_the_certificate(self):
        text = repr(qs.prove_equal(p * qs.conjugate(p), qs.Quaternion(1, 0, 0, 0), [qs.unit(p, "p")]).certificate)
        assert "constraint g0 = p_w**2 + p_x**2 + p_y**2 + p_z**2 - 1" in text and "N = (1)·constraint[0]" in text
        assert "a point where the assumptions hold" in text
