//! Davenport angles: a rotation as three turns about arbitrary unit axes (consecutive
//! ones orthogonal), the generalisation of Euler angles scipy's `as_davenport` computes.

use crate::{Quat, Real, Vec3};

/// Python's (and NumPy's) floored `x % m` for `m > 0`.
#[inline(always)]
fn floored_mod<T: Real>(x: T, m: T) -> T {
    let r = x % m;
    if r != T::zero() && r < T::zero() {
        r + m
    } else if r == T::zero() {
        T::zero()
    } else {
        r
    }
}

/// Davenport angles of a unit quaternion about three unit axes (consecutive ones
/// orthogonal), extrinsic or intrinsic, by scipy's algorithm (Shuster & Markley 2006,
/// "Generalization of the Euler angles", as modified in scipy's `as_davenport`, the same
/// branch choices, ranges and the 1e-7 rad gimbal-lock rule: the third angle is 0 at the
/// lock). Returns the angles and whether the rotation is at the lock.
///
/// # Examples
/// ```
/// use armillary_core::rotation::davenport::davenport_angles;
/// let h = 0.5_f64.sqrt();
/// let (e1, e2, e3) = ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
/// let (a, lock) = davenport_angles([0.0, 0.0, h, h], e1, e2, e3, true);
/// assert!((a[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-15 && a[1].abs() < 1e-15 && !lock);
/// ```
pub fn davenport_angles<T: Real>(
    q: [T; 4],
    n1: [T; 3],
    n2: [T; 3],
    n3: [T; 3],
    extrinsic: bool,
) -> ([T; 3], bool) {
    let (n1, n3) = if extrinsic { (n1, n3) } else { (n3, n1) };
    let (n1, mut n2, n3) = (
        Vec3::from_array(n1),
        Vec3::from_array(n2),
        Vec3::from_array(n3),
    );
    let mut nc = n1.cross(n2);
    let mut lamb = n3.dot(nc).atan2(n3.dot(n1));
    let flip = lamb < T::zero();
    if flip {
        n2 = -n2;
        lamb = -lamb;
        nc = -nc;
    }
    let half = T::lit(0.5);
    let (s, c) = crate::trig::sin_cos(lamb * half);
    let ql = Quat::from_vs(n2 * s, c);
    let qt = ql * Quat::from_array(q);
    let v = qt.vector();
    let (a, b, c, d) = (qt.w, v.dot(n1), v.dot(n2), v.dot(nc));
    let two = T::lit(2.0);
    let pi = T::PI();
    let eps = T::lit(1e-7);
    let half_sum = b.atan2(a);
    let half_diff = d.atan2(c);
    let mut ang = [T::zero(); 3];
    ang[1] = two * c.hypot(d).atan2(a.hypot(b));
    let (first, third) = if extrinsic { (0, 2) } else { (2, 0) };
    let case1 = ang[1].abs() <= eps;
    let case2 = (ang[1] - pi).abs() <= eps;
    let lock = case1 || case2;
    ang[0] = if case1 {
        two * half_sum
    } else {
        two * half_diff * if extrinsic { -T::one() } else { T::one() }
    };
    if !lock {
        ang[first] = half_sum - half_diff;
        ang[third] = half_sum + half_diff;
    }
    ang[1] -= lamb;
    let ang = ang.map(|x| floored_mod(x + pi, two * pi) - pi);
    let mut ang = ang;
    if flip {
        ang[1] = -ang[1];
    }
    (ang, lock)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn davenport_equals_euler_for_coordinate_axes() {
        use crate::rotation::euler;
        let q = Quat::new(0.2, -0.3, 0.5, 0.8_f64).try_normalize().unwrap();
        let (ex, ey, ez) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
        let (a, lock) = davenport_angles(q.to_array(), ez, ex, ey, true);
        let e = euler::quat_to_euler(q, "zxy".parse().unwrap()).unwrap();
        assert!(!lock);
        assert!(a.iter().zip(e).all(|(x, y)| (x - y).abs() < 1e-14));
        let (a, _) = davenport_angles(q.to_array(), ex, ey, ex, false);
        let e = euler::quat_to_euler(q, "XYX".parse().unwrap()).unwrap();
        assert!(a.iter().zip(e).all(|(x, y)| (x - y).abs() < 1e-14));
    }
}
