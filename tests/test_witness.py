"""Tests of quatsym.verify.witness: relative tolerances, special points, strict callables."""

import math

import numpy as np
import pytest
import sympy as sp

import quatsym as qs

t = sp.Symbol("t", real=True)
x, y, z = sp.symbols("x y z", real=True)
p = qs.symbolic_quaternion("p")
q = qs.symbolic_quaternion("q")


class TestTolerance:
    def test_true_identity_is_witnessed(self):
        w = qs.witness(sp.sin(t) ** 2 + sp.cos(t) ** 2 - 1, {t: qs.Uniform(-5, 5)}, n=500, seed=1)
        assert w.holds and w.n == 500 and w.n_special == 3 and w.max_error < 1e-14
        assert repr(w).startswith("WITNESSED") and "503 samples (500 random), seed 1" in repr(w)
        assert "tolerance 1e-12·scale + 1e-13, scale = Σ|terms| ≤ 1e11·max(1, |value|)" in repr(w)

    def test_a_small_absolute_error_at_scale_one_fails(self):
        w = qs.witness(sp.sin(t) ** 2 + sp.cos(t) ** 2 - 1 + sp.Float(5e-10), {t: qs.Uniform(-1, 1)})
        assert not w.holds and "exceeds the tolerance" in repr(w)

    def test_a_relative_error_at_a_small_scale_fails(self):
        e = sp.Rational(1, 1000) * (1 + sp.Float(1e-7)) * sp.cos(t) - sp.Rational(1, 1000) * sp.cos(t)
        assert not qs.witness(e, {t: qs.Uniform(-1, 1)})

    def test_cancellation_of_large_terms_is_allowed_its_rounding(self):
        w = qs.witness((t + 1) ** 2 - t**2 - 2 * t - 1, {t: qs.Uniform(1e6, 1e7)})
        assert w.holds and w.max_error > 1e-6  # an absolute 1e-9 would have failed this true identity

    def test_exactly_cancelling_huge_terms_do_not_inflate_the_tolerance(self):
        # 10²⁰·(sin² + cos² − 1) + 5 is identically 5: Σ|terms| ≈ 2·10²⁰ would allow 2·10⁸
        w = qs.witness(10**20 * (sp.sin(t) ** 2 + sp.cos(t) ** 2 - 1) + 5, {t: qs.Uniform(-3, 3)})
        assert not w.holds and repr(w).startswith("FAILED")
        # the same with the huge terms kept apart (evaluate=False): identically 1/2, so it must fail too
        big = sp.Integer(10) ** 15
        kept = sp.Add(big * (t + 1), -big * t, -big, sp.Rational(1, 2), evaluate=False)
        assert len(kept.args) == 4
        w = qs.witness(kept, {t: qs.Uniform(0, 1)})
        assert not w.holds

    def test_a_callable_must_return_one_value_per_sample(self):
        with pytest.raises(TypeError, match="one value per sample"):
            qs.witness(lambda a: np.zeros((len(a), 0)), {"a": qs.Uniform(0, 1)})
        with pytest.raises(TypeError, match="one value per sample"):
            qs.witness(lambda a: np.zeros(3), {"a": qs.Uniform(0, 1)})

    def test_false_identity_fails(self):
        w = qs.witness(sp.sin(t) - t, {t: qs.Uniform(-1, 1)})
        assert not w.holds and w.max_error > 1e-3 and repr(w).startswith("FAILED")

    def test_callable_scale(self):
        big = qs.witness(lambda a: (a * 1e6) * (1 + 1e-13) - a * 1e6, {"a": qs.Uniform(1, 2)})
        assert not big.holds
        scaled = qs.witness(lambda a: (a * 1e6) * (1 + 1e-13) - a * 1e6, {"a": qs.Uniform(1, 2)},
                            scale=lambda a: a * 1e6)
        assert scaled.holds and "scale = given by scale=" in repr(scaled)


class TestSamples:
    def test_special_points_are_sampled(self):
        # ln|t| is finite at every random point but not at the special point 0
        w = qs.witness(lambda a: np.log(np.abs(a)) * 0, {"a": qs.Uniform(-1, 1)})
        assert not w.holds and w.nonfinite == 1 and "1 of 1003 samples are not finite" in repr(w)
        assert qs.witness(lambda a: np.log(np.abs(a)) * 0, {"a": qs.Uniform(-1, 1, endpoints=False)}).nonfinite == 1
        assert qs.witness(lambda a: np.log(np.abs(a)) * 0, {"a": qs.Uniform(0.5, 1)}).holds

    def test_unit_quaternion_special_points(self):
        assert len(qs.UnitQuaternions().special()) == 8
        only_pure = qs.UnitQuaternions(special=qs.UnitQuaternions.PURE_UNITS)
        assert len(only_pure.special()) == 6 and not np.any(np.abs(only_pure.special()[:, 0]) == 1)
        with pytest.raises(ValueError, match="unit quaternions"):
            qs.UnitQuaternions(special=[(1, 1, 0, 0)])

    def test_complex_values_fail_with_their_count(self):
        w = qs.witness(lambda a: np.sqrt(a - 1 + 0j), {"a": qs.Uniform(0, 2)})
        assert not w.holds and w.complex_values > 400 and "samples are complex" in repr(w)
        assert not qs.witness(lambda a: 1j * a, {"a": qs.Uniform(0.5, 1)})

    def test_a_callable_must_return_one_value_per_sample(self):
        for bad in (lambda a: np.array([]), lambda a: 0.0, lambda a: a[:10]):
            with pytest.raises(TypeError, match="one value per sample"):
                qs.witness(bad, {"a": qs.Uniform(0, 1)})

    def test_quaternion_vector_and_symbol_slots(self):
        assert qs.witness(qs.norm_squared(p * q) - 1, {p: qs.UnitQuaternions(), q: qs.UnitQuaternions()})
        assert not qs.witness(qs.norm_squared(p + q) - 1, {p: qs.UnitQuaternions(), q: qs.UnitQuaternions()})
        assert qs.witness(x**2 + y**2 + z**2 - 1, {(x, y, z): qs.UnitVectors()})

    def test_nan_is_a_failure_and_seeds_reproduce(self):
        assert not qs.witness(sp.log(t), {t: qs.Uniform(-2, -1)})
        a = qs.witness(sp.sin(t), {t: qs.Uniform(0, 1)}, seed=3).max_error
        assert a == qs.witness(sp.sin(t), {t: qs.Uniform(0, 1)}, seed=3).max_error

    def test_bad_arguments(self):
        with pytest.raises(ValueError, match="n >= 1"):
            qs.witness(t, {t: qs.Uniform(0, 1)}, n=0)
        with pytest.raises(ValueError, match="finite lo < hi"):
            qs.Uniform(1, 0)
        with pytest.raises(ValueError, match="finite lo < hi"):
            qs.Uniform(0, math.inf)
        with pytest.raises(ValueError, match="symbols but its sampler draws"):
            qs.witness(x, {(x, y): qs.UnitVectors()})
        with pytest.raises(ValueError, match="no sampler for the symbol"):
            qs.witness(x + y, {x: qs.Uniform(0, 1)})


def test_samplers_draw_the_right_sets():
    rng = np.random.default_rng(0)
    assert np.allclose(np.linalg.norm(qs.UnitQuaternions().draw(rng, 100), axis=1), 1)
    u = qs.Uniform(2, 3).draw(rng, 100)
    assert u.shape == (100, 1) and u.min() >= 2 and u.max() <= 3
    pts = qs.UniformPoints(-2, 3, 4).draw(rng, 500)
    assert pts.shape == (500, 4) and pts.min() >= -2 and pts.max() <= 3
    assert qs.UniformPoints(-2, 3, 4).special().shape == (4, 4)


@pytest.mark.parametrize("lo, hi", [(1, 1), (2, 1), (0, np.inf), (np.nan, 1)])
def test_uniform_points_bad_range(lo, hi):
    with pytest.raises(ValueError, match="finite lo < hi"):
        qs.UniformPoints(lo, hi, 3)


@pytest.mark.parametrize("dim", [0, 1, 2.5, "3"])
def test_uniform_points_bad_dim(dim):
    with pytest.raises(ValueError, match="integer dim >= 2"):
        qs.UniformPoints(0, 1, dim)


@pytest.mark.parametrize("option", [{"tolerance": math.inf}, {"tolerance": -1.0}, {"rtol": math.nan}, {"rtol": None}])
def test_tolerances_must_be_finite_and_nonnegative(option):
    t = sp.Symbol("t", real=True)
    with pytest.raises(ValueError, match="must be a finite number >= 0"):
        qs.witness(sp.sin(t) - t, {t: qs.Uniform(0, 1)}, **option)  # tolerance=inf would pass a false claim


def test_samplers_are_checked_before_sampling():
    t = sp.Symbol("t", real=True)
    for bad in (None, [qs.Uniform(0, 1)], {t: (0, 1)}):
        with pytest.raises(TypeError, match="must map each symbol"):
            qs.witness(t, bad)

    class FlatDraw(qs.Uniform):
        def draw(self, rng, n):
            return np.zeros(n)

    with pytest.raises(ValueError, match=r"FlatDraw.draw must return shape \(1000, 1\), got \(1000,\)"):
        qs.witness(t, {t: FlatDraw(0, 1)})


def test_witness_prints_its_error_as_a_share_of_the_tolerance_not_its_digits():
    """The printout bounds max error / tolerance by WITNESS_MARGIN: the same on every machine."""
    from quatsym.verify.witness import WITNESS_MARGIN

    t = sp.Symbol("t", real=True)
    w = qs.witness(sp.sin(t) ** 2 + sp.cos(t) ** 2 - 1, {t: qs.Uniform(-10, 10)})
    assert w.holds and 0 <= w.ratio < WITNESS_MARGIN
    assert "  max error / tolerance < 0.1; tolerance 1e-12·scale + 1e-13, scale = Σ|terms|" in repr(w)
    assert f"{w.max_error:.1e}" not in repr(w)
    # errors using a third of the tolerance: the witness holds, but its printout says the margin is missing
    near = qs.witness(lambda t: np.full(len(t), 3.7e-13), {"t": qs.Uniform(0, 1)})
    assert near.holds and near.ratio == pytest.approx(3.7e-13 / 1.1e-12)
    assert "max error / tolerance = 3.4e-01, NOT below 0.1" in repr(near)
