"""Arrays of other libraries through :mod:`armillary.batch`: the array API and DLPack.

An argument that is not a NumPy array but an array of another library (JAX, PyTorch,
CuPy, ``array_api_strict``, … anything with ``__dlpack__``) is read through DLPack
(``numpy.from_dlpack``: no copy when the memory is on the CPU and in a layout NumPy can
view), computed by the same compiled kernel, and the result is returned as an array of
the caller's library (its ``from_dlpack``, else its ``asarray``) and of the result's dtype
(float32 when every array argument is float32, else float64).

What is refused, with a ``TypeError`` saying what to do (never a silent copy to another
device):

- arrays on an accelerator (a GPU, a TPU): move them to the CPU first;
- PyTorch tensors that require gradients: armillary's kernels are not differentiable;
  ``detach()`` them (the result carries no gradient);
- arrays of two different libraries in one call;
- ``out=`` (the caller's library may not have writeable arrays); use NumPy arrays for it.

NumPy arrays and Python numbers may be mixed with the arrays of one other library.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from armillary import _core

_CPU = 1  # DLPack's kDLCPU
_DLPACK_DEVICES = {1: "CPU", 2: "CUDA", 3: "CUDA host", 4: "OpenCL", 7: "Vulkan", 8: "Metal",
                   9: "VPI", 10: "ROCm", 13: "CUDA managed", 14: "oneAPI"}  # fmt: skip


def is_foreign(x: Any) -> bool:
    """Whether ``x`` is an array of another library than NumPy (it speaks DLPack)."""
    return hasattr(x, "__dlpack__") and not isinstance(x, (np.ndarray, np.generic))


def _library(x: Any) -> str:
    """The top-level module of ``x``'s type: ``"jax"``, ``"torch"``, ``"array_api_strict"``."""
    return type(x).__module__.split(".")[0]


def _namespace(x: Any) -> Any:
    """``x``'s array namespace (the array API's ``__array_namespace__``, else its module)."""
    get = getattr(x, "__array_namespace__", None)
    if get is not None:
        return get()
    import importlib

    return importlib.import_module(_library(x))


def to_numpy(x: Any, name: str) -> np.ndarray:
    """``x`` as a NumPy array viewing the same memory, or a ``TypeError`` saying why not."""
    if getattr(x, "requires_grad", False):
        raise TypeError(
            f"{name} requires gradients, which armillary's kernels do not propagate: pass "
            f"{name}.detach() (the result has no gradient)"
        )
    device_type = x.__dlpack_device__()[0]
    if device_type != _CPU:
        where = _DLPACK_DEVICES.get(int(device_type), f"DLPack device type {device_type}")
        raise TypeError(
            f"{name} is on a {where} device; armillary computes on the CPU: move it there "
            "first (torch: .cpu(); JAX: jax.device_put(x, jax.devices('cpu')[0]); "
            "CuPy: .get())"
        )
    try:
        return np.from_dlpack(x)
    except (BufferError, TypeError, RuntimeError) as e:  # e.g. a layout NumPy cannot view
        raise TypeError(f"{name} could not be read through DLPack: {e}") from None


# XLA's CPU client (JAX) imports DLPack memory without a copy only when it is aligned to
# 64 bytes; NumPy's allocations are aligned to 16, and JAX copied a 72 MB result at about
# 1.3 GB/s (54 ms; an aligned one: 0.06 ms). Results for JAX are therefore made aligned.
_ALIGN = 64


def aligned_empty(shape: tuple[int, ...], dtype: Any) -> np.ndarray:
    """An uninitialised C-contiguous array whose data start on a multiple of 64 bytes."""
    dtype = np.dtype(dtype)
    nbytes = math.prod(shape) * dtype.itemsize
    buf = np.empty(nbytes + _ALIGN, np.uint8)
    start = (-buf.ctypes.data) % _ALIGN
    return buf[start : start + nbytes].view(dtype).reshape(shape)


def wants_aligned(xp: Any) -> bool:
    """Whether ``xp`` (a namespace) copies unaligned memory it imports: JAX."""
    return xp.__name__.split(".")[0] == "jax"


def from_numpy(value: np.ndarray, xp: Any) -> Any:
    """The NumPy array ``value`` as an array of ``xp``: its ``from_dlpack`` (no copy), else
    its ``asarray``; for JAX first moved to aligned memory if it is not there (one copy
    by NumPy, cheaper than JAX's)."""
    from_dlpack = getattr(xp, "from_dlpack", None)
    if from_dlpack is not None:
        if wants_aligned(xp) and value.ctypes.data % _ALIGN:
            moved = aligned_empty(value.shape, value.dtype)
            np.copyto(moved, value)
            value = moved
        try:
            return from_dlpack(np.ascontiguousarray(value))
        except (BufferError, TypeError, RuntimeError, ValueError):
            pass
    return xp.asarray(value)


def call(
    kernel: str,
    args: Sequence[tuple[Any, str, tuple[int, ...]]],
    options: tuple[Any, ...],
    out: Any,
) -> Any:
    """``_core.<kernel>`` over ``args`` (one library's arrays among them), its result an
    array of that library (for JAX, computed into aligned memory: ``_aligned_results``)."""
    libraries = {_namespace(x).__name__: x for x, _, _ in args if is_foreign(x)}
    if len(libraries) > 1:
        raise TypeError(
            "arrays of different libraries in one call: "
            + ", ".join(sorted(libraries))
            + " (convert them to one library, or to NumPy)"
        )
    if out is not None:
        raise TypeError(
            f"out= must be a NumPy array, not used with {next(iter(libraries))} arrays "
            "(the result is returned as an array of that library)"
        )
    arrays = [to_numpy(x, name) if is_foreign(x) else x for x, name, _ in args]
    xp = _namespace(next(iter(libraries.values())))
    aligned = wants_aligned(xp)
    was = _core._aligned_results(True) if aligned else False
    try:
        result = getattr(_core, kernel)(*arrays, *options, None)
    finally:
        if aligned:
            _core._aligned_results(was)
    return from_numpy(result, xp)
