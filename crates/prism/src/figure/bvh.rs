//! A small 2D bounding-volume hierarchy over a glyph's monotone pieces.
//!
//! Nodes are stored depth first: an inner node's left child follows it, its right child is at
//! `right`. Pieces are reordered so each leaf owns a contiguous run.

use kurbo::Point;

use super::piece::Piece;

/// Pieces per leaf at most.
const LEAF_SIZE: usize = 3;

/// One BVH node (em units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Node {
    /// Smallest corner of the node's box.
    pub lo: Point,
    /// Largest corner.
    pub hi: Point,
    /// Inner node: index of the right child. Leaf: first piece.
    pub index: u32,
    /// Leaf: number of pieces (> 0). Inner node: 0.
    pub count: u32,
}

/// Builds the tree; returns the nodes (root first) and the pieces in leaf order. No pieces: no
/// nodes.
pub(crate) fn build(mut pieces: Vec<Piece>) -> (Vec<Node>, Vec<Piece>) {
    let mut nodes = Vec::with_capacity(2 * pieces.len() / LEAF_SIZE + 1);
    if !pieces.is_empty() {
        let n = pieces.len();
        build_range(&mut pieces, 0, n, &mut nodes);
    }
    (nodes, pieces)
}

fn bounds(pieces: &[Piece]) -> (Point, Point) {
    let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in pieces {
        let (a, b) = (p.lo(), p.hi());
        lo = Point::new(lo.x.min(a.x), lo.y.min(a.y));
        hi = Point::new(hi.x.max(b.x), hi.y.max(b.y));
    }
    (lo, hi)
}

fn build_range(pieces: &mut [Piece], start: usize, end: usize, nodes: &mut Vec<Node>) {
    let (lo, hi) = bounds(&pieces[start..end]);
    let me = nodes.len();
    nodes.push(Node {
        lo,
        hi,
        index: start as u32,
        count: (end - start) as u32,
    });
    if end - start <= LEAF_SIZE {
        return;
    }
    // Split at the median centre along the longer axis of the centres' box.
    let centre = |p: &Piece| p.lo().midpoint(p.hi());
    let (mut clo, mut chi) = (
        Point::new(f64::INFINITY, f64::INFINITY),
        Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    for p in &pieces[start..end] {
        let c = centre(p);
        clo = Point::new(clo.x.min(c.x), clo.y.min(c.y));
        chi = Point::new(chi.x.max(c.x), chi.y.max(c.y));
    }
    let by_x = chi.x - clo.x >= chi.y - clo.y;
    let mid = (start + end) / 2;
    pieces[start..end].select_nth_unstable_by(mid - start, |a, b| {
        let (ca, cb) = (centre(a), centre(b));
        if by_x {
            ca.x.total_cmp(&cb.x)
        } else {
            ca.y.total_cmp(&cb.y)
        }
    });
    build_range(pieces, start, mid, nodes);
    let right = nodes.len();
    build_range(pieces, mid, end, nodes);
    nodes[me].index = right as u32;
    nodes[me].count = 0;
}
