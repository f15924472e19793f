"""armillary.scipy_transform on bad and extreme input, against scipy (``*_vs_scipy``: the same
calls on both classes). Where armillary deliberately deviates (it raises where scipy returns
garbage, or is right where scipy overflows), the test says so and the docstring documents it.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import RotationSpline as SSpline
from scipy.spatial.transform import Slerp as SSlerp

from armillary.scipy_transform import Rotation as AR
from armillary.scipy_transform import RotationSpline as ASpline
from armillary.scipy_transform import Slerp as ASlerp

QUATS = np.random.default_rng(11).normal(size=(6, 4))


def close(a: Any, s: Any, atol: float = 1e-12) -> None:
    a, s = np.asarray(a), np.asarray(s)
    assert a.shape == s.shape, (a.shape, s.shape)
    assert np.allclose(a, s, atol=atol, rtol=0, equal_nan=True), np.abs(a - s).max()


def same_rot(a: Any, s: Any, atol: float = 1e-12) -> None:
    close(a.as_quat(canonical=True), s.as_quat(canonical=True), atol)


def raised(call: Callable[[Any], Any], cls: Any) -> BaseException:
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no silent cast with a warning instead
        with pytest.raises(Exception) as e:
            call(cls)
    return e.value


def raises_same(call: Callable[[Any], Any]) -> BaseException:
    ea, es = raised(call, AR), raised(call, SR)
    assert type(ea) is type(es), (ea, es)
    return ea


# ------------------------------------------------------------------ 1. mean(weights)


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_mean_non_finite_weights_raise_vs_scipy(bad: float) -> None:
    w = np.ones(5)
    w[1] = bad
    e = raises_same(lambda R: R.from_quat(QUATS[:5]).mean(w))
    # scipy's LinAlgError (from its eigensolver), a ValueError naming `weights` here
    assert isinstance(e, np.linalg.LinAlgError) and isinstance(e, ValueError)
    assert "`weights` must be finite" in str(e)
    with pytest.raises(ValueError, match="weights` must be finite"):
        AR.from_quat(QUATS[:4].reshape(2, 2, 4)).mean(np.full((2, 2), bad), axis=1)


def test_mean_negative_infinite_and_none_weights_vs_scipy() -> None:
    e = raises_same(lambda R: R.from_quat(QUATS[:5]).mean([1, -np.inf, 1, 1, 1]))
    assert isinstance(e, ValueError) and "non-negative" in str(e)
    e = raises_same(lambda R: R.from_quat(QUATS[:5]).mean([1, None, 1, 1, 1]))
    assert isinstance(e, TypeError) and "`weights`" in str(e)


def test_mean_all_zero_weights_vs_scipy() -> None:
    # scipy's K = 0 has the eigenvector (0, 0, 0, 1): the identity, not an error
    for w in ([0, 0, 0, 0, 0], np.zeros(5)):
        a, s = (R.from_quat(QUATS[:5]).mean(w) for R in (AR, SR))
        close(a.as_quat(canonical=True), [0, 0, 0, 1], 0)
        same_rot(a, s, 0)


@pytest.mark.parametrize("scale", [1e-200, 1e-100, 1.0, 1e100, 1e200])
def test_mean_scaled_weights_vs_scipy(scale: float) -> None:
    a, s = (R.from_quat(QUATS[:5]).mean(np.full(5, scale)) for R in (AR, SR))
    same_rot(a, s, 1e-12)


def test_mean_tiny_single_weight_vs_scipy() -> None:
    w = [0, 0, 0, 0, 1e-300]
    a, s = (R.from_quat(QUATS[:5]).mean(w) for R in (AR, SR))
    same_rot(s, SR.from_quat(QUATS[4]), 1e-12)
    same_rot(a, s, 1e-12)


# ------------------------------------------------------------------ 2. as_davenport axes


@pytest.mark.parametrize(
    "axes",
    [
        [[1, 0, 0], [-1, -1e-3, 0], [0, 0, 1]],  # first pair leans anti-parallel
        [[1, 0, 0], [0, 1, 0], [0, -1, -1e-3]],  # second pair
        [[1, 0, 0], [-1e-6, 1, 0], [0, 0, 1]],  # dot -1e-6: beyond scipy's 1e-7 too
    ],
)
def test_as_davenport_negative_dot_axes_raise(axes: list[list[float]]) -> None:
    msg = "Consecutive axes must be orthogonal"
    with pytest.raises(ValueError, match=msg):
        AR.from_quat(QUATS[0]).as_davenport(axes, "e")
    with pytest.raises(ValueError, match=msg):
        AR.from_quat(QUATS[:3]).as_davenport(np.broadcast_to(axes, (3, 3, 3)), "i")
    for R in (AR, SR):  # from_davenport refuses them, in both libraries
        with pytest.raises(ValueError, match=msg):
            R.from_davenport(axes, "e", [0.1, 0.2, 0.3])
    # Deviation (documented): scipy 1.17 accepts them and its angles are wrong
    s = SR.from_quat(QUATS[0])
    if axes[0] == [1, 0, 0] and axes[1][0] == -1:
        ang = s.as_davenport(axes, "e")
        ax = np.asarray(axes, dtype=float)
        back = SR.identity()
        for i in range(3):
            back = SR.from_rotvec(ang[i] * ax[i] / np.linalg.norm(ax[i])) * back
        assert (back * s.inv()).magnitude() > 0.1


def test_as_davenport_orthogonal_axes_still_vs_scipy() -> None:
    axes = [[1, 0, 0], [0, 1, 1e-8], [0, 0, 1]]  # |dot| < 1e-7: accepted by both
    a, s = (R.from_quat(QUATS).as_davenport(axes, "e") for R in (AR, SR))
    close(a, s, 1e-12)


# ------------------------------------------------------------------ 3. Slerp times


@pytest.mark.parametrize(
    "times", [[0, np.nan, 2], [0, 1, np.inf], [-np.inf, 1, 2], [0, None, 2], [np.nan] * 3]
)
def test_slerp_non_finite_times_raise(times: list[Any]) -> None:
    r = AR.from_quat(QUATS[:3])
    with pytest.raises(ValueError, match=r"^times must be finite \(got NaN or infinity\)$"):
        ASlerp(times, r)
    # the same wording as RotationSpline
    with pytest.raises(ValueError, match=r"^times must be finite \(got NaN or infinity\)$"):
        ASpline(times, r)


def test_slerp_finite_times_still_vs_scipy() -> None:
    t = [0.0, 1.0, 2.5]
    a = ASlerp(t, AR.from_quat(QUATS[:3]))(np.linspace(0, 2.5, 7))
    s = SSlerp(t, SR.from_quat(QUATS[:3]))(np.linspace(0, 2.5, 7))
    same_rot(a, s, 1e-12)


# ------------------------------------------------------------------ 4. degrees truthiness

DEGREES = [1, 0, np.bool_(True), np.bool_(False), None, 2.5, "yes", [], np.int64(1)]
AXES = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
DEGREE_CALLS: list[tuple[str, Callable[[Any, Any], Any]]] = [
    ("from_euler", lambda R, d: R.from_euler("xyz", [10, 20, 30], degrees=d).as_quat()),
    ("from_euler 1 axis", lambda R, d: R.from_euler("Z", [40], degrees=d).as_quat()),
    ("from_euler 2 axes", lambda R, d: R.from_euler("xy", [[10, 20]], degrees=d).as_quat()),
    ("as_euler", lambda R, d: R.from_quat(QUATS).as_euler("ZXZ", degrees=d)),
    ("from_rotvec", lambda R, d: R.from_rotvec([10, 20, 30], degrees=d).as_quat()),
    ("as_rotvec", lambda R, d: R.from_quat(QUATS).as_rotvec(degrees=d)),
    ("from_davenport", lambda R, d: R.from_davenport(AXES, "e", [10, 20, 30], d).as_quat()),
    ("as_davenport", lambda R, d: R.from_quat(QUATS).as_davenport(AXES, "i", degrees=d)),
    (
        "approx_equal",
        lambda R, d: R.from_quat(QUATS[0]).approx_equal(
            R.from_rotvec([0, 0, 0.1]) * R.from_quat(QUATS[0]), atol=1.0, degrees=d
        ),
    ),
]


@pytest.mark.parametrize("name,call", DEGREE_CALLS, ids=[c[0] for c in DEGREE_CALLS])
@pytest.mark.parametrize("deg", DEGREES, ids=repr)
def test_degrees_any_truthy_value_vs_scipy(
    name: str, call: Callable[[Any, Any], Any], deg: Any
) -> None:
    a, s = call(AR, deg), call(SR, deg)
    close(a, s, 1e-10)
    close(a, call(AR, bool(deg)), 0)


@pytest.mark.parametrize("name,call", DEGREE_CALLS, ids=[c[0] for c in DEGREE_CALLS])
def test_degrees_ambiguous_array_vs_scipy(name: str, call: Callable[[Any, Any], Any]) -> None:
    e = raises_same(lambda R: call(R, np.array([1, 1])))
    assert isinstance(e, ValueError) and "ambiguous" in str(e)


@pytest.mark.parametrize(
    "shapes", [((2, 3), (3, 2)), ((2,), (3,)), ((0,), (2,)), ((2,), (0,)), ((2,), (2, 3))]
)
def test_approx_equal_unbroadcastable_message_vs_scipy(shapes: Any) -> None:
    def call(R: Any) -> Any:
        p, q = (R.from_quat(np.ones(s + (4,))) if s != (0,) else R.identity(0) for s in shapes)
        return p.approx_equal(q)

    e = raises_same(call)
    assert isinstance(e, ValueError)
    assert str(e) == str(raised(call, SR))


def test_approx_equal_of_empty_stacks_vs_scipy() -> None:
    for R in (AR, SR):
        empty = R.identity(0)
        assert empty.approx_equal(R.identity(0)).shape == (0,)
        assert empty.approx_equal(R.identity()).shape == (0,)
        assert R.identity().approx_equal(empty).shape == (0,)


@pytest.mark.parametrize("n", [np.asarray([1, 2]), np.asarray([[1], [2]]), np.ones((2, 2))])
def test_pow_array_exponent_must_be_a_scalar_vs_scipy(n: np.ndarray) -> None:
    e = raises_same(lambda R: R.from_quat(QUATS[0]) ** n)
    assert isinstance(e, ValueError) and str(e) == "Array exponent must be a scalar"


@pytest.mark.parametrize("n", [np.asarray(2.5), np.asarray([2.5]), np.asarray([0]), 3])
def test_pow_scalar_array_exponents_vs_scipy(n: Any) -> None:
    same_rot(AR.from_quat(QUATS[:3]) ** n, SR.from_quat(QUATS[:3]) ** n)


def test_approx_equal_degrees_without_atol_warns_vs_scipy() -> None:
    for R in (AR, SR):
        with pytest.warns(UserWarning, match="atol must be set to use the degrees flag"):
            assert R.identity().approx_equal(R.identity(), degrees=True)[0]


# ------------------------------------------------------------------ 5. order / shape


@pytest.mark.parametrize(
    "order", [0.0, 1.0, 2.0, True, False, np.float64(1.0), np.int64(2)], ids=repr
)
def test_spline_order_equal_to_0_1_2_vs_scipy(order: Any) -> None:
    t = np.arange(6.0)
    a, s = ASpline(t, AR.from_quat(QUATS)), SSpline(t, SR.from_quat(QUATS))
    for x in (1.3, [0.5, 2.2, 4.9]):
        ra, rs = a(x, order=order), s(x, order=order)
        if order == 0:
            same_rot(ra, rs, 1e-11)
        else:
            close(ra, rs, 1e-9)


@pytest.mark.parametrize("order", [1.5, 3, -1, "1", None], ids=repr)
def test_spline_bad_order_vs_scipy(order: Any) -> None:
    t = np.arange(6.0)

    def call(R: Any) -> Any:
        sp = (ASpline if R is AR else SSpline)(t, R.from_quat(QUATS))
        return sp(1.3, order=order)

    e = raises_same(call)
    assert isinstance(e, ValueError) and "`order` must be 0, 1 or 2." in str(e)


@pytest.mark.parametrize("shape", [3, 0, (3,), (2, 3), ()], ids=repr)
def test_random_and_identity_int_shape_vs_scipy(shape: Any) -> None:
    a, s = (R.random(shape=shape, rng=7) for R in (AR, SR))
    assert a.shape == s.shape
    close(a.as_quat(), s.as_quat(), 1e-15)
    a, s = (R.identity(shape=shape) for R in (AR, SR))
    assert a.shape == s.shape
    close(a.as_quat(), s.as_quat(), 0)


@pytest.mark.parametrize("shape", ["ab", 3.0, np.int64(2), [2, 3]], ids=repr)
def test_random_and_identity_bad_shape_vs_scipy(shape: Any) -> None:
    for call in (lambda R: R.identity(shape=shape), lambda R: R.random(shape=shape, rng=1)):
        e = raises_same(call)
        assert isinstance(e, ValueError) and "`shape` must be an int or a tuple" in str(e)


# ------------------------------------------------------------------ 6. reduce ties


@pytest.mark.parametrize("group", ["O", "T", "I", "D4", "C6", "D7"])
@pytest.mark.parametrize("sides", ["both", "left", "right"])
def test_reduce_ties_vs_scipy(group: str, sides: str) -> None:
    gs = SR.create_group(group)
    ga = AR(gs.as_quat(), normalize=False)  # the same stored quaternions, bit for bit
    ps = SR.concatenate([SR.create_group("O"), SR.random(30, rng=3)])
    pa = AR(ps.as_quat(), normalize=False)
    left = sides in ("both", "left")
    right = sides in ("both", "right")
    ra, la, rra = pa.reduce(ga if left else None, ga if right else None, return_indices=True)
    rs, ls, rrs = ps.reduce(gs if left else None, gs if right else None, return_indices=True)
    for x, y, on in ((la, ls, left), (rra, rrs, right)):
        if on:
            assert np.array_equal(x, y), np.nonzero(x != y)
        else:
            assert x is None and y is None
    close(ra.as_quat(), rs.as_quat(), 1e-15)  # the same elements: the same quaternions
    # the reduced angles agree whatever the ties
    close(ra.magnitude(), rs.magnitude(), 1e-12)


def test_reduce_group_built_here_vs_scipy() -> None:
    # create_group and from_quat give scipy's quaternions for 'O' exactly, so ties match
    # also without passing scipy's arrays in
    q = SR.create_group("O").as_quat()
    ra, la, rra = AR.from_quat(q).reduce(
        AR.create_group("O"), AR.create_group("O"), return_indices=True
    )
    rs, ls, rrs = SR.from_quat(q).reduce(
        SR.create_group("O"), SR.create_group("O"), return_indices=True
    )
    assert np.array_equal(la, ls) and np.array_equal(rra, rrs)
    close(ra.as_quat(), rs.as_quat(), 1e-15)


def test_reduce_single_and_stack_shapes() -> None:
    g = AR.create_group("T")
    p = AR.from_quat(QUATS[:4].reshape(2, 2, 4))
    r, li, ri = p.reduce(g, g, return_indices=True)
    assert r.shape == (2, 2) and li.shape == (4,) and ri.shape == (4,)
    flat = AR.from_quat(QUATS[:4]).reduce(g, g)
    close(r.as_quat().reshape(4, 4), flat.as_quat(), 0)
    one = AR.from_quat(QUATS[0]).reduce(g, g)
    assert one.single
    close(one.as_quat(), flat.as_quat()[0], 0)


# ------------------------------------------------------------------ 7. from_quat types


@pytest.mark.parametrize(
    "quat",
    [
        np.array([0, 0, 0, 1], dtype=complex),
        np.array([[0, 0, 0, 1]], dtype=np.complex64),
        np.zeros((2, 4), dtype=complex) + 1,
        [0, 0, 1j, 1],
        [0, 0, 0, 1 + 0j],
        [0, 0, None, 1],
        [[0, 0, None, 1], [0, 0, 0, 1]],
        np.array([0, 0, 0, 1], dtype=object),
    ],
    ids=repr,
)
def test_from_quat_complex_and_object_vs_scipy(quat: Any) -> None:
    e = raises_same(lambda R: R.from_quat(quat))  # (no ComplexWarning-and-cast)
    assert isinstance(e, ValueError) and "Buffer dtype mismatch" in str(e)
    assert str(e) == str(raised(lambda R: R.from_quat(quat), SR))
    e = raises_same(lambda R: R(quat))
    assert "Buffer dtype mismatch" in str(e)


@pytest.mark.parametrize(
    "other", [np.array([0, 0, 0, 1.0]), [0, 0, 0, 1], None, 1.0, QUATS], ids=type
)
def test_approx_equal_non_rotation_raises_type_error(other: Any) -> None:
    # Deviation (documented): scipy raises AttributeError ('… has no attribute _quat')
    for r in (AR.from_quat(QUATS), AR.from_quat(QUATS[0])):
        with pytest.raises(TypeError, match="`other` must be a Rotation"):
            r.approx_equal(other)
    with pytest.raises(AttributeError):
        SR.from_quat(QUATS).approx_equal(other)


# ------------------------------------------------------------------ 8. from_quat checks

EDGE_QUATS = [
    [1e200, 0, 0, 1e200],  # overflowing |q|²: scipy's q / inf = 0
    [1e154, 1e154, 1e154, 1e154],
    [1e-160, 0, 0, 1e-160],  # subnormal |q|²: accepted
    [np.inf, 0, 0, 1],
    [np.inf, -np.inf, 0, 1],
    [-np.inf, 1, 1, 1],
    [0.1, 0.2, 0.3, 0.9],
]


@pytest.mark.parametrize("row", EDGE_QUATS, ids=repr)
def test_from_quat_edge_rows_vs_scipy(row: list[float]) -> None:
    stack = np.array([QUATS[0], row, QUATS[1]])
    with np.errstate(all="ignore"):
        for q in (np.array(row), stack, stack.reshape(1, 3, 4)):
            a = AR.from_quat(q).as_quat()
            s = np.array([SR.from_quat(x).as_quat() for x in q.reshape(-1, 4)]).reshape(q.shape)
            tol = 1e-5 if row[0] == 1e-160 else 1e-15  # scipy's subnormal |q|² is inexact
            close(a, s, tol)
            close(AR.from_quat(np.roll(q, 1, axis=-1), scalar_first=True).as_quat(), a, 0)


@pytest.mark.parametrize("row", [[0, 0, 0, 0], [1e-200, 0, 0, 1e-200], [np.nan, 0, 0, 1]], ids=repr)
def test_from_quat_zero_norm_rows_vs_scipy(row: list[float]) -> None:
    stack = np.array([QUATS[0], row])
    for q in (np.array(row), stack, stack.reshape(1, 2, 4)):
        for R in (AR, SR):
            if R is SR and q.ndim > 2:
                continue  # scipy's nd path divides without the check
            with pytest.raises(ValueError, match=r"^Found zero norm quaternions in `quat`\.$"):
                R.from_quat(q)


def test_from_quat_empty_and_unnormalised() -> None:
    for shape in ((0, 4), (2, 0, 4)):
        assert AR.from_quat(np.zeros(shape)).as_quat().shape == shape
    q = np.array([0.0, 0.0, 0.0, 2.0])
    r = AR(q, normalize=False, copy=True)
    q[3] = 5
    close(r.as_quat(), [0, 0, 0, 2], 0)


# ------------------------------------------------------------------ 9. align_vectors scale

RNG = np.random.default_rng(2)
VA = RNG.normal(size=(6, 3))
VB = SR.random(rng=4).inv().apply(VA) + 0.01 * RNG.normal(size=(6, 3))
VW = RNG.uniform(0.5, 2.0, 6)


def _fit(R: Any, a: Any, b: Any, w: Any, sens: bool) -> Any:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # a sensitivity may overflow (inf)
        return (
            R.align_vectors(a, b, w, return_sensitivity=True)
            if sens
            else (R.align_vectors(a, b, w))
        )


@pytest.mark.parametrize("k", [-900, -700, -500, -330, -270, 270, 330, 500, 700, 900])
def test_align_vectors_far_magnitudes_vs_scipy(k: int) -> None:
    # a, b scaled by 2^k (≈ 1e±81 … 1e±271; the kernel alone raised "a must be finite" or
    # returned a wrong rotation beyond ~1e±77): bit for bit the unscaled fit, rssd × 2^k
    # and sensitivity × 2^-2k (where representable), which is scipy's unscaled fit to
    # rounding (rssd, a difference of squares, to 1e-10).
    winf = VW.copy()
    winf[0] = np.inf
    for a, b, w, sens in ((VA, VB, VW, True), (VA, VB, winf, False), (VA[0], VB[0], None, False)):
        r1, d1, *m1 = _fit(AR, a, b, w, sens)
        rs, ds, *ms = _fit(SR, a, b, w, sens)
        ra, da, *ma = _fit(AR, np.ldexp(a, k), np.ldexp(b, k), w, sens)
        close(ra.as_quat(), r1.as_quat(), 0)
        assert da == np.ldexp(d1, k)
        same_rot(ra, rs, 1e-14)
        assert np.isclose(da, np.ldexp(ds, k), rtol=1e-10, atol=0)
        if sens:
            with np.errstate(over="ignore"):
                expect, expect_s = np.ldexp(m1[0], -2 * k), np.ldexp(ms[0], -2 * k)
            if np.all(np.isfinite(expect)) and np.all(np.abs(expect) > 1e-290):  # exact
                assert np.array_equal(ma[0], expect)
                assert np.allclose(ma[0], expect_s, rtol=1e-12, atol=0)
            else:  # overflow or underflow of the true value
                assert np.all((np.abs(ma[0]) == np.inf) | (np.abs(ma[0]) <= 1e-290))


@pytest.mark.parametrize("scale", [1e-150, 1e-120, 1e-100, 1e100, 1e120, 1e150])
def test_align_vectors_large_scales_where_scipy_succeeds_vs_scipy(scale: float) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # scipy's overflow warnings
        rs, rss = SR.align_vectors(VA * scale, VB * scale, VW)
    ra, rsa = AR.align_vectors(VA * scale, VB * scale, VW)
    same_rot(ra, rs, 1e-14)
    assert np.isclose(rsa, rss, rtol=1e-10, atol=0)


@pytest.mark.parametrize("scale", [1e-300, 1e-200, 1e-160, 1e160, 1e200, 1e300])
def test_align_vectors_far_weights_vs_scipy(scale: float) -> None:
    # scipy copes with these weights (its sensitivity overflows); the kernel alone did not
    rs, rss, ss = SR.align_vectors(VA, VB, VW, return_sensitivity=True)
    ra, rsa, sa = AR.align_vectors(VA, VB, VW * scale, return_sensitivity=True)
    same_rot(ra, rs, 1e-14)
    assert np.isclose(rsa, rss * np.sqrt(scale), rtol=1e-10, atol=0)
    assert np.allclose(sa, ss, rtol=1e-12, atol=0)  # independent of the weights' scale
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        rs2, rss2 = SR.align_vectors(VA, VB, VW * scale)
    same_rot(ra, rs2, 1e-12)
    assert np.isclose(rsa, rss2, rtol=1e-10, atol=0)


def test_align_vectors_moderate_magnitudes_unchanged() -> None:
    # inside [2^-100, 2^100] nothing is rescaled: the kernel's own numbers
    for s in (1e-30, 1.0, 1e30):
        r1, d1, m1 = AR.align_vectors(VA * s, VB * s, VW, return_sensitivity=True)
        rs, ds, ms = SR.align_vectors(VA * s, VB * s, VW, return_sensitivity=True)
        same_rot(r1, rs, 1e-14)
        assert np.isclose(d1, ds, rtol=1e-10, atol=0)
        assert np.allclose(m1, ms, rtol=1e-10, atol=0)


# ------------------------------------------------------------------ 10. spline conditioning


@pytest.mark.parametrize("gap,tol", [(1e-1, 1e-13), (1e-3, 4e-12), (1e-9, 4e-6), (1e-12, 4e-3)])
def test_rotation_spline_conditioning_vs_scipy(gap: float, tol: float) -> None:
    # the docstring's measured bounds (with a factor 10 of margin)
    worst = 0.0
    for seed in range(20):
        q = np.random.default_rng(seed).normal(size=(3, 4))
        t = np.array([0.0, gap, 1.0])
        tt = np.concatenate([np.linspace(0, 1, 101), np.linspace(0, gap, 11)])
        a = ASpline(t, AR.from_quat(q))(tt).as_quat(canonical=True)
        s = SSpline(t, SR.from_quat(q))(tt).as_quat(canonical=True)
        worst = max(worst, float(np.abs(a - s).max()))
    assert worst < tol, worst
