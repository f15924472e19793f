"""Deprecated: the former name of :mod:`armillary.conversions`.

Every name still works and warns (``DeprecationWarning``). The functions that took angles
keep their old default, degrees (``armillary.rotations.euler_to_quat(a, seq)`` is
``armillary.conversions.euler_to_quat(a, seq, degrees=True)``); the new module's default
is radians (docs/conventions.md, "Names").
"""

# ruff: noqa: F822  (the names of __all__ are served by __getattr__)
from __future__ import annotations

from armillary import _deprecated

__all__ = [
    "GimbalLock",
    "axis_angle_to_matrix",
    "axis_angle_to_quat",
    "euler_to_matrix",
    "euler_to_quat",
    "gimbal_lock",
    "is_orthonormal",
    "is_rotation_matrix",
    "matrix_to_axis_angle",
    "matrix_to_euler",
    "matrix_to_quat",
    "matrix_to_rotvec",
    "mirror_direction",
    "mirror_euler",
    "mirror_matrix",
    "mirror_point",
    "mirror_quat",
    "orthonormalize",
    "quat_to_axis_angle",
    "quat_to_euler",
    "quat_to_matrix",
    "quat_to_rotvec",
    "rotate_axis_angle",
    "rotvec_to_matrix",
    "rotvec_to_quat",
    "skew",
    "symmetric",
]


def _entry(name: str):
    if name in _deprecated.DEGREES_DEFAULT:
        return (
            f"armillary.conversions.{name}(..., degrees=True)",
            lambda: _deprecated.degrees_default(name),
        )
    return f"armillary.conversions.{name}", lambda: getattr(
        _deprecated.module("armillary.conversions"), name
    )


__getattr__ = _deprecated.module_getattr(__name__, {n: _entry(n) for n in __all__})
