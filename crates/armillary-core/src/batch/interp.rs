//! Batch quaternion interpolation: slerp, nlerp and squad (rows of 4; `t` rows of 1).
//!
//! Each row is computed by the core function of [`crate::interp::quaternion`], on the short
//! way (`shortest = true`) for slerp and nlerp and along the arcs as given for squad, as the
//! scalar API does. See [`crate::batch`] for the broadcasting and error rules.

use super::{map3, map_rows, Arg, BatchResult, RowKernel};
use crate::interp::quaternion as iq;
use crate::{Error, Quat, Real};

#[inline(always)]
fn q4<T: Real>(a: [T; 4]) -> Quat<T> {
    Quat::from_array(a)
}

/// Spherical linear interpolation from `p` to `q` at `t` (unclamped), the short way, by
/// [`iq::slerp`].
///
/// # Examples
/// ```
/// use armillary_core::batch::interp::quat_slerp;
/// let h = 0.5_f64.sqrt();
/// let (p, q) = ([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 0.0]); // 0° and 180° about z
/// let mut out = [0.0; 8];
/// quat_slerp(&p, &q, &[0.5, 1.0], &mut out).unwrap();
/// assert!((out[2] - h).abs() < 1e-15 && (out[3] - h).abs() < 1e-15 && out[6] == 1.0);
/// ```
pub fn quat_slerp<T: Real>(p: &[T], q: &[T], t: &[T], out: &mut [T]) -> BatchResult {
    let args = (
        Arg::<T, 4>(p, "p"),
        Arg::<T, 4>(q, "q"),
        Arg::<T, 1>(t, "t"),
    );
    map_rows(args, out, Slerp)
}

/// The row function of [`quat_slerp`].
struct Slerp;

impl<T: Real> RowKernel<([T; 4], [T; 4], [T; 1]), T, 4> for Slerp {
    #[inline(always)]
    fn fast(&self, (p, q, [t]): ([T; 4], [T; 4], [T; 1])) -> ([T; 4], bool) {
        let (r, valid) = iq::slerp_reduced(q4(p), q4(q), t, true);
        (r.to_array(), valid)
    }
    #[inline(always)]
    fn slow(&self, (p, q, [t]): ([T; 4], [T; 4], [T; 1])) -> crate::Result<[T; 4]> {
        Ok(iq::slerp(q4(p), q4(q), t, true).to_array())
    }
}

/// Normalised linear interpolation from `p` to `q` at `t` (unclamped), the short way, by
/// [`iq::nlerp`]; a zero blend (zero inputs) is an error.
pub fn quat_nlerp<T: Real>(p: &[T], q: &[T], t: &[T], out: &mut [T]) -> BatchResult {
    map3((p, "p"), (q, "q"), (t, "t"), out, |p, q, [tt]| {
        let (a, b) = (q4(p), q4(q));
        match iq::nlerp(a, b, tt, true) {
            Some(r) => Ok(r.to_array()),
            None if !(a.is_finite() && b.is_finite() && tt.is_finite()) => {
                Err(Error::NonFinite { arg: "p" })
            }
            None => Err(Error::ZeroLength { arg: "p" }),
        }
    })
}

/// `Squad(q0, q1, a0, b0, t)` (lecture), by [`iq::squad`].
pub fn quat_squad<T: Real>(
    q0: &[T],
    q1: &[T],
    a0: &[T],
    b0: &[T],
    t: &[T],
    out: &mut [T],
) -> BatchResult {
    let args = (
        Arg::<T, 4>(q0, "q0"),
        Arg::<T, 4>(q1, "q1"),
        Arg::<T, 4>(a0, "a0"),
        Arg::<T, 4>(b0, "b0"),
        Arg::<T, 1>(t, "t"),
    );
    map_rows(args, out, Squad)
}

/// The row function of [`quat_squad`].
struct Squad;

type SquadRow<T> = ([T; 4], [T; 4], [T; 4], [T; 4], [T; 1]);

impl<T: Real> RowKernel<SquadRow<T>, T, 4> for Squad {
    #[inline(always)]
    fn fast(&self, (q0, q1, a0, b0, [t]): SquadRow<T>) -> ([T; 4], bool) {
        let (r, valid) = iq::squad_reduced(q4(q0), q4(q1), q4(a0), q4(b0), t);
        (r.to_array(), valid)
    }
    #[inline(always)]
    fn slow(&self, (q0, q1, a0, b0, [t]): SquadRow<T>) -> crate::Result<[T; 4]> {
        Ok(iq::squad(q4(q0), q4(q1), q4(a0), q4(b0), t).to_array())
    }
}

#[cfg(test)]
mod tests {
    use super::super::row;
    use super::*;

    #[test]
    fn squad_endpoints_and_slerp_broadcast() {
        let a = Quat::new(0.1, 0.2, 0.3, 0.9_f64)
            .try_normalize()
            .unwrap()
            .to_array();
        let b = Quat::new(-0.3, 0.1, 0.4, 0.8_f64)
            .try_normalize()
            .unwrap()
            .to_array();
        let mut out = [0.0; 8];
        quat_squad(&a, &b, &a, &b, &[0.0, 1.0], &mut out).unwrap();
        assert!((q4(row(&out, 0)) - q4(a)).norm() < 1e-15);
        assert!((q4(row(&out, 1)) - q4(b)).norm() < 1e-15);
        quat_slerp(&a, &b, &[0.0, 1.0], &mut out).unwrap();
        assert!((q4(row(&out, 1)) - q4(b)).norm() < 1e-15);
        let mut bad = [0.0; 4];
        assert!(quat_nlerp(&[0.0; 4], &[0.0; 4], &[0.5], &mut bad).is_err());
    }
}
