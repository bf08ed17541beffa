//! 4-wide nodes with f32 boxes in structure-of-arrays layout: one node test is four box tests
//! in SIMD lanes (glam's `Vec4`, SSE on x86-64, NEON on aarch64, scalar elsewhere).
//!
//! Precision: the f32 boxes are rounded outward from the f64 ones, and each ray widens every
//! box by twice the f32 rounding of its origin before the slab test, so a box test can only err
//! on the side of a hit (the leaf tests, in f64, decide).

use glam::Vec4;

use crate::geometry::{Aabb, Ray};

use super::build::Node2;

/// Marks a lane without a child.
pub(super) const EMPTY: u32 = u32::MAX;

/// A node with up to four children.
#[derive(Clone, Copy, Debug)]
pub(super) struct Node4 {
    /// `min[axis]`, one lane per child, rounded down.
    min: [Vec4; 3],
    /// `max[axis]`, one lane per child, rounded up.
    max: [Vec4; 3],
    /// Per lane: a node index (`count == 0`), the first primitive (`count > 0`), or [`EMPTY`].
    pub child: [u32; 4],
    /// Per lane: number of primitives of a leaf child, 0 for an interior child.
    pub count: [u32; 4],
}

/// `x` rounded down to f32 (infinities kept).
#[inline]
pub(super) fn f32_down(x: f64) -> f32 {
    let f = x as f32;
    if (f as f64) > x {
        f.next_down()
    } else {
        f
    }
}

/// `x` rounded up to f32 (infinities kept).
#[inline]
pub(super) fn f32_up(x: f64) -> f32 {
    let f = x as f32;
    if (f as f64) < x {
        f.next_up()
    } else {
        f
    }
}

/// `x` rounded down to f32, then two more ulps down (they absorb the rounding of
/// `box - origin` in the slab test).
fn down(x: f64) -> f32 {
    f32_down(x).next_down().next_down()
}

/// `x` rounded up to f32, then two more ulps up.
fn up(x: f64) -> f32 {
    f32_up(x).next_up().next_up()
}

impl Node4 {
    /// Empty lanes span [+inf, +inf]: every ray misses them, without a branch.
    const VOID: Node4 = Node4 {
        min: [Vec4::INFINITY; 3],
        max: [Vec4::INFINITY; 3],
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

/// A ray prepared for the 4-wide slab test: per axis, the origin lowered and raised by the
/// widening, and the inverse direction, each splatted over the lanes.
pub(super) struct WideRay {
    /// `origin + widen` (subtracted from the box minima).
    lo: [Vec4; 3],
    /// `origin - widen` (subtracted from the box maxima).
    hi: [Vec4; 3],
    inv: [Vec4; 3],
}

/// Relative padding of the exit distance (the f32 products round).
const EXIT_PAD: f32 = 4.0 * f32::EPSILON;

impl WideRay {
    #[inline]
    pub fn new(ray: &Ray) -> Self {
        let mut lo = [Vec4::ZERO; 3];
        let mut hi = [Vec4::ZERO; 3];
        let mut inv = [Vec4::ZERO; 3];
        for k in 0..3 {
            let o = ray.origin[k];
            let of = o as f32;
            // Twice the error of the f32 origin, plus two f32 epsilons of it: the sums
            // `of ± w` round by at most half an epsilon of `|of|` (w is at most about an ulp of
            // `of`), so the widened origins still lie outside `o ± |of - o|`, and the box
            // padding absorbs the rounding of (box - origin) as before.
            let w = 2.0 * ((of as f64 - o).abs() as f32) + 2.0 * f32::EPSILON * of.abs();
            lo[k] = Vec4::splat(of + w);
            hi[k] = Vec4::splat(of - w);
            let d = ray.dir[k] as f32;
            // A zero (or denormal) component gets a huge finite inverse instead of inf, so
            // that 0 * inv is never NaN.
            inv[k] = Vec4::splat(if d.abs() < 1e-30 {
                1e30f32.copysign(d)
            } else {
                1.0 / d
            });
        }
        WideRay { lo, hi, inv }
    }

    /// Entry distances of the four lanes into `(t_min, t_max)`, `f32::INFINITY` for a miss.
    #[inline]
    pub fn test(&self, n: &Node4, t_min: f32, t_max: f32) -> [f32; 4] {
        let mut tn = Vec4::splat(t_min);
        let mut tf = Vec4::splat(t_max);
        for k in 0..3 {
            let a = (n.min[k] - self.lo[k]) * self.inv[k];
            let b = (n.max[k] - self.hi[k]) * self.inv[k];
            // No NaN can occur: the inverse is finite and non-zero, the void lanes'
            // infinities stay infinite.
            tn = tn.max(a.min(b));
            tf = tf.min(a.max(b));
        }
        let hit = tn.cmple(tf + tf.abs() * EXIT_PAD);
        Vec4::select(hit, tn, Vec4::INFINITY).to_array()
    }
}
