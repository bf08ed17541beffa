//! Text blocks (object type 7): the commands ORIENTATION, SCALE, SPACING, FONT, ENCODING and AT.
//!
//! As in the original: commands are words in any case, several per line allowed, arguments
//! separated by any white space; the block ends at a line holding only white space (or the end
//! of the text). Settings persist from one text object to the next for the whole scene. Extension:
//! a word starting with `#` comments out the rest of its line.

use super::data::with_data;
use super::Parser;
use crate::cursor::{Cursor, Res};
use crate::error::Error;
use crate::model::*;
use crate::warning::WarningKind;

/// Text settings in force (they persist across text objects).
#[derive(Default)]
pub(crate) struct TextState {
    orientation: Option<TextOrientation>,
    scale: Option<DVec3>,
    spacing: Option<f64>,
    font: Option<String>,
    encoding: Option<String>,
}

/// Reads the text block of a `7 surf refr NAME` record (`-`: inline).
pub(crate) fn text_object(
    p: &mut Parser,
    cur: &mut Cursor<'_>,
    name: &str,
    at: &Location,
) -> Res<ObjectKind> {
    let ((runs, ended_at_line), _data) =
        with_data(p, cur, name, "text commands", at, |p, c, _| block(p, c))?;
    if name == "-" {
        // The original goes straight on with the next object record; we also skip comment
        // lines here, which the original would refuse.
        while cur.peek() == Some('#') {
            cur.skip_rest_of_line();
        }
        p.text_block_end = ended_at_line;
    }
    if runs.is_empty() {
        p.warn(at.clone(), WarningKind::TextWithoutAt);
    }
    Ok(ObjectKind::Text(runs))
}

/// Reads commands up to a white-space-only line; returns the runs and that line's number (`None`
/// when the text ended instead).
fn block(p: &mut Parser, cur: &mut Cursor<'_>) -> Res<(Vec<TextRun>, Option<u32>)> {
    let mut runs = Vec::new();
    loop {
        // The original's get_com: white space before a command; the second newline in it (that
        // is, a line with nothing but white space) ends the block.
        let mut newlines = 0;
        loop {
            match cur.peek() {
                None => return Ok((runs, None)),
                Some('\n') => {
                    let line = cur.line();
                    cur.bump();
                    newlines += 1;
                    if newlines == 2 {
                        return Ok((runs, Some(line)));
                    }
                }
                Some(c) if c.is_whitespace() && c.is_ascii() => {
                    cur.bump();
                }
                Some(_) => break,
            }
        }
        if cur.peek() == Some('#') {
            while !matches!(cur.peek(), None | Some('\n')) {
                cur.bump();
            }
            continue;
        }
        let at = cur.loc();
        let word = cur.word("a text command")?;
        match word.to_ascii_uppercase().as_str() {
            "ORIENTATION" => p.text.orientation = Some(orientation(cur, &at)?),
            "SCALE" => p.text.scale = Some(scale(p, cur, &at)?),
            "SPACING" => p.text.spacing = Some(cur.number("a number for SPACING")?),
            "FONT" => p.text.font = Some(cur.word("a font file name after FONT")?.to_string()),
            "ENCODING" => {
                p.text.encoding = Some(cur.word("an encoding file name after ENCODING")?.into())
            }
            "AT" => {
                let run = at_command(p, cur, at)?;
                runs.push(run);
            }
            _ => {
                return Err(Error::Syntax {
                    location: at,
                    message: format!(
                        "unknown text command '{word}' (expected ORIENTATION, SCALE, SPACING, \
                         FONT, ENCODING or AT)"
                    ),
                })
            }
        }
    }
}

fn orientation(cur: &mut Cursor<'_>, at: &Location) -> Res<TextOrientation> {
    let mut v = [DVec3::ZERO; 3];
    for (slot, what) in v.iter_mut().zip(["advance", "up", "extrusion"]) {
        cur.skip_ws();
        let here = cur.loc();
        *slot = cur.vec3(&format!("the ORIENTATION {what} vector"))?;
        if slot.length() == 0.0 {
            return Err(Error::Syntax {
                location: here,
                message: format!("the ORIENTATION {what} vector is zero"),
            });
        }
    }
    let [a, u, e] = v.map(|x| x.normalize());
    let det = a.dot(u.cross(e));
    if det.is_nan() || det.abs() <= 1e-9 {
        return Err(Error::Syntax {
            location: at.clone(),
            message: "the ORIENTATION vectors are linearly dependent (advance, up and extrusion \
                      must not lie in one plane)"
                .into(),
        });
    }
    Ok(TextOrientation {
        advance: v[0],
        up: v[1],
        extrusion: v[2],
    })
}

fn scale(p: &mut Parser, cur: &mut Cursor<'_>, at: &Location) -> Res<DVec3> {
    let s = cur.vec3("SCALE (x, y and depth)")?;
    if s.x == 0.0 || s.y == 0.0 {
        return Err(Error::Syntax {
            location: at.clone(),
            message: format!(
                "the SCALE x and y factors must not be zero, found {} {} {}",
                s.x, s.y, s.z
            ),
        });
    }
    if s.z == 0.0 {
        p.warn(at.clone(), WarningKind::FlatText);
    }
    Ok(s)
}

fn at_command(p: &mut Parser, cur: &mut Cursor<'_>, at: Location) -> Res<TextRun> {
    let s = &p.text;
    let missing: Vec<&str> = [
        ("ORIENTATION", s.orientation.is_none()),
        ("SCALE", s.scale.is_none()),
        ("SPACING", s.spacing.is_none()),
        ("FONT", s.font.is_none()),
        ("ENCODING", s.encoding.is_none()),
    ]
    .iter()
    .filter(|(_, m)| *m)
    .map(|(n, _)| *n)
    .collect();
    if !missing.is_empty() {
        let list = match missing.as_slice() {
            [one] => one.to_string(),
            [init @ .., last] => format!("{} and {last}", init.join(", ")),
            [] => String::new(),
        };
        return Err(Error::Syntax {
            location: at,
            message: format!(
                "AT needs {list} to be given first (ORIENTATION, SCALE, SPACING, FONT and \
                 ENCODING must all precede the first AT of the scene)"
            ),
        });
    }
    let position = cur.vec3("the AT position")?;
    cur.skip_ws();
    if cur.peek() != Some('"') {
        return Err(cur.expected("'\"' to start the AT string"));
    }
    let string_at = cur.loc();
    cur.bump();
    let (string, items) = string_items(cur, &string_at)?;
    if items.is_empty() {
        p.warn(at.clone(), WarningKind::EmptyString);
    }
    let s = &p.text;
    // Invariant: all settings are Some, checked above.
    let (Some(orientation), Some(scale), Some(spacing), Some(font), Some(encoding)) = (
        s.orientation,
        s.scale,
        s.spacing,
        s.font.clone(),
        s.encoding.clone(),
    ) else {
        return Err(Error::Syntax {
            location: at,
            message: "internal: text settings missing".into(),
        });
    };
    Ok(TextRun {
        orientation,
        scale,
        spacing,
        font,
        encoding,
        position,
        string,
        items,
        location: at,
    })
}

/// Reads the string after its opening quote, up to the closing one (no escapes; the string must
/// end on its line).
fn string_items(cur: &mut Cursor<'_>, start: &Location) -> Res<(String, Vec<TextItem>)> {
    let mut raw = String::new();
    let mut items = Vec::new();
    let unterminated = || Error::Syntax {
        location: start.clone(),
        message: "unterminated AT string: no closing '\"' on this line (there is no escape \
                  for '\"' inside a string)"
            .into(),
    };
    loop {
        match cur.peek() {
            None | Some('\n') => return Err(unterminated()),
            Some('"') => {
                cur.bump();
                break;
            }
            Some('/') => {
                let name_at = cur.loc();
                cur.bump();
                let mut name = String::new();
                loop {
                    match cur.peek() {
                        Some('/') => {
                            cur.bump();
                            break;
                        }
                        None | Some('\n') | Some('"') => {
                            return Err(Error::Syntax {
                                location: name_at,
                                message: format!(
                                    "unterminated glyph name '/{name}': a name in a string is \
                                     written /name/ (the slash itself is /slash/)"
                                ),
                            })
                        }
                        Some(c) => {
                            name.push(c);
                            cur.bump();
                        }
                    }
                }
                if name.is_empty() {
                    return Err(Error::Syntax {
                        location: name_at,
                        message: "empty glyph name '//' (the slash itself is written /slash/)"
                            .into(),
                    });
                }
                raw.push('/');
                raw.push_str(&name);
                raw.push('/');
                items.push(TextItem::Named(name));
            }
            Some(c) => {
                cur.bump();
                raw.push(c);
                items.push(if c == ' ' {
                    TextItem::Space
                } else {
                    TextItem::Char(c as u32)
                });
            }
        }
    }
    Ok((raw, items))
}
