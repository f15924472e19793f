//! Batch kernels: the scalar formulas of this crate applied to whole arrays.
//!
//! Every kernel works over plain slices holding `n` rows of `K` numbers each (an `(n, K)`
//! array in C order; matrices row by row, `(n, 3, 3)` as `n` rows of 9). An input slice holds
//! either `n` rows or exactly one row, which is then used for every output row (broadcast).
//! Each row is computed by the same core function the scalar API uses (`Quat::to_mat3`,
//! `euler::euler_to_quat`, …): one implementation of each formula, so the batch and the
//! scalar results are bit-for-bit equal. Above [`PARALLEL_THRESHOLD`] rows the work is split
//! across rayon's threads.
//!
//! Errors: a row whose input is not finite (NaN or ±∞, where the core function refuses it)
//! gives a row of NaN; any other refusal (a zero quaternion, a matrix that is not a rotation)
//! stops the kernel with a [`BatchError`] naming the lowest such row.
//!
//! # Examples
//! ```
//! use armillary_core::batch::rotation::quat_multiply;
//! // Two rows of quaternions times one quaternion (broadcast): i·k = −j, j·k = i.
//! let a = [1.0, 0.0, 0.0, 0.0, /**/ 0.0, 1.0, 0.0, 0.0_f64];
//! let b = [0.0, 0.0, 1.0, 0.0];
//! let mut out = [0.0; 8];
//! quat_multiply(&a, &b, &mut out).unwrap();
//! assert_eq!(out, [0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
//! ```

pub mod axis_angle;
pub mod interp;
mod map;
pub mod mean;
pub mod rigid;
pub mod rotation;
pub mod simd;
mod stage;
mod stream;
pub mod transform;
mod transpose;
mod velocity;

use crate::{Error, Real};
use core::fmt;
use rayon::prelude::*;

pub(crate) use map::{map1, map2, map3, map_rows, Arg, RowKernel};

/// Number of rows from which a kernel runs on several threads (2¹⁵).
pub const PARALLEL_THRESHOLD: usize = 1 << 15;

/// Smallest number of rows one thread is given (amortises the scheduling cost).
const MIN_CHUNK_ROWS: usize = 4096;

/// Why a batch kernel refused its input.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BatchError {
    /// The (lowest) row whose input was refused; `None` when the slices themselves do not
    /// fit (wrong lengths).
    pub index: Option<usize>,
    /// What was wrong, naming the argument.
    pub error: Error,
}

impl fmt::Display for BatchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.index {
            Some(i) => write!(f, "{} (at flat index {i})", self.error),
            None => write!(f, "{}", self.error),
        }
    }
}

impl std::error::Error for BatchError {}

/// Result of a batch kernel.
pub type BatchResult = core::result::Result<(), BatchError>;

/// Checks that `data` holds `n` rows of `k` (or exactly one row, broadcast).
///
/// # Examples
/// ```
/// use armillary_core::batch::check_rows;
/// assert!(check_rows(&[0.0_f64; 8], 4, 2, "q").is_ok());
/// assert!(check_rows(&[0.0_f64; 4], 4, 2, "q").is_ok()); // one row, broadcast
/// assert!(check_rows(&[0.0_f64; 12], 4, 2, "q").is_err());
/// ```
pub fn check_rows<T>(data: &[T], k: usize, n: usize, arg: &'static str) -> BatchResult {
    if data.len() == k || data.len() == n * k {
        Ok(())
    } else {
        Err(BatchError {
            index: None,
            error: Error::Invalid {
                arg,
                detail: format!(
                    "holds {} numbers; expected {} rows of {k} (or one row)",
                    data.len(),
                    n
                ),
            },
        })
    }
}

/// Row `i` of `data` (row 0 when `data` is a single broadcast row).
#[inline(always)]
pub(crate) fn row<T: Copy, const K: usize>(data: &[T], i: usize) -> [T; K] {
    let j = if data.len() == K { 0 } else { i * K };
    let mut r = [data[j]; K];
    r.copy_from_slice(&data[j..j + K]);
    r
}

/// Number of output rows of `O` numbers in `out`, or an error naming `out`.
fn out_rows<T, const O: usize>(out: &[T]) -> core::result::Result<usize, BatchError> {
    if out.len().is_multiple_of(O) {
        Ok(out.len() / O)
    } else {
        Err(BatchError {
            index: None,
            error: Error::Invalid {
                arg: "out",
                detail: format!("holds {} numbers, not a multiple of {O}", out.len()),
            },
        })
    }
}

/// Runs `f` for every output row of `out` (rows of `O`), in parallel above the threshold.
/// `f(i)` computes row `i`; a `NonFinite` error fills the row with NaN; any other error is
/// reported for the lowest failing row. Public so that other array loops (sampling curves
/// at many times, in the bindings) share the same threading.
///
/// # Examples
/// ```
/// use armillary_core::batch::for_each_row;
/// let mut out = [0.0_f64; 6];
/// for_each_row::<f64, 2, _>(&mut out, |i| Ok([i as f64, 2.0 * i as f64])).unwrap();
/// assert_eq!(out, [0.0, 0.0, 1.0, 2.0, 2.0, 4.0]);
/// ```
pub fn for_each_row<T, const O: usize, F>(out: &mut [T], f: F) -> BatchResult
where
    T: Real,
    F: Fn(usize) -> crate::Result<[T; O]> + Sync,
{
    let n = out_rows::<T, O>(out)?;
    let ptr = OutPtr(out.as_mut_ptr());
    run_chunks(n, |start, rows| {
        // SAFETY: `run_chunks` hands out disjoint in-range row ranges.
        let out = unsafe { ptr.rows(start, rows, O) };
        simd::with_simd(IndexRows { out, start, f: &f })
    })
}

/// Splits `n` rows into chunks for the threads and runs `run(first_row, rows)` on each
/// (serially below [`PARALLEL_THRESHOLD`]); returns the lowest-row error.
fn run_chunks<R>(n: usize, run: R) -> BatchResult
where
    R: Fn(usize, usize) -> Option<(usize, Error)> + Sync,
{
    let first = if n < PARALLEL_THRESHOLD {
        run(0, n)
    } else {
        let threads = rayon::current_num_threads().max(1);
        let rows = n.div_ceil(threads * 4).max(MIN_CHUNK_ROWS);
        (0..n.div_ceil(rows))
            .into_par_iter()
            .filter_map(|c| run(c * rows, rows.min(n - c * rows)))
            .min_by_key(|(i, _)| *i)
    };
    match first {
        None => Ok(()),
        Some((i, error)) => Err(BatchError {
            index: Some(i),
            error,
        }),
    }
}

/// Writes one row's result (or NaN for a non-finite input); `Some` for another error.
#[inline(always)]
fn put<T: Real, const O: usize>(
    r: &mut [T],
    i: usize,
    v: crate::Result<[T; O]>,
) -> Option<(usize, Error)> {
    match v {
        Ok(v) => {
            r.copy_from_slice(&v);
            None
        }
        Err(Error::NonFinite { .. }) => {
            r.fill(T::nan());
            None
        }
        Err(e) => Some((i, e)),
    }
}

/// `out` as a raw pointer shared by the threads, each writing its own disjoint rows.
#[derive(Clone, Copy)]
struct OutPtr<T>(*mut T);
// SAFETY: the threads write disjoint row ranges of one live `&mut [T]` (see `run_chunks`).
unsafe impl<T: Send> Send for OutPtr<T> {}
unsafe impl<T: Send> Sync for OutPtr<T> {}

impl<T> OutPtr<T> {
    /// Rows `start .. start + rows` (of `width`) of the output.
    ///
    /// # Safety
    /// The range must lie inside the slice this was made from, and no other live reference
    /// may overlap it.
    #[allow(clippy::mut_from_ref)]
    unsafe fn rows(&self, start: usize, rows: usize, width: usize) -> &mut [T] {
        unsafe { core::slice::from_raw_parts_mut(self.0.add(start * width), rows * width) }
    }
}

/// The loop of [`for_each_row`] over one chunk: row `start + k` of the output is `f(start + k)`.
struct IndexRows<'a, T, const O: usize, F> {
    out: &'a mut [T],
    start: usize,
    f: &'a F,
}

impl<T: Real, const O: usize, F> simd::Kernel for IndexRows<'_, T, O, F>
where
    F: Fn(usize) -> crate::Result<[T; O]>,
{
    type Output = Option<(usize, Error)>;
    #[inline(always)]
    fn run<S: simd::Isa>(self) -> Self::Output {
        for (k, r) in self.out.chunks_exact_mut(O).enumerate() {
            let i = self.start + k;
            if let Some(e) = put(r, i, (self.f)(i)) {
                return Some(e);
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parallel_and_serial_agree_and_first_error_is_lowest() {
        let n = PARALLEL_THRESHOLD * 3 + 17;
        let a: Vec<f64> = (0..n).map(|i| i as f64).collect();
        let mut out = vec![0.0; n];
        map1::<f64, 1, 1, _>(&a, "a", &mut out, |[x]| Ok([x * 2.0])).unwrap();
        assert!(out.iter().enumerate().all(|(i, v)| *v == 2.0 * i as f64));
        let e = map1::<f64, 1, 1, _>(&a, "a", &mut out, |[x]| {
            if x as usize % 50_000 == 49_999 {
                Err(Error::ZeroLength { arg: "a" })
            } else if x as usize == 3 {
                Err(Error::NonFinite { arg: "a" })
            } else {
                Ok([x])
            }
        })
        .unwrap_err();
        assert_eq!(e.index, Some(49_999));
        assert!(out[3].is_nan());
    }

    #[test]
    fn wrong_lengths_are_errors_not_panics() {
        let mut out = [0.0_f64; 8];
        let e = map1::<f64, 4, 4, _>(&[0.0; 12], "q", &mut out, Ok).unwrap_err();
        assert_eq!(e.index, None);
        assert!(e.to_string().contains('q'));
        let mut bad = [0.0_f64; 7];
        assert!(map1::<f64, 4, 4, _>(&[0.0; 4], "q", &mut bad, Ok).is_err());
    }
}
