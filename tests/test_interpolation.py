"""Tests for quatsym.interpolation: exact slerp; the float curves SlerpChain, Squad, BezierS3."""

import numpy as np
import pytest
import sympy
from _exact_points import floats, rational_unit_quaternions
from hypothesis import given, settings
from hypothesis import strategies as st

import quatsym as qs
from quatsym import numeric
from quatsym.interop import sign_consistent
from quatsym.interpolation import (
    BezierS3,
    KnotContinuity,
    SlerpChain,
    Squad,
    as_keys,
    as_parameter,
    body_angular_velocity,
    knot_continuity,
    shortest_path_keys,
)

t = sympy.Symbol("t", real=True)

#: float error of a few slerps in a row
curve_precision = 1e-12
#: what the second-order finite differences of knot_continuity resolve (h = 1e-4)
c1_tolerance = 1e-5

CURVES = [SlerpChain, Squad, BezierS3]
SMOOTH = [Squad, BezierS3]


# --------------------------------------------------------------------------
# exact slerp (quatsym.interpolation.slerp / slerp_shortest)
# --------------------------------------------------------------------------


def test_exact_slerp_endpoints_are_p_and_q():
    p = qs.Quaternion(sympy.Rational(1, 2), sympy.Rational(1, 2), sympy.Rational(1, 2),
                      sympy.Rational(1, 2))
    q = qs.Quaternion(0, 0, 1, 0)
    assert qs.slerp(p, q, 0) == p
    assert all(sympy.simplify(a - b) == 0 for a, b in zip(qs.components(qs.slerp(p, q, 1)),
                                                          qs.components(q), strict=True))


def test_exact_slerp_symbolic_t_is_the_great_circle():
    s = qs.slerp((1, 0, 0, 0), (0, 0, 0, 1), t)
    assert qs.components(s) == (sympy.cos(sympy.pi * t / 2), 0, 0, sympy.sin(sympy.pi * t / 2))


def test_exact_slerp_is_left_equivariant():
    r = qs.Quaternion(0, 0, 1, 0)
    p, q = qs.Quaternion(1, 0, 0, 0), qs.Quaternion(0, 1, 0, 0)
    lhs = r * qs.slerp(p, q, t)
    rhs = qs.slerp(r * p, r * q, t)
    assert all(sympy.simplify(a - b) == 0 for a, b in zip(qs.components(lhs), qs.components(rhs),
                                                          strict=True))


def test_exact_slerp_agrees_with_numeric_slerp():
    for p, q in zip(*[iter(rational_unit_quaternions(10, seed=5))] * 2, strict=True):
        exact = floats(qs.slerp(p, q, sympy.Rational(1, 3)))
        assert np.allclose(exact, numeric.slerp(floats(p), floats(q), 1 / 3), atol=curve_precision)


def test_exact_slerp_antipodal_needs_an_axis():
    with pytest.raises(ValueError, match="not unique"):
        qs.slerp((1, 0, 0, 0), (-1, 0, 0, 0), sympy.Rational(1, 2))
    half = qs.slerp((1, 0, 0, 0), (-1, 0, 0, 0), sympy.Rational(1, 2), axis=(0, 0, 1))
    assert half == qs.Quaternion(0, 0, 0, 1)


def test_exact_slerp_rejects_non_unit():
    with pytest.raises(ValueError, match="unit quaternion"):
        qs.slerp((1, 1, 0, 0), (1, 0, 0, 0), t)


def test_slerp_shortest_takes_the_nearer_sign():
    assert qs.slerp_shortest((1, 0, 0, 0), (-1, 0, 0, 0), 1) == qs.Quaternion(1, 0, 0, 0)
    with pytest.raises(ValueError, match="numeric"):
        qs.slerp_shortest(qs.symbolic_quaternion("p"), (1, 0, 0, 0), t)


# --------------------------------------------------------------------------
# hypothesis strategies
# --------------------------------------------------------------------------

_component = st.floats(-1, 1, allow_nan=False, allow_infinity=False)
_raw = st.tuples(_component, _component, _component, _component).filter(
    lambda c: np.linalg.norm(c) > 0.2
)
unit_quaternion = _raw.map(lambda c: np.asarray(c) / np.linalg.norm(c))


_small = st.floats(-0.4, 0.4, allow_nan=False, allow_infinity=False)
_log = st.tuples(_small, _small, _small)


@st.composite
def key_sequences(draw, min_keys=2, max_keys=6):
    """Keys r·exp(vᵢ) with |vᵢ| < 0.7: all within 0.7 rad of a random r on S³.

    Consecutive keys are then less than 80° apart, away from the degenerate
    (antipodal) cases of Slerp and of Shoemake's Bisect.
    """
    r = draw(unit_quaternion)
    v = np.array(draw(st.lists(_log, min_size=min_keys, max_size=max_keys)))
    return numeric.multiply(r, numeric.exp(v))


# --------------------------------------------------------------------------
# the curves: properties
# --------------------------------------------------------------------------


@pytest.mark.parametrize("Curve", CURVES)
@settings(max_examples=40, deadline=None)
@given(keys=key_sequences(), u=st.lists(st.floats(0, 1), min_size=1, max_size=8))
def test_curve_stays_on_s3(Curve, keys, u):
    curve = Curve(keys)
    q = curve(np.asarray(u) * (len(keys) - 1))
    assert np.abs(np.linalg.norm(q, axis=1) - 1).max() < curve_precision


@pytest.mark.parametrize("Curve", CURVES)
@settings(max_examples=40, deadline=None)
@given(keys=key_sequences())
def test_curve_interpolates_the_keys(Curve, keys):
    curve = Curve(keys)
    assert np.abs(curve(np.arange(len(keys), dtype=float)) - keys).max() < curve_precision


@pytest.mark.parametrize("Curve", CURVES)
@settings(max_examples=30, deadline=None)
@given(keys=key_sequences(), r=unit_quaternion, u=st.floats(0, 1))
def test_curve_is_left_and_right_equivariant(Curve, keys, r, u):
    s = u * (len(keys) - 1)
    q = Curve(keys)(s)
    assert np.abs(Curve(numeric.multiply(r, keys))(s) - numeric.multiply(r, q)).max() < 1e-10
    assert np.abs(Curve(numeric.multiply(keys, r))(s) - numeric.multiply(q, r)).max() < 1e-10


@pytest.mark.parametrize("Curve", CURVES)
@settings(max_examples=30, deadline=None)
@given(keys=key_sequences(), u=st.floats(0, 1))
def test_curve_reversed_keys_give_the_reversed_curve(Curve, keys, u):
    s = u * (len(keys) - 1)
    forward = Curve(keys)(s)
    backward = Curve(keys[::-1])(len(keys) - 1 - s)
    assert np.abs(forward - backward).max() < 1e-10


@pytest.mark.parametrize("Curve", SMOOTH)
@settings(max_examples=30, deadline=None)
@given(p=unit_quaternion, q=unit_quaternion, u=st.lists(st.floats(0, 1), min_size=1, max_size=5))
def test_two_keys_give_slerp(Curve, p, q, u):
    keys = sign_consistent([p, q])
    s = np.asarray(u)
    assert np.abs(Curve(keys)(s) - numeric.slerp(keys[0], keys[1], s)).max() < 1e-10


def test_slerp_chain_is_numeric_slerp_on_each_segment():
    keys = numeric.random_unit_quaternions(5, seed=2)
    s = np.linspace(0, 1, 7)
    curve = SlerpChain(keys)
    for i in range(4):
        assert np.abs(curve(i + s) - numeric.slerp(keys[i], keys[i + 1], s)).max() < 1e-14


def test_curves_take_keys_as_given_on_s3():
    """No curve flips a key to -q (that would change the path on S³)."""
    keys = np.array([[1.0, 0, 0, 0], [-0.6, 0.8, 0, 0], [0, 0, 1.0, 0]])
    for Curve in CURVES:
        assert np.allclose(Curve(keys)(1.0), keys[1], atol=curve_precision)


def test_squad_inner_points_follow_shoemake():
    keys = numeric.random_unit_quaternions(4, seed=7)
    squad = Squad(keys)
    i = 1
    qi = keys[i]
    qinv = numeric.conjugate(qi)
    step = numeric.log(numeric.multiply(qinv, keys[i + 1])) + numeric.log(
        numeric.multiply(qinv, keys[i - 1])
    )
    assert np.allclose(squad.inner[i], numeric.multiply(qi, numeric.exp(-step / 4)))
    assert np.array_equal(squad.inner[0], keys[0]) and np.array_equal(squad.inner[-1], keys[-1])


def test_bezier_control_points_straddle_each_key_on_one_great_circle():
    keys = sign_consistent(numeric.random_unit_quaternions(5, seed=11))
    bez = BezierS3(keys)
    # q_i is the arc midpoint of b_i and a_i: Bisect(a_i, b_i) = q_i
    mid = (bez.a[1:-1] + bez.b[1:-1])
    mid /= np.linalg.norm(mid, axis=1, keepdims=True)
    assert np.allclose(mid, keys[1:-1], atol=curve_precision)
    assert np.allclose(np.linalg.norm(bez.control_points, axis=-1), 1, atol=curve_precision)
    assert bez.control_points.shape == (4, 4, 4)
    # a_0 is one third of the way to q_1
    assert np.allclose(bez.a[0], numeric.slerp(keys[0], keys[1], 1 / 3))


def test_bezier_on_a_great_circle_is_uniform_slerp():
    """Equally spaced keys on one great circle: every control point is on it, the curve is slerp."""
    angles = np.array([0.0, 0.4, 0.8, 1.2])
    keys = np.stack([np.cos(angles), np.sin(angles), 0 * angles, 0 * angles], axis=1)
    s = np.linspace(0, 3, 31)
    expected = np.stack([np.cos(0.4 * s), np.sin(0.4 * s), 0 * s, 0 * s], axis=1)
    assert np.abs(BezierS3(keys)(s) - expected).max() < 1e-12
    assert np.abs(Squad(keys)(s) - expected).max() < 1e-12


# --------------------------------------------------------------------------
# continuity at the knots (finite differences)
# --------------------------------------------------------------------------


def test_angular_velocity_of_a_slerp_segment_is_twice_its_log():
    keys = numeric.random_unit_quaternions(3, seed=4)
    curve = SlerpChain(keys)
    omega = 2 * numeric.log(numeric.multiply(numeric.conjugate(keys[0]), keys[1]))
    for side in ("left", "right", "central"):
        w = body_angular_velocity(curve, np.array([0.3, 0.5, 0.7]), side=side)
        assert np.abs(w - omega).max() < 1e-8


def test_angular_velocity_ignores_the_sign_of_q():
    keys = numeric.random_unit_quaternions(3, seed=4)
    w = body_angular_velocity(SlerpChain(keys), 0.5)
    w_neg = body_angular_velocity(SlerpChain(-keys), 0.5)
    assert np.allclose(w, w_neg)


def test_slerp_chain_tangent_jumps_by_the_angle_between_the_arcs():
    keys = sign_consistent(numeric.random_unit_quaternions(5, seed=1))
    k = knot_continuity(SlerpChain(keys), [1.0, 2.0, 3.0])
    assert isinstance(k, KnotContinuity)
    for j, i in enumerate((1, 2, 3)):
        w_in = numeric.log(numeric.multiply(numeric.conjugate(keys[i - 1]), keys[i]))
        w_out = numeric.log(numeric.multiply(numeric.conjugate(keys[i]), keys[i + 1]))
        # on a slerp segment q(s) = q_{i-1} exp(s w_in), the body velocity ω = 2 w_in is constant
        cos = np.dot(w_in, w_out) / np.linalg.norm(w_in) / np.linalg.norm(w_out)
        assert k.tangent_jump[j] == pytest.approx(np.arccos(np.clip(cos, -1, 1)), abs=1e-6)
        ratio = np.linalg.norm(w_out) / np.linalg.norm(w_in)
        assert k.speed_ratio[j] == pytest.approx(ratio, rel=1e-6)
    assert np.all(k.tangent_jump > 0.1)


@pytest.mark.parametrize("Curve", SMOOTH)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_squad_and_bezier_are_c1_but_not_c2(Curve, seed):
    keys = sign_consistent(numeric.random_unit_quaternions(6, seed=seed))
    k = knot_continuity(Curve(keys), np.arange(1.0, 5.0))
    assert np.abs(k.tangent_jump).max() < c1_tolerance
    assert np.abs(k.speed_ratio - 1).max() < c1_tolerance
    assert k.acceleration_jump.max() > 0.1  # the second derivative jumps


def test_knot_continuity_sees_a_smooth_point_as_smooth():
    """At a non-knot of a slerp segment nothing jumps (not even the acceleration)."""
    keys = numeric.random_unit_quaternions(2, seed=9)
    k = knot_continuity(SlerpChain(keys), [0.5])
    assert k.tangent_jump[0] < 1e-7 and abs(k.speed_ratio[0] - 1) < 1e-7
    assert k.acceleration_jump[0] < 1e-4


# --------------------------------------------------------------------------
# calling convention and bad input
# --------------------------------------------------------------------------


@pytest.mark.parametrize("Curve", CURVES)
def test_calling_convention(Curve):
    keys = sign_consistent(numeric.random_unit_quaternions(4, seed=3))
    curve = Curve(keys)
    assert curve(1.5).shape == (4,)
    assert curve(np.float64(1.5)).shape == (4,)
    assert curve([0.0, 1.5, 3.0]).shape == (3, 4)
    assert curve(np.array([])).shape == (0, 4)
    assert curve.domain == (0.0, 3.0)
    assert repr(curve) == f"{Curve.__name__}(4 keys)"
    assert np.array_equal(curve(1.5), curve([1.5])[0])


@pytest.mark.parametrize("Curve", CURVES)
@pytest.mark.parametrize(
    "bad, match",
    [
        (-0.1, r"t must lie in \[0, 3\]"),
        (3.0001, r"t must lie in \[0, 3\]"),
        (np.nan, "NaN or infinite"),
        ([0.5, np.inf], "NaN or infinite"),
        ([[0.5]], "1-D"),
    ],
)
def test_bad_t_raises_value_error(Curve, bad, match):
    curve = Curve(sign_consistent(numeric.random_unit_quaternions(4, seed=3)))
    with pytest.raises(ValueError, match=match):
        curve(bad)


@pytest.mark.parametrize("Curve", CURVES)
def test_non_numeric_t_raises_type_error(Curve):
    curve = Curve(numeric.random_unit_quaternions(3, seed=3))
    with pytest.raises(TypeError, match="t must be a real number"):
        curve("half")


@pytest.mark.parametrize("Curve", CURVES)
@pytest.mark.parametrize(
    "keys, match",
    [
        ([[1, 0, 0, 0]], "at least 2 keys"),
        ([1, 0, 0, 0], r"shape \(n, 4\)"),
        ([[1, 0, 0], [0, 1, 0]], r"shape \(n, 4\)"),
        ([[1, 0, 0, 0], [1, 1, 0, 0]], "not a unit quaternion"),
        ([[1, 0, 0, 0], [np.nan, 0, 0, 0]], "NaN or infinite"),
        ([[1, 0, 0, 0], [-1, 0, 0, 0]], "keys 0 and 1 are antipodal"),
        ([[1, 0, 0, 0], [0, 1, 0, 0], [0, -1, 0, 0]], "keys 1 and 2 are antipodal"),
    ],
)
def test_bad_keys_raise_value_error(Curve, keys, match):
    with pytest.raises(ValueError, match=match):
        Curve(keys)


def test_bezier_rejects_an_undefined_bisection():
    # Double(q0, q1) = 2<q0,q1>q1 - q0 = -q0 for q1 ⟂ q0, and q2 = q0 then makes p + q = 0
    keys = [[1, 0, 0, 0], [0, 1, 0, 0], [1, 0, 0, 0]]
    with pytest.raises(ValueError, match="cannot bisect antipodal points"):
        BezierS3(keys)
    with pytest.raises(ValueError, match=r"= -q\[i\+1\] for i = 1: cannot bisect"):
        BezierS3(keys)


@pytest.mark.parametrize("Curve", CURVES)
def test_shortest_path_flips_signs_first(Curve):
    keys = sign_consistent(numeric.random_unit_quaternions(5, seed=21))
    signs = np.array([1, -1, 1, 1, -1.0])
    t = np.linspace(0, 4, 41)
    curve = Curve(keys * signs[:, None], shortest_path=True)
    assert curve.shortest_path and np.array_equal(curve.keys, keys)
    assert np.array_equal(curve(t), Curve(keys)(t))
    # taken as given without the option: another curve on S³ (slerp chain through -q_1)
    assert not np.allclose(Curve(keys * signs[:, None])(t)[5:15], curve(t)[5:15])


@pytest.mark.parametrize("Curve", CURVES)
def test_shortest_path_makes_q_then_minus_q_a_pause(Curve):
    keys = [[1, 0, 0, 0], [0.6, 0.8, 0, 0], [-0.6, -0.8, 0, 0], [0, 1, 0, 0]]
    with pytest.raises(ValueError, match="keys 1 and 2 are antipodal.*shortest_path=True flips"):
        Curve(keys)
    curve = Curve(keys, shortest_path=True)
    assert np.allclose(curve([1.0, 2.0]), [[0.6, 0.8, 0, 0]] * 2, atol=curve_precision)


@pytest.mark.parametrize("Curve", CURVES)
def test_scalar_last_keys_give_the_same_curve(Curve):
    keys = numeric.random_unit_quaternions(4, seed=22)
    t = np.linspace(0, 3, 31)
    curve = Curve(np.roll(keys, -1, axis=1), scalar_first=False)
    assert np.array_equal(curve.keys, keys) and np.array_equal(curve(t), Curve(keys)(t))


def test_as_keys_scalar_last_and_its_refusals():
    assert np.array_equal(as_keys([[0, 0, 0, 1], [1, 0, 0, 0]], scalar_first=False), [[1, 0, 0, 0], [0, 1, 0, 0]])
    with pytest.raises(ValueError, match=r"shape \(n, 4\) \(scalar last\)"):
        as_keys([[0, 0, 1]], scalar_first=False)
    with pytest.raises(TypeError, match="sympy Quaternions already name their scalar part"):
        as_keys([qs.Quaternion(1, 0, 0, 0), qs.Quaternion(0, 1, 0, 0)], scalar_first=False)


def test_shortest_path_keys_returns_the_signs():
    keys = numeric.random_unit_quaternions(7, seed=23)
    flipped, signs = shortest_path_keys(keys)
    assert np.all(np.sum(flipped[:-1] * flipped[1:], axis=1) >= 0)
    assert set(signs) <= {-1.0, 1.0} and signs[0] == 1
    assert np.array_equal(flipped, keys * signs[:, None])
    assert np.array_equal(flipped, sign_consistent(keys))


def test_keys_may_be_sympy_quaternions():
    keys = [qs.Quaternion(1, 0, 0, 0), qs.Quaternion(0, 0, 1, 0)]
    assert np.allclose(SlerpChain(keys)(1.0), [0, 0, 1, 0])
    assert as_keys(keys).shape == (2, 4)


def test_as_parameter_reports_scalar_input():
    assert as_parameter(1, 0, 2)[1] is True
    assert as_parameter([1], 0, 2)[1] is False


def test_angular_velocity_rejects_bad_options():
    curve = SlerpChain(numeric.random_unit_quaternions(2, seed=1))
    with pytest.raises(ValueError, match="side must be"):
        body_angular_velocity(curve, 0.5, side="up")
    with pytest.raises(ValueError, match="positive finite step"):
        body_angular_velocity(curve, 0.5, h=0.0)
    with pytest.raises(ValueError, match=r"t must lie in \[0, 1\]"):
        body_angular_velocity(curve, 0.0)  # central needs t - h ≥ 0


def test_knot_continuity_speed_ratio_is_nan_after_a_standstill():
    keys = [[1, 0, 0, 0], [1, 0, 0, 0], [0, 1, 0, 0]]
    k = knot_continuity(SlerpChain(keys), [1.0])
    assert np.isnan(k.speed_ratio[0])


# --------------------------------------------------------------------------
# nearly antipodal keys, degenerate Bézier tangents, non-real t
# --------------------------------------------------------------------------


def _nearly_antipodal_keys(gap, seed=5):
    """Three keys whose last two are antipodal up to |q1 + q2| ≈ gap."""
    q = numeric.random_unit_quaternions(2, seed=seed)
    noise = np.random.default_rng(seed).normal(size=4)
    far = -q[1] + gap * noise / np.linalg.norm(noise)
    return np.array([q[0], q[1], far / np.linalg.norm(far)])


@pytest.mark.parametrize("Curve", CURVES)
@pytest.mark.parametrize("gap", [0.0, 1e-14, 1e-10])
def test_nearly_antipodal_keys_are_rejected(Curve, gap):
    keys = _nearly_antipodal_keys(gap)
    assert np.linalg.norm(keys[1] + keys[2]) <= qs.interpolation.ANTIPODAL_TOLERANCE
    with pytest.raises(ValueError, match="keys 1 and 2 are antipodal"):
        Curve(keys)


@pytest.mark.parametrize("Curve", CURVES)
def test_keys_just_beyond_the_antipodal_tolerance_stay_on_s3(Curve):
    keys = _nearly_antipodal_keys(1e-6)
    curve = Curve(keys)
    norms = np.linalg.norm(curve(np.linspace(0, 2, 201)), axis=-1)
    assert np.abs(norms - 1).max() < 1e-6


def test_bezier_rejects_an_undefined_tangent_direction():
    # q2 = q0 and <q0, q1> = -0.6 < 0: Bisect(Double(q0, q1), q2) = -q1
    keys = [[1, 0, 0, 0], [-0.6, 0.8, 0, 0], [1, 0, 0, 0]]
    with pytest.raises(ValueError, match=r"key 1: keys 0 and 2 coincide .* is undefined"):
        BezierS3(keys)
    # the same, a few keys in and off by rounding
    r, a, b = numeric.random_unit_quaternions(3, seed=7)
    b = -b if np.dot(a, b) > 0 else b
    noisy = a + 1e-15
    keys = np.array([r, a, b, noisy / np.linalg.norm(noisy)])
    with pytest.raises(ValueError, match="key 2: keys 1 and 3 coincide"):
        BezierS3(keys)


def test_bezier_returning_to_a_key_on_the_near_side_is_fine():
    # q2 = q0 with <q0, q1> > 0: a1 = q1, the curve stops at key 1 and returns, on S³
    keys = [[1, 0, 0, 0], [0.6, 0.8, 0, 0], [1, 0, 0, 0]]
    curve = BezierS3(keys)
    assert np.allclose(curve.a[1], keys[1])
    norms = np.linalg.norm(curve(np.linspace(0, 2, 101)), axis=-1)
    assert np.abs(norms - 1).max() < curve_precision


@pytest.mark.parametrize("Curve", CURVES)
@pytest.mark.parametrize(
    "bad",
    [None, "0.5", b"0.5", 0.5j, np.complex128(0.5), [0.5, None], [0.5, "1"], np.array([0.5j]),
     [sympy.I]],
)
def test_non_real_t_raises_type_error_naming_t(Curve, bad):
    curve = Curve(sign_consistent(numeric.random_unit_quaternions(3, seed=3)))
    with pytest.raises(TypeError, match="t must be a real number or a 1-D array"):
        curve(bad)


def test_as_parameter_still_takes_sympy_and_integer_numbers():
    a, scalar = as_parameter([sympy.Rational(1, 2), 1, np.int64(0)], 0, 1)
    assert a.tolist() == [0.5, 1.0, 0.0] and scalar is False


def test_exact_slerp_refuses_floats_and_arrays_of_t():
    np_p, np_q = np.array([1.0, 0, 0, 0]), np.array([0.5, 0.5, 0.5, 0.5])
    with pytest.raises(TypeError, match="got a float array for p — use quatsym.numeric.slerp for floats"):
        qs.slerp(np_p, np_q, 0.5)
    P, Q = qs.symbolic_quaternion("p"), qs.symbolic_quaternion("q")
    with pytest.raises(TypeError, match="quatsym.slerp takes one value of t"):
        qs.slerp(P, Q, np.linspace(0, 1, 3))
    with pytest.raises(TypeError, match="use quatsym.numeric.slerp_shortest"):
        qs.slerp_shortest((1, 0, 0, 0), np_q, sympy.Rational(1, 2))
    # the same numbers as exact input work, and integer arrays are exact
    half = sympy.Rational(1, 2)
    assert qs.slerp(np.array([1, 0, 0, 0]), (half, half, half, half), 1) == qs.Quaternion(half, half, half, half)


def test_float_curves_take_sympy_keys_and_refuse_symbolic_ones():
    keys = [qs.Quaternion(1, 0, 0, 0), qs.Quaternion(0, 1, 0, 0)]
    assert np.allclose(SlerpChain(keys)(0.5), numeric.slerp([1, 0, 0, 0], [0, 1, 0, 0], 0.5))
    with pytest.raises(TypeError, match="quatsym.Squad needs numbers, but keys has the symbols"):
        Squad([qs.symbolic_quaternion("p"), keys[1]])


@pytest.mark.parametrize("h", ["a", None, np.array([1e-4, 1e-4]), 1e-4 + 0j, True, -1e-4])
def test_body_angular_velocity_needs_one_positive_real_step(h):
    curve = qs.SlerpChain([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    with pytest.raises(ValueError, match="h must be a positive finite step"):
        qs.interpolation.body_angular_velocity(curve, 0.5, h=h)
