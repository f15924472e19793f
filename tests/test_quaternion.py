"""Quaternion: Unity semantics (docs/unity-semantics.md §2), the lecture's algebra,
properties, scipy, bad input."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation, Slerp

from armillary import Quaternion, Vector3
from conftest import check_unity_spellings, close, same_rotation, unit_quats, vec3s

Q, V = Quaternion, Vector3
I = Q.identity  # noqa: E741
RY90 = Q.euler(0, 90, 0)
S = math.sqrt(0.5)


# ---------------------------------------------------------------- construction, layout


def test_golden_layout_and_identity():
    q = Q(1, 2, 3, 4)
    assert (q.x, q.y, q.z, q.w) == (1, 2, 3, 4)
    assert list(q) == [1, 2, 3, 4] and q[3] == 4
    assert I.equals((0, 0, 0, 1))
    with pytest.raises(IndexError):
        q[4]


def test_golden_product_order():
    a = RY90 * Q.euler(90, 0, 0)
    b = Q.euler(90, 0, 0) * RY90
    assert a.approx_equal((0.5, 0.5, -0.5, 0.5), atol=1e-12)
    assert b.approx_equal((0.5, 0.5, 0.5, 0.5), atol=1e-12)
    assert a.euler_angles.approx_equal((90, 90, 0), atol=1e-9)
    assert b.euler_angles.approx_equal((0, 90, 90), atol=1e-9)
    assert (a * V.forward).approx_equal((0, -1, 0), atol=1e-12)
    assert (b * V.forward).approx_equal((1, 0, 0), atol=1e-12)


def test_golden_rotate_vector_table():
    # docs/unity-semantics.md §1.2: the sign of positive rotations in Unity's left-handed frame
    assert (RY90 * V.right).approx_equal((0, 0, -1), atol=1e-12)
    assert (RY90 * V.forward).approx_equal((1, 0, 0), atol=1e-12)
    assert (Q.euler(90, 0, 0) * V.forward).approx_equal((0, -1, 0), atol=1e-12)
    assert (Q.euler(90, 0, 0) * V.up).approx_equal((0, 0, 1), atol=1e-12)
    assert (Q.euler(0, 0, 90) * V.right).approx_equal((0, 1, 0), atol=1e-12)
    assert (Q.euler(0, 0, 90) * V.up).approx_equal((-1, 0, 0), atol=1e-12)
    assert (Q.angle_axis(120, (1, 1, 1)) * V.right).approx_equal((0, 1, 0), atol=1e-12)
    # non-unit quaternions are not normalised (docs/unity-semantics.md §2.3)
    assert (Q(0, math.sqrt(2), 0, math.sqrt(2)) * V.right).approx_equal((-3, 0, -4), atol=1e-12)
    assert (Q(0, 0, 0, 2) * V.right).approx_equal((1, 0, 0))
    assert (Q(0, 0, 0, 0) * V(1, 2, 3)).approx_equal((1, 2, 3))


def test_golden_equality_semantics():
    assert Q.euler(0, 0.1, 0) == I
    assert Q.euler(0, 0.2, 0) != I
    q = Q.euler(10, 20, 30)
    assert not (q == -q)
    assert Q(0, 0, 0, 2) == I
    assert not (Q(0, 0, 0, 0) == I)
    assert q.approx_equal(-q, rotation=True) and not q.approx_equal(-q)


def test_golden_dot_and_angle():
    assert Q.dot(I, RY90) == pytest.approx(0.707107, abs=1e-6)
    assert Q.angle(I, RY90) == pytest.approx(90)
    assert Q.angle(I, Q.euler(0, 270, 0)) == pytest.approx(90)
    q = Q.euler(10, 20, 30)
    assert Q.angle(q, -q) == 0
    assert Q.angle(I, Q.euler(0, 0.1, 0)) == 0
    assert Q.angle(I, Q.euler(0, 0.2, 0)) == pytest.approx(0.2, abs=0.01)
    assert Q.angle(I, q) == pytest.approx(35.81710, abs=1e-4)


def test_golden_angle_axis():
    assert Q.angle_axis(90, V.up).approx_equal((0, S, 0, S), atol=1e-12)
    assert Q.angle_axis(-90, V.right).approx_equal((-S, 0, 0, S), atol=1e-12)
    assert Q.angle_axis(120, (1, 1, 1)).approx_equal((0.5, 0.5, 0.5, 0.5), atol=1e-12)


def test_model_angle_axis_edges():
    assert Q.angle_axis(450, V.up).approx_equal((0, -S, 0, -S), atol=1e-12)
    assert Q.angle_axis(90, (0, 2, 0)).approx_equal(Q.angle_axis(90, V.up), atol=1e-15)
    assert Q.angle_axis(90, V.zero).equals(I)


def test_to_angle_axis():
    a, axis = RY90.to_angle_axis()
    assert a == pytest.approx(90) and axis.approx_equal((0, 1, 0))
    a, axis = Q(0, S, 0, -S).to_angle_axis()  # M: raw Euler(0,270,0)
    assert a == pytest.approx(270) and axis.approx_equal((0, 1, 0))
    a, axis = Q.angle_axis(120, (1, 1, 1)).to_angle_axis()
    assert a == pytest.approx(120) and axis.approx_equal((1 / math.sqrt(3),) * 3)
    a, axis = I.to_angle_axis()
    assert a == 0


@pytest.mark.parametrize(
    ("euler", "want"),
    [
        ((30, 60, 45), (0.391904, 0.360423, 0.200562, 0.822363)),
        ((30, 45, 60), (0.3919038, 0.2005621, 0.3604234, 0.8223632)),
        ((-50, 28, 39), (-0.3133549, 0.3435619, 0.3899215, 0.7948176)),
        ((0, 90, 0), (0, S, 0, S)),
        ((90, 0, 0), (S, 0, 0, S)),
        ((180, 0, 0), (1, 0, 0, 0)),
        ((45, 90, 0), (0.270598, 0.653281, -0.270598, 0.653281)),
        ((0, 270, 0), (0, S, 0, -S)),
        ((370, -20, 725), (-0.078204, 0.176567, -0.057913, -0.979466)),
    ],
)
def test_golden_euler(euler, want):
    assert Q.euler(*euler).approx_equal(want, atol=1e-6)
    assert Q.euler(V(*euler)).equals(Q.euler(*euler))


def test_golden_euler_composition_and_matrix():
    x, y, z = 10.0, 20.0, 30.0
    assert Q.euler(x, y, z).approx_equal(
        Q.euler(0, y, 0) * Q.euler(x, 0, 0) * Q.euler(0, 0, z), atol=1e-15
    )
    q = Q.euler(10, 20, 30)
    m = np.array([q * V.right, q * V.up, q * V.forward]).T  # columns = images of the axes
    want = [
        [0.84349, -0.41841, 0.33682],
        [0.49240, 0.85287, -0.17365],
        [-0.21461, 0.31232, 0.92542],
    ]
    assert close(m, want, atol=1e-5)


@pytest.mark.parametrize(
    ("euler", "want"),
    [
        ((30, 60, 45), (30, 60, 45)),
        ((-10, 0, 0), (350, 0, 0)),
        ((0, -90, 0), (0, 270, 0)),
        ((180, 0, 0), (0, 180, 180)),
        ((100, 0, 0), (80, 180, 180)),
        ((45, 180, 0), (45, 180, 0)),
        ((370, -20, 725), (10, 340, 5)),
        ((-0.003, 0, 0), (-0.003, 0, 0)),
        ((0, 359.999, 0), (0, -0.001, 0)),
    ],
)
def test_golden_euler_angles(euler, want):
    assert Q.euler(*euler).euler_angles.approx_equal(want, atol=1e-7)


def test_model_euler_angles_gimbal():
    # docs/unity-semantics.md §2.10 model: at x = ±90 the z angle is 0 and y takes the rest
    assert Q.euler(90, 0, 30).euler_angles.approx_equal((90, 330, 0), atol=1e-7)
    assert Q.euler(-90, 0, 30).euler_angles.approx_equal((270, 30, 0), atol=1e-7)
    assert Q.look_rotation(V(1, 2, 3).normalized).euler_angles.approx_equal(
        (327.6885, 18.4349, 0), atol=1e-4
    )


@given(st.tuples(*[st.floats(-720, 720, allow_nan=False)] * 3))
def test_euler_angles_round_trip_property(e):
    q = Q.euler(*e)
    assert Q.angle(Q.euler(q.euler_angles), q) < 1e-3
    ea = q.euler_angles
    for c in ea:
        assert -0.0057296 <= c <= 359.99427


# ---------------------------------------------------------------- look / from-to


@pytest.mark.parametrize(
    ("args", "want"),
    [
        (((1, 0, 0),), (0, S, 0, S)),
        (((1, 0, 1),), (0, 0.382683, 0, 0.923880)),
        (((0, 0, -1),), (0, 1, 0, 0)),
        (((1, 2, 3),), (-0.274657, 0.153857, 0.044571, 0.948106)),
        (((0, 0, 1), (1, 1, 0)), (0, 0, -0.382683, 0.923880)),
        (((0, 1, 0),), (-S, 0, 0, S)),
        (((0, -5, 0),), (S, 0, 0, S)),
        (((0, 0, 1), (0, 0, 0)), (0, 0, 0, 1)),
        (((0, 0, 0),), (0, 0, 0, 1)),
        (
            ((-3.2, 2.3, -1.3), V(1, -3.2, -1.5).normalized),
            (0.805418, 0.089103, -0.435327, -0.392240),
        ),
    ],
)
def test_golden_look_rotation(args, want):
    assert same_rotation(Q.look_rotation(*args), want, atol=1e-6)


def test_golden_from_to_rotation():
    assert Q.from_to_rotation(V.right, V.up).approx_equal((0, 0, S, S), atol=1e-12)
    assert Q.from_to_rotation(V.forward, V.up).approx_equal((-S, 0, 0, S), atol=1e-12)
    assert Q.from_to_rotation((2, 0, 0), (0, 0, 3)).approx_equal((0, -S, 0, S), atol=1e-12)
    assert Q.from_to_rotation(V.up, (1, 1, 0)).approx_equal((0, 0, -0.382683, 0.923880), atol=1e-6)


@pytest.mark.parametrize("v", [V.right, V.up, V.forward, V(1, 2, 3).normalized])
def test_model_from_to_opposite(v):
    q = Q.from_to_rotation(v, -v)
    assert (q * v).approx_equal(-v, atol=1e-12)
    assert Q.angle(q, I) == pytest.approx(180)
    a, axis = q.to_angle_axis()
    assert abs(axis.dot(v)) < 1e-12
    assert Q.from_to_rotation(V.zero, V.up).equals(I)


@given(vec3s, vec3s)
def test_from_to_maps_direction_property(a, b):
    a, b = V(*a), V(*b)
    if a.magnitude < 1e-3 or b.magnitude < 1e-3:
        return
    q = Q.from_to_rotation(a, b)
    assert (q * a.normalized).approx_equal(b.normalized, atol=1e-9)
    assert abs(q.norm() - 1) < 1e-12


@given(vec3s, vec3s)
def test_look_rotation_frame_property(f, u):
    f, u = V(*f), V(*u)
    if (
        f.magnitude < 1e-3
        or u.magnitude < 1e-3
        or f.cross(u).magnitude < 1e-3 * f.magnitude * u.magnitude
    ):
        return
    q = Q.look_rotation(f, u)
    assert (q * V.forward).approx_equal(f.normalized, atol=1e-9)
    assert (q * V.up).dot(u) > 0  # up lies on the side of `upwards`
    assert abs((q * V.right).dot(u)) < 1e-9 * u.magnitude


# ---------------------------------------------------------------- interpolation


def test_golden_slerp_lerp():
    assert Q.slerp(I, RY90, 0.5).approx_equal((0, 0.382683, 0, 0.923880), atol=1e-6)
    assert Q.slerp(I, RY90, 0.25).approx_equal((0, 0.195090, 0, 0.980785), atol=1e-6)
    assert Q.slerp(I, RY90, 2).approx_equal(RY90, atol=1e-12)
    assert Q.slerp(I, RY90, -1).approx_equal(I, atol=1e-12)
    assert Q.slerp_unclamped(I, RY90, 2).approx_equal((0, 1, 0, 0), atol=1e-12)
    assert Q.slerp_unclamped(I, RY90, -1).approx_equal((0, -S, 0, S), atol=1e-12)
    half = Q.slerp(I, Q.euler(0, 270, 0), 0.5)
    assert half.approx_equal((0, -0.382683, 0, 0.923880), atol=1e-6)
    assert half.euler_angles.approx_equal((0, 315, 0), atol=1e-6)
    assert Q.lerp(I, RY90, 0.5).approx_equal((0, 0.382683, 0, 0.923880), atol=1e-6)
    assert Q.lerp(I, RY90, 0.25).approx_equal((0, 0.187366, 0, 0.982290), atol=1e-6)
    assert Q.lerp(I, Q.euler(0, 270, 0), 0.5).approx_equal((0, -0.382683, 0, 0.923880), atol=1e-6)
    assert Q.lerp_unclamped(I, RY90, 2).approx_equal((0, 0.959683, 0, 0.281085), atol=1e-6)


def test_golden_unity_mathematics_slerp_vectors():
    q0 = Q(0.3270836, 0.8449658, -0.1090279, 0.4088545)
    q1 = Q(-0.05623216, 0.731018, -0.6747859, -0.08434824)
    assert Q.slerp_unclamped(q0, q1, 0.3).approx_equal(
        (0.2261014, 0.8806396, -0.3100654, 0.2778693), atol=1e-6
    )
    assert Q.slerp_unclamped(q0, q1, -4.3).approx_equal(
        (-0.4676181, -0.5321988, -0.3789966, -0.5953646), atol=2e-6
    )
    assert Q.slerp_unclamped(q0, q1, 5.1).approx_equal(
        (0.2596942, -0.4369303, 0.7902023, 0.34239), atol=2e-6
    )


def test_golden_rotate_towards():
    assert Q.rotate_towards(I, RY90, 30).approx_equal((0, 0.258819, 0, 0.965926), atol=1e-6)
    assert Q.rotate_towards(I, RY90, 200).approx_equal(RY90, atol=1e-12)
    r = Q.rotate_towards(I, RY90, -30)
    assert r.approx_equal((0, -0.258819, 0, 0.965926), atol=1e-6)
    assert r.euler_angles.approx_equal((0, 330, 0), atol=1e-6)
    assert same_rotation(Q.rotate_towards(I, Q.euler(0, 270, 0), 200), (0, -S, 0, S), atol=1e-12)
    near = Q.euler(0, 0.1, 0)
    assert Q.rotate_towards(I, near, 0.01).equals(near)  # Angle snaps to 0: returns `to`


def test_slerp_near_parallel_is_accurate():
    a = Q.angle_axis(10, V.up)
    b = Q.angle_axis(10 + 1e-9, V.up)
    m = Q.slerp(a, b, 0.5)
    assert same_rotation(m, Q.angle_axis(10 + 0.5e-9, V.up), atol=1e-15)
    assert abs(m.norm() - 1) < 1e-15


@given(unit_quats(), unit_quats(), st.floats(0, 1))
def test_slerp_vs_scipy(p, q, t):
    if abs(p.dot(q)) > 1 - 1e-12 or abs(p.dot(q)) < 1e-9:
        return  # identical, or 180° apart where "the short way" is either way
    # scipy's Slerp also takes the short way (it interpolates the relative rotation's rotvec)
    want = Slerp([0, 1], Rotation.from_quat([list(p), list(q)]))([t]).as_quat()[0]
    got = Q.slerp(p, q, t)
    assert same_rotation(got, want, atol=1e-9)
    # constant angular speed: angle(p, slerp(t)) = t · angle(p, q)
    ang = lambda a, b: 2 * math.degrees(math.acos(min(1.0, abs(a.dot(b)))))  # noqa: E731
    assert ang(p, got) == pytest.approx(t * ang(p, q), abs=2e-5)


# ---------------------------------------------------------------- the lecture's algebra


def test_lecture_hamilton_units():
    i, j, k = Q(1, 0, 0, 0), Q(0, 1, 0, 0), Q(0, 0, 1, 0)
    m1 = Q(0, 0, 0, -1)
    for a in (i * i, j * j, k * k, i * j * k):
        assert a.equals(m1)
    assert (i * j).equals(k) and (j * k).equals(i) and (k * i).equals(j)
    assert (j * i).equals(-k) and (k * j).equals(-i) and (i * k).equals(-j)


def test_lecture_basic_math():
    p, q = Q(1, 2, 3, 4), Q(-1, 0.5, 2, 1)
    assert (-p).equals((-1, -2, -3, -4))
    assert (p + q).equals((0, 2.5, 5, 5))
    assert (p - q).equals((2, 1.5, 1, 3))
    assert (
        (2 * p).equals((2, 4, 6, 8))
        and (p * 2).equals((2, 4, 6, 8))
        and (p / 2).equals((0.5, 1, 1.5, 2))
    )
    assert p.norm() == pytest.approx(math.sqrt(30)) and abs(p) == pytest.approx(math.sqrt(30))
    assert p.conjugate().equals((-1, -2, -3, 4))
    assert (p * p.reciprocal()).approx_equal(I, atol=1e-15)
    assert (p.reciprocal() * p).approx_equal(I, atol=1e-15)
    # Unity's Inverse is the conjugate (docs/unity-semantics.md §2.16 model); equal to the
    # reciprocal for unit q
    q10 = Q.euler(10, 20, 30)
    assert Q.inverse(q10).approx_equal((-0.127679, -0.144878, -0.239298, 0.951549), atol=1e-6)
    assert Q.inverse(q10).approx_equal(q10.reciprocal(), atol=1e-15)
    assert (q10 * Q.inverse(q10)).approx_equal(I, atol=1e-15)


def test_lecture_product_formula():
    # qq' = ⟨s v' + s' v + v × v', s s' − v·v'⟩ — note the lecture prints v' × v; Hamilton is v × v'
    p, q = Q(0.1, -0.2, 0.3, 0.9), Q(-0.4, 0.5, 0.2, 0.7)
    v, s, v2, s2 = np.array([0.1, -0.2, 0.3]), 0.9, np.array([-0.4, 0.5, 0.2]), 0.7
    want = np.append(s * v2 + s2 * v + np.cross(v, v2), s * s2 - v @ v2)
    assert close(p * q, want, atol=1e-15)


def test_exp_log_pow():
    # exp(⟨a θ, 0⟩) = ⟨a sin θ, cos θ⟩ (lecture)
    theta, a = 0.7, V(1, 2, 2).normalized
    e = Q(*(a * theta), 0).exp()
    assert e.approx_equal((*(a * math.sin(theta)), math.cos(theta)), atol=1e-15)
    assert e.log().approx_equal((*(a * theta), 0), atol=1e-15)
    q = Q.euler(10, 20, 30)
    assert q.pow(0.5).pow(2).approx_equal(q, atol=1e-14)
    assert same_rotation(q.pow(0.5), Q.slerp(I, q, 0.5), atol=1e-14)
    assert Q(0, 0, 0, -1).log().approx_equal((math.pi, 0, 0, 0), atol=1e-15)
    with pytest.raises(ValueError, match="zero quaternion"):
        Q(0, 0, 0, 0).log()


@given(unit_quats(), unit_quats(), unit_quats())
def test_group_laws_property(a, b, c):
    assert close((a * b) * c, a * (b * c), atol=1e-12)
    assert abs((a * b).norm() - 1) < 1e-12  # unit · unit is unit
    assert close(a * I, a, atol=0) and close(I * a, a, atol=0)
    assert close(a * a.inverse(), I, atol=1e-12)
    v = V(0.3, -1.2, 2.0)
    assert close((a * b) * v, a * (b * v), atol=1e-12)  # b applies first
    assert close((-a) * v, a * v, atol=1e-12)  # double cover
    assert abs((a * v).magnitude - v.magnitude) < 1e-12


@given(unit_quats(), vec3s)
def test_rotate_vs_scipy(q, v):
    want = Rotation.from_quat(list(q)).apply(v)
    assert close(q * V(*v), want, atol=1e-9 * (1 + np.linalg.norm(v)))


@given(unit_quats(), unit_quats())
def test_product_vs_scipy(p, q):
    want = (Rotation.from_quat(list(p)) * Rotation.from_quat(list(q))).as_quat()
    assert same_rotation(p * q, want, atol=1e-12)


@given(st.floats(-720, 720, allow_nan=False), vec3s)
def test_angle_axis_vs_scipy(angle, axis):
    n = np.linalg.norm(axis)
    if n < 1e-3:
        return
    want = Rotation.from_rotvec(np.radians(angle) * np.array(axis) / n).as_quat()
    assert same_rotation(Q.angle_axis(angle, axis), want, atol=1e-12)


@given(st.tuples(*[st.floats(-720, 720, allow_nan=False)] * 3))
def test_euler_vs_scipy(e):
    x, y, z = e
    want = Rotation.from_euler("zxy", [z, x, y], degrees=True).as_quat()
    assert same_rotation(Q.euler(x, y, z), want, atol=1e-12)


# ---------------------------------------------------------------- interop and bad input


def test_numpy_pickle_repr():
    q = Q.euler(10, 20, 30)
    assert np.asarray(q).shape == (4,)
    assert Q(*np.asarray(q)).equals(q)
    assert pickle.loads(pickle.dumps(q)).equals(q)
    assert repr(Q(0, 0, 0, 1)) == "Quaternion(0.0, 0.0, 0.0, 1.0)"


def test_normalize():
    assert Q(1, 2, 3, 4).normalized.approx_equal(
        (0.182574, 0.365148, 0.547723, 0.730297), atol=1e-6
    )
    assert Q(0, 0, 0, 0).normalized.equals(I)
    assert Q.normalize(Q(0, 0, 0, 2)).equals(I)


def test_bad_input():
    with pytest.raises(ValueError, match="Quaternion: w is NaN"):
        Q(0, 0, 0, math.nan)
    with pytest.raises(TypeError):
        Q(0, 0, 0)  # type: ignore[call-arg]
    with pytest.raises(ValueError, match="axis must be finite"):
        Q.angle_axis(10, (math.inf, 0, 0))
    with pytest.raises(ValueError, match="angle must be finite"):
        Q.angle_axis(math.nan, V.up)
    with pytest.raises(ValueError, match="euler angles must be finite"):
        Q.euler(math.inf, 0, 0)
    with pytest.raises(TypeError, match="forward must be a Vector3"):
        Q.look_rotation("up")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="b must have exactly 4"):
        Q.slerp(I, (0, 0, 1), 0.5)
    with pytest.raises(TypeError):
        I * "x"  # type: ignore[operator]
    with pytest.raises(ValueError, match="zero quaternion has no inverse"):
        Q(0, 0, 0, 0).reciprocal()


@pytest.mark.parametrize("eps", [1e-4, 1e-8, 3.4e-8, 1e-12, 1e-15])
def test_from_to_nearly_opposite_is_accurate(eps):
    # 1 + a·b cancels near 180°; armillary uses atan2(|a × b|, a · b) instead
    a = V(1, 0, eps).normalized
    q = Q.from_to_rotation(a, V.left)
    assert (q * a).approx_equal(V.left, atol=1e-15)
    assert (Q.from_to_rotation(V.left, a) * V.left).approx_equal(a, atol=1e-15)


# ---------------------------------------------------------------- Python conveniences


def test_format_applies_the_spec_to_each_component():
    q = Q.euler(0, 90, 0)
    assert f"{q:.3f}" == "Quaternion(0.000, 0.707, 0.000, 0.707)"
    assert f"{I:>5.1f}" == "Quaternion(  0.0,   0.0,   0.0,   1.0)"
    assert f"{q}" == format(q, "") == str(q) == repr(q)
    with pytest.raises(ValueError, match="Unknown format code"):
        format(q, "x")


def test_sequences_as_vector_and_quaternion_operands():
    assert type(RY90 * (0, 0, 1)) is V
    assert (RY90 * (0, 0, 1)).equals(RY90 * V.forward)
    assert (RY90 * [0, 0, 1]).approx_equal((1, 0, 0), atol=1e-15)
    p = Q.euler(10, 20, 30)
    assert type(RY90 * tuple(p)) is Q and (RY90 * tuple(p)).equals(RY90 * p)
    assert (list(p) * RY90).equals(p * RY90) and type(list(p) * RY90) is Q
    assert (RY90 + (0, 0, 0, 1)).equals((RY90.x, RY90.y, RY90.z, RY90.w + 1))
    assert ((0, 0, 0, 1) + RY90).equals(RY90 + I)
    assert (RY90 - [0, 0, 0, 1]).equals(RY90 - I) and ([0, 0, 0, 1] - RY90).equals(I - RY90)
    assert (2 * RY90).equals(RY90 * 2.0)


@given(unit_quats(), vec3s)
def test_sequence_operands_equal_typed_operands_property(q, v):
    assert (q * v).equals(q * V(*v)) and (q * list(v)).equals(q * V(*v))
    assert (q * tuple(q)).equals(q * q) and (list(q) * q).equals(q * q)


def test_bad_sequence_operands():
    with pytest.raises(ValueError, match=r"other must have 3 components .* or 4 .*got 2"):
        RY90 * (1, 2)  # noqa: B018
    with pytest.raises(ValueError, match="got 5"):
        [1, 2, 3, 4, 5] * RY90  # noqa: B018
    with pytest.raises(ValueError, match="other contains NaN"):
        RY90 * (math.nan, 0, 0)  # noqa: B018
    with pytest.raises(ValueError, match="other contains NaN"):
        (0, 0, 0, math.nan) * RY90  # noqa: B018
    with pytest.raises(ValueError, match="other must have exactly 4 components, got 3"):
        RY90 + (0, 0, 1)  # noqa: B018
    with pytest.raises(TypeError):
        (0, 0, 1) * RY90  # noqa: B018  (a vector times a quaternion is not defined)
    for bad in ({0, 1, 2}, {0: 0.0, 1: 0.0, 2: 1.0}, "abc", iter((0, 0, 1))):
        with pytest.raises(TypeError):
            RY90 * bad  # noqa: B018
        with pytest.raises(TypeError):
            RY90 - bad  # noqa: B018


def test_unity_spellings_name_the_snake_case_attribute():
    q = Q.euler(10, 20, 30)
    with pytest.raises(
        AttributeError,
        match=r"^'Quaternion' has no attribute 'Euler'; armillary uses snake_case: "
        r"Quaternion\.euler$",
    ):
        Q.Euler  # type: ignore[attr-defined]  # noqa: B018
    with pytest.raises(
        AttributeError,
        match=r"^'Quaternion' object has no attribute 'eulerAngles'; armillary uses snake_case: "
        r"Quaternion\.euler_angles$",
    ):
        q.eulerAngles  # type: ignore[attr-defined]  # noqa: B018
    for spelling, name in [
        ("AngleAxis", "angle_axis"),
        ("LookRotation", "look_rotation"),
        ("FromToRotation", "from_to_rotation"),
        ("SlerpUnclamped", "slerp_unclamped"),
        ("RotateTowards", "rotate_towards"),
        ("ToAngleAxis", "to_angle_axis"),
        ("Inverse", "inverse"),
    ]:
        with pytest.raises(AttributeError, match=rf"snake_case: Quaternion\.{name}$"):
            getattr(q, spelling)
    assert check_unity_spellings(Q, q) > 15


def test_with_component_copies():
    q = Q(1, 2, 3, 4)
    assert q.with_x(0).equals((0, 2, 3, 4)) and q.with_y(0).equals((1, 0, 3, 4))
    assert q.with_z(0).equals((1, 2, 0, 4)) and q.with_w(0).equals((1, 2, 3, 0))
    assert q.equals((1, 2, 3, 4)) and type(q.with_w(1)) is Q
    with pytest.raises(ValueError, match="Quaternion: w is NaN"):
        q.with_w(math.nan)
    with pytest.raises(AttributeError, match=r"Quaternion is immutable\): use q = q\.with_w\(1\)"):
        q.w = 1  # type: ignore[misc]
    with pytest.raises(AttributeError, match="'euler_angles' is read-only"):
        q.euler_angles = V.zero  # type: ignore[misc]
