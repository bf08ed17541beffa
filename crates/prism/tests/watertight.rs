//! Test 4: along any ray, the crossings of a closed prism alternate enter/leave and pair up; the
//! inside state between crossings agrees with the independent oracle; a ray starting inside
//! first leaves; restricting the parameter range does not change the crossings.

mod common;

use std::sync::Arc;

use common::oracle::{winding, Oracle};
use common::*;
use kurbo::Point;
use prismtext_ppf::{FillRule, Glyph};
use prismtext_prism::{
    Aabb, DVec3, FastStats, Hit, HitPart, Placement, PreparedFigure, PrismInstance, Ray,
};
use prismtext_testkit::assert_checked;

/// The inside state on the open stretch between consecutive crossings agrees with the oracle
/// (sampled where the oracle can decide). Returns the number of decided samples.
pub fn check_states(
    inst: &PrismInstance,
    glyph: &Glyph,
    ray: &Ray,
    hits: &[Hit],
) -> Result<u32, String> {
    let mut decided = 0;
    for pair in hits.windows(2) {
        let (a, b) = (pair[0].t, pair[1].t);
        if b - a <= 1e-7 * (a.abs() + b.abs() + 1.0) {
            continue;
        }
        for f in [0.25, 0.5, 0.75] {
            let l = inst.frame().point(ray.at(a + (b - a) * f));
            if l.z < 1e-9 || l.z > 1.0 - 1e-9 {
                continue;
            }
            let Oracle::Winding(w) = winding(glyph, Point::new(l.x, l.y), 7e-10) else {
                continue;
            };
            let inside = inst.figure().fill_rule().is_inside(w);
            decided += 1;
            if inside != pair[0].entering {
                return Err(format!(
                    "state between t={a} and t={b} (f={f}) is inside={inside} by the oracle, hits say {}: {hits:?}",
                    pair[0].entering
                ));
            }
        }
    }
    Ok(decided)
}

/// Every crossing of the whole line, after checking that they pair up and agree with the
/// oracle (panics naming the font, glyph and ray otherwise); and the oracle-decided states.
fn checked_crossings(
    name: &str,
    inst: &PrismInstance,
    glyph: &Glyph,
    ray: &Ray,
) -> (Vec<Hit>, u32) {
    let mut all = Vec::new();
    inst.intersect_all(ray, f64::NEG_INFINITY, f64::INFINITY, &mut all);
    if let Err(e) = watertight(&all) {
        panic!("{name} /{}: {e} ray {ray:?}", glyph.name);
    }
    match check_states(inst, glyph, ray, &all) {
        Ok(n) => (all, n),
        Err(e) => panic!("{name} /{}: {e} ray {ray:?}", glyph.name),
    }
}

fn placements() -> [Placement; 3] {
    let sheared = Placement {
        origin: DVec3::new(-2.0, 1.0, 0.5),
        x_axis: DVec3::new(3.0, 0.0, 0.0),
        y_axis: DVec3::new(0.9, 3.0, 0.0),  // italic shear
        z_axis: DVec3::new(0.0, 0.0, -0.7), // extrusion towards -z
    };
    [simple_placement(1.0, 0.3), oblique_placement(), sheared]
}

/// Calls `f` with every glyph's instance under each of [`placements`] (non-empty boxes only),
/// with the placement and the instance's box.
fn for_each_instance(
    glyphs: &[Glyph],
    fill: FillRule,
    mut f: impl FnMut(&Glyph, &PrismInstance, &Placement, Aabb),
) {
    for glyph in glyphs {
        let fig = Arc::new(PreparedFigure::new(glyph, fill).unwrap());
        for p in placements() {
            let inst = PrismInstance::new(fig.clone(), p).unwrap();
            let b = inst.bounds();
            if !b.is_empty() {
                f(glyph, &inst, &p, b);
            }
        }
    }
}

/// The checks of [`run_font`] on every glyph of `fonts`: the rays and oracle-decided states.
fn run(fonts: &[TestFont], rays_per_glyph: usize, fill: FillRule, seed: u64) -> (usize, usize) {
    let mut totals = (0, 0);
    for font in fonts {
        let (r, d) = run_font(&font.name, &font.glyphs, rays_per_glyph, fill, seed);
        totals = (totals.0 + r, totals.1 + d);
    }
    totals
}

/// The checks on rays through every glyph of `glyphs`.
fn run_font(
    name: &str,
    glyphs: &[Glyph],
    rays_per_glyph: usize,
    fill: FillRule,
    seed: u64,
) -> (usize, usize) {
    let mut rng = Rng(seed);
    let mut rays = 0;
    let mut decided = 0;
    for_each_instance(glyphs, fill, |glyph, inst, p, b| {
        for k in 0..rays_per_glyph {
            let target = rng.point_in(&b);
            let mut dir = rng.unit();
            if k % 5 == 0 {
                // Parallel to the caps.
                dir = dir - p.z_axis * (dir.dot(p.z_axis) / p.z_axis.length_squared());
            }
            let ray = Ray::new(target, dir);
            rays += 1;
            let (all, n) = checked_crossings(name, inst, glyph, &ray);
            decided += n as usize;
            // Same crossings when the range starts at the origin.
            let mut fwd = Vec::new();
            inst.intersect_all(&ray, 0.0, f64::INFINITY, &mut fwd);
            let tail: Vec<&Hit> = all.iter().filter(|h| h.t > 0.0).collect();
            assert_eq!(
                tail.len(),
                fwd.len(),
                "{name} /{} {ray:?}\n{all:?}\n{fwd:?}",
                glyph.name
            );
            for (x, y) in tail.iter().zip(&fwd) {
                assert!(x.entering == y.entering && (x.t - y.t).abs() <= 1e-12 * (1.0 + x.t.abs()));
            }
            // From inside, the first crossing leaves.
            if let Some(first) = fwd.first() {
                let inside = all.iter().filter(|h| h.t <= 0.0).count() % 2 == 1;
                assert_eq!(first.entering, !inside);
            }
            assert_eq!(
                inst.intersect(&ray, 0.0, f64::INFINITY),
                fwd.first().copied()
            );
            // The shadow-ray question agrees.
            assert_eq!(
                inst.occluded(&ray, 0.0, f64::INFINITY),
                !fwd.is_empty(),
                "{name} /{} {ray:?}",
                glyph.name
            );
            // Any window (t1, t2) sees exactly the crossings inside it.
            if all.len() >= 2 {
                let t1 = all[0].t + (all[1].t - all[0].t) * rng.f64();
                let t2 = t1 + (all[all.len() - 1].t - t1) * rng.f64();
                let mut win = Vec::new();
                inst.intersect_all(&ray, t1, t2, &mut win);
                let want: Vec<&Hit> = all.iter().filter(|h| h.t > t1 && h.t < t2).collect();
                assert_eq!(
                    win.len(),
                    want.len(),
                    "window ({t1}, {t2}) {ray:?}\n{all:?}\n{win:?}"
                );
                for (x, y) in win.iter().zip(&want) {
                    assert!(
                        x.entering == y.entering && (x.t - y.t).abs() <= 1e-12 * (1.0 + y.t.abs())
                    );
                }
                let near = inst.intersect(&ray, t1, t2);
                assert_eq!(near.map(|h| h.entering), want.first().map(|h| h.entering));
                assert_eq!(inst.occluded(&ray, t1, t2), !want.is_empty());
                // A segment between two points of the ray, as shadow rays are.
                let (s1, s2) = (t1 - 0.3 * rng.f64(), t2 + 0.3 * rng.f64());
                let mut seg = Vec::new();
                inst.intersect_all(&ray, s1, s2, &mut seg);
                assert_eq!(inst.occluded(&ray, s1, s2), !seg.is_empty());
            }
        }
    });
    (rays, decided)
}

/// Rays leaving a side wall (as shadow and secondary rays do, from a point on the outline):
/// the same checks, and the count of rays whose start winding came from the stretch's end.
fn from_the_walls(glyphs: &[Glyph], fill: FillRule, seed: u64) -> (usize, usize) {
    let mut rng = Rng(seed);
    let (mut rays, mut stats) = (0, FastStats::default());
    for_each_instance(glyphs, fill, |glyph, inst, _, b| {
        for _ in 0..4 {
            let target = rng.point_in(&b);
            let u = rng.unit();
            let probe = Ray::new(target - u * 10.0, u);
            let mut hits = Vec::new();
            inst.intersect_all(&probe, f64::NEG_INFINITY, f64::INFINITY, &mut hits);
            for h in hits
                .iter()
                .filter(|h| matches!(h.part, HitPart::Side { .. }))
            {
                let ray = Ray::new(probe.at(h.t), rng.unit());
                rays += 1;
                let mut all = Vec::new();
                inst.intersect_all(&ray, 0.0, f64::INFINITY, &mut all);
                // From a point on the wall the first crossing may be the wall itself
                // (rounding); the rest must pair up and agree with the oracle.
                let (full, _) = checked_crossings("", inst, glyph, &ray);
                let near = inst.intersect_with_stats(&ray, 0.0, f64::INFINITY, &mut stats);
                assert_eq!(near, all.first().copied(), "/{} {ray:?}", glyph.name);
                assert_eq!(inst.occluded(&ray, 0.0, f64::INFINITY), !all.is_empty());
                let tail: Vec<&Hit> = full.iter().filter(|h| h.t > 0.0).collect();
                assert_eq!(
                    tail.len(),
                    all.len(),
                    "/{} {ray:?}\n{full:?}\n{all:?}",
                    glyph.name
                );
            }
        }
    });
    (rays, stats.rays_grid_winding_at_end as usize)
}

/// The wall checks of [`from_the_walls`] on a font: at least 1000 rays, a quarter of them with
/// the start winding from the stretch's end.
fn check_walls(name: &str, glyphs: &[Glyph], fill: FillRule, seed: u64) {
    let (rays, at_end) = from_the_walls(glyphs, fill, seed);
    assert_checked(rays, 1000, "rays from the walls");
    assert!(
        at_end > rays / 4,
        "{rays} rays, {at_end} from the stretch's end"
    );
    println!(
        "{name}: {rays} rays from the walls, {at_end} with the winding from the stretch's end"
    );
}

#[test]
fn rays_leaving_the_walls_of_a_shipped_font() {
    let font = shipped_font("DejaVuSansMono.ppf");
    check_walls("DejaVuSansMono.ppf", &font.glyphs, FillRule::NonZero, 15);
}

#[test]
fn rays_leaving_the_walls_of_legacy_fonts() {
    for font in legacy_fonts("rays_leaving_the_walls_of_legacy_fonts") {
        check_walls(&font.name, &font.glyphs, FillRule::EvenOdd, 16);
    }
}

/// Converted TrueType glyphs: clockwise outlines (winding -1 inside), non-zero fill, with
/// overlapping contours; every glyph of a shipped font.
#[test]
fn watertight_shipped_truetype_font() {
    let font = shipped_font("DejaVuSansMono.ppf");
    let (rays, decided) = run_font("DejaVuSansMono", &font.glyphs, 2, FillRule::NonZero, 14);
    report(rays, 2000, decided);
}

/// Prints and checks the counts of a run: at least `min_rays` rays, and oracle-decided states
/// for most of them.
fn report(rays: usize, min_rays: usize, decided: usize) {
    assert_checked(rays, min_rays, "rays");
    assert_checked(decided, rays, "oracle-decided states");
    println!("{rays} rays, {decided} oracle-decided states");
}

#[test]
fn watertight_even_odd() {
    let (rays, decided) = run(&committed_fonts(), 3, FillRule::EvenOdd, 11);
    report(rays, 5000, decided);
}

#[test]
fn watertight_even_odd_legacy_fonts() {
    let fonts = legacy_fonts("watertight_even_odd_legacy_fonts");
    if !fonts.is_empty() {
        let (rays, decided) = run(&fonts, 3, FillRule::EvenOdd, 11);
        report(rays, 5000, decided);
    }
}

#[test]
fn watertight_non_zero() {
    let (rays, decided) = run(&committed_fonts(), 2, FillRule::NonZero, 12);
    report(rays, 3000, decided);
}

#[test]
fn watertight_non_zero_legacy_fonts() {
    let fonts = legacy_fonts("watertight_non_zero_legacy_fonts");
    if !fonts.is_empty() {
        let (rays, decided) = run(&fonts, 2, FillRule::NonZero, 12);
        report(rays, 3000, decided);
    }
}

/// `cargo test --release -p prismtext-prism --test watertight -- --ignored --nocapture`
#[test]
#[ignore]
fn watertight_many() {
    let mut fonts = committed_fonts();
    fonts.extend(legacy_fonts("watertight_many (legacy fonts)"));
    let (rays, decided) = run(&fonts, 60, FillRule::EvenOdd, 13);
    report(rays, 100_000, decided);
}
