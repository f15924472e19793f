"""Accuracy of armillary's rotation conversions against an mpmath reference, beside scipy.

Run from the repository root::

    PYTHONPATH=python .venv/bin/python scripts/accuracy.py [N] [--seed S]

It writes ``docs/accuracy.md``: the generated table first, then the hand-written sections
(those from the first ``## `` heading on) of the file it replaces, kept as they are. The
draws come from NumPy's generator seeded with ``--seed`` (default :data:`SEED`), so a run
with the same N and seed measures the same inputs. Every input is a float64 value; the
reference is the exact conversion of that same float input, evaluated with mpmath at 50
significant digits. Errors are reported in units of the float64 machine epsilon
ε = 2⁻⁵² ≈ 2.22e-16 ("ulps of 1" for absolute errors of unit-scale quantities, "relative
ulps" for relative errors).
``tests/test_accuracy_smoke.py`` runs a reduced version through :func:`run`.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
import warnings
from pathlib import Path

import mpmath as mp
import numpy as np
from scipy.spatial.transform import Rotation

import armillary as ar

mp.mp.dps = 50
EPS = 2.0**-52
TB = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]
PROPER = ["XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQS = TB + PROPER + [s.lower() for s in TB + PROPER]
SEED = 20240607  # the default seed of the draws


# ------------------------------------------------------------- mpmath reference


def mq_mul(p, q):
    px, py, pz, pw = p
    qx, qy, qz, qw = q
    return (
        pw * qx + px * qw + py * qz - pz * qy,
        pw * qy + py * qw + pz * qx - px * qz,
        pw * qz + pz * qw + px * qy - py * qx,
        pw * qw - px * qx - py * qy - pz * qz,
    )


def mq_axis(axis: int, angle):
    v = [mp.mpf(0)] * 4
    v[axis] = mp.sin(mp.mpf(angle) / 2)
    v[3] = mp.cos(mp.mpf(angle) / 2)
    return tuple(v)


def m_euler_quat(angles, seq):
    qs = [mq_axis("xyz".index(c.lower()), a) for c, a in zip(seq, angles)]
    if seq.isupper():
        return mq_mul(mq_mul(qs[0], qs[1]), qs[2])
    return mq_mul(mq_mul(qs[2], qs[1]), qs[0])


def m_normalize(q):
    n = mp.sqrt(sum(mp.mpf(c) ** 2 for c in q))
    return tuple(mp.mpf(c) / n for c in q)


def m_rot_angle(p, q):
    """Rotation angle between two unit quaternions, sign-insensitive (mpmath)."""
    d = mq_mul((-p[0], -p[1], -p[2], p[3]), q)
    return 2 * mp.atan2(mp.sqrt(d[0] ** 2 + d[1] ** 2 + d[2] ** 2), abs(d[3]))


def m_matrix(q):
    x, y, z, w = q
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ]


def m_rotvec_quat(v):
    v = [mp.mpf(c) for c in v]
    t = mp.sqrt(sum(c * c for c in v))
    if t == 0:
        return (mp.mpf(0),) * 3 + (mp.mpf(1),)
    k = mp.sin(t / 2) / t
    return (v[0] * k, v[1] * k, v[2] * k, mp.cos(t / 2))


def m_quat_rotvec(q):
    q = m_normalize(q)
    if q[3] < 0:
        q = tuple(-c for c in q)
    n = mp.sqrt(q[0] ** 2 + q[1] ** 2 + q[2] ** 2)
    if n == 0:
        return (mp.mpf(0),) * 3
    k = 2 * mp.atan2(n, q[3]) / n
    return (q[0] * k, q[1] * k, q[2] * k)


# ------------------------------------------------------------------ metrics


def abs_quat_err(got, ref) -> float:
    """max |component error| after aligning the sign (double cover), in ε."""
    g = [mp.mpf(float(c)) for c in got]
    e1 = max(abs(a - b) for a, b in zip(g, ref))
    e2 = max(abs(a + b) for a, b in zip(g, ref))
    return float(min(e1, e2)) / EPS


def rel_vec_err(got, ref) -> float:
    """|got − ref| / |ref| for 3-vectors, in ε (0 when both are zero)."""
    d = mp.sqrt(sum((mp.mpf(float(a)) - b) ** 2 for a, b in zip(got, ref)))
    n = mp.sqrt(sum(b * b for b in ref))
    return float(d / n) / EPS if n != 0 else float(d) / EPS


def rel_quat_vec_err(got, ref) -> float:
    """Relative error of the vector part (sign-aligned with the reference), in ε."""
    g = [float(c) for c in got]
    if sum(a * float(b) for a, b in zip(g, ref)) < 0:
        g = [-c for c in g]
    return rel_vec_err(g[:3], ref[:3])


def abs_mat_err(got, ref) -> float:
    return (
        max(float(abs(mp.mpf(float(got[i][j])) - ref[i][j])) for i in range(3) for j in range(3))
        / EPS
    )


# ------------------------------------------------------------------- inputs


def euler_inputs(rng, n):
    """(category, seq, angles in radians) triples."""
    out = []
    for _ in range(n):
        seq = SEQS[rng.integers(len(SEQS))]
        proper = seq[0].lower() == seq[2].lower()
        a, c = rng.uniform(-math.pi, math.pi, 2)
        out.append(("generic", seq, (a, rng.uniform(0.05, 3.0) * (1 if proper else 0.5), c)))
        d = 10.0 ** rng.uniform(-12, -4) * rng.choice([-1, 1])
        mid = (d if rng.random() < 0.5 else math.pi - d) if proper else math.pi / 2 - abs(d)
        if not proper and rng.random() < 0.5:
            mid = -mid
        out.append(("near gimbal lock (margin 1e-12..1e-4 rad)", seq, (a, mid, c)))
        t = 10.0 ** rng.uniform(-12, -8, 3) * rng.choice([-1, 1], 3)
        if proper:
            t[1] = abs(t[1])
        out.append(("tiny angles 1e-12..1e-8 rad", seq, tuple(t)))
    return out


def unit_quats(rng, n):
    out = []
    for _ in range(n):
        q = rng.normal(size=4)
        out.append(("generic", q / np.linalg.norm(q)))
        v = rng.normal(size=3)
        v /= np.linalg.norm(v)
        w = 10.0 ** rng.uniform(-12, -3) * rng.choice([-1, 1])
        s = math.sqrt(1 - w * w)
        out.append(("near 180° (|w| 1e-12..1e-3)", np.array([*(v * s), w])))
        t = 10.0 ** rng.uniform(-12, -8)
        out.append(
            ("tiny angles 1e-12..1e-8 rad", np.array([*(v * math.sin(t / 2)), math.cos(t / 2)]))
        )
        # nearly equal quaternions: the relative rotation q1⁻¹ q2, formed in float64
        q1 = rng.normal(size=4)
        q1 /= np.linalg.norm(q1)
        dq = Rotation.from_rotvec(v * 10.0 ** rng.uniform(-10, -6))
        q2 = (Rotation.from_quat(q1) * dq).as_quat()
        rel = (Rotation.from_quat(q1).inv() * Rotation.from_quat(q2)).as_quat()
        out.append(("q1⁻¹q2 of nearly equal q1, q2 (1e-10..1e-6)", rel))
    return out


def rotvec_inputs(rng, n):
    out = []
    for _ in range(n):
        v = rng.normal(size=3)
        v /= np.linalg.norm(v)
        out.append(("generic |v| < π", v * rng.uniform(0.01, math.pi)))
        out.append(("near 180° (π − 1e-12..1e-3)", v * (math.pi - 10.0 ** rng.uniform(-12, -3))))
        out.append(("tiny angles 1e-12..1e-8 rad", v * 10.0 ** rng.uniform(-12, -8)))
    return out


# -------------------------------------------------------------- conversions


def measure(rows: dict, conv: str, cat: str, metric: str, arm: float, sci: float) -> None:
    key = (conv, cat, metric)
    a, s = rows.get(key, (0.0, 0.0))
    rows[key] = (max(a, arm), max(s, sci))


def run(n: int = 400, seed: int = SEED) -> list[tuple[str, str, str, float, float]]:
    """Measure every conversion on ``n`` draws of each input family.

    Returns rows ``(conversion, inputs, metric, armillary max error, scipy max error)``
    with errors in units of ε.
    """
    rng = np.random.default_rng(seed)
    rows: dict = {}
    warnings.simplefilter("ignore", UserWarning)  # scipy's gimbal-lock warning

    # Euler -> quaternion, Euler -> matrix, and quaternion -> Euler (rotation error)
    for cat, seq, angles in euler_inputs(rng, n):
        ref = m_euler_quat(angles, seq)
        qa = ar.conversions.euler_to_quat(angles, seq, degrees=False)
        rs = Rotation.from_euler(seq, angles)
        qs = rs.as_quat()
        measure(rows, "euler → quat", cat, "abs, ε", abs_quat_err(qa, ref), abs_quat_err(qs, ref))
        if cat.startswith("tiny"):
            measure(
                rows,
                "euler → quat",
                cat,
                "rel. vector part, ε",
                rel_quat_vec_err(qa, ref),
                rel_quat_vec_err(qs, ref),
            )
        mref = m_matrix(ref)
        measure(
            rows,
            "euler → matrix",
            cat,
            "abs, ε",
            abs_mat_err(ar.conversions.euler_to_matrix(angles, seq, degrees=False), mref),
            abs_mat_err(rs.as_matrix(), mref),
        )
        # quat -> euler on the float quaternion: how far is the rotation of the returned
        # angles (evaluated exactly) from the input rotation?
        qin = m_normalize([float(c) for c in qs])
        ea = ar.conversions.quat_to_euler(qs, seq, degrees=False)
        es = Rotation.from_quat(qs).as_euler(seq)
        measure(
            rows,
            "quat → euler",
            cat,
            "rotation error, ε rad",
            float(m_rot_angle(qin, m_euler_quat(ea, seq))) / EPS,
            float(m_rot_angle(qin, m_euler_quat(es, seq))) / EPS,
        )
        # matrix -> euler, from the rounded matrix of the exact rotation
        m = np.array([[float(e) for e in r] for r in mref])
        ea = ar.conversions.matrix_to_euler(m, seq, degrees=False)
        es = Rotation.from_matrix(m).as_euler(seq)
        measure(
            rows,
            "matrix → euler",
            cat,
            "rotation error, ε rad",
            float(m_rot_angle(ref, m_euler_quat(ea, seq))) / EPS,
            float(m_rot_angle(ref, m_euler_quat(es, seq))) / EPS,
        )

    # matrix -> quat and quaternion -> rotvec / axis-angle
    for cat, q in unit_quats(rng, n):
        mqx = m_normalize(q)
        m = np.array([[float(e) for e in r] for r in m_matrix(mqx)])
        measure(
            rows,
            "matrix → quat",
            cat,
            "abs, ε",
            abs_quat_err(ar.matrix_to_quat(m), mqx),
            abs_quat_err(Rotation.from_matrix(m).as_quat(), mqx),
        )
        measure(
            rows,
            "quat → matrix",
            cat,
            "abs, ε",
            abs_mat_err(ar.quat_to_matrix(q), m_matrix(mqx)),
            abs_mat_err(Rotation.from_quat(q).as_matrix(), m_matrix(mqx)),
        )
        ref = m_quat_rotvec(q)
        measure(
            rows,
            "quat → rotvec",
            cat,
            "relative, ε",
            rel_vec_err(list(ar.quat_to_rotvec(q)), ref),
            rel_vec_err(Rotation.from_quat(q).as_rotvec(), ref),
        )
        axis, ang = ar.conversions.quat_to_axis_angle(q, degrees=False)
        rv = [c * ang for c in axis]
        r = Rotation.from_quat(q)
        measure(
            rows,
            "quat → axis/angle (as θ·axis)",
            cat,
            "relative, ε",
            rel_vec_err(rv, ref),
            rel_vec_err(r.as_rotvec(), ref),
        )

    # rotvec -> quat, rotvec/axis-angle -> matrix
    for cat, v in rotvec_inputs(rng, n):
        ref = m_rotvec_quat(v)
        qa, rs = ar.rotvec_to_quat(v), Rotation.from_rotvec(v)
        measure(
            rows,
            "rotvec → quat",
            cat,
            "abs, ε",
            abs_quat_err(qa, ref),
            abs_quat_err(rs.as_quat(), ref),
        )
        measure(
            rows,
            "rotvec → quat",
            cat,
            "rel. vector part, ε",
            rel_quat_vec_err(qa, ref),
            rel_quat_vec_err(rs.as_quat(), ref),
        )
        mref = m_matrix(ref)
        measure(
            rows,
            "rotvec → matrix",
            cat,
            "abs, ε",
            abs_mat_err(ar.rotvec_to_matrix(v), mref),
            abs_mat_err(rs.as_matrix(), mref),
        )
        theta = float(np.linalg.norm(v))
        axis = v / theta
        aref = m_rotvec_quat([mp.mpf(float(c)) * mp.mpf(theta) for c in axis])
        # axis/angle: compare with scipy's from_rotvec(axis * angle)
        measure(
            rows,
            "axis/angle → quat",
            cat,
            "abs, ε",
            abs_quat_err(ar.conversions.axis_angle_to_quat(axis, theta, degrees=False), aref),
            abs_quat_err(Rotation.from_rotvec(axis * theta).as_quat(), aref),
        )
        measure(
            rows,
            "axis/angle → matrix (Rodrigues)",
            cat,
            "abs, ε",
            abs_mat_err(
                ar.conversions.axis_angle_to_matrix(axis, theta, degrees=False), m_matrix(aref)
            ),
            abs_mat_err(Rotation.from_rotvec(axis * theta).as_matrix(), m_matrix(aref)),
        )
    return [(c, i, m, a, s) for (c, i, m), (a, s) in rows.items()]


def markdown(rows, n: int, seconds: float, seed: int = SEED) -> str:
    lines = [
        "# Accuracy of the rotation conversions",
        "",
        "Generated by `scripts/accuracy.py` (do not edit by hand). Each input is a float64",
        "value; the reference is the exact conversion of that same input computed with",
        f"mpmath at 50 digits. {n} draws per input family and conversion (Euler families",
        f"cycle through all 24 sequences; NumPy's generator seeded with {seed}). Errors",
        "are maxima in units of ε = 2⁻⁵² ≈ 2.22e-16:",
        "*abs* = absolute error of unit-scale components (quaternions, matrices);",
        "*relative* = |error| / |reference| of a vector; *rotation error* = the angle",
        "(radians) between the input rotation and the rotation of the returned Euler angles",
        "(Euler angles themselves are ill-conditioned near gimbal lock).",
        f"scipy {__import__('scipy').__version__}; run time {seconds:.0f} s.",
        "",
        "| conversion | inputs | metric | armillary | scipy | armillary ≤ scipy |",
        "| --- | --- | --- | ---: | ---: | :---: |",
    ]
    for conv, cat, metric, a, s in rows:
        ok = "yes" if a <= s else f"no (+{a - s:.2g} ε)"
        lines.append(f"| {conv} | {cat} | {metric} | {a:.3g} | {s:.3g} | {ok} |")
    lines += [
        "",
        "Notes. Near gimbal lock scipy snaps to the lock whenever the middle angle is within",
        "1e-7 rad of it (third angle set to 0) and so loses up to ~1e-7 rad of rotation;",
        "armillary snaps only within 64 ε and otherwise returns all three angles. The",
        "Tait–Bryan middle angle is computed as atan2 of exact quadratic forms, so tiny angles",
        "keep their relative precision. The last column is strict: where armillary is above",
        "scipy it says by how much (both are maxima over random draws, so differences of a",
        "fraction of an ε between two sub-3-ε errors are within sampling noise).",
        "",
    ]
    return "\n".join(lines)


def hand_written(text: str) -> str:
    """The hand-written sections of an existing ``docs/accuracy.md``: from its first
    ``## `` heading on (the generated part has none), or nothing."""
    lines = text.splitlines(keepends=True)
    for i, line in enumerate(lines):
        if line.startswith("## "):
            return "".join(lines[i:])
    return ""


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description="Write docs/accuracy.md.")
    ap.add_argument("n", nargs="?", type=int, default=1000, help="draws per family")
    ap.add_argument("--seed", type=int, default=SEED, help="seed of NumPy's generator")
    args = ap.parse_args(argv[1:])
    t0 = time.perf_counter()
    rows = run(args.n, args.seed)
    dt = time.perf_counter() - t0
    text = markdown(rows, args.n, dt, args.seed)
    out = Path(__file__).resolve().parent.parent / "docs" / "accuracy.md"
    kept = hand_written(out.read_text(encoding="utf-8")) if out.exists() else ""
    out.write_text(text + ("\n" + kept if kept else ""), encoding="utf-8")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
