//! Textures: `64 TYPE OBJECT MATRIX(16) PARAMS` among the objects, `TYPE OBJECT MATRIX PARAMS`
//! in the Textures section. Parameters per kind follow the original program (8.4.2), which
//! differs from the documents for FBMBUMP (it reads omega too).

use super::objects::matrix;
use super::Parser;
use crate::cursor::{Cursor, Res};
use crate::error::Error;
use crate::files;
use crate::model::*;
use crate::warning::WarningKind;

/// Reads one texture record (the `64` already consumed for inline ones) and attaches it.
pub(crate) fn read_texture(
    p: &mut Parser,
    cur: &mut Cursor<'_>,
    source: TextureSource,
    location: Location,
) -> Res<()> {
    let (ty, ty_at) = cur.integer_loc("a texture type (0-20)")?;
    if !(0..=20).contains(&ty) {
        return Err(Error::Syntax {
            location: ty_at,
            message: format!("unknown texture type {ty} (expected 0-20)"),
        });
    }
    let name = texture_kind_name(ty as u32);
    let inline = source == TextureSource::Inline;
    let (id, id_at) = cur.integer_loc(if inline {
        "an object id for the texture (0 = the last object)"
    } else {
        "an object id for the texture"
    })?;
    let node = p
        .groups
        .resolve(id, inline, &format!("the {name} texture"), &id_at)?;
    let transform = matrix(cur, &format!("{name} texture matrix"))?;
    let kind = params(p, cur, ty as u32, name)?;
    p.end_record(cur, &location, &format!("{name} texture"));
    p.groups.texture(
        node,
        Texture {
            kind,
            transform,
            source,
            location,
        },
    );
    Ok(())
}

fn num(cur: &mut Cursor<'_>, name: &str, what: &str) -> Res<f64> {
    cur.number(&format!("a number for the {name} {what}"))
}

fn params(p: &mut Parser, cur: &mut Cursor<'_>, ty: u32, name: &str) -> Res<TextureKind> {
    Ok(match ty {
        0 => TextureKind::Null,
        1 => TextureKind::Checker {
            surface: surface(p, cur, name)?,
        },
        2 => TextureKind::Blotch {
            scale: num(cur, name, "scale")?,
            surface: surface(p, cur, name)?,
            color_map: color_map(p, cur)?,
        },
        3 => TextureKind::Bump {
            scale: num(cur, name, "scale")?,
        },
        4 => TextureKind::Marble {
            color_map: color_map(p, cur)?,
        },
        5 => TextureKind::Fbm {
            offset: num(cur, name, "offset")?,
            scale: num(cur, name, "scale")?,
            omega: num(cur, name, "omega")?,
            lambda: num(cur, name, "lambda")?,
            threshold: num(cur, name, "threshold")?,
            octaves: octaves(cur, name)?,
            color_map: color_map(p, cur)?,
        },
        6 => TextureKind::FbmBump {
            offset: num(cur, name, "offset")?,
            scale: num(cur, name, "scale")?,
            omega: num(cur, name, "omega")?,
            lambda: num(cur, name, "lambda")?,
            octaves: octaves(cur, name)?,
        },
        7 => {
            let red = num(cur, name, "colour red (negative = default wood colour)")?;
            let color = if red < 0.0 {
                None
            } else {
                let g = num(cur, name, "colour green")?;
                let b = num(cur, name, "colour blue")?;
                Some(DVec3::new(red, g, b))
            };
            TextureKind::Wood { color }
        }
        8 => TextureKind::Round {
            scale: num(cur, name, "scale")?,
        },
        9 => TextureKind::Bozo {
            turbulence: num(cur, name, "turbulence")?,
            color_map: color_map(p, cur)?,
        },
        10 | 11 => {
            let frequency = num(cur, name, "frequency")?;
            let phase = num(cur, name, "phase")?;
            let scale = num(cur, name, "scale")?;
            if ty == 10 {
                TextureKind::Ripples {
                    frequency,
                    phase,
                    scale,
                }
            } else {
                TextureKind::Waves {
                    frequency,
                    phase,
                    scale,
                }
            }
        }
        12 => TextureKind::Spotted {
            color_map: color_map(p, cur)?,
        },
        13 => TextureKind::Dents {
            scale: num(cur, name, "scale")?,
        },
        14 => TextureKind::Agate {
            color_map: color_map(p, cur)?,
        },
        15 => TextureKind::Wrinkles {
            scale: num(cur, name, "scale")?,
        },
        16 => TextureKind::Granite {
            color_map: color_map(p, cur)?,
        },
        17 => TextureKind::Gradient {
            turbulence: num(cur, name, "turbulence")?,
            direction: super::nonzero(cur, "GRADIENT direction")?,
            color_map: color_map(p, cur)?,
        },
        18 => {
            let turbulence = num(cur, name, "turbulence")?;
            let mode = num(cur, name, "mode")?;
            let u_axis = axis(cur, "u")?;
            cur.skip_ws();
            let v_at = cur.loc();
            let v_axis = axis(cur, "v")?;
            if u_axis == v_axis {
                return Err(Error::Syntax {
                    location: v_at,
                    message: format!("the IMAGEMAP u and v axes are the same ({u_axis})"),
                });
            }
            let file = cur.word("an image file name for IMAGEMAP")?.to_string();
            TextureKind::ImageMap {
                turbulence,
                mode,
                u_axis,
                v_axis,
                file,
            }
        }
        19 => TextureKind::Gloss {
            scale: num(cur, name, "scale")?,
        },
        _ => TextureKind::Bump3 {
            scale: num(cur, name, "scale")?,
            size: num(cur, name, "size")?,
        },
    })
}

fn surface(p: &mut Parser, cur: &mut Cursor<'_>, name: &str) -> Res<u32> {
    let (id, at) = cur.integer_loc(&format!("a surface id for the {name} texture"))?;
    p.check_surface(&at, id, false)
}

fn octaves(cur: &mut Cursor<'_>, name: &str) -> Res<u32> {
    let (n, at) = cur.integer_loc(&format!("a number for the {name} octaves"))?;
    if !(0..=64).contains(&n) {
        return Err(Error::Syntax {
            location: at,
            message: format!("the {name} octaves must be between 0 and 64, found {n}"),
        });
    }
    Ok(n as u32)
}

fn axis(cur: &mut Cursor<'_>, which: &str) -> Res<u8> {
    let (a, at) = cur.integer_loc(&format!("a number for the IMAGEMAP {which} axis"))?;
    // The file numbers the axes 1 (x), 2 (y), 3 (z); the model counts from 0.
    if !(1..=3).contains(&a) {
        return Err(Error::Syntax {
            location: at,
            message: format!("the IMAGEMAP {which} axis must be 1 (x), 2 (y) or 3 (z), found {a}"),
        });
    }
    Ok(a as u8 - 1)
}

/// An optional colour map name at the end of the record: `-` (or nothing on the line) means
/// none. A named file is read (256 lines `r g b`, 0..255); if it cannot be, a warning says so
/// and the map stays unresolved.
fn color_map(p: &mut Parser, cur: &mut Cursor<'_>) -> Res<Option<ColorMap>> {
    if !cur.token_on_this_line() {
        return Ok(None);
    }
    cur.skip_inline_ws();
    let at = cur.loc();
    let name = cur.word("a colour map file name or '-'")?.to_string();
    if name == "-" {
        return Ok(None);
    }
    let colors = match files::open_named(&name, p.base_dir.as_deref(), "colour map", &at) {
        Err(e) => {
            p.warn(
                at,
                WarningKind::ColourMapUnreadable {
                    reason: e.with_sources(),
                },
            );
            None
        }
        Ok((path, text, _)) => {
            let mut c = Cursor::new(&text, path.as_path().into());
            let mut colors = Vec::with_capacity(256);
            let mut failed = None;
            for _ in 0..256 {
                match c.vec3("3 numbers (0-255) for a colour map entry") {
                    Ok(v) => colors.push(v / 255.0),
                    Err(e) => {
                        failed = Some(e);
                        break;
                    }
                }
                c.advance();
            }
            match failed {
                Some(e) => {
                    p.warn(
                        at,
                        WarningKind::ColourMapInvalid {
                            reason: e.with_sources(),
                        },
                    );
                    None
                }
                None => Some(colors),
            }
        }
    };
    Ok(Some(ColorMap { name, colors }))
}
