//! Whether RTrace draws from its random stream while reading a scene, before the stream is
//! seeded (spec §8.2): it decides the texture tables.
//!
//! RTrace turns each side of a CSG node with k > 2 operands into a chain of binary unions, one
//! union per extra operand. Before inserting the union for operand i + 1 (i ≥ 2) it looks for
//! where to put it from the side's current root, and draws one random number at every node
//! whose two children are both CSG nodes (`scene.c, csg_empty_node`). Until the first draw the
//! root's children are (op₁, op₂) for the second union and (previous union, opᵢ) after that, so
//! a side draws exactly when k ≥ 3 and either op₁ and op₂ are both CSG nodes or one of
//! op₃ … op_{k−1} is. Every primitive counts as an operand (each polygon of a polygon file,
//! each glyph of a text block); a list is one operand.

use prismtext_scene as sff;

/// 1 when reading `scene` makes RTrace draw before seeding, else 0. (The count itself does not
/// matter: every draw before seeding returns 0 and leaves the stream in the same state.)
pub fn draws_before_seed(scene: &sff::Scene) -> u32 {
    let mut draws = false;
    scene.walk(&mut |o| {
        if let sff::ObjectKind::Csg { left, right, .. } = &o.kind {
            draws = draws || side_draws(left) || side_draws(right);
        }
    });
    u32::from(draws)
}

/// Whether RTrace draws while making one CSG side binary.
fn side_draws(side: &[sff::Object]) -> bool {
    let mut k = 0usize;
    let (mut first_two_csg, mut middle_csg) = (0, false);
    let mut last_csg = false;
    for o in side {
        let (n, csg) = operands(o);
        for _ in 0..n {
            k += 1;
            // The previous operand is now known not to be the last one.
            if k >= 4 && last_csg {
                middle_csg = true;
            }
            if k <= 2 && csg {
                first_two_csg += 1;
            }
            last_csg = csg;
        }
    }
    k >= 3 && (first_two_csg == 2 || middle_csg)
}

/// How many operands an object is on a CSG side, and whether they are CSG nodes.
fn operands(o: &sff::Object) -> (usize, bool) {
    use sff::ObjectKind as K;
    match &o.kind {
        K::Csg { .. } => (1, true),
        K::Sphere { .. } | K::Box { .. } | K::ConeCylinder { .. } | K::List(_) => (1, false),
        K::Patches(p) => (p.patches.len(), false),
        K::Polygons(p) => (p.polygons.len(), false),
        K::Triangles(t) => (t.triangles.len(), false),
        K::Text(runs) => (
            runs.iter()
                .flat_map(|r| &r.items)
                .filter(|i| !matches!(i, sff::TextItem::Space))
                .count(),
            false,
        ),
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use glam::DVec3;

    use super::*;

    fn object(kind: sff::ObjectKind) -> sff::Object {
        sff::Object {
            kind,
            surface: 1,
            refraction: 1.0,
            transform: None,
            textures: Vec::new(),
            location: sff::Location {
                file: Path::new("t.sff").into(),
                line: 1,
                column: 1,
            },
        }
    }

    fn sphere() -> sff::Object {
        object(sff::ObjectKind::Sphere {
            center: DVec3::ZERO,
            radius: 1.0,
        })
    }

    fn csg(left: Vec<sff::Object>, right: Vec<sff::Object>) -> sff::Object {
        object(sff::ObjectKind::Csg {
            op: sff::CsgOp::Union,
            left,
            right,
        })
    }

    fn pair() -> sff::Object {
        csg(vec![sphere()], vec![sphere()])
    }

    #[test]
    fn two_operands_never_draw() {
        assert!(!side_draws(&[pair(), pair()]));
        assert!(!side_draws(&[sphere()]));
    }

    #[test]
    fn first_two_csg_operands_draw() {
        // The case checked against RTrace's pictures: (csg, csg, sphere) draws, (sphere, csg,
        // csg) does not.
        assert!(side_draws(&[pair(), pair(), sphere()]));
        assert!(!side_draws(&[sphere(), pair(), pair()]));
        assert!(!side_draws(&[pair(), sphere(), sphere()]));
    }

    #[test]
    fn a_csg_operand_in_the_middle_draws() {
        assert!(side_draws(&[sphere(), sphere(), pair(), sphere()]));
        assert!(!side_draws(&[sphere(), sphere(), sphere(), pair()]));
        assert!(side_draws(&[sphere(), pair(), sphere(), pair(), sphere()]));
    }

    #[test]
    fn a_polygon_file_is_one_operand_per_polygon() {
        let polygons = |n: usize| {
            object(sff::ObjectKind::Polygons(sff::PolygonSet {
                origin: DVec3::ZERO,
                scale: DVec3::ONE,
                vertices: vec![DVec3::ZERO, DVec3::X, DVec3::Y],
                polygons: vec![vec![1, 2, 3]; n],
                data: sff::DataSource::Inline,
            }))
        };
        // (polygon, polygon, csg, sphere): the csg is op₃ of 4.
        assert!(side_draws(&[polygons(2), pair(), sphere()]));
        assert!(!side_draws(&[polygons(2), pair()]));
    }

    /// The two scenes whose pictures were compared with RTrace's: the first changes RTrace's
    /// textures (its CSG side is csg, csg, sphere), the second does not (sphere, csg, csg).
    #[test]
    fn scenes_checked_against_rtrace() {
        let scene = |side: &str| {
            let pair = "66 0 1 1.0 0\n1 1 1.0 9 9 9 1\n66 1\n1 1 1.0 9 9 9 1\n66 2\n";
            let sphere = "1 1 1.0 9 9 9 1\n";
            let side = side.replace('c', pair).replace('s', sphere);
            let text = format!(
                "View\n8 6 8\n0 1.5 0\n0 1 0\n25 25\nColors\n0.2 0.6 0.8\n0.1 0.1 0.1\n\
                 Lights\n1 0 60 60 0.9 0.9 0.9\n\nSurfaces\n\
                 1 0.9 0.9 0.9 0.5 0.5 0.5 0.5 0.5 0.5 50 1 0 0 0\n\nObjects\n\
                 1 1 1.0 0 2 0 2\n66 0 1 1.0 0\n{side}66 1\n{sphere}66 2\n\nEnd\n"
            );
            sff::parse_scene(&text, None).expect("scene").0
        };
        assert_eq!(draws_before_seed(&scene("ccs")), 1);
        assert_eq!(draws_before_seed(&scene("scc")), 0);
        assert_eq!(draws_before_seed(&scene("s")), 0);
    }
}
