"""``armillary.batch``'s functions over sequences and sets of rotations: ``quat_unflip``
(sign continuity), ``gimbal_margin`` (per-row gimbal diagnostics, the scalar
``gimbal_lock``'s numbers) and ``quat_geodesic_mean`` (the Karcher mean): known answers,
properties, agreement with the scalar API and scipy, bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation as SR

import armillary as am
from armillary import batch as B

SEQS = ["xyz", "ZYX", "zxy", "XZX", "yzy", "ZXZ"]


def random_quats(seed: int, n: int) -> np.ndarray:
    return np.random.default_rng(seed).normal(size=(n, 4))


# ------------------------------------------------------------------ quat_unflip


@settings(max_examples=50, deadline=None)
@given(st.integers(0, 10_000), st.integers(1, 40))
def test_unflip_keeps_rotations_and_makes_neighbours_agree_property(seed: int, n: int) -> None:
    q = random_quats(seed, n)
    u = B.quat_unflip(q)
    assert u.shape == q.shape and u.dtype == np.float64
    assert np.all((u == q).all(axis=1) | (u == -q).all(axis=1))  # each row ±itself
    assert np.array_equal(u[0], q[0])
    assert np.all(np.einsum("ij,ij->i", u[1:], u[:-1]) >= 0)
    assert np.array_equal(B.quat_unflip(u), u)  # idempotent


def test_unflip_along_another_axis_and_dtype() -> None:
    q = random_quats(1, 24).reshape(4, 6, 4).astype(np.float32)
    u = B.quat_unflip(q, axis=1)
    assert u.dtype == np.float32 and u.shape == q.shape
    for i in range(4):
        assert np.array_equal(u[i], B.quat_unflip(q[i]))
    assert np.array_equal(B.quat_unflip(q, axis=-1), u)  # the last batch axis
    assert np.array_equal(B.quat_unflip([0, 0, 0, -1]), [0, 0, 0, -1])
    assert B.quat_unflip(np.zeros((0, 4))).shape == (0, 4)


def test_golden_unflip_by_hand() -> None:
    q = [[0, 0, 0, 1], [0, 0, 0.1, -1], [0, 0, -0.2, 1]]
    assert B.quat_unflip(q).tolist() == [[0, 0, 0, 1], [0, 0, -0.1, 1], [0, 0, -0.2, 1]]


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda: B.quat_unflip(np.ones((3, 3))), ValueError, r"q must have shape \(\.\.\., 4\)"),
        (lambda: B.quat_unflip(np.ones((3, 4)), axis=1), ValueError, "axis 1 is out of range"),
        (lambda: B.quat_unflip(np.ones((3, 4)), axis=0.5), TypeError, "axis must be an int"),
        (lambda: B.quat_unflip(["a"] * 4), TypeError, "q must be a numeric"),
    ],
)
def test_unflip_bad_input(call, error: type, message: str) -> None:
    with pytest.raises(error, match=message):
        call()


# ------------------------------------------------------------------ gimbal_margin


@pytest.mark.parametrize("seq", SEQS)
def test_gimbal_margin_equals_the_scalar_diagnostic(seq: str) -> None:
    q = random_quats(2, 50)
    # and some at or near the lock
    mid = 0.0 if seq[0].lower() == seq[2].lower() else math.pi / 2
    near = B.euler_to_quat([[0.3, mid + d, -0.2] for d in (0, 1e-9, 1e-4, -2e-3)], seq)
    q = np.concatenate([q, near])
    g = B.gimbal_margin(q, seq, tol=1e-3)
    assert g.margin.shape == g.locked.shape == (54,) and g.locked.dtype == bool
    for i, qi in enumerate(q):
        s = am.gimbal_lock(qi / np.linalg.norm(qi), seq, tol_degrees=math.degrees(1e-3))
        assert math.isclose(math.degrees(g.margin[i]), s.margin_degrees, abs_tol=1e-9)
        assert g.locked[i] == s.locked
    assert g.locked[-4:].tolist() == [True, True, True, False]
    gd = B.gimbal_margin(q, seq, tol=math.degrees(1e-3), degrees=True)
    assert np.allclose(gd.margin, np.degrees(g.margin), atol=1e-9, rtol=0)
    assert np.array_equal(gd.locked, g.locked)


def test_gimbal_margin_default_tolerance_and_shapes() -> None:
    q = B.euler_to_quat([[0, math.radians(89.95), 0], [0, math.radians(89.8), 0]], "XYZ")
    assert B.gimbal_margin(q, "XYZ").locked.tolist() == [True, False]  # 0.1° by default
    g = B.gimbal_margin(q.reshape(1, 2, 4).astype(np.float32), "XYZ")
    assert g.margin.shape == (1, 2) and g.margin.dtype == np.float32


def test_gimbal_margin_masks_what_scipy_warns_about() -> None:
    """scipy warns once for the array; the margin says which rows (scipy's 1e-7 rad rule)."""
    q = B.euler_to_quat([[0.1, math.pi / 2 - 1e-9, 0.2], [0.1, 0.5, 0.2]], "xyz")
    with pytest.warns(UserWarning, match="Gimbal lock"):
        SR.from_quat(q).as_euler("xyz")
    assert B.gimbal_margin(q, "xyz", tol=1e-7).locked.tolist() == [True, False]


@pytest.mark.parametrize(
    ("kw", "error", "message"),
    [
        ({"q": np.zeros(4), "seq": "xyz"}, ValueError, "q"),
        ({"q": np.eye(4)[3], "seq": "xxy"}, ValueError, "x"),
        ({"q": np.eye(4)[3], "seq": "xyz", "tol": -1}, ValueError, "tol must be"),
        ({"q": np.eye(4)[3], "seq": "xyz", "tol": math.nan}, ValueError, "tol must be"),
        ({"q": np.eye(4)[3], "seq": 3}, TypeError, "seq must be a str"),
    ],
)
def test_gimbal_margin_bad_input(kw: dict, error: type, message: str) -> None:
    with pytest.raises(error, match=message):
        B.gimbal_margin(**kw)


# ------------------------------------------------------------------ quat_geodesic_mean


def test_golden_geodesic_mean_about_one_axis() -> None:
    """About one axis the geodesic mean is the weighted mean of the angles."""
    q = B.rotvec_to_quat([[0, 0, 0.2], [0, 0, 0.6], [0, 0, -0.1]])
    m = B.quat_geodesic_mean(q, [3, 1, 2])
    assert np.allclose(B.quat_to_rotvec(m), [0, 0, (0.6 + 0.6 - 0.2) / 6], atol=1e-15, rtol=0)


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 10_000), st.floats(0.05, 1.2))
def test_geodesic_mean_is_stationary_property(seed: int, spread: float) -> None:
    """The weighted sum of log(m⁻¹ qᵢ) is zero at the mean; signs of the qᵢ do not matter."""
    g = np.random.default_rng(seed)
    centre = SR.random(rng=g)
    rv = g.normal(size=(12, 3)) * spread / 2
    q = (centre * SR.from_rotvec(rv)).as_quat() * g.choice([-1, 1], size=(12, 1))
    w = g.uniform(0.1, 2, 12)
    m = B.quat_geodesic_mean(q, w)
    assert m[3] >= 0
    logs = (SR.from_quat(m).inv() * SR.from_quat(q)).as_rotvec()
    assert np.allclose(np.sum(w[:, None] * logs, axis=0), 0, atol=1e-12)
    # the chordal mean is near (they differ by a term of the order of spread²)
    chordal = SR.from_quat(q).mean(weights=w)
    assert (chordal.inv() * SR.from_quat(m)).magnitude() < 0.5 * spread**2


def test_geodesic_mean_axis_and_f32() -> None:
    q = random_quats(3, 12).reshape(3, 4, 4)
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    m = B.quat_geodesic_mean(q, axis=1)
    assert m.shape == (3, 4)
    for i in range(3):
        assert np.allclose(m[i], B.quat_geodesic_mean(q[i]), atol=1e-15)
    m32 = B.quat_geodesic_mean(q.astype(np.float32), axis=1)
    assert m32.dtype == np.float32
    assert np.allclose(m32, m, atol=1e-5)
    assert B.quat_geodesic_mean(q).shape == (4,)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: B.quat_geodesic_mean(np.zeros((2, 4))), "q"),
        (lambda: B.quat_geodesic_mean(np.eye(4), [1, -1, 1, 1]), "non-negative"),
        (lambda: B.quat_geodesic_mean(np.eye(4), np.zeros(4)), "must not all be zero"),
        (lambda: B.quat_geodesic_mean(np.eye(4), [1, 2]), "weights must broadcast"),
        (lambda: B.quat_geodesic_mean(np.zeros((0, 4))), "no rotations"),
    ],
)
def test_geodesic_mean_bad_input(call, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        call()
