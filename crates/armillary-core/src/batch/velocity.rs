//! The batch loop of angular velocity ([`crate::rotation::velocity`]'s formulas): many
//! sequences sampled at the same times, split by samples over the threads, and each block
//! of samples in three passes that vectorise: the rates of the steps the block needs, the
//! central differences, and (body frame) the rotation into the body's axes. Each pass
//! runs the branch-free form of its formula and, for a block holding an invalid element,
//! the checked form again (the same bits where both are valid; NaN propagates; a zero
//! quaternion is an error naming its row). The single-sequence function is this loop with
//! one sequence.

use rayon::prelude::*;

use super::simd::{self, Isa, Kernel};
use super::{BatchError, BatchResult, PARALLEL_THRESHOLD};
use crate::rotation::velocity::{
    central_difference, check_times, step_rate, step_rate_reduced, to_body, to_body_reduced,
};
use crate::{Error, Quat, Real, Vec3};

/// Quaternions per block of samples: a block's step rates stay in the first two levels of
/// cache.
const BLOCK_QUATS: usize = 4096;

/// Angular velocities and accelerations of `m = q.len() / (4 len)` sequences sampled at the
/// `len` `times` (step-major: quaternion `j` of sample `i` is row `i m + j`): rows of 6
/// `(ω, α)` in `out`, world frame or (`body`) the body's. An error names the lowest row.
pub(crate) fn angular_velocity<T: Real>(
    times: &[T],
    q: &[T],
    body: bool,
    out: &mut [T],
) -> BatchResult {
    let len = times.len();
    let error = |index, error| BatchError { index, error };
    if len == 0 || !q.len().is_multiple_of(4 * len) || out.len() != q.len() / 4 * 6 {
        return Err(error(
            None,
            Error::Invalid {
                arg: "q",
                detail: format!("{} numbers are not {len} steps of quaternions", q.len()),
            },
        ));
    }
    check_times(times).map_err(|e| error(None, e))?;
    let m = q.len() / (4 * len);
    if m == 0 {
        return Ok(());
    }
    let block = (BLOCK_QUATS / m).max(1); // samples per block
    let seq = Sequences { times, q, m, body };
    // samples `first ..` into `rows` (their rows of 6), block by block
    let run = |first: usize, rows: &mut [T]| -> Option<(usize, Error)> {
        let mut steps = Vec::new();
        let count = rows.len() / (6 * m);
        for (b, dst) in rows.chunks_mut(6 * m * block).enumerate() {
            let s = first + b * block;
            let e = (s + block).min(first + count);
            if let Err(err) = seq.rows(s..e, dst, &mut steps) {
                return Some(err);
            }
        }
        None
    };
    let first_error = if len * m < PARALLEL_THRESHOLD {
        run(0, out)
    } else {
        let threads = rayon::current_num_threads().max(1);
        let per_chunk = len.div_ceil(threads * 4).max(block.min(len));
        out.par_chunks_mut(6 * m * per_chunk)
            .enumerate()
            .filter_map(|(c, rows)| run(c * per_chunk, rows))
            .min_by_key(|(i, _)| *i)
    };
    match first_error {
        None => Ok(()),
        Some((i, e)) => Err(error(Some(i), e)),
    }
}

/// The inputs: `m` sequences at the checked `times`, quaternion `j` of sample `i` at row
/// `i m + j` of `q`.
#[derive(Clone, Copy)]
struct Sequences<'a, T> {
    times: &'a [T],
    q: &'a [T],
    m: usize,
    body: bool,
}

impl<T: Real> Sequences<'_, T> {
    #[inline(always)]
    fn quat(&self, row: usize) -> Quat<T> {
        let r = &self.q[4 * row..4 * row + 4];
        Quat::new(r[0], r[1], r[2], r[3])
    }

    /// The length of step `k` (from sample `k` to `k + 1`).
    #[inline(always)]
    fn h(&self, k: usize) -> T {
        self.times[k + 1] - self.times[k]
    }

    /// Rows `samples` into `out` (which holds those rows only); `steps` is scratch.
    ///
    /// Each sample needs the rates of the steps before and after it (the two end samples:
    /// the first or last step's rate, and the neighbouring interior sample's acceleration),
    /// so the steps `lo .. hi` are computed once for the block.
    fn rows(
        &self,
        samples: core::ops::Range<usize>,
        out: &mut [T],
        steps: &mut Vec<Vec3<T>>,
    ) -> Result<(), (usize, Error)> {
        let (n, m) = (self.times.len(), self.m);
        let lo = samples.start.saturating_sub(1).min(n.saturating_sub(3));
        let hi = samples.end.max(2).min(n - 1);
        steps.clear();
        steps.resize((hi - lo) * m, Vec3::zero());
        if !simd::with_simd(StepPass {
            seq: *self,
            lo,
            steps,
        }) {
            for k in lo..hi {
                let inv_h = T::one() / self.h(k);
                for j in 0..m {
                    let (a, b) = (self.quat(k * m + j), self.quat((k + 1) * m + j));
                    steps[(k - lo) * m + j] = step_rate(a, b, inv_h).map_err(|e| {
                        let zero_a = a.norm_squared() == T::zero();
                        ((if zero_a { k } else { k + 1 }) * m + j, e)
                    })?;
                }
            }
        }
        let pass = DifferencePass {
            seq: *self,
            samples: samples.clone(),
            lo,
            steps,
            out: &mut *out,
        };
        if !simd::with_simd(pass) {
            // the world-frame rows again, each turned by the checked function
            let world = Sequences {
                body: false,
                ..*self
            };
            simd::with_simd(DifferencePass {
                seq: world,
                samples: samples.clone(),
                lo,
                steps,
                out: &mut *out,
            });
            for i in samples.clone() {
                for j in 0..m {
                    let r = (i - samples.start) * m + j;
                    let w = Vec3::new(out[6 * r], out[6 * r + 1], out[6 * r + 2]);
                    let a = Vec3::new(out[6 * r + 3], out[6 * r + 4], out[6 * r + 5]);
                    let at = |e| (i * m + j, e);
                    let qi = self.quat(i * m + j);
                    let (w, a) = (to_body(qi, w).map_err(at)?, to_body(qi, a).map_err(at)?);
                    out[6 * r..6 * r + 6].copy_from_slice(&[w.x, w.y, w.z, a.x, a.y, a.z]);
                }
            }
        }
        Ok(())
    }
}

/// The numbers `q` as rows of 4 (whole rows only: `q` holds them).
#[inline(always)]
fn quats<T>(q: &[T]) -> &[[T; 4]] {
    q.as_chunks::<4>().0
}

/// The rates of steps `lo .. lo + steps.len() / m` by [`step_rate_reduced`]; whether all
/// are valid. (The loops walk zipped slices of rows as arrays, so that they have no bounds
/// checks and vectorise: across the steps for one sequence, across the sequences for
/// many.)
struct StepPass<'a, T> {
    seq: Sequences<'a, T>,
    lo: usize,
    steps: &'a mut [Vec3<T>],
}

impl<T: Real> Kernel for StepPass<'_, T> {
    type Output = bool;
    #[inline(always)]
    fn run<S: Isa>(self) -> bool {
        let (seq, m, lo) = (self.seq, self.seq.m, self.lo);
        let count = self.steps.len() / m;
        let (t0, t1) = (
            &seq.times[lo..lo + count],
            &seq.times[lo + 1..lo + count + 1],
        );
        let qa = quats(&seq.q[4 * lo * m..4 * (lo + count) * m]);
        let qb = quats(&seq.q[4 * (lo + 1) * m..4 * (lo + count + 1) * m]);
        let mut valid = true;
        if m == 1 {
            valid = step_rates(qa, qb, t0, t1, self.steps);
        } else {
            let rows = qa.chunks_exact(m).zip(qb.chunks_exact(m));
            let times = t0.iter().zip(t1);
            for (row, ((ra, rb), (t0, t1))) in self.steps.chunks_exact_mut(m).zip(rows.zip(times)) {
                valid &= step_rates_row(ra, rb, T::one() / (*t1 - *t0), row);
            }
        }
        valid
    }
}

/// The rates of the steps from `qa` to `qb` over `t1 − t0` into `steps` (one sequence);
/// whether all are valid. A function of its own so that `steps` is a `&mut` argument,
/// known not to alias the inputs (without that LLVM did not vectorise the loop), and the
/// slices are cut to one length (no bounds checks).
#[inline(always)]
fn step_rates<T: Real>(
    qa: &[[T; 4]],
    qb: &[[T; 4]],
    t0: &[T],
    t1: &[T],
    steps: &mut [Vec3<T>],
) -> bool {
    let c = steps.len();
    let (qa, qb, t0, t1) = (&qa[..c], &qb[..c], &t0[..c], &t1[..c]);
    let mut valid = true;
    for k in 0..c {
        let (a, b) = (Quat::from_array(qa[k]), Quat::from_array(qb[k]));
        let (w, ok) = step_rate_reduced(a, b, T::one() / (t1[k] - t0[k]));
        steps[k] = w;
        valid &= ok;
    }
    valid
}

/// [`step_rates`] for one step of many sequences (`inv_h` for all).
#[inline(always)]
fn step_rates_row<T: Real>(qa: &[[T; 4]], qb: &[[T; 4]], inv_h: T, steps: &mut [Vec3<T>]) -> bool {
    let c = steps.len();
    let (qa, qb) = (&qa[..c], &qb[..c]);
    let mut valid = true;
    for k in 0..c {
        let (a, b) = (Quat::from_array(qa[k]), Quat::from_array(qb[k]));
        let (w, ok) = step_rate_reduced(a, b, inv_h);
        steps[k] = w;
        valid &= ok;
    }
    valid
}

/// The interior rows of one sequence into `out`: the central differences of the rates
/// `before` and `after` each sample (the samples at `t1`, between `t0` and `t2`), turned
/// into the body's axes of `q` when `body`; whether every such rotation was valid. (A
/// function of its own for the reasons of [`step_rates`].)
#[inline(always)]
fn differences_one<T: Real>(
    q: &[[T; 4]],
    before: &[Vec3<T>],
    after: &[Vec3<T>],
    (t0, t1, t2): (&[T], &[T], &[T]),
    body: bool,
    out: &mut [[T; 6]],
) -> bool {
    let c = out.len();
    let (q, before, after) = (&q[..c], &before[..c], &after[..c]);
    let (t0, t1, t2) = (&t0[..c], &t1[..c], &t2[..c]);
    let mut valid = true;
    for k in 0..c {
        let (w, acc) = central_difference(before[k], after[k], t1[k] - t0[k], t2[k] - t1[k]);
        valid &= put_row(&mut out[k], w, acc, q[k], body);
    }
    valid
}

/// [`differences_one`] for one sample of many sequences, with the steps `h1` before and
/// `h2` after it.
#[inline(always)]
fn differences_row<T: Real>(
    q: &[[T; 4]],
    before: &[Vec3<T>],
    after: &[Vec3<T>],
    (h1, h2): (T, T),
    body: bool,
    out: &mut [[T; 6]],
) -> bool {
    let c = out.len();
    let (q, before, after) = (&q[..c], &before[..c], &after[..c]);
    let mut valid = true;
    for k in 0..c {
        let (w, acc) = central_difference(before[k], after[k], h1, h2);
        valid &= put_row(&mut out[k], w, acc, q[k], body);
    }
    valid
}

/// The rows of `samples` from the step rates (and, in the body frame, turned into the
/// body's axes by [`to_body_reduced`]); whether every rotation into the body was valid.
struct DifferencePass<'a, T> {
    seq: Sequences<'a, T>,
    samples: core::ops::Range<usize>,
    lo: usize,
    steps: &'a [Vec3<T>],
    out: &'a mut [T],
}

/// One row of 6: the velocity `w` and acceleration `a`, in the body's axes of `q` when
/// `body`; whether that rotation was valid.
#[inline(always)]
fn put_row<T: Real>(r: &mut [T; 6], w: Vec3<T>, a: Vec3<T>, q: [T; 4], body: bool) -> bool {
    let q = Quat::from_array(q);
    let (w, a, ok) = if body {
        let ((w, ok_w), (a, ok_a)) = (to_body_reduced(q, w), to_body_reduced(q, a));
        (w, a, ok_w & ok_a)
    } else {
        (w, a, true)
    };
    *r = [w.x, w.y, w.z, a.x, a.y, a.z];
    ok
}

impl<T: Real> Kernel for DifferencePass<'_, T> {
    type Output = bool;
    #[inline(always)]
    fn run<S: Isa>(self) -> bool {
        let (seq, m, lo, steps) = (self.seq, self.seq.m, self.lo, self.steps);
        let (n, body, first) = (seq.times.len(), seq.body, self.samples.start);
        let out = self.out.as_chunks_mut::<6>().0;
        let mut valid = true;
        // the interior samples [a, b): central differences of the steps before and after
        let (a, b) = (self.samples.start.max(1), self.samples.end.min(n - 1));
        if a < b {
            let q = quats(&seq.q[4 * a * m..4 * b * m]);
            let rows = &mut out[(a - first) * m..(b - first) * m];
            let (t0, t1, t2) = (
                &seq.times[a - 1..b - 1],
                &seq.times[a..b],
                &seq.times[a + 1..b + 1],
            );
            let before = &steps[(a - 1 - lo) * m..(b - 1 - lo) * m];
            let after = &steps[(a - lo) * m..(b - lo) * m];
            if m == 1 {
                valid &= differences_one(q, before, after, (t0, t1, t2), body, rows);
            } else {
                let samples = rows.chunks_exact_mut(m).zip(q.chunks_exact(m));
                let sides = before.chunks_exact(m).zip(after.chunks_exact(m));
                for (((o, qi), (p, nx)), ((t0, t1), t2)) in
                    samples.zip(sides).zip(t0.iter().zip(t1).zip(t2))
                {
                    valid &= differences_row(qi, p, nx, (*t1 - *t0, *t2 - *t1), body, o);
                }
            }
        }
        // the end samples: the first or last step's rate, the neighbour's acceleration
        let row = |k: usize, j: usize| steps[(k - lo) * m + j];
        for i in [0, n - 1] {
            if !self.samples.contains(&i) {
                continue;
            }
            let (end, c) = if i == 0 { (0, 1) } else { (n - 2, n - 2) };
            for j in 0..m {
                let acc = if n > 2 {
                    central_difference(row(c - 1, j), row(c, j), seq.h(c - 1), seq.h(c)).1
                } else {
                    Vec3::zero()
                };
                let qj = quats(seq.q)[i * m + j];
                valid &= put_row(&mut out[(i - first) * m + j], row(end, j), acc, qj, body);
            }
        }
        valid
    }
}
