"""The value classes (Vector3, Vector4, Quaternion, Matrix4x4) are left out of the cycle
collector: they hold numbers only, so they cannot be in a cycle (crates/armillary-py/src/value.rs).
These tests pin that, and that objects made by every route stay correct through collections."""

import gc

import numpy as np

from armillary import Matrix4x4, Quaternion, Vector3, Vector4


def fresh_values() -> list[object]:
    """One object of each value class from each route that makes one: the constructor, an
    operator, a static method, a property and a method returning another class."""
    q = Quaternion.euler(10.0, 20.0, 30.0)
    v = Vector3(1.0, 2.0, 3.0)
    m = Matrix4x4.trs(v, q, Vector3(1.0, 1.0, 1.0))
    return [
        Quaternion(0.0, 0.0, 0.0, 1.0),
        q,
        q * q,
        q.inverse(),
        v,
        q * v,
        v + v,
        q.euler_angles,
        Vector4(1.0, 2.0, 3.0, 4.0),
        m,
        m * m,
        m.multiply_point(v),
        m.get_column(0),
    ]


def test_value_objects_are_untracked() -> None:
    tracked = [type(o).__name__ for o in fresh_values() if gc.is_tracked(o)]
    assert tracked == []


def test_value_objects_survive_collections() -> None:
    """Many untracked objects, alive and dying across full collections, keep their values
    (their type stays alive through the reference each holds, which the collector no longer
    sees)."""
    expected = [Quaternion.euler(float(i), 0.0, 0.0) * Vector3(0.0, 1.0, 0.0) for i in range(360)]
    for _ in range(3):
        kept = [Quaternion.euler(float(i), 0.0, 0.0) * Vector3(0.0, 1.0, 0.0) for i in range(360)]
        del kept[::2]
        gc.collect()
        got = np.array([tuple(p) for p in kept])
        want = np.array([tuple(p) for p in expected[1::2]])
        np.testing.assert_array_equal(got, want)
    angles = np.radians(np.arange(360.0))
    np.testing.assert_allclose(
        np.array([tuple(p) for p in expected]),
        np.stack([np.zeros(360), np.cos(angles), np.sin(angles)], axis=1),
        atol=1e-12,
    )
