"""The circular blend's end conditions and key conventions: end_condition, shortest_path, scalar_first."""

import numpy as np
import pytest
import sympy

import quatsym as qs
from quatsym import numeric as qn
from quatsym.blend import END_CONDITIONS, CircularBlend, _phantom_circle
from quatsym.interpolation import _double

#: float evaluation agrees with independent float computations to this.
BLEND_PRECISION = 1e-12
h = sympy.Rational(1, 2)
EXACT_KEYS = [
    (1, 0, 0, 0),
    (h, h, h, h),
    (0, 1, 0, 0),
    (sympy.Rational(2, 3), sympy.Rational(1, 3), sympy.Rational(2, 3), 0),
    (0, 0, sympy.Rational(3, 5), sympy.Rational(4, 5)),
]


def walk(n, seed, step=(0.3, 1.3)):
    """n keys of a random walk on S³ (rotation steps in ``step`` rad), sign-consistent."""
    rng = np.random.default_rng(seed)
    keys = [qn.random_unit_quaternions(1, seed=seed)[0]]
    for _ in range(n - 1):
        v = rng.standard_normal(3)
        v *= rng.uniform(*step) / (2 * np.linalg.norm(v))
        keys.append(qn.multiply(keys[-1], qn.exp(v)))
    return np.array(keys)


def one_sided(B, t, side, h=1e-6):
    """Second-order one-sided difference quotient of B at t (side = -1: from the left)."""
    return -side * (3 * B(t) - 4 * B(t + side * h) + B(t + 2 * side * h)) / (2 * h)


# ----------------------------------------------------------------- end conditions


@pytest.mark.parametrize("end_condition", END_CONDITIONS)
@pytest.mark.parametrize("parametrization", ["linear", "c1"])
def test_every_end_condition_interpolates_and_stays_on_s3(end_condition, parametrization):
    keys = walk(6, seed=1)
    B = CircularBlend(keys, parametrization=parametrization, end_condition=end_condition)
    t = np.linspace(0, 5, 1001)
    assert np.allclose(B(np.arange(6.0)), keys, atol=BLEND_PRECISION)
    assert np.abs(np.linalg.norm(B(t), axis=1) - 1).max() < BLEND_PRECISION


@pytest.mark.parametrize("end_condition", END_CONDITIONS)
@pytest.mark.parametrize("parametrization", ["linear", "c1"])
def test_end_conditions_change_only_the_end_segments(end_condition, parametrization):
    keys = walk(7, seed=2)
    B = CircularBlend(keys, parametrization=parametrization)
    E = CircularBlend(keys, parametrization=parametrization, end_condition=end_condition)
    interior = np.linspace(1, 5, 401)[:-1]  # t = 5 is on the last segment
    assert np.array_equal(E(interior), B(interior))
    assert np.array_equal(E.derivative(interior), B.derivative(interior))


def test_reflect_blends_the_phantom_great_circle_arc_with_the_first_and_last_circle():
    keys = walk(5, seed=3)
    B = CircularBlend(keys, end_condition="reflect")
    s = np.linspace(0, 1, 11)
    first, last = B.circles[0], B.circles[-1]
    expected_first = qn.slerp(qn.slerp(keys[0], keys[1], s), first.at(s * first.beta), s)
    expected_last = qn.slerp(last.at((1 - s) * last.beta + s * last.theta), qn.slerp(keys[3], keys[4], s), s)
    assert np.allclose(B(s), expected_first, atol=BLEND_PRECISION)
    assert np.allclose(B(3 + s), expected_last, atol=BLEND_PRECISION)


def test_slerp_end_segments_are_slerp():
    keys = walk(5, seed=4)
    for parametrization in ("linear", "c1"):
        B = CircularBlend(keys, parametrization=parametrization, end_condition="slerp")
        s = np.linspace(0, 1, 11)
        assert np.allclose(B(s), qn.slerp(keys[0], keys[1], s), atol=BLEND_PRECISION)
        assert np.allclose(B(3 + s), qn.slerp(keys[3], keys[4], s), atol=BLEND_PRECISION)


def test_phantom_circles_pass_through_the_reflected_keys():
    """The circle before k₀ runs k₋₁ = Double(k₁, k₀) → k₀ → k₁; the one after kₙ₋₂ → kₙ₋₁ → kₙ."""
    keys = walk(4, seed=5)
    for (p, q), first, phantom in (
        ((keys[0], keys[1]), True, _double(keys[1], keys[0])),
        ((keys[2], keys[3]), False, _double(keys[2], keys[3])),
    ):
        cuv, beta, theta = _phantom_circle(p, q, first)
        tau = np.array([0.0, beta, theta])[:, None]
        on_circle = cuv[0] + np.cos(tau) * cuv[1] + np.sin(tau) * cuv[2]
        points = [phantom, p, q] if first else [p, q, phantom]
        assert np.allclose(on_circle, points, atol=BLEND_PRECISION)
        assert abs(theta - 2 * beta) < 1e-15 and np.allclose(cuv[0], 0)
        # the circle construction on the same three points agrees (a great circle, β = θ/2)
        ref = qs.circle_through(*points)
        assert np.allclose(ref.center, 0, atol=1e-12) and abs(ref.theta - theta) < 1e-12


@pytest.mark.parametrize("end_condition", ["circle", "reflect"])
@pytest.mark.parametrize("parametrization", ["linear", "c1"])
def test_circle_and_reflect_are_g1_and_c1_with_the_c1_parametrization(end_condition, parametrization):
    keys = walk(6, seed=0)
    B = CircularBlend(keys, parametrization=parametrization, end_condition=end_condition)
    assert not B.fallbacks  # generic keys: the circles of the method everywhere
    for i in range(1, 5):
        left, right = one_sided(B, float(i), -1), B.derivative(float(i))
        cos = np.dot(left, right) / np.linalg.norm(left) / np.linalg.norm(right)
        assert cos > 1 - 1e-10
        if parametrization == "c1":
            assert np.allclose(left, right, atol=1e-6)


def test_slerp_ends_are_not_g1_at_the_second_and_last_but_one_key():
    keys = walk(6, seed=7)
    B = CircularBlend(keys, end_condition="slerp")
    for i, g1 in ((1, False), (2, True), (3, True), (4, False)):
        left, right = one_sided(B, float(i), -1), B.derivative(float(i))
        angle = np.arccos(np.clip(np.dot(left, right) / np.linalg.norm(left) / np.linalg.norm(right), -1, 1))
        assert (angle < 1e-5) == g1, (i, angle)


@pytest.mark.parametrize("end_condition", END_CONDITIONS)
def test_derivative_matches_finite_differences_on_every_segment(end_condition):
    B = CircularBlend(walk(5, seed=8), parametrization="c1", end_condition=end_condition)
    t = np.linspace(0.01, 3.99, 57)
    d = 1e-6
    assert np.allclose(B.derivative(t), (B(t + d) - B(t - d)) / (2 * d), atol=1e-7)


@pytest.mark.parametrize("end_condition", END_CONDITIONS)
def test_end_conditions_are_left_and_right_equivariant(end_condition):
    keys, r = walk(5, seed=9), qn.random_unit_quaternions(1, seed=99)[0]
    B = CircularBlend(keys, end_condition=end_condition)
    t = np.linspace(0, 4, 81)
    assert np.allclose(CircularBlend(qn.multiply(r, keys), end_condition=end_condition)(t),
                       qn.multiply(r, B(t)), atol=BLEND_PRECISION)
    assert np.allclose(CircularBlend(qn.multiply(keys, r), end_condition=end_condition)(t),
                       qn.multiply(B(t), r), atol=BLEND_PRECISION)


@pytest.mark.parametrize("end_condition", END_CONDITIONS)
def test_two_keys_are_slerp_for_every_end_condition(end_condition):
    keys, s = walk(2, seed=10), np.linspace(0, 1, 7)
    assert np.allclose(CircularBlend(keys, end_condition=end_condition)(s), qn.slerp(keys[0], keys[1], s), atol=0)


@pytest.mark.parametrize("end_condition", END_CONDITIONS)
def test_exact_segments_agree_with_float_evaluation_for_every_end_condition(end_condition):
    B = CircularBlend(EXACT_KEYS, end_condition=end_condition)
    s = sympy.Symbol("s", real=True)
    ss = np.array([0.1, 0.25, 2 / 3, 0.9])
    for i in (0, 3):  # the end segments
        f = sympy.lambdify(s, list(qs.components(B.segment_expr(i, s))), "numpy")
        val = np.array([np.broadcast_to(c, ss.shape) for c in f(ss)]).T
        assert np.allclose(val, B(i + ss), atol=BLEND_PRECISION)
        for arc in B.segment_arcs(i, s):  # each arc runs from key i to key i + 1, exactly
            for sv, key in ((0, EXACT_KEYS[i]), (1, EXACT_KEYS[i + 1])):
                end = qs.Quaternion(*[sympy.simplify(c.subs(s, sv)) for c in qs.components(arc)])
                assert end == qs.as_quaternion(key)


def test_unknown_end_condition():
    match = r"unknown end_condition 'mirror'; choose one of \['circle', 'reflect', 'slerp'\]"
    with pytest.raises(ValueError, match=match):
        CircularBlend(walk(4, seed=11), end_condition="mirror")


def test_repr_names_a_non_default_end_condition():
    keys = walk(4, seed=12)
    assert repr(CircularBlend(keys)) == "CircularBlend(n=4, parametrization='linear')"
    assert repr(CircularBlend(keys, parametrization="c1", end_condition="reflect")) == (
        "CircularBlend(n=4, parametrization='c1', end_condition='reflect')")


# ----------------------------------------------------------------- signs


@pytest.mark.parametrize("i", [0, 2, 3])
def test_consecutive_keys_that_are_the_same_rotation_are_refused_naming_them(i):
    keys = walk(5, seed=13)
    keys[i + 1] = -keys[i]
    match = rf"keys\[{i}\] and keys\[{i + 1}\] are antipodal \(keys\[{i + 1}\] = -keys\[{i}\].*the same rotation"
    with pytest.raises(ValueError, match=match):
        CircularBlend(keys)
    # with shortest_path=True they become a repeated key: a hold (a pause), or refused on request
    held = CircularBlend(keys, shortest_path=True)
    assert "hold" in {f.reason for f in held.fallbacks}
    with pytest.raises(ValueError, match="a hold"):
        CircularBlend(keys, shortest_path=True, hold="raise")


def test_exact_antipodal_neighbours_are_refused():
    with pytest.raises(ValueError, match=r"keys\[1\] and keys\[2\] are antipodal"):
        CircularBlend([(1, 0, 0, 0), (h, h, h, h), (-h, -h, -h, -h)])


def test_keys_are_taken_as_given_on_s3():
    keys = walk(6, seed=14)
    flipped = keys.copy()
    flipped[3] *= -1
    t = np.linspace(0, 5, 201)
    moved = qs.distance_up_to_sign(CircularBlend(flipped)(t), CircularBlend(keys)(t)).max()
    assert moved > 0.1  # another curve through the same rotations


@pytest.mark.parametrize("parametrization", ["linear", "c1"])
def test_shortest_path_flips_signs_like_sign_consistent(parametrization):
    keys = walk(6, seed=15)
    signs = np.array([1, -1, -1, 1, -1, 1.0])
    B = CircularBlend(keys * signs[:, None], parametrization=parametrization, shortest_path=True)
    t = np.linspace(0, 5, 201)
    assert np.array_equal(B.keys, keys)
    assert np.allclose(B(t), CircularBlend(keys, parametrization=parametrization)(t), atol=0)
    assert B.shortest_path and not CircularBlend(keys).shortest_path


def test_shortest_path_on_exact_keys_flips_exactly():
    keys = [(1, 0, 0, 0), (-h, -h, -h, -h), (0, 1, 0, 0)]
    B = CircularBlend(keys, shortest_path=True)
    assert B.exact_keys[1] == qs.Quaternion(h, h, h, h)
    assert np.allclose(B.keys[1], [0.5, 0.5, 0.5, 0.5])
    assert B.segment_expr(0, 1) == qs.Quaternion(h, h, h, h)


def test_scalar_last_keys_give_the_same_curve():
    keys = walk(5, seed=16)
    t = np.linspace(0, 4, 101)
    B = CircularBlend(np.roll(keys, -1, axis=1), scalar_first=False)
    assert np.array_equal(B.keys, keys) and np.array_equal(B(t), CircularBlend(keys)(t))


def test_scalar_last_exact_keys_are_reordered():
    last = [(c[1], c[2], c[3], c[0]) for c in EXACT_KEYS]
    B = CircularBlend(last, scalar_first=False)
    assert B.exact_keys == tuple(qs.Quaternion(*c) for c in EXACT_KEYS)


def test_scalar_last_sympy_quaternions_are_a_type_error():
    with pytest.raises(TypeError, match="scalar_first=False declares rows"):
        CircularBlend([qs.Quaternion(*c) for c in EXACT_KEYS], scalar_first=False)
    with pytest.raises(TypeError, match="scalar_first=False declares rows"):
        CircularBlend([qs.Quaternion(*c).evalf() for c in EXACT_KEYS], scalar_first=False)


def test_scalar_last_shape_error_says_scalar_last():
    with pytest.raises(ValueError, match=r"keys must have shape \(n, 4\) \(scalar last\)"):
        CircularBlend(np.zeros((3, 3)), scalar_first=False)


@pytest.mark.parametrize(
    "keys, error, message",
    [
        ([1, 0, 0, 0], ValueError, r"keys\[0\] has shape \(\)"),
        (np.array([[[1, 0, 0, 0]], [[0, 1, 0, 0]]]), ValueError, r"keys\[0\] has shape \(1, 4\)"),
        (1, TypeError, "keys must be an \\(n, 4\\) array of unit quaternions"),
        ([(sympy.I, 0, 0, 0), (0, 1, 0, 0)], TypeError, "non-real component"),
    ],
)
def test_exact_keys_of_the_wrong_shape_or_kind_are_refused_by_name(keys, error, message):
    with pytest.raises(error, match=message):
        CircularBlend(keys)


@pytest.mark.parametrize("s", [np.nan, 0.5, None, np.array([0.5, 0.6]), "x", sympy.I])
def test_segment_expr_takes_one_real_exact_or_symbolic_s(s):
    for end_condition in END_CONDITIONS:
        B = CircularBlend([(1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0)], end_condition=end_condition)
        with pytest.raises(TypeError):
            B.segment_expr(0, s)
