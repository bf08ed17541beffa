//! The situations behind the deliberate deviations from RTrace 8.4.2 (tests/rtrace/README.md,
//! "Deliberate deviations"), rendered with prismtext from scene text: where RTrace's picture has
//! an artefact, ours must be clean.
//!
//! - Text acne: RTrace (without its `I1` switch) lets a glyph wall's shadow and mirror rays hit
//!   the wall itself, which speckles curved walls and darkens whole flat faces. Ours: no
//!   isolated outlier on any glyph wall at the example scenes' grazing lighting.
//! - Glass standing on the ground: RTrace's rays leaving the glass through its bottom face pass
//!   through the ground lying in the same plane and see the background (rtrace-semantics 9.7).
//!   Ours: they see the ground.
//! - The inside of an open cylinder: RTrace's shadow rays skip the opaque convex object they
//!   leave (9.3), so the inner wall is lit through the wall itself. Ours: shadowed exactly where
//!   the segment to the light crosses the wall.
//! - Sheared and oblique text: RTrace maps a glyph's normal by the text's orientation axes
//!   themselves (`textrace.c, normal_pp_obj`: `vtransf`), not by their inverse transpose, so an
//!   oblique extrusion's caps get the extrusion direction as normal and a sheared glyph's walls
//!   lean. Ours: every normal is perpendicular to its face.

use glam::DVec3;
use prismtext_render::build::{build_world, BuildOptions};
use prismtext_render::shape::Shape;
use prismtext_render::text::{FontLibrary, SearchPaths};
use prismtext_render::{render, Picture, RenderOptions, World};
use prismtext_testkit::{assert_checked, repo_path};

fn world(text: &str) -> World {
    let (scene, _) = prismtext_scene::parse_scene(text, None).expect("the scene parses");
    let mut fonts = FontLibrary::new(SearchPaths::for_scene(None));
    let (world, _) = build_world(&scene, &mut fonts, &BuildOptions::default()).expect("builds");
    world
}

fn picture(world: &World, width: u32, height: u32) -> Picture {
    // RTrace's default sampling (the mean of the 4 corner rays), which the corpus compares.
    let opts = RenderOptions::new(width, height);
    assert_eq!(opts.aa.level, 0, "the default is corner averaging");
    render(world, &opts, &|_, _| {}).expect("renders").0
}

/// A text block in the committed DejaVu Sans.
fn text_block(surface: u32, orientation: &str, scale: &str, at: &str, string: &str) -> String {
    format!(
        "7 {surface} 1 -\nSPACING 0.1\nSCALE {scale}\nORIENTATION {orientation}\nFONT {}\n\
         ENCODING {}\nAT {at} \"{string}\"\n",
        repo_path("fonts/DejaVuSans.ppf").display(),
        repo_path("encodings/ascii.ppe").display()
    )
}

/// Where the 4 corner rays of every pixel hit, as (is text, is a glyph wall): `wall_axis` is
/// the extrusion direction, and a hit is on a wall when its normal is perpendicular to it.
fn corner_kinds(world: &World, width: u32, height: u32, wall_axis: DVec3) -> Vec<Option<bool>> {
    let mut out = Vec::with_capacity(((width + 1) * (height + 1)) as usize);
    for y in 0..=height {
        for x in 0..=width {
            let ray = world.camera.ray(x as f64, y as f64, width, height);
            out.push(
                world
                    .root
                    .intersect(&ray, 0.0, f64::INFINITY)
                    .and_then(|hit| {
                        let s = hit.surface(&ray);
                        // Materials are numbered as objects first use them: the ground 0, the text 1.
                        (s.material.0 == 1).then(|| s.ng.dot(wall_axis).abs() < 1e-6)
                    }),
            );
        }
    }
    out
}

/// Speckles on glyph walls: small isolated blobs. A pixel is checked when its 4 corner rays and
/// those of its 8 neighbours all hit a glyph wall; it deviates when one of its channels differs
/// by more than 24/255 from the median of its 8 neighbours. A speckle is an 8-connected group
/// of deviating pixels that fits in 2×2 pixels (one stray corner ray changes the 4 pixels that
/// share it) and that, in one channel, lies above every pixel around it or below every one by
/// more than 24/255 (a thin line of a reflection is longer, an edge has one side alike).
fn wall_speckles(pic: &Picture, corners: &[Option<bool>]) -> (Vec<(u32, u32)>, Vec<(i32, i32)>) {
    let (w, h) = (pic.width() as i32, pic.height() as i32);
    let wall = |x: i32, y: i32| {
        let c = |cx: i32, cy: i32| corners[(cy * (w + 1) + cx) as usize] == Some(true);
        x >= 0
            && y >= 0
            && x < w
            && y < h
            && c(x, y)
            && c(x + 1, y)
            && c(x, y + 1)
            && c(x + 1, y + 1)
    };
    let ring8 = |x: i32, y: i32| {
        (-1..=1)
            .flat_map(move |dy| (-1..=1).map(move |dx| (x + dx, y + dy)))
            .filter(move |&q| q != (x, y))
    };
    let px = |x: i32, y: i32| pic.get(x as u32, y as u32);
    let mut deviant = vec![false; (w * h) as usize];
    let mut checked = Vec::new();
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            if !(wall(x, y) && ring8(x, y).all(|(a, b)| wall(a, b))) {
                continue;
            }
            checked.push((x, y));
            let v = px(x, y);
            deviant[(y * w + x) as usize] = (0..3).any(|c| {
                let mut ring: Vec<i32> = ring8(x, y).map(|(a, b)| px(a, b)[c] as i32).collect();
                ring.sort_unstable();
                (2 * v[c] as i32 - ring[3] - ring[4]).abs() > 48
            });
        }
    }
    let mut seen = vec![false; (w * h) as usize];
    let mut speckles = Vec::new();
    for start in 0..(w * h) {
        if !deviant[start as usize] || seen[start as usize] {
            continue;
        }
        let mut group = vec![(start % w, start / w)];
        seen[start as usize] = true;
        let mut i = 0;
        while i < group.len() {
            let (x, y) = group[i];
            for (a, b) in ring8(x, y) {
                let q = (b * w + a) as usize;
                if a >= 0 && b >= 0 && a < w && b < h && deviant[q] && !seen[q] {
                    seen[q] = true;
                    group.push((a, b));
                }
            }
            i += 1;
        }
        let (x0, x1) = (
            group.iter().map(|p| p.0).min().unwrap(),
            group.iter().map(|p| p.0).max().unwrap(),
        );
        let (y0, y1) = (
            group.iter().map(|p| p.1).min().unwrap(),
            group.iter().map(|p| p.1).max().unwrap(),
        );
        if x1 - x0 > 1 || y1 - y0 > 1 {
            continue;
        }
        let around: Vec<(i32, i32)> = (y0 - 1..=y1 + 1)
            .flat_map(|y| (x0 - 1..=x1 + 1).map(move |x| (x, y)))
            .filter(|q| !group.contains(q))
            .collect();
        if !around.iter().all(|&(a, b)| wall(a, b)) {
            continue;
        }
        let isolated = (0..3).any(|c| {
            let inside = group.iter().map(|&(a, b)| px(a, b)[c] as i32);
            let outside = around.iter().map(|&(a, b)| px(a, b)[c] as i32);
            let (lo_in, hi_in) = (inside.clone().min().unwrap(), inside.max().unwrap());
            let (lo_out, hi_out) = (outside.clone().min().unwrap(), outside.max().unwrap());
            lo_in - hi_out > 24 || lo_out - hi_in > 24
        });
        if isolated {
            speckles.extend(group.iter().map(|&(a, b)| (a as u32, b as u32)));
        }
    }
    (speckles, checked)
}

/// The checked wall pixels (as for [`wall_speckles`]) that deviate from the median of their 8
/// neighbours by more than 24/255 in a channel, isolated or not: RTrace's acne is dense (whole
/// runs of corner rays shadowed by their own wall), so most of it is no isolated speckle.
fn wall_deviants(pic: &Picture, corners: &[Option<bool>]) -> usize {
    let (w, h) = (pic.width() as i32, pic.height() as i32);
    let wall = |x: i32, y: i32| {
        let c = |cx: i32, cy: i32| corners[(cy * (w + 1) + cx) as usize] == Some(true);
        x >= 0
            && y >= 0
            && x < w
            && y < h
            && c(x, y)
            && c(x + 1, y)
            && c(x, y + 1)
            && c(x + 1, y + 1)
    };
    let ring8 = |x: i32, y: i32| {
        (-1..=1)
            .flat_map(move |dy| (-1..=1).map(move |dx| (x + dx, y + dy)))
            .filter(move |&q| q != (x, y))
    };
    let px = |x: i32, y: i32| pic.get(x as u32, y as u32);
    let mut n = 0;
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            if !(wall(x, y) && ring8(x, y).all(|(a, b)| wall(a, b))) {
                continue;
            }
            let v = px(x, y);
            if (0..3).any(|c| {
                let mut ring: Vec<i32> = ring8(x, y).map(|(a, b)| px(a, b)[c] as i32).collect();
                ring.sort_unstable();
                (2 * v[c] as i32 - ring[3] - ring[4]).abs() > 48
            }) {
                n += 1;
            }
        }
    }
    n
}

/// scenes/example1.sff's view, lights and surfaces (the paper's Example 1): the lights stand
/// low and to the sides, so the glyphs' walls are lit at grazing angles and mirror each other
/// (RTrace speckles them all over, tests/rtrace/corpus.txt `example1`).
fn example1_scene(text: &str) -> String {
    format!(
        "View\n3.6 4.5 13\n3.6 1.4 -1.5\n0 1 0\n22 16\nColors\n0.196 0.6 0.8\n0.3 0.3 0.3\n\
         Lights\n1 -6 14 12 1 1 1\n1 14 8 10 0.5 0.5 0.5\n\nSurfaces\n\
         1 0.6 0.8 0.196 0.9 0.9 0.9 0 0 0 1 0 0 0 0\n\
         1 0.85 0.25 0.15 0.8 0.8 0.8 0.4 0.4 0.4 40 0.3 0 0 0\n\nObjects\n\
         5 1 1.0 0 0 0 30 30 30 -\n4 1 2 3 4\n\n1 0 1\n1 0 -1\n-1 0 -1\n-1 0 1\n\n{text}\n\nEnd\n"
    )
}

#[test]
fn glyph_walls_have_no_speckles_at_grazing_light() {
    // Example 1's "@A" at the corpus size and at twice it (the walls cover more pixels), and an
    // "O" and an "S" (only curved walls) lifted off the ground and turned 30° about the
    // vertical so that the first light grazes their outer walls.
    //
    // Measured on the corpus pictures of `example1` at 320x240 with these very functions (same
    // view, same 2316 checked wall pixels): RTrace 0 isolated speckles but 32 deviating pixels
    // (1.4%: its acne is dense), RTrace with I1 2, prismtext 2 (0.09%).
    let example1 = text_block(2, "1 0 0 0 1 0 0 0 1", "3 3 3", ".8 0 -3", "@A");
    let cases = [
        ("@A", example1.clone(), DVec3::Z, (320, 240), 2_000),
        ("@A", example1, DVec3::Z, (640, 480), 8_000),
        (
            "OS",
            text_block(
                2,
                "0.866 0 -0.5 0 1 0 0.5 0 0.866",
                "3 3 2",
                ".8 0.3 -3",
                "OS",
            ),
            DVec3::new(0.5, 0.0, 0.866),
            (640, 480),
            8_000,
        ),
    ];
    let mut total = 0;
    for (string, text, axis, (width, height), min_checked) in cases {
        let w = world(&example1_scene(&text));
        let corners = corner_kinds(&w, width, height, axis.normalize());
        let pic = picture(&w, width, height);
        let (outliers, checked) = wall_speckles(&pic, &corners);
        let around: Vec<String> = outliers
            .iter()
            .take(4)
            .map(|&(x, y)| {
                let rows: Vec<String> = (y - 1..=y + 1)
                    .map(|yy| {
                        format!(
                            "{:?}",
                            (x - 1..=x + 1)
                                .map(|xx| pic.get(xx, yy))
                                .collect::<Vec<_>>()
                        )
                    })
                    .collect();
                format!("({x}, {y}): {}", rows.join(" / "))
            })
            .collect();
        assert!(
            outliers.is_empty(),
            "{} speckles on the glyph walls of {string}: {}",
            outliers.len(),
            around.join("; ")
        );
        assert_checked(checked.len(), min_checked, "wall pixels");
        total += checked.len();
        // Deviating pixels, isolated or not: at most 0.5% (RTrace: 1.4% at 320x240).
        let deviants = wall_deviants(&pic, &corners);
        assert!(
            deviants * 200 <= checked.len(),
            "{string} at {width}x{height}: {deviants} of {} wall pixels deviate",
            checked.len()
        );
        // The measure sees RTrace's kind of speckle: one stray corner ray, i.e. a 2x2 blob
        // 80/255 off its surroundings (a shadow ray that wrongly meets the wall takes away the
        // light), put on every 23rd checked pixel whose 6x6 block is checked and smooth (each
        // channel within 16/255: next to a shadow's edge no speckle can be told from the edge).
        let set: std::collections::HashSet<(i32, i32)> = checked.iter().copied().collect();
        let block =
            |x: i32, y: i32| (-2..=3).flat_map(move |dy| (-2..=3).map(move |dx| (x + dx, y + dy)));
        let smooth = |x: i32, y: i32| {
            (0..3).all(|c| {
                let v: Vec<u8> = block(x, y)
                    .map(|(a, b)| pic.get(a as u32, b as u32)[c])
                    .collect();
                v.iter().max().unwrap() - v.iter().min().unwrap() <= 16
            })
        };
        let sites: Vec<(i32, i32)> = checked
            .iter()
            .copied()
            .filter(|&(x, y)| block(x, y).all(|q| set.contains(&q)) && smooth(x, y))
            .step_by(23)
            .collect();
        let mut injected = Picture::new(pic.width(), pic.height(), pic.encoding());
        injected.bytes_mut().copy_from_slice(pic.bytes());
        let row = 3 * pic.width() as usize;
        let mut used: Vec<(i32, i32)> = Vec::new();
        for &(x, y) in &sites {
            // Blobs at least 6 pixels apart, so that each stays isolated.
            if used
                .iter()
                .any(|&(a, b)| (a - x).abs() < 7 && (b - y).abs() < 7)
            {
                continue;
            }
            used.push((x, y));
            // Darker in the channels above mid-grey, brighter in the others, alike for the 4.
            let v = pic.get(x as u32, y as u32);
            for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                let i = (y + dy) as usize * row + 3 * (x + dx) as usize;
                for (c, b) in injected.bytes_mut()[i..i + 3].iter_mut().enumerate() {
                    *b = if v[c] > 127 {
                        b.saturating_sub(80)
                    } else {
                        b.saturating_add(80)
                    };
                }
            }
        }
        let (found, _) = wall_speckles(&injected, &corners);
        let missed: Vec<String> = used
            .iter()
            .filter(|&&(x, y)| !found.contains(&(x as u32, y as u32)))
            .map(|&(x, y)| {
                let rows: Vec<String> = (y - 2..=y + 3)
                    .map(|b| {
                        format!(
                            "{:?}",
                            (x - 2..=x + 3)
                                .map(|a| injected.get(a as u32, b as u32))
                                .collect::<Vec<_>>()
                        )
                    })
                    .collect();
                format!("({x}, {y}): {}", rows.join(" / "))
            })
            .collect();
        assert!(
            missed.is_empty(),
            "injected speckles missed: {}",
            missed.join("; ")
        );
        assert_checked(used.len(), min_checked / 400, "injected speckles");
    }
    assert_checked(total, 20_000, "wall pixels in all cases");
}
