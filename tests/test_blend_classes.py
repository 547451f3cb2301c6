"""CircularBlend on real animation keys: one test per input class, dtypes, times, scipy, ω.

The table of input classes is in the CircularBlend docstring; every accepted
curve is unit, passes through its keys, is continuous, and each segment's path
is at most PATH_MULTIPLE × its key-to-key angle.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import quatsym as qs
from quatsym import numeric as qn
from quatsym.blend import MAX_SPAN, CircularBlend

Rotation = pytest.importorskip("scipy.spatial.transform").Rotation
RotationSpline = pytest.importorskip("scipy.spatial.transform").RotationSpline

#: |B(t)| − 1 on every path: a few ulps.
UNIT_PRECISION = 4 * np.finfo(float).eps
#: the path of a segment is at most this multiple of its key-to-key angle (an arc spanning
#: MAX_SPAN is (MAX_SPAN/2)/sin(MAX_SPAN/2) = 3.49 × its chord angle).
PATH_MULTIPLE = 4.0


def axis_keys(degrees, axis=(0.0, 0.0, 1.0)):
    """Rotations by ``degrees`` about one axis, as unit quaternions (scalar first)."""
    a = np.radians(np.asarray(degrees, dtype=float))
    u = np.asarray(axis) / np.linalg.norm(axis)
    return np.column_stack([np.cos(a / 2), np.sin(a / 2)[:, None] * u])


def angle(p, q):
    return 2 * np.arctan2(np.linalg.norm(q - p, axis=-1), np.linalg.norm(q + p, axis=-1))


def segment_paths(B, m=801):
    """Path length (angle on S³) of each segment, sampled with m points."""
    out = []
    for i in range(B.n - 1):
        q = B(np.linspace(B.times[i], B.times[i + 1], m))
        out.append(float(angle(q[:-1], q[1:]).sum()))
    return np.array(out)


def check_curve(B, keys, m=401):
    """Unit, through the keys, continuous (no sample-to-sample jump), bounded path per segment."""
    t = np.linspace(*B.domain, m * (B.n - 1))
    q = B(t)
    assert q.dtype == np.float64
    assert np.abs(np.linalg.norm(q, axis=1) - 1).max() <= UNIT_PRECISION
    assert np.allclose(B(B.times), keys, atol=1e-12)
    steps = angle(q[:-1], q[1:])
    key_angles = angle(keys[:-1], keys[1:])
    paths = segment_paths(B)
    assert np.all(paths <= PATH_MULTIPLE * key_angles + 1e-9), (paths, key_angles)
    # continuity: no step is more than the whole segment's allowed path / a few samples
    assert steps.max() <= PATH_MULTIPLE * key_angles.max() * 20 / m + 1e-9


# ----------------------------------------------------------------- one test per input class


def test_generic_keys_use_the_circles_everywhere():
    keys = qs.sign_consistent(qn.random_unit_quaternions(6, seed=4))
    B = CircularBlend(keys)
    assert B.fallbacks == ()
    check_curve(B, keys)


def test_a_nod_turns_back_along_great_circles_not_a_spin():
    """Keys 0°, 23°, 6°, 29°, 11° about z: on main a 697° spin; now the rotation angle travelled
    is the sum of the key-to-key angles (81°), on every end condition and parametrization."""
    nod = axis_keys([0, 23, 6, 29, 11])
    for par in ("linear", "c1"):
        for end in ("circle", "reflect", "slerp"):
            B = CircularBlend(nod, parametrization=par, end_condition=end)
            assert [f.reason for f in B.fallbacks] == ["reversal"] * 3
            assert np.degrees(2 * segment_paths(B).sum()) == pytest.approx(81.0, abs=1e-6)
            B(0.5), B.derivative(0.5), B.angular_velocity(0.5)  # never raises in the domain
            check_curve(B, nod)
    with pytest.raises(ValueError, match=r"keys 0, 1, 2: the keys turn back .*reversal='slerp'"):
        CircularBlend(nod, reversal="raise")


def test_a_nod_with_one_degree_of_jitter_is_still_a_reversal():
    rng = np.random.default_rng(1)
    nod = axis_keys([0, 23, 6, 29, 11])
    for _ in range(5):
        keys = np.array([qn.multiply(q, qn.exp(rng.normal(size=3) * np.radians(1) / 2)) for q in nod])
        B = CircularBlend(keys)
        assert {f.reason for f in B.fallbacks} == {"reversal"}
        assert np.degrees(2 * segment_paths(B).sum()) < 100  # not 300–570°
        check_curve(B, keys)


def test_a_hold_exported_through_float32_is_a_pause():
    base = axis_keys([0, 30, 30, 60, 90], (1, 2, 3))
    base[2] = base[1] + 1e-9 * np.array([0, 1, 0, 0])
    base /= np.linalg.norm(base, axis=1, keepdims=True)
    B = CircularBlend(base.astype(np.float32))
    assert [f.reason for f in B.fallbacks] == ["hold", "hold"]
    assert [f.keys for f in B.fallbacks] == [(0, 1, 2), (1, 2, 3)]
    assert angle(B(np.linspace(1, 2, 11)), B.keys[1]).max() < 1e-6  # stays at the held key
    noisy = base.copy()
    noisy[2] += 3e-9 * np.random.default_rng(2).normal(size=4)
    noisy[2] /= np.linalg.norm(noisy[2])
    moved = angle(CircularBlend(noisy)(np.linspace(0, 4, 81)), CircularBlend(base)(np.linspace(0, 4, 81)))
    assert moved.max() < 1e-6  # 3e-9 of noise no longer moves B(0.5) by 35°
    qs.to_scipy(B(np.linspace(0, 4, 101)))  # quatsym's own output is accepted
    with pytest.raises(ValueError, match=r"keys 0, 1, 2: a repeated or nearly repeated key"):
        CircularBlend(base, hold="raise")


def test_slow_and_dense_keys_are_accepted_not_refused_as_degenerate():
    spin = axis_keys(np.arange(0, 5, 0.05))  # 0.05° per key
    check_curve(CircularBlend(spin), spin)
    t = np.arange(0, 2, 1 / 60)
    sway = qn.exp(np.column_stack([0.02 * np.sin(np.pi * t), 0.01 * np.sin(0.6 * np.pi * t), 0.005 * np.cos(t)]))
    for keys in (sway, sway.astype(np.float32)):
        B = CircularBlend(keys, times=t, parametrization="c1")
        assert {f.reason for f in B.fallbacks} <= {"flat", "hold"}
        assert np.allclose(B(t), keys, atol=1e-6)
        assert np.abs(np.linalg.norm(B(np.linspace(0, t[-1], 5000)), axis=1) - 1).max() <= UNIT_PRECISION
    CircularBlend(spin, flat="raise")  # 0.05° apart: the circles are accurate, no fallback needed
    denser = axis_keys(np.arange(0, 0.05, 0.002), (1, 1, 0))  # 0.002° per key: the great-circle limit
    assert {f.reason for f in CircularBlend(denser).fallbacks} == {"flat"}
    check_curve(CircularBlend(denser), denser)
    with pytest.raises(ValueError, match=r"keys 0, 1, 2: three keys nearly collinear"):
        CircularBlend(denser, flat="raise")


def test_near_collinear_keys_take_the_great_circle_limit_with_matched_speeds():
    """Keys 1e-5 rad apart on a small circle (a cone about z): chords collinear to 1e-5, below
    ∛(eps/chord): the circles become pairs of slerp arcs, with the speeds of "c1" matched."""
    a = np.array([0.0, 1.0, 2.5, 4.5]) * 1e-5
    axes = np.column_stack([0.6 * np.cos(a), 0.6 * np.sin(a), 0.8 + 0 * a])
    keys = np.column_stack([np.cos(0.3) + 0 * a, np.sin(0.3) * axes])
    B = CircularBlend(keys, times=[0, 1, 3, 4], parametrization="c1")
    assert {f.reason for f in B.fallbacks} == {"flat"}
    for ti in (1.0, 3.0):
        left = (B(ti) - B(ti - 1e-3)) / 1e-3
        assert np.linalg.norm(left - B.derivative(ti)) < 1e-3 * np.linalg.norm(left)  # C¹ (speeds matched)
    check_curve(B, keys)


def test_a_b_a_is_a_reversal_named_by_the_users_indices():
    a = qn.random_unit_quaternions(3, seed=3)
    keys = np.array([a[2], a[0], a[1], a[0]])
    B = CircularBlend(keys)
    assert [(f.reason, f.keys) for f in B.fallbacks] == [("reversal", (1, 2, 3))]
    assert np.allclose(B(2.5), qn.slerp(a[1], a[0], 0.5), atol=1e-12)  # back along the great circle
    with pytest.raises(ValueError, match=r"keys 1, 2, 3: the keys turn back \(a nod or an A-B-A swing\)"):
        CircularBlend(keys, reversal="raise")


def test_antipodal_arcs_off_a_great_circle_become_a_slerp_segment():
    """Random keys (seed 109), not on one great circle (4 singular values > 0), whose segment 1
    arcs would come within 0.9π of antipodal: that segment is slerp; nothing raises, no jump."""
    keys = qn.random_unit_quaternions(4, seed=109)
    assert np.linalg.svd(keys)[1].min() > 0.01
    B = CircularBlend(keys)
    assert [(f.reason, f.keys, f.segments) for f in B.fallbacks] == [("antipodal", (1, 2), (1,))]
    s = np.linspace(0, 1, 11)
    assert np.allclose(B(1 + s), qn.slerp(keys[1], keys[2], s), atol=1e-12)
    check_curve(B, keys)
    with pytest.raises(ValueError, match=r"keys 1, 2: the two arcs of the segment come close to antipodal"):
        CircularBlend(keys, antipodal="raise")


def test_keys_far_apart_are_blended_and_the_same_rotation_refused_with_a_remedy():
    keys = qn.random_unit_quaternions(8, seed=11)  # neighbours ~90° apart on S³
    check_curve(CircularBlend(keys), keys)
    with pytest.raises(ValueError, match=r"keys\[0\] and keys\[1\] are antipodal.*shortest_path=True"):
        CircularBlend(np.array([keys[0], -keys[0], keys[1]]))


# ----------------------------------------------------------------- dtypes and unit outputs


@pytest.mark.parametrize("dtype", [np.float32, np.float16])
def test_float32_and_float16_keys_are_accepted_outputs_float64(dtype):
    keys = qs.sign_consistent(qn.random_unit_quaternions(6, seed=5))
    B = CircularBlend(keys.astype(dtype), parametrization="c1", end_condition="reflect")
    q = B(np.linspace(0, 5, 1001))
    assert q.dtype == np.float64 and B.keys.dtype == np.float64
    assert np.abs(np.linalg.norm(q, axis=1) - 1).max() <= UNIT_PRECISION
    assert np.allclose(B.keys, keys, atol=10 * np.finfo(dtype).eps)
    with pytest.raises(ValueError, match=rf"keys\[0\] is not a unit quaternion .*tolerance .* for {np.dtype(dtype)}"):
        CircularBlend((keys * 1.1).astype(dtype))


@pytest.mark.parametrize("end", ["circle", "reflect", "slerp"])
@pytest.mark.parametrize("par", ["linear", "c1"])
def test_outputs_are_unit_to_a_few_ulps_on_every_path(par, end):
    keys = qs.sign_consistent(qn.random_unit_quaternions(7, seed=6))
    B = CircularBlend(keys, parametrization=par, end_condition=end)
    for t in (np.linspace(0, 6, 4001), np.random.default_rng(0).uniform(0, 6, 3000)):
        assert np.abs(np.linalg.norm(B(t), axis=1) - 1).max() <= UNIT_PRECISION


# ----------------------------------------------------------------- times, domain, ends


def test_times_domain_and_c1_in_time_for_non_uniform_times():
    keys = qs.sign_consistent(qn.random_unit_quaternions(5, seed=8))
    times = np.array([0.0, 0.3, 1.5, 1.7, 4.0])
    B = CircularBlend(keys, times=times, parametrization="c1")
    assert B.domain == (0.0, 4.0)
    assert np.allclose(B(times), keys, atol=1e-12)
    if not B.fallbacks:
        for ti in times[1:-1]:
            h = 1e-7
            left = (3 * B(ti) - 4 * B(ti - h) + B(ti - 2 * h)) / (2 * h)
            assert np.allclose(left, B.derivative(ti), atol=1e-5)
    L = CircularBlend(keys, times=times)  # "linear": G¹ only
    ti = times[1]
    left = (L(ti) - L(ti - 1e-7)) / 1e-7
    assert not np.allclose(left, L.derivative(ti), atol=1e-3)


def test_frame_times_from_cumsum_are_accepted_at_the_end_and_extrapolate():
    times = np.concatenate([[0.0], np.cumsum(np.full(540, 1 / 60))])
    assert times[-1] != 9.0
    keys = qs.sign_consistent(qn.random_unit_quaternions(541, seed=9))
    for make in (CircularBlend, qs.SlerpChain, qs.Squad, qs.BezierS3):
        curve = make(keys, times=times)
        assert curve.domain == (0.0, times[-1])
        assert np.allclose(curve(9.0), keys[-1], atol=1e-9)  # 13 ulps below the end: accepted
        with pytest.raises(ValueError, match=r"t must lie in \[0, 9\]"):
            curve(9.01)
        clamped = make(keys, times=times, extrapolate="clamp")
        assert np.allclose(clamped([-1.0, 10.0]), [keys[0], keys[-1]], atol=1e-12)
        assert np.array_equal(clamped.derivative([10.0]), np.zeros((1, 4)))


def test_times_must_be_strictly_increasing():
    keys = qn.random_unit_quaternions(3, seed=1)
    with pytest.raises(ValueError, match=r"times\[2\] = 1.0 <= times\[1\] = 1.0"):
        CircularBlend(keys, times=[0, 1, 1])
    with pytest.raises(ValueError, match=r"times must have shape \(3,\)"):
        qs.Squad(keys, times=[0, 1])


# ----------------------------------------------------------------- scipy Rotation


def test_scipy_rotations_are_keys_and_imply_shortest_path():
    rot = Rotation.random(10, random_state=1)
    B = CircularBlend(rot)
    assert B.shortest_path
    assert np.all(np.sum(B.keys[:-1] * B.keys[1:], axis=1) >= 0)
    assert np.allclose(qs.distance_up_to_sign(B(np.arange(10.0)), qs.from_scipy(rot)), 0, atol=1e-12)
    qs.to_scipy(B(np.linspace(0, 9, 50)))  # and back out
    for make in (qs.SlerpChain, qs.Squad, qs.BezierS3):
        assert make(rot).shortest_path
    with pytest.raises(ValueError, match=r"implies shortest_path=True; pass qs.from_scipy\(rot\)"):
        CircularBlend(rot, shortest_path=False)


@pytest.mark.parametrize("bad", [[Rotation.random(2), Rotation.random(2)], {"a": 1}, "keys", None, object()])
def test_unsupported_objects_get_one_short_line(bad):
    with pytest.raises(TypeError) as info:
        CircularBlend(bad)
    message = str(info.value)
    assert "\n" not in message and len(message) < 220, message


# ----------------------------------------------------------------- ω and α


def scipy_body_rate(curve, t, h=1e-6):
    """ω by scipy's convention from any curve: (R(t)⁻¹ R(t + h)).as_rotvec() / h, central."""
    r0, rp, rm = (qs.to_scipy(curve(x)) for x in (t, t + h, t - h))
    return ((r0.inv() * rp).as_rotvec() - (r0.inv() * rm).as_rotvec()) / (2 * h)


def test_rotation_spline_convention_is_the_body_frame():
    keys = qs.sign_consistent(qn.random_unit_quaternions(6, seed=3))
    times = np.array([0, 0.7, 1.5, 3.0, 3.4, 5.0])
    spline = RotationSpline(times, qs.to_scipy(keys))
    t = np.linspace(0.05, 4.95, 9)
    as_curve = lambda x: qs.from_scipy(spline(x))  # noqa: E731
    assert np.allclose(spline(t, 1), scipy_body_rate(as_curve, t), atol=1e-6)


@pytest.mark.parametrize("make", [CircularBlend, qs.SlerpChain, qs.Squad, qs.BezierS3])
def test_angular_velocity_and_acceleration_match_finite_differences(make):
    keys = qs.sign_consistent(qn.random_unit_quaternions(6, seed=3))
    times = np.array([0, 0.7, 1.5, 3.0, 3.4, 5.0])
    curve = make(keys, times=times)
    t = np.linspace(0.05, 4.95, 9)
    body = curve.angular_velocity(t)
    assert np.allclose(body, scipy_body_rate(curve, t), atol=1e-6)
    space = curve.angular_velocity(t, frame="space")
    assert np.allclose(space, qs.to_scipy(curve(t)).apply(body), atol=1e-12)
    h = 1e-4
    for frame in ("body", "space"):
        alpha = curve.angular_acceleration(t, frame=frame)
        fd = (curve.angular_velocity(t + h, frame) - curve.angular_velocity(t - h, frame)) / (2 * h)
        assert np.allclose(alpha, fd, atol=1e-4 * (1 + np.abs(fd).max()))
    with pytest.raises(ValueError, match="frame must be 'body' or 'space'"):
        curve.angular_velocity(t, frame="world")


# ----------------------------------------------------------------- random key sequences


@st.composite
def key_sequences(draw):
    """Random walks with near-duplicates, near-collinear keys and reversals mixed in."""
    n = draw(st.integers(3, 7))
    seed = draw(st.integers(0, 2**16))
    rng = np.random.default_rng(seed)
    step = draw(st.sampled_from([0.01, 0.3, 1.0, 2.0]))
    keys = [qn.random_unit_quaternions(1, seed=seed)[0]]
    for _ in range(n - 1):
        kind = draw(st.sampled_from(["walk", "walk", "duplicate", "collinear", "reversal"]))
        last = keys[-1]
        if kind == "duplicate":
            q = last + draw(st.sampled_from([0.0, 1e-12, 1e-9, 1e-6])) * rng.normal(size=4)
        elif kind == "collinear" and len(keys) >= 2:
            q = qn.slerp(keys[-2], last, 1 + rng.uniform(0.2, 1.5)) + 1e-10 * rng.normal(size=4)
        elif kind == "reversal" and len(keys) >= 2:
            q = qn.slerp(keys[-2], last, rng.uniform(0.1, 0.9)) + 1e-3 * step * rng.normal(size=4)
        else:
            v = rng.normal(size=3)
            q = qn.multiply(last, qn.exp(v * rng.uniform(0.05, 1) * step / (2 * np.linalg.norm(v))))
        keys.append(q / np.linalg.norm(q))
    return np.array(keys)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(keys=key_sequences(), par=st.sampled_from(["linear", "c1"]),
       end=st.sampled_from(["circle", "reflect", "slerp"]))
def test_every_accepted_curve_is_unit_continuous_through_its_keys_and_bounded(keys, par, end):
    try:
        B = CircularBlend(keys, parametrization=par, end_condition=end)
    except ValueError as refusal:  # only consecutive keys that are the same rotation are refused
        assert "antipodal" in str(refusal) and "shortest_path" in str(refusal)
        return
    check_curve(B, keys, m=201)
    B.derivative(np.linspace(*B.domain, 50))  # never raises in the domain
    B.angular_velocity(np.linspace(*B.domain, 50))


def test_path_multiple_is_above_the_arc_bound():
    assert (MAX_SPAN / 2) / np.sin(MAX_SPAN / 2) < PATH_MULTIPLE


def test_exact_keys_follow_the_same_fallbacks_as_their_floats():
    """Notebook 06's reversing keys on a great circle (φ = 0, π/2, π, 3π/4): segment 1's arcs are
    antipodal at s = 1/2 (circle 1 spans exactly 3π/2, inside MAX_SPAN); that segment becomes
    slerp, exactly and in floats."""
    import sympy

    h = sympy.Rational(1, 2)
    a, f = qs.Quaternion(h, h, h, h), qs.Quaternion(h, -h, h, -h)
    keys = [a * sympy.cos(p) + f * sympy.sin(p) for p in (0, sympy.pi / 2, sympy.pi, 3 * sympy.pi / 4)]
    for par in ("linear", "c1"):
        B = CircularBlend(keys, parametrization=par)
        assert [(x.reason, x.keys) for x in B.fallbacks] == [("antipodal", (1, 2))]
        for i, s in ((0, sympy.Rational(1, 3)), (1, sympy.Rational(1, 2)), (2, sympy.Rational(1, 4))):
            exact = np.array([float(c) for c in qs.components(B.segment_expr(i, s))])
            assert np.allclose(exact, B(i + float(s)), atol=1e-12), (par, i)
        left, right = B.segment_arcs(1, sympy.Symbol("s", real=True))
        assert sympy.simplify(qs.norm_squared(left + right)) == 4  # L = R: no antipodal arcs
