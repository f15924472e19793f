//! A scene graph with Unity's `Transform` semantics (`docs/unity-semantics.md` §5).
//!
//! [`Hierarchy`] is an arena of nodes: each slot holds a node's local position, rotation and
//! scale (T, R, S), its parent index, its children in sibling order, a name, an active flag,
//! and the cached world matrix and world rotation with a dirty flag. Nodes are addressed by
//! [`NodeId`] (slot index + generation): destroying a node bumps its slot's generation, so an
//! old id is rejected instead of silently naming whatever reuses the slot.
//!
//! - `hierarchy.rs`: the arena, parenting (cycle checks), sibling order, destroy, find by
//!   name/path, dirty flags and the one-pass world propagation.
//! - `transform.rs`: the Unity `Transform` API on top: `position`, `rotation`, matrices,
//!   `TransformPoint` and friends, `Rotate`, `RotateAround`, `Translate`, `LookAt`,
//!   `forward/right/up`, `lossyScale`, `SetParent(p, worldPositionStays)`.
//!
//! World matrices are products of local TRS matrices (docs/unity-semantics.md §5.10), so
//! shear from a non-uniformly scaled parent is represented exactly; `rotation` is the
//! quaternion product of the local rotations and `lossy_scale` follows the model of
//! docs/unity-semantics.md §5.3.
//!
//! # Examples
//! ```
//! use armillary_core::scene::{Hierarchy, Space};
//! use armillary_core::unity::quaternion::euler;
//! use armillary_core::Vec3;
//! // docs/unity-semantics.md §5.1: parent at (1,0,0), Euler(0,90,0), scale 2; child at
//! // local (0,0,1).
//! let mut h = Hierarchy::<f64>::new();
//! let p = h.create("P", None).unwrap();
//! h.set_local_trs(p, Vec3::new(1.0, 0.0, 0.0), euler(Vec3::new(0.0, 90.0, 0.0)), Vec3::splat(2.0))
//!     .unwrap();
//! let c = h.create("C", Some(p)).unwrap();
//! h.set_local_position(c, Vec3::new(0.0, 0.0, 1.0)).unwrap();
//! assert!(h.position(c).unwrap().max_abs_diff(Vec3::new(3.0, 0.0, 0.0)) < 1e-12);
//! h.translate(c, Vec3::new(0.0, 0.0, 1.0), Space::World).unwrap();
//! assert!(h.position(c).unwrap().max_abs_diff(Vec3::new(3.0, 0.0, 1.0)) < 1e-12);
//! ```

mod hierarchy;
mod transform;

pub use hierarchy::Hierarchy;

/// A node handle: slot index and the slot's generation when the node was created.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct NodeId {
    /// Slot index in the arena (also the row of [`Hierarchy::world_matrices`]).
    pub index: u32,
    /// Generation of the slot; a destroyed node's id no longer matches.
    pub generation: u32,
}

/// Unity's `Space`: whether a rotation or translation is about the object's own axes
/// (`Self`, Unity's default) or the world axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Space {
    /// The object's own (local) axes.
    SelfSpace,
    /// The world axes.
    World,
}
