//! The Python value-type protocol shared by every pyclass (`==`/`!=`, iteration, NumPy
//! conversion, `format()`, the read-only attributes, registration with the allocation of
//! `value_alloc`), written once; and the switch that turns the two unsafe fast paths
//! (`value_alloc`, `raw_slots`) off.

use std::sync::OnceLock;

use numpy::{PyArray1, PyArrayMethods};
use pyo3::basic::CompareOp;
use pyo3::exceptions::PyAttributeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyFloat, PyTuple};
use pyo3::PyClass;

/// The environment variable that turns both unsafe fast paths off (docs/fast-paths.md).
pub const SAFE_SLOTS_VAR: &str = "ARMILLARY_SAFE_SLOTS";

/// Whether the fast paths are off: [`SAFE_SLOTS_VAR`] is set to anything but `""` or `"0"`
/// in the environment of the process when the extension is imported (read once; exposed
/// as `_core._safe_slots`). Then no value class gets `value_alloc`'s allocation and
/// Quaternion keeps PyO3's own `nb_multiply`: every object is made, freed and multiplied
/// by PyO3's generated code alone, the reference the fast paths are tested against.
pub fn safe_slots() -> bool {
    static SAFE: OnceLock<bool> = OnceLock::new();
    *SAFE
        .get_or_init(|| std::env::var_os(SAFE_SLOTS_VAR).is_some_and(|v| !v.is_empty() && v != "0"))
}

/// Adds the value class `T` (Vector3, Quaternion, …) to `m`, its objects allocated and
/// freed outside the cycle collector (`value_alloc`), unless [`safe_slots`].
///
/// `T` must hold no `Py<…>` (it could then be in a cycle), nothing to drop (checked at
/// compile time) and must not be subclassable (a Python subclass instance has a
/// `__dict__`): the classes given here are frozen value types without `subclass`, `dict`
/// or `weakref`. `tests/test_value_objects.py` checks the result.
pub fn add_value_class<T: PyClass>(m: &Bound<'_, PyModule>) -> PyResult<()> {
    const { assert!(!core::mem::needs_drop::<T>()) };
    m.add_class::<T>()?;
    if safe_slots() {
        return Ok(());
    }
    let ty = m.py().get_type::<T>();
    // SAFETY: `T`'s contract above; the type was just added, so no instance has been made
    // by its `tp_alloc` yet.
    unsafe { crate::value_alloc::install(m.py(), ty.as_type_ptr()) }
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

/// `format(value, spec)` of a value type: `spec` applied to each component as to a float,
/// inside the `Name(…)` of its `repr`: `format(Vector3(1.2345, 2, 3), ".2f")` is
/// `"Vector3(1.23, 2.00, 3.00)"`. The caller gives `str(value)` for an empty spec.
pub fn format_components(
    py: Python<'_>,
    type_name: &str,
    data: &[f64],
    spec: &str,
) -> PyResult<String> {
    let parts = format_each(py, data, spec)?;
    Ok(format!("{type_name}({})", parts.join(", ")))
}

/// Each of `data` formatted with `spec` by `float.__format__` (its errors are Python's:
/// `format(v, "d")` raises ValueError as `format(1.0, "d")` does).
pub fn format_each(py: Python<'_>, data: &[f64], spec: &str) -> PyResult<Vec<String>> {
    data.iter()
        .map(|&x| {
            PyFloat::new(py, x)
                .call_method1(pyo3::intern!(py, "__format__"), (spec,))?
                .extract::<String>()
        })
        .collect()
}

/// The `AttributeError` of `value.name = …` (`value` given) and `del value.name` (`None`):
/// the values are immutable. For a component (one of `components`, e.g. `["x", "y", "z"]`)
/// it names the copy that replaces Unity's `p.x = 5`: `p = p.with_x(5)`, with `var` as the
/// variable's name (`"v"`, `"q"`).
pub fn read_only(
    type_name: &str,
    var: &str,
    name: &str,
    value: Option<&Bound<'_, PyAny>>,
    components: &[&str],
) -> PyErr {
    let what = format!("'{type_name}' object attribute '{name}'");
    let Some(value) = value else {
        return PyAttributeError::new_err(format!(
            "{what} cannot be deleted ({type_name} is immutable)"
        ));
    };
    if components.contains(&name) {
        let arg = value
            .repr()
            .map(|r| r.to_string())
            .unwrap_or_else(|_| "...".into());
        return PyAttributeError::new_err(format!(
            "{what} is read-only ({type_name} is immutable): use \
             {var} = {var}.with_{name}({arg}), a copy with {name} = {arg}"
        ));
    }
    PyAttributeError::new_err(format!(
        "{what} is read-only ({type_name} is immutable: operations return new values)"
    ))
}

/// `Name(c0, c1, …)` with each component's shortest round-trip form (`repr(float)`).
pub fn repr(type_name: &str, data: &[f64]) -> String {
    let parts: Vec<String> = data.iter().map(|c| format!("{c:?}")).collect();
    format!("{type_name}({})", parts.join(", "))
}

/// The value-type protocol of a frozen pyclass holding one core vector or quaternion,
/// written once: `#[pymethods] impl Ty { …the class's own methods…; __len__, __getitem__,
/// __iter__, __array__, __reduce__, __repr__, __format__, __setattr__, __delattr__ and a
/// `with_<c>` copy per component }`.
///
/// `field: Core` names the field and its core type (with `to_array`/`from_array`), `name`
/// the Python class, `var` a variable name for messages (`"v"`, `"q"`), `sample` a value
/// for the `with_` methods' examples (`"Vector3(1, 2, 3)"`), `components` each
/// component with its index and the name of its `with_` method.
macro_rules! value_methods {
    (
        $ty:ident { $field:ident: $core:ident, name: $name:literal, var: $var:literal,
            sample: $sample:literal, components: [$($c:ident: $i:literal => $with:ident),+] }
        $($own:tt)*
    ) => {
        #[pymethods]
        impl $ty {
            $($own)*

            fn __len__(&self) -> usize {
                [$($i),+].len()
            }
            fn __getitem__(&self, i: &Bound<'_, PyAny>) -> PyResult<f64> {
                crate::args::component(&self.$field.to_array(), i, $name)
            }
            fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                crate::value::iter_floats(py, &self.$field.to_array())
            }
            #[pyo3(signature = (dtype = None, copy = None))]
            fn __array__<'py>(
                &self,
                py: Python<'py>,
                dtype: Option<&Bound<'py, PyAny>>,
                copy: Option<bool>,
            ) -> PyResult<Bound<'py, PyAny>> {
                let _ = copy;
                let a = self.$field.to_array();
                crate::value::to_numpy(py, &a, &[a.len()], dtype)
            }
            fn __reduce__<'py>(
                slf: &Bound<'py, Self>,
            ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, pyo3::types::PyTuple>)> {
                let a = slf.get().$field.to_array();
                Ok((slf.get_type().into_any(), pyo3::types::PyTuple::new(slf.py(), a)?))
            }
            fn __repr__(&self) -> String {
                crate::value::repr($name, &self.$field.to_array())
            }
            /// `format(v, spec)`, `f"{v:.2f}"`: the spec applied to each component,
            /// `"Vector3(1.23, 2.00, 3.00)"`; an empty spec gives `str(v)`.
            fn __format__(&self, py: Python<'_>, spec: &str) -> PyResult<String> {
                if spec.is_empty() {
                    return Ok(self.__repr__());
                }
                crate::value::format_components(py, $name, &self.$field.to_array(), spec)
            }
            /// Unity's `v.x = 5` has no equivalent: the value is immutable (`v = v.with_x(5)`).
            fn __setattr__(&self, name: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
                Err(crate::value::read_only($name, $var, name, Some(value), &[$(stringify!($c)),+]))
            }
            fn __delattr__(&self, name: &str) -> PyResult<()> {
                Err(crate::value::read_only($name, $var, name, None, &[$(stringify!($c)),+]))
            }
            $(
                #[doc = concat!(
                    "A copy with `", stringify!($c), "` replaced: Unity's `p.", stringify!($c),
                    " = 5` is `p = p.", stringify!($with), "(5)` (a quaternion is not ",
                    "normalised). NaN raises ValueError."
                )]
                #[doc = ""]
                #[doc = "Examples"]
                #[doc = "--------"]
                #[doc = concat!(">>> ", $var, " = ", $sample)]
                #[doc = concat!(">>> ", $var, " = ", $var, ".", stringify!($with), "(5)")]
                #[doc = concat!(">>> ", $var, ".", stringify!($c))]
                #[doc = "5.0"]
                fn $with(&self, $c: f64) -> PyResult<Self> {
                    crate::args::reject_nan($name, &[stringify!($c)], &[$c])?;
                    let mut a = self.$field.to_array();
                    a[$i] = $c;
                    Ok(Self::wrap($core::from_array(a)))
                }
            )+
        }
    };
}
pub(crate) use value_methods;

/// `Py_TPFLAGS_IMMUTABLETYPE` (CPython 3.10+): the type's attributes cannot be set or deleted.
const IMMUTABLE_TYPE: core::ffi::c_ulong = 1 << 8;

/// `_core._freeze_value_class(cls)`: makes a value class immutable, so that its constants
/// and methods cannot be rebound (`Vector3.zero = 1` is a `TypeError`, as for `int`). This is
/// what PyO3's `#[pyclass(immutable_type)]` does (the flag and `PyType_Modified`), done
/// after `armillary._snake_case` has added Unity's spellings, which an immutable type would
/// refuse. Only the four value classes are accepted; on CPython before 3.10 (no such flag)
/// it does nothing.
#[pyfunction]
pub fn _freeze_value_class(cls: &Bound<'_, pyo3::types::PyType>) -> PyResult<()> {
    let py = cls.py();
    let ours = cls.is(py.get_type::<crate::vector3::PyVector3>())
        || cls.is(py.get_type::<crate::vector4::PyVector4>())
        || cls.is(py.get_type::<crate::quaternion::PyQuaternion>())
        || cls.is(py.get_type::<crate::matrix4x4::PyMatrix4x4>());
    if !ours {
        return Err(pyo3::exceptions::PyTypeError::new_err(
            "only armillary's value classes can be frozen",
        ));
    }
    if py.version_info() < (3, 10) {
        return Ok(());
    }
    let ty = cls.as_type_ptr();
    // SAFETY: `ty` is one of this module's live heap types; setting the flag with the GIL
    // held and then invalidating the type's attribute cache is CPython's own sequence (and
    // PyO3's for `immutable_type` before 3.14).
    unsafe {
        (*ty).tp_flags |= IMMUTABLE_TYPE;
        pyo3::ffi::PyType_Modified(ty);
    }
    Ok(())
}
