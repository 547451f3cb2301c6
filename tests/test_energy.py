"""Tests for quatsym.energy: energy that counts the jumps of ω at the keys."""

import numpy as np
import pytest

from quatsym.energy import fair_energy
from quatsym.keysets import stratified_keys
from quatsym.measures import curve_measures
from quatsym.methods import METHODS
from quatsym.sweeps import segment_samples

KEYS = stratified_keys(count=4, n_keys=6, seed=8).keys[0, 1]  # gently turning, medium steps
TIMES = np.arange(6.0)


def measures(name):
    return curve_measures(np.stack([segment_samples(METHODS[name](k, TIMES), TIMES, 32) for k in KEYS]))


def test_total_is_smooth_energy_plus_jumps_squared_over_epsilon():
    c = measures("slerp")
    for eps in (0.01, 0.1):
        e = fair_energy(c, eps)
        assert np.allclose(e.impulse, (c.velocity_jump**2).sum(axis=-1) / eps, rtol=1e-15)
        assert np.allclose(e.total, e.smooth + e.impulse, rtol=1e-15)
        assert e.jumps.shape == (4, 4)


def test_a_c1_curve_pays_almost_nothing_for_jumps_and_a_c0_one_does():
    slerp, squad = fair_energy(measures("slerp")), fair_energy(measures("squad"))
    assert np.all(slerp.smooth < 1e-12)  # slerp looks free when the jumps are ignored
    assert np.all(slerp.total > squad.total)  # and is not, once they count
    assert np.all(squad.jumps.max(axis=-1) < 0.05 * slerp.jumps.max(axis=-1))


def test_bad_arguments_are_refused():
    with pytest.raises(ValueError, match="epsilon must be a positive time"):
        fair_energy(measures("slerp"), -1.0)
    with pytest.raises(TypeError, match="measures must be a CurveMeasures"):
        fair_energy(np.zeros(3))  # type: ignore[arg-type]
