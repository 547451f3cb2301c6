"""Tests for quatsym.motions: analytic ω, ω′ of the ground-truth motions, key ladders, closest times."""

import numpy as np
import pytest

from quatsym import numeric as qn
from quatsym.measures import rotation_angle
from quatsym.motions import RotationProduct, key_ladder, random_motions

H = 1e-5
fd_precision = 1e-7
exact_precision = 1e-12


def test_steady_spin_is_a_great_circle_with_constant_omega():
    spin = RotationProduct.steady(qn.normalize([1, 2, 0, 1]), [0, 0, 1.0], 0.8)
    t = np.linspace(0, 5, 11)
    q = spin(t)
    assert np.allclose(q, qn.multiply(spin.q0, qn.exp(0.4 * t[:, None] * np.array([0, 0, 1.0]))), atol=exact_precision)
    assert np.allclose(spin.angular_velocity(t), [0, 0, 0.8], atol=exact_precision)
    assert np.allclose(spin.angular_acceleration(t), 0, atol=exact_precision)


def test_random_motions_omega_and_its_derivative_match_finite_differences():
    m = random_motions(4, seed=2)
    t = np.array([0.2, 1.7, 3.9])
    q, qp, qm = m(t), m(t + H), m(t - H)
    w = 2 * qn.multiply(qn.conjugate(q), (qp - qm) / (2 * H))
    assert np.allclose(w[..., 1:], m.angular_velocity(t), atol=fd_precision, rtol=0)
    wd = (m.angular_velocity(t + H, "space") - m.angular_velocity(t - H, "space")) / (2 * H)
    assert np.allclose(wd, m.angular_acceleration(t, "space"), atol=fd_precision, rtol=0)
    ws = 2 * qn.multiply((qp - qm) / (2 * H), qn.conjugate(q))
    assert np.allclose(ws[..., 1:], m.angular_velocity(t, "space"), atol=fd_precision, rtol=0)


def test_batch_and_single_motion_agree_and_are_seeded():
    m = random_motions(5, seed=4)
    t = np.linspace(0, 2, 7)
    assert m(t).shape == (5, 7, 4)
    assert np.array_equal(m[3](t), m(t)[3])
    assert np.array_equal(random_motions(5, seed=4)(t), m(t))
    assert not np.allclose(random_motions(5, seed=5)(t), m(t))
    assert m[0](0.5).shape == (4,)


def test_key_ladder_halves_the_spacing_and_nests_the_keys():
    lad = key_ladder(random_motions(2, seed=0), (0.0, 4.0), 4, 3)
    assert np.allclose(lad.spacings, [1.0, 0.5, 0.25])
    assert [k.shape for k in lad.keys] == [(2, 5, 4), (2, 9, 4), (2, 17, 4)]
    assert np.allclose(lad.keys[2][:, ::4], lad.keys[0], atol=exact_precision, rtol=0)


def test_closest_time_recovers_the_time_of_a_point_on_the_motion():
    m = random_motions(1, seed=9)[0]
    t_true = np.array([0.4, 1.3, 2.2, 3.1])
    p = m(t_true)
    t_found = m.closest_time(p, t_true + 0.05, (0.0, 4.0))
    assert np.allclose(t_found, t_true, atol=1e-9)
    # a point off the motion: its distance at t* is no larger than at any sampled time
    off = qn.multiply(p, qn.exp([0.0, 0.02, 0.0]))
    ts = m.closest_time(off, t_true, (0.0, 4.0))
    grid = np.linspace(0, 4, 4001)
    best = rotation_angle(off[:, None, :], m(grid)[None]).min(axis=1)
    assert np.all(rotation_angle(off, m._pointwise(ts).q) <= best + 1e-12)


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="axes must be finite unit 3-vectors"):
        RotationProduct.steady([1.0, 0, 0, 0], [0, 0, 2.0], 1.0)
    with pytest.raises(ValueError, match="do not broadcast"):
        RotationProduct(np.array([1.0, 0, 0, 0]), np.eye(3)[:2], np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3))
    with pytest.raises(ValueError, match="frame must be 'body' or 'space'"):
        random_motions(1)[0].angular_velocity(0.0, "world")
    with pytest.raises(ValueError, match="t contains NaN"):
        random_motions(1)[0](np.nan)
    with pytest.raises(ValueError, match="count must be a positive integer"):
        random_motions(0)
    with pytest.raises(ValueError, match="span must be a finite interval"):
        key_ladder(random_motions(1), (1.0, 1.0))
