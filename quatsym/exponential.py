"""The exponential and logarithm maps between Im H and S³, and real powers.

* ``exp(θv) = cos θ + sin θ v`` for a pure quaternion ``w = θv``; computed
  as ``cos|w| + (sin|w| / |w|) w`` and exactly ``1`` at ``w = 0``.
* ``log(cos θ + sin θ v) = θv`` with the **principal branch θ ∈ [0, π]**,
  ``θ = atan2(|Im q|, Re q)``; ``log 1 = 0``; ``log(−1)`` is not unique
  (every ``πv`` with ``|v| = 1``) and needs an explicit ``axis``.
* ``qᵗ = exp(t log q)`` for any real ``t`` (numeric, fractional or symbolic).

sympy 1.14 gaps covered here: ``Quaternion(1, 0, 0, 0).exp()`` and ``.log()``
of real quaternions give NaN; ``q**t`` raises for non-integer ``t``.

Exact and symbolic input only: float input (a float array, Python or numpy
floats, sympy ``Float``) or an array of exponents ``t`` raises ``TypeError``
naming the float twin in :mod:`quatsym.numeric` (the rule of
:mod:`quatsym.algebra`, decided by :mod:`quatsym.kinds`).
"""

from __future__ import annotations

import sympy
from sympy.algebras.quaternion import Quaternion

from .algebra import (
    as_quaternion,
    as_vector,
    components,
    is_numeric,
    require_finite,
    require_unit,
)
from .kinds import QuaternionLike, Scalar, VectorLike, require_exact_or_symbolic, require_single_parameter

__all__ = ["exp", "log", "power", "polar"]


def _trig_reduced(n2: sympy.Expr) -> sympy.Expr:
    """``trigsimp`` a sum of squares only when trigonometric functions occur in it."""
    n2 = sympy.sympify(n2)
    if n2.has(sympy.sin, sympy.cos):
        return sympy.trigsimp(sympy.factor(n2))
    return n2


def _vector_norm(x: sympy.Expr, y: sympy.Expr, z: sympy.Expr) -> sympy.Expr:
    """|(x, y, z)| for use inside cos and sin/r, which are even in r.

    ``sqrt`` of a perfect square comes back from sympy as ``Abs(a)``; because
    ``cos r`` and ``sin r / r`` are even functions, any square root of
    ``r²`` gives the same result, so top-level ``Abs`` factors are dropped.
    """
    n2 = _trig_reduced(x**2 + y**2 + z**2)
    if not n2.is_polynomial():
        n2 = sympy.factor(n2)
    r = sympy.sqrt(n2)
    if isinstance(r, sympy.Abs):
        return r.args[0]
    if isinstance(r, sympy.Mul):
        return sympy.Mul(*[f.args[0] if isinstance(f, sympy.Abs) else f for f in r.args])
    return r


def exp(w: QuaternionLike) -> Quaternion:
    r"""exp(w) = e^{Re w} (cos|Im w| + sin|Im w| · Im w / |Im w|).

    .. math::

        \exp w = e^{\operatorname{Re} w} \Bigl(\cos\lvert\operatorname{Im} w\rvert
        + \sin\lvert\operatorname{Im} w\rvert \,
        \frac{\operatorname{Im} w}{\lvert\operatorname{Im} w\rvert}\Bigr)

    For a pure quaternion :math:`w = \theta v` with :math:`\lvert v\rvert = 1` this is the
    homework's :math:`\cos\theta + \sin\theta\, v`.  ``w`` may be a Quaternion or a 3-vector (taken as
    pure).  ``exp(0)`` is exactly 1.

    Raises
    ------
    TypeError
        for float input (use :func:`quatsym.numeric.exp`, which takes the
        same shapes: quaternions (..., 4) and pure vectors (..., 3)).

    Examples
    --------
    >>> exp((0, 0, 0))
    1 + 0*i + 0*j + 0*k
    >>> exp(Quaternion(0, sympy.pi / 2, 0, 0))
    0 + 1*i + 0*j + 0*k
    >>> theta = sympy.Symbol('theta', positive=True)
    >>> exp(Quaternion(0, 0, 0, theta))
    cos(theta) + 0*i + 0*j + sin(theta)*k

    See also
    --------
    log, polar, quatsym.numeric.exp
    """
    require_exact_or_symbolic("quatsym.exp", "quatsym.numeric.exp", w=w)
    if isinstance(w, Quaternion):
        a, x, y, z = components(w)
    else:
        try:
            x, y, z = as_vector(w)
            a = sympy.S.Zero
        except (ValueError, TypeError):
            a, x, y, z = components(as_quaternion(w))
    require_finite(Quaternion(a, x, y, z), "w")
    scale = sympy.exp(a) if not sympy.sympify(a).is_zero else sympy.S.One
    if all(sympy.sympify(c).is_zero for c in (x, y, z)):
        return Quaternion(scale, 0, 0, 0)
    r = _vector_norm(x, y, z)
    s = sympy.sin(r) / r
    return Quaternion(scale * sympy.cos(r), *[_tidy(scale * s * c) for c in (x, y, z)])


def _tidy(e: sympy.Expr) -> sympy.Expr:
    """Cancel common factors such as (2π − σ)/(σ − 2π) in small expressions only."""
    return sympy.cancel(e) if sympy.count_ops(e) < 60 else e


def polar(theta: Scalar, v: VectorLike) -> Quaternion:
    """cos θ + sin θ v — the homework's polar form, for a pure unit ``v``.

    ``v`` is used as given (its length is not checked for symbolic input);
    numeric ``v`` must be unit.  Float input raises ``TypeError``: use
    :func:`quatsym.numeric.polar`.

    >>> polar(sympy.pi / 3, (0, 0, 1))
    1/2 + 0*i + 0*j + sqrt(3)/2*k
    """
    theta = require_single_parameter("quatsym.polar", "quatsym.numeric.polar", "theta", theta)
    require_exact_or_symbolic("quatsym.polar", "quatsym.numeric.polar", theta=theta, v=v)
    x, y, z = as_vector(v)
    if is_numeric(Quaternion(0, x, y, z)):
        require_unit(Quaternion(0, x, y, z), "v")
    c, s = sympy.cos(theta), sympy.sin(theta)
    return Quaternion(c, s * x, s * y, s * z)


def _axis_log(axis: VectorLike) -> Quaternion:
    v = Quaternion(0, *as_vector(axis))
    require_unit(v, "axis")
    return Quaternion(0, sympy.pi * v.b, sympy.pi * v.c, sympy.pi * v.d)


def log(q: QuaternionLike, *, axis: VectorLike | None = None) -> Quaternion:
    r"""log q = θ v with θ = atan2(|Im q|, Re q) ∈ [0, π] and v = Im q / |Im q|.

    .. math::

        \log q = \theta v, \qquad
        \theta = \operatorname{atan2}(\lvert\operatorname{Im} q\rvert, \operatorname{Re} q) \in [0, \pi],
        \qquad v = \frac{\operatorname{Im} q}{\lvert\operatorname{Im} q\rvert}

    Parameters
    ----------
    q : Quaternion or sequence
        A unit quaternion (Quaternion or 4-sequence).  Numeric input must be unit
        (see :func:`quatsym.algebra.require_unit`); symbolic input is taken to
        be unit.
    axis : sequence, optional
        A unit 3-vector.  Only used for ``q = −1``, whose logarithm
        is not unique; then ``log(−1) = π·axis``.

    Raises
    ------
    ValueError
        for non-unit, NaN/infinite numeric input, for ``q = −1`` without
        ``axis``, and for symbolic ``q`` whose vector part is identically zero
        while the sign of ``Re q`` is unknown.
    TypeError
        for float input (use :func:`quatsym.numeric.log`).

    Examples
    --------
    >>> log((1, 0, 0, 0))
    0 + 0*i + 0*j + 0*k
    >>> log((0, 1, 0, 0))
    0 + pi/2*i + 0*j + 0*k
    >>> log((-1, 0, 0, 0))
    Traceback (most recent call last):
    ...
    ValueError: log(-1) is not unique: every pi*v with |v| = 1 is a logarithm; pass axis=v to choose one
    >>> log((-1, 0, 0, 0), axis=(0, 0, 1))
    0 + 0*i + 0*j + pi*k
    """
    require_exact_or_symbolic("quatsym.log", "quatsym.numeric.log", q=q, axis=axis)
    q = require_unit(q, "q")
    w, x, y, z = components(q)
    if all(sympy.sympify(c).is_zero for c in (x, y, z)):
        sign = sympy.sympify(w)
        if sign.is_positive:
            return Quaternion(0, 0, 0, 0)
        if sign.is_negative:
            if axis is None:
                raise ValueError(
                    "log(-1) is not unique: every pi*v with |v| = 1 is a logarithm; "
                    "pass axis=v to choose one"
                )
            return _axis_log(axis)
        raise ValueError(
            f"log of {q}: the vector part is zero, so q = ±1, and the sign of {w} is unknown"
        )
    s = sympy.sqrt(_trig_reduced(x**2 + y**2 + z**2))
    theta = sympy.atan2(s, w)
    return Quaternion(0, theta * x / s, theta * y / s, theta * z / s)


def power(q: QuaternionLike, t: Scalar, *, axis: VectorLike | None = None) -> Quaternion:
    r"""qᵗ = exp(t · log q) = cos tθ + sin tθ · Im q/|Im q|, θ = atan2(|Im q|, Re q).

    .. math::

        q^t = \exp(t \log q) = \cos t\theta + \sin t\theta \,
        \frac{\operatorname{Im} q}{\lvert\operatorname{Im} q\rvert}, \qquad
        \theta = \operatorname{atan2}(\lvert\operatorname{Im} q\rvert, \operatorname{Re} q)

    Works for numeric, fractional and symbolic t (sympy's ``q**t`` only takes
    integers).  ``1ᵗ = 1``; ``(−1)ᵗ`` needs ``axis`` (see :func:`log`) unless
    ``t`` is an integer.  Float input or an array of ``t`` raises
    ``TypeError``: use :func:`quatsym.numeric.power`.

    Examples
    --------
    >>> power((0, 0, 0, 1), sympy.Rational(1, 2))
    sqrt(2)/2 + 0*i + 0*j + sqrt(2)/2*k
    >>> t = sympy.Symbol('t', real=True)
    >>> power((0, 1, 0, 0), t)
    cos(pi*t/2) + sin(pi*t/2)*i + 0*j + 0*k
    >>> power((-1, 0, 0, 0), 3)
    (-1) + 0*i + 0*j + 0*k
    """
    t = require_single_parameter("quatsym.power", "quatsym.numeric.power", "t", t)
    require_exact_or_symbolic("quatsym.power", "quatsym.numeric.power", q=q, t=t, axis=axis)
    t = sympy.sympify(t)
    if t.is_number and (t.has(sympy.nan) or t.is_finite is False or t.has(sympy.zoo)):
        raise ValueError(f"the exponent t must be finite, got {t}")
    q = require_unit(q, "q")
    if t.is_integer and axis is None and is_numeric(q):
        w, x, y, z = components(q)
        if all(sympy.sympify(c).is_zero for c in (x, y, z)):
            return Quaternion(sympy.sympify(w) ** t, 0, 0, 0)
    w, x, y, z = components(q)
    if all(sympy.sympify(c).is_zero for c in (x, y, z)):
        # q = ±1: log q is 0 or π·axis (log raises for −1 without an axis).
        L = log(q, axis=axis)
        return exp(Quaternion(0, t * L.b, t * L.c, t * L.d))
    # log q = θ n with θ = atan2(S, w), n = Im q / S, S = |Im q|, and |n| = 1
    # exactly, so exp(tθ n) = cos(tθ) + sin(tθ) n: the homework's formula,
    # without asking sympy to rediscover |n| = 1 inside a square root.
    S = sympy.sqrt(_trig_reduced(x**2 + y**2 + z**2))
    theta = sympy.atan2(S, w)
    c, k = sympy.cos(t * theta), sympy.sin(t * theta) / S
    return Quaternion(c, k * x, k * y, k * z)
