"""Linear blend skinning (armillary.interop.skin, the core's kernel) against NumPy's
einsum formulation of glTF 2.0 §3.7.3, float32 and float64, and its bad input."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from armillary.interop import skin


def numpy_lbs(m, p, j, w):
    """v' = Σ_k w_k (M[j_k] (v, 1)): the blended matrices applied to the homogeneous point."""
    blended = np.einsum("nk,nkab->nab", w, m[j])
    return np.einsum("nab,nb->na", blended[:, :3], np.c_[p, np.ones(len(p))])


def random_skin(rng, n=2000, joints=7, k=4):
    m = np.tile(np.eye(4), (joints, 1, 1))
    m[:, :3, :3] = Rotation.random(joints, random_state=rng.integers(1 << 31)).as_matrix()
    m[:, :3, :3] *= rng.uniform(0.5, 2.0, (joints, 1, 1))
    m[:, :3, 3] = rng.normal(size=(joints, 3))
    p = rng.normal(size=(n, 3))
    j = rng.integers(0, joints, size=(n, k))
    w = rng.uniform(0, 1, size=(n, k))
    return m, p, j, w / w.sum(axis=1, keepdims=True)


@pytest.mark.parametrize("k", [1, 4, 8])
@pytest.mark.parametrize("n", [1, 1000, 40_000])  # 40 000 vertices: the threaded path
def test_lbs_vs_numpy_float64(n, k):
    m, p, j, w = random_skin(np.random.default_rng(n + k), n=n, k=k)
    got = skin.linear_blend_skinning(m, p, j, w)
    assert got.dtype == np.float64 and got.shape == (n, 3)
    np.testing.assert_allclose(got, numpy_lbs(m, p, j, w), rtol=1e-12, atol=1e-12)


def test_lbs_float32_is_float32_arithmetic():
    m, p, j, w = random_skin(np.random.default_rng(3))
    p32 = p.astype(np.float32)
    got = skin.linear_blend_skinning(m.astype(np.float32), p32, j, w.astype(np.float32))
    assert got.dtype == np.float32
    ref = numpy_lbs(m.astype(np.float32).astype(float), p32.astype(float), j, w.astype(np.float32))
    np.testing.assert_allclose(got, ref, rtol=1e-5, atol=1e-5)
    # dtype= overrides the positions' type
    assert skin.linear_blend_skinning(m, p32, j, w, dtype=np.float64).dtype == np.float64
    assert skin.linear_blend_skinning(m, p, j, w, dtype=np.float32).dtype == np.float32


def test_weights_are_used_as_given_and_normalise_weights_fixes_them():
    m, p, j, w = random_skin(np.random.default_rng(4), n=50)
    np.testing.assert_allclose(
        skin.linear_blend_skinning(m, p, j, 2 * w), numpy_lbs(m, p, j, 2 * w), atol=1e-12
    )
    bad = w.copy()
    bad[[3, 7]] *= 3
    fixed_w, fixed = skin.normalise_weights(bad)
    assert list(fixed) == [3, 7]
    np.testing.assert_allclose(fixed_w, w, atol=1e-15)
    with pytest.raises(ValueError, match="vertex 0 has no weight"):
        skin.normalise_weights(np.zeros((2, 4)))
    with pytest.raises(ValueError, match=">= 0"):
        skin.normalise_weights([[1.5, -0.5]])


def test_joint_matrices_are_world_times_inverse_bind():
    rng = np.random.default_rng(5)
    world, ibm = random_skin(rng)[0], random_skin(rng)[0]
    np.testing.assert_allclose(skin.joint_matrices(world, ibm), world @ ibm, atol=1e-14)
    with pytest.raises(ValueError, match="inverse bind matrices for"):
        skin.joint_matrices(world, ibm[:-1])
    with pytest.raises(ValueError, match="shape"):
        skin.joint_matrices(world[:, :3], ibm)


def test_bad_input_names_the_argument():
    m, p, j, w = random_skin(np.random.default_rng(6), n=10)
    j2 = j.copy()
    j2[4, 2] = 7
    with pytest.raises(ValueError, match="joints: vertex 4 uses joint 7"):
        skin.linear_blend_skinning(m, p, j2, w)
    with pytest.raises(ValueError, match="joints: vertex 0"):
        skin.linear_blend_skinning(m, p, np.full_like(j, -1), w)
    with pytest.raises(ValueError, match="positions must be finite"):
        skin.linear_blend_skinning(m, np.full_like(p, np.nan), j, w)
    with pytest.raises(ValueError, match="weights must have the joints' shape"):
        skin.linear_blend_skinning(m, p, j, w[:, :2])
    with pytest.raises(ValueError, match="joint_matrices must have shape"):
        skin.linear_blend_skinning(m[:, :3], p, j, w)
    with pytest.raises(ValueError, match="positions must have shape"):
        skin.linear_blend_skinning(m, p[:, :2], j, w)
    with pytest.raises(ValueError, match="joints must be integer"):
        skin.linear_blend_skinning(m, p, j + 0.5, w)
    with pytest.raises(ValueError, match="dtype"):
        skin.linear_blend_skinning(m, p, j, w, dtype=np.int32)
    with pytest.raises(ValueError, match="array of numbers"):
        skin.linear_blend_skinning(m, [["a", "b", "c"]], j[:1], w[:1])
