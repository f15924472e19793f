//! `armillary.Matrix4x4`: Unity's `Matrix4x4` (docs/unity-semantics.md §3) plus the lecture's
//! reflection, shear and an exact decomposition (`armillary.Decomposition`).

use armillary_core::affine;
use armillary_core::rotation::dual_quat;
use armillary_core::unity::matrix4x4 as um;
use armillary_core::{deg_to_rad, Mat4, Quat, Vec3, Vec4};
use pyo3::basic::CompareOp;
use pyo3::exceptions::{PyIndexError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::args::{floats, mat4, quat, seq_operand, type_name, vec3, vec4, OrValueError};
use crate::quaternion::PyQuaternion;
use crate::vector3::PyVector3;
use crate::vector4::PyVector4;

/// A 4x4 matrix with Unity's `Matrix4x4` semantics: column vectors (`v' = M v`), column-major
/// storage (`m[row + 4*col]`), `A * B` applies B first. Immutable: Unity's mutators
/// (`SetColumn`, `SetTRS`, ...) return new matrices; unhashable, as its `==` is Unity's
/// tolerant equality. See docs/conventions.md.
///
/// Examples
/// --------
/// >>> from armillary import Matrix4x4, Quaternion, Vector3
/// >>> m = Matrix4x4.trs((1, 2, 3), Quaternion.euler(0, 90, 0), (2, 2, 2))
/// >>> m.multiply_point(Vector3.forward) == Vector3(3, 2, 3)
/// True
/// >>> m.multiply_vector(Vector3.forward) == Vector3(2, 0, 0)
/// True
/// >>> print(f"{m:.1f}")
/// 0.0  0.0  2.0  1.0
/// 0.0  2.0  0.0  2.0
/// -2.0  0.0  0.0  3.0
/// 0.0  0.0  0.0  1.0
#[pyclass(module = "armillary", name = "Matrix4x4", frozen)]
#[derive(Clone, Copy)]
pub struct PyMatrix4x4 {
    pub m: Mat4<f64>,
}

impl PyMatrix4x4 {
    pub fn wrap(m: Mat4<f64>) -> Self {
        Self { m }
    }
}

fn w(m: Mat4<f64>) -> PyMatrix4x4 {
    PyMatrix4x4::wrap(m)
}

/// ValueError when any component of the argument is NaN (infinities are allowed).
fn no_nan(arg: &str, vals: &[f64]) -> PyResult<()> {
    if vals.iter().any(|v| v.is_nan()) {
        Err(PyValueError::new_err(format!("{arg} contains NaN")))
    } else {
        Ok(())
    }
}

fn v3(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Vec3<f64>> {
    let v = vec3(obj, arg)?;
    no_nan(arg, &v.to_array())?;
    Ok(v)
}

fn v4(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Vec4<f64>> {
    let v = vec4(obj, arg)?;
    no_nan(arg, &v.to_array())?;
    Ok(v)
}

fn q4(obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Quat<f64>> {
    let q = quat(obj, arg)?;
    no_nan(arg, &q.to_array())?;
    Ok(q)
}

/// A row or column index in 0..3, or IndexError naming which.
fn index4(i: isize, what: &str) -> PyResult<usize> {
    if (0..4).contains(&i) {
        Ok(i as usize)
    } else {
        Err(PyIndexError::new_err(format!(
            "{what} index must be 0..3, got {i}"
        )))
    }
}

#[pymethods]
impl PyMatrix4x4 {
    /// `Matrix4x4(c0, c1, c2, c3)`: four COLUMNS (Vector4 or 4-sequences), as Unity's
    /// constructor. NaN raises ValueError; infinities are allowed.
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (5, 6, 7, 1))
    /// >>> m.get_position(), m == Matrix4x4.translate((5, 6, 7))
    /// (Vector3(5.0, 6.0, 7.0), True)
    #[new]
    fn new(
        c0: &Bound<'_, PyAny>,
        c1: &Bound<'_, PyAny>,
        c2: &Bound<'_, PyAny>,
        c3: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let c = |o, a| -> PyResult<Vec4<f64>> {
            let v = vec4(o, a)?;
            no_nan(&format!("Matrix4x4: {a}"), &v.to_array())?;
            Ok(v)
        };
        Ok(w(Mat4::from_cols(
            c(c0, "c0")?,
            c(c1, "c1")?,
            c(c2, "c2")?,
            c(c3, "c3")?,
        )))
    }
    /// From a 4x4 nested sequence or ndarray read as rows: `rows[r][c] = m_rc`.
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4.from_rows([[1, 0, 0, 5], [0, 1, 0, 6], [0, 0, 1, 7], [0, 0, 0, 1]])
    /// >>> m.get_position(), m.get_row(0), m.get_column(3)
    /// (Vector3(5.0, 6.0, 7.0), Vector4(1.0, 0.0, 0.0, 5.0), Vector4(5.0, 6.0, 7.0, 1.0))
    #[staticmethod]
    fn from_rows(rows: &Bound<'_, PyAny>) -> PyResult<Self> {
        let m = mat4(rows, "rows")?;
        no_nan("Matrix4x4: rows", &m.m)?;
        Ok(w(m))
    }
    #[classattr]
    fn identity() -> Self {
        w(Mat4::identity())
    }
    #[classattr]
    fn zero() -> Self {
        w(Mat4::zero())
    }

    // ------------------------------------------------------------ Unity statics
    /// `Matrix4x4.Translate(v)`: identity with translation column `v`.
    ///
    /// Examples
    /// --------
    /// >>> t = Matrix4x4.translate((1, 2, 3))
    /// >>> t.multiply_point((0, 0, 0)), t.multiply_vector((1, 0, 0))
    /// (Vector3(1.0, 2.0, 3.0), Vector3(1.0, 0.0, 0.0))
    #[staticmethod]
    fn translate(v: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(w(um::translate(v3(v, "v")?)))
    }
    /// `Matrix4x4.Scale(v)`: `diag(v.x, v.y, v.z, 1)`.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.scale((2, 3, 4)).multiply_point((1, 1, 1))
    /// Vector3(2.0, 3.0, 4.0)
    #[staticmethod]
    fn scale(v: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(w(um::scale(v3(v, "v")?)))
    }
    /// `Matrix4x4.Rotate(q)`: the rotation matrix of `q` (not normalised, as Unity).
    ///
    /// Examples
    /// --------
    /// >>> r = Matrix4x4.rotate(Quaternion.euler(0, 90, 0))
    /// >>> r.multiply_vector(Vector3.forward) == Vector3.right
    /// True
    #[staticmethod]
    fn rotate(q: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(w(um::rotate(q4(q, "q")?)))
    }
    /// `Matrix4x4.TRS(pos, q, s) = Translate(pos) * Rotate(q) * Scale(s)`.
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4.trs((0, 0, 5), Quaternion.euler(0, 90, 0), (2, 2, 2))
    /// >>> m.multiply_point((0, 0, 1)) == Vector3(2, 0, 5)
    /// True
    /// >>> m == Matrix4x4.translate((0, 0, 5)) * Matrix4x4.rotate(Quaternion.euler(0, 90, 0)) * Matrix4x4.scale((2, 2, 2))
    /// True
    #[staticmethod]
    fn trs(pos: &Bound<'_, PyAny>, q: &Bound<'_, PyAny>, s: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(w(um::trs(v3(pos, "pos")?, q4(q, "q")?, v3(s, "s")?)))
    }
    /// `Matrix4x4.Perspective`: OpenGL-style projection, vertical `fov` in degrees.
    ///
    /// Examples
    /// --------
    /// >>> p = Matrix4x4.perspective(90, 1, 1, 100)
    /// >>> format(p.multiply_point((0, 0, -1)), ".3f"), format(p.multiply_point((0, 0, -100)), ".3f")
    /// ('Vector3(0.000, 0.000, -1.000)', 'Vector3(0.000, 0.000, 1.000)')
    #[staticmethod]
    fn perspective(fov: f64, aspect: f64, z_near: f64, z_far: f64) -> PyResult<Self> {
        um::perspective(fov, aspect, z_near, z_far)
            .map(w)
            .or_value_error()
    }
    /// `Matrix4x4.Ortho`: glOrtho-style orthographic projection.
    ///
    /// Examples
    /// --------
    /// >>> o = Matrix4x4.ortho(-2, 2, -1, 1, 0.1, 10)
    /// >>> format(o.multiply_point((2, 1, -0.1)), ".3f")
    /// 'Vector3(1.000, 1.000, -1.000)'
    #[staticmethod]
    fn ortho(
        left: f64,
        right: f64,
        bottom: f64,
        top: f64,
        z_near: f64,
        z_far: f64,
    ) -> PyResult<Self> {
        um::ortho(left, right, bottom, top, z_near, z_far)
            .map(w)
            .or_value_error()
    }
    /// `Matrix4x4.Frustum`: glFrustum-style perspective projection.
    ///
    /// Examples
    /// --------
    /// >>> f = Matrix4x4.frustum(-1, 1, -1, 1, 1, 100)
    /// >>> f == Matrix4x4.perspective(90, 1, 1, 100)
    /// True
    #[staticmethod]
    fn frustum(
        left: f64,
        right: f64,
        bottom: f64,
        top: f64,
        z_near: f64,
        z_far: f64,
    ) -> PyResult<Self> {
        um::frustum(left, right, bottom, top, z_near, z_far)
            .map(w)
            .or_value_error()
    }
    /// `Matrix4x4.LookAt(from, to, up)`: object-to-world matrix at `from_position` with +Z
    /// toward `to_position` (not a view matrix).
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4.look_at((0, 0, 0), (10, 0, 0))
    /// >>> m.multiply_vector(Vector3.forward) == Vector3.right
    /// True
    #[staticmethod]
    #[pyo3(signature = (from_position, to_position, up = None))]
    fn look_at(
        from_position: &Bound<'_, PyAny>,
        to_position: &Bound<'_, PyAny>,
        up: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let f = v3(from_position, "from_position")?;
        let t = v3(to_position, "to_position")?;
        let u = match up {
            Some(u) => v3(u, "up")?,
            None => Vec3::unit_y(),
        };
        Ok(w(um::look_at(f, t, u)))
    }

    // ------------------------------------------------------------ lecture: reflection, shear
    /// Reflection about the plane through the origin with `normal` (`I - 2 n n^T`, normal
    /// normalised); with no normal, the point reflection through the origin (3x3 = -I).
    /// Both have determinant -1.
    ///
    /// Examples
    /// --------
    /// >>> r = Matrix4x4.reflection(Vector3.up)
    /// >>> r.multiply_point((1, 2, 3)), r.determinant
    /// (Vector3(1.0, -2.0, 3.0), -1.0)
    #[staticmethod]
    #[pyo3(signature = (normal = None))]
    fn reflection(normal: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        match normal {
            None => Ok(w(affine::point_reflection())),
            Some(n) => affine::reflection(v3(n, "normal")?).map(w).or_value_error(),
        }
    }
    /// The lecture's shear `H_xy(theta)`: `x' = x + y * cot(theta)` (degrees).
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.shear_xy(45).multiply_point((0, 1, 0)) == Vector3(1, 1, 0)
    /// True
    #[staticmethod]
    fn shear_xy(theta_degrees: f64) -> PyResult<Self> {
        no_nan("theta_degrees", &[theta_degrees])?;
        affine::shear_xy(deg_to_rad(theta_degrees))
            .map(w)
            .or_value_error()
    }
    /// General shear; factor `ab` adds `b` to `a`: `x' = x + xy*y + xz*z`, ...
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.shear(xy=0.5).multiply_point((0, 2, 0))
    /// Vector3(1.0, 2.0, 0.0)
    #[staticmethod]
    #[pyo3(signature = (xy = 0.0, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0, zy = 0.0))]
    fn shear(xy: f64, xz: f64, yx: f64, yz: f64, zx: f64, zy: f64) -> PyResult<Self> {
        for (n, v) in [
            ("xy", xy),
            ("xz", xz),
            ("yx", yx),
            ("yz", yz),
            ("zx", zx),
            ("zy", zy),
        ] {
            no_nan(n, &[v])?;
        }
        Ok(w(affine::shear(xy, xz, yx, yz, zx, zy)))
    }
    /// `T(translation) * R(rotation) * S(scale) * H(shear)`, the inverse of `decompose`.
    /// `shear = (xy, xz, yz)`; the rotation is normalised (zero raises ValueError).
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4.compose((1, 2, 3), Quaternion.identity, (1, 1, 1), (0.5, 0, 0))
    /// >>> m == Matrix4x4.translate((1, 2, 3)) * Matrix4x4.shear(xy=0.5)
    /// True
    #[staticmethod]
    #[pyo3(signature = (translation, rotation, scale, shear = None))]
    fn compose(
        translation: &Bound<'_, PyAny>,
        rotation: &Bound<'_, PyAny>,
        scale: &Bound<'_, PyAny>,
        shear: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let h = match shear {
            Some(h) => v3(h, "shear")?,
            None => Vec3::zero(),
        };
        affine::compose(
            v3(translation, "translation")?,
            q4(rotation, "rotation")?,
            v3(scale, "scale")?,
            h,
        )
        .map(w)
        .or_value_error()
    }
    /// Exact factorisation `M = T(translation) * R(rotation) * S(scale) * H(shear)`; a
    /// negative determinant gives a negative `scale.z`. ValueError for a non-affine last row
    /// or a singular 3x3 block.
    ///
    /// Examples
    /// --------
    /// >>> t, r, s, h = Matrix4x4.trs((1, 2, 3), Quaternion.euler(0, 90, 0), (2, 2, 2)).decompose()
    /// >>> t, r == Quaternion.euler(0, 90, 0), s == Vector3(2, 2, 2), h == Vector3.zero
    /// (Vector3(1.0, 2.0, 3.0), True, True, True)
    fn decompose(&self) -> PyResult<PyDecomposition> {
        let d = affine::decompose(&self.m).or_value_error()?;
        Ok(PyDecomposition { d })
    }

    /// The unit dual quaternion `[real x, y, z, w, dual x, y, z, w]` (a list) of a rigid motion
    /// (rotation then translation): `real` the rotation's quaternion (Shoemake's sign,
    /// the pivot component positive), `dual = ½ t real`. ValueError unless the matrix is
    /// rigid: last row exactly (0, 0, 0, 1), a proper rotation within 1e-6, finite.
    ///
    /// Examples
    /// --------
    /// >>> dq = Matrix4x4.translate((2, 0, 0)).to_dual_quat()
    /// >>> dq
    /// [0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0]
    fn to_dual_quat(&self) -> PyResult<[f64; 8]> {
        Ok(dual_quat::rigid_matrix_to_dual_quat(&self.m, 1e-6)
            .or_value_error()?
            .to_array())
    }
    /// The rigid motion of a dual quaternion `(real x, y, z, w, dual x, y, z, w)`,
    /// normalised as scipy's `RigidTransform.from_dual_quat`. ValueError for a zero real
    /// part or a non-finite number.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_dual_quat([0, 0, 0, 1, 1, 0, 0, 0]).get_position()
    /// Vector3(2.0, 0.0, 0.0)
    #[staticmethod]
    fn from_dual_quat(dual_quat: &Bound<'_, PyAny>) -> PyResult<Self> {
        let d = floats::<8>(dual_quat, "dual_quat", "a sequence of 8 floats")?;
        Ok(w(dual_quat::dual_quat_to_rigid_matrix(d).or_value_error()?))
    }
    /// The screw parameters `(axis, moment, angle, pitch)` of a rigid motion (Chasles): a
    /// rotation by `angle` DEGREES (in [0, 180], the Unity-typed API's unit) about the line
    /// with unit direction `axis` and moment `moment` (`p × axis` for a point `p` on it),
    /// and a translation `pitch` along it. A pure translation has angle 0, `axis` its
    /// direction and `moment` zero. ValueError unless the matrix is rigid (as
    /// `to_dual_quat`).
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4.trs((0, 3, 0), Quaternion.euler(0, 90, 0), (1, 1, 1))
    /// >>> axis, moment, angle, pitch = m.screw_parameters()
    /// >>> axis == Vector3.up, round(angle, 6), round(pitch, 6)
    /// (True, 90.0, 3.0)
    fn screw_parameters(&self) -> PyResult<(PyVector3, PyVector3, f64, f64)> {
        let s = dual_quat::rigid_matrix_to_dual_quat(&self.m, 1e-6)
            .or_value_error()?
            .screw();
        Ok((
            PyVector3::wrap(s.axis),
            PyVector3::wrap(s.moment),
            s.angle.to_degrees(),
            s.pitch,
        ))
    }

    // ------------------------------------------------------------ properties
    /// The 4x4 inverse; `Matrix4x4.zero` when singular (as Unity).
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4.trs((1, 2, 3), Quaternion.euler(0, 90, 0), (2, 2, 2))
    /// >>> (m.inverse * m).is_identity, m.inverse.multiply_point((1, 2, 3))
    /// (True, Vector3(0.0, 0.0, 0.0))
    /// >>> Matrix4x4.scale((1, 0, 1)).inverse == Matrix4x4.zero
    /// True
    #[getter]
    fn inverse(&self) -> Self {
        w(um::inverse(&self.m))
    }
    /// The transpose: rows become columns.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.translate((1, 2, 3)).transpose.get_row(3)
    /// Vector4(1.0, 2.0, 3.0, 1.0)
    #[getter]
    fn transpose(&self) -> Self {
        w(um::transpose(&self.m))
    }
    /// The determinant; negative for a reflection.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.scale((2, 3, 4)).determinant, Matrix4x4.scale((-1, 1, 1)).determinant
    /// (24.0, -1.0)
    #[getter]
    fn determinant(&self) -> f64 {
        um::determinant(&self.m)
    }
    /// Exact comparison with the identity (Unity's tolerance is unverified).
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.identity.is_identity, Matrix4x4.translate((0, 0, 1e-9)).is_identity
    /// (True, False)
    #[getter]
    fn is_identity(&self) -> bool {
        um::is_identity(&self.m)
    }
    /// Column lengths; `z` negated when the determinant is negative (model).
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.trs((1, 2, 3), Quaternion.euler(0, 90, 0), (2, 3, 4)).lossy_scale == Vector3(2, 3, 4)
    /// True
    /// >>> Matrix4x4.scale((-2, 1, 1)).lossy_scale
    /// Vector3(2.0, 1.0, -1.0)
    #[getter]
    fn lossy_scale(&self) -> PyVector3 {
        PyVector3::wrap(um::lossy_scale(&self.m))
    }
    /// Rotation with column scales removed and orthonormalised (model).
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4.trs((1, 2, 3), Quaternion.euler(0, 90, 0), (2, 3, 4))
    /// >>> m.rotation == Quaternion.euler(0, 90, 0)
    /// True
    #[getter]
    fn rotation(&self) -> PyQuaternion {
        PyQuaternion::wrap(um::rotation(&self.m))
    }

    // ------------------------------------------------------------ methods
    /// `ValidTRS()`: last row (0,0,0,1), orthogonal non-zero columns, all finite (docs/unity-semantics.md §3.12, model).
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.trs((1, 2, 3), Quaternion.euler(0, 90, 0), (2, 3, 4)).valid_trs()
    /// True
    /// >>> Matrix4x4.shear(xy=0.5).valid_trs()
    /// False
    fn valid_trs(&self) -> bool {
        um::valid_trs(&self.m)
    }
    /// The translation `(m03, m13, m23)` (the last column).
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.translate((1, 2, 3)).get_position()
    /// Vector3(1.0, 2.0, 3.0)
    fn get_position(&self) -> PyVector3 {
        PyVector3::wrap(self.m.translation())
    }
    /// Column `i` (0..3) as a Vector4: `(m0i, m1i, m2i, m3i)`.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.translate((1, 2, 3)).get_column(3)
    /// Vector4(1.0, 2.0, 3.0, 1.0)
    fn get_column(&self, i: isize) -> PyResult<PyVector4> {
        Ok(PyVector4::wrap(self.m.col(index4(i, "column")?)))
    }
    /// Row `i` (0..3) as a Vector4: `(mi0, mi1, mi2, mi3)`.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.translate((1, 2, 3)).get_row(0)
    /// Vector4(1.0, 0.0, 0.0, 1.0)
    fn get_row(&self, i: isize) -> PyResult<PyVector4> {
        Ok(PyVector4::wrap(self.m.row(index4(i, "row")?)))
    }
    /// A copy with column `i` replaced (Unity's `SetColumn` mutates; this does not).
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4.identity.set_column(3, (1, 2, 3, 1))
    /// >>> m == Matrix4x4.translate((1, 2, 3)), Matrix4x4.identity.is_identity
    /// (True, True)
    fn set_column(&self, i: isize, v: &Bound<'_, PyAny>) -> PyResult<Self> {
        let i = index4(i, "column")?;
        let mut m = self.m;
        m.set_col(i, v4(v, "v")?);
        Ok(w(m))
    }
    /// A copy with row `i` replaced (Unity's `SetRow` mutates; this does not).
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.identity.set_row(0, (1, 0, 0, 5)).get_position()
    /// Vector3(5.0, 0.0, 0.0)
    fn set_row(&self, i: isize, v: &Bound<'_, PyAny>) -> PyResult<Self> {
        let i = index4(i, "row")?;
        let mut m = self.m;
        m.set_row(i, v4(v, "v")?);
        Ok(w(m))
    }
    /// `TRS(pos, q, s)` as a new matrix (Unity's `SetTRS` overwrites the instance).
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4.identity.set_trs((1, 2, 3), Quaternion.identity, (1, 1, 1))
    /// >>> m == Matrix4x4.translate((1, 2, 3))
    /// True
    fn set_trs(
        &self,
        pos: &Bound<'_, PyAny>,
        q: &Bound<'_, PyAny>,
        s: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        Self::trs(pos, q, s)
    }
    /// `MultiplyPoint`: the full homogeneous product with w = 1, divided by the resulting w (no guard: w = 0 gives inf/NaN, as Unity; docs/unity-semantics.md §3.5).
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4.trs((1, 2, 3), Quaternion.identity, (2, 2, 2))
    /// >>> m.multiply_point((1, 0, 0)), m.multiply_vector((1, 0, 0))
    /// (Vector3(3.0, 2.0, 3.0), Vector3(2.0, 0.0, 0.0))
    /// >>> format(Matrix4x4.perspective(90, 1, 1, 100).multiply_point((1, 1, -1)), ".3f")
    /// 'Vector3(1.000, 1.000, -1.000)'
    fn multiply_point(&self, p: &Bound<'_, PyAny>) -> PyResult<PyVector3> {
        Ok(PyVector3::wrap(um::multiply_point(&self.m, v3(p, "p")?)))
    }
    /// `MultiplyPoint3x4`: the affine transform `A p + t` (top three rows, no divide;
    /// docs/unity-semantics.md §3.5).
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4.trs((1, 2, 3), Quaternion.identity, (2, 2, 2))
    /// >>> m.multiply_point3x4((1, 0, 0))
    /// Vector3(3.0, 2.0, 3.0)
    fn multiply_point3x4(&self, p: &Bound<'_, PyAny>) -> PyResult<PyVector3> {
        Ok(PyVector3::wrap(um::multiply_point3x4(&self.m, v3(p, "p")?)))
    }
    /// `MultiplyVector`: the upper 3x3 only, `A v` (no translation; not the inverse-transpose for normals; docs/unity-semantics.md §3.5).
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4.trs((1, 2, 3), Quaternion.euler(0, 90, 0), (2, 2, 2))
    /// >>> m.multiply_vector(Vector3.forward) == Vector3(2, 0, 0)
    /// True
    /// >>> m.multiply_point(Vector3.forward) == Vector3(3, 2, 3)
    /// True
    fn multiply_vector(&self, v: &Bound<'_, PyAny>) -> PyResult<PyVector3> {
        Ok(PyVector3::wrap(um::multiply_vector(&self.m, v3(v, "v")?)))
    }
    /// `Inverse3DAffine`: `(True, inverse)`, or `(False, copy of self)` when singular.
    ///
    /// Examples
    /// --------
    /// >>> ok, inv = Matrix4x4.translate((1, 2, 3)).inverse3d_affine()
    /// >>> ok, inv.get_position()
    /// (True, Vector3(-1.0, -2.0, -3.0))
    /// >>> Matrix4x4.scale((1, 0, 1)).inverse3d_affine()[0]
    /// False
    fn inverse3d_affine(&self) -> (bool, Self) {
        let (ok, m) = um::inverse3d_affine(&self.m);
        (ok, w(m))
    }
    /// `TransformPlane` for the plane `normal . p + distance = 0`: returns
    /// `(normal, distance)` of the transformed plane (normal normalised).
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.translate((0, 2, 0)).transform_plane(Vector3.up, 0)
    /// (Vector3(0.0, 1.0, 0.0), -2.0)
    fn transform_plane(
        &self,
        normal: &Bound<'_, PyAny>,
        distance: f64,
    ) -> PyResult<(PyVector3, f64)> {
        let (n, d) = um::transform_plane(&self.m, v3(normal, "normal")?, distance);
        Ok((PyVector3::wrap(n), d))
    }
    /// `decomposeProjection` (model): `(left, right, bottom, top, z_near, z_far)`.
    ///
    /// Examples
    /// --------
    /// >>> [round(x, 6) for x in Matrix4x4.perspective(90, 1, 1, 100).decompose_projection()]
    /// [-1.0, 1.0, -1.0, 1.0, 1.0, 100.0]
    fn decompose_projection(&self) -> (f64, f64, f64, f64, f64, f64) {
        let f = um::decompose_projection(&self.m);
        (f.left, f.right, f.bottom, f.top, f.z_near, f.z_far)
    }
    /// Exact element equality (Unity's `Equals`), unlike the tolerant `==`.
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4.translate((1, 2, 3))
    /// >>> n = Matrix4x4.translate((1, 2, 3 + 1e-7))
    /// >>> m == n, m.equals(n), m.equals(m)
    /// (True, False, True)
    fn equals(&self, other: PyRef<'_, Self>) -> bool {
        self.m == other.m
    }
    /// True when every element differs by at most `atol`.
    ///
    /// Examples
    /// --------
    /// >>> m = Matrix4x4.translate((1, 2, 3))
    /// >>> m.approx_equal(Matrix4x4.translate((1, 2, 3.001)), atol=1e-2)
    /// True
    #[pyo3(signature = (other, atol = 1e-9))]
    fn approx_equal(&self, other: PyRef<'_, Self>, atol: f64) -> bool {
        self.m.max_abs_diff(&other.m) <= atol
    }

    // ------------------------------------------------------------ element access
    /// The element at row 0, column 0.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m00
    /// 0.0
    #[getter]
    fn m00(&self) -> f64 {
        self.m.get(0, 0)
    }
    /// The element at row 0, column 1.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m01
    /// 1.0
    #[getter]
    fn m01(&self) -> f64 {
        self.m.get(0, 1)
    }
    /// The element at row 0, column 2.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m02
    /// 2.0
    #[getter]
    fn m02(&self) -> f64 {
        self.m.get(0, 2)
    }
    /// The element at row 0, column 3.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m03
    /// 3.0
    #[getter]
    fn m03(&self) -> f64 {
        self.m.get(0, 3)
    }
    /// The element at row 1, column 0.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m10
    /// 10.0
    #[getter]
    fn m10(&self) -> f64 {
        self.m.get(1, 0)
    }
    /// The element at row 1, column 1.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m11
    /// 11.0
    #[getter]
    fn m11(&self) -> f64 {
        self.m.get(1, 1)
    }
    /// The element at row 1, column 2.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m12
    /// 12.0
    #[getter]
    fn m12(&self) -> f64 {
        self.m.get(1, 2)
    }
    /// The element at row 1, column 3.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m13
    /// 13.0
    #[getter]
    fn m13(&self) -> f64 {
        self.m.get(1, 3)
    }
    /// The element at row 2, column 0.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m20
    /// 20.0
    #[getter]
    fn m20(&self) -> f64 {
        self.m.get(2, 0)
    }
    /// The element at row 2, column 1.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m21
    /// 21.0
    #[getter]
    fn m21(&self) -> f64 {
        self.m.get(2, 1)
    }
    /// The element at row 2, column 2.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m22
    /// 22.0
    #[getter]
    fn m22(&self) -> f64 {
        self.m.get(2, 2)
    }
    /// The element at row 2, column 3.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m23
    /// 23.0
    #[getter]
    fn m23(&self) -> f64 {
        self.m.get(2, 3)
    }
    /// The element at row 3, column 0.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m30
    /// 30.0
    #[getter]
    fn m30(&self) -> f64 {
        self.m.get(3, 0)
    }
    /// The element at row 3, column 1.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m31
    /// 31.0
    #[getter]
    fn m31(&self) -> f64 {
        self.m.get(3, 1)
    }
    /// The element at row 3, column 2.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m32
    /// 32.0
    #[getter]
    fn m32(&self) -> f64 {
        self.m.get(3, 2)
    }
    /// The element at row 3, column 3.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.from_rows([[10 * r + c for c in range(4)] for r in range(4)]).m33
    /// 33.0
    #[getter]
    fn m33(&self) -> f64 {
        self.m.get(3, 3)
    }
    /// `m[row, col]` or `m[index]` with the column-major index `row + 4*col` (0..15).
    /// Unlike Unity, a row or column outside 0..3 raises IndexError (Unity aliases).
    fn __getitem__(&self, key: &Bound<'_, PyAny>) -> PyResult<f64> {
        if let Ok((r, c)) = key.extract::<(isize, isize)>() {
            return Ok(self.m.get(index4(r, "row")?, index4(c, "column")?));
        }
        if let Ok(i) = key.extract::<isize>() {
            if (0..16).contains(&i) {
                return Ok(self.m.m[i as usize]);
            }
            return Err(PyIndexError::new_err(format!(
                "Invalid matrix index: {i} (must be 0..15)"
            )));
        }
        Err(PyTypeError::new_err(format!(
            "Matrix4x4 indices must be an int or a (row, column) pair, not {}",
            type_name(key)
        )))
    }

    // ------------------------------------------------------------ operators
    /// `m * n` (matrix product, n applies first) or `m * v` with a Vector4 or a tuple or
    /// list of 4 numbers (a NumPy array is left to NumPy).
    fn __mul__<'py>(&self, py: Python<'py>, rhs: &Bound<'py, PyAny>) -> PyResult<Py<PyAny>> {
        // exact-type tests first, as Quaternion's `__mul__` (a failed `cast` builds an error)
        if rhs.is_exact_instance_of::<PyMatrix4x4>() {
            let o = rhs.cast::<PyMatrix4x4>()?;
            return Ok(Bound::new(py, w(self.m * o.get().m))?.into_any().unbind());
        }
        if rhs.is_exact_instance_of::<PyVector4>() {
            let v = rhs.cast::<PyVector4>()?;
            return Ok(Bound::new(py, PyVector4::wrap(self.m.mul_vec4(v.get().v)))?
                .into_any()
                .unbind());
        }
        if let Some(a) = seq_operand::<4>(rhs, "a Vector4")? {
            return Ok(
                Bound::new(py, PyVector4::wrap(self.m.mul_vec4(Vec4::from_array(a))))?
                    .into_any()
                    .unbind(),
            );
        }
        Ok(py.NotImplemented())
    }
    fn __matmul__<'py>(&self, py: Python<'py>, rhs: &Bound<'py, PyAny>) -> PyResult<Py<PyAny>> {
        self.__mul__(py, rhs)
    }
    /// Unity's `==`: every column within 1e-5 (squared difference below 1e-10).
    fn __richcmp__(&self, other: &Bound<'_, PyAny>, op: CompareOp, py: Python<'_>) -> Py<PyAny> {
        let Ok(o) = other.cast::<PyMatrix4x4>() else {
            return py.NotImplemented();
        };
        let eq = um::approx_eq(&self.m, &o.get().m);
        crate::value::eq_ne(py, op, eq)
    }
    /// A (4, 4) float64 array with `a[r, c] = m_rc`.
    #[pyo3(signature = (dtype = None, copy = None))]
    fn __array__<'py>(
        &self,
        py: Python<'py>,
        dtype: Option<&Bound<'py, PyAny>>,
        copy: Option<bool>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let _ = copy;
        // Row-major order of M is the column-major storage of Mᵀ.
        crate::value::to_numpy(py, &self.m.transpose().m, &[4, 4], dtype)
    }
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let m = slf.get().m;
        let cols: Vec<[f64; 4]> = (0..4).map(|i| m.col(i).to_array()).collect();
        let args = PyTuple::new(slf.py(), cols)?;
        Ok((slf.get_type().into_any(), args))
    }
    fn __repr__(&self) -> String {
        let rows: Vec<String> = self
            .m
            .to_rows()
            .iter()
            .map(|r| format!("[{:?}, {:?}, {:?}, {:?}]", r[0], r[1], r[2], r[3]))
            .collect();
        format!(
            "Matrix4x4.from_rows([{}])",
            rows.join(",\n                     ")
        )
    }
    /// Unity's `ToString()`: rows, `F5` values separated by tabs, each row ending in `\n`.
    fn __str__(&self) -> String {
        self.m
            .to_rows()
            .iter()
            .map(|r| format!("{:.5}\t{:.5}\t{:.5}\t{:.5}\n", r[0], r[1], r[2], r[3]))
            .collect()
    }
    /// `format(m, spec)`, `f"{m:.2f}"`: the layout of `str(m)` (rows, values separated by
    /// tabs, each row ending in a newline) with `spec` applied to each element; an empty
    /// spec gives `str(m)`.
    fn __format__(&self, py: Python<'_>, spec: &str) -> PyResult<String> {
        if spec.is_empty() {
            return Ok(self.__str__());
        }
        let mut out = String::new();
        for r in self.m.to_rows() {
            out += &crate::value::format_each(py, &r, spec)?.join("\t");
            out.push('\n');
        }
        Ok(out)
    }
    /// Unity's `m.m03 = 5` has no equivalent: the matrix is immutable (`set_column`,
    /// `set_row`, `from_rows` make new ones).
    fn __setattr__(&self, name: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        Err(crate::value::read_only(
            "Matrix4x4",
            "m",
            name,
            Some(value),
            &[],
        ))
    }
    fn __delattr__(&self, name: &str) -> PyResult<()> {
        Err(crate::value::read_only("Matrix4x4", "m", name, None, &[]))
    }
}

/// The result of `Matrix4x4.decompose()`: `M = T(translation) * R(rotation) * S(scale) *
/// H(shear)` with `H = [[1, xy, xz], [0, 1, yz], [0, 0, 1]]`, `shear = (xy, xz, yz)`.
/// Immutable; unpacks as `(translation, rotation, scale, shear)`.
///
/// Examples
/// --------
/// >>> from armillary import Matrix4x4, Quaternion, Vector3
/// >>> d = Matrix4x4.compose((1, 2, 3), Quaternion.identity, (2, 2, 2), (0.5, 0, 0)).decompose()
/// >>> t, r, s, h = d
/// >>> t, s, h
/// (Vector3(1.0, 2.0, 3.0), Vector3(2.0, 2.0, 2.0), Vector3(0.5, 0.0, 0.0))
#[pyclass(module = "armillary", name = "Decomposition", frozen)]
#[derive(Clone, Copy)]
pub struct PyDecomposition {
    d: affine::Decomposition<f64>,
}

impl PyDecomposition {
    fn parts(&self) -> (PyVector3, PyQuaternion, PyVector3, PyVector3) {
        (
            PyVector3::wrap(self.d.translation),
            PyQuaternion::wrap(self.d.rotation),
            PyVector3::wrap(self.d.scale),
            PyVector3::wrap(self.d.shear),
        )
    }
}

#[pymethods]
impl PyDecomposition {
    #[new]
    fn new(
        translation: &Bound<'_, PyAny>,
        rotation: &Bound<'_, PyAny>,
        scale: &Bound<'_, PyAny>,
        shear: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        Ok(Self {
            d: affine::Decomposition {
                translation: v3(translation, "translation")?,
                rotation: q4(rotation, "rotation")?,
                scale: v3(scale, "scale")?,
                shear: v3(shear, "shear")?,
            },
        })
    }
    /// The translation `T`, a Vector3.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.translate((1, 2, 3)).decompose().translation
    /// Vector3(1.0, 2.0, 3.0)
    #[getter]
    fn translation(&self) -> PyVector3 {
        PyVector3::wrap(self.d.translation)
    }
    /// The rotation `R`, a unit Quaternion.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.rotate(Quaternion.euler(0, 90, 0)).decompose().rotation == Quaternion.euler(0, 90, 0)
    /// True
    #[getter]
    fn rotation(&self) -> PyQuaternion {
        PyQuaternion::wrap(self.d.rotation)
    }
    /// The scale `S`, a Vector3 (`z` negative for a reflection).
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.scale((2, 3, -4)).decompose().scale
    /// Vector3(2.0, 3.0, -4.0)
    #[getter]
    fn scale(&self) -> PyVector3 {
        PyVector3::wrap(self.d.scale)
    }
    /// The shear `(xy, xz, yz)` of `H`, a Vector3.
    ///
    /// Examples
    /// --------
    /// >>> Matrix4x4.shear(xy=0.5).decompose().shear
    /// Vector3(0.5, 0.0, 0.0)
    #[getter]
    fn shear(&self) -> PyVector3 {
        PyVector3::wrap(self.d.shear)
    }
    fn __len__(&self) -> usize {
        4
    }
    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(self.parts().into_pyobject(py)?.try_iter()?.into_any())
    }
    fn __getitem__<'py>(&self, py: Python<'py>, i: isize) -> PyResult<Bound<'py, PyAny>> {
        let t = self.parts().into_pyobject(py)?;
        let i = if i < 0 { i + 4 } else { i };
        if !(0..4).contains(&i) {
            return Err(PyIndexError::new_err(
                "Decomposition index out of range (0..3)",
            ));
        }
        t.get_item(i as usize)
    }
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(
        Bound<'py, PyAny>,
        (PyVector3, PyQuaternion, PyVector3, PyVector3),
    )> {
        Ok((slf.get_type().into_any(), slf.get().parts()))
    }
    fn __repr__(&self) -> String {
        let v = |v: Vec3<f64>| format!("Vector3({:?}, {:?}, {:?})", v.x, v.y, v.z);
        let q = self.d.rotation;
        format!(
            "Decomposition(translation={}, rotation=Quaternion({:?}, {:?}, {:?}, {:?}), scale={}, shear={})",
            v(self.d.translation),
            q.x,
            q.y,
            q.z,
            q.w,
            v(self.d.scale),
            v(self.d.shear)
        )
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    crate::value::add_value_class::<PyMatrix4x4>(m)?;
    m.add_class::<PyDecomposition>()
}
