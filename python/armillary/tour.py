"""A tour of the lecture "Transformation & Representing Orientations", slide topic by topic.

Run ``python -m armillary.tour`` (or ``bash scripts/tour``). Every row shows an armillary
call, the number it gives, and the number printed on the slide (or the correct value with a
pointer to the errata in ``docs/lecture.md`` when the slide is wrong). Conventions are those
of ``docs/conventions.md``: Unity's left-handed frame, column vectors, degrees.

A section whose API is not built yet prints "not yet available" instead of failing.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np

import armillary as am

Row = tuple[str, Any, str]
"""One line of the tour: (armillary call, its value, what the slide says)."""


def fmt(value: Any) -> str:
    """Format a number, a vector, a quaternion or a matrix with 4 decimals.

    Parameters
    ----------
    value : float, bool, str, or anything ``np.asarray`` turns into a 1-D or 2-D array
        The value to show.

    Returns
    -------
    str
        ``0.7071``, ``(1, 2, 3)`` or ``[[r0], [r1], ...]`` (rows of a matrix).
    """
    if isinstance(value, (bool, str)):
        return str(value)
    if isinstance(value, (int, float)):
        return _num(float(value))
    if isinstance(value, tuple) and not all(isinstance(e, (int, float)) for e in value):
        return "(" + ", ".join(fmt(e) for e in value) + ")"
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 1:
        return "(" + ", ".join(_num(v) for v in arr) + ")"
    return "[" + ", ".join("[" + " ".join(_num(v) for v in row) + "]" for row in arr) + "]"


def _num(v: float) -> str:
    s = f"{v:.4f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def _v(x: float, y: float, z: float) -> am.Vector3:
    return am.Vector3(x, y, z)


def _deg(q: am.Quaternion) -> float:
    """Rotation angle of q from identity, in degrees."""
    return am.Quaternion.identity.angle(q)


# ---------------------------------------------------------------- sections (slide order)


def coordinate_systems() -> list[Row]:
    e = am.Quaternion.euler
    return [
        ("Quaternion.euler(90, 0, 0) * Vector3.up", e(90, 0, 0) * am.Vector3.up, "X: Y -> Z"),
        (
            "Quaternion.euler(0, 90, 0) * Vector3.forward",
            e(0, 90, 0) * am.Vector3.forward,
            "Y: Z -> X",
        ),
        ("Quaternion.euler(0, 0, 90) * Vector3.right", e(0, 0, 90) * am.Vector3.right, "Z: X -> Y"),
        (
            "Vector3.cross(right, up)",
            am.Vector3.cross(am.Vector3.right, am.Vector3.up),
            "forward (0, 0, 1)",
        ),
    ]


def homogeneous() -> list[Row]:
    return [
        ("Vector4.point((1, 2, 3))", am.Vector4.point(_v(1, 2, 3)), "(x, y, z, 1)"),
        ("Vector4.direction((1, 2, 3))", am.Vector4.direction(_v(1, 2, 3)), "(x, y, z, 0)"),
        (
            "Vector4(2, 4, 6, 2).perspective_divide()",
            am.Vector4(2, 4, 6, 2).perspective_divide(),
            "(x/w, y/w, z/w) = (1, 2, 3)",
        ),
    ]


def affine() -> list[Row]:
    m = am.Matrix4x4.trs(_v(1, 2, -3), am.Quaternion.euler(10, 20, 30), _v(2, 3, 4))
    p1, p2 = _v(1, 0, 0), _v(3, 4, 5)
    mid = m.multiply_point((p1 + p2) / 2)
    img = (m.multiply_point(p1) + m.multiply_point(p2)) / 2
    return [
        ("M.multiply_point(midpoint(P1, P2))", mid, "midpoint preserved"),
        ("midpoint(M P1, M P2)", img, "same point (alpha + beta = 1, see errata)"),
    ]


def column_major() -> list[Row]:
    m = am.Matrix4x4.translate(_v(10, 0, 0))
    return [
        (
            "Matrix4x4.translate((10,0,0)) * Vector4(2,6,-3,1)",
            m * am.Vector4(2, 6, -3, 1),
            "(12, 6, -3, 1)",
        ),
        ("m[0, 3], m[12] (column-major index)", (m[0, 3], m[12]), "m03 = 10"),
    ]


def translation() -> list[Row]:
    t = am.Matrix4x4.translate(_v(1, 2, 3))
    return [
        ("Matrix4x4.translate((1,2,3)).get_position()", t.get_position(), "last column"),
        (
            "Matrix4x4.translate((1,2,3)).inverse.get_position()",
            t.inverse.get_position(),
            "T^-1 = (-dx, -dy, -dz)",
        ),
    ]


def scale() -> list[Row]:
    s = am.Matrix4x4.scale(_v(2, 4, 5))
    return [
        (
            "diag(Matrix4x4.scale((2,4,5)).inverse)",
            np.diag(np.asarray(s.inverse)),
            "(1/sx, 1/sx, 1/sx, 1) = (0.5, 0.5, 0.5, 1) -- erratum E2",
        ),
    ]


def reflection() -> list[Row]:
    p = _v(1, 2, 3)
    slide = am.Matrix4x4.scale(_v(-1, 0, 0))
    right = am.Matrix4x4.scale(_v(-1, 1, 1))
    return [
        (
            "Matrix4x4.scale((-1,0,0)).multiply_point((1,2,3))",
            slide.multiply_point(p),
            "slide's matrix: det 0, not a reflection -- erratum E3",
        ),
        (
            "Matrix4x4.scale((-1,1,1)).multiply_point((1,2,3))",
            right.multiply_point(p),
            "reflection in x = 0",
        ),
        ("Matrix4x4.scale((-1,1,1)).determinant", right.determinant, "-1"),
        (
            "Matrix4x4.reflection(Vector3.right) == scale((-1,1,1))",
            am.Matrix4x4.reflection(am.Vector3.right) == right,
            "True",
        ),
        (
            "Matrix4x4.scale((-1,-1,-1)).multiply_point((1,2,3))",
            am.Matrix4x4.scale(_v(-1, -1, -1)).multiply_point(p),
            "through (0,0,0): det -1",
        ),
    ]


def shear() -> list[Row]:
    return [
        (
            "Matrix4x4.shear_xy(45).multiply_point((1,1,0))",
            am.Matrix4x4.shear_xy(45).multiply_point(_v(1, 1, 0)),
            "x' = x + y cot 45 = 2",
        ),
        (
            "Matrix4x4.shear_xy(60).multiply_point((0,1,0))",
            am.Matrix4x4.shear_xy(60).multiply_point(_v(0, 1, 0)),
            "cot 60 = 0.5774",
        ),
    ]


def rotation_axes() -> list[Row]:
    r = am.Matrix4x4.rotate
    e = am.Quaternion.euler
    return [
        (
            "Matrix4x4.rotate(Quaternion.euler(0,0,45)) 3x3",
            np.asarray(r(e(0, 0, 45)))[:3, :3],
            "Rz(45) = [[c -s 0] [s c 0] [0 0 1]]",
        ),
        (
            "Matrix4x4.rotate(Quaternion.euler(30,0,0)) 3x3",
            np.asarray(r(e(30, 0, 0)))[:3, :3],
            "Rx(30) = [[1 0 0] [0 c -s] [0 s c]]",
        ),
        (
            "Matrix4x4.rotate(Quaternion.euler(0,60,0)) 3x3",
            np.asarray(r(e(0, 60, 0)))[:3, :3],
            "Ry(60) = [[c 0 s] [0 1 0] [-s 0 c]]",
        ),
        (
            "Matrix4x4.rotate(euler(0,0,45)) last row",
            np.asarray(r(e(0, 0, 45)))[3],
            "(0, 0, 0, 1); the OCR'd slide shows (0, 0, 1, 1) -- erratum E5",
        ),
    ]


def arbitrary_rotation() -> list[Row]:
    r = am.Matrix4x4.rotate
    e = am.Quaternion.euler
    ra = r(e(30, 60, 45))
    rb = r(e(0, 60, 0)) * r(e(30, 0, 0)) * r(e(0, 0, 45))
    return [
        ("Quaternion.euler(30, 60, 45)", e(30, 60, 45), "(0.3919, 0.3604, 0.2006, 0.8224)"),
        ("ra == ry * rx * rz", ra == rb, "True (Z -> X -> Y)"),
    ]


def composition_order() -> list[Row]:
    m = am.Matrix4x4
    t15, rz = m.translate(_v(1.5, 0, 0)), m.rotate(am.Quaternion.euler(0, 0, 45))
    t, s = m.translate(_v(1, 2, -3)), m.scale(_v(0.2, 0.2, 0.2))
    o = am.Vector3.zero
    trs, srt = t * rz * s, s * rz * t
    return [
        (
            "(Rz(45) * T(1.5,0,0)).multiply_point(0)",
            (rz * t15).multiply_point(o),
            "RT: T first, then Rz",
        ),
        (
            "(T(1.5,0,0) * Rz(45)).multiply_point(0)",
            (t15 * rz).multiply_point(o),
            "TR: Rz first, then T",
        ),
        ("(T * Rz * S).multiply_point(0)", trs.multiply_point(o), "TRS"),
        ("(S * Rz * T).multiply_point(0)", srt.multiply_point(o), "SRT"),
        ("TRS == SRT", trs == srt, "TRS != SRT"),
    ]


def trs_example() -> list[Row]:
    q = am.Quaternion.euler(0, 45, 0)
    m = am.Matrix4x4.trs(_v(1, 2, -3), q, _v(0.2, 0.2, 0.2))
    m2 = (
        am.Matrix4x4.translate(_v(1, 2, -3))
        * am.Matrix4x4.rotate(q)
        * am.Matrix4x4.scale(_v(0.2, 0.2, 0.2))
    )
    return [
        (
            "Matrix4x4.trs((1,2,-3), euler(0,45,0), 0.2).multiply_point((5,0,0))",
            m.multiply_point(_v(5, 0, 0)),
            "(1.707, 2, -3.707)",
        ),
        ("trs(...) == translate * rotate * scale", m == m2, "m = m2"),
    ]


def multiply_point() -> list[Row]:
    m = am.Matrix4x4.trs(_v(1, 2, 3), am.Quaternion.euler(0, 90, 0), _v(2, 2, 2))
    p = am.Matrix4x4.perspective(90, 1, 1, 10)
    return [
        (
            "TRS((1,2,3), euler(0,90,0), 2).multiply_point((1,0,0))",
            m.multiply_point(_v(1, 0, 0)),
            "position: (1, 2, 1)",
        ),
        (
            "TRS(...).multiply_vector((1,0,0))",
            m.multiply_vector(_v(1, 0, 0)),
            "vector, no translation: (0, 0, -2)",
        ),
        (
            "perspective(90,1,1,10).multiply_point((2,-1,-5))",
            p.multiply_point(_v(2, -1, -5)),
            "generic (divides by w): (0.4, -0.2, 0.7778)",
        ),
        (
            "perspective(90,1,1,10).multiply_point3x4((2,-1,-5))",
            p.multiply_point3x4(_v(2, -1, -5)),
            "fast, affine only: (2, -1, 3.8889)",
        ),
    ]


SEQUENCES = ("XYZ", "XZY", "XYX", "XZX", "YXZ", "YZX", "YXY", "YZY", "ZXY", "ZYX", "ZXZ", "ZYZ")


def euler_orders() -> list[Row]:
    rows: list[Row] = [
        (
            "Quaternion.euler(30, 60, 45) == euler_to_quat((45,30,60), 'zxy')",
            am.Quaternion.euler(30, 60, 45)
            == am.conversions.euler_to_quat((45, 30, 60), "zxy", degrees=True),
            "Unity: z, then x, then y (world axes)",
        ),
        (
            "... == euler_to_quat((60,30,45), 'YXZ')",
            am.Quaternion.euler(30, 60, 45)
            == am.conversions.euler_to_quat((60, 30, 45), "YXZ", degrees=True),
            "= Y, local X, local Z",
        ),
    ]
    for seq in SEQUENCES:
        q = am.conversions.euler_to_quat((30, 60, 45), seq, degrees=True)
        rows.append((f"euler_to_quat((30,60,45), '{seq}')", q, f"order {seq}"))
    return rows


def euler_to_matrix() -> list[Row]:
    a, b, c = 30.0, 60.0, 45.0
    cx, sx = math.cos(math.radians(a)), math.sin(math.radians(a))
    cy, sy = math.cos(math.radians(b)), math.sin(math.radians(b))
    cz, sz = math.cos(math.radians(c)), math.sin(math.radians(c))
    slide = np.array(
        [
            [cy * cz, cy * sz, -sy],
            [sx * sy * cz - cx * sz, sx * sy * sz + cx * cz, sx * cy],
            [cx * sy * cz + sx * sz, cx * sy * sz - sx * cz, cx * cy],
        ]
    )
    active = np.asarray(am.conversions.euler_to_matrix((a, b, c), "XYZ", degrees=True))
    return [
        ("euler_to_matrix((30,60,45), 'XYZ') = Rx Ry Rz", active, "active, column vectors"),
        ("slide's printed product at (30,60,45)", slide, "transposed (passive) -- erratum E6"),
        (
            "allclose(slide, euler_to_matrix((-30,-60,-45), 'XYZ'))",
            bool(
                np.allclose(
                    slide,
                    np.asarray(
                        am.conversions.euler_to_matrix((-30, -60, -45), "XYZ", degrees=True)
                    ),
                )
            ),
            "slide = (Rz Ry Rx)^T",
        ),
    ]


def euler_order() -> list[Row]:
    ext = am.conversions.euler_to_quat((30, 60, 45), "xyz", degrees=True)
    intr = am.conversions.euler_to_quat((45, 60, 30), "ZYX", degrees=True)
    return [
        (
            "euler_to_quat((30,60,45), 'xyz') == euler_to_quat((45,60,30), 'ZYX')",
            ext == intr,
            "fixed axes = local axes in reverse order",
        ),
    ]


def zxz() -> list[Row]:
    alpha, beta, gamma = 40.0, 30.0, 20.0
    r = np.asarray(am.conversions.euler_to_matrix((alpha, beta, gamma), "ZXZ", degrees=True))
    z0, z = np.array([0.0, 0.0, 1.0]), r[:, 2]
    n = np.cross(z0, z) / np.linalg.norm(np.cross(z0, z))
    rz = np.asarray(am.conversions.euler_to_matrix((alpha, 0, 0), "ZXZ", degrees=True))
    return [
        ("line of nodes N = z0 x z / |z0 x z|", n, "X axis after the first Z rotation"),
        ("Rz(alpha) x0", rz[:, 0], "same as N"),
        ("angle(z0, z) in degrees", math.degrees(math.acos(z[2])), "beta = 30"),
    ]


def vehicle() -> list[Row]:
    roll, pitch, yaw = 10.0, 20.0, 30.0
    return [
        (
            "Quaternion.euler(pitch, yaw, roll) == euler_to_quat((roll, pitch, yaw), 'zxy')",
            am.Quaternion.euler(pitch, yaw, roll)
            == am.conversions.euler_to_quat((roll, pitch, yaw), "zxy", degrees=True),
            "roll (z), pitch (x), then yaw (y)",
        ),
    ]


def non_uniqueness() -> list[Row]:
    e = am.Quaternion.euler
    slide_a = am.conversions.euler_to_quat((90, 45, 45), "zxy", degrees=True)
    slide_b = am.conversions.euler_to_quat((45, 0, -45), "zxy", degrees=True)
    return [
        (
            "angle(euler(0,180,0), euler(180,0,180))",
            e(0, 180, 0).angle(e(180, 0, 180)),
            "0: same orientation, different angles",
        ),
        ("Quaternion.euler(180,0,0).euler_angles", e(180, 0, 0).euler_angles, "(0, 180, 180)"),
        (
            "angle((z,x,y)=(90,45,45), (45,0,-45))",
            slide_a.angle(slide_b),
            "slide claims 0 -- erratum E7 (62.8 deg or more under every order)",
        ),
    ]


def gimbal_lock() -> list[Row]:
    q = am.conversions.euler_to_quat((30, 90, 0), "XYZ", degrees=True)
    z_axis = q * am.Vector3.forward
    lock = am.gimbal_lock(q, "XYZ")
    q2 = am.conversions.euler_to_quat((20, 90, 10), "XYZ", degrees=True)
    return [
        ("euler_to_quat((30,90,0),'XYZ') * Vector3.forward", z_axis, "current Z = X0 axis"),
        ("gimbal_lock(q, 'XYZ').locked", lock.locked, "True"),
        ("angle(XYZ(30,90,0), XYZ(20,90,10))", q.angle(q2), "0: X and Z turn the same DOF"),
    ]


def euler_interpolation() -> list[Row]:
    e = am.Quaternion.euler
    ident = am.Quaternion.identity
    half_a, half_b = e(0, 90, 0), e(90, 0, 90)
    return [
        (
            "angle(euler(0,180,0), euler(180,0,180))",
            e(0, 180, 0).angle(e(180, 0, 180)),
            "same key orientation",
        ),
        (
            "angle(euler(0,90,0), euler(90,0,90))",
            half_a.angle(half_b),
            "component-wise halfways differ",
        ),
        ("angle(identity, euler(90,0,90))", _deg(half_b), "not halfway (a 180 turn has 90)"),
        (
            "angle(identity, slerp(identity, euler(180,0,180), 0.5))",
            _deg(ident.slerp(e(180, 0, 180), 0.5)),
            "Slerp: 90, on the geodesic",
        ),
    ]


def rotation_vectors() -> list[Row]:
    rv = (0.0, math.pi / 2, 0.0)
    return [
        ("rotvec_to_quat((0, pi/2, 0))", am.rotvec_to_quat(rv), "axis * angle"),
        (
            "Quaternion.angle_axis(90, up)",
            am.Quaternion.angle_axis(90, am.Vector3.up),
            "(0, 0.7071, 0, 0.7071)",
        ),
        (
            "quat_to_axis_angle(angle_axis(120,(1,1,1)))",
            am.conversions.quat_to_axis_angle(
                am.Quaternion.angle_axis(120, _v(1, 1, 1)), degrees=True
            ),
            "(0.5774, 0.5774, 0.5774), 120",
        ),
    ]


def rodrigues() -> list[Row]:
    a = np.array([1.0, 2.0, 3.0]) / math.sqrt(14.0)
    th = math.radians(60.0)
    c, s = math.cos(th), math.sin(th)
    r = np.asarray(am.conversions.axis_angle_to_matrix(a, 60.0, degrees=True))
    built = np.eye(3) * c + np.asarray(am.symmetric(a)) * (1 - c) + np.asarray(am.skew(a)) * s
    return [
        ("axis_angle_to_matrix(a=(1,2,3)/|.|, 60)", r, "I cos + Sym (1-cos) + Skew sin"),
        ("allclose(I c + symmetric(a)(1-c) + skew(a) s)", bool(np.allclose(r, built)), "True"),
        (
            "R[0, 2]",
            r[0, 2],
            f"a_x a_z(1-c) + a_y s; slide's '-' gives "
            f"{a[0] * a[2] * (1 - c) - a[1] * s:.4f} -- erratum E8",
        ),
    ]


def matrix_representation() -> list[Row]:
    r = np.asarray(am.quat_to_matrix(am.Quaternion.euler(10, 20, 30)))
    a, b, c = r[:, 0], r[:, 1], r[:, 2]
    return [
        ("is_rotation_matrix(quat_to_matrix(euler(10,20,30)))", am.is_rotation_matrix(r), "True"),
        ("|a|, |b|, |c|", (np.linalg.norm(a), np.linalg.norm(b), np.linalg.norm(c)), "1, 1, 1"),
        ("b x c - a", np.cross(b, c) - a, "a = b x c"),
    ]


def quaternion_algebra() -> list[Row]:
    i, j, k = am.Quaternion(1, 0, 0, 0), am.Quaternion(0, 1, 0, 0), am.Quaternion(0, 0, 1, 0)
    n = am.Quaternion(1, 2, 3, 4)
    return [
        ("i * i", i * i, "-1"),
        ("i * j * k", i * j * k, "-1"),
        ("i * j, j * i", (tuple(i * j), tuple(j * i)), "k = ij = -ji"),
        ("Quaternion.identity", am.Quaternion.identity, "<0, 0, 0, 1>"),
        ("Quaternion(1,2,3,4).normalized", n.normalized, "q / |q|"),
        (
            "angle_axis(120, (1,1,1))",
            am.Quaternion.angle_axis(120, _v(1, 1, 1)),
            "(a sin 60, cos 60) = (0.5, 0.5, 0.5, 0.5)",
        ),
    ]


def quaternion_conversions() -> list[Row]:
    q = am.Quaternion.euler(30, 60, 45)
    m = np.asarray(am.quat_to_matrix(q))
    x, y, z, w = q.x, q.y, q.z, q.w
    slide_m = np.array(
        [
            [1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * w * z, 2 * x * z + 2 * w * y],
            [2 * x * y + 2 * w * z, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * w * x],
            [2 * x * z - 2 * w * y, 2 * y * z + 2 * w * x, 1 - 2 * x * x - 2 * y * y],
        ]
    )
    angle, axis = q.to_angle_axis()
    m1 = np.pad(m, ((1, 0), (1, 0)))  # 1-based indices as on the slide
    sw = math.sqrt(m1[1, 1] + m1[2, 2] + m1[3, 3] + 1) / 2
    slide_q = (
        (m1[2, 3] - m1[3, 2]) / (4 * sw),
        (m1[3, 1] - m1[1, 3]) / (4 * sw),
        (m1[1, 2] - m1[2, 3]) / (4 * sw),
        sw,
    )
    return [
        ("allclose(quat_to_matrix(q), slide formula)", bool(np.allclose(m, slide_m)), "True"),
        ("q.to_angle_axis()", (angle, *axis), "theta = 2 acos(w), a = v / sin(acos(w))"),
        ("matrix_to_quat(quat_to_matrix(q))", am.matrix_to_quat(m), "q = (0.3919, ...)"),
        (
            "slide's matrix->quaternion on the same matrix",
            slide_q,
            "wrong signs and z -- erratum E9",
        ),
    ]


def quaternion_products() -> list[Row]:
    e = am.Quaternion.euler
    p, q = e(0, 90, 0), e(90, 0, 0)
    v = am.Vector3.forward
    return [
        (
            "Quaternion.dot(identity, euler(0,90,0))",
            am.Quaternion.identity.dot(p),
            "cos 45: half of the 90 turn",
        ),
        ("euler(0,90,0) * euler(90,0,0)", p * q, "(0.5, 0.5, -0.5, 0.5)"),
        (
            "(p * q) * forward, p * (q * forward)",
            (tuple((p * q) * v), tuple(p * (q * v))),
            "q acts first -- erratum E10",
        ),
    ]


def quaternion_math() -> list[Row]:
    q = am.Quaternion(0, 0, 0, 2)
    u = am.Quaternion.angle_axis(90, am.Vector3.up)
    return [
        ("-Quaternion(1,2,3,4)", -am.Quaternion(1, 2, 3, 4), "(-x, -y, -z, -w)"),
        (
            "Quaternion(1,2,3,4).conjugate()",
            am.Quaternion(1, 2, 3, 4).conjugate(),
            "(-x, -y, -z, w)",
        ),
        ("Quaternion(0,0,0,2).reciprocal()", q.reciprocal(), "q*/|q|^2 = 0.5"),
        (
            "q * (q*/|q|), slide's inverse",
            q * (q.conjugate() / q.norm()),
            "2, not 1 -- erratum E11",
        ),
        ("angle_axis(90, up).log()", u.log(), "v theta with theta = 45 (half angle)"),
        ("angle_axis(90, up).log().exp()", u.log().exp(), "round trip"),
    ]


def interpolation() -> list[Row]:
    ident = am.Quaternion.identity
    ry90 = am.Quaternion.euler(0, 90, 0)
    ry270 = am.Quaternion.euler(0, 270, 0)
    d = ident.dot(ry270)
    th = math.acos(d)
    raw = ident * (math.sin(0.5 * th) / math.sin(th)) + ry270 * (math.sin(0.5 * th) / math.sin(th))
    return [
        (
            "angle(identity, lerp(identity, Ry90, 0.25))",
            _deg(ident.lerp(ry90, 0.25)),
            "21.598: Lerp is not constant speed",
        ),
        ("angle(identity, slerp(identity, Ry90, 0.25))", _deg(ident.slerp(ry90, 0.25)), "22.5"),
        (
            "slerp(identity, euler(0,270,0), 0.5).euler_angles",
            ident.slerp(ry270, 0.5).euler_angles,
            "(0, 315, 0): short way",
        ),
        (
            "slide's formula with theta = acos(p.q), no negation",
            raw.euler_angles,
            "(0, 135, 0): long way -- errata E12/E13",
        ),
        (
            "SquadSpline([0,1,2], [I, Ry90, euler(90,90,0)])(1.0) == Ry90",
            am.SquadSpline([0, 1, 2], [ident, ry90, am.Quaternion.euler(90, 90, 0)])(1.0) == ry90,
            "squad passes through every key (C1, not C2: erratum E14)",
        ),
    ]


def unity_api() -> list[Row]:
    q = am.Quaternion
    return [
        ("Quaternion.dot(identity, euler(0,90,0))", q.identity.dot(q.euler(0, 90, 0)), "0.7071"),
        (
            "Quaternion.angle_axis(90, up)  (Unity: AngleAxis)",
            q.angle_axis(90, am.Vector3.up),
            "slide writes AxisAngle -- erratum E16",
        ),
        (
            "Quaternion.look_rotation(right)",
            q.look_rotation(am.Vector3.right),
            "(0, 0.7071, 0, 0.7071)",
        ),
        (
            "Quaternion.from_to_rotation(up, forward)",
            q.from_to_rotation(am.Vector3.up, am.Vector3.forward),
            "(0.7071, 0, 0, 0.7071)",
        ),
        (
            "Quaternion.slerp(identity, euler(0,90,0), 0.5)",
            q.identity.slerp(q.euler(0, 90, 0), 0.5),
            "(0, 0.3827, 0, 0.9239)",
        ),
    ]


def catmull_rom_and_paths() -> list[Row]:
    pts = [(0, 0, 0), (1, 2, 0), (3, 2, 0), (4, 0, 0)]
    c = am.CatmullRom(pts)
    motion = am.PathMotion(am.CatmullRom(pts, "centripetal"), speed=1.0)
    pos, rot = motion(1.0)
    return [
        ("CatmullRom(P0..P3)(1.0)", c(1.0), "passes through P1 = (1, 2, 0)"),
        ("CatmullRom(P0..P3).derivative(1.0)", c.derivative(1.0), "(P2 - P0) / 2 = (1.5, 1, 0)"),
        ("CatmullRom(P0..P3).length", round(c.length, 4), "arc length (Gauss-Legendre)"),
        (
            "PathMotion(curve, speed=1)(1.0)",
            (pos, (rot * am.Vector3.forward)),
            "1 unit along the path, facing along it",
        ),
    ]


def hierarchical_scene() -> list[Row]:
    scene = am.scene.lecture()
    cube, sphere = scene.find("Cube"), scene.find("Cube/Sphere")
    assert cube is not None and sphere is not None  # the lecture's scene has both
    rows: list[Row] = [
        ("Cube.position at t = 0", cube.transform.position, "(5, 1, 0)"),
        ("Sphere.position at t = 0", sphere.transform.position, "Cube (5,1,0) + local (1,0,0)"),
    ]
    scene.run(0.5, fps=60)  # Mover: x = 5 + sin(2 pi t / 2); Orbit: 90 deg/s about up
    world = cube.transform.local_to_world_matrix * am.Matrix4x4.trs(
        sphere.transform.local_position,
        sphere.transform.local_rotation,
        sphere.transform.local_scale,
    )
    rows += [
        ("Cube.position at t = 0.5 s (Mover)", cube.transform.position, "(6, 1, 0)"),
        ("Sphere.position at t = 0.5 s (Orbit)", sphere.transform.position, "follows the Cube"),
        (
            "Cube.local_to_world * TRS(Sphere local) == Sphere.local_to_world",
            world == sphere.transform.local_to_world_matrix,
            "child world = parent world x local",
        ),
    ]
    return rows


Section = tuple[str, tuple[str, ...], Callable[[], list[Row]]]

SECTIONS: list[Section] = [
    ("LHS / RHS coordinate systems", ("Quaternion",), coordinate_systems),
    ("Homogeneous coordinates", ("Vector4",), homogeneous),
    ("Affine transformations", ("Matrix4x4",), affine),
    ("Column-major matrices", ("Matrix4x4",), column_major),
    ("Translation and its inverse", ("Matrix4x4",), translation),
    ("Scale and its inverse", ("Matrix4x4",), scale),
    ("Reflection", ("Matrix4x4",), reflection),
    ("Shear", ("Matrix4x4",), shear),
    ("Rotation about x / y / z (Unity LHS 'CW')", ("Matrix4x4",), rotation_axes),
    ("Arbitrary rotation = Ry * Rx * Rz", ("Matrix4x4",), arbitrary_rotation),
    ("Composing; order matters (RT, TR, TRS, SRT)", ("Matrix4x4",), composition_order),
    ("TRS example", ("Matrix4x4",), trs_example),
    ("MultiplyPoint / MultiplyPoint3x4 / MultiplyVector", ("Matrix4x4",), multiply_point),
    ("Euler angles and their 12 orders", ("conversions",), euler_orders),
    ("Euler angles to matrix", ("conversions",), euler_to_matrix),
    ("Euler angle order (fixed vs local axes)", ("conversions",), euler_order),
    ("ZXZ convention", ("conversions",), zxz),
    ("Vehicle roll / pitch / yaw", ("conversions",), vehicle),
    ("Euler angles are not unique", ("conversions",), non_uniqueness),
    ("Gimbal lock", ("conversions",), gimbal_lock),
    ("Interpolating Euler angles", ("Quaternion",), euler_interpolation),
    ("Rotation vectors and axis/angle", ("conversions",), rotation_vectors),
    ("Rodrigues: I cos + Symmetric (1 - cos) + Skew sin", ("conversions",), rodrigues),
    ("Matrix representation", ("quat_to_matrix", "is_rotation_matrix"), matrix_representation),
    ("Quaternions: ijk, identity, unit, as rotations", ("Quaternion",), quaternion_algebra),
    (
        "Quaternion <-> matrix, axis/angle",
        ("quat_to_matrix", "matrix_to_quat"),
        quaternion_conversions,
    ),
    ("Quaternion dot and multiplication", ("Quaternion",), quaternion_products),
    ("Quaternion math: negate, conjugate, inverse, exp, log", ("Quaternion",), quaternion_math),
    ("Interpolation: Lerp, Slerp, shortest path, Squad", ("Quaternion",), interpolation),
    ("Unity Quaternion API", ("Quaternion",), unity_api),
    ("Catmull-Rom splines and path-controlled motion", ("CatmullRom",), catmull_rom_and_paths),
    (
        "Hierarchical scene: Plane, Capsule, Cube (Mover), Sphere (Orbit)",
        ("Scene",),
        hierarchical_scene,
    ),
]


def render(sections: Iterable[Section] = SECTIONS) -> str:
    """Render the tour as text.

    Parameters
    ----------
    sections : iterable of (title, required armillary names, row function)
        The sections to render, in order.

    Returns
    -------
    str
        One block per section: ``call = value   | slide: ...`` lines.
    """
    out: list[str] = []
    for n, (title, needs, rows) in enumerate(sections, 1):
        out.append(f"\n== {n}. {title}")
        missing = [name for name in needs if not hasattr(am, name)]
        if missing:
            out.append(f"   not yet available (needs armillary.{', armillary.'.join(missing)})")
            continue
        for call, value, slide in rows():
            out.append(f"   {call} = {fmt(value)}")
            out.append(f"       slide / note: {slide}")
    return "\n".join(out)


def main() -> None:
    """Print the tour (``python -m armillary.tour``)."""
    print("armillary tour of 'Transformation & Representing Orientations'")
    print("(errata E1..E16 are explained in docs/lecture.md)")
    print("(euler_to_quat and the other conversions below: armillary.conversions, degrees=True)")
    print(render())


if __name__ == "__main__":
    main()
