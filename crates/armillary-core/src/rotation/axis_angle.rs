//! Axis/angle and rotation vectors; Rodrigues' formula built from `symmetric` and `skew`.
//!
//! Lecture, "Rotation Vectors and Axis/Angle": for a unit axis `a` and angle `θ`,
//! `R = I cos θ + Symmetric(a)(1 − cos θ) + Skew(a) sin θ`, and on a vector
//! `R x = cos θ x + (1 − cos θ)(a·x) a + sin θ (a × x)`. A rotation vector is `θ a`.
//! Radians throughout. `1 − cos θ` is evaluated as `2 sin²(θ/2)`, the same number without
//! the cancellation at small `θ`.

use crate::{trig, Error, Mat3, Quat, Real, Result, Vec3};

/// `arg` normalised, or an error naming `arg` when it is not finite or is zero.
pub fn unit_axis<T: Real>(axis: Vec3<T>, arg: &'static str) -> Result<Vec3<T>> {
    if !axis.is_finite() {
        return Err(Error::NonFinite { arg });
    }
    let n = axis.length();
    if n == T::zero() {
        return Err(Error::ZeroLength { arg });
    }
    Ok(Vec3::new(axis.x / n, axis.y / n, axis.z / n))
}

fn finite_angle<T: Real>(angle: T) -> Result<T> {
    if angle.is_finite() {
        Ok(angle)
    } else {
        Err(Error::NonFinite { arg: "angle" })
    }
}

/// `Symmetric(a) = a aᵀ`, the outer product (lecture): `Symmetric(a) x = a (a · x)`.
///
/// # Examples
/// ```
/// use armillary_core::{rotation::axis_angle::symmetric, Vec3};
/// let s = symmetric(Vec3::new(1.0, 2.0, 3.0));
/// assert_eq!(s.row(1), Vec3::new(2.0, 4.0, 6.0));
/// ```
pub fn symmetric<T: Real>(a: Vec3<T>) -> Mat3<T> {
    Mat3::from_cols(a * a.x, a * a.y, a * a.z)
}

/// `Skew(a) = [[0, −az, ay], [az, 0, −ax], [−ay, ax, 0]]` (lecture): `Skew(a) x = a × x`.
///
/// # Examples
/// ```
/// use armillary_core::{rotation::axis_angle::skew, Vec3};
/// let (a, x) = (Vec3::new(1.0, 2.0, 3.0), Vec3::new(-1.0, 0.5, 2.0));
/// assert_eq!(skew(a).mul_vec(x), a.cross(x));
/// ```
pub fn skew<T: Real>(a: Vec3<T>) -> Mat3<T> {
    let z = T::zero();
    Mat3::from_rows([[z, -a.z, a.y], [a.z, z, -a.x], [-a.y, a.x, z]])
}

/// Rodrigues' rotation matrix, exactly the lecture's sum
/// `I cos θ + Symmetric(â)(1 − cos θ) + Skew(â) sin θ` with `â = axis / |axis|`.
/// A zero or non-finite axis is an error.
///
/// # Examples
/// ```
/// use armillary_core::{rotation::axis_angle::axis_angle_to_mat3, rotation::euler::axis_matrix, Vec3};
/// let r = axis_angle_to_mat3(Vec3::new(0.0, 3.0, 0.0), 0.7_f64).unwrap();
/// assert!((r - axis_matrix(1, 0.7)).max_abs() < 2.5e-16);
/// ```
pub fn axis_angle_to_mat3<T: Real>(axis: Vec3<T>, angle: T) -> Result<Mat3<T>> {
    let a = unit_axis(axis, "axis")?;
    let angle = finite_angle(angle)?;
    // The C library's sine (correctly rounded): this scalar-only formula has no batch
    // kernel, and Rodrigues' sum is the most sensitive to it (docs/accuracy.md).
    let s = angle.sin();
    let h = (angle * T::lit(0.5)).sin();
    let one_minus_c = T::lit(2.0) * h * h;
    // The lecture's sum regrouped exactly: I cos θ + S (1 − cos θ) = I + (S − I)(1 − cos θ).
    // Each diagonal entry is then 1 − (1 − a²)(1 − cos θ), with no cancellation between
    // cos θ and (1 − cos θ) a² (measured: scripts/accuracy.py).
    Ok(Mat3::identity() + (symmetric(a) - Mat3::identity()).scale(one_minus_c) + skew(a).scale(s))
}

/// The lecture's vector form of Rodrigues' formula:
/// `cos θ v + (1 − cos θ)(â · v) â + sin θ (â × v)`.
///
/// # Examples
/// ```
/// use armillary_core::{rotation::axis_angle::rotate_axis_angle, Vec3};
/// let third = 2.0 * std::f64::consts::PI / 3.0;
/// let r = rotate_axis_angle(Vec3::new(1.0, 0.0, 0.0), Vec3::splat(1.0), third).unwrap();
/// assert!(r.max_abs_diff(Vec3::new(0.0, 1.0, 0.0)) < 1e-15);
/// ```
pub fn rotate_axis_angle<T: Real>(v: Vec3<T>, axis: Vec3<T>, angle: T) -> Result<Vec3<T>> {
    if !v.is_finite() {
        return Err(Error::NonFinite { arg: "v" });
    }
    let a = unit_axis(axis, "axis")?;
    let angle = finite_angle(angle)?;
    let (s, c) = angle.sin_cos();
    let h = (angle * T::lit(0.5)).sin();
    let one_minus_c = T::lit(2.0) * h * h;
    Ok(v * c + a * (one_minus_c * a.dot(v)) + a.cross(v) * s)
}

/// The unit quaternion `(â sin(θ/2), cos(θ/2))` of `angle` radians about `axis`
/// (normalised; zero is an error). See `Quat::from_axis_angle`.
pub fn axis_angle_to_quat<T: Real>(axis: Vec3<T>, angle: T) -> Result<Quat<T>> {
    let a = unit_axis(axis, "axis")?;
    Ok(Quat::from_axis_angle(a, finite_angle(angle)?))
}

fn check_quat<T: Real>(q: Quat<T>, arg: &'static str) -> Result<Quat<T>> {
    if !q.is_finite() {
        return Err(Error::NonFinite { arg });
    }
    if q.x == T::zero() && q.y == T::zero() && q.z == T::zero() && q.w == T::zero() {
        return Err(Error::ZeroLength { arg });
    }
    // The representative with w ≥ 0 (as scipy): the angle comes out in [0, π].
    Ok(if q.w < T::zero() { -q } else { q })
}

/// Unit axis and angle in `[0, π]` of a non-zero quaternion (normalised implicitly):
/// `θ = 2 atan2(|v|, |w|)`, `â = ±v / |v|` with the sign that makes `θ ≤ π`. The identity
/// gives axis (1, 0, 0) and angle 0. (`atan2` keeps full precision near 0 and π, where
/// the lecture's `2 acos(w)` does not.)
///
/// # Examples
/// ```
/// use armillary_core::{rotation::axis_angle::quat_to_axis_angle, Quat, Vec3};
/// // 270° about +y is 90° about −y.
/// let q = Quat::from_axis_angle(Vec3::unit_y(), 1.5 * std::f64::consts::PI);
/// let (axis, angle) = quat_to_axis_angle(q).unwrap();
/// assert!(axis.max_abs_diff(Vec3::new(0.0, -1.0, 0.0)) < 1e-15);
/// assert!((angle - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// ```
pub fn quat_to_axis_angle<T: Real>(q: Quat<T>) -> Result<(Vec3<T>, T)> {
    let q = check_quat(q, "q")?;
    let v = q.vector();
    let n = v.length();
    if n == T::zero() {
        return Ok((Vec3::unit_x(), T::zero()));
    }
    let angle = T::lit(2.0) * n.atan2(q.w);
    Ok((Vec3::new(v.x / n, v.y / n, v.z / n), angle))
}

/// The unit quaternion of a rotation vector `v = θ â` (radians):
/// `(v · sin(θ/2)/θ, cos(θ/2))`, with `sin(θ/2)/θ = 1/2 − θ²/48 + θ⁴/3840` for `θ ≤ 1e-3`
/// (truncation error below 1e-21), so that tiny rotations keep full relative precision.
///
/// # Examples
/// ```
/// use armillary_core::{rotation::axis_angle::rotvec_to_quat, Vec3};
/// let q = rotvec_to_quat(Vec3::new(2e-12, 0.0, 0.0_f64)).unwrap();
/// assert_eq!(q.x, 1e-12);
/// assert_eq!(q.w, 1.0);
/// ```
pub fn rotvec_to_quat<T: Real>(v: Vec3<T>) -> Result<Quat<T>> {
    if !v.is_finite() {
        return Err(Error::NonFinite { arg: "rotvec" });
    }
    match rotvec_to_quat_reduced(v) {
        (q, true) => Ok(q),
        // |v|² overflows (|v| > 1e154 in f64) or θ/2 is beyond the reduced range.
        _ => Ok(rotvec_quat_with::<T, false>(v, v.length())),
    }
}

/// [`rotvec_to_quat`] without branches, for the batch kernel: the quaternion with
/// `θ = sqrt(|v|²)` and [`trig::sin_cos_reduced`], and whether that equals
/// [`rotvec_to_quat`]'s (`|v|²` finite and `θ/2` within [`trig::reduced_limit`]). An
/// underflowing `|v|²` is harmless: below θ = 1e-3 the result depends on θ² only through
/// `0.5 − θ²/48`, which is then 0.5.
///
/// # Examples
/// ```
/// use armillary_core::rotation::axis_angle::{rotvec_to_quat, rotvec_to_quat_reduced};
/// use armillary_core::Vec3;
/// let v = Vec3::new(0.3, -0.2, 0.9_f64);
/// assert_eq!(rotvec_to_quat_reduced(v), (rotvec_to_quat(v).unwrap(), true));
/// assert!(!rotvec_to_quat_reduced(Vec3::new(5e6, 0.0, 0.0_f64)).1); // θ/2 beyond 1e6
/// ```
#[inline(always)]
pub fn rotvec_to_quat_reduced<T: Real>(v: Vec3<T>) -> (Quat<T>, bool) {
    let n2 = v.length_squared();
    let theta = n2.sqrt();
    let valid = n2.is_finite() & (theta * T::lit(0.5) <= trig::reduced_limit());
    (rotvec_quat_with::<T, true>(v, theta), valid)
}

/// `(v sin(θ/2)/θ, cos(θ/2))` (sine and cosine as [`trig::sin_cos_by`]), with the series `1/2 − θ²/48 + θ⁴/3840` for `sin(θ/2)/θ`
/// below θ = 1e-3 (truncation below 1e-22).
#[inline(always)]
fn rotvec_quat_with<T: Real, const REDUCED: bool>(v: Vec3<T>, theta: T) -> Quat<T> {
    let (s, c) = trig::sin_cos_by::<T, REDUCED>(theta * T::lit(0.5));
    let t2 = theta * theta;
    let series = T::lit(0.5) - t2 / T::lit(48.0) + t2 * t2 / T::lit(3840.0);
    let k = if theta <= T::lit(1e-3) {
        series
    } else {
        s / theta
    };
    Quat::from_vs(v * k, c)
}

/// The rotation vector `θ â` of a non-zero quaternion, the shortest one (`|θ| ≤ π`):
/// `v · 2 atan2(|v|, w) / |v|` on the representative with `w ≥ 0`. Scale-invariant, so the
/// input need not be unit.
///
/// # Examples
/// ```
/// use armillary_core::{rotation::axis_angle::quat_to_rotvec, Quat, Vec3};
/// let q = Quat::from_axis_angle(Vec3::unit_z(), 0.25_f64);
/// assert!(quat_to_rotvec(q).unwrap().max_abs_diff(Vec3::new(0.0, 0.0, 0.25)) < 1e-16);
/// ```
pub fn quat_to_rotvec<T: Real>(q: Quat<T>) -> Result<Vec3<T>> {
    if let (v, true) = quat_to_rotvec_reduced(q) {
        return Ok(v);
    }
    // Zero, non-finite, or |v|² below the range where sqrt(|v|²) is exact enough.
    let q = check_quat(q, "q")?;
    let v = q.vector();
    let n = v.length();
    if n == T::zero() {
        return Ok(Vec3::zero());
    }
    Ok(v * (T::lit(2.0) * n.atan2(q.w) / n))
}

/// [`quat_to_rotvec`] without branches, for the batch kernel: `v · 2 atan2(|v|, w) / |v|` on
/// the representative with `w ≥ 0`, by [`trig::atan2_pos`], and whether that is
/// [`quat_to_rotvec`]'s answer (finite input, `|v|²` finite and above the range where
/// `Vec3::length` rescales; the zero vector part is not valid here).
///
/// # Examples
/// ```
/// use armillary_core::rotation::axis_angle::{quat_to_rotvec, quat_to_rotvec_reduced};
/// use armillary_core::Quat;
/// let q = Quat::new(0.1, 0.2, 0.3, -0.9_f64);
/// assert_eq!(quat_to_rotvec_reduced(q), (quat_to_rotvec(q).unwrap(), true));
/// assert!(!quat_to_rotvec_reduced(Quat::<f64>::identity()).1); // zero vector part: checked path
/// ```
#[inline(always)]
pub fn quat_to_rotvec_reduced<T: Real>(q: Quat<T>) -> (Vec3<T>, bool) {
    let q = if q.w < T::zero() { -q } else { q };
    let v = q.vector();
    let n2 = v.length_squared();
    let n = n2.sqrt();
    let valid = q.w.is_finite() & n2.is_finite() & (n2 > T::min_positive_value() / T::EPS);
    (v * (T::lit(2.0) * trig::atan2_pos(n, q.w) / n), valid)
}

/// The rotation matrix of a rotation vector: [`rotvec_to_quat`] then
/// `Quat::to_rotation_mat3`. (Measured more accurate near θ = π than Rodrigues' sum, whose
/// `cos θ + a²(1 − cos θ)` cancels there; see `docs/accuracy.md`.)
pub fn rotvec_to_mat3<T: Real>(v: Vec3<T>) -> Result<Mat3<T>> {
    let q = rotvec_to_quat(v)?;
    q.to_rotation_mat3()
        .ok_or(Error::NonFinite { arg: "rotvec" })
}

/// The unit quaternion of a rotation matrix, after `Mat3::check_rotation(arg, tol)`;
/// by `Quat::from_mat3` (Shoemake).
pub fn mat3_to_quat<T: Real>(m: &Mat3<T>, arg: &'static str, tol: T) -> Result<Quat<T>> {
    m.check_rotation(arg, tol)?;
    Ok(Quat::from_mat3(m))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::euler::axis_matrix;

    #[test]
    fn rodrigues_equals_elementary() {
        for (i, axis) in [Vec3::unit_x(), Vec3::unit_y(), Vec3::unit_z()]
            .into_iter()
            .enumerate()
        {
            for t in [0.0, 0.3, -1.2, 3.0_f64] {
                let r = axis_angle_to_mat3(axis, t).unwrap();
                // within an ulp: the elementary matrix uses cos θ, Rodrigues 1 − 2 sin²(θ/2)
                assert!((r - axis_matrix(i, t)).max_abs() < 2.5e-16);
            }
        }
    }

    #[test]
    fn quat_matrix_vector_forms_agree() {
        let axis = Vec3::new(0.3, -0.5, 0.8_f64);
        for t in [1e-9, 0.4, 2.0, 3.1] {
            let r = axis_angle_to_mat3(axis, t).unwrap();
            let q = axis_angle_to_quat(axis, t).unwrap();
            assert!((r - q.to_mat3()).max_abs() < 1e-15);
            let x = Vec3::new(1.0, 2.0, -0.5);
            let v = rotate_axis_angle(x, axis, t).unwrap();
            assert!(v.max_abs_diff(r.mul_vec(x)) < 1e-15);
            let rv = quat_to_rotvec(q).unwrap();
            let back = rotvec_to_quat(rv).unwrap();
            assert!((back - q).norm() < 1e-15);
        }
    }

    #[test]
    fn degenerate_inputs() {
        assert_eq!(
            axis_angle_to_mat3(Vec3::zero(), 1.0_f64),
            Err(Error::ZeroLength { arg: "axis" })
        );
        assert_eq!(
            quat_to_axis_angle(Quat::<f64>::identity()).unwrap(),
            (Vec3::unit_x(), 0.0)
        );
        assert_eq!(
            quat_to_rotvec(Quat::new(0.0, 0.0, 0.0, 0.0_f64)),
            Err(Error::ZeroLength { arg: "q" })
        );
        let tiny = Vec3::new(1e-200, 0.0, 1e-200_f64);
        assert!((unit_axis(tiny, "axis").unwrap().length() - 1.0).abs() < 1e-15);
    }
}
