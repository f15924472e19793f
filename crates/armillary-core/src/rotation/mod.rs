//! Orientation representations and every conversion between them: Euler angles (all
//! twelve axis sequences, intrinsic and extrinsic), axis/angle and rotation vectors
//! (Rodrigues), modified Rodrigues parameters, rotation matrices and quaternions; changes
//! of handedness, and frame changes between engines (signed permutations and a unit scale);
//! Davenport angles about arbitrary axes; rotations fitted to data (Wahba's problem, the
//! nearest rotation to a matrix) and the mean of a set of rotations; rigid motions as
//! dual quaternions and the exponential coordinates of SE(3).
//!
//! Angles are radians here. The Unity-style API (degrees) lives in [`crate::unity`].
//! Conversions are named `a_to_b`, source first (docs/conventions.md, "Names"); the batch
//! kernels of [`crate::batch`] have the names of the element functions they apply.

pub mod axis_angle;
pub mod davenport;
pub mod dual_quat;
pub mod euler;
pub mod fit;
pub mod frames;
pub mod handedness;
pub mod mean;
pub mod mrp;
pub mod se3;
pub mod velocity;
