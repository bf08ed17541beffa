//! Building a grid: the cells' piece lists (piece by piece over the cells its box reaches),
//! certified sample points, sub-cell codes, and their winding numbers by one horizontal line
//! query per row of points.

use kurbo::{CubicBez, ParamCurve, Point, Vec2};

use super::{
    fmax, fmin, sample_point, Cell, Grid, CELLS_PER_PIECE, ETA_REL, MAX_SIDE, SAMPLE_OFFSETS,
    START_MASK, SUB, SUB_MINUS_ONE, SUB_ONE, SUB_PIECES, SUB_ZERO, UNCERTIFIED,
};
use crate::figure::piece::Piece;
use crate::figure::query::{Crossing, Line, Reach, Shrink};
use crate::figure::{group_by_key, PreparedFigure};

/// A cell under construction (see `Grid::build_with`).
struct PendingCell {
    /// The certified sample offset (0 when none is).
    which: u32,
    /// The sample's winding, [`UNCERTIFIED`] when no offset is certified.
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

/// Where a grid's cells lie: shared by the build and its test-only pointwise twin.
pub(super) struct Layout {
    pub lo: Point,
    pub nx: usize,
    pub ny: usize,
    pub cell: Vec2,
    pub inv_cell: Vec2,
    pub eta: f64,
    /// Padding of cells and sub-cells.
    pub pad: f64,
}

impl Layout {
    /// Roughly square cells over the pieces' box, about `cells_per_piece` per piece. `None`
    /// when the figure has no area to grid or too many pieces for 16-bit ids.
    pub fn new(fig: &PreparedFigure, cells_per_piece: usize) -> Option<Layout> {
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
        let target =
            (cells_per_piece * fig.base_pieces.max(1)).clamp(4, MAX_SIDE * MAX_SIDE) as f64;
        let (w, h) = (size.x.max(1e-3 * scale), size.y.max(1e-3 * scale));
        let nx = ((target * w / h).sqrt().round() as usize).clamp(1, MAX_SIDE);
        let ny = ((target / nx as f64).round() as usize).clamp(1, MAX_SIDE);
        let cell = Vec2::new(size.x / nx as f64, size.y / ny as f64);
        let inv_cell = Vec2::new(
            if cell.x > 0.0 { 1.0 / cell.x } else { 0.0 },
            if cell.y > 0.0 { 1.0 / cell.y } else { 0.0 },
        );
        Some(Layout {
            lo,
            nx,
            ny,
            cell,
            inv_cell,
            eta,
            // Cells are filled inflated: a query point may sit (by rounding, or by up to eta
            // outside the box) just beyond its cell, and the ray-line check looks eta around it.
            pad: 4.0 * eta,
        })
    }

    /// Cell `(ix, iy)`, padded.
    pub fn cell_box(&self, ix: usize, iy: usize) -> (Point, Point) {
        let (lo, cell, pad) = (self.lo, self.cell, self.pad);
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
    }

    /// Sub-cell `j` (row-major) of cell `(ix, iy)`: its padded box and its centre.
    pub fn sub_cell(&self, ix: usize, iy: usize, j: u32) -> (Point, Point, Point) {
        let (lo, cell, pad) = (self.lo, self.cell, self.pad);
        let sub_cell = cell / SUB as f64;
        let (sx, sy) = (j % SUB, j / SUB);
        let s_lo = Point::new(
            lo.x + cell.x * ix as f64 + sub_cell.x * sx as f64,
            lo.y + cell.y * iy as f64 + sub_cell.y * sy as f64,
        );
        let s_hi = s_lo + sub_cell;
        (
            s_lo - Vec2::new(pad, pad),
            s_hi + Vec2::new(pad, pad),
            s_lo.midpoint(s_hi),
        )
    }
}

/// The 2-bit code of a piece-free sub-cell with winding `w`.
pub(super) fn sub_code(w: i32) -> u32 {
    match w {
        0 => SUB_ZERO,
        1 => SUB_ONE,
        -1 => SUB_MINUS_ONE,
        _ => SUB_PIECES,
    }
}

/// The sub-cell codes of a cell without pieces whose sample has winding `w`: that winding holds
/// throughout (as `winding` answers for an empty cell), when it is -1, 0 or 1.
pub(super) fn uniform_subs(w: i32) -> u32 {
    if (-1..=1).contains(&w) {
        (0..SUB * SUB).fold(0, |sub, j| sub | sub_code(w) << (2 * j))
    } else {
        0
    }
}

impl Grid {
    /// Builds the grid of a figure (whose pieces and line queries are ready). `None` when the
    /// figure has no area to grid or too many pieces for 16-bit ids.
    pub(crate) fn build(fig: &PreparedFigure) -> Option<Grid> {
        Self::build_with(fig, CELLS_PER_PIECE)
    }

    /// A grid with about `cells_per_piece` cells per piece.
    pub(super) fn build_with(fig: &PreparedFigure, cells_per_piece: usize) -> Option<Grid> {
        let layout = Layout::new(fig, cells_per_piece)?;
        let Layout {
            lo,
            nx,
            ny,
            cell,
            inv_cell,
            eta,
            pad,
        } = layout;
        let hi = fig.piece_hi;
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
                    let (c_lo, c_hi) = layout.cell_box(ix, iy);
                    if shapes[k].touches(pc, c_lo, c_hi) {
                        pairs.push(((iy * nx + ix) as u32, k as u16));
                    }
                }
            }
        }
        let (starts, mut ids) = group_by_key(nx * ny, pairs.iter().map(|&(c, k)| (c as usize, k)));
        drop(pairs);
        // Per cell: which sample offset is certified, its sample's and its piece-free
        // sub-cells' windings (answered below, one horizontal line query per row of points
        // instead of one query per point).
        let mut pending: Vec<PendingCell> = Vec::with_capacity(nx * ny);
        let mut queries: Vec<WindingQuery> = Vec::new();
        for iy in 0..ny {
            for ix in 0..nx {
                let index = pending.len() as u32;
                let cell_ids =
                    &ids[starts[index as usize] as usize..starts[index as usize + 1] as usize];
                let mut p = PendingCell {
                    which: 0,
                    winding: UNCERTIFIED,
                    sub_windings: [0; (SUB * SUB) as usize],
                    free_subs: 0,
                };
                for i in 0..SAMPLE_OFFSETS.len() {
                    let s = sample_point(lo, cell, ix, iy, i);
                    let far =
                        |k: usize| far_from_boxed(&fig.pieces[k], &shapes[k].ctrl, s, 16.0 * eta);
                    // A piece within 16 eta of a sample passes through the sample's own cell
                    // when that disk lies inside the cell (samples sit at least a fifth of a
                    // cell from its sides): then the cell's list holds every piece to check.
                    let certified = if 16.0 * eta < 0.2 * cell.x.min(cell.y) {
                        cell_ids.iter().all(|&k| far(k as usize))
                    } else {
                        (0..fig.pieces.len()).all(far)
                    };
                    if certified {
                        p.which = i as u32;
                        queries.push(WindingQuery {
                            at: s,
                            row: (ny * SUB as usize + iy * SAMPLE_OFFSETS.len() + i) as u32,
                            cell: index,
                            slot: SAMPLE_SLOT,
                        });
                        break;
                    }
                }
                if !cell_ids.is_empty() {
                    for j in 0..SUB * SUB {
                        let (p_lo, p_hi, centre) = layout.sub_cell(ix, iy, j);
                        if cell_ids.iter().any(|&k| {
                            shapes[k as usize].touches(&fig.pieces[k as usize], p_lo, p_hi)
                        }) {
                            continue;
                        }
                        // No piece within the padding: the winding is constant over the
                        // (padded) sub-cell, and far from rounding of the outline.
                        p.free_subs |= 1 << j;
                        queries.push(WindingQuery {
                            at: centre,
                            row: iy as u32 * SUB + j / SUB,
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
            .enumerate()
            .map(|(k, p)| {
                let sub = if starts[k + 1] > starts[k] {
                    (0..SUB * SUB)
                        .filter(|j| p.free_subs & (1 << j) != 0)
                        .fold(0, |sub, j| {
                            sub | sub_code(p.sub_windings[j as usize]) << (2 * j)
                        })
                } else {
                    uniform_subs(p.winding)
                };
                Cell::new(starts[k], p.which, p.winding, sub)
            })
            .collect();
        // Room for the closing entry only (memory_bytes counts the capacity).
        cells.reserve_exact(1);
        if ids.len() > START_MASK as usize {
            return None;
        }
        cells.push(Cell::new(ids.len() as u32, 0, 0, 0));
        ids.shrink_to_fit();
        Some(Grid {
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
        // Grouped stably by row, so x stays increasing within a row.
        let (starts, order) = group_by_key(
            rows as usize,
            queries
                .iter()
                .enumerate()
                .map(|(i, q)| (q.row as usize, i as u32)),
        );
        let b = self.bounds;
        // The line starts and ends outside the figure's box: winding 0 at its start. (Offsets
        // relative to the figure: an absolute one would swamp the positions of a tiny outline.)
        let span = (b.x1 - b.x0).max(b.y1 - b.y0).max(f64::MIN_POSITIVE);
        let x0 = b.x0 - 2.0 * span;
        let x1 = b.x1 + 2.0 * span;
        let mut xs: Vec<Crossing> = Vec::new();
        for r in 0..rows as usize {
            let row = &order[starts[r] as usize..starts[r + 1] as usize];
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
    /// The sub-curves, each with its control points' box (`x0, y0, x1, y1`), computed once:
    /// most cell tests end at that box.
    subs: Vec<(CubicBez, [f64; 4])>,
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
            subs: subs.into_iter().map(|c| (c, cubic_box(&c))).collect(),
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
            .any(|(c, b)| cubic_touches_boxed(*c, b, c_lo, c_hi, PRE_DEPTH))
    }
}

/// Whether a piece may pass through the (inflated) cell box: box overlap, and for a line also
/// the cell's corners not all strictly on one side of it.
pub(super) fn touches(pc: &Piece, c_lo: Point, c_hi: Point) -> bool {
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
    cubic_touches_boxed(c, &cubic_box(&c), c_lo, c_hi, depth)
}

/// The box of a cubic's control points, `[x0, y0, x1, y1]`.
fn cubic_box(c: &CubicBez) -> [f64; 4] {
    let xs = [c.p0.x, c.p1.x, c.p2.x, c.p3.x];
    let ys = [c.p0.y, c.p1.y, c.p2.y, c.p3.y];
    [
        xs.iter().copied().fold(f64::INFINITY, f64::min),
        ys.iter().copied().fold(f64::INFINITY, f64::min),
        xs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        ys.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    ]
}

/// [`cubic_touches`] with the cubic's [`cubic_box`] given.
fn cubic_touches_boxed(c: CubicBez, b: &[f64; 4], c_lo: Point, c_hi: Point, depth: u32) -> bool {
    let [x0, y0, x1, y1] = *b;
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
pub(super) fn far_from(pc: &Piece, p: Point, margin: f64) -> bool {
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
