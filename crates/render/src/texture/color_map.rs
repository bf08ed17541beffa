//! Colour maps (spec §8.5): 256 colours looked up with RTrace's reversed interpolation weights.

use std::sync::Arc;

use glam::DVec3;

use super::noise::frac;

/// Entries of a colour map.
pub const MAP_SIZE: usize = 256;

/// A colour map of 256 entries in `[0, 1]`.
#[derive(Clone, Debug, PartialEq)]
pub struct ColorMap {
    colors: Arc<[DVec3]>,
}

impl ColorMap {
    /// A map of exactly 256 colours; `None` for any other count.
    pub fn new(colors: &[DVec3]) -> Option<Self> {
        (colors.len() == MAP_SIZE).then(|| ColorMap {
            colors: Arc::from(colors),
        })
    }

    /// The colour at `t`: entry 0 below 0, entry 255 from 1 on; otherwise with `a = 256·t`,
    /// `i = int(a)`, `φ = frac(a)`: `φ·map[i] + (1 − φ)·map[i + 1]`, where entry 255 blends
    /// toward entry 0. The weights are the reverse of linear interpolation (at `φ = 0` the
    /// colour is the next entry), as RTrace has them.
    pub fn at(&self, t: f64) -> DVec3 {
        let c = &self.colors;
        if t < 0.0 {
            return c[0];
        }
        if t >= 1.0 {
            return c[MAP_SIZE - 1];
        }
        let a = t * MAP_SIZE as f64;
        // NaN falls here too (`as` gives 0).
        let i = (a as usize).min(MAP_SIZE - 1);
        let next = (i + 1) % MAP_SIZE;
        let phi = frac(a);
        let rest = 1.0 - phi;
        c[i] * phi + c[next] * rest
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Entry k = (k, 255 − k, 7)/255 (a map whose entries are all different).
    fn ramp() -> ColorMap {
        let colors: Vec<DVec3> = (0..256)
            .map(|k| DVec3::new(k as f64, 255.0 - k as f64, 7.0) / 255.0)
            .collect();
        ColorMap::new(&colors).unwrap()
    }

    #[test]
    fn only_256_entries_make_a_map() {
        assert!(ColorMap::new(&[DVec3::ONE; 255]).is_none());
        assert!(ColorMap::new(&[DVec3::ONE; 256]).is_some());
    }

    #[test]
    fn outside_zero_one_gives_the_end_entries() {
        let m = ramp();
        assert_eq!(m.at(-0.001), DVec3::new(0.0, 1.0, 7.0 / 255.0));
        assert_eq!(m.at(1.0), DVec3::new(1.0, 0.0, 7.0 / 255.0));
        assert_eq!(m.at(17.0), m.at(1.0));
    }

    #[test]
    fn weights_are_reversed() {
        let m = ramp();
        let e = |k: f64| DVec3::new(k, 255.0 - k, 7.0) / 255.0;
        // t = 0: a = 0, φ = 0: all weight on entry 1, none on entry 0.
        assert_eq!(m.at(0.0), e(1.0));
        // t = 10/256: φ = 0, the colour is entry 11.
        assert_eq!(m.at(10.0 / 256.0), e(11.0));
        // φ = ¼ at entry 100: ¼·map[100] + ¾·map[101].
        let got = m.at(100.25 / 256.0);
        let want = e(100.0) * 0.25 + e(101.0) * 0.75;
        assert!((got - want).abs().max_element() < 1e-15);
    }

    #[test]
    fn last_entry_blends_toward_the_first() {
        let m = ramp();
        let e = |k: f64| DVec3::new(k, 255.0 - k, 7.0) / 255.0;
        // t = 255/256: φ = 0, the colour is entry 0 (not 255).
        assert_eq!(m.at(255.0 / 256.0), e(0.0));
        let got = m.at(255.5 / 256.0);
        assert!((got - (e(255.0) + e(0.0)) * 0.5).abs().max_element() < 1e-15);
    }
}
