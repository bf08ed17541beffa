//! `prismtext convert`: a TrueType, OpenType or Type 1 font to a prism font file (.ppf).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use prismtext_convert::{
    convert_with_progress, parse_unicode_ranges, ConvertOptions, Error, Progress, Rename,
    VariationSetting,
};

/// Convert a font (format detected from its bytes) to .ppf.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Source font: .ttf, .otf, .ttc/.otc, .pfa/.t1 or .pfb.
    pub font: PathBuf,
    /// Output .ppf file (written atomically).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Font index in a collection (.ttc/.otc).
    #[arg(long, default_value_t = 0)]
    pub index: u32,
    /// Variation axis value of a variable font, e.g. wght=700 (repeatable).
    #[arg(long = "var", value_name = "AXIS=VALUE")]
    pub var: Vec<String>,
    /// Named instance of a variable font: its style name (e.g. Bold) or 0-based index.
    #[arg(long)]
    pub instance: Option<String>,
    /// AFM file with kerning for a Type 1 font (default: FONT with .afm beside it, if present).
    #[arg(long)]
    pub afm: Option<PathBuf>,
    /// Convert only the glyphs of these characters (added to --unicodes and --glyphs).
    #[arg(long)]
    pub chars: Option<String>,
    /// Convert only these code points: U+0020-007E,U+00A0,...
    #[arg(long)]
    pub unicodes: Option<String>,
    /// Convert only these glyphs, by name: a,b,Aacute
    #[arg(long, value_delimiter = ',')]
    pub glyphs: Vec<String>,
    /// Write glyph OLD under the name NEW, e.g. u1D11E=Clave_sol (repeatable).
    #[arg(long, value_name = "OLD=NEW")]
    pub rename: Vec<String>,
    /// Leave kerning out.
    #[arg(long)]
    pub no_kerning: bool,
    /// Print only errors.
    #[arg(short, long)]
    pub quiet: bool,
}

/// The AFM beside a Type 1 font: same stem, `.afm` or `.AFM`.
fn sibling_afm(font: &Path) -> Option<PathBuf> {
    ["afm", "AFM"]
        .iter()
        .map(|e| font.with_extension(e))
        .find(|p| p.is_file())
}

fn options(args: &Args, bytes: &[u8]) -> anyhow::Result<ConvertOptions> {
    let mut o = ConvertOptions::default();
    o.index = args.index;
    o.instance = args.instance.clone();
    for v in &args.var {
        o.variations.push(v.parse::<VariationSetting>()?);
    }
    for r in &args.rename {
        o.renames.push(r.parse::<Rename>()?);
    }
    if let Some(c) = &args.chars {
        o.selection.chars = c.chars().collect();
    }
    if let Some(u) = &args.unicodes {
        o.selection.unicodes = parse_unicode_ranges(u)?;
    }
    o.selection.glyphs = args.glyphs.iter().map(|g| g.trim().to_string()).collect();
    o.no_kerning = args.no_kerning;
    o.source_name = args
        .font
        .file_name()
        .map(|n| n.to_string_lossy().into_owned());
    let is_type1 = matches!(
        prismtext_convert::detect(bytes),
        Ok(prismtext_convert::SourceFormat::Type1)
    );
    let afm = match &args.afm {
        Some(p) => Some(p.clone()),
        None if is_type1 => sibling_afm(&args.font),
        None => None,
    };
    if let Some(p) = afm {
        o.afm = Some(prismtext_ppf::read_input(&p)?);
        if !args.quiet {
            eprintln!("kerning and metrics from {}", p.display());
        }
    }
    Ok(o)
}

/// Runs the conversion; exit 1 when the input is not a readable font.
pub fn run(args: &Args) -> anyhow::Result<ExitCode> {
    let mut inputs = vec![args.font.as_path()];
    inputs.extend(args.afm.as_deref());
    crate::paths::output_is_not_an_input(&args.output, &inputs)?;
    let bytes = prismtext_ppf::read_input(&args.font)?;
    let opts = options(args, &bytes)?;
    let bar = indicatif::ProgressBar::new(0);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} glyphs")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar.set_message("converting");
    let show = !args.quiet;
    let mut progress = |p: Progress| {
        // Small fonts finish before a bar is worth drawing.
        if show && p.total >= 1000 {
            bar.set_length(p.total as u64);
            bar.set_position(p.done as u64);
        }
    };
    let result = convert_with_progress(&bytes, &opts, &mut progress);
    bar.finish_and_clear();
    let conversion = match result {
        Ok(c) => c,
        Err(e @ (Error::Selection(_) | Error::Variation(_) | Error::IndexOutOfRange { .. })) => {
            eprintln!("error: {}: {e}", args.font.display());
            return Ok(ExitCode::from(2));
        }
        Err(e) => {
            eprintln!("error: {}: {e}", args.font.display());
            return Ok(ExitCode::from(1));
        }
    };
    prismtext_ppf::save_ppf(&conversion.font, &args.output)?;
    let r = &conversion.report;
    if !args.quiet {
        for k in r.skipped.iter().take(20) {
            eprintln!("skipped glyph {} /{}: {}", k.gid, k.name, k.reason);
        }
        if r.skipped.len() > 20 {
            eprintln!("... and {} more skipped", r.skipped.len() - 20);
        }
        for m in &r.missing {
            eprintln!("warning: not in the font: {m}");
        }
        for n in &r.notes {
            eprintln!("note: {n}");
        }
        let c = &r.cleanup;
        if c.zero_length_segments + c.degenerate_contours + c.straight_curves > 0 {
            eprintln!(
                "note: {} straight curve(s) written as lines, {} zero-length segment(s) and {} \
                 single-point contour(s) dropped",
                c.straight_curves, c.zero_length_segments, c.degenerate_contours
            );
        }
        eprintln!(
            "{} -> {}: {}",
            args.font.display(),
            args.output.display(),
            r.summary()
        );
    }
    Ok(ExitCode::SUCCESS)
}
