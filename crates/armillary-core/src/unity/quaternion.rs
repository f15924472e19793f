//! Unity's `Quaternion` functions (docs/unity-semantics.md §2), in degrees.

use crate::trig::sin;
use crate::{clamp, deg_to_rad, rad_to_deg, Mat3, Quat, Real, Vec3};

/// `Quaternion.kEpsilon` (docs/unity-semantics.md §0.3): the tolerance of `==`.
pub const K_EPSILON: f64 = 1e-6;

/// `Quaternion.Euler(x, y, z)` (docs/unity-semantics.md §2.9): rotate `z` degrees about Z, then `x`
/// about X, then `y` about Y, all about the fixed axes: `q = qy ⊗ qx ⊗ qz`, `R = Ry·Rx·Rz`. No
/// wrapping.
///
/// # Examples
/// ```
/// use armillary_core::{unity::quaternion::euler, Vec3};
/// let q = euler(Vec3::new(30.0_f64, 60.0, 45.0));
/// assert!((q.x - 0.391904).abs() < 1e-6 && (q.w - 0.822363).abs() < 1e-6);
/// ```
pub fn euler<T: Real>(deg: Vec3<T>) -> Quat<T> {
    let h = T::lit(0.5);
    let (sx, cx) = crate::trig::sin_cos(deg_to_rad(deg.x) * h);
    let (sy, cy) = crate::trig::sin_cos(deg_to_rad(deg.y) * h);
    let (sz, cz) = crate::trig::sin_cos(deg_to_rad(deg.z) * h);
    Quat::new(
        sx * cy * cz + cx * sy * sz,
        cx * sy * cz - sx * cy * sz,
        cx * cy * sz - sx * sy * cz,
        cx * cy * cz + sx * sy * sz,
    )
}

/// The raw ZXY extraction behind `eulerAngles`, in radians, before `make_positive`
/// (docs/unity-semantics.md §2.10): `x = asin(−m12)`, `y = atan2(m02, m22)`, `z = atan2(m10, m11)`.
///
/// `x` is computed as `atan2(−m12, hypot(m02, m22))`, which is accurate near ±90° where
/// `asin` is not. At gimbal lock (`hypot(m02, m22)` below `1e-12` relative to the norm) only
/// `y ∓ z` is determined; following the model of that section, `z = 0` and `y` takes the
/// remainder.
/// The input need not be unit: the matrix elements are divided by `|q|²`.
pub fn to_euler_zxy_rad<T: Real>(q: Quat<T>) -> Vec3<T> {
    let n2 = q.norm_squared();
    let s = if n2 > T::zero() {
        T::lit(2.0) / n2
    } else {
        T::lit(2.0)
    };
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    let m12 = s * (y * z - w * x);
    let m02 = s * (x * z + w * y);
    let m22 = T::one() - s * (x * x + y * y);
    let m10 = s * (x * y + w * z);
    let m11 = T::one() - s * (x * x + z * z);
    let cos_x = m02.hypot(m22);
    let ax = (-m12).atan2(cos_x);
    if cos_x < T::lit(1e-12) {
        let m01 = s * (x * y - w * z);
        let m00 = T::one() - s * (y * y + z * z);
        let ay = if -m12 > T::zero() {
            m01.atan2(m00)
        } else {
            (-m01).atan2(m00)
        };
        return Vec3::new(ax, ay, T::zero());
    }
    Vec3::new(ax, m02.atan2(m22), m10.atan2(m11))
}

/// `Internal_MakePositive` (docs/unity-semantics.md §2.10), per component in degrees: add 360 below
/// `−0.005729578°`, subtract 360 above `359.99426°`, otherwise leave the value.
pub fn make_positive<T: Real>(deg: Vec3<T>) -> Vec3<T> {
    let nf = T::lit(-0.0001) * rad_to_deg(T::one());
    let pf = T::lit(360.0) + nf;
    let f = |v: T| {
        if v < nf {
            v + T::lit(360.0)
        } else if v > pf {
            v - T::lit(360.0)
        } else {
            v
        }
    };
    Vec3::new(f(deg.x), f(deg.y), f(deg.z))
}

/// `q.eulerAngles` (docs/unity-semantics.md §2.10): the ZXY extraction, in degrees, made positive:
/// each component in `[−0.0057°, 359.9943°]`.
///
/// # Examples
/// ```
/// use armillary_core::{unity::quaternion::{euler, euler_angles}, Vec3};
/// let e = euler_angles(euler(Vec3::new(180.0, 0.0, 0.0)));
/// assert!(e.max_abs_diff(Vec3::new(0.0, 180.0, 180.0)) < 1e-9); // same rotation, other triple
/// ```
pub fn euler_angles<T: Real>(q: Quat<T>) -> Vec3<T> {
    let r = to_euler_zxy_rad(q);
    make_positive(Vec3::new(rad_to_deg(r.x), rad_to_deg(r.y), rad_to_deg(r.z)))
}

/// `Quaternion.AngleAxis(angle, axis)` (docs/unity-semantics.md §2.7): `(â sin(h), cos(h))` with
/// `h = angle/2` in radians and `â = axis/|axis|`. Model (UNVERIFIED in Unity): a zero axis
/// (`|axis| < 1e-6`) gives the identity. No angle wrapping.
pub fn angle_axis<T: Real>(angle_deg: T, axis: Vec3<T>) -> Quat<T> {
    match axis.try_normalize(T::lit(1e-6)) {
        Some(a) => Quat::from_axis_angle(a, deg_to_rad(angle_deg)),
        None => Quat::identity(),
    }
}

/// `q.ToAngleAxis` (docs/unity-semantics.md §2.8, model): angle `2·atan2(|v|, w)` in `[0°, 360°]`
/// (equal to `2 acos(w)` for unit q, but accurate near 0° and 360°) and axis `v/|v|`; a (near) zero
/// vector part gives angle 0 and axis (1, 0, 0).
pub fn to_angle_axis<T: Real>(q: Quat<T>) -> (T, Vec3<T>) {
    let v = q.vector();
    let vn = v.length();
    if vn.is_nan() || vn <= T::min_positive_value() {
        return (T::zero(), Vec3::unit_x());
    }
    (rad_to_deg(T::lit(2.0) * vn.atan2(q.w)), v / vn)
}

/// `Quaternion.Dot(a, b)` (docs/unity-semantics.md §2.5).
#[inline]
pub fn dot<T: Real>(a: Quat<T>, b: Quat<T>) -> T {
    a.dot(b)
}

/// `a == b` (docs/unity-semantics.md §2.4): `Dot(a, b) > 1 − 1e-6`. Not sign-invariant (`q == −q`
/// is false), scale-sensitive, false for NaN.
#[inline]
pub fn approx_eq<T: Real>(a: Quat<T>, b: Quat<T>) -> bool {
    a.dot(b) > T::one() - T::lit(K_EPSILON)
}

/// `Quaternion.Angle(a, b)` in degrees (docs/unity-semantics.md §2.6): `d = min(|Dot|, 1)`; 0 when
/// `d > 1 − 1e-6`, else `2 acos(d)`. Sign-invariant; range [0, 180].
pub fn angle<T: Real>(a: Quat<T>, b: Quat<T>) -> T {
    let d = a.dot(b).abs().min(T::one());
    if d > T::one() - T::lit(K_EPSILON) {
        T::zero()
    } else {
        rad_to_deg(T::lit(2.0) * d.acos())
    }
}

/// `Quaternion.Normalize(q)` (docs/unity-semantics.md §2.17): `q/|q|`, or the identity when `|q|`
/// is below the smallest positive normal number (Unity's `Mathf.Epsilon`) or not finite.
pub fn normalize<T: Real>(q: Quat<T>) -> Quat<T> {
    let n = q.norm();
    if n < T::min_positive_value() || !n.is_finite() {
        Quat::identity()
    } else {
        q * (T::one() / n)
    }
}

/// `Quaternion.Inverse(q)` (docs/unity-semantics.md §2.16, model): the conjugate `(−x, −y, −z, w)`,
/// the true inverse of a unit quaternion. For the algebraic inverse of any quaternion see
/// [`Quat::try_inverse`].
#[inline]
pub fn inverse<T: Real>(q: Quat<T>) -> Quat<T> {
    q.conjugate()
}

/// The shortest-arc rotation from the unit vector `a` to the unit vector `b`: angle
/// `θ = atan2(|a × b|, a · b)` about `(a × b)/|a × b|`. Both are free of cancellation
/// (unlike `1 + a·b`, which loses all precision near 180°), so the result is accurate for
/// every angle. Exactly parallel: the identity; exactly opposite: 180° about
/// `a.any_orthonormal()`.
pub fn shortest_arc<T: Real>(a: Vec3<T>, b: Vec3<T>) -> Quat<T> {
    let c = a.cross(b);
    let s = c.length();
    let d = a.dot(b);
    if s <= T::min_positive_value() {
        return if d >= T::zero() {
            Quat::identity()
        } else {
            Quat::from_vs(a.any_orthonormal(), T::zero())
        };
    }
    let (sh, ch) = crate::trig::sin_cos(s.atan2(d) * T::lit(0.5));
    Quat::from_vs(c * (sh / s), ch)
}

/// `Quaternion.FromToRotation(from, to)` (docs/unity-semantics.md §2.12): the shortest-arc rotation
/// taking the direction of `from` onto the direction of `to`. Model for the UNVERIFIED edges: a
/// zero vector (`|v| ≤ 1e-15`) gives the identity; opposite vectors give 180° about an axis ⟂
/// `from` (see [`shortest_arc`]).
pub fn from_to_rotation<T: Real>(from: Vec3<T>, to: Vec3<T>) -> Quat<T> {
    match (
        from.try_normalize(T::lit(1e-15)),
        to.try_normalize(T::lit(1e-15)),
    ) {
        (Some(a), Some(b)) => shortest_arc(a, b),
        _ => Quat::identity(),
    }
}

/// `Quaternion.LookRotation(forward, upwards)` (docs/unity-semantics.md §2.11): +Z along `forward`,
/// +X along `upwards × forward`, +Y = Z × X. A zero `forward` (`|forward| < 1e-5`, model) gives the
/// identity; `forward ∥ upwards`, or a zero `upwards`, gives `FromToRotation(+Z, forward)`.
pub fn look_rotation<T: Real>(forward: Vec3<T>, upwards: Vec3<T>) -> Quat<T> {
    let z = match forward.try_normalize(T::lit(1e-5)) {
        Some(z) => z,
        None => return Quat::identity(),
    };
    let x = upwards.cross(z);
    let x_len = x.length();
    let up_len = upwards.length();
    // Colinear when the sine of the angle between up and forward is below 1e-5 (model).
    if up_len.is_nan() || x_len.is_nan() || up_len <= T::zero() || x_len <= T::lit(1e-5) * up_len {
        return shortest_arc(Vec3::unit_z(), z);
    }
    let x = x / x_len;
    let y = z.cross(x);
    Quat::from_mat3(&Mat3::from_cols(x, y, z))
}

/// `Quaternion.SlerpUnclamped(a, b, t)` (docs/unity-semantics.md §2.13): the great-arc
/// interpolation, shortest path (b is negated when `Dot(a, b) < 0`), extrapolating outside [0, 1].
///
/// The arc angle is `θ = 2 atan2(|a − b'|, |a + b'|)`, accurate for every angle (acos of the dot
/// product is not, near 0). Below `θ = 1e-6` rad the normalised linear interpolation is used;
/// its error there is below 1e-18. Inputs are expected to be unit quaternions.
pub fn slerp_unclamped<T: Real>(a: Quat<T>, b: Quat<T>, t: T) -> Quat<T> {
    let b = if a.dot(b) < T::zero() { -b } else { b };
    let theta = T::lit(2.0) * (a - b).norm_plain().atan2((a + b).norm_plain()); // unit a, b
    if theta < T::lit(1e-6) {
        return normalize(a + (b - a) * t);
    }
    let s = sin(theta);
    a * (sin((T::one() - t) * theta) / s) + b * (sin(t * theta) / s)
}

/// `Quaternion.Slerp(a, b, t)`: [`slerp_unclamped`] with `t` clamped to [0, 1].
pub fn slerp<T: Real>(a: Quat<T>, b: Quat<T>, t: T) -> Quat<T> {
    slerp_unclamped(a, b, clamp(t, T::zero(), T::one()))
}

/// `Quaternion.LerpUnclamped(a, b, t)` (docs/unity-semantics.md §2.14): `normalize(a + (b' − a) t)`
/// with the shortest-path `b' = ±b`.
pub fn lerp_unclamped<T: Real>(a: Quat<T>, b: Quat<T>, t: T) -> Quat<T> {
    let b = if a.dot(b) < T::zero() { -b } else { b };
    normalize(a + (b - a) * t)
}

/// `Quaternion.Lerp(a, b, t)`: [`lerp_unclamped`] with `t` clamped to [0, 1].
pub fn lerp<T: Real>(a: Quat<T>, b: Quat<T>, t: T) -> Quat<T> {
    lerp_unclamped(a, b, clamp(t, T::zero(), T::one()))
}

/// `Quaternion.RotateTowards(from, to, maxDegreesDelta)` (docs/unity-semantics.md §2.15): `to` when
/// the `Angle` is 0, else `SlerpUnclamped(from, to, min(1, delta/angle))`. A negative delta moves
/// away without limit, as Unity's code does.
pub fn rotate_towards<T: Real>(from: Quat<T>, to: Quat<T>, max_degrees_delta: T) -> Quat<T> {
    let a = angle(from, to);
    if a == T::zero() {
        return to;
    }
    slerp_unclamped(from, to, T::one().min(max_degrees_delta / a))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(x: f64, y: f64, z: f64, w: f64) -> Quat<f64> {
        Quat::new(x, y, z, w)
    }
    fn close(a: Quat<f64>, b: Quat<f64>, tol: f64) -> bool {
        (a - b).norm() < tol
    }

    #[test]
    fn euler_spec_vectors() {
        let e = |x, y, z| euler(Vec3::new(x, y, z));
        assert!(close(
            e(30.0, 60.0, 45.0),
            q(0.391904, 0.360423, 0.200562, 0.822363),
            2e-6
        ));
        assert!(close(
            e(-50.0, 28.0, 39.0),
            q(-0.3133549, 0.3435619, 0.3899215, 0.7948176),
            2e-7
        ));
        assert!(close(e(180.0, 0.0, 0.0), q(1.0, 0.0, 0.0, 0.0), 1e-15));
        assert!(close(
            e(0.0, 270.0, 0.0),
            q(0.0, 0.707107, 0.0, -0.707107),
            1e-6
        ));
        // composition identity
        let c = e(0.0, 20.0, 0.0) * e(10.0, 0.0, 0.0) * e(0.0, 0.0, 30.0);
        assert!(close(e(10.0, 20.0, 30.0), c, 1e-15));
    }

    #[test]
    fn euler_angles_spec_vectors() {
        let ea = |x, y, z| euler_angles(euler(Vec3::new(x, y, z)));
        let cases = [
            ((-10.0, 0.0, 0.0), (350.0, 0.0, 0.0)),
            ((0.0, -90.0, 0.0), (0.0, 270.0, 0.0)),
            ((100.0, 0.0, 0.0), (80.0, 180.0, 180.0)),
            ((370.0, -20.0, 725.0), (10.0, 340.0, 5.0)),
            ((-0.003, 0.0, 0.0), (-0.003, 0.0, 0.0)),
            ((0.0, 359.999, 0.0), (0.0, -0.001, 0.0)),
            ((90.0, 0.0, 30.0), (90.0, 330.0, 0.0)),
            ((-90.0, 0.0, 30.0), (270.0, 30.0, 0.0)),
        ];
        for ((x, y, z), (ex, ey, ez)) in cases {
            let got = ea(x, y, z);
            assert!(
                got.max_abs_diff(Vec3::new(ex, ey, ez)) < 1e-9,
                "{x},{y},{z} -> {got:?}"
            );
        }
    }

    #[test]
    fn look_and_from_to() {
        let lr = look_rotation(Vec3::new(1.0, 2.0, 3.0), Vec3::unit_y());
        assert!(close(lr, q(-0.274657, 0.153857, 0.044571, 0.948106), 2e-6));
        let lr = look_rotation(Vec3::new(0.0, 1.0, 0.0), Vec3::unit_y());
        assert!(close(lr, q(-0.707107, 0.0, 0.0, 0.707107), 1e-6));
        assert_eq!(
            look_rotation(Vec3::<f64>::zero(), Vec3::unit_y()),
            Quat::identity()
        );
        let ft = from_to_rotation(Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 0.0, 3.0));
        assert!(close(ft, q(0.0, -0.707107, 0.0, 0.707107), 1e-6));
        let opp = from_to_rotation(Vec3::<f64>::unit_x(), -Vec3::unit_x());
        assert!(opp.rotate(Vec3::unit_x()).max_abs_diff(-Vec3::unit_x()) < 1e-15);
    }

    #[test]
    fn slerp_lerp_spec_vectors() {
        let i = Quat::identity();
        let ry90 = euler(Vec3::new(0.0, 90.0, 0.0));
        assert!(close(
            slerp(i, ry90, 0.25),
            q(0.0, 0.195090, 0.0, 0.980785),
            1e-6
        ));
        assert!(close(
            slerp_unclamped(i, ry90, 2.0),
            q(0.0, 1.0, 0.0, 0.0),
            1e-15
        ));
        assert!(close(
            lerp(i, ry90, 0.25),
            q(0.0, 0.187366, 0.0, 0.982290),
            1e-6
        ));
        let r270 = euler(Vec3::new(0.0, 270.0, 0.0));
        assert!(close(
            slerp(i, r270, 0.5),
            q(0.0, -0.382683, 0.0, 0.923880),
            1e-6
        ));
        let q0 = q(0.3270836, 0.8449658, -0.1090279, 0.4088545);
        let q1 = q(-0.05623216, 0.731018, -0.6747859, -0.08434824);
        assert!(close(
            slerp_unclamped(q0, q1, 0.3),
            q(0.2261014, 0.8806396, -0.3100654, 0.2778693),
            1e-6
        ));
        assert!(close(
            slerp_unclamped(q0, q1, 5.1),
            q(0.2596942, -0.4369303, 0.7902023, 0.34239),
            1e-5
        ));
        assert!(close(
            rotate_towards(i, ry90, -30.0),
            q(0.0, -0.258819, 0.0, 0.965926),
            1e-6
        ));
    }
}
