//! Euclidean norms without spurious overflow or underflow.
//!
//! `sqrt(Σ cᵢ²)` overflows to ∞ once a component passes about 1e154 (float64; 1e19 in
//! float32) and underflows to 0 (or loses its digits in the subnormals) below about 1e-154
//! (1e-19), although the norm itself is representable. The vector and quaternion types
//! compute `Σ cᵢ²` first, as before, and only when it is outside the range where it is
//! exact to rounding ([`squares_in_range`]) take the scaled form of BLAS `nrm2` and
//! `hypot`: `s · sqrt(Σ (cᵢ/s)²)` ([`scaled_norm`]), with `s` the power of two at or below
//! `max |cᵢ|` ([`pow2_scale`]), so that the scaling itself is exact: the result is what the
//! plain formula gives in a floating-point format with an unbounded exponent. Ordinary
//! input costs one comparison more and gets the same bits as before. The matrix inverses
//! (`Mat3::try_inverse`, `Mat4::try_inverse`) scale the same way when the determinant
//! leaves the normal range.

use crate::Real;

/// Whether a sum of squares `n2` is finite and large enough that no square that matters
/// to it fell into the subnormals (`n2 > MIN_POSITIVE / ε`): its square root is then the
/// norm to rounding.
#[inline(always)]
pub(crate) fn squares_in_range<T: Real>(n2: T) -> bool {
    n2.is_finite() && n2 > T::min_positive_value() / T::EPS
}

/// The Euclidean norm of `c` given its sum of squares `n2` (computed by the caller in
/// its own order, so that ordinary inputs keep their bits): `sqrt(n2)` when
/// [`squares_in_range`], else [`scaled_norm`].
#[inline(always)]
pub(crate) fn norm_of<T: Real, const N: usize>(n2: T, c: [T; N]) -> T {
    if squares_in_range(n2) {
        n2.sqrt()
    } else {
        scaled_norm(c)
    }
}

/// The inverse of the `N`×`N` matrix of `rows` whose determinant left the normal range,
/// by `invert` (an adjugate inverse that refuses a determinant outside it) on the rows
/// equilibrated by powers of two: `D M` with `D = diag(1/sᵢ)` (exact), `M⁻¹ = (D M)⁻¹ D`,
/// column `j` of `(D M)⁻¹` divided by `s_j`. This covers a uniform scale and rows of
/// different scales (a 1e-120 scale beside the homogeneous 1). `None` for a zero or
/// non-finite row, a matrix still singular, or an inverse beyond the finite range.
pub(crate) fn equilibrated_inverse<T: Real, const N: usize>(
    rows: [[T; N]; N],
    invert: impl FnOnce([[T; N]; N]) -> Option<[[T; N]; N]>,
) -> Option<[[T; N]; N]> {
    let mut scaled = rows;
    let mut s = [T::one(); N];
    for (row, si) in scaled.iter_mut().zip(s.iter_mut()) {
        let (r, scale) = scaled_down(*row)?;
        *row = r;
        *si = scale;
    }
    let mut inv = invert(scaled)?;
    for row in inv.iter_mut() {
        for (x, sj) in row.iter_mut().zip(s) {
            *x /= sj;
        }
    }
    inv.iter().flatten().all(|x| x.is_finite()).then_some(inv)
}

/// The largest `|cᵢ|`, NaN when a component is NaN.
#[inline]
pub(crate) fn max_abs<T: Real, const N: usize>(c: [T; N]) -> T {
    let mut big = T::zero();
    for x in c {
        if x.is_nan() {
            return x;
        }
        big = big.max(x.abs());
    }
    big
}

/// The power of two `2^⌊log₂ big⌋` for a finite `big > 0`, within a factor 2 of `big`
/// either way (`log₂` may round across an integer; in the top binade, where `2^1024` would
/// overflow, the power below is taken). Dividing by it is exact.
pub(crate) fn pow2_scale<T: Real>(big: T) -> T {
    let e = big.log2().floor();
    let s = e.exp2();
    if s.is_finite() {
        s
    } else {
        (e - T::one()).exp2()
    }
}

/// `sqrt(Σ cᵢ²)` scaled by [`pow2_scale`] of the largest component: for the sums of
/// squares that [`squares_in_range`] refuses. 0 for the zero vector, ∞ or NaN when a
/// component is.
#[cold]
#[inline(never)]
pub(crate) fn scaled_norm<T: Real, const N: usize>(c: [T; N]) -> T {
    let big = max_abs(c);
    if big == T::zero() || !big.is_finite() {
        return big;
    }
    let s = pow2_scale(big);
    let mut sum = T::zero();
    for x in c {
        let y = x / s;
        sum += y * y;
    }
    s * sum.sqrt()
}

/// `c / s` with `s` the [`pow2_scale`] of `max |cᵢ|` (every component then below 4 in
/// magnitude, the largest at least 1), and `s`; `None` when `c` is zero or not finite: the
/// rescaling behind the extreme-magnitude paths of `Quat::try_inverse`, `try_normalize`
/// and `to_rotation_mat3`, and of the matrix inverses.
#[cold]
#[inline(never)]
pub(crate) fn scaled_down<T: Real, const N: usize>(c: [T; N]) -> Option<([T; N], T)> {
    let big = max_abs(c);
    if big == T::zero() || !big.is_finite() {
        return None;
    }
    let s = pow2_scale(big);
    Some((c.map(|x| x / s), s))
}

#[cfg(test)]
mod tests {
    use crate::{Mat3, Quat, Vec3};

    /// Deterministic test values in [−1, 1) (a linear congruential generator).
    fn values(n: usize) -> Vec<f64> {
        let mut s = 0x2545_f491_4f6c_dd1d_u64;
        (0..n)
            .map(|_| {
                s = s.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
                (s >> 11) as f64 / (1u64 << 52) as f64 - 1.0
            })
            .collect()
    }

    /// Scaling by a power of two far outside the plain formula's range gives the plain
    /// formula's bits, scaled: the norm, normalisation, rotation matrix and inverse of
    /// `2^k q` are those of `q` times `2^k`, `1`, `1` and `2^−k` (k = ±600; f32: ±80).
    #[test]
    fn extreme_magnitudes_scale_exactly() {
        let v = values(4 * 200);
        for c in v.chunks(4) {
            let q = Quat::new(c[0], c[1], c[2], c[3]);
            for k in [-600, 600] {
                let s = 2f64.powi(k);
                let big = q * s;
                assert_eq!(big.norm(), q.norm() * s);
                assert_eq!(big.try_normalize(), q.try_normalize());
                assert_eq!(big.to_rotation_mat3(), q.to_rotation_mat3());
                let (r, rb) = (q.try_inverse().unwrap(), big.try_inverse().unwrap());
                assert_eq!(rb, r * (1.0 / s));
                let u = Vec3::new(c[0], c[1], c[2]);
                assert_eq!((u * s).length(), u.length() * s);
            }
            let q32 = Quat::new(c[0] as f32, c[1] as f32, c[2] as f32, c[3] as f32);
            for k in [-80, 80] {
                let s = 2f32.powi(k);
                assert_eq!((q32 * s).norm(), q32.norm() * s);
                assert_eq!((q32 * s).try_normalize(), q32.try_normalize());
                assert_eq!((q32 * s).to_rotation_mat3(), q32.to_rotation_mat3());
            }
        }
    }

    #[test]
    fn matrix_inverse_at_extreme_scales() {
        let v = values(9 * 100);
        for c in v.chunks(9) {
            let m = Mat3 {
                m: c.try_into().unwrap(),
            };
            let Some(r) = m.try_inverse() else { continue };
            for k in [-400, 400] {
                let s = 2f64.powi(k);
                let big = Mat3 {
                    m: m.m.map(|e| e * s),
                };
                let rb = big.try_inverse().unwrap();
                let want = r.m.map(|e| e / s);
                for (a, b) in rb.m.iter().zip(want) {
                    assert!(
                        (a - b).abs() <= 1e-12 * b.abs().max(r.max_abs() / s),
                        "{a} {b}"
                    );
                }
            }
        }
        // still singular after scaling: no inverse
        let singular =
            Mat3::from_rows([[1e200, 2e200, 0.0], [2e200, 4e200, 0.0], [0.0, 0.0, 1e200]]);
        assert!(singular.try_inverse().is_none());
    }

    /// The top binade (`log₂` rounds to 1024 there), a quaternion whose inverse is
    /// subnormal, and a matrix whose rows have different scales.
    #[test]
    fn edges_of_the_range() {
        let max = f64::MAX;
        assert_eq!(Vec3::new(max, 0.0, 0.0).length(), max);
        assert_eq!(
            Quat::new(max, 0.0, 0.0, 0.0).try_normalize(),
            Some(Quat::new(1.0, 0.0, 0.0, 0.0))
        );
        assert_eq!(Vec3::new(f32::MAX, 0.0, 0.0).length(), f32::MAX);
        let q = Quat::new(1e308, 1e308, 0.0, 0.0_f64);
        let r = q.try_inverse().unwrap();
        assert!(((r.x / -5e-309) - 1.0).abs() < 1e-3, "{r:?}"); // subnormal: few digits
        let m = Mat3::from_rows([[1e-120, 0.0, 0.0], [0.0, 1e-120, 0.0], [0.0, 0.0, 1.0_f64]]);
        let inv = m.try_inverse().unwrap();
        assert_eq!((inv.get(0, 0), inv.get(2, 2)), (1e120, 1.0));
    }

    #[test]
    fn zero_and_non_finite() {
        assert_eq!(Vec3::new(0.0, 0.0, 0.0_f64).length(), 0.0);
        assert_eq!(Vec3::new(f64::INFINITY, 0.0, 0.0).length(), f64::INFINITY);
        assert!(Vec3::new(f64::NAN, 1e300, 0.0).length().is_nan());
        assert!(Quat::new(0.0, 0.0, 0.0, 0.0_f64).try_normalize().is_none());
        assert!(Quat::new(f64::INFINITY, 0.0, 0.0, 1.0)
            .try_normalize()
            .is_none());
        assert!(Quat::new(0.0, 0.0, 0.0, 0.0_f64)
            .to_rotation_mat3()
            .is_none());
        // an inverse beyond the largest float is refused, not infinite
        assert!(Quat::new(0.0, 0.0, 0.0, 1e-320_f64).try_inverse().is_none());
    }
}
