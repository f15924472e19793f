"""armillary: 3D transformations and orientations, right and fast.

A Rust core with a Unity-style Python API. Conventions (handedness, component order,
matrix layout, Euler naming, units, names) are stated once in ``docs/conventions.md``.

Each submodule lists its public names in its own ``__all__``; this package re-exports the
value types, the scene graph, ``Rotation``/``Slerp``/``RotationSpline`` and the
interpolation and conversion functions, so ``from armillary import quat_to_matrix`` and
``armillary.conversions.quat_to_matrix`` are the same function.

The conversions that take or return angles (:data:`armillary._deprecated.DEGREES_DEFAULT`:
``euler_to_quat``, ``quat_to_axis_angle`` …) are used from their module,
``armillary.conversions.euler_to_quat(angles, seq, degrees=True)``: their top-level names
(``armillary.euler_to_quat``) are the old, deprecated ones, which default to degrees. The old
module names (``armillary.rotations``, ``armillary.rotation``, ``armillary.scenes``,
``armillary.convert``) work too, deprecated (``armillary/_deprecated.py`` has the table).
"""

from armillary import (
    _core,
    _deprecated,
    _snake_case,
    batch,
    conversions,
    interop,
    interpolation,
    primitives,
    profiles,
    rigid_transform,
    scene,
    scipy_transform,
)
from armillary._core import (
    Decomposition,
    FrameChange,
    Matrix4x4,
    Quaternion,
    Vector3,
    Vector4,
    forward_kinematics,
)
from armillary.behaviours import Mover, Orbit, PathFollower, Spin
from armillary.conversions import (
    GimbalLock,
    gimbal_lock,
    is_orthonormal,
    is_rotation_matrix,
    matrix_to_quat,
    matrix_to_rotvec,
    mirror_direction,
    mirror_matrix,
    mirror_point,
    mirror_quat,
    orthonormalize,
    quat_to_matrix,
    quat_to_rotvec,
    rotvec_to_matrix,
    rotvec_to_quat,
    skew,
    symmetric,
)
from armillary.interpolation import *  # noqa: F403  (names listed in interpolation.__all__)
from armillary.rigid_transform import RigidTransform
from armillary.scene import Behaviour, GameObject, Scene, Space, Transform
from armillary.scipy_transform import Rotation, RotationSpline, Slerp

# Unity's spellings (Quaternion.Euler, v.sqrMagnitude) raise an AttributeError naming ours;
# then the classes are frozen: `Vector3.zero = 1` is a TypeError, as for built-in types.
for _cls in (Vector3, Vector4, Quaternion, Matrix4x4):
    _snake_case.install(_cls)
    _core._freeze_value_class(_cls)
del _cls

__all__ = [
    "Behaviour",
    "Decomposition",
    "FrameChange",
    "GameObject",
    "Matrix4x4",
    "Mover",
    "Orbit",
    "PathFollower",
    "Quaternion",
    "RigidTransform",
    "Rotation",
    "RotationSpline",
    "Scene",
    "Slerp",
    "Space",
    "Spin",
    "Transform",
    "Vector3",
    "Vector4",
    "batch",
    "conversions",
    "forward_kinematics",
    "interop",
    "interpolation",
    "primitives",
    "profiles",
    "rigid_transform",
    "scene",
    "scipy_transform",
    # the conversions without angles (the others: armillary.conversions, "Names")
    "GimbalLock",
    "gimbal_lock",
    "is_orthonormal",
    "is_rotation_matrix",
    "matrix_to_quat",
    "matrix_to_rotvec",
    "mirror_direction",
    "mirror_matrix",
    "mirror_point",
    "mirror_quat",
    "orthonormalize",
    "quat_to_matrix",
    "quat_to_rotvec",
    "rotvec_to_matrix",
    "rotvec_to_quat",
    "skew",
    "symmetric",
    *interpolation.__all__,
]
__version__ = "0.1.0"

_OLD_MODULES = {
    "rotations": "armillary.conversions",
    "rotation": "armillary.scipy_transform",
    "scenes": "armillary.scene",
    "convert": "armillary.cli_convert",
}


def _old_module(old: str):
    return _OLD_MODULES[old], lambda: _deprecated.module(f"armillary.{old}")


def _old_function(name: str):
    return (
        f"armillary.conversions.{name}(..., degrees=True)",
        lambda: _deprecated.degrees_default(name),
    )


__getattr__ = _deprecated.module_getattr(
    __name__,
    {
        **{m: _old_module(m) for m in _OLD_MODULES},
        **{f: _old_function(f) for f in _deprecated.DEGREES_DEFAULT},
    },
)
