//! `Quat`: quaternions `x i + y j + z k + w`, stored (x, y, z, w), with the full algebra of
//! the lecture: Hamilton product, conjugate, norm, inverse, exp, log, power.

use crate::{Mat3, Real, Vec3};
use core::ops::{Add, Mul, Neg, Sub};

/// A quaternion `x i + y j + z k + w`, stored in the order x, y, z, w (vector part first).
///
/// Unit quaternions are rotations (active, see `docs/conventions.md`); `q` and `−q` are the
/// same rotation (the double cover). Nothing here normalises silently.
///
/// # Examples
/// ```
/// use armillary_core::{Quat, Vec3};
/// // 90° about +Y: (0, sin 45°, 0, cos 45°)
/// let q = Quat::from_axis_angle(Vec3::unit_y(), std::f64::consts::FRAC_PI_2);
/// let v = q.rotate(Vec3::new(1.0, 0.0, 0.0));
/// assert!(v.max_abs_diff(Vec3::new(0.0, 0.0, -1.0)) < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Quat<T> {
    /// i component.
    pub x: T,
    /// j component.
    pub y: T,
    /// k component.
    pub z: T,
    /// Real (scalar) component.
    pub w: T,
}

impl<T: Real> Quat<T> {
    /// A quaternion from its components, stored as given.
    #[inline(always)]
    pub const fn new(x: T, y: T, z: T, w: T) -> Self {
        Self { x, y, z, w }
    }
    /// The multiplicative identity (0, 0, 0, 1).
    #[inline(always)]
    #[must_use]
    pub fn identity() -> Self {
        Self::new(T::zero(), T::zero(), T::zero(), T::one())
    }
    /// From `[x, y, z, w]`.
    #[inline(always)]
    pub fn from_array(a: [T; 4]) -> Self {
        Self::new(a[0], a[1], a[2], a[3])
    }
    /// As `[x, y, z, w]`.
    #[inline(always)]
    pub fn to_array(self) -> [T; 4] {
        [self.x, self.y, self.z, self.w]
    }
    /// From a vector part and a scalar part, `⟨v, s⟩`.
    #[inline(always)]
    pub fn from_vs(v: Vec3<T>, s: T) -> Self {
        Self::new(v.x, v.y, v.z, s)
    }
    /// The vector part (x, y, z).
    #[inline(always)]
    pub fn vector(self) -> Vec3<T> {
        Vec3::new(self.x, self.y, self.z)
    }
    /// Rotation of `angle` radians about the **unit** `axis`: `(a sin(θ/2), cos(θ/2))`
    /// (lecture, "Quaternions as Rotations"). The axis is not normalised here.
    #[inline]
    pub fn from_axis_angle(axis: Vec3<T>, angle: T) -> Self {
        let (s, c) = crate::trig::sin_cos(angle * T::lit(0.5));
        Self::from_vs(axis * s, c)
    }
    /// Four-component dot product `x x' + y y' + z z' + w w'`.
    #[inline(always)]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z + self.w * o.w
    }
    /// Squared norm `|q|²`.
    #[inline(always)]
    pub fn norm_squared(self) -> T {
        self.dot(self)
    }
    /// Norm `|q| = sqrt(x² + y² + z² + w²)`, without spurious overflow or underflow for
    /// extreme components (`linalg/norm.rs`).
    #[inline(always)]
    pub fn norm(self) -> T {
        super::norm_of(self.norm_squared(), self.to_array())
    }
    /// `sqrt(x² + y² + z² + w²)` as written, without [`Quat::norm`]'s range check: for
    /// branch-free kernels over quaternions of about unit size (sums and differences of
    /// unit quaternions), where `|q|²` can neither overflow nor underflow.
    #[inline(always)]
    pub fn norm_plain(self) -> T {
        self.norm_squared().sqrt()
    }
    /// Conjugate `q* = (−x, −y, −z, w)`.
    #[inline(always)]
    pub fn conjugate(self) -> Self {
        Self::new(-self.x, -self.y, -self.z, self.w)
    }
    /// Multiplicative inverse `q⁻¹ = q* / |q|²`; `None` for the zero or a non-finite
    /// quaternion, or when the inverse is not representable. Extreme components (where
    /// `|q|²` would overflow or underflow) are scaled first: `q = m q'`, `q⁻¹ = q'⁻¹ / m`.
    ///
    /// # Examples
    /// ```
    /// use armillary_core::Quat;
    /// let q = Quat::new(0.0, 0.0, 1e-160, 1e-160_f64);
    /// let r = q.try_inverse().unwrap();
    /// assert!(((q * r).w - 1.0).abs() < 1e-15);
    /// assert!(Quat::new(0.0, 0.0, 0.0, 0.0_f64).try_inverse().is_none());
    /// ```
    #[inline]
    pub fn try_inverse(self) -> Option<Self> {
        let n2 = self.norm_squared();
        if super::squares_in_range(n2) {
            return Some(self.conjugate() * (T::one() / n2));
        }
        let (c, m) = super::scaled_down(self.to_array())?;
        let q = Self::from_array(c);
        // (q'* / |q'|²) / m, in this order: |q'|² m overflows for |q| near the largest float
        let r = (q.conjugate() * (T::one() / q.norm_squared()))
            .to_array()
            .map(|x| x / m);
        let r = Self::from_array(r);
        (r.is_finite() && super::max_abs(r.to_array()) > T::zero()).then_some(r)
    }
    /// `q / |q|`, or `None` when `q` is zero or not finite (extreme components are scaled
    /// first, as in [`Quat::try_inverse`]).
    #[inline]
    pub fn try_normalize(self) -> Option<Self> {
        let n2 = self.norm_squared();
        if super::squares_in_range(n2) {
            return Some(self * (T::one() / n2.sqrt()));
        }
        let (c, _) = super::scaled_down(self.to_array())?;
        let q = Self::from_array(c);
        Some(q * (T::one() / q.norm()))
    }
    /// True when every component is finite.
    #[inline(always)]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite() && self.w.is_finite()
    }
    /// The same rotation with `w ≥ 0` (ties broken so the first non-zero of w, x, y, z is
    /// positive): a canonical representative of the double cover.
    #[inline]
    pub fn canonical(self) -> Self {
        let first = [self.w, self.x, self.y, self.z]
            .into_iter()
            .find(|c| *c != T::zero())
            .unwrap_or(T::zero());
        if first < T::zero() {
            -self
        } else {
            self
        }
    }
    /// Rotates `v` by the rotation matrix of `q` (`Quat::to_mat3`). For a unit quaternion this
    /// is `q v q*`; for a non-unit one it is the same (non-rigid) map as Unity's
    /// `Quaternion * Vector3`, which does not normalise.
    #[inline(always)]
    pub fn rotate(self, v: Vec3<T>) -> Vec3<T> {
        self.to_mat3().mul_vec(v)
    }
    /// The rotation matrix of a unit quaternion (lecture, "Quaternion to Matrix", reduced form):
    /// `[[1−2(y²+z²), 2(xy−wz), 2(xz+wy)], [2(xy+wz), 1−2(x²+z²), 2(yz−wx)], [2(xz−wy), 2(yz+wx), 1−2(x²+y²)]]`.
    /// The input is not normalised.
    #[inline]
    pub fn to_mat3(self) -> Mat3<T> {
        let (x2, y2, z2) = (self.x + self.x, self.y + self.y, self.z + self.z);
        let (xx, yy, zz) = (self.x * x2, self.y * y2, self.z * z2);
        let (xy, xz, yz) = (self.x * y2, self.x * z2, self.y * z2);
        let (wx, wy, wz) = (self.w * x2, self.w * y2, self.w * z2);
        let one = T::one();
        Mat3::from_rows([
            [one - (yy + zz), xy - wz, xz + wy],
            [xy + wz, one - (xx + zz), yz - wx],
            [xz - wy, yz + wx, one - (xx + yy)],
        ])
    }
    /// The rotation matrix of the *normalised* quaternion `q / |q|`, without forming
    /// `q / |q|`: the lecture's full ("homogeneous") form
    /// `[[w²+x²−y²−z², 2(xy−wz), 2(xz+wy)], …]` divided by `|q|²`. This is more accurate
    /// than [`Quat::to_mat3`] when `|q|` is 1 only to rounding (about 1.6 ε instead of 3.7 ε,
    /// see `docs/accuracy.md`). `None` for the zero or a non-finite quaternion.
    ///
    /// # Examples
    /// ```
    /// use armillary_core::Quat;
    /// let m = Quat::new(0.0, 0.0, 2.0, 2.0_f64).to_rotation_mat3().unwrap(); // 90° about z
    /// assert!((m.get(0, 1) + 1.0).abs() < 1e-15 && m.get(0, 0).abs() < 1e-15);
    /// ```
    pub fn to_rotation_mat3(self) -> Option<Mat3<T>> {
        match self.to_rotation_mat3_reduced() {
            (m, true) => Some(m),
            // extreme components: the same rotation from q / max |qᵢ|
            _ => {
                let (c, _) = super::scaled_down(self.to_array())?;
                let q = Self::from_array(c);
                Some(q.homogeneous_mat3_over(q.norm_squared()))
            }
        }
    }
    /// [`Quat::to_rotation_mat3`] without the branch, for the batch kernel: the matrix and
    /// whether it is valid (`|q|²` finite and not near underflow, `linalg/norm.rs`; otherwise
    /// the matrix is garbage and [`Quat::to_rotation_mat3`] gives the right one).
    ///
    /// # Examples
    /// ```
    /// use armillary_core::Quat;
    /// let q = Quat::new(0.0, 0.0, 2.0, 2.0_f64);
    /// assert_eq!(q.to_rotation_mat3_reduced(), (q.to_rotation_mat3().unwrap(), true));
    /// assert!(!Quat::new(0.0, 0.0, 0.0, 0.0_f64).to_rotation_mat3_reduced().1);
    /// ```
    #[inline(always)]
    pub fn to_rotation_mat3_reduced(self) -> (Mat3<T>, bool) {
        let n2 = self.norm_squared();
        (self.homogeneous_mat3_over(n2), super::squares_in_range(n2))
    }
    /// The lecture's full ("homogeneous") rotation matrix of `q` divided by `n2`, unchecked:
    /// with `n2 = |q|²` (finite, non-zero) this is [`Quat::to_rotation_mat3`]. The division
    /// is one reciprocal and nine products (one rounding more than nine divisions; see
    /// `docs/accuracy.md`).
    #[inline(always)]
    pub fn homogeneous_mat3_over(self, n2: T) -> Mat3<T> {
        let (x, y, z, w) = (self.x, self.y, self.z, self.w);
        let (xx, yy, zz, ww) = (x * x, y * y, z * z, w * w);
        let r = T::one() / n2;
        let s = r + r; // 2 / n2 exactly as rounded: doubling is exact
        Mat3::from_rows([
            [
                (ww + xx - yy - zz) * r,
                s * (x * y - w * z),
                s * (x * z + w * y),
            ],
            [
                s * (x * y + w * z),
                (ww - xx + yy - zz) * r,
                s * (y * z - w * x),
            ],
            [
                s * (x * z - w * y),
                s * (y * z + w * x),
                (ww - xx - yy + zz) * r,
            ],
        ])
    }
    /// The unit quaternion of a rotation matrix, by Shoemake's method: pivot on the largest of
    /// the trace and the three diagonal elements, so that the divisor is never small.
    /// The pivot component is positive. The input is assumed orthonormal (use
    /// `Mat3::check_rotation` first); the output is normalised.
    ///
    /// Written without branches (the batch kernel runs it in a vectorised loop): the four
    /// candidates share their six off-diagonal sums and differences, so all are formed and
    /// the pivot's is chosen by selects; the values are those of the branching form.
    #[inline(always)]
    pub fn from_mat3(m: &Mat3<T>) -> Self {
        // Each case forms 4·q_p·q (q_p the pivot component) without a square root and
        // normalises once, as scipy does: one rounding fewer than dividing by 4 q_p.
        let (m00, m11, m22) = (m.get(0, 0), m.get(1, 1), m.get(2, 2));
        let tr = m00 + m11 + m22;
        let one = T::one();
        let two = T::lit(2.0);
        let s01 = m.get(0, 1) + m.get(1, 0);
        let s02 = m.get(0, 2) + m.get(2, 0);
        let s12 = m.get(1, 2) + m.get(2, 1);
        let d0 = m.get(2, 1) - m.get(1, 2);
        let d1 = m.get(0, 2) - m.get(2, 0);
        let d2 = m.get(1, 0) - m.get(0, 1);
        // Pivot choice as scipy (`argmax([m00, m11, m22, tr])`, the first on ties), so that
        // ties (e.g. 90° about an axis) pick the same sign of q as scipy; a NaN entry fails
        // every comparison and takes the last case, as the branching form did.
        let c0 = (m00 >= m11) & (m00 >= m22) & (m00 >= tr);
        let c1 = !c0 & (m11 >= m22) & (m11 >= tr);
        let c2 = !c0 & !c1 & (m22 >= tr);
        // The pivot's diagonal term 1 − tr + 2 m_pp (case 3: 1 + tr), and the case's place
        // for each component: [case 0, case 1, case 2, case 3].
        let mpp = select(c0, m00, select(c1, m11, m22));
        let diag = select(c0 | c1 | c2, one - tr + mpp * two, one + tr);
        let pick = |a: [T; 4]| select(c0, a[0], select(c1, a[1], select(c2, a[2], a[3])));
        let q = Self::new(
            pick([diag, s01, s02, d0]),
            pick([s01, diag, s12, d1]),
            pick([s02, s12, diag, d2]),
            pick([d0, d1, d2, diag]),
        );
        // The chosen component is at least 1, so no square underflows; plain (branch-free):
        // entries beyond ~1e153 are no rotation and overflow.
        let n = q.norm_plain();
        Self::new(q.x / n, q.y / n, q.z / n, q.w / n)
    }
    /// Quaternion exponential `exp(⟨v, s⟩) = e^s (v̂ sin|v| + cos|v|)`; for a pure unit-axis
    /// quaternion `⟨a θ, 0⟩` this is the lecture's `a sin θ + cos θ`.
    pub fn exp(self) -> Self {
        let v = self.vector();
        let theta = v.length();
        let es = self.w.exp();
        // sin(θ)/θ → 1 as θ → 0; the Taylor form keeps full precision for tiny θ.
        let (s, c) = crate::trig::sin_cos(theta);
        let sinc = if theta < T::lit(1e-4) {
            T::one() - theta * theta / T::lit(6.0)
        } else {
            s / theta
        };
        Self::from_vs(v * (es * sinc), es * c)
    }
    /// Quaternion logarithm `log(q) = ⟨v̂ · atan2(|v|, s), ln|q|⟩`, the principal branch
    /// (angle in [0, π]). For a unit quaternion `⟨a sin θ, cos θ⟩` this is `⟨a θ, 0⟩`
    /// (lecture, "Logarithm of quaternion"). `log(0)` has real part −∞.
    pub fn log(self) -> Self {
        let v = self.vector();
        let vn = v.length();
        let ln_n = self.norm().ln();
        if vn == T::zero() {
            // A real quaternion: log(+r) = ln r; log(−r) = ⟨π x̂, ln r⟩ (any axis; we pick x).
            let angle = if self.w < T::zero() {
                T::PI()
            } else {
                T::zero()
            };
            return Self::new(angle, T::zero(), T::zero(), ln_n);
        }
        // atan2 keeps full precision near θ = 0 and θ = π, where acos(w) does not.
        let theta = vn.atan2(self.w);
        Self::from_vs(v * (theta / vn), ln_n)
    }
    /// Real power `q^t = exp(t · log q)`.
    pub fn powf(self, t: T) -> Self {
        (self.log() * t).exp()
    }
}

impl<T: Real> Mul for Quat<T> {
    type Output = Self;
    /// Hamilton product `self ⊗ o`; acting on vectors, `o` applies first.
    /// `⟨s v' + s' v + v × v', s s' − v·v'⟩`.
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.w * o.x + self.x * o.w + self.y * o.z - self.z * o.y,
            self.w * o.y + self.y * o.w + self.z * o.x - self.x * o.z,
            self.w * o.z + self.z * o.w + self.x * o.y - self.y * o.x,
            self.w * o.w - self.x * o.x - self.y * o.y - self.z * o.z,
        )
    }
}
impl<T: Real> Mul<T> for Quat<T> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s, self.w * s)
    }
}
impl<T: Real> Add for Quat<T> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z, self.w + o.w)
    }
}
impl<T: Real> Sub for Quat<T> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z, self.w - o.w)
    }
}
impl<T: Real> Neg for Quat<T> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z, -self.w)
    }
}

/// `a` if `c`, else `b`: both are already computed, so the compiler emits a blend (a vector
/// select in a vectorised loop) rather than a branch.
#[inline(always)]
fn select<T: Copy>(c: bool, a: T, b: T) -> T {
    if c {
        a
    } else {
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hamilton_units() {
        let i = Quat::new(1.0, 0.0, 0.0, 0.0);
        let j = Quat::new(0.0, 1.0, 0.0, 0.0);
        let k = Quat::new(0.0, 0.0, 1.0, 0.0);
        let m1 = Quat::new(0.0, 0.0, 0.0, -1.0);
        assert_eq!(i * i, m1);
        assert_eq!(j * j, m1);
        assert_eq!(k * k, m1);
        assert_eq!(i * j * k, m1);
        assert_eq!(i * j, k);
        assert_eq!(j * i, -k);
    }

    #[test]
    fn exp_log_round_trip() {
        let q = Quat::new(0.1, -0.7, 0.3, 0.2_f64);
        let r = q.log().exp();
        assert!((r - q).norm() < 1e-14, "{r:?}");
        let t = Quat::new(1e-9, 0.0, 0.0, 1.0_f64);
        assert!((t.log().exp() - t).norm() < 1e-16);
    }

    #[test]
    fn matrix_round_trip_all_branches() {
        // near-identity (trace branch) and the three 180° branches
        for q in [
            Quat::new(0.1, 0.2, 0.3, 0.9_f64),
            Quat::new(0.9, 0.2, 0.3, 0.1),
            Quat::new(0.2, 0.9, 0.3, 0.1),
            Quat::new(0.2, 0.3, 0.9, 0.1),
        ] {
            let q = q.try_normalize().unwrap();
            let back = Quat::from_mat3(&q.to_mat3());
            assert!((back.dot(q).abs() - 1.0).abs() < 1e-15, "{q:?} -> {back:?}");
        }
    }

    /// Shoemake's method with its branches, as `from_mat3` was written before it chose by
    /// selects: the reference for the branch-free form.
    fn from_mat3_branching(m: &Mat3<f64>) -> Quat<f64> {
        let (m00, m11, m22) = (m.get(0, 0), m.get(1, 1), m.get(2, 2));
        let tr = m00 + m11 + m22;
        let q = if m00 >= m11 && m00 >= m22 && m00 >= tr {
            Quat::new(
                1.0 - tr + m00 * 2.0,
                m.get(0, 1) + m.get(1, 0),
                m.get(0, 2) + m.get(2, 0),
                m.get(2, 1) - m.get(1, 2),
            )
        } else if m11 >= m22 && m11 >= tr {
            Quat::new(
                m.get(0, 1) + m.get(1, 0),
                1.0 - tr + m11 * 2.0,
                m.get(1, 2) + m.get(2, 1),
                m.get(0, 2) - m.get(2, 0),
            )
        } else if m22 >= tr {
            Quat::new(
                m.get(0, 2) + m.get(2, 0),
                m.get(1, 2) + m.get(2, 1),
                1.0 - tr + m22 * 2.0,
                m.get(1, 0) - m.get(0, 1),
            )
        } else {
            Quat::new(
                m.get(2, 1) - m.get(1, 2),
                m.get(0, 2) - m.get(2, 0),
                m.get(1, 0) - m.get(0, 1),
                1.0 + tr,
            )
        };
        let n = q.norm_plain();
        Quat::new(q.x / n, q.y / n, q.z / n, q.w / n)
    }

    #[test]
    fn branch_free_shoemake_gives_the_bits_of_the_branching_form() {
        let h = 0.5_f64.sqrt();
        let mut ms: Vec<Mat3<f64>> = [
            Quat::new(0.0, 0.0, 0.0, 1.0),
            Quat::new(1.0, 0.0, 0.0, 0.0),
            Quat::new(0.0, 1.0, 0.0, 0.0),
            Quat::new(0.0, 0.0, 1.0, 0.0),
            Quat::new(h, 0.0, 0.0, h), // ties between a diagonal element and the trace
            Quat::new(0.0, h, 0.0, h),
            Quat::new(0.0, 0.0, h, h),
            Quat::new(h, h, 0.0, 0.0),
            Quat::new(0.5, 0.5, 0.5, 0.5),
            Quat::new(-0.5, 0.5, -0.5, 0.5),
        ]
        .iter()
        .map(|q| q.to_mat3())
        .collect();
        // pseudo-random rotations (a fixed sequence) and non-orthogonal matrices
        let mut x = 0.123_f64;
        for i in 0..2000 {
            let mut next = || {
                x = (x * 997.0 + 0.377).fract();
                x * 2.0 - 1.0
            };
            let q = Quat::new(next(), next(), next(), next());
            let m = q.try_normalize().unwrap_or(q).to_mat3();
            ms.push(if i % 7 == 0 {
                Mat3 {
                    m: m.m.map(|e| e * 1.5),
                }
            } else {
                m
            });
        }
        let mut nan = Mat3::identity();
        nan.m[4] = f64::NAN;
        ms.push(nan);
        for m in &ms {
            let (a, b) = (Quat::from_mat3(m), from_mat3_branching(m));
            let same = |u: f64, v: f64| u.to_bits() == v.to_bits() || (u.is_nan() && v.is_nan());
            assert!(
                same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z) && same(a.w, b.w),
                "{m:?}: {a:?} against {b:?}"
            );
        }
    }
}
