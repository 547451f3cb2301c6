"""Tests for quatsym.keysets: strata vary turn and step independently; the gallery's cases are what they say."""

import numpy as np
import pytest

from quatsym import numeric as qn
from quatsym.keysets import STEP_STRATA, TURN_STRATA, hard_keys, small_circle, step_and_turn, stratified_keys

angle_precision = 1e-9


def test_every_cell_draws_its_turns_and_steps_from_its_ranges():
    s = stratified_keys(count=100, n_keys=8, seed=3)
    assert s.keys.shape == (len(TURN_STRATA), len(STEP_STRATA), 100, 8, 4)
    assert len(TURN_STRATA) >= 3 and len(STEP_STRATA) >= 3 and TURN_STRATA[0] == (0.0, 10.0)
    phi, psi = (np.degrees(a) for a in step_and_turn(s.keys))
    for ti, (lo, hi) in enumerate(TURN_STRATA):
        assert np.all((psi[ti] >= lo - angle_precision) & (psi[ti] <= hi + angle_precision))
    for si, (lo, hi) in enumerate(STEP_STRATA):
        assert np.all((phi[:, si] >= lo - angle_precision) & (phi[:, si] <= hi + angle_precision))
    # independence: the step distribution is the same in every turn stratum
    medians = np.median(phi.reshape(len(TURN_STRATA), len(STEP_STRATA), -1), axis=-1)
    assert np.allclose(medians, medians[0], rtol=0.05)
    assert np.allclose(np.linalg.norm(s.keys, axis=-1), 1, atol=1e-14)
    assert np.all(np.sum(s.keys[..., 1:, :] * s.keys[..., :-1, :], axis=-1) > 0)  # sign-consistent


def test_strata_are_seeded_and_checked():
    assert np.array_equal(stratified_keys(3, 5, seed=1).keys, stratified_keys(3, 5, seed=1).keys)
    assert stratified_keys(3, 5, seed=1).labels()[0][0] == "turn 0-10 deg, step 5-15 deg"
    with pytest.raises(ValueError, match="n_keys must be an integer >= 3"):
        stratified_keys(3, 2)
    with pytest.raises(ValueError, match="0 <= lo <= hi <= 180"):
        stratified_keys(3, 5, turns=((10.0, 200.0),))
    with pytest.raises(TypeError, match="sequence of \\(lo, hi\\) ranges"):
        stratified_keys(3, 5, steps=(5.0,))


def test_gallery_cases_have_the_stated_geometry():
    g = hard_keys()
    assert set(g) == {
        "nod",
        "hold_exact",
        "hold_float32",
        "near_repeat",
        "aba",
        "slow_dense",
        "far_apart",
        "one_circle",
        "antipodal_arcs",
    }
    phi, psi = step_and_turn(g["nod"].keys)
    assert np.allclose(np.degrees(phi), [23, 17, 23, 18]) and np.allclose(np.degrees(psi), 180)
    assert np.array_equal(g["hold_exact"].keys[2], g["hold_exact"].keys[3])
    gap = np.linalg.norm(g["hold_float32"].keys[3] - g["hold_float32"].keys[2])
    assert 1e-9 < gap < 1e-7
    assert np.degrees(step_and_turn(g["near_repeat"].keys)[0][2]) == pytest.approx(0.01, rel=1e-6)
    aba = g["aba"].keys
    assert np.array_equal(aba[0], aba[2]) and np.array_equal(aba[1], aba[3])
    assert np.allclose(np.degrees(step_and_turn(g["slow_dense"].keys)[0]), 0.05)
    assert np.allclose(np.degrees(step_and_turn(g["far_apart"].keys)[0]), 150)
    for case in g.values():
        assert np.allclose(np.linalg.norm(case.keys, axis=-1), 1, atol=1e-15), case.name
        assert case.note


def test_one_circle_keys_lie_on_one_small_circle_that_is_not_great():
    case = hard_keys()["one_circle"]
    k = case.keys
    # the keys span a 3-dimensional affine plane section: all lie on one hyperplane ⟨c, q⟩ = cos ρ
    centred = k - k.mean(axis=0)
    assert np.linalg.svd(centred, compute_uv=False)[-1] < 1e-12  # rank 2: on one 2-plane of R⁴
    assert np.linalg.norm(k.mean(axis=0)) > 0.1  # not through the origin: a small circle
    assert case.truth is not None and case.truth.shape == (2401, 4)


def test_antipodal_arc_keys_are_off_the_great_circle_with_key_0_between_keys_1_and_2():
    k = hard_keys()["antipodal_arcs"].keys
    assert np.linalg.svd(k, compute_uv=False)[-2] > 1e-4  # not on one great circle (a 2-plane through 0)
    angle = lambda a, b: np.arccos(np.clip(abs(np.dot(a, b)), 0, 1))  # noqa: E731
    assert angle(k[1], k[0]) + angle(k[0], k[2]) == pytest.approx(angle(k[1], k[2]), abs=1e-5)


def test_small_circle_refuses_non_orthonormal_frames():
    e = np.eye(4)
    with pytest.raises(ValueError, match="orthonormal"):
        small_circle(e[0], e[0], e[1], 0.5, [0.0])
    assert np.allclose(np.linalg.norm(small_circle(e[0], e[1], e[2], 0.5, np.linspace(0, 6, 7)), axis=-1), 1)
    assert np.allclose(qn.norm(small_circle(e[0], e[1], e[2], 0.5, [1.0])), 1)


def test_gentle_walks_turn_by_at_most_60_degrees_and_take_no_fallback():
    import quatsym as qs
    from quatsym.keysets import gentle_walks

    rng = np.random.default_rng(3)
    unit = lambda a: a / np.linalg.norm(a, axis=-1, keepdims=True)  # noqa: E731
    n = 300
    keys = gentle_walks(qn.random_unit_quaternions(n, seed=3), unit(rng.normal(size=(n, 3))),
                        unit(rng.normal(size=(4, n, 3))))
    assert keys.shape == (n, 5, 4) and np.allclose(np.linalg.norm(keys, axis=-1), 1)
    phi, psi = step_and_turn(keys)
    assert np.degrees(psi).max() <= 60 + 1e-9
    assert np.all((phi >= 0.3 - 1e-12) & (phi <= 0.9 + 1e-12))  # rotation angle 2·0.3·|e + r/2| ∈ [0.3, 0.9]
    assert not any(qs.CircularBlend(k).fallbacks for k in keys)
