//! A C² rotation spline: between consecutive keys the rotation vector of the relative
//! rotation is a cubic in time, and angular rate and acceleration are continuous at the keys.
//!
//! This is the method of scipy's `RotationSpline` ("Smooth Attitude Interpolation",
//! N. Mayorov, the reference cited by scipy), implemented from its equations:
//!
//! - keys `R_i` at times `t_i`, `Δ_i = t_{i+1} − t_i`, `r_i = rotvec(R_i⁻¹ R_{i+1})`;
//! - on segment i, `R(t) = R_i · exp(θ_i(τ))`, `τ = t − t_i`, with the cubic `θ_i(0) = 0`,
//!   `θ_i'(0) = ω_i`, `θ_i(Δ_i) = r_i`, `θ_i'(Δ_i) = A(r_i) ω_{i+1}`, where `ω_i` is the
//!   angular rate at key i and `A(r)` maps angular rate to rotation-vector rate;
//! - the end rates are fixed (`ω_0 = r_0/Δ_0`, `ω_n = r_{n−1}/Δ_{n−1}`) and the interior rates
//!   solve the block-tridiagonal system that makes angular acceleration continuous; its
//!   non-linear term is handled by fixed-point iteration (relative tolerance 1e-9, as
//!   scipy). Outside the key times the end cubics are extrapolated.
//! - [`RotationSpline::new`] iterates up to 100 times and returns the converged spline.
//!   Where scipy's 10 iterations suffice (the usual case) that equals scipy's to rounding;
//!   where more are needed (keys that turn far between them) scipy returns its unconverged
//!   10th iterate. [`RotationSpline::with_iteration`] takes scipy's limits instead
//!   (`MAX_ITER = 10`, `TOL = 1e-9`, unconverged accepted), for the scipy drop-in. A system
//!   whose iterate is no longer finite (it diverges; scipy then returns garbage or NaN) is
//!   refused with an error either way.

use crate::rotation::axis_angle::skew;
use crate::rotation::axis_angle::{quat_to_rotvec, rotvec_to_quat};
use crate::{Error, Mat3, Quat, Real, Result, Vec3};

/// Fixed-point iterations allowed for the angular rates by [`RotationSpline::new`]. scipy
/// stops after 10 whether or not it has converged; `new` goes on to 100 (the result is then
/// the converged spline, which can differ from scipy's unconverged one) and refuses a system
/// that does not converge.
const MAX_ITER: usize = 100;

/// The relative tolerance of the angular-rate iteration (scipy's `RotationSpline.TOL`).
const TOL: f64 = 1e-9;

/// `A(r)`: angular rate → rotation-vector derivative, `I + ½ [r]× + k [r]×²` with
/// `k = (1 − (θ/2) cot(θ/2)) / θ²` (series `1/12 + θ²/720` below θ = 1e-4).
fn rate_to_rotvec_dot<T: Real>(r: Vec3<T>) -> Mat3<T> {
    let th = r.length();
    let k = if th > T::lit(1e-4) {
        (T::one() - T::lit(0.5) * th / (T::lit(0.5) * th).tan()) / (th * th)
    } else {
        T::lit(1.0 / 12.0) + th * th / T::lit(720.0)
    };
    let s = skew(r);
    Mat3::identity() + s.scale(T::lit(0.5)) + (s * s).scale(k)
}

/// `A(r)⁻¹`: rotation-vector derivative → angular rate, `I − k1 [r]× + k2 [r]×²` with
/// `k1 = (1 − cos θ)/θ²`, `k2 = (θ − sin θ)/θ³` (series below θ = 1e-4).
fn rotvec_dot_to_rate<T: Real>(r: Vec3<T>) -> Mat3<T> {
    let th = r.length();
    let (k1, k2) = if th > T::lit(1e-4) {
        let (s, c) = crate::trig::sin_cos(th);
        ((T::one() - c) / (th * th), (th - s) / (th * th * th))
    } else {
        (
            T::lit(0.5) - th * th / T::lit(24.0),
            T::lit(1.0 / 6.0) - th * th / T::lit(120.0),
        )
    };
    let s = skew(r);
    Mat3::identity() - s.scale(k1) + (s * s).scale(k2)
}

/// The part of the angular acceleration quadratic in the rotation-vector rate.
fn accel_nonlinear<T: Real>(r: Vec3<T>, rd: Vec3<T>) -> Vec3<T> {
    let th = r.length();
    let dp = r.dot(rd);
    let cp = r.cross(rd);
    let ccp = r.cross(cp);
    let dccp = rd.cross(cp);
    let (k1, k2, k3) = if th > T::lit(1e-4) {
        let (s, c) = crate::trig::sin_cos(th);
        let th2 = th * th;
        (
            (-th * s - T::lit(2.0) * (c - T::one())) / (th2 * th2),
            (T::lit(-2.0) * th + T::lit(3.0) * s - th * c) / (th2 * th2 * th),
            (th - s) / (th2 * th),
        )
    } else {
        let th2 = th * th;
        (
            T::lit(1.0 / 12.0) - th2 / T::lit(180.0),
            T::lit(-1.0 / 60.0) + th2 / T::lit(12604.0),
            T::lit(1.0 / 6.0) - th2 / T::lit(120.0),
        )
    };
    (cp * k1 + ccp * k2) * dp + dccp * k3
}

/// Solves the block-tridiagonal system `sub_k x_{k−1} + d_k x_k + sup_k x_{k+1} = b_k`
/// (3x3 blocks, diagonal blocks `d_k I`) by block Gaussian elimination (block Thomas).
fn solve_block_tridiagonal<T: Real>(
    sub: &[Mat3<T>],
    diag: &[T],
    sup: &[Mat3<T>],
    b: &[Vec3<T>],
) -> Option<Vec<Vec3<T>>> {
    let n = diag.len();
    let mut c: Vec<Mat3<T>> = Vec::with_capacity(n);
    let mut y: Vec<Vec3<T>> = Vec::with_capacity(n);
    for k in 0..n {
        let mut dk = Mat3::identity().scale(diag[k]);
        let mut bk = b[k];
        if k > 0 {
            dk = dk - sub[k - 1] * c[k - 1];
            bk -= sub[k - 1].mul_vec(y[k - 1]);
        }
        let inv = dk.try_inverse()?;
        c.push(if k + 1 < n {
            inv * sup[k]
        } else {
            Mat3::zero()
        });
        y.push(inv.mul_vec(bk));
    }
    for k in (0..n.saturating_sub(1)).rev() {
        let next = y[k + 1];
        y[k] -= c[k].mul_vec(next);
    }
    Some(y)
}

/// A C² rotation spline (scipy's `RotationSpline` method).
#[derive(Clone, Debug)]
pub struct RotationSpline<T> {
    times: Vec<T>,
    keys: Vec<Quat<T>>,
    /// Per segment: cubic coefficients (τ³, τ², τ) of the rotation vector.
    coeff: Vec<[Vec3<T>; 3]>,
}

impl<T: Real> RotationSpline<T> {
    /// Builds the spline through `keys` at strictly increasing `times` (at least 2), with the
    /// angular rates iterated to convergence (at most 100 steps, relative tolerance 1e-9).
    ///
    /// # Examples
    /// ```
    /// use armillary_core::interp::rotation_spline::RotationSpline;
    /// use armillary_core::Quat;
    /// let keys = [Quat::identity(), Quat::new(0.0, 0.0, 0.5_f64.sin(), 0.5_f64.cos())];
    /// let s = RotationSpline::new(&[0.0, 1.0], &keys).unwrap();
    /// assert!((s.sample(1.0).dot(keys[1]).abs() - 1.0).abs() < 1e-12);
    /// ```
    pub fn new(times: &[T], keys: &[Quat<T>]) -> Result<Self> {
        Self::with_iteration(times, keys, MAX_ITER, T::lit(TOL), true)
    }

    /// [`RotationSpline::new`] with the iteration's limits given: at most `max_iter` steps,
    /// stopping when every rate component changes by less than `tol · (1 + |new|)` (scipy's
    /// test). With `require_convergence` false the last iterate is used when `max_iter`
    /// steps did not converge, as scipy does (`with_iteration(t, k, 10, 1e-9, false)` is
    /// scipy's `RotationSpline`); an iterate that is not finite is refused either way.
    ///
    /// # Examples
    /// ```
    /// use armillary_core::interp::rotation_spline::RotationSpline;
    /// use armillary_core::Quat;
    /// let keys: Vec<Quat<f64>> = (0..4)
    ///     .map(|i| Quat::new(0.0, (0.4 * i as f64).sin(), 0.0, (0.4 * i as f64).cos()))
    ///     .collect();
    /// let t = [0.0, 1.0, 2.5, 3.0];
    /// let scipy = RotationSpline::with_iteration(&t, &keys, 10, 1e-9, false).unwrap();
    /// let ours = RotationSpline::new(&t, &keys).unwrap();
    /// assert!((scipy.sample(1.7).dot(ours.sample(1.7)).abs() - 1.0).abs() < 1e-12);
    /// ```
    pub fn with_iteration(
        times: &[T],
        keys: &[Quat<T>],
        max_iter: usize,
        tol: T,
        require_convergence: bool,
    ) -> Result<Self> {
        let keys = super::unit_keys(times, keys, 2, "rotations")?;
        let m = keys.len() - 1;
        let dt: Vec<T> = times.windows(2).map(|w| w[1] - w[0]).collect();
        let r: Vec<Vec3<T>> = (0..m)
            .map(|i| quat_to_rotvec(keys[i].conjugate() * keys[i + 1]))
            .collect::<Result<_>>()?;
        // rates[i] is the angular rate at key i (n = m + 1 of them). The first guess for
        // every rate but the first is the mean rate of the segment before it (as scipy's),
        // so that the fixed-point iteration below ends where scipy's does.
        let mut rates: Vec<Vec3<T>> = vec![r[0] / dt[0]];
        rates.extend((0..m).map(|i| r[i] / dt[i]));
        let a: Vec<Mat3<T>> = r.iter().map(|ri| rate_to_rotvec_dot(*ri)).collect();
        if m >= 2 {
            let a_inv: Vec<Mat3<T>> = r.iter().map(|ri| rotvec_dot_to_rate(*ri)).collect();
            let two = T::lit(2.0);
            // unknowns: rates at keys 1..m−1 (m − 1 of them)
            let sub: Vec<Mat3<T>> = (1..m - 1).map(|k| a_inv[k].scale(two / dt[k])).collect();
            let sup: Vec<Mat3<T>> = (1..m - 1).map(|k| a[k].scale(two / dt[k])).collect();
            let diag: Vec<T> = (0..m - 1)
                .map(|k| T::lit(4.0) * (T::one() / dt[k] + T::one() / dt[k + 1]))
                .collect();
            let mut b0: Vec<Vec3<T>> = (0..m - 1)
                .map(|k| {
                    (r[k] / (dt[k] * dt[k]) + r[k + 1] / (dt[k + 1] * dt[k + 1])) * T::lit(6.0)
                })
                .collect();
            b0[0] -= a_inv[0].mul_vec(rates[0]) * (two / dt[0]);
            let last = m - 2;
            b0[last] -= a[m - 1].mul_vec(rates[m]) * (two / dt[m - 1]);
            let (mut converged, mut finite) = (false, true);
            for _ in 0..max_iter {
                // rotation-vector rate at the end of segment k is A(r_k) ω_{k+1}
                let b: Vec<Vec3<T>> = (0..m - 1)
                    .map(|k| b0[k] - accel_nonlinear(r[k], a[k].mul_vec(rates[k + 1])))
                    .collect();
                let x = solve_block_tridiagonal(&sub, &diag, &sup, &b).ok_or(Error::Singular {
                    arg: "rotation spline system",
                })?;
                finite = x.iter().all(|v| v.is_finite());
                converged = finite;
                for (k, xk) in x.iter().enumerate() {
                    let old = rates[k + 1];
                    let close = |n: T, o: T| (n - o).abs() < tol * (T::one() + n.abs());
                    if !(close(xk.x, old.x) && close(xk.y, old.y) && close(xk.z, old.z)) {
                        converged = false;
                    }
                    rates[k + 1] = *xk;
                }
                if converged || !finite {
                    break;
                }
            }
            if !finite || (require_convergence && !converged) {
                // diverging (or too slow to be meaningful): scipy would return its 10th
                // iterate, which is neither C² nor near a solution; we refuse instead.
                return Err(Error::Invalid {
                    arg: "rotations",
                    detail: format!(
                        "the C² spline's angular-rate iteration did not converge in {max_iter} steps: \
                         the keys turn too far for their time steps; add keys or use SquadSpline (C¹, always defined)"
                    ),
                });
            }
        }
        let coeff = (0..m)
            .map(|i| {
                let (d, w0) = (dt[i], rates[i]);
                let w1 = if m == 1 {
                    w0
                } else {
                    a[i].mul_vec(rates[i + 1])
                };
                let c3 = (r[i] * T::lit(-2.0) + w0 * d + w1 * d) / (d * d * d);
                let c2 = (r[i] * T::lit(3.0) - w0 * (T::lit(2.0) * d) - w1 * d) / (d * d);
                [c3, c2, w0]
            })
            .collect();
        Ok(Self {
            times: times.to_vec(),
            keys,
            coeff,
        })
    }

    /// The key times.
    #[must_use]
    pub fn times(&self) -> &[T] {
        &self.times
    }

    /// Per segment `i`, the coefficients `[c3, c2, c1]` of its rotation vector
    /// `θ_i(τ) = c3 τ³ + c2 τ² + c1 τ` (`τ = t − t_i`), the rotation being `keys[i] · exp(θ_i)`:
    /// scipy's `RotationSpline.interpolator` holds the same numbers as a `PPoly`.
    ///
    /// # Examples
    /// ```
    /// use armillary_core::interp::rotation_spline::RotationSpline;
    /// use armillary_core::Quat;
    /// // two keys 1 rad apart about z, 2 s apart: a constant rate of 0.5 rad/s
    /// let keys = [Quat::identity(), Quat::new(0.0, 0.0, 0.5_f64.sin(), 0.5_f64.cos())];
    /// let s = RotationSpline::new(&[0.0, 2.0], &keys).unwrap();
    /// let [c3, c2, c1] = s.coefficients()[0];
    /// assert!(c3.length() < 1e-15 && c2.length() < 1e-15);
    /// assert!((c1.z - 0.5).abs() < 1e-15 && c1.x.abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn coefficients(&self) -> &[[Vec3<T>; 3]] {
        &self.coeff
    }

    fn segment(&self, t: T) -> (usize, T) {
        let m = self.coeff.len();
        let k = self.times.partition_point(|x| *x <= t);
        let i = k.saturating_sub(1).min(m - 1);
        (i, t - self.times[i])
    }

    fn theta(&self, i: usize, tau: T) -> (Vec3<T>, Vec3<T>, Vec3<T>) {
        let [c3, c2, c1] = self.coeff[i];
        let th = ((c3 * tau + c2) * tau + c1) * tau;
        let d1 = (c3 * (T::lit(3.0) * tau) + c2 * T::lit(2.0)) * tau + c1;
        let d2 = c3 * (T::lit(6.0) * tau) + c2 * T::lit(2.0);
        (th, d1, d2)
    }

    /// The rotation at time `t` (the end cubics are extrapolated outside the keys).
    pub fn sample(&self, t: T) -> Quat<T> {
        let (i, tau) = self.segment(t);
        let (th, _, _) = self.theta(i, tau);
        self.keys[i] * rotvec_to_quat(th).unwrap_or_else(|_| Quat::identity())
    }

    /// The angular rate (rad per time unit, in the rotating frame, as scipy's) at `t`.
    pub fn angular_rate(&self, t: T) -> Vec3<T> {
        let (i, tau) = self.segment(t);
        let (th, d1, _) = self.theta(i, tau);
        rotvec_dot_to_rate(th).mul_vec(d1)
    }

    /// The angular acceleration at `t`.
    pub fn angular_acceleration(&self, t: T) -> Vec3<T> {
        let (i, tau) = self.segment(t);
        let (th, d1, d2) = self.theta(i, tau);
        rotvec_dot_to_rate(th).mul_vec(d2) + accel_nonlinear(th, d1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::unity::quaternion::euler;

    #[test]
    fn passes_through_keys_and_is_c2() {
        let times = [0.0, 1.0, 2.5, 3.0, 5.0];
        let keys: Vec<Quat<f64>> = [
            (0.0, 0.0, 0.0),
            (20.0, 80.0, 10.0),
            (-30.0, 150.0, 40.0),
            (10.0, 220.0, -20.0),
            (60.0, 300.0, 0.0),
        ]
        .iter()
        .map(|(x, y, z)| euler(Vec3::new(*x, *y, *z)))
        .collect();
        let s = RotationSpline::new(&times, &keys).unwrap();
        for (t, k) in times.iter().zip(&keys) {
            assert!((s.sample(*t).dot(*k).abs() - 1.0).abs() < 1e-13);
        }
        for &t in &times[1..4] {
            let h = 1e-7;
            let (wl, wr) = (s.angular_rate(t - h), s.angular_rate(t + h));
            assert!(wl.max_abs_diff(wr) < 1e-5, "rate jump at {t}");
            let (al, ar) = (s.angular_acceleration(t - h), s.angular_acceleration(t + h));
            assert!(
                al.max_abs_diff(ar) < 1e-4,
                "acceleration jump at {t}: {al:?} {ar:?}"
            );
        }
    }
}
