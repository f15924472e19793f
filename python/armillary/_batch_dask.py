"""Dask arrays through :mod:`armillary.batch`: lazy results computed block by block.

When an argument of a batch function is a ``dask.array.Array``, the function returns a
lazy ``dask.array.Array`` instead of computing: :func:`dask.array.blockwise` over the
function's generalised-ufunc signature (``quat_rotate`` is ``(4),(3)->(3)``), whose tasks
run the same compiled kernel on one block of every argument at a time (NumPy arrays and
Python numbers may be mixed in; they are broadcast as NumPy broadcasts). So the work is
split along the **leading (batch) axes**, as the arrays are chunked; the trailing axes of
one object (the 4 of a quaternion, the 3x3 of a matrix) are merged into one chunk first.

The rules of :mod:`armillary.batch` hold per block, with these differences:

- the result's dtype is decided up front by the same rule (float32 when every array
  argument is float32, else float64), from the arguments' dtypes;
- ``out=`` is refused (``TypeError``): the result is lazy; write it with
  ``dask.array.store(result, target)`` or ``result.to_zarr(...)``;
- errors that depend on values (a zero quaternion, a singular matrix) are raised when the
  block holding the value is computed, with the flat index *within that block*.

Everything a task carries pickles (the kernel is named, not closed over), so the graph runs
on ``dask.distributed`` workers in other processes.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from typing import Any

import numpy as np

from armillary import _core


def is_dask(x: Any) -> bool:
    """Whether ``x`` is a ``dask.array.Array`` (without importing dask)."""
    return type(x).__module__.startswith("dask.") and hasattr(x, "dask") and hasattr(x, "chunks")


def _blocks(kernel: str, options: tuple[Any, ...], *blocks: np.ndarray) -> np.ndarray:
    """One task: the compiled kernel on one block of each argument."""
    return getattr(_core, kernel)(*blocks, *options, None)


def call(
    kernel: str,
    args: Sequence[tuple[Any, str, tuple[int, ...]]],
    options: tuple[Any, ...],
    out_trailing: tuple[int, ...],
    out: Any,
    as_array: Any,
    result_dtype: Any,
) -> Any:
    """The lazy result of ``_core.<kernel>`` over ``args``, one of which is a dask array.

    ``as_array(x, name)`` and ``result_dtype(arrays, weak)`` are armillary.batch's own
    conversion and dtype rule, so that the checks and messages are the eager path's.
    """
    import dask.array as da

    if out is not None:
        raise TypeError(
            "out= cannot be used with dask arrays: the result is lazy (write it with "
            "dask.array.store(result, out))"
        )
    arrays, weak, cores = [], [], []
    for i, (x, name, trailing) in enumerate(args):
        if is_dask(x):
            if x.dtype.kind not in "fiu":
                raise TypeError(
                    f"{name} must be a numeric (integer or float) array, got dtype {x.dtype}"
                )
            a, w = x, False
        else:
            a, w = as_array(x, name)
        k = len(trailing)
        if a.ndim < k or tuple(a.shape[a.ndim - k :]) != trailing:
            text = "(..., " + ", ".join(map(str, trailing)) + ")" if trailing else "(...)"
            raise ValueError(f"{name} must have shape {text}, got {a.shape}")
        arrays.append(a)
        weak.append(w)
        cores.append(tuple(f"a{i}_{j}" for j in range(k)))
    dtype = result_dtype(arrays, weak)
    # A Python number takes no part in the dtype; as a block it must not change it either.
    # Every argument becomes a dask array whose trailing (object) axes are one chunk.
    arrays = [
        da.asarray(np.asarray(a, dtype=dtype) if w else a).rechunk(
            {a.ndim - len(c) + j: -1 for j in range(len(c))}
        )
        for a, w, c in zip(arrays, weak, cores)
    ]
    # blockwise over the batch axes (aligned from the right and broadcast, as NumPy), the
    # object axes contracted into each block and the result's added
    n_loop = max(a.ndim - len(c) for a, c in zip(arrays, cores))
    loop = tuple(f"l{d}" for d in range(n_loop))
    pairs: list[Any] = []
    for a, c in zip(arrays, cores):
        pairs += [a, loop[n_loop - (a.ndim - len(c)) :] + c]
    outs = tuple(f"r{j}" for j in range(len(out_trailing)))
    return da.blockwise(
        functools.partial(_blocks, kernel, options),
        loop + outs,
        *pairs,
        dtype=dtype,
        new_axes=dict(zip(outs, out_trailing)),
        concatenate=True,
        align_arrays=True,
    )
