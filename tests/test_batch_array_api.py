"""armillary.batch with arrays of other libraries (the array API, read through DLPack): the
same numbers as NumPy's, returned in the caller's library; accelerators and gradients are
refused with a TypeError that says what to do."""

from __future__ import annotations

import numpy as np
import pytest
from batch_examples import example_calls

from armillary import batch as B

CALLS = example_calls(n=20)


def _libraries():
    out = []
    try:
        import array_api_strict as xps

        out.append(pytest.param(xps, id="array_api_strict"))
    except ImportError:
        pass
    try:
        import jax

        jax.config.update("jax_enable_x64", True)  # float64 arrays stay float64
        import jax.numpy as jnp

        out.append(pytest.param(jnp, id="jax"))
    except ImportError:
        pass
    try:
        import torch

        out.append(pytest.param(torch, id="torch"))
    except ImportError:
        pass
    return out


LIBRARIES = _libraries()
pytestmark = pytest.mark.skipif(not LIBRARIES, reason="no array library besides NumPy")


def _to(xp, a):
    return xp.asarray(a) if xp.__name__ != "torch" else xp.from_numpy(np.ascontiguousarray(a))


@pytest.mark.parametrize("xp", LIBRARIES)
@pytest.mark.parametrize("name", sorted(CALLS))
def test_results_equal_numpys_in_the_callers_library(xp, name):
    arrays, options = CALLS[name]
    f = getattr(B, name)
    want = f(*arrays, **options)
    got = f(*(_to(xp, a) for a in arrays), **options)
    # a named tuple (gimbal_margin, decompose_affine) holds the library's arrays
    wants, gots = (want, got) if isinstance(want, tuple) else ((want,), (got,))
    assert type(got) is type(want) or not isinstance(want, tuple)
    for w, g in zip(wants, gots, strict=True):
        assert type(g) is type(_to(xp, arrays[0]))
        assert np.array_equal(np.asarray(g), w, equal_nan=True)
    # float32 in, float32 out; NumPy arrays and numbers may be mixed in
    got32 = f(
        _to(xp, arrays[0].astype(np.float32)),
        *(a.astype(np.float32) for a in arrays[1:]),
        **options,
    )
    if isinstance(got32, tuple):
        got32 = got32[0]
    assert "float32" in str(got32.dtype)


@pytest.mark.parametrize("xp", LIBRARIES)
def test_out_is_refused(xp):
    q = _to(xp, np.array([[0.0, 0.0, 0.0, 1.0]]))
    with pytest.raises(TypeError, match="out= must be a NumPy array"):
        B.quat_inverse(q, out=np.empty((1, 4)))


def test_two_libraries_in_one_call_are_refused():
    if len(LIBRARIES) < 2:
        pytest.skip("needs two array libraries")
    a, b = (p.values[0] for p in LIBRARIES[:2])
    q = np.array([[0.0, 0.0, 0.0, 1.0]])
    with pytest.raises(TypeError, match="arrays of different libraries in one call"):
        B.quat_multiply(_to(a, q), _to(b, q))


class _OnDevice:
    """An array that DLPack says lives on a CUDA device (type 2)."""

    def __dlpack__(self, **kwargs):
        raise AssertionError("must not be read")

    def __dlpack_device__(self):
        return (2, 0)


class _NeedsGrad(_OnDevice):
    requires_grad = True


def test_accelerator_arrays_and_gradients_are_type_errors_saying_what_to_do():
    with pytest.raises(TypeError, match=r"q is on a CUDA device; armillary computes on the CPU"):
        B.quat_inverse(_OnDevice())
    with pytest.raises(TypeError, match=r"v requires gradients.*v\.detach\(\)"):
        B.quat_rotate(np.array([0.0, 0.0, 0.0, 1.0]), _NeedsGrad())


def test_results_for_jax_are_aligned_so_that_jax_takes_them_without_a_copy():
    """JAX imports DLPack memory without a copy only when it is 64-byte aligned: results
    of batch functions are computed into such memory, and other results are moved there."""
    jnp = pytest.importorskip("jax.numpy")
    from armillary import _batch_array_api as aa
    from armillary.scipy_transform import Rotation

    for shape in [(3,), (5, 3, 3), (0, 4)]:
        a = aa.aligned_empty(shape, np.float32)
        assert a.shape == shape and a.dtype == np.float32 and a.flags.c_contiguous
        assert a.size == 0 or a.ctypes.data % 64 == 0
    q = np.random.default_rng(1).normal(size=(1000, 4))
    m = B.quat_to_matrix(jnp.asarray(q))
    assert np.from_dlpack(m).ctypes.data % 64 == 0
    assert np.array_equal(np.asarray(m), B.quat_to_matrix(q))
    unaligned = np.empty(1000 * 9 + 1)[1:].reshape(1000, 3, 3)  # 8 bytes off any 64
    unaligned[...] = B.quat_to_matrix(q)
    moved = aa.from_numpy(unaligned, jnp)
    assert np.from_dlpack(moved).ctypes.data % 64 == 0
    assert np.array_equal(np.asarray(moved), unaligned)
    r = Rotation.from_quat(jnp.asarray(q)).as_matrix()
    assert np.from_dlpack(r).ctypes.data % 64 == 0


def test_drop_ins_compute_jax_results_in_aligned_memory_and_then_stop():
    """During a drop-in's call with JAX arrays the compiled kernels allocate aligned results
    (no copy on the way out); the setting ends with the call, also when it raises."""
    jnp = pytest.importorskip("jax.numpy")
    from armillary import _core
    from armillary.scipy_transform import RigidTransform, Rotation

    q = np.random.default_rng(2).normal(size=(100, 4))
    r = Rotation.from_quat(jnp.asarray(q))
    for result in (r.as_matrix(), r.as_quat(), RigidTransform.from_rotation(r).as_matrix()):
        assert np.from_dlpack(result).ctypes.data % 64 == 0
    assert _core._aligned_results(False) is False  # reset after the calls
    with pytest.raises(ValueError):
        Rotation.from_quat(jnp.zeros((2, 4)))
    assert _core._aligned_results(False) is False  # and after an error
    assert np.array_equal(np.asarray(r.as_matrix()), Rotation.from_quat(q).as_matrix())
