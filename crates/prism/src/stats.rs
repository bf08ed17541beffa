//! Counters of the fast path, filled only by the instrumented entry points
//! ([`crate::PrismInstance::intersect_all_with_stats`]); the normal entry points use a no-op sink
//! that compiles away.

/// What the fast path did, summed over the queries it was passed to.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FastStats {
    /// Ray queries.
    pub rays: u64,
    /// Rays rejected before touching the figure (slab, figure box, or the projected ray misses
    /// the figure's box).
    pub rays_rejected_early: u64,
    /// Rays whose projection is a single point (parallel to the extrusion): point-in-figure.
    pub rays_point_projection: u64,
    /// Rays whose winding at the start of the needed stretch came from the grid (certified):
    /// only the stretch itself is searched.
    pub rays_grid_winding: u64,
    /// Rays whose stretch starts too near the outline for the grid but ends where it can
    /// certify the winding: the start's winding is the end's minus the stretch's crossings.
    pub rays_grid_winding_at_end: u64,
    /// Rays where the grid could not certify the winding (start point near the outline or in
    /// a cell without a certified sample, at both ends): the line method decides.
    pub rays_grid_fallback: u64,
    /// Stretch queries answered from the line-space bins.
    pub stretches_by_bins: u64,
    /// Stretch queries answered by the runs (figures without bins, lines through far points).
    pub stretches_by_runs: u64,
    /// Pieces of the looked-up bins examined (up to the first one beyond the stretch).
    pub bin_pieces_listed: u64,
    /// Runs (boxes of up to 4 consecutive pieces, `RUN_LEN`) tested.
    pub runs_visited: u64,
    /// Runs whose box lies on one side of the projected line.
    pub runs_culled_side: u64,
    /// Runs whose box lies entirely past the needed part of the line.
    pub runs_culled_range: u64,
    /// Runs whose box lies entirely before the needed part: net sign from two vertices.
    pub runs_sign_only: u64,
    /// Monotone pieces examined one by one (in runs that straddle the line and the stretch).
    pub pieces_tested: u64,
    /// Pieces rejected because the end points and (cubics) the Bernstein control values all lie
    /// on one side of the line: the convex-hull rejection (for cubics first in its cheap form,
    /// end values beyond the control points' distance from the chord).
    pub pieces_hull_rejected: u64,
    /// Pieces whose crossing lies outside the needed part of the line: counted by sign only or
    /// skipped, without solving.
    pub pieces_range_resolved: u64,
    /// Pieces that needed a root solve.
    pub pieces_solved: u64,
    /// Of those, cubic pieces whose distance polynomial was not monotone (split at its critical
    /// point first).
    pub pieces_split_at_critical: u64,
    /// Roots computed.
    pub roots: u64,
    /// Halley / bisection iterations over all roots.
    pub solver_iterations: u64,
}

impl FastStats {
    /// Adds another set of counters.
    pub fn add(&mut self, o: &FastStats) {
        self.rays += o.rays;
        self.rays_rejected_early += o.rays_rejected_early;
        self.rays_point_projection += o.rays_point_projection;
        self.rays_grid_winding += o.rays_grid_winding;
        self.rays_grid_winding_at_end += o.rays_grid_winding_at_end;
        self.rays_grid_fallback += o.rays_grid_fallback;
        self.stretches_by_bins += o.stretches_by_bins;
        self.stretches_by_runs += o.stretches_by_runs;
        self.bin_pieces_listed += o.bin_pieces_listed;
        self.runs_visited += o.runs_visited;
        self.runs_culled_side += o.runs_culled_side;
        self.runs_culled_range += o.runs_culled_range;
        self.runs_sign_only += o.runs_sign_only;
        self.pieces_tested += o.pieces_tested;
        self.pieces_hull_rejected += o.pieces_hull_rejected;
        self.pieces_range_resolved += o.pieces_range_resolved;
        self.pieces_solved += o.pieces_solved;
        self.pieces_split_at_critical += o.pieces_split_at_critical;
        self.roots += o.roots;
        self.solver_iterations += o.solver_iterations;
    }

    /// Fraction of examined pieces rejected without any root solve (hull test or range).
    pub fn piece_rejection_rate(&self) -> f64 {
        if self.pieces_tested == 0 {
            0.0
        } else {
            (self.pieces_hull_rejected + self.pieces_range_resolved) as f64
                / self.pieces_tested as f64
        }
    }
}

/// Where the fast path reports what it did. `()` ignores everything (the hot path).
pub(crate) trait Sink {
    #[inline(always)]
    fn count(&mut self, _f: impl FnOnce(&mut FastStats)) {}
}

impl Sink for () {}

impl Sink for FastStats {
    #[inline(always)]
    fn count(&mut self, f: impl FnOnce(&mut FastStats)) {
        f(self)
    }
}
