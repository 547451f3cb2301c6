"""Keys of a curve, parsed once: the one boundary between user input and the curves.

:func:`parse_keys` turns every accepted form of keys — an ``(n, 4)`` array or
nested list (scalar first, or scalar last with ``scalar_first=False``), sympy
``Quaternion`` s or exact numbers, a scipy ``Rotation`` stack, float32 or
float16 arrays — with optional key times into one :class:`Keys` value.  The
curves (:class:`quatsym.CircularBlend`, :class:`quatsym.SlerpChain`,
:class:`quatsym.Squad`, :class:`quatsym.BezierS3`) work on that value and
never classify their input again.

Rules (each refusal a one-line ``ValueError`` / ``TypeError`` naming the key
by its index in the user's sequence):

* **Float keys** are converted to float64 (float32 / float16 keys are also
  normalized there; float64 keys are kept as given).  They must be unit to within a
  tolerance that depends on their dtype, :func:`unit_tolerance`:
  ``max(1e-9, 16·eps)`` — 1e-9 for float64 (and Python floats), 1.9e-6 for
  float32 (glTF and engine exports), 0.0156 for float16.  The result is
  always float64 (``Keys.values``).
* **Exact keys** (integers, ``sympy.Rational``, ``sqrt(2)/2``, sympy
  Quaternions; no float anywhere) are kept exactly too (``Keys.exact``); they
  must be exactly unit.  sympy is imported only for them.
* **A scipy Rotation** is scalar last and has no sign (``q ≡ −q``): it is read
  with ``as_quat()`` and implies ``shortest_path=True``.
* ``shortest_path=True`` flips signs so that ``⟨qᵢ, qᵢ₊₁⟩ ≥ 0`` (the same
  rotations; :func:`quatsym.interpolation.shortest_path_keys`); ``Keys.signs``
  records the flips.  The default ``None`` means ``True`` for a Rotation and
  ``False`` for everything else (on S³, ``q`` and ``−q`` are different keys).
* **Times**: ``times=None`` gives ``0, 1, …, n − 1``; otherwise ``n`` finite,
  strictly increasing numbers (segment i lasts ``times[i+1] − times[i]``).

Anything else (a dict, a string, a list of Rotations, …) is refused with a
short ``TypeError`` whose repr of the input is capped.
"""

from __future__ import annotations

import reprlib
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

if TYPE_CHECKING:  # pragma: no cover
    from sympy.algebras.quaternion import Quaternion

__all__ = ["Keys", "parse_keys", "parse_times", "unit_tolerance", "is_rotation"]

Floats = NDArray[np.float64]

_SHORT = reprlib.Repr()
_SHORT.maxstring = 40
_SHORT.maxother = 40
_SHORT.maxlist = 4
_SHORT.maxtuple = 4


def short_repr(x: object) -> str:
    """A repr of at most about 60 characters, for error messages.

    >>> short_repr(list(range(100)))
    '[0, 1, 2, 3, ...]'
    """
    text = _SHORT.repr(x)
    return text if len(text) <= 60 else text[:57] + "..."


def unit_tolerance(dtype: Any) -> float:
    """max(1e-9, 16·eps(dtype)): how far from unit a key of this float dtype may be.

    >>> unit_tolerance(np.float64), unit_tolerance(np.float32) > 1e-6, unit_tolerance(np.float16) < 0.02
    (1e-09, True, True)
    """
    return max(1e-9, 16 * float(np.finfo(dtype).eps))


def is_rotation(x: object) -> bool:
    """Whether ``x`` is a scipy ``Rotation`` (checked without importing scipy).

    >>> is_rotation(np.eye(4))
    False
    """
    cls = type(x)
    return cls.__name__ == "Rotation" and cls.__module__.startswith("scipy.spatial.transform")


@dataclass(frozen=True)
class Keys:
    """Parsed keys: float64 unit rows (scalar first), optional exact rows, times and signs.

    Attributes
    ----------
    values : numpy.ndarray, shape (n, 4)
        The keys as float64 unit rows, scalar first, signs applied.
    exact : tuple of sympy.Quaternion or None
        The exact keys (signs applied), or None for float keys.
    times : numpy.ndarray, shape (n,)
        The key times, strictly increasing.
    signs : numpy.ndarray, shape (n,)
        The signs σᵢ = ±1 applied by ``shortest_path``.
    shortest_path : bool
        Whether signs were flipped so that ⟨qᵢ, qᵢ₊₁⟩ ≥ 0.
    dtype : numpy.dtype
        The float dtype the keys came in (float64 for exact keys).
    tolerance : float
        The unit tolerance they were checked with (:func:`unit_tolerance`).
    from_rotation : bool
        Whether they came from a scipy Rotation.
    """

    values: Floats
    exact: tuple[Quaternion, ...] | None
    times: Floats
    signs: Floats
    shortest_path: bool
    dtype: np.dtype[Any]
    tolerance: float
    from_rotation: bool = False

    @property
    def n(self) -> int:
        """The number of keys."""
        return int(self.values.shape[0])

    @property
    def durations(self) -> Floats:
        """times[i + 1] − times[i], shape (n − 1,)."""
        return np.diff(self.times)

    @property
    def noise(self) -> float:
        """The rounding level of the keys: eps of their dtype (a chord below 16× this is a repeat)."""
        return float(np.finfo(self.dtype).eps)


def _flag(value: object, name: str, function: str) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{function}: {name} must be True or False, got {short_repr(value)}")
    return bool(value)


def parse_times(times: ArrayLike | None, n: int, function: str) -> Floats:
    """Key times as a float64 array (n,), finite and strictly increasing; ``None`` → 0 … n − 1.

    >>> parse_times(None, 3, "f")
    array([0., 1., 2.])
    >>> parse_times([0, 1, 1], 3, "f")
    Traceback (most recent call last):
    ...
    ValueError: f: times must be strictly increasing, but times[2] = 1.0 <= times[1] = 1.0
    """
    if times is None:
        return np.arange(n, dtype=float)
    if isinstance(times, (str, bytes)):
        raise TypeError(f"{function}: times must be n real numbers, got {short_repr(times)}")
    try:
        t = np.asarray(times, dtype=float)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{function}: times must be n real numbers, got {short_repr(times)}") from exc
    if t.shape != (n,):
        raise ValueError(f"{function}: times must have shape ({n},) (one per key), got {t.shape}")
    bad = np.flatnonzero(~np.isfinite(t))
    if bad.size:
        raise ValueError(f"{function}: times[{int(bad[0])}] = {float(t[bad[0]])!r} is not finite")
    step = np.diff(t)
    bad = np.flatnonzero(~(step > 0))
    if bad.size:
        i = int(bad[0]) + 1
        raise ValueError(
            f"{function}: times must be strictly increasing, but times[{i}] = {float(t[i])!r} <= "
            f"times[{i - 1}] = {float(t[i - 1])!r}"
        )
    return t


def _float_rows(a: NDArray[Any], scalar_first: bool, function: str) -> tuple[Floats, np.dtype[Any], float]:
    """Float rows (n, 4) → unit float64 rows, scalar first, checked with the dtype's tolerance."""
    order = "scalar first" if scalar_first else "scalar last"
    if a.ndim != 2 or a.shape[1] != 4:
        raise ValueError(f"{function}: keys must have shape (n, 4) ({order}), got {a.shape}")
    if a.shape[0] < 2:
        raise ValueError(f"{function}: keys: need at least 2 keys, got {a.shape[0]}")
    dtype = a.dtype if a.dtype.kind == "f" else np.dtype(np.float64)
    x = a.astype(np.float64)
    bad = np.flatnonzero(~np.all(np.isfinite(x), axis=1))
    if bad.size:
        raise ValueError(f"{function}: keys[{int(bad[0])}] contains NaN or infinite values")
    if not scalar_first:
        x = np.roll(x, 1, axis=-1)
    tol = unit_tolerance(dtype)
    lengths = np.sqrt(np.sum(x * x, axis=1))
    bad = np.flatnonzero(np.abs(lengths - 1.0) > tol)
    if bad.size:
        i = int(bad[0])
        raise ValueError(
            f"{function}: keys[{i}] is not a unit quaternion (|keys[{i}]| = {float(lengths[i])!r}, "
            f"tolerance {tol:.2g} for {dtype}); normalize the keys first"
        )
    if dtype == np.float64:  # float64 keys are kept as given (B(tᵢ) = kᵢ to the ulp); others normalized
        return x, dtype, tol
    return x / lengths[:, None], dtype, tol


def parse_keys(
    keys: object,
    *,
    times: ArrayLike | None = None,
    scalar_first: bool = True,
    shortest_path: bool | None = None,
    function: str = "quatsym.parse_keys",
    exact: bool = True,
) -> Keys:
    """Every accepted form of keys → one :class:`Keys` (module docstring for the rules).

    Parameters
    ----------
    keys : array_like, sequence of sympy.Quaternion or scipy Rotation
        An (n, 4) array or nested sequence (float, integer or sympy numbers),
        a sequence of sympy Quaternions, or a scipy ``Rotation`` stack; n ≥ 2.
    times : array_like or None, optional
        n strictly increasing key times (default ``0, 1, …, n − 1``).
    scalar_first : bool, optional
        ``False`` declares rows ``(x, y, z, w)``.
    shortest_path : bool or None, optional
        Flip signs so that ⟨qᵢ, qᵢ₊₁⟩ ≥ 0 (``None``: True
        for a Rotation, else False).
    function : str, optional
        The caller's public name, for messages.
    exact : bool, optional
        Whether exact keys are kept exactly (``Keys.exact``); otherwise
        they are converted to floats.

    Returns
    -------
    Keys
        The parsed keys.

    Raises
    ------
    ValueError
        for a wrong shape, fewer than 2 keys, non-finite or non-unit keys, bad times.
    TypeError
        for unsupported objects (one line), symbolic keys, non-bool flags,
        sympy Quaternions with ``scalar_first=False``.

    Examples
    --------
    >>> k = parse_keys(np.array([[1, 0, 0, 0], [0, 0.6, 0.8, 0]], dtype=np.float32))
    >>> k.values.dtype, k.dtype, k.exact is None, k.times
    (dtype('float64'), dtype('float32'), True, array([0., 1.]))
    >>> parse_keys({"a": 1})
    Traceback (most recent call last):
    ...
    TypeError: quatsym.parse_keys: keys must be an (n, 4) array of unit quaternions, ... got dict {'a': 1}
    """
    scalar_first = _flag(scalar_first, "scalar_first", function)
    if shortest_path is not None and not isinstance(shortest_path, (bool, np.bool_)):
        raise TypeError(f"{function}: shortest_path must be True or False (or None, the default), "
                        f"got {short_repr(shortest_path)}")
    from_rotation = is_rotation(keys)
    exact_rows: list[Quaternion] | None = None
    if from_rotation:
        rot: Any = keys
        if not scalar_first:
            raise TypeError(f"{function}: a scipy Rotation names its own component order; drop scalar_first=False")
        if shortest_path is False:
            raise ValueError(
                f"{function}: a scipy Rotation has no sign (q and -q are the same rotation), so it implies "
                "shortest_path=True; pass qs.from_scipy(rot) to choose signs yourself"
            )
        if rot.single:
            raise ValueError(f"{function}: keys: need at least 2 keys, got a single Rotation")
        values, dtype, tol = _float_rows(np.asarray(rot.as_quat(), dtype=float), False, function)
        shortest_path = True
    else:
        a = _as_array(keys, function)
        if a.dtype.kind == "O":  # sympy objects or numbers in an object array: ask kinds (sympy is loaded)
            from .kinds import Kind, float_array, kind_of

            if any(type(x).__name__ == "Quaternion" for x in np.ravel(a)) and not scalar_first:
                raise TypeError(
                    f"{function}: scalar_first=False declares rows (x, y, z, w); sympy Quaternions "
                    "already name their scalar part, pass them with scalar_first=True"
                )
            if kind_of(keys) is Kind.FLOAT:
                a = float_array(keys, "keys", function, None)
        if a.dtype.kind != "f" and not exact:  # exact keys of a float curve: converted (kinds.float_array)
            from .kinds import float_array

            a = float_array(keys, "keys", function, None)
        if a.dtype.kind == "f":
            values, dtype, tol = _float_rows(a, scalar_first, function)
        else:
            rows = _exact_keys(keys, scalar_first, function)
            values = np.array([[float(c) for c in _components(q)] for q in rows], dtype=float).reshape(-1, 4)
            values, dtype, tol = _float_rows(values, True, function)
            exact_rows = rows if exact else None
        shortest_path = bool(shortest_path)
    signs = np.ones(values.shape[0])
    if shortest_path:
        dots = np.sum(values[:-1] * values[1:], axis=-1)
        signs = np.concatenate([[1.0], np.cumprod(np.where(dots < 0, -1.0, 1.0))])
        values = values * signs[:, None]
        if exact_rows is not None:
            exact_rows = [_flip(q) if s < 0 else q for q, s in zip(exact_rows, signs, strict=True)]
    t = parse_times(times, values.shape[0], function)
    return Keys(
        values=values,
        exact=tuple(exact_rows) if exact_rows is not None else None,
        times=t,
        signs=signs,
        shortest_path=bool(shortest_path),
        dtype=np.dtype(dtype),
        tolerance=tol,
        from_rotation=from_rotation,
    )


def _components(q: Any) -> tuple[Any, Any, Any, Any]:
    return (q.a, q.b, q.c, q.d)


def _as_array(keys: object, function: str) -> NDArray[Any]:
    """``np.asarray(keys)`` or a one-line TypeError for objects that are not keys."""
    what = (
        f"{function}: keys must be an (n, 4) array of unit quaternions, a sequence of sympy Quaternions "
        "or a scipy Rotation; got "
    )
    if isinstance(keys, (str, bytes, dict, set)) or keys is None or np.isscalar(keys):
        raise TypeError(what + f"{type(keys).__name__} {short_repr(keys)}")
    if isinstance(keys, Sequence) and any(is_rotation(k) for k in keys):
        raise TypeError(f"{function}: keys is a list of scipy Rotations; pass one stacked Rotation "
                        "(Rotation.concatenate(...)) or qs.from_scipy(rot)")
    try:
        a = np.asarray(keys)
    except (TypeError, ValueError):
        return np.empty(0, dtype=object)  # ragged: the exact path says what is wrong
    if a.dtype.kind == "c":
        raise TypeError(f"{function}: keys are complex; components are real numbers")
    if a.dtype.kind not in "biufO":
        raise TypeError(what + f"an array of dtype {a.dtype}")
    if a.dtype.kind == "O" and a.ndim >= 1 and not _is_sympy_like(keys):
        raise TypeError(what + f"{type(keys).__name__} {short_repr(keys)}")
    return a


def _is_sympy_like(keys: object) -> bool:
    """Whether ``keys`` (an object array's source) holds sympy objects or numbers."""
    import numbers

    def leaves(x: object) -> Any:
        if isinstance(x, (list, tuple)):
            for y in x:
                yield from leaves(y)
        elif isinstance(x, np.ndarray):
            yield from x.flat
        else:
            yield x

    for x in leaves(keys):
        mod = type(x).__module__
        if not (mod.startswith("sympy") or isinstance(x, numbers.Number)):
            return False
    return True


def _flip(q: Quaternion) -> Quaternion:
    from sympy.algebras.quaternion import Quaternion

    return Quaternion(*[-c for c in _components(q)])


def _exact_keys(keys: Any, scalar_first: bool, function: str) -> list[Quaternion]:
    """Exact keys as sympy Quaternions, scalar first, checked exactly unit and real."""
    import sympy
    from sympy.algebras.quaternion import Quaternion

    from .algebra import as_quaternion, components, require_unit

    try:
        rows = list(keys)
    except TypeError:
        raise TypeError(f"{function}: keys must be a sequence of quaternions (n, 4), got {short_repr(keys)}") from None
    if len(rows) < 2:
        raise ValueError(f"{function}: keys: need at least 2 keys, got {len(rows)}")
    for i, q in enumerate(rows):
        if not isinstance(q, Quaternion) and (not hasattr(q, "__len__") or len(q) != 4):
            raise ValueError(
                f"{function}: keys must have shape (n, 4) or be sympy Quaternions; keys[{i}] has shape {np.shape(q)}"
            )
    out = []
    for i, q in enumerate(rows):
        if not scalar_first:
            c = list(q)
            q = (c[3], c[0], c[1], c[2])
        q = as_quaternion(q)
        if any(sympy.sympify(c).is_extended_real is False for c in components(q)):
            raise TypeError(f"keys[{i}] = {q} has a non-real component; components are real numbers")
        if not all(sympy.sympify(c).is_number for c in components(q)):
            raise ValueError(f"keys[{i}] = {q} is symbolic; keys must be numeric")
        out.append(require_unit(q, f"keys[{i}]"))
    return out
