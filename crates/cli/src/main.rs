//! `prismtext`: convert fonts to prism font files, validate them, and ray trace 3D text.
//!
//! This binary only parses arguments and calls the libraries; each subcommand lives in its own
//! file under `commands/`.

/// `println!` that ends the process quietly when stdout is a closed pipe (`prismtext info | head`)
/// instead of panicking.
macro_rules! outln {
    ($($arg:tt)*) => {
        $crate::write_stdout_line(format_args!($($arg)*))
    };
}

mod commands;
mod fonts;
mod paths;
mod report;
mod trace;

/// Writes one line to stdout; exits with success when the reader has gone away.
fn write_stdout_line(args: std::fmt::Arguments<'_>) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_fmt(args).and_then(|()| out.write_all(b"\n")) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to stdout: {e}");
        std::process::exit(2);
    }
}

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Convert fonts to prism font files (.ppf), validate them, and ray trace 3D text.
#[derive(Parser, Debug)]
#[command(name = "prismtext", version, about, long_about = None, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Validate .ppf fonts and .ppe encodings with compiler-style diagnostics.
    Check(commands::check::Args),
    /// Show a font's metadata and per-glyph statistics.
    Info(commands::info::Args),
    /// Convert a TrueType, OpenType or Type 1 font to .ppf.
    Convert(commands::convert::Args),
    /// Generate a .ppe encoding (ascii, latin1, cp1252, standard, isolatin1, builtin, unicode).
    Encoding(commands::encoding::Args),
    /// Render an RTrace SFF scene to PNG or PPM.
    Render(commands::render::Args),
    /// Render a string as 3D text, no scene file needed.
    Text(commands::text::Args),
    /// Render every glyph of a font in a labelled grid.
    Sheet(commands::sheet::Args),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            // Help and version are successes; usage errors exit 2.
            return if e.use_stderr() {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    let result = match &cli.command {
        Command::Check(a) => commands::check::run(a),
        Command::Info(a) => commands::info::run(a),
        Command::Convert(a) => commands::convert::run(a),
        Command::Encoding(a) => commands::encoding::run(a),
        Command::Render(a) => commands::render::run(a),
        Command::Text(a) => commands::text::run(a),
        Command::Sheet(a) => commands::sheet::run(a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
