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

use crate::rotation::axis_angle::quat_to_rotvec;
use crate::{Error, Quat, Real, Result, Vec3};

/// The world-frame rotation vector per unit time from the unit quaternion `a` to the unit
/// quaternion `b` over `h`: `log(b a⁻¹) / h` (the shorter of the two arcs; the rotation
/// vector `2 atan2(|v|, w) v/|v|` does not depend on the product's rounded norm).
fn rate<T: Real>(a: Quat<T>, b: Quat<T>, h: T) -> Result<Vec3<T>> {
    Ok(quat_to_rotvec(b * a.conjugate())? * (T::one() / h))
}

/// Angular velocities and accelerations of one sequence of rotations `q` (rows of 4, one
/// per time; need not be unit: each is normalised) at strictly increasing, finite `times`:
/// rows of 6 `(ωx, ωy, ωz, αx, αy, αz)` in `out`, in the world frame or (`body`) the
/// rotating body's. At least two samples; with two, the acceleration is zero.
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
    if n < 2 || q.len() != 4 * n || out.len() != 6 * n {
        return Err(Error::Invalid {
            arg: "q",
            detail: format!(
                "must hold one quaternion per time, at least two (got {} numbers for {n} times)",
                q.len()
            ),
        });
    }
    for i in 0..n {
        if !times[i].is_finite() {
            return Err(Error::NonFinite { arg: "times" });
        }
        if i > 0 && times[i] <= times[i - 1] {
            return Err(Error::Invalid {
                arg: "times",
                detail: "must be strictly increasing".into(),
            });
        }
    }
    let mut unit = Vec::with_capacity(n);
    for r in q.chunks_exact(4) {
        unit.push(
            Quat::new(r[0], r[1], r[2], r[3])
                .try_normalize()
                .ok_or(Error::ZeroLength { arg: "q" })?,
        );
    }
    // the rates of the n − 1 steps
    let mut steps = Vec::with_capacity(n - 1);
    for i in 0..n - 1 {
        steps.push(rate(unit[i], unit[i + 1], times[i + 1] - times[i])?);
    }
    let two = T::lit(2.0);
    let mut w = vec![Vec3::zero(); n];
    let mut a = vec![Vec3::zero(); n];
    w[0] = steps[0];
    w[n - 1] = steps[n - 2];
    for i in 1..n - 1 {
        let (h1, h2) = (times[i] - times[i - 1], times[i + 1] - times[i]);
        let s = h1 + h2;
        w[i] = (steps[i - 1] * h2 + steps[i] * h1) * (T::one() / s);
        a[i] = (steps[i] - steps[i - 1]) * (two / s);
    }
    if n > 2 {
        a[0] = a[1];
        a[n - 1] = a[n - 2];
    }
    for i in 0..n {
        let (mut wi, mut ai) = (w[i], a[i]);
        if body {
            let inv = unit[i].conjugate();
            wi = inv.rotate(wi);
            ai = inv.rotate(ai);
        }
        out[6 * i..6 * i + 6].copy_from_slice(&[wi.x, wi.y, wi.z, ai.x, ai.y, ai.z]);
    }
    Ok(())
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
}
