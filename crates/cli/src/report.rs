//! Printing diagnostics: compiler-style text with the source line and a caret
//! (annotate-snippets), or one JSON object per line.

use std::path::Path;

use annotate_snippets::{AnnotationKind, Group, Level, Renderer, Snippet};
use prismtext_ppf::validate::{Diagnostic, Severity};
use prismtext_ppf::LineIndex;
use serde::Serialize;

/// A diagnostic resolved to a file position, ready to print.
#[derive(Serialize, Debug)]
pub struct Located<'a> {
    /// File as given on the command line.
    pub file: String,
    /// 1-based line.
    pub line: u32,
    /// 1-based column (characters).
    pub column: u32,
    /// `error` or `warning`.
    pub severity: &'static str,
    /// Stable code.
    pub code: &'static str,
    /// Kebab-case name of the code.
    pub kind: &'static str,
    /// Glyph concerned, if any.
    pub glyph: Option<&'a str>,
    /// The message.
    pub message: &'a str,
}

/// Prints diagnostics for one source text.
pub struct Printer {
    /// JSON lines instead of text.
    pub json: bool,
    /// Colours in text output.
    pub color: bool,
}

impl Printer {
    /// Prints `diags` of the file `path` whose text is `src`, to stdout.
    pub fn print(&self, path: &Path, src: &str, diags: &[Diagnostic]) {
        let index = LineIndex::new(src);
        let file = path.display().to_string();
        let renderer = if self.color {
            Renderer::styled()
        } else {
            Renderer::plain()
        };
        for d in diags {
            let loc = index.location(src, d.offset);
            if self.json {
                let rec = Located {
                    file: file.clone(),
                    line: loc.line,
                    column: loc.column,
                    severity: d.severity.as_str(),
                    code: d.code,
                    kind: d.kind,
                    glyph: d.glyph.as_deref(),
                    message: &d.message,
                };
                outln!("{}", serde_json::to_string(&rec).unwrap_or_default());
                continue;
            }
            outln!(
                "{file}:{}:{}: {}[{}]: {}",
                loc.line,
                loc.column,
                d.severity.as_str(),
                d.code,
                d.message
            );
            let range = index.line_range(src, loc.line);
            let line_text = &src[range.clone()];
            let start = (d.offset.max(range.start) - range.start).min(line_text.len());
            let end = (start + d.len).min(line_text.len()).max(start);
            let level = match d.severity {
                Severity::Error => Level::ERROR,
                Severity::Warning => Level::WARNING,
            };
            let mut ann = AnnotationKind::Primary.span(start..end);
            if let Some(label) = &d.label {
                ann = ann.label(label.as_str());
            }
            let snippet = Snippet::source(line_text)
                .line_start(loc.line as usize)
                .fold(false)
                .annotation(ann);
            let report = &[Group::with_level(level).element(snippet)];
            outln!("{}", renderer.render(report));
            if let Some((offset, what)) = &d.related {
                let r = index.location(src, *offset);
                outln!("{file}:{}:{}: note: {what}", r.line, r.column);
            }
        }
    }
}
