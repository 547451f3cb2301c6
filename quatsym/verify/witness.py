r"""Numeric witnesses: an identity evaluated at seeded random points and special points; corroboration only.

:func:`witness` evaluates ``expr`` (a sympy expression, lambdified with numpy,
or a vectorized Python callable) at ``n`` seeded random points of the named
samplers **and** at each sampler's special points (interval ends and middle,
0; the units ±1, ±i, ±j, ±k of S³; the axes of S²), and compares every error
with a tolerance relative to the size of the terms it came from:

.. math::

    \lvert \mathrm{value}\rvert \le \mathrm{rtol} \cdot \mathrm{scale} + \mathrm{atol}
    \quad \text{at every sample,}

where ``scale`` is Σ|terms| — the expression with every sum replaced by the sum
of the absolute values of its terms, evaluated at the sample — so cancellation
between large terms is allowed the rounding error it really has, and an error
of 5·10⁻¹⁰ on terms of size 1 is not; but never more than
``SCALE_CAP · max(1, |value|)`` (10¹¹ times the evaluated sum, floored at 1), so
terms that cancel exactly (10²⁰·(sin²x + cos²x − 1) + 5) cannot inflate the
tolerance until a claim that is identically 5 passes: with the default rtol, a
value above 0.1 at some sample always fails.  A callable's scale is 1 unless
``scale=`` gives another callable.  Non-finite values, complex values and a
callable that does not return one value per sample fail (with their count) or
raise ``TypeError``.  A witness is evidence, never proof.

The printed verdict shows the largest share of the tolerance used, as the bound
``max error / tolerance < 0.1`` (:data:`WITNESS_MARGIN`): the same on every
machine, where the error itself differs in its last digits.  ``max_error``
and ``ratio`` keep the measured values.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy
from sympy.algebras.quaternion import Quaternion

from ..algebra import components
from ..bounds import bound as format_bound
from .proof import _flatten

__all__ = [
    "Sampler",
    "UnitQuaternions",
    "UnitVectors",
    "Uniform",
    "UniformPoints",
    "Witness",
    "witness",
    "WITNESS_RTOL",
    "WITNESS_ATOL",
    "WITNESS_TOLERANCE",
    "WITNESS_MARGIN",
]

#: The scale Σ|terms| is capped at this multiple of max(1, |value|) (the evaluated sum, floored at 1).
SCALE_CAP = 1e11
#: Relative tolerance of :func:`witness`: about 4500 units in the last place of the terms' size.
WITNESS_RTOL = 1e-12
#: Absolute floor of the tolerance of :func:`witness`.
WITNESS_ATOL = 1e-13
#: The old name of the absolute floor (``tolerance=`` sets it).
WITNESS_TOLERANCE = WITNESS_ATOL
#: A witness prints ``max error / tolerance < 0.1`` (:func:`quatsym.bounds.bound`), not the error's
#: machine-dependent digits; a larger share of the tolerance prints ``NOT below 0.1``, which fails
#: ``quatsym verify`` (choose a tolerance with a margin of 10 over the noise).
WITNESS_MARGIN = 0.1


class Sampler:
    """Draws ``n`` random points of a set, shape ``(n, dim)``; :meth:`Sampler.special` lists its fixed points."""

    dim: int = 1
    description: str = ""

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError

    def special(self) -> np.ndarray:
        """Points always sampled besides the random ones, shape ``(k, dim)`` (none by default)."""
        return np.empty((0, self.dim))


def _points(special: Sequence[Sequence[float]], dim: int, what: str) -> np.ndarray:
    a = np.asarray(special, dtype=float).reshape(-1, dim) if len(special) else np.empty((0, dim))
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{what}: special points must be finite")
    return a


class _UnitSphere(Sampler):
    """Uniform points of the unit sphere in R^dim (normalized Gaussians), with unit special points."""

    sphere = ""  # its name in the description: "S³", "S²"
    points = ""  # what its points are called in messages: "unit quaternions"

    def __init__(self, special: Sequence[Sequence[float]]) -> None:
        name = type(self).__name__
        self._special = _points(special, self.dim, name)
        if not np.allclose(np.linalg.norm(self._special, axis=1), 1, atol=1e-12):
            raise ValueError(f"{name}: special points must be {self.points}")
        self.description = f"uniform on {self.sphere}" + _special_text(self._special)

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        x = rng.standard_normal((n, self.dim))
        return x / np.linalg.norm(x, axis=1, keepdims=True)

    def special(self) -> np.ndarray:
        return self._special


class UnitQuaternions(_UnitSphere):
    """Uniform (Haar) points of S³ (normalized Gaussians); special points ±1, ±i, ±j, ±k.

    ``special``: other special points (unit 4-vectors), e.g. :attr:`PURE_UNITS`
    for a claim that excludes q = ±1, or ``()`` for none.

    >>> UnitQuaternions().draw(np.random.default_rng(0), 3).shape, UnitQuaternions().special().shape
    ((3, 4), (8, 4))
    """

    dim, sphere, points = 4, "S³", "unit quaternions"
    #: The eight units ±1, ±i, ±j, ±k (the default special points).
    UNITS = tuple(tuple(s * float(i == k) for i in range(4)) for k in range(4) for s in (1, -1))
    #: The six pure units ±i, ±j, ±k (for a claim that excludes q = ±1).
    PURE_UNITS = UNITS[2:]

    def __init__(self, special: Sequence[Sequence[float]] = UNITS) -> None:
        super().__init__(special)


class UnitVectors(_UnitSphere):
    """Uniform points of the unit sphere S² ⊂ Im H; special points ±e₁, ±e₂, ±e₃.

    >>> bool(np.allclose(np.linalg.norm(UnitVectors().draw(np.random.default_rng(0), 5), axis=1), 1))
    True
    """

    dim, sphere, points = 3, "S²", "unit vectors"
    AXES = tuple(tuple(s * float(i == k) for i in range(3)) for k in range(3) for s in (1, -1))

    def __init__(self, special: Sequence[Sequence[float]] = AXES) -> None:
        super().__init__(special)


def _special_text(points: np.ndarray) -> str:
    k = len(points)
    return f" (+{k} special point{'s' if k != 1 else ''})" if k else ""


class Uniform(Sampler):
    """Uniform reals in ``[lo, hi]``; special points lo, hi (unless ``endpoints=False``), the middle, and 0.

    >>> Uniform(0, math.pi).description
    'uniform in [0, 3.14159] (+3 special points)'
    >>> Uniform(-1, 1, endpoints=False).special().ravel().tolist()
    [0.0]
    """

    dim = 1

    def __init__(self, lo: float, hi: float, *, endpoints: bool = True) -> None:
        self.lo, self.hi = float(lo), float(hi)
        if not (math.isfinite(self.lo) and math.isfinite(self.hi) and self.lo < self.hi):
            raise ValueError(f"Uniform needs finite lo < hi, got [{lo}, {hi}]")
        pts = [self.lo, self.hi] if endpoints else []
        pts.append((self.lo + self.hi) / 2)
        if self.lo < 0 < self.hi:
            pts.append(0.0)
        self._special = np.array(sorted(set(pts)))[:, None]
        left, right = ("[", "]") if endpoints else ("(", ")")
        self.description = f"uniform in {left}{self.lo:g}, {self.hi:g}{right}" + _special_text(self._special)

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.uniform(self.lo, self.hi, size=(n, 1))

    def special(self) -> np.ndarray:
        return self._special


class UniformPoints(Uniform):
    """Uniform points of the box ``[lo, hi]^dim``, shape ``(n, dim)``: e.g. control points in Rᵈⁱᵐ.

    ``dim ≥ 2`` (for one coordinate use :class:`Uniform`, whose draws reach a
    callable as shape ``(n,)``).  Special points: the corners (lo, …, lo) and
    (hi, …, hi), the center, and 0 if it lies inside.

    >>> UniformPoints(-1, 1, 3).draw(np.random.default_rng(0), 5).shape
    (5, 3)
    >>> UniformPoints(-1, 1, 3).description
    'uniform in [-1, 1]^3 (+3 special points)'
    """

    def __init__(self, lo: float, hi: float, dim: int) -> None:
        super().__init__(lo, hi)
        if not isinstance(dim, numbers.Integral) or isinstance(dim, bool) or dim < 2:
            raise ValueError(f"UniformPoints needs an integer dim >= 2, got {dim!r}")
        self.dim = int(dim)
        self._special = np.repeat(self._special, self.dim, axis=1)
        self.description = f"uniform in [{self.lo:g}, {self.hi:g}]^{self.dim}" + _special_text(self._special)

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.uniform(self.lo, self.hi, size=(n, self.dim))


@dataclass
class Witness:
    """The outcome of :func:`witness`: the largest error over seeded random and special points.

    ``holds`` when every value is finite and real and within
    ``rtol · scale + tolerance`` at its sample (``tolerance`` is the absolute floor).
    """

    claim: str
    n: int
    seed: int
    tolerance: float
    max_error: float
    samplers: tuple
    rtol: float = WITNESS_RTOL
    n_special: int = 0
    within: bool = True
    nonfinite: int = 0
    complex_values: int = 0
    scale_rule: str = "Σ|terms|"
    #: max over the samples of error / (rtol · scale + tolerance), printed as a bound (:data:`WITNESS_MARGIN`).
    ratio: float = 0.0

    @property
    def holds(self) -> bool:
        return bool(self.within and self.nonfinite == 0 and self.complex_values == 0
                    and np.isfinite(self.max_error))

    def __bool__(self) -> bool:
        return self.holds

    def __repr__(self) -> str:
        status = "WITNESSED" if self.holds else "FAILED"
        total = self.n + self.n_special
        where = f"{total} samples ({self.n} random)" if self.n_special else f"{total} random samples"
        lines = [
            f"{status}: {self.claim}",
            f"  {where}, seed {self.seed}: " + "; ".join(self.samplers),
            f"  max error / tolerance {format_bound(self.ratio, WITNESS_MARGIN)}; "
            f"tolerance {self.rtol:.0e}·scale + {self.tolerance:.0e}, scale = {self.scale_rule}",
        ]
        if self.nonfinite:
            lines.append(f"  {self.nonfinite} of {total} samples are not finite (NaN or inf)")
        if self.complex_values:
            lines.append(f"  {self.complex_values} of {total} samples are complex")
        if not self.within:
            lines.append("  the error exceeds the tolerance")
        return "\n".join(lines)


def _slot_symbols(slot: Any) -> list:
    if isinstance(slot, Quaternion):
        return list(components(slot))
    if isinstance(slot, (sympy.MatrixBase, list, tuple)):
        return list(slot)
    return [slot]


def _magnitude(e: Any) -> Any:
    """The expression with every sum replaced by the sum of the absolute values of its terms."""
    if e.is_Add:
        return sympy.Add(*[_magnitude(a) for a in e.args])
    if e.is_Mul:
        return sympy.Mul(*[_magnitude(a) for a in e.args])
    if e.is_Pow and e.exp.is_Integer and e.exp > 0:
        return _magnitude(e.base) ** e.exp
    return sympy.Abs(e)


def _draws(samplers: Mapping, rng: np.random.Generator, n: int) -> tuple[dict, int]:
    """Random rows for every slot, then for each slot its special points with the others random."""
    random = {slot: _rows(s, s.draw(rng, n), n) for slot, s in samplers.items()}
    blocks = [random]
    for slot, s in samplers.items():
        pts = s.special()
        if len(pts):
            block = {other: o.draw(rng, len(pts)) for other, o in samplers.items() if other is not slot}
            block[slot] = np.asarray(pts, dtype=float)
            blocks.append(block)
    draws = {slot: np.concatenate([b[slot] for b in blocks]) for slot in samplers}
    return draws, sum(len(b[next(iter(samplers))]) for b in blocks[1:]) if samplers else 0


def _rows(sampler: Sampler, drawn: Any, n: int) -> np.ndarray:
    """A sampler's draw, checked: ``n`` finite rows of ``sampler.dim`` numbers."""
    a = np.asarray(drawn, dtype=float)
    if a.shape != (n, sampler.dim):
        raise ValueError(f"{type(sampler).__name__}.draw must return shape ({n}, {sampler.dim}), got {a.shape}")
    return a


def _as_values(out: Any, total: int, what: str) -> np.ndarray:
    values = np.asarray(out)
    if values.ndim == 0 or values.shape[0] != total or values.size == 0:
        raise TypeError(
            f"{what} must return one value per sample, an array of shape ({total}, ...), "
            f"but returned shape {values.shape}"
        )
    return values.reshape(total, -1)


def witness(
    expr: Any,
    samplers: Mapping[object, Sampler],
    *,
    n: int = 1000,
    seed: int = 0,
    tolerance: float = WITNESS_ATOL,
    rtol: float = WITNESS_RTOL,
    scale: Callable[..., object] | None = None,
    claim: str | None = None,
) -> Witness:
    r"""Check ``expr ≈ 0`` at ``n`` seeded random points and the samplers' special points.

    Every sample must satisfy

    .. math::

        \lvert \mathrm{value}\rvert \le \mathrm{rtol} \cdot \mathrm{scale} + \mathrm{atol}, \qquad
        \mathrm{scale} = \min\Bigl(\sum \lvert\mathrm{terms}\rvert,\;
        10^{11} \max(1, \lvert\mathrm{value}\rvert)\Bigr)

    with ``atol`` = ``tolerance``, for a sympy ``expr`` (a callable's scale is 1, or
    ``scale=``); the module docstring explains the scale.

    Parameters
    ----------
    expr : sympy expression / Matrix / Quaternion, or a callable
        A sympy expression is lambdified with numpy.  A callable takes the
        samples as keyword arguments (arrays of shape ``(N, dim)``, or ``(N,)``
        for dim 1, N = random + special samples) and returns residuals with
        leading dimension N.
    samplers : mapping from a *slot* to a :class:`Sampler`
        For a sympy ``expr`` a slot is a Symbol, a Quaternion of symbols or a
        sequence of symbols; for a callable it is the keyword name.
    n, seed : int
        Number of random samples and the seed of ``numpy.random.default_rng``.
    tolerance : float
        The absolute floor ``atol`` of the tolerance ``rtol·scale + atol``.
    rtol : float
        The relative part of the tolerance.
    scale : callable, optional
        For a callable ``expr``: the per-sample scale, called like ``expr``
        (default 1).  For a sympy expression the scale is Σ|terms|.
    claim : str, optional
        Text describing the claim.

    Returns
    -------
    Witness
        ``WITNESSED`` when every sample is within tolerance, else ``FAILED``
        (with the count of non-finite or complex samples, if any).

    Raises
    ------
    ValueError
        for n < 1, a slot whose symbols do not match its sampler, an
        unsampled symbol.
    TypeError
        if a callable does not return one value per sample.

    Examples
    --------
    >>> t = sympy.Symbol('t', real=True)
    >>> witness(sympy.sin(t)**2 + sympy.cos(t)**2 - 1, {t: Uniform(-10, 10)}, claim='sin² + cos² = 1')
    WITNESSED: sin² + cos² = 1
      1003 samples (1000 random), seed 0: t ~ uniform in [-10, 10] (+3 special points)
      max error / tolerance < 0.1; tolerance 1e-12·scale + 1e-13, scale = Σ|terms| ≤ 1e11·max(1, |value|)
    >>> bool(witness(sympy.sin(t) - t, {t: Uniform(-1, 1)}))
    False
    >>> bool(witness((t + 1)**2 - t**2 - 2*t - 1, {t: Uniform(1e6, 1e7)}))  # cancellation of terms ~1e14
    True
    """
    if not isinstance(n, numbers.Integral) or isinstance(n, bool) or n < 1:
        raise ValueError(f"witness needs n >= 1 samples, got {n!r}")
    for name, value in (("tolerance", tolerance), ("rtol", rtol)):
        if not isinstance(value, numbers.Real) or isinstance(value, bool) or not (0 <= float(value) < np.inf):
            raise ValueError(f"witness: {name} must be a finite number >= 0, got {value!r}")
    if not isinstance(samplers, Mapping) or not all(isinstance(s, Sampler) for s in samplers.values()):
        raise TypeError("witness: samplers must map each symbol (or tuple of symbols) to a Sampler "
                        "(Uniform, UnitQuaternions, …)")
    rng = np.random.default_rng(seed)
    draws, n_special = _draws(samplers, rng, n)
    total = n + n_special
    descr = tuple(f"{_slot_name(slot)} ~ {s.description}" for slot, s in samplers.items())
    if callable(expr) and not isinstance(expr, (sympy.Basic, sympy.MatrixBase)):
        kwargs = {slot: (a[:, 0] if a.shape[1] == 1 else a) for slot, a in draws.items()}
        with np.errstate(all="ignore"):
            values = _as_values(expr(**kwargs), total, "the witnessed callable")
            scales = (np.ones((total, 1)) if scale is None
                      else np.abs(_as_values(scale(**kwargs), total, "the scale callable")))
        rule = "1 (a callable)" if scale is None else "given by scale="
    else:
        syms, cols = [], []
        for slot, a in draws.items():
            ss = _slot_symbols(slot)
            if len(ss) != a.shape[1]:
                raise ValueError(f"slot {slot} has {len(ss)} symbols but its sampler draws {a.shape[1]}")
            syms.extend(ss)
            cols.extend(a.T)
        parts = _flatten(expr)
        free = set().union(*(p.free_symbols for p in parts)) - set(syms)
        if free:
            names = ", ".join(sorted(map(str, free)))
            raise ValueError(f"witness has no sampler for the symbol(s) {names}")
        f = sympy.lambdify(syms, parts + [_magnitude(p) for p in parts], modules="numpy")
        with np.errstate(all="ignore"):
            out = f(*cols)
        out = np.array([np.broadcast_to(np.asarray(v, dtype=complex), (total,)) for v in out]).T
        values, scales = out[:, : len(parts)], np.abs(out[:, len(parts):])
        rule = "Σ|terms| ≤ 1e11·max(1, |value|)"
    if scales.shape[1] not in (1, values.shape[1]):
        scales = np.max(scales, axis=1, keepdims=True)
    if rule.startswith("Σ"):  # exact cancellation of huge terms cannot inflate it past SCALE_CAP·max(1, |value|)
        with np.errstate(all="ignore"):
            scales = np.minimum(scales, SCALE_CAP * np.maximum(1.0, np.abs(values)))
    with np.errstate(all="ignore"):
        finite = np.all(np.isfinite(values), axis=1) & np.all(np.isfinite(scales), axis=1)
        err = np.abs(values.real) if not np.iscomplexobj(values) else np.abs(values)
        imag = np.abs(values.imag) if np.iscomplexobj(values) else np.zeros_like(err)
        bound = rtol * scales.real + tolerance
        complex_rows = finite & np.any(imag > bound, axis=1)
        within = bool(np.all(err[finite] <= np.broadcast_to(bound, err.shape)[finite]))
        ratio = float(np.max(np.where(err > 0, err / bound, 0.0)[finite])) if finite.any() and err.size else 0.0
    max_error = float(np.max(err[finite])) if finite.any() and err.size else 0.0
    if not finite.all():
        max_error = ratio = float("nan")
    return Witness(claim or "expression ≡ 0", n, seed, float(tolerance), max_error, descr, float(rtol),
                   n_special, within, int((~finite).sum()), int(complex_rows.sum()), rule, ratio)


def _slot_name(slot: Any) -> str:
    if isinstance(slot, Quaternion):
        return "(" + ", ".join(str(c) for c in components(slot)) + ")"
    if isinstance(slot, (list, tuple, sympy.MatrixBase)):
        return "(" + ", ".join(str(c) for c in slot) + ")"
    return str(slot)
