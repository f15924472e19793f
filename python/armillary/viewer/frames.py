"""The one conversion from Unity's frame to the viewer's frame.

Unity is left-handed with +Y up (docs/conventions.md); the viewer (viser, three.js) is
right-handed, and the demo sets its up direction to +Y. The viewer's frame is glTF's: Unity's
x axis is mirrored (:data:`armillary.profiles.GLTF_MIRROR`, the mirror glTF import and export
use), so the viewer shows a scene exactly as any glTF viewer shows its export, a model's
front (+Z) still +Z. Every Unity quantity is shown through the core's handedness functions
with ``axis=MIRROR``:

================  =====================================  ===============================
Unity quantity    viewer quantity                        core function
================  =====================================  ===============================
point / position  ``S p``                                :func:`armillary.mirror_point`
rotation ``q``    ``S R S`` as a quaternion              :func:`armillary.mirror_quat`
matrix ``M``      ``S M S``                              :func:`armillary.mirror_matrix`
scale             unchanged (``S diag(s) S = diag(s)``)  —
mesh vertices     ``S v``, triangle winding reversed     :func:`armillary.mirror_point`
================  =====================================  ===============================

with ``S = diag(-1, 1, 1)``. Since ``S`` is its own inverse the same functions take viewer
coordinates back to Unity's (:func:`point_to_unity`, used for the path lab's gizmos, and
:func:`wxyz_to_unity`).

Every other module of :mod:`armillary.viewer` calls this one and nothing else to place
things; ``handed="right"`` (the orientation lab's handedness switch) shows Unity's numbers
*unconverted* in the right-handed frame, the mirror image of what Unity shows.

viser takes quaternions scalar-first ``(w, x, y, z)``; armillary's order is
``(x, y, z, w)``. The reordering happens here too.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt

from armillary import _deprecated, conversions, profiles
from armillary._core import Matrix4x4, Quaternion
from armillary.primitives import Mesh

__all__ = [
    "MIRROR",
    "Pose",
    "matrix",
    "mesh",
    "point",
    "point_to_unity",
    "points",
    "pose",
    "wxyz",
    "wxyz_to_unity",
]

#: Which axis of Unity's frame is mirrored to reach the viewer's frame: glTF's mirror.
MIRROR = profiles.GLTF_MIRROR

# The mirror S as a matrix, built once from the core (columns are S e_i).
_S = np.column_stack([np.asarray(conversions.mirror_point(e, MIRROR)) for e in np.eye(3)])


class Pose(NamedTuple):
    """A node pose in viser's terms.

    Examples
    --------
    >>> from armillary import Matrix4x4
    >>> p = pose(Matrix4x4.translate((1, 2, 3)))
    >>> p.position, p.wxyz + 0.0, p.scale
    (array([-1.,  2.,  3.]), array([1., 0., 0., 0.]), (1.0, 1.0, 1.0))
    """

    position: npt.NDArray[np.float64]
    """shape (3,), viewer coordinates."""
    wxyz: npt.NDArray[np.float64]
    """shape (4,), scalar-first unit quaternion."""
    scale: tuple[float, float, float]
    """Per-axis scale (the same numbers as Unity's)."""


def _check(handed: str) -> None:
    if handed not in ("left", "right"):
        raise ValueError(f'handed must be "left" (Unity, converted) or "right", got {handed!r}')


def point(p: Any, handed: str = "left") -> npt.NDArray[np.float64]:
    """A Unity point or direction in viewer coordinates, shape (3,).

    Examples
    --------
    >>> point((1, 2, 3)), point((1, 2, 3), handed="right")
    (array([-1.,  2.,  3.]), array([1., 2., 3.]))
    """
    _check(handed)
    if handed == "right":
        return np.asarray(p, dtype=float).reshape(3).copy()
    return np.asarray(conversions.mirror_point(p, MIRROR), dtype=float)


def point_to_unity(p: Any) -> npt.NDArray[np.float64]:
    """A viewer point back in Unity coordinates, shape (3,) (the mirror is an involution).

    Examples
    --------
    >>> point_to_unity(point((1, 2, 3)))
    array([1., 2., 3.])
    """
    return np.asarray(conversions.mirror_point(np.asarray(p, dtype=float), MIRROR), dtype=float)


def points(ps: npt.ArrayLike, handed: str = "left") -> npt.NDArray[np.float64]:
    """Many Unity points in viewer coordinates: shape (..., 3) -> (..., 3).

    Examples
    --------
    >>> points([[1, 2, 3], [4, 5, 6]])
    array([[-1.,  2.,  3.],
           [-4.,  5.,  6.]])
    """
    _check(handed)
    a = np.asarray(ps, dtype=float)
    return a.copy() if handed == "right" else a @ _S.T


def wxyz(q: Any, handed: str = "left") -> npt.NDArray[np.float64]:
    """A Unity rotation as the viewer's scalar-first quaternion ``(w, x, y, z)``, shape (4,).

    Examples
    --------
    >>> from armillary import Quaternion
    >>> np.round(wxyz(Quaternion.euler(0, 90, 0)), 4) + 0.0
    array([ 0.7071,  0.    , -0.7071,  0.    ])
    """
    _check(handed)
    u = Quaternion(*np.asarray(q, dtype=float)) if handed == "right" else None
    x, y, z, w = (u if u is not None else conversions.mirror_quat(q, MIRROR)).normalized
    return np.array([w, x, y, z])


def wxyz_to_unity(wxyz_: Any) -> Quaternion:
    """A viewer quaternion ``(w, x, y, z)`` back as a Unity rotation ``(x, y, z, w)``.

    Examples
    --------
    >>> from armillary import Quaternion
    >>> q = Quaternion.euler(0, 90, 0)
    >>> wxyz_to_unity(wxyz(q)) == q
    True
    """
    w, x, y, z = (float(c) for c in wxyz_)
    return conversions.mirror_quat((x, y, z, w), MIRROR)


def matrix(m: Matrix4x4 | npt.ArrayLike) -> npt.NDArray[np.float64]:
    """A Unity 3x3 or 4x4 matrix as the viewer's matrix ``S M S`` (rows), float64 array.

    Examples
    --------
    >>> from armillary import Matrix4x4
    >>> matrix(Matrix4x4.translate((1, 2, 3))) + 0.0
    array([[ 1.,  0.,  0., -1.],
           [ 0.,  1.,  0.,  2.],
           [ 0.,  0.,  1.,  3.],
           [ 0.,  0.,  0.,  1.]])
    """
    if isinstance(m, Matrix4x4):
        return np.asarray(conversions.mirror_matrix(m, MIRROR), dtype=float)
    return np.asarray(conversions.mirror_matrix(np.asarray(m, dtype=float), MIRROR), dtype=float)


def pose(world: Matrix4x4, handed: str = "left") -> Pose:
    """The viewer pose of a Unity object from its (shear-free) world matrix.

    The matrix is converted first (``S M S``) and then decomposed by the core
    (:meth:`armillary.Matrix4x4.decompose`); a shear, which a viser node cannot hold, is
    dropped (the lecture's scene has none).

    Examples
    --------
    >>> from armillary import Matrix4x4, Quaternion
    >>> p = pose(Matrix4x4.trs((1, 2, 3), Quaternion.identity, (2, 2, 2)))
    >>> p.position, p.scale
    (array([-1.,  2.,  3.]), (2.0, 2.0, 2.0))
    """
    _check(handed)
    mv = Matrix4x4.from_rows(matrix(world)) if handed == "left" else world
    d = mv.decompose()
    x, y, z, w = d.rotation.normalized
    return Pose(
        np.asarray(d.translation, dtype=float),
        np.array([w, x, y, z]),
        tuple(float(c) for c in d.scale),  # type: ignore[arg-type]
    )


def mesh(m: Mesh, handed: str = "left") -> tuple[npt.NDArray[np.float32], npt.NDArray[np.uint32]]:
    """A Unity-space mesh as viewer ``(vertices (n, 3) float32, faces (m, 3) uint32)``.

    Mirroring reverses orientation, so the triangle winding is reversed as well: Unity's
    front faces (clockwise seen from outside, in its left-handed frame) become three.js
    front faces (counter-clockwise seen from outside, right-handed).

    Examples
    --------
    >>> from armillary.primitives import cube
    >>> vertices, triangles = mesh(cube())
    >>> vertices.shape, vertices.dtype, triangles.shape, triangles.dtype
    ((24, 3), dtype('float32'), (12, 3), dtype('uint32'))
    """
    _check(handed)
    v = points(m.vertices, handed).astype(np.float32)
    f = m.triangles.astype(np.uint32)
    if handed == "left":
        f = f[:, ::-1].copy()
    return v, f


# The old names (b_from_a), kept as deprecated aliases of the a_to_b names.
__getattr__ = _deprecated.module_getattr(
    __name__,
    {
        "point_from_viewer": ("armillary.viewer.frames.point_to_unity", lambda: point_to_unity),
        "quat_from_viewer": ("armillary.viewer.frames.wxyz_to_unity", lambda: wxyz_to_unity),
    },
)
