//! One module per subcommand: each has `Args` (clap) and `run(&Args) -> anyhow::Result<ExitCode>`.
//! Exit codes: 0 success, 1 the input has errors (a font, encoding or scene that does not parse or
//! build; warnings with `check --deny-warnings`), 2 usage or I/O errors.

pub mod check;
pub mod convert;
pub mod encoding;
pub mod info;
pub mod render;
pub mod sheet;
pub mod text;
