//! Interop's compiled parts: `FrameChange` (engine frame changes,
//! `armillary_core::rotation::frames`) and batch forward kinematics (`armillary_core::skeleton::fk`).
//! No math here: arrays in, the core, arrays out (without the GIL).

use armillary_core::rotation::frames::FrameChange;
use armillary_core::skeleton::fk;
use armillary_core::{Mat3, Mat4, Quat, Vec3};
use numpy::{PyArray1, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::args::{f64_array, mat3, OrValueError};

/// A float64 array with last dimension(s) `tail`, as (shape, flat data); finite unless
/// `allow_nonfinite`.
fn trailing(obj: &Bound<'_, PyAny>, arg: &str, tail: &[usize]) -> PyResult<(Vec<usize>, Vec<f64>)> {
    let a = f64_array(obj, arg)?;
    let shape = a.shape().to_vec();
    if shape.len() < tail.len() || shape[shape.len() - tail.len()..] != *tail {
        return Err(PyValueError::new_err(format!(
            "{arg} must have shape (..., {}), got {shape:?}",
            tail.iter()
                .map(|d| d.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    let data = a.as_slice()?.to_vec();
    if data.iter().any(|v| !v.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{arg} must be finite (got NaN or infinity)"
        )));
    }
    Ok((shape, data))
}

fn out<'py>(py: Python<'py>, data: Vec<f64>, shape: Vec<usize>) -> PyResult<Bound<'py, PyAny>> {
    Ok(PyArray1::from_vec(py, data).reshape(shape)?.into_any())
}

/// A change of frame between engines: points `p' = s B p`, rotations `R' = B R Bᵀ`, with
/// `B` a signed permutation (det ±1) and `s > 0` a unit scale. Immutable.
///
/// Examples
/// --------
/// >>> from armillary.profiles import frame_change
/// >>> to_blender = frame_change("unity", "blender")
/// >>> to_blender
/// FrameChange(basis=[[-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]], scale=1)
/// >>> to_blender.points([1, 2, 3]), to_blender.determinant
/// (array([-1., -3.,  2.]), -1.0)
#[pyclass(module = "armillary", name = "FrameChange", frozen)]
pub struct PyFrameChange {
    inner: FrameChange<f64>,
}

#[pymethods]
impl PyFrameChange {
    #[new]
    #[pyo3(signature = (basis, scale = 1.0))]
    fn new(basis: &Bound<'_, PyAny>, scale: f64) -> PyResult<Self> {
        let b = mat3(basis, "basis")?;
        Ok(Self {
            inner: FrameChange::new(b, scale).or_value_error()?,
        })
    }
    /// The basis matrix `B`, shape (3, 3), rows.
    ///
    /// Examples
    /// --------
    /// >>> from armillary.profiles import frame_change
    /// >>> frame_change("unity", "blender").basis
    /// array([[-1.,  0.,  0.],
    ///        [ 0.,  0., -1.],
    ///        [ 0.,  1.,  0.]])
    #[getter]
    fn basis<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let r = self.inner.basis().to_rows();
        out(py, r.iter().flatten().copied().collect(), vec![3, 3])
    }
    /// The unit scale `s`.
    ///
    /// Examples
    /// --------
    /// >>> from armillary.profiles import frame_change
    /// >>> frame_change("unity", "unreal").scale
    /// 100.0
    #[getter]
    fn scale(&self) -> f64 {
        self.inner.scale()
    }
    /// `det B`: −1 when the change flips handedness.
    ///
    /// Examples
    /// --------
    /// >>> from armillary.profiles import frame_change
    /// >>> frame_change("unity", "blender").determinant, frame_change("unity", "unreal").determinant
    /// (-1.0, 1.0)
    #[getter]
    fn determinant(&self) -> f64 {
        self.inner.determinant()
    }
    /// The inverse change.
    ///
    /// Examples
    /// --------
    /// >>> from armillary.profiles import frame_change
    /// >>> to_blender = frame_change("unity", "blender")
    /// >>> to_blender.inverse().points(to_blender.points([1, 2, 3]))
    /// array([1., 2., 3.])
    fn inverse(&self) -> Self {
        Self {
            inner: self.inner.inverse(),
        }
    }
    /// `self` applied after `first`.
    ///
    /// Examples
    /// --------
    /// >>> from armillary.profiles import frame_change
    /// >>> unity_to_gltf = frame_change("blender", "gltf").after(frame_change("unity", "blender"))
    /// >>> unity_to_gltf.points([1, 2, 3]), frame_change("unity", "gltf").points([1, 2, 3])
    /// (array([-1.,  2.,  3.]), array([-1.,  2.,  3.]))
    fn after(&self, first: PyRef<'_, PyFrameChange>) -> Self {
        Self {
            inner: self.inner.after(&first.inner),
        }
    }
    /// Points (or displacements), shape (..., 3): `s B p`.
    ///
    /// Examples
    /// --------
    /// >>> from armillary.profiles import frame_change
    /// >>> frame_change("unity", "unreal").points([[1, 2, 3], [0, 0, 1]])
    /// array([[300., 100., 200.],
    ///        [100.,   0.,   0.]])
    fn points<'py>(&self, py: Python<'py>, p: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let (shape, d) = trailing(p, "p", &[3])?;
        let f = self.inner;
        let r = py.detach(|| {
            d.chunks_exact(3)
                .flat_map(|c| f.point(Vec3::new(c[0], c[1], c[2])).to_array())
                .collect()
        });
        out(py, r, shape)
    }
    /// Unit-free directions (normals), shape (..., 3): `B d`.
    ///
    /// Examples
    /// --------
    /// >>> from armillary.profiles import frame_change
    /// >>> frame_change("unity", "unreal").directions([0, 0, 1])
    /// array([1., 0., 0.])
    fn directions<'py>(
        &self,
        py: Python<'py>,
        d: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (shape, v) = trailing(d, "d", &[3])?;
        let f = self.inner;
        let r = py.detach(|| {
            v.chunks_exact(3)
                .flat_map(|c| f.direction(Vec3::new(c[0], c[1], c[2])).to_array())
                .collect()
        });
        out(py, r, shape)
    }
    /// Quaternions (x, y, z, w), shape (..., 4): `(det(B) B v, w)`.
    ///
    /// Examples
    /// --------
    /// >>> from armillary.profiles import frame_change
    /// >>> import math
    /// >>> yaw90 = [0, math.sin(math.pi / 4), 0, math.cos(math.pi / 4)]
    /// >>> np.round(frame_change("unity", "blender").quats(yaw90), 4) + 0.0
    /// array([ 0.    ,  0.    , -0.7071,  0.7071])
    fn quats<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let (shape, v) = trailing(q, "q", &[4])?;
        let f = self.inner;
        let r = py.detach(|| {
            v.chunks_exact(4)
                .flat_map(|c| f.quat(Quat::new(c[0], c[1], c[2], c[3])).to_array())
                .collect()
        });
        out(py, r, shape)
    }
    /// 3x3 linear maps (rows), shape (..., 3, 3): `B M Bᵀ`.
    ///
    /// Examples
    /// --------
    /// >>> from armillary.profiles import frame_change
    /// >>> np.round(frame_change("unity", "blender").matrices3(np.diag([1.0, 2.0, 3.0])), 4) + 0.0
    /// array([[1., 0., 0.],
    ///        [0., 3., 0.],
    ///        [0., 0., 2.]])
    fn matrices3<'py>(
        &self,
        py: Python<'py>,
        m: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (shape, v) = trailing(m, "m", &[3, 3])?;
        let f = self.inner;
        let r = py.detach(|| {
            v.chunks_exact(9)
                .flat_map(|c| {
                    let m = Mat3::from_rows([
                        [c[0], c[1], c[2]],
                        [c[3], c[4], c[5]],
                        [c[6], c[7], c[8]],
                    ]);
                    f.mat3(&m).to_rows().into_iter().flatten()
                })
                .collect()
        });
        out(py, r, shape)
    }
    /// Affine 4x4 matrices (rows), shape (..., 4, 4): `[B L Bᵀ, s B t; 0 1]`.
    ///
    /// Examples
    /// --------
    /// >>> from armillary.profiles import frame_change
    /// >>> m = np.eye(4)
    /// >>> m[:3, 3] = (1, 2, 3)
    /// >>> frame_change("unity", "unreal").matrices4(m)[:3, 3]
    /// array([300., 100., 200.])
    fn matrices4<'py>(
        &self,
        py: Python<'py>,
        m: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (shape, v) = trailing(m, "m", &[4, 4])?;
        let f = self.inner;
        let r = py.detach(|| {
            v.chunks_exact(16)
                .flat_map(|c| {
                    let rows: [[f64; 4]; 4] =
                        core::array::from_fn(|i| core::array::from_fn(|j| c[4 * i + j]));
                    f.mat4(&Mat4::from_rows(rows))
                        .to_rows()
                        .into_iter()
                        .flatten()
                })
                .collect()
        });
        out(py, r, shape)
    }
    fn __repr__(&self) -> String {
        format!(
            "FrameChange(basis={:?}, scale={})",
            self.inner.basis().to_rows(),
            self.inner.scale()
        )
    }
}

/// World positions of a skeleton over frames: `parents` (J,) with −1 for roots and each
/// parent before its child, `offsets` (J, 3), `translations` (F, J, 3), `rotations`
/// (F, J, 4) (x, y, z, w) → (F, J, 3).
///
/// Examples
/// --------
/// >>> import math
/// >>> from armillary import forward_kinematics
/// >>> parents, offsets = [-1, 0], [[0, 0, 0], [0, 1, 0]]
/// >>> about_z = [0, 0, math.sin(math.pi / 4), math.cos(math.pi / 4)]
/// >>> rotations = [[about_z, [0, 0, 0, 1]]]
/// >>> np.round(forward_kinematics(parents, offsets, [[[0, 0, 0], [0, 0, 0]]], rotations), 4) + 0.0
/// array([[[ 0.,  0.,  0.],
///         [-1.,  0.,  0.]]])
#[pyfunction]
fn forward_kinematics<'py>(
    py: Python<'py>,
    parents: Vec<i64>,
    offsets: &Bound<'py, PyAny>,
    translations: &Bound<'py, PyAny>,
    rotations: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let j = parents.len();
    let par: Vec<Option<usize>> = parents
        .iter()
        .map(|&p| match p {
            -1 => Ok(None),
            p if p >= 0 => Ok(Some(p as usize)),
            p => Err(PyValueError::new_err(format!(
                "parents must be -1 (root) or a joint index, got {p}"
            ))),
        })
        .collect::<PyResult<_>>()?;
    let (os, o) = trailing(offsets, "offsets", &[3])?;
    let (ts, t) = trailing(translations, "translations", &[3])?;
    let (rs, r) = trailing(rotations, "rotations", &[4])?;
    if os != [j, 3] || ts.len() != 3 || ts[1] != j || rs.len() != 3 || rs[..2] != ts[..2] {
        return Err(PyValueError::new_err(format!(
            "expected offsets (J, 3), translations (F, J, 3), rotations (F, J, 4) with J = {j}, \
             got {os:?}, {ts:?}, {rs:?}"
        )));
    }
    let v3 = |d: &[f64]| -> Vec<Vec3<f64>> {
        d.chunks_exact(3)
            .map(|c| Vec3::new(c[0], c[1], c[2]))
            .collect()
    };
    let (o, t) = (v3(&o), v3(&t));
    let r: Vec<Quat<f64>> = r
        .chunks_exact(4)
        .map(|c| Quat::new(c[0], c[1], c[2], c[3]))
        .collect();
    let w = py
        .detach(|| fk::world_positions(&par, &o, &t, &r))
        .or_value_error()?;
    out(py, w.iter().flat_map(|v| v.to_array()).collect(), ts)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyFrameChange>()?;
    m.add_function(wrap_pyfunction!(forward_kinematics, m)?)?;
    Ok(())
}
