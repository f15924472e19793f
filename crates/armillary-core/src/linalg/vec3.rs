//! `Vec3`: a 3-vector (x, y, z) with the component-wise algebra, dot and cross products.

use crate::Real;
use core::ops::{Add, AddAssign, Div, Index, Mul, Neg, Sub, SubAssign};

/// A 3-component vector. Plain data: `#[repr(C)]`, so a `&[Vec3<T>]` is a `(n, 3)` array.
///
/// # Examples
/// ```
/// use armillary_core::Vec3;
/// let right = Vec3::new(1.0, 0.0, 0.0);
/// let up = Vec3::new(0.0, 1.0, 0.0);
/// assert_eq!(right.cross(up), Vec3::new(0.0, 0.0, 1.0)); // right × up = forward
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Vec3<T> {
    /// x component.
    pub x: T,
    /// y component.
    pub y: T,
    /// z component.
    pub z: T,
}

impl<T: Real> Vec3<T> {
    /// A vector from its components.
    #[inline(always)]
    pub const fn new(x: T, y: T, z: T) -> Self {
        Self { x, y, z }
    }
    /// All components equal to `v`.
    #[inline(always)]
    pub fn splat(v: T) -> Self {
        Self::new(v, v, v)
    }
    /// (0, 0, 0).
    #[inline(always)]
    #[must_use]
    pub fn zero() -> Self {
        Self::splat(T::zero())
    }
    /// (1, 0, 0).
    #[inline(always)]
    #[must_use]
    pub fn unit_x() -> Self {
        Self::new(T::one(), T::zero(), T::zero())
    }
    /// (0, 1, 0).
    #[inline(always)]
    #[must_use]
    pub fn unit_y() -> Self {
        Self::new(T::zero(), T::one(), T::zero())
    }
    /// (0, 0, 1).
    #[inline(always)]
    #[must_use]
    pub fn unit_z() -> Self {
        Self::new(T::zero(), T::zero(), T::one())
    }
    /// From `[x, y, z]`.
    #[inline(always)]
    pub fn from_array(a: [T; 3]) -> Self {
        Self::new(a[0], a[1], a[2])
    }
    /// As `[x, y, z]`.
    #[inline(always)]
    pub fn to_array(self) -> [T; 3] {
        [self.x, self.y, self.z]
    }
    /// Dot product `x·x' + y·y' + z·z'`.
    #[inline(always)]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    /// Cross product, the component formula `(y z' − z y', z x' − x z', x y' − y x')`.
    /// The numbers do not depend on handedness (see `docs/conventions.md`).
    #[inline(always)]
    pub fn cross(self, o: Self) -> Self {
        Self::new(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }
    /// Squared length.
    #[inline(always)]
    pub fn length_squared(self) -> T {
        self.dot(self)
    }
    /// Euclidean length `sqrt(x² + y² + z²)`, without spurious overflow or underflow for
    /// extreme components (`linalg/norm.rs`).
    ///
    /// # Examples
    /// ```
    /// use armillary_core::Vec3;
    /// assert_eq!(Vec3::new(3.0, 4.0, 0.0_f64).length(), 5.0);
    /// assert_eq!(Vec3::new(3.0 * 2f64.powi(700), 4.0 * 2f64.powi(700), 0.0).length(), 5.0 * 2f64.powi(700));
    /// assert!((Vec3::new(3e-200, 4e-200, 0.0_f64).length() / 5e-200 - 1.0).abs() < 1e-15);
    /// ```
    #[inline(always)]
    pub fn length(self) -> T {
        super::norm_of(self.length_squared(), self.to_array())
    }
    /// Component-wise product (Unity's `Vector3.Scale`).
    #[inline(always)]
    pub fn mul_elem(self, o: Self) -> Self {
        Self::new(self.x * o.x, self.y * o.y, self.z * o.z)
    }
    /// Component-wise minimum.
    #[inline(always)]
    pub fn min(self, o: Self) -> Self {
        Self::new(self.x.min(o.x), self.y.min(o.y), self.z.min(o.z))
    }
    /// Component-wise maximum.
    #[inline(always)]
    pub fn max(self, o: Self) -> Self {
        Self::new(self.x.max(o.x), self.y.max(o.y), self.z.max(o.z))
    }
    /// `self + (o − self)·t`, unclamped.
    #[inline(always)]
    pub fn lerp(self, o: Self, t: T) -> Self {
        self + (o - self) * t
    }
    /// The unit vector in this direction, or `None` when the length is not above `min_len`
    /// (or is not finite).
    #[inline]
    pub fn try_normalize(self, min_len: T) -> Option<Self> {
        let len = self.length();
        if len > min_len && len.is_finite() {
            Some(self / len)
        } else {
            None
        }
    }
    /// True when every component is finite.
    #[inline(always)]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }
    /// True when any component is NaN.
    #[inline(always)]
    pub fn is_nan(self) -> bool {
        self.x.is_nan() || self.y.is_nan() || self.z.is_nan()
    }
    /// Largest absolute component difference to `o`.
    #[inline]
    pub fn max_abs_diff(self, o: Self) -> T {
        let d = self - o;
        d.x.abs().max(d.y.abs()).max(d.z.abs())
    }
    /// Some unit vector perpendicular to this (non-zero) one, chosen so that it is stable
    /// under small changes of the input: crossed with the basis axis least aligned with it.
    pub fn any_orthonormal(self) -> Self {
        let a = Self::new(self.x.abs(), self.y.abs(), self.z.abs());
        let other = if a.x <= a.y && a.x <= a.z {
            Self::unit_x()
        } else if a.y <= a.z {
            Self::unit_y()
        } else {
            Self::unit_z()
        };
        let c = self.cross(other);
        c / c.length()
    }
}

impl<T: Real> Add for Vec3<T> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}
impl<T: Real> AddAssign for Vec3<T> {
    #[inline(always)]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}
impl<T: Real> Sub for Vec3<T> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}
impl<T: Real> SubAssign for Vec3<T> {
    #[inline(always)]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}
impl<T: Real> Neg for Vec3<T> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z)
    }
}
impl<T: Real> Mul<T> for Vec3<T> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s)
    }
}
impl<T: Real> Div<T> for Vec3<T> {
    type Output = Self;
    #[inline(always)]
    fn div(self, s: T) -> Self {
        Self::new(self.x / s, self.y / s, self.z / s)
    }
}
impl<T: Real> Index<usize> for Vec3<T> {
    type Output = T;
    /// # Panics
    /// When `i > 2`.
    #[inline]
    fn index(&self, i: usize) -> &T {
        match i {
            0 => &self.x,
            1 => &self.y,
            2 => &self.z,
            _ => panic!("Vec3 index {i} out of range 0..3"),
        }
    }
}
