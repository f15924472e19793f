//! Modified Rodrigues parameters (MRP): `p = â tan(θ/4)`, a rotation in three numbers with
//! its only singularity at θ = 2π (Shuster 1993, "A survey of attitude representations",
//! §6). Element conversions on plain arrays; the slice kernels of the same names are in
//! [`crate::batch::rotation`].

use crate::Real;

/// Quaternion of the modified Rodrigues parameters `p = â tan(θ/4)`:
/// `q = (2 p, 1 − |p|²) / (1 + |p|²)` (Shuster 1993, eq. 253; scipy's `from_mrp`). Unit for
/// every finite `p`.
///
/// # Examples
/// ```
/// use armillary_core::rotation::mrp::{mrp_to_quat, quat_to_mrp};
/// let q = mrp_to_quat([0.0, 0.0, 1.0_f64]); // tan(θ/4) = 1: 180° about z
/// assert!((q[2] - 1.0).abs() < 1e-15 && q[3].abs() < 1e-15);
/// assert!((quat_to_mrp(q)[2] - 1.0).abs() < 1e-15);
/// ```
#[inline(always)]
pub fn mrp_to_quat<T: Real>(p: [T; 3]) -> [T; 4] {
    let two = T::lit(2.0);
    let s = p[0] * p[0] + p[1] * p[1] + p[2] * p[2] + T::one();
    [
        two * p[0] / s,
        two * p[1] / s,
        two * p[2] / s,
        (two - s) / s,
    ]
}

/// Modified Rodrigues parameters of a unit quaternion, of the representative with `w ≥ 0`
/// (so `|p| ≤ 1`, θ ≤ π): `p = s v / (1 + s w)` with `s = sign(w)` (`s = 1` at `w = 0`),
/// as scipy's `as_mrp`.
#[inline(always)]
pub fn quat_to_mrp<T: Real>(q: [T; 4]) -> [T; 3] {
    let s = if q[3] < T::zero() {
        -T::one()
    } else {
        T::one()
    };
    let d = T::one() + s * q[3];
    [s * q[0] / d, s * q[1] / d, s * q[2] / d]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_sign_invariance() {
        let q = crate::rotation::axis_angle::rotvec_to_quat(crate::Vec3::new(0.3, -0.2, 0.9_f64))
            .unwrap()
            .to_array();
        let back = mrp_to_quat(quat_to_mrp(q));
        assert!(q.iter().zip(back).all(|(a, b)| (a - b).abs() < 1e-15));
        assert_eq!(quat_to_mrp(q.map(|c| -c)), quat_to_mrp(q));
    }
}
