"""Tests for quatsym.kinds, the one boundary between the exact and the float path (issue 12, point 3)."""

from fractions import Fraction

import numpy as np
import pytest
import sympy as sp

import quatsym as qs
from quatsym import numeric as qn
from quatsym.kinds import (
    Kind,
    describe,
    float_array,
    is_exact,
    is_float,
    is_symbolic,
    kind_of,
    require_exact_or_symbolic,
    require_single_parameter,
    symbols_of,
)

t = sp.Symbol("t", real=True)
P, Q = qs.symbolic_quaternion("p"), qs.symbolic_quaternion("q")
h = sp.Rational(1, 2)
#: float agreement of the two paths on the same points
PRECISION = 1e-12

# the inputs: float numpy arrays of unit quaternions
np_p = np.array([1.0, 0, 0, 0])
np_q = np.array([0.5, 0.5, 0.5, 0.5])


# ---- classification ------------------------------------------------------------------------


@pytest.mark.parametrize(
    "x",
    [
        1,
        np.int64(3),
        True,
        Fraction(1, 3),
        sp.Rational(3, 5),
        sp.sqrt(2) / 2,
        sp.pi,
        (1, 0, 0, 0),
        [[1, 0], [0, 1]],
        np.array([1, 0, 0, 0]),
        np.array([[1, 0, 0, 0], [0, 1, 0, 0]], dtype=np.int32),
        np.array([sp.Rational(1, 2), 1], dtype=object),
        qs.Quaternion(h, h, h, h),
        sp.Matrix([1, 2, 3]),
    ],
)
def test_exact(x):
    assert kind_of(x) is Kind.EXACT and is_exact(x) and not is_float(x) and not is_symbolic(x)


@pytest.mark.parametrize(
    "x",
    [
        0.5,
        np.float64(0.5),
        np.float32(0.5),
        sp.Float(0.5),
        sp.sqrt(2) * sp.Float(0.5),
        (1, 0.0, 0, 0),
        np.array([1.0, 0, 0, 0]),
        np.zeros((3, 4)),
        np.array([sp.Rational(1, 2), 0.5], dtype=object),
        qs.Quaternion(sp.Float(1), 0, 0, 0),
        qs.from_array([0.6, 0.8, 0, 0]),
        [qs.Quaternion(1, 0, 0, 0), (0.6, 0.8, 0, 0)],
    ],
)
def test_float(x):
    assert kind_of(x) is Kind.FLOAT and is_float(x)


@pytest.mark.parametrize(
    "x",
    [
        t,
        t + 1,
        sp.Float(0.5) * t,
        P,
        (1, 0.5, t, 0),
        np.array([t, 1.0], dtype=object),
        sp.Function("theta")(t),
        sp.Function("f")(1),
        sp.Matrix([t, 0, 0]),
    ],
)
def test_symbolic(x):
    assert kind_of(x) is Kind.SYMBOLIC and is_symbolic(x)


def test_integer_numpy_arrays_are_exact_like_integer_lists():
    assert kind_of(np.array([0, 1, 0, 0])) is kind_of([0, 1, 0, 0]) is Kind.EXACT
    assert qs.exp(np.array([0, 0, 0])) == qs.exp([0, 0, 0]) == qs.Quaternion(1, 0, 0, 0)
    assert qs.slerp(np.array([1, 0, 0, 0]), np.array([0, 1, 0, 0]), h) == qs.slerp(
        (1, 0, 0, 0), (0, 1, 0, 0), h
    )
    blend = qs.CircularBlend(np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]))
    assert blend.exact_keys == (qs.Quaternion(1, 0, 0, 0), qs.Quaternion(0, 1, 0, 0), qs.Quaternion(0, 0, 1, 0))
    assert qs.CircularBlend(np.eye(3, 4)).exact_keys is None


def test_non_numbers_are_refused():
    for bad in ("a", None, ["1", 0], object()):
        with pytest.raises(TypeError, match="cannot classify"):
            kind_of(bad)
    with pytest.raises(TypeError, match="cannot classify a numpy array of dtype <U1"):
        kind_of(np.array(["a"]))


def test_symbols_and_descriptions():
    assert symbols_of([P, t]) == [*qs.components(P), t]
    assert symbols_of(sp.Function("f")(1)) == [sp.Function("f")(1)]
    assert describe(np.float64(0.5)) == "a numpy float64"
    assert describe(qs.from_array([1, 0, 0, 0])) == "a Quaternion with float components"
    assert describe(np.array(0.5)) == "a numpy float64 scalar"


# ---- the exact maps refuse floats, naming the twin ----------------------------------------


def test_qs_slerp_of_float_arrays_names_numeric_slerp():
    with pytest.raises(TypeError) as err:
        qs.slerp(np_p, np_q, 0.5)
    assert str(err.value) == (
        "quatsym.slerp takes exact or symbolic input; got a float array for p — use "
        "quatsym.numeric.slerp for floats, or sympy.Rational for exact numbers"
    )


def test_qs_slerp_of_an_array_of_t_names_numeric_slerp():
    with pytest.raises(TypeError, match="quatsym.slerp takes one value of t .* use quatsym.numeric.slerp"):
        qs.slerp(P, Q, np.linspace(0, 1, 3))
    with pytest.raises(TypeError, match="an array of 2 values"):
        qs.slerp((1, 0, 0, 0), (0, 1, 0, 0), [0, h])
    # a 0-d array is one value
    assert qs.slerp((1, 0, 0, 0), (0, 1, 0, 0), np.array(1)) == qs.Quaternion(0, 1, 0, 0)


@pytest.mark.parametrize(
    ("call", "twin", "what"),
    [
        (lambda: qs.exp(np.array([0.1, 0, 0])), "quatsym.numeric.exp", "a float array for w"),
        (lambda: qs.exp((0.0, 0.1, 0, 0)), "quatsym.numeric.exp", "a sequence with float entries for w"),
        (lambda: qs.log(qs.from_array([0.6, 0.8, 0, 0])), "quatsym.numeric.log", "float components for q"),
        (lambda: qs.log((-1, 0, 0, 0), axis=(0, 0, 1.0)), "quatsym.numeric.log", "for axis"),
        (lambda: qs.power((0, 1, 0, 0), 0.5), "quatsym.numeric.power", "a Python float for t"),
        (lambda: qs.power(P, sp.Float(0.5)), "quatsym.numeric.power", "a sympy Float for t"),
        (lambda: qs.polar(np.float64(1.0), (0, 0, 1)), "quatsym.numeric.polar", "a numpy float64 for theta"),
        (lambda: qs.polar(t, (0.0, 0, 1)), "quatsym.numeric.polar", "for v"),
        (lambda: qs.slerp(P, Q, 0.5), "quatsym.numeric.slerp", "a Python float for t"),
        (lambda: qs.slerp_shortest(np_p, np_q, h), "quatsym.numeric.slerp_shortest", "a float array for p"),
    ],
)
def test_exact_maps_refuse_float_input(call, twin, what):
    with pytest.raises(TypeError, match=f"takes exact or symbolic input; got .*{what} — use {twin} for floats"):
        call()


@pytest.mark.parametrize(
    "call",
    [
        lambda: qs.power((0, 1, 0, 0), np.array([0, h])),
        lambda: qs.polar(np.array([0, 1]), (0, 0, 1)),
        lambda: qs.slerp_shortest((1, 0, 0, 0), (0, 1, 0, 0), [0, 1]),
    ],
)
def test_exact_maps_refuse_arrays_of_parameters(call):
    with pytest.raises(TypeError, match="takes one value of .* use quatsym.numeric"):
        call()


def test_symbolic_input_with_floats_inside_stays_on_the_exact_path():
    """Free symbols decide: only the exact path can take them, Floats or not."""
    w = qs.exp(qs.Quaternion(0, 0, 0, sp.Float(0.5) * t))
    assert isinstance(w, qs.Quaternion) and w.free_symbols == {t}
    values = [float(sp.sympify(c).subs(t, 0.3)) for c in qs.components(w)]
    assert np.allclose(values, [np.cos(0.15), 0, 0, np.sin(0.15)], atol=PRECISION)


# ---- the float twins take exact numbers and sympy Quaternions, refuse symbols -----------


def test_numeric_slerp_of_a_sympy_quaternion_is_converted():
    got = qn.slerp(qs.Quaternion(1, 0, 0, 0), np_q, 0.5)
    assert np.allclose(got, qn.slerp(np_p, np_q, 0.5), atol=0)
    exact = qs.slerp(qs.Quaternion(1, 0, 0, 0), qs.Quaternion(h, h, h, h), h)
    assert np.allclose(got, qs.to_array(exact), atol=PRECISION)


def test_numeric_functions_take_sequences_of_quaternions_and_sympy_numbers():
    keys = [qs.Quaternion(1, 0, 0, 0), qs.Quaternion(0, sp.sqrt(2) / 2, 0, sp.sqrt(2) / 2)]
    assert qn.as_quaternions(keys).shape == (2, 4)
    assert np.allclose(qn.norm(keys), [1, 1])
    assert np.allclose(qn.slerp(keys[0], keys[1], [0, 1]), qn.as_quaternions(keys), atol=PRECISION)
    assert np.allclose(qn.power(keys[1], sp.Rational(1, 2)), qn.power(qn.as_quaternions(keys[1]), 0.5))
    assert np.allclose(qn.log(qs.Quaternion(0, 0, 1, 0)), [0, np.pi / 2, 0])
    assert np.allclose(qs.SlerpChain(keys)(0.5), qn.slerp(keys[0], keys[1], 0.5))


def test_numeric_slerp_of_a_symbolic_quaternion_names_qs_slerp():
    with pytest.raises(TypeError) as err:
        qn.slerp(P, np_q, 0.5)
    assert str(err.value) == (
        "quatsym.numeric.slerp needs numbers, but p has the symbols p_w, p_x, p_y, p_z: "
        "use quatsym.slerp for symbolic input"
    )


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: qn.slerp(np_p, np_q, t), "numeric.slerp needs numbers, but t has the symbols t: use quatsym.slerp"),
        (lambda: qn.exp([t, 0, 0]), "quatsym.numeric.exp needs numbers, but w has the symbols t: use quatsym.exp"),
        (lambda: qn.log(Q), "numeric.log needs numbers, but q has the symbols q_w, q_x, q_y, q_z: use quatsym.log"),
        (lambda: qn.power(np_q, t), "quatsym.numeric.power needs numbers, but t .* use quatsym.power"),
        (lambda: qn.multiply(P, Q), "quatsym.numeric.multiply needs numbers, but p .* the product p \\* q"),
        (lambda: qn.polar(t, [0, 0, 1]), "quatsym.numeric.polar needs numbers, .* use quatsym.polar"),
        (lambda: qs.SlerpChain([P, Q]), "SlerpChain needs numbers, but keys has the symbols p_w, p_x, p_y, p_z, …"),
        (lambda: qs.to_array(P), "quatsym.to_array needs numbers"),
    ],
)
def test_numeric_functions_refuse_symbols_naming_the_exact_function(call, message):
    with pytest.raises(TypeError, match=message):
        call()


def test_numeric_refuses_complex_input():
    with pytest.raises(TypeError, match="q is complex; components and parameters are real numbers"):
        qn.norm(np.array([1j, 0, 0, 0]))


# ---- exp takes the same shapes in both paths ------------------------------------------------


def test_numeric_exp_of_a_4_vector_matches_qs_exp():
    w = qs.Quaternion(sp.Rational(1, 3), sp.Rational(1, 2), -1, sp.Rational(3, 4))
    got = qn.exp([1 / 3, 1 / 2, -1, 3 / 4])
    assert got.shape == (4,)
    assert np.allclose(got, qs.to_array(qs.exp(w)), rtol=PRECISION, atol=PRECISION)
    assert np.allclose(qn.exp(w), got, atol=0)  # the sympy Quaternion itself, converted
    # a real quaternion: e^a exactly, and exp(0) = 1
    assert np.allclose(qn.exp([1.0, 0, 0, 0]), [np.e, 0, 0, 0], atol=0)
    assert np.array_equal(qn.exp(np.zeros((2, 4))), [[1, 0, 0, 0], [1, 0, 0, 0]])


def test_exp_of_a_3_vector_in_both_paths():
    v = (sp.Rational(1, 2), 0, 0)
    assert np.allclose(qn.exp([0.5, 0, 0]), qs.to_array(qs.exp(v)), atol=PRECISION)


# ---- the helpers themselves -----------------------------------------------------------------


def test_require_helpers_pass_exact_and_symbolic_input():
    require_exact_or_symbolic("f", "g", p=P, q=(1, 0, 0, 0), t=h, axis=None)
    assert require_single_parameter("f", "g", "t", t) is t
    assert require_single_parameter("f", "g", "t", np.array(2)) == 2


def test_float_array_keeps_nested_shapes():
    a = float_array([[qs.Quaternion(1, 0, 0, 0)], [(0, 1, 0, 0)]], "q", "f", None)
    assert a.shape == (2, 1, 4)
    with pytest.raises(TypeError, match="f needs numbers, but q has the symbols t: use the exact functions"):
        float_array([t], "q", "f", None)


@pytest.mark.parametrize(
    "bad, message",
    [
        (np.complex128(0.5 + 2j), "is complex"),
        (["1", "0", "0", "0"], "<U1 entries"),
        ([None, 0, 0, 0], "cannot classify NoneType"),
    ],
)
def test_complex_scalars_strings_and_none_are_refused_not_converted(bad, message):
    with pytest.raises(TypeError, match=message):
        qn.as_quaternions(bad)


@pytest.mark.parametrize("flag", [None, 0, 1, "no"])
def test_keyword_flags_must_be_bools(flag):
    keys = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]
    for make in (qs.CircularBlend, qs.SlerpChain, qs.Squad, qs.BezierS3):
        with pytest.raises(TypeError, match="scalar_first must be True or False"):
            make(keys, scalar_first=flag)
        if flag is not None:  # None is shortest_path's default (True for a scipy Rotation, else False)
            with pytest.raises(TypeError, match="shortest_path must be True or False"):
                make(keys, shortest_path=flag)
