"""``RigidTransform``: a drop-in for scipy's ``scipy.spatial.transform.RigidTransform``.

Rigid motions of 3-D space (SE(3): a rotation, then a translation), single or in stacks of
any shape, with scipy's constructors, converters, operators, shapes, exception types and
messages. Code written for scipy ≥ 1.16 runs unchanged after
``from armillary import RigidTransform``. Like scipy's, an instance holds float64 4x4
matrices ``[[R, t], [0, 0, 0, 1]]`` (column vectors: ``T p = R p + t``), and ``a * b``
applies ``b`` first.

The math runs in Rust (``armillary.batch``: :func:`~armillary.batch.exp_coords_to_matrix`,
:func:`~armillary.batch.matrix_to_exp_coords`, :func:`~armillary.batch.dual_quat_to_matrix`,
:func:`~armillary.batch.matrix_to_dual_quat`, :func:`~armillary.batch.matrix_multiply`,
:func:`~armillary.batch.rigid_inverse`, and :class:`~armillary.Rotation`'s kernels); this
module checks arguments and arranges arrays.

- **Exponential coordinates** ``(ω, v)``: ``ω`` the rotation vector, ``v`` the twist's
  translational part, ``T = exp(ω, v)`` with translation ``V(ω) v`` (the SO(3) left
  Jacobian, with small-angle series below 1e-3 rad; ``armillary_core::rotation::se3``).
- **Dual quaternions** ``(real, dual)``, 8 numbers, scalar last in each part unless
  ``scalar_first``: ``real`` the rotation's quaternion, ``dual = ½ t real``
  (``armillary_core::rotation::dual_quat``). ``from_dual_quat`` normalises as scipy (a zero
  real part is the identity rotation).
- ``T ** n`` is ``exp(n log T)``: screw linear interpolation, a constant screw axis from
  ``T ** 0`` (the identity) to ``T ** 1 = T``.

Deviations from scipy (docs/scipy-compatibility.md): none known on NumPy input. Arrays of
other array-API namespaces are converted with ``numpy.asarray``.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import Any

import numpy as np
import numpy.typing as npt

from armillary import _array_api_boundary, batch
from armillary.scipy_transform import Rotation, _mean_axes

__all__ = ["RigidTransform"]

Array = npt.NDArray[np.floating[Any]]  # float64 in practice; batch is typed for both widths


def _f64(x: Any) -> np.ndarray:
    """As scipy's NumPy path: every input as float64."""
    return np.asarray(x, dtype=np.float64)


def _embed(r: np.ndarray, t: np.ndarray | None = None) -> Array:
    """The 4x4 matrices ``[[r, t], [0, 1]]`` of 3x3 blocks ``r`` (and translations ``t``)."""
    m = np.zeros(r.shape[:-2] + (4, 4))
    m[..., :3, :3] = r
    if t is not None:
        m[..., :3, 3] = t
    m[..., 3, 3] = 1.0
    return m


def _last_row_error(m: np.ndarray) -> None:
    """scipy's ``ValueError`` for the first matrix whose last row is not exactly
    ``[0, 0, 0, 1]`` (its cython wording for a single matrix or a 1-D stack, its array-API
    wording, with the index tuple, for more dimensions)."""
    ok = np.all(m[..., 3, :] == np.array([0.0, 0.0, 0.0, 1.0]), axis=-1)
    if np.all(ok):
        return
    if m.ndim <= 3:
        i = 0 if m.ndim == 2 else int(np.argmin(ok))
        vals = m[3] if m.ndim == 2 else m[i, 3]
        raise ValueError(
            f"Expected last row of transformation matrix {i} to be exactly [0, 0, 0, 1], "
            f"got {vals}."
        )
    idx = tuple(int(i[0]) for i in np.nonzero(~ok))
    vals = m[idx][3]
    raise ValueError(
        f"Expected last row of transformation matrix {idx} to be exactly [0, 0, 0, 1], got {vals}"
    )


def _orthogonalized(m: np.ndarray) -> Array:
    """``m`` with each rotation block replaced by the nearest rotation, as scipy's
    ``from_matrix(normalize=True)``: through ``Rotation.from_matrix`` (its determinant
    check and message) and back."""
    out = np.array(m, dtype=np.float64, copy=True)
    if out.size:
        out[..., :3, :3] = Rotation.from_matrix(out[..., :3, :3]).as_matrix()
    return out


class RigidTransform:
    """Rigid transformations in 3 dimensions; the same interface as scipy's
    ``RigidTransform``.

    Build one with the ``from_*`` constructors; ``RigidTransform(matrix, normalize=True,
    copy=True)`` takes 4x4 matrices as scipy's (``normalize`` checks the last row and
    orthogonalises the rotation block).

    Examples
    --------
    >>> from armillary.scipy_transform import Rotation, _mean_axes
    >>> tf = RigidTransform.from_components([1, 2, 3], Rotation.from_euler("y", 90, degrees=True))
    >>> np.round(tf.apply([0, 0, 1]), 6) + 0.0
    array([2., 2., 3.])
    >>> np.round(tf.as_matrix()[:3, 3], 6) + 0.0
    array([1., 2., 3.])
    >>> np.round(tf.inv().apply(tf.apply([5, 6, 7])), 6) + 0.0
    array([5., 6., 7.])
    """

    # _xp: the array library of the arrays it was made from (None: NumPy), whose arrays its
    # methods return (_array_api_boundary)
    __slots__ = ("_m", "_single", "_xp", "__weakref__")

    def __init__(self, matrix: npt.ArrayLike, normalize: bool = True, copy: bool = True) -> None:
        m = matrix if isinstance(matrix, np.ndarray) and matrix.dtype == np.float64 else None
        if m is None:
            m = _f64(matrix)
            copy = False  # already a new array
        if m.ndim < 2 or m.shape[-2:] != (4, 4):
            raise ValueError(f"Expected `matrix` to have shape (..., 4, 4), got {m.shape}.")
        if normalize:
            _last_row_error(m)
            m = _orthogonalized(m)
        elif copy:
            m = m.copy()
        self._m: Array = m
        self._single = m.ndim == 2
        self._xp: Any = None

    @property
    def _matrix(self) -> Any:
        """The 4x4 matrices as scipy's ``RigidTransform`` holds them: in the array library
        the transform was made from (scipy's own tests look at this attribute)."""
        xp = getattr(self, "_xp", None)
        if xp is None or not _array_api_boundary.outside():
            return self._m
        return _array_api_boundary.to_library(self._m, xp)

    @classmethod
    def _raw(cls, m: np.ndarray) -> RigidTransform:
        tf = cls.__new__(cls)
        tf._m = m
        tf._single = m.ndim == 2
        tf._xp = None
        return tf

    # ------------------------------------------------------------------ constructors
    @staticmethod
    def from_matrix(matrix: npt.ArrayLike) -> RigidTransform:
        """From 4x4 matrices, shape (4, 4) or (..., 4, 4).

        As scipy: the last row must be exactly ``[0, 0, 0, 1]`` (``ValueError`` naming the
        matrix); the rotation block is replaced by its nearest rotation (as
        ``Rotation.from_matrix``: a determinant ≤ 0 raises ``ValueError``).
        """
        return RigidTransform(matrix, normalize=True, copy=True)

    @staticmethod
    def from_rotation(rotation: Rotation) -> RigidTransform:
        """Pure rotations (zero translation) from a :class:`Rotation`."""
        if not isinstance(rotation, Rotation):
            raise TypeError(
                f"Expected `rotation` to be a `Rotation` instance, got {type(rotation)}."
            )
        return RigidTransform._raw(_embed(rotation.as_matrix()))

    @staticmethod
    def from_translation(translation: npt.ArrayLike) -> RigidTransform:
        """Pure translations, shape (3,) or (..., 3)."""
        t = _f64(translation)
        if t.ndim == 0 or t.shape[-1] != 3:
            raise ValueError(f"Expected `translation` to have shape (..., 3), got {t.shape}.")
        return RigidTransform._raw(_embed(np.broadcast_to(np.eye(3), t.shape[:-1] + (3, 3)), t))

    @staticmethod
    def from_components(translation: npt.ArrayLike, rotation: Rotation) -> RigidTransform:
        """The rotation, then the translation: ``from_translation(t) * from_rotation(r)``,
        which is ``[[R, t], [0, 1]]`` (built as that, without the product)."""
        t = _f64(translation)
        if t.ndim == 0 or t.shape[-1] != 3:
            raise ValueError(f"Expected `translation` to have shape (..., 3), got {t.shape}.")
        if not isinstance(rotation, Rotation):
            raise TypeError(
                f"Expected `rotation` to be a `Rotation` instance, got {type(rotation)}."
            )
        q = rotation._q  # its unit quaternions (as_quat() would copy them)
        try:
            np.broadcast_shapes(t.shape[:-1], q.shape[:-1])
        except ValueError:
            ts = t.shape[:-1] if t.ndim > 1 else (1,)
            rs = q.shape[:-1] if q.ndim > 1 else (1,)
            raise ValueError(
                f"Cannot broadcast {ts} transforms in first to {rs} transforms in second object."
            ) from None
        # one pass in the kernel, R the bits of rotation.as_matrix()
        return RigidTransform._raw(batch.components_to_matrix(t, q))

    @staticmethod
    def from_exp_coords(exp_coords: npt.ArrayLike) -> RigidTransform:
        """From exponential coordinates ``(ω, v)``, shape (6,) or (..., 6) (module docs)."""
        e = _f64(exp_coords)
        if e.ndim == 0 or e.shape[-1] != 6:
            raise ValueError(f"Expected `exp_coords` to have shape (..., 6), got {e.shape}.")
        return RigidTransform._raw(batch.exp_coords_to_matrix(e))

    @staticmethod
    def from_dual_quat(dual_quat: npt.ArrayLike, *, scalar_first: bool = False) -> RigidTransform:
        """From dual quaternions, shape (8,) or (..., 8), normalised as scipy's."""
        d = _f64(dual_quat)
        if d.ndim == 0 or d.shape[-1] != 8:
            raise ValueError(f"Expected `dual_quat` to have shape (8,), or (N, 8), got {d.shape}.")
        if scalar_first:
            d = np.concatenate(
                [np.roll(d[..., :4], -1, axis=-1), np.roll(d[..., 4:], -1, axis=-1)], axis=-1
            )
        return RigidTransform._raw(batch.dual_quat_to_matrix(d))

    @staticmethod
    def identity(
        num: int | None = None, *, shape: int | tuple[int, ...] | None = None
    ) -> RigidTransform:
        """The identity: single, ``num`` of them, or a stack of ``shape`` (as scipy)."""
        if num is not None and shape is not None:
            raise ValueError("Only one of `num` and `shape` can be specified.")
        if num is None and shape is None:
            shape = ()
        elif num is not None:
            shape = (num,)
        elif isinstance(shape, int):
            shape = (shape,)
        elif not isinstance(shape, tuple):
            raise ValueError("`shape` must be an int or a tuple of ints or None.")
        return RigidTransform._raw(np.tile(np.eye(4), shape + (1, 1)))

    @staticmethod
    def concatenate(transforms: RigidTransform | Iterable[RigidTransform]) -> RigidTransform:
        """Transforms joined into one stack (along the first axis)."""
        if isinstance(transforms, RigidTransform):
            return RigidTransform._raw(transforms.as_matrix())
        ts = list(transforms)
        if not all(isinstance(x, RigidTransform) for x in ts):
            raise TypeError("input must contain RigidTransform objects only")
        return RigidTransform._raw(np.concatenate([x._stack() for x in ts]))

    # ------------------------------------------------------------------ converters
    def _stack(self) -> Array:
        return self._m[None] if self._single else self._m

    def as_matrix(self) -> Array:
        """The 4x4 matrices, shape (4, 4) or (..., 4, 4) (a copy)."""
        return _array_api_boundary.result_copy(self._m)

    def as_components(self) -> tuple[Array, Rotation]:
        """``(translation, rotation)``: the translations (..., 3) and a :class:`Rotation`."""
        return self.translation, self.rotation

    def as_exp_coords(self) -> Array:
        """Exponential coordinates ``(ω, v)``, shape (6,) or (..., 6) (``|ω| ≤ π``)."""
        return batch.matrix_to_exp_coords(self._m)

    def as_dual_quat(self, *, scalar_first: bool = False) -> Array:
        """Unit dual quaternions, shape (8,) or (..., 8); the real part has scipy's sign
        (Shoemake's pivot component positive)."""
        d = batch.matrix_to_dual_quat(self._m)
        if scalar_first:
            d = np.concatenate(
                [np.roll(d[..., :4], 1, axis=-1), np.roll(d[..., 4:], 1, axis=-1)], axis=-1
            )
        return d

    @property
    def rotation(self) -> Rotation:
        """The rotations, as a :class:`Rotation`."""
        return Rotation.from_matrix(self._m[..., :3, :3])

    @property
    def translation(self) -> Array:
        """The translations, shape (3,) or (..., 3) (a copy)."""
        return _array_api_boundary.result_copy(self._m[..., :3, 3])

    # ------------------------------------------------------------------ algebra
    def apply(self, vector: npt.ArrayLike, inverse: bool = False) -> Array:
        """``R v + t`` for points ``vector`` (3,) or (..., 3), broadcast against the
        transforms; ``inverse`` applies the inverse transforms."""
        v = _f64(vector)
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected vector to have shape (N, 3), or (3,), got {v.shape}.")
        m = self.inv()._m if inverse else self._m
        try:
            np.broadcast_shapes(m.shape[:-2], v.shape[:-1])
        except ValueError:
            raise ValueError(
                "operands could not be broadcast together with shapes "
                f"{m.shape[:-2]} transforms and {v.shape[:-1]} vectors"
            ) from None
        return batch.transform_points(m, v)

    def __mul__(self, other: Any) -> RigidTransform:
        """The composition ``self * other``: ``other`` first, then ``self``."""
        if not isinstance(other, RigidTransform):
            return NotImplemented
        a, b = self._stack(), other._stack()
        try:
            np.broadcast_shapes(a.shape, b.shape)
        except ValueError:
            raise ValueError(
                f"Cannot broadcast {a.shape[:-2]} transforms in first to {b.shape[:-2]} "
                "transforms in second object."
            ) from None
        m = batch.matrix_multiply(a, b)
        if self._single and other._single:
            m = m[0]
        return RigidTransform._raw(_orthogonalized(m))

    def __pow__(self, n: float, modulus: None = None) -> RigidTransform:
        """``self`` composed with itself ``n`` times, any real ``n``: ``exp(n log T)``, the
        screw motion about the same axis scaled by ``n``."""
        if modulus is not None:
            raise NotImplementedError("modulus not supported")
        if isinstance(n, np.ndarray):
            if n.shape == (1,):
                n = n[0]
            elif n.ndim != 0:
                raise ValueError("Array exponent must be a scalar")
        if n == 0:
            return RigidTransform.identity(shape=self._m.shape[:-2])
        if n == -1:
            return self.inv()
        if n == 1:
            return RigidTransform._raw(self._m.copy())
        e = batch.matrix_to_exp_coords(self._m)
        return RigidTransform._raw(batch.exp_coords_to_matrix(float(n) * e))

    def inv(self) -> RigidTransform:
        """The inverse transforms ``[Rᵀ, −Rᵀ t; 0, 1]``."""
        return RigidTransform._raw(batch.rigid_inverse(self._m))

    def mean(
        self, weights: npt.ArrayLike | None = None, axis: int | tuple[int, ...] | None = None
    ) -> RigidTransform:
        """The mean: the chordal mean of the rotations (``Rotation.mean``) and the weighted
        mean of the translations, over ``axis`` (None: all), as scipy."""
        m = self._stack()
        if m.shape[0] == 0:
            raise ValueError("Mean of an empty rotation set is undefined.")
        axis = _mean_axes(axis, m.shape[:-2], "transform")
        t = m[..., :3, 3]
        r = Rotation.from_matrix(m[..., :3, :3])
        if weights is None:
            r_mean = r.mean(axis=axis)
            t_mean = np.mean(t, axis=axis)
        else:
            w = _f64(weights)
            if np.any(w < 0):
                raise ValueError("`weights` must be non-negative.")
            if w.shape != m.shape[:-2]:
                if w.ndim == 1 and m.ndim == 3:
                    raise ValueError(
                        "Expected `weights` to have number of values equal to number of "
                        f"transforms, got {w.shape[0]} values and {m.shape[0]} transforms."
                    )
                raise ValueError(
                    f"Expected `weights` to match transform shape, got shape {w.shape} "
                    f"for {m.shape[:-2]} transformations."
                )
            r_mean = r.mean(weights=w, axis=axis)
            t_mean = np.sum(t * w[..., None], axis=axis) / np.sum(w[..., None], axis=axis)
        return RigidTransform._raw(_embed(r_mean.as_matrix(), t_mean))

    # ------------------------------------------------------------------ container
    @property
    def single(self) -> bool:
        """Whether this instance represents a single transform."""
        return self._single

    @property
    def shape(self) -> tuple[int, ...]:
        """The shape of the stack (``()`` for a single transform)."""
        return tuple(self._m.shape[:-2])

    def __len__(self) -> int:
        if self._single:
            raise TypeError("Single transform has no len")
        return int(self._m.shape[0])

    def __bool__(self) -> bool:
        return True

    def __getitem__(self, indexer: Any) -> RigidTransform:
        if self._single:
            raise TypeError("Single transform is not subscriptable.")
        if indexer is Ellipsis:
            return RigidTransform._raw(self._m.copy())
        return RigidTransform._raw(np.array(self._m[indexer, ...]))

    def __setitem__(self, indexer: Any, value: RigidTransform) -> None:
        """Replaces the transform(s) at ``indexer`` (in place), as scipy."""
        if self._single:
            raise TypeError("Single transform is not subscriptable.")
        if not isinstance(value, RigidTransform):
            raise TypeError("value must be a RigidTransform object")
        if not self._m.flags.writeable:
            self._m = self._m.copy()
        if indexer is Ellipsis:
            self._m[...] = value._m
        else:
            self._m[indexer, ...] = value._m

    def __iter__(self) -> Iterator[RigidTransform]:
        if self._single:
            raise TypeError("Single transform is not iterable.")
        xp = getattr(self, "_xp", None)
        for i in range(self._m.shape[0]):
            tf = RigidTransform._raw(self._m[i].copy())
            tf._xp = xp
            yield tf

    def __repr__(self) -> str:
        m = f"{self._m!r}".splitlines()
        m[1:] = [" " * 27 + line for line in m[1:]]
        return "RigidTransform.from_matrix(" + "\n".join(m) + ")"

    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]:
        xp = _array_api_boundary.namespace_name(self)
        if xp is None:
            return (RigidTransform.from_matrix, (self._m,))
        return (_unpickle, (self._m, xp))


def _unpickle(m: Array, xp: str) -> RigidTransform:
    """A pickled transform of the array library named ``xp``."""
    tf = RigidTransform.from_matrix(m)
    tf._xp = _array_api_boundary.restore_namespace(xp)
    return tf


# Arrays of other libraries in, the same library out (scipy's array-API support).
_array_api_boundary.install(
    RigidTransform,
    [
        "__init__", "from_matrix", "from_rotation", "from_translation", "from_components",
        "from_exp_coords", "from_dual_quat", "concatenate", "as_matrix", "as_components",
        "as_exp_coords", "as_dual_quat", "rotation", "translation", "apply", "__mul__",
        "__pow__", "inv", "mean", "__getitem__",
    ],
)  # fmt: skip
