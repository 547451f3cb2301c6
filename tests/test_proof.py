"""Tests of quatsym.verify.proof: prove_zero / prove_equal, their verdicts and their refusals."""

import numpy as np
import pytest
import sympy as sp

import quatsym as qs
from quatsym.algebra import Quaternion

theta = sp.Symbol("theta", real=True)
t = sp.Symbol("t", real=True)
x, y, z = sp.symbols("x y z", real=True)
r = sp.Symbol("r", positive=True)
p = qs.symbolic_quaternion("p")
q = qs.symbolic_quaternion("q")
f = sp.Function("f", real=True)


class TestVerdicts:
    def test_true_polynomial_identity(self):
        proof = qs.prove_zero((x + y) ** 2 - x**2 - 2 * x * y - y**2, claim="binomial")
        assert proof.holds and bool(proof) and proof.residual == 0
        assert repr(proof).splitlines() == [
            "PROVEN: binomial", "  claim: −x² − 2·x·y − y² + (x + y)² = 0", "  assumptions: none",
            "  certificate checked by the kernel: 1 component(s), 0 rewrite(s)"]

    def test_false_claim_is_not_proven_and_shows_residual(self):
        proof = qs.prove_zero((x + y) ** 2 - x**2 - y**2, claim="freshman's dream")
        assert not proof.holds and proof.certificate is None
        assert proof.residual == 2 * x * y
        text = repr(proof)
        assert text.startswith("REFUTED: freshman's dream") and "first: 2·x·y" in text
        assert "counterexample: x = " in text and proof.verdict == "REFUTED"
        assert "reason: a counterexample" in text

    def test_cleared_denominators_are_printed(self):
        proof = qs.prove_equal((x**2 - y**2) / (x - y), x + y)
        assert proof.holds and proof.conditions == (x - y,)
        assert "  holds where x − y ≠ 0" in repr(proof).splitlines()
        proof = qs.prove_equal(sp.sin(x) ** 2 / (1 - sp.cos(x) ** 2), 1)
        assert proof.holds and "holds where −cos(x)² + 1 ≠ 0" in repr(proof)

    def test_denominators_that_the_assumptions_make_nonzero_are_not_printed(self):
        proof = qs.prove_equal(qs.exp(qs.log(q)), q, [qs.unit(q, "q")])
        assert proof.holds and proof.conditions == ()
        assert "nonzero by the assumptions" in repr(proof)

    def test_slerp_needs_q_not_plus_minus_p(self):
        proof = qs.prove_equal(qs.norm_squared(qs.slerp(p, q, t)), 1, [qs.unit(p, "p"), qs.unit(q, "q")])
        assert proof.holds and len(proof.conditions) == 1
        (d,) = proof.conditions
        # the condition is |Im(p̄q)|² ≠ 0, i.e. q ≠ ±p
        im = qs.vector_part(qs.conjugate(p) * q)
        assert sp.expand(d - im.dot(im)) == 0

    def test_zero_over_zero_is_not_proven(self):
        B = sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1
        proof = qs.prove_equal((sp.sin(x) ** 2 - (1 - sp.cos(x)) * (1 + sp.cos(x))) / B, 42)
        assert not proof.holds and proof.reason.startswith("0/0")

    def test_declared_assumptions_are_printed(self):
        proof = qs.prove_equal(sp.atan2(r * sp.sin(theta), r * sp.cos(theta)), theta,
                               [qs.AngleRange(theta, 0, sp.pi)])
        assert proof.holds and "r > 0 (declared)" in repr(proof)

    def test_a_symbolic_exponent_may_be_negative(self):
        a = sp.Symbol("a", real=True)
        proof = qs.prove_equal(x ** (-a) * (x**2 - 1), x ** (-a) * (x - 1) * (x + 1))
        assert proof.holds and proof.conditions == (x,)

    def test_declared_assumptions_of_functions_are_printed(self):
        g = sp.Function("g", positive=True)(t)
        assert "g(t) > 0 (declared)" in repr(qs.prove_equal(sp.sqrt(g**2), g))
        w = sp.Symbol("w")
        assert "w ∈ ℂ (declared)" in repr(qs.prove_equal(w * w, w**2))

    def test_the_claim_is_printed_beside_its_label(self):
        assert "  claim: 0 = 0" in repr(qs.prove_zero(x - x, claim="1 = 2"))

    def test_conditions_kept_away_from_zero_by_an_open_range_are_dismissed(self):
        v = qs.unit_vector(sp.Symbol("phi", real=True), sp.Symbol("psi", real=True))
        rng = qs.AngleRange(theta, 0, sp.pi, open_lo=True, open_hi=True)
        proof = qs.prove_equal(qs.log(qs.polar(theta, v)), qs.pure([theta * v.b, theta * v.c, theta * v.d]), [rng])
        assert proof.holds and proof.conditions == ()
        closed = qs.prove_equal(qs.log(qs.polar(theta, v)), qs.pure([theta * v.b, theta * v.c, theta * v.d]),
                                [qs.AngleRange(theta, 0, sp.pi)])
        assert closed.holds and len(closed.conditions) == 1

    def test_constraint_is_used_and_shown_from_its_expression(self):
        c = qs.Constraint(x**2 + y**2 - 1, "unit circle")
        assert qs.prove_zero(x**4 + 2 * x**2 * y**2 + y**4 - 1, [c])
        assert not qs.prove_zero(x**4 + 2 * x**2 * y**2 + y**4 - 1)
        assert "assumptions: x² + y² = 1 [unit circle]" in repr(qs.prove_zero(x**2 + y**2 - 1, [c]))
        lying = qs.prove_equal(p.a, 1, [qs.Constraint(p.a - 1, "|p| = 1")])
        assert "p_w = 1 [|p| = 1]" in repr(lying)

    def test_constraint_inside_sqrt_and_atan2(self):
        c = qs.unit(q, "q")
        e = sp.sqrt(qs.norm_squared(q)) - 1 + sp.atan2(qs.norm_squared(q), 1) - sp.pi / 4
        assert qs.prove_zero(e, [c])
        assert not qs.prove_zero(e)

    def test_trig_addition_laws(self):
        assert qs.prove_equal(sp.cos(2 * t), 1 - 2 * sp.sin(t) ** 2)
        assert qs.prove_equal(sp.sin(3 * t), 3 * sp.sin(t) - 4 * sp.sin(t) ** 3)
        assert not qs.prove_equal(sp.cos(2 * t), 1 - sp.sin(t) ** 2)

    def test_functions_of_t_as_constraint_generators(self):
        v = [sp.Function(f"v{i}", real=True)(t) for i in range(3)]
        c = qs.Constraint(sum(a**2 for a in v) - 1, "|v| = 1")
        dc = qs.Constraint(sp.diff(c.expr, t), "v·v′ = 0")
        expr = sum(a * sp.diff(a, t) for a in v) * v[0] + sum(a**2 for a in v) - 1
        assert qs.prove_zero(expr, [c, dc])
        assert not qs.prove_zero(expr, [c])

    def test_shapes_are_kept(self):
        assert isinstance(qs.prove_zero(p * q - q * p).residual, Quaternion)
        res = qs.prove_zero(sp.Matrix([[x - x, y], [0, 0]])).residual
        assert isinstance(res, sp.Matrix) and res.shape == (2, 2)
        assert qs.prove_zero(sp.Array([x - x, 0])).verdict == "TRIVIAL"
        assert qs.prove_zero(sp.Array([(x + 1) ** 2 - x**2 - 2 * x - 1, 0]))
        assert not qs.prove_zero(np.array([x, 0], dtype=object))

    def test_the_kernel_rechecks(self):
        proof = qs.prove_equal(p * qs.conjugate(p), Quaternion(1, 0, 0, 0), [qs.unit(p, "p")])
        assert proof.check() is True and proof.certificate.check() is True


class TestRanges:
    def test_abs_sin_needs_range_within_0_pi(self):
        e = sp.Abs(sp.sin(theta)) - sp.sin(theta)
        assert qs.prove_zero(e, [qs.AngleRange(theta, 0, sp.pi)])
        assert not qs.prove_zero(e, [qs.AngleRange(theta, 0, 2 * sp.pi)])
        assert not qs.prove_zero(e)

    def test_atan2_of_polar_pair(self):
        e = sp.atan2(2 * sp.sin(theta), 2 * sp.cos(theta)) - theta
        assert qs.prove_zero(e, [qs.AngleRange(theta, 0, sp.pi)])
        assert qs.prove_zero(e, [qs.AngleRange(theta, -sp.pi / 2, sp.pi)])
        assert qs.prove_zero(e, [qs.AngleRange(theta, -sp.pi, sp.pi, open_lo=True)])
        # −π itself is excluded: atan2(sin(−π), cos(−π)) = π ≠ −π
        assert not qs.prove_zero(e, [qs.AngleRange(theta, -sp.pi, sp.pi)])
        assert not qs.prove_zero(e, [qs.AngleRange(theta, 0, 2 * sp.pi)])

    def test_abs_of_a_symbol_and_of_a_function_value(self):
        assert qs.prove_zero(sp.Abs(theta) - theta, [qs.AngleRange(theta, 0, 1)])
        assert not qs.prove_zero(sp.Abs(theta) - theta, [qs.AngleRange(theta, -1, 1)])
        th = sp.Function("theta", real=True)(t)
        assert qs.prove_zero(sp.Abs(th) - th, [qs.AngleRange(th, 0, sp.pi)])
        assert not qs.prove_zero(sp.Abs(th) - th, [qs.AngleRange(th, -1, 1)])

    def test_open_ranges_exclude_their_ends(self):
        rng = qs.AngleRange(theta, 0, sp.pi, open_lo=True, open_hi=True)
        proof = qs.prove_equal(sp.sin(theta) / sp.Abs(sp.sin(theta)), 1, [rng])
        assert proof.holds and "0 < theta < pi" in repr(proof)


class TestRefusals:
    def test_floats(self):
        with pytest.raises(ValueError, match="Float"):
            qs.prove_equal(x + sp.Float(1e-20) * x, x)
        with pytest.raises(ValueError, match="Float"):
            qs.prove_zero(x - sp.Float(0.5))

    def test_unsatisfiable_assumptions(self):
        with pytest.raises(ValueError, match="could not be shown satisfiable"):
            qs.prove_equal(x**2, -1, [qs.Constraint(x**2 + 1)])
        with pytest.raises(ValueError, match="could not be shown satisfiable"):
            qs.prove_equal(sp.Abs(sp.sin(theta)), sp.sin(theta),
                           [qs.AngleRange(theta, 0, sp.pi), qs.Constraint(theta - 4)])
        with pytest.raises(ValueError, match="could not be shown satisfiable"):
            qs.prove_equal(p.a, 7, [qs.unit(p, "p"), qs.Constraint(p.a**2 - 2)])

    def test_shapes_must_match_exactly(self):
        a, b, c, d = sp.symbols("a b c d", real=True)
        with pytest.raises(TypeError, match="different shapes"):
            qs.prove_equal(Quaternion(a, b, c, d), sp.Matrix([[a, b], [c, d]]))
        with pytest.raises(TypeError, match="different shapes"):
            qs.prove_equal(sp.Matrix([x, y]), sp.Matrix([[x, y]]))
        with pytest.raises(TypeError, match="different shapes"):
            qs.prove_equal([x, y], [x])
        with pytest.raises(TypeError, match="different shapes"):
            qs.prove_equal(Quaternion(x, 0, 0, 0), x)
        # identical sides are built as 0 = 0 by sympy: TRIVIAL, not PROVEN; different kinds are refused
        assert qs.prove_equal([x, y], [x, y]).verdict == "TRIVIAL"
        assert qs.prove_equal([x + y, y], [y + x, y]).verdict == "TRIVIAL"
        assert qs.prove_equal([(x + 1) ** 2, y], [x**2 + 2 * x + 1, y])
        with pytest.raises(TypeError, match="different shapes"):
            qs.prove_equal(sp.Array([x, y]), sp.Matrix([x, y]))
        with pytest.raises(TypeError, match="different shapes"):
            qs.prove_equal(np.array([[x, y]], dtype=object), np.array([[x], [y]], dtype=object))
        with pytest.raises(TypeError, match="different shapes"):
            qs.prove_equal(sp.Array([[x, y]]), sp.Array([[x], [y]]))

    def test_hidden_norm(self):
        a, b, c, d = sp.symbols("a b c d", real=True)
        with pytest.raises(ValueError, match="norm="):
            qs.prove_equal(Quaternion(a, b, c, d, norm=1), Quaternion(a, b, c, d))

    def test_bad_input(self):
        with pytest.raises(TypeError, match="Constraint or AngleRange"):
            qs.prove_zero(x, ["x > 0"])
        with pytest.raises(TypeError, match="expected a sympy expression"):
            qs.prove_zero("x")
        with pytest.raises(ValueError, match="no components"):
            qs.prove_zero([])
        with pytest.raises(ValueError, match="no components"):
            qs.prove_zero(sp.Matrix(0, 1, []))


def test_a_claim_that_sympy_already_reduced_to_zero_is_trivial_not_proven():
    proof = qs.prove_equal(sp.sin(t), sp.sin(t))
    assert proof.verdict == "TRIVIAL" and not proof and repr(proof).startswith("TRIVIAL: ")
    assert "nothing was checked" in repr(proof)
    proof = qs.prove_equal(sp.sin(2 * t), 2 * sp.sin(t) * sp.cos(t))
    assert proof.verdict == "PROVEN" and "nothing was checked" not in repr(proof)


def test_the_assumptions_a_proof_uses_are_printed():
    u, v = sp.symbols("u v", real=True)
    F = sp.Function("F", real=True)
    proof = qs.prove_equal(sp.Derivative(F(u, v), u, v), sp.Derivative(F(u, v), v, u))
    assert proof and "F is C² (assumed: its mixed partial derivatives commute)" in repr(proof)
    r, n = sp.Symbol("r", positive=True), sp.Symbol("n", even=True)
    proof = qs.prove_equal(sp.sqrt(r**2 * sp.sin(u) ** 2 + r**2 * sp.cos(u) ** 2), r)
    assert proof and "r > 0 (declared)" in repr(proof)
    assert "n even (declared)" in repr(qs.prove_equal(n * (n + 1), n**2 + n))


@pytest.mark.parametrize("flags", [{"polar": True}, {"extended_positive": True}, {"zero": True},
                                   {"commutative": True, "prime": True}])
def test_assumptions_the_kernel_cannot_state_are_refused_with_their_name(flags):
    z = sp.Symbol("z", **flags)
    with pytest.raises(ValueError, match=next(k for k in flags if k != "commutative")):
        qs.prove_equal(sp.Abs(z) + x, z + x)
