//! A texture's matrix (spec §8.1): RTrace inverts the written 4×4 matrix once, rescales it by
//! its corner entry, and maps the working point through the result.
//!
//! The inversion is an LU factorisation with scaled partial pivoting followed by one forward
//! and back substitution per column, in the order RTrace performs them, so that the inverse
//! (and the texture pattern) agrees with RTrace's to the last bit.

use glam::DVec3;

use super::error::TextureError;

const EPSILON: f64 = 1e-12;

/// The inverse of a texture's matrix, ready to apply to points (row-major, column vectors).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextureMatrix {
    rows: [[f64; 4]; 4],
}

impl TextureMatrix {
    /// Inverts `written` (as the file gives it) and rescales the inverse as RTrace does.
    pub fn from_written(written: &[[f64; 4]; 4]) -> Result<Self, TextureError> {
        let mut rows = invert(written)?;
        rescale(&mut rows);
        Ok(TextureMatrix { rows })
    }

    /// The stored (inverted, rescaled) rows.
    #[cfg(test)]
    pub fn rows(&self) -> &[[f64; 4]; 4] {
        &self.rows
    }

    /// Maps a point: rows 1–3 applied to `(x y z 1)`, then, unless the corner entry is 0 (an
    /// affine matrix), divided by row 4's value when that is not below ε.
    pub fn apply(&self, p: DVec3) -> DVec3 {
        let row = |r: &[f64; 4]| p.x * r[0] + p.y * r[1] + p.z * r[2] + r[3];
        let q = DVec3::new(row(&self.rows[0]), row(&self.rows[1]), row(&self.rows[2]));
        if self.rows[3][3] == 0.0 {
            return q;
        }
        let w = row(&self.rows[3]);
        if w.abs() < EPSILON {
            return q;
        }
        q * (1.0 / w)
    }
}

/// The inverse of `m`, or [`TextureError::SingularMatrix`] where RTrace refuses it (a row of
/// entries all below ε, or a pivot below ε).
fn invert(m: &[[f64; 4]; 4]) -> Result<[[f64; 4]; 4], TextureError> {
    let mut a = *m;
    let mut order = [0usize, 1, 2, 3];
    // Each row's largest magnitude, the scale of its pivot candidates.
    let mut scale = [0.0; 4];
    for (s, row) in scale.iter_mut().zip(&a) {
        *s = row
            .iter()
            .fold(0.0, |acc: f64, x| if acc > x.abs() { acc } else { x.abs() });
        if *s < EPSILON {
            return Err(TextureError::SingularMatrix);
        }
    }
    // Factorisation: multipliers below the diagonal, U on and above it.
    for col in 0..3 {
        let mut best = col;
        let mut best_ratio = a[col][col].abs() / scale[col];
        for r in col + 1..4 {
            let ratio = a[r][col].abs() / scale[r];
            if ratio > best_ratio {
                best_ratio = ratio;
                best = r;
            }
        }
        if best_ratio < EPSILON {
            return Err(TextureError::SingularMatrix);
        }
        if best != col {
            order.swap(best, col);
            scale.swap(best, col);
            a.swap(best, col);
        }
        let pivot = a[col];
        for row in a.iter_mut().skip(col + 1) {
            row[col] /= pivot[col];
            let factor = row[col];
            for (x, p) in row.iter_mut().zip(pivot).skip(col + 1) {
                *x -= factor * p;
            }
        }
    }
    if a[3][3].abs() < EPSILON {
        return Err(TextureError::SingularMatrix);
    }
    let mut inverse = [[0.0; 4]; 4];
    for column in 0..4 {
        let unit = |i: usize| if order[i] == column { 1.0 } else { 0.0 };
        let mut c = [0.0; 4];
        c[0] = unit(0);
        for i in 1..4 {
            let mut sum = 0.0;
            for j in 0..i {
                sum += a[i][j] * c[j];
            }
            c[i] = unit(i) - sum;
        }
        c[3] /= a[3][3];
        for i in (0..3).rev() {
            let mut sum = 0.0;
            for j in i + 1..4 {
                sum += a[i][j] * c[j];
            }
            c[i] = (c[i] - sum) / a[i][i];
        }
        for (row, value) in inverse.iter_mut().zip(c) {
            row[column] = value;
        }
    }
    Ok(inverse)
}

/// RTrace's rescaling of the stored inverse by its corner entry `w`:
/// - `w = 0`: left alone (and then applied as affine);
/// - `w ≈ 1`: unchanged; marked affine (corner set to 0) when row 4's other entries are below ε;
/// - otherwise rows 1–3 and row 4's first three entries are multiplied by `1/w` — **not** the
///   corner itself, which keeps its value — and the matrix is marked affine as above.
fn rescale(m: &mut [[f64; 4]; 4]) {
    let w = m[3][3];
    if w == 0.0 {
        return;
    }
    let small_last_row = |m: &[[f64; 4]; 4]| m[3][..3].iter().all(|x| x.abs() < EPSILON);
    if (1.0 - w).abs() < EPSILON {
        if small_last_row(m) {
            m[3][3] = 0.0;
        }
        return;
    }
    let k = 1.0 / w;
    for row in m.iter_mut().take(3) {
        for x in row.iter_mut() {
            *x *= k;
        }
    }
    for x in m[3].iter_mut().take(3) {
        *x *= k;
    }
    if small_last_row(m) {
        m[3][3] = 0.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mul(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
        let mut c = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                c[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
            }
        }
        c
    }

    fn assert_identity(m: &[[f64; 4]; 4], tol: f64) {
        for (i, row) in m.iter().enumerate() {
            for (j, &x) in row.iter().enumerate() {
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((x - want).abs() < tol, "({i},{j}) = {x}");
            }
        }
    }

    #[test]
    fn inverse_round_trips() {
        let cases = [
            [
                [2.0, 0.0, 0.0, 1.0],
                [0.0, 3.0, 0.0, -2.0],
                [0.0, 0.0, 0.5, 4.0],
                [0.0, 0.0, 0.0, 1.0],
            ],
            // Needs row exchanges (zero leading entry).
            [
                [0.0, 1.0, 2.0, 3.0],
                [4.0, 0.0, 1.0, 0.5],
                [1.0, 7.0, 0.0, -1.0],
                [0.0, 0.2, 0.1, 1.0],
            ],
            [
                [0.3, -1.1, 2.2, 0.0],
                [1.9, 0.4, -0.6, 5.0],
                [-0.7, 2.5, 1.3, 0.1],
                [0.01, 0.02, -0.03, 2.0],
            ],
        ];
        for m in &cases {
            let inv = invert(m).unwrap();
            assert_identity(&mul(m, &inv), 1e-12);
            assert_identity(&mul(&inv, m), 1e-12);
        }
    }

    proptest::proptest! {
        /// Diagonally dominant matrices (always invertible) invert to a two-sided inverse.
        #[test]
        fn random_inverse_round_trips(
            entries in proptest::collection::vec(-1.0f64..1.0, 16),
            diagonal in proptest::collection::vec(4.5f64..9.0, 4),
        ) {
            let mut m = [[0.0; 4]; 4];
            for (i, row) in m.iter_mut().enumerate() {
                for (j, x) in row.iter_mut().enumerate() {
                    *x = entries[4 * i + j] + if i == j { diagonal[i] } else { 0.0 };
                }
            }
            let inv = invert(&m).unwrap();
            assert_identity(&mul(&m, &inv), 1e-12);
            assert_identity(&mul(&inv, &m), 1e-12);
        }
    }

    #[test]
    fn singular_matrices_are_refused() {
        let zero_row = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        assert!(invert(&zero_row).is_err());
        let dependent = [
            [1.0, 2.0, 3.0, 4.0],
            [2.0, 4.0, 6.0, 8.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        assert!(invert(&dependent).is_err());
    }

    #[test]
    fn affine_inverse_moves_points_back() {
        // Scale 2 and translate (1, 2, 3): the texture point of P is (P − t)/2.
        let m = [
            [2.0, 0.0, 0.0, 1.0],
            [0.0, 2.0, 0.0, 2.0],
            [0.0, 0.0, 2.0, 3.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let t = TextureMatrix::from_written(&m).unwrap();
        assert_eq!(t.rows()[3][3], 0.0, "marked affine");
        assert_eq!(
            t.apply(DVec3::new(3.0, 4.0, 5.0)),
            DVec3::new(1.0, 1.0, 1.0)
        );
    }

    #[test]
    fn uniform_corner_is_rescaled_away() {
        // diag(2, 2, 2, 2) is the identity on points.
        let m = [
            [2.0, 0.0, 0.0, 0.0],
            [0.0, 2.0, 0.0, 0.0],
            [0.0, 0.0, 2.0, 0.0],
            [0.0, 0.0, 0.0, 2.0],
        ];
        let t = TextureMatrix::from_written(&m).unwrap();
        let p = DVec3::new(0.3, -7.0, 11.5);
        assert_eq!(t.apply(p), p);
    }

    #[test]
    fn projective_matrix_divides() {
        // Written M with last row (0, 0, 1, 1): a point (x, y, z) maps to (x, y, z)/(z + 1), whose
        // inverse maps (X, Y, Z) to (X, Y, Z)/(1 − Z). The inverse's corner is 1 and its last row
        // (0, 0, −1, 1) is kept.
        let m = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0, 1.0],
        ];
        let t = TextureMatrix::from_written(&m).unwrap();
        let p = DVec3::new(0.5, 1.5, 0.5);
        assert!((t.apply(p) - p / 0.5).length() < 1e-15);
    }

    #[test]
    fn rescaling_keeps_the_corner_of_a_projective_inverse() {
        // RTrace scales rows 1–3 and the first three entries of row 4 by 1/w, not w itself.
        let mut m = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.5, 4.0],
        ];
        rescale(&mut m);
        assert_eq!(m[0][0], 0.25);
        assert_eq!(m[3], [0.0, 0.0, 0.125, 4.0]);
    }
}
