"""The lecture "Transformation & Representing Orientations": its known answers and its errata.

``test_lecture_*`` reproduce a number or identity printed on a slide. ``test_erratum_E<n>_*``
each check one entry of the errata table in docs/lecture.md: they assert the correct math
AND show that the slide's version (built here in plain NumPy, exactly as printed) is wrong.
The slide matrices below are the textbook (Unity, column-vector) ones unless named ``slide_*``.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

import armillary as am
from conftest import close, same_rotation

Q, V = am.Quaternion, am.Vector3
I = Q.identity  # noqa: E741


def rx(deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def ry(deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rz(deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


ELEMENTARY = {"x": rx, "y": ry, "z": rz}


def h(m3: np.ndarray, t=(0.0, 0.0, 0.0)) -> np.ndarray:
    """4x4 homogeneous matrix from a 3x3 block and a translation."""
    m = np.eye(4)
    m[:3, :3], m[:3, 3] = m3, t
    return m


def arr(x) -> np.ndarray:
    return np.asarray(x, dtype=float)


def rot_angle(a: np.ndarray, b: np.ndarray) -> float:
    """Angle in degrees of the rotation taking 3x3 rotation a to b."""
    c = (np.trace(a.T @ b) - 1) / 2
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


# ---------------------------------------------------------------- coordinate systems


def test_lecture_lhs_positive_rotation_directions():
    # "X-axis rotation: Y -> Z is positive; Y: Z -> X; Z: X -> Y" (Unity LHS "clockwise").
    assert (Q.euler(90, 0, 0) * V.up).approx_equal(V.forward, atol=1e-12)
    assert (Q.euler(0, 90, 0) * V.forward).approx_equal(V.right, atol=1e-12)
    assert (Q.euler(0, 0, 90) * V.right).approx_equal(V.up, atol=1e-12)
    # The same numbers as the textbook matrices of the later slides.
    assert close(rx(90) @ [0, 1, 0], [0, 0, 1]) and close(rz(90) @ [1, 0, 0], [0, 1, 0])


# ---------------------------------------------------------------- homogeneous, affine


def test_lecture_homogeneous_coordinates():
    assert am.Vector4.point(V(1, 2, 3)).equals((1, 2, 3, 1))
    assert am.Vector4.direction(V(1, 2, 3)).equals((1, 2, 3, 0))
    # (x, y, z, 1) and (2x, 2y, 2z, 2) are the same point.
    assert am.Vector4(2, 4, 6, 2).perspective_divide().approx_equal(V(1, 2, 3), atol=1e-12)
    with pytest.raises(ValueError):
        am.Vector4(1, 2, 3, 0).perspective_divide()


def test_erratum_E1_affine_map_needs_alpha_plus_beta_one():
    # Slide: f(a P1 + b P2) = a f(P1) + b f(P2). True for affine f only when a + b = 1.
    m = h(ry(30), (1, 2, -3))
    f = lambda p: (m @ np.r_[p, 1.0])[:3]  # noqa: E731
    p1, p2 = np.array([1.0, 0, 0]), np.array([3.0, 4, 5])
    a, b = 0.25, 0.75
    assert close(f(a * p1 + b * p2), a * f(p1) + b * f(p2))
    a, b = 2.0, 3.0  # a + b != 1: the slide's identity fails by (a + b - 1) * translation
    assert not close(f(a * p1 + b * p2), a * f(p1) + b * f(p2))
    assert close(a * f(p1) + b * f(p2) - f(a * p1 + b * p2), (a + b - 1) * m[:3, 3])


# ---------------------------------------------------------------- matrices


def test_lecture_column_major_translate_example():
    m = am.Matrix4x4.translate(V(10, 0, 0))
    assert (m * am.Vector4(2, 6, -3, 1)).approx_equal((12, 6, -3, 1), atol=1e-12)
    assert m[0, 3] == 10 and m[12] == 10  # last column holds the position
    assert m.get_position().approx_equal(V(10, 0, 0), atol=0)


def test_lecture_translation_inverse():
    t = am.Matrix4x4.translate(V(1, 2, 3))
    assert close(t.inverse, am.Matrix4x4.translate(V(-1, -2, -3)))
    assert close(arr(t) @ arr(t.inverse), np.eye(4))


def test_erratum_E2_scale_inverse_diagonal():
    s = am.Matrix4x4.scale(V(2, 4, 5))
    assert close(np.diag(arr(s.inverse)), [1 / 2, 1 / 4, 1 / 5, 1])
    slide_inv = np.diag([1 / 2, 1 / 2, 1 / 2, 1])  # 1/sx on every diagonal entry
    assert not close(arr(s) @ slide_inv, np.eye(4))


def test_erratum_E2_scale_inverse_numpy():
    s, slide_inv = np.diag([2.0, 4, 5, 1]), np.diag([0.5, 0.5, 0.5, 1])
    assert close(s @ np.diag([1 / 2, 1 / 4, 1 / 5, 1]), np.eye(4))
    assert not close(s @ slide_inv, np.eye(4))


def test_erratum_E3_reflection_is_scale_minus_one_one_one():
    p = V(1, 2, 3)
    for slide, right, image in [
        ((-1, 0, 0), (-1, 1, 1), (-1, 2, 3)),
        ((0, -1, 0), (1, -1, 1), (1, -2, 3)),
        ((0, 0, -1), (1, 1, -1), (1, 2, -3)),
    ]:
        bad, good = am.Matrix4x4.scale(V(*slide)), am.Matrix4x4.scale(V(*right))
        assert bad.determinant == 0  # collapses two axes: a projection, not a mirror
        assert not bad.multiply_point(p).approx_equal(V(*image), atol=1e-9)
        assert good.determinant == -1
        assert good.multiply_point(p).approx_equal(V(*image), atol=0)
        assert close(good, am.Matrix4x4.reflection(V(*[abs(c) if c < 0 else 0 for c in right])))
    # "over (0, 0, 0)": Scale(-1, -1, -1) is a point reflection (det -1): correct on the slide.
    assert am.Matrix4x4.scale(V(-1, -1, -1)).determinant == -1


def test_erratum_E3_reflection_numpy():
    assert np.linalg.det(np.diag([-1.0, 0, 0, 1])) == 0
    assert np.linalg.det(np.diag([-1.0, 1, 1, 1])) == -1


def test_lecture_shear_xy():
    # H_xy(theta): x' = x + y cot(theta), y' = y, z' = z; cot(theta) = (x' - x) / y.
    for theta in (30.0, 45.0, 60.0, 90.0):
        m = am.Matrix4x4.shear_xy(theta)
        cot = 1 / math.tan(math.radians(theta))
        assert close(m, [[1, cot, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], atol=1e-12)
        p = m.multiply_point(V(2, 3, 4))
        assert p.approx_equal(V(2 + 3 * cot, 3, 4), atol=1e-12)
        assert math.isclose((p.x - 2) / 3, cot, abs_tol=1e-12)


def test_golden_lecture_rotation_about_axes():
    # Slides "Rotation in X/Y/Z-axis (Unity LHS CW)" with the slide's own angles.
    r = lambda *e: arr(am.Matrix4x4.rotate(Q.euler(*e)))  # noqa: E731
    assert close(r(0, 0, 45), h(rz(45)), atol=1e-12)
    assert close(r(30, 0, 0), h(rx(30)), atol=1e-12)
    assert close(r(0, 60, 0), h(ry(60)), atol=1e-12)
    # R^-1(theta) = R(-theta)
    assert close(am.Matrix4x4.rotate(Q.euler(0, 0, 45)).inverse, r(0, 0, -45), atol=1e-12)


def test_erratum_E4_rotation_inverse_is_transpose_not_transpose_of_minus():
    # Slide (as OCR'd): R^-1(theta) = R^T(-theta). Right: R^-1(theta) = R(-theta) = R^T(theta).
    for r in (rx, ry, rz):
        inv = np.linalg.inv(r(45))
        assert close(inv, r(-45)) and close(inv, r(45).T)
        assert not close(inv, r(-45).T)  # R^T(-theta) = R(theta)


def test_erratum_E5_rz_slide_matrix_last_row():
    c = s = math.sqrt(0.5)
    slide = np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]])  # as OCR'd
    p = np.array([1.0, 0, 2, 1])
    assert close(h(rz(45)) @ p, [c, s, 2, 1])
    assert (slide @ p)[3] == 3  # the slide's row gives w' = z + 1: not a rotation
    assert not close(slide, h(rz(45)))


def test_lecture_arbitrary_rotation_is_ry_rx_rz():
    m = am.Matrix4x4
    ra = m.rotate(Q.euler(30, 60, 45))
    rb = m.rotate(Q.euler(0, 60, 0)) * m.rotate(Q.euler(30, 0, 0)) * m.rotate(Q.euler(0, 0, 45))
    assert ra == rb and close(ra, rb, atol=1e-12)
    assert close(ra, h(ry(60) @ rx(30) @ rz(45)), atol=1e-12)


def test_golden_lecture_euler_30_60_45():
    assert Q.euler(30, 60, 45).approx_equal((0.391904, 0.360423, 0.200562, 0.822363), atol=1e-6)


def test_lecture_composition_order_matters():
    m = am.Matrix4x4
    t15, r = m.translate(V(1.5, 0, 0)), m.rotate(Q.euler(0, 0, 45))
    t, s = m.translate(V(1, 2, -3)), m.scale(V(0.2, 0.2, 0.2))
    o = V.zero
    c = 1.5 * math.sqrt(0.5)
    assert (r * t15).multiply_point(o).approx_equal(V(c, c, 0), atol=1e-12)
    assert (t15 * r).multiply_point(o).approx_equal(V(1.5, 0, 0), atol=1e-12)
    assert not (t * r * s) == (s * r * t)
    # associativity, and (M3 M2 M1) P = M3 (M2 (M1 P))
    p = V(5, 0, 0)
    step = t.multiply_point(r.multiply_point(s.multiply_point(p)))
    assert close((t * r * s).multiply_point(p), step)
    assert close((t * r) * s, t * (r * s), atol=1e-12)


def test_golden_lecture_trs_example():
    q = Q.euler(0, 45, 0)
    m = am.Matrix4x4.trs(V(1, 2, -3), q, V(0.2, 0.2, 0.2))
    m2 = (
        am.Matrix4x4.translate(V(1, 2, -3))
        * am.Matrix4x4.rotate(q)
        * am.Matrix4x4.scale(V(0.2, 0.2, 0.2))
    )
    assert m == m2
    assert m.multiply_point(V(5, 0, 0)).approx_equal(V(1.707107, 2, -3.707107), atol=1e-6)


def test_lecture_trs_example_numpy():
    m = h(ry(45), (1, 2, -3)) @ np.diag([0.2, 0.2, 0.2, 1])
    assert close((m @ [5, 0, 0, 1])[:3], [1 + math.sqrt(0.5), 2, -3 - math.sqrt(0.5)])


def test_golden_lecture_multiply_point_variants():
    m = am.Matrix4x4.trs(V(1, 2, 3), Q.euler(0, 90, 0), V(2, 2, 2))
    assert m.multiply_point(V(1, 0, 0)).approx_equal(V(1, 2, 1), atol=1e-12)
    assert m.multiply_point3x4(V(1, 0, 0)).approx_equal(V(1, 2, 1), atol=1e-12)
    assert m.multiply_vector(V(1, 0, 0)).approx_equal(V(0, 0, -2), atol=1e-12)
    p = am.Matrix4x4.perspective(90, 1, 1, 10)
    assert p.multiply_point(V(2, -1, -5)).approx_equal(V(0.4, -0.2, 0.777778), atol=1e-6)
    assert p.multiply_point3x4(V(2, -1, -5)).approx_equal(V(2, -1, 3.888889), atol=1e-6)


# ---------------------------------------------------------------- Euler angles


def test_lecture_twelve_euler_orders():
    table = "XYZ XZY XYX XZX YXZ YZX YXY YZY ZXY ZYX ZXZ ZYZ".split()
    valid = ["".join(p) for p in itertools.product("XYZ", repeat=3) if p[0] != p[1] != p[2]]
    assert sorted(table) == sorted(valid) and len(table) == 12


def test_golden_lecture_unity_euler_is_extrinsic_zxy():
    for e in [(30, 60, 45), (-50, 28, 39), (10, 20, 30)]:
        q = Q.euler(*e)
        assert same_rotation(
            q, am.conversions.euler_to_quat((e[2], e[0], e[1]), "zxy", degrees=True), atol=1e-12
        )
        assert same_rotation(
            q, am.conversions.euler_to_quat((e[1], e[0], e[2]), "YXZ", degrees=True), atol=1e-12
        )
    # vehicle: roll (z), pitch (x), then yaw (y)
    assert same_rotation(
        Q.euler(20, 30, 10),
        am.conversions.euler_to_quat((10, 20, 30), "zxy", degrees=True),
        atol=1e-12,
    )


def test_lecture_euler_fixed_axes_equal_local_axes_reversed():
    for seq in ("xyz", "zxy", "zxz", "yxy"):
        a = am.conversions.euler_to_quat((30, 60, 45), seq, degrees=True)
        b = am.conversions.euler_to_quat((45, 60, 30), seq[::-1].upper(), degrees=True)
        assert same_rotation(a, b, atol=1e-12)


def test_lecture_all_orders_match_elementary_products():
    e = (30.0, 60.0, 45.0)
    for seq in "XYZ XZY XYX XZX YXZ YZX YXY YZY ZXY ZYX ZXZ ZYZ".split():
        intrinsic = np.eye(3)
        for ax, a in zip(seq.lower(), e):
            intrinsic = intrinsic @ ELEMENTARY[ax](a)
        assert close(am.conversions.euler_to_matrix(e, seq, degrees=True), intrinsic, atol=1e-12)
        extrinsic = np.eye(3)
        for ax, a in zip(seq.lower(), e):
            extrinsic = ELEMENTARY[ax](a) @ extrinsic
        assert close(
            am.conversions.euler_to_matrix(e, seq.lower(), degrees=True), extrinsic, atol=1e-12
        )


def test_erratum_E6_euler_matrix_slide_uses_transposed_factors():
    a, b, c = 30.0, 60.0, 45.0
    cx, sx = math.cos(math.radians(a)), math.sin(math.radians(a))
    cy, sy = math.cos(math.radians(b)), math.sin(math.radians(b))
    cz, sz = math.cos(math.radians(c)), math.sin(math.radians(c))
    slide_rx = np.array([[1, 0, 0], [0, cx, sx], [0, -sx, cx]])
    slide_ry = np.array([[cy, 0, -sy], [0, 1, 0], [sy, 0, cy]])
    slide_rz = np.array([[cz, sz, 0], [-sz, cz, 0], [0, 0, 1]])
    slide_product = np.array(
        [
            [cy * cz, cy * sz, -sy],
            [sx * sy * cz - cx * sz, sx * sy * sz + cx * cz, sx * cy],
            [cx * sy * cz + sx * sz, cx * sy * sz - sx * cz, cx * cy],
        ]
    )
    # The slide is self-consistent...
    assert close(slide_rx @ slide_ry @ slide_rz, slide_product)
    # ...but each factor is the transpose (passive / row-vector form) of the earlier slides'.
    assert close(slide_rx, rx(a).T) and close(slide_ry, ry(b).T) and close(slide_rz, rz(c).T)
    assert not close(slide_rx, rx(a))
    # So the printed product is (Rz Ry Rx)^T, not the active Rx Ry Rz.
    assert close(slide_product, (rz(c) @ ry(b) @ rx(a)).T)
    assert not close(slide_product, rx(a) @ ry(b) @ rz(c))


def test_erratum_E6_with_api():
    slide_product = (rz(45) @ ry(60) @ rx(30)).T
    assert close(
        am.conversions.euler_to_matrix((30, 60, 45), "XYZ", degrees=True),
        rx(30) @ ry(60) @ rz(45),
        atol=1e-12,
    )
    assert close(
        am.conversions.euler_to_matrix((-30, -60, -45), "XYZ", degrees=True),
        slide_product,
        atol=1e-12,
    )


def test_lecture_zxz_line_of_nodes():
    alpha, beta, gamma = 40.0, 30.0, 20.0
    r = arr(am.conversions.euler_to_matrix((alpha, beta, gamma), "ZXZ", degrees=True))
    z = r[:, 2]
    n = np.cross([0, 0, 1], z)
    n /= np.linalg.norm(n)
    assert close(n, rz(alpha)[:, 0], atol=1e-12)  # X after the first rotation lies on N
    assert math.isclose(math.degrees(math.acos(z[2])), beta, abs_tol=1e-9)


def test_erratum_E7_euler_non_uniqueness_example():
    # Slide: (z, x, y) = (90, 45, 45) = (45, 0, -45). No order of the three rotations makes
    # these equal; the closest (y first, then z, then x) is still 62.8 degrees apart.
    a, b = {"z": 90, "x": 45, "y": 45}, {"z": 45, "x": 0, "y": -45}
    gaps = []
    for order in itertools.permutations("zxy"):  # applied first..last; covers both readings
        ma, mb = np.eye(3), np.eye(3)
        for ax in order:
            ma, mb = ELEMENTARY[ax](a[ax]) @ ma, ELEMENTARY[ax](b[ax]) @ mb
        gaps.append(rot_angle(ma, mb))
    assert min(gaps) > 62.7
    # A correct example (the lecture's own, from the interpolation slide):
    # Unity (x, y, z) = (0, 180, 0) and (180, 0, 180) are the same orientation.
    assert close(ry(180) @ rx(0) @ rz(0), ry(0) @ rx(180) @ rz(180))
    assert Q.euler(0, 180, 0).angle(Q.euler(180, 0, 180)) == 0
    assert Q.euler(180, 0, 0).euler_angles.approx_equal(V(0, 180, 180), atol=1e-9)


def test_erratum_E7_with_api():
    for seq in ("zxy", "ZXY", "yxz", "YXZ", "xyz", "XYZ"):
        pa = am.conversions.euler_to_quat(
            [{"z": 90, "x": 45, "y": 45}[c] for c in seq.lower()], seq, degrees=True
        )
        pb = am.conversions.euler_to_quat(
            [{"z": 45, "x": 0, "y": -45}[c] for c in seq.lower()], seq, degrees=True
        )
        assert pa.angle(pb) > 62.7


def test_lecture_gimbal_lock_30x_then_90y():
    # "Rotate 30 about X, then 90 about Y: the current Z axis is in line with X0."
    q = am.conversions.euler_to_quat((30, 90, 0), "XYZ", degrees=True)
    assert (q * V.forward).approx_equal(V.right, atol=1e-12)
    assert am.gimbal_lock(q, "XYZ").locked
    assert not am.gimbal_lock(
        am.conversions.euler_to_quat((30, 60, 0), "XYZ", degrees=True), "XYZ"
    ).locked
    # lost DOF: only x + z matters
    assert q.angle(am.conversions.euler_to_quat((20, 90, 10), "XYZ", degrees=True)) == 0


def test_lecture_gimbal_lock_numpy():
    r = rx(30) @ ry(90)  # intrinsic: X, then the new Y
    assert close(r @ [0, 0, 1], [1, 0, 0])
    assert close(rx(30) @ ry(90) @ rz(0), rx(20) @ ry(90) @ rz(10))


def test_lecture_euler_interpolation_problem():
    # Halfway between (0,180,0) and (0,0,0) vs between (180,0,180) and (0,0,0) (Unity x,y,z).
    assert Q.euler(0, 180, 0).angle(Q.euler(180, 0, 180)) == 0  # same key
    half_a, half_b = Q.euler(0, 90, 0), Q.euler(90, 0, 90)
    assert half_a.angle(half_b) > 179  # the component-wise halfways are opposite
    assert math.isclose(I.angle(half_b), 120, abs_tol=1e-9)  # and b's is not "half" of 180
    for key in (Q.euler(0, 180, 0), Q.euler(180, 0, 180)):
        mid = I.slerp(key, 0.5)
        assert math.isclose(I.angle(mid), 90, abs_tol=1e-9)
        assert math.isclose(mid.angle(key), 90, abs_tol=1e-9)


# ---------------------------------------------------------------- axis/angle, Rodrigues


def test_lecture_rotation_vector_and_axis_angle():
    assert same_rotation(am.rotvec_to_quat((0, math.pi / 2, 0)), Q.angle_axis(90, V.up))
    axis, angle = am.conversions.quat_to_axis_angle(Q.angle_axis(120, V(1, 1, 1)), degrees=True)
    assert close(axis, [1 / math.sqrt(3)] * 3) and math.isclose(angle, 120)


def rodrigues_slide(a: np.ndarray, th: float) -> np.ndarray:
    """The expanded Rodrigues matrix exactly as printed on the slide (theta in radians)."""
    ax, ay, az = a
    c, s = math.cos(th), math.sin(th)
    return np.array(
        [
            [ax * ax + c * (1 - ax * ax), ax * ay * (1 - c) - az * s, ax * az * (1 - c) - ay * s],
            [ax * ay * (1 - c) + az * s, ay * ay + c * (1 - ay * ay), ay * az * (1 - c) - ax * s],
            [ax * az * (1 - c) - ay * s, ay * az * (1 - c) + ax * s, az * az + c * (1 - az * az)],
        ]
    )


def rodrigues_sum(a: np.ndarray, th: float) -> np.ndarray:
    """R = I cos + Symmetric (1 - cos) + Skew sin (the slide's first, correct line)."""
    sym = np.outer(a, a)
    skew = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) * math.cos(th) + sym * (1 - math.cos(th)) + skew * math.sin(th)


def test_lecture_rodrigues_special_axes():
    for axis, r in (([1, 0, 0], rx), ([0, 1, 0], ry), ([0, 0, 1], rz)):
        assert close(rodrigues_sum(np.array(axis, float), math.radians(37)), r(37))
    assert close(rodrigues_sum(np.array([0.6, 0, 0.8]), 0.0), np.eye(3))


def test_erratum_E8_rodrigues_entry_1_3_sign():
    a, th = np.array([1.0, 2.0, 3.0]) / math.sqrt(14), math.radians(60)
    good, slide = rodrigues_sum(a, th), rodrigues_slide(a, th)
    fixed = slide.copy()
    fixed[0, 2] = a[0] * a[2] * (1 - math.cos(th)) + a[1] * math.sin(th)
    assert close(good, fixed)  # every other printed entry is right
    assert not close(good[0, 2], slide[0, 2])
    assert not np.allclose(slide.T @ slide, np.eye(3))  # the printed matrix is no rotation


def test_erratum_E8_with_api():
    a = np.array([1.0, 2.0, 3.0]) / math.sqrt(14)
    r = arr(am.conversions.axis_angle_to_matrix(a, 60, degrees=True))
    assert close(am.symmetric(a), np.outer(a, a), atol=1e-15)
    assert close(arr(am.skew(a)) @ [4, 5, 6], np.cross(a, [4, 5, 6]), atol=1e-12)
    assert close(r, rodrigues_sum(a, math.radians(60)), atol=1e-12)
    assert not close(r, rodrigues_slide(a, math.radians(60)), atol=1e-3)
    assert close(
        am.conversions.rotate_axis_angle((4, 5, 6), a, 60, degrees=True), r @ [4, 5, 6], atol=1e-12
    )


def test_lecture_matrix_representation_orthonormal():
    r = arr(am.quat_to_matrix(Q.euler(10, 20, 30)))
    a, b, c = r[:, 0], r[:, 1], r[:, 2]
    assert am.is_rotation_matrix(r)
    assert close([np.linalg.norm(a), np.linalg.norm(b), np.linalg.norm(c)], [1, 1, 1])
    assert close(a, np.cross(b, c)) and close(b, np.cross(c, a)) and close(c, np.cross(a, b))
    assert not am.is_rotation_matrix(np.diag([2.0, 1, 1]))


# ---------------------------------------------------------------- quaternions


def test_lecture_ijk_rules():
    i, j, k, one = Q(1, 0, 0, 0), Q(0, 1, 0, 0), Q(0, 0, 1, 0), Q(0, 0, 0, 1)
    for x in (i * i, j * j, k * k, i * j * k):
        assert x.equals(-one)
    assert (j * k).equals(i) and (k * j).equals(-i)
    assert (k * i).equals(j) and (i * k).equals(-j)
    assert (i * j).equals(k) and (j * i).equals(-k)


def test_lecture_quaternion_as_rotation_and_unit_length():
    th, a = math.radians(120), np.array([1.0, 1, 1]) / math.sqrt(3)
    q = Q.angle_axis(120, V(1, 1, 1))
    assert close(q, [*(a * math.sin(th / 2)), math.cos(th / 2)], atol=1e-12)
    assert close(q, [0.5, 0.5, 0.5, 0.5], atol=1e-12) and math.isclose(q.norm(), 1)
    assert close(Q(1, 2, 3, 4).normalized, np.array([1, 2, 3, 4]) / math.sqrt(30))


def slide_quat_to_matrix(q) -> np.ndarray:
    x, y, z, w = arr(q)
    return np.array(
        [
            [x * x - y * y - z * z + w * w, 2 * x * y - 2 * w * z, 2 * x * z + 2 * w * y],
            [2 * x * y + 2 * w * z, -x * x + y * y - z * z + w * w, 2 * y * z - 2 * w * x],
            [2 * x * z - 2 * w * y, 2 * y * z + 2 * w * x, -x * x - y * y + z * z + w * w],
        ]
    )


def test_lecture_quaternion_to_matrix():
    q = Q.euler(30, 60, 45)
    assert close(slide_quat_to_matrix(q), ry(60) @ rx(30) @ rz(45), atol=1e-12)
    # The homogeneous (first) form equals |q|^2 R for non-unit q.
    assert close(slide_quat_to_matrix(q * 2), 4 * slide_quat_to_matrix(q))


def test_lecture_quaternion_to_matrix_api():
    q = Q.euler(30, 60, 45)
    assert close(am.quat_to_matrix(q), slide_quat_to_matrix(q), atol=1e-12)


def test_lecture_quaternion_to_axis_angle():
    q = Q.angle_axis(120, V(1, 1, 1))
    x, y, z, w = arr(q)
    scale = math.sqrt(x * x + y * y + z * z)
    assert math.isclose(scale, math.sin(math.acos(w)))
    angle, axis = q.to_angle_axis()
    assert math.isclose(angle, math.degrees(2 * math.acos(w)))
    assert close(axis, [x / scale, y / scale, z / scale])


def slide_matrix_to_quat(m3: np.ndarray) -> tuple[float, float, float, float]:
    """The slide's formula, indices 1-based as printed (m11 is the top-left entry)."""
    m = np.pad(np.asarray(m3, float), ((1, 0), (1, 0)))
    w = math.sqrt(m[1, 1] + m[2, 2] + m[3, 3] + 1) / 2
    return (
        (m[2, 3] - m[3, 2]) / (4 * w),
        (m[3, 1] - m[1, 3]) / (4 * w),
        (m[1, 2] - m[2, 3]) / (4 * w),
        w,
    )


def correct_matrix_to_quat(m: np.ndarray) -> tuple[float, float, float, float]:
    """Column-vector form, 0-based (docs/unity-semantics.md §3.17): x = (m21 - m12) / 4w, ..."""
    w = math.sqrt(1 + np.trace(m)) / 2
    return (
        (m[2, 1] - m[1, 2]) / (4 * w),
        (m[0, 2] - m[2, 0]) / (4 * w),
        (m[1, 0] - m[0, 1]) / (4 * w),
        w,
    )


def test_erratum_E9_matrix_to_quaternion_indices():
    q = Q.euler(30, 60, 45)
    m = ry(60) @ rx(30) @ rz(45)
    assert close(correct_matrix_to_quat(m), q, atol=1e-12)
    slide = slide_matrix_to_quat(m)
    assert not same_rotation(slide, q, atol=1e-3)
    # x and y come out negated (the formulas are those of the transposed matrix)...
    assert close(slide[:2], [-q.x, -q.y], atol=1e-12)
    # ...and z is wrong even for the transpose: (m12 - m23) should be (m12 - m21).
    x, y, z, w = slide_matrix_to_quat(m.T)
    assert close((x, y, w), (q.x, q.y, q.w), atol=1e-12) and not math.isclose(z, q.z)
    m1 = np.pad(m.T, ((1, 0), (1, 0)))
    assert math.isclose((m1[1, 2] - m1[2, 1]) / (4 * w), q.z)


def test_erratum_E9_with_api():
    q = Q.euler(30, 60, 45)
    m = am.quat_to_matrix(q)
    assert same_rotation(am.matrix_to_quat(m), q, atol=1e-12)
    assert not same_rotation(slide_matrix_to_quat(arr(m)), q, atol=1e-3)


def test_lecture_quaternion_dot_is_half_angle():
    p, q = I, Q.euler(0, 90, 0)
    assert math.isclose(p.dot(q), math.cos(math.radians(45)))
    assert math.isclose(2 * math.degrees(math.acos(p.dot(q))), p.angle(q))


def test_erratum_E10_quaternion_product_order():
    p, q = Q.euler(0, 90, 0), Q.euler(90, 0, 0)
    pv, ps, qv, qs = arr(p)[:3], p.w, arr(q)[:3], q.w
    hamilton = np.r_[ps * qv + qs * pv + np.cross(pv, qv), ps * qs - pv @ qv]
    slide = np.r_[ps * qv + qs * pv + np.cross(qv, pv), ps * qs - pv @ qv]  # v' x v
    assert close(p * q, hamilton, atol=1e-12)  # = the slide's ijk expansion, Unity's product
    assert close(p * q, [0.5, 0.5, -0.5, 0.5], atol=1e-12)
    assert not close(slide, hamilton, atol=1e-3)
    assert close(slide, q * p, atol=1e-12)  # the printed <...> form is q'q
    # Unity: (p * q) * v == p * (q * v): q acts first, p second.
    v = V.forward
    assert ((p * q) * v).approx_equal(p * (q * v), atol=1e-12)
    assert ((p * q) * v).approx_equal(V(0, -1, 0), atol=1e-12)


def test_lecture_basic_quaternion_math():
    q = Q(1, 2, 3, 4)
    assert (-q).equals((-1, -2, -3, -4))
    assert (q + Q(1, 1, 1, 1)).equals((2, 3, 4, 5))
    assert math.isclose(q.norm(), math.sqrt(30))
    assert q.conjugate().equals((-1, -2, -3, 4))
    # exp(v theta) = v sin(theta) + cos(theta); log(q) = v theta for q = [v sin, cos]
    v, th = np.array([0.0, 0.6, 0.8]), 0.7
    e = Q(*(v * th), 0).exp()
    assert close(e, [*(v * math.sin(th)), math.cos(th)], atol=1e-12)
    assert close(e.log(), [*(v * th), 0], atol=1e-12)


def test_erratum_E11_quaternion_inverse_divides_by_norm_squared():
    q = Q(1, 2, 3, 4)
    right = q.conjugate() / q.norm() ** 2
    slide = q.conjugate() / q.norm()
    assert close(q * right, I, atol=1e-12) and close(right * q, I, atol=1e-12)
    assert close(q.reciprocal(), right, atol=1e-15)
    assert not close(q * slide, I, atol=1e-3)
    # For unit q both agree (and Unity's Inverse is the conjugate).
    u = q.normalized
    assert close(u.conjugate() / u.norm(), u.inverse(), atol=1e-15)


# ---------------------------------------------------------------- interpolation


def test_lecture_lerp_forms():
    p, q, t = Q(0.1, 0.2, 0.3, 0.9), Q(0.4, -0.1, 0.2, 0.8), 0.3
    assert close(p * (1 - t) + q * t, p + (q - p) * t, atol=1e-15)
    # Unity's Lerp normalises that blend
    assert close(
        p.normalized.lerp(q.normalized, t),
        (p.normalized * (1 - t) + q.normalized * t).normalized,
        atol=1e-12,
    )


def slide_slerp(p, q, t: float, acos=math.acos) -> np.ndarray:
    """The slide's Slerp, with the function used for theta as a parameter."""
    p, q = arr(p), arr(q)
    th = acos(float(p @ q))
    return (math.sin((1 - t) * th) * p + math.sin(t * th) * q) / math.sin(th)


def test_erratum_E12_slerp_theta_is_acos():
    p, q = I, Q.euler(0, 90, 0)
    assert close(slide_slerp(p, q, 0.5), p.slerp(q, 0.5), atol=1e-12)
    assert close(p.slerp(q, 0.5), Q.euler(0, 45, 0), atol=1e-12)
    printed = slide_slerp(p, q, 0.5, acos=math.cos)  # "theta = cos(p . q)"
    assert not close(printed, p.slerp(q, 0.5), atol=1e-3)
    assert not math.isclose(float(np.linalg.norm(printed)), 1.0, abs_tol=1e-3)


def test_erratum_E13_slerp_formula_does_not_take_shorter_path():
    p, q = I, Q.euler(0, 270, 0)  # dot < 0: more than 90 degrees apart in 4D
    assert p.dot(q) < 0
    raw = Q(*slide_slerp(p, q, 0.5))
    assert math.isclose(I.angle(raw), 135, abs_tol=1e-9)  # the long way (half of 270)
    short = Q(*slide_slerp(p, -q, 0.5))  # negate one of them, as the next slide says
    assert math.isclose(I.angle(short), 45, abs_tol=1e-9)
    assert short.approx_equal(p.slerp(q, 0.5), atol=1e-12)
    assert p.slerp(q, 0.5).euler_angles.approx_equal(V(0, 315, 0), atol=1e-9)


def _geodesic(p: Q, q: Q, t: float) -> Q:
    """Slerp without sign flip, p (p^-1 q)^t (what Shoemake's Squad uses)."""
    return p * (p.reciprocal() * q).pow(t)


def _squad_tangent(qm: Q, q: Q, qp: Q, slide: bool) -> Q:
    lm, lp = (q.inverse() * qm).log(), (q.inverse() * qp).log()
    inner = (lp - lm) / 4 if slide else -(lm + lp) / 4
    return q * inner.exp()


def _squad(keys: list[Q], seg: int, t: float, slide: bool = False) -> np.ndarray:
    q0, q1, q2, q3 = keys[seg - 1 : seg + 3]
    a1, a2 = _squad_tangent(q0, q1, q2, slide), _squad_tangent(q1, q2, q3, slide)
    return arr(_geodesic(_geodesic(q1, q2, t), _geodesic(a1, a2, t), 2 * t * (1 - t)))


KEYS = [
    Q.euler(0, 0, 0),
    Q.euler(30, 40, 10),
    Q.euler(60, 20, 50),
    Q.euler(20, -30, 80),
    Q.euler(-10, 10, 40),
]


def _jumps(slide: bool) -> tuple[float, float]:
    """Jump of the 1st and 2nd derivative at key 2 between segments 1 and 2."""
    hh = 1e-4
    f = lambda seg, t: _squad(KEYS, seg, t, slide)  # noqa: E731
    d1l, d1r = (f(1, 1) - f(1, 1 - hh)) / hh, (f(2, hh) - f(2, 0)) / hh
    d2l = (f(1, 1) - 2 * f(1, 1 - hh) + f(1, 1 - 2 * hh)) / hh**2
    d2r = (f(2, 2 * hh) - 2 * f(2, hh) + f(2, 0)) / hh**2
    return float(np.abs(d1l - d1r).max()), float(np.abs(d2l - d2r).max())


def test_erratum_E14_squad_is_c1_not_c2():
    assert close(_squad(KEYS, 1, 1.0), KEYS[2], atol=1e-12)  # interpolates the keys
    assert close(_squad(KEYS, 2, 0.0), KEYS[2], atol=1e-12)
    d1, d2 = _jumps(slide=False)
    assert d1 < 1e-3  # C1: the tangent is continuous at the key...
    assert d2 > 0.05  # ...but the second derivative jumps: not C2


def test_erratum_E15_squad_tangent_sign():
    d1_slide, _ = _jumps(slide=True)
    assert d1_slide > 0.05  # the slide's a_i breaks even C1
    # Standard a_i = q_i for keys evenly spaced on one great circle; the slide's is not.
    ev = [Q.angle_axis(20 * k, V.up) for k in range(3)]
    assert close(_squad_tangent(*ev, slide=False), ev[1], atol=1e-12)
    assert not same_rotation(_squad_tangent(*ev, slide=True), ev[1], atol=1e-3)


def test_erratum_E16_unity_api_is_angle_axis_angle_first():
    assert not hasattr(Q, "axis_angle")
    assert Q.angle_axis(90, V.up).approx_equal((0, math.sqrt(0.5), 0, math.sqrt(0.5)), atol=1e-12)
    # Unity's obsolete AxisAngle(axis, radians) == AngleAxis(degrees, axis)
    assert Q.angle_axis(math.degrees(math.pi / 2), V.up).approx_equal(
        Q.angle_axis(90, V.up), atol=1e-15
    )


def test_golden_lecture_unity_quaternion_api():
    s = math.sqrt(0.5)
    assert math.isclose(I.dot(Q.euler(0, 90, 0)), s)
    assert Q.look_rotation(V.right).approx_equal((0, s, 0, s), atol=1e-9)
    assert Q.from_to_rotation(V.up, V.forward).approx_equal((s, 0, 0, s), atol=1e-9)
    assert I.slerp(Q.euler(0, 90, 0), 0.5).approx_equal((0, 0.382683, 0, 0.923880), atol=1e-6)
    assert I.lerp(Q.euler(0, 90, 0), 0.25).approx_equal((0, 0.187366, 0, 0.982290), atol=1e-6)
