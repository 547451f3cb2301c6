"""Numeric use without sympy: ``import quatsym`` and the float curves do not import it (PEP 562)."""

import subprocess
import sys

import quatsym as qs
from quatsym import _lazy, algebra, numeric


def run(code: str) -> str:
    return subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True).stdout.strip()


def test_numeric_use_does_not_import_sympy_and_symbolic_use_does():
    out = run(
        "import sys, numpy as np, quatsym as qs\n"
        "print('sympy' in sys.modules)\n"
        "keys = qs.numeric.random_unit_quaternions(6, seed=1)\n"
        "B = qs.CircularBlend(keys, times=np.arange(6) * 0.5, parametrization='c1')\n"
        "B(np.linspace(0, 2.5, 11)); B.derivative(0.3); B.angular_velocity(0.5); B.angular_acceleration(0.2)\n"
        "[C(keys)(0.5) for C in (qs.SlerpChain, qs.Squad, qs.BezierS3)]\n"
        "print('sympy' in sys.modules)\n"
        "print(qs.prove_equal.__module__, 'sympy' in sys.modules, callable(qs.bezier))"
    )
    assert out.splitlines() == ["False", "False", "quatsym.verify.proof True True"]


def test_lazy_names_are_the_real_objects():
    assert qs.Quaternion is algebra.Quaternion and qs.exp is __import__("quatsym.exponential").exponential.exp
    assert set(qs.__all__) <= set(dir(qs))
    assert numeric.UNIT_TOLERANCE == algebra.UNIT_TOLERANCE


def test_the_stand_ins():
    q = _lazy.Quaternion(1, 0, 0, 0)  # builds a sympy Quaternion
    assert isinstance(q, _lazy.Quaternion) and isinstance(q, algebra.Quaternion)
    assert not isinstance((1, 0, 0, 0), _lazy.Quaternion)
    assert _lazy.sympy.Rational(1, 2) == __import__("sympy").Rational(1, 2)
    try:
        qs.no_such_name  # noqa: B018
    except AttributeError as err:
        assert "no_such_name" in str(err)
    else:  # pragma: no cover
        raise AssertionError("expected AttributeError")
