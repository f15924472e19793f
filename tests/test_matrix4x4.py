"""Matrix4x4: Unity's semantics, the lecture's numbers, properties, differentials.

Unity's semantics are in docs/unity-semantics.md §3; the section banners below cite its
subsections. Test names carry ``golden`` (G: verified Unity C# / docs / published tests) or
``model`` (M: the page's model of a native function) where they check one of its vectors.
"""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from armillary import Matrix4x4, Quaternion, Vector3, Vector4
from conftest import check_unity_spellings

TOL = 1e-5  # docs/unity-semantics.md §0.3: printed vectors are rounded to 5-6 digits


def rows(m: Matrix4x4) -> np.ndarray:
    return np.asarray(m)


def assert_rows(m: Matrix4x4, want, tol: float = TOL) -> None:
    np.testing.assert_allclose(rows(m), np.array(want, dtype=float), atol=tol, rtol=0)


def assert_vec(v, want, tol: float = TOL) -> None:
    np.testing.assert_allclose(np.asarray(v), np.array(want, dtype=float), atol=tol, rtol=0)


def m_1_16() -> Matrix4x4:
    return Matrix4x4((1, 2, 3, 4), (5, 6, 7, 8), (9, 10, 11, 12), (13, 14, 15, 16))


def euler(x: float, y: float, z: float) -> Quaternion:
    return Quaternion.euler(x, y, z)


TRS_90 = ((1, 2, 3), (0, 90, 0), (2, 2, 2))
TRS_102030 = ((1, 2, 3), (10, 20, 30), (2, 3, 4))


def trs(spec) -> Matrix4x4:
    pos, e, s = spec
    return Matrix4x4.trs(pos, euler(*e), s)


# ---------------------------------------- docs/unity-semantics.md §3.1 storage, indexers


def test_golden_3_1_indexers_and_rows_columns():
    m = m_1_16()
    assert m[0, 1] == 5
    assert m[1, 0] == 2
    assert m[6] == 7 and m.m21 == 7
    assert m[0] == 1 and m[1] == 2 and m[4] == 5 and m[12] == 13 and m[15] == 16
    assert m.get_row(0).equals(Vector4(1, 5, 9, 13))
    assert m.get_column(3).equals(Vector4(13, 14, 15, 16))
    assert m.get_position().equals(Vector3(13, 14, 15))


def test_named_fields_match_array_layout():
    m = m_1_16()
    a = np.asarray(m)
    for r in range(4):
        for c in range(4):
            assert getattr(m, f"m{r}{c}") == a[r, c] == m[r, c] == m[r + 4 * c]
    assert a.shape == (4, 4) and a.dtype == np.float64


def test_index_errors_deviate_from_unity_aliasing():
    m = m_1_16()
    # Unity: m[4, 0] silently aliases m[0, 1]; armillary raises (documented deviation).
    with pytest.raises(IndexError, match="row index must be 0..3, got 4"):
        m[4, 0]
    with pytest.raises(IndexError, match="column index must be 0..3, got -1"):
        m[0, -1]
    with pytest.raises(IndexError, match="Invalid matrix index: 16"):
        m[16]
    with pytest.raises(IndexError, match="Invalid matrix index: -1"):
        m[-1]
    with pytest.raises(TypeError, match="an int or a \\(row, column\\) pair, not str"):
        m["a"]
    with pytest.raises(IndexError, match="column index"):
        m.get_column(4)
    with pytest.raises(IndexError, match="row index"):
        m.get_row(4)
    with pytest.raises(IndexError, match="row index"):
        m.set_row(4, (1, 2, 3, 4))
    with pytest.raises(IndexError, match="column index"):
        m.set_column(-1, (1, 2, 3, 4))


def test_identity_and_zero():
    assert np.array_equal(rows(Matrix4x4.identity), np.eye(4))
    assert np.array_equal(rows(Matrix4x4.zero), np.zeros((4, 4)))


def test_set_row_column_trs_return_new_matrices():
    m = m_1_16()
    m2 = m.set_column(1, Vector4(0, 0, 0, 0))
    m3 = m.set_row(2, (7, 7, 7, 7))
    assert m.equals(m_1_16())  # unchanged
    assert m2.get_column(1).equals(Vector4.zero) and m2.get_column(0).equals(m.get_column(0))
    assert m3.get_row(2).equals(Vector4(7, 7, 7, 7)) and m3.get_row(1).equals(m.get_row(1))
    t = m.set_trs(*TRS_90[:1], euler(*TRS_90[1]), TRS_90[2])
    assert t.equals(trs(TRS_90))


# ---------------------------------------- docs/unity-semantics.md §3.2 products


def test_golden_3_2_products():
    m = m_1_16()
    assert (m * Vector4(1, 0, -1, 2)).equals(Vector4(18, 20, 22, 24))
    assert (m @ Vector4(1, 0, -1, 2)).equals(Vector4(18, 20, 22, 24))
    want = [[90, 202, 314, 426], [100, 228, 356, 484], [110, 254, 398, 542], [120, 280, 440, 600]]
    assert np.array_equal(rows(m * m), want)
    assert np.array_equal(rows(m @ m), want)


def test_golden_3_2_order_matters():
    ts = Matrix4x4.translate((1, 2, 3)) * Matrix4x4.scale((2, 2, 2))
    st_ = Matrix4x4.scale((2, 2, 2)) * Matrix4x4.translate((1, 2, 3))
    assert ts.get_position().equals(Vector3(1, 2, 3))
    assert ts.multiply_point((1, 1, 1)).equals(Vector3(3, 4, 5))
    assert st_.get_position().equals(Vector3(2, 4, 6))
    assert st_.multiply_point((1, 1, 1)).equals(Vector3(4, 6, 8))


def test_matmul_with_ndarray_falls_back_to_numpy():
    m = Matrix4x4.translate((1, 2, 3))
    out = m @ np.array([1.0, 1.0, 1.0, 1.0])
    assert isinstance(out, np.ndarray)
    np.testing.assert_array_equal(out, [2, 3, 4, 1])
    with pytest.raises(TypeError):
        m * 2.0
    with pytest.raises(TypeError):
        m * Vector3(1, 2, 3)


# ---------------------------------------- docs/unity-semantics.md §3.3 equality


def test_golden_3_3_equality_is_per_column_tolerant():
    a = Matrix4x4.identity
    # One column differs by 9e-6 in length: equal (squared 8.1e-11 < 1e-10).
    b = a.set_column(2, (0, 0, 1 + 9e-6, 0))
    assert a == b and not (a != b) and not a.equals(b)
    # 1.1e-5: not equal.
    c = a.set_column(2, (0, 0, 1 + 1.1e-5, 0))
    assert a != c
    # Per column, not per matrix: 4 columns each off by 9e-6 are still equal.
    d = Matrix4x4.from_rows(np.eye(4) + 9e-6 * np.eye(4))
    assert a == d
    # A single column with two components 8e-6 off: |d|^2 = 1.28e-10 -> not equal.
    e = a.set_column(0, (1 + 8e-6, 8e-6, 0, 0))
    assert a != e
    assert a.approx_equal(b, atol=1e-5) and not a.approx_equal(b)
    assert (a == "identity") is False


def test_equality_with_infinity_is_false():
    inf = Matrix4x4.scale((math.inf, 1, 1))
    assert inf != inf  # inf - inf = NaN: Unity's == is false
    assert inf.equals(inf)


# ---------------------------------------- docs/unity-semantics.md §3.4 Translate / Scale / Rotate


def test_lecture_translate_10_in_x():
    m = Matrix4x4.translate(Vector3(10, 0, 0))
    assert (m * Vector4(2, 6, -3, 1)).equals(Vector4(12, 6, -3, 1))
    assert m.m03 == 10 and m[12] == 10


def test_golden_3_4_rotate_elementary():
    assert_rows(
        Matrix4x4.rotate(euler(0, 0, 30)),
        [[0.86603, -0.5, 0, 0], [0.5, 0.86603, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
    )
    assert_rows(
        Matrix4x4.rotate(euler(30, 0, 0)),
        [[1, 0, 0, 0], [0, 0.86603, -0.5, 0], [0, 0.5, 0.86603, 0], [0, 0, 0, 1]],
    )
    assert_rows(
        Matrix4x4.rotate(euler(0, 30, 0)),
        [[0.86603, 0, 0.5, 0], [0, 1, 0, 0], [-0.5, 0, 0.86603, 0], [0, 0, 0, 1]],
    )


def test_lecture_euler_30_60_45_is_ry_rx_rz():
    ra = Matrix4x4.rotate(euler(30, 60, 45))
    rz = Matrix4x4.rotate(euler(0, 0, 45))
    rx = Matrix4x4.rotate(euler(30, 0, 0))
    ry = Matrix4x4.rotate(euler(0, 60, 0))
    assert ra == ry * rx * rz
    assert ra.approx_equal(ry * rx * rz, atol=1e-14)
    assert ra != rz * rx * ry  # another order is another rotation


def test_rotate_does_not_normalise():
    # docs/unity-semantics.md §3.4: the formula assumes a unit q; q = (0, 0, 0, 2) gives m00 = 1, no
    # rescale.
    assert Matrix4x4.rotate(Quaternion(0, 0, 0, 2)).equals(Matrix4x4.identity)
    m = Matrix4x4.rotate(Quaternion(0, 0, 2, 0))
    assert m.m00 == 1 - 2 * 4  # 1 - 2(y^2 + z^2)


# ---------------------------------------- docs/unity-semantics.md §3.5 MultiplyPoint & co


def test_lecture_trs_example_maps_5_0_0():
    m = Matrix4x4.trs(Vector3(1, 2, -3), euler(0, 45, 0), Vector3(0.2, 0.2, 0.2))
    assert_vec(m.multiply_point(Vector3(5, 0, 0)), [1.707107, 2, -3.707107], 1e-6)
    h = 0.5**0.5
    assert_vec(m.multiply_point((5, 0, 0)), [1 + h, 2, -3 - h], 1e-14)
    assert_vec(m.multiply_point3x4((5, 0, 0)), [1 + h, 2, -3 - h], 1e-14)


def test_lecture_trs_equals_translate_rotate_scale_and_not_srt():
    t, q, s = Vector3(1, 2, -3), euler(0, 45, 0), Vector3(0.2, 0.2, 0.2)
    m = Matrix4x4.trs(t, q, s)
    m2 = Matrix4x4.translate(t) * Matrix4x4.rotate(q) * Matrix4x4.scale(s)
    assert m == m2
    assert m.approx_equal(m2, atol=1e-15)
    srt = Matrix4x4.scale(s) * Matrix4x4.rotate(q) * Matrix4x4.translate(t)
    assert m != srt
    assert not m.multiply_point((5, 0, 0)).approx_equal(srt.multiply_point((5, 0, 0)), 1e-3)


def test_golden_3_5_point_vs_vector():
    m = trs(TRS_90)
    assert_vec(m.multiply_point((1, 0, 0)), [1, 2, 1])
    assert_vec(m.multiply_vector((1, 0, 0)), [0, 0, -2])
    assert_vec(m.multiply_point3x4((1, 0, 0)), [1, 2, 1])


def test_golden_3_5_projective_divide():
    p = Matrix4x4.perspective(90, 1, 1, 10)
    assert_vec(p.multiply_point3x4((2, -1, -5)), [2, -1, 3.888889])
    assert_vec(p.multiply_point((2, -1, -5)), [0.4, -0.2, 0.777778])


def test_multiply_point_unguarded_divide():
    # w' = 0: Unity divides anyway (±inf / NaN); docs/unity-semantics.md §3.5.
    p = Matrix4x4.perspective(90, 1, 1, 10)
    out = p.multiply_point((1, 0, 0))
    assert math.isinf(out.x)


def test_golden_3_5_transform_plane():
    n, d = Matrix4x4.translate((0, 2, 0)).transform_plane(Vector3.up, 0)
    assert n.equals(Vector3(0, 1, 0)) and d == -2


# ---------------------------------------- docs/unity-semantics.md §3.6 TRS


def test_golden_3_6_trs_rows():
    assert_rows(trs(TRS_90), [[0, 0, 2, 1], [0, 2, 0, 2], [-2, 0, 0, 3], [0, 0, 0, 1]])


def test_model_3_6_trs_rows_and_det():
    m = trs(TRS_102030)
    assert_rows(
        m,
        [
            [1.68699, -1.25524, 1.34730, 1],
            [0.98481, 2.55861, -0.69459, 2],
            [-0.42922, 0.93697, 3.70167, 3],
            [0, 0, 0, 1],
        ],
    )
    assert m.determinant == pytest.approx(24, abs=1e-12)


# ---------------------------------------- docs/unity-semantics.md §3.7-3.11


def test_golden_3_7_inverse():
    assert_rows(
        trs(TRS_90).inverse,
        [[0, 0, -0.5, 1.5], [0, 0.5, 0, -1], [0.5, 0, 0, -0.5], [0, 0, 0, 1]],
    )
    assert_rows(
        trs(TRS_102030).inverse,
        [
            [0.42175, 0.24620, -0.10731, -0.59224],
            [-0.13947, 0.28429, 0.10411, -0.74143],
            [0.08421, -0.04341, 0.23135, -0.69144],
            [0, 0, 0, 1],
        ],
    )
    m = Matrix4x4.from_rows([[2, 0, 0, 1], [0, 3, 0, 2], [1, 0, 4, 3], [0, 0, 0, 1]])
    assert m.determinant == 24
    assert_rows(
        m.inverse,
        [[0.5, 0, 0, -0.5], [0, 0.33333, 0, -0.66667], [-0.125, 0, 0.25, -0.625], [0, 0, 0, 1]],
    )
    assert m_1_16().inverse.equals(Matrix4x4.zero)
    # [COMM]: TRS(..., (1, 1, 0)).inverse is the zero matrix.
    assert Matrix4x4.trs((1, 2, 3), euler(10, 20, 30), (1, 1, 0)).inverse.equals(Matrix4x4.zero)


def test_golden_3_8_inverse3d_affine():
    m = trs(TRS_90)
    ok, inv = m.inverse3d_affine()
    assert ok is True and inv.approx_equal(m.inverse, atol=1e-15)
    s = Matrix4x4.scale((1, 1, 0))
    ok, res = s.inverse3d_affine()
    assert ok is False and res.equals(s)


def test_model_3_8_inverse3d_affine_ignores_last_row():
    p = Matrix4x4.translate((1, 2, 3)).set_row(3, (0, 0, -1, 0))
    ok, inv = p.inverse3d_affine()
    assert ok and inv.equals(Matrix4x4.translate((-1, -2, -3)))


def test_golden_3_9_transpose():
    m = m_1_16()
    assert np.array_equal(rows(m.transpose), rows(m).T)
    assert m.transpose.transpose.equals(m)


def test_golden_3_10_determinant():
    assert Matrix4x4.trs((0, 0, 0), euler(0, 0, 30), (2, 3, 4)).determinant == pytest.approx(24)
    assert Matrix4x4.scale((-1, 1, 1)).determinant == -1
    assert Matrix4x4.identity.determinant == 1
    assert Matrix4x4.zero.determinant == 0
    assert m_1_16().determinant == 0


def test_model_3_11_is_identity():
    assert Matrix4x4.identity.is_identity
    assert Matrix4x4.trs((0, 0, 0), Quaternion.identity, (1, 1, 1)).is_identity
    assert not Matrix4x4.zero.is_identity
    assert not Matrix4x4.translate((0, 0, 0.5)).is_identity


# ---------------------------------------- docs/unity-semantics.md §3.12 rotation / lossyScale


def test_model_3_12_rotation_and_lossy_scale():
    m = trs(TRS_102030)
    q = m.rotation
    assert q.approx_equal(Quaternion(0.127679, 0.144878, 0.239298, 0.951549), 1e-6, rotation=True)
    assert_vec(Matrix4x4.trs((0, 0, 0), euler(10, 20, 30), (2, 3, 4)).lossy_scale, [2, 3, 4], 1e-12)


def test_model_3_12_negative_scale_keeps_magnitudes_and_det_sign():
    m = Matrix4x4.trs((1, 2, 3), euler(10, 20, 30), (-2, 3, 4))
    s = m.lossy_scale
    assert_vec([abs(s.x), abs(s.y), abs(s.z)], [2, 3, 4], 1e-12)
    assert m.determinant < 0
    assert s.x * s.y * s.z < 0  # the mirror is carried (on z, by our model)
    # With the model's sign convention the matrix is rebuilt exactly.
    assert Matrix4x4.trs(m.get_position(), m.rotation, s).approx_equal(m, 1e-12)


def test_rotation_of_degenerate_matrices():
    q = euler(10, 20, 30)
    flat = Matrix4x4.trs((0, 0, 0), q, (1, 1, 0))
    assert flat.rotation.approx_equal(q, 1e-12, rotation=True)
    assert Matrix4x4.zero.rotation.equals(Quaternion.identity)


def test_model_3_12_valid_trs():
    assert trs(TRS_102030).valid_trs()
    assert Matrix4x4.trs((1, 2, 3), euler(1, 2, 3), (-1, 2, 0.5)).valid_trs()
    assert not Matrix4x4.perspective(60, 1.5, 0.3, 100).valid_trs()
    assert not Matrix4x4.shear(xy=0.5).valid_trs()
    assert not Matrix4x4.scale((1, 0, 1)).valid_trs()
    assert not Matrix4x4.scale((math.inf, 1, 1)).valid_trs()


# ---------------------------------------- docs/unity-semantics.md §3.13-3.17 projections, LookAt


def test_golden_3_13_perspective():
    assert_rows(
        Matrix4x4.perspective(60, 16 / 9, 0.3, 1000),
        [[0.97428, 0, 0, 0], [0, 1.73205, 0, 0], [0, 0, -1.00060, -0.60018], [0, 0, -1, 0]],
    )
    p = Matrix4x4.perspective(90, 1, 1, 10)
    assert_rows(p, [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1.22222, -2.22222], [0, 0, -1, 0]])
    assert_vec(p.multiply_point((0, 0, -1)), [0, 0, -1])
    assert_vec(p.multiply_point((0, 0, -10)), [0, 0, 1])
    assert_vec(p.multiply_point((1, 1, -1)), [1, 1, -1])
    assert_rows(
        Matrix4x4.perspective(math.degrees(1.6), 1.3333, 0.1, 100),
        [[0.72843, 0, 0, 0], [0, 0.97121, 0, 0], [0, 0, -1.002, -0.2002], [0, 0, -1, 0]],
    )


def test_golden_3_14_ortho():
    assert_rows(
        Matrix4x4.ortho(-10, 10, -10, 10, 0.3, 1000),
        [[0.1, 0, 0, 0], [0, 0.1, 0, 0], [0, 0, -0.0020006, -1.0006002], [0, 0, 0, 1]],
        1e-7,
    )
    assert_rows(
        Matrix4x4.ortho(-2, 1, -3, -1, -3, 7),
        [[0.66667, 0, 0, 0.33333], [0, 1, 0, 2], [0, 0, -0.2, -0.4], [0, 0, 0, 1]],
    )


def test_model_3_14_ortho_maps_box_corners():
    o = Matrix4x4.ortho(-2, 2, -1, 1, 0.1, 100)
    assert_vec(o.multiply_point((2, 1, -100)), [1, 1, 1], 1e-12)
    assert_vec(o.multiply_point((-2, -1, -0.1)), [-1, -1, -1], 1e-12)


def test_model_3_15_frustum():
    assert Matrix4x4.frustum(-1, 1, -1, 1, 1, 10) == Matrix4x4.perspective(90, 1, 1, 10)
    f = Matrix4x4.frustum(-0.3, -0.1, -0.2, 0.1, 0.1, 100)
    assert_rows(
        f, [[1, 0, -2, 0], [0, 0.66667, -0.33333, 0], [0, 0, -1.002, -0.2002], [0, 0, -1, 0]]
    )
    assert_vec(f.multiply_point((-0.3, -0.2, -0.1)), [-1, -1, -1], 1e-12)


def test_model_3_16_decompose_projection():
    assert_vec(Matrix4x4.perspective(90, 1, 1, 10).decompose_projection(), [-1, 1, -1, 1, 1, 10])
    assert_vec(
        Matrix4x4.perspective(60, 16 / 9, 0.3, 1000).decompose_projection(),
        [-0.30792, 0.30792, -0.17321, 0.17321, 0.3, 1000],
        1e-4,
    )
    ortho = (-2.0, 1.0, -3.0, -1.0, -3.0, 7.0)
    assert_vec(Matrix4x4.ortho(*ortho).decompose_projection(), ortho, 1e-12)


@pytest.mark.parametrize(
    ("fn", "args", "arg"),
    [
        (Matrix4x4.perspective, (60, 0, 1, 10), "aspect"),
        (Matrix4x4.perspective, (0, 1, 1, 10), "fov"),
        (Matrix4x4.perspective, (60, 1, 5, 5), "z_far"),
        (Matrix4x4.perspective, (60, 1, math.nan, 5), "z_near"),
        (Matrix4x4.ortho, (1, 1, 0, 1, 0, 1), "right"),
        (Matrix4x4.ortho, (0, 1, 2, 2, 0, 1), "top"),
        (Matrix4x4.frustum, (0, 1, 0, 1, 1, 1), "z_far"),
        (Matrix4x4.frustum, (0, math.inf, 0, 1, 1, 2), "right"),
    ],
)
def test_projection_degenerate_arguments_raise(fn, args, arg):
    with pytest.raises(ValueError, match=f"^{arg}"):
        fn(*args)


def test_golden_3_17_look_at():
    want3 = [[0, 0, 1, 0], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]]
    assert_rows(Matrix4x4.look_at((0, 0, 0), (1, 0, 0), Vector3.up), want3)
    m = Matrix4x4.look_at((1, 2, 3), (4, 2, 3), Vector3.up)
    want = np.array(want3, dtype=float)
    want[:3, 3] = [1, 2, 3]
    assert_rows(m, want)
    um = Matrix4x4.look_at(
        from_position=(0.3, -0.5, 3),
        to_position=(3.2, -3.1, 0.2),
        up=Vector3(0.3, 1, -3).normalized,
    )
    assert_rows(
        um,
        [
            [-0.77374, -0.18930, 0.60456, 0.3],
            [-0.57373, 0.61404, -0.54202, -0.5],
            [-0.26862, -0.76624, -0.58371, 3],
            [0, 0, 0, 1],
        ],
    )
    # DOC: LookAt == TRS(from, LookRotation(to - from, up), one); default up is +Y.
    q = Quaternion.look_rotation(Vector3(3, 1, -2), Vector3.up)
    assert Matrix4x4.look_at((1, 1, 1), (4, 2, -1)).approx_equal(
        Matrix4x4.trs((1, 1, 1), q, (1, 1, 1)), 1e-15
    )


# ---------------------------------------- construction, numpy, pickle


def test_constructor_takes_columns():
    m = Matrix4x4(Vector4(1, 2, 3, 4), [5, 6, 7, 8], (9, 10, 11, 12), np.array([13, 14, 15, 16]))
    assert m.equals(m_1_16())
    assert m[1, 0] == 2  # column 0 is (1, 2, 3, 4)


def test_from_rows_round_trips_numpy():
    a = np.arange(16.0).reshape(4, 4)
    m = Matrix4x4.from_rows(a)
    assert m[0, 1] == 1 and m[1, 0] == 4
    np.testing.assert_array_equal(np.asarray(m), a)
    assert Matrix4x4.from_rows(np.asarray(m)).equals(m)
    assert Matrix4x4.from_rows(a.tolist()).equals(m)
    assert np.asarray(m, dtype=np.float32).dtype == np.float32


def test_numpy_point_transform_matches_multiply_point3x4():
    m = trs(TRS_102030)
    p = np.array([0.5, -1.0, 2.0])
    via_np = np.asarray(m) @ np.append(p, 1.0)
    assert_vec(m.multiply_point3x4(p), via_np[:3], 1e-14)


def test_pickle_repr_str():
    m = trs(TRS_102030)
    m2 = pickle.loads(pickle.dumps(m))
    assert isinstance(m2, Matrix4x4) and m2.equals(m)
    r = repr(Matrix4x4.translate((1, 2, 3)))
    assert r.startswith("Matrix4x4.from_rows([[1.0, 0.0, 0.0, 1.0],")
    assert eval(r, {"Matrix4x4": Matrix4x4}).equals(Matrix4x4.translate((1, 2, 3)))  # noqa: S307
    s = str(Matrix4x4.translate((1, 2, 3)))
    assert s.splitlines()[0] == "1.00000\t0.00000\t0.00000\t1.00000"
    assert s.endswith("\n") and len(s.splitlines()) == 4


def test_immutable():
    m = Matrix4x4.identity
    with pytest.raises(AttributeError, match="'m00' is read-only .Matrix4x4 is immutable"):
        m.m00 = 2  # type: ignore[misc]
    with pytest.raises(TypeError):
        hash(m)


def test_format_applies_the_spec_to_each_element():
    m = Matrix4x4.translate((1.25, 2, 3))
    assert f"{m:.1f}".splitlines()[0] == "1.0\t0.0\t0.0\t1.2"
    assert f"{m:.2f}".splitlines() == [
        "1.00\t0.00\t0.00\t1.25",
        "0.00\t1.00\t0.00\t2.00",
        "0.00\t0.00\t1.00\t3.00",
        "0.00\t0.00\t0.00\t1.00",
    ]
    assert f"{m:.2f}".endswith("\n") and f"{m}" == format(m, "") == str(m)
    with pytest.raises(ValueError, match="Unknown format code"):
        format(m, "d")


def test_sequences_as_vector4_operands():
    m = Matrix4x4.translate((1, 2, 3))
    assert type(m * (1, 1, 1, 1)) is Vector4 and (m * (1, 1, 1, 1)).equals((2, 3, 4, 1))
    assert (m @ [1, 1, 1, 0]).equals((1, 1, 1, 0))
    with pytest.raises(ValueError, match="other must have exactly 4 components, got 3"):
        m * (1, 1, 1)  # noqa: B018
    with pytest.raises(ValueError, match="other contains NaN"):
        m * (1, 1, math.nan, 1)  # noqa: B018
    with pytest.raises(TypeError):
        m * {1, 2, 3, 4}  # type: ignore[operator]  # noqa: B018


def test_unity_spellings_name_the_snake_case_attribute():
    m = Matrix4x4.trs((1, 2, 3), Quaternion.euler(0, 90, 0), (1, 1, 1))
    with pytest.raises(
        AttributeError,
        match=r"^'Matrix4x4' has no attribute 'TRS'; armillary uses snake_case: Matrix4x4\.trs$",
    ):
        Matrix4x4.TRS  # type: ignore[attr-defined]  # noqa: B018
    for spelling, name in [
        ("SetTRS", "set_trs"),
        ("ValidTRS", "valid_trs"),
        ("MultiplyPoint3x4", "multiply_point3x4"),
        ("Inverse3DAffine", "inverse3d_affine"),
        ("isIdentity", "is_identity"),
        ("lossyScale", "lossy_scale"),
        ("GetColumn", "get_column"),
    ]:
        with pytest.raises(AttributeError, match=rf"snake_case: Matrix4x4\.{name}$"):
            getattr(m, spelling)
    assert check_unity_spellings(Matrix4x4, m) > 20


# ---------------------------------------- bad input


def test_constructor_rejects_nan_allows_inf():
    with pytest.raises(ValueError, match=r"^c2 contains NaN$"):
        Matrix4x4((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, math.nan, 0), (0, 0, 0, 1))
    with pytest.raises(ValueError, match=r"^Matrix4x4: rows contains NaN$"):
        Matrix4x4.from_rows(np.full((4, 4), math.nan))
    m = Matrix4x4((math.inf, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1))
    assert m.m00 == math.inf


def test_constructor_bad_shapes_and_types():
    with pytest.raises(ValueError, match=r"^c1 must have exactly 4 components, got 3$"):
        Matrix4x4((1, 0, 0, 0), (0, 1, 0), (0, 0, 1, 0), (0, 0, 0, 1))
    with pytest.raises(
        TypeError, match=r"^c0 must be a Vector4 \(a sequence of 4 numbers\), not str$"
    ):
        Matrix4x4("abcd", (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1))
    with pytest.raises(TypeError, match="c3 must be a Vector4"):
        Matrix4x4((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), 5)
    with pytest.raises(ValueError, match=r"^rows must be a 4x4 matrix, got 3 rows$"):
        Matrix4x4.from_rows(np.eye(3))
    with pytest.raises(ValueError, match=r"^rows\[1\] must have exactly 4 components, got 5$"):
        Matrix4x4.from_rows([[1, 2, 3, 4], [1, 2, 3, 4, 5], [1, 2, 3, 4], [1, 2, 3, 4]])
    with pytest.raises(TypeError, match="rows must be a 4x4 matrix"):
        Matrix4x4.from_rows(3.0)


@pytest.mark.parametrize(
    ("call", "exc", "msg"),
    [
        (lambda: Matrix4x4.translate((1, 2)), ValueError, r"^v must have exactly 3 components"),
        (lambda: Matrix4x4.translate("xyz"), TypeError, r"^v must be a Vector3 .*not str$"),
        (lambda: Matrix4x4.translate((1, "y", 3)), TypeError, r"^v must contain only numbers"),
        (lambda: Matrix4x4.scale((1, math.nan, 1)), ValueError, r"^v contains NaN$"),
        (lambda: Matrix4x4.rotate((0, 0, 1)), ValueError, r"^q must have exactly 4 components"),
        (lambda: Matrix4x4.rotate((0, 0, math.nan, 1)), ValueError, r"^q contains NaN$"),
        (lambda: Matrix4x4.trs((0, 0, 0), Quaternion.identity, (1, 1)), ValueError, r"^s must"),
        (lambda: Matrix4x4.trs(None, Quaternion.identity, (1, 1, 1)), TypeError, r"^pos must"),
        (lambda: Matrix4x4.look_at((0, 0, 0), (1, 1), None), ValueError, r"^to_position must"),
        (lambda: Matrix4x4.identity.multiply_point((1, 2)), ValueError, r"^p must have"),
        (lambda: Matrix4x4.identity.set_column(0, (1, 2)), ValueError, r"^v must have"),
        (lambda: Matrix4x4.identity.set_row(0, (1, 2, 3, math.nan)), ValueError, "v contains"),
    ],
)
def test_bad_arguments_name_the_argument(call, exc, msg):
    with pytest.raises(exc, match=msg):
        call()


# ---------------------------------------- properties (hypothesis)

finite = st.floats(-100, 100, allow_nan=False)
pos3 = st.tuples(finite, finite, finite)
scale_mag = st.floats(0.1, 10)
pos_scale = st.tuples(scale_mag, scale_mag, scale_mag)
signed_scale = st.tuples(
    *[st.tuples(scale_mag, st.sampled_from([-1.0, 1.0])).map(lambda t: t[0] * t[1])] * 3
)


@st.composite
def unit_quats(draw):
    v = np.array(draw(st.tuples(*[st.floats(-1, 1)] * 4)))
    n = np.linalg.norm(v)
    if n < 1e-3:
        v, n = np.array([0.0, 0.0, 0.0, 1.0]), 1.0
    return Quaternion(*(v / n))


@st.composite
def trs_mats(draw, scales=signed_scale):
    return Matrix4x4.trs(draw(pos3), draw(unit_quats()), draw(scales))


general = st.lists(st.floats(-10, 10, allow_nan=False), min_size=16, max_size=16).map(
    lambda v: Matrix4x4.from_rows(np.array(v).reshape(4, 4))
)


@settings(max_examples=150, deadline=None)
@given(trs_mats())
def test_inverse_times_m_is_identity(m):
    assert (m.inverse * m).approx_equal(Matrix4x4.identity, atol=1e-9)
    assert (m * m.inverse).approx_equal(Matrix4x4.identity, atol=1e-9)
    ok, inv = m.inverse3d_affine()
    assert ok and inv.approx_equal(m.inverse, atol=1e-9)


@settings(max_examples=150, deadline=None)
@given(general, general)
def test_det_of_product(a, b):
    da, db = a.determinant, b.determinant
    assert (a * b).determinant == pytest.approx(da * db, rel=1e-9, abs=1e-6)


@settings(max_examples=100, deadline=None)
@given(general)
def test_transpose_is_involution(m):
    assert m.transpose.transpose.equals(m)
    assert m.transpose.determinant == pytest.approx(m.determinant, rel=1e-9, abs=1e-6)


@settings(max_examples=150, deadline=None)
@given(pos3, unit_quats(), pos_scale)
def test_rotation_and_lossy_scale_recover_trs(t, q, s):
    m = Matrix4x4.trs(t, q, s)
    assert m.rotation.approx_equal(q, atol=1e-9, rotation=True)
    assert m.lossy_scale.approx_equal(s, atol=1e-9)
    assert m.get_position().approx_equal(t, atol=0)
    assert m.valid_trs()


@settings(max_examples=100, deadline=None)
@given(unit_quats(), unit_quats())
def test_rotate_is_a_homomorphism(p, q):
    assert (Matrix4x4.rotate(p) * Matrix4x4.rotate(q)).approx_equal(
        Matrix4x4.rotate(p * q), atol=1e-12
    )


# ---------------------------------------- differential (numpy, scipy)


@settings(max_examples=150, deadline=None)
@given(general)
def test_inverse_and_det_match_numpy(m):
    a = np.asarray(m)
    det = np.linalg.det(a)
    assert m.determinant == pytest.approx(det, rel=1e-9, abs=1e-9)
    if abs(det) > 1e-3 and np.linalg.cond(a) < 1e8:
        np.testing.assert_allclose(
            np.asarray(m.inverse), np.linalg.inv(a), rtol=1e-6, atol=1e-9 * np.linalg.cond(a)
        )


@settings(max_examples=150, deadline=None)
@given(unit_quats())
def test_rotate_matches_scipy(q):
    want = Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix()
    got = np.asarray(Matrix4x4.rotate(q))
    np.testing.assert_allclose(got[:3, :3], want, atol=1e-12)
    np.testing.assert_array_equal(got[3], [0, 0, 0, 1])
    np.testing.assert_array_equal(got[:3, 3], [0, 0, 0])


@settings(max_examples=100, deadline=None)
@given(trs_mats(pos_scale))
def test_rotation_matches_scipy_from_matrix(m):
    a = np.asarray(m)[:3, :3]
    r = a / np.linalg.norm(a, axis=0)
    want = Rotation.from_matrix(r).as_quat()
    q = m.rotation
    assert abs(abs(np.dot(want, [q.x, q.y, q.z, q.w])) - 1) < 1e-9


def test_multiply_rejects_nan_arguments():
    m = Matrix4x4.identity
    for f in (m.multiply_point, m.multiply_point3x4):
        with pytest.raises(ValueError, match=r"^p contains NaN$"):
            f((0, math.nan, 0))
    with pytest.raises(ValueError, match=r"^v contains NaN$"):
        m.multiply_vector((0, 0, math.nan))
