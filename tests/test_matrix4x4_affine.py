"""The lecture's reflection and shear matrices, and the exact T·R·S·H decomposition."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from armillary import Decomposition, Matrix4x4, Quaternion, Vector3


def assert_vec(v, want, tol: float = 1e-12) -> None:
    np.testing.assert_allclose(np.asarray(v), np.array(want, dtype=float), atol=tol, rtol=0)


# ---------------------------------------------------------------- reflection


@pytest.mark.parametrize(
    ("normal", "point", "image"),
    [
        ((1, 0, 0), (1, 2, 3), (-1, 2, 3)),  # about the yz-plane x = 0
        ((0, 1, 0), (1, 2, 3), (1, -2, 3)),  # about the xz-plane y = 0
        ((0, 0, 1), (1, 2, 3), (1, 2, -3)),  # about the xy-plane z = 0
        ((0, 0, -5), (1, 2, 3), (1, 2, -3)),  # the normal's length and sign do not matter
    ],
)
def test_lecture_reflections_about_coordinate_planes(normal, point, image):
    m = Matrix4x4.reflection(normal)
    assert m.multiply_point(point).equals(Vector3(*image))
    assert m.determinant == -1
    assert (m * m).equals(Matrix4x4.identity)


def test_lecture_point_reflection_through_origin():
    m = Matrix4x4.reflection()
    assert m.multiply_point((1, -2, 3)).equals(Vector3(-1, 2, -3))
    assert m.determinant == -1  # odd dimension: -I has det (-1)^3
    assert m.equals(Matrix4x4.scale((-1, -1, -1)))  # the lecture's Scale(-1, -1, -1) is right
    assert Matrix4x4.reflection(None).equals(m)


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_lecture_reflection_by_scale_with_zeros_is_a_projection(axis):
    # The lecture writes "reflection about x = 0" as Scale(-1, 0, 0): that collapses the
    # other two axes (det 0, rank 1). The reflection is Scale(-1, 1, 1) (det -1).
    s = [0.0, 0.0, 0.0]
    s[axis] = -1.0
    wrong = Matrix4x4.scale(s)
    assert wrong.determinant == 0
    p = wrong.multiply_point((1, 2, 3))
    assert sum(1 for c in p if c == 0) == 2  # two coordinates lost
    n = [0, 0, 0]
    n[axis] = 1
    right = [1.0, 1.0, 1.0]
    right[axis] = -1.0
    assert Matrix4x4.reflection(n).equals(Matrix4x4.scale(right))


@st.composite
def normals(draw):
    v = np.array(draw(st.tuples(*[st.floats(-10, 10)] * 3)))
    if np.linalg.norm(v) < 1e-3:
        v = np.array([0.0, 1.0, 0.0])
    return v


@settings(max_examples=150, deadline=None)
@given(normals(), st.tuples(*[st.floats(-10, 10)] * 3))
def test_reflection_is_householder(n, p):
    m = Matrix4x4.reflection(n)
    u = n / np.linalg.norm(n)
    np.testing.assert_allclose(np.asarray(m)[:3, :3], np.eye(3) - 2 * np.outer(u, u), atol=1e-14)
    assert m.determinant == pytest.approx(-1, abs=1e-12)
    assert (m * m).approx_equal(Matrix4x4.identity, atol=1e-12)
    # The normal flips, points of the plane stay.
    assert_vec(m.multiply_vector(u), -u)
    p = np.array(p)
    in_plane = p - np.dot(p, u) * u
    assert_vec(m.multiply_point(in_plane), in_plane, 1e-11)


def test_reflection_bad_normal():
    with pytest.raises(ValueError, match=r"^normal has zero length"):
        Matrix4x4.reflection((0, 0, 0))
    with pytest.raises(ValueError, match=r"^normal contains NaN$"):
        Matrix4x4.reflection((0, math.nan, 1))
    with pytest.raises(ValueError, match=r"^normal must be finite"):
        Matrix4x4.reflection((0, math.inf, 1))
    with pytest.raises(ValueError, match=r"^normal must have exactly 3 components"):
        Matrix4x4.reflection((0, 1))


# ---------------------------------------------------------------- shear


def test_lecture_shear_xy_45():
    h = Matrix4x4.shear_xy(45)
    assert_vec(h.multiply_point((0, 1, 0)), [1, 1, 0], 1e-15)
    assert_vec(h.multiply_point((0, 2, 5)), [2, 2, 5], 1e-15)
    assert h.m01 == pytest.approx(1, abs=1e-15)
    assert h.determinant == pytest.approx(1)


def test_shear_xy_known_angles():
    assert Matrix4x4.shear_xy(90).approx_equal(Matrix4x4.identity, atol=1e-15)
    assert Matrix4x4.shear_xy(30).m01 == pytest.approx(math.sqrt(3), rel=1e-14)
    assert Matrix4x4.shear_xy(135).m01 == pytest.approx(-1, rel=1e-14)
    # The lecture's inverse reading: cot θ = (x' - x) / y.
    h = Matrix4x4.shear_xy(60)
    p = h.multiply_point((0.5, 2, 0))
    assert math.degrees(math.atan2(2, p.x - 0.5)) == pytest.approx(60)


@pytest.mark.parametrize("theta", [0, 180, -180, 360, 720])
def test_shear_xy_degenerate_angles(theta):
    with pytest.raises(ValueError, match=r"^theta: .*multiple of 180"):
        Matrix4x4.shear_xy(theta)


def test_shear_xy_nan():
    with pytest.raises(ValueError, match="theta_degrees contains NaN"):
        Matrix4x4.shear_xy(math.nan)
    with pytest.raises(ValueError, match="theta must be finite"):
        Matrix4x4.shear_xy(math.inf)


@pytest.mark.parametrize(
    ("name", "row", "col"),
    [("xy", 0, 1), ("xz", 0, 2), ("yx", 1, 0), ("yz", 1, 2), ("zx", 2, 0), ("zy", 2, 1)],
)
def test_general_shear_factor_ab_adds_b_to_a(name, row, col):
    h = Matrix4x4.shear(**{name: 0.75})
    want = np.eye(4)
    want[row, col] = 0.75
    np.testing.assert_array_equal(np.asarray(h), want)
    e = [0.0, 0.0, 0.0]
    e[col] = 2.0
    img = h.multiply_point(e)
    assert img[row] == 1.5 and img[col] == 2.0


def test_general_shear_matches_shear_xy():
    assert Matrix4x4.shear(xy=1 / math.tan(math.radians(30))).approx_equal(
        Matrix4x4.shear_xy(30), atol=1e-15
    )
    assert Matrix4x4.shear().equals(Matrix4x4.identity)
    with pytest.raises(ValueError, match="^zy contains NaN$"):
        Matrix4x4.shear(zy=math.nan)


# ---------------------------------------------------------------- decomposition


def test_decompose_known_answer():
    q = Quaternion.euler(10, 20, 30)
    h = Matrix4x4.shear(xy=0.5, xz=-0.25, yz=2)
    m = Matrix4x4.trs((1, 2, 3), q, (2, 3, 4)) * h
    d = m.decompose()
    assert isinstance(d, Decomposition)
    assert d.translation.equals(Vector3(1, 2, 3))
    assert d.rotation.approx_equal(q, atol=1e-12, rotation=True)
    assert_vec(d.scale, [2, 3, 4])
    assert_vec(d.shear, [0.5, -0.25, 2])
    assert Matrix4x4.compose(*d).approx_equal(m, atol=1e-13)


def test_decompose_trs_has_no_shear():
    q = Quaternion.euler(-40, 75, 190)
    d = Matrix4x4.trs((5, -6, 7), q, (0.5, 8, 2)).decompose()
    assert_vec(d.scale, [0.5, 8, 2])
    assert_vec(d.shear, [0, 0, 0])
    assert d.rotation.approx_equal(q, atol=1e-12, rotation=True)


def test_decompose_negative_determinant_goes_to_scale_z():
    for s in [(-1, 1, 1), (1, -1, 1), (1, 1, -1), (-1, -1, -1)]:
        d = Matrix4x4.scale(s).decompose()
        assert d.scale.x > 0 and d.scale.y > 0 and d.scale.z < 0
        assert abs(d.rotation.norm() - 1) < 1e-15
        assert Matrix4x4.compose(*d).approx_equal(Matrix4x4.scale(s), atol=1e-15)
    d = Matrix4x4.reflection((1, 2, 3)).decompose()
    assert d.scale.z < 0 and Matrix4x4.compose(*d).approx_equal(
        Matrix4x4.reflection((1, 2, 3)), atol=1e-15
    )


def test_decompose_rejects_non_affine_and_singular():
    with pytest.raises(ValueError, match=r"^matrix: the last row is .*not \(0, 0, 0, 1\)"):
        Matrix4x4.perspective(60, 1, 0.3, 100).decompose()
    with pytest.raises(ValueError, match=r"^matrix: the 3x3 block is singular \(column 2"):
        Matrix4x4.scale((1, 1, 0)).decompose()
    with pytest.raises(ValueError, match=r"singular \(column 0 is zero\)"):
        Matrix4x4.scale((0, 1, 1)).decompose()
    with pytest.raises(ValueError, match=r"singular \(column 1 is zero or parallel"):
        Matrix4x4.from_rows([[1, 2, 0, 0], [2, 4, 0, 0], [3, 6, 1, 0], [0, 0, 0, 1]]).decompose()
    with pytest.raises(ValueError, match=r"singular \(column 2 is zero or lies in the plane"):
        Matrix4x4.from_rows([[1, 0, 1, 0], [0, 1, 1, 0], [0, 0, 0, 0], [0, 0, 0, 1]]).decompose()
    with pytest.raises(ValueError, match=r"^matrix must be finite"):
        Matrix4x4.scale((math.inf, 1, 1)).decompose()


def test_lecture_reflection_by_scale_cannot_be_decomposed():
    with pytest.raises(ValueError, match="singular"):
        Matrix4x4.scale((-1, 0, 0)).decompose()


def test_decomposition_object():
    d = Matrix4x4.trs((1, 2, 3), Quaternion.identity, (2, 2, 2)).decompose()
    t, r, s, h = d
    assert len(d) == 4
    assert d[0].equals(t) and d[-1].equals(h) and d[2].equals(s) and d[1].equals(r)
    with pytest.raises(IndexError):
        d[4]
    assert repr(d).startswith("Decomposition(translation=Vector3(1.0, 2.0, 3.0), rotation=")
    with pytest.raises(AttributeError):
        d.scale = Vector3(1, 1, 1)  # type: ignore[misc]
    d2 = pickle.loads(pickle.dumps(d))
    assert all(a.equals(b) for a, b in zip(d, d2))


def test_compose_defaults_and_errors():
    q = Quaternion.euler(10, 20, 30)
    assert Matrix4x4.compose((1, 2, 3), q, (2, 3, 4)).approx_equal(
        Matrix4x4.trs((1, 2, 3), q, (2, 3, 4)), atol=1e-15
    )
    # The rotation is normalised (TRS would not).
    assert Matrix4x4.compose((0, 0, 0), (0, 0, 0, 3), (1, 1, 1)).approx_equal(
        Matrix4x4.identity, atol=0
    )
    with pytest.raises(ValueError, match=r"^rotation has zero length"):
        Matrix4x4.compose((0, 0, 0), (0, 0, 0, 0), (1, 1, 1))
    with pytest.raises(ValueError, match=r"^shear must have exactly 3 components"):
        Matrix4x4.compose((0, 0, 0), q, (1, 1, 1), (1, 2))
    with pytest.raises(ValueError, match=r"^scale contains NaN$"):
        Matrix4x4.compose((0, 0, 0), q, (1, math.nan, 1))


finite = st.floats(-100, 100, allow_nan=False)
mag = st.floats(0.1, 10)
signed = st.tuples(mag, st.sampled_from([-1.0, 1.0])).map(lambda t: t[0] * t[1])
shear_f = st.floats(-2, 2, allow_nan=False)


@st.composite
def unit_quats(draw):
    v = np.array(draw(st.tuples(*[st.floats(-1, 1)] * 4)))
    n = np.linalg.norm(v)
    if n < 1e-3:
        v, n = np.array([0.0, 0.0, 0.0, 1.0]), 1.0
    return Quaternion(*(v / n))


@st.composite
def affine_mats(draw):
    """Random affine matrices incl. shear in every slot and negative determinants."""
    m = Matrix4x4.trs(
        draw(st.tuples(*[finite] * 3)),
        draw(unit_quats()),
        draw(st.tuples(signed, signed, signed)),
    )
    return m * Matrix4x4.shear(*draw(st.tuples(*[shear_f] * 6)))


@settings(max_examples=200, deadline=None)
@given(affine_mats())
def test_compose_decompose_round_trip(m):
    a = np.asarray(m)
    if np.linalg.cond(a[:3, :3]) > 1e6:
        return  # nearly singular draws say nothing about exactness
    d = m.decompose()
    back = Matrix4x4.compose(*d)
    scale = max(1.0, np.abs(a).max())
    assert back.approx_equal(m, atol=1e-11 * scale * np.linalg.cond(a[:3, :3]))
    assert abs(d.rotation.norm() - 1) < 1e-12
    assert d.scale.x > 0 and d.scale.y > 0
    assert (d.scale.z < 0) == (m.determinant < 0)
    assert (
        d.scale.x * d.scale.y * d.scale.z
        == pytest.approx(np.linalg.det(a[:3, :3]), rel=1e-9)  # det H = det R = 1
    )


@settings(max_examples=150, deadline=None)
@given(affine_mats())
def test_decompose_matches_numpy_qr(m):
    a = np.asarray(m)[:3, :3]
    if np.linalg.cond(a) > 1e6:
        return
    q, r = np.linalg.qr(a)
    # Make diag(R) positive on the first two axes (QR is unique up to these signs).
    signs = np.sign(np.diag(r))
    signs[2] = np.sign(np.linalg.det(q)) * signs[0] * signs[1]  # keep Q' proper (det +1)
    r = signs[:, None] * r
    d = m.decompose()
    assert_vec(d.scale, np.diag(r), 1e-9 * max(1.0, np.abs(r).max()))
    want_shear = [r[0, 1] / r[0, 0], r[0, 2] / r[0, 0], r[1, 2] / r[1, 1]]
    assert_vec(d.shear, want_shear, 1e-7)


@settings(max_examples=100, deadline=None)
@given(st.tuples(*[finite] * 3), unit_quats(), st.tuples(mag, mag, mag))
def test_decompose_recovers_trs(t, q, s):
    d = Matrix4x4.trs(t, q, s).decompose()
    assert d.translation.approx_equal(t, atol=0)
    assert d.rotation.approx_equal(q, atol=1e-9, rotation=True)
    assert d.scale.approx_equal(s, atol=1e-9)
    assert d.shear.approx_equal((0, 0, 0), atol=1e-9)
