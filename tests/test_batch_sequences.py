"""``armillary.batch``'s functions over sequences and sets of rotations: ``quat_unflip``
(sign continuity), ``angular_velocity``, ``gimbal_margin`` (per-row gimbal diagnostics, the scalar
``gimbal_lock``'s numbers) and ``quat_geodesic_mean`` (the Karcher mean): known answers,
properties, agreement with the scalar API and scipy, bad input."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import RotationSpline as SSpline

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


# ------------------------------------------------------------------ angular_velocity


def fixed_axis_motion(times: np.ndarray, w0: float, acc: float) -> tuple[np.ndarray, np.ndarray]:
    axis = np.array([0.48, 0.6, 0.64])
    r0 = SR.from_rotvec([0.3, -1.0, 0.2])
    theta = w0 * times + 0.5 * acc * times**2
    return (SR.from_rotvec(np.outer(theta, axis)) * r0).as_quat(), axis


@pytest.mark.parametrize("frame", ["world", "body"])
def test_golden_constant_acceleration_about_a_fixed_axis_is_exact(frame: str) -> None:
    """θ = ω₀ t + ½ α t² about a fixed world axis, uneven times: the central differences are
    exact (the axis in the body frame is R₀ᵀ a, also fixed)."""
    t = np.array([0.0, 0.05, 0.3, 0.32, 0.7, 1.0, 1.5])
    q, axis = fixed_axis_motion(t, 0.3, 0.8)
    m = B.angular_velocity(t, q, frame=frame)
    ax = axis if frame == "world" else SR.from_rotvec([0.3, -1.0, 0.2]).inv().apply(axis)
    interior = slice(1, -1)
    assert np.allclose(m.velocity[interior], np.outer(0.3 + 0.8 * t, ax)[interior], atol=1e-12)
    assert np.allclose(m.acceleration, 0.8 * ax, atol=1e-10)
    # the ends are one-sided (first order): the first and last steps' mean rates
    assert np.allclose(m.velocity[0], (0.3 + 0.8 * 0.025) * ax, atol=1e-12)


def test_central_differences_are_second_order_on_uneven_grids() -> None:
    """A general motion R(t) = exp(t a) exp(t² b) on a smoothly uneven grid: halving the
    steps quarters the error at the interior samples (against the exact world rate)."""
    a, b = np.array([0.4, -0.2, 0.9]), np.array([-0.3, 0.5, 0.1])

    def rot(t: np.ndarray) -> Any:
        return SR.from_rotvec(np.outer(t, a)) * SR.from_rotvec(np.outer(t * t, b))

    def exact_world(t: np.ndarray) -> np.ndarray:
        # ω_world = a + exp(t a) (2 t b)
        return a + SR.from_rotvec(np.outer(t, a)).apply(2 * t[:, None] * b)

    errors = []
    for k in (40, 80, 160):
        u = np.linspace(0, 1, k + 1)
        t = u + 0.1 * np.sin(2 * np.pi * u)  # smoothly uneven steps (ratio up to 1.9)
        m = B.angular_velocity(t, rot(t).as_quat())
        inner = (t > 0.2) & (t < 0.8)
        errors.append(np.abs(m.velocity[inner] - exact_world(t)[inner]).max())
    assert errors[2] < errors[0] / 12, errors  # 16 for exactly second order


def test_spline_method_equals_rotation_splines_derivatives() -> None:
    g = np.random.default_rng(3)
    t = np.cumsum(g.uniform(0.1, 0.5, 12))
    q = SR.random(12, rng=g).as_quat()
    ref = SSpline(t, SR.from_quat(q))
    body = B.angular_velocity(t, q, frame="body", method="spline")
    assert np.allclose(body.velocity, ref(t, 1), atol=1e-9)
    assert np.allclose(body.acceleration, ref(t, 2), atol=1e-8)
    world = B.angular_velocity(t, q, method="spline")
    assert np.allclose(world.velocity, SR.from_quat(q).apply(ref(t, 1)), atol=1e-9)


def test_angular_velocity_shapes_signs_and_dtype() -> None:
    t = np.linspace(0, 1, 5)
    q = np.stack([fixed_axis_motion(t, 1.0, 0.0)[0], fixed_axis_motion(t, 2.0, 0.5)[0]], axis=1)
    m = B.angular_velocity(t, q)
    assert m.velocity.shape == m.acceleration.shape == (5, 2, 3)
    flipped = q * np.array([1, -1, 1, -1, 1])[:, None, None]
    assert np.allclose(B.angular_velocity(t, flipped).velocity, m.velocity, atol=1e-14)
    assert np.allclose(B.angular_velocity(t, q[:, 1]).velocity, m.velocity[:, 1])
    m32 = B.angular_velocity(t.astype(np.float32), q.astype(np.float32))
    assert m32.velocity.dtype == np.float32
    assert np.allclose(m32.velocity, m.velocity, atol=1e-4)


def test_angular_velocity_nan_propagates_and_a_zero_quaternion_is_named() -> None:
    t = np.linspace(0, 1, 6)
    q = np.stack([fixed_axis_motion(t, 1.0, 0.3)[0], fixed_axis_motion(t, 2.0, 0.5)[0]], axis=1)
    bad = q.copy()
    bad[2, 1, 0] = np.nan
    m = B.angular_velocity(t, bad)
    ref = B.angular_velocity(t, q)
    assert np.isnan(m.velocity[1:4, 1]).all() and np.isfinite(m.velocity[[0, 4, 5], 1]).all()
    assert np.isnan(m.acceleration[0, 1]).all()  # the end takes sample 1's acceleration
    assert np.array_equal(m.velocity[:, 0], ref.velocity[:, 0])  # the other sequence
    zero = q.copy()
    zero[3, 1] = 0
    with pytest.raises(ValueError, match=r"zero length.*flat index 7"):
        B.angular_velocity(t, zero)
    # samples that do not move: zero rates, also across many threads' worth of rows
    still = np.tile(q[:1], (40_000, 1, 1))
    s = B.angular_velocity(np.arange(40_000.0), still, frame="body")
    assert not s.velocity.any() and not s.acceleration.any()


def test_angular_velocity_of_many_sequences_equals_each_alone() -> None:
    """Above the batch threshold the samples are split over threads: every sequence's
    rows are those of the sequence on its own, bit for bit."""
    g = np.random.default_rng(5)
    n, m = 20_000, 3
    t = np.cumsum(g.uniform(0.5, 1.5, n))
    q = B.rotvec_to_quat(np.cumsum(g.normal(scale=0.01, size=(n, m, 3)), axis=0))
    for frame in ("world", "body"):
        all_ = B.angular_velocity(t, q, frame=frame)
        for j in range(m):
            one = B.angular_velocity(t, np.ascontiguousarray(q[:, j]), frame=frame)
            assert np.array_equal(all_.velocity[:, j], one.velocity)
            assert np.array_equal(all_.acceleration[:, j], one.acceleration)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: B.angular_velocity([0, 0], np.eye(4)[[3, 3]]), "strictly increasing"),
        (lambda: B.angular_velocity([0, np.nan], np.eye(4)[[3, 3]]), "times must be finite"),
        (lambda: B.angular_velocity([0], np.eye(4)[[3]]), "at least two"),
        (lambda: B.angular_velocity([0, 1, 2], np.eye(4)[[3, 3]]), "N = len"),
        (lambda: B.angular_velocity([0, 1], np.zeros((2, 4))), "q"),
        (lambda: B.angular_velocity([0, 1], np.eye(4)[[3, 3]], frame="x"), "frame must be"),
        (lambda: B.angular_velocity([0, 1], np.eye(4)[[3, 3]], method="x"), "method must be"),
    ],
)
def test_angular_velocity_bad_input(call, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        call()
