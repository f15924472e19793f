# ruff: noqa: E501  (a hand-run benchmark: one op per line)
"""Benchmark of ``armillary.RigidTransform`` against scipy's, side by side in one process.

Not a test; run by hand on a release build (as bench/bench_batch.py):

    scripts/dev-build --release
    PYTHONPATH=python .venv/bin/python bench/bench_rigid_transform.py [--quick]

Both classes get the same float64 input (scipy's RigidTransform computes in float64 on
NumPy input); every armillary result is checked against scipy's before it is timed. The
rigid-motion batch kernels are also timed in float32 (armillary only: scipy has no float32
path on NumPy). Prints ns/element and armillary's speed-up over scipy (``> 1`` = faster).
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np
from scipy.spatial.transform import RigidTransform as ST
from scipy.spatial.transform import Rotation as SR

from armillary import RigidTransform as AT
from armillary import Rotation as AR
from armillary import batch as B


def best(f: Callable[[], Any], n: int, budget: float = 0.5) -> float:
    """Best time per element (ns) of f over repeats within a time budget."""
    f()
    times = []
    start = time.perf_counter()
    while len(times) < 3 or (time.perf_counter() - start < budget and len(times) < 200):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times) / n * 1e9


# Bytes each operation reads and writes per element (float64; a RigidTransform holds its
# 4x4 matrices, a Rotation its quaternions): the memory traffic of the copy floor.
STREAMED = {
    "from_matrix": 128 + 128,
    "from_components": 24 + 32 + 128,
    "from_exp_coords": 48 + 128,
    "from_dual_quat": 64 + 128,
    "as_exp_coords": 128 + 48,
    "as_dual_quat": 128 + 64,
    "apply": 128 + 24 + 24,
    "inv": 128 + 128,
    "a * b": 128 + 128 + 128,
    "** 0.5": 128 + 128,
}
_POOL = ThreadPoolExecutor(2)


def copy_floor(nbytes_per_elem: int, n: int) -> float:
    """ns per element of ``np.copyto`` moving as many bytes as an op that reads and writes
    ``nbytes_per_elem`` (a copy of half as many reads and writes them): the better of one
    thread and two (NumPy releases the GIL; armillary's kernels use both cores)."""
    src = np.ones(nbytes_per_elem * n // 16)
    dst = np.empty_like(src)
    h = len(src) // 2
    one = best(lambda: np.copyto(dst, src), n)
    halves = [slice(0, h), slice(h, len(src))]
    two = best(lambda: list(_POOL.map(lambda s: np.copyto(dst[s], src[s]), halves)), n)
    return min(one, two)


def fresh_copy_floor(nbytes_per_elem: int, n: int) -> float:
    """:func:`copy_floor` into a new array each time, as the operations here return new
    arrays (a fresh result pays for its pages as it is first written)."""
    src = np.ones(nbytes_per_elem * n // 16)
    h = len(src) // 2
    halves = [slice(0, h), slice(h, len(src))]

    def two() -> Any:
        dst = np.empty_like(src)
        return list(_POOL.map(lambda s: np.copyto(dst[s], src[s]), halves))

    return min(best(src.copy, n), best(two, n))


def matrices(tf: Any) -> np.ndarray:
    return np.asarray(tf.as_matrix())


def run(n: int, rows: list[list[str]]) -> None:
    g = np.random.default_rng(0)
    q = g.normal(size=(n, 4))
    t = g.normal(size=(n, 3))
    p = g.normal(size=(n, 3))
    m = ST.from_components(t, SR.from_quat(q)).as_matrix()
    e = ST.from_matrix(m).as_exp_coords()
    dq = ST.from_matrix(m).as_dual_quat()
    a, s = AT.from_matrix(m), ST.from_matrix(m)
    a2, s2 = AT.from_matrix(m[::-1].copy()), ST.from_matrix(m[::-1].copy())
    ar, sr = AR.from_quat(q), SR.from_quat(q)
    ops: list[tuple[str, Callable[[], Any], Callable[[], Any], float]] = [
        ("from_matrix", lambda: AT.from_matrix(m), lambda: ST.from_matrix(m), 1e-12),
        (
            "from_components",
            lambda: AT.from_components(t, ar),
            lambda: ST.from_components(t, sr),
            1e-12,
        ),
        ("from_exp_coords", lambda: AT.from_exp_coords(e), lambda: ST.from_exp_coords(e), 1e-11),
        ("from_dual_quat", lambda: AT.from_dual_quat(dq), lambda: ST.from_dual_quat(dq), 1e-12),
        ("as_exp_coords", lambda: a.as_exp_coords(), lambda: s.as_exp_coords(), 1e-11),
        ("as_dual_quat", lambda: a.as_dual_quat(), lambda: s.as_dual_quat(), 1e-12),
        ("apply", lambda: a.apply(p), lambda: s.apply(p), 1e-12),
        ("inv", lambda: a.inv(), lambda: s.inv(), 1e-12),
        ("a * b", lambda: a * a2, lambda: s * s2, 1e-12),
        ("** 0.5", lambda: a**0.5, lambda: s**0.5, 1e-10),
    ]
    for name, arm, sci, tol in ops:
        ra, rs = arm(), sci()
        moved = STREAMED[name]
        ra = matrices(ra) if hasattr(ra, "as_matrix") else np.asarray(ra)
        rs = matrices(rs) if hasattr(rs, "as_matrix") else np.asarray(rs)
        if name == "as_dual_quat":  # the double cover: compare up to sign
            ra = ra * np.sign(np.sum(ra[:, :4] * rs[:, :4], axis=1))[:, None]
        assert np.allclose(ra, rs, atol=tol, rtol=0), (name, np.abs(ra - rs).max())
        ta, ts = best(arm, n), best(sci, n)
        fl, ff = copy_floor(moved, n), fresh_copy_floor(moved, n)
        rows.append(
            [f"{n:.0e}", "f64", name, f"{ta:8.1f}", f"{ts:8.1f}", f"{ts / ta:6.1f}x",
             f"{fl:6.2f}", f"{ff:6.2f}", f"{ta / ff:6.1f}"]
        )  # fmt: skip
    m32, e32, p32 = m.astype(np.float32), e.astype(np.float32), p.astype(np.float32)
    for name, f in [
        ("batch.exp_coords_to_matrix", lambda: B.exp_coords_to_matrix(e32)),
        ("batch.matrix_to_exp_coords", lambda: B.matrix_to_exp_coords(m32)),
        ("batch.matrix_to_dual_quat", lambda: B.matrix_to_dual_quat(m32)),
        ("batch.transform_points", lambda: B.transform_points(m32, p32)),
        ("batch.matrix_multiply", lambda: B.matrix_multiply(m32, m32)),
        ("batch.rigid_inverse", lambda: B.rigid_inverse(m32)),
    ]:
        rows.append([f"{n:.0e}", "f32", name, f"{best(f, n):8.1f}", "", "", "", "", ""])


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="only N = 10^3")
    args = ap.parse_args()
    rows: list[list[str]] = []
    for n in (1000,) if args.quick else (1000, 1_000_000):
        run(n, rows)
    head = ["N", "dtype", "op", "armillary ns", "scipy ns", "speed-up", "floor ns",
            "fresh floor ns", "/ fresh floor"]  # fmt: skip
    widths = [max(len(r[i]) for r in [head, *rows]) for i in range(len(head))]
    for r in [head, *rows]:
        print(
            "  ".join(
                c.rjust(w) if i > 2 else c.ljust(w) for i, (c, w) in enumerate(zip(r, widths))
            )
        )


if __name__ == "__main__":
    main()
