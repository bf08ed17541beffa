//! A uniform grid over the figure's pieces (em units, glyph frame) for a certified winding
//! number at the start of a ray's needed stretch, after Nehab & Hoppe (2008): every cell stores
//! the winding number at a sample point far from the outline and the pieces that touch the
//! cell, so the winding at a point `P` of the cell is the sample's winding minus the crossings
//! of the short segment `P → sample` with those few pieces.
//!
//! Exactness: the ray queries decide everything on one line with one classification of the
//! vertices; a winding found by another line agrees with it except when `P` lies within
//! rounding of the outline. So the grid answer is only used when it is certified: no crossing of
//! the segment, nor of the ray's own line, within `eta` (a relative tolerance, ~1e-6 of the
//! figure) of `P`; otherwise the caller falls back to the line method. The samples are checked
//! at load time to lie farther than several `eta` from the outline (subdivision distance bound).

use arrayvec::ArrayVec;
use kurbo::{Point, Vec2};

use super::query::{fmax, fmin, piece_crossings, piece_step, Crossing, CrossingSink, Line, Shrink};
use super::PreparedFigure;
use crate::stats::Sink;

/// Relative tolerance (of the figure's size) within which a crossing is "near" a query point.
pub(crate) const ETA_REL: f64 = 1e-6;
/// Cells per piece aimed at (more cells: fewer pieces per cell, more memory): small cells make
/// a start point's cell rarely hold a piece near it.
const CELLS_PER_PIECE: usize = 32;
/// Most cells along one axis.
const MAX_SIDE: usize = 64;
/// Bits of `Cell::packed` holding the id list start (bits 21..24 hold the sample index, bits
/// 24..32 the sample's winding number as an `i8`).
const START_MASK: u32 = (1 << SAMPLE_SHIFT) - 1;
/// See `START_MASK`.
const SAMPLE_SHIFT: u32 = 21;
/// See `START_MASK`.
const WINDING_SHIFT: u32 = 24;
/// Marker of a cell without a certified sample (also for a winding number beyond ±127).
const UNCERTIFIED: i32 = i32::MIN;
/// The stored form of [`UNCERTIFIED`].
const UNCERTIFIED_I8: i8 = i8::MIN;

/// Sub-cells per cell along each axis (for the quick winding answer).
const SUB: u32 = 4;

/// One cell (8 bytes): where its piece ids start, the index of its sample offset and the
/// winding number at the sample (packed, see `START_MASK`); for a cell holding pieces, a 2-bit
/// code per `SUB × SUB` sub-cell (row-major, `SUB_*`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Cell {
    packed: u32,
    sub: u32,
}

impl Cell {
    fn new(start: u32, which: u32, winding: i32, sub: u32) -> Cell {
        let w = if winding == UNCERTIFIED || !(-127..=127).contains(&winding) {
            UNCERTIFIED_I8
        } else {
            winding as i8
        };
        Cell {
            packed: (start & START_MASK)
                | (which << SAMPLE_SHIFT)
                | ((w as u8 as u32) << WINDING_SHIFT),
            sub,
        }
    }

    /// Start of the cell's piece ids.
    #[inline(always)]
    fn start(&self) -> usize {
        (self.packed & START_MASK) as usize
    }

    /// Index of the sample offset.
    #[inline(always)]
    fn sample(&self) -> usize {
        ((self.packed >> SAMPLE_SHIFT) & 7) as usize
    }

    /// The winding number at the sample, or [`UNCERTIFIED`].
    #[inline(always)]
    fn winding(&self) -> i32 {
        let w = (self.packed >> WINDING_SHIFT) as u8 as i8;
        if w == UNCERTIFIED_I8 {
            UNCERTIFIED
        } else {
            w as i32
        }
    }
}

/// Sub-cell code: some piece may pass through it (padded): use the cell's certified method.
const SUB_PIECES: u32 = 0;
/// Sub-cell code: no piece passes within the padding, winding number 0 throughout.
const SUB_ZERO: u32 = 1;
/// Sub-cell code: no piece passes within the padding, winding number 1 throughout.
const SUB_ONE: u32 = 2;
/// Sub-cell code: no piece passes within the padding, winding number -1 throughout (the inside
/// of clockwise outlines, e.g. every TrueType font's: without this code each point inside
/// their strokes took the slow path).
const SUB_MINUS_ONE: u32 = 3;

/// The winding number of a piece-free sub-cell code.
#[inline(always)]
fn sub_winding(code: u32) -> i32 {
    (code == SUB_ONE) as i32 - (code == SUB_MINUS_ONE) as i32
}

/// Whether `p` lies in the box `lo..=hi` padded by `pad` (false for NaN), by non-short-circuit
/// `&`: one branch; with `&&`, 1.7 more instructions and 0.03 more mispredicted branches per ray
/// (callgrind, cupertin isotropic).
#[inline(always)]
fn within(p: Point, lo: Point, hi: Point, pad: f64) -> bool {
    (p.x >= lo.x - pad) & (p.x <= hi.x + pad) & (p.y >= lo.y - pad) & (p.y <= hi.y + pad)
}

/// Whether `p` lies in the half-open box `lo..hi` (false for NaN), by non-short-circuit `&`:
/// with `&&`, the benchmark scene (320x180, callgrind) takes 32 k more mispredicted branches
/// (1.58 → 1.61 M) for 0.28 M fewer instructions (of 305 M).
#[inline(always)]
fn within_half_open(p: Point, lo: Point, hi: Point) -> bool {
    (p.x >= lo.x) & (p.x < hi.x) & (p.y >= lo.y) & (p.y < hi.y)
}

/// What [`Grid::quick_winding`] knows of a point's winding number.
#[derive(Clone, Copy, Debug)]
pub(crate) enum QuickWinding {
    /// Outside the grid (farther than `eta` from every piece), or in a sub-cell no piece comes
    /// near: the winding number.
    Known(i32),
    /// In a sub-cell pieces pass through: [`Grid::finish_winding`] decides (the cell's `ix`,
    /// `iy` and index).
    Near((u32, u32, usize)),
    /// A non-finite point.
    NotFinite,
}

/// The grid (see the module docs).
#[derive(Clone, Debug)]
pub(crate) struct Grid {
    /// Lower corner of the grid (= the pieces' box), em.
    lo: Point,
    /// Upper corner, em.
    hi: Point,
    /// Cell size, em.
    cell: Vec2,
    /// Sub-cells per em (`SUB` per cell, a power of two: exact).
    inv_sub_cell: Vec2,
    nx: u32,
    ny: u32,
    /// `nx * ny + 1` entries (the last one only closes the id list).
    cells: Vec<Cell>,
    /// Piece ids per cell.
    ids: Vec<u16>,
    /// Near-tolerance, em.
    pub(crate) eta: f64,
}

/// Sample point offsets within a cell (fractions), tried in order: off the cell's centre so that
/// round coordinates of font outlines do not fall on it.
const SAMPLE_OFFSETS: [(f64, f64); 5] = [
    (0.5371, 0.5213),
    (0.2617, 0.2783),
    (0.7639, 0.7411),
    (0.2377, 0.7723),
    (0.7821, 0.2269),
];

/// Crossings of a few pieces, flagging overflow.
#[derive(Default)]
struct Few {
    v: ArrayVec<Crossing, 12>,
    overflow: bool,
}

impl CrossingSink for Few {
    #[inline]
    fn push(&mut self, c: Crossing) {
        if self.v.try_push(c).is_err() {
            self.overflow = true;
        }
    }
}

/// Sample point `i` (of [`SAMPLE_OFFSETS`]) of cell `(ix, iy)` of a grid at `lo` with cells of
/// size `cell` (the build and the queries compute it alike).
#[inline(always)]
fn sample_point(lo: Point, cell: Vec2, ix: usize, iy: usize, i: usize) -> Point {
    let (fx, fy) = SAMPLE_OFFSETS[i];
    Point::new(
        lo.x + cell.x * (ix as f64 + fx),
        lo.y + cell.y * (iy as f64 + fy),
    )
}

impl Grid {
    /// Heap and inline bytes.
    pub(crate) fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>()
            + self.cells.capacity() * std::mem::size_of::<Cell>()
            + self.ids.capacity() * std::mem::size_of::<u16>()
    }

    /// The certified winding number at `p` (em), which must be the point at `g = line.g_a` of
    /// the query line `line` (through the ray's projected origin), or `None` when `p` is too
    /// near the outline (or its cell has no certified sample): then the caller uses the line
    /// method.
    #[inline(always)]
    pub(crate) fn winding<S: Sink>(
        &self,
        fig: &PreparedFigure,
        p: Point,
        line: &Line,
        sink: &mut S,
    ) -> Option<i32> {
        self.finish_winding(fig, self.quick_winding(p), p, line, sink)
    }

    /// [`Grid::winding`] from its line-free first part, `quick` (of the same point `p`).
    #[inline(always)]
    pub(crate) fn finish_winding<S: Sink>(
        &self,
        fig: &PreparedFigure,
        quick: QuickWinding,
        p: Point,
        line: &Line,
        sink: &mut S,
    ) -> Option<i32> {
        match quick {
            QuickWinding::Known(w) => Some(w),
            QuickWinding::Near(cell) => self.winding_near(fig, p, line, cell, sink),
            QuickWinding::NotFinite => None,
        }
    }

    /// The part of [`Grid::winding`] that needs no query line.
    #[inline(always)]
    pub(crate) fn quick_winding(&self, p: Point) -> QuickWinding {
        if !within(p, self.lo, self.hi, self.eta) {
            // Farther than eta from every piece (NaN lands here too).
            return if p.is_finite() {
                QuickWinding::Known(0)
            } else {
                QuickWinding::NotFinite
            };
        }
        let (ix, iy, k, code) = self.sub_cell(p);
        if code != SUB_PIECES {
            return QuickWinding::Known(sub_winding(code));
        }
        QuickWinding::Near((ix, iy, k))
    }

    /// The rest of [`Grid::winding`] for a point in a sub-cell that pieces pass through (kept
    /// out of line: the common cases above then cost no call). The near-tolerance along the
    /// line, in units of `g`, is `1.5 eta` plus the rounding of `g_a`'s own size.
    #[inline(never)]
    fn winding_near<S: Sink>(
        &self,
        fig: &PreparedFigure,
        p: Point,
        line: &Line,
        (ix, iy, k): (u32, u32, usize),
        sink: &mut S,
    ) -> Option<i32> {
        let eta_g = 1.5 * self.eta + 1e-12 * line.g_a.abs();
        let eta = self.eta;
        let cell = self.cells[k];
        let cell_winding = cell.winding();
        if cell_winding == UNCERTIFIED {
            return None;
        }
        let ids = &self.ids[cell.start()..self.cells[k + 1].start()];
        if ids.is_empty() {
            return Some(cell_winding);
        }
        // 1. No crossing of the ray's own line within eta of p.
        let (g_lo, g_hi) = (line.g_a - eta_g, line.g_a + eta_g);
        let mut near = Line {
            g_a: g_lo,
            g_b: g_hi,
            shrink: Shrink::Off,
            ..*line
        };
        let mut few = Few::default();
        for &id in ids {
            let pc = &fig.pieces[id as usize];
            // A piece whose box is farther than eta_g (em, >= the window's half-length since
            // |e| >= 1) from p has no crossing in the window.
            let (lo, hi) = (pc.lo(), pc.hi());
            if p.x < lo.x - eta_g || p.x > hi.x + eta_g || p.y < lo.y - eta_g || p.y > hi.y + eta_g
            {
                continue;
            }
            // Only pieces whose box's g-range meets the window can cross there (the same
            // bound piece_crossings clamps its crossings to).
            let (g_min, g_max) = near.box_g(pc.lo(), pc.hi());
            if g_max < g_lo || g_min > g_hi {
                continue;
            }
            let (h0, h3) = (near.h(pc.p[0]), near.h(pc.p[3]));
            piece_step(pc, id as u32, h0, h3, &mut near, &mut few, sink);
        }
        if !few.v.is_empty() || few.overflow {
            return None;
        }
        // 2. The segment p -> sample: its crossings give the winding difference.
        let s = sample_point(self.lo, self.cell, ix as usize, iy as usize, cell.sample());
        let d = s - p;
        let m = d.x.abs().max(d.y.abs());
        if m == 0.0 {
            return Some(cell_winding);
        }
        let e = Vec2::new(d.x / m, d.y / m);
        let g_s = e.dot(d);
        let seg_eta = eta * 1.5;
        let mut seg = Line {
            o: p,
            e,
            g_a: -seg_eta,
            g_b: g_s + seg_eta,
            shrink: Shrink::Off,
        };
        let mut acc = 0;
        for &id in ids {
            let pc = &fig.pieces[id as usize];
            let (h0, h3) = (seg.h(pc.p[0]), seg.h(pc.p[3]));
            let (c0, c3) = (h0 >= 0.0, h3 >= 0.0);
            if c0 == c3 && (!pc.cubic || (h0.abs() > pc.hull_margin && h3.abs() > pc.hull_margin)) {
                continue; // hull rejection: no crossing at all
            }
            let (gx0, gx3) = (e.x * (pc.p[0].x - p.x), e.x * (pc.p[3].x - p.x));
            let (gy0, gy3) = (e.y * (pc.p[0].y - p.y), e.y * (pc.p[3].y - p.y));
            let g_min = gx0.min(gx3) + gy0.min(gy3);
            let g_max = gx0.max(gx3) + gy0.max(gy3);
            if g_min > seg_eta && g_max < g_s - seg_eta {
                // Every crossing lies well inside the segment: their signs sum to the net.
                acc += c0 as i32 - c3 as i32;
                continue;
            }
            if g_max < -seg_eta || g_min > g_s + seg_eta {
                continue;
            }
            few.v.clear();
            piece_crossings(pc, id as u32, h0, h3, &mut seg, &mut few, sink);
            if few.overflow {
                return None;
            }
            for c in &few.v {
                if c.g <= seg_eta || c.g >= g_s - seg_eta {
                    return None;
                }
                acc += c.sign;
            }
        }
        Some(cell_winding - acc)
    }
}

/// Sub-cell answers alone (shadow rays' quick test).
impl Grid {
    /// Whether `p` (em) lies in a sub-cell that no piece comes near and where the winding
    /// number is 1 or -1 throughout (so `p` is inside under either fill rule, farther than the
    /// padding from the outline); `false` means "not known", never "outside".
    #[inline(always)]
    pub(crate) fn certainly_inside(&self, p: Point) -> bool {
        if !within_half_open(p, self.lo, self.hi) {
            return false; // (NaN too)
        }
        let code = self.sub_cell(p).3;
        code == SUB_ONE || code == SUB_MINUS_ONE
    }

    /// The cell `(ix, iy)` holding `p` (clamped to the grid), its index in `cells`, and the
    /// code of `p`'s sub-cell.
    #[inline(always)]
    fn sub_cell(&self, p: Point) -> (u32, u32, usize, u32) {
        // Sub-cell coordinates (times SUB, a power of two: the cell index is the same as
        // without the sub-cells).
        let jx = (((p.x - self.lo.x) * self.inv_sub_cell.x) as u32).min(self.nx * SUB - 1);
        let jy = (((p.y - self.lo.y) * self.inv_sub_cell.y) as u32).min(self.ny * SUB - 1);
        let (ix, iy) = (jx / SUB, jy / SUB);
        let k = (iy * self.nx + ix) as usize;
        let code = (self.cells[k].sub >> (2 * ((jy % SUB) * SUB + jx % SUB))) & 3;
        (ix, iy, k, code)
    }
}

mod build;

#[cfg(test)]
mod reference;

#[cfg(test)]
mod tests {
    use kurbo::{Point, Vec2};
    use prismtext_ppf::{Contour, Element, FillRule, Glyph};

    use crate::figure::query::{Line, Shrink};
    use crate::PreparedFigure;

    /// A circle of four cubic arcs (radial error below 3e-4 r).
    fn circle(cx: f64, cy: f64, r: f64) -> Contour {
        let k = 0.552_284_749_831 * r;
        let arcs = [
            ((cx + r, cy), (cx + r, cy + k), (cx + k, cy + r)),
            ((cx, cy + r), (cx - k, cy + r), (cx - r, cy + k)),
            ((cx - r, cy), (cx - r, cy - k), (cx - k, cy - r)),
            ((cx, cy - r), (cx + k, cy - r), (cx + r, cy - k)),
        ];
        Contour::new(
            arcs.iter()
                .map(|&(s, a, b)| Element::Cubic {
                    start: Point::new(s.0, s.1),
                    c1: Point::new(a.0, a.1),
                    c2: Point::new(b.0, b.1),
                })
                .collect(),
        )
    }

    /// The certified grid winding agrees with the exact geometry of a ring (two circles, even-odd)
    /// at random points away from the outline, through random query lines, and certifies almost
    /// all of them; at 1 em and at extreme em scales (the grid works in units of the figure).
    #[test]
    fn grid_winding_matches_ring_geometry() {
        for scale in [1.0, 1e-29, 1e29] {
            let glyph = Glyph::new(
                "ring",
                vec![
                    circle(0.5 * scale, 0.5 * scale, 0.4 * scale),
                    circle(0.5 * scale, 0.5 * scale, 0.2 * scale),
                ],
            );
            let fig = PreparedFigure::new(&glyph, FillRule::EvenOdd).unwrap();
            let grid = fig.grid.as_ref().expect("grid");
            let mut rnd = crate::test_support::uniform(0x1234_5678_9abc_def0);
            let (mut decided, mut certified) = (0, 0);
            for _ in 0..20_000 {
                let p = Point::new(rnd() * 1.2 - 0.1, rnd() * 1.2 - 0.1);
                let rho = (p - Point::new(0.5, 0.5)).hypot();
                if (rho - 0.4).abs() < 1e-3 || (rho - 0.2).abs() < 1e-3 {
                    continue;
                }
                decided += 1;
                let want = rho > 0.2 && rho < 0.4;
                let p = Point::new(p.x * scale, p.y * scale);
                let ang = rnd() * std::f64::consts::TAU;
                let d = Vec2::new(ang.cos(), ang.sin());
                let e = d / d.x.abs().max(d.y.abs());
                let o = p - e * (rnd() * 3.0 * scale);
                let line = Line {
                    o,
                    e,
                    g_a: e.dot(p - o),
                    g_b: f64::INFINITY,
                    shrink: Shrink::Off,
                };
                if let Some(w) = grid.winding(&fig, p, &line, &mut ()) {
                    certified += 1;
                    assert_eq!(
                        FillRule::EvenOdd.is_inside(w),
                        want,
                        "scale {scale}, p = {p:?}: grid {w}, line method {}",
                        fig.winding_2d(p)
                    );
                    assert_eq!(w, fig.winding_2d(p), "scale {scale}, p = {p:?}");
                }
            }
            assert!(
                certified as f64 >= 0.999 * decided as f64,
                "scale {scale}: {certified} of {decided}"
            );
        }
    }
}
