"""armillary.Rotation / Slerp as drop-ins for scipy's: the same calls on both classes give
the same results to rounding, the same shapes and the same exception types."""

from __future__ import annotations

import pickle
import warnings
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import Slerp as SSlerp

from armillary import Rotation as AR
from armillary import Slerp as ASlerp
from armillary import batch as B
from armillary.cli_convert import SEQUENCES

QUATS = np.random.default_rng(0).normal(size=(20, 4)) * 3  # non-unit on purpose


def both(f: Callable[[Any], Any]) -> tuple[Any, Any]:
    return f(AR), f(SR)


def close(a: Any, s: Any, atol: float = 1e-12) -> None:
    a, s = np.asarray(a), np.asarray(s)
    assert a.shape == s.shape, (a.shape, s.shape)
    assert np.allclose(a, s, atol=atol, rtol=0, equal_nan=True), np.abs(a - s).max()


CALLS: list[tuple[str, Callable[[Any], Any]]] = [
    ("from_quat normalises", lambda R: R.from_quat(QUATS).as_quat()),
    ("single quat", lambda R: R.from_quat(QUATS[0]).as_quat()),
    ("empty stack", lambda R: R.from_quat(np.zeros((0, 4))).as_quat()),
    (
        "infinite quat",  # q / |q| as IEEE gives it: NaN where ±∞, 0 elsewhere
        lambda R: R.from_quat([[np.inf, 0, 0, 1], [0, -np.inf, np.inf, 0], [0, 0, 0, 1]]).as_quat(),
    ),
    (
        "infinite quat scalar first",
        lambda R: R.from_quat([1, np.inf, 0, 0], scalar_first=True).as_quat(),
    ),
    ("scalar_first", lambda R: R.from_quat(QUATS, scalar_first=True).as_quat(scalar_first=True)),
    ("canonical", lambda R: R.from_quat(QUATS).as_quat(canonical=True)),
    (
        "canonical ties",
        lambda R: R.from_quat([[0, 0, 0, -1.0], [0, -1, 0, 0], [0, 0, -1, 0]]).as_quat(
            canonical=True
        ),
    ),
    ("as_matrix", lambda R: R.from_quat(QUATS).as_matrix()),
    ("from_matrix", lambda R: R.from_matrix(R.from_quat(QUATS).as_matrix()).as_quat()),
    ("from_matrix ties", lambda R: R.from_matrix(np.diag([1.0, -1, -1])).as_quat()),
    (
        "from_matrix 90° ties",
        lambda R: R.from_matrix([[1, 0, 0], [0, 0, -1], [0, 1, 0.0]]).as_quat(),
    ),
    (
        "from_matrix non-orthogonal",
        lambda R: R.from_matrix([[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]).as_quat(),
    ),
    ("from_matrix scaled", lambda R: R.from_matrix(np.eye(3) * 2).as_quat()),
    ("rotvec", lambda R: R.from_quat(QUATS).as_rotvec()),
    (
        "rotvec degrees",
        lambda R: R.from_rotvec([[10.0, 20, 30], [0, 0, 0]], degrees=True).as_rotvec(degrees=True),
    ),
    ("from_rotvec", lambda R: R.from_rotvec(QUATS[:, :3]).as_quat()),
    ("euler XYZ", lambda R: R.from_quat(QUATS).as_euler("XYZ")),
    ("euler zxz degrees", lambda R: R.from_quat(QUATS).as_euler("zxz", degrees=True)),
    ("from_euler", lambda R: R.from_euler("ZYX", QUATS[:, :3]).as_quat()),
    ("from_euler 1 axis", lambda R: R.from_euler("x", 0.3).as_quat()),
    ("from_euler 1 axis list", lambda R: R.from_euler("y", [0.3]).as_quat()),
    ("from_euler 1 axis column", lambda R: R.from_euler("z", [[0.3], [0.4]]).as_quat()),
    (
        "from_euler 2 axes",
        lambda R: (
            R.from_euler("Xy", [0.3, 0.2]).as_quat()
            if False
            else R.from_euler("XY", [0.3, 0.2]).as_quat()
        ),
    ),
    ("from_euler 2 axes extrinsic", lambda R: R.from_euler("zx", [[0.3, 0.2], [1, 2]]).as_quat()),
    ("mrp", lambda R: R.from_quat(QUATS).as_mrp()),
    ("from_mrp", lambda R: R.from_mrp(QUATS[:, :3] / 4).as_quat()),
    ("apply", lambda R: R.from_quat(QUATS).apply([1.0, 2, 3])),
    ("apply many", lambda R: R.from_quat(QUATS).apply(QUATS[:, 1:])),
    ("apply single", lambda R: R.from_quat(QUATS[0]).apply([1.0, 2, 3])),
    ("apply single to many", lambda R: R.from_quat(QUATS[0]).apply(QUATS[:, 1:])),
    ("apply inverse", lambda R: R.from_quat(QUATS).apply(QUATS[:, 1:], inverse=True)),
    ("inv", lambda R: R.from_quat(QUATS).inv().as_quat()),
    ("mul", lambda R: (R.from_quat(QUATS) * R.from_quat(QUATS[::-1])).as_quat()),
    ("mul single", lambda R: (R.from_quat(QUATS[0]) * R.from_quat(QUATS)).as_quat()),
    ("pow", lambda R: (R.from_quat(QUATS) ** 2.5).as_quat()),
    ("pow 0 -1 1", lambda R: [(R.from_quat(QUATS) ** n).as_quat() for n in (0, -1, 1)]),
    ("magnitude", lambda R: R.from_quat(QUATS).magnitude()),
    ("magnitude single", lambda R: R.from_quat(QUATS[0]).magnitude()),
    ("mean", lambda R: R.from_quat(QUATS).mean().as_quat(canonical=True)),
    ("mean weights", lambda R: R.from_quat(QUATS).mean(np.arange(20.0)).as_quat(canonical=True)),
    ("approx_equal", lambda R: R.from_quat(QUATS).approx_equal(R.from_quat(QUATS * -2))),
    (
        "approx_equal degrees",
        lambda R: R.from_quat(QUATS).approx_equal(R.from_quat(QUATS[::-1]), atol=90, degrees=True),
    ),
    ("approx_equal single", lambda R: R.identity().approx_equal(R.identity())),
    ("approx_equal single vs 1", lambda R: R.identity().approx_equal(R.identity(1))),
    ("identity", lambda R: R.identity().as_quat()),
    ("identity num", lambda R: R.identity(3).as_quat()),
    ("identity shape", lambda R: R.identity(shape=(2, 3)).as_quat()),
    ("random", lambda R: R.random(5, rng=np.random.default_rng(7)).as_quat()),
    ("random single", lambda R: R.random(rng=np.random.default_rng(7)).as_quat()),
    (
        "concatenate",
        lambda R: R.concatenate([R.from_quat(QUATS[:3]), R.from_quat(QUATS[5])]).as_quat(),
    ),
    ("getitem", lambda R: R.from_quat(QUATS)[2].as_quat()),
    ("getitem slice", lambda R: R.from_quat(QUATS)[1:7:2].as_quat()),
    ("getitem mask", lambda R: R.from_quat(QUATS)[QUATS[:, 0] > 0].as_quat()),
    ("getitem ints", lambda R: R.from_quat(QUATS)[np.array([3, 1])].as_quat()),
    (
        "len single shape",
        lambda R: (
            len(R.from_quat(QUATS)),
            R.from_quat(QUATS[0]).single,
            R.from_quat(QUATS[:1]).single,
            R.from_quat(QUATS).shape,
        ),
    ),
    ("iter", lambda R: [r.as_quat() for r in R.from_quat(QUATS[:3])]),
    ("nd stack", lambda R: R.from_quat(QUATS.reshape(5, 4, 4)).as_euler("xyz")),
    (
        "align_vectors",
        lambda R: R.align_vectors(QUATS[:5, :3], R.from_quat(QUATS[0]).inv().apply(QUATS[:5, :3]))[
            0
        ].as_quat(canonical=True),
    ),
    ("align_vectors rssd", lambda R: R.align_vectors(QUATS[:5, :3], QUATS[5:10, :3])[1]),
    ("pickle", lambda R: pickle.loads(pickle.dumps(R.from_quat(QUATS))).as_quat()),
    ("repr", lambda R: repr(R.from_quat(QUATS[0]))),
]


@pytest.mark.parametrize(("name", "call"), CALLS, ids=[c[0] for c in CALLS])
def test_same_result_vs_scipy(name: str, call: Callable[[Any], Any]) -> None:
    a, s = both(call)
    if isinstance(a, str):
        assert a == s
    elif isinstance(a, tuple):
        assert a == s
    elif isinstance(a, list):
        assert len(a) == len(s)
        for x, y in zip(a, s):
            close(x, y)
    else:
        close(a, s)
        assert type(a) is type(s) or isinstance(a, np.ndarray)


def test_euler_gimbal_lock_same_rotation_vs_scipy() -> None:
    # At and near (1e-7 rad) the lock scipy sets the third angle to 0, with a warning;
    # armillary's Rotation gives the same angles and warning.
    ang = np.array([[0.3, np.pi / 2, 0.2], [0.3, np.pi / 2 - 1e-9, 0.2]])
    a = AR.from_euler("xyz", ang)
    with pytest.warns(UserWarning):
        s_ang = SR.from_euler("xyz", ang).as_euler("xyz")
    with pytest.warns(UserWarning, match="Gimbal lock detected"):
        a_ang = a.as_euler("xyz")
    close(a_ang, s_ang, atol=1e-12)
    # the batch function keeps the accurate decomposition near (not at) the lock (each
    # angle there is ill-conditioned, ε / 1e-9; scipy's first angle would be 0.5)
    close(B.quat_to_euler(a.as_quat()[1], "xyz"), ang[1], atol=1e-6)


@pytest.mark.parametrize("seq", [s for s in SEQUENCES if s != "unity"])
@pytest.mark.parametrize("degrees", [False, True])
def test_euler_near_gimbal_lock_equals_scipy(seq: str, degrees: bool) -> None:
    rng = np.random.default_rng(len(seq) + sum(map(ord, seq)))
    proper = seq[0].lower() == seq[2].lower()
    locks = [0.0, np.pi] if proper else [-np.pi / 2, np.pi / 2]
    lo, hi = (0.0, np.pi) if proper else (-np.pi / 2, np.pi / 2)
    rows = [
        [rng.uniform(-3, 3), m, rng.uniform(-3, 3)]
        for lock in locks
        for d in (0.0, 1e-12, 1e-9, 3e-8, 9e-8, 2e-7, 1e-6)
        for m in (lock - d, lock + d)
        if lo <= m <= hi
    ]
    q = SR.from_euler(seq, rows).as_quat()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        want = SR.from_quat(q).as_euler(seq, degrees)
        got = AR.from_quat(q).as_euler(seq, degrees)
    full = 360.0 if degrees else 2 * np.pi
    d = np.abs(got - want)
    assert np.minimum(d, full - d).max() < (1e-11 if degrees else 1e-13)


ERRORS: list[tuple[str, Callable[[Any], Any]]] = [
    ("zero quat", lambda R: R.from_quat([0.0, 0, 0, 0])),
    ("zero quat in stack", lambda R: R.from_quat([[0.0, 0, 0, 1], [0, 0, 0, 0]])),
    ("nan quat", lambda R: R.from_quat([np.nan, 0, 0, 1])),
    ("quat shape", lambda R: R.from_quat([1.0, 2, 3])),
    ("string quat", lambda R: R.from_quat(np.array(["a", "b", "c", "d"]))),
    ("object quat", lambda R: R.from_quat(np.array([0.0, 0, 0, 1], dtype=object))),
    ("object quat constructor", lambda R: R(np.array([[0.0, 0, 0, 1]], dtype=object))),
    ("reflection", lambda R: R.from_matrix(np.diag([1.0, 1, -1]))),
    ("rotvec shape", lambda R: R.from_rotvec([1.0, 2])),
    ("euler mixed case", lambda R: R.from_euler("xyZ", [1.0, 2, 3])),
    ("euler repeated axis", lambda R: R.from_euler("xxz", [1.0, 2, 3])),
    ("euler angle count", lambda R: R.from_euler("xyz", [1.0, 2])),
    ("euler too long", lambda R: R.from_euler("xyzx", [1.0, 2, 3, 4])),
    ("as_euler 2 axes", lambda R: R.identity().as_euler("xy")),
    ("apply shape", lambda R: R.identity().apply([1.0, 2])),
    ("apply broadcast", lambda R: R.random(3, rng=np.random.default_rng(1)).apply(np.ones((2, 3)))),
    (
        "mul broadcast",
        lambda R: (
            R.random(3, rng=np.random.default_rng(1)) * R.random(2, rng=np.random.default_rng(1))
        ),
    ),
    ("len single", lambda R: len(R.identity())),
    ("getitem single", lambda R: R.identity()[0]),
    ("getitem out of range", lambda R: R.identity(3)[5]),
    ("iter single", lambda R: list(R.identity())),
    ("mul non-rotation", lambda R: R.identity() * 3),
    ("concatenate non-rotation", lambda R: R.concatenate([R.identity(), 1])),
    ("identity num and shape", lambda R: R.identity(2, shape=(2,))),
    ("mean empty", lambda R: R.identity(0).mean()),
    ("mean negative weights", lambda R: R.identity(3).mean([1.0, -1, 1])),
]


@pytest.mark.parametrize(("name", "call"), ERRORS, ids=[c[0] for c in ERRORS])
def test_same_exception_type_vs_scipy(name: str, call: Callable[[Any], Any]) -> None:
    with pytest.raises(Exception) as ea:
        call(AR)
    with pytest.raises(Exception) as es:
        call(SR)
    assert ea.type is es.type, (ea.value, es.value)
    if ea.type is ValueError and "string" not in name:
        assert str(ea.value).split(":")[0] == str(es.value).split(":")[0]


def test_slerp_vs_scipy() -> None:
    keys_q = np.random.default_rng(3).normal(size=(5, 4))
    times = [0.0, 1.0, 1.5, 3.0, 4.0]
    t = np.linspace(0, 4, 33)
    a = ASlerp(times, AR.from_quat(keys_q))(t)
    s = SSlerp(times, SR.from_quat(keys_q))(t)
    assert np.allclose(a.as_quat(canonical=True), s.as_quat(canonical=True), atol=1e-12)
    close(
        ASlerp(times, AR.from_quat(keys_q))(2.2).as_quat(canonical=True),
        SSlerp(times, SR.from_quat(keys_q))(2.2).as_quat(canonical=True),
    )
    assert ASlerp(times, AR.from_quat(keys_q))(2.2).single
    # scipy's public attributes
    a_s, s_s = ASlerp(times, AR.from_quat(keys_q)), SSlerp(times, SR.from_quat(keys_q))
    close(a_s.rotvecs, s_s.rotvecs)
    close(a_s.rotations.as_quat(), s_s.rotations.as_quat())
    close(a_s.timedelta, s_s.timedelta, 0)
    assert isinstance(a_s.rotations, AR)


def test_rotations_can_be_weakly_referenced_as_scipys() -> None:
    import weakref

    r = AR.random(3, rng=0)
    assert weakref.ref(r)() is r


@pytest.mark.parametrize(
    "call",
    [
        lambda S, R: S([0, 1], R.identity()),
        lambda S, R: S([0, 1, 2], R.identity(2)),
        lambda S, R: S([0, 0], R.identity(2)),
        lambda S, R: S([0, 1], [1, 2]),
        lambda S, R: S([0, 1], R.identity(2))(2.0),
        lambda S, R: S([0, 1], R.identity(2))([[0.5]]),
    ],
)
def test_slerp_errors_vs_scipy(call: Callable[[Any, Any], Any]) -> None:
    with pytest.raises(Exception) as ea:
        call(ASlerp, AR)
    with pytest.raises(Exception) as es:
        call(SSlerp, SR)
    assert ea.type is es.type


@pytest.mark.parametrize(
    "call",
    [
        lambda R: R.random(5, rng=3),  # through np.random.default_rng
        lambda R: R.random(5, random_state=3),  # legacy: RandomState(3)
        lambda R: R.random(5, 3),  # positional: legacy too
        lambda R: R.random(5, np.random.default_rng(11)),
        lambda R: R.random(5, np.random.RandomState(11)),
        lambda R: R.random(shape=(2, 3), random_state=4),
        lambda R: R.random(random_state=5),
    ],
)
def test_random_seeding_gives_scipys_numbers(call: Callable[[Any], Any]) -> None:
    # the same Gaussian draws; the normalisation may round differently (1 ulp)
    np.testing.assert_allclose(call(AR).as_quat(), call(SR).as_quat(), rtol=0, atol=4e-16)


def test_random_without_a_seed_uses_numpys_global_state_as_scipy() -> None:
    saved = np.random.get_state()  # noqa: NPY002  (the legacy global state is the subject)
    try:
        np.random.seed(7)  # noqa: NPY002
        a = AR.random(4).as_quat()
        np.random.seed(7)  # noqa: NPY002
        np.testing.assert_allclose(a, SR.random(4).as_quat(), rtol=0, atol=4e-16)
    finally:
        np.random.set_state(saved)  # noqa: NPY002
    with pytest.raises(TypeError, match="multiple values"):
        AR.random(3, 3, random_state=4)
    with pytest.raises(TypeError, match="multiple values"):
        AR.random(3, rng=3, random_state=4)
