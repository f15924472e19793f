//! Affine building blocks of the lecture beyond T, R, S: reflections, shears, and an exact
//! decomposition of an affine matrix into translation, rotation, scale and shear.
//!
//! The lecture ("Matrix Representation") counts the 9 numbers of a 3x3 matrix as 3 rotation
//! DOFs, 3 scales and 3 shears (xy, xz, yz). [`decompose`] makes that count concrete:
//! every affine `M` with an invertible 3x3 block is exactly `T(t) · R(q) · S(s) · H(h)` with
//! `H` unit upper-triangular, and [`compose`] is its inverse.

use crate::{Error, Mat3, Mat4, Quat, Real, Result, Vec3};

/// The reflection in the plane through the origin with normal `normal`:
/// `I − 2 n̂ n̂ᵀ` (Householder), determinant −1. The normal is normalised first.
///
/// The lecture builds "reflection about x = 0" as `Scale(-1, 0, 0)`, which is a projection
/// (det 0), not a reflection; the right matrix is `Scale(-1, 1, 1)` = `reflection((1,0,0))`.
///
/// # Errors
/// `ZeroLength` for a zero normal, `NonFinite` for NaN or infinite components.
///
/// # Examples
/// ```
/// use armillary_core::{affine::reflection, Vec3};
/// let m = reflection(Vec3::new(0.0, 2.0, 0.0_f64)).unwrap(); // the plane y = 0
/// assert_eq!(m.transform_point(Vec3::new(1.0, 2.0, 3.0)), Vec3::new(1.0, -2.0, 3.0));
/// assert_eq!(m.determinant(), -1.0);
/// ```
pub fn reflection<T: Real>(normal: Vec3<T>) -> Result<Mat4<T>> {
    if !normal.is_finite() {
        return Err(Error::NonFinite { arg: "normal" });
    }
    let n = normal
        .try_normalize(T::zero())
        .ok_or(Error::ZeroLength { arg: "normal" })?;
    let two = T::lit(2.0);
    let col = |i: usize, e: Vec3<T>| e - n * (two * n[i]);
    let a = Mat3::from_cols(
        col(0, Vec3::unit_x()),
        col(1, Vec3::unit_y()),
        col(2, Vec3::unit_z()),
    );
    Ok(Mat4::from_mat3_translation(&a, Vec3::zero()))
}

/// The point reflection through the origin, `p ↦ −p` (3x3 block `−I`, determinant −1:
/// in 3D an odd number of sign flips). The lecture's `Scale(-1, -1, -1)`.
///
/// # Examples
/// ```
/// use armillary_core::{affine::point_reflection, Vec3};
/// let m = point_reflection::<f64>();
/// assert_eq!(m.transform_point(Vec3::new(1.0, -2.0, 3.0)), Vec3::new(-1.0, 2.0, -3.0));
/// assert_eq!(m.determinant(), -1.0);
/// ```
#[must_use]
pub fn point_reflection<T: Real>() -> Mat4<T> {
    let a = Mat3::identity().scale(-T::one());
    Mat4::from_mat3_translation(&a, Vec3::zero())
}

/// The general shear: the identity plus off-diagonal factors, where factor `ab` adds `b` to
/// `a`: `x' = x + xy·y + xz·z`, `y' = yx·x + y + yz·z`, `z' = zx·x + zy·y + z`
/// (3x3 rows `[[1, xy, xz], [yx, 1, yz], [zx, zy, 1]]`).
///
/// # Examples
/// ```
/// use armillary_core::{affine::shear, Vec3};
/// let h = shear(2.0, 0.0, 0.0, 0.0, 0.0, 0.0_f64);
/// assert_eq!(h.transform_point(Vec3::new(0.0, 1.0, 0.0)), Vec3::new(2.0, 1.0, 0.0));
/// ```
pub fn shear<T: Real>(xy: T, xz: T, yx: T, yz: T, zx: T, zy: T) -> Mat4<T> {
    let o = T::one();
    let a = Mat3::from_rows([[o, xy, xz], [yx, o, yz], [zx, zy, o]]);
    Mat4::from_mat3_translation(&a, Vec3::zero())
}

/// The lecture's `H_xy(θ)`: `x' = x + y·cot θ`, `y' = y`, `z' = z` (θ in radians; θ is the
/// angle the sheared y axis makes with the x axis, so `θ = 90°` is the identity).
///
/// # Errors
/// `NonFinite` for a NaN/infinite θ; `Invalid` when `sin θ` is zero to rounding
/// (`|sin θ| ≤ 8 ε |θ|`, i.e. θ a multiple of π), where `cot θ` is infinite.
///
/// # Examples
/// ```
/// use armillary_core::{affine::shear_xy, Vec3};
/// let h = shear_xy(std::f64::consts::FRAC_PI_4).unwrap();
/// let p = h.transform_point(Vec3::new(0.0, 1.0, 0.0));
/// assert!(p.max_abs_diff(Vec3::new(1.0, 1.0, 0.0)) < 1e-15);
/// assert!(shear_xy(std::f64::consts::PI).is_err());
/// ```
pub fn shear_xy<T: Real>(theta: T) -> Result<Mat4<T>> {
    if !theta.is_finite() {
        return Err(Error::NonFinite { arg: "theta" });
    }
    let (s, c) = crate::trig::sin_cos(theta);
    let cot = c / s;
    // sin θ near kπ (k ≠ 0) carries a rounding error of about ε|θ|; below that it is zero.
    if s.abs() <= T::lit(8.0) * T::EPS * theta.abs() || !cot.is_finite() {
        return Err(Error::Invalid {
            arg: "theta",
            detail: "θ is a multiple of 180° (sin θ = 0), so cot θ is infinite".into(),
        });
    }
    let z = T::zero();
    Ok(shear(cot, z, z, z, z, z))
}

/// The factors of an affine matrix `M = T(translation) · R(rotation) · S(scale) · H(shear)`:
/// see [`decompose`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Decomposition<T> {
    /// The last column of `M`.
    pub translation: Vec3<T>,
    /// A unit quaternion (a proper rotation, det +1).
    pub rotation: Quat<T>,
    /// Per-axis scale; `x, y > 0`; `z < 0` exactly when `det M < 0`.
    pub scale: Vec3<T>,
    /// `(xy, xz, yz)` of the unit upper-triangular `H = [[1, xy, xz], [0, 1, yz], [0, 0, 1]]`.
    pub shear: Vec3<T>,
}

/// Decomposes an affine `M` exactly (to rounding) as `T(t) · R(q) · S(s) · H(h)`.
///
/// Method: QR factorisation of the 3x3 block `A = Q U` by Gram–Schmidt on its columns
/// (`U` upper triangular with positive `u00, u11`), then `S = diag(U)` and `H = S⁻¹ U`. The
/// third axis is taken as `q2 = q0 × q1`, so `Q` is always a proper rotation and a negative
/// determinant shows up as a negative **z** scale (`u22 = q2 · r2 < 0`). The quaternion is
/// `Quat::from_mat3(Q)`. For a `TRS(t, q, s)` matrix with `s > 0` this returns `t`, `±q`,
/// `s` and zero shear.
///
/// # Errors
/// `NonFinite` for NaN/∞ elements; `Invalid` (argument `matrix`) when the last row is not
/// (0, 0, 0, 1) within `8 ε`, or when the 3x3 block is singular: a zero first column, or a
/// column whose residual after removing the previous ones is below `16 ε` of its length.
///
/// # Examples
/// ```
/// use armillary_core::affine::{compose, decompose, shear};
/// use armillary_core::{unity::matrix4x4::trs, Quat, Vec3};
/// let m = trs(Vec3::new(1.0, 2.0, 3.0), Quat::identity(), Vec3::new(2.0, 3.0, -4.0))
///     * shear(0.5, 0.0, 0.0, 0.25, 0.0, 0.0_f64);
/// let d = decompose(&m).unwrap();
/// assert!(d.shear.max_abs_diff(Vec3::new(0.5, 0.0, 0.25)) < 1e-15);
/// assert!(d.scale.z < 0.0);
/// assert!(compose(d.translation, d.rotation, d.scale, d.shear).unwrap().max_abs_diff(&m) < 1e-15);
/// ```
pub fn decompose<T: Real>(m: &Mat4<T>) -> Result<Decomposition<T>> {
    let arg = "matrix";
    if !m.is_finite() {
        return Err(Error::NonFinite { arg });
    }
    let tol = T::lit(8.0) * T::EPS;
    let r3 = m.row(3);
    if r3.x.abs() > tol || r3.y.abs() > tol || r3.z.abs() > tol || (r3.w - T::one()).abs() > tol {
        return Err(Error::Invalid {
            arg,
            detail: format!(
                "the last row is ({}, {}, {}, {}), not (0, 0, 0, 1): a projective matrix has no \
                 translation/rotation/scale/shear decomposition",
                r3.x, r3.y, r3.z, r3.w
            ),
        });
    }
    let a = m.upper3();
    let (a0, a1, a2) = (a.col(0), a.col(1), a.col(2));
    let singular = |detail: &str| Error::Invalid {
        arg,
        detail: format!(
            "the 3x3 block is singular ({detail}), so it has no rotation/scale/shear decomposition"
        ),
    };
    let dep = T::lit(16.0) * T::EPS;
    // Gram–Schmidt (modified: each projection uses the running residual).
    let u00 = a0.length();
    if u00 == T::zero() {
        return Err(singular("column 0 is zero"));
    }
    let q0 = a0 / u00;
    let u01 = q0.dot(a1);
    let r1 = a1 - q0 * u01;
    let u11 = r1.length();
    if u11 <= dep * a1.length() {
        return Err(singular("column 1 is zero or parallel to column 0"));
    }
    let q1 = r1 / u11;
    let q2 = q0.cross(q1);
    let u02 = q0.dot(a2);
    let t2 = a2 - q0 * u02;
    let u12 = q1.dot(t2);
    let u22 = q2.dot(t2 - q1 * u12);
    if u22.abs() <= dep * a2.length() {
        return Err(singular(
            "column 2 is zero or lies in the plane of columns 0 and 1",
        ));
    }
    Ok(Decomposition {
        translation: m.translation(),
        rotation: Quat::from_mat3(&Mat3::from_cols(q0, q1, q2)),
        scale: Vec3::new(u00, u11, u22),
        shear: Vec3::new(u01 / u00, u02 / u00, u12 / u11),
    })
}

/// `T(translation) · R(rotation) · S(scale) · H(shear)`, the inverse of [`decompose`];
/// `shear = (xy, xz, yz)` as in [`shear`]. The rotation is normalised first (a non-unit
/// quaternion is taken to mean its direction), so with zero shear and a unit quaternion
/// this equals `Matrix4x4.TRS`.
///
/// # Errors
/// `ZeroLength` (argument `rotation`) for a zero or non-finite quaternion.
///
/// # Examples
/// ```
/// use armillary_core::{affine::compose, Quat, Vec3};
/// let m = compose(Vec3::zero(), Quat::identity(), Vec3::splat(2.0), Vec3::new(1.0, 0.0, 0.0_f64)).unwrap();
/// assert_eq!(m.get(0, 1), 2.0); // S·H: the xy shear scaled by s.x
/// ```
pub fn compose<T: Real>(
    translation: Vec3<T>,
    rotation: Quat<T>,
    scale: Vec3<T>,
    shear: Vec3<T>,
) -> Result<Mat4<T>> {
    let q = rotation
        .try_normalize()
        .ok_or(Error::ZeroLength { arg: "rotation" })?;
    let z = T::zero();
    // U = S·H = [[sx, sx·xy, sx·xz], [0, sy, sy·yz], [0, 0, sz]].
    let u = Mat3::from_rows([
        [scale.x, scale.x * shear.x, scale.x * shear.y],
        [z, scale.y, scale.y * shear.z],
        [z, z, scale.z],
    ]);
    Ok(Mat4::from_mat3_translation(&(q.to_mat3() * u), translation))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::unity::matrix4x4::{scale, trs};
    use crate::unity::quaternion::euler;

    #[test]
    fn lecture_reflection_by_scale_collapses() {
        // The lecture's Scale(-1, 0, 0) is not a reflection: it has rank 1.
        assert_eq!(scale(Vec3::new(-1.0, 0.0, 0.0_f64)).determinant(), 0.0);
        let r = reflection(Vec3::new(1.0, 0.0, 0.0_f64)).unwrap();
        assert_eq!(r, scale(Vec3::new(-1.0, 1.0, 1.0)));
    }

    #[test]
    fn reflection_is_involution() {
        let r = reflection(Vec3::new(1.0, -2.0, 0.5_f64)).unwrap();
        assert!((r * r).max_abs_diff(&Mat4::identity()) < 1e-15);
        assert!((r.determinant() + 1.0).abs() < 1e-15);
        assert_eq!(
            reflection(Vec3::<f64>::zero()),
            Err(Error::ZeroLength { arg: "normal" })
        );
    }

    #[test]
    fn decompose_round_trip_negative_det() {
        let m = trs(
            Vec3::new(1.0, -2.0, 3.0_f64),
            euler(Vec3::new(10.0, 20.0, 30.0)),
            Vec3::new(2.0, -3.0, 4.0),
        ) * shear(0.3, -0.2, 0.0, 0.7, 0.0, 0.0);
        let d = decompose(&m).unwrap();
        assert!(d.scale.z < 0.0 && d.scale.x > 0.0 && d.scale.y > 0.0);
        assert!((d.rotation.norm() - 1.0).abs() < 1e-15);
        let back = compose(d.translation, d.rotation, d.scale, d.shear).unwrap();
        assert!(back.max_abs_diff(&m) < 1e-14);
    }

    #[test]
    fn decompose_rejects_bad_input() {
        let mut p = Mat4::<f64>::identity();
        p.set(3, 2, -1.0);
        assert!(matches!(
            decompose(&p),
            Err(Error::Invalid { arg: "matrix", .. })
        ));
        let s = scale(Vec3::new(1.0, 1.0, 0.0_f64));
        assert!(matches!(decompose(&s), Err(Error::Invalid { .. })));
        let mut n = Mat4::<f64>::identity();
        n.m[0] = f64::NAN;
        assert_eq!(decompose(&n), Err(Error::NonFinite { arg: "matrix" }));
    }

    #[test]
    fn decompose_in_f32() {
        let m = trs(
            Vec3::new(1.0, 2.0, 3.0_f32),
            euler(Vec3::new(10.0, 20.0, 30.0)),
            Vec3::new(2.0, 3.0, -4.0),
        ) * shear(0.5, 0.25, 0.0, -0.5, 0.0, 0.0);
        let d = decompose(&m).unwrap();
        assert!(d.scale.z < 0.0);
        let back = compose(d.translation, d.rotation, d.scale, d.shear).unwrap();
        assert!(back.max_abs_diff(&m) < 1e-5);
    }

    #[test]
    fn shear_xy_45() {
        let h = shear_xy(core::f64::consts::FRAC_PI_4).unwrap();
        assert!((h.get(0, 1) - 1.0).abs() < 1e-15);
        assert!(shear_xy(0.0_f64).is_err());
        assert!(shear_xy(core::f64::consts::PI).is_err());
        assert!(shear_xy(f32::EPSILON).is_ok());
    }
}
