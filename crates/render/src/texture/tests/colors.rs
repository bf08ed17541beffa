//! Kinds that change the colour or the coefficients, against hand evaluations of §8.6.

use glam::DVec3;
use prismtext_scene as sff;

use super::*;

#[test]
fn checker_parity_with_rtrace_cells() {
    let t = [texture(sff::TextureKind::Checker { surface: 2 })];
    let swapped = |p: DVec3| run(&t, p, N).1 == other();
    // Cells [0, 1), [1, 2) … for q > 0: parity of floor.
    assert!(!swapped(DVec3::new(0.5, 0.5, 0.5)));
    assert!(swapped(DVec3::new(1.5, 0.5, 0.5)));
    assert!(!swapped(DVec3::new(1.5, 1.5, 0.5)));
    assert!(swapped(DVec3::new(1.5, 2.5, 0.5)));
    // q ≤ 0 uses int(1 − q): −0.5 → 1 (floor parity too) ...
    assert!(swapped(DVec3::new(-0.5, 0.5, 0.5)));
    // ... but exactly 0 → 1 on each axis (floor would say 0): 3, odd.
    assert!(swapped(DVec3::ZERO));
    assert!(!swapped(DVec3::new(0.0, 0.0, 0.5)));
    // −1 → int(2) = 2 (floor −1 would be odd).
    assert!(!swapped(DVec3::new(-1.0, 0.5, 0.5)));
    assert!(!swapped(DVec3::new(-1.5, 0.5, 0.5)));
    assert!(swapped(DVec3::new(-2.5, 0.5, 0.5)));
    // The whole surface is replaced, flags included.
    let (_, s) = run(&t, DVec3::new(1.5, 0.5, 0.5), N);
    assert!(s.emitter && s.no_shadow);
    // A surface number beyond the list leaves the surface.
    let t = [texture(sff::TextureKind::Checker { surface: 9 })];
    assert_eq!(run(&t, DVec3::new(1.5, 0.5, 0.5), N).1, base());
}

#[test]
fn blotch_blends_above_the_scale() {
    let tb = tables();
    let t = tb.noise.noise(P);
    for scale in [0.0, 0.25, t - 0.01, 0.999] {
        let k = [texture(sff::TextureKind::Blotch {
            scale,
            surface: 2,
            color_map: None,
        })];
        let (_, s) = run(&k, P, N);
        let want = if t > scale {
            let w = (t - scale) / (1.0 - scale);
            clamp01(base().color * (1.0 - w) + other().color * w)
        } else {
            base().color
        };
        assert!(close(s.color, want), "scale {scale}");
    }
}

#[test]
fn marble_spotted_granite_colours() {
    let tb = tables();
    let chaos: f64 = (0..6)
        .map(|k| 0.5f64.powi(k) * tb.noise.noise(P * 2f64.powi(k)))
        .sum();
    let m = (((8.0 * chaos + 7.0 * P.z).sin() + 1.0) / 2.0).powf(0.77);
    let (_, s) = run(
        &[texture(sff::TextureKind::Marble { color_map: None })],
        P,
        N,
    );
    assert!(close(s.color, scaled(DVec3::splat(m))));

    let (_, s) = run(
        &[texture(sff::TextureKind::Spotted { color_map: None })],
        P,
        N,
    );
    assert!(close(s.color, scaled(DVec3::splat(tb.noise.noise(P)))));

    let g: f64 = (1..=6)
        .map(|k| tb.noise.noise(P * 4.0 * 2f64.powi(k)) / 2f64.powi(k))
        .sum();
    let (_, s) = run(
        &[texture(sff::TextureKind::Granite { color_map: None })],
        P,
        N,
    );
    assert!(close(s.color, scaled(DVec3::splat(g))));
}

#[test]
fn fbm_threshold_offset_scale() {
    let tb = tables();
    let (omega, lambda) = (0.5, 2.0f64);
    let w = lambda.powf(-0.5 - omega);
    let f: f64 = (0..4)
        .map(|k| w.powi(k) * tb.noise.noise(P * lambda.powi(k)))
        .sum();
    for threshold in [0.0, f - 0.05, f + 0.05] {
        let k = sff::TextureKind::Fbm {
            offset: 0.2,
            scale: 0.6,
            omega,
            lambda,
            threshold,
            octaves: 4,
            color_map: None,
        };
        let t = if f < threshold {
            0.2
        } else {
            0.2 + 0.6 * (f - threshold)
        };
        let (_, s) = run(&[texture(k)], P, N);
        assert!(
            close(s.color, scaled(DVec3::splat(t))),
            "threshold {threshold}"
        );
    }
}

#[test]
fn wood_from_its_chaos_value() {
    let tb = tables();
    let chi: f64 = (0..7)
        .map(|k| 0.5f64.powi(k) * tb.noise.noise(P * 2f64.powi(k)))
        .sum();
    for (written, w) in [
        (None, DVec3::new(0.5, 0.5, 0.35)),
        (Some(DVec3::new(0.9, 0.2, 0.1)), DVec3::new(0.9, 0.2, 0.1)),
    ] {
        let l = (8.0 * chi + 7.0 * P.x + 3.0 * P.y).sin().sin().abs();
        let t = (40.0 * chi + 50.0 * P.z).sin().abs();
        let (nb, ng, n0) = (0.7 * t + 0.3, 0.2 * t + 0.8, 0.15 * t + 0.85);
        let g = l.powf(0.3);
        let beta = ((l + 1.0) / 2.0).powf(0.6) * nb;
        let gamma = ((l + 1.0) / 2.0).powf(0.6) * ng;
        let r = ((w.x + w.z) / 2.0 * beta + w.y * gamma) * g;
        let b = ((w.x + w.z) / 4.0 * beta + w.y * gamma) * g;
        let g = g * beta.max(gamma) * n0;
        let (_, s) = run(&[texture(sff::TextureKind::Wood { color: written })], P, N);
        assert!(close(s.color, scaled(DVec3::new(r, g, b))));
    }
}

/// A point whose noise falls in `band`, found by walking a line.
fn point_with_noise(tb: &TextureTables, band: (f64, f64)) -> DVec3 {
    (0..100_000)
        .map(|i| DVec3::new(0.013 * i as f64, 0.3, -0.7))
        .find(|&p| (band.0..band.1).contains(&tb.noise.noise(p)))
        .expect("band reached")
}

#[test]
fn bozo_bands_and_turbulence() {
    let tb = tables();
    let k = [texture(sff::TextureKind::Bozo {
        turbulence: 0.0,
        color_map: None,
    })];
    for (band, f) in [
        ((0.0, 0.4), DVec3::new(1.0, 1.0, 1.0)),
        ((0.4, 0.6), DVec3::new(0.5, 1.0, 0.5)),
        ((0.6, 0.8), DVec3::new(0.5, 0.5, 1.0)),
        ((0.8, 1.01), DVec3::new(1.0, 0.5, 0.5)),
    ] {
        let p = point_with_noise(&tb, band);
        let (at, s) = run(&k, p, N);
        assert_eq!(s.color, scaled(f), "band {band:?}");
        assert_eq!(at.q, p);
    }
    // Turbulence moves q by τ·turbulence2(q), kept for later textures.
    let k = [texture(sff::TextureKind::Bozo {
        turbulence: 0.5,
        color_map: None,
    })];
    let turb: DVec3 = (0..4)
        .map(|k| tb.noise.noise2(P * 2f64.powi(k)) * 0.5f64.powi(k))
        .sum();
    let (at, s) = run(&k, P, N);
    assert!(close(at.q, P + 0.5 * turb));
    let t = tb.noise.noise(at.q);
    assert!(s.color != base().color && t == tb.noise.noise(P + 0.5 * turb));
}

#[test]
fn agate_bands() {
    let tb = tables();
    let turb: f64 = (0..4)
        .map(|k| 0.5f64.powi(k) * tb.noise.noise(P * 2f64.powi(k)))
        .sum();
    let x = 1.3 * turb + 1.1 * P.z;
    // The table lookup of sin(2π|x|) at int(1000·frac|x|).
    let cyc = (std::f64::consts::TAU * (1000.0 * x.abs().fract()).floor() / 1000.0).sin();
    let t = ((cyc + 1.0) / 2.0).powf(0.77);
    let h = 1.0 - t;
    let f = if t < 0.5 {
        DVec3::new(1.0 - t / 10.0, 1.0 - t / 5.0, h)
    } else if t < 0.6 {
        DVec3::new(0.9, 0.7, h)
    } else {
        DVec3::new(0.6 + h, 0.3 + h, h)
    };
    let (_, s) = run(
        &[texture(sff::TextureKind::Agate { color_map: None })],
        P,
        N,
    );
    assert!(close(s.color, scaled(f)));
}

#[test]
fn gradient_fraction_sums() {
    let grad = |direction: DVec3, q: DVec3| {
        let k = sff::TextureKind::Gradient {
            turbulence: 0.0,
            direction,
            color_map: None,
        };
        run(&[texture(k)], q, N).1.color
    };
    let q = DVec3::new(0.3, 1.6, 7.25);
    // frac(0.3) = 0.3.
    assert!(close(grad(DVec3::X, q), scaled(DVec3::splat(0.3))));
    // frac(2·0.3) + frac(0.5·1.6) = 0.6 + 0.8 = 1.4 → 0.4; z ignored (below ε).
    assert!(close(
        grad(DVec3::new(2.0, 0.5, 1e-13), q),
        scaled(DVec3::splat(0.4))
    ));
    // Negative: frac(−0.3) = 0.7; frac(−1·7.25) = 0.75 → 1.45 → 0.45.
    assert!(close(
        grad(DVec3::new(-1.0, 0.0, -1.0), q),
        scaled(DVec3::splat(0.45))
    ));
}

#[test]
fn gloss_trades_diffuse_for_specular() {
    let tb = tables();
    let t = 0.8 * tb.noise.noise(P);
    let (_, s) = run(&[texture(sff::TextureKind::Gloss { scale: 0.8 })], P, N);
    let b = base();
    assert!(close(s.specular, b.specular + t * b.diffuse));
    assert!(close(s.diffuse, (1.0 - t) * b.diffuse));
    assert!((s.exponent - (1.0 + 1000.0 * t)).abs() < 1e-9);
    assert_eq!(s.diffuse_factor, b.diffuse_factor);
}

#[test]
fn image_map_from_a_file() {
    let dir = scratch_dir("image-map");
    // 2x2: top row red, green; bottom row blue, white.
    let mut ppm = b"P6\n2 2\n255\n".to_vec();
    ppm.extend([255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255]);
    std::fs::write(dir.join("pic.ppm"), &ppm).unwrap();
    let kind = |mode: f64| sff::TextureKind::ImageMap {
        turbulence: 0.0,
        mode,
        u_axis: 0,
        v_axis: 1,
        file: "pic.ppm".into(),
    };
    let once = [prepare_in(kind(1.0), None, &dir)];
    // x = 0.75, y = 0.75: u = 0.25, v = 0.25 from the top-left pixel.
    let (_, s) = run(&once, DVec3::new(0.75, 0.75, 0.0), N);
    let (red, green, blue, white) = (
        DVec3::new(255.0, 0.0, 0.0),
        DVec3::new(0.0, 255.0, 0.0),
        DVec3::new(0.0, 0.0, 255.0),
        DVec3::splat(255.0),
    );
    let want = (red * 0.75 * 0.75 + green * 0.25 * 0.75 + blue * 0.75 * 0.25 + white * 0.25 * 0.25)
        / 256.0;
    assert!(close(s.color, want));
    // Once: outside [0, 1] on either axis, nothing.
    assert_eq!(run(&once, DVec3::new(1.25, 0.5, 0.0), N).1, base());
    assert_eq!(run(&once, DVec3::new(0.5, -0.01, 0.0), N).1, base());
    // Tiling: the same colour one period away.
    let tiled = [prepare_in(kind(0.0), None, &dir)];
    assert!(close(
        run(&tiled, DVec3::new(1.75, -0.25, 0.0), N).1.color,
        want
    ));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn colour_maps_replace_the_default_factors() {
    let tb = tables();
    // A map that is grey k/255 at entry k: the factor at t is φ·i/255 + (1 − φ)(i + 1)/255.
    let colors: Vec<DVec3> = (0..256).map(|k| DVec3::splat(k as f64 / 255.0)).collect();
    let map = Some(sff::ColorMap {
        name: "grey.map".into(),
        colors: Some(colors),
    });
    let t = tb.noise.noise(P);
    let a = 256.0 * t;
    let (i, phi) = (a.floor(), a.fract());
    let f = phi * i / 255.0 + (1.0 - phi) * (i + 1.0) / 255.0;
    let (_, s) = run(
        &[texture(sff::TextureKind::Spotted { color_map: map })],
        P,
        N,
    );
    assert!(close(s.color, scaled(DVec3::splat(f))));
}
