"""Tests of quatsym.blend: the circular blending curve."""

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

import quatsym as qs
from quatsym import numeric as qn
from quatsym.blend import PARAMETRIZATIONS, CircularBlend, linear_parametrization

s = sympy.Symbol("s", real=True)
h = sympy.Rational(1, 2)

#: float evaluation agrees with independent float computations to this.
BLEND_PRECISION = 1e-12
#: analytic derivative vs a central difference with step FD_STEP.
FD_STEP = 1e-5
FD_PRECISION = 1e-6

EXACT_KEYS = [
    (h, h, h, h),
    (h, sympy.Rational(1, 10), sympy.Rational(7, 10), h),
    (h, -h, h, h),
    (sympy.Rational(2, 3), sympy.Rational(1, 3), sympy.Rational(2, 3), 0),
    (0, 0, sympy.Rational(3, 5), sympy.Rational(4, 5)),
]


def random_keys(n, seed):
    return qn.random_unit_quaternions(n, seed=seed)


# --------------------------------------------------------------------------
# the defining properties
# --------------------------------------------------------------------------


@pytest.mark.parametrize("n", [2, 3, 4, 9])
def test_passes_through_every_key(n):
    keys = random_keys(n, seed=n)
    B = CircularBlend(keys)
    assert np.allclose(B(np.arange(n, dtype=float)), keys, atol=BLEND_PRECISION)


def test_unit_norm_everywhere():
    B = CircularBlend(random_keys(8, seed=1))
    t = np.linspace(0, 7, 2001)
    assert np.allclose(np.linalg.norm(B(t), axis=1), 1, atol=BLEND_PRECISION)


def test_continuous_across_knots():
    B = CircularBlend(random_keys(7, seed=2))
    knots = np.arange(1, 6, dtype=float)
    eps = 1e-9
    assert np.allclose(B(knots - eps), B(knots + eps), atol=1e-8)


def test_shapes():
    B = CircularBlend(random_keys(5, seed=3))
    assert B(1.5).shape == (4,)
    assert B(np.array([0.0, 1.2, 4.0])).shape == (3, 4)
    assert B(np.array([])).shape == (0, 4)


def test_vectorized_equals_pointwise():
    B = CircularBlend(random_keys(6, seed=4))
    t = np.random.default_rng(0).uniform(0, 5, 40)
    assert np.allclose(B(t), np.array([B(float(x)) for x in t]), atol=0, rtol=0)


def test_interior_segment_is_slerp_of_the_two_arcs():
    keys = random_keys(6, seed=5)
    B = CircularBlend(keys)
    i, ss = 2, np.linspace(0, 1, 11)
    left, right = B.circles[i - 1], B.circles[i]
    a = left.at((1 - ss) * left.beta + ss * left.theta)
    b = right.at(ss * right.beta)
    assert np.allclose(B(i + ss), qn.slerp(a, b, ss), atol=BLEND_PRECISION)
    # both arcs run from key i to key i+1
    assert np.allclose(a[[0, -1]], keys[[i, i + 1]], atol=BLEND_PRECISION)
    assert np.allclose(b[[0, -1]], keys[[i, i + 1]], atol=BLEND_PRECISION)


def test_end_segments_are_single_arcs():
    keys = random_keys(5, seed=6)
    B = CircularBlend(keys)
    ss = np.linspace(0, 1, 9)
    first, last = B.circles[0], B.circles[-1]
    assert np.allclose(B(ss), first.at(ss * first.beta), atol=BLEND_PRECISION)
    assert np.allclose(
        B(3 + ss), last.at((1 - ss) * last.beta + ss * last.theta), atol=BLEND_PRECISION
    )


def test_two_keys_is_slerp():
    keys = random_keys(2, seed=7)
    t = np.linspace(0, 1, 5)
    assert np.allclose(CircularBlend(keys)(t), qn.slerp(keys[0], keys[1], t), atol=0)


def test_circles_are_the_circles_through_consecutive_triples():
    keys = random_keys(6, seed=8)
    B = CircularBlend(keys)
    for j, c in enumerate(B.circles):
        ref = qs.circle_through(*keys[j : j + 3])
        assert c.case is ref.case
        assert np.allclose(c.center, ref.center) and abs(c.theta - ref.theta) < 1e-14


def test_left_rotation_equivariance():
    keys = random_keys(7, seed=9)
    rot = random_keys(1, seed=10)[0]
    B, Br = CircularBlend(keys), CircularBlend(qn.multiply(rot, keys))
    t = np.linspace(0, 6, 301)
    assert np.allclose(Br(t), qn.multiply(rot, B(t)), atol=BLEND_PRECISION)
    assert np.allclose(Br.derivative(t), qn.multiply(rot, B.derivative(t)), atol=1e-10)


def test_antipodal_keys_two_apart_are_fine():
    keys = np.array([[1.0, 0, 0, 0], [0, 0.6, 0.8, 0], [-1.0, 0, 0, 0]])
    B = CircularBlend(keys)
    assert np.allclose(B(np.array([0.0, 1.0, 2.0])), keys, atol=BLEND_PRECISION)
    assert np.allclose(B.circles[0].center, 0, atol=BLEND_PRECISION)  # a great circle


# --------------------------------------------------------------------------
# derivative
# --------------------------------------------------------------------------


@pytest.mark.parametrize("n", [2, 3, 6])
def test_derivative_matches_finite_differences(n):
    B = CircularBlend(random_keys(n, seed=20 + n))
    t = np.random.default_rng(n).uniform(FD_STEP, n - 1 - FD_STEP, 300)
    fd = (B(t + FD_STEP) - B(t - FD_STEP)) / (2 * FD_STEP)
    assert np.allclose(B.derivative(t), fd, atol=FD_PRECISION)


def test_derivative_near_knots_uses_the_series():
    B = CircularBlend(random_keys(5, seed=30))
    t = 2 + np.array([1e-7, 1e-5, 1e-3, 5e-3, 9.9e-3, 2e-2, 0.5, 1 - 1e-3])
    hstep = 1e-7
    fd = (B(t + hstep) - B(t - hstep)) / (2 * hstep)
    assert np.allclose(B.derivative(t), fd, atol=1e-6)


def test_derivative_is_tangent_to_s3():
    B = CircularBlend(random_keys(6, seed=31))
    t = np.linspace(0, 5, 101)
    assert np.allclose(np.sum(B(t) * B.derivative(t), axis=1), 0, atol=1e-12)


def test_one_sided_derivatives_at_a_knot_are_the_circle_tangent_scaled():
    # At key i the left segment ends on the right arc of circle c(i-1) (speed β),
    # the right segment starts on its left arc (speed θ − β): same direction,
    # so the linear blend is G¹ but in general not C¹.
    B = CircularBlend(random_keys(6, seed=32))
    for i in range(1, 5):
        c = B.circles[i - 1]
        tangent = c.velocity(c.beta)
        left = B.derivative(i - 1e-12)
        right = B.derivative(float(i))
        assert np.allclose(left, c.beta * tangent, atol=1e-9)
        assert np.allclose(right, (c.theta - c.beta) * tangent, atol=1e-9)


# --------------------------------------------------------------------------
# exact segments
# --------------------------------------------------------------------------


def test_exact_segment_expressions_agree_with_float_evaluation():
    B = CircularBlend(EXACT_KEYS)
    for i in range(len(EXACT_KEYS) - 1):
        expr = B.segment_expr(i, s)
        f = sympy.lambdify(s, list(qs.components(expr)), "numpy")
        ss = np.array([0.1, 0.25, 2 / 3, 0.9])
        val = np.array([np.broadcast_to(c, ss.shape) for c in f(ss)]).T
        assert np.allclose(val, B(i + ss), atol=BLEND_PRECISION)


def test_exact_segment_ends_are_the_keys():
    B = CircularBlend(EXACT_KEYS)
    for i in range(len(EXACT_KEYS) - 1):
        a, b = B.segment_arcs(i, s)
        for arc in (a, b):
            for sv, key in ((0, EXACT_KEYS[i]), (1, EXACT_KEYS[i + 1])):
                val = qs.Quaternion(*[c.subs(s, sv) for c in qs.components(arc)])
                diff = val - qs.as_quaternion(key)
                assert all(sympy.simplify(x) == 0 for x in qs.components(diff))


def test_exact_two_keys_segment_is_slerp():
    B = CircularBlend(EXACT_KEYS[:2])
    assert B.segment_expr(0, s) == qs.slerp(EXACT_KEYS[0], EXACT_KEYS[1], s)


def test_exact_circles_match_float_circles():
    B = CircularBlend(EXACT_KEYS)
    for ce, cf in zip(B.exact_circles, B.circles, strict=True):
        assert ce.case is cf.case and abs(float(ce.theta) - cf.theta) < 1e-12


def test_float_keys_have_no_exact_segments():
    B = CircularBlend(random_keys(4, seed=40))
    with pytest.raises(ValueError, match="needs exact keys"):
        B.segment_expr(1, s)
    with pytest.raises(ValueError, match="need exact keys"):
        _ = B.exact_circles


def test_segment_index_is_checked():
    B = CircularBlend(EXACT_KEYS)
    with pytest.raises(ValueError, match="segment index must be an integer in"):
        B.segment_expr(4, s)


# --------------------------------------------------------------------------
# the parametrization hook
# --------------------------------------------------------------------------


def test_linear_parametrization_endpoints():
    for side, start, end in (("left", 1.0, 3.0), ("right", 0.0, 1.0)):
        assert linear_parametrization(0.0, 1.0, 3.0, side)[0] == start
        assert linear_parametrization(1.0, 1.0, 3.0, side)[0] == end
    with pytest.raises(ValueError, match="side must be"):
        linear_parametrization(0.5, 1.0, 3.0, "middle")


def test_unknown_parametrization():
    assert "linear" in PARAMETRIZATIONS
    with pytest.raises(ValueError, match="unknown parametrization 'cubic'"):
        CircularBlend(random_keys(3, seed=41), parametrization="cubic")


# --------------------------------------------------------------------------
# bad input
# --------------------------------------------------------------------------


def test_too_few_keys():
    with pytest.raises(ValueError, match="at least 2 keys, got 1"):
        CircularBlend(random_keys(1, seed=0))


def test_consecutive_equal_keys_are_a_hold_or_refused_with_hold_raise():
    keys = random_keys(4, seed=42)
    keys[2] = keys[1]
    B = CircularBlend(keys)
    assert [f.reason for f in B.fallbacks] == ["hold", "hold"]
    assert np.allclose(B(np.linspace(1, 2, 11)), keys[1], atol=1e-15)  # a pause
    with pytest.raises(ValueError, match=r"keys 0, 1, 2: a repeated or nearly repeated key \(a hold\)"):
        CircularBlend(keys, hold="raise")


def test_repeat_after_one_key_is_a_reversal():
    keys = random_keys(4, seed=43)
    keys[3] = keys[1]
    assert [f.reason for f in CircularBlend(keys).fallbacks] == ["reversal"]
    with pytest.raises(ValueError, match=r"keys 1, 2, 3: the keys turn back"):
        CircularBlend(keys, reversal="raise")


def test_non_unit_and_non_finite_keys():
    keys = random_keys(3, seed=44)
    with pytest.raises(ValueError, match=r"keys\[0\] is not a unit quaternion"):
        CircularBlend(keys * 2)
    keys[1, 2] = np.inf
    with pytest.raises(ValueError, match=r"keys\[1\] contains NaN or infinite"):
        CircularBlend(keys)
    with pytest.raises(ValueError, match=r"keys\[1\] must be a unit quaternion"):
        CircularBlend([(1, 0, 0, 0), (1, 1, 0, 0), (0, 1, 0, 0)])


def test_wrong_shape():
    with pytest.raises(ValueError, match=r"keys must have shape \(n, 4\)"):
        CircularBlend(np.zeros((3, 3)))


def test_antipodal_pair_of_keys():
    with pytest.raises(ValueError, match=r"keys\[0\] and keys\[1\] are antipodal"):
        CircularBlend(np.array([[1.0, 0, 0, 0], [-1.0, 0, 0, 0]]))


def test_t_outside_range_or_not_finite():
    B = CircularBlend(random_keys(3, seed=45))
    with pytest.raises(ValueError, match=r"t must lie in \[0, 2\]"):
        B(-0.1)
    with pytest.raises(ValueError, match=r"t must lie in \[0, 2\]"):
        B.derivative(np.array([0.5, 2.5]))
    with pytest.raises(ValueError, match="t contains NaN"):
        B(np.nan)
    with pytest.raises(ValueError, match="1-D array"):
        B(np.zeros((2, 2)))


# --------------------------------------------------------------------------
# property tests on the float path
# --------------------------------------------------------------------------


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(3, 8))
def test_property_keys_and_norm(seed, n):
    keys = random_keys(n, seed=seed)
    B = CircularBlend(keys)
    assert np.allclose(B(np.arange(n, dtype=float)), keys, atol=1e-10)
    t = np.linspace(0, n - 1, 50)
    assert np.allclose(np.linalg.norm(B(t), axis=1), 1, atol=1e-10)
    for c in B.circles:
        assert 0 < c.beta < c.theta <= 2 * np.pi


@pytest.mark.parametrize("parametrization", ["linear", "c1"])
def test_fast_evaluation_equals_slerp_of_the_two_arcs(parametrization):
    """B(t) is evaluated through Gram matrices, sorted runs or gathers; all equal Slerp(L, R; s)."""
    keys = qn.random_unit_quaternions(30, seed=11)
    B = CircularBlend(keys, parametrization=parametrization)
    sorted_t = np.linspace(0, 29, 20_000)  # long runs per segment
    scattered_t = np.random.default_rng(2).uniform(0, 29, 5_000)  # gathered path
    for t in (sorted_t, scattered_t):
        seg = np.minimum(np.floor(t).astype(int), B.n - 2)
        s = t - seg
        a, _, b, _ = B._arcs(seg, s)
        assert np.allclose(B(t), qn.slerp(a / np.linalg.norm(a, axis=1, keepdims=True),
                                          b / np.linalg.norm(b, axis=1, keepdims=True), s), atol=1e-13)
    assert np.allclose(B(sorted_t[::7]), B(sorted_t)[::7], atol=1e-15)


# --------------------------------------------------------------------------
# antipodal arcs and bad t types
# --------------------------------------------------------------------------

#: four keys a quarter turn apart on the great circle through 1 and i: circles 0
#: and 1 are that great circle (center 0), and segment 1's arcs coincide, L = R.
@pytest.mark.parametrize(
    ("t", "match"),
    [
        ("0.5", r"t must be a real number or a 1-D array of them, got str '0.5'"),
        (None, r"t must be a real number or a 1-D array of them, got NoneType None"),
        ([0.5, None], r"t must be a real number .*got None in \[0.5, None\]"),
        (1 + 2j, r"t must be a real number .*got complex values"),
        (np.array([0.5, 1j]), r"t must be a real number .*got complex values"),
        (["a", "b"], r"t must be a real number .*got dtype <U1"),
        ([sympy.I], r"t must be a real number or a 1-D array of them, got \[I\]"),
    ],
)
def test_t_of_the_wrong_type_is_a_type_error(t, match):
    B = CircularBlend(random_keys(3, seed=45))
    with pytest.raises(TypeError, match=match):
        B(t)
    with pytest.raises(TypeError, match=match):
        B.derivative(t)


def test_t_as_sympy_numbers_or_ints_still_works():
    B = CircularBlend(random_keys(3, seed=45))
    assert np.allclose(B([sympy.Rational(1, 2), 1]), B(np.array([0.5, 1.0])), atol=0)
    assert np.allclose(B(1), B(1.0), atol=0)


def test_integer_numpy_keys_are_exact_like_integer_lists():
    """quatsym.kinds: an integer array is exact input, so the blend has exact keys and circles."""
    ints = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 0]])
    B, L = CircularBlend(ints), CircularBlend(ints.tolist())
    assert B.exact_keys == L.exact_keys is not None
    assert B.exact_circles == L.exact_circles
    assert CircularBlend(ints.astype(float)).exact_keys is None
    assert np.array_equal(B(np.linspace(0, 3, 7)), CircularBlend(ints.astype(float))(np.linspace(0, 3, 7)))
