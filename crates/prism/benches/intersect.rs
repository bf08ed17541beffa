//! Ray–glyph intersection speed, fast path against the paper's reference method (closed-form
//! cubic roots as the paper had them, not polished), on rays that hit the glyph prism's world box; plus the early-rejection rates of both, bytes per prepared
//! glyph and the instance size.
//!
//! `cargo bench -p prismtext-prism --bench intersect` (the fonts come from `../shared/rtrace/fonts`)
//! The summary (per-glyph medians over whole fonts) is printed first, then criterion runs.

use std::hint::black_box;
use std::sync::Arc;
use std::time::Instant;

use criterion::{Criterion, Throughput};
use prismtext_ppf::{FillRule, Font};
use prismtext_prism::reference::{self, Scratch};
use prismtext_prism::{DVec3, FastStats, Placement, PreparedFigure, PrismInstance, Ray};

const FONTS: [&str; 3] = ["cupertin.ppf", "aardvark.ppf", "avalon.ppf"];
const REPRESENTATIVE: [&str; 4] = ["g", "at", "O", "A"];
const RAYS_PER_GLYPH: usize = 256;

fn font(name: &str) -> Option<Font> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/rtrace/fonts/");
    let text = std::fs::read_to_string(format!("{path}{name}")).ok()?;
    prismtext_ppf::parse_ppf(&text).ok()
}

/// SplitMix64.
struct Rng(u64);
impl Rng {
    fn f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn unit(&mut self) -> DVec3 {
        loop {
            let v = DVec3::new(
                self.f64() * 2.0 - 1.0,
                self.f64() * 2.0 - 1.0,
                self.f64() * 2.0 - 1.0,
            );
            let l = v.length();
            if l > 0.1 && l <= 1.0 {
                return v / l;
            }
        }
    }
}

struct Workload {
    name: String,
    inst: PrismInstance,
    rays: Vec<Ray>,
}

/// A text-like placement: 1 em = 1 world unit, depth 0.25 em, slightly rotated.
fn placement() -> Placement {
    Placement::from_text(
        DVec3::new(0.1, 0.2, 0.3),
        DVec3::new(1.0, 0.05, 0.0),
        DVec3::new(-0.05, 1.0, 0.02),
        DVec3::new(0.0, -0.02, 1.0),
        1.0,
        1.0,
        0.25,
    )
    .expect("placement")
}

/// Ray directions of a workload.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Kind {
    /// Uniform over the sphere.
    Isotropic,
    /// Within 30° of the extrusion axis (either way): text seen from the front or back, the
    /// common case for camera rays.
    Front,
}

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Kind::Isotropic => "isotropic",
            Kind::Front => "front-30deg",
        }
    }
}

/// Rays through random points of the instance's world box, starting outside it (every ray hits
/// the box), directions per `kind`.
fn workload(glyph: &prismtext_ppf::Glyph, seed: u64, kind: Kind) -> Option<Workload> {
    let fig = Arc::new(PreparedFigure::new(glyph, FillRule::EvenOdd).ok()?);
    if fig.is_empty() {
        return None;
    }
    let inst = PrismInstance::new(fig, placement()).ok()?;
    let b = inst.bounds();
    let diag = (b.max - b.min).length();
    let mut rng = Rng(seed);
    let rays = (0..RAYS_PER_GLYPH)
        .map(|_| {
            let target = b.min + (b.max - b.min) * DVec3::new(rng.f64(), rng.f64(), rng.f64());
            let dir = match kind {
                Kind::Isotropic => rng.unit(),
                Kind::Front => {
                    let z = inst.placement().z_axis.normalize();
                    let v = rng.unit();
                    let perp = (v - z * v.dot(z)).normalize_or_zero();
                    let theta = 30f64.to_radians() * rng.f64().sqrt();
                    let sign = if rng.f64() < 0.5 { 1.0 } else { -1.0 };
                    (z * sign * theta.cos() + perp * theta.sin()).normalize()
                }
            };
            Ray::new(target - dir * (2.0 * diag), dir)
        })
        .collect();
    Some(Workload {
        name: glyph.name.clone(),
        inst,
        rays,
    })
}

fn workloads(font: &Font, kind: Kind) -> Vec<Workload> {
    font.glyphs
        .iter()
        .enumerate()
        .filter_map(|(i, g)| workload(g, 1000 + i as u64, kind))
        .collect()
}

fn run_fast(w: &Workload) -> usize {
    let mut n = 0;
    for r in &w.rays {
        n += black_box(w.inst.intersect(black_box(r), 0.0, f64::INFINITY)).is_some() as usize;
    }
    n
}

/// The part of a ray–prism test that no method can skip: the ray mapped to the local frame and
/// cut by the cap planes (the reference does the same). A floor for both implementations.
fn run_floor(w: &Workload) -> usize {
    let mut n = 0;
    for r in &w.rays {
        let l = w.inst.frame().ray(black_box(r));
        let (o, d) = (l.origin, l.dir);
        let (t0, t1) = (-o.z / d.z, (1.0 - o.z) / d.z);
        let (lo, hi) = if t0 < t1 { (t0, t1) } else { (t1, t0) };
        black_box((o.x, o.y, d.x, d.y));
        n += (black_box(lo) < black_box(hi)) as usize;
    }
    n
}

fn run_ref(w: &Workload, s: &mut Scratch) -> usize {
    let mut n = 0;
    for r in &w.rays {
        n += black_box(reference::intersect_with(
            &w.inst,
            black_box(r),
            0.0,
            f64::INFINITY,
            s,
        ))
        .is_some() as usize;
    }
    n
}

/// Best-of-5 nanoseconds per ray of `f` over a batch.
fn ns_per_ray(rays: usize, mut f: impl FnMut() -> usize) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let mut reps = 0;
        let start = Instant::now();
        while reps < 3 || start.elapsed().as_micros() < 500 {
            black_box(f());
            reps += 1;
        }
        let ns = start.elapsed().as_nanos() as f64 / (reps * rays) as f64;
        best = best.min(ns);
    }
    best
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn summary() {
    println!(
        "size_of::<PrismInstance>() = {} bytes",
        std::mem::size_of::<PrismInstance>()
    );
    for (name, kind) in FONTS
        .iter()
        .flat_map(|n| [(*n, Kind::Isotropic), (*n, Kind::Front)])
    {
        let Some(f) = font(name) else {
            println!("SKIPPED: {name} not found");
            continue;
        };
        let mut ws = workloads(&f, kind);
        if let Ok(g) = std::env::var("PRISM_BENCH_GLYPH") {
            ws.retain(|w| w.name == g);
        }
        let bytes: usize = ws.iter().map(|w| w.inst.figure().memory_bytes()).sum();
        let pieces: usize = ws.iter().map(|w| w.inst.figure().piece_count()).sum();
        let elements: usize = f.glyphs.iter().map(|g| g.element_count()).sum();
        let mut fast = Vec::new();
        let mut slow = Vec::new();
        let mut ratios = Vec::new();
        let mut floor = Vec::new();
        let mut scratch = Scratch::paper();
        let timed = std::env::var("PRISM_BENCH_NO_TIMING").is_err();
        for w in ws.iter().filter(|_| timed) {
            let a = ns_per_ray(w.rays.len(), || run_fast(w));
            let b = ns_per_ray(w.rays.len(), || run_ref(w, &mut scratch));
            floor.push(ns_per_ray(w.rays.len(), || run_floor(w)));
            fast.push(a);
            slow.push(b);
            ratios.push(b / a);
            if REPRESENTATIVE.contains(&w.name.as_str()) {
                println!(
                    "  {name} {} /{:<3} fast {a:7.1} ns/ray  reference {b:7.1} ns/ray  x{:.1}  ({} pieces)",
                    kind.name(),
                    w.name,
                    b / a,
                    w.inst.figure().piece_count()
                );
            }
        }
        // Rejection statistics on the same workload (instrumented entry points).
        let mut fs = FastStats::default();
        let mut rs = Scratch::paper();
        let mut out = Vec::new();
        let mut hits = 0usize;
        let mut cap_hits = 0usize;
        for w in &ws {
            for r in &w.rays {
                // The same nearest-hit queries as timed above.
                let h = w.inst.intersect_with_stats(r, 0.0, f64::INFINITY, &mut fs);
                hits += h.is_some() as usize;
                cap_hits += h
                    .is_some_and(|h| !matches!(h.part, prismtext_prism::HitPart::Side { .. }))
                    as usize;
                out.clear();
                reference::intersect_all_with(&w.inst, r, 0.0, f64::INFINITY, &mut out, &mut rs);
            }
        }
        let ps = rs.stats;
        let rays = fs.rays as f64;
        println!(
            "{name} {}: {} glyphs, {} rays/glyph ({:.0}% hit the solid, {:.0}% first on a cap); median fast {:.1} ns/ray, median reference {:.1} ns/ray, median speed-up x{:.1}",
            kind.name(),
            ws.len(),
            RAYS_PER_GLYPH,
            100.0 * hits as f64 / rays,
            100.0 * cap_hits as f64 / rays,
            median(fast),
            median(slow),
            median(ratios)
        );
        println!(
            "  floor (world -> local map and cap slab alone, which both methods do): median {:.1} ns/ray",
            median(floor)
        );
        println!(
            "  memory: {:.0} bytes per prepared glyph (mean); {:.1} elements -> {:.1} monotone pieces per glyph (long cubic ones halved)",
            bytes as f64 / ws.len() as f64,
            elements as f64 / f.glyphs.len() as f64,
            pieces as f64 / ws.len() as f64
        );
        println!(
            "  paper's sign tests: {} cubic tests, rejected {:.1}% (all-positive {:.1}%, single-extremum {:.1}%, monotone {:.1}%); Bernstein hull on the same cubics would reject {:.1}%",
            ps.cubics,
            100.0 * ps.rejection_rate(),
            100.0 * ps.rejected_all_positive as f64 / ps.cubics as f64,
            100.0 * ps.rejected_single_extremum as f64 / ps.cubics as f64,
            100.0 * ps.rejected_monotone as f64 / ps.cubics as f64,
            100.0 * ps.hull_rejection_rate()
        );
        let pt = fs.pieces_tested as f64;
        println!(
            "  fast path per ray: {:.1} runs tested ({:.1} culled by side, {:.1} by range, {:.1} sign-only), {:.1} pieces examined of {:.1}; of examined pieces: hull-rejected {:.1}%, resolved by range without solving {:.1}%, solved {:.1}% ({:.2} roots/ray, {:.1} iterations/root); rays rejected before the runs {:.1}%; winding at the stretch start from the grid {:.1}% of rays (fallback to the line method {:.2}%); stretches from the line-space bins {:.1}% (by the runs {:.2}%), {:.1} pieces of the ray's bin examined per ray",
            fs.runs_visited as f64 / rays,
            fs.runs_culled_side as f64 / rays,
            fs.runs_culled_range as f64 / rays,
            fs.runs_sign_only as f64 / rays,
            pt / rays,
            pieces as f64 / ws.len() as f64,
            100.0 * fs.pieces_hull_rejected as f64 / pt,
            100.0 * fs.pieces_range_resolved as f64 / pt,
            100.0 * fs.pieces_solved as f64 / pt,
            fs.roots as f64 / rays,
            fs.solver_iterations as f64 / fs.roots.max(1) as f64,
            100.0 * fs.rays_rejected_early as f64 / rays,
            100.0 * fs.rays_grid_winding as f64 / rays,
            100.0 * fs.rays_grid_fallback as f64 / rays,
            100.0 * fs.stretches_by_bins as f64 / rays,
            100.0 * fs.stretches_by_runs as f64 / rays,
            fs.bin_pieces_listed as f64 / rays
        );
    }
}

fn benches(c: &mut Criterion) {
    let Some(f) = font(FONTS[0]) else {
        println!("SKIPPED: {} not found", FONTS[0]);
        return;
    };
    for kind in [Kind::Isotropic, Kind::Front] {
        bench_kind(c, &f, kind);
    }
}

fn bench_kind(c: &mut Criterion, f: &Font, kind: Kind) {
    let ws = workloads(f, kind);
    let mut group = c.benchmark_group(format!("intersect/{}/{}", FONTS[0], kind.name()));
    for name in REPRESENTATIVE {
        let Some(w) = ws.iter().find(|w| w.name == name) else {
            continue;
        };
        group.throughput(Throughput::Elements(w.rays.len() as u64));
        group.bench_function(format!("fast/{name}"), |b| b.iter(|| run_fast(w)));
        let mut s = Scratch::paper();
        group.bench_function(format!("reference/{name}"), |b| {
            b.iter(|| run_ref(w, &mut s))
        });
    }
    let total: usize = ws.iter().map(|w| w.rays.len()).sum();
    group.throughput(Throughput::Elements(total as u64));
    group.sample_size(20);
    group.bench_function("fast/all-glyphs", |b| {
        b.iter(|| ws.iter().map(run_fast).sum::<usize>())
    });
    let mut s = Scratch::paper();
    group.bench_function("reference/all-glyphs", |b| {
        b.iter(|| ws.iter().map(|w| run_ref(w, &mut s)).sum::<usize>())
    });
    group.finish();
}

/// `PRISM_BENCH_LOOP=fast|reference`: only loop over one implementation for the first font (or
/// `PRISM_BENCH_FONT`; `PRISM_BENCH_FRONT` for the front workload, `PRISM_BENCH_PASSES=n` for a
/// fixed number of passes, for callgrind, `PRISM_BENCH_GLYPH=name` for one glyph), print the ray
/// count and exit.
/// `PRISM_BENCH_NO_TIMING`: the summary without timings (statistics only).
fn profile_loop(which: &str) {
    let name = std::env::var("PRISM_BENCH_FONT").unwrap_or_else(|_| FONTS[0].to_string());
    let Some(f) = font(&name) else { return };
    let kind = if std::env::var("PRISM_BENCH_FRONT").is_ok() {
        Kind::Front
    } else {
        Kind::Isotropic
    };
    let mut ws = workloads(&f, kind);
    if let Ok(g) = std::env::var("PRISM_BENCH_GLYPH") {
        ws.retain(|w| w.name == g);
    }
    let mut s = Scratch::paper();
    let mut rays = 0usize;
    let passes: Option<u32> = std::env::var("PRISM_BENCH_PASSES")
        .ok()
        .and_then(|v| v.parse().ok());
    let start = Instant::now();
    let mut pass = 0;
    while passes.map_or(start.elapsed().as_secs_f64() < 3.0, |p| pass < p) {
        pass += 1;
        for w in &ws {
            if which == "fast" {
                black_box(run_fast(w));
            } else {
                black_box(run_ref(w, &mut s));
            }
            rays += w.rays.len();
        }
    }
    let ns = start.elapsed().as_nanos() as f64 / rays as f64;
    println!("{which}: {rays} rays, {ns:.1} ns/ray");
}

fn main() {
    if let Ok(which) = std::env::var("PRISM_BENCH_LOOP") {
        profile_loop(&which);
        return;
    }
    summary();
    let mut c = Criterion::default().configure_from_args();
    benches(&mut c);
    c.final_summary();
}
