//! Rotation averaging: the quaternion mean and Davenport angles, and the symmetric 4x4
//! eigen solver that the mean and vector alignment ([`crate::batch::align`], Davenport's
//! q-method) are built on.
//!
//! Quaternions are rows of 4 `(x, y, z, w)`, vectors rows of 3. See [`crate::batch`] for the
//! broadcasting and error rules.

use super::{check_rows, for_each_row, row, BatchError, BatchResult};
use crate::{Error, Quat, Real, Vec3};

/// All eigenvalues of a symmetric 4x4 matrix in descending order, and unit eigenvectors
/// (`vectors[i]` belongs to `values[i]`), by cyclic Jacobi rotations (Golub & Van Loan,
/// "Matrix Computations", §8.5; Numerical Recipes §11.1 for the stable rotation formulas).
/// Each eigenvalue is accurate to about `ε · |K|` (absolute). Equal eigenvalues keep the
/// order of their indices reversed (the highest index first), so that `vectors[0]` is the
/// one LAPACK's ascending `eigh` gives as `v[:, -1]` (the zero matrix gives `e₄` first).
///
/// # Examples
/// ```
/// use armillary_core::batch::mean::sym4_eigen;
/// let k = [[2.0_f64, 1.0, 0.0, 0.0], [1.0, 2.0, 0.0, 0.0], [0.0; 4], [0.0, 0.0, 0.0, -1.0]];
/// let (_, l) = sym4_eigen(k);
/// assert!((l[0] - 3.0).abs() < 1e-15 && (l[1] - 1.0).abs() < 1e-15);
/// assert!(l[2] == 0.0 && l[3] == -1.0);
/// ```
// Index loops mirror the textbook's (p, q, r) notation of the rotations.
#[allow(clippy::needless_range_loop)]
pub fn sym4_eigen<T: Real>(k: [[T; 4]; 4]) -> ([[T; 4]; 4], [T; 4]) {
    let mut a = k;
    let mut v = [[T::zero(); 4]; 4];
    for (i, r) in v.iter_mut().enumerate() {
        r[i] = T::one();
    }
    for _sweep in 0..50 {
        let mut off = T::zero();
        let mut diag = T::zero();
        for i in 0..4 {
            diag += a[i][i] * a[i][i];
            for j in i + 1..4 {
                off += a[i][j] * a[i][j];
            }
        }
        let small = off <= T::EPS * T::EPS * T::lit(1e-4) * diag;
        if small || off.is_nan() || off == T::zero() {
            break; // converged (or zero / NaN: nothing more to do)
        }
        for p in 0..4 {
            for q in p + 1..4 {
                let apq = a[p][q];
                if apq == T::zero() {
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (T::lit(2.0) * apq);
                let t = theta.signum() / (theta.abs() + (theta * theta + T::one()).sqrt());
                let t = if theta.is_infinite() { T::zero() } else { t };
                let c = T::one() / (t * t + T::one()).sqrt();
                let s = t * c;
                // A' = Jᵀ A J with J the rotation in the (p, q) plane
                for r in 0..4 {
                    let (arp, arq) = (a[r][p], a[r][q]);
                    a[r][p] = c * arp - s * arq;
                    a[r][q] = s * arp + c * arq;
                }
                for r in 0..4 {
                    let (apr, aqr) = (a[p][r], a[q][r]);
                    a[p][r] = c * apr - s * aqr;
                    a[q][r] = s * apr + c * aqr;
                }
                for r in v.iter_mut() {
                    let (vp, vq) = (r[p], r[q]);
                    r[p] = c * vp - s * vq;
                    r[q] = s * vp + c * vq;
                }
            }
        }
    }
    // Sort descending; among equal values the higher index first (a stable sort of the
    // reversed index order), as `eigh`'s last column for the largest.
    let mut order = [3, 2, 1, 0];
    for i in 1..4 {
        let mut j = i;
        while j > 0 && a[order[j]][order[j]] > a[order[j - 1]][order[j - 1]] {
            order.swap(j, j - 1);
            j -= 1;
        }
    }
    let mut vectors = [[T::zero(); 4]; 4];
    let mut values = [T::zero(); 4];
    for (slot, &c) in order.iter().enumerate() {
        let mut e = [v[0][c], v[1][c], v[2][c], v[3][c]];
        let n = e.iter().map(|x| *x * *x).sum::<T>().sqrt();
        if n > T::zero() {
            e = e.map(|x| x / n);
        }
        vectors[slot] = e;
        values[slot] = a[c][c];
    }
    (vectors, values)
}

/// Largest eigenvalue of a symmetric 4x4 matrix and a unit eigenvector of it: the first
/// pair of [`sym4_eigen`]. Of equal largest eigenvalues the one of the highest index is
/// returned, as LAPACK's ascending `eigh` order gives for `v[:, -1]` (the zero matrix gives
/// `e₄`).
///
/// # Examples
/// ```
/// use armillary_core::batch::mean::sym4_max_eigen;
/// let k = [[2.0_f64, 1.0, 0.0, 0.0], [1.0, 2.0, 0.0, 0.0], [0.0; 4], [0.0; 4]];
/// let (v, l) = sym4_max_eigen(k);
/// let h = 0.5_f64.sqrt();
/// assert!((l - 3.0).abs() < 1e-15 && (v[0].abs() - h).abs() < 1e-15 && (v[1] - v[0]).abs() < 1e-15);
/// ```
pub fn sym4_max_eigen<T: Real>(k: [[T; 4]; 4]) -> ([T; 4], T) {
    let (vectors, values) = sym4_eigen(k);
    (vectors[0], values[0])
}

/// Chordal L2 means of groups of unit quaternions: the eigenvector of the largest
/// eigenvalue of `Σ wᵢ qᵢ qᵢᵀ` (Markley, Cheng, Crassidis & Oshman 2007, "Averaging
/// quaternions"; scipy's `Rotation.mean`). `q` holds `m · k` rows, `w` as many weights (or
/// one), `out` `m` rows: output row `j` averages input rows `j k .. (j + 1) k`. The sign of
/// the result is the eigen solver's (either sign is the same rotation).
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
        // The weights' scale is divided out exactly (a power of two): the mean does not
        // depend on it, and the sum of 1e200-weighted outer products would overflow (of
        // 1e-200-weighted ones, underflow) and the eigen solver's absolute thresholds would
        // then answer for another matrix.
        let mut w_max = T::zero();
        for i in j * k..(j + 1) * k {
            let [wi] = row::<T, 1>(w, i);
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
        for i in j * k..(j + 1) * k {
            let qi = row::<T, 4>(q, i);
            let [wi] = row::<T, 1>(w, i);
            let wi = wi / scale;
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
        Ok(sym4_max_eigen(sym).0)
    })
}

/// Vector alignment (Wahba's problem) lives in [`crate::batch::align`]; re-exported here
/// where it was first defined.
pub use super::align::align_vectors;

/// Python's (and NumPy's) floored `x % m` for `m > 0`.
#[inline(always)]
fn floored_mod<T: Real>(x: T, m: T) -> T {
    let r = x % m;
    if r != T::zero() && r < T::zero() {
        r + m
    } else if r == T::zero() {
        T::zero()
    } else {
        r
    }
}

/// Davenport angles of a unit quaternion about three unit axes (consecutive ones
/// orthogonal), extrinsic or intrinsic, by scipy's algorithm (Shuster & Markley 2006,
/// "Generalization of the Euler angles", as modified in scipy's `as_davenport`, the same
/// branch choices, ranges and the 1e-7 rad gimbal-lock rule: the third angle is 0 at the
/// lock). Returns the angles and whether the rotation is at the lock.
///
/// # Examples
/// ```
/// use armillary_core::batch::mean::davenport_angles;
/// let h = 0.5_f64.sqrt();
/// let (e1, e2, e3) = ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
/// let (a, lock) = davenport_angles([0.0, 0.0, h, h], e1, e2, e3, true);
/// assert!((a[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-15 && a[1].abs() < 1e-15 && !lock);
/// ```
pub fn davenport_angles<T: Real>(
    q: [T; 4],
    n1: [T; 3],
    n2: [T; 3],
    n3: [T; 3],
    extrinsic: bool,
) -> ([T; 3], bool) {
    let (n1, n3) = if extrinsic { (n1, n3) } else { (n3, n1) };
    let (n1, mut n2, n3) = (
        Vec3::from_array(n1),
        Vec3::from_array(n2),
        Vec3::from_array(n3),
    );
    let mut nc = n1.cross(n2);
    let mut lamb = n3.dot(nc).atan2(n3.dot(n1));
    let flip = lamb < T::zero();
    if flip {
        n2 = -n2;
        lamb = -lamb;
        nc = -nc;
    }
    let half = T::lit(0.5);
    let (s, c) = crate::trig::sin_cos(lamb * half);
    let ql = Quat::from_vs(n2 * s, c);
    let qt = ql * Quat::from_array(q);
    let v = qt.vector();
    let (a, b, c, d) = (qt.w, v.dot(n1), v.dot(n2), v.dot(nc));
    let two = T::lit(2.0);
    let pi = T::PI();
    let eps = T::lit(1e-7);
    let half_sum = b.atan2(a);
    let half_diff = d.atan2(c);
    let mut ang = [T::zero(); 3];
    ang[1] = two * c.hypot(d).atan2(a.hypot(b));
    let (first, third) = if extrinsic { (0, 2) } else { (2, 0) };
    let case1 = ang[1].abs() <= eps;
    let case2 = (ang[1] - pi).abs() <= eps;
    let lock = case1 || case2;
    ang[0] = if case1 {
        two * half_sum
    } else {
        two * half_diff * if extrinsic { -T::one() } else { T::one() }
    };
    if !lock {
        ang[first] = half_sum - half_diff;
        ang[third] = half_sum + half_diff;
    }
    ang[1] -= lamb;
    let ang = ang.map(|x| floored_mod(x + pi, two * pi) - pi);
    let mut ang = ang;
    if flip {
        ang[1] = -ang[1];
    }
    (ang, lock)
}

/// Batch [`davenport_angles`]: `q` rows of 4, `axes` rows of 9 (`n1, n2, n3`; one row or
/// one per quaternion), `out` rows of 4: the three angles and 1 where the rotation is at
/// the gimbal lock (0 elsewhere).
pub fn quat_to_davenport<T: Real>(
    q: &[T],
    axes: &[T],
    extrinsic: bool,
    out: &mut [T],
) -> BatchResult {
    let n = out.len() / 4;
    check_rows(q, 4, n, "q")?;
    check_rows(axes, 9, n, "axes")?;
    for_each_row::<T, 4, _>(out, |i| {
        let ax = row::<T, 9>(axes, i);
        let (a, lock) = davenport_angles(
            row(q, i),
            [ax[0], ax[1], ax[2]],
            [ax[3], ax[4], ax[5]],
            [ax[6], ax[7], ax[8]],
            extrinsic,
        );
        Ok([a[0], a[1], a[2], if lock { T::one() } else { T::zero() }])
    })
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn eigen_of_diagonal_and_rotated_matrices() {
        let (v, l) = sym4_max_eigen([
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 5.0, 0.0, 0.0],
            [0.0, 0.0, 2.0, 0.0],
            [0.0, 0.0, 0.0, -1.0_f64],
        ]);
        assert_eq!((v, l), ([0.0, 1.0, 0.0, 0.0], 5.0));
        // the zero matrix: e4, as LAPACK's last column
        assert_eq!(sym4_max_eigen([[0.0_f64; 4]; 4]).0, [0.0, 0.0, 0.0, 1.0]);
        // q qᵀ has eigenvector q with eigenvalue 1
        let q = [0.1, -0.5, 0.7, 0.3_f64];
        let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        let q = q.map(|x| x / n);
        let mut k = [[0.0; 4]; 4];
        for r in 0..4 {
            for c in 0..4 {
                k[r][c] = q[r] * q[c];
            }
        }
        let (v, l) = sym4_max_eigen(k);
        let d: f64 = v.iter().zip(q).map(|(a, b)| a * b).sum();
        assert!((d.abs() - 1.0).abs() < 1e-15 && (l - 1.0).abs() < 1e-15);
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

    #[test]
    fn davenport_equals_euler_for_coordinate_axes() {
        use crate::rotation::euler;
        let q = Quat::new(0.2, -0.3, 0.5, 0.8_f64).try_normalize().unwrap();
        let (ex, ey, ez) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
        let (a, lock) = davenport_angles(q.to_array(), ez, ex, ey, true);
        let e = euler::quat_to_euler(q, "zxy".parse().unwrap()).unwrap();
        assert!(!lock);
        assert!(a.iter().zip(e).all(|(x, y)| (x - y).abs() < 1e-14));
        let (a, _) = davenport_angles(q.to_array(), ex, ey, ex, false);
        let e = euler::quat_to_euler(q, "XYX".parse().unwrap()).unwrap();
        assert!(a.iter().zip(e).all(|(x, y)| (x - y).abs() < 1e-14));
    }
}
