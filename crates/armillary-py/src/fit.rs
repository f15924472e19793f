//! Rotations fitted to vector pairs (`armillary_core::rotation::fit`), for
//! `armillary.Rotation.align_vectors`: the inputs are float64 arrays of rows of 3, the
//! result a [`VectorAlignment`] with named fields. No math here.

use armillary_core::rotation::fit;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;

use crate::args::{f64_array, OrValueError};

/// The rotation that best aligns vectors `b` onto vectors `a`, and what scipy reports
/// with it.
#[pyclass(frozen, get_all, module = "armillary._core", name = "VectorAlignment")]
pub struct PyVectorAlignment {
    /// The unit quaternion `(x, y, z, w)`, shape (4,).
    quat: Py<PyAny>,
    /// `sqrt(Σ wᵢ |aᵢ − R bᵢ|²)` (infinite weights counted as 0).
    rssd: f64,
    /// Whether the rotation is not uniquely or poorly defined (scipy's warning).
    poorly_defined: bool,
    /// The 3x3 sensitivity matrix, or None where it is not defined (a primary vector).
    sensitivity: Option<Py<PyAny>>,
}

#[pymethods]
impl PyVectorAlignment {
    fn __repr__(&self) -> String {
        format!(
            "VectorAlignment(rssd={}, poorly_defined={})",
            self.rssd, self.poorly_defined
        )
    }
}

fn array(py: Python<'_>, v: Vec<f64>, shape: &[usize]) -> PyResult<Py<PyAny>> {
    Ok(PyArray1::from_vec(py, v)
        .reshape(shape)?
        .into_any()
        .unbind())
}

/// Wahba's problem over all the pairs (Kabsch's SVD method, `fit::wahba`).
#[pyfunction]
fn align_vectors(
    py: Python<'_>,
    a: &Bound<'_, PyAny>,
    b: &Bound<'_, PyAny>,
    weights: &Bound<'_, PyAny>,
) -> PyResult<PyVectorAlignment> {
    let (a, b, w) = (
        f64_array(a, "a")?,
        f64_array(b, "b")?,
        f64_array(weights, "weights")?,
    );
    let (a, b, w) = (a.as_slice()?, b.as_slice()?, w.as_slice()?);
    let s = py.detach(|| fit::wahba(a, b, w)).or_value_error()?;
    Ok(PyVectorAlignment {
        quat: array(py, s.quat.to_vec(), &[4])?,
        rssd: s.rssd,
        poorly_defined: s.is_poorly_defined(),
        sensitivity: Some(array(py, s.sensitivity().concat(), &[3, 3])?),
    })
}

/// Wahba's problem with row `primary` aligned exactly (`fit::align_with_primary`).
#[pyfunction]
fn align_vectors_primary(
    py: Python<'_>,
    a: &Bound<'_, PyAny>,
    b: &Bound<'_, PyAny>,
    weights: &Bound<'_, PyAny>,
    primary: usize,
) -> PyResult<PyVectorAlignment> {
    let (a, b, w) = (
        f64_array(a, "a")?,
        f64_array(b, "b")?,
        f64_array(weights, "weights")?,
    );
    let (a, b, w) = (a.as_slice()?, b.as_slice()?, w.as_slice()?);
    let s = py
        .detach(|| fit::align_with_primary(a, b, w, primary))
        .or_value_error()?;
    Ok(PyVectorAlignment {
        quat: array(py, s.quat.to_array().to_vec(), &[4])?,
        rssd: s.rssd,
        poorly_defined: false,
        sensitivity: None,
    })
}

/// Adds the fitting functions to the extension module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyVectorAlignment>()?;
    m.add_function(wrap_pyfunction!(align_vectors, m)?)?;
    m.add_function(wrap_pyfunction!(align_vectors_primary, m)?)?;
    Ok(())
}
