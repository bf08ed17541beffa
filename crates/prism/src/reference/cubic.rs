//! Closed-form real roots of polynomials up to degree 3 (the paper's "exact" solve), used only by
//! the reference intersector. Cardano / trigonometric method, then Newton steps on the original
//! polynomial (until the step is negligible, at most 6) to recover the digits the closed form
//! loses; without them the trigonometric branch is off by up to ~1e-1 when one root is huge (a
//! nearly degenerate cubic, the kurbo #411 failure).

/// Real roots of `a x³ + b x² + c x + d` (any order, repeated roots may appear once or twice).
/// The cubic term is dropped when it is below 1e-12 of the largest coefficient (relative, so the
/// decision does not depend on the glyph's scale).
pub fn solve_cubic(a: f64, b: f64, c: f64, d: f64) -> ([f64; 3], usize) {
    let (mut roots, n) = solve_cubic_closed_form(a, b, c, d);
    for root in roots.iter_mut().take(n) {
        *root = polish(*root, a, b, c, d);
    }
    (roots, n)
}

/// The closed form alone, as the paper solves it (no polishing Newton steps): fast, but off by
/// up to ~1e-1 on nearly degenerate cubics.
pub fn solve_cubic_closed_form(a: f64, b: f64, c: f64, d: f64) -> ([f64; 3], usize) {
    let scale = b.abs().max(c.abs()).max(d.abs());
    if a == 0.0 || a.abs() <= 1e-12 * scale {
        let (r, n) = solve_quadratic(b, c, d);
        return ([r[0], r[1], 0.0], n);
    }
    let (bn, cn, dn) = (b / a, c / a, d / a);
    // Depressed cubic y³ + p y + q with x = y − bn/3.
    let shift = bn / 3.0;
    let p = cn - bn * bn / 3.0;
    let q = 2.0 * bn * bn * bn / 27.0 - bn * cn / 3.0 + dn;
    let half_q = q / 2.0;
    let third_p = p / 3.0;
    let disc = half_q * half_q + third_p * third_p * third_p;
    let mut roots = [0.0; 3];
    let n;
    if disc > 0.0 {
        let s = disc.sqrt();
        // Stable: take the larger-magnitude term first.
        let u = (-half_q - half_q.signum() * s).cbrt();
        let y = if u != 0.0 { u - third_p / u } else { 0.0 };
        roots[0] = y - shift;
        n = 1;
    } else if p == 0.0 {
        roots[0] = -shift;
        n = 1;
    } else {
        let r = (-third_p).sqrt();
        let cos_phi = (-half_q / (r * r * r)).clamp(-1.0, 1.0);
        let phi = cos_phi.acos();
        for (k, root) in roots.iter_mut().enumerate() {
            let ang = (phi - 2.0 * std::f64::consts::PI * k as f64) / 3.0;
            *root = 2.0 * r * ang.cos() - shift;
        }
        n = 3;
    }
    (roots, n)
}

fn polish(mut x: f64, a: f64, b: f64, c: f64, d: f64) -> f64 {
    for _ in 0..6 {
        let f = ((a * x + b) * x + c) * x + d;
        let df = (3.0 * a * x + 2.0 * b) * x + c;
        if df == 0.0 || !df.is_finite() {
            break;
        }
        let nx = x - f / df;
        if !nx.is_finite() {
            break;
        }
        let step = (nx - x).abs();
        x = nx;
        if step <= 1e-15 * x.abs().max(1e-3) {
            break;
        }
    }
    x
}

/// Real roots of `a x² + b x + c` (numerically stable form).
pub fn solve_quadratic(a: f64, b: f64, c: f64) -> ([f64; 2], usize) {
    if a == 0.0 || a.abs() <= 1e-12 * b.abs().max(c.abs()) {
        if b == 0.0 {
            return ([0.0; 2], 0);
        }
        return ([-c / b, 0.0], 1);
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return ([0.0; 2], 0);
    }
    let s = disc.sqrt();
    let q = -0.5 * (b + if b >= 0.0 { s } else { -s });
    if q == 0.0 {
        return ([0.0, 0.0], 1);
    }
    ([q / a, c / q], 2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cubic_three_roots() {
        // (x-0.1)(x-0.5)(x-0.9)
        let (a, b, c, d) = (1.0, -1.5, 0.59, -0.045);
        let (r, n) = solve_cubic(a, b, c, d);
        assert_eq!(n, 3);
        let mut r = r;
        r.sort_by(f64::total_cmp);
        for (x, e) in r.iter().zip([0.1, 0.5, 0.9]) {
            assert!((x - e).abs() < 1e-14, "{x} vs {e}");
        }
    }

    #[test]
    fn cubic_one_root() {
        // (x-0.3)(x²+1)
        let (r, n) = solve_cubic(1.0, -0.3, 1.0, -0.3);
        assert_eq!(n, 1);
        assert!((r[0] - 0.3).abs() < 1e-14);
    }
}
