//! Keyframe tracks: values at key times, sampled with step, linear or cubic interpolation,
//! and clamp, loop or ping-pong wrapping outside the key range.

use super::quaternion::{slerp, unflip, SquadSpline};
use super::{check_times, locate};
use crate::{Error, Quat, Real, Result, Vec3};

/// How a track fills the time between keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    /// Hold the value of the previous key (glTF STEP).
    Step,
    /// Straight line for positions and scales; slerp for rotations (glTF LINEAR).
    Linear,
    /// Cubic Hermite for positions and scales (Catmull–Rom tangents in time unless given);
    /// squad for rotations.
    Cubic,
}

/// What a track does outside `[first key time, last key time]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wrap {
    /// Hold the end values.
    Clamp,
    /// Repeat from the start (Unity's `Mathf.Repeat`).
    Loop,
    /// Run forward, then backward (Unity's `Mathf.PingPong`).
    PingPong,
}

/// Maps `t` into `[t0, t1]` by the wrap mode (`Mathf.Repeat` / `Mathf.PingPong` on `t − t0`).
pub fn wrap_time<T: Real>(t: T, t0: T, t1: T, wrap: Wrap) -> T {
    let len = t1 - t0;
    let rel = t - t0;
    let repeat = |x: T, l: T| {
        let r = x - (x / l).floor() * l;
        r.max(T::zero()).min(l)
    };
    match wrap {
        Wrap::Clamp => t.max(t0).min(t1),
        Wrap::Loop => t0 + repeat(rel, len),
        Wrap::PingPong => t0 + (len - (repeat(rel, len * T::lit(2.0)) - len).abs()),
    }
}

/// A track of 3-vectors (positions or scales).
#[derive(Clone, Debug)]
pub struct Vec3Track<T> {
    times: Vec<T>,
    values: Vec<Vec3<T>>,
    /// Per key (in-tangent, out-tangent) in value units per time unit.
    tangents: Vec<(Vec3<T>, Vec3<T>)>,
    interp: Interpolation,
    wrap: Wrap,
}

impl<T: Real> Vec3Track<T> {
    /// A track through `values` at `times`. For `Cubic`, `tangents` gives per-key
    /// (in, out) derivatives (value per time unit, glTF CUBICSPLINE's meaning); `None`
    /// uses Catmull–Rom tangents in time, `(v_{k+1} − v_{k−1}) / (t_{k+1} − t_{k−1})`
    /// (one-sided at the ends).
    pub fn new(
        times: &[T],
        values: &[Vec3<T>],
        interp: Interpolation,
        wrap: Wrap,
        tangents: Option<&[(Vec3<T>, Vec3<T>)]>,
    ) -> Result<Self> {
        check_times(times, 1, "times")?;
        if values.len() != times.len() {
            return Err(Error::Invalid {
                arg: "values",
                detail: format!("{} values for {} times", values.len(), times.len()),
            });
        }
        if values.iter().any(|v| !v.is_finite()) {
            return Err(Error::NonFinite { arg: "values" });
        }
        let n = times.len();
        let tangents = match tangents {
            Some(t) if t.len() != n => {
                return Err(Error::Invalid {
                    arg: "tangents",
                    detail: format!("{} tangent pairs for {n} keys", t.len()),
                })
            }
            Some(t) => t.to_vec(),
            None if n == 1 => vec![(Vec3::zero(), Vec3::zero())],
            None => (0..n)
                .map(|k| {
                    let (a, b) = (k.saturating_sub(1), (k + 1).min(n - 1));
                    let m = (values[b] - values[a]) / (times[b] - times[a]);
                    (m, m)
                })
                .collect(),
        };
        Ok(Self {
            times: times.to_vec(),
            values: values.to_vec(),
            tangents,
            interp,
            wrap,
        })
    }

    /// Per key (in, out) tangents, value units per time unit (the Catmull–Rom ones when
    /// none were given).
    #[must_use]
    pub fn tangents(&self) -> &[(Vec3<T>, Vec3<T>)] {
        &self.tangents
    }

    /// The value at time `t`.
    pub fn sample(&self, t: T) -> Vec3<T> {
        let n = self.times.len();
        if n == 1 {
            return self.values[0];
        }
        let t = wrap_time(t, self.times[0], self.times[n - 1], self.wrap);
        if t >= self.times[n - 1] {
            return self.values[n - 1];
        }
        let (i, u) = locate(&self.times, t);
        let u = u.max(T::zero()).min(T::one());
        let (a, b) = (self.values[i], self.values[i + 1]);
        match self.interp {
            Interpolation::Step => a,
            Interpolation::Linear => a.lerp(b, u),
            Interpolation::Cubic => {
                let dt = self.times[i + 1] - self.times[i];
                let (u2, u3) = (u * u, u * u * u);
                let (two, three) = (T::lit(2.0), T::lit(3.0));
                a * (two * u3 - three * u2 + T::one())
                    + self.tangents[i].1 * ((u3 - two * u2 + u) * dt)
                    + b * (three * u2 - two * u3)
                    + self.tangents[i + 1].0 * ((u3 - u2) * dt)
            }
        }
    }
}

/// A track of rotations.
#[derive(Clone, Debug)]
pub struct QuatTrack<T> {
    times: Vec<T>,
    values: Vec<Quat<T>>,
    squad: Option<SquadSpline<T>>,
    /// glTF CUBICSPLINE: per key (in, out) tangents of the quaternion components.
    hermite: Option<Vec<(Quat<T>, Quat<T>)>>,
    interp: Interpolation,
    wrap: Wrap,
}

impl<T: Real> QuatTrack<T> {
    /// A track through the rotations `values` (normalised and unflipped) at `times`.
    pub fn new(times: &[T], values: &[Quat<T>], interp: Interpolation, wrap: Wrap) -> Result<Self> {
        let mut q = super::unit_keys(times, values, 1, "values")?;
        unflip(&mut q);
        let squad = if interp == Interpolation::Cubic && q.len() >= 2 {
            Some(SquadSpline::new(times, &q)?)
        } else {
            None
        };
        Ok(Self {
            times: times.to_vec(),
            values: q,
            squad,
            hermite: None,
            interp,
            wrap,
        })
    }

    /// glTF 2.0 CUBICSPLINE rotation: a cubic Hermite spline of the four quaternion
    /// components with per-key (in, out) tangents (component units per time unit), the
    /// result normalised (glTF 2.0 specification, Appendix C "Spline Interpolation", and
    /// §3.11 "Animations": "the resulting value must be normalized"). The keys are used as
    /// given (not unflipped: the tangents belong to their signs).
    ///
    /// # Examples
    /// ```
    /// use armillary_core::interp::track::{QuatTrack, Wrap};
    /// use armillary_core::Quat;
    /// let z = (Quat::new(0.0, 0.0, 0.0, 0.0), Quat::new(0.0, 0.0, 0.0, 0.0));
    /// let q1 = Quat::new(0.0, 0.0, 1.0, 0.0_f64);
    /// let tr = QuatTrack::cubic_spline(&[0.0, 1.0], &[Quat::identity(), q1], &[z, z], Wrap::Clamp).unwrap();
    /// let h = tr.sample(0.5); // (0,0,.5,.5) normalised
    /// assert!((h.z - 0.5_f64.sqrt()).abs() < 1e-15);
    /// ```
    pub fn cubic_spline(
        times: &[T],
        values: &[Quat<T>],
        tangents: &[(Quat<T>, Quat<T>)],
        wrap: Wrap,
    ) -> Result<Self> {
        check_times(times, 1, "times")?;
        if values.len() != times.len() || tangents.len() != times.len() {
            return Err(Error::Invalid {
                arg: "values",
                detail: format!(
                    "{} rotations and {} tangent pairs for {} times",
                    values.len(),
                    tangents.len(),
                    times.len()
                ),
            });
        }
        if values.iter().any(|q| !q.is_finite()) {
            return Err(Error::NonFinite { arg: "values" });
        }
        if tangents
            .iter()
            .any(|(a, b)| !a.is_finite() || !b.is_finite())
        {
            return Err(Error::NonFinite { arg: "tangents" });
        }
        if values.iter().any(|q| q.norm_squared() == T::zero()) {
            return Err(Error::ZeroLength { arg: "values" });
        }
        Ok(Self {
            times: times.to_vec(),
            values: values.to_vec(),
            squad: None,
            hermite: Some(tangents.to_vec()),
            interp: Interpolation::Cubic,
            wrap,
        })
    }

    /// The rotation at time `t`.
    pub fn sample(&self, t: T) -> Quat<T> {
        let n = self.times.len();
        if n == 1 {
            return self.values[0];
        }
        let t = wrap_time(t, self.times[0], self.times[n - 1], self.wrap);
        if let Some(s) = &self.squad {
            return s.sample(t);
        }
        if t >= self.times[n - 1] {
            return self.values[n - 1]
                .try_normalize()
                .unwrap_or(self.values[n - 1]);
        }
        let (i, u) = locate(&self.times, t);
        let u = u.max(T::zero()).min(T::one());
        if let Some(tan) = &self.hermite {
            let dt = self.times[i + 1] - self.times[i];
            let (u2, u3) = (u * u, u * u * u);
            let (two, three) = (T::lit(2.0), T::lit(3.0));
            let (h00, h10) = (two * u3 - three * u2 + T::one(), (u3 - two * u2 + u) * dt);
            let (h01, h11) = (three * u2 - two * u3, (u3 - u2) * dt);
            let (a, b, m0, m1) = (
                self.values[i].to_array(),
                self.values[i + 1].to_array(),
                tan[i].1.to_array(),
                tan[i + 1].0.to_array(),
            );
            let c: [T; 4] =
                core::array::from_fn(|k| a[k] * h00 + m0[k] * h10 + b[k] * h01 + m1[k] * h11);
            let q = Quat::from_array(c);
            // A spline through the origin of R⁴ has no direction there: keep the previous key.
            return q.try_normalize().unwrap_or(self.values[i]);
        }
        match self.interp {
            Interpolation::Step => self.values[i],
            _ => slerp(self.values[i], self.values[i + 1], u, true),
        }
    }

    /// [`QuatTrack::sample`] at every time of `ts`, into `out` (rows of 4), the same bits.
    /// Linear and squad tracks gather the keys of a chunk of times first and interpolate the
    /// chunk with a vectorised batch kernel; step and Hermite tracks sample one by one.
    ///
    /// # Examples
    /// ```
    /// use armillary_core::interp::track::{Interpolation, QuatTrack, Wrap};
    /// use armillary_core::Quat;
    /// let keys = [Quat::identity(), Quat::new(0.0, 0.0, 1.0, 1.0_f64), Quat::new(0.0, 1.0, 0.0, 0.0)];
    /// let tr = QuatTrack::new(&[0.0, 1.0, 2.0], &keys, Interpolation::Linear, Wrap::Loop).unwrap();
    /// let ts = [-0.5, 0.25, 1.0, 1.5, 2.0, 7.25];
    /// let mut out = [0.0; 24];
    /// tr.sample_many(&ts, &mut out).unwrap();
    /// for (k, t) in ts.iter().enumerate() {
    ///     assert_eq!(&out[4 * k..4 * k + 4], &tr.sample(*t).to_array());
    /// }
    /// ```
    pub fn sample_many(&self, ts: &[T], out: &mut [T]) -> crate::batch::BatchResult {
        let n = self.times.len();
        let one_by_one = n == 1 || self.hermite.is_some() || self.interp == Interpolation::Step;
        if one_by_one && self.squad.is_none() {
            return crate::batch::for_each_row::<T, 4, _>(out, |k| {
                Ok(self.sample(ts[k]).to_array())
            });
        }
        let (t0, t1) = (self.times[0], self.times[n - 1]);
        super::sample_chunked(ts, out, |ts, out| {
            let tw: Vec<T> = ts
                .iter()
                .map(|&t| wrap_time(t, t0, t1, self.wrap))
                .collect();
            if let Some(s) = &self.squad {
                return s.sample_many(&tw, out);
            }
            let m = ts.len();
            let mut g = vec![T::zero(); 9 * m];
            let (p, g) = g.split_at_mut(4 * m);
            let (q, u) = g.split_at_mut(4 * m);
            for (k, &t) in tw.iter().enumerate() {
                let (i, uk) = if t >= t1 {
                    (0, T::zero())
                } else {
                    locate(&self.times, t)
                };
                p[4 * k..4 * k + 4].copy_from_slice(&self.values[i].to_array());
                q[4 * k..4 * k + 4].copy_from_slice(&self.values[i + 1].to_array());
                u[k] = uk.max(T::zero()).min(T::one());
            }
            crate::batch::interp::quat_slerp(p, q, u, out)?;
            for (k, &t) in ts.iter().enumerate() {
                if tw[k] >= t1 {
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

    #[test]
    fn wrap_modes() {
        assert_eq!(wrap_time(5.0, 1.0, 3.0, Wrap::Clamp), 3.0);
        assert!((wrap_time(3.5_f64, 1.0, 3.0, Wrap::Loop) - 1.5).abs() < 1e-15);
        assert!((wrap_time(3.5_f64, 1.0, 3.0, Wrap::PingPong) - 2.5).abs() < 1e-15);
        assert!((wrap_time(0.5_f64, 1.0, 3.0, Wrap::Loop) - 2.5).abs() < 1e-15);
    }

    #[test]
    fn linear_step_cubic_hit_keys() {
        let t = [0.0, 1.0, 3.0];
        let v = [
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 2.0, 3.0),
            Vec3::new(-1.0, 0.0, 5.0),
        ];
        for interp in [
            Interpolation::Step,
            Interpolation::Linear,
            Interpolation::Cubic,
        ] {
            let tr = Vec3Track::new(&t, &v, interp, Wrap::Clamp, None).unwrap();
            for (ti, vi) in t.iter().zip(v) {
                assert!(tr.sample(*ti).max_abs_diff(vi) < 1e-14, "{interp:?}");
            }
        }
        let lin = Vec3Track::new(&t, &v, Interpolation::Linear, Wrap::Clamp, None).unwrap();
        assert!(lin.sample(2.0).max_abs_diff(Vec3::new(0.0, 1.0, 4.0)) < 1e-15);
        let step = Vec3Track::new(&t, &v, Interpolation::Step, Wrap::Clamp, None).unwrap();
        assert_eq!(step.sample(2.9), v[1]);
    }
}
