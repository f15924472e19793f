//! Module-level conversion functions between orientation representations (Euler angles in
//! every sequence, axis/angle, rotation vectors, matrices, quaternions) and handedness.
//!
//! No math here: arguments are converted (errors name the argument), the core is called
//! (`armillary_core::rotation`), results are wrapped. Angles cross this boundary in degrees
//! when `degrees` is true and are converted with the core's `deg_to_rad`/`rad_to_deg`.

use armillary_core::rotation::{axis_angle as aa, euler, handedness as hd};
use armillary_core::{deg_to_rad, rad_to_deg, Error, Mat3, Mat4, Quat, Vec3};
use numpy::PyArray2;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::args::{mat3, quat, require_finite, vec3, vec4, OrValueError};
use crate::quaternion::PyQuaternion;
use crate::vector3::PyVector3;

fn seq_arg(seq: &str) -> PyResult<euler::EulerSequence> {
    euler::EulerSequence::parse(seq).or_value_error()
}

fn axis_arg(axis: &str) -> PyResult<usize> {
    hd::parse_axis(axis).map_err(|_| {
        PyValueError::new_err(format!("axis must be {}, got {axis:?}", hd::ACCEPTED_AXES))
    })
}

fn to_rad(x: f64, degrees: bool) -> f64 {
    if degrees {
        deg_to_rad(x)
    } else {
        x
    }
}

fn from_rad(x: f64, degrees: bool) -> f64 {
    if degrees {
        rad_to_deg(x)
    } else {
        x
    }
}

fn angles_arg(obj: &Bound<'_, PyAny>, degrees: bool) -> PyResult<[f64; 3]> {
    let a = vec3(obj, "angles")?.to_array();
    require_finite("angles", &a)?;
    Ok(a.map(|x| to_rad(x, degrees)))
}

fn angle_arg(angle: f64, degrees: bool) -> PyResult<f64> {
    require_finite("angle", &[angle])?;
    Ok(to_rad(angle, degrees))
}

fn finite_vec3(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Vec3<f64>> {
    let v = vec3(obj, arg)?;
    require_finite(arg, &v.to_array())?;
    Ok(v)
}

fn finite_quat(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Quat<f64>> {
    let q = quat(obj, arg)?;
    require_finite(arg, &q.to_array())?;
    Ok(q)
}

fn finite_mat3(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Mat3<f64>> {
    let m = mat3(obj, arg)?;
    require_finite(arg, &m.m)?;
    Ok(m)
}

fn tol_arg(tol: f64, arg: &str) -> PyResult<f64> {
    if tol.is_finite() && tol >= 0.0 {
        Ok(tol)
    } else {
        Err(PyValueError::new_err(format!(
            "{arg} must be a finite number >= 0, got {tol}"
        )))
    }
}

fn mat3_out<'py>(py: Python<'py>, m: &Mat3<f64>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let rows: Vec<Vec<f64>> = m.to_rows().iter().map(|r| r.to_vec()).collect();
    PyArray2::from_vec2(py, &rows).map_err(|e| PyValueError::new_err(e.to_string()))
}

fn mat4_out<'py>(py: Python<'py>, m: &Mat4<f64>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let rows: Vec<Vec<f64>> = m.to_rows().iter().map(|r| r.to_vec()).collect();
    PyArray2::from_vec2(py, &rows).map_err(|e| PyValueError::new_err(e.to_string()))
}

fn q_out(q: Quat<f64>) -> PyQuaternion {
    PyQuaternion::wrap(q)
}

fn v_out(v: Vec3<f64>) -> PyVector3 {
    PyVector3::wrap(v)
}

fn tuple3(a: [f64; 3], degrees: bool) -> (f64, f64, f64) {
    (
        from_rad(a[0], degrees),
        from_rad(a[1], degrees),
        from_rad(a[2], degrees),
    )
}

// ------------------------------------------------------------------------- Euler angles

/// Quaternion of Euler angles in sequence `seq`.
#[pyfunction]
#[pyo3(signature = (angles, seq, degrees = false))]
fn euler_to_quat(angles: &Bound<'_, PyAny>, seq: &str, degrees: bool) -> PyResult<PyQuaternion> {
    let s = seq_arg(seq)?;
    let a = angles_arg(angles, degrees)?;
    Ok(q_out(euler::euler_to_quat(a, s).or_value_error()?))
}

/// Euler angles of a quaternion in sequence `seq`.
#[pyfunction]
#[pyo3(signature = (q, seq, degrees = false))]
fn quat_to_euler(q: &Bound<'_, PyAny>, seq: &str, degrees: bool) -> PyResult<(f64, f64, f64)> {
    let s = seq_arg(seq)?;
    let q = finite_quat(q, "q")?;
    Ok(tuple3(
        euler::quat_to_euler(q, s).or_value_error()?,
        degrees,
    ))
}

/// Rotation matrix of Euler angles in sequence `seq`.
#[pyfunction]
#[pyo3(signature = (angles, seq, degrees = false))]
fn euler_to_matrix<'py>(
    py: Python<'py>,
    angles: &Bound<'py, PyAny>,
    seq: &str,
    degrees: bool,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let s = seq_arg(seq)?;
    let a = angles_arg(angles, degrees)?;
    mat3_out(py, &euler::euler_to_mat3(a, s).or_value_error()?)
}

/// Euler angles of a rotation matrix in sequence `seq`.
#[pyfunction]
#[pyo3(signature = (m, seq, degrees = false, tol = 1e-6))]
fn matrix_to_euler(
    m: &Bound<'_, PyAny>,
    seq: &str,
    degrees: bool,
    tol: f64,
) -> PyResult<(f64, f64, f64)> {
    let s = seq_arg(seq)?;
    let m = finite_mat3(m, "m")?;
    let tol = tol_arg(tol, "tol")?;
    Ok(tuple3(
        euler::mat3_to_euler(&m, s, "m", tol).or_value_error()?,
        degrees,
    ))
}

/// Result of `gimbal_lock`: whether a rotation is (near) gimbal lock in a sequence.
/// True in a boolean context when locked.
///
/// Examples
/// --------
/// >>> from armillary import Quaternion
/// >>> from armillary.conversions import gimbal_lock
/// >>> bool(gimbal_lock(Quaternion.euler(90, 0, 0), "ZXY"))
/// True
/// >>> bool(gimbal_lock(Quaternion.euler(10, 20, 30), "ZXY"))
/// False
#[pyclass(module = "armillary", name = "GimbalLock", frozen)]
pub struct PyGimbalLock {
    /// Whether the middle angle is within the tolerance of a singular value.
    ///
    /// Examples
    /// --------
    /// >>> from armillary.conversions import gimbal_lock
    /// >>> gimbal_lock(Quaternion.euler(90, 0, 0), "ZXY").locked
    /// True
    #[pyo3(get)]
    locked: bool,
    /// How far, in degrees, the middle angle is from the nearest singular value.
    ///
    /// Examples
    /// --------
    /// >>> from armillary.conversions import gimbal_lock
    /// >>> round(gimbal_lock(Quaternion.euler(60, 0, 0), "ZXY").margin_degrees, 6)
    /// 30.0
    #[pyo3(get)]
    margin_degrees: f64,
    /// When locked, how the angles of the undetermined pair were chosen; else None.
    ///
    /// Examples
    /// --------
    /// >>> from armillary.conversions import gimbal_lock
    /// >>> gimbal_lock(Quaternion.euler(90, 0, 0), "ZXY").assumption
    /// 'third angle set to 0; only the sum/difference of first and third is determined (the first angle carries it)'
    #[pyo3(get)]
    assumption: Option<String>,
    /// The Euler sequence diagnosed.
    ///
    /// Examples
    /// --------
    /// >>> from armillary.conversions import gimbal_lock
    /// >>> gimbal_lock(Quaternion.identity, "zyx").sequence
    /// 'zyx'
    #[pyo3(get)]
    sequence: String,
}

#[pymethods]
impl PyGimbalLock {
    fn __repr__(&self) -> String {
        let a = match &self.assumption {
            Some(s) => format!("{s:?}"),
            None => "None".into(),
        };
        format!(
            "GimbalLock(sequence={:?}, locked={}, margin_degrees={:?}, assumption={a})",
            self.sequence,
            if self.locked { "True" } else { "False" },
            self.margin_degrees
        )
    }
    fn __bool__(&self) -> bool {
        self.locked
    }
}

/// Gimbal-lock diagnostic of `q` in sequence `seq`.
#[pyfunction]
#[pyo3(signature = (q, seq, tol_degrees = 0.1))]
fn gimbal_lock(q: &Bound<'_, PyAny>, seq: &str, tol_degrees: f64) -> PyResult<PyGimbalLock> {
    let s = seq_arg(seq)?;
    let q = finite_quat(q, "q")?;
    let tol = deg_to_rad(tol_arg(tol_degrees, "tol_degrees")?);
    let g = euler::gimbal_lock(q, s, tol).or_value_error()?;
    let assumption = if g.third_zeroed {
        Some(
            "third angle set to 0; only the sum/difference of first and third is determined \
             (the first angle carries it)"
                .to_string(),
        )
    } else if g.locked {
        Some(
            "near gimbal lock: all three angles were computed (no angle was set to 0), but the \
             first and third are ill-conditioned; their sum/difference is well determined"
                .to_string(),
        )
    } else {
        None
    };
    Ok(PyGimbalLock {
        locked: g.locked,
        margin_degrees: rad_to_deg(g.margin),
        assumption,
        sequence: s.to_string(),
    })
}

// ----------------------------------------------------------- axis/angle, rotation vectors

/// `a aᵀ`.
#[pyfunction]
fn symmetric<'py>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    mat3_out(py, &aa::symmetric(finite_vec3(a, "a")?))
}

/// The cross-product matrix of `a`.
#[pyfunction]
fn skew<'py>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    mat3_out(py, &aa::skew(finite_vec3(a, "a")?))
}

/// Rodrigues' matrix of `angle` about `axis`.
#[pyfunction]
#[pyo3(signature = (axis, angle, degrees = false))]
fn axis_angle_to_matrix<'py>(
    py: Python<'py>,
    axis: &Bound<'py, PyAny>,
    angle: f64,
    degrees: bool,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let a = finite_vec3(axis, "axis")?;
    let t = angle_arg(angle, degrees)?;
    mat3_out(py, &aa::axis_angle_to_mat3(a, t).or_value_error()?)
}

/// `v` rotated by `angle` about `axis` (vector form of Rodrigues' formula).
#[pyfunction]
#[pyo3(signature = (v, axis, angle, degrees = false))]
fn rotate_axis_angle(
    v: &Bound<'_, PyAny>,
    axis: &Bound<'_, PyAny>,
    angle: f64,
    degrees: bool,
) -> PyResult<PyVector3> {
    let x = finite_vec3(v, "v")?;
    let a = finite_vec3(axis, "axis")?;
    let t = angle_arg(angle, degrees)?;
    Ok(v_out(aa::rotate_axis_angle(x, a, t).or_value_error()?))
}

/// Quaternion of `angle` about `axis`.
#[pyfunction]
#[pyo3(signature = (axis, angle, degrees = false))]
fn axis_angle_to_quat(
    axis: &Bound<'_, PyAny>,
    angle: f64,
    degrees: bool,
) -> PyResult<PyQuaternion> {
    let a = finite_vec3(axis, "axis")?;
    let t = angle_arg(angle, degrees)?;
    Ok(q_out(aa::axis_angle_to_quat(a, t).or_value_error()?))
}

/// Unit axis and angle in [0, π] (or [0, 180] degrees) of a quaternion.
#[pyfunction]
#[pyo3(signature = (q, degrees = false))]
fn quat_to_axis_angle(q: &Bound<'_, PyAny>, degrees: bool) -> PyResult<(PyVector3, f64)> {
    let q = finite_quat(q, "q")?;
    let (a, t) = aa::quat_to_axis_angle(q).or_value_error()?;
    Ok((v_out(a), from_rad(t, degrees)))
}

/// Unit axis and angle of a rotation matrix.
#[pyfunction]
#[pyo3(signature = (m, degrees = false, tol = 1e-6))]
fn matrix_to_axis_angle(
    m: &Bound<'_, PyAny>,
    degrees: bool,
    tol: f64,
) -> PyResult<(PyVector3, f64)> {
    let m = finite_mat3(m, "m")?;
    let tol = tol_arg(tol, "tol")?;
    let q = aa::mat3_to_quat(&m, "m", tol).or_value_error()?;
    let (a, t) = aa::quat_to_axis_angle(q).or_value_error()?;
    Ok((v_out(a), from_rad(t, degrees)))
}

/// Quaternion of a rotation vector (radians).
#[pyfunction]
fn rotvec_to_quat(rotvec: &Bound<'_, PyAny>) -> PyResult<PyQuaternion> {
    let v = finite_vec3(rotvec, "rotvec")?;
    Ok(q_out(aa::rotvec_to_quat(v).or_value_error()?))
}

/// Shortest rotation vector (radians) of a quaternion.
#[pyfunction]
fn quat_to_rotvec(q: &Bound<'_, PyAny>) -> PyResult<PyVector3> {
    let q = finite_quat(q, "q")?;
    Ok(v_out(aa::quat_to_rotvec(q).or_value_error()?))
}

/// Rotation matrix of a rotation vector (radians).
#[pyfunction]
fn rotvec_to_matrix<'py>(
    py: Python<'py>,
    rotvec: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let v = finite_vec3(rotvec, "rotvec")?;
    mat3_out(py, &aa::rotvec_to_mat3(v).or_value_error()?)
}

/// Shortest rotation vector (radians) of a rotation matrix.
#[pyfunction]
#[pyo3(signature = (m, tol = 1e-6))]
fn matrix_to_rotvec(m: &Bound<'_, PyAny>, tol: f64) -> PyResult<PyVector3> {
    let m = finite_mat3(m, "m")?;
    let tol = tol_arg(tol, "tol")?;
    let q = aa::mat3_to_quat(&m, "m", tol).or_value_error()?;
    Ok(v_out(aa::quat_to_rotvec(q).or_value_error()?))
}

// --------------------------------------------------------------------------- matrices

/// Rotation matrix of a quaternion, normalised implicitly (`Quat::to_rotation_mat3`).
#[pyfunction]
fn quat_to_matrix<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let q = finite_quat(q, "q")?;
    let m = q
        .to_rotation_mat3()
        .ok_or(Error::ZeroLength { arg: "q" })
        .map_err(crate::args::value_error)?;
    mat3_out(py, &m)
}

/// Unit quaternion of a rotation matrix (checked).
#[pyfunction]
#[pyo3(signature = (m, tol = 1e-6))]
fn matrix_to_quat(m: &Bound<'_, PyAny>, tol: f64) -> PyResult<PyQuaternion> {
    let m = finite_mat3(m, "m")?;
    let tol = tol_arg(tol, "tol")?;
    Ok(q_out(aa::mat3_to_quat(&m, "m", tol).or_value_error()?))
}

/// True when `m` is orthonormal within `tol` with determinant > 0.
#[pyfunction]
#[pyo3(signature = (m, tol = 1e-9))]
fn is_rotation_matrix(m: &Bound<'_, PyAny>, tol: f64) -> PyResult<bool> {
    let m = mat3(m, "m")?;
    let tol = tol_arg(tol, "tol")?;
    Ok(m.is_rotation(tol))
}

/// True when `m` has orthonormal columns within `tol` (a rotation or a reflection).
#[pyfunction]
#[pyo3(signature = (m, tol = 1e-9))]
fn is_orthonormal(m: &Bound<'_, PyAny>, tol: f64) -> PyResult<bool> {
    let m = mat3(m, "m")?;
    let tol = tol_arg(tol, "tol")?;
    Ok(m.is_orthonormal(tol))
}

/// The nearest rotation matrix (orthogonal polar factor).
#[pyfunction]
fn orthonormalize<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let m = finite_mat3(m, "m")?;
    // The core names its argument "matrix"; here it is called `m`.
    let r = m.orthonormalize().map_err(|e| match e {
        Error::Singular { .. } => Error::Singular { arg: "m" },
        Error::NotRotation { detail, .. } => Error::NotRotation { arg: "m", detail },
        Error::NonFinite { .. } => Error::NonFinite { arg: "m" },
        other => other,
    });
    mat3_out(py, &r.or_value_error()?)
}

// ------------------------------------------------------------------------- handedness

/// A point in the frame with `axis` flipped.
#[pyfunction]
#[pyo3(signature = (p, axis = "z"))]
fn mirror_point(p: &Bound<'_, PyAny>, axis: &str) -> PyResult<PyVector3> {
    let k = axis_arg(axis)?;
    Ok(v_out(hd::mirror_vec(finite_vec3(p, "p")?, k)))
}

/// A direction in the frame with `axis` flipped.
#[pyfunction]
#[pyo3(signature = (d, axis = "z"))]
fn mirror_direction(d: &Bound<'_, PyAny>, axis: &str) -> PyResult<PyVector3> {
    let k = axis_arg(axis)?;
    Ok(v_out(hd::mirror_vec(finite_vec3(d, "d")?, k)))
}

/// A rotation quaternion in the frame with `axis` flipped.
#[pyfunction]
#[pyo3(signature = (q, axis = "z"))]
fn mirror_quat(q: &Bound<'_, PyAny>, axis: &str) -> PyResult<PyQuaternion> {
    let k = axis_arg(axis)?;
    Ok(q_out(hd::mirror_quat(finite_quat(q, "q")?, k)))
}

/// `S M S` for a 3x3 or 4x4 matrix given as rows; returns an array of the same shape.
#[pyfunction]
#[pyo3(signature = (m, axis = "z"))]
fn mirror_matrix<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
    axis: &str,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let k = axis_arg(axis)?;
    match m.len().ok() {
        Some(4) => {
            let mut rows = [[0.0; 4]; 4];
            for (i, r) in rows.iter_mut().enumerate() {
                let row = m.get_item(i)?;
                *r = vec4(&row, &format!("m[{i}]"))?.to_array();
            }
            let m4 = Mat4::from_rows(rows);
            require_finite("m", &m4.m)?;
            mat4_out(py, &hd::mirror_mat4(&m4, k))
        }
        Some(3) | None => mat3_out(py, &hd::mirror_mat3(&finite_mat3(m, "m")?, k)),
        Some(n) => Err(PyValueError::new_err(format!(
            "m must be a 3x3 or 4x4 matrix, got {n} rows"
        ))),
    }
}

/// Euler angles of the mirrored rotation, same sequence.
#[pyfunction]
#[pyo3(signature = (angles, seq, axis = "z", degrees = false))]
fn mirror_euler(
    angles: &Bound<'_, PyAny>,
    seq: &str,
    axis: &str,
    degrees: bool,
) -> PyResult<(f64, f64, f64)> {
    let s = seq_arg(seq)?;
    let k = axis_arg(axis)?;
    // Mirroring only changes signs, so it is done in the caller's unit.
    let a = vec3(angles, "angles")?.to_array();
    require_finite("angles", &a)?;
    let _ = degrees;
    let r = hd::mirror_euler(a, s, k);
    Ok((r[0], r[1], r[2]))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyGimbalLock>()?;
    m.add_function(wrap_pyfunction!(euler_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(quat_to_euler, m)?)?;
    m.add_function(wrap_pyfunction!(euler_to_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(matrix_to_euler, m)?)?;
    m.add_function(wrap_pyfunction!(gimbal_lock, m)?)?;
    m.add_function(wrap_pyfunction!(symmetric, m)?)?;
    m.add_function(wrap_pyfunction!(skew, m)?)?;
    m.add_function(wrap_pyfunction!(axis_angle_to_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(rotate_axis_angle, m)?)?;
    m.add_function(wrap_pyfunction!(axis_angle_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(quat_to_axis_angle, m)?)?;
    m.add_function(wrap_pyfunction!(matrix_to_axis_angle, m)?)?;
    m.add_function(wrap_pyfunction!(rotvec_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(quat_to_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(rotvec_to_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(matrix_to_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(quat_to_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(matrix_to_quat, m)?)?;
    m.add_function(wrap_pyfunction!(is_rotation_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(is_orthonormal, m)?)?;
    m.add_function(wrap_pyfunction!(orthonormalize, m)?)?;
    m.add_function(wrap_pyfunction!(mirror_point, m)?)?;
    m.add_function(wrap_pyfunction!(mirror_direction, m)?)?;
    m.add_function(wrap_pyfunction!(mirror_quat, m)?)?;
    m.add_function(wrap_pyfunction!(mirror_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(mirror_euler, m)?)?;
    Ok(())
}
