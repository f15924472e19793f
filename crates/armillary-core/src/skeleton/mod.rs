//! Skeletons: forward kinematics over many frames ([`fk`], BVH captures and glTF joint
//! hierarchies) and linear blend skinning of mesh vertices by joint matrices
//! ([`skinning`], glTF 2.0 skins).

pub mod fk;
pub mod skinning;
