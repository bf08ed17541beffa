//! Constructive solid geometry (SFF record 66): union, difference, intersection of two
//! operands, by interval logic over every crossing of the ray with each operand.

use glam::DVec3;

use super::{Hit, Shape};
use crate::geometry::{Aabb, Ray};

/// The boolean operation of a CSG node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CsgOp {
    /// Points in either operand.
    Union,
    /// Points in the first operand and not in the second.
    Difference,
    /// Points in both operands.
    Intersection,
}

impl CsgOp {
    #[inline]
    fn combine(self, a: bool, b: bool) -> bool {
        match self {
            CsgOp::Union => a || b,
            CsgOp::Difference => a && !b,
            CsgOp::Intersection => a && b,
        }
    }
}

/// A CSG node over two shapes (each may be a list, another CSG node, text...).
///
/// The state of the ray with respect to each operand is found by walking that operand's
/// crossings from `t = -inf` (where every bounded solid is "outside"), so no separate
/// point-in-solid query, with its own rounding, can disagree with the crossings.
pub struct Csg {
    op: CsgOp,
    a: Box<dyn Shape>,
    b: Box<dyn Shape>,
    bounds: Aabb,
}

impl Csg {
    /// Creates a node.
    pub fn new(op: CsgOp, a: Box<dyn Shape>, b: Box<dyn Shape>) -> Self {
        let (ba, bb) = (a.bounds(), b.bounds());
        let bounds = match op {
            CsgOp::Union => ba.union(&bb),
            CsgOp::Difference => ba,
            CsgOp::Intersection => ba.intersection(&bb),
        };
        Csg { op, a, b, bounds }
    }

    /// Calls `emit` for every boundary crossing of the combined solid in `(t_min, t_max)`, in
    /// increasing t; stops early when `emit` returns false.
    fn walk<'a>(
        &'a self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        mut emit: impl FnMut(Hit<'a>) -> bool,
    ) {
        let mut ha: Vec<Hit<'a>> = Vec::with_capacity(8);
        let mut hb: Vec<Hit<'a>> = Vec::with_capacity(8);
        self.a.intersect_all(ray, f64::NEG_INFINITY, t_max, &mut ha);
        if ha.is_empty() && self.op != CsgOp::Union {
            return;
        }
        self.b.intersect_all(ray, f64::NEG_INFINITY, t_max, &mut hb);
        // Initial states: a solid whose first crossing is a leaving one contains the ray start.
        let mut in_a = ha.first().is_some_and(|h| !h.entering);
        let mut in_b = hb.first().is_some_and(|h| !h.entering);
        let mut inside = self.op.combine(in_a, in_b);
        let (mut i, mut j) = (0, 0);
        while i < ha.len() || j < hb.len() {
            let take_a = j >= hb.len() || (i < ha.len() && ha[i].t <= hb[j].t);
            let mut h = if take_a {
                let h = ha[i];
                i += 1;
                in_a = h.entering;
                h
            } else {
                let h = hb[j];
                j += 1;
                in_b = h.entering;
                h
            };
            let now = self.op.combine(in_a, in_b);
            if now != inside {
                inside = now;
                if h.t > t_min {
                    if !take_a && self.op == CsgOp::Difference {
                        h.flipped = !h.flipped;
                    }
                    h.entering = now;
                    if !emit(h) {
                        return;
                    }
                }
            }
        }
    }
}

impl Shape for Csg {
    fn bounds(&self) -> Aabb {
        self.bounds
    }

    fn intersect<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64) -> Option<Hit<'a>> {
        let mut first = None;
        self.walk(ray, t_min, t_max, |h| {
            first = Some(h);
            false
        });
        first
    }

    fn intersect_all<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64, out: &mut Vec<Hit<'a>>) {
        self.walk(ray, t_min, t_max, |h| {
            out.push(h);
            true
        });
    }

    fn contains(&self, p: DVec3) -> bool {
        self.op.combine(self.a.contains(p), self.b.contains(p))
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>() + self.a.memory_bytes() + self.b.memory_bytes()
    }

    fn leaf_count(&self) -> usize {
        self.a.leaf_count() + self.b.leaf_count()
    }
}
