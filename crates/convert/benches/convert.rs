//! Converting every glyph of DejaVu Sans (about 6,000): goal < 100 ms in release.
//! Skips (visibly) when the font is absent: `apt-get install fonts-dejavu-core`, or point
//! `PRISMTEXT_BENCH_FONT` at another font.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use prismtext_convert::{convert, ConvertOptions};

const DEFAULT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

fn bench(c: &mut Criterion) {
    let path = std::env::var("PRISMTEXT_BENCH_FONT").unwrap_or_else(|_| DEFAULT.into());
    let Ok(bytes) = std::fs::read(&path) else {
        eprintln!("SKIPPED: {path} is absent (install fonts-dejavu-core)");
        return;
    };
    let opts = ConvertOptions::default();
    let first = convert(&bytes, &opts).expect("the bench font converts");
    let glyphs = first.report.written as u64;
    eprintln!("{path}: {}", first.report.summary());
    let mut g = c.benchmark_group("convert");
    g.throughput(Throughput::Elements(glyphs));
    g.sample_size(20);
    g.bench_function("DejaVuSans all glyphs", |b| {
        b.iter(|| convert(black_box(&bytes), &opts).unwrap())
    });
    let mut no_kern = ConvertOptions::default();
    no_kern.no_kerning = true;
    g.bench_function("DejaVuSans all glyphs, no kerning", |b| {
        b.iter(|| convert(black_box(&bytes), &no_kern).unwrap())
    });
    g.bench_function("DejaVuSans all glyphs + write_ppf", |b| {
        b.iter(|| {
            let c = convert(black_box(&bytes), &opts).unwrap();
            prismtext_ppf::write_ppf(&c.font).unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
