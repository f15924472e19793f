//! Batch 4x4 transforms: TRS composition, point and vector transforms, affine inverses.
//!
//! 4x4 matrices are rows of 16 in row order (`m[4 r + c]`, NumPy's `(4, 4)` C order, the
//! layout of `np.asarray(Matrix4x4)`); points and vectors rows of 3, quaternions rows of 4.
//! Each row is computed by the core function named in the doc comment. See [`crate::batch`]
//! for the broadcasting and error rules.

use super::{map1, map2, map3, row, BatchResult};
use crate::{affine, unity, Error, Mat4, Quat, Real, Vec3};

/// A row-major 4x4 row as a `Mat4` (also for [`super::rigid`]).
#[inline(always)]
pub(super) fn mat4_from_row<T: Real>(a: [T; 16]) -> Mat4<T> {
    let r = |i: usize| [a[4 * i], a[4 * i + 1], a[4 * i + 2], a[4 * i + 3]];
    Mat4::from_rows([r(0), r(1), r(2), r(3)])
}

/// A `Mat4` as a row-major row of 16 (also for [`super::rigid`]).
#[inline(always)]
pub(super) fn mat4_to_row<T: Real>(m: &Mat4<T>) -> [T; 16] {
    let mut o = [T::zero(); 16];
    for (r, row) in m.to_rows().iter().enumerate() {
        o[4 * r..4 * r + 4].copy_from_slice(row);
    }
    o
}

/// The factors `M = T · R · S · H` of affine 4x4 matrices, by [`affine::decompose`]: rows of
/// 13, `(translation 3, rotation quaternion 4, scale 3, shear xy xz yz 3)`. A projective or
/// singular matrix is an error naming its row; a non-finite one gives the NaN row.
///
/// # Examples
/// ```
/// use armillary_core::batch::transform::{decompose_affine, trs_matrix};
/// let mut m = [0.0_f64; 16];
/// trs_matrix(&[1.0, 2.0, 3.0], &[0.0, 0.0, 0.0, 1.0], &[2.0, 3.0, 4.0], &mut m).unwrap();
/// let mut d = [0.0; 13];
/// decompose_affine(&m, &mut d).unwrap();
/// assert_eq!(d, [1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 0.0, 0.0, 0.0]);
/// ```
pub fn decompose_affine<T: Real>(m: &[T], out: &mut [T]) -> BatchResult {
    map1(m, "m", out, move |a: [T; 16]| {
        let d = affine::decompose(&mat4_from_row(a))?;
        let (t, q, s, h) = (d.translation, d.rotation, d.scale, d.shear);
        Ok([
            t.x, t.y, t.z, q.x, q.y, q.z, q.w, s.x, s.y, s.z, h.x, h.y, h.z,
        ])
    })
}

/// `Matrix4x4.TRS(t, q, s)` per row (translation, quaternion as given, scale), by
/// [`unity::matrix4x4::trs`].
///
/// # Examples
/// ```
/// use armillary_core::batch::transform::trs_matrix;
/// let mut m = [0.0_f64; 16];
/// trs_matrix(&[1.0, 2.0, 3.0], &[0.0, 0.0, 0.0, 1.0], &[2.0, 2.0, 2.0], &mut m).unwrap();
/// assert_eq!((m[0], m[3], m[7], m[11], m[15]), (2.0, 1.0, 2.0, 3.0, 1.0));
/// ```
pub fn trs_matrix<T: Real>(t: &[T], q: &[T], s: &[T], out: &mut [T]) -> BatchResult {
    map3(
        (t, "t"),
        (q, "q"),
        (s, "s"),
        out,
        move |t: [T; 3], q: [T; 4], s: [T; 3]| {
            let m = unity::matrix4x4::trs(
                Vec3::from_array(t),
                Quat::from_array(q),
                Vec3::from_array(s),
            );
            Ok(mat4_to_row(&m))
        },
    )
}

/// One matrix (or any value computed once, `one`) applied to every row of 3 of `p`:
/// `out[i] = f(&one, p[i])`. The loop of every "one transform, many vectors" kernel (the
/// point and vector transforms with one 4x4, [`super::rotation::quat_rotate`] with one
/// quaternion): `one` is captured by value (`move`), so that its numbers stay in registers
/// and the row loop vectorises across rows (see `ARCHITECTURE.md`, "Batch loops vectorise
/// by construction"); outputs of `STREAM_BYTES` or more are written with non-temporal stores
/// by the row loop (`batch/map.rs`).
#[inline(always)]
pub(crate) fn apply_one<T: Real, M, F>(
    one: M,
    p: &[T],
    arg: &'static str,
    out: &mut [T],
    f: F,
) -> BatchResult
where
    M: Copy + Sync,
    F: Fn(&M, Vec3<T>) -> Vec3<T> + Sync,
{
    map1(p, arg, out, move |p: [T; 3]| {
        Ok(f(&one, Vec3::from_array(p)).to_array())
    })
}

/// Shared loop of the point and vector transforms: one matrix (parsed once, [`apply_one`])
/// or one per row.
fn transform3<T: Real, F>(m: &[T], p: &[T], arg: &'static str, out: &mut [T], f: F) -> BatchResult
where
    F: Fn(&Mat4<T>, Vec3<T>) -> Vec3<T> + Sync,
{
    if m.len() == 16 {
        apply_one(mat4_from_row(row(m, 0)), p, arg, out, f)
    } else {
        map2((m, "m"), (p, arg), out, move |m: [T; 16], p: [T; 3]| {
            Ok(f(&mat4_from_row(m), Vec3::from_array(p)).to_array())
        })
    }
}

/// Points transformed by 4x4 matrices: affine `A p + t` (Unity's `MultiplyPoint3x4`, by
/// [`unity::matrix4x4::multiply_point3x4`]), or with `projective` the full product divided
/// by `w'` (`MultiplyPoint`, by [`unity::matrix4x4::multiply_point`]).
pub fn transform_points<T: Real>(m: &[T], p: &[T], projective: bool, out: &mut [T]) -> BatchResult {
    if projective {
        transform3(m, p, "p", out, |m, p| {
            unity::matrix4x4::multiply_point(m, p)
        })
    } else {
        transform3(m, p, "p", out, |m, p| {
            unity::matrix4x4::multiply_point3x4(m, p)
        })
    }
}

/// Directions transformed by the upper 3x3 of 4x4 matrices (Unity's `MultiplyVector`), by
/// [`unity::matrix4x4::multiply_vector`].
pub fn transform_vectors<T: Real>(m: &[T], v: &[T], out: &mut [T]) -> BatchResult {
    transform3(m, v, "v", out, |m, v| {
        unity::matrix4x4::multiply_vector(m, v)
    })
}

/// Inverses of affine 4x4 matrices (`[A⁻¹, −A⁻¹ t; 0, 1]`, the last row taken as
/// (0, 0, 0, 1)), by [`unity::matrix4x4::inverse3d_affine`]; a singular `A` is an error.
pub fn affine_inverse<T: Real>(m: &[T], out: &mut [T]) -> BatchResult {
    map1(m, "m", out, move |a: [T; 16]| {
        let m = mat4_from_row(a);
        match unity::matrix4x4::inverse3d_affine(&m) {
            (true, r) => Ok(mat4_to_row(&r)),
            (false, _) if !m.is_finite() => Err(Error::NonFinite { arg: "m" }),
            (false, _) => Err(Error::Singular { arg: "m" }),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trs_points_and_inverse_round_trip() {
        let q = Quat::new(0.1, 0.2, 0.3, 0.9_f64)
            .try_normalize()
            .unwrap()
            .to_array();
        let mut m = [0.0; 16];
        trs_matrix(&[1.0, -2.0, 0.5], &q, &[2.0, 3.0, 0.5], &mut m).unwrap();
        let mut inv = [0.0; 16];
        affine_inverse(&m, &mut inv).unwrap();
        let pts = [1.0, 2.0, 3.0, -4.0, 0.0, 0.25];
        let (mut a, mut b) = ([0.0; 6], [0.0; 6]);
        transform_points(&m, &pts, false, &mut a).unwrap();
        transform_points(&inv, &a, true, &mut b).unwrap();
        for (x, y) in b.iter().zip(pts) {
            assert!((x - y).abs() < 1e-14);
        }
        let mut zero = [0.0; 16];
        zero[15] = 1.0;
        assert_eq!(
            affine_inverse(&zero, &mut inv).unwrap_err().error,
            Error::Singular { arg: "m" }
        );
    }
}
