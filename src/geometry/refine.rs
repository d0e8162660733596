//! Refinement of a closed mesh to a longest edge: every edge longer than the limit is split
//! at its midpoint in both triangles that share it (longest-edge bisection), so the mesh
//! stays closed and keeps its surface; the volume is unchanged up to round-off. Finer
//! triangles follow a curved free surface (a wave) more closely when they are cut by it.

use nalgebra::Point3;

use super::edges::DirectedEdges;
use super::error::{MeshDefect, Xyz};
use super::mesh::Mesh;
use super::validate::{validate, ValidationHints};

/// Most triangles a refinement may produce.
pub(crate) const MAX_REFINED_TRIANGLES: usize = 5_000_000;

/// A refined mesh and what was done.
#[derive(Debug, Clone)]
pub struct Refined {
    pub mesh: Mesh,
    pub edges_split: usize,
    /// Longest edge before and after, m.
    pub longest_edge_before_m: f64,
    pub longest_edge_after_m: f64,
}

/// Why a mesh was not refined.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RefineError {
    #[error("the longest edge must be a length above 0 m, not {max_edge_m}")]
    BadLength { max_edge_m: f64 },
    #[error("the mesh must be valid before it is refined (check-hull --repair may fix it): {0}")]
    Defective(Box<MeshDefect>),
    #[error(
        "refining to edges of at most {max_edge_m} m would make more than {limit} triangles \
         (estimated {estimate}): give a longer edge"
    )]
    TooMany {
        max_edge_m: f64,
        limit: usize,
        estimate: usize,
    },
    #[error("the edge {a} – {b} is not shared by exactly two triangles")]
    NotManifold { a: Xyz, b: Xyz },
}

fn longest_edge(mesh: &Mesh) -> f64 {
    (0..mesh.triangles.len())
        .flat_map(|t| {
            let [a, b, c] = mesh.corners(t);
            [(a - b).norm(), (b - c).norm(), (c - a).norm()]
        })
        .fold(0.0, f64::max)
}

/// Splits every edge of `mesh` longer than `max_edge_m` (the mesh is checked first).
pub fn refine(
    mesh: &Mesh,
    max_edge_m: f64,
    hints: &ValidationHints,
) -> Result<Refined, RefineError> {
    if !(max_edge_m.is_finite() && max_edge_m > 0.0) {
        return Err(RefineError::BadLength { max_edge_m });
    }
    validate(mesh, hints).map_err(|d| RefineError::Defective(Box::new(d)))?;
    // Each triangle splits into about (its longest edge / limit)² pieces.
    let estimate: f64 = (0..mesh.triangles.len())
        .map(|t| {
            let [a, b, c] = mesh.corners(t);
            let l = (a - b).norm().max((b - c).norm()).max((c - a).norm());
            (l / max_edge_m).ceil().powi(2)
        })
        .sum();
    if estimate > MAX_REFINED_TRIANGLES as f64 {
        return Err(RefineError::TooMany {
            max_edge_m,
            limit: MAX_REFINED_TRIANGLES,
            estimate: estimate.min(usize::MAX as f64) as usize,
        });
    }
    let mut v: Vec<Point3<f64>> = mesh.vertices.clone();
    let mut t: Vec<[u32; 3]> = mesh.triangles.clone();
    let mut edges = DirectedEdges::new(&t);
    let mut queue: Vec<usize> = (0..t.len()).rev().collect();
    let mut edges_split = 0;
    while let Some(k) = queue.pop() {
        let tri = t[k];
        let len = |i: usize| (v[tri[i] as usize] - v[tri[(i + 1) % 3] as usize]).norm();
        let i = (0..3)
            .max_by(|&i, &j| len(i).total_cmp(&len(j)))
            .expect("three edges");
        if len(i) <= max_edge_m {
            continue;
        }
        let (a, b, c) = (tri[i], tri[(i + 1) % 3], tri[(i + 2) % 3]);
        let [n] = edges.get(b, a) else {
            return Err(RefineError::NotManifold {
                a: v[a as usize].into(),
                b: v[b as usize].into(),
            });
        };
        let n = *n;
        let nt = t[n];
        let j = (0..3)
            .find(|&j| nt[j] == b && nt[(j + 1) % 3] == a)
            .expect("the neighbour runs b → a");
        let d = nt[(j + 2) % 3];
        let m = v.len() as u32;
        v.push(nalgebra::center(&v[a as usize], &v[b as usize]));
        let halves = [
            (k, [a, m, c]),
            (t.len(), [m, b, c]),
            (n, [b, m, d]),
            (t.len() + 1, [m, a, d]),
        ];
        edges.remove(k, &tri);
        edges.remove(n, &nt);
        t.push([0; 3]);
        t.push([0; 3]);
        for (slot, tri) in halves {
            t[slot] = tri;
            edges.add(slot, &tri);
            queue.push(slot);
        }
        edges_split += 1;
    }
    let mesh_out = Mesh::new(v, t);
    let longest_edge_after_m = longest_edge(&mesh_out);
    Ok(Refined {
        longest_edge_before_m: longest_edge(mesh),
        longest_edge_after_m,
        mesh: mesh_out,
        edges_split,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::{box_mesh, wigley};

    #[test]
    fn a_refined_mesh_is_closed_with_the_same_volume_and_short_edges() {
        for (m, exact) in [
            (box_mesh(100.0, 20.0, 10.0, 2, 1, 1), Some(20_000.0)),
            (wigley(100.0, 10.0, 6.25, 10.0, 8, 4), None),
        ] {
            let v0 = m.signed_volume();
            let r = refine(&m, 3.0, &ValidationHints::default()).unwrap();
            validate(&r.mesh, &ValidationHints::default()).unwrap();
            assert!(r.longest_edge_after_m <= 3.0, "{}", r.longest_edge_after_m);
            assert!(r.longest_edge_before_m > 3.0);
            assert_eq!(
                r.mesh.triangles.len(),
                m.triangles.len() + 2 * r.edges_split
            );
            let v = r.mesh.signed_volume();
            assert!(((v - v0) / v0).abs() < 1e-12, "{v} vs {v0}");
            if let Some(e) = exact {
                assert!(((v - e) / e).abs() < 1e-12);
            }
            // reproducible
            assert_eq!(
                refine(&m, 3.0, &ValidationHints::default()).unwrap().mesh,
                r.mesh
            );
        }
    }

    #[test]
    fn bad_lengths_defective_meshes_and_too_fine_refinements_are_refused() {
        let m = box_mesh(100.0, 20.0, 10.0, 2, 1, 1);
        let h = ValidationHints::default();
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                refine(&m, bad, &h),
                Err(RefineError::BadLength { .. })
            ));
        }
        assert!(matches!(
            refine(&m, 0.01, &h),
            Err(RefineError::TooMany { .. })
        ));
        let mut open = m.clone();
        open.triangles.pop();
        let e = refine(&open, 3.0, &h).unwrap_err();
        assert!(e.to_string().contains("check-hull --repair"), "{e}");
    }
}
