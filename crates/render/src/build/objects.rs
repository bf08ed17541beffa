//! Scene objects → shapes. Transforms are composed on the way down (a CSG or list node's
//! transform applies on top of its children's) and end at the leaves: polygons, triangles,
//! patches and glyphs absorb them into their own coordinates; spheres, boxes and cones are
//! wrapped in one [`Transformed`].

use glam::DVec3;
use prismtext_scene as sff;

use std::path::Path;
use std::sync::Arc;

use super::{push_material, BackFaces, BuildOptions, BuildReport, MaterialTable};
use crate::accel::Bvh;
use crate::error::{BuildWarning, BuildWarningKind, ObjectError};
use crate::geometry::Affine;
use crate::material::{Material, Surface};
use crate::shape::{
    BicubicPatch, Cone, Csg, CsgOp, Cuboid, GlyphPrism, MaterialId, Polygon, Shape, Sphere,
    Transformed, Triangle,
};
use crate::text::{layout_run, FontLibrary, TextError, TextSettings};
use crate::texture::Texture;
use crate::RenderError;

pub(super) struct Context<'a> {
    /// The view's gaze vector (look − eye), for back faces dropped at reading.
    pub gaze: DVec3,
    pub surfaces: &'a [Surface],
    pub materials: Vec<Material>,
    pub material_ids: MaterialTable,
    /// The texture lists of the objects that have one (materials refer to them by index).
    pub texture_lists: Vec<Arc<[Texture]>>,
    pub fonts: &'a mut FontLibrary,
    pub opts: &'a BuildOptions,
    pub report: BuildReport,
    /// Objects whose texture list is prepared: the object's address → its list's index.
    pub prepared: std::collections::HashMap<usize, usize>,
    /// Image maps are read relative to the scene's folder.
    pub scene_dir: &'a Path,
}

/// What a CSG or list node passes down to its members (RTrace: the outermost node with a
/// surface, a refraction index or textures of its own decides them for every member hit
/// through it).
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Inherited {
    /// A node's non-zero surface number.
    surface: Option<u32>,
    /// A node's refraction index (≥ 1).
    ior: Option<f64>,
    /// A node's texture list (index into `texture_lists`).
    textures: Option<usize>,
    /// Inside a list node: members' own textures do not apply (a list shades with its own).
    in_list: bool,
}

fn err(o: &sff::Object, kind: ObjectError) -> RenderError {
    RenderError::Object {
        location: o.location.clone(),
        kind,
    }
}

/// The affine map of an SFF transform (column vectors, translation in the last column).
fn affine_of(t: &sff::Transform) -> Option<Affine> {
    let r = t.rows;
    if r[3][0] != 0.0 || r[3][1] != 0.0 || r[3][2] != 0.0 || r[3][3] == 0.0 {
        return None;
    }
    let w = r[3][3];
    let mut m = r;
    for row in m.iter_mut().take(3) {
        for v in row.iter_mut() {
            *v /= w;
        }
    }
    m[3] = [0.0, 0.0, 0.0, 1.0];
    Affine::from_rows_column_vectors(m)
}

impl Context<'_> {
    /// The material of a primitive of `o` whose own surface number is `surface`, under what
    /// its nodes pass down.
    fn material(
        &mut self,
        o: &sff::Object,
        surface: u32,
        inh: &Inherited,
    ) -> Result<MaterialId, RenderError> {
        let surface = inh.surface.unwrap_or(surface);
        let ior = inh.ior.unwrap_or(o.refraction);
        let textures = match inh.textures {
            Some(t) => Some(t),
            None if inh.in_list => None,
            None => self.own_textures(o)?,
        };
        let list = textures.map(|i| (i, self.texture_lists[i].clone()));
        push_material(
            &mut self.materials,
            &mut self.material_ids,
            self.surfaces,
            surface,
            ior,
            list,
        )
        .ok_or_else(|| {
            err(
                o,
                ObjectError::MissingSurface {
                    surface,
                    defined: self.surfaces.len(),
                },
            )
        })
    }

    fn warn(&mut self, location: &sff::Location, kind: BuildWarningKind) {
        self.report.warnings.push(BuildWarning {
            location: location.clone(),
            kind,
        });
    }

    /// The index of `o`'s own texture list, prepared once per object; `None` without textures.
    fn own_textures(&mut self, o: &sff::Object) -> Result<Option<usize>, RenderError> {
        if o.textures.is_empty() {
            return Ok(None);
        }
        let key = o as *const sff::Object as usize;
        if let Some(&i) = self.prepared.get(&key) {
            return Ok(Some(i));
        }
        let list = o
            .textures
            .iter()
            .map(|t| {
                Texture::prepare(t, self.scene_dir).map_err(|source| RenderError::Texture {
                    location: t.location.clone(),
                    kind: t.kind.name(),
                    source,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        self.texture_lists.push(Arc::from(list));
        let i = self.texture_lists.len() - 1;
        self.prepared.insert(key, i);
        Ok(Some(i))
    }

    /// What a CSG or list node `o` passes to its members, on top of what it inherited.
    fn inherit(
        &mut self,
        o: &sff::Object,
        inh: &Inherited,
        list: bool,
    ) -> Result<Inherited, RenderError> {
        let textures = match inh.textures {
            Some(t) => Some(t),
            None => self.own_textures(o)?,
        };
        Ok(Inherited {
            surface: inh.surface.or((o.surface != 0).then_some(o.surface)),
            ior: inh.ior.or((o.refraction >= 1.0).then_some(o.refraction)),
            textures,
            in_list: inh.in_list || list,
        })
    }

    /// The shapes of one object under the parent transform `parent`.
    pub fn object(
        &mut self,
        o: &sff::Object,
        parent: Option<Affine>,
        inh: &Inherited,
    ) -> Result<Vec<Box<dyn Shape>>, RenderError> {
        let xf = match (&o.transform, parent) {
            (None, p) => p,
            (Some(t), p) => {
                let own = affine_of(t).ok_or_else(|| err(o, ObjectError::BadTransform))?;
                Some(match p {
                    Some(p) => p
                        .compose(&own)
                        .ok_or_else(|| err(o, ObjectError::SingularComposedTransform))?,
                    None => own,
                })
            }
        };
        let wrap = |s: Box<dyn Shape>| -> Box<dyn Shape> {
            match xf {
                Some(x) => Box::new(Transformed::new(s, x)),
                None => s,
            }
        };
        let point = |p: DVec3| xf.map_or(p, |x| x.point(p));
        let mut out: Vec<Box<dyn Shape>> = Vec::new();
        match &o.kind {
            sff::ObjectKind::Sphere { center, radius } => {
                if radius.is_nan() || *radius <= 0.0 {
                    return Err(err(o, ObjectError::SphereRadius { radius: *radius }));
                }
                let m = self.material(o, o.surface, inh)?;
                out.push(wrap(Box::new(Sphere::new(*center, *radius, m))));
            }
            sff::ObjectKind::Box { center, half_size } => {
                if half_size.is_nan() || half_size.min_element() <= 0.0 {
                    return Err(err(o, ObjectError::BoxSize));
                }
                let m = self.material(o, o.surface, inh)?;
                out.push(wrap(Box::new(Cuboid::new(*center, *half_size, m))));
            }
            sff::ObjectKind::ConeCylinder {
                base,
                base_radius,
                apex,
                apex_radius,
            } => {
                let m = self.material(o, o.surface, inh)?;
                let c = Cone::new(*base, *base_radius, *apex, *apex_radius, m)
                    .ok_or_else(|| err(o, ObjectError::DegenerateCone))?;
                out.push(wrap(Box::new(c)));
            }
            sff::ObjectKind::Patches(ps) => {
                let m = self.material(o, o.surface, inh)?;
                for idx in &ps.patches {
                    let b = idx.map(|i| point(ps.vertices[i as usize] * ps.scale + ps.origin));
                    let patch = BicubicPatch::new(b);
                    for t in patch.tessellate(self.opts.patch_subdivisions, m) {
                        out.push(Box::new(t));
                    }
                }
            }
            sff::ObjectKind::Polygons(ps) => {
                let m = self.material(o, o.surface, inh)?;
                let mut degenerate = 0;
                for poly in &ps.polygons {
                    let verts: Vec<DVec3> = poly
                        .iter()
                        .map(|&i| point(ps.vertices[i as usize] * ps.scale + ps.origin))
                        .collect();
                    match Polygon::new(&verts, m) {
                        Some(p) => match self.opts.back_faces {
                            BackFaces::Keep => out.push(Box::new(p)),
                            BackFaces::Cull => out.push(Box::new(p.culling_back_faces())),
                            BackFaces::Discard if self.gaze.dot(p.normal()) >= 0.0 => {}
                            BackFaces::Discard => out.push(Box::new(p)),
                        },
                        None => degenerate += 1,
                    }
                }
                if degenerate > 0 {
                    self.warn(
                        &o.location,
                        BuildWarningKind::DegeneratePolygons { count: degenerate },
                    );
                }
            }
            sff::ObjectKind::Triangles(ts) => {
                // Normals: the per-axis scale and then the transform act on them by their
                // inverse transpose.
                let normal_map = |n: DVec3| -> DVec3 {
                    let n = n / ts.scale;
                    match xf {
                        Some(x) => x.normal(n),
                        None => n,
                    }
                };
                let mut degenerate = 0;
                for t in &ts.triangles {
                    // Surface 0: one surface per vertex, interpolated at each hit (a node's
                    // surface, when one is passed down, overrides them all).
                    let per_vertex = match (o.surface, t.surfaces, inh.surface) {
                        (0, Some(v), None) => Some(v),
                        _ => None,
                    };
                    let m = self.material(o, per_vertex.map_or(o.surface, |v| v[0]), inh)?;
                    let p = t.vertices.map(|v| point(v * ts.scale + ts.origin));
                    let n = t.normals.map(normal_map);
                    let tri = match Triangle::new(p, n, m) {
                        None => {
                            degenerate += 1;
                            continue;
                        }
                        Some(t) => match self.opts.back_faces {
                            BackFaces::Keep => Some(t),
                            BackFaces::Cull => Some(t.culling_back_faces()),
                            BackFaces::Discard => (!t.faces_away(self.gaze)).then_some(t),
                        },
                    };
                    match tri {
                        Some(tri) => out.push(match per_vertex {
                            Some(v) => {
                                let ms = [
                                    m,
                                    self.material(o, v[1], inh)?,
                                    self.material(o, v[2], inh)?,
                                ];
                                Box::new(tri.with_vertex_materials(ms))
                            }
                            None => Box::new(tri),
                        }),
                        None => degenerate += 1,
                    }
                }
                if degenerate > 0 {
                    self.warn(
                        &o.location,
                        BuildWarningKind::DegenerateTriangles { count: degenerate },
                    );
                }
            }
            sff::ObjectKind::Text(runs) => {
                let m = self.material(o, o.surface, inh)?;
                for run in runs {
                    self.text_run(run, m, xf, &mut out).map_err(|source| {
                        RenderError::SceneText {
                            location: run.location.clone(),
                            string: run.string.clone(),
                            source: Box::new(source),
                        }
                    })?;
                }
            }
            sff::ObjectKind::Csg { op, left, right } => {
                let inh = self.inherit(o, inh, false)?;
                let a = self.union(left, xf, &inh)?;
                let b = self.union(right, xf, &inh)?;
                let op = match op {
                    sff::CsgOp::Union => CsgOp::Union,
                    sff::CsgOp::Difference => CsgOp::Difference,
                    sff::CsgOp::Intersection => CsgOp::Intersection,
                };
                match (a, b) {
                    (Some(a), Some(b)) => out.push(Box::new(Csg::new(op, a, b))),
                    (Some(a), None) if op != CsgOp::Intersection => out.push(a),
                    (None, Some(b)) if op == CsgOp::Union => out.push(b),
                    _ => {}
                }
            }
            sff::ObjectKind::List(children) => {
                let inh = self.inherit(o, inh, true)?;
                for c in children {
                    out.extend(self.object(c, xf, &inh)?);
                }
            }
        }
        Ok(out)
    }

    /// One CSG operand: the union of its objects (a BVH when there are several shapes).
    fn union(
        &mut self,
        objs: &[sff::Object],
        xf: Option<Affine>,
        inh: &Inherited,
    ) -> Result<Option<Box<dyn Shape>>, RenderError> {
        let mut shapes = Vec::new();
        for o in objs {
            shapes.extend(self.object(o, xf, inh)?);
        }
        Ok(match shapes.len() {
            0 => None,
            1 => shapes.pop(),
            _ => Some(Box::new(Bvh::new(shapes))),
        })
    }

    /// The glyph prisms of one `AT` string.
    fn text_run(
        &mut self,
        run: &sff::TextRun,
        m: MaterialId,
        xf: Option<Affine>,
        out: &mut Vec<Box<dyn Shape>>,
    ) -> Result<(), TextError> {
        let font = self.fonts.font(&run.font)?;
        let encoding = if run.encoding.is_empty() {
            None
        } else {
            Some(self.fonts.encoding(&run.encoding)?)
        };
        let settings = TextSettings {
            advance: run.orientation.advance,
            up: run.orientation.up,
            extrusion: run.orientation.extrusion,
            scale: run.scale,
            spacing: run.spacing,
            metrics: self.opts.font_metrics,
        };
        let layout = layout_run(
            &font,
            encoding.as_deref(),
            &settings,
            run.position,
            &run.items,
        )?;
        for g in layout.glyphs {
            let mut pl = g.placement;
            if let Some(x) = xf {
                pl.origin = x.point(pl.origin);
                pl.x_axis = x.vector(pl.x_axis);
                pl.y_axis = x.vector(pl.y_axis);
                pl.z_axis = x.vector(pl.z_axis);
            }
            out.push(Box::new(GlyphPrism::new(font.instance(g.glyph, pl)?, m)));
            self.report.glyph_instances += 1;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use std::error::Error as _;
    use std::path::Path;

    use super::super::{build_world, BuildOptions};
    use crate::error::ObjectError;
    use crate::text::{FontLibrary, SearchPaths, TextError};
    use crate::RenderError;

    /// A scene around an Objects list body, whose first line is line 16.
    fn scene(objects: &str) -> prismtext_scene::Scene {
        let text = format!(
            "View\n0 0 10\n0 0 0\n0 1 0\n30 30\nColors\n0 0 0\n0.1 0.1 0.1\nLights\n\
             1 0 5 10 1 1 1\n\nSurfaces\n1 0.9 0.2 0.2 0.9 0.9 0.9 0 0 0 0 0 0 0 0\n\nObjects\n\
             {objects}"
        );
        prismtext_scene::parse_scene(&text, Some(Path::new("s.sff")))
            .unwrap()
            .0
    }

    fn build(objects: &str) -> Result<crate::build::BuildReport, RenderError> {
        let mut fonts = FontLibrary::new(SearchPaths::default());
        build_world(&scene(objects), &mut fonts, &BuildOptions::default()).map(|(_, r)| r)
    }

    #[test]
    fn a_missing_font_is_the_source_of_the_text_objects_error() {
        let e = build(
            "7 1 1 -\nSPACING 0 SCALE 1 1 1 ORIENTATION 1 0 0 0 1 0 0 0 1 \
             FONT no-such-font.ppf ENCODING x.ppe\nAT 0 0 0 \"ab\"\n\n",
        )
        .expect_err("the font does not exist");
        let RenderError::SceneText {
            location,
            string,
            source,
        } = &e
        else {
            panic!("{e:?}")
        };
        assert_eq!((location.line, location.column), (18, 1));
        assert_eq!(location.file.to_str(), Some("s.sff"));
        assert_eq!(string, "ab");
        let TextError::FontNotFound { name, tried } = source.as_ref() else {
            panic!("{source:?}")
        };
        assert_eq!(name, "no-such-font.ppf");
        assert!(tried.iter().any(|p| p.ends_with("no-such-font.ppf")));
        assert_eq!(e.to_string(), "s.sff:18:1: text \"ab\"");
        let cause = e.source().expect("the font error is the source");
        assert!(
            cause
                .to_string()
                .starts_with("font file 'no-such-font.ppf' not found (looked for "),
            "{cause}"
        );
    }

    #[test]
    fn a_projective_transform_names_its_object() {
        // The sphere is on line 16, its transform's last row is not 0 0 0 w.
        let e = build("1 1 1 0 0 0 1\n65 0 1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1\n\n")
            .expect_err("a projective transform is refused");
        let RenderError::Object { location, kind } = &e else {
            panic!("{e:?}")
        };
        assert_eq!(*kind, ObjectError::BadTransform);
        assert_eq!((location.line, location.column), (16, 1));
        assert!(e
            .to_string()
            .starts_with("s.sff:16:1: the transform is singular"));
        assert!(e.source().is_none());
    }
}
