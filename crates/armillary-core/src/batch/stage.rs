//! Reading rows into columns: a block of input rows (array of structs, `K` numbers a row)
//! copied column by column into a buffer (`cols[c][k]` = number `c` of row `k`), so that a
//! kernel's loop over the block reads each number of many rows with one vector load.
//!
//! Without this the compiler must de-interleave rows into vector lanes with shuffles, and for
//! rows of 9 numbers (3x3 matrices) it does not vectorise at all: LLVM's interleave groups
//! stop at 8 members, so matrix → quat ran one row at a time (`docs/performance.md`). Only
//! where the numbers are read changes here, never a value.

use core::any::TypeId;

use super::map::BLOCK;
use super::simd::Isa;
use crate::Real;

/// The widest row that can be staged (a 3x3 matrix).
pub(crate) const MAX_COLS: usize = 9;

/// One block of staged rows, column by column, on a cache line of its own (its columns are
/// read back by whole vectors; a vector split over two lines is slower to load).
#[repr(align(64))]
pub(crate) struct Columns<T>(pub [[T; BLOCK]; MAX_COLS]);

impl<T: Real> Columns<T> {
    /// A zeroed buffer.
    #[inline(always)]
    pub(crate) fn new() -> Self {
        Self([[T::zero(); BLOCK]; MAX_COLS])
    }
}

/// Copies the rows of `src` (`rows · K` numbers, `rows ≤ BLOCK`, `K ≤ MAX_COLS`) into
/// `cols`, column `c` of row `k` to `cols[c][k]`: with AVX, rows of 9 f64 four at a time and
/// rows of 4 f32 eight at a time through in-register transposes, the rest one number at a
/// time.
#[inline(always)]
pub(crate) fn columns<S: Isa, T: Real, const K: usize>(src: &[T], cols: &mut Columns<T>) {
    debug_assert!(K <= MAX_COLS && src.len() <= BLOCK * K && src.len().is_multiple_of(K));
    // (`min`: tells the compiler that k < BLOCK, so the stores need no bounds check.)
    let rows = (src.len() / K).min(BLOCK);
    #[cfg(target_arch = "x86_64")]
    let done = if S::AVX && K == 9 && TypeId::of::<T>() == TypeId::of::<f64>() {
        let tiled = rows / 4 * 4;
        // SAFETY: T is f64 (the casts are identities); S::AVX means this code is compiled
        // inside `simd`'s AVX2 or AVX-512 wrapper, run only on CPUs that have AVX; the tiles
        // read rows 0 .. tiled of `src` and write columns 0 .. 9 of rows 0 .. tiled ≤ BLOCK.
        unsafe {
            x86::rows9_f64(
                src.as_ptr().cast::<f64>(),
                tiled,
                &mut *(cols as *mut Columns<T>).cast::<Columns<f64>>(),
            )
        };
        tiled
    } else if S::AVX && K == 4 && TypeId::of::<T>() == TypeId::of::<f32>() {
        let tiled = rows / 8 * 8;
        // SAFETY: as above, for rows of 4 f32.
        unsafe {
            x86::rows4_f32(
                src.as_ptr().cast::<f32>(),
                tiled,
                &mut *(cols as *mut Columns<T>).cast::<Columns<f32>>(),
            )
        };
        tiled
    } else {
        0
    };
    #[cfg(not(target_arch = "x86_64"))]
    let done = 0;
    for k in done..rows {
        for c in 0..K {
            // SAFETY: k < rows ≤ BLOCK, c < K ≤ MAX_COLS, k · K + c < rows · K ≤ src.len().
            unsafe {
                *cols.0.get_unchecked_mut(c).get_unchecked_mut(k) = *src.get_unchecked(k * K + c)
            };
        }
    }
}

/// Row `k` of a block staged by [`columns`].
///
/// # Safety
/// `k < BLOCK` and `K ≤ MAX_COLS`.
#[inline(always)]
pub(crate) unsafe fn row<T: Real, const K: usize>(cols: &Columns<T>, k: usize) -> [T; K] {
    debug_assert!(k < BLOCK && K <= MAX_COLS);
    // SAFETY: the caller's bounds.
    core::array::from_fn(|c| unsafe { *cols.0.get_unchecked(c).get_unchecked(k) })
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::Columns;
    use core::arch::x86_64::*;

    /// Rows `0 .. rows` (a multiple of 4) of 9 f64 each: columns 0..4 and 4..8 of every four
    /// rows as two 4 × 4 transposes (unpack, then 128-bit lane pairs; Intel's optimisation
    /// manual, "matrix transposition"), column 8 one number at a time.
    ///
    /// # Safety
    /// AVX must be available; `src` must hold `rows · 9` numbers, `rows ≤ BLOCK`.
    #[inline]
    #[target_feature(enable = "avx")]
    pub(super) unsafe fn rows9_f64(src: *const f64, rows: usize, cols: &mut Columns<f64>) {
        for j in (0..rows).step_by(4) {
            // SAFETY (loads and stores): rows j .. j + 4 ≤ rows of `src`, columns < 9, each
            // load 4 numbers from column 0 or 4 of a row; j + 4 ≤ BLOCK.
            let p = unsafe { src.add(9 * j) };
            for g in [0, 4] {
                let a: [__m256d; 4] =
                    core::array::from_fn(|r| unsafe { _mm256_loadu_pd(p.add(9 * r + g)) });
                let t0 = _mm256_unpacklo_pd(a[0], a[1]); // columns 0 | 2 of rows 0 1
                let t1 = _mm256_unpackhi_pd(a[0], a[1]); // columns 1 | 3
                let t2 = _mm256_unpacklo_pd(a[2], a[3]); // the same, rows 2 3
                let t3 = _mm256_unpackhi_pd(a[2], a[3]);
                let c = [
                    _mm256_permute2f128_pd::<0x20>(t0, t2),
                    _mm256_permute2f128_pd::<0x20>(t1, t3),
                    _mm256_permute2f128_pd::<0x31>(t0, t2),
                    _mm256_permute2f128_pd::<0x31>(t1, t3),
                ];
                for (i, c) in c.into_iter().enumerate() {
                    unsafe { _mm256_storeu_pd(cols.0[g + i].as_mut_ptr().add(j), c) };
                }
            }
            for r in 0..4 {
                unsafe { *cols.0[8].get_unchecked_mut(j + r) = *p.add(9 * r + 8) };
            }
        }
    }

    /// Rows `0 .. rows` (a multiple of 8) of 4 f32 each: every eight rows as two 4 × 4
    /// transposes side by side in the 128-bit lanes (rows 0..4 in the low lanes, 4..8 in the
    /// high ones), as `_MM_TRANSPOSE4_PS`.
    ///
    /// # Safety
    /// AVX must be available; `src` must hold `rows · 4` numbers, `rows ≤ BLOCK`.
    #[inline]
    #[target_feature(enable = "avx")]
    pub(super) unsafe fn rows4_f32(src: *const f32, rows: usize, cols: &mut Columns<f32>) {
        for j in (0..rows).step_by(8) {
            // SAFETY (loads and stores): rows j .. j + 8 ≤ rows of `src`; j + 8 ≤ BLOCK.
            let p = unsafe { src.add(4 * j) };
            let b: [__m256; 4] = core::array::from_fn(|r| unsafe {
                _mm256_insertf128_ps::<1>(
                    _mm256_castps128_ps256(_mm_loadu_ps(p.add(4 * r))),
                    _mm_loadu_ps(p.add(4 * (r + 4))),
                )
            }); // b[r]: rows r | r + 4
            let t0 = _mm256_unpacklo_ps(b[0], b[1]); // x0 x1 y0 y1 | x4 x5 y4 y5
            let t1 = _mm256_unpackhi_ps(b[0], b[1]); // z0 z1 w0 w1 | z4 z5 w4 w5
            let t2 = _mm256_unpacklo_ps(b[2], b[3]); // x2 x3 y2 y3 | x6 x7 y6 y7
            let t3 = _mm256_unpackhi_ps(b[2], b[3]); // z2 z3 w2 w3 | z6 z7 w6 w7
            let c = [
                _mm256_shuffle_ps::<0x44>(t0, t2), // x0 x1 x2 x3 | x4 x5 x6 x7
                _mm256_shuffle_ps::<0xEE>(t0, t2), // y
                _mm256_shuffle_ps::<0x44>(t1, t3), // z
                _mm256_shuffle_ps::<0xEE>(t1, t3), // w
            ];
            for (i, c) in c.into_iter().enumerate() {
                unsafe { _mm256_storeu_ps(cols.0[i].as_mut_ptr().add(j), c) };
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::simd::{with_simd, Avx2, Baseline, Isa, Kernel};
    use super::*;

    /// Runs `columns` for the instruction set `with_simd` picks here.
    struct Stage<'a, T, const K: usize>(&'a [T], &'a mut Columns<T>);
    impl<T: Real, const K: usize> Kernel for Stage<'_, T, K> {
        type Output = ();
        #[inline(always)]
        fn run<S: Isa>(self) {
            columns::<S, T, K>(self.0, self.1)
        }
    }

    fn check<T: Real, const K: usize>() {
        let src: Vec<T> = (0..BLOCK * K).map(|i| T::lit(i as f64)).collect();
        for rows in [0, 1, 3, 4, 5, 7, 8, 9, 63, 64] {
            let src = &src[..rows * K];
            let mut got = [Columns::<T>::new(), Columns::new(), Columns::new()];
            with_simd(Stage::<T, K>(src, &mut got[0]));
            // The other instruction sets' forms, called directly (this CPU has what each
            // needs, checked first).
            columns::<Baseline, T, K>(src, &mut got[1]);
            #[cfg(target_arch = "x86_64")]
            if std::is_x86_feature_detected!("avx2") {
                columns::<Avx2, T, K>(src, &mut got[2]);
            } else {
                columns::<Baseline, T, K>(src, &mut got[2]);
            }
            for (isa, cols) in got.iter().enumerate() {
                for k in 0..rows {
                    // SAFETY: k < rows ≤ BLOCK, K ≤ MAX_COLS.
                    let r = unsafe { row::<T, K>(cols, k) };
                    assert_eq!(
                        &r[..],
                        &src[k * K..k * K + K],
                        "isa {isa}, K = {K}, row {k}"
                    );
                }
            }
        }
    }

    #[test]
    fn staged_rows_read_back_as_the_rows() {
        check::<f64, 9>();
        check::<f32, 9>();
        check::<f64, 4>();
        check::<f32, 4>();
        check::<f64, 3>();
        check::<f32, 3>();
        check::<f64, 1>();
    }
}
