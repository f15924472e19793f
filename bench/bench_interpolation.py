"""Side-by-side benchmark of interpolation: armillary against its peers, in one process.

Run (release build of the working tree):

    scripts/dev-build --release
    PYTHONPATH=python .venv/bin/python bench/bench_interpolation.py [--n 1000000]

Each row samples N times from one interpolant built on the same keys, checks that every
implementation gives the same result (to the stated tolerance), and prints nanoseconds per
sample and armillary's speed-up over each peer. Peers that are not installed are skipped.
This is a benchmark, not a test: nothing here asserts a speed.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scipy.spatial.transform import Rotation, RotationSpline, Slerp

import armillary as am


def best_of(f, repeat: int = 3) -> float:
    """The fastest of `repeat` runs of f(), in seconds."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t0)
    return best


def same_rotations(a: np.ndarray, b: np.ndarray, atol: float) -> bool:
    d = np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))
    return bool(d.max() <= atol)


def catmull_rom_numpy(points: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Uniform open Catmull-Rom in plain NumPy (the lecture's matrix form), vectorised."""
    p = np.vstack([2 * points[0] - points[1], points, 2 * points[-1] - points[-2]])
    i = np.minimum(np.floor(s).astype(int), len(points) - 2)
    u = (s - i)[:, None]
    p0, p1, p2, p3 = p[i], p[i + 1], p[i + 2], p[i + 3]
    return 0.5 * (
        2 * p1
        + (-p0 + p2) * u
        + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u**2
        + (-p0 + 3 * p1 - 3 * p2 + p3) * u**3
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1_000_000, help="samples per row")
    ap.add_argument("--keys", type=int, default=100, help="keys / control points")
    args = ap.parse_args()
    n, k = args.n, args.keys
    rng = np.random.default_rng(0)
    times = np.cumsum(rng.uniform(0.5, 1.5, k))
    # keys as a random walk (neighbours at most 60° apart), as in an animation; for keys
    # nearly 180° apart numpy-quaternion's squad jumps (see tests/test_interpolation.py)
    steps = Rotation.from_rotvec(rng.normal(size=(k, 3)) * 0.4 * np.array([[1, 1, 1]]))
    steps = Rotation.from_rotvec(
        steps.as_rotvec() * np.minimum(1, np.radians(60) / steps.magnitude())[:, None]
    )
    walk = [Rotation.identity()]
    for r in steps[1:]:
        walk.append(walk[-1] * r)
    rots = Rotation.concatenate(walk)
    quats = am.unflip(rots.as_quat())
    t = rng.uniform(times[0], times[-1], n)
    rows: list[tuple[str, str, float, float]] = []

    # slerp through keys: armillary QuatTrack(linear) vs scipy Slerp
    ours = am.QuatTrack(times, quats, "linear")
    theirs = Slerp(times, rots)
    assert same_rotations(ours(t[:10000]), theirs(t[:10000]).as_quat(), 1e-9)
    rows.append(
        ("slerp track", "scipy Slerp", best_of(lambda: ours(t)), best_of(lambda: theirs(t)))
    )

    # C2 rotation spline: armillary vs scipy RotationSpline
    ours_s = am.QuatRotationSpline(times, quats)
    theirs_s = RotationSpline(times, rots)
    assert same_rotations(ours_s(t[:10000]), theirs_s(t[:10000]).as_quat(), 1e-9)
    rows.append(
        (
            "C2 rotation spline",
            "scipy RotationSpline",
            best_of(lambda: ours_s(t)),
            best_of(lambda: theirs_s(t)),
        )
    )

    # squad: armillary SquadSpline vs numpy-quaternion squad
    sq = am.SquadSpline(times, quats)
    try:
        import quaternion as npq

        R = npq.as_quat_array(quats[:, [3, 0, 1, 2]])
        want = npq.as_float_array(npq.squad(R, times, t[:10000]))[:, [1, 2, 3, 0]]
        assert same_rotations(sq(t[:10000]), want, 1e-9)
        rows.append(
            (
                "squad spline",
                "numpy-quaternion squad",
                best_of(lambda: sq(t)),
                best_of(lambda: npq.squad(R, times, t)),
            )
        )
    except ImportError:
        print("numpy-quaternion not installed: squad row skipped")

    # Catmull-Rom positions: armillary vs plain NumPy (uniform)
    pts = np.cumsum(rng.normal(size=(k, 3)), axis=0)
    c = am.CatmullRom(pts)
    s = rng.uniform(0, k - 1, n)
    assert np.allclose(c(s[:10000]), catmull_rom_numpy(pts, s[:10000]), rtol=0, atol=1e-9)
    rows.append(
        (
            "Catmull-Rom points",
            "NumPy",
            best_of(lambda: c(s)),
            best_of(lambda: catmull_rom_numpy(pts, s)),
        )
    )

    # constant-speed path motion (arc-length inversion + orientation): no peer does this
    motion = am.PathMotion(am.CatmullRom(pts, "centripetal"), speed=1.0)
    tt = rng.uniform(0, motion.distance(1e12), n)
    rows.append(("path motion (arc length + look)", "-", best_of(lambda: motion(tt)), float("nan")))

    print(f"N = {n:,} samples, {k} keys; armillary {am.__version__}, numpy {np.__version__}")
    print(f"{'operation':34} {'peer':24} {'armillary ns':>13} {'peer ns':>10} {'speed-up':>9}")
    for name, peer, ours_t, peer_t in rows:
        a_ns, p_ns = ours_t / n * 1e9, peer_t / n * 1e9
        ratio = f"{peer_t / ours_t:8.1f}x" if peer_t == peer_t else "        -"
        p_txt = f"{p_ns:10.1f}" if peer_t == peer_t else "         -"
        print(f"{name:34} {peer:24} {a_ns:13.1f} {p_txt} {ratio}")


if __name__ == "__main__":
    main()
