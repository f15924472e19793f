"""Deprecated: the former name of :mod:`armillary.conversions`.

Every name still works and warns (``DeprecationWarning``). The functions that took angles
keep their old default, degrees (``armillary.rotations.euler_to_quat(a, seq)`` is
``armillary.conversions.euler_to_quat(a, seq, degrees=True)``); the new module's default
is radians (docs/conventions.md, "Names").
"""

from __future__ import annotations

from armillary import _deprecated

__all__, __getattr__ = _deprecated.moved_module(
    __name__, "armillary.conversions", old_degrees_default=True
)
