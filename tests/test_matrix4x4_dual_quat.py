"""``Matrix4x4`` ↔ dual quaternions and screw parameters (the scalar API of rigid motions):
known answers, round trips, agreement with ``RigidTransform`` and scipy, bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, example, given

from armillary import Matrix4x4, Quaternion, RigidTransform, Vector3
from conftest import close, unit_quats, vec3s


def test_golden_translation_is_half_t_in_the_dual_part() -> None:
    m = Matrix4x4.translate((2, 4, 6))
    assert m.to_dual_quat() == [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0, 0.0]
    assert Matrix4x4.from_dual_quat((0, 0, 0, 1, 1, 2, 3, 0)).equals(m)


def test_golden_screw_of_a_quarter_turn_about_an_offset_line() -> None:
    """90° about the z line through (1, 0, 0), then 2 along z: axis z, moment p × z."""
    r = Quaternion.angle_axis(90, (0, 0, 1))
    c = Vector3(1, 0, 0)
    t = c - r * c + Vector3(0, 0, 2)
    axis, moment, angle, pitch = Matrix4x4.trs(t, r, (1, 1, 1)).screw_parameters()
    assert close(axis, (0, 0, 1), 1e-15) and close(moment, c.cross(axis), 1e-15)
    assert math.isclose(angle, 90, abs_tol=1e-12) and math.isclose(pitch, 2, abs_tol=1e-15)
    # a pure translation: angle 0, the axis along it
    axis, moment, angle, pitch = Matrix4x4.translate((0, 3, 4)).screw_parameters()
    assert (angle, pitch) == (0.0, 5.0) and close(axis, (0, 0.6, 0.8), 1e-15)


@given(vec3s, unit_quats())
def test_dual_quat_round_trip_property(t, q) -> None:
    m = Matrix4x4.trs(t, q, (1, 1, 1))
    d = m.to_dual_quat()
    assert Matrix4x4.from_dual_quat(d).approx_equal(m, 1e-9)
    # the double cover: −q̂ is the same motion
    assert Matrix4x4.from_dual_quat([-x for x in d]).approx_equal(m, 1e-9)


@given(vec3s, unit_quats())
def test_dual_quat_equals_rigid_transforms_property(t, q) -> None:
    m = Matrix4x4.trs(t, q, (1, 1, 1))
    dq = RigidTransform.from_matrix(np.asarray(m)).as_dual_quat()
    assert close(m.to_dual_quat(), dq, 1e-9)


@given(vec3s, unit_quats())
@example((0.0, 0.0, 2.2250738585e-313), Quaternion(0.0, 0.0, 0.0, 1.0))  # 1/|t| overflows
def test_screw_parameters_rebuild_the_motion_property(t, q) -> None:
    m = Matrix4x4.trs(t, q, (1, 1, 1))
    axis, moment, angle, pitch = m.screw_parameters()
    # near angle 0 the axis line recedes to infinity (|p| ~ |t| / angle): rebuilding the
    # motion from it loses ε |p|, so the property is checked away from that
    assume(angle == 0 or angle > 1e-3)
    p = axis.cross(moment)  # the point of the axis line nearest the origin
    r = Quaternion.angle_axis(angle, axis)
    rebuilt = Matrix4x4.trs(p - r * p + axis * pitch, r, (1, 1, 1))
    assert rebuilt.approx_equal(m, 1e-7)


@pytest.mark.parametrize(
    ("m", "message"),
    [
        (Matrix4x4.scale((2, 1, 1)), "m is not a rotation matrix"),
        (Matrix4x4.scale((1, 1, -1)), "m is not a rotation matrix"),
        (Matrix4x4.zero, "its last row must be"),
        (Matrix4x4.perspective(60, 1, 0.1, 10), "its last row must be"),
    ],
)
def test_non_rigid_matrices_are_value_errors(m: Matrix4x4, message: str) -> None:
    for call in (m.to_dual_quat, m.screw_parameters):
        with pytest.raises(ValueError, match=message):
            call()


@pytest.mark.parametrize(
    ("dq", "error", "message"),
    [
        ((0,) * 8, ValueError, "zero real part"),
        ((math.nan,) + (0,) * 7, ValueError, "dual_quat contains NaN"),
        ((0, 0, 0, 1, math.inf, 0, 0, 0), ValueError, "dual_quat must be finite"),
        ((1, 2, 3), ValueError, "dual_quat must have exactly 8 components"),
        ("abcdefgh", TypeError, "dual_quat"),
    ],
)
def test_bad_dual_quats(dq, error: type, message: str) -> None:
    with pytest.raises(error, match=message):
        Matrix4x4.from_dual_quat(dq)
