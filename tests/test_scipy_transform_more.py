"""armillary.scipy_transform as a scipy drop-in, part 2: RotationSpline, Davenport angles, reduce,
create_group, mean(axis=), __setitem__, the gimbal-lock warning, and the Rust kernels behind
from_mrp/as_mrp, magnitude, canonical, mean and align_vectors (``*_vs_scipy``: the same
calls on both classes, the same results to rounding and the same exception types)."""

from __future__ import annotations

import warnings
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import RotationSpline as SSpline

import armillary
from armillary import batch as B
from armillary.scipy_transform import Rotation as AR
from armillary.scipy_transform import RotationSpline as ASpline

QUATS = np.random.default_rng(5).normal(size=(24, 4))


def close(a: Any, s: Any, atol: float = 1e-12) -> None:
    a, s = np.asarray(a), np.asarray(s)
    assert a.shape == s.shape, (a.shape, s.shape)
    assert np.allclose(a, s, atol=atol, rtol=0), np.abs(a - s).max()


def same_rot(a: Any, s: Any, atol: float = 1e-12) -> None:
    close(a.as_quat(canonical=True), s.as_quat(canonical=True), atol)


def raises_same(call: Callable[[Any], Any], *classes: Any) -> None:
    with pytest.raises(Exception) as ea:
        call(classes[0])
    with pytest.raises(Exception) as es:
        call(classes[1])
    # (messages are not compared: scipy's own differ between its two backends)
    assert ea.type is es.type, (ea.value, es.value)


# ------------------------------------------------------------------ RotationSpline


def test_rotation_spline_vs_scipy() -> None:
    times = np.array([0.0, 1.0, 2.5, 4.0, 5.0])
    keys = QUATS[:5]
    a, s = ASpline(times, AR.from_quat(keys)), SSpline(times, SR.from_quat(keys))
    t = np.linspace(-0.5, 5.5, 41)  # extrapolates, as scipy
    ra, rs = a(t), s(t)
    assert isinstance(ra, AR) and ra.shape == rs.shape
    close(ra.as_quat(), rs.as_quat(), 1e-11)
    for order in (1, 2):
        close(a(t, order), s(t, order), 1e-9)
        close(a(2.2, order), s(2.2, order), 1e-9)
    assert a(2.2).single and not a([2.2]).single
    close(a(2.2).as_quat(), s(2.2).as_quat(), 1e-11)
    close(a.times, s.times, 0)
    # the top-level class is the scipy one; the core's, over quaternions, has its own name
    assert armillary.RotationSpline is ASpline
    assert isinstance(
        armillary.QuatRotationSpline(times, keys / np.linalg.norm(keys, axis=1)[:, None])(2.2),
        armillary.Quaternion,
    )


def test_rotation_spline_interpolator_is_scipys_ppoly() -> None:
    times = np.array([0.0, 1.0, 2.5, 4.0, 5.0])
    keys = QUATS[:5]
    spline = ASpline(times, AR.from_quat(keys))
    a = spline.interpolator
    s = SSpline(times, SR.from_quat(keys)).interpolator
    assert type(a) is type(s)
    assert spline.interpolator is a  # an attribute, as scipy's: built once
    close(a.x, s.x, 0)
    close(a.c, s.c, 1e-10)
    t = np.linspace(-0.5, 5.5, 25)
    close(a(t), s(t), 1e-10)
    close(a(t, 1), s(t, 1), 1e-9)


def test_rotation_spline_stops_where_scipy_stops() -> None:
    """100 random keys about 1 s apart: scipy's 10 iterations stop about 1e-5 short of the
    converged spline. The drop-in stops there too (MAX_ITER, TOL as scipy's, also when a
    subclass changes them); the core's QuatRotationSpline converges."""
    k = 100
    times = np.cumsum(np.random.default_rng(0).uniform(0.5, 1.5, k))
    q = SR.random(k, rng=1).as_quat()
    t = np.linspace(times[0], times[-1], 2001)
    assert ASpline.MAX_ITER == SSpline.MAX_ITER == 10 and ASpline.TOL == SSpline.TOL
    early = SSpline(times, SR.from_quat(q))(t).as_quat()
    got = ASpline(times, AR.from_quat(q))(t).as_quat()
    d = lambda a, b: np.minimum(np.abs(a - b).max(1), np.abs(a + b).max(1)).max()  # noqa: E731
    assert d(got, early) < 1e-11
    for order in (1, 2):
        close(
            ASpline(times, AR.from_quat(q))(t, order),
            SSpline(times, SR.from_quat(q))(t, order),
            1e-8,
        )

    class SLong(SSpline):
        MAX_ITER = 100

    class ALong(ASpline):
        MAX_ITER = 100

    converged = SLong(times, SR.from_quat(q))(t).as_quat()
    assert d(ALong(times, AR.from_quat(q))(t).as_quat(), converged) < 1e-11
    assert d(armillary.QuatRotationSpline(times, q)(t), converged) < 1e-8
    assert d(converged, early) > 1e-7  # the case does tell the two apart


@pytest.mark.parametrize(
    "call",
    [
        lambda S, R: S([0, 1], R.identity()),
        lambda S, R: S([0, 1, 2], R.identity(2)),
        lambda S, R: S([0, 1], R.identity(1)),
        lambda S, R: S([0, 0], R.identity(2)),
        lambda S, R: S([[0, 1]], R.identity(2)),
        lambda S, R: S([0, 1], R.identity(shape=(2, 2))),
        lambda S, R: S([0, 1], R.identity(2))(0.5, order=3),
        lambda S, R: S([0, 1], R.identity(2))([[0.5]]),
    ],
)
def test_rotation_spline_errors_vs_scipy(call: Callable[[Any, Any], Any]) -> None:
    with pytest.raises(Exception) as ea:
        call(ASpline, AR)
    with pytest.raises(Exception) as es:
        call(SSpline, SR)
    assert ea.type is es.type
    assert str(ea.value) == str(es.value)


# ------------------------------------------------------------------ Davenport

AXES = [
    np.eye(3),
    np.array([[0.0, 0, 1], [1, 0, 0], [0, 0, 1]]),
    np.array([[2.0, 0, 0], [0, 1, 0], [1, 0, 1]]),  # non-unit, non-Euler third axis
    np.array([[1.0, 1, 0], [-1, 1, 0], [1, 1, 0.5]]),
]


@pytest.mark.parametrize("order", ["e", "extrinsic", "i", "intrinsic"])
@pytest.mark.parametrize("k", range(len(AXES)))
def test_davenport_round_trip_vs_scipy(order: str, k: int) -> None:
    ax = AXES[k]
    ang = np.random.default_rng(k).uniform(-1.2, 1.2, (30, 3))
    ra, rs = AR.from_davenport(ax, order, ang), SR.from_davenport(ax, order, ang)
    close(ra.as_quat(), rs.as_quat(), 1e-14)
    r = SR.from_quat(QUATS)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sa = r.as_davenport(ax, order)
    aa = AR.from_quat(QUATS).as_davenport(ax, order)
    close(aa, sa, 1e-12)
    close(AR.from_quat(QUATS[0]).as_davenport(ax, order, degrees=True), np.rad2deg(sa[0]), 1e-10)


def test_davenport_shapes_degrees_and_lock_vs_scipy() -> None:
    ez, ex = [0, 0, 1.0], [1.0, 0, 0]
    for R in (AR, SR):
        assert R.from_davenport(ez, "e", 0.3).single
        assert R.from_davenport([ez, ex], "i", [[10, 20], [30, 40]], degrees=True).shape == (2,)
    close(
        AR.from_davenport([ez, ex], "i", [[10, 20], [30, 40]], degrees=True).as_quat(),
        SR.from_davenport([ez, ex], "i", [[10, 20], [30, 40]], degrees=True).as_quat(),
        1e-14,
    )
    locked = [0.3, 0.0, 0.2]  # middle angle 0: proper-Euler-like lock for z-x-z
    ax = [ez, ex, ez]
    with pytest.warns(UserWarning) as ws:
        s = SR.from_davenport(ax, "e", locked).as_davenport(ax, "e")
    with pytest.warns(UserWarning) as wa:
        a = AR.from_davenport(ax, "e", locked).as_davenport(ax, "e")
    assert str(wa[0].message) == str(ws[0].message)
    close(a, s, 1e-12)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        AR.from_davenport(ax, "e", locked).as_davenport(ax, "e", suppress_warnings=True)


@pytest.mark.parametrize(
    "call",
    [
        lambda R: R.from_davenport(np.eye(3), "x", [1, 2, 3.0]),
        lambda R: R.from_davenport(np.eye(3)[:, :2], "e", [1, 2.0]),
        lambda R: R.from_davenport([[1, 0, 0], [1, 1, 0], [0, 0, 1.0]], "e", [1, 2, 3.0]),
        lambda R: R.from_davenport(np.eye(3), "e", [1, 2.0]),
        lambda R: R.from_davenport(np.ones((4, 3)), "e", [1, 2, 3, 4.0]),
        lambda R: R.identity().as_davenport(np.eye(3), "q"),
        lambda R: R.identity().as_davenport(np.eye(3)[:2], "e"),
        lambda R: R.identity().as_davenport([[1, 0, 0], [1, 1, 0], [0, 0, 1.0]], "e"),
    ],
)
def test_davenport_errors_vs_scipy(call: Callable[[Any], Any]) -> None:
    raises_same(call, AR, SR)


# ------------------------------------------------------------------ groups and reduce


@pytest.mark.parametrize("group", ["I", "O", "T", "C1", "C4", "D1", "D3", "D6"])
@pytest.mark.parametrize("axis", ["Z", "x"])
def test_create_group_vs_scipy(group: str, axis: str) -> None:
    a, s = AR.create_group(group, axis), SR.create_group(group, axis)
    close(a.as_quat(), s.as_quat(), 1e-15)
    close(a[len(a) - 1].as_quat(), s[len(s) - 1].as_quat(), 1e-15)
    close(a[1:4].as_quat(), s[1:4].as_quat(), 1e-15)


@pytest.mark.parametrize(
    "call",
    [
        lambda R: R.create_group(3),
        lambda R: R.create_group("C3", "w"),
        lambda R: R.create_group("Q"),
        lambda R: R.create_group("C0"),
        lambda R: R.create_group("Dx"),
    ],
)
def test_create_group_errors_vs_scipy(call: Callable[[Any], Any]) -> None:
    raises_same(call, AR, SR)


@pytest.mark.parametrize("sides", ["left", "right", "both"])
def test_reduce_vs_scipy(sides: str) -> None:
    out = []
    for R in (AR, SR):
        p = R.from_quat(QUATS)
        g, h = R.create_group("O"), R.create_group("D3")
        kw = {"left": g, "right": h} if sides == "both" else {sides: g}
        out.append(p.reduce(**kw, return_indices=True))
    (ra, la, rga), (rs, ls, rgs) = out
    close(ra.magnitude(), rs.magnitude(), 1e-12)
    if sides == "both":
        return  # O and D3 share elements: equal-angle ties, broken by rounding
    close(ra.as_quat(), rs.as_quat(), 1e-12)
    for x, y in ((la, ls), (rga, rgs)):
        assert (x is None) == (y is None)
        if x is not None:
            assert np.array_equal(x, y)
    # single rotation; no group is the identity
    p = QUATS[0]
    close(
        AR.from_quat(p).reduce(AR.create_group("T")).as_quat(),
        SR.from_quat(p).reduce(SR.create_group("T")).as_quat(),
        1e-12,
    )
    assert AR.from_quat(p).reduce(AR.create_group("T")).single
    same_rot(AR.from_quat(QUATS).reduce(), SR.from_quat(QUATS).reduce())
    # the reduced rotation is never larger than the input
    assert np.all(
        AR.from_quat(QUATS).reduce(AR.create_group("I")).magnitude()
        <= AR.from_quat(QUATS).magnitude() + 1e-15
    )


# ------------------------------------------------------------------ mean, setitem


@pytest.mark.parametrize("axis", [None, 0, 1, -1, (0, 2), (1,), ()])
def test_mean_axis_vs_scipy(axis: Any) -> None:
    q = QUATS.reshape(2, 3, 4, 4)
    w = np.random.default_rng(9).uniform(0, 2, (2, 3, 4))
    for weights in (None, w, w[0, 0]):
        a = AR.from_quat(q).mean(weights, axis=axis)
        s = SR.from_quat(q).mean(weights, axis=axis)
        assert a.shape == s.shape and a.single == s.single
        same_rot(a, s, 1e-12)


@pytest.mark.parametrize(
    "call",
    [
        lambda R: R.from_quat(QUATS).mean(axis=1),
        lambda R: R.from_quat(QUATS).mean(axis=[0]),
        lambda R: R.from_quat(QUATS).mean(np.ones(5)),
        lambda R: R.from_quat(QUATS).mean(-np.ones(24)),
    ],
)
def test_mean_errors_vs_scipy(call: Callable[[Any], Any]) -> None:
    raises_same(call, AR, SR)


def test_mean_zero_weights_and_single_vs_scipy() -> None:
    same_rot(AR.from_quat(QUATS).mean(np.zeros(24)), SR.from_quat(QUATS).mean(np.zeros(24)))
    same_rot(AR.from_quat(QUATS[0]).mean(), SR.from_quat(QUATS[0]).mean())


def test_setitem_vs_scipy() -> None:
    res = []
    for R in (AR, SR):
        r = R.from_quat(QUATS[:6])
        r[2] = R.from_quat(QUATS[10])
        r[3:5] = R.from_quat(QUATS[11:13])
        r[np.array([True, False, False, False, False, True])] = R.from_quat(QUATS[20])
        res.append(r.as_quat())
    close(res[0], res[1], 1e-15)
    for call in (
        lambda R: R.identity().__setitem__(0, R.identity()),
        lambda R: R.identity(3).__setitem__(0, 5),
    ):
        with pytest.raises(TypeError):
            call(AR)
        with pytest.raises(TypeError):
            call(SR)


# ------------------------------------------------------------------ gimbal-lock warning


@pytest.mark.parametrize("seq", ["xyz", "ZYX", "zxz", "XYX"])
@pytest.mark.parametrize("offset", [0.0, 5e-8, 2e-7, 1e-3])
def test_gimbal_warning_exactly_when_scipy_warns(seq: str, offset: float) -> None:
    proper = seq[0].lower() == seq[2].lower()
    for mid in [offset, np.pi - offset] if proper else [np.pi / 2 - offset, -np.pi / 2 + offset]:
        ang = [0.4, mid, -0.3]
        q = SR.from_euler(seq, ang).as_quat()
        with warnings.catch_warnings(record=True) as ws:
            warnings.simplefilter("always")
            SR.from_quat(q).as_euler(seq)
        with warnings.catch_warnings(record=True) as wa:
            warnings.simplefilter("always")
            AR.from_quat(q).as_euler(seq, degrees=True)
        assert [str(w.message) for w in wa] == [str(w.message) for w in ws], (seq, mid)
        assert all(w.category is UserWarning for w in wa)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            AR.from_quat(q).as_euler(seq, suppress_warnings=True)


# ------------------------------------------------------------------ kernels now in Rust


def test_mrp_magnitude_canonical_kernels_vs_scipy() -> None:
    r, s = AR.from_quat(QUATS), SR.from_quat(QUATS)
    close(r.as_mrp(), s.as_mrp(), 1e-14)
    close(AR.from_mrp(s.as_mrp()).as_quat(), SR.from_mrp(s.as_mrp()).as_quat(), 1e-15)
    close(r.magnitude(), s.magnitude(), 1e-15)
    close(r.as_quat(canonical=True), s.as_quat(canonical=True), 1e-15)
    assert isinstance(AR.from_quat(QUATS[0]).magnitude(), np.float64)
    # float32 in, float32 out for the batch functions
    q32 = B.quat_normalize(QUATS.astype(np.float32))
    for f in (B.quat_to_mrp, B.quat_magnitude, B.quat_canonical):
        assert f(q32).dtype == np.float32
    assert B.quat_magnitude(q32).shape == (24,)


@settings(max_examples=60, deadline=None)
@given(st.integers(2, 12), st.integers(0, 10_000))
def test_align_vectors_property_vs_scipy(n: int, seed: int) -> None:
    g = np.random.default_rng(seed)
    b = g.normal(size=(n, 3))
    a = SR.from_quat(g.normal(size=4)).apply(b) + 0.1 * g.normal(size=(n, 3))
    w = g.uniform(0.1, 2, n)
    ra, ea = AR.align_vectors(a, b, w)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        rs, es = SR.align_vectors(a, b, w)
    same_rot(ra, rs, 1e-9)
    assert abs(ea - es) < 1e-9
    assert isinstance(ea, np.float64)


def test_align_vectors_exact_fit_and_errors_vs_scipy() -> None:
    b = QUATS[:6, :3]
    rot = SR.from_quat(QUATS[7])
    ra, ea = AR.align_vectors(rot.apply(b), b)
    same_rot(ra, rot, 1e-12)
    assert ea < 1e-6
    for call in (
        lambda R: R.align_vectors(b, b, weights=[[1.0] * 6]),
        lambda R: R.align_vectors(b, b, weights=[1.0] * 5),
        lambda R: R.align_vectors(b, b, weights=[-1.0] * 6),
        lambda R: R.align_vectors(b, b, weights=[np.inf, np.inf, 1, 1, 1, 1]),
        lambda R: R.align_vectors(b, b[:5]),
    ):
        raises_same(call, AR, SR)
    # sensitivity and infinite weights are implemented now (tests/test_scipy_transform_align.py)
    _, _, sens = AR.align_vectors(rot.apply(b), b, return_sensitivity=True)
    _, _, sens_s = SR.align_vectors(rot.apply(b), b, return_sensitivity=True)
    close(sens, sens_s, 1e-12)
