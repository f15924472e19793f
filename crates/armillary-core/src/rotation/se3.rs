//! The exponential and logarithm of SE(3), the group of rigid motions: exponential
//! coordinates `(ω, v)` (a rotation vector `ω` and the translational part `v` of the twist)
//! and the motion `exp([ω]× , v) = (exp([ω]×), V(ω) v)` (scipy's
//! `RigidTransform.from_exp_coords` / `as_exp_coords`). `n`-th powers and screw
//! interpolation are `exp(n log(T))`: a constant screw axis, the endpoints `T⁰ = I`,
//! `T¹ = T`.
//!
//! Source: Lynch & Park 2017, "Modern Robotics", §3.3.3 (eq. 3.88 for `V`, 3.92 for its
//! inverse); the small-angle series are the Taylor expansions of the coefficients, used
//! below θ = 1e-3 rad as scipy does (their truncation error there is below 1e-21).

use crate::rotation::axis_angle::{quat_to_rotvec, rotvec_to_quat};
use crate::{Mat3, Mat4, Quat, Real, Result, Vec3};

/// `[ω]×`, the cross-product matrix of `ω`.
fn skew<T: Real>(w: Vec3<T>) -> Mat3<T> {
    let z = T::zero();
    Mat3::from_rows([[z, -w.z, w.y], [w.z, z, -w.x], [-w.y, w.x, z]])
}

/// `a I + b S + c S²`.
fn combine<T: Real>(a: T, b: T, s: &Mat3<T>, c: T) -> Mat3<T> {
    let s2 = *s * *s;
    let mut m = Mat3::zero();
    for i in 0..9 {
        let id = if i % 4 == 0 { a } else { T::zero() };
        m.m[i] = id + b * s.m[i] + c * s2.m[i];
    }
    m
}

/// `V(ω) = I + k₁ [ω]× + k₂ [ω]×²`, `k₁ = (1 − cos θ)/θ² = ½ (sin(θ/2)/(θ/2))²`,
/// `k₂ = (θ − sin θ)/θ³`
/// (θ = |ω|; below 1e-3 rad `k₁ = ½ − θ²/24 + θ⁴/720`, `k₂ = ⅙ − θ²/120 + θ⁴/5040`): the
/// left Jacobian of SO(3), which maps the twist's `v` to the translation.
///
/// # Examples
/// ```
/// use armillary_core::rotation::se3::exp_translation_matrix;
/// use armillary_core::Vec3;
/// let v = exp_translation_matrix(Vec3::new(0.0, 0.0, 0.0_f64));
/// assert_eq!(v.get(0, 0), 1.0);
/// assert_eq!(v.get(0, 1), 0.0);
/// ```
#[must_use]
pub fn exp_translation_matrix<T: Real>(w: Vec3<T>) -> Mat3<T> {
    let theta = w.length();
    let t2 = theta * theta;
    let (k1, k2) = if theta < T::lit(1e-3) {
        (
            T::lit(0.5) - t2 / T::lit(24.0) + t2 * t2 / T::lit(720.0),
            T::lit(1.0 / 6.0) - t2 / T::lit(120.0) + t2 * t2 / T::lit(5040.0),
        )
    } else {
        // (1 − cos θ)/θ² as ½ (sin(θ/2)/(θ/2))²: no cancellation (the plain form loses
        // 2ε/θ² relative, 2e-10 at 1e-3 rad, which the factor θ of [ω]× leaves at 2e-13)
        let h = theta * T::lit(0.5);
        let sinc = h.sin() / h;
        (
            T::lit(0.5) * sinc * sinc,
            (theta - theta.sin()) / (t2 * theta),
        )
    };
    combine(T::one(), k1, &skew(w), k2)
}

/// `V(ω)⁻¹ = I − ½ [ω]× + k [ω]×²`, `k = (1 − (θ/2) cot(θ/2))/θ²` (below 1e-3 rad
/// `k = 1/12 + θ²/720 + θ⁴/30240`).
///
/// # Examples
/// ```
/// use armillary_core::rotation::se3::{exp_translation_matrix, log_translation_matrix};
/// use armillary_core::Vec3;
/// let w = Vec3::new(0.3, -1.0, 2.0_f64);
/// let p = exp_translation_matrix(w) * log_translation_matrix(w);
/// assert!((p.get(0, 0) - 1.0).abs() < 1e-15 && p.get(1, 2).abs() < 1e-15);
/// ```
#[must_use]
pub fn log_translation_matrix<T: Real>(w: Vec3<T>) -> Mat3<T> {
    let theta = w.length();
    let t2 = theta * theta;
    let k = if theta < T::lit(1e-3) {
        T::lit(1.0 / 12.0) + t2 / T::lit(720.0) + t2 * t2 / T::lit(30240.0)
    } else {
        let half = theta * T::lit(0.5);
        (T::one() - half / half.tan()) / t2
    };
    combine(T::one(), T::lit(-0.5), &skew(w), k)
}

/// The rigid motion `exp(ω, v)`: the rotation `exp([ω]×)` (as a unit quaternion) and the
/// translation `V(ω) v` ([`exp_translation_matrix`]).
///
/// # Examples
/// ```
/// use armillary_core::rotation::se3::exp_coords_to_motion;
/// use armillary_core::Vec3;
/// // a quarter turn about z with v = (1, 0, 0): the translation (2/π, 2/π, 0)
/// let (q, t) = exp_coords_to_motion([0.0, 0.0, core::f64::consts::FRAC_PI_2, 1.0, 0.0, 0.0]).unwrap();
/// let f = core::f64::consts::FRAC_2_PI;
/// assert!((t - Vec3::new(f, f, 0.0)).length() < 1e-15);
/// assert!((q.w - 0.5_f64.sqrt()).abs() < 1e-15);
/// ```
pub fn exp_coords_to_motion<T: Real>(e: [T; 6]) -> Result<(Quat<T>, Vec3<T>)> {
    let w = Vec3::new(e[0], e[1], e[2]);
    let v = Vec3::new(e[3], e[4], e[5]);
    if !v.is_finite() {
        return Err(crate::Error::NonFinite { arg: "exp_coords" });
    }
    let q = rotvec_to_quat(w).map_err(|_| crate::Error::NonFinite { arg: "exp_coords" })?;
    Ok((q, exp_translation_matrix(w).mul_vec(v)))
}

/// The exponential coordinates `(ω, V(ω)⁻¹ t)` of the motion "rotate by the unit
/// quaternion `q`, then translate by `t`", with `ω` its rotation vector (angle in [0, π]).
///
/// # Examples
/// ```
/// use armillary_core::rotation::se3::{exp_coords_to_motion, motion_to_exp_coords};
/// let e = [0.1, -0.2, 0.3, 1.0, 2.0, 3.0_f64];
/// let (q, t) = exp_coords_to_motion(e).unwrap();
/// let back = motion_to_exp_coords(q, t).unwrap();
/// assert!(back.iter().zip(e).all(|(a, b)| (a - b).abs() < 1e-15));
/// ```
pub fn motion_to_exp_coords<T: Real>(q: Quat<T>, t: Vec3<T>) -> Result<[T; 6]> {
    if !t.is_finite() {
        return Err(crate::Error::NonFinite { arg: "m" });
    }
    let w = quat_to_rotvec(q).map_err(|_| crate::Error::NonFinite { arg: "m" })?;
    let v = log_translation_matrix(w).mul_vec(t);
    Ok([w.x, w.y, w.z, v.x, v.y, v.z])
}

/// The 4x4 matrix `[[R, t], [0, 1]]` of `exp(ω, v)` ([`exp_coords_to_motion`]).
///
/// # Examples
/// ```
/// use armillary_core::rotation::se3::exp_coords_to_matrix;
/// // a half turn about z with v = (0, 1, 0): t = V v = (−2/π, 0, 0)
/// let pi = core::f64::consts::PI;
/// let m = exp_coords_to_matrix([0.0, 0.0, pi, 0.0, 1.0, 0.0]).unwrap();
/// assert!((m.get(0, 3) + 2.0 / pi).abs() < 1e-15 && (m.get(0, 0) + 1.0).abs() < 1e-15);
/// ```
pub fn exp_coords_to_matrix<T: Real>(e: [T; 6]) -> Result<Mat4<T>> {
    let (q, t) = exp_coords_to_motion(e)?;
    Ok(Mat4::from_mat3_translation(&q.to_mat3(), t))
}

/// The exponential coordinates of a rigid 4x4 matrix (the rotation of its upper 3x3 by
/// Shoemake's method, which assumes it orthonormal; [`motion_to_exp_coords`]).
///
/// # Examples
/// ```
/// use armillary_core::rotation::se3::matrix_to_exp_coords;
/// use armillary_core::{Mat4, Vec3};
/// // a pure translation: ω = 0, v = t
/// let e = matrix_to_exp_coords(&Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0_f64))).unwrap();
/// assert_eq!(e, [0.0, 0.0, 0.0, 1.0, 2.0, 3.0]);
/// ```
pub fn matrix_to_exp_coords<T: Real>(m: &Mat4<T>) -> Result<[T; 6]> {
    motion_to_exp_coords(Quat::from_mat3(&m.upper3()), m.translation())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn coords(seed: u64, scale: f64) -> [f64; 6] {
        let mut s = seed
            .wrapping_mul(2862933555777941757)
            .wrapping_add(3037000493);
        let mut next = || {
            s = s.wrapping_mul(2862933555777941757).wrapping_add(3037000493);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        [
            next() * scale,
            next() * scale,
            next() * scale,
            next() * 3.0,
            next() * 3.0,
            next() * 3.0,
        ]
    }

    #[test]
    fn exp_log_round_trip_property() {
        // angles up to about 1.7 rad (|ω| < π), and tiny ones across the series threshold
        for (k, scale) in (0..300).zip([1.0, 1e-3, 1e-6, 0.0].iter().cycle()) {
            let e = coords(k, *scale);
            let m = exp_coords_to_matrix(e).unwrap();
            let back = matrix_to_exp_coords(&m).unwrap();
            for (a, b) in back.iter().zip(e) {
                assert!((a - b).abs() < 1e-13, "{k}: {back:?} {e:?}");
            }
        }
    }

    #[test]
    fn series_and_closed_forms_agree_at_the_threshold() {
        for theta in [0.999e-3, 1.001e-3_f64] {
            let w = Vec3::new(theta, 0.0, 0.0);
            let v = exp_translation_matrix(w);
            // k₁ multiplies S: the (2, 1) entry of k₁ S is k₁ θ
            let k1 = v.get(2, 1) / theta;
            assert!((k1 - (1.0 - theta.cos()) / (theta * theta)).abs() < 1e-10);
            assert!((k1 - 0.5).abs() < 1e-7);
        }
    }

    #[test]
    fn group_law_exp_of_a_multiple_is_a_power_property() {
        // exp(2ξ) = exp(ξ)²: the motion composed with itself
        for k in 0..100 {
            let e = coords(k, 1.0);
            let m1 = exp_coords_to_matrix(e).unwrap();
            let m2 = exp_coords_to_matrix(e.map(|x| 2.0 * x)).unwrap();
            assert!((m1 * m1).max_abs_diff(&m2) < 1e-13);
            // exp(ξ) exp(−ξ) = I
            let mi = exp_coords_to_matrix(e.map(|x| -x)).unwrap();
            assert!((m1 * mi).max_abs_diff(&Mat4::identity()) < 1e-14);
        }
    }

    #[test]
    fn pure_translation_and_known_screw() {
        let m = exp_coords_to_matrix([0.0, 0.0, 0.0, 1.0, 2.0, 3.0_f64]).unwrap();
        assert_eq!(m.translation(), Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(m.upper3(), Mat3::identity());
        // half turn about z: V = I + (2/π²) S + ((π − 0)/π³) S²; v = (0, 1, 0) → (−2/π, 0, 0)
        let pi = core::f64::consts::PI;
        let m = exp_coords_to_matrix([0.0, 0.0, pi, 0.0, 1.0, 0.0]).unwrap();
        assert!((m.translation() - Vec3::new(-2.0 / pi, 0.0, 0.0)).length() < 1e-15);
        assert!(exp_coords_to_matrix([f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0]).is_err());
        assert!(exp_coords_to_matrix([0.0, 0.0, 0.0, f64::INFINITY, 0.0, 0.0]).is_err());
    }
}
