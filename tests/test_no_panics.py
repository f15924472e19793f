"""No Rust panic reaches Python: every public callable, fed a battery of bad arguments,
either works or raises an ordinary Python exception (never pyo3's PanicException, which
derives from BaseException and would escape ``except Exception``)."""

from __future__ import annotations

import inspect
import math
import zlib

import numpy as np
import pytest

import armillary as am

BAD = [
    math.nan,
    math.inf,
    -1e308,
    0,
    -1,
    "x",
    None,
    (),
    (math.nan, 0, 0),
    (0, 0, 0),
    (0, 0, 0, 0),
    (1, 2),
    np.zeros((0, 3)),
    np.zeros((2, 4)),
    np.full((3, 3), np.nan),
    np.zeros((4, 4)),
    [[1, 0], [0, 1]],
    am.Vector3.zero,
    am.Quaternion(0, 0, 0, 0),
]


SAMPLES = {
    "Vector3": am.Vector3(1, 2, 3),
    "Vector4": am.Vector4(1, 2, 3, 1),
    "Quaternion": am.Quaternion.euler(10, 20, 30),
    "Matrix4x4": am.Matrix4x4.trs((1, 2, 3), am.Quaternion.euler(10, 20, 30), (1, 2, 3)),
    "CatmullRom": am.CatmullRom([(0, 0, 0), (1, 1, 0), (2, 0, 0)]),
    "SquadSpline": am.SquadSpline([0, 1], [(0, 0, 0, 1), (0, 1, 0, 0)]),
    "QuatRotationSpline": am.QuatRotationSpline([0, 1], [(0, 0, 0, 1), (0, 1, 0, 0)]),
}


def _callables():
    out = []
    for name in am.__all__:
        obj = getattr(am, name)
        if inspect.ismodule(obj):
            continue
        if callable(obj):
            out.append((name, obj))
        sample = SAMPLES.get(name)
        if sample is not None:  # the methods of a live instance
            for attr in dir(sample):
                if attr.startswith("_") and attr not in ("__call__", "__getitem__", "__mul__"):
                    continue
                f = getattr(sample, attr)
                if callable(f) and not inspect.isclass(f):
                    out.append((f"{name}().{attr}", f))
    # the conversions with angles are public in their module only (docs/conventions.md, "Names")
    for name in am.conversions.__all__:
        if name not in am.__all__:
            out.append((f"conversions.{name}", getattr(am.conversions, name)))
    return out


CALLABLES = _callables()


def test_there_are_many_callables():
    assert len(CALLABLES) > 150


@pytest.mark.parametrize(("name", "f"), CALLABLES, ids=[n for n, _ in CALLABLES])
def test_bad_arguments_never_panic(name, f):
    rng = np.random.default_rng(zlib.crc32(name.encode()))  # the same draws every run
    combos = [()] + [
        tuple(BAD[i] for i in rng.integers(0, len(BAD), arity))
        for arity in (1, 2, 3, 4)
        for _ in range(25)
    ]
    for args in combos:
        try:
            f(*args)
        except Exception:
            pass  # a clear Python error is the documented answer
        except BaseException as e:  # PanicException lands here
            pytest.fail(f"{name}{args!r} raised {type(e).__name__}: {e}")
