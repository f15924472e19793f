//! Unity's `Vector3`, `Quaternion` and `Matrix4x4` functions, with Unity's exact semantics
//! (`docs/unity-semantics.md`): degrees, clamped interpolation, guarded normalisation, the
//! documented fallbacks for degenerate input.
//!
//! Each function cites the section of `docs/unity-semantics.md` it implements. Where that page
//! marks a behaviour UNVERIFIED, its model is implemented and the doc comment says so.

pub mod matrix4x4;
pub mod quaternion;
pub mod vector3;
