//! Every kind through `apply`: what it changes, and nothing else.

use glam::DVec3;
use prismtext_scene as sff;

use super::*;

/// The names of what [`apply`] changed between `before` and `after`.
fn changes(
    before: (&TexturePoint, &Surface),
    after: (&TexturePoint, &Surface),
) -> Vec<&'static str> {
    let (a0, s0) = before;
    let (a1, s1) = after;
    let fields = [
        (a0.q != a1.q, "q"),
        (a0.p != a1.p, "p"),
        (a0.n != a1.n, "normal"),
        (s0.color != s1.color, "color"),
        (s0.diffuse != s1.diffuse, "diffuse"),
        (s0.specular != s1.specular, "specular"),
        (s0.exponent != s1.exponent, "exponent"),
        (s0.transmission != s1.transmission, "transmission"),
        (s0.metal != s1.metal, "metal"),
        (s0.diffuse_factor != s1.diffuse_factor, "diffuse_factor"),
        (
            s0.emitter != s1.emitter || s0.no_shadow != s1.no_shadow,
            "flags",
        ),
    ];
    fields
        .into_iter()
        .filter(|(changed, _)| *changed)
        .map(|(_, name)| name)
        .collect()
}

#[test]
fn every_kind_changes_what_the_spec_says() {
    use sff::TextureKind as T;
    let dir = scratch_dir("kinds");
    let mut pic = vec![2, 0, 2, 0];
    pic.extend([10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120]);
    std::fs::write(dir.join("pic"), &pic).unwrap();
    let color = &["color"][..];
    let normal = &["normal"][..];
    let whole: &[&str] = &[
        "color",
        "diffuse",
        "specular",
        "exponent",
        "transmission",
        "metal",
        "diffuse_factor",
        "flags",
    ];
    let cases: Vec<(T, &[&str])> = vec![
        (T::Null, &["q"]),
        (T::Checker { surface: 2 }, whole),
        (
            T::Blotch {
                scale: 0.0,
                surface: 2,
                color_map: None,
            },
            color,
        ),
        (T::Bump { scale: 0.5 }, normal),
        (T::Marble { color_map: None }, color),
        (
            T::Fbm {
                offset: 0.1,
                scale: 0.9,
                omega: 0.5,
                lambda: 2.0,
                threshold: 0.0,
                octaves: 3,
                color_map: None,
            },
            color,
        ),
        (
            T::FbmBump {
                offset: 0.0,
                scale: 0.5,
                omega: 0.5,
                lambda: 2.0,
                octaves: 3,
            },
            normal,
        ),
        (T::Wood { color: None }, color),
        (T::Round { scale: 0.5 }, &["q", "normal"]),
        (
            T::Bozo {
                turbulence: 0.3,
                color_map: None,
            },
            &["q", "color"],
        ),
        (
            T::Ripples {
                frequency: 2.0,
                phase: 0.1,
                scale: 0.5,
            },
            normal,
        ),
        (
            T::Waves {
                frequency: 2.0,
                phase: 0.1,
                scale: 0.5,
            },
            normal,
        ),
        (T::Spotted { color_map: None }, color),
        (T::Dents { scale: 0.5 }, normal),
        (T::Agate { color_map: None }, color),
        (T::Wrinkles { scale: 0.5 }, normal),
        (T::Granite { color_map: None }, color),
        (
            T::Gradient {
                turbulence: 0.3,
                direction: DVec3::new(1.0, 0.3, 0.0),
                color_map: None,
            },
            &["q", "color"],
        ),
        (
            T::ImageMap {
                turbulence: 0.3,
                mode: 0.0,
                u_axis: 0,
                v_axis: 2,
                file: "pic".into(),
            },
            &["q", "color"],
        ),
        (
            T::Gloss { scale: 0.5 },
            &["diffuse", "specular", "exponent"],
        ),
        (
            T::Bump3 {
                scale: 0.3,
                size: 0.1,
            },
            &["q", "p", "normal"],
        ),
    ];
    // The null texture is given a matrix (its only effect).
    let translate = [
        [1.0, 0.0, 0.0, 0.25],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    // A point in an odd checker cell.
    let p = DVec3::new(1.5, 0.5, 0.5);
    let mut checked = Vec::new();
    for (kind, expected) in cases {
        let code = kind.code();
        let rows = (code == 0).then_some(translate);
        let t = prepare_in(kind, rows, &dir);
        let start = TexturePoint::at(p, N);
        let (at, s) = run(std::slice::from_ref(&t), p, N);
        assert_eq!(
            changes((&start, &base()), (&at, &s)),
            expected,
            "kind {code}"
        );
        assert_eq!(
            t.modifies_normal(),
            expected.contains(&"normal"),
            "kind {code} normal-modifying"
        );
        if expected.contains(&"normal") {
            assert!(
                (at.n.length() - 1.0).abs() < 1e-15,
                "kind {code} unit normal"
            );
        }
        checked.push(code);
    }
    std::fs::remove_dir_all(&dir).ok();
    assert_eq!(checked, (0..=20).collect::<Vec<_>>());
    assert_eq!(checked.len(), 21);
}
