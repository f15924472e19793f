//! Unity's `Matrix4x4` functions (docs/unity-semantics.md §3).
//!
//! Managed (C#) functions are verified against Unity's reference source; the native ones
//! (`TRS`, `inverse`, `rotation`, `lossyScale`, `ValidTRS`, the projections, `LookAt`, …)
//! implement the model of `docs/unity-semantics.md`, and the doc comment says where that
//! model is UNVERIFIED.
//! Elements are `Mat4::get(row, col)`; storage is column-major (`m[row + 4 col]`,
//! docs/unity-semantics.md §3.1).

use crate::{deg_to_rad, Error, Mat3, Mat4, Quat, Real, Result, Vec3, Vec4};

/// `Vector4.kEpsilon`, the per-column tolerance of `Matrix4x4 ==`
/// (docs/unity-semantics.md §0.3, §3.3).
pub const K_EPSILON: f64 = 1e-5;

/// `Matrix4x4.Translate(v)` (docs/unity-semantics.md §3.4): the identity with `m03, m13, m23 = v`.
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::translate, Vec3, Vec4};
/// // Lecture: translating (2, 6, -3, 1) by 10 along x gives (12, 6, -3, 1).
/// let t = translate(Vec3::new(10.0, 0.0, 0.0));
/// assert_eq!(t.mul_vec4(Vec4::new(2.0, 6.0, -3.0, 1.0)), Vec4::new(12.0, 6.0, -3.0, 1.0));
/// ```
pub fn translate<T: Real>(v: Vec3<T>) -> Mat4<T> {
    Mat4::from_translation(v)
}

/// `Matrix4x4.Scale(v)` (docs/unity-semantics.md §3.4): `diag(v.x, v.y, v.z, 1)`.
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::scale, Vec3};
/// assert_eq!(scale(Vec3::new(2.0, 3.0, 4.0)).determinant(), 24.0);
/// ```
pub fn scale<T: Real>(v: Vec3<T>) -> Mat4<T> {
    let a = Mat3::from_rows([
        [v.x, T::zero(), T::zero()],
        [T::zero(), v.y, T::zero()],
        [T::zero(), T::zero(), v.z],
    ]);
    Mat4::from_mat3_translation(&a, Vec3::zero())
}

/// `Matrix4x4.Rotate(q)` (docs/unity-semantics.md §3.4): the quaternion-to-matrix formula
/// (`Quat::to_mat3`), which assumes a unit `q` and does not normalise it.
///
/// # Examples
/// ```
/// use armillary_core::{unity::{matrix4x4::rotate, quaternion::euler}, Vec3};
/// let r = rotate(euler(Vec3::new(0.0, 0.0, 30.0_f64)));
/// assert!((r.get(0, 1) + 0.5).abs() < 1e-12); // Rz = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
/// ```
pub fn rotate<T: Real>(q: Quat<T>) -> Mat4<T> {
    Mat4::from_mat3_translation(&q.to_mat3(), Vec3::zero())
}

/// `Matrix4x4.TRS(pos, q, s) = Translate(pos) · Rotate(q) · Scale(s)`
/// (docs/unity-semantics.md §3.6): the columns of `R(q)` times `s.x`, `s.y`, `s.z`, and
/// `(pos, 1)`. `q` is used as given (not normalised; Unity's behaviour for a non-unit `q` is
/// UNVERIFIED, this is the model).
///
/// # Examples
/// ```
/// use armillary_core::{unity::{matrix4x4::trs, quaternion::euler}, Vec3};
/// let m = trs(Vec3::new(1.0, 2.0, 3.0), euler(Vec3::new(0.0, 90.0, 0.0_f64)), Vec3::splat(2.0));
/// assert!((m.get(2, 0) + 2.0).abs() < 1e-12 && m.get(2, 3) == 3.0);
/// ```
pub fn trs<T: Real>(pos: Vec3<T>, q: Quat<T>, s: Vec3<T>) -> Mat4<T> {
    let r = q.to_mat3();
    let a = Mat3::from_cols(r.col(0) * s.x, r.col(1) * s.y, r.col(2) * s.z);
    Mat4::from_mat3_translation(&a, pos)
}

/// `Matrix4x4.MultiplyPoint(p)` (docs/unity-semantics.md §3.5): full homogeneous product and divide
/// by `w' = m30 x + m31 y + m32 z + m33`, unguarded (w' = 0 gives ±∞ or NaN, as in Unity).
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::{multiply_point, perspective}, Vec3};
/// let p = perspective(90.0_f64, 1.0, 1.0, 10.0).unwrap();
/// let ndc = multiply_point(&p, Vec3::new(0.0, 0.0, -10.0)); // far plane -> z = +1
/// assert!((ndc.z - 1.0).abs() < 1e-12);
/// ```
pub fn multiply_point<T: Real>(m: &Mat4<T>, p: Vec3<T>) -> Vec3<T> {
    m.transform_point(p)
}

/// `Matrix4x4.MultiplyPoint3x4(p)` (docs/unity-semantics.md §3.5): the top three rows with w = 1,
/// no divide.
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::{multiply_point3x4, translate}, Vec3};
/// let t = translate(Vec3::new(1.0, 2.0, 3.0));
/// assert_eq!(multiply_point3x4(&t, Vec3::splat(1.0)), Vec3::new(2.0, 3.0, 4.0));
/// ```
pub fn multiply_point3x4<T: Real>(m: &Mat4<T>, p: Vec3<T>) -> Vec3<T> {
    m.transform_point3x4(p)
}

/// `Matrix4x4.MultiplyVector(v)` (docs/unity-semantics.md §3.5): the upper 3x3 only (no
/// translation, no divide; not the inverse-transpose, so not for normals under non-uniform scale).
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::{multiply_vector, translate}, Vec3};
/// let t = translate(Vec3::new(1.0, 2.0, 3.0));
/// assert_eq!(multiply_vector(&t, Vec3::splat(1.0)), Vec3::splat(1.0));
/// ```
pub fn multiply_vector<T: Real>(m: &Mat4<T>, v: Vec3<T>) -> Vec3<T> {
    m.transform_vector(v)
}

/// `a == b` (docs/unity-semantics.md §3.3): for every column, the squared length of the difference
/// of the columns is below `kEpsilon² = 1e-10`. NaN makes it false.
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::approx_eq, Mat4};
/// let mut b = Mat4::<f64>::identity();
/// b.m[3] = 1e-6;
/// assert!(approx_eq(&Mat4::identity(), &b));
/// b.m[3] = 1e-4;
/// assert!(!approx_eq(&Mat4::identity(), &b));
/// ```
pub fn approx_eq<T: Real>(a: &Mat4<T>, b: &Mat4<T>) -> bool {
    let eps2 = T::lit(K_EPSILON * K_EPSILON);
    (0..4).all(|i| {
        let d = a.col(i) - b.col(i);
        d.dot(d) < eps2
    })
}

/// `Matrix4x4.inverse` (docs/unity-semantics.md §3.7): the general 4x4 inverse; a singular matrix
/// gives `Matrix4x4.zero`, as documented by Unity. The "zero determinant" test is exact (`det == 0`
/// or not finite); Unity's threshold is UNVERIFIED.
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::{inverse, scale}, Mat4, Vec3};
/// assert_eq!(inverse(&scale(Vec3::new(1.0, 1.0, 0.0_f64))), Mat4::zero());
/// assert_eq!(inverse(&scale(Vec3::splat(2.0_f64))).get(0, 0), 0.5);
/// ```
pub fn inverse<T: Real>(m: &Mat4<T>) -> Mat4<T> {
    m.try_inverse().unwrap_or_else(Mat4::zero)
}

/// `Matrix4x4.Inverse3DAffine(input, ref result)` (docs/unity-semantics.md §3.8): inverts the 3x3
/// block `A` and sets the translation to `−A⁻¹ t`, treating the last row as (0, 0, 0, 1) (model: a
/// non-affine last row is ignored, UNVERIFIED). On a singular `A` it returns `(false, *m)`: failure
/// and a copy of the input, as documented.
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::{inverse3d_affine, scale}, Vec3};
/// let s = scale(Vec3::new(1.0, 1.0, 0.0_f64));
/// assert_eq!(inverse3d_affine(&s), (false, s));
/// ```
#[inline]
pub fn inverse3d_affine<T: Real>(m: &Mat4<T>) -> (bool, Mat4<T>) {
    match m.upper3().try_inverse() {
        Some(ai) => {
            let t = -ai.mul_vec(m.translation());
            (true, Mat4::from_mat3_translation(&ai, t))
        }
        None => (false, *m),
    }
}

/// `Matrix4x4.transpose` (docs/unity-semantics.md §3.9).
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::{transpose, translate}, Vec3};
/// assert_eq!(transpose(&translate(Vec3::new(1.0, 2.0, 3.0_f64))).get(3, 1), 2.0);
/// ```
pub fn transpose<T: Real>(m: &Mat4<T>) -> Mat4<T> {
    m.transpose()
}

/// `Matrix4x4.determinant` (docs/unity-semantics.md §3.10): the full 4x4 determinant (Laplace
/// expansion by complementary 2x2 minors; Unity's float evaluation order is UNVERIFIED).
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::{determinant, scale}, Vec3};
/// assert_eq!(determinant(&scale(Vec3::new(-1.0, 1.0, 1.0_f64))), -1.0);
/// ```
pub fn determinant<T: Real>(m: &Mat4<T>) -> T {
    m.determinant()
}

/// `Matrix4x4.isIdentity` (docs/unity-semantics.md §3.11). Model (UNVERIFIED): exact equality with
/// the identity.
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::is_identity, Mat4};
/// assert!(is_identity(&Mat4::<f64>::identity()));
/// assert!(!is_identity(&Mat4::<f64>::zero()));
/// ```
pub fn is_identity<T: Real>(m: &Mat4<T>) -> bool {
    *m == Mat4::identity()
}

/// The columns of the 3x3 block, their lengths, and whether the block mirrors (det < 0).
fn columns<T: Real>(m: &Mat4<T>) -> ([Vec3<T>; 3], Vec3<T>, bool) {
    let a = m.upper3();
    let c = [a.col(0), a.col(1), a.col(2)];
    let len = Vec3::new(c[0].length(), c[1].length(), c[2].length());
    (c, len, a.determinant() < T::zero())
}

/// `Matrix4x4.lossyScale` (docs/unity-semantics.md §3.12). Model (UNVERIFIED): the lengths of the
/// three 3x3 columns, with the **z** component negated when the 3x3 determinant is negative (so
/// that `TRS(GetPosition(), rotation, lossyScale)` reproduces an unskewed mirrored matrix). Exact
/// for `TRS` input with positive scale; for a skewed matrix it is only "lossy".
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::{lossy_scale, scale}, Vec3};
/// let s = lossy_scale(&scale(Vec3::new(-2.0, 3.0, 4.0_f64)));
/// assert_eq!(s, Vec3::new(2.0, 3.0, -4.0)); // the mirror moves to z
/// ```
pub fn lossy_scale<T: Real>(m: &Mat4<T>) -> Vec3<T> {
    let (_, len, mirror) = columns(m);
    if mirror {
        Vec3::new(len.x, len.y, -len.z)
    } else {
        len
    }
}

/// `Matrix4x4.rotation` (docs/unity-semantics.md §3.12). Model (UNVERIFIED): divide each 3x3 column
/// by its length, negate the z column when the determinant is negative (the mirror is carried by
/// `lossy_scale().z`), make the result the nearest rotation (`Mat3::orthonormalize`), then
/// `Quat::from_mat3`. For `TRS(t, q, s)` with `s > 0` this returns `q` or `−q`.
///
/// Degenerate input: a zero column is replaced by the cross product of the other two (one
/// zero column) or completed to an orthonormal frame (two zero columns); a zero block, a
/// non-finite one, or one whose columns are linearly dependent without a zero column gives
/// the identity.
///
/// # Examples
/// ```
/// use armillary_core::{unity::{matrix4x4::{rotation, trs}, quaternion::euler}, Vec3};
/// let q = euler(Vec3::new(10.0, 20.0, 30.0_f64));
/// let r = rotation(&trs(Vec3::new(1.0, 2.0, 3.0), q, Vec3::new(2.0, 3.0, 4.0)));
/// assert!((r.dot(q).abs() - 1.0).abs() < 1e-12);
/// ```
pub fn rotation<T: Real>(m: &Mat4<T>) -> Quat<T> {
    let (c, len, mirror) = columns(m);
    let mut u = [Vec3::zero(); 3];
    let mut zero = [false; 3];
    for i in 0..3 {
        if len[i] > T::zero() && len[i].is_finite() {
            u[i] = c[i] / len[i];
        } else {
            zero[i] = true;
        }
    }
    if mirror {
        u[2] = -u[2];
    }
    match zero.iter().filter(|z| **z).count() {
        0 => {}
        1 => {
            let i = zero.iter().position(|z| *z).unwrap();
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            match u[j].cross(u[k]).try_normalize(T::zero()) {
                Some(v) => u[i] = v,
                None => return Quat::identity(),
            }
        }
        2 => {
            let k = zero.iter().position(|z| !*z).unwrap();
            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
            u[i] = u[k].any_orthonormal();
            u[j] = u[k].cross(u[i]);
        }
        _ => return Quat::identity(),
    }
    match Mat3::from_cols(u[0], u[1], u[2]).orthonormalize() {
        Ok(r) => Quat::from_mat3(&r),
        Err(_) => Quat::identity(),
    }
}

/// `Matrix4x4.ValidTRS()` (docs/unity-semantics.md §3.12). Model (UNVERIFIED): every element
/// finite, last row (0, 0, 0, 1) within 1e-6, no zero-length 3x3 column, and the columns mutually
/// orthogonal: `|cᵢ·cⱼ| ≤ 1e-5 |cᵢ||cⱼ|` (no shear).
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::{perspective, valid_trs}, Mat4};
/// assert!(valid_trs(&Mat4::<f64>::identity()));
/// assert!(!valid_trs(&perspective(60.0_f64, 1.5, 0.3, 100.0).unwrap()));
/// ```
pub fn valid_trs<T: Real>(m: &Mat4<T>) -> bool {
    if !m.is_finite() {
        return false;
    }
    let tol = T::lit(1e-6);
    let last = m.row(3) - Vec4::new(T::zero(), T::zero(), T::zero(), T::one());
    if last.to_array().iter().any(|e| e.abs() > tol) {
        return false;
    }
    let (c, len, _) = columns(m);
    if len.to_array().iter().any(|l| *l <= T::zero()) {
        return false;
    }
    let ortho = T::lit(1e-5);
    [(0, 1), (0, 2), (1, 2)]
        .iter()
        .all(|&(i, j)| c[i].dot(c[j]).abs() <= ortho * len[i] * len[j])
}

/// An error for a projection parameter pair that would divide by zero.
fn degenerate(arg: &'static str, detail: &str) -> Error {
    Error::Invalid {
        arg,
        detail: detail.to_string(),
    }
}

/// Rejects NaN or infinite projection parameters.
fn finite<T: Real>(args: &[(&'static str, T)]) -> Result<()> {
    match args.iter().find(|(_, v)| !v.is_finite()) {
        Some((arg, _)) => Err(Error::NonFinite { arg }),
        None => Ok(()),
    }
}

/// `Matrix4x4.Perspective(fovDeg, aspect, zNear, zFar)` (docs/unity-semantics.md §3.13): OpenGL
/// convention (view space looks down −Z, NDC z ∈ [−1, 1]); `fov` is the vertical field of view in
/// degrees. With `c = 1/tan(fov/2)`: `m00 = c/aspect`, `m11 = c`, `m22 = (f+n)/(n−f)`,
/// `m23 = 2nf/(n−f)`, `m32 = −1`, the rest 0.
///
/// Deviation: Unity's result for degenerate arguments is UNVERIFIED; here non-finite
/// arguments, `aspect = 0`, `tan(fov/2) = 0` and `zNear = zFar` are errors instead of
/// infinities or NaN.
///
/// # Examples
/// ```
/// use armillary_core::unity::matrix4x4::perspective;
/// let p = perspective(90.0_f64, 1.0, 1.0, 10.0).unwrap();
/// assert!((p.get(2, 2) + 11.0 / 9.0).abs() < 1e-12 && p.get(3, 2) == -1.0);
/// assert!(perspective(90.0_f64, 1.0, 1.0, 1.0).is_err());
/// ```
pub fn perspective<T: Real>(fov: T, aspect: T, z_near: T, z_far: T) -> Result<Mat4<T>> {
    finite(&[
        ("fov", fov),
        ("aspect", aspect),
        ("z_near", z_near),
        ("z_far", z_far),
    ])?;
    let t = (deg_to_rad(fov) * T::lit(0.5)).tan();
    if t == T::zero() {
        return Err(degenerate(
            "fov",
            "tan(fov/2) is 0, so the projection is infinite",
        ));
    }
    if aspect == T::zero() {
        return Err(degenerate("aspect", "must not be 0"));
    }
    if z_near == z_far {
        return Err(degenerate("z_far", "must differ from z_near"));
    }
    let c = T::one() / t;
    let d = z_near - z_far;
    let mut m = Mat4::zero();
    m.set(0, 0, c / aspect);
    m.set(1, 1, c);
    m.set(2, 2, (z_far + z_near) / d);
    m.set(2, 3, T::lit(2.0) * z_near * z_far / d);
    m.set(3, 2, -T::one());
    Ok(m)
}

/// `Matrix4x4.Ortho(left, right, bottom, top, zNear, zFar)` (docs/unity-semantics.md §3.14), the
/// glOrtho form: `m00 = 2/(r−l)`, `m11 = 2/(t−b)`, `m22 = −2/(f−n)`, `m03 = −(r+l)/(r−l)`,
/// `m13 = −(t+b)/(t−b)`, `m23 = −(f+n)/(f−n)`, `m33 = 1`.
///
/// Deviation (Unity UNVERIFIED): non-finite arguments and `left = right`, `bottom = top`,
/// `zNear = zFar` are errors.
///
/// # Examples
/// ```
/// use armillary_core::unity::matrix4x4::ortho;
/// let o = ortho(-10.0_f64, 10.0, -10.0, 10.0, 0.3, 1000.0).unwrap();
/// assert!((o.get(0, 0) - 0.1).abs() < 1e-15 && o.get(3, 3) == 1.0);
/// ```
pub fn ortho<T: Real>(
    left: T,
    right: T,
    bottom: T,
    top: T,
    z_near: T,
    z_far: T,
) -> Result<Mat4<T>> {
    let (rl, tb, fnr) = check_box(left, right, bottom, top, z_near, z_far)?;
    let two = T::lit(2.0);
    let mut m = Mat4::identity();
    m.set(0, 0, two / rl);
    m.set(1, 1, two / tb);
    m.set(2, 2, -two / fnr);
    m.set(0, 3, -(right + left) / rl);
    m.set(1, 3, -(top + bottom) / tb);
    m.set(2, 3, -(z_far + z_near) / fnr);
    Ok(m)
}

/// Validates the six box parameters; returns `(r − l, t − b, f − n)`.
fn check_box<T: Real>(l: T, r: T, b: T, t: T, n: T, f: T) -> Result<(T, T, T)> {
    finite(&[
        ("left", l),
        ("right", r),
        ("bottom", b),
        ("top", t),
        ("z_near", n),
        ("z_far", f),
    ])?;
    if r == l {
        return Err(degenerate("right", "must differ from left"));
    }
    if t == b {
        return Err(degenerate("top", "must differ from bottom"));
    }
    if f == n {
        return Err(degenerate("z_far", "must differ from z_near"));
    }
    Ok((r - l, t - b, f - n))
}

/// `Matrix4x4.Frustum(l, r, b, t, n, f)` (docs/unity-semantics.md §3.15), the glFrustum form:
/// `m00 = 2n/(r−l)`, `m02 = (r+l)/(r−l)`, `m11 = 2n/(t−b)`, `m12 = (t+b)/(t−b)`,
/// `m22 = −(f+n)/(f−n)`, `m23 = −2fn/(f−n)`, `m32 = −1`, the rest 0.
///
/// Deviation (Unity UNVERIFIED): non-finite arguments and equal bounds are errors.
///
/// # Examples
/// ```
/// use armillary_core::unity::matrix4x4::{approx_eq, frustum, perspective};
/// let f = frustum(-1.0_f64, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
/// assert!(approx_eq(&f, &perspective(90.0, 1.0, 1.0, 10.0).unwrap()));
/// ```
pub fn frustum<T: Real>(
    left: T,
    right: T,
    bottom: T,
    top: T,
    z_near: T,
    z_far: T,
) -> Result<Mat4<T>> {
    let (rl, tb, fnr) = check_box(left, right, bottom, top, z_near, z_far)?;
    let two = T::lit(2.0);
    let mut m = Mat4::zero();
    m.set(0, 0, two * z_near / rl);
    m.set(0, 2, (right + left) / rl);
    m.set(1, 1, two * z_near / tb);
    m.set(1, 2, (top + bottom) / tb);
    m.set(2, 2, -(z_far + z_near) / fnr);
    m.set(2, 3, -two * z_far * z_near / fnr);
    m.set(3, 2, -T::one());
    Ok(m)
}

/// The six planes of a projection, Unity's `FrustumPlanes` (docs/unity-semantics.md §3.16).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrustumPlanes<T> {
    /// Left edge at the near plane.
    pub left: T,
    /// Right edge at the near plane.
    pub right: T,
    /// Bottom edge at the near plane.
    pub bottom: T,
    /// Top edge at the near plane.
    pub top: T,
    /// Near distance.
    pub z_near: T,
    /// Far distance.
    pub z_far: T,
}

/// `Matrix4x4.decomposeProjection` (docs/unity-semantics.md §3.16), UNVERIFIED model: the
/// inverse of [`frustum`] for a perspective matrix (`zNear = m23/(m22−1)`, `zFar = m23/(m22+1)`,
/// `left = zNear(m02−1)/m00`, `right = zNear(m02+1)/m00`, and likewise bottom/top with
/// m12, m11). When the last row is (0, 0, 0, 1) the matrix is taken as orthographic and
/// the inverse of [`ortho`] is returned instead (`zNear = (m23+1)/m22`,
/// `zFar = (m23−1)/m22`, `left = (−m03−1)/m00`, `right = (−m03+1)/m00`, …).
///
/// # Examples
/// ```
/// use armillary_core::unity::matrix4x4::{decompose_projection, perspective};
/// let fp = decompose_projection(&perspective(90.0_f64, 1.0, 1.0, 10.0).unwrap());
/// assert!((fp.z_far - 10.0).abs() < 1e-12 && (fp.left + 1.0).abs() < 1e-12);
/// ```
pub fn decompose_projection<T: Real>(m: &Mat4<T>) -> FrustumPlanes<T> {
    let g = |r, c| m.get(r, c);
    let one = T::one();
    if m.row(3) == Vec4::new(T::zero(), T::zero(), T::zero(), one) {
        return FrustumPlanes {
            left: (-g(0, 3) - one) / g(0, 0),
            right: (-g(0, 3) + one) / g(0, 0),
            bottom: (-g(1, 3) - one) / g(1, 1),
            top: (-g(1, 3) + one) / g(1, 1),
            z_near: (g(2, 3) + one) / g(2, 2),
            z_far: (g(2, 3) - one) / g(2, 2),
        };
    }
    let z_near = g(2, 3) / (g(2, 2) - one);
    let z_far = g(2, 3) / (g(2, 2) + one);
    FrustumPlanes {
        left: z_near * (g(0, 2) - one) / g(0, 0),
        right: z_near * (g(0, 2) + one) / g(0, 0),
        bottom: z_near * (g(1, 2) - one) / g(1, 1),
        top: z_near * (g(1, 2) + one) / g(1, 1),
        z_near,
        z_far,
    }
}

/// `Matrix4x4.LookAt(from, to, up)` (docs/unity-semantics.md §3.17):
/// `TRS(from, Quaternion.LookRotation(to − from, up), one)`, an object-to-world matrix with
/// +Z toward the target (not a view matrix). Degenerate directions follow `look_rotation`.
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::look_at, Vec3};
/// let m = look_at(Vec3::zero(), Vec3::new(1.0, 0.0, 0.0_f64), Vec3::unit_y());
/// assert!((m.get(0, 2) - 1.0).abs() < 1e-12); // +Z column points at the target
/// ```
pub fn look_at<T: Real>(from: Vec3<T>, to: Vec3<T>, up: Vec3<T>) -> Mat4<T> {
    let q = super::quaternion::look_rotation(to - from, up);
    trs(from, q, Vec3::splat(T::one()))
}

/// `Matrix4x4.TransformPlane(plane)` (docs/unity-semantics.md §3.5) for a plane `n·p + d = 0`: the
/// coefficients `(n, d)` are dotted with the columns of `inverse(m)` and the normal is then
/// normalised by `Vector3.Normalize` while `d` is kept (Unity's `Plane(normal, d)`
/// constructor). Returns `(normal, distance)`.
///
/// # Examples
/// ```
/// use armillary_core::{unity::matrix4x4::{transform_plane, translate}, Vec3};
/// let (n, d) = transform_plane(&translate(Vec3::new(0.0, 2.0, 0.0_f64)), Vec3::unit_y(), 0.0);
/// assert_eq!((n, d), (Vec3::unit_y(), -2.0));
/// ```
pub fn transform_plane<T: Real>(m: &Mat4<T>, normal: Vec3<T>, distance: T) -> (Vec3<T>, T) {
    let it = inverse(m);
    let p = Vec4::new(normal.x, normal.y, normal.z, distance);
    let n = Vec3::new(p.dot(it.col(0)), p.dot(it.col(1)), p.dot(it.col(2)));
    (super::vector3::normalize(n), p.dot(it.col(3)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::unity::quaternion::euler;

    fn rows(m: &Mat4<f64>, want: [[f64; 4]; 4], tol: f64) {
        let d = m.max_abs_diff(&Mat4::from_rows(want));
        assert!(d < tol, "{m:?} differs by {d}");
    }

    #[test]
    fn trs_spec_vectors() {
        // docs/unity-semantics.md §3.6 (G/M)
        let m = trs(
            Vec3::new(1.0, 2.0, 3.0),
            euler(Vec3::new(10.0, 20.0, 30.0)),
            Vec3::new(2.0, 3.0, 4.0),
        );
        rows(
            &m,
            [
                [1.68699, -1.25524, 1.34730, 1.0],
                [0.98481, 2.55861, -0.69459, 2.0],
                [-0.42922, 0.93697, 3.70167, 3.0],
                [0.0, 0.0, 0.0, 1.0],
            ],
            1e-5,
        );
        assert!((m.determinant() - 24.0).abs() < 1e-12);
        // docs/unity-semantics.md §3.12 (M)
        let q = rotation(&m);
        let want = Quat::new(0.127679, 0.144878, 0.239298, 0.951549);
        assert!((q.dot(want).abs() - 1.0).abs() < 1e-6, "{q:?}");
        assert!(lossy_scale(&m).max_abs_diff(Vec3::new(2.0, 3.0, 4.0)) < 1e-12);
        assert!(valid_trs(&m));
    }

    #[test]
    fn inverse3d_affine_matches_inverse() {
        let m = trs(
            Vec3::new(1.0, 2.0, 3.0),
            euler(Vec3::new(0.0, 90.0, 0.0)),
            Vec3::splat(2.0),
        );
        let (ok, inv) = inverse3d_affine(&m);
        assert!(ok);
        assert!(inv.max_abs_diff(&inverse(&m)) < 1e-15);
    }

    #[test]
    fn rotation_of_degenerate_blocks() {
        let q = euler(Vec3::new(10.0, 20.0, 30.0_f64));
        for s in [
            Vec3::new(0.0, 2.0, 3.0),
            Vec3::new(2.0, 0.0, 3.0),
            Vec3::new(2.0, 3.0, 0.0),
        ] {
            let r = rotation(&trs(Vec3::zero(), q, s));
            assert!((r.dot(q).abs() - 1.0).abs() < 1e-12, "{s:?}");
        }
        let z = rotation(&trs(Vec3::zero(), q, Vec3::new(0.0, 0.0, 3.0)));
        // Only z survives: the recovered rotation maps +Z like q does.
        assert!(
            z.rotate(Vec3::unit_z())
                .max_abs_diff(q.rotate(Vec3::unit_z()))
                < 1e-12
        );
        assert_eq!(rotation(&Mat4::<f64>::zero()), Quat::identity());
    }

    #[test]
    fn projections_reject_degenerate_arguments() {
        assert!(perspective(0.0_f64, 1.0, 1.0, 10.0).is_err());
        assert!(perspective(60.0_f64, 0.0, 1.0, 10.0).is_err());
        assert!(perspective(60.0_f64, 1.0, f64::NAN, 10.0).is_err());
        assert!(ortho(1.0_f64, 1.0, 0.0, 1.0, 0.0, 1.0).is_err());
        assert!(frustum(0.0_f64, 1.0, 0.0, 1.0, 1.0, 1.0).is_err());
    }

    #[test]
    fn decompose_projection_round_trips_ortho() {
        let o = ortho(-2.0, 1.0, -3.0, -1.0, -3.0, 7.0_f64).unwrap();
        let fp = decompose_projection(&o);
        let got = [fp.left, fp.right, fp.bottom, fp.top, fp.z_near, fp.z_far];
        let want = [-2.0, 1.0, -3.0, -1.0, -3.0, 7.0];
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-12, "{got:?}");
        }
    }
}
