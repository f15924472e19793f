//! `armillary.interpolation`'s compiled parts: slerp/nlerp/squad, SquadSpline, Catmull–Rom
//! curves, keyframe tracks, path-controlled motion, Euler blending. No math here: each call
//! converts arguments, runs the core (without the GIL for arrays of times), converts back.

use armillary_core::batch::for_each_row;
use armillary_core::interp::catmull_rom::CatmullRom;
use armillary_core::interp::euler as ie;
use armillary_core::interp::path::{Orientation, PathMotion};
use armillary_core::interp::quaternion as iq;
use armillary_core::interp::rotation_spline::RotationSpline;
use armillary_core::interp::track::{Interpolation, QuatTrack, Vec3Track, Wrap};
use armillary_core::{Quat, Vec3};
use numpy::{PyArray1, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use pyo3::IntoPyObjectExt;

use crate::args::{
    f64_array, floats_1d, quat, require_finite, rows, rows_array, type_name, vec3, OrValueError,
};
use crate::quaternion::PyQuaternion;
use crate::vector3::PyVector3;

/// The arguments that rebuild an object (`__getnewargs_ex__`, for pickling): copies of
/// its inputs as converted (so that a later change to the caller's arrays does not change
/// what is pickled), positional and by keyword.
type NewArgs = (Py<PyTuple>, Py<PyDict>);

fn new_args<'py>(
    py: Python<'py>,
    args: Vec<Bound<'py, PyAny>>,
    kwargs: &[(&str, Bound<'py, PyAny>)],
) -> PyResult<NewArgs> {
    let d = PyDict::new(py);
    for (k, v) in kwargs {
        d.set_item(k, v)?;
    }
    Ok((PyTuple::new(py, args)?.unbind(), d.unbind()))
}

/// `x` as a new 1-D float64 array.
fn floats_array<'py>(py: Python<'py>, x: &[f64]) -> Bound<'py, PyAny> {
    PyArray1::from_slice(py, x).into_any()
}

fn quats_array<'py>(py: Python<'py>, q: &[Quat<f64>]) -> PyResult<Bound<'py, PyAny>> {
    rows_array(py, q.iter().map(|q| q.to_array()))
}

fn vecs_array<'py>(py: Python<'py>, v: &[Vec3<f64>]) -> PyResult<Bound<'py, PyAny>> {
    rows_array(py, v.iter().map(|v| v.to_array()))
}

/// Evaluates `f` at a scalar time (returning `scalar(f(t))`) or at every element of an array
/// of times (returning an array of shape `t.shape + (K,)`, computed without the GIL).
fn dispatch<'py, const K: usize, F, S>(
    py: Python<'py>,
    t: &Bound<'py, PyAny>,
    arg: &str,
    f: F,
    scalar: S,
) -> PyResult<Bound<'py, PyAny>>
where
    F: Fn(f64) -> [f64; K] + Sync,
    S: FnOnce(Python<'py>, [f64; K]) -> PyResult<Bound<'py, PyAny>>,
{
    if let Ok(x) = t.extract::<f64>() {
        require_finite(arg, &[x])?;
        return scalar(py, f(x));
    }
    sample_array::<K, _>(py, t, arg, |ts, out| {
        for_each_row::<f64, K, _>(out, |i| Ok(f(ts[i])))
    })
}

/// As [`dispatch`] for the rotation splines, whose arrays of times are sampled by their
/// core `sample_many` (gather, then one vectorised interpolation pass).
fn dispatch_rotations<'py, F, M>(
    py: Python<'py>,
    t: &Bound<'py, PyAny>,
    f: F,
    many: M,
) -> PyResult<Bound<'py, PyAny>>
where
    F: Fn(f64) -> [f64; 4] + Sync,
    M: Fn(&[f64], &mut [f64]) -> armillary_core::batch::BatchResult + Sync,
{
    if t.extract::<f64>().is_ok() {
        return dispatch(py, t, "t", f, wrap_q);
    }
    sample_array::<4, _>(py, t, "t", many)
}

/// The array path of [`dispatch`]: `t` as finite float64 times, `many(times, out)` run
/// without the GIL into rows of `K`, returned with shape `t.shape + (K,)`.
fn sample_array<'py, const K: usize, M>(
    py: Python<'py>,
    t: &Bound<'py, PyAny>,
    arg: &str,
    many: M,
) -> PyResult<Bound<'py, PyAny>>
where
    M: Fn(&[f64], &mut [f64]) -> armillary_core::batch::BatchResult + Sync,
{
    let a = f64_array(t, arg)?;
    let mut shape = a.shape().to_vec();
    let ts = a.as_slice()?.to_vec();
    if ts.iter().any(|v| !v.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{arg} must be finite (got NaN or infinity)"
        )));
    }
    let mut out = vec![0.0; ts.len() * K];
    py.detach(|| many(&ts, &mut out))
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    shape.push(K);
    Ok(PyArray1::from_vec(py, out).reshape(shape)?.into_any())
}

fn wrap_v3(py: Python<'_>, a: [f64; 3]) -> PyResult<Bound<'_, PyAny>> {
    Ok(Bound::new(py, PyVector3::wrap(Vec3::from_array(a)))?.into_any())
}
fn wrap_q(py: Python<'_>, a: [f64; 4]) -> PyResult<Bound<'_, PyAny>> {
    Ok(Bound::new(py, PyQuaternion::wrap(Quat::from_array(a)))?.into_any())
}

/// Quaternions from an (n, 4) array-like, or from a rotation object with `as_quat()`
/// (scipy's or armillary's `Rotation`, scalar-last).
fn quats(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Vec<Quat<f64>>> {
    let rows4 = if obj.hasattr("as_quat")? {
        rows::<4>(&obj.call_method0("as_quat")?, arg)?
    } else {
        rows::<4>(obj, arg)?
    };
    Ok(rows4.into_iter().map(Quat::from_array).collect())
}
fn vecs(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Vec<Vec3<f64>>> {
    Ok(rows::<3>(obj, arg)?
        .into_iter()
        .map(Vec3::from_array)
        .collect())
}
fn unit(q: Quat<f64>, arg: &str) -> PyResult<Quat<f64>> {
    require_finite(arg, &q.to_array())?;
    q.try_normalize().ok_or_else(|| {
        PyValueError::new_err(format!("{arg} is the zero quaternion, not a rotation"))
    })
}

/// Spherical linear interpolation between unit quaternions; the short way unless
/// `shortest=False`; `t` is not clamped.
///
/// Examples
/// --------
/// >>> from armillary import Quaternion, slerp
/// >>> a, b = Quaternion.identity, Quaternion.euler(0, 90, 0)
/// >>> slerp(a, b, 0.5) == Quaternion.euler(0, 45, 0), slerp(a, b, 1.5) == Quaternion.euler(0, 135, 0)
/// (True, True)
#[pyfunction]
#[pyo3(signature = (p, q, t, *, shortest = true))]
fn slerp(
    p: &Bound<'_, PyAny>,
    q: &Bound<'_, PyAny>,
    t: f64,
    shortest: bool,
) -> PyResult<PyQuaternion> {
    let (p, q) = (unit(quat(p, "p")?, "p")?, unit(quat(q, "q")?, "q")?);
    require_finite("t", &[t])?;
    Ok(PyQuaternion::wrap(iq::slerp(p, q, t, shortest)))
}

/// Normalised linear interpolation; the short way unless `shortest=False`; `t` not clamped.
///
/// Examples
/// --------
/// >>> from armillary import Quaternion, nlerp
/// >>> a, b = Quaternion.identity, Quaternion.euler(0, 90, 0)
/// >>> nlerp(a, b, 0.5) == Quaternion.euler(0, 45, 0), round(nlerp(a, b, 0.25).angle(a), 3)
/// (True, 21.598)
#[pyfunction]
#[pyo3(signature = (p, q, t, *, shortest = true))]
fn nlerp(
    p: &Bound<'_, PyAny>,
    q: &Bound<'_, PyAny>,
    t: f64,
    shortest: bool,
) -> PyResult<PyQuaternion> {
    let (p, q) = (unit(quat(p, "p")?, "p")?, unit(quat(q, "q")?, "q")?);
    require_finite("t", &[t])?;
    iq::nlerp(p, q, t, shortest)
        .map(PyQuaternion::wrap)
        .ok_or_else(|| {
            PyValueError::new_err(
                "nlerp of opposite quaternions on the long way passes through zero",
            )
        })
}

/// `squad(q0, q1, a0, b0, t) = slerp(slerp(q0, q1, t), slerp(a0, b0, t), 2t(1 − t))`.
///
/// Examples
/// --------
/// >>> from armillary import Quaternion, squad
/// >>> a, b = Quaternion.identity, Quaternion.euler(0, 90, 0)
/// >>> squad(a, b, a, b, 0.5) == Quaternion.euler(0, 45, 0)
/// True
#[pyfunction]
fn squad(
    q0: &Bound<'_, PyAny>,
    q1: &Bound<'_, PyAny>,
    a0: &Bound<'_, PyAny>,
    b0: &Bound<'_, PyAny>,
    t: f64,
) -> PyResult<PyQuaternion> {
    let q0 = unit(quat(q0, "q0")?, "q0")?;
    let q1 = unit(quat(q1, "q1")?, "q1")?;
    let a0 = unit(quat(a0, "a0")?, "a0")?;
    let b0 = unit(quat(b0, "b0")?, "b0")?;
    require_finite("t", &[t])?;
    Ok(PyQuaternion::wrap(iq::squad(q0, q1, a0, b0, t)))
}

/// The squad control point at `q` between neighbours `prev` and `next`.
///
/// Examples
/// --------
/// >>> from armillary import Quaternion, squad_control_point
/// >>> keys = [Quaternion.euler(0, 0, 0), Quaternion.euler(0, 45, 0), Quaternion.euler(0, 90, 0)]
/// >>> squad_control_point(*keys) == keys[1]
/// True
#[pyfunction]
#[pyo3(signature = (prev, q, next, dt_prev = 1.0, dt_next = 1.0))]
fn squad_control_point(
    prev: &Bound<'_, PyAny>,
    q: &Bound<'_, PyAny>,
    next: &Bound<'_, PyAny>,
    dt_prev: f64,
    dt_next: f64,
) -> PyResult<PyQuaternion> {
    let prev = unit(quat(prev, "prev")?, "prev")?;
    let q = unit(quat(q, "q")?, "q")?;
    let next = unit(quat(next, "next")?, "next")?;
    if !(dt_prev > 0.0 && dt_next > 0.0 && dt_prev.is_finite() && dt_next.is_finite()) {
        return Err(PyValueError::new_err(
            "dt_prev and dt_next must be positive and finite",
        ));
    }
    Ok(PyQuaternion::wrap(iq::squad_control_point(
        prev, q, next, dt_prev, dt_next,
    )))
}

/// Flips signs along a sequence of quaternions (shape (n, 4)) so neighbours have
/// non-negative dot products; returns a new (n, 4) array.
///
/// Examples
/// --------
/// >>> from armillary import unflip
/// >>> unflip([[0, 0, 0, 1], [0, 0, 0, -1], [0, 0.6, 0, -0.8]]) + 0.0
/// array([[ 0. ,  0. ,  0. ,  1. ],
///        [ 0. ,  0. ,  0. ,  1. ],
///        [ 0. , -0.6,  0. ,  0.8]])
#[pyfunction]
fn unflip<'py>(py: Python<'py>, quaternions: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let mut q = quats(quaternions, "quaternions")?;
    iq::unflip(&mut q);
    rows_array(py, q.iter().map(|q| q.to_array()))
}

/// Component-wise blend `a + (b − a) t` of two Euler triples.
///
/// Examples
/// --------
/// >>> from armillary import lerp_euler
/// >>> lerp_euler((0, 350, 0), (0, 10, 0), 0.5)
/// Vector3(0.0, 180.0, 0.0)
#[pyfunction]
fn lerp_euler(a: &Bound<'_, PyAny>, b: &Bound<'_, PyAny>, t: f64) -> PyResult<PyVector3> {
    Ok(PyVector3::wrap(ie::lerp_euler(
        vec3(a, "a")?,
        vec3(b, "b")?,
        t,
    )))
}

/// Unwraps a sequence of Euler triples (shape (n, 3)) so no component jumps by more than half
/// a turn; returns a new (n, 3) array.
///
/// Examples
/// --------
/// >>> from armillary import unwrap_euler
/// >>> unwrap_euler([[0, 350, 0], [0, 10, 0], [0, 30, 0]])
/// array([[  0., 350.,   0.],
///        [  0., 370.,   0.],
///        [  0., 390.,   0.]])
#[pyfunction]
#[pyo3(signature = (angles, degrees = true))]
fn unwrap_euler<'py>(
    py: Python<'py>,
    angles: &Bound<'py, PyAny>,
    degrees: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let mut v = vecs(angles, "angles")?;
    ie::unwrap_euler(
        &mut v,
        if degrees {
            360.0
        } else {
            std::f64::consts::TAU
        },
    );
    rows_array(py, v.iter().map(|v| v.to_array()))
}

/// A C¹ squad spline through timed key orientations.
///
/// Examples
/// --------
/// >>> from armillary import Quaternion, SquadSpline
/// >>> keys = [Quaternion.identity, Quaternion.euler(0, 90, 0), Quaternion.euler(0, 180, 0)]
/// >>> spline = SquadSpline([0, 1, 2], keys)
/// >>> spline(1.0) == keys[1], spline(0.5) == Quaternion.euler(0, 45, 0)
/// (True, True)
/// >>> spline([0.0, 2.0]).shape
/// (2, 4)
#[pyclass(module = "armillary", name = "SquadSpline", frozen)]
pub struct PySquadSpline {
    inner: iq::SquadSpline<f64>,
    newargs: NewArgs,
}

#[pymethods]
impl PySquadSpline {
    #[new]
    fn new(
        py: Python<'_>,
        times: &Bound<'_, PyAny>,
        rotations: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let t = floats_1d(times, "times")?;
        let q = quats(rotations, "rotations")?;
        Ok(Self {
            inner: iq::SquadSpline::new(&t, &q).or_value_error()?,
            newargs: new_args(py, vec![floats_array(py, &t), quats_array(py, &q)?], &[])?,
        })
    }
    fn __getnewargs_ex__(&self, py: Python<'_>) -> NewArgs {
        (self.newargs.0.clone_ref(py), self.newargs.1.clone_ref(py))
    }
    /// The orientation at time(s) `t` (clamped to the key range).
    fn __call__<'py>(&self, py: Python<'py>, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        dispatch_rotations(
            py,
            t,
            |x| self.inner.sample(x).to_array(),
            |ts, out| self.inner.sample_many(ts, out),
        )
    }
    /// The key times, shape (n,).
    ///
    /// Examples
    /// --------
    /// >>> SquadSpline([0, 1, 2], [Quaternion.identity] * 3).times
    /// array([0., 1., 2.])
    #[getter]
    fn times<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.times())
    }
    /// The key orientations (x, y, z, w), shape (n, 4).
    ///
    /// Examples
    /// --------
    /// >>> spline = SquadSpline([0, 1], [Quaternion.identity, Quaternion.euler(0, 90, 0)])
    /// >>> np.round(spline.keys, 4)
    /// array([[0.    , 0.    , 0.    , 1.    ],
    ///        [0.    , 0.7071, 0.    , 0.7071]])
    #[getter]
    fn keys<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        rows_array(py, self.inner.keys().iter().map(|q| q.to_array()))
    }
}

/// The iteration keywords of `QuatRotationSpline`, with TypeErrors that name them.
fn max_iter_arg(obj: &Bound<'_, PyAny>) -> PyResult<i64> {
    if obj.is_instance_of::<pyo3::types::PyBool>() {
        return Err(PyTypeError::new_err("max_iter must be an int, got bool"));
    }
    obj.extract().map_err(|_| {
        PyTypeError::new_err(format!("max_iter must be an int, got {}", type_name(obj)))
    })
}
fn tol_arg(obj: &Bound<'_, PyAny>) -> PyResult<f64> {
    obj.extract()
        .map_err(|_| PyTypeError::new_err(format!("tol must be a number, got {}", type_name(obj))))
}
fn converge_arg(obj: &Bound<'_, PyAny>) -> PyResult<bool> {
    obj.extract().map_err(|_| {
        PyTypeError::new_err(format!("converge must be a bool, got {}", type_name(obj)))
    })
}

/// A C² rotation spline (scipy's `RotationSpline` method): continuous angular rate and
/// acceleration. Takes quaternions (or rows of them) and returns `Quaternion`s / arrays;
/// `armillary.RotationSpline` is the scipy drop-in built on it, which takes and returns
/// `armillary.Rotation` objects. By default the angular rates are iterated to convergence
/// (`max_iter=100`, `converge=True`); the drop-in passes scipy's limits.
///
/// Examples
/// --------
/// >>> from armillary import Quaternion, QuatRotationSpline
/// >>> keys = [Quaternion.identity, Quaternion.euler(0, 90, 0), Quaternion.euler(0, 180, 0)]
/// >>> spline = QuatRotationSpline([0, 1, 2], keys)
/// >>> spline(1.0) == keys[1], spline(0.5) == Quaternion.euler(0, 45, 0)
/// (True, True)
/// >>> np.round(spline(0.5, order=1), 4)
/// array([0.    , 1.5708, 0.    ])
#[pyclass(module = "armillary", name = "QuatRotationSpline", frozen)]
pub struct PyRotationSpline {
    inner: RotationSpline<f64>,
    newargs: NewArgs,
}

#[pymethods]
impl PyRotationSpline {
    #[new]
    #[pyo3(signature = (times, rotations, *, max_iter = 100, tol = 1e-9, converge = true))]
    fn new(
        py: Python<'_>,
        times: &Bound<'_, PyAny>,
        rotations: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = max_iter_arg)] max_iter: i64,
        #[pyo3(from_py_with = tol_arg)] tol: f64,
        #[pyo3(from_py_with = converge_arg)] converge: bool,
    ) -> PyResult<Self> {
        let t = floats_1d(times, "times")?;
        let q = quats(rotations, "rotations")?;
        let max_iter = usize::try_from(max_iter)
            .map_err(|_| PyValueError::new_err(format!("max_iter must be >= 0, got {max_iter}")))?;
        if !(tol.is_finite() && tol > 0.0) {
            return Err(PyValueError::new_err(format!(
                "tol must be a positive finite number, got {tol}"
            )));
        }
        let newargs = new_args(
            py,
            vec![floats_array(py, &t), quats_array(py, &q)?],
            &[
                ("max_iter", max_iter.into_bound_py_any(py)?),
                ("tol", tol.into_bound_py_any(py)?),
                ("converge", converge.into_bound_py_any(py)?),
            ],
        )?;
        Ok(Self {
            inner: RotationSpline::with_iteration(&t, &q, max_iter, tol, converge)
                .or_value_error()?,
            newargs,
        })
    }
    fn __getnewargs_ex__(&self, py: Python<'_>) -> NewArgs {
        (self.newargs.0.clone_ref(py), self.newargs.1.clone_ref(py))
    }
    /// Rotation (`order=0`), angular rate (1, rad per time unit) or angular acceleration (2)
    /// at time(s) `t`.
    #[pyo3(signature = (t, order = 0))]
    fn __call__<'py>(
        &self,
        py: Python<'py>,
        t: &Bound<'py, PyAny>,
        order: u8,
    ) -> PyResult<Bound<'py, PyAny>> {
        match order {
            0 => dispatch(py, t, "t", |x| self.inner.sample(x).to_array(), wrap_q),
            1 => dispatch(
                py,
                t,
                "t",
                |x| self.inner.angular_rate(x).to_array(),
                wrap_v3,
            ),
            2 => dispatch(
                py,
                t,
                "t",
                |x| self.inner.angular_acceleration(x).to_array(),
                wrap_v3,
            ),
            _ => Err(PyValueError::new_err(format!(
                "order must be 0, 1 or 2, got {order}"
            ))),
        }
    }
    /// The key times, shape (n,).
    ///
    /// Examples
    /// --------
    /// >>> QuatRotationSpline([0, 1, 2], [Quaternion.identity] * 3).times
    /// array([0., 1., 2.])
    #[getter]
    fn times<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.times())
    }
    /// The cubic coefficients of each segment's rotation vector, shape (segments, 3, 3):
    /// `[i, 0]` of τ³, `[i, 1]` of τ², `[i, 2]` of τ (τ from the segment's first key).
    ///
    /// Examples
    /// --------
    /// >>> spline = QuatRotationSpline([0, 1, 2], [Quaternion.identity] * 3)
    /// >>> spline.coefficients.shape
    /// (2, 3, 3)
    #[getter]
    fn coefficients<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let flat: Vec<f64> = self
            .inner
            .coefficients()
            .iter()
            .flat_map(|c| c.iter().flat_map(|v| v.to_array()))
            .collect();
        let m = self.inner.coefficients().len();
        Ok(PyArray1::from_vec(py, flat).reshape([m, 3, 3])?.into_any())
    }
}

fn alpha_of(p: &Bound<'_, PyAny>) -> PyResult<f64> {
    if let Ok(x) = p.extract::<f64>() {
        return Ok(x);
    }
    match p.extract::<String>()?.as_str() {
        "uniform" => Ok(0.0),
        "centripetal" => Ok(0.5),
        "chordal" => Ok(1.0),
        other => Err(PyValueError::new_err(format!(
            "parameterization must be 'uniform', 'centripetal', 'chordal' or a number in [0, 1], got {other:?}"
        ))),
    }
}

/// A Catmull–Rom curve through control points.
///
/// Examples
/// --------
/// >>> from armillary import CatmullRom
/// >>> curve = CatmullRom([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], closed=True)
/// >>> curve.segments, round(curve.length, 4)
/// (4, 4.2038)
/// >>> curve(0.0), curve.point(1.0)
/// (Vector3(0.0, 0.0, 0.0), Vector3(1.0, 0.0, 0.0))
#[pyclass(module = "armillary", name = "CatmullRom", frozen)]
pub struct PyCatmullRom {
    inner: CatmullRom<f64>,
    newargs: NewArgs,
}

#[pymethods]
impl PyCatmullRom {
    #[new]
    #[pyo3(signature = (points, parameterization = None, tension = 0.0, closed = false))]
    fn new(
        py: Python<'_>,
        points: &Bound<'_, PyAny>,
        parameterization: Option<&Bound<'_, PyAny>>,
        tension: f64,
        closed: bool,
    ) -> PyResult<Self> {
        let alpha = match parameterization {
            Some(p) => alpha_of(p)?,
            None => 0.0,
        };
        let pts = vecs(points, "points")?;
        let newargs = new_args(
            py,
            vec![
                vecs_array(py, &pts)?,
                alpha.into_bound_py_any(py)?,
                tension.into_bound_py_any(py)?,
                closed.into_bound_py_any(py)?,
            ],
            &[],
        )?;
        Ok(Self {
            inner: CatmullRom::new(&pts, alpha, tension, closed).or_value_error()?,
            newargs,
        })
    }
    fn __getnewargs_ex__(&self, py: Python<'_>) -> NewArgs {
        (self.newargs.0.clone_ref(py), self.newargs.1.clone_ref(py))
    }
    /// The point at curve parameter(s) `s` in [0, segments] (clamped).
    fn __call__<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.point(py, s)
    }
    /// The point at curve parameter(s) `s` in [0, segments] (clamped): a Vector3, or an array of shape `s.shape + (3,)`.
    ///
    /// Examples
    /// --------
    /// >>> curve = CatmullRom([(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)])
    /// >>> curve.point(1.5), curve.point([0.0, 3.0])
    /// (Vector3(1.5, 0.0, 0.0), array([[0., 0., 0.],
    ///        [3., 0., 0.]]))
    fn point<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        dispatch(py, s, "s", |x| self.inner.point(x).to_array(), wrap_v3)
    }
    /// The tangent `dP/ds` at `s` (not normalised; for the uniform curve `(P_{i+1} − P_{i−1})/2` at point i).
    ///
    /// Examples
    /// --------
    /// >>> curve = CatmullRom([(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)])
    /// >>> curve.derivative(1.0)
    /// Vector3(1.0, 0.0, 0.0)
    fn derivative<'py>(
        &self,
        py: Python<'py>,
        s: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        dispatch(py, s, "s", |x| self.inner.derivative(x).to_array(), wrap_v3)
    }
    /// The second derivative `d²P/ds²` at `s`.
    ///
    /// Examples
    /// --------
    /// >>> curve = CatmullRom([(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)])
    /// >>> curve.second_derivative(1.5)
    /// Vector3(0.0, 0.0, 0.0)
    fn second_derivative<'py>(
        &self,
        py: Python<'py>,
        s: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        dispatch(
            py,
            s,
            "s",
            |x| self.inner.second_derivative(x).to_array(),
            wrap_v3,
        )
    }
    /// The point at arc length(s) `d` from the start (constant-speed motion: `d = speed · t`).
    ///
    /// Examples
    /// --------
    /// >>> curve = CatmullRom([(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)])
    /// >>> format(curve.point_at_distance(2.5), ".4f")
    /// 'Vector3(2.5000, 0.0000, 0.0000)'
    fn point_at_distance<'py>(
        &self,
        py: Python<'py>,
        d: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        dispatch(
            py,
            d,
            "d",
            |x| self.inner.point_at_distance(x).to_array(),
            wrap_v3,
        )
    }
    /// The curve parameter `s` at arc length `d` (Gauss–Legendre table and Newton's method).
    ///
    /// Examples
    /// --------
    /// >>> curve = CatmullRom([(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)])
    /// >>> round(curve.param_at_distance(1.5), 6)
    /// 1.5
    fn param_at_distance(&self, d: f64) -> PyResult<f64> {
        require_finite("d", &[d])?;
        Ok(self.inner.param_at_distance(d))
    }
    /// The arc length from the start to parameter `s`.
    ///
    /// Examples
    /// --------
    /// >>> curve = CatmullRom([(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)])
    /// >>> round(curve.distance_at(2.0), 6)
    /// 2.0
    fn distance_at(&self, s: f64) -> PyResult<f64> {
        require_finite("s", &[s])?;
        Ok(self.inner.distance_at(s))
    }
    /// The total arc length.
    ///
    /// Examples
    /// --------
    /// >>> round(CatmullRom([(0, 0, 0), (3, 0, 0), (3, 4, 0)]).length, 4)
    /// 7.1593
    #[getter]
    fn length(&self) -> f64 {
        self.inner.length()
    }
    /// The number of segments (one fewer than the points, as many for a closed curve).
    ///
    /// Examples
    /// --------
    /// >>> points = [(0, 0, 0), (1, 0, 0), (1, 1, 0)]
    /// >>> CatmullRom(points).segments, CatmullRom(points, closed=True).segments
    /// (2, 3)
    #[getter]
    fn segments(&self) -> usize {
        self.inner.segments()
    }
    /// Whether the curve returns to its first point.
    ///
    /// Examples
    /// --------
    /// >>> CatmullRom([(0, 0, 0), (1, 0, 0), (1, 1, 0)], closed=True).closed
    /// True
    #[getter]
    fn closed(&self) -> bool {
        self.inner.is_closed()
    }
    /// The control points, shape (n, 3).
    ///
    /// Examples
    /// --------
    /// >>> CatmullRom([(0, 0, 0), (1, 0, 0), (1, 1, 0)]).points
    /// array([[0., 0., 0.],
    ///        [1., 0., 0.],
    ///        [1., 1., 0.]])
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        rows_array(py, self.inner.points().iter().map(|v| v.to_array()))
    }
    /// Parallel-transport frames at non-decreasing parameters, as an (n, 4) array of
    /// quaternions (+Z along the tangent, +Y transported from `up`).
    ///
    /// Examples
    /// --------
    /// >>> curve = CatmullRom([(0, 0, 0), (1, 0, 0), (2, 0, 0)])
    /// >>> np.round(curve.transport_frames([0.0, 1.0, 2.0]), 4) + 0.0
    /// array([[0.    , 0.7071, 0.    , 0.7071],
    ///        [0.    , 0.7071, 0.    , 0.7071],
    ///        [0.    , 0.7071, 0.    , 0.7071]])
    #[pyo3(signature = (params, up = None))]
    fn transport_frames<'py>(
        &self,
        py: Python<'py>,
        params: &Bound<'py, PyAny>,
        up: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let s = floats_1d(params, "params")?;
        require_finite("params", &s)?;
        let up = match up {
            Some(u) => vec3(u, "up")?,
            None => Vec3::unit_y(),
        };
        let frames = py
            .detach(|| self.inner.transport_frames(&s, up))
            .or_value_error()?;
        rows_array(py, frames.iter().map(|q| q.to_array()))
    }
}

fn interp_of(s: &str) -> PyResult<Interpolation> {
    match s {
        "step" => Ok(Interpolation::Step),
        "linear" => Ok(Interpolation::Linear),
        "cubic" => Ok(Interpolation::Cubic),
        other => Err(PyValueError::new_err(format!(
            "interpolation must be 'step', 'linear' or 'cubic', got {other:?}"
        ))),
    }
}
fn wrap_of(s: &str) -> PyResult<Wrap> {
    match s {
        "clamp" => Ok(Wrap::Clamp),
        "loop" => Ok(Wrap::Loop),
        "ping_pong" => Ok(Wrap::PingPong),
        other => Err(PyValueError::new_err(format!(
            "wrap must be 'clamp', 'loop' or 'ping_pong', got {other:?}"
        ))),
    }
}

/// Per-key `(in, out)` tangent pairs from the two optional arrays, read by `read`; both or
/// neither must be given.
fn tangent_pairs<T>(
    in_tangents: Option<&Bound<'_, PyAny>>,
    out_tangents: Option<&Bound<'_, PyAny>>,
    read: fn(&Bound<'_, PyAny>, &str) -> PyResult<Vec<T>>,
) -> PyResult<Option<Vec<(T, T)>>> {
    match (in_tangents, out_tangents) {
        (None, None) => Ok(None),
        (Some(a), Some(b)) => Ok(Some(
            read(a, "in_tangents")?
                .into_iter()
                .zip(read(b, "out_tangents")?)
                .collect(),
        )),
        _ => Err(PyTypeError::new_err(
            "give both in_tangents and out_tangents, or neither",
        )),
    }
}

/// A keyframe track of 3-vectors (positions or scales).
///
/// Examples
/// --------
/// >>> from armillary import Vec3Track
/// >>> track = Vec3Track([0, 1, 2], [(0, 0, 0), (10, 0, 0), (10, 10, 0)])
/// >>> track(0.5), track(1.5)
/// (Vector3(5.0, 0.0, 0.0), Vector3(10.0, 5.0, 0.0))
/// >>> track([0.0, 5.0])
/// array([[ 0.,  0.,  0.],
///        [10., 10.,  0.]])
#[pyclass(module = "armillary", name = "Vec3Track", frozen)]
pub struct PyVec3Track {
    inner: Vec3Track<f64>,
    newargs: NewArgs,
}

#[pymethods]
impl PyVec3Track {
    #[new]
    #[pyo3(signature = (times, values, interpolation = "linear", wrap = "clamp", in_tangents = None, out_tangents = None))]
    fn new(
        py: Python<'_>,
        times: &Bound<'_, PyAny>,
        values: &Bound<'_, PyAny>,
        interpolation: &str,
        wrap: &str,
        in_tangents: Option<&Bound<'_, PyAny>>,
        out_tangents: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let t = floats_1d(times, "times")?;
        let v = vecs(values, "values")?;
        let tangents = tangent_pairs(in_tangents, out_tangents, vecs)?;
        let mut args = vec![
            floats_array(py, &t),
            vecs_array(py, &v)?,
            interpolation.into_bound_py_any(py)?,
            wrap.into_bound_py_any(py)?,
        ];
        if let Some(tan) = &tangents {
            let (a, b): (Vec<_>, Vec<_>) = tan.iter().copied().unzip();
            args.extend([vecs_array(py, &a)?, vecs_array(py, &b)?]);
        }
        let newargs = new_args(py, args, &[])?;
        let inner = Vec3Track::new(
            &t,
            &v,
            interp_of(interpolation)?,
            wrap_of(wrap)?,
            tangents.as_deref(),
        )
        .or_value_error()?;
        Ok(Self { inner, newargs })
    }
    fn __getnewargs_ex__(&self, py: Python<'_>) -> NewArgs {
        (self.newargs.0.clone_ref(py), self.newargs.1.clone_ref(py))
    }
    /// The value at time(s) `t`.
    fn __call__<'py>(&self, py: Python<'py>, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        dispatch(py, t, "t", |x| self.inner.sample(x).to_array(), wrap_v3)
    }
    /// `(in_tangents, out_tangents)`, each (n, 3): the per-key derivatives the cubic mode
    /// uses (the Catmull–Rom ones unless given).
    ///
    /// Examples
    /// --------
    /// >>> track = Vec3Track([0, 1, 2], [(0, 0, 0), (10, 0, 0), (20, 0, 0)], interpolation="cubic")
    /// >>> tin, tout = track.tangents
    /// >>> tout
    /// array([[10.,  0.,  0.],
    ///        [10.,  0.,  0.],
    ///        [10.,  0.,  0.]])
    #[getter]
    fn tangents<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let tan = self.inner.tangents();
        let a = rows_array(py, tan.iter().map(|p| p.0.to_array()))?;
        let b = rows_array(py, tan.iter().map(|p| p.1.to_array()))?;
        (a, b).into_pyobject(py)
    }
}

/// A keyframe track of rotations.
///
/// Examples
/// --------
/// >>> from armillary import QuatTrack, Quaternion
/// >>> track = QuatTrack([0, 1], [Quaternion.identity, Quaternion.euler(0, 90, 0)])
/// >>> track(0.5) == Quaternion.euler(0, 45, 0), track(2.0) == Quaternion.euler(0, 90, 0)
/// (True, True)
#[pyclass(module = "armillary", name = "QuatTrack", frozen)]
pub struct PyQuatTrack {
    inner: QuatTrack<f64>,
    newargs: NewArgs,
}

#[pymethods]
impl PyQuatTrack {
    /// With `in_tangents` and `out_tangents` ((n, 4) each; only for "cubic"): glTF
    /// CUBICSPLINE (Hermite on the components, normalised) instead of squad.
    #[new]
    #[pyo3(signature = (times, rotations, interpolation = "linear", wrap = "clamp", in_tangents = None, out_tangents = None))]
    fn new(
        py: Python<'_>,
        times: &Bound<'_, PyAny>,
        rotations: &Bound<'_, PyAny>,
        interpolation: &str,
        wrap: &str,
        in_tangents: Option<&Bound<'_, PyAny>>,
        out_tangents: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let t = floats_1d(times, "times")?;
        let q = quats(rotations, "rotations")?;
        let interp = interp_of(interpolation)?;
        let tangents = tangent_pairs(in_tangents, out_tangents, quats)?;
        let mut args = vec![
            floats_array(py, &t),
            quats_array(py, &q)?,
            interpolation.into_bound_py_any(py)?,
            wrap.into_bound_py_any(py)?,
        ];
        if let Some(tan) = &tangents {
            let (a, b): (Vec<_>, Vec<_>) = tan.iter().copied().unzip();
            args.extend([quats_array(py, &a)?, quats_array(py, &b)?]);
        }
        let newargs = new_args(py, args, &[])?;
        let inner = match tangents {
            None => QuatTrack::new(&t, &q, interp, wrap_of(wrap)?),
            Some(tan) => {
                if interp != Interpolation::Cubic {
                    return Err(PyValueError::new_err(
                        "tangents are only used with interpolation='cubic'",
                    ));
                }
                QuatTrack::cubic_spline(&t, &q, &tan, wrap_of(wrap)?)
            }
        }
        .or_value_error()?;
        Ok(Self { inner, newargs })
    }
    fn __getnewargs_ex__(&self, py: Python<'_>) -> NewArgs {
        (self.newargs.0.clone_ref(py), self.newargs.1.clone_ref(py))
    }
    /// The rotation at time(s) `t`.
    fn __call__<'py>(&self, py: Python<'py>, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        dispatch_rotations(
            py,
            t,
            |x| self.inner.sample(x).to_array(),
            |ts, out| self.inner.sample_many(ts, out),
        )
    }
}

/// An object moved along a Catmull–Rom path at constant speed, oriented along the path
/// ("tangent", "transport") or by squad through key orientations ("keys").
///
/// Examples
/// --------
/// >>> from armillary import CatmullRom, PathMotion, Vector3
/// >>> curve = CatmullRom([(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)])
/// >>> motion = PathMotion(curve, speed=2.0)
/// >>> position, rotation = motion(1.0)
/// >>> format(position, ".4f"), rotation * Vector3.forward == Vector3.right
/// ('Vector3(2.0000, 0.0000, 0.0000)', True)
#[pyclass(module = "armillary", name = "PathMotion", frozen)]
pub struct PyPathMotion {
    inner: PathMotion<f64>,
    newargs: NewArgs,
}

#[pymethods]
impl PyPathMotion {
    #[new]
    #[pyo3(signature = (curve, speed, orientation = "tangent", up = None, key_distances = None, key_rotations = None, looped = false))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        curve: &Bound<'_, PyCatmullRom>,
        speed: f64,
        orientation: &str,
        up: Option<&Bound<'_, PyAny>>,
        key_distances: Option<&Bound<'_, PyAny>>,
        key_rotations: Option<&Bound<'_, PyAny>>,
        looped: bool,
    ) -> PyResult<Self> {
        let up = match up {
            Some(u) => vec3(u, "up")?,
            None => Vec3::unit_y(),
        };
        let mut args = vec![
            curve.clone().into_any(),
            speed.into_bound_py_any(py)?,
            orientation.into_bound_py_any(py)?,
            floats_array(py, &up.to_array()),
        ];
        let o = match orientation {
            "tangent" => Orientation::Tangent { up },
            "transport" => Orientation::Transport { up },
            "keys" => {
                let (Some(d), Some(r)) = (key_distances, key_rotations) else {
                    return Err(PyTypeError::new_err(
                        "orientation='keys' needs key_distances and key_rotations",
                    ));
                };
                let d = floats_1d(d, "key_distances")?;
                let r = quats(r, "key_rotations")?;
                args.extend([floats_array(py, &d), quats_array(py, &r)?]);
                Orientation::Keys(iq::SquadSpline::new(&d, &r).or_value_error()?)
            }
            other => {
                return Err(PyValueError::new_err(format!(
                    "orientation must be 'tangent', 'transport' or 'keys', got {other:?}"
                )))
            }
        };
        let inner =
            PathMotion::new(curve.get().inner.clone(), speed, looped, o).or_value_error()?;
        let newargs = new_args(py, args, &[("looped", looped.into_bound_py_any(py)?)])?;
        Ok(Self { inner, newargs })
    }
    fn __getnewargs_ex__(&self, py: Python<'_>) -> NewArgs {
        (self.newargs.0.clone_ref(py), self.newargs.1.clone_ref(py))
    }
    /// Distance travelled at time `t`.
    ///
    /// Examples
    /// --------
    /// >>> curve = CatmullRom([(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)])
    /// >>> PathMotion(curve, speed=2.0).distance(1.0)
    /// 2.0
    /// >>> PathMotion(curve, speed=2.0, looped=True).distance(2.0)
    /// 1.0
    fn distance(&self, t: f64) -> f64 {
        self.inner.distance(t)
    }
    /// `(position, rotation)` at time(s) `t`: a (Vector3, Quaternion) pair for a scalar, or
    /// arrays of shapes `t.shape + (3,)` and `t.shape + (4,)`.
    fn __call__<'py>(
        &self,
        py: Python<'py>,
        t: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        if let Ok(x) = t.extract::<f64>() {
            require_finite("t", &[x])?;
            let (p, q) = self.inner.sample(x);
            return (PyVector3::wrap(p), PyQuaternion::wrap(q)).into_pyobject(py);
        }
        let a = f64_array(t, "t")?;
        let shape = a.shape().to_vec();
        let ts = a.as_slice()?.to_vec();
        require_finite("t", &ts)?;
        let (pos, rot) = py
            .detach(|| {
                let mut both = vec![0.0; 7 * ts.len()];
                for_each_row::<f64, 7, _>(&mut both, |i| {
                    let (p, q) = self.inner.sample(ts[i]);
                    Ok([p.x, p.y, p.z, q.x, q.y, q.z, q.w])
                })
                .map(|()| {
                    let pos: Vec<f64> =
                        both.chunks_exact(7).flat_map(|r| r[..3].to_vec()).collect();
                    let rot: Vec<f64> =
                        both.chunks_exact(7).flat_map(|r| r[3..].to_vec()).collect();
                    (pos, rot)
                })
            })
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let with = |k: usize| {
            let mut s = shape.clone();
            s.push(k);
            s
        };
        let pos = PyArray1::from_vec(py, pos).reshape(with(3))?;
        let rot = PyArray1::from_vec(py, rot).reshape(with(4))?;
        (pos, rot).into_pyobject(py)
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(slerp, m)?)?;
    m.add_function(wrap_pyfunction!(nlerp, m)?)?;
    m.add_function(wrap_pyfunction!(squad, m)?)?;
    m.add_function(wrap_pyfunction!(squad_control_point, m)?)?;
    m.add_function(wrap_pyfunction!(unflip, m)?)?;
    m.add_function(wrap_pyfunction!(lerp_euler, m)?)?;
    m.add_function(wrap_pyfunction!(unwrap_euler, m)?)?;
    m.add_class::<PySquadSpline>()?;
    m.add_class::<PyRotationSpline>()?;
    m.add_class::<PyCatmullRom>()?;
    m.add_class::<PyVec3Track>()?;
    m.add_class::<PyQuatTrack>()?;
    m.add_class::<PyPathMotion>()?;
    Ok(())
}
