//! Forward kinematics of a skeleton over many frames (motion capture, glTF skins).
//!
//! A skeleton is a list of joints in topological order (every parent before its
//! children). Joint `j` has a fixed `offset` (its rest translation from its parent) and,
//! per frame `f`, a local translation `t[f][j]` and a local rotation `r[f][j]`. Its local
//! transform is `T(offset + t) · R(r)` (BVH: the OFFSET plus the position channels, then the
//! rotation channels), and
//!
//! ```text
//! R_world[j] = R_world[p] · r[j]
//! P_world[j] = P_world[p] + R_world[p] (offset[j] + t[j])      (p = parent of j)
//! ```
//!
//! with roots (parent `None`) taking `R_world = r`, `P_world = offset + t`.

use crate::{Error, Quat, Real, Result, Vec3};

/// World positions `(frames × joints)`, row-major (`out[f * joints + j]`).
///
/// `parents[j]` must be `None` or `Some(p)` with `p < j`. `local_t` and `local_r` hold
/// `frames × joints` entries, frame-major. Rotations are normalised; a zero or non-finite
/// one is an error, as is a non-finite translation or offset.
///
/// # Examples
/// ```
/// use armillary_core::skeleton::fk::world_positions;
/// use armillary_core::{Quat, Vec3};
/// // A two-joint arm: the root turns 90° about z, the child sits 1 along x.
/// let parents = [None, Some(0)];
/// let offsets = [Vec3::zero(), Vec3::new(1.0, 0.0, 0.0)];
/// let r = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), std::f64::consts::FRAC_PI_2);
/// let p = world_positions(&parents, &offsets, &[Vec3::zero(); 2], &[r, Quat::identity()]).unwrap();
/// assert!(p[1].max_abs_diff(Vec3::new(0.0, 1.0, 0.0)) < 1e-15);
/// ```
pub fn world_positions<T: Real>(
    parents: &[Option<usize>],
    offsets: &[Vec3<T>],
    local_t: &[Vec3<T>],
    local_r: &[Quat<T>],
) -> Result<Vec<Vec3<T>>> {
    let n = parents.len();
    if offsets.len() != n {
        return Err(Error::Invalid {
            arg: "offsets",
            detail: format!("{} offsets for {n} joints", offsets.len()),
        });
    }
    if let Some(j) = parents
        .iter()
        .enumerate()
        .position(|(j, p)| matches!(p, Some(p) if *p >= j))
    {
        return Err(Error::Invalid {
            arg: "parents",
            detail: format!("joint {j} has a parent that does not come before it"),
        });
    }
    if offsets.iter().any(|v| !v.is_finite()) {
        return Err(Error::NonFinite { arg: "offsets" });
    }
    if n == 0 {
        if local_t.is_empty() && local_r.is_empty() {
            return Ok(vec![]);
        }
        return Err(Error::Invalid {
            arg: "local_translations",
            detail: "values given for a skeleton without joints".to_string(),
        });
    }
    if !local_t.len().is_multiple_of(n) || local_r.len() != local_t.len() {
        return Err(Error::Invalid {
            arg: "local_rotations",
            detail: format!(
                "{} translations and {} rotations are not frames × {n} joints",
                local_t.len(),
                local_r.len()
            ),
        });
    }
    if local_t.iter().any(|v| !v.is_finite()) {
        return Err(Error::NonFinite {
            arg: "local_translations",
        });
    }
    let mut out = Vec::with_capacity(local_t.len());
    let mut rot = vec![Quat::identity(); n];
    for (ft, fr) in local_t.chunks_exact(n).zip(local_r.chunks_exact(n)) {
        let base = out.len();
        for j in 0..n {
            let r = if fr[j].is_finite() {
                fr[j].try_normalize()
            } else {
                None
            }
            .ok_or(Error::ZeroLength {
                arg: "local_rotations",
            })?;
            let t = offsets[j] + ft[j];
            match parents[j] {
                None => {
                    rot[j] = r;
                    out.push(t);
                }
                Some(p) => {
                    rot[j] = rot[p] * r;
                    let pw = out[base + p] + rot[p].rotate(t);
                    out.push(pw);
                }
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chain_and_errors() {
        let parents = [None, Some(0), Some(1)];
        let offsets = [
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 2.0, 0.0),
            Vec3::new(0.0, 0.0, 3.0),
        ];
        let qx = Quat::from_axis_angle(Vec3::new(1.0, 0.0, 0.0), std::f64::consts::FRAC_PI_2);
        let t = [Vec3::zero(); 6];
        let r = [
            Quat::identity(),
            Quat::identity(),
            Quat::identity(),
            Quat::identity(),
            qx,
            Quat::identity(),
        ];
        let p = world_positions(&parents, &offsets, &t, &r).unwrap();
        assert!(p[2].max_abs_diff(Vec3::new(1.0, 2.0, 3.0)) < 1e-15);
        // frame 1: joint 1 turns 90° about x: its child's offset (0,0,3) -> (0,-3,0)
        assert!(p[5].max_abs_diff(Vec3::new(1.0, -1.0, 0.0)) < 1e-15);
        assert!(world_positions(&[Some(0)], &offsets[..1], &t[..1], &r[..1]).is_err());
        assert!(world_positions(&parents, &offsets, &t[..5], &r[..5]).is_err());
        let zero = [Quat::new(0.0, 0.0, 0.0, 0.0); 3];
        assert!(world_positions(&parents, &offsets, &t[..3], &zero).is_err());
    }
}
