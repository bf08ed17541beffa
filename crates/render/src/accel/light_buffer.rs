//! A light buffer (Haines & Greenberg 1986) for a point or spot light, or an eye buffer for the
//! camera rays (the same cells around the eye; Weghorst, Hooper & Greenberg 1984): a cube of
//! direction cells around the light, each listing the scene members whose bounding box can be
//! seen from the light through it. A shadow ray toward the light only needs the members of the cell its
//! origin lies in: every point of the ray's segment is seen from the light in the same
//! direction, so whatever blocks it is listed there. Most shadow rays meet an empty or short
//! list instead of descending the BVH.
//!
//! Faces: `+x, −x, +y, −y, +z, −z`. On face `(a, s)` (major axis `a`, sign `s`) a direction `d`
//! from the light with `s · d[a] ≥ |d[b]|, |d[c]|` has coordinates `u = d[b] / (s d[a])`,
//! `v = d[c] / (s d[a])` in `[−1, 1]`. Only points with depth `z = s (p − light)[a]` at least
//! `|p − light| / √3` can be seen on a face, so a box (at distance `near` from the light) is
//! clipped to depths `z ≥ near / √3`; all its corners are then in front of the face, and it
//! projects inside the rectangle of its corners' coordinates (central projection keeps convex
//! hulls, and the extremes of `c / z` over a box are at its corners). A box holding the light
//! is listed everywhere. Rectangles are padded by far more than the rounding of the
//! projections.
//!
//! Each (cell, member) pair also keeps a lower bound on the distance from the centre to any
//! point of the member's box seen through that cell (a point at depth `z` in direction
//! `(u, v)` of a face is `z √(1 + u² + v²)` away), and a cell's list is sorted by it: a query
//! stops at the first member too far away. Per cell this bound is much tighter than the
//! distance to the box: a wall behind the text is near the eye straight ahead, but not through
//! the cells looking at the text's edges, and is tried after the glyphs there.
//!
//! A member seen through more than a quarter of a face's cells (a wall, a ground plane) is
//! kept out of that face's cells, in a short per-face list tried after the cell's own; a face
//! whose cells would list nothing else stores no cells at all.
//!
//! Memory per buffer: `n²` cell starts per face that stores cells (4 bytes each,
//! `n = 8 √members` clamped to 8..=512) and 8 bytes per (cell, member) pair; the members'
//! boxes are shared by all buffers of a scene. In the 2,165-glyph benchmark one face of
//! 372² cells (0.55 MB of starts) per buffer. With `4 √members` cells and the wall in every
//! cell of five faces the buffers cost 1,000 more page faults and 2.5% more instructions.

use glam::DVec3;

use crate::geometry::{Aabb, Ray};
use crate::shape::{Hit, Shape};

use super::wide::f32_down;
use super::Nearest;

/// Padding of the projected rectangles, face units.
const PAD: f64 = 1e-9;

/// Cells along a face edge per square root of the member count.
const CELLS_PER_SQRT_MEMBER: f64 = 8.0;

/// Largest number of cells along a face edge.
const MAX_N: usize = 512;

/// Direction cells around one light, listing members of an aggregate by index.
pub struct LightBuffer {
    position: DVec3,
    /// Cells along each face edge.
    n: usize,
    /// `n / 2` (face coordinate `u` maps to cell `(u + 1) n / 2`).
    half: f64,
    /// Cell `(face, i, j)` lists `entries[start[k] .. start[k + 1]]`,
    /// `k = face_first[face] + j n + i`, in increasing [`Entry::near2`].
    start: Vec<u32>,
    /// Index of each face's first cell; `u32::MAX` for a face whose cells list no member (its
    /// cells are not stored: a light above a text block sees it through one or two faces).
    face_first: [u32; 6],
    /// Per face: the members seen through more than a quarter of its cells (a ground plane, a
    /// back wall), each with its box's squared distance. They are kept out of the cells (a
    /// wall would be in every cell of five faces) and tried after a cell's own members.
    wide: [Vec<Entry>; 6],
    entries: Vec<Entry>,
}

/// A member listed in a cell.
#[derive(Clone, Copy, Debug)]
pub struct Entry {
    /// The member's index.
    pub id: u32,
    /// A lower bound on the squared distance from the centre to the points of the member's box
    /// seen through the cell (rounded down to f32). A shadow ray's segment lies within
    /// `|origin − light|` of the light, so members at least that far cannot block it; a camera
    /// ray's hit at `t` is `t |dir|` from the eye.
    pub near2: f32,
}

/// The cells of one face in which a member's box may be seen, while a buffer is built.
struct FaceRect {
    member: u32,
    face: u8,
    /// Cell columns and rows, inclusive.
    i: (u16, u16),
    j: (u16, u16),
    /// The smallest depth of the box's visible part, squared.
    z2: f64,
    /// The box's squared distance from the centre.
    near2: f64,
}

impl FaceRect {
    fn for_each_cell(&self, n: usize, face_first: &[u32; 6], mut f: impl FnMut(usize)) {
        let first = face_first[self.face as usize] as usize;
        for j in self.j.0 as usize..=self.j.1 as usize {
            for i in self.i.0 as usize..=self.i.1 as usize {
                f(first + j * n + i);
            }
        }
    }
}

/// The other two axes of a face's major axis.
const OTHER: [(usize, usize); 3] = [(1, 2), (2, 0), (0, 1)];

impl LightBuffer {
    /// Builds the buffer of a light at `position` over members with these world boxes.
    pub fn new(position: DVec3, bounds: &[Aabb]) -> Self {
        let n = (((bounds.len() as f64).sqrt() * CELLS_PER_SQRT_MEMBER).ceil() as usize)
            .clamp(8, MAX_N);
        let near2: Vec<f64> = bounds
            .iter()
            .map(|b| {
                let d = (b.min - position).max(position - b.max).max(DVec3::ZERO);
                if b.is_empty() {
                    f64::INFINITY
                } else {
                    d.length_squared()
                }
            })
            .collect();
        // Members nearest the light first, so that a query can stop at the first one too far.
        let mut order: Vec<u32> = (0..bounds.len() as u32).collect();
        order.sort_by(|&a, &b| near2[a as usize].total_cmp(&near2[b as usize]));
        // The smallest u² over the face coordinates of cell i (widened far beyond rounding).
        let u_min2: Vec<f64> = (0..n)
            .map(|i| {
                let (a, b) = (
                    i as f64 * (2.0 / n as f64) - 1.0 - 1e-6,
                    (i + 1) as f64 * (2.0 / n as f64) - 1.0 + 1e-6,
                );
                let u = if a <= 0.0 && b >= 0.0 {
                    0.0
                } else {
                    a.abs().min(b.abs())
                };
                u * u
            })
            .collect();
        let cell_of = |u: f64| cell_index((u + 1.0) * (0.5 * n as f64), n);
        // Each member's cell rectangle on each face that sees it, in member order, or its
        // entry in the face's wide members.
        let mut rects: Vec<FaceRect> = Vec::new();
        let mut wide: [Vec<Entry>; 6] = Default::default();
        for &m in &order {
            let b = &bounds[m as usize];
            if b.is_empty() {
                continue;
            }
            let near = near2[m as usize].sqrt();
            for (face, face_wide) in wide.iter_mut().enumerate() {
                let (a, s) = (face / 2, if face % 2 == 0 { 1.0 } else { -1.0 });
                let (ob, oc) = OTHER[a];
                let (lo, hi) = (b.min - position, b.max - position);
                // The box's depth range in front of the face.
                let (z_lo, z_hi) = if s > 0.0 {
                    (lo[a], hi[a])
                } else {
                    (-hi[a], -lo[a])
                };
                if z_hi <= 0.0 {
                    continue;
                }
                let (i0, i1, j0, j1, z_min) = if near == 0.0 || !near.is_finite() {
                    // The box holds the light (or is unbounded): every direction.
                    (0, n - 1, 0, n - 1, 0.0)
                } else {
                    // A point seen on this face has |c_b|, |c_c| <= z, so |c| <= sqrt(3) z, and
                    // every point of the box is at least `near` from the light: only its part
                    // with z >= near / sqrt(3) can be seen here (a little less, for rounding).
                    let z_min = z_lo.max(near * (0.999_999 / 3f64.sqrt()));
                    if z_min > z_hi {
                        continue;
                    }
                    let (mut u0, mut u1, mut v0, mut v1) = (
                        f64::INFINITY,
                        f64::NEG_INFINITY,
                        f64::INFINITY,
                        f64::NEG_INFINITY,
                    );
                    for z in [z_min, z_hi] {
                        for cb in [lo[ob], hi[ob]] {
                            u0 = u0.min(cb / z);
                            u1 = u1.max(cb / z);
                        }
                        for cc in [lo[oc], hi[oc]] {
                            v0 = v0.min(cc / z);
                            v1 = v1.max(cc / z);
                        }
                    }
                    let pad_u = PAD * (1.0 + u0.abs().max(u1.abs()));
                    let pad_v = PAD * (1.0 + v0.abs().max(v1.abs()));
                    if !(u0 - pad_u <= 1.0
                        && u1 + pad_u >= -1.0
                        && v0 - pad_v <= 1.0
                        && v1 + pad_v >= -1.0)
                    {
                        continue;
                    }
                    (
                        cell_of(u0 - pad_u),
                        cell_of(u1 + pad_u),
                        cell_of(v0 - pad_v),
                        cell_of(v1 + pad_v),
                        z_min,
                    )
                };
                let near2 = if near.is_finite() { near * near } else { 0.0 };
                if (i1 - i0 + 1) * (j1 - j0 + 1) > n * n / 4 {
                    // The bound over the whole rectangle: its smallest u² and v².
                    let min2 = |a: usize, b: usize| {
                        u_min2[a..=b].iter().copied().fold(f64::INFINITY, f64::min)
                    };
                    let bound = (z_min * z_min * (1.0 + min2(i0, i1) + min2(j0, j1))).max(near2);
                    face_wide.push(Entry {
                        id: m,
                        near2: f32_down(bound * (1.0 - 1e-9)),
                    });
                    continue;
                }
                rects.push(FaceRect {
                    member: m,
                    face: face as u8,
                    i: (i0 as u16, i1 as u16),
                    j: (j0 as u16, j1 as u16),
                    z2: z_min * z_min,
                    near2,
                });
            }
        }
        // Cells are filled by counting (no list of pairs is ever held): `start[c]` first
        // counts cell c's members, then becomes the end of its list, and filling from the last
        // rectangle backwards moves it down to the list's start, the lists in member order.
        let mut face_first = [u32::MAX; 6];
        let mut cells = 0;
        for (face, first) in face_first.iter_mut().enumerate() {
            if rects.iter().any(|r| r.face as usize == face) {
                *first = cells as u32;
                cells += n * n;
            }
        }
        let mut start = vec![0u32; cells + 1];
        for r in &rects {
            r.for_each_cell(n, &face_first, |c| start[c] += 1);
        }
        let mut total = 0;
        for s in start.iter_mut() {
            total += *s;
            *s = total;
        }
        let mut entries = vec![Entry { id: 0, near2: 0.0 }; total as usize];
        for r in rects.iter().rev() {
            let (i0, i1) = (r.i.0 as usize, r.i.1 as usize);
            for j in r.j.0 as usize..=r.j.1 as usize {
                let zv2 = r.z2 * (1.0 + u_min2[j]);
                let row = face_first[r.face as usize] as usize + j * n;
                for (i, &um2) in u_min2.iter().enumerate().take(i1 + 1).skip(i0) {
                    // Seen through this cell, a box point at depth z >= z_min is
                    // z √(1 + u² + v²) away; never less than the box's distance either.
                    let bound = (zv2 + r.z2 * um2).max(r.near2) * (1.0 - 1e-9);
                    let c = row + i;
                    start[c] -= 1;
                    entries[start[c] as usize] = Entry {
                        id: r.member,
                        near2: f32_down(bound),
                    };
                }
            }
        }
        // Each cell's list by its own bound (stable: ties keep the box-distance order).
        for c in 0..cells {
            let list = &mut entries[start[c] as usize..start[c + 1] as usize];
            if list.len() > 1 {
                list.sort_by(|a, b| a.near2.total_cmp(&b.near2));
            }
        }
        LightBuffer {
            position,
            n,
            half: 0.5 * n as f64,
            start,
            face_first,
            wide,
            entries,
        }
    }

    /// The members whose boxes can be seen from the light in the direction of `p`, each with a
    /// lower bound on the squared distance of its box's points seen that way: the cell's own,
    /// in increasing bound, and the face's wide members; `None` at the light itself (no
    /// direction: every member may block). Always inlined, like [`LightBuffer::members_along`]
    /// and `cell_index`: with plain `inline` the three cost +2.6% instructions on the benchmark
    /// (callgrind).
    #[inline(always)]
    pub fn members_toward(&self, p: DVec3) -> Option<(&[Entry], &[Entry])> {
        self.members_along(p - self.position)
    }

    /// [`LightBuffer::members_toward`] for direction `d` from the centre; `None` for a zero or
    /// non-finite direction.
    #[inline(always)]
    pub fn members_along(&self, d: DVec3) -> Option<(&[Entry], &[Entry])> {
        let ad = d.abs();
        // Major axis, its component and the other two in `OTHER` order, without indexing.
        let (a, za, ub, vc) = if ad.x >= ad.y && ad.x >= ad.z {
            (0, d.x, d.y, d.z)
        } else if ad.y >= ad.z {
            (1, d.y, d.z, d.x)
        } else {
            (2, d.z, d.x, d.y)
        };
        let z = za.abs();
        if !(z > 0.0 && z.is_finite()) {
            return None;
        }
        let face = 2 * a + usize::from(za < 0.0);
        let (n, half) = (self.n, self.half);
        // (c / z + 1) n / 2 with one division.
        let scale = half / z;
        let cell = |c: f64| cell_index(c * scale + half, n);
        let first = self.face_first[face];
        let wide = &self.wide[face];
        if first == u32::MAX {
            return Some((&[], wide));
        }
        let k = first as usize + cell(vc) * n + cell(ub);
        Some((
            &self.entries[self.start[k] as usize..self.start[k + 1] as usize],
            wide,
        ))
    }

    /// The leaf of `members` that blocks a shadow ray from `ray.origin` toward this light
    /// (`t` in `(t_min, t_max)`, the light at `t = 1`), like a BVH occluder query over them.
    /// `bounds`: the members' boxes, as given to [`LightBuffer::new`] (shared by the buffers of
    /// all lights); `skip`: a member known not to block the ray (the flat surface it leaves).
    pub fn occluder<'a>(
        &self,
        members: &'a [Box<dyn Shape>],
        bounds: &[Aabb],
        skip: Option<&dyn Shape>,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
    ) -> Option<&'a dyn Shape> {
        match self.members_toward(ray.origin) {
            Some((cell, wide)) => {
                // Padded: the squared distances round.
                let reach2 = (ray.origin - self.position).length_squared() * (1.0 + 1e-9);
                let inv = DVec3::ONE / ray.dir;
                // A macro, not a closure: with a closure LLVM keeps the member's two calls out
                // of line (+3.1% instructions on the benchmark, callgrind).
                macro_rules! try_member {
                    ($i:expr) => {
                        let m = members[$i as usize].as_ref();
                        if !skip.is_some_and(|s| std::ptr::addr_eq(s, m))
                            && bounds[$i as usize]
                                .hit_interval(ray, inv, t_min, t_max)
                                .is_some()
                        {
                            if let Some(b) = m.occluder(ray, t_min, t_max).blocker(m) {
                                return Some(b);
                            }
                        }
                    };
                }
                // The cell's list is sorted by bound; the wide members are not.
                for &Entry { id, near2 } in cell {
                    if f64::from(near2) >= reach2 {
                        break;
                    }
                    try_member!(id);
                }
                for &Entry { id, near2 } in wide {
                    if f64::from(near2) < reach2 {
                        try_member!(id);
                    }
                }
                None
            }
            None => members.iter().find_map(|m| {
                let m = m.as_ref();
                m.occluder(ray, t_min, t_max).blocker(m)
            }),
        }
    }

    /// The nearest hit of `members` along a ray that starts exactly at the buffer's centre (a
    /// camera ray from the eye: check [`LightBuffer::starts_here`]), like a BVH nearest-hit
    /// query over them: members are tried nearest box first, and the search stops at the first
    /// member whose box lies beyond the best hit so far (`bounds` as for
    /// [`LightBuffer::occluder`]).
    pub fn nearest<'a>(
        &self,
        members: &'a [Box<dyn Shape>],
        bounds: &[Aabb],
        ray: &Ray,
        t_min: f64,
        t_max: f64,
    ) -> Option<Hit<'a>> {
        debug_assert!(
            self.starts_here(ray),
            "the ray must start at the buffer's centre"
        );
        let (cell, wide) = self.members_along(ray.dir)?;
        // Padded: the squared distances round.
        let len2 = ray.dir.length_squared() * (1.0 + 1e-9);
        let inv = DVec3::ONE / ray.dir;
        let mut near = Nearest::new(ray);
        // The search limit and its squared distance change only with the best hit.
        let mut limit = t_max;
        let mut reach2 = limit * limit * len2;
        // A macro, not a closure: with a closure LLVM keeps the member's two calls out of line
        // (+3.1% instructions on the benchmark, callgrind, with `try_member` above).
        macro_rules! visit {
            ($i:expr) => {
                let i = $i as usize;
                if bounds[i].hit_interval(ray, inv, t_min, limit).is_some() {
                    if let Some(h) = members[i].intersect(ray, t_min, limit) {
                        near.offer(h);
                        limit = near.limit(t_max);
                        reach2 = limit * limit * len2;
                    }
                }
            };
        }
        // The cell's list is sorted by bound; the wide members (tried last) are not.
        for &Entry { id, near2 } in cell {
            if f64::from(near2) > reach2 {
                break;
            }
            visit!(id);
        }
        for &Entry { id, near2 } in wide {
            if f64::from(near2) <= reach2 {
                visit!(id);
            }
        }
        near.into_hit()
    }

    /// Whether the ray starts exactly at the buffer's centre.
    #[inline]
    pub fn starts_here(&self, ray: &Ray) -> bool {
        ray.origin == self.position
    }
}

/// The cell along a face edge of face coordinate `f = (u + 1) n / 2` (clamped; truncation is
/// the floor for `f >= 0`, and NaN goes to 0).
#[inline(always)]
fn cell_index(f: f64, n: usize) -> usize {
    let i = f as i64;
    if i < 0 {
        0
    } else if i as usize >= n {
        n - 1
    } else {
        i as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Where the segment from `a` to `p` first meets the box, as a fraction of the segment (a
    /// plain slab test, padded); `None` when it misses.
    fn segment_entry(b: &Aabb, a: DVec3, p: DVec3) -> Option<f64> {
        let d = p - a;
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for k in 0..3 {
            if d[k] == 0.0 {
                if a[k] < b.min[k] || a[k] > b.max[k] {
                    return None;
                }
                continue;
            }
            let (lo, hi) = ((b.min[k] - a[k]) / d[k], (b.max[k] - a[k]) / d[k]);
            t0 = t0.max(lo.min(hi));
            t1 = t1.min(lo.max(hi));
        }
        (t0 <= t1 + 1e-12).then_some(t0.max(0.0))
    }

    fn vec3(r: f64) -> impl Strategy<Value = DVec3> {
        (-r..r, -r..r, -r..r).prop_map(|(x, y, z)| DVec3::new(x, y, z))
    }

    fn boxes() -> impl Strategy<Value = Vec<Aabb>> {
        prop::collection::vec((vec3(10.0), (0.0f64..3.0, 0.0f64..3.0, 0.0f64..0.5)), 1..60)
            .prop_map(|v| {
                v.into_iter()
                    .map(|(c, (x, y, z))| Aabb::new(c, c + DVec3::new(x, y, z)))
                    .collect()
            })
    }

    proptest! {
        /// Every box that the segment from a point to the light meets is listed toward the
        /// point, nearer than the point (the query's distance cut).
        #[test]
        fn every_blocking_box_is_listed(
            light in vec3(12.0),
            bounds in boxes(),
            points in prop::collection::vec(vec3(14.0), 1..40),
        ) {
            let lb = LightBuffer::new(light, &bounds);
            // Also points beyond each box's nearest point to the light: their segments meet
            // the box at exactly the box's distance, where a bound must still hold.
            let beyond = bounds.iter().map(|b| light + (light.clamp(b.min, b.max) - light) * 2.0);
            for p in points.into_iter().chain(beyond) {
                let Some((cell, wide)) = lb.members_toward(p) else { continue };
                prop_assert!(
                    cell.windows(2).all(|w| w[0].near2 <= w[1].near2),
                    "list not sorted"
                );
                let entries: Vec<Entry> = cell.iter().chain(wide).copied().collect();
                for (m, b) in bounds.iter().enumerate() {
                    let Some(s0) = segment_entry(b, light, p) else { continue };
                    // The box's first point on the segment from the light, and its distance.
                    let d2 = (s0 * (p - light)).length_squared();
                    let reach2 = (p - light).length_squared() * (1.0 + 1e-9);
                    let listed = entries.iter().position(|e| e.id == m as u32);
                    prop_assert!(
                        listed.is_some_and(|k| {
                            let bound = f64::from(entries[k].near2);
                            bound <= d2 * (1.0 + 1e-10) && bound < reach2
                        }),
                        "box {m} {b:?} meets the segment from {light:?} to {p:?} at distance² \
                         {d2} but is not listed with a bound below that ({listed:?})"
                    );
                }
            }
        }
    }

    /// Whether member `id` is listed toward `p`, in the cell or among the wide members.
    fn listed(lb: &LightBuffer, p: DVec3, id: u32) -> bool {
        let (cell, wide) = lb.members_toward(p).unwrap();
        cell.iter().chain(wide).any(|e| e.id == id)
    }

    #[test]
    fn a_box_around_the_light_is_listed_everywhere() {
        let light = DVec3::new(1.0, 2.0, 3.0);
        let around = Aabb::new(light - DVec3::ONE, light + DVec3::ONE);
        let far = Aabb::new(DVec3::splat(50.0), DVec3::splat(51.0));
        let lb = LightBuffer::new(light, &[far, around]);
        for d in [
            DVec3::X,
            -DVec3::Y,
            DVec3::new(0.3, -0.2, -1.0),
            DVec3::new(1.0, 1.0, 1.0),
        ] {
            assert!(listed(&lb, light + d * 5.0, 1));
        }
        assert!(lb.members_toward(light).is_none());
        // The far box is only toward itself.
        assert!(listed(&lb, DVec3::splat(60.0), 0));
        assert!(!listed(&lb, light - DVec3::splat(5.0), 0));
    }

    #[test]
    fn a_wall_is_a_wide_member_of_the_faces_that_see_it() {
        // A wall below the light and a small box above the wall.
        let light = DVec3::new(0.0, 0.0, 10.0);
        let wall = Aabb::new(
            DVec3::new(-100.0, -100.0, -1.0),
            DVec3::new(100.0, 100.0, -1.0),
        );
        let small = Aabb::new(DVec3::new(0.5, 0.5, 0.0), DVec3::new(0.7, 0.6, 0.2));
        let lb = LightBuffer::new(light, &[wall, small]);
        let (cell, wide) = lb.members_toward(DVec3::new(0.6, 0.55, -1.0)).unwrap();
        assert!(cell.iter().any(|e| e.id == 1) && !cell.iter().any(|e| e.id == 0));
        assert!(wide.iter().any(|e| e.id == 0));
        // Only the face looking down stores cells; the side faces only see the wall.
        assert_eq!(lb.face_first.iter().filter(|&&f| f != u32::MAX).count(), 1);
        assert!(listed(&lb, DVec3::new(50.0, 0.0, 9.0), 0));
    }
}
