"""armillary: 3D transformations and orientations, right and fast.

A Rust core with a Unity-style Python API. Conventions (handedness, component order,
matrix layout, Euler naming, units) are stated once in ``docs/conventions.md``.

Each submodule lists its public names in its own ``__all__``; this package re-exports them
all, so ``from armillary import euler_to_quat`` and ``armillary.rotations.euler_to_quat``
are the same function.
"""

from armillary import (
    _snake_case,
    batch,
    interop,
    interpolation,
    primitives,
    profiles,
    rotations,
    scenes,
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
from armillary.interpolation import *  # noqa: F403  (names listed in interpolation.__all__)
from armillary.rotation import Rotation, RotationSpline, Slerp
from armillary.rotations import *  # noqa: F403  (names listed in rotations.__all__)
from armillary.scene import Behaviour, GameObject, Scene, Space, Transform

# Unity's spellings (Quaternion.Euler, v.sqrMagnitude) raise an AttributeError naming ours.
for _cls in (Vector3, Vector4, Quaternion, Matrix4x4):
    _snake_case.install(_cls)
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
    "forward_kinematics",
    "interop",
    "interpolation",
    "primitives",
    "profiles",
    "rotations",
    "scenes",
    *rotations.__all__,
    *interpolation.__all__,
]
__version__ = "0.1.0"
