//! A hull of several closed parts (hull, skeg, bulb, …): each part is a closed mesh on its
//! own, the parts may touch but not overlap, and the hull is their union, so that every
//! volume integral (volume, centres, waterplane, inertias) is the sum over the parts.

use std::path::PathBuf;

use super::containment::{distance_to_surface, overlap_point};
use super::error::{GeometryError, Xyz};
use super::mesh::Mesh;

/// Depth by which one part may reach into another and still count as touching, m.
pub const PART_TOLERANCE_M: f64 = 0.001;

/// One part as read, in metres.
#[derive(Debug, Clone)]
pub struct HullPart {
    pub path: PathBuf,
    pub mesh: Mesh,
}

/// Two parts that touch (a vertex of one within the tolerance of the other's surface).
#[derive(Debug, Clone, PartialEq)]
pub struct Contact {
    pub parts: [usize; 2],
    pub at: Xyz,
}

/// Refuses parts that overlap (naming both and a point of the overlap); returns the pairs
/// that touch.
pub fn check_parts_apart(parts: &[HullPart]) -> Result<Vec<Contact>, GeometryError> {
    let mut contacts = Vec::new();
    for i in 0..parts.len() {
        for j in i + 1..parts.len() {
            let (a, b) = (&parts[i].mesh, &parts[j].mesh);
            if let Some(p) = overlap_point(a, b, PART_TOLERANCE_M) {
                return Err(GeometryError::PartsOverlap {
                    a: parts[i].path.clone(),
                    b: parts[j].path.clone(),
                    at: p.at,
                    depth_m: p.depth_m,
                });
            }
            if let Some(at) = touch_point(a, b).or_else(|| touch_point(b, a)) {
                contacts.push(Contact { parts: [i, j], at });
            }
        }
    }
    Ok(contacts)
}

/// A vertex of `a` within the tolerance of `b`'s surface, if any.
fn touch_point(a: &Mesh, b: &Mesh) -> Option<Xyz> {
    let bb = b.bounds()?;
    let t = PART_TOLERANCE_M;
    a.vertices
        .iter()
        .filter(|p| (0..3).all(|k| p[k] >= bb.min[k] - t && p[k] <= bb.max[k] + t))
        .find(|p| distance_to_surface(b, p) <= t)
        .map(|p| (*p).into())
}

/// The parts as one mesh: their triangles side by side, no vertex shared between parts (so
/// each part stays a closed, manifold shell of its own).
pub fn join_parts(parts: &[HullPart]) -> Mesh {
    let mut m = Mesh::default();
    for p in parts {
        let base = m.vertices.len() as u32;
        m.vertices.extend_from_slice(&p.mesh.vertices);
        m.triangles
            .extend(p.mesh.triangles.iter().map(|t| t.map(|i| i + base)));
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::box_mesh;
    use crate::geometry::validate::{validate, ValidationHints};
    use nalgebra::Vector3;

    /// A box x0..x0+l, y −b/2..b/2, z z0..z0+d.
    fn part(name: &str, l: f64, b: f64, d: f64, x0: f64, z0: f64) -> HullPart {
        HullPart {
            path: PathBuf::from(name),
            mesh: box_mesh(l, b, d, 2, 2, 2).translated(Vector3::new(x0, 0.0, z0)),
        }
    }

    #[test]
    fn touching_boxes_add_their_volumes_and_stay_valid() {
        let parts = [
            part("hull.stl", 100.0, 20.0, 10.0, 0.0, 0.0),
            part("skeg.stl", 20.0, 1.0, 2.0, 10.0, -2.0),
            part("bulb.stl", 5.0, 4.0, 3.0, 100.0, 1.0),
        ];
        let contacts = check_parts_apart(&parts).unwrap();
        let pairs: Vec<[usize; 2]> = contacts.iter().map(|c| c.parts).collect();
        assert_eq!(pairs, vec![[0, 1], [0, 2]]);
        let m = join_parts(&parts);
        let r = validate(&m, &ValidationHints::default()).unwrap();
        assert_eq!(r.volume_m3, 20_000.0 + 40.0 + 60.0);
        assert_eq!(r.euler_characteristic, 6);
    }

    #[test]
    fn an_overlap_is_refused_with_its_location() {
        // the skeg reaches 0.5 m up into the hull
        let parts = [
            part("hull.stl", 100.0, 20.0, 10.0, 0.0, 0.0),
            part("skeg.stl", 20.0, 1.0, 2.5, 10.0, -2.0),
        ];
        match check_parts_apart(&parts).unwrap_err() {
            GeometryError::PartsOverlap { a, b, at, depth_m } => {
                assert_eq!((a, b), ("hull.stl".into(), "skeg.stl".into()));
                let [x, y, z] = at.0;
                assert!((10.0..=30.0).contains(&x) && y.abs() <= 0.5, "{at}");
                assert!((0.0..=0.5).contains(&z), "{at}");
                assert!(
                    depth_m > PART_TOLERANCE_M && depth_m <= 0.5 + 1e-12,
                    "{depth_m}"
                );
            }
            other => panic!("{other:?}"),
        }
        // two parts crossing like a plus sign, no vertex of either inside the other
        let cross = [
            part("a.stl", 10.0, 1.0, 1.0, 0.0, 0.0),
            HullPart {
                path: "b.stl".into(),
                mesh: box_mesh(1.0, 10.0, 1.0, 1, 1, 1).translated(Vector3::new(4.5, 0.0, 0.0)),
            },
        ];
        let e = check_parts_apart(&cross).unwrap_err();
        assert!(e.to_string().contains("overlap"), "{e}");
    }
}
