"""Tests for quatsym.bspline: the interpolating Kim–Kim–Shin cumulative B-spline is unit, C², through its keys."""

import numpy as np
import pytest

from quatsym import numeric as qn
from quatsym.bspline import CumulativeBSpline, cubic_basis
from quatsym.keysets import hard_keys, stratified_keys
from quatsym.measures import rotation_angle
from quatsym.motions import key_ladder, random_motions

#: the interpolation solve stops at |log| <= 1e-13: the keys are met to a rotation of 2e-13 plus roundoff
key_precision = 1e-12
unit_precision = 1e-14
H = 1e-5
fd_precision = 1e-6

KEYS = stratified_keys(count=2, n_keys=7, seed=5).keys[2, 1]  # sharp turns, medium steps
TIMES = np.array([0.0, 0.7, 1.0, 2.2, 2.9, 4.0, 4.5])  # non-uniform


def curves():
    for k in KEYS:
        yield CumulativeBSpline(k)
        yield CumulativeBSpline(k, TIMES)


def test_basis_is_a_partition_of_unity_and_c2_across_knots():
    coef, _ = cubic_basis(TIMES)
    s = np.linspace(0, 1, 5)
    values = np.stack([np.polynomial.polynomial.polyval(s, c.T) for c in coef])  # (segments, 4, 5)
    assert np.allclose(values.sum(axis=1), 1, atol=1e-13)
    dt = np.diff(TIMES)
    for order in range(3):  # B_j and its first two derivatives agree at every interior knot
        d = [np.polynomial.polynomial.polyder(c.T, order) / dt[i] ** order for i, c in enumerate(coef)]
        end = np.array([np.polynomial.polynomial.polyval(1.0, x) for x in d])  # (segments, 4): B_{i-1..i+2}
        start = np.array([np.polynomial.polynomial.polyval(0.0, x) for x in d])
        # B_{i-1+r} at the end of segment i is B_{i-1+(r-1)} row at the start of segment i+1
        assert np.allclose(end[:-1, 1:], start[1:, :-1], atol=1e-9 * (1 + np.abs(end[:-1, 1:]))), order
        assert np.allclose(end[:-1, 0], 0, atol=1e-9) and np.allclose(start[1:, 3], 0, atol=1e-9)


def test_curve_passes_through_every_key_and_stays_unit():
    for c in curves():
        assert rotation_angle(c(c.times), c.keys).max() < key_precision
        t = np.linspace(*c.domain, 301)
        assert np.max(np.abs(np.linalg.norm(c(t), axis=-1) - 1)) < unit_precision
        assert c.residual <= 1e-13 and c.iterations <= 8


def test_angular_velocity_and_acceleration_match_finite_differences():
    for c in curves():
        t = np.linspace(c.domain[0] + 0.1, c.domain[1] - 0.1, 23) + 0.013  # off the knots (ω″ jumps there)
        q, qp, qm = c(t), c(t + H), c(t - H)
        w = 2 * qn.multiply(qn.conjugate(q), (qp - qm) / (2 * H))
        assert np.allclose(w[:, 1:], c.angular_velocity(t), atol=fd_precision, rtol=0)
        wd = (c.angular_velocity(t + H) - c.angular_velocity(t - H)) / (2 * H)
        assert np.allclose(wd, c.angular_acceleration(t), atol=1e-5, rtol=0)
        assert np.allclose(c.derivative(t), (qp - qm) / (2 * H), atol=fd_precision, rtol=0)


def second_difference(c, t, h=1e-3):
    return np.linalg.norm(c(t + h) - 2 * c(t) + c(t - h), axis=-1) / h**2


def test_c2_at_the_keys_omega_and_omega_dot_continuous_across_them():
    for c in curves():
        knots = c.times[1:-1]
        e = 1e-9
        for f in (c.angular_velocity, c.angular_acceleration):
            jump = np.linalg.norm(f(knots + e) - f(knots - e), axis=-1)
            assert jump.max() < 1e-6
        # second differences of q straddling a knot stay O(h²) (no kink): compare with those inside a segment
        at_knots = second_difference(c, knots)
        nearby = second_difference(c, knots + 0.5 * np.minimum(np.diff(c.times)[1:], 0.2))
        assert np.all(at_knots < 10 * (nearby + 1))


def test_space_frame_is_the_rotated_body_frame():
    c = CumulativeBSpline(KEYS[0], TIMES)
    t = np.array([0.3, 2.5])
    ws = c.angular_velocity(t, "space")
    q = c(t)
    w = np.concatenate([np.zeros((2, 1)), c.angular_velocity(t)], -1)
    rotated = qn.multiply(qn.multiply(q, w), qn.conjugate(q))
    assert np.allclose(ws, rotated[:, 1:], atol=1e-12)


def test_a_steady_spin_is_a_spin_about_its_axis_and_the_solve_converges_at_once():
    angles = np.array([0.0, 0.3, 0.5, 1.2, 1.3, 2.0])
    keys = qn.exp(angles[:, None] * np.array([0, 0, 1.0]))
    c = CumulativeBSpline(keys)
    assert c.iterations <= 2  # one Newton step, and one more for the finite-difference Jacobian's error
    # on one axis the curve is exp(x(t) z) with x(t) the natural cubic spline through the angles
    assert np.allclose(c.angular_velocity(np.linspace(0, 5, 11))[:, :2], 0, atol=1e-12)


def test_interior_error_against_a_smooth_motion_converges_faster_than_second_order():
    m = random_motions(1, seed=3)[0]
    lad = key_ladder(m, (0.0, 4.0), 8, 3)
    t = np.linspace(1.0, 3.0, 401)
    pairs = zip(lad.keys, lad.times, strict=True)
    errors = [rotation_angle(CumulativeBSpline(k, tt)(t), m(t)).max() for k, tt in pairs]
    assert errors[0] / errors[2] > 2**5  # an order of at least 2.5 over two halvings (measured about 3.5)


def test_hard_keys_are_interpolated_far_apart_ones_included():
    for case in hard_keys().values():
        c = CumulativeBSpline(case.keys, case.times)
        assert rotation_angle(c(case.times), case.keys).max() < key_precision, case.name


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match=r"keys must have shape \(n, 4\) with n >= 2"):
        CumulativeBSpline([[1.0, 0, 0, 0]])
    with pytest.raises(ValueError, match="times must be strictly increasing: times\\[1\\]"):
        CumulativeBSpline(KEYS[0], [0, 1, 1, 2, 3, 4, 5])
    with pytest.raises(ValueError, match=r"times must have shape \(7,\)"):
        CumulativeBSpline(KEYS[0], [0, 1, 2])
    with pytest.raises(ValueError, match="t must lie in"):
        CumulativeBSpline(KEYS[0])(-0.1)
    with pytest.raises(ValueError, match="frame must be"):
        CumulativeBSpline(KEYS[0]).angular_velocity(0.5, "world")
    with pytest.raises(ValueError, match="tol must be a positive float"):
        CumulativeBSpline(KEYS[0], tol=0.0)


def test_two_keys_give_slerp_at_constant_speed():
    keys = qn.exp(np.array([[0.0, 0, 0], [0.2, 0.3, 0]]))
    c = CumulativeBSpline(keys, [1.0, 3.0])
    t = np.linspace(1, 3, 9)
    assert rotation_angle(c(t), qn.slerp(keys[0], keys[1], (t - 1) / 2)).max() < 1e-12
    assert np.allclose(c.angular_acceleration(t), 0, atol=1e-12)
