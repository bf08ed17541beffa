//! The in-memory model of a prism font (`.ppf`) and an encoding (`.ppe`).
//!
//! Coordinates are in **em units** of the glyph's own 2D frame: x to the right (advance
//! direction), y up, baseline at y = 0 for converted fonts. Legacy 1992 fonts use a normalised
//! em whose baseline sits near y = 0.083.

use kurbo::{CubicBez, Line, Point};

/// One element of a closed contour, stored the way the paper does: only its *start* point (plus
/// the two control points for a cubic). The element ends where the next element of the same
/// contour starts; the last element ends at the first element's start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Element {
    /// `l x y`: a straight segment starting at `start`.
    Line {
        /// Start point, em units.
        start: Point,
    },
    /// `c x0 y0 x1 y1 x2 y2`: a cubic Bézier starting at `start` with controls `c1`, `c2`.
    Cubic {
        /// Start point (on curve), em units.
        start: Point,
        /// First control point, em units.
        c1: Point,
        /// Second control point, em units.
        c2: Point,
    },
}

impl Element {
    /// The element's start point.
    pub fn start(&self) -> Point {
        match *self {
            Element::Line { start } | Element::Cubic { start, .. } => start,
        }
    }

    /// All points stored for this element (1 for a line, 3 for a cubic).
    pub fn points(&self) -> impl Iterator<Item = Point> {
        let (a, b) = match *self {
            Element::Line { start } => ([start, start, start], 1),
            Element::Cubic { start, c1, c2 } => ([start, c1, c2], 3),
        };
        a.into_iter().take(b)
    }

    /// The record letter used in `.ppf` files (`'l'` or `'c'`).
    pub fn letter(&self) -> char {
        match self {
            Element::Line { .. } => 'l',
            Element::Cubic { .. } => 'c',
        }
    }
}

/// An element resolved to explicit start and end points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Segment {
    /// A straight segment.
    Line(Line),
    /// A cubic Bézier.
    Cubic(CubicBez),
}

impl Segment {
    /// Start point.
    pub fn start(&self) -> Point {
        match self {
            Segment::Line(l) => l.p0,
            Segment::Cubic(c) => c.p0,
        }
    }

    /// End point.
    pub fn end(&self) -> Point {
        match self {
            Segment::Line(l) => l.p1,
            Segment::Cubic(c) => c.p3,
        }
    }

    /// This segment as a kurbo path segment (for kurbo's curve algorithms).
    pub fn to_path_seg(&self) -> kurbo::PathSeg {
        match *self {
            Segment::Line(l) => kurbo::PathSeg::Line(l),
            Segment::Cubic(c) => kurbo::PathSeg::Cubic(c),
        }
    }
}

/// A closed contour: a non-empty list of elements (an empty one is representable but rejected by
/// the parser and the validator).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Contour {
    /// Elements in file order.
    pub elements: Vec<Element>,
}

impl Contour {
    /// Creates a contour from its elements.
    pub fn new(elements: Vec<Element>) -> Self {
        Contour { elements }
    }

    /// Iterates the elements as explicit segments; the last one closes back to the first start.
    pub fn segments(&self) -> impl ExactSizeIterator<Item = Segment> + '_ {
        let n = self.elements.len();
        (0..n).map(move |i| {
            let end = self.elements[(i + 1) % n].start();
            match self.elements[i] {
                Element::Line { start } => Segment::Line(Line::new(start, end)),
                Element::Cubic { start, c1, c2 } => {
                    Segment::Cubic(CubicBez::new(start, c1, c2, end))
                }
            }
        })
    }

    /// The contour as a closed kurbo path.
    pub fn to_bez_path(&self) -> kurbo::BezPath {
        let mut path = kurbo::BezPath::new();
        let mut first = true;
        for seg in self.segments() {
            if first {
                path.move_to(seg.start());
                first = false;
            }
            match seg {
                Segment::Line(l) => path.line_to(l.p1),
                Segment::Cubic(c) => path.curve_to(c.p1, c.p2, c.p3),
            }
        }
        if !first {
            path.close_path();
        }
        path
    }

    /// Exact signed area (positive when counter-clockwise in a y-up frame), em².
    pub fn signed_area(&self) -> f64 {
        use kurbo::ParamCurveArea;
        self.segments()
            .map(|s| match s {
                Segment::Line(l) => l.signed_area(),
                Segment::Cubic(c) => c.signed_area(),
            })
            .sum()
    }

    /// Exact bounding box, Bézier extrema included; `None` for an empty contour.
    pub fn bounding_box(&self) -> Option<kurbo::Rect> {
        use kurbo::Shape;
        if self.elements.is_empty() {
            return None;
        }
        let mut bbox: Option<kurbo::Rect> = None;
        for s in self.segments() {
            let b = s.to_path_seg().bounding_box();
            bbox = Some(bbox.map_or(b, |r| r.union(b)));
        }
        bbox
    }
}

/// How the inside of a figure is decided from its contours.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum FillRule {
    /// Odd crossing count = inside. The original program's rule and the default for files
    /// without a `fill` declaration.
    #[default]
    EvenOdd,
    /// Non-zero winding number = inside (TrueType, CFF and Type 1 fonts mean this).
    NonZero,
}

impl FillRule {
    /// The keyword used in `.ppf` files.
    pub fn keyword(self) -> &'static str {
        match self {
            FillRule::EvenOdd => "evenodd",
            FillRule::NonZero => "nonzero",
        }
    }

    /// Whether a point with this winding number is inside.
    #[inline]
    pub fn is_inside(self, winding: i32) -> bool {
        // One mask instead of a branch (ray queries ask this per crossing): the low bit for
        // even-odd, every bit for non-zero.
        let mask = match self {
            FillRule::EvenOdd => 1,
            FillRule::NonZero => -1,
        };
        winding & mask != 0
    }
}

/// One glyph of a font.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Glyph {
    /// PostScript glyph name (never empty, no white space, no `/`).
    pub name: String,
    /// Closed contours.
    pub contours: Vec<Contour>,
    /// Advance width in em units (extension `advance`); `None` in legacy fonts, where the original
    /// advances by the largest x coordinate.
    pub advance: Option<f64>,
    /// Unicode scalar values this glyph represents (extension `unicode`).
    pub unicodes: Vec<u32>,
}

impl Glyph {
    /// Creates a glyph with contours and no metrics.
    pub fn new(name: impl Into<String>, contours: Vec<Contour>) -> Self {
        Glyph {
            name: name.into(),
            contours,
            ..Default::default()
        }
    }

    /// Exact bounding box of all contours, Bézier extrema included; `None` if there are none.
    pub fn bounding_box(&self) -> Option<kurbo::Rect> {
        self.contours
            .iter()
            .filter_map(Contour::bounding_box)
            .reduce(|a, b| a.union(b))
    }

    /// The advance the original program uses: the largest x coordinate of the outline (Bézier
    /// extrema included), or 0 for an empty glyph. Spacing is added by the layout.
    pub fn legacy_advance(&self) -> f64 {
        self.bounding_box().map_or(0.0, |b| b.x1)
    }

    /// Advance in em units: the declared advance, else [`Glyph::legacy_advance`].
    pub fn effective_advance(&self) -> f64 {
        self.advance.unwrap_or_else(|| self.legacy_advance())
    }

    /// Total number of elements over all contours.
    pub fn element_count(&self) -> usize {
        self.contours.iter().map(|c| c.elements.len()).sum()
    }
}

/// Font-level metadata (extension; all optional).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FontInfo {
    /// Family name, e.g. `DejaVu Sans`.
    pub family: Option<String>,
    /// Style name, e.g. `Bold Oblique`.
    pub style: Option<String>,
    /// Where the outlines came from (source file name, version, license note).
    pub source: Option<String>,
    /// Units per em of the source font (coordinates here are already divided by it).
    pub units_per_em: Option<f64>,
    /// Ascender, em units (positive, above the baseline).
    pub ascender: Option<f64>,
    /// Descender, em units (negative, below the baseline).
    pub descender: Option<f64>,
    /// Line gap, em units.
    pub line_gap: Option<f64>,
    /// Fill rule; even-odd unless declared.
    pub fill_rule: FillRule,
}

impl FontInfo {
    /// Whether nothing differs from a legacy font's defaults (no header needs writing).
    pub fn is_default(&self) -> bool {
        *self == FontInfo::default()
    }
}

/// A kerning pair: when `right` follows `left`, the pen moves by `value` em more (negative =
/// closer).
#[derive(Clone, Debug, PartialEq)]
pub struct KernPair {
    /// Name of the first glyph.
    pub left: String,
    /// Name of the second glyph.
    pub right: String,
    /// Adjustment to the advance, em units.
    pub value: f64,
}

/// A prism font: metadata, glyphs in file order, kerning pairs.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Font {
    /// Font-level metadata.
    pub info: FontInfo,
    /// Glyphs in file order. Names may repeat in legacy files; lookups use the first.
    pub glyphs: Vec<Glyph>,
    /// Pair kerning, in file order.
    pub kerning: Vec<KernPair>,
}

impl Font {
    /// The first glyph with this name, as the original program finds it.
    pub fn glyph(&self, name: &str) -> Option<&Glyph> {
        self.glyphs.iter().find(|g| g.name == name)
    }

    /// Index of the first glyph with this name.
    pub fn glyph_index(&self, name: &str) -> Option<usize> {
        self.glyphs.iter().position(|g| g.name == name)
    }

    /// Kerning adjustment between two glyph names, em units (0 when there is no pair).
    pub fn kerning(&self, left: &str, right: &str) -> f64 {
        self.kerning
            .iter()
            .find(|k| k.left == left && k.right == right)
            .map_or(0.0, |k| k.value)
    }
}

/// One `CODE/NAME` mapping of an encoding.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EncodingEntry {
    /// Character code: a byte for legacy encodings, a Unicode scalar value for Unicode ones.
    pub code: u32,
    /// Glyph name.
    pub name: String,
}

/// A character-code → glyph-name map (`.ppe`), entries in file order.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Encoding {
    /// Entries in file order; codes may repeat in bad files, lookups use the first.
    pub entries: Vec<EncodingEntry>,
}

impl Encoding {
    /// The glyph name for a code (first entry wins).
    pub fn name_for(&self, code: u32) -> Option<&str> {
        self.entries
            .iter()
            .find(|e| e.code == code)
            .map(|e| e.name.as_str())
    }
}
