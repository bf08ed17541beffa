//! RTrace's bicubic patch (SFF object 3), tessellated into triangles with the patch's exact
//! normals at the vertices.
//!
//! An SFF patch lists 12 points laid out as
//!
//! ```text
//!  .   P0  P1   .
//!  P2  P3  P4  P5
//!  P6  P7  P8  P9
//!  .   P10 P11  .
//! ```
//!
//! The patch's corners are P3, P4, P7, P8; its four boundary curves are Catmull–Rom segments
//! (P2 P3 P4 P5 from P3 to P4 for v = 0, P6 P7 P8 P9 for v = 1, P0 P3 P7 P10 for u = 0,
//! P1 P4 P8 P11 for u = 1), and the surface is the Coons patch of those boundaries blended by
//! `t²(3 − 2t)` (`../shared/spec/rtrace-semantics.md` §9.6).

use glam::DVec3;

use super::{MaterialId, Triangle};

/// A Coons patch of four Catmull–Rom boundary segments.
#[derive(Clone, Debug)]
pub struct BicubicPatch {
    /// The 12 points in SFF order.
    p: [DVec3; 12],
}

/// A Catmull–Rom segment from `b` to `c` with neighbours `a`, `d`: its point and derivative.
fn catmull_rom(a: DVec3, b: DVec3, c: DVec3, d: DVec3, t: f64) -> (DVec3, DVec3) {
    let k1 = (c - a) * 0.5;
    let k2 = (a * 2.0 - b * 5.0 + c * 4.0 - d) * 0.5;
    let k3 = (-a + b * 3.0 - c * 3.0 + d) * 0.5;
    (
        b + k1 * t + k2 * (t * t) + k3 * (t * t * t),
        k1 + k2 * (2.0 * t) + k3 * (3.0 * t * t),
    )
}

/// The blend `β₁(t) = t²(3 − 2t)` and its derivative.
fn blend(t: f64) -> (f64, f64) {
    (t * t * (3.0 - 2.0 * t), 6.0 * t * (1.0 - t))
}

impl BicubicPatch {
    /// From the 12 points in SFF order (see the module docs).
    pub fn new(p: [DVec3; 12]) -> Self {
        BicubicPatch { p }
    }

    /// The point and the two partial derivatives at (u, v) ∈ [0,1]².
    fn eval(&self, u: f64, v: f64) -> (DVec3, DVec3, DVec3) {
        let p = &self.p;
        let (c0, c0u) = catmull_rom(p[2], p[3], p[4], p[5], u);
        let (c2, c2u) = catmull_rom(p[6], p[7], p[8], p[9], u);
        let (c1, c1v) = catmull_rom(p[0], p[3], p[7], p[10], v);
        let (c3, c3v) = catmull_rom(p[1], p[4], p[8], p[11], v);
        let (b1u, db1u) = blend(u);
        let (b1v, db1v) = blend(v);
        let (b0u, b0v) = (1.0 - b1u, 1.0 - b1v);
        let e0 = c0 - p[3] * b0u - p[4] * b1u;
        let e2 = c2 - p[7] * b0u - p[8] * b1u;
        let point = e0 * b0v + e2 * b1v + c1 * b0u + c3 * b1u;
        let e0u = c0u + (p[3] - p[4]) * db1u;
        let e2u = c2u + (p[7] - p[8]) * db1u;
        let du = e0u * b0v + e2u * b1v + (c3 - c1) * db1u;
        let dv = (e2 - e0) * db1v + c1v * b0u + c3v * b1u;
        (point, du, dv)
    }

    /// The point at (u, v) ∈ [0,1]².
    pub fn point(&self, u: f64, v: f64) -> DVec3 {
        self.eval(u, v).0
    }

    /// The unit normal ∂S/∂u × ∂S/∂v at (u, v) (zero where the patch degenerates).
    pub fn normal(&self, u: f64, v: f64) -> DVec3 {
        let (_, du, dv) = self.eval(u, v);
        du.cross(dv).normalize_or_zero()
    }

    /// Splits the patch into `2 n²` triangles with exact vertex normals.
    pub fn tessellate(&self, n: usize, material: MaterialId) -> Vec<Triangle> {
        let n = n.max(1);
        let grid: Vec<(DVec3, DVec3)> = (0..=n)
            .flat_map(|i| (0..=n).map(move |j| (i, j)))
            .map(|(i, j)| {
                let (u, v) = (i as f64 / n as f64, j as f64 / n as f64);
                (self.point(u, v), self.normal(u, v))
            })
            .collect();
        let at = |i: usize, j: usize| grid[i * (n + 1) + j];
        let mut out = Vec::with_capacity(2 * n * n);
        for i in 0..n {
            for j in 0..n {
                let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
                out.extend(Triangle::new([a.0, b.0, c.0], [a.1, b.1, c.1], material));
                out.extend(Triangle::new([a.0, c.0, d.0], [a.1, c.1, d.1], material));
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The spec's check (§9.6): 12 evenly spaced points around the unit square give exactly
    /// the unit square, with P3 P4 P7 P8 its corners.
    #[test]
    fn twelve_points_around_the_unit_square_give_the_square() {
        let q = |x: f64, y: f64| DVec3::new(x, y, 0.0);
        let p = BicubicPatch::new([
            q(0.0, -1.0),
            q(1.0, -1.0),
            q(-1.0, 0.0),
            q(0.0, 0.0),
            q(1.0, 0.0),
            q(2.0, 0.0),
            q(-1.0, 1.0),
            q(0.0, 1.0),
            q(1.0, 1.0),
            q(2.0, 1.0),
            q(0.0, 2.0),
            q(1.0, 2.0),
        ]);
        let mut checked = 0;
        for i in 0..=8 {
            for j in 0..=8 {
                let (u, v) = (i as f64 / 8.0, j as f64 / 8.0);
                assert!((p.point(u, v) - q(u, v)).length() < 1e-12, "({u}, {v})");
                assert!((p.normal(u, v) - DVec3::Z).length() < 1e-12);
                checked += 1;
            }
        }
        assert_eq!(checked, 81);
    }

    /// The derivatives agree with central differences of the point (a bent patch).
    #[test]
    fn derivatives_match_differences() {
        let pts: [DVec3; 12] = std::array::from_fn(|k| {
            let k = k as f64;
            DVec3::new(k.sin() * 2.0 + k, (k * 0.7).cos() * 3.0, (k * 1.3).sin())
        });
        let p = BicubicPatch::new(pts);
        let h = 1e-6;
        for (u, v) in [(0.2, 0.3), (0.5, 0.5), (0.9, 0.1)] {
            let (_, du, dv) = p.eval(u, v);
            let nu = (p.point(u + h, v) - p.point(u - h, v)) / (2.0 * h);
            let nv = (p.point(u, v + h) - p.point(u, v - h)) / (2.0 * h);
            assert!((du - nu).length() < 1e-6 * (1.0 + du.length()));
            assert!((dv - nv).length() < 1e-6 * (1.0 + dv.length()));
        }
    }
}
