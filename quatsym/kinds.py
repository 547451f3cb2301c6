"""Exact, symbolic or float: the one classification of input between the two paths.

quatsym has two paths with the same names: the exact / symbolic one
(:mod:`quatsym.algebra`, :mod:`quatsym.exponential`,
:mod:`quatsym.interpolation` — sympy results) and the float one
(:mod:`quatsym.numeric` — numpy arrays).  Every public function that needs to
tell them apart asks :func:`kind_of`:

* **exact** — integers (Python, numpy, and numpy arrays of an integer or bool
  dtype, like integer lists), ``fractions.Fraction``, sympy numbers without a
  ``Float`` in them (``Rational``, ``sqrt(2)/2``, ``pi``);
* **float** — Python floats, numpy floating scalars, arrays of a float (or
  complex) dtype, sympy expressions containing a ``Float`` (and no free
  symbol);
* **symbolic** — sympy expressions that are not numbers: free symbols
  (``t``, ``q_w``) or undefined functions (``theta(t)``).

A container — a sympy ``Quaternion`` or ``Matrix``, a list or tuple, a numpy
array of dtype ``object`` — is classified by its elements: **symbolic** if
any element is symbolic (only the exact path can take it), otherwise
**float** if any element is a float, otherwise **exact**.

The rule built on it (stated in :mod:`quatsym.algebra`): the exact maps with
a float twin refuse float input with a ``TypeError`` naming the twin
(:func:`require_exact_or_symbolic`, :func:`require_single_parameter`); the
float twins convert exact input to floats and refuse symbolic input with a
``TypeError`` naming the exact function (:func:`float_array`); the
functions documented as dual-path (``circle_through``, the Bézier functions,
``CircularBlend`` …) pick their path with :func:`kind_of`.
"""

from __future__ import annotations

import enum
import numbers
from collections.abc import Iterator, Sequence
from typing import TYPE_CHECKING, Any, TypeAlias

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._lazy import loaded_sympy

if TYPE_CHECKING:
    import sympy
    from sympy.algebras.quaternion import Quaternion
else:  # sympy is imported on first symbolic use (no object can be a sympy object before)
    from ._lazy import Quaternion, sympy

__all__ = [
    "Kind",
    "kind_of",
    "is_exact",
    "is_float",
    "is_symbolic",
    "symbols_of",
    "describe",
    "require_exact_or_symbolic",
    "require_single_parameter",
    "float_array",
    "require_flag",
    "Scalar",
    "QuaternionLike",
    "VectorLike",
]

if TYPE_CHECKING:
    #: A real scalar of either path: a Python or numpy number, or a sympy expression.
    Scalar: TypeAlias = float | sympy.Expr
    #: A quaternion: a sympy ``Quaternion``, a 4-sequence ``(w, x, y, z)`` or an array (4,).
    QuaternionLike: TypeAlias = Quaternion | Sequence[Any] | np.ndarray | sympy.MatrixBase
    #: A vector of Im H = R³: a pure ``Quaternion``, a 3-sequence or an array (3,).
    VectorLike: TypeAlias = Quaternion | Sequence[Any] | np.ndarray | sympy.MatrixBase
else:  # annotations only (``from __future__ import annotations``); no sympy at run time
    Scalar = QuaternionLike = VectorLike = Any


class Kind(enum.Enum):
    """The three kinds of input (module docstring).

    >>> Kind.EXACT.value
    'exact'
    """

    EXACT = "exact"
    SYMBOLIC = "symbolic"
    FLOAT = "float"


def _leaves(x: object) -> Iterator[object]:
    """The scalars inside ``x`` (a non-object numpy array is one leaf, classified by dtype)."""
    sp = loaded_sympy()
    if sp is not None and isinstance(x, sp.Quaternion):
        yield from (x.a, x.b, x.c, x.d)
    elif sp is not None and isinstance(x, sp.MatrixBase):
        yield from x
    elif isinstance(x, np.ndarray):
        if x.dtype == object:
            for e in x.flat:
                yield from _leaves(e)
        else:
            yield x
    elif isinstance(x, Sequence) and not isinstance(x, (str, bytes)):
        for e in x:
            yield from _leaves(e)
    else:
        yield x


def _leaf_kind(x: object) -> Kind:
    if isinstance(x, np.ndarray):  # not of dtype object (see _leaves)
        if x.dtype.kind in "biu":
            return Kind.EXACT
        if x.dtype.kind in "fc":
            return Kind.FLOAT
        raise TypeError(f"cannot classify a numpy array of dtype {x.dtype}: coordinates must be numbers")
    sp = loaded_sympy()
    if sp is not None and isinstance(x, sp.Basic):
        if isinstance(x, sp.logic.boolalg.BooleanAtom):
            return Kind.EXACT
        if not getattr(x, "is_number", False):
            return Kind.SYMBOLIC
        return Kind.FLOAT if x.has(sp.Float) else Kind.EXACT
    if isinstance(x, (bool, np.bool_, numbers.Rational)):  # int, numpy integers, Fraction
        return Kind.EXACT
    if isinstance(x, numbers.Number):  # float, numpy floating, complex, Decimal
        return Kind.FLOAT
    raise TypeError(
        f"cannot classify {type(x).__name__} {x!r} as exact, symbolic or float input: "
        "coordinates must be numbers or sympy expressions"
    )


def kind_of(x: object) -> Kind:
    """The kind of ``x``: symbolic if any element is, else float if any is, else exact.

    Raises
    ------
    TypeError
        for an element that is not a number or sympy expression (a string, ``None``).

    Examples
    --------
    >>> kind_of((1, 0, 0, 0)), kind_of(np.array([1, 0, 0, 0])), kind_of(sympy.sqrt(2) / 2)
    (<Kind.EXACT: 'exact'>, <Kind.EXACT: 'exact'>, <Kind.EXACT: 'exact'>)
    >>> kind_of(np.array([1.0, 0, 0, 0])), kind_of(0.5), kind_of(Quaternion(sympy.Float(1), 0, 0, 0))
    (<Kind.FLOAT: 'float'>, <Kind.FLOAT: 'float'>, <Kind.FLOAT: 'float'>)
    >>> kind_of(Quaternion(*sympy.symbols('w x y z'))), kind_of([0.5, sympy.Symbol('t')])
    (<Kind.SYMBOLIC: 'symbolic'>, <Kind.SYMBOLIC: 'symbolic'>)
    >>> kind_of(np.array([sympy.Rational(1, 2), 1], dtype=object))
    <Kind.EXACT: 'exact'>
    """
    found_float = False
    for leaf in _leaves(x):
        k = _leaf_kind(leaf)
        if k is Kind.SYMBOLIC:
            return k
        found_float |= k is Kind.FLOAT
    return Kind.FLOAT if found_float else Kind.EXACT


def is_exact(x: object) -> bool:
    """``kind_of(x) is Kind.EXACT``: no float and no symbol anywhere in ``x``.

    >>> is_exact([(1, 0, 0, 0), (sympy.Rational(3, 5), 0, sympy.Rational(4, 5), 0)]), is_exact(np.eye(4))
    (True, False)
    """
    return kind_of(x) is Kind.EXACT


def is_float(x: object) -> bool:
    """``kind_of(x) is Kind.FLOAT``: numbers only, at least one of them a float.

    >>> is_float([1, 0.0]), is_float([1, 0])
    (True, False)
    """
    return kind_of(x) is Kind.FLOAT


def is_symbolic(x: object) -> bool:
    """``kind_of(x) is Kind.SYMBOLIC``: some element is not a number.

    >>> is_symbolic(sympy.Symbol('t') + 1), is_symbolic(sympy.pi)
    (True, False)
    """
    return kind_of(x) is Kind.SYMBOLIC


def symbols_of(x: object) -> list[sympy.Basic]:
    """The free symbols of ``x`` (and its undefined functions, when it has no free symbol), sorted.

    >>> symbols_of(Quaternion(*sympy.symbols('q_w q_x q_y q_z')))
    [q_w, q_x, q_y, q_z]
    """
    found: set[sympy.Basic] = set()
    for leaf in _leaves(x):
        if isinstance(leaf, sympy.Basic):
            found |= leaf.free_symbols or leaf.atoms(sympy.core.function.AppliedUndef)
    return sorted(found, key=sympy.default_sort_key)


def describe(x: object) -> str:
    """A few words naming what ``x`` is, for error messages: "a float array", "a Python float", …

    >>> describe(np.zeros(4)), describe(0.5), describe(sympy.Float(0.5)), describe([0.5, 0.5])
    ('a float array', 'a Python float', 'a sympy Float', 'a sequence with float entries')
    """
    if isinstance(x, np.ndarray):
        if x.dtype == object:
            return f"an object array with {kind_of(x).value} entries"
        kind = kind_of(x).value
        return f"{'an' if kind[0] in 'aeiou' else 'a'} {kind} array" if x.ndim else f"a numpy {x.dtype} scalar"
    if isinstance(x, np.generic):
        return f"a numpy {type(x).__name__}"
    if isinstance(x, float):
        return "a Python float"
    if loaded_sympy() is None:
        if isinstance(x, Sequence) and not isinstance(x, (str, bytes)):
            return f"a sequence with {kind_of(x).value} entries"
        return f"{type(x).__name__} {x!r}"
    if isinstance(x, sympy.Float):
        return "a sympy Float"
    if isinstance(x, Quaternion):
        return f"a Quaternion with {kind_of(x).value} components"
    if isinstance(x, sympy.MatrixBase):
        return f"a Matrix with {kind_of(x).value} entries"
    if isinstance(x, sympy.Basic):
        return f"the {kind_of(x).value} expression {x}"
    if isinstance(x, Sequence) and not isinstance(x, (str, bytes)):
        return f"a sequence with {kind_of(x).value} entries"
    return f"{type(x).__name__} {x!r}"


def require_exact_or_symbolic(function: str, twin: str, /, **inputs: object) -> None:
    """Raise ``TypeError`` naming the float twin if any input (``None`` skipped) is float.

    Parameters
    ----------
    function : str
        The public name of the exact function, e.g. ``"quatsym.slerp"``.
    twin : str
        The public name of its float twin, e.g. ``"quatsym.numeric.slerp"``.
    **inputs : object
        The checked arguments by name.

    Examples
    --------
    >>> require_exact_or_symbolic("quatsym.slerp", "quatsym.numeric.slerp", p=(1, 0, 0, 0), t=sympy.S.Half)
    >>> require_exact_or_symbolic("quatsym.slerp", "quatsym.numeric.slerp", p=np.array([1.0, 0, 0, 0]))
    Traceback (most recent call last):
    ...
    TypeError: quatsym.slerp takes exact or symbolic input; got a float array for p — use quatsym.numeric.slerp ...
    """
    for name, x in inputs.items():
        if x is not None and kind_of(x) is Kind.FLOAT:
            raise TypeError(
                f"{function} takes exact or symbolic input; got {describe(x)} for {name} — "
                f"use {twin} for floats, or sympy.Rational for exact numbers"
            )


def require_single_parameter(function: str, twin: str, name: str, t: object) -> object:
    """Return the single parameter ``t`` (a 0-d array unwrapped); ``TypeError`` for an array of them.

    The exact functions return one sympy object, so they take one value of a
    parameter; arrays of values are the float twin's business.

    Examples
    --------
    >>> require_single_parameter("quatsym.slerp", "quatsym.numeric.slerp", "t", np.array(1))
    1
    >>> require_single_parameter("quatsym.slerp", "quatsym.numeric.slerp", "t", np.linspace(0, 1, 3))
    Traceback (most recent call last):
    ...
    TypeError: quatsym.slerp takes one value of t (a number or sympy expression); got an array of 3 values — ...
    """
    if isinstance(t, np.ndarray) and t.ndim == 0:
        return t.item()
    sp = loaded_sympy()
    if isinstance(t, np.ndarray) or (sp is not None and isinstance(t, sp.MatrixBase)) or (
        isinstance(t, Sequence) and not isinstance(t, (str, bytes))
    ):
        size = np.size(t) if isinstance(t, np.ndarray) else len(t)
        raise TypeError(
            f"{function} takes one value of {name} (a number or sympy expression); got an array "
            f"of {size} values — use {twin} for arrays of parameters (floats)"
        )
    return t


def _plain(x: object) -> object:
    """``x`` with sympy Quaternions and Matrices replaced by nested lists (for ``np.asarray``)."""
    sp = loaded_sympy()
    if sp is not None and isinstance(x, sp.Quaternion):
        return [x.a, x.b, x.c, x.d]
    if sp is not None and isinstance(x, sp.MatrixBase):
        return list(x) if 1 in x.shape else x.tolist()
    if isinstance(x, np.ndarray) and x.dtype == object:
        return [_plain(e) for e in x] if x.ndim else _plain(x.item())
    if isinstance(x, (list, tuple)):
        return [_plain(e) for e in x]
    return x


def require_flag(value: object, name: str, function: str) -> bool:
    """``value`` if it is a bool (numpy's included); otherwise ``TypeError``.

    A keyword such as ``scalar_first`` read for its truth would take ``None``,
    ``0`` or ``"no"`` silently — and reorder or flip the keys.

    >>> require_flag(False, "scalar_first", "quatsym.CircularBlend")
    False
    >>> require_flag(None, "scalar_first", "quatsym.CircularBlend")
    Traceback (most recent call last):
    ...
    TypeError: quatsym.CircularBlend: scalar_first must be True or False, got None
    """
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{function}: {name} must be True or False, got {value!r}")
    return bool(value)


def float_array(x: ArrayLike | object, name: str, function: str, twin: str | None) -> NDArray[np.float64]:
    """``x`` as a float array: exact input converted, symbolic input refused with ``TypeError``.

    Sympy ``Quaternion`` s (and sequences of them) become rows ``(w, x, y, z)``;
    sympy numbers (``Rational``, ``sqrt(2)/2``) their floats.

    Parameters
    ----------
    x : array_like, sympy.Quaternion or sympy.Matrix
        The argument: an array, a sympy Quaternion or Matrix, or nested sequences of them.
    name : str
        The argument's name, for the message.
    function : str
        The float function's public name, e.g. ``"quatsym.numeric.slerp"``.
    twin : str or None
        The exact twin's public name, or ``None`` if there is none.

    Returns
    -------
    numpy.ndarray
        ``x`` as a float64 array.

    Examples
    --------
    >>> float_array([Quaternion(1, 0, 0, 0), (0, sympy.sqrt(2) / 2, 0, sympy.sqrt(2) / 2)], "q",
    ...             "quatsym.numeric.norm", "quatsym.norm")
    array([[1.        , 0.        , 0.        , 0.        ],
           [0.        , 0.70710678, 0.        , 0.70710678]])
    >>> float_array(Quaternion(*sympy.symbols('q_w q_x q_y q_z')), "q", "quatsym.numeric.slerp", "quatsym.slerp")
    Traceback (most recent call last):
    ...
    TypeError: quatsym.numeric.slerp needs numbers, but q has the symbols q_w, q_x, q_y, q_z: use quatsym.slerp ...
    """
    try:  # the common case: numbers in nested lists or an array
        a = np.asarray(x)
    except (TypeError, ValueError):  # ragged nesting, or sympy objects numpy cannot hold
        a = None
    if a is not None:
        if a.dtype.kind in "biuf":
            return a.astype(float)
        if a.dtype.kind == "c":
            raise TypeError(f"{function}: {name} is complex; components and parameters are real numbers")
        if a.dtype.kind != "O":  # strings, dates, bytes …
            raise TypeError(f"{function}: {name} has {a.dtype} entries; components and parameters are real numbers")
    kind = kind_of(x)  # TypeError for strings, None, ...
    if kind is Kind.SYMBOLIC:
        syms = symbols_of(x)
        shown = ", ".join(map(str, syms[:4])) + (", …" if len(syms) > 4 else "")
        use = f"use {twin} for symbolic input" if twin else "use the exact functions of quatsym for symbolic input"
        raise TypeError(f"{function} needs numbers, but {name} has the symbols {shown}: {use}")
    try:
        return np.asarray(_plain(x), dtype=float)
    except (TypeError, ValueError, OverflowError) as exc:
        raise TypeError(f"{function}: {name} is not an array of real numbers ({describe(x)}): {exc}") from exc
