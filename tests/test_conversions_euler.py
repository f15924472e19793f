"""Euler angles: sequences, conversions to and from quaternions and matrices, gimbal lock."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import armillary as ar
from armillary import Quaternion

TAIT_BRYAN = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]
PROPER = ["XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
ALL_SEQS = [s for s in TAIT_BRYAN + PROPER] + [s.lower() for s in TAIT_BRYAN + PROPER]
AXIS = {"x": 0, "y": 1, "z": 2}


def elementary(axis: str, deg: float) -> np.ndarray:
    """Textbook elementary matrices (docs/unity-semantics.md §1.2), written out independently
    of armillary."""
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return {
        "x": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
        "y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
        "z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]),
    }[axis]


def rotation_angle_deg(q1, q2) -> float:
    """Angle (degrees) of the rotation between two unit quaternions; sign-insensitive."""
    a, b = np.asarray(q1, float), np.asarray(q2, float)
    a, b = a / np.linalg.norm(a), b / np.linalg.norm(b)
    d, s = np.linalg.norm(a - b), np.linalg.norm(a + b)
    return math.degrees(4 * math.atan2(min(d, s), max(d, s)))


angle = st.floats(-360, 360, allow_nan=False)
seqs = st.sampled_from(ALL_SEQS)


# ------------------------------------------------------------------ known answers


# docs/unity-semantics.md §6.3 (G): Unity.Mathematics quaternion.EulerXYZ...ZYX(radians(-50, 28,
# 39)). UM orders are EXTRINSIC and the float3 is always (x, y, z) by axis, whatever the order.
UM_TABLE = {
    "zxy": (-0.3133549, 0.3435619, 0.3899215, 0.7948176),
    "xyz": (-0.4597331, 0.06979711, 0.3899215, 0.7948176),
    "xzy": (-0.3133549, 0.06979711, 0.3899215, 0.8630749),
    "yxz": (-0.4597331, 0.06979711, 0.1971690, 0.8630748),
    "yzx": (-0.4597331, 0.3435619, 0.1971690, 0.7948176),
    "zyx": (-0.3133549, 0.3435619, 0.1971690, 0.8630749),
}
UM_TABLE_30_60_45 = {
    "zxy": (0.391904, 0.360423, 0.200562, 0.822363),
    "xyz": (0.022260, 0.531976, 0.200562, 0.822363),
    "xzy": (0.391904, 0.531976, 0.200562, 0.723317),
    "yxz": (0.022260, 0.531976, 0.439680, 0.723317),
    "yzx": (0.022260, 0.360423, 0.439680, 0.822363),
    "zyx": (0.391904, 0.360423, 0.439680, 0.723317),
}


@pytest.mark.parametrize("seq", sorted(UM_TABLE))
def test_golden_um_euler_table(seq):
    xyz = np.radians([-50.0, 28.0, 39.0])
    angles = [xyz[AXIS[c]] for c in seq]
    q = ar.conversions.euler_to_quat(angles, seq, degrees=False)
    assert np.allclose(list(q), UM_TABLE[seq], rtol=0, atol=1e-6)
    # the same rotation as the intrinsic reversed sequence with reversed angles
    q2 = ar.conversions.euler_to_quat(angles[::-1], seq[::-1].upper(), degrees=False)
    assert rotation_angle_deg(q, q2) < 1e-12


@pytest.mark.parametrize("seq", sorted(UM_TABLE_30_60_45))
def test_golden_um_euler_table_30_60_45(seq):
    xyz = {"x": 30.0, "y": 60.0, "z": 45.0}
    q = ar.conversions.euler_to_quat([xyz[c] for c in seq], seq, degrees=True)
    assert np.allclose(list(q), UM_TABLE_30_60_45[seq], rtol=0, atol=1e-6)


def test_golden_unity_matrix_rotate_euler_10_20_30():
    # docs/unity-semantics.md §2.9 (G): Matrix4x4.Rotate(Euler(10, 20, 30)); Euler(x, y, z) is "zxy"
    # (z, x, y).
    m = ar.conversions.euler_to_matrix((30, 10, 20), "zxy", degrees=True)
    want = [
        [0.84349, -0.41841, 0.33682],
        [0.49240, 0.85287, -0.17365],
        [-0.21461, 0.31232, 0.92542],
    ]
    assert m.shape == (3, 3) and m.dtype == np.float64
    assert np.allclose(m, want, rtol=0, atol=1e-5)


def test_intrinsic_and_extrinsic_products_are_the_documented_ones():
    a, b, c = 10.0, -25.0, 70.0
    rx, ry, rz = elementary("x", a), elementary("y", b), elementary("z", c)
    assert np.allclose(
        ar.conversions.euler_to_matrix((a, b, c), "XYZ", degrees=True),
        rx @ ry @ rz,
        rtol=0,
        atol=1e-15,
    )
    assert np.allclose(
        ar.conversions.euler_to_matrix((a, b, c), "xyz", degrees=True),
        rz @ ry @ rx,
        rtol=0,
        atol=1e-15,
    )


def test_lecture_rx_ry_rz_slide():
    """The lecture's "Euler Angles to Matrix Conversion" slide.

    Its elementary matrices are the TRANSPOSES of the textbook ones (Rx = [[1,0,0],[0,c,s],
    [0,-s,c]], i.e. row-vector / passive form), and its printed product is
    ``[[cy cz, cy sz, -sy], [sx sy cz - cx sz, sx sy sz + cx cz, sx cy],
    [cx sy cz + sx sz, cx sy sz - sx cz, cx cy]]``. That is the transpose of extrinsic
    "xyz" (Rz·Ry·Rx with textbook matrices), equivalently intrinsic "XYZ" with negated angles.
    """
    x, y, z = 30.0, -40.0, 75.0
    cx, sx = math.cos(math.radians(x)), math.sin(math.radians(x))
    cy, sy = math.cos(math.radians(y)), math.sin(math.radians(y))
    cz, sz = math.cos(math.radians(z)), math.sin(math.radians(z))
    slide = np.array(
        [
            [cy * cz, cy * sz, -sy],
            [sx * sy * cz - cx * sz, sx * sy * sz + cx * cz, sx * cy],
            [cx * sy * cz + sx * sz, cx * sy * sz - sx * cz, cx * cy],
        ]
    )
    # The slide's own factors multiply to its printed product.
    lx, ly, lz = elementary("x", x).T, elementary("y", y).T, elementary("z", z).T
    assert np.allclose(lx @ ly @ lz, slide, rtol=0, atol=1e-15)
    assert np.allclose(
        ar.conversions.euler_to_matrix((x, y, z), "xyz", degrees=True).T, slide, rtol=0, atol=1e-15
    )
    assert np.allclose(
        ar.conversions.euler_to_matrix((-x, -y, -z), "XYZ", degrees=True), slide, rtol=0, atol=1e-15
    )
    # ... and it is NOT the textbook intrinsic XYZ (a test that can fail).
    assert not np.allclose(
        ar.conversions.euler_to_matrix((x, y, z), "XYZ", degrees=True), slide, rtol=0, atol=1e-3
    )


def test_lecture_erratum_zxy_90_45_45_is_not_45_0_m45():
    """Lecture: "(z, x, y) = (90, 45, 45) = (45, 0, -45)". Erratum: false in every order.

    Assigning z=90, x=45, y=45 versus z=45, x=0, y=-45 and composing in each of the 6 axis
    orders, intrinsic and extrinsic, the rotation between the two results is never 0:
    zxy 90.0°, ZXY 120.0°, zyx/ZYX/xyz/XYZ 105.7504°, xzy 138.5904°, XZY 62.7994°,
    yzx 62.7994°, YZX 138.5904°, yxz 120.0°, YXZ 90.0° (minimum 62.8°). In Unity's order
    ("zxy") the matrices are [[0.5, -0.7071, 0.5], [0.7071, 0, -0.7071], [0.5, 0.7071, 0.5]]
    and [[0.5, -0.5, -0.7071], [0.7071, 0.7071, 0], [0.5, -0.5, 0.7071]]: only the first
    column agrees. Transposing (the lecture's passive matrices) preserves these angles.
    """
    a = {"z": 90.0, "x": 45.0, "y": 45.0}
    b = {"z": 45.0, "x": 0.0, "y": -45.0}
    got = {}
    for perm in itertools.permutations("zxy"):
        for seq in ("".join(perm), "".join(perm).upper()):
            qa = ar.conversions.euler_to_quat([a[c.lower()] for c in seq], seq, degrees=True)
            qb = ar.conversions.euler_to_quat([b[c.lower()] for c in seq], seq, degrees=True)
            got[seq] = rotation_angle_deg(qa, qb)
    assert min(got.values()) > 60
    assert got["zxy"] == pytest.approx(90.0, abs=1e-9)
    assert got["XZY"] == pytest.approx(62.7994, abs=1e-4)
    ma = ar.conversions.euler_to_matrix((90, 45, 45), "zxy", degrees=True)
    mb = ar.conversions.euler_to_matrix((45, 0, -45), "zxy", degrees=True)
    assert np.allclose(ma[:, 0], mb[:, 0], rtol=0, atol=1e-12)
    assert not np.allclose(ma, mb, rtol=0, atol=1e-3)


# --------------------------------------------------------------------- Unity order


@settings(max_examples=100)
@given(angle, angle, angle)
def test_unity_euler_is_extrinsic_zxy_and_intrinsic_yxz(x, y, z):
    u = Quaternion.euler(x, y, z)
    assert ar.conversions.euler_to_quat((z, x, y), "zxy", degrees=True).approx_equal(u, atol=1e-14)
    assert ar.conversions.euler_to_quat((y, x, z), "YXZ", degrees=True).approx_equal(u, atol=1e-14)


def test_golden_unity_euler_angles_round_trip_30_60_45():
    # docs/unity-semantics.md §2.10 (G): Euler(30,60,45).eulerAngles == (30, 60, 45): here "zxy" ->
    # (z, x, y)
    q = Quaternion.euler(30, 60, 45)
    assert np.allclose(
        ar.conversions.quat_to_euler(q, "zxy", degrees=True), (45, 30, 60), rtol=0, atol=1e-12
    )
    assert np.allclose(
        ar.conversions.quat_to_euler(q, "YXZ", degrees=True), (60, 30, 45), rtol=0, atol=1e-12
    )


# ------------------------------------------------------------------ gimbal lock


@pytest.mark.parametrize("x", [90.0, -90.0])
def test_unity_order_gimbal_lock(x):
    # Unity order "zxy" = (z, x, y); x = ±90 is the lock.
    q = ar.conversions.euler_to_quat((25.0, x, 40.0), "zxy", degrees=True)
    g = ar.gimbal_lock(q, "zxy")
    assert g.locked and bool(g)
    assert g.margin_degrees < 1e-10
    assert g.assumption is not None and "third angle set to 0" in g.assumption
    z2, x2, y2 = ar.conversions.quat_to_euler(q, "zxy", degrees=True)
    assert y2 == 0.0 and x2 == pytest.approx(x, abs=1e-9)
    assert (
        rotation_angle_deg(ar.conversions.euler_to_quat((z2, x2, y2), "zxy", degrees=True), q)
        < 1e-12
    )
    # Only one combination of z and y is determined. R = Ry(y)·Rx(±90)·Rz(z) and
    # Rx(+90)·Rz(d) = Ry(-d)·Rx(+90): at +90 y - z is fixed, at -90 y + z is.
    d = 17.0
    moved = (25.0 + d, x, 40.0 + d) if x > 0 else (25.0 + d, x, 40.0 - d)
    assert rotation_angle_deg(ar.conversions.euler_to_quat(moved, "zxy", degrees=True), q) < 1e-12
    wrong = (25.0 + d, x, 40.0 - d) if x > 0 else (25.0 + d, x, 40.0 + d)
    assert rotation_angle_deg(ar.conversions.euler_to_quat(wrong, "zxy", degrees=True), q) > 30


def test_lecture_gimbal_lock_30_about_x_then_90_about_y():
    """Lecture: "Rotate 30 about X, then rotate 90 about Y. The current Z-axis is in line
    with X0": intrinsic XYZ (30, 90, γ). A further turn about the current Z is a turn about
    X0, so changing the third angle by d equals changing the first by d."""
    r = ar.conversions.euler_to_matrix((30, 90, 0), "XYZ", degrees=True)
    assert np.allclose(r[:, 2], (1, 0, 0), rtol=0, atol=1e-15)
    q = ar.conversions.euler_to_quat((30, 90, 0), "XYZ", degrees=True)
    assert ar.gimbal_lock(q, "XYZ").locked
    for d in (10.0, -55.0):
        a = ar.conversions.euler_to_quat((30, 90, d), "XYZ", degrees=True)
        b = ar.conversions.euler_to_quat((30 + d, 90, 0), "XYZ", degrees=True)
        assert rotation_angle_deg(a, b) < 1e-12
    assert not ar.gimbal_lock(
        ar.conversions.euler_to_quat((30, 60, 0), "XYZ", degrees=True), "XYZ"
    ).locked


@pytest.mark.parametrize(
    ("angles", "seq", "margin"),
    [
        ((10, 89, 20), "XYZ", 1.0),
        ((10, -87.5, 20), "zyx", 2.5),
        ((10, 0.05, 20), "ZXZ", 0.05),
        ((10, 179.5, 20), "yxy", 0.5),
        ((10, 45, 20), "YZX", 45.0),
        ((10, 90, 20), "ZYZ", 90.0),
    ],
)
def test_gimbal_margin(angles, seq, margin):
    q = ar.conversions.euler_to_quat(angles, seq, degrees=True)
    g = ar.gimbal_lock(q, seq)
    assert g.margin_degrees == pytest.approx(margin, abs=1e-9)
    assert g.locked == (margin <= 0.1)
    assert ar.gimbal_lock(q, seq, tol_degrees=margin + 1e-6).locked
    assert not ar.gimbal_lock(q, seq, tol_degrees=margin - 1e-6).locked
    if g.locked:
        # locked by tolerance, but not exactly: no angle was zeroed
        assert "no angle was set to 0" in g.assumption
        assert ar.conversions.quat_to_euler(q, seq, degrees=True)[2] == pytest.approx(
            angles[2], abs=1e-6
        )
    else:
        assert g.assumption is None


def test_gimbal_result_is_immutable_and_has_repr():
    g = ar.gimbal_lock(ar.conversions.euler_to_quat((1, 90, 2), "XYZ", degrees=True), "XYZ")
    with pytest.raises(AttributeError):
        g.locked = False  # type: ignore[misc]
    r = repr(g)
    assert r.startswith("GimbalLock(") and "locked=True" in r and "XYZ" in r
    assert isinstance(g, ar.GimbalLock)


def test_gimbal_bad_tolerance():
    with pytest.raises(ValueError, match="tol_degrees"):
        ar.gimbal_lock((0, 0, 0, 1), "XYZ", tol_degrees=-1)
    with pytest.raises(ValueError, match="tol_degrees"):
        ar.gimbal_lock((0, 0, 0, 1), "XYZ", tol_degrees=float("nan"))


# --------------------------------------------------------------- property tests


@settings(max_examples=200)
@given(seqs, angle, angle, angle)
def test_round_trip_all_conventions(seq, a, b, c):
    q = ar.conversions.euler_to_quat((a, b, c), seq, degrees=True)
    back = ar.conversions.quat_to_euler(q, seq, degrees=True)
    q2 = ar.conversions.euler_to_quat(back, seq, degrees=True)
    assert rotation_angle_deg(q, q2) < 1e-11
    back2 = ar.conversions.quat_to_euler(q2, seq, degrees=True)
    assert rotation_angle_deg(ar.conversions.euler_to_quat(back2, seq, degrees=True), q) < 1e-11
    # ranges
    assert all(-180 < v <= 180 for v in back)
    if seq[0].lower() == seq[2].lower():
        assert 0 <= back[1] <= 180
    else:
        assert -90 <= back[1] <= 90
    # matrix path agrees
    m = ar.conversions.euler_to_matrix((a, b, c), seq, degrees=True)
    assert np.allclose(m, ar.quat_to_matrix(q), rtol=0, atol=1e-14)
    assert (
        rotation_angle_deg(
            ar.conversions.euler_to_quat(
                ar.conversions.matrix_to_euler(m, seq, degrees=True), seq, degrees=True
            ),
            q,
        )
        < 1e-11
    )


@settings(max_examples=100)
@given(seqs, angle, angle, angle)
def test_double_cover_gives_same_angles(seq, a, b, c):
    q = ar.conversions.euler_to_quat((a, b, c), seq, degrees=True)
    neg = (-q.x, -q.y, -q.z, -q.w)
    d = np.subtract(
        ar.conversions.quat_to_euler(q, seq, degrees=True),
        ar.conversions.quat_to_euler(neg, seq, degrees=True),
    )
    assert np.allclose((d + 180) % 360 - 180, 0, rtol=0, atol=1e-9)
    assert np.allclose(ar.quat_to_matrix(q), ar.quat_to_matrix(neg), rtol=0, atol=1e-15)


@settings(max_examples=100)
@given(seqs, st.floats(0.01, 100), angle, angle, angle)
def test_scale_invariant(seq, s, a, b, c):
    q = ar.conversions.euler_to_quat((a, b, c), seq, degrees=True)
    scaled = (q.x * s, q.y * s, q.z * s, q.w * s)
    d = np.subtract(
        ar.conversions.quat_to_euler(q, seq, degrees=True),
        ar.conversions.quat_to_euler(scaled, seq, degrees=True),
    )
    assert np.allclose((d + 180) % 360 - 180, 0, rtol=0, atol=1e-9)


@settings(max_examples=100)
@given(seqs, angle, st.sampled_from([-90.0, 90.0, 0.0, 180.0]), angle)
def test_exact_lock_zeroes_third_angle(seq, a, mid, c):
    proper = seq[0].lower() == seq[2].lower()
    if proper and mid in (-90.0, 90.0):
        mid = 0.0 if mid > 0 else 180.0
    if not proper and mid in (0.0, 180.0):
        mid = 90.0
    q = ar.conversions.euler_to_quat((a, mid, c), seq, degrees=True)
    back = ar.conversions.quat_to_euler(q, seq, degrees=True)
    assert back[2] == 0.0
    assert rotation_angle_deg(ar.conversions.euler_to_quat(back, seq, degrees=True), q) < 1e-11


def test_radians_and_degrees_agree():
    q1 = ar.conversions.euler_to_quat((10, 20, 30), "ZYX", degrees=True)
    q2 = ar.conversions.euler_to_quat(np.radians([10, 20, 30]), "ZYX", degrees=False)
    assert q1.approx_equal(q2, atol=1e-16)
    r = ar.conversions.quat_to_euler(q1, "ZYX", degrees=False)
    assert np.allclose(r, np.radians([10, 20, 30]), rtol=0, atol=1e-15)


def test_accepts_vector3_and_arrays():
    a = ar.conversions.euler_to_quat(ar.Vector3(1, 2, 3), "xyz", degrees=True)
    b = ar.conversions.euler_to_quat(np.array([1.0, 2.0, 3.0]), "xyz", degrees=True)
    c = ar.conversions.euler_to_quat([1, 2, 3], "xyz", degrees=True)
    assert a.equals(b) and b.equals(c)
    assert ar.conversions.quat_to_euler(
        np.array(list(a)), "xyz", degrees=True
    ) == ar.conversions.quat_to_euler(a, "xyz", degrees=True)


# ------------------------------------------------------------------- bad input


@pytest.mark.parametrize("seq", ["xyx2", "XyZ", "xxy", "XYY", "", "abc", "xy", "XYZX"])
def test_bad_sequences(seq):
    with pytest.raises(ValueError) as e:
        ar.conversions.euler_to_quat((1, 2, 3), seq, degrees=True)
    msg = str(e.value)
    assert repr(seq).strip("'") in msg and "ZXZ" in msg and "intrinsic" in msg
    for f in (ar.conversions.quat_to_euler, ar.gimbal_lock):
        with pytest.raises(ValueError, match="unknown sequence"):
            f((0, 0, 0, 1), seq)
    with pytest.raises(ValueError, match="unknown sequence"):
        ar.conversions.matrix_to_euler(np.eye(3), seq, degrees=True)


def test_bad_angles_and_quaternions():
    with pytest.raises(ValueError, match="angles contains NaN"):
        ar.conversions.euler_to_quat((1, float("nan"), 3), "xyz", degrees=True)
    with pytest.raises(ValueError, match="angles must be finite"):
        ar.conversions.euler_to_matrix((1, float("inf"), 3), "xyz", degrees=True)
    with pytest.raises(ValueError, match="angles must have exactly 3"):
        ar.conversions.euler_to_quat((1, 2), "xyz", degrees=True)
    with pytest.raises(TypeError, match="angles"):
        ar.conversions.euler_to_quat(5, "xyz", degrees=True)
    with pytest.raises(TypeError, match="angles"):
        ar.conversions.euler_to_quat(("a", "b", "c"), "xyz", degrees=True)
    with pytest.raises(TypeError):
        ar.conversions.euler_to_quat((1, 2, 3), 3, degrees=True)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="q contains NaN"):
        ar.conversions.quat_to_euler((0, float("nan"), 0, 1), "xyz", degrees=True)
    with pytest.raises(ValueError, match="q must be finite"):
        ar.conversions.quat_to_euler((0, float("inf"), 0, 1), "xyz", degrees=True)
    with pytest.raises(ValueError, match="q has zero length"):
        ar.conversions.quat_to_euler((0, 0, 0, 0), "xyz", degrees=True)
    with pytest.raises(ValueError, match="q must have exactly 4"):
        ar.conversions.quat_to_euler((0, 0, 1), "xyz", degrees=True)
    with pytest.raises(ValueError, match="m is not a rotation"):
        ar.conversions.matrix_to_euler(np.diag([1.0, 1.0, -1.0]), "xyz", degrees=True)
    with pytest.raises(ValueError, match="m must be a 3x3"):
        ar.conversions.matrix_to_euler(np.eye(4), "xyz", degrees=True)
