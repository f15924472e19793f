"""``Rotation.align_vectors`` (sensitivity matrix, one infinite weight, one pair, degenerate
input) and ``Rotation.from_matrix`` (determinant check, orthogonalisation), both in Rust
(``armillary_core::batch::align``): known answers derived by hand, differential tests
against scipy 1.17 (``*_vs_scipy``), and bad input."""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation as SR

from armillary.scipy_transform import Rotation as AR

POORLY = "Optimal rotation is not uniquely or poorly defined"
X, Y, Z = np.eye(3)


def same_rot(a: Any, s: Any, atol: float = 1e-12) -> None:
    qa, qs = a.as_quat(canonical=True), s.as_quat(canonical=True)
    assert np.allclose(qa, qs, atol=atol, rtol=0), np.abs(qa - qs).max()


def scipy_quiet(*args: Any, **kw: Any) -> Any:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return SR.align_vectors(*args, **kw)


def warned(f: Any) -> bool:
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        f()
    return any(POORLY in str(x.message) for x in w)


# ------------------------------------------------------------------ known answers


def test_sensitivity_of_two_pairs_about_z_by_hand() -> None:
    # x → y, y → −x: B = Σ w a bᵀ = [[0, −w₂, 0], [w₁, 0, 0], [0, 0, 0]], singular values
    # (max w, min w, 0). Unit weights: ζ = (1+1)(1+0)(0+1) = 2, κ = 1, B Bᵀ = diag(1, 1, 0),
    # sensitivity = 1/2 · (I + diag(1, 1, 0)) = diag(1, 1, 0.5).
    a, b = [Y, -X], [X, Y]
    r, rssd, sens = AR.align_vectors(a, b, return_sensitivity=True)
    assert np.allclose(r.as_rotvec(), [0, 0, np.pi / 2], atol=1e-15, rtol=0)
    assert rssd < 1e-15 and isinstance(rssd, np.float64)
    assert sens.shape == (3, 3)
    assert np.allclose(sens, np.diag([1, 1, 0.5]), atol=1e-15, rtol=0)
    # weights (2, 3): s = (3, 2, 0), ζ = 5·2·3 = 30, κ = 6, mean w = 2.5, B Bᵀ = diag(9, 4, 0)
    _, _, sens = AR.align_vectors(a, b, weights=[2, 3], return_sensitivity=True)
    want = 2.5 / 30 * np.diag([6 + 9, 6 + 4, 6])
    assert np.allclose(sens, want, atol=1e-15, rtol=0)


def test_scipy_docstring_example() -> None:
    # scipy's own worked example: R = the cyclic permutation, the last two pairs off by 0.1
    a = [[0, 1, 0], [0, 1, 1], [0, 1, 1]]
    b = [[1, 0, 0], [1, 1.1, 0], [1, 0.9, 0]]
    r, rssd, sens = AR.align_vectors(a, b, return_sensitivity=True)
    assert np.allclose(r.as_matrix(), [[0, 0, 1], [1, 0, 0], [0, 1, 0]], atol=1e-14)
    assert abs(rssd - np.sqrt(0.02)) < 1e-15
    # (about 1e-14 from exact: the singular values come from eigenvalue differences)
    assert np.allclose(sens, [[0.2, 0, 0], [0, 1.5, 1], [0, 1, 1]], atol=5e-14, rtol=0)


def test_infinite_weight_aligns_the_primary_pair_exactly_by_hand() -> None:
    # primary x → y exactly; the secondary x + 2y must turn about y onto y + z: R is the
    # cyclic permutation (x → y → z → x), which leaves R b₂ = y + 2z, |R b₂ − a₂| = 1.
    a, b = [[0, 1, 0], [0, 1, 1]], [[1, 0, 0], [1, 2, 0]]
    r, rssd = AR.align_vectors(a, b, weights=[np.inf, 1])
    assert np.allclose(r.as_matrix(), [[0, 0, 1], [1, 0, 0], [0, 1, 0]], atol=1e-15)
    assert abs(rssd - 1.0) < 1e-15
    # the primary pair aligns in direction whatever its lengths, and does not count
    r, rssd = AR.align_vectors([[0, 3, 0], [0, 1, 1]], [[0.5, 0, 0], [1, 1, 0]], [np.inf, 2])
    assert np.allclose(r.apply([1, 0, 0]), [0, 1, 0], atol=1e-15)
    assert rssd < 1e-15
    # the infinite weight may be any row
    r2, _ = AR.align_vectors([[0, 1, 1], [0, 3, 0]], [[1, 1, 0], [0.5, 0, 0]], [2, np.inf])
    same_rot(r2, r, 1e-15)


def test_one_pair_is_the_shortest_arc_by_hand() -> None:
    r, rssd = AR.align_vectors([1, 0, 0], [0, 2, 0])
    assert np.allclose(r.as_rotvec(), [0, 0, -np.pi / 2], atol=1e-15)
    # R b = (2, 0, 0), a − R b = (−1, 0, 0): rssd = sqrt(w) · 1; an infinite weight: 0
    assert abs(rssd - 1.0) < 1e-15
    _, rssd = AR.align_vectors([1, 0, 0], [0, 2, 0], weights=[2.0])
    assert abs(rssd - np.sqrt(2)) < 1e-15
    _, rssd = AR.align_vectors([1, 0, 0], [0, 2, 0], weights=[np.inf])
    assert rssd == 0.0
    # opposite vectors: 180° about e_i × a, i the first smallest |a_i| (scipy's choice)
    r, _ = AR.align_vectors([1, 2, 3], [-1, -2, -3])
    axis = np.cross([1, 0, 0], [1, 2, 3]) / np.sqrt(13)
    assert np.allclose(r.as_quat(), [*axis, 0], atol=1e-15)
    r, _ = AR.align_vectors([0, 0, 1], [0, 0, -3])
    assert np.allclose(r.as_quat(), [0, -1, 0, 0], atol=1e-15)


# ------------------------------------------------------------------ differential


@settings(max_examples=80, deadline=None)
@given(st.integers(2, 10), st.integers(0, 10_000), st.booleans())
def test_sensitivity_vs_scipy(n: int, seed: int, weighted: bool) -> None:
    g = np.random.default_rng(seed)
    b = g.normal(size=(n, 3))
    a = SR.from_quat(g.normal(size=4)).apply(b) + 0.2 * g.normal(size=(n, 3))
    w = g.uniform(0.1, 3, n) if weighted else None
    ra, ea, sa = AR.align_vectors(a, b, w, return_sensitivity=True)
    rs, es, ss = scipy_quiet(a, b, w, return_sensitivity=True)
    same_rot(ra, rs, 1e-9)
    assert abs(ea - es) < 1e-9
    scale = np.abs(ss).max()
    assert np.allclose(sa, ss, atol=1e-9 * scale, rtol=0), np.abs(sa - ss).max() / scale


def test_near_infinite_weight_near_a_half_turn_vs_scipy() -> None:
    """A weight 1e10 against 1 (scipy's stand-in for an infinite one) within 1e-4 rad of a
    half turn: the SVD of B keeps the small pair's 1e-10 relative share (an eigen solver of
    the 4x4 q-method matrix lost it: 3e-6), so the fit equals the infinite weight's and
    scipy's to 1e-14."""
    rng = np.random.default_rng(0)
    small = SR.from_rotvec(SR.random(200, rng=rng).as_rotvec() * 1e-4)
    b = np.array([[-1.0, 0, 0], [0, 1, 0]])
    worst = 0.0
    for d in small:
        a = np.array([d.apply(X), Y])
        inf_fit, _ = AR.align_vectors(a, b, weights=[np.inf, 1])
        near, _ = AR.align_vectors(a, b, weights=[1e10, 1])
        ref, _ = SR.align_vectors(a, b, weights=[1e10, 1])
        worst = max(
            worst,
            np.abs(near.as_matrix() - inf_fit.as_matrix()).max(),
            np.abs(near.as_matrix() - ref.as_matrix()).max(),
        )
    assert worst < 1e-13, worst


@pytest.mark.parametrize("w0", [1e6, 1e10, 1e14])
def test_graded_weights_vs_scipy(w0: float) -> None:
    g = np.random.default_rng(int(w0) % 1000)
    for _ in range(50):
        r = SR.random(rng=g)
        b = np.concatenate([np.eye(3)[:1], g.normal(size=(3, 3))])
        a = r.apply(b) + 1e-3 * g.normal(size=b.shape)
        w = [w0, 1, 2, 3]
        same_rot(AR.align_vectors(a, b, w)[0], scipy_quiet(a, b, w)[0], 1e-11)


@settings(max_examples=80, deadline=None)
@given(st.integers(1, 8), st.integers(0, 10_000))
def test_infinite_weight_vs_scipy(n: int, seed: int) -> None:
    g = np.random.default_rng(seed)
    b = g.normal(size=(n, 3))
    a = SR.from_quat(g.normal(size=4)).apply(b) * g.uniform(0.5, 2, (n, 1))
    a += 0.3 * g.normal(size=(n, 3))
    w = g.uniform(0.1, 3, n)
    w[g.integers(n)] = np.inf
    ra, ea = AR.align_vectors(a, b, w)
    rs, es = SR.align_vectors(a, b, w)
    same_rot(ra, rs, 1e-10)
    assert abs(ea - es) < 1e-10
    k = int(np.argmax(np.isinf(w)))
    unit = lambda v: v / np.linalg.norm(v)  # noqa: E731
    assert np.allclose(unit(ra.apply(b[k])), unit(a[k]), atol=1e-14)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 10_000), st.sampled_from([None, 0.0, 0.5, 3.0, np.inf]))
def test_one_pair_vs_scipy(seed: int, weight: float | None) -> None:
    g = np.random.default_rng(seed)
    a, b = g.normal(size=3), g.normal(size=3)
    w = None if weight is None else [weight]
    ra, ea = AR.align_vectors(a, b, w)
    rs, es = SR.align_vectors(a, b, w)
    assert ra.single
    same_rot(ra, rs, 1e-13)
    assert abs(ea - es) < 1e-13
    # nearly opposite pairs (scipy's flip branch, within 1e-3 rad of a half turn)
    c = -a + 1e-5 * g.normal(size=3)
    same_rot(AR.align_vectors(a, c)[0], SR.align_vectors(a, c)[0], 1e-10)
    # exactly opposite: the same half turn; w is ±1e-16 and its sign is rounding (it
    # differs from scipy's in about 5% of cases), so compare up to sign
    qa, qs = AR.align_vectors(a, -a)[0].as_quat(), SR.align_vectors(a, -a)[0].as_quat()
    assert abs(abs(qa @ qs) - 1) < 1e-15 and abs(qa[3]) < 1e-15


def test_two_pairs_vs_scipy() -> None:
    g = np.random.default_rng(3)
    for _ in range(20):
        a, b = g.normal(size=(2, 3)), g.normal(size=(2, 3))
        ra, ea, sa = AR.align_vectors(a, b, return_sensitivity=True)
        rs, es, ss = SR.align_vectors(a, b, return_sensitivity=True)
        same_rot(ra, rs, 1e-10)
        assert abs(ea - es) < 1e-10
        assert np.allclose(sa, ss, rtol=1e-8, atol=1e-12)


DEGENERATE: list[tuple[str, Any, Any, Any]] = [
    ("parallel along x", [[1, 0, 0], [2, 0, 0]], [[1, 0, 0], [3, 0, 0]], None),
    ("parallel x to y", [[0, 1, 0], [0, -2, 0]], [[1, 0, 0], [-1, 0, 0]], [1, 2]),
    ("half-turn ambiguity", [X, Y, -Z], [X, Y, Z], None),
    ("all zero vectors", np.zeros((3, 3)), np.zeros((3, 3)), None),
    ("all zero weights", [Y, -X], [X, Y], [0, 0]),
    ("no vectors", np.zeros((0, 3)), np.zeros((0, 3)), None),
]


@pytest.mark.parametrize(("name", "a", "b", "w"), DEGENERATE, ids=[d[0] for d in DEGENERATE])
def test_degenerate_input_warns_as_scipy(name: str, a: Any, b: Any, w: Any) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # scipy: mean of no weights
        assert warned(lambda: AR.align_vectors(a, b, w)) == warned(
            lambda: SR.align_vectors(a, b, w)
        )
        warnings.simplefilter("ignore", UserWarning)  # (compared above)
        ra, ea, sa = AR.align_vectors(a, b, w, return_sensitivity=True)
        _, es, ss = scipy_quiet(a, b, w, return_sensitivity=True)
    # the rotation need not be scipy's (not unique), but it is optimal: the same rssd
    assert abs(ea - es) < 1e-7
    if len(a):
        assert abs(np.sqrt(np.sum((w if w is not None else 1) * np.sum(
            (np.asarray(a) - ra.apply(b)) ** 2, axis=1))) - ea) < 1e-14  # fmt: skip
    # where scipy's sensitivity is infinite or NaN (ζ = 0), so is ours, in the same places
    assert np.array_equal(np.isnan(sa), np.isnan(ss)), (sa, ss)
    assert np.array_equal(np.isinf(sa), np.isinf(ss)), (sa, ss)


def test_random_parallel_vectors_give_an_optimal_rotation() -> None:
    # Parallel vectors in general position: B is rank one only to rounding, and scipy's
    # warning rule (s₂ + s₃ < 1e-16 s₁) is then decided by rounding noise (the warnings may
    # differ; documented). The rotation must still take the direction of b onto that of a.
    g = np.random.default_rng(11)
    for _ in range(20):
        u, v = g.normal(size=3), g.normal(size=3)
        a, b = np.outer([1, 2.5, -1], u), np.outer([2, 0.5, -3], v)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            r, rssd = AR.align_vectors(a, b)
        d = r.apply(v)
        assert np.allclose(d / np.linalg.norm(d), u / np.linalg.norm(u), atol=1e-12)


ERRORS: list[tuple[str, Any]] = [
    ("sensitivity with one pair", lambda R: R.align_vectors(X, Y, return_sensitivity=True)),
    (
        "sensitivity with an infinite weight",
        lambda R: R.align_vectors([X, Y], [Y, X], [np.inf, 1], return_sensitivity=True),
    ),
    ("two infinite weights", lambda R: R.align_vectors([X, Y, Z], [X, Y, Z], [np.inf] * 2 + [1])),
    ("zero primary a", lambda R: R.align_vectors([[0, 0, 0], X], [X, Y], [np.inf, 1])),
    ("zero primary b", lambda R: R.align_vectors([X, Y], [X, [0, 0, 0]], [1, np.inf])),
    ("zero single pair", lambda R: R.align_vectors([0, 0, 0], X)),
    ("negative weight", lambda R: R.align_vectors([X, Y], [X, Y], [1, -1])),
    ("minus infinite weight", lambda R: R.align_vectors([X, Y], [X, Y], [1, -np.inf])),
    ("nan in a", lambda R: R.align_vectors([[np.nan, 0, 0], Y], [X, Y])),
    ("inf in b", lambda R: R.align_vectors([X, Y], [[np.inf, 0, 0], Y])),
    ("nan weight", lambda R: R.align_vectors([X, Y], [X, Y], [np.nan, 1])),
    ("weights 2-d", lambda R: R.align_vectors([X, Y], [X, Y], [[1, 1]])),
    ("weights length", lambda R: R.align_vectors([X, Y], [X, Y], [1, 1, 1])),
    ("shape a", lambda R: R.align_vectors([1, 2], [1, 2])),
    ("shapes differ", lambda R: R.align_vectors([X, Y], [X])),
    ("3-d input", lambda R: R.align_vectors(np.ones((2, 2, 3)), np.ones((2, 2, 3)))),
]


@pytest.mark.parametrize(("name", "call"), ERRORS, ids=[e[0] for e in ERRORS])
def test_align_errors_vs_scipy(name: str, call: Any) -> None:
    with pytest.raises(ValueError) as ea:
        call(AR)
    with pytest.raises(ValueError) as es:
        call(SR)
    assert ea.type is es.type, (ea.value, es.value)
    if ea.type is ValueError:  # scipy's messages (LinAlgError: ours names the argument)
        assert str(ea.value) == str(es.value)


def test_align_error_messages_name_the_argument() -> None:
    with pytest.raises(np.linalg.LinAlgError, match="`b`"):
        AR.align_vectors([X, Y], [[np.inf, 0, 0], Y])
    with pytest.raises(np.linalg.LinAlgError, match="`weights`"):
        AR.align_vectors([X, Y], [X, Y], [np.inf, np.nan])  # scipy: NaN, silently
    with pytest.raises(ValueError, match="`weights`"):
        AR.align_vectors(X, Y, [1.0, 2.0])  # scipy: a matmul shape error


# ------------------------------------------------------------------ from_matrix


def _rots(n: int, seed: int) -> np.ndarray:
    return SR.from_quat(np.random.default_rng(seed).normal(size=(n, 4))).as_matrix()


def test_from_matrix_nearest_rotation_by_hand() -> None:
    # R S with S symmetric positive definite: the polar factor is R
    r = _rots(1, 0)[0]
    s = np.array([[2.0, 0.3, 0.1], [0.3, 1.0, -0.2], [0.1, -0.2, 0.5]])
    got = AR.from_matrix(r @ s)
    assert np.allclose(got.as_matrix(), r, atol=1e-14)
    # a diagonal positive matrix: the identity
    assert np.array_equal(AR.from_matrix(np.diag([2.0, 3, 4])).as_quat(), [0, 0, 0, 1])


@pytest.mark.parametrize(
    ("name", "perturb"),
    [
        ("within scipy's tolerance (1e-14)", lambda m, g: m + 1e-14 * g.normal(size=m.shape)),
        ("nearly orthogonal (1e-9)", lambda m, g: m + 1e-9 * g.normal(size=m.shape)),
        ("scaled inside the diagonal rtol", lambda m, g: m * 1.000001),
        ("scaled", lambda m, g: m * g.uniform(0.1, 10, (len(m), 1, 1))),
        ("badly non-orthogonal", lambda m, g: m + 0.4 * g.normal(size=m.shape)),
        ("huge scale", lambda m, g: m * 1e100),
        ("det overflows", lambda m, g: m * 1e120),
        ("tiny scale", lambda m, g: m * 1e-100),
    ],
)
def test_from_matrix_vs_scipy(name: str, perturb: Any) -> None:
    g = np.random.default_rng(7)
    m = perturb(_rots(200, 1), g)
    with np.errstate(over="ignore"):  # det overflows to inf (> 0) for the 1e120 scale
        m = m[np.linalg.det(m) > 0]
        a, s = AR.from_matrix(m).as_quat(), SR.from_matrix(m).as_quat()
    # the same quaternion (sign included) to rounding; the polar factor of an
    # ill-conditioned matrix is only as accurate as its condition allows
    cond = np.linalg.cond(m)
    err = np.abs(a - s).max(axis=1)
    assert np.all(err <= 1e-15 * np.maximum(cond, 1) * 8), (err.max(), cond[np.argmax(err)])
    # single matrix and an N-d stack keep their shapes
    assert AR.from_matrix(m[0]).as_quat().shape == (4,)
    assert np.allclose(AR.from_matrix(m[:6].reshape(2, 3, 3, 3)).as_quat().reshape(6, 4), a[:6])


@pytest.mark.parametrize(
    "m",
    [
        np.diag([1.0, -1, 1]),
        np.zeros((3, 3)),
        np.arange(1.0, 10).reshape(3, 3),
        np.diag([1.0, 1, 0]),
        np.stack([np.eye(3), np.eye(3), -np.eye(3), np.diag([1.0, 1, -1])]),
        np.stack([np.stack([np.eye(3), np.eye(3)]), np.stack([np.eye(3), -np.eye(3)])]),
    ],
    ids=["reflection", "zero", "singular", "rank 2", "stack", "2-d stack"],
)
def test_from_matrix_non_positive_determinant_message_as_scipy(m: np.ndarray) -> None:
    with pytest.raises(ValueError) as ea:
        AR.from_matrix(m)
    with pytest.raises(ValueError) as es:
        SR.from_matrix(m)
    assert str(ea.value) == str(es.value)


def test_from_matrix_non_finite_and_assume_valid() -> None:
    m = np.stack([np.eye(3), np.full((3, 3), np.nan)])
    with pytest.raises(np.linalg.LinAlgError, match="flat index 1"):
        AR.from_matrix(m)
    with pytest.raises(np.linalg.LinAlgError), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        SR.from_matrix(m)  # (scipy: "SVD did not converge")
    with pytest.raises(np.linalg.LinAlgError):
        AR.from_matrix(np.diag([np.inf, 1, 1]))  # (scipy's SVD does not return)
    # assume_valid: no checks, as scipy (NaN in, NaN out; a scaled matrix normalised)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        s = SR.from_matrix(m, assume_valid=True).as_quat()
    a = AR.from_matrix(m, assume_valid=True).as_quat()
    assert np.array_equal(np.isnan(a), np.isnan(s))
    m2 = 2 * _rots(5, 4)
    assert np.allclose(
        AR.from_matrix(m2, assume_valid=True).as_quat(),
        SR.from_matrix(m2, assume_valid=True).as_quat(),
        atol=1e-15,
    )
    # empty stack
    assert AR.from_matrix(np.zeros((0, 3, 3))).as_quat().shape == (0, 4)


def test_the_fit_kernels_return_named_results():
    from armillary import _core

    a = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
    b = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    fit = _core.align_vectors(a, b, np.array([2.0, 3.0]))
    h = np.sqrt(0.5)
    assert np.allclose(np.abs(fit.quat), [0, 0, h, h]) and fit.rssd < 1e-15
    assert not fit.poorly_defined and fit.sensitivity.shape == (3, 3)
    assert np.allclose(np.diag(fit.sensitivity), [1.25, 2.5 / 3, 0.5])
    fit = _core.align_vectors_primary(a, b, np.array([np.inf, 1.0]), 0)
    assert fit.sensitivity is None and not fit.poorly_defined
    with pytest.raises(ValueError, match="primary"):
        _core.align_vectors_primary(a, b, np.array([1.0]), 5)
