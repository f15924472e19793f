//! Sine and cosine written as plain arithmetic, so that batch loops over them vectorise.
//!
//! `f64::sin_cos` is a call into the C library, one number at a time; a loop that calls it
//! cannot use vector instructions. [`sin_cos_reduced`] is branch-free arithmetic (multiply,
//! add, compare, select) and vectorises; [`sin_cos`] is the function the rest of the crate
//! calls: it is [`sin_cos_reduced`] for `|x| ≤ `[`reduced_limit`] and the C library's
//! beyond. A batch kernel may therefore call [`sin_cos_reduced`] for rows inside the limit
//! and get the same bits as the scalar API.
//!
//! Method (textbook, e.g. J.-M. Muller, "Elementary Functions", 3rd ed., ch. 11 for the
//! reduction and ch. 3 for the polynomials):
//! 1. Reduction: `k = round(x · 2/π)` (by adding and subtracting `1.5 · 2^p`, which rounds
//!    to nearest without a branch or a rounding instruction), then `r = x − k·π/2` with π/2
//!    split into three parts (Cody and Waite): the first two have trailing zero bits, so that
//!    `k · part` is exact for `|k|` below the limit. `|r| ≤ π/4` (slightly more when
//!    `x · 2/π` rounds across a half), with about 119 (f64) or 48 (f32) bits of π/2.
//!    The reduced argument is carried as `hi + lo` (its rounding error and the third part),
//!    folded in by the first-order terms `lo·cos`, `−lo·sin`.
//! 2. Taylor polynomials in `r²` (Horner), long enough that the truncation error on
//!    `|r| ≤ π/4` is below a tenth of an ulp: `sin` to `r^17` and `cos` to `r^16` in f64,
//!    `sin` to `r^9` and `cos` to `r^10` in f32. The coefficients are the exact `±1/n!`.
//! 3. The quadrant `k mod 4` picks `(±sin r, ±cos r)` or `(±cos r, ∓sin r)` by selects.
//!
//! Accuracy: within 1 ulp of the C library's (correctly rounded) result on 400 000 f64
//! arguments over the whole reduced range and at the multiples of π/2, and of the rounded
//! f64 result in f32 (`tests` below); the conversions built on it are measured against
//! mpmath by `scripts/accuracy.py` (`docs/accuracy.md`).

use crate::Real;

/// Largest `|x|` for which [`sin_cos_reduced`] is valid: `10⁶` in f64, `3000` in f32 (so
/// that `|k| < 2²⁰`, resp. `2¹¹`, and `k` times the first two parts of π/2 is exact).
///
/// # Examples
/// ```
/// use armillary_core::trig::reduced_limit;
/// assert_eq!(reduced_limit::<f64>(), 1e6);
/// assert_eq!(reduced_limit::<f32>(), 3000.0);
/// ```
#[inline(always)]
#[must_use]
pub fn reduced_limit<T: Real>() -> T {
    if is_single::<T>() {
        T::lit(3000.0)
    } else {
        T::lit(1e6)
    }
}

/// `(sin x, cos x)` for `|x| ≤ `[`reduced_limit`], without branches (see the module
/// documentation). Outside the limit the result is meaningless; NaN gives NaN.
///
/// # Examples
/// ```
/// use armillary_core::trig::sin_cos_reduced;
/// let (s, c) = sin_cos_reduced(std::f64::consts::FRAC_PI_6);
/// assert!((s - 0.5).abs() <= 1.2e-16 && (c - 0.75_f64.sqrt()).abs() <= 1.2e-16);
/// ```
#[inline(always)]
pub fn sin_cos_reduced<T: Real>(x: T) -> (T, T) {
    // π/2 = P1 + P2 + P3 (P1, P2 with 33 bits in f64, 13 and 12 bits in f32), and 1.5·2^p.
    let (p1, p2, p3, magic) = if is_single::<T>() {
        (
            T::lit(1.570_800_781_25),
            T::lit(-4.453_584_551_811_218e-6),
            T::lit(-8.705_515_752_716_053e-10),
            T::lit(12_582_912.0),
        )
    } else {
        (
            T::lit(1.570_796_326_734_125_6),
            T::lit(6.077_100_506_303_966e-11),
            T::lit(2.022_266_248_795_950_6e-21),
            T::lit(6_755_399_441_055_744.0),
        )
    };
    let k = (x * T::lit(core::f64::consts::FRAC_2_PI) + magic) - magic;
    // r = hi + lo: `t` and `w` are exact, `hi` is t − w rounded and `(t − hi) − w` its
    // rounding error, exactly (|t| ≥ |w|); the third part only enters `lo`.
    let t = x - k * p1;
    let w = k * p2;
    let hi = t - w;
    let lo = ((t - hi) - w) - k * p3;
    let z = hi * hi;
    let (ps, pc) = if is_single::<T>() {
        (horner(z, &SIN_COEFFS[..4]), horner(z, &COS_COEFFS[..5]))
    } else {
        (horner(z, &SIN_COEFFS), horner(z, &COS_COEFFS))
    };
    // sin(hi + lo) ≈ sin hi + lo cos hi, cos(hi + lo) ≈ cos hi − lo sin hi: `lo` (the
    // rounding of hi, and k times the third part of π/2) reaches 1e-15 at the limit.
    let (s_tail, c_tail) = (hi * (z * ps), z * pc);
    let s = hi + (s_tail + lo * (T::one() + c_tail));
    let s = if hi == T::zero() { hi } else { s }; // sin(±0) = ±0
    let c = T::one() + (c_tail - lo * (hi + s_tail));
    // Quadrant q = k − 4·round(k/4) ∈ {−2, −1, 0, 1, 2} (ties of k/4 round to even).
    let q = k - T::lit(4.0) * ((k * T::lit(0.25) + magic) - magic);
    let one = T::one();
    let half_turn = q.abs() == T::lit(2.0);
    let (s1, c1) = if q.abs() == one { (c, s) } else { (s, c) };
    let sin = if half_turn || q == -one { -s1 } else { s1 };
    let cos = if half_turn || q == one { -c1 } else { c1 };
    (sin, cos)
}

/// `(sin x, cos x)` for every `x`: [`sin_cos_reduced`] within [`reduced_limit`], the C
/// library's beyond (and for NaN and ±∞, which give NaN).
///
/// # Examples
/// ```
/// use armillary_core::trig::sin_cos;
/// assert_eq!(sin_cos(0.0_f64), (0.0, 1.0));
/// let (s, c) = sin_cos(1e9_f64);
/// assert_eq!((s, c), 1e9_f64.sin_cos());
/// ```
#[inline(always)]
pub fn sin_cos<T: Real>(x: T) -> (T, T) {
    if x.abs() <= reduced_limit::<T>() {
        sin_cos_reduced(x)
    } else {
        x.sin_cos()
    }
}

/// [`sin_cos_reduced`] when `REDUCED`, else [`sin_cos`]: lets a formula be written once
/// for the scalar API and for the batch kernels' branch-free form.
///
/// # Examples
/// ```
/// use armillary_core::trig::{sin_cos, sin_cos_by};
/// assert_eq!(sin_cos_by::<f64, true>(0.5), sin_cos(0.5));
/// assert_eq!(sin_cos_by::<f64, false>(2e7), sin_cos(2e7));
/// ```
#[inline(always)]
pub fn sin_cos_by<T: Real, const REDUCED: bool>(x: T) -> (T, T) {
    if REDUCED {
        sin_cos_reduced(x)
    } else {
        sin_cos(x)
    }
}

/// `sin x` (as [`sin_cos`]).
///
/// # Examples
/// ```
/// assert_eq!(armillary_core::trig::sin(0.0_f32), 0.0);
/// ```
#[inline(always)]
pub fn sin<T: Real>(x: T) -> T {
    sin_cos(x).0
}

/// `atan2(y, x)` for `y, x ≥ 0` (not both 0), in `[0, π/2]`, without branches.
///
/// Method: `z = min/max ∈ [0, 1]`; `atan z = c + atan((z − tan c)/(1 + z tan c))` with the
/// centre `c = kπ/16 ≤ atan z`, so that the reduced argument is in `[0, tan(π/16) ≈ 0.199]`
/// (no cancellation in the sum); Taylor series there (to `u^23` in f64,
/// `u^11` in f32, truncation below a hundredth of an ulp); `π/2 − atan z` when `y > x`.
/// `c` and `π/2` are added as `hi + lo` pairs, and so is the rounding error of `z`: with
/// `z·b = p + e` exactly (Dekker's product of Veltkamp's halves; Dekker 1971, "A
/// floating-point technique for extending the available precision"), `y/x = z + δ` with
/// `δ = ((a − p) − e)/b`, and `atan(z + δ) ≈ atan z + δ/(1 + z²)`. (Without it the half ulp
/// of `z` was up to 1.6 ulps of a result just below 0.5.) Within 1 ulp of the C library's
/// `atan2` in the tests; `atan2_pos(0, 0)` is NaN.
///
/// # Examples
/// ```
/// use armillary_core::trig::atan2_pos;
/// assert_eq!(atan2_pos(0.0_f64, 2.0), 0.0);
/// assert!((atan2_pos(1.0_f64, 1.0) - std::f64::consts::FRAC_PI_4).abs() <= 1.2e-16);
/// assert!((atan2_pos(3.0_f64, 0.0) - std::f64::consts::FRAC_PI_2).abs() <= 2.3e-16);
/// ```
#[inline(always)]
pub fn atan2_pos<T: Real>(y: T, x: T) -> T {
    let (hi, lo) = atan2_pos_parts::<T, true>(y, x);
    hi + lo
}

/// [`atan2_pos`] without carrying the rounding of `y/x`: within 2 ulps of the C library
/// (the half ulp of the ratio is up to 1.6 ulps of a result just below 0.5), and about a
/// third cheaper. For interpolation, where the angle only enters the weights
/// `sin(tθ)/sin θ` and an ulp of it is lost in their own rounding.
///
/// # Examples
/// ```
/// use armillary_core::trig::{atan2_pos, atan2_pos_coarse};
/// let (a, b) = (atan2_pos(0.3_f64, 0.7), atan2_pos_coarse(0.3_f64, 0.7));
/// assert!((a - b).abs() <= 2.0 * f64::EPSILON * a);
/// ```
#[inline(always)]
pub fn atan2_pos_coarse<T: Real>(y: T, x: T) -> T {
    atan2_pos_parts::<T, false>(y, x).0
}

/// [`atan2_pos`] as an unevaluated sum `hi + lo` (so that [`atan2`] can subtract it from π
/// without a second rounding of the angle); with `CARRY` false, [`atan2_pos_coarse`] (and
/// `lo = 0`).
#[inline(always)]
fn atan2_pos_parts<T: Real, const CARRY: bool>(y: T, x: T) -> (T, T) {
    let swap = y > x;
    let (a, b) = if swap { (x, y) } else { (y, x) };
    let z = a / b;
    let corr = if CARRY {
        ratio_rounding(a, b, z)
    } else {
        T::zero()
    };
    // The centre c = k π/16 below atan z (k = how many of tan(π/16), tan(π/8), tan(3π/16)
    // z exceeds): the reduced u is in [0, tan(π/16)] and adds to c without cancellation.
    let (t1, t2, t3) = (
        T::lit(0.198_912_367_379_658),
        T::lit(0.414_213_562_373_095_03),
        T::lit(0.668_178_637_919_298_9),
    );
    let c1 = (
        T::lit(0.196_349_540_849_362_07),
        lo::<T>(7.654_042_494_670_958e-18, -5.463_923_750_232_803e-9),
    );
    let c2 = (
        T::lit(core::f64::consts::FRAC_PI_8),
        lo::<T>(1.530_808_498_934_191_5e-17, -1.092_784_707_168_448_2e-8),
    );
    let c3 = (
        T::lit(0.589_048_622_548_086_2),
        lo::<T>(2.296_212_748_401_287e-17, -1.490_610_056_850_754_4e-9),
    );
    let (pi2, pi2_lo) = (
        T::lit(core::f64::consts::FRAC_PI_2),
        lo::<T>(6.123_233_995_736_766e-17, -4.371_138_828_673_793e-8),
    );
    let zero = T::zero();
    let (t, (c, c_lo)) = if z > t3 {
        (t3, c3)
    } else if z > t2 {
        (t2, c2)
    } else if z > t1 {
        (t1, c1)
    } else {
        (zero, (zero, zero))
    };
    let u = (z - t) / (T::one() + z * t);
    let w = u * u;
    let p = if is_single::<T>() {
        horner(w, &ATAN_COEFFS[..5])
    } else {
        horner(w, &ATAN_COEFFS)
    };
    if !CARRY {
        let r = c + (u + (u * (w * p) + c_lo));
        return (if swap { (pi2 - r) + pi2_lo } else { r }, T::zero());
    }
    let (s1, e1) = two_sum(u, u * (w * p) + (c_lo + corr));
    let (hi, e2) = two_sum(c, s1);
    let lo = e1 + e2;
    if swap {
        let (h, e3) = two_sum(pi2, -hi);
        two_sum(h, e3 + (pi2_lo - lo))
    } else {
        (hi, lo)
    }
}

/// The rounding of `z = a/b` as it enters `atan z`: `δ/(1 + z²)` with `a/b = z + δ`.
#[inline(always)]
fn ratio_rounding<T: Real>(a: T, b: T, z: T) -> T {
    let (zh, zl) = split(z);
    let (bh, bl) = split(b);
    let p0 = z * b;
    let e = ((zh * bh - p0) + zh * bl + zl * bh) + zl * bl;
    // δ/(1 + z²) with δ = r/b, r = (a − p0) − e (a − p0 is exact: p0 is a to an ulp), as
    // one division (the correction needs only a few correct bits)
    let corr = ((a - p0) - e) / (b + b * (z * z));
    // (a product too large to split gives a NaN or ∞ correction: left out)
    if corr.is_finite() {
        corr
    } else {
        T::zero()
    }
}

/// Knuth's two-sum: `s + e = a + b` exactly, `s` the rounded sum.
#[inline(always)]
fn two_sum<T: Real>(a: T, b: T) -> (T, T) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `atan2(y, x)` in all four quadrants, without branches, for finite `y` and `x`: as the
/// C library's on every finite input, signed zeros included (`atan2(±0, +0) = ±0`,
/// `atan2(±0, −0) = ±π`), within 1 ulp of it (tested); NaN in gives NaN out. (Infinite
/// inputs give NaN, not the C library's multiples of π/4.)
///
/// Method: `a = atan2_pos(|y|, |x|)` (with `0/0` read as `0/1`) kept as `hi + lo`; `π − a`
/// (as `(π_hi − hi) + (π_lo − lo)`, the first difference exact by two-sum) when `x` is
/// negative or `−0`; the sign of `y`.
///
/// # Examples
/// ```
/// use armillary_core::trig::atan2;
/// assert_eq!(atan2(-0.0_f64, 1.0).to_bits(), (-0.0_f64).to_bits());
/// assert_eq!(atan2(0.0_f64, -0.0), std::f64::consts::PI);
/// assert!((atan2(-1.0_f64, -1.0) + 0.75 * std::f64::consts::PI).abs() <= 4.5e-16);
/// ```
#[inline(always)]
pub fn atan2<T: Real>(y: T, x: T) -> T {
    let (ay, ax) = (y.abs(), x.abs());
    let both_zero = ay == T::zero() && ax == T::zero();
    let (a_hi, a_lo) = atan2_pos_parts::<T, true>(ay, if both_zero { T::one() } else { ax });
    let (pi, pi_lo) = (
        T::lit(core::f64::consts::PI),
        lo::<T>(1.224_646_799_147_353_2e-16, -8.742_278_000_372_485e-8),
    );
    let r = if x.is_sign_negative() {
        let (s, e) = two_sum(pi, -a_hi);
        s + (e + (pi_lo - a_lo))
    } else {
        a_hi + a_lo
    };
    if y.is_sign_negative() {
        -r
    } else {
        r
    }
}

/// Veltkamp's split of `x` into `hi + lo`, each of half the significand's bits, so that
/// products of halves are exact (splitter `2^27 + 1` in f64, `2^12 + 1` in f32).
#[inline(always)]
fn split<T: Real>(x: T) -> (T, T) {
    let c = T::lit(if is_single::<T>() {
        4097.0
    } else {
        134_217_729.0
    });
    let t = c * x;
    let hi = t - (t - x);
    (hi, x - hi)
}

/// The low part of a constant split as `hi + lo`, for f64 or for f32 (whose `hi` is the
/// constant rounded to f32, so its `lo` differs).
#[inline(always)]
fn lo<T: Real>(lo64: f64, lo32: f64) -> T {
    if is_single::<T>() {
        T::lit(lo32)
    } else {
        T::lit(lo64)
    }
}

/// `atan u = u + u·w·(−1/3 + w/5 − …)` with `w = u²`: the coefficients `(−1)^j/(2j + 1)`.
const ATAN_COEFFS: [f64; 11] = [
    -1.0 / 3.0,
    1.0 / 5.0,
    -1.0 / 7.0,
    1.0 / 9.0,
    -1.0 / 11.0,
    1.0 / 13.0,
    -1.0 / 15.0,
    1.0 / 17.0,
    -1.0 / 19.0,
    1.0 / 21.0,
    -1.0 / 23.0,
];

/// Whether `T` is `f32` (a constant after monomorphisation).
#[inline(always)]
pub(crate) fn is_single<T: Real>() -> bool {
    T::EPS > T::lit(1e-10)
}

/// `1/3!, 1/5!, …, 1/17!` with alternating signs: `sin r = r + r·z·(−1/3! + z/5! − …)`.
const SIN_COEFFS: [f64; 8] = [
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5040.0,
    1.0 / 362_880.0,
    -1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
    -1.0 / 1_307_674_368_000.0,
    1.0 / 355_687_428_096_000.0,
];

/// `−1/2!, 1/4!, …, 1/16!`: `cos r = 1 + z·(−1/2! + z/4! − …)`.
const COS_COEFFS: [f64; 8] = [
    -0.5,
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40_320.0,
    -1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 20_922_789_888_000.0,
];

/// Horner evaluation of `Σ c_i z^i` (highest coefficient last in `c`).
#[inline(always)]
fn horner<T: Real>(z: T, c: &[f64]) -> T {
    let mut p = T::lit(c[c.len() - 1]);
    for &ci in c[..c.len() - 1].iter().rev() {
        p = p * z + T::lit(ci);
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in ulps between two values (as ordered integers).
    fn ulps64(a: f64, b: f64) -> u64 {
        let key = |x: f64| {
            let i = x.to_bits() as i64;
            if i < 0 {
                i64::MIN - i
            } else {
                i
            }
        };
        key(a).abs_diff(key(b))
    }

    fn ulps32(a: f32, b: f32) -> u32 {
        let key = |x: f32| {
            let i = x.to_bits() as i32;
            if i < 0 {
                i32::MIN - i
            } else {
                i
            }
        };
        key(a).abs_diff(key(b))
    }

    /// Deterministic values covering the range densely near 0 and coarsely far out.
    fn samples(limit: f64, n: usize) -> Vec<f64> {
        let mut s = 0x9e37_79b9_7f4a_7c15_u64;
        let mut out = Vec::with_capacity(n);
        for i in 0..n {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let u = (s >> 11) as f64 / (1u64 << 53) as f64; // [0, 1)
            let mag = if i % 2 == 0 {
                u * 8.0 // the range that rotations use
            } else {
                limit.powf(u) // log-uniform up to the limit
            };
            out.push(if i % 3 == 0 { -mag } else { mag });
        }
        out
    }

    #[test]
    fn f64_within_one_ulp_of_the_c_library() {
        let mut worst = 0;
        for x in samples(1e6, 400_000) {
            let (s, c) = sin_cos_reduced(x);
            let (es, ec) = x.sin_cos();
            worst = worst.max(ulps64(s, es)).max(ulps64(c, ec));
        }
        // glibc's sin/cos are correctly rounded in practice; ours is within 1 ulp of them.
        assert!(worst <= 1, "worst {worst} ulps");
    }

    #[test]
    fn f32_within_one_ulp_of_the_f64_result_rounded() {
        let mut worst = 0;
        for x in samples(3000.0, 200_000) {
            let x32 = x as f32;
            let (s, c) = sin_cos_reduced(x32);
            let (es, ec) = (x32 as f64).sin_cos();
            worst = worst.max(ulps32(s, es as f32)).max(ulps32(c, ec as f32));
        }
        assert!(worst <= 1, "worst {worst} ulps");
    }

    #[test]
    fn multiples_of_half_pi_and_signed_zero() {
        for k in -2000..2000 {
            let x = k as f64 * core::f64::consts::FRAC_PI_2;
            let (s, c) = sin_cos_reduced(x);
            let (es, ec) = x.sin_cos();
            assert!(
                (s - es).abs() <= 1e-16 * (1.0 + x.abs())
                    && (c - ec).abs() <= 1e-16 * (1.0 + x.abs())
            );
        }
        let (s, c) = sin_cos_reduced(-0.0_f64);
        assert!(s == 0.0 && s.is_sign_negative() && c == 1.0);
        assert!(sin_cos_reduced(f64::NAN).0.is_nan());
        assert!(sin_cos(f64::INFINITY).1.is_nan());
    }

    /// Worst ulps of an atan2 (f64 and f32 forms) against the C library's (f32: the f64
    /// result rounded) over consecutive pairs of `samples`, made non-negative when `abs`.
    fn worst_atan2_ulps(
        abs: bool,
        f64_form: impl Fn(f64, f64) -> f64,
        f32_form: impl Fn(f32, f32) -> f32,
    ) -> (u64, u32) {
        let (mut worst, mut worst32) = (0, 0);
        for w in samples(1e3, 100_000).windows(2) {
            let (y, x) = if abs {
                (w[0].abs(), w[1].abs())
            } else {
                (w[0], w[1])
            };
            worst = worst.max(ulps64(f64_form(y, x), y.atan2(x)));
            let (y32, x32) = (y as f32, x as f32);
            let e = (y32 as f64).atan2(x32 as f64) as f32;
            worst32 = worst32.max(ulps32(f32_form(y32, x32), e));
        }
        (worst, worst32)
    }

    #[test]
    fn atan2_pos_within_one_ulp_of_the_c_library() {
        let (mut worst, worst32) = worst_atan2_ulps(true, atan2_pos, atan2_pos);
        for (y, x) in [
            (0.0, 1.0),
            (1.0, 0.0),
            (1.0, 1.0),
            (1e-300, 1.0),
            (1.0, 1e-300),
            (0.2, 1.0),
        ] {
            worst = worst.max(ulps64(atan2_pos(y, x), f64::atan2(y, x)));
        }
        assert!(worst <= 1 && worst32 <= 1, "worst {worst} / {worst32} ulps");
        assert!(atan2_pos(0.0_f64, 0.0).is_nan());
        // the coarse form: within 2 ulps, and sometimes not within 1 (the carry matters)
        let (coarse, coarse32) = worst_atan2_ulps(true, atan2_pos_coarse, atan2_pos_coarse);
        assert!(
            coarse == 2 && coarse32 <= 2,
            "coarse {coarse} / {coarse32} ulps"
        );
    }

    #[test]
    fn atan2_within_one_ulp_of_the_c_library_in_every_quadrant() {
        let (worst, worst32) = worst_atan2_ulps(false, atan2, atan2);
        assert!(worst <= 1 && worst32 <= 1, "worst {worst} / {worst32} ulps");
        // Signed zeros and the axes, exactly as the C library.
        let specials = [0.0, -0.0, 1.0, -1.0, 1e-300, -1e-300, 2.5, -2.5];
        for y in specials {
            for x in specials {
                let (ours, c) = (atan2(y, x), f64::atan2(y, x));
                assert!(ulps64(ours, c) <= 1, "atan2({y}, {x}) = {ours}, C {c}");
                assert_eq!(ours.is_sign_negative(), c.is_sign_negative(), "{y} {x}");
            }
        }
        assert!(atan2(f64::NAN, 1.0).is_nan() && atan2(1.0, f64::NAN).is_nan());
    }

    #[test]
    fn beyond_the_limit_is_the_c_library() {
        for x in [1e6 + 1.0, -3e7, 1e300_f64] {
            assert_eq!(sin_cos(x), x.sin_cos());
        }
        assert_eq!(sin_cos(3001.0_f32), 3001.0_f32.sin_cos());
    }
}
