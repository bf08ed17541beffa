//! The paper's early-rejection sign tests for a cubic with no root in [0, 1].

/// Counters of the paper's sign tests (one "test" = one cubic element against one 2D line).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PaperStats {
    /// Cubic root computations requested (cubic elements tested against a projected ray).
    pub cubics: u64,
    /// Rejected because every coefficient of the normalised cubic is positive.
    pub rejected_all_positive: u64,
    /// Rejected by: f(0), f(1) same sign; f'(0), f'(1) differ; f(0) has the sign of f'(0).
    pub rejected_single_extremum: u64,
    /// Rejected by: f(0), f(1) same sign; f'(0), f'(1) agree; f''(0), f''(1) agree.
    pub rejected_monotone: u64,
    /// Cubics whose leading coefficient is zero (cannot be normalised; solved as lower degree).
    pub not_normalisable: u64,
    /// For comparison only (it does not change what the reference does): cubics the Bernstein
    /// convex-hull test would have rejected (all four control values strictly on one side).
    pub hull_would_reject: u64,
}

impl PaperStats {
    /// Total early rejections.
    pub fn rejected(&self) -> u64 {
        self.rejected_all_positive + self.rejected_single_extremum + self.rejected_monotone
    }

    /// Fraction of cubic tests rejected early (0 when nothing was tested).
    pub fn rejection_rate(&self) -> f64 {
        if self.cubics == 0 {
            0.0
        } else {
            self.rejected() as f64 / self.cubics as f64
        }
    }

    /// Adds another set of counters.
    pub fn add(&mut self, o: &PaperStats) {
        self.cubics += o.cubics;
        self.rejected_all_positive += o.rejected_all_positive;
        self.rejected_single_extremum += o.rejected_single_extremum;
        self.rejected_monotone += o.rejected_monotone;
        self.not_normalisable += o.not_normalisable;
        self.hull_would_reject += o.hull_would_reject;
    }

    /// Fraction of cubic tests the Bernstein convex-hull test would reject.
    pub fn hull_rejection_rate(&self) -> f64 {
        if self.cubics == 0 {
            0.0
        } else {
            self.hull_would_reject as f64 / self.cubics as f64
        }
    }
}

/// Which sign test rejected a cubic.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rejection {
    /// All coefficients positive.
    AllPositive,
    /// One extremum in [0,1], pointing away from zero.
    SingleExtremum,
    /// Monotone on [0,1] without a sign change.
    Monotone,
}

/// The paper's tests on `a t³ + b t² + c t + d`, after normalising to `t³ + B t² + C t + D`.
/// `None` = cannot be rejected (a root in [0, 1] is possible), or not normalisable (`a == 0`).
pub fn paper_reject(a: f64, b: f64, c: f64, d: f64) -> Option<Rejection> {
    if a == 0.0 {
        return None;
    }
    let (bb, cc, dd) = (b / a, c / a, d / a);
    if bb > 0.0 && cc > 0.0 && dd > 0.0 {
        return Some(Rejection::AllPositive);
    }
    let f0 = dd;
    let f1 = 1.0 + bb + cc + dd;
    if f0 * f1 > 0.0 {
        let d0 = cc;
        let d1 = 3.0 + 2.0 * bb + cc;
        if d0 * d1 < 0.0 && f0 * d0 > 0.0 {
            return Some(Rejection::SingleExtremum);
        }
        let s0 = 2.0 * bb;
        let s1 = 6.0 + 2.0 * bb;
        if d0 * d1 > 0.0 && s0 * s1 > 0.0 {
            return Some(Rejection::Monotone);
        }
    }
    None
}
