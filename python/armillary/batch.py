"""NumPy-native arrays of rotations and transforms: ``armillary.batch``.

Every function works on arrays whose **last axes** hold one object and whose leading axes
are a batch, with NumPy broadcasting across the batch axes:

======================  =================  ==========================================
object                  trailing shape     layout
======================  =================  ==========================================
quaternion              ``(..., 4)``       ``(x, y, z, w)``, scalar last
vector, point, angles   ``(..., 3)``
3x3 matrix              ``(..., 3, 3)``    ``m[..., row, column]``
4x4 matrix              ``(..., 4, 4)``    ``m[..., row, column]`` (as ``np.asarray(Matrix4x4)``)
exp coordinates         ``(..., 6)``       ``(ωx, ωy, ωz, vx, vy, vz)`` of a rigid motion
dual quaternion         ``(..., 8)``       ``(real x, y, z, w, dual x, y, z, w)``
parameter ``t``         ``(...)``          a number per batch element
======================  =================  ==========================================

Conventions (column vectors, Hamilton product with ``q * p`` applying ``p`` first, active
rotations, Euler sequence strings) are those of ``docs/conventions.md``. Each element is
computed in Rust by the same core function as the scalar API (``Quaternion``,
``Matrix4x4``, ``armillary.conversions``), without the GIL, on several threads for large
arrays.

Rules common to every function
------------------------------
- **dtype**: float32 and float64 are both computed in their own precision; the result is
  float32 when every array argument is float32 (in either byte order), else float64. Python
  ``int``/``float`` scalars do not take part in that choice (as NumPy 2's weak scalars).
  Integer arrays are converted to float64. Other dtypes (bool, complex, object, str) raise
  ``TypeError``; ragged nested sequences raise ``ValueError`` (as NumPy and scipy).
- **out=**: an optional preallocated, writeable array of exactly the result's shape
  (``ValueError`` otherwise, before any work) and dtype (``TypeError`` otherwise; no
  casting; either byte order). It may be non-contiguous and may be one of the inputs
  (in-place); it is returned. If the call raises (a zero quaternion, a singular matrix),
  ``out`` may have been partly written, as with NumPy's ufuncs, and so may an input that is
  also ``out``.
- **Layouts**: non-contiguous, non-native-byte-order and broadcast (stride-0) inputs are
  accepted.
- **Other arrays**: a dask array among the arguments makes the result a lazy dask array,
  computed block by block (on a cluster too); arrays of other libraries (JAX, PyTorch,
  ``array_api_strict`` … on the CPU) are read through DLPack and the result is returned
  in their library (docs/arrays.md).
- **Shapes**: a wrong trailing shape, or batch shapes that do not broadcast, raise
  ``ValueError`` naming the argument and its shape.
- **NaN / infinity**: propagate. An element whose input holds NaN or ±∞ gives NaN (or
  what IEEE arithmetic gives, for the purely algebraic functions); the other elements are
  unaffected. This matches scipy where scipy propagates NaN (``from_quat``, ``apply``).
- **Degenerate input** that has no answer (a zero quaternion where a rotation is needed,
  a matrix that is not a rotation in :func:`matrix_to_quat`, a singular matrix in
  :func:`affine_inverse`) raises ``ValueError`` naming the argument and the flat index of
  the first such element.
- **Unit quaternions** are a precondition, not a check, where a function says "unit
  quaternions" (:func:`quat_rotate`, :func:`quat_slerp`, :func:`quat_squad`,
  :func:`quat_magnitude`, :func:`quat_to_mrp`, …): they are used as given, for speed, and
  a non-unit input gives the formula's value for it (a zero quaternion in
  :func:`quat_rotate` returns the vector unchanged, as Unity's ``q * v``). Normalise first
  with :func:`quat_normalize` (which raises on zero) when inputs may not be unit.
- Angles are radians unless ``degrees=True`` (``degrees`` defaults to False), as in scipy
  and in :mod:`armillary.conversions`; only Unity's functions (:func:`unity_euler_to_quat`,
  :func:`quat_to_unity_euler`) take degrees. Names are ``a_to_b``, the scalar conversions'
  (docs/conventions.md, "Names"); ``quat_from_euler`` and ``quat_from_mrp`` still work,
  deprecated.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, NamedTuple, Union

import numpy as np
import numpy.typing as npt

from armillary import _batch_array_api, _batch_dask, _core, _deprecated

ArrayLike = Union[npt.ArrayLike, float]
"""Anything NumPy turns into a numeric array."""
FloatArray = npt.NDArray[np.floating[Any]]
"""A float32 or float64 array."""

__all__ = [
    "affine_inverse",
    "angular_velocity",
    "axis_angle_to_quat",
    "components_to_matrix",
    "decompose_affine",
    "dual_quat_multiply",
    "dual_quat_to_matrix",
    "euler_to_quat",
    "exp_coords_to_matrix",
    "from_to_rotation",
    "gimbal_margin",
    "look_rotation",
    "matrix_multiply",
    "matrix_to_dual_quat",
    "matrix_to_exp_coords",
    "matrix_to_quat",
    "mrp_to_quat",
    "quat_conjugate",
    "quat_canonical",
    "quat_exp",
    "quat_geodesic_mean",
    "quat_inverse",
    "quat_log",
    "quat_magnitude",
    "quat_multiply",
    "quat_nlerp",
    "quat_normalize",
    "quat_rotate",
    "quat_slerp",
    "quat_squad",
    "quat_to_axis_angle",
    "quat_to_euler",
    "quat_to_matrix",
    "quat_to_mrp",
    "quat_to_rotvec",
    "quat_to_unity_euler",
    "quat_unflip",
    "rigid_inverse",
    "rotvec_to_quat",
    "transform_points",
    "transform_vectors",
    "trs_matrix",
    "unity_euler_to_quat",
]

_Q = (4,)
_V = (3,)
_M3 = (3, 3)
_M4 = (4, 4)
_T: tuple[int, ...] = ()


def _shape_text(trailing: tuple[int, ...]) -> str:
    return "(..., " + ", ".join(map(str, trailing)) + ")" if trailing else "(...)"


def _as_array(x: Any, name: str) -> tuple[np.ndarray, bool]:
    """``x`` as an array, and whether it was a weak Python scalar."""
    weak = isinstance(x, (int, float)) and not isinstance(x, (bool, np.generic))
    if isinstance(x, bool):
        raise TypeError(f"{name} must be numeric, got bool")
    try:
        a = np.asarray(x)
    except ValueError as e:  # ragged sequences: NumPy's (and scipy's) ValueError
        raise ValueError(f"{name} must be a numeric array: {e}") from None
    except TypeError as e:
        raise TypeError(f"{name} must be a numeric array: {e}") from None
    if a.dtype.kind not in "fiu":
        raise TypeError(f"{name} must be a numeric (integer or float) array, got dtype {a.dtype}")
    return a, weak


_F64 = np.dtype(np.float64)
_F32 = np.dtype(np.float32)


def _is_f32(dtype: np.dtype) -> bool:
    """Whether ``dtype`` is float32 in either byte order (``>f4`` is float32 too)."""
    return dtype.kind == "f" and dtype.itemsize == 4


def _result_dtype(arrays: Sequence[Any], weak: Sequence[bool]) -> np.dtype:
    """The result's dtype: float32 when every array argument (not a weak Python number) is
    float32, else float64."""
    strong = [a.dtype for a, w in zip(arrays, weak) if not w]
    return _F32 if strong and all(_is_f32(d) for d in strong) else _F64


def _options(seq: Any = "xyz", degrees: Any = False) -> None:
    """TypeError naming ``seq`` or ``degrees`` when it is not a str / a bool."""
    if not isinstance(seq, str):
        raise TypeError(f"seq must be a str such as 'xyz' or 'ZXY', got {type(seq).__name__}")
    if not isinstance(degrees, (bool, np.bool_)):
        raise TypeError(f"degrees must be a bool, got {type(degrees).__name__}")


def _contiguous(a: np.ndarray, dtype: np.dtype) -> np.ndarray:
    """``a`` as a C-contiguous native array of ``dtype``, keeping its shape (also 0-d, which
    ``np.ascontiguousarray`` would make 1-d)."""
    c = np.asarray(a, dtype=dtype)
    return c if c.flags.c_contiguous and c.flags.aligned else c.copy(order="C")


_PLAIN = frozenset({np.ndarray, list, tuple, float, int})
"""Argument types that are neither dask arrays nor other libraries' arrays."""


def _general(
    spec: tuple[str, tuple[tuple[str, tuple[int, ...]], ...], tuple[int, ...]],
    objects: tuple[Any, ...],
    options: tuple[Any, ...],
    out: np.ndarray | None,
) -> Any:
    """The general path of every function, called by the compiled kernel itself when its
    arguments need any conversion (crates/armillary-py/src/batch.rs): ``spec`` is the
    kernel's ``(name, ((input name, trailing shape), …), result's trailing shape)`` and
    ``objects`` its array arguments as given. It converts, checks and broadcasts them, then
    calls ``_core.<name>(*inputs, *options, target, prepared=True)`` with arrays the
    kernel takes directly, and returns ``out`` (or a new array).

    A dask array among the arguments makes the result lazy (``_batch_dask``); an array of
    another library (JAX, PyTorch, ``array_api_strict`` …) is read through DLPack and the
    result returned in that library (``_batch_array_api``).
    """
    kernel, specs, out_trailing = spec
    for x in objects:
        if type(x) not in _PLAIN:
            return _foreign(kernel, specs, objects, options, out_trailing, out)
    return _numpy(kernel, zip(objects, specs), options, out_trailing, out)


def _foreign(
    kernel: str,
    specs: tuple[tuple[str, tuple[int, ...]], ...],
    objects: tuple[Any, ...],
    options: tuple[Any, ...],
    out_trailing: tuple[int, ...],
    out: np.ndarray | None,
) -> Any:
    """The general path when an argument is not a NumPy array, list, tuple or number:
    dask arrays, other libraries' arrays, or anything else NumPy converts (``Vector3``)."""
    args = [(x, name, trailing) for x, (name, trailing) in zip(objects, specs)]
    for x, _, _ in args:
        if _batch_dask.is_dask(x):
            return _batch_dask.call(
                kernel, args, options, out_trailing, out, _as_array, _result_dtype
            )
    for x, _, _ in args:
        if _batch_array_api.is_foreign(x):
            return _batch_array_api.call(kernel, args, options, out)
    return _numpy(kernel, zip(objects, specs), options, out_trailing, out)


def _numpy(
    kernel: str,
    args: Any,
    options: tuple[Any, ...],
    out_trailing: tuple[int, ...],
    out: np.ndarray | None,
) -> FloatArray:
    """The general path over NumPy: ``args`` yields ``(object, (name, trailing shape))``;
    without ``out`` the result is allocated as the compiled kernels allocate theirs
    (aligned while ``_core._aligned_results()``, for JAX)."""
    arrays = []
    strong_f32 = True
    any_strong = False
    for x, (name, trailing) in args:
        a, weak = _as_array(x, name)
        k = len(trailing)
        if a.ndim < k or a.shape[a.ndim - k :] != trailing:
            raise ValueError(f"{name} must have shape {_shape_text(trailing)}, got {a.shape}")
        if not weak:  # the rule of _result_dtype, inline (the general path of small calls)
            any_strong = True
            strong_f32 = strong_f32 and _is_f32(a.dtype)
        arrays.append((a, name, trailing, a.shape[: a.ndim - k]))
    dtype = _F32 if (any_strong and strong_f32) else _F64
    try:
        full = np.broadcast_shapes(*(b for _, _, _, b in arrays))
    except ValueError:
        shapes = ", ".join(f"{n} {a.shape}" for a, n, _, _ in arrays)
        raise ValueError(f"batch shapes do not broadcast: {shapes}") from None
    out_shape = full + out_trailing
    if out is not None:
        if not isinstance(out, np.ndarray):
            raise TypeError(f"out must be a numpy.ndarray, got {type(out).__name__}")
        if out.shape != out_shape:
            raise ValueError(f"out must have shape {out_shape}, got {out.shape}")
        if out.dtype.newbyteorder("=") != dtype:
            raise TypeError(f"out must have dtype {dtype} (the result's), got {out.dtype}")
        if not out.flags.writeable:
            raise ValueError("out must be writeable (it is a read-only array)")
    inputs = []
    for a, _, trailing, b in arrays:
        if b == full:
            c = _contiguous(a, dtype)
        elif math.prod(b) == 1:
            c = _contiguous(a.reshape(trailing), dtype)
        else:
            c = _contiguous(np.broadcast_to(a, full + trailing), dtype)
        inputs.append(c)
    direct = (
        type(out) is np.ndarray  # a subclass (memmap, masked) is filled from a temporary
        and out.flags.c_contiguous
        and out.flags.aligned
        and out.flags.writeable
        and out.dtype.isnative
    )
    if direct and out is not None:
        target = out
    else:
        empty = _batch_array_api.aligned_empty if _core._aligned_results() else np.empty
        target = empty(out_shape, dtype)
    inputs = [c.copy() if np.may_share_memory(c, target) else c for c in inputs]
    # prepared arrays take the direct path (the kernel raises RuntimeError if they do not:
    # another thread's call writing one of them as its out=)
    getattr(_core, kernel)(*inputs, *options, target, prepared=True)
    if out is not None and target is not out:
        out[...] = target
        return out
    return target


# ------------------------------------------------------------------ Euler angles


def euler_to_quat(
    angles: ArrayLike, seq: str, degrees: bool = False, *, out: np.ndarray | None = None
) -> FloatArray:
    """Quaternions of Euler angles in any of the 24 conventions.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Angles in the order of the letters of ``seq``.
    seq : str
        Sequence, scipy's rule: ``"XYZ"`` intrinsic, ``"xyz"`` extrinsic
        (docs/conventions.md, "Euler angles").
    degrees : bool, default False
        Angles in degrees instead of radians.
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions ``(x, y, z, w)``; NaN where an angle is not finite.

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.euler_to_quat([0.0, 90.0, 0.0], "xyz", degrees=True).round(6))
    [0.       0.707107 0.       0.707107]
    """
    _options(seq, degrees)

    return _core.batch_euler_to_quat(angles, seq, degrees, out)


def quat_to_euler(
    q: ArrayLike, seq: str, degrees: bool = False, *, out: np.ndarray | None = None
) -> FloatArray:
    """Euler angles of quaternions (any non-zero norm) in the sequence ``seq``.

    First and third angles in (−π, π], the middle in [−π/2, π/2] (Tait–Bryan) or [0, π]
    (proper Euler); at gimbal lock the third angle is 0, as in scipy.

    Parameters
    ----------
    q : array_like, shape (..., 4)
    seq : str
        Sequence string, as for :func:`euler_to_quat`.
    degrees : bool, default False
    out : ndarray, shape (..., 3), optional

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        For a bad ``seq`` or a zero quaternion.

    Examples
    --------
    >>> from armillary import batch
    >>> q = batch.euler_to_quat([10.0, 20.0, 30.0], "ZXY", degrees=True)
    >>> print(batch.quat_to_euler(q, "ZXY", degrees=True).round(6))
    [10. 20. 30.]
    """
    _options(seq, degrees)

    return _core.batch_quat_to_euler(q, seq, degrees, out)


def unity_euler_to_quat(angles: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Unity's ``Quaternion.Euler(x, y, z)`` for arrays of angles (degrees, by axis name).

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        ``(x, y, z)`` in degrees; applied z, then x, then y, about the world axes.
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.unity_euler_to_quat([0.0, 90.0, 0.0]).round(6))  # Quaternion.Euler(0, 90, 0)
    [0.       0.707107 0.       0.707107]
    """
    return _core.batch_unity_euler_to_quat(angles, out)


def quat_to_unity_euler(q: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Unity's ``q.eulerAngles`` for arrays: degrees, each in [−0.0057°, 359.9943°].

    Parameters
    ----------
    q : array_like, shape (..., 4)
    out : ndarray, shape (..., 3), optional

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    >>> from armillary import batch
    >>> q = batch.unity_euler_to_quat([30.0, 60.0, 45.0])
    >>> print(batch.quat_to_unity_euler(q).round(6))
    [30. 60. 45.]
    """
    return _core.batch_quat_to_unity_euler(q, out)


# ------------------------------------------------------------------ matrices


def quat_to_matrix(q: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Rotation matrices of quaternions, normalised first (the input need not be unit).

    Parameters
    ----------
    q : array_like, shape (..., 4)
    out : ndarray, shape (..., 3, 3), optional

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        For a zero quaternion.

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.quat_to_matrix([0.0, 0.0, np.sqrt(0.5), np.sqrt(0.5)]).round(6) + 0.0)
    [[ 0. -1.  0.]
     [ 1.  0.  0.]
     [ 0.  0.  1.]]
    """
    return _core.batch_quat_to_matrix(q, out)


def matrix_to_quat(
    m: ArrayLike, tol: float | None = 1e-6, *, out: np.ndarray | None = None
) -> FloatArray:
    """Unit quaternions of rotation matrices (Shoemake's method, the pivot component > 0).

    Parameters
    ----------
    m : array_like, shape (..., 3, 3)
    tol : float or None, default 1e-6
        Each matrix must be a rotation within ``max |MᵀM − I| ≤ tol`` with determinant > 0,
        else ``ValueError``. ``None`` skips the check (as scipy's ``from_matrix``).
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> m = batch.quat_to_matrix([0.0, 0.0, np.sqrt(0.5), np.sqrt(0.5)])
    >>> print(batch.matrix_to_quat(m).round(6))
    [0.       0.       0.707107 0.707107]
    """
    if tol is not None and not isinstance(tol, (int, float, np.floating, np.integer)):
        raise TypeError(f"tol must be a number or None, got {type(tol).__name__}")
    if tol is not None and not (math.isfinite(tol) and tol >= 0):
        raise ValueError(f"tol must be a finite number >= 0 or None, got {tol}")

    return _core.batch_matrix_to_quat(m, tol, out)


# ------------------------------------------------------------------ quaternion algebra


def quat_multiply(a: ArrayLike, b: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Hamilton products ``a * b`` (``b`` applies first).

    Parameters
    ----------
    a, b : array_like, shape (..., 4)
        Broadcast against each other.
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> z90 = [0.0, 0.0, np.sqrt(0.5), np.sqrt(0.5)]
    >>> print(batch.quat_multiply(z90, z90).round(6) + 0.0)  # 180° about z
    [0. 0. 1. 0.]
    """
    return _core.batch_quat_multiply(a, b, out)


def quat_inverse(q: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Inverses ``q* / |q|²`` (the conjugate for unit quaternions); zero raises ValueError.

    Parameters
    ----------
    q : array_like, shape (..., 4)
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.quat_inverse([0.0, 0.0, 0.0, 2.0]) + 0.0)  # q* / |q|²
    [0.  0.  0.  0.5]
    """
    return _core.batch_quat_inverse(q, out)


def quat_conjugate(q: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Conjugates ``(−x, −y, −z, w)``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.quat_conjugate([0.1, 0.2, 0.3, 0.9]))
    [-0.1 -0.2 -0.3  0.9]
    """
    return _core.batch_quat_conjugate(q, out)


def quat_normalize(q: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """``q / |q|``; a zero quaternion raises ValueError.

    Parameters
    ----------
    q : array_like, shape (..., 4)
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.quat_normalize([[0.0, 0.0, 0.0, 2.0], [3.0, 0.0, 4.0, 0.0]]))
    [[0.  0.  0.  1. ]
     [0.6 0.  0.8 0. ]]
    """
    return _core.batch_quat_normalize(q, out)


def quat_rotate(q: ArrayLike, v: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Vectors rotated by unit quaternions, ``q v q*`` (Unity's ``q * v``; not normalised).

    Parameters
    ----------
    q : array_like, shape (..., 4)
    v : array_like, shape (..., 3)
    out : ndarray, shape (..., 3), optional

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    >>> from armillary import batch
    >>> q = batch.axis_angle_to_quat([0.0, 1.0, 0.0, np.pi / 2])  # 90° about y
    >>> print(batch.quat_rotate(q, [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]).round(6) + 0.0)
    [[ 1.  0.  0.]
     [ 0.  0. -1.]]
    """
    return _core.batch_quat_rotate(q, v, out)


def quat_exp(q: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Quaternion exponentials ``e^w (v̂ sin|v| + cos|v|)``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.quat_exp([0.0, 0.0, np.pi / 4, 0.0]).round(6))
    [0.       0.       0.707107 0.707107]
    """
    return _core.batch_quat_exp(q, out)


def quat_log(q: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Quaternion logarithms, principal branch: ``(v̂ atan2(|v|, w), ln|q|)``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)
        ``log(0)`` has real part −∞.

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.quat_log([0.0, 0.0, np.sqrt(0.5), np.sqrt(0.5)]).round(6))
    [0.       0.       0.785398 0.      ]
    """
    return _core.batch_quat_log(q, out)


def quat_canonical(q: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """The sign of each quaternion with ``w > 0`` (ties: the first non-zero of x, y, z > 0).

    ``q`` and ``−q`` are the same rotation; this picks scipy's canonical one
    (``as_quat(canonical=True)``). NaN rows are returned unchanged.

    Parameters
    ----------
    q : array_like, shape (..., 4)
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.quat_canonical([[0.0, 0.0, 0.6, -0.8], [0.0, 0.0, 0.6, 0.8]]) + 0.0)
    [[ 0.   0.  -0.6  0.8]
     [ 0.   0.   0.6  0.8]]
    """
    return _core.batch_quat_canonical(q, out)


def quat_magnitude(q: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Rotation angles in [0, π] (radians) of unit quaternions: ``2 atan2(|v|, |w|)``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
    out : ndarray, shape (...), optional

    Returns
    -------
    ndarray, shape (...)

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.quat_magnitude([[0.0, 0.0, 0.0, 2.0], [3.0, 0.0, 4.0, 0.0]]))  # angles
    [0.         3.14159265]
    """
    return _core.batch_quat_magnitude(q, out)


# ------------------------------------------------------------------ rotation vectors


def quat_to_rotvec(
    q: ArrayLike, degrees: bool = False, *, out: np.ndarray | None = None
) -> FloatArray:
    """Rotation vectors ``θ â`` (θ ≤ π) of non-zero quaternions (need not be unit).

    Parameters
    ----------
    q : array_like, shape (..., 4)
    degrees : bool, default False
    out : ndarray, shape (..., 3), optional

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.quat_to_rotvec([0.0, 0.0, np.sqrt(0.5), np.sqrt(0.5)]).round(6))
    [0.       0.       1.570796]
    """
    _options(degrees=degrees)

    return _core.batch_quat_to_rotvec(q, degrees, out)


def quat_to_axis_angle(
    q: ArrayLike, degrees: bool = False, *, out: np.ndarray | None = None
) -> FloatArray:
    """Unit axes and angles of non-zero quaternions, as rows ``(ax, ay, az, angle)``.

    The angle is in [0, π] (or [0, 180] with ``degrees``); the identity gives axis (1, 0, 0)
    and angle 0. The scalar form is :func:`armillary.conversions.quat_to_axis_angle`, which
    returns ``(Vector3, angle)`` (docs/conventions.md, "Names").

    Parameters
    ----------
    q : array_like, shape (..., 4)
    degrees : bool, default False
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.quat_to_axis_angle([0.0, 0.0, np.sqrt(0.5), np.sqrt(0.5)]).round(6))
    [0.       0.       1.       1.570796]
    """
    _options(degrees=degrees)

    return _core.batch_quat_to_axis_angle(q, degrees, out)


def axis_angle_to_quat(
    axis_angle: ArrayLike, degrees: bool = False, *, out: np.ndarray | None = None
) -> FloatArray:
    """Unit quaternions of rows ``(ax, ay, az, angle)`` (the axis is normalised).

    Parameters
    ----------
    axis_angle : array_like, shape (..., 4)
        Axis components, then the angle (radians, or degrees with ``degrees``).
    degrees : bool, default False
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Raises
    ------
    ValueError
        A zero axis (the message gives its flat index).

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.axis_angle_to_quat([0.0, 1.0, 0.0, np.pi / 2]).round(6))  # (axis, angle) rows
    [0.       0.707107 0.       0.707107]
    """
    _options(degrees=degrees)

    return _core.batch_axis_angle_to_quat(axis_angle, degrees, out)


def rotvec_to_quat(
    rotvec: ArrayLike, degrees: bool = False, *, out: np.ndarray | None = None
) -> FloatArray:
    """Unit quaternions of rotation vectors (full relative precision for tiny angles).

    Parameters
    ----------
    rotvec : array_like, shape (..., 3)
    degrees : bool, default False
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.rotvec_to_quat([0.0, 0.0, np.pi]).round(6))
    [0. 0. 1. 0.]
    """
    _options(degrees=degrees)

    return _core.batch_rotvec_to_quat(rotvec, degrees, out)


def mrp_to_quat(mrp: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Unit quaternions of modified Rodrigues parameters ``p = â tan(θ/4)``.

    ``q = (2 p, 1 − |p|²) / (1 + |p|²)``.

    Parameters
    ----------
    mrp : array_like, shape (..., 3)
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.mrp_to_quat([0.0, 0.0, 1.0]).round(6))  # tan(θ/4) = 1: a half turn
    [0. 0. 1. 0.]
    """
    return _core.batch_mrp_to_quat(mrp, out)


def quat_to_mrp(q: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Modified Rodrigues parameters ``â tan(θ/4)`` (θ ≤ π, so ``|p| ≤ 1``) of unit quaternions.

    Parameters
    ----------
    q : array_like, shape (..., 4)
    out : ndarray, shape (..., 3), optional

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.quat_to_mrp([0.0, 0.0, 1.0, 0.0]).round(6))
    [0. 0. 1.]
    """
    return _core.batch_quat_to_mrp(q, out)


# ------------------------------------------------------------------ interpolation


def quat_slerp(
    p: ArrayLike, q: ArrayLike, t: ArrayLike, *, out: np.ndarray | None = None
) -> FloatArray:
    """Spherical linear interpolation of unit quaternions, the short way, ``t`` unclamped.

    Parameters
    ----------
    p, q : array_like, shape (..., 4)
    t : array_like, shape (...)
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> q = batch.quat_slerp([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.5, 1.0])
    >>> print(batch.quat_to_rotvec(q)[:, 2].round(6))  # angle about z: constant speed
    [0.       1.570796 3.141593]
    """
    return _core.batch_quat_slerp(p, q, t, out)


def quat_nlerp(
    p: ArrayLike, q: ArrayLike, t: ArrayLike, *, out: np.ndarray | None = None
) -> FloatArray:
    """Normalised linear interpolation, the short way, ``t`` unclamped.

    Parameters
    ----------
    p, q : array_like, shape (..., 4)
    t : array_like, shape (...)
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.quat_nlerp([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 0.0], 0.5).round(6))
    [0.       0.       0.707107 0.707107]
    """
    return _core.batch_quat_nlerp(p, q, t, out)


def quat_squad(
    q0: ArrayLike,
    q1: ArrayLike,
    a0: ArrayLike,
    b0: ArrayLike,
    t: ArrayLike,
    *,
    out: np.ndarray | None = None,
) -> FloatArray:
    """The lecture's ``Squad(q0, q1, a0, b0, t)`` for arrays.

    ``slerp(slerp(q0, q1, t), slerp(a0, b0, t), 2t(1 − t))``, the inner slerps along the
    arcs as given.

    Parameters
    ----------
    q0, q1 : array_like, shape (..., 4)
        Segment end keys (unflipped: ``q0 · q1 ≥ 0``).
    a0, b0 : array_like, shape (..., 4)
        Control points (``armillary.squad_control_point``).
    t : array_like, shape (...)
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> i, z = [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 0.0]
    >>> print(batch.quat_squad(i, z, i, z, 0.5).round(6))
    [0.       0.       0.707107 0.707107]
    """
    return _core.batch_quat_squad(q0, q1, a0, b0, t, out)


# ------------------------------------------------------------------ 4x4 transforms


def trs_matrix(
    t: ArrayLike, q: ArrayLike, s: ArrayLike, *, out: np.ndarray | None = None
) -> FloatArray:
    """``Matrix4x4.trs(t, q, s)`` = translate · rotate · scale, for arrays.

    Parameters
    ----------
    t : array_like, shape (..., 3)
        Translations.
    q : array_like, shape (..., 4)
        Unit quaternions (used as given, as Unity).
    s : array_like, shape (..., 3)
        Scales.
    out : ndarray, shape (..., 4, 4), optional

    Returns
    -------
    ndarray, shape (..., 4, 4)
        ``m[..., row, column]``.

    Examples
    --------
    >>> from armillary import batch
    >>> m = batch.trs_matrix([5.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0], [2.0, 3.0, 4.0])
    >>> print(m)
    [[2. 0. 0. 5.]
     [0. 3. 0. 1.]
     [0. 0. 4. 0.]
     [0. 0. 0. 1.]]
    """
    return _core.batch_trs_matrix(t, q, s, out)


def transform_points(
    m: ArrayLike,
    p: ArrayLike,
    *,
    projective: bool = False,
    out: np.ndarray | None = None,
) -> FloatArray:
    """Points transformed by 4x4 matrices (one matrix or one per point).

    Parameters
    ----------
    m : array_like, shape (..., 4, 4)
    p : array_like, shape (..., 3)
    projective : bool, default False
        False: ``A p + t`` (Unity's ``MultiplyPoint3x4``, for affine matrices). True: the full
        product divided by ``w'`` (``MultiplyPoint``; ``w' = 0`` gives ±∞/NaN).
    out : ndarray, shape (..., 3), optional

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    >>> from armillary import batch
    >>> m = batch.trs_matrix([5.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0], [2.0, 2.0, 2.0])
    >>> print(batch.transform_points(m, [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]))  # w = 1: translated
    [[5. 1. 0.]
     [7. 1. 0.]]
    """

    return _core.batch_transform_points(m, p, projective, out)


def transform_vectors(m: ArrayLike, v: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Directions transformed by the upper 3x3 of 4x4 matrices (``MultiplyVector``).

    Parameters
    ----------
    m : array_like, shape (..., 4, 4)
    v : array_like, shape (..., 3)
    out : ndarray, shape (..., 3), optional

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    >>> from armillary import batch
    >>> m = batch.trs_matrix([5.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0], [2.0, 2.0, 2.0])
    >>> print(batch.transform_vectors(m, [[1.0, 0.0, 0.0]]))  # w = 0: not translated
    [[2. 0. 0.]]
    """
    return _core.batch_transform_vectors(m, v, out)


def affine_inverse(m: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Inverses of affine 4x4 matrices: ``[A⁻¹, −A⁻¹ t; 0 0 0 1]`` (last row ignored).

    Parameters
    ----------
    m : array_like, shape (..., 4, 4)
    out : ndarray, shape (..., 4, 4), optional

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Raises
    ------
    ValueError
        When an upper 3x3 block is singular.

    Examples
    --------
    >>> from armillary import batch
    >>> m = batch.trs_matrix([1.0, 2.0, 3.0], [0.0, 0.0, 0.0, 1.0], [2.0, 2.0, 2.0])
    >>> print(batch.affine_inverse(m).round(6) + 0.0)
    [[ 0.5  0.   0.  -0.5]
     [ 0.   0.5  0.  -1. ]
     [ 0.   0.   0.5 -1.5]
     [ 0.   0.   0.   1. ]]
    """
    return _core.batch_affine_inverse(m, out)


class AffineDecomposition(NamedTuple):
    """Result of :func:`decompose_affine`: ``M = T(translation) · R(rotation) · S(scale) ·
    H(shear)``, arrays of shape (..., 3), (..., 4), (..., 3) and (..., 3)."""

    translation: FloatArray
    rotation: FloatArray
    scale: FloatArray
    shear: FloatArray


def decompose_affine(m: ArrayLike) -> AffineDecomposition:
    """The factors ``M = T · R · S · H`` of affine 4x4 matrices, for arrays: what
    :meth:`armillary.Matrix4x4.decompose` gives for one.

    QR by Gram–Schmidt of the 3x3 block: ``R`` a proper rotation (a negative determinant
    shows as a negative ``scale[..., 2]``), ``scale`` the diagonal, ``shear`` ``(xy, xz,
    yz)`` of the unit upper-triangular rest; for a TRS matrix with positive scale, its
    ``t``, ``±q``, ``s`` and zero shear.

    Parameters
    ----------
    m : array_like, shape (..., 4, 4)
        Affine matrices (last row ``0 0 0 1`` within 8 ε).

    Returns
    -------
    AffineDecomposition
        ``translation`` (..., 3), ``rotation`` (..., 4) unit quaternions ``(x, y, z, w)``,
        ``scale`` (..., 3), ``shear`` (..., 3).

    Raises
    ------
    ValueError
        For a projective or a singular matrix (the message gives its flat index). A matrix
        with NaN or ±∞ gives NaN in every factor.

    Examples
    --------
    >>> from armillary import batch
    >>> m = batch.trs_matrix([5.0, 1.0, -2.0], [0.0, 0.0, 0.0, 1.0], [2.0, 3.0, 4.0])
    >>> d = batch.decompose_affine(m)
    >>> d.translation, d.scale, d.shear
    (array([ 5.,  1., -2.]), array([2., 3., 4.]), array([0., 0., 0.]))
    """
    r = _core.batch_decompose_affine(m, None)
    return AffineDecomposition(r[..., 0:3], r[..., 3:7], r[..., 7:10], r[..., 10:13])


# ------------------------------------------------------------------ Unity constructors


def look_rotation(
    forward: ArrayLike,
    up: ArrayLike | None = None,
    *,
    out: np.ndarray | None = None,
) -> FloatArray:
    """Unity's ``Quaternion.LookRotation(forward, up)`` for arrays (+Z along ``forward``).

    Degenerate cases as the scalar function: a (near) zero ``forward``, ``|forward| < 1e-5``,
    gives the identity; ``forward ∥ up`` (the sine of their angle below 1e-5, or a zero
    ``up``) gives ``from_to_rotation(+Z, forward)``. A row with
    NaN or ±∞ gives NaN (the scalar function raises ``ValueError``).

    Parameters
    ----------
    forward : array_like, shape (..., 3)
    up : array_like, shape (..., 3), optional
        Default ``(0, 1, 0)`` (in the dtype of ``forward``).
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> q = batch.look_rotation([1.0, 0.0, 0.0])  # Unity: forward +z turned to +x
    >>> print(batch.quat_rotate(q, [0.0, 0.0, 1.0]).round(6) + 0.0)
    [1. 0. 0.]
    """
    if up is None:
        # float32 when forward is (a NumPy, dask, JAX … array of float32)
        f32 = str(getattr(forward, "dtype", "")).endswith("float32")
        up = np.array([0.0, 1.0, 0.0], dtype=np.float32 if f32 else np.float64)
    return _core.batch_look_rotation(forward, up, out)


def from_to_rotation(a: ArrayLike, b: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Shortest-arc rotations taking the direction ``a`` onto ``b`` (``FromToRotation``).

    A (near) zero vector, ``|a| ≤ 1e-15`` or ``|b| ≤ 1e-15``, gives the identity; opposite
    vectors 180° about an axis ⟂ ``a``. A row
    with NaN or ±∞ gives NaN (the scalar function raises ``ValueError``).

    Parameters
    ----------
    a, b : array_like, shape (..., 3)
    out : ndarray, shape (..., 4), optional

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> from armillary import batch
    >>> q = batch.from_to_rotation([1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    >>> print(batch.quat_rotate(q, [1.0, 0.0, 0.0]).round(6) + 0.0)
    [0. 1. 0.]
    """
    return _core.batch_from_to_rotation(a, b, out)


# ------------------------------------------------------------------ rigid motions (SE(3))


def exp_coords_to_matrix(exp_coords: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Rigid motions ``exp(ω, v)`` from exponential coordinates, as 4x4 matrices.

    The rotation is ``exp([ω]×)`` (``ω`` a rotation vector, radians) and the translation
    ``V(ω) v`` with ``V = I + k₁[ω]× + k₂[ω]×²`` (Lynch & Park, "Modern Robotics",
    eq. 3.88; small-angle series below 1e-3 rad): scipy's
    ``RigidTransform.from_exp_coords``.

    Parameters
    ----------
    exp_coords : array_like, shape (..., 6)
        Rows ``(ωx, ωy, ωz, vx, vy, vz)``.
    out : ndarray, shape (..., 4, 4), optional

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Examples
    --------
    >>> from armillary import batch
    >>> m = batch.exp_coords_to_matrix([0.0, 0.0, 0.0, 1.0, 2.0, 3.0])  # a pure translation
    >>> print(m[:3, 3])
    [1. 2. 3.]
    """
    return _core.batch_exp_coords_to_matrix(exp_coords, out)


def matrix_to_exp_coords(m: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Exponential coordinates ``(ω, v)`` of rigid 4x4 matrices (``|ω| ≤ π``).

    The inverse of :func:`exp_coords_to_matrix`: ``ω`` the rotation vector of the upper
    3x3 (taken as a rotation: Shoemake's conversion, no orthogonalisation), ``v = V(ω)⁻¹ t``.

    Parameters
    ----------
    m : array_like, shape (..., 4, 4)
    out : ndarray, shape (..., 6), optional

    Returns
    -------
    ndarray, shape (..., 6)

    Examples
    --------
    >>> from armillary import batch
    >>> m = batch.trs_matrix([1.0, 2.0, 3.0], [0, 0, 0, 1.0], [1.0, 1, 1])
    >>> print(batch.matrix_to_exp_coords(m).round(6) + 0.0)
    [0. 0. 0. 1. 2. 3.]
    """
    return _core.batch_matrix_to_exp_coords(m, out)


def components_to_matrix(
    translation: ArrayLike, q: ArrayLike, *, out: np.ndarray | None = None
) -> FloatArray:
    """The rigid 4x4 matrices ``[[R, t], [0, 1]]`` of translations and rotations.

    ``R`` is the rotation matrix of ``q / |q|``, the same numbers as :func:`quat_to_matrix`:
    scipy's ``RigidTransform.from_components(t, Rotation.from_quat(q))``, and
    ``trs_matrix(t, q, 1)`` for unit ``q``.

    Parameters
    ----------
    translation : array_like, shape (..., 3)
    q : array_like, shape (..., 4)
        Quaternions ``(x, y, z, w)``, any non-zero norm.
    out : ndarray, shape (..., 4, 4), optional

    Returns
    -------
    ndarray, shape (..., 4, 4)
        ``m[..., row, column]``.

    Raises
    ------
    ValueError
        For a zero quaternion (naming its row); a NaN quaternion gives a NaN matrix.

    Examples
    --------
    >>> from armillary import batch
    >>> print(batch.components_to_matrix([5.0, 1.0, 0.0], [0.0, 0.0, 0.0, 2.0]))
    [[1. 0. 0. 5.]
     [0. 1. 0. 1.]
     [0. 0. 1. 0.]
     [0. 0. 0. 1.]]
    """
    return _core.batch_components_to_matrix(translation, q, out)


def dual_quat_to_matrix(dual_quat: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """The rigid 4x4 matrices of dual quaternions, normalised as scipy's.

    Rows ``(real x, y, z, w, dual x, y, z, w)``; each is first normalised as scipy's
    ``normalize_dual_quaternion`` (divided by the real part's norm, the dual part made
    orthogonal to the real one; a zero real part is the identity rotation), then
    ``R = R(real)``, ``t = 2 (dual real*)``.

    Parameters
    ----------
    dual_quat : array_like, shape (..., 8)
    out : ndarray, shape (..., 4, 4), optional

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Examples
    --------
    >>> from armillary import batch
    >>> dq = batch.matrix_to_dual_quat(batch.trs_matrix([0.0, 2, 0], [0, 0, 0, 1.0], [1.0, 1, 1]))
    >>> print(batch.dual_quat_to_matrix(dq).round(6) + 0.0)
    [[1. 0. 0. 0.]
     [0. 1. 0. 2.]
     [0. 0. 1. 0.]
     [0. 0. 0. 1.]]
    """
    return _core.batch_dual_quat_to_matrix(dual_quat, out)


def matrix_to_dual_quat(m: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Unit dual quaternions ``(real, ½ t real)`` of rigid 4x4 matrices.

    The real part is the quaternion of the upper 3x3 (Shoemake's conversion, pivot component
    positive, as scipy's ``as_dual_quat``).

    Parameters
    ----------
    m : array_like, shape (..., 4, 4)
    out : ndarray, shape (..., 8), optional

    Returns
    -------
    ndarray, shape (..., 8)

    Examples
    --------
    >>> from armillary import batch
    >>> m = batch.trs_matrix([2.0, 0, 0], [0, 0, 0, 1.0], [1.0, 1, 1])
    >>> print(batch.matrix_to_dual_quat(m).round(6) + 0.0)  # real part, then dual part
    [0. 0. 0. 1. 1. 0. 0. 0.]
    """
    return _core.batch_matrix_to_dual_quat(m, out)


def dual_quat_multiply(a: ArrayLike, b: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Dual-quaternion products ``a b = (ra rb, ra db + da rb)``: the motion ``b``, then
    ``a``.

    Parameters
    ----------
    a, b : array_like, shape (..., 8)
    out : ndarray, shape (..., 8), optional

    Returns
    -------
    ndarray, shape (..., 8)

    Examples
    --------
    >>> from armillary import batch
    >>> a = batch.matrix_to_dual_quat(batch.trs_matrix([1.0, 0, 0], [0, 0, 0, 1.0], [1.0, 1, 1]))
    >>> print(batch.dual_quat_to_matrix(batch.dual_quat_multiply(a, a))[:3, 3].round(6) + 0.0)
    [2. 0. 0.]
    """
    return _core.batch_dual_quat_multiply(a, b, out)


def matrix_multiply(a: ArrayLike, b: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """4x4 matrix products ``a @ b`` (``b`` applied first), for arrays.

    Parameters
    ----------
    a, b : array_like, shape (..., 4, 4)
    out : ndarray, shape (..., 4, 4), optional

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Examples
    --------
    >>> from armillary import batch
    >>> a = batch.trs_matrix([1.0, 0, 0], [0, 0, 0, 1.0], [1.0, 1, 1])
    >>> print(batch.matrix_multiply(a, a)[:3, 3])
    [2. 0. 0.]
    """
    return _core.batch_matrix_multiply(a, b, out)


def rigid_inverse(m: ArrayLike, *, out: np.ndarray | None = None) -> FloatArray:
    """Inverses of rigid 4x4 matrices: ``[Rᵀ, −Rᵀ t; 0 0 0 1]``.

    The upper 3x3 is taken as a rotation (transposed, not inverted; see
    :func:`affine_inverse` for general affine matrices); the last row is ignored.

    Parameters
    ----------
    m : array_like, shape (..., 4, 4)
    out : ndarray, shape (..., 4, 4), optional

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Examples
    --------
    >>> from armillary import batch
    >>> m = batch.trs_matrix([1.0, 2.0, 3.0], [0.0, 0.0, 1.0, 0.0], [1.0, 1, 1])
    >>> print(batch.rigid_inverse(m)[:3, 3].round(6) + 0.0)
    [ 1.  2. -3.]
    """
    return _core.batch_rigid_inverse(m, out)


# ------------------------------------------------------------------ sequences and diagnostics


class GimbalMargin(NamedTuple):
    """Result of :func:`gimbal_margin`: per rotation, ``margin`` (the distance of the
    middle angle from the nearest singular value, radians or degrees) and ``locked``
    (``margin <= tol``, a bool array)."""

    margin: FloatArray
    locked: npt.NDArray[np.bool_]


def gimbal_margin(
    q: ArrayLike, seq: str, *, tol: float | None = None, degrees: bool = False
) -> GimbalMargin:
    """Per-rotation gimbal-lock diagnostics: the numbers of :func:`armillary.gimbal_lock`,
    for arrays, so that locked rows can be masked (scipy's ``as_euler`` warns once for the
    whole array instead).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions (normalised here; a zero one raises ``ValueError``).
    seq : str
        Euler sequence (docs/conventions.md): the singular middle angles are ±90° for
        Tait–Bryan sequences, 0° and 180° for proper Euler ones.
    tol : float, optional
        ``locked`` where the margin is at most ``tol`` (radians, or degrees with
        ``degrees=True``); default 0.1°, as :func:`armillary.gimbal_lock`.
    degrees : bool, default False
        ``margin`` and ``tol`` in degrees.

    Returns
    -------
    GimbalMargin
        ``margin`` and ``locked``, each of shape (...).

    Examples
    --------
    >>> g = gimbal_margin(euler_to_quat([[0, math.pi / 2, 0], [0, 0, 0]], "XYZ"), "XYZ")
    >>> g.locked.tolist(), round(float(g.margin[1]), 6)
    ([True, False], 1.570796)
    """
    _options(seq, degrees)
    if tol is None:
        tol_rad = math.radians(0.1)
    else:
        number = isinstance(tol, (int, float, np.floating, np.integer))
        if not (number and math.isfinite(tol) and tol >= 0):
            raise ValueError(f"tol must be a finite number >= 0, got {tol!r}")
        tol_rad = math.radians(tol) if degrees else float(tol)
    r = _core.batch_gimbal_margin(q, seq, tol_rad, bool(degrees))
    return GimbalMargin(r[..., 0], r[..., 1] != 0)


class AngularMotion(NamedTuple):
    """Result of :func:`angular_velocity`: ``velocity`` (rad per unit time) and
    ``acceleration`` (rad per unit time²), each of shape ``q.shape[:-1] + (3,)``."""

    velocity: FloatArray
    acceleration: FloatArray


def angular_velocity(
    times: ArrayLike,
    q: ArrayLike,
    *,
    frame: str = "world",
    method: str = "central",
) -> AngularMotion:
    """Angular velocity and acceleration of sampled rotations, at the sample times.

    Parameters
    ----------
    times : array_like, shape (N,)
        Strictly increasing, finite sample times (uneven spacing is fine), N ≥ 2.
    q : array_like, shape (N, ..., 4)
        The rotations at ``times`` (along the first axis; further batch axes are further
        sequences), normalised here; their signs do not matter.
    frame : {"world", "body"}
        ``"world"``: ``Ṙ Rᵀ = [ω]×`` (fixed axes); ``"body"``: ``Rᵀ Ṙ = [ω]×`` (the rotating
        body's axes, ``Rᵀ ω_world``; scipy's ``RotationSpline`` rates are these).
    method : {"central", "spline"}
        ``"central"``: three-point differences on the rotation group (the relative rotations
        of neighbours, weighted for uneven steps; ``armillary_core::rotation::velocity``):
        exact for rotations about a fixed axis at constant rate or constant angular
        acceleration, second order in the step otherwise; at the two ends first order (the
        first or last step's rate, the neighbour's acceleration). ``"spline"``: the
        derivatives of the C² rotation spline through the samples
        (:class:`armillary.interpolation.QuatRotationSpline`, scipy's ``RotationSpline``
        method, iterated to convergence), one sequence ``(N, 4)`` only.

    Returns
    -------
    AngularMotion
        ``velocity`` and ``acceleration``, shape ``q.shape[:-1] + (3,)``.

    Raises
    ------
    ValueError
        For bad ``times`` or shapes, and for a zero quaternion (the message gives its flat
        index in ``q.reshape(-1, 4)``). A quaternion holding NaN or ±∞ is no error: the
        rows that use it (``"central"``: its sample and the two beside it, and an end
        sample's acceleration taken from them) are NaN.

    Examples
    --------
    >>> t = np.array([0.0, 0.1, 0.35, 0.4])
    >>> m = angular_velocity(t, rotvec_to_quat(np.outer(0.5 * t, [0, 0, 1])))
    >>> np.allclose(m.velocity, [0, 0, 0.5]), np.allclose(m.acceleration, 0)
    (True, True)
    """
    if frame not in ("world", "body"):
        raise ValueError(f"frame must be 'world' or 'body', got {frame!r}")
    if method not in ("central", "spline"):
        raise ValueError(f"method must be 'central' or 'spline', got {method!r}")
    a = _quats(q)
    t, _ = _as_array(times, "times")
    if t.ndim != 1:
        raise ValueError(f"times must have shape (N,), got {t.shape}")
    if a.ndim < 2 or a.shape[0] != t.shape[0]:
        raise ValueError(
            f"q must have shape (N, ..., 4) with N = len(times) = {t.shape[0]}, got {a.shape}"
        )
    t = _contiguous(t, a.dtype)
    if method == "spline":
        if a.ndim != 2:
            raise ValueError(
                f"method='spline' takes one sequence, q of shape (N, 4), got {a.shape}"
            )
        spline = _core.QuatRotationSpline(
            np.asarray(t, np.float64), np.asarray(a, np.float64), converge=True
        )
        w = np.asarray(spline(np.asarray(t, np.float64), 1), dtype=a.dtype)
        acc = np.asarray(spline(np.asarray(t, np.float64), 2), dtype=a.dtype)
        if frame == "world":  # the spline's rates are the body's
            qn = quat_normalize(a)
            w, acc = quat_rotate(qn, w), quat_rotate(qn, acc)
        return AngularMotion(w, acc)
    out = np.empty(a.shape[:-1] + (6,), dtype=a.dtype)
    _core.batch_angular_velocity(t, a, frame == "body", out)
    return AngularMotion(out[..., :3], out[..., 3:])


def _quats(q: ArrayLike, name: str = "q") -> np.ndarray:
    """``q`` as a C-contiguous float32 (if it is float32) or float64 array of shape (..., 4)."""
    a, _ = _as_array(q, name)
    if a.ndim == 0 or a.shape[-1] != 4:
        raise ValueError(f"{name} must have shape (..., 4), got {a.shape}")
    return _contiguous(a, _F32 if _is_f32(a.dtype) else _F64)


def _batch_axis(axis: Any, nd: int) -> int:
    if isinstance(axis, bool) or not isinstance(axis, (int, np.integer)):
        raise TypeError(f"axis must be an int, got {type(axis).__name__}")
    if not -nd <= axis < nd:
        raise ValueError(f"axis {axis} is out of range for {nd} batch dimensions")
    return int(axis) % nd


def quat_unflip(q: ArrayLike, axis: int = 0) -> FloatArray:
    """Sign continuity of quaternion sequences along ``axis``: each quaternion negated
    where it lies on the other hemisphere from the previous one (dot product < 0), so that
    consecutive keys are the nearest of their two signs (the same rotations; what keyed
    interpolation needs to take the short way). The first along ``axis`` is kept.

    Parameters
    ----------
    q : array_like, shape (..., 4)
    axis : int, default 0
        The batch axis along which the sequences run.

    Returns
    -------
    ndarray, shape of ``q``
        A new array (float32 for float32 input, else float64).

    Examples
    --------
    >>> quat_unflip([[0, 0, 0, 1], [0, 0, 0.1, -1], [0, 0, -0.2, 1]]).tolist()
    [[0.0, 0.0, 0.0, 1.0], [-0.0, -0.0, -0.1, 1.0], [0.0, 0.0, -0.2, 1.0]]
    """
    a = _quats(q)
    if a.ndim == 1:
        return a.copy()
    ax = _batch_axis(axis, a.ndim - 1)
    moved = np.ascontiguousarray(np.moveaxis(a, ax, 0))
    out = np.empty_like(moved)
    if moved.size:
        _core.batch_quat_unflip(moved, moved.shape[0], out)
    return np.moveaxis(out, 0, ax)


def quat_geodesic_mean(
    q: ArrayLike, weights: ArrayLike | None = None, *, axis: int | None = None
) -> FloatArray:
    """The geodesic (Karcher) mean of rotations: the rotation minimising the weighted sum
    of squared rotation angles to them, beside scipy's chordal ``Rotation.mean``.

    The Riemannian gradient iteration from the chordal mean, to 1e-15 rad (float64) or
    1e-7 rad (float32); unique and found when the rotations lie within a ball of radius
    π/2 (Hartley et al. 2013, "Rotation averaging"). ``q`` and ``−q`` count alike.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions (normalised here).
    weights : array_like, shape broadcastable to (...), optional
        Non-negative, not all zero. Default: all 1.
    axis : int, optional
        The batch axis to average over (the others are kept); default: all of them.

    Returns
    -------
    ndarray, shape (4,) or the kept batch shape + (4,)
        With ``w >= 0``.

    Examples
    --------
    >>> m = quat_geodesic_mean(rotvec_to_quat([[0, 0, 0.2], [0, 0, 0.6]]), [3, 1])
    >>> round(float(quat_to_rotvec(m)[2]), 12)
    0.3
    """
    a = _quats(q)
    if a.ndim == 1:
        a = a[None]
    nb = a.ndim - 1
    if weights is None:
        w = np.ones(a.shape[:-1], dtype=a.dtype)
    else:
        w0, _ = _as_array(weights, "weights")
        try:
            w = np.broadcast_to(w0, a.shape[:-1])
        except ValueError:
            raise ValueError(
                f"weights must broadcast to the batch shape {a.shape[:-1]}, got {w0.shape}"
            ) from None
        if not np.all(np.isfinite(w)) or np.any(w < 0):
            raise ValueError("weights must be finite and non-negative")
    if axis is None:
        keep: tuple[int, ...] = ()
        over = tuple(range(nb))
    else:
        ax = _batch_axis(axis, nb)
        keep, over = tuple(i for i in range(nb) if i != ax), (ax,)
    kept_shape = tuple(a.shape[i] for i in keep)
    if math.prod(a.shape[i] for i in over) == 0:
        raise ValueError("the mean of no rotations is undefined")
    order = keep + over
    qa = np.ascontiguousarray(np.moveaxis(a, order, tuple(range(nb)))).reshape(-1, 4)
    wa = np.ascontiguousarray(np.moveaxis(w, order, tuple(range(nb))), dtype=a.dtype).reshape(-1)
    out = np.empty((math.prod(kept_shape), 4), dtype=a.dtype)
    _core.batch_quat_geodesic_mean(qa, wa, out)
    return out.reshape(kept_shape + (4,))


__getattr__ = _deprecated.module_getattr(
    __name__,
    {
        "quat_from_euler": ("armillary.batch.euler_to_quat", lambda: euler_to_quat),
        "quat_from_mrp": ("armillary.batch.mrp_to_quat", lambda: mrp_to_quat),
    },
)
