"""Tests for quatsym.sweeps at a small size: the stratified sweep, the gallery table, evaluation cost."""

import numpy as np
import pytest

import quatsym as qs
from quatsym.keysets import hard_keys, stratified_keys
from quatsym.methods import METHODS
from quatsym.sweeps import MEASURES, evaluation_cost, gallery_table, measure_samples, segment_samples, stratified_sweep


def test_measures_of_a_slerp_chain_are_its_key_angles():
    keys = stratified_keys(count=2, n_keys=5, seed=0).keys[1, 2]
    times = np.arange(5.0)
    q = np.stack([segment_samples(METHODS["slerp"](k, times), times, 8) for k in keys])
    r = measure_samples(q, keys)
    assert set(r) == set(MEASURES)
    assert np.allclose(r["path_ratio"], 1, atol=1e-12) and np.all(r["excursion"] < 1e-7)
    assert np.all(r["max_jump"] > 0.1) and np.all(r["energy"] < 1e-12)


def test_small_stratified_sweep_has_every_cell_and_the_smooth_methods_beat_slerp_on_fair_energy():
    keys = stratified_keys(count=3, n_keys=6, seed=1)
    chosen = {k: METHODS[k] for k in ("slerp", "squad", "bspline")}
    sw = stratified_sweep(keys, chosen, m=8)
    assert sw.values["energy"].shape == (3, 4, 3, 3) and not sw.refused.any()
    st = sw.statistics("fair_energy", relative_to="slerp")
    assert np.all(st["median"][1:] < 1) and np.all(st["median"][0] == 1)
    assert np.all(st["worst"] >= st["p95"]) and np.all(st["p95"] >= st["median"])
    # the nearest point of the slerp chain is never farther than its point at the same t
    assert np.all(sw.values["excursion"] <= sw.values["slerp_distance"] + 1e-12)
    assert np.all(sw.values["slerp_distance"][0] < 1e-12)
    worst = st["worst_index"][2]
    ratio = sw.values["fair_energy"][2] / sw.values["fair_energy"][0]
    assert np.allclose(np.take_along_axis(ratio, worst[..., None], -1)[..., 0], st["worst"][2])


def test_gallery_table_reports_refusals_and_the_circle_case():
    g = hard_keys()
    rows = gallery_table({k: g[k] for k in ("hold_exact", "one_circle")}, {k: METHODS[k] for k in ("slerp", "blend")})
    by = {(r["case"], r["method"]): r for r in rows}
    # an exact hold is a pause (a documented fallback of the blend), not a refusal, for both methods
    assert by["hold_exact", "blend"]["refused"] == by["hold_exact", "slerp"]["refused"] == ""
    assert any(f.reason == "hold" for f in qs.CircularBlend(g["hold_exact"].keys).fallbacks)
    with pytest.raises(ValueError, match="hold"):
        qs.CircularBlend(g["hold_exact"].keys, hold="raise")
    # the circular blend reproduces keys on one circle; slerp cuts across it
    assert by["one_circle", "blend"]["truth_distance"] < 1e-6 < by["one_circle", "slerp"]["truth_distance"]


def test_evaluation_cost_measures_every_method():
    cost = evaluation_cost({k: METHODS[k] for k in ("slerp", "bspline")}, samples=2000)
    assert set(cost) == {"slerp", "bspline"}
    assert all(isinstance(v, float) and np.isfinite(v) and v > 0 for v in cost.values())
