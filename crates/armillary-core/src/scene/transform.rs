//! Unity's `Transform` API on the node arena (docs/unity-semantics.md §5). Every function cites its
//! section.

use super::hierarchy::{Hierarchy, NONE};
use super::{NodeId, Space};
use crate::unity::quaternion as uq;
use crate::{Error, Mat3, Mat4, Quat, Real, Result, Vec3};

/// Rejects a non-finite or (near) zero quaternion used as a rotation.
pub(super) fn check_rotation<T: Real>(q: Quat<T>, arg: &'static str) -> Result<()> {
    if !q.is_finite() {
        return Err(Error::NonFinite { arg });
    }
    if q.norm() < T::lit(1e-6) {
        return Err(Error::ZeroLength { arg });
    }
    Ok(())
}

fn check_vec<T: Real>(v: Vec3<T>, arg: &'static str) -> Result<()> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(Error::NonFinite { arg })
    }
}

/// `1/s`, or 0 for `s = 0`: the guarded reciprocal for zero scale, a model
/// (docs/unity-semantics.md §5.1).
#[inline]
fn guarded_recip<T: Real>(s: T) -> T {
    if s == T::zero() {
        T::zero()
    } else {
        T::one() / s
    }
}

/// The guarded inverse of one level, `S⁻¹ · Rᵀ · T(−p)` with `1/0 → 0`, a model
/// (docs/unity-semantics.md §5.1).
fn inverse_trs<T: Real>(p: Vec3<T>, q: Quat<T>, s: Vec3<T>) -> Mat4<T> {
    let rt = q.to_mat3().transpose();
    let inv_s = [guarded_recip(s.x), guarded_recip(s.y), guarded_recip(s.z)];
    let rows = [0, 1, 2].map(|r| rt.row(r) * inv_s[r]);
    let a = Mat3::from_rows([rows[0].to_array(), rows[1].to_array(), rows[2].to_array()]);
    Mat4::from_mat3_translation(&a, -a.mul_vec(p))
}

/// `diag(Rᵀ · M)`: the model of docs/unity-semantics.md §5.3/§5.4 for a scale under rotation
/// `R` of the 3x3 block `M`.
fn diag_rt_m<T: Real>(r: &Mat3<T>, m: &Mat3<T>) -> Vec3<T> {
    Vec3::new(
        r.col(0).dot(m.col(0)),
        r.col(1).dot(m.col(1)),
        r.col(2).dot(m.col(2)),
    )
}

impl<T: Real> Hierarchy<T> {
    // ------------------------------------------------------------------ local values

    /// `localPosition` (docs/unity-semantics.md §5.1).
    pub fn local_position(&self, id: NodeId) -> Result<Vec3<T>> {
        Ok(self.local_pos[self.index(id, "object")?])
    }

    /// Sets `localPosition`; non-finite values are an error.
    pub fn set_local_position(&mut self, id: NodeId, p: Vec3<T>) -> Result<()> {
        let i = self.index(id, "object")?;
        check_vec(p, "local_position")?;
        self.local_pos[i] = p;
        self.mark_dirty(i);
        Ok(())
    }

    /// `localRotation` (docs/unity-semantics.md §5.1).
    pub fn local_rotation(&self, id: NodeId) -> Result<Quat<T>> {
        Ok(self.local_rot[self.index(id, "object")?])
    }

    /// Sets `localRotation`, normalised (the model of Unity's setter,
    /// docs/unity-semantics.md §5.1); a non-finite or zero quaternion is an error.
    pub fn set_local_rotation(&mut self, id: NodeId, q: Quat<T>) -> Result<()> {
        let i = self.index(id, "object")?;
        check_rotation(q, "local_rotation")?;
        self.local_rot[i] = q * (T::one() / q.norm());
        self.mark_dirty(i);
        Ok(())
    }

    /// `localScale` (docs/unity-semantics.md §5.3).
    pub fn local_scale(&self, id: NodeId) -> Result<Vec3<T>> {
        Ok(self.local_scale[self.index(id, "object")?])
    }

    /// Sets `localScale`. Zero and negative components are allowed (as in Unity);
    /// non-finite ones are an error.
    pub fn set_local_scale(&mut self, id: NodeId, s: Vec3<T>) -> Result<()> {
        let i = self.index(id, "object")?;
        check_vec(s, "local_scale")?;
        self.local_scale[i] = s;
        self.mark_dirty(i);
        Ok(())
    }

    /// Sets all three local values at once (checked like the single setters).
    pub fn set_local_trs(&mut self, id: NodeId, p: Vec3<T>, q: Quat<T>, s: Vec3<T>) -> Result<()> {
        let i = self.index(id, "object")?;
        check_vec(p, "local_position")?;
        check_rotation(q, "local_rotation")?;
        check_vec(s, "local_scale")?;
        self.local_pos[i] = p;
        self.local_rot[i] = q * (T::one() / q.norm());
        self.local_scale[i] = s;
        self.mark_dirty(i);
        Ok(())
    }

    // ------------------------------------------------------------------ world values

    /// `localToWorldMatrix = parent.localToWorldMatrix · TRS(local)`
    /// (docs/unity-semantics.md §5.1, §5.10).
    pub fn local_to_world(&mut self, id: NodeId) -> Result<Mat4<T>> {
        let i = self.index(id, "object")?;
        self.ensure(i);
        Ok(self.world[i])
    }

    /// `worldToLocalMatrix`: the product of the guarded per-level inverses
    /// `S⁻¹ Rᵀ T(−p)`, child first (docs/unity-semantics.md §5.1; the zero-scale guard
    /// `1/0 → 0` is that section's model). Equal to the inverse of [`Self::local_to_world`]
    /// when no scale is 0.
    pub fn world_to_local(&self, id: NodeId) -> Result<Mat4<T>> {
        let mut j = self.index(id, "object")? as u32;
        let mut acc = Mat4::identity();
        while j != NONE {
            let k = j as usize;
            acc = acc * inverse_trs(self.local_pos[k], self.local_rot[k], self.local_scale[k]);
            j = self.parent[k];
        }
        Ok(acc)
    }

    /// `worldToLocalMatrix` of the parent, identity for a root.
    fn parent_world_to_local(&self, i: usize) -> Mat4<T> {
        match self.parent[i] {
            NONE => Mat4::identity(),
            p => self
                .world_to_local(self.id_at(p as usize).expect("live parent"))
                .expect("live"),
        }
    }

    fn parent_rotation(&mut self, i: usize) -> Quat<T> {
        match self.parent[i] {
            NONE => Quat::identity(),
            p => {
                self.ensure(p as usize);
                self.world_rot[p as usize]
            }
        }
    }

    /// `position = localToWorldMatrix.GetPosition()` (docs/unity-semantics.md §5.1).
    pub fn position(&mut self, id: NodeId) -> Result<Vec3<T>> {
        Ok(self.local_to_world(id)?.translation())
    }

    /// `position = p` sets `localPosition = parent.InverseTransformPoint(p)`
    /// (docs/unity-semantics.md §5.1).
    pub fn set_position(&mut self, id: NodeId, p: Vec3<T>) -> Result<()> {
        let i = self.index(id, "object")?;
        check_vec(p, "position")?;
        let local = self.parent_world_to_local(i).transform_point3x4(p);
        self.local_pos[i] = local;
        self.mark_dirty(i);
        Ok(())
    }

    /// `rotation = parent.rotation ⊗ localRotation` (docs/unity-semantics.md §5.1).
    pub fn rotation(&mut self, id: NodeId) -> Result<Quat<T>> {
        let i = self.index(id, "object")?;
        self.ensure(i);
        Ok(self.world_rot[i])
    }

    /// `rotation = q` sets `localRotation = Inverse(parent.rotation) ⊗ q`, q normalised
    /// (docs/unity-semantics.md §5.1).
    pub fn set_rotation(&mut self, id: NodeId, q: Quat<T>) -> Result<()> {
        let i = self.index(id, "object")?;
        check_rotation(q, "rotation")?;
        let q = q * (T::one() / q.norm());
        let pr = self.parent_rotation(i);
        self.local_rot[i] = uq::inverse(pr) * q;
        self.mark_dirty(i);
        Ok(())
    }

    /// `lossyScale` (docs/unity-semantics.md §5.3, model): `diag(R(rotation)ᵀ · M)` with `M` the
    /// world 3x3. Exact without shear; an approximation when a non-uniformly scaled ancestor is
    /// rotated relative to its descendant (see [`Self::has_shear`]).
    pub fn lossy_scale(&mut self, id: NodeId) -> Result<Vec3<T>> {
        let m = self.local_to_world(id)?.upper3();
        let r = self.rotation(id)?.to_mat3();
        Ok(diag_rt_m(&r, &m))
    }

    /// True when the world 3x3 has non-orthogonal columns (shear, docs/unity-semantics.md §5.3):
    /// some pair has `|cᵢ·cⱼ| > √ε |cᵢ| |cⱼ|`. Then no `(position, rotation, scale)` reproduces the
    /// world matrix, `lossy_scale` is approximate and re-parenting cannot keep it exactly.
    pub fn has_shear(&mut self, id: NodeId) -> Result<bool> {
        let m = self.local_to_world(id)?.upper3();
        let tol = T::EPS.sqrt();
        let c = [m.col(0), m.col(1), m.col(2)];
        Ok([(0, 1), (0, 2), (1, 2)]
            .iter()
            .any(|&(a, b)| c[a].dot(c[b]).abs() > tol * c[a].length() * c[b].length()))
    }

    // ------------------------------------------------------------------ parenting

    /// `SetParent(parent, worldPositionStays)` (docs/unity-semantics.md §5.4). With
    /// `stays = false` the local values are kept. With `stays = true`:
    /// `localPosition = newParent.InverseTransformPoint(p)`,
    /// `localRotation = Inverse(newParent.rotation) ⊗ rotation`, and the model scale
    /// `diag(localRotationᵀ · (parentRS)⁻¹ · worldRS)`, with the guarded inverse.
    ///
    /// Returns whether the world matrix was kept: true when every element of the new world
    /// matrix is within `√ε · max(1, max|M|)` of the old one. False means the old world
    /// matrix cannot be expressed under the new parent by a TRS (shear, or a zero-scale
    /// parent), so the model's approximation was used — or, with `stays = false`, simply
    /// that the world pose changed. Cycles (parenting to itself or a descendant) are an
    /// error and change nothing.
    pub fn set_parent(&mut self, id: NodeId, parent: Option<NodeId>, stays: bool) -> Result<bool> {
        let i = self.index(id, "object")?;
        let p = match parent {
            Some(p) => Some(self.index(p, "parent")?),
            None => None,
        };
        self.ensure(i);
        let old = self.world[i];
        let old_rot = self.world_rot[i];
        self.reparent_keep_local(i, p)?;
        if stays {
            let (p_w2l, p_rot) = match p {
                Some(p) => {
                    self.ensure(p);
                    (
                        self.world_to_local(self.id_at(p).expect("live"))?,
                        self.world_rot[p],
                    )
                }
                None => (Mat4::identity(), Quat::identity()),
            };
            let lr = uq::inverse(p_rot) * old_rot;
            self.local_pos[i] = p_w2l.transform_point3x4(old.translation());
            self.local_rot[i] = lr * (T::one() / lr.norm());
            self.local_scale[i] = diag_rt_m(
                &self.local_rot[i].to_mat3(),
                &(p_w2l.upper3() * old.upper3()),
            );
            self.mark_dirty(i);
        }
        self.ensure(i);
        let tol = T::EPS.sqrt() * old.m.iter().fold(T::one(), |a, e| a.max(e.abs()));
        Ok(self.world[i].max_abs_diff(&old) <= tol)
    }

    // ------------------------------------------------------------------ point transforms

    /// `TransformPoint(p) = localToWorldMatrix.MultiplyPoint3x4(p)` (docs/unity-semantics.md §5.5).
    pub fn transform_point(&mut self, id: NodeId, p: Vec3<T>) -> Result<Vec3<T>> {
        Ok(self.local_to_world(id)?.transform_point3x4(p))
    }

    /// `InverseTransformPoint(p) = worldToLocalMatrix.MultiplyPoint3x4(p)`
    /// (docs/unity-semantics.md §5.5).
    pub fn inverse_transform_point(&self, id: NodeId, p: Vec3<T>) -> Result<Vec3<T>> {
        Ok(self.world_to_local(id)?.transform_point3x4(p))
    }

    /// `TransformDirection(d) = rotation * d`: rotation only, keeps length
    /// (docs/unity-semantics.md §5.5).
    pub fn transform_direction(&mut self, id: NodeId, d: Vec3<T>) -> Result<Vec3<T>> {
        Ok(self.rotation(id)?.rotate(d))
    }

    /// `InverseTransformDirection(d) = Inverse(rotation) * d` (docs/unity-semantics.md §5.5).
    pub fn inverse_transform_direction(&mut self, id: NodeId, d: Vec3<T>) -> Result<Vec3<T>> {
        Ok(uq::inverse(self.rotation(id)?).rotate(d))
    }

    /// `TransformVector(v) = localToWorldMatrix.MultiplyVector(v)`: rotation and scale
    /// (docs/unity-semantics.md §5.5).
    pub fn transform_vector(&mut self, id: NodeId, v: Vec3<T>) -> Result<Vec3<T>> {
        Ok(self.local_to_world(id)?.transform_vector(v))
    }

    /// `InverseTransformVector(v) = worldToLocalMatrix.MultiplyVector(v)`
    /// (docs/unity-semantics.md §5.5).
    pub fn inverse_transform_vector(&self, id: NodeId, v: Vec3<T>) -> Result<Vec3<T>> {
        Ok(self.world_to_local(id)?.transform_vector(v))
    }

    // ------------------------------------------------------------------ motions

    /// `Rotate(eulers, space)` (docs/unity-semantics.md §5.6): `e = Euler(eulers)`; Self:
    /// `localRotation = localRotation ⊗ e`; World:
    /// `rotation = rotation ⊗ (Inverse(rotation) ⊗ e ⊗ rotation)`.
    pub fn rotate_euler(&mut self, id: NodeId, eulers_deg: Vec3<T>, space: Space) -> Result<()> {
        let i = self.index(id, "object")?;
        check_vec(eulers_deg, "eulers")?;
        let e = uq::euler(eulers_deg);
        match space {
            Space::SelfSpace => {
                let q = self.local_rot[i] * e;
                self.set_local_rotation(id, q)
            }
            Space::World => {
                let r = self.rotation(id)?;
                self.set_rotation(id, r * (uq::inverse(r) * e * r))
            }
        }
    }

    /// `RotateAroundInternal(worldAxis, angle)` (docs/unity-semantics.md §5.6, model):
    /// `rotation = AngleAxis(angle, axis) ⊗ rotation`, the axis normalised.
    fn rotate_about_world_axis(&mut self, id: NodeId, axis: Vec3<T>, angle_deg: T) -> Result<()> {
        let r = self.rotation(id)?;
        self.set_rotation(id, uq::angle_axis(angle_deg, axis) * r)
    }

    /// `Rotate(axis, angle, space)` (docs/unity-semantics.md §5.6): Self turns about
    /// `TransformDirection(axis)`, World about `axis`. A zero axis does nothing (`AngleAxis` model:
    /// identity).
    pub fn rotate_axis(
        &mut self,
        id: NodeId,
        axis: Vec3<T>,
        angle_deg: T,
        space: Space,
    ) -> Result<()> {
        self.index(id, "object")?;
        check_vec(axis, "axis")?;
        if !angle_deg.is_finite() {
            return Err(Error::NonFinite { arg: "angle" });
        }
        let world_axis = match space {
            Space::SelfSpace => self.transform_direction(id, axis)?,
            Space::World => axis,
        };
        self.rotate_about_world_axis(id, world_axis, angle_deg)
    }

    /// `RotateAround(point, axis, angle)` (docs/unity-semantics.md §5.6):
    /// `position = point + AngleAxis(angle, axis) * (position − point)`, then the rotation
    /// turns by the same world-axis rotation.
    pub fn rotate_around(
        &mut self,
        id: NodeId,
        point: Vec3<T>,
        axis: Vec3<T>,
        angle_deg: T,
    ) -> Result<()> {
        self.index(id, "object")?;
        check_vec(point, "point")?;
        check_vec(axis, "axis")?;
        if !angle_deg.is_finite() {
            return Err(Error::NonFinite { arg: "angle" });
        }
        let pos = self.position(id)?;
        let q = uq::angle_axis(angle_deg, axis);
        self.set_position(id, point + q.rotate(pos - point))?;
        self.rotate_about_world_axis(id, axis, angle_deg)
    }

    /// `Translate(v, space)` (docs/unity-semantics.md §5.7): Self adds `TransformDirection(v)`
    /// (scale is ignored), World adds `v`.
    pub fn translate(&mut self, id: NodeId, v: Vec3<T>, space: Space) -> Result<()> {
        self.index(id, "object")?;
        check_vec(v, "translation")?;
        let d = match space {
            Space::SelfSpace => self.transform_direction(id, v)?,
            Space::World => v,
        };
        let p = self.position(id)?;
        self.set_position(id, p + d)
    }

    /// `Translate(v, relativeTo)` (docs/unity-semantics.md §5.7): adds
    /// `relativeTo.TransformDirection(v)`.
    pub fn translate_relative(
        &mut self,
        id: NodeId,
        v: Vec3<T>,
        relative_to: NodeId,
    ) -> Result<()> {
        self.index(id, "object")?;
        self.index(relative_to, "relative_to")?;
        check_vec(v, "translation")?;
        let d = self.transform_direction(relative_to, v)?;
        let p = self.position(id)?;
        self.set_position(id, p + d)
    }

    /// `LookAt(worldPosition, worldUp)` (docs/unity-semantics.md §5.8, model):
    /// `rotation = LookRotation(worldPosition − position, worldUp)`. When the target is at
    /// the object's position (direction shorter than 1e-5) the rotation is left unchanged
    /// (UNVERIFIED in Unity, which warns "Look rotation viewing vector is zero").
    pub fn look_at(&mut self, id: NodeId, target: Vec3<T>, world_up: Vec3<T>) -> Result<()> {
        self.index(id, "object")?;
        check_vec(target, "target")?;
        check_vec(world_up, "world_up")?;
        let d = target - self.position(id)?;
        if d.length() < T::lit(1e-5) {
            return Ok(());
        }
        self.set_rotation(id, uq::look_rotation(d, world_up))
    }

    /// `forward`, `right`, `up` getters (docs/unity-semantics.md §5.9): `rotation * axis`.
    pub fn axis(&mut self, id: NodeId, local_axis: Vec3<T>) -> Result<Vec3<T>> {
        self.transform_direction(id, local_axis)
    }

    /// `forward = v`: `rotation = LookRotation(v)` with world up (docs/unity-semantics.md §5.9).
    pub fn set_forward(&mut self, id: NodeId, v: Vec3<T>) -> Result<()> {
        check_vec(v, "forward")?;
        self.set_rotation(id, uq::look_rotation(v, Vec3::unit_y()))
    }

    /// `right = v`: `rotation = FromToRotation(Vector3.right, v)` (docs/unity-semantics.md §5.9).
    pub fn set_right(&mut self, id: NodeId, v: Vec3<T>) -> Result<()> {
        check_vec(v, "right")?;
        self.set_rotation(id, uq::from_to_rotation(Vec3::unit_x(), v))
    }

    /// `up = v`: `rotation = FromToRotation(Vector3.up, v)` (docs/unity-semantics.md §5.9).
    pub fn set_up(&mut self, id: NodeId, v: Vec3<T>) -> Result<()> {
        check_vec(v, "up")?;
        self.set_rotation(id, uq::from_to_rotation(Vec3::unit_y(), v))
    }

    /// World position, rotation and lossy scale of the live slot `index` (for recorders);
    /// `None` for a free slot.
    pub fn world_pose_at(&mut self, index: usize) -> Option<(Vec3<T>, Quat<T>, Vec3<T>)> {
        let id = self.id_at(index)?;
        let p = self.position(id).ok()?;
        let q = self.rotation(id).ok()?;
        let s = self.lossy_scale(id).ok()?;
        Some((p, q, s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::unity::quaternion::euler;

    fn v(x: f64, y: f64, z: f64) -> Vec3<f64> {
        Vec3::new(x, y, z)
    }

    /// docs/unity-semantics.md §5.1 parent P and child C.
    fn pc() -> (Hierarchy<f64>, NodeId, NodeId) {
        let mut h = Hierarchy::new();
        let p = h.create("P", None).unwrap();
        h.set_local_trs(
            p,
            v(1.0, 0.0, 0.0),
            euler(v(0.0, 90.0, 0.0)),
            v(2.0, 2.0, 2.0),
        )
        .unwrap();
        let c = h.create("C", Some(p)).unwrap();
        h.set_local_position(c, v(0.0, 0.0, 1.0)).unwrap();
        (h, p, c)
    }

    #[test]
    fn spec_5_1_matrices() {
        let (mut h, _, c) = pc();
        let l2w = Mat4::from_rows([
            [0.0, 0.0, 2.0, 3.0],
            [0.0, 2.0, 0.0, 0.0],
            [-2.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        assert!(h.local_to_world(c).unwrap().max_abs_diff(&l2w) < 1e-12);
        let w2l = Mat4::from_rows([
            [0.0, 0.0, -0.5, 0.0],
            [0.0, 0.5, 0.0, 0.0],
            [0.5, 0.0, 0.0, -1.5],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        assert!(h.world_to_local(c).unwrap().max_abs_diff(&w2l) < 1e-12);
        h.set_position(c, v(1.0, 0.0, 0.0)).unwrap();
        assert!(h.local_position(c).unwrap().max_abs_diff(Vec3::zero()) < 1e-12);
    }

    #[test]
    fn zero_scale_world_to_local_is_guarded() {
        let mut h = Hierarchy::<f64>::new();
        let a = h.create("A", None).unwrap();
        h.set_local_trs(a, v(1.0, 2.0, 3.0), Quat::identity(), v(2.0, 0.0, 4.0))
            .unwrap();
        let w2l = h.world_to_local(a).unwrap();
        assert!(w2l.is_finite());
        assert_eq!(w2l.get(1, 1), 0.0);
        assert_eq!(w2l.get(0, 0), 0.5);
        assert_eq!(w2l.get(1, 3), 0.0);
    }

    #[test]
    fn set_parent_stays_under_uniform_parent() {
        // docs/unity-semantics.md §5.4
        let mut h = Hierarchy::<f64>::new();
        let p = h.create("P", None).unwrap();
        h.set_local_trs(
            p,
            v(10.0, 0.0, 0.0),
            euler(v(0.0, 90.0, 0.0)),
            v(2.0, 2.0, 2.0),
        )
        .unwrap();
        let c = h.create("C", None).unwrap();
        h.set_local_trs(
            c,
            v(10.0, 0.0, 5.0),
            euler(v(0.0, 90.0, 0.0)),
            v(1.0, 1.0, 1.0),
        )
        .unwrap();
        assert!(h.set_parent(c, Some(p), true).unwrap());
        assert!(h.local_position(c).unwrap().max_abs_diff(v(-2.5, 0.0, 0.0)) < 1e-12);
        assert!(uq::angle(h.local_rotation(c).unwrap(), Quat::identity()) < 1e-9);
        assert!(h.local_scale(c).unwrap().max_abs_diff(v(0.5, 0.5, 0.5)) < 1e-12);
    }

    #[test]
    fn lossy_scale_model_and_shear() {
        let mut h = Hierarchy::<f64>::new();
        let p = h.create("P", None).unwrap();
        h.set_local_scale(p, v(2.0, 1.0, 1.0)).unwrap();
        let c = h.create("C", Some(p)).unwrap();
        h.set_local_rotation(c, euler(v(0.0, 0.0, 90.0))).unwrap();
        assert!(h.lossy_scale(c).unwrap().max_abs_diff(v(1.0, 2.0, 1.0)) < 1e-12);
        assert!(!h.has_shear(c).unwrap());
        h.set_local_rotation(c, euler(v(0.0, 0.0, 45.0))).unwrap();
        assert!(h.lossy_scale(c).unwrap().max_abs_diff(v(1.5, 1.5, 1.0)) < 1e-12);
        assert!(h.has_shear(c).unwrap());
    }
}
