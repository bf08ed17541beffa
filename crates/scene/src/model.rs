//! The scene data model: what an SFF file says, parsed and checked, nothing resolved.
//!
//! Conventions used throughout:
//! - Coordinates are **world units** of the scene file unless a field says otherwise
//!   (patch/polygon/triangle vertices are stored raw, in their data file's units, next to the
//!   `origin` and `scale` that map them to world: `world = raw * scale + origin`, per component).
//! - Colours are linear RGB triples as written in the file (the original clamps some of them when
//!   it shades; the model keeps the file's numbers).
//! - Surface ids are **1-based**, as in the file: `surfaces[id - 1]`. Id 0 has a special meaning
//!   where allowed (see [`Object::surface`]).
//! - Every item carries the [`Location`] of the record that produced it, so later stages (font
//!   loading, rendering) can report errors against the scene file.

use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub use glam::DVec3;

/// A position in a source file: the file, a 1-based line and a 1-based column (in characters).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Location {
    /// The file as it was named (the scene path given to the reader, or a data file path
    /// relative to it); `<input>` for text parsed without a path.
    pub file: Arc<Path>,
    /// 1-based line number.
    pub line: u32,
    /// 1-based column, counted in Unicode characters.
    pub column: u32,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file.display(), self.line, self.column)
    }
}

/// A whole scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The scene file's path, if it was read from a file.
    pub path: Option<PathBuf>,
    /// The directory data files, fonts and encodings are looked up in first (the scene file's
    /// directory); `None` for text parsed without a path. See [`crate::resolve_data_file`].
    pub base_dir: Option<PathBuf>,
    /// Camera.
    pub view: View,
    /// Background colour (rays that hit nothing).
    pub background: DVec3,
    /// Ambient light colour.
    pub ambient: DVec3,
    /// Lights in file order.
    pub lights: Vec<Light>,
    /// Surfaces in file order; surface id `n` is `surfaces[n - 1]`.
    pub surfaces: Vec<Surface>,
    /// The top-level objects in file order. Lists and CSG nodes hold their children.
    pub objects: Vec<Object>,
    /// True when the file has a `Textures` section after the objects (the original reads it only
    /// in texture mode 2). Its textures are attached to their objects with
    /// [`TextureSource::Section`].
    pub has_texture_section: bool,
}

/// The camera, as written: the original builds a pinhole camera from these.
#[derive(Clone, Debug, PartialEq)]
pub struct View {
    /// Eye point, world units.
    pub eye: DVec3,
    /// Look-at point, world units.
    pub look: DVec3,
    /// Up vector (not necessarily normalised nor perpendicular to the gaze).
    pub up: DVec3,
    /// **Half** the horizontal field of view, degrees (0.5..=89.5). `30` means a 60° field.
    pub half_angle_x_deg: f64,
    /// **Half** the vertical field of view, degrees (0.5..=89.5).
    pub half_angle_y_deg: f64,
}

/// A light source.
#[derive(Clone, Debug, PartialEq)]
pub struct Light {
    /// What kind of light, with its kind-specific parameters.
    pub kind: LightKind,
    /// Position, world units.
    pub position: DVec3,
    /// Brightness per channel, absolute values of the file's numbers (may exceed 1).
    pub brightness: DVec3,
    /// Per channel (r, g, b): true when the file gave a negative brightness, which the original
    /// reads as "this channel does not fall off with distance". `brightness` holds the absolute
    /// values either way.
    pub no_attenuation: [bool; 3],
    /// The record.
    pub location: Location,
}

/// Kind-specific light parameters.
#[derive(Clone, Debug, PartialEq)]
pub enum LightKind {
    /// Type 1: a point light.
    Point,
    /// Type 2 ("directional" in the documents): a spot light at `position` pointing along
    /// `direction`; intensity `((cos θ − cos a) / (1 − cos a))^(1/factor)` inside the cone.
    Spot {
        /// Axis direction (not normalised).
        direction: DVec3,
        /// Cone angle `a`, degrees, as written.
        angle_deg: f64,
        /// Fall-off factor.
        factor: f64,
    },
    /// Type 3: a spherical light of `radius` sampled `samples` times.
    Extended {
        /// Radius, world units.
        radius: f64,
        /// Number of shadow samples.
        samples: u32,
    },
    /// Type 4: a parallelogram light spanned by `v1`, `v2` from `position`, sampled on a grid.
    Planar {
        /// First edge vector, world units.
        v1: DVec3,
        /// Second edge vector, world units.
        v2: DVec3,
        /// Samples along `v1`.
        samples1: u32,
        /// Samples along `v2`.
        samples2: u32,
    },
}

/// A surface (material), numbered from 1 in file order.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    /// The parameters as parsed.
    pub kind: SurfaceKind,
    /// The record.
    pub location: Location,
}

/// Surface parameters exactly as given (the renderer derives its shading model from them).
///
/// In both types the original treats a negative colour red as "emitter" and a negative colour
/// green as "casts no shadow", using the absolute values as the colour; the model keeps the sign.
#[derive(Clone, Debug, PartialEq)]
pub enum SurfaceKind {
    /// Type 1: `r g b  kd(rgb)  ks(rgb)  phong  metal  kt(rgb)` (15 numbers).
    Type1 {
        /// Colour (signs carry the flags described above).
        color: DVec3,
        /// Diffuse coefficients.
        diffuse: DVec3,
        /// Specular coefficients.
        specular: DVec3,
        /// Phong exponent.
        phong: f64,
        /// Metalness factor, 0..1.
        metal: f64,
        /// Transmission coefficients.
        transmission: DVec3,
    },
    /// Type 2: `r g b  smooth(rgb)  metal(rgb)  kt(rgb)` (13 numbers).
    Type2 {
        /// Colour (signs carry the flags described above).
        color: DVec3,
        /// Smoothness per channel, 0..1.
        smoothness: DVec3,
        /// Metalness per channel, 0..1.
        metalness: DVec3,
        /// Transmission coefficients.
        transmission: DVec3,
    },
}

/// A 4x4 object-to-world transform from `65` records, stored **row-major as written**:
/// `rows[i][j]` is the `(4*i + j + 1)`-th number after the object id.
///
/// Point convention (column vectors, translation in the last column):
/// ```text
/// [x' y' z' w']ᵀ = rows · [x y z 1]ᵀ,   world = (x'/w', y'/w', z'/w')
/// ```
/// so `x' = rows[0][0]·x + rows[0][1]·y + rows[0][2]·z + rows[0][3]`. Directions use the upper
/// 3x3 only. When several `65` records hit one object, the later one is applied **after** the
/// earlier ones: the stored matrix is `later · earlier` (this is the product the original
/// computes). Use [`Transform::transform_point`] / [`Transform::to_dmat4`] rather than indexing
/// by hand.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// The matrix, row-major as in the file.
    pub rows: [[f64; 4]; 4],
}

impl Transform {
    /// The identity.
    pub const IDENTITY: Transform = Transform {
        rows: [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
    };

    /// `self · first`: the transform that applies `first`, then `self`.
    pub fn after(&self, first: &Transform) -> Transform {
        let mut rows = [[0.0; 4]; 4];
        for (i, row) in rows.iter_mut().enumerate() {
            for (j, cell) in row.iter_mut().enumerate() {
                *cell = (0..4).map(|k| self.rows[i][k] * first.rows[k][j]).sum();
            }
        }
        Transform { rows }
    }

    /// Transforms a point (with the homogeneous divide; `w' = 0` gives non-finite values).
    pub fn transform_point(&self, p: DVec3) -> DVec3 {
        let r = &self.rows;
        let x = r[0][0] * p.x + r[0][1] * p.y + r[0][2] * p.z + r[0][3];
        let y = r[1][0] * p.x + r[1][1] * p.y + r[1][2] * p.z + r[1][3];
        let z = r[2][0] * p.x + r[2][1] * p.y + r[2][2] * p.z + r[2][3];
        let w = r[3][0] * p.x + r[3][1] * p.y + r[3][2] * p.z + r[3][3];
        if w == 1.0 {
            DVec3::new(x, y, z)
        } else {
            DVec3::new(x, y, z) / w
        }
    }

    /// Transforms a direction (upper 3x3 only; no normalisation). Normals need the inverse
    /// transpose, which is the renderer's business.
    pub fn transform_vector(&self, v: DVec3) -> DVec3 {
        let r = &self.rows;
        DVec3::new(
            r[0][0] * v.x + r[0][1] * v.y + r[0][2] * v.z,
            r[1][0] * v.x + r[1][1] * v.y + r[1][2] * v.z,
            r[2][0] * v.x + r[2][1] * v.y + r[2][2] * v.z,
        )
    }

    /// The same transform as a glam matrix for column vectors (`m * p`): glam stores columns, so
    /// this is the transpose of `rows` in memory.
    pub fn to_dmat4(&self) -> glam::DMat4 {
        glam::DMat4::from_cols_array_2d(&self.rows).transpose()
    }
}

/// One object of the scene tree.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    /// The geometry.
    pub kind: ObjectKind,
    /// 1-based surface id. `0` only where the format allows it: triangles (each triangle then
    /// names three surfaces of its own, [`Triangle::surfaces`]) and CSG/list nodes. On a CSG
    /// node the original uses a non-zero surface for every hit on the node (overriding the
    /// children's) and 0 as "children keep theirs".
    pub surface: u32,
    /// Refraction index of the object's inside (> 0; below 1 draws a warning for primitives).
    /// For CSG/list nodes the original reads a value below 1 as "none: children keep theirs";
    /// the model keeps the number.
    pub refraction: f64,
    /// Object-to-world transform composed from all `65` records that name this object; `None`
    /// when there were none (or all were the all-zero "null" matrix, which the original ignores).
    /// For a CSG/list node it applies to the whole subtree, on top of the children's own.
    pub transform: Option<Transform>,
    /// Textures attached to this object (`64` records and the Textures section), in file order.
    pub textures: Vec<Texture>,
    /// The object's record (for text: the `7` record).
    pub location: Location,
}

/// The geometry of an [`Object`].
#[derive(Clone, Debug, PartialEq)]
pub enum ObjectKind {
    /// Type 1: sphere.
    Sphere {
        /// Centre, world units.
        center: DVec3,
        /// Radius, world units.
        radius: f64,
    },
    /// Type 2: axis-aligned box (before the object's transform).
    Box {
        /// Centre, world units.
        center: DVec3,
        /// **Half** sizes along x, y, z, world units.
        half_size: DVec3,
    },
    /// Type 3: bicubic patches.
    Patches(PatchSet),
    /// Type 4: an open cone or cylinder (no caps). The file gives the **base first**.
    ConeCylinder {
        /// Base centre, world units.
        base: DVec3,
        /// Base radius, world units.
        base_radius: f64,
        /// Apex centre, world units.
        apex: DVec3,
        /// Apex radius, world units (equal to the base radius for a cylinder). Either radius
        /// may be 0 (a pointed cone), not both; the apex radius may exceed the base radius
        /// (the original refuses that; we accept it with a warning).
        apex_radius: f64,
    },
    /// Type 5: planar polygons.
    Polygons(PolygonSet),
    /// Type 6: triangles with vertex normals.
    Triangles(TriangleSet),
    /// Type 7: text, one run per `AT` command of the block.
    Text(Vec<TextRun>),
    /// `66`: a CSG node. Each operand may hold several objects: the original unions them.
    Csg {
        /// The operation.
        op: CsgOp,
        /// First operand (one or more objects, implicitly united).
        left: Vec<Object>,
        /// Second operand (one or more objects, implicitly united).
        right: Vec<Object>,
    },
    /// `67`: a list (grouping for bounding and transforms; not a solid).
    List(Vec<Object>),
}

/// CSG operation of a `66 0` record.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CsgOp {
    /// 0: union.
    Union,
    /// 1: difference, left minus right.
    Difference,
    /// 2: intersection.
    Intersection,
}

/// Bicubic patches of one `3` record (file or inline data).
///
/// The format (SFF.txt §2, and the original's reader, which reads exactly 12 indices per patch
/// line) describes each patch by **12** vertex indices, not 16: the boundary of a bicubic patch's
/// 4x4 control net. The indices are kept in file order; which net position each one is, and how
/// the 4 interior points follow, is the renderer's decision (see the README).
#[derive(Clone, Debug, PartialEq)]
pub struct PatchSet {
    /// Added to the scaled vertices, world units.
    pub origin: DVec3,
    /// Per-axis scale applied to the raw vertices.
    pub scale: DVec3,
    /// Raw vertices, in data-file units (`world = raw * scale + origin`).
    pub vertices: Vec<DVec3>,
    /// Per patch, 12 **0-based** indices into `vertices` (the file's are 1-based).
    pub patches: Vec<[u32; 12]>,
    /// Where the data came from.
    pub data: DataSource,
}

/// Polygons of one `5` record: each polygon becomes one object in the original.
#[derive(Clone, Debug, PartialEq)]
pub struct PolygonSet {
    /// Added to the scaled vertices, world units.
    pub origin: DVec3,
    /// Per-axis scale applied to the raw vertices.
    pub scale: DVec3,
    /// Raw vertices, in data-file units (`world = raw * scale + origin`).
    pub vertices: Vec<DVec3>,
    /// Per polygon, at least 3 **0-based** indices into `vertices`.
    pub polygons: Vec<Vec<u32>>,
    /// Where the data came from.
    pub data: DataSource,
}

/// Triangles of one `6` record.
#[derive(Clone, Debug, PartialEq)]
pub struct TriangleSet {
    /// Added to the scaled vertices, world units.
    pub origin: DVec3,
    /// Per-axis scale applied to the raw vertices (not to the normals).
    pub scale: DVec3,
    /// The triangles.
    pub triangles: Vec<Triangle>,
    /// Where the data came from.
    pub data: DataSource,
}

/// One triangle with vertex normals.
#[derive(Clone, Debug, PartialEq)]
pub struct Triangle {
    /// Raw vertices (`world = raw * scale + origin`).
    pub vertices: [DVec3; 3],
    /// Vertex normals as given (non-zero, not normalised).
    pub normals: [DVec3; 3],
    /// Per-vertex 1-based surface ids, present exactly when the object's surface is 0.
    pub surfaces: Option<[u32; 3]>,
}

/// Where the data of a patch/polygon/triangle/text object came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DataSource {
    /// `-`: inline, following the record in the scene file.
    Inline,
    /// A data file: the name as written and the path it was read from.
    File {
        /// The name as written in the scene.
        name: String,
        /// The path that was opened.
        path: PathBuf,
    },
}

/// One `AT` command of a text block, with the settings in force when it was read.
///
/// Layout rule of the original (the renderer may improve on it for fonts with metrics): with
/// `A`, `U`, `E` the normalised [`TextOrientation`] vectors, a glyph's local point `(u, v, w)`
/// (font units, `w` from 0 to `scale.z`) lands at `P + A·(u·sx) + U·(v·sy) + E·w`, `P` the pen;
/// the pen starts at `position` and moves `A·sx·(width + spacing)` after each glyph, `width` the
/// glyph's largest x; a space moves it `A·sx·(0.5 + spacing)`.
#[derive(Clone, Debug, PartialEq)]
pub struct TextRun {
    /// ORIENTATION in force: raw vectors as written (checked non-zero and independent).
    pub orientation: TextOrientation,
    /// SCALE in force: `x` and `y` multiply glyph units, `z` is the extrusion depth (world).
    pub scale: DVec3,
    /// SPACING in force: extra advance, glyph units.
    pub spacing: f64,
    /// FONT in force: the file name as written (resolve with [`crate::resolve_data_file`] and
    /// the project's `fonts/` directory).
    pub font: String,
    /// ENCODING in force: the file name as written.
    pub encoding: String,
    /// The `AT` position `P`, world units.
    pub position: DVec3,
    /// The string as written between the quotes.
    pub string: String,
    /// The string split into items.
    pub items: Vec<TextItem>,
    /// The `AT` command.
    pub location: Location,
}

/// The three ORIENTATION vectors, as written (not normalised).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextOrientation {
    /// Advance direction `A`.
    pub advance: DVec3,
    /// Up direction `U`.
    pub up: DVec3,
    /// Extrusion direction `E`.
    pub extrusion: DVec3,
}

/// One item of an `AT` string.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TextItem {
    /// A character, to be mapped through the encoding: its Unicode scalar value (for ASCII and
    /// Latin-1 text this equals the byte code the original used).
    Char(u32),
    /// `/name/`: a glyph by name, bypassing the encoding.
    Named(String),
    /// A space character (U+0020): advances `0.5 + spacing`, needs no glyph.
    Space,
}

/// A texture attached to an object.
#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    /// The kind, with its parameters.
    pub kind: TextureKind,
    /// The texture's 4x4 matrix as written (same layout as [`Transform`]); `None` for the
    /// all-zero matrix, which the original treats as "no transform". The original maps hit
    /// points into texture space with the **inverse** of this matrix.
    pub transform: Option<Transform>,
    /// Which mechanism declared it (the original honours one of them, by command-line mode).
    pub source: TextureSource,
    /// The texture record.
    pub location: Location,
}

/// Where a texture was declared.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TextureSource {
    /// A `64` record among the objects (the original's texture mode 1).
    Inline,
    /// A line of the Textures section (texture mode 2).
    Section,
}

/// A colour map reference of a texture (`-` in the file means "none": the texture's default).
#[derive(Clone, Debug, PartialEq)]
pub struct ColorMap {
    /// The file name as written.
    pub name: String,
    /// The 256 entries, 0..1 (the file's 0..255 divided by 255), if the file could be read; when
    /// it could not, the parser issued a warning and this is `None`.
    pub colors: Option<Vec<DVec3>>,
}

/// Every texture kind of RTrace 8.4.2 with its parameters, in file order.
#[derive(Clone, Debug, PartialEq)]
pub enum TextureKind {
    /// 0.
    Null,
    /// 1: alternates the object's surface with `surface` (1-based id).
    Checker {
        /// Second surface, 1-based id.
        surface: u32,
    },
    /// 2.
    Blotch {
        /// Scale, 0..1.
        scale: f64,
        /// Blotch surface, 1-based id.
        surface: u32,
        /// Optional colour map.
        color_map: Option<ColorMap>,
    },
    /// 3.
    Bump {
        /// Scale.
        scale: f64,
    },
    /// 4.
    Marble {
        /// Optional colour map.
        color_map: Option<ColorMap>,
    },
    /// 5: fractional Brownian motion colour.
    Fbm {
        /// Offset, 0..1.
        offset: f64,
        /// Scale.
        scale: f64,
        /// Omega, 0..1 (as written; the original uses `lambda^(-0.5 - omega)`).
        omega: f64,
        /// Lambda.
        lambda: f64,
        /// Threshold, 0..1.
        threshold: f64,
        /// Octaves.
        octaves: u32,
        /// Optional colour map.
        color_map: Option<ColorMap>,
    },
    /// 6: fBm bump. The original reads `offset scale omega lambda octaves` (the documents
    /// omit omega).
    FbmBump {
        /// Offset, 0..1.
        offset: f64,
        /// Scale.
        scale: f64,
        /// Omega, 0..1.
        omega: f64,
        /// Lambda.
        lambda: f64,
        /// Octaves.
        octaves: u32,
    },
    /// 7.
    Wood {
        /// Colour; `None` when the file gave a negative red (then no green/blue follow, and the
        /// original uses (0.5, 0.5, 0.35)).
        color: Option<DVec3>,
    },
    /// 8.
    Round {
        /// Scale, 0..1 (as written; the original uses `1 - scale`).
        scale: f64,
    },
    /// 9.
    Bozo {
        /// Turbulence.
        turbulence: f64,
        /// Optional colour map.
        color_map: Option<ColorMap>,
    },
    /// 10.
    Ripples {
        /// Frequency.
        frequency: f64,
        /// Phase.
        phase: f64,
        /// Scale.
        scale: f64,
    },
    /// 11.
    Waves {
        /// Frequency.
        frequency: f64,
        /// Phase.
        phase: f64,
        /// Scale.
        scale: f64,
    },
    /// 12.
    Spotted {
        /// Optional colour map.
        color_map: Option<ColorMap>,
    },
    /// 13.
    Dents {
        /// Scale.
        scale: f64,
    },
    /// 14.
    Agate {
        /// Optional colour map.
        color_map: Option<ColorMap>,
    },
    /// 15.
    Wrinkles {
        /// Scale.
        scale: f64,
    },
    /// 16.
    Granite {
        /// Optional colour map.
        color_map: Option<ColorMap>,
    },
    /// 17.
    Gradient {
        /// Turbulence.
        turbulence: f64,
        /// Direction (non-zero).
        direction: DVec3,
        /// Optional colour map.
        color_map: Option<ColorMap>,
    },
    /// 18.
    ImageMap {
        /// Turbulence.
        turbulence: f64,
        /// Mode as written (the original maps once when > 0, else tiles).
        mode: f64,
        /// Axis used for u: 0 = x, 1 = y, 2 = z (values outside 0..=2 are refused).
        u_axis: u8,
        /// Axis used for v (different from `u_axis`).
        v_axis: u8,
        /// Image file name as written (PIC or PPM in the original); not read by the parser.
        file: String,
    },
    /// 19.
    Gloss {
        /// Scale.
        scale: f64,
    },
    /// 20.
    Bump3 {
        /// Scale.
        scale: f64,
        /// Size.
        size: f64,
    },
}

impl TextureKind {
    /// The numeric type code of the format (0..=20).
    pub fn code(&self) -> u32 {
        match self {
            TextureKind::Null => 0,
            TextureKind::Checker { .. } => 1,
            TextureKind::Blotch { .. } => 2,
            TextureKind::Bump { .. } => 3,
            TextureKind::Marble { .. } => 4,
            TextureKind::Fbm { .. } => 5,
            TextureKind::FbmBump { .. } => 6,
            TextureKind::Wood { .. } => 7,
            TextureKind::Round { .. } => 8,
            TextureKind::Bozo { .. } => 9,
            TextureKind::Ripples { .. } => 10,
            TextureKind::Waves { .. } => 11,
            TextureKind::Spotted { .. } => 12,
            TextureKind::Dents { .. } => 13,
            TextureKind::Agate { .. } => 14,
            TextureKind::Wrinkles { .. } => 15,
            TextureKind::Granite { .. } => 16,
            TextureKind::Gradient { .. } => 17,
            TextureKind::ImageMap { .. } => 18,
            TextureKind::Gloss { .. } => 19,
            TextureKind::Bump3 { .. } => 20,
        }
    }

    /// The kind's name as the documents spell it (`"CHECKER"`, `"FBMBUMP"`, ...), for messages.
    pub fn name(&self) -> &'static str {
        texture_kind_name(self.code())
    }
}

/// The document's name of texture type `code`, `"UNKNOWN"` outside 0..=20.
pub fn texture_kind_name(code: u32) -> &'static str {
    const NAMES: [&str; 21] = [
        "NULL", "CHECKER", "BLOTCH", "BUMP", "MARBLE", "FBM", "FBMBUMP", "WOOD", "ROUND", "BOZO",
        "RIPPLES", "WAVES", "SPOTTED", "DENTS", "AGATE", "WRINKLES", "GRANITE", "GRADIENT",
        "IMAGEMAP", "GLOSS", "BUMP3",
    ];
    NAMES.get(code as usize).copied().unwrap_or("UNKNOWN")
}

impl Scene {
    /// Visits every object of the tree, depth first, parents before children.
    pub fn walk<'a>(&'a self, f: &mut impl FnMut(&'a Object)) {
        fn go<'a>(o: &'a Object, f: &mut impl FnMut(&'a Object)) {
            f(o);
            match &o.kind {
                ObjectKind::Csg { left, right, .. } => {
                    left.iter().chain(right.iter()).for_each(|c| go(c, f))
                }
                ObjectKind::List(children) => children.iter().for_each(|c| go(c, f)),
                _ => {}
            }
        }
        self.objects.iter().for_each(|o| go(o, f));
    }
}
