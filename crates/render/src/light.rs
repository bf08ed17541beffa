//! Light sources (SFF "Lights" list): point, spot, extended and planar lights as RTrace samples
//! them (`../shared/spec/rtrace-semantics.md` §5), RTrace's distance fall-off ([`Falloff`]),
//! and the spiral-sampled sphere light of the generated scenes.

use glam::DVec3;

use crate::material::Rgb;

const EPSILON: f64 = 1e-12;

/// The kind of a light and its own parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    /// Type 1: a point.
    Point,
    /// Type 2: a spot at the light's position; intensity `((k − cos a)/(1 − cos a))^(1/factor)`
    /// where `k`, the cosine between `direction` and the direction from the light to the
    /// point, exceeds `cos a`; 0 elsewhere.
    Spot {
        /// Unit direction the spot points to.
        direction: DVec3,
        /// cos of the cone's half angle (at most 1 − 10⁻¹²).
        cos_angle: f64,
        /// Fall-off factor (> 0).
        factor: f64,
    },
    /// Type 3: a sphere of `radius` centred on the position, sampled as RTrace does: a jittered
    /// square grid of side `2 radius` facing the shaded point, with at most `samples − 1` cells
    /// per side and fewer when the light looks small (see [`Light::grid_cells`]).
    Extended {
        /// Radius, world units.
        radius: f64,
        /// RTrace's sample parameter N (1..256).
        samples: u32,
    },
    /// Type 4: the parallelogram spanned by `u` and `v` **centred on the position**, sampled on
    /// a jittered grid of at most `n_u − 1` by `n_v − 1` cells; `n_v = 0` makes it a segment.
    Planar {
        /// First edge vector, world units.
        u: DVec3,
        /// Second edge vector, world units.
        v: DVec3,
        /// RTrace's first sample parameter N₁ (1..256).
        n_u: u32,
        /// RTrace's second sample parameter N₂ (0..256).
        n_v: u32,
    },
    /// A sphere sampled at `samples` points of a golden-angle spiral turned by one random angle
    /// per shading point (prismtext's generated scenes; not an SFF light).
    Spiral {
        /// Radius, world units.
        radius: f64,
        /// Shadow samples per shading point (≥ 1).
        samples: u32,
    },
}

/// A light source.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// Position (centre for extended and planar lights), world units.
    pub position: DVec3,
    /// Brightness per channel (absolute value of the SFF numbers).
    pub color: Rgb,
    /// Per channel: 1 when the brightness falls off with distance (positive SFF brightness),
    /// 0 when it does not (negative SFF brightness).
    pub attenuated: Rgb,
    /// Kind and parameters.
    pub kind: LightKind,
}

/// RTrace's distance fall-off `att(d) = G / (G + d/4)`, `G` the gaze distance of the view
/// (`|look − eye|`, or the focal distance). It darkens every ray segment that hits, by its
/// length, and every light channel of positive brightness, by the light's distance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Falloff {
    /// `G`, world units; infinity turns the fall-off off.
    pub gaze_distance: f64,
}

impl Falloff {
    /// The fall-off of a view whose eye and look point are `gaze_distance` apart.
    pub fn rtrace(gaze_distance: f64) -> Self {
        Falloff { gaze_distance }
    }

    /// No fall-off at all (generated scenes).
    pub fn none() -> Self {
        Falloff {
            gaze_distance: f64::INFINITY,
        }
    }

    /// `att(d)`.
    #[inline]
    pub fn factor(&self, d: f64) -> f64 {
        if self.gaze_distance.is_finite() {
            self.gaze_distance / (self.gaze_distance + 0.25 * d)
        } else {
            1.0
        }
    }
}

/// Sample `i`'s longitude on a spiral light before the per-point turn, in turns: a golden-angle
/// spiral, so that any number of consecutive samples spreads evenly around.
pub fn spiral_turns(i: u32) -> f64 {
    (f64::from(i) * 0.618_033_988_749_895).fract()
}

/// The `(cos, sin)` of [`spiral_turns`] for every sample index of a world's spiral lights,
/// computed once, and the per-point turn of the spiral.
#[derive(Clone, Debug, Default)]
pub struct SphereSpiral {
    table: Vec<(f64, f64)>,
}

impl SphereSpiral {
    /// The table for the largest sample count of the spiral lights among `lights`.
    pub fn new(lights: &[Light]) -> Self {
        let n = lights
            .iter()
            .filter_map(|l| match l.kind {
                LightKind::Spiral { samples, .. } => Some(samples.max(1)),
                _ => None,
            })
            .max()
            .unwrap_or(0);
        SphereSpiral {
            table: (0..n)
                .map(|i| (std::f64::consts::TAU * spiral_turns(i)).sin_cos())
                .map(|(sin, cos)| (cos, sin))
                .collect(),
        }
    }

    /// The turn `(cos, sin)` of the spiral for a uniform random number `u` in `[0, 1)`.
    #[inline]
    pub fn turn(u: f64) -> (f64, f64) {
        let (sin, cos) = (std::f64::consts::TAU * u).sin_cos();
        (cos, sin)
    }

    /// Sample `i`'s longitude `(cos, sin)` on the spiral turned by `turn`; `(0, 0)` past the
    /// table.
    #[inline]
    pub fn longitude(&self, i: u32, turn: (f64, f64)) -> (f64, f64) {
        match self.table.get(i as usize) {
            Some(&(c, s)) => {
                let (cs, ss) = turn;
                (c * cs - s * ss, s * cs + c * ss)
            }
            None => (0.0, 0.0),
        }
    }
}

/// How an area light is sampled at a shading point, decided once per light and picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sampling {
    /// One ray toward the position (point and spot lights, and area lights that look smaller
    /// than two pixel diagonals).
    Point,
    /// An extended light's `(n + 1)² − 4` samples (the corners of the grid skipped).
    Square {
        /// Cells per side.
        n: u32,
    },
    /// A planar light's `(n_u + 1)(n_v + 1)` samples, or `n_u + 1` for a segment (`n_v = 0`).
    Grid {
        /// Cells along the first edge.
        n_u: u32,
        /// Cells along the second edge (0: a segment).
        n_v: u32,
    },
    /// A spiral light's samples.
    Spiral {
        /// Samples.
        n: u32,
    },
}

impl Light {
    /// A light from SFF brightness numbers (a negative channel means no fall-off).
    pub fn new(position: DVec3, brightness: Rgb, kind: LightKind) -> Self {
        Light {
            position,
            color: brightness.abs(),
            attenuated: Rgb::new(
                (brightness.x >= 0.0) as u8 as f64,
                (brightness.y >= 0.0) as u8 as f64,
                (brightness.z >= 0.0) as u8 as f64,
            ),
            kind,
        }
    }

    /// How the light is sampled in a picture whose pixel diagonal at the gaze distance is
    /// `pixel_distance` world units, under `falloff`. RTrace takes `int(D·att(D)/pixel)` cells
    /// per side, `D` the light's diameter (extended) or longer edge (planar), capped by the
    /// light's own sample parameters; one cell or fewer makes it a point light.
    pub fn sampling(&self, pixel_distance: f64, falloff: &Falloff) -> Sampling {
        let cells = |size: f64| -> i64 {
            let c = (falloff.factor(size) * size / pixel_distance).trunc();
            if c.is_finite() {
                c.clamp(-1.0, 1e6) as i64
            } else {
                1_000_000
            }
        };
        match self.kind {
            LightKind::Point | LightKind::Spot { .. } => Sampling::Point,
            LightKind::Spiral { samples, .. } => Sampling::Spiral { n: samples.max(1) },
            LightKind::Extended { radius, samples } => {
                let n = cells(2.0 * radius);
                if n <= 1 {
                    Sampling::Point
                } else {
                    Sampling::Square {
                        n: n.min(i64::from(samples) - 1).max(0) as u32,
                    }
                }
            }
            LightKind::Planar { u, v, n_u, n_v } => {
                let n = cells(u.length().max(v.length()));
                if n <= 1 {
                    Sampling::Point
                } else {
                    Sampling::Grid {
                        n_u: n.min(i64::from(n_u) - 1).max(0) as u32,
                        n_v: n.min(i64::from(n_v) - 1).max(0) as u32,
                    }
                }
            }
        }
    }

    /// Whether shadow rays toward the light go anywhere but its position.
    #[inline]
    pub fn is_jittered(&self) -> bool {
        !matches!(self.kind, LightKind::Point | LightKind::Spot { .. })
    }

    /// The light's brightness at distance `d` under `falloff` (channels of negative SFF
    /// brightness do not fall off).
    #[inline]
    pub fn brightness_at(&self, d: f64, falloff: &Falloff) -> Rgb {
        if self.attenuated == Rgb::ZERO {
            self.color
        } else {
            let k = falloff.factor(d);
            self.color * (Rgb::ONE - self.attenuated * (1.0 - k))
        }
    }

    /// Spot intensity toward a point seen along unit `to_light` (from the point to the light);
    /// 1 for other lights.
    #[inline]
    pub fn intensity(&self, to_light: DVec3) -> f64 {
        match self.kind {
            LightKind::Spot {
                direction,
                cos_angle,
                factor,
            } => {
                let cos_a = cos_angle.min(1.0 - EPSILON);
                let k = -direction.dot(to_light);
                if k > cos_a {
                    ((k - cos_a) / (1.0 - cos_a)).powf(1.0 / factor.max(1e-6))
                } else {
                    0.0
                }
            }
            _ => 1.0,
        }
    }

    /// The `i`-th sample point of a spiral light for jitter `ju` in [0, 1) (its equal-area
    /// band) and longitude `(cos, sin)` (see [`spiral_turns`]).
    pub fn spiral_point(&self, i: u32, ju: f64, longitude: (f64, f64)) -> DVec3 {
        match self.kind {
            LightKind::Spiral { radius, samples } => {
                let n = samples.max(1) as f64;
                let z = 1.0 - 2.0 * ((i as f64 + ju) / n);
                let r = (1.0 - z * z).max(0.0).sqrt();
                let (cos, sin) = longitude;
                self.position + DVec3::new(r * cos, r * sin, z) * radius
            }
            _ => self.position,
        }
    }
}

/// Where sample `i` of an area light's row of `1/k` cells lies along the row, as a fraction of
/// the row's length from its centre: `(i + jitter)·k − ½` (RTrace's `extended_light_brightness`
/// and `planar_light_brightness`). `jitter` is RTrace's `JITTER`, uniform in `[−½, ½)`, so
/// sample `i` stays within half a cell of the grid point `i·k − ½`, and the grid points
/// `i = 0..=1/k` run from −½ to +½: the samples are centred on the light's position.
#[inline]
pub fn cell_offset(i: u32, k: f64, jitter: f64) -> f64 {
    (f64::from(i) + jitter) * k - 0.5
}

/// The frame of an extended light's sample square facing a point: two unit vectors
/// perpendicular to `l` (unit, from the point to the light's centre) and to each other.
#[inline]
pub fn square_frame(l: DVec3) -> (DVec3, DVec3) {
    let a = if l.y.abs() > 1.0 - EPSILON {
        DVec3::Z
    } else {
        DVec3::Y
    };
    let u = l.cross(a).normalize();
    (u, l.cross(u))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// RTrace's fall-off: G/(G + d/4), 0.8 at d = G; none at infinity.
    #[test]
    fn falloff_is_rtraces() {
        let f = Falloff::rtrace(4.0);
        assert_eq!(f.factor(4.0), 0.8);
        assert_eq!(f.factor(0.0), 1.0);
        assert_eq!(Falloff::none().factor(1e9), 1.0);
        let l = Light::new(DVec3::ZERO, Rgb::new(1.0, -1.0, 2.0), LightKind::Point);
        assert_eq!(l.brightness_at(4.0, &f), Rgb::new(0.8, 1.0, 1.6));
    }

    /// Sample counts follow the apparent size (spec §5.5): n = int(D·att(D)/pixel), capped by
    /// N − 1, a point light at n ≤ 1.
    #[test]
    fn area_light_sampling_follows_the_apparent_size() {
        let f = Falloff::rtrace(10.0);
        let ext = Light::new(
            DVec3::ZERO,
            Rgb::ONE,
            LightKind::Extended {
                radius: 1.0,
                samples: 4,
            },
        );
        // D = 2, att(2) = 10/10.5: n = int(1.905/0.1) = 19, capped at N − 1 = 3.
        assert_eq!(ext.sampling(0.1, &f), Sampling::Square { n: 3 });
        assert_eq!(ext.sampling(1.0, &f), Sampling::Point);
        let planar = Light::new(
            DVec3::ZERO,
            Rgb::ONE,
            LightKind::Planar {
                u: DVec3::X * 2.0,
                v: DVec3::Y,
                n_u: 8,
                n_v: 0,
            },
        );
        assert_eq!(planar.sampling(0.1, &f), Sampling::Grid { n_u: 7, n_v: 0 });
    }

    /// Area-light samples (spec §5.5): u = ((i + r − ½)/n − ½)·D for a uniform r, i.e. within
    /// half a cell of the grid points i/n − ½, which span [−½, ½] symmetrically about the
    /// light's position (checked against the formula and by brute force over the jitter).
    #[test]
    fn area_light_samples_are_centred_on_the_light() {
        for n in 2..=9u32 {
            let k = 1.0 / f64::from(n);
            let mut grid_sum = 0.0;
            for i in 0..=n {
                let centre = f64::from(i) / f64::from(n) - 0.5;
                grid_sum += cell_offset(i, k, 0.0);
                assert!((cell_offset(i, k, 0.0) - centre).abs() < 1e-12);
                // The spec's formula with r = j/16, j = 0..16.
                for j in 0..=16 {
                    let r = f64::from(j) / 16.0;
                    let spec = (f64::from(i) + r - 0.5) / f64::from(n) - 0.5;
                    let got = cell_offset(i, k, r - 0.5);
                    assert!(
                        (got - spec).abs() < 1e-12,
                        "n {n} i {i} r {r}: {got} vs {spec}"
                    );
                    assert!((got - centre).abs() <= 0.5 * k + 1e-12);
                }
            }
            assert!(
                grid_sum.abs() < 1e-12,
                "n {n}: grid not centred ({grid_sum})"
            );
            // Brute force: the mean position over a fine uniform jitter is the light's centre.
            let m = 1000;
            let mut mean = 0.0;
            for i in 0..=n {
                for j in 0..m {
                    let r = (f64::from(j) + 0.5) / f64::from(m);
                    mean += cell_offset(i, k, r - 0.5);
                }
            }
            mean /= f64::from((n + 1) * m);
            assert!(mean.abs() < 1e-9, "n {n}: mean sample {mean}");
        }
    }

    /// Spot intensity (spec §5.2), with the direction from the light to the point.
    #[test]
    fn spot_intensity() {
        let l = Light::new(
            DVec3::ZERO,
            Rgb::ONE,
            LightKind::Spot {
                direction: DVec3::NEG_Y,
                cos_angle: 0.5,
                factor: 2.0,
            },
        );
        // A point straight below: k = 1, intensity 1.
        assert!((l.intensity(DVec3::Y) - 1.0).abs() < 1e-9);
        let to = DVec3::new(0.6, 0.8, 0.0);
        assert!((l.intensity(to) - ((0.8 - 0.5) / 0.5f64).sqrt()).abs() < 1e-12);
        // k = 0.436 < cos a: outside the cone.
        assert_eq!(l.intensity(DVec3::new(0.9, 0.436, 0.0).normalize()), 0.0);
    }
}
