"""Quaternion interpolation: slerp, nlerp, squad, SquadSpline, unflip, Euler blending."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation, Slerp

from armillary import Quaternion, SquadSpline, Vector3
from armillary.interpolation import (
    euler_interpolation_pitfall,
    lerp_euler,
    nlerp,
    slerp,
    squad,
    squad_control_point,
    unflip,
    unwrap_euler,
)
from conftest import same_rotation, unit_quats

Q = Quaternion
I = Q.identity  # noqa: E741


def ang(a, b) -> float:
    """Rotation angle from a to b in degrees (twice their 4D angle; accurate when small)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    return math.degrees(4 * math.atan2(np.linalg.norm(a - b), np.linalg.norm(a + b)))


# ---------------------------------------------------------------- slerp / nlerp


def test_slerp_known_answers():
    r = Q.euler(0, 90, 0)
    assert slerp(I, r, 0).approx_equal(I, atol=1e-15)
    assert slerp(I, r, 1).approx_equal(r, atol=1e-15)
    assert slerp(I, r, 0.5).approx_equal(Q.euler(0, 45, 0), atol=1e-15)
    assert slerp(I, r, 2).approx_equal(Q.euler(0, 180, 0), atol=1e-15)  # unclamped


@given(unit_quats(), unit_quats(), st.floats(0, 1))
def test_slerp_angle_is_linear_in_t_property(p, q, t):
    if abs(p.dot(q)) > 1 - 1e-12 or abs(p.dot(q)) < 1e-9:
        return  # identical, or 180° apart where "the short way" is either way
    qs = q if p.dot(q) >= 0 else -q
    total = ang(p, qs)
    m = slerp(p, q, t)
    assert ang(p, m) == pytest.approx(t * total, abs=1e-9)
    assert ang(m, qs) == pytest.approx((1 - t) * total, abs=1e-9)
    assert abs(m.norm() - 1) < 1e-14


def test_slerp_long_way():
    p, q = I, -Q.euler(0, 90, 0)  # same rotation as Euler(0,90,0), other hemisphere
    assert same_rotation(slerp(p, q, 0.5), Q.euler(0, 45, 0), atol=1e-15)
    long = slerp(p, q, 0.5, shortest=False)
    assert same_rotation(long, Q.euler(0, -135, 0), atol=1e-15)  # 270° the other way, halfway
    assert ang(p, long) == pytest.approx(135)
    # the lecture's slide formula without the negation is the long way (erratum E13)
    theta = math.acos(np.dot(p, q))
    slide = (
        math.sin(0.5 * theta) * np.asarray(p) + math.sin(0.5 * theta) * np.asarray(q)
    ) / math.sin(theta)
    assert same_rotation(long, slide, atol=1e-12)


def test_slerp_near_parallel_fallback_is_accurate():
    a = Q.angle_axis(30, (1, 2, 3))
    b = Q.angle_axis(30 + 1e-8, (1, 2, 3))
    assert same_rotation(slerp(a, b, 0.25), Q.angle_axis(30 + 0.25e-8, (1, 2, 3)), atol=4e-16)


@given(unit_quats(), unit_quats(), st.floats(0, 1))
def test_slerp_vs_scipy(p, q, t):
    if abs(p.dot(q)) > 1 - 1e-12 or abs(p.dot(q)) < 1e-9:
        return  # identical, or 180° apart where "the short way" is either way
    want = Slerp([0, 1], Rotation.from_quat([list(p), list(q)]))([t]).as_quat()[0]
    assert same_rotation(slerp(p, q, t), want, atol=1e-9)


def test_nlerp_matches_unity_lerp_and_unity_mathematics():
    r = Q.euler(0, 90, 0)
    assert nlerp(I, r, 0.25).approx_equal(Q.lerp(I, r, 0.25), atol=1e-15)
    q0 = Q(0.3270836, 0.8449658, -0.1090279, 0.4088545)
    q1 = Q(-0.05623216, 0.731018, -0.6747859, -0.08434824)
    # Unity.Mathematics nlerp test vectors (docs/unity-semantics.md §6.6), inputs normalised first
    assert nlerp(q0, q1, 0.3).approx_equal((0.2302977, 0.8803911, -0.3026878, 0.2832927), atol=1e-6)
    assert nlerp(q0, q1, 5.1).approx_equal(
        (-0.4054004, 0.06570576, -0.7457358, -0.5246059), atol=1e-6
    )
    with pytest.raises(ValueError, match="passes through zero"):
        nlerp(I, -I, 0.5, shortest=False)


# ---------------------------------------------------------------- squad


KEYS = [
    Q.euler(0, 0, 0),
    Q.euler(20, 80, 10),
    Q.euler(-30, 150, 40),
    Q.euler(10, 220, -20),
    Q.euler(60, 300, 0),
]
TIMES = [0.0, 1.0, 2.5, 3.0, 4.5]


def test_squad_control_point_is_the_lecture_formula():
    prev, q, nxt = KEYS[0], KEYS[1], KEYS[2]
    inv = q.inverse()
    want = q * ((-((inv * nxt).log() + (inv * prev).log())) * 0.25).exp()
    assert squad_control_point(prev, q, nxt).approx_equal(want, atol=1e-14)
    # erratum E15: the slide's placement of the minus sign gives a different point
    slide = q * ((-(inv * prev).log() + (inv * nxt).log()) * 0.25).exp()
    assert not squad_control_point(prev, q, nxt).approx_equal(slide, atol=1e-3)


def test_squad_endpoints():
    a, b = (
        squad_control_point(KEYS[0], KEYS[1], KEYS[2]),
        squad_control_point(KEYS[1], KEYS[2], KEYS[3]),
    )
    assert squad(KEYS[1], KEYS[2], a, b, 0).approx_equal(KEYS[1], atol=1e-14)
    assert squad(KEYS[1], KEYS[2], a, b, 1).approx_equal(KEYS[2], atol=1e-14)


def test_squad_spline_passes_through_every_key():
    s = SquadSpline(TIMES, KEYS)
    for t, k in zip(TIMES, KEYS):
        assert same_rotation(s(t), k, atol=1e-13)
    out = s(np.array(TIMES))
    assert out.shape == (len(TIMES), 4)
    assert same_rotation(out[2], KEYS[2], atol=1e-13)
    assert s(np.zeros((2, 3))).shape == (2, 3, 4)
    assert same_rotation(s(-5.0), KEYS[0]) and same_rotation(s(99.0), KEYS[-1])  # clamped


def test_squad_matches_numpy_quaternion():
    quaternion = pytest.importorskip("quaternion")
    # numpy-quaternion stores (w, x, y, z)
    R = quaternion.as_quat_array([[k.w, k.x, k.y, k.z] for k in KEYS])
    R = quaternion.unflip_rotors(R)
    t_out = np.linspace(0, 4.5, 91)
    want = quaternion.as_float_array(quaternion.squad(R, np.array(TIMES), t_out))[:, [1, 2, 3, 0]]
    got = SquadSpline(TIMES, KEYS)(t_out)
    for g, w in zip(got, want):
        assert same_rotation(g, w, atol=1e-12)


def _fd(s, t, h):
    """One-sided first derivatives of the quaternion curve (unflipped to the curve's sign)."""
    c = s(t)
    left = (c - s(t - h)) / h
    right = (s(t + h) - c) / h
    return left, right


def test_squad_is_c1_at_the_keys_but_not_c2():
    s = SquadSpline(TIMES, KEYS)
    for t in TIMES[1:-1]:
        h = 1e-5
        left, right = _fd(s, t, h)
        assert np.linalg.norm(left - right) < 50 * h  # C¹: jump vanishes with h
        # second derivative: jump stays finite as h shrinks (C¹ only, erratum E14)
        h2 = 1e-3
        d2l = (s(t) - 2 * s(t - h2) + s(t - 2 * h2)) / h2**2
        d2r = (s(t + 2 * h2) - 2 * s(t + h2) + s(t)) / h2**2
        assert np.linalg.norm(d2l - d2r) > 1e-3


def test_squad_bad_input():
    with pytest.raises(ValueError, match="strictly increasing"):
        SquadSpline([0, 2, 1], KEYS[:3])
    with pytest.raises(ValueError, match="strictly increasing"):
        SquadSpline([0, 1, 1], KEYS[:3])
    with pytest.raises(ValueError, match="at least 2 keys"):
        SquadSpline([0], KEYS[:1])
    with pytest.raises(ValueError, match="3 rotations for 2 times"):
        SquadSpline([0, 1], KEYS[:3])
    with pytest.raises(ValueError, match="rotations must be finite"):
        SquadSpline([0, 1], [(0, 0, 0, 1), (math.nan, 0, 0, 1)])
    with pytest.raises(ValueError, match="zero length"):
        SquadSpline([0, 1], [(0, 0, 0, 1), (0, 0, 0, 0)])
    with pytest.raises(ValueError, match="t must be finite"):
        SquadSpline([0, 1], KEYS[:2])(math.nan)
    with pytest.raises(ValueError, match=r"shape \(n, 4\)"):
        SquadSpline([0, 1], [(0, 0, 1), (0, 0, 1)])


def test_unflip():
    qs = np.array([list(KEYS[0]), [-c for c in KEYS[1]], list(KEYS[2])])
    out = unflip(qs)
    assert all(np.dot(out[i], out[i + 1]) >= 0 for i in range(2))
    for a, b in zip(out, qs):
        assert same_rotation(a, b)


# ---------------------------------------------------------------- Euler blending (teaching)


def test_lecture_euler_interpolation_pitfall():
    r = euler_interpolation_pitfall()
    assert r.key_difference == 0  # (0,180,0) and (180,0,180) are the same orientation
    assert r.halfway_a.approx_equal(Q.euler(0, 90, 0), atol=1e-15)
    assert r.halfway_b.approx_equal(Q.euler(90, 0, 90), atol=1e-15)
    assert r.disagreement == pytest.approx(180)
    # slerp's in-between is 90° from both keys: a true halfway orientation
    assert Q.angle(r.slerp, I) == pytest.approx(90) and Q.angle(
        r.slerp, Q.euler(0, 180, 0)
    ) == pytest.approx(90)


def test_lerp_and_unwrap_euler():
    assert lerp_euler((0, 180, 0), (0, 0, 0), 0.5).equals((0, 90, 0))
    a = unwrap_euler([(350, 10, 0), (5, 355, 720), (20, 340, 10)])
    assert a.tolist() == [[350, 10, 0], [365, -5, 0], [380, -20, 10]]
    r = unwrap_euler([[3.0, 0, 0], [-3.0, 0, 0]], degrees=False)  # radians: a 6 rad jump
    assert r[1, 0] == pytest.approx(-3.0 + 2 * math.pi)
    assert isinstance(lerp_euler(Vector3(0, 0, 0), (2, 2, 2), 0.5), Vector3)


# ---------------------------------------------------------------- C² rotation spline


def test_rotation_spline_vs_scipy():
    from scipy.spatial.transform import RotationSpline as ScipySpline

    from armillary import QuatRotationSpline as RotationSpline

    times = [0, 10, 20, 40]
    rot = Rotation.from_euler(
        "XYZ", [[-10, 20, 30], [0, 15, 40], [-30, 45, 30], [20, 45, 90]], True
    )
    ours, theirs = RotationSpline(times, rot), ScipySpline(times, rot)
    t = np.linspace(-5, 45, 301)  # includes extrapolation at both ends, as scipy's PPoly does
    for g, w in zip(ours(t), theirs(t).as_quat()):
        assert same_rotation(g, w, atol=1e-11)
    assert np.allclose(ours(t, 1), theirs(t, 1), rtol=0, atol=1e-11)
    assert np.allclose(ours(t, 2), theirs(t, 2), rtol=0, atol=1e-11)
    assert isinstance(ours(3.0), Q) and isinstance(ours(3.0, 1), Vector3)


@given(st.integers(0, 10_000))
def test_rotation_spline_vs_scipy_random_property(seed):
    from scipy.spatial.transform import RotationSpline as ScipySpline

    from armillary import QuatRotationSpline as RotationSpline

    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 8))
    times = np.cumsum(rng.uniform(0.1, 2.0, n))
    rot = Rotation.random(n, random_state=seed)
    t = np.linspace(times[0], times[-1], 50)
    try:
        ours = RotationSpline(times, rot.as_quat())
    except ValueError as e:
        # keys turning far within short steps: scipy's fixed-point iteration diverges too
        # (it returns a non-converged iterate); we refuse
        assert "did not converge" in str(e)
        return

    class Converged(ScipySpline):  # scipy stops after 10 iterations, converged or not
        MAX_ITER = 100

    theirs = Converged(times, rot)
    for g, w in zip(ours(t), theirs(t).as_quat()):
        assert same_rotation(g, w, atol=1e-8)


def test_rotation_spline_iterates_to_convergence_where_scipy_stops_early():
    from scipy.spatial.transform import RotationSpline as ScipySpline

    from armillary import QuatRotationSpline as RotationSpline

    # 100 random keys about 1 s apart: scipy's 10 iterations stop 1e-5 short of the spline
    k = 100
    times = np.cumsum(np.random.default_rng(0).uniform(0.5, 1.5, k))
    rot = Rotation.random(k, random_state=1)
    t = np.linspace(times[0], times[-1], 2001)

    class Converged(ScipySpline):
        MAX_ITER = 100

    ours = RotationSpline(times, rot)(t)
    converged = Converged(times, rot)(t).as_quat()
    early = ScipySpline(times, rot)(t).as_quat()
    d = lambda a, b: np.minimum(np.abs(a - b).max(1), np.abs(a + b).max(1)).max()  # noqa: E731
    assert d(ours, converged) < 1e-8
    assert d(ours, early) > 1e-7  # scipy's default result is not the converged spline


@pytest.mark.parametrize(
    ("kw", "error", "message"),
    [
        ({"max_iter": -1}, ValueError, "max_iter must be >= 0"),
        ({"tol": float("nan")}, ValueError, "tol must be a positive finite number"),
        ({"tol": 0.0}, ValueError, "tol must be a positive finite number"),
        ({"max_iter": 1.5}, TypeError, "max_iter must be an int, got float"),
        ({"max_iter": True}, TypeError, "max_iter must be an int, got bool"),
        ({"tol": "1e-9"}, TypeError, "tol must be a number, got str"),
        ({"converge": "yes"}, TypeError, "converge must be a bool, got str"),
        ({"max_iter": 0}, ValueError, "did not converge in 0 steps"),
    ],
)
def test_quat_rotation_spline_iteration_keywords_are_checked(kw, error, message):
    from armillary import QuatRotationSpline

    with pytest.raises(error, match=message):
        QuatRotationSpline(TIMES, KEYS, **kw)
    # unconverged accepted when asked: the first guess of the rates, still through the keys
    s = QuatRotationSpline(TIMES, KEYS, max_iter=0, converge=False)
    assert same_rotation(s(TIMES[1]), KEYS[1], atol=1e-12)


def test_rotation_spline_refuses_a_diverging_system():
    from armillary import QuatRotationSpline as RotationSpline

    rng = np.random.default_rng(2520)  # 7 random keys, one step of 0.1 s: scipy diverges
    n = int(rng.integers(2, 8))
    times = np.cumsum(rng.uniform(0.1, 2.0, n))
    with pytest.raises(ValueError, match="did not converge"):
        RotationSpline(times, Rotation.random(n, random_state=2520).as_quat())


def test_rotation_spline_is_c2_and_squad_is_not():
    from armillary import QuatRotationSpline as RotationSpline

    s = RotationSpline(TIMES, KEYS)
    for t, k in zip(TIMES, KEYS):
        assert same_rotation(s(t), k, atol=1e-13)
    for t in TIMES[1:-1]:
        h = 1e-7
        assert np.linalg.norm(np.subtract(s(t + h, 1), s(t - h, 1))) < 1e-5
        assert np.linalg.norm(np.subtract(s(t + h, 2), s(t - h, 2))) < 1e-4
    with pytest.raises(ValueError, match="order must be 0, 1 or 2"):
        s(1.0, 3)
    with pytest.raises(ValueError, match="strictly increasing"):
        RotationSpline([0, 0], KEYS[:2])


def test_squad_stays_continuous_where_numpy_quaternion_jumps():
    """Keys nearly 180° apart: our squad follows the arcs as given and stays continuous;
    numpy-quaternion's takes the short way inside squad and jumps by ~180° mid-segment."""
    quaternion = pytest.importorskip("quaternion")
    times = np.arange(6, dtype=float)
    keys = unflip(Rotation.random(6, random_state=2).as_quat())
    t = np.linspace(0, 5, 100_001)

    def max_step_degrees(x):
        d = np.abs(np.sum(x[1:] * x[:-1], axis=1)).clip(0, 1)
        return float(np.degrees(2 * np.arccos(d)).max())

    ours = SquadSpline(times, keys)(t)
    R = quaternion.as_quat_array(keys[:, [3, 0, 1, 2]])
    theirs = quaternion.as_float_array(quaternion.squad(R, times, t))[:, [1, 2, 3, 0]]
    assert max_step_degrees(ours) < 0.05  # ~0.01° per step of 5e-5
    assert max_step_degrees(theirs) > 90


def _evaluate(obj, x):
    """In another process: the object, unpickled there, at ``x``."""
    out = obj(x)
    return tuple(np.asarray(o) for o in out) if isinstance(out, tuple) else np.asarray(out)


def test_splines_tracks_and_paths_pickle_to_another_process():
    """Everything a dask task graph may carry unpickles in a worker process (another
    interpreter) and gives the same numbers there."""
    import concurrent.futures
    import multiprocessing
    import pickle

    from armillary import interpolation as interp

    t = np.array([0.0, 1.0, 2.5, 4.0])
    r = np.array([[0, 0, 0, 1], [0.5, 0.5, 0.5, 0.5], [0, 0.6, 0, 0.8], [0.6, 0, 0, 0.8]])
    pts = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1], [0, 0, 2]], dtype=float)
    curve = interp.CatmullRom(pts, "centripetal", 0.1)
    objects = [
        (interp.SquadSpline(t, r), 1.7),
        (interp.QuatRotationSpline(t, r, tol=1e-10), 1.7),
        (curve, 1.3),
        (interp.Vec3Track(t, pts[:4], "cubic", "loop"), 5.2),
        (interp.QuatTrack(t, r, "cubic"), 2.2),
        (interp.PathMotion(curve, 2.0, "keys", None, [0.0, 1.0], r[:2], True), 0.4),
        (interp.PathMotion(curve, 2.0, "transport", (0, 0, 1)), 0.4),
    ]
    # the constructor's inputs are copied: a later change to the caller's array is not pickled
    values = pts[:4].copy()
    track = interp.Vec3Track(t, values)
    values[:] = 0.0
    assert np.array_equal(pickle.loads(pickle.dumps(track))(t), pts[:4])
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(1, mp_context=ctx) as pool:
        there = [pool.submit(_evaluate, o, x).result() for o, x in objects]
    for (obj, x), got in zip(objects, there):
        here = _evaluate(obj, x)
        if isinstance(here, tuple):
            assert all(np.array_equal(a, b) for a, b in zip(here, got))
        else:
            assert np.array_equal(here, got)
