//! `prismtext check FILE...`: validate `.ppf` fonts and `.ppe` encodings.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use prismtext_ppf::parse::{parse_ppe_with_map, parse_ppf_with_map};
use prismtext_ppf::validate::{check_encoding, check_font, Diagnostic, Severity};
use prismtext_ppf::Font;

use crate::report::Printer;

/// Validate fonts and encodings: errors exit 1, warnings only with --deny-warnings.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// `.ppf` font and `.ppe` encoding files (the kind is taken from the extension, else sniffed).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Cross-check every encoding's glyph names against this font.
    #[arg(long, value_name = "F.ppf")]
    pub font: Option<PathBuf>,
    /// Print one JSON object per diagnostic (file, line, column, severity, code, kind, glyph,
    /// message) instead of text.
    #[arg(long)]
    pub json: bool,
    /// Exit 1 when there are warnings too.
    #[arg(long)]
    pub deny_warnings: bool,
    /// Print diagnostics only, no summary line.
    #[arg(long, short)]
    pub quiet: bool,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Font,
    Encoding,
}

fn kind_of(path: &Path, text: &str) -> Kind {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("ppf") => Kind::Font,
        Some("ppe") => Kind::Encoding,
        // A font starts with '/', an encoding with a code.
        _ if text.trim_start().starts_with('/') => Kind::Font,
        _ => Kind::Encoding,
    }
}

/// Diagnostics for one file: parse errors or validation warnings.
fn diagnose(path: &Path, text: &str, font: Option<&Font>) -> Vec<Diagnostic> {
    match kind_of(path, text) {
        Kind::Font => match parse_ppf_with_map(text) {
            Ok((f, map)) => check_font(&f, &map),
            Err(e) => vec![Diagnostic::from_parse_error(&e)],
        },
        Kind::Encoding => match parse_ppe_with_map(text) {
            Ok((enc, map)) => check_encoding(&enc, &map, font),
            Err(e) => vec![Diagnostic::from_parse_error(&e)],
        },
    }
}

/// Runs the check.
pub fn run(args: &Args) -> anyhow::Result<ExitCode> {
    let font = match &args.font {
        Some(p) => Some(prismtext_ppf::read_ppf(p).map_err(anyhow::Error::from)?),
        None => None,
    };
    let printer = Printer {
        json: args.json,
        color: std::io::stdout().is_terminal() && std::env::var_os("NO_COLOR").is_none(),
    };
    let (mut errors, mut warnings, mut io_failures) = (0usize, 0usize, 0usize);
    for path in &args.files {
        let text = match prismtext_ppf::read_text(path) {
            Ok(t) => t,
            Err(e) => {
                eprintln!("error: {e}");
                io_failures += 1;
                continue;
            }
        };
        let diags = diagnose(path, &text, font.as_ref());
        errors += diags
            .iter()
            .filter(|d| d.severity == Severity::Error)
            .count();
        warnings += diags
            .iter()
            .filter(|d| d.severity == Severity::Warning)
            .count();
        printer.print(path, &text, &diags);
    }
    if !args.quiet && !args.json {
        eprintln!(
            "checked {} file{}: {errors} error{}, {warnings} warning{}{}",
            args.files.len() - io_failures,
            if args.files.len() - io_failures == 1 {
                ""
            } else {
                "s"
            },
            if errors == 1 { "" } else { "s" },
            if warnings == 1 { "" } else { "s" },
            if io_failures > 0 {
                format!("; {io_failures} could not be read")
            } else {
                String::new()
            },
        );
    }
    Ok(if io_failures > 0 {
        ExitCode::from(2)
    } else if errors > 0 || (args.deny_warnings && warnings > 0) {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}
