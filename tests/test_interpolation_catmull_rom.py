"""Catmull-Rom curves, arc length, transport frames and path-controlled motion."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from armillary import CatmullRom, PathMotion, Quaternion, Vector3
from conftest import same_rotation

PTS = np.array([[0, 0, 0], [1, 2, 0], [3, 2.5, 1], [4, 0, 2], [6, 1, 0], [7, 3, -1]], float)


def polyline_length(c: CatmullRom, n: int = 200_001) -> float:
    """A dense reference for the arc length: the length of a fine polyline."""
    p = c(np.linspace(0, c.segments, n))
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())


@pytest.mark.parametrize("param", ["uniform", "centripetal", "chordal", 0.3])
@pytest.mark.parametrize("closed", [False, True])
def test_passes_through_every_point(param, closed):
    c = CatmullRom(PTS, parameterization=param, closed=closed)
    assert c.segments == (len(PTS) if closed else len(PTS) - 1)
    for i in range(len(PTS)):
        if i <= c.segments:
            assert c(float(i)).approx_equal(PTS[i % len(PTS)], atol=1e-13)
    if closed:
        assert c(float(c.segments)).approx_equal(PTS[0], atol=1e-13)


def test_lecture_tangent_property_uniform():
    # lecture: "The tangent vector at a point P is parallel to the line joining P's two
    # surrounding points" — exactly (P_{i+1} − P_{i−1}) / 2 for the uniform curve
    c = CatmullRom(PTS)
    for i in range(1, len(PTS) - 1):
        assert c.derivative(float(i)).approx_equal((PTS[i + 1] - PTS[i - 1]) / 2, atol=1e-13)


def test_lecture_four_point_segment_matches_the_matrix_form():
    # p(u) = ½ [2P1 + (−P0+P2)u + (2P0−5P1+4P2−P3)u² + (−P0+3P1−3P2+P3)u³]
    p0, p1, p2, p3 = PTS[:4]
    c = CatmullRom(PTS)
    for u in np.linspace(0, 1, 11):
        want = 0.5 * (
            2 * p1
            + (-p0 + p2) * u
            + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u**2
            + (-p0 + 3 * p1 - 3 * p2 + p3) * u**3
        )
        assert c(1 + u).approx_equal(want, atol=1e-13)


@pytest.mark.parametrize("param", ["uniform", "centripetal", "chordal"])
def test_arc_length_against_dense_integral(param):
    c = CatmullRom(PTS, parameterization=param)
    assert c.length == pytest.approx(polyline_length(c), rel=1e-8)
    assert c.distance_at(c.segments) == pytest.approx(c.length, rel=1e-14)
    assert c.distance_at(0) == 0


@given(st.floats(0, 1))
def test_param_at_distance_inverts_distance_at_property(f):
    c = CatmullRom(PTS, parameterization="centripetal")
    d = f * c.length
    s = c.param_at_distance(d)
    assert c.distance_at(s) == pytest.approx(d, abs=1e-9)
    assert c.point_at_distance(d).approx_equal(c(s), atol=0)


def test_constant_speed_follower():
    c = CatmullRom(PTS, parameterization="centripetal")
    speed = 1.7
    m = PathMotion(c, speed)
    t = np.linspace(0, c.length / speed, 2001)
    pos, rot = m(t)
    steps = np.linalg.norm(np.diff(pos, axis=0), axis=1)
    want = speed * (t[1] - t[0])
    # chords are a hair shorter than arcs on curved parts; 1e-4 relative is what we promise
    assert np.max(np.abs(steps - want)) / want < 1e-4
    assert pos.shape == (2001, 3) and rot.shape == (2001, 4)
    # stops at the end unless looped
    assert m(1e6)[0].approx_equal(PTS[-1], atol=1e-12)
    looped = PathMotion(c, speed, looped=True)
    assert looped(c.length / speed * 1.25)[0].approx_equal(m(c.length / speed * 0.25)[0], atol=1e-9)


def test_tension_and_closed_curve_continuity():
    flat = CatmullRom(PTS, tension=1.0)
    assert flat.derivative(2.0).approx_equal((0, 0, 0), atol=1e-15)
    c = CatmullRom(PTS, closed=True)
    assert c.derivative(0.0).approx_equal(c.derivative(float(c.segments)), atol=1e-12)


def test_centripetal_avoids_the_uniform_cusp():
    # a sharp configuration where the uniform curve overshoots into a loop
    pts = [(0, 0, 0), (1, 0, 0), (1.05, 0.05, 0), (0, 1, 0)]
    u = CatmullRom(pts, "uniform")
    cp = CatmullRom(pts, "centripetal")
    s = np.linspace(1, 2, 401)
    speed_u = np.linalg.norm(u.derivative(s), axis=1)
    speed_c = np.linalg.norm(cp.derivative(s), axis=1)
    # centripetal keeps moving; uniform comes close to stopping (cusp-like) on this segment
    assert speed_c.min() > 3 * speed_u.min()


def test_transport_frames_do_not_flip():
    # a helix-like path that passes through "straight up": look_rotation(tangent, up) would flip
    t = np.linspace(0, 4 * math.pi, 40)
    pts = np.stack([np.cos(t), t * 0.8, np.sin(t)], axis=1)
    c = CatmullRom(pts, "centripetal")
    s = np.linspace(0, c.segments, 2000)
    frames = c.transport_frames(s)
    tang = c.derivative(s)
    tang /= np.linalg.norm(tang, axis=1)[:, None]
    for q, tv in zip(frames[::50], tang[::50]):
        assert (Quaternion(*q) * Vector3.forward).approx_equal(tv, atol=1e-9)
    ups = np.array([list(Quaternion(*q) * Vector3.up) for q in frames])
    # rotation-minimising: neighbouring up vectors turn by no more than the tangents do
    dup = np.arccos(np.clip(np.sum(ups[1:] * ups[:-1], axis=1), -1, 1))
    dtan = np.arccos(np.clip(np.sum(tang[1:] * tang[:-1], axis=1), -1, 1))
    assert np.all(dup <= dtan + 1e-9)


def test_path_orientation_modes():
    c = CatmullRom(PTS, "centripetal")
    m = PathMotion(c, 2.0, orientation="tangent")
    p, q = m(1.0)
    s = c.param_at_distance(2.0)
    d = c.derivative(s)
    assert (q * Vector3.forward).approx_equal(d.normalized, atol=1e-12)
    assert same_rotation(q, Quaternion.look_rotation(d), atol=1e-12)
    tr = PathMotion(c, 2.0, orientation="transport")
    assert (tr(1.0)[1] * Vector3.forward).approx_equal(d.normalized, atol=1e-9)
    keys = [Quaternion.euler(0, 0, 0), Quaternion.euler(0, 90, 30), Quaternion.euler(45, 180, 0)]
    dist = [0.0, c.length / 2, c.length]
    k = PathMotion(c, 2.0, orientation="keys", key_distances=dist, key_rotations=keys)
    for di, ki in zip(dist, keys):
        assert same_rotation(k(di / 2.0)[1], ki, atol=1e-12)


def test_bad_input():
    with pytest.raises(ValueError, match="at least 2 points"):
        CatmullRom([(0, 0, 0)])
    with pytest.raises(ValueError, match="closed Catmull-Rom curve needs at least 3"):
        CatmullRom([(0, 0, 0), (1, 0, 0)], closed=True)
    with pytest.raises(ValueError, match=r"points\[1\] and points\[2\] are equal"):
        CatmullRom([(0, 0, 0), (1, 0, 0), (1, 0, 0), (2, 0, 0)])
    with pytest.raises(ValueError, match="points must be finite"):
        CatmullRom([(0, 0, 0), (math.nan, 0, 0)])
    with pytest.raises(ValueError, match="parameterization must be"):
        CatmullRom(PTS, "foo")
    with pytest.raises(ValueError, match="alpha: must be in"):
        CatmullRom(PTS, 2.0)
    with pytest.raises(ValueError, match="tension: must be in"):
        CatmullRom(PTS, tension=-1)
    with pytest.raises(ValueError, match=r"shape \(n, 3\)"):
        CatmullRom([(0, 0), (1, 1)])
    with pytest.raises(ValueError, match="speed: must be positive"):
        PathMotion(CatmullRom(PTS), 0.0)
    with pytest.raises(ValueError, match="orientation must be"):
        PathMotion(CatmullRom(PTS), 1.0, orientation="sideways")
    with pytest.raises(TypeError, match="needs key_distances and key_rotations"):
        PathMotion(CatmullRom(PTS), 1.0, orientation="keys")
    with pytest.raises(ValueError, match="params: must be non-decreasing"):
        CatmullRom(PTS).transport_frames([1.0, 0.5])
    with pytest.raises(ValueError, match="s must be finite"):
        CatmullRom(PTS)(math.inf)
