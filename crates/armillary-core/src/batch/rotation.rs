//! Batch conversions between rotation representations and the quaternion algebra.
//!
//! Quaternions are rows of 4 `(x, y, z, w)`, vectors and Euler angles rows of 3, 3x3
//! matrices rows of 9 in row order (`m[3 r + c]`, NumPy's `(3, 3)` C order). Each row is
//! computed by the core function named in the doc comment. See [`crate::batch`] for the
//! broadcasting and error rules.

use super::{check_rows, for_each_row, map1, map2, map_rows, row, Arg, BatchResult, RowKernel};
use crate::rotation::euler::EulerSequence;
use crate::rotation::{axis_angle, davenport, euler, fit, mrp};
use crate::{deg_to_rad, rad_to_deg, unity, Error, Mat3, Quat, Real, Vec3};

#[inline(always)]
fn q4<T: Real>(a: [T; 4]) -> Quat<T> {
    Quat::from_array(a)
}

#[inline(always)]
fn v3<T: Real>(a: [T; 3]) -> Vec3<T> {
    Vec3::from_array(a)
}

/// A row-major 3x3 row as a `Mat3`.
#[inline(always)]
pub(crate) fn mat3_from_row<T: Real>(a: [T; 9]) -> Mat3<T> {
    Mat3::from_rows([[a[0], a[1], a[2]], [a[3], a[4], a[5]], [a[6], a[7], a[8]]])
}

/// A `Mat3` as a row-major row of 9.
#[inline(always)]
pub(crate) fn mat3_to_row<T: Real>(m: &Mat3<T>) -> [T; 9] {
    let r = m.to_rows();
    [
        r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
    ]
}

/// Euler angles (rows of 3, in the order of the letters of `seq`; degrees when `degrees`)
/// to quaternions, by [`euler::euler_to_quat`].
///
/// # Examples
/// ```
/// use armillary_core::batch::rotation::euler_to_quat;
/// let mut q = [0.0_f32; 4];
/// euler_to_quat(&[0.0, 0.0, 90.0], "xyz".parse().unwrap(), true, &mut q).unwrap();
/// assert!((q[2] - 0.5f32.sqrt()).abs() < 1e-7 && (q[3] - 0.5f32.sqrt()).abs() < 1e-7);
/// ```
pub fn euler_to_quat<T: Real>(
    angles: &[T],
    seq: EulerSequence,
    degrees: bool,
    out: &mut [T],
) -> BatchResult {
    // One loop per pair of first axes and kind (12, the sequences up to intrinsic or
    // extrinsic): the plan's axes are then constants and each row's components are put in
    // place without a per-row choice (a runtime axis made the loop 40% longer).
    let plan = euler::EulerQuatPlan::new(seq);
    let args = Arg::<T, 3>(angles, "angles");
    macro_rules! by_axes {
        ($(($i:literal, $j:literal, $p:literal)),+) => {
            match (plan.i, plan.j, plan.proper) {
                $(($i, $j, $p) => map_rows(args, out, EulerToQuat::<$i, $j, $p> { seq, degrees }),)+
                _ => unreachable!("EulerSequence::parse accepts only valid sequences"),
            }
        };
    }
    by_axes!(
        (0, 1, false),
        (0, 2, false),
        (1, 0, false),
        (1, 2, false),
        (2, 0, false),
        (2, 1, false),
        (0, 1, true),
        (0, 2, true),
        (1, 0, true),
        (1, 2, true),
        (2, 0, true),
        (2, 1, true)
    )
}

/// The former name of [`euler_to_quat`] (docs/conventions.md, "Names").
#[deprecated(note = "use `euler_to_quat` (conversions are named `a_to_b`)")]
pub fn quat_from_euler<T: Real>(
    angles: &[T],
    seq: EulerSequence,
    degrees: bool,
    out: &mut [T],
) -> BatchResult {
    euler_to_quat(angles, seq, degrees, out)
}

/// Quaternions (any non-zero norm) to Euler angles in `seq`, by [`euler::quat_to_euler`]
/// (scipy's ranges and its gimbal-lock rule: the third angle is 0 at the singularity).
pub fn quat_to_euler<T: Real>(
    q: &[T],
    seq: EulerSequence,
    degrees: bool,
    out: &mut [T],
) -> BatchResult {
    let kernel = QuatToEuler {
        plan: euler::EulerPlan::new(seq),
        degrees,
    };
    map_rows(Arg::<T, 4>(q, "q"), out, kernel)
}

/// Unity's `Quaternion.Euler(x, y, z)` (degrees, rows of 3), by
/// [`unity::quaternion::euler`].
pub fn unity_euler_to_quat<T: Real>(deg: &[T], out: &mut [T]) -> BatchResult {
    map1(deg, "angles", out, move |a: [T; 3]| {
        Ok(unity::quaternion::euler(v3(a)).to_array())
    })
}

/// Unity's `q.eulerAngles` (degrees in `[−0.0057°, 359.9943°]`), by
/// [`unity::quaternion::euler_angles`].
pub fn quat_to_unity_euler<T: Real>(q: &[T], out: &mut [T]) -> BatchResult {
    map1(q, "q", out, move |a: [T; 4]| {
        Ok(unity::quaternion::euler_angles(q4(a)).to_array())
    })
}

/// Quaternions to rotation matrices of the normalised quaternion, by
/// [`Quat::to_rotation_mat3`]; a zero quaternion is an error.
pub fn quat_to_matrix<T: Real>(q: &[T], out: &mut [T]) -> BatchResult {
    map_rows(Arg::<T, 4>(q, "q"), out, QuatToMatrix)
}

/// Rotation matrices to unit quaternions, by [`Quat::from_mat3`] (Shoemake). With
/// `tol = Some(t)` each matrix is first checked by [`Mat3::check_rotation`] (through
/// [`axis_angle::mat3_to_quat`]); with `None` it is not (as scipy's `from_matrix`, a
/// non-orthogonal input then gives the quaternion of Shoemake's formula, normalised).
pub fn matrix_to_quat<T: Real>(m: &[T], tol: Option<T>, out: &mut [T]) -> BatchResult {
    // (The check chosen outside the loop: a branch on `tol` inside it kept the loop from
    // vectorising.)
    let m = Arg::<T, 9>(m, "m");
    match tol {
        Some(tol) => map_rows(m, out, MatrixToQuat::<T, true> { tol }),
        None => map_rows(m, out, MatrixToQuat::<T, false> { tol: T::zero() }),
    }
}

/// Hamilton products `a ⊗ b` (`b` applies first).
pub fn quat_multiply<T: Real>(a: &[T], b: &[T], out: &mut [T]) -> BatchResult {
    map2((a, "a"), (b, "b"), out, move |x: [T; 4], y: [T; 4]| {
        Ok((q4(x) * q4(y)).to_array())
    })
}

/// Multiplicative inverses `q* / |q|²`, by [`Quat::try_inverse`]; zero is an error.
pub fn quat_inverse<T: Real>(q: &[T], out: &mut [T]) -> BatchResult {
    map_rows(Arg::<T, 4>(q, "q"), out, QuatInverse)
}

/// Conjugates `(−x, −y, −z, w)`, by [`Quat::conjugate`].
pub fn quat_conjugate<T: Real>(q: &[T], out: &mut [T]) -> BatchResult {
    map1(q, "q", out, move |a: [T; 4]| {
        Ok(q4(a).conjugate().to_array())
    })
}

/// `q / |q|`, by [`Quat::try_normalize`]; zero is an error.
pub fn quat_normalize<T: Real>(q: &[T], out: &mut [T]) -> BatchResult {
    map_rows(Arg::<T, 4>(q, "q"), out, QuatNormalize)
}

/// Vectors `v` rotated by (unit) quaternions `q`, by [`Quat::rotate`].
///
/// One quaternion for many vectors (`q` one row) is turned into its matrix once
/// ([`Quat::to_mat3`]) and the vectors stream through the one-matrix loop of the point
/// transforms ([`super::transform::apply_one`]): `Quat::rotate` is `q.to_mat3().mul_vec(v)`,
/// so the bits are those of the per-row path and of the scalar `q * v`.
///
/// # Examples
/// ```
/// use armillary_core::batch::rotation::quat_rotate;
/// let h = 0.5_f64.sqrt();
/// let q = [0.0, 0.0, h, h]; // 90° about z
/// let mut out = [0.0; 6];
/// quat_rotate(&q, &[1.0, 0.0, 0.0, 0.0, 1.0, 0.0], &mut out).unwrap();
/// assert!((out[1] - 1.0).abs() < 1e-15 && (out[3] + 1.0).abs() < 1e-15);
/// ```
pub fn quat_rotate<T: Real>(q: &[T], v: &[T], out: &mut [T]) -> BatchResult {
    if q.len() == 4 && v.len() != 3 {
        let m = q4(row(q, 0)).to_mat3();
        return super::transform::apply_one(m, v, "v", out, |m: &Mat3<T>, v| m.mul_vec(v));
    }
    map2((q, "q"), (v, "v"), out, move |a: [T; 4], b: [T; 3]| {
        Ok(q4(a).rotate(v3(b)).to_array())
    })
}

/// Quaternion exponentials, by [`Quat::exp`].
pub fn quat_exp<T: Real>(q: &[T], out: &mut [T]) -> BatchResult {
    map1(q, "q", out, move |a: [T; 4]| Ok(q4(a).exp().to_array()))
}

/// Quaternion logarithms (principal branch), by [`Quat::log`].
pub fn quat_log<T: Real>(q: &[T], out: &mut [T]) -> BatchResult {
    map1(q, "q", out, move |a: [T; 4]| Ok(q4(a).log().to_array()))
}

/// Rotation vectors (angle ≤ π; degrees when `degrees`) of non-zero quaternions, by
/// [`axis_angle::quat_to_rotvec`].
pub fn quat_to_rotvec<T: Real>(q: &[T], degrees: bool, out: &mut [T]) -> BatchResult {
    map_rows(Arg::<T, 4>(q, "q"), out, QuatToRotvec { degrees })
}

/// Unit quaternions of rotation vectors (radians, or degrees when `degrees`), by
/// [`axis_angle::rotvec_to_quat`].
pub fn rotvec_to_quat<T: Real>(v: &[T], degrees: bool, out: &mut [T]) -> BatchResult {
    map_rows(Arg::<T, 3>(v, "rotvec"), out, RotvecToQuat { degrees })
}

/// Shortest-arc rotations taking the directions `a` onto `b` (Unity's
/// `Quaternion.FromToRotation`), by [`unity::quaternion::from_to_rotation`]. A row with NaN
/// or ±∞ gives the NaN row (the scalar function would take it for a zero vector).
pub fn from_to_rotation<T: Real>(a: &[T], b: &[T], out: &mut [T]) -> BatchResult {
    map2((a, "a"), (b, "b"), out, move |x: [T; 3], y: [T; 3]| {
        let (x, y) = (finite(x, "a")?, finite(y, "b")?);
        Ok(unity::quaternion::from_to_rotation(x, y).to_array())
    })
}

/// Unity's `Quaternion.LookRotation(forward, up)`, by [`unity::quaternion::look_rotation`].
/// A row with NaN or ±∞ gives the NaN row (as [`from_to_rotation`]).
pub fn look_rotation<T: Real>(forward: &[T], up: &[T], out: &mut [T]) -> BatchResult {
    map2(
        (forward, "forward"),
        (up, "up"),
        out,
        |f: [T; 3], u: [T; 3]| {
            let (f, u) = (finite(f, "forward")?, finite(u, "up")?);
            Ok(unity::quaternion::look_rotation(f, u).to_array())
        },
    )
}

/// `a` as a vector, or `NonFinite` (the NaN row) if a component is NaN or ±∞: the Unity
/// functions read such a vector as a zero one, which would answer with a rotation.
#[inline(always)]
fn finite<T: Real>(a: [T; 3], arg: &'static str) -> crate::Result<Vec3<T>> {
    let v = v3(a);
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::NonFinite { arg })
    }
}

/// Rotation angle in `[0, π]` of a unit quaternion: `2 atan2(|v|, |w|)` (accurate for
/// small and for near-π angles, unlike `2 acos(w)`).
#[inline(always)]
pub fn quat_angle<T: Real>(q: [T; 4]) -> T {
    let v = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
    T::lit(2.0) * v.atan2(q[3].abs())
}

/// Modified Rodrigues parameters to unit quaternions, by [`mrp::mrp_to_quat`].
///
/// # Examples
/// ```
/// use armillary_core::batch::rotation::{mrp_to_quat, quat_to_mrp};
/// let mut q = [0.0_f64; 4];
/// mrp_to_quat(&[0.0, 0.0, 1.0], &mut q).unwrap(); // tan(θ/4) = 1: 180° about z
/// assert!((q[2] - 1.0).abs() < 1e-15 && q[3].abs() < 1e-15);
/// let mut p = [0.0_f64; 3];
/// quat_to_mrp(&q, &mut p).unwrap();
/// assert!((p[2] - 1.0).abs() < 1e-15);
/// ```
pub fn mrp_to_quat<T: Real>(p: &[T], out: &mut [T]) -> BatchResult {
    map1(p, "mrp", out, move |a: [T; 3]| Ok(mrp::mrp_to_quat(a)))
}

/// Unit quaternions to modified Rodrigues parameters (`|p| ≤ 1`), by [`mrp::quat_to_mrp`].
pub fn quat_to_mrp<T: Real>(q: &[T], out: &mut [T]) -> BatchResult {
    map1(q, "q", out, move |a: [T; 4]| Ok(mrp::quat_to_mrp(a)))
}

/// The former name of [`mrp_to_quat`] (docs/conventions.md, "Names").
#[deprecated(note = "use `mrp_to_quat` (conversions are named `a_to_b`)")]
pub fn quat_from_mrp<T: Real>(p: &[T], out: &mut [T]) -> BatchResult {
    mrp_to_quat(p, out)
}

/// The former name of [`quat_to_mrp`] (docs/conventions.md, "Names").
#[deprecated(note = "use `quat_to_mrp` (conversions are named `a_to_b`)")]
pub fn quat_as_mrp<T: Real>(q: &[T], out: &mut [T]) -> BatchResult {
    quat_to_mrp(q, out)
}

/// Batch [`quat_angle`] (one number per row).
pub fn quat_magnitude<T: Real>(q: &[T], out: &mut [T]) -> BatchResult {
    map1(q, "q", out, move |a: [T; 4]| Ok([quat_angle(a)]))
}

/// Canonical representatives (`w ≥ 0`, ties by x, y, z), by [`Quat::canonical`].
pub fn quat_canonical<T: Real>(q: &[T], out: &mut [T]) -> BatchResult {
    map1(q, "q", out, move |a: [T; 4]| {
        Ok(q4(a).canonical().to_array())
    })
}

/// Angles (or a rotation vector) given in degrees when `degrees`, in radians.
#[inline(always)]
fn radians<T: Real, const K: usize>(a: [T; K], degrees: bool) -> [T; K] {
    if degrees {
        a.map(deg_to_rad)
    } else {
        a
    }
}

/// Radians as degrees when `degrees`.
#[inline(always)]
fn degrees_if<T: Real, const K: usize>(a: [T; K], degrees: bool) -> [T; K] {
    if degrees {
        a.map(rad_to_deg)
    } else {
        a
    }
}

/// The row function of [`quat_to_matrix`].
struct QuatToMatrix;

impl<T: Real> RowKernel<[T; 4], T, 9> for QuatToMatrix {
    #[inline(always)]
    fn fast(&self, a: [T; 4]) -> ([T; 9], bool) {
        let (m, valid) = q4(a).to_rotation_mat3_reduced();
        (mat3_to_row(&m), valid)
    }
    #[inline(always)]
    fn slow(&self, a: [T; 4]) -> crate::Result<[T; 9]> {
        let q = q4(a);
        checked_quat(q, q.to_rotation_mat3().map(|m| mat3_to_row(&m)))
    }
}

/// The checked result of a function of the quaternion `q` that has none (`None`) for the
/// zero or a non-finite quaternion: `NonFinite` (the NaN row) or `ZeroLength` for `q`.
#[inline(always)]
pub(super) fn checked_quat<T: Real, const N: usize>(
    q: Quat<T>,
    r: Option<[T; N]>,
) -> crate::Result<[T; N]> {
    match r {
        Some(r) => Ok(r),
        None if !q.is_finite() => Err(Error::NonFinite { arg: "q" }),
        None => Err(Error::ZeroLength { arg: "q" }),
    }
}

/// The row function of [`quat_normalize`]: the in-range formula of [`Quat::try_normalize`]
/// without its branch; extreme magnitudes (rescaled), zero and non-finite rows take the
/// checked path.
struct QuatNormalize;

impl<T: Real> RowKernel<[T; 4], T, 4> for QuatNormalize {
    #[inline(always)]
    fn fast(&self, a: [T; 4]) -> ([T; 4], bool) {
        let q = q4(a);
        let n2 = q.norm_squared();
        let r = q * (T::one() / n2.sqrt());
        (r.to_array(), crate::linalg::squares_in_range(n2))
    }
    #[inline(always)]
    fn slow(&self, a: [T; 4]) -> crate::Result<[T; 4]> {
        let q = q4(a);
        checked_quat(q, q.try_normalize().map(Quat::to_array))
    }
    // f32 rows of 4 are read through `stage.rs` (and so stored by `transpose.rs`): LLVM's
    // de-interleaving shuffles cost what the 8 lanes save.
    const STAGED_INPUT: bool = core::mem::size_of::<T>() == 4;
}

/// The row function of [`quat_inverse`], as [`QuatNormalize`] for [`Quat::try_inverse`].
struct QuatInverse;

impl<T: Real> RowKernel<[T; 4], T, 4> for QuatInverse {
    #[inline(always)]
    fn fast(&self, a: [T; 4]) -> ([T; 4], bool) {
        let q = q4(a);
        let n2 = q.norm_squared();
        let r = q.conjugate() * (T::one() / n2);
        (r.to_array(), crate::linalg::squares_in_range(n2))
    }
    #[inline(always)]
    fn slow(&self, a: [T; 4]) -> crate::Result<[T; 4]> {
        let q = q4(a);
        checked_quat(q, q.try_inverse().map(Quat::to_array))
    }
    // f32 rows of 4 are read through `stage.rs` (and so stored by `transpose.rs`): LLVM's
    // de-interleaving shuffles cost what the 8 lanes save.
    const STAGED_INPUT: bool = core::mem::size_of::<T>() == 4;
}

/// The row function of [`matrix_to_quat`]: with `CHECK`, the check as [`Mat3::is_rotation`]
/// within `tol` (no error text built in the loop), the errors by
/// [`axis_angle::mat3_to_quat`]; without, no check.
struct MatrixToQuat<T, const CHECK: bool> {
    tol: T,
}

impl<T: Real, const CHECK: bool> RowKernel<[T; 9], T, 4> for MatrixToQuat<T, CHECK> {
    #[inline(always)]
    fn fast(&self, a: [T; 9]) -> ([T; 4], bool) {
        let m = mat3_from_row(a);
        let valid = !CHECK || m.is_rotation(self.tol);
        (Quat::from_mat3(&m).to_array(), valid)
    }
    #[inline(always)]
    fn slow(&self, a: [T; 9]) -> crate::Result<[T; 4]> {
        let m = mat3_from_row(a);
        Ok(if CHECK {
            axis_angle::mat3_to_quat(&m, "m", self.tol)?
        } else {
            Quat::from_mat3(&m)
        }
        .to_array())
    }
    // Rows of 9 are read through `stage.rs`: LLVM does not vectorise a loop reading them
    // row by row.
    const STAGED_INPUT: bool = true;
}

/// The row function of [`euler_to_quat`] for the sequences whose first two axes (of the
/// product, [`euler::EulerQuatPlan`]) are `I`, `J`, proper Euler when `P`.
struct EulerToQuat<const I: usize, const J: usize, const P: bool> {
    seq: EulerSequence,
    degrees: bool,
}

impl<T: Real, const I: usize, const J: usize, const P: bool> RowKernel<[T; 3], T, 4>
    for EulerToQuat<I, J, P>
{
    #[inline(always)]
    fn fast(&self, a: [T; 3]) -> ([T; 4], bool) {
        let plan = euler::EulerQuatPlan::of_axes(I, J, P, self.seq.intrinsic);
        let (q, valid) = euler::euler_to_quat_planned(radians(a, self.degrees), plan);
        (q.to_array(), valid)
    }
    #[inline(always)]
    fn slow(&self, a: [T; 3]) -> crate::Result<[T; 4]> {
        euler::euler_to_quat(radians(a, self.degrees), self.seq).map(Quat::to_array)
    }
    // f32 rows are read through `stage.rs` (and stored by `transpose.rs`); f64 rows of 3
    // measured slower that way (at 10³ rows 13.6 → 14.1 ns, f32 6.8 → 6.5).
    const STAGED_INPUT: bool = core::mem::size_of::<T>() == 4;
}

/// The row function of [`quat_to_euler`]: [`euler::EulerPlan::decompose_scaled`] for the
/// rows [`euler::EulerPlan::scaled`] accepts, [`euler::EulerPlan::decompose`] for the others.
struct QuatToEuler {
    plan: euler::EulerPlan,
    degrees: bool,
}

impl<T: Real> RowKernel<[T; 4], T, 3> for QuatToEuler {
    #[inline(always)]
    fn fast(&self, a: [T; 4]) -> ([T; 3], bool) {
        let angles = self.plan.decompose_scaled(q4(a)).angles;
        (
            degrees_if(angles, self.degrees),
            euler::EulerPlan::scaled(q4(a)),
        )
    }
    #[inline(always)]
    fn slow(&self, a: [T; 4]) -> crate::Result<[T; 3]> {
        Ok(degrees_if(self.plan.decompose(q4(a))?.angles, self.degrees))
    }
}

/// The row function of [`quat_to_rotvec`].
struct QuatToRotvec {
    degrees: bool,
}

impl<T: Real> RowKernel<[T; 4], T, 3> for QuatToRotvec {
    #[inline(always)]
    fn fast(&self, a: [T; 4]) -> ([T; 3], bool) {
        let (v, valid) = axis_angle::quat_to_rotvec_reduced(q4(a));
        (degrees_if(v.to_array(), self.degrees), valid)
    }
    #[inline(always)]
    fn slow(&self, a: [T; 4]) -> crate::Result<[T; 3]> {
        Ok(degrees_if(
            axis_angle::quat_to_rotvec(q4(a))?.to_array(),
            self.degrees,
        ))
    }
}

/// The row function of [`rotvec_to_quat`].
struct RotvecToQuat {
    degrees: bool,
}

impl<T: Real> RowKernel<[T; 3], T, 4> for RotvecToQuat {
    #[inline(always)]
    fn fast(&self, a: [T; 3]) -> ([T; 4], bool) {
        let a = radians(a, self.degrees);
        let (q, valid) = axis_angle::rotvec_to_quat_reduced(v3(a));
        (q.to_array(), valid)
    }
    #[inline(always)]
    fn slow(&self, a: [T; 3]) -> crate::Result<[T; 4]> {
        let a = radians(a, self.degrees);
        Ok(axis_angle::rotvec_to_quat(v3(a))?.to_array())
    }
}

/// Batch [`fit::nearest_rotation_quat`]: `m` rows of 9 (each matrix row by row), `out` rows of
/// 4. A row with a non-finite matrix gives NaN; the lowest row with a determinant ≤ 0
/// stops the kernel with its index.
///
/// # Examples
/// ```
/// use armillary_core::batch::rotation::matrix_to_quat_orthogonalized;
/// let m = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, /**/ 1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0_f64];
/// let mut out = [0.0; 8];
/// assert_eq!(matrix_to_quat_orthogonalized(&m, &mut out).unwrap_err().index, Some(1));
/// ```
pub fn matrix_to_quat_orthogonalized<T: Real>(m: &[T], out: &mut [T]) -> BatchResult {
    map1(m, "matrix", out, |a: [T; 9]| {
        Ok(fit::nearest_rotation_quat(&mat3_from_row(a))?.to_array())
    })
}

/// Batch [`davenport::davenport_angles`]: `q` rows of 4, `axes` rows of 9 (`n1, n2, n3`; one row or
/// one per quaternion), `out` rows of 4: the three angles and 1 where the rotation is at
/// the gimbal lock (0 elsewhere).
pub fn quat_to_davenport<T: Real>(
    q: &[T],
    axes: &[T],
    extrinsic: bool,
    out: &mut [T],
) -> BatchResult {
    let n = out.len() / 4;
    check_rows(q, 4, n, "q")?;
    check_rows(axes, 9, n, "axes")?;
    for_each_row::<T, 4, _>(out, |i| {
        let ax = row::<T, 9>(axes, i);
        let (a, lock) = davenport::davenport_angles(
            row(q, i),
            [ax[0], ax[1], ax[2]],
            [ax[3], ax[4], ax[5]],
            [ax[6], ax[7], ax[8]],
            extrinsic,
        );
        Ok([a[0], a[1], a[2], if lock { T::one() } else { T::zero() }])
    })
}

/// Per-rotation gimbal diagnostics in `seq` (rows of 2: the margin, i.e. the distance of
/// the middle angle from the nearest singular value, in radians or degrees, and 1 where
/// the margin is ≤ `tol` (radians), else 0), by [`euler::gimbal_lock`]: the numbers of the
/// scalar diagnostic. Quaternions are normalised first; a zero one is an error.
///
/// # Examples
/// ```
/// use armillary_core::batch::rotation::gimbal_margin;
/// use armillary_core::rotation::euler::EulerSequence;
/// let seq = EulerSequence::parse("XYZ").unwrap();
/// let h = 0.5_f64.sqrt();
/// let mut out = [0.0; 4];
/// // the identity (90° from the lock), and 90° about y (at the lock)
/// gimbal_margin(&[0.0, 0.0, 0.0, 1.0, 0.0, h, 0.0, h], seq, 1e-6, false, &mut out).unwrap();
/// assert!((out[0] - core::f64::consts::FRAC_PI_2).abs() < 1e-15 && out[1] == 0.0);
/// assert!(out[2] < 1e-7 && out[3] == 1.0);
/// ```
pub fn gimbal_margin<T: Real>(
    q: &[T],
    seq: EulerSequence,
    tol: T,
    degrees: bool,
    out: &mut [T],
) -> BatchResult {
    map1(q, "q", out, move |a: [T; 4]| {
        let q = q4(a)
            .try_normalize()
            .ok_or(Error::ZeroLength { arg: "q" })?;
        let g = euler::gimbal_lock(q, seq, tol)?;
        let margin = if degrees {
            rad_to_deg(g.margin)
        } else {
            g.margin
        };
        Ok([margin, if g.locked { T::one() } else { T::zero() }])
    })
}

/// Sign continuity of quaternion sequences: `q` holds `len` steps of `m = q.len() / (4 len)`
/// sequences (step-major: step `i` of sequence `j` is row `i m + j`); each row is negated
/// where its dot product with the previous step's (already continued) row is negative, so
/// that consecutive rows lie on the same hemisphere (the same rotations, the shortest
/// interpolation paths). The first step is kept as it is.
///
/// # Examples
/// ```
/// use armillary_core::batch::rotation::quat_unflip;
/// let q = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.1, -1.0, 0.0, 0.0, -0.2, 1.0_f64];
/// let mut out = [0.0; 12];
/// quat_unflip(&q, 3, &mut out).unwrap();
/// assert_eq!(out[4..8], [-0.0, -0.0, -0.1, 1.0]);
/// assert_eq!(out[8..], [0.0, 0.0, -0.2, 1.0]);
/// ```
pub fn quat_unflip<T: Real>(q: &[T], len: usize, out: &mut [T]) -> BatchResult {
    if len == 0 || q.len() != out.len() || !q.len().is_multiple_of(4 * len) {
        return Err(super::BatchError {
            index: None,
            error: Error::Invalid {
                arg: "q",
                detail: format!("{} numbers are not {len} steps of quaternions", q.len()),
            },
        });
    }
    let m = q.len() / (4 * len);
    let w = 4 * m;
    out[..w].copy_from_slice(&q[..w]);
    for i in 1..len {
        let (done, rest) = out.split_at_mut(i * w);
        let prev = &done[(i - 1) * w..];
        let cur = &mut rest[..w];
        let src = &q[i * w..(i + 1) * w];
        for ((p, c), s) in prev
            .chunks_exact(4)
            .zip(cur.chunks_exact_mut(4))
            .zip(src.chunks_exact(4))
        {
            let d = p[0] * s[0] + p[1] * s[1] + p[2] * s[2] + p[3] * s[3];
            let sign = if d < T::zero() { -T::one() } else { T::one() };
            for k in 0..4 {
                c[k] = sign * s[k];
            }
        }
    }
    Ok(())
}

/// Angular velocities and accelerations of `m = q.len() / (4 len)` sequences sampled at
/// the `len` `times` (step-major, as [`quat_unflip`]): rows of 6 `(ω, α)` in `out`, world
/// frame or (`body`) the body's, by [`crate::rotation::velocity`]'s row function, in
/// parallel over the samples. A quaternion with NaN or ±∞ gives NaN in the rows that use
/// it; a zero one is an error naming its row.
///
/// # Examples
/// ```
/// use armillary_core::batch::rotation::angular_velocity;
/// let h = 0.05_f64.sin(); // two sequences: still, and 1 rad/s about x
/// let q = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, h, 0.0, 0.0, 0.05_f64.cos()];
/// let mut out = [0.0; 24];
/// angular_velocity(&[0.0, 0.1], &q, false, &mut out).unwrap();
/// assert_eq!(out[..6], [0.0; 6]);
/// assert!((out[6] - 1.0).abs() < 1e-14 && (out[18] - 1.0).abs() < 1e-14);
/// ```
pub fn angular_velocity<T: Real>(times: &[T], q: &[T], body: bool, out: &mut [T]) -> BatchResult {
    super::velocity::angular_velocity(times, q, body, out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_equal_scalar_functions_bit_for_bit() {
        let seq: EulerSequence = "ZXZ".parse().unwrap();
        let angles = [0.3, -1.2, 2.0, 1.0, 0.5, -0.25_f64];
        let mut q = [0.0; 8];
        euler_to_quat(&angles, seq, false, &mut q).unwrap();
        for i in 0..2 {
            let a = [angles[3 * i], angles[3 * i + 1], angles[3 * i + 2]];
            let s = euler::euler_to_quat(a, seq).unwrap().to_array();
            assert_eq!(&q[4 * i..4 * i + 4], &s);
        }
        let mut m = [0.0; 18];
        quat_to_matrix(&q, &mut m).unwrap();
        let mut back = [0.0; 8];
        matrix_to_quat(&m, Some(1e-9), &mut back).unwrap();
        for i in 0..2 {
            let d = q4(row::<f64, 4>(&q, i)).dot(q4(row::<f64, 4>(&back, i)));
            assert!((d.abs() - 1.0).abs() < 1e-15);
        }
    }

    #[test]
    fn one_rotation_equals_the_rotation_repeated_bit_for_bit() {
        // The one-quaternion path (its matrix once, the one-matrix loop) against the per-row
        // path: at the 64-row block boundaries, the tails and no rows at all.
        let q = [0.1, -0.7, 0.3, 0.6_f64];
        for n in [0, 1, 2, 7, 63, 64, 65, 127, 128, 129, 200] {
            let v: Vec<f64> = (0..3 * n).map(|i| (i as f64 * 0.37).sin() * 3.0).collect();
            let reps: Vec<f64> = (0..n).flat_map(|_| q).collect();
            let (mut one, mut each) = (vec![0.0; 3 * n], vec![0.0; 3 * n]);
            quat_rotate(&q, &v, &mut one).unwrap();
            quat_rotate(&reps, &v, &mut each).unwrap();
            assert_eq!(one, each, "n = {n}");
            for i in 0..n {
                let s = q4(q).rotate(v3(row::<f64, 3>(&v, i))).to_array();
                assert_eq!(&one[3 * i..3 * i + 3], &s);
            }
        }
        // f32, a NaN vector row, a NaN quaternion (every row NaN), a wrong length
        let v: Vec<f32> = (0..3 * 70).map(|i| i as f32 * 0.25 - 20.0).collect();
        let mut v = v;
        v[3 * 64 + 1] = f32::NAN;
        let q32 = [0.5_f32, 0.5, -0.5, 0.5];
        let reps: Vec<f32> = (0..70).flat_map(|_| q32).collect();
        let (mut one, mut each) = (vec![0.0; 210], vec![0.0; 210]);
        quat_rotate(&q32, &v, &mut one).unwrap();
        quat_rotate(&reps, &v, &mut each).unwrap();
        assert!(one
            .iter()
            .zip(&each)
            .all(|(a, b)| a == b || (a.is_nan() && b.is_nan())));
        assert!(one[192..195].iter().all(|x| x.is_nan()) && one[195].is_finite());
        quat_rotate(&[f32::NAN, 0.0, 0.0, 1.0], &v, &mut one).unwrap();
        assert!(one.iter().all(|x| x.is_nan()));
        let e = quat_rotate(&q32, &v[..208], &mut one).unwrap_err();
        assert_eq!(e.index, None);
        assert!(e.to_string().contains('v'));
    }

    #[test]
    fn staged_matrix_rows_equal_the_scalar_function_bit_for_bit() {
        // Rows of 9 are read through staged columns (`stage.rs`): at the block boundaries,
        // the tails, NaN rows, f32, checked and unchecked, and an error naming its row.
        fn check<T: Real>(n: usize) {
            let mut m = vec![T::zero(); 9 * n];
            for i in 0..n {
                let t = i as f64;
                let q = Quat::new(
                    T::lit((t * 0.37).sin()),
                    T::lit((t * 1.1).cos()),
                    T::lit((t * 0.71).sin() * 2.0),
                    T::lit((t * 0.13).cos() - 0.5),
                );
                let r = mat3_to_row(&q.try_normalize().unwrap().to_mat3());
                m[9 * i..9 * i + 9].copy_from_slice(&r);
            }
            for bad in [0, 63, 64, n - 1] {
                if bad < n && n > 1 {
                    m[9 * bad + 4] = T::nan();
                }
            }
            let mut out = vec![T::zero(); 4 * n];
            matrix_to_quat(&m, None, &mut out).unwrap();
            let same = |a: T, b: T| a == b || (a.is_nan() && b.is_nan());
            for i in 0..n {
                let s = Quat::from_mat3(&mat3_from_row(row::<T, 9>(&m, i))).to_array();
                let got = &out[4 * i..4 * i + 4];
                assert!(
                    got.iter().zip(&s).all(|(a, b)| same(*a, *b)),
                    "n = {n}, row {i}"
                );
            }
            // checked: the same rows (NaN rows stay NaN rows), then a matrix that is no
            // rotation is an error naming its row
            let mut checked = vec![T::zero(); 4 * n];
            matrix_to_quat(&m, Some(T::lit(1e-5)), &mut checked).unwrap();
            assert!(
                out.iter().zip(&checked).all(|(a, b)| same(*a, *b)),
                "n = {n}"
            );
            let at = if n >= 127 { 65 } else { 1.min(n - 1) }; // not a NaN row
            m[9 * at] = T::lit(1.5);
            let e = matrix_to_quat(&m, Some(T::lit(1e-5)), &mut checked).unwrap_err();
            assert_eq!(e.index, Some(at), "n = {n}");
        }
        for n in [1, 3, 7, 63, 64, 65, 127, 128, 129, 1000] {
            check::<f64>(n);
            check::<f32>(n);
        }
    }

    #[test]
    fn errors_name_the_row() {
        let q = [
            0.0,
            0.0,
            0.0,
            1.0,
            0.0,
            0.0,
            0.0,
            0.0,
            f64::NAN,
            0.0,
            0.0,
            1.0,
        ];
        let mut out = [0.0; 9];
        let e = quat_to_euler(&q, "xyz".parse().unwrap(), false, &mut out).unwrap_err();
        assert_eq!(e.index, Some(1));
        assert_eq!(e.error, Error::ZeroLength { arg: "q" });
        let mut out3 = [0.0; 3];
        quat_to_euler(&q[8..], "xyz".parse().unwrap(), false, &mut out3).unwrap();
        assert!(out3.iter().all(|x| x.is_nan()));
        let reflection = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0];
        let mut o = [0.0; 4];
        let e = matrix_to_quat(&reflection, Some(1e-6), &mut o).unwrap_err();
        assert!(matches!(e.error, Error::NotRotation { arg: "m", .. }));
    }

    use super::super::row;

    #[test]
    #[allow(deprecated)]
    fn deprecated_names_are_the_new_functions() {
        let (p, e) = ([0.1, -0.2, 0.3_f64, 0.0, 0.5, -1.0], [0.1, 0.2, 0.3_f64]);
        let (mut a, mut b) = ([0.0; 8], [0.0; 8]);
        mrp_to_quat(&p, &mut a).unwrap();
        quat_from_mrp(&p, &mut b).unwrap();
        assert_eq!(a, b);
        let (mut c, mut d) = ([0.0; 6], [0.0; 6]);
        quat_to_mrp(&a, &mut c).unwrap();
        quat_as_mrp(&a, &mut d).unwrap();
        assert_eq!(c, d);
        let seq: EulerSequence = "ZXY".parse().unwrap();
        let (mut f, mut g) = ([0.0; 4], [0.0; 4]);
        euler_to_quat(&e, seq, false, &mut f).unwrap();
        quat_from_euler(&e, seq, false, &mut g).unwrap();
        assert_eq!(f, g);
    }

    #[test]
    fn mrp_magnitude_canonical() {
        let q = axis_angle::rotvec_to_quat(Vec3::new(0.3, -0.2, 0.9_f64))
            .unwrap()
            .to_array();
        let (mut p, mut back) = ([0.0; 3], [0.0; 4]);
        quat_to_mrp(&q, &mut p).unwrap();
        mrp_to_quat(&p, &mut back).unwrap();
        assert!(q.iter().zip(back).all(|(a, b)| (a - b).abs() < 1e-15));
        let neg = q.map(|c| -c);
        let mut pn = [0.0; 3];
        quat_to_mrp(&neg, &mut pn).unwrap();
        assert_eq!(pn, p);
        let angle = (0.3_f64 * 0.3 + 0.2 * 0.2 + 0.9 * 0.9).sqrt();
        assert!((quat_angle(neg) - angle).abs() < 1e-15);
        let mut c = [0.0; 4];
        quat_canonical(&[0.0, -1.0, 0.0, -0.0], &mut c).unwrap();
        assert_eq!(c, [0.0, 1.0, 0.0, 0.0]);
    }

    #[test]
    fn f32_is_computed_in_f32() {
        let mut q = [0.0_f32; 4];
        unity_euler_to_quat(&[30.0, 60.0, 45.0], &mut q).unwrap();
        let s = unity::quaternion::euler(Vec3::new(30.0_f32, 60.0, 45.0)).to_array();
        assert_eq!(q, s);
    }

    #[test]
    fn orthogonalized_matrices_give_nan_rows_for_non_finite_input() {
        let mut m = [0.0; 9];
        m[4] = f64::NAN;
        let mut out = [0.0; 4];
        matrix_to_quat_orthogonalized(&m, &mut out).unwrap();
        assert!(out.iter().all(|x| x.is_nan()));
    }
}
