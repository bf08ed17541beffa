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
use kurbo::{CubicBez, ParamCurve, Point, Vec2};

use super::piece::Piece;
use super::query::{piece_crossings, piece_step, Crossing, CrossingSink, Line, Reach, Shrink};
use super::PreparedFigure;
use crate::stats::Sink;

/// Relative tolerance (of the figure's size) within which a crossing is "near" a query point.
const ETA_REL: f64 = 1e-6;
/// Cells per piece aimed at (more cells: fewer pieces per cell, more memory). The winding grid
/// wants small cells (a start point's cell then rarely holds a piece near it); the walk wants
/// few columns per stretch, so it has its own coarser grid.
const CELLS_PER_PIECE: usize = 32;
/// Cells per piece of the walk's grid.
const WALK_CELLS_PER_PIECE: usize = 4;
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
    /// The walk's view of the grid for x-dominant (`[0]`) and y-dominant (`[1]`) lines.
    axes: [Axis; 2],
    /// Per column of each view, a bit per row whose cell holds pieces (rows <= 64); empty for
    /// the winding grid, which is never walked.
    occupied: [Vec<u64>; 2],
}

/// The grid seen from a line's dominant axis u (walked column by column) and the other axis v.
#[derive(Clone, Copy, Debug)]
struct Axis {
    lo_u: f64,
    lo_v: f64,
    hi_u: f64,
    hi_v: f64,
    cell_u: f64,
    inv_u: f64,
    inv_v: f64,
    n_u: i32,
    n_v: i32,
    /// Cell index steps per column and per row.
    stride_u: u32,
    stride_v: u32,
}

/// A cell under construction (see `Grid::build_with`).
struct PendingCell {
    start: u32,
    which: u32,
    certified: bool,
    has_pieces: bool,
    winding: i32,
    sub_windings: [i32; (SUB * SUB) as usize],
    /// Bit `j`: sub-cell `j` has no piece within the padding (its winding is wanted).
    free_subs: u16,
}

/// A point whose winding a cell under construction needs.
pub(super) struct WindingQuery {
    pub at: Point,
    /// Queries of one row share `y` exactly, and are made in increasing `x`.
    pub row: u32,
    /// Index of the cell.
    pub cell: u32,
    /// [`SAMPLE_SLOT`] or the sub-cell index.
    pub slot: u8,
}

/// [`WindingQuery::slot`] of a cell's sample point.
const SAMPLE_SLOT: u8 = u8::MAX;

/// Minimum of two numbers that are never NaN here.
#[inline(always)]
fn fmin(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

/// Maximum of two numbers that are never NaN here.
#[inline(always)]
fn fmax(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

/// `x` clamped to `[0, hi]` (`hi >= 0`), by selects (`Ord::clamp` is not always inlined).
#[inline(always)]
fn iclamp(x: i32, hi: i32) -> i32 {
    let x = if x < 0 { 0 } else { x };
    if x > hi {
        hi
    } else {
        x
    }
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

impl Grid {
    /// Builds the grid of a figure (whose pieces and line queries are ready). `None` when the
    /// figure has no area to grid or too many pieces for 16-bit ids.
    pub(crate) fn build(fig: &PreparedFigure) -> Option<Grid> {
        Self::build_with(fig, CELLS_PER_PIECE, true)
    }

    /// The coarser grid the stretch walks use (piece lists only: no samples, no sub-cell codes).
    pub(crate) fn build_walk(fig: &PreparedFigure) -> Option<Grid> {
        Self::build_with(fig, WALK_CELLS_PER_PIECE, false)
    }

    /// A grid with about `cells_per_piece` cells per piece; `samples`: with the certified
    /// samples and sub-cell codes (else every cell is uncertified).
    fn build_with(fig: &PreparedFigure, cells_per_piece: usize, samples: bool) -> Option<Grid> {
        let n = fig.pieces.len();
        if n == 0 || n > u16::MAX as usize {
            return None;
        }
        let (lo, hi) = (fig.piece_lo, fig.piece_hi);
        let size = hi - lo;
        let scale = size.x.max(size.y);
        if !(scale > 0.0 && scale.is_finite()) {
            return None;
        }
        let eta = ETA_REL * scale;
        // Roughly square cells, about CELLS_PER_PIECE per piece.
        let target = (cells_per_piece * n).clamp(4, MAX_SIDE * MAX_SIDE) as f64;
        let (w, h) = (size.x.max(1e-3 * scale), size.y.max(1e-3 * scale));
        let nx = ((target * w / h).sqrt().round() as usize).clamp(1, MAX_SIDE);
        let ny = ((target / nx as f64).round() as usize).clamp(1, MAX_SIDE);
        let cell = Vec2::new(size.x / nx as f64, size.y / ny as f64);
        let inv_cell = Vec2::new(
            if cell.x > 0.0 { 1.0 / cell.x } else { 0.0 },
            if cell.y > 0.0 { 1.0 / cell.y } else { 0.0 },
        );
        // Cells are filled inflated: a query point may sit (by rounding, or by up to eta outside
        // the box) just beyond its cell, and the ray-line check looks eta around it.
        let pad = 4.0 * eta;
        // Per cell: where its ids start, which sample offset is certified, its sample's and its
        // piece-free sub-cells' windings (filled below, one horizontal line query per distinct
        // y instead of one query per point).
        let cell_box = |ix: usize, iy: usize| {
            (
                Point::new(
                    lo.x + cell.x * ix as f64 - pad,
                    lo.y + cell.y * iy as f64 - pad,
                ),
                Point::new(
                    lo.x + cell.x * (ix + 1) as f64 + pad,
                    lo.y + cell.y * (iy + 1) as f64 + pad,
                ),
            )
        };
        let shapes: Vec<PieceShape> = fig.pieces.iter().map(PieceShape::new).collect();
        // Piece lists, piece by piece over the cells its padded box may reach (one cell more on
        // each side than the division says: the exact test below decides), kept in piece
        // order within each cell.
        let mut pairs: Vec<(u32, u16)> = Vec::new();
        let span = |x: f64, lo: f64, inv: f64, n: usize| -> usize {
            let f = ((x - lo) * inv).floor();
            if f.is_nan() || f < 1.0 {
                0
            } else {
                ((f as usize) - 1).min(n - 1)
            }
        };
        for (k, pc) in fig.pieces.iter().enumerate() {
            let (p_lo, p_hi) = (pc.lo(), pc.hi());
            let (ix0, iy0) = (
                span(p_lo.x - pad, lo.x, inv_cell.x, nx),
                span(p_lo.y - pad, lo.y, inv_cell.y, ny),
            );
            let (ix1, iy1) = (
                (span(p_hi.x + pad, lo.x, inv_cell.x, nx) + 2).min(nx - 1),
                (span(p_hi.y + pad, lo.y, inv_cell.y, ny) + 2).min(ny - 1),
            );
            for iy in iy0..=iy1 {
                for ix in ix0..=ix1 {
                    let (c_lo, c_hi) = cell_box(ix, iy);
                    if shapes[k].touches(pc, c_lo, c_hi) {
                        pairs.push(((iy * nx + ix) as u32, k as u16));
                    }
                }
            }
        }
        let mut starts = vec![0u32; nx * ny + 1];
        for &(c, _) in &pairs {
            starts[c as usize + 1] += 1;
        }
        for c in 0..nx * ny {
            starts[c + 1] += starts[c];
        }
        let mut ids = vec![0u16; pairs.len()];
        let mut next = starts.clone();
        // `pairs` is in piece order: a stable placement keeps it within each cell.
        for &(c, k) in &pairs {
            ids[next[c as usize] as usize] = k;
            next[c as usize] += 1;
        }
        drop(pairs);
        let mut pending: Vec<PendingCell> = Vec::with_capacity(nx * ny);
        let mut queries: Vec<WindingQuery> = Vec::new();
        for iy in 0..ny {
            for ix in 0..nx {
                let index = pending.len() as u32;
                let (start, end) = (starts[index as usize], starts[index as usize + 1]);
                let mut p = PendingCell {
                    start,
                    which: 0,
                    certified: false,
                    has_pieces: end > start,
                    winding: UNCERTIFIED,
                    sub_windings: [0; (SUB * SUB) as usize],
                    free_subs: 0,
                };
                let offsets = if samples { &SAMPLE_OFFSETS[..] } else { &[] };
                for (i, &(fx, fy)) in offsets.iter().enumerate() {
                    let s = Point::new(
                        lo.x + cell.x * (ix as f64 + fx),
                        lo.y + cell.y * (iy as f64 + fy),
                    );
                    if fig
                        .pieces
                        .iter()
                        .zip(&shapes)
                        .all(|(pc, sh)| far_from_boxed(pc, &sh.ctrl, s, 16.0 * eta))
                    {
                        p.which = i as u32;
                        p.certified = true;
                        queries.push(WindingQuery {
                            at: s,
                            row: (ny * SUB as usize + iy * SAMPLE_OFFSETS.len() + i) as u32,
                            cell: index,
                            slot: SAMPLE_SLOT,
                        });
                        break;
                    }
                }
                if samples && p.has_pieces {
                    let cell_ids = &ids[start as usize..end as usize];
                    let sub_cell = cell / SUB as f64;
                    for j in 0..SUB * SUB {
                        let (sx, sy) = (j % SUB, j / SUB);
                        let s_lo = Point::new(
                            lo.x + cell.x * ix as f64 + sub_cell.x * sx as f64,
                            lo.y + cell.y * iy as f64 + sub_cell.y * sy as f64,
                        );
                        let s_hi = s_lo + sub_cell;
                        let (p_lo, p_hi) = (s_lo - Vec2::new(pad, pad), s_hi + Vec2::new(pad, pad));
                        if cell_ids.iter().any(|&k| {
                            shapes[k as usize].touches(&fig.pieces[k as usize], p_lo, p_hi)
                        }) {
                            continue;
                        }
                        // No piece within the padding: the winding is constant over the
                        // (padded) sub-cell, and far from rounding of the outline.
                        p.free_subs |= 1 << j;
                        queries.push(WindingQuery {
                            at: s_lo.midpoint(s_hi),
                            row: iy as u32 * SUB + sy,
                            cell: index,
                            slot: j as u8,
                        });
                    }
                }
                pending.push(p);
            }
        }
        fig.answer_windings(
            &queries,
            (ny * (SUB as usize + SAMPLE_OFFSETS.len())) as u32,
            |q, w| {
                let p = &mut pending[q.cell as usize];
                if q.slot == SAMPLE_SLOT {
                    p.winding = w;
                } else {
                    p.sub_windings[q.slot as usize] = w;
                }
            },
        );
        let mut cells: Vec<Cell> = pending
            .iter()
            .map(|p| {
                let mut sub = 0u32;
                if samples && p.has_pieces {
                    for j in 0..SUB * SUB {
                        if p.free_subs & (1 << j) != 0 {
                            let code = match p.sub_windings[j as usize] {
                                0 => SUB_ZERO,
                                1 => SUB_ONE,
                                _ => SUB_PIECES,
                            };
                            sub |= code << (2 * j);
                        }
                    }
                } else if samples && p.certified && (p.winding == 0 || p.winding == 1) {
                    // No piece within the padding of the cell: its sample's winding holds
                    // throughout (as `winding` answers for an empty cell), now without a call.
                    let code = if p.winding == 0 { SUB_ZERO } else { SUB_ONE };
                    for j in 0..SUB * SUB {
                        sub |= code << (2 * j);
                    }
                }
                Cell::new(p.start, p.which, p.winding, sub)
            })
            .collect();
        cells.reserve_exact(1);
        if ids.len() > START_MASK as usize {
            return None;
        }
        cells.push(Cell::new(ids.len() as u32, 0, 0, 0));
        ids.shrink_to_fit();
        let axes = [
            Axis {
                lo_u: lo.x,
                lo_v: lo.y,
                hi_u: hi.x,
                hi_v: hi.y,
                cell_u: cell.x,
                inv_u: inv_cell.x,
                inv_v: inv_cell.y,
                n_u: nx as i32,
                n_v: ny as i32,
                stride_u: 1,
                stride_v: nx as u32,
            },
            Axis {
                lo_u: lo.y,
                lo_v: lo.x,
                hi_u: hi.y,
                hi_v: hi.x,
                cell_u: cell.y,
                inv_u: inv_cell.y,
                inv_v: inv_cell.x,
                n_u: ny as i32,
                n_v: nx as i32,
                stride_u: nx as u32,
                stride_v: 1,
            },
        ];
        // Only the walks read the occupancy masks; the winding grid has none.
        let (mx, my) = if samples { (0, 0) } else { (nx, ny) };
        let mut occupied = [vec![0u64; mx], vec![0u64; my]];
        for iy in 0..my {
            for ix in 0..mx {
                let k = iy * nx + ix;
                if cells[k + 1].start() > cells[k].start() {
                    occupied[0][ix] |= 1 << iy;
                    occupied[1][iy] |= 1 << ix;
                }
            }
        }
        Some(Grid {
            axes,
            occupied,
            lo,
            hi,
            cell,
            inv_sub_cell: inv_cell * SUB as f64,
            nx: nx as u32,
            ny: ny as u32,
            cells,
            ids,
            eta,
        })
    }

    /// Heap and inline bytes.
    pub(crate) fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>()
            + self.cells.capacity() * std::mem::size_of::<Cell>()
            + self.ids.capacity() * std::mem::size_of::<u16>()
            + (self.occupied[0].capacity() + self.occupied[1].capacity()) * 8
    }

    /// The certified winding number at `p` (em), which must be the point at `g = line.g_a` of
    /// the query line `line` (through the ray's projected origin), or `None` when `p` is too
    /// near the outline (or its cell has no certified sample): then the caller uses the line
    /// method. `eta_g` is the near-tolerance in units of `g` along `line`.
    #[inline(always)]
    pub(crate) fn winding<S: Sink>(
        &self,
        fig: &PreparedFigure,
        p: Point,
        line: &Line,
        eta_g: f64,
        sink: &mut S,
    ) -> Option<i32> {
        let eta = self.eta;
        // (Non-short-circuit: one branch.)
        if !((p.x >= self.lo.x - eta)
            & (p.x <= self.hi.x + eta)
            & (p.y >= self.lo.y - eta)
            & (p.y <= self.hi.y + eta))
        {
            // Farther than eta from every piece (NaN lands here too, and is caught later).
            return if p.is_finite() { Some(0) } else { None };
        }
        // Sub-cell coordinates (times SUB, a power of two: the cell index is the same as
        // without the sub-cells).
        let jx = (((p.x - self.lo.x) * self.inv_sub_cell.x) as u32).min(self.nx * SUB - 1);
        let jy = (((p.y - self.lo.y) * self.inv_sub_cell.y) as u32).min(self.ny * SUB - 1);
        let (ix, iy) = (jx / SUB, jy / SUB);
        let k = (iy * self.nx + ix) as usize;
        let cell = self.cells[k];
        let code = (cell.sub >> (2 * ((jy % SUB) * SUB + jx % SUB))) & 3;
        if code != SUB_PIECES {
            return Some((code == SUB_ONE) as i32);
        }
        self.winding_near(fig, p, line, eta_g, (ix, iy, k), sink)
    }

    /// The rest of [`Grid::winding`] for a point in a sub-cell that pieces pass through (kept
    /// out of line: the common cases above then cost no call).
    #[inline(never)]
    fn winding_near<S: Sink>(
        &self,
        fig: &PreparedFigure,
        p: Point,
        line: &Line,
        eta_g: f64,
        (ix, iy, k): (u32, u32, usize),
        sink: &mut S,
    ) -> Option<i32> {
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
        let (fx, fy) = SAMPLE_OFFSETS[cell.sample()];
        let s = Point::new(
            self.lo.x + self.cell.x * (ix as f64 + fx),
            self.lo.y + self.cell.y * (iy as f64 + fy),
        );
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

impl Grid {
    /// The crossings of the needed stretch `(line.g_a, line.g_b)` (pushed, unsorted; those at or
    /// before `g_a` are dropped: the caller knows the winding there), found by walking the
    /// cells the line's stretch passes through in ray order, each piece tested once. With
    /// `Shrink::Lower` the walk stops once no unvisited cell can hold a crossing before the
    /// first one found. The line is clipped to the grid (= the pieces' box) here.
    /// Returns false (nothing done) when the figure has too many pieces for the visited mask.
    #[inline]
    pub(crate) fn stretch_query<S: Sink, C: CrossingSink>(
        &self,
        fig: &PreparedFigure,
        line: &mut Line,
        out: &mut C,
        sink: &mut S,
    ) -> bool {
        if fig.pieces.len() > 128 {
            return false;
        }
        let pad = 4.0 * self.eta;
        // Dominant axis u (e_u is exactly ±1: the direction is scaled so), the other v.
        let xdom = line.e.x.abs() >= line.e.y.abs();
        let ax = &self.axes[!xdom as usize];
        let (o_u, o_v, e_u, e_v) = if xdom {
            (line.o.x, line.o.y, line.e.x, line.e.y)
        } else {
            (line.o.y, line.o.x, line.e.y, line.e.x)
        };
        let ee = line.e.dot(line.e);
        // u(g) = o_u + e_u g / ee and g(u) = (u - o_u) ee e_u (1 / e_u = e_u).
        let (g0, g1) = (line.g_a, line.g_b);
        // Also true for NaN ends: nothing to walk.
        if g0.partial_cmp(&g1) != Some(std::cmp::Ordering::Less) {
            return true;
        }
        let inv_ee = 1.0 / ee;
        // The stretch's u-range (g_b may be +inf), clipped to the grid's.
        let (u0, u1) = (o_u + e_u * (g0 * inv_ee), o_u + e_u * (g1 * inv_ee));
        let ua = fmax(fmin(u0, u1), ax.lo_u) - pad;
        let ub = fmin(fmax(u0, u1), ax.hi_u) + pad;
        if !matches!(
            ua.partial_cmp(&ub),
            Some(std::cmp::Ordering::Less | std::cmp::Ordering::Equal)
        ) {
            return true;
        }
        let slope = e_v * e_u;
        // The line misses the grid's v-range over that u-range: nothing to find.
        let (va, vb) = (o_v + (ua - o_u) * slope, o_v + (ub - o_u) * slope);
        if (fmax(va, vb) < ax.lo_v - pad) | (fmin(va, vb) > ax.hi_v + pad) {
            return true;
        }
        let last = ax.n_u - 1;
        let col = |u: f64| iclamp(((u - ax.lo_u) * ax.inv_u) as i32, last);
        let forward = e_u > 0.0;
        let (ca, cb) = (col(ua), col(ub));
        let (c_first, c_last) = ([cb, ca][forward as usize], [ca, cb][forward as usize]);
        let step = 2 * forward as i32 - 1;
        let g_per_u = ee * e_u;
        // g1 may be +inf: the position scale comes from the clipped u-range.
        let g_scale = fmax(((ua - o_u) * g_per_u).abs(), ((ub - o_u) * g_per_u).abs());
        let pad_g = 1.5 * pad + 1e-12 * fmax(g0.abs(), g_scale);
        let last_v = ax.n_v - 1;
        let ax_occ: &[u64] = &self.occupied[!xdom as usize];
        let mut mask = [0u64; 2];
        let mut c = c_first;
        loop {
            // The column's u-interval (padded) within the stretch, the rows the line covers
            // there, and of those the ones whose cells hold pieces.
            let b0 = ax.lo_u + ax.cell_u * c as f64;
            let b1 = b0 + ax.cell_u;
            let occ = ax_occ[c as usize];
            sink.count(|s| s.grid_columns_walked += 1);
            if occ != 0 {
                let cu0 = fmax(b0 - pad, ua);
                let cu1 = fmin(b1 + pad, ub);
                let (va, vb) = (o_v + (cu0 - o_u) * slope, o_v + (cu1 - o_u) * slope);
                let r0 = iclamp(((fmin(va, vb) - pad - ax.lo_v) * ax.inv_v) as i32, last_v);
                let r1 = iclamp(((fmax(va, vb) + pad - ax.lo_v) * ax.inv_v) as i32, last_v);
                let mut rows = occ & (u64::MAX >> (63 - r1)) & (u64::MAX << r0);
                let base = c as u32 * ax.stride_u;
                while rows != 0 {
                    let r = rows.trailing_zeros();
                    rows &= rows - 1;
                    let k = (base + r * ax.stride_v) as usize;
                    let (i0, i1) = (self.cells[k].start(), self.cells[k + 1].start());
                    sink.count(|s| s.grid_cells_visited += 1);
                    for &id in &self.ids[i0..i1] {
                        let (word, bit) = ((id >> 6) as usize & 1, 1u64 << (id & 63));
                        if mask[word] & bit != 0 {
                            continue;
                        }
                        mask[word] |= bit;
                        let pc = &fig.pieces[id as usize];
                        let (h0, h3) = (line.h(pc.p[0]), line.h(pc.p[3]));
                        piece_step(pc, id as u32, h0, h3, line, out, sink);
                    }
                }
            }
            if c == c_last {
                break;
            }
            // Past the column's far edge every unvisited piece's crossings lie at g beyond it.
            let far_u = [b0, b1][forward as usize];
            if line.g_b <= (far_u - o_u) * g_per_u - pad_g {
                break;
            }
            c += step;
        }
        true
    }
}

impl PreparedFigure {
    /// Windings at points that lie away from the outline, by one horizontal line query per
    /// row of queries (the crossings sorted along it, the windings by prefix sums) instead of
    /// one query per point; `rows` bounds the row numbers.
    fn answer_windings(
        &self,
        queries: &[WindingQuery],
        rows: u32,
        mut answer: impl FnMut(&WindingQuery, i32),
    ) {
        // Group by row (counting sort: stable, so x stays increasing within a row).
        let mut starts = vec![0usize; rows as usize + 1];
        for q in queries {
            starts[q.row as usize + 1] += 1;
        }
        for r in 0..rows as usize {
            starts[r + 1] += starts[r];
        }
        let mut order = vec![0u32; queries.len()];
        let mut next = starts.clone();
        for (i, q) in queries.iter().enumerate() {
            order[next[q.row as usize]] = i as u32;
            next[q.row as usize] += 1;
        }
        let b = self.bounds;
        // The line starts and ends outside the figure's box: winding 0 at its start.
        let x0 = b.x0 - (b.x1 - b.x0) - 1.0;
        let x1 = b.x1 + (b.x1 - b.x0) + 1.0;
        let mut xs: Vec<Crossing> = Vec::new();
        for r in 0..rows as usize {
            let row = &order[starts[r]..starts[r + 1]];
            let Some(&first) = row.first() else {
                continue;
            };
            let y = queries[first as usize].at.y;
            xs.clear();
            let mut w = 0;
            if y >= b.y0 && y <= b.y1 {
                let mut line = Line {
                    o: Point::new(x0, y),
                    e: Vec2::new(1.0, 0.0),
                    g_a: 0.0,
                    g_b: x1 - x0,
                    shrink: Shrink::Off,
                };
                if !matches!(self.reach(&line), Reach::Miss) {
                    w = self.line_query::<true, _, _>(&mut line, &mut xs, &mut ());
                    xs.sort_unstable_by(|a, b| a.g.total_cmp(&b.g));
                }
            }
            let mut k = 0;
            for &i in row {
                let q = &queries[i as usize];
                debug_assert!(q.at.y == y);
                let g = q.at.x - x0;
                while k < xs.len() && xs[k].g < g {
                    w += xs[k].sign;
                    k += 1;
                }
                answer(q, w);
            }
        }
    }
}

/// Depth to which a cubic piece is subdivided once per build, for [`PieceShape::touches`].
const PRE_DEPTH: u32 = 3;

/// A piece with its cubic subdivided once to [`PRE_DEPTH`], so that the many box tests of a
/// build do not redo the top of the subdivision for every cell. The sub-curves are the very
/// ones `cubic_touches` would compute (same `subdivide` calls), so the answers are identical.
struct PieceShape {
    subs: Vec<CubicBez>,
    /// [`ctrl_box`] of the piece.
    ctrl: [f64; 4],
}

impl PieceShape {
    fn new(pc: &Piece) -> Self {
        let mut subs = Vec::new();
        if pc.cubic {
            subs.push(CubicBez::new(pc.p[0], pc.p[1], pc.p[2], pc.p[3]));
            for _ in 0..PRE_DEPTH {
                subs = subs
                    .iter()
                    .flat_map(|c| {
                        let (a, b) = c.subdivide();
                        [a, b]
                    })
                    .collect();
            }
        }
        PieceShape {
            subs,
            ctrl: ctrl_box(pc),
        }
    }

    /// [`touches`], with the cubic's first levels of subdivision already done: a cubic whose
    /// control box is inside the cell at a shallow level has every deeper sub-box inside too,
    /// and one missing it has every deeper one missing, so starting the recursion at
    /// `PRE_DEPTH` decides the same.
    #[inline]
    fn touches(&self, pc: &Piece, c_lo: Point, c_hi: Point) -> bool {
        if !pc.cubic {
            return touches(pc, c_lo, c_hi);
        }
        let (lo, hi) = (pc.lo(), pc.hi());
        if lo.x > c_hi.x || hi.x < c_lo.x || lo.y > c_hi.y || hi.y < c_lo.y {
            return false;
        }
        self.subs
            .iter()
            .any(|&c| cubic_touches(c, c_lo, c_hi, PRE_DEPTH))
    }
}

/// Whether a piece may pass through the (inflated) cell box: box overlap, and for a line also
/// the cell's corners not all strictly on one side of it.
fn touches(pc: &Piece, c_lo: Point, c_hi: Point) -> bool {
    let (lo, hi) = (pc.lo(), pc.hi());
    if lo.x > c_hi.x || hi.x < c_lo.x || lo.y > c_hi.y || hi.y < c_lo.y {
        return false;
    }
    if pc.cubic {
        return cubic_touches(
            CubicBez::new(pc.p[0], pc.p[1], pc.p[2], pc.p[3]),
            c_lo,
            c_hi,
            0,
        );
    }
    let d = pc.p[3] - pc.p[0];
    let len = d.hypot();
    let side = |q: Point| d.cross(q - pc.p[0]) / len;
    let tol = 1e-9 * (c_hi - c_lo).hypot();
    let v = [
        side(c_lo),
        side(Point::new(c_hi.x, c_lo.y)),
        side(c_hi),
        side(Point::new(c_lo.x, c_hi.y)),
    ];
    !(v.iter().all(|&x| x > tol) || v.iter().all(|&x| x < -tol))
}

/// Whether a cubic may pass through a box: its control points' box (which holds the curve)
/// overlaps the box, refined by subdivision (conservative: true when undecided).
fn cubic_touches(c: CubicBez, c_lo: Point, c_hi: Point, depth: u32) -> bool {
    let xs = [c.p0.x, c.p1.x, c.p2.x, c.p3.x];
    let ys = [c.p0.y, c.p1.y, c.p2.y, c.p3.y];
    let x0 = xs.iter().copied().fold(f64::INFINITY, f64::min);
    let x1 = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let y0 = ys.iter().copied().fold(f64::INFINITY, f64::min);
    let y1 = ys.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if x0 > c_hi.x || x1 < c_lo.x || y0 > c_hi.y || y1 < c_lo.y {
        return false;
    }
    if depth >= 10 || (x0 >= c_lo.x && x1 <= c_hi.x && y0 >= c_lo.y && y1 <= c_hi.y) {
        return true;
    }
    let (a, b) = c.subdivide();
    cubic_touches(a, c_lo, c_hi, depth + 1) || cubic_touches(b, c_lo, c_hi, depth + 1)
}

/// Whether the piece stays farther than `margin` from `p` (a certified bound by subdivision of
/// the control polygon's box; false when undecided).
#[cfg(test)]
fn far_from(pc: &Piece, p: Point, margin: f64) -> bool {
    far_from_boxed(pc, &ctrl_box(pc), p, margin)
}

/// The box of a piece's control points (its end points for a line).
fn ctrl_box(pc: &Piece) -> [f64; 4] {
    let (x0, x1) =
        pc.p.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), q| {
                (fmin(a, q.x), fmax(b, q.x))
            });
    let (y0, y1) =
        pc.p.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), q| {
                (fmin(a, q.y), fmax(b, q.y))
            });
    [x0, y0, x1, y1]
}

/// [`far_from`] with the piece's [`ctrl_box`] given.
#[inline]
fn far_from_boxed(pc: &Piece, b: &[f64; 4], p: Point, margin: f64) -> bool {
    // The first test of the subdivision below, on the control points' box, for lines too:
    // most pieces are far from any one point, and this answers them without a call or a root.
    let dx = fmax(fmax(b[0] - p.x, p.x - b[2]), 0.0);
    let dy = fmax(fmax(b[1] - p.y, p.y - b[3]), 0.0);
    if dx * dx + dy * dy > margin * margin * 1.03 {
        return true;
    }
    if !pc.cubic {
        let (a, b) = (pc.p[0], pc.p[3]);
        let d = b - a;
        let len2 = d.hypot2();
        let s = if len2 > 0.0 {
            ((p - a).dot(d) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        return (a + d * s - p).hypot() > margin * 1.01;
    }
    fn rec(c: CubicBez, p: Point, margin: f64, depth: u32) -> bool {
        let xs = [c.p0.x, c.p1.x, c.p2.x, c.p3.x];
        let ys = [c.p0.y, c.p1.y, c.p2.y, c.p3.y];
        let (x0, x1) = (
            xs.iter().copied().fold(f64::INFINITY, f64::min),
            xs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        );
        let (y0, y1) = (
            ys.iter().copied().fold(f64::INFINITY, f64::min),
            ys.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        );
        let dx = (x0 - p.x).max(p.x - x1).max(0.0);
        let dy = (y0 - p.y).max(p.y - y1).max(0.0);
        if dx * dx + dy * dy > margin * margin * 1.03 {
            return true;
        }
        if depth >= 24 {
            return false;
        }
        let (a, b) = c.subdivide();
        rec(a, p, margin, depth + 1) && rec(b, p, margin, depth + 1)
    }
    let c = CubicBez::new(pc.p[0], pc.p[1], pc.p[2], pc.p[3]);
    rec(c, p, margin, 0)
}

#[cfg(test)]
#[path = "grid_reference.rs"]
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
    /// all of them.
    #[test]
    fn grid_winding_matches_ring_geometry() {
        let glyph = Glyph::new("ring", vec![circle(0.5, 0.5, 0.4), circle(0.5, 0.5, 0.2)]);
        let fig = PreparedFigure::new(&glyph, FillRule::EvenOdd).unwrap();
        let grid = fig.grid.as_ref().expect("grid");
        let mut state = 0x1234_5678_9abc_def0u64;
        let mut rnd = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut decided, mut certified) = (0, 0);
        for _ in 0..20_000 {
            let p = Point::new(rnd() * 1.2 - 0.1, rnd() * 1.2 - 0.1);
            let rho = (p - Point::new(0.5, 0.5)).hypot();
            if (rho - 0.4).abs() < 1e-3 || (rho - 0.2).abs() < 1e-3 {
                continue;
            }
            decided += 1;
            let want = rho > 0.2 && rho < 0.4;
            let ang = rnd() * std::f64::consts::TAU;
            let d = Vec2::new(ang.cos(), ang.sin());
            let e = d / d.x.abs().max(d.y.abs());
            let o = p - e * (rnd() * 3.0);
            let line = Line {
                o,
                e,
                g_a: e.dot(p - o),
                g_b: f64::INFINITY,
                shrink: Shrink::Off,
            };
            if let Some(w) = grid.winding(&fig, p, &line, 1.5 * grid.eta, &mut ()) {
                certified += 1;
                assert_eq!(FillRule::EvenOdd.is_inside(w), want, "p = {p:?}");
                assert_eq!(w, fig.winding_2d(p), "p = {p:?}");
            }
        }
        assert!(
            certified as f64 >= 0.999 * decided as f64,
            "{certified} of {decided}"
        );
    }
}
