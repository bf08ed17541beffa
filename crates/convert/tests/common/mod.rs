//! Test helpers: an independent geometry of raw font-library paths (no kurbo), and fixtures.
#![allow(dead_code)]

use std::path::PathBuf;

/// A path segment as the font library reports it, font units.
#[derive(Clone, Copy, Debug)]
pub enum Seg {
    Line([f64; 2], [f64; 2]),
    Quad([f64; 2], [f64; 2], [f64; 2]),
    Cubic([f64; 2], [f64; 2], [f64; 2], [f64; 2]),
}

/// Records move/line/quad/curve/close callbacks into closed contours of segments, closing
/// each contour with a straight line to its start as TrueType and PostScript do.
#[derive(Default)]
pub struct Recorder {
    pub contours: Vec<Vec<Seg>>,
    cur: Vec<Seg>,
    start: [f64; 2],
    pen: [f64; 2],
    open: bool,
}

impl Recorder {
    pub fn move_to(&mut self, x: f64, y: f64) {
        self.close();
        self.start = [x, y];
        self.pen = [x, y];
        self.open = true;
    }
    pub fn line_to(&mut self, x: f64, y: f64) {
        self.cur.push(Seg::Line(self.pen, [x, y]));
        self.pen = [x, y];
    }
    pub fn quad_to(&mut self, cx: f64, cy: f64, x: f64, y: f64) {
        self.cur.push(Seg::Quad(self.pen, [cx, cy], [x, y]));
        self.pen = [x, y];
    }
    pub fn curve_to(&mut self, ax: f64, ay: f64, bx: f64, by: f64, x: f64, y: f64) {
        self.cur
            .push(Seg::Cubic(self.pen, [ax, ay], [bx, by], [x, y]));
        self.pen = [x, y];
    }
    pub fn close(&mut self) {
        if !self.open {
            return;
        }
        if self.pen != self.start {
            self.cur.push(Seg::Line(self.pen, self.start));
        }
        let c = std::mem::take(&mut self.cur);
        self.contours.push(c);
        self.open = false;
    }
    pub fn finish(mut self) -> Vec<Vec<Seg>> {
        self.close();
        self.contours
    }
}

impl ttf_parser::OutlineBuilder for Recorder {
    fn move_to(&mut self, x: f32, y: f32) {
        Recorder::move_to(self, x.into(), y.into())
    }
    fn line_to(&mut self, x: f32, y: f32) {
        Recorder::line_to(self, x.into(), y.into())
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        Recorder::quad_to(self, x1.into(), y1.into(), x.into(), y.into())
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        Recorder::curve_to(
            self,
            x1.into(),
            y1.into(),
            x2.into(),
            y2.into(),
            x.into(),
            y.into(),
        )
    }
    fn close(&mut self) {
        Recorder::close(self)
    }
}

impl skrifa::raw::ps::charstring::CommandSink for Recorder {
    fn move_to(&mut self, x: skrifa::raw::types::Fixed, y: skrifa::raw::types::Fixed) {
        Recorder::move_to(self, fx(x), fx(y))
    }
    fn line_to(&mut self, x: skrifa::raw::types::Fixed, y: skrifa::raw::types::Fixed) {
        Recorder::line_to(self, fx(x), fx(y))
    }
    fn curve_to(
        &mut self,
        a: skrifa::raw::types::Fixed,
        b: skrifa::raw::types::Fixed,
        c: skrifa::raw::types::Fixed,
        d: skrifa::raw::types::Fixed,
        e: skrifa::raw::types::Fixed,
        f: skrifa::raw::types::Fixed,
    ) {
        Recorder::curve_to(self, fx(a), fx(b), fx(c), fx(d), fx(e), fx(f))
    }
    fn close(&mut self) {
        Recorder::close(self)
    }
}

fn fx(v: skrifa::raw::types::Fixed) -> f64 {
    f64::from(v.to_bits()) / 65536.0
}

fn lerp(a: [f64; 2], b: [f64; 2], t: f64) -> [f64; 2] {
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
}

impl Seg {
    /// Point and derivative at t, by the Bernstein forms.
    fn eval(&self, t: f64) -> ([f64; 2], [f64; 2]) {
        let u = 1.0 - t;
        match *self {
            Seg::Line(a, b) => (lerp(a, b, t), [b[0] - a[0], b[1] - a[1]]),
            Seg::Quad(a, q, b) => {
                let p = [
                    u * u * a[0] + 2.0 * u * t * q[0] + t * t * b[0],
                    u * u * a[1] + 2.0 * u * t * q[1] + t * t * b[1],
                ];
                let d = [
                    2.0 * (u * (q[0] - a[0]) + t * (b[0] - q[0])),
                    2.0 * (u * (q[1] - a[1]) + t * (b[1] - q[1])),
                ];
                (p, d)
            }
            Seg::Cubic(a, c1, c2, b) => {
                let p = [
                    u * u * u * a[0]
                        + 3.0 * u * u * t * c1[0]
                        + 3.0 * u * t * t * c2[0]
                        + t * t * t * b[0],
                    u * u * u * a[1]
                        + 3.0 * u * u * t * c1[1]
                        + 3.0 * u * t * t * c2[1]
                        + t * t * t * b[1],
                ];
                let d = [
                    3.0 * (u * u * (c1[0] - a[0])
                        + 2.0 * u * t * (c2[0] - c1[0])
                        + t * t * (b[0] - c2[0])),
                    3.0 * (u * u * (c1[1] - a[1])
                        + 2.0 * u * t * (c2[1] - c1[1])
                        + t * t * (b[1] - c2[1])),
                ];
                (p, d)
            }
        }
    }

    /// Exact signed area contribution (1/2) ∫ (x y' - y x') dt. The integrand is a polynomial of
    /// degree <= 5, so 4-point Gauss-Legendre quadrature on [0, 1] is exact.
    pub fn area(&self) -> f64 {
        const X: [f64; 4] = [
            -0.861_136_311_594_052_6,
            -0.339_981_043_584_856_3,
            0.339_981_043_584_856_3,
            0.861_136_311_594_052_6,
        ];
        const W: [f64; 4] = [
            0.347_854_845_137_453_8,
            0.652_145_154_862_546_2,
            0.652_145_154_862_546_2,
            0.347_854_845_137_453_8,
        ];
        let mut s = 0.0;
        for i in 0..4 {
            let t = 0.5 * (X[i] + 1.0);
            let (p, d) = self.eval(t);
            s += 0.5 * W[i] * (p[0] * d[1] - p[1] * d[0]);
        }
        0.5 * s
    }

    /// Exact bounding box: end points plus the points where the derivative vanishes per axis.
    pub fn bbox(&self) -> [f64; 4] {
        let mut ts = vec![0.0, 1.0];
        for axis in 0..2 {
            match *self {
                Seg::Line(..) => {}
                Seg::Quad(a, q, b) => {
                    let den = a[axis] - 2.0 * q[axis] + b[axis];
                    if den != 0.0 {
                        ts.push((a[axis] - q[axis]) / den);
                    }
                }
                Seg::Cubic(a, c1, c2, b) => {
                    // derivative / 3 = A t^2 + B t + C
                    let (p0, p1, p2, p3) = (a[axis], c1[axis], c2[axis], b[axis]);
                    let qa = -p0 + 3.0 * p1 - 3.0 * p2 + p3;
                    let qb = 2.0 * (p0 - 2.0 * p1 + p2);
                    let qc = p1 - p0;
                    if qa == 0.0 {
                        if qb != 0.0 {
                            ts.push(-qc / qb);
                        }
                    } else {
                        let disc = qb * qb - 4.0 * qa * qc;
                        if disc >= 0.0 {
                            let r = disc.sqrt();
                            ts.push((-qb + r) / (2.0 * qa));
                            ts.push((-qb - r) / (2.0 * qa));
                        }
                    }
                }
            }
        }
        let mut bb = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        for t in ts.into_iter().filter(|t| (0.0..=1.0).contains(t)) {
            let (p, _) = self.eval(t);
            bb[0] = bb[0].min(p[0]);
            bb[1] = bb[1].min(p[1]);
            bb[2] = bb[2].max(p[0]);
            bb[3] = bb[3].max(p[1]);
        }
        bb
    }

    fn is_point(&self) -> bool {
        match *self {
            Seg::Line(a, b) => a == b,
            Seg::Quad(a, q, b) => a == q && q == b,
            Seg::Cubic(a, c, d, b) => a == c && c == d && d == b,
        }
    }
}

/// Area and bounding box of a recorded outline, font units. Contours that are a lone point draw
/// nothing and are left out of the box.
pub fn area_and_bbox(contours: &[Vec<Seg>]) -> (f64, Option<[f64; 4]>) {
    let mut area = 0.0;
    let mut bb: Option<[f64; 4]> = None;
    for c in contours {
        area += c.iter().map(Seg::area).sum::<f64>();
        if c.iter().all(Seg::is_point) {
            continue;
        }
        for s in c {
            let b = s.bbox();
            bb = Some(match bb {
                None => b,
                Some(o) => [
                    o[0].min(b[0]),
                    o[1].min(b[1]),
                    o[2].max(b[2]),
                    o[3].max(b[3]),
                ],
            });
        }
    }
    (area, bb)
}

/// A file of the test fonts folder.
pub fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fonts")
        .join(name)
}

pub fn read_fixture(name: &str) -> Vec<u8> {
    std::fs::read(fixture(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}
