//! Bicubic Bézier patch (SFF object 3), tessellated into triangles with the patch's exact
//! normals at the vertices.
//!
//! An SFF patch lists only the 12 boundary control points, in order around the boundary
//! starting at a corner (P00 P01 P02 P03 P13 P23 P33 P32 P31 P30 P20 P10). The four interior
//! control points are those of the bicubic Coons patch of the four boundary curves, which is
//! again a bicubic Bézier patch (Farin, "Curves and Surfaces for CAGD", §22.4).

use glam::DVec3;

use super::{MaterialId, Triangle};

/// A bicubic Bézier patch by its 4×4 control net `ctrl[i][j]` (i along u, j along v).
#[derive(Clone, Debug)]
pub struct BicubicPatch {
    ctrl: [[DVec3; 4]; 4],
}

fn bernstein(t: f64) -> [f64; 4] {
    let s = 1.0 - t;
    [s * s * s, 3.0 * s * s * t, 3.0 * s * t * t, t * t * t]
}

fn bernstein_d(t: f64) -> [f64; 4] {
    let s = 1.0 - t;
    [
        -3.0 * s * s,
        3.0 * s * s - 6.0 * s * t,
        6.0 * s * t - 3.0 * t * t,
        3.0 * t * t,
    ]
}

impl BicubicPatch {
    /// From the full control net.
    pub fn new(ctrl: [[DVec3; 4]; 4]) -> Self {
        BicubicPatch { ctrl }
    }

    /// From the 12 boundary control points in boundary order (see the module docs).
    pub fn from_boundary(b: [DVec3; 12]) -> Self {
        let mut c = [[DVec3::ZERO; 4]; 4];
        c[0] = [b[0], b[1], b[2], b[3]];
        c[1][3] = b[4];
        c[2][3] = b[5];
        c[3] = [b[9], b[8], b[7], b[6]];
        c[2][0] = b[10];
        c[1][0] = b[11];
        // Interior points of the bilinearly blended Coons patch in Bézier form.
        let p = |i: usize, j: usize| c[i][j];
        let interior = |i: usize, j: usize| -> DVec3 {
            let (fi, fj) = (i as f64 / 3.0, j as f64 / 3.0);
            // Coons: ruled in u + ruled in v - bilinear, each evaluated on control points.
            let ruled_u = p(0, j) * (1.0 - fi) + p(3, j) * fi;
            let ruled_v = p(i, 0) * (1.0 - fj) + p(i, 3) * fj;
            let bilinear = p(0, 0) * (1.0 - fi) * (1.0 - fj)
                + p(3, 0) * fi * (1.0 - fj)
                + p(0, 3) * (1.0 - fi) * fj
                + p(3, 3) * fi * fj;
            ruled_u + ruled_v - bilinear
        };
        let inner = [
            (1, 1, interior(1, 1)),
            (1, 2, interior(1, 2)),
            (2, 1, interior(2, 1)),
            (2, 2, interior(2, 2)),
        ];
        for (i, j, v) in inner {
            c[i][j] = v;
        }
        BicubicPatch { ctrl: c }
    }

    /// The point at (u, v) ∈ [0,1]².
    pub fn point(&self, u: f64, v: f64) -> DVec3 {
        let (bu, bv) = (bernstein(u), bernstein(v));
        let mut p = DVec3::ZERO;
        for (row, wu) in self.ctrl.iter().zip(bu) {
            for (c, wv) in row.iter().zip(bv) {
                p += *c * (wu * wv);
            }
        }
        p
    }

    /// The unit normal ∂P/∂u × ∂P/∂v at (u, v) (zero where the patch degenerates).
    pub fn normal(&self, u: f64, v: f64) -> DVec3 {
        let (bu, bv, du, dv) = (bernstein(u), bernstein(v), bernstein_d(u), bernstein_d(v));
        let mut pu = DVec3::ZERO;
        let mut pv = DVec3::ZERO;
        for (i, row) in self.ctrl.iter().enumerate() {
            for (j, c) in row.iter().enumerate() {
                pu += *c * (du[i] * bv[j]);
                pv += *c * (bu[i] * dv[j]);
            }
        }
        pu.cross(pv).normalize_or_zero()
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

    #[test]
    fn coons_interior_reproduces_a_bilinear_patch() {
        // A planar bilinear patch is reproduced exactly: its Bézier net is the uniform grid.
        let net = |i: usize, j: usize| DVec3::new(i as f64, j as f64, 0.3 * i as f64);
        let b = [
            net(0, 0),
            net(0, 1),
            net(0, 2),
            net(0, 3),
            net(1, 3),
            net(2, 3),
            net(3, 3),
            net(3, 2),
            net(3, 1),
            net(3, 0),
            net(2, 0),
            net(1, 0),
        ];
        let p = BicubicPatch::from_boundary(b);
        for i in 1..3 {
            for j in 1..3 {
                assert!((p.ctrl[i][j] - net(i, j)).length() < 1e-12);
            }
        }
        assert!((p.point(0.5, 0.5) - DVec3::new(1.5, 1.5, 0.45)).length() < 1e-12);
    }
}
