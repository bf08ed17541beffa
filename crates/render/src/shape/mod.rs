//! The shape contract and every primitive, one file each.
//!
//! Two traits. Every primitive and aggregate is a [`Shape`]: it answers the ray queries, the
//! cheap ones first: [`Shape::intersect`] returns a small [`Hit`] (distance, entering flag,
//! which leaf, the leaf's typed [`LocalHit`] payload); CSG needs every crossing of a ray with a
//! solid: [`Shape::intersect_all`]. Aggregates (the BVH, CSG nodes, transforms) are shapes, so
//! they nest. Only a primitive is a [`Leaf`]: hits name leaves, never aggregates, and only the
//! nearest hit is turned into a full [`SurfacePoint`] (point, error bound, normals, material)
//! through [`Hit::surface`], which asks the leaf.

use glam::DVec3;
use prismtext_prism::HitPart;

use crate::geometry::{robust, Aabb, Affine, Ray};

mod cone;
mod csg;
mod cuboid;
mod glyph;
mod patch;
mod polygon;
mod sphere;
mod transformed;
mod triangle;

pub use cone::Cone;
pub use csg::{Csg, CsgOp};
pub use cuboid::Cuboid;
pub use glyph::GlyphPrism;
pub use patch::BicubicPatch;
pub use polygon::Polygon;
pub use sphere::Sphere;
pub use transformed::Transformed;
pub use triangle::Triangle;

/// Index into the world's material table.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct MaterialId(pub u32);

/// What a leaf keeps in a [`Hit`] to compute its surface later, one variant per kind of leaf
/// that needs more than the point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum LocalHit {
    /// Nothing: the point says everything (spheres, cones, polygons).
    #[default]
    None,
    /// A [`Cuboid`]'s face.
    Face(CuboidFace),
    /// A [`Triangle`]'s barycentric coordinates: the weights of its second and third vertex.
    Barycentric {
        /// Weight of the second vertex.
        u: f64,
        /// Weight of the third vertex.
        v: f64,
    },
    /// The part of a [`GlyphPrism`] hit.
    Prism(HitPart),
}

/// A face of a [`Cuboid`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CuboidFace {
    /// The axis the face is perpendicular to (0, 1, 2).
    pub axis: u8,
    /// The face at the box's largest coordinate on that axis (else its smallest).
    pub is_max: bool,
}

/// The cheap result of a ray query.
#[derive(Clone, Copy)]
pub struct Hit<'a> {
    /// Ray parameter (units of the ray's direction; the same in object and world space).
    pub t: f64,
    /// Whether the ray goes from outside to inside the (possibly complemented) solid here.
    pub entering: bool,
    /// The surface belongs to the complement of its solid (second operand of a CSG
    /// difference): its outward normal is reversed.
    pub flipped: bool,
    /// The leaf that produced the hit and computes its surface.
    pub leaf: &'a dyn Leaf,
    /// The leaf's object-to-world transform, when it has one (transforms are flattened at
    /// build time so that at most one lies between the world and a leaf).
    pub xf: Option<&'a Affine>,
    /// Leaf-specific data.
    pub local: LocalHit,
}

impl std::fmt::Debug for Hit<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Hit")
            .field("t", &self.t)
            .field("entering", &self.entering)
            .field("flipped", &self.flipped)
            .field("local", &self.local)
            .finish()
    }
}

impl<'a> Hit<'a> {
    /// A hit of `leaf` with no transform and no flip.
    pub fn new(t: f64, entering: bool, leaf: &'a dyn Leaf, local: LocalHit) -> Self {
        Hit {
            t,
            entering,
            flipped: false,
            leaf,
            xf: None,
            local,
        }
    }

    /// Full surface details in world space for the world ray that produced this hit.
    pub fn surface(&self, world_ray: &Ray) -> SurfacePoint {
        let s = match self.xf {
            None => self.leaf.surface(world_ray, self),
            Some(xf) => {
                let local = xf.inv_ray(world_ray);
                let s = self.leaf.surface(&local, self);
                let p = xf.point(s.p);
                // Error of the mapped point: the mapped local error plus the rounding of the map.
                let lin = xf.linear;
                let abs_lin =
                    glam::DMat3::from_cols(lin.x_axis.abs(), lin.y_axis.abs(), lin.z_axis.abs());
                let p_err = abs_lin * s.p_err
                    + (abs_lin * s.p.abs() + xf.translation.abs()) * robust::gamma(4);
                LocalSurface {
                    p,
                    p_err,
                    ng: xf.normal(s.ng),
                    ns: xf.normal(s.ns),
                }
            }
        };
        let (ng, ns) = if self.flipped {
            (-s.ng, -s.ns)
        } else {
            (s.ng, s.ns)
        };
        SurfacePoint {
            p: s.p,
            p_err: s.p_err,
            ng,
            ns,
            material: self.leaf.material(),
        }
    }
}

/// The answer of [`Shape::occluder`].
#[derive(Clone, Copy)]
pub enum Occlusion<'a> {
    /// Nothing blocks the ray.
    Clear,
    /// The shape itself blocks it.
    Blocked,
    /// This member of an aggregate blocks it.
    By(&'a dyn Shape),
}

impl<'a> Occlusion<'a> {
    /// The shape that blocks the ray, `shape` being the one asked: a member of an aggregate
    /// (a primitive, or a CSG node or transform as a whole), or `shape` itself.
    #[inline]
    pub fn blocker(self, shape: &'a dyn Shape) -> Option<&'a dyn Shape> {
        match self {
            Occlusion::Clear => None,
            Occlusion::Blocked => Some(shape),
            Occlusion::By(leaf) => Some(leaf),
        }
    }
}

/// Surface details in the leaf's own space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocalSurface {
    /// The hit point.
    pub p: DVec3,
    /// Absolute error bound of `p`, per axis (see [`crate::geometry::robust`]).
    pub p_err: DVec3,
    /// Unit geometric normal, pointing out of the solid (for open surfaces: a fixed side).
    pub ng: DVec3,
    /// Unit shading normal, on the same side as `ng` (interpolated normals of triangles).
    pub ns: DVec3,
}

/// Surface details in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    /// The hit point, world units.
    pub p: DVec3,
    /// Absolute error bound of `p`, per axis, world units.
    pub p_err: DVec3,
    /// Unit geometric normal (outward).
    pub ng: DVec3,
    /// Unit shading normal (outward side).
    pub ns: DVec3,
    /// The leaf's material.
    pub material: MaterialId,
}

/// The ray queries of every primitive and aggregate.
pub trait Shape: Send + Sync {
    /// A conservative bounding box in the space of the rays it is asked about (its parent's).
    fn bounds(&self) -> Aabb;

    /// The nearest hit with `t` in `(t_min, t_max)`.
    fn intersect<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64) -> Option<Hit<'a>>;

    /// Whether any hit lies in `(t_min, t_max)` (shadow rays). May stop at the first found.
    fn occluded(&self, ray: &Ray, t_min: f64, t_max: f64) -> bool {
        self.intersect(ray, t_min, t_max).is_some()
    }

    /// [`Shape::occluded`], naming the blocking leaf when this is an aggregate (shadow rays
    /// remember it and test it first next time).
    fn occluder<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64) -> Occlusion<'a> {
        if self.occluded(ray, t_min, t_max) {
            Occlusion::Blocked
        } else {
            Occlusion::Clear
        }
    }

    /// Appends every crossing with `t` in `(t_min, t_max)`, in increasing `t` (CSG). For a
    /// closed solid the crossings alternate entering and leaving.
    fn intersect_all<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64, out: &mut Vec<Hit<'a>>);

    /// Whether a point lies inside the solid (always false for open surfaces).
    fn contains(&self, p: DVec3) -> bool;

    /// Bytes of memory owned by this shape (shared data counted by its owner).
    fn memory_bytes(&self) -> usize;

    /// Number of leaf primitives inside (1 for a leaf).
    fn leaf_count(&self) -> usize {
        1
    }
}

/// A primitive: the hits it produces name it, and it turns them into surface points.
pub trait Leaf: Shape {
    /// Surface details of a hit this leaf produced (its [`Hit::local`] is this leaf's own
    /// variant); `ray` is in the leaf's own space.
    fn surface(&self, ray: &Ray, hit: &Hit) -> LocalSurface;

    /// The leaf's material.
    fn material(&self) -> MaterialId;

    /// One material per vertex, blended with the hit's barycentric weights (triangles whose
    /// SFF surface is 0); `None` for one material.
    fn vertex_materials(&self) -> Option<[MaterialId; 3]> {
        None
    }

    /// Whether the leaf is flat (a polygon or triangle): a ray leaving its surface cannot meet
    /// it again.
    fn is_flat(&self) -> bool {
        false
    }
}
