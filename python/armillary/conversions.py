"""Typed scalar conversions: every orientation representation to every other, plus handedness.

``armillary.conversions`` (formerly ``armillary.rotations``; that name still works,
deprecated). Names are ``a_to_b``, angles are radians unless ``degrees=True``
(docs/conventions.md, "Names" and "Units"); the array forms of the same conversions are in
:mod:`armillary.batch` under the same names.

Euler angles in all 24 conventions, axis/angle, rotation vectors, rotation matrices and
quaternions; and mirroring one axis to change handedness. All functions are thin wrappers
over the Rust core (``armillary._core``); conventions (column vectors, ``(x, y, z, w)``
quaternions, active rotations, Euler sequence strings) are stated once in
``docs/conventions.md``.

Euler sequence strings follow scipy (docs/conventions.md, "Euler angles"): three letters
of ``xyz``; all UPPERCASE is intrinsic (rotating axes), all lowercase is extrinsic (fixed
axes); no mixing; adjacent letters differ. The 12 sequences XYZ XZY YXZ YZX ZXY ZYX XYX
XZX YXY YZY ZXZ ZYZ, each intrinsic or extrinsic. Angles are given in the order of the
letters. Unity's ``Quaternion.Euler(x, y, z)`` is
``euler_to_quat((z, x, y), "zxy", degrees=True)`` =
``euler_to_quat((y, x, z), "YXZ", degrees=True)``.

Matrices are returned as float64 ``numpy.ndarray`` of shape ``(3, 3)``, indexed
``[row, column]``; matrix inputs are any 3x3 nested sequence or array, read as rows.
Quaternion inputs are a :class:`~armillary.Quaternion` or any 4 numbers ``(x, y, z, w)``;
vector inputs a :class:`~armillary.Vector3` or any 3 numbers. NaN or infinity raises
``ValueError`` naming the argument; a wrong shape raises ``ValueError``; a wrong type
raises ``TypeError``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Union

import numpy as np
import numpy.typing as npt

from armillary import _core
from armillary._core import GimbalLock, Quaternion, Vector3, Vector4

QuatLike = Union[Quaternion, Sequence[float], npt.NDArray[np.floating[Any]]]
"""A Quaternion or 4 numbers (x, y, z, w)."""
Vec3Like = Union[Vector3, Sequence[float], npt.NDArray[np.floating[Any]]]
"""A Vector3 or 3 numbers."""
Mat3Like = Union[Sequence[Sequence[float]], npt.NDArray[np.floating[Any]]]
"""A 3x3 nested sequence or array, read as rows."""
Matrix3 = npt.NDArray[np.float64]
"""A float64 array of shape (3, 3)."""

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


# ------------------------------------------------------------------------ Euler angles


def euler_to_quat(angles: Vec3Like, seq: str, degrees: bool = False) -> Quaternion:
    """Quaternion of three Euler angles in the sequence ``seq``.

    Intrinsic sequences compose ``q1 * q2 * q3``, extrinsic ones ``q3 * q2 * q1``, where
    ``qi`` turns ``angles[i]`` about the axis of letter ``i`` (docs/conventions.md).

    Parameters
    ----------
    angles : Vector3 or sequence of 3 float
        The angles in the order of the letters of ``seq``.
    seq : str
        Euler sequence, e.g. ``"ZXY"`` (intrinsic) or ``"zxy"`` (extrinsic).
    degrees : bool, default False
        Whether ``angles`` are in degrees (else radians).

    Returns
    -------
    Quaternion
        Unit quaternion (x, y, z, w).

    Raises
    ------
    ValueError
        Unknown ``seq`` (the message lists what is accepted), non-finite ``angles``,
        or ``angles`` not of length 3.

    Examples
    --------
    >>> from armillary import Quaternion
    >>> euler_to_quat((45, 30, 60), "zxy", degrees=True) == Quaternion.euler(30, 60, 45)
    True
    """
    return _core.euler_to_quat(angles, seq, degrees)


def quat_to_euler(q: QuatLike, seq: str, degrees: bool = False) -> tuple[float, float, float]:
    """Euler angles of a rotation in the sequence ``seq``.

    Direct method of Bernardes & Viollet (2022), as scipy >= 1.11, with an ``atan2`` form
    of the middle angle that keeps full precision near 0 and near the poles. The input need
    not be unit (the result is scale-invariant).

    Parameters
    ----------
    q : Quaternion or sequence of 4 float
        The rotation, ``(x, y, z, w)``; ``q`` and ``-q`` give the same angles.
    seq : str
        Euler sequence (docs/conventions.md).
    degrees : bool, default False
        Return degrees (else radians).

    Returns
    -------
    tuple of 3 float
        The angles in the order of the letters. First and third in (-180, 180]; middle in
        [-90, 90] for Tait-Bryan sequences (three different letters) or [0, 180] for
        proper Euler sequences (first letter = third letter).

    Notes
    -----
    At gimbal lock (middle angle within 64 machine epsilons, about 1e-14 rad, of a singular
    value) only a combination of the first and third angles is determined; like scipy, the
    third angle is set to 0 and the first carries the rotation. No warning is emitted: ask
    :func:`gimbal_lock` for a diagnosis. (scipy snaps already within 1e-7 rad, which costs
    up to 1e-7 rad of rotation error; armillary keeps all three angles there.)

    Examples
    --------
    >>> a = quat_to_euler(euler_to_quat((0.1, 0.2, 0.3), "XYZ"), "XYZ")
    >>> [round(x, 12) for x in a]
    [0.1, 0.2, 0.3]
    """
    return _core.quat_to_euler(q, seq, degrees)


def euler_to_matrix(angles: Vec3Like, seq: str, degrees: bool = False) -> Matrix3:
    """Rotation matrix of three Euler angles: a product of elementary matrices.

    Intrinsic ``"XYZ"`` ``(a, b, c)`` is ``Rx(a) @ Ry(b) @ Rz(c)``; extrinsic ``"xyz"``
    ``(a, b, c)`` is ``Rz(c) @ Ry(b) @ Rx(a)``, with the textbook elementary matrices
    (``Rz = [[c, -s, 0], [s, c, 0], [0, 0, 1]]``).

    Parameters
    ----------
    angles : Vector3 or sequence of 3 float
        The angles in the order of the letters of ``seq``.
    seq : str
        Euler sequence (docs/conventions.md).
    degrees : bool, default False
        Whether ``angles`` are in degrees.

    Returns
    -------
    numpy.ndarray, shape (3, 3), float64
        The rotation matrix, acting on column vectors.

    Examples
    --------
    >>> np.round(euler_to_matrix((0, 90, 0), "xyz", degrees=True), 6) + 0.0
    array([[ 0.,  0.,  1.],
           [ 0.,  1.,  0.],
           [-1.,  0.,  0.]])
    """
    return _core.euler_to_matrix(angles, seq, degrees)


def matrix_to_euler(
    m: Mat3Like, seq: str, degrees: bool = False, tol: float = 1e-6
) -> tuple[float, float, float]:
    """Euler angles of a rotation matrix in the sequence ``seq``.

    The matrix is checked (orthonormal within ``tol``, determinant > 0), converted to a
    quaternion (Shoemake) and decomposed as in :func:`quat_to_euler` (same ranges and the
    same gimbal-lock rule).

    Parameters
    ----------
    m : array_like, shape (3, 3)
        Rotation matrix, rows first.
    seq : str
        Euler sequence (docs/conventions.md).
    degrees : bool, default False
        Return degrees.
    tol : float, default 1e-6
        Allowed ``max |m.T @ m - I|``.

    Returns
    -------
    tuple of 3 float
        The angles in the order of the letters.

    Raises
    ------
    ValueError
        ``m`` is not a rotation (the message says which test failed; see
        :func:`orthonormalize`), unknown ``seq``, or wrong shape.

    Examples
    --------
    >>> m = euler_to_matrix((10, 20, 30), "ZXY", degrees=True)
    >>> [round(a, 6) for a in matrix_to_euler(m, "ZXY", degrees=True)]
    [10.0, 20.0, 30.0]
    """
    return _core.matrix_to_euler(m, seq, degrees, tol)


def gimbal_lock(q: QuatLike, seq: str, tol_degrees: float = 0.1) -> GimbalLock:
    """Diagnose gimbal lock of a rotation in an Euler sequence.

    The singular values of the middle angle are +-90 degrees for Tait-Bryan sequences and
    0 and 180 degrees for proper Euler sequences. There, the first and third axes line up
    and only their sum or difference is determined.

    Parameters
    ----------
    q : Quaternion or sequence of 4 float
        The rotation.
    seq : str
        Euler sequence (docs/conventions.md).
    tol_degrees : float, default 0.1
        ``locked`` is true when the middle angle is within this many degrees of a singular
        value. Within 0.1 degrees the first and third angles amplify any change of the
        rotation more than 500-fold.

    Returns
    -------
    GimbalLock
        Immutable result with ``locked`` (bool), ``margin_degrees`` (distance of the middle
        angle from the nearest singular value), ``assumption`` (``None`` unless locked: what
        :func:`quat_to_euler` assumed, e.g. "third angle set to 0; only the sum/difference
        of first and third is determined") and ``sequence``. ``bool(result)`` is ``locked``.

    Examples
    --------
    >>> g = gimbal_lock(euler_to_quat((30, 90, 0), "XYZ", degrees=True), "XYZ")
    >>> g.locked, g.margin_degrees < 1e-9
    (True, True)
    """
    return _core.gimbal_lock(q, seq, tol_degrees)


# ------------------------------------------------------ axis/angle and rotation vectors


def symmetric(a: Vec3Like) -> Matrix3:
    """The symmetric (outer-product) matrix ``a aᵀ`` of the lecture.

    ``symmetric(a) @ x == a * (a · x)``: the projection onto ``a`` when ``a`` is unit.

    Parameters
    ----------
    a : Vector3 or sequence of 3 float
        The vector (not normalised).

    Returns
    -------
    numpy.ndarray, shape (3, 3), float64

    Examples
    --------
    >>> symmetric((1, 2, 3))
    array([[1., 2., 3.],
           [2., 4., 6.],
           [3., 6., 9.]])
    """
    return _core.symmetric(a)


def skew(a: Vec3Like) -> Matrix3:
    """The skew-symmetric cross-product matrix of ``a``.

    ``[[0, -az, ay], [az, 0, -ax], [-ay, ax, 0]]``, so that ``skew(a) @ x == a × x``.

    Parameters
    ----------
    a : Vector3 or sequence of 3 float
        The vector (not normalised).

    Returns
    -------
    numpy.ndarray, shape (3, 3), float64

    Examples
    --------
    >>> skew((1, 2, 3))
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    >>> skew((1, 0, 0)) @ np.array([0, 1, 0])
    array([0., 0., 1.])
    """
    return _core.skew(a)


def axis_angle_to_matrix(axis: Vec3Like, angle: float, degrees: bool = False) -> Matrix3:
    """Rodrigues' rotation matrix, built exactly as the lecture.

    ``R = I cos θ + symmetric(â) (1 - cos θ) + skew(â) sin θ`` with ``â = axis / |axis|``;
    ``1 - cos θ`` is evaluated as ``2 sin²(θ/2)`` (the same value, without cancellation).

    Parameters
    ----------
    axis : Vector3 or sequence of 3 float
        Rotation axis, any non-zero length (normalised here).
    angle : float
        Rotation angle (right-hand rule in numbers; see docs/conventions.md).
    degrees : bool, default False
        Whether ``angle`` is in degrees.

    Returns
    -------
    numpy.ndarray, shape (3, 3), float64

    Raises
    ------
    ValueError
        Zero or non-finite ``axis``, non-finite ``angle``.

    Examples
    --------
    >>> np.round(axis_angle_to_matrix((0, 0, 1), 90, degrees=True), 6) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    return _core.axis_angle_to_matrix(axis, angle, degrees)


def rotate_axis_angle(v: Vec3Like, axis: Vec3Like, angle: float, degrees: bool = False) -> Vector3:
    """Rotate ``v`` about ``axis`` by the lecture's vector form of Rodrigues' formula.

    ``cos θ v + (1 - cos θ)(â · v) â + sin θ (â × v)`` with ``â = axis / |axis|``.

    Parameters
    ----------
    v : Vector3 or sequence of 3 float
        The vector to rotate.
    axis : Vector3 or sequence of 3 float
        Rotation axis, non-zero (normalised here).
    angle : float
        Rotation angle.
    degrees : bool, default False
        Whether ``angle`` is in degrees.

    Returns
    -------
    Vector3

    Examples
    --------
    >>> v = rotate_axis_angle((1, 0, 0), (1, 1, 1), 120, degrees=True)
    >>> v.approx_equal((0, 1, 0), atol=1e-12)
    True
    """
    return _core.rotate_axis_angle(v, axis, angle, degrees)


def axis_angle_to_quat(axis: Vec3Like, angle: float, degrees: bool = False) -> Quaternion:
    """Unit quaternion ``(â sin(θ/2), cos(θ/2))`` of ``angle`` about ``axis``.

    Unlike Unity's ``Quaternion.angle_axis``, a zero axis is an error, not the identity.

    Parameters
    ----------
    axis : Vector3 or sequence of 3 float
        Rotation axis, non-zero (normalised here).
    angle : float
        Rotation angle; not wrapped (450 degrees gives ``-q`` of 90 degrees).
    degrees : bool, default False
        Whether ``angle`` is in degrees.

    Returns
    -------
    Quaternion

    Examples
    --------
    >>> from armillary import Quaternion
    >>> axis_angle_to_quat((0, 1, 0), 90, degrees=True) == Quaternion.euler(0, 90, 0)
    True
    """
    return _core.axis_angle_to_quat(axis, angle, degrees)


def quat_to_axis_angle(q: QuatLike, degrees: bool = False) -> tuple[Vector3, float]:
    """Unit axis and angle in [0, π] of a rotation.

    ``θ = 2 atan2(|v|, |w|)`` and the axis ``±v / |v|`` with the sign that makes θ <= π.
    The input need not be unit.

    This differs from Unity's ``Quaternion.to_angle_axis``, which returns ``2 acos(w)`` in
    [0, 360] with the axis ``v / |v|``: for a quaternion with ``w < 0`` Unity reports e.g.
    (270°, +y) where this function reports the same rotation as (90°, -y).

    Parameters
    ----------
    q : Quaternion or sequence of 4 float
        The rotation; ``q`` and ``-q`` give the same result.
    degrees : bool, default False
        Return the angle in degrees.

    Returns
    -------
    axis : Vector3
        Unit axis; ``(1, 0, 0)`` for the identity.
    angle : float
        In [0, π] radians ([0, 180] with ``degrees``); 0 for the identity.

    Raises
    ------
    ValueError
        Zero or non-finite ``q``.

    Examples
    --------
    >>> from armillary import Quaternion
    >>> axis, angle = quat_to_axis_angle(Quaternion.euler(0, 90, 0), degrees=True)
    >>> axis, round(angle, 6)
    (Vector3(0.0, 1.0, 0.0), 90.0)
    """
    return _core.quat_to_axis_angle(q, degrees)


def matrix_to_axis_angle(
    m: Mat3Like, degrees: bool = False, tol: float = 1e-6
) -> tuple[Vector3, float]:
    """Unit axis and angle in [0, π] of a rotation matrix.

    Checked as in :func:`matrix_to_quat`, then :func:`quat_to_axis_angle`.

    Parameters
    ----------
    m : array_like, shape (3, 3)
        Rotation matrix, rows first.
    degrees : bool, default False
        Return the angle in degrees.
    tol : float, default 1e-6
        Allowed ``max |m.T @ m - I|``.

    Returns
    -------
    axis : Vector3
    angle : float

    Examples
    --------
    >>> axis, angle = matrix_to_axis_angle(axis_angle_to_matrix((0, 0, 1), 1.5))
    >>> axis, round(angle, 6)
    (Vector3(0.0, 0.0, 1.0), 1.5)
    """
    return _core.matrix_to_axis_angle(m, degrees, tol)


def rotvec_to_quat(rotvec: Vec3Like) -> Quaternion:
    """Unit quaternion of a rotation vector ``θ â`` (radians).

    ``(rotvec · sin(θ/2)/θ, cos(θ/2))``; a Taylor series for θ <= 1e-3 keeps tiny
    rotations exact to the last bit.

    Parameters
    ----------
    rotvec : Vector3 or sequence of 3 float
        Axis times angle in radians; zero is the identity.

    Returns
    -------
    Quaternion

    Examples
    --------
    >>> import math
    >>> from armillary import Quaternion
    >>> rotvec_to_quat((0, math.pi / 2, 0)) == Quaternion.euler(0, 90, 0)
    True
    """
    return _core.rotvec_to_quat(rotvec)


def quat_to_rotvec(q: QuatLike) -> Vector3:
    """The shortest rotation vector (radians, ``|rotvec| <= π``) of a rotation.

    ``v · 2 atan2(|v|, w) / |v|`` on the representative with ``w >= 0``; scale-invariant.

    Parameters
    ----------
    q : Quaternion or sequence of 4 float
        The rotation (non-zero).

    Returns
    -------
    Vector3

    Examples
    --------
    >>> from armillary import Quaternion
    >>> format(quat_to_rotvec(Quaternion.euler(0, 90, 0)), ".4f")
    'Vector3(0.0000, 1.5708, 0.0000)'
    """
    return _core.quat_to_rotvec(q)


def rotvec_to_matrix(rotvec: Vec3Like) -> Matrix3:
    """Rotation matrix of a rotation vector (radians), via :func:`rotvec_to_quat`.

    Parameters
    ----------
    rotvec : Vector3 or sequence of 3 float
        Axis times angle in radians.

    Returns
    -------
    numpy.ndarray, shape (3, 3), float64

    Examples
    --------
    >>> import math
    >>> np.round(rotvec_to_matrix((0, 0, math.pi / 2)), 6) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    return _core.rotvec_to_matrix(rotvec)


def matrix_to_rotvec(m: Mat3Like, tol: float = 1e-6) -> Vector3:
    """The shortest rotation vector (radians) of a rotation matrix.

    Parameters
    ----------
    m : array_like, shape (3, 3)
        Rotation matrix (checked as in :func:`matrix_to_quat`).
    tol : float, default 1e-6
        Allowed ``max |m.T @ m - I|``.

    Returns
    -------
    Vector3

    Examples
    --------
    >>> format(matrix_to_rotvec([[1, 0, 0], [0, 0, -1], [0, 1, 0]]), ".4f")
    'Vector3(1.5708, 0.0000, 0.0000)'
    """
    return _core.matrix_to_rotvec(m, tol)


# -------------------------------------------------------------------------- matrices


def quat_to_matrix(q: QuatLike) -> Matrix3:
    """Rotation matrix of a quaternion, normalised implicitly.

    The lecture's full form ``[[w²+x²-y²-z², 2(xy-wz), 2(xz+wy)], ...]`` divided by
    ``|q|²``, which is exact for any non-zero ``q`` and more accurate than normalising
    first (docs/accuracy.md).

    Parameters
    ----------
    q : Quaternion or sequence of 4 float
        The rotation (non-zero).

    Returns
    -------
    numpy.ndarray, shape (3, 3), float64

    Examples
    --------
    >>> from armillary import Quaternion
    >>> m = quat_to_matrix(Quaternion.euler(0, 90, 0))
    >>> np.round(m, 6) + 0.0
    array([[ 0.,  0.,  1.],
           [ 0.,  1.,  0.],
           [-1.,  0.,  0.]])
    >>> np.round(m @ [0, 0, 1], 6) + 0.0
    array([1., 0., 0.])
    """
    return _core.quat_to_matrix(q)


def matrix_to_quat(m: Mat3Like, tol: float = 1e-6) -> Quaternion:
    """Unit quaternion of a rotation matrix (Shoemake's method).

    Parameters
    ----------
    m : array_like, shape (3, 3)
        Rotation matrix, rows first.
    tol : float, default 1e-6
        Allowed ``max |m.T @ m - I|``.

    Returns
    -------
    Quaternion
        With its largest component positive.

    Raises
    ------
    ValueError
        ``m`` is not orthonormal within ``tol`` (use :func:`orthonormalize`) or has a
        negative determinant (a reflection); the message says which.

    Examples
    --------
    >>> from armillary import Quaternion
    >>> matrix_to_quat([[0, 0, 1], [0, 1, 0], [-1, 0, 0]]) == Quaternion.euler(0, 90, 0)
    True
    """
    return _core.matrix_to_quat(m, tol)


def is_rotation_matrix(m: Mat3Like, tol: float = 1e-9) -> bool:
    """Whether ``m`` is a proper rotation: ``max |m.T @ m - I| <= tol`` and ``det > 0``.

    Parameters
    ----------
    m : array_like, shape (3, 3)
    tol : float, default 1e-9

    Returns
    -------
    bool
        False also for non-finite matrices.

    Examples
    --------
    >>> is_rotation_matrix(np.eye(3)), is_rotation_matrix(np.diag([1, 1, -1]))
    (True, False)
    """
    return _core.is_rotation_matrix(m, tol)


def is_orthonormal(m: Mat3Like, tol: float = 1e-9) -> bool:
    """Whether ``m`` has orthonormal columns: ``max |m.T @ m - I| <= tol``.

    True for rotations (det +1) and for reflections (det -1); see
    :func:`is_rotation_matrix` for rotations only.

    Parameters
    ----------
    m : array_like, shape (3, 3)
    tol : float, default 1e-9

    Returns
    -------
    bool
        False also for non-finite matrices.

    Examples
    --------
    >>> is_orthonormal(np.diag([1, 1, -1])), is_orthonormal(np.diag([2, 1, 1]))
    (True, False)
    """
    return _core.is_orthonormal(m, tol)


def orthonormalize(m: Mat3Like) -> Matrix3:
    """The nearest rotation matrix (in the Frobenius norm) to ``m``.

    The orthogonal polar factor, by Newton's iteration ``X <- (X + X⁻ᵀ) / 2``.

    Parameters
    ----------
    m : array_like, shape (3, 3)
        A matrix with positive determinant.

    Returns
    -------
    numpy.ndarray, shape (3, 3), float64

    Raises
    ------
    ValueError
        ``m`` is singular or has a negative determinant (its nearest orthogonal matrix is
        a reflection).

    Examples
    --------
    >>> m = orthonormalize([[1, 0.01, 0], [0, 1, 0], [0, 0, 1]])
    >>> is_rotation_matrix(m)
    True
    """
    return _core.orthonormalize(m)


# ------------------------------------------------------------------------ handedness


def mirror_point(p: Vec3Like, axis: str = "z") -> Vector3:
    """A point in the frame with one axis flipped (``S p``).

    With the default ``axis="z"`` this takes Unity's left-handed coordinates to
    right-handed ones with the same x and y (and back).

    Parameters
    ----------
    p : Vector3 or sequence of 3 float
    axis : {"x", "y", "z"}, default "z"

    Returns
    -------
    Vector3

    Examples
    --------
    >>> mirror_point((1, 2, 3))
    Vector3(1.0, 2.0, -3.0)
    >>> mirror_point((1, 2, 3), axis="x")
    Vector3(-1.0, 2.0, 3.0)
    """
    return _core.mirror_point(p, axis)


def mirror_direction(d: Vec3Like, axis: str = "z") -> Vector3:
    """A direction in the frame with one axis flipped (``S d``, like a point).

    Parameters
    ----------
    d : Vector3 or sequence of 3 float
    axis : {"x", "y", "z"}, default "z"

    Returns
    -------
    Vector3

    Examples
    --------
    >>> mirror_direction((0, 0, 1))
    Vector3(0.0, 0.0, -1.0)
    """
    return _core.mirror_direction(d, axis)


def mirror_quat(q: QuatLike, axis: str = "z") -> Quaternion:
    """The same physical rotation expressed in the frame with one axis flipped.

    ``S R S = R(-S a, θ)``, so the vector part becomes ``-S v``: every vector component
    but the mirrored one changes sign. For ``axis="z"``: ``(-x, -y, z, w)``.

    Parameters
    ----------
    q : Quaternion or sequence of 4 float
    axis : {"x", "y", "z"}, default "z"

    Returns
    -------
    Quaternion

    Examples
    --------
    >>> from armillary import Quaternion
    >>> q = mirror_quat(Quaternion.euler(0, 90, 0))
    >>> q == Quaternion.euler(0, -90, 0)
    True
    """
    return _core.mirror_quat(q, axis)


def mirror_matrix(m: Any, axis: str = "z") -> Any:
    """A linear or affine map expressed in the frame with one axis flipped: ``S M S``.

    Parameters
    ----------
    m : array_like of shape (3, 3) or (4, 4), or Matrix4x4
        For 4x4 input ``S = diag(±1, ±1, ±1, 1)``.
    axis : {"x", "y", "z"}, default "z"

    Returns
    -------
    numpy.ndarray of the input's shape (float64), or Matrix4x4 for Matrix4x4 input.

    Examples
    --------
    >>> m = np.diag([1.0, 2.0, 3.0])
    >>> m[0, 2] = 5
    >>> mirror_matrix(m) + 0.0
    array([[ 1.,  0., -5.],
           [ 0.,  2.,  0.],
           [ 0.,  0.,  3.]])
    """
    matrix4x4 = getattr(_core, "Matrix4x4", None)
    if matrix4x4 is not None and isinstance(m, matrix4x4):
        rows = [list(m.get_row(i)) for i in range(4)]
        out = _core.mirror_matrix(rows, axis)
        return matrix4x4(*(Vector4(*(float(x) for x in out[:, c])) for c in range(4)))
    return _core.mirror_matrix(m, axis)


def mirror_euler(
    angles: Vec3Like, seq: str, axis: str = "z", degrees: bool = False
) -> tuple[float, float, float]:
    """Euler angles of the same physical rotation seen in the mirrored frame.

    Same sequence; the angles about the two non-mirrored axes change sign (because
    ``S Ri(θ) S = Ri(-θ)`` for ``i`` other than the mirrored axis).

    Parameters
    ----------
    angles : Vector3 or sequence of 3 float
        The angles in the order of the letters of ``seq``.
    seq : str
        Euler sequence (docs/conventions.md).
    axis : {"x", "y", "z"}, default "z"
    degrees : bool, default False
        The unit of ``angles`` and of the result (mirroring does not depend on it).

    Returns
    -------
    tuple of 3 float

    Examples
    --------
    >>> [round(a, 6) for a in mirror_euler((10, 20, 30), "ZXY", degrees=True)]
    [10.0, -20.0, -30.0]
    """
    return _core.mirror_euler(angles, seq, axis, degrees)
