//! What each texture kind does at a hit (spec §8.6). Arithmetic follows RTrace's evaluation
//! order (the grouping of sums and products) so results agree with RTrace bit for bit.

use glam::DVec3;

use super::color_map::ColorMap;
use super::kinds::Kind;
use super::noise::{c_max, c_min, frac, normalise, Noise, Waves};
use crate::material::Surface;

/// RTrace's ε (`ROUNDOFF`).
const EPSILON: f64 = 1e-12;

/// What a kind reads and changes at a hit.
pub struct Hit<'a> {
    /// The shared noise tables.
    pub noise: &'a Noise,
    /// The wave sources.
    pub waves: &'a Waves,
    /// The scene's surfaces (0-based).
    pub surfaces: &'a [Surface],
    /// The working point.
    pub q: &'a mut DVec3,
    /// The shading point (moved by bump3).
    pub p: &'a mut DVec3,
    /// The unit normal.
    pub n: &'a mut DVec3,
    /// The surface being textured.
    pub surface: &'a mut Surface,
}

impl Kind {
    /// Applies the kind at a hit.
    pub fn apply(&self, h: Hit<'_>) {
        let noise = h.noise;
        let q = h.q;
        let n = h.n;
        let color = &mut h.surface.color;
        match self {
            Kind::Null => {}
            Kind::Checker { surface } => {
                if checker_odd(*q) {
                    if let Some(s) = surface.and_then(|i| h.surfaces.get(i)) {
                        *h.surface = *s;
                    }
                }
            }
            Kind::Blotch { scale, surface } => {
                let t = noise.noise(*q);
                if t > *scale {
                    if let Some(other) = surface.and_then(|i| h.surfaces.get(i)) {
                        let t = (t - scale) / (1.0 - scale);
                        *color = adjust(*color * (1.0 - t) + other.color * t);
                    }
                }
            }
            Kind::Bump { scale } => bend(n, noise.noise2(*q) * *scale),
            Kind::Marble { map } => scale_by(color, map, noise.marble(*q)),
            Kind::Fbm {
                offset,
                scale,
                omega,
                lambda,
                threshold,
                octaves,
                map,
            } => {
                let t = noise.fbm(*q, *omega, *lambda, *octaves);
                let t = if t < *threshold {
                    *offset
                } else {
                    offset + scale * (t - threshold)
                };
                scale_by(color, map, t);
            }
            Kind::FbmBump {
                offset,
                scale,
                omega,
                lambda,
                octaves,
            } => {
                let v = noise.fbm2(*q, *omega, *lambda, *octaves);
                bend(n, (v + DVec3::splat(*offset)) * *scale);
            }
            Kind::Wood { color: wood } => *color = scale3(*color, wood_factor(noise, *q, *wood)),
            Kind::Round { sigma } => round(noise, q, n, *sigma),
            Kind::Bozo { turbulence, map } => {
                displace(noise, q, *turbulence);
                let t = noise.noise(*q);
                let f = match map {
                    Some(m) => m.at(t),
                    None if t < 0.4 => DVec3::new(1.0, 1.0, 1.0),
                    None if t < 0.6 => DVec3::new(0.5, 1.0, 0.5),
                    None if t < 0.8 => DVec3::new(0.5, 0.5, 1.0),
                    None => DVec3::new(1.0, 0.5, 0.5),
                };
                *color = scale3(*color, f);
            }
            Kind::Ripples {
                frequency,
                phase,
                scale,
            } => {
                let k = scale / 10.0;
                let mut bent = *n;
                for s in &h.waves.sources {
                    let (d, l) = offset_from(*q, *s);
                    let t = noise.cycloidal(l * frequency + phase) * k / l;
                    bent += d * t;
                }
                set_normal(n, bent);
            }
            Kind::Waves {
                frequency,
                phase,
                scale,
            } => {
                let k = scale / 10.0;
                let mut bent = *n;
                for (s, f) in h.waves.sources.iter().zip(&h.waves.weights) {
                    let (d, l) = offset_from(*q, *s);
                    let t = noise.cycloidal(l * frequency * f + phase) * k * f / l;
                    bent += d * t;
                }
                set_normal(n, bent);
            }
            Kind::Spotted { map } => scale_by(color, map, noise.noise(*q)),
            Kind::Dents { scale } => {
                let t = noise.noise(*q) * scale;
                bend(n, noise.noise2(*q) * t);
            }
            Kind::Agate { map } => agate(noise, *q, color, map),
            Kind::Wrinkles { scale } => {
                let mut v = noise.noise2(*q);
                let mut f = 2.0;
                for _ in 1..10 {
                    v += (noise.noise2(*q * f) / f).abs();
                    f *= 2.0;
                }
                bend(n, v * *scale);
            }
            Kind::Granite { map } => {
                let mut t = 0.0;
                let mut f = 2.0;
                for _ in 0..6 {
                    t += noise.noise(*q * f * 4.0) / f;
                    f *= 2.0;
                }
                scale_by(color, map, t);
            }
            Kind::Gradient {
                turbulence,
                direction,
                map,
            } => {
                displace(noise, q, *turbulence);
                let mut t = 0.0;
                for axis in 0..3 {
                    if direction[axis].abs() > EPSILON {
                        t += frac(direction[axis] * q[axis]);
                    }
                }
                scale_by(color, map, frac(t));
            }
            Kind::ImageMap {
                turbulence,
                once,
                u_axis,
                v_axis,
                image,
            } => {
                displace(noise, q, *turbulence);
                let (s, t) = (q[*u_axis], q[*v_axis]);
                let outside = |x: f64| !(0.0..=1.0).contains(&x);
                if *once && (outside(s) || outside(t)) {
                    return;
                }
                if let Some(c) = image.sample(s, t) {
                    *color = c;
                }
            }
            Kind::Gloss { scale } => {
                let s = &mut *h.surface;
                let t = noise.noise(*q) * scale;
                s.specular += s.diffuse * t;
                s.diffuse *= 1.0 - t;
                s.exponent = 1.0 + 1000.0 * t;
            }
            Kind::Bump3 { scale, size } => bump3(noise, q, h.p, n, *scale, *size),
        }
    }
}
/// Checker parity: per axis `int(q)` for `q > 0`, else `int(1 − q)` (C's `int`); odd sum.
pub fn checker_odd(q: DVec3) -> bool {
    let cell = |x: f64| c_int(if x > 0.0 { x } else { 1.0 - x });
    cell(q.x).wrapping_add(cell(q.y)).wrapping_add(cell(q.z)) & 1 == 1
}

/// C's conversion of a double to a 32-bit `int` on x86: truncation, and the "integer
/// indefinite" value `i32::MIN` when out of range or NaN.
fn c_int(x: f64) -> i32 {
    if x > -2_147_483_649.0 && x < 2_147_483_648.0 {
        x as i32
    } else {
        i32::MIN
    }
}

/// RTrace's `ADJUST`: each channel to `[0, 1]`.
pub fn adjust(c: DVec3) -> DVec3 {
    let one = |x: f64| c_min(1.0, c_max(0.0, x));
    DVec3::new(one(c.x), one(c.y), one(c.z))
}

/// RTrace's `SCALE`: `C := clamp(C·2f)` per channel.
pub fn scale3(c: DVec3, f: DVec3) -> DVec3 {
    adjust(c * (f * 2.0))
}

/// `SCALE(map(t))` with a map, else `SCALE(t, t, t)`.
fn scale_by(color: &mut DVec3, map: &Option<ColorMap>, t: f64) {
    let f = match map {
        Some(m) => m.at(t),
        None => DVec3::splat(t),
    };
    *color = scale3(*color, f);
}

/// `N := normalise(N + v)` (a degenerate sum leaves `N` as it was, where RTrace aborts).
fn bend(n: &mut DVec3, v: DVec3) {
    set_normal(n, *n + v);
}

fn set_normal(n: &mut DVec3, v: DVec3) {
    if let Some(u) = normalise(v) {
        *n = u;
    }
}

/// `q += τ·turbulence2(q)` when `τ > ε` (kept for the following textures).
fn displace(noise: &Noise, q: &mut DVec3, turbulence: f64) {
    if turbulence > EPSILON {
        *q += noise.turbulence2(*q) * turbulence;
    }
}

/// `q − s` and its length (1 when below ε).
fn offset_from(q: DVec3, s: DVec3) -> (DVec3, f64) {
    let d = q - s;
    let l = (d.x * d.x + d.y * d.y + d.z * d.z).sqrt();
    (d, if l < EPSILON { 1.0 } else { l })
}

/// The tangent frame of round and bump3: `U = normalise(N × ŷ)` (`× x̂` when `N` is within ε
/// of ±ŷ), `V = U × N`.
fn tangent_frame(n: DVec3) -> (DVec3, DVec3) {
    let axis = if (n.x * 0.0 + n.y * 1.0 + n.z * 0.0).abs() > 1.0 - EPSILON {
        DVec3::X
    } else {
        DVec3::Y
    };
    let u = n.cross(axis);
    let u = normalise(u).unwrap_or(u);
    (u, u.cross(n))
}

fn round(noise: &Noise, q: &mut DVec3, n: &mut DVec3, sigma: f64) {
    if sigma < EPSILON {
        return;
    }
    let (u, v) = tangent_frame(*n);
    let k1 = noise.noise(*q) * 2.0 - 1.0;
    *q += DVec3::splat(k1);
    let k2 = (noise.noise(*q) * 2.0 - 1.0) * ((1.0 - k1 * k1).sqrt() * sigma);
    let k1 = k1 * sigma;
    bend(n, u * k1 + v * k2);
}

/// Wood's colour factors (spec §8.6, kind 7).
fn wood_factor(noise: &Noise, q: DVec3, w: DVec3) -> DVec3 {
    let chaos = noise.chaos(q, 7);
    let layer = (8.0 * chaos + 7.0 * q.x + 3.0 * q.y).sin().sin().abs();
    let t = (40.0 * chaos + 50.0 * q.z).sin().abs();
    let brown_noise = 0.7 * t + 0.3;
    let green_noise = 0.2 * t + 0.8;
    let green0_noise = 0.15 * t + 0.85;
    let g = layer.powf(0.3);
    let brown = (0.5 * (layer + 1.0)).powf(0.6) * brown_noise;
    let green = (0.5 * (layer + 1.0)).powf(0.6) * green_noise;
    let r = ((w.x + w.z) * 0.5 * brown + w.y * green) * g;
    let b = ((w.x + w.z) * 0.25 * brown + w.y * green) * g;
    let g = g * (c_max(brown, green) * green0_noise);
    DVec3::new(r, g, b)
}

fn agate(noise: &Noise, q: DVec3, color: &mut DVec3, map: &Option<ColorMap>) {
    let t = (noise.cycloidal(1.3 * noise.turbulence(q) + 1.1 * q.z) + 1.0) * 0.5;
    let t = t.powf(0.77);
    if map.is_some() {
        return scale_by(color, map, t);
    }
    let hue = 1.0 - t;
    let f = if t < 0.5 {
        DVec3::new(1.0 - t / 10.0, 1.0 - t / 5.0, hue)
    } else if t < 0.6 {
        DVec3::new(0.9, 0.7, hue)
    } else {
        DVec3::new(0.6 + hue, 0.3 + hue, hue)
    };
    *color = scale3(*color, f);
}

fn bump3(noise: &Noise, q: &mut DVec3, p: &mut DVec3, n: &mut DVec3, scale: f64, size: f64) {
    if scale < EPSILON {
        return;
    }
    let (u, v) = tangent_frame(*n);
    let (u, v) = (u * size, v * size);
    let origin = *q;
    let lift = noise.noise2(origin) * scale;
    *q += lift;
    *p += lift;
    // A neighbour displaced by its own noise, relative to the moved point: x + (s·n − q).
    let neighbour = |x: DVec3| x + (noise.noise2(x) * scale - *q);
    let p1 = neighbour(origin + v);
    let p2 = neighbour(origin + u);
    let p3 = neighbour(origin - v);
    let p4 = neighbour(origin - u);
    let sum = p1.cross(p2) + p2.cross(p3) + p3.cross(p4) + p4.cross(p1);
    set_normal(n, sum);
}
