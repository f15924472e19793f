# ruff: noqa: E501, B023, B007  (a hand-run benchmark: one op per line; lambdas are timed in the loop)
"""Benchmark of armillary.batch against its peers, side by side in one process.

Not a test; run by hand on a release build (see docs/performance.md for the command):

    scripts/dev-build --release
    env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE PYTHONPATH=python \\
        .venv/bin/python bench/bench_batch.py [--big] [--quick]

Peers (each skipped when not installed): scipy's Rotation, numpy-quaternion (``quaternion``,
stores w, x, y, z), quaternionic, PyGLM (scalar table), plain NumPy. Every peer result is
checked against armillary's (assert close) before it is timed. Prints ns/element, the
fastest peer, armillary's speed-up over it (``> 1`` = armillary faster), and the memory
bandwidth floor beside streaming ops: ``np.copyto`` moving as many bytes as the op reads plus
writes (a copy of half that size; best of one and two threads).
"""

from __future__ import annotations

import argparse
import importlib
import os
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation as SR

from armillary import Matrix4x4, Quaternion, RigidTransform, Rotation, Vector3
from armillary import batch as B


def _opt(name: str) -> Any:
    try:
        return importlib.import_module(name)
    except ImportError:
        return None


_POOL = ThreadPoolExecutor(2)
nq = _opt("quaternion")
qn = _opt("quaternionic")
glm = _opt("glm")


def best_interleaved(calls: list[Callable[[], Any]], n: int, budget: float = 0.8) -> list[float]:
    """Best time per element (ns) of each call, timed in alternating rounds, so that an op
    and its floor see the same states of this VM's memory bandwidth (which drifts by up to
    2x within minutes: a floor measured apart from its op made ratios of 0.5 or 3)."""
    for f in calls:
        f()
    times: list[list[float]] = [[] for _ in calls]
    start = time.perf_counter()
    while True:
        for f, ts in zip(calls, times):
            t0 = time.perf_counter()
            f()
            ts.append(time.perf_counter() - t0)
        if len(times[0]) >= 3 and time.perf_counter() - start > budget:
            break
        if len(times[0]) >= 200:
            break
    return [min(ts) / n * 1e9 for ts in times]


def best(f: Callable[[], Any], n: int, budget: float = 0.4) -> float:
    """Best time per element (ns) of f over repeats within a time budget."""
    f()
    times = []
    start = time.perf_counter()
    while True:
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
        if len(times) >= 3 and time.perf_counter() - start > budget:
            break
        if len(times) >= 200:
            break
    return min(times) / n * 1e9


def same_rot(a: np.ndarray, b: np.ndarray, tol: float) -> None:
    d = np.abs(np.sum(a * b, axis=-1))
    assert np.all(np.abs(d - 1) < tol), np.abs(d - 1).max()


def close(a: Any, b: Any, tol: float) -> None:
    assert np.allclose(np.asarray(a), np.asarray(b), atol=tol, rtol=0), np.abs(
        np.asarray(a) - np.asarray(b)
    ).max()


# ------------------------------------------------------------------ plain NumPy references


def np_qmul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ax, ay, az, aw = np.moveaxis(a, -1, 0)
    bx, by, bz, bw = np.moveaxis(b, -1, 0)
    return np.stack(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by + ay * bw + az * bx - ax * bz,
            aw * bz + az * bw + ax * by - ay * bx,
            aw * bw - ax * bx - ay * by - az * bz,
        ],
        axis=-1,
    )


def np_euler_xyz(a: np.ndarray) -> np.ndarray:
    h = a * 0.5
    s, c = np.sin(h), np.cos(h)
    qx = np.zeros(a.shape[:-1] + (4,), a.dtype)
    qx[..., 0], qx[..., 3] = s[..., 0], c[..., 0]
    qy = np.zeros_like(qx)
    qy[..., 1], qy[..., 3] = s[..., 1], c[..., 1]
    qz = np.zeros_like(qx)
    qz[..., 2], qz[..., 3] = s[..., 2], c[..., 2]
    return np_qmul(qz, np_qmul(qy, qx))


def np_to_matrix(q: np.ndarray) -> np.ndarray:
    x, y, z, w = np.moveaxis(q, -1, 0)
    m = np.empty(q.shape[:-1] + (3, 3), q.dtype)
    m[..., 0, 0] = 1 - 2 * (y * y + z * z)
    m[..., 0, 1] = 2 * (x * y - w * z)
    m[..., 0, 2] = 2 * (x * z + w * y)
    m[..., 1, 0] = 2 * (x * y + w * z)
    m[..., 1, 1] = 1 - 2 * (x * x + z * z)
    m[..., 1, 2] = 2 * (y * z - w * x)
    m[..., 2, 0] = 2 * (x * z - w * y)
    m[..., 2, 1] = 2 * (y * z + w * x)
    m[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return m


def np_quat_to_euler_xyz(q: np.ndarray) -> np.ndarray:
    """Extrinsic xyz angles through the matrix (the usual NumPy way: atan2, asin)."""
    m = np_to_matrix(q / np.linalg.norm(q, axis=-1, keepdims=True))
    out = np.empty(q.shape[:-1] + (3,), q.dtype)
    out[..., 0] = np.arctan2(m[..., 2, 1], m[..., 2, 2])
    out[..., 1] = -np.arcsin(np.clip(m[..., 2, 0], -1, 1))
    out[..., 2] = np.arctan2(m[..., 1, 0], m[..., 0, 0])
    return out


def np_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    u, w = q[..., :3], q[..., 3:]
    t = 2 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def np_slerp(p: np.ndarray, q: np.ndarray, t: np.ndarray, shortest: bool = True) -> np.ndarray:
    d = np.sum(p * q, axis=-1, keepdims=True)
    if shortest:
        q = np.where(d < 0, -q, q)
        d = np.abs(d)
    th = np.arccos(np.clip(d, -1, 1))
    s = np.sin(th)
    # Coincident keys (th = 0, e.g. after float32 rounding puts d at 1): the limit of the
    # slerp weights is the lerp weights (1 - t, t). Replacing only the divisor would give 0.
    small = s < np.finfo(p.dtype).eps
    s = np.where(small, 1, s)
    t = t[..., None]
    k0 = np.where(small, 1 - t, np.sin((1 - t) * th) / s)
    k1 = np.where(small, t, np.sin(t * th) / s)
    return k0 * p + k1 * q


def np_rotvec_to_quat(v: np.ndarray) -> np.ndarray:
    th = np.linalg.norm(v, axis=-1, keepdims=True)
    k = np.where(th < 1e-8, 0.5, np.sin(th / 2) / np.where(th == 0, 1, th))
    return np.concatenate([v * k, np.cos(th / 2)], axis=-1)


def to_wxyz(q: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(np.roll(q, 1, axis=-1))


# ------------------------------------------------------------------ the table


def run(n: int, dtype: type, rows: list[list[str]]) -> None:
    rng = np.random.default_rng(0)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    p = rng.normal(size=(n, 4))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    q, p = q.astype(dtype), p.astype(dtype)
    ang = rng.uniform(-3, 3, (n, 3)).astype(dtype)
    v = rng.normal(size=(n, 3)).astype(dtype)
    t = rng.uniform(0, 1, n).astype(dtype)
    m = B.quat_to_matrix(q)
    rv = B.quat_to_rotvec(q)
    tol = 1e-9 if dtype == np.float64 else 2e-4
    f64 = dtype == np.float64
    item = np.dtype(dtype).itemsize

    def halves(call: Callable[[slice], Any], length: int) -> list[Callable[[], Any]]:
        # `call` over the whole range, and over its two halves in two threads (NumPy
        # releases the GIL), as armillary's kernels use both cores; the floor is the better
        h = length // 2
        return [
            lambda: call(slice(0, length)),
            lambda: list(_POOL.map(call, [slice(0, h), slice(h, length)])),
        ]

    def floor_calls(nbytes_per_elem: int) -> list[Callable[[], Any]]:
        # An op that reads r and writes w bytes per element moves r + w bytes; so does a
        # copy of (r + w) / 2 bytes (it reads and writes that many).
        src = np.ones(nbytes_per_elem * n // 16, np.float64)
        dst = np.empty_like(src)
        return halves(lambda s: np.copyto(dst[s], src[s]), len(src))

    def streams_floor_calls(nbytes_per_elem: int) -> list[Callable[[], Any]]:
        # Three streams (two read, one written) of as many bytes in all as a two-input op
        # moves: np.add(a, b, out=c) on three equal float64 arrays. On this VM three streams
        # move more slowly than the copy's two, so the copy floor alone flatters no kernel
        # with two inputs.
        a, b = np.ones(nbytes_per_elem * n // 24), np.ones(nbytes_per_elem * n // 24)
        c = np.empty_like(a)
        return halves(lambda s: np.add(a[s], b[s], out=c[s]), len(a))

    qw, pw = (to_wxyz(q), to_wxyz(p)) if nq else (None, None)
    ops: list[tuple[str, Callable[[], Any], Callable[[np.ndarray], None], dict[str, Callable[[], Any]], int | None, np.ndarray | None]] = []  # fmt: skip

    # each: name, armillary call, check(peer result -> None), peers, streaming bytes/elem, out
    out4 = np.empty((n, 4), dtype)
    out3 = np.empty((n, 3), dtype)
    out9 = np.empty((n, 3, 3), dtype)
    # the two-input streaming ops: bytes moved per element, for streams_floor
    two_inputs = {"multiply": 12 * item, "rotate vectors": 10 * item}
    a_e = B.euler_to_quat(ang, "xyz")
    peers: dict[str, Callable[[], Any]] = {"numpy": lambda: np_euler_xyz(ang)}
    if f64:
        peers["scipy"] = lambda: SR.from_euler("xyz", ang).as_quat()
    ops.append(("euler->quat", lambda: B.euler_to_quat(ang, "xyz"), lambda r: same_rot(r, a_e, tol), peers, (3 + 4) * item, out4))  # fmt: skip

    a_m = B.quat_to_matrix(q)
    peers = {"numpy": lambda: np_to_matrix(q)}
    if f64:
        peers["scipy"] = lambda: SR.from_quat(q).as_matrix()
    if nq and f64:
        qa = nq.as_quat_array(qw)
        peers["numpy-quaternion"] = lambda: nq.as_rotation_matrix(qa)
    if qn:
        qq = qn.array(qw.astype(np.float64) if qw is not None else to_wxyz(q))
        if f64:
            peers["quaternionic"] = lambda: qq.to_rotation_matrix
    ops.append(("quat->matrix", lambda: B.quat_to_matrix(q), lambda r: close(r, a_m, tol), peers, 4 * item + 9 * item, out9))  # fmt: skip

    a_q = B.matrix_to_quat(m)
    peers = {}
    if f64:
        peers["scipy"] = lambda: SR.from_matrix(m).as_quat()
        if nq:
            peers["numpy-quaternion"] = lambda: np.roll(nq.as_float_array(nq.from_rotation_matrix(m)), -1, -1)  # fmt: skip
        if qn:
            peers["quaternionic"] = lambda: np.roll(np.asarray(qn.array.from_rotation_matrix(m)), -1, -1)  # fmt: skip
    ops.append(("matrix->quat (validated)", lambda: B.matrix_to_quat(m), lambda r: same_rot(r, a_q, tol), peers, (9 + 4) * item, out4))  # fmt: skip

    a_mul = B.quat_multiply(q, p)
    peers = {"numpy": lambda: np_qmul(q, p)}
    if f64:
        peers["scipy"] = lambda: (SR.from_quat(q) * SR.from_quat(p)).as_quat()
        if nq:
            qa, pa = nq.as_quat_array(qw), nq.as_quat_array(pw)
            peers["numpy-quaternion"] = lambda: np.roll(nq.as_float_array(qa * pa), -1, -1)
        if qn:
            qq, pq = qn.array(qw), qn.array(pw)
            peers["quaternionic"] = lambda: np.roll(np.asarray(qq * pq), -1, -1)
    ops.append(("multiply", lambda: B.quat_multiply(q, p), lambda r: same_rot(r, a_mul, tol), peers, 12 * item, out4))  # fmt: skip

    a_conj = B.quat_conjugate(q)
    sign = np.array([-1, -1, -1, 1], dtype)
    peers = {"numpy": lambda: q * sign}
    if nq and f64:
        qa = nq.as_quat_array(qw)
        peers["numpy-quaternion"] = lambda: np.conjugate(qa)
    ops.append(("conjugate", lambda: B.quat_conjugate(q), lambda r: close(_xyzw(r), a_conj, 0), peers, 8 * item, out4))  # fmt: skip

    # the multiplicative inverse and the normalisation: numpy-quaternion's ufuncs
    # (np.reciprocal, np.normalized) against the kernels that keep the extreme-magnitude path
    a_inv = B.quat_inverse(q)
    peers = {"numpy": lambda: q * sign / np.sum(q * q, axis=-1, keepdims=True)}
    if nq and f64:
        qa = nq.as_quat_array(qw)
        peers["numpy-quaternion"] = lambda: np.reciprocal(qa)
    ops.append(("inverse", lambda: B.quat_inverse(q), lambda r: close(_xyzw(r), a_inv, tol), peers, 8 * item, out4))  # fmt: skip
    p3 = p * dtype(3)
    a_nrm = B.quat_normalize(p3)
    peers = {"numpy": lambda: p3 / np.linalg.norm(p3, axis=-1, keepdims=True)}
    if nq and f64:
        pa3 = nq.as_quat_array(to_wxyz(p3))
        peers["numpy-quaternion"] = lambda: np.normalized(pa3)
    ops.append(("normalize", lambda: B.quat_normalize(p3), lambda r: close(_xyzw(r), a_nrm, tol), peers, 8 * item, out4))  # fmt: skip

    a_rot = B.quat_rotate(q, v)
    peers = {"numpy": lambda: np_rotate(q, v)}
    if f64:
        peers["scipy"] = lambda: SR.from_quat(q).apply(v)
    ops.append(("rotate vectors", lambda: B.quat_rotate(q, v), lambda r: close(r, a_rot, tol * 10), peers, 10 * item, out3))  # fmt: skip

    # One rotation, many vectors: NumPy's matmul with the matrix (BLAS) is the peer to beat.
    q1 = np.ascontiguousarray(q[0])
    r1 = B.quat_to_matrix(q1)
    a_rot1 = B.quat_rotate(q1, v)
    peers = {"numpy": lambda: v @ r1.T}
    if f64:
        s1 = SR.from_quat(q1)
        peers["scipy"] = lambda: s1.apply(v)
    ops.append(("rotate by one", lambda: B.quat_rotate(q1, v), lambda r: close(r, a_rot1, tol * 10), peers, 6 * item, out3))  # fmt: skip
    m41 = np.eye(4, dtype=dtype)
    m41[:3, :3] = r1
    peers = {"numpy": lambda: v @ r1.T}
    ops.append(("transform_vectors (1 matrix)", lambda: B.transform_vectors(m41, v), lambda r: close(r, a_rot1, tol * 10), peers, 6 * item, out3))  # fmt: skip
    if f64:
        # the classes (float64 only, as scipy's): their call overhead on top of the kernels
        ar1 = Rotation.from_quat(q1)
        peers = {"numpy": lambda: v @ r1.T, "scipy": lambda: s1.apply(v)}
        ops.append(("Rotation.apply (1 rotation)", lambda: ar1.apply(v), lambda r: close(r, a_rot1, tol * 10), peers, 6 * item, None))  # fmt: skip
        at1 = RigidTransform.from_matrix(m41)
        peers = {"numpy": lambda: v @ r1.T + m41[:3, 3]}
        srt = getattr(importlib.import_module("scipy.spatial.transform"), "RigidTransform", None)
        if srt is not None:
            st1 = srt.from_matrix(m41)
            peers["scipy"] = lambda: st1.apply(v)
        ops.append(("RigidTransform.apply (1)", lambda: at1.apply(v), lambda r: close(r, a_rot1, tol * 10), peers, 6 * item, None))  # fmt: skip

    a_sl = B.quat_slerp(q, p, t)
    peers = {"numpy": lambda: np_slerp(q, p, t)}
    # (numpy-quaternion's slerp_evaluate takes one scalar tau, not an array: not compared)
    if f64 and qn:
        # quaternionic follows the arc as given: flip p to the short way first (untimed)
        pshort = np.where(np.sum(q * p, axis=1, keepdims=True) < 0, -p, p)
        qq, pq = qn.array(to_wxyz(q)), qn.array(to_wxyz(pshort))
        peers["quaternionic"] = lambda: np.roll(np.asarray(qn.slerp(qq, pq, t)), -1, -1)
    ops.append(("slerp", lambda: B.quat_slerp(q, p, t), lambda r: same_rot(r, a_sl, tol * 100), peers, (4 + 4 + 1 + 4) * item, out4))  # fmt: skip

    a_rv = B.rotvec_to_quat(rv)
    peers = {"numpy": lambda: np_rotvec_to_quat(rv)}
    if f64:
        peers["scipy"] = lambda: SR.from_rotvec(rv).as_quat()
        if nq:
            peers["numpy-quaternion"] = lambda: np.roll(nq.as_float_array(nq.from_rotation_vector(rv)), -1, -1)  # fmt: skip
    ops.append(("rotvec->quat", lambda: B.rotvec_to_quat(rv), lambda r: same_rot(r, a_rv, tol), peers, (3 + 4) * item, out4))  # fmt: skip

    peers = {}
    if f64:
        peers["scipy"] = lambda: SR.from_quat(q).as_rotvec()
        if nq:
            qa = nq.as_quat_array(qw)
            peers["numpy-quaternion"] = lambda: nq.as_rotation_vector(qa)
    ops.append(("quat->rotvec", lambda: B.quat_to_rotvec(q), lambda r: same_rot(B.rotvec_to_quat(r), q, tol), peers, (4 + 3) * item, out3))  # fmt: skip

    peers = {"numpy": lambda: np_quat_to_euler_xyz(q)}
    if f64:
        peers["scipy"] = lambda: SR.from_quat(q).as_euler("xyz")
    ops.append(("quat->euler", lambda: B.quat_to_euler(q, "xyz"), lambda r: same_rot(B.euler_to_quat(r, "xyz"), q, tol * 10), peers, (4 + 3) * item, out3))  # fmt: skip

    a0, b0 = B.quat_slerp(q, p, 0.3), B.quat_slerp(q, p, 0.6)
    a_sq = B.quat_squad(q, p, a0, b0, t)
    peers = {
        "numpy": lambda: np_slerp(
            np_slerp(q, p, t, False), np_slerp(a0, b0, t, False), 2 * t * (1 - t), False
        )
    }
    ops.append(("squad", lambda: B.quat_squad(q, p, a0, b0, t), lambda r: same_rot(r, a_sq, tol * 100), peers, (4 * 4 + 1 + 4) * item, out4))  # fmt: skip

    mm = B.trs_matrix([1.0, 2.0, 3.0], q[0], [1.0, 2.0, 0.5]).astype(dtype)
    a_tp = B.transform_points(mm, v)
    peers = {"numpy": lambda: v @ mm[:3, :3].T + mm[:3, 3]}
    ops.append(("transform_points (1 matrix)", lambda: B.transform_points(mm, v), lambda r: close(r, a_tp, tol * 10), peers, 6 * item, out3))  # fmt: skip

    s3 = (rng.uniform(0.5, 2, (n, 3))).astype(dtype)
    a_trs = B.trs_matrix(v, q, s3)

    def np_trs() -> np.ndarray:
        m4 = np.zeros((n, 4, 4), dtype)
        m4[:, :3, :3] = np_to_matrix(q) * s3[:, None, :]
        m4[:, :3, 3] = v
        m4[:, 3, 3] = 1
        return m4

    ops.append(("trs_matrix", lambda: B.trs_matrix(v, q, s3), lambda r: close(r, a_trs, tol * 10), {"numpy": np_trs}, 10 * item + 16 * item, np.empty((n, 4, 4), dtype)))  # fmt: skip
    _OUT_CALLS["trs_matrix"] = lambda o: B.trs_matrix(v, q, s3, out=o)
    # the same calls writing into a preallocated output (the "out=" column)
    _OUT_CALLS.update(
        {
            "euler->quat": lambda o: B.euler_to_quat(ang, "xyz", out=o),
            "quat->matrix": lambda o: B.quat_to_matrix(q, out=o),
            "matrix->quat (validated)": lambda o: B.matrix_to_quat(m, out=o),
            "multiply": lambda o: B.quat_multiply(q, p, out=o),
            "conjugate": lambda o: B.quat_conjugate(q, out=o),
            "rotate vectors": lambda o: B.quat_rotate(q, v, out=o),
            "rotate by one": lambda o: B.quat_rotate(q1, v, out=o),
            "transform_vectors (1 matrix)": lambda o: B.transform_vectors(m41, v, out=o),
            "inverse": lambda o: B.quat_inverse(q, out=o),
            "normalize": lambda o: B.quat_normalize(p3, out=o),
            "slerp": lambda o: B.quat_slerp(q, p, t, out=o),
            "rotvec->quat": lambda o: B.rotvec_to_quat(rv, out=o),
            "quat->rotvec": lambda o: B.quat_to_rotvec(q, out=o),
            "quat->euler": lambda o: B.quat_to_euler(q, "xyz", out=o),
            "squad": lambda o: B.quat_squad(q, p, a0, b0, t, out=o),
            "transform_points (1 matrix)": lambda o: B.transform_points(mm, v, out=o),
        }
    )

    for name, arm, check, peers, stream, out in ops:
        if ONLY and not any(o in name for o in ONLY):
            continue
        # Above N = 10^6, a peer whose rate at a smaller N says one call would take over
        # PEER_BUDGET seconds is skipped (and named): some take ~20 µs per element.
        skipped = {
            pn: _RATES[(np.dtype(dtype).name, name, pn)] * n * 1e-9
            for pn in peers
            if n > 10**6
            and _RATES.get((np.dtype(dtype).name, name, pn), 0.0) * n * 1e-9 > PEER_BUDGET
        }
        peers = {pn: pf for pn, pf in peers.items() if pn not in skipped}
        for pn, pf in peers.items():
            check(pf())
        ta = best(arm, n)
        fl = sfl = ""
        if stream:
            # (a row without out=, a class's method, is put beside its floor by its fresh call)
            own = arm if out is None else lambda: arm_out(name, arm, out)
            calls = [own] + floor_calls(stream)
            if name in two_inputs:
                calls += streams_floor_calls(two_inputs[name])
            if n >= 10**7:
                # from DRAM whatever else runs: out= and its floors in alternating rounds
                tout, *floors = best_interleaved(calls, n)
            else:
                # Each alone, the floors right after the op: alternating them would evict
                # the op's arrays from the cache they fit in (at 10^6, L3: interleaved, op
                # and floor both ran at DRAM speed), and a floor measured once for the run
                # drifted with this VM's bandwidth (ratios 0.9 to 2.7 for unchanged kernels).
                tout, *floors = [best(c, n) for c in calls]
            if out is None:
                ta, tout = min(ta, tout), float("nan")
            fl = f"{min(floors[:2]):.2f}"
            sfl = f"{min(floors[2:]):.2f}" if name in two_inputs else ""
        elif out is None:
            tout = float("nan")
        else:
            tout = best(lambda: arm_out(name, arm, out), n)
        times = {pn: best(pf, n) for pn, pf in peers.items()}
        for pn, tp in times.items():
            _RATES[(np.dtype(dtype).name, name, pn)] = tp
        fastest = min(times, key=times.__getitem__) if times else "-"
        ratio = f"{times[fastest] / ta:.1f}x" if times else "-"
        rows.append(
            [
                f"{n:.0e}",
                np.dtype(dtype).name,
                name,
                f"{ta:.2f}",
                f"{tout:.2f}",
                " ".join(
                    [f"{k}={v:.1f}" for k, v in times.items()]
                    + [f"{k}=skipped(~{sec:.0f}s/call)" for k, sec in skipped.items()]
                ),
                fastest,
                ratio,
                fl,
                sfl,
            ]
        )
        print(" | ".join(rows[-1]), flush=True)


_OUT_CALLS: dict[str, Callable[[np.ndarray], Any]] = {}
# --only: the ops whose names contain one of these (all when empty)
ONLY: list[str] = []


def _xyzw(r: Any) -> np.ndarray:
    """A peer's result in armillary's (x, y, z, w) order: numpy-quaternion's arrays are
    (w, x, y, z) quaternions; plain arrays are returned as they are."""
    if nq is not None and isinstance(r, np.ndarray) and r.dtype == np.dtype(nq.quaternion):
        return np.roll(nq.as_float_array(r), -1, -1)
    return np.asarray(r)


# ns/element of each (dtype, op, peer) at the last N it ran, and the longest a single peer
# call may be expected to take (seconds) before it is skipped at a larger N.
_RATES: dict[tuple[str, str, str], float] = {}
PEER_BUDGET = 3.0


def arm_out(name: str, arm: Callable[[], Any], out: np.ndarray) -> Any:
    return _OUT_CALLS[name](out)


def scalar_table() -> list[list[str]]:
    rows = []
    q = Quaternion.euler(10.0, 20.0, 30.0)
    v = Vector3(1.0, 2.0, 3.0)
    m = Matrix4x4.trs(v, q, Vector3(1.0, 2.0, 3.0))
    cases: list[tuple[str, Callable[[], Any], Callable[[], Any] | None]] = [
        ("Quaternion.euler", lambda: Quaternion.euler(10.0, 20.0, 30.0), None),
        ("q * q", lambda: q * q, None),
        ("q * v", lambda: q * v, None),
        ("m.multiply_point", lambda: m.multiply_point(v), None),
        ("Matrix4x4.trs", lambda: Matrix4x4.trs(v, q, v), None),
    ]
    if glm:
        gq = glm.quat(glm.radians(glm.vec3(10, 20, 30)))
        gv = glm.vec3(1, 2, 3)
        gm = glm.translate(gv) * glm.mat4_cast(gq) * glm.scale(gv)
        g = [
            lambda: glm.quat(glm.radians(glm.vec3(10.0, 20.0, 30.0))),
            lambda: gq * gq,
            lambda: gq * gv,
            lambda: gm * glm.vec4(gv, 1.0),
            lambda: glm.translate(gv) * glm.mat4_cast(gq) * glm.scale(gv),
        ]
        cases = [(c[0], c[1], gf) for c, gf in zip(cases, g)]
    for name, a, gf in cases:
        # armillary and PyGLM in alternating rounds (best_interleaved): timed one after the
        # other, a drift of the machine gave either of them a 1.4x advantage in some runs
        if gf:
            ta, tg = best_interleaved(
                [lambda: [a() for _ in range(1000)], lambda: [gf() for _ in range(1000)]], 1000
            )
        else:
            ta, tg = best(lambda: [a() for _ in range(1000)], 1000), float("nan")
        rows.append([name, f"{ta:.0f}", f"{tg:.0f}", f"{tg / ta:.2f}x"])
    return rows


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--big", action="store_true", help="also N = 10^7")
    ap.add_argument("--quick", action="store_true", help="only N = 10^3 and 10^5")
    ap.add_argument("--only", default="", help="comma-separated parts of op names to run")
    ap.add_argument("--sizes", default="", help="comma-separated N (overrides the defaults)")
    args = ap.parse_args()
    ONLY.extend(x for x in args.only.split(",") if x)
    print(f"load average at start: {os.getloadavg()}")
    sizes = [10**3, 10**5] if args.quick else [10**3, 10**6] + ([10**7] if args.big else [])
    if args.sizes:
        sizes = [int(float(x)) for x in args.sizes.split(",")]
    print(
        "N | dtype | op | armillary ns/el | armillary out= ns/el | peers ns/el | fastest peer |"
        " speed-up vs fastest | copy floor ns/el | three-stream floor ns/el"
    )
    for n in sizes:
        for dtype in (np.float64, np.float32):
            rows: list[list[str]] = []
            run(n, dtype, rows)
    if not ONLY:
        print("\nscalar call latency (ns/call): op | armillary | PyGLM | PyGLM/armillary")
        for r in scalar_table():
            print(" | ".join(r))
    print(f"load average at end: {os.getloadavg()}")


if __name__ == "__main__":
    main()
