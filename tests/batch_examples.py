"""One example call of every function of :mod:`armillary.batch`, for the tests that run all
of them the same way (dask arrays, other array libraries): the arrays of each call (rows
of the right trailing shape) and its options."""

from __future__ import annotations

from typing import Any

import numpy as np


def _unit(rows: np.ndarray) -> np.ndarray:
    return rows / np.linalg.norm(rows, axis=-1, keepdims=True)


def example_calls(n: int = 50, seed: int = 0) -> dict[str, tuple[list[np.ndarray], dict[str, Any]]]:
    """``{function name: ([array arguments], {option: value})}`` for ``n`` rows each."""
    rng = np.random.default_rng(seed)
    q = _unit(rng.normal(size=(n, 4)))
    q2 = _unit(rng.normal(size=(n, 4)))
    q2 *= np.sign(np.sum(q * q2, axis=-1, keepdims=True))  # squad's keys: unflipped
    v = rng.normal(size=(n, 3))
    v2 = rng.normal(size=(n, 3))
    t = rng.uniform(size=n)
    m3 = np.stack([np.linalg.qr(rng.normal(size=(3, 3)))[0] for _ in range(n)])
    m3 *= np.sign(np.linalg.det(m3))[:, None, None]
    m4 = np.zeros((n, 4, 4))
    m4[:, :3, :3] = m3 * 2.0
    m4[:, :3, 3] = v
    m4[:, 3, 3] = 1.0
    aa = np.concatenate([v, t[:, None]], axis=-1)
    rigid = m4.copy()
    rigid[:, :3, :3] = m3
    e6 = np.concatenate([v * 0.5, v2], axis=-1)  # exp coordinates (ω, v)
    dq = np.concatenate([q, 0.5 * rng.normal(size=(n, 4))], axis=-1)
    return {
        "euler_to_quat": ([v], {"seq": "ZXY"}),
        "quat_to_euler": ([q], {"seq": "xyz", "degrees": True}),
        "unity_euler_to_quat": ([v * 90], {}),
        "quat_to_unity_euler": ([q], {}),
        "quat_to_matrix": ([q], {}),
        "matrix_to_quat": ([m3], {}),
        "quat_multiply": ([q, q2], {}),
        "quat_inverse": ([q], {}),
        "quat_conjugate": ([q], {}),
        "quat_normalize": ([q * 3], {}),
        "quat_rotate": ([q, v], {}),
        "quat_exp": ([q], {}),
        "quat_log": ([q], {}),
        "quat_canonical": ([q], {}),
        "quat_magnitude": ([q], {}),
        "quat_to_rotvec": ([q], {}),
        "rotvec_to_quat": ([v], {}),
        "quat_to_axis_angle": ([q], {}),
        "axis_angle_to_quat": ([aa], {}),
        "mrp_to_quat": ([v], {}),
        "quat_to_mrp": ([q], {}),
        "quat_slerp": ([q, q2, t], {}),
        "quat_nlerp": ([q, q2, t], {}),
        "quat_squad": ([q, q2, q2, q, t], {}),
        "trs_matrix": ([v, q, v2], {}),
        "transform_points": ([m4, v], {"projective": True}),
        "transform_vectors": ([m4, v], {}),
        "affine_inverse": ([m4], {}),
        "decompose_affine": ([m4], {}),
        "from_to_rotation": ([v, v2], {}),
        "look_rotation": ([v, v2], {}),
        "exp_coords_to_matrix": ([e6], {}),
        "matrix_to_exp_coords": ([rigid], {}),
        "components_to_matrix": ([v, q], {}),
        "dual_quat_to_matrix": ([dq], {}),
        "matrix_to_dual_quat": ([rigid], {}),
        "dual_quat_multiply": ([dq, dq[::-1].copy()], {}),
        "matrix_multiply": ([m4, rigid], {}),
        "rigid_inverse": ([rigid], {}),
        "gimbal_margin": ([q], {"seq": "XYZ"}),
    }


SEQUENCE_FUNCTIONS = frozenset({"angular_velocity", "quat_geodesic_mean", "quat_unflip"})
"""The functions over a whole sequence of rows (differences along an axis, a mean): NumPy
arrays only, not block by block (docs/arrays.md)."""
