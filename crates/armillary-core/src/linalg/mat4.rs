//! `Mat4`: 4x4 homogeneous matrices, column-major (Unity's and OpenGL's layout), acting on
//! column vectors.

use crate::{Mat3, Real, Vec3, Vec4};
use core::ops::Mul;

/// A 4x4 matrix stored column-major: element (row r, column c) is `m[r + 4 c]`, which is
/// Unity's `Matrix4x4` field order `m00, m10, m20, m30, m01, …`.
///
/// # Examples
/// ```
/// use armillary_core::{Mat4, Vec3, Vec4};
/// // The lecture's first example: translate 10 units along x.
/// let t = Mat4::from_translation(Vec3::new(10.0, 0.0, 0.0));
/// assert_eq!(t.get(0, 3), 10.0);  // the translation lives in the last column
/// assert_eq!(t.m[12], 10.0);      // ... which is storage index 12
/// assert_eq!(t.mul_vec4(Vec4::new(2.0, 6.0, -3.0, 1.0)), Vec4::new(12.0, 6.0, -3.0, 1.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Mat4<T> {
    /// Column-major elements.
    pub m: [T; 16],
}

impl<T: Real> Default for Mat4<T> {
    fn default() -> Self {
        Self::identity()
    }
}

impl<T: Real> Mat4<T> {
    /// The identity matrix.
    #[must_use]
    pub fn identity() -> Self {
        let mut m = [T::zero(); 16];
        m[0] = T::one();
        m[5] = T::one();
        m[10] = T::one();
        m[15] = T::one();
        Self { m }
    }
    /// All zeros.
    #[must_use]
    pub fn zero() -> Self {
        Self { m: [T::zero(); 16] }
    }
    /// From four columns.
    pub fn from_cols(c0: Vec4<T>, c1: Vec4<T>, c2: Vec4<T>, c3: Vec4<T>) -> Self {
        let mut m = [T::zero(); 16];
        for (i, c) in [c0, c1, c2, c3].into_iter().enumerate() {
            m[4 * i..4 * i + 4].copy_from_slice(&c.to_array());
        }
        Self { m }
    }
    /// From rows, `rows[r][c]` (the reading order of a printed matrix).
    pub fn from_rows(r: [[T; 4]; 4]) -> Self {
        let mut m = [T::zero(); 16];
        for (row, vals) in r.iter().enumerate() {
            for (col, v) in vals.iter().enumerate() {
                m[row + 4 * col] = *v;
            }
        }
        Self { m }
    }
    /// As rows, `[r][c]`.
    pub fn to_rows(&self) -> [[T; 4]; 4] {
        let mut r = [[T::zero(); 4]; 4];
        for (row, vals) in r.iter_mut().enumerate() {
            for (col, v) in vals.iter_mut().enumerate() {
                *v = self.m[row + 4 * col];
            }
        }
        r
    }
    /// The affine matrix `[[A, t], [0, 1]]`.
    pub fn from_mat3_translation(a: &Mat3<T>, t: Vec3<T>) -> Self {
        let c = |i: usize| Vec4::direction(a.col(i));
        Self::from_cols(c(0), c(1), c(2), Vec4::point(t))
    }
    /// The translation matrix `T(t)`.
    pub fn from_translation(t: Vec3<T>) -> Self {
        Self::from_mat3_translation(&Mat3::identity(), t)
    }
    /// Element at `row`, `col`.
    #[inline(always)]
    pub fn get(&self, row: usize, col: usize) -> T {
        self.m[row + 4 * col]
    }
    /// Sets the element at `row`, `col`.
    #[inline(always)]
    pub fn set(&mut self, row: usize, col: usize, v: T) {
        self.m[row + 4 * col] = v;
    }
    /// Column `i`.
    #[inline(always)]
    pub fn col(&self, i: usize) -> Vec4<T> {
        Vec4::new(
            self.m[4 * i],
            self.m[4 * i + 1],
            self.m[4 * i + 2],
            self.m[4 * i + 3],
        )
    }
    /// Row `i`.
    #[inline(always)]
    pub fn row(&self, i: usize) -> Vec4<T> {
        Vec4::new(self.m[i], self.m[4 + i], self.m[8 + i], self.m[12 + i])
    }
    /// Replaces column `i`.
    pub fn set_col(&mut self, i: usize, c: Vec4<T>) {
        self.m[4 * i..4 * i + 4].copy_from_slice(&c.to_array());
    }
    /// Replaces row `i`.
    pub fn set_row(&mut self, i: usize, r: Vec4<T>) {
        for (c, v) in r.to_array().into_iter().enumerate() {
            self.m[i + 4 * c] = v;
        }
    }
    /// The upper-left 3x3 block (rotation, scale and shear of an affine matrix).
    pub fn upper3(&self) -> Mat3<T> {
        Mat3::from_cols(self.col(0).xyz(), self.col(1).xyz(), self.col(2).xyz())
    }
    /// The last column's (x, y, z): the translation of an affine matrix.
    pub fn translation(&self) -> Vec3<T> {
        Vec3::new(self.m[12], self.m[13], self.m[14])
    }
    /// `M · v` for a column 4-vector; sums in the order k = 0, 1, 2, 3.
    #[inline(always)]
    pub fn mul_vec4(&self, v: Vec4<T>) -> Vec4<T> {
        let r = |i: usize| {
            self.m[i] * v.x + self.m[4 + i] * v.y + self.m[8 + i] * v.z + self.m[12 + i] * v.w
        };
        Vec4::new(r(0), r(1), r(2), r(3))
    }
    /// Affine point transform (top three rows, w = 1, no divide): `A p + t`.
    #[inline(always)]
    pub fn transform_point3x4(&self, p: Vec3<T>) -> Vec3<T> {
        self.mul_vec4(Vec4::point(p)).xyz()
    }
    /// Direction transform (upper 3x3 only): `A v`.
    #[inline(always)]
    pub fn transform_vector(&self, v: Vec3<T>) -> Vec3<T> {
        self.mul_vec4(Vec4::direction(v)).xyz()
    }
    /// Projective point transform: `(M (p, 1)).xyz / w'`, with no guard for `w' = 0`.
    #[inline(always)]
    pub fn transform_point(&self, p: Vec3<T>) -> Vec3<T> {
        let h = self.mul_vec4(Vec4::point(p));
        let inv = T::one() / h.w;
        h.xyz() * inv
    }
    /// Transpose.
    pub fn transpose(&self) -> Self {
        Self::from_cols(self.row(0), self.row(1), self.row(2), self.row(3))
    }
    /// The 2x2 sub-determinants shared by `determinant` and `try_inverse`
    /// (Laplace expansion by complementary minors of rows 0–1 and rows 2–3).
    fn minors(&self) -> ([T; 6], [T; 6]) {
        let a = |r: usize, c: usize| self.get(r, c);
        let s = [
            a(0, 0) * a(1, 1) - a(1, 0) * a(0, 1),
            a(0, 0) * a(1, 2) - a(1, 0) * a(0, 2),
            a(0, 0) * a(1, 3) - a(1, 0) * a(0, 3),
            a(0, 1) * a(1, 2) - a(1, 1) * a(0, 2),
            a(0, 1) * a(1, 3) - a(1, 1) * a(0, 3),
            a(0, 2) * a(1, 3) - a(1, 2) * a(0, 3),
        ];
        let c = [
            a(2, 0) * a(3, 1) - a(3, 0) * a(2, 1),
            a(2, 0) * a(3, 2) - a(3, 0) * a(2, 2),
            a(2, 0) * a(3, 3) - a(3, 0) * a(2, 3),
            a(2, 1) * a(3, 2) - a(3, 1) * a(2, 2),
            a(2, 1) * a(3, 3) - a(3, 1) * a(2, 3),
            a(2, 2) * a(3, 3) - a(3, 2) * a(2, 3),
        ];
        (s, c)
    }
    /// Determinant of the full 4x4 matrix.
    pub fn determinant(&self) -> T {
        let (s, c) = self.minors();
        s[0] * c[5] - s[1] * c[4] + s[2] * c[3] + s[3] * c[2] - s[4] * c[1] + s[5] * c[0]
    }
    /// General inverse via the adjugate; `None` when the matrix is singular or not finite,
    /// or its inverse is not representable. Where the determinant leaves the normal range
    /// the matrix is first scaled by a power of two, as in [`Mat3::try_inverse`].
    ///
    /// # Examples
    /// ```
    /// use armillary_core::Mat4;
    /// let mut m = Mat4::<f64>::identity();
    /// for i in 0..3 {
    ///     m.m[i * 5] = 1e120; // diagonal
    /// }
    /// let r = m.try_inverse().unwrap();
    /// assert_eq!((r.get(0, 0), r.get(3, 3)), (1e-120, 1.0));
    /// ```
    #[inline]
    pub fn try_inverse(&self) -> Option<Self> {
        match self.inverse_in_range() {
            Some(r) => Some(r),
            None => self.inverse_scaled(),
        }
    }
    /// [`Mat4::try_inverse`] of a matrix whose determinant left the normal range.
    #[cold]
    #[inline(never)]
    fn inverse_scaled(&self) -> Option<Self> {
        let rows = [
            self.row(0).to_array(),
            self.row(1).to_array(),
            self.row(2).to_array(),
            self.row(3).to_array(),
        ];
        let inv = super::equilibrated_inverse(rows, |r| {
            Self::from_rows(r)
                .inverse_in_range()
                .map(|m| core::array::from_fn(|k| m.row(k).to_array()))
        })?;
        Some(Self::from_rows(inv))
    }
    /// The adjugate inverse when the determinant is a normal number, else `None`.
    #[inline]
    fn inverse_in_range(&self) -> Option<Self> {
        let (s, c) = self.minors();
        let det = s[0] * c[5] - s[1] * c[4] + s[2] * c[3] + s[3] * c[2] - s[4] * c[1] + s[5] * c[0];
        if !det.is_normal() {
            return None;
        }
        let inv = T::one() / det;
        let a = |r: usize, col: usize| self.get(r, col);
        let rows = [
            [
                a(1, 1) * c[5] - a(1, 2) * c[4] + a(1, 3) * c[3],
                -a(0, 1) * c[5] + a(0, 2) * c[4] - a(0, 3) * c[3],
                a(3, 1) * s[5] - a(3, 2) * s[4] + a(3, 3) * s[3],
                -a(2, 1) * s[5] + a(2, 2) * s[4] - a(2, 3) * s[3],
            ],
            [
                -a(1, 0) * c[5] + a(1, 2) * c[2] - a(1, 3) * c[1],
                a(0, 0) * c[5] - a(0, 2) * c[2] + a(0, 3) * c[1],
                -a(3, 0) * s[5] + a(3, 2) * s[2] - a(3, 3) * s[1],
                a(2, 0) * s[5] - a(2, 2) * s[2] + a(2, 3) * s[1],
            ],
            [
                a(1, 0) * c[4] - a(1, 1) * c[2] + a(1, 3) * c[0],
                -a(0, 0) * c[4] + a(0, 1) * c[2] - a(0, 3) * c[0],
                a(3, 0) * s[4] - a(3, 1) * s[2] + a(3, 3) * s[0],
                -a(2, 0) * s[4] + a(2, 1) * s[2] - a(2, 3) * s[0],
            ],
            [
                -a(1, 0) * c[3] + a(1, 1) * c[1] - a(1, 2) * c[0],
                a(0, 0) * c[3] - a(0, 1) * c[1] + a(0, 2) * c[0],
                -a(3, 0) * s[3] + a(3, 1) * s[1] - a(3, 2) * s[0],
                a(2, 0) * s[3] - a(2, 1) * s[1] + a(2, 2) * s[0],
            ],
        ];
        let mut out = Self::from_rows(rows);
        out.m.iter_mut().for_each(|e| *e *= inv);
        Some(out)
    }
    /// True when every element is finite.
    pub fn is_finite(&self) -> bool {
        self.m.iter().all(|e| e.is_finite())
    }
    /// Largest absolute element difference to `o`.
    pub fn max_abs_diff(&self, o: &Self) -> T {
        self.m
            .iter()
            .zip(o.m.iter())
            .fold(T::zero(), |a, (x, y)| a.max((*x - *y).abs()))
    }
}

impl<T: Real> Mul for Mat4<T> {
    type Output = Self;
    /// Matrix product `(A·B)ij = Σk A_ik B_kj`; `(A·B) v = A (B v)`: B applies first.
    fn mul(self, o: Self) -> Self {
        Self::from_cols(
            self.mul_vec4(o.col(0)),
            self.mul_vec4(o.col(1)),
            self.mul_vec4(o.col(2)),
            self.mul_vec4(o.col(3)),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_matches_spec_vector() {
        // docs/unity-semantics.md §3.7: rows [2,0,0,1],[0,3,0,2],[1,0,4,3],[0,0,0,1], det 24.
        let m = Mat4::from_rows([
            [2.0, 0.0, 0.0, 1.0],
            [0.0, 3.0, 0.0, 2.0],
            [1.0, 0.0, 4.0, 3.0],
            [0.0, 0.0, 0.0, 1.0_f64],
        ]);
        assert_eq!(m.determinant(), 24.0);
        let inv = m.try_inverse().unwrap();
        let want = Mat4::from_rows([
            [0.5, 0.0, 0.0, -0.5],
            [0.0, 1.0 / 3.0, 0.0, -2.0 / 3.0],
            [-0.125, 0.0, 0.25, -0.625],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        assert!(inv.max_abs_diff(&want) < 1e-15);
        assert!((m * inv).max_abs_diff(&Mat4::identity()) < 1e-15);
    }

    #[test]
    fn singular_has_no_inverse() {
        let mut m = Mat4::<f64>::zero();
        for (i, e) in m.m.iter_mut().enumerate() {
            *e = (i + 1) as f64;
        }
        assert_eq!(m.determinant(), 0.0);
        assert!(m.try_inverse().is_none());
    }
}
