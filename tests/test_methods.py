"""Tests for quatsym.methods: every method is a curve on the key times, through the keys."""

import numpy as np
import pytest

from quatsym.interpolation import SlerpChain
from quatsym.keysets import stratified_keys
from quatsym.measures import rotation_angle
from quatsym.methods import METHODS, RotationSplineCurve, UniformTimes, uniform_spacing

key_precision = 1e-9
KEYS = stratified_keys(count=1, n_keys=6, seed=2).keys[1, 1, 0]


@pytest.mark.parametrize("name", list(METHODS))
def test_every_method_is_a_curve_on_the_key_times_through_the_keys(name):
    times = 2.0 + 0.5 * np.arange(6)
    curve = METHODS[name](KEYS, times)
    assert curve.domain == (2.0, 4.5)
    assert rotation_angle(curve(times), KEYS).max() < key_precision
    q = curve(np.linspace(2.0, 4.5, 51))
    assert q.shape == (51, 4)
    assert np.max(np.abs(np.linalg.norm(q, axis=-1) - 1)) < 1e-7


def test_native_times_methods_accept_non_uniform_times_the_others_refuse_them():
    times = np.array([0.0, 0.5, 2.0, 2.5, 4.0, 4.2])
    for name in ("rotation_spline", "bspline"):
        curve = METHODS[name](KEYS, times)
        assert rotation_angle(curve(times), KEYS).max() < key_precision
    for name in ("slerp", "squad", "bezier", "blend"):
        with pytest.raises(ValueError, match="times are not uniform"):
            METHODS[name](KEYS, times)


def test_uniform_times_is_the_index_curve_rescaled():
    chain = SlerpChain(KEYS)
    c = UniformTimes(chain, 1.0 + 0.25 * np.arange(6))
    assert np.allclose(c(np.array([1.1, 1.6])), chain(np.array([0.4, 2.4])), atol=1e-15)
    assert uniform_spacing([0.0, 0.1, 0.2]) == pytest.approx(0.1)


def test_rotation_spline_refuses_t_outside_its_domain():
    c = RotationSplineCurve(KEYS, np.arange(6.0))
    with pytest.raises(ValueError, match="t must lie in"):
        c(np.array([5.5]))
