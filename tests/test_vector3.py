"""Vector3 and Vector4: Unity semantics (docs/unity-semantics.md §4), algebra properties,
bad input."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest
from hypothesis import given

from armillary import Vector3, Vector4
from conftest import check_unity_spellings, close, vec3s

V = Vector3


def test_golden_constants():
    assert V.right.equals((1, 0, 0)) and V.left.equals((-1, 0, 0))
    assert V.up.equals((0, 1, 0)) and V.down.equals((0, -1, 0))
    assert V.forward.equals((0, 0, 1)) and V.back.equals((0, 0, -1))
    assert V.zero.equals((0, 0, 0)) and V.one.equals((1, 1, 1))
    assert V.positive_infinity.x == math.inf and V.negative_infinity.z == -math.inf
    assert V(1, 2).equals((1, 2, 0))  # new Vector3(x, y) sets z = 0


def test_golden_cross_is_component_formula():
    assert V.cross(V.right, V.up).equals(V.forward)
    assert V.cross(V.up, V.right).equals(V.back)
    assert V.cross(V.forward, V.right).equals(V.up)


def test_golden_equality_tolerance():
    assert V(1, 2, 3) == V(1, 2, 3.000009)
    assert V(1, 2, 3) != V(1, 2, 3.00002)
    assert not V(1, 2, 3).equals(V(1, 2, 3.000009))


def test_golden_normalize():
    assert V(3, 0, 4).normalized.approx_equal((0.6, 0, 0.8))
    assert V(1e-6, 0, 0).normalized.equals(V.zero)
    assert V(2e-5, 0, 0).normalized.approx_equal((1, 0, 0))
    assert V.normalize(V(0, 0, 5)).equals((0, 0, 1))


def test_golden_angle_and_signed_angle():
    assert V.angle(V.right, V.up) == pytest.approx(90)
    assert V.angle(V.right, V.left) == pytest.approx(180)
    assert V.angle(V.right, V.zero) == 0
    assert V.angle(V(1, 1, 0), V.right) == pytest.approx(45)
    assert V.signed_angle(V.right, V.forward, V.up) == pytest.approx(-90)
    assert V.signed_angle(V.right, V.back, V.up) == pytest.approx(90)
    assert V.signed_angle(V.forward, V.right, V.up) == pytest.approx(90)
    assert V.signed_angle(V.right, V.left, V.up) == pytest.approx(180)
    assert V.signed_angle(V.right, V.up, V.right) == pytest.approx(90)


def test_golden_lerp_move_towards():
    assert V.lerp(V.zero, V(10, 20, 30), 0.25).approx_equal((2.5, 5, 7.5))
    assert V.lerp(V.zero, V(10, 20, 30), 2).equals((10, 20, 30))
    assert V.lerp_unclamped(V.zero, V.one, -1).equals((-1, -1, -1))
    assert V.move_towards(V.zero, V(10, 0, 0), 3).approx_equal((3, 0, 0))
    assert V.move_towards(V.zero, V(10, 0, 0), 20).equals((10, 0, 0))
    assert V.move_towards(V.zero, V(10, 0, 0), -3).approx_equal((-3, 0, 0))
    assert V.move_towards(V.one, V(4, 5, 1), 2.5).approx_equal((2.5, 3, 1))


def test_golden_project_reflect_clamp():
    assert V.project(V(1, 1, 0), V(2, 0, 0)).approx_equal((1, 0, 0))
    assert V.project(V(3, 4, 5), V.zero).equals(V.zero)
    assert V.project_on_plane(V(1, 1, 0), V(0, 2, 0)).approx_equal((1, 0, 0))
    assert V.project_on_plane(V(3, 4, 5), V(1, 1, 1)).approx_equal((-1, 0, 1))
    assert V.project_on_plane(V(3, 4, 5), V.zero).equals((3, 4, 5))
    assert V.reflect(V(1, -1, 0), V.up).approx_equal((1, 1, 0))
    assert V.reflect(V(1, -1, 0), V(0, 2, 0)).approx_equal((1, 7, 0))  # normal not normalised
    assert V.clamp_magnitude(V(3, 0, 4), 1).approx_equal((0.6, 0, 0.8))
    assert V.clamp_magnitude(V(0.3, 0, 0.4), 1).equals((0.3, 0, 0.4))


def test_golden_slerp():
    assert V.slerp(V.right, V.up, 0.5).approx_equal((0.70710678, 0.70710678, 0), atol=1e-8)
    s = V.slerp(V(2, 0, 0), V(0, 1, 0), 0.5)
    assert s.approx_equal((1.06066017, 1.06066017, 0), atol=1e-8)
    assert s.magnitude == pytest.approx(1.5)
    assert V.slerp(V.right, V.forward, 1 / 3).approx_equal((0.8660254, 0, 0.5), atol=1e-7)
    assert V.slerp(V.right, V.up, 2).approx_equal(V.up)  # clamped
    assert V.slerp_unclamped(V.right, V.up, 2).approx_equal(V.left)


def test_model_slerp_degenerate_inputs_fall_back_to_lerp():
    assert V.slerp(V.zero, V(2, 0, 0), 0.5).approx_equal((1, 0, 0))
    assert V.slerp(V(1, 0, 0), V(3, 0, 0), 0.5).approx_equal((2, 0, 0))
    # antiparallel: some rotation ⟂ a, magnitude kept
    h = V.slerp(V.right, V.left, 0.5)
    assert h.magnitude == pytest.approx(1) and abs(h.x) < 1e-12


def test_golden_and_model_rotate_towards():
    assert V.rotate_towards(V.right, V.up, math.pi / 4, 0).approx_equal(
        (0.70710678, 0.70710678, 0), atol=1e-8
    )
    assert V.rotate_towards(V.right, V.up, math.pi / 6, 0).approx_equal(
        (0.8660254, 0.5, 0), atol=1e-7
    )
    assert V.rotate_towards(V(2, 0, 0), V(0, 4, 0), math.pi, 1).approx_equal((0, 3, 0))  # M
    assert V.rotate_towards(V.right, V.up, -math.pi / 4, 0).approx_equal(
        (0.70710678, -0.70710678, 0), atol=1e-8
    )  # M
    # negative delta stops at the opposite direction (documented)
    assert V.rotate_towards(V.right, V.up, -10.0, 0).approx_equal((0, -1, 0))


def test_model_ortho_normalize():
    n, t = V.ortho_normalize(V(0, 2, 0), V(1, 1, 0))
    assert n.approx_equal((0, 1, 0)) and t.approx_equal((1, 0, 0))
    n, t, b = V.ortho_normalize(V.up, V.right, V(0, 0, -5))
    assert b.approx_equal((0, 0, -1))
    n, t = V.ortho_normalize(V.up, V(0, 3, 0))  # parallel tangent: some unit vector ⟂ n
    assert abs(n.dot(t)) < 1e-12 and t.magnitude == pytest.approx(1)


def test_scale_min_max_distance():
    assert V.scale(V(1, 2, 3), V(2, 3, 4)).equals((2, 6, 12))
    assert V.min(V(1, 5, 3), V(2, 3, 4)).equals((1, 3, 3))
    assert V.max(V(1, 5, 3), V(2, 3, 4)).equals((2, 5, 4))
    assert V.distance(V(1, 2, 3), V(4, 6, 3)) == pytest.approx(5)


def test_numpy_pickle_repr_sequence():
    v = V(1, 2, 3)
    a = np.asarray(v)
    assert a.shape == (3,) and a.dtype == np.float64 and list(a) == [1, 2, 3]
    assert np.asarray(v, dtype=np.float32).dtype == np.float32
    assert V(*np.array([4.0, 5.0, 6.0])).equals((4, 5, 6))
    assert pickle.loads(pickle.dumps(v)).equals(v)
    assert repr(v) == "Vector3(1.0, 2.0, 3.0)"
    assert list(v) == [1, 2, 3] and len(v) == 3 and v[-1] == 3
    with pytest.raises(IndexError):
        v[3]


def test_immutable_and_unhashable():
    v = V(1, 2, 3)
    with pytest.raises(AttributeError):
        v.x = 5  # type: ignore[misc]
    with pytest.raises(TypeError):
        hash(v)
    # why unhashable: == is tolerant, so equal vectors would need equal hashes
    assert V(1, 2, 3) == V(1, 2, 3.000009) and not V(1, 2, 3).equals((1, 2, 3.000009))


# ---------------------------------------- Python conveniences: format, operands, names


def test_format_applies_the_spec_to_each_component():
    v = V(1.2345, 2, 3)
    assert f"{v:.2f}" == "Vector3(1.23, 2.00, 3.00)"
    assert format(v, "+.1e") == "Vector3(+1.2e+00, +2.0e+00, +3.0e+00)"
    assert f"{V(-1, 2, 3):6.1f}" == "Vector3(  -1.0,    2.0,    3.0)"
    assert f"{v}" == format(v, "") == str(v) == "Vector3(1.2345, 2.0, 3.0)"
    assert f"{V.positive_infinity:.1f}" == "Vector3(inf, inf, inf)"
    with pytest.raises(ValueError, match="Unknown format code 'd'"):
        format(v, "d")


def test_tuples_and_lists_are_vector_operands():
    v = V(1, 2, 3)
    for other in ((1, 1, 1), [1, 1, 1], (1.0, 1, np.float64(1.0))):
        assert type(v + other) is V and (v + other).equals((2, 3, 4))
        assert type(other + v) is V and (other + v).equals((2, 3, 4))
        assert (v - other).equals((0, 1, 2)) and (other - v).equals((0, -1, -2))
    assert (v - [1, 2, 3]).equals(V.zero)
    assert V.dot(v, (1, 0, 0)) == 1.0
    # NumPy arrays stay NumPy's arithmetic, on either side (broadcasting, an array result)
    assert isinstance(v + np.ones(3), np.ndarray) and isinstance(np.ones(3) + v, np.ndarray)
    assert (v + np.zeros((2, 3))).shape == (2, 3)


def test_bad_sequence_operands():
    v = V(1, 2, 3)
    with pytest.raises(ValueError, match="other must have exactly 3 components, got 2"):
        v + (1, 2)  # noqa: B018
    with pytest.raises(ValueError, match="other contains NaN"):
        (math.nan, 0, 0) - v  # noqa: B018
    with pytest.raises(TypeError, match="other must contain only numbers, found str"):
        v + ("a", 0, 0)  # noqa: B018
    for bad in ({1, 2, 3}, {0: 1, 1: 2, 2: 3}, "abc", iter((1, 2, 3)), None):
        with pytest.raises(TypeError):
            v + bad  # noqa: B018
        with pytest.raises(TypeError):
            bad - v  # noqa: B018
    with pytest.raises(TypeError):
        v * (1, 2, 3)  # type: ignore[operator]  # noqa: B018  (component-wise is v.scale)


@given(vec3s, vec3s)
def test_sequence_operands_equal_vector_operands_property(a, b):
    va, vb = V(*a), V(*b)
    assert (va + b).equals(va + vb) and (b + va).equals(vb + va)
    assert (va - list(b)).equals(va - vb) and (list(b) - va).equals(vb - va)


def test_unity_spellings_name_the_snake_case_attribute():
    v = V(1, 2, 3)
    with pytest.raises(
        AttributeError,
        match=r"^'Vector3' has no attribute 'Lerp'; armillary uses snake_case: Vector3\.lerp$",
    ):
        V.Lerp  # type: ignore[attr-defined]  # noqa: B018
    with pytest.raises(
        AttributeError,
        match=r"^'Vector3' object has no attribute 'sqrMagnitude'; armillary uses snake_case: "
        r"Vector3\.sqr_magnitude$",
    ):
        v.sqrMagnitude  # type: ignore[attr-defined]  # noqa: B018
    for spelling, name in [
        ("Dot", "dot"),
        ("ProjectOnPlane", "project_on_plane"),
        ("OrthoNormalize", "ortho_normalize"),
        ("kEpsilon", "K_EPSILON"),
        ("positiveInfinity", "positive_infinity"),
    ]:
        with pytest.raises(AttributeError, match=rf"snake_case: Vector3\.{name}$"):
            getattr(V, spelling)
    assert getattr(V, "Lerp", None) is None and not hasattr(v, "sqrMagnitude")
    # a name that is not the spelling of one of ours keeps Python's message
    with pytest.raises(AttributeError) as e:
        V.Foo  # type: ignore[attr-defined]  # noqa: B018
    assert "snake_case" not in str(e.value)
    assert check_unity_spellings(V, v) > 20
    assert check_unity_spellings(Vector4, Vector4(1, 2, 3, 4)) > 10


def test_with_component_copies():
    v = V(1, 2, 3)
    assert v.with_x(5).equals((5, 2, 3)) and v.with_y(5).equals((1, 5, 3))
    assert v.with_z(-5).equals((1, 2, -5)) and v.equals((1, 2, 3))
    assert type(v.with_x(5)) is V and v.with_x(math.inf).x == math.inf
    with pytest.raises(ValueError, match="Vector3: y is NaN"):
        v.with_y(math.nan)
    with pytest.raises(TypeError):
        v.with_z("5")  # type: ignore[arg-type]


def test_assignment_suggests_the_copy():
    v = V(1, 2, 3)
    with pytest.raises(AttributeError, match=r"Vector3 is immutable\): use v = v\.with_x\(5\)"):
        v.x = 5  # type: ignore[misc]
    with pytest.raises(AttributeError, match=r"use v = v\.with_z\(0\.5\)"):
        v.z = 0.5  # type: ignore[misc]
    with pytest.raises(AttributeError, match="'magnitude' is read-only .Vector3 is immutable"):
        v.magnitude = 1  # type: ignore[misc]
    with pytest.raises(AttributeError, match="'foo' is read-only"):
        v.foo = 1  # type: ignore[attr-defined]
    with pytest.raises(AttributeError, match="'x' cannot be deleted"):
        del v.x  # type: ignore[misc]
    assert v.equals((1, 2, 3))


def test_bad_input():
    with pytest.raises(ValueError, match="Vector3: y is NaN"):
        V(0, math.nan, 0)
    with pytest.raises(TypeError):
        V("a", 0, 0)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="exactly 3 components"):
        V.dot(V.one, (1, 2))
    with pytest.raises(TypeError, match="other must be a Vector3"):
        V.dot(V.one, "abc")
    with pytest.raises(TypeError):
        V.one + 1  # type: ignore[operator]


@given(vec3s, vec3s, vec3s)
def test_algebra_property(a, b, c):
    a, b, c = V(*a), V(*b), V(*c)
    scale = 1 + a.magnitude * b.magnitude + c.magnitude**2
    # cross is anti-commutative and orthogonal to both inputs
    assert close(a.cross(b), -b.cross(a))
    assert abs(a.cross(b).dot(a)) <= 1e-9 * scale * (1 + a.magnitude)
    # triple product identity a·(b×c) = b·(c×a)
    assert a.dot(b.cross(c)) == pytest.approx(
        b.dot(c.cross(a)), abs=1e-6 * scale * (1 + c.magnitude)
    )
    # projection + plane projection = v
    if b.sqr_magnitude > 1e-6:
        assert close(a.project(b) + a.project_on_plane(b), a, atol=1e-6 * (1 + a.magnitude))


@given(vec3s, vec3s)
def test_angle_matches_numpy_property(a, b):
    va, vb = np.array(a), np.array(b)
    na, nb = np.linalg.norm(va), np.linalg.norm(vb)
    if na * nb < 1e-6:
        return
    # atan2 form as the accurate reference; Unity's acos form (which we keep,
    # docs/unity-semantics.md §4.5) loses about sqrt(eps) rad near 0° and 180°.
    want = math.degrees(math.atan2(np.linalg.norm(np.cross(va, vb)), va @ vb))
    assert V(*a).angle(V(*b)) == pytest.approx(want, abs=1e-5)


def test_vector4_homogeneous():
    p = Vector4.point((2, 6, -3))
    d = Vector4.direction((2, 6, -3))
    assert p.w == 1 and d.w == 0
    assert Vector4(4, 12, -6, 2).perspective_divide().equals((2, 6, -3))
    with pytest.raises(ValueError, match="w is 0"):
        d.perspective_divide()
    assert p.xyz.equals((2, 6, -3))
    assert Vector4(1, 2, 3, 4).dot((1, 1, 1, 1)) == 10
    assert Vector4(0, 0, 3, 4).normalized.approx_equal((0, 0, 0.6, 0.8))
    assert Vector4(1e-6, 0, 0, 0).normalized.equals(Vector4.zero)
    assert Vector4(1, 1, 1, 1) == Vector4(1, 1, 1, 1.000001)
    assert pickle.loads(pickle.dumps(p)).equals(p)
    assert np.asarray(p).tolist() == [2, 6, -3, 1]
    with pytest.raises(ValueError, match="Vector4: w is NaN"):
        Vector4(0, 0, 0, math.nan)


def test_vector4_format_operands_copies():
    v = Vector4(1.25, 2, 3, 1)
    assert f"{v:.2f}" == "Vector4(1.25, 2.00, 3.00, 1.00)" and f"{v}" == str(v) == repr(v)
    assert (v + (1, 1, 1, 1)).equals((2.25, 3, 4, 2)) and ([1, 1, 1, 1] + v).equals(v + v.one)
    assert (v - [1, 2, 3, 1]).equals((0.25, 0, 0, 0)) and ((0, 0, 0, 0) - v).equals(-v)
    assert type((0, 0, 0, 0) - v) is Vector4
    with pytest.raises(ValueError, match="other must have exactly 4 components, got 3"):
        v + (1, 2, 3)  # noqa: B018
    with pytest.raises(ValueError, match="other contains NaN"):
        v - (0, 0, 0, math.nan)  # noqa: B018
    with pytest.raises(TypeError):
        v + {1, 2, 3, 4}  # noqa: B018
    assert v.with_w(0).equals((1.25, 2, 3, 0)) and v.with_x(0).equals((0, 2, 3, 1))
    assert v.with_y(0).equals((1.25, 0, 3, 1)) and v.with_z(0).equals((1.25, 2, 0, 1))
    with pytest.raises(ValueError, match="Vector4: w is NaN"):
        v.with_w(math.nan)
    with pytest.raises(AttributeError, match=r"use v = v\.with_w\(0\)"):
        v.w = 0  # type: ignore[misc]
    with pytest.raises(AttributeError, match=r"snake_case: Vector4\.perspective_divide$"):
        v.PerspectiveDivide  # type: ignore[attr-defined]  # noqa: B018
