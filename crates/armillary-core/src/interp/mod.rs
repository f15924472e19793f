//! Interpolation: generating the in-between frames (the lecture's second half).
//!
//! - [`quaternion`]: nlerp, slerp (short or long way), squad and its control points, sign
//!   "unflipping", and [`quaternion::SquadSpline`] through N timed key orientations.
//! - [`rotation_spline`]: a C² alternative (scipy's `RotationSpline` method).
//! - [`catmull_rom`]: Catmull–Rom position curves (uniform, centripetal, chordal; tension;
//!   open or closed), tangents, arc-length reparameterisation, parallel-transport frames.
//! - [`track`]: keyframe tracks (step, linear, cubic) with clamp/loop/ping-pong wrapping.
//! - [`path`]: path-controlled translation and rotation along a Catmull–Rom curve.
//! - [`euler`]: component-wise Euler blending and unwrapping (for teaching the pitfall).
//!
//! Times and parameters are `f64`-like `T: Real`; angles are radians.

pub mod catmull_rom;
pub mod euler;
pub mod path;
pub mod quaternion;
pub mod rotation_spline;
pub mod track;

use crate::batch::{BatchError, BatchResult};
use crate::{Error, Quat, Real, Result};
use rayon::prelude::*;

/// Samples per gather-and-interpolate pass of [`sample_chunked`] (the gathered keys stay in
/// the core's caches).
const SAMPLE_CHUNK: usize = 4096;

/// Runs `run(times, out)` over chunks of [`SAMPLE_CHUNK`] times (rows of 4 in `out`), in
/// parallel when there are several; the two-pass samplers of the rotation splines gather the
/// keys of a chunk, then interpolate the whole chunk with a vectorised batch kernel.
pub(crate) fn sample_chunked<T: Real>(
    ts: &[T],
    out: &mut [T],
    run: impl Fn(&[T], &mut [T]) -> BatchResult + Sync,
) -> BatchResult {
    if out.len() != 4 * ts.len() {
        return Err(BatchError {
            index: None,
            error: Error::Invalid {
                arg: "out",
                detail: format!("holds {} numbers for {} times", out.len(), ts.len()),
            },
        });
    }
    if ts.len() <= SAMPLE_CHUNK {
        return run(ts, out);
    }
    out.par_chunks_mut(4 * SAMPLE_CHUNK)
        .zip(ts.par_chunks(SAMPLE_CHUNK))
        .try_for_each(|(o, t)| run(t, o))
}

/// Checks that key times are finite and strictly increasing, and that there are at least
/// `min` of them; the error names `arg`.
pub fn check_times<T: Real>(times: &[T], min: usize, arg: &'static str) -> Result<()> {
    if times.len() < min {
        return Err(Error::Invalid {
            arg,
            detail: format!("at least {min} keys are needed, got {}", times.len()),
        });
    }
    if times.iter().any(|t| !t.is_finite()) {
        return Err(Error::NonFinite { arg });
    }
    if let Some(i) = times.windows(2).position(|w| w[1] <= w[0]) {
        return Err(Error::Invalid {
            arg,
            detail: format!(
                "times must be strictly increasing; times[{}] = {} is not after times[{}] = {}",
                i + 1,
                times[i + 1],
                i,
                times[i]
            ),
        });
    }
    Ok(())
}

/// Checks key times (at least `min`, strictly increasing) and that there is one finite,
/// non-zero quaternion per time; returns the keys normalised. Errors name `arg`.
pub fn unit_keys<T: Real>(
    times: &[T],
    keys: &[Quat<T>],
    min: usize,
    arg: &'static str,
) -> Result<Vec<Quat<T>>> {
    check_times(times, min, "times")?;
    if keys.len() != times.len() {
        return Err(Error::Invalid {
            arg,
            detail: format!("{} rotations for {} times", keys.len(), times.len()),
        });
    }
    keys.iter()
        .map(|k| {
            if !k.is_finite() {
                return Err(Error::NonFinite { arg });
            }
            k.try_normalize().ok_or(Error::ZeroLength { arg })
        })
        .collect()
}

/// The segment `i` with `times[i] ≤ t < times[i+1]` (the last segment for `t ≥ times[n−1]`,
/// the first for `t < times[0]`) and the local parameter `u = (t − times[i]) / Δ` (not clamped).
/// `times` must hold at least two strictly increasing values.
pub fn locate<T: Real>(times: &[T], t: T) -> (usize, T) {
    let n = times.len();
    // partition_point: number of times ≤ t
    let k = times.partition_point(|x| *x <= t);
    let i = k.saturating_sub(1).min(n - 2);
    let u = (t - times[i]) / (times[i + 1] - times[i]);
    (i, u)
}
