//! Non-temporal ("streaming") stores for large outputs: a block of rows put together in a
//! buffer is copied to the output by stores that do not read the line first.
//!
//! A plain store first reads the cache line it writes (read for ownership), so a kernel that
//! writes `w` bytes per row moves `2w` through memory where a copy moves `w`. For outputs
//! too large to stay in cache, the row loop (`batch/map.rs`) writes each full block through
//! [`stream_copy`] instead (AVX-512 builds only, so far). Only the kind of store changes,
//! never a value.

use super::simd::Isa;
use crate::Real;

/// Output size (bytes) from which the row loop writes its blocks with non-temporal stores
/// ([`stream_copy`]): 32 MiB, far above the L2 caches (2 MiB a core here), so that the
/// result would leave the caches before it is read anyway; below it a result stays in cache
/// for the next operation. A plain store first reads the line it writes (read for
/// ownership), so it moves three bytes for every two a copy moves; non-temporal stores do
/// not. Measured out= / copy floor (bench/bench_batch.py's floor), plain → streamed: 10⁶
/// rows quat → matrix f64 1.33 → 0.97, TRS f32 1.17 → 0.76, quat → matrix f32 1.72 → 1.00
/// in one hour but 1.44 → 1.51 in another; 10⁷ rows quat → matrix f64 2.40 → 1.47, TRS f64
/// 1.88 → 1.68, multiply f64 1.92 → 1.62, TRS f32 2.09 → 1.37. Below 32 MiB the results
/// were mixed. (This machine's bandwidth varies by up to 2× from hour to hour.)
pub(crate) const STREAM_BYTES: usize = 32 << 20;

/// Whether [`stream_copy`] streams with this instruction set: AVX-512 only. An AVX2 build
/// (two 32-byte non-temporal stores per line) was measured on a CPU without AVX-512 (AMD
/// EPYC, Zen 3), 10⁷ rows f64, plain → streamed, best of 5 calls in three alternating rounds
/// (load average 4.6): `out=` conjugate 2.51–2.78 → 2.25–2.33 ns per row, inverse
/// 2.87–3.03 → 2.81–3.11; a new result (fresh pages) conjugate 4.76–5.40 → 5.07–5.70,
/// inverse 5.69–6.26 → 5.47–7.20. No clear gain, and most calls write a fresh result, so
/// AVX2 builds keep plain stores.
pub(crate) const fn can_stream<S: Isa>() -> bool {
    S::AVX512
}

/// Copies `src` to `dst` (same length), the whole 64-byte lines of `dst` by non-temporal
/// stores (no read of the line first), the partial lines at its ends by plain stores.
#[inline(always)]
pub(crate) fn stream_copy<S: Isa, T: Real>(src: &[T], dst: &mut [T]) {
    #[cfg(target_arch = "x86_64")]
    if S::AVX512 {
        // SAFETY: AVX-512 code path (see `store_rows`); lengths checked inside.
        unsafe { x86::stream_copy(src, dst) };
        return;
    }
    dst.copy_from_slice(src);
}

/// Orders the non-temporal stores before any later store (`sfence`).
#[inline(always)]
pub(crate) fn stream_fence() {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: SSE is baseline on x86-64.
    unsafe {
        core::arch::x86_64::_mm_sfence()
    };
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use core::arch::x86_64::*;

    /// See [`super::stream_copy`].
    ///
    /// # Safety
    /// AVX-512F must be available.
    #[inline]
    #[target_feature(enable = "avx512f")]
    pub(super) unsafe fn stream_copy<T: Copy>(src: &[T], dst: &mut [T]) {
        assert_eq!(src.len(), dst.len());
        let size = core::mem::size_of::<T>();
        let n = src.len();
        let head = (((64 - dst.as_ptr() as usize % 64) % 64) / size).min(n);
        dst[..head].copy_from_slice(&src[..head]);
        let per = 64 / size;
        let mut i = head;
        while i + per <= n {
            // SAFETY: i + per ≤ n; dst + i is 64-byte aligned.
            unsafe {
                let v = _mm512_loadu_si512(src.as_ptr().add(i).cast());
                _mm512_stream_si512(dst.as_mut_ptr().add(i).cast(), v);
            }
            i += per;
        }
        dst[i..].copy_from_slice(&src[i..]);
    }
}

#[cfg(test)]
mod tests {
    use super::super::simd::{with_simd, Isa, Kernel};
    use super::*;

    struct Stream<'a>(&'a [f64], &'a mut [f64]);
    impl Kernel for Stream<'_> {
        type Output = ();
        #[inline(always)]
        fn run<S: Isa>(self) {
            stream_copy::<S, f64>(self.0, self.1);
            stream_fence();
        }
    }

    #[test]
    fn stream_copy_copies_at_every_alignment_and_length() {
        let src: Vec<f64> = (0..300).map(|i| i as f64 + 0.5).collect();
        for off in 0..8 {
            for len in [0, 1, 7, 8, 9, 15, 16, 17, 63, 64, 65, 200, 291] {
                let mut dst = vec![-1.0; 300];
                with_simd(Stream(&src[..len], &mut dst[off..off + len]));
                assert_eq!(&dst[off..off + len], &src[..len], "off {off} len {len}");
                assert!(dst[..off]
                    .iter()
                    .chain(&dst[off + len..])
                    .all(|&x| x == -1.0));
            }
        }
    }
}
