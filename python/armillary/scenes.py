"""Deprecated: ``armillary.scenes.lecture`` is now :func:`armillary.scene.lecture`.

Still works and warns (``DeprecationWarning``).
"""

# ruff: noqa: F822  (the names of __all__ are served by __getattr__)
from __future__ import annotations

from armillary import _deprecated

__all__ = ["lecture"]

__getattr__ = _deprecated.module_getattr(
    __name__,
    {
        "lecture": (
            "armillary.scene.lecture",
            lambda: _deprecated.module("armillary.scene").lecture,
        )
    },
)
