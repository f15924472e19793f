//! Argument conversion shared by every binding: Python objects to core types, with
//! `TypeError`/`ValueError` messages that name the argument; core errors to `ValueError`.

use armillary_core::{Error, Mat3, Mat4, Quat, Vec3, Vec4};
use numpy::{PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyList, PyTuple};

use crate::quaternion::PyQuaternion;
use crate::vector3::PyVector3;
use crate::vector4::PyVector4;

/// A core error as a Python `ValueError`.
#[allow(dead_code)]
pub fn value_error(e: Error) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// Extension to turn a core `Result` into a `PyResult`.
#[allow(dead_code)]
pub trait OrValueError<T> {
    /// Maps the core error to `ValueError`.
    fn or_value_error(self) -> PyResult<T>;
}
impl<T> OrValueError<T> for armillary_core::Result<T> {
    fn or_value_error(self) -> PyResult<T> {
        self.map_err(value_error)
    }
}

/// Rejects NaN components, naming the type and component: "Vector3: y is NaN".
pub fn reject_nan(type_name: &str, names: &[&str], vals: &[f64]) -> PyResult<()> {
    for (n, v) in names.iter().zip(vals) {
        if v.is_nan() {
            return Err(PyValueError::new_err(format!("{type_name}: {n} is NaN")));
        }
    }
    Ok(())
}

/// Rejects NaN and infinity in an argument: "axis must be finite".
pub fn require_finite(arg: &str, vals: &[f64]) -> PyResult<()> {
    if vals.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(PyValueError::new_err(format!(
            "{arg} must be finite (got NaN or infinity)"
        )))
    }
}

/// A float argument that is not NaN (`t`, a delta, a factor): the value types never hold
/// NaN (docs/conventions.md), so a NaN number is refused instead of propagated. A NaN
/// raises `ValueError` ("must not be NaN"), to which PyO3 adds the note "while processing
/// '<argument>'"; a non-number raises PyO3's `TypeError`, with the same note.
#[derive(Clone, Copy)]
pub struct Number(pub f64);

impl<'a, 'py> FromPyObject<'a, 'py> for Number {
    type Error = PyErr;
    fn extract(obj: pyo3::Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        let x: f64 = obj.extract()?;
        if x.is_nan() {
            return Err(PyValueError::new_err("must not be NaN"));
        }
        Ok(Self(x))
    }
}

/// `s` for `value * s` / `value / s`: NaN is a `ValueError` naming the operand (a binary
/// operator cannot take [`Number`]: PyO3 turns its extraction errors into
/// `NotImplemented`), and with `divide` a zero is `ZeroDivisionError`, as for floats.
pub fn scalar_operand(type_name: &str, s: f64, divide: bool) -> PyResult<f64> {
    if s.is_nan() {
        return Err(PyValueError::new_err(format!(
            "{type_name}: the scalar operand is NaN"
        )));
    }
    if divide && s == 0.0 {
        return Err(pyo3::exceptions::PyZeroDivisionError::new_err(format!(
            "{type_name} division by zero"
        )));
    }
    Ok(s)
}

/// The component `data[i]` for `value[i]` (negative `i` from the end): `IndexError` out of
/// range (also for an int too large for an index, as a list), `TypeError` for a
/// non-integer.
pub fn component(data: &[f64], i: &Bound<'_, PyAny>, what: &str) -> PyResult<f64> {
    let n = data.len() as isize;
    let i = match i.extract::<isize>() {
        Ok(i) => i,
        Err(e) if e.is_instance_of::<pyo3::exceptions::PyOverflowError>(i.py()) => n,
        Err(_) => {
            return Err(PyTypeError::new_err(format!(
                "{what} indices must be integers, not {}",
                type_name(i)
            )))
        }
    };
    let j = if i < 0 { i + n } else { i };
    if (0..n).contains(&j) {
        Ok(data[j as usize])
    } else {
        Err(pyo3::exceptions::PyIndexError::new_err(format!(
            "{what} index out of range (0..{})",
            n - 1
        )))
    }
}

/// A fixed number of floats from a sequence (tuple, list, NumPy array, our own types);
/// NaN is refused, as by the value types' constructors (a matrix argument keeps NaN: its
/// predicates answer False for it, and its functions check what they need).
pub(crate) fn floats<const N: usize>(
    obj: &Bound<'_, PyAny>,
    arg: &str,
    what: &str,
) -> PyResult<[f64; N]> {
    let a = floats_any::<N>(obj, arg, what)?;
    if a.iter().any(|x| x.is_nan()) {
        return Err(PyValueError::new_err(format!("{arg} contains NaN")));
    }
    Ok(a)
}

fn floats_any<const N: usize>(obj: &Bound<'_, PyAny>, arg: &str, what: &str) -> PyResult<[f64; N]> {
    if obj.is_instance_of::<pyo3::types::PyString>() {
        return Err(PyTypeError::new_err(format!(
            "{arg} must be {what} (a sequence of {N} numbers), not str"
        )));
    }
    let seq: Vec<f64> = match obj.extract::<Vec<f64>>() {
        Ok(v) => v,
        Err(_) => {
            // NumPy arrays and other sequences of numbers; not sets, dicts or iterators,
            // whose order is not the components'.
            if obj.cast::<pyo3::types::PySequence>().is_err() && !obj.hasattr("__array__")? {
                return Err(PyTypeError::new_err(format!(
                    "{arg} must be {what} (a sequence of {N} numbers), not {}",
                    type_name(obj)
                )));
            }
            let mut out = Vec::with_capacity(N);
            let iter = obj.try_iter().map_err(|_| {
                PyTypeError::new_err(format!(
                    "{arg} must be {what} (a sequence of {N} numbers), not {}",
                    type_name(obj)
                ))
            })?;
            for item in iter {
                let item = item?;
                out.push(item.extract::<f64>().map_err(|_| {
                    PyTypeError::new_err(format!(
                        "{arg} must contain only numbers, found {}",
                        type_name(&item)
                    ))
                })?);
                if out.len() > N {
                    break;
                }
            }
            out
        }
    };
    if seq.len() != N {
        return Err(PyValueError::new_err(format!(
            "{arg} must have exactly {N} components, got {}",
            seq.len()
        )));
    }
    let mut a = [0.0; N];
    a.copy_from_slice(&seq);
    Ok(a)
}

/// Whether `obj` is a tuple or a list (or of a subclass, such as a named tuple): the
/// sequences that operators accept for a vector or quaternion operand (`v + (1, 1, 1)`).
/// NumPy arrays are not taken: `v + array` stays NumPy's arithmetic (an array result, with
/// broadcasting), as it is for `array + v`.
pub fn is_tuple_or_list(obj: &Bound<'_, PyAny>) -> bool {
    obj.is_instance_of::<PyTuple>() || obj.is_instance_of::<PyList>()
}

/// The `N` numbers of a tuple or list operand of a binary operator (`v + (1, 2, 3)`,
/// `q * [0, 0, 1]`), or `None` for any other object (the operator then returns
/// `NotImplemented`, so Python tries the other operand or raises `TypeError`). A tuple or
/// list is converted as a vector argument named `other`: a NaN component is a
/// `ValueError` ("other contains NaN"), a wrong length a `ValueError`, a non-number a
/// `TypeError`.
pub fn seq_operand<const N: usize>(
    obj: &Bound<'_, PyAny>,
    what: &str,
) -> PyResult<Option<[f64; N]>> {
    if !is_tuple_or_list(obj) {
        return Ok(None);
    }
    floats::<N>(obj, "other", what).map(Some)
}

/// The Python type name of `obj`, for messages.
pub fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".into())
}

/// A `Vec3` from a `Vector3` or any sequence of 3 numbers.
pub fn vec3(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Vec3<f64>> {
    if let Ok(v) = obj.cast::<PyVector3>() {
        return Ok(v.get().v);
    }
    Ok(Vec3::from_array(floats::<3>(obj, arg, "a Vector3")?))
}

/// A `Vec4` from a `Vector4` or any sequence of 4 numbers.
pub fn vec4(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Vec4<f64>> {
    if let Ok(v) = obj.cast::<PyVector4>() {
        return Ok(v.get().v);
    }
    Ok(Vec4::from_array(floats::<4>(obj, arg, "a Vector4")?))
}

/// A `Quat` from a `Quaternion` or any sequence of 4 numbers in the order (x, y, z, w).
pub fn quat(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Quat<f64>> {
    if let Ok(q) = obj.cast::<PyQuaternion>() {
        return Ok(q.get().q);
    }
    Ok(Quat::from_array(floats::<4>(
        obj,
        arg,
        "a Quaternion or (x, y, z, w)",
    )?))
}

/// A `Mat3` from a 3x3 nested sequence or array, read as rows: `obj[r][c]`.
#[allow(dead_code)]
pub fn mat3(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Mat3<f64>> {
    let rows: Vec<Bound<'_, PyAny>> = obj
        .try_iter()
        .map_err(|_| {
            PyTypeError::new_err(format!(
                "{arg} must be a 3x3 matrix (nested sequence or array), not {}",
                type_name(obj)
            ))
        })?
        .collect::<PyResult<_>>()?;
    if rows.len() != 3 {
        return Err(PyValueError::new_err(format!(
            "{arg} must be a 3x3 matrix, got {} rows",
            rows.len()
        )));
    }
    let mut r = [[0.0; 3]; 3];
    for (i, row) in rows.iter().enumerate() {
        r[i] = floats_any::<3>(row, &format!("{arg}[{i}]"), "a matrix row")?;
    }
    Ok(Mat3::from_rows(r))
}

/// Any array-like as a C-contiguous float64 NumPy array (`np.ascontiguousarray(obj, float64)`),
/// with a `TypeError` naming `arg` when it is not numeric or is ragged (NumPy's reason
/// appended, as `armillary.batch` does).
pub fn f64_array<'py>(
    obj: &Bound<'py, PyAny>,
    arg: &str,
) -> PyResult<numpy::PyReadonlyArrayDyn<'py, f64>> {
    let py = obj.py();
    let np = py.import("numpy")?;
    let arr = np
        .call_method1("ascontiguousarray", (obj, "float64"))
        .map_err(|e| {
            PyTypeError::new_err(format!(
                "{arg} must be a numeric array, not {} ({})",
                type_name(obj),
                e.value(py)
            ))
        })?;
    arr.extract::<numpy::PyReadonlyArrayDyn<'py, f64>>()
}

/// A list of `K`-vectors from an array-like of shape `(n, K)` (or a list of our types);
/// `ValueError` naming `arg` for another shape or NaN/inf.
pub fn rows<const K: usize>(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Vec<[f64; K]>> {
    let a = f64_array(obj, arg)?;
    let shape = a.shape().to_vec();
    if shape.len() != 2 || shape[1] != K {
        return Err(PyValueError::new_err(format!(
            "{arg} must have shape (n, {K}), got {shape:?}"
        )));
    }
    let data = a.as_slice()?;
    if data.iter().any(|v| !v.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{arg} must be finite (got NaN or infinity)"
        )));
    }
    Ok(data
        .chunks_exact(K)
        .map(|c| {
            let mut r = [0.0; K];
            r.copy_from_slice(c);
            r
        })
        .collect())
}

/// An (n, K) float64 array of `rows` (core vectors and quaternions as `to_array()`): the
/// way back of [`rows`], for results holding many of them.
pub fn rows_array<'py, const K: usize>(
    py: Python<'py>,
    rows: impl IntoIterator<Item = [f64; K]>,
) -> PyResult<Bound<'py, PyAny>> {
    let flat: Vec<f64> = rows.into_iter().flatten().collect();
    let n = flat.len() / K;
    Ok(numpy::PyArray1::from_vec(py, flat)
        .reshape([n, K])?
        .into_any())
}

/// A 1-D list of finite floats from an array-like; `ValueError` naming `arg` otherwise.
pub fn floats_1d(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Vec<f64>> {
    let a = f64_array(obj, arg)?;
    if a.ndim() != 1 {
        return Err(PyValueError::new_err(format!(
            "{arg} must be 1-dimensional, got shape {:?}",
            a.shape()
        )));
    }
    Ok(a.as_slice()?.to_vec())
}

/// A `Mat4` from a 4x4 nested sequence or array, read as rows: `obj[r][c]` is `m_rc`.
pub fn mat4(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Mat4<f64>> {
    let rows: Vec<Bound<'_, PyAny>> = obj
        .try_iter()
        .map_err(|_| {
            PyTypeError::new_err(format!(
                "{arg} must be a 4x4 matrix (nested sequence or array), not {}",
                type_name(obj)
            ))
        })?
        .collect::<PyResult<_>>()?;
    if rows.len() != 4 {
        return Err(PyValueError::new_err(format!(
            "{arg} must be a 4x4 matrix, got {} rows",
            rows.len()
        )));
    }
    let mut r = [[0.0; 4]; 4];
    for (i, row) in rows.iter().enumerate() {
        r[i] = floats_any::<4>(row, &format!("{arg}[{i}]"), "a matrix row")?;
    }
    Ok(Mat4::from_rows(r))
}
