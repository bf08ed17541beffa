//! One glyph of 3D text (SFF object 7): a prism from the prism core, sharing its prepared
//! figure with every other instance of the same glyph of the same font.

use std::sync::Arc;

use glam::DVec3;
use prismtext_prism::{HitPart, PreparedFigure, PrismInstance};

use super::{Hit, Leaf, LocalHit, LocalSurface, MaterialId, Shape};
use crate::geometry::{robust, Aabb, Ray};

/// Relative tolerance of the prism core's roots, as a fraction of the glyph's size: the spawn
/// offset of secondary rays covers it, so they never find the wall they leave.
const GLYPH_REL_TOLERANCE: f64 = 1e-9;

/// A placed glyph prism; its hits carry the prism's [`HitPart`] ([`LocalHit::Prism`]).
pub struct GlyphPrism {
    inst: PrismInstance,
    material: MaterialId,
    /// Absolute tolerance of hit points, world units (relative to the glyph's size).
    tol: f64,
    bounds: Aabb,
}

impl GlyphPrism {
    /// Wraps an instance.
    pub fn new(inst: PrismInstance, material: MaterialId) -> Self {
        let pl = inst.placement();
        let size = pl.x_axis.length() + pl.y_axis.length() + pl.z_axis.length();
        GlyphPrism {
            tol: size * GLYPH_REL_TOLERANCE,
            bounds: inst.bounds().padded(0.0),
            inst,
            material,
        }
    }

    /// The wrapped instance.
    pub fn instance(&self) -> &PrismInstance {
        &self.inst
    }

    /// The shared figure.
    pub fn figure(&self) -> &Arc<PreparedFigure> {
        self.inst.figure()
    }

    fn wrap<'a>(&'a self, h: prismtext_prism::Hit) -> Hit<'a> {
        Hit::new(h.t, h.entering, self, LocalHit::Prism(h.part))
    }
}

impl Shape for GlyphPrism {
    fn bounds(&self) -> Aabb {
        self.bounds
    }

    #[inline]
    fn intersect<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64) -> Option<Hit<'a>> {
        self.inst.intersect(ray, t_min, t_max).map(|h| self.wrap(h))
    }

    #[inline]
    fn occluded(&self, ray: &Ray, t_min: f64, t_max: f64) -> bool {
        self.inst.occluded(ray, t_min, t_max)
    }

    fn intersect_all<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64, out: &mut Vec<Hit<'a>>) {
        let mut hits = Vec::new();
        self.inst.intersect_all(ray, t_min, t_max, &mut hits);
        out.extend(hits.into_iter().map(|h| self.wrap(h)));
    }

    fn contains(&self, p: DVec3) -> bool {
        self.inst.contains(p)
    }

    fn memory_bytes(&self) -> usize {
        // The figure is shared: counted once per font glyph by the text builder.
        std::mem::size_of::<Self>()
    }
}

impl Leaf for GlyphPrism {
    fn surface(&self, ray: &Ray, hit: &Hit) -> LocalSurface {
        let ph = prismtext_prism::Hit {
            t: hit.t,
            // CSG rewrites `entering` for the combined solid; the prism's own flag is that
            // one undone by the flip.
            entering: hit.entering ^ hit.flipped,
            part: match hit.local {
                LocalHit::Prism(part) => part,
                _ => unreachable!("a glyph's hits carry their prism part"),
            },
        };
        let n = self.inst.normal(ray, &ph);
        // Re-project the point onto the part it hit, in the glyph's local frame: a cap point
        // gets w exactly 0 or 1, a wall point the outline's own (u, v) at the hit's curve
        // parameter. The point is then on the surface up to the rounding of the placement map.
        let mut local = self.inst.frame().point(ray.at(hit.t));
        match ph.part {
            HitPart::BaseCap => local.z = 0.0,
            HitPart::TopCap => local.z = 1.0,
            HitPart::Side {
                contour,
                element,
                param,
            } => {
                if let Some(seg) = self.inst.figure().segment(contour, element) {
                    use kurbo::ParamCurve;
                    let q = seg.to_path_seg().eval(param.clamp(0.0, 1.0));
                    local.x = q.x;
                    local.y = q.y;
                }
            }
        }
        let pl = self.inst.placement();
        let p = pl.to_world(local);
        let mag = pl.origin.abs()
            + pl.x_axis.abs() * local.x.abs()
            + pl.y_axis.abs() * local.y.abs()
            + pl.z_axis.abs() * local.z.abs();
        let p_err = mag * robust::gamma(8) + DVec3::splat(self.tol);
        LocalSurface {
            p,
            p_err,
            ng: n,
            ns: n,
        }
    }

    fn material(&self) -> MaterialId {
        self.material
    }
}
