//! `armillary.batch`'s compiled kernels. No math here: each `batch_*` function borrows the
//! buffers, releases the GIL for large outputs and runs the core kernel
//! (`armillary_core::batch`), which splits large arrays across threads.
//!
//! **One declaration per kernel.** Each element-wise kernel is one line of [`elementwise!`]:
//! its name, its array inputs with the trailing shape of one element, its options, the
//! trailing shape of its result, and the core kernel. That line makes the Python function
//! `_core.batch_<name>(inputs…, options…, out=None)`, its registration, and its two paths:
//!
//! - the **direct path** ([`run`]): arguments that need no conversion (C-contiguous native
//!   float arrays of one dtype whose batch shapes are equal or absent) are computed at once,
//!   into `out` or a new array: one Python call into Rust (about 0.4 µs for one row) and no
//!   per-argument Python checks;
//! - the **general path**, for anything else: the kernel hands its arguments, with their
//!   names and trailing shapes, to `armillary.batch._general` (Python), which converts
//!   dtypes, broadcasts, checks and words the errors, then calls the kernel again with
//!   prepared arrays (`prepared=True`, which must take the direct path).
//!
//! So `armillary.batch`'s public functions are one call each, and the protocol lives in
//! two places only: [`run`] here and `_run` in `python/armillary/batch.py`.
//!
//! The grouped kernels that `armillary.Rotation` calls (means over groups, Davenport angles
//! with per-row axes, the nearest rotations of matrices) take prepared arrays only
//! ([`run_into`]), declared by [`grouped!`].

use armillary_core::batch::{
    axis_angle as ba, interp as bi, mean as bm, rigid as brg, rotation as br, transform as bt,
    BatchError,
};
use armillary_core::rotation::euler::EulerSequence;
use armillary_core::Real;
use numpy::{Element, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyFloat, PyInt, PyTuple};
use pyo3::IntoPyObjectExt;
use std::cell::Cell;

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
/// Exponential coordinates `(ω, v)` of a rigid motion.
const E6: &[usize] = &[6];
/// A dual quaternion `(real xyzw, dual xyzw)`.
const DQ: &[usize] = &[8];
/// Two numbers per element (a margin and a flag).
const TWO: &[usize] = &[2];
/// An affine decomposition: translation 3, quaternion 4, scale 3, shear 3.
const TRSH: &[usize] = &[13];
/// A number per element (`t`, a magnitude).
const NUM: &[usize] = &[];

thread_local! {
    /// Whether [`run`] allocates results 64-byte aligned: set around the calls made for a
    /// library that takes only such memory without a copy (JAX; `_array_api_boundary`).
    static ALIGNED_RESULTS: Cell<bool> = const { Cell::new(false) };
}

/// Whether this thread's kernels allocate their results 64-byte aligned (through
/// `armillary._batch_array_api.aligned_empty`); with `on`, sets it and returns the
/// previous setting.
#[pyfunction]
#[pyo3(signature = (on=None))]
fn _aligned_results(on: Option<bool>) -> bool {
    ALIGNED_RESULTS.with(|c| match on {
        Some(on) => c.replace(on),
        None => c.get(),
    })
}

/// A new C-contiguous result of `shape`: NumPy's allocation, or an aligned one.
fn new_result<'py, T: Element>(
    py: Python<'py>,
    shape: Vec<usize>,
) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
    if ALIGNED_RESULTS.with(Cell::get) {
        static ALIGNED_EMPTY: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
        let f = ALIGNED_EMPTY.get_or_try_init(py, || -> PyResult<Py<PyAny>> {
            Ok(py
                .import("armillary._batch_array_api")?
                .getattr("aligned_empty")?
                .unbind())
        })?;
        let a = f
            .bind(py)
            .call1((PyTuple::new(py, &shape)?, numpy::dtype::<T>(py)))?;
        return Ok(a.cast_into::<PyArrayDyn<T>>()?);
    }
    // SAFETY: a new array of `shape`; the kernel writes every element before it is
    // returned (on error it is dropped unread).
    Ok(unsafe { PyArrayDyn::<T>::new(py, shape, false) })
}

/// One argument of a kernel: the object, its name, the trailing shape of one element.
type Input<'a, 'py> = (&'a Bound<'py, PyAny>, &'static str, &'static [usize]);

/// Runs `kernel` on the buffers of `inputs` and `out` when they need no conversion, and
/// returns `out` (allocated when `None`); returns `None` when they need any, for
/// the general path ([`general`]).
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
        None => new_result::<T>(py, shape)?,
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

/// The general path: `armillary.batch._general(spec, objects, options, out)`, with
/// `objects` the array inputs as the user gave them and `spec` the kernel's
/// `(name, ((input name, trailing shape), …), result's trailing shape)`. It converts,
/// broadcasts and checks them, then calls `_core.<name>` again with prepared arrays and
/// `prepared=True`; its errors (`TypeError`, `ValueError` naming the argument) propagate
/// from here.
fn general<'py>(
    py: Python<'py>,
    spec: &Bound<'py, PyTuple>,
    objects: Bound<'py, PyTuple>,
    options: Bound<'py, PyTuple>,
    out: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    static GENERAL: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
    let f = GENERAL.get_or_try_init(py, || {
        py.import("armillary.batch")?
            .getattr("_general")
            .map(Bound::unbind)
    })?;
    f.bind(py).call1((spec, objects, options, out))
}

/// A kernel's `spec` for [`general`], made once.
fn spec<'py>(
    py: Python<'py>,
    cell: &'static PyOnceLock<Py<PyTuple>>,
    kernel: &'static str,
    inputs: &[Input<'_, 'py>],
    out_trailing: &[usize],
) -> PyResult<Bound<'py, PyTuple>> {
    let spec = cell.get_or_try_init(py, || -> PyResult<Py<PyTuple>> {
        let args = inputs
            .iter()
            .map(|(_, name, trailing)| Ok((*name, PyTuple::new(py, trailing.iter())?)))
            .collect::<PyResult<Vec<_>>>()?;
        let t = (
            kernel,
            PyTuple::new(py, args)?,
            PyTuple::new(py, out_trailing)?,
        );
        Ok(t.into_pyobject(py)?.unbind())
    })?;
    Ok(spec.bind(py).clone())
}

/// The return of the direct path's `run`: `out` (allocated if not given), or `None` when
/// the arguments need the general path.
type Fast<'py> = PyResult<Option<Bound<'py, PyAny>>>;

/// Calls `run` with `T = f64` or `f32`, whichever the first argument holds (any other
/// first argument: `Ok(None)`, the general path), with the same kernel for both.
macro_rules! dispatch {
    ($py:expr, $inputs:expr, $out:expr, $out_shape:expr, |$x:ident, $o:ident| $body:expr) => {{
        let inputs: &[Input<'_, '_>] = $inputs;
        let first = inputs[0].0;
        let fast: Fast<'_> = if first.cast_exact::<PyArrayDyn<f64>>().is_ok() {
            run::<f64, _>(
                $py,
                inputs,
                $out,
                $out_shape,
                |$x: &[&[f64]], $o: &mut [f64]| $body,
            )
            .map(|r| r.map(|a| a.into_any()))
        } else if first.cast_exact::<PyArrayDyn<f32>>().is_ok() {
            run::<f32, _>(
                $py,
                inputs,
                $out,
                $out_shape,
                |$x: &[&[f32]], $o: &mut [f32]| $body,
            )
            .map(|r| r.map(|a| a.into_any()))
        } else {
            Ok(None)
        };
        fast
    }};
}

/// `kernel(x[0], x[1], …, o)`: the input slices `x`, in order, then `o`.
macro_rules! spread {
    ($kernel:expr, $x:ident, $o:ident, [$($inp:ident),+]) => {{
        #[allow(unused_assignments, unused_mut)]
        let mut k = 0usize;
        $(let $inp = $x[k]; k += 1;)+
        let _ = k;
        ($kernel)($($inp,)+ $o)
    }};
}

/// Declares element-wise kernels, one line each:
///
/// `fn name(input: SHAPE, …; option: Type, …) -> SHAPE { setup; } => kernel;`
///
/// `kernel` is called with the input slices in order and then `out` (a core function, or a
/// closure over the options); the optional `{ setup; }` statements run first, e.g. to parse
/// an option. Each line becomes the pyfunction `name(inputs…, options…, out=None, *,
/// prepared=False)`: the direct path, else the general path (module docs); `register` adds
/// them all to the module.
macro_rules! elementwise {
    ($(
        fn $name:ident($($inp:ident : $shape:ident),+ $(; $($opt:ident : $oty:ty),+)?) -> $out_shape:ident
            $({ $($setup:stmt;)* })? => $kernel:expr;
    )+) => {
        $(
            #[pyfunction]
            #[pyo3(signature = ($($inp,)+ $($($opt,)+)? out = None, *, prepared = false))]
            #[allow(clippy::too_many_arguments)] // squad: five inputs, out, prepared
            fn $name<'py>(
                py: Python<'py>,
                $($inp: Bound<'py, PyAny>,)+
                $($($opt: $oty,)+)?
                out: Option<Bound<'py, PyAny>>,
                prepared: bool,
            ) -> PyResult<Bound<'py, PyAny>> {
                $($($setup;)*)?
                let inputs: &[Input<'_, 'py>] = &[$((&$inp, stringify!($inp), $shape)),+];
                if let Some(r) = dispatch!(py, inputs, out.as_ref(), $out_shape, |x, o| {
                    spread!($kernel, x, o, [$($inp),+])
                })? {
                    return Ok(r);
                }
                if prepared {
                    return Err(PyRuntimeError::new_err(concat!(
                        "armillary.batch.", stringify!($name),
                        ": an input or out is being written by another call at the same ",
                        "time (a data race in the caller), or the prepared arrays were refused"
                    )));
                }
                static SPEC: PyOnceLock<Py<PyTuple>> = PyOnceLock::new();
                let spec = spec(py, &SPEC, stringify!($name), inputs, $out_shape)?;
                let objects = PyTuple::new(py, [$(&$inp),+])?;
                let options: Vec<Bound<'py, PyAny>> = vec![$($($opt.into_bound_py_any(py)?,)+)?];
                let options = PyTuple::new(py, options)?;
                general(py, &spec, objects, options, out.as_ref())
            }
        )+

        /// Adds the element-wise kernels to the module.
        fn register_elementwise(m: &Bound<'_, PyModule>) -> PyResult<()> {
            $(m.add_function(wrap_pyfunction!($name, m)?)?;)+
            Ok(())
        }
    };
}

elementwise! {
    fn batch_euler_to_quat(angles: V; seq: &str, degrees: bool) -> Q { let s = seq_arg(seq)?; }
        => |a, o| br::euler_to_quat(a, s, degrees, o);
    fn batch_quat_to_euler(q: Q; seq: &str, degrees: bool) -> V { let s = seq_arg(seq)?; }
        => |q, o| br::quat_to_euler(q, s, degrees, o);
    fn batch_unity_euler_to_quat(angles: V) -> Q => br::unity_euler_to_quat;
    fn batch_quat_to_unity_euler(q: Q) -> V => br::quat_to_unity_euler;
    fn batch_quat_to_matrix(q: Q) -> M3 => br::quat_to_matrix;
    fn batch_matrix_to_quat(m: M3; tol: Option<f64>) -> Q
        => |m, o| br::matrix_to_quat(m, tol.map(Real::lit), o);
    fn batch_quat_multiply(a: Q, b: Q) -> Q => br::quat_multiply;
    fn batch_quat_inverse(q: Q) -> Q => br::quat_inverse;
    fn batch_quat_conjugate(q: Q) -> Q => br::quat_conjugate;
    fn batch_quat_normalize(q: Q) -> Q => br::quat_normalize;
    fn batch_quat_rotate(q: Q, v: V) -> V => br::quat_rotate;
    fn batch_quat_exp(q: Q) -> Q => br::quat_exp;
    fn batch_quat_log(q: Q) -> Q => br::quat_log;
    fn batch_quat_canonical(q: Q) -> Q => br::quat_canonical;
    fn batch_quat_magnitude(q: Q) -> NUM => br::quat_magnitude;
    fn batch_quat_to_rotvec(q: Q; degrees: bool) -> V
        => |q, o| br::quat_to_rotvec(q, degrees, o);
    fn batch_rotvec_to_quat(rotvec: V; degrees: bool) -> Q
        => |r, o| br::rotvec_to_quat(r, degrees, o);
    fn batch_quat_to_axis_angle(q: Q; degrees: bool) -> Q
        => |q, o| ba::quat_to_axis_angle(q, degrees, o);
    fn batch_axis_angle_to_quat(axis_angle: Q; degrees: bool) -> Q
        => |a, o| ba::axis_angle_to_quat(a, degrees, o);
    fn batch_mrp_to_quat(mrp: V) -> Q => br::mrp_to_quat;
    fn batch_quat_to_mrp(q: Q) -> V => br::quat_to_mrp;
    fn batch_quat_slerp(p: Q, q: Q, t: NUM) -> Q => bi::quat_slerp;
    fn batch_quat_nlerp(p: Q, q: Q, t: NUM) -> Q => bi::quat_nlerp;
    fn batch_quat_squad(q0: Q, q1: Q, a0: Q, b0: Q, t: NUM) -> Q => bi::quat_squad;
    fn batch_trs_matrix(t: V, q: Q, s: V) -> M4 => bt::trs_matrix;
    fn batch_transform_points(m: M4, p: V; projective: bool) -> V
        => |m, p, o| bt::transform_points(m, p, projective, o);
    fn batch_transform_vectors(m: M4, v: V) -> V => bt::transform_vectors;
    fn batch_affine_inverse(m: M4) -> M4 => bt::affine_inverse;
    fn batch_decompose_affine(m: M4) -> TRSH => bt::decompose_affine;
    fn batch_from_to_rotation(a: V, b: V) -> Q => br::from_to_rotation;
    fn batch_look_rotation(forward: V, up: V) -> Q => br::look_rotation;
    fn batch_exp_coords_to_matrix(exp_coords: E6) -> M4 => brg::exp_coords_to_matrix;
    fn batch_matrix_to_exp_coords(m: M4) -> E6 => brg::matrix_to_exp_coords;
    fn batch_components_to_matrix(translation: V, q: Q) -> M4 => brg::components_to_matrix;
    fn batch_dual_quat_to_matrix(dual_quat: DQ) -> M4 => brg::dual_quat_to_matrix;
    fn batch_matrix_to_dual_quat(m: M4) -> DQ => brg::matrix_to_dual_quat;
    fn batch_dual_quat_multiply(a: DQ, b: DQ) -> DQ => brg::dual_quat_multiply;
    fn batch_matrix_multiply(a: M4, b: M4) -> M4 => brg::matrix_multiply;
    fn batch_rigid_inverse(m: M4) -> M4 => brg::rigid_inverse;
    fn batch_gimbal_margin(q: Q; seq: &str, tol: f64, degrees: bool) -> TWO
        { let s = seq_arg(seq)?; } => |q, o| br::gimbal_margin(q, s, Real::lit(tol), degrees, o);
}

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

/// Declares grouped kernels, one line each: `fn name(input, …; option: Type, …) => kernel;`
/// with `kernel` called as in [`elementwise!`]. Each becomes the pyfunction
/// `name(inputs…, options…, out)` run by the strict [`run_into`] (prepared arrays only).
macro_rules! grouped {
    ($(fn $name:ident($($inp:ident),+ $(; $($opt:ident : $oty:ty),+)?) => $kernel:expr;)+) => {
        $(
            #[pyfunction]
            fn $name(
                py: Python<'_>,
                $($inp: &Bound<'_, PyAny>,)+
                $($($opt: $oty,)+)?
                out: &Bound<'_, PyAny>,
            ) -> PyResult<()> {
                dispatch_into!(py, [$($inp),+], out, |x, o| spread!($kernel, x, o, [$($inp),+]))
            }
        )+

        /// Adds the grouped kernels to the module.
        fn register_grouped(m: &Bound<'_, PyModule>) -> PyResult<()> {
            $(m.add_function(wrap_pyfunction!($name, m)?)?;)+
            Ok(())
        }
    };
}

grouped! {
    // chordal means over equal groups of rows (Rotation.mean)
    fn batch_quat_mean(q, weights) => bm::quat_mean;
    // geodesic (Karcher) means over equal groups of rows (batch.quat_geodesic_mean)
    fn batch_quat_geodesic_mean(q, weights) => bm::quat_geodesic_mean;
    // sign continuity along the first axis of (len, m, 4) (batch.quat_unflip)
    fn batch_quat_unflip(q; len: usize) => |q, o| br::quat_unflip(q, len, o);
    // angular velocity and acceleration by central differences (batch.angular_velocity)
    fn batch_angular_velocity(times, q; body: bool)
        => |t, q, o| br::angular_velocity(t, q, body, o);
    // Davenport angles about per-row axes (Rotation.as_davenport)
    fn batch_quat_to_davenport(q, axes; extrinsic: bool)
        => |q, axes, o| br::quat_to_davenport(q, axes, extrinsic, o);
}

/// Runs `matrix_to_quat_orthogonalized` (`Rotation.from_matrix`); returns the flat index of
/// the first matrix with a determinant ≤ 0 (the kernel's `NotRotation` error) instead of
/// raising, so that Python can word scipy's message with that matrix; other errors raise
/// `ValueError`.
#[pyfunction]
fn batch_matrix_to_quat_orthogonalized(
    py: Python<'_>,
    m: &Bound<'_, PyAny>,
    out: &Bound<'_, PyAny>,
) -> PyResult<Option<usize>> {
    let mut bad = None;
    dispatch_into!(py, [m], out, |x, o| {
        match br::matrix_to_quat_orthogonalized(x[0], o) {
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

/// Adds the `batch_*` kernels to the extension module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    register_elementwise(m)?;
    register_grouped(m)?;
    m.add_function(wrap_pyfunction!(batch_matrix_to_quat_orthogonalized, m)?)?;
    m.add_function(wrap_pyfunction!(_aligned_results, m)?)?;
    Ok(())
}
