//! Light sources (SFF "Lights" list): point, spot, extended sphere and planar lights; their
//! distance fall-off ([`Attenuation`]) and the sample spiral of sphere lights.

use glam::DVec3;

use crate::material::Rgb;

/// The kind of a light and its own parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    /// Type 1: a point.
    Point,
    /// Type 2: a spot; intensity `((cos θ - cos a) / (1 - cos a))^(1 / factor)` inside the cone
    /// of half angle `a` around `direction`, 0 outside.
    Spot {
        /// Unit direction the spot points to.
        direction: DVec3,
        /// cos of the cone's half angle.
        cos_angle: f64,
        /// Fall-off factor (> 0).
        factor: f64,
    },
    /// Type 3: a sphere of `radius` sampled at `samples` points (soft shadows).
    Sphere {
        /// Radius, world units.
        radius: f64,
        /// Shadow samples per shading point (>= 1).
        samples: u32,
    },
    /// Type 4: the parallelogram `position + a·u + b·v`, a, b ∈ [0, 1], sampled on a jittered
    /// `n_u × n_v` grid.
    Planar {
        /// First edge vector, world units.
        u: DVec3,
        /// Second edge vector, world units.
        v: DVec3,
        /// Samples along `u` (>= 1).
        n_u: u32,
        /// Samples along `v` (>= 1).
        n_v: u32,
    },
}

/// A light source.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// Position (centre for extended lights), world units.
    pub position: DVec3,
    /// Brightness per channel (absolute value of the SFF numbers).
    pub color: Rgb,
    /// Per channel: 1 when the brightness falls off with distance (positive SFF brightness),
    /// 0 when it does not (negative SFF brightness).
    pub attenuated: Rgb,
    /// Kind and parameters.
    pub kind: LightKind,
}

/// Sample `i`'s longitude on a sphere light before the per-point turn, in turns: a golden-angle
/// spiral, so that any number of consecutive samples spreads evenly around. The integrator
/// turns the whole spiral by one random angle per shading point, which takes one `sin_cos` per
/// point instead of one per sample (with 16 samples, `sin_cos` had been a sixth of the time of
/// `prismtext text`).
pub fn spiral_turns(i: u32) -> f64 {
    (f64::from(i) * 0.618_033_988_749_895).fract()
}

/// Distance fall-off of lights with positive brightness:
/// `min(1, 1 / (a + b · d / reference_distance))`, `d` the distance from the light.
///
/// RTrace's manual only says that positive brightness "attenuates with distance". The defaults
/// (`a = 0.6`, `b = 0.85`, reference distance = the eye–look distance of the view, ambient factor
/// 0.8) were fitted to the ground pixels of both reference pictures RTrace 8.4.2 rendered
/// (`rtrace/reference/`, two scenes whose sizes differ by 4.5×), where they reproduce the
/// original's values to 0.004 rms (about one 8-bit step). A reference distance of infinity turns
/// the fall-off off.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attenuation {
    /// Constant term `a`.
    pub a: f64,
    /// Linear term `b`.
    pub b: f64,
    /// The distance that `d` is measured in, world units.
    pub reference_distance: f64,
}

impl Default for Attenuation {
    fn default() -> Self {
        Attenuation {
            a: 0.6,
            b: 0.85,
            reference_distance: f64::INFINITY,
        }
    }
}

impl Attenuation {
    /// The RTrace-like fall-off for a view whose eye and look point are `gaze_distance` apart.
    pub fn rtrace(gaze_distance: f64) -> Self {
        Attenuation {
            reference_distance: gaze_distance,
            ..Default::default()
        }
    }

    /// No fall-off at all.
    pub fn none() -> Self {
        Attenuation::default()
    }

    /// The fall-off factor at distance `d` from the light.
    #[inline]
    pub fn factor(&self, d: f64) -> f64 {
        if self.reference_distance.is_finite() && self.reference_distance > 0.0 {
            (1.0 / (self.a + self.b * d / self.reference_distance)).min(1.0)
        } else {
            1.0
        }
    }
}

/// The `(cos, sin)` of [`spiral_turns`] for every sample index of a world's sphere lights,
/// computed once, and the per-point turn of the spiral.
#[derive(Clone, Debug, Default)]
pub struct SphereSpiral {
    table: Vec<(f64, f64)>,
}

impl SphereSpiral {
    /// The table for the largest sample count of the sphere lights among `lights`.
    pub fn new(lights: &[Light]) -> Self {
        let n = lights
            .iter()
            .filter(|l| matches!(l.kind, LightKind::Sphere { .. }))
            .map(|l| l.sample_count())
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
    /// table (a light that is not a sphere).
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

impl Light {
    /// A light from SFF brightness numbers (a negative channel means no attenuation).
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

    /// Number of shadow samples this light takes per shading point.
    pub fn sample_count(&self) -> u32 {
        match self.kind {
            LightKind::Point | LightKind::Spot { .. } => 1,
            LightKind::Sphere { samples, .. } => samples.max(1),
            LightKind::Planar { n_u, n_v, .. } => n_u.max(1) * n_v.max(1),
        }
    }

    /// Whether sample points depend on jitter values (area lights); a point or spot light's
    /// samples do not, so their jitter need not be computed.
    #[inline]
    pub fn is_jittered(&self) -> bool {
        matches!(
            self.kind,
            LightKind::Sphere { .. } | LightKind::Planar { .. }
        )
    }

    /// The `i`-th sample point of the light for jitter values `(ju, jv)` in [0, 1)²
    /// (stratified: sample `i` keeps to its own cell). A sphere light uses `ju` for its
    /// equal-area band and takes the sample's longitude from the caller as `(cos, sin)`
    /// (see [`spiral_turns`]) instead of `jv`.
    pub fn sample_point(&self, i: u32, ju: f64, jv: f64, longitude: (f64, f64)) -> DVec3 {
        match self.kind {
            LightKind::Point | LightKind::Spot { .. } => self.position,
            LightKind::Sphere { radius, samples } => {
                // Stratify the sphere's area in equal-area bands (z); the longitude comes with
                // the call.
                let n = samples.max(1) as f64;
                let z = 1.0 - 2.0 * ((i as f64 + ju) / n);
                let r = (1.0 - z * z).max(0.0).sqrt();
                let (cos, sin) = longitude;
                self.position + DVec3::new(r * cos, r * sin, z) * radius
            }
            LightKind::Planar { u, v, n_u, n_v } => {
                let (nu, nv) = (n_u.max(1), n_v.max(1));
                let (iu, iv) = (i % nu, i / nu);
                let a = (iu as f64 + ju) / nu as f64;
                let b = (iv as f64 + jv) / nv as f64;
                self.position + u * a + v * b
            }
        }
    }

    /// The factor of the light's colour at distance `d` under the world's fall-off: 1 for the
    /// channels that do not attenuate.
    #[inline]
    pub fn falloff(&self, d: f64, attenuation: &Attenuation) -> Rgb {
        // (A light without fall-off skips the fall-off's division.)
        if self.attenuated == Rgb::ZERO {
            Rgb::ONE
        } else {
            Rgb::ONE - self.attenuated * (1.0 - attenuation.factor(d))
        }
    }

    /// Whether [`Light::cone_factor`] can be other than 1 (a spot light).
    #[inline]
    pub fn has_cone(&self) -> bool {
        matches!(self.kind, LightKind::Spot { .. })
    }

    /// Spot fall-off toward `dir_from_light` (unit, from the light to the point); 1 for lights
    /// without a cone.
    pub fn cone_factor(&self, dir_from_light: DVec3) -> f64 {
        match self.kind {
            LightKind::Spot {
                direction,
                cos_angle,
                factor,
            } => {
                let c = dir_from_light.dot(direction);
                if c <= cos_angle {
                    0.0
                } else if cos_angle >= 1.0 {
                    1.0
                } else {
                    ((c - cos_angle) / (1.0 - cos_angle)).powf(1.0 / factor.max(1e-6))
                }
            }
            _ => 1.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sphere samples lie on the sphere, one per equal-area band, and the turned spiral spreads
    /// them around: their mean stays near the centre for any turn.
    #[test]
    fn sphere_samples_cover_the_sphere_evenly() {
        let c = DVec3::new(1.0, 2.0, 3.0);
        let light = Light::new(
            c,
            Rgb::ONE,
            LightKind::Sphere {
                radius: 2.0,
                samples: 16,
            },
        );
        for turn in [0.0, 0.13, 0.5, 0.97] {
            let (ts, tc) = (std::f64::consts::TAU * turn).sin_cos();
            let mut mean = DVec3::ZERO;
            for i in 0..16 {
                let (s, co) = (std::f64::consts::TAU * spiral_turns(i)).sin_cos();
                let lon = (co * tc - s * ts, s * tc + co * ts);
                let p = light.sample_point(i, 0.5, 0.0, lon);
                assert!(((p - c).length() - 2.0).abs() < 1e-12);
                // Band i: z in [1 - 2 (i + 1) / 16, 1 - 2 i / 16].
                let z = (p - c).z / 2.0;
                assert!(z <= 1.0 - 2.0 * i as f64 / 16.0 + 1e-12);
                assert!(z >= 1.0 - 2.0 * (i + 1) as f64 / 16.0 - 1e-12);
                mean += (p - c) / 16.0;
            }
            assert!(mean.length() < 0.25, "turn {turn}: mean offset {mean:?}");
        }
    }
}
