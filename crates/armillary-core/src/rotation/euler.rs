//! Euler angles in all twelve axis sequences, intrinsic and extrinsic.
//!
//! Sequence strings follow scipy (see `docs/conventions.md`): three letters of `xyz`, all
//! UPPERCASE for intrinsic (rotating axes) or all lowercase for extrinsic (fixed axes), with
//! adjacent letters different; angles are given in the order of the letters. Intrinsic
//! `"XYZ"` `(a, b, c)` is `R = Rx(a)·Ry(b)·Rz(c)`; extrinsic `"xyz"` `(a, b, c)` is
//! `R = Rz(c)·Ry(b)·Rx(a)`. Radians throughout.
//!
//! Quaternion → Euler uses the direct method of Bernardes & Viollet (2022), "Quaternion to
//! Euler angles conversion: a direct, general and computationally efficient method",
//! PLoS ONE 17(11): e0276302 — the method of scipy ≥ 1.11 — with two accuracy changes:
//! the Tait–Bryan middle angle is computed as `atan2(sin, cos)` from exact quadratic forms
//! (relative accuracy near 0, no `asin`), and results are wrapped into `(−π, π]` only when
//! they leave it (scipy's `(a + π) mod 2π − π` rounds tiny angles to multiples of ulp(π)).

use crate::{Error, Mat3, Quat, Real, Result};
use core::fmt;
use core::str::FromStr;

/// What [`EulerSequence::parse`] accepts, for error messages.
pub const ACCEPTED_SEQUENCES: &str = "3 letters from x, y, z, all UPPERCASE (intrinsic) or all \
lowercase (extrinsic), adjacent letters different: XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ \
ZYZ, or the same in lowercase";

/// An Euler axis sequence: which axis each of the three angles turns about (0 = x, 1 = y,
/// 2 = z), and whether the axes are the rotating (intrinsic) or the fixed (extrinsic) ones.
///
/// # Examples
/// ```
/// use armillary_core::rotation::euler::EulerSequence;
/// let s: EulerSequence = "ZXZ".parse().unwrap();
/// assert_eq!(s.axes, [2, 0, 2]);
/// assert!(s.intrinsic && s.is_proper());
/// assert!("XyZ".parse::<EulerSequence>().is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerSequence {
    /// Axis index of each angle, in the order of the angles (0 = x, 1 = y, 2 = z).
    pub axes: [usize; 3],
    /// True for rotating axes (UPPERCASE), false for fixed axes (lowercase).
    pub intrinsic: bool,
}

impl EulerSequence {
    /// Parses a scipy-style sequence string; anything else is [`Error::BadSequence`].
    pub fn parse(s: &str) -> Result<Self> {
        let bad = || Error::BadSequence {
            given: s.to_string(),
            expected: ACCEPTED_SEQUENCES,
        };
        let b = s.as_bytes();
        if b.len() != 3 {
            return Err(bad());
        }
        let upper = b.iter().all(|c| matches!(c, b'X' | b'Y' | b'Z'));
        let lower = b.iter().all(|c| matches!(c, b'x' | b'y' | b'z'));
        if !(upper || lower) {
            return Err(bad());
        }
        let mut axes = [0usize; 3];
        for (a, c) in axes.iter_mut().zip(b) {
            *a = (c.to_ascii_lowercase() - b'x') as usize;
        }
        if axes[0] == axes[1] || axes[1] == axes[2] {
            return Err(bad());
        }
        Ok(Self {
            axes,
            intrinsic: upper,
        })
    }
    /// True for proper Euler sequences (first axis = third axis, e.g. ZXZ); false for
    /// Tait–Bryan sequences (three different axes, e.g. ZXY).
    #[must_use]
    pub fn is_proper(&self) -> bool {
        self.axes[0] == self.axes[2]
    }
    /// All 24 conventions: the 12 sequences, intrinsic then extrinsic.
    #[must_use]
    pub fn all() -> [Self; 24] {
        const S: [[usize; 3]; 12] = [
            [0, 1, 2],
            [0, 2, 1],
            [1, 0, 2],
            [1, 2, 0],
            [2, 0, 1],
            [2, 1, 0],
            [0, 1, 0],
            [0, 2, 0],
            [1, 0, 1],
            [1, 2, 1],
            [2, 0, 2],
            [2, 1, 2],
        ];
        core::array::from_fn(|i| Self {
            axes: S[i % 12],
            intrinsic: i < 12,
        })
    }
    /// The singular values of the middle angle (gimbal lock): ±π/2 for Tait–Bryan
    /// sequences, 0 and π for proper Euler sequences.
    #[must_use]
    pub fn singular_middle<T: Real>(&self) -> [T; 2] {
        if self.is_proper() {
            [T::zero(), T::PI()]
        } else {
            [-T::FRAC_PI_2(), T::FRAC_PI_2()]
        }
    }
}

impl FromStr for EulerSequence {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        Self::parse(s)
    }
}

impl fmt::Display for EulerSequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for a in self.axes {
            let c = [b'x', b'y', b'z'][a];
            let c = if self.intrinsic {
                c.to_ascii_uppercase()
            } else {
                c
            };
            write!(f, "{}", c as char)?;
        }
        Ok(())
    }
}

/// The elementary rotation quaternion about basis axis `axis` (0, 1, 2):
/// `sin(θ/2)` on that component, `cos(θ/2)` real.
pub fn axis_quat<T: Real>(axis: usize, angle: T) -> Quat<T> {
    axis_quat_with::<T, false>(axis, angle)
}

/// [`axis_quat`] by [`crate::trig::sin_cos`], or by [`crate::trig::sin_cos_reduced`] when
/// `REDUCED` (selects, not a store at a variable index: the batch loop vectorises).
#[inline(always)]
fn axis_quat_with<T: Real, const REDUCED: bool>(axis: usize, angle: T) -> Quat<T> {
    let (s, c) = crate::trig::sin_cos_by::<T, REDUCED>(angle * T::lit(0.5));
    let on = |i: usize| if axis == i { s } else { T::zero() };
    Quat::new(on(0), on(1), on(2), c)
}

/// The textbook elementary rotation matrix about basis axis `axis` (docs/unity-semantics.md §1.2):
/// `Rx = [[1,0,0],[0,c,−s],[0,s,c]]`, `Ry = [[c,0,s],[0,1,0],[−s,0,c]]`,
/// `Rz = [[c,−s,0],[s,c,0],[0,0,1]]`.
pub fn axis_matrix<T: Real>(axis: usize, angle: T) -> Mat3<T> {
    let (s, c) = crate::trig::sin_cos(angle);
    let (o, z) = (T::one(), T::zero());
    match axis {
        0 => Mat3::from_rows([[o, z, z], [z, c, -s], [z, s, c]]),
        1 => Mat3::from_rows([[c, z, s], [z, o, z], [-s, z, c]]),
        _ => Mat3::from_rows([[c, -s, z], [s, c, z], [z, z, o]]),
    }
}

fn check_angles<T: Real>(angles: [T; 3]) -> Result<()> {
    if angles.iter().all(|a| a.is_finite()) {
        Ok(())
    } else {
        Err(Error::NonFinite { arg: "angles" })
    }
}

/// The quaternion of Euler angles: intrinsic `q1 ⊗ q2 ⊗ q3`, extrinsic `q3 ⊗ q2 ⊗ q1`,
/// where `qi` turns `angles[i]` radians about `seq.axes[i]`.
///
/// # Examples
/// ```
/// use armillary_core::rotation::euler::{euler_to_quat, EulerSequence};
/// use armillary_core::unity::quaternion::euler;
/// use armillary_core::{deg_to_rad, Vec3};
/// // Unity's Quaternion.Euler(x, y, z) is extrinsic "zxy" with angles (z, x, y).
/// let (x, y, z) = (30.0_f64, 60.0, 45.0);
/// let seq = EulerSequence::parse("zxy").unwrap();
/// let q = euler_to_quat([deg_to_rad(z), deg_to_rad(x), deg_to_rad(y)], seq).unwrap();
/// let u = euler(Vec3::new(x, y, z));
/// assert!((q - u).norm() < 1e-15);
/// ```
pub fn euler_to_quat<T: Real>(angles: [T; 3], seq: EulerSequence) -> Result<Quat<T>> {
    check_angles(angles)?;
    Ok(euler_quat_with::<T, false>(angles, seq))
}

/// [`euler_to_quat`] without branches, for the batch kernel: the quaternion by
/// [`crate::trig::sin_cos_reduced`], and whether that equals [`euler_to_quat`]'s (every
/// half angle finite and within [`crate::trig::reduced_limit`]).
///
/// # Examples
/// ```
/// use armillary_core::rotation::euler::{euler_to_quat, euler_to_quat_reduced, EulerSequence};
/// let seq = EulerSequence::parse("ZXY").unwrap();
/// let (q, valid) = euler_to_quat_reduced([0.1, 0.2, 0.3_f64], seq);
/// assert!(valid && q == euler_to_quat([0.1, 0.2, 0.3], seq).unwrap());
/// assert!(!euler_to_quat_reduced([f64::NAN, 0.0, 0.0], seq).1);
/// ```
#[inline(always)]
pub fn euler_to_quat_reduced<T: Real>(angles: [T; 3], seq: EulerSequence) -> (Quat<T>, bool) {
    euler_to_quat_planned(angles, EulerQuatPlan::new(seq))
}

/// [`euler_to_quat_reduced`] by a plan (for the batch kernel, which builds it from
/// constants).
#[inline(always)]
pub(crate) fn euler_to_quat_planned<T: Real>(
    angles: [T; 3],
    plan: EulerQuatPlan,
) -> (Quat<T>, bool) {
    let limit = crate::trig::reduced_limit::<T>() + crate::trig::reduced_limit::<T>();
    let valid = angles.iter().fold(true, |ok, a| ok & (a.abs() <= limit));
    (plan.quat::<T, true>(angles), valid)
}

#[inline(always)]
fn euler_quat_with<T: Real, const REDUCED: bool>(angles: [T; 3], seq: EulerSequence) -> Quat<T> {
    EulerQuatPlan::new(seq).quat::<T, REDUCED>(angles)
}

/// How [`euler_to_quat`] multiplies the three axis quaternions of a sequence, as numbers a
/// loop can hold constant: the product `A ⊗ B ⊗ C` (intrinsic: angles 0, 1, 2; extrinsic:
/// 2, 1, 0), `A` about axis `i`, `B` about `j ≠ i`, `C` about `k` (Tait–Bryan, the third
/// axis) or `i` (proper Euler). A batch kernel builds it from constants
/// ([`EulerQuatPlan::of_axes`]) so that each sequence's loop is compiled on its own, with
/// no per-row choice of components.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct EulerQuatPlan {
    /// `A`'s angle is `angles[0]` (intrinsic) or `angles[2]` (extrinsic).
    pub intrinsic: bool,
    /// Axes of `A` and `B`, and the third axis.
    pub i: usize,
    pub j: usize,
    pub k: usize,
    /// `C` is about `i` (proper Euler) rather than `k` (Tait–Bryan).
    pub proper: bool,
}

impl EulerQuatPlan {
    /// The plan of `seq`.
    #[inline(always)]
    pub(crate) fn new(seq: EulerSequence) -> Self {
        let (a, c) = if seq.intrinsic {
            (seq.axes[0], seq.axes[2])
        } else {
            (seq.axes[2], seq.axes[0])
        };
        Self::of_axes(a, seq.axes[1], a == c, seq.intrinsic)
    }

    /// The plan of `A` about `i`, `B` about `j` (`i ≠ j`, both below 3), proper or not.
    #[inline(always)]
    pub(crate) const fn of_axes(i: usize, j: usize, proper: bool, intrinsic: bool) -> Self {
        Self {
            intrinsic,
            i,
            j,
            k: 3 - i - j,
            proper,
        }
    }

    /// `A ⊗ B ⊗ C`, the two Hamilton products written out for axis quaternions
    /// `(s e_axis, c)`. With `σ = ε_ijk` (+1 when `(i, j, k)` is a cyclic order of x, y, z):
    /// `P = A ⊗ B` has `P_i = s_A c_B`, `P_j = c_A s_B`, `P_k = σ s_A s_B`, `P_w = c_A c_B`;
    /// then `P ⊗ C`, Tait–Bryan (`C` about `k`):
    /// `(P_i c_C + σ P_j s_C, P_j c_C − σ P_i s_C, P_w s_C + P_k c_C, P_w c_C − P_k s_C)`,
    /// proper Euler (`C` about `i`):
    /// `(P_w s_C + P_i c_C, P_j c_C + σ P_k s_C, P_k c_C − σ P_j s_C, P_w c_C − P_i s_C)`
    /// (on components i, j, k, w). Each component is the sum of the (at most two) non-zero
    /// terms of the full product `Quat * Quat`, so the values are the full product's, bit for
    /// bit, but for the sign of a zero; the zero terms are not computed.
    #[inline(always)]
    pub(crate) fn quat<T: Real, const REDUCED: bool>(self, angles: [T; 3]) -> Quat<T> {
        let half = T::lit(0.5);
        let (first, last) = if self.intrinsic {
            (angles[0], angles[2])
        } else {
            (angles[2], angles[0])
        };
        let (sa, ca) = crate::trig::sin_cos_by::<T, REDUCED>(first * half);
        let (sb, cb) = crate::trig::sin_cos_by::<T, REDUCED>(angles[1] * half);
        let (sc, cc) = crate::trig::sin_cos_by::<T, REDUCED>(last * half);
        let cyclic = self.j == (self.i + 1) % 3;
        // σ x, exactly (a negation)
        let sg = |x: T| if cyclic { x } else { -x };
        let (pi, pj, pk, pw) = (sa * cb, ca * sb, sg(sa * sb), ca * cb);
        let (ri, rj, rk, rw) = if self.proper {
            (
                pw * sc + pi * cc,
                pj * cc + sg(pk * sc),
                pk * cc - sg(pj * sc),
                pw * cc - pi * sc,
            )
        } else {
            (
                pi * cc + sg(pj * sc),
                pj * cc - sg(pi * sc),
                pw * sc + pk * cc,
                pw * cc - pk * sc,
            )
        };
        let mut v = [T::zero(); 3];
        v[self.i] = ri;
        v[self.j] = rj;
        v[self.k] = rk;
        Quat::new(v[0], v[1], v[2], rw)
    }
}

/// The rotation matrix of Euler angles as a product of elementary matrices: intrinsic
/// `R1·R2·R3`, extrinsic `R3·R2·R1` (the lecture's "Euler Angles to Matrix Conversion").
///
/// # Examples
/// ```
/// use armillary_core::rotation::euler::{axis_matrix, euler_to_mat3, EulerSequence};
/// let m = euler_to_mat3([0.1_f64, 0.2, 0.3], "XYZ".parse().unwrap()).unwrap();
/// let p = axis_matrix(0, 0.1) * axis_matrix(1, 0.2) * axis_matrix(2, 0.3);
/// assert!((m - p).max_abs() == 0.0);
/// ```
pub fn euler_to_mat3<T: Real>(angles: [T; 3], seq: EulerSequence) -> Result<Mat3<T>> {
    check_angles(angles)?;
    let [r1, r2, r3] = core::array::from_fn(|i| axis_matrix(seq.axes[i], angles[i]));
    Ok(if seq.intrinsic {
        r1 * r2 * r3
    } else {
        r3 * r2 * r1
    })
}

/// Euler angles with what the decomposition had to assume.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerDecomposition<T> {
    /// The three angles (radians) in the order of the sequence letters: first and third in
    /// `(−π, π]`, middle in `[−π/2, π/2]` (Tait–Bryan) or `[0, π]` (proper Euler).
    pub angles: [T; 3],
    /// Distance (radians) of the middle angle from its nearest singular value.
    pub margin: T,
    /// True when the middle angle was at a singular value (within [`lock_threshold`]) and
    /// the third angle was therefore set to 0 (scipy's choice).
    pub third_zeroed: bool,
}

/// Margin (radians) below which [`quat_to_euler`] treats the rotation as exactly locked and
/// sets the third angle to 0: `64 ε` (1.4e-14 for f64). The rotation error this causes is
/// at most about the margin, so a few ulps; scipy uses 1e-7 rad.
#[must_use]
pub fn lock_threshold<T: Real>() -> T {
    T::EPS * T::lit(64.0)
}

/// Decomposes a (non-zero, not necessarily unit) quaternion into Euler angles.
///
/// Bernardes & Viollet (2022): with `(i, j, k)` the extrinsic axis order (intrinsic
/// sequences are reversed), `k = 3 − i − j` for proper sequences and `ε = ±1` the
/// Levi-Civita sign of `(i, j, k)`, set `(a, b, c, d) = (w, qi, qj, ε qk)` (proper) or
/// `(w − qj, qi + ε qk, qj + w, ε qk − qi)` (Tait–Bryan). Then `θ2 = 2 atan2(|c,d|, |a,b|)`
/// (minus π/2 for Tait–Bryan), `θ1,3 = atan2(b, a) ∓ atan2(d, c)`. For Tait–Bryan the middle
/// angle is evaluated as `atan2(2(w qj − ε qi qk), |a,b|·|c,d|)`, which is the same angle
/// (`|c,d|² − |a,b|² = 4(w qj − ε qi qk)`, `|a,b|² + |c,d|² = 2|q|²`) without cancellation.
/// At gimbal lock the third angle is set to 0, as scipy does.
///
/// The arithmetic is [`EulerPlan::decompose_scaled`]: `atan2` is [`crate::trig::atan2`] and
/// `|a,b|` is `√(a² + b²)` (inputs outside [`EulerPlan::SCALED`] are first divided by their
/// largest component, so neither under- nor overflows).
pub fn decompose<T: Real>(q: Quat<T>, seq: EulerSequence) -> Result<EulerDecomposition<T>> {
    EulerPlan::new(seq).decompose(q)
}

/// The largest magnitude among the components of `q`.
#[inline(always)]
fn largest_component<T: Real>(q: Quat<T>) -> T {
    q.x.abs().max(q.y.abs()).max(q.z.abs()).max(q.w.abs())
}

/// A sequence resolved for [`decompose`]: the extrinsic axis order `(i, j, k)` and the
/// sign `ε`, found once for many quaternions (the batch kernel's loop then has no branch
/// on the sequence, and none on the data).
///
/// # Examples
/// ```
/// use armillary_core::rotation::euler::{decompose, EulerPlan, EulerSequence};
/// use armillary_core::Quat;
/// let seq = EulerSequence::parse("ZXY").unwrap();
/// let q = Quat::new(0.1, 0.2, 0.3, 0.9_f64);
/// assert!(EulerPlan::scaled(q));
/// assert_eq!(EulerPlan::new(seq).decompose_scaled(q), decompose(q, seq).unwrap());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerPlan {
    axes: [usize; 3],
    sign: i8,
    symmetric: bool,
    extrinsic: bool,
}

impl EulerPlan {
    /// The largest component of a quaternion that [`EulerPlan::decompose_scaled`] takes
    /// without rescaling lies in `[1e-30, 1e30]` (f64) or `[1e-15, 1e15]` (f32): squares
    /// of sums of two components stay normal and finite.
    pub const SCALED: ([f64; 2], [f64; 2]) = ([1e-30, 1e30], [1e-15, 1e15]);

    /// Resolves `seq`.
    #[must_use]
    pub fn new(seq: EulerSequence) -> Self {
        let extrinsic = !seq.intrinsic;
        let [i, j, k0] = if extrinsic {
            seq.axes
        } else {
            [seq.axes[2], seq.axes[1], seq.axes[0]]
        };
        let symmetric = i == k0;
        let k = if symmetric { 3 - i - j } else { k0 };
        let (ii, jj, kk) = (i as i32, j as i32, k as i32);
        Self {
            axes: [i, j, k],
            sign: ((ii - jj) * (jj - kk) * (kk - ii) / 2) as i8,
            symmetric,
            extrinsic,
        }
    }

    /// Whether `q` is finite, non-zero and of a scale that
    /// [`EulerPlan::decompose_scaled`] takes as it is (see [`EulerPlan::SCALED`]).
    #[inline(always)]
    pub fn scaled<T: Real>(q: Quat<T>) -> bool {
        Self::in_scale(largest_component(q)) && q.is_finite()
    }

    /// Whether a largest component `big` lies in [`EulerPlan::SCALED`] (for `T`).
    #[inline(always)]
    fn in_scale<T: Real>(big: T) -> bool {
        let [lo, hi] = if crate::trig::is_single::<T>() {
            Self::SCALED.1
        } else {
            Self::SCALED.0
        };
        big >= T::lit(lo) && big <= T::lit(hi)
    }

    /// [`decompose`] with this plan: the zero or a non-finite quaternion is an error; one
    /// whose largest component is outside [`EulerPlan::SCALED`] is first divided by it
    /// (every formula is scale-invariant; other inputs are left untouched, bit for bit).
    pub fn decompose<T: Real>(&self, q: Quat<T>) -> Result<EulerDecomposition<T>> {
        if !q.is_finite() {
            return Err(Error::NonFinite { arg: "q" });
        }
        let big = largest_component(q);
        if big == T::zero() {
            return Err(Error::ZeroLength { arg: "q" });
        }
        let q = if Self::in_scale(big) {
            q
        } else {
            Quat::new(q.x / big, q.y / big, q.z / big, q.w / big)
        };
        Ok(self.decompose_scaled(q))
    }

    /// [`decompose`] of a quaternion for which [`EulerPlan::scaled`] holds, without checks
    /// or branches (any other input gives meaningless numbers).
    #[inline(always)]
    pub fn decompose_scaled<T: Real>(&self, q: Quat<T>) -> EulerDecomposition<T> {
        use crate::trig::{atan2, atan2_pos};
        let pick = |axis: usize| match axis {
            0 => q.x,
            1 => q.y,
            _ => q.z,
        };
        let [i, j, k] = self.axes;
        let (qi, qj, qk, w) = (pick(i), pick(j), pick(k), q.w);
        let sign = T::lit(self.sign as f64);
        let (a, b, c, d) = if self.symmetric {
            (w, qi, qj, qk * sign)
        } else {
            (w - qj, qi + qk * sign, qj + w, qk * sign - qi)
        };
        let r1 = (a * a + b * b).sqrt();
        let r2 = (c * c + d * d).sqrt();
        let two = T::lit(2.0);
        let middle = if self.symmetric {
            two * atan2_pos(r2, r1)
        } else {
            atan2(two * (w * qj - sign * qi * qk), r1 * r2)
        };
        let margin = two * atan2_pos(r1.min(r2), r1.max(r2));
        let half_sum = atan2(b, a);
        let half_diff = atan2(d, c);
        let locked = margin <= lock_threshold::<T>();
        // Unlocked: θ1,3 = half_sum ∓ half_diff. Locked with the middle angle 0 (proper) or
        // −π/2 (Tait–Bryan), only θ1 + θ3 is determined; at π or +π/2 only θ1 − θ3. The
        // determined one goes into the first angle, the other is 0.
        let (t_first, t_third) = (half_sum - half_diff, half_sum + half_diff);
        let (u0, u2) = if self.extrinsic {
            (t_first, t_third)
        } else {
            (t_third, t_first)
        };
        let l0 = if r2 <= r1 {
            two * half_sum
        } else if self.extrinsic {
            -two * half_diff
        } else {
            two * half_diff
        };
        let (mut a0, mut a2) = if locked { (l0, T::zero()) } else { (u0, u2) };
        if !self.symmetric {
            // the third angle (a2 when extrinsic, a0 when intrinsic) carries ε
            if self.extrinsic {
                a2 *= sign;
            } else {
                a0 *= sign;
            }
        }
        let (pi, tau) = (T::PI(), T::PI() * two);
        // Into (−π, π]: −π (which q and −q may produce through signed zeros) becomes π.
        let wrap = |a: T| {
            if a > pi {
                a - tau
            } else if a <= -pi {
                a + tau
            } else {
                a
            }
        };
        EulerDecomposition {
            angles: [wrap(a0), wrap(middle), wrap(a2)],
            margin,
            third_zeroed: locked,
        }
    }
}

/// Euler angles (radians) of a non-zero quaternion in the sequence `seq`; see [`decompose`].
///
/// # Examples
/// ```
/// use armillary_core::rotation::euler::{euler_to_quat, quat_to_euler, EulerSequence};
/// let seq = EulerSequence::parse("ZYX").unwrap();
/// let q = euler_to_quat([0.3_f64, -0.2, 1.1], seq).unwrap();
/// let a = quat_to_euler(q, seq).unwrap();
/// assert!((a[0] - 0.3).abs() < 1e-15 && (a[1] + 0.2).abs() < 1e-15 && (a[2] - 1.1).abs() < 1e-15);
/// ```
pub fn quat_to_euler<T: Real>(q: Quat<T>, seq: EulerSequence) -> Result<[T; 3]> {
    decompose(q, seq).map(|d| d.angles)
}

/// Euler angles of a rotation matrix, after checking it is one within `tol`
/// (`Mat3::check_rotation`, naming `arg`); via `Quat::from_mat3` and [`decompose`].
pub fn mat3_to_euler<T: Real>(
    m: &Mat3<T>,
    seq: EulerSequence,
    arg: &'static str,
    tol: T,
) -> Result<[T; 3]> {
    m.check_rotation(arg, tol)?;
    quat_to_euler(Quat::from_mat3(m), seq)
}

/// Gimbal-lock diagnostic of a rotation in a sequence.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GimbalLock<T> {
    /// True when the middle angle is within `tol` of a singular value.
    pub locked: bool,
    /// Distance (radians) of the middle angle from the nearest singular value.
    pub margin: T,
    /// True when [`quat_to_euler`] set the third angle to 0 for this rotation.
    pub third_zeroed: bool,
}

/// Whether the rotation `q` is in (or within `tol` radians of) gimbal lock in `seq`.
///
/// # Examples
/// ```
/// use armillary_core::rotation::euler::{euler_to_quat, gimbal_lock, EulerSequence};
/// let seq = EulerSequence::parse("zxy").unwrap(); // Unity's order
/// let q = euler_to_quat([0.5_f64, std::f64::consts::FRAC_PI_2, 0.2], seq).unwrap();
/// let g = gimbal_lock(q, seq, 1e-6).unwrap();
/// assert!(g.locked && g.third_zeroed && g.margin < 1e-14);
/// ```
pub fn gimbal_lock<T: Real>(q: Quat<T>, seq: EulerSequence, tol: T) -> Result<GimbalLock<T>> {
    if !(tol >= T::zero() && tol.is_finite()) {
        return Err(Error::Invalid {
            arg: "tol",
            detail: "must be a finite number ≥ 0".into(),
        });
    }
    let d = decompose(q, seq)?;
    Ok(GimbalLock {
        locked: d.margin <= tol,
        margin: d.margin,
        third_zeroed: d.third_zeroed,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{deg_to_rad, Vec3};

    #[test]
    fn planned_product_equals_the_full_product_of_axis_quaternions() {
        // The written-out product (EulerQuatPlan::quat) is the full Hamilton product of the
        // three axis quaternions with its zero terms left out: the same values (== takes
        // −0 for 0) for every convention, angles of both signs, zeros and beyond π.
        let vals = [0.0, -0.0, 0.3, -1.2, 2.0, 3.1, -4.0, 7.5, 1e3];
        for seq in EulerSequence::all() {
            for (n, &a) in vals.iter().enumerate() {
                for &b in &vals[n % 3..] {
                    let angles = [a, b, vals[(n * 5 + 2) % vals.len()]];
                    let q: [Quat<f64>; 3] =
                        core::array::from_fn(|i| axis_quat(seq.axes[i], angles[i]));
                    let full = if seq.intrinsic {
                        q[0] * q[1] * q[2]
                    } else {
                        q[2] * q[1] * q[0]
                    };
                    let got = euler_to_quat(angles, seq).unwrap();
                    assert_eq!(got, full, "{seq} {angles:?}");
                    let (r, valid) = euler_to_quat_reduced(angles, seq);
                    assert!(valid && r == full);
                    let a32 = angles.map(|x| x as f32);
                    let q32: [Quat<f32>; 3] =
                        core::array::from_fn(|i| axis_quat(seq.axes[i], a32[i]));
                    let full32 = if seq.intrinsic {
                        q32[0] * q32[1] * q32[2]
                    } else {
                        q32[2] * q32[1] * q32[0]
                    };
                    assert_eq!(euler_to_quat(a32, seq).unwrap(), full32);
                }
            }
        }
    }

    fn angle_between(a: Quat<f64>, b: Quat<f64>) -> f64 {
        let a = a.try_normalize().unwrap();
        let b = b.try_normalize().unwrap();
        // 4 atan2(|a − b|, |a + b|): the rotation angle, sign-insensitive.
        let (d, s) = ((a - b).norm(), (a + b).norm());
        4.0 * d.min(s).atan2(d.max(s))
    }

    #[test]
    fn parse_rules() {
        for s in ["xyx2", "XyZ", "xxy", "XYY", "", "abc", "XYZX", "xyzz"] {
            assert!(matches!(
                EulerSequence::parse(s),
                Err(Error::BadSequence { .. })
            ));
        }
        for s in EulerSequence::all() {
            assert_eq!(EulerSequence::parse(&s.to_string()).unwrap(), s);
        }
    }

    #[test]
    fn unity_mathematics_table() {
        // docs/unity-semantics.md §6.3 (G): UM EulerABC(x, y, z) is extrinsic "abc" with angles
        // taken by axis.
        let r = [-50.0, 28.0, 39.0].map(deg_to_rad::<f64>);
        let table = [
            ("xyz", [-0.4597331, 0.06979711, 0.3899215, 0.7948176]),
            ("xzy", [-0.3133549, 0.06979711, 0.3899215, 0.8630749]),
            ("yxz", [-0.4597331, 0.06979711, 0.1971690, 0.8630748]),
            ("yzx", [-0.4597331, 0.3435619, 0.1971690, 0.7948176]),
            ("zxy", [-0.3133549, 0.3435619, 0.3899215, 0.7948176]),
            ("zyx", [-0.3133549, 0.3435619, 0.1971690, 0.8630749]),
        ];
        for (s, want) in table {
            let seq = EulerSequence::parse(s).unwrap();
            let angles = seq.axes.map(|a| r[a]);
            let q = euler_to_quat(angles, seq).unwrap();
            assert!((q - Quat::from_array(want)).norm() < 1e-6, "{s}: {q:?}");
        }
    }

    #[test]
    fn round_trips_all_conventions_and_locks() {
        let samples = [
            [0.3, -0.2, 1.1],
            [-2.9, 1.4, 0.01],
            [1.0, 1.5707963267948966, -0.5],
            [1.0, -1.5707963267948966, -0.5],
            [0.2, 0.0, 0.7],
            [0.2, 3.141592653589793, 0.7],
            [1e-9, 1e-10, -1e-11],
        ];
        for seq in EulerSequence::all() {
            for a in samples {
                let q = euler_to_quat(a, seq).unwrap();
                let back = quat_to_euler(q, seq).unwrap();
                let q2 = euler_to_quat(back, seq).unwrap();
                assert!(angle_between(q, q2) < 1e-15, "{seq} {a:?} -> {back:?}");
                let m = euler_to_mat3(a, seq).unwrap();
                assert!((m - q.to_mat3()).max_abs() < 1e-15, "{seq}");
            }
        }
    }

    #[test]
    fn f32_works() {
        let seq = EulerSequence::parse("zxy").unwrap();
        let q = euler_to_quat([0.3_f32, 0.4, 0.5], seq).unwrap();
        let a = quat_to_euler(q, seq).unwrap();
        assert!((a[0] - 0.3).abs() < 1e-6 && (a[1] - 0.4).abs() < 1e-6);
        let _ = Vec3::new(a[0], a[1], a[2]);
    }
}
