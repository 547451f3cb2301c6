"""Tests for quatsym.locality: how far a change to one key propagates."""

import numpy as np
import pytest

from quatsym.keysets import stratified_keys
from quatsym.locality import key_locality, segment_distance
from quatsym.methods import METHODS

KEYS = stratified_keys(count=1, n_keys=11, seed=4).keys[1, 1, 0]
TIMES = np.arange(11.0)


@pytest.mark.parametrize("name,reach", [("slerp", 1), ("squad", 2), ("bezier", 2), ("blend", 2)])
def test_local_methods_move_only_the_segments_near_the_key(name, reach):
    r = key_locality(METHODS[name], KEYS, TIMES, 5)
    assert r.reach == reach
    assert np.all(r.profile[r.distance >= reach] < 1e-9)
    assert np.all(r.profile[r.distance == 0] > 0.5)


@pytest.mark.parametrize("name", ["rotation_spline", "bspline"])
def test_global_splines_move_every_segment_with_geometric_decay(name):
    r = key_locality(METHODS[name], KEYS, TIMES, 5)
    assert r.reach >= 5
    by_distance = np.array([r.profile[r.distance == d].max() for d in range(1, 5)])
    ratios = by_distance[1:] / by_distance[:-1]
    assert np.all((ratios > 0.2) & (ratios < 0.35))  # about 2 − √3 ≈ 0.27 per segment beyond the first


def test_segment_distance_and_bad_index():
    assert segment_distance(5, 0).tolist() == [0, 1, 2, 3]
    assert segment_distance(5, 4).tolist() == [3, 2, 1, 0]
    with pytest.raises(ValueError, match="index must be a key index"):
        key_locality(METHODS["slerp"], KEYS, TIMES, 11)
    with pytest.raises(ValueError, match="angle must be a positive"):
        key_locality(METHODS["slerp"], KEYS, TIMES, 3, angle=0.0)
