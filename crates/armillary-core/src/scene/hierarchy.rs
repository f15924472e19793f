//! The node arena: parenting, sibling order, destroy, find, dirty flags and propagation.

use super::NodeId;
use crate::unity::matrix4x4::trs;
use crate::{Error, Mat4, Quat, Real, Result, Vec3};

/// "No parent" in the parent index array.
pub(super) const NONE: u32 = u32::MAX;

/// Cold per-node data (not touched by the propagation loop).
#[derive(Clone, Debug)]
pub(super) struct Meta {
    pub name: String,
    pub active: bool,
    pub alive: bool,
    pub generation: u32,
    pub children: Vec<u32>,
}

/// An arena of transform nodes with Unity's hierarchy semantics (see the module docs).
///
/// Hot data is stored as parallel arrays (structure of arrays) so that the propagation
/// loop reads only what it needs. Invariant of the dirty flags: a dirty node's descendants
/// are all dirty, so marking stops at the first node that is already dirty, and a clean
/// node's world matrix is valid.
///
/// # Examples
/// ```
/// use armillary_core::scene::Hierarchy;
/// use armillary_core::Vec3;
/// let mut h = Hierarchy::<f64>::new();
/// let a = h.create("A", None).unwrap();
/// let b = h.create("B", Some(a)).unwrap();
/// h.set_local_position(a, Vec3::new(1.0, 0.0, 0.0)).unwrap();
/// h.set_local_position(b, Vec3::new(0.0, 2.0, 0.0)).unwrap();
/// assert_eq!(h.propagate(), 2);
/// assert_eq!(h.world_matrices()[b.index as usize].translation(), Vec3::new(1.0, 2.0, 0.0));
/// assert_eq!(h.find("A/B"), Some(b));
/// ```
#[derive(Clone, Debug, Default)]
pub struct Hierarchy<T> {
    pub(super) parent: Vec<u32>,
    pub(super) local_pos: Vec<Vec3<T>>,
    pub(super) local_rot: Vec<Quat<T>>,
    pub(super) local_scale: Vec<Vec3<T>>,
    pub(super) world: Vec<Mat4<T>>,
    pub(super) world_rot: Vec<Quat<T>>,
    pub(super) dirty: Vec<bool>,
    pub(super) meta: Vec<Meta>,
    roots: Vec<u32>,
    free: Vec<u32>,
    /// Parents-before-children order of the live nodes (depth-first, sibling order).
    order: Vec<u32>,
    order_stale: bool,
    any_dirty: bool,
    alive_count: usize,
}

impl<T: Real> Hierarchy<T> {
    /// An empty hierarchy.
    #[must_use]
    pub fn new() -> Self {
        Self {
            parent: Vec::new(),
            local_pos: Vec::new(),
            local_rot: Vec::new(),
            local_scale: Vec::new(),
            world: Vec::new(),
            world_rot: Vec::new(),
            dirty: Vec::new(),
            meta: Vec::new(),
            roots: Vec::new(),
            free: Vec::new(),
            order: Vec::new(),
            order_stale: false,
            any_dirty: false,
            alive_count: 0,
        }
    }

    /// Number of live nodes.
    #[must_use]
    pub fn len(&self) -> usize {
        self.alive_count
    }

    /// True when there are no live nodes.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.alive_count == 0
    }

    /// Number of slots (live and free): the length of [`Self::world_matrices`].
    #[must_use]
    pub fn slot_count(&self) -> usize {
        self.parent.len()
    }

    /// The slot index of `id` if it names a live node, else an error naming `arg`.
    pub fn index(&self, id: NodeId, arg: &'static str) -> Result<usize> {
        let i = id.index as usize;
        match self.meta.get(i) {
            Some(m) if m.alive && m.generation == id.generation => Ok(i),
            _ => Err(Error::Invalid {
                arg,
                detail: "the object has been destroyed".into(),
            }),
        }
    }

    /// True when `id` names a live node.
    #[must_use]
    pub fn is_alive(&self, id: NodeId) -> bool {
        self.index(id, "id").is_ok()
    }

    /// The id of the live node in slot `index`, if any.
    #[must_use]
    pub fn id_at(&self, index: usize) -> Option<NodeId> {
        self.meta.get(index).filter(|m| m.alive).map(|m| NodeId {
            index: index as u32,
            generation: m.generation,
        })
    }

    fn id_of(&self, i: usize) -> NodeId {
        NodeId {
            index: i as u32,
            generation: self.meta[i].generation,
        }
    }

    /// Creates a node named `name` with the identity local transform, as the last child of
    /// `parent` (or the last root). Reuses a destroyed node's slot under a new generation.
    pub fn create(&mut self, name: &str, parent: Option<NodeId>) -> Result<NodeId> {
        let p = match parent {
            Some(p) => self.index(p, "parent")? as u32,
            None => NONE,
        };
        let i = match self.free.pop() {
            Some(i) => {
                let i = i as usize;
                self.parent[i] = p;
                self.local_pos[i] = Vec3::zero();
                self.local_rot[i] = Quat::identity();
                self.local_scale[i] = Vec3::splat(T::one());
                self.dirty[i] = true;
                let m = &mut self.meta[i];
                m.name = name.to_owned();
                m.active = true;
                m.alive = true;
                m.children.clear();
                i
            }
            None => {
                self.parent.push(p);
                self.local_pos.push(Vec3::zero());
                self.local_rot.push(Quat::identity());
                self.local_scale.push(Vec3::splat(T::one()));
                self.world.push(Mat4::identity());
                self.world_rot.push(Quat::identity());
                self.dirty.push(true);
                self.meta.push(Meta {
                    name: name.to_owned(),
                    active: true,
                    alive: true,
                    generation: 0,
                    children: Vec::new(),
                });
                self.parent.len() - 1
            }
        };
        if p == NONE {
            self.roots.push(i as u32);
        } else {
            self.meta[p as usize].children.push(i as u32);
        }
        self.any_dirty = true;
        self.order_stale = true;
        self.alive_count += 1;
        Ok(self.id_of(i))
    }

    /// Destroys `id` and its whole subtree (as Unity's `Destroy` does). Their ids become
    /// invalid; their rows of [`Self::world_matrices`] are set to NaN.
    pub fn destroy(&mut self, id: NodeId) -> Result<()> {
        let i = self.index(id, "object")?;
        self.detach(i);
        let mut stack = vec![i as u32];
        while let Some(j) = stack.pop() {
            let j = j as usize;
            let m = &mut self.meta[j];
            stack.append(&mut m.children);
            m.alive = false;
            m.generation = m.generation.wrapping_add(1);
            m.name.clear();
            self.parent[j] = NONE;
            self.dirty[j] = false;
            self.world[j] = Mat4 { m: [T::nan(); 16] };
            self.world_rot[j] = Quat::new(T::nan(), T::nan(), T::nan(), T::nan());
            self.free.push(j as u32);
            self.alive_count -= 1;
        }
        self.order_stale = true;
        Ok(())
    }

    /// Removes slot `i` from its parent's children (or from the roots).
    fn detach(&mut self, i: usize) {
        let p = self.parent[i];
        let list = if p == NONE {
            &mut self.roots
        } else {
            &mut self.meta[p as usize].children
        };
        if let Some(k) = list.iter().position(|&c| c as usize == i) {
            list.remove(k);
        }
    }

    /// Moves `i` under `p` (or to the roots) as the last sibling, keeping its local values.
    /// Errors when `p` is `i` itself or one of its descendants (a cycle).
    pub(super) fn reparent_keep_local(&mut self, i: usize, p: Option<usize>) -> Result<()> {
        if let Some(p) = p {
            let mut a = p as u32;
            while a != NONE {
                if a as usize == i {
                    let what = if p == i {
                        "the object itself"
                    } else {
                        "one of its own descendants"
                    };
                    return Err(Error::Invalid {
                        arg: "parent",
                        detail: format!(
                            "cannot parent {:?} to {what} ({:?}): that would make a cycle",
                            self.meta[i].name, self.meta[p].name
                        ),
                    });
                }
                a = self.parent[a as usize];
            }
        }
        self.detach(i);
        match p {
            Some(p) => {
                self.parent[i] = p as u32;
                self.meta[p].children.push(i as u32);
            }
            None => {
                self.parent[i] = NONE;
                self.roots.push(i as u32);
            }
        }
        self.mark_dirty(i);
        self.order_stale = true;
        Ok(())
    }

    /// The parent of `id`, `None` for a root.
    pub fn parent(&self, id: NodeId) -> Result<Option<NodeId>> {
        let i = self.index(id, "object")?;
        let p = self.parent[i];
        Ok((p != NONE).then(|| self.id_of(p as usize)))
    }

    /// The children of `id` in sibling order.
    pub fn children(&self, id: NodeId) -> Result<Vec<NodeId>> {
        let i = self.index(id, "object")?;
        Ok(self.meta[i]
            .children
            .iter()
            .map(|&c| self.id_of(c as usize))
            .collect())
    }

    /// The root nodes in sibling order.
    #[must_use]
    pub fn roots(&self) -> Vec<NodeId> {
        self.roots.iter().map(|&c| self.id_of(c as usize)).collect()
    }

    fn siblings(&self, i: usize) -> &Vec<u32> {
        let p = self.parent[i];
        if p == NONE {
            &self.roots
        } else {
            &self.meta[p as usize].children
        }
    }

    /// Unity's `GetSiblingIndex`: the position of `id` among its parent's children.
    pub fn sibling_index(&self, id: NodeId) -> Result<usize> {
        let i = self.index(id, "object")?;
        Ok(self
            .siblings(i)
            .iter()
            .position(|&c| c as usize == i)
            .unwrap_or(0))
    }

    /// Unity's `SetSiblingIndex`: moves `id` to position `k` among its siblings (clamped to
    /// the last position, as Unity does).
    pub fn set_sibling_index(&mut self, id: NodeId, k: usize) -> Result<()> {
        let i = self.index(id, "object")?;
        let p = self.parent[i];
        let list = if p == NONE {
            &mut self.roots
        } else {
            &mut self.meta[p as usize].children
        };
        if let Some(old) = list.iter().position(|&c| c as usize == i) {
            list.remove(old);
            let k = k.min(list.len());
            list.insert(k, i as u32);
        }
        self.order_stale = true;
        Ok(())
    }

    /// The name of `id`.
    pub fn name(&self, id: NodeId) -> Result<&str> {
        let i = self.index(id, "object")?;
        Ok(&self.meta[i].name)
    }

    /// Renames `id`.
    pub fn set_name(&mut self, id: NodeId, name: &str) -> Result<()> {
        let i = self.index(id, "object")?;
        self.meta[i].name = name.to_owned();
        Ok(())
    }

    /// Unity's `activeSelf`.
    pub fn active_self(&self, id: NodeId) -> Result<bool> {
        Ok(self.meta[self.index(id, "object")?].active)
    }

    /// Unity's `SetActive`.
    pub fn set_active(&mut self, id: NodeId, active: bool) -> Result<()> {
        let i = self.index(id, "object")?;
        self.meta[i].active = active;
        Ok(())
    }

    /// Unity's `activeInHierarchy`: active and every ancestor active.
    pub fn active_in_hierarchy(&self, id: NodeId) -> Result<bool> {
        let mut a = self.index(id, "object")? as u32;
        while a != NONE {
            if !self.meta[a as usize].active {
                return Ok(false);
            }
            a = self.parent[a as usize];
        }
        Ok(true)
    }

    fn child_named(&self, list: &[u32], name: &str) -> Option<usize> {
        list.iter()
            .map(|&c| c as usize)
            .find(|&c| self.meta[c].name == name)
    }

    fn follow(&self, mut i: usize, rest: &str) -> Option<usize> {
        for part in rest.split('/').filter(|s| !s.is_empty()) {
            i = self.child_named(&self.meta[i].children, part)?;
        }
        Some(i)
    }

    /// Unity's `GameObject.Find`: a name, or a path of names separated by `/`
    /// (`"Cube/Sphere"`). Without a leading `/` the first name may be any node (searched
    /// depth-first in sibling order); with a leading `/` it must be a root. `None` when
    /// nothing matches.
    #[must_use]
    pub fn find(&self, path: &str) -> Option<NodeId> {
        let (root_only, path) = match path.strip_prefix('/') {
            Some(p) => (true, p),
            None => (false, path),
        };
        let (first, rest) = path.split_once('/').unwrap_or((path, ""));
        if root_only {
            let r = self.child_named(&self.roots, first)?;
            return self.follow(r, rest).map(|i| self.id_of(i));
        }
        let mut stack: Vec<u32> = self.roots.iter().rev().copied().collect();
        while let Some(j) = stack.pop() {
            let j = j as usize;
            if self.meta[j].name == first {
                if let Some(i) = self.follow(j, rest) {
                    return Some(self.id_of(i));
                }
            }
            stack.extend(self.meta[j].children.iter().rev());
        }
        None
    }

    /// Unity's `Transform.Find`: a child of `id` by name or by a relative path (`"A/B"`).
    pub fn find_child(&self, id: NodeId, path: &str) -> Result<Option<NodeId>> {
        let i = self.index(id, "object")?;
        Ok(self
            .follow(i, path)
            .filter(|&j| j != i)
            .map(|j| self.id_of(j)))
    }

    /// Marks `i` and its subtree dirty (stops at nodes already dirty, see the invariant).
    pub(super) fn mark_dirty(&mut self, i: usize) {
        self.any_dirty = true;
        if self.dirty[i] {
            return;
        }
        let mut stack = vec![i as u32];
        while let Some(j) = stack.pop() {
            let j = j as usize;
            if self.dirty[j] {
                continue;
            }
            self.dirty[j] = true;
            stack.extend_from_slice(&self.meta[j].children);
        }
    }

    /// Rebuilds the parents-first order. When every live node's parent has a smaller slot
    /// index (the usual case: objects created under existing parents), that order is the
    /// slot order, which walks memory sequentially; otherwise it is depth-first.
    fn refresh_order(&mut self) {
        if !self.order_stale {
            return;
        }
        self.order.clear();
        let topological = (0..self.parent.len()).all(|i| {
            !self.meta[i].alive || self.parent[i] == NONE || (self.parent[i] as usize) < i
        });
        if topological {
            self.order
                .extend((0..self.parent.len() as u32).filter(|&i| self.meta[i as usize].alive));
            self.order_stale = false;
            return;
        }
        let mut stack: Vec<u32> = self.roots.iter().rev().copied().collect();
        while let Some(j) = stack.pop() {
            self.order.push(j);
            stack.extend(self.meta[j as usize].children.iter().rev());
        }
        self.order_stale = false;
    }

    /// Recomputes slot `i` from its (clean) parent: `world = parent.world · TRS(local)`,
    /// `world_rot = parent.world_rot ⊗ local_rot` (docs/unity-semantics.md §5.1). Both matrices are
    /// affine (last row 0 0 0 1), so the product is the 3x3 product plus `A·t + t_p`: 36
    /// multiplications instead of 64, the same values as the full `Mat4` product.
    #[inline(always)]
    fn recompute(&mut self, i: usize) {
        let local = trs(self.local_pos[i], self.local_rot[i], self.local_scale[i]);
        let p = self.parent[i];
        if p == NONE {
            self.world[i] = local;
            self.world_rot[i] = self.local_rot[i];
        } else {
            let p = p as usize;
            let a = &self.world[p].m;
            let b = &local.m;
            let mut m = [T::zero(); 16];
            for c in 0..4 {
                for r in 0..3 {
                    m[r + 4 * c] =
                        a[r] * b[4 * c] + a[r + 4] * b[1 + 4 * c] + a[r + 8] * b[2 + 4 * c];
                }
            }
            m[12] += a[12];
            m[13] += a[13];
            m[14] += a[14];
            m[15] = T::one();
            self.world[i] = Mat4 { m };
            self.world_rot[i] = self.world_rot[p] * self.local_rot[i];
        }
        self.dirty[i] = false;
    }

    /// Makes the world matrix of slot `i` valid by recomputing its dirty ancestors, top
    /// down: O(depth), the rest of the tree untouched.
    pub(super) fn ensure(&mut self, i: usize) {
        if !self.dirty[i] {
            return;
        }
        let mut chain = vec![i];
        let mut p = self.parent[i];
        while p != NONE && self.dirty[p as usize] {
            chain.push(p as usize);
            p = self.parent[p as usize];
        }
        for &j in chain.iter().rev() {
            self.recompute(j);
        }
    }

    /// Updates every dirty world matrix in one pass over the tree in parents-first order.
    /// Returns the number of nodes recomputed.
    pub fn propagate(&mut self) -> usize {
        if !self.any_dirty {
            return 0;
        }
        self.refresh_order();
        let order = core::mem::take(&mut self.order);
        let mut n = 0;
        for &j in &order {
            let j = j as usize;
            if self.dirty[j] {
                self.recompute(j);
                n += 1;
            }
        }
        self.order = order;
        self.any_dirty = false;
        n
    }

    /// Every slot's world matrix after [`Self::propagate`]; rows of free (destroyed)
    /// slots are NaN. Index with [`NodeId::index`].
    pub fn world_matrices(&mut self) -> &[Mat4<T>] {
        self.propagate();
        &self.world
    }

    /// Sets the local position, rotation and scale of many live slots at once. Validates
    /// everything first (live slots, finite values, non-zero rotations) and changes nothing
    /// on error. Rotations are normalised, as the single setters do.
    pub fn set_local_trs_batch(
        &mut self,
        indices: &[usize],
        positions: &[Vec3<T>],
        rotations: &[Quat<T>],
        scales: &[Vec3<T>],
    ) -> Result<()> {
        let n = indices.len();
        if positions.len() != n || rotations.len() != n || scales.len() != n {
            return Err(Error::Invalid {
                arg: "positions/rotations/scales",
                detail: format!(
                    "lengths {}, {}, {} differ from the {n} indices",
                    positions.len(),
                    rotations.len(),
                    scales.len()
                ),
            });
        }
        for (k, &i) in indices.iter().enumerate() {
            if !self.meta.get(i).is_some_and(|m| m.alive) {
                return Err(Error::Invalid {
                    arg: "indices",
                    detail: format!("indices[{k}] = {i} is not a live node"),
                });
            }
            if !positions[k].is_finite() {
                return Err(Error::NonFinite { arg: "positions" });
            }
            if !scales[k].is_finite() {
                return Err(Error::NonFinite { arg: "scales" });
            }
            super::transform::check_rotation(rotations[k], "rotations")?;
        }
        // Large batches: flag the nodes, then close the flags downward in one sequential
        // pass (cheaper than a depth-first marking walk per subtree over scattered memory).
        let closure = indices.len() * 16 >= self.alive_count;
        for (k, &i) in indices.iter().enumerate() {
            self.local_pos[i] = positions[k];
            self.local_rot[i] = rotations[k] * (T::one() / rotations[k].norm());
            self.local_scale[i] = scales[k];
            if closure {
                self.dirty[i] = true;
            } else {
                self.mark_dirty(i);
            }
        }
        if closure && n > 0 {
            self.refresh_order();
            for &j in &self.order {
                let p = self.parent[j as usize];
                if p != NONE && self.dirty[p as usize] {
                    self.dirty[j as usize] = true;
                }
            }
            self.any_dirty = true;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tree() -> (Hierarchy<f64>, Vec<NodeId>) {
        let mut h = Hierarchy::new();
        let a = h.create("A", None).unwrap();
        let b = h.create("B", Some(a)).unwrap();
        let c = h.create("C", Some(b)).unwrap();
        let d = h.create("D", Some(a)).unwrap();
        (h, vec![a, b, c, d])
    }

    #[test]
    fn cycles_are_rejected() {
        let (mut h, n) = tree();
        assert!(h.reparent_keep_local(0, Some(0)).is_err());
        assert!(h.reparent_keep_local(0, Some(2)).is_err());
        assert!(h.reparent_keep_local(2, Some(3)).is_ok());
        assert_eq!(h.parent(n[2]).unwrap(), Some(n[3]));
    }

    #[test]
    fn destroy_invalidates_subtree_and_reuses_slots() {
        let (mut h, n) = tree();
        h.destroy(n[1]).unwrap();
        assert!(!h.is_alive(n[1]) && !h.is_alive(n[2]) && h.is_alive(n[3]));
        assert_eq!(h.children(n[0]).unwrap(), vec![n[3]]);
        assert_eq!(h.len(), 2);
        let e = h.create("E", None).unwrap();
        assert!(e.index == n[1].index || e.index == n[2].index);
        assert_ne!(e, n[1]);
        assert!(!h.is_alive(n[1]) && !h.is_alive(n[2]));
        let free = if e.index == n[1].index { n[2] } else { n[1] };
        assert!(h.world_matrices()[free.index as usize].m[0].is_nan());
    }

    #[test]
    fn find_by_name_and_path() {
        let (h, n) = tree();
        assert_eq!(h.find("C"), Some(n[2]));
        assert_eq!(h.find("A/B/C"), Some(n[2]));
        assert_eq!(h.find("B/C"), Some(n[2]));
        assert_eq!(h.find("/B/C"), None);
        assert_eq!(h.find("/A/D"), Some(n[3]));
        assert_eq!(h.find_child(n[0], "B/C").unwrap(), Some(n[2]));
        assert_eq!(h.find_child(n[0], "C").unwrap(), None);
    }

    #[test]
    fn sibling_order() {
        let (mut h, n) = tree();
        assert_eq!(h.sibling_index(n[3]).unwrap(), 1);
        h.set_sibling_index(n[3], 0).unwrap();
        assert_eq!(h.children(n[0]).unwrap(), vec![n[3], n[1]]);
        h.set_sibling_index(n[3], 99).unwrap();
        assert_eq!(h.children(n[0]).unwrap(), vec![n[1], n[3]]);
    }

    #[test]
    fn propagation_matches_chain_product() {
        let (mut h, n) = tree();
        let vals: [(f64, f64, f64); 4] = [
            (1.0, 2.0, 3.0),
            (0.5, -1.0, 2.0),
            (3.0, 0.0, -1.0),
            (0.0, 1.0, 1.0),
        ];
        for (k, &(x, y, z)) in vals.iter().enumerate() {
            let q = Quat::from_axis_angle(
                Vec3::new(x, y, z) * (1.0 / (x * x + y * y + z * z).sqrt()),
                0.3 * k as f64 + 0.1,
            );
            h.set_local_trs(
                n[k],
                Vec3::new(x, y, z),
                q,
                Vec3::new(1.0 + x.abs(), 2.0, 0.5),
            )
            .unwrap();
        }
        assert_eq!(h.propagate(), 4);
        assert_eq!(h.propagate(), 0);
        let l = |k: usize| trs(h.local_pos[k], h.local_rot[k], h.local_scale[k]);
        let want = l(0) * l(1) * l(2);
        assert!(h.world[2].max_abs_diff(&want) < 1e-12);
        // Changing the root dirties everything below it, and only that.
        h.set_local_position(n[1], Vec3::zero()).unwrap();
        assert_eq!(h.propagate(), 2);
    }
}
