//! Readers for `.ppf` fonts and `.ppe` encodings.
//!
//! They accept everything the original program accepts, plus `#` comments, CRLF line ends and the
//! extensions documented in the crate root. Every error carries a location and says what was
//! expected and what was found.

use kurbo::Point;

use crate::error::{ParseError, ParseErrorKind};
use crate::lex::{describe, parse_count, parse_real, Lexer, Token};
use crate::model::{Contour, Element, Encoding, EncodingEntry, FillRule, Font, Glyph, KernPair};
use crate::write::INFO_GLYPH;

/// Byte offsets of the parts of one parsed glyph, for diagnostics.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct GlyphSpans {
    /// Offset of the `/` that starts the glyph.
    pub name: usize,
    /// Length of the `/NAME` token.
    pub name_len: usize,
    /// Per contour: offset of its element count, then the offset of each record's letter.
    pub contours: Vec<ContourSpans>,
}

/// Byte offsets of one contour's parts.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ContourSpans {
    /// Offset of the element count.
    pub count: usize,
    /// Offset of each record's letter (`l` / `c`).
    pub elements: Vec<usize>,
}

/// Where each part of a parsed font came from. Indices follow [`Font::glyphs`].
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FontSourceMap {
    /// One entry per glyph of [`Font::glyphs`].
    pub glyphs: Vec<GlyphSpans>,
    /// Offset of the `/.fontinfo` pseudo-glyph, if present.
    pub info: Option<usize>,
    /// Offset of each kerning pair's right-hand name, following [`Font::kerning`].
    pub kerning: Vec<usize>,
}

/// Where each line of a parsed encoding came from.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct EncodingSourceMap {
    /// One entry per [`Encoding::entries`] item.
    pub entries: Vec<EntrySpans>,
    /// Whether the last line lacks its newline (the original needs one).
    pub missing_final_newline: bool,
    /// Offsets of comment or blank lines (accepted here, not by the original).
    pub extra_lines: Vec<usize>,
}

/// Offsets of one encoding line.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct EntrySpans {
    /// Offset of the code.
    pub code: usize,
    /// Offset of the name (after `/`).
    pub name: usize,
    /// Length of the name as the original reads it (up to the newline, CR and spaces included).
    pub raw_name_len: usize,
    /// Whether the original would keep white space (trailing spaces, tabs or a CR) in the name.
    pub kept_whitespace: bool,
}

trait Spans {
    fn glyph(&mut self, offset: usize, len: usize);
    fn contour(&mut self, offset: usize);
    fn element(&mut self, offset: usize);
    fn info(&mut self, offset: usize);
    fn kern(&mut self, offset: usize);
}

impl Spans for () {
    #[inline]
    fn glyph(&mut self, _: usize, _: usize) {}
    #[inline]
    fn contour(&mut self, _: usize) {}
    #[inline]
    fn element(&mut self, _: usize) {}
    #[inline]
    fn info(&mut self, _: usize) {}
    #[inline]
    fn kern(&mut self, _: usize) {}
}

impl Spans for FontSourceMap {
    fn glyph(&mut self, offset: usize, len: usize) {
        self.glyphs.push(GlyphSpans {
            name: offset,
            name_len: len,
            contours: Vec::new(),
        });
    }
    fn contour(&mut self, offset: usize) {
        if let Some(g) = self.glyphs.last_mut() {
            g.contours.push(ContourSpans {
                count: offset,
                elements: Vec::new(),
            });
        }
    }
    fn element(&mut self, offset: usize) {
        if let Some(c) = self.glyphs.last_mut().and_then(|g| g.contours.last_mut()) {
            c.elements.push(offset);
        }
    }
    fn info(&mut self, offset: usize) {
        self.info = Some(offset);
    }
    fn kern(&mut self, offset: usize) {
        self.kerning.push(offset);
    }
}

/// Parses `.ppf` text.
pub fn parse_ppf(src: &str) -> Result<Font, Box<ParseError>> {
    FontReader::new(src, ()).run()
}

/// Where a glyph's outline is in the source text of a [`FontIndex`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OutlineRef {
    /// Offset of the glyph's contour count.
    pub offset: usize,
    /// The number of contours.
    pub contours: u32,
}

/// A font read without its outlines: every glyph's name, metrics, Unicode values and kerning
/// (in [`FontIndex::font`], whose glyphs have no contours) and where each outline is, to be
/// parsed when needed with [`parse_outline`]. A renderer that uses 60 glyphs of a 2,000-glyph
/// font reads only those outlines in full (the DejaVu Sans file is 3 MB, nearly all of it
/// coordinates). The structure of the whole file is checked as [`parse_ppf`] does; the values
/// of the coordinates are checked only when an outline is parsed.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FontIndex {
    /// The font, glyphs without contours.
    pub font: Font,
    /// Per glyph of `font.glyphs`: where its outline is.
    pub outlines: Vec<OutlineRef>,
}

/// Reads the index of `.ppf` text (see [`FontIndex`]).
pub fn index_ppf(src: &str) -> Result<FontIndex, Box<ParseError>> {
    let mut r = FontReader::new(src, ());
    r.skip_outlines = true;
    let font = r.run_inner()?;
    Ok(FontIndex {
        font,
        outlines: r.outlines,
    })
}

/// Parses the outline of glyph `name` found at `at` in the same text `src` that
/// [`index_ppf`] indexed: its contours exactly as [`parse_ppf`] reads them, with the same
/// errors and locations.
pub fn parse_outline(
    src: &str,
    at: OutlineRef,
    name: &str,
) -> Result<Vec<Contour>, Box<ParseError>> {
    let mut r = FontReader::new(src, ());
    // (An `OutlineRef` from another text must fail, not panic in the lexer.)
    let mismatch = |r: &FontReader<'_, ()>, offset: usize| {
        r.lx.error_at(
            offset,
            1,
            ParseErrorKind::CountMismatch(format!(
                "the outline of glyph '{name}' is not where the index found it ({} contours at \
                 byte {}): the text is not the one indexed",
                at.contours, at.offset
            )),
        )
    };
    if !src.is_char_boundary(at.offset) {
        return Err(mismatch(&r, 0));
    }
    r.lx.pos = at.offset;
    let (n, off) = r.count(|| format!("the number of contours of glyph '{name}'"))?;
    if n != at.contours {
        return Err(mismatch(&r, off));
    }
    Ok(r.outline::<false>(name, n)?.0)
}

/// Parses `.ppf` text and records where every glyph, contour and element came from.
pub fn parse_ppf_with_map(src: &str) -> Result<(Font, FontSourceMap), Box<ParseError>> {
    let mut r = FontReader::new(src, FontSourceMap::default());
    let font = r.run_inner()?;
    Ok((font, r.spans))
}

struct FontReader<'a, S> {
    lx: Lexer<'a>,
    spans: S,
    font: Font,
    info_seen: bool,
    /// Index mode: glyph outlines are stepped over and located in `outlines`.
    skip_outlines: bool,
    outlines: Vec<OutlineRef>,
}

/// Keywords allowed after a glyph's records.
const GLYPH_KEYWORDS: &str = "'advance', 'unicode' or 'kern'";
/// Keywords allowed in the `/.fontinfo` pseudo-glyph.
const INFO_KEYWORDS: &str =
    "'family', 'style', 'source', 'units-per-em', 'ascender', 'descender', 'line-gap' or 'fill'";

impl<'a, S: Spans> FontReader<'a, S> {
    fn new(src: &'a str, spans: S) -> Self {
        FontReader {
            lx: Lexer::new(src),
            spans,
            font: Font::default(),
            info_seen: false,
            skip_outlines: false,
            outlines: Vec::new(),
        }
    }

    fn run(mut self) -> Result<Font, Box<ParseError>> {
        self.run_inner()
    }

    fn expected(&mut self, expected: impl Into<String>) -> Box<ParseError> {
        let save = self.lx.pos;
        let (offset, len, found) = match self.lx.peek() {
            Some(t) => (t.offset, t.text.len(), describe(t.text)),
            // Point just after the last token, not at an empty last line.
            None => (self.lx.src.trim_end().len(), 1, "end of file".to_string()),
        };
        self.lx.pos = save;
        let expected = expected.into();
        let kind = if found == "end of file" {
            ParseErrorKind::Truncated { expected }
        } else {
            ParseErrorKind::Expected { expected, found }
        };
        self.lx.error_at(offset, len, kind)
    }

    fn count(&mut self, what: impl FnOnce() -> String) -> Result<(u32, usize), Box<ParseError>> {
        let save = self.lx.pos;
        let Some(t) = self.lx.next() else {
            return Err(self.expected(what()));
        };
        match parse_count(t.text) {
            Some(Ok(n)) => Ok((n, t.offset)),
            Some(Err(kind)) => Err(self.lx.error_at(t.offset, t.text.len(), kind)),
            None => {
                self.lx.pos = save;
                Err(self.expected(what()))
            }
        }
    }

    #[inline]
    fn number(&mut self, what: &str) -> Result<f64, Box<ParseError>> {
        if let Some(v) = self.lx.fast_number() {
            return Ok(v);
        }
        let Some(t) = self.lx.next() else {
            return Err(self.expected(what));
        };
        parse_real(t.text).map_err(|kind| {
            let kind = match kind {
                ParseErrorKind::Expected { found, .. } => ParseErrorKind::Expected {
                    expected: what.to_string(),
                    found,
                },
                k => k,
            };
            self.lx.error_at(t.offset, t.text.len(), kind)
        })
    }

    #[inline]
    fn point(&mut self, what: &str) -> Result<Point, Box<ParseError>> {
        let x = self.number(what)?;
        let y = self.number(what)?;
        Ok(Point::new(x, y))
    }

    fn run_inner(&mut self) -> Result<Font, Box<ParseError>> {
        while let Some(t) = self.lx.peek() {
            if !t.text.starts_with('/') {
                return Err(
                    self.expected(if self.font.glyphs.is_empty() && !self.info_seen {
                        "'/' and a glyph name (a font file starts with its first glyph)"
                    } else {
                        "'/' and the next glyph name"
                    }),
                );
            }
            self.lx.next();
            self.glyph(t)?;
        }
        Ok(std::mem::take(&mut self.font))
    }

    fn glyph(&mut self, t: Token<'a>) -> Result<(), Box<ParseError>> {
        let name = &t.text[1..];
        if name.is_empty() {
            return Err(self.lx.error_at(t.offset, 1, ParseErrorKind::EmptyName));
        }
        let is_info = name == INFO_GLYPH;
        let (n_contours, count_off) =
            self.count(|| format!("the number of contours of glyph '{name}'"))?;
        if is_info {
            if self.info_seen {
                return Err(self.lx.error_at(
                    t.offset,
                    t.text.len(),
                    ParseErrorKind::Duplicate(format!("/{INFO_GLYPH}")),
                ));
            }
            if n_contours != 0 {
                return Err(self.lx.error_at(
                    count_off,
                    1,
                    ParseErrorKind::Expected {
                        expected: format!("0 contours for the '/{INFO_GLYPH}' metadata block"),
                        found: format!("'{n_contours}'"),
                    },
                ));
            }
            self.info_seen = true;
            self.spans.info(t.offset);
            return self.info_block();
        }
        self.spans.glyph(t.offset, t.text.len());
        let (contours, last_len) = if self.skip_outlines {
            self.outlines.push(OutlineRef {
                offset: count_off,
                contours: n_contours,
            });
            self.outline::<true>(name, n_contours)?
        } else {
            self.outline::<false>(name, n_contours)?
        };
        let mut glyph = Glyph::new(name, contours);
        self.glyph_extensions(&mut glyph, n_contours, last_len)?;
        self.font.glyphs.push(glyph);
        Ok(())
    }

    /// The contours of glyph `name` after its contour count, and the element count of the
    /// last one. With `SKIP`, the records are checked for their letters and number of values
    /// only (each value must start like a number) and no contour is kept: the outline is read
    /// on demand later ([`parse_outline`]).
    fn outline<const SKIP: bool>(
        &mut self,
        name: &str,
        n_contours: u32,
    ) -> Result<(Vec<Contour>, usize), Box<ParseError>> {
        let mut last_len = 0;
        // Never trust a declared count for allocation: grow as the data arrives.
        let mut contours = Vec::with_capacity((n_contours as usize).min(8));
        for ci in 0..n_contours {
            let (n_elems, off) = self.count(|| {
                format!(
                    "the number of elements of contour {} of glyph '{name}' (it declares {n_contours} contours)",
                    ci + 1
                )
            })?;
            if n_elems == 0 {
                return Err(self.lx.error_at(
                    off,
                    1,
                    ParseErrorKind::Expected {
                        expected: format!(
                            "a positive number of elements for contour {} of glyph '{name}'",
                            ci + 1
                        ),
                        found: "'0'".into(),
                    },
                ));
            }
            self.spans.contour(off);
            last_len = n_elems as usize;
            let mut elements =
                Vec::with_capacity(if SKIP { 0 } else { (n_elems as usize).min(64) });
            for ei in 0..n_elems {
                let Some(rt) = self.lx.peek() else {
                    return Err(self.expected(format!(
                        "record {} of {n_elems} of contour {} of glyph '{name}'",
                        ei + 1,
                        ci + 1
                    )));
                };
                let e = match rt.text {
                    "l" | "c" if SKIP => {
                        self.lx.consume(rt);
                        let (n, what) = if rt.text == "l" {
                            (2, "a coordinate of an 'l x y' record")
                        } else {
                            (6, "a coordinate of a 'c x0 y0 x1 y1 x2 y2' record")
                        };
                        for _ in 0..n {
                            self.skip_number(what)?;
                        }
                        continue;
                    }
                    "l" => {
                        self.lx.consume(rt);
                        self.spans.element(rt.offset);
                        Element::Line {
                            start: self.point("a coordinate of an 'l x y' record")?,
                        }
                    }
                    "c" => {
                        self.lx.consume(rt);
                        self.spans.element(rt.offset);
                        let what = "a coordinate of a 'c x0 y0 x1 y1 x2 y2' record";
                        Element::Cubic {
                            start: self.point(what)?,
                            c1: self.point(what)?,
                            c2: self.point(what)?,
                        }
                    }
                    other if other.starts_with('/') || parse_count(other).is_some() => {
                        return Err(self.lx.error_at(
                            rt.offset,
                            rt.text.len(),
                            ParseErrorKind::CountMismatch(format!(
                                "contour {} of glyph '{name}' declares {} but has only {ei}: expected record {} ('l' or 'c'), found {}",
                                ci + 1,
                                plural(n_elems as usize, "element"),
                                ei + 1,
                                describe(other)
                            )),
                        ));
                    }
                    other => {
                        return Err(self.lx.error_at(
                            rt.offset,
                            rt.text.len(),
                            ParseErrorKind::UnknownRecord(
                                describe(other).trim_matches('\'').to_string(),
                            ),
                        ))
                    }
                };
                elements.push(e);
            }
            if !SKIP {
                contours.push(Contour::new(elements));
            }
        }
        Ok((contours, last_len))
    }

    /// Steps over a value that starts like a number (the outline is read in full later).
    #[inline]
    fn skip_number(&mut self, what: &str) -> Result<(), Box<ParseError>> {
        if self.lx.skip_numeric_token() {
            Ok(())
        } else {
            Err(self.expected(what))
        }
    }

    /// The keywords after a glyph's records (`n_contours` and `last_len`, the element count of
    /// its last contour, for messages).
    fn glyph_extensions(
        &mut self,
        glyph: &mut Glyph,
        n_contours: u32,
        last_len: usize,
    ) -> Result<(), Box<ParseError>> {
        loop {
            let Some(t) = self.lx.peek() else {
                return Ok(());
            };
            match t.text {
                _ if t.text.starts_with('/') => return Ok(()),
                "advance" => {
                    self.lx.next();
                    if glyph.advance.is_some() {
                        return Err(self.lx.error_at(
                            t.offset,
                            t.text.len(),
                            ParseErrorKind::Duplicate("advance".into()),
                        ));
                    }
                    glyph.advance = Some(self.number("the advance width after 'advance'")?);
                }
                "unicode" => {
                    self.lx.next();
                    loop {
                        if self.lx.at_line_end() {
                            break;
                        }
                        let Some(u) = self.lx.next() else { break };
                        let cp = u
                            .text
                            .strip_prefix("U+")
                            .and_then(|h| (h.len() >= 4 && h.len() <= 6).then_some(h))
                            .and_then(|h| u32::from_str_radix(h, 16).ok())
                            .filter(|&v| char::from_u32(v).is_some());
                        match cp {
                            Some(v) => glyph.unicodes.push(v),
                            None => {
                                return Err(self.lx.error_at(
                                    u.offset,
                                    u.text.len(),
                                    ParseErrorKind::Expected {
                                        expected: "a Unicode scalar value such as 'U+0041'".into(),
                                        found: describe(u.text),
                                    },
                                ))
                            }
                        }
                    }
                    if glyph.unicodes.is_empty() {
                        return Err(self.expected("at least one 'U+XXXX' after 'unicode'"));
                    }
                }
                "kern" => {
                    self.lx.next();
                    // Kerning belongs to the first glyph of a name (the one lookups find).
                    let first_of_name = !self.font.glyphs.iter().any(|g| g.name == glyph.name);
                    let mut any = false;
                    while !self.lx.at_line_end() {
                        let Some(r) = self.lx.next() else { break };
                        if r.text.starts_with('/') {
                            return Err(self.lx.error_at(
                                r.offset,
                                r.text.len(),
                                ParseErrorKind::Expected {
                                    expected: "a right-hand glyph name after 'kern'".into(),
                                    found: describe(r.text),
                                },
                            ));
                        }
                        let value = self.number(&format!("the kerning value for '{}'", r.text))?;
                        if first_of_name {
                            self.spans.kern(r.offset);
                            self.font.kerning.push(KernPair {
                                left: glyph.name.clone(),
                                right: r.text.to_string(),
                                value,
                            });
                        }
                        any = true;
                    }
                    if !any {
                        return Err(self.expected("'NAME VALUE' pairs after 'kern'"));
                    }
                }
                "l" | "c" => {
                    return Err(self.lx.error_at(
                        t.offset,
                        t.text.len(),
                        ParseErrorKind::CountMismatch(format!(
                            "glyph '{}' declares {} and its last contour {}, but another record follows: expected '/' and the next glyph name, found '{}'",
                            glyph.name,
                            plural(n_contours as usize, "contour"),
                            plural(last_len, "element"),
                            t.text
                        )),
                    ));
                }
                _ => {
                    return Err(self.expected(format!(
                        "'/' and the next glyph name, or an extension keyword ({GLYPH_KEYWORDS}) after the records of glyph '{}'",
                        glyph.name
                    )))
                }
            }
        }
    }

    fn info_block(&mut self) -> Result<(), Box<ParseError>> {
        loop {
            let Some(t) = self.lx.peek() else {
                return Ok(());
            };
            if t.text.starts_with('/') {
                return Ok(());
            }
            self.lx.next();
            let info = &mut self.font.info;
            let dup = |lx: &Lexer<'_>| {
                lx.error_at(
                    t.offset,
                    t.text.len(),
                    ParseErrorKind::Duplicate(t.text.to_string()),
                )
            };
            match t.text {
                "family" | "style" | "source" => {
                    let (s, _) = self.lx.string(&format!("the {}", t.text))?;
                    let info = &mut self.font.info;
                    let slot = match t.text {
                        "family" => &mut info.family,
                        "style" => &mut info.style,
                        _ => &mut info.source,
                    };
                    if slot.is_some() {
                        return Err(dup(&self.lx));
                    }
                    *slot = Some(s);
                }
                "units-per-em" | "ascender" | "descender" | "line-gap" => {
                    let taken = match t.text {
                        "units-per-em" => info.units_per_em.is_some(),
                        "ascender" => info.ascender.is_some(),
                        "descender" => info.descender.is_some(),
                        _ => info.line_gap.is_some(),
                    };
                    if taken {
                        return Err(dup(&self.lx));
                    }
                    let v = self.number(&format!("a number after '{}'", t.text))?;
                    let info = &mut self.font.info;
                    *match t.text {
                        "units-per-em" => &mut info.units_per_em,
                        "ascender" => &mut info.ascender,
                        "descender" => &mut info.descender,
                        _ => &mut info.line_gap,
                    } = Some(v);
                }
                "fill" => {
                    let Some(v) = self.lx.next() else {
                        return Err(self.expected("'evenodd' or 'nonzero' after 'fill'"));
                    };
                    self.font.info.fill_rule = match v.text {
                        "evenodd" => FillRule::EvenOdd,
                        "nonzero" => FillRule::NonZero,
                        other => {
                            return Err(self.lx.error_at(
                                v.offset,
                                v.text.len(),
                                ParseErrorKind::Expected {
                                    expected: "'evenodd' or 'nonzero' after 'fill'".into(),
                                    found: describe(other),
                                },
                            ))
                        }
                    };
                }
                other => {
                    return Err(self.lx.error_at(
                        t.offset,
                        t.text.len(),
                        ParseErrorKind::Expected {
                            expected: format!(
                                "a metadata keyword ({INFO_KEYWORDS}) in '/{INFO_GLYPH}'"
                            ),
                            found: describe(other),
                        },
                    ))
                }
            }
        }
    }
}

/// Parses `.ppe` text.
pub fn parse_ppe(src: &str) -> Result<Encoding, Box<ParseError>> {
    parse_ppe_with_map(src).map(|(e, _)| e)
}

/// Parses `.ppe` text and records where every entry came from and what the original would read
/// differently.
pub fn parse_ppe_with_map(src: &str) -> Result<(Encoding, EncodingSourceMap), Box<ParseError>> {
    let lx = Lexer::new(src);
    let mut enc = Encoding::default();
    let mut map = EncodingSourceMap::default();
    let mut offset = 0usize;
    for raw_line in src.split_inclusive('\n') {
        let line_off = offset;
        offset += raw_line.len();
        let has_newline = raw_line.ends_with('\n');
        let line = raw_line.strip_suffix('\n').unwrap_or(raw_line);
        let trimmed_start = line.trim_start();
        let lead = line.len() - trimmed_start.len();
        if trimmed_start.trim_end().is_empty() || trimmed_start.starts_with('#') {
            map.extra_lines.push(line_off);
            continue;
        }
        let code_off = line_off + lead;
        let Some(slash) = trimmed_start.find('/') else {
            return Err(lx.error_at(
                code_off,
                trimmed_start.trim_end().len(),
                ParseErrorKind::Expected {
                    expected: "'CODE/NAME' (a decimal code, '/', a glyph name)".into(),
                    found: describe(trimmed_start.trim_end()),
                },
            ));
        };
        let code_text = trimmed_start[..slash].trim_end();
        let code = match parse_count(code_text) {
            Some(Ok(c)) if char::from_u32(c).is_some() || c < 256 => c,
            Some(Ok(c)) => {
                return Err(lx.error_at(
                    code_off,
                    code_text.len(),
                    ParseErrorKind::Expected {
                        expected: "a byte or a Unicode scalar value as code".into(),
                        found: format!("'{c}' (a surrogate or beyond U+10FFFF)"),
                    },
                ))
            }
            Some(Err(kind)) => return Err(lx.error_at(code_off, code_text.len().max(1), kind)),
            None => {
                return Err(lx.error_at(
                    code_off,
                    code_text.len().max(1),
                    ParseErrorKind::Expected {
                        expected: "a decimal character code before '/'".into(),
                        found: if code_text.is_empty() {
                            "nothing".into()
                        } else {
                            describe(code_text)
                        },
                    },
                ))
            }
        };
        let raw_name = &trimmed_start[slash + 1..];
        let name_off = code_off + slash + 1;
        let name = raw_name.trim();
        if name.is_empty() {
            return Err(lx.error_at(name_off, 1, ParseErrorKind::EmptyName));
        }
        if let Some(ws) = name.find(char::is_whitespace) {
            return Err(lx.error_at(
                name_off + ws,
                1,
                ParseErrorKind::Expected {
                    expected:
                        "the end of the line after the glyph name (names contain no white space)"
                            .into(),
                    found: describe(name[ws..].trim_start()),
                },
            ));
        }
        let name_lead = raw_name.len() - raw_name.trim_start().len();
        map.entries.push(EntrySpans {
            code: code_off,
            name: name_off + name_lead,
            raw_name_len: raw_name.len(),
            kept_whitespace: raw_name.len() != name.len(),
        });
        if !has_newline {
            map.missing_final_newline = true;
        }
        enc.entries.push(EncodingEntry {
            code,
            name: name.to_string(),
        });
    }
    Ok((enc, map))
}

/// "1 contour", "2 contours".
fn plural(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}
