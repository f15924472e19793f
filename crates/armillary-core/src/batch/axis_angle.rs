//! Batch axis/angle conversions: rows `(ax, ay, az, angle)`.

use super::{map1, BatchResult};
use crate::rotation::axis_angle;
use crate::{deg_to_rad, rad_to_deg, Quat, Real, Vec3};

/// Unit axis and angle in `[0, π]` (degrees when `degrees`) of non-zero quaternions, as
/// rows `(ax, ay, az, angle)`, by [`axis_angle::quat_to_axis_angle`] (identity: axis
/// (1, 0, 0), angle 0).
///
/// # Examples
/// ```
/// use armillary_core::batch::axis_angle::quat_to_axis_angle;
/// let s = 0.5_f64.sqrt();
/// let mut out = [0.0; 4];
/// quat_to_axis_angle(&[0.0, s, 0.0, s], true, &mut out).unwrap();
/// assert!((out[1] - 1.0).abs() < 1e-15 && (out[3] - 90.0).abs() < 1e-12);
/// ```
pub fn quat_to_axis_angle<T: Real>(q: &[T], degrees: bool, out: &mut [T]) -> BatchResult {
    map1(q, "q", out, move |a: [T; 4]| {
        let (axis, angle) = axis_angle::quat_to_axis_angle(Quat::from_array(a))?;
        let angle = if degrees { rad_to_deg(angle) } else { angle };
        Ok([axis.x, axis.y, axis.z, angle])
    })
}

/// Unit quaternions of rows `(ax, ay, az, angle)` (angle in degrees when `degrees`; the
/// axis is normalised, a zero axis is an error), by [`axis_angle::axis_angle_to_quat`].
///
/// # Examples
/// ```
/// use armillary_core::batch::axis_angle::axis_angle_to_quat;
/// let mut out = [0.0; 4];
/// axis_angle_to_quat(&[0.0, 2.0, 0.0, 90.0_f64], true, &mut out).unwrap();
/// assert!((out[1] - 0.5_f64.sqrt()).abs() < 1e-15);
/// ```
pub fn axis_angle_to_quat<T: Real>(aa: &[T], degrees: bool, out: &mut [T]) -> BatchResult {
    map1(aa, "axis_angle", out, move |a: [T; 4]| {
        let angle = if degrees { deg_to_rad(a[3]) } else { a[3] };
        Ok(axis_angle::axis_angle_to_quat(Vec3::new(a[0], a[1], a[2]), angle)?.to_array())
    })
}
