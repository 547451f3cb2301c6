"""Tests for quatsym.shape: distance to the nearest point of another sampled curve, timing factored out."""

import numpy as np
import pytest

from quatsym import numeric as qn
from quatsym.measures import rotation_angle
from quatsym.shape import directed_distances, shape_distance

exact_precision = 1e-12


def arc(s, axis=(0.0, 0.0, 1.0)):
    return qn.exp(np.asarray(s)[:, None] * np.asarray(axis))


def test_a_point_on_an_arc_has_distance_zero_and_a_point_off_it_the_angle_to_it():
    samples = arc(np.array([0.0, 0.4, 1.0]))
    on = arc(np.array([0.13, 0.77]))
    assert directed_distances(on, samples).max() < exact_precision
    off = qn.multiply(on, qn.exp([0.05, 0.0, 0.0]))  # rotated by 0.1 about x, orthogonal to the arc's z
    assert np.allclose(directed_distances(off, samples), 0.1, atol=1e-6)


def test_the_distance_is_sign_invariant_and_takes_the_nearest_end_beyond_the_arc():
    samples = arc(np.array([0.0, 0.5]))
    p = arc(np.array([0.8]))
    assert np.allclose(directed_distances(p, samples), 2 * 0.3, atol=exact_precision)
    assert np.allclose(directed_distances(-p, samples), 2 * 0.3, atol=exact_precision)
    flipped = samples * np.array([[1.0], [-1.0]])  # the other curve's samples with mixed signs
    assert np.allclose(directed_distances(p, flipped), 2 * 0.3, atol=exact_precision)


def test_distance_is_never_more_than_to_any_sample_and_matches_a_dense_search():
    rng = np.random.default_rng(0)
    samples = qn.normalize(np.cumsum(rng.standard_normal((30, 4)) * 0.05, axis=0) + [1, 0, 0, 0])
    p = qn.normalize(samples[:-1] + 0.03 * rng.standard_normal((29, 4)))
    d = directed_distances(p, samples)
    to_samples = rotation_angle(p[:, None], samples[None]).min(axis=1)
    assert np.all(d <= to_samples + exact_precision)
    s = np.linspace(0, 1, 2001)[:, None, None]
    dense = qn.normalize((1 - s) * samples[None, :-1] + s * samples[None, 1:]).reshape(-1, 4)
    assert np.allclose(d, rotation_angle(p[:, None], dense[None]).min(axis=1), atol=1e-6)


def test_shape_distance_is_symmetric_and_ignores_timing():
    a = arc(np.linspace(0, 1, 41))
    b = arc(np.linspace(0, 1, 41) ** 3)
    assert shape_distance(a, b) < 1e-7
    c = arc(np.linspace(0, 1.2, 41))  # runs 0.2 further: Hausdorff distance 2·0.2
    assert shape_distance(a, c) == pytest.approx(0.4, abs=1e-9)
    assert shape_distance(c, a) == pytest.approx(shape_distance(a, c), abs=1e-15)


def test_bad_samples_are_refused():
    with pytest.raises(ValueError, match=r"points must have shape \(N, 4\)"):
        directed_distances(np.zeros(4), arc(np.array([0.0, 1.0])))
    with pytest.raises(ValueError, match="samples must be unit quaternions"):
        directed_distances(arc(np.array([0.0])), 2 * arc(np.array([0.0, 1.0])))
    with pytest.raises(ValueError, match="NaN or infinite"):
        directed_distances(np.full((1, 4), np.nan), arc(np.array([0.0, 1.0])))
