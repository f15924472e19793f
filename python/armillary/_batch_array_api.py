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


def call(
    kernel: str,
    args: Sequence[tuple[Any, str, tuple[int, ...]]],
    options: tuple[Any, ...],
    out: Any,
) -> Any:
    """``_core.<kernel>`` over ``args`` (one library's arrays among them), its result an
    array of that library."""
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
    result = getattr(_core, kernel)(*arrays, *options, None)
    xp = _namespace(next(iter(libraries.values())))
    from_dlpack = getattr(xp, "from_dlpack", None)
    if from_dlpack is not None:
        try:
            return from_dlpack(result)
        except (BufferError, TypeError, RuntimeError, ValueError):
            pass
    return xp.asarray(result)
