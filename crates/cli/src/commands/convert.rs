//! Placeholder until this subcommand's issue lands; the owner replaces this whole file.

use std::process::ExitCode;

/// Arguments (none yet).
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Refuses to run: this subcommand is not built yet.
pub fn run(_args: &Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("this subcommand is not built yet")
}
