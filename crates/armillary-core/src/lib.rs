//! # armillary-core
//!
//! The math of armillary: vectors, quaternions, rotation and homogeneous matrices, Euler
//! angles in every sequence, axis/angle and rotation vectors, handedness changes, and the
//! exact semantics of Unity's `Vector3`, `Quaternion` and `Matrix4x4`.
//!
//! The crate knows nothing of Python. Every type is generic over [`Real`] (`f32` or `f64`).
//!
//! ## Conventions (stated once; see `docs/conventions.md` in the repository)
//! - Column vectors: `v' = M v`. `A * B` applies `B` first. Matrices are stored
//!   column-major (`m[row + 4 col]`), like Unity and OpenGL.
//! - Quaternions are stored `(x, y, z, w)`, scalar last; `q * p` applies `p` first.
//! - Rotations are active (they move vectors, not frames). Elementary rotation matrices
//!   are the textbook ones (`Rz = [[c, −s, 0], [s, c, 0], [0, 0, 1]]`); in Unity's
//!   left-handed frame the same numbers look clockwise.
//! - Radians in this crate's core layers; degrees only in [`unity`], as in Unity's API.
//!
//! # Examples
//! ```
//! use armillary_core::unity;
//! use armillary_core::Vec3;
//! // Lecture: TRS((1,2,-3), Euler(0,45,0), 0.2) maps (5,0,0) to (1.707, 2, -3.707).
//! let m = unity::matrix4x4::trs(
//!     Vec3::new(1.0, 2.0, -3.0),
//!     unity::quaternion::euler(Vec3::new(0.0, 45.0, 0.0)),
//!     Vec3::splat(0.2),
//! );
//! let p = unity::matrix4x4::multiply_point(&m, Vec3::new(5.0, 0.0, 0.0));
//! assert!(p.max_abs_diff(Vec3::new(1.0 + 0.5_f64.sqrt(), 2.0, -3.0 - 0.5_f64.sqrt())) < 1e-12);
//! ```
#![warn(missing_docs)]
// A pure function whose result is dropped is a mistake: every such public function is
// #[must_use] (CI's clippy runs with -D warnings).
#![warn(clippy::must_use_candidate)]
// Test vectors are quoted to the digits docs/unity-semantics.md prints (0.707107 and the like).
#![cfg_attr(test, allow(clippy::approx_constant))]

pub mod affine;
pub mod batch;
mod error;
pub mod interp;
pub mod linalg;
mod real;
pub mod rotation;
pub mod scene;
pub mod skeleton;
pub mod trig;
pub mod unity;

pub use error::{Error, Result};
pub use linalg::{Mat3, Mat4, Quat, Vec3, Vec4};
pub use real::{clamp, deg_to_rad, rad_to_deg, Real};
