//! The per-glyph acceleration: runs of up to [`RUN_LEN`] consecutive monotone pieces of one
//! contour, each with its tight box and its chain of shared vertices.
//!
//! A ray's line is arbitrary, so a deep tree over a few dozen pieces mostly visits every level;
//! a flat list of run boxes culls as well and lets the pieces of a run be streamed with one
//! signed-distance evaluation per vertex (each vertex is shared by two pieces). A run whose box
//! lies before the needed stretch contributes its net sign from its first and last vertex only
//! (the nets of its pieces telescope).

use kurbo::Point;

use super::piece::Piece;

/// Pieces per run at most.
pub(crate) const RUN_LEN: usize = 4;

/// A run of consecutive pieces along one contour (em units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Run {
    /// Smallest corner of the run's box.
    pub lo: Point,
    /// Largest corner.
    pub hi: Point,
    /// First piece.
    pub first: u32,
    /// Number of pieces (> 0).
    pub count: u32,
    /// Index in the vertex chain of the first piece's start; vertex `vertex + k` starts piece
    /// `first + k` and vertex `vertex + count` ends the last one.
    pub vertex: u32,
}

/// Groups pieces (in contour order) into runs and builds the vertex chains.
pub(crate) fn build(pieces: &[Piece]) -> (Vec<Run>, Vec<Point>) {
    let mut runs = Vec::with_capacity(pieces.len() / RUN_LEN + 4);
    let mut verts = Vec::with_capacity(pieces.len() + pieces.len() / RUN_LEN + 4);
    let mut i = 0;
    while i < pieces.len() {
        let contour = pieces[i].contour;
        let mut j = i + 1;
        while j < pieces.len() && j - i < RUN_LEN && pieces[j].contour == contour {
            j += 1;
        }
        let vertex = verts.len() as u32;
        let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
        let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
        for p in &pieces[i..j] {
            verts.push(p.p[0]);
            let (a, b) = (p.lo(), p.hi());
            lo = Point::new(lo.x.min(a.x), lo.y.min(a.y));
            hi = Point::new(hi.x.max(b.x), hi.y.max(b.y));
        }
        verts.push(pieces[j - 1].p[3]);
        runs.push(Run {
            lo,
            hi,
            first: i as u32,
            count: (j - i) as u32,
            vertex,
        });
        i = j;
    }
    (runs, verts)
}
