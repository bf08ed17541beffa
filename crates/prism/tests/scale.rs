//! Scale-freeness: the same glyph placed at 1e-6 and 1e6 world units per em gives the same
//! crossings (ray parameters scaled accordingly) as at 1 unit per em — no absolute epsilon.

mod common;

use std::sync::Arc;

use common::*;
use prismtext_ppf::FillRule;
use prismtext_prism::{Placement, PreparedFigure, PrismInstance, Ray};
use prismtext_testkit::assert_checked;

fn scaled(s: f64) -> Placement {
    let p = oblique_placement();
    Placement {
        origin: p.origin * s,
        x_axis: p.x_axis * s,
        y_axis: p.y_axis * s,
        z_axis: p.z_axis * s,
    }
}

/// The comparison on every fifth glyph of `fonts`, at least `min_rays` scaled rays.
fn check_scales(fonts: &[TestFont], min_rays: usize) {
    let mut rng = Rng(31);
    let mut compared = 0;
    for font in fonts {
        let name = &font.name;
        for glyph in font.glyphs.iter().step_by(5) {
            let fig = Arc::new(PreparedFigure::new(glyph, FillRule::NonZero).unwrap());
            let unit = PrismInstance::new(fig.clone(), scaled(1.0)).unwrap();
            let b = unit.bounds();
            if b.is_empty() {
                continue;
            }
            for _ in 0..10 {
                let target = rng.point_in(&b);
                let dir = rng.unit();
                let origin = target - dir * 3.0;
                let mut base = Vec::new();
                unit.intersect_all(&Ray::new(origin, dir), 0.0, f64::INFINITY, &mut base);
                for s in [1e-6, 1e6] {
                    let inst = PrismInstance::new(fig.clone(), scaled(s)).unwrap();
                    let mut hits = Vec::new();
                    // Same direction vector: t scales with s.
                    inst.intersect_all(&Ray::new(origin * s, dir), 0.0, f64::INFINITY, &mut hits);
                    assert_eq!(
                        hits.len(),
                        base.len(),
                        "{name} /{} s={s}\n{base:?}\n{hits:?}",
                        glyph.name
                    );
                    for (h, g) in hits.iter().zip(&base) {
                        assert_eq!(h.entering, g.entering);
                        assert_eq!(
                            std::mem::discriminant(&h.part),
                            std::mem::discriminant(&g.part)
                        );
                        assert!(
                            (h.t / s - g.t).abs() <= 1e-9 * g.t.abs(),
                            "{} vs {}",
                            h.t / s,
                            g.t
                        );
                    }
                    compared += 1;
                }
            }
        }
    }
    println!("{compared} scaled rays compared");
    assert_checked(compared, min_rays, "scaled rays");
}

#[test]
fn crossings_do_not_depend_on_scale() {
    check_scales(&committed_fonts(), 2000);
}

#[test]
fn crossings_do_not_depend_on_scale_legacy_fonts() {
    let fonts = legacy_fonts("crossings_do_not_depend_on_scale_legacy_fonts");
    if !fonts.is_empty() {
        check_scales(&fonts, 2000);
    }
}
