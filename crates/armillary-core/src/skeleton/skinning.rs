//! Linear blend skinning: mesh vertices moved by the joints of a skin.
//!
//! glTF 2.0 specification §3.7.3 "Skins": a skin's joint `j` has the joint matrix
//!
//! ```text
//! jointMatrix[j] = globalTransform(joint node j) · inverseBindMatrix[j]
//! ```
//!
//! (§3.7.3.1 "Joint Hierarchy"; the inverse bind matrix takes the mesh into the joint's
//! space at the bind pose), and a vertex with position `v`, joint indices `J_k` and weights
//! `w_k` (the `JOINTS_n` / `WEIGHTS_n` attributes, §3.7.3.3 "Skinned Mesh Attributes") is
//! drawn at
//!
//! ```text
//! v' = Σ_k w_k · jointMatrix[J_k] · (v, 1)
//! ```
//!
//! the "skinMatrix" of the specification applied to the vertex. The weights are used as
//! given: a vertex whose weights do not sum to one is scaled by their sum (readers
//! normalise them, `armillary.interop.gltf` does and reports it).
//!
//! Each vertex is independent: the kernel runs serially below
//! [`crate::batch::PARALLEL_THRESHOLD`] vertices and in rayon's threads above.

use crate::{Error, Mat4, Real, Result};
use rayon::prelude::*;

/// One vertex's slices, walked in step: ((out, position), (joint indices, weights)).
type Vertex<'a, T> = ((&'a mut [T], &'a [T]), (&'a [u32], &'a [T]));

/// The joint matrices `world[j] · inverse_bind[j]` (glTF 2.0 §3.7.3.1).
///
/// # Examples
/// ```
/// use armillary_core::skeleton::skinning::joint_matrices;
/// use armillary_core::{Mat4, Vec3};
/// // A joint bound at x = 1 and now at x = 3: its joint matrix moves vertices by 2.
/// let bind_inv = Mat4::from_translation(Vec3::new(-1.0, 0.0, 0.0));
/// let world = Mat4::from_translation(Vec3::new(3.0, 0.0, 0.0));
/// let m = joint_matrices(&[world], &[bind_inv]).unwrap();
/// assert_eq!(m[0].transform_point(Vec3::zero()), Vec3::new(2.0, 0.0, 0.0));
/// ```
pub fn joint_matrices<T: Real>(
    world: &[Mat4<T>],
    inverse_bind: &[Mat4<T>],
) -> Result<Vec<Mat4<T>>> {
    if world.len() != inverse_bind.len() {
        return Err(Error::Invalid {
            arg: "inverse_bind_matrices",
            detail: format!(
                "{} inverse bind matrices for {} joints",
                inverse_bind.len(),
                world.len()
            ),
        });
    }
    if world.iter().chain(inverse_bind).any(|m| !m.is_finite()) {
        return Err(Error::NonFinite {
            arg: "joint_matrices",
        });
    }
    Ok(world
        .iter()
        .zip(inverse_bind)
        .map(|(w, b)| *w * *b)
        .collect())
}

/// Skinned positions `out[i] = Σ_c weights[i k + c] · joint_matrices[joints[i k + c]] ·
/// (positions[i], 1)` with `k` influences per vertex (glTF 2.0 §3.7.3.3).
///
/// `positions` and `out` are flat `(n, 3)` arrays (`3 n` numbers, vertex-major, so that a
/// NumPy array is used in place); `joints` and `weights` hold `n × k` entries. Errors: a
/// joint index out of range (naming the vertex), wrong lengths, non-finite positions,
/// weights or matrices.
///
/// # Examples
/// ```
/// use armillary_core::skeleton::skinning::linear_blend_skinning;
/// use armillary_core::{Mat4, Vec3};
/// // Half on a joint that stays, half on one moved 2 along y: the vertex moves 1.
/// let m = [Mat4::identity(), Mat4::from_translation(Vec3::new(0.0, 2.0, 0.0))];
/// let mut out = [0.0; 3];
/// linear_blend_skinning(&m, &[1.0, 0.0, 0.0], &[0, 1], &[0.5, 0.5], 2, &mut out).unwrap();
/// assert_eq!(out, [1.0, 1.0, 0.0]);
/// ```
pub fn linear_blend_skinning<T: Real>(
    joint_matrices: &[Mat4<T>],
    positions: &[T],
    joints: &[u32],
    weights: &[T],
    k: usize,
    out: &mut [T],
) -> Result<()> {
    if !positions.len().is_multiple_of(3) {
        return Err(Error::Invalid {
            arg: "positions",
            detail: format!("{} numbers are not (n, 3)", positions.len()),
        });
    }
    let n = positions.len() / 3;
    if k == 0 {
        return Err(Error::Invalid {
            arg: "joints",
            detail: "at least one influence per vertex is needed".to_string(),
        });
    }
    if joints.len() != n * k || weights.len() != n * k || out.len() != 3 * n {
        return Err(Error::Invalid {
            arg: "weights",
            detail: format!(
                "{} joint indices and {} weights for {n} vertices × {k} influences (out: {})",
                joints.len(),
                weights.len(),
                out.len()
            ),
        });
    }
    let m = joint_matrices.len();
    if let Some(i) = joints.iter().position(|&j| j as usize >= m) {
        return Err(Error::Invalid {
            arg: "joints",
            detail: format!(
                "vertex {} uses joint {}, but the skin has {m} joints",
                i / k,
                joints[i]
            ),
        });
    }
    if joint_matrices.iter().any(|mm| !mm.is_finite()) {
        return Err(Error::NonFinite {
            arg: "joint_matrices",
        });
    }
    if weights.iter().any(|w| !w.is_finite()) {
        return Err(Error::NonFinite { arg: "weights" });
    }
    if positions.iter().any(|p| !p.is_finite()) {
        return Err(Error::NonFinite { arg: "positions" });
    }
    // the upper 3x4 rows of each joint matrix, row-major: 12 numbers per joint
    let rows: Vec<[T; 12]> = joint_matrices
        .iter()
        .map(|a| {
            let m = &a.m; // column-major: m[row + 4 col]
            [
                m[0], m[4], m[8], m[12], m[1], m[5], m[9], m[13], m[2], m[6], m[10], m[14],
            ]
        })
        .collect();
    match k {
        // the common counts get a loop of fixed length (unrolled by the compiler)
        4 => run::<T, 4>(&rows, positions, joints, weights, out),
        8 => run::<T, 8>(&rows, positions, joints, weights, out),
        _ => run::<T, 0>(&rows, positions, joints, weights, out),
    }
    Ok(())
}

/// The skinning loop over checked inputs with `K` influences per vertex (`K = 0`: the
/// count `joints.len() / (positions.len() / 3)`, a loop of variable length).
fn run<T: Real, const K: usize>(
    rows: &[[T; 12]],
    positions: &[T],
    joints: &[u32],
    weights: &[T],
    out: &mut [T],
) {
    let n = positions.len() / 3;
    let k = if K == 0 { joints.len() / n.max(1) } else { K };
    // one vertex: each influence's matrix applied to (x, y, z, 1), weighted and summed
    // (three accumulators, kept in registers; the same sum as blending the matrices first)
    let skin = |((o, p), (js, ws)): Vertex<'_, T>| {
        let (x, y, z) = (p[0], p[1], p[2]);
        let (mut ox, mut oy, mut oz) = (T::zero(), T::zero(), T::zero());
        let kk = if K == 0 { js.len() } else { K };
        for c in 0..kk {
            let (r, w) = (&rows[js[c] as usize], ws[c]);
            ox += w * (r[0] * x + r[1] * y + r[2] * z + r[3]);
            oy += w * (r[4] * x + r[5] * y + r[6] * z + r[7]);
            oz += w * (r[8] * x + r[9] * y + r[10] * z + r[11]);
        }
        o[0] = ox;
        o[1] = oy;
        o[2] = oz;
    };
    if n < crate::batch::PARALLEL_THRESHOLD {
        out.chunks_exact_mut(3)
            .zip(positions.chunks_exact(3))
            .zip(joints.chunks_exact(k).zip(weights.chunks_exact(k)))
            .for_each(skin);
    } else {
        out.par_chunks_exact_mut(3)
            .zip(positions.par_chunks_exact(3))
            .zip(joints.par_chunks_exact(k).zip(weights.par_chunks_exact(k)))
            .with_min_len(4096)
            .for_each(skin);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Quat, Vec3};

    fn trs(t: Vec3<f64>, q: Quat<f64>) -> Mat4<f64> {
        Mat4::from_mat3_translation(&q.to_mat3(), t)
    }

    #[test]
    fn blend_equals_sum_of_transformed_points() {
        let q = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), 0.7);
        let m = [
            trs(Vec3::new(1.0, 2.0, 3.0), q),
            trs(Vec3::new(-1.0, 0.5, 0.0), q * q),
            Mat4::identity(),
        ];
        let pos: Vec<Vec3<f64>> = (0..50_000)
            .map(|i| Vec3::new(i as f64 * 1e-3, 1.0 - i as f64 * 2e-4, 0.25))
            .collect();
        let joints: Vec<u32> = (0..pos.len() * 2).map(|i| (i % 3) as u32).collect();
        let weights: Vec<f64> = (0..pos.len() * 2)
            .map(|i| if i % 2 == 0 { 0.3 } else { 0.7 })
            .collect();
        let flat: Vec<f64> = pos.iter().flat_map(|p| p.to_array()).collect();
        let mut out = vec![0.0; flat.len()];
        linear_blend_skinning(&m, &flat, &joints, &weights, 2, &mut out).unwrap();
        for (i, p) in pos.iter().enumerate() {
            let a = m[joints[2 * i] as usize].transform_point(*p);
            let b = m[joints[2 * i + 1] as usize].transform_point(*p);
            let want = a * weights[2 * i] + b * weights[2 * i + 1];
            let got = Vec3::new(out[3 * i], out[3 * i + 1], out[3 * i + 2]);
            assert!(got.max_abs_diff(want) < 1e-12, "{i}");
        }
    }

    #[test]
    fn errors_name_the_argument() {
        let m = [Mat4::<f32>::identity()];
        let p = [0.0f32; 3];
        let mut out = [0.0f32; 3];
        let e = linear_blend_skinning(&m, &p, &[1], &[1.0], 1, &mut out).unwrap_err();
        assert!(e.to_string().contains("vertex 0 uses joint 1"), "{e}");
        assert!(linear_blend_skinning(&m, &p, &[0, 0], &[1.0], 1, &mut out).is_err());
        assert!(linear_blend_skinning(&m, &p, &[0], &[f32::NAN], 1, &mut out).is_err());
        assert!(linear_blend_skinning(&m, &p, &[], &[], 0, &mut out).is_err());
        assert!(joint_matrices(&m, &[]).is_err());
    }
}
