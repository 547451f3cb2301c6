"""The proof engine never calls a false claim PROVEN, at any hash seed; true controls are PROVEN.

The claims are in tests/soundness_claims.py (at least 40 false ones: the
review's reproducers, branch cuts, √(x²), non-commutativity, derivatives and
bound variables, Floats, shapes, unsatisfiable assumptions, 0/0).
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from soundness_claims import FALSE, LOGZ, TRIVIAL, TRUE, verdict

import quatsym as qs

HERE = Path(__file__).resolve().parent


def test_there_are_at_least_seventy_false_claims():
    assert len(FALSE) >= 70  # 40 before issue 16, which added 30 more


@pytest.mark.parametrize("name", list(FALSE))
def test_false_claim_is_not_proven(name):
    try:
        proof = FALSE[name]()
    except (ValueError, TypeError) as exc:
        assert str(exc)  # refused, with a message
        return
    assert not proof.holds, repr(proof)
    assert proof.verdict in ("NOT PROVEN", "REFUTED", "TRIVIAL")
    assert repr(proof).startswith(proof.verdict + ": ")
    assert proof.reason
    with pytest.raises(qs.CertificateError):
        proof.check()
    with pytest.raises(qs.CertificateError):
        proof.to_coq()


@pytest.mark.parametrize("name", list(TRIVIAL))
def test_a_claim_sympy_built_as_zero_is_trivial_not_proven(name):
    proof = TRIVIAL[name]()
    assert proof.verdict == "TRIVIAL" and not proof and proof.certificate is None
    assert "nothing was checked" in repr(proof)


def test_refuted_claims_print_a_checked_counterexample():
    proof = FALSE["sin x = x"]()
    assert proof.verdict == "REFUTED" and not proof
    point, j, lhs, rhs = proof.counterexample
    assert j == 0 and lhs != rhs
    x = dict(point)[sp.Symbol("x", real=True)]
    assert abs(float(sp.sin(x)) - float(sp.sympify(lhs.strip("≈ ")))) < 1e-9
    assert "counterexample: x = " in repr(proof) and "left side = " in repr(proof)


def test_not_proven_hints_at_a_witness():
    proof = FALSE["sign(sin(u + log 4 − 2 log 2)) = −1 given u = 0"]()
    assert proof.verdict == "NOT PROVEN" and "witness" in proof.reason


@pytest.mark.parametrize("name", list(TRUE))
def test_true_control_is_proven_and_its_certificate_checks(name):
    proof = TRUE[name]()
    assert proof.holds, repr(proof)
    assert proof.check() is True


@pytest.mark.parametrize("seed", ["1", "12345"])
def test_verdicts_do_not_depend_on_the_hash_seed(seed):
    expected = [verdict(n, m) for table in (FALSE, TRUE, TRIVIAL) for n, m in table.items()]
    env = {**os.environ, "PYTHONHASHSEED": seed}
    out = subprocess.run([sys.executable, str(HERE / "soundness_claims.py")], env=env, capture_output=True,
                         text=True, check=True, cwd=HERE)
    assert out.stdout.splitlines() == expected


# --------------------------------------------------------------------------
# random polynomial identities: proven as stated, never with a perturbation
# --------------------------------------------------------------------------

X, Y, Z = sp.symbols("x y z", real=True)
MONOMIALS = [sp.S.One, X, Y, Z, X * Y, X**2, Y * Z, X * Z**2, X**2 * Y]
coefficients = st.lists(st.integers(-3, 3), min_size=len(MONOMIALS), max_size=len(MONOMIALS))


def _poly(cs):
    return sum(c * m for c, m in zip(cs, MONOMIALS, strict=True))


@settings(max_examples=25, deadline=None)
@given(coefficients, coefficients, st.integers(0, len(MONOMIALS) - 1), st.integers(1, 5))
def test_random_product_identity(a, b, which, size):
    A, B = _poly(a), _poly(b)
    proof = qs.prove_equal(A * B, sp.expand(A * B))
    assert proof or (proof.verdict == "TRIVIAL" and A * B - sp.expand(A * B) == 0)
    assert not qs.prove_equal(A * B, sp.expand(A * B) + size * MONOMIALS[which])


@settings(max_examples=20, deadline=None)
@given(coefficients, coefficients, st.integers(0, len(MONOMIALS) - 1), st.integers(1, 5))
def test_random_identity_modulo_the_unit_sphere(a, b, which, size):
    sphere = qs.Constraint(X**2 + Y**2 + Z**2 - 1, "unit sphere")
    A, B = _poly(a), _poly(b)
    lhs = sp.expand(A * (X**2 + Y**2 + Z**2) + B)
    proof = qs.prove_equal(lhs, A + B, [sphere])
    assert proof or (proof.verdict == "TRIVIAL" and lhs - (A + B) == 0)
    # a nonzero monomial never vanishes on the whole sphere, so the perturbed claim is false
    assert not qs.prove_equal(lhs, A + B + size * MONOMIALS[which], [sphere])


@settings(max_examples=20, deadline=None)
@given(st.integers(-4, 4), st.integers(1, 4), st.integers(1, 3))
def test_random_trigonometric_identity(c, n, m):
    lhs = sp.sin(n * X + m * Y) + c * sp.cos(n * X) ** 2
    rhs = sp.expand_trig(sp.sin(n * X + m * Y)) + c * (1 - sp.sin(n * X) ** 2)
    assert qs.prove_equal(lhs, rhs)
    assert not qs.prove_equal(lhs, rhs + sp.sin(X) * sp.cos(Y) / 7)


# --------------------------------------------------------------------------
# exact zeros in disguise inside sign / floor / ceiling / atan2: never PROVEN wrongly
# --------------------------------------------------------------------------

U = sp.Symbol("u", real=True)
small = st.integers(2, 9)


@st.composite
def disguised_zeros(draw):
    """log(ab) − log a − log b, cosh²c − sinh²c − 1, or √(a² + b + 2a√b) − a − √b (a, b > 0 rationals)."""
    kind = draw(st.sampled_from(["log", "hyperbolic", "radical"]))
    a, b = draw(small), draw(small)
    if kind == "log":
        return sp.log(a * b) - sp.log(a) - sp.log(b)
    if kind == "hyperbolic":
        return sp.cosh(sp.Rational(a, b)) ** 2 - sp.sinh(sp.Rational(a, b)) ** 2 - 1
    return sp.sqrt(a**2 + b + 2 * a * sp.sqrt(b)) - a - sp.sqrt(b)


@settings(max_examples=20, deadline=None)
@given(disguised_zeros(), st.sampled_from(["sign∘sin", "floor", "ceiling", "atan2"]), st.sampled_from([-1, 1]))
def test_disguised_zeros_inside_branching_functions_are_never_proven(zero, where, side):
    inner = U + zero
    claim, wrong = {"sign∘sin": (sp.sign(sp.sin(inner)), side), "floor": (sp.floor(inner), side),
                    "ceiling": (sp.ceiling(inner), side), "atan2": (sp.atan2(inner, -1), side * sp.pi)}[where]
    if where == "atan2" and side == 1:
        wrong = -sp.pi  # the true value is π
    proof = qs.prove_equal(claim, wrong, [qs.Constraint(U)])
    assert not proof, repr(proof)
    assert proof.verdict in ("NOT PROVEN", "REFUTED")


@settings(max_examples=10, deadline=None)
@given(disguised_zeros())
def test_disguised_zeros_make_no_range_and_no_point(zero):
    theta = sp.Symbol("theta", real=True)
    with pytest.raises(ValueError, match="cannot decide|empty"):
        qs.AngleRange(theta, zero, 0, open_lo=True)
    # u = 0 and sign(u + Z) = 1 is unsatisfiable: never shown satisfiable
    with pytest.raises(ValueError, match="satisfiable"):
        qs.prove_equal(U, 1, [qs.Constraint(U), qs.Constraint(sp.sign(U + zero) - 1)])


def test_the_disguised_zero_of_the_issue_is_a_zero():
    assert sp.N(LOGZ, 50) == 0 or abs(sp.N(LOGZ, 50)) < 1e-45
