//! A bounding volume hierarchy built with the binned surface area heuristic. It is itself a
//! [`Shape`] (a list of shapes is their union), so lists nest and the integrator holds one.

use glam::DVec3;

use crate::geometry::{Aabb, Ray};
use crate::shape::{Hit, LocalSurface, MaterialId, Shape};

const BINS: usize = 16;
/// Leaves never hold more primitives than this (text: one glyph per leaf when SAH agrees).
const MAX_LEAF: usize = 4;
/// Cost of one traversal step relative to one primitive test.
const TRAVERSAL_COST: f64 = 0.5;
const STACK: usize = 64;

#[derive(Clone, Copy, Debug)]
struct Node {
    bounds: Aabb,
    /// Leaf: index of the first primitive; interior: index of the second child (the first
    /// child follows the node).
    index: u32,
    /// Number of primitives (0 for an interior node).
    count: u16,
    /// Split axis of an interior node.
    axis: u8,
}

/// A BVH over owned shapes.
pub struct Bvh {
    nodes: Vec<Node>,
    prims: Vec<Box<dyn Shape>>,
}

struct BuildPrim {
    bounds: Aabb,
    centroid: DVec3,
    index: usize,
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
        let mut nodes = Vec::with_capacity(2 * build.len().max(1));
        if build.is_empty() {
            nodes.push(Node {
                bounds: Aabb::EMPTY,
                index: 0,
                count: 0,
                axis: 0,
            });
            return Bvh {
                nodes,
                prims: Vec::new(),
            };
        }
        let n = build.len();
        build_node(&mut build, 0, n, &mut nodes);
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
        Bvh { nodes, prims }
    }

    /// Number of nodes (for statistics).
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// The primitives in leaf order.
    pub fn prims(&self) -> &[Box<dyn Shape>] {
        &self.prims
    }

    /// Visits the leaves whose boxes the ray meets within `(t_min, t_max)`, near first;
    /// `visit(prim, t_max)` returns the new `t_max` (shrinks for closest-hit) or `None` to stop.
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
        let inv = DVec3::ONE / ray.dir;
        let neg = [ray.dir.x < 0.0, ray.dir.y < 0.0, ray.dir.z < 0.0];
        let mut stack = [0u32; STACK];
        let mut sp = 0usize;
        let mut node = 0usize;
        loop {
            let nd = &self.nodes[node];
            if nd.bounds.hit_interval(ray, inv, t_min, t_max).is_some() {
                if nd.count > 0 {
                    let first = nd.index as usize;
                    for p in &self.prims[first..first + nd.count as usize] {
                        match visit(p.as_ref(), t_max) {
                            Some(t) => t_max = t,
                            None => return,
                        }
                    }
                } else {
                    // Visit the near child first.
                    let (near, far) = if neg[nd.axis as usize] {
                        (nd.index as usize, node + 1)
                    } else {
                        (node + 1, nd.index as usize)
                    };
                    if sp < STACK {
                        stack[sp] = far as u32;
                        sp += 1;
                        node = near;
                        continue;
                    }
                    // Depth beyond the stack (cannot happen with SAH on sane input): fall
                    // back to visiting both subtrees recursively.
                    self.traverse_from(near, ray, t_min, &mut t_max, &mut visit);
                    self.traverse_from(far, ray, t_min, &mut t_max, &mut visit);
                }
            }
            if sp == 0 {
                return;
            }
            sp -= 1;
            node = stack[sp] as usize;
        }
    }

    fn traverse_from<'a>(
        &'a self,
        node: usize,
        ray: &Ray,
        t_min: f64,
        t_max: &mut f64,
        visit: &mut impl FnMut(&'a dyn Shape, f64) -> Option<f64>,
    ) {
        let inv = DVec3::ONE / ray.dir;
        let nd = &self.nodes[node];
        if nd.bounds.hit_interval(ray, inv, t_min, *t_max).is_none() {
            return;
        }
        if nd.count > 0 {
            let first = nd.index as usize;
            for p in &self.prims[first..first + nd.count as usize] {
                if let Some(t) = visit(p.as_ref(), *t_max) {
                    *t_max = t;
                }
            }
        } else {
            self.traverse_from(node + 1, ray, t_min, t_max, visit);
            self.traverse_from(nd.index as usize, ray, t_min, t_max, visit);
        }
    }
}

fn build_node(prims: &mut [BuildPrim], start: usize, end: usize, nodes: &mut Vec<Node>) -> usize {
    let me = nodes.len();
    let slice = &prims[start..end];
    let bounds = slice.iter().fold(Aabb::EMPTY, |b, p| b.union(&p.bounds));
    nodes.push(Node {
        bounds,
        index: start as u32,
        count: (end - start) as u16,
        axis: 0,
    });
    let n = end - start;
    if n == 1 {
        return me;
    }
    let cb = slice
        .iter()
        .fold(Aabb::EMPTY, |b, p| b.union_point(p.centroid));
    let axis = cb.longest_axis();
    let (lo, hi) = (cb.min[axis], cb.max[axis]);
    let mid;
    if hi - lo <= 0.0 || !(hi - lo).is_finite() {
        // All centroids coincide: split in the middle of the list.
        if n <= MAX_LEAF {
            return me;
        }
        mid = start + n / 2;
    } else {
        // Binned SAH along the longest centroid axis.
        let mut bin_bounds = [Aabb::EMPTY; BINS];
        let mut bin_count = [0usize; BINS];
        let scale = BINS as f64 / (hi - lo);
        let bin_of = |c: f64| (((c - lo) * scale) as usize).min(BINS - 1);
        for p in slice {
            let b = bin_of(p.centroid[axis]);
            bin_count[b] += 1;
            bin_bounds[b] = bin_bounds[b].union(&p.bounds);
        }
        let mut left_area = [0.0; BINS];
        let mut left_count = [0usize; BINS];
        let (mut acc, mut cnt) = (Aabb::EMPTY, 0);
        for i in 0..BINS {
            acc = acc.union(&bin_bounds[i]);
            cnt += bin_count[i];
            left_area[i] = acc.surface_area();
            left_count[i] = cnt;
        }
        let (mut best, mut best_cost) = (0, f64::INFINITY);
        let (mut acc, mut cnt) = (Aabb::EMPTY, 0);
        for i in (1..BINS).rev() {
            acc = acc.union(&bin_bounds[i]);
            cnt += bin_count[i];
            let cost =
                left_area[i - 1] * left_count[i - 1] as f64 + acc.surface_area() * cnt as f64;
            if cost < best_cost && left_count[i - 1] > 0 && cnt > 0 {
                best_cost = cost;
                best = i;
            }
        }
        let area = bounds.surface_area();
        let leaf_cost = n as f64;
        let split_cost = TRAVERSAL_COST + if area > 0.0 { best_cost / area } else { 0.0 };
        if n <= MAX_LEAF && leaf_cost <= split_cost {
            return me;
        }
        if best == 0 {
            mid = start + n / 2;
            prims[start..end].select_nth_unstable_by(n / 2, |a, b| {
                a.centroid[axis].total_cmp(&b.centroid[axis])
            });
        } else {
            let mut i = start;
            for j in start..end {
                if bin_of(prims[j].centroid[axis]) < best {
                    prims.swap(i, j);
                    i += 1;
                }
            }
            mid = i;
        }
    }
    build_node(prims, start, mid, nodes);
    let right = build_node(prims, mid, end, nodes);
    nodes[me].index = right as u32;
    nodes[me].count = 0;
    nodes[me].axis = axis as u8;
    me
}

impl Shape for Bvh {
    fn bounds(&self) -> Aabb {
        self.nodes[0].bounds
    }

    fn intersect<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64) -> Option<Hit<'a>> {
        // Coincident surfaces (a glass box resting on the ground, embossed letters flush with
        // a face) give hits whose t differ by rounding only. Among those, an entering hit wins
        // over a leaving one, deterministically: a ray leaving glass where it touches the
        // ground sees the ground, whatever the rounding and the traversal order.
        let origin_scale =
            ray.origin.abs().max_element() / ray.dir.abs().max_element().max(f64::MIN_POSITIVE);
        let tol_of = |t: f64| 1e-12 * (t.abs() + origin_scale);
        let mut best: Option<Hit<'a>> = None;
        self.traverse(ray, t_min, t_max, |p, t_max| {
            if let Some(h) = p.intersect(ray, t_min, t_max) {
                let better = match &best {
                    None => true,
                    Some(b) => {
                        let tol = tol_of(b.t);
                        h.t < b.t - tol
                            || (h.t <= b.t + tol && h.entering && !b.entering)
                            || (h.t < b.t && (h.entering == b.entering))
                    }
                };
                if better {
                    best = Some(h);
                }
            }
            let b = best
                .as_ref()
                .map_or(t_max, |b| (b.t + tol_of(b.t)).min(t_max));
            Some(b)
        });
        best
    }

    fn occluded(&self, ray: &Ray, t_min: f64, t_max: f64) -> bool {
        let mut hit = false;
        self.traverse(ray, t_min, t_max, |p, t_max| {
            if p.occluded(ray, t_min, t_max) {
                hit = true;
                None
            } else {
                Some(t_max)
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
        all.sort_by(|a, b| a.t.total_cmp(&b.t));
        let mut depth = depth0;
        for h in all {
            let before = depth > 0;
            depth += if h.entering { 1 } else { -1 };
            let after = depth > 0;
            if before != after && h.t > t_min {
                out.push(h);
            }
        }
    }

    fn contains(&self, p: DVec3) -> bool {
        self.prims.iter().any(|s| s.contains(p))
    }

    fn surface(&self, ray: &Ray, hit: &Hit) -> LocalSurface {
        hit.leaf.surface(ray, hit)
    }

    fn material(&self) -> MaterialId {
        MaterialId::default()
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>()
            + self.nodes.capacity() * std::mem::size_of::<Node>()
            + self.prims.capacity() * std::mem::size_of::<Box<dyn Shape>>()
            + self.prims.iter().map(|p| p.memory_bytes()).sum::<usize>()
    }

    fn leaf_count(&self) -> usize {
        self.prims.iter().map(|p| p.leaf_count()).sum()
    }
}
