//! Fitting rotations to data: Wahba's problem (the rotation that best aligns two sets of
//! vectors, scipy's `Rotation.align_vectors`, with its sensitivity matrix and its
//! "primary vector" variant) and the nearest rotation to a matrix (the orthogonal
//! Procrustes problem, scipy's `Rotation.from_matrix`).
//!
//! Sets of vectors are slices of rows of 3 (`a[3i..3i+3]` is `aᵢ`); weights are one per row
//! or one for all.

use crate::rotation::axis_angle::rotvec_to_quat;
use crate::{Error, Mat3, Quat, Real, Vec3};

/// The solution of Wahba's problem `min_R Σ wᵢ |aᵢ − R bᵢ|²` by Kabsch's SVD method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wahba<T> {
    /// The optimal rotation, with the sign scipy's `from_matrix` gives it (Shoemake's
    /// pivot component > 0).
    pub quat: [T; 4],
    /// `sqrt(Σ wᵢ |aᵢ − R bᵢ|²)` at the optimum (scipy's `rssd`).
    pub rssd: T,
    /// The signed singular values `s₁ ≥ s₂ ≥ |s₃|` of `B` (`s₃ < 0` when `det B < 0`): the
    /// singular values after the Kabsch sign correction.
    pub singular: [T; 3],
    /// The attitude profile matrix `B = Σ wᵢ aᵢ bᵢᵀ` (`b[i][k]` is row `i`, column `k`).
    pub b: [[T; 3]; 3],
    /// The mean of the weights (NaN for no vectors).
    pub mean_weight: T,
}

impl<T: Real> Wahba<T> {
    /// scipy's test for an optimal rotation that is "not uniquely or poorly defined":
    /// `s₂ + s₃ < 10⁻¹⁶ s₁` (Markley 1988: the solution is unique iff `s₂ + s₃ > 0`).
    pub fn is_poorly_defined(&self) -> bool {
        let [s1, s2, s3] = self.singular;
        s2 + s3 < T::lit(1e-16) * s1
    }

    /// The sensitivity matrix of the estimate (scipy's definition, after Markley 1993,
    /// "Attitude determination using vector observations: a fast optimal matrix
    /// algorithm", eq. for the covariance `P`):
    /// `mean(w) / ζ · (κ I + B Bᵀ)` with `ζ = (s₁+s₂)(s₂+s₃)(s₃+s₁)` and
    /// `κ = s₁s₂ + s₂s₃ + s₃s₁`. Infinite or NaN where `ζ = 0` (the problem is degenerate),
    /// as scipy.
    pub fn sensitivity(&self) -> [[T; 3]; 3] {
        let [s1, s2, s3] = self.singular;
        let zeta = (s1 + s2) * (s2 + s3) * (s3 + s1);
        let kappa = s1 * s2 + s2 * s3 + s3 * s1;
        let f = self.mean_weight / zeta;
        let b = &self.b;
        let mut out = [[T::zero(); 3]; 3];
        for (i, r) in out.iter_mut().enumerate() {
            for (k, x) in r.iter_mut().enumerate() {
                let bbt = b[i][0] * b[k][0] + b[i][1] * b[k][1] + b[i][2] * b[k][2];
                let id = if i == k { kappa } else { T::zero() };
                *x = f * (id + bbt);
            }
        }
        out
    }
}

/// Row `i` of a slice of rows of 3.
fn vec_row<T: Real>(s: &[T], i: usize) -> Vec3<T> {
    Vec3::new(s[3 * i], s[3 * i + 1], s[3 * i + 2])
}

/// Weight `i` of `w` (one per row, or one for all).
fn weight<T: Real>(w: &[T], i: usize) -> T {
    if w.len() == 1 {
        w[0]
    } else {
        w[i]
    }
}

/// Checks `a`, `b` (rows of 3, as many of each) and `w` (one weight or one per row);
/// returns the number of rows.
fn pairs<T>(a: &[T], b: &[T], w: &[T]) -> crate::Result<usize> {
    let invalid = |arg, detail: &str| Error::Invalid {
        arg,
        detail: detail.into(),
    };
    if !a.len().is_multiple_of(3) {
        return Err(invalid("a", "must hold rows of 3"));
    }
    let n = a.len() / 3;
    if b.len() != a.len() {
        return Err(invalid("b", "must hold as many vectors as a"));
    }
    if w.len() != 1 && w.len() != n {
        return Err(invalid(
            "weights",
            "must hold one weight, or one per vector",
        ));
    }
    Ok(n)
}

/// Solves Wahba's problem by Kabsch's method, as scipy: with the singular value decomposition
/// `B = U S Vᵀ` of `B = Σ wᵢ aᵢ bᵢᵀ`, `R = U diag(1, 1, d) Vᵀ`, `d = det(U Vᵀ)` (Kabsch
/// 1976, "A solution for the best rotation to relate two sets of vectors"; Markley 1988,
/// "Attitude determination using vector observations and the singular value
/// decomposition"). The SVD is one-sided Jacobi ([`kabsch`]), which keeps the relative
/// accuracy of columns of very different sizes (one weight far above the others, e.g.
/// scipy's "nearly infinite" weight 1e10 against 1) where an eigen decomposition of the
/// 4x4 matrix of Davenport's q-method loses it to the largest entry (measured: 3e-6 against
/// scipy's SVD, now 1e-15). `rssd` is computed as the residual
/// `sqrt(Σ wᵢ |aᵢ − R bᵢ|²)` itself.
///
/// A non-finite `B` or sum of squares is an error naming the argument that holds a
/// non-finite number (`a` when the numbers overflow).
///
/// # Examples
/// ```
/// use armillary_core::rotation::fit::wahba;
/// // x → y and y → −x: 90° about z, an exact fit
/// let (a, b) = ([0.0, 1.0, 0.0, -1.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0, 1.0, 0.0_f64]);
/// let s = wahba(&a, &b, &[1.0]).unwrap();
/// let h = 0.5_f64.sqrt();
/// assert!((s.quat[2] - h).abs() < 1e-15 && (s.quat[3] - h).abs() < 1e-15);
/// assert!(s.rssd < 1e-15 && !s.is_poorly_defined());
/// assert!((s.sensitivity()[2][2] - 0.5).abs() < 1e-15);
/// ```
pub fn wahba<T: Real>(a: &[T], b: &[T], w: &[T]) -> crate::Result<Wahba<T>> {
    let n = pairs(a, b, w)?;
    let mut bm = [[T::zero(); 3]; 3];
    let mut ssq = T::zero();
    let mut wsum = T::zero();
    for k in 0..n {
        let (ak, bk) = (vec_row(a, k).to_array(), vec_row(b, k).to_array());
        let wk = weight(w, k);
        let mut sq = T::zero();
        for i in 0..3 {
            let wa = wk * ak[i];
            for j in 0..3 {
                bm[i][j] += wa * bk[j];
            }
            sq += bk[i] * bk[i] + ak[i] * ak[i];
        }
        ssq += wk * sq; // only to detect overflow: rssd is the residual, below
        wsum += wk;
    }
    if bm.iter().flatten().any(|x| !x.is_finite()) || !ssq.is_finite() {
        let bad = |s: &[T]| s.iter().any(|x| !x.is_finite());
        let arg = if bad(b) && !bad(a) {
            "b"
        } else if bad(w) && !bad(a) {
            "weights"
        } else {
            "a"
        };
        return Err(Error::NonFinite { arg });
    }
    let (r, singular) = kabsch(&bm);
    // the sign scipy's `from_matrix` picks (Shoemake's pivot > 0), as the SVD method gives
    let quat = Quat::from_mat3(&r).to_array();
    // The residual summed directly: the same number as scipy's `Σ wᵢ(|aᵢ|² + |bᵢ|²) − 2λ₁`
    // but without its cancellation (which leaves about sqrt(ε Σ wᵢ|aᵢ|²) for an exact fit).
    let mut ssd = T::zero();
    for k in 0..n {
        let d = vec_row(a, k) - r.mul_vec(vec_row(b, k));
        ssd += weight(w, k) * d.dot(d);
    }
    let rssd = ssd.sqrt();
    Ok(Wahba {
        quat,
        rssd,
        singular,
        b: bm,
        mean_weight: wsum / T::lit(n as f64),
    })
}

/// The rotation `R = U diag(1, 1, d) Vᵀ` of Kabsch's method and the signed singular
/// values `(s₁, s₂, d·s₃)` of `b` (rows `b[i][k]`), from a one-sided Jacobi SVD (Hestenes
/// 1958; Demmel & Veselić 1992, "Jacobi's method is more accurate than QR", for its
/// accuracy on columns of different scales): plane rotations `V` applied to the columns of
/// `B` until they are orthogonal, `B V = [s₁u₁, s₂u₂, s₃u₃]`, sorted by length; `u₃ = u₁ ×
/// u₂` (so `det U = 1`; `s₃ = w₃·u₃` carries the sign) and `d = det V`. A zero `B` gives the
/// identity and zero singular values; a rank-one `B` any rotation taking `V`'s first column
/// to `u₁` (the fit is not unique there, and the caller warns).
fn kabsch<T: Real>(b: &[[T; 3]; 3]) -> (Mat3<T>, [T; 3]) {
    let mut w = [
        Vec3::new(b[0][0], b[1][0], b[2][0]),
        Vec3::new(b[0][1], b[1][1], b[2][1]),
        Vec3::new(b[0][2], b[1][2], b[2][2]),
    ];
    let mut v = [
        Vec3::new(T::one(), T::zero(), T::zero()),
        Vec3::new(T::zero(), T::one(), T::zero()),
        Vec3::new(T::zero(), T::zero(), T::one()),
    ];
    for _sweep in 0..40 {
        let mut rotated = false;
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            let (alpha, beta, gamma) = (w[p].dot(w[p]), w[q].dot(w[q]), w[p].dot(w[q]));
            if gamma == T::zero() || gamma.abs() <= T::EPS * (alpha.sqrt() * beta.sqrt()) {
                continue;
            }
            rotated = true;
            let zeta = (beta - alpha) / (gamma + gamma);
            let t = if zeta.abs() > T::lit(1e15) {
                T::lit(0.5) / zeta
            } else {
                zeta.signum() / (zeta.abs() + (T::one() + zeta * zeta).sqrt())
            };
            let c = T::one() / (T::one() + t * t).sqrt();
            let sn = c * t;
            let (wp, wq) = (w[p], w[q]);
            w[p] = wp * c - wq * sn;
            w[q] = wp * sn + wq * c;
            let (vp, vq) = (v[p], v[q]);
            v[p] = vp * c - vq * sn;
            v[q] = vp * sn + vq * c;
        }
        if !rotated {
            break;
        }
    }
    let mut order = [0usize, 1, 2];
    let len = |i: usize| w[i].length();
    order.sort_by(|&i, &k| {
        len(k)
            .partial_cmp(&len(i))
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    let (w, v) = (order.map(|i| w[i]), order.map(|i| v[i]));
    let (s1, s2) = (w[0].length(), w[1].length());
    if s1 == T::zero() {
        return (Mat3::identity(), [T::zero(); 3]);
    }
    let u1 = w[0] * (T::one() / s1);
    let u2 = if s2 > T::zero() {
        w[1] * (T::one() / s2)
    } else {
        // any unit vector normal to u₁: the cross product with the axis least along it
        let a = u1.to_array().map(|x| x.abs());
        let e = if a[0] <= a[1] && a[0] <= a[2] {
            Vec3::new(T::one(), T::zero(), T::zero())
        } else if a[1] <= a[2] {
            Vec3::new(T::zero(), T::one(), T::zero())
        } else {
            Vec3::new(T::zero(), T::zero(), T::one())
        };
        let c = u1.cross(e);
        c * (T::one() / c.length())
    };
    let u3 = u1.cross(u2);
    let s3 = w[2].dot(u3);
    let d = Mat3::from_cols(v[0], v[1], v[2]).determinant().signum();
    // R = Σ dᵢ uᵢ vᵢᵀ with d = (1, 1, d)
    let u = [u1, u2, u3 * d];
    let mut rows = [[T::zero(); 3]; 3];
    for (i, row) in rows.iter_mut().enumerate() {
        for (k, x) in row.iter_mut().enumerate() {
            let ui = |j: usize| u[j].to_array()[i];
            let vk = |j: usize| v[j].to_array()[k];
            *x = ui(0) * vk(0) + ui(1) * vk(1) + ui(2) * vk(2);
        }
    }
    (Mat3::from_rows(rows), [s1, s2, s3 * d])
}

/// The shortest-arc rotation taking the unit vector `from` to the unit vector `to`:
/// the rotation vector `θ n̂`, `θ = atan2(|from × to|, from · to)`, `n̂` along `from × to`.
/// Written as scipy evaluates it, for the same rounding (and so the same sign of `w` for
/// half turns, where `w` is ±1e-16): the rotation vector is `(from × to) · θ / sin θ`
/// (`θ / sin θ = 1 + θ²/6 + 7θ⁴/360 + …`, its Taylor series, below 1e-3 rad); within
/// 1e-3 rad of a half turn, where `θ / sin θ` is ill-conditioned, it is a half turn about
/// `n̂` followed by `π − θ` back about `−n̂`. For opposite vectors `n̂` is scipy's choice
/// `eᵢ × to` (normalised), `i` the first index of the smallest `|toᵢ|`.
///
/// # Examples
/// ```
/// use armillary_core::rotation::fit::shortest_arc_as_scipy;
/// use armillary_core::Vec3;
/// let q = shortest_arc_as_scipy(Vec3::new(-1.0, 0.0, 0.0_f64), Vec3::new(1.0, 0.0, 0.0)).unwrap();
/// assert_eq!([q.x, q.y, q.z], [0.0, 0.0, -1.0]); // 180° about e_y × x = −z
/// ```
pub fn shortest_arc_as_scipy<T: Real>(from: Vec3<T>, to: Vec3<T>) -> crate::Result<Quat<T>> {
    let tol = T::lit(1e-3);
    let mut c = from.cross(to);
    let cn = c.length();
    let mut theta = cn.atan2(from.dot(to));
    let mut flip = Quat::identity();
    if T::PI() - theta < tol {
        let axis = if cn > T::zero() {
            c
        } else {
            let t = to.to_array().map(|x| x.abs());
            let i = if t[0] <= t[1] && t[0] <= t[2] {
                0
            } else if t[1] <= t[2] {
                1
            } else {
                2
            };
            let mut e = [T::zero(); 3];
            e[i] = T::one();
            Vec3::from_array(e).cross(to)
        };
        let n = axis.length();
        let unit = Vec3::new(axis.x / n, axis.y / n, axis.z / n);
        flip = rotvec_to_quat(unit * T::PI())?;
        theta = T::PI() - theta;
        c = -c;
    }
    let scale = if theta.abs() < tol {
        let t2 = theta * theta;
        T::one() + t2 / T::lit(6.0) + t2 * t2 * T::lit(7.0 / 360.0)
    } else {
        theta / theta.sin()
    };
    Ok(rotvec_to_quat(c * scale)? * flip)
}

/// A rotation fitted to pairs of vectors with one pair as a constraint
/// ([`align_with_primary`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrimaryAlignment<T> {
    /// The rotation `R`.
    pub quat: Quat<T>,
    /// `sqrt(Σ wᵢ |aᵢ − R bᵢ|²)` with infinite weights counted as 0.
    pub rssd: T,
}

/// Wahba's problem with row `primary` as a constraint (scipy's infinite weight, and its
/// one-pair case): `R` takes the direction of `b[primary]` exactly onto that of
/// `a[primary]` (the shortest arc, [`shortest_arc_as_scipy`]), then turns about
/// `â = a[primary]/|a|` by the angle that best aligns the other pairs, the weighted 2-D
/// problem in the plane normal to `â`: with `cᵢ = R₁ bᵢ`,
/// `φ = atan2(Σ wᵢ (cᵢ × aᵢ)·â, Σ wᵢ (cᵢ·aᵢ − (cᵢ·â)(aᵢ·â)))` (Magner 2018, "Extending
/// target tracking capabilities through trajectory and momentum setpoint optimization",
/// the align-constrain algorithm, generalised to several secondary vectors as in scipy).
/// The primary row's weight is not used.
///
/// `rssd` is `sqrt(Σ wᵢ |aᵢ − R bᵢ|²)` with infinite weights counted as 0 (the primary
/// pair aligns exactly, whatever its lengths). A zero primary vector is a `ZeroLength`
/// error; a non-finite input (or a NaN weight) a `NonFinite` error.
///
/// # Examples
/// ```
/// use armillary_core::rotation::fit::align_with_primary;
/// // primary x → y exactly; the secondary (x + y → y + 2z) is fitted about y: 90° about x
/// let a = [0.0, 1.0, 0.0, 0.0, 1.0, 2.0];
/// let b = [1.0, 0.0, 0.0, 1.0, 2.0, 0.0_f64];
/// let fit = align_with_primary(&a, &b, &[f64::INFINITY, 1.0], 0).unwrap();
/// assert!((fit.quat.x - 0.5).abs() < 1e-15 && (fit.quat.w - 0.5).abs() < 1e-15);
/// assert!(fit.rssd < 1e-15);
/// ```
pub fn align_with_primary<T: Real>(
    a: &[T],
    b: &[T],
    w: &[T],
    primary: usize,
) -> crate::Result<PrimaryAlignment<T>> {
    let n = pairs(a, b, w)?;
    if primary >= n {
        return Err(Error::Invalid {
            arg: "primary",
            detail: format!("is {primary}, not the index of one of the {n} vectors"),
        });
    }
    for (s, arg) in [(a, "a"), (b, "b")] {
        if s.iter().any(|x| !x.is_finite()) {
            return Err(Error::NonFinite { arg });
        }
    }
    if w.iter().any(|x| x.is_nan()) {
        return Err(Error::NonFinite { arg: "weights" });
    }
    let (ap, bp) = (vec_row(a, primary), vec_row(b, primary));
    let (la, lb) = (ap.length(), bp.length());
    for (l, arg) in [(la, "a"), (lb, "b")] {
        if l == T::zero() {
            return Err(Error::ZeroLength { arg });
        }
    }
    // divided (not multiplied by the reciprocal), as scipy, for the same rounding
    let ahat = Vec3::new(ap.x / la, ap.y / la, ap.z / la);
    let bhat = Vec3::new(bp.x / lb, bp.y / lb, bp.z / lb);
    let q_pri = shortest_arc_as_scipy(bhat, ahat)?;
    let quat = if n == 1 {
        q_pri
    } else {
        let (mut sin_sum, mut cos_sum) = (T::zero(), T::zero());
        for i in (0..n).filter(|&i| i != primary) {
            let wi = weight(w, i);
            let (ai, ci) = (vec_row(a, i), q_pri.rotate(vec_row(b, i)));
            sin_sum += wi * ci.cross(ai).dot(ahat);
            cos_sum += wi * (ci.dot(ai) - ci.dot(ahat) * ai.dot(ahat));
        }
        rotvec_to_quat(ahat * sin_sum.atan2(cos_sum))? * q_pri
    };
    let mut ssd = T::zero();
    for i in 0..n {
        let wi = weight(w, i);
        if wi.is_infinite() {
            continue;
        }
        let d = vec_row(a, i) - quat.rotate(vec_row(b, i));
        ssd += wi * d.dot(d);
    }
    Ok(PrimaryAlignment {
        quat,
        rssd: ssd.sqrt(),
    })
}

/// scipy's test that a matrix needs no orthogonalisation: every entry of `M Mᵀ` is
/// `np.isclose` to the identity's with `atol = 1e-12` (and NumPy's default `rtol = 1e-5`,
/// which loosens the diagonal to `1e-12 + 1e-5`).
fn is_orthogonal_like_scipy<T: Real>(m: &Mat3<T>) -> bool {
    let (atol, rtol) = (T::lit(1e-12), T::lit(1e-5));
    (0..3).all(|i| {
        (0..3).all(|k| {
            let g = (0..3).map(|j| m.get(i, j) * m.get(k, j)).sum::<T>();
            let id = if i == k { T::one() } else { T::zero() };
            (g - id).abs() <= atol + rtol * id
        })
    })
}

/// The quaternion of the rotation nearest to `m`, as scipy's `from_matrix` without
/// `assume_valid`: a determinant ≤ 0 is a `NotRotation` error (a reflection or a singular
/// matrix has no nearest rotation); a matrix that is not orthogonal to scipy's tolerance
/// is replaced by its orthogonal polar factor `U Vᵀ` (`m = U Σ Vᵀ`, the nearest orthogonal
/// matrix in the Frobenius norm: the orthogonal Procrustes solution, Higham, *Functions of
/// Matrices*, §8.1), computed by [`Mat3::orthonormalize`] after scaling `m` to determinant
/// 1 (the polar factor does not change, and Newton's iteration then starts well scaled,
/// Higham §8.6); then [`Quat::from_mat3`]. A non-finite matrix is a `NonFinite` error.
///
/// # Examples
/// ```
/// use armillary_core::rotation::fit::nearest_rotation_quat;
/// use armillary_core::Mat3;
/// // 2·I is not orthogonal; its polar factor is I
/// let q = nearest_rotation_quat(&Mat3::from_rows([[2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0_f64]])).unwrap();
/// assert_eq!(q.to_array(), [0.0, 0.0, 0.0, 1.0]);
/// assert!(nearest_rotation_quat(&Mat3::from_rows([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0_f64]])).is_err());
/// ```
pub fn nearest_rotation_quat<T: Real>(m: &Mat3<T>) -> crate::Result<Quat<T>> {
    let arg = "matrix";
    if !m.is_finite() {
        return Err(Error::NonFinite { arg });
    }
    let det = m.determinant();
    if det <= T::zero() {
        return Err(Error::NotRotation {
            arg,
            detail: format!(
                "non-positive determinant {det:.6e} (left-handed or null coordinate frame)"
            ),
        });
    }
    if is_orthogonal_like_scipy(m) {
        return Ok(Quat::from_mat3(m));
    }
    // scale to determinant 1 in two steps, so that neither det nor its root overflows
    let unit = m.scale(T::one() / m.max_abs());
    let polar = unit
        .scale(T::one() / unit.determinant().cbrt())
        .orthonormalize()?;
    Ok(Quat::from_mat3(&polar))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
    }

    #[test]
    fn singular_values_of_diagonal_profiles() {
        // b = e_x, e_y, e_z with weights 3, 2, 1 and a = ±b: B = diag(3, 2, ±1)
        let b = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        let w = [3.0, 2.0, 1.0];
        let s = wahba(&b, &b, &w).unwrap();
        assert!(close(&s.singular, &[3.0, 2.0, 1.0], 1e-15));
        assert!(close(&s.quat, &[0.0, 0.0, 0.0, 1.0], 1e-15));
        let mut a = b;
        a[8] = -1.0; // B = diag(3, 2, −1): det < 0, s₃ = −1, the best R is the identity
        let s = wahba(&a, &b, &w).unwrap();
        assert!(close(&s.singular, &[3.0, 2.0, -1.0], 1e-15));
        assert!(close(&s.quat, &[0.0, 0.0, 0.0, 1.0], 1e-15));
        // rssd² = Σ w (|a|² + |b|²) − 2 (s₁ + s₂ + s₃) = 12 − 8 = 4
        assert!((s.rssd - 2.0).abs() < 1e-15);
        // ζ = 5·1·2 = 10, κ = 6 − 2 − 3 = 1, mean w = 2: sens = 0.2 (I + diag(9, 4, 1))
        let sens = s.sensitivity();
        assert!(close(
            &[sens[0][0], sens[1][1], sens[2][2]],
            &[2.0, 1.0, 0.4],
            1e-15
        ));
        assert!(!s.is_poorly_defined());
    }

    #[test]
    fn parallel_vectors_are_poorly_defined_with_infinite_sensitivity() {
        let a = [1.0, 0.0, 0.0, 2.0, 0.0, 0.0];
        let s = wahba(&a, &a, &[1.0_f64]).unwrap();
        assert!(s.is_poorly_defined());
        let sens = s.sensitivity();
        assert!(sens[0][0].is_infinite() && sens[0][1].is_nan());
        // no vectors at all: the identity, rssd 0, NaN sensitivity (mean of no weights)
        let s = wahba::<f64>(&[], &[], &[]).unwrap();
        assert_eq!((s.quat, s.rssd), ([0.0, 0.0, 0.0, 1.0], 0.0));
        assert!(!s.is_poorly_defined());
        assert!(s.sensitivity().iter().flatten().all(|x| x.is_nan()));
    }

    #[test]
    fn non_finite_and_bad_lengths_are_errors() {
        let a = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let mut b = a;
        b[1] = f64::NAN;
        assert_eq!(
            wahba(&a, &b, &[1.0]).unwrap_err(),
            Error::NonFinite { arg: "b" }
        );
        assert!(wahba(&a, &a[..3], &[1.0]).is_err());
        assert!(wahba(&a, &a, &[1.0, 2.0, 3.0]).is_err());
        assert!(wahba(&a[..4], &a[..4], &[1.0]).is_err());
        let e = align_with_primary(&a, &a, &[1.0], 2).unwrap_err();
        assert!(e.to_string().contains("primary"));
        let e = align_with_primary(&a, &b, &[1.0], 0).unwrap_err();
        assert_eq!(e, Error::NonFinite { arg: "b" });
    }

    #[test]
    fn shortest_arc_as_scipy_known_answers() {
        let h = 0.5_f64.sqrt();
        let x = Vec3::new(1.0, 0.0, 0.0);
        let y = Vec3::new(0.0, 1.0, 0.0);
        let q = shortest_arc_as_scipy(x, y).unwrap();
        assert!(close(&q.to_array(), &[0.0, 0.0, h, h], 1e-15));
        assert_eq!(
            shortest_arc_as_scipy(x, x).unwrap().to_array(),
            [0.0, 0.0, 0.0, 1.0]
        );
        // opposite: the axis e_i × to, i the first smallest |to_i|
        let z = Vec3::new(0.0, 0.0, 1.0);
        let q = shortest_arc_as_scipy(-z, z).unwrap();
        assert!(close(&q.to_array(), &[0.0, -1.0, 0.0, 0.0], 1e-15));
        let t = Vec3::new(1.0, 2.0, 3.0) * (1.0 / 14.0_f64.sqrt());
        let q = shortest_arc_as_scipy(-t, t).unwrap();
        let r = [0.0, -3.0 / 13.0_f64.sqrt(), 2.0 / 13.0_f64.sqrt(), 0.0];
        assert!(close(&q.to_array(), &r, 1e-15));
        // nearly opposite: still takes from onto to
        let f = Vec3::new(-1.0, 1e-9, 0.0) * (1.0 / (1.0 + 1e-18_f64).sqrt());
        assert!(close(
            &q_rot(shortest_arc_as_scipy(f, x).unwrap(), f),
            &x.to_array(),
            1e-15
        ));
    }

    fn q_rot(q: Quat<f64>, v: Vec3<f64>) -> [f64; 3] {
        q.rotate(v).to_array()
    }

    #[test]
    fn primary_pair_aligns_exactly_and_is_not_counted() {
        // primary 2·x → y (lengths differ: still exact, not counted in rssd); the
        // secondary z → x can be met exactly by turning about y: 90° about z then about y
        let a = [0.0, 1.0, 0.0, 1.0, 0.0, 0.0];
        let b = [2.0, 0.0, 0.0, 0.0, 0.0, 1.0];
        let fit = align_with_primary(&a, &b, &[f64::INFINITY, 1.0], 0).unwrap();
        let q = fit.quat;
        assert!(close(
            &q_rot(q, Vec3::new(1.0, 0.0, 0.0)),
            &[0.0, 1.0, 0.0],
            1e-15
        ));
        assert!(close(
            &q_rot(q, Vec3::new(0.0, 0.0, 1.0)),
            &[1.0, 0.0, 0.0],
            1e-15
        ));
        assert!(fit.rssd < 1e-15);
        // one pair with a finite weight: counted, w |a − R b|² = 2 · 1²
        let fit = align_with_primary(&a[..3], &b[..3], &[2.0], 0).unwrap();
        assert!((fit.rssd - 2.0_f64.sqrt()).abs() < 1e-15);
        // zero primary
        let e = align_with_primary(&[0.0; 3], &b[..3], &[1.0], 0).unwrap_err();
        assert_eq!(e, Error::ZeroLength { arg: "a" });
    }

    #[test]
    fn near_infinite_weight_equals_the_constraint_near_a_half_turn() {
        // a 1e10 weight on x₀ → −x (about 1e-4 rad from a half turn) against 1 on y → y:
        // the Wahba fit must equal the constrained fit to rounding (the graded columns of
        // B are what one-sided Jacobi keeps accurate)
        let t = 1e-4_f64;
        let a0 = [t.cos(), t.sin() * 0.6, t.sin() * 0.8];
        let a = [a0[0], a0[1], a0[2], 0.0, 1.0, 0.0];
        let b = [-1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let near = wahba(&a, &b, &[1e10, 1.0]).unwrap();
        let exact = align_with_primary(&a, &b, &[f64::INFINITY, 1.0], 0).unwrap();
        let (m1, m2) = (Quat::from_array(near.quat).to_mat3(), exact.quat.to_mat3());
        let d = (0..9)
            .map(|i| (m1.m[i] - m2.m[i]).abs())
            .fold(0.0, f64::max);
        assert!(d < 1e-13, "{d}");
        assert!(!near.is_poorly_defined());
    }

    #[test]
    fn kabsch_signed_singular_values_and_reflection() {
        // B = diag(3, 2, −1): det < 0, so the proper fit flips the smallest: s = (3, 2, −1)
        let (r, s) = kabsch(&[[3.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, -1.0_f64]]);
        assert_eq!(s, [3.0, 2.0, -1.0]);
        assert_eq!(r, Mat3::identity());
        // zero B: the identity; rank one: a rotation taking x to u₁
        assert_eq!(kabsch(&[[0.0_f64; 3]; 3]), (Mat3::identity(), [0.0; 3]));
        let (r, s) = kabsch(&[[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 0.0_f64]]);
        assert_eq!(s, [2.0, 0.0, 0.0]);
        assert!(close(
            &r.mul_vec(Vec3::new(1.0, 0.0, 0.0)).to_array(),
            &[0.0, 1.0, 0.0],
            1e-15
        ));
        assert!((r.determinant() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn nearest_rotation_of_perturbed_matrices() {
        let q = Quat::new(0.2, -0.3, 0.5, 0.8_f64).try_normalize().unwrap();
        let r = q.to_mat3();
        let sign = |p: Quat<f64>| if p.dot(q) < 0.0 { -p } else { p };
        // scaled: not orthogonal to scipy's tolerance (diagonal of M Mᵀ off by 0.21)
        let p = nearest_rotation_quat(&r.scale(1.1)).unwrap();
        assert!(close(&sign(p).to_array(), &q.to_array(), 1e-15));
        // U Σ Vᵀ with R = U Vᵀ: R·S for a symmetric positive definite S has polar factor R
        let s = Mat3::from_rows([[2.0, 0.3, 0.1], [0.3, 1.0, -0.2], [0.1, -0.2, 0.5]]);
        let p = nearest_rotation_quat(&(r * s)).unwrap();
        assert!(close(&sign(p).to_array(), &q.to_array(), 1e-14));
        // a reflection, a singular matrix, a non-finite one
        let e = nearest_rotation_quat(&r.scale(-1.0)).unwrap_err();
        assert!(matches!(e, Error::NotRotation { arg: "matrix", .. }));
        assert!(nearest_rotation_quat(&Mat3::<f64>::zero()).is_err());
        let mut m = Mat3::<f64>::identity();
        m.set(1, 1, f64::NAN);
        assert!(matches!(
            nearest_rotation_quat(&m),
            Err(Error::NonFinite { .. })
        ));
    }
}
