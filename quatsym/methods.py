"""The interpolants under comparison, as factories (keys, times) ↦ curve on the key times.

A *method* is a callable ``method(keys, times)`` taking keys (n, 4), scalar
first, and strictly increasing times (n,), and returning a curve: a callable
on an array of t in ``[times[0], times[-1]]`` returning (N, 4) unit
quaternions, with a ``domain`` attribute.  :data:`METHODS` lists them by name:

* ``"slerp"`` — :class:`quatsym.SlerpChain` (C⁰);
* ``"squad"`` — :class:`quatsym.Squad` (Shoemake 1987, C¹);
* ``"bezier"`` — :class:`quatsym.BezierS3` (Shoemake 1985 control points, C¹);
* ``"blend"`` — :class:`quatsym.CircularBlend` (linear parametrization, ``"circle"`` ends);
* ``"blend_c1"`` — :class:`quatsym.CircularBlend` with ``parametrization="c1"``;
* ``"rotation_spline"`` — scipy's ``RotationSpline`` (C², cubic rotation
  vectors; non-uniform times native);
* ``"bspline"`` — :class:`quatsym.bspline.CumulativeBSpline` (Kim–Kim–Shin, C²;
  non-uniform times native).

The quatsym curves above are parametrized by the key index u ∈ [0, n − 1];
for them :class:`UniformTimes` maps t = t₀ + u·h and refuses non-uniform
times (until the curves take ``times=`` themselves).  Keys are taken as given
(no sign flips): pass sign-consistent keys (⟨kᵢ, kᵢ₊₁⟩ ≥ 0) to compare
rotation curves; scipy's curve is sign-invariant anyway.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeAlias

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .blend import CircularBlend
from .bspline import CumulativeBSpline
from .interop import from_scipy, to_scipy
from .interpolation import BezierS3, SlerpChain, Squad

Floats = NDArray[np.float64]

#: a curve on the key times: t (N,) ↦ (N, 4), with ``.domain``.
Curve: TypeAlias = Any
#: a method: (keys (n, 4), times (n,)) ↦ Curve.
Method: TypeAlias = Callable[[Floats, Floats], Curve]

__all__ = ["UniformTimes", "RotationSplineCurve", "METHODS", "Method", "uniform_spacing"]

#: relative tolerance for calling key times uniform.
UNIFORM_RTOL = 1e-9


def uniform_spacing(times: ArrayLike) -> float:
    """The spacing h of uniform ``times``; ``ValueError`` if they are not uniform (relative 1e-9).

    >>> uniform_spacing([0.0, 0.5, 1.0])
    0.5
    >>> uniform_spacing([0.0, 0.5, 2.0])
    Traceback (most recent call last):
    ...
    ValueError: times are not uniform (spacings from 0.5 to 1.5); this curve takes uniformly spaced keys only
    """
    t = np.asarray(times, dtype=float)
    d = np.diff(t)
    if t.ndim != 1 or t.size < 2 or np.any(d <= 0):
        raise ValueError("times must be a strictly increasing 1-d array of at least 2 values")
    h = (t[-1] - t[0]) / (t.size - 1)
    if np.max(np.abs(d - h)) > UNIFORM_RTOL * abs(h):
        raise ValueError(
            f"times are not uniform (spacings from {d.min():.3g} to {d.max():.3g}); "
            "this curve takes uniformly spaced keys only"
        )
    return float(h)


class UniformTimes:
    """t ↦ curve((t − t₀)/h): a curve on key indices u ∈ [0, n − 1] put on uniform key times.

    >>> c = UniformTimes(SlerpChain([[1, 0, 0, 0], [0, 1, 0, 0]]), [2.0, 4.0])
    >>> c.domain, c(3.0).round(6)
    ((2.0, 4.0), array([0.707107, 0.707107, 0.      , 0.      ]))
    """

    def __init__(self, curve: Curve, times: ArrayLike) -> None:
        self.curve = curve
        self.times = np.asarray(times, dtype=float)
        self.h = uniform_spacing(self.times)

    @property
    def domain(self) -> tuple[float, float]:
        return (float(self.times[0]), float(self.times[-1]))

    def __call__(self, t: ArrayLike) -> Floats:
        u = (np.asarray(t, dtype=float) - self.times[0]) / self.h
        inside = np.clip(u, 0.0, len(self.times) - 1.0)
        u = np.where(np.abs(u - inside) <= 1e-9 * len(self.times), inside, u)  # rounding at the ends
        return np.asarray(self.curve(u), dtype=float)

    def __repr__(self) -> str:
        return f"UniformTimes({self.curve!r}, h={self.h:g})"


class RotationSplineCurve:
    """scipy's ``RotationSpline(times, keys)`` as a curve: q(t) scalar first, ω and ω′ from scipy.

    ``spline`` is the scipy object (its ``spline(t, 1)``, ``spline(t, 2)`` give
    scipy's angular rate and acceleration); this wrapper only converts the
    quaternion order (scipy is scalar last) and checks t against the domain.

    >>> c = RotationSplineCurve(np.array([[1.0, 0, 0, 0], [0.0, 1, 0, 0]]), np.array([0.0, 2.0]))
    >>> c.domain, c(np.array([2.0])).round(12) + 0.0
    ((0.0, 2.0), array([[0., 1., 0., 0.]]))
    """

    def __init__(self, keys: ArrayLike, times: ArrayLike) -> None:
        from scipy.spatial.transform import RotationSpline

        self.times = np.asarray(times, dtype=float)
        self.spline = RotationSpline(self.times, to_scipy(np.asarray(keys, dtype=float)))

    @property
    def domain(self) -> tuple[float, float]:
        return (float(self.times[0]), float(self.times[-1]))

    def __call__(self, t: ArrayLike) -> Floats:
        a = np.asarray(t, dtype=float)
        lo, hi = self.domain
        if a.size and (a.min() < lo or a.max() > hi):
            raise ValueError(f"t must lie in [{lo:g}, {hi:g}]; got values from {a.min()} to {a.max()}")
        out = from_scipy(self.spline(np.atleast_1d(a)))
        return out[0] if a.ndim == 0 else out

    def __repr__(self) -> str:
        return f"RotationSplineCurve({len(self.times)} keys)"


def _uniform(factory: Callable[[Floats], Curve]) -> Method:
    def method(keys: Floats, times: Floats) -> Curve:
        return UniformTimes(factory(keys), times)

    return method


#: name ↦ method, in the order of the tables.
METHODS: dict[str, Method] = {
    "slerp": _uniform(SlerpChain),
    "squad": _uniform(Squad),
    "bezier": _uniform(BezierS3),
    "blend": _uniform(CircularBlend),
    "blend_c1": _uniform(lambda k: CircularBlend(k, parametrization="c1")),
    "rotation_spline": RotationSplineCurve,
    "bspline": CumulativeBSpline,
}
