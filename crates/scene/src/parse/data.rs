//! Patch, polygon and triangle data, inline (`-`) or from a file.
//!
//! Layout, as the original reads it: records one per line (rest of line ignored, `#` lines
//! skipped), each list ended by an empty line (or the end of the file). Patches and polygons
//! have an index list, an empty line, then the vertex list; inline data's final empty line is
//! consumed too, so the Objects list continues on the next line.

use std::path::Path;

use super::Parser;
use crate::cursor::{Cursor, Res};
use crate::error::Error;
use crate::files;
use crate::model::*;
use crate::warning::WarningKind;

/// Runs `f` on the data named `name`: the scene cursor itself for `-`, else a cursor over the
/// file (looked up next to the scene, then in the working directory).
pub(crate) fn with_data<T>(
    p: &mut Parser,
    cur: &mut Cursor<'_>,
    name: &str,
    what: &'static str,
    at: &Location,
    f: impl FnOnce(&mut Parser, &mut Cursor<'_>, bool) -> Res<T>,
) -> Res<(T, DataSource)> {
    if name == "-" {
        let t = f(p, cur, true)?;
        return Ok((t, DataSource::Inline));
    }
    let (path, text, latin1) = files::open_named(name, p.base_dir.as_deref(), what, at)?;
    let file: std::sync::Arc<Path> = path.as_path().into();
    let mut dc = Cursor::new(&text, file);
    if latin1 {
        p.warn(dc.loc(), WarningKind::Latin1);
    }
    // Leading comment lines (the original would refuse them; harmless to accept).
    while dc.peek() == Some('#') {
        dc.skip_rest_of_line();
    }
    let t = f(p, &mut dc, false)?;
    Ok((
        t,
        DataSource::File {
            name: name.to_string(),
            path,
        },
    ))
}

/// An index list's entry: 0-based indices and where the record was.
struct IndexRecord {
    indices: Vec<u32>,
    location: Location,
}

/// Reads a 1-based vertex index, returned 0-based.
fn vertex_index(cur: &mut Cursor<'_>, what: &str) -> Res<u32> {
    let (i, at) = cur.integer_loc(what)?;
    if !(1..=u32::MAX as i64).contains(&i) {
        return Err(Error::Syntax {
            location: at,
            message: format!("vertex indices start at 1, found {i}"),
        });
    }
    Ok((i - 1) as u32)
}

/// Reads vertex lines `x y z` up to an empty line.
fn vertex_list(cur: &mut Cursor<'_>, what: &str) -> Res<Vec<DVec3>> {
    let mut vertices = Vec::new();
    while !cur.at_empty_line() {
        vertices.push(cur.vec3(what)?);
        cur.advance();
    }
    Ok(vertices)
}

/// Checks that every index refers to a vertex; warns about vertices no record uses.
fn check_indices(
    p: &mut Parser,
    records: &[IndexRecord],
    vertices: usize,
    what: &'static str,
    vertices_at: &Location,
) -> Res<()> {
    let mut max = 0usize;
    for r in records {
        for &i in &r.indices {
            if i as usize >= vertices {
                return Err(Error::Syntax {
                    location: r.location.clone(),
                    message: format!(
                        "this {what} uses vertex {}, but the data gives {vertices} vertices",
                        i as u64 + 1
                    ),
                });
            }
            max = max.max(i as usize + 1);
        }
    }
    if vertices > max {
        p.warn(
            vertices_at.clone(),
            WarningKind::UnusedVertices {
                record: what,
                given: vertices,
                used: max,
            },
        );
    }
    Ok(())
}

/// Type 3: bicubic patches, 12 vertex indices per patch.
pub(crate) fn patches(
    p: &mut Parser,
    cur: &mut Cursor<'_>,
    name: &str,
    origin: DVec3,
    scale: DVec3,
    at: &Location,
) -> Res<ObjectKind> {
    let ((vertices, patches), data) = with_data(p, cur, name, "patch data", at, |p, c, inline| {
        let mut records = Vec::new();
        while !c.at_empty_line() {
            c.skip_ws();
            let location = c.loc();
            let mut indices = Vec::with_capacity(12);
            for _ in 0..12 {
                indices.push(vertex_index(c, "12 vertex indices for a patch")?);
            }
            records.push(IndexRecord { indices, location });
            c.advance();
        }
        if records.is_empty() {
            return Err(c.error("the patch data holds no patch (expected 12 vertex indices)"));
        }
        c.advance();
        let vertices_at = c.loc();
        let vertices = vertex_list(c, "3 numbers for a patch vertex")?;
        check_indices(p, &records, vertices.len(), "patch", &vertices_at)?;
        if inline {
            c.advance();
        }
        let patches = records
            .iter()
            .map(|r| {
                let mut a = [0u32; 12];
                a.copy_from_slice(&r.indices);
                a
            })
            .collect();
        Ok((vertices, patches))
    })?;
    Ok(ObjectKind::Patches(PatchSet {
        origin,
        scale,
        vertices,
        patches,
        data,
    }))
}

/// Type 5: polygons, `n i1 .. in` per line.
pub(crate) fn polygons(
    p: &mut Parser,
    cur: &mut Cursor<'_>,
    name: &str,
    origin: DVec3,
    scale: DVec3,
    at: &Location,
) -> Res<ObjectKind> {
    let ((vertices, polygons), data) =
        with_data(p, cur, name, "polygon data", at, |p, c, inline| {
            let mut records = Vec::new();
            while !c.at_empty_line() {
                let (n, location) = c.integer_loc("a polygon's vertex count")?;
                if n < 3 {
                    return Err(Error::Syntax {
                        location,
                        message: format!("a polygon needs at least 3 vertices, found {n}"),
                    });
                }
                // No allocation from `n`: indices are pushed as they are read.
                let mut indices = Vec::new();
                for _ in 0..n {
                    indices.push(vertex_index(
                        c,
                        &format!("{n} vertex indices for a polygon"),
                    )?);
                }
                records.push(IndexRecord { indices, location });
                c.advance();
            }
            if records.is_empty() {
                return Err(c.error(
                    "the polygon data holds no polygon (expected a vertex count and indices)",
                ));
            }
            c.advance();
            let vertices_at = c.loc();
            let vertices = vertex_list(c, "3 numbers for a polygon vertex")?;
            check_indices(p, &records, vertices.len(), "polygon", &vertices_at)?;
            if inline {
                c.advance();
            }
            Ok((vertices, records.into_iter().map(|r| r.indices).collect()))
        })?;
    Ok(ObjectKind::Polygons(PolygonSet {
        origin,
        scale,
        vertices,
        polygons,
        data,
    }))
}

/// Type 6: triangles, three `x y z nx ny nz` per line, plus three surface ids when the object's
/// surface is 0.
pub(crate) fn triangles(
    p: &mut Parser,
    cur: &mut Cursor<'_>,
    name: &str,
    origin: DVec3,
    scale: DVec3,
    surface: u32,
    at: &Location,
) -> Res<ObjectKind> {
    let (triangles, data) = with_data(p, cur, name, "triangle data", at, |p, c, inline| {
        let mut triangles = Vec::new();
        while !c.at_empty_line() {
            let mut vertices = [DVec3::ZERO; 3];
            let mut normals = [DVec3::ZERO; 3];
            for k in 0..3 {
                vertices[k] = c.vec3(&format!("3 numbers for triangle vertex {}", k + 1))?;
                c.skip_ws();
                let n_at = c.loc();
                normals[k] = c.vec3(&format!("3 numbers for triangle normal {}", k + 1))?;
                if normals[k].length() == 0.0 {
                    return Err(Error::Syntax {
                        location: n_at,
                        message: format!("triangle normal {} is zero", k + 1),
                    });
                }
            }
            let surfaces = if surface == 0 {
                let mut s = [0u32; 3];
                for (k, slot) in s.iter_mut().enumerate() {
                    let (id, s_at) = c.integer_loc(&format!(
                        "a surface id for triangle vertex {} (the object's surface is 0)",
                        k + 1
                    ))?;
                    *slot = p.check_surface(&s_at, id, false)?;
                }
                Some(s)
            } else {
                None
            };
            triangles.push(Triangle {
                vertices,
                normals,
                surfaces,
            });
            c.advance();
        }
        if triangles.is_empty() {
            return Err(c.error("the triangle data holds no triangle"));
        }
        if inline {
            c.advance();
        }
        Ok(triangles)
    })?;
    Ok(ObjectKind::Triangles(TriangleSet {
        origin,
        scale,
        triangles,
        data,
    }))
}
