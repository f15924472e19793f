//! `armillary.batch`'s compiled kernels: every function takes C-contiguous, native-order
//! arrays of one float dtype (float32 or float64, chosen by `out`) and writes into `out`.
//!
//! No math here and no shape logic: `python/armillary/batch.py` converts dtypes, checks and
//! broadcasts shapes, allocates `out`, and calls these `batch_*` functions. Each call borrows
//! the buffers, releases the GIL and runs the core kernel (`armillary_core::batch`), which
//! splits large arrays across threads.

use armillary_core::batch::{
    interp as bi, mean as bm, rotation as br, transform as bt, BatchError,
};
use armillary_core::rotation::euler::EulerSequence;
use armillary_core::Real;
use numpy::{Element, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::args::OrValueError;

fn batch_error(e: BatchError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

fn seq_arg(seq: &str) -> PyResult<EulerSequence> {
    EulerSequence::parse(seq).or_value_error()
}

/// Borrows the inputs as slices of `T` and `out` mutably, releases the GIL and runs `kernel`.
fn run<T, F>(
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
    let slices = arrays
        .iter()
        .zip(inputs)
        .map(|(a, (_, name))| {
            a.as_slice()
                .map_err(|_| PyValueError::new_err(format!("{name} must be C-contiguous")))
        })
        .collect::<PyResult<Vec<&[T]>>>()?;
    let mut w = out
        .try_readwrite()
        .map_err(|_| PyValueError::new_err("out must be writeable and not alias an input"))?;
    let o = w
        .as_slice_mut()
        .map_err(|_| PyValueError::new_err("out must be C-contiguous"))?;
    if o.len() < SMALL {
        // releasing and re-taking the GIL costs more than a small kernel
        kernel(&slices, o).map_err(batch_error)
    } else {
        py.detach(|| kernel(&slices, o)).map_err(batch_error)
    }
}

/// Output sizes (numbers) below which a kernel runs without releasing the GIL.
const SMALL: usize = 4096;

/// Calls `run` with `T = f64` or `f32`, whichever `out` holds; the same body for both.
macro_rules! dispatch {
    ($py:expr, [$($inp:expr),*], $out:expr, |$x:ident, $o:ident| $body:expr) => {{
        let inputs = [$(($inp, stringify!($inp))),*];
        if let Ok(o) = $out.cast::<PyArrayDyn<f64>>() {
            run::<f64, _>($py, &inputs, o, |$x: &[&[f64]], $o: &mut [f64]| $body)
        } else if let Ok(o) = $out.cast::<PyArrayDyn<f32>>() {
            run::<f32, _>($py, &inputs, o, |$x: &[&[f32]], $o: &mut [f32]| $body)
        } else {
            Err(PyTypeError::new_err("out must be a float32 or float64 numpy array"))
        }
    }};
}

/// Declares a `batch_<name>(inputs..., out)` pyfunction over a kernel taking the input
/// slices in order and then `out`.
macro_rules! simple {
    ($name:ident, $kernel:path, [$($inp:ident),*]) => {
        #[pyfunction]
        fn $name(
            py: Python<'_>,
            $($inp: &Bound<'_, PyAny>,)*
            out: &Bound<'_, PyAny>,
        ) -> PyResult<()> {
            #[allow(unused_assignments, unused_mut)]
            {
                dispatch!(py, [$($inp),*], out, |x, o| {
                    let mut k = 0usize;
                    $(let $inp = x[k]; k += 1;)*
                    let _ = k;
                    $kernel($($inp,)* o)
                })
            }
        }
    };
}

simple!(batch_unity_euler_to_quat, br::unity_euler_to_quat, [angles]);
simple!(batch_quat_to_unity_euler, br::quat_to_unity_euler, [q]);
simple!(batch_quat_to_matrix, br::quat_to_matrix, [q]);
simple!(batch_quat_multiply, br::quat_multiply, [a, b]);
simple!(batch_quat_inverse, br::quat_inverse, [q]);
simple!(batch_quat_conjugate, br::quat_conjugate, [q]);
simple!(batch_quat_normalize, br::quat_normalize, [q]);
simple!(batch_quat_rotate, br::quat_rotate, [q, v]);
simple!(batch_quat_exp, br::quat_exp, [q]);
simple!(batch_quat_log, br::quat_log, [q]);
simple!(batch_from_to_rotation, br::from_to_rotation, [a, b]);
simple!(batch_look_rotation, br::look_rotation, [forward, up]);
simple!(batch_quat_slerp, bi::quat_slerp, [p, q, t]);
simple!(batch_quat_nlerp, bi::quat_nlerp, [p, q, t]);
simple!(batch_quat_squad, bi::quat_squad, [q0, q1, a0, b0, t]);
simple!(batch_trs_matrix, bt::trs_matrix, [t, q, s]);
simple!(batch_transform_vectors, bt::transform_vectors, [m, v]);
simple!(batch_affine_inverse, bt::affine_inverse, [m]);
simple!(batch_quat_from_mrp, br::quat_from_mrp, [mrp]);
simple!(batch_quat_as_mrp, br::quat_as_mrp, [q]);
simple!(batch_quat_magnitude, br::quat_magnitude, [q]);
simple!(batch_quat_canonical, br::quat_canonical, [q]);
simple!(batch_quat_mean, bm::quat_mean, [q, weights]);
simple!(batch_align_vectors, bm::align_vectors, [a, b, weights]);

#[pyfunction]
fn batch_quat_to_davenport(
    py: Python<'_>,
    q: &Bound<'_, PyAny>,
    axes: &Bound<'_, PyAny>,
    extrinsic: bool,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch!(py, [q, axes], out, |x, o| bm::quat_to_davenport(
        x[0], x[1], extrinsic, o
    ))
}

#[pyfunction]
fn batch_quat_from_euler(
    py: Python<'_>,
    angles: &Bound<'_, PyAny>,
    seq: &str,
    degrees: bool,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    let s = seq_arg(seq)?;
    dispatch!(py, [angles], out, |x, o| br::quat_from_euler(
        x[0], s, degrees, o
    ))
}

#[pyfunction]
fn batch_quat_to_euler(
    py: Python<'_>,
    q: &Bound<'_, PyAny>,
    seq: &str,
    degrees: bool,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    let s = seq_arg(seq)?;
    dispatch!(py, [q], out, |x, o| br::quat_to_euler(x[0], s, degrees, o))
}

#[pyfunction]
#[pyo3(signature = (m, tol, out))]
fn batch_matrix_to_quat(
    py: Python<'_>,
    m: &Bound<'_, PyAny>,
    tol: Option<f64>,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch!(py, [m], out, |x, o| br::matrix_to_quat(
        x[0],
        tol.map(Real::lit),
        o
    ))
}

#[pyfunction]
fn batch_quat_to_rotvec(
    py: Python<'_>,
    q: &Bound<'_, PyAny>,
    degrees: bool,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch!(py, [q], out, |x, o| br::quat_to_rotvec(x[0], degrees, o))
}

#[pyfunction]
fn batch_rotvec_to_quat(
    py: Python<'_>,
    rotvec: &Bound<'_, PyAny>,
    degrees: bool,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch!(py, [rotvec], out, |x, o| br::rotvec_to_quat(
        x[0], degrees, o
    ))
}

#[pyfunction]
fn batch_transform_points(
    py: Python<'_>,
    m: &Bound<'_, PyAny>,
    p: &Bound<'_, PyAny>,
    projective: bool,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch!(py, [m, p], out, |x, o| bt::transform_points(
        x[0], x[1], projective, o
    ))
}

#[pyfunction]
fn batch_quat_to_axis_angle(
    py: Python<'_>,
    q: &Bound<'_, PyAny>,
    degrees: bool,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch!(py, [q], out, |x, o| {
        armillary_core::batch::axis_angle::quat_to_axis_angle(x[0], degrees, o)
    })
}

#[pyfunction]
fn batch_axis_angle_to_quat(
    py: Python<'_>,
    axis_angle: &Bound<'_, PyAny>,
    degrees: bool,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch!(py, [axis_angle], out, |x, o| {
        armillary_core::batch::axis_angle::axis_angle_to_quat(x[0], degrees, o)
    })
}

/// Adds the `batch_*` kernels to the extension module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(batch_quat_from_euler, m)?)?;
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
    m.add_function(wrap_pyfunction!(batch_quat_from_mrp, m)?)?;
    m.add_function(wrap_pyfunction!(batch_quat_as_mrp, m)?)?;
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

simple!(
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
    dispatch!(py, [a, b, weights], out, |x, o| {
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
    dispatch!(py, [m], out, |x, o| {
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
