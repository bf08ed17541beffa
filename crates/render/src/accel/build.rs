//! The binned surface-area-heuristic build of a binary hierarchy, later collapsed into the
//! 4-wide nodes the traversal uses ([`super::wide`]).

use glam::DVec3;

use crate::geometry::Aabb;

const BINS: usize = 16;
/// Leaves never hold more primitives than this (text: one glyph per leaf when SAH agrees).
pub(super) const MAX_LEAF: usize = 4;
/// Cost of one traversal step relative to one primitive test.
const TRAVERSAL_COST: f64 = 0.5;

/// A node of the binary hierarchy.
#[derive(Clone, Copy, Debug)]
pub(super) struct Node2 {
    pub bounds: Aabb,
    /// Leaf: index of the first primitive; interior: index of the second child (the first
    /// child follows the node).
    pub index: u32,
    /// Number of primitives (0 for an interior node).
    pub count: u32,
}

/// A primitive during the build.
pub(super) struct BuildPrim {
    pub bounds: Aabb,
    pub centroid: DVec3,
    /// Index in the caller's list.
    pub index: usize,
}

/// Builds the subtree of `prims[start..end]` (reordering them) and returns its node index.
pub(super) fn build_node(
    prims: &mut [BuildPrim],
    start: usize,
    end: usize,
    nodes: &mut Vec<Node2>,
) -> usize {
    let me = nodes.len();
    let slice = &prims[start..end];
    let bounds = slice.iter().fold(Aabb::EMPTY, |b, p| b.union(&p.bounds));
    nodes.push(Node2 {
        bounds,
        index: start as u32,
        count: (end - start) as u32,
    });
    let n = end - start;
    if n == 1 {
        return me;
    }
    // Primitives nearly as large as the whole node (a ground plane, a back wall) would drag
    // their huge box into whichever half their centroid falls in, all the way down: put them
    // in a subtree of their own instead.
    let area = bounds.surface_area();
    let is_big = |p: &BuildPrim| p.bounds.surface_area() >= 0.25 * area;
    let big = slice.iter().filter(|p| is_big(p)).count();
    if big > 0 && big < n && n > 2 {
        let mut i = start;
        for j in start..end {
            if is_big(&prims[j]) {
                prims.swap(i, j);
                i += 1;
            }
        }
        build_node(prims, start, i, nodes);
        let right = build_node(prims, i, end, nodes);
        nodes[me].index = right as u32;
        nodes[me].count = 0;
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
    me
}
