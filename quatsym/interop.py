"""Interoperation with other quaternion conventions: scalar-last arrays and scipy rotations.

quatsym is **scalar first**, ``(w, x, y, z)``, and lives on S³, where ``q``
and ``−q`` are different points.  ``scipy.spatial.transform`` is
**scalar last**, ``(x, y, z, w)``, and works with rotations, where ``q`` and
``−q`` are the same (``Rotation.as_quat`` may return either sign).  This
module converts between the two and provides the sign-aware helpers needed to
compare curves across them:

* :func:`to_scalar_last` / :func:`to_scalar_first` — array reordering only;
* :func:`to_scipy` / :func:`from_scipy` — scipy ``Rotation`` ↔ scalar-first
  arrays;
* :func:`sign_consistent` — flip signs so that ``⟨qᵢ, qᵢ₊₁⟩ ≥ 0`` (same
  rotations, a shorter path on S³);
* :func:`distance_up_to_sign` — ``min(|p − q|, |p + q|)``, the distance
  between the *rotations* of p and q measured in R⁴;
* :class:`ScipyCurve` — a scipy ``Slerp`` / ``RotationSpline`` with the
  calling convention of the quatsym curves.

scipy is an optional dependency (the ``reference`` extra); only
:func:`to_scipy`, :func:`from_scipy` and :class:`ScipyCurve` need it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import numeric
from .interpolation import as_keys, as_parameter, shortest_path_keys
from .kinds import QuaternionLike

__all__ = [
    "to_scalar_last",
    "to_scalar_first",
    "to_scipy",
    "from_scipy",
    "sign_consistent",
    "distance_up_to_sign",
    "ScipyCurve",
]


def to_scalar_last(q: ArrayLike) -> NDArray[np.float64]:
    """(w, x, y, z) → (x, y, z, w) along the last axis (scipy's order).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions, scalar first (quatsym's order).

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        The same quaternions, scalar last.

    Examples
    --------
    >>> to_scalar_last([1, 2, 3, 4])
    array([2., 3., 4., 1.])
    """
    a = numeric.as_quaternions(q)
    return np.roll(a, -1, axis=-1)


def to_scalar_first(q: ArrayLike) -> NDArray[np.float64]:
    """(x, y, z, w) → (w, x, y, z) along the last axis (quatsym's order).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions, scalar last (scipy's order).

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        The same quaternions, scalar first.

    Examples
    --------
    >>> to_scalar_first([2, 3, 4, 1])
    array([1., 2., 3., 4.])
    """
    a = numeric.as_quaternions(q)
    return np.roll(a, 1, axis=-1)


def _require_scipy() -> Any:
    try:
        from scipy.spatial.transform import Rotation
    except ImportError as exc:  # pragma: no cover - scipy is in the reference extra
        raise ImportError("scipy is needed for this (pip install 'quatsym[reference]')") from exc
    return Rotation


def to_scipy(q: ArrayLike | QuaternionLike | Sequence[QuaternionLike]) -> Any:
    """A scipy ``Rotation`` from unit quaternions given **scalar first** (w, x, y, z).

    ``q`` may be an array-like of shape (4,) or (n, 4), a sympy Quaternion or
    a sequence of them.  The quaternions must be unit (they are not silently
    normalized, unlike ``Rotation.from_quat``).

    Parameters
    ----------
    q : array_like (4,) or (n, 4), sympy.Quaternion, or sequence of them
        Unit quaternions, scalar first.

    Returns
    -------
    scipy.spatial.transform.Rotation
        A single rotation for one quaternion, a stack for (n, 4).

    Raises
    ------
    ValueError
        for a wrong shape, NaN/inf or non-unit input.

    Examples
    --------
    >>> r = to_scipy([0, 0, 0, 1])          # w = 0, z = 1: half-turn about z
    >>> r.as_quat()                          # scipy's order is (x, y, z, w)
    array([0., 0., 1., 0.])
    >>> to_scipy([[1, 0, 0, 0], [0, 1, 0, 0]]).as_rotvec()
    array([[0.        , 0.        , 0.        ],
           [3.14159265, 0.        , 0.        ]])
    """
    Rotation = _require_scipy()
    a = numeric.as_quaternions(q)  # sympy Quaternions (and sequences of them) converted
    if a.ndim > 2:
        raise ValueError(f"q must have shape (4,) or (n, 4), got {a.shape}")
    a = numeric.require_unit(a, "q")
    return Rotation.from_quat(to_scalar_last(a))


def from_scipy(rot: Any) -> NDArray[np.float64]:
    """Unit quaternions **scalar first** (w, x, y, z) of a scipy ``Rotation``.

    The sign is scipy's (``Rotation.as_quat()``); for a rotation, q and −q are
    the same, so compare with :func:`distance_up_to_sign`.

    Parameters
    ----------
    rot : scipy.spatial.transform.Rotation
        A single rotation or a stack.

    Returns
    -------
    numpy.ndarray
        Shape (4,) for a single rotation, (n, 4) for a stack.

    Raises
    ------
    TypeError
        if ``rot`` is not a scipy ``Rotation``.

    Examples
    --------
    >>> from scipy.spatial.transform import Rotation
    >>> from_scipy(Rotation.from_quat([0, 0, 1, 0]))
    array([0., 0., 0., 1.])
    """
    Rotation = _require_scipy()
    if not isinstance(rot, Rotation):
        raise TypeError(f"expected a scipy Rotation, got {type(rot).__name__}")
    return to_scalar_first(rot.as_quat())


def sign_consistent(keys: ArrayLike | Sequence[QuaternionLike]) -> NDArray[np.float64]:
    """Keys with signs flipped so that ⟨qᵢ, qᵢ₊₁⟩ ≥ 0 for every i (q₀ kept).

    Each ``qᵢ`` is replaced by ``±qᵢ`` — the same rotation — so that
    consecutive keys lie in the same hemisphere of S³.  This is what a
    rotation interpolator (scipy) effectively does; do it before comparing an
    S³ curve with one (or build the curve with ``shortest_path=True``, which
    does the same through :func:`quatsym.interpolation.shortest_path_keys`).

    Parameters
    ----------
    keys : array_like (n, 4) or sequence of sympy.Quaternion
        Unit quaternions, scalar first.

    Returns
    -------
    numpy.ndarray, shape (n, 4)
        The keys ±qᵢ, q₀ unchanged.

    Examples
    --------
    >>> sign_consistent([[1, 0, 0, 0], [-0.6, -0.8, 0, 0], [0, -1, 0, 0]])
    array([[1. , 0. , 0. , 0. ],
           [0.6, 0.8, 0. , 0. ],
           [0. , 1. , 0. , 0. ]])
    """
    return shortest_path_keys(as_keys(keys))[0] + 0.0  # no negative zeros


def distance_up_to_sign(p: ArrayLike, q: ArrayLike) -> NDArray[np.float64]:
    """d(p, q) = min(|p − q|, |p + q|), along the last axis.

    Zero exactly when p = ±q, i.e. when p and q are the same rotation.

    Parameters
    ----------
    p, q : array_like (..., 4)
        Quaternions; their leading axes broadcast.

    Returns
    -------
    numpy.ndarray, shape (...)
        d(p, q) for each pair.

    Examples
    --------
    >>> distance_up_to_sign([1, 0, 0, 0], [-1, 0, 0, 0])
    np.float64(0.0)
    >>> float(distance_up_to_sign([1, 0, 0, 0], [0, 1, 0, 0]))
    1.4142135623730951
    """
    p = numeric.as_quaternions(p, "p")
    q = numeric.as_quaternions(q, "q")
    return np.minimum(np.linalg.norm(p - q, axis=-1), np.linalg.norm(p + q, axis=-1))


class ScipyCurve:
    """A scipy rotation interpolator as a curve t ↦ q(t), scalar first.

    Wraps ``scipy.spatial.transform.Slerp`` or ``RotationSpline`` (anything
    with ``.times`` whose call returns a ``Rotation``) with the calling
    convention of the quatsym curves: ``t`` in ``[times[0], times[-1]]``, a
    float gives shape (4,), an array (m,) gives (m, 4); out-of-range or
    non-finite ``t`` raises ``ValueError``.  Signs are scipy's (q ≡ −q).

    Parameters
    ----------
    interpolator : scipy Slerp or RotationSpline
        The interpolator (anything with ``.times`` whose call returns a ``Rotation``).

    Examples
    --------
    >>> from scipy.spatial.transform import Slerp
    >>> curve = ScipyCurve(Slerp([0, 1], to_scipy([[1, 0, 0, 0], [0, 0, 0, 1]])))
    >>> curve(0.5)
    array([0.70710678, 0.        , 0.        , 0.70710678])
    >>> curve([0.0, 1.0]).shape
    (2, 4)
    >>> curve(2.0)
    Traceback (most recent call last):
    ...
    ValueError: t must lie in [0, 1]; got values from 2.0 to 2.0
    """

    def __init__(self, interpolator: Any) -> None:
        if not hasattr(interpolator, "times") or not callable(interpolator):
            raise TypeError(
                "expected a scipy Slerp or RotationSpline (callable with .times), "
                f"got {type(interpolator).__name__}"
            )
        self.interpolator = interpolator
        self.times = np.asarray(interpolator.times, dtype=float)

    @classmethod
    def slerp(cls, keys: ArrayLike | Sequence[QuaternionLike], *, scalar_first: bool = True) -> ScipyCurve:
        """scipy ``Slerp`` through ``keys`` at times 0, 1, …, n−1.

        ``keys`` as for :func:`quatsym.interpolation.as_keys` (scalar first,
        or scalar last with ``scalar_first=False``).

        >>> ScipyCurve.slerp([[1, 0, 0, 0], [0, 1, 0, 0]]).times
        array([0., 1.])
        """
        from scipy.spatial.transform import Slerp

        k = as_keys(keys, scalar_first=scalar_first)
        return cls(Slerp(np.arange(len(k), dtype=float), to_scipy(k)))

    @classmethod
    def rotation_spline(
        cls, keys: ArrayLike | Sequence[QuaternionLike], *, scalar_first: bool = True
    ) -> ScipyCurve:
        """scipy ``RotationSpline`` (C², cubic in rotation vectors) through ``keys`` at 0 … n−1.

        The method of the reference in scipy's ``RotationSpline`` docstring,
        "Smooth Attitude Interpolation"
        (https://github.com/scipy/scipy/files/2932755/attitude_interpolation.pdf):
        on each segment the rotation vector of the rotation relative to the
        segment's first key is cubic in t, with angular rate and acceleration
        continuous at the keys.  ``keys`` as for
        :func:`quatsym.interpolation.as_keys`.

        >>> ScipyCurve.rotation_spline([[1, 0, 0, 0], [0, 1, 0, 0]]).times
        array([0., 1.])
        >>> ScipyCurve.rotation_spline([[0, 0, 0, 1], [1, 0, 0, 0]], scalar_first=False)(1.0)
        array([0., 1., 0., 0.])
        """
        from scipy.spatial.transform import RotationSpline

        k = as_keys(keys, scalar_first=scalar_first)
        return cls(RotationSpline(np.arange(len(k), dtype=float), to_scipy(k)))

    def __call__(self, t: ArrayLike) -> NDArray[np.float64]:
        a, scalar = as_parameter(t, self.times[0], self.times[-1])
        out = from_scipy(self.interpolator(a))
        return out[0] if scalar else out

    def __repr__(self) -> str:
        return f"ScipyCurve({type(self.interpolator).__name__}, {len(self.times)} keys)"
