//! Records of the Objects list: primitives 1–7 and the special records 64–67.

use super::groups::{csg_placeholder, Close};
use super::{data, positive, text, texture, Parser};
use crate::cursor::{Cursor, Res};
use crate::error::{Error, Note};
use crate::model::*;
use crate::warning::WarningKind;

/// Reads one record of the Objects list.
pub(crate) fn read_object(p: &mut Parser, cur: &mut Cursor<'_>) -> Res<()> {
    let after_text = p.text_block_end.take();
    let (ty, location) = match cur.integer_loc("an object type (1-7, 64-67)") {
        Ok(t) => t,
        Err(e) => {
            return Err(match after_text {
                Some(line) => e.with_note(Note::TextBlockEnded { line }),
                None => e,
            })
        }
    };
    match ty {
        1..=7 => primitive(p, cur, ty, location),
        64 => texture::read_texture(p, cur, TextureSource::Inline, location),
        65 => transform(p, cur, location),
        66 => csg(p, cur, location),
        67 => list(p, cur, location),
        _ => Err(Error::Syntax {
            location,
            message: format!(
                "unknown object type {ty} (expected 1 sphere, 2 box, 3 patches, 4 cone/cylinder, \
                 5 polygons, 6 triangles, 7 text, 64 texture, 65 transform, 66 CSG or 67 list)"
            ),
        }),
    }
}

/// Reads the surface id and refraction index every primitive starts with.
fn surface_and_refraction(
    p: &mut Parser,
    cur: &mut Cursor<'_>,
    allow_zero_surface: bool,
) -> Res<(u32, f64)> {
    let (id, id_loc) = cur.integer_loc("a surface id")?;
    let surface = p.check_surface(&id_loc, id, allow_zero_surface)?;
    let (refraction, r_loc) = cur.number_loc("a number for the refraction index")?;
    if refraction <= 0.0 {
        return Err(Error::Syntax {
            location: r_loc,
            message: format!("the refraction index must be positive, found {refraction}"),
        });
    }
    if refraction < 1.0 {
        p.warn(r_loc, WarningKind::RefractionBelowOne { index: refraction });
    }
    Ok((surface, refraction))
}

fn primitive(p: &mut Parser, cur: &mut Cursor<'_>, ty: i64, location: Location) -> Res<()> {
    let (surface, refraction) = surface_and_refraction(p, cur, ty == 6)?;
    let kind = match ty {
        1 => {
            let center = cur.vec3("the sphere centre")?;
            let radius = positive(cur, "sphere radius")?;
            p.end_record(cur, &location, "sphere");
            ObjectKind::Sphere { center, radius }
        }
        2 => {
            let center = cur.vec3("the box centre")?;
            let at = cur.clone_pos();
            let half_size = cur.vec3("the box half sizes")?;
            if half_size.min_element() <= 0.0 {
                cur.restore(at);
                cur.skip_ws();
                return Err(cur.error(format!(
                    "the box half sizes must be positive, found {} {} {}",
                    half_size.x, half_size.y, half_size.z
                )));
            }
            p.end_record(cur, &location, "box");
            ObjectKind::Box { center, half_size }
        }
        4 => cone(p, cur, &location)?,
        3 | 5 | 6 => {
            let what = ["patch", "", "polygon", "triangle"][ty as usize - 3];
            let origin = cur.vec3(&format!("the {what} origin"))?;
            let scale = cur.vec3(&format!("the {what} scale"))?;
            let expect = format!("a {what} data file name or '-' for inline data");
            let name_at = name_on_this_line(cur, &expect)?;
            let name = cur.word(&expect)?.to_string();
            p.end_record(cur, &location, what);
            match ty {
                3 => data::patches(p, cur, &name, origin, scale, &name_at)?,
                5 => data::polygons(p, cur, &name, origin, scale, &name_at)?,
                _ => data::triangles(p, cur, &name, origin, scale, surface, &name_at)?,
            }
        }
        _ => {
            let expect = "a text command file name or '-' for inline commands";
            let name_at = name_on_this_line(cur, expect)?;
            let name = cur.word(expect)?.to_string();
            p.end_record(cur, &location, "text");
            text::text_object(p, cur, &name, &name_at)?
        }
    };
    p.groups.push(Object {
        kind,
        surface,
        refraction,
        transform: None,
        textures: Vec::new(),
        location,
    });
    Ok(())
}

/// The data file name must be on the record's line (the original would take the next line's
/// first word); returns its location.
fn name_on_this_line(cur: &mut Cursor<'_>, expect: &str) -> Res<Location> {
    if !cur.token_on_this_line() {
        return Err(cur.expected(expect));
    }
    cur.skip_inline_ws();
    Ok(cur.loc())
}

fn cone(p: &mut Parser, cur: &mut Cursor<'_>, location: &Location) -> Res<ObjectKind> {
    let base = cur.vec3("the cone base centre")?;
    let base_radius = radius(cur, "cone base radius")?;
    let apex = cur.vec3("the cone apex centre")?;
    let apex_radius = radius(cur, "cone apex radius")?;
    p.end_record(cur, location, "cone/cylinder");
    if (apex - base).length() == 0.0 {
        return Err(Error::Syntax {
            location: location.clone(),
            message: "the cone base and apex centres coincide".into(),
        });
    }
    if base_radius == 0.0 && apex_radius == 0.0 {
        return Err(Error::Syntax {
            location: location.clone(),
            message: "the cone base and apex radii are both zero".into(),
        });
    }
    if apex_radius > base_radius {
        p.warn(
            location.clone(),
            WarningKind::ConeApexWider {
                apex_radius,
                base_radius,
            },
        );
    }
    Ok(ObjectKind::ConeCylinder {
        base,
        base_radius,
        apex,
        apex_radius,
    })
}

/// A radius that may be zero but not negative.
fn radius(cur: &mut Cursor<'_>, what: &str) -> Res<f64> {
    let (v, at) = cur.number_loc(&format!("a number for the {what}"))?;
    if v < 0.0 {
        return Err(Error::Syntax {
            location: at,
            message: format!("the {what} must not be negative, found {v}"),
        });
    }
    Ok(v)
}

/// Reads the 16 numbers of a matrix; `None` for the all-zero matrix.
pub(crate) fn matrix(cur: &mut Cursor<'_>, what: &str) -> Res<Option<Transform>> {
    let msg = format!("16 numbers for the {what}");
    let mut rows = [[0.0; 4]; 4];
    for row in rows.iter_mut() {
        for cell in row.iter_mut() {
            *cell = cur.number(&msg)?;
        }
    }
    let null = rows.iter().flatten().all(|&x| x == 0.0);
    Ok((!null).then_some(Transform { rows }))
}

fn transform(p: &mut Parser, cur: &mut Cursor<'_>, location: Location) -> Res<()> {
    let (id, id_loc) = cur.integer_loc("an object id for the transform (0 = the last object)")?;
    let t = matrix(cur, "transform matrix")?;
    p.end_record(cur, &location, "transform");
    let node = p.groups.resolve(id, true, "the transform", &id_loc)?;
    match t {
        None => p.warn(location, WarningKind::ZeroTransform),
        Some(t) => {
            let r = &t.rows;
            let det = glam::DMat3::from_cols_array_2d(&[
                [r[0][0], r[0][1], r[0][2]],
                [r[1][0], r[1][1], r[1][2]],
                [r[2][0], r[2][1], r[2][2]],
            ])
            .determinant();
            if det.abs() < 1e-12 || !det.is_finite() {
                p.warn(location.clone(), WarningKind::SingularTransform);
            }
            p.groups.transform(node, t);
        }
    }
    Ok(())
}

fn group_code(cur: &mut Cursor<'_>, what: &str, max: i64) -> Res<i64> {
    let (code, at) = cur.integer_loc(what)?;
    if !(0..=max).contains(&code) {
        return Err(Error::Syntax {
            location: at,
            message: format!("expected {what}, found {code}"),
        });
    }
    Ok(code)
}

/// Surface id and refraction of a CSG node or list: surface 0 means "none of its own".
fn group_header(p: &mut Parser, cur: &mut Cursor<'_>) -> Res<(u32, f64)> {
    let (id, at) = cur.integer_loc("a surface id (0 = none)")?;
    let surface = p.check_surface(&at, id, true)?;
    let refraction = cur.number("a number for the refraction index")?;
    Ok((surface, refraction))
}

fn csg(p: &mut Parser, cur: &mut Cursor<'_>, location: Location) -> Res<()> {
    let code = group_code(cur, "a CSG code (0 open, 1 next operand, 2 close)", 2)?;
    match code {
        0 => {
            let (surface, refraction) = group_header(p, cur)?;
            let (op, at) =
                cur.integer_loc("a CSG operation (0 union, 1 difference, 2 intersection)")?;
            let op = match op {
                0 => CsgOp::Union,
                1 => CsgOp::Difference,
                2 => CsgOp::Intersection,
                other => {
                    return Err(Error::Syntax {
                        location: at,
                        message: format!(
                            "expected a CSG operation (0 union, 1 difference, 2 intersection), \
                             found {other}"
                        ),
                    })
                }
            };
            p.end_record(cur, &location, "CSG");
            p.groups.open(Object {
                kind: csg_placeholder(op),
                surface,
                refraction,
                transform: None,
                textures: Vec::new(),
                location,
            })
        }
        _ => {
            let how = if code == 1 {
                Close::CsgNext
            } else {
                Close::CsgEnd
            };
            cur.advance();
            p.groups.close(how, &location).map(|_| ())
        }
    }
}

fn list(p: &mut Parser, cur: &mut Cursor<'_>, location: Location) -> Res<()> {
    let code = group_code(cur, "a list code (0 open, 1 close)", 1)?;
    if code == 0 {
        let (surface, refraction) = group_header(p, cur)?;
        p.end_record(cur, &location, "list");
        p.groups.open(Object {
            kind: ObjectKind::List(Vec::new()),
            surface,
            refraction,
            transform: None,
            textures: Vec::new(),
            location,
        })
    } else {
        cur.advance();
        if let Some(w) = p.groups.close(Close::ListEnd, &location)? {
            p.warn(location, w);
        }
        Ok(())
    }
}
