"""Tests of quatsym.verify.assumptions: constraints and ranges, printed from their expressions."""

import pytest
import sympy as sp

import quatsym as qs
from quatsym.verify.assumptions import equation_text, text

x, y, theta = sp.symbols("x y theta", real=True)
p = qs.symbolic_quaternion("p")


def test_text_is_one_readable_line():
    assert text(x**2 * y - 3 * sp.sin(x) ** 2 / y) == "x²·y − 3·sin(x)²/y"
    assert text(-(x - y) ** 3) == "−(x − y)³"
    assert equation_text(x**2 + y**2 - 1) == "x² + y² = 1" and equation_text(x - y) == "x − y = 0"


def test_constraint_text_is_derived_and_a_label_only_added():
    assert repr(qs.Constraint(x**2 + y**2 - 1)) == "Constraint(x² + y² = 1)"
    assert qs.Constraint(p.a - 1, "|p| = 1").text == "p_w = 1 [|p| = 1]"
    assert qs.unit(p, "p").text == "p_w² + p_x² + p_y² + p_z² = 1 [|p| = 1]"


def test_constraint_refusals():
    with pytest.raises(ValueError, match="Float"):
        qs.Constraint(x - sp.Float(0.25))
    with pytest.raises(ValueError, match="polynomial, without division"):
        qs.Constraint(x - 1 / y)
    with pytest.raises(TypeError, match="sympy expression"):
        qs.Constraint(sp.Matrix([x]))


def test_unit_vector_constraint_needs_a_pure_quaternion():
    with pytest.raises(ValueError, match="scalar part p_w is not 0"):
        qs.unit_vector_constraint(p, "p")
    assert qs.unit_vector_constraint(qs.Quaternion(0, x, y, 0), "v").text == "x² + y² = 1 [|v| = 1]"
    assert qs.unit_vector_constraint((x, y, 0)).expr == x**2 + y**2 - 1


def test_angle_range_bounds_and_labels():
    assert qs.AngleRange(theta, 0, sp.pi).label == "0 ≤ theta ≤ pi"
    assert qs.AngleRange(theta, 0, sp.pi, open_hi=True).label == "0 ≤ theta < pi"
    with pytest.raises(ValueError, match="lo < hi"):
        qs.AngleRange(theta, 1, 0)
    with pytest.raises(ValueError, match="lo < hi"):
        qs.AngleRange(theta, 1, 1, open_lo=True)
    with pytest.raises(TypeError, match="real numbers"):
        qs.AngleRange(theta, 0, y)
    with pytest.raises(ValueError, match="Float"):
        qs.AngleRange(theta, 0, sp.Float(3.14))


def test_angle_range_bounds_are_decided_by_the_kernel():
    # 22/7 > π: the range is empty (decided with an Arb ball), and one equal to [π, π] is allowed when closed
    with pytest.raises(ValueError, match="empty"):
        qs.AngleRange(theta, sp.Rational(22, 7), sp.pi)
    assert qs.AngleRange(theta, sp.pi, sp.pi).label == "pi ≤ theta ≤ pi"
    # an exact zero in disguise cannot be compared with 0: refused, not guessed
    with pytest.raises(ValueError, match="cannot decide"):
        qs.AngleRange(theta, sp.log(4) - 2 * sp.log(2), 0, open_lo=True)
    # atan2(0, x) for x slightly above 0 is 0 (mpmath's interval atan2 said π)
    bound = sp.atan2(0, sp.Rational(355, 113) - sp.pi, evaluate=False)
    with pytest.raises(ValueError, match="empty"):
        qs.AngleRange(theta, 1, bound + sp.Rational(1, 2))


def test_constraints_are_read_by_the_kernel():
    u = sp.Symbol("u", real=True)
    assert qs.Constraint(sp.sign(u) - 1).expr == sp.sign(u) - 1  # sign(u) is an atom: a polynomial in it
    with pytest.raises(ValueError, match="polynomial"):
        qs.Constraint(1 / u - 1)
