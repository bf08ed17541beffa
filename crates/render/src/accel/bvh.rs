//! A bounding volume hierarchy: built with the binned surface area heuristic as a binary tree
//! ([`build`](super::build)), collapsed into 4-wide nodes with f32 boxes ([`wide`](super::wide))
//! for traversal. It is itself a [`Shape`] (a list of shapes is their union), so lists nest and
//! the integrator holds one.

use arrayvec::ArrayVec;
use glam::DVec3;

use super::build::{build_node, BuildPrim, Node2};
use super::wide::{collapse, f32_down, f32_up, Node4, WideRay, EMPTY};
use super::{union_crossings, Nearest};
use crate::geometry::{Aabb, Ray};
use crate::shape::{Hit, Occlusion, Shape};

/// Traversal stack depth; deeper trees (degenerate input) recurse instead.
const STACK: usize = 64;

/// A BVH over owned shapes.
pub struct Bvh {
    nodes: Vec<Node4>,
    prims: Vec<Box<dyn Shape>>,
    bounds: Aabb,
}

impl Bvh {
    /// Builds the hierarchy. Shapes with empty bounds are dropped (they cannot be hit).
    pub fn new(shapes: Vec<Box<dyn Shape>>) -> Self {
        let mut build: Vec<BuildPrim> = shapes
            .iter()
            .enumerate()
            .filter_map(|(index, s)| {
                let bounds = s.bounds();
                (!bounds.is_empty()).then(|| BuildPrim {
                    bounds,
                    centroid: bounds.center(),
                    index,
                })
            })
            .collect();
        if build.is_empty() {
            return Bvh {
                nodes: collapse(&[]),
                prims: Vec::new(),
                bounds: Aabb::EMPTY,
            };
        }
        let mut bin: Vec<Node2> = Vec::with_capacity(2 * build.len());
        let n = build.len();
        build_node(&mut build, 0, n, &mut bin);
        let bounds = bin[0].bounds;
        // Reorder the primitives to match the leaves.
        let mut slots: Vec<Option<Box<dyn Shape>>> = shapes.into_iter().map(Some).collect();
        let prims = build
            .iter()
            .map(|b| {
                slots[b.index]
                    .take()
                    .expect("each primitive is placed once")
            })
            .collect();
        Bvh {
            nodes: collapse(&bin),
            prims,
            bounds,
        }
    }

    /// The leaf that blocks the ray in `(t_min, t_max)`, if any: shadow rays remember it and
    /// test it first next time.
    pub fn occluder(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<&dyn Shape> {
        Shape::occluder(self, ray, t_min, t_max).blocker(self)
    }

    /// Number of (4-wide) nodes (for statistics).
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// The primitives in leaf order.
    pub fn prims(&self) -> &[Box<dyn Shape>] {
        &self.prims
    }

    /// Visits the leaves whose boxes the ray meets within `(t_min, t_max)`, nearest box first;
    /// `visit(prim, t_max)` returns the new `t_max` (shrinks for closest-hit) or `None` to stop.
    /// Pushed subtrees keep their entry distance and are skipped once a closer hit is known.
    #[inline]
    fn traverse<'a>(
        &'a self,
        ray: &Ray,
        t_min: f64,
        mut t_max: f64,
        mut visit: impl FnMut(&'a dyn Shape, f64) -> Option<f64>,
    ) {
        if self.prims.is_empty() {
            return;
        }
        let q = WideRay::new(ray);
        let tmin32 = f32_down(t_min);
        // (node, entry distance); ArrayVec leaves the slots uninitialised (no 512-byte clear
        // per ray, which cost as much as a node test).
        let mut stack: ArrayVec<(u32, f32), STACK> = ArrayVec::new();
        stack.push((0, f32::NEG_INFINITY));
        while let Some((node, t_enter)) = stack.pop() {
            let tmax32 = f32_up(t_max);
            if t_enter > tmax32 {
                continue;
            }
            let nd = &self.nodes[node as usize];
            let t = q.test(nd, tmin32, tmax32);
            // Hit lanes, sorted by entry distance (at most four: insertion sort).
            let mut order = [(0usize, 0f32); 4];
            let mut n = 0;
            for (l, &tl) in t.iter().enumerate() {
                if tl != f32::INFINITY && nd.child[l] != EMPTY {
                    let mut i = n;
                    while i > 0 && order[i - 1].1 > tl {
                        order[i] = order[i - 1];
                        i -= 1;
                    }
                    order[i] = (l, tl);
                    n += 1;
                }
            }
            // Leaves first, nearest first; interior children pushed far-to-near.
            for &(l, _) in &order[..n] {
                let count = nd.count[l] as usize;
                if count > 0 {
                    let first = nd.child[l] as usize;
                    for p in &self.prims[first..first + count] {
                        match visit(p.as_ref(), t_max) {
                            Some(t) => t_max = t,
                            None => return,
                        }
                    }
                }
            }
            for &(l, tl) in order[..n].iter().rev() {
                if nd.count[l] == 0 && stack.try_push((nd.child[l], tl)).is_err() {
                    self.traverse_from(nd.child[l] as usize, &q, t_min, &mut t_max, &mut visit);
                }
            }
        }
    }

    /// Recursive traversal for subtrees deeper than the stack.
    fn traverse_from<'a>(
        &'a self,
        node: usize,
        q: &WideRay,
        t_min: f64,
        t_max: &mut f64,
        visit: &mut impl FnMut(&'a dyn Shape, f64) -> Option<f64>,
    ) {
        let nd = &self.nodes[node];
        let t = q.test(nd, f32_down(t_min), f32_up(*t_max));
        for l in 0..4 {
            if t[l] == f32::INFINITY || nd.child[l] == EMPTY {
                continue;
            }
            if nd.count[l] > 0 {
                let first = nd.child[l] as usize;
                for p in &self.prims[first..first + nd.count[l] as usize] {
                    if let Some(t) = visit(p.as_ref(), *t_max) {
                        *t_max = t;
                    }
                }
            } else {
                self.traverse_from(nd.child[l] as usize, q, t_min, t_max, visit);
            }
        }
    }
}

impl Shape for Bvh {
    fn bounds(&self) -> Aabb {
        self.bounds
    }

    fn intersect<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64) -> Option<Hit<'a>> {
        let mut near = Nearest::new(ray);
        self.traverse(ray, t_min, t_max, |p, t_max| {
            if let Some(h) = p.intersect(ray, t_min, t_max) {
                near.offer(h);
            }
            Some(near.limit(t_max))
        });
        near.into_hit()
    }

    fn occluded(&self, ray: &Ray, t_min: f64, t_max: f64) -> bool {
        !matches!(Shape::occluder(self, ray, t_min, t_max), Occlusion::Clear)
    }

    fn occluder<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64) -> Occlusion<'a> {
        let mut hit = Occlusion::Clear;
        self.traverse(ray, t_min, t_max, |p, t_max| {
            match p.occluder(ray, t_min, t_max).blocker(p) {
                None => Some(t_max),
                Some(leaf) => {
                    hit = Occlusion::By(leaf);
                    None
                }
            }
        });
        hit
    }

    fn intersect_all<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64, out: &mut Vec<Hit<'a>>) {
        // A list is the union of its members: merge their crossings by depth counting.
        let mut all: Vec<Hit<'a>> = Vec::new();
        let mut depth0 = 0i32;
        let mut tmp: Vec<Hit<'a>> = Vec::new();
        self.traverse(ray, f64::NEG_INFINITY, t_max, |p, t| {
            tmp.clear();
            p.intersect_all(ray, f64::NEG_INFINITY, t, &mut tmp);
            if let Some(first) = tmp.first() {
                if !first.entering {
                    depth0 += 1;
                }
            }
            all.extend_from_slice(&tmp);
            Some(t)
        });
        union_crossings(all, depth0, t_min, out);
    }

    fn contains(&self, p: DVec3) -> bool {
        self.prims.iter().any(|s| s.contains(p))
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>()
            + self.nodes.capacity() * std::mem::size_of::<Node4>()
            + self.prims.capacity() * std::mem::size_of::<Box<dyn Shape>>()
            + self.prims.iter().map(|p| p.memory_bytes()).sum::<usize>()
    }

    fn leaf_count(&self) -> usize {
        self.prims.iter().map(|p| p.leaf_count()).sum()
    }
}
