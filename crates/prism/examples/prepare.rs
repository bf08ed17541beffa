//! Preparation cost: builds the prepared figure of every glyph of a font, single-threaded.
//!
//! `cargo run --release -p prismtext-prism --example prepare -- fonts/DejaVuSans.ppf`

use std::time::Instant;

use prismtext_prism::PreparedFigure;

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: prepare FONT.ppf");
        std::process::exit(2);
    };
    let font = match prismtext_ppf::read_ppf(std::path::Path::new(&path)) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("{path}: {e}");
            std::process::exit(1);
        }
    };
    let mut best = f64::INFINITY;
    let (mut figures, mut bytes) = (0, 0);
    for _ in 0..3 {
        let start = Instant::now();
        figures = 0;
        bytes = 0;
        for g in &font.glyphs {
            if let Ok(f) = PreparedFigure::new(g, font.info.fill_rule) {
                figures += 1;
                bytes += f.memory_bytes();
            }
        }
        best = best.min(start.elapsed().as_secs_f64());
    }
    println!(
        "{path}: {figures} figures in {:.3} s (best of 3), {:.1} us per figure, {} bytes per figure",
        best,
        best * 1e6 / figures.max(1) as f64,
        bytes / figures.max(1)
    );
}
