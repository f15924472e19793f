//! `armillary.Vector3`: Unity's `Vector3` (docs/unity-semantics.md §4) as an immutable Python value
//! type.

use armillary_core::unity::vector3 as uv;
use armillary_core::Vec3;
use pyo3::basic::CompareOp;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::args::{reject_nan, scalar_operand, seq_operand, vec3, Number};

/// A 3D vector (x, y, z) with Unity's `Vector3` semantics. Immutable: operations return new
/// vectors (`v.with_x(5)` for Unity's `v.x = 5`). Unhashable: `==` is Unity's tolerant
/// equality, so equal vectors could not have equal hashes. Methods called on the class
/// take the vector as first argument, as Unity's statics do:
/// ``Vector3.dot(a, b) == a.dot(b)``. See docs/conventions.md.
///
/// Examples
/// --------
/// >>> from armillary import Vector3, Quaternion
/// >>> v = Vector3(1, 2, 3)
/// >>> v + (1, 0, 0), 2 * v
/// (Vector3(2.0, 2.0, 3.0), Vector3(2.0, 4.0, 6.0))
/// >>> Quaternion.euler(0, 90, 0) * Vector3.forward == Vector3.right
/// True
#[pyclass(module = "armillary", name = "Vector3", frozen)]
#[derive(Clone, Copy)]
pub struct PyVector3 {
    pub v: Vec3<f64>,
}

impl PyVector3 {
    pub fn wrap(v: Vec3<f64>) -> Self {
        Self { v }
    }
}

fn w(v: Vec3<f64>) -> PyVector3 {
    PyVector3::wrap(v)
}

crate::value::value_methods! {
PyVector3 { v: Vec3, name: "Vector3", var: "v",
    sample: "Vector3(1, 2, 3)",
    components: [x: 0 => with_x, y: 1 => with_y, z: 2 => with_z] }

    /// A vector (x, y, z); `Vector3(x, y)` sets z = 0, as Unity. NaN raises ValueError.
    ///
    /// Examples
    /// --------
    /// >>> Vector3(1, 2, 3)
    /// Vector3(1.0, 2.0, 3.0)
    /// >>> Vector3(1, 2)
    /// Vector3(1.0, 2.0, 0.0)
    #[new]
    #[pyo3(signature = (x = 0.0, y = 0.0, z = 0.0))]
    fn new(x: f64, y: f64, z: f64) -> PyResult<Self> {
        reject_nan("Vector3", &["x", "y", "z"], &[x, y, z])?;
        Ok(w(Vec3::new(x, y, z)))
    }

    #[classattr]
    fn zero() -> Self {
        w(Vec3::zero())
    }
    #[classattr]
    fn one() -> Self {
        w(Vec3::splat(1.0))
    }
    #[classattr]
    fn up() -> Self {
        w(Vec3::unit_y())
    }
    #[classattr]
    fn down() -> Self {
        w(-Vec3::unit_y())
    }
    #[classattr]
    fn right() -> Self {
        w(Vec3::unit_x())
    }
    #[classattr]
    fn left() -> Self {
        w(-Vec3::unit_x())
    }
    #[classattr]
    fn forward() -> Self {
        w(Vec3::unit_z())
    }
    #[classattr]
    fn back() -> Self {
        w(-Vec3::unit_z())
    }
    #[classattr]
    fn positive_infinity() -> Self {
        w(Vec3::splat(f64::INFINITY))
    }
    #[classattr]
    fn negative_infinity() -> Self {
        w(Vec3::splat(f64::NEG_INFINITY))
    }
    #[classattr]
    #[pyo3(name = "K_EPSILON")]
    fn k_epsilon() -> f64 {
        uv::K_EPSILON
    }

    /// The x component.
    ///
    /// Examples
    /// --------
    /// >>> Vector3(1, 2, 3).x
    /// 1.0
    #[getter]
    fn x(&self) -> f64 {
        self.v.x
    }
    /// The y component.
    ///
    /// Examples
    /// --------
    /// >>> Vector3(1, 2, 3).y
    /// 2.0
    #[getter]
    fn y(&self) -> f64 {
        self.v.y
    }
    /// The z component.
    ///
    /// Examples
    /// --------
    /// >>> Vector3(1, 2, 3).z
    /// 3.0
    #[getter]
    fn z(&self) -> f64 {
        self.v.z
    }
    /// Length `sqrt(x² + y² + z²)`.
    ///
    /// Examples
    /// --------
    /// >>> Vector3(3, 0, 4).magnitude
    /// 5.0
    #[getter]
    fn magnitude(&self) -> f64 {
        self.v.length()
    }
    /// Squared length `x² + y² + z²`.
    ///
    /// Examples
    /// --------
    /// >>> Vector3(3, 0, 4).sqr_magnitude
    /// 25.0
    #[getter]
    fn sqr_magnitude(&self) -> f64 {
        self.v.length_squared()
    }
    /// This vector with length 1, or (0, 0, 0) when the length is at most 1e-5 (Unity,
    /// docs/unity-semantics.md §4.4).
    ///
    /// Examples
    /// --------
    /// >>> Vector3(3, 0, 4).normalized
    /// Vector3(0.6, 0.0, 0.8)
    /// >>> Vector3(1e-6, 0, 0).normalized
    /// Vector3(0.0, 0.0, 0.0)
    #[getter]
    fn normalized(&self) -> Self {
        w(uv::normalize(self.v))
    }

    /// `Vector3.Normalize(v)`: `v/|v|`, or (0, 0, 0) when `|v| ≤ 1e-5` (docs/unity-semantics.md §4.4). Returns a new vector.
    ///
    /// Examples
    /// --------
    /// >>> Vector3(0, 5, 0).normalize()
    /// Vector3(0.0, 1.0, 0.0)
    /// >>> Vector3.normalize(Vector3(0, 0, -2))
    /// Vector3(0.0, 0.0, -1.0)
    fn normalize(&self) -> Self {
        w(uv::normalize(self.v))
    }
    /// Dot product `x x' + y y' + z z'`.
    ///
    /// Examples
    /// --------
    /// >>> Vector3.right.dot(Vector3.up)
    /// 0.0
    /// >>> Vector3.dot(Vector3(1, 2, 3), (4, 5, 6))
    /// 32.0
    fn dot(&self, other: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(self.v.dot(vec3(other, "other")?))
    }
    /// Cross product, the component formula in every frame (`right × up = forward`; docs/conventions.md).
    ///
    /// Examples
    /// --------
    /// >>> Vector3.right.cross(Vector3.up)
    /// Vector3(0.0, 0.0, 1.0)
    fn cross(&self, other: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(w(self.v.cross(vec3(other, "other")?)))
    }
    /// `Vector3.Angle(from, to)` in degrees, in [0, 180]; 0 when either vector is (near) zero (docs/unity-semantics.md §4.5).
    ///
    /// Examples
    /// --------
    /// >>> Vector3.right.angle(Vector3.up)
    /// 90.0
    /// >>> round(Vector3.angle(Vector3.right, (1, 1, 0)), 6)
    /// 45.0
    fn angle(&self, to: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(uv::angle(self.v, vec3(to, "to")?))
    }
    /// `Vector3.SignedAngle(from, to, axis)`: `angle(from, to)` with the sign of `axis · (from × to)`; the sign of 0 is + (docs/unity-semantics.md §4.6).
    ///
    /// Examples
    /// --------
    /// >>> Vector3.forward.signed_angle(Vector3.right, Vector3.up)
    /// 90.0
    /// >>> Vector3.right.signed_angle(Vector3.forward, Vector3.up)
    /// -90.0
    fn signed_angle(&self, to: &Bound<'_, PyAny>, axis: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(uv::signed_angle(
            self.v,
            vec3(to, "to")?,
            vec3(axis, "axis")?,
        ))
    }
    /// Euclidean distance `|a − b|`.
    ///
    /// Examples
    /// --------
    /// >>> Vector3(1, 2, 3).distance((4, 6, 3))
    /// 5.0
    fn distance(&self, other: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok((self.v - vec3(other, "other")?).length())
    }
    /// `a + (b − a) t` with `t` clamped to [0, 1] (docs/unity-semantics.md §4.7).
    ///
    /// Examples
    /// --------
    /// >>> Vector3.zero.lerp((10, 0, 0), 0.25)
    /// Vector3(2.5, 0.0, 0.0)
    /// >>> Vector3.zero.lerp((10, 0, 0), 2)
    /// Vector3(10.0, 0.0, 0.0)
    fn lerp(&self, b: &Bound<'_, PyAny>, t: Number) -> PyResult<Self> {
        Ok(w(uv::lerp(self.v, vec3(b, "b")?, t.0)))
    }
    /// `a + (b − a) t`, extrapolating outside [0, 1].
    ///
    /// Examples
    /// --------
    /// >>> Vector3.zero.lerp_unclamped((10, 0, 0), 2)
    /// Vector3(20.0, 0.0, 0.0)
    fn lerp_unclamped(&self, b: &Bound<'_, PyAny>, t: Number) -> PyResult<Self> {
        Ok(w(self.v.lerp(vec3(b, "b")?, t.0)))
    }
    /// Unity's `Vector3.Slerp`: direction turned by `t · angle(a, b)`, magnitude interpolated linearly, `t` clamped; zero or parallel inputs fall back to `lerp` (docs/unity-semantics.md §4.9, model).
    ///
    /// Examples
    /// --------
    /// >>> v = Vector3.right.slerp(Vector3.forward * 3, 0.5)
    /// >>> format(v, ".4f"), round(v.magnitude, 6)
    /// ('Vector3(1.4142, 0.0000, 1.4142)', 2.0)
    fn slerp(&self, b: &Bound<'_, PyAny>, t: Number) -> PyResult<Self> {
        Ok(w(uv::slerp(self.v, vec3(b, "b")?, t.0)))
    }
    /// As `slerp`, without clamping `t`.
    ///
    /// Examples
    /// --------
    /// >>> format(Vector3.right.slerp_unclamped(Vector3.forward, 2), ".4f")
    /// 'Vector3(-1.0000, 0.0000, 0.0000)'
    fn slerp_unclamped(&self, b: &Bound<'_, PyAny>, t: Number) -> PyResult<Self> {
        Ok(w(uv::slerp_unclamped(self.v, vec3(b, "b")?, t.0)))
    }
    /// `Vector3.MoveTowards`: at most `max_distance_delta` toward `target`, never past it; a negative delta moves away (docs/unity-semantics.md §4.8).
    ///
    /// Examples
    /// --------
    /// >>> Vector3.zero.move_towards((10, 0, 0), 3)
    /// Vector3(3.0, 0.0, 0.0)
    /// >>> Vector3.zero.move_towards((1, 0, 0), 3)
    /// Vector3(1.0, 0.0, 0.0)
    fn move_towards(
        &self,
        target: &Bound<'_, PyAny>,
        max_distance_delta: Number,
    ) -> PyResult<Self> {
        Ok(w(uv::move_towards(
            self.v,
            vec3(target, "target")?,
            max_distance_delta.0,
        )))
    }
    /// `Vector3.RotateTowards`: turn toward `target` by at most `max_radians_delta` (radians, as Unity) and move the length by at most `max_magnitude_delta` (docs/unity-semantics.md §4.10, model).
    ///
    /// Examples
    /// --------
    /// >>> import math
    /// >>> v = Vector3.right.rotate_towards(Vector3.forward * 2, math.radians(45), 0.5)
    /// >>> format(v, ".4f"), round(v.magnitude, 6)
    /// ('Vector3(1.0607, 0.0000, 1.0607)', 1.5)
    fn rotate_towards(
        &self,
        target: &Bound<'_, PyAny>,
        max_radians_delta: Number,
        max_magnitude_delta: Number,
    ) -> PyResult<Self> {
        Ok(w(uv::rotate_towards(
            self.v,
            vec3(target, "target")?,
            max_radians_delta.0,
            max_magnitude_delta.0,
        )))
    }
    /// Projection onto `on_normal` (need not be unit); zero for a zero normal
    /// (docs/unity-semantics.md §4.11).
    ///
    /// Examples
    /// --------
    /// >>> Vector3(2, 3, 4).project(Vector3.up * 10)
    /// Vector3(0.0, 3.0, 0.0)
    fn project(&self, on_normal: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(w(uv::project(self.v, vec3(on_normal, "on_normal")?)))
    }
    /// Projection onto the plane through the origin with normal `plane_normal`; unchanged for a zero normal (docs/unity-semantics.md §4.12).
    ///
    /// Examples
    /// --------
    /// >>> Vector3(2, 3, 4).project_on_plane(Vector3.up)
    /// Vector3(2.0, 0.0, 4.0)
    fn project_on_plane(&self, plane_normal: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(w(uv::project_on_plane(
            self.v,
            vec3(plane_normal, "plane_normal")?,
        )))
    }
    /// `Vector3.Reflect(direction, normal)`: `d − 2 (n·d) n`; `in_normal` should be unit (not normalised, as Unity).
    ///
    /// Examples
    /// --------
    /// >>> Vector3(1, -1, 0).reflect(Vector3.up)
    /// Vector3(1.0, 1.0, 0.0)
    fn reflect(&self, in_normal: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(w(uv::reflect(self.v, vec3(in_normal, "in_normal")?)))
    }
    /// Component-wise product (Unity's `Vector3.Scale`).
    ///
    /// Examples
    /// --------
    /// >>> Vector3(1, 2, 3).scale((2, 0, -1))
    /// Vector3(2.0, 0.0, -3.0)
    fn scale(&self, other: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(w(self.v.mul_elem(vec3(other, "other")?)))
    }
    /// Component-wise minimum.
    ///
    /// Examples
    /// --------
    /// >>> Vector3(1, 5, 3).min((4, 2, 3))
    /// Vector3(1.0, 2.0, 3.0)
    fn min(&self, other: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(w(self.v.min(vec3(other, "other")?)))
    }
    /// Component-wise maximum.
    ///
    /// Examples
    /// --------
    /// >>> Vector3(1, 5, 3).max((4, 2, 3))
    /// Vector3(4.0, 5.0, 3.0)
    fn max(&self, other: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(w(self.v.max(vec3(other, "other")?)))
    }
    /// This vector shortened to `max_length` if longer.
    ///
    /// Examples
    /// --------
    /// >>> Vector3(3, 0, 4).clamp_magnitude(2.5)
    /// Vector3(1.5, 0.0, 2.0)
    /// >>> Vector3(3, 0, 4).clamp_magnitude(10)
    /// Vector3(3.0, 0.0, 4.0)
    fn clamp_magnitude(&self, max_length: Number) -> Self {
        w(uv::clamp_magnitude(self.v, max_length.0))
    }
    /// `Vector3.OrthoNormalize`: Gram–Schmidt keeping each input's sign; returns (normal, tangent[, binormal]) as new vectors (docs/unity-semantics.md §4.14, model for degenerate input).
    ///
    /// Examples
    /// --------
    /// >>> n, t = Vector3.ortho_normalize((0, 2, 0), (1, 1, 0))
    /// >>> n, t
    /// (Vector3(0.0, 1.0, 0.0), Vector3(1.0, 0.0, 0.0))
    #[staticmethod]
    #[pyo3(signature = (normal, tangent, binormal = None))]
    fn ortho_normalize<'py>(
        py: Python<'py>,
        normal: &Bound<'py, PyAny>,
        tangent: &Bound<'py, PyAny>,
        binormal: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let (n, t) = (vec3(normal, "normal")?, vec3(tangent, "tangent")?);
        match binormal {
            None => {
                let (n, t) = uv::ortho_normalize2(n, t);
                PyTuple::new(py, [w(n), w(t)])
            }
            Some(b) => {
                let (n, t, b) = uv::ortho_normalize3(n, t, vec3(b, "binormal")?);
                PyTuple::new(py, [w(n), w(t), w(b)])
            }
        }
    }
    /// Exact component equality (Unity's `Equals`), unlike the tolerant `==`.
    ///
    /// Examples
    /// --------
    /// >>> v = Vector3(1, 2, 3)
    /// >>> v == v + (1e-7, 0, 0), v.equals(v + (1e-7, 0, 0))
    /// (True, False)
    fn equals(&self, other: &Bound<'_, PyAny>) -> PyResult<bool> {
        Ok(self.v == vec3(other, "other")?)
    }
    /// True when every component differs by at most `atol`.
    ///
    /// Examples
    /// --------
    /// >>> Vector3(1, 2, 3).approx_equal((1, 2, 3.001), atol=1e-2)
    /// True
    /// >>> Vector3(1, 2, 3).approx_equal((1, 2, 3.001))
    /// False
    #[pyo3(signature = (other, atol = 1e-9))]
    fn approx_equal(&self, other: &Bound<'_, PyAny>, atol: f64) -> PyResult<bool> {
        Ok(self.v.max_abs_diff(vec3(other, "other")?) <= atol)
    }

    /// `v + other`: `other` a Vector3 or a tuple or list of 3 numbers.
    fn __add__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(py, o, |o| self.v + o)
    }
    /// `other + v` for a tuple or list `other`.
    fn __radd__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binary(py, o, |o| o + self.v)
    }
    /// `v - other`: `other` a Vector3 or a tuple or list of 3 numbers.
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
    fn __pos__(&self) -> Self {
        *self
    }
    fn __mul__(&self, s: f64) -> PyResult<Self> {
        Ok(w(self.v * scalar_operand("Vector3", s, false)?))
    }
    fn __rmul__(&self, s: f64) -> PyResult<Self> {
        Ok(w(self.v * scalar_operand("Vector3", s, false)?))
    }
    fn __truediv__(&self, s: f64) -> PyResult<Self> {
        let s = scalar_operand("Vector3", s, true)?;
        Ok(w(self.v / s))
    }
    fn __richcmp__(&self, other: &Bound<'_, PyAny>, op: CompareOp, py: Python<'_>) -> Py<PyAny> {
        let Ok(o) = other.cast::<PyVector3>() else {
            return py.NotImplemented();
        };
        let eq = uv::approx_eq(self.v, o.get().v);
        crate::value::eq_ne(py, op, eq)
    }
}

/// The result of `v ∘ o` for `+` and `-`: `f` of the other operand's vector when it is a
/// Vector3 or a tuple or list of 3 numbers, else `NotImplemented`.
fn binary(
    py: Python<'_>,
    o: &Bound<'_, PyAny>,
    f: impl FnOnce(Vec3<f64>) -> Vec3<f64>,
) -> PyResult<Py<PyAny>> {
    let v = if let Ok(v) = o.cast_exact::<PyVector3>() {
        v.get().v
    } else if let Some(a) = seq_operand::<3>(o, "a Vector3")? {
        Vec3::from_array(a)
    } else {
        return Ok(py.NotImplemented());
    };
    Ok(Bound::new(py, w(f(v)))?.into_any().unbind())
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    crate::value::add_value_class::<PyVector3>(m)
}
