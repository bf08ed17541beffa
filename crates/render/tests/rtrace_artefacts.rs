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

/// Pixel positions.
type Pixels<T> = Vec<(T, T)>;

/// Whether pixel (x, y) of a `w × h` picture lies inside the picture with all four corner
/// rays on a glyph wall (`corners`: per grid point, `Some(true)` for a wall hit).
fn on_wall(corners: &[Option<bool>], w: i32, h: i32, x: i32, y: i32) -> bool {
    let c = |cx: i32, cy: i32| corners[(cy * (w + 1) + cx) as usize] == Some(true);
    x >= 0 && y >= 0 && x < w && y < h && c(x, y) && c(x + 1, y) && c(x, y + 1) && c(x + 1, y + 1)
}

/// The 8 neighbours of (x, y).
fn ring8(x: i32, y: i32) -> impl Iterator<Item = (i32, i32)> {
    (-1..=1)
        .flat_map(move |dy| (-1..=1).map(move |dx| (x + dx, y + dy)))
        .filter(move |&q| q != (x, y))
}

/// Speckles on glyph walls: small isolated blobs. A pixel is checked when its 4 corner rays and
/// those of its 8 neighbours all hit a glyph wall; it deviates when one of its channels differs
/// by more than 24/255 from the median of its 8 neighbours. A speckle is an 8-connected group
/// of deviating pixels that fits in 2×2 pixels (one stray corner ray changes the 4 pixels that
/// share it) and that, in one channel, lies above every pixel around it or below every one by
/// more than 24/255 (a thin line of a reflection is longer, an edge has one side alike).
/// Returns (the speckles' pixels, the pixels checked).
fn wall_speckles(pic: &Picture, corners: &[Option<bool>]) -> (Pixels<u32>, Pixels<i32>) {
    let (w, h) = (pic.width() as i32, pic.height() as i32);
    let wall = |x: i32, y: i32| on_wall(corners, w, h, x, y);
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
    let wall = |x: i32, y: i32| on_wall(corners, w, h, x, y);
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

/// One corner ray per grid point (x, y) in 0..=width × 0..=height: the nearest hit's point and
/// outward geometric normal, with the ray's direction.
fn corner_hits(world: &World, width: u32, height: u32) -> Vec<Option<(DVec3, DVec3, DVec3)>> {
    let mut out = Vec::with_capacity(((width + 1) * (height + 1)) as usize);
    for y in 0..=height {
        for x in 0..=width {
            let ray = world.camera.ray(x as f64, y as f64, width, height);
            out.push(world.root.intersect(&ray, 0.0, f64::INFINITY).map(|hit| {
                let s = hit.surface(&ray);
                (s.p, s.ng, ray.dir)
            }));
        }
    }
    out
}

/// The pixels whose 4 corner rays all satisfy `pred`.
fn pixels_where(
    corners: &[Option<(DVec3, DVec3, DVec3)>],
    width: u32,
    height: u32,
    pred: impl Fn(DVec3, DVec3, DVec3) -> bool,
) -> Vec<(u32, u32)> {
    let ok = |x: u32, y: u32| {
        corners[(y * (width + 1) + x) as usize].is_some_and(|(p, n, d)| pred(p, n, d))
    };
    (0..height)
        .flat_map(|y| (0..width).map(move |x| (x, y)))
        .filter(|&(x, y)| ok(x, y) && ok(x + 1, y) && ok(x, y + 1) && ok(x + 1, y + 1))
        .collect()
}

fn max_channel_difference(a: [u8; 3], b: [u8; 3]) -> u8 {
    (0..3).map(|c| a[c].abs_diff(b[c])).max().unwrap()
}

/// demo.sff's situation: a glass box (demo's grey glass, refraction index 1 so that rays go
/// straight) whose bottom face lies on a red ground polygon, under a pure blue sky, seen from
/// above. `lift` raises the box off the ground; `ground` may be left out.
fn glass_box_scene(lift: f64, ground: bool) -> String {
    let ground = if ground {
        "5 1 1 0 0 0 10 10 10 -\n4 1 2 3 4\n\n1 0 1\n1 0 -1\n-1 0 -1\n-1 0 1\n"
    } else {
        ""
    };
    format!(
        "View\n0 8 2.5\n0 0.3 0\n0 1 0\n12 9\nColors\n0 0 1\n0.3 0.3 0.3\nLights\n\
         1 3 10 4 1 1 1\n\nSurfaces\n1 0.9 0.1 0.1 0.9 0.9 0.9 0 0 0 1 0 0 0 0\n\
         1 0.5 0.5 0.5 0.1 0.1 0.1 0.1 0.1 0.1 200 0.7 0.8 0.8 0.8\n\nObjects\n{ground}\n\
         2 2 1 0 {} 0 0.5 0.5 0.5\n\nEnd\n",
        0.5 + lift
    )
}

#[test]
fn rays_leaving_glass_through_a_face_on_the_ground_see_the_ground() {
    let (width, height) = (320, 240);
    let standing = world(&glass_box_scene(0.0, true));
    // Pixels whose 4 corner rays enter the box's top face and, going straight on (index 1),
    // leave it through its bottom face (on the ground) at least 0.02 from its edges.
    let corners = corner_hits(&standing, width, height);
    let through_bottom = pixels_where(&corners, width, height, |p, n, d| {
        if n.y < 0.999 || (p.y - 1.0).abs() > 1e-9 {
            return false;
        }
        let q = p + d * ((0.0 - p.y) / d.y);
        q.x.abs() < 0.48 && q.z.abs() < 0.48
    });
    assert_checked(
        through_bottom.len(),
        3_000,
        "pixels seen through the box's bottom",
    );
    let on_ground = picture(&standing, width, height);
    // The same box a hair above the ground (no coincident faces): the rays cross a gap and
    // meet the ground, unambiguously.
    let lifted = picture(&world(&glass_box_scene(1e-3, true)), width, height);
    // Without the ground, these pixels show the sky through the box: what RTrace shows with
    // the ground in place (rtrace-semantics 9.7).
    let no_ground = picture(&world(&glass_box_scene(0.0, false)), width, height);
    let mut sky_like = 0;
    let mut worst_to_lifted = 0;
    for &(x, y) in &through_bottom {
        let (a, b, c) = (on_ground.get(x, y), lifted.get(x, y), no_ground.get(x, y));
        // Nearer to the lifted box's picture (the ground) than to the one without ground.
        let (to_lifted, to_sky) = (max_channel_difference(a, b), max_channel_difference(a, c));
        assert!(
            to_lifted < to_sky,
            "({x}, {y}): standing {a:?} is nearer to the sky picture {c:?} than to the \
             lifted box's {b:?}"
        );
        assert!(
            a[0] > a[2],
            "({x}, {y}): {a:?} is bluer than red: the sky shows"
        );
        worst_to_lifted = worst_to_lifted.max(to_lifted);
        if to_sky > 24 {
            sky_like += 1;
        }
    }
    // Not asserted: standing and lifted differ by up to 11/255 on a few pixels (the ground
    // meets the ray where the box's bottom face does, and prismtext takes the ground's hit
    // without the glass's exit; the lifted ray leaves the glass first). Both see the ground.
    assert!(
        worst_to_lifted < 24,
        "standing against lifted: {worst_to_lifted}/255"
    );
    // Seeing the sky instead would change every one of them by more than 24/255.
    assert_eq!(
        sky_like,
        through_bottom.len(),
        "the sky picture differs everywhere"
    );
}

/// An open cylinder (a cone with equal radii: no caps) of radius 1 from y = 0.01 to y = 2
/// above a grey ground, lit from the upper left: the segment from a point of the inner wall
/// to the light leaves the cylinder's circle either above the rim (lit, through the opening)
/// or below it (the wall is in the way).
fn cylinder_scene(lights: &str) -> String {
    format!(
        "View\n0 7 4\n0 0.6 0\n0 1 0\n18 14\nColors\n0 0 0\n0.2 0.2 0.2\nLights\n{lights}\n\
         Surfaces\n1 0.7 0.7 0.7 0.9 0.9 0.9 0 0 0 1 0 0 0 0\n\
         1 0.9 0.9 0.9 0.9 0.9 0.9 0 0 0 1 0 0 0 0\n\nObjects\n\
         5 1 1 0 0 0 10 10 10 -\n4 1 2 3 4\n\n1 0 1\n1 0 -1\n-1 0 -1\n-1 0 1\n\n\
         4 2 1 0 0.01 0 1 0 2 0 1\n\nEnd\n"
    )
}

#[test]
fn the_inside_of_an_open_cylinder_is_shadowed_by_its_own_wall() {
    let (width, height) = (320, 240);
    let light = DVec3::new(-5.0, 4.0, 1.0);
    let lit_world = world(&cylinder_scene(&format!(
        "1 {} {} {} 1 1 1\n",
        light.x, light.y, light.z
    )));
    let dark_world = world(&cylinder_scene(""));
    let corners = corner_hits(&lit_world, width, height);
    // A corner ray on the inner wall: its nearest hit is on the cylinder (radius 1, height
    // 0.01..2) and it sees the surface's inner side (outward normal along the ray).
    let inner = |p: DVec3, n: DVec3, d: DVec3| {
        ((p.x * p.x + p.z * p.z).sqrt() - 1.0).abs() < 1e-6 && p.y > 0.05 && n.dot(d) > 0.0
    };
    // Where the segment to the light leaves the circle (the other root of |xz(p + s(l - p))|
    // = 1 besides s = 0), and that point's height: above 2 + margin = lit, below 2 - margin
    // = shadowed by the wall.
    let exit_height = |p: DVec3| {
        let d = light - p;
        let (dx, dz) = (d.x, d.z);
        let s = -2.0 * (p.x * dx + p.z * dz) / (dx * dx + dz * dz);
        (s > 0.0 && s < 1.0).then_some(p.y + s * d.y)
    };
    // Inner normal (towards the axis) facing the light by a margin, so that the terminator is
    // not in the sample.
    let faces_light = |p: DVec3| DVec3::new(-p.x, 0.0, -p.z).dot((light - p).normalize()) > 0.2;
    let shadowed = pixels_where(&corners, width, height, |p, n, d| {
        inner(p, n, d) && faces_light(p) && exit_height(p).is_some_and(|y| y < 1.9)
    });
    let lit = pixels_where(&corners, width, height, |p, n, d| {
        inner(p, n, d) && faces_light(p) && exit_height(p).is_some_and(|y| y > 2.1)
    });
    assert_checked(shadowed.len(), 1_500, "shadowed inner-wall pixels");
    assert_checked(lit.len(), 1_500, "lit inner-wall pixels");
    let with_light = picture(&lit_world, width, height);
    let without = picture(&dark_world, width, height);
    // Shadowed: exactly as if there were no light (RTrace lights them through the wall: its
    // shadow rays skip the opaque convex object they leave, rtrace-semantics 9.3).
    for &(x, y) in &shadowed {
        let (a, b) = (with_light.get(x, y), without.get(x, y));
        assert!(
            max_channel_difference(a, b) <= 1,
            "({x}, {y}): shadowed inner wall {a:?}, unlit {b:?}"
        );
    }
    // Lit: brighter than unlit by far (the light reaches them through the opening).
    for &(x, y) in &lit {
        let (a, b) = (with_light.get(x, y), without.get(x, y));
        assert!(
            a[0] as i32 - b[0] as i32 > 24,
            "({x}, {y}): lit inner wall {a:?}, unlit {b:?}"
        );
    }
}

/// The showcase's italic (a leaning up axis) and oblique (an extrusion not perpendicular to
/// the glyph plane) text: every normal is perpendicular to its face, which we check against
/// the face itself: two more rays a hundredth of a pixel beside each ray meet the same face,
/// and the steps between the three hit points lie in the plane the normal defines (RTrace's
/// cap normal of the oblique text is the extrusion direction, 38° off).
#[test]
fn sheared_and_oblique_text_has_normals_perpendicular_to_its_faces() {
    let (width, height) = (200, 100);
    let mut total = 0;
    for (name, orientation, axes) in [
        (
            "italic",
            "1 0 0 0.3 1 0 0 0 -1",
            [DVec3::X, DVec3::new(0.3, 1.0, 0.0), DVec3::NEG_Z],
        ),
        (
            "oblique",
            "1 0 0 0 1 0 0.7 0.35 -1",
            [DVec3::X, DVec3::Y, DVec3::new(0.7, 0.35, -1.0)],
        ),
    ] {
        let scene = format!(
            "View\n1.3 0.5 6\n1.3 0.5 0\n0 1 0\n16 8\nColors\n0 0 0\n0.3 0.3 0.3\nLights\n\
             1 -6 12 10 1 1 1\n\nSurfaces\n1 0.1 0.6 0.3 0.9 0.9 0.9 0.3 0.3 0.3 50 0.2 0 0 0\n\n\
             Objects\n{}\n\nEnd\n",
            text_block(1, orientation, "1 1 0.45", "0 0 0", name)
        );
        let w = world(&scene);
        let cap_normal = axes[0].cross(axes[1]).normalize();
        let (mut caps, mut walls) = (0, 0);
        for y in 0..height {
            for x in 0..width {
                let at = |dx: f64, dy: f64| {
                    let ray = w
                        .camera
                        .ray(x as f64 + 0.5 + dx, y as f64 + 0.5 + dy, width, height);
                    w.root
                        .intersect(&ray, 0.0, f64::INFINITY)
                        .map(|hit| hit.surface(&ray))
                };
                let (Some(s0), Some(s1), Some(s2)) = (at(0.0, 0.0), at(0.01, 0.0), at(0.0, 0.01))
                else {
                    continue;
                };
                // The same face: the same geometric normal at the three points (a curved wall
                // turns by far less than 1e-3 over a hundredth of a pixel... but may turn; a
                // corner between faces changes it by far more).
                if s0.ng.dot(s1.ng) < 1.0 - 1e-6 || s0.ng.dot(s2.ng) < 1.0 - 1e-6 {
                    continue;
                }
                for s in [&s0] {
                    let n = s.ns;
                    for q in [s1.p, s2.p] {
                        let step = q - s.p;
                        assert!(
                            n.dot(step).abs() <= 1e-3 * step.length(),
                            "{name} ({x}, {y}): normal {n:?} not perpendicular to the face \
                             (step {step:?})"
                        );
                    }
                }
                if s0.ng.dot(cap_normal).abs() > 0.999 {
                    caps += 1;
                } else {
                    // A wall contains the extrusion direction.
                    assert!(
                        s0.ns.dot(axes[2].normalize()).abs() < 1e-6,
                        "{name} ({x}, {y}): wall normal {:?} not perpendicular to the extrusion",
                        s0.ns
                    );
                    walls += 1;
                }
            }
        }
        assert_checked(caps, 500, &format!("{name}: cap hits"));
        assert_checked(walls, 200, &format!("{name}: wall hits"));
        total += caps + walls;
    }
    assert_checked(total, 2_000, "text hits");
}
