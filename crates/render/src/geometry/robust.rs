//! Robust secondary rays: offset the origin along the geometric normal by a bound on the error
//! of the hit point, instead of one global epsilon (see `spec/robustness.md`).
//!
//! Each shape reports, with its surface point, an absolute per-axis error bound `p_err` (world
//! units) that covers both the rounding of `origin + t * dir` and the tolerance of its own root
//! solver (relative to the shape's own size, so the bound scales with the scene). A secondary
//! ray starts at `p + ng * dot(|ng|, p_err)` on the side its direction goes to, then is pushed one
//! more ulp outward; it is then traced from `t > 0`, so it cannot find the surface it left
//! (the surface is farther than its own error bound from the new origin).

use glam::DVec3;

use super::Ray;

/// Unit roundoff of f64 (half an ulp of 1).
pub const UNIT_ROUNDOFF: f64 = f64::EPSILON * 0.5;

/// `gamma(n) = n u / (1 - n u)`: the classic bound on the relative error of `n` rounded
/// operations (Higham), as used by pbrt.
#[inline]
pub fn gamma(n: u32) -> f64 {
    let nu = n as f64 * UNIT_ROUNDOFF;
    nu / (1.0 - nu)
}

/// Error bound of a point computed as `origin + t * dir`, per axis, when `t` itself carries a
/// relative error of `t_rel` (from the shape's solver).
#[inline]
pub fn ray_point_error(ray: &Ray, t: f64, t_rel: f64) -> DVec3 {
    let td = (ray.dir * t).abs();
    (ray.origin.abs() + td) * gamma(3) + td * t_rel
}

/// Error bound of a point known to lie on a surface up to `abs` world units (e.g. a solver's
/// tolerance relative to the size of the shape) plus the rounding of its own coordinates.
#[inline]
pub fn point_error(p: DVec3, abs: f64) -> DVec3 {
    p.abs() * gamma(4) + DVec3::splat(abs)
}

/// Spawns a ray leaving surface point `p` (error bound `p_err`, unit geometric normal `ng` on
/// either side) in direction `dir`, offset so that it starts outside the error region on the
/// side `dir` points to.
#[inline]
pub fn spawn(p: DVec3, p_err: DVec3, ng: DVec3, dir: DVec3) -> Ray {
    Ray::new(offset_origin(p, p_err, ng, dir), dir)
}

/// The offset origin used by [`spawn`]. Always inlined, with `away`: plain `inline` costs
/// +0.6% instructions on the benchmark (callgrind).
#[inline(always)]
pub fn offset_origin(p: DVec3, p_err: DVec3, ng: DVec3, dir: DVec3) -> DVec3 {
    let d = ng.abs().dot(p_err);
    let mut offset = ng * d;
    if dir.dot(ng) < 0.0 {
        offset = -offset;
    }
    let o = p + offset;
    // Round away from p so that the addition's own rounding cannot pull the origin back.
    DVec3::new(
        away(o.x, offset.x),
        away(o.y, offset.y),
        away(o.z, offset.z),
    )
}

/// `x` moved one ulp in the direction of `offset`'s sign (unchanged for a zero offset).
#[inline(always)]
fn away(x: f64, offset: f64) -> f64 {
    if offset > 0.0 {
        x.next_up()
    } else if offset < 0.0 {
        x.next_down()
    } else {
        x
    }
}

/// Spawns a shadow ray from `p` toward the point `target`; the ray's `t` runs to 1 at the
/// target (the returned `t_max` stops just short of it, relative to the distance).
#[inline]
pub fn spawn_to(p: DVec3, p_err: DVec3, ng: DVec3, target: DVec3) -> (Ray, f64) {
    let o = offset_origin(p, p_err, ng, target - p);
    (Ray::new(o, target - o), 1.0 - 1e-9)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spawn_goes_to_the_side_of_the_direction() {
        let ng = DVec3::Z;
        let p = DVec3::new(3.0, 4.0, 5.0);
        let err = DVec3::splat(1e-12);
        assert!(spawn(p, err, ng, DVec3::new(0.3, 0.0, 1.0)).origin.z > p.z);
        assert!(spawn(p, err, ng, DVec3::new(0.3, 0.0, -1.0)).origin.z < p.z);
        assert!(spawn(p, err, -ng, DVec3::new(0.3, 0.0, 1.0)).origin.z > p.z);
    }
}
