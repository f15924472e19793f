//! `Mat3`: 3x3 matrices, column-major, acting on column vectors; rotation-matrix checks and
//! re-orthonormalisation.

use crate::{Error, Real, Result, Vec3};
use core::ops::{Add, Mul, Sub};

/// A 3x3 matrix stored column-major: `m[col * 3 + row]`. `M · v` treats `v` as a column.
///
/// # Examples
/// ```
/// use armillary_core::{Mat3, Vec3};
/// let m = Mat3::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
/// assert_eq!(m.get(0, 1), -1.0);                 // row 0, column 1
/// assert_eq!(m.col(0), Vec3::new(0.0, 1.0, 0.0)); // the image of x
/// assert_eq!(m.mul_vec(Vec3::new(1.0, 0.0, 0.0)), Vec3::new(0.0, 1.0, 0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Mat3<T> {
    /// Column-major elements.
    pub m: [T; 9],
}

impl<T: Real> Default for Mat3<T> {
    fn default() -> Self {
        Self::identity()
    }
}

impl<T: Real> Mat3<T> {
    /// The identity matrix.
    #[must_use]
    pub fn identity() -> Self {
        let (o, z) = (T::one(), T::zero());
        Self {
            m: [o, z, z, z, o, z, z, z, o],
        }
    }
    /// All zeros.
    #[must_use]
    pub fn zero() -> Self {
        Self { m: [T::zero(); 9] }
    }
    /// From rows, `rows[r][c]` (the reading order of a printed matrix).
    pub fn from_rows(r: [[T; 3]; 3]) -> Self {
        Self {
            m: [
                r[0][0], r[1][0], r[2][0], r[0][1], r[1][1], r[2][1], r[0][2], r[1][2], r[2][2],
            ],
        }
    }
    /// From three column vectors (the images of the x, y and z axes).
    pub fn from_cols(a: Vec3<T>, b: Vec3<T>, c: Vec3<T>) -> Self {
        Self {
            m: [a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z],
        }
    }
    /// As rows, `[r][c]`.
    pub fn to_rows(&self) -> [[T; 3]; 3] {
        let g = |r, c| self.get(r, c);
        [
            [g(0, 0), g(0, 1), g(0, 2)],
            [g(1, 0), g(1, 1), g(1, 2)],
            [g(2, 0), g(2, 1), g(2, 2)],
        ]
    }
    /// Element at `row`, `col`.
    #[inline(always)]
    pub fn get(&self, row: usize, col: usize) -> T {
        self.m[col * 3 + row]
    }
    /// Sets the element at `row`, `col`.
    #[inline(always)]
    pub fn set(&mut self, row: usize, col: usize, v: T) {
        self.m[col * 3 + row] = v;
    }
    /// Column `i`.
    #[inline(always)]
    pub fn col(&self, i: usize) -> Vec3<T> {
        Vec3::new(self.m[i * 3], self.m[i * 3 + 1], self.m[i * 3 + 2])
    }
    /// Row `i`.
    #[inline(always)]
    pub fn row(&self, i: usize) -> Vec3<T> {
        Vec3::new(self.m[i], self.m[3 + i], self.m[6 + i])
    }
    /// `M · v`.
    #[inline(always)]
    pub fn mul_vec(&self, v: Vec3<T>) -> Vec3<T> {
        self.col(0) * v.x + self.col(1) * v.y + self.col(2) * v.z
    }
    /// Transpose.
    pub fn transpose(&self) -> Self {
        Self::from_cols(self.row(0), self.row(1), self.row(2))
    }
    /// Determinant, `col0 · (col1 × col2)`.
    pub fn determinant(&self) -> T {
        self.col(0).dot(self.col(1).cross(self.col(2)))
    }
    /// Inverse by the adjugate; `None` when the matrix is singular or not finite, or its
    /// inverse is not representable. Where the determinant leaves the normal range
    /// (elements beyond about 1e±100 in float64) the matrix is first scaled by a power of
    /// two `s` (`linalg/norm.rs`): `M⁻¹ = (M/s)⁻¹ / s`.
    ///
    /// # Examples
    /// ```
    /// use armillary_core::Mat3;
    /// let m = Mat3::from_rows([[1e120, 0.0, 0.0], [0.0, 1e120, 0.0], [0.0, 0.0, 1e120_f64]]);
    /// assert_eq!(m.try_inverse().unwrap().get(1, 1), 1e-120);
    /// assert!(Mat3::from_rows([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0_f64]])
    ///     .try_inverse()
    ///     .is_none());
    /// ```
    #[inline]
    pub fn try_inverse(&self) -> Option<Self> {
        match self.inverse_in_range() {
            Some(r) => Some(r),
            None => self.inverse_scaled(),
        }
    }
    /// The adjugate inverse when the determinant is a normal number, else `None`.
    #[inline]
    fn inverse_in_range(&self) -> Option<Self> {
        let (a, b, c) = (self.col(0), self.col(1), self.col(2));
        let det = a.dot(b.cross(c));
        if !det.is_normal() {
            return None;
        }
        // Rows of the inverse are (b×c, c×a, a×b) / det.
        let inv = T::one() / det;
        let (r0, r1, r2) = (b.cross(c) * inv, c.cross(a) * inv, a.cross(b) * inv);
        Some(Self::from_cols(r0, r1, r2).transpose())
    }
    /// [`Mat3::try_inverse`] of a matrix whose determinant left the normal range.
    #[cold]
    #[inline(never)]
    fn inverse_scaled(&self) -> Option<Self> {
        let rows = [
            self.row(0).to_array(),
            self.row(1).to_array(),
            self.row(2).to_array(),
        ];
        let inv = super::equilibrated_inverse(rows, |r| {
            Self::from_rows(r)
                .inverse_in_range()
                .map(|m| core::array::from_fn(|k| m.row(k).to_array()))
        })?;
        Some(Self::from_rows(inv))
    }
    /// Element-wise scaling.
    pub fn scale(&self, s: T) -> Self {
        let mut m = self.m;
        m.iter_mut().for_each(|e| *e *= s);
        Self { m }
    }
    /// Largest absolute element.
    pub fn max_abs(&self) -> T {
        self.m.iter().fold(T::zero(), |a, e| a.max(e.abs()))
    }
    /// True when every element is finite.
    pub fn is_finite(&self) -> bool {
        // (`&` over all nine, no early exit: branch-free, so that it vectorises in a loop)
        self.m.iter().fold(true, |a, e| a & e.is_finite())
    }
    /// Orthonormality error `max |MᵀM − I|` (0 for an exact rotation or reflection).
    #[inline]
    pub fn orthonormality_error(&self) -> T {
        (self.transpose() * *self - Self::identity()).max_abs()
    }
    /// True when `max |MᵀM − I| ≤ tol`: orthonormal columns (a rotation or a reflection).
    pub fn is_orthonormal(&self, tol: T) -> bool {
        self.is_finite() && self.orthonormality_error() <= tol
    }
    /// True when `max |MᵀM − I| ≤ tol` and `det > 0`: a proper rotation.
    #[inline]
    pub fn is_rotation(&self, tol: T) -> bool {
        // (`&`, not `&&`: every test is computed, without branches, so that the batch
        // kernel's loop vectorises)
        self.is_finite() & (self.orthonormality_error() <= tol) & (self.determinant() > T::zero())
    }
    /// `Ok` when this is a proper rotation within `tol` (see `is_rotation`); otherwise an
    /// error that says which test failed, naming `arg`.
    pub fn check_rotation(&self, arg: &'static str, tol: T) -> Result<()> {
        if !self.is_finite() {
            return Err(Error::NonFinite { arg });
        }
        let err = self.orthonormality_error();
        if err > tol {
            return Err(Error::NotRotation {
                arg,
                detail: format!("columns are not orthonormal (max |MᵀM − I| = {err:.3e} > {tol:.1e}); see orthonormalize"),
            });
        }
        let det = self.determinant();
        if det <= T::zero() {
            return Err(Error::NotRotation {
                arg,
                detail: format!("determinant is {det:.6} (a reflection, not a rotation)"),
            });
        }
        Ok(())
    }
    /// The nearest rotation matrix in the Frobenius norm (the orthogonal polar factor), by
    /// Newton's iteration `X ← (X + X⁻ᵀ) / 2`, which converges quadratically
    /// (Higham, *Functions of Matrices*, §8.3). Errors when the matrix is singular or its
    /// determinant is negative (the nearest orthogonal matrix is then a reflection).
    pub fn orthonormalize(&self) -> Result<Self> {
        let arg = "matrix";
        if !self.is_finite() {
            return Err(Error::NonFinite { arg });
        }
        let det = self.determinant();
        if det == T::zero() {
            return Err(Error::Singular { arg });
        }
        if det < T::zero() {
            return Err(Error::NotRotation {
                arg,
                detail: format!(
                    "determinant is {det:.6}; the nearest orthogonal matrix is a reflection"
                ),
            });
        }
        let mut x = *self;
        for _ in 0..60 {
            let inv_t = match x.try_inverse() {
                Some(i) => i.transpose(),
                None => return Err(Error::Singular { arg }),
            };
            let next = (x + inv_t).scale(T::lit(0.5));
            let delta = (next - x).max_abs();
            x = next;
            if delta <= T::EPS * T::lit(4.0) {
                break;
            }
        }
        Ok(x)
    }
}

impl<T: Real> Mul for Mat3<T> {
    type Output = Self;
    /// Matrix product; `(A · B) v = A (B v)`.
    fn mul(self, o: Self) -> Self {
        Self::from_cols(
            self.mul_vec(o.col(0)),
            self.mul_vec(o.col(1)),
            self.mul_vec(o.col(2)),
        )
    }
}
impl<T: Real> Add for Mat3<T> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        let mut m = self.m;
        m.iter_mut().zip(o.m).for_each(|(a, b)| *a += b);
        Self { m }
    }
}
impl<T: Real> Sub for Mat3<T> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        let mut m = self.m;
        m.iter_mut().zip(o.m).for_each(|(a, b)| *a -= b);
        Self { m }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_and_det() {
        let m = Mat3::from_rows([[2.0, 0.0, 1.0], [0.0, 3.0, 0.0], [1.0, 0.0, 4.0_f64]]);
        assert_eq!(m.determinant(), 21.0);
        let p = m * m.try_inverse().unwrap();
        assert!((p - Mat3::identity()).max_abs() < 1e-15);
        assert!(Mat3::<f64>::zero().try_inverse().is_none());
    }

    #[test]
    fn orthonormalize_recovers_rotation() {
        let r = Mat3::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0_f64]]);
        let noisy = r + Mat3::from_rows([[1e-3, 2e-3, 0.0], [0.0, -1e-3, 3e-4], [1e-4, 0.0, 2e-3]]);
        assert!(!noisy.is_rotation(1e-9));
        let fixed = noisy.orthonormalize().unwrap();
        assert!(
            fixed.is_rotation(1e-14),
            "{:e}",
            fixed.orthonormality_error()
        );
        assert!((fixed - r).max_abs() < 5e-3);
        let mirror = Mat3::from_rows([[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0_f64]]);
        assert!(mirror.orthonormalize().is_err());
        assert!(mirror.check_rotation("m", 1e-9).is_err());
    }
}
