//! Angular velocity and acceleration from sampled rotations, by finite differences on the
//! rotation group: the relative rotations of neighbouring samples, `log(qᵢ₊₁ qᵢ⁻¹)`
//! (world frame), divided by their time steps, combined with the weights of the
//! three-point central difference on an uneven grid (Fornberg 1988, "Generation of finite
//! difference formulas on arbitrarily spaced grids", the first and second derivatives from
//! three points).
//!
//! With `h₁ = tᵢ − tᵢ₋₁`, `h₂ = tᵢ₊₁ − tᵢ`, `ω₋ = log(qᵢ qᵢ₋₁⁻¹)/h₁` and
//! `ω₊ = log(qᵢ₊₁ qᵢ⁻¹)/h₂` (rotation vectors per time):
//! `ωᵢ = (h₂ ω₋ + h₁ ω₊)/(h₁ + h₂)` and `αᵢ = 2 (ω₊ − ω₋)/(h₁ + h₂)`, exact for rotations
//! about a fixed axis whose angle is a quadratic in time (constant rate or constant angular
//! acceleration); second order in the step otherwise. At the ends the one-sided difference
//! of the first or last step (`ω₀ = ω₊` at 0), and the acceleration of the neighbouring
//! interior sample. The body-frame values are `Rᵢᵀ ω` and `Rᵢᵀ α` (`d/dt (Rᵀω) = Rᵀω̇`, as
//! `Ṙᵀω = −Rᵀ(ω × ω) = 0`).

use crate::rotation::axis_angle::{quat_to_rotvec, quat_to_rotvec_reduced};
use crate::{Error, Quat, Real, Result, Vec3};

/// The world-frame rotation vector per unit time from the quaternion `a` to the quaternion
/// `b` (any non-zero norms) over a step of `1 / inv_h`: `log(b a*) · inv_h` (the shorter of
/// the two arcs), without a branch, and whether it is valid. The rotation vector
/// `2 atan2(|v|, w) v/|v|` of `d = b a*` does not depend on `|d|`, so the inputs are not
/// normalised. Not valid: `d` with a zero (or underflowing) vector part (no motion, or `a`
/// or `b` zero), an overflowing one, or NaN; [`step_rate`] gives those.
///
/// # Examples
/// ```
/// use armillary_core::rotation::velocity::step_rate_reduced;
/// use armillary_core::Quat;
/// let a = Quat::new(0.0, 0.0, 0.0, 2.0_f64); // the identity, not normalised
/// let b = Quat::new(0.0, 0.0, 0.5_f64.sin(), 0.5_f64.cos()); // 1 rad about z
/// let (w, ok) = step_rate_reduced(a, b, 4.0); // over 0.25 s
/// assert!(ok && (w.z - 4.0).abs() < 1e-15 && w.x == 0.0);
/// ```
#[inline(always)]
pub fn step_rate_reduced<T: Real>(a: Quat<T>, b: Quat<T>, inv_h: T) -> (Vec3<T>, bool) {
    let (v, valid) = quat_to_rotvec_reduced(b * a.conjugate());
    (v * inv_h, valid)
}

/// [`step_rate_reduced`] for every input: equal to it where that is valid; the NaN vector if
/// `a` or `b` holds NaN or ±∞; otherwise from the normalised quaternions (extreme norms,
/// and the zero vector for no motion). A zero quaternion is `ZeroLength`.
///
/// # Examples
/// ```
/// use armillary_core::rotation::velocity::step_rate;
/// use armillary_core::Quat;
/// let i = Quat::<f64>::identity();
/// assert_eq!(step_rate(i, i * 3.0, 10.0).unwrap().to_array(), [0.0; 3]); // no motion
/// assert!(step_rate(i, Quat::new(0.0, 0.0, 0.0, 0.0), 1.0).is_err());
/// assert!(step_rate(i, Quat::new(f64::NAN, 0.0, 0.0, 1.0), 1.0).unwrap().x.is_nan());
/// ```
pub fn step_rate<T: Real>(a: Quat<T>, b: Quat<T>, inv_h: T) -> Result<Vec3<T>> {
    let (w, valid) = step_rate_reduced(a, b, inv_h);
    if valid {
        return Ok(w);
    }
    if !(a.is_finite() && b.is_finite()) {
        return Ok(Vec3::splat(T::nan()));
    }
    let zero = Error::ZeroLength { arg: "q" };
    let (a, b) = (
        a.try_normalize().ok_or(zero.clone())?,
        b.try_normalize().ok_or(zero)?,
    );
    Ok(quat_to_rotvec(b * a.conjugate())? * inv_h)
}

/// The three-point central difference on an uneven grid from the rates `prev` (over the
/// step `h1` before the sample) and `next` (over `h2` after it): the velocity
/// `(h2 prev + h1 next)/(h1 + h2)` and the acceleration `2 (next − prev)/(h1 + h2)`
/// (module documentation).
///
/// # Examples
/// ```
/// use armillary_core::rotation::velocity::central_difference;
/// use armillary_core::Vec3;
/// let (w, a) = central_difference(Vec3::splat(1.0), Vec3::splat(3.0), 1.0, 1.0_f64);
/// assert_eq!((w.x, a.x), (2.0, 2.0));
/// ```
#[inline(always)]
pub fn central_difference<T: Real>(
    prev: Vec3<T>,
    next: Vec3<T>,
    h1: T,
    h2: T,
) -> (Vec3<T>, Vec3<T>) {
    let s = h1 + h2;
    (
        (prev * h2 + next * h1) * (T::one() / s),
        (next - prev) * (T::lit(2.0) / s),
    )
}

/// A world-frame vector `v` in the frame of the body turned by `q` (any non-zero norm):
/// `Rᵀ v` with `R` the rotation matrix of `q / |q|`, without a branch
/// ([`Quat::to_rotation_mat3_reduced`]), and whether it is valid; [`to_body`] for all `q`.
///
/// # Examples
/// ```
/// use armillary_core::rotation::velocity::to_body_reduced;
/// use armillary_core::{Quat, Vec3};
/// let h = 0.5_f64.sqrt();
/// let (b, ok) = to_body_reduced(Quat::new(0.0, 0.0, h, h), Vec3::new(0.0, 1.0, 0.0));
/// assert!(ok && (b.x - 1.0).abs() < 1e-15); // the world's y is the body's x
/// ```
#[inline(always)]
pub fn to_body_reduced<T: Real>(q: Quat<T>, v: Vec3<T>) -> (Vec3<T>, bool) {
    let (m, valid) = q.to_rotation_mat3_reduced();
    (m.transpose().mul_vec(v), valid)
}

/// [`to_body_reduced`] for every `q`: the NaN vector for a non-finite `q`, `ZeroLength` for
/// zero, extreme norms through [`Quat::to_rotation_mat3`].
///
/// # Examples
/// ```
/// use armillary_core::rotation::velocity::to_body;
/// use armillary_core::{Quat, Vec3};
/// let v = Vec3::new(1.0, 2.0, 3.0_f64);
/// let b = to_body(Quat::new(0.0, 0.0, 0.0, 1e-300), v).unwrap(); // the identity, rescaled
/// assert!((b - v).length() < 1e-15);
/// assert!(to_body(Quat::new(0.0, 0.0, 0.0, 0.0), v).is_err());
/// ```
pub fn to_body<T: Real>(q: Quat<T>, v: Vec3<T>) -> Result<Vec3<T>> {
    let (b, valid) = to_body_reduced(q, v);
    if valid {
        Ok(b)
    } else if !q.is_finite() {
        Ok(Vec3::splat(T::nan()))
    } else {
        let m = q.to_rotation_mat3().ok_or(Error::ZeroLength { arg: "q" })?;
        Ok(m.transpose().mul_vec(v))
    }
}

/// Checks `times` (at least two, finite, strictly increasing).
pub(crate) fn check_times<T: Real>(times: &[T]) -> Result<()> {
    if times.len() < 2 {
        return Err(Error::Invalid {
            arg: "q",
            detail: format!(
                "must hold one quaternion per time, at least two (got {} times)",
                times.len()
            ),
        });
    }
    if times.iter().any(|t| !t.is_finite()) {
        return Err(Error::NonFinite { arg: "times" });
    }
    if times.windows(2).any(|w| w[1] <= w[0]) {
        return Err(Error::Invalid {
            arg: "times",
            detail: "must be strictly increasing".into(),
        });
    }
    Ok(())
}

/// Angular velocities and accelerations of one sequence of rotations `q` (rows of 4, one
/// per time; any non-zero norms) at strictly increasing, finite `times`: rows of 6
/// `(ωx, ωy, ωz, αx, αy, αz)` in `out`, in the world frame or (`body`) the rotating
/// body's. At least two samples; with two, the acceleration is zero. A quaternion with
/// NaN or ±∞ gives NaN in the rows that use it; a zero one is `ZeroLength`.
///
/// # Examples
/// ```
/// use armillary_core::rotation::velocity::angular_velocity;
/// use armillary_core::rotation::axis_angle::rotvec_to_quat;
/// use armillary_core::Vec3;
/// // 0.5 rad/s about z, sampled at uneven times: exactly 0.5 everywhere, no acceleration
/// let times = [0.0, 0.1, 0.35, 0.4_f64];
/// let mut q = Vec::new();
/// for t in times {
///     q.extend(rotvec_to_quat(Vec3::new(0.0, 0.0, 0.5 * t)).unwrap().to_array());
/// }
/// let mut out = [0.0; 24];
/// angular_velocity(&times, &q, false, &mut out).unwrap();
/// assert!(out.chunks(6).all(|r| (r[2] - 0.5).abs() < 1e-14 && r[5].abs() < 1e-12));
/// ```
pub fn angular_velocity<T: Real>(times: &[T], q: &[T], body: bool, out: &mut [T]) -> Result<()> {
    let n = times.len();
    check_times(times)?;
    if q.len() != 4 * n || out.len() != 6 * n {
        return Err(Error::Invalid {
            arg: "q",
            detail: format!(
                "must hold one quaternion per time, at least two (got {} numbers for {n} times)",
                q.len()
            ),
        });
    }
    // the batch loop with one sequence (in parallel over the samples for long ones)
    crate::batch::rotation::angular_velocity(times, q, body, out).map_err(|e| e.error)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::axis_angle::rotvec_to_quat;

    #[test]
    fn constant_acceleration_about_a_fixed_axis_is_exact() {
        // θ(t) = 0.3 t + 0.5 · 0.8 t² about a tilted axis, uneven times
        let axis = Vec3::new(0.48, 0.6, 0.64_f64);
        let times = [0.0, 0.05, 0.3, 0.32, 0.7, 1.0];
        let mut q = Vec::new();
        for t in times {
            let th = 0.3 * t + 0.4 * t * t;
            q.extend(rotvec_to_quat(axis * th).unwrap().to_array());
        }
        let mut out = [0.0; 36];
        angular_velocity(&times, &q, false, &mut out).unwrap();
        for (i, t) in times.iter().enumerate().skip(1).take(4) {
            let r = &out[6 * i..6 * i + 6];
            let w = 0.3 + 0.8 * t;
            for k in 0..3 {
                assert!((r[k] - w * axis[k]).abs() < 1e-12, "{i} {r:?}");
                assert!((r[3 + k] - 0.8 * axis[k]).abs() < 1e-11, "{i} {r:?}");
            }
        }
        // body frame: about a fixed axis the same numbers
        let mut body = [0.0; 36];
        angular_velocity(&times, &q, true, &mut body).unwrap();
        assert!(out.iter().zip(body).all(|(a, b)| (a - b).abs() < 1e-12));
    }

    #[test]
    fn bad_times_and_shapes_are_errors() {
        let q = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        let mut out = [0.0; 12];
        assert!(angular_velocity(&[0.0, 0.0], &q, false, &mut out).is_err());
        assert!(angular_velocity(&[0.0, f64::NAN], &q, false, &mut out).is_err());
        assert!(angular_velocity(&[0.0], &q[..4], false, &mut out[..6]).is_err());
        assert!(angular_velocity(&[0.0, 1.0], &[0.0; 8], false, &mut out).is_err());
    }

    /// A wobbling motion of `m` sequences at `n` uneven times, step-major, not normalised.
    fn wobble(n: usize, m: usize) -> (Vec<f64>, Vec<f64>) {
        let times: Vec<f64> = (0..n)
            .map(|i| i as f64 * 0.01 + 0.003 * (i as f64).sin())
            .collect();
        let mut q = Vec::with_capacity(4 * n * m);
        for &t in &times {
            for j in 0..m {
                let v = Vec3::new(t.sin(), (2.0 * t + j as f64).cos(), 0.3 * t * j as f64);
                let r = rotvec_to_quat(v).unwrap() * (1.0 + 0.5 * j as f64);
                q.extend(r.to_array());
            }
        }
        (times, q)
    }

    #[test]
    fn many_sequences_in_blocks_and_threads_equal_each_alone_bit_for_bit() {
        // 3 sequences (block of 1365 samples) and 40 000 samples: several blocks and,
        // above the batch threshold, several threads
        for (n, m) in [(2, 3), (3, 1), (5, 2), (1500, 3), (40_000, 3)] {
            let (times, q) = wobble(n, m);
            for body in [false, true] {
                let mut all = vec![0.0; 6 * n * m];
                crate::batch::rotation::angular_velocity(&times, &q, body, &mut all).unwrap();
                for j in 0..m {
                    let one: Vec<f64> = (0..n)
                        .flat_map(|i| q[4 * (i * m + j)..][..4].to_vec())
                        .collect();
                    let mut out = vec![0.0; 6 * n];
                    angular_velocity(&times, &one, body, &mut out).unwrap();
                    for i in 0..n {
                        assert_eq!(
                            &out[6 * i..6 * i + 6],
                            &all[6 * (i * m + j)..][..6],
                            "{n} {m} {i} {j}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn still_samples_nan_and_zero_quaternions() {
        let (times, mut q) = wobble(6, 1);
        // no motion between samples 3 and 4: that step's rate is zero
        let q3: Vec<f64> = q[12..16].to_vec();
        q[16..20].copy_from_slice(&q3);
        let mut out = [0.0; 36];
        angular_velocity(&times, &q, false, &mut out).unwrap();
        let (a, b) = (
            Quat::from_array(q3.clone().try_into().unwrap()),
            Quat::from_array(q3.try_into().unwrap()),
        );
        assert_eq!(step_rate(a, b, 1.0).unwrap().to_array(), [0.0; 3]);
        assert!(out.iter().all(|x| x.is_finite()));
        // NaN at sample 2: the rows that use it (samples 1 to 3; the ends' accelerations
        // are those of samples 1 and 4) are NaN, sample 5's velocity is not
        let mut bad = q.clone();
        bad[8] = f64::NAN;
        angular_velocity(&times, &bad, true, &mut out).unwrap();
        assert!(out[6..24].iter().all(|x| x.is_nan()));
        assert!(out[30..33].iter().all(|x| x.is_finite()));
        // extreme norms (the checked forms of the step and of the body rotation): the
        // numbers of the unit quaternions
        let mut tiny = q.clone();
        for x in &mut tiny[4..8] {
            *x *= 1e-300;
        }
        let (mut a, mut b) = ([0.0; 36], [0.0; 36]);
        angular_velocity(&times, &q, true, &mut a).unwrap();
        angular_velocity(&times, &tiny, true, &mut b).unwrap();
        assert!(a
            .iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() < 1e-12 * (1.0 + x.abs())));
        // a zero quaternion: the error, and the batch names its row
        let mut zero = q.clone();
        zero[12..16].copy_from_slice(&[0.0; 4]);
        assert!(matches!(
            angular_velocity(&times, &zero, false, &mut out),
            Err(Error::ZeroLength { arg: "q" })
        ));
        let e =
            crate::batch::rotation::angular_velocity(&times, &zero, false, &mut out).unwrap_err();
        assert_eq!(e.index, Some(3));
    }
}
