//! `armillary.batch`'s compiled kernels. No math here: each `batch_*` function borrows the
//! buffers, releases the GIL for large outputs and runs the core kernel
//! (`armillary_core::batch`), which splits large arrays across threads.
//!
//! The element-wise ones take the arguments as the user gave them and run at once when
//! they need no conversion ([`run`]: C-contiguous native float arrays of one dtype whose
//! batch shapes are equal or absent), allocating `out` when it is not given; otherwise they
//! return `None`, and `python/armillary/batch.py` converts dtypes, broadcasts, checks and
//! reports errors, then calls them again with prepared arrays. So a valid call costs one
//! Python call into Rust (about 0.4 µs for one row) and no per-argument Python checks. The
//! grouped kernels that `armillary.Rotation` calls (means, vector alignment, Davenport
//! angles) take prepared arrays only ([`run_into`]).

use armillary_core::batch::{
    interp as bi, mean as bm, rotation as br, transform as bt, BatchError,
};
use armillary_core::rotation::euler::EulerSequence;
use armillary_core::Real;
use numpy::{Element, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyInt};

use crate::args::OrValueError;

fn batch_error(e: BatchError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

fn seq_arg(seq: &str) -> PyResult<EulerSequence> {
    EulerSequence::parse(seq).or_value_error()
}

/// The trailing shapes of the arguments (the shape of one object).
const Q: &[usize] = &[4];
const V: &[usize] = &[3];
const M3: &[usize] = &[3, 3];
const M4: &[usize] = &[4, 4];
/// A number per element (`t`, a magnitude).
const NUM: &[usize] = &[];

/// One argument of a kernel: the object, its name, the trailing shape of one element.
type Input<'a, 'py> = (&'a Bound<'py, PyAny>, &'static str, &'static [usize]);

/// Runs `kernel` on the buffers of `inputs` and `out` when they need no conversion, and
/// returns `out` (allocated when `None`); returns `None` when they need any, for
/// `python/armillary/batch.py` to convert, broadcast, check and call again.
///
/// "No conversion" is: every array argument an exact `numpy.ndarray` of the native
/// float `T`, C-contiguous, with the trailing shape of its kind and either the common
/// batch shape or none (one object, which the kernel broadcasts); a per-element number
/// (trailing shape `()`) may also be a Python `float` or an `int` of at most 2⁵³; `out`,
/// if given, an exact writeable `T` array of the result's shape, C-contiguous, not
/// overlapping an input (rust-numpy's borrow check). Large outputs are computed without
/// the GIL, split across threads by the core.
fn run<'py, T, F>(
    py: Python<'py>,
    inputs: &[Input<'_, 'py>],
    out: Option<&Bound<'py, PyAny>>,
    out_trailing: &[usize],
    kernel: F,
) -> PyResult<Option<Bound<'py, PyArrayDyn<T>>>>
where
    T: Element + Real,
    F: FnOnce(&[&[T]], &mut [T]) -> Result<(), BatchError> + Send,
{
    let mut batch: &[usize] = &[];
    let mut arrays = Vec::with_capacity(inputs.len());
    let mut numbers: Vec<[T; 1]> = Vec::new();
    // Which input each slice comes from: an array, or the k-th number.
    let mut from: Vec<Result<usize, usize>> = Vec::with_capacity(inputs.len());
    for (obj, _, trailing) in inputs {
        if let Ok(a) = obj.cast_exact::<PyArrayDyn<T>>() {
            let shape = a.shape();
            let Some(k) = shape.len().checked_sub(trailing.len()) else {
                return Ok(None);
            };
            if &shape[k..] != *trailing || !a.is_c_contiguous() {
                return Ok(None);
            }
            if k > 0 {
                if batch.is_empty() {
                    batch = &shape[..k];
                } else if batch != &shape[..k] {
                    return Ok(None);
                }
            }
            from.push(Ok(arrays.len()));
            arrays.push(a.try_readonly().ok());
        } else if trailing.is_empty() && (obj.is_exact_instance_of::<PyFloat>() || small_int(obj)) {
            from.push(Err(numbers.len()));
            numbers.push([T::lit(obj.extract::<f64>()?)]);
        } else {
            return Ok(None);
        }
    }
    let Some(arrays) = arrays.into_iter().collect::<Option<Vec<_>>>() else {
        return Ok(None); // an input is being written by another call
    };
    let batch = batch.to_vec();
    let shape: Vec<usize> = batch.iter().chain(out_trailing).copied().collect();
    let target = match out {
        // SAFETY: a new array of `shape`; the kernel writes every element before it is
        // returned (on error it is dropped unread).
        None => unsafe { PyArrayDyn::<T>::new(py, shape, false) },
        Some(o) => match o.cast_exact::<PyArrayDyn<T>>() {
            Ok(o) if o.shape() == shape.as_slice() && o.is_c_contiguous() => o.clone(),
            _ => return Ok(None),
        },
    };
    // (`as_slice` also refuses a misaligned buffer, e.g. a view at an odd byte offset)
    let mut slices = Vec::with_capacity(from.len());
    for f in &from {
        slices.push(match *f {
            Ok(i) => match arrays[i].as_slice() {
                Ok(x) => x,
                Err(_) => return Ok(None),
            },
            Err(k) => &numbers[k][..],
        });
    }
    // fails for a read-only `out` or one that rust-numpy sees overlap an input (borrowed
    // above: views of one base array)
    let Ok(mut w) = target.try_readwrite() else {
        return Ok(None);
    };
    let Ok(o) = w.as_slice_mut() else {
        return Ok(None);
    };
    // Arrays over the same memory with different base objects (two `np.frombuffer` of one
    // buffer) are not seen by the borrow check: compare the address ranges.
    let span = |x: &[T]| {
        let p = x.as_ptr() as usize;
        p..p + core::mem::size_of_val(x)
    };
    let out_span = span(o);
    if slices.iter().any(|x| {
        let r = span(x);
        r.start < out_span.end && out_span.start < r.end
    }) {
        return Ok(None);
    }
    if o.len() < SMALL {
        // releasing and re-taking the GIL costs more than a small kernel
        kernel(&slices, o).map_err(batch_error)?;
    } else {
        py.detach(|| kernel(&slices, o)).map_err(batch_error)?;
    }
    drop(w);
    Ok(Some(target))
}

/// Whether `obj` is a Python `int` that converts to a float exactly (|n| ≤ 2⁵³).
fn small_int(obj: &Bound<'_, PyAny>) -> bool {
    obj.is_exact_instance_of::<PyInt>()
        && obj
            .extract::<i64>()
            .is_ok_and(|n| n.unsigned_abs() <= 1 << 53)
}

/// Output sizes (numbers) below which a kernel runs without releasing the GIL.
const SMALL: usize = 4096;

/// The strict runner of the kernels whose rows are not one element each (the means and
/// vector alignments over groups, Davenport angles), which only `armillary.Rotation` calls
/// with prepared arrays: every input an array of `out`'s dtype, C-contiguous; errors
/// otherwise.
fn run_into<T, F>(
    py: Python<'_>,
    inputs: &[(&Bound<'_, PyAny>, &str)],
    out: &Bound<'_, PyArrayDyn<T>>,
    kernel: F,
) -> PyResult<()>
where
    T: Element + Real,
    F: FnOnce(&[&[T]], &mut [T]) -> Result<(), BatchError> + Send,
{
    let arrays = inputs
        .iter()
        .map(|(a, name)| {
            a.extract::<PyReadonlyArrayDyn<'_, T>>().map_err(|_| {
                PyTypeError::new_err(format!("{name} must be an array of the dtype of out"))
            })
        })
        .collect::<PyResult<Vec<_>>>()?;
    // a misaligned or non-contiguous input is copied (Rotation passes what NumPy made)
    let copies: Vec<Option<Vec<T>>> = arrays
        .iter()
        .map(|a| match a.as_slice() {
            Ok(_) => None,
            Err(_) => Some(a.as_array().iter().copied().collect()),
        })
        .collect();
    let slices = arrays
        .iter()
        .zip(&copies)
        .map(|(a, c)| match c {
            Some(c) => c.as_slice(),
            None => a.as_slice().unwrap_or(&[]),
        })
        .collect::<Vec<&[T]>>();
    let mut w = out
        .try_readwrite()
        .map_err(|_| PyValueError::new_err("out must be writeable and not alias an input"))?;
    let o = w
        .as_slice_mut()
        .map_err(|_| PyValueError::new_err("out must be C-contiguous and aligned"))?;
    if o.len() < SMALL {
        kernel(&slices, o).map_err(batch_error)
    } else {
        py.detach(|| kernel(&slices, o)).map_err(batch_error)
    }
}

/// [`run_into`] with `T = f64` or `f32`, whichever `out` holds.
macro_rules! dispatch_into {
    ($py:expr, [$($inp:expr),*], $out:expr, |$x:ident, $o:ident| $body:expr) => {{
        let inputs = [$(($inp, stringify!($inp))),*];
        if let Ok(o) = $out.cast::<PyArrayDyn<f64>>() {
            run_into::<f64, _>($py, &inputs, o, |$x: &[&[f64]], $o: &mut [f64]| $body)
        } else if let Ok(o) = $out.cast::<PyArrayDyn<f32>>() {
            run_into::<f32, _>($py, &inputs, o, |$x: &[&[f32]], $o: &mut [f32]| $body)
        } else {
            Err(PyTypeError::new_err("out must be a float32 or float64 numpy array"))
        }
    }};
}

/// Calls `run` with `T = f64` or `f32`, whichever the first argument holds (any other
/// first argument: `None`, the general path); the same body for both.
macro_rules! dispatch {
    ($py:expr, [$($inp:ident : $shape:expr),*], $out:expr, $out_shape:expr, |$x:ident, $o:ident| $body:expr) => {{
        let inputs: &[Input<'_, '_>] = &[$((&$inp, stringify!($inp), $shape)),*];
        let first = inputs[0].0;
        if first.cast_exact::<PyArrayDyn<f64>>().is_ok() {
            run::<f64, _>($py, inputs, $out, $out_shape, |$x: &[&[f64]], $o: &mut [f64]| $body)
                .map(|r| r.map(|a| a.into_any()))
        } else if first.cast_exact::<PyArrayDyn<f32>>().is_ok() {
            run::<f32, _>($py, inputs, $out, $out_shape, |$x: &[&[f32]], $o: &mut [f32]| $body)
                .map(|r| r.map(|a| a.into_any()))
        } else {
            Ok(None)
        }
    }};
}

/// `kernel(x[0], x[1], …, o)`: the input slices `x` bound to the names `inp…` in order.
macro_rules! by_position {
    ($kernel:path, $x:ident, $o:ident, [$($inp:ident),*]) => {{
        #[allow(unused_assignments, unused_mut)]
        let mut k = 0usize;
        $(let $inp = $x[k]; k += 1;)*
        let _ = k;
        $kernel($($inp,)* $o)
    }};
}

/// The return type of the element-wise kernels: `out` (allocated if not given), or `None`
/// for the general path (see [`run`]).
type Fast<'py> = PyResult<Option<Bound<'py, PyAny>>>;

/// Declares a `batch_<name>(inputs..., out)` pyfunction over a kernel taking the input
/// slices in order and then `out`, with the inputs' and the output's trailing shapes.
macro_rules! simple {
    ($name:ident, $kernel:path, [$($inp:ident : $shape:expr),*] -> $out_shape:expr) => {
        #[pyfunction]
        #[pyo3(signature = ($($inp,)* out = None))]
        fn $name<'py>(
            py: Python<'py>,
            $($inp: Bound<'py, PyAny>,)*
            out: Option<Bound<'py, PyAny>>,
        ) -> Fast<'py> {
            dispatch!(py, [$($inp: $shape),*], out.as_ref(), $out_shape, |x, o| {
                by_position!($kernel, x, o, [$($inp),*])
            })
        }
    };
}

simple!(batch_unity_euler_to_quat, br::unity_euler_to_quat, [angles: V] -> Q);
simple!(batch_quat_to_unity_euler, br::quat_to_unity_euler, [q: Q] -> V);
simple!(batch_quat_to_matrix, br::quat_to_matrix, [q: Q] -> M3);
simple!(batch_quat_multiply, br::quat_multiply, [a: Q, b: Q] -> Q);
simple!(batch_quat_inverse, br::quat_inverse, [q: Q] -> Q);
simple!(batch_quat_conjugate, br::quat_conjugate, [q: Q] -> Q);
simple!(batch_quat_normalize, br::quat_normalize, [q: Q] -> Q);
simple!(batch_quat_rotate, br::quat_rotate, [q: Q, v: V] -> V);
simple!(batch_quat_exp, br::quat_exp, [q: Q] -> Q);
simple!(batch_quat_log, br::quat_log, [q: Q] -> Q);
simple!(batch_from_to_rotation, br::from_to_rotation, [a: V, b: V] -> Q);
simple!(batch_look_rotation, br::look_rotation, [forward: V, up: V] -> Q);
simple!(batch_quat_slerp, bi::quat_slerp, [p: Q, q: Q, t: NUM] -> Q);
simple!(batch_quat_nlerp, bi::quat_nlerp, [p: Q, q: Q, t: NUM] -> Q);
simple!(batch_quat_squad, bi::quat_squad, [q0: Q, q1: Q, a0: Q, b0: Q, t: NUM] -> Q);
simple!(batch_trs_matrix, bt::trs_matrix, [t: V, q: Q, s: V] -> M4);
simple!(batch_transform_vectors, bt::transform_vectors, [m: M4, v: V] -> V);
simple!(batch_affine_inverse, bt::affine_inverse, [m: M4] -> M4);
simple!(batch_mrp_to_quat, br::mrp_to_quat, [mrp: V] -> Q);
simple!(batch_quat_to_mrp, br::quat_to_mrp, [q: Q] -> V);
simple!(batch_quat_magnitude, br::quat_magnitude, [q: Q] -> NUM);
simple!(batch_quat_canonical, br::quat_canonical, [q: Q] -> Q);
/// Declares a `batch_<name>(inputs..., out)` pyfunction over a grouped kernel (taking the
/// input slices in order and then `out`), run by the strict [`run_into`].
macro_rules! strict {
    ($name:ident, $kernel:path, [$($inp:ident),*]) => {
        #[pyfunction]
        fn $name(
            py: Python<'_>,
            $($inp: &Bound<'_, PyAny>,)*
            out: &Bound<'_, PyAny>,
        ) -> PyResult<()> {
            dispatch_into!(py, [$($inp),*], out, |x, o| by_position!($kernel, x, o, [$($inp),*]))
        }
    };
}

// means over groups of rows and the alignment of one set of vector pairs (Rotation)
strict!(batch_quat_mean, bm::quat_mean, [q, weights]);
strict!(batch_align_vectors, bm::align_vectors, [a, b, weights]);

/// Davenport angles of quaternions about (per-row) axes (`armillary.Rotation.as_davenport`).
#[pyfunction]
fn batch_quat_to_davenport(
    py: Python<'_>,
    q: &Bound<'_, PyAny>,
    axes: &Bound<'_, PyAny>,
    extrinsic: bool,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch_into!(py, [q, axes], out, |x, o| bm::quat_to_davenport(
        x[0], x[1], extrinsic, o
    ))
}

#[pyfunction]
#[pyo3(signature = (angles, seq, degrees, out = None))]
fn batch_euler_to_quat<'py>(
    py: Python<'py>,
    angles: Bound<'py, PyAny>,
    seq: &str,
    degrees: bool,
    out: Option<Bound<'py, PyAny>>,
) -> Fast<'py> {
    let s = seq_arg(seq)?;
    dispatch!(py, [angles: V], out.as_ref(), Q, |x, o| br::euler_to_quat(
        x[0], s, degrees, o
    ))
}

#[pyfunction]
#[pyo3(signature = (q, seq, degrees, out = None))]
fn batch_quat_to_euler<'py>(
    py: Python<'py>,
    q: Bound<'py, PyAny>,
    seq: &str,
    degrees: bool,
    out: Option<Bound<'py, PyAny>>,
) -> Fast<'py> {
    let s = seq_arg(seq)?;
    dispatch!(py, [q: Q], out.as_ref(), V, |x, o| br::quat_to_euler(
        x[0], s, degrees, o
    ))
}

#[pyfunction]
#[pyo3(signature = (m, tol, out = None))]
fn batch_matrix_to_quat<'py>(
    py: Python<'py>,
    m: Bound<'py, PyAny>,
    tol: Option<f64>,
    out: Option<Bound<'py, PyAny>>,
) -> Fast<'py> {
    dispatch!(py, [m: M3], out.as_ref(), Q, |x, o| br::matrix_to_quat(
        x[0],
        tol.map(Real::lit),
        o
    ))
}

#[pyfunction]
#[pyo3(signature = (q, degrees, out = None))]
fn batch_quat_to_rotvec<'py>(
    py: Python<'py>,
    q: Bound<'py, PyAny>,
    degrees: bool,
    out: Option<Bound<'py, PyAny>>,
) -> Fast<'py> {
    dispatch!(py, [q: Q], out.as_ref(), V, |x, o| br::quat_to_rotvec(
        x[0], degrees, o
    ))
}

#[pyfunction]
#[pyo3(signature = (rotvec, degrees, out = None))]
fn batch_rotvec_to_quat<'py>(
    py: Python<'py>,
    rotvec: Bound<'py, PyAny>,
    degrees: bool,
    out: Option<Bound<'py, PyAny>>,
) -> Fast<'py> {
    dispatch!(py, [rotvec: V], out.as_ref(), Q, |x, o| br::rotvec_to_quat(
        x[0], degrees, o
    ))
}

#[pyfunction]
#[pyo3(signature = (m, p, projective, out = None))]
fn batch_transform_points<'py>(
    py: Python<'py>,
    m: Bound<'py, PyAny>,
    p: Bound<'py, PyAny>,
    projective: bool,
    out: Option<Bound<'py, PyAny>>,
) -> Fast<'py> {
    dispatch!(py, [m: M4, p: V], out.as_ref(), V, |x, o| {
        bt::transform_points(x[0], x[1], projective, o)
    })
}

#[pyfunction]
#[pyo3(signature = (q, degrees, out = None))]
fn batch_quat_to_axis_angle<'py>(
    py: Python<'py>,
    q: Bound<'py, PyAny>,
    degrees: bool,
    out: Option<Bound<'py, PyAny>>,
) -> Fast<'py> {
    dispatch!(py, [q: Q], out.as_ref(), Q, |x, o| {
        armillary_core::batch::axis_angle::quat_to_axis_angle(x[0], degrees, o)
    })
}

#[pyfunction]
#[pyo3(signature = (axis_angle, degrees, out = None))]
fn batch_axis_angle_to_quat<'py>(
    py: Python<'py>,
    axis_angle: Bound<'py, PyAny>,
    degrees: bool,
    out: Option<Bound<'py, PyAny>>,
) -> Fast<'py> {
    dispatch!(py, [axis_angle: Q], out.as_ref(), Q, |x, o| {
        armillary_core::batch::axis_angle::axis_angle_to_quat(x[0], degrees, o)
    })
}

/// Adds the `batch_*` kernels to the extension module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(batch_euler_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_to_euler, m)?)?;
    m.add_function(wrap_pyfunction!(batch_unity_euler_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_to_unity_euler, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_to_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(batch_matrix_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_multiply, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_inverse, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_conjugate, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_normalize, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_rotate, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_exp, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_log, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_to_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_to_axis_angle, m)?)?;
    m.add_function(wrap_pyfunction!(batch_axis_angle_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(batch_rotvec_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_slerp, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_nlerp, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_squad, m)?)?;
    m.add_function(wrap_pyfunction!(batch_trs_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(batch_transform_points, m)?)?;
    m.add_function(wrap_pyfunction!(batch_transform_vectors, m)?)?;
    m.add_function(wrap_pyfunction!(batch_affine_inverse, m)?)?;
    m.add_function(wrap_pyfunction!(batch_from_to_rotation, m)?)?;
    m.add_function(wrap_pyfunction!(batch_look_rotation, m)?)?;
    m.add_function(wrap_pyfunction!(batch_mrp_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_to_mrp, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_magnitude, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_canonical, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_mean, m)?)?;
    m.add_function(wrap_pyfunction!(batch_align_vectors, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_to_davenport, m)?)?;
    m.add_function(wrap_pyfunction!(batch_align_vectors_with_sensitivity, m)?)?;
    m.add_function(wrap_pyfunction!(batch_align_vectors_primary, m)?)?;
    m.add_function(wrap_pyfunction!(batch_matrix_to_quat_orthogonalized, m)?)?;
    Ok(())
}

// ------------------------------------------------------------------ fitting rotations
// (armillary_core::batch::align: Wahba's problem and the nearest rotation to a matrix)

strict!(
    batch_align_vectors_with_sensitivity,
    armillary_core::batch::align::align_vectors_with_sensitivity,
    [a, b, weights]
);

#[pyfunction]
fn batch_align_vectors_primary(
    py: Python<'_>,
    a: &Bound<'_, PyAny>,
    b: &Bound<'_, PyAny>,
    weights: &Bound<'_, PyAny>,
    primary: usize,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch_into!(py, [a, b, weights], out, |x, o| {
        armillary_core::batch::align::align_vectors_primary(x[0], x[1], x[2], primary, o)
    })
}

/// Runs `matrix_to_quat_orthogonalized`; returns the flat index of the first matrix with a
/// determinant ≤ 0 (the kernel's `NotRotation` error) instead of raising, so that Python
/// can word scipy's message with that matrix; other errors raise `ValueError`.
#[pyfunction]
fn batch_matrix_to_quat_orthogonalized(
    py: Python<'_>,
    m: &Bound<'_, PyAny>,
    out: &Bound<'_, PyAny>,
) -> PyResult<Option<usize>> {
    let mut bad = None;
    dispatch_into!(py, [m], out, |x, o| {
        match armillary_core::batch::align::matrix_to_quat_orthogonalized(x[0], o) {
            Err(BatchError {
                index: Some(i),
                error: armillary_core::Error::NotRotation { .. },
            }) => {
                bad = Some(i);
                Ok(())
            }
            r => r,
        }
    })?;
    Ok(bad)
}
