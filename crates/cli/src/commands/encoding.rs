//! `prismtext encoding`: generate a .ppe encoding.

use std::path::PathBuf;
use std::process::ExitCode;

use prismtext_convert::encoding::{generate, EncodingFont, EncodingKind};
use prismtext_convert::ConvertOptions;

/// Generate an encoding: ascii, latin1, cp1252, standard, isolatin1, builtin, unicode.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Encoding name: ascii (33-126 as the original), latin1, cp1252, standard, isolatin1,
    /// builtin (needs --font on a Type 1 or symbol source font), unicode (needs --font).
    pub name: String,
    /// Output .ppe file (written atomically).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Font to fit the encoding to: a .ppf, or a source font (.ttf/.otf/.pfb/...). Codes whose
    /// glyph it lacks are left out and reported.
    #[arg(long)]
    pub font: Option<PathBuf>,
    /// Font index in a collection, when --font is one.
    #[arg(long, default_value_t = 0)]
    pub index: u32,
    /// Print only errors.
    #[arg(short, long)]
    pub quiet: bool,
}

/// Generates the encoding; exit 1 when the font cannot be read or lacks what the kind needs.
pub fn run(args: &Args) -> anyhow::Result<ExitCode> {
    let inputs: Vec<&std::path::Path> = args.font.as_deref().into_iter().collect();
    crate::paths::output_is_not_an_input(&args.output, &inputs)?;
    let kind: EncodingKind = match args.name.parse() {
        Ok(k) => k,
        Err(e) => {
            eprintln!("error: {e}");
            return Ok(ExitCode::from(2));
        }
    };
    let bytes = match &args.font {
        Some(p) => Some(prismtext_ppf::read_input(p)?),
        None => None,
    };
    let mut opts = ConvertOptions::default();
    opts.index = args.index;
    let ppf;
    let font = match &bytes {
        None => None,
        Some(b) if prismtext_convert::detect(b).is_ok() => Some(EncodingFont::Source(b, &opts)),
        Some(b) => {
            let path = args.font.as_deref().unwrap_or_else(|| "".as_ref());
            let text = std::str::from_utf8(b)
                .map_err(|_| anyhow::anyhow!("{}: neither a font nor a .ppf", path.display()))?;
            ppf = match prismtext_ppf::parse_ppf(text) {
                Ok(f) => f,
                Err(e) => {
                    eprintln!(
                        "error: {}: not a font, and not a valid .ppf: {e}",
                        path.display()
                    );
                    return Ok(ExitCode::from(1));
                }
            };
            Some(EncodingFont::Ppf(&ppf))
        }
    };
    let (encoding, report) = match generate(kind, font) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return Ok(ExitCode::from(1));
        }
    };
    prismtext_ppf::save_ppe(&encoding, &args.output)?;
    if !args.quiet {
        if !report.left_out.is_empty() {
            let list: Vec<String> = report
                .left_out
                .iter()
                .map(|(c, n)| format!("{c}/{n}"))
                .collect();
            eprintln!(
                "left out {} code(s) whose glyph the font lacks: {}",
                report.left_out.len(),
                list.join(" ")
            );
        }
        eprintln!(
            "{}: {} encoding, {} entries",
            args.output.display(),
            kind.name(),
            report.entries
        );
    }
    Ok(ExitCode::SUCCESS)
}
