//! The prepared figure: a glyph outline made ready for fast ray queries, built once per glyph
//! and shared by every instance through `Arc`.

pub(crate) mod bins;
pub(crate) mod grid;
mod piece;
pub(crate) mod query;
mod runs;

use kurbo::{CubicBez, ParamCurve, ParamCurveDeriv, Point, Rect, Vec2};
use prismtext_ppf::{Element, FillRule, Glyph, Segment};

use crate::Error;

/// Smallest outline size (em) accepted by [`PreparedFigure::new`]: the format crate's
/// [`prismtext_ppf::TINY_OUTLINE_EM`], below which its check warns.
pub const MIN_FIGURE_SIZE: f64 = prismtext_ppf::TINY_OUTLINE_EM;
/// Largest absolute outline coordinate (em) accepted by [`PreparedFigure::new`].
pub const MAX_FIGURE_COORDINATE: f64 = prismtext_ppf::HUGE_OUTLINE_EM;

/// A glyph outline prepared for ray queries (em units, the glyph's own 2D frame).
#[derive(Clone, Debug)]
pub struct PreparedFigure {
    fill: FillRule,
    bounds: Rect,
    /// The original elements resolved to segments, per contour (for normals and the reference).
    segments: Vec<Vec<Segment>>,
    /// Monotone pieces in contour order.
    pub(crate) pieces: Vec<piece::Piece>,
    /// Runs of consecutive pieces with their boxes (the acceleration structure).
    pub(crate) runs: Vec<runs::Run>,
    /// Vertex chains of the runs (shared end points of consecutive pieces).
    pub(crate) verts: Vec<Point>,
    /// Box of all pieces (em); meaningless when there are none.
    pub(crate) piece_lo: Point,
    /// See `piece_lo`.
    pub(crate) piece_hi: Point,
    /// Certified winding numbers by cell (`None` for an empty figure).
    pub(crate) grid: Option<grid::Grid>,
    /// Line-space bins for the stretch queries (`None`: the runs serve).
    pub(crate) bins: Option<bins::LineBins>,
    /// [`PreparedFigure::extent_along`] the x and the y axis: an axis-aligned placement (text
    /// laid out upright) gets its instances' boxes from these, not from every element.
    axis_extents: [(f64, f64); 2],
    /// The number of monotone pieces before [`piece::split_large`]: the grid's and the bins'
    /// resolutions follow the outline's complexity, not the halving of its long pieces.
    pub(crate) base_pieces: usize,
}

impl PreparedFigure {
    /// Prepares a glyph's contours under a fill rule. A glyph without contours gives an empty
    /// figure (no surface at all).
    pub fn new(glyph: &Glyph, fill: FillRule) -> Result<Self, Error> {
        if glyph.contours.len() > u32::MAX as usize {
            return Err(Error::FigureTooLarge { what: "contours" });
        }
        let mut segments = Vec::with_capacity(glyph.contours.len());
        for (ci, contour) in glyph.contours.iter().enumerate() {
            if contour.elements.len() > u32::MAX as usize {
                return Err(Error::FigureTooLarge { what: "elements" });
            }
            for (ei, el) in contour.elements.iter().enumerate() {
                let ok = match *el {
                    Element::Line { start } => start.is_finite(),
                    Element::Cubic { start, c1, c2 } => {
                        start.is_finite() && c1.is_finite() && c2.is_finite()
                    }
                };
                if !ok {
                    return Err(Error::NonFiniteFigure {
                        contour: ci as u32,
                        element: ei as u32,
                    });
                }
            }
            if contour.elements.is_empty() {
                segments.push(Vec::new());
                continue;
            }
            segments.push(contour.segments().collect());
        }
        let bounds = glyph.bounding_box().unwrap_or(Rect::ZERO);
        // Tolerances are relative (1e-6 of the size) and compared as squares: keep them normal.
        let size = bounds.width().max(bounds.height());
        let magnitude = bounds
            .x0
            .abs()
            .max(bounds.x1.abs())
            .max(bounds.y0.abs().max(bounds.y1.abs()));
        if (size > 0.0 && size < MIN_FIGURE_SIZE) || magnitude > MAX_FIGURE_COORDINATE {
            return Err(Error::FigureOutOfRange {
                size,
                magnitude,
                min: MIN_FIGURE_SIZE,
                max: MAX_FIGURE_COORDINATE,
            });
        }
        let mut pieces = Vec::new();
        for (ci, contour) in segments.iter().enumerate() {
            for (ei, seg) in contour.iter().enumerate() {
                piece::split_segment(seg, ci as u32, ei as u32, &mut pieces);
            }
        }
        let base_pieces = pieces.len();
        piece::split_large(&mut pieces, piece::SPLIT_DIAG_REL * size);
        if pieces.len() > u32::MAX as usize / 2 {
            return Err(Error::FigureTooLarge { what: "pieces" });
        }
        let (runs, verts) = runs::build(&pieces);
        let piece_lo = Point::new(
            runs.iter().map(|r| r.lo.x).fold(f64::INFINITY, f64::min),
            runs.iter().map(|r| r.lo.y).fold(f64::INFINITY, f64::min),
        );
        let piece_hi = Point::new(
            runs.iter()
                .map(|r| r.hi.x)
                .fold(f64::NEG_INFINITY, f64::max),
            runs.iter()
                .map(|r| r.hi.y)
                .fold(f64::NEG_INFINITY, f64::max),
        );
        let mut fig = PreparedFigure {
            fill,
            bounds,
            segments,
            pieces,
            runs,
            verts,
            piece_lo,
            piece_hi,
            grid: None,
            bins: None,
            axis_extents: [(0.0, 0.0); 2],
            base_pieces,
        };
        fig.axis_extents = [
            fig.extent_over_elements(Vec2::new(1.0, 0.0)),
            fig.extent_over_elements(Vec2::new(0.0, 1.0)),
        ];
        fig.grid = grid::Grid::build(&fig);
        fig.bins = bins::LineBins::build(&fig);
        Ok(fig)
    }

    /// Exact bounding box of the outline (Bézier extrema included), em units; `Rect::ZERO` for an
    /// empty figure.
    pub fn bounds_2d(&self) -> Rect {
        self.bounds
    }

    /// Whether the figure has no element at all (its prism has no surface).
    pub fn is_empty(&self) -> bool {
        self.segments.iter().all(Vec::is_empty)
    }

    /// The fill rule deciding inside from the winding number.
    pub fn fill_rule(&self) -> FillRule {
        self.fill
    }

    /// The original elements as explicit segments, per contour (index = contour, element).
    pub fn segments(&self) -> &[Vec<Segment>] {
        &self.segments
    }

    /// One element as an explicit segment.
    pub fn segment(&self, contour: u32, element: u32) -> Option<Segment> {
        self.segments
            .get(contour as usize)?
            .get(element as usize)
            .copied()
    }

    /// Point-in-figure (em units) under the figure's fill rule.
    pub fn contains_2d(&self, p: Point) -> bool {
        self.fill.is_inside(self.winding_2d(p))
    }

    /// Winding number of the outline around `p` (em units); 0 outside the figure's box. On the
    /// outline itself the answer is one of the two adjacent values, consistently with the ray
    /// queries' half-open rule.
    pub fn winding_2d(&self, p: Point) -> i32 {
        use query::{Line, Reach};
        if !(p.x >= self.bounds.x0
            && p.x <= self.bounds.x1
            && p.y >= self.bounds.y0
            && p.y <= self.bounds.y1)
        {
            return 0;
        }
        // Horizontal line through p; count the pieces on the nearer side of the box.
        let forward = p.x - self.bounds.x0 <= self.bounds.x1 - p.x;
        let mut line = Line {
            o: p,
            e: Vec2::new(if forward { 1.0 } else { -1.0 }, 0.0),
            g_a: 0.0,
            g_b: 0.0,
            shrink: query::Shrink::Off,
        };
        if let Reach::Miss = self.reach(&line) {
            return 0;
        }
        let mut none = NoCrossings;
        self.line_query::<true, _, _>(&mut line, &mut none, &mut ())
    }

    /// Number of monotone pieces the outline was split into (long cubic ones halved).
    pub fn piece_count(&self) -> usize {
        self.pieces.len()
    }

    /// Heap and inline bytes used by this figure.
    pub fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>()
            + self.segments.capacity() * std::mem::size_of::<Vec<Segment>>()
            + self
                .segments
                .iter()
                .map(|s| s.capacity() * std::mem::size_of::<Segment>())
                .sum::<usize>()
            + self.pieces.capacity() * std::mem::size_of::<piece::Piece>()
            + self.runs.capacity() * std::mem::size_of::<runs::Run>()
            + self.verts.capacity() * std::mem::size_of::<Point>()
            + self
                .grid
                .as_ref()
                .map_or(0, |g| g.memory_bytes() - std::mem::size_of::<grid::Grid>())
            + self.bins.as_ref().map_or(0, |b| {
                b.memory_bytes() - std::mem::size_of::<bins::LineBins>()
            })
    }

    /// Exact `(min, max)` of `dir · p` over the outline (em units times |dir|); `(0, 0)` for an
    /// empty figure. Used for tight world boxes of sheared and rotated instances.
    pub fn extent_along(&self, dir: Vec2) -> (f64, f64) {
        // Along an axis: the axis extent scaled (a monotone map commutes with min and max).
        let axis = match (dir.x == 0.0, dir.y == 0.0) {
            (false, true) => Some((dir.x, self.axis_extents[0])),
            (true, false) => Some((dir.y, self.axis_extents[1])),
            // Every point projects to 0.
            (true, true) => return (0.0, 0.0),
            _ => None,
        };
        if let Some((a, (lo, hi))) = axis {
            return if a > 0.0 {
                (a * lo, a * hi)
            } else {
                (a * hi, a * lo)
            };
        }
        self.extent_over_elements(dir)
    }

    /// [`PreparedFigure::extent_along`] from every element.
    fn extent_over_elements(&self, dir: Vec2) -> (f64, f64) {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        let mut add = |p: Point| {
            let v = dir.dot(p.to_vec2());
            lo = lo.min(v);
            hi = hi.max(v);
        };
        for seg in self.segments.iter().flatten() {
            match *seg {
                Segment::Line(l) => {
                    add(l.p0);
                    add(l.p1);
                }
                Segment::Cubic(c) => {
                    add(c.p0);
                    add(c.p3);
                    for s in critical_params(&c, dir) {
                        add(c.eval(s));
                    }
                }
            }
        }
        if lo > hi {
            (0.0, 0.0)
        } else {
            (lo, hi)
        }
    }

    /// Unit-free tangent of an element at a parameter (derivative, with fallbacks where it
    /// vanishes at a degenerate control point).
    pub fn tangent(&self, contour: u32, element: u32, param: f64) -> Vec2 {
        match self.segment(contour, element) {
            None => Vec2::ZERO,
            Some(Segment::Line(l)) => l.p1 - l.p0,
            Some(Segment::Cubic(c)) => {
                let d = c.deriv().eval(param).to_vec2();
                let scale = (c.p1 - c.p0)
                    .hypot()
                    .max((c.p2 - c.p1).hypot())
                    .max((c.p3 - c.p2).hypot());
                if d.hypot() > 1e-9 * scale {
                    return d;
                }
                // A cusp or a control point on its end point: the tangent is along P''.
                let dd = c.deriv().deriv().eval(param).to_vec2();
                if dd.hypot() > 1e-9 * scale {
                    // Direction of travel: P'(s) ≈ P''·(s − s0), so flip after the cusp at s=1.
                    return if param > 0.5 { -dd } else { dd };
                }
                c.p3 - c.p0
            }
        }
    }
}

/// Stable grouping by key (`0..keys`): the start of each key's run (`keys + 1` entries) and the
/// values in key order.
pub(crate) fn group_by_key<T: Copy + Default>(
    keys: usize,
    items: impl Iterator<Item = (usize, T)> + Clone,
) -> (Vec<u32>, Vec<T>) {
    let mut starts = vec![0u32; keys + 1];
    for (k, _) in items.clone() {
        starts[k + 1] += 1;
    }
    for k in 0..keys {
        starts[k + 1] += starts[k];
    }
    let mut out = vec![T::default(); starts[keys] as usize];
    let mut next = starts.clone();
    for (k, v) in items {
        out[next[k] as usize] = v;
        next[k] += 1;
    }
    (starts, out)
}

/// A crossing sink for queries whose stretch is empty (point queries).
struct NoCrossings;

impl query::CrossingSink for NoCrossings {
    #[inline(always)]
    fn push(&mut self, _c: query::Crossing) {}
}

/// Parameters in (0, 1) where `dir · c'(s) = 0`.
fn critical_params(c: &CubicBez, dir: Vec2) -> impl Iterator<Item = f64> {
    let q0 = dir.dot(c.p1 - c.p0);
    let q1 = dir.dot(c.p2 - c.p1);
    let q2 = dir.dot(c.p3 - c.p2);
    // Bernstein quadratic q0 (1-s)² + 2 q1 s(1-s) + q2 s² in power basis.
    let a = q0 - 2.0 * q1 + q2;
    let b = 2.0 * (q1 - q0);
    let (r, n) = crate::solve::quadratic_roots(a, b, q0);
    r.into_iter().take(n).filter(|s| *s > 0.0 && *s < 1.0)
}
