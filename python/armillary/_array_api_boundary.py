"""Arrays of other libraries through the scipy drop-ins (``Rotation``, ``Slerp``,
``RotationSpline``, ``RigidTransform``): their public methods, at the boundary.

scipy ≥ 1.15 lets ``Rotation`` take arrays of any array-API library and returns arrays of
the same library. The drop-ins do the same without a second implementation: each public
method is wrapped once (:func:`install`) so that

- an argument that is an array of another library (``__dlpack__``: JAX, PyTorch, CuPy,
  ``array_api_strict``, …) is read as NumPy through DLPack (:func:`armillary.
  _batch_array_api.to_numpy`: CPU only, no gradients, a ``TypeError`` saying what to do
  otherwise), and its library is remembered;
- an object made from such arrays (a ``Rotation``, ``Slerp``, …) carries that library in
  its ``_xp`` attribute, and passes it on to the objects its methods return;
- the arrays and NumPy scalars a method returns to its caller are arrays of that library
  (:func:`armillary._batch_array_api.from_numpy`: its ``from_dlpack``, else its
  ``asarray``), of the dtype NumPy computed (float64).

Only the outermost call converts: inside a method, the methods it calls see and return
NumPy (a thread-local depth), so the NumPy implementation underneath is the one scipy's
suite checks with NumPy. A call with no other library's arrays and no such object costs
one attribute look-up per argument.
"""

from __future__ import annotations

import functools
import inspect
import threading
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np

from armillary import _core
from armillary._batch_array_api import (
    _namespace,
    aligned_empty,
    from_numpy,
    is_foreign,
    to_numpy,
    wants_aligned,
)

__all__ = [
    "LibraryAttribute",
    "install",
    "namespace_name",
    "outside",
    "restore_namespace",
    "result_copy",
    "to_library",
]

_local = threading.local()
_MISSING = object()


# Argument types that are never another library's array nor carry one: skipped at once.
_PLAIN = frozenset({np.ndarray, float, int, bool, str, type(None), np.float64, slice})


def _xp_of(value: Any) -> Any:
    """The library of ``value``: an object's ``_xp``, an array's namespace, or None."""
    xp = getattr(value, "_xp", _MISSING)  # the drop-ins' objects first: self is one
    if xp is not _MISSING:
        return xp
    return _namespace(value) if is_foreign(value) else None


def _library(args: Iterable[Any]) -> Any:
    """The one library among ``args`` (and the items of lists and tuples among them)."""
    found: dict[str, Any] | None = None
    for a in args:
        if type(a) in _PLAIN:
            continue
        for item in a if isinstance(a, (list, tuple)) else (a,):
            if type(item) in _PLAIN:
                continue
            xp = _xp_of(item)
            if xp is not None:
                found = found or {}
                found[xp.__name__] = xp
    if not found:
        return None
    if len(found) > 1:
        raise TypeError(
            "arrays of different libraries in one call: "
            + ", ".join(sorted(found))
            + " (convert them to one library, or to NumPy)"
        )
    return next(iter(found.values()))


def _to_numpy(value: Any, name: str) -> Any:
    if is_foreign(value):
        return to_numpy(value, name)
    if isinstance(value, list) and any(is_foreign(v) for v in value):
        return [to_numpy(v, name) if is_foreign(v) else v for v in value]
    return value


def to_library(value: Any, xp: Any) -> Any:
    """``value`` (a method's result) with its NumPy arrays as ``xp``'s arrays."""
    if isinstance(value, np.ndarray):
        return from_numpy(value, xp)
    if isinstance(value, np.generic):
        return xp.asarray(value.item())
    if isinstance(value, tuple):
        return tuple(to_library(v, xp) for v in value)
    if hasattr(type(value), "_xp"):
        value._xp = xp
    return value


def result_copy(a: np.ndarray) -> np.ndarray:
    """A copy of ``a`` for a method to return: in 64-byte aligned memory during a call for
    JAX (which then takes it without a second copy), else NumPy's ``a.copy()``."""
    if _core._aligned_results():
        out = aligned_empty(a.shape, a.dtype)
        np.copyto(out, a)
        return out
    return a.copy()


def _wrap(f: Callable[..., Any], sets_self: bool) -> Callable[..., Any]:
    names = list(inspect.signature(f).parameters)  # for the messages: "quat is on a …"

    @functools.wraps(f)
    def method(*args: Any, **kwargs: Any) -> Any:
        # the common case first, in as few steps as possible: NumPy arrays, numbers and
        # the drop-ins' own NumPy-backed objects
        for a in (*args, *kwargs.values()) if kwargs else args:
            if type(a) not in _PLAIN and getattr(a, "_xp", _MISSING) is not None:
                break
        else:
            return f(*args, **kwargs)
        xp = _library((*args, *kwargs.values()))
        if xp is None:
            return f(*args, **kwargs)
        depth = getattr(_local, "depth", 0)
        args = tuple(
            _to_numpy(a, names[i] if i < len(names) else f"argument {i}")
            for i, a in enumerate(args)
        )
        kwargs = {k: _to_numpy(v, k) for k, v in kwargs.items()}
        _local.depth = depth + 1
        # for JAX, the compiled kernels' results are made aligned, which JAX takes as
        # they are (from_numpy): no copy on the way out
        aligned = not depth and wants_aligned(xp)
        was = _core._aligned_results(True) if aligned else False
        try:
            result = f(*args, **kwargs)
        finally:
            _local.depth = depth
            if aligned:
                _core._aligned_results(was)
        if sets_self and args:  # __init__: the object made
            args[0]._xp = xp
        return result if depth else to_library(result, xp)

    return method


def install(cls: type, names: Iterable[str]) -> None:
    """Wrap the methods ``names`` of ``cls`` (static, class or plain; ``__init__`` too)."""
    for name in names:
        raw = cls.__dict__[name]
        if isinstance(raw, staticmethod):
            setattr(cls, name, staticmethod(_wrap(raw.__func__, False)))
        elif isinstance(raw, classmethod):
            setattr(cls, name, classmethod(_wrap(raw.__func__, False)))
        elif isinstance(raw, property):
            assert raw.fget is not None
            setattr(cls, name, property(_wrap(raw.fget, False), raw.fset, raw.fdel, raw.__doc__))
        else:
            setattr(cls, name, _wrap(raw, name == "__init__"))


class LibraryAttribute:
    """A public attribute (``Slerp.times``, …) held as NumPy and read, from outside the
    object's methods, as an array of the object's library (its ``_xp``)."""

    def __set_name__(self, owner: type, name: str) -> None:
        self.private = "_" + name

    def __get__(self, obj: Any, owner: type | None = None) -> Any:
        if obj is None:
            return self
        value = getattr(obj, self.private)
        xp = getattr(obj, "_xp", None)
        return value if xp is None or not outside() else to_library(value, xp)

    def __set__(self, obj: Any, value: Any) -> None:
        setattr(obj, self.private, value)


def outside() -> bool:
    """Whether the code running is not inside a wrapped method (its results go out)."""
    return not getattr(_local, "depth", 0)


def namespace_name(obj: Any) -> str | None:
    """The name of ``obj``'s library (for pickling: modules do not pickle), or None."""
    xp = getattr(obj, "_xp", None)
    return None if xp is None else str(xp.__name__)


def restore_namespace(name: str | None) -> Any:
    """The library named by :func:`namespace_name` (None for NumPy)."""
    if name is None:
        return None
    import importlib

    return importlib.import_module(name)
