//! `armillary.Quaternion`: Unity's `Quaternion` (docs/unity-semantics.md §2) plus the lecture's
//! algebra.

use armillary_core::unity::quaternion as uq;
use armillary_core::{Quat, Vec3};
use pyo3::basic::CompareOp;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyTuple};

use crate::args::{
    is_tuple_or_list, quat, reject_nan, require_finite, scalar_operand, seq_operand, type_name,
    vec3, Number,
};
use crate::vector3::PyVector3;

/// A quaternion (x, y, z, w) with Unity's `Quaternion` semantics; unit quaternions are
/// rotations. Immutable (`q.with_w(…)` for Unity's `q.w = …`); unhashable, as its `==` is
/// Unity's tolerant equality. Methods called on the class take the quaternion first, as
/// Unity's statics do: ``Quaternion.inverse(q) == q.inverse()``. See docs/conventions.md.
///
/// Examples
/// --------
/// >>> from armillary import Quaternion, Vector3
/// >>> q = Quaternion.euler(0, 90, 0)
/// >>> q * Vector3.forward == Vector3.right
/// True
/// >>> format(q, ".4f")
/// 'Quaternion(0.0000, 0.7071, 0.0000, 0.7071)'
/// >>> format(q * q, ".4f")
/// 'Quaternion(0.0000, 1.0000, 0.0000, 0.0000)'
#[pyclass(module = "armillary", name = "Quaternion", frozen)]
#[derive(Clone, Copy)]
pub struct PyQuaternion {
    pub q: Quat<f64>,
}

impl PyQuaternion {
    pub fn wrap(q: Quat<f64>) -> Self {
        Self { q }
    }
}

fn w(q: Quat<f64>) -> PyQuaternion {
    PyQuaternion::wrap(q)
}

/// Three Euler angles given either as one Vector3/sequence or as three numbers.
fn euler_args(x: &Bound<'_, PyAny>, y: Option<f64>, z: Option<f64>) -> PyResult<Vec3<f64>> {
    let v = match (y, z) {
        (Some(y), Some(z)) => Vec3::new(
            x.extract::<f64>().map_err(|_| {
                PyTypeError::new_err(format!("x must be a number, not {}", type_name(x)))
            })?,
            y,
            z,
        ),
        (None, None) => vec3(x, "euler")?,
        _ => {
            return Err(PyTypeError::new_err(
                "euler() takes (x, y, z) or one Vector3",
            ))
        }
    };
    require_finite("euler angles", &v.to_array())?;
    Ok(v)
}

crate::value::value_methods! {
PyQuaternion { q: Quat, name: "Quaternion", var: "q",
    sample: "Quaternion.identity",
    components: [x: 0 => with_x, y: 1 => with_y, z: 2 => with_z, w: 3 => with_w] }

    /// A quaternion from its components (x, y, z, w), stored as given (not normalised). NaN raises ValueError.
    ///
    /// Examples
    /// --------
    /// >>> Quaternion(0, 0, 0, 1)
    /// Quaternion(0.0, 0.0, 0.0, 1.0)
    /// >>> Quaternion(0, 0, 0, 2).normalized
    /// Quaternion(0.0, 0.0, 0.0, 1.0)
    #[new]
    fn new(x: f64, y: f64, z: f64, w: f64) -> PyResult<Self> {
        reject_nan("Quaternion", &["x", "y", "z", "w"], &[x, y, z, w])?;
        Ok(Self {
            q: Quat::new(x, y, z, w),
        })
    }
    #[classattr]
    fn identity() -> Self {
        w(Quat::identity())
    }
    #[classattr]
    #[pyo3(name = "K_EPSILON")]
    fn k_epsilon() -> f64 {
        uq::K_EPSILON
    }

    /// `Quaternion.Euler(x, y, z)` in degrees: z about Z, then x about X, then y about Y
    /// (world axes). Also accepts one Vector3.
    ///
    /// Examples
    /// --------
    /// >>> q = Quaternion.euler(0, 90, 0)
    /// >>> q * Vector3.forward == Vector3.right
    /// True
    /// >>> Quaternion.euler(Vector3(0, 90, 0)) == q
    /// True
    #[staticmethod]
    #[pyo3(signature = (x, y = None, z = None))]
    fn euler(x: &Bound<'_, PyAny>, y: Option<f64>, z: Option<f64>) -> PyResult<Self> {
        Ok(w(uq::euler(euler_args(x, y, z)?)))
    }
    /// `Quaternion.AngleAxis(angle, axis)`: `angle` degrees about `axis` (normalised);
    /// a zero axis gives the identity.
    ///
    /// Examples
    /// --------
    /// >>> q = Quaternion.angle_axis(90, Vector3.up)
    /// >>> q == Quaternion.euler(0, 90, 0), format(q * Vector3.right, ".4f")
    /// (True, 'Vector3(0.0000, 0.0000, -1.0000)')
    #[staticmethod]
    fn angle_axis(angle: f64, axis: &Bound<'_, PyAny>) -> PyResult<Self> {
        let a = vec3(axis, "axis")?;
        require_finite("angle", &[angle])?;
        require_finite("axis", &a.to_array())?;
        Ok(w(uq::angle_axis(angle, a)))
    }
    /// `Quaternion.LookRotation(forward, upwards)`: +Z along forward, +Y toward upwards.
    /// A (near) zero forward, `|forward| < 1e-5`, gives the identity; forward parallel to
    /// upwards (the sine of their angle below 1e-5) or a zero upwards gives
    /// `from_to_rotation((0, 0, 1), forward)` (docs/unity-semantics.md §2.11 model).
    ///
    /// Examples
    /// --------
    /// >>> q = Quaternion.look_rotation(Vector3.right)
    /// >>> q * Vector3.forward == Vector3.right, q * Vector3.up == Vector3.up
    /// (True, True)
    #[staticmethod]
    #[pyo3(signature = (forward, upwards = None))]
    fn look_rotation(
        forward: &Bound<'_, PyAny>,
        upwards: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let f = vec3(forward, "forward")?;
        let u = match upwards {
            Some(u) => vec3(u, "upwards")?,
            None => Vec3::unit_y(),
        };
        require_finite("forward", &f.to_array())?;
        require_finite("upwards", &u.to_array())?;
        Ok(w(uq::look_rotation(f, u)))
    }
    /// `Quaternion.FromToRotation(from, to)`: the shortest arc from one direction to another.
    /// A (near) zero vector, `|v| ≤ 1e-15`, gives the identity; opposite directions give
    /// 180° about an axis perpendicular to `from_direction` (docs/unity-semantics.md §2.12 model).
    ///
    /// Examples
    /// --------
    /// >>> q = Quaternion.from_to_rotation(Vector3.up, Vector3.forward)
    /// >>> q * Vector3.up == Vector3.forward, round(q.angle(Quaternion.identity), 4)
    /// (True, 90.0)
    #[staticmethod]
    fn from_to_rotation(
        from_direction: &Bound<'_, PyAny>,
        to_direction: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let (a, b) = (
            vec3(from_direction, "from_direction")?,
            vec3(to_direction, "to_direction")?,
        );
        require_finite("from_direction", &a.to_array())?;
        require_finite("to_direction", &b.to_array())?;
        Ok(w(uq::from_to_rotation(a, b)))
    }

    /// The i component.
    ///
    /// Examples
    /// --------
    /// >>> round(Quaternion.angle_axis(180, Vector3.right).x, 6)
    /// 1.0
    #[getter]
    fn x(&self) -> f64 {
        self.q.x
    }
    /// The j component.
    ///
    /// Examples
    /// --------
    /// >>> round(Quaternion.angle_axis(180, Vector3.up).y, 6)
    /// 1.0
    #[getter]
    fn y(&self) -> f64 {
        self.q.y
    }
    /// The k component.
    ///
    /// Examples
    /// --------
    /// >>> round(Quaternion.angle_axis(180, Vector3.forward).z, 6)
    /// 1.0
    #[getter]
    fn z(&self) -> f64 {
        self.q.z
    }
    /// The real (scalar) component.
    ///
    /// Examples
    /// --------
    /// >>> Quaternion.identity.w, round(Quaternion.euler(0, 90, 0).w, 6)
    /// (1.0, 0.707107)
    #[getter]
    fn w(&self) -> f64 {
        self.q.w
    }
    /// `eulerAngles`: the (x, y, z) degrees of `Euler` that give this rotation, each in
    /// [-0.0057, 359.9943].
    ///
    /// Examples
    /// --------
    /// >>> format(Quaternion.euler(10, 20, 30).euler_angles, ".4f")
    /// 'Vector3(10.0000, 20.0000, 30.0000)'
    /// >>> format(Quaternion.euler(0, -90, 0).euler_angles, ".4f")
    /// 'Vector3(0.0000, 270.0000, 0.0000)'
    #[getter]
    fn euler_angles(&self) -> PyVector3 {
        PyVector3::wrap(uq::euler_angles(self.q))
    }
    /// This quaternion divided by its norm, or the identity when the norm is (near) zero (docs/unity-semantics.md §2.17).
    ///
    /// Examples
    /// --------
    /// >>> Quaternion(0, 0, 0, 2).normalized
    /// Quaternion(0.0, 0.0, 0.0, 1.0)
    /// >>> Quaternion(0, 0, 0, 0).normalized
    /// Quaternion(0.0, 0.0, 0.0, 1.0)
    #[getter]
    fn normalized(&self) -> Self {
        w(uq::normalize(self.q))
    }

    /// `Quaternion.Normalize(q)`: `q/|q|`, or the identity for a (near) zero norm (docs/unity-semantics.md §2.17). Returns a new quaternion.
    ///
    /// Examples
    /// --------
    /// >>> format(Quaternion(0, 3, 0, 4).normalize(), ".2f")
    /// 'Quaternion(0.00, 0.60, 0.00, 0.80)'
    fn normalize(&self) -> Self {
        w(uq::normalize(self.q))
    }
    /// Four-component dot product `x x' + y y' + z z' + w w'` (docs/unity-semantics.md §2.5).
    ///
    /// Examples
    /// --------
    /// >>> q = Quaternion.euler(0, 90, 0)
    /// >>> round(q.dot(q), 6), round(q.dot(Quaternion.identity), 6)
    /// (1.0, 0.707107)
    fn dot(&self, other: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(self.q.dot(quat(other, "other")?))
    }
    /// `Quaternion.Angle(a, b)` in degrees, sign-invariant, snapped to 0 below ~0.163°.
    ///
    /// Examples
    /// --------
    /// >>> round(Quaternion.euler(0, 30, 0).angle(Quaternion.euler(0, 90, 0)), 6)
    /// 60.0
    fn angle(&self, other: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(uq::angle(self.q, quat(other, "other")?))
    }
    /// `Quaternion.Inverse(q)`: the conjugate (the inverse of a unit quaternion).
    ///
    /// Examples
    /// --------
    /// >>> q = Quaternion.euler(0, 90, 0)
    /// >>> q.inverse() * q == Quaternion.identity
    /// True
    /// >>> q.inverse() * Vector3.right == Vector3.forward
    /// True
    fn inverse(&self) -> Self {
        w(uq::inverse(self.q))
    }
    /// The multiplicative inverse `q* / |q|²` of any non-zero quaternion.
    ///
    /// Examples
    /// --------
    /// >>> q = Quaternion.euler(0, 90, 0) * 2
    /// >>> q.reciprocal() * q == Quaternion.identity, round(abs(q.reciprocal()), 6)
    /// (True, 0.5)
    fn reciprocal(&self) -> PyResult<Self> {
        self.q
            .try_inverse()
            .map(w)
            .ok_or_else(|| PyValueError::new_err("the zero quaternion has no inverse"))
    }
    /// The conjugate `(−x, −y, −z, w)`.
    ///
    /// Examples
    /// --------
    /// >>> Quaternion(1, 2, 3, 4).conjugate()
    /// Quaternion(-1.0, -2.0, -3.0, 4.0)
    fn conjugate(&self) -> Self {
        w(self.q.conjugate())
    }
    /// The norm `sqrt(x² + y² + z² + w²)`.
    ///
    /// Examples
    /// --------
    /// >>> Quaternion(1, 1, 1, 1).norm(), abs(Quaternion(0, 0, 3, 4))
    /// (2.0, 5.0)
    fn norm(&self) -> f64 {
        self.q.norm()
    }
    /// Quaternion exponential `e^w (v̂ sin|v| + cos|v|)`.
    ///
    /// Examples
    /// --------
    /// >>> import math
    /// >>> q = Quaternion(0, math.pi / 4, 0, 0).exp()
    /// >>> q == Quaternion.euler(0, 90, 0)
    /// True
    fn exp(&self) -> Self {
        w(self.q.exp())
    }
    /// Principal logarithm `(v̂ atan2(|v|, w), ln|q|)`. Raises ValueError for zero.
    ///
    /// Examples
    /// --------
    /// >>> format(Quaternion.euler(0, 90, 0).log(), ".4f")
    /// 'Quaternion(0.0000, 0.7854, 0.0000, 0.0000)'
    fn log(&self) -> PyResult<Self> {
        if self.q.norm_squared() == 0.0 {
            return Err(PyValueError::new_err(
                "log of the zero quaternion is undefined",
            ));
        }
        Ok(w(self.q.log()))
    }
    /// Real power `q^t = exp(t log q)`. Raises ValueError for zero.
    ///
    /// Examples
    /// --------
    /// >>> Quaternion.euler(0, 90, 0).pow(0.5) == Quaternion.euler(0, 45, 0)
    /// True
    fn pow(&self, t: Number) -> PyResult<Self> {
        if self.q.norm_squared() == 0.0 {
            return Err(PyValueError::new_err(
                "power of the zero quaternion is undefined",
            ));
        }
        Ok(w(self.q.powf(t.0)))
    }
    /// Unity's `Quaternion.Slerp`: great-arc interpolation the short way, `t` clamped to [0, 1] (docs/unity-semantics.md §2.13).
    ///
    /// Examples
    /// --------
    /// >>> a, b = Quaternion.identity, Quaternion.euler(0, 90, 0)
    /// >>> a.slerp(b, 0.5) == Quaternion.euler(0, 45, 0)
    /// True
    /// >>> a.slerp(b, 2) == b
    /// True
    fn slerp(&self, b: &Bound<'_, PyAny>, t: Number) -> PyResult<Self> {
        Ok(w(uq::slerp(self.q, quat(b, "b")?, t.0)))
    }
    /// As `slerp`, extrapolating along the arc outside [0, 1].
    ///
    /// Examples
    /// --------
    /// >>> a, b = Quaternion.identity, Quaternion.euler(0, 90, 0)
    /// >>> a.slerp_unclamped(b, 1.5) == Quaternion.euler(0, 135, 0)
    /// True
    fn slerp_unclamped(&self, b: &Bound<'_, PyAny>, t: Number) -> PyResult<Self> {
        Ok(w(uq::slerp_unclamped(self.q, quat(b, "b")?, t.0)))
    }
    /// Unity's `Quaternion.Lerp`: normalised linear blend the short way, `t` clamped (docs/unity-semantics.md §2.14); faster than slerp, not constant-speed.
    ///
    /// Examples
    /// --------
    /// >>> a, b = Quaternion.identity, Quaternion.euler(0, 90, 0)
    /// >>> a.lerp(b, 0.5) == Quaternion.euler(0, 45, 0)
    /// True
    /// >>> round(a.lerp(b, 0.25).angle(a), 3), round(a.slerp(b, 0.25).angle(a), 3)
    /// (21.598, 22.5)
    fn lerp(&self, b: &Bound<'_, PyAny>, t: Number) -> PyResult<Self> {
        Ok(w(uq::lerp(self.q, quat(b, "b")?, t.0)))
    }
    /// As `lerp`, without clamping `t`.
    ///
    /// Examples
    /// --------
    /// >>> a, b = Quaternion.identity, Quaternion.euler(0, 90, 0)
    /// >>> round(a.lerp_unclamped(b, 2).angle(a), 3)
    /// 147.35
    fn lerp_unclamped(&self, b: &Bound<'_, PyAny>, t: Number) -> PyResult<Self> {
        Ok(w(uq::lerp_unclamped(self.q, quat(b, "b")?, t.0)))
    }
    /// `Quaternion.RotateTowards`: turn toward `to` by at most `max_degrees_delta`; a negative delta turns away (docs/unity-semantics.md §2.15).
    ///
    /// Examples
    /// --------
    /// >>> q = Quaternion.identity.rotate_towards(Quaternion.euler(0, 90, 0), 30)
    /// >>> q == Quaternion.euler(0, 30, 0)
    /// True
    fn rotate_towards(&self, to: &Bound<'_, PyAny>, max_degrees_delta: Number) -> PyResult<Self> {
        Ok(w(uq::rotate_towards(
            self.q,
            quat(to, "to")?,
            max_degrees_delta.0,
        )))
    }
    /// `ToAngleAxis`: (angle in degrees in [0, 360], unit axis); identity gives (0, right).
    ///
    /// Examples
    /// --------
    /// >>> angle, axis = Quaternion.angle_axis(90, Vector3.up).to_angle_axis()
    /// >>> round(angle, 6), axis == Vector3.up
    /// (90.0, True)
    fn to_angle_axis<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let (a, axis) = uq::to_angle_axis(self.q);
        (a, PyVector3::wrap(axis)).into_pyobject(py)
    }
    /// Exact component equality (Unity's `Equals`), unlike the tolerant `==`.
    ///
    /// Examples
    /// --------
    /// >>> q = Quaternion.euler(0, 90, 0)
    /// >>> p = Quaternion.euler(0, 90, 1e-4)
    /// >>> q == p, q.equals(p), q.equals(q)
    /// (True, False, True)
    fn equals(&self, other: &Bound<'_, PyAny>) -> PyResult<bool> {
        Ok(self.q == quat(other, "other")?)
    }
    /// Component-wise closeness within `atol`; with `rotation=True`, `q` and `-q` count as
    /// equal (they are the same rotation).
    ///
    /// Examples
    /// --------
    /// >>> q = Quaternion.euler(0, 90, 0)
    /// >>> q.approx_equal(-q), q.approx_equal(-q, rotation=True)
    /// (False, True)
    #[pyo3(signature = (other, atol = 1e-9, rotation = false))]
    fn approx_equal(&self, other: &Bound<'_, PyAny>, atol: f64, rotation: bool) -> PyResult<bool> {
        let o = quat(other, "other")?;
        let close = |p: Quat<f64>| (self.q - p).to_array().iter().all(|c| c.abs() <= atol);
        Ok(close(o) || (rotation && close(-o)))
    }

    /// `q * p` (Hamilton product, p applies first), `q * v` (v rotated: a Vector3 or a
    /// tuple or list of 3 numbers), `q * (x, y, z, w)` (a tuple or list of 4 numbers is a
    /// quaternion) or `q * s` (a number). `raw_slots` runs `q * p` and `q * v` for
    /// Quaternion and Vector3 operands; everything else comes here.
    fn __mul__<'py>(&self, py: Python<'py>, rhs: &Bound<'py, PyAny>) -> PyResult<Py<PyAny>> {
        // (exact-type tests first: a failed `cast` builds an error object, which cost
        // `q * v` about 3 ns; the value classes cannot be subclassed)
        if rhs.is_exact_instance_of::<PyQuaternion>() {
            let o = rhs.cast::<PyQuaternion>()?;
            return Ok(Bound::new(py, w(self.q * o.get().q))?.into_any().unbind());
        }
        if rhs.is_exact_instance_of::<PyVector3>() {
            let v = rhs.cast::<PyVector3>()?;
            return Ok(Bound::new(py, PyVector3::wrap(self.q.rotate(v.get().v)))?
                .into_any()
                .unbind());
        }
        if let Ok(s) = rhs.cast_exact::<PyFloat>() {
            let s = scalar_operand("Quaternion", s.value(), false)?;
            return Ok(Bound::new(py, w(self.q * s))?.into_any().unbind());
        }
        // (sequences before other numbers: a failed `extract::<f64>` builds a TypeError,
        // which cost `q * (0, 0, 1)` about 150 ns)
        if is_tuple_or_list(rhs) {
            if rhs.len()? == 3 {
                let v = vec3(rhs, "other")?;
                return Ok(Bound::new(py, PyVector3::wrap(self.q.rotate(v)))?
                    .into_any()
                    .unbind());
            }
            let p = quat_operand(rhs)?;
            return Ok(Bound::new(py, w(self.q * p))?.into_any().unbind());
        }
        if let Ok(s) = rhs.extract::<f64>() {
            let s = scalar_operand("Quaternion", s, false)?;
            return Ok(Bound::new(py, w(self.q * s))?.into_any().unbind());
        }
        Ok(py.NotImplemented())
    }
    /// `s * q` (a number) or `(x, y, z, w) * q` (a tuple or list of 4 numbers).
    fn __rmul__<'py>(&self, py: Python<'py>, lhs: &Bound<'py, PyAny>) -> PyResult<Py<PyAny>> {
        if let Ok(s) = lhs.cast_exact::<PyFloat>() {
            let s = scalar_operand("Quaternion", s.value(), false)?;
            return Ok(Bound::new(py, w(self.q * s))?.into_any().unbind());
        }
        if is_tuple_or_list(lhs) {
            // A 3-sequence times a quaternion is not defined: Python then raises TypeError.
            if lhs.len()? == 3 {
                return Ok(py.NotImplemented());
            }
            let p = quat_operand(lhs)?;
            return Ok(Bound::new(py, w(p * self.q))?.into_any().unbind());
        }
        if let Ok(s) = lhs.extract::<f64>() {
            let s = scalar_operand("Quaternion", s, false)?;
            return Ok(Bound::new(py, w(self.q * s))?.into_any().unbind());
        }
        Ok(py.NotImplemented())
    }
    fn __truediv__(&self, s: f64) -> PyResult<Self> {
        let s = scalar_operand("Quaternion", s, true)?;
        Ok(w(self.q * (1.0 / s)))
    }
    /// `q + p`: `p` a Quaternion or a tuple or list (x, y, z, w).
    fn __add__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(py, o, |o| self.q + o)
    }
    /// `p + q` for a tuple or list `p`.
    fn __radd__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(py, o, |o| o + self.q)
    }
    /// `q - p`: `p` a Quaternion or a tuple or list (x, y, z, w).
    fn __sub__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(py, o, |o| self.q - o)
    }
    /// `p - q` for a tuple or list `p`.
    fn __rsub__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(py, o, |o| o - self.q)
    }
    fn __neg__(&self) -> Self {
        w(-self.q)
    }
    fn __abs__(&self) -> f64 {
        self.q.norm()
    }
    fn __richcmp__(&self, other: &Bound<'_, PyAny>, op: CompareOp, py: Python<'_>) -> Py<PyAny> {
        let Ok(o) = other.cast::<PyQuaternion>() else {
            return py.NotImplemented();
        };
        let eq = uq::approx_eq(self.q, o.get().q);
        crate::value::eq_ne(py, op, eq)
    }
}

/// A tuple or list operand of `*` that is not a 3-vector: its 4 numbers (x, y, z, w); a
/// `ValueError` for another length, naming both lengths that `*` takes.
fn quat_operand(o: &Bound<'_, PyAny>) -> PyResult<Quat<f64>> {
    let n = o.len()?;
    if n != 4 {
        return Err(PyValueError::new_err(format!(
            "other must have 3 components (a vector to rotate) or 4 (a quaternion \
             (x, y, z, w)), got {n}"
        )));
    }
    quat(o, "other")
}

/// The result of `q ∘ o` for `+` and `-`: `f` of the other operand's quaternion when it
/// is a Quaternion or a tuple or list of 4 numbers, else `NotImplemented`.
fn binary(
    py: Python<'_>,
    o: &Bound<'_, PyAny>,
    f: impl FnOnce(Quat<f64>) -> Quat<f64>,
) -> PyResult<Py<PyAny>> {
    let q = if let Ok(q) = o.cast_exact::<PyQuaternion>() {
        q.get().q
    } else if let Some(a) = seq_operand::<4>(o, "a Quaternion or (x, y, z, w)")? {
        Quat::from_array(a)
    } else {
        return Ok(py.NotImplemented());
    };
    Ok(Bound::new(py, w(f(q)))?.into_any().unbind())
}

/// Registers Quaternion (after Vector3: its `*` fast path needs both types).
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    crate::value::add_value_class::<PyQuaternion>(m)?;
    let safe = crate::value::safe_slots();
    m.add("_safe_slots", safe)?;
    m.add("_raw_multiply", !safe && crate::raw_slots::install(m.py())?)?;
    m.add("_own_gc_head", crate::value_alloc::own_gc_head())
}
