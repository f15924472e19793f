//! The symmetric 4x4 eigenproblem: all eigenvalues and eigenvectors by cyclic Jacobi
//! rotations. Davenport's q-method (vector alignment, [`crate::rotation::fit`]) and the
//! quaternion mean ([`crate::rotation::mean`]) are built on it.

use crate::Real;

/// All eigenvalues of a symmetric 4x4 matrix in descending order, and unit eigenvectors
/// (`vectors[i]` belongs to `values[i]`), by cyclic Jacobi rotations (Golub & Van Loan,
/// "Matrix Computations", §8.5; Numerical Recipes §11.1 for the stable rotation formulas).
/// Each eigenvalue is accurate to about `ε · |K|` (absolute). Equal eigenvalues keep the
/// order of their indices reversed (the highest index first), so that `vectors[0]` is the
/// one LAPACK's ascending `eigh` gives as `v[:, -1]` (the zero matrix gives `e₄` first).
///
/// # Examples
/// ```
/// use armillary_core::linalg::sym4_eigen;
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
/// use armillary_core::linalg::sym4_max_eigen;
/// let k = [[2.0_f64, 1.0, 0.0, 0.0], [1.0, 2.0, 0.0, 0.0], [0.0; 4], [0.0; 4]];
/// let (v, l) = sym4_max_eigen(k);
/// let h = 0.5_f64.sqrt();
/// assert!((l - 3.0).abs() < 1e-15 && (v[0].abs() - h).abs() < 1e-15 && (v[1] - v[0]).abs() < 1e-15);
/// ```
pub fn sym4_max_eigen<T: Real>(k: [[T; 4]; 4]) -> ([T; 4], T) {
    let (vectors, values) = sym4_eigen(k);
    (vectors[0], values[0])
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
