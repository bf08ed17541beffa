//! Parse speed of the 13 legacy RTrace fonts (1.2 MB): criterion reports MB/s. Goal: >= 200 MB/s.
//! Also the writer and the validator on the same fonts, for scale.
//!
//! Run: `cargo bench -p prismtext-ppf --bench parse`

use std::path::PathBuf;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use prismtext_ppf::{parse_ppf, write_ppf};

fn legacy_fonts() -> Vec<String> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/rtrace/fonts");
    let Ok(entries) = std::fs::read_dir(&dir) else {
        eprintln!("SKIPPED: {} not found", dir.display());
        return Vec::new();
    };
    let mut paths: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "ppf"))
        .collect();
    paths.sort();
    paths
        .iter()
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect()
}

fn bench(c: &mut Criterion) {
    let fonts = legacy_fonts();
    if fonts.is_empty() {
        return;
    }
    let bytes: usize = fonts.iter().map(String::len).sum();
    let mut g = c.benchmark_group("legacy_fonts");
    g.throughput(Throughput::Bytes(bytes as u64));
    g.bench_function("parse_13_fonts", |b| {
        b.iter(|| {
            for f in &fonts {
                std::hint::black_box(parse_ppf(std::hint::black_box(f)).unwrap());
            }
        })
    });
    // Baseline in the same run: split on white space and parse every numeric token with std,
    // building nothing: the cost floor of a naive reader.
    g.bench_function("baseline_split_and_std_parse", |b| {
        b.iter(|| {
            let mut sum = 0.0f64;
            for f in &fonts {
                for tok in f.split_ascii_whitespace() {
                    if let Ok(v) = tok.parse::<f64>() {
                        sum += v;
                    }
                }
            }
            std::hint::black_box(sum)
        })
    });
    g.bench_function("parse_with_source_map_13_fonts", |b| {
        b.iter(|| {
            for f in &fonts {
                std::hint::black_box(prismtext_ppf::parse::parse_ppf_with_map(f).unwrap());
            }
        })
    });
    let parsed: Vec<_> = fonts.iter().map(|f| parse_ppf(f).unwrap()).collect();
    g.bench_function("write_13_fonts", |b| {
        b.iter(|| {
            for f in &parsed {
                std::hint::black_box(write_ppf(f).unwrap());
            }
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
