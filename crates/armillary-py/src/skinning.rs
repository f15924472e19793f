//! Linear blend skinning (`armillary_core::skeleton::skinning`) over NumPy arrays: joint
//! matrices, positions and weights of one float type (float32 or float64), joint indices
//! uint32, all C-contiguous (`armillary.interop.skin` prepares and checks them, naming
//! the argument). No math here; the kernel runs without the GIL.

use armillary_core::skeleton::skinning;
use armillary_core::{Mat4, Real};
use numpy::{Element, PyArray2, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::args::OrValueError;

fn shape_error(arg: &str, want: &str, got: &[usize]) -> PyErr {
    PyValueError::new_err(format!("{arg} must have shape {want}, got {got:?}"))
}

fn skin<'py, T: Element + Real>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
    p: &Bound<'py, PyAny>,
    j: &Bound<'py, PyAny>,
    w: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let m: PyReadonlyArrayDyn<'py, T> = m.extract()?;
    let p: PyReadonlyArrayDyn<'py, T> = p.extract()?;
    let w: PyReadonlyArrayDyn<'py, T> = w.extract()?;
    let j: PyReadonlyArrayDyn<'py, u32> = j.extract()?;
    let (ms, ps, ws, js) = (m.shape(), p.shape(), w.shape(), j.shape());
    if ms.len() != 3 || ms[1..] != [4, 4] {
        return Err(shape_error("joint_matrices", "(J, 4, 4)", ms));
    }
    if ps.len() != 2 || ps[1] != 3 {
        return Err(shape_error("positions", "(N, 3)", ps));
    }
    if js.len() != 2 || js[0] != ps[0] {
        return Err(shape_error("joints", "(N, K)", js));
    }
    if ws != js {
        return Err(shape_error("weights", "(N, K) like joints", ws));
    }
    let k = js[1];
    // rows (NumPy's layout of a 4x4 matrix) -> the core's column-major storage
    let mats: Vec<Mat4<T>> = m
        .as_slice()?
        .chunks_exact(16)
        .map(|c| {
            Mat4::from_rows(core::array::from_fn(|r| {
                core::array::from_fn(|q| c[4 * r + q])
            }))
        })
        .collect();
    let out = PyArray2::<T>::zeros(py, [ps[0], 3], false);
    {
        let mut rw = out.readwrite();
        let o = rw.as_slice_mut()?;
        let (ps, js, ws) = (p.as_slice()?, j.as_slice()?, w.as_slice()?);
        py.detach(|| skinning::linear_blend_skinning(&mats, ps, js, ws, k, o))
            .or_value_error()?;
    }
    Ok(out.into_any())
}

/// Skinned vertex positions (N, 3): `Σ_k weights[:, k] · (joint_matrices[joints[:, k]] ·
/// (positions, 1))` (glTF 2.0 §3.7.3.3). `joint_matrices` (J, 4, 4) rows, `positions`
/// (N, 3) and `weights` (N, K) all float32 or all float64, `joints` (N, K) uint32; all
/// C-contiguous. The result has the positions' dtype.
#[pyfunction]
fn linear_blend_skinning<'py>(
    py: Python<'py>,
    joint_matrices: &Bound<'py, PyAny>,
    positions: &Bound<'py, PyAny>,
    joints: &Bound<'py, PyAny>,
    weights: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    if positions.extract::<PyReadonlyArrayDyn<'py, f64>>().is_ok() {
        skin::<f64>(py, joint_matrices, positions, joints, weights)
    } else if positions.extract::<PyReadonlyArrayDyn<'py, f32>>().is_ok() {
        skin::<f32>(py, joint_matrices, positions, joints, weights)
    } else {
        Err(PyTypeError::new_err(
            "positions must be a float32 or float64 array (armillary.interop.skin converts)",
        ))
    }
}

/// Joint matrices (J, 4, 4) float64: `world[j] · inverse_bind[j]` (glTF 2.0 §3.7.3.1), both
/// (J, 4, 4) by rows.
#[pyfunction]
fn skin_joint_matrices<'py>(
    py: Python<'py>,
    world: &Bound<'py, PyAny>,
    inverse_bind: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let mats = |obj: &Bound<'py, PyAny>, arg: &str| -> PyResult<Vec<Mat4<f64>>> {
        let a = crate::args::f64_array(obj, arg)?;
        let s = a.shape();
        if s.len() != 3 || s[1..] != [4, 4] {
            return Err(shape_error(arg, "(J, 4, 4)", s));
        }
        Ok(a.as_slice()?
            .chunks_exact(16)
            .map(|c| {
                Mat4::from_rows(core::array::from_fn(|r| {
                    core::array::from_fn(|q| c[4 * r + q])
                }))
            })
            .collect())
    };
    let (w, b) = (mats(world, "world")?, mats(inverse_bind, "inverse_bind")?);
    let j = skinning::joint_matrices(&w, &b).or_value_error()?;
    let flat: Vec<f64> = j
        .iter()
        .flat_map(|m| m.to_rows().into_iter().flatten())
        .collect();
    Ok(numpy::PyArray1::from_vec(py, flat)
        .reshape([j.len(), 4, 4])?
        .into_any())
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(linear_blend_skinning, m)?)?;
    m.add_function(wrap_pyfunction!(skin_joint_matrices, m)?)?;
    Ok(())
}
