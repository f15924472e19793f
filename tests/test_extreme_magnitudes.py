"""Finite inputs of extreme magnitude give the answer of ordinary ones, not ∞, NaN, a zero
or a false "zero length" error: the norms and inverses of the core scale by a power of two
when the plain formula would overflow or underflow (crates/armillary-core/src/linalg/norm.rs).

Each case compares ``f(2^k x)`` with ``f(x)`` (times the power of two the function's degree
gives) for k far outside the range where ``x²`` or ``det`` is representable."""

import numpy as np
import pytest

from armillary import Matrix4x4, Quaternion, Vector3, batch

RNG = np.random.default_rng(11)
# float64: 2^±600 (squares overflow / underflow); float32: 2^±80
SCALES = {np.float64: [2.0**600, 2.0**-600], np.float32: [2.0**80, 2.0**-80]}
DTYPES = [np.float64, np.float32]


def quats(dtype: type) -> np.ndarray:
    q = RNG.normal(size=(64, 4))
    return (q / np.linalg.norm(q, axis=1, keepdims=True)).astype(dtype)


@pytest.mark.parametrize("dtype", DTYPES)
def test_quaternion_kernels_at_extreme_scales(dtype: type) -> None:
    q = quats(dtype)
    for s in SCALES[dtype]:
        big = q * dtype(s)
        np.testing.assert_array_equal(batch.quat_to_matrix(big), batch.quat_to_matrix(q))
        np.testing.assert_array_equal(batch.quat_normalize(big), batch.quat_normalize(q))
        np.testing.assert_array_equal(batch.quat_inverse(big), batch.quat_inverse(q) / dtype(s))
        np.testing.assert_array_equal(
            batch.quat_magnitude(batch.quat_normalize(big)),
            batch.quat_magnitude(batch.quat_normalize(q)),
        )


def test_edge_magnitudes_give_finite_results() -> None:
    """Inputs whose plain formulas overflow or underflow: no inf/NaN, no false error, no
    spurious zero."""
    h = np.sqrt(0.5)
    x90 = np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]])
    np.testing.assert_allclose(batch.quat_to_matrix([1e-160, 0, 0, 1e-160]), x90, atol=1e-15)
    np.testing.assert_allclose(batch.quat_to_matrix([1e300, 0, 0, 1e300]), x90, atol=1e-15)
    np.testing.assert_allclose(batch.quat_inverse([1e-160, 0, 0, 1e-160]), [-5e159, 0, 0, 5e159])
    np.testing.assert_allclose(batch.quat_normalize([1e300, 0, 0, 1e300]), [h, 0, 0, h])
    np.testing.assert_allclose(
        batch.from_to_rotation([1e160, 0, 0], [0, 1, 0]), [0, 0, h, h], atol=1e-16
    )
    np.testing.assert_allclose(batch.look_rotation([1e160, 0, 0], [0, 1, 0]), [0, h, 0, h])
    assert tuple(Quaternion.angle_axis(90.0, (1e160, 0.0, 0.0))) == pytest.approx((h, 0, 0, h))
    assert tuple(Quaternion(1e160, 0.0, 0.0, 1e160).normalized) == pytest.approx((h, 0, 0, h))
    assert tuple(Vector3(1e160, 0.0, 0.0).normalized) == (1.0, 0.0, 0.0)
    assert Vector3(3e200, 4e200, 0.0).magnitude == pytest.approx(5e200, rel=1e-15)
    assert Vector3(3e-200, 4e-200, 0.0).magnitude == pytest.approx(5e-200, rel=1e-15)


@pytest.mark.parametrize("dtype", DTYPES)
def test_affine_inverse_at_extreme_scales(dtype: type) -> None:
    """Scale matrices of 2^±k invert (they were "singular", or gave inf), and agree with
    NumPy's general inverse; a singular matrix still raises."""
    for s in SCALES[dtype] + ([1e120, 1e-120] if dtype is np.float64 else [1e25, 1e-25]):
        m = np.diag([s, s, s, 1.0]).astype(dtype)
        m[:3, 3] = dtype(s)  # a translation of the same size
        got = batch.affine_inverse(m)
        np.testing.assert_allclose(got, np.linalg.inv(m.astype(np.float64)), rtol=1e-6)
    with pytest.raises(ValueError, match="singular"):
        batch.affine_inverse(np.diag([1e200, 0.0, 1e200, 1.0]))


def test_matrix4x4_inverse_at_extreme_scales() -> None:
    inv = Matrix4x4.scale((1e120, 1e120, 1e120)).inverse
    np.testing.assert_allclose(np.asarray(inv), np.diag([1e-120, 1e-120, 1e-120, 1.0]))
    assert Matrix4x4.scale((1e120, 1e120, 1e120)).determinant == float("inf")  # as computed


def test_mean_does_not_depend_on_the_weights_scale() -> None:
    from armillary import Rotation

    r = Rotation.from_quat(quats(np.float64)[:5])
    want = r.mean(np.arange(1.0, 6.0)).as_quat()
    for s in [1e-200, 1e-100, 1e100, 1e200]:
        got = r.mean(np.arange(1.0, 6.0) * s).as_quat()
        assert abs(abs(np.dot(got, want)) - 1.0) < 1e-14, s
    lone = r.mean([0.0, 0.0, 0.0, 0.0, 1e-300]).as_quat()
    assert abs(abs(np.dot(lone, r[4].as_quat())) - 1.0) < 1e-14


def test_edges_of_the_range() -> None:
    """The top binade, an inverse near underflow, rows of different scales and vector sets of
    opposite scales."""
    from armillary import Rotation

    big = np.finfo(np.float64).max
    assert Vector3(big, 0.0, 0.0).magnitude == big
    np.testing.assert_array_equal(batch.quat_normalize([big, 0, 0, 0]), [1.0, 0, 0, 0])
    r = Quaternion(1e308, 1e308, 0.0, 0.0).reciprocal()
    assert r.x < 0 and r.x == pytest.approx(-5e-309, rel=1e-3)
    inv = np.asarray(Matrix4x4.scale((1e-120, 1e-120, 1e-120)).inverse)
    np.testing.assert_allclose(inv.diagonal(), [1e120, 1e120, 1e120, 1.0])
    rng = np.random.default_rng(3)
    a = rng.normal(size=(5, 3))
    b = Rotation.random(rng=4).apply(a)
    r0, _ = Rotation.align_vectors(b, a)
    for sa, sb in [(1e100, 1e-100), (1e-100, 1e100), (1e150, 1e-150)]:
        r1, _ = Rotation.align_vectors(b * sa, a * sb)
        assert abs(abs(r1.as_quat() @ r0.as_quat()) - 1) < 1e-14, (sa, sb)
