//! The mean of a set of rotations: the chordal L2 mean of weighted unit quaternions, and the
//! geodesic (Karcher, Riemannian L2) mean.

use crate::linalg::sym4_max_eigen;
use crate::rotation::axis_angle::{quat_to_rotvec, rotvec_to_quat};
use crate::{Error, Quat, Real, Vec3};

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

/// The geodesic (Karcher) mean of the unit quaternions `q` with non-negative weights `w`
/// (one per row, or one for all): the rotation `m` minimising `Σ wᵢ θ(m, qᵢ)²`, with θ the
/// rotation angle between them. Found by the Riemannian gradient iteration
/// `m ← m exp(Σ wᵢ log(m⁻¹ qᵢ) / Σ wᵢ)` from the chordal mean ([`quat_mean`]), until the
/// step is below 1e-15 rad (f64; 1e-7 in f32) or after 100 steps (Hartley, Trumpf, Dai &
/// Li 2013, "Rotation averaging", Algorithm 1; it converges when the rotations lie within
/// a ball of radius π/2, and there the mean is unique). `q` and `−q` contribute alike, and
/// they need not be unit (each is normalised; a zero one is an error). The result has
/// `w ≥ 0`. All-zero weights are an error naming `weights`.
///
/// # Examples
/// ```
/// use armillary_core::rotation::mean::quat_geodesic_mean;
/// use armillary_core::Vec3;
/// use armillary_core::rotation::axis_angle::{rotvec_to_quat, quat_to_rotvec};
/// // 0.2 and 0.6 rad about z, weights 3 and 1: the geodesic mean is 0.3 rad about z
/// let (a, b) = (rotvec_to_quat(Vec3::new(0.0, 0.0, 0.2_f64)).unwrap(), rotvec_to_quat(Vec3::new(0.0, 0.0, 0.6)).unwrap());
/// let q = [a.x, a.y, a.z, a.w, b.x, b.y, b.z, b.w];
/// let m = quat_geodesic_mean(&q, &[3.0, 1.0]).unwrap();
/// assert!((quat_to_rotvec(m).unwrap().z - 0.3).abs() < 1e-15);
/// ```
pub fn quat_geodesic_mean<T: Real>(q: &[T], w: &[T]) -> crate::Result<Quat<T>> {
    let mut m = quat_mean(q, w)?;
    let n = q.len() / 4;
    let weight = |i: usize| if w.len() == 1 { w[0] } else { w[i] };
    let mut wsum = T::zero();
    for i in 0..n {
        if weight(i) < T::zero() {
            return Err(Error::Invalid {
                arg: "weights",
                detail: "must be non-negative".into(),
            });
        }
        wsum += weight(i);
    }
    if wsum <= T::zero() {
        return Err(Error::Invalid {
            arg: "weights",
            detail: "must not all be zero".into(),
        });
    }
    let norm = m.norm();
    m = m * (T::one() / norm);
    let tol = if T::EPS > T::lit(1e-10) {
        T::lit(1e-7)
    } else {
        T::lit(1e-15)
    };
    for _ in 0..100 {
        let inv = m.conjugate();
        let mut step = Vec3::zero();
        for (i, qi) in q.chunks_exact(4).enumerate() {
            let wi = weight(i);
            if wi == T::zero() {
                continue;
            }
            let d = inv * Quat::from_array([qi[0], qi[1], qi[2], qi[3]]);
            let dn = d.norm();
            if dn == T::zero() || dn.is_nan() {
                return Err(Error::ZeroLength { arg: "q" });
            }
            step += quat_to_rotvec(d * (T::one() / dn))? * (wi / wsum);
        }
        m = m * rotvec_to_quat(step)?;
        m = m * (T::one() / m.norm());
        if step.length() <= tol {
            break;
        }
    }
    Ok(if m.w < T::zero() { -m } else { m })
}
