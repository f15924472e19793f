"""Morph targets (blend shapes): vertex attributes displaced by weighted deltas.

glTF 2.0 specification §3.7.2.2 "Morph Targets": a primitive's ``targets`` hold, per
target ``i``, displacements ``Δᵢ`` of ``POSITION``, ``NORMAL`` and ``TANGENT`` (the
tangent's xyz); the morphed attribute is ``base + Σᵢ wᵢ · Δᵢ`` with the weights of the node
(``node.weights``), else of the mesh (``mesh.weights``), else zero, or those an animation
channel with path ``"weights"`` samples. Morphing comes before skinning (§3.7.3.3: the
skin deforms the morphed positions).

The arithmetic is one matrix-vector product per attribute, ``(T) · (T, N·3)``, which
NumPy hands to BLAS (memory-bound: each delta is read once); a Rust kernel would read the
same bytes at the same speed, so this I/O-side step stays in NumPy, like the readers.
Skinning, which has per-vertex matrix work, is the core's
(:mod:`armillary.interop.skin`).

Examples
--------
>>> import numpy as np
>>> from armillary.interop import morph
>>> base = np.zeros((2, 3))
>>> deltas = np.array([[[1.0, 0, 0], [0, 0, 0]],      # target 0 moves vertex 0 along +x
...                    [[0, 0, 0], [0, 2.0, 0]]])     # target 1 moves vertex 1 along +y
>>> morph.apply(base, deltas, [0.5, 0.25])
array([[0.5, 0. , 0. ],
       [0. , 0.5, 0. ]])
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

__all__ = ["MorphTargets", "apply"]


def _floats(x: Any, arg: str) -> npt.NDArray[np.float64]:
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{arg} must be an array of numbers") from None
    if not np.isfinite(a).all():
        raise ValueError(f"{arg} must be finite (got NaN or infinity)")
    return a


def apply(
    base: npt.ArrayLike, deltas: npt.ArrayLike, weights: npt.ArrayLike
) -> npt.NDArray[np.float64]:
    """The morphed attribute ``base + Σᵢ weights[..., i] · deltas[i]`` (glTF 2.0 §3.7.2.2).

    Parameters
    ----------
    base : array_like, shape (N, k)
        The attribute without morphing (positions, normals, tangents' xyz).
    deltas : array_like, shape (T, N, k)
        The ``T`` targets' displacements of it.
    weights : array_like, shape (T,) or (F, T)
        The targets' weights, or ``F`` sets of them (e.g. the frames of an animation).

    Returns
    -------
    ndarray, shape (N, k), or (F, N, k) for weights (F, T); float64

    Raises
    ------
    ValueError
        Shapes that do not fit (naming the argument), non-finite numbers.

    Examples
    --------
    >>> import numpy as np
    >>> from armillary.interop import morph
    >>> morph.apply([[1.0, 1, 1]], [[[0, 1.0, 0]]], [[0.0], [1.0]])
    array([[[1., 1., 1.]],
    <BLANKLINE>
           [[1., 2., 1.]]])
    """
    b = _floats(base, "base")
    d = _floats(deltas, "deltas")
    w = _floats(weights, "weights")
    if b.ndim != 2:
        raise ValueError(f"base must have shape (N, k), got {b.shape}")
    if d.ndim != 3 or d.shape[1:] != b.shape:
        raise ValueError(
            f"deltas must have shape (T, N, k) = (T, {b.shape[0]}, {b.shape[1]}), got {d.shape}"
        )
    if w.ndim not in (1, 2) or w.shape[-1] != d.shape[0]:
        raise ValueError(
            f"weights must have shape ({d.shape[0]},) or (F, {d.shape[0]}) for "
            f"{d.shape[0]} targets, got {w.shape}"
        )
    n, k = b.shape
    flat = d.reshape(d.shape[0], n * k)
    out = (w @ flat).reshape(w.shape[:-1] + (n, k)) + b
    return np.asarray(out)


@dataclass
class MorphTargets:
    """The morph targets of one exported mesh (:func:`armillary.interop.gltf.write`'s
    ``morphs``), in Unity's frame like the mesh they displace.

    Attributes
    ----------
    positions : ndarray, shape (T, N, 3)
        Each target's ``POSITION`` displacements (object space).
    normals : ndarray, shape (T, N, 3), or None
        Each target's ``NORMAL`` displacements.
    weights : ndarray, shape (T,)
        The default weights (``mesh.weights``); zeros when not given.
    names : list of str
        The targets' names (written as ``mesh.extras.targetNames``, the convention
        Blender, three.js and Babylon.js read); empty for none.

    Examples
    --------
    >>> import numpy as np
    >>> from armillary.interop.morph import MorphTargets
    >>> MorphTargets(np.zeros((2, 4, 3))).weights
    array([0., 0.])
    """

    positions: npt.NDArray[np.float64]
    normals: npt.NDArray[np.float64] | None = None
    weights: npt.NDArray[np.float64] | None = None
    names: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.positions = _floats(self.positions, "positions")
        if self.positions.ndim != 3 or self.positions.shape[2] != 3 or not len(self.positions):
            raise ValueError(
                f"positions must have shape (T, N, 3), T >= 1, got {self.positions.shape}"
            )
        t = len(self.positions)
        if self.normals is not None:
            self.normals = _floats(self.normals, "normals")
            if self.normals.shape != self.positions.shape:
                raise ValueError(
                    f"normals must have the positions' shape {self.positions.shape}, "
                    f"got {self.normals.shape}"
                )
        self.weights = np.zeros(t) if self.weights is None else _floats(self.weights, "weights")
        if self.weights.shape != (t,):
            raise ValueError(
                f"weights must have shape ({t},) for {t} targets, got {self.weights.shape}"
            )
        self.names = list(self.names)
        if self.names and (len(self.names) != t or not all(isinstance(s, str) for s in self.names)):
            raise ValueError(f"names must be {t} strings (one per target), got {self.names!r}")

    @property
    def count(self) -> int:
        """The number of targets ``T``."""
        return len(self.positions)
