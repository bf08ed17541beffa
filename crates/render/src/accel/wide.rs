//! 4-wide nodes with f32 boxes in structure-of-arrays layout: one node test is four box tests
//! that the compiler turns into SIMD lanes.
//!
//! Precision: the f32 boxes are rounded outward from the f64 ones, and each ray widens every
//! box by twice the f32 rounding of its origin before the slab test, so a box test can only err
//! on the side of a hit (the leaf tests, in f64, decide).

use crate::geometry::{Aabb, Ray};

use super::build::Node2;

/// Marks a lane without a child.
pub(super) const EMPTY: u32 = u32::MAX;

/// A node with up to four children.
#[derive(Clone, Copy, Debug)]
pub(super) struct Node4 {
    /// `min[axis][lane]`, rounded down.
    min: [[f32; 4]; 3],
    /// `max[axis][lane]`, rounded up.
    max: [[f32; 4]; 3],
    /// Per lane: a node index (`count == 0`), the first primitive (`count > 0`), or [`EMPTY`].
    pub child: [u32; 4],
    /// Per lane: number of primitives of a leaf child, 0 for an interior child.
    pub count: [u32; 4],
}

/// The next f32 above `x` (`f32::next_up` needs Rust 1.86; the workspace supports 1.85).
pub(super) fn next_up32(x: f32) -> f32 {
    if x.is_nan() || x == f32::INFINITY {
        return x;
    }
    if x == 0.0 {
        return f32::from_bits(1);
    }
    let b = x.to_bits();
    f32::from_bits(if x > 0.0 { b + 1 } else { b - 1 })
}

/// The next f32 below `x`.
pub(super) fn next_down32(x: f32) -> f32 {
    -next_up32(-x)
}

/// `x` rounded down to f32, then two more ulps down (they absorb the rounding of
/// `box - origin` in the slab test).
fn down(x: f64) -> f32 {
    let f = x as f32;
    let f = if (f as f64) > x { next_down32(f) } else { f };
    next_down32(next_down32(f))
}

/// `x` rounded up to f32, then two more ulps up.
fn up(x: f64) -> f32 {
    let f = x as f32;
    let f = if (f as f64) < x { next_up32(f) } else { f };
    next_up32(next_up32(f))
}

impl Node4 {
    /// Empty lanes span [+inf, +inf]: every ray misses them, without a branch.
    const VOID: Node4 = Node4 {
        min: [[f32::INFINITY; 4]; 3],
        max: [[f32::INFINITY; 4]; 3],
        child: [EMPTY; 4],
        count: [0; 4],
    };

    fn set(&mut self, lane: usize, b: &Aabb, child: u32, count: u32) {
        for k in 0..3 {
            self.min[k][lane] = down(b.min[k]);
            self.max[k][lane] = up(b.max[k]);
        }
        self.child[lane] = child;
        self.count[lane] = count;
    }
}

/// Collapses a binary hierarchy (root at 0) into 4-wide nodes (root at 0). A leaf root becomes
/// a node with one leaf lane.
pub(super) fn collapse(bin: &[Node2]) -> Vec<Node4> {
    let mut out = vec![Node4::VOID];
    if bin.is_empty() {
        return out;
    }
    let root = &bin[0];
    if root.count > 0 {
        out[0].set(0, &root.bounds, root.index, root.count);
        return out;
    }
    fill(bin, 0, 0, &mut out);
    out
}

/// Fills wide node `slot` with the children of binary node `b`, opening the largest interior
/// child until there are four.
fn fill(bin: &[Node2], b: usize, slot: usize, out: &mut Vec<Node4>) {
    let mut kids = vec![b + 1, bin[b].index as usize];
    while kids.len() < 4 {
        let best = kids
            .iter()
            .enumerate()
            .filter(|(_, &k)| bin[k].count == 0)
            .max_by(|a, b| {
                bin[*a.1]
                    .bounds
                    .surface_area()
                    .total_cmp(&bin[*b.1].bounds.surface_area())
            })
            .map(|(i, _)| i);
        let Some(i) = best else { break };
        let k = kids.swap_remove(i);
        kids.push(k + 1);
        kids.push(bin[k].index as usize);
    }
    for (lane, &k) in kids.iter().enumerate() {
        let n = &bin[k];
        if n.count > 0 {
            out[slot].set(lane, &n.bounds, n.index, n.count);
        } else {
            let idx = out.len();
            out.push(Node4::VOID);
            out[slot].set(lane, &n.bounds, idx as u32, 0);
            fill(bin, k, idx, out);
        }
    }
}

/// A ray prepared for the 4-wide slab test.
pub(super) struct WideRay {
    origin: [f32; 3],
    inv: [f32; 3],
    /// Per axis: how much every box is widened (origin rounding, twice).
    widen: [f32; 3],
}

/// Relative padding of the exit distance (the f32 products round).
const EXIT_PAD: f32 = 4.0 * f32::EPSILON;

impl WideRay {
    #[inline(always)]
    pub fn new(ray: &Ray) -> Self {
        let mut origin = [0.0; 3];
        let mut inv = [0.0; 3];
        let mut widen = [0.0; 3];
        for k in 0..3 {
            let o = ray.origin[k];
            let of = o as f32;
            origin[k] = of;
            // Twice the error of the f32 origin, plus the rounding of (box - origin).
            widen[k] = 2.0 * ((of as f64 - o).abs() as f32);
            let d = ray.dir[k] as f32;
            // A zero (or denormal) component gets a huge finite inverse instead of inf, so
            // that 0 * inv is never NaN.
            inv[k] = if d.abs() < 1e-30 {
                1e30f32.copysign(d)
            } else {
                1.0 / d
            };
        }
        WideRay { origin, inv, widen }
    }

    /// Entry distances of the four lanes into `(t_min, t_max)`, `f32::INFINITY` for a miss.
    #[inline(always)]
    pub fn test(&self, n: &Node4, t_min: f32, t_max: f32) -> [f32; 4] {
        let mut tn = [t_min; 4];
        let mut tf = [t_max; 4];
        for k in 0..3 {
            let (o, inv, w) = (self.origin[k], self.inv[k], self.widen[k]);
            for l in 0..4 {
                let a = (n.min[k][l] - o - w) * inv;
                let b = (n.max[k][l] - o + w) * inv;
                // Branch-free (min/max become SIMD instructions); no NaN can occur: the
                // inverse is finite and non-zero, the void lanes' infinities stay infinite.
                tn[l] = tn[l].max(a.min(b));
                tf[l] = tf[l].min(a.max(b));
            }
        }
        let mut out = [f32::INFINITY; 4];
        for l in 0..4 {
            let hit = tn[l] <= tf[l] + tf[l].abs() * EXIT_PAD;
            out[l] = if hit { tn[l] } else { f32::INFINITY };
        }
        out
    }
}
