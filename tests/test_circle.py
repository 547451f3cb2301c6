"""Tests of quatsym.circle: the circle through three unit quaternions."""

import numpy as np
import pytest
import sympy
from _circle_examples import DEGENERATE_PRECISION, EXAMPLES, FLOAT_PRECISION, GENERIC, P45, P135, P225, exact_zero
from hypothesis import given, settings
from hypothesis import strategies as st
from sympy.algebras.quaternion import Quaternion

import quatsym as qs
from quatsym import numeric as qn
from quatsym.circle import (
    CIRCLE_TOLERANCE,
    CONDITION_LIMIT,
    Circle,
    CircleCase,
    bisector_center,
    circle_through,
    circumcenter,
    stereographic,
)

t = sympy.Symbol("t", real=True)
h = sympy.Rational(1, 2)
TWO_PI = 2 * sympy.pi

def random_circle(rng, center_norm=None):
    """A random circle of S³: center c (|c| < 1), orthonormal e1, e2 ⊥ c, radius √(1 − |c|²)."""
    c = rng.standard_normal(4)
    c *= (rng.uniform(0, 0.95) if center_norm is None else center_norm) / np.linalg.norm(c)
    basis = np.linalg.qr(np.column_stack([c, rng.standard_normal((4, 3))]))[0]
    e1, e2 = basis[:, 1], basis[:, 2]
    return c, np.sqrt(1 - c @ c), e1, e2


def point(c, r, e1, e2, a):
    return c + r * (np.cos(a) * e1 + np.sin(a) * e2)


def case_of_angles(a1, a2):
    """The case, from the angles 0 < a1 < a2 < 2π of q1, q2 on an oriented circle."""
    if a1 == np.pi:
        return CircleCase.Q1_OPPOSITE
    if a2 == np.pi:
        return CircleCase.Q2_OPPOSITE
    if a1 < np.pi < a2:
        return CircleCase.OPPOSITE_SIDES
    return CircleCase.SAME_SIDE_Q1_NEARER if a2 < np.pi else CircleCase.SAME_SIDE_Q2_NEARER


# --------------------------------------------------------------------------
# exact path: every case, with the expected parameters
# --------------------------------------------------------------------------


@pytest.mark.parametrize("case", list(CircleCase), ids=lambda c: c.name)
def test_every_case_is_reached_exactly(case):
    q0, q1, q2, beta, theta = EXAMPLES[case]
    c = circle_through(q0, q1, q2)
    assert c.case is case
    assert sympy.simplify(c.beta - beta) == 0
    assert sympy.simplify(c.theta - theta) == 0
    assert c.center == Quaternion(h, 0, 0, h)
    assert sympy.simplify(c.radius - sympy.sqrt(2) / 2) == 0


@pytest.mark.parametrize("case", list(CircleCase), ids=lambda c: c.name)
def test_exact_circle_passes_through_the_points(case):
    q0, q1, q2, _, _ = EXAMPLES[case]
    c = circle_through(q0, q1, q2)
    assert exact_zero(c.at(0) - qs.as_quaternion(q0))
    assert exact_zero(c.at(c.beta) - qs.as_quaternion(q1))
    assert exact_zero(c.at(c.theta) - qs.as_quaternion(q2))
    assert (0 < c.beta) and (c.beta < c.theta) and (c.theta <= TWO_PI)
    assert sympy.simplify(qs.dot(c.u, c.v)) == 0
    assert sympy.simplify(qs.norm_squared(c.v) - qs.norm_squared(c.u)) == 0
    assert sympy.simplify(qs.norm_squared(c.u) - c.radius**2) == 0


def test_opposite_cases_exactly():
    c1 = circle_through(*EXAMPLES[CircleCase.Q1_OPPOSITE][:3])
    assert c1.beta == sympy.pi and c1.u == -(c1.at(sympy.pi) - c1.center)
    c2 = circle_through(*EXAMPLES[CircleCase.Q2_OPPOSITE][:3])
    assert c2.theta == sympy.pi
    assert exact_zero(c2.at(sympy.pi) - c2.center + c2.u)


def test_exact_result_has_no_floats():
    c = circle_through(*GENERIC)
    parts = [*qs.components(c.center), *qs.components(c.u), *qs.components(c.v)]
    parts += [c.beta, c.theta, c.radius]
    assert not any(sympy.sympify(p).atoms(sympy.Float) for p in parts)
    assert exact_zero(c.at(c.beta) - qs.as_quaternion(GENERIC[1]))
    assert exact_zero(c.at(c.theta) - qs.as_quaternion(GENERIC[2]))


def test_exact_circle_lies_on_s3_symbolically_in_t():
    c = circle_through(*GENERIC)
    proof = qs.prove_zero(qs.norm_squared(c.at(t)) - 1, claim="|C(t)|² = 1")
    assert proof.holds


def test_generic_center_is_not_zero_and_agrees_with_circumcenter():
    c = circle_through(*GENERIC)
    assert not exact_zero(c.center)
    assert exact_zero(c.center - circumcenter(*GENERIC))
    assert exact_zero(bisector_center(*GENERIC) - c.center)


def test_algebraic_input_stays_exact():
    s2 = sympy.sqrt(2) / 2
    c = circle_through((s2, s2, 0, 0), (s2, 0, s2, 0), (s2, 0, 0, s2))
    assert not sympy.sympify(c.beta).atoms(sympy.Float)
    assert exact_zero(c.at(c.theta) - Quaternion(s2, 0, 0, s2))
    assert exact_zero(c.center - circumcenter((s2, s2, 0, 0), (s2, 0, s2, 0), (s2, 0, 0, s2)))


def test_great_circle_is_valid():
    c = circle_through((1, 0, 0, 0), (0, 1, 0, 0), (-1, 0, 0, 0))
    assert c.center == Quaternion(0, 0, 0, 0) and c.radius == 1
    assert c.case is CircleCase.Q2_OPPOSITE and c.theta == sympy.pi


# --------------------------------------------------------------------------
# the homework's slips, as computations
# --------------------------------------------------------------------------


def test_homework_v_equals_w2_is_wrong_in_same_side_q2_nearer():
    # Homework: "w1 = w2 and |q0 − q1| > |q0 − q2|: v = w2, θ = 2π − α".  With v = w2
    # the point C(2π − α) is the mirror image of q2; the rule needs v = −w2.
    q0, q1, q2, _, _ = EXAMPLES[CircleCase.SAME_SIDE_Q2_NEARER]
    c = circle_through(q0, q1, q2)
    u2 = qs.as_quaternion(q2) - c.center
    p2 = u2 - c.u * (qs.dot(u2, c.u) / qs.norm_squared(c.u))
    w2 = p2 * (c.radius / sympy.sqrt(qs.norm_squared(p2)))
    alpha = qs.angle(c.u, u2)
    homework = c.center + c.u * sympy.cos(TWO_PI - alpha) + w2 * sympy.sin(TWO_PI - alpha)
    assert not exact_zero(homework - qs.as_quaternion(q2))
    assert exact_zero(c.v + w2)  # the corrected rule: v = −w2
    assert exact_zero(c.at(TWO_PI - alpha) - qs.as_quaternion(q2))


def test_homework_alpha_is_not_theta_in_general():
    # Step 3 reparametrizes C1 over [β, α]; C1(α) = q2 fails when θ = 2π − α.
    q0, q1, q2, _, _ = EXAMPLES[CircleCase.OPPOSITE_SIDES]
    c = circle_through(q0, q1, q2)
    alpha = qs.angle(c.u, qs.as_quaternion(q2) - c.center)
    assert not exact_zero(c.at(alpha) - qs.as_quaternion(q2))
    assert exact_zero(c.at(c.theta) - qs.as_quaternion(q2))


# --------------------------------------------------------------------------
# float path
# --------------------------------------------------------------------------


@pytest.mark.parametrize("case", list(CircleCase), ids=lambda c: c.name)
def test_exact_and_float_paths_agree(case):
    pts = EXAMPLES[case][:3]
    ce = circle_through(*pts)
    cf = circle_through(*[qs.to_array(qs.as_quaternion(p)) for p in pts])
    assert cf.case is ce.case
    assert abs(cf.beta - float(ce.beta)) < FLOAT_PRECISION
    assert abs(cf.theta - float(ce.theta)) < FLOAT_PRECISION
    for a, b in ((cf.center, ce.center), (cf.u, ce.u), (cf.v, ce.v)):
        assert np.allclose(a, qs.to_array(b), atol=FLOAT_PRECISION, rtol=0)


def test_random_circles_recover_center_beta_theta():
    rng = np.random.default_rng(0)
    seen = set()
    for _ in range(300):
        c, r, e1, e2 = random_circle(rng)
        a1, a2 = np.sort(rng.uniform(0.05, 2 * np.pi - 0.05, 2))
        if a2 - a1 < 0.05:
            continue
        circ = circle_through(*(point(c, r, e1, e2, a) for a in (0.0, a1, a2)))
        assert np.allclose(circ.center, c, atol=FLOAT_PRECISION)
        assert np.allclose(circ.v, r * e2, atol=FLOAT_PRECISION)
        assert abs(circ.beta - a1) < FLOAT_PRECISION and abs(circ.theta - a2) < FLOAT_PRECISION
        assert circ.case is case_of_angles(a1, a2)
        seen.add(circ.case)
    assert seen == {
        CircleCase.OPPOSITE_SIDES,
        CircleCase.SAME_SIDE_Q1_NEARER,
        CircleCase.SAME_SIDE_Q2_NEARER,
    }


@pytest.mark.parametrize("which", ["q1", "q2"])
def test_float_opposite_cases(which):
    rng = np.random.default_rng(1)
    c, r, e1, e2 = random_circle(rng)
    angles = (0.0, np.pi, 4.0) if which == "q1" else (0.0, 2.0, np.pi)
    circ = circle_through(*(point(c, r, e1, e2, a) for a in angles))
    expected = CircleCase.Q1_OPPOSITE if which == "q1" else CircleCase.Q2_OPPOSITE
    assert circ.case is expected
    assert abs(circ.beta - angles[1]) < FLOAT_PRECISION
    assert abs(circ.theta - angles[2]) < FLOAT_PRECISION


def test_cases_agree_with_their_definitions():
    rng = np.random.default_rng(2)
    for _ in range(200):
        c, r, e1, e2 = random_circle(rng)
        a1, a2 = rng.uniform(0.1, 2 * np.pi - 0.1, 2)
        if abs(a1 - a2) < 0.1:
            continue
        q0, q1, q2 = (point(c, r, e1, e2, a) for a in (0.0, a1, a2))
        circ = circle_through(q0, q1, q2)
        u, u1, u2 = q0 - circ.center, q1 - circ.center, q2 - circ.center
        w1 = u1 - (u1 @ u) / (u @ u) * u
        w2 = u2 - (u2 @ u) / (u @ u) * u
        w1 *= r / np.linalg.norm(w1)
        w2 *= r / np.linalg.norm(w2)
        if circ.case is CircleCase.OPPOSITE_SIDES:
            assert np.allclose(w1, -w2) and np.allclose(circ.v, w1)
        else:
            assert np.allclose(w1, w2)
            nearer = np.linalg.norm(q0 - q1) < np.linalg.norm(q0 - q2)
            assert nearer == (circ.case is CircleCase.SAME_SIDE_Q1_NEARER)
            assert np.allclose(circ.v, w1 if nearer else -w2)


def test_left_rotation_equivariance_float():
    rng = np.random.default_rng(3)
    for _ in range(50):
        c, r, e1, e2 = random_circle(rng)
        a1, a2 = np.sort(rng.uniform(0.1, 2 * np.pi - 0.1, 2))
        if a2 - a1 < 0.1:
            continue
        pts = [point(c, r, e1, e2, a) for a in (0.0, a1, a2)]
        rot = qn.random_unit_quaternions(1, seed=int(rng.integers(1 << 30)))[0]
        c0 = circle_through(*pts)
        c1 = circle_through(*(qn.multiply(rot, p) for p in pts))
        assert c1.case is c0.case
        assert np.allclose(c1.center, qn.multiply(rot, c0.center), atol=FLOAT_PRECISION)
        assert np.allclose(c1.v, qn.multiply(rot, c0.v), atol=FLOAT_PRECISION)
        assert abs(c1.beta - c0.beta) < FLOAT_PRECISION
        assert abs(c1.theta - c0.theta) < FLOAT_PRECISION


def test_left_rotation_equivariance_exact():
    rot = Quaternion(sympy.Rational(2, 3), sympy.Rational(1, 3), sympy.Rational(2, 3), 0)
    for case, (q0, q1, q2, _, _) in EXAMPLES.items():
        c0 = circle_through(q0, q1, q2)
        c1 = circle_through(*(rot * qs.as_quaternion(q) for q in (q0, q1, q2)))
        assert c1.case is case
        assert exact_zero(c1.center - rot * c0.center)
        assert exact_zero(c1.v - rot * c0.v)
        assert sympy.simplify(c1.beta - c0.beta) == 0
        assert sympy.simplify(c1.theta - c0.theta) == 0


def test_float_at_is_vectorized_and_on_s3():
    rng = np.random.default_rng(4)
    c, r, e1, e2 = random_circle(rng)
    circ = circle_through(*(point(c, r, e1, e2, a) for a in (0.0, 1.0, 2.5)))
    ts = np.linspace(0, 2 * np.pi, 50)
    pts = circ.at(ts)
    assert pts.shape == (50, 4) and circ.at(0.3).shape == (4,)
    assert np.allclose(np.linalg.norm(pts, axis=1), 1, atol=FLOAT_PRECISION)
    assert np.allclose(pts[7], circ.at(ts[7]))
    vel = circ.velocity(ts)
    fd = (circ.at(ts + 1e-6) - circ.at(ts - 1e-6)) / 2e-6
    assert np.allclose(vel, fd, atol=1e-8)


def test_float_circumcenter_agrees_with_bisector_center():
    rng = np.random.default_rng(5)
    for _ in range(50):
        q = qn.random_unit_quaternions(3, seed=int(rng.integers(1 << 30)))
        assert np.allclose(circumcenter(*q), bisector_center(*q), atol=FLOAT_PRECISION)


def test_accepted_near_degenerate_triples_are_accurate():
    rng = np.random.default_rng(6)
    accepted = refused = 0
    for _ in range(400):
        c, r, e1, e2 = random_circle(rng)
        scale = 10 ** rng.uniform(-6, -1)
        a1, a2 = scale * rng.uniform(0.1, 1), scale * rng.uniform(1.1, 2)
        pts = [point(c, r, e1, e2, a) for a in (0.0, a1, a2)]
        try:
            circ = circle_through(*pts)
        except ValueError as err:
            assert "degenerate triangle" in str(err)
            refused += 1
            continue
        accepted += 1
        assert np.linalg.norm(circ.center - c) <= DEGENERATE_PRECISION * r
        assert abs(circ.beta - a1) <= DEGENERATE_PRECISION * a2
        assert abs(circ.theta - a2) <= DEGENERATE_PRECISION * a2
    assert accepted > 50 and refused > 50  # both branches are exercised


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    a1=st.floats(0.05, 2 * np.pi - 0.1),
    gap=st.floats(0.05, 2 * np.pi),
)
def test_property_random_circle_roundtrip(seed, a1, gap):
    a2 = a1 + gap
    if a2 > 2 * np.pi - 0.05:
        return
    c, r, e1, e2 = random_circle(np.random.default_rng(seed))
    pts = [point(c, r, e1, e2, a) for a in (0.0, a1, a2)]
    circ = circle_through(*pts)
    assert 0 < circ.beta < circ.theta <= 2 * np.pi
    assert np.allclose(circ.at(np.array([0.0, circ.beta, circ.theta])), pts, atol=1e-9)
    assert np.allclose(np.linalg.norm(circ.at(np.linspace(0, 6.3, 20)), axis=1), 1, atol=1e-9)
    assert abs(circ.u @ circ.v) < 1e-9 and abs(np.linalg.norm(circ.v) - circ.radius) < 1e-9


# --------------------------------------------------------------------------
# bad input
# --------------------------------------------------------------------------


def test_coincident_points_exact():
    with pytest.raises(ValueError, match="coincident points: q0 = q2"):
        circle_through(P45, P135, P45)


def test_coincident_points_float():
    q = qn.random_unit_quaternions(2, seed=7)
    with pytest.raises(ValueError, match="coincident points"):
        circle_through(q[0], q[1], q[1] + 1e-12)


def test_non_unit_points():
    with pytest.raises(ValueError, match="q1 must be a unit quaternion"):
        circle_through(P45, (1, 1, 0, 0), P135)
    with pytest.raises(ValueError, match="q2 must be unit quaternions"):
        circle_through(np.array([1.0, 0, 0, 0]), np.array([0.0, 1, 0, 0]), np.array([0, 0, 2.0, 0]))


def test_non_finite_points():
    with pytest.raises(ValueError, match="q0 contains NaN or infinite values"):
        circle_through(np.array([np.nan, 0, 0, 0]), np.array([0.0, 1, 0, 0]), np.array([0, 0, 1.0, 0]))


def test_wrong_shape():
    with pytest.raises(ValueError, match="q1 must have shape"):
        circle_through(np.array([1.0, 0, 0, 0]), np.array([0.0, 1, 0]), np.array([0, 0, 1.0, 0]))
    with pytest.raises(ValueError, match="three single quaternions of shape"):
        circle_through(np.eye(4)[:2], np.eye(4)[1:3], np.eye(4)[2:])
    with pytest.raises(ValueError, match="needs 4 components"):
        circle_through((1, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0))


def test_symbolic_points_are_refused():
    with pytest.raises(ValueError, match="is symbolic"):
        circle_through(qs.symbolic_quaternion("p"), P135, P225)


def test_degenerate_float_triangle_is_refused():
    c, r, e1, e2 = random_circle(np.random.default_rng(8))
    pts = [point(c, r, e1, e2, a) for a in (0.0, 1e-5, 2e-5)]
    with pytest.raises(ValueError, match="degenerate triangle"):
        circle_through(*pts)


def test_tolerances_are_stated():
    assert CIRCLE_TOLERANCE == 1e-9 and CONDITION_LIMIT == 1e10


# --------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------


def test_circle_is_frozen():
    c = circle_through(P45, P135, P225)
    assert isinstance(c, Circle) and c.exact
    with pytest.raises(AttributeError):
        c.beta = 0


def test_case_descriptions_name_the_conditions():
    assert "u1 = -u" in CircleCase.Q1_OPPOSITE.description
    assert "|q0 - q1| > |q0 - q2|" in CircleCase.SAME_SIDE_Q2_NEARER.description


def test_integer_arrays_take_the_exact_path():
    """Integer numpy arrays are exact like integer lists (quatsym.kinds): an exact circle."""
    pts = [np.array(p) for p in ((1, 0, 0, 0), (0, 1, 0, 0), (-1, 0, 0, 0))]
    c = circle_through(*pts)
    assert c.exact and c == circle_through((1, 0, 0, 0), (0, 1, 0, 0), (-1, 0, 0, 0))
    assert not circle_through(*(p.astype(float) for p in pts)).exact
    assert stereographic(np.array([0, 1, 0, 0])) == sympy.Matrix([1, 0, 0])


def test_stereographic_maps_a_circle_to_a_circle():
    rng = np.random.default_rng(9)
    c, r, e1, e2 = random_circle(rng, center_norm=0.5)
    circ = circle_through(*(point(c, r, e1, e2, a) for a in (0.0, 2.0, 4.0)))
    x = stereographic(circ.at(np.linspace(0, 2 * np.pi, 40)))
    # the circle (in R³) through three images contains all the others: same plane, same radius
    a, b, d = x[0], x[13], x[26]
    e1_, e2_ = b - a, d - a
    gram = np.array([[e1_ @ e1_, e1_ @ e2_], [e1_ @ e2_, e2_ @ e2_]])
    coef = np.linalg.solve(gram, [e1_ @ e1_ / 2, e2_ @ e2_ / 2])
    center3 = a + coef[0] * e1_ + coef[1] * e2_
    radii = np.linalg.norm(x - center3, axis=1)
    assert np.allclose(radii, radii[0], rtol=1e-9)
    normal = np.cross(e1_, e2_)
    assert np.allclose((x - a) @ normal, 0, atol=1e-9)


def test_stereographic_exact_and_pole():
    assert stereographic(P45) == sympy.Matrix([sympy.Rational(1, 3)] * 3)
    with pytest.raises(ValueError, match="undefined at q = -1"):
        stereographic((-1, 0, 0, 0))
    with pytest.raises(ValueError, match="undefined at q = -1"):
        stereographic(np.array([[1.0, 0, 0, 0], [-1.0, 0, 0, 0]]))


# --------------------------------------------------------------------------
# bisector_center in symbolic mode (check=False)
# --------------------------------------------------------------------------


def test_bisector_center_check_false_agrees_with_the_checked_path():
    assert exact_zero(bisector_center(*GENERIC, check=False) - bisector_center(*GENERIC))
    rng = np.random.default_rng(10)
    for _ in range(20):
        q = qn.random_unit_quaternions(3, seed=int(rng.integers(1 << 30)))
        assert np.allclose(bisector_center(*q, check=False), circumcenter(*q), atol=FLOAT_PRECISION)


def test_bisector_center_check_false_on_symbolic_points_is_the_center():
    x, y, z = sympy.symbols("x y z", real=True)
    q0, q1, q2 = (0, 0, 0, 0), (x, 0, 0, 0), (y, z, 0, 0)
    c = bisector_center(q0, q1, q2, check=False)
    pts = [qs.as_quaternion(q) for q in (q0, q1, q2)]
    proof = qs.prove_zero(
        [qs.norm_squared(c - pts[0]) - qs.norm_squared(c - pts[1]),
         qs.norm_squared(c - pts[0]) - qs.norm_squared(c - pts[2])],
        claim="equidistant",
    )
    assert proof.holds
    assert c.c == 0 and c.d == 0  # in the plane of the three points
    # and the checked mode refuses the same symbolic points
    with pytest.raises(ValueError, match="is symbolic"):
        bisector_center((1, 0, 0, 0), (0, 1, 0, 0), qs.symbolic_quaternion("p"))


def test_bisector_center_check_false_is_not_a_tautology():
    # a wrong center must fail the same equidistance proof
    x, y, z = sympy.symbols("x y z", real=True)
    c = bisector_center((0, 0, 0, 0), (x, 0, 0, 0), (y, z, 0, 0), check=False)
    wrong = c + Quaternion(0, 1, 0, 0)
    proof = qs.prove_zero(qs.norm_squared(wrong) - qs.norm_squared(wrong - Quaternion(y, z, 0, 0)))
    assert not proof.holds


def test_float_v_is_accurate_when_q1_is_nearly_opposite():
    c, r, e1, e2 = random_circle(np.random.default_rng(15))
    for a1, a2 in ((np.pi + 1e-7, 1.0), (np.pi - 1e-7, 4.0), (1.0, np.pi + 1e-7), (np.pi - 1e-7, 2.0)):
        circ = circle_through(*(point(c, r, e1, e2, a) for a in (0.0, a1, a2)))
        v_true = r * e2 if a1 < a2 else -r * e2
        assert np.linalg.norm(circ.v - v_true) < 1e-12
        assert circ.case is case_of_angles(*((a1, a2) if a1 < a2 else (2 * np.pi - a1, 2 * np.pi - a2)))


# --------------------------------------------------------------------------
# bad input types
# --------------------------------------------------------------------------


def test_string_input_is_a_type_error_naming_the_point():
    f = np.array([0.0, 1, 0, 0]), np.array([0.0, 0, 1, 0])
    with pytest.raises(TypeError, match="q0 must be a quaternion .* got the string 'abcd'"):
        circle_through("abcd", *f)
    with pytest.raises(TypeError, match="q0 must be a quaternion .* got the string 'abcd'"):
        circle_through("abcd", (0, 1, 0, 0), (0, 0, 1, 0))
    with pytest.raises(TypeError, match="q2 has the string component 'a'"):
        circle_through((1, 0, 0, 0), (0, 1, 0, 0), ("a", "b", "c", "d"))
    with pytest.raises(TypeError, match="q1 has the string component"):
        circle_through(np.array([1.0, 0, 0, 0]), np.array(["0", "1", "0", "0"]), np.array([0.0, 0, 1, 0]))


def test_bool_input_is_a_type_error():
    with pytest.raises(TypeError, match="q0 has the bool component True: bools are not coordinates"):
        circle_through((True, False, False, False), (0, 1, 0, 0), (0, 0, 1, 0))
    with pytest.raises(TypeError, match="q1 has bool components: bools are not coordinates"):
        circle_through((1, 0, 0, 0), np.array([False, True, False, False]), (0, 0, 1, 0))
    with pytest.raises(TypeError, match="q0 has the bool component True"):
        circle_through(Quaternion(True, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0))
    with pytest.raises(TypeError, match="q2 has the bool component"):
        bisector_center((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, True, 0), check=False)
    with pytest.raises(TypeError, match="q0 must be a quaternion"):
        circumcenter("abcd", (0, 1, 0, 0), (0, 0, 1, 0))


def test_circle_working_matches_the_circle_and_the_homework_steps():
    h = sympy.Rational(1, 2)
    q0, q1, q2 = (h, h, h, h), (h, -h, -h, h), (h, -h, h, h)  # q1 opposite q0
    W = qs.circle_working(q0, q1, q2)
    C = qs.circle_through(q0, q1, q2)
    assert (W.case, W.center, W.v, W.beta, W.theta) == (C.case, C.center, C.v, C.beta, C.theta)
    assert W.w1 is None and W.w2 is not None and W.lam == 0 and W.alpha1 == sympy.pi
    assert qs.dot(W.d2, W.q1 - W.q0) == 0 and qs.dot(W.d1, W.q2 - W.q1) == 0
    assert W.M1 + W.d2 * W.lam == W.center and qs.norm_squared(W.w2) == qs.norm_squared(W.u)
    text = W.markdown()
    assert text.startswith("**Case $u_1 = -u$**") and "undefined ($u_k = -u$)" in text
    shown = W._repr_latex_()  # what a notebook displays
    assert shown == W.latex() and shown.startswith("$$\\begin{array}") and shown.endswith("\\end{array}$$")
    assert "\\text{undefined: } u_k = -u" in shown and "u_1 = -u" in shown


def test_circle_working_is_exact_only():
    with pytest.raises(ValueError, match="exact"):
        qs.circle_working(np.array([1.0, 0, 0, 0]), np.array([0.0, 1, 0, 0]), np.array([0.0, 0, 1, 0]))
    with pytest.raises(ValueError, match="coincident"):
        qs.circle_working((1, 0, 0, 0), (1, 0, 0, 0), (0, 1, 0, 0))
