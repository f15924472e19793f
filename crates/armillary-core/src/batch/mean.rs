//! The quaternion mean over groups of rows ([`crate::rotation::mean::quat_mean`] per group).
//!
//! Quaternions are rows of 4 `(x, y, z, w)`. See [`crate::batch`] for the broadcasting and
//! error rules.

use super::{check_rows, for_each_row, BatchError, BatchResult};
use crate::{Error, Real};

/// Chordal L2 means of groups of unit quaternions ([`crate::rotation::mean::quat_mean`]).
/// `q` holds `m · k` rows, `w` as many weights (or one), `out` `m` rows: output row `j`
/// averages input rows `j k .. (j + 1) k`. A group with a non-finite weight or quaternion
/// gives the NaN row.
///
/// # Examples
/// ```
/// use armillary_core::batch::mean::quat_mean;
/// let h = 0.5_f64.sqrt();
/// // ±90° about z average to the identity
/// let q = [0.0, 0.0, h, h, 0.0, 0.0, -h, h];
/// let mut m = [0.0; 4];
/// quat_mean(&q, &[1.0], &mut m).unwrap();
/// assert!((m[3].abs() - 1.0).abs() < 1e-15);
/// ```
pub fn quat_mean<T: Real>(q: &[T], w: &[T], out: &mut [T]) -> BatchResult {
    for_each_group(q, w, out, crate::rotation::mean::quat_mean)
}

/// Geodesic (Karcher) means over `m = out.len() / 4` equal groups of rows of `q`, as
/// [`quat_mean`]'s groups, by [`crate::rotation::mean::quat_geodesic_mean`].
pub fn quat_geodesic_mean<T: Real>(q: &[T], w: &[T], out: &mut [T]) -> BatchResult {
    for_each_group(q, w, out, crate::rotation::mean::quat_geodesic_mean)
}

/// Runs `mean` on each of the `m = out.len() / 4` equal groups of rows of `q` (with their
/// weights: one per row, or one for all), writing one row of `out` per group.
fn for_each_group<T, F>(q: &[T], w: &[T], out: &mut [T], mean: F) -> BatchResult
where
    T: Real,
    F: Fn(&[T], &[T]) -> crate::Result<crate::Quat<T>> + Sync,
{
    let m = out.len() / 4;
    let n = q.len() / 4;
    if m == 0
        || !out.len().is_multiple_of(4)
        || !q.len().is_multiple_of(4)
        || !n.is_multiple_of(m)
        || n == 0
    {
        return Err(BatchError {
            index: None,
            error: Error::Invalid {
                arg: "q",
                detail: format!("{n} rows cannot be split into {m} equal groups"),
            },
        });
    }
    check_rows(w, 1, n, "weights")?;
    let k = n / m;
    for_each_row::<T, 4, _>(out, |j| {
        let group = &q[4 * j * k..4 * (j + 1) * k];
        let weights = if w.len() == 1 {
            w
        } else {
            &w[j * k..(j + 1) * k]
        };
        Ok(mean(group, weights)?.to_array())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Quat;

    /// The mean does not depend on the weights' scale: weights of 1e±200 (f32: 1e±30)
    /// give the bits of weights in [1, 2) (the scale is divided out exactly), and a lone
    /// non-zero weight of 1e-300 picks its rotation. NaN or ±∞ weights give the NaN row.
    #[test]
    fn mean_is_independent_of_the_weights_scale() {
        let q = [
            0.1,
            -0.2,
            0.3,
            0.927_361_849_549_570_3, //
            0.5,
            0.5,
            0.5,
            0.5, //
            0.0,
            0.6,
            0.0,
            0.8, //
        ];
        let w = [1.0, 1.5, 1.25];
        let mut want = [0.0; 4];
        quat_mean(&q, &w, &mut want).unwrap();
        for k in [-664, 664] {
            let s = 2f64.powi(k);
            let mut got = [0.0; 4];
            quat_mean(&q, &w.map(|x| x * s), &mut got).unwrap();
            assert_eq!(got, want);
        }
        let mut one = [0.0; 4];
        quat_mean(&q, &[0.0, 0.0, 1e-300], &mut one).unwrap();
        let d = Quat::from_array(one).dot(Quat::new(0.0, 0.6, 0.0, 0.8));
        assert!((d.abs() - 1.0).abs() < 1e-15, "{one:?}");
        let q32 = q.map(|x| x as f32);
        let (mut a, mut b) = ([0.0_f32; 4], [0.0_f32; 4]);
        quat_mean(&q32, &[1.0, 1.5, 1.25], &mut a).unwrap();
        quat_mean(&q32, &[1e30, 1.5e30, 1.25e30], &mut b).unwrap();
        assert!(Quat::from_array(a).dot(Quat::from_array(b)).abs() > 1.0 - 1e-6);
        // NaN or ±∞ weights: the NaN row (the batch rule for non-finite input)
        for bad in [f64::NAN, f64::INFINITY] {
            let mut out = [0.0; 4];
            quat_mean(&q, &[1.0, bad, 1.0], &mut out).unwrap();
            assert!(out.iter().all(|x| x.is_nan()), "{out:?}");
        }
    }

    #[test]
    fn mean_groups_and_errors() {
        let h = 0.5_f64.sqrt();
        let q = [
            0.0, 0.0, h, h, 0.0, 0.0, h, h, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
        ];
        let mut m = [0.0; 8];
        quat_mean(&q, &[1.0], &mut m).unwrap();
        assert!((m[2].abs() - h).abs() < 1e-15 && (m[4].abs() - 1.0).abs() < 1e-15);
        let mut bad = [0.0; 12];
        assert!(quat_mean(&q, &[1.0], &mut bad).is_err());
    }
}
