"""The value classes (Vector3, Vector4, Quaternion, Matrix4x4) are left out of the cycle
collector: they hold numbers only, so they cannot be in a cycle; their objects are allocated with
a GC head of the extension's own making, which never counts toward a collection
(crates/armillary-py/src/value_alloc.rs). These tests pin that, that objects made by every route
stay correct through collections, and that their memory and type references are given back.

``Quaternion * Quaternion`` and ``Quaternion * Vector3`` run in a C-API slot that writes the
result into the object itself (crates/armillary-py/src/raw_slots.rs); the tests below pin that it
is installed and that it gives the same objects as PyO3's slot, which ``Quaternion.__mul__``
still calls.

With ``ARMILLARY_SAFE_SLOTS=1`` in the environment neither fast path is installed (PyO3's own
allocation and slots: docs/fast-paths.md); ``scripts/test`` runs this file and the value types'
tests a second time so, and the tests below expect each mode's flags."""

import gc
import os
import platform
import struct
import sys
import sysconfig
import tracemalloc

import numpy as np
import pytest

import armillary._core as core
from armillary import Matrix4x4, Quaternion, Vector3, Vector4

# The rule of crates/armillary-py/src/value.rs, `safe_slots`: set, and neither "" nor "0".
SAFE_SLOTS = os.environ.get("ARMILLARY_SAFE_SLOTS", "") not in ("", "0")


def test_safe_slots_flag_follows_the_environment() -> None:
    assert core._safe_slots is SAFE_SLOTS
    if SAFE_SLOTS:
        assert core._raw_multiply is False and core._own_gc_head is False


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
    """In the safe mode the objects are PyO3's, ordinary tracked GC objects: that they are
    shows that `value_alloc` is really not installed."""
    values = fresh_values()
    tracked = [type(o).__name__ for o in values if gc.is_tracked(o)]
    assert tracked == ([type(o).__name__ for o in values] if SAFE_SLOTS else [])


def test_own_gc_head_on_this_cpython() -> None:
    """The layout check at import passes on CPython with the GIL (3.8–3.14); elsewhere the
    objects come from `PyObject_GC_New`. False here means the check failed on a CPython where
    it should hold, and every value object is about 8 ns slower. False in the safe mode."""
    cpython_with_gil = (
        platform.python_implementation() == "CPython"
        and not sysconfig.get_config_var("Py_GIL_DISABLED")
        and sys.version_info < (3, 15)
    )
    assert core._own_gc_head is (cpython_with_gil and not SAFE_SLOTS)


def test_value_objects_do_not_count_toward_collections() -> None:
    """As floats: making 500 value objects moves generation 0's count by the list only."""
    q, v = Quaternion.euler(10.0, 20.0, 30.0), Vector3(1.0, 2.0, 3.0)
    m = Matrix4x4.trs(v, q, v)
    gc.disable()
    try:
        gc.collect()
        before = gc.get_count()[0]
        w = Vector4(1.0, 2.0, 3.0, 4.0)
        kept = [(q * q, q * v, m * m, w * 2.0, q.euler_angles) for _ in range(500)]
        grown = gc.get_count()[0] - before
    finally:
        gc.enable()
    assert len(kept) == 500
    if core._own_gc_head:
        assert grown <= 501 + 5  # the list and its 500 tuples, not the 2500 value objects
    else:
        assert grown >= 2500


def test_value_objects_give_their_memory_back() -> None:
    """10⁵ objects of each class made and dropped leave no memory behind (tracemalloc traces
    `PyObject_Malloc`, which `value_alloc` allocates with)."""
    q, v = Quaternion.euler(10.0, 20.0, 30.0), Vector3(1.0, 2.0, 3.0)
    m = Matrix4x4.trs(v, q, v)
    w = Vector4(1.0, 2.0, 3.0, 4.0)

    def churn() -> None:
        for _ in range(100_000):
            q * q  # noqa: B018
            q * v  # noqa: B018
            m * m  # noqa: B018
            w * 2.0  # noqa: B018
        kept = [q * q for _ in range(10_000)]
        del kept

    churn()
    tracemalloc.start()
    try:
        start, _ = tracemalloc.get_traced_memory()
        churn()
        end, _ = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert end - start < 64 * 1024  # a leak would be 4·10⁵ objects of 48–160 bytes


def test_value_objects_survive_collections() -> None:
    """Many untracked objects, alive and dying across full collections, keep their values
    (their type stays alive through the reference each holds, which the collector does not
    see)."""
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


def test_raw_multiply_is_installed() -> None:
    """Installed only when the object layout measured at import is the expected one: False
    here means a PyO3 upgrade changed it, and `q * q` is back on PyO3's slower slot. False in
    the safe mode."""
    assert core._raw_multiply is (not SAFE_SLOTS)


def _bits(obj: object) -> bytes:
    return struct.pack(f"<{len(obj)}d", *obj)  # type: ignore[arg-type]


def test_raw_multiply_equals_pyo3_slot() -> None:
    """Bit for bit: the fast slot (`a * b`) and PyO3's (`type(a).__mul__`, the descriptor made
    when the type was built) on random quaternions, vectors and extreme values."""
    rng = np.random.default_rng(7)
    values = list(rng.normal(size=(200, 4)) * 10.0 ** rng.integers(-3, 4, size=(200, 1)))
    values += [np.array([1e308, -1e308, 0.0, 1.0]), np.array([0.0, 0.0, 0.0, 0.0])]
    quats = [Quaternion(*map(float, q)) for q in values]
    vectors = [Vector3(*map(float, q[:3])) for q in values]
    for a, b, v in zip(quats, quats[1:] + quats[:1], vectors[::-1]):
        fast_q, slot_q = a * b, Quaternion.__mul__(a, b)
        assert type(fast_q) is Quaternion and _bits(fast_q) == _bits(slot_q)
        fast_v, slot_v = a * v, Quaternion.__mul__(a, v)
        assert type(fast_v) is Vector3 and _bits(fast_v) == _bits(slot_v)


def test_raw_multiply_passes_other_operands_on() -> None:
    q = Quaternion(1.0, 2.0, 3.0, 4.0)
    assert tuple(q * 2.0) == (2.0, 4.0, 6.0, 8.0)
    assert tuple(2.0 * q) == (2.0, 4.0, 6.0, 8.0)
    assert tuple(q * 2) == (2.0, 4.0, 6.0, 8.0)
    assert tuple(q * np.float64(0.5)) == (0.5, 1.0, 1.5, 2.0)
    for bad in ("x", None, Vector4(1.0, 2.0, 3.0, 4.0), {1.0, 2.0, 3.0}):
        with pytest.raises(TypeError):
            q * bad  # noqa: B018
    with pytest.raises(TypeError):
        Vector3(1.0, 2.0, 3.0) * q  # noqa: B018
    # tuples and lists reach PyO3's slot, and so `__mul__`: a 3-sequence is rotated, a
    # 4-sequence multiplied as a quaternion, on either side
    v, p = Vector3(1.0, 2.0, 3.0), Quaternion(0.5, -0.5, 0.5, 0.5)
    assert _bits(q * (1.0, 2.0, 3.0)) == _bits(q * v) == _bits(q * [1, 2, 3])
    assert type(q * (1.0, 2.0, 3.0)) is Vector3
    assert _bits(q * tuple(p)) == _bits(q * p) == _bits(q * list(p))
    assert _bits(tuple(p) * q) == _bits(p * q) == _bits(list(p) * q)
    assert type(tuple(p) * q) is Quaternion


@pytest.mark.parametrize(
    "make",
    [
        lambda: Quaternion(0.0, 0.0, 0.0, 1.0) * Quaternion(0.0, 0.0, 0.0, 1.0),
        lambda: Quaternion(0.0, 0.0, 0.0, 1.0) * Vector3(1.0, 2.0, 3.0),
        lambda: Vector4(1.0, 2.0, 3.0, 4.0) * 2.0,
        lambda: Matrix4x4.identity * Matrix4x4.identity,
    ],
    ids=["q*q", "q*v", "Vector4", "Matrix4x4"],
)
def test_objects_release_their_type(make) -> None:  # type: ignore[no-untyped-def]
    """Each object holds one reference to its (heap) type and gives it back when freed
    (`value::dealloc_value`): making and dropping 10⁴ objects leaves the type's count."""
    cls = type(make())
    before = sys.getrefcount(cls)
    for _ in range(10_000):
        make()
    kept = [make() for _ in range(100)]
    assert sys.getrefcount(cls) == before + 100
    del kept
    assert sys.getrefcount(cls) == before


@pytest.mark.parametrize("cls", [Vector3, Vector4, Quaternion, Matrix4x4])
def test_the_classes_constants_and_methods_cannot_be_rebound(cls):
    """The value classes are frozen like built-in types: `Vector3.zero = 1` would change
    every later `Vector3.zero` in the process."""
    if sys.version_info < (3, 10):
        pytest.skip("CPython 3.10+ has immutable types")
    name = "zero" if hasattr(cls, "zero") else "identity"
    before = getattr(cls, name)
    with pytest.raises(TypeError, match="immutable type"):
        setattr(cls, name, 1)
    with pytest.raises(TypeError, match="immutable type"):
        delattr(cls, name)
    with pytest.raises(TypeError, match="immutable type"):
        cls.new_attribute = 1
    assert getattr(cls, name) == before
    with pytest.raises(TypeError, match="value classes"):
        core._freeze_value_class(type("Other", (), {}))
