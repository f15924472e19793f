"""armillary.batch: every function against the scalar API (same core formula, so equal to
rounding) and against scipy, plus the shared rules: dtypes, out=, layouts, broadcasting,
shapes, NaN, degenerate input, large (multithreaded) arrays and concurrent callers."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation as SR

import armillary as A
from armillary import batch as B

SEQS = [
    s
    for base in ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
    for s in (base, base.lower())
]


def unit_quats(n: int, seed: int = 0) -> np.ndarray:
    g = np.random.default_rng(seed).normal(size=(n, 4))
    return g / np.linalg.norm(g, axis=1, keepdims=True)


def same_rotation(p: np.ndarray, q: np.ndarray, atol: float) -> bool:
    d = np.abs(np.sum(p * q, axis=-1))
    return bool(np.all(np.abs(d - 1) < atol))


# ------------------------------------------------------------------ vs scipy


@pytest.mark.parametrize("seq", SEQS)
def test_euler_to_quat_all_conventions_vs_scipy(seq: str) -> None:
    ang = np.random.default_rng(1).uniform(-np.pi, np.pi, (200, 3))
    q = B.euler_to_quat(ang, seq)
    assert np.allclose(q, SR.from_euler(seq, ang).as_quat(), atol=1e-15)
    qd = B.euler_to_quat(np.rad2deg(ang), seq, degrees=True)
    assert np.allclose(qd, q, atol=1e-15)


@pytest.mark.parametrize("seq", SEQS)
def test_quat_to_euler_all_conventions_vs_scipy(seq: str) -> None:
    q = unit_quats(200, 2)
    a = B.quat_to_euler(q, seq)
    assert np.allclose(a, SR.from_quat(q).as_euler(seq), atol=1e-12)
    back = B.euler_to_quat(a, seq)
    assert same_rotation(back, q, 1e-14)


def test_matrix_and_rotvec_vs_scipy() -> None:
    q = unit_quats(300, 3)
    s = SR.from_quat(q)
    m = B.quat_to_matrix(q)
    assert np.allclose(m, s.as_matrix(), atol=1e-15)
    q2 = B.matrix_to_quat(m)
    assert np.allclose(q2, SR.from_matrix(m).as_quat(), atol=1e-15)
    rv = B.quat_to_rotvec(q)
    assert np.allclose(rv, s.as_rotvec(), atol=1e-14)
    assert np.allclose(B.rotvec_to_quat(rv), SR.from_rotvec(rv).as_quat(), atol=1e-15)
    assert np.allclose(B.quat_to_rotvec(q, degrees=True), s.as_rotvec(degrees=True), atol=1e-12)
    v = np.random.default_rng(4).normal(size=(300, 3))
    assert np.allclose(B.quat_rotate(q, v), s.apply(v), atol=1e-14)
    p = unit_quats(300, 5)
    assert np.allclose(B.quat_multiply(q, p), (s * SR.from_quat(p)).as_quat(), atol=1e-15)


# ------------------------------------------------------------------ vs the scalar API


def test_unity_functions_equal_scalar_api() -> None:
    ang = np.random.default_rng(6).uniform(-400, 400, (50, 3))
    q = B.unity_euler_to_quat(ang)
    for a, qi in zip(ang, q):
        s = A.Quaternion.euler(*a)
        assert np.array_equal(qi, [s.x, s.y, s.z, s.w])
    e = B.quat_to_unity_euler(q)
    for qi, ei in zip(q, e):
        assert np.array_equal(ei, list(A.Quaternion(*qi).euler_angles))
    f = np.random.default_rng(7).normal(size=(50, 3))
    u = np.random.default_rng(8).normal(size=(50, 3))
    lr = B.look_rotation(f, u)
    ft = B.from_to_rotation(f, u)
    for i in range(50):
        s = A.Quaternion.look_rotation(f[i], u[i])
        assert np.array_equal(lr[i], [s.x, s.y, s.z, s.w])
        s = A.Quaternion.from_to_rotation(f[i], u[i])
        assert np.array_equal(ft[i], [s.x, s.y, s.z, s.w])
    # default up is +Y, degenerate forward is the identity (as the scalar function)
    assert np.array_equal(B.look_rotation([0.0, 0.0, 0.0]), [0, 0, 0, 1])


def test_interpolation_equals_scalar_api() -> None:
    p, q = unit_quats(40, 9), unit_quats(40, 10)
    a, b = unit_quats(40, 11), unit_quats(40, 12)
    t = np.linspace(-0.2, 1.2, 40)
    sl, nl = B.quat_slerp(p, q, t), B.quat_nlerp(p, q, t)
    sq = B.quat_squad(p, q, a, b, t)
    for i in range(40):
        for got, want in [
            (sl[i], A.slerp(p[i], q[i], t[i])),
            (nl[i], A.nlerp(p[i], q[i], t[i])),
            (sq[i], A.squad(p[i], q[i], a[i], b[i], t[i])),
        ]:
            assert np.allclose(got, [want.x, want.y, want.z, want.w], atol=1e-15, rtol=0)


def test_exp_log_inverse_conjugate() -> None:
    q = np.random.default_rng(13).normal(size=(30, 4))
    assert np.allclose(B.quat_exp(B.quat_log(q)), q, atol=1e-14)
    for i in range(30):
        s = A.Quaternion(*q[i])
        assert np.allclose(B.quat_log(q[i]), list(s.log()), atol=1e-15)
        assert np.allclose(B.quat_exp(q[i]), list(s.exp()), atol=1e-14, rtol=1e-14)
    one = B.quat_multiply(q, B.quat_inverse(q))
    assert np.allclose(one, [0, 0, 0, 1], atol=1e-15)
    c = B.quat_conjugate(q)
    assert np.array_equal(c[:, :3], -q[:, :3]) and np.array_equal(c[:, 3], q[:, 3])
    n = B.quat_normalize(q)
    assert np.allclose(np.linalg.norm(n, axis=1), 1, atol=1e-15)


def test_golden_trs_and_transforms_lecture() -> None:
    # Lecture: TRS((1,2,-3), Euler(0,45,0), 0.2) maps (5,0,0) to (1.707, 2, -3.707).
    q = B.unity_euler_to_quat([0.0, 45.0, 0.0])
    m = B.trs_matrix([1.0, 2.0, -3.0], q, [0.2, 0.2, 0.2])
    p = B.transform_points(m, [5.0, 0.0, 0.0])
    h = np.sqrt(0.5)
    assert np.allclose(p, [1 + h, 2, -3 - h], atol=1e-12)
    s = A.Matrix4x4.trs((1.0, 2.0, -3.0), A.Quaternion(*q), (0.2, 0.2, 0.2))
    assert np.array_equal(m, np.asarray(s))


def test_transforms_one_and_many_matrices() -> None:
    rng = np.random.default_rng(14)
    q = unit_quats(20, 15)
    t, s = rng.normal(size=(20, 3)), rng.uniform(0.5, 2, (20, 3))
    m = B.trs_matrix(t, q, s)
    pts = rng.normal(size=(20, 3))
    many = B.transform_points(m, pts)
    h = np.concatenate([pts, np.ones((20, 1))], axis=1)
    assert np.allclose(many, np.einsum("nij,nj->ni", m, h)[:, :3], atol=1e-14)
    one = B.transform_points(m[0], pts)
    assert np.allclose(one, pts @ m[0, :3, :3].T + m[0, :3, 3], atol=1e-14)
    vec = B.transform_vectors(m, pts)
    assert np.allclose(vec, np.einsum("nij,nj->ni", m[:, :3, :3], pts), atol=1e-14)
    proj = B.transform_points(m, pts, projective=True)
    assert np.allclose(proj, many, atol=1e-14)  # affine: w' = 1
    inv = B.affine_inverse(m)
    assert np.allclose(inv @ m, np.eye(4), atol=1e-13)
    for i in range(3):
        sm = A.Matrix4x4.from_rows(m[i])
        assert np.allclose(many[i], list(sm.multiply_point3x4(pts[i])), atol=1e-15)


@settings(max_examples=100, deadline=None)
@given(
    st.lists(st.floats(-1, 1), min_size=4, max_size=4).filter(lambda v: np.linalg.norm(v) > 1e-3)
)
def test_matrix_round_trip_property(v: list[float]) -> None:
    q = np.asarray(v) / np.linalg.norm(v)
    back = B.matrix_to_quat(B.quat_to_matrix(q))
    assert same_rotation(back, q, 1e-14)


# ------------------------------------------------------------------ shared rules


def test_float32_in_float32_out_and_close_to_float64() -> None:
    ang = np.random.default_rng(16).uniform(-3, 3, (100, 3))
    q64 = B.euler_to_quat(ang, "ZYX")
    q32 = B.euler_to_quat(ang.astype(np.float32), "ZYX")
    assert q32.dtype == np.float32 and q64.dtype == np.float64
    assert np.allclose(q32, q64, atol=1e-6)
    # Python scalars do not promote; arrays of float64 do
    assert B.quat_slerp(q32, q32[::-1].copy(), 0.5).dtype == np.float32
    assert B.quat_rotate(q32, np.ones(3)).dtype == np.float64
    assert B.quat_rotate(q32, np.ones(3, np.float32)).dtype == np.float32
    m32 = B.quat_to_matrix(q32)
    assert m32.dtype == np.float32 and np.allclose(m32, B.quat_to_matrix(q64), atol=1e-6)
    assert B.look_rotation(np.ones(3, np.float32)).dtype == np.float32


def test_float32_squad_with_coincident_inner_slerps_is_unit() -> None:
    # Regression (bench_batch, N = 10^6 float32): when slerp(q0, q1, t) and slerp(a0, b0, t)
    # agree to float32 rounding, their dot rounds to 1 and the outer arc has angle 0. The
    # result must then be that common quaternion (unit), not 0 (the old NumPy reference's
    # answer, which zeroed the numerator along with the angle).
    q0 = unit_quats(2000, 30).astype(np.float32)
    q1 = unit_quats(2000, 31).astype(np.float32)
    q1 = np.where(np.sum(q0 * q1, axis=1, keepdims=True) < 0, -q1, q1)
    t = np.random.default_rng(32).uniform(0, 1, 2000).astype(np.float32)
    inner = B.quat_slerp(q0, q1, t)
    got = B.quat_squad(q0, q1, q0, q1, t)  # both inner slerps are the same arc
    assert got.dtype == np.float32
    assert np.allclose(np.linalg.norm(got, axis=1), 1, atol=1e-6)
    assert same_rotation(got, inner, 1e-6)
    # the benchmark's failing element (|dot| of the two inner slerps rounds to 1)
    k = np.array(
        [
            [0.47670346, -0.8010974, 0.3340777, -0.13924386],
            [0.3769397, -0.05305922, 0.91907054, 0.10203185],
            [0.5007522, -0.63565034, 0.5832249, -0.07102488],
            [0.47739014, -0.41002038, 0.7771529, 0.00391868],
        ],
        np.float32,
    )
    r = B.quat_squad(k[0], k[1], k[2], k[3], np.float32(0.42822284))
    r64 = B.quat_squad(*k.astype(np.float64), 0.42822284)
    assert abs(abs(float(np.dot(r.astype(np.float64), r64))) - 1) < 1e-6


def test_fast_path_equals_general_path() -> None:
    # Contiguous native arrays of one dtype and one batch shape go straight to the kernel;
    # every other layout takes the general path. Both must give identical results/errors.
    q, p = unit_quats(50, 40), unit_quats(50, 41)
    for dt in (np.float64, np.float32):
        qd, pd = q.astype(dt), p.astype(dt)
        fast = B.quat_multiply(qd, pd)
        general = B.quat_multiply(np.asfortranarray(qd), pd.tolist() if dt == np.float64 else pd)
        assert np.array_equal(fast, general.astype(dt))
        out = np.empty((50, 4), dt)
        assert B.quat_multiply(qd, pd, out=out) is out and np.array_equal(out, fast)
        # a wrong out shape or dtype still raises (the general path's checks)
        with pytest.raises(ValueError):
            B.quat_multiply(qd, pd, out=np.empty((49, 4), dt))
        with pytest.raises(TypeError):
            B.quat_multiply(qd, pd, out=np.empty((50, 4), np.float16))
    # single objects and Python numbers (broadcast by the kernel) on the fast path
    m = B.trs_matrix([1.0, 2, 3], q[0], [2.0, 1, 0.5])
    pts = np.random.default_rng(42).normal(size=(50, 3))
    assert np.array_equal(B.transform_points(m, pts), B.transform_points(m.tolist(), pts))
    assert np.array_equal(B.quat_slerp(q, p, 0.25), B.quat_slerp(q, p, np.full(50, 0.25)))
    assert np.array_equal(B.quat_slerp(q[0], p, 1), B.quat_slerp(np.tile(q[0], (50, 1)), p, 1.0))
    bad = q.copy()
    bad[7] = 0
    with pytest.raises(ValueError, match="flat index 7"):
        B.quat_to_matrix(bad)
    with pytest.raises(ValueError, match="must have shape"):
        B.quat_to_matrix(q[:, :3].copy())


def test_direct_path_boundaries_keep_the_general_rules() -> None:
    """The compiled direct path (crates/armillary-py/src/batch.rs, `run`) takes only what
    needs no conversion; everything at its edges gives the general path's dtype and values."""
    q, p = unit_quats(20, 50), unit_quats(20, 51)
    q32, p32 = q.astype(np.float32), p.astype(np.float32)
    # dtype: weak Python numbers keep float32; a NumPy float64 scalar or array makes float64
    assert B.quat_slerp(q32, p32, 0.5).dtype == np.float32
    assert B.quat_slerp(q32, p32, 1).dtype == np.float32
    assert B.quat_slerp(q32, p32, np.float64(0.5)).dtype == np.float64
    assert B.quat_multiply(q32, p).dtype == np.float64
    assert B.quat_multiply(q, p32).dtype == np.float64
    np.testing.assert_array_equal(B.quat_slerp(q, p, 2**53), B.quat_slerp(q, p, float(2**53)))
    # single objects and equal batches go direct; broadcasting batches take the general path
    np.testing.assert_array_equal(B.quat_multiply(q[:1], p), B.quat_multiply(q[0], p))
    np.testing.assert_array_equal(
        B.quat_multiply(q.reshape(4, 5, 4), p[:5]),
        B.quat_multiply(q, np.tile(p[:5], (4, 1))).reshape(4, 5, 4),
    )
    assert B.quat_multiply(q[0], p[0]).shape == (4,)
    assert B.quat_magnitude(q[0]).shape == ()
    assert B.quat_multiply(q[:0], p[0]).shape == (0, 4)
    # out aliasing an input: computed as if from a copy (in place), also shifted by a row
    want = B.quat_multiply(q, p)
    a = q.copy()
    assert B.quat_multiply(a, p, out=a) is a
    np.testing.assert_array_equal(a, want)
    buf = np.concatenate([q, q[:1]])
    B.quat_multiply(buf[1:], p, out=buf[:20])  # out overlaps the input one row shifted
    np.testing.assert_array_equal(buf[:20], B.quat_multiply(np.concatenate([q, q[:1]])[1:], p))
    # subclasses and read-only inputs: the general path, the same numbers
    ro = q.copy()
    ro.flags.writeable = False
    np.testing.assert_array_equal(B.quat_multiply(ro, p), want)
    np.testing.assert_array_equal(B.quat_multiply(np.ma.masked_array(q), p), want)
    # a non-contiguous out is filled through a temporary
    big = np.zeros((20, 8))
    B.quat_multiply(q, p, out=big[:, ::2])
    np.testing.assert_array_equal(big[:, ::2], want)


def _misaligned(rows: int) -> np.ndarray:
    raw = np.zeros(8 * 4 * rows + 1, np.uint8)
    a = raw[1:].view(np.float64).reshape(rows, 4)
    a[:] = [0.0, 0.0, 0.6, 0.8]
    assert not a.flags.aligned and a.flags.c_contiguous
    return a


def test_misaligned_arrays_are_computed_not_a_panic() -> None:
    """A C-contiguous view at an odd byte offset is misaligned: rust-numpy refuses it as a
    slice, so the direct path (which would panic on it) leaves it to the general path, which
    copies it."""
    from armillary import Rotation

    mis = _misaligned(5)
    want = np.tile([0.0, 0.0, 0.6, 0.8], (5, 1))
    np.testing.assert_array_equal(B.quat_normalize(mis), want)
    out = _misaligned(5)
    assert B.quat_normalize(want, out=out) is out
    np.testing.assert_array_equal(out, want)
    np.testing.assert_allclose(Rotation.from_quat(mis).as_quat(), want)
    np.testing.assert_allclose(Rotation.from_rotvec(mis[:, :3]).magnitude(), 0.6)


def test_out_over_the_same_memory_through_another_object() -> None:
    """Two `np.frombuffer` views of one buffer have different base objects, which
    rust-numpy's borrow check does not connect: the address ranges are compared."""
    buf = bytearray(8 * 4 * 7)
    a = np.frombuffer(buf, np.float64, count=24).reshape(6, 4)
    a[:] = unit_quats(6, 60)
    b = unit_quats(6, 61)
    want = B.quat_multiply(a.copy(), b)
    o = np.frombuffer(buf, np.float64, count=24, offset=32).reshape(6, 4)
    B.quat_multiply(a, b, out=o)
    np.testing.assert_array_equal(o, want)


def test_out_may_be_an_ndarray_subclass(tmp_path) -> None:  # type: ignore[no-untyped-def]
    q, p = unit_quats(5, 62), unit_quats(5, 63)
    mm = np.memmap(tmp_path / "out.dat", np.float64, "w+", shape=(5, 4))
    assert B.quat_multiply(q, p, out=mm) is mm
    np.testing.assert_array_equal(mm, B.quat_multiply(q, p))


def test_integer_input_becomes_float64_bad_dtypes_raise() -> None:
    assert B.quat_to_matrix(np.array([0, 0, 0, 1])).dtype == np.float64
    with pytest.raises(TypeError, match="q"):
        B.quat_to_matrix(np.array(["a", "b", "c", "d"]))
    with pytest.raises(TypeError, match="q"):
        B.quat_to_matrix(np.array([object()] * 4))
    with pytest.raises(TypeError, match="q"):
        B.quat_to_matrix(np.ones(4, dtype=complex))


def test_wrong_shapes_name_the_argument() -> None:
    with pytest.raises(ValueError, match=r"q must have shape \(\.\.\., 4\), got \(3, 3\)"):
        B.quat_to_matrix(np.ones((3, 3)))
    with pytest.raises(ValueError, match=r"m must have shape \(\.\.\., 3, 3\)"):
        B.matrix_to_quat(np.ones((2, 4, 4)))
    with pytest.raises(ValueError, match="do not broadcast"):
        B.quat_multiply(np.ones((3, 4)), np.ones((2, 4)))
    with pytest.raises(ValueError, match="out must have shape"):
        B.quat_conjugate(np.ones((3, 4)), out=np.empty((4, 4)))
    with pytest.raises(TypeError, match="out must have dtype"):
        B.quat_conjugate(np.ones((3, 4)), out=np.empty((3, 4), np.float32))
    with pytest.raises(ValueError, match="sequence"):
        B.euler_to_quat(np.ones(3), "xyZ")


def test_broadcasting_shapes() -> None:
    q = unit_quats(15, 17).reshape(5, 1, 3, 4)
    p = unit_quats(6, 18).reshape(2, 3, 4)
    r = B.quat_multiply(q, p)
    assert r.shape == (5, 2, 3, 4)
    want = B.quat_multiply(*np.broadcast_arrays(q, p))
    assert np.array_equal(r, want)
    # one rotation against many vectors, and a stride-0 view
    v = np.random.default_rng(19).normal(size=(7, 3))
    assert B.quat_rotate(q[0, 0, 0], v).shape == (7, 3)
    bv = np.broadcast_to(v[0], (7, 3))
    assert np.array_equal(
        B.quat_rotate(q[0, 0, 0], bv), B.quat_rotate(q[0, 0, 0], v[:1].repeat(7, 0))
    )
    assert B.quat_slerp(q[0, 0, 0], p[0, 0], np.linspace(0, 1, 9)).shape == (9, 4)
    assert B.quat_to_matrix(np.zeros((0, 4))).shape == (0, 3, 3)


def test_out_noncontiguous_inplace_byteswapped() -> None:
    q = unit_quats(50, 20)
    want = B.quat_to_matrix(q)
    out = np.empty((50, 3, 3))
    assert B.quat_to_matrix(q, out=out) is out and np.array_equal(out, want)
    big = np.zeros((50, 3, 6))
    view = big[:, :, ::2]  # non-contiguous out
    assert B.quat_to_matrix(q, out=view) is view and np.array_equal(view, want)
    sw = q.astype(">f8")  # non-native byte order
    assert np.array_equal(B.quat_to_matrix(sw), want)
    # byte-swapped float32 is float32: computed and returned in float32, also into a
    # byte-swapped out=
    sw32 = q.astype(">f4")
    got32 = B.quat_to_matrix(sw32)
    assert got32.dtype == np.float32
    assert np.array_equal(got32, B.quat_to_matrix(q.astype(np.float32)))
    out_sw = np.empty((50, 3, 3), ">f4")
    assert B.quat_to_matrix(sw32, out=out_sw) is out_sw and np.array_equal(out_sw, got32)
    assert B.quat_multiply(sw32, sw32).dtype == np.float32
    nc = np.asfortranarray(q)
    assert np.array_equal(B.quat_to_matrix(nc), want)
    inplace = q.copy()
    ref = B.quat_multiply(q, q[::-1])
    assert B.quat_multiply(inplace, q[::-1], out=inplace) is inplace
    assert np.array_equal(inplace, ref)


def test_nan_propagates_degenerate_raises() -> None:
    q = unit_quats(4, 21)
    q[2, 1] = np.nan
    m = B.quat_to_matrix(q)
    assert np.isnan(m[2]).all() and not np.isnan(m[[0, 1, 3]]).any()
    a = B.quat_to_euler(q, "xyz")
    assert np.isnan(a[2]).all() and not np.isnan(a[[0, 1, 3]]).any()
    e = B.euler_to_quat([[0.0, np.inf, 0.0], [0.1, 0.2, 0.3]], "xyz")
    assert np.isnan(e[0]).all() and not np.isnan(e[1]).any()
    z = unit_quats(4, 22)
    z[3] = 0
    with pytest.raises(ValueError, match=r"q has zero length.*flat index 3"):
        B.quat_to_euler(z, "xyz")
    with pytest.raises(ValueError, match="zero length"):
        B.quat_to_rotvec(z)
    with pytest.raises(ValueError, match="not a rotation matrix"):
        B.matrix_to_quat(np.diag([1.0, 1.0, -1.0]))
    assert B.matrix_to_quat(np.diag([2.0, 2.0, 2.0]), tol=None).shape == (4,)
    with pytest.raises(ValueError, match="singular"):
        B.affine_inverse(np.diag([1.0, 0.0, 1.0, 1.0]))


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_look_and_from_to_rotation_give_nan_rows_for_non_finite_input(bad: float) -> None:
    # The Unity functions read a non-finite vector as a zero one (identity, or the
    # from-to fallback); the batch rule is NaN in, NaN out, row by row.
    f = np.array([[0.0, 0.0, 1.0], [0.0, bad, 1.0], [1.0, 0.0, 0.0]])
    up = np.array([[0.0, 1.0, 0.0], [0.0, 1.0, 0.0], [bad, 1.0, 0.0]])
    r = B.look_rotation(f, up)
    assert np.isnan(r[1:]).all() and np.array_equal(r[0], [0.0, 0.0, 0.0, 1.0])
    r = B.from_to_rotation(f, up)
    assert np.isnan(r[1:]).all() and not np.isnan(r[0]).any()
    # the degenerate finite cases keep Unity's answers
    assert np.array_equal(B.look_rotation([0.0, 0.0, 0.0]), [0.0, 0.0, 0.0, 1.0])
    assert np.array_equal(B.from_to_rotation([0.0, 0.0, 0.0], [0.0, 1.0, 0.0]), [0, 0, 0, 1])
    # float32 the same
    r32 = B.look_rotation(f.astype(np.float32), up.astype(np.float32))
    assert r32.dtype == np.float32 and np.isnan(r32[1:]).all()


def test_unit_quaternion_functions_use_their_input_as_given() -> None:
    # documented precondition (batch module docstring): not checked, not normalised
    assert np.array_equal(B.quat_rotate([0.0, 0.0, 0.0, 0.0], [1.0, 2.0, 3.0]), [1, 2, 3])
    assert np.allclose(B.quat_rotate([0.0, 0.0, 0.0, 2.0], [1.0, 2.0, 3.0]), [1, 2, 3])


def test_large_arrays_run_multithreaded_and_equal_small_calls() -> None:
    n = (1 << 15) * 3 + 5  # above the parallel threshold
    q = unit_quats(n, 23)
    ang = B.quat_to_euler(q, "ZXZ")
    parts = np.concatenate([B.quat_to_euler(q[i : i + 1000], "ZXZ") for i in range(0, n, 1000)])
    assert np.array_equal(ang, parts)
    bad = q.copy()
    bad[[70_000, 90_000]] = 0
    with pytest.raises(ValueError, match="flat index 70000"):
        B.quat_to_rotvec(bad)


def test_concurrent_threads_get_correct_results() -> None:
    qs = [unit_quats(50_000, s) for s in range(8)]
    want = [B.quat_to_matrix(q) for q in qs]
    with ThreadPoolExecutor(max_workers=8) as ex:
        got = list(ex.map(B.quat_to_matrix, qs))
        eul = list(ex.map(lambda q: B.quat_to_euler(q, "xyz"), qs))
    for g, w in zip(got, want):
        assert np.array_equal(g, w)
    for e, q in zip(eul, qs):
        assert same_rotation(B.euler_to_quat(e, "xyz"), q, 1e-14)


def test_axis_angle_batch_matches_the_scalar_functions():
    import armillary as am
    from armillary import batch

    rng = np.random.default_rng(5)
    q = rng.normal(size=(50, 4))
    aa = batch.quat_to_axis_angle(q, degrees=True)
    for row, qi in zip(aa, q):
        axis, angle = am.conversions.quat_to_axis_angle(tuple(qi), degrees=True)
        assert np.allclose(row[:3], list(axis), atol=1e-15) and abs(row[3] - angle) < 1e-12
    back = batch.axis_angle_to_quat(aa, degrees=True)
    for b, qi in zip(back, q):
        assert np.allclose(np.abs(b @ (qi / np.linalg.norm(qi))), 1, atol=1e-14)
    f32 = batch.quat_to_axis_angle(q.astype(np.float32))
    assert f32.dtype == np.float32
    with pytest.raises(ValueError, match="flat index 1"):
        batch.axis_angle_to_quat([[1, 0, 0, 1], [0, 0, 0, 1]])


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: B.euler_to_quat([1.0, 2.0, 3.0], 123), "seq must be a str"),
        (lambda: B.quat_to_euler([0.0, 0.0, 0.0, 1.0], ["x", "y", "z"]), "seq must be a str"),
        (
            lambda: B.euler_to_quat([1.0, 2.0, 3.0], "xyz", degrees="yes"),
            "degrees must be a bool",
        ),
        (lambda: B.quat_to_rotvec([0.0, 0.0, 0.0, 1.0], degrees=None), "degrees must be a bool"),
        (lambda: B.rotvec_to_quat([0.0, 0.0, 1.0], degrees=1), "degrees must be a bool"),
        (
            lambda: B.quat_to_axis_angle([0.0, 0.0, 0.0, 1.0], degrees="no"),
            "degrees must be a bool",
        ),
        (lambda: B.axis_angle_to_quat([0.0, 0.0, 1.0, 1.0], degrees=[]), "degrees must be a bool"),
        (lambda: B.matrix_to_quat(np.eye(3), tol="a"), "tol must be a number"),
    ],
)
def test_option_arguments_of_the_wrong_type_are_named(call: Any, message: str) -> None:
    with pytest.raises(TypeError, match=message):
        call()


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (
            lambda: B.quat_to_matrix(np.array([[0, 0, 0, 1]], dtype=object)),
            r"q must be .* dtype object",
        ),
        (lambda: B.quat_rotate([[0, 0, 0, 1]], [["a", "b", "c"]]), r"v must be .* dtype <U1"),
        (lambda: B.quat_to_matrix(np.zeros((1, 4), complex)), r"q must be .* dtype complex128"),
    ],
)
def test_non_numeric_inputs_name_the_argument(call: Any, message: str) -> None:
    with pytest.raises(TypeError, match=message):
        call()


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (
            lambda: B.quat_to_matrix([[0, 0, 0, 1], [0, 0, 1]]),
            r"q must be a numeric array.*inhomogeneous",
        ),
        (
            lambda: B.quat_multiply([[0, 0, 0, 1]], [[0, 0, 0, 1], [1]]),
            r"b must be a numeric array",
        ),
    ],
)
def test_ragged_inputs_are_value_errors_naming_the_argument(call: Any, message: str) -> None:
    """NumPy's and scipy's type for ragged input (``Rotation.from_quat`` raises it too)."""
    with pytest.raises(ValueError, match=message):
        call()


def test_read_only_out_is_refused_before_any_work() -> None:
    q = np.array([[0.0, 0.0, 0.0, 2.0]])
    out = np.zeros((1, 4))
    out.flags.writeable = False
    with pytest.raises(ValueError, match="out must be writeable"):
        B.quat_normalize(q, out=out)
    assert not out.any()


def test_huge_python_int_parameter_is_not_an_overflow_error() -> None:
    p = np.array([[0.0, 0.0, 0.0, 1.0]])
    with pytest.raises(TypeError, match="t must be"):
        B.quat_slerp(p, p, 10**400)
    np.testing.assert_allclose(B.quat_slerp(p, p, 2**60), p)


# ------------------------------------------------------------------ the kernel protocol


def test_each_kernel_takes_anything_and_hands_the_rest_to_the_general_path():
    """A compiled kernel called with arguments that need conversion (a list, an int array, a
    broadcast) converts them itself, through armillary.batch's general path."""
    from armillary import _core

    q = _core.batch_quat_inverse([[0, 0, 0, 2]])
    assert q.dtype == np.float64 and np.allclose(q, [[0, 0, 0, 0.5]])
    r = _core.batch_quat_rotate(np.eye(4, dtype=np.float32)[3], [[1, 2, 3]] * 2)
    assert r.dtype == np.float64 and r.shape == (2, 3)
    with pytest.raises(ValueError, match=r"q must have shape \(\.\.\., 4\), got \(3,\)"):
        _core.batch_quat_inverse([1, 2, 3])


def test_prepared_arguments_that_need_conversion_are_a_runtime_error():
    from armillary import _core

    with pytest.raises(RuntimeError, match="batch_quat_inverse: an input or out"):
        _core.batch_quat_inverse([[0, 0, 0, 1]], prepared=True)


def test_every_elementwise_kernel_has_its_public_function():
    """One declaration per kernel: `_core.batch_<name>` is `armillary.batch.<name>`."""
    from armillary import _core

    grouped = {"quat_mean", "quat_to_davenport", "matrix_to_quat_orthogonalized"}
    kernels = {n[len("batch_") :] for n in dir(_core) if n.startswith("batch_")} - grouped
    assert kernels == set(B.__all__)


def test_decompose_affine_equals_matrix4x4_decompose_row_by_row():
    from armillary import Matrix4x4

    g = np.random.default_rng(4)
    n = 130
    q = g.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    m = B.trs_matrix(g.normal(size=(n, 3)), q, g.uniform(0.2, 3, (n, 3)))
    m[:, :3, :3] += 0.1 * g.normal(size=(n, 3, 3))  # shear, and some negative determinants
    d = B.decompose_affine(m)
    assert d.translation.shape == d.scale.shape == d.shear.shape == (n, 3)
    assert d.rotation.shape == (n, 4)
    for i in range(n):
        e = Matrix4x4.from_rows(m[i]).decompose()
        assert np.array_equal(d.translation[i], tuple(e.translation))
        assert np.array_equal(d.rotation[i], tuple(e.rotation))
        assert np.array_equal(d.scale[i], tuple(e.scale))
        assert np.array_equal(d.shear[i], tuple(e.shear))
    bad = m[:3].copy()
    bad[1, :3, 1] = bad[1, :3, 0]  # two equal columns: singular
    with pytest.raises(ValueError, match="singular.*flat index 1"):
        B.decompose_affine(bad)
    bad = m[:3].copy()
    bad[2, 3] = [0.0, 0.0, 0.5, 1.0]
    with pytest.raises(ValueError, match="projective.*flat index 2"):
        B.decompose_affine(bad)
    bad = m[:3].copy()
    bad[0, 0, 0] = np.nan
    assert np.isnan(B.decompose_affine(bad).scale[0]).all()
    assert np.isfinite(B.decompose_affine(bad).scale[1:]).all()
