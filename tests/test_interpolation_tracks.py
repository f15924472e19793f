"""Keyframe tracks: step, linear and cubic interpolation with clamp, loop and ping-pong."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from armillary import Quaternion, QuatTrack, SquadSpline, Vec3Track
from conftest import same_rotation

T = [0.0, 1.0, 3.0, 4.0]
V = np.array([[0, 0, 0], [1, 2, 3], [-1, 0, 5], [2, 2, 2]], float)


@pytest.mark.parametrize("interp", ["step", "linear", "cubic"])
def test_tracks_hit_their_keys(interp):
    tr = Vec3Track(T, V, interpolation=interp)
    for t, v in zip(T, V):
        assert tr(t).approx_equal(v, atol=1e-14)


def test_linear_and_step_values():
    assert Vec3Track(T, V)(2.0).approx_equal((0, 1, 4), atol=1e-15)
    assert Vec3Track(T, V, "step")(2.9).equals(V[1])
    assert Vec3Track(T, V)(np.array([[0.5, 3.5]])).shape == (1, 2, 3)


def test_cubic_with_explicit_tangents_is_hermite():
    a = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)  # in-tangents
    b = np.array([[1, 1, 0], [0, 0, 2], [1, 0, 0], [0, 0, 0]], float)  # out-tangents
    tr = Vec3Track(T, V, "cubic", in_tangents=a, out_tangents=b)
    t0, t1, u = 1.0, 3.0, 0.3
    dt = t1 - t0
    h = (2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2, u**3 - u**2)
    want = h[0] * V[1] + h[1] * dt * b[1] + h[2] * V[2] + h[3] * dt * a[2]
    assert tr(t0 + u * dt).approx_equal(want, atol=1e-14)


def test_cubic_default_tangents_are_catmull_rom_in_time():
    tr = Vec3Track(T, V, "cubic")
    h = 1e-6
    d = (np.asarray(tr(1.0 + h)) - np.asarray(tr(1.0 - h))) / (2 * h)
    assert np.allclose(d, (V[2] - V[0]) / (T[2] - T[0]), atol=1e-5)


def test_wrap_modes():
    lin = Vec3Track(T, V, wrap="loop")
    assert lin(5.0).approx_equal(Vec3Track(T, V)(1.0), atol=1e-14)
    assert lin(-1.0).approx_equal(Vec3Track(T, V)(3.0), atol=1e-14)
    pp = Vec3Track(T, V, wrap="ping_pong")
    assert pp(5.0).approx_equal(Vec3Track(T, V)(3.0), atol=1e-14)  # 4 → back to 3
    assert Vec3Track(T, V)(99.0).equals(V[-1]) and Vec3Track(T, V)(-9.0).equals(V[0])


def test_quat_track_linear_is_slerp_and_matches_scipy():
    rng = np.random.default_rng(7)
    q = Rotation.random(6, random_state=3).as_quat()
    times = np.cumsum(rng.uniform(0.2, 1.0, 6))
    tr = QuatTrack(times, q)
    ts = np.linspace(times[0], times[-1], 57)
    want = Slerp(times, Rotation.from_quat(q))(ts).as_quat()
    got = tr(ts)
    for g, w in zip(got, want):
        assert same_rotation(g, w, atol=1e-9)
    assert same_rotation(QuatTrack(times, q, "step")(times[1] + 1e-9), q[1], atol=1e-15)


def test_quat_track_cubic_is_squad_through_keys():
    keys = [Quaternion.euler(0, 0, 0), Quaternion.euler(0, 90, 0), Quaternion.euler(90, 90, 0)]
    for t, k in zip([0, 1, 2], keys):
        assert same_rotation(QuatTrack([0, 1, 2], keys, "cubic")(t), k, atol=1e-13)
    looped = QuatTrack([0, 1, 2], keys, "cubic", wrap="loop")
    assert same_rotation(looped(2.5), looped(0.5), atol=1e-13)
    # looping maps the end time onto the start (Mathf.Repeat(2, 2) = 0)
    assert same_rotation(looped(2.0), keys[0], atol=1e-13)


def test_bad_input():
    with pytest.raises(ValueError, match="interpolation must be"):
        Vec3Track(T, V, "bezier")
    with pytest.raises(ValueError, match="wrap must be"):
        Vec3Track(T, V, wrap="mirror")
    with pytest.raises(ValueError, match="strictly increasing"):
        Vec3Track([0, 1, 1, 2], V)
    with pytest.raises(ValueError, match="3 values for 4 times"):
        Vec3Track(T, V[:3])
    with pytest.raises(ValueError, match="values must be finite"):
        Vec3Track(T, np.where(V == 5, math.nan, V))
    with pytest.raises(TypeError, match="both in_tangents and out_tangents"):
        Vec3Track(T, V, "cubic", in_tangents=V)
    with pytest.raises(ValueError, match="times must be 1-dimensional"):
        Vec3Track([[0, 1]], V[:2])
    with pytest.raises(ValueError, match="zero length"):
        QuatTrack([0, 1], [(0, 0, 0, 1), (0, 0, 0, 0)])
    # times to sample: ragged or non-numeric, a TypeError naming t and saying why
    track = QuatTrack([0, 1], [(0, 0, 0, 1), (0, 0, 1, 0)])
    with pytest.raises(TypeError, match=r"t must be a numeric array, not list \(.*inhomogeneous"):
        track([[0.1], [0.2, 0.3]])
    with pytest.raises(TypeError, match=r"t must be a numeric array, not list \(.*convert"):
        Vec3Track(T, V)(["a", "b"])


@pytest.mark.parametrize("mode", ["linear", "step", "cubic"])
@pytest.mark.parametrize("wrap", ["clamp", "loop", "ping_pong"])
def test_arrays_of_times_equal_single_times_bit_for_bit(mode, wrap):
    # Arrays of times take the two-pass sampler (gather keys, then one vectorised slerp or
    # squad pass, in chunks of 4096, in parallel); one time takes QuatTrack.sample.
    rng = np.random.default_rng(7)
    keys = rng.normal(size=(12, 4)) * rng.uniform(0.5, 2.0, (12, 1))  # not unit: kept as given
    times = np.cumsum(rng.uniform(0.1, 1.0, 12))
    tr = QuatTrack(times, keys, mode, wrap=wrap)
    ts = np.concatenate(
        [
            rng.uniform(times[0] - 3, times[-1] + 3, 9000),  # several chunks, both ends
            times,  # exactly at keys
            [times[0], times[-1], times[-1] + 1e-12, times[0] - 1e-12],
        ]
    )
    got = tr(ts)
    one = np.array([np.asarray(tr(float(t))) for t in ts])
    assert np.array_equal(got, one)


def test_squad_spline_arrays_of_times_equal_single_times_bit_for_bit():
    rng = np.random.default_rng(8)
    keys = rng.normal(size=(30, 4))
    times = np.cumsum(rng.uniform(0.05, 1.0, 30))
    s = SquadSpline(times, keys)
    ts = np.concatenate([rng.uniform(times[0] - 1, times[-1] + 1, 10_000), times])
    got = s(ts)
    assert np.array_equal(got, np.array([np.asarray(s(float(t))) for t in ts]))
