//! Runtime choice of the vector instruction set for the batch loops.
//!
//! The crate is compiled for the baseline of its target (SSE2 on x86-64), so that one build
//! runs on every CPU. The batch loops are plain Rust written so that the compiler can
//! vectorise them across rows; [`with_simd`] runs such a loop compiled a second and a third
//! time, for AVX2 and for AVX-512, and picks the widest one the CPU has when called.
//!
//! This changes speed, never results: the loops use only IEEE add, multiply, divide and
//! square root, which round the same in every instruction set, and Rust never fuses a
//! multiply and an add into an FMA on its own. The batch results therefore stay bit-equal
//! to the scalar API's (tested by `rows_equal_scalar_functions_bit_for_bit` and in Python by
//! `tests/test_batch_functions.py`).

/// A loop to be compiled once per instruction set: `run` must be `#[inline(always)]`, so
/// that it (and the per-row closure it calls once) is compiled inside each wrapper below.
pub trait Kernel {
    /// What the loop returns.
    type Output;
    /// Runs the loop.
    fn run(self) -> Self::Output;
}

/// Runs the kernel, compiled for the widest vector instruction set the CPU supports.
///
/// # Examples
/// ```
/// use armillary_core::batch::simd::{with_simd, Kernel};
/// struct Sum<'a>(&'a [f64]);
/// impl Kernel for Sum<'_> {
///     type Output = f64;
///     #[inline(always)]
///     fn run(self) -> f64 {
///         self.0.iter().sum()
///     }
/// }
/// assert_eq!(with_simd(Sum(&[1.0, 2.0, 3.0])), 6.0);
/// ```
#[inline(always)]
pub fn with_simd<K: Kernel>(k: K) -> K::Output {
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx512f") && std::is_x86_feature_detected!("avx512vl") {
            // SAFETY: the CPU has just been found to support these instructions.
            return unsafe { x86::avx512(k) };
        }
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: as above.
            return unsafe { x86::avx2(k) };
        }
    }
    k.run()
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::Kernel;

    /// The kernel with AVX-512 (F and VL) enabled.
    ///
    /// # Safety
    /// The CPU must support AVX-512F and AVX-512VL.
    #[target_feature(enable = "avx512f,avx512vl,avx2,avx")]
    pub(super) unsafe fn avx512<K: Kernel>(k: K) -> K::Output {
        k.run()
    }

    /// The kernel with AVX2 enabled.
    ///
    /// # Safety
    /// The CPU must support AVX2.
    #[target_feature(enable = "avx2,avx")]
    pub(super) unsafe fn avx2<K: Kernel>(k: K) -> K::Output {
        k.run()
    }
}
