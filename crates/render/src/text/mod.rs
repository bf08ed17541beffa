//! Text: finding and loading fonts and encodings, preparing each glyph's figure once, and laying
//! strings out into placed glyph prisms with the original's semantics (improved for fonts with
//! metrics).

mod error;
mod fallback;
mod fonts;
mod layout;
mod search;

pub use error::TextError;
pub use fonts::{FontLibrary, LoadedFont};
pub use layout::{layout_run, GlyphPlacement, RunLayout, TextSettings};
pub use search::{data_dirs, SearchPaths};
