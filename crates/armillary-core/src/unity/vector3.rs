//! Unity's `Vector3` functions (docs/unity-semantics.md §4), in degrees where Unity uses degrees.

use crate::{clamp, rad_to_deg, Quat, Real, Vec3};

/// `Vector3.kEpsilon` (docs/unity-semantics.md §0.3).
pub const K_EPSILON: f64 = 1e-5;
/// `Vector3.kEpsilonNormalSqrt` (docs/unity-semantics.md §0.3).
pub const K_EPSILON_NORMAL_SQRT: f64 = 1e-15;

/// `a == b` (docs/unity-semantics.md §4.1): `|a − b|² < 1e-10`; false for NaN.
#[inline]
pub fn approx_eq<T: Real>(a: Vec3<T>, b: Vec3<T>) -> bool {
    (a - b).length_squared() < T::lit(K_EPSILON * K_EPSILON)
}

/// `Vector3.Normalize(v)` (docs/unity-semantics.md §4.4): `v/|v|` when `|v| > 1e-5`,
/// otherwise (0, 0, 0).
#[inline]
pub fn normalize<T: Real>(v: Vec3<T>) -> Vec3<T> {
    v.try_normalize(T::lit(K_EPSILON))
        .unwrap_or_else(Vec3::zero)
}

/// `Vector3.Angle(from, to)` in degrees (docs/unity-semantics.md §4.5): 0 when
/// `sqrt(|a|²|b|²) < 1e-15`, else `acos(clamp(a·b / (|a||b|), −1, 1))`. Range [0, 180].
pub fn angle<T: Real>(from: Vec3<T>, to: Vec3<T>) -> T {
    let den = (from.length_squared() * to.length_squared()).sqrt();
    if den < T::lit(K_EPSILON_NORMAL_SQRT) {
        return T::zero();
    }
    rad_to_deg(clamp(from.dot(to) / den, -T::one(), T::one()).acos())
}

/// `Mathf.Sign` (docs/unity-semantics.md §7): +1 for `f ≥ 0` (so `Sign(0) = +1`), else −1.
#[inline]
pub fn sign<T: Real>(f: T) -> T {
    if f >= T::zero() {
        T::one()
    } else {
        -T::one()
    }
}

/// `Vector3.SignedAngle(from, to, axis)` (docs/unity-semantics.md §4.6): `Angle(from, to)` with the
/// sign of `axis · (from × to)` (`Sign(0) = +1`). `axis` only picks the sign; no projection.
pub fn signed_angle<T: Real>(from: Vec3<T>, to: Vec3<T>, axis: Vec3<T>) -> T {
    angle(from, to) * sign(axis.dot(from.cross(to)))
}

/// `Vector3.Lerp(a, b, t)` (docs/unity-semantics.md §4.7): `a + (b − a)·clamp01(t)`.
#[inline]
pub fn lerp<T: Real>(a: Vec3<T>, b: Vec3<T>, t: T) -> Vec3<T> {
    a.lerp(b, clamp(t, T::zero(), T::one()))
}

/// `Vector3.MoveTowards(current, target, maxDistanceDelta)` (docs/unity-semantics.md §4.8).
pub fn move_towards<T: Real>(current: Vec3<T>, target: Vec3<T>, max_delta: T) -> Vec3<T> {
    let d = target - current;
    let sq = d.length_squared();
    if sq == T::zero() || (max_delta >= T::zero() && sq <= max_delta * max_delta) {
        return target;
    }
    current + d / sq.sqrt() * max_delta
}

/// `Vector3.Project(v, onNormal)` (docs/unity-semantics.md §4.11): zero when `|n|²` is below the
/// smallest positive normal number (Unity's `Mathf.Epsilon`), else `n (v·n)/(n·n)`.
pub fn project<T: Real>(v: Vec3<T>, on_normal: Vec3<T>) -> Vec3<T> {
    let s = on_normal.length_squared();
    if s < T::min_positive_value() {
        return Vec3::zero();
    }
    on_normal * (v.dot(on_normal) / s)
}

/// `Vector3.ProjectOnPlane(v, planeNormal)` (docs/unity-semantics.md §4.12): `v` unchanged for a
/// (near) zero normal, else `v − n (v·n)/(n·n)`.
pub fn project_on_plane<T: Real>(v: Vec3<T>, n: Vec3<T>) -> Vec3<T> {
    let s = n.length_squared();
    if s < T::min_positive_value() {
        return v;
    }
    v - n * (v.dot(n) / s)
}

/// `Vector3.Reflect(inDirection, inNormal)` (docs/unity-semantics.md §4.13): `−2 (n·d) n + d`; the
/// normal is used as given (it should be unit).
#[inline]
pub fn reflect<T: Real>(dir: Vec3<T>, normal: Vec3<T>) -> Vec3<T> {
    normal * (T::lit(-2.0) * normal.dot(dir)) + dir
}

/// `Vector3.ClampMagnitude(v, maxLength)` (docs/unity-semantics.md §4.1).
pub fn clamp_magnitude<T: Real>(v: Vec3<T>, max_length: T) -> Vec3<T> {
    let sq = v.length_squared();
    if sq > max_length * max_length {
        v / sq.sqrt() * max_length
    } else {
        v
    }
}

/// Rotation axis for turning `a` toward `b`: `normalize(a × b)`, or for (anti)parallel
/// inputs some axis ⟂ `a` (model: UNVERIFIED in Unity, docs/unity-semantics.md §4.9).
fn turn_axis<T: Real>(a: Vec3<T>, b: Vec3<T>) -> Vec3<T> {
    a.cross(b)
        .try_normalize(T::lit(1e-15))
        .unwrap_or_else(|| a.any_orthonormal())
}

/// `Vector3.SlerpUnclamped(a, b, t)` (docs/unity-semantics.md §4.9, model): the direction of `a`
/// turned by `t · Angle(a, b)` about `a × b`, with the magnitude interpolated linearly. When either
/// vector is (near) zero (`|v| ≤ 1e-5`), or they are parallel, the plain linear interpolation.
pub fn slerp_unclamped<T: Real>(a: Vec3<T>, b: Vec3<T>, t: T) -> Vec3<T> {
    let (la, lb) = (a.length(), b.length());
    let eps = T::lit(K_EPSILON);
    if la <= eps || lb <= eps {
        return a.lerp(b, t);
    }
    let (ua, ub) = (a / la, b / lb);
    let theta = angle(ua, ub);
    if theta == T::zero() {
        return a.lerp(b, t);
    }
    let axis = turn_axis(ua, ub);
    let rot = Quat::from_axis_angle(axis, crate::deg_to_rad(theta * t));
    rot.rotate(ua) * (la + (lb - la) * t)
}

/// `Vector3.Slerp(a, b, t)`: [`slerp_unclamped`] with `t` clamped to [0, 1].
pub fn slerp<T: Real>(a: Vec3<T>, b: Vec3<T>, t: T) -> Vec3<T> {
    slerp_unclamped(a, b, clamp(t, T::zero(), T::one()))
}

/// `Mathf.MoveTowards(current, target, maxDelta)` (docs/unity-semantics.md §7).
pub fn move_towards_scalar<T: Real>(current: T, target: T, max_delta: T) -> T {
    if (target - current).abs() <= max_delta {
        target
    } else {
        current + sign(target - current) * max_delta
    }
}

/// `Vector3.RotateTowards(current, target, maxRadiansDelta, maxMagnitudeDelta)`
/// (docs/unity-semantics.md §4.10, model): turn the direction of `current` toward `target` by at
/// most `maxRadiansDelta` (**radians**) without overshoot — a negative delta turns away, stopping
/// at the opposite direction — and move the magnitude toward `|target|` by at most
/// `maxMagnitudeDelta`. Zero-length inputs fall back to `MoveTowards` on the vectors.
pub fn rotate_towards<T: Real>(
    current: Vec3<T>,
    target: Vec3<T>,
    max_radians_delta: T,
    max_magnitude_delta: T,
) -> Vec3<T> {
    let (lc, lt) = (current.length(), target.length());
    let eps = T::lit(K_EPSILON);
    if lc <= eps || lt <= eps {
        return move_towards(current, target, max_magnitude_delta);
    }
    let (uc, ut) = (current / lc, target / lt);
    let theta = crate::deg_to_rad(angle(uc, ut));
    let turn = if max_radians_delta >= T::zero() {
        max_radians_delta.min(theta)
    } else {
        // away from the target, at most until pointing opposite (θ − turn ≤ π)
        max_radians_delta.max(theta - T::PI())
    };
    let axis = turn_axis(uc, ut);
    let dir = Quat::from_axis_angle(axis, turn).rotate(uc);
    dir * move_towards_scalar(lc, lt, max_magnitude_delta)
}

/// `Vector3.OrthoNormalize(normal, tangent)` (docs/unity-semantics.md §4.14, model): Gram–Schmidt
/// that keeps each input's sign. A zero or parallel tangent is replaced by some unit vector ⟂
/// normal; a zero normal becomes +X (model; Unity's substitutes are UNVERIFIED).
pub fn ortho_normalize2<T: Real>(normal: Vec3<T>, tangent: Vec3<T>) -> (Vec3<T>, Vec3<T>) {
    let n = normal
        .try_normalize(T::lit(K_EPSILON))
        .unwrap_or_else(Vec3::unit_x);
    let t = (tangent - n * n.dot(tangent))
        .try_normalize(T::lit(K_EPSILON))
        .unwrap_or_else(|| n.any_orthonormal());
    (n, t)
}

/// Three-vector `Vector3.OrthoNormalize(normal, tangent, binormal)`: as [`ortho_normalize2`],
/// then the binormal made orthogonal to both, keeping its sign (or `n × t` if degenerate).
pub fn ortho_normalize3<T: Real>(
    normal: Vec3<T>,
    tangent: Vec3<T>,
    binormal: Vec3<T>,
) -> (Vec3<T>, Vec3<T>, Vec3<T>) {
    let (n, t) = ortho_normalize2(normal, tangent);
    let b = (binormal - n * n.dot(binormal) - t * t.dot(binormal))
        .try_normalize(T::lit(K_EPSILON))
        .unwrap_or_else(|| n.cross(t));
    (n, t, b)
}

#[cfg(test)]
mod tests {
    use super::*;
    fn v(x: f64, y: f64, z: f64) -> Vec3<f64> {
        Vec3::new(x, y, z)
    }

    #[test]
    fn spec_vectors() {
        assert_eq!(normalize(v(1e-6, 0.0, 0.0)), Vec3::zero());
        assert_eq!(normalize(v(2e-5, 0.0, 0.0)), v(1.0, 0.0, 0.0));
        assert!((angle(v(1.0, 1.0, 0.0), v(1.0, 0.0, 0.0)) - 45.0).abs() < 1e-12);
        assert_eq!(
            signed_angle(v(1.0, 0.0, 0.0), v(-1.0, 0.0, 0.0), v(0.0, 1.0, 0.0)),
            180.0
        );
        assert!(
            (signed_angle(v(1.0, 0.0, 0.0), v(0.0, 0.0, 1.0), v(0.0, 1.0, 0.0)) + 90.0).abs()
                < 1e-12
        );
        assert_eq!(
            move_towards(v(1.0, 1.0, 1.0), v(4.0, 5.0, 1.0), 2.5),
            v(2.5, 3.0, 1.0)
        );
        assert_eq!(
            reflect(v(1.0, -1.0, 0.0), v(0.0, 2.0, 0.0)),
            v(1.0, 7.0, 0.0)
        );
        assert_eq!(
            project_on_plane(v(3.0, 4.0, 5.0), v(1.0, 1.0, 1.0)),
            v(-1.0, 0.0, 1.0)
        );
        let s = slerp(v(2.0, 0.0, 0.0), v(0.0, 1.0, 0.0), 0.5);
        assert!(s.max_abs_diff(v(1.06066017, 1.06066017, 0.0)) < 1e-8);
        let r = rotate_towards(
            v(2.0, 0.0, 0.0),
            v(0.0, 4.0, 0.0),
            std::f64::consts::PI,
            1.0,
        );
        assert!(r.max_abs_diff(v(0.0, 3.0, 0.0)) < 1e-12);
        let r = rotate_towards(
            v(1.0, 0.0, 0.0),
            v(0.0, 1.0, 0.0),
            -std::f64::consts::FRAC_PI_4,
            0.0,
        );
        assert!(r.max_abs_diff(v(0.70710678, -0.70710678, 0.0)) < 1e-8);
    }
}
