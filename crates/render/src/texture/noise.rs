//! RTrace's noise functions (spec §8.4): lattice value-gradient noise and its vector form, and
//! the fractal sums, marble and cycloidal built on them. Every sum is evaluated in RTrace's
//! order (corners, terms, repeated products), so results agree to the last bit.

use glam::DVec3;

use super::random::RtraceRandom;
use super::tables::{self, HASH_SIZE, SINE_COUNT, VALUE_COUNT};

/// Added to each coordinate before the lattice lookup ((2³¹ − 1) div 2): it keeps coordinates
/// positive, and rounds them to about 2.4·10⁻⁷ as a side effect that is part of the result.
const LATTICE_SHIFT: f64 = 1_073_741_823.0;

/// Number of wave sources of ripples and waves.
pub const WAVE_COUNT: usize = 10;

/// The shared noise state: hash permutation, value table, sine table.
#[derive(Clone)]
pub struct Noise {
    hash: Box<[u16; HASH_SIZE]>,
    values: [f64; VALUE_COUNT],
    sine: Box<[f64; SINE_COUNT]>,
}

impl std::fmt::Debug for Noise {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // The tables themselves are 5000 numbers: show their sizes and first entries.
        f.debug_struct("Noise")
            .field(
                "hash",
                &format_args!(
                    "[{}, {}, … {} entries]",
                    self.hash[0], self.hash[1], HASH_SIZE
                ),
            )
            .field(
                "values",
                &format_args!(
                    "[{}, {}, … {} entries]",
                    self.values[0], self.values[1], VALUE_COUNT
                ),
            )
            .field("sine", &format_args!("{} entries", SINE_COUNT))
            .finish()
    }
}

/// The ten wave sources of ripples and waves: unit directions and weights in `[0, 1)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Waves {
    /// Source points (unit vectors).
    pub sources: [DVec3; WAVE_COUNT],
    /// Per-source frequency weights.
    pub weights: [f64; WAVE_COUNT],
}

/// A cell's lattice data along one axis: base corner, fraction, smooth weights of the two
/// corners.
#[derive(Clone, Copy)]
struct Axis {
    base: i64,
    frac: f64,
    /// Weight of the `+1` corner, `f²(3 − 2f)`.
    up: f64,
    /// Weight of the base corner, `1 − up`.
    down: f64,
}

impl Axis {
    fn new(coordinate: f64) -> Axis {
        let x = coordinate + LATTICE_SHIFT;
        let frac = frac(x);
        let up = frac * frac * (3.0 - 2.0 * frac);
        Axis {
            base: x as i64,
            frac,
            up,
            down: 1.0 - up,
        }
    }

    /// Corner index, fraction offset and weight for side 0 (base) or 1 (`+1`).
    fn side(&self, side: u8) -> (i64, f64, f64) {
        if side == 0 {
            (self.base, self.frac, self.down)
        } else {
            (self.base + 1, self.frac - 1.0, self.up)
        }
    }
}

/// `x − floor(x)`.
pub fn frac(x: f64) -> f64 {
    x - x.floor()
}

/// Corner order of the scalar noise sum (x fastest).
const SCALAR_CORNERS: [[u8; 3]; 8] = [
    [0, 0, 0],
    [1, 0, 0],
    [0, 1, 0],
    [1, 1, 0],
    [0, 0, 1],
    [1, 0, 1],
    [0, 1, 1],
    [1, 1, 1],
];

/// Corner order of the vector noise sum (a walk around the cube, one axis changing at a time).
const VECTOR_CORNERS: [[u8; 3]; 8] = [
    [0, 0, 0],
    [1, 0, 0],
    [1, 1, 0],
    [0, 1, 0],
    [0, 1, 1],
    [1, 1, 1],
    [1, 0, 1],
    [0, 0, 1],
];

impl Noise {
    /// The tables, drawing the hash permutation from `random` (4095 draws).
    pub fn new(random: &mut RtraceRandom) -> Self {
        Noise {
            hash: tables::hash_permutation(random),
            values: tables::value_table(),
            sine: tables::sine_table(),
        }
    }

    /// The wave sources: normalised `noise2((i, 0, 0))` and one draw each (10 draws).
    pub fn waves(&self, random: &mut RtraceRandom) -> Waves {
        let mut sources = [DVec3::ZERO; WAVE_COUNT];
        let mut weights = [0.0; WAVE_COUNT];
        for (i, (s, w)) in sources.iter_mut().zip(&mut weights).enumerate() {
            let v = self.noise2(DVec3::new(i as f64, 0.0, 0.0));
            *s = normalise(v).unwrap_or(v);
            *w = random.next_f64();
        }
        Waves { sources, weights }
    }

    fn hash(&self, i: usize) -> usize {
        usize::from(self.hash[i])
    }

    /// Value-table index of a lattice corner: `H[H[H[a & 4095] ^ (b & 4095)] ^ (c & 4095)] & 255`.
    fn corner(&self, a: i64, b: i64, c: i64) -> usize {
        let mask = HASH_SIZE as i64 - 1;
        let h = self.hash((a & mask) as usize);
        let h = self.hash(h ^ (b & mask) as usize);
        self.hash(h ^ (c & mask) as usize) & 255
    }

    /// One corner's term: `w·(½·R[m] + R[m+1]·dx + R[m+2]·dy + R[m+3]·dz)`.
    fn term(&self, m: usize, w: f64, d: [f64; 3]) -> f64 {
        let r = &self.values[m..m + 4];
        w * (r[0] * 0.5 + r[1] * d[0] + r[2] * d[1] + r[3] * d[2])
    }

    fn corners(&self, p: DVec3, order: &[[u8; 3]; 8], mut each: impl FnMut(usize, f64, [f64; 3])) {
        let axes = [Axis::new(p.x), Axis::new(p.y), Axis::new(p.z)];
        for c in order {
            let (a, dx, wx) = axes[0].side(c[0]);
            let (b, dy, wy) = axes[1].side(c[1]);
            let (k, dz, wz) = axes[2].side(c[2]);
            each(self.corner(a, b, k), wx * wy * wz, [dx, dy, dz]);
        }
    }

    /// Scalar noise in `[0, 1]`: `clamp(½ + Σ corner terms)`.
    pub fn noise(&self, p: DVec3) -> f64 {
        let mut sum = 0.0;
        let mut first = true;
        self.corners(p, &SCALAR_CORNERS, |m, w, d| {
            let t = self.term(m, w, d);
            sum = if first { t } else { sum + t };
            first = false;
        });
        c_max(0.0, c_min(1.0, sum + 0.5))
    }

    /// Vector noise: three corner sums from value-table offsets `m`, `m + 4`, `m + 8`
    /// (no ½ added, no clamp).
    pub fn noise2(&self, p: DVec3) -> DVec3 {
        let mut sum = [0.0; 3];
        let mut first = true;
        self.corners(p, &VECTOR_CORNERS, |m, w, d| {
            for (k, s) in sum.iter_mut().enumerate() {
                let t = self.term(m + 4 * k, w, d);
                *s = if first { t } else { *s + t };
            }
            first = false;
        });
        DVec3::from_array(sum)
    }

    /// Fractional Brownian motion: `Σ_{k<n} ω^k·noise(λ^k·p)`, the powers as running products
    /// (`n ≤ 1`: `noise(p)`).
    pub fn fbm(&self, p: DVec3, omega: f64, lambda: f64, octaves: u32) -> f64 {
        let mut value = self.noise(p);
        let (mut l, mut o) = (lambda, omega);
        for i in 2..=octaves {
            value += o * self.noise(p * l);
            if i < octaves {
                l *= lambda;
                o *= omega;
            }
        }
        value
    }

    /// [`Noise::fbm`] of the vector noise.
    pub fn fbm2(&self, p: DVec3, omega: f64, lambda: f64, octaves: u32) -> DVec3 {
        let mut value = self.noise2(p);
        let (mut l, mut o) = (lambda, omega);
        for i in 2..=octaves {
            value += self.noise2(p * l) * o;
            if i < octaves {
                l *= lambda;
                o *= omega;
            }
        }
        value
    }

    /// `fbm(p, ½, 2, octaves)`.
    pub fn chaos(&self, p: DVec3, octaves: u32) -> f64 {
        self.fbm(p, 0.5, 2.0, octaves)
    }

    /// `fbm(p, ½, 2, 4)`.
    pub fn turbulence(&self, p: DVec3) -> f64 {
        self.fbm(p, 0.5, 2.0, 4)
    }

    /// `fbm2(p, ½, 2, 4)`.
    pub fn turbulence2(&self, p: DVec3) -> DVec3 {
        self.fbm2(p, 0.5, 2.0, 4)
    }

    /// `((sin(8·chaos(p, 6) + 7·p_z) + 1)/2)^0.77`.
    pub fn marble(&self, p: DVec3) -> f64 {
        let t = ((8.0 * self.chaos(p, 6) + 7.0 * p.z).sin() + 1.0) * 0.5;
        t.powf(0.77)
    }

    /// The sine table at `int(1000·frac(|v|))`: a truncated lookup of `sin(2π|v|)`.
    pub fn cycloidal(&self, v: f64) -> f64 {
        let a = if v > 0.0 { v } else { -v };
        let i = (frac(a) * SINE_COUNT as f64) as usize;
        self.sine[i.min(SINE_COUNT - 1)]
    }
}

/// `a < b ? a : b`, as RTrace's `MIN` (NaN and signed zeros fall as C's comparison says).
pub fn c_min(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

/// `a > b ? a : b`, as RTrace's `MAX`.
pub fn c_max(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

/// RTrace's normalisation: multiply by the reciprocal of the length; `None` for a length below
/// ε (where RTrace aborts).
pub fn normalise(v: DVec3) -> Option<DVec3> {
    let d = (v.x * v.x + v.y * v.y + v.z * v.z).sqrt();
    if d < 1e-12 || d.is_nan() {
        return None;
    }
    let k = 1.0 / d;
    Some(v * k)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn noise() -> Noise {
        Noise::new(&mut RtraceRandom::seeded())
    }

    /// The lattice index from the definition, written independently of `corner`.
    fn index(n: &Noise, a: i64, b: i64, c: i64) -> usize {
        let h = |i: i64| n.hash[i.rem_euclid(4096) as usize] as i64;
        (h(h(h(a) ^ b.rem_euclid(4096)) ^ c.rem_euclid(4096)) & 255) as usize
    }

    /// At a lattice point every fraction is 0, so only the base corner has weight (1) and its
    /// offsets are 0: noise = clamp(½ + ½·R[m]), noise2 = ½·(R[m], R[m+4], R[m+8]).
    #[test]
    fn noise_at_lattice_points() {
        let n = noise();
        for &(x, y, z) in &[
            (0, 0, 0),
            (1, 2, 3),
            (-5, 7, -11),
            (100, -3, 4000),
            (-4097, 1, 2),
        ] {
            let p = DVec3::new(x as f64, y as f64, z as f64);
            let shift = 1_073_741_823i64;
            let m = index(&n, x + shift, y + shift, z + shift);
            let expected = (0.5 + 0.5 * n.values[m]).clamp(0.0, 1.0);
            assert_eq!(n.noise(p), expected, "{p}");
            let v = n.noise2(p);
            assert_eq!(
                v,
                DVec3::new(n.values[m], n.values[m + 4], n.values[m + 8]) * 0.5
            );
        }
    }

    /// Between lattice points: the trilinear-with-smoothstep sum from the definition, in any
    /// order (agreement to rounding).
    #[test]
    fn noise_between_lattice_points_matches_the_definition() {
        let n = noise();
        for &p in &[
            DVec3::new(0.3, 0.7, 0.1),
            DVec3::new(-2.25, 5.5, 9.125),
            DVec3::new(12.9, -0.01, 3.3),
        ] {
            let shift = 1_073_741_823.0;
            let q = p + DVec3::splat(shift);
            let i = q.floor();
            let f = q - i;
            let s = f * f * (DVec3::splat(3.0) - 2.0 * f);
            let mut sum = 0.0;
            let mut sum2 = DVec3::ZERO;
            for c in 0..8 {
                let o = DVec3::new((c & 1) as f64, ((c >> 1) & 1) as f64, ((c >> 2) & 1) as f64);
                let w = |k: usize| if o[k] == 1.0 { s[k] } else { 1.0 - s[k] };
                let weight = w(0) * w(1) * w(2);
                let d = f - o;
                let m = index(
                    &n,
                    (i.x + o.x) as i64,
                    (i.y + o.y) as i64,
                    (i.z + o.z) as i64,
                );
                let g = |m: usize| {
                    0.5 * n.values[m]
                        + n.values[m + 1] * d.x
                        + n.values[m + 2] * d.y
                        + n.values[m + 3] * d.z
                };
                sum += weight * g(m);
                sum2 += weight * DVec3::new(g(m), g(m + 4), g(m + 8));
            }
            assert!((n.noise(p) - (0.5 + sum).clamp(0.0, 1.0)).abs() < 1e-12);
            assert!((n.noise2(p) - sum2).abs().max_element() < 1e-12);
        }
    }

    #[test]
    fn noise_is_continuous_and_in_range() {
        let n = noise();
        let mut p = DVec3::new(-3.0, 0.2, 1.7);
        let step = DVec3::new(0.001, 0.0007, -0.0003);
        let mut last = n.noise(p);
        let mut last2 = n.noise2(p);
        let (mut lo, mut hi) = (1.0f64, 0.0f64);
        for _ in 0..20_000 {
            p += step;
            let v = n.noise(p);
            let v2 = n.noise2(p);
            assert!((0.0..=1.0).contains(&v));
            assert!((v - last).abs() < 0.02, "jump at {p}");
            assert!((v2 - last2).abs().max_element() < 0.02, "jump at {p}");
            lo = lo.min(v);
            hi = hi.max(v);
            last = v;
            last2 = v2;
        }
        // Not constant: it varies over a good part of its range.
        assert!(hi - lo > 0.3);
    }

    #[test]
    fn fbm_sums_octaves() {
        let n = noise();
        let p = DVec3::new(0.37, -1.2, 2.9);
        assert_eq!(n.fbm(p, 0.5, 2.0, 0), n.noise(p));
        assert_eq!(n.fbm(p, 0.5, 2.0, 1), n.noise(p));
        let by_hand = n.noise(p) + 0.5 * n.noise(p * 2.0) + 0.25 * n.noise(p * 4.0);
        assert_eq!(n.fbm(p, 0.5, 2.0, 3), by_hand);
        let v = n.fbm2(p, 0.3, 1.7, 3);
        let v_hand = n.noise2(p) + n.noise2(p * 1.7) * 0.3 + n.noise2(p * (1.7 * 1.7)) * 0.09;
        assert!((v - v_hand).abs().max_element() < 1e-14);
        assert_eq!(n.turbulence(p), n.fbm(p, 0.5, 2.0, 4));
        assert_eq!(n.chaos(p, 7), n.fbm(p, 0.5, 2.0, 7));
    }

    #[test]
    fn marble_formula() {
        let n = noise();
        let p = DVec3::new(0.1, 0.2, 0.3);
        let t = (((8.0 * n.chaos(p, 6) + 7.0 * 0.3).sin() + 1.0) / 2.0).powf(0.77);
        assert_eq!(n.marble(p), t);
    }

    #[test]
    fn cycloidal_is_a_truncated_sine() {
        let n = noise();
        assert_eq!(n.cycloidal(0.0), 0.0);
        assert_eq!(n.cycloidal(0.25), n.sine[250]);
        assert_eq!(n.cycloidal(-0.25), n.sine[250]);
        assert_eq!(n.cycloidal(3.2509), n.sine[250]);
        assert_eq!(n.cycloidal(0.9999), n.sine[999]);
        for k in 0..1000 {
            let v = k as f64 * 0.0123;
            assert!((n.cycloidal(v) - (std::f64::consts::TAU * v).sin()).abs() < 0.0064);
        }
    }

    fn point() -> impl proptest::strategy::Strategy<Value = DVec3> {
        use proptest::prelude::*;
        (-1e4f64..1e4, -1e4f64..1e4, -1e4f64..1e4).prop_map(|(x, y, z)| DVec3::new(x, y, z))
    }

    proptest::proptest! {
        /// noise is in [0, 1]; both forms are Lipschitz (a small step moves them little) and
        /// periodic with the hash: shifting by 4096 on an axis gives the same cell data.
        #[test]
        fn noise_range_continuity_and_period(p in point(), d in point()) {
            let n = noise();
            let v = n.noise(p);
            proptest::prop_assert!((0.0..=1.0).contains(&v));
            let step = d.normalize_or_zero() * 1e-6;
            proptest::prop_assert!((n.noise(p + step) - v).abs() < 1e-4);
            proptest::prop_assert!((n.noise2(p + step) - n.noise2(p)).abs().max_element() < 1e-4);
            let q = p.floor() + DVec3::splat(0.5);
            let shifted = q + DVec3::new(4096.0, 0.0, 0.0);
            proptest::prop_assert_eq!(n.noise(q), n.noise(shifted));
        }
    }

    #[test]
    fn wave_sources_are_unit_noise_directions() {
        let mut r = RtraceRandom::seeded();
        let n = Noise::new(&mut r);
        let mut copy = r.clone();
        let w = n.waves(&mut r);
        for i in 0..WAVE_COUNT {
            let v = n.noise2(DVec3::new(i as f64, 0.0, 0.0));
            assert!((w.sources[i] - v / v.length()).length() < 1e-15);
            assert_eq!(w.weights[i], copy.next_f64());
        }
    }
}
