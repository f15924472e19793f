"""Bad input to the scalar value types (Vector3, Vector4, Quaternion): a value never holds
NaN (docs/conventions.md, "Values, equality, errors"), so NaN numbers and NaN components are
refused with a ValueError; sequences must be sequences; division by zero is
ZeroDivisionError; indices behave as a list's."""

import math

import numpy as np
import pytest

from armillary import Quaternion, Vector3, Vector4

NAN = math.nan
V = Vector3(1.0, 2.0, 3.0)
W = Vector4(1.0, 2.0, 3.0, 4.0)
Q = Quaternion.euler(10.0, 20.0, 30.0)

NUMBER_ARGS = [
    ("Vector3.lerp", lambda x: V.lerp((0, 0, 0), x), "t"),
    ("Vector3.lerp_unclamped", lambda x: V.lerp_unclamped((0, 0, 0), x), "t"),
    ("Vector3.slerp", lambda x: V.slerp((0, 1, 0), x), "t"),
    ("Vector3.slerp_unclamped", lambda x: V.slerp_unclamped((0, 1, 0), x), "t"),
    ("Vector3.move_towards", lambda x: V.move_towards((0, 1, 0), x), "max_distance_delta"),
    (
        "Vector3.rotate_towards angle",
        lambda x: V.rotate_towards((0, 1, 0), x, 0.0),
        "max_radians_delta",
    ),
    (
        "Vector3.rotate_towards length",
        lambda x: V.rotate_towards((0, 1, 0), 0.1, x),
        "max_magnitude_delta",
    ),
    ("Vector3.clamp_magnitude", lambda x: V.clamp_magnitude(x), "max_length"),
    ("Vector4.lerp", lambda x: W.lerp((0, 0, 0, 0), x), "t"),
    ("Vector4.lerp_unclamped", lambda x: W.lerp_unclamped((0, 0, 0, 0), x), "t"),
    ("Quaternion.slerp", lambda x: Q.slerp(Quaternion.identity, x), "t"),
    ("Quaternion.slerp_unclamped", lambda x: Q.slerp_unclamped(Quaternion.identity, x), "t"),
    ("Quaternion.lerp", lambda x: Q.lerp(Quaternion.identity, x), "t"),
    ("Quaternion.lerp_unclamped", lambda x: Q.lerp_unclamped(Quaternion.identity, x), "t"),
    (
        "Quaternion.rotate_towards",
        lambda x: Q.rotate_towards(Quaternion.identity, x),
        "max_degrees_delta",
    ),
    ("Quaternion.pow", lambda x: Q.pow(x), "t"),
]


@pytest.mark.parametrize(("name", "call", "arg"), NUMBER_ARGS, ids=[n for n, _, _ in NUMBER_ARGS])
def test_nan_numbers_are_refused_naming_the_argument(name, call, arg) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match="must not be NaN") as e:
        call(NAN)
    assert f"while processing '{arg}'" in (e.value.__notes__ or [])
    with pytest.raises(TypeError) as e:
        call("0.5")
    assert f"while processing '{arg}'" in (e.value.__notes__ or [])
    call(0.5)  # a number is fine
    call(np.float32(0.5))


def test_rotate_towards_nan_angle_raises() -> None:
    """A NaN angle raises; it must not give a vector pointing away from the target."""
    with pytest.raises(ValueError):
        V.rotate_towards((0, 1, 0), NAN, 0.0)
    r = V.rotate_towards((0, 1, 0), math.pi, 0.0)
    assert tuple(r) == pytest.approx((0.0, V.magnitude, 0.0))


@pytest.mark.parametrize("value", [V, W, Q], ids=["Vector3", "Vector4", "Quaternion"])
def test_scalar_operands(value) -> None:  # type: ignore[no-untyped-def]
    name = type(value).__name__
    for op in (lambda: value * NAN, lambda: NAN * value, lambda: value / NAN):
        with pytest.raises(ValueError, match=f"{name}: the scalar operand is NaN"):
            op()
    for zero in (0, 0.0, -0.0, np.float64(0.0)):
        with pytest.raises(ZeroDivisionError, match=f"{name} division by zero"):
            value / zero  # noqa: B018
    assert tuple(value / 2.0) == pytest.approx(tuple(x / 2.0 for x in value))
    assert tuple(value * 2) == tuple(2.0 * x for x in value)
    # infinity stays allowed, as in the constructors (Unity has Vector3.positive_infinity)
    assert all(math.isinf(c) for c in value * math.inf)


@pytest.mark.parametrize(
    "bad",
    [
        {3.0, 2.0, 1.0},
        {0: 1.0, 1: 2.0, 2: 3.0},
        (x for x in (1.0, 2.0, 3.0)),
        iter([1.0, 2.0, 3.0]),
    ],
    ids=["set", "dict", "generator", "iterator"],
)
def test_vector_arguments_must_be_sequences(bad) -> None:  # type: ignore[no-untyped-def]
    """A set was read in its iteration order (`dot({3, 2, 1})` gave 14, not 10)."""
    with pytest.raises(TypeError, match="other must be a Vector3 .*not"):
        V.dot(bad)


@pytest.mark.parametrize(
    "bad",
    [{3.0, 2.0, 1.0, 0.0}, {0: 1.0, 1: 2.0, 2: 3.0, 3: 4.0}, iter([1.0, 2.0, 3.0, 4.0])],
    ids=["set", "dict", "iterator"],
)
@pytest.mark.parametrize("value", [V, W, Q], ids=["Vector3", "Vector4", "Quaternion"])
def test_operands_must_be_tuples_lists_or_values(value, bad) -> None:  # type: ignore[no-untyped-def]
    """Operators take a tuple or list where they take a vector or quaternion; not a set,
    dict or iterator, whose order is not the components'."""
    for op in (lambda: value + bad, lambda: bad + value, lambda: value - bad, lambda: value * bad):
        with pytest.raises(TypeError, match="unsupported operand"):
            op()


def test_vector_arguments_of_every_sequence_kind() -> None:
    for ok in (
        [1, 2, 3],
        (1, 2, 3),
        np.array([1.0, 2.0, 3.0]),
        np.float32([1, 2, 3]),
        range(1, 4),
        V,
    ):
        assert V.dot(ok) == 14.0


@pytest.mark.parametrize(
    "call",
    [
        lambda: V.cross((NAN, 0, 0)),
        lambda: V.dot((0, NAN, 0)),
        lambda: V.distance(np.array([0.0, 0.0, NAN])),
        lambda: W.dot((0, 0, 0, NAN)),
        lambda: Q.dot((NAN, 0, 0, 1)),
        lambda: Q.angle((NAN, 0, 0, 1)),
        # operands of + - * (tuples and lists are vector and quaternion operands)
        lambda: V + (NAN, 0, 0),
        lambda: [0, NAN, 0] + V,
        lambda: V - (0, 0, NAN),
        lambda: (NAN, 0, 0) - V,
        lambda: W + (0, 0, 0, NAN),
        lambda: [NAN, 0, 0, 0] - W,
        lambda: Q * (NAN, 0, 0),
        lambda: Q * [0, 0, 0, NAN],
        lambda: (0, NAN, 0, 1) * Q,
        lambda: Q + (NAN, 0, 0, 1),
        lambda: (0, 0, NAN, 1) - Q,
    ],
)
def test_nan_components_in_arguments_are_refused(call) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match="contains NaN"):
        call()


@pytest.mark.parametrize("value", [V, W, Q], ids=["Vector3", "Vector4", "Quaternion"])
def test_indices_as_a_list(value) -> None:  # type: ignore[no-untyped-def]
    data = list(value)
    assert value[-1] == data[-1] and value[0] == data[0]
    for i in (len(data), -len(data) - 1, 10**30, -(10**30)):
        with pytest.raises(IndexError, match="index out of range"):
            value[i]  # noqa: B018
    for bad in (1.5, "0", None):
        with pytest.raises(TypeError, match="indices must be integers"):
            value[bad]  # noqa: B018
    assert value[np.int64(1)] == data[1]
