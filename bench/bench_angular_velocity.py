"""Benchmark of ``armillary.batch.angular_velocity`` against the same central differences
written in plain NumPy (vectorised quaternion products and logarithms), in one process.

Not a test; run by hand on a release build:

    scripts/dev-build --release
    PYTHONPATH=python .venv/bin/python bench/bench_angular_velocity.py [--n N]

Both compute the world-frame angular velocity and acceleration of one sequence at uneven
times; the NumPy result is checked against armillary's before timing. Prints ns per sample.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from armillary import batch as B


def best(f: Callable[[], Any], n: int, budget: float = 1.0) -> float:
    f()
    times = []
    start = time.perf_counter()
    while len(times) < 3 or (time.perf_counter() - start < budget and len(times) < 50):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times) / n * 1e9


def numpy_central(t: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The three-point differences of ``rotation/velocity.rs`` in NumPy."""
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    a, b = q[:-1], q[1:]
    # d = b * conj(a), (x, y, z, w)
    av, aw, bv, bw = -a[:, :3], a[:, 3:], b[:, :3], b[:, 3:]
    dv = bw * av + aw * bv + np.cross(bv, av)
    dw = bw[:, 0] * aw[:, 0] - np.einsum("ij,ij->i", bv, av)
    sign = np.where(dw < 0, -1.0, 1.0)
    dv, dw = dv * sign[:, None], dw * sign
    s = np.linalg.norm(dv, axis=1)
    angle = 2 * np.arctan2(s, dw)
    with np.errstate(invalid="ignore", divide="ignore"):
        scale = np.where(s > 0, angle / s, 2.0)
    h = np.diff(t)
    steps = dv * (scale / h)[:, None]
    h1, h2 = h[:-1, None], h[1:, None]
    w = np.empty((len(t), 3))
    acc = np.empty((len(t), 3))
    w[1:-1] = (steps[:-1] * h2 + steps[1:] * h1) / (h1 + h2)
    acc[1:-1] = 2 * (steps[1:] - steps[:-1]) / (h1 + h2)
    w[0], w[-1] = steps[0], steps[-1]
    acc[0], acc[-1] = acc[1], acc[-2]
    return w, acc


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=1_000_000)
    n = ap.parse_args().n
    g = np.random.default_rng(0)
    t = np.cumsum(g.uniform(0.5e-3, 1.5e-3, n))
    rv = np.cumsum(g.normal(scale=1e-3, size=(n, 3)), axis=0)
    q = B.rotvec_to_quat(rv)
    m = B.angular_velocity(t, q)
    w, acc = numpy_central(t, q)
    assert np.allclose(w, m.velocity, atol=1e-9), np.abs(w - m.velocity).max()
    assert np.allclose(acc, m.acceleration, atol=1e-5 * np.abs(acc).max())
    ta = best(lambda: B.angular_velocity(t, q), n)
    tn = best(lambda: numpy_central(t, q), n)
    print(f"N = {n}: armillary {ta:.1f} ns/sample, NumPy {tn:.1f} ns/sample")
    print(f"speed-up {tn / ta:.1f}x")


if __name__ == "__main__":
    main()
