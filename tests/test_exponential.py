"""Tests for quatsym.exponential: exp, log, power, polar (exact and symbolic)."""

import numpy as np
import pytest
import sympy as sp
from _exact_points import floats, rational_parameters, rational_unit_quaternions

import quatsym as qs
from quatsym.algebra import Quaternion

t, s = sp.symbols("t s", real=True)
theta = sp.Symbol("theta", real=True)
phi, psi = sp.symbols("phi psi", real=True)
x, y, z = sp.symbols("x y z", real=True)
q = qs.symbolic_quaternion("q")
ONE = Quaternion(1, 0, 0, 0)


def test_exp_of_zero_is_exactly_one():
    # sympy 1.14's Quaternion(0, 0, 0, 0).exp() is fine, but real quaternions
    # give NaN in .log(); qs.exp(0) must be exactly 1 in every input form.
    assert qs.exp((0, 0, 0)) == ONE
    assert qs.exp(Quaternion(0, 0, 0, 0)) == ONE
    assert qs.exp(0) == ONE


def test_exp_of_real_quaternion_is_real_exponential():
    assert qs.exp(Quaternion(2, 0, 0, 0)) == Quaternion(sp.exp(2), 0, 0, 0)


def test_exp_matches_polar_form_with_spherical_axis():
    v = qs.unit_vector(phi, psi)
    w = Quaternion(0, theta * v.b, theta * v.c, theta * v.d)
    # qs.exp reduces |θv| to |θ| for the unit axis itself: the two agree as expressions (the proof
    # engine calls such a claim TRIVIAL, so it is compared exactly instead) ...
    assert qs.exp(w) == qs.polar(theta, v)
    # ... and that result is unit, a claim the kernel checks (sin² + cos² = 1 twice)
    assert qs.prove_zero(qs.norm_squared(qs.exp(w)) - 1).verdict == "PROVEN"


def test_exp_exact_values():
    assert qs.exp(Quaternion(0, 0, sp.pi, 0)) == Quaternion(-1, 0, 0, 0)
    assert qs.exp((0, 0, sp.pi / 3)) == Quaternion(sp.Rational(1, 2), 0, 0, sp.sqrt(3) / 2)


def test_exp_rejects_non_finite():
    with pytest.raises(ValueError, match="non-finite"):
        qs.exp((sp.nan, 0, 0))


def test_log_of_one_and_minus_one():
    assert qs.log(ONE) == Quaternion(0, 0, 0, 0)
    with pytest.raises(ValueError, match=r"log\(-1\) is not unique"):
        qs.log((-1, 0, 0, 0))
    assert qs.log((-1, 0, 0, 0), axis=(0, 1, 0)) == Quaternion(0, 0, sp.pi, 0)
    with pytest.raises(ValueError, match="axis must be a unit"):
        qs.log((-1, 0, 0, 0), axis=(0, 2, 0))


def test_log_rejects_non_unit_and_non_finite():
    with pytest.raises(ValueError, match="unit quaternion"):
        qs.log((1, 1, 0, 0))
    with pytest.raises(ValueError, match="non-finite"):
        qs.log((sp.oo, 0, 0, 0))
    with pytest.raises(TypeError, match="use quatsym.numeric.log"):
        qs.log((1.1, 0.0, 0.0, 0.0))


def test_log_of_symbolic_real_quaternion_needs_a_sign():
    w = sp.Symbol("w", real=True)
    with pytest.raises(ValueError, match="vector part is zero"):
        qs.log(Quaternion(w, 0, 0, 0))
    assert qs.log(Quaternion(sp.Symbol("w", positive=True), 0, 0, 0)) == Quaternion(0, 0, 0, 0)


def test_log_principal_branch_angle_in_0_pi():
    half = sp.sqrt(2) / 2
    assert qs.log((-half, half, 0, 0)) == Quaternion(0, 3 * sp.pi / 4, 0, 0)
    assert qs.log((half, 0, 0, -half)) == Quaternion(0, 0, 0, -sp.pi / 4)


def test_exp_log_is_identity_for_symbolic_unit_q():
    assert qs.prove_equal(qs.exp(qs.log(q)), q, [qs.unit(q, "q")])


def test_exp_log_identity_needs_unit_assumption():
    assert not qs.prove_equal(qs.exp(qs.log(q)), q)


def test_log_exp_is_identity_below_pi():
    v = qs.unit_vector(phi, psi)
    w = Quaternion(0, theta * v.b, theta * v.c, theta * v.d)
    assert qs.prove_equal(qs.log(qs.exp(w)), w, [qs.AngleRange(theta, 0, sp.pi)])


def test_log_exp_beyond_pi_wraps():
    w = Quaternion(0, 0, 0, 3 * sp.pi / 2)
    assert qs.log(qs.exp(w)) == Quaternion(0, 0, 0, -sp.pi / 2)


def test_power_polar_form():
    v = qs.unit_vector(phi, psi)
    assert qs.prove_equal(
        qs.power(qs.polar(theta, v), t), qs.polar(t * theta, v), [qs.AngleRange(theta, 0, sp.pi)]
    )


def test_power_is_not_provable_without_angle_range():
    v = qs.unit_vector(phi, psi)
    assert not qs.prove_equal(qs.power(qs.polar(theta, v), t), qs.polar(t * theta, v))


def test_power_exact_and_integer():
    i = Quaternion(0, 1, 0, 0)
    assert qs.power(i, 2) == Quaternion(-1, 0, 0, 0)
    assert qs.power(i, sp.Rational(1, 3)) == Quaternion(sp.sqrt(3) / 2, sp.Rational(1, 2), 0, 0)
    assert qs.power((-1, 0, 0, 0), 4) == ONE
    with pytest.raises(ValueError, match="not unique"):
        qs.power((-1, 0, 0, 0), sp.Rational(1, 2))
    assert qs.power((-1, 0, 0, 0), sp.Rational(1, 2), axis=(1, 0, 0)) == i
    assert qs.power(ONE, t) == ONE


def test_power_rejects_non_finite_exponent():
    with pytest.raises(ValueError, match="finite"):
        qs.power((0, 1, 0, 0), sp.oo)


def test_power_matches_numeric_twin():
    from quatsym import numeric as qn

    qqs, ts = rational_unit_quaternions(20, seed=4), rational_parameters(20, seed=3)
    for qq, tt in zip(qqs, ts, strict=True):
        exact = floats(qs.power(qq, tt / 8))
        assert np.allclose(exact, qn.power(floats(qq), float(tt / 8)), atol=1e-12)


def test_polar_checks_numeric_axis():
    with pytest.raises(ValueError, match="v must be a unit"):
        qs.polar(theta, (1, 1, 0))


def test_float_input_is_refused_naming_the_numeric_twin():
    with pytest.raises(TypeError, match="quatsym.exp takes exact or symbolic input; got a float array for w"):
        qs.exp(np.array([0.0, 0.1, 0.0, 0.0]))
    with pytest.raises(TypeError, match="use quatsym.numeric.log for floats"):
        qs.log(np.array([0.6, 0.8, 0, 0]))
    with pytest.raises(TypeError, match="got a sympy Float for t — use quatsym.numeric.power"):
        qs.power((0, 1, 0, 0), sp.Float(0.5))
    with pytest.raises(TypeError, match="quatsym.power takes one value of t"):
        qs.power((0, 1, 0, 0), np.linspace(0, 1, 3))
    with pytest.raises(TypeError, match="use quatsym.numeric.polar"):
        qs.polar(0.5, (0, 0, 1))


def test_exp_takes_quaternions_4_sequences_and_3_vectors():
    half_pi_k = qs.Quaternion(0, 0, 0, 1)
    assert qs.exp(qs.Quaternion(0, 0, 0, sp.pi / 2)) == half_pi_k
    assert qs.exp((0, 0, 0, sp.pi / 2)) == half_pi_k
    assert qs.exp((0, 0, sp.pi / 2)) == half_pi_k
    assert qs.exp(np.array([0, 0, 0])) == qs.Quaternion(1, 0, 0, 0)  # integer arrays are exact
