//! From a parsed SFF scene to a [`World`]: materials, lights, camera, and every object as
//! shapes with transforms flattened down to the leaves.

mod objects;

use std::collections::HashMap;
use std::sync::Arc;

use glam::DVec3;
use prismtext_scene as sff;

use crate::accel::Bvh;
use crate::camera::Camera;
use crate::error::BuildWarning;
use crate::light::{Falloff, Light, LightKind};
use crate::material::{Material, Rgb, Surface};
use crate::picture::srgb_decode;
use crate::shape::MaterialId;
use crate::text::FontLibrary;
use crate::texture::{Texture, TextureTables};
use crate::world::World;
use crate::RenderError;

/// Options of the scene conversion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BuildOptions {
    /// Linear workflow: colours of the scene are taken as sRGB-encoded and decoded to linear
    /// (pair with [`crate::picture::Encoding::Srgb`] on output).
    pub srgb: bool,
    /// Each bicubic patch becomes `2 n²` triangles.
    pub patch_subdivisions: usize,
    /// Back faces of polygons and triangles (RTrace's `b`).
    pub back_faces: BackFaces,
    /// Text objects use their fonts' advance widths and kerning (prismtext's metrics extension)
    /// instead of RTrace's rule (each glyph advances by its largest x plus SPACING).
    pub font_metrics: bool,
}

/// What happens to polygons and triangles seen from behind (RTrace's `b`; a polygon's front is
/// the side of its first three vertices' normal, a triangle's that of its vertex normals).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BackFaces {
    /// `b0` (default): both sides are visible and lit.
    #[default]
    Keep,
    /// `b1`: every ray (shadow rays included) passes through a face it sees from behind.
    Cull,
    /// `b2`: faces turned away from the gaze direction are dropped when the scene is read.
    Discard,
}

impl Default for BuildOptions {
    fn default() -> Self {
        BuildOptions {
            srgb: false,
            patch_subdivisions: 16,
            back_faces: BackFaces::Keep,
            font_metrics: false,
        }
    }
}

/// What the conversion found worth saying, and counts for statistics.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BuildReport {
    /// Warnings, in scene order.
    pub warnings: Vec<BuildWarning>,
    /// Glyph prisms placed.
    pub glyph_instances: usize,
    /// Distinct glyph figures prepared (shared by the instances).
    pub distinct_glyphs: usize,
    /// Memory of the prepared figures, bytes.
    pub figure_bytes: usize,
}

/// Converts a scene. Fonts and encodings are looked up through `fonts`.
pub fn build_world(
    scene: &sff::Scene,
    fonts: &mut FontLibrary,
    opts: &BuildOptions,
) -> Result<(World, BuildReport), RenderError> {
    let col = |c: DVec3| -> Rgb {
        if opts.srgb {
            Rgb::new(
                srgb_decode(c.x.clamp(0.0, 1.0)),
                srgb_decode(c.y.clamp(0.0, 1.0)),
                srgb_decode(c.z.clamp(0.0, 1.0)),
            )
        } else {
            c
        }
    };
    let v = &scene.view;
    let camera = Camera::new(v.eye, v.look, v.up, v.half_angle_x_deg, v.half_angle_y_deg).ok_or_else(|| {
        RenderError::View {
            file: scene.path.clone(),
            reason: "eye equals look point, up is parallel to the gaze, or a view angle is outside (0, 90) degrees",
        }
    })?;
    let lights = scene
        .lights
        .iter()
        .map(|l| {
            let kind = match &l.kind {
                sff::LightKind::Point => LightKind::Point,
                sff::LightKind::Spot {
                    direction,
                    angle_deg,
                    factor,
                } => LightKind::Spot {
                    direction: direction.try_normalize().unwrap_or(DVec3::NEG_Y),
                    cos_angle: angle_deg.to_radians().cos(),
                    factor: *factor,
                },
                sff::LightKind::Extended { radius, samples } => LightKind::Extended {
                    radius: *radius,
                    samples: (*samples).max(1),
                },
                sff::LightKind::Planar {
                    v1,
                    v2,
                    samples1,
                    samples2,
                } => LightKind::Planar {
                    u: *v1,
                    v: *v2,
                    n_u: (*samples1).max(1),
                    n_v: *samples2,
                },
            };
            let sign = |off: bool| if off { -1.0 } else { 1.0 };
            let [nr, ng, nb] = l.no_attenuation;
            let b = l.brightness * Rgb::new(sign(nr), sign(ng), sign(nb));
            // Brightness may exceed 1: decode each channel's fraction only in linear mode.
            let b = if opts.srgb {
                Rgb::new(
                    b.x.signum() * lin(b.x.abs()),
                    b.y.signum() * lin(b.y.abs()),
                    b.z.signum() * lin(b.z.abs()),
                )
            } else {
                b
            };
            Light::new(l.position, b, kind)
        })
        .collect();
    // Colours keep their signs (the emitter and no-shadow flags) through the decoding.
    let signed = |c: DVec3| -> Rgb {
        let d = col(c.abs());
        Rgb::new(d.x.copysign(c.x), d.y.copysign(c.y), d.z.copysign(c.z))
    };
    let surfaces: Vec<Surface> = scene
        .surfaces
        .iter()
        .map(|s| match &s.kind {
            sff::SurfaceKind::Type1 {
                color,
                diffuse,
                specular,
                phong,
                metal,
                transmission,
            } => Surface::type1(
                signed(*color),
                *diffuse,
                *specular,
                *phong,
                *metal,
                *transmission,
            ),
            sff::SurfaceKind::Type2 {
                color,
                smoothness,
                metalness,
                transmission,
            } => Surface::type2(signed(*color), *smoothness, *metalness, *transmission),
        })
        .collect();
    let scene_dir = scene
        .path
        .as_deref()
        .and_then(|p| p.parent())
        .unwrap_or(std::path::Path::new("."))
        .to_path_buf();
    let gaze = v.look - v.eye;
    let mut ctx = objects::Context {
        gaze,
        surfaces: &surfaces,
        materials: Vec::new(),
        material_ids: HashMap::new(),
        texture_lists: Vec::new(),
        fonts,
        opts,
        report: BuildReport::default(),
        prepared: HashMap::new(),
        scene_dir: &scene_dir,
    };
    let mut shapes = Vec::new();
    for o in &scene.objects {
        shapes.extend(ctx.object(o, None, &objects::Inherited::default())?);
    }
    let (n, bytes) = ctx.fonts.prepared();
    let mut report = ctx.report;
    report.distinct_glyphs = n;
    report.figure_bytes = bytes;
    let materials = ctx.materials;
    let world = World {
        camera,
        background: col(scene.background),
        ambient: col(scene.ambient),
        lights,
        materials,
        surfaces,
        texture_tables: TextureTables::for_scene(scene),
        root: Bvh::new(shapes),
        falloff: Falloff::rtrace((v.look - v.eye).length()),
    };
    Ok((world, report))
}

fn lin(v: f64) -> f64 {
    if v <= 1.0 {
        srgb_decode(v)
    } else {
        v
    }
}

/// Material ids are dense indices into the world's table; one per (surface, refraction,
/// texture list) triple.
pub(crate) type MaterialTable = HashMap<(u32, u64, usize), MaterialId>;

pub(crate) fn push_material(
    materials: &mut Vec<Material>,
    ids: &mut MaterialTable,
    surfaces: &[Surface],
    surface: u32,
    ior: f64,
    textures: Option<(usize, Arc<[Texture]>)>,
) -> Option<MaterialId> {
    let key = (
        surface,
        ior.to_bits(),
        textures.as_ref().map_or(usize::MAX, |t| t.0),
    );
    if let Some(&id) = ids.get(&key) {
        return Some(id);
    }
    let s = *surfaces.get((surface as usize).checked_sub(1)?)?;
    let id = MaterialId(materials.len() as u32);
    let mut m = Material::plain(s, if ior > 0.0 { ior } else { 1.0 });
    if let Some((_, list)) = textures {
        m.textures = list;
    }
    materials.push(m);
    ids.insert(key, id);
    Some(id)
}
