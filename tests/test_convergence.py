"""Tests for quatsym.convergence: errors against a known motion and the measured order."""

import numpy as np
import pytest

from quatsym.convergence import EXACT, convergence_order, convergence_study, shape_errors, time_errors
from quatsym.methods import METHODS
from quatsym.motions import RotationProduct, key_ladder, random_motions

exact_precision = 1e-12


def test_order_fit_recovers_a_power_law_and_is_vectorized():
    h = np.array([0.5, 0.25, 0.125, 0.0625])
    e = np.stack([2 * h**2, 0.1 * h**4])
    p, c = convergence_order(h, e)
    assert np.allclose(p, [2, 4], atol=exact_precision) and np.allclose(c, [2, 0.1], rtol=1e-12)
    with pytest.raises(ValueError, match="at least two spacings"):
        convergence_order([0.1], [1.0])


def test_slerp_reproduces_a_steady_spin_but_not_a_wobbling_one():
    spin = RotationProduct.steady([1.0, 0, 0, 0], [0.0, 0.6, 0.8], 1.2)
    times = np.linspace(0, 4, 9)
    t = np.linspace(0, 4, 97)
    assert time_errors(METHODS["slerp"](spin(times), times), spin, t).max() < exact_precision
    wobble = RotationProduct([1.0, 0, 0, 0], [[0.0, 0.6, 0.8]], [1.2], [0.4], [1.5], [0.0])
    curve = METHODS["slerp"](wobble(times), times)
    # same great circle, other speed: a time error, but no shape error
    assert time_errors(curve, wobble, t).max() > 1e-3
    assert shape_errors(curve, wobble, t, (0.0, 4.0)).max() < 1e-9


def test_slerp_chain_converges_at_second_order_in_time_and_shape():
    m = random_motions(1, seed=1)[0]
    lad = key_ladder(m, (0.0, 4.0), 8, 3)
    t = np.linspace(0, 4, 257)
    et = [time_errors(METHODS["slerp"](k, tt), m, t).max() for k, tt in zip(lad.keys, lad.times, strict=True)]
    es = [shape_errors(METHODS["slerp"](k, tt), m, t, (0, 4)).max() for k, tt in zip(lad.keys, lad.times, strict=True)]
    assert convergence_order(lad.spacings, et)[0] == pytest.approx(2, abs=0.15)
    assert convergence_order(lad.spacings, es)[0] == pytest.approx(2, abs=0.15)
    assert np.all(np.array(es) <= np.array(et) + 1e-15)  # the closest point is never farther than equal t


def test_the_study_on_a_small_ensemble_orders_the_methods_by_their_interior_order():
    chosen = {k: METHODS[k] for k in ("slerp", "squad", "rotation_spline")}
    study = convergence_study(random_motions(3, seed=0), chosen, levels=3)
    assert study.time.shape == (3, 3, 3) and not any(study.refused.values())
    orders = np.median(study.orders("time_interior"), axis=1)
    assert orders[0] == pytest.approx(2, abs=0.3)
    assert orders[1] == pytest.approx(3, abs=0.4)
    assert orders[2] > 3.5
    assert np.all(study.shape <= study.time + 1e-12)
    summary = study.summary()
    assert set(summary) == set(chosen) and summary["squad"]["median_fine"] < summary["squad"]["median_coarse"]


def test_refusals_are_recorded_and_exact_reproduction_has_no_order():
    def refuse(keys, times):
        raise ValueError("no")

    one, zero = np.ones((2, 1)), np.zeros((2, 1))
    spin = RotationProduct(np.array([[1.0, 0, 0, 0]] * 2), np.array([[[0, 0, 1.0]]] * 2), one, zero, one, zero)
    study = convergence_study(spin, {"slerp": METHODS["slerp"], "refuse": refuse}, levels=2)
    assert len(study.refused["refuse"]) == 4 and np.all(np.isnan(study.time[1]))
    assert np.all(study.time[0] <= EXACT) and np.all(np.isnan(study.orders("time")))
    with pytest.raises(ValueError, match="one batch axis"):
        convergence_study(spin[0])
