//! A position-tracking reader with the original's primitive operations: C `%lf` numbers and
//! `%s` words that skip any white space (newlines included), `ADVANCE` (rest of line, then `#`
//! lines) and `END_OF_LINE` (is the current line empty?).

use std::path::Path;
use std::sync::Arc;

use crate::error::{Error, Found};
use crate::model::Location;

/// Result alias of the parser.
pub(crate) type Res<T> = Result<T, Error>;

/// Reads one text (a scene or a data file) front to back.
pub(crate) struct Cursor<'a> {
    text: &'a str,
    pos: usize,
    line: u32,
    line_start: usize,
    file: Arc<Path>,
    /// Where the last number read started (a cheap position; converted on demand).
    last_token: Option<SavedPos>,
}

/// C `isspace` for the characters that matter here (ASCII only: the original reads bytes).
fn is_space(c: char) -> bool {
    matches!(c, ' ' | '\t' | '\n' | '\r' | '\x0b' | '\x0c')
}

impl<'a> Cursor<'a> {
    /// A cursor at the start of `text`, reporting positions in `file`.
    pub fn new(text: &'a str, file: Arc<Path>) -> Self {
        Cursor {
            text,
            pos: 0,
            line: 1,
            line_start: 0,
            file,
            last_token: None,
        }
    }

    /// The current position.
    pub fn loc(&self) -> Location {
        let column = self.text[self.line_start..self.pos].chars().count() as u32 + 1;
        Location {
            file: self.file.clone(),
            line: self.line,
            column,
        }
    }

    /// The current line number.
    pub fn line(&self) -> u32 {
        self.line
    }

    /// The next character, if any.
    pub fn peek(&self) -> Option<char> {
        self.text[self.pos..].chars().next()
    }

    /// Consumes one character.
    pub fn bump(&mut self) -> Option<char> {
        let c = self.peek()?;
        self.pos += c.len_utf8();
        if c == '\n' {
            self.line += 1;
            self.line_start = self.pos;
        }
        Some(c)
    }

    /// Skips white space, newlines included (what `fscanf` does before a field).
    pub fn skip_ws(&mut self) {
        while let Some(c) = self.peek() {
            if !is_space(c) {
                break;
            }
            self.bump();
        }
    }

    /// Skips white space on the current line only (spaces, tabs, CR).
    pub fn skip_inline_ws(&mut self) {
        while let Some(c) = self.peek() {
            if c == '\n' || !is_space(c) {
                break;
            }
            self.bump();
        }
    }

    /// The run of non-white-space characters at the current position (after no skipping).
    fn token_here(&self) -> &'a str {
        let rest = &self.text[self.pos..];
        let end = rest.find(is_space).unwrap_or(rest.len());
        &rest[..end]
    }

    /// A syntax error at the current position.
    pub fn error(&self, message: impl Into<String>) -> Error {
        Error::Syntax {
            location: self.loc(),
            message: message.into(),
        }
    }

    /// A syntax error at the next token (after white space), e.g.
    /// `expected 3 numbers for Eye, found 'x'`. When that token is on a later line than the
    /// current position, the error is placed here, at the end of the line where the field was
    /// missing: `found end of line (next: 'Surfaces' on line 12)`.
    pub fn expected(&mut self, what: &str) -> Error {
        let start = self.clone_pos();
        self.skip_inline_ws();
        let eol = self.clone_pos();
        self.skip_ws();
        let tok = self.token_here();
        if self.line != start.line {
            let next = (!tok.is_empty()).then(|| (shorten(tok), self.line));
            let location = self.loc_of(eol);
            self.restore(start);
            return Error::Expected {
                location,
                expected: what.to_string(),
                found: Found::EndOfLine { next },
                notes: Vec::new(),
            };
        }
        Error::Expected {
            location: self.loc(),
            expected: what.to_string(),
            found: if tok.is_empty() {
                Found::EndOfFile
            } else {
                Found::Token(shorten(tok))
            },
            notes: Vec::new(),
        }
    }

    /// Reads a C real (`%lf`): skips white space, then takes the longest numeric prefix. NaN,
    /// infinities and overflowing numbers are refused. `what` completes "expected ...".
    pub fn number(&mut self, what: &str) -> Res<f64> {
        let start = self.clone_pos();
        self.skip_ws();
        let rest = &self.text[self.pos..];
        let len = numeric_prefix_len(rest);
        let parsed: Option<f64> = if len == 0 {
            None
        } else {
            rest[..len].parse().ok()
        };
        let Some(value) = parsed else {
            self.restore(start);
            return Err(self.expected(what));
        };
        if !value.is_finite() {
            return Err(self.error(format!(
                "number out of range for {what}: '{}'",
                &rest[..len]
            )));
        }
        self.last_token = Some(self.clone_pos());
        for _ in 0..len {
            self.bump();
        }
        Ok(value)
    }

    /// Reads a number and returns it with the location of its first character.
    pub fn number_loc(&mut self, what: &str) -> Res<(f64, Location)> {
        let v = self.number(what)?;
        Ok((v, self.last_token_loc()))
    }

    /// Location of the last number read (the current position if none was).
    fn last_token_loc(&self) -> Location {
        match self.last_token {
            Some(p) => self.loc_of(p),
            None => self.loc(),
        }
    }

    /// Reads three numbers; the message names them as a group: "expected 3 numbers for Eye".
    pub fn vec3(&mut self, what: &str) -> Res<glam::DVec3> {
        let msg = format!("3 numbers for {what}");
        let x = self.number(&msg)?;
        let y = self.number(&msg)?;
        let z = self.number(&msg)?;
        Ok(glam::DVec3::new(x, y, z))
    }

    /// Reads a number that the original rounds to an integer (ids, counts, types).
    pub fn integer(&mut self, what: &str) -> Res<i64> {
        let start = self.clone_pos();
        let v = self.number(what)?;
        let r = (v + 0.5).floor();
        if r.abs() > 1e15 {
            self.restore(start);
            return Err(self.error(format!("number too large for {what}: {v}")));
        }
        Ok(r as i64)
    }

    /// Reads an integer (see [`Cursor::integer`]) with the location of its first character.
    pub fn integer_loc(&mut self, what: &str) -> Res<(i64, Location)> {
        let v = self.integer(what)?;
        Ok((v, self.last_token_loc()))
    }

    /// Reads a `%s` word: skips white space (newlines included), then takes non-white-space.
    pub fn word(&mut self, what: &str) -> Res<&'a str> {
        let start = self.clone_pos();
        self.skip_ws();
        let tok = self.token_here();
        if tok.is_empty() {
            self.restore(start);
            return Err(self.expected(what));
        }
        for _ in tok.chars() {
            self.bump();
        }
        Ok(tok)
    }

    /// True when the rest of the current line holds a token.
    pub fn token_on_this_line(&self) -> bool {
        let rest = &self.text[self.pos..];
        let line = &rest[..rest.find('\n').unwrap_or(rest.len())];
        line.chars().any(|c| !is_space(c))
    }

    /// The original's `ADVANCE`: skip the rest of the line and its newline, then every line that
    /// starts with `#`.
    pub fn advance(&mut self) {
        self.skip_rest_of_line();
        while self.peek() == Some('#') {
            self.skip_rest_of_line();
        }
    }

    /// Skips to just after the next newline (or to the end).
    pub fn skip_rest_of_line(&mut self) {
        while let Some(c) = self.bump() {
            if c == '\n' {
                break;
            }
        }
    }

    /// The original's `END_OF_LINE` at the start of a line: the line is empty (`""` or a lone
    /// CR before the newline), or the text has ended. A line of spaces is *not* empty.
    pub fn at_empty_line(&self) -> bool {
        let rest = &self.text[self.pos..];
        rest.is_empty() || rest.starts_with('\n') || rest.starts_with("\r\n") || rest == "\r"
    }

    /// True when the current line (from the current position) holds only white space.
    pub fn line_is_blank(&self) -> bool {
        !self.token_on_this_line()
    }

    /// The rest of the current line, without its line end.
    pub fn rest_of_line(&self) -> &'a str {
        let rest = &self.text[self.pos..];
        let line = &rest[..rest.find('\n').unwrap_or(rest.len())];
        line.strip_suffix('\r').unwrap_or(line)
    }

    /// A saved position, to report errors at a token already read.
    pub fn clone_pos(&self) -> SavedPos {
        SavedPos {
            pos: self.pos,
            line: self.line,
            line_start: self.line_start,
        }
    }

    /// Returns to a saved position.
    pub fn restore(&mut self, p: SavedPos) {
        self.pos = p.pos;
        self.line = p.line;
        self.line_start = p.line_start;
    }

    /// The location of a saved position.
    pub fn loc_of(&self, p: SavedPos) -> Location {
        let column = self.text[p.line_start..p.pos].chars().count() as u32 + 1;
        Location {
            file: self.file.clone(),
            line: p.line,
            column,
        }
    }
}

/// A position saved by [`Cursor::clone_pos`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct SavedPos {
    pos: usize,
    line: u32,
    line_start: usize,
}

/// The first 24 characters of a token, with `…` when it is longer.
fn shorten(tok: &str) -> String {
    let mut shown: String = tok.chars().take(24).collect();
    if tok.chars().count() > 24 {
        shown.push('…');
    }
    shown
}

/// Length in bytes of the longest prefix of `s` that C's `strtod` would read as a decimal real
/// (`[+-]? digits [. digits] [e [+-] digits]`, at least one digit in the mantissa).
fn numeric_prefix_len(s: &str) -> usize {
    let b = s.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let mut digits = 0;
    while i < b.len() && b[i].is_ascii_digit() {
        i += 1;
        digits += 1;
    }
    if i < b.len() && b[i] == b'.' {
        i += 1;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
            digits += 1;
        }
    }
    if digits == 0 {
        return 0;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        let exp_start = j;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        if j > exp_start {
            i = j;
        }
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cur(s: &str) -> Cursor<'_> {
        Cursor::new(s, Path::new("t.sff").into())
    }

    #[test]
    fn c_numbers() {
        for (s, v) in [
            (".0791667", 0.0791667),
            ("-0.0480942", -0.0480942),
            ("9.740194e-005", 9.740194e-5),
            ("09.5", 9.5),
            ("1.", 1.0),
            ("+2", 2.0),
            ("3e", 3.0),
            ("4e+", 4.0),
        ] {
            assert_eq!(cur(s).number("n").unwrap(), v, "{s}");
        }
        assert!(cur("nan").number("n").is_err());
        assert!(cur("inf").number("n").is_err());
        assert!(cur("1e999").number("n").is_err());
        assert!(cur(".").number("n").is_err());
    }

    #[test]
    fn longest_prefix_like_strtod() {
        let mut c = cur("1x 2");
        assert_eq!(c.number("n").unwrap(), 1.0);
        let e = c.number("a number").unwrap_err().to_string();
        assert_eq!(e, "t.sff:1:2: expected a number, found 'x'");
    }

    #[test]
    fn empty_line_rules() {
        assert!(cur("\nx").at_empty_line());
        assert!(cur("\r\nx").at_empty_line());
        assert!(cur("").at_empty_line());
        assert!(!cur("  \nx").at_empty_line());
    }

    #[test]
    fn advance_skips_comment_lines() {
        let mut c = cur("a b\n# c\n#d\ne");
        c.advance();
        assert_eq!(c.peek(), Some('e'));
        assert_eq!(c.loc().line, 4);
    }
}
