//! Kinds that change the normal or the points, against hand evaluations of §8.6.

use glam::DVec3;
use prismtext_scene as sff;

use super::*;

#[test]
fn bump_and_dents_and_fbm_bump_normals() {
    let tb = tables();
    let v = tb.noise.noise2(P);
    let (at, _) = run(&[texture(sff::TextureKind::Bump { scale: 0.7 })], P, N);
    assert!(close(at.n, (N + 0.7 * v).normalize()));

    let t = tb.noise.noise(P);
    let (at, _) = run(&[texture(sff::TextureKind::Dents { scale: 2.0 })], P, N);
    assert!(close(at.n, (N + v * (2.0 * t)).normalize()));

    let (omega, lambda) = (0.3, 2.2f64);
    let w = lambda.powf(-0.5 - omega);
    let f = v + tb.noise.noise2(P * lambda) * w + tb.noise.noise2(P * lambda * lambda) * w * w;
    let k = sff::TextureKind::FbmBump {
        offset: 0.1,
        scale: 0.5,
        omega,
        lambda,
        octaves: 3,
    };
    let (at, _) = run(&[texture(k)], P, N);
    assert!(close(at.n, (N + 0.5 * (f + DVec3::splat(0.1))).normalize()));
}

/// The tangent frame as the spec words it.
fn frame(n: DVec3) -> (DVec3, DVec3) {
    let axis = if n.y.abs() > 1.0 - 1e-12 {
        DVec3::X
    } else {
        DVec3::Y
    };
    let u = n.cross(axis).normalize();
    (u, u.cross(n))
}

#[test]
fn round_moves_the_point_and_tilts_the_normal() {
    let tb = tables();
    let sigma = 1.0 - 0.3;
    let (u, v) = frame(N);
    let k1 = 2.0 * tb.noise.noise(P) - 1.0;
    let q = P + DVec3::splat(k1);
    let k2 = (2.0 * tb.noise.noise(q) - 1.0) * (1.0 - k1 * k1).sqrt() * sigma;
    let (at, _) = run(&[texture(sff::TextureKind::Round { scale: 0.3 })], P, N);
    assert!(close(at.q, q));
    assert!(close(at.n, (N + k1 * sigma * u + k2 * v).normalize()));
    // σ = 0: nothing.
    let (at, _) = run(&[texture(sff::TextureKind::Round { scale: 1.0 })], P, N);
    assert_eq!(at, TexturePoint::at(P, N));
    // A normal along ±y takes the x axis for its frame: U = ŷ × x̂ = −ẑ, V = U × ŷ = x̂.
    let (u, v) = frame(DVec3::Y);
    assert!(close(u, DVec3::new(0.0, 0.0, -1.0)) && close(v, DVec3::X));
    let (at, _) = run(
        &[texture(sff::TextureKind::Round { scale: 0.3 })],
        P,
        DVec3::Y,
    );
    assert!(close(
        at.n,
        (DVec3::Y + k1 * sigma * u + k2 * v).normalize()
    ));
}

#[test]
fn ripples_and_waves_sum_the_sources() {
    let tb = tables();
    let (freq, phase, scale) = (3.0, 0.25, 0.8);
    let cyc = |x: f64| (std::f64::consts::TAU * x.abs()).sin();
    let mut rip = N;
    let mut wav = N;
    for (s, f) in tb.waves.sources.iter().zip(tb.waves.weights) {
        let d = P - *s;
        let l = d.length();
        rip += d * cyc(l * freq + phase) * (scale / 10.0) / l;
        wav += d * cyc(l * freq * f + phase) * (scale / 10.0) * f / l;
    }
    // The sine table is a truncated lookup: within 2π/1000 per source term.
    let tol = 2.0 * 10.0 * std::f64::consts::TAU / 1000.0 * scale / 10.0;
    let k = sff::TextureKind::Ripples {
        frequency: freq,
        phase,
        scale,
    };
    let (at, _) = run(&[texture(k)], P, N);
    assert!((at.n - rip.normalize()).length() < tol);
    let k = sff::TextureKind::Waves {
        frequency: freq,
        phase,
        scale,
    };
    let (at, _) = run(&[texture(k)], P, N);
    assert!((at.n - wav.normalize()).length() < tol);
    assert!((at.n.length() - 1.0).abs() < 1e-15);
}

#[test]
fn wrinkles_sum_absolute_octaves() {
    let tb = tables();
    let mut v = tb.noise.noise2(P);
    for k in 1..=9 {
        let f = 2f64.powi(k);
        v += tb.noise.noise2(P * f).abs() / f;
    }
    let (at, _) = run(&[texture(sff::TextureKind::Wrinkles { scale: 0.4 })], P, N);
    assert!(close(at.n, (N + 0.4 * v).normalize()));
}

#[test]
fn bump3_moves_the_shading_point() {
    let tb = tables();
    let (scale, size) = (0.2, 0.05);
    let (u, v) = frame(N);
    let (u, v) = (u * size, v * size);
    let moved = P + scale * tb.noise.noise2(P);
    let nb = |x: DVec3| x + scale * tb.noise.noise2(x) - moved;
    let (p1, p2, p3, p4) = (nb(P + v), nb(P + u), nb(P - v), nb(P - u));
    let want = (p1.cross(p2) + p2.cross(p3) + p3.cross(p4) + p4.cross(p1)).normalize();
    let k = sff::TextureKind::Bump3 { scale, size };
    let (at, _) = run(&[texture(k)], P, N);
    assert!(close(at.p, moved) && close(at.q, moved));
    assert!((at.n - want).length() < 1e-9);
    // Scale 0: nothing at all.
    let (at, _) = run(
        &[texture(sff::TextureKind::Bump3 { scale: 0.0, size })],
        P,
        N,
    );
    assert_eq!(at, TexturePoint::at(P, N));
}
