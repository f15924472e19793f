//! Writing rows computed lane by lane: a block of rows held column by column (`stage[c][r]`,
//! as a vectorised loop computes them) stored row by row into the output, with in-register
//! 8 × 8 transposes and one full-width store per row and eight columns.
//!
//! Without this, the compiler writes wide rows (the 9 numbers of a 3x3 matrix, the 16 of a
//! 4x4) with scatter stores, one element at a time: quat → matrix ran at 5.3 ns per row in
//! L2, bound by its stores (`docs/performance.md`). Only the order of the stores changes here,
//! never a value.
//!
//! Layout: `stage` holds [`super::map::BLOCK`] rows; columns `8 g .. 8 g + 8` of rows
//! `8 j .. 8 j + 8` are one 8 × 8 tile, transposed with the classic three rounds of two-input
//! shuffles (unpack, then pairs of 128-bit lanes, then halves; Intel's optimisation manual,
//! "matrix transposition"). Columns past the last multiple of 8 and rows past the last
//! multiple of 8 are stored one number at a time.

use core::any::TypeId;

use super::simd::Isa;
use crate::Real;

/// Whether staging rows of `O` numbers of `T` and storing them by [`store_rows`] is faster
/// than storing each row as it is computed: rows of 8 to 23 numbers, shorter than 128 bytes.
/// Measured (A/B in one process, ns per row at 4 000 / 10⁶ rows): quat → matrix f64 (72 bytes)
/// 3.8 → 2.7 / 6.1 → 5.7, f32 2.5 → 1.7 / 2.0 → 1.4; TRS f32 (64 bytes) 5.6 → 2.7 /
/// 6.4 → 4.6; but TRS f64 (128 bytes) 3.5 → 3.8 / 9.4 → 11.2, so it stays direct.
/// Staging 128-byte rows only when the output is streamed would make TRS f64 faster at 10⁶
/// rows (out= / copy floor 0.85 → 0.69), but the row loop would then hold two copies of every
/// f64 4x4 kernel, and affine_inverse measured 15–20% slower at every size, f32 too; so
/// 128-byte rows are never staged.
pub(crate) const fn pays<T, const O: usize>() -> bool {
    O >= 8 && O < 24 && O * core::mem::size_of::<T>() < 128
}

/// Whether rows of `O` numbers of `T` are staged and stored by [`store_rows`] when the
/// kernel's input rows were staged too (`stage.rs`, `RowKernel::STAGED_INPUT`): rows of 4
/// f32, which otherwise leave the vector loop through LLVM's interleaving shuffles.
pub(crate) const fn pays_with_staged_input<T, const O: usize>() -> bool {
    O == 4 && core::mem::size_of::<T>() == 4
}

/// Stores rows `0 .. rows` of `stage` (columns `0 .. O`) to `out` (`rows · O` numbers, row
/// by row). Tested against the plain copy for every shape by
/// `tests::every_shape_lands_where_the_plain_copy_puts_it`, and in Python by
/// `tests/test_batch_fast_paths.py::test_staged_matrix_rows_land_in_place_for_every_row_count`.
#[inline(always)]
pub(crate) fn store_rows<S: Isa, T: Real, const B: usize, const O: usize>(
    stage: &[[T; B]; O],
    rows: usize,
    out: &mut [T],
) {
    debug_assert!(rows <= B && out.len() == rows * O);
    // Rows 0 .. done go through the tiles (when this instruction set and type have them),
    // the rest one number at a time.
    #[cfg(target_arch = "x86_64")]
    let tiled = if pays::<T, O>() { rows / 8 * 8 } else { 0 };
    #[cfg(target_arch = "x86_64")]
    let done = if S::AVX && O == 4 && TypeId::of::<T>() == TypeId::of::<f32>() {
        let quads = rows / 8 * 8;
        // SAFETY: T is f32 (the casts are identities); S::AVX: compiled inside `simd`'s AVX2
        // or AVX-512 wrapper; reads rows 0 .. quads ≤ B of columns 0 .. 4 and writes
        // `quads · 4 ≤ out.len()` numbers.
        unsafe {
            x86::rows4_f32::<B, O>(
                &*(stage as *const [[T; B]; O]).cast::<[[f32; B]; O]>(),
                quads,
                out.as_mut_ptr().cast::<f32>(),
            )
        };
        quads
    } else if tiled == 0 {
        0
    } else if S::AVX512 && TypeId::of::<T>() == TypeId::of::<f64>() {
        // SAFETY: T is f64 (same type, so the casts are identities); S::AVX512 means this
        // code is compiled inside `simd`'s AVX-512 wrapper, run only on CPUs that have it;
        // the tiles read and write inside `stage` and `out` (rows ≤ B, out.len() = rows · O).
        unsafe {
            x86::tiles_f64::<B, O>(
                &*(stage as *const [[T; B]; O]).cast::<[[f64; B]; O]>(),
                tiled,
                out.as_mut_ptr().cast::<f64>(),
            )
        };
        tiled
    } else if S::AVX && TypeId::of::<T>() == TypeId::of::<f32>() {
        // SAFETY: as above, for f32 and AVX.
        unsafe {
            x86::tiles_f32::<B, O>(
                &*(stage as *const [[T; B]; O]).cast::<[[f32; B]; O]>(),
                tiled,
                out.as_mut_ptr().cast::<f32>(),
            )
        };
        tiled
    } else {
        0
    };
    #[cfg(not(target_arch = "x86_64"))]
    let done = 0;
    plain(stage, done, rows, out);
}

/// Rows `r0 .. r1` one number at a time.
#[inline(always)]
fn plain<T: Real, const B: usize, const O: usize>(
    stage: &[[T; B]; O],
    r0: usize,
    r1: usize,
    out: &mut [T],
) {
    for r in r0..r1 {
        for c in 0..O {
            out[r * O + c] = stage[c][r];
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use core::arch::x86_64::*;

    /// Rows `0 .. rows` (a multiple of 8; `8 ≤ O < 24`), in address order: for each row,
    /// its one or two tile vectors, then its columns past `O / 8 · 8` one at a time.
    /// (Writing one column group of many rows and then the next, rows 64 or 128 bytes
    /// apart, was half as fast into L2 as writing the rows in order.)
    ///
    /// # Safety
    /// AVX-512F must be available; `out` must hold `rows · O` numbers, `rows ≤ B`.
    #[inline]
    #[target_feature(enable = "avx512f")]
    pub(super) unsafe fn tiles_f64<const B: usize, const O: usize>(
        stage: &[[f64; B]; O],
        rows: usize,
        out: *mut f64,
    ) {
        let wide = O >= 16;
        for j in (0..rows).step_by(8) {
            // SAFETY (both tiles, and the stores): j + 8 ≤ rows ≤ B, columns < O; row
            // j + r of `out` is O numbers from (j + r) · O, inside `rows · O`.
            let t0 = unsafe { tile_f64(stage, 0, j) };
            let t1 = if wide {
                unsafe { tile_f64(stage, 8, j) }
            } else {
                t0
            };
            for r in 0..8 {
                let row = unsafe { out.add((j + r) * O) };
                unsafe { _mm512_storeu_pd(row, t0[r]) };
                if wide {
                    unsafe { _mm512_storeu_pd(row.add(8), t1[r]) };
                }
                for (c, col) in stage.iter().enumerate().skip(if wide { 16 } else { 8 }) {
                    unsafe { *row.add(c) = col[j + r] };
                }
            }
        }
    }

    /// Columns `c0 .. c0 + 8` of rows `j .. j + 8`, transposed: element `c` of vector `r` is
    /// `stage[c0 + c][j + r]`.
    ///
    /// # Safety
    /// AVX-512F; `c0 + 8 ≤ O`, `j + 8 ≤ B`.
    #[inline]
    #[target_feature(enable = "avx512f")]
    unsafe fn tile_f64<const B: usize, const O: usize>(
        stage: &[[f64; B]; O],
        c0: usize,
        j: usize,
    ) -> [__m512d; 8] {
        // Index vectors of `_mm512_permutex2var_pd` (0..8 the first input, 8..16 the second).
        let even = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
        let odd = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
        let low = _mm512_setr_epi64(0, 1, 2, 3, 8, 9, 10, 11);
        let high = _mm512_setr_epi64(4, 5, 6, 7, 12, 13, 14, 15);
        let mut a = [_mm512_setzero_pd(); 8];
        for (c, a) in a.iter_mut().enumerate() {
            // SAFETY: the caller's bounds.
            *a = unsafe { _mm512_loadu_pd(stage[c0 + c].as_ptr().add(j)) };
        }
        let t0 = _mm512_unpacklo_pd(a[0], a[1]); // rows 0 2 4 6 of columns 0 1
        let t1 = _mm512_unpackhi_pd(a[0], a[1]); // rows 1 3 5 7
        let t2 = _mm512_unpacklo_pd(a[2], a[3]);
        let t3 = _mm512_unpackhi_pd(a[2], a[3]);
        let t4 = _mm512_unpacklo_pd(a[4], a[5]);
        let t5 = _mm512_unpackhi_pd(a[4], a[5]);
        let t6 = _mm512_unpacklo_pd(a[6], a[7]);
        let t7 = _mm512_unpackhi_pd(a[6], a[7]);
        let u0 = _mm512_permutex2var_pd(t0, even, t2); // rows 0, 4 of columns 0..4
        let u1 = _mm512_permutex2var_pd(t0, odd, t2); // rows 2, 6
        let u2 = _mm512_permutex2var_pd(t1, even, t3); // rows 1, 5
        let u3 = _mm512_permutex2var_pd(t1, odd, t3); // rows 3, 7
        let u4 = _mm512_permutex2var_pd(t4, even, t6); // the same, columns 4..8
        let u5 = _mm512_permutex2var_pd(t4, odd, t6);
        let u6 = _mm512_permutex2var_pd(t5, even, t7);
        let u7 = _mm512_permutex2var_pd(t5, odd, t7);
        [
            _mm512_permutex2var_pd(u0, low, u4),
            _mm512_permutex2var_pd(u2, low, u6),
            _mm512_permutex2var_pd(u1, low, u5),
            _mm512_permutex2var_pd(u3, low, u7),
            _mm512_permutex2var_pd(u0, high, u4),
            _mm512_permutex2var_pd(u2, high, u6),
            _mm512_permutex2var_pd(u1, high, u5),
            _mm512_permutex2var_pd(u3, high, u7),
        ]
    }

    /// Rows `0 .. rows` (a multiple of 8) of 4 f32 each (`O` = 4): every eight rows as two
    /// 4 × 4 transposes side by side in the 128-bit lanes, as `_MM_TRANSPOSE4_PS`, stored
    /// two rows to a vector.
    ///
    /// # Safety
    /// AVX must be available; `O` = 4; `out` must hold `rows · 4` numbers, `rows ≤ B`.
    #[inline]
    #[target_feature(enable = "avx")]
    pub(super) unsafe fn rows4_f32<const B: usize, const O: usize>(
        stage: &[[f32; B]; O],
        rows: usize,
        out: *mut f32,
    ) {
        for j in (0..rows).step_by(8) {
            // SAFETY: j + 8 ≤ rows ≤ B; columns 0 .. 4 < O + 1; rows j .. j + 8 of `out`
            // are the 32 numbers from 4 j.
            let c: [__m256; 4] =
                core::array::from_fn(|i| unsafe { _mm256_loadu_ps(stage[i].as_ptr().add(j)) });
            let t0 = _mm256_unpacklo_ps(c[0], c[1]); // x0 y0 x1 y1 | x4 y4 x5 y5
            let t1 = _mm256_unpackhi_ps(c[0], c[1]); // x2 y2 x3 y3 | x6 y6 x7 y7
            let t2 = _mm256_unpacklo_ps(c[2], c[3]); // z0 w0 z1 w1 | z4 w4 z5 w5
            let t3 = _mm256_unpackhi_ps(c[2], c[3]); // z2 w2 z3 w3 | z6 w6 z7 w7
            let r0 = _mm256_shuffle_ps::<0x44>(t0, t2); // rows 0 | 4
            let r1 = _mm256_shuffle_ps::<0xEE>(t0, t2); // rows 1 | 5
            let r2 = _mm256_shuffle_ps::<0x44>(t1, t3); // rows 2 | 6
            let r3 = _mm256_shuffle_ps::<0xEE>(t1, t3); // rows 3 | 7
            let p = unsafe { out.add(4 * j) };
            unsafe {
                _mm256_storeu_ps(p, _mm256_permute2f128_ps::<0x20>(r0, r1));
                _mm256_storeu_ps(p.add(8), _mm256_permute2f128_ps::<0x20>(r2, r3));
                _mm256_storeu_ps(p.add(16), _mm256_permute2f128_ps::<0x31>(r0, r1));
                _mm256_storeu_ps(p.add(24), _mm256_permute2f128_ps::<0x31>(r2, r3));
            }
        }
    }

    /// [`tiles_f64`] for f32, with 256-bit registers (8 lanes).
    ///
    /// # Safety
    /// AVX must be available; `out` must hold `rows · O` numbers, `rows ≤ B`.
    #[inline]
    #[target_feature(enable = "avx")]
    pub(super) unsafe fn tiles_f32<const B: usize, const O: usize>(
        stage: &[[f32; B]; O],
        rows: usize,
        out: *mut f32,
    ) {
        let wide = O >= 16;
        for j in (0..rows).step_by(8) {
            // SAFETY: as in `tiles_f64`.
            let t0 = unsafe { tile_f32(stage, 0, j) };
            let t1 = if wide {
                unsafe { tile_f32(stage, 8, j) }
            } else {
                t0
            };
            for r in 0..8 {
                let row = unsafe { out.add((j + r) * O) };
                unsafe { _mm256_storeu_ps(row, t0[r]) };
                if wide {
                    unsafe { _mm256_storeu_ps(row.add(8), t1[r]) };
                }
                for (c, col) in stage.iter().enumerate().skip(if wide { 16 } else { 8 }) {
                    unsafe { *row.add(c) = col[j + r] };
                }
            }
        }
    }

    /// [`tile_f64`] for f32.
    ///
    /// # Safety
    /// AVX; `c0 + 8 ≤ O`, `j + 8 ≤ B`.
    #[inline]
    #[target_feature(enable = "avx")]
    unsafe fn tile_f32<const B: usize, const O: usize>(
        stage: &[[f32; B]; O],
        c0: usize,
        j: usize,
    ) -> [__m256; 8] {
        let mut a = [_mm256_setzero_ps(); 8];
        for (c, a) in a.iter_mut().enumerate() {
            // SAFETY: the caller's bounds.
            *a = unsafe { _mm256_loadu_ps(stage[c0 + c].as_ptr().add(j)) };
        }
        let t0 = _mm256_unpacklo_ps(a[0], a[1]); // rows 0 1 | 4 5 of columns 0 1
        let t1 = _mm256_unpackhi_ps(a[0], a[1]); // rows 2 3 | 6 7
        let t2 = _mm256_unpacklo_ps(a[2], a[3]);
        let t3 = _mm256_unpackhi_ps(a[2], a[3]);
        let t4 = _mm256_unpacklo_ps(a[4], a[5]);
        let t5 = _mm256_unpackhi_ps(a[4], a[5]);
        let t6 = _mm256_unpacklo_ps(a[6], a[7]);
        let t7 = _mm256_unpackhi_ps(a[6], a[7]);
        let u0 = _mm256_shuffle_ps::<0x44>(t0, t2); // rows 0 | 4 of columns 0..4
        let u1 = _mm256_shuffle_ps::<0xEE>(t0, t2); // rows 1 | 5
        let u2 = _mm256_shuffle_ps::<0x44>(t1, t3); // rows 2 | 6
        let u3 = _mm256_shuffle_ps::<0xEE>(t1, t3); // rows 3 | 7
        let u4 = _mm256_shuffle_ps::<0x44>(t4, t6); // the same, columns 4..8
        let u5 = _mm256_shuffle_ps::<0xEE>(t4, t6);
        let u6 = _mm256_shuffle_ps::<0x44>(t5, t7);
        let u7 = _mm256_shuffle_ps::<0xEE>(t5, t7);
        [
            _mm256_permute2f128_ps::<0x20>(u0, u4),
            _mm256_permute2f128_ps::<0x20>(u1, u5),
            _mm256_permute2f128_ps::<0x20>(u2, u6),
            _mm256_permute2f128_ps::<0x20>(u3, u7),
            _mm256_permute2f128_ps::<0x31>(u0, u4),
            _mm256_permute2f128_ps::<0x31>(u1, u5),
            _mm256_permute2f128_ps::<0x31>(u2, u6),
            _mm256_permute2f128_ps::<0x31>(u3, u7),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::super::simd::{with_simd, Avx2, Baseline, Isa, Kernel};
    use super::*;

    /// Runs `store_rows` for every instruction set `with_simd` may pick here.
    struct Store<'a, T, const B: usize, const O: usize>(&'a [[T; B]; O], usize, &'a mut [T]);
    impl<T: Real, const B: usize, const O: usize> Kernel for Store<'_, T, B, O> {
        type Output = ();
        #[inline(always)]
        fn run<S: Isa>(self) {
            store_rows::<S, T, B, O>(self.0, self.1, self.2)
        }
    }

    fn check<T: Real, const O: usize>() {
        let mut stage = [[T::zero(); 64]; O];
        for (c, col) in stage.iter_mut().enumerate() {
            for (r, x) in col.iter_mut().enumerate() {
                *x = T::lit((1000 * r + c) as f64);
            }
        }
        for rows in [0, 1, 7, 8, 9, 15, 16, 63, 64] {
            let mut outs = vec![vec![T::nan(); rows * O]; 3];
            with_simd(Store(&stage, rows, &mut outs[0]));
            // The other instruction sets' forms too, called directly (not inlined into a
            // wrapper, but they run: this CPU has what each needs, checked first).
            store_rows::<Baseline, T, 64, O>(&stage, rows, &mut outs[1]);
            #[cfg(target_arch = "x86_64")]
            if std::is_x86_feature_detected!("avx2") {
                store_rows::<Avx2, T, 64, O>(&stage, rows, &mut outs[2]);
            } else {
                outs[2] = outs[1].clone();
            }
            for (isa, out) in outs.iter().enumerate() {
                for r in 0..rows {
                    for c in 0..O {
                        assert_eq!(
                            out[r * O + c],
                            stage[c][r],
                            "isa {isa}, O = {O}, rows = {rows}, r {r} c {c}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn every_shape_lands_where_the_plain_copy_puts_it() {
        check::<f64, 3>();
        check::<f64, 8>();
        check::<f64, 9>();
        check::<f64, 16>();
        check::<f64, 17>();
        check::<f32, 4>();
        check::<f32, 9>();
        check::<f32, 16>();
        check::<f32, 12>();
        check::<f64, 23>();
        check::<f64, 24>();
    }
}
