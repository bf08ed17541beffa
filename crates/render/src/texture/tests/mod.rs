//! Each kind through [`apply`](super::apply), checked against the spec's formulas (§8.6)
//! evaluated by hand from the noise primitives, and one sweep over all 21 kinds checking what
//! each changes.

mod colors;
mod normals;
mod reference;
mod sweep;

use std::path::Path;

use glam::DVec3;
use prismtext_scene as sff;

use super::*;
use crate::material::Surface;

pub(super) fn loc() -> sff::Location {
    sff::Location {
        file: Path::new("t.sff").into(),
        line: 1,
        column: 1,
    }
}

pub(super) fn tables() -> TextureTables {
    TextureTables::rtrace(0)
}

pub(super) fn texture(kind: sff::TextureKind) -> Texture {
    texture_with(kind, None)
}

pub(super) fn prepare_in(
    kind: sff::TextureKind,
    rows: Option<[[f64; 4]; 4]>,
    dir: &Path,
) -> Texture {
    let t = sff::Texture {
        kind,
        transform: rows.map(|rows| sff::Transform { rows }),
        source: sff::TextureSource::Inline,
        location: loc(),
    };
    Texture::prepare(&t, dir).unwrap()
}

pub(super) fn texture_with(kind: sff::TextureKind, rows: Option<[[f64; 4]; 4]>) -> Texture {
    prepare_in(kind, rows, Path::new("."))
}

pub(super) fn base() -> Surface {
    Surface::type1(
        DVec3::new(0.3, 0.4, 0.5),
        DVec3::splat(0.6),
        DVec3::splat(0.2),
        20.0,
        0.3,
        DVec3::splat(0.1),
    )
}

pub(super) fn other() -> Surface {
    Surface::type1(
        DVec3::new(-0.9, -0.1, 0.7),
        DVec3::splat(0.5),
        DVec3::splat(0.4),
        50.0,
        0.9,
        DVec3::splat(0.3),
    )
}

/// Runs `textures` at `p` with normal `n` on [`base`] (surfaces: base, other).
pub(super) fn run(textures: &[Texture], p: DVec3, n: DVec3) -> (TexturePoint, Surface) {
    let mut at = TexturePoint::at(p, n);
    let mut s = base();
    apply(textures, &tables(), &[base(), other()], &mut at, &mut s);
    (at, s)
}

pub(super) fn close(a: DVec3, b: DVec3) -> bool {
    (a - b).abs().max_element() < 1e-12
}

pub(super) fn clamp01(c: DVec3) -> DVec3 {
    c.clamp(DVec3::ZERO, DVec3::ONE)
}

/// SCALE(f) from its definition.
pub(super) fn scaled(f: DVec3) -> DVec3 {
    clamp01(base().color * 2.0 * f)
}

/// A fresh scratch directory for files a test writes.
pub(super) fn scratch_dir(tag: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("prismtext-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

pub(super) const P: DVec3 = DVec3::new(0.37, 1.21, -2.53);
pub(super) const N: DVec3 = DVec3::new(0.0, 0.6, 0.8);

#[test]
fn matrices_compose_along_the_list() {
    let tb = tables();
    let scale2 = [
        [2.0, 0.0, 0.0, 0.0],
        [0.0, 2.0, 0.0, 0.0],
        [0.0, 0.0, 2.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let shift = [
        [1.0, 0.0, 0.0, 0.5],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    // A null texture's matrix (scale 2: the pattern twice as large), then spotted with a shift:
    // spotted sees M₂⁻¹·M₁⁻¹·P = P/2 − (0.5, 0, 0).
    let list = [
        texture_with(sff::TextureKind::Null, Some(scale2)),
        texture_with(sff::TextureKind::Spotted { color_map: None }, Some(shift)),
    ];
    let (at, s) = run(&list, P, N);
    let q = P / 2.0 - DVec3::new(0.5, 0.0, 0.0);
    assert!(close(at.q, q));
    assert!(close(s.color, scaled(DVec3::splat(tb.noise.noise(q)))));
    // A displacement carries over: round moves q, spotted after it sees the moved point.
    let list = [
        texture(sff::TextureKind::Round { scale: 0.5 }),
        texture(sff::TextureKind::Spotted { color_map: None }),
    ];
    let moved = P + DVec3::splat(2.0 * tb.noise.noise(P) - 1.0);
    let (_, s) = run(&list, P, N);
    assert!(close(s.color, scaled(DVec3::splat(tb.noise.noise(moved)))));
}

#[test]
fn a_matrix_of_entries_below_epsilon_is_no_transform() {
    let tiny = [[1e-13; 4]; 4];
    let t = texture_with(sff::TextureKind::Spotted { color_map: None }, Some(tiny));
    assert_eq!(t, texture(sff::TextureKind::Spotted { color_map: None }));
}

#[test]
fn singular_matrix_is_an_error() {
    let t = sff::Texture {
        kind: sff::TextureKind::Null,
        transform: Some(sff::Transform {
            rows: [
                [1.0, 2.0, 0.0, 0.0],
                [2.0, 4.0, 0.0, 0.0],
                [0.0, 0.0, 1.0, 0.0],
                [0.0; 4],
            ],
        }),
        source: sff::TextureSource::Inline,
        location: loc(),
    };
    assert!(matches!(
        Texture::prepare(&t, Path::new(".")),
        Err(TextureError::SingularMatrix)
    ));
}

#[test]
fn missing_image_and_colour_map_are_errors() {
    let t = sff::Texture {
        kind: sff::TextureKind::ImageMap {
            turbulence: 0.0,
            mode: 0.0,
            u_axis: 0,
            v_axis: 2,
            file: "absent-image.pic".into(),
        },
        transform: None,
        source: sff::TextureSource::Inline,
        location: loc(),
    };
    let e = Texture::prepare(&t, Path::new("/nonexistent")).unwrap_err();
    assert!(e.to_string().contains("absent-image.pic"), "{e}");
    let t = sff::Texture {
        kind: sff::TextureKind::Marble {
            color_map: Some(sff::ColorMap {
                name: "absent.map".into(),
                colors: None,
            }),
        },
        ..t
    };
    let e = Texture::prepare(&t, Path::new(".")).unwrap_err();
    assert!(e.to_string().contains("absent.map"), "{e}");
    // Blotch's map is never read by RTrace: no error.
    let t = sff::Texture {
        kind: sff::TextureKind::Blotch {
            scale: 0.5,
            surface: 1,
            color_map: Some(sff::ColorMap {
                name: "absent.map".into(),
                colors: None,
            }),
        },
        ..t
    };
    assert!(Texture::prepare(&t, Path::new(".")).is_ok());
}

#[test]
fn draws_before_seeding_change_the_tables() {
    let (a, b) = (TextureTables::rtrace(0), TextureTables::rtrace(1));
    assert_ne!(a.waves, b.waves);
    // The wave weights are the 4096th to 4105th draws after seeding (after the 4095 swaps).
    let mut r = random::RtraceRandom::unseeded();
    r.next_f64();
    r.seed(1);
    let draws: Vec<f64> = (0..4105).map(|_| r.next_f64()).collect();
    assert_eq!(&b.waves.weights[..], &draws[4095..]);
}
