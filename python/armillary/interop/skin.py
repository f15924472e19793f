"""Skins: linear blend skinning of mesh vertices by joint matrices (the core's kernel).

glTF 2.0 specification §3.7.3 "Skins": a skin's joint ``j`` has the joint matrix
``world[j] · inverse_bind[j]`` (§3.7.3.1), and a vertex ``v`` with joint indices ``J_k``
and weights ``w_k`` (``JOINTS_0`` / ``WEIGHTS_0``, §3.7.3.3) is drawn at
``Σ_k w_k · jointMatrix[J_k] · (v, 1)``. The arithmetic is the Rust core's
(``armillary_core::skeleton::skinning``), over many vertices in float32 or float64, without
the GIL and across threads for large meshes; this module checks and prepares the arrays,
naming the argument in every error.

Examples
--------
>>> import numpy as np
>>> from armillary.interop import skin
>>> m = np.stack([np.eye(4), np.eye(4)])
>>> m[1, :3, 3] = (0, 2, 0)                  # joint 1 moved 2 up
>>> skin.linear_blend_skinning(m, [[1.0, 0, 0]], [[0, 1]], [[0.5, 0.5]])
array([[1., 1., 0.]])
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from armillary import _core

__all__ = ["joint_matrices", "linear_blend_skinning", "normalise_weights"]


def _floats(x: npt.ArrayLike, arg: str, dtype: Any, check: bool = True) -> npt.NDArray[Any]:
    try:
        a = np.ascontiguousarray(x, dtype=dtype)
    except (TypeError, ValueError):
        raise ValueError(f"{arg} must be an array of numbers") from None
    if check and not np.isfinite(a).all():  # (the kernel checks its own arguments)
        raise ValueError(f"{arg} must be finite (got NaN or infinity)")
    return a


def joint_matrices(world: npt.ArrayLike, inverse_bind: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """The joint matrices of a skin, ``world[j] · inverse_bind[j]`` (glTF 2.0 §3.7.3.1).

    Parameters
    ----------
    world : array_like, shape (J, 4, 4)
        The joints' world matrices (rows), in the frame the skinned positions are wanted in.
    inverse_bind : array_like, shape (J, 4, 4)
        The skin's inverse bind matrices (rows).

    Returns
    -------
    ndarray, shape (J, 4, 4), float64

    Examples
    --------
    >>> import numpy as np
    >>> from armillary.interop import skin
    >>> world = np.stack([np.eye(4), np.eye(4)]); world[1, :3, 3] = (0, 3, 0)
    >>> inverse_bind = np.stack([np.eye(4), np.eye(4)]); inverse_bind[1, :3, 3] = (0, -1, 0)
    >>> skin.joint_matrices(world, inverse_bind)[1, :3, 3]   # bound at y=1, now at y=3
    array([0., 2., 0.])
    """
    w = _floats(world, "world", np.float64)
    b = _floats(inverse_bind, "inverse_bind", np.float64)
    out: npt.NDArray[np.float64] = _core.skin_joint_matrices(w, b)
    return out


def normalise_weights(
    weights: npt.ArrayLike, tolerance: float = 2e-3
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.intp]]:
    """Weights scaled to sum to one per vertex, and the vertices that needed it.

    glTF 2.0 §3.7.3.3: the weights of a vertex must be non-negative and sum to one (within
    what their storage can hold). Readers normalise what does not.

    Parameters
    ----------
    weights : array_like, shape (N, K)
    tolerance : float
        Sums within ``tolerance`` of one are left as they are.

    Returns
    -------
    weights : ndarray, shape (N, K), float64
    fixed : ndarray of int
        The indices of the vertices whose weights were rescaled.

    Raises
    ------
    ValueError
        Negative weights, or a vertex whose weights are all zero.

    Examples
    --------
    >>> from armillary.interop import skin
    >>> weights, fixed = skin.normalise_weights([[0.5, 0.5], [2.0, 2.0]])
    >>> weights, fixed
    (array([[0.5, 0.5],
           [0.5, 0.5]]), array([1]))
    """
    w = _floats(weights, "weights", np.float64)
    if w.ndim != 2:
        raise ValueError(f"weights must have shape (N, K), got {w.shape}")
    if (w < 0).any():
        raise ValueError(f"weights must be >= 0: vertex {int(np.argwhere(w < 0)[0, 0])}")
    s = w.sum(axis=1)
    zero = np.flatnonzero(s == 0)
    if zero.size:
        raise ValueError(f"weights: vertex {int(zero[0])} has no weight on any joint")
    fixed = np.flatnonzero(np.abs(s - 1.0) > tolerance)
    if fixed.size:
        w = w.copy()
        w[fixed] /= s[fixed, None]
    return w, fixed


def linear_blend_skinning(
    joint_matrices: npt.ArrayLike,
    positions: npt.ArrayLike,
    joints: npt.ArrayLike,
    weights: npt.ArrayLike,
    *,
    dtype: Any = None,
) -> npt.NDArray[np.floating[Any]]:
    """Skinned vertex positions ``Σ_k weights[:, k] · joint_matrices[joints[:, k]] · (v, 1)``.

    Parameters
    ----------
    joint_matrices : array_like, shape (J, 4, 4)
        The skin's joint matrices (rows), e.g. :func:`joint_matrices`.
    positions : array_like, shape (N, 3)
        Bind-pose vertex positions.
    joints : array_like of int, shape (N, K)
        Joint indices of each vertex's influences, ``0 <= joints < J``.
    weights : array_like, shape (N, K)
        Their weights (used as given: see :func:`normalise_weights`).
    dtype : {None, numpy.float32, numpy.float64}
        The arithmetic's float type; by default float32 when ``positions`` is a float32
        array, else float64.

    Returns
    -------
    ndarray, shape (N, 3), of ``dtype``

    Raises
    ------
    ValueError
        Wrong shapes, non-finite numbers, joint indices out of range (naming the vertex).

    Examples
    --------
    >>> import numpy as np
    >>> from armillary.interop import skin
    >>> m = np.stack([np.eye(4), np.eye(4)]); m[1, :3, 3] = (0, 2, 0)   # joint 1 moved 2 up
    >>> v = np.array([[1.0, 0, 0], [0, 1.0, 0]], dtype=np.float32)
    >>> skin.linear_blend_skinning(m, v, [[0, 1], [1, 0]], [[1.0, 0], [0.5, 0.5]])
    array([[1., 0., 0.],
           [0., 2., 0.]], dtype=float32)
    """
    if dtype is None:
        dtype = np.float32 if getattr(positions, "dtype", None) == np.float32 else np.float64
    dtype = np.dtype(dtype)
    if dtype not in (np.float32, np.float64):
        raise ValueError(f"dtype must be float32 or float64, got {dtype}")
    # finiteness and the joints' range are checked by the kernel, naming the argument
    m = _floats(joint_matrices, "joint_matrices", dtype, check=False)
    p = _floats(positions, "positions", dtype, check=False)
    w = _floats(weights, "weights", dtype, check=False)
    j = np.asarray(joints)
    if m.ndim != 3 or m.shape[1:] != (4, 4):
        raise ValueError(f"joint_matrices must have shape (J, 4, 4), got {m.shape}")
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError(f"positions must have shape (N, 3), got {p.shape}")
    if j.ndim != 2 or j.shape[0] != p.shape[0]:
        raise ValueError(f"joints must have shape (N, K) with N = {p.shape[0]}, got {j.shape}")
    if w.shape != j.shape:
        raise ValueError(f"weights must have the joints' shape {j.shape}, got {w.shape}")
    if j.size and not np.issubdtype(j.dtype, np.integer):
        if not np.issubdtype(j.dtype, np.floating) or np.any(j != np.round(j)):
            raise ValueError("joints must be integer joint indices")
    if j.dtype != np.uint32 and j.size and (j.min() < 0 or j.max() >= len(m)):
        bad = int(np.argwhere((j < 0) | (j >= len(m)))[0, 0])
        raise ValueError(
            f"joints: vertex {bad} uses joint {int(j[bad][(j[bad] < 0) | (j[bad] >= len(m))][0])}"
            f", but the skin has {len(m)} joints"
        )
    ju = np.ascontiguousarray(j, dtype=np.uint32)
    out: npt.NDArray[np.floating[Any]] = _core.linear_blend_skinning(m, p, ju, w)
    return out
