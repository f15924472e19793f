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
//! `tests/test_batch.py`).

/// A loop to be compiled once per instruction set: `run` must be `#[inline(always)]`, so
/// that it (and the per-row closure it calls once) is compiled inside each wrapper below.
pub trait Kernel {
    /// What the loop returns.
    type Output;
    /// Runs the loop, compiled for the instruction set `S` (which code written with
    /// `core::arch` intrinsics may test: the constants are known at compile time).
    fn run<S: Isa>(self) -> Self::Output;
}

/// The instruction set a [`Kernel`] is being compiled for, as compile-time constants.
pub trait Isa {
    /// AVX (and AVX2) instructions are enabled.
    const AVX: bool;
    /// AVX-512F and AVX-512VL instructions are enabled.
    const AVX512: bool;
}

/// The target's baseline (SSE2 on x86-64).
pub struct Baseline;
/// AVX2.
pub struct Avx2;
/// AVX-512 (F and VL), with AVX2.
pub struct Avx512;

impl Isa for Baseline {
    const AVX: bool = false;
    const AVX512: bool = false;
}
impl Isa for Avx2 {
    const AVX: bool = true;
    const AVX512: bool = false;
}
impl Isa for Avx512 {
    const AVX: bool = true;
    const AVX512: bool = true;
}

/// Runs the kernel, compiled for the widest vector instruction set the CPU supports.
///
/// # Examples
/// ```
/// use armillary_core::batch::simd::{with_simd, Isa, Kernel};
/// struct Sum<'a>(&'a [f64]);
/// impl Kernel for Sum<'_> {
///     type Output = f64;
///     #[inline(always)]
///     fn run<S: Isa>(self) -> f64 {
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
    k.run::<Baseline>()
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::{Avx2, Avx512, Kernel};

    /// The kernel with AVX-512 (F and VL) enabled.
    ///
    /// # Safety
    /// The CPU must support AVX-512F and AVX-512VL.
    #[target_feature(enable = "avx512f,avx512vl,avx2,avx")]
    pub(super) unsafe fn avx512<K: Kernel>(k: K) -> K::Output {
        k.run::<Avx512>()
    }

    /// The kernel with AVX2 enabled.
    ///
    /// # Safety
    /// The CPU must support AVX2.
    #[target_feature(enable = "avx2,avx")]
    pub(super) unsafe fn avx2<K: Kernel>(k: K) -> K::Output {
        k.run::<Avx2>()
    }
}
