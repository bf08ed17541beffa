//! Byte-level tokenizer shared by the `.ppf` and `.ppe` readers.
//!
//! Tokens are runs of non-white-space bytes; `#` at the start of a token begins a comment that
//! runs to the end of the line. Token boundaries are ASCII bytes, so every token is a `&str`
//! slice of the source. Line and column are computed only when a diagnostic needs them.

use crate::error::{Location, ParseError, ParseErrorKind};

pub(crate) struct Lexer<'a> {
    pub src: &'a str,
    bytes: &'a [u8],
    pub pos: usize,
}

#[inline]
fn is_space(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\n' | b'\r' | 0x0b | 0x0c)
}

/// The end of the token that continues at `i`: the first white space byte from `i` on (or the
/// end). Eight bytes at a time: white space bytes are all at most b' ', and the first byte
/// below 0x21 of a word is found exactly by the borrow trick (a borrow only carries upward,
/// so no lower byte is flagged falsely); a control byte that is not white space there
/// continues the token, as in [`Lexer::peek`].
#[inline]
fn token_end(bytes: &[u8], mut i: usize) -> usize {
    const ONES: u64 = 0x0101_0101_0101_0101;
    while let Some(chunk) = bytes.get(i..i + 8) {
        let x = u64::from_le_bytes(chunk.try_into().unwrap_or([0; 8]));
        let low = x.wrapping_sub(ONES * 0x21) & !x & (ONES * 0x80);
        if low == 0 {
            i += 8;
            continue;
        }
        let k = i + (low.trailing_zeros() / 8) as usize;
        if is_space(bytes[k]) {
            return k;
        }
        i = k + 1;
    }
    while i < bytes.len() && !is_space(bytes[i]) {
        i += 1;
    }
    i
}

/// A token and its byte offset.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Token<'a> {
    pub text: &'a str,
    pub offset: usize,
}

impl<'a> Lexer<'a> {
    pub fn new(src: &'a str) -> Self {
        Lexer {
            src,
            bytes: src.as_bytes(),
            pos: 0,
        }
    }

    /// Skips white space and comments; returns whether a newline was crossed.
    #[inline]
    pub fn skip_space(&mut self) -> bool {
        let mut newline = false;
        while let Some(&b) = self.bytes.get(self.pos) {
            if b == b'\n' {
                newline = true;
                self.pos += 1;
            } else if is_space(b) {
                self.pos += 1;
            } else if b == b'#' {
                while let Some(&c) = self.bytes.get(self.pos) {
                    if c == b'\n' {
                        break;
                    }
                    self.pos += 1;
                }
            } else {
                break;
            }
        }
        newline
    }

    /// The next token without consuming it (white space is consumed).
    #[inline]
    pub fn peek(&mut self) -> Option<Token<'a>> {
        self.skip_space();
        let start = self.pos;
        let mut end = start;
        while end < self.bytes.len() && !is_space(self.bytes[end]) {
            end += 1;
        }
        (end > start).then(|| Token {
            text: &self.src[start..end],
            offset: start,
        })
    }

    /// Reads a simple decimal number directly at the next token, if it is one (fast path).
    #[inline]
    pub fn fast_number(&mut self) -> Option<f64> {
        self.skip_space();
        let (v, n) = fast_real_prefix(&self.bytes[self.pos..])?;
        self.pos += n;
        Some(v)
    }

    /// Steps over the next token if it starts like a number (a digit, a sign or a point) and
    /// returns true; otherwise consumes only the white space before it and returns false.
    #[inline]
    pub fn skip_numeric_token(&mut self) -> bool {
        self.skip_space();
        if !matches!(
            self.bytes.get(self.pos),
            Some(b'0'..=b'9' | b'-' | b'+' | b'.')
        ) {
            return false;
        }
        self.pos = token_end(self.bytes, self.pos + 1);
        true
    }

    /// Consumes a token just returned by [`Lexer::peek`].
    #[inline]
    pub fn consume(&mut self, t: Token<'a>) {
        self.pos = t.offset + t.text.len();
    }

    /// Consumes and returns the next token.
    #[inline]
    pub fn next(&mut self) -> Option<Token<'a>> {
        let t = self.peek()?;
        self.consume(t);
        Some(t)
    }

    /// Whether a newline (or end of input) comes before the next token. Consumes white space on
    /// the current line only.
    pub fn at_line_end(&mut self) -> bool {
        while let Some(&b) = self.bytes.get(self.pos) {
            if b == b'\n' {
                return true;
            }
            if b == b'#' {
                return true;
            }
            if !is_space(b) {
                return false;
            }
            self.pos += 1;
        }
        true
    }

    /// Reads a double-quoted string with `\\`, `\"` and `\xHH` escapes, starting at the
    /// current position (after white space).
    pub fn string(&mut self, what: &str) -> Result<(String, usize), Box<ParseError>> {
        self.skip_space();
        let start = self.pos;
        if self.bytes.get(start) != Some(&b'"') {
            let found = self.describe_next();
            return Err(self.error_at(
                start,
                1,
                ParseErrorKind::Expected {
                    expected: format!("{what} (a \"quoted string\")"),
                    found,
                },
            ));
        }
        let mut out = String::new();
        let mut i = start + 1;
        loop {
            let Some(&b) = self.bytes.get(i) else {
                return Err(self.error_at(
                    start,
                    1,
                    ParseErrorKind::BadString("missing closing '\"'".into()),
                ));
            };
            match b {
                b'"' => {
                    self.pos = i + 1;
                    return Ok((out, start));
                }
                b'\n' => {
                    return Err(self.error_at(
                        start,
                        i - start,
                        ParseErrorKind::BadString("missing closing '\"' on this line".into()),
                    ))
                }
                b'\\' => {
                    let esc = self.bytes.get(i + 1).copied();
                    match esc {
                        Some(b'\\') => {
                            out.push('\\');
                            i += 2;
                        }
                        Some(b'"') => {
                            out.push('"');
                            i += 2;
                        }
                        Some(b'x') => {
                            let hex = self.src.get(i + 2..i + 4).unwrap_or("");
                            match u8::from_str_radix(hex, 16) {
                                Ok(v) if v < 0x80 && hex.len() == 2 => {
                                    out.push(v as char);
                                    i += 4;
                                }
                                _ => {
                                    return Err(self.error_at(
                                        i,
                                        2,
                                        ParseErrorKind::BadString(
                                            "'\\x' must be followed by two hex digits below 80"
                                                .into(),
                                        ),
                                    ))
                                }
                            }
                        }
                        _ => {
                            return Err(self.error_at(
                                i,
                                2,
                                ParseErrorKind::BadString(
                                    "unknown escape: use \\\\, \\\" or \\xHH".into(),
                                ),
                            ))
                        }
                    }
                }
                _ => {
                    // Copy one UTF-8 character.
                    let ch_len = self.src[i..].chars().next().map_or(1, char::len_utf8);
                    out.push_str(&self.src[i..i + ch_len]);
                    i += ch_len;
                }
            }
        }
    }

    /// Describes the next token for an error message: `'tok'` or `end of file`.
    pub fn describe_next(&mut self) -> String {
        let save = self.pos;
        let d = match self.peek() {
            Some(t) => describe(t.text),
            None => "end of file".to_string(),
        };
        self.pos = save;
        d
    }

    pub fn error_at(&self, offset: usize, len: usize, kind: ParseErrorKind) -> Box<ParseError> {
        Box::new(ParseError {
            file: None,
            location: Location::of_offset(self.src, offset),
            len: len.max(1),
            kind,
        })
    }
}

/// Quotes a token for a message, shortening long ones.
pub(crate) fn describe(text: &str) -> String {
    let mut chars = text.chars();
    let short: String = chars.by_ref().take(24).collect();
    if chars.next().is_some() {
        format!("'{short}...'")
    } else {
        format!("'{short}'")
    }
}

/// Exact powers of ten representable in f64.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// Clinger's fast path: a decimal with at most 15 significant digits... precisely, a mantissa
/// below 2^53 and a power of ten up to 22 are both exact in f64, so one multiplication or
/// division gives the correctly rounded result. `None` sends the caller to the full parser.
#[inline]
fn fast_real(b: &[u8]) -> Option<f64> {
    match fast_real_prefix(b) {
        Some((v, n)) if n == b.len() => Some(v),
        _ => None,
    }
}

/// Like [`fast_real`] on the longest prefix of `b` up to white space; returns the value and the
/// bytes consumed. `None` when the token is not a simple decimal (the caller falls back).
#[inline]
pub(crate) fn fast_real_prefix(b: &[u8]) -> Option<(f64, usize)> {
    let mut i = 0;
    let neg = match b.first() {
        Some(b'-') => {
            i = 1;
            true
        }
        Some(b'+') => {
            i = 1;
            false
        }
        _ => false,
    };
    let mut mant: u64 = 0;
    let int_start = i;
    while let Some(&c) = b.get(i) {
        let d = c.wrapping_sub(b'0');
        if d > 9 {
            break;
        }
        mant = mant.wrapping_mul(10).wrapping_add(u64::from(d));
        i += 1;
    }
    let mut ndigits = i - int_start;
    let mut frac = 0usize;
    if b.get(i) == Some(&b'.') {
        i += 1;
        let frac_start = i;
        while let Some(&c) = b.get(i) {
            let d = c.wrapping_sub(b'0');
            if d > 9 {
                break;
            }
            mant = mant.wrapping_mul(10).wrapping_add(u64::from(d));
            i += 1;
        }
        frac = i - frac_start;
        ndigits += frac;
    }
    // At most 19 digits cannot overflow u64; the mantissa must also be exact in f64.
    if ndigits == 0 || ndigits > 19 || mant > (1u64 << 53) {
        return None;
    }
    let mut exp10 = -(frac as i32);
    if let Some(&(b'e' | b'E')) = b.get(i) {
        i += 1;
        let eneg = match b.get(i) {
            Some(b'-') => {
                i += 1;
                true
            }
            Some(b'+') => {
                i += 1;
                false
            }
            _ => false,
        };
        let start = i;
        let mut e: i32 = 0;
        while let Some(&c) = b.get(i) {
            let d = c.wrapping_sub(b'0');
            if d > 9 || e > 10_000 {
                break;
            }
            e = e * 10 + i32::from(d);
            i += 1;
        }
        if i == start {
            return None;
        }
        exp10 += if eneg { -e } else { e };
    }
    if i != b.len() && !is_space(b[i]) {
        return None;
    }
    let m = mant as f64;
    let v = if mant == 0 {
        0.0
    } else if (0..=22).contains(&exp10) {
        m * POW10[exp10 as usize]
    } else if (-22..0).contains(&exp10) {
        m / POW10[(-exp10) as usize]
    } else {
        return None;
    };
    Some((if neg { -v } else { v }, i))
}

/// Parses a C-`%lf`-style real, rejecting NaN, infinities and hex floats.
#[inline]
pub(crate) fn parse_real(text: &str) -> Result<f64, ParseErrorKind> {
    if let Some(v) = fast_real(text.as_bytes()) {
        return Ok(v);
    }
    let b = text.as_bytes();
    let first = b.first().copied().unwrap_or(b' ');
    // Rust's parser also takes "inf"/"nan"/"infinity"; C does too, we do not.
    if !(first.is_ascii_digit() || matches!(first, b'-' | b'+' | b'.')) {
        return Err(
            if text
                .to_ascii_lowercase()
                .trim_start_matches(['+', '-'])
                .starts_with(['i', 'n'])
            {
                ParseErrorKind::NonFinite(text.to_string())
            } else {
                ParseErrorKind::Expected {
                    expected: "a number".into(),
                    found: describe(text),
                }
            },
        );
    }
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(ParseErrorKind::NonFinite(text.to_string())),
        Err(_) => {
            let lower = text.to_ascii_lowercase();
            let t = lower.trim_start_matches(['+', '-']);
            if t.starts_with("inf") || t.starts_with("nan") {
                Err(ParseErrorKind::NonFinite(text.to_string()))
            } else {
                Err(ParseErrorKind::Expected {
                    expected: "a number".into(),
                    found: describe(text),
                })
            }
        }
    }
}

/// Parses a non-negative C-`%d`-style count.
#[inline]
pub(crate) fn parse_count(text: &str) -> Option<Result<u32, ParseErrorKind>> {
    let t = text.strip_prefix('+').unwrap_or(text);
    if t.is_empty() {
        return None;
    }
    if let Some(rest) = t.strip_prefix('-') {
        if !rest.is_empty() && rest.bytes().all(|b| b.is_ascii_digit()) {
            return Some(Err(ParseErrorKind::BadCount(format!(
                "'{text}' (counts cannot be negative)"
            ))));
        }
        return None;
    }
    if !t.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    match t.parse::<u64>() {
        Ok(v) if v <= i32::MAX as u64 => Some(Ok(v as u32)),
        _ => Some(Err(ParseErrorKind::BadCount(format!(
            "'{text}' (larger than the largest count the original accepts, 2147483647)"
        )))),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn token_end_finds_the_first_white_space_byte() {
        // Every position of every byte value around the word boundaries, against the plain scan.
        for v in 0u8..=255 {
            for at in 0..20 {
                let mut b = vec![b'7'; 24];
                b[at] = v;
                for start in 0..b.len() {
                    let plain = (start..b.len())
                        .find(|&i| super::is_space(b[i]))
                        .unwrap_or(b.len());
                    assert_eq!(super::token_end(&b, start), plain, "byte {v} at {at}");
                }
            }
        }
    }

    use super::*;

    #[test]
    fn fast_path_agrees_with_the_standard_parser() {
        for s in [
            "0",
            "-0",
            ".0791667",
            "-0.0480942",
            "9.740194e-005",
            "1e22",
            "123456789012345",
            "1.5E+3",
            "+.5",
            "5.",
            "0.1",
            "0.3",
            "-1e-22",
            "4503599627370497",
            "1e23",
            "0e5",
        ] {
            let want: f64 = s.parse().unwrap();
            let got = parse_real(s).unwrap();
            assert_eq!(got.to_bits(), want.to_bits(), "{s}");
        }
        for s in ["", ".", "-", "e5", "1e", "1.2.3", "0x10", "1,5"] {
            assert!(parse_real(s).is_err(), "{s}");
        }
    }
}
