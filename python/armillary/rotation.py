"""Deprecated: the former name of :mod:`armillary.scipy_transform`.

``Rotation``, ``Slerp`` and ``RotationSpline`` still work from here and warn
(``DeprecationWarning``); ``armillary.Rotation`` and ``armillary.scipy_transform.Rotation``
are the same classes, without a warning.
"""

# ruff: noqa: F822  (the names of __all__ are served by __getattr__)
from __future__ import annotations

from armillary import _deprecated

__all__ = ["Rotation", "RotationSpline", "Slerp"]


def _entry(name: str):
    return f"armillary.scipy_transform.{name}", lambda: getattr(
        _deprecated.module("armillary.scipy_transform"), name
    )


__getattr__ = _deprecated.module_getattr(__name__, {n: _entry(n) for n in __all__})
