//! Test 1: head-on rays (along the extrusion) for every glyph of the test fonts (each with its
//! own fill rule), against the independent subdivision oracle; points within 1e-9 em of the
//! outline are excluded.

mod common;

use std::sync::Arc;

use common::oracle::{winding, Oracle};
use common::*;
use kurbo::Point;
use prismtext_ppf::FillRule;
use prismtext_prism::{DVec3, HitPart, PreparedFigure, PrismInstance, Ray};
use prismtext_testkit::assert_checked;

/// The oracle certifies a distance > EPS from the outline and abstains only within 3·EPS,
/// so exactly a subset of the points within 1e-9 em of the outline is excluded.
const EPS: f64 = 3e-10;

#[derive(Default, Debug)]
struct Tally {
    rays: u64,
    checked: u64,
    excluded: u64,
    inside: u64,
    mismatches: u64,
}

fn run(fonts: &[TestFont], grid: usize) -> Tally {
    let mut tally = Tally::default();
    for font in fonts {
        for glyph in &font.glyphs {
            check_glyph(glyph, font.fill, grid, &mut tally, &font.name);
        }
    }
    tally
}

fn check_glyph(
    glyph: &prismtext_ppf::Glyph,
    fill: FillRule,
    grid: usize,
    tally: &mut Tally,
    font: &str,
) {
    let fig = Arc::new(PreparedFigure::new(glyph, fill).expect("figure"));
    let Some(b) = glyph.bounding_box() else {
        return;
    };
    let straight = PrismInstance::new(fig.clone(), simple_placement(1.0, 1.0)).unwrap();
    let oblique_p = oblique_placement();
    let oblique = PrismInstance::new(fig.clone(), oblique_p).unwrap();
    // A 1e-10 em tilt makes the projected ray a tiny segment: the line path, not the point path.
    let tilt = (oblique_p.x_axis * 0.6 + oblique_p.y_axis * 0.8) * 1e-10;
    let (w, h) = (b.width() * 1.04, b.height() * 1.04);
    let (x0, y0) = (b.x0 - b.width() * 0.02, b.y0 - b.height() * 0.02);
    let mut hits = Vec::new();
    for i in 0..grid {
        for j in 0..grid {
            let u = x0 + w * (i as f64 + 0.37) / grid as f64;
            let v = y0 + h * (j as f64 + 0.61) / grid as f64;
            let p = Point::new(u, v);
            tally.rays += 2;
            let expect = match winding(glyph, p, EPS) {
                Oracle::Near => {
                    tally.excluded += 2;
                    continue;
                }
                Oracle::Winding(k) => fill.is_inside(k),
            };
            tally.checked += 2;
            tally.inside += 2 * expect as u64;
            // Straight: exactly along the extrusion, from below the base cap.
            let ray = Ray::new(DVec3::new(u, v, -0.5), DVec3::Z);
            hits.clear();
            straight.intersect_all(&ray, 0.0, f64::INFINITY, &mut hits);
            let ok = if expect {
                hits.len() == 2
                    && hits[0].part == HitPart::BaseCap
                    && hits[0].entering
                    && hits[0].t == 0.5
                    && hits[1].part == HitPart::TopCap
                    && !hits[1].entering
                    && hits[1].t == 1.5
            } else {
                hits.is_empty()
            };
            let ok = ok && straight.contains(DVec3::new(u, v, 0.5)) == expect;
            // Oblique and tilted, from above the top cap going down.
            let origin = oblique_p.to_world(DVec3::new(u, v, 1.5));
            let ray2 = Ray::new(origin, -(oblique_p.z_axis + tilt));
            let first = oblique.intersect(&ray2, 0.0, f64::INFINITY);
            let ok2 = match first {
                Some(hit) => {
                    expect
                        && hit.entering
                        && hit.part == HitPart::TopCap
                        && (hit.t - 0.5).abs() < 1e-12
                }
                None => !expect,
            };
            if !ok || !ok2 {
                tally.mismatches += 1;
                if tally.mismatches <= 10 {
                    eprintln!(
                        "MISMATCH {font} /{} at ({u}, {v}): oracle inside={expect}, straight {hits:?}, oblique {first:?}",
                        glyph.name
                    );
                }
            }
        }
    }
}

/// Checks a run's tally: no mismatch, at least `min_rays` rays, nearly all of them decided.
fn check(t: &Tally, min_rays: usize) {
    println!("head-on: {t:?}");
    assert_eq!(t.mismatches, 0, "{t:?}");
    assert_checked(t.rays as usize, min_rays, "rays");
    assert_checked(
        t.checked as usize,
        t.rays as usize * 9 / 10,
        "oracle-decided rays",
    );
}

#[test]
fn head_on_rays_small_grid() {
    check(&run(&committed_fonts(), 12), 150_000);
}

#[test]
fn head_on_rays_small_grid_legacy_fonts() {
    let fonts = legacy_fonts("head_on_rays_small_grid_legacy_fonts");
    if !fonts.is_empty() {
        check(&run(&fonts, 12), 150_000);
    }
}

/// The full run: >= 1,000,000 rays on the committed fonts, and as many on the legacy ones.
/// `cargo test --release -p prismtext-prism --test head_on -- --ignored --nocapture`
#[test]
#[ignore]
fn head_on_rays_million() {
    check(&run(&committed_fonts(), 32), 1_000_000);
    let fonts = legacy_fonts("head_on_rays_million (legacy fonts)");
    if !fonts.is_empty() {
        check(&run(&fonts, 32), 1_000_000);
    }
}
