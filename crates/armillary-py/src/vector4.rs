//! `armillary.Vector4`: homogeneous 4-vectors (points w = 1, directions w = 0).

use armillary_core::{Vec3, Vec4};
use pyo3::basic::CompareOp;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::args::{reject_nan, scalar_operand, seq_operand, vec3, vec4, Number};
use crate::vector3::PyVector3;

/// A 4D vector (x, y, z, w), Unity's `Vector4`, used for homogeneous coordinates: a point
/// is (x, y, z, 1), a direction (x, y, z, 0). Immutable (`v.with_w(1)` for Unity's
/// `v.w = 1`); unhashable, as its `==` is Unity's tolerant equality. See docs/conventions.md.
///
/// Examples
/// --------
/// >>> from armillary import Matrix4x4, Vector4
/// >>> m = Matrix4x4.translate((1, 2, 3))
/// >>> m * Vector4(0, 0, 0, 1), m * Vector4(1, 0, 0, 0)
/// (Vector4(1.0, 2.0, 3.0, 1.0), Vector4(1.0, 0.0, 0.0, 0.0))
#[pyclass(module = "armillary", name = "Vector4", frozen)]
#[derive(Clone, Copy)]
pub struct PyVector4 {
    pub v: Vec4<f64>,
}

fn w(v: Vec4<f64>) -> PyVector4 {
    PyVector4 { v }
}

/// `Vector4.kEpsilon` (docs/unity-semantics.md §0.3).
const K_EPSILON: f64 = 1e-5;

crate::value::value_methods! {
PyVector4 { v: Vec4, name: "Vector4", var: "v",
    sample: "Vector4(1, 2, 3, 1)",
    components: [x: 0 => with_x, y: 1 => with_y, z: 2 => with_z, w: 3 => with_w] }

    /// A 4-vector (x, y, z, w). NaN raises ValueError.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(1, 2, 3, 1)
    /// Vector4(1.0, 2.0, 3.0, 1.0)
    #[new]
    #[pyo3(signature = (x = 0.0, y = 0.0, z = 0.0, w = 0.0))]
    fn new(x: f64, y: f64, z: f64, w: f64) -> PyResult<Self> {
        reject_nan("Vector4", &["x", "y", "z", "w"], &[x, y, z, w])?;
        Ok(PyVector4 {
            v: Vec4::new(x, y, z, w),
        })
    }
    /// The homogeneous point (p.x, p.y, p.z, 1).
    ///
    /// Examples
    /// --------
    /// >>> Vector4.point((1, 2, 3))
    /// Vector4(1.0, 2.0, 3.0, 1.0)
    #[staticmethod]
    fn point(p: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(w(Vec4::point(vec3(p, "p")?)))
    }
    /// The homogeneous direction (v.x, v.y, v.z, 0).
    ///
    /// Examples
    /// --------
    /// >>> Vector4.direction((1, 2, 3))
    /// Vector4(1.0, 2.0, 3.0, 0.0)
    #[staticmethod]
    fn direction(v: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(w(Vec4::direction(vec3(v, "v")?)))
    }
    #[classattr]
    fn zero() -> Self {
        w(Vec4::new(0.0, 0.0, 0.0, 0.0))
    }
    #[classattr]
    fn one() -> Self {
        w(Vec4::new(1.0, 1.0, 1.0, 1.0))
    }
    /// The x component.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(1, 2, 3, 4).x
    /// 1.0
    #[getter]
    fn x(&self) -> f64 {
        self.v.x
    }
    /// The y component.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(1, 2, 3, 4).y
    /// 2.0
    #[getter]
    fn y(&self) -> f64 {
        self.v.y
    }
    /// The z component.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(1, 2, 3, 4).z
    /// 3.0
    #[getter]
    fn z(&self) -> f64 {
        self.v.z
    }
    /// The w component (1 for points, 0 for directions).
    ///
    /// Examples
    /// --------
    /// >>> Vector4.point((1, 2, 3)).w, Vector4.direction((1, 2, 3)).w
    /// (1.0, 0.0)
    #[getter]
    fn w(&self) -> f64 {
        self.v.w
    }
    /// (x, y, z) as a Vector3, dropping w.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(1, 2, 3, 1).xyz
    /// Vector3(1.0, 2.0, 3.0)
    #[getter]
    fn xyz(&self) -> PyVector3 {
        PyVector3::wrap(self.v.xyz())
    }
    /// Length of all four components.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(1, 1, 1, 1).magnitude
    /// 2.0
    #[getter]
    fn magnitude(&self) -> f64 {
        self.v.length()
    }
    /// Squared length of all four components.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(1, 2, 3, 4).sqr_magnitude
    /// 30.0
    #[getter]
    fn sqr_magnitude(&self) -> f64 {
        self.v.dot(self.v)
    }
    /// This vector with length 1, or zero when the length is at most 1e-5.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(1, 1, 1, 1).normalized
    /// Vector4(0.5, 0.5, 0.5, 0.5)
    #[getter]
    fn normalized(&self) -> Self {
        self.normalize()
    }
    /// Unity's `Vector4.Normalize`: `v/|v|` when `|v| > 1e-5`, else zero.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(1, 1, 1, 1).normalize()
    /// Vector4(0.5, 0.5, 0.5, 0.5)
    /// >>> Vector4(1e-6, 0, 0, 0).normalize()
    /// Vector4(0.0, 0.0, 0.0, 0.0)
    fn normalize(&self) -> Self {
        let n = self.v.length();
        if n > K_EPSILON {
            w(self.v * (1.0 / n))
        } else {
            w(Vec4::new(0.0, 0.0, 0.0, 0.0))
        }
    }
    /// The Cartesian point `(x/w, y/w, z/w)` (the lecture's homogeneous → 3D conversion).
    /// Raises ValueError when `w == 0`: a direction has no point.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(2, 4, 6, 2).perspective_divide()
    /// Vector3(1.0, 2.0, 3.0)
    /// >>> Vector4.direction((1, 0, 0)).perspective_divide()
    /// Traceback (most recent call last):
    ///     ...
    /// ValueError: w is 0: a direction (vector) has no Cartesian point
    fn perspective_divide(&self) -> PyResult<PyVector3> {
        self.v.project().map(PyVector3::wrap).ok_or_else(|| {
            PyValueError::new_err("w is 0: a direction (vector) has no Cartesian point")
        })
    }
    /// Four-component dot product.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(1, 2, 3, 4).dot((1, 1, 1, 1))
    /// 10.0
    fn dot(&self, other: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(self.v.dot(vec4(other, "other")?))
    }
    /// Euclidean distance of all four components.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(1, 1, 1, 1).distance(Vector4.zero)
    /// 2.0
    fn distance(&self, other: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok((self.v - vec4(other, "other")?).length())
    }
    /// `a + (b − a) t` with `t` clamped to [0, 1].
    ///
    /// Examples
    /// --------
    /// >>> Vector4.zero.lerp((4, 0, 0, 2), 0.5)
    /// Vector4(2.0, 0.0, 0.0, 1.0)
    fn lerp(&self, b: &Bound<'_, PyAny>, t: Number) -> PyResult<Self> {
        Ok(w(self.v.lerp(vec4(b, "b")?, t.0.clamp(0.0, 1.0))))
    }
    /// `a + (b − a) t`.
    ///
    /// Examples
    /// --------
    /// >>> Vector4.zero.lerp_unclamped((4, 0, 0, 2), 1.5)
    /// Vector4(6.0, 0.0, 0.0, 3.0)
    fn lerp_unclamped(&self, b: &Bound<'_, PyAny>, t: Number) -> PyResult<Self> {
        Ok(w(self.v.lerp(vec4(b, "b")?, t.0)))
    }
    /// Component-wise product.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(1, 2, 3, 4).scale((2, 2, 2, 1))
    /// Vector4(2.0, 4.0, 6.0, 4.0)
    fn scale(&self, other: &Bound<'_, PyAny>) -> PyResult<Self> {
        let o = vec4(other, "other")?;
        Ok(w(Vec4::new(
            self.v.x * o.x,
            self.v.y * o.y,
            self.v.z * o.z,
            self.v.w * o.w,
        )))
    }
    /// Projection onto `on_normal` (Unity's `Vector4.Project`); zero for a zero normal.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(1, 2, 3, 4).project((0, 0, 0, 2))
    /// Vector4(0.0, 0.0, 0.0, 4.0)
    fn project(&self, on_normal: &Bound<'_, PyAny>) -> PyResult<Self> {
        let n = vec4(on_normal, "on_normal")?;
        let s = n.dot(n);
        if s < f64::MIN_POSITIVE {
            return Ok(w(Vec4::new(0.0, 0.0, 0.0, 0.0)));
        }
        Ok(w(n * (self.v.dot(n) / s)))
    }
    /// Exact component equality (Unity's `Equals`), unlike the tolerant `==`.
    ///
    /// Examples
    /// --------
    /// >>> v = Vector4(1, 2, 3, 4)
    /// >>> v == v + (1e-7, 0, 0, 0), v.equals(v + (1e-7, 0, 0, 0))
    /// (True, False)
    fn equals(&self, other: &Bound<'_, PyAny>) -> PyResult<bool> {
        Ok(self.v == vec4(other, "other")?)
    }
    /// True when every component differs by at most `atol`.
    ///
    /// Examples
    /// --------
    /// >>> Vector4(1, 2, 3, 4).approx_equal((1, 2, 3, 4.001), atol=1e-2)
    /// True
    #[pyo3(signature = (other, atol = 1e-9))]
    fn approx_equal(&self, other: &Bound<'_, PyAny>, atol: f64) -> PyResult<bool> {
        let d = self.v - vec4(other, "other")?;
        Ok(d.to_array().iter().all(|c| c.abs() <= atol))
    }
    /// `v + other`: `other` a Vector4 or a tuple or list of 4 numbers.
    fn __add__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(py, o, |o| self.v + o)
    }
    /// `other + v` for a tuple or list `other`.
    fn __radd__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(py, o, |o| o + self.v)
    }
    /// `v - other`: `other` a Vector4 or a tuple or list of 4 numbers.
    fn __sub__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(py, o, |o| self.v - o)
    }
    /// `other - v` for a tuple or list `other`.
    fn __rsub__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(py, o, |o| o - self.v)
    }
    fn __neg__(&self) -> Self {
        w(-self.v)
    }
    fn __mul__(&self, s: f64) -> PyResult<Self> {
        Ok(w(self.v * scalar_operand("Vector4", s, false)?))
    }
    fn __rmul__(&self, s: f64) -> PyResult<Self> {
        Ok(w(self.v * scalar_operand("Vector4", s, false)?))
    }
    fn __truediv__(&self, s: f64) -> PyResult<Self> {
        let s = scalar_operand("Vector4", s, true)?;
        Ok(w(self.v * (1.0 / s)))
    }
    fn __richcmp__(&self, other: &Bound<'_, PyAny>, op: CompareOp, py: Python<'_>) -> Py<PyAny> {
        let Ok(o) = other.cast::<PyVector4>() else {
            return py.NotImplemented();
        };
        let d = self.v - o.get().v;
        // Unity: squared length of the difference below kEpsilon².
        let eq = d.dot(d) < K_EPSILON * K_EPSILON;
        crate::value::eq_ne(py, op, eq)
    }
}

/// The result of `v ∘ o` for `+` and `-`: `f` of the other operand's vector when it is a
/// Vector4 or a tuple or list of 4 numbers, else `NotImplemented`.
fn binary(
    py: Python<'_>,
    o: &Bound<'_, PyAny>,
    f: impl FnOnce(Vec4<f64>) -> Vec4<f64>,
) -> PyResult<Py<PyAny>> {
    let v = if let Ok(v) = o.cast_exact::<PyVector4>() {
        v.get().v
    } else if let Some(a) = seq_operand::<4>(o, "a Vector4")? {
        Vec4::from_array(a)
    } else {
        return Ok(py.NotImplemented());
    };
    Ok(Bound::new(py, w(f(v)))?.into_any().unbind())
}

impl PyVector4 {
    pub fn wrap(v: Vec4<f64>) -> Self {
        w(v)
    }
    #[allow(dead_code)]
    pub fn from_point(p: Vec3<f64>) -> Self {
        w(Vec4::point(p))
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    crate::value::add_value_class::<PyVector4>(m)
}
