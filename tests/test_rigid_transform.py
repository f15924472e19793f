"""``armillary.RigidTransform`` against scipy's ``RigidTransform`` (``*_vs_scipy``), the SE(3)
group laws and screw interpolation as properties, known answers, bad input, and the batch
kernels under it (``batch.exp_coords_to_matrix`` and the other rigid-motion kernels).
scipy's own ``test_rigid_transform.py`` runs against it in test_scipy_transform_scipy_suite.py.
"""

from __future__ import annotations

import itertools
import pickle
import warnings
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

scipy_transform = pytest.importorskip("scipy.spatial.transform")
if not hasattr(scipy_transform, "RigidTransform"):  # scipy < 1.16
    pytest.skip("this scipy has no RigidTransform", allow_module_level=True)

from scipy.spatial.transform import RigidTransform as ST  # noqa: E402
from scipy.spatial.transform import Rotation as SR  # noqa: E402

from armillary import RigidTransform as AT  # noqa: E402
from armillary import Rotation as AR  # noqa: E402
from armillary import batch as B  # noqa: E402


def random_matrices(seed: int, shape: tuple[int, ...] = (20,), scale: float = 1.0) -> np.ndarray:
    g = np.random.default_rng(seed)
    rv = g.normal(size=shape + (3,))
    angle = scale * g.uniform(0, np.pi, size=shape + (1,))
    rv *= angle / np.linalg.norm(rv, axis=-1, keepdims=True)
    m = np.zeros(shape + (4, 4))
    m[..., :3, :3] = SR.from_rotvec(rv.reshape(-1, 3)).as_matrix().reshape(shape + (3, 3))
    m[..., :3, 3] = g.normal(size=shape + (3,)) * 3
    m[..., 3, 3] = 1
    return m


def close(a: Any, b: Any, atol: float = 1e-12) -> None:
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape, (a.shape, b.shape)
    assert np.allclose(a, b, atol=atol, rtol=0), np.abs(a - b).max()


def same_dual_quat(a: np.ndarray, b: np.ndarray, atol: float = 1e-12) -> None:
    """Equal up to the double cover (q̂ and −q̂ are the same motion)."""
    sign = np.where(np.sum(a[..., :4] * b[..., :4], axis=-1, keepdims=True) < 0, -1.0, 1.0)
    close(a * sign, b, atol)


# ------------------------------------------------------------------ known answers


def test_golden_quarter_turn_screw_by_hand() -> None:
    """A quarter turn about z with v = (1, 0, 0): translation V v = (2/π, 2/π, 0)."""
    tf = AT.from_exp_coords([0, 0, np.pi / 2, 1, 0, 0])
    close(tf.translation, [2 / np.pi, 2 / np.pi, 0], 1e-15)
    close(tf.rotation.as_rotvec(), [0, 0, np.pi / 2], 1e-15)
    close(tf.apply([1, 0, 0]), [2 / np.pi, 2 / np.pi + 1, 0], 1e-15)


def test_golden_dual_quat_of_a_translation_by_hand() -> None:
    """A translation t is 1 + ε (t/2, 0)."""
    close(AT.from_translation([2, 4, 6]).as_dual_quat(), [0, 0, 0, 1, 1, 2, 3, 0], 0)
    close(
        AT.from_translation([2, 4, 6]).as_dual_quat(scalar_first=True), [1, 0, 0, 0, 0, 1, 2, 3], 0
    )


def test_half_power_of_a_screw_by_hand() -> None:
    """Half of "a half turn about z through (1, 0, 0), 2 along z" is a quarter turn about the
    same line with 1 along z."""
    c = np.array([1.0, 0, 0])
    r = AR.from_rotvec([0, 0, np.pi])
    tf = AT.from_components(c - r.apply(c) + [0, 0, 2], r)
    half = tf**0.5
    q = AR.from_rotvec([0, 0, np.pi / 2])
    close(half.as_matrix(), AT.from_components(c - q.apply(c) + [0, 0, 1], q).as_matrix(), 1e-14)


# ------------------------------------------------------------------ against scipy


@pytest.mark.parametrize("shape", [(), (7,), (2, 3)])
def test_constructors_and_converters_vs_scipy(shape: tuple[int, ...]) -> None:
    m = random_matrices(1, shape or (1,))
    m = m[0] if shape == () else m
    a, s = AT.from_matrix(m), ST.from_matrix(m)
    close(a.as_matrix(), s.as_matrix())
    close(a.as_exp_coords(), s.as_exp_coords(), 1e-12)
    same_dual_quat(a.as_dual_quat(), s.as_dual_quat())
    for sf in (False, True):
        dq = s.as_dual_quat(scalar_first=sf)
        close(AT.from_dual_quat(dq, scalar_first=sf).as_matrix(), s.as_matrix())
    e = s.as_exp_coords()
    close(AT.from_exp_coords(e).as_matrix(), ST.from_exp_coords(e).as_matrix(), 1e-12)
    t, r = a.as_components()
    ts, rs = s.as_components()
    close(t, ts, 0)
    close(r.as_matrix(), rs.as_matrix())
    assert a.single == s.single and a.shape == s.shape


def test_algebra_vs_scipy() -> None:
    m1, m2 = random_matrices(2), random_matrices(3)
    a1, a2, s1, s2 = AT.from_matrix(m1), AT.from_matrix(m2), ST.from_matrix(m1), ST.from_matrix(m2)
    close((a1 * a2).as_matrix(), (s1 * s2).as_matrix())
    close((a1[0] * a2).as_matrix(), (s1[0] * s2).as_matrix())
    close(a1.inv().as_matrix(), s1.inv().as_matrix())
    p = np.random.default_rng(4).normal(size=(20, 3))
    close(a1.apply(p), s1.apply(p))
    close(a1.apply(p, inverse=True), s1.apply(p, inverse=True))
    close(a1[3].apply(p), s1[3].apply(p))
    close(a1.apply(p[0]), s1.apply(p[0]))
    for n in (0, 1, -1, 2, 0.5, -1.5, 3.25):
        close((a1**n).as_matrix(), (s1**n).as_matrix(), 1e-11)
    w = np.random.default_rng(5).uniform(0.1, 2, 20)
    for kw in ({}, {"weights": w}):
        ma, ms = a1.mean(**kw), s1.mean(**kw)
        close(ma.translation, ms.translation)
        rs = AR.from_quat(ms.rotation.as_quat())
        assert (ma.rotation * rs.inv()).magnitude() < 1e-12


def test_from_components_broadcasts_vs_scipy() -> None:
    g = np.random.default_rng(8)
    q, t = g.normal(size=(5, 4)), g.normal(size=(5, 3))
    for tt, qq in ((t, q), (t[0], q), (t, q[0]), (t[0], q[0]), (t[:1], q), (t[None], q)):
        a = AT.from_components(tt, AR.from_quat(qq))
        s = ST.from_components(tt, SR.from_quat(qq))
        close(a.as_matrix(), s.as_matrix(), 1e-15)
        assert a.single == s.single and a.shape == s.shape
    ea, es = raises_same(lambda T: T.from_components(t[:2], (AR if T is AT else SR).from_quat(q)))
    assert str(ea) == str(es)


def test_small_angles_exp_coords_vs_scipy() -> None:
    """Across the series threshold (1e-3 rad) the coordinates agree with scipy's."""
    for scale in (1e-2, 1e-3, 3e-4, 1e-8, 0.0):
        m = random_matrices(6, (10,), scale=scale / np.pi)
        close(AT.from_matrix(m).as_exp_coords(), ST.from_matrix(m).as_exp_coords(), 1e-12)


def test_container_protocol_vs_scipy() -> None:
    m = random_matrices(7, (5,))
    a, s = AT.from_matrix(m), ST.from_matrix(m)
    assert len(a) == len(s) == 5
    # (scipy's and armillary's orthogonalisation in from_matrix may differ in the last bit)
    for idx in (0, slice(1, 3), [0, 4], np.array([True, False, True, False, True])):
        close(a[idx].as_matrix(), s[idx].as_matrix(), 1e-15)
    a[1:3] = AT.identity(2)
    s[1:3] = ST.identity(2)
    close(a.as_matrix(), s.as_matrix(), 1e-15)
    close(AT.concatenate([a, a[0]]).as_matrix(), ST.concatenate([s, s[0]]).as_matrix(), 1e-15)
    close(np.array([x.as_matrix() for x in a]), np.array([x.as_matrix() for x in s]), 1e-15)
    b = pickle.loads(pickle.dumps(a))
    close(b.as_matrix(), a.as_matrix(), 1e-15)  # from_matrix orthogonalises again
    assert repr(AT.from_matrix(np.eye(4))) == repr(ST.from_matrix(np.eye(4)))
    assert repr(AT.identity(2)) == repr(ST.identity(2))
    assert AT.identity(shape=(2, 3)).shape == ST.identity(shape=(2, 3)).shape == (2, 3)


def raises_same(call: Callable[[Any], Any]) -> tuple[BaseException, BaseException]:
    out = []
    for cls in (AT, ST):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            with pytest.raises(Exception) as e:
                call(cls)
        out.append(e.value)
    assert type(out[0]) is type(out[1]), out
    return out[0], out[1]


@pytest.mark.parametrize(
    "call",
    [
        lambda T: T.from_matrix(np.eye(3)),
        lambda T: T.from_matrix(np.diag([1.0, 1, 1, 2])),
        lambda T: T.from_matrix(np.diag([1.0, 1, -1, 1])),
        lambda T: T.from_translation(np.eye(4)),
        lambda T: T.from_exp_coords(np.ones(5)),
        lambda T: T.from_dual_quat(np.ones(7)),
        lambda T: T.from_rotation(np.eye(3)),
        lambda T: T.identity(2) * T.identity(3),
        lambda T: T.identity(2).apply(np.ones((3, 3))),
        lambda T: T.identity(2).apply(np.ones((3, 4))),
        lambda T: len(T.identity()),
        lambda T: T.identity()[0],
        lambda T: T.identity(2).mean(weights=[1, -1]),
        lambda T: T.identity(2).mean(weights=[1, 1, 1]),
        lambda T: T.identity(1, shape=2),
        lambda T: T.identity(shape=[2]),
        lambda T: T.concatenate([T.identity(), np.eye(4)]),
    ],
)
def test_errors_vs_scipy(call: Callable[[Any], Any]) -> None:
    ea, es = raises_same(call)
    # the same words up to the first shapes or values (scipy's own messages vary there
    # between its cython and array-API paths)
    words = list(
        itertools.takewhile(lambda w: not any(c in w for c in "([0123456789"), str(es).split())
    )[:5]
    assert str(ea).split()[: len(words)] == words, (str(ea), str(es))


def test_last_row_message_vs_scipy() -> None:
    for shape in ((), (3,), (2, 3)):
        m = np.tile(np.eye(4), shape + (1, 1))
        m[(..., 3, 0) if shape == () else (-1,) * len(shape) + (3, 0)] = 1
        ea, es = raises_same(lambda T, m=m: T.from_matrix(m))
        assert str(ea) == str(es)


def test_zero_real_part_is_the_identity_rotation_vs_scipy() -> None:
    dq = [0, 0, 0, 0, 0.5, 0, 0, 0]
    close(AT.from_dual_quat(dq).as_matrix(), ST.from_dual_quat(dq).as_matrix(), 0)


# ------------------------------------------------------------------ properties

angles = st.floats(0, 3.1, allow_nan=False)
seeds = st.integers(0, 10_000)


@settings(max_examples=60, deadline=None)
@given(seeds, st.floats(1e-9, 1.0))
def test_exp_log_round_trip_property(seed: int, scale: float) -> None:
    e = np.random.default_rng(seed).normal(size=(16, 6))
    e[:, :3] *= scale * 1.5 / np.max(np.linalg.norm(e[:, :3], axis=-1))
    close(AT.from_exp_coords(e).as_exp_coords(), e, 1e-12)


@settings(max_examples=60, deadline=None)
@given(seeds)
def test_group_laws_property(seed: int) -> None:
    a, b, c = (AT.from_matrix(random_matrices(seed + k, (8,))) for k in range(3))
    close(((a * b) * c).as_matrix(), (a * (b * c)).as_matrix(), 1e-12)
    close((a * a.inv()).as_matrix(), AT.identity(8).as_matrix(), 1e-13)
    close((a * AT.identity()).as_matrix(), a.as_matrix(), 1e-15)
    close((a * b).inv().as_matrix(), (b.inv() * a.inv()).as_matrix(), 1e-12)
    p = np.random.default_rng(seed).normal(size=(8, 3))
    close((a * b).apply(p), a.apply(b.apply(p)), 1e-12)
    # the dual-quaternion product is the composition
    dq = B.dual_quat_multiply(a.as_dual_quat(), b.as_dual_quat())
    close(AT.from_dual_quat(dq).as_matrix(), (a * b).as_matrix(), 1e-12)


@settings(max_examples=60, deadline=None)
@given(seeds)
def test_dual_quat_double_cover_property(seed: int) -> None:
    a = AT.from_matrix(random_matrices(seed, (8,)))
    dq = a.as_dual_quat()
    close(AT.from_dual_quat(-dq).as_matrix(), a.as_matrix(), 1e-14)
    # scaled dual quaternions normalise to the same motion
    close(AT.from_dual_quat(3.5 * dq).as_matrix(), a.as_matrix(), 1e-13)


@settings(max_examples=60, deadline=None)
@given(seeds, st.floats(-2, 2, allow_nan=False))
def test_screw_interpolation_property(seed: int, t: float) -> None:
    """Endpoints, additivity (T^s T^t = T^(s+t)) and the constant screw axis."""
    a = AT.from_matrix(random_matrices(seed, (6,)))
    close((a**0).as_matrix(), AT.identity(6).as_matrix(), 0)
    close((a**1).as_matrix(), a.as_matrix(), 0)
    close((a ** (t / 2) * a ** (t / 2)).as_matrix(), (a**t).as_matrix(), 1e-11)
    # T^t has the exponential coordinates t·ξ: the same screw axis
    if abs(t) * np.pi < 3.1:
        close((a**t).as_exp_coords(), t * a.as_exp_coords(), 1e-11)


# ------------------------------------------------------------------ batch kernels


def test_batch_kernels_follow_the_batch_rules() -> None:
    m = random_matrices(9, (4,))
    for f in (np.float64, np.float32):
        e = B.matrix_to_exp_coords(m.astype(f))
        assert e.dtype == f and e.shape == (4, 6)
        assert B.exp_coords_to_matrix(e).dtype == f
    close(B.rigid_inverse(m), np.linalg.inv(m), 1e-12)
    close(B.matrix_multiply(m, m[0]), m @ m[0], 1e-14)
    out = np.empty((4, 8))
    assert B.matrix_to_dual_quat(m, out=out) is out
    with pytest.raises(ValueError, match=r"exp_coords must have shape \(\.\.\., 6\)"):
        B.exp_coords_to_matrix(np.ones(5))
    with pytest.raises(ValueError, match=r"dual_quat must have shape \(\.\.\., 8\)"):
        B.dual_quat_to_matrix(np.ones((2, 4)))
    # NaN propagates, as in every batch kernel
    assert np.isnan(B.exp_coords_to_matrix([np.nan, 0, 0, 0, 0, 0])[:3]).all()


def test_components_to_matrix_is_the_rotation_matrix_beside_the_translation() -> None:
    """batch.components_to_matrix: R has the bits of quat_to_matrix (any norm), t is put in
    as given; at the kernel's block boundaries, with broadcasting, NaN and zero rows."""
    g = np.random.default_rng(8)
    for n in (1, 63, 64, 65, 1000):
        q = g.normal(size=(n, 4)) * g.uniform(0.5, 3.0, size=(n, 1))
        t = g.normal(size=(n, 3))
        m = B.components_to_matrix(t, q)
        assert m.shape == (n, 4, 4)
        assert np.array_equal(m[:, :3, :3], B.quat_to_matrix(q))
        assert np.array_equal(m[:, :3, 3], t)
        assert np.array_equal(m[:, 3], np.tile([0.0, 0, 0, 1], (n, 1)))
        ref = ST.from_components(t, SR.from_quat(q)).as_matrix()
        assert np.allclose(m, ref, atol=1e-15, rtol=0)
    one = B.components_to_matrix([1.0, 2, 3], q)  # one translation for all
    assert np.array_equal(one[:, :3, 3], np.tile([1.0, 2, 3], (1000, 1)))
    tiny = B.components_to_matrix(t[:2], q[:2] * 1e-300)  # the checked (scaled) path
    assert np.allclose(tiny[:, :3, :3], B.quat_to_matrix(q[:2]), atol=1e-15)
    bad = q[:3].copy()
    bad[1] = np.nan
    assert np.isnan(B.components_to_matrix(t[:3], bad)[1]).all()
    bad[1] = 0.0
    with pytest.raises(ValueError, match="zero length"):
        B.components_to_matrix(t[:3], bad)
    with pytest.raises(ValueError, match="translation"):
        B.components_to_matrix(np.zeros((3, 2)), q[:3])
    m32 = B.components_to_matrix(t.astype(np.float32), q.astype(np.float32))
    assert m32.dtype == np.float32
    assert np.allclose(m32, B.components_to_matrix(t, q), atol=1e-6)
