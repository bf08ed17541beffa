//! The SFF reader: the fixed layout (view, colours), the lists (lights, surfaces, objects,
//! textures) and the parser state shared by the record readers in the submodules.

mod data;
mod groups;
mod objects;
mod text;
mod texture;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::cursor::{Cursor, Res};
use crate::error::{Error, Note};
use crate::model::*;
use crate::warning::{Warning, WarningKind};

pub(crate) use text::TextState;

/// State of one scene read.
pub(crate) struct Parser {
    /// Where data files are looked up first.
    pub base_dir: Option<PathBuf>,
    /// Collected warnings.
    pub warnings: Vec<Warning>,
    /// Number of surfaces, for id checks.
    pub surfaces: usize,
    /// Text settings (they persist from one text object to the next).
    pub text: TextState,
    /// Objects read so far.
    pub groups: groups::Arena,
    /// Set by a text block that ended at a white-space line (that line's number), for a hint
    /// when the next object record fails.
    pub text_block_end: Option<u32>,
}

impl Parser {
    /// Records a warning.
    pub fn warn(&mut self, location: Location, kind: WarningKind) {
        self.warnings.push(Warning { location, kind });
    }

    /// Ends a scene record: warns when it ran over more than one line (usually a missing number
    /// that made the reader take the next line's first number), then skips the rest of the line.
    pub fn end_record(&mut self, cur: &mut Cursor<'_>, start: &Location, what: &str) {
        if cur.line() > start.line {
            self.warn(
                start.clone(),
                WarningKind::RecordContinues {
                    record: what.to_string(),
                    start_line: start.line,
                    end_line: cur.line(),
                },
            );
        }
        cur.advance();
    }

    /// Checks a 1-based surface id (`allow_zero` where 0 has a meaning).
    pub fn check_surface(&self, at: &Location, id: i64, allow_zero: bool) -> Res<u32> {
        if (allow_zero && id == 0) || (id >= 1 && id as usize <= self.surfaces) {
            return Ok(id as u32);
        }
        let n = self.surfaces;
        let plural = if n == 1 { "" } else { "s" };
        Err(Error::Syntax {
            location: at.clone(),
            message: format!("surface {id} does not exist (the scene defines {n} surface{plural})"),
        })
    }
}

/// Reads a whole scene from `text`.
pub(crate) fn parse(text: &str, path: Option<&Path>) -> Res<(Scene, Vec<Warning>)> {
    let file: Arc<Path> = match path {
        Some(p) => p.into(),
        None => Path::new("<input>").into(),
    };
    let base_dir = path.map(|p| match p.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    });
    let mut p = Parser {
        base_dir: base_dir.clone(),
        warnings: Vec::new(),
        surfaces: 0,
        text: TextState::default(),
        groups: groups::Arena::default(),
        text_block_end: None,
    };
    let mut cur = Cursor::new(text, file);

    header(&mut p, &mut cur, "View");
    let view = read_view(&mut p, &mut cur)?;
    header(&mut p, &mut cur, "Colors");
    let mut colours = [DVec3::ZERO; 2];
    for (v, what) in colours.iter_mut().zip(["Background", "Ambient"]) {
        let start = cur.loc();
        *v = cur.vec3(what)?;
        if v.min_element() < 0.0 {
            return Err(Error::Syntax {
                location: start,
                message: format!("the {what} colour must not have negative components"),
            });
        }
        p.end_record(&mut cur, &start, what);
    }
    let [background, ambient] = colours;

    header(&mut p, &mut cur, "Lights");
    let mut lights = Vec::new();
    list(&mut cur, |cur| {
        lights.push(read_light(&mut p, cur)?);
        Ok(())
    })?;
    cur.advance();

    header(&mut p, &mut cur, "Surfaces");
    let mut surfaces = Vec::new();
    list(&mut cur, |cur| {
        surfaces.push(read_surface(&mut p, cur)?);
        p.surfaces = surfaces.len();
        Ok(())
    })?;
    if surfaces.is_empty() {
        return Err(cur.error("the scene defines no surfaces (the Surfaces list is empty)"));
    }
    cur.advance();

    header(&mut p, &mut cur, "Objects");
    list(&mut cur, |cur| objects::read_object(&mut p, cur))?;
    p.groups.check_closed()?;
    if p.groups.is_empty() {
        let at = cur.loc();
        p.warn(at, WarningKind::NoObjects);
    }

    // What follows the objects is ignored, except a Textures section (read by the original in
    // texture mode 2 only).
    cur.advance();
    let has_texture_section = cur
        .rest_of_line()
        .trim()
        .to_ascii_lowercase()
        .starts_with("textur");
    if has_texture_section {
        cur.advance();
        list(&mut cur, |cur| {
            let mut probe = cur.loc();
            if cur.line_is_blank() {
                cur.skip_ws();
                probe = cur.loc();
            }
            texture::read_texture(&mut p, cur, TextureSource::Section, probe)
        })?;
    }

    let objects = p.groups.build();
    let scene = Scene {
        path: path.map(Path::to_path_buf),
        base_dir,
        view,
        background,
        ambient,
        lights,
        surfaces,
        objects,
        has_texture_section,
    };
    Ok((scene, p.warnings))
}

/// Skips a section header line (its words are not checked), warning when it looks like data.
fn header(p: &mut Parser, cur: &mut Cursor<'_>, name: &'static str) {
    let line = cur.rest_of_line();
    let first = line.trim_start();
    if first.starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '.' || c == '+') {
        let at = cur.loc();
        let shown: String = line.chars().take(40).collect();
        p.warn(
            at,
            WarningKind::HeaderLooksLikeData {
                section: name,
                line: shown,
            },
        );
    }
    cur.advance();
}

/// Reads list records until an empty line (or the end of the text). A line of spaces before a
/// failing record gets a hint in the message, since only an empty line ends a list.
fn list<'a>(cur: &mut Cursor<'a>, mut record: impl FnMut(&mut Cursor<'a>) -> Res<()>) -> Res<()> {
    while !cur.at_empty_line() {
        let blank = cur.line_is_blank();
        let blank_line = cur.line();
        match record(cur) {
            Ok(()) => {}
            Err(e @ (Error::Syntax { .. } | Error::Expected { .. }))
                if blank && e.location().line <= blank_line =>
            {
                return Err(e.with_note(Note::WhiteSpaceLine { line: blank_line }));
            }
            Err(e) => return Err(e),
        }
    }
    Ok(())
}

fn read_view(p: &mut Parser, cur: &mut Cursor<'_>) -> Res<View> {
    let mut vecs = [DVec3::ZERO; 3];
    for (v, what) in vecs.iter_mut().zip(["Eye", "Look", "Up"]) {
        let start = cur.loc();
        *v = cur.vec3(what)?;
        p.end_record(cur, &start, what);
    }
    let start = cur.loc();
    let mut angles = [0.0; 2];
    for (a, what) in angles.iter_mut().zip(["horizontal", "vertical"]) {
        let (value, at) = cur.number_loc("2 numbers for the view angles")?;
        *a = value;
        if !(*a > 0.0 && *a < 90.0) {
            return Err(Error::Syntax {
                location: at,
                message: format!(
                    "the {what} view angle is half the field of view and must be between 0 and \
                     90 degrees, found {a}"
                ),
            });
        }
        if !(0.5..=89.5).contains(a) {
            p.warn(
                at,
                WarningKind::ViewAngleRange {
                    which: what,
                    angle: *a,
                },
            );
        }
    }
    p.end_record(cur, &start, "View angles");
    let [eye, look, up] = vecs;
    if (look - eye).length() == 0.0 {
        return Err(Error::Syntax {
            location: start,
            message: "the Eye and Look points coincide".into(),
        });
    }
    if up.length() == 0.0 || up.cross(look - eye).length() == 0.0 {
        return Err(Error::Syntax {
            location: start,
            message: "the Up vector is zero or parallel to the viewing direction".into(),
        });
    }
    Ok(View {
        eye,
        look,
        up,
        half_angle_x_deg: angles[0],
        half_angle_y_deg: angles[1],
    })
}

fn read_light(p: &mut Parser, cur: &mut Cursor<'_>) -> Res<Light> {
    let (ty, location) =
        cur.integer_loc("a light type (1 point, 2 spot, 3 extended or 4 planar)")?;
    if !(1..=4).contains(&ty) {
        return Err(Error::Syntax {
            location,
            message: format!(
                "unknown light type {ty} (expected 1 point, 2 spot, 3 extended or 4 planar)"
            ),
        });
    }
    let position = cur.vec3("light position")?;
    let raw = cur.vec3("light brightness")?;
    let kind = match ty {
        1 => LightKind::Point,
        2 => LightKind::Spot {
            direction: nonzero(cur, "spot light direction")?,
            angle_deg: cur.number("a number for the spot light angle")?,
            factor: cur.number("a number for the spot light factor")?,
        },
        3 => LightKind::Extended {
            radius: positive(cur, "extended light radius")?,
            samples: count_in(cur, "extended light samples", 1, MAX_LIGHT_SAMPLES)?,
        },
        _ => LightKind::Planar {
            v1: cur.vec3("planar light vector 1")?,
            v2: cur.vec3("planar light vector 2")?,
            samples1: count_in(cur, "planar light samples 1", 1, MAX_LIGHT_SAMPLES)?,
            // 0 is allowed here: the original then samples a segment along vector 1.
            samples2: count_in(cur, "planar light samples 2", 0, MAX_LIGHT_SAMPLES)?,
        },
    };
    p.end_record(cur, &location, "light");
    Ok(Light {
        kind,
        position,
        brightness: raw.abs(),
        no_attenuation: [raw.x < 0.0, raw.y < 0.0, raw.z < 0.0],
        location,
    })
}

fn read_surface(p: &mut Parser, cur: &mut Cursor<'_>) -> Res<Surface> {
    let (ty, location) = cur.integer_loc("a surface type (1 or 2)")?;
    let kind = match ty {
        1 => SurfaceKind::Type1 {
            color: cur.vec3("surface colour")?,
            diffuse: cur.vec3("surface diffuse coefficients")?,
            specular: cur.vec3("surface specular coefficients")?,
            phong: cur.number("a number for the surface Phong exponent")?,
            metal: cur.number("a number for the surface metalness")?,
            transmission: cur.vec3("surface transmission")?,
        },
        2 => SurfaceKind::Type2 {
            color: cur.vec3("surface colour")?,
            smoothness: cur.vec3("surface smoothness")?,
            metalness: cur.vec3("surface metalness")?,
            transmission: cur.vec3("surface transmission")?,
        },
        _ => {
            return Err(Error::Syntax {
                location,
                message: format!("unknown surface type {ty} (expected 1 or 2)"),
            })
        }
    };
    p.end_record(cur, &location, "surface");
    Ok(Surface { kind, location })
}

/// Three numbers that must not all be zero.
pub(crate) fn nonzero(cur: &mut Cursor<'_>, what: &str) -> Res<DVec3> {
    let at = cur.clone_pos();
    let v = cur.vec3(what)?;
    if v.length() == 0.0 {
        cur.restore(at);
        cur.skip_ws();
        return Err(cur.error(format!("the {what} must not be zero")));
    }
    Ok(v)
}

/// A number that must be positive.
pub(crate) fn positive(cur: &mut Cursor<'_>, what: &str) -> Res<f64> {
    let (v, at) = cur.number_loc(&format!("a number for the {what}"))?;
    if v <= 0.0 {
        return Err(Error::Syntax {
            location: at,
            message: format!("the {what} must be positive, found {v}"),
        });
    }
    Ok(v)
}

/// The largest sample parameter of an extended or planar light (the original's limit).
pub(crate) const MAX_LIGHT_SAMPLES: i64 = 256;

/// A count in `min..=max`.
pub(crate) fn count_in(cur: &mut Cursor<'_>, what: &str, min: i64, max: i64) -> Res<u32> {
    let at = cur.clone_pos();
    let v = cur.integer(&format!("a number for the {what}"))?;
    if !(min..=max).contains(&v) {
        cur.restore(at);
        cur.skip_ws();
        return Err(cur.error(format!("the {what} must be in {min}..={max}, found {v}")));
    }
    Ok(v as u32)
}
