"""Tests for quatsym.products: the closed-form ω, ω′ of a product of exponentials against finite differences."""

import numpy as np
import pytest

from quatsym import numeric as qn
from quatsym.products import exp_product, rotate

#: central differences with step H: error O(H²) plus roundoff / H
H = 1e-5
fd_precision = 1e-8
exact_precision = 1e-13

V = np.array([[1.0, 0.2, 0.0], [0.0, 0.3, 1.0], [0.5, -0.4, 0.1]])
P = qn.normalize([1.0, 2.0, 3.0, 4.0])


def angles(t):
    t = np.asarray(t, dtype=float)
    th = np.stack([np.sin(t), t**2, np.cos(2 * t)], -1)
    th1 = np.stack([np.cos(t), 2 * t, -2 * np.sin(2 * t)], -1)
    th2 = np.stack([-np.sin(t), 2 + 0 * t, -4 * np.cos(2 * t)], -1)
    return th, th1, th2


def test_value_is_the_product_of_the_factors():
    t = np.array([0.3, 1.1])
    th = angles(t)[0]
    expected = P
    for k in range(3):
        expected = qn.multiply(expected, qn.exp(th[:, k, None] * V[k]))
    assert np.allclose(exp_product(P, V, *angles(t)).q, expected, atol=exact_precision, rtol=0)


def test_body_angular_velocity_matches_finite_differences():
    t = np.array([0.3, 1.1, -0.7])
    e = exp_product(P, V, *angles(t))
    dq = (exp_product(P, V, *angles(t + H)).q - exp_product(P, V, *angles(t - H)).q) / (2 * H)
    w = 2 * qn.multiply(qn.conjugate(e.q), dq)
    assert np.max(np.abs(w[:, 0])) < fd_precision
    assert np.allclose(w[:, 1:], e.omega, atol=fd_precision, rtol=0)


def test_angular_acceleration_matches_finite_differences_in_both_frames():
    t = np.array([0.3, 1.1, -0.7])
    e, ep, em = (exp_product(P, V, *angles(x)) for x in (t, t + H, t - H))
    assert np.allclose((ep.omega - em.omega) / (2 * H), e.omega_dot, atol=fd_precision, rtol=0)
    ws, wsd = e.space()
    assert np.allclose((ep.space()[0] - em.space()[0]) / (2 * H), wsd, atol=fd_precision, rtol=0)
    assert np.allclose(np.linalg.norm(ws, axis=-1), np.linalg.norm(e.omega, axis=-1), atol=exact_precision)


def test_rotate_agrees_with_the_quaternion_sandwich():
    v = np.array([0.3, -1.2, 0.5])
    sandwich = qn.multiply(qn.multiply(P, np.concatenate([[0.0], v])), qn.conjugate(P))
    assert np.allclose(rotate(P, v), sandwich[1:], atol=exact_precision, rtol=0)


def test_bad_shapes_are_refused():
    with pytest.raises(ValueError, match=r"v must have shape \(\.\.\., K, 3\)"):
        exp_product(P, [1.0, 0, 0], [0.0], [0.0], [0.0])
    with pytest.raises(ValueError, match="rotate needs q of shape"):
        rotate([1.0, 0, 0], [1.0, 0, 0])
