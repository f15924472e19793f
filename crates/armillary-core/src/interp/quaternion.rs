//! Quaternion interpolation: nlerp, slerp, squad (lecture, "Quaternion Interpolation").

use super::locate;
use crate::{trig, Quat, Real, Result};

/// Normalised linear interpolation `normalize((1 − t) p + t q')`, with `q' = ±q` on the short
/// way (`p·q ≥ 0`) unless `shortest` is false. Unclamped `t`. `None` if the blend is zero
/// (only possible on the long way at opposite quaternions).
pub fn nlerp<T: Real>(p: Quat<T>, q: Quat<T>, t: T, shortest: bool) -> Option<Quat<T>> {
    let q = if shortest && p.dot(q) < T::zero() {
        -q
    } else {
        q
    };
    (p * (T::one() - t) + q * t).try_normalize()
}

/// Spherical linear interpolation along the great arc from `p` to `q` (unit quaternions):
/// `sin((1−t)θ)/sin θ · p + sin(tθ)/sin θ · q` (lecture, "Spherical Linear Interpolation").
/// With `shortest` (the default everywhere in armillary) `q` is negated when `p·q < 0`, so
/// the rotation takes the short way (≤ 180°); without it the arc from `p` to `q` as given is
/// followed (the long way when `p·q < 0`). Unclamped `t` extrapolates along the arc.
///
/// `θ = 2 atan2(|p − q|, |p + q|)` is accurate at every angle. Near-parallel fallback: below
/// `θ = 1e-6` rad the normalised lerp is used (error < 1e-18). Antipodal input on the long
/// way (`q = −p`, a full 360° turn) has no unique great circle; the one through the
/// quaternion `(−w, z, −y, x)` ⟂ `p` is used (documented choice).
pub fn slerp<T: Real>(p: Quat<T>, q: Quat<T>, t: T, shortest: bool) -> Quat<T> {
    if let (r, true) = slerp_reduced(p, q, t, shortest) {
        return r;
    }
    let q = if shortest && p.dot(q) < T::zero() {
        -q
    } else {
        q
    };
    let sum = (p + q).norm_plain(); // unit p, q: |p ± q| ≤ 2
    let diff = (p - q).norm_plain();
    let theta = T::lit(2.0) * trig::atan2_pos_coarse(diff, sum);
    if theta < T::lit(1e-6) {
        return (p * (T::one() - t) + q * t).try_normalize().unwrap_or(p);
    }
    if sum == T::zero() {
        // q = −p on the long way: the great circle through p and an orthogonal quaternion.
        let r = Quat::new(-p.w, p.z, -p.y, p.x); // p·r = 0
        let (s, c) = trig::sin_cos(t * T::PI());
        return p * c + r * s;
    }
    // |tθ| beyond the reduced range of the sine (|t| > 3·10⁵), or non-finite input.
    let s = trig::sin(theta);
    p * (trig::sin((T::one() - t) * theta) / s) + q * (trig::sin(t * theta) / s)
}

/// [`slerp`] without branches, for the batch kernels: the main formula with
/// [`trig::atan2_pos_coarse`] and [`trig::sin_cos_reduced`], and whether it is [`slerp`]'s answer
/// (θ ≥ 1e-6, not antipodal on the long way, `tθ` and `(1 − t)θ` within
/// [`trig::reduced_limit`], finite input).
///
/// # Examples
/// ```
/// use armillary_core::interp::quaternion::{slerp, slerp_reduced};
/// use armillary_core::Quat;
/// let (p, q) = (Quat::identity(), Quat::new(0.0, 0.0, 1.0, 0.0_f64));
/// assert_eq!(slerp_reduced(p, q, 0.25, true), (slerp(p, q, 0.25, true), true));
/// assert!(!slerp_reduced(p, p, 0.5, true).1); // θ = 0: the near-parallel fallback
/// ```
#[inline(always)]
pub fn slerp_reduced<T: Real>(p: Quat<T>, q: Quat<T>, t: T, shortest: bool) -> (Quat<T>, bool) {
    let q = if shortest && p.dot(q) < T::zero() {
        -q
    } else {
        q
    };
    let sum = (p + q).norm_plain(); // unit p, q: |p ± q| ≤ 2
    let diff = (p - q).norm_plain();
    let theta = T::lit(2.0) * trig::atan2_pos_coarse(diff, sum);
    let (a, b) = ((T::one() - t) * theta, t * theta);
    let limit = trig::reduced_limit::<T>();
    let valid =
        (theta >= T::lit(1e-6)) & (sum > T::zero()) & (a.abs() <= limit) & (b.abs() <= limit);
    let s = trig::sin_cos_reduced(theta).0;
    let r = p * (trig::sin_cos_reduced(a).0 / s) + q * (trig::sin_cos_reduced(b).0 / s);
    (r, valid)
}

/// The lecture's squad control point (with non-uniform key times, the time-scaled form that
/// reduces to the lecture's for equal spacing):
/// `a_i = q_i · exp(−(log(q_i⁻¹ q_{i+1}) + log(q_i⁻¹ q_{i−1}) · (Δt_i / Δt_{i−1})) / 4)`.
/// `dt_prev = t_i − t_{i−1}`, `dt_next = t_{i+1} − t_i`; pass 1, 1 for uniform keys.
/// Keys must be unit and "unflipped" (neighbours with non-negative dot product).
pub fn squad_control_point<T: Real>(
    prev: Quat<T>,
    q: Quat<T>,
    next: Quat<T>,
    dt_prev: T,
    dt_next: T,
) -> Quat<T> {
    let inv = q.conjugate();
    let l_next = (inv * next).log();
    let l_prev = (inv * prev).log();
    let ratio = dt_next / dt_prev;
    // only the vector part: log of a unit quaternion is pure (real part 0 up to rounding)
    let v = (l_next.vector() + l_prev.vector() * ratio) * T::lit(-0.25);
    q * Quat::from_vs(v, T::zero()).exp()
}

/// The end control point of segment i (at key i+1), time-scaled like
/// [`squad_control_point`]: `b_{i} = q_{i+1} · exp(−(log(q_{i+1}⁻¹ q_{i+2}) · (Δt_i/Δt_{i+1}) + log(q_{i+1}⁻¹ q_i)) / 4)`.
/// For uniform keys `b_i = a_{i+1}`.
pub fn squad_end_control_point<T: Real>(
    q: Quat<T>,
    next: Quat<T>,
    next2: Quat<T>,
    dt: T,
    dt_next: T,
) -> Quat<T> {
    let inv = next.conjugate();
    let l_fwd = (inv * next2).log();
    let l_back = (inv * q).log();
    let ratio = dt / dt_next;
    let v = (l_fwd.vector() * ratio + l_back.vector()) * T::lit(-0.25);
    next * Quat::from_vs(v, T::zero()).exp()
}

/// `Squad(q_i, q_{i+1}, a_i, b_i, t) = slerp(slerp(q_i, q_{i+1}, t), slerp(a_i, b_i, t), 2t(1 − t))`
/// (lecture, "Why SQUAD?"). The inner slerps follow the arcs as given (no sign flip), which
/// keeps the curve continuous; unflip the keys first.
pub fn squad<T: Real>(q0: Quat<T>, q1: Quat<T>, a0: Quat<T>, b0: Quat<T>, t: T) -> Quat<T> {
    let outer = slerp(q0, q1, t, false);
    let inner = slerp(a0, b0, t, false);
    slerp(outer, inner, T::lit(2.0) * t * (T::one() - t), false)
}

/// [`squad`] without branches, for the batch kernel: three [`slerp_reduced`], valid when all
/// three are (then equal to [`squad`]).
///
/// # Examples
/// ```
/// use armillary_core::interp::quaternion::{squad, squad_reduced};
/// use armillary_core::Quat;
/// let h = 0.5_f64.sqrt();
/// let (q0, q1) = (Quat::identity(), Quat::new(0.0, 0.0, h, h));
/// let a = Quat::new(0.0, 0.1, 0.0, 1.0).try_normalize().unwrap();
/// let b = Quat::new(0.1, 0.0, h, h).try_normalize().unwrap();
/// assert_eq!(squad_reduced(q0, q1, a, b, 0.4), (squad(q0, q1, a, b, 0.4), true));
/// ```
#[inline(always)]
pub fn squad_reduced<T: Real>(
    q0: Quat<T>,
    q1: Quat<T>,
    a0: Quat<T>,
    b0: Quat<T>,
    t: T,
) -> (Quat<T>, bool) {
    let (outer, v1) = slerp_reduced(q0, q1, t, false);
    let (inner, v2) = slerp_reduced(a0, b0, t, false);
    let (r, v3) = slerp_reduced(outer, inner, T::lit(2.0) * t * (T::one() - t), false);
    (r, v1 & v2 & v3)
}

/// Flips signs along a sequence so that each quaternion has a non-negative dot product with
/// its predecessor (the same rotations; neighbours now interpolate the short way).
pub fn unflip<T: Real>(qs: &mut [Quat<T>]) {
    for i in 1..qs.len() {
        if qs[i].dot(qs[i - 1]) < T::zero() {
            qs[i] = -qs[i];
        }
    }
}

/// A C¹ squad spline through timed key orientations (as numpy-quaternion's `squad`):
/// segment i between keys i and i+1 is `squad(q_i, q_{i+1}, a_i, b_i, u)` with
/// `u = (t − t_i)/(t_{i+1} − t_i)`; the end control points are the end keys themselves.
/// Outside the key times the end keys are held (clamped).
#[derive(Clone, Debug)]
pub struct SquadSpline<T> {
    times: Vec<T>,
    keys: Vec<Quat<T>>,
    a: Vec<Quat<T>>,
    b: Vec<Quat<T>>,
}

impl<T: Real> SquadSpline<T> {
    /// Builds the spline. Keys are normalised and unflipped; errors for fewer than 2 keys,
    /// unsorted or repeated times, a length mismatch, non-finite values or zero quaternions.
    pub fn new(times: &[T], keys: &[Quat<T>]) -> Result<Self> {
        let mut q = super::unit_keys(times, keys, 2, "rotations")?;
        unflip(&mut q);
        let n = q.len();
        let mut a = q.clone();
        let mut b = q[1..].to_vec();
        b.push(q[n - 1]);
        for i in 1..n - 1 {
            a[i] = squad_control_point(
                q[i - 1],
                q[i],
                q[i + 1],
                times[i] - times[i - 1],
                times[i + 1] - times[i],
            );
        }
        for i in 0..n.saturating_sub(2) {
            b[i] = squad_end_control_point(
                q[i],
                q[i + 1],
                q[i + 2],
                times[i + 1] - times[i],
                times[i + 2] - times[i + 1],
            );
        }
        Ok(Self {
            times: times.to_vec(),
            keys: q,
            a,
            b,
        })
    }

    /// The key times.
    #[must_use]
    pub fn times(&self) -> &[T] {
        &self.times
    }

    /// The (normalised, unflipped) keys.
    #[must_use]
    pub fn keys(&self) -> &[Quat<T>] {
        &self.keys
    }

    /// The orientation at time `t` (clamped to the key range).
    pub fn sample(&self, t: T) -> Quat<T> {
        let n = self.times.len();
        if t <= self.times[0] {
            return self.keys[0];
        }
        if t >= self.times[n - 1] {
            return self.keys[n - 1];
        }
        let (i, u) = locate(&self.times, t);
        squad(self.keys[i], self.keys[i + 1], self.a[i], self.b[i], u)
    }

    /// [`SquadSpline::sample`] at every time of `ts`, into `out` (rows of 4), the same bits:
    /// the segments and keys of a chunk of times are gathered first, then the chunk is
    /// interpolated by the vectorised [`crate::batch::interp::quat_squad`].
    ///
    /// # Examples
    /// ```
    /// use armillary_core::{interp::quaternion::SquadSpline, Quat};
    /// let keys = [Quat::identity(), Quat::new(0.0, 0.0, 1.0, 1.0_f64), Quat::new(0.0, 1.0, 0.0, 0.0)];
    /// let s = SquadSpline::new(&[0.0, 1.0, 2.0], &keys).unwrap();
    /// let ts = [-1.0, 0.3, 1.0, 1.7, 5.0];
    /// let mut out = [0.0; 20];
    /// s.sample_many(&ts, &mut out).unwrap();
    /// for (k, t) in ts.iter().enumerate() {
    ///     assert_eq!(&out[4 * k..4 * k + 4], &s.sample(*t).to_array());
    /// }
    /// ```
    pub fn sample_many(&self, ts: &[T], out: &mut [T]) -> crate::batch::BatchResult {
        let n = self.times.len();
        let (t0, t1) = (self.times[0], self.times[n - 1]);
        super::sample_chunked(ts, out, |ts, out| {
            let m = ts.len();
            let mut g = vec![T::zero(); 17 * m];
            let (q0, g) = g.split_at_mut(4 * m);
            let (q1, g) = g.split_at_mut(4 * m);
            let (a0, g) = g.split_at_mut(4 * m);
            let (b0, u) = g.split_at_mut(4 * m);
            for (k, &t) in ts.iter().enumerate() {
                // clamped times are overwritten below; any segment will do for them
                let (i, uk) = if t <= t0 || t >= t1 {
                    (0, T::zero())
                } else {
                    locate(&self.times, t)
                };
                let r = 4 * k..4 * k + 4;
                q0[r.clone()].copy_from_slice(&self.keys[i].to_array());
                q1[r.clone()].copy_from_slice(&self.keys[i + 1].to_array());
                a0[r.clone()].copy_from_slice(&self.a[i].to_array());
                b0[r].copy_from_slice(&self.b[i].to_array());
                u[k] = uk;
            }
            crate::batch::interp::quat_squad(q0, q1, a0, b0, u, out)?;
            for (k, &t) in ts.iter().enumerate() {
                if t <= t0 || t >= t1 {
                    out[4 * k..4 * k + 4].copy_from_slice(&self.sample(t).to_array());
                }
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::unity::quaternion::euler;
    use crate::Vec3;

    fn e(x: f64, y: f64, z: f64) -> Quat<f64> {
        euler(Vec3::new(x, y, z))
    }

    #[test]
    fn slerp_long_way_goes_the_other_side() {
        let p = Quat::identity();
        let q = -e(0.0, 90.0, 0.0); // same rotation, opposite hemisphere
        let short = slerp(p, q, 0.5, true);
        let long = slerp(p, q, 0.5, false);
        // short: 45° about +Y; long: 135° about −Y, i.e. (360 − 90)/2
        assert!((short.dot(e(0.0, 45.0, 0.0)).abs() - 1.0).abs() < 1e-15);
        assert!((long.dot(e(0.0, -135.0, 0.0)).abs() - 1.0).abs() < 1e-15);
        let anti = slerp(p, -p, 0.25, false);
        assert!((anti.norm() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn squad_passes_through_keys() {
        let times = [0.0, 1.0, 2.5, 3.0];
        let keys = [
            e(0.0, 0.0, 0.0),
            e(10.0, 80.0, 5.0),
            e(-40.0, 120.0, 30.0),
            e(5.0, 200.0, 0.0),
        ];
        let s = SquadSpline::new(&times, &keys).unwrap();
        for (t, k) in times.iter().zip(keys) {
            assert!((s.sample(*t).dot(k).abs() - 1.0).abs() < 1e-14);
        }
        assert!(SquadSpline::new(&[0.0, 0.0], &keys[..2]).is_err());
        assert!(SquadSpline::new(&[0.0], &keys[..1]).is_err());
    }
}
