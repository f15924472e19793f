//! Catmull–Rom curves through control points (lecture, "Catmull-Rom Spline Interpolation").
//!
//! Segment i runs from `P_i` to `P_{i+1}` and is shaped by `P_{i−1}` and `P_{i+2}`. The
//! knot spacing is `|P_{j+1} − P_j|^α`: α = 0 uniform (the lecture's curve, tangent
//! `(P_{i+1} − P_{i−1})/2` at `P_i`), α = ½ centripetal (no cusps or self-intersections within
//! a segment; Yuksel, Schaefer & Keyser 2011), α = 1 chordal. Each segment is evaluated as a
//! cubic Hermite curve whose tangents come from the non-uniform Catmull–Rom formula
//! `m_1 = (P_1−P_0)/(t_1−t_0) − (P_2−P_0)/(t_2−t_0) + (P_2−P_1)/(t_2−t_1)`, scaled to the unit
//! segment parameter and by `(1 − tension)`.
//!
//! The curve parameter `s` runs over `[0, segments]`: the integer part picks the segment,
//! the fraction is the local parameter. Open curves extend their ends with mirrored phantom
//! points (`P_{−1} = 2P_0 − P_1`); closed curves wrap around.

use crate::unity::quaternion::shortest_arc;
use crate::{Error, Mat3, Quat, Real, Result, Vec3};

/// Sub-intervals per segment in the arc-length table (each integrated by 5-point
/// Gauss–Legendre quadrature).
const ARC_SUBDIVISIONS: usize = 32;

/// A Catmull–Rom curve.
///
/// # Examples
/// ```
/// use armillary_core::interp::catmull_rom::CatmullRom;
/// use armillary_core::Vec3;
/// let pts = [Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 0.0), Vec3::new(2.0, 0.0, 0.0), Vec3::new(3.0, 1.0, 0.0)];
/// let c = CatmullRom::new(&pts, 0.0, 0.0, false).unwrap();
/// assert_eq!(c.point(1.0), pts[1]);                               // passes through the points
/// let m = c.derivative(1.0);                                       // tangent (P2 − P0)/2
/// assert!(m.max_abs_diff((pts[2] - pts[0]) * 0.5) < 1e-15);
/// ```
#[derive(Clone, Debug)]
pub struct CatmullRom<T> {
    points: Vec<Vec3<T>>,
    closed: bool,
    /// Hermite data per segment: start, start tangent, end, end tangent (unit parameter).
    segs: Vec<[Vec3<T>; 4]>,
    /// Cumulative arc length at each sub-interval boundary, `segments · ARC_SUBDIVISIONS + 1` values.
    cum: Vec<T>,
}

/// Hermite basis evaluation.
#[inline]
fn hermite<T: Real>(s: &[Vec3<T>; 4], u: T) -> Vec3<T> {
    let (u2, u3) = (u * u, u * u * u);
    let (two, three) = (T::lit(2.0), T::lit(3.0));
    s[0] * (two * u3 - three * u2 + T::one())
        + s[1] * (u3 - two * u2 + u)
        + s[2] * (three * u2 - two * u3)
        + s[3] * (u3 - u2)
}

#[inline]
fn hermite_d1<T: Real>(s: &[Vec3<T>; 4], u: T) -> Vec3<T> {
    let u2 = u * u;
    let six = T::lit(6.0);
    s[0] * (six * u2 - six * u)
        + s[1] * (T::lit(3.0) * u2 - T::lit(4.0) * u + T::one())
        + s[2] * (six * u - six * u2)
        + s[3] * (T::lit(3.0) * u2 - T::lit(2.0) * u)
}

#[inline]
fn hermite_d2<T: Real>(s: &[Vec3<T>; 4], u: T) -> Vec3<T> {
    let twelve = T::lit(12.0);
    let six = T::lit(6.0);
    s[0] * (twelve * u - six)
        + s[1] * (six * u - T::lit(4.0))
        + s[2] * (six - twelve * u)
        + s[3] * (six * u - T::lit(2.0))
}

/// 5-point Gauss–Legendre nodes and weights on [−1, 1].
fn gauss5<T: Real>() -> [(T, T); 5] {
    let a = (T::lit(5.0) - T::lit(2.0) * (T::lit(10.0) / T::lit(7.0)).sqrt()).sqrt() / T::lit(3.0);
    let b = (T::lit(5.0) + T::lit(2.0) * (T::lit(10.0) / T::lit(7.0)).sqrt()).sqrt() / T::lit(3.0);
    let wa = (T::lit(322.0) + T::lit(13.0) * T::lit(70.0).sqrt()) / T::lit(900.0);
    let wb = (T::lit(322.0) - T::lit(13.0) * T::lit(70.0).sqrt()) / T::lit(900.0);
    [
        (T::zero(), T::lit(128.0) / T::lit(225.0)),
        (-a, wa),
        (a, wa),
        (-b, wb),
        (b, wb),
    ]
}

impl<T: Real> CatmullRom<T> {
    /// Builds the curve. `alpha` ∈ [0, 1] (0 uniform, 0.5 centripetal, 1 chordal), `tension`
    /// ∈ [0, 1] (0 is Catmull–Rom, 1 gives zero tangents). Needs 2 points (open) or 3
    /// (closed); consecutive points must differ (a zero-length segment has no direction).
    pub fn new(points: &[Vec3<T>], alpha: T, tension: T, closed: bool) -> Result<Self> {
        let min = if closed { 3 } else { 2 };
        if points.len() < min {
            return Err(Error::Invalid {
                arg: "points",
                detail: format!(
                    "a{} Catmull-Rom curve needs at least {min} points, got {}",
                    if closed { " closed" } else { "n open" },
                    points.len()
                ),
            });
        }
        if points.iter().any(|p| !p.is_finite()) {
            return Err(Error::NonFinite { arg: "points" });
        }
        if !(T::zero()..=T::one()).contains(&alpha) {
            return Err(Error::Invalid {
                arg: "alpha",
                detail: format!("must be in [0, 1], got {alpha}"),
            });
        }
        if !(T::zero()..=T::one()).contains(&tension) {
            return Err(Error::Invalid {
                arg: "tension",
                detail: format!("must be in [0, 1], got {tension}"),
            });
        }
        let n = points.len();
        let nseg = if closed { n } else { n - 1 };
        for i in 0..nseg {
            let (a, b) = (points[i], points[(i + 1) % n]);
            if a == b {
                return Err(Error::Invalid {
                    arg: "points",
                    detail: format!(
                        "points[{i}] and points[{}] are equal: a zero-length segment has no direction; remove the duplicate",
                        (i + 1) % n
                    ),
                });
            }
        }
        let get = |j: isize| -> Vec3<T> {
            if closed {
                points[j.rem_euclid(n as isize) as usize]
            } else if j < 0 {
                points[0] * T::lit(2.0) - points[1]
            } else if j as usize >= n {
                points[n - 1] * T::lit(2.0) - points[n - 2]
            } else {
                points[j as usize]
            }
        };
        let scale = T::one() - tension;
        let segs = (0..nseg as isize)
            .map(|i| {
                let (p0, p1, p2, p3) = (get(i - 1), get(i), get(i + 1), get(i + 2));
                let d = |a: Vec3<T>, b: Vec3<T>| (b - a).length().powf(alpha);
                let (d0, d1, d2) = (d(p0, p1), d(p1, p2), d(p2, p3));
                let m1 = (p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1;
                let m2 = (p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2;
                [p1, m1 * (d1 * scale), p2, m2 * (d1 * scale)]
            })
            .collect::<Vec<_>>();
        let mut c = Self {
            points: points.to_vec(),
            closed,
            segs,
            cum: Vec::new(),
        };
        c.build_arc_table();
        Ok(c)
    }

    fn build_arc_table(&mut self) {
        let g = gauss5::<T>();
        let h = T::one() / T::lit(ARC_SUBDIVISIONS as f64);
        let mut cum = Vec::with_capacity(self.segs.len() * ARC_SUBDIVISIONS + 1);
        let mut total = T::zero();
        cum.push(total);
        for s in &self.segs {
            for k in 0..ARC_SUBDIVISIONS {
                let u0 = T::lit(k as f64) * h;
                let half = h * T::lit(0.5);
                let mid = u0 + half;
                let len: T = g
                    .iter()
                    .map(|(x, w)| *w * hermite_d1(s, mid + half * *x).length())
                    .sum();
                total += len * half;
                cum.push(total);
            }
        }
        self.cum = cum;
    }

    /// Number of segments (points − 1 when open, points when closed).
    #[must_use]
    pub fn segments(&self) -> usize {
        self.segs.len()
    }

    /// The control points.
    #[must_use]
    pub fn points(&self) -> &[Vec3<T>] {
        &self.points
    }

    /// True for a closed (looping) curve.
    #[must_use]
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    /// Segment index and local parameter for curve parameter `s` (clamped to the curve).
    fn split(&self, s: T) -> (usize, T) {
        let n = self.segs.len();
        let s = if s.is_nan() {
            T::zero()
        } else {
            s.max(T::zero()).min(T::lit(n as f64))
        };
        let i = (s.floor().as_f64() as usize).min(n - 1);
        (i, s - T::lit(i as f64))
    }

    /// The point at curve parameter `s ∈ [0, segments]` (clamped).
    pub fn point(&self, s: T) -> Vec3<T> {
        let (i, u) = self.split(s);
        hermite(&self.segs[i], u)
    }

    /// First derivative `dP/ds` at `s` (the tangent, not normalised).
    pub fn derivative(&self, s: T) -> Vec3<T> {
        let (i, u) = self.split(s);
        hermite_d1(&self.segs[i], u)
    }

    /// Second derivative `d²P/ds²` at `s`.
    pub fn second_derivative(&self, s: T) -> Vec3<T> {
        let (i, u) = self.split(s);
        hermite_d2(&self.segs[i], u)
    }

    /// Total arc length.
    #[must_use]
    pub fn length(&self) -> T {
        *self.cum.last().expect("table has at least one entry")
    }

    /// Arc length from the start to parameter `s`.
    pub fn distance_at(&self, s: T) -> T {
        let (i, u) = self.split(s);
        let h = T::one() / T::lit(ARC_SUBDIVISIONS as f64);
        let k = ((u / h).floor().as_f64() as usize).min(ARC_SUBDIVISIONS - 1);
        let base = self.cum[i * ARC_SUBDIVISIONS + k];
        base + self.partial_length(i, T::lit(k as f64) * h, u)
    }

    /// Length of segment `i` between local parameters `a` and `b` (5-point Gauss–Legendre).
    fn partial_length(&self, i: usize, a: T, b: T) -> T {
        let g = gauss5::<T>();
        let half = (b - a) * T::lit(0.5);
        let mid = a + half;
        let sum: T = g
            .iter()
            .map(|(x, w)| *w * hermite_d1(&self.segs[i], mid + half * *x).length())
            .sum();
        sum * half
    }

    /// The curve parameter at arc length `d` from the start (clamped to [0, length]), by table
    /// look-up and Newton's method on `s(u) − d` with `s'(u) = |P'(u)|`.
    pub fn param_at_distance(&self, d: T) -> T {
        let total = self.length();
        let d = if d.is_nan() {
            T::zero()
        } else {
            d.max(T::zero()).min(total)
        };
        let k = self
            .cum
            .partition_point(|c| *c <= d)
            .saturating_sub(1)
            .min(self.cum.len() - 2);
        let (seg, sub) = (k / ARC_SUBDIVISIONS, k % ARC_SUBDIVISIONS);
        let h = T::one() / T::lit(ARC_SUBDIVISIONS as f64);
        let (u0, c0, c1) = (T::lit(sub as f64) * h, self.cum[k], self.cum[k + 1]);
        // linear first guess inside the sub-interval, then Newton, kept inside the bracket
        let mut u = if c1 > c0 {
            u0 + h * (d - c0) / (c1 - c0)
        } else {
            u0
        };
        for _ in 0..8 {
            let f = c0 + self.partial_length(seg, u0, u) - d;
            let df = hermite_d1(&self.segs[seg], u).length();
            if df <= T::zero() {
                break;
            }
            let next = (u - f / df).max(u0).min(u0 + h);
            if (next - u).abs() <= T::EPS * T::lit(4.0) {
                u = next;
                break;
            }
            u = next;
        }
        T::lit(seg as f64) + u
    }

    /// The point at arc length `d` (constant-speed motion: `d = speed · time`).
    pub fn point_at_distance(&self, d: T) -> Vec3<T> {
        self.point(self.param_at_distance(d))
    }

    /// Parallel-transport (rotation-minimising) frames at the non-decreasing parameters
    /// `params`, as rotations whose +Z is the tangent and whose +Y starts as `up` made
    /// perpendicular to the first tangent (Bishop 1975; discrete transport by the shortest
    /// arc between consecutive tangents). The frame does not flip on straight or curving
    /// sections. Errors if a tangent is zero or `params` decreases.
    pub fn transport_frames(&self, params: &[T], up: Vec3<T>) -> Result<Vec<Quat<T>>> {
        if params.windows(2).any(|w| w[1] < w[0]) {
            return Err(Error::Invalid {
                arg: "params",
                detail: "must be non-decreasing".into(),
            });
        }
        let mut out = Vec::with_capacity(params.len());
        let mut prev_t: Option<Vec3<T>> = None;
        let mut normal = Vec3::zero();
        for &s in params {
            let t = self
                .derivative(s)
                .try_normalize(T::lit(1e-300).max(T::min_positive_value()))
                .ok_or(Error::ZeroLength { arg: "tangent" })?;
            normal = match prev_t {
                None => (up - t * t.dot(up))
                    .try_normalize(T::lit(1e-9))
                    .unwrap_or_else(|| t.any_orthonormal()),
                Some(p) => {
                    let n = shortest_arc(p, t).rotate(normal);
                    (n - t * t.dot(n)).try_normalize(T::lit(1e-12)).unwrap_or(n)
                }
            };
            let x = normal.cross(t);
            out.push(Quat::from_mat3(&Mat3::from_cols(x, normal, t)));
            prev_t = Some(t);
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64, z: f64) -> Vec3<f64> {
        Vec3::new(x, y, z)
    }

    #[test]
    fn passes_through_points_all_alphas() {
        let pts = [
            v(0.0, 0.0, 0.0),
            v(1.0, 2.0, 0.0),
            v(3.0, 2.5, 1.0),
            v(4.0, 0.0, 2.0),
            v(6.0, 1.0, 0.0),
        ];
        for alpha in [0.0, 0.5, 1.0] {
            for closed in [false, true] {
                let c = CatmullRom::new(&pts, alpha, 0.0, closed).unwrap();
                for (i, p) in pts.iter().enumerate().take(c.segments()) {
                    assert!(c.point(i as f64).max_abs_diff(*p) < 1e-14);
                }
                // At interior knots the tangent direction is continuous (G¹); for α = 0 the
                // derivative itself is (C¹). For α > 0 it is C¹ in the knot parameter, whose
                // segment lengths differ, so dP/ds jumps in length only.
                for i in 1..c.segments() {
                    let l = hermite_d1(&c.segs[i - 1], 1.0);
                    let r = hermite_d1(&c.segs[i], 0.0);
                    if alpha == 0.0 {
                        assert!(l.max_abs_diff(r) < 1e-12, "knot {i}");
                    }
                    let (l, r) = (l / l.length(), r / r.length());
                    assert!(l.max_abs_diff(r) < 1e-12, "alpha {alpha} knot {i}");
                }
            }
        }
    }

    #[test]
    fn arc_length_of_a_straight_line_and_inverse() {
        let pts = [
            v(0.0, 0.0, 0.0),
            v(1.0, 0.0, 0.0),
            v(2.0, 0.0, 0.0),
            v(3.0, 0.0, 0.0),
        ];
        let c = CatmullRom::new(&pts, 0.0, 0.0, false).unwrap();
        assert!((c.length() - 3.0).abs() < 1e-12);
        for d in [0.0, 0.3, 1.7, 2.999, 3.0] {
            assert!((c.point_at_distance(d).x - d).abs() < 1e-10, "{d}");
        }
    }

    #[test]
    fn rejects_bad_input() {
        assert!(CatmullRom::new(&[v(0.0, 0.0, 0.0)], 0.0, 0.0, false).is_err());
        assert!(CatmullRom::new(&[v(0.0, 0.0, 0.0), v(0.0, 0.0, 0.0)], 0.5, 0.0, false).is_err());
        assert!(CatmullRom::new(&[v(0.0, 0.0, 0.0), v(1.0, 0.0, 0.0)], 2.0, 0.0, false).is_err());
    }
}
