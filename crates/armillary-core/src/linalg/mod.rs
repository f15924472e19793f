//! Storage types and their plain algebra: vectors, quaternions, 3x3 and 4x4 matrices.
//!
//! Nothing here knows about Unity, degrees or Euler angles; those layers build on this one.

mod mat3;
mod mat4;
mod norm;
mod quat;
mod sym4_eigen;
mod vec3;
mod vec4;

pub use mat3::Mat3;
pub use mat4::Mat4;
pub(crate) use norm::{
    equilibrated_inverse, max_abs, norm_of, pow2_scale, scaled_down, squares_in_range,
};
pub use quat::Quat;
pub use sym4_eigen::{sym4_eigen, sym4_max_eigen};
pub use vec3::Vec3;
pub use vec4::Vec4;
