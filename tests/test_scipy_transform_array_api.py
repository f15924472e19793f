"""The scipy drop-ins with arrays of other libraries: the library's arrays in, the same
library's arrays out, the values those of the NumPy path bit for bit
(``armillary/_array_api_boundary.py``). scipy's own suites run the same way over every
installed library in test_scipy_transform_scipy_suite.py."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

from armillary import RigidTransform, Rotation, RotationSpline, Slerp

LIBRARIES = []
for _name in ("array_api_strict", "jax.numpy", "torch"):
    try:
        _xp = __import__(_name, fromlist=["asarray"])
    except ImportError:
        continue
    LIBRARIES.append(pytest.param(_xp, id=_name))
if not LIBRARIES:
    pytest.skip("no array library besides NumPy is installed", allow_module_level=True)


def _lib(x) -> str:
    return type(x).__module__.split(".")[0]


def _np(x) -> np.ndarray:
    return np.asarray(np.from_dlpack(x))


@pytest.fixture(autouse=True)
def _jax_f64():
    try:
        import jax
    except ImportError:
        yield
        return
    old = jax.config.jax_enable_x64
    jax.config.update("jax_enable_x64", True)
    yield
    jax.config.update("jax_enable_x64", old)


Q = np.random.default_rng(4).normal(size=(6, 4))


@pytest.mark.parametrize("xp", LIBRARIES)
def test_arrays_in_give_the_same_librarys_arrays_out(xp):
    r = Rotation.from_quat(xp.asarray(Q))
    want = Rotation.from_quat(Q)
    name = _lib(xp.asarray(0.0))
    for got, ref in [
        (r.as_quat(), want.as_quat()),
        (r.as_matrix(), want.as_matrix()),
        (r.as_rotvec(), want.as_rotvec()),
        (r.as_euler("ZXY"), want.as_euler("ZXY")),
        (r.as_mrp(), want.as_mrp()),
        (r.magnitude(), want.magnitude()),
        (r.apply(xp.asarray([1.0, 2.0, 3.0])), want.apply([1.0, 2.0, 3.0])),
        ((r * r.inv()).as_quat(), (want * want.inv()).as_quat()),
        ((r**0.5)[2:4].as_quat(), (want**0.5)[2:4].as_quat()),
        (r.mean().as_quat(), want.mean().as_quat()),
    ]:
        assert _lib(got) == name
        assert np.array_equal(_np(got), ref)
    assert [_lib(x.as_quat()) for x in r] == [name] * 6  # iteration keeps the library
    assert np.array_equal(_np(r._quat), want._quat)  # scipy's tests read this attribute
    # a NumPy rotation stays NumPy
    assert type(want.as_quat()) is np.ndarray


@pytest.mark.parametrize("xp", LIBRARIES)
def test_constructors_and_interpolators_take_the_library(xp):
    name = _lib(xp.asarray(0.0))
    angles = np.array([[0.1, 0.2, 0.3], [0.3, -0.2, 0.1]])
    e = Rotation.from_euler("xyz", xp.asarray(angles))
    assert _lib(e.as_quat()) == name
    r, rssd = Rotation.align_vectors(xp.asarray([[1.0, 0, 0]]), xp.asarray([[0, 1.0, 0]]))
    assert _lib(r.as_quat()) == name and _lib(rssd) == name
    times = xp.asarray([0.0, 1.0])
    s = Slerp(times, e)
    assert _lib(s.times) == name and _lib(s(xp.asarray([0.25, 0.5])).as_quat()) == name
    want = Slerp([0.0, 1.0], Rotation.from_euler("xyz", angles))(0.5).as_quat()
    assert np.array_equal(_np(s(0.5).as_quat()), want)
    spline = RotationSpline(times, e)
    assert _lib(spline(xp.asarray([0.5]), 1)) == name
    tf = RigidTransform.from_components(xp.asarray([1.0, 2.0, 3.0]), e[0])
    assert _lib(tf.as_matrix()) == name
    assert _lib(tf.apply(xp.asarray([0.0, 0.0, 1.0]))) == name


@pytest.mark.parametrize("xp", LIBRARIES)
def test_pickling_keeps_the_library(xp):
    r = Rotation.from_quat(xp.asarray(Q))
    back = pickle.loads(pickle.dumps(r))
    assert _lib(back.as_quat()) == _lib(r.as_quat())
    tf = pickle.loads(pickle.dumps(RigidTransform.from_rotation(r)))
    assert _lib(tf.as_matrix()) == _lib(r.as_quat())


def test_two_libraries_in_one_call_are_a_type_error():
    if len(LIBRARIES) < 2:
        pytest.skip("needs two array libraries")
    a, b = (p.values[0] for p in LIBRARIES[:2])
    r = Rotation.from_quat(a.asarray(Q))
    with pytest.raises(TypeError, match="arrays of different libraries in one call"):
        r.apply(b.asarray([1.0, 0.0, 0.0]))


class _OnDevice:
    """An array that DLPack says lives on a CUDA device (type 2)."""

    def __dlpack__(self, **kwargs):
        raise AssertionError("must not be read")

    def __dlpack_device__(self):
        return (2, 0)


def test_accelerator_arrays_are_type_errors_naming_the_argument():
    with pytest.raises(TypeError, match=r"quat is on a CUDA device; armillary computes on the"):
        Rotation.from_quat(_OnDevice())
    with pytest.raises(TypeError, match=r"vectors is on a CUDA device"):
        Rotation.identity().apply(_OnDevice())


@pytest.mark.parametrize("xp", LIBRARIES)
def test_bad_values_raise_as_for_numpy(xp):
    """Also for JAX, whose scipy path returns NaN (docs/scipy-compatibility.md)."""
    with pytest.raises(ValueError, match="Found zero norm quaternions"):
        Rotation.from_quat(xp.asarray([[0.0, 0.0, 0.0, 0.0]]))
