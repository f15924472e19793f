//! The row loop every batch kernel with array inputs runs: inputs, row function, output.
//!
//! A kernel is a [`RowKernel`]: a row function in two forms, `fast` (the row and whether it
//! is valid, without branches) and `slow` (the checked function). [`map_rows`] computes
//! every row by `fast` and each block of [`BLOCK`] rows holding an invalid one again by
//! `slow`, which gives the NaN row or the error naming the row. With no input broadcast the
//! loop reads the rows without bounds or broadcast checks and has no branch per row, so the
//! compiler vectorises it (compiled once per instruction set by [`super::simd`]). Closures
//! that return a `Result` ([`map1`], [`map2`], [`map3`]) are kernels through [`Checked`].
//!
//! Inputs are [`Arg`]s (a slice of rows of `K` numbers, or one row used for every output
//! row, and the argument's name), alone or in tuples of up to five.

use super::simd::{self, Isa, Kernel};
use super::stage::{self, Columns};
use super::stream::{can_stream, stream_copy, stream_fence, STREAM_BYTES};
use super::transpose;
use super::{check_rows, out_rows, put, row, run_chunks, BatchResult, OutPtr};
use crate::{Error, Real};

/// Rows per block: a block holding an invalid row is computed again by `slow`.
pub(crate) const BLOCK: usize = 64;

/// A row function in its branch-free and its checked form. Implementations mark both
/// methods `#[inline(always)]`, so that they are compiled into the vector loop.
pub(crate) trait RowKernel<In, T, const O: usize>: Sync {
    /// The row and whether it is valid, without branches (so that the loop vectorises).
    fn fast(&self, x: In) -> ([T; O], bool);
    /// The checked function: equal to `fast` on valid rows; the NaN row (`NonFinite`) or
    /// the error otherwise.
    fn slow(&self, x: In) -> crate::Result<[T; O]>;
    /// Whether the loop reads each block of input rows through [`stage::columns`] (one
    /// input only) rather than row by row: set by the kernels for which it was measured
    /// faster.
    const STAGED_INPUT: bool = false;
}

/// A closure returning a `Result` as a [`RowKernel`]: rows that are `Ok` are valid.
pub(crate) struct Checked<F>(pub F);

impl<In, T: Real, const O: usize, F> RowKernel<In, T, O> for Checked<F>
where
    F: Fn(In) -> crate::Result<[T; O]> + Sync,
{
    #[inline(always)]
    fn fast(&self, x: In) -> ([T; O], bool) {
        match (self.0)(x) {
            Ok(v) => (v, true),
            Err(_) => ([T::nan(); O], false),
        }
    }
    #[inline(always)]
    fn slow(&self, x: In) -> crate::Result<[T; O]> {
        (self.0)(x)
    }
}

/// One input: rows of `K` numbers (or exactly one row, broadcast) and the argument's name.
#[derive(Clone, Copy)]
pub(crate) struct Arg<'a, T, const K: usize>(pub &'a [T], pub &'static str);

/// The inputs of a kernel: an [`Arg`] or a tuple of them.
pub(crate) trait Args<T>: Copy + Sync {
    /// One row of every input.
    type Row: Copy;
    /// Checks that every input holds `n` rows or one.
    fn check(&self, n: usize) -> BatchResult;
    /// Whether every input holds `n` rows (none is broadcast).
    fn exact(&self, n: usize) -> bool;
    /// Row `i` (row 0 of a broadcast input).
    fn row(&self, i: usize) -> Self::Row;
    /// Row `i` without checks.
    ///
    /// # Safety
    /// Every input must hold more than `i` rows.
    unsafe fn row_unchecked(&self, i: usize) -> Self::Row;
    /// Whether [`Args::stage`] and [`Args::staged_row`] read the rows (one input of at
    /// most [`stage::MAX_COLS`] numbers a row); the tuples do not.
    const STAGEABLE: bool = false;
    /// Copies rows `first .. first + rows` into `cols`, column by column.
    ///
    /// # Safety
    /// Every input must hold `first + rows` rows, `rows ≤ BLOCK`.
    #[inline(always)]
    unsafe fn stage<S: Isa>(&self, _first: usize, _rows: usize, _cols: &mut Columns<T>) {}
    /// Row `k` of a block copied by [`Args::stage`].
    ///
    /// # Safety
    /// `k < BLOCK`; only called when [`Args::STAGEABLE`].
    #[inline(always)]
    unsafe fn staged_row(_cols: &Columns<T>, _k: usize) -> Self::Row {
        unreachable!("the inputs are not staged")
    }
}

impl<T: Real, const K: usize> Args<T> for Arg<'_, T, K> {
    type Row = [T; K];
    #[inline(always)]
    fn check(&self, n: usize) -> BatchResult {
        check_rows(self.0, K, n, self.1)
    }
    #[inline(always)]
    fn exact(&self, n: usize) -> bool {
        self.0.len() == n * K
    }
    #[inline(always)]
    fn row(&self, i: usize) -> [T; K] {
        row::<T, K>(self.0, i)
    }
    #[inline(always)]
    unsafe fn row_unchecked(&self, i: usize) -> [T; K] {
        debug_assert!((i + 1) * K <= self.0.len());
        // SAFETY: the caller guarantees that row i (K numbers from i·K) is inside the slice;
        // `[T; K]` has the alignment of `T`.
        unsafe { self.0.as_ptr().add(i * K).cast::<[T; K]>().read() }
    }
    const STAGEABLE: bool = K <= stage::MAX_COLS;
    #[inline(always)]
    unsafe fn stage<S: Isa>(&self, first: usize, rows: usize, cols: &mut Columns<T>) {
        debug_assert!((first + rows) * K <= self.0.len() && rows <= BLOCK);
        // SAFETY: the caller guarantees that the rows are inside the slice.
        let src = unsafe { self.0.get_unchecked(first * K..(first + rows) * K) };
        stage::columns::<S, T, K>(src, cols);
    }
    #[inline(always)]
    unsafe fn staged_row(cols: &Columns<T>, k: usize) -> [T; K] {
        // SAFETY: forwarded from the caller (K ≤ MAX_COLS as STAGEABLE).
        unsafe { stage::row::<T, K>(cols, k) }
    }
}

/// [`Args`] for tuples of inputs (each element an [`Args`]).
macro_rules! tuple_args {
    ($($a:ident . $i:tt),+) => {
        impl<T, $($a: Args<T>),+> Args<T> for ($($a,)+) {
            type Row = ($($a::Row,)+);
            #[inline(always)]
            fn check(&self, n: usize) -> BatchResult {
                $(self.$i.check(n)?;)+
                Ok(())
            }
            #[inline(always)]
            fn exact(&self, n: usize) -> bool {
                true $(&& self.$i.exact(n))+
            }
            #[inline(always)]
            fn row(&self, i: usize) -> Self::Row {
                ($(self.$i.row(i),)+)
            }
            #[inline(always)]
            unsafe fn row_unchecked(&self, i: usize) -> Self::Row {
                // SAFETY: forwarded from the caller.
                unsafe { ($(self.$i.row_unchecked(i),)+) }
            }
        }
    };
}
tuple_args!(A.0);
tuple_args!(A.0, B.1);
tuple_args!(A.0, B.1, C.2);
tuple_args!(A.0, B.1, C.2, D.3);
tuple_args!(A.0, B.1, C.2, D.3, E.4);

/// Computes `out` (rows of `O`) from `args` row by row with `kernel`, in parallel above
/// [`super::PARALLEL_THRESHOLD`] rows; see the module documentation.
pub(crate) fn map_rows<T, X, K, const O: usize>(args: X, out: &mut [T], kernel: K) -> BatchResult
where
    T: Real,
    X: Args<T>,
    K: RowKernel<X::Row, T, O>,
{
    let n = out_rows::<T, O>(out)?;
    args.check(n)?;
    if !args.exact(n) || n == 1 {
        return super::for_each_row::<T, O, _>(out, |i| kernel.slow(args.row(i)));
    }
    let ptr = OutPtr(out.as_mut_ptr());
    let stream = core::mem::size_of_val(out) >= STREAM_BYTES;
    run_chunks(n, |start, rows| {
        // SAFETY: `run_chunks` hands out disjoint in-range row ranges.
        let out = unsafe { ptr.rows(start, rows, O) };
        simd::with_simd(Rows::<T, X, K, O> {
            args,
            out,
            start,
            kernel: &kernel,
            stream,
        })
    })
}

/// Rows `start ..` of the output (every input exact), as one [`Kernel`] loop.
struct Rows<'a, T, X, K, const O: usize> {
    args: X,
    out: &'a mut [T],
    start: usize,
    kernel: &'a K,
    stream: bool,
}

impl<T: Real, X: Args<T>, K, const O: usize> Kernel for Rows<'_, T, X, K, O>
where
    K: RowKernel<X::Row, T, O>,
{
    type Output = Option<(usize, Error)>;
    #[inline(always)]
    fn run<S: Isa>(self) -> Self::Output {
        rows_loop::<S, T, X, K, O>(self.args, self.out, self.start, self.kernel, self.stream)
    }
}

/// The loop itself, a function of its own so that `out` is a `&mut` argument (known not to
/// alias the inputs; the compiler then keeps loop-invariant values in registers).
///
/// Rows for which [`transpose::pays`] (3x3 matrices, f32 4x4 matrices) are computed into a
/// block held column by column and stored by [`transpose::store_rows`]; other rows are
/// stored as they are computed. With `stream` (an output of [`STREAM_BYTES`] or
/// more) whole blocks are put together in `rowbuf` and written by
/// [`stream_copy`], with a fence before any plain store to the same rows and at
/// the end.
#[inline(always)]
fn rows_loop<S: Isa, T: Real, X: Args<T>, K, const O: usize>(
    args: X,
    out: &mut [T],
    start: usize,
    kernel: &K,
    stream: bool,
) -> Option<(usize, Error)>
where
    K: RowKernel<X::Row, T, O>,
{
    let mut stage = Aligned([[T::zero(); BLOCK]; O]); // unused (and removed) unless staged
    let mut cols = Columns::<T>::new(); // the same, for staged inputs
    let stream = stream && can_stream::<S>();
    // one block of rows, put together before it is streamed (on the heap: only big outputs
    // stream, and a small call should not pay for clearing it)
    let mut rowbuf = if stream {
        vec![T::zero(); BLOCK * O]
    } else {
        Vec::new()
    };
    for (b, block) in out.chunks_mut(BLOCK * O).enumerate() {
        let first = start + b * BLOCK;
        let mut valid = true;
        // Where the block is computed: straight into `out`, or into `rowbuf` to be streamed.
        // (One loop for both: a second copy of the kernel's body made LLVM stop inlining
        // the heavier kernels, which then ran 4x slower.)
        let streamed = stream && block.len() == BLOCK * O;
        let dst: &mut [T] = if streamed {
            rowbuf.as_mut_slice()
        } else {
            &mut *block
        };
        // Staged input: the block's rows are first copied column by column (`stage.rs`),
        // and the kernel reads them from there.
        let staged = K::STAGED_INPUT && X::STAGEABLE;
        let rows = (dst.len() / O).min(BLOCK);
        if staged {
            // SAFETY: `map_rows` checked that every input holds all n rows, and
            // first + rows ≤ start + (rows of this chunk) ≤ n; rows ≤ BLOCK.
            unsafe { args.stage::<S>(first, rows, &mut cols) };
        }
        // Row k of the block: from the staged columns or straight from the inputs. (A macro,
        // not a closure: a closure would hold references to `cols` and `args`.)
        // SAFETY (at each use): k < rows ≤ BLOCK, and first + k < n as above.
        macro_rules! input {
            ($k:expr) => {
                unsafe {
                    if staged {
                        X::staged_row(&cols, $k)
                    } else {
                        args.row_unchecked(first + $k)
                    }
                }
            };
        }
        if transpose::pays::<T, O>() || (staged && transpose::pays_with_staged_input::<T, O>()) {
            // (`rows` is bounded by BLOCK (`min`): tells the compiler that k < BLOCK, so that
            // the stores to `stage` need no bounds check; with one, LLVM ran the last 16 rows
            // of every block, a quarter of them in f32, through a scalar copy of the loop.)
            for k in 0..rows {
                let (v, ok) = kernel.fast(input!(k));
                for (c, x) in v.into_iter().enumerate() {
                    stage.0[c][k] = x;
                }
                valid &= ok;
            }
            transpose::store_rows::<S, T, BLOCK, O>(&stage.0, rows, dst);
        } else {
            for (k, r) in dst.chunks_exact_mut(O).enumerate() {
                let (v, ok) = kernel.fast(input!(k));
                r.copy_from_slice(&v);
                valid &= ok;
            }
        }
        if streamed {
            stream_copy::<S, T>(&rowbuf, block);
        }
        if !valid {
            if stream {
                stream_fence();
            }
            for (k, r) in block.chunks_exact_mut(O).enumerate() {
                // SAFETY: as above.
                let v = kernel.slow(unsafe { args.row_unchecked(first + k) });
                if let Some(e) = put(r, first + k, v) {
                    return Some(e);
                }
            }
        }
    }
    if stream {
        stream_fence();
    }
    None
}

/// A value on a cache line of its own (64 bytes): the staged block is read back by whole
/// vectors, and a vector split over two lines cannot be forwarded from a pending store.
#[repr(align(64))]
struct Aligned<A>(A);

/// A kernel of one input (rows of `A`) by a closure returning a `Result`.
pub(crate) fn map1<T, const A: usize, const O: usize, F>(
    a: &[T],
    arg: &'static str,
    out: &mut [T],
    f: F,
) -> BatchResult
where
    T: Real,
    F: Fn([T; A]) -> crate::Result<[T; O]> + Sync,
{
    map_rows(Arg::<T, A>(a, arg), out, Checked(f))
}

/// A kernel of two inputs by a closure returning a `Result`.
pub(crate) fn map2<T, const A: usize, const B: usize, const O: usize, F>(
    (a, an): (&[T], &'static str),
    (b, bn): (&[T], &'static str),
    out: &mut [T],
    f: F,
) -> BatchResult
where
    T: Real,
    F: Fn([T; A], [T; B]) -> crate::Result<[T; O]> + Sync,
{
    let args = (Arg::<T, A>(a, an), Arg::<T, B>(b, bn));
    map_rows(args, out, Checked(move |(x, y)| f(x, y)))
}

/// A kernel of three inputs by a closure returning a `Result`.
pub(crate) fn map3<T, const A: usize, const B: usize, const C: usize, const O: usize, F>(
    (a, an): (&[T], &'static str),
    (b, bn): (&[T], &'static str),
    (c, cn): (&[T], &'static str),
    out: &mut [T],
    f: F,
) -> BatchResult
where
    T: Real,
    F: Fn([T; A], [T; B], [T; C]) -> crate::Result<[T; O]> + Sync,
{
    let args = (Arg::<T, A>(a, an), Arg::<T, B>(b, bn), Arg::<T, C>(c, cn));
    map_rows(args, out, Checked(move |(x, y, z)| f(x, y, z)))
}
