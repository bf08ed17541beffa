//! One module per subcommand: each has `Args` (clap) and `run(&Args) -> anyhow::Result<ExitCode>`.
//! Exit codes: 0 success; 1 the input's content is wrong (a font, encoding or scene that does not
//! parse, convert or build, text that cannot be laid out; with `check --deny-warnings`, warnings
//! too); 2 usage errors, files that cannot be read or written, and whatever `info` cannot read.

pub mod check;
pub mod convert;
pub mod encoding;
pub mod info;
pub mod render;
pub mod sheet;
pub mod text;
