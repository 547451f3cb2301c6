"""Calculus of quaternion curves q(t): exact derivatives, the naive chain rule, numerics.

Conventions are those of :mod:`quatsym.algebra` (scalar first, Hamilton
product).  A *curve* is a sympy ``Quaternion`` whose components are
expressions in one real symbol ``t`` — typically built from undefined
functions such as ``sympy.Function('theta', real=True)(t)``.

* :func:`derivative` — ``q′(t)``, componentwise ``d/dt`` (the definition of
  the derivative in ``H = R⁴``).  Unlike ``Quaternion.diff`` it refuses a
  non-symbol ``t`` and never carries a ``norm=`` over: the derivative of a
  unit curve is not unit.
* :func:`naive_chain_rule` — the homework's *incorrect* candidate
  ``exp(θv) · (θ′v + θv′)``, obtained by mimicking the real chain rule.
* :func:`angular_velocity` — ``ω = 2 q′ q̄``, the angular velocity of the
  rotation ``x ↦ q x q̄``.
* :func:`at_instant` — fixes an instant ``t``: ``f(t) ↦ f``, ``f′(t) ↦ f′``, …,
  so a pointwise identity becomes an algebraic one in plain symbols.
* :func:`lambdify_quaternion` and :func:`central_difference` — the float
  layer: a vectorized evaluator of a symbolic curve, and the central
  difference ``(f(t + h) − f(t − h)) / 2h`` on numpy arrays.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import sympy
from numpy.typing import ArrayLike, NDArray
from sympy.algebras.quaternion import Quaternion
from sympy.core.function import AppliedUndef

from .algebra import as_quaternion, as_vector, components, conjugate, require_unit
from .exponential import polar
from .kinds import QuaternionLike, Scalar, VectorLike

__all__ = [
    "derivative",
    "naive_chain_rule",
    "angular_velocity",
    "at_instant",
    "lambdify_quaternion",
    "central_difference",
]


def _require_symbol(t: object) -> sympy.Symbol:
    if not isinstance(t, sympy.Symbol):
        raise TypeError(f"the curve parameter t must be a sympy Symbol, got {t!r}")
    return t


def derivative(q: QuaternionLike, t: sympy.Symbol, n: int = 1) -> Quaternion:
    """q⁽ⁿ⁾(t) = (w⁽ⁿ⁾, x⁽ⁿ⁾, y⁽ⁿ⁾, z⁽ⁿ⁾): the componentwise n-th derivative in t.

    This is the definition of the derivative of a curve in ``H = R⁴``.  The
    result is a plain ``Quaternion`` with no ``norm=`` (sympy's
    ``Quaternion.diff`` drops it too, and rightly: ``q′`` of a unit curve is
    not unit).

    Parameters
    ----------
    q : Quaternion or sequence
        The curve: a Quaternion or 4 components, expressions in ``t``.
    t : sympy.Symbol
        The curve parameter.
    n : int, optional
        The order of the derivative, at least 1.

    Returns
    -------
    Quaternion
        The n-th derivative, componentwise.

    Raises
    ------
    TypeError
        if ``t`` is not a Symbol or ``n`` is not an integer.
    ValueError
        if ``n < 1``.

    Examples
    --------
    >>> t = sympy.Symbol('t', real=True)
    >>> derivative(Quaternion(sympy.cos(t), sympy.sin(t), 0, t**2), t)
    (-sin(t)) + cos(t)*i + 0*j + 2*t*k
    >>> derivative((t**3, 0, 0, 0), t, 2)
    6*t + 0*i + 0*j + 0*k

    See also
    --------
    naive_chain_rule, central_difference
    """
    t = _require_symbol(t)
    if isinstance(n, bool) or not isinstance(n, numbers.Integral):
        raise TypeError(f"the order n must be an integer, got {n!r}")
    if n < 1:
        raise ValueError(f"the order n must be >= 1, got {n}")
    q = as_quaternion(q)
    return Quaternion(*[sympy.diff(c, t, int(n)) for c in components(q)])


def naive_chain_rule(theta: Scalar, v: VectorLike, t: sympy.Symbol) -> Quaternion:
    """exp(θv) · (θv)′ = (cos θ + sin θ v)(θ′v + θv′) — the naive, in general WRONG, q′.

    This mimics the real chain rule ``(e^{f})′ = e^{f} f′`` for
    ``q(t) = exp(θ(t) v(t)) = cos θ + sin θ v`` with ``|v| = 1``.  It equals
    the true derivative exactly when ``θ v′ = 0`` (worked out in
    ``notebooks/01_derivative.ipynb``).  ``exp(θv)`` is formed as
    ``cos θ + sin θ v`` (:func:`quatsym.polar`), the homework's formula.

    Parameters
    ----------
    theta : sympy.Expr
        The angle θ(t), an expression in ``t``.
    v : Quaternion or sequence
        The unit axis v(t): a pure Quaternion or 3 components, expressions in ``t``
        (a numeric constant axis must be unit).
    t : sympy.Symbol
        The curve parameter.

    Returns
    -------
    Quaternion
        exp(θv) · (θv)′ (the naive formula, not the derivative in general).

    Examples
    --------
    Fixed axis ``k``: here the naive formula is right, ``(cos t², sin t² k)′``.

    >>> t = sympy.Symbol('t', real=True)
    >>> naive_chain_rule(t**2, (0, 0, 1), t)
    (-2*t*sin(t**2)) + 0*i + 0*j + 2*t*cos(t**2)*k

    See also
    --------
    derivative, quatsym.polar
    """
    t = _require_symbol(t)
    theta = sympy.sympify(theta)
    v = Quaternion(0, *as_vector(v))
    d_theta_v = derivative(Quaternion(0, theta * v.b, theta * v.c, theta * v.d), t)
    return polar(theta, v) * d_theta_v


def angular_velocity(q: QuaternionLike, t: sympy.Symbol) -> Quaternion:
    """ω = 2 q′ q̄, the angular velocity of the rotation x ↦ q x q̄ (q a unit curve).

    For unit ``q``, ``Re(q′ q̄) = ½ (|q|²)′ = 0``, so ω is pure, and
    ``d/dt (q x q̄) = ω × (q x q̄)`` for every fixed pure ``x``.  As everywhere
    in quatsym, numeric ``q`` (a constant curve) is checked to be unit
    (:func:`quatsym.algebra.require_unit`); symbolic ``q`` is taken to be unit
    (nothing can be checked).

    Parameters
    ----------
    q : Quaternion or sequence
        A unit curve: a Quaternion or 4 components, expressions in ``t``.
    t : sympy.Symbol
        The curve parameter.

    Returns
    -------
    Quaternion
        ``2 q′ q̄`` (pure when ``q`` is unit).

    Raises
    ------
    ValueError
        if ``q`` is numeric and not a unit quaternion (or not finite).
    TypeError
        if ``t`` is not a Symbol.

    Examples
    --------
    A rotation by 2t about k has ω = 2k:

    >>> t = sympy.Symbol('t', real=True)
    >>> angular_velocity(Quaternion(sympy.cos(t), 0, 0, sympy.sin(t)), t).simplify()
    0 + 0*i + 0*j + 2*k
    >>> angular_velocity(Quaternion(2, 0, 0, 0), t)
    Traceback (most recent call last):
    ...
    ValueError: q must be a unit quaternion, but |q|^2 = 4

    See also
    --------
    derivative
    """
    t = _require_symbol(t)
    q = require_unit(q, "q")
    w = derivative(q, t) * conjugate(q)
    return Quaternion(*[2 * c for c in components(w)])


def _instant_name(f: AppliedUndef, k: int) -> str:
    name = f.func.__name__
    base, sep, sub = name.partition("_")
    marks = "'" * k if k <= 3 else f"^({k})"
    return f"{base}{marks}{sep}{sub}"


def _instant_symbol(f: AppliedUndef, k: int) -> sympy.Symbol:
    if f.is_real is True:
        return sympy.Symbol(_instant_name(f, k), real=True)
    return sympy.Symbol(_instant_name(f, k))


def _leaves(expr: Any) -> list[sympy.Expr]:
    """The scalar sympy expressions inside ``expr`` (Quaternion, Matrix, list/tuple)."""
    if isinstance(expr, Quaternion):
        return [sympy.sympify(c) for c in components(expr)]
    if isinstance(expr, sympy.MatrixBase):
        return [sympy.sympify(c) for c in expr]
    if isinstance(expr, (list, tuple)):
        return [leaf for e in expr for leaf in _leaves(e)]
    return [sympy.sympify(expr)]


def _instant_rule(leaves: list[sympy.Expr], t: sympy.Symbol) -> dict[sympy.Expr, sympy.Symbol]:
    rule = {}
    for e in leaves:
        for f in e.atoms(AppliedUndef):
            if f.args != (t,):
                raise ValueError(f"{f} is not a function of t alone; cannot fix the instant t")
            rule[f] = _instant_symbol(f, 0)
        for d in e.atoms(sympy.Derivative):
            f = d.expr
            if not isinstance(f, AppliedUndef) or f.args != (t,) or set(d.variables) != {t}:
                raise ValueError(f"{d} is not a derivative in t of a function of t alone")
            rule[d] = _instant_symbol(f, d.derivative_count)
    # the symbols must be new: a user symbol equal to a generated one would be
    # silently identified with it (θ(t) − θ ↦ 0, a false proof), and two
    # different functions/derivatives must not share a name
    generated: dict[sympy.Symbol, sympy.Expr] = {}
    for source, sym in rule.items():
        if sym in generated and generated[sym] != source:
            raise ValueError(
                f"at_instant would give {generated[sym]} and {source} the same symbol {sym}; "
                "rename one of the functions"
            )
        generated[sym] = source
    present = set().union(*(e.free_symbols for e in leaves)) if leaves else set()
    clash = sorted(present & set(generated), key=sympy.default_sort_key)
    if clash:
        which = ", ".join(f"{sym}, the symbol for {generated[sym]}" for sym in clash)
        raise ValueError(f"expr already contains {which}; rename one of them")
    return rule


def _apply_rule(expr: Any, rule: dict[sympy.Expr, sympy.Symbol]) -> Any:
    if isinstance(expr, Quaternion):
        return Quaternion(*[sympy.sympify(c).xreplace(rule) for c in components(expr)])
    if isinstance(expr, sympy.MatrixBase):
        return expr.applyfunc(lambda c: sympy.sympify(c).xreplace(rule))
    if isinstance(expr, (list, tuple)):
        return type(expr)(_apply_rule(e, rule) for e in expr)
    return sympy.sympify(expr).xreplace(rule)


def at_instant(expr: Any, t: sympy.Symbol) -> Any:
    """Fix the instant t: f(t) ↦ f, f′(t) ↦ f′, f″(t) ↦ f″, … for undefined functions f.

    A pointwise statement about ``θ(t), θ′(t), v(t), v′(t)`` is a statement
    about real numbers; this replaces each application ``f(t)`` and each
    derivative ``dᵏf/dtᵏ`` by a plain Symbol, named ``f``, ``f'``, ``f''``
    (``v_x'`` is written ``v'_x``), real when ``f`` is declared real.  Symbols
    of the same name and assumptions are equal in sympy, so two calls give the
    same symbols.  Known functions (``sin`` …) and other symbols are kept.

    Because of that equality, the generated symbols must not occur in ``expr``
    already: ``θ(t) − Symbol('theta', real=True)`` would become ``θ − θ = 0``.
    Such a clash raises ``ValueError`` (the check covers every part of a
    list/tuple, Matrix or Quaternion together).

    Parameters
    ----------
    expr : sympy.Expr, Matrix, Quaternion, or a list or tuple of them
        What to evaluate.
    t : sympy.Symbol
        The parameter.

    Returns
    -------
    object
        The same kind of object as ``expr``.

    Raises
    ------
    ValueError
        if an undefined function is applied to anything but ``t`` itself
        (``f(2 t)``, ``f(t, s)``): its value is not a value "at the instant t";
        if ``expr`` already contains a symbol that would be generated (for
        example ``theta`` next to ``theta(t)``, same assumptions); or if two
        different functions or derivatives would get the same symbol.
    TypeError
        if ``t`` is not a Symbol.

    Examples
    --------
    >>> t = sympy.Symbol('t', real=True)
    >>> theta = sympy.Function('theta', real=True)(t)
    >>> at_instant(sympy.sin(theta) * theta.diff(t) + theta.diff(t, 2), t)
    theta'*sin(theta) + theta''
    >>> at_instant(Quaternion(0, sympy.Function('v_x')(t).diff(t), 0, 0), t)
    0 + v'_x*i + 0*j + 0*k
    >>> at_instant(theta - sympy.Symbol('theta', real=True), t)
    Traceback (most recent call last):
    ...
    ValueError: expr already contains theta, the symbol for theta(t); rename one of them
    """
    t = _require_symbol(t)
    rule = _instant_rule(_leaves(expr), t)
    return _apply_rule(expr, rule)


def lambdify_quaternion(
    args: Sequence[sympy.Symbol], q: QuaternionLike
) -> Callable[..., NDArray[np.float64]]:
    """A vectorized float evaluator ``f(*arrays) → array (..., 4)`` of a symbolic q(args).

    The components ``(w, x, y, z)`` are lambdified with numpy and broadcast
    to the common shape of the arguments, ``np.broadcast(*arrays).shape``, so
    constant components — even a constant ``q`` — come back with the full
    shape: ``shape + (4,)``.

    Parameters
    ----------
    args : sequence of sympy.Symbol
        The arguments of the returned function.
    q : Quaternion or sequence
        A Quaternion or 4 components whose free symbols are among ``args``.

    Returns
    -------
    callable
        Takes ``len(args)`` array-likes (broadcast together) and returns a float array of
        shape ``np.broadcast(*arrays).shape + (4,)``.

    Raises
    ------
    ValueError
        if ``q`` has a free symbol (or an undefined function) not in ``args``.
    TypeError
        if the returned function is called with the wrong number of arguments.

    Examples
    --------
    >>> t = sympy.Symbol('t', real=True)
    >>> f = lambdify_quaternion([t], Quaternion(sympy.cos(t), 0, 0, sympy.sin(t)))
    >>> f(np.array([0.0, np.pi / 2])).round(12)
    array([[1., 0., 0., 0.],
           [0., 0., 0., 1.]])
    >>> lambdify_quaternion([t], Quaternion(1, 0, 0, 0))(np.zeros(3)).shape
    (3, 4)
    """
    args = list(args)
    for a in args:
        if not isinstance(a, sympy.Symbol):
            raise TypeError(f"arguments must be sympy Symbols, got {a!r}")
    q = as_quaternion(q)
    comps = [sympy.sympify(c) for c in components(q)]
    unknown = set().union(*(c.free_symbols for c in comps)) - set(args)
    undefined = set().union(*(c.atoms(AppliedUndef) for c in comps))
    if unknown or undefined:
        names = sorted(map(str, unknown | undefined))
        raise ValueError(f"q depends on {', '.join(names)}, which are not among the arguments")
    F = sympy.lambdify(args, comps, modules="numpy")

    def evaluate(*values: ArrayLike) -> NDArray[np.float64]:
        if len(values) != len(args):
            raise TypeError(f"expected {len(args)} arguments {args}, got {len(values)}")
        arrays = [np.asarray(v, dtype=float) for v in values]
        out = [np.asarray(c, dtype=float) for c in F(*arrays)]
        shape = np.broadcast_shapes(*[a.shape for a in arrays], *[c.shape for c in out])
        return np.stack([np.broadcast_to(c, shape) for c in out], axis=-1)

    return evaluate


def central_difference(
    f: Callable[[NDArray[np.float64]], ArrayLike], t: ArrayLike, h: float = 1e-5
) -> NDArray[np.float64]:
    """f′(t) ≈ (f(t + h) − f(t − h)) / 2h, with error O(h² · max|f‴|) + O(ε/h).

    The divisor is the floating-point difference ``(t + h) − (t − h)``, the
    step actually taken (it equals ``2h`` up to rounding).  Vectorized: ``t``
    is an array of shape ``(n,)`` (or a scalar) and ``f`` must accept such an
    array and return values with leading shape ``t.shape`` (for a curve in H:
    ``(n, 4)``).

    Parameters
    ----------
    f : callable
        Vectorized over ``t``.
    t : float or array of float
        Where to differentiate (finite).
    h : float
        The step, a positive finite real number large enough that
        ``t ± h ≠ t`` in floating point for every ``t``.

    Returns
    -------
    numpy.ndarray
        Of the shape of ``f(t)``.

    Raises
    ------
    TypeError
        if ``f`` is not callable or ``h`` is not a real number.
    ValueError
        if ``h`` is not positive and finite, if ``t + h == t`` or
        ``t − h == t`` for some ``t`` (step below floating-point resolution),
        or if ``t`` is not finite.

    Examples
    --------
    >>> central_difference(np.sin, np.array([0.0, np.pi]), h=1e-6).round(9)
    array([ 1., -1.])
    >>> central_difference(np.sin, 0.0, h=0.0)
    Traceback (most recent call last):
    ...
    ValueError: the step h must be positive and finite, got 0.0
    """
    if not callable(f):
        raise TypeError(f"f must be a callable vectorized over t, got {type(f).__name__}")
    if isinstance(h, bool) or not isinstance(h, numbers.Real):
        raise TypeError(f"the step h must be a real number, got {h!r}")
    h = float(h)
    if not (math.isfinite(h) and h > 0):
        raise ValueError(f"the step h must be positive and finite, got {h!r}")
    t = np.asarray(t, dtype=float)
    if not np.all(np.isfinite(t)):
        raise ValueError("t contains NaN or infinite values")
    tp, tm = t + h, t - h
    if np.any(tp == t) or np.any(tm == t):
        worst = float(np.max(np.abs(t)))
        raise ValueError(
            f"the step h = {h!r} is below floating-point resolution at |t| = {worst!r} "
            "(t + h == t); choose a larger h"
        )
    diff = np.asarray(f(tp), dtype=float) - np.asarray(f(tm), dtype=float)
    if diff.shape[: t.ndim] != t.shape:
        raise ValueError(f"f(t) must have leading shape {t.shape} (that of t), got {diff.shape}")
    step = tp - tm  # the representable 2h at each t
    return diff / step.reshape(step.shape + (1,) * (diff.ndim - step.ndim))
