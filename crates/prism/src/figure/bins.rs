//! Line-space bins for the stretch query: the pieces a 2D line can meet, looked up by the
//! line's slope and offset.
//!
//! A query line is either x-dominant (`|e.x| >= |e.y|`: coordinates `u = x`, `v = y`) or
//! y-dominant (`u = y`, `v = x`); in its family it is `v = v_c + s (u - u_c)` with slope
//! `s = e_v e_u ∈ [-1, 1]` (exact: `e_u = ±1`) and `v_c` its offset at the figure's centre
//! `u_c`. Each family's `(s, v_c)` rectangle is cut into bins, and each bin lists every piece
//! whose box some line of the bin meets (padded), in ray order for either direction. A query then tests only
//! the pieces of one bin whose u-range meets its stretch.
//!
//! The lists only cull: each listed piece is decided by the same [`piece_step`] as everywhere
//! else, and a piece left out has its box wholly on one side of the line, so it has no
//! crossing (a monotone piece lies in the box of its end points). The bins are padded far
//! beyond the rounding of the query's slope, offset and `h` values for lines through points
//! within [`FAR_REL`] sizes of the figure; a farther line takes the runs' line method.

use super::query::{fmax, fmin, piece_step, CrossingSink, Line};
use super::{group_by_key, PreparedFigure};
use crate::stats::Sink;

/// Bins' padding, relative to the figure's size (or its coordinates' magnitude if larger).
const PAD_REL: f64 = 1e-9;
/// Lines through a point farther than this (in figure sizes, L1 from the centre) take the
/// runs: the rounding of their offset could approach the padding.
const FAR_REL: f64 = 1e5;
/// Padding of the stretch's u-range, relative to the figure's size: 4 `eta`, as the grid's.
const STRETCH_PAD_REL: f64 = 4.0 * super::grid::ETA_REL;
/// Bins per axis of a family: about this many per √pieces (before the halving of long ones).
const BINS_PER_ROOT_PIECE: f64 = 4.0;
/// Most bins per axis.
const MAX_SIDE: usize = 32;
/// Most pieces of a figure with bins (8-bit ids); larger ones take the runs.
pub(crate) const MAX_PIECES: usize = 256;

/// One family of lines (see the module docs).
#[derive(Clone, Debug)]
struct Family {
    u_c: f64,
    v_c: f64,
    /// Lowest offset of the bins.
    v0: f64,
    /// Bins per unit of offset.
    inv_dv: f64,
    /// `side / 2`: bins per unit of slope.
    half_side: f64,
    /// Bins along the slope and along the offset.
    side: u32,
    /// `side² + 1` list starts (bin `js * side + jv`).
    start: Vec<u16>,
    /// Each bin's pieces by increasing u-range start (for lines going towards +u)...
    ids: Vec<u8>,
    /// ... and by decreasing u-range end (towards -u), the same slices of another list.
    ids_down: Vec<u8>,
}

/// The bins of both families.
#[derive(Clone, Debug)]
pub(crate) struct LineBins {
    fams: [Family; 2],
    /// See [`FAR_REL`].
    far: f64,
    /// See [`STRETCH_PAD_REL`].
    stretch_pad: f64,
}

impl LineBins {
    /// The bins of `fig`, or `None` for a figure without pieces, without extent, or with more
    /// than [`MAX_PIECES`] pieces.
    pub(crate) fn build(fig: &PreparedFigure) -> Option<LineBins> {
        let n = fig.pieces.len();
        if n == 0 || n > MAX_PIECES {
            return None;
        }
        let (lo, hi) = (fig.piece_lo, fig.piece_hi);
        let size = (hi.x - lo.x).max(hi.y - lo.y);
        if !(size > 0.0 && size.is_finite()) {
            return None;
        }
        let side = ((BINS_PER_ROOT_PIECE * (fig.base_pieces as f64).sqrt()).round() as usize)
            .clamp(4, MAX_SIDE);
        // Relative to the coordinates' magnitude too: an outline far from its origin has
        // coarser rounding.
        let mag = size.max(lo.x.abs().max(lo.y.abs()).max(hi.x.abs().max(hi.y.abs())));
        let pad = PAD_REL * mag;
        let [f0, f1] = [0, 1].map(|f| Family::build(fig, f == 1, side, pad));
        let fams = [f0?, f1?];
        Some(LineBins {
            fams,
            far: FAR_REL * size,
            stretch_pad: STRETCH_PAD_REL * size,
        })
    }

    /// Heap and inline bytes.
    pub(crate) fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>()
            + self
                .fams
                .iter()
                .map(|f| f.start.capacity() * 2 + f.ids.capacity() + f.ids_down.capacity())
                .sum::<usize>()
    }

    /// The crossings of the stretch `(line.g_a, line.g_b)`, pushed unsorted (those at or before
    /// `g_a` are dropped: the caller knows the winding there); `lambda` is the stretch in units
    /// of the line parameter. Returns false (nothing done) for a line through
    /// a point too far from the figure (the caller uses the runs instead).
    #[inline]
    pub(crate) fn stretch_query<S: Sink, C: CrossingSink>(
        &self,
        fig: &PreparedFigure,
        line: &mut Line,
        (lambda_a, lambda_b): (f64, f64),
        out: &mut C,
        sink: &mut S,
    ) -> bool {
        let xdom = line.e.x.abs() >= line.e.y.abs();
        let fam = &self.fams[!xdom as usize];
        let (o_u, o_v, e_u, e_v) = if xdom {
            (line.o.x, line.o.y, line.e.x, line.e.y)
        } else {
            (line.o.y, line.o.x, line.e.y, line.e.x)
        };
        let dist = (o_u - fam.u_c).abs() + (o_v - fam.v_c).abs();
        if dist > self.far || dist.is_nan() {
            return false;
        }
        if line.g_a.partial_cmp(&line.g_b) != Some(std::cmp::Ordering::Less) {
            return true;
        }
        sink.count(|s| s.stretches_by_bins += 1);
        let slope = e_v * e_u;
        let jv = (o_v + (fam.u_c - o_u) * slope - fam.v0) * fam.inv_dv;
        // Outside every bin: the line meets no piece's box.
        if !(jv >= 0.0 && jv < fam.side as f64) {
            return true;
        }
        let js = (((slope + 1.0) * fam.half_side) as u32).min(fam.side - 1);
        let k = (js * fam.side + jv as u32) as usize;
        let range = fam.start[k] as usize..fam.start[k + 1] as usize;
        let (u0, u1) = (o_u + e_u * lambda_a, o_u + e_u * lambda_b);
        let pad = self.stretch_pad;
        let (ua, ub) = (fmin(u0, u1) - pad, fmax(u0, u1) + pad);
        let ee = line.e.dot(line.e);
        let g_per_u = ee * e_u;
        let g_scale = fmax(((ua - o_u) * g_per_u).abs(), ((ub - o_u) * g_per_u).abs());
        let pad_g = 1.5 * pad + 1e-12 * fmax(line.g_a.abs(), g_scale);
        // In ray order of the boxes' near ends: past a box starting beyond the (shrinking)
        // stretch, every later one does too.
        let forward = e_u > 0.0;
        let ids = if forward {
            &fam.ids[range]
        } else {
            &fam.ids_down[range]
        };
        let scan = Scan {
            o_u,
            g_per_u,
            pad_g,
            ua,
            ub,
        };
        match (xdom, forward) {
            (true, true) => scan.run::<true, true, S, C>(fig, ids, line, out, sink),
            (true, false) => scan.run::<true, false, S, C>(fig, ids, line, out, sink),
            (false, true) => scan.run::<false, true, S, C>(fig, ids, line, out, sink),
            (false, false) => scan.run::<false, false, S, C>(fig, ids, line, out, sink),
        }
        true
    }
}

/// The per-query constants of a bin's scan.
struct Scan {
    o_u: f64,
    g_per_u: f64,
    pad_g: f64,
    /// The stretch's padded u-range.
    ua: f64,
    ub: f64,
}

impl Scan {
    /// Tests the listed pieces (x-dominant line: `X`; listed by increasing u: `FORWARD`),
    /// stopping at the first whose box starts past the stretch. The u-range of a piece is that
    /// of its end points (monotone), which are loaded for its `h` values anyway.
    #[inline(always)]
    fn run<const X: bool, const FORWARD: bool, S: Sink, C: CrossingSink>(
        &self,
        fig: &PreparedFigure,
        ids: &[u8],
        line: &mut Line,
        out: &mut C,
        sink: &mut S,
    ) {
        for &id in ids {
            let pc = &fig.pieces[id as usize];
            let (p0, p3) = (pc.p[0], pc.p[3]);
            let (a, b) = if X { (p0.x, p3.x) } else { (p0.y, p3.y) };
            let (lo, hi) = (fmin(a, b), fmax(a, b));
            let near = if FORWARD { lo } else { hi };
            if (near - self.o_u) * self.g_per_u - self.pad_g >= line.g_b {
                break;
            }
            sink.count(|s| s.bin_pieces_listed += 1);
            if hi < self.ua || lo > self.ub {
                continue;
            }
            let (h0, h3) = (line.h(p0), line.h(p3));
            piece_step(pc, id as u32, h0, h3, line, out, sink);
        }
    }
}

impl Family {
    /// The bins of the x-dominant (`y_dom` false) or y-dominant family; `None` when the lists
    /// hold more entries than 16-bit starts can address.
    fn build(fig: &PreparedFigure, y_dom: bool, side: usize, pad: f64) -> Option<Family> {
        let uv = |p: kurbo::Point| if y_dom { (p.y, p.x) } else { (p.x, p.y) };
        let (lo_u, lo_v) = uv(fig.piece_lo);
        let (hi_u, hi_v) = uv(fig.piece_hi);
        let u_c = 0.5 * (lo_u + hi_u);
        let v_c = 0.5 * (lo_v + hi_v);
        let half_w = 0.5 * (hi_u - lo_u);
        // Every line of slope within [-1, 1] meeting the pieces' box has its offset in here.
        let v0 = lo_v - half_w - 2.0 * pad;
        let v1 = hi_v + half_w + 2.0 * pad;
        let dv = (v1 - v0) / side as f64;
        let inv_dv = 1.0 / dv;
        if !(inv_dv.is_finite() && dv > 0.0) {
            // A figure too small (or too large) for the bins' arithmetic: the runs serve.
            return None;
        }
        let j = |v: f64| (((v - v0) * inv_dv).floor().max(0.0) as usize).min(side - 1);
        // (bin, piece) pairs, grouped by piece: `first[i]..first[i + 1]` are piece i's.
        let mut pairs: Vec<(usize, u8)> = Vec::new();
        let mut first = Vec::with_capacity(fig.pieces.len() + 1);
        for (i, pc) in fig.pieces.iter().enumerate() {
            first.push(pairs.len());
            let ((pu0, pv0), (pu1, pv1)) = (uv(pc.lo()), uv(pc.hi()));
            for js in 0..side {
                // The bin's slopes, widened beyond the rounding of the query's bin index.
                let s0 = -1.0 + 2.0 * js as f64 / side as f64 - 1e-12;
                let s1 = -1.0 + 2.0 * (js + 1) as f64 / side as f64 + 1e-12;
                // s (u - u_c) over the bin's slopes and the box's u-range: bilinear, so its
                // extremes are at the corners.
                let c = [
                    s0 * (pu0 - u_c),
                    s0 * (pu1 - u_c),
                    s1 * (pu0 - u_c),
                    s1 * (pu1 - u_c),
                ];
                let mn = c.iter().copied().fold(f64::INFINITY, f64::min);
                let mx = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                // Offsets v_c of the lines that meet the padded box.
                let (a, b) = (pv0 - mx - pad, pv1 - mn + pad);
                if b < v0 || a > v1 {
                    continue;
                }
                for jv in j(a)..=j(b) {
                    pairs.push((js * side + jv, i as u8));
                }
            }
        }
        first.push(pairs.len());
        if pairs.len() > u16::MAX as usize {
            return None;
        }
        // Each bin's lists in order of the pieces' u-range starts (ids) and of their ends,
        // decreasing (ids_down): the pairs grouped by bin, stably, taken piece by piece in
        // those two orders (ties stay in piece order).
        let by_bin = |order: &[usize]| {
            group_by_key(
                side * side,
                order
                    .iter()
                    .flat_map(|&i| pairs[first[i]..first[i + 1]].iter().copied()),
            )
        };
        let u_range: Vec<(f64, f64)> = fig
            .pieces
            .iter()
            .map(|pc| (uv(pc.lo()).0, uv(pc.hi()).0))
            .collect();
        let mut order: Vec<usize> = (0..u_range.len()).collect();
        order.sort_by(|&a, &b| u_range[a].0.total_cmp(&u_range[b].0));
        let (starts, ids) = by_bin(&order);
        order.sort_by(|&a, &b| u_range[b].1.total_cmp(&u_range[a].1).then(a.cmp(&b)));
        let (_, ids_down) = by_bin(&order);
        let start = starts.iter().map(|&s| s as u16).collect();
        Some(Family {
            u_c,
            v_c,
            v0,
            inv_dv,
            half_side: 0.5 * side as f64,
            side: side as u32,
            start,
            ids,
            ids_down,
        })
    }
}

#[cfg(test)]
mod tests {
    use kurbo::{Point, Vec2};

    use crate::figure::query::{Crossing, Line, Shrink};

    /// Crossings sorted by position, then piece.
    fn sorted(mut v: Vec<Crossing>) -> Vec<Crossing> {
        v.sort_by(|a, b| a.g.total_cmp(&b.g).then(a.piece.cmp(&b.piece)));
        v
    }

    /// Every glyph of the given fonts: for random lines and stretches, the bins find exactly
    /// the crossings the runs' line method finds (same positions, pieces, parameters and signs),
    /// and a nearest-hit query the same first crossings.
    fn check_fonts(paths: &[std::path::PathBuf], rays_per_glyph: usize) -> usize {
        let mut rnd = crate::test_support::uniform(0x2545_f491_4f6c_dd1d);
        let mut checked = 0;
        crate::test_support::for_each_figure(paths, |path, name, fig| {
            let Some(bins) = &fig.bins else {
                return;
            };
            let (lo, hi) = (fig.piece_lo, fig.piece_hi);
            let size = (hi.x - lo.x).max(hi.y - lo.y);
            for _ in 0..rays_per_glyph {
                // A point near the figure, a direction, an origin up to 3 sizes back;
                // or, half the time, a line exactly through a piece's vertex along an
                // axis, a diagonal or a slope on a bin boundary.
                let special = rnd() < 0.5;
                let (o, e, l0) = if special {
                    let pc = &fig.pieces[(rnd() * fig.pieces.len() as f64) as usize];
                    let ns = bins.fams[0].side as f64;
                    let k = (rnd() * (ns + 1.0)).floor();
                    let s_k = -1.0 + 2.0 * k / ns;
                    let sign = if rnd() < 0.5 { 1.0 } else { -1.0 };
                    let e = match (rnd() * 6.0) as u32 {
                        0 => Vec2::new(1.0, 0.0),
                        1 => Vec2::new(0.0, 1.0),
                        2 => Vec2::new(1.0, 1.0),
                        3 => Vec2::new(1.0, -1.0),
                        4 => Vec2::new(1.0, s_k),
                        _ => Vec2::new(s_k, 1.0),
                    } * sign;
                    (pc.p[0], e, size * (4.0 * rnd() - 2.0))
                } else {
                    let p = Point::new(
                        lo.x + (hi.x - lo.x) * (1.4 * rnd() - 0.2),
                        lo.y + (hi.y - lo.y) * (1.4 * rnd() - 0.2),
                    );
                    let ang = rnd() * std::f64::consts::TAU;
                    let d = Vec2::new(ang.cos(), ang.sin());
                    let e = d / d.x.abs().max(d.y.abs());
                    (p - e * (3.0 * size * rnd()), e, 4.0 * size * rnd())
                };
                let ee = e.dot(e);
                // A stretch somewhere along the line, sometimes unbounded.
                let l1 = if rnd() < 0.2 {
                    f64::INFINITY
                } else {
                    l0 + 2.0 * size * rnd()
                };
                let line = Line {
                    o,
                    e,
                    g_a: l0 * ee,
                    g_b: l1 * ee,
                    shrink: Shrink::Off,
                };
                let mut by_bins = Vec::new();
                let mut l = line;
                assert!(bins.stretch_query(fig, &mut l, (l0, l1), &mut by_bins, &mut ()));
                let mut by_runs = Vec::new();
                let mut l = line;
                fig.line_query::<false, _, _>(&mut l, &mut by_runs, &mut ());
                let (by_bins, by_runs) = (sorted(by_bins), sorted(by_runs));
                assert_eq!(
                    by_bins,
                    by_runs,
                    "{}: glyph '{}', line {line:?}",
                    path.display(),
                    name
                );
                // Nearest-hit form: the first crossings agree.
                let mut near = Vec::new();
                let mut l = Line {
                    shrink: Shrink::Lower,
                    ..line
                };
                bins.stretch_query(fig, &mut l, (l0, l1), &mut near, &mut ());
                let near = sorted(near);
                let first = |v: &[Crossing]| -> Vec<Crossing> {
                    v.iter().filter(|c| c.g == v[0].g).copied().collect()
                };
                assert_eq!(near.is_empty(), by_runs.is_empty());
                if !near.is_empty() {
                    assert_eq!(first(&near), first(&by_runs), "glyph '{}'", name);
                }
                checked += 1;
            }
        });
        checked
    }

    #[test]
    fn bins_find_the_crossings_of_the_line_method_on_shipped_fonts() {
        let paths = crate::test_support::shipped_fonts(&["NimbusRoman-Regular.ppf", "Musica.ppf"]);
        let lines = prismtext_testkit::assert_checked(check_fonts(&paths, 40), 10_000, "lines");
        println!("{lines} lines checked");
    }

    #[test]
    fn bins_find_the_crossings_of_the_line_method_on_legacy_fonts() {
        let paths = crate::test_support::legacy_fonts();
        if !paths.is_empty() {
            let lines = prismtext_testkit::assert_checked(check_fonts(&paths, 40), 10_000, "lines");
            println!("{lines} lines checked");
        }
    }
}
