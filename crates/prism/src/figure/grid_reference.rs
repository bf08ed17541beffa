//! The grid's original, pointwise build (one winding query per sample point), kept to check
//! that the row-batched build makes the very same cells.

use kurbo::{Point, Vec2};

use super::{
    far_from, touches, Cell, ETA_REL, MAX_SIDE, SAMPLE_OFFSETS, SUB, SUB_ONE, SUB_PIECES, SUB_ZERO,
    UNCERTIFIED,
};
use crate::PreparedFigure;

/// Cells and piece ids as the pointwise build makes them.
pub(super) fn cells_pointwise(
    fig: &PreparedFigure,
    cells_per_piece: usize,
    samples: bool,
) -> Option<(Vec<Cell>, Vec<u16>)> {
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
    // Cells are filled inflated: a query point may sit (by rounding, or by up to eta outside
    // the box) just beyond its cell, and the ray-line check looks eta around it.
    let pad = 4.0 * eta;
    let mut cells = Vec::with_capacity(nx * ny + 1);
    let mut ids = Vec::new();
    for iy in 0..ny {
        for ix in 0..nx {
            let c_lo = Point::new(
                lo.x + cell.x * ix as f64 - pad,
                lo.y + cell.y * iy as f64 - pad,
            );
            let c_hi = Point::new(
                lo.x + cell.x * (ix + 1) as f64 + pad,
                lo.y + cell.y * (iy + 1) as f64 + pad,
            );
            let start = ids.len() as u32;
            for (k, pc) in fig.pieces.iter().enumerate() {
                if touches(pc, c_lo, c_hi) {
                    ids.push(k as u16);
                }
            }
            let mut winding = UNCERTIFIED;
            let mut which = 0u32;
            let offsets = if samples { &SAMPLE_OFFSETS[..] } else { &[] };
            for (i, &(fx, fy)) in offsets.iter().enumerate() {
                let s = Point::new(
                    lo.x + cell.x * (ix as f64 + fx),
                    lo.y + cell.y * (iy as f64 + fy),
                );
                if fig.pieces.iter().all(|pc| far_from(pc, s, 16.0 * eta)) {
                    winding = fig.winding_2d(s);
                    which = i as u32;
                    break;
                }
            }
            let mut sub = 0u32;
            if samples && ids.len() > start as usize {
                let cell_ids = &ids[start as usize..];
                let sub_cell = cell / SUB as f64;
                for j in 0..SUB * SUB {
                    let (sx, sy) = (j % SUB, j / SUB);
                    let s_lo = Point::new(
                        lo.x + cell.x * ix as f64 + sub_cell.x * sx as f64,
                        lo.y + cell.y * iy as f64 + sub_cell.y * sy as f64,
                    );
                    let s_hi = s_lo + sub_cell;
                    let (p_lo, p_hi) = (s_lo - Vec2::new(pad, pad), s_hi + Vec2::new(pad, pad));
                    if cell_ids
                        .iter()
                        .any(|&k| touches(&fig.pieces[k as usize], p_lo, p_hi))
                    {
                        continue;
                    }
                    // No piece within the padding: the winding is constant over the
                    // (padded) sub-cell, and far from rounding of the outline.
                    let code = match fig.winding_2d(s_lo.midpoint(s_hi)) {
                        0 => SUB_ZERO,
                        1 => SUB_ONE,
                        _ => SUB_PIECES,
                    };
                    sub |= code << (2 * j);
                }
            } else if samples && (winding == 0 || winding == 1) {
                // No piece within the padding of the cell: its sample's winding holds
                // throughout (as `winding` answers for an empty cell), now without a call.
                let code = if winding == 0 { SUB_ZERO } else { SUB_ONE };
                for j in 0..SUB * SUB {
                    sub |= code << (2 * j);
                }
            }
            cells.push(Cell::new(start, which, winding, sub));
        }
    }
    cells.push(Cell::new(ids.len() as u32, 0, 0, 0));
    Some((cells, ids))
}

/// Every glyph of the given fonts: the row-batched build equals the pointwise one, cell for
/// cell (sample windings, sub-cell codes, piece lists), for both grids.
fn check_fonts(paths: &[std::path::PathBuf]) -> usize {
    use super::{Grid, CELLS_PER_PIECE, WALK_CELLS_PER_PIECE};
    let mut checked = 0;
    for path in paths {
        let font = prismtext_ppf::read_ppf(path).expect("font");
        for g in &font.glyphs {
            let Ok(fig) = PreparedFigure::new(g, font.info.fill_rule) else {
                continue;
            };
            for (per_piece, samples) in [(CELLS_PER_PIECE, true), (WALK_CELLS_PER_PIECE, false)] {
                let fast = Grid::build_with(&fig, per_piece, samples).map(|g| (g.cells, g.ids));
                let slow = cells_pointwise(&fig, per_piece, samples);
                assert!(
                    fast == slow,
                    "{}: glyph '{}': the grids differ (samples: {samples})",
                    path.display(),
                    g.name
                );
                checked += 1;
            }
        }
    }
    checked
}

#[test]
fn row_batched_build_equals_pointwise_build_on_shipped_fonts() {
    let dir = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../fonts"));
    let paths: Vec<_> = [
        "NimbusRoman-Regular.ppf",
        "Musica.ppf",
        "DejaVuSansMono.ppf",
    ]
    .iter()
    .map(|f| dir.join(f))
    .filter(|p| p.exists())
    .collect();
    if paths.is_empty() {
        eprintln!("SKIPPED: no shipped fonts in {}", dir.display());
        return;
    }
    assert!(check_fonts(&paths) > 1000);
}

#[test]
fn row_batched_build_equals_pointwise_build_on_legacy_fonts() {
    let dir = std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/rtrace/fonts"
    ));
    let Ok(entries) = std::fs::read_dir(dir) else {
        eprintln!("SKIPPED: {} not found", dir.display());
        return;
    };
    let mut paths: Vec<_> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "ppf"))
        .collect();
    paths.sort();
    assert!(check_fonts(&paths) > 1000);
}
