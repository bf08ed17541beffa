//! Axis-aligned box (SFF object 2, "parallelepiped", given by centre and half sizes).

use glam::DVec3;

use super::{CuboidFace, Hit, Leaf, LocalHit, LocalSurface, MaterialId, Shape};
use crate::geometry::{robust, Aabb, Ray};

/// An axis-aligned box in object space; its hits carry their face ([`LocalHit::Face`]).
#[derive(Clone, Debug)]
pub struct Cuboid {
    min: DVec3,
    max: DVec3,
    material: MaterialId,
}

impl Cuboid {
    /// A box by centre and half sizes (all positive, checked by the builder).
    pub fn new(center: DVec3, half: DVec3, material: MaterialId) -> Self {
        Cuboid {
            min: center - half,
            max: center + half,
            material,
        }
    }

    /// Entry and exit parameters with their faces.
    #[inline]
    fn slabs(&self, ray: &Ray) -> Option<((f64, CuboidFace), (f64, CuboidFace))> {
        let mut t0 = f64::NEG_INFINITY;
        let mut t1 = f64::INFINITY;
        let mut f0 = CuboidFace {
            axis: 0,
            is_max: false,
        };
        let mut f1 = f0;
        for k in 0..3 {
            let o = ray.origin[k];
            let d = ray.dir[k];
            if d == 0.0 {
                if o < self.min[k] || o > self.max[k] {
                    return None;
                }
                continue;
            }
            let inv = 1.0 / d;
            let (mut a, mut b) = ((self.min[k] - o) * inv, (self.max[k] - o) * inv);
            let axis = k as u8;
            let (mut fa, mut fb) = (
                CuboidFace {
                    axis,
                    is_max: false,
                },
                CuboidFace { axis, is_max: true },
            );
            if a > b {
                std::mem::swap(&mut a, &mut b);
                std::mem::swap(&mut fa, &mut fb);
            }
            if a > t0 {
                t0 = a;
                f0 = fa;
            }
            if b < t1 {
                t1 = b;
                f1 = fb;
            }
        }
        (t0 <= t1).then_some(((t0, f0), (t1, f1)))
    }
}

impl Shape for Cuboid {
    fn bounds(&self) -> Aabb {
        Aabb::new(self.min, self.max).padded(0.0)
    }

    fn intersect<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64) -> Option<Hit<'a>> {
        let ((t0, f0), (t1, f1)) = self.slabs(ray)?;
        let hit =
            |t, entering, face| Hit::new(t, entering, self as &dyn Leaf, LocalHit::Face(face));
        if t0 > t_min && t0 < t_max {
            Some(hit(t0, true, f0))
        } else if t1 > t_min && t1 < t_max {
            Some(hit(t1, false, f1))
        } else {
            None
        }
    }

    fn intersect_all<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64, out: &mut Vec<Hit<'a>>) {
        if let Some(((t0, f0), (t1, f1))) = self.slabs(ray) {
            for (t, entering, face) in [(t0, true, f0), (t1, false, f1)] {
                if t > t_min && t < t_max {
                    out.push(Hit::new(t, entering, self, LocalHit::Face(face)));
                }
            }
        }
    }

    fn contains(&self, p: DVec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>()
    }
}

impl Leaf for Cuboid {
    fn surface(&self, ray: &Ray, hit: &Hit) -> LocalSurface {
        let LocalHit::Face(CuboidFace { axis, is_max }) = hit.local else {
            unreachable!("a cuboid's hits carry their face")
        };
        let axis = usize::from(axis);
        let mut p = ray.at(hit.t);
        let mut p_err = robust::ray_point_error(ray, hit.t, robust::gamma(3));
        // The face coordinate is known exactly.
        p[axis] = if is_max {
            self.max[axis]
        } else {
            self.min[axis]
        };
        p_err[axis] = 0.0;
        let mut n = DVec3::ZERO;
        n[axis] = if is_max { 1.0 } else { -1.0 };
        LocalSurface {
            p,
            p_err,
            ng: n,
            ns: n,
        }
    }

    fn material(&self) -> MaterialId {
        self.material
    }

    fn is_convex(&self) -> bool {
        true
    }
}
