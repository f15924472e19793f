"""Differential tests against scipy.spatial.transform.Rotation (quaternions scalar-last)."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import armillary as ar

Rotation = pytest.importorskip("scipy.spatial.transform").Rotation

SEQS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQS = SEQS + [s.lower() for s in SEQS]
angle = st.floats(-360, 360, allow_nan=False)
comp = st.floats(-1, 1, allow_nan=False)
quats = st.tuples(comp, comp, comp, comp).filter(lambda q: np.linalg.norm(q) > 1e-2)


def same_rotation(q1, q2, atol=1e-13) -> bool:
    a, b = np.asarray(list(q1), float), np.asarray(list(q2), float)
    return bool(np.allclose(a, b, rtol=0, atol=atol) or np.allclose(a, -b, rtol=0, atol=atol))


def wrapped_close(a, b, atol) -> bool:
    d = np.subtract(a, b)
    return bool(np.allclose((d + 180) % 360 - 180, 0, rtol=0, atol=atol))


def scipy_margin_deg(seq, middle_deg) -> float:
    if seq[0].lower() == seq[2].lower():
        return min(abs(middle_deg), abs(180 - middle_deg))
    return 90 - abs(middle_deg)


@settings(max_examples=200)
@given(st.sampled_from(SEQS), angle, angle, angle)
def test_from_euler_all_conventions(seq, a, b, c):
    want = Rotation.from_euler(seq, [a, b, c], degrees=True).as_quat()
    assert same_rotation(ar.conversions.euler_to_quat((a, b, c), seq, degrees=True), want)
    m = Rotation.from_euler(seq, [a, b, c], degrees=True).as_matrix()
    assert np.allclose(
        ar.conversions.euler_to_matrix((a, b, c), seq, degrees=True), m, rtol=0, atol=1e-14
    )


@settings(max_examples=200)
@given(st.sampled_from(SEQS), quats)
def test_as_euler_all_conventions(seq, q):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        want = Rotation.from_quat(q).as_euler(seq, degrees=True)
    got = ar.conversions.quat_to_euler(q, seq, degrees=True)
    if scipy_margin_deg(seq, want[1]) > 1e-4:
        assert wrapped_close(got, want, atol=1e-9)
    # whatever the angles, both describe the input
    assert same_rotation(
        ar.conversions.euler_to_quat(got, seq, degrees=True), Rotation.from_quat(q).as_quat(), 1e-12
    )


@pytest.mark.parametrize("seq", SEQS)
@pytest.mark.parametrize("first", [-150.0, 0.0, 25.0, 180.0])
@pytest.mark.parametrize("third", [-60.0, 0.0, 33.0])
def test_as_euler_gimbal_lock_inputs_agree_with_scipy(seq, first, third):
    proper = seq[0].lower() == seq[2].lower()
    for mid in (0.0, 180.0) if proper else (90.0, -90.0):
        r = Rotation.from_euler(seq, [first, mid, third], degrees=True)
        with pytest.warns(UserWarning, match="Gimbal lock"):
            want = r.as_euler(seq, degrees=True)
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # armillary does not warn
            got = ar.conversions.quat_to_euler(r.as_quat(), seq, degrees=True)
        assert got[2] == 0.0 and want[2] == 0.0
        assert wrapped_close(got, want, atol=1e-9), (seq, mid, got, want)


@pytest.mark.parametrize("seq", ["XYZ", "zxy", "ZXZ", "yxy"])
def test_near_lock_band_is_more_accurate_than_scipy(seq):
    """scipy snaps to gimbal lock within 1e-7 rad and loses up to that much rotation;
    armillary keeps three angles there and reproduces the rotation to rounding."""
    proper = seq[0].lower() == seq[2].lower()
    mid = 1e-9 if proper else math.pi / 2 - 1e-9
    q = Rotation.from_euler(seq, [0.7, mid, 0.4]).as_quat()
    with pytest.warns(UserWarning):
        s = Rotation.from_euler(seq, Rotation.from_quat(q).as_euler(seq)).as_quat()
    a = ar.conversions.euler_to_quat(
        ar.conversions.quat_to_euler(q, seq, degrees=False), seq, degrees=False
    )
    assert not same_rotation(s, q, 1e-11)  # scipy lost ~1e-9
    assert same_rotation(a, q, 1e-15)
    assert not ar.gimbal_lock(q, seq, tol_degrees=1e-9).locked


@settings(max_examples=200)
@given(st.tuples(*(st.floats(-4, 4, allow_nan=False),) * 3))
def test_rotvec(v):
    r = Rotation.from_rotvec(v)
    assert np.allclose(
        list(ar.rotvec_to_quat(v)), r.as_quat(), rtol=0, atol=1e-15
    ) or same_rotation(ar.rotvec_to_quat(v), r.as_quat(), 1e-15)
    assert np.allclose(ar.rotvec_to_matrix(v), r.as_matrix(), rtol=0, atol=1e-15)
    mine = np.array(list(ar.quat_to_rotvec(r.as_quat())))
    theirs = r.as_rotvec()
    if np.linalg.norm(theirs) < math.pi - 1e-9:
        assert np.allclose(mine, theirs, rtol=0, atol=1e-14)
    assert np.allclose(list(ar.matrix_to_rotvec(r.as_matrix())), mine, rtol=0, atol=1e-13) or (
        abs(np.linalg.norm(mine) - math.pi) < 1e-9
    )


@settings(max_examples=200)
@given(quats)
def test_matrix_and_quat(q):
    r = Rotation.from_quat(q)
    assert np.allclose(ar.quat_to_matrix(q), r.as_matrix(), rtol=0, atol=1e-15)
    assert same_rotation(ar.matrix_to_quat(r.as_matrix()), r.as_quat(), 1e-15)
    axis, ang = ar.conversions.quat_to_axis_angle(q, degrees=False)
    assert np.allclose(np.array(list(axis)) * ang, r.as_rotvec(), rtol=0, atol=1e-14) or (
        abs(ang - math.pi) < 1e-9
    )
    assert r.magnitude() == pytest.approx(ang, abs=1e-14)


@settings(max_examples=100)
@given(st.sampled_from(SEQS), angle, angle, angle)
def test_matrix_to_euler(seq, a, b, c):
    m = Rotation.from_euler(seq, [a, b, c], degrees=True).as_matrix()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        want = Rotation.from_matrix(m).as_euler(seq, degrees=True)
    got = ar.conversions.matrix_to_euler(m, seq, degrees=True)
    if scipy_margin_deg(seq, want[1]) > 1e-4:
        assert wrapped_close(got, want, atol=1e-9)
