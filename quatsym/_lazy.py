"""Lazy stand-ins for sympy and the exact modules, so that numeric use never imports sympy.

The float path (``quatsym.numeric``, the curves on float keys, their ω) runs
without sympy; the modules it shares with the exact path (``kinds``,
``circle``, ``interpolation``, ``blend``) refer to sympy through these
stand-ins, which import the real thing on first use:

* :data:`sympy` — attribute access (``sympy.Symbol``) imports sympy;
* :class:`Quaternion` — calling it builds a ``sympy.Quaternion``;
  ``isinstance(x, Quaternion)`` is False without importing sympy when sympy
  was never loaded (then no object can be a sympy Quaternion);
* :func:`lazy_function` — a function of another module, imported on first call.

Type checkers see the real imports (``if TYPE_CHECKING:`` in each module).
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable
from typing import Any

__all__ = ["LazyModule", "sympy", "Quaternion", "lazy_function", "loaded_sympy"]


class LazyModule:
    """A module imported on first attribute access.

    >>> LazyModule("math").pi
    3.141592653589793
    """

    def __init__(self, name: str) -> None:
        self._name = name

    def __getattr__(self, attr: str) -> Any:
        return getattr(importlib.import_module(self._name), attr)

    def __repr__(self) -> str:
        return f"<lazy module {self._name!r}>"


sympy = LazyModule("sympy")


def loaded_sympy() -> Any:
    """sympy if it has been imported, else None (then no object is a sympy object).

    >>> loaded_sympy() is None or hasattr(loaded_sympy(), "Basic")
    True
    """
    module = sys.modules.get("sympy")
    return module if module is not None and hasattr(module, "Basic") else None


class _QuaternionMeta(type):
    def __instancecheck__(cls, x: object) -> bool:
        module = sys.modules.get("sympy.algebras.quaternion")
        return module is not None and isinstance(x, module.Quaternion)

    def __call__(cls, *args: Any, **kwargs: Any) -> Any:
        from sympy.algebras.quaternion import Quaternion as Q

        return Q(*args, **kwargs)


class Quaternion(metaclass=_QuaternionMeta):
    """Stand-in for ``sympy.algebras.quaternion.Quaternion`` (constructor and isinstance).

    >>> isinstance(3, Quaternion)
    False
    """


def lazy_function(module: str, name: str) -> Callable[..., Any]:
    """``module.name``, imported on the first call.

    >>> lazy_function("math", "sqrt")(4.0)
    2.0
    """

    def call(*args: Any, **kwargs: Any) -> Any:
        return getattr(importlib.import_module(module), name)(*args, **kwargs)

    call.__name__ = name
    call.__qualname__ = name
    return call
