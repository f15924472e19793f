//! The Python value-type protocol shared by every pyclass (`==`/`!=`, iteration, NumPy
//! conversion, registration outside the cycle collector), written once.

use numpy::{PyArray1, PyArrayMethods};
use pyo3::basic::CompareOp;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyTuple};
use pyo3::{ffi, PyClass};

/// Adds the value class `T` (Vector3, Quaternion, …) to `m`, with instances the cycle
/// collector does not track.
///
/// PyO3 gives every pyclass `Py_TPFLAGS_HAVE_GC`, so each new object is linked into
/// generation 0 and scanned by its collections. A value type holds numbers only, no
/// Python reference, so it can never be part of a cycle: scanning it is pure cost. In
/// `[q * q for _ in range(1000)]` that cost was 18 ns of 85 per product, and allocating
/// untracked instead of tracking and untracking saved 3 more (measured in-process against
/// the builds before, docs/performance.md, scalar calls). Untracking at allocation is what
/// NumPy does for its arrays; the object keeps its GC header, and PyO3's dealloc (which
/// untracks, a no-op here) and `tp_free` (`PyObject_GC_Del`) stay as they are.
///
/// `T` must hold no `Py<…>` (it could then be in a cycle) and must not be subclassable
/// (a Python subclass instance has a `__dict__`): the classes given here are frozen
/// value types without `subclass`. `tests/test_value_objects.py` checks the result.
pub fn add_value_class<T: PyClass>(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<T>()?;
    let ty = m.py().get_type::<T>();
    // SAFETY: the type object is alive (held by `ty`), no instance has been created from
    // Python code yet, and `alloc_untracked` has the `tp_alloc` signature and returns an
    // object as `PyType_GenericAlloc` does (zeroed, type and reference count set), only
    // untracked.
    unsafe { (*ty.as_type_ptr()).tp_alloc = Some(alloc_untracked) };
    Ok(())
}

/// `tp_alloc` of the value classes: `PyObject_GC_New` (the GC header, the type and the
/// reference count set, not tracked), the rest zeroed.
unsafe extern "C" fn alloc_untracked(
    ty: *mut ffi::PyTypeObject,
    nitems: ffi::Py_ssize_t,
) -> *mut ffi::PyObject {
    // SAFETY: called by CPython (attached thread) with a valid type; a null result is
    // passed on for the caller to raise MemoryError. The value classes have a fixed size
    // (`nitems` is 0); anything else takes the generic path.
    unsafe {
        if nitems != 0 {
            let obj = ffi::PyType_GenericAlloc(ty, nitems);
            if !obj.is_null() {
                ffi::PyObject_GC_UnTrack(obj.cast());
            }
            return obj;
        }
        let obj = ffi::PyObject_GC_New::<ffi::PyObject>(ty);
        if !obj.is_null() {
            let head = core::mem::size_of::<ffi::PyObject>();
            let size = (*ty).tp_basicsize as usize;
            core::ptr::write_bytes(obj.cast::<u8>().add(head), 0, size - head);
        }
        obj
    }
}

/// The result of `__richcmp__` for types that define only `==` and `!=` (given whether
/// the two are equal); other comparisons return `NotImplemented`.
pub fn eq_ne(py: Python<'_>, op: CompareOp, eq: bool) -> Py<PyAny> {
    match op {
        CompareOp::Eq => PyBool::new(py, eq).to_owned().into_any().unbind(),
        CompareOp::Ne => PyBool::new(py, !eq).to_owned().into_any().unbind(),
        _ => py.NotImplemented(),
    }
}

/// An iterator over the floats `data` (for `__iter__`).
pub fn iter_floats<'py>(py: Python<'py>, data: &[f64]) -> PyResult<Bound<'py, PyAny>> {
    Ok(PyTuple::new(py, data)?.try_iter()?.into_any())
}

/// A fresh NumPy array of `data` with `shape` (C order), cast to `dtype` when given: the
/// body of `__array__(dtype=None, copy=None)` (the copy flag is moot: always a new array).
pub fn to_numpy<'py>(
    py: Python<'py>,
    data: &[f64],
    shape: &[usize],
    dtype: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let a = PyArray1::from_slice(py, data).reshape(shape)?.into_any();
    match dtype {
        Some(d) => a.call_method1("astype", (d,)),
        None => Ok(a),
    }
}
