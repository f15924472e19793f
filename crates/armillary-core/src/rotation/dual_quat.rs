//! Unit dual quaternions: rigid motions (a rotation and a translation) as `q̂ = r + ε d`,
//! `ε² = 0`, with `r` the unit quaternion of the rotation and `d = ½ t r` (`t` the pure
//! quaternion of the translation). Composition is the dual-quaternion product, the inverse
//! of a unit dual quaternion its quaternion conjugate, and `q̂` and `−q̂` are the same motion
//! (the double cover, as for rotations). Screw parameters (axis, moment, angle, pitch) are
//! read from the unit dual quaternion (Chasles' theorem).
//!
//! Layout: rows of 8, `(r.x, r.y, r.z, r.w, d.x, d.y, d.z, d.w)`, scalar last in each part
//! (scipy's `RigidTransform.as_dual_quat`). Sources: Kenwright 2012, "A beginners guide to
//! dual-quaternions"; Daniilidis 1999, "Hand-eye calibration using dual quaternions"
//! (screw parameters, eq. 11–14).

use crate::{Mat4, Quat, Real, Vec3};

/// A dual quaternion `real + ε dual`.
///
/// # Examples
/// ```
/// use armillary_core::rotation::dual_quat::DualQuat;
/// use armillary_core::{Quat, Vec3};
/// // 90° about z, then 1 along x
/// let r = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0_f64), core::f64::consts::FRAC_PI_2);
/// let dq = DualQuat::from_rotation_translation(r, Vec3::new(1.0, 0.0, 0.0));
/// let p = dq.transform_point(Vec3::new(1.0, 0.0, 0.0));
/// assert!((p - Vec3::new(1.0, 1.0, 0.0)).length() < 1e-15);
/// let (r2, t2) = dq.to_rotation_translation();
/// assert!((t2 - Vec3::new(1.0, 0.0, 0.0)).length() < 1e-15 && (r2.w - r.w).abs() < 1e-16);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DualQuat<T> {
    /// The real part: the rotation's quaternion for a unit dual quaternion.
    pub real: Quat<T>,
    /// The dual part: `½ t real` for a unit dual quaternion.
    pub dual: Quat<T>,
}

/// The screw parameters of a rigid motion (Chasles): a rotation by `angle` about the line
/// through `axis` with moment `moment` (`moment = p × axis` for any point `p` on the line)
/// and a translation `pitch` along it. For a pure translation (`angle = 0`) the axis is
/// the translation's direction, the moment zero and `pitch` its length (all zero for the
/// identity, with the axis `(0, 0, 1)`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Screw<T> {
    /// Unit direction of the screw axis.
    pub axis: Vec3<T>,
    /// Moment of the axis line: `p × axis` for a point `p` on it.
    pub moment: Vec3<T>,
    /// Rotation angle about the axis, in [0, π] (radians).
    pub angle: T,
    /// Translation along the axis.
    pub pitch: T,
}

impl<T: Real> DualQuat<T> {
    /// The identity motion `1 + ε 0`.
    #[must_use]
    pub fn identity() -> Self {
        Self {
            real: Quat::identity(),
            dual: Quat::new(T::zero(), T::zero(), T::zero(), T::zero()),
        }
    }

    /// From the 8 numbers `(real x, y, z, w, dual x, y, z, w)`.
    #[inline(always)]
    #[must_use]
    pub fn from_array(a: [T; 8]) -> Self {
        Self {
            real: Quat::new(a[0], a[1], a[2], a[3]),
            dual: Quat::new(a[4], a[5], a[6], a[7]),
        }
    }

    /// The 8 numbers `(real x, y, z, w, dual x, y, z, w)`.
    #[inline(always)]
    #[must_use]
    pub fn to_array(self) -> [T; 8] {
        let (r, d) = (self.real, self.dual);
        [r.x, r.y, r.z, r.w, d.x, d.y, d.z, d.w]
    }

    /// The motion "rotate by `r` (a unit quaternion), then translate by `t`":
    /// `r + ε ½ (t, 0) r`.
    #[must_use]
    pub fn from_rotation_translation(r: Quat<T>, t: Vec3<T>) -> Self {
        let half = T::lit(0.5);
        let tq = Quat::new(t.x, t.y, t.z, T::zero());
        Self {
            real: r,
            dual: (tq * r) * half,
        }
    }

    /// The rotation and translation of a unit dual quaternion: `(real, 2 (dual real*)ᵥ)`.
    #[inline(always)]
    #[must_use]
    pub fn to_rotation_translation(self) -> (Quat<T>, Vec3<T>) {
        let two = T::lit(2.0);
        let t = (self.dual * self.real.conjugate()).vector() * two;
        (self.real, t)
    }

    /// The quaternion conjugate of both parts, `r* + ε d*`: the inverse of a unit dual
    /// quaternion.
    #[must_use]
    pub fn conjugate(self) -> Self {
        Self {
            real: self.real.conjugate(),
            dual: self.dual.conjugate(),
        }
    }

    /// The unit dual quaternion nearest in scipy's sense (`normalize_dual_quaternion`):
    /// both parts divided by `|r|`, then the dual part made orthogonal to the real one
    /// (`d ← d − (r·d) r`), so that the dual norm is `1 + ε 0`. A zero real part becomes
    /// the identity rotation (the dual part is kept, as scipy: a pure translation).
    #[must_use]
    pub fn normalize_as_scipy(self) -> Self {
        let (d, valid) = self.normalize_as_scipy_reduced();
        if valid {
            return d;
        }
        let n = self.real.norm();
        let (real, n) = if n == T::zero() {
            (Quat::identity(), T::one())
        } else {
            (self.real, n)
        };
        Self::divided(real, self.dual, n)
    }

    /// [`DualQuat::normalize_as_scipy`] without a branch, for the batch kernel, and whether
    /// it is valid: `|r|²` finite and not near underflow (`linalg/norm.rs`), so that
    /// `|r| = sqrt(|r|²)` is [`Quat::norm`]; otherwise (a zero, tiny, huge or non-finite
    /// real part) the result is garbage and [`DualQuat::normalize_as_scipy`] gives it.
    ///
    /// # Examples
    /// ```
    /// use armillary_core::rotation::dual_quat::DualQuat;
    /// let d = DualQuat::from_array([0.0, 0.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.5_f64]);
    /// assert_eq!(d.normalize_as_scipy_reduced(), (d.normalize_as_scipy(), true));
    /// assert!(!DualQuat::<f64>::from_array([0.0; 8]).normalize_as_scipy_reduced().1);
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn normalize_as_scipy_reduced(self) -> (Self, bool) {
        let n2 = self.real.norm_squared();
        let valid = crate::linalg::squares_in_range(n2);
        (Self::divided(self.real, self.dual, n2.sqrt()), valid)
    }

    /// Both parts divided by `n`, then the dual part made orthogonal to the real one.
    #[inline(always)]
    fn divided(real: Quat<T>, dual: Quat<T>, n: T) -> Self {
        let (real, dual) = (
            Quat::new(real.x / n, real.y / n, real.z / n, real.w / n),
            Quat::new(dual.x / n, dual.y / n, dual.z / n, dual.w / n),
        );
        let dual = dual - real * real.dot(dual);
        Self { real, dual }
    }

    /// The image of point `p`: `R p + t`.
    #[must_use]
    pub fn transform_point(self, p: Vec3<T>) -> Vec3<T> {
        let (r, t) = self.to_rotation_translation();
        r.rotate(p) + t
    }

    /// The 4x4 matrix `[[R, t], [0, 1]]` of a unit dual quaternion.
    #[inline(always)]
    #[must_use]
    pub fn to_mat4(self) -> Mat4<T> {
        let (r, t) = self.to_rotation_translation();
        Mat4::from_mat3_translation(&r.to_mat3(), t)
    }

    /// The unit dual quaternion of a rigid 4x4 matrix: the rotation from its upper 3x3 by
    /// Shoemake's method (pivot component positive, as scipy), which assumes it orthonormal;
    /// the translation from its last column.
    #[must_use]
    pub fn from_mat4(m: &Mat4<T>) -> Self {
        Self::from_rotation_translation(Quat::from_mat3(&m.upper3()), m.translation())
    }

    /// The screw parameters of a unit dual quaternion (Daniilidis 1999, eq. 11–14): with
    /// `r = (sin(θ/2) l, cos(θ/2))` and the translation `t`, the pitch is `d = t·l` and
    /// the moment `m = ½ (t × l + (t − d l) cot(θ/2))`. The sign is chosen with
    /// `θ ∈ [0, π]` (`r.w ≥ 0`).
    ///
    /// # Examples
    /// ```
    /// use armillary_core::rotation::dual_quat::DualQuat;
    /// use armillary_core::{Quat, Vec3};
    /// // 90° about the z line through (1, 0, 0), with 2 along z
    /// let r = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0_f64), core::f64::consts::FRAC_PI_2);
    /// let c = Vec3::new(1.0, 0.0, 0.0);
    /// let t = c - r.rotate(c) + Vec3::new(0.0, 0.0, 2.0);
    /// let s = DualQuat::from_rotation_translation(r, t).screw();
    /// assert!((s.angle - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// assert!((s.pitch - 2.0).abs() < 1e-15);
    /// assert!((s.axis - Vec3::new(0.0, 0.0, 1.0)).length() < 1e-15);
    /// assert!((s.moment - c.cross(s.axis)).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn screw(self) -> Screw<T> {
        let (r, t) = self.to_rotation_translation();
        let r = if r.w < T::zero() { -r } else { r };
        let v = r.vector();
        let s = v.length();
        let angle = T::lit(2.0) * s.atan2(r.w);
        if s <= T::EPS * r.w.abs() || s == T::zero() {
            // a pure translation
            let tl = t.length();
            // (t / |t| as three divisions: the reciprocal of a subnormal |t| overflows)
            let axis = if tl > T::zero() {
                Vec3::new(t.x / tl, t.y / tl, t.z / tl)
            } else {
                Vec3::new(T::zero(), T::zero(), T::one())
            };
            return Screw {
                axis,
                moment: Vec3::zero(),
                angle: T::zero(),
                pitch: tl,
            };
        }
        let axis = v * (T::one() / s);
        let pitch = t.dot(axis);
        let half = T::lit(0.5);
        let cot = r.w / s; // cot(θ/2)
        let moment = (t.cross(axis) + (t - axis * pitch) * cot) * half;
        Screw {
            axis,
            moment,
            angle,
            pitch,
        }
    }
}

/// The dual-quaternion product `(r₁ + ε d₁)(r₂ + ε d₂) = r₁r₂ + ε (r₁d₂ + d₁r₂)`: the
/// motion `other` followed by `self`.
impl<T: Real> core::ops::Mul for DualQuat<T> {
    type Output = Self;
    fn mul(self, other: Self) -> Self {
        Self {
            real: self.real * other.real,
            dual: self.real * other.dual + self.dual * other.real,
        }
    }
}

/// The motion of a dual quaternion as a 4x4 matrix, after scipy's normalisation
/// ([`DualQuat::normalize_as_scipy`]; a zero real part is the identity rotation).
///
/// # Examples
/// ```
/// use armillary_core::rotation::dual_quat::dual_quat_to_matrix;
/// // 1 + ε (1, 0, 0, 0): the translation 2 along x
/// let m = dual_quat_to_matrix([0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0_f64]);
/// assert_eq!((m.get(0, 3), m.get(0, 0)), (2.0, 1.0));
/// ```
#[must_use]
pub fn dual_quat_to_matrix<T: Real>(dq: [T; 8]) -> Mat4<T> {
    DualQuat::from_array(dq).normalize_as_scipy().to_mat4()
}

/// The unit dual quaternion of a rigid 4x4 matrix ([`DualQuat::from_mat4`]).
///
/// # Examples
/// ```
/// use armillary_core::rotation::dual_quat::matrix_to_dual_quat;
/// use armillary_core::{Mat4, Vec3};
/// let dq = matrix_to_dual_quat(&Mat4::from_translation(Vec3::new(0.0, 4.0, 0.0_f64)));
/// assert_eq!(dq, [0.0, 0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 0.0]);
/// ```
#[must_use]
pub fn matrix_to_dual_quat<T: Real>(m: &Mat4<T>) -> [T; 8] {
    DualQuat::from_mat4(m).to_array()
}

/// The unit dual quaternion of a rigid motion given as a 4x4 matrix, checked: the last row
/// must be exactly `(0, 0, 0, 1)`, the upper 3x3 a proper rotation within `tol`
/// (`max |RᵀR − I| ≤ tol`, `det R > 0`) and the translation finite; otherwise an error
/// naming `m`.
///
/// # Examples
/// ```
/// use armillary_core::rotation::dual_quat::rigid_matrix_to_dual_quat;
/// use armillary_core::{Mat4, Vec3};
/// let dq = rigid_matrix_to_dual_quat(&Mat4::from_translation(Vec3::new(2.0, 0.0, 0.0_f64)), 1e-6).unwrap();
/// assert_eq!(dq.to_array(), [0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0]);
/// assert!(rigid_matrix_to_dual_quat(&Mat4::<f64>::zero(), 1e-6).is_err());
/// ```
pub fn rigid_matrix_to_dual_quat<T: Real>(m: &Mat4<T>, tol: T) -> crate::Result<DualQuat<T>> {
    let (z, o) = (T::zero(), T::one());
    let last = m.row(3).to_array();
    if last != [z, z, z, o] {
        return Err(crate::Error::Invalid {
            arg: "m",
            detail: format!(
                "is not a rigid motion: its last row must be (0, 0, 0, 1), got {last:?}"
            ),
        });
    }
    m.upper3().check_rotation("m", tol)?;
    if !m.translation().is_finite() {
        return Err(crate::Error::NonFinite { arg: "m" });
    }
    Ok(DualQuat::from_mat4(m))
}

/// The rigid 4x4 matrix of a dual quaternion, checked: finite, with a non-zero real part
/// (errors naming `dual_quat`); normalised as [`DualQuat::normalize_as_scipy`].
///
/// # Examples
/// ```
/// use armillary_core::rotation::dual_quat::dual_quat_to_rigid_matrix;
/// let m = dual_quat_to_rigid_matrix([0.0, 0.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0_f64]).unwrap();
/// assert_eq!(m.translation().x, 1.0); // normalised: the dual part halves with the real part
/// assert!(dual_quat_to_rigid_matrix([0.0; 8]).is_err());
/// ```
pub fn dual_quat_to_rigid_matrix<T: Real>(dq: [T; 8]) -> crate::Result<Mat4<T>> {
    if dq.iter().any(|x| !x.is_finite()) {
        return Err(crate::Error::NonFinite { arg: "dual_quat" });
    }
    if dq[..4].iter().all(|x| *x == T::zero()) {
        return Err(crate::Error::Invalid {
            arg: "dual_quat",
            detail: "has a zero real part, which is no rotation".into(),
        });
    }
    Ok(dual_quat_to_matrix(dq))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::axis_angle::rotvec_to_quat;

    #[test]
    fn screw_of_a_subnormal_translation_has_a_unit_axis() {
        // |t| = 2.2e-313: its reciprocal overflows, t / |t| does not
        let t = Vec3::new(0.0, 0.0, 2.2250738585e-313_f64);
        let s = DualQuat::from_rotation_translation(Quat::identity(), t).screw();
        assert_eq!(s.axis, Vec3::new(0.0, 0.0, 1.0));
        assert_eq!((s.angle, s.pitch), (0.0, t.z));
    }

    fn motion(seed: u64) -> DualQuat<f64> {
        // a small deterministic generator: enough spread for the laws below
        let mut s = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 4.0 - 2.0
        };
        let r = rotvec_to_quat(Vec3::new(next(), next(), next())).unwrap();
        DualQuat::from_rotation_translation(r, Vec3::new(next(), next(), next()))
    }

    fn close(a: DualQuat<f64>, b: DualQuat<f64>, tol: f64) -> bool {
        a.to_array()
            .iter()
            .zip(b.to_array())
            .all(|(x, y)| (x - y).abs() < tol)
    }

    #[test]
    fn product_is_composition_and_conjugate_is_inverse_property() {
        for k in 0..200 {
            let (a, b) = (motion(3 * k), motion(3 * k + 1));
            let p = Vec3::new(0.3, -1.2, 2.0);
            let ab = a * b;
            let d = ab.transform_point(p) - a.transform_point(b.transform_point(p));
            assert!(d.length() < 1e-13);
            assert!(close(a * a.conjugate(), DualQuat::identity(), 1e-15));
            // associativity
            let c = motion(3 * k + 2);
            assert!(close((a * b) * c, a * (b * c), 1e-13));
            // matrix round trip
            let m = a.to_mat4();
            let back = DualQuat::from_mat4(&m);
            let same = close(back, a, 1e-14)
                || close(back, DualQuat::from_array(a.to_array().map(|x| -x)), 1e-14);
            assert!(same);
        }
    }

    #[test]
    fn double_cover_negated_is_the_same_motion_property() {
        for k in 0..100 {
            let a = motion(k);
            let neg = DualQuat::from_array(a.to_array().map(|x| -x));
            assert!(a.to_mat4().max_abs_diff(&neg.to_mat4()) < 1e-15);
        }
    }

    #[test]
    fn normalize_as_scipy_known_answers() {
        // scaled by 2: both parts halved; a dual part with a component along the real one
        // loses it; a zero real part is the identity rotation
        let dq = DualQuat::from_array([0.0, 0.0, 0.0, 2.0, 1.0, 0.0, 0.0, 4.0]);
        assert_eq!(
            dq.normalize_as_scipy().to_array(),
            [0.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.0, 0.0]
        );
        let z = DualQuat::from_array([0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0]);
        let (r, t) = z.normalize_as_scipy().to_rotation_translation();
        assert_eq!((r, t), (Quat::identity(), Vec3::new(1.0, 0.0, 0.0)));
    }

    #[test]
    fn screw_of_a_pure_translation_and_the_identity() {
        let s =
            DualQuat::from_rotation_translation(Quat::identity(), Vec3::new(0.0, 3.0, 4.0)).screw();
        assert_eq!((s.angle, s.pitch), (0.0, 5.0));
        assert!((s.axis - Vec3::new(0.0, 0.6, 0.8)).length() < 1e-15);
        let s = DualQuat::<f64>::identity().screw();
        assert_eq!(
            (s.angle, s.pitch, s.axis),
            (0.0, 0.0, Vec3::new(0.0, 0.0, 1.0))
        );
    }

    #[test]
    fn screw_reconstructs_the_motion_property() {
        for k in 0..200 {
            let a = motion(k);
            let s = a.screw();
            // rotation by angle about the line (point p = axis × moment), then pitch along it
            let p0 = s.axis.cross(s.moment);
            let r = rotvec_to_quat(s.axis * s.angle).unwrap();
            let t = p0 - r.rotate(p0) + s.axis * s.pitch;
            let b = DualQuat::from_rotation_translation(r, t);
            assert!(a.to_mat4().max_abs_diff(&b.to_mat4()) < 1e-12, "{k}");
        }
    }
}
