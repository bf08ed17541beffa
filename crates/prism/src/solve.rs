//! Root finding for the fast path: a bracketed solve on an interval where the polynomial is
//! monotone (Halley's method safeguarded by bisection; after Yuksel 2022, who used Newton's),
//! and the real roots of the quadratic derivative that cut a cubic into such intervals.

/// Cubic in power basis, `c[0] + c[1] s + c[2] s² + c[3] s³`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Cubic(pub [f64; 4]);

impl Cubic {
    /// The power-basis form of the Bernstein cubic with coefficients `h`.
    #[inline]
    pub fn from_bernstein(h: [f64; 4]) -> Self {
        Cubic([
            h[0],
            3.0 * (h[1] - h[0]),
            3.0 * (h[0] - 2.0 * h[1] + h[2]),
            h[3] - h[0] + 3.0 * (h[1] - h[2]),
        ])
    }

    /// Value at `s`.
    #[inline]
    pub fn eval(&self, s: f64) -> f64 {
        let c = &self.0;
        ((c[3] * s + c[2]) * s + c[1]) * s + c[0]
    }

    /// Value at `s` in Estrin's form (see [`Cubic::eval_dd`]).
    #[inline]
    pub fn eval_estrin(&self, s: f64) -> f64 {
        let c = &self.0;
        (c[1] * s + c[0]) + (c[3] * s + c[2]) * (s * s)
    }

    /// Value and first two derivatives at `s`, in Estrin's form: the root loop is a chain of
    /// dependent evaluations, and this shortens the chain of each (Horner: 6 dependent
    /// operations).
    #[inline]
    pub fn eval_dd(&self, s: f64) -> (f64, f64, f64) {
        let c = &self.0;
        let s2 = s * s;
        let f = (c[1] * s + c[0]) + (c[3] * s + c[2]) * s2;
        let d = (2.0 * c[2] * s + c[1]) + 3.0 * c[3] * s2;
        let dd = 2.0 * c[2] + 6.0 * c[3] * s;
        (f, d, dd)
    }
}

/// A root is accepted after a Halley step whose predicted error is below this (`n³` times the
/// derivatives' ratios, `n = |f/f'|` the distance estimate at the step's start; see
/// [`bracketed_root`]). Parameters live in [0, 1] (relative to the piece). The bound does not
/// grow with the ratios: nearly tangent crossings take more steps instead.
const HALLEY_ERROR: f64 = 1e-14;
/// Bracket halvings cap the work even when Halley's steps misbehave.
const MAX_ITERS: u32 = 80;

/// A root of `f` in `[lo, hi]` given the classes (`f >= 0`) of its end values differ; the end
/// values themselves are `f_lo` and `f_hi`. Returns the root and the number of iterations.
/// The bracket is kept by class (`f >= 0` versus `f < 0`), the same predicate the crossing count
/// uses, so the answer always lies where the class changes.
// The stop test multiplies five values of the size of `f`, so it needs them far from the
// under- and overflow limits: `PreparedFigure::new` refuses outlines outside 1e-30..1e30 em.
// A piece whose values are still below ~1e-62 (it lies within that distance of the line
// throughout) may stop at once, anywhere in its bracket: an error below 1e-62 em.
#[inline]
pub(crate) fn bracketed_root(
    f: &Cubic,
    mut lo: f64,
    mut hi: f64,
    f_lo: f64,
    f_hi: f64,
) -> (f64, u32) {
    let lo_above = f_lo >= 0.0;
    // Regula falsi start: exact for a straight stretch.
    let denom = f_lo - f_hi;
    let mut s = if denom != 0.0 {
        lo + (hi - lo) * (f_lo / denom)
    } else {
        0.5 * (lo + hi)
    };
    if !(s > lo && s < hi) {
        s = 0.5 * (lo + hi);
    }
    let mut iters = 0;
    while iters < MAX_ITERS {
        iters += 1;
        let (v, dv, ddv) = f.eval_dd(s);
        if v == 0.0 {
            return (s, iters);
        }
        (lo, hi) = bracket_update((v >= 0.0) == lo_above, s, lo, hi);
        // Halley's step (cubic convergence: one evaluation fewer per root than Newton's).
        let halley = s - 2.0 * v * dv / (2.0 * dv * dv - v * ddv);
        if halley > lo && halley < hi {
            // Stop after this step when its predicted error is below HALLEY_ERROR: Halley's
            // error after a step from distance `n = |f/f'|` is about
            // `|f''²/4f'² − f'''/6f'|·n³` (f''' = 6 c3 for a cubic); bounded by the sum of the
            // two terms' sizes and without a division:
            // `(f''² + 4 |c3| |f'|)·|f|³ <= 4 HALLEY_ERROR |f'|⁵`. Near a double root the
            // first term is large and the test waits; near an inflection the second decides.
            let (av, adv) = (v.abs(), dv.abs());
            let curvature = ddv * ddv + 4.0 * f.0[3].abs() * adv;
            let close = curvature * (av * av * av)
                <= (4.0 * HALLEY_ERROR) * (adv * adv) * (adv * adv) * adv;
            s = halley;
            if close {
                break;
            }
        } else {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                // The bracket is down to adjacent floats.
                return (s, iters);
            }
            s = mid;
        }
    }
    (s, iters)
}

/// The bracket `(lo, hi)` with `s` replacing `lo` (`to_lo`) or `hi`, by bit masks instead of a
/// branch on the data-dependent side: without, 0.33 more mispredicted branches per ray
/// (callgrind, cupertin isotropic 4.77 → 5.11) for 0.5 fewer instructions.
#[inline(always)]
fn bracket_update(to_lo: bool, s: f64, lo: f64, hi: f64) -> (f64, f64) {
    let m = 0u64.wrapping_sub(to_lo as u64);
    let (sb, lb, hb) = (s.to_bits(), lo.to_bits(), hi.to_bits());
    (
        f64::from_bits((sb & m) | (lb & !m)),
        f64::from_bits((hb & m) | (sb & !m)),
    )
}

/// Real roots of `a s² + b s + c`, sorted, numerically stable; a leading coefficient negligible
/// relative to the others is dropped (scale-free).
#[inline]
pub(crate) fn quadratic_roots(a: f64, b: f64, c: f64) -> ([f64; 2], usize) {
    let scale = b.abs().max(c.abs());
    if a == 0.0 || a.abs() <= 1e-15 * scale {
        if b == 0.0 {
            return ([0.0; 2], 0);
        }
        return ([-c / b, 0.0], 1);
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return ([0.0; 2], 0);
    }
    let sq = disc.sqrt();
    let q = -0.5 * (b + if b >= 0.0 { sq } else { -sq });
    if q == 0.0 {
        return ([0.0, 0.0], 1);
    }
    let (r0, r1) = (q / a, c / q);
    if r0 <= r1 {
        ([r0, r1], 2)
    } else {
        ([r1, r0], 2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bracketed_root_finds_simple_root() {
        // (s - 0.3)(s + 2)(s + 3) on [0, 1]
        let f = Cubic([-1.8, 4.5, 4.7, 1.0]);
        let (r, it) = bracketed_root(&f, 0.0, 1.0, f.eval(0.0), f.eval(1.0));
        assert!((r - 0.3).abs() < 1e-15, "{r}");
        assert!(it < 10);
    }

    /// Random cubics on random monotone brackets: the root agrees with bisection to the
    /// last bits (within the evaluation's rounding divided by the slope there), so the early
    /// stop never stops far from the root.
    #[test]
    fn bracketed_root_agrees_with_bisection_on_random_cubics() {
        let mut unit = crate::test_support::uniform(0x9E37_79B9_7F4A_7C15);
        let mut checked = 0;
        while checked < 100_000 {
            let h = [0; 4].map(|_| unit() * 2.0 - 1.0);
            let f = Cubic::from_bernstein(h);
            // A monotone interval of f on [0, 1] with a sign change: between the roots of f'.
            let c = f.0;
            let (r, n) = quadratic_roots(3.0 * c[3], 2.0 * c[2], c[1]);
            let mut cuts = vec![0.0];
            cuts.extend(r[..n].iter().copied().filter(|&t| t > 0.0 && t < 1.0));
            cuts.push(1.0);
            for w in cuts.windows(2) {
                let (lo, hi) = (w[0], w[1]);
                let (f_lo, f_hi) = (f.eval(lo), f.eval(hi));
                if (f_lo >= 0.0) == (f_hi >= 0.0) {
                    continue;
                }
                let (root, _) = bracketed_root(&f, lo, hi, f_lo, f_hi);
                // Bisection by the same class predicate, to adjacent floats.
                let (mut a, mut b) = (lo, hi);
                loop {
                    let m = 0.5 * (a + b);
                    if m <= a || m >= b {
                        break;
                    }
                    if (f.eval(m) >= 0.0) == (f_lo >= 0.0) {
                        a = m;
                    } else {
                        b = m;
                    }
                }
                let slope = f.eval_dd(a).1.abs();
                let allowed = 1e-13 + 1e-15 / slope;
                let err = (root - a).abs();
                assert!(err <= allowed, "{h:?} on [{lo}, {hi}]: {root} vs {a}");
                checked += 1;
            }
        }
    }

    #[test]
    fn bracketed_root_near_double_root() {
        // (s - 0.5)² - 1e-12: roots 0.5 ± 1e-6, nearly a double root; bracket the upper one.
        let c = Cubic([0.25 - 1e-12, -1.0, 1.0, 0.0]);
        let (r, _) = bracketed_root(&c, 0.5, 1.0, c.eval(0.5), c.eval(1.0));
        // Conditioning: |f'| = 2e-6 at the root and the evaluation error is ~1e-16.
        assert!((r - (0.5 + 1e-6)).abs() < 1e-9, "{r}");
    }
}
