//! The grid's original, pointwise build (one winding query per sample point), kept to check
//! that the row-batched build makes the very same cells.

use super::build::{far_from, sub_code, touches, uniform_subs, Layout};
use super::{sample_point, Cell, SAMPLE_OFFSETS, SUB, UNCERTIFIED};
use crate::PreparedFigure;

/// Cells and piece ids as the pointwise build makes them: every piece tested against every
/// cell, one `winding_2d` per sample point.
pub(super) fn cells_pointwise(
    fig: &PreparedFigure,
    cells_per_piece: usize,
) -> Option<(Vec<Cell>, Vec<u16>)> {
    let layout = Layout::new(fig, cells_per_piece)?;
    let mut cells = Vec::with_capacity(layout.nx * layout.ny + 1);
    let mut ids = Vec::new();
    for iy in 0..layout.ny {
        for ix in 0..layout.nx {
            let (c_lo, c_hi) = layout.cell_box(ix, iy);
            let start = ids.len() as u32;
            for (k, pc) in fig.pieces.iter().enumerate() {
                if touches(pc, c_lo, c_hi) {
                    ids.push(k as u16);
                }
            }
            let mut winding = UNCERTIFIED;
            let mut which = 0u32;
            for i in 0..SAMPLE_OFFSETS.len() {
                let s = sample_point(layout.lo, layout.cell, ix, iy, i);
                if fig
                    .pieces
                    .iter()
                    .all(|pc| far_from(pc, s, 16.0 * layout.eta))
                {
                    winding = fig.winding_2d(s);
                    which = i as u32;
                    break;
                }
            }
            let mut sub = 0u32;
            if ids.len() > start as usize {
                let cell_ids = &ids[start as usize..];
                for j in 0..SUB * SUB {
                    let (p_lo, p_hi, centre) = layout.sub_cell(ix, iy, j);
                    if !cell_ids
                        .iter()
                        .any(|&k| touches(&fig.pieces[k as usize], p_lo, p_hi))
                    {
                        sub |= sub_code(fig.winding_2d(centre)) << (2 * j);
                    }
                }
            } else {
                sub = uniform_subs(winding);
            }
            cells.push(Cell::new(start, which, winding, sub));
        }
    }
    cells.push(Cell::new(ids.len() as u32, 0, 0, 0));
    Some((cells, ids))
}

/// Every glyph of the given fonts: the row-batched build equals the pointwise one, cell for
/// cell (sample windings, sub-cell codes, piece lists).
fn check_fonts(paths: &[std::path::PathBuf]) -> usize {
    use super::{Grid, CELLS_PER_PIECE};
    let mut checked = 0;
    crate::test_support::for_each_figure(paths, |path, name, fig| {
        let fast = Grid::build_with(fig, CELLS_PER_PIECE).map(|g| (g.cells, g.ids));
        let slow = cells_pointwise(fig, CELLS_PER_PIECE);
        assert!(
            fast == slow,
            "{}: glyph '{name}': the grids differ",
            path.display()
        );
        checked += 1;
    });
    checked
}

#[test]
fn row_batched_build_equals_pointwise_build_on_shipped_fonts() {
    let paths = crate::test_support::shipped_fonts(&[
        "NimbusRoman-Regular.ppf",
        "Musica.ppf",
        "DejaVuSansMono.ppf",
    ]);
    let glyphs = prismtext_testkit::assert_checked(check_fonts(&paths), 1000, "glyphs");
    println!("{glyphs} glyphs: row-batched grid = pointwise grid");
}

#[test]
fn row_batched_build_equals_pointwise_build_on_legacy_fonts() {
    let paths = crate::test_support::legacy_fonts();
    if !paths.is_empty() {
        let glyphs = prismtext_testkit::assert_checked(check_fonts(&paths), 1000, "glyphs");
        println!("{glyphs} legacy glyphs: row-batched grid = pointwise grid");
    }
}
