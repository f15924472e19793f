"""``Rotation``, ``Slerp`` and ``RotationSpline``: drop-ins for ``scipy.spatial.transform``.

Code written for scipy runs unchanged after
``from armillary import Rotation, Slerp, RotationSpline`` (or ``from armillary.scipy_transform
import …``, the module named after scipy's ``scipy.spatial.transform``) and gives the same
results to rounding: the same constructors, converters, shapes (single rotations and
N-dimensional stacks), normalisation of non-unit quaternions, canonical signs, warnings,
error types and messages. The work runs in Rust (``armillary.batch`` and the core's
kernels, without the GIL, multithreaded for large stacks); this module only checks
arguments and arranges arrays.

Note: ``armillary.RotationSpline`` is this module's scipy-compatible class, over
``Rotation`` objects; ``armillary.interpolation.QuatRotationSpline`` is the core's spline
under it, over quaternion arrays.

Like scipy, a ``Rotation`` holds float64 unit quaternions ``(..., 4)``, scalar last.
Within 1e-7 rad of gimbal lock ``as_euler`` gives scipy's angles (third angle 0); the same
rotation's angles from ``armillary.batch.quat_to_euler``, which takes the lock only within
64 ulp, are the more accurate decomposition there.
Differences from scipy (documented, tested; docs/scipy-compatibility.md collects them):

- ``mean`` solves scipy's eigenproblem by a 4x4 Jacobi eigen solver: the same rotation to
  rounding; the *sign* of its quaternion may differ from scipy's (LAPACK's choice).
  ``align_vectors`` is Kabsch's SVD method as scipy's, with a one-sided Jacobi SVD of the
  3x3 matrix (accurate also for weights far apart, e.g. 1e10 against 1). Where the fit is
  not unique (e.g. parallel vectors) the rotation returned may differ from scipy's (both
  are optimal), and whether the warning fires can differ when scipy's
  ``s₂ + s₃ < 1e-16 s₁`` rule is decided by rounding noise.
- ``align_vectors`` and ``from_matrix`` raise ``numpy.linalg.LinAlgError`` (a
  ``ValueError``) for non-finite input everywhere; scipy raises it only where it reaches an
  SVD and otherwise returns NaN (or, for an infinite matrix entry, does not return).
- Where scipy accepts bad input and returns garbage, this raises: ``Slerp`` with NaN or
  infinite ``times``; ``as_davenport`` with anti-parallel-leaning consecutive axes (scipy
  tests their dot product without ``abs``); ``approx_equal`` with a non-``Rotation``
  ``other`` (``TypeError``; scipy: ``AttributeError``). ``align_vectors`` rescales
  far-out magnitudes (e.g. 1e200) and returns the right answer where scipy overflows.
- ``reduce`` breaks ties (common with rotation groups) by scipy's rule and arithmetic, so
  it picks scipy's elements for the same stored quaternions; ``from_quat``'s accurate
  normalisation can differ from scipy's by an ulp, which may then decide a tie otherwise.
"""

from __future__ import annotations

import functools
import itertools
import re
import warnings
from collections.abc import Iterable, Iterator
from typing import Any

import numpy as np
import numpy.typing as npt

from armillary import _array_api_boundary, _core, batch

__all__ = ["Rotation", "RotationSpline", "Slerp"]

Array = npt.NDArray[np.floating[Any]]  # float64 in practice; batch is typed for both widths


def _f64(x: Any) -> np.ndarray:
    # scipy promotes every NumPy input to float64; strings fail with ValueError as there.
    return np.asarray(x, dtype=np.float64)


def _quat_f64(quat: Any) -> np.ndarray:
    """``quat`` as float64, refusing what scipy's typed-buffer conversion refuses, with its
    type and text: object arrays (e.g. from a list holding None) and complex arrays
    (instead of NumPy's silent, ComplexWarning-only cast)."""
    q = quat if isinstance(quat, np.ndarray) else np.asarray(quat)
    if q.dtype == object:
        raise ValueError("Buffer dtype mismatch, expected 'const double' but got Python object")
    if q.dtype.kind == "c":
        kind = "complex long double" if q.dtype.itemsize > 16 else "complex double"
        raise ValueError(f"Buffer dtype mismatch, expected 'const double' but got '{kind}'")
    return np.asarray(q, dtype=np.float64)


def _normalized(q: np.ndarray) -> np.ndarray:
    """scipy's normalisation of quaternions ``q`` (float64, shape (..., 4)), in Rust.

    As scipy, which divides by ``sqrt(x² + y² + z² + w²)`` computed in plain float64: a
    sum of squares that is zero (also by underflow) or NaN raises ``ValueError``; where it
    is infinite (an infinite component, or overflow) the row is scipy's ``q / inf`` (NaN
    for the ±∞ components, 0 elsewhere). Elsewhere the result is the Rust kernel's
    accurate ``q / |q|``. The sum of squares is one einsum pass, checked by min and max.
    """
    q = np.ascontiguousarray(q)
    s = np.einsum("...i,...i->...", q, q)
    if s.size == 0:
        return q.copy()
    if not s.min() > 0:  # zero or NaN (min propagates NaN), as scipy
        raise ValueError("Found zero norm quaternions in `quat`.")
    out: Array = _core.batch_quat_normalize(q)
    if s.max() == np.inf:
        infinite = np.isinf(s)
        with np.errstate(invalid="ignore"):
            out[infinite] = q[infinite] / np.sqrt(s[infinite])[..., None]
    return out


def _stack_shape(num: Any, shape: Any) -> tuple[Any, ...]:
    """scipy's rule for ``identity``/``random``'s ``num`` and ``shape``: ``num`` gives
    ``(num,)``; ``shape`` is an int or a tuple (``ValueError`` otherwise, scipy's text)."""
    if num is None and shape is None:
        return ()
    if num is not None:
        return (num,)
    if isinstance(shape, int):
        return (shape,)
    if not isinstance(shape, tuple):
        raise ValueError("`shape` must be an int or a tuple of ints or None.")
    return shape


def _mean_axes(axis: Any, shape: tuple[int, ...], what: str) -> tuple[int, ...]:
    """scipy's ``axis`` of ``mean`` over a stack of ``shape``: None (all axes), an int or a
    tuple of ints, negative ones counted from the end; sorted, without repeats. Raises
    scipy's ``ValueError``s ("`axis` must be …", "axis … is out of bounds for <what> with
    shape …")."""
    nd = len(shape)
    if axis is None:
        axis = tuple(range(nd))
    elif isinstance(axis, int):
        axis = (axis,)
    if not isinstance(axis, tuple):
        raise ValueError("`axis` must be None, int, or tuple of ints.")
    if axis != () and (min(axis) < -nd or max(axis) > nd - 1):
        raise ValueError(f"axis {axis} is out of bounds for {what} with shape {shape}.")
    return tuple(sorted({x % nd for x in axis}))


_LEVI_CIVITA = np.zeros((3, 3, 3))
_LEVI_CIVITA[0, 1, 2] = _LEVI_CIVITA[1, 2, 0] = _LEVI_CIVITA[2, 0, 1] = 1
_LEVI_CIVITA[0, 2, 1] = _LEVI_CIVITA[2, 1, 0] = _LEVI_CIVITA[1, 0, 2] = -1


def _pow2_rescale(m: float, even: bool = False) -> int:
    """The power of two ``e`` to divide by so that a largest magnitude ``m`` far from 1
    (outside [2⁻¹⁰⁰, 2¹⁰⁰]) comes into [0.25, 1); 0 for ``m`` in that range or 0. ``even``:
    ``e`` even (so that its square root, for rssd, is exact)."""
    if m == 0 or 2.0**-100 <= m <= 2.0**100:
        return 0
    e = int(np.frexp(m)[1])
    return e + (e % 2) if even else e


def _check_seq(seq: str, n: int | None) -> bool:
    """scipy's sequence rules; returns True for intrinsic."""
    if n is not None and len(seq) != n:
        raise ValueError(f"Expected 3 axes, got {seq}.")
    if not 1 <= len(seq) <= 3:
        raise ValueError(
            # scipy's wording, "upto" included
            f"Expected axis specification to be a non-empty string of upto 3 characters, got {seq}"
        )
    intrinsic = re.match(r"^[XYZ]{1,3}$", seq) is not None
    extrinsic = re.match(r"^[xyz]{1,3}$", seq) is not None
    if not (intrinsic or extrinsic):
        raise ValueError(
            f"Expected axes from `seq` to be from ['x', 'y', 'z'] or ['X', 'Y', 'Z'], got {seq}"
        )
    if any(seq[i] == seq[i + 1] for i in range(len(seq) - 1)):
        raise ValueError(f"Expected consecutive axes to be different, got {seq}")
    return intrinsic


_GIMBAL_WARNING = (
    "Gimbal lock detected. Setting third angle to zero since it is not possible to "
    "uniquely determine all angles."
)


def _order(order: str) -> bool:
    """scipy's Davenport ``order`` argument; returns True for extrinsic."""
    if order in ["e", "extrinsic"]:
        return True
    if order in ["i", "intrinsic"]:
        return False
    raise ValueError(
        "order should be 'e'/'extrinsic' for extrinsic sequences or 'i'/'intrinsic' for "
        f"intrinsic sequences, got {order}"
    )


def _broadcastable(a: tuple[int, ...], b: tuple[int, ...]) -> bool:
    try:
        np.broadcast_shapes(a, b)
    except ValueError:
        return False
    return True


def _tetrahedral_quats() -> np.ndarray:
    c = 0.5
    g2 = [[c, y, z, w] for w in (c, -c) for y in (-c, c) for z in (-c, c)]
    return np.concatenate([np.eye(4), np.array(g2)])


def _icosahedral_quats() -> np.ndarray:
    # The even permutations of (a, b, c, 0) with every sign, first non-zero positive, in
    # scipy's order (its table is sorted by the signed symbols "+a" < "+b" < … < "0").
    phi = (1 + 5**0.5) / 2
    vals = {"a": 0.5, "b": 0.5 / phi, "c": phi / 2, "0": 0.0}
    base = ("a", "b", "c", "0")
    rows = set()
    for perm in itertools.permutations(range(4)):
        if sum(perm[i] > perm[j] for i in range(4) for j in range(i + 1, 4)) % 2:
            continue
        syms = [base[k] for k in perm]
        nz = [i for i, x in enumerate(syms) if x != "0"]
        for s1, s2 in itertools.product("+-", repeat=2):
            r = list(syms)
            r[nz[0]], r[nz[1]], r[nz[2]] = "+" + r[nz[0]], s1 + r[nz[1]], s2 + r[nz[2]]
            rows.add(tuple(r))
    g2 = [[(-1 if x[0] == "-" else 1) * vals[x[-1]] for x in r] for r in sorted(rows)]
    return np.concatenate([_tetrahedral_quats(), np.array(g2)])


def _octahedral_quats() -> np.ndarray:
    c = np.sqrt(2) / 2
    g2 = [
        [c, 0, 0, c], [0, c, 0, c], [0, 0, c, c], [0, 0, -c, c], [0, -c, 0, c], [-c, 0, 0, c],
        [0, c, c, 0], [0, -c, c, 0], [c, 0, c, 0], [-c, 0, c, 0], [c, c, 0, 0], [-c, c, 0, 0],
    ]  # fmt: skip
    return np.concatenate([_tetrahedral_quats(), np.array(g2)])


def _cyclic(n: int, axis: int) -> Rotation:
    thetas = np.linspace(0, 2 * np.pi, n, endpoint=False)
    rv = np.vstack([thetas, np.zeros(n), np.zeros(n)]).T
    return Rotation.from_rotvec(np.roll(rv, axis, axis=1))


def _create_group(group: str, axis: str) -> Rotation:
    """scipy's ``create_group``: the same checks, elements and order."""
    if not isinstance(group, str):
        raise ValueError("`group` argument must be a string")
    permitted_axes = ["x", "y", "z", "X", "Y", "Z"]
    if axis not in permitted_axes:
        raise ValueError("`axis` must be one of " + ", ".join(permitted_axes))
    if group in ["I", "O", "T"]:
        symbol, order = group, 1
    elif group[:1] in ["C", "D"] and group[1:].isdigit():
        symbol, order = group[:1], int(group[1:])
    else:
        raise ValueError("`group` must be one of 'I', 'O', 'T', 'Dn', 'Cn'")
    if order < 1:
        raise ValueError("Group order must be positive")
    ax = "xyz".index(axis.lower())
    if symbol == "I":
        return Rotation.from_quat(_icosahedral_quats())
    if symbol == "O":
        return Rotation.from_quat(_octahedral_quats())
    if symbol == "T":
        return Rotation.from_quat(_tetrahedral_quats())
    if symbol == "C":
        return _cyclic(order, ax)
    g1 = _cyclic(order, ax).as_rotvec()
    thetas = np.linspace(0, np.pi, order, endpoint=False)
    rv = np.pi * np.vstack([np.zeros(order), np.cos(thetas), np.sin(thetas)]).T
    return Rotation.from_rotvec(np.concatenate((g1, np.roll(rv, ax, axis=1))))


def _scipy_rng(fun: Any) -> Any:
    """scipy's ``_transition_to_rng("random_state", position_num=2)`` for ``Rotation.random``:
    the generator as scipy 1.17 makes it from the way it was given (measured against scipy:
    the same numbers for each of the four ways)."""

    @functools.wraps(fun)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        ways = int("random_state" in kwargs) + int("rng" in kwargs) + int(len(args) >= 2)
        if ways > 1:
            raise TypeError(
                "random() got multiple values for argument now known as `rng`. "
                "Specify one of `rng` or `random_state`."
            )
        if "rng" in kwargs:
            kwargs["rng"] = np.random.default_rng(kwargs["rng"])
        elif len(args) >= 2:
            args = (args[0], _legacy_random_state(args[1]), *args[2:])
        else:
            kwargs["rng"] = _legacy_random_state(kwargs.pop("random_state", None))
        return fun(*args, **kwargs)

    return wrapper


def _legacy_random_state(seed: Any) -> Any:
    """NumPy's legacy seeding (scipy's ``check_random_state``): None or ``np.random`` is
    the global ``RandomState``, a ``Generator`` or ``RandomState`` is used as given, anything
    else seeds a new ``RandomState``."""
    if seed is None or seed is np.random:
        return np.random.mtrand._rand
    if isinstance(seed, (np.random.Generator, np.random.RandomState)):
        return seed
    return np.random.RandomState(seed)


def _near_lock(e: np.ndarray, seq: str, degrees: bool) -> tuple[np.ndarray, np.ndarray]:
    """scipy's gimbal-lock test on the middle angle of Euler angles ``e``: within 1e-7 rad
    of its lower singular value (0 for proper sequences, −π/2 for Tait–Bryan) and of its
    upper one (π, +π/2)."""
    mid = e[..., 1] * (np.pi / 180.0) if degrees else e[..., 1]
    eps = 1e-7
    if seq[0].lower() == seq[2].lower():
        return mid <= eps, mid >= np.pi - eps
    return mid <= -np.pi / 2 + eps, mid >= np.pi / 2 - eps


def _scipy_lock_angles(
    e: np.ndarray, seq: str, degrees: bool, low: np.ndarray, lock: np.ndarray
) -> np.ndarray:
    """The angles scipy returns for the rows in ``lock`` (within 1e-7 rad of gimbal lock):
    the third angle 0 and the first ``θ1 + κσ θ3``, the combination the lock leaves
    determined (κ = +1 at the lower singular value, −1 at the upper; σ = −1 for a
    Tait–Bryan sequence whose extrinsic axis order is an odd permutation of xyz, else +1;
    for an intrinsic sequence the extrinsic order is the reverse). The accurate angles of
    ``armillary.batch.quat_to_euler`` are the same rotation; this matches scipy's numbers
    (all 24 sequences: 9e-16 rad measured near both locks; the test,
    tests/test_scipy_transform.py, asserts 1e-13)."""
    s = seq.lower()
    sigma = 1.0
    if s[0] != s[2]:
        extrinsic_order = s if seq.islower() else s[::-1]
        if extrinsic_order not in ("xyz", "yzx", "zxy"):
            sigma = -1.0
    kappa = np.where(low, 1.0, -1.0)
    half = 180.0 if degrees else np.pi
    first = e[..., 0] + kappa * sigma * e[..., 2]
    first = np.where(first > half, first - 2 * half, first)
    first = np.where(first < -half, first + 2 * half, first)
    out = np.array(e, dtype=np.float64, copy=True)
    out[..., 0] = np.where(lock, first, e[..., 0])
    out[..., 2] = np.where(lock, 0.0, e[..., 2])
    return out


class Rotation:
    """Rotations in 3 dimensions; the same interface as scipy's ``Rotation``.

    Build one with the ``from_*`` constructors, not with ``Rotation(...)`` directly
    (which takes ``(quat, normalize=True, copy=True, scalar_first=False)`` as scipy).
    Quaternions are ``(x, y, z, w)`` unless ``scalar_first=True``; rotations are active;
    ``p * q`` applies ``q`` first (docs/conventions.md).

    Examples
    --------
    >>> r = Rotation.from_euler("y", 90, degrees=True)
    >>> np.round(r.apply([0, 0, 1]), 6) + 0.0
    array([1., 0., 0.])
    >>> np.round(r.as_quat(), 4) + 0.0
    array([0.    , 0.7071, 0.    , 0.7071])
    >>> round(float(r.magnitude()), 6)
    1.570796
    """

    # weak references, as scipy's; _xp: the array library of the arrays it was made from
    # (None: NumPy), whose arrays its methods return (_array_api_boundary)
    __slots__ = ("_q", "_single", "_xp", "__weakref__")

    def __init__(
        self,
        quat: npt.ArrayLike,
        normalize: bool = True,
        copy: bool = True,
        scalar_first: bool = False,
    ) -> None:
        q = _quat_f64(quat)
        if q.ndim == 0 or q.shape[-1] != 4:
            raise ValueError(f"Expected `quat` to have shape (..., 4), got {q.shape}.")
        if scalar_first:
            q = np.roll(q, -1, axis=-1)
        if normalize:
            q = _normalized(q)
        elif copy:
            q = q.copy()
        self._q: Array = q  # float64 (..., 4), unit; NumPy whatever _xp is
        self._single = q.ndim == 1
        self._xp: Any = None

    def _xp_or_none(self) -> Any:
        return getattr(self, "_xp", None)  # unset only in an object unpickled from an old pickle

    @property
    def _quat(self) -> Any:
        """The quaternions as scipy's ``Rotation`` holds them: in the array library the
        rotation was made from (scipy's own tests look at this attribute)."""
        xp = self._xp_or_none()
        if xp is None or not _array_api_boundary.outside():
            return self._q
        return _array_api_boundary.to_library(self._q, xp)

    @classmethod
    def _raw(cls, q: np.ndarray) -> Rotation:
        r = cls.__new__(cls)
        r._q = q
        r._single = q.ndim == 1
        r._xp = None
        return r

    # ------------------------------------------------------------------ constructors
    @staticmethod
    def from_quat(quat: npt.ArrayLike, *, scalar_first: bool = False) -> Rotation:
        """From quaternions, shape (4,) or (..., 4); normalised (zero/NaN: ValueError)."""
        return Rotation(quat, normalize=True, scalar_first=scalar_first)

    @staticmethod
    def from_matrix(matrix: npt.ArrayLike, *, assume_valid: bool = False) -> Rotation:
        """From rotation matrices, shape (3, 3) or (..., 3, 3).

        As scipy: a determinant ≤ 0 raises ``ValueError`` (scipy's message, naming the
        matrix); a matrix that is not orthogonal to scipy's tolerance (``M Mᵀ`` entrywise
        ``np.isclose`` to ``I`` with ``atol=1e-12``) is replaced by its nearest rotation,
        the orthogonal polar factor ``U Vᵀ``; then Shoemake's conversion. All of it runs in
        Rust (``armillary_core::batch::align::matrix_to_quat_orthogonalized``).
        ``assume_valid=True`` skips the checks and the orthogonalisation, as scipy.
        A non-finite matrix raises ``numpy.linalg.LinAlgError`` (a ``ValueError``; scipy
        raises it from its SVD for NaN, and does not return for ±∞).
        """
        m = _f64(matrix)
        if m.ndim < 2 or m.shape[-2:] != (3, 3):
            raise ValueError(f"Expected `matrix` to have shape (..., 3, 3), got {m.shape}")
        if assume_valid:
            return Rotation._raw(batch.matrix_to_quat(m, tol=None))
        flat = np.ascontiguousarray(m).reshape(-1, 9)
        out = np.empty((flat.shape[0], 4))
        bad = _core.batch_matrix_to_quat_orthogonalized(flat, out)
        if bad is not None:
            ind = 0 if m.ndim == 2 else int(np.unravel_index(bad, m.shape[:-2])[0])
            raise ValueError(
                "Non-positive determinant (left-handed or null coordinate frame) in "
                f"rotation matrix {ind}: {m[ind, ...] if m.ndim > 2 else m}."
            )
        nan = np.isnan(out[:, 0])
        if np.any(nan):
            raise np.linalg.LinAlgError(
                f"`matrix` holds a non-finite number (NaN or infinity) at flat index "
                f"{int(np.argmax(nan))}"
            )
        return Rotation._raw(out.reshape(m.shape[:-2] + (4,)))

    @staticmethod
    def from_rotvec(rotvec: npt.ArrayLike, degrees: bool = False) -> Rotation:
        """From rotation vectors (radians, or degrees), shape (3,) or (..., 3)."""
        v = _f64(rotvec)
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected `rot_vec` to have shape (3,) or (N, 3), got {v.shape}")
        return Rotation._raw(batch.rotvec_to_quat(v, bool(degrees)))

    @staticmethod
    def from_euler(seq: str, angles: npt.ArrayLike, degrees: bool = False) -> Rotation:
        """From Euler angles: 1 to 3 axes, UPPERCASE intrinsic, lowercase extrinsic.

        ``angles`` has shape (..., len(seq)); a number or shape (1,) for one axis gives a
        single rotation, as in scipy.
        """
        intrinsic = _check_seq(seq, None)
        degrees = bool(degrees)  # scipy's truthiness: 1, None, np.bool_ …
        a = np.atleast_1d(_f64(angles))
        n = len(seq)
        if a.shape[-1] != n:
            raise ValueError(
                "Expected last dimension of `angles` to match number of sequence axes "
                f"specified, got {a.shape[-1]}."
            )
        if n == 3:
            return Rotation._raw(batch.euler_to_quat(a, seq, degrees))
        axes = ["xyz".index(c) for c in seq.lower()]
        q = None
        for i, ax in enumerate(axes):
            rv = np.zeros(a.shape[:-1] + (3,))
            rv[..., ax] = a[..., i]
            qi = batch.rotvec_to_quat(rv, degrees)
            if q is None:
                q = qi
            else:
                q = batch.quat_multiply(q, qi) if intrinsic else batch.quat_multiply(qi, q)
        assert q is not None
        return Rotation._raw(q)

    @staticmethod
    def from_mrp(mrp: npt.ArrayLike) -> Rotation:
        """From modified Rodrigues parameters ``p = â tan(θ/4)``, shape (..., 3)."""
        p = _f64(mrp)
        if p.ndim == 0 or p.shape[-1] != 3:
            raise ValueError(f"Expected `mrp` to have shape (..., 3), got {p.shape}")
        return Rotation._raw(batch.mrp_to_quat(p))

    @staticmethod
    def from_davenport(
        axes: npt.ArrayLike, order: str, angles: npt.ArrayLike, degrees: bool = False
    ) -> Rotation:
        """From Davenport angles: 1 to 3 rotations about arbitrary axes.

        Parameters
        ----------
        axes : array_like, shape (3,) or (..., k, 3), k in 1..3
            Rotation axes (normalised here); consecutive axes must be orthogonal.
        order : {'e', 'extrinsic', 'i', 'intrinsic'}
            Fixed (extrinsic) or rotating (intrinsic) axes.
        angles : array_like, shape (..., k)
        degrees : bool, default False

        Returns
        -------
        Rotation
        """
        extrinsic = _order(order)
        ax = _f64(axes)
        if ax.shape[-1:] != (3,):
            raise ValueError("Axes must be vectors of length 3.")
        ax = np.atleast_2d(ax)
        an = np.atleast_1d(_f64(angles))
        k = ax.shape[-2]
        if not 1 <= k <= 3:
            raise ValueError(f"Expected up to 3 axes, got {k}")
        ax = ax / np.linalg.norm(ax, axis=-1, keepdims=True)
        for i in range(k - 1):
            if np.any(np.abs(np.sum(ax[..., i, :] * ax[..., i + 1, :], axis=-1)) > 1e-7):
                raise ValueError("Consecutive axes must be orthogonal.")
        if degrees:
            an = an * (np.pi / 180.0)  # scipy's conversion, for the same rounding
        if not _broadcastable(ax.shape[:-1], an.shape) or k != an.shape[-1]:
            raise ValueError(
                f"Expected `angles` to match number of axes, got {an.shape} angles "
                f"and {ax.shape} axes."
            )
        q: Array = np.zeros(an.shape[:-1] + (4,))
        q[..., 3] = 1
        for i in range(k):
            qi = batch.rotvec_to_quat(an[..., i, None] * ax[..., i, :])
            q = batch.quat_multiply(qi, q) if extrinsic else batch.quat_multiply(q, qi)
        return Rotation._raw(q)

    @staticmethod
    def identity(num: int | None = None, *, shape: int | tuple[int, ...] | None = None) -> Rotation:
        """The identity rotation: single, ``num`` of them, or a stack of ``shape`` (an int or
        a tuple, as scipy; anything else raises scipy's ``ValueError``)."""
        if num is not None and shape is not None:
            raise ValueError("Only one of `num` or `shape` can be specified.")
        q = np.zeros(_stack_shape(num, shape) + (4,))
        q[..., 3] = 1
        return Rotation._raw(q)

    @staticmethod
    @_scipy_rng
    def random(
        num: int | None = None,
        rng: np.random.Generator | None = None,
        *,
        shape: int | tuple[int, ...] | None = None,
        random_state: Any = None,
    ) -> Rotation:
        """Uniformly random rotations: normalised Gaussian quaternions, as scipy, with
        scipy's seeding (the same numbers for the same seed): ``rng=`` goes through
        ``np.random.default_rng``; the legacy ``random_state=``, a positional second
        argument, or nothing at all, through ``RandomState`` (an int seeds a new one, None
        is NumPy's global state). ``shape`` is an int or a tuple, as scipy."""
        if num is not None and shape is not None:
            raise ValueError("Only one of `num` or `shape` can be specified.")
        g = rng
        assert g is not None  # set by _scipy_rng
        return Rotation(g.normal(size=_stack_shape(num, shape) + (4,)))

    @staticmethod
    def concatenate(rotations: Rotation | Iterable[Rotation]) -> Rotation:
        """Rotations joined into one stack (along the first axis)."""
        if isinstance(rotations, Rotation):
            return Rotation(rotations.as_quat(), normalize=False, copy=True)
        rs = list(rotations)
        if not all(isinstance(x, Rotation) for x in rs):
            raise TypeError("input must contain Rotation objects only")
        return Rotation._raw(np.concatenate([np.atleast_2d(x._q) for x in rs]))

    @staticmethod
    def align_vectors(
        a: npt.ArrayLike,
        b: npt.ArrayLike,
        weights: npt.ArrayLike | None = None,
        return_sensitivity: bool = False,
    ) -> tuple[Rotation, np.float64] | tuple[Rotation, np.float64, Array]:
        """The rotation ``R`` minimising ``Σ wᵢ |aᵢ − R bᵢ|²`` (Wahba's problem), as scipy.

        Solved in Rust by Kabsch's SVD method (``armillary_core::rotation::fit``): the
        same rotation, ``rssd`` and sensitivity matrix as scipy's Kabsch SVD, to rounding.
        As scipy, two cases are special:

        - one pair of vectors: the shortest arc taking ``b`` onto ``a``;
        - one infinite weight: that pair (the primary vectors) is aligned exactly, the
          others are fitted by the rotation about the primary vector ``a`` that best aligns
          them; the primary pair does not count in ``rssd``.

        Far-out magnitudes (largest ``|a|``, ``|b|`` component or finite weight outside
        [2⁻¹⁰⁰, 2¹⁰⁰]) are rescaled by powers of two before the kernel, so finite input
        gives the right rotation, ``rssd`` and sensitivity (the latter two overflowing to
        ``inf`` only where their values do), e.g. vectors of size 1e200 or weights 1e-300.
        Deviation: there scipy overflows or underflows (``LinAlgError``, NaN, precision
        loss, or "Cannot align zero length primary vectors" for tiny non-zero ones).

        Parameters
        ----------
        a : array_like, shape (3,) or (N, 3)
            The vectors in the target frame.
        b : array_like, shape (3,) or (N, 3)
            The same vectors in the source frame (``R b ≈ a``).
        weights : array_like, shape (N,), optional
            Non-negative; at most one may be ``inf``. Default: all 1.
        return_sensitivity : bool, default False
            Also return scipy's sensitivity matrix ``mean(w) / ζ · (κ I + B Bᵀ)`` (``B =
            Σ wᵢ aᵢ bᵢᵀ``, ``ζ``, ``κ`` from its singular values; scipy's Notes). Not defined
            for one pair or an infinite weight (``ValueError``, as scipy).

        Returns
        -------
        rotation : Rotation
            A single rotation.
        rssd : numpy.float64
            ``sqrt(Σ wᵢ |aᵢ − R bᵢ|²)`` at the optimum.
        sensitivity : ndarray, shape (3, 3)
            Only with ``return_sensitivity=True``.

        Raises
        ------
        ValueError
            Bad shapes, negative or several infinite weights, a zero primary vector, or
            ``return_sensitivity`` with one pair or an infinite weight (scipy's messages).
        numpy.linalg.LinAlgError
            A non-finite ``a``, ``b`` or NaN weight (scipy's SVD raises it there; on its
            infinite-weight path scipy returns NaN instead).

        Warns
        -----
        UserWarning
            "Optimal rotation is not uniquely or poorly defined …" (scipy's text and rule:
            signed singular values ``s₂ + s₃ < 1e-16 s₁``), e.g. for parallel vectors.
        """
        a0, b0 = _f64(a), _f64(b)
        a2, b2 = np.atleast_2d(a0), np.atleast_2d(b0)
        if a2.shape[-1] != 3:
            raise ValueError(f"Expected input `a` to have shape (3,) or (N, 3), got {a0.shape}")
        if b2.shape[-1] != 3:
            raise ValueError(f"Expected input `b` to have shape (3,) or (N, 3), got {b0.shape}")
        if a2.shape != b2.shape:
            raise ValueError(
                "Expected inputs `a` and `b` to have same shapes, got "
                f"{a0.shape} and {b0.shape} respectively."
            )
        if a2.ndim > 2:
            raise ValueError(
                "Expected inputs `a` and `b` to have shape (3,) or (N, 3), got "
                f"{a0.shape} and {b0.shape} respectively."
            )
        n = len(a2)
        if weights is None:
            w = np.ones(n)
        else:
            w = _f64(weights)
            if w.ndim != 1:
                raise ValueError(f"Expected `weights` to be 1 dimensional, got shape {w.shape}.")
            if (n > 1 or n == 1 and w.shape[0] != 1) and w.shape[0] != n:
                raise ValueError(
                    "Expected `weights` to have number of values equal to number of input "
                    f"vectors, got {w.shape[0]} values and {n} vectors."
                )
            if np.any(w < 0):
                raise ValueError("`weights` may not contain negative values")
        is_inf = np.array([True]) if n == 1 else np.isposinf(w)
        n_inf = int(np.sum(is_inf))
        if n_inf > 1:
            raise ValueError("Only one infinite weight is allowed")
        if n_inf == 1 and return_sensitivity:
            raise ValueError(
                "Cannot return sensitivity matrix with an infinite weight or one vector pair"
            )
        for x, name in ((a2, "a"), (b2, "b")):
            if not np.all(np.isfinite(x)):
                raise np.linalg.LinAlgError(f"`{name}` must hold finite numbers (no NaN or inf)")
        if np.any(np.isnan(w)):
            raise np.linalg.LinAlgError("`weights` must not contain NaN")
        a2, b2, w = (np.ascontiguousarray(x) for x in (a2, b2, w))
        # The kernel squares the products w a bᵀ: beyond ~1e±77 in |a|, |b| (or ~1e±150 in
        # w) they overflow or underflow. The fit is invariant under a common scaling of a
        # and b and under scaling of w, so far-out magnitudes are brought near 1 by powers
        # of two (exact); rssd and the sensitivity matrix are scaled back (× 2^(ea + ew/2),
        # × 2^(-2 ea); the latter does not depend on the scale of w).
        # one common factor (rssd needs it) chosen for the products a bᵀ: the geometric
        # mean of the two sides' sizes, so that a = 1e100 against b = 1e-100 is not scaled
        # (each side alone would underflow the other)
        ma, mb = (float(np.max(np.abs(x), initial=0.0)) for x in (a2, b2))
        ea = _pow2_rescale(np.sqrt(ma) * np.sqrt(mb))
        ew = _pow2_rescale(float(np.max(w, initial=0.0, where=np.isfinite(w))), even=True)
        if ea:
            a2, b2 = np.ldexp(a2, -ea), np.ldexp(b2, -ea)
        if ew:
            w = np.ldexp(w, -ew)
        if n_inf == 1:
            k = int(np.argmax(is_inf))
            if np.sqrt(a2[k] @ a2[k]) == 0 or np.sqrt(b2[k] @ b2[k]) == 0:
                raise ValueError("Cannot align zero length primary vectors")
            fit = _core.align_vectors_primary(a2, b2, w, k)
            return Rotation._raw(fit.quat), np.float64(np.ldexp(fit.rssd, ea + ew // 2))
        fit = _core.align_vectors(a2, b2, w)
        rssd = np.float64(np.ldexp(fit.rssd, ea + ew // 2))
        if fit.poorly_defined:
            warnings.warn(
                "Optimal rotation is not uniquely or poorly defined for the given sets of vectors.",
                UserWarning,
                stacklevel=2,
            )
        r = Rotation._raw(fit.quat)
        if return_sensitivity:
            assert fit.sensitivity is not None  # set by the unconstrained fit
            with np.errstate(over="ignore"):  # inf where the sensitivity itself is beyond range
                return r, rssd, np.ldexp(fit.sensitivity, -2 * ea)
        return r, rssd

    # ------------------------------------------------------------------ converters
    def as_quat(self, canonical: bool = False, *, scalar_first: bool = False) -> Array:
        """Unit quaternions, shape (4,) or (..., 4); ``canonical`` gives w ≥ 0."""
        q = batch.quat_canonical(self._q) if canonical else _array_api_boundary.result_copy(self._q)
        if scalar_first:
            q = np.roll(q, 1, axis=-1)
        return q

    def as_matrix(self) -> Array:
        """Rotation matrices, shape (3, 3) or (..., 3, 3)."""
        return batch.quat_to_matrix(self._q)

    def as_rotvec(self, degrees: bool = False) -> Array:
        """Rotation vectors (angle in [0, π]), shape (3,) or (..., 3)."""
        return batch.quat_to_rotvec(self._q, bool(degrees))

    def as_euler(
        self, seq: str, degrees: bool = False, *, suppress_warnings: bool = False
    ) -> Array:
        """Euler angles in a 3-axis sequence (scipy's ranges; third angle 0 at gimbal lock).

        Warns (``UserWarning``, scipy's text) when a middle angle is within 1e-7 rad of the
        lock (0 or π for proper Euler sequences, ±π/2 for Tait–Bryan), as scipy, unless
        ``suppress_warnings``; those rows get scipy's angles (third 0, the first carrying
        the combination the lock leaves determined).
        """
        _check_seq(seq, 3)
        degrees = bool(degrees)  # scipy's truthiness
        e = batch.quat_to_euler(self._q, seq, degrees)
        low, high = _near_lock(e, seq, degrees)
        lock = low | high
        if np.any(lock):
            if not suppress_warnings:
                warnings.warn(_GIMBAL_WARNING, UserWarning, stacklevel=2)
            e = _scipy_lock_angles(e, seq, degrees, low, lock)
        return e

    def as_davenport(
        self,
        axes: npt.ArrayLike,
        order: str,
        degrees: bool = False,
        *,
        suppress_warnings: bool = False,
    ) -> Array:
        """Davenport angles about three axes (consecutive ones orthogonal), as scipy.

        Computed in Rust by scipy's algorithm (the same branches and ranges; at gimbal lock,
        within 1e-7 rad, the third angle is 0 and a ``UserWarning`` is emitted unless
        ``suppress_warnings``).

        Deviation: consecutive axes whose dot product is ``≤ -1e-7`` (e.g. ``[1, 0, 0]``
        then ``[-1, -1e-3, 0]``) raise ``ValueError("Consecutive axes must be
        orthogonal.")``, as ``from_davenport`` does for them; scipy 1.17's ``as_davenport``
        tests ``dot >= 1e-7`` without the absolute value, accepts them and returns angles
        that do not reproduce the rotation.

        Parameters
        ----------
        axes : array_like, shape (3, 3) or (..., 3, 3)
            The axes as rows (normalised here).
        order : {'e', 'extrinsic', 'i', 'intrinsic'}
        degrees : bool, default False

        Returns
        -------
        ndarray, shape (3,) or (..., 3)
        """
        extrinsic = _order(order)
        ax = _f64(axes)
        if ax.ndim < 2 or ax.shape[-2] != 3:
            raise ValueError(f"Expected 3 axes, got {ax.shape}.")
        if ax.shape[-1] != 3:
            raise ValueError("Axes must be vectors of length 3.")
        q = np.atleast_2d(self._q)
        if not _broadcastable(ax.shape[:-2], q.shape[:-1]):
            raise ValueError(
                f"Expected `axes` to match number of rotations, got {ax.shape} axes "
                f"and {q.shape} rotations."
            )
        ax = ax / np.linalg.norm(ax, axis=-1, keepdims=True)
        d01 = np.sum(ax[..., 0, :] * ax[..., 1, :], axis=-1)
        d12 = np.sum(ax[..., 1, :] * ax[..., 2, :], axis=-1)
        if np.any((np.abs(d01) >= 1e-7) | (np.abs(d12) >= 1e-7)):  # scipy 1.17: no abs
            raise ValueError("Consecutive axes must be orthogonal.")
        shape = np.broadcast_shapes(ax.shape[:-2], q.shape[:-1])
        qb = np.ascontiguousarray(np.broadcast_to(q, shape + (4,))).reshape(-1, 4)
        axb: npt.NDArray[Any]
        if ax.ndim == 2:
            axb = np.ascontiguousarray(ax).reshape(9)
        else:
            axb = np.ascontiguousarray(np.broadcast_to(ax, shape + (3, 3))).reshape(-1, 9)
        out = np.empty((qb.shape[0], 4))
        _core.batch_quat_to_davenport(qb, axb, extrinsic, out)
        if not suppress_warnings and np.any(out[:, 3] != 0):
            warnings.warn(_GIMBAL_WARNING, UserWarning, stacklevel=2)
        angles = out[:, :3].reshape(shape + (3,))
        if degrees:
            angles = angles * (180.0 / np.pi)
        return angles[0] if self._single else angles

    def as_mrp(self) -> Array:
        """Modified Rodrigues parameters ``â tan(θ/4)`` (θ ≤ π), shape (..., 3)."""
        return batch.quat_to_mrp(self._q)

    # ------------------------------------------------------------------ algebra
    def apply(self, vectors: npt.ArrayLike, inverse: bool = False) -> Array:
        """Rotate vectors, shape (3,) or (..., 3), broadcast against the rotations."""
        v = _f64(vectors)
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected input of shape (..., 3), got {v.shape}.")
        q = batch.quat_conjugate(self._q) if inverse else self._q
        try:
            np.broadcast_shapes(q.shape[:-1], v.shape[:-1])
        except ValueError:
            nq = q.shape[0] if q.ndim == 2 else q.shape[:-1]
            nv = v.shape[0] if v.ndim == 2 else v.shape[:-1]
            raise ValueError(f"Cannot broadcast {nq} rotations to {nv} vectors.") from None
        return batch.quat_rotate(q, v)

    def __mul__(self, other: Any) -> Rotation:
        if not isinstance(other, Rotation):
            return NotImplemented
        try:
            np.broadcast_shapes(self._q.shape, other._q.shape)
        except ValueError:
            raise ValueError(
                f"Cannot broadcast {self._q.shape[:-1]} rotations in "
                f"first to {other._q.shape[:-1]} rotations in second object."
            ) from None
        q = batch.quat_normalize(batch.quat_multiply(self._q, other._q))
        return Rotation._raw(q)

    def __pow__(self, n: float, modulus: None = None) -> Rotation:
        """``self`` composed with itself ``n`` times: ``from_rotvec(n * as_rotvec())``."""
        if modulus is not None:
            raise NotImplementedError("modulus not supported")
        if isinstance(n, np.ndarray):  # scipy: a scalar array, or one of shape (1,)
            if n.shape == (1,):
                n = n[0]
            elif n.ndim != 0:
                raise ValueError("Array exponent must be a scalar")
        if n == 0:
            return Rotation.identity(shape=self._q.shape[:-1])
        if n == -1:
            return self.inv()
        if n == 1:
            return Rotation._raw(self._q.copy())
        return Rotation._raw(batch.rotvec_to_quat(n * self.as_rotvec()))

    def inv(self) -> Rotation:
        """The inverse rotations (conjugate quaternions)."""
        return Rotation._raw(batch.quat_conjugate(self._q))

    def magnitude(self) -> Any:
        """Rotation angles in [0, π] (radians), float or shape (...)."""
        a = batch.quat_magnitude(self._q)
        return np.float64(a) if self._single else a

    def approx_equal(
        self, other: Rotation, atol: float | None = None, degrees: bool = False
    ) -> Any:
        """Whether ``other`` is within ``atol`` (default 1e-8 rad) of these rotations.

        ``degrees`` (any truthy value, as scipy) takes ``atol`` in degrees; without
        ``atol`` it warns and uses 1e-8 rad, as scipy. Deviation: an ``other`` that is not a
        ``Rotation`` (e.g. a quaternion array) raises ``TypeError`` naming ``other``; scipy
        raises ``AttributeError``.
        """
        if not isinstance(other, Rotation):
            raise TypeError(f"`other` must be a Rotation, got {type(other).__name__}")
        if atol is None:
            if degrees:
                warnings.warn(
                    "atol must be set to use the degrees flag, defaulting to 1e-8 radians.",
                    UserWarning,
                    stacklevel=2,
                )
            atol = 1e-8
        elif degrees:
            atol = np.deg2rad(atol)
        p, q = self._q, other._q
        if not _broadcastable(p.shape, q.shape):
            # scipy's wording: lengths for two 1-D stacks, shapes otherwise
            first, second = (
                (p.shape[0], q.shape[0]) if p.ndim == q.ndim == 2 else (p.shape[:-1], q.shape[:-1])
            )
            raise ValueError(
                f"Expected broadcastable shapes in both rotations, got {first} rotations in "
                f"first and {second} rotations in second object."
            )
        d = (other * self.inv()).magnitude()
        if self._single and other._single and (self._xp_or_none() or other._xp_or_none()):
            return d < atol  # scipy's array-API path: 0-dimensional for two single rotations
        return np.atleast_1d(d < atol)  # scipy: an array, also for two single rotations

    def mean(
        self, weights: npt.ArrayLike | None = None, axis: int | tuple[int, ...] | None = None
    ) -> Rotation:
        """The chordal L2 mean (Markley's eigenvector method), as scipy.

        The eigenvector of the largest eigenvalue of ``Σ wᵢ qᵢ qᵢᵀ``, computed in Rust
        (4x4 Jacobi). ``axis`` (None: all; an int or a tuple of ints) selects the stack
        axes to average over; the others are kept. The sign of the result may differ from
        scipy's (the same rotation).

        ``weights`` must be non-negative and finite, with scipy's exception types: NaN or
        +∞ raise ``numpy.linalg.LinAlgError`` (a ``ValueError``, "`weights` must be
        finite"; scipy's eigensolver raises it there), a negative weight or −∞
        ``ValueError``, None ``TypeError``. All-zero weights give the identity, as scipy.
        """
        q = np.atleast_2d(self._q)
        if q.shape[0] == 0:
            raise ValueError("Mean of an empty rotation set is undefined.")
        all_axes = tuple(range(q.ndim - 1))
        axis = _mean_axes(axis, q.shape[:-1], "rotation")
        if weights is None:
            w = np.ones(q.shape[:-1])
        else:
            raw = weights if isinstance(weights, np.ndarray) else np.asarray(weights)
            if raw.dtype == object and any(x is None for x in raw.flat):
                # scipy's type (its `weights < 0` fails); float conversion would give NaN
                raise TypeError("`weights` must be numbers (got None)")
            w = _f64(raw)
            if np.any(w < 0):
                raise ValueError("`weights` must be non-negative.")
            if not _broadcastable(q.shape[:-1], w.shape):
                raise ValueError(
                    "Expected `weights` to be broadcastable to rotation shape, got shape "
                    f"{w.shape} for {q.shape[:-1]} rotations."
                )
            if not np.all(np.isfinite(w)):
                # scipy's type: its eigensolver raises LinAlgError (a ValueError) here
                raise np.linalg.LinAlgError("`weights` must be finite (got NaN or infinity)")
            w = np.broadcast_to(w, q.shape[:-1])
        keep = tuple(i for i in all_axes if i not in axis)
        kept_shape = tuple(q.shape[i] for i in keep)
        qm = np.moveaxis(q, keep + axis, all_axes)
        wm = np.moveaxis(w, keep + axis, all_axes)
        m = int(np.prod(kept_shape))
        qf = np.ascontiguousarray(qm).reshape(m * (qm.size // 4 // max(m, 1)), 4)
        wf = np.ascontiguousarray(wm, dtype=np.float64).reshape(-1)
        out = np.empty((m, 4))
        _core.batch_quat_mean(qf, wf, out)
        return Rotation._raw(out.reshape(kept_shape + (4,)))

    def reduce(
        self,
        left: Rotation | None = None,
        right: Rotation | None = None,
        return_indices: bool = False,
    ) -> Any:
        """``q = l * p * r`` of the smallest angle, ``l`` from ``left``, ``r`` from ``right``.

        As scipy: ``left``/``right`` default to the identity (typically rotation groups,
        :meth:`create_group`); with ``return_indices`` also returns the indices of the
        chosen ``l`` and ``r`` (None for an omitted side). The choice is scipy's: the largest
        ``|w|`` of ``l * p * r`` computed by scipy's formula (``|ls ps rs − ls pv·rv −
        ps lv·rv − rs lv·pv − (lv × pv)·rv|`` as its ``np.einsum`` terms, in its order), the
        first in ``(l, r)`` order among equal values, so that ties — which rotation groups
        make common (``c l p r c⁻¹`` has the angle of ``l p r``) — go the same way as
        scipy's for the same stored quaternions (tested: the same indices, and rotations
        to 1e-15). Quaternions that differ from scipy's in the last bit (``from_quat``
        normalises more accurately) can tip a tie the other way; both choices are then
        equally small. Stacks of any shape are reduced (scipy's takes only 1-D stacks).
        """
        if left is None and right is None:
            r = Rotation._raw(self._q.copy())
            return (r, None, None) if return_indices else r
        p = np.atleast_2d(self._q).reshape(-1, 4)
        ident = np.array([[0.0, 0.0, 0.0, 1.0]])
        lq = ident if left is None else np.atleast_2d(left._q).reshape(-1, 4)
        rq = ident if right is None else np.atleast_2d(right._q).reshape(-1, 4)
        ps, pv = p[:, 3], p[:, :3]
        ls, lv = lq[:, 3], lq[:, :3]
        rs, rv = rq[:, 3], rq[:, :3]
        qs = np.abs(
            np.einsum("i,j,k", ls, ps, rs)
            - np.einsum("i,jx,kx", ls, pv, rv)
            - np.einsum("ix,j,kx", lv, ps, rv)
            - np.einsum("ix,jx,k", lv, pv, rs)
            - np.einsum("xyz,ix,jy,kz", _LEVI_CIVITA, lv, pv, rv)
        )  # (L, P, R)
        best = np.argmax(np.moveaxis(qs, 1, 0).reshape(len(p), -1), axis=1)
        lb, rb = best // len(rq), best % len(rq)
        red = batch.quat_multiply(lq[lb], batch.quat_multiply(p, rq[rb]))
        if self._single:
            red = red[0]
        else:
            red = red.reshape(self._q.shape)
        r = Rotation._raw(red)
        if return_indices:
            return r, (lb if left is not None else None), (rb if right is not None else None)
        return r

    @classmethod
    def create_group(cls, group: str, axis: str = "Z") -> Rotation:
        """The rotation group ``'I'``, ``'O'``, ``'T'``, ``'Dn'`` or ``'Cn'`` (as scipy, the
        same elements in the same order; ``axis`` is the cyclic axis of C and D)."""
        return _create_group(group, axis)

    # ------------------------------------------------------------------ container
    @property
    def single(self) -> bool:
        """Whether this instance represents a single rotation."""
        return self._single

    @property
    def shape(self) -> tuple[int, ...]:
        """The shape of the stack of rotations (``()`` for a single one)."""
        return self._q.shape[:-1]

    def __len__(self) -> int:
        if self._single:
            raise TypeError("Single rotation has no len().")
        return int(self._q.shape[0])

    def __bool__(self) -> bool:
        return True

    def __getitem__(self, indexer: Any) -> Rotation:
        if self._single:
            raise TypeError("Single rotation is not subscriptable.")
        return Rotation._raw(np.array(self._q[indexer, ...]))

    def __setitem__(self, indexer: Any, value: Rotation) -> None:
        """Replaces the rotation(s) at ``indexer`` (in place), as scipy."""
        if self._single:
            raise TypeError("Single rotation is not subscriptable.")
        if not isinstance(value, Rotation):
            raise TypeError("value must be a Rotation object")
        if not self._q.flags.writeable:
            self._q = self._q.copy()
        self._q[indexer, ...] = value._q

    def __iter__(self) -> Iterator[Rotation]:
        if self._single:
            raise TypeError("Single rotation is not iterable.")
        xp = getattr(self, "_xp", None)
        for i in range(self._q.shape[0]):
            r = Rotation._raw(self._q[i].copy())
            r._xp = xp
            yield r

    def __repr__(self) -> str:
        m = f"{batch.quat_to_matrix(self._q)!r}".splitlines()
        m[1:] = [" " * 21 + line for line in m[1:]]
        return "Rotation.from_matrix(" + "\n".join(m) + ")"

    def __getstate__(self) -> tuple[Any, ...]:
        xp = _array_api_boundary.namespace_name(self)
        return (self._q, self._single) if xp is None else (self._q, self._single, xp)

    def __setstate__(self, state: tuple[Any, ...]) -> None:
        self._q = np.array(state[0], dtype=np.float64)
        self._single = bool(state[1])
        self._xp = _array_api_boundary.restore_namespace(state[2] if len(state) > 2 else None)


class Slerp:
    """Spherical linear interpolation of rotations at times, as scipy's ``Slerp``.

    Deviation: NaN or ±∞ in ``times`` (None becomes NaN) raise ``ValueError("times must
    be finite (got NaN or infinity)")`` here, as ``RotationSpline``; scipy accepts them,
    and calls then return NaN rotations in the segments they touch (or raise a "zero norm
    quaternions" error).

    Parameters
    ----------
    times : array_like, shape (N,)
        Strictly increasing, finite key times, N ≥ 2.
    rotations : Rotation
        N key rotations (a 1-dimensional stack).

    Examples
    --------
    >>> keys = Rotation.from_euler("y", [[0], [90]], degrees=True)
    >>> slerp = Slerp([0, 1], keys)
    >>> np.round(slerp([0.5]).as_euler("yxz", degrees=True), 6) + 0.0
    array([[45.,  0.,  0.]])
    """

    _xp: Any = None  # the array library of the arguments (_array_api_boundary)
    # scipy's public attributes, in that library
    times = _array_api_boundary.LibraryAttribute()
    timedelta = _array_api_boundary.LibraryAttribute()
    rotvecs = _array_api_boundary.LibraryAttribute()
    rotations = _array_api_boundary.LibraryAttribute()

    def __init__(self, times: npt.ArrayLike, rotations: Rotation) -> None:
        if not isinstance(rotations, Rotation):
            raise TypeError("`rotations` must be a `Rotation` instance.")
        if rotations.single or len(rotations) <= 1:
            raise ValueError("`rotations` must be a sequence of at least 2 rotations.")
        q = rotations.as_quat()
        if q.ndim > 2:
            raise ValueError("Rotations with more than 1 leading dimension are not supported.")
        t = _f64(times)
        if t.ndim != 1:
            raise ValueError(
                f"Expected times to be specified in a 1 dimensional array, got {t.ndim} dimensions."
            )
        if t.shape[0] != len(rotations):
            raise ValueError(
                "Expected number of rotations to be equal to number of timestamps "
                f"given, got {len(rotations)} rotations and {t.shape[0]} "
                "timestamps."
            )
        if not np.all(np.isfinite(t)):
            # RotationSpline's (the core's) wording; scipy accepts them and its rotations
            # come out NaN (or raise a misleading "zero norm" error)
            raise ValueError("times must be finite (got NaN or infinity)")
        self.times = t
        self.timedelta = np.diff(t)
        if np.any(self.timedelta <= 0):
            raise ValueError("Times must be in strictly increasing order.")
        self._q = q
        # scipy's public attributes: the segments' first rotations and rotation vectors
        self.rotations = rotations[:-1]
        self.rotvecs = (self.rotations.inv() * rotations[1:]).as_rotvec()

    def __call__(self, times: npt.ArrayLike) -> Rotation:
        """The interpolated rotations at ``times`` (a number or shape (M,))."""
        t = _f64(times)
        if t.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        single = t.ndim == 0
        t = np.atleast_1d(t)
        ind = np.searchsorted(self.times, t) - 1
        ind[t == self.times[0]] = 0
        if np.any((ind < 0) | (ind > len(self._q) - 2)):
            raise ValueError(
                f"Interpolation times must be within the range [{self.times[0]}, "
                f"{self.times[-1]}], both inclusive."
            )
        alpha = (t - self.times[ind]) / self.timedelta[ind]
        q = batch.quat_slerp(self._q[ind], self._q[ind + 1], alpha)
        return Rotation._raw(q[0] if single else q)


class RotationSpline:
    """Scipy's ``RotationSpline``: a C² spline through rotations at times.

    ``armillary.RotationSpline`` takes and returns :class:`Rotation` objects, as scipy's,
    and computes scipy's spline (cubic in the rotation vector of each segment, angular rates
    solved for C² continuity) with scipy's fixed-point iteration: at most ``MAX_ITER`` (10)
    steps to the relative tolerance ``TOL`` (1e-9), the last iterate kept when they do not
    converge, so results equal scipy's to rounding; a subclass may set both, as scipy's
    allows. How close "to rounding" is depends on the conditioning of ``times``: the
    largest quaternion difference measured is 4e-15 for time steps within a factor of 20
    of each other (50 random key sets), but it grows with the ratio of adjacent steps
    (three keys at times [0, δ, 1], 20 random key sets): 4e-13 for δ = 1e-3, 6e-10 for
    1e-6, 4e-7 for 1e-9 and 4e-4 for 1e-12 (both spline solves are then ill-conditioned;
    the rates and accelerations differ more). It wraps the core's spline,
    :class:`armillary.interpolation.QuatRotationSpline`, which takes and returns quaternion
    arrays and by default iterates to convergence instead. Deviation: where the iteration
    diverges (very large angle steps) scipy returns non-finite garbage and this raises
    ``ValueError``. ``interpolator`` is scipy's ``PPoly`` of the rotation vectors, built
    from the core's coefficients when first read; it needs scipy (armillary does not
    depend on it otherwise).

    Parameters
    ----------
    times : array_like, shape (N,)
        Strictly increasing key times, N ≥ 2.
    rotations : Rotation
        N key rotations (a 1-dimensional stack).

    Examples
    --------
    >>> keys = Rotation.from_euler("y", [[0], [90], [180]], degrees=True)
    >>> spline = RotationSpline([0, 1, 2], keys)
    >>> np.round(spline([1.0]).as_euler("yxz", degrees=True), 6) + 0.0
    array([[90.,  0.,  0.]])
    >>> spline([0.0, 0.5, 2.0]).as_quat().shape
    (3, 4)
    """

    MAX_ITER = 10
    TOL = 1e-9

    _xp: Any = None  # the array library of the arguments (_array_api_boundary)
    # scipy's public attributes, in that library
    times = _array_api_boundary.LibraryAttribute()
    rotations = _array_api_boundary.LibraryAttribute()

    def __init__(self, times: npt.ArrayLike, rotations: Rotation) -> None:
        if not isinstance(rotations, Rotation):
            raise TypeError("`rotations` must be a `Rotation` instance.")
        if rotations.single:
            raise ValueError("`rotations` must be a sequence of rotations.")
        q = rotations.as_quat()
        if q.ndim > 2:
            raise ValueError("Rotations with more than 1 leading dimension are not supported.")
        if len(rotations) == 1:
            raise ValueError("`rotations` must contain at least 2 rotations.")
        t = _f64(times)
        if t.ndim != 1:
            raise ValueError("`times` must be 1-dimensional.")
        if len(t) != len(rotations):
            raise ValueError(
                "Expected number of rotations to be equal to number of timestamps given, "
                f"got {len(rotations)} rotations and {len(t)} timestamps."
            )
        if np.any(np.diff(t) <= 0):
            raise ValueError("Values in `times` must be in a strictly increasing order.")
        self._spline = _core.QuatRotationSpline(
            t, q, max_iter=self.MAX_ITER, tol=self.TOL, converge=False
        )
        self.times = t
        self.rotations = rotations

    @functools.cached_property
    def interpolator(self) -> Any:
        """scipy's ``PPoly`` of each segment's rotation vector (the cubic relative to the
        segment's first key), as scipy's attribute, built on first read; requires scipy."""
        try:
            from scipy.interpolate import PPoly  # type: ignore[import-untyped]
        except ImportError as e:  # pragma: no cover - scipy is installed with the tests
            raise ImportError("RotationSpline.interpolator is a scipy PPoly: install scipy") from e
        c = self._spline.coefficients  # (segments, 3 powers, 3 components)
        coeff = np.zeros((4, c.shape[0], 3))
        coeff[:3] = c.transpose(1, 0, 2)
        return PPoly(coeff, self.times)

    def __call__(self, times: npt.ArrayLike, order: int = 0) -> Any:
        """The rotations (order 0), angular rates (1, rad/s) or accelerations (2) at ``times``.

        Parameters
        ----------
        times : float or array_like, shape (M,)
            Times (extrapolated outside the key times, as scipy).
        order : {0, 1, 2}, default 0
            Anything equal to one of them (``1.0``, ``True``, ``np.int64(2)``), as scipy.

        Returns
        -------
        Rotation, or ndarray of shape (3,) or (M, 3)
        """
        if order not in [0, 1, 2]:
            raise ValueError("`order` must be 0, 1 or 2.")
        order = [0, 1, 2].index(order)  # scipy's test is equality: 1.0 and True are 1
        t = _f64(times)
        if t.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        single = t.ndim == 0
        r = np.asarray(self._spline(np.atleast_1d(t), order), dtype=np.float64)
        if single:
            r = r[0]
        return Rotation._raw(r) if order == 0 else r


# Arrays of other libraries in, the same library out (scipy's array-API support).
_array_api_boundary.install(
    Rotation,
    [
        "__init__", "from_quat", "from_matrix", "from_rotvec", "from_euler", "from_mrp",
        "from_davenport", "concatenate", "align_vectors", "as_quat", "as_matrix", "as_rotvec",
        "as_euler", "as_davenport", "as_mrp", "apply", "__mul__", "__pow__", "inv",
        "magnitude", "approx_equal", "mean", "reduce", "__getitem__",
    ],
)  # fmt: skip
_array_api_boundary.install(Slerp, ["__init__", "__call__"])
_array_api_boundary.install(RotationSpline, ["__init__", "__call__"])


def __getattr__(name: str) -> Any:
    # scipy.spatial.transform's fourth class, in its own module (which imports Rotation
    # from here): ``from armillary.scipy_transform import RigidTransform`` works too
    if name == "RigidTransform":
        from armillary.rigid_transform import RigidTransform

        return RigidTransform
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
