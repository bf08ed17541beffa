//! A placed prism: a shared prepared figure plus its placement.

use std::sync::Arc;

use glam::DVec3;
use kurbo::{Point, Vec2};

use crate::placement::LocalFrame;
use crate::{Aabb, Error, Hit, HitPart, Placement, PreparedFigure, Ray};

/// A placed prism: `Arc<PreparedFigure>` + placement (+ precomputed inverse). 112 bytes.
#[derive(Clone, Debug)]
pub struct PrismInstance {
    figure: Arc<PreparedFigure>,
    frame: LocalFrame,
    /// Kept boxed: only `placement()` and `bounds()` read it, and it would double the size.
    placement: Box<Placement>,
}

impl PrismInstance {
    /// Places a figure. Fails on non-finite or linearly dependent axes.
    pub fn new(figure: Arc<PreparedFigure>, placement: Placement) -> Result<Self, Error> {
        placement.validate()?;
        let frame = LocalFrame::new(&placement);
        if !(frame.row_u.is_finite() && frame.row_v.is_finite() && frame.row_w.is_finite()) {
            return Err(Error::DependentAxes {
                relative_det: placement.relative_det(),
            });
        }
        Ok(PrismInstance {
            figure,
            frame,
            placement: Box::new(placement),
        })
    }

    /// The shared figure.
    pub fn figure(&self) -> &Arc<PreparedFigure> {
        &self.figure
    }

    /// Where the instance sits.
    pub fn placement(&self) -> &Placement {
        &self.placement
    }

    /// The world → local map (local = glyph em `(u, v)`, depth fraction `w`).
    pub fn frame(&self) -> &LocalFrame {
        &self.frame
    }

    /// Tight world box (exact extremes of the outline under the placement, padded by a few ulps
    /// so that rounding never makes it smaller than the solid). Empty figure: `Aabb::EMPTY`.
    pub fn bounds(&self) -> Aabb {
        if self.figure.is_empty() {
            return Aabb::EMPTY;
        }
        let p = &*self.placement;
        let mut min = DVec3::ZERO;
        let mut max = DVec3::ZERO;
        for k in 0..3 {
            let dir = Vec2::new(p.x_axis[k], p.y_axis[k]);
            let (lo, hi) = self.figure.extent_along(dir);
            let z = p.z_axis[k];
            let lo = p.origin[k] + lo + z.min(0.0);
            let hi = p.origin[k] + hi + z.max(0.0);
            let pad = 1e-14 * (lo.abs().max(hi.abs()) + (hi - lo));
            min[k] = lo - pad;
            max[k] = hi + pad;
        }
        Aabb { min, max }
    }

    /// Nearest hit with `t` in `(t_min, t_max)`.
    pub fn intersect(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<Hit> {
        let l = self.frame.ray(ray);
        let mut first = None;
        crate::fast::intersect_local(&self.figure, &l, (t_min, t_max), true, &mut (), |h| {
            first = Some(h);
            false
        });
        first
    }

    /// Whether any crossing has `t` in `(t_min, t_max)` (shadow rays): the same answer as
    /// `intersect(..).is_some()`, often without searching for the nearest crossing.
    pub fn occluded(&self, ray: &Ray, t_min: f64, t_max: f64) -> bool {
        let l = self.frame.ray(ray);
        crate::fast::occluded_local(&self.figure, &l, (t_min, t_max))
    }

    /// Appends all crossings with `t` in `(t_min, t_max)` in increasing `t` (for CSG); they
    /// alternate enter/leave.
    pub fn intersect_all(&self, ray: &Ray, t_min: f64, t_max: f64, out: &mut Vec<Hit>) {
        let l = self.frame.ray(ray);
        crate::fast::intersect_local(&self.figure, &l, (t_min, t_max), false, &mut (), |h| {
            out.push(h);
            true
        });
    }

    /// [`PrismInstance::intersect`], also counting what the fast path did into `stats`.
    pub fn intersect_with_stats(
        &self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        stats: &mut crate::FastStats,
    ) -> Option<Hit> {
        let l = self.frame.ray(ray);
        let mut first = None;
        crate::fast::intersect_local(&self.figure, &l, (t_min, t_max), true, stats, |h| {
            first = Some(h);
            false
        });
        first
    }

    /// [`PrismInstance::intersect_all`], also counting what the fast path did into `stats`
    /// (a separate monomorphisation: the plain entry points carry no counters).
    pub fn intersect_all_with_stats(
        &self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        out: &mut Vec<Hit>,
        stats: &mut crate::FastStats,
    ) {
        let l = self.frame.ray(ray);
        crate::fast::intersect_local(&self.figure, &l, (t_min, t_max), false, stats, |h| {
            out.push(h);
            true
        });
    }

    /// Whether a world point is inside the closed solid (caps included).
    pub fn contains(&self, p: DVec3) -> bool {
        let l = self.frame.point(p);
        (0.0..=1.0).contains(&l.z) && self.figure.contains_2d(Point::new(l.x, l.y))
    }

    /// World-space unit OUTWARD normal at a hit (points out of the solid). Thus
    /// `dot(normal, ray.dir) < 0` iff `hit.entering` (up to an exactly grazing ray).
    pub fn normal(&self, ray: &Ray, hit: &Hit) -> DVec3 {
        let f = &self.frame;
        let n = match hit.part {
            HitPart::BaseCap => -f.row_w,
            HitPart::TopCap => f.row_w,
            HitPart::Side {
                contour,
                element,
                param,
            } => {
                let t = self.figure.tangent(contour, element, param);
                // Normals transform with the inverse transpose: n_world = M^-T (n_u, n_v, 0).
                f.row_u * t.y - f.row_v * t.x
            }
        };
        let m = n.abs().max_element();
        let n = if m > 0.0 && m.is_finite() {
            (n / m).normalize()
        } else {
            f.row_w.normalize_or_zero()
        };
        let s = n.dot(ray.dir);
        if (hit.entering && s > 0.0) || (!hit.entering && s < 0.0) {
            -n
        } else {
            n
        }
    }
}
