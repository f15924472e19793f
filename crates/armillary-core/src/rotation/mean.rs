//! The mean of a set of rotations: the chordal L2 mean of weighted unit quaternions.

use crate::linalg::sym4_max_eigen;
use crate::{Error, Quat, Real};

/// The chordal L2 mean of the unit quaternions `q` (rows of 4 `(x, y, z, w)`) with weights
/// `w` (one per row, or one for all): the eigenvector of the largest eigenvalue of
/// `Σ wᵢ qᵢ qᵢᵀ` (Markley, Cheng, Crassidis & Oshman 2007, "Averaging quaternions"; scipy's
/// `Rotation.mean`). The sign of the result is the eigen solver's (either sign is the same
/// rotation); `q` and `−q` contribute alike.
///
/// The weights' scale is divided out exactly (a power of two): the mean does not depend on
/// it, and a sum of 1e200-weighted outer products would overflow (of 1e-200-weighted ones,
/// underflow), and the eigen solver's absolute thresholds would then answer for another
/// matrix. A non-finite weight or quaternion is a `NonFinite` error.
///
/// # Examples
/// ```
/// use armillary_core::rotation::mean::quat_mean;
/// let h = 0.5_f64.sqrt();
/// // ±90° about z average to the identity
/// let m = quat_mean(&[0.0, 0.0, h, h, 0.0, 0.0, -h, h], &[1.0]).unwrap();
/// assert!((m.w.abs() - 1.0).abs() < 1e-15);
/// ```
pub fn quat_mean<T: Real>(q: &[T], w: &[T]) -> crate::Result<Quat<T>> {
    let n = q.len() / 4;
    if n == 0 || !q.len().is_multiple_of(4) {
        return Err(Error::Invalid {
            arg: "q",
            detail: format!(
                "must hold rows of 4, at least one (got {} numbers)",
                q.len()
            ),
        });
    }
    if w.len() != 1 && w.len() != n {
        return Err(Error::Invalid {
            arg: "weights",
            detail: format!("must hold 1 or {n} weights, got {}", w.len()),
        });
    }
    let weight = |i: usize| if w.len() == 1 { w[0] } else { w[i] };
    let mut w_max = T::zero();
    for i in 0..n {
        let wi = weight(i);
        if !wi.is_finite() {
            return Err(Error::NonFinite { arg: "weights" });
        }
        w_max = w_max.max(wi.abs());
    }
    let scale = if w_max > T::zero() {
        crate::linalg::pow2_scale(w_max)
    } else {
        T::one()
    };
    let mut acc = [[T::zero(); 4]; 4];
    for (i, qi) in q.chunks_exact(4).enumerate() {
        let wi = weight(i) / scale;
        for r in 0..4 {
            let wr = wi * qi[r];
            for c in r..4 {
                acc[r][c] += wr * qi[c];
            }
        }
    }
    let mut sym = acc;
    for r in 0..4 {
        for c in 0..r {
            sym[r][c] = acc[c][r];
        }
    }
    if sym.iter().flatten().any(|x| !x.is_finite()) {
        return Err(Error::NonFinite { arg: "q" });
    }
    Ok(Quat::from_array(sym4_max_eigen(sym).0))
}
