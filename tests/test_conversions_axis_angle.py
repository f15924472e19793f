"""Axis/angle, rotation vectors (Rodrigues) and rotation-matrix checks."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import armillary as ar
from armillary import Quaternion, Vector3

comp = st.floats(-10, 10, allow_nan=False)
vec = st.tuples(comp, comp, comp)
small = st.floats(-3.1, 3.1, allow_nan=False)
rotvecs = st.tuples(small, small, small).filter(lambda v: 1e-9 < np.linalg.norm(v) < 3.1)
quats = st.tuples(comp, comp, comp, comp).filter(lambda q: np.linalg.norm(q) > 1e-3)


def rot_angle(q1, q2) -> float:
    a, b = np.asarray(q1, float), np.asarray(q2, float)
    a, b = a / np.linalg.norm(a), b / np.linalg.norm(b)
    d, s = np.linalg.norm(a - b), np.linalg.norm(a + b)
    return 4 * math.atan2(min(d, s), max(d, s))


# ---------------------------------------------------------------- known answers


def test_symmetric_and_skew_known_values():
    a = (1.0, 2.0, 3.0)
    assert np.array_equal(ar.symmetric(a), [[1, 2, 3], [2, 4, 6], [3, 6, 9]])
    assert np.array_equal(ar.skew(a), [[0, -3, 2], [3, 0, -1], [-2, 1, 0]])
    x = np.array([-1.0, 0.5, 2.0])
    assert np.allclose(ar.skew(a) @ x, np.cross(a, x))
    assert np.allclose(ar.symmetric(a) @ x, np.array(a) * np.dot(a, x))
    assert ar.skew(a).dtype == np.float64 and ar.skew(a).shape == (3, 3)


@pytest.mark.parametrize(
    ("axis", "elem"),
    [
        ((1, 0, 0), lambda c, s: [[1, 0, 0], [0, c, -s], [0, s, c]]),
        ((0, 1, 0), lambda c, s: [[c, 0, s], [0, 1, 0], [-s, 0, c]]),
        ((0, 0, 1), lambda c, s: [[c, -s, 0], [s, c, 0], [0, 0, 1]]),
    ],
)
@pytest.mark.parametrize("deg", [0.0, 30.0, -75.0, 180.0])
def test_lecture_rodrigues_about_basis_axes_is_elementary(axis, elem, deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    assert np.allclose(
        ar.conversions.axis_angle_to_matrix(axis, deg, degrees=True), elem(c, s), rtol=0, atol=1e-15
    )


def test_lecture_rodrigues_sum_and_expanded_matrix_erratum():
    """R = I cos θ + Symmetric (1 − cos θ) + Skew sin θ (lecture). The lecture's expanded
    matrix prints entry (0, 2) as ``ax az (1 − cos θ) − ay sin θ``; the sum gives
    ``+ ay sin θ`` (erratum), and the printed version is not orthogonal."""
    a = np.array([2.0, -1.0, 2.0]) / 3.0
    t = math.radians(50)
    c, s = math.cos(t), math.sin(t)
    r = ar.conversions.axis_angle_to_matrix(a, 50, degrees=True)
    want = np.eye(3) * c + np.outer(a, a) * (1 - c) + ar.skew(a) * s
    assert np.allclose(r, want, rtol=0, atol=1e-15)
    assert r[0, 2] == pytest.approx(a[0] * a[2] * (1 - c) + a[1] * s, abs=1e-15)
    printed = want.copy()
    printed[0, 2] = a[0] * a[2] * (1 - c) - a[1] * s
    assert not np.allclose(printed.T @ printed, np.eye(3), rtol=0, atol=1e-3)


def test_lecture_rotate_axis_angle_120_about_111():
    v = ar.conversions.rotate_axis_angle((1, 0, 0), (1, 1, 1), 120, degrees=True)
    assert isinstance(v, Vector3)
    assert v.approx_equal(Vector3(0, 1, 0), atol=1e-15)


def test_golden_angle_axis_vectors():
    # docs/unity-semantics.md §2.7 (G): AngleAxis(90, up), AngleAxis(-90, right),
    # AngleAxis(120, (1,1,1)).
    h = math.sqrt(0.5)
    assert ar.conversions.axis_angle_to_quat((0, 1, 0), 90, degrees=True).approx_equal(
        Quaternion(0, h, 0, h), 1e-15
    )
    assert ar.conversions.axis_angle_to_quat((1, 0, 0), -90, degrees=True).approx_equal(
        Quaternion(-h, 0, 0, h), 1e-15
    )
    q = ar.conversions.axis_angle_to_quat((1, 1, 1), 120, degrees=True)
    assert q.approx_equal(Quaternion(0.5, 0.5, 0.5, 0.5), 1e-15)
    # M: the axis is normalised
    assert ar.conversions.axis_angle_to_quat((0, 2, 0), 90, degrees=True).approx_equal(
        Quaternion(0, h, 0, h), 1e-15
    )


def test_quat_to_axis_angle_range_differs_from_unity():
    h = math.sqrt(0.5)
    # docs/unity-semantics.md §2.8 (M): the raw result of Euler(0, 270, 0)
    raw = Quaternion(0, h, 0, -h)
    axis, angle = ar.conversions.quat_to_axis_angle(raw, degrees=True)
    assert axis.approx_equal(Vector3(0, -1, 0), 1e-15) and angle == pytest.approx(90)
    u_angle, u_axis = raw.to_angle_axis()  # Unity: [0, 360]
    assert u_angle == pytest.approx(270, abs=1e-4) and u_axis.approx_equal(Vector3(0, 1, 0), 1e-6)
    axis, angle = ar.conversions.quat_to_axis_angle(Quaternion.identity, degrees=True)
    assert axis.equals(Vector3(1, 0, 0)) and angle == 0.0
    axis, angle = ar.conversions.quat_to_axis_angle(
        ar.conversions.axis_angle_to_quat((1, 1, 1), 120, degrees=True), degrees=True
    )
    assert np.allclose(list(axis), [1 / math.sqrt(3)] * 3) and angle == pytest.approx(120)
    _, rad = ar.conversions.quat_to_axis_angle(
        ar.conversions.axis_angle_to_quat((1, 1, 1), 120, degrees=True), degrees=False
    )
    assert rad == pytest.approx(2 * math.pi / 3, abs=1e-15)


def test_tiny_rotation_vectors_are_exact():
    q = ar.rotvec_to_quat((2e-12, 0, 0))
    assert q.x == 1e-12 and q.w == 1.0
    assert ar.quat_to_rotvec(q).x == pytest.approx(2e-12, rel=1e-15)
    assert ar.quat_to_rotvec((0, 0, 0, 1)).equals(Vector3(0, 0, 0))
    assert np.array_equal(ar.rotvec_to_matrix((0, 0, 0)), np.eye(3))


def test_rotvec_is_shortest():
    q = ar.conversions.axis_angle_to_quat((0, 0, 1), 270, degrees=True)
    rv = ar.quat_to_rotvec(q)
    assert rv.approx_equal(Vector3(0, 0, -math.pi / 2), 1e-15)


# --------------------------------------------------------------- properties


@settings(max_examples=200)
@given(rotvecs)
def test_rotvec_quat_matrix_round_trips(v):
    q = ar.rotvec_to_quat(v)
    assert abs(np.linalg.norm(list(q)) - 1) < 1e-15
    back = ar.quat_to_rotvec(q)
    assert np.allclose(list(back), v, rtol=0, atol=1e-14)
    m = ar.rotvec_to_matrix(v)
    assert np.allclose(m, ar.quat_to_matrix(q), rtol=0, atol=1e-15)
    assert np.allclose(list(ar.matrix_to_rotvec(m)), v, rtol=0, atol=1e-13)
    assert rot_angle(ar.matrix_to_quat(m), q) < 1e-14
    axis, ang = ar.conversions.matrix_to_axis_angle(m, degrees=False)
    assert np.allclose(np.array(list(axis)) * ang, v, rtol=0, atol=1e-13)


@settings(max_examples=200)
@given(vec, vec, st.floats(-720, 720, allow_nan=False))
def test_three_rodrigues_forms_agree(x, axis, deg):
    assume(np.linalg.norm(axis) > 1e-6)
    m = ar.conversions.axis_angle_to_matrix(axis, deg, degrees=True)
    assert ar.is_rotation_matrix(m, 1e-14)
    v = ar.conversions.rotate_axis_angle(x, axis, deg, degrees=True)
    assert np.allclose(list(v), m @ np.array(x), rtol=0, atol=1e-13)
    q = ar.conversions.axis_angle_to_quat(axis, deg, degrees=True)
    assert np.allclose(ar.quat_to_matrix(q), m, rtol=0, atol=1e-14)
    a2, d2 = ar.conversions.quat_to_axis_angle(q, degrees=True)
    assert 0 <= d2 <= 180
    assert rot_angle(ar.conversions.axis_angle_to_quat(a2, d2, degrees=True), q) < 1e-13


@settings(max_examples=200)
@given(quats)
def test_double_cover_and_normalisation(q):
    neg = tuple(-c for c in q)
    assert np.allclose(ar.quat_to_matrix(q), ar.quat_to_matrix(neg), rtol=0, atol=1e-15)
    assert np.allclose(
        list(ar.quat_to_rotvec(q)), list(ar.quat_to_rotvec(neg)), rtol=0, atol=1e-12
    ) or (abs(np.linalg.norm(list(ar.quat_to_rotvec(q))) - math.pi) < 1e-6)
    m = ar.quat_to_matrix(q)
    assert ar.is_rotation_matrix(m, 1e-14)
    assert rot_angle(ar.matrix_to_quat(m), q) < 1e-14
    assert np.linalg.norm(list(ar.quat_to_rotvec(q))) <= math.pi + 1e-15


def test_orthonormalize_and_checks():
    r = ar.conversions.axis_angle_to_matrix((1, 2, 3), 40, degrees=True)
    noisy = r + 1e-3 * np.array([[1, 2, 0], [0, -1, 3], [1, 0, 2]])
    assert not ar.is_rotation_matrix(noisy)
    with pytest.raises(ValueError, match="m is not a rotation matrix: columns are not orthonormal"):
        ar.matrix_to_quat(noisy)
    with pytest.raises(ValueError, match="orthonormalize"):
        ar.matrix_to_quat(noisy)
    fixed = ar.orthonormalize(noisy)
    assert ar.is_rotation_matrix(fixed, 1e-14) and np.allclose(fixed, r, rtol=0, atol=5e-3)
    assert ar.matrix_to_quat(noisy, tol=1e-1) is not None
    with pytest.raises(ValueError, match="m is not a rotation matrix: determinant"):
        ar.matrix_to_quat(np.diag([1.0, -1.0, 1.0]))
    with pytest.raises(ValueError, match="m is singular"):
        ar.orthonormalize(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="m is not a rotation"):
        ar.orthonormalize(-np.eye(3))
    assert not ar.is_rotation_matrix([[float("nan")] * 3] * 3)


# ---------------------------------------------------------------- bad input


def test_bad_inputs():
    with pytest.raises(ValueError, match="axis has zero length"):
        ar.conversions.axis_angle_to_matrix((0, 0, 0), 10, degrees=True)
    with pytest.raises(ValueError, match="axis has zero length"):
        ar.conversions.axis_angle_to_quat((0, 0, 0), 10, degrees=True)
    with pytest.raises(ValueError, match="axis has zero length"):
        ar.conversions.rotate_axis_angle((1, 0, 0), (0, 0, 0), 10, degrees=True)
    with pytest.raises(ValueError, match="angle must be finite"):
        ar.conversions.axis_angle_to_quat((0, 0, 1), float("nan"), degrees=True)
    with pytest.raises(ValueError, match="axis must be finite"):
        ar.conversions.axis_angle_to_quat((0, float("inf"), 1), 3, degrees=True)
    with pytest.raises(ValueError, match="v contains NaN"):
        ar.conversions.rotate_axis_angle((float("nan"), 0, 0), (0, 0, 1), 3, degrees=True)
    with pytest.raises(ValueError, match="rotvec contains NaN"):
        ar.rotvec_to_quat((float("nan"), 0, 0))
    with pytest.raises(ValueError, match="rotvec must have exactly 3"):
        ar.rotvec_to_matrix((1, 2))
    with pytest.raises(ValueError, match="q has zero length"):
        ar.conversions.quat_to_axis_angle((0, 0, 0, 0), degrees=True)
    with pytest.raises(ValueError, match="q has zero length"):
        ar.quat_to_matrix((0, 0, 0, 0))
    with pytest.raises(ValueError, match="m must be finite"):
        ar.matrix_to_quat([[1, 0, 0], [0, float("nan"), 0], [0, 0, 1]])
    with pytest.raises(ValueError, match="m must be a 3x3 matrix"):
        ar.matrix_to_quat(np.eye(2))
    with pytest.raises(ValueError, match=r"m\[1\] must have exactly 3"):
        ar.matrix_to_rotvec([[1, 0, 0], [0, 1], [0, 0, 1]])
    with pytest.raises(TypeError, match="axis"):
        ar.conversions.axis_angle_to_quat(5, 10, degrees=True)
    with pytest.raises(TypeError, match="m must be a 3x3"):
        ar.matrix_to_quat(3.0)
    with pytest.raises(TypeError):
        ar.conversions.axis_angle_to_quat((0, 0, 1), "ten", degrees=True)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="tol"):
        ar.matrix_to_quat(np.eye(3), tol=-1)


def test_is_orthonormal_accepts_reflections_unlike_is_rotation_matrix():
    import armillary as am

    mirror = np.diag([-1.0, 1.0, 1.0])
    assert am.is_orthonormal(mirror) and not am.is_rotation_matrix(mirror)
    r = am.quat_to_matrix(am.Quaternion.euler(10, 20, 30))
    assert am.is_orthonormal(r) and am.is_rotation_matrix(r)
    assert not am.is_orthonormal(np.diag([1.0, 2.0, 1.0]))
    assert not am.is_orthonormal(r + 1e-6) and am.is_orthonormal(r + 1e-6, tol=1e-5)
    assert not am.is_orthonormal(np.full((3, 3), np.nan))
