"""Tests for quatsym.keys: every accepted form of keys becomes one Keys value; bad keys and times are refused."""

import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation
from sympy.algebras.quaternion import Quaternion

from quatsym import numeric as qn
from quatsym.keys import Keys, is_rotation, parse_keys, parse_times, unit_tolerance

KEYS = qn.random_unit_quaternions(5, seed=4)


def test_float64_keys_are_kept_as_given_with_default_times():
    k = parse_keys(KEYS)
    assert isinstance(k, Keys) and k.n == 5 and k.exact is None and not k.shortest_path
    assert np.array_equal(k.values, KEYS) and np.array_equal(k.times, np.arange(5.0))
    assert np.array_equal(k.durations, np.ones(4)) and np.array_equal(k.signs, np.ones(5))


@pytest.mark.parametrize("dtype", [np.float32, np.float16])
def test_low_precision_keys_are_normalized_in_float64_with_a_dtype_tolerance(dtype):
    k = parse_keys(KEYS.astype(dtype))
    assert k.values.dtype == np.float64 and k.dtype == np.dtype(dtype) and k.tolerance == unit_tolerance(dtype)
    assert np.allclose(np.linalg.norm(k.values, axis=1), 1, rtol=0, atol=4e-16)
    assert np.abs(k.values - KEYS).max() < 10 * np.finfo(dtype).eps


def test_float64_keys_off_unit_beyond_the_tolerance_are_refused():
    with pytest.raises(ValueError, match="unit"):
        parse_keys(KEYS * (1 + 1e-6))


def test_exact_keys_are_kept_exactly_or_converted():
    h = sp.Rational(1, 2)
    exact = [Quaternion(1, 0, 0, 0), Quaternion(h, h, h, h), Quaternion(0, 1, 0, 0)]
    k = parse_keys(exact)
    assert k.exact == tuple(exact) and k.dtype == np.float64
    assert np.array_equal(k.values, np.array([[1, 0, 0, 0], [0.5] * 4, [0, 1, 0, 0]]))
    assert parse_keys(exact, exact=False).exact is None


def test_scalar_last_rows():
    assert np.array_equal(parse_keys(KEYS[:, [1, 2, 3, 0]], scalar_first=False).values, KEYS)


def test_a_rotation_implies_shortest_path_and_is_scalar_last():
    rot = Rotation.from_quat(KEYS[:, [1, 2, 3, 0]])  # scipy: scalar last
    k = parse_keys(rot)
    assert k.from_rotation and k.shortest_path and is_rotation(rot) and not is_rotation(KEYS)
    assert np.all(np.sum(k.values[:-1] * k.values[1:], axis=1) >= 0)
    assert np.allclose(np.abs(np.sum(k.values * KEYS, axis=1)), 1)  # the same rotations, up to sign


def test_shortest_path_flips_signs_and_records_them():
    flipped = KEYS.copy()
    flipped[2:] *= -1
    k = parse_keys(flipped, shortest_path=True)
    assert np.all(np.sum(k.values[:-1] * k.values[1:], axis=1) >= 0)
    assert np.array_equal(k.values, flipped * k.signs[:, None])


def test_times():
    k = parse_keys(KEYS, times=[0.0, 0.5, 2.0, 2.25, 4.0])
    assert np.array_equal(k.durations, [0.5, 1.5, 0.25, 1.75])
    with pytest.raises(ValueError, match="strictly increasing"):
        parse_times([0, 1, 1, 2, 3], 5, "f")
    with pytest.raises(ValueError, match=r"shape \(5,\)"):
        parse_times([0, 1, 2], 5, "f")
    with pytest.raises(ValueError, match="not finite"):
        parse_times([0, 1, np.nan, 3, 4], 5, "f")
    with pytest.raises(TypeError, match="real numbers"):
        parse_times("0 1 2 3 4", 5, "f")


@pytest.mark.parametrize(
    ("bad", "error", "match"),
    [
        ({"a": 1}, TypeError, "must be an \\(n, 4\\) array"),
        (KEYS[:1], ValueError, "2"),
        (KEYS[:, :3], ValueError, "4"),
        (np.where(np.eye(5, 4, dtype=bool), np.nan, KEYS), ValueError, "finite"),
    ],
)
def test_bad_keys_are_refused_with_a_message_that_names_the_problem(bad, error, match):
    with pytest.raises(error, match=match):
        parse_keys(bad)


def test_an_unsupported_object_gets_a_one_line_message():
    with pytest.raises(TypeError) as info:
        parse_keys(object())
    assert "\n" not in str(info.value) and len(str(info.value)) < 300


def test_flags_must_be_bools():
    with pytest.raises(TypeError, match="shortest_path"):
        parse_keys(KEYS, shortest_path=0)
    with pytest.raises(TypeError, match="scalar_first"):
        parse_keys(KEYS, scalar_first=None)
