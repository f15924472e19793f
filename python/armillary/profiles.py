"""Convention profiles of other engines, and conversions between any two.

Each :class:`Profile` names where an engine's axes point (right, up, forward), its length
unit and its Euler-angle convention. Converting between two profiles is a signed
permutation ``B`` (det −1 when the handedness changes) and a scale ``s`` (the unit ratio),
computed in the Rust core (:class:`armillary.FrameChange`): points ``p' = s B p``, rotations
``R' = B R Bᵀ``, quaternions ``(det(B) B v, w)``. The facts behind each profile and their
sources are in ``docs/conventions-engines.md``; armillary's own conventions in
``docs/conventions.md``.

================  ===========  =====  =====  =======  ======  ==============================
profile           handedness   right  up     forward  unit    Euler (own order)
================  ===========  =====  =====  =======  ======  ==============================
``unity``         left         +X     +Y     +Z       1 m     ``Quaternion.Euler(x, y, z)``
``gltf``          right        −X     +Y     +Z       1 m     (three.js ``Euler`` 'XYZ')
``gltf_z``        right        +X     +Y     −Z       1 m     (three.js ``Euler`` 'XYZ')
``opengl``        right        −X     +Y     +Z       1 m     (three.js ``Euler`` 'XYZ')
``threejs``       right        −X     +Y     +Z       1 m     ``Euler(x, y, z, 'XYZ')``
``blender``       right        −X     +Z     −Y       1 m     rotation mode 'XYZ'
``unreal``        left         +Y     +Z     +X       1 cm    ``FRotator(pitch, yaw, roll)``
``ros``           right        −Y     +Z     +X       1 m     RPY (roll, pitch, yaw)
================  ===========  =====  =====  =======  ======  ==============================

Right, up and forward are a *model's* own: the way its front faces and its right-hand side
(glTF 2.0 specification §3.4: "the front of a glTF asset faces +Z", "−X as right"; a
Blender model faces −Y, the front view looking at it along +Y). So ``unity`` ↔ ``gltf`` is
the x mirror, :data:`GLTF_MIRROR`, the conversion of Unity's own glTF packages (glTFast
4.x, UnityGLTF), used by :mod:`armillary.interop.gltf` and by the browser viewer.
``gltf_z`` is the z mirror of older glTFast versions and UniGLTF/UniVRM (the asset turned
180° about +Y). See ``docs/conventions-engines.md``.

Examples
--------
>>> from armillary import profiles
>>> profiles.convert_points([1.0, 2.0, 3.0], "unity", "unreal")
array([300., 100., 200.])
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from armillary import _deprecated, batch
from armillary._core import FrameChange

__all__ = [
    "GLTF_MIRROR",
    "PROFILES",
    "FrameChange",
    "Profile",
    "convert_euler",
    "convert_matrices",
    "convert_points",
    "convert_quats",
    "convert_scene",
    "euler_to_quat",
    "frame_change",
    "profile",
    "quat_to_euler",
]

_AXES = {"+x": (1, 0, 0), "-x": (-1, 0, 0), "+y": (0, 1, 0), "-y": (0, -1, 0)}
_AXES.update({"+z": (0, 0, 1), "-z": (0, 0, -1)})


@dataclass(frozen=True)
class Profile:
    """An engine's frame, unit and Euler convention.

    Attributes
    ----------
    name : str
        Key in :data:`PROFILES`.
    right, up, forward : str
        The engine's axis ("+x", "-y", …) along each semantic direction.
    metres_per_unit : float
        Length of one engine unit in metres (Unreal: 0.01).
    euler_names : tuple of 3 str
        Names of the engine's Euler angles in the order its API takes them.
    euler_seq : str
        The scipy-style sequence (docs/conventions.md) the angles are applied in.
    euler_order : tuple of 3 int
        ``seq_angle[i] = euler_signs[i] * api_angle[euler_order[i]]``.
    euler_signs : tuple of 3 float
        See ``euler_order`` (Unreal's pitch and roll are negated textbook angles).

    Examples
    --------
    >>> p = profile("blender")
    >>> p.right, p.up, p.forward, p.metres_per_unit
    ('-x', '+z', '-y', 1.0)
    """

    name: str
    right: str
    up: str
    forward: str
    metres_per_unit: float
    euler_names: tuple[str, str, str]
    euler_seq: str
    euler_order: tuple[int, int, int] = (0, 1, 2)
    euler_signs: tuple[float, float, float] = (1.0, 1.0, 1.0)

    @property
    def semantic_matrix(self) -> npt.NDArray[np.float64]:
        """``M`` with ``M p`` = the components of ``p`` along (right, up, forward), (3, 3)."""
        return np.array([_AXES[self.right], _AXES[self.up], _AXES[self.forward]], dtype=float)

    @property
    def handedness(self) -> str:
        """ "left" or "right" (``right × up = forward`` holds in a left-handed frame with
        the component formula of the cross product only when det is +1)."""
        return "left" if np.linalg.det(self.semantic_matrix) > 0 else "right"


#: The axis of Unity's frame mirrored to reach glTF's (and the browser viewer's) frame:
#: points (x, y, z) <-> (-x, y, z), quaternions (x, y, z, w) <-> (x, -y, -z, w), matrices
#: S M S with S = diag(-1, 1, 1). glTFast 4.x and UnityGLTF convert this way
#: (docs/conventions-engines.md). ``frame_change("unity", "gltf")`` is this mirror (tested).
GLTF_MIRROR = "x"

_XYZ3 = ("x", "y", "z")
PROFILES: dict[str, Profile] = {
    p.name: p
    for p in [
        # Unity: Quaternion.Euler(x, y, z) = intrinsic YXZ with (y, x, z) (conventions.md).
        Profile("unity", "+x", "+y", "+z", 1.0, _XYZ3, "YXZ", (1, 0, 2)),
        # glTF: the x mirror of Unity (GLTF_MIRROR); gltf_z: the z mirror (older glTFast,
        # UniGLTF/UniVRM), the same asset turned 180 degrees about +Y.
        Profile("gltf", "-x", "+y", "+z", 1.0, _XYZ3, "XYZ"),
        Profile("gltf_z", "+x", "+y", "-z", 1.0, _XYZ3, "XYZ"),
        Profile("opengl", "-x", "+y", "+z", 1.0, _XYZ3, "XYZ"),
        Profile("threejs", "-x", "+y", "+z", 1.0, _XYZ3, "XYZ"),
        # Blender: a model faces -Y (the front view looks along +Y), Z up.
        Profile("blender", "-x", "+z", "-y", 1.0, _XYZ3, "xyz"),
        # Unreal: R = Rz(yaw) Ry(-pitch) Rx(-roll) = intrinsic ZYX (yaw, -pitch, -roll).
        Profile(
            "unreal",
            "+y",
            "+z",
            "+x",
            0.01,
            ("pitch", "yaw", "roll"),
            "ZYX",
            (1, 0, 2),
            (1.0, -1.0, -1.0),
        ),
        Profile("ros", "-y", "+z", "+x", 1.0, ("roll", "pitch", "yaw"), "xyz"),
    ]
}


def profile(p: str | Profile) -> Profile:
    """The profile named ``p`` (case-insensitive; "three.js" = "threejs"), or ``p`` itself.

    Examples
    --------
    >>> profile("unreal").metres_per_unit, profile("unreal").up
    (0.01, '+z')
    """
    if isinstance(p, Profile):
        return p
    key = str(p).lower().replace(".", "")
    if key not in PROFILES:
        raise ValueError(f"unknown profile {p!r}; expected one of {sorted(PROFILES)}")
    return PROFILES[key]


def frame_change(src: str | Profile, dst: str | Profile) -> FrameChange:
    """The :class:`FrameChange` from ``src`` coordinates to ``dst`` coordinates.

    ``B = M_dstᵀ M_src`` (each ``M`` maps the engine's coordinates to (right, up,
    forward)), ``s = metres_per_unit(src) / metres_per_unit(dst)``.

    Examples
    --------
    >>> to_blender = frame_change("unity", "blender")
    >>> to_blender.points([1, 2, 3]), to_blender.determinant
    (array([-1., -3.,  2.]), -1.0)
    """
    a, b = profile(src), profile(dst)
    basis = b.semantic_matrix.T @ a.semantic_matrix
    return FrameChange(basis, a.metres_per_unit / b.metres_per_unit)


def convert_points(p: npt.ArrayLike, src: str | Profile, dst: str | Profile) -> Any:
    """Points (or displacements), shape (..., 3), from ``src`` to ``dst`` (scaled).

    Examples
    --------
    >>> convert_points([[1, 2, 3], [0, 0, 1]], "unity", "unreal")
    array([[300., 100., 200.],
           [100.,   0.,   0.]])
    """
    return frame_change(src, dst).points(p)


def convert_quats(q: npt.ArrayLike, src: str | Profile, dst: str | Profile) -> Any:
    """Quaternions (x, y, z, w), shape (..., 4), from ``src`` to ``dst``.

    Examples
    --------
    >>> import math
    >>> yaw90 = [0, math.sin(math.pi / 4), 0, math.cos(math.pi / 4)]
    >>> np.round(convert_quats(yaw90, "unity", "blender"), 4) + 0.0
    array([ 0.    ,  0.    , -0.7071,  0.7071])
    """
    return frame_change(src, dst).quats(q)


def convert_matrices(m: npt.ArrayLike, src: str | Profile, dst: str | Profile) -> Any:
    """3x3 linear maps (..., 3, 3) or affine 4x4 matrices (..., 4, 4), from ``src`` to
    ``dst`` (``B M Bᵀ``; 4x4 translations scaled).

    Examples
    --------
    >>> m = np.eye(4)
    >>> m[:3, 3] = (1, 2, 3)
    >>> convert_matrices(m, "unity", "blender")[:3, 3]
    array([-1., -3.,  2.])
    """
    a = np.asarray(m, dtype=float)
    f = frame_change(src, dst)
    if a.shape[-2:] == (3, 3):
        return f.matrices3(a)
    if a.shape[-2:] == (4, 4):
        return f.matrices4(a)
    raise ValueError(f"m must have shape (..., 3, 3) or (..., 4, 4), got {a.shape}")


def _degrees(degrees: bool | None, name: str) -> bool:
    """The unit flag of a profile Euler function; ``None`` (not given) is the old default.

    The functions follow the package rule (docs/conventions.md, "Names"): radians unless
    ``degrees=True``. They used to default to degrees, so a call that leaves ``degrees`` out
    still gets degrees, with a ``DeprecationWarning`` that asks for the unit explicitly.
    """
    if degrees is None:
        warnings.warn(
            f"profiles.{name} without degrees= reads degrees, as it used to; the default "
            "becomes radians (degrees=False) as everywhere else in armillary: pass "
            "degrees=True or degrees=False",
            DeprecationWarning,
            stacklevel=3,
        )
        return True
    return bool(degrees)


def _api_angles(a: npt.ArrayLike, name: str) -> npt.NDArray[np.float64]:
    arr = np.asarray(a, dtype=float)
    if arr.shape[-1:] != (3,):
        raise ValueError(f"{name} must have shape (..., 3), got {arr.shape}")
    if not np.isfinite(arr).all():
        raise ValueError(f"{name} must be finite")
    return arr


def euler_to_quat(angles: npt.ArrayLike, p: str | Profile, degrees: bool | None = None) -> Any:
    """Quaternions (..., 4) of Euler angles (..., 3) given in profile ``p``'s own API order
    (Unity (x, y, z), Unreal (pitch, yaw, roll), ROS (roll, pitch, yaw), …).

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        The engine's angles, in the order its API takes them (``Profile.euler_names``).
    p : str or Profile
        The profile (:data:`PROFILES`).
    degrees : bool
        Whether ``angles`` are in degrees. Pass it: left out, it reads degrees with a
        ``DeprecationWarning`` (the old default); the default becomes radians.

    Returns
    -------
    ndarray, shape (..., 4)
        Quaternions (x, y, z, w) in ``p``'s frame.

    Examples
    --------
    >>> from armillary import profiles
    >>> q = profiles.euler_to_quat([0.0, 90.0, 0.0], "unity", degrees=True)
    >>> print(q.round(6))
    [0.       0.707107 0.       0.707107]
    """
    pr = profile(p)
    deg = _degrees(degrees, "euler_to_quat")
    a = _api_angles(angles, "angles")
    seq_angles = a[..., list(pr.euler_order)] * np.asarray(pr.euler_signs)
    return batch.euler_to_quat(seq_angles, pr.euler_seq, deg)


def quat_to_euler(q: npt.ArrayLike, p: str | Profile, degrees: bool = False) -> Any:
    """Euler angles (..., 3) in profile ``p``'s API order of quaternions (..., 4); the
    inverse of :func:`euler_to_quat` (at gimbal lock the third angle of the sequence is 0).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions (x, y, z, w), any non-zero norm, in ``p``'s frame.
    p : str or Profile
        The profile (:data:`PROFILES`).
    degrees : bool, default False
        Whether to return degrees.

    Returns
    -------
    ndarray, shape (..., 3)
        The engine's angles in the order its API takes them.

    Examples
    --------
    >>> from armillary import profiles
    >>> print(profiles.quat_to_euler([0.0, 0.0, 0.0, 1.0], "ros"))
    [0. 0. 0.]
    """
    pr = profile(p)
    seq = batch.quat_to_euler(q, pr.euler_seq, bool(degrees)) * np.asarray(pr.euler_signs)
    out = np.empty_like(seq)
    out[..., list(pr.euler_order)] = seq
    return out


def convert_euler(
    angles: npt.ArrayLike, src: str | Profile, dst: str | Profile, degrees: bool | None = None
) -> Any:
    """Euler angles in ``src``'s API order, of a rotation expressed in ``src``'s frame, to
    ``dst``'s API order of the same rotation in ``dst``'s frame; shape (..., 3).

    ``degrees`` is the unit of both ``angles`` and the result; as for :func:`euler_to_quat`,
    leaving it out reads degrees with a ``DeprecationWarning``.

    Examples
    --------
    >>> from armillary import profiles
    >>> pyr = profiles.convert_euler([20.0, 30.0, 0.0], "unity", "unreal", degrees=True)
    >>> print(pyr.round(6))  # Unity's +x tilts the nose down: Unreal's negative pitch
    [-20.  30.   0.]
    """
    deg = _degrees(degrees, "convert_euler")
    a = _api_angles(angles, "angles")
    q = frame_change(src, dst).quats(euler_to_quat(a, src, deg))
    return quat_to_euler(q, dst, deg)


def _quat_to_euler_in(q: Sequence[float], p: str | Profile, degrees: bool = True) -> Any:
    """The old ``quat_to_euler_in``: :func:`quat_to_euler` with degrees by default."""
    return quat_to_euler(q, p, degrees)


__getattr__ = _deprecated.module_getattr(
    __name__,
    {
        "quat_to_euler_in": (
            "armillary.profiles.quat_to_euler (radians unless degrees=True)",
            lambda: _quat_to_euler_in,
        )
    },
)


def convert_scene(scene: Any, src: str | Profile, dst: str | Profile) -> Any:
    """A copy of ``scene`` (an :class:`armillary.Scene`, whose numbers are in ``src``'s
    frame) with every local position, rotation and scale re-expressed in ``dst``'s frame.

    Scales are per-axis magnitudes: they are permuted by ``B`` (signs dropped). The
    hierarchy, names and primitive kinds are copied; behaviours are not (they are code).

    Examples
    --------
    >>> from armillary import Scene
    >>> s = Scene()
    >>> _ = s.create("Cube", local_position=(1, 2, 3))
    >>> blender = convert_scene(s, "unity", "blender")
    >>> blender.find("Cube").transform.local_position
    Vector3(-1.0, -3.0, 2.0)
    """
    from armillary.scene import Scene

    f = frame_change(src, dst)
    perm = np.abs(f.basis)
    out = Scene(scene.name)
    made: dict[int, Any] = {}

    def copy(go: Any, parent: Any) -> None:
        t = go.transform
        made[t.index] = out.create(
            go.name,
            parent=parent,
            primitive=go.primitive,
            local_position=f.points(np.asarray(t.local_position)),
            local_rotation=f.quats(np.asarray(t.local_rotation)),
            local_scale=perm @ np.asarray(t.local_scale),
        )
        for c in t.children:
            copy(c.game_object, made[t.index])

    for root in scene.root_game_objects():
        copy(root, None)
    return out
