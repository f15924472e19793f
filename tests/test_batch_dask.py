"""armillary.batch with dask arrays: lazy results, block by block, equal to the eager ones."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

from armillary import batch as B

da = pytest.importorskip("dask.array")

from batch_examples import SEQUENCE_FUNCTIONS, example_calls  # noqa: E402

CALLS = example_calls(n=50)


def test_every_function_has_an_example():
    assert set(CALLS) | SEQUENCE_FUNCTIONS == set(B.__all__)


def _parts(result):
    """The arrays of a result: itself, or the fields of a named tuple (gimbal_margin)."""
    return list(result) if isinstance(result, tuple) else [result]


@pytest.mark.parametrize("name", sorted(CALLS))
@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_dask_results_equal_the_eager_ones(name, dtype):
    arrays, options = CALLS[name]
    arrays = [a.astype(dtype) for a in arrays]
    f = getattr(B, name)
    eager = f(*arrays, **options)
    # the first argument chunked along the batch axis (and its object axes split, which
    # the call merges), the others NumPy
    lazy_first = da.from_array(arrays[0], chunks=(7,) + (2,) * (arrays[0].ndim - 1))
    lazy = f(lazy_first, *arrays[1:], **options)
    for lz, eg in zip(_parts(lazy), _parts(eager)):
        assert isinstance(lz, da.Array)
        assert lz.dtype == eg.dtype and lz.shape == eg.shape
        assert lz.chunks[0] == lazy_first.chunks[0]
        assert np.array_equal(lz.compute(), eg, equal_nan=True)
    # every argument lazy, with other chunks: aligned
    every = [da.from_array(a, chunks=(13,) + a.shape[1:]) for a in arrays]
    for lz, eg in zip(_parts(f(*every, **options)), _parts(eager)):
        assert np.array_equal(lz.compute(), eg, equal_nan=True)


def test_broadcasting_and_python_numbers_keep_the_dtype():
    q = da.from_array(np.tile(np.float32([0, 0, 0, 1]), (100, 1)), chunks=(25, 4))
    v = np.float32([1.0, 2.0, 3.0])  # one vector for all rows
    r = B.quat_rotate(q, v)
    assert r.dtype == np.float32 and r.shape == (100, 3) and r.numblocks == (4, 1)
    assert np.array_equal(r.compute(), np.tile(v, (100, 1)))
    s = B.quat_slerp(q, q, 0.25)  # a Python float takes no part in the dtype
    assert s.dtype == np.float32 and s.compute().dtype == np.float32
    grid = da.zeros((6, 5, 4), chunks=(2, 5, 4)) + np.array([0.0, 0.0, 0.0, 1.0])
    assert B.quat_to_matrix(grid).shape == (6, 5, 3, 3)


def test_out_and_bad_shapes_are_refused_before_any_work():
    q = da.zeros((10, 4), chunks=5)
    with pytest.raises(TypeError, match="out= cannot be used with dask arrays"):
        B.quat_inverse(q, out=np.empty((10, 4)))
    with pytest.raises(ValueError, match=r"v must have shape \(\.\.\., 3\), got \(10, 4\)"):
        B.quat_rotate(q, da.zeros((10, 4), chunks=5))
    with pytest.raises(TypeError, match="q must be a numeric"):
        B.quat_inverse(da.zeros((10, 4), dtype=bool, chunks=5))


def test_value_errors_are_raised_when_the_block_is_computed():
    q = np.tile([0.0, 0.0, 0.0, 1.0], (10, 1))
    q[7] = 0.0
    lazy = B.quat_normalize(da.from_array(q, chunks=5))  # no error yet
    with pytest.raises(ValueError, match="flat index 2"):  # row 7 is row 2 of block 1
        lazy.compute()


def test_the_graph_pickles():
    q = da.from_array(np.tile([0.0, 0.0, 0.0, 1.0], (10, 1)), chunks=5)
    r = B.quat_rotate(q, np.ones(3))
    again = pickle.loads(pickle.dumps(r))
    assert np.array_equal(again.compute(), np.ones((10, 3)))


def test_on_distributed_workers_in_other_processes():
    distributed = pytest.importorskip("distributed")
    q = np.random.default_rng(3).normal(size=(2000, 4))
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        lazy = B.quat_to_matrix(da.from_array(q, chunks=500))
        got = client.compute(lazy).result()
    assert np.array_equal(got, B.quat_to_matrix(q))


def test_xarray_apply_ufunc_parallelized():
    xr = pytest.importorskip("xarray")
    q = np.random.default_rng(4).normal(size=(40, 4))
    arr = xr.DataArray(q, dims=("time", "quat")).chunk({"time": 10})
    m = xr.apply_ufunc(
        B.quat_to_matrix,
        arr,
        input_core_dims=[["quat"]],
        output_core_dims=[["row", "col"]],
        dask="parallelized",
        output_dtypes=[np.float64],
        dask_gufunc_kwargs={"output_sizes": {"row": 3, "col": 3}},
    )
    assert np.array_equal(m.compute().values, B.quat_to_matrix(q))
