"""The batch kernels' branch-free fast forms agree with the checked scalar forms, bit for bit.

Many rows go through the vectorised fast form of a kernel, and a block of 64 rows holding a
special row (zero, tiny, huge, NaN, antipodal, ...) is recomputed by the checked form. A
single row always takes the checked form. So every row of a many-row call must equal the
same row computed alone — which tests the fast form, the block fallback and the boundaries
(special rows are put at the first, last and middle positions of blocks).
"""

from __future__ import annotations

import numpy as np
import pytest

from armillary import batch as B

# Positions around the 64-row block boundaries and the ends.
SPECIAL_AT = [0, 1, 62, 63, 64, 65, 127, 128, 199]


def _rows_alone(f, *arrays):
    """f applied to each row alone (the checked path), stacked."""
    n = len(arrays[0])
    return np.stack([f(*(a[i] for a in arrays)) for i in range(n)])


def _same_bits(a: np.ndarray, b: np.ndarray) -> None:
    assert a.shape == b.shape
    both_nan = np.isnan(a) & np.isnan(b)
    assert np.array_equal(a[~both_nan], b[~both_nan]), np.abs(a - b)[~both_nan].max()


def _with_specials(base: np.ndarray, specials: list[np.ndarray]) -> np.ndarray:
    out = base.copy()
    for pos, s in zip(SPECIAL_AT, specials * len(SPECIAL_AT)):
        out[pos] = s
    return out


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_rotvec_to_quat_fast_rows_equal_checked_rows(dtype):
    rng = np.random.default_rng(1)
    v = rng.normal(size=(200, 3)) * 2.0
    specials = [
        np.zeros(3),
        np.array([1e-9, 0.0, 0.0]),  # the series below θ = 1e-3
        np.array([0.0, 1e-3, 0.0]),  # at the series threshold
        np.array([4e6, 0.0, 0.0]),  # half angle beyond the reduced range (f32 and f64)
        np.array([1e200, 1.0, 0.0]),  # |v|² overflows (f64); inf in f32
        np.array([np.nan, 0.0, 0.0]),
        np.array([np.pi, 0.0, 0.0]),
    ]
    with np.errstate(over="ignore"):  # 1e200 is inf in float32
        v = _with_specials(v, specials).astype(dtype)
    _same_bits(B.rotvec_to_quat(v), _rows_alone(B.rotvec_to_quat, v))
    deg = _rows_alone(lambda r: B.rotvec_to_quat(r, True), v)
    _same_bits(B.rotvec_to_quat(v, degrees=True), deg)


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
@pytest.mark.parametrize("seq", ["xyz", "ZXZ", "yxz"])
def test_euler_to_quat_fast_rows_equal_checked_rows(dtype, seq):
    rng = np.random.default_rng(2)
    a = rng.uniform(-7, 7, size=(200, 3))
    specials = [
        np.array([3e6, 0.1, 0.2]),  # beyond the reduced range of the sine
        np.array([0.0, np.nan, 0.0]),
        np.array([-0.0, 0.0, 0.0]),
        np.array([np.pi / 2, np.pi / 2, -np.pi / 2]),
    ]
    a = _with_specials(a, specials).astype(dtype)
    _same_bits(B.euler_to_quat(a, seq), _rows_alone(lambda r: B.euler_to_quat(r, seq), a))


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_quat_to_matrix_fast_rows_equal_checked_rows_and_errors(dtype):
    rng = np.random.default_rng(3)
    q = rng.normal(size=(200, 4))
    specials = [np.array([np.nan, 0, 0, 1.0]), np.array([1e-15, 0, 0, 0]), np.array([3.0, 0, 0, 4])]
    q = _with_specials(q, specials).astype(dtype)
    _same_bits(B.quat_to_matrix(q), _rows_alone(B.quat_to_matrix, q))
    q[130] = 0.0  # a zero quaternion: an error naming the lowest such row
    q[150] = 0.0
    with pytest.raises(ValueError, match="130"):
        B.quat_to_matrix(q)


def test_matrix_to_quat_validated_fast_rows_equal_checked_rows_and_errors():
    rng = np.random.default_rng(4)
    q = rng.normal(size=(200, 4))
    m = B.quat_to_matrix(q)
    m[64] = np.nan
    _same_bits(B.matrix_to_quat(m), _rows_alone(B.matrix_to_quat, m))
    m[65] = np.diag([1.0, 1.0, -1.0])  # a reflection
    with pytest.raises(ValueError, match="65"):
        B.matrix_to_quat(m)
    m[65, 0, 0] = 1.5  # not orthonormal
    with pytest.raises(ValueError, match="65"):
        B.matrix_to_quat(m)


# Row counts around the 4- and 8-row transposes and the 64-row blocks of the staged inputs
# (batch/stage.rs).
STAGED_INPUT_COUNTS = [1, 2, 3, 4, 5, 7, 8, 9, 63, 64, 65, 127, 128, 129, 1000]


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
@pytest.mark.parametrize("tol", [1e-5, None])
def test_matrix_to_quat_staged_rows_equal_rows_alone_for_every_row_count(dtype, tol):
    # Rows of 9 are copied into columns a block at a time before the vectorised kernel reads
    # them; every count, NaN rows at block edges, non-contiguous and byte-swapped inputs
    # must give the bits of each row alone (the checked scalar form).
    rng = np.random.default_rng(16)
    q = rng.normal(size=(1000, 4))
    q[[1, 2, 3]] = [[1.0, 0, 0, 0], [0, 1.0, 0, 0], [0, 0, 1.0, 0]]  # each pivot case
    q[4] = [np.sqrt(0.5), 0, 0, np.sqrt(0.5)]  # a tie between m00 and the trace
    m = B.quat_to_matrix(q).astype(dtype)
    m[[0, 63, 64, 128, 999]] = np.nan
    f = lambda x: B.matrix_to_quat(x, tol=tol)  # noqa: E731
    alone = _rows_alone(f, m)
    for n in STAGED_INPUT_COUNTS:
        _same_bits(f(m[:n]), alone[:n])
    assert np.isnan(alone[[0, 63, 64, 128, 999]]).all() and not np.isnan(alone[1:63]).any()
    big = np.full((1000, 2, 3, 3), 7.0, dtype)
    big[:, 0] = m
    _same_bits(f(big[:, 0]), alone)  # non-contiguous
    _same_bits(f(m.astype(m.dtype.newbyteorder(">"))), alone)  # byte-swapped
    if tol is not None:
        for at in (5, 62, 65, 127, 998):  # no rotation: an error naming the row
            bad = m.copy()
            bad[at, 0, 0] = 1.5
            with pytest.raises(ValueError, match=str(at)):
                f(bad)


@pytest.mark.parametrize("op", ["quat_inverse", "quat_normalize"])
@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_inverse_and_normalize_staged_rows_equal_rows_alone_for_every_row_count(op, dtype):
    # float32 rows of 4 are read through staged columns and stored through transposes.
    rng = np.random.default_rng(17)
    q = rng.normal(size=(1000, 4))
    q[[7, 64, 130]] = np.nan
    q[200] = [1e-30, 0, 0, 0]  # outside the float32 range taken as it is: rescaled
    q = q.astype(dtype)
    f = getattr(B, op)
    alone = _rows_alone(f, q)
    for n in STAGED_INPUT_COUNTS:
        _same_bits(f(q[:n]), alone[:n])
    _same_bits(f(np.repeat(q, 2, axis=0)[::2]), alone)  # non-contiguous
    _same_bits(f(q.astype(q.dtype.newbyteorder(">"))), alone)  # byte-swapped
    out = np.zeros((1000, 8), dtype)[:, ::2]
    f(q, out=out)
    _same_bits(out, alone)
    zero = q.copy()
    zero[65] = 0.0  # a zero quaternion: an error naming the row
    with pytest.raises(ValueError, match="65"):
        f(zero)


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_euler_to_quat_staged_rows_equal_rows_alone_for_every_row_count(dtype):
    # float32 rows of 3 are read through staged columns, the quaternions stored through
    # transposes; float64 rows are read row by row.
    rng = np.random.default_rng(18)
    a = rng.uniform(-7, 7, size=(1000, 3))
    a[[0, 64, 999]] = [[3e6, 0.1, 0.2], [0.0, np.nan, 0.0], [-0.0, 0.0, 0.0]]
    a = a.astype(dtype)
    f = lambda x: B.euler_to_quat(x, "zxy", degrees=False)  # noqa: E731
    alone = _rows_alone(f, a)
    for n in STAGED_INPUT_COUNTS:
        _same_bits(f(a[:n]), alone[:n])
    _same_bits(f(np.repeat(a, 2, axis=0)[::2]), alone)  # non-contiguous
    _same_bits(f(a.astype(a.dtype.newbyteorder(">"))), alone)  # byte-swapped


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_slerp_and_squad_fast_rows_equal_checked_rows(dtype):
    rng = np.random.default_rng(5)
    p = rng.normal(size=(200, 4))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    q = rng.normal(size=(200, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    t = rng.uniform(-0.5, 1.5, 200)
    for pos in SPECIAL_AT[::3]:
        q[pos] = p[pos]  # θ = 0: the near-parallel fallback
    q[63] = -p[63]  # antipodal: the short way is θ = 0
    q[64] = p[64] + 1e-9  # θ ≈ 1e-9 < 1e-6
    t[65] = 1e7  # tθ beyond the reduced range
    t[1] = np.nan
    p, q, t = p.astype(dtype), q.astype(dtype), t.astype(dtype)
    _same_bits(B.quat_slerp(p, q, t), _rows_alone(B.quat_slerp, p, q, t))
    a0, b0 = B.quat_slerp(p, q, 0.3), B.quat_slerp(p, q, 0.6)
    _same_bits(B.quat_squad(p, q, a0, b0, t), _rows_alone(B.quat_squad, p, q, a0, b0, t))


def test_parallel_chunks_with_special_rows_equal_checked_rows():
    # above the threshold for rayon (2^15 rows): several chunks, specials near their seams
    n = 70_001
    rng = np.random.default_rng(6)
    v = rng.normal(size=(n, 3))
    idx = [0, 4095, 4096, 17_500, 35_000, 52_501, n - 1]
    v[idx] = [
        [0.0, 0.0, 0.0],
        [5e6, 0, 0],
        [np.nan, 0, 0],
        [1e-12, 0, 0],
        [0, 1e300, 0],
        [1, 2, 3],
        [0, 0, 0],
    ]
    fast = B.rotvec_to_quat(v)
    _same_bits(fast[idx], _rows_alone(B.rotvec_to_quat, v[idx]))
    sample = rng.integers(0, n, 300)
    _same_bits(fast[sample], _rows_alone(B.rotvec_to_quat, v[sample]))


@pytest.mark.parametrize(
    ("dtype", "angles", "tol"),
    [
        (np.float64, [0.5, 700.0, 2.5e6, 4e6, 1e12], 1e-15),
        (np.float32, [0.5, 700.0, 2500.0, 7000.0, 1e6], 2e-7),
    ],
)
def test_rotvec_and_euler_of_large_angles_match_the_c_library(dtype, angles, tol):
    # Beyond the reduced range of armillary's sine (1e6 rad in f64, 3000 rad in f32 for the
    # half angle) the C library's is used; either way the result is the true one.
    a = np.array(angles, dtype)
    h = a.astype(np.float64) / 2
    want = np.stack([np.sin(h), np.zeros_like(h), np.zeros_like(h), np.cos(h)], axis=1)
    rv = np.stack([a, np.zeros_like(a), np.zeros_like(a)], axis=1)
    for got in (B.rotvec_to_quat(rv), B.euler_to_quat(rv, "xyz")):
        assert got.dtype == dtype
        np.testing.assert_allclose(got, want, rtol=0, atol=tol)


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_quat_to_rotvec_fast_rows_equal_checked_rows(dtype):
    rng = np.random.default_rng(9)
    q = rng.normal(size=(200, 4))
    specials = [
        np.array([0.0, 0.0, 0.0, 1.0]),  # identity: the zero vector part takes the checked path
        np.array([1e-30, 0.0, 0.0, 1.0]),  # |v|² below the sqrt range (f64); 0 in f32
        np.array([0.0, 1.0, 0.0, -0.0]),  # 180°, w = −0
        np.array([0.3, -0.2, 0.1, -0.9]),  # w < 0: the w ≥ 0 representative
        np.array([np.nan, 0.0, 0.0, 1.0]),
        np.array([1e200, 0.0, 0.0, 1.0]),  # |v|² overflows (f64); inf in f32
    ]
    with np.errstate(over="ignore"):
        q = _with_specials(q, specials).astype(dtype)
    _same_bits(B.quat_to_rotvec(q), _rows_alone(B.quat_to_rotvec, q))
    deg = _rows_alone(lambda r: B.quat_to_rotvec(r, True), q)
    _same_bits(B.quat_to_rotvec(q, degrees=True), deg)


# Row counts around the 8-row tiles and 64-row blocks of the staged stores
# (batch/transpose.rs): partial tiles, partial blocks, one full block and a bit.
STAGED_COUNTS = [*range(1, 18), 63, 64, 65, 71, 72, 73, 127, 128, 129, 137]


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_staged_matrix_rows_land_in_place_for_every_row_count(dtype):
    rng = np.random.default_rng(11)
    q = rng.normal(size=(137, 4)).astype(dtype)
    t = rng.normal(size=(137, 3)).astype(dtype)
    s = rng.uniform(0.5, 2.0, size=(137, 3)).astype(dtype)
    m_alone = _rows_alone(B.quat_to_matrix, q)
    trs_alone = _rows_alone(B.trs_matrix, t, q, s)
    for n in STAGED_COUNTS:
        _same_bits(B.quat_to_matrix(q[:n]), m_alone[:n])
        _same_bits(B.trs_matrix(t[:n], q[:n], s[:n]), trs_alone[:n])
        # into an out= that is a view at an odd offset (not 64-byte aligned)
        buf = np.full((n + 1) * 9 + 1, np.nan, dtype)
        out = buf[1 : 1 + n * 9].reshape(n, 3, 3)
        B.quat_to_matrix(q[:n], out=out)
        _same_bits(out, m_alone[:n])
        assert np.isnan(buf[0]) and np.isnan(buf[1 + n * 9 :]).all()


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
@pytest.mark.parametrize("seq", ["xyz", "ZXY", "zxz", "YXY"])
def test_quat_to_euler_fast_rows_equal_checked_rows_and_errors(dtype, seq):
    rng = np.random.default_rng(12)
    q = rng.normal(size=(200, 4))
    h = np.sqrt(0.5)
    specials = [
        np.array([np.nan, 0, 0, 1.0]),
        np.array([1e-20, 2e-20, 0, 3e-20]),  # outside the f32 range taken as it is: rescaled
        np.array([1e35, 0, 2e35, 1e35]) if dtype == np.float64 else np.array([1e20, 0, 2e20, 1e20]),
        np.array([0.0, h, 0, h]),  # gimbal lock in some sequences
        np.array([h, 0, 0, h]),
        np.array([-0.0, -0.0, -0.0, 1.0]),
        np.array([0.0, 0.0, 1.0, -0.0]),
    ]
    q = _with_specials(q, specials).astype(dtype)
    f = lambda x: B.quat_to_euler(x, seq, degrees=True)  # noqa: E731
    _same_bits(f(q), _rows_alone(f, q))
    q[100] = 0.0  # a zero quaternion: an error naming the lowest such row
    with pytest.raises(ValueError, match="100"):
        f(q)


def _in_pieces(f, step: int, *arrays):
    """f over consecutive slices of ``step`` rows (each output below the streaming size)."""
    n = len(arrays[0])
    return np.concatenate([f(*(a[i : i + step] for a in arrays)) for i in range(0, n, step)])


def test_streamed_outputs_equal_the_same_rows_computed_in_small_pieces():
    # Outputs of 32 MiB or more are written with non-temporal stores (batch/stream.rs);
    # smaller ones are not. The big call must give the same bits, NaN rows included.
    n = 600_000  # quat->matrix f64: 43 MB out (a staged kernel), in pieces of 3.6 MB
    rng = np.random.default_rng(13)
    q = rng.normal(size=(n, 4))
    q[[5, 64 * 1000 + 3, n - 1]] = np.nan  # NaN rows inside streamed blocks and at the end
    big = B.quat_to_matrix(q)
    _same_bits(big, _in_pieces(B.quat_to_matrix, 50_000, q))
    assert np.isnan(big[5]).all() and np.isnan(big[n - 1]).all()
    m = 1_200_000  # multiply f64: 38 MB out, a direct (unstaged) kernel
    a = rng.normal(size=(m, 4))
    b = rng.normal(size=(m, 4))
    _same_bits(B.quat_multiply(a, b), _in_pieces(B.quat_multiply, 100_000, a, b))
    q32 = np.tile(q.astype(np.float32)[:250_000], (4, 1))  # quat->matrix f32: 36 MB out
    _same_bits(B.quat_to_matrix(q32), _in_pieces(B.quat_to_matrix, 100_000, q32))


# Row counts around the 64-row blocks, the tails, and rayon's split at 2^15 rows.
ONE_ROTATION_COUNTS = [0, 1, 2, 7, 63, 64, 65, 127, 128, 129, 2**15 - 1, 2**15, 2**15 + 1]


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_one_rotation_for_many_vectors_equals_the_rotation_repeated(dtype):
    # One quaternion for many vectors is turned into its matrix once and the vectors stream
    # through the one-matrix loop; the bits are those of the rotation given per row, of
    # transform_vectors with that rotation's 4x4, and of Rotation.apply.
    from armillary import Quaternion, Rotation, Vector3

    rng = np.random.default_rng(14)
    q1 = np.array([0.1, -0.7, 0.3, 0.6], dtype)
    m4 = np.eye(4, dtype=dtype)
    m4[:3, :3] = B.quat_to_matrix(q1 / np.linalg.norm(q1))
    u1 = (q1 / np.linalg.norm(q1)).astype(dtype)
    for n in ONE_ROTATION_COUNTS:
        v = rng.normal(size=(n, 3)).astype(dtype)
        if n > 65:
            v[[0, 64, n - 1]] = np.nan  # NaN rows at a block's start and at the end
        each = B.quat_rotate(np.repeat(q1[None], n, 0), v)
        for q in (q1, q1[None]):  # shape (4,) and (1, 4)
            _same_bits(B.quat_rotate(q, v), each)
        _same_bits(B.transform_vectors(m4, v), B.transform_vectors(np.repeat(m4[None], n, 0), v))
        if n and dtype == np.float64:
            _same_bits(Rotation.from_quat(u1).apply(v), B.quat_rotate(u1, v))
    v = rng.normal(size=(129, 3))
    got = B.quat_rotate(q1.astype(np.float64), v)
    qs = Quaternion(*q1.astype(np.float64))
    for i in (0, 63, 64, 128):  # the scalar product, q * v
        assert tuple(got[i]) == tuple(qs * Vector3(*v[i]))
    # non-contiguous and byte-swapped vectors, into a non-contiguous out
    big = rng.normal(size=(260, 3)).astype(dtype)
    want = B.quat_rotate(q1, np.ascontiguousarray(big[::2]))
    _same_bits(B.quat_rotate(q1, big[::2]), want)
    _same_bits(B.quat_rotate(q1, big[::2].astype(big.dtype.newbyteorder(">"))), want)
    out = np.zeros((130, 6), dtype)[:, ::2]
    B.quat_rotate(q1, big[::2], out=out)
    _same_bits(out, want)
    # a NaN quaternion: every row NaN
    assert np.isnan(B.quat_rotate(np.array([np.nan, 0, 0, 1], dtype), big)).all()


def test_one_rotation_streamed_output_equals_small_pieces():
    # 1.5e6 rows of f64: a 36 MB output, written with non-temporal stores (batch/stream.rs)
    n = 1_500_000
    rng = np.random.default_rng(15)
    v = rng.normal(size=(n, 3))
    v[[3, 64 * 700 + 5, n - 1]] = np.nan
    q1 = np.array([0.1, -0.7, 0.3, 0.6])
    big = B.quat_rotate(q1, v)
    _same_bits(big, _in_pieces(lambda x: B.quat_rotate(q1, x), 100_000, v))
    assert np.isnan(big[n - 1]).all() and not np.isnan(big[n - 2]).any()
