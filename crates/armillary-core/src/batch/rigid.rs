//! Batch rigid motions (SE(3)), the kernels under `armillary.RigidTransform`: exponential
//! coordinates, dual quaternions, products and inverses of rigid 4x4 matrices.
//!
//! 4x4 matrices are rows of 16 in row order (as in [`super::transform`]); exponential
//! coordinates rows of 6 `(ω, v)`; dual quaternions rows of 8 `(real xyzw, dual xyzw)`.
//! Each row is computed by the core function named in the doc comment. See [`crate::batch`]
//! for the broadcasting and error rules.

use super::rotation::checked_quat;
use super::transform::{mat4_from_row, mat4_to_row};
use super::{map1, map2, map_rows, Arg, BatchResult, RowKernel};
use crate::rotation::{dual_quat, se3};
use crate::{Mat4, Quat, Real, Vec3};

/// `exp(ω, v)` as 4x4 matrices, by [`se3::exp_coords_to_matrix`].
///
/// # Examples
/// ```
/// use armillary_core::batch::rigid::exp_coords_to_matrix;
/// let mut m = [0.0_f64; 16];
/// exp_coords_to_matrix(&[0.0, 0.0, 0.0, 1.0, 2.0, 3.0], &mut m).unwrap();
/// assert_eq!((m[3], m[7], m[11], m[15]), (1.0, 2.0, 3.0, 1.0));
/// ```
pub fn exp_coords_to_matrix<T: Real>(e: &[T], out: &mut [T]) -> BatchResult {
    map1(e, "exp_coords", out, move |e: [T; 6]| {
        Ok(mat4_to_row(&se3::exp_coords_to_matrix(e)?))
    })
}

/// The rigid 4x4 matrices `[[R, t], [0, 1]]` of translations `t` (rows of 3) and
/// quaternions `q` (rows of 4, any non-zero norm): `R` is the rotation matrix of `q / |q|`
/// by [`Quat::to_rotation_mat3`], the bits of [`super::rotation::quat_to_matrix`]
/// (scipy's `RigidTransform.from_components(t, Rotation.from_quat(q))`). A zero `q` is an
/// error; NaN gives the NaN row.
///
/// # Examples
/// ```
/// use armillary_core::batch::rigid::components_to_matrix;
/// let h = 0.5_f64.sqrt();
/// let mut m = [0.0; 16];
/// components_to_matrix(&[5.0, 1.0, 0.0], &[0.0, 0.0, h, h], &mut m).unwrap(); // 90° about z
/// assert!((m[1] + 1.0).abs() < 1e-15 && (m[4] - 1.0).abs() < 1e-15);
/// assert_eq!((m[3], m[7], m[11], m[15]), (5.0, 1.0, 0.0, 1.0));
/// ```
pub fn components_to_matrix<T: Real>(t: &[T], q: &[T], out: &mut [T]) -> BatchResult {
    let args = (Arg::<T, 3>(t, "translation"), Arg::<T, 4>(q, "q"));
    map_rows(args, out, ComponentsToMatrix)
}

/// The row function of [`components_to_matrix`]: the branch-free rotation matrix
/// ([`Quat::to_rotation_mat3_reduced`]) and the checked one for zero, non-finite and
/// extreme quaternions.
struct ComponentsToMatrix;

impl<T: Real> RowKernel<([T; 3], [T; 4]), T, 16> for ComponentsToMatrix {
    #[inline(always)]
    fn fast(&self, (t, q): ([T; 3], [T; 4])) -> ([T; 16], bool) {
        let (r, valid) = Quat::from_array(q).to_rotation_mat3_reduced();
        let m = Mat4::from_mat3_translation(&r, Vec3::from_array(t));
        (mat4_to_row(&m), valid)
    }
    #[inline(always)]
    fn slow(&self, (t, q): ([T; 3], [T; 4])) -> crate::Result<[T; 16]> {
        let q = Quat::from_array(q);
        let t = Vec3::from_array(t);
        let m = q
            .to_rotation_mat3()
            .map(|r| mat4_to_row(&Mat4::from_mat3_translation(&r, t)));
        checked_quat(q, m)
    }
}

/// The exponential coordinates of rigid 4x4 matrices, by [`se3::matrix_to_exp_coords`].
pub fn matrix_to_exp_coords<T: Real>(m: &[T], out: &mut [T]) -> BatchResult {
    map1(m, "m", out, move |m: [T; 16]| {
        se3::matrix_to_exp_coords(&mat4_from_row(m))
    })
}

/// The 4x4 matrices of dual quaternions, normalised as scipy, by
/// [`dual_quat::dual_quat_to_matrix`].
pub fn dual_quat_to_matrix<T: Real>(dq: &[T], out: &mut [T]) -> BatchResult {
    map_rows(Arg::<T, 8>(dq, "dual_quat"), out, DualQuatToMatrix)
}

/// The row function of [`dual_quat_to_matrix`]: the branch-free normalisation
/// ([`dual_quat::DualQuat::normalize_as_scipy_reduced`]) and the checked one.
struct DualQuatToMatrix;

impl<T: Real> RowKernel<[T; 8], T, 16> for DualQuatToMatrix {
    #[inline(always)]
    fn fast(&self, d: [T; 8]) -> ([T; 16], bool) {
        let (d, valid) = dual_quat::DualQuat::from_array(d).normalize_as_scipy_reduced();
        (mat4_to_row(&d.to_mat4()), valid)
    }
    #[inline(always)]
    fn slow(&self, d: [T; 8]) -> crate::Result<[T; 16]> {
        Ok(mat4_to_row(&dual_quat::dual_quat_to_matrix(d)))
    }
}

/// The unit dual quaternions of rigid 4x4 matrices, by [`dual_quat::matrix_to_dual_quat`].
pub fn matrix_to_dual_quat<T: Real>(m: &[T], out: &mut [T]) -> BatchResult {
    map1(m, "m", out, move |m: [T; 16]| {
        Ok(dual_quat::matrix_to_dual_quat(&mat4_from_row(m)))
    })
}

/// Dual-quaternion products `a b` (the motion `b`, then `a`), by
/// `DualQuat`'s product.
pub fn dual_quat_multiply<T: Real>(a: &[T], b: &[T], out: &mut [T]) -> BatchResult {
    map2((a, "a"), (b, "b"), out, move |a: [T; 8], b: [T; 8]| {
        let (a, b) = (
            dual_quat::DualQuat::from_array(a),
            dual_quat::DualQuat::from_array(b),
        );
        Ok((a * b).to_array())
    })
}

/// 4x4 matrix products `a b` (`b` applied first), by `Mat4`'s product.
pub fn matrix_multiply<T: Real>(a: &[T], b: &[T], out: &mut [T]) -> BatchResult {
    map2((a, "a"), (b, "b"), out, move |a: [T; 16], b: [T; 16]| {
        Ok(mat4_to_row(&(mat4_from_row(a) * mat4_from_row(b))))
    })
}

/// Inverses of rigid 4x4 matrices, `[Rᵀ, −Rᵀ t; 0 0 0 1]` (the upper 3x3 taken as a
/// rotation: no matrix inverse, so no singular case).
pub fn rigid_inverse<T: Real>(m: &[T], out: &mut [T]) -> BatchResult {
    map1(m, "m", out, move |a: [T; 16]| {
        let m = mat4_from_row(a);
        let rt = m.upper3().transpose();
        let t = -rt.mul_vec(m.translation());
        Ok(mat4_to_row(&Mat4::from_mat3_translation(&rt, t)))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernels_round_trip_and_invert() {
        let e = [
            0.3, -0.2, 1.1, 1.0, -2.0, 0.5, 0.0, 0.0, 1e-9, 0.0, 0.0, 0.0_f64,
        ];
        let mut m = [0.0; 32];
        exp_coords_to_matrix(&e, &mut m).unwrap();
        let mut back = [0.0; 12];
        matrix_to_exp_coords(&m, &mut back).unwrap();
        assert!(back.iter().zip(e).all(|(a, b)| (a - b).abs() < 1e-14));
        let mut dq = [0.0; 16];
        matrix_to_dual_quat(&m, &mut dq).unwrap();
        let mut m2 = [0.0; 32];
        dual_quat_to_matrix(&dq, &mut m2).unwrap();
        assert!(m.iter().zip(m2).all(|(a, b)| (a - b).abs() < 1e-14));
        let mut inv = [0.0; 32];
        rigid_inverse(&m, &mut inv).unwrap();
        let mut id = [0.0; 32];
        matrix_multiply(&m, &inv, &mut id).unwrap();
        for (i, x) in id.iter().enumerate() {
            let want = if (i % 16) % 5 == 0 { 1.0 } else { 0.0 };
            assert!((x - want).abs() < 1e-15);
        }
        // the dual-quaternion product is the matrix product
        let mut dq2 = [0.0; 16];
        dual_quat_multiply(&dq, &dq, &mut dq2).unwrap();
        let mut mm = [0.0; 32];
        matrix_multiply(&m, &m, &mut mm).unwrap();
        dual_quat_to_matrix(&dq2, &mut m2).unwrap();
        assert!(mm.iter().zip(m2).all(|(a, b)| (a - b).abs() < 1e-14));
        let bad = [f64::NAN, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0];
        // NaN propagates (the batch rule)
        dual_quat_to_matrix(&bad, &mut m2[..16]).unwrap();
        assert!(m2[..12].iter().all(|x| x.is_nan()));
    }

    #[test]
    fn dual_quat_rows_equal_the_scalar_function_on_every_path() {
        // ordinary, zero real part (identity rotation), tiny and huge real parts (the
        // checked path), NaN; 70 rows so that one block is fast and one has checked rows
        let special = [
            [0.1, -0.2, 0.3, 0.9, 0.5, 0.1, -0.3, 0.2],
            [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 0.0],
            [1e-300, 0.0, 0.0, 1e-300, 1.0, 0.0, 0.0, 0.0],
            [1e300, 0.0, 0.0, 1e300, 0.0, 1e300, 0.0, 0.0],
        ];
        let mut dq: Vec<f64> = Vec::new();
        for i in 0..70 {
            let r = if i >= 64 {
                special[i % 4]
            } else {
                special[0].map(|x| x * (1.0 + i as f64))
            };
            dq.extend(r);
        }
        dq[8 * 66] = f64::NAN;
        let mut m = vec![0.0; 16 * 70];
        dual_quat_to_matrix(&dq, &mut m).unwrap();
        for i in 0..70 {
            let d: [f64; 8] = dq[8 * i..8 * i + 8].try_into().unwrap();
            let want = mat4_to_row(&dual_quat::dual_quat_to_matrix(d));
            let got = &m[16 * i..16 * i + 16];
            assert!(
                got.iter()
                    .zip(want)
                    .all(|(a, b)| a.to_bits() == b.to_bits()),
                "{i}"
            );
        }
    }
}
