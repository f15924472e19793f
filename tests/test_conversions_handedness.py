"""Handedness: mirroring one axis (S = diag with -1 on that axis)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import armillary as ar
from armillary import Quaternion, Vector3

AXES = ["x", "y", "z"]
SEQS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQS = SEQS + [s.lower() for s in SEQS]
comp = st.floats(-10, 10, allow_nan=False)
vec = st.tuples(comp, comp, comp)
quats = st.tuples(comp, comp, comp, comp).filter(lambda q: np.linalg.norm(q) > 1e-3)
angle = st.floats(-360, 360, allow_nan=False)


def S(axis: str) -> np.ndarray:
    d = np.ones(3)
    d["xyz".index(axis)] = -1
    return np.diag(d)


def test_known_points_and_quaternions():
    assert ar.mirror_point((1, 2, 3)).equals(Vector3(1, 2, -3))
    assert ar.mirror_point((1, 2, 3), "x").equals(Vector3(-1, 2, 3))
    assert ar.mirror_direction((1, 2, 3), "y").equals(Vector3(1, -2, 3))
    q = Quaternion(0.1, 0.2, 0.3, 0.9)
    assert ar.mirror_quat(q).equals(Quaternion(-0.1, -0.2, 0.3, 0.9))
    assert ar.mirror_quat(q, "x").equals(Quaternion(0.1, -0.2, -0.3, 0.9))
    # Unity yaw +90 (about +y, left-handed) becomes yaw -90 in the z-flipped frame
    yaw = Quaternion.euler(0, 90, 0)
    assert ar.mirror_quat(yaw).approx_equal(Quaternion.euler(0, -90, 0), 1e-15)


@settings(max_examples=150)
@given(quats, st.sampled_from(AXES), vec)
def test_mirror_quat_is_s_r_s(q, axis, p):
    r = ar.quat_to_matrix(q)
    want = S(axis) @ r @ S(axis)
    assert np.allclose(ar.quat_to_matrix(ar.mirror_quat(q, axis)), want, rtol=0, atol=1e-14)
    assert np.allclose(ar.mirror_matrix(r, axis), want, rtol=0, atol=0)
    # The physical statement: mirror(R p) == R' mirror(p)
    lhs = np.array(list(ar.mirror_point(r @ np.array(p), axis)))
    rhs = ar.mirror_matrix(r, axis) @ np.array(list(ar.mirror_point(p, axis)))
    assert np.allclose(lhs, rhs, rtol=0, atol=1e-12)


@settings(max_examples=150)
@given(quats, vec, st.sampled_from(AXES))
def test_mirror_twice_is_identity(q, p, axis):
    assert ar.mirror_quat(ar.mirror_quat(q, axis), axis).equals(Quaternion(*q))
    assert ar.mirror_point(ar.mirror_point(p, axis), axis).equals(Vector3(*p))
    m = np.arange(9.0).reshape(3, 3)
    assert np.array_equal(ar.mirror_matrix(ar.mirror_matrix(m, axis), axis), m)


@settings(max_examples=150)
@given(st.sampled_from(SEQS), st.sampled_from(AXES), angle, angle, angle)
def test_mirror_euler_same_sequence(seq, axis, a, b, c):
    m = ar.conversions.euler_to_matrix((a, b, c), seq, degrees=True)
    mirrored = ar.conversions.mirror_euler((a, b, c), seq, axis, degrees=True)
    assert np.allclose(
        ar.conversions.euler_to_matrix(mirrored, seq, degrees=True),
        S(axis) @ m @ S(axis),
        rtol=0,
        atol=1e-14,
    )
    assert ar.conversions.mirror_euler(mirrored, seq, axis, degrees=True) == (a, b, c)
    rad = ar.conversions.mirror_euler(np.radians((a, b, c)), seq, axis, degrees=False)
    assert np.allclose(rad, np.radians(mirrored))


def test_mirror_euler_known():
    # Unity order zxy (z, x, y), flipping z: roll kept, pitch and yaw reversed.
    assert ar.conversions.mirror_euler((10, 20, 30), "zxy", degrees=True) == (10, -20, -30)


def test_mirror_4x4():
    m = np.arange(16.0).reshape(4, 4)
    s4 = np.diag([1.0, 1.0, -1.0, 1.0])
    out = ar.mirror_matrix(m)
    assert out.shape == (4, 4) and np.array_equal(out, s4 @ m @ s4)
    # translation column: z component flips
    assert out[2, 3] == -m[2, 3] and out[0, 3] == m[0, 3]


def test_mirror_matrix4x4_type():
    matrix4x4 = getattr(ar, "Matrix4x4", None)
    if matrix4x4 is None:
        pytest.skip("Matrix4x4 not in this build")
    m = matrix4x4.translate((1, 2, 3))
    out = ar.mirror_matrix(m)
    assert isinstance(out, matrix4x4)


def test_bad_axis_and_shapes():
    for bad in ["w", "Z", "", "xy"]:
        with pytest.raises(ValueError, match="axis must be"):
            ar.mirror_point((1, 2, 3), bad)
    with pytest.raises(ValueError, match="m must be a 3x3 or 4x4"):
        ar.mirror_matrix(np.eye(2))
    with pytest.raises(ValueError, match="p contains NaN"):
        ar.mirror_point((float("nan"), 0, 0))
    with pytest.raises(ValueError, match="q must have exactly 4"):
        ar.mirror_quat((1, 2, 3))
    with pytest.raises(ValueError, match="unknown sequence"):
        ar.conversions.mirror_euler((1, 2, 3), "xyy", degrees=True)
    with pytest.raises(TypeError):
        ar.mirror_point(None)  # type: ignore[arg-type]
