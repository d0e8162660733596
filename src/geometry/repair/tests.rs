//! A box of known volume with each defect added, repaired back to L·B·D exactly.

use nalgebra::{Point3, Vector3};

use super::*;
use crate::geometry::builder::MeshBuilder;
use crate::geometry::primitives::box_mesh;

const L: f64 = 10.0;
const B: f64 = 4.0;
const D: f64 = 3.0;
const V: f64 = L * B * D;

fn boxm() -> Mesh {
    box_mesh(L, B, D, 4, 2, 2)
}

fn none() -> ValidationHints {
    ValidationHints::default()
}

fn fix(m: &Mesh) -> Repaired {
    repair(m, &RepairOptions::default(), &none()).unwrap()
}

fn assert_volume(r: &Repaired, want: f64) {
    let got = r.mesh.signed_volume();
    assert!(
        ((got - want) / want).abs() < 1e-9,
        "volume {got}, want {want}"
    );
    assert!((r.report.volume_after_m3 - got).abs() < 1e-9 * want);
}

/// The changes add up to the volume difference (about the report's reference point).
fn assert_changes_add_up(r: &RepairReport) {
    let sum = r.weld_volume_change_m3
        + r.degenerate.iter().map(|d| d.volume_change_m3).sum::<f64>()
        + r.duplicates.iter().map(|d| d.volume_change_m3).sum::<f64>()
        + r.holes.iter().map(|h| h.volume_change_m3).sum::<f64>()
        + r.flips.iter().map(|f| f.volume_change_m3).sum::<f64>();
    let diff = r.volume_after_m3 - r.volume_before_m3;
    assert!(
        (sum - diff).abs() < 1e-9 * V,
        "changes {sum}, difference {diff}"
    );
}

/// Meshes joined, bitwise-equal vertices shared.
fn join(meshes: &[Mesh]) -> Mesh {
    let mut b = MeshBuilder::default();
    for m in meshes {
        let idx: Vec<u32> = m.vertices.iter().map(|&p| b.vertex(p)).collect();
        for t in &m.triangles {
            b.push_raw([idx[t[0] as usize], idx[t[1] as usize], idx[t[2] as usize]]);
        }
    }
    b.finish()
}

#[test]
fn a_sound_box_is_left_as_it_is() {
    let r = fix(&boxm());
    assert_eq!(r.report.change_count(), 0);
    assert_eq!(r.mesh, boxm());
    assert!(r.report.to_string().contains("no change needed"));
}

#[test]
fn a_pinched_vertex_is_split_and_the_volumes_add() {
    // a small box touching the big one at its corner (10, 2, 3) only
    let small = box_mesh(2.0, 1.0, 1.0, 1, 1, 1).translated(Vector3::new(L, 0.5 * B + 0.5, D));
    let m = join(&[boxm(), small]);
    assert_eq!(m.vertices.len(), boxm().vertices.len() + 8 - 1);
    let r = fix(&m);
    assert_eq!(r.report.pinches.len(), 1, "{}", r.report);
    let p = &r.report.pinches[0];
    assert_eq!((p.at, p.fans), (Xyz([L, 0.5 * B, D]), 2));
    assert_eq!(r.mesh.vertices.len(), m.vertices.len() + 1);
    assert_volume(&r, V + 2.0);
    assert_eq!(r.report.change_count(), 1);
    assert!(r.report.to_string().contains("pinched vertices split: 1"));
}

/// The box with a T-junction: triangle `t`'s edge q–r split at its midpoint m, the two halves
/// and the zero-area sliver (q, r, m) in place of `t`.
fn with_sliver(mut m: Mesh, t: usize) -> (Mesh, [Point3<f64>; 3]) {
    let [p, q, r] = m.triangles[t];
    let mid = nalgebra::center(&m.vertices[q as usize], &m.vertices[r as usize]);
    let k = m.vertices.len() as u32;
    m.vertices.push(mid);
    m.triangles[t] = [p, q, k];
    m.triangles.push([p, k, r]);
    m.triangles.push([q, r, k]);
    let c = [m.vertices[q as usize], m.vertices[r as usize], mid];
    (m, c)
}

#[test]
fn zero_area_faces_are_removed_and_the_t_junction_closed() {
    let (mut m, corners) = with_sliver(boxm(), 6);
    let sliver = m.triangles.len() - 1;
    // and a triangle with a repeated vertex
    let t = m.triangles[20];
    m.triangles.push([t[0], t[0], t[1]]);
    assert!(matches!(
        validate(&m, &none()),
        Err(crate::geometry::MeshDefect::DegenerateTriangles { count: 2, .. })
    ));
    let r = fix(&m);
    assert_eq!(r.report.degenerate.len(), 2, "{}", r.report);
    let d = &r.report.degenerate[0];
    assert_eq!(d.triangle, Some(sliver));
    assert_eq!(d.corners, corners.map(Xyz::from));
    assert!(d.neighbour_split && d.split_neighbour.is_some());
    assert_eq!(r.report.degenerate[1].triangle, Some(m.triangles.len() - 1));
    assert!(!r.report.degenerate[1].neighbour_split);
    assert_volume(&r, V);
    assert_changes_add_up(&r.report);
    assert_eq!(r.mesh.triangles.len(), boxm().triangles.len() + 2);
}

#[test]
fn small_holes_are_filled_flat_to_the_exact_volume() {
    let mut m = boxm();
    // one cell of a side (two triangles: a 4-edge hole) and one triangle elsewhere
    let removed = [m.triangles[0], m.triangles[1], m.triangles[30]];
    m.triangles.remove(30);
    m.triangles.drain(0..2);
    assert!(validate(&m, &none()).is_err());
    let r = fix(&m);
    let edges: Vec<usize> = r.report.holes.iter().map(|h| h.edges).collect();
    let mut sorted = edges.clone();
    sorted.sort_unstable();
    assert_eq!(sorted, [3, 4], "{}", r.report);
    for h in &r.report.holes {
        assert_eq!(h.triangles_added, h.edges - 2);
        assert_eq!(h.off_plane_m, 0.0);
        // every boundary corner is a corner of a removed triangle
        assert!(h.boundary.iter().all(|p| removed
            .iter()
            .flatten()
            .any(|&i| Xyz::from(boxm().vertices[i as usize]) == *p)));
    }
    assert_volume(&r, V);
    assert_changes_add_up(&r.report);
    assert!(r.report.to_string().contains("holes filled: 2"));
}

#[test]
fn duplicated_faces_are_removed() {
    let mut m = boxm();
    let (a, b, c) = (m.triangles[3], m.triangles[5], m.triangles[9]);
    m.triangles.push(a); // the same
    m.triangles.push([b[1], b[2], b[0]]); // the same, rotated
    m.triangles.push([c[0], c[2], c[1]]); // turned over
    let n = boxm().triangles.len();
    let r = fix(&m);
    assert_eq!(r.report.duplicates.len(), 3, "{}", r.report);
    let removed: Vec<Vec<Option<usize>>> = r
        .report
        .duplicates
        .iter()
        .map(|d| d.removed.clone())
        .collect();
    assert_eq!(
        removed,
        [vec![Some(n)], vec![Some(n + 1)], vec![Some(n + 2)]]
    );
    let kept: Vec<Option<usize>> = r.report.duplicates.iter().map(|d| d.kept).collect();
    assert_eq!(kept, [Some(3), Some(5), Some(9)]);
    assert_volume(&r, V);
    assert_changes_add_up(&r.report);
    assert_eq!(r.mesh.triangles.len(), n);
}

#[test]
fn inconsistent_and_inward_triangles_are_turned_over() {
    let mut m = boxm();
    m.triangles[0].swap(1, 2);
    m.triangles[17].swap(0, 1);
    let r = fix(&m);
    assert_eq!(r.report.flips.len(), 1);
    assert_eq!(r.report.flips[0].triangles, [Some(0), Some(17)]);
    assert!(!r.report.flips[0].whole_surface);
    assert_volume(&r, V);
    assert_changes_add_up(&r.report);
    let mut m = boxm();
    for t in &mut m.triangles {
        t.swap(1, 2);
    }
    let r = fix(&m);
    assert!(r.report.flips[0].whole_surface);
    assert_eq!(r.report.flips[0].triangles.len(), m.triangles.len());
    assert_volume(&r, V);
}

#[test]
fn near_vertices_are_welded_within_the_stated_tolerance() {
    let mut m = boxm();
    // triangle 0's first corner given again, 1e-9 m away
    let v = m.triangles[0][0];
    let k = m.vertices.len() as u32;
    m.vertices
        .push(m.vertices[v as usize] + Vector3::new(1e-9, 0.0, 0.0));
    m.triangles[0][0] = k;
    assert!(validate(&m, &none()).is_err());
    let r = fix(&m);
    assert!((r.report.weld_tolerance_m - 1e-6 * (L * L + B * B + D * D).sqrt()).abs() < 1e-18);
    assert_eq!(r.report.welds.len(), 1);
    let w = &r.report.welds[0];
    assert_eq!((w.vertex, w.into), (k, v));
    assert!((w.distance_m - 1e-9).abs() < 1e-15);
    assert_volume(&r, V);
    // a tolerance below the gap welds nothing, and the open mesh is refused
    let opts = RepairOptions {
        weld_tolerance_m: Some(1e-10),
        max_hole_edges: 2,
    };
    assert!(matches!(
        repair(&m, &opts, &none()),
        Err(RepairError::HoleTooLarge { .. })
    ));
    let bad = RepairOptions {
        weld_tolerance_m: Some(f64::NAN),
        ..Default::default()
    };
    assert!(matches!(
        repair(&m, &bad, &none()),
        Err(RepairError::BadTolerance { .. })
    ));
}

#[test]
fn a_large_hole_and_an_open_surface_are_refused() {
    // the whole deck (z = D) missing: a boundary of 2·(4 + 2) = 12 edges
    let mut m = boxm();
    let deck: Vec<usize> = (0..m.triangles.len())
        .filter(|&t| m.corners(t).iter().all(|p| p.z == D))
        .collect();
    assert_eq!(deck.len(), 16);
    let mut k = 0;
    m.triangles.retain(|_| {
        k += 1;
        !deck.contains(&(k - 1))
    });
    match repair(&m, &RepairOptions::default(), &none()) {
        Err(
            e @ RepairError::HoleTooLarge {
                edges: 12,
                limit: 8,
                ..
            },
        ) => {
            let s = e.to_string();
            assert!(
                s.contains("12 edges") && s.contains("perimeter 28.0000 m"),
                "{s}"
            );
        }
        other => panic!("{other:?}"),
    }
    // allowed, the deck is filled flat to the exact volume
    let opts = RepairOptions {
        max_hole_edges: 12,
        ..Default::default()
    };
    let r = repair(&m, &opts, &none()).unwrap();
    assert_volume(&r, V);
    // a lone sheet, its boundary filled, is a double sheet enclosing nothing: refused
    let sheet = Mesh::new(
        m.vertices.clone(),
        deck.iter().map(|&t| boxm().triangles[t]).collect(),
    )
    .without_unused_vertices();
    match repair(&sheet, &opts, &none()) {
        Err(e @ RepairError::StillDefective { .. }) => {
            assert!(e.to_string().contains("still defective"), "{e}")
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn holes_meeting_at_a_vertex_are_refused() {
    // two triangles of the box that share only a vertex, removed
    let m = boxm();
    let (t0, shared) = (0..m.triangles.len())
        .flat_map(|a| (a + 1..m.triangles.len()).map(move |b| (a, b)))
        .find_map(|(a, b)| {
            let (ta, tb) = (m.triangles[a], m.triangles[b]);
            let common: Vec<u32> = ta.iter().copied().filter(|i| tb.contains(i)).collect();
            (common.len() == 1).then_some(((a, b), common[0]))
        })
        .unwrap();
    let mut holed = m.clone();
    holed.triangles.remove(t0.1);
    holed.triangles.remove(t0.0);
    match repair(&holed, &RepairOptions::default(), &none()) {
        Err(RepairError::BoundariesMeet {
            vertex,
            outgoing: 2,
            ..
        }) => assert_eq!(vertex, shared),
        other => panic!("{other:?}"),
    }
}

#[test]
fn every_defect_at_once_is_listed_and_repaired() {
    let (mut m, _) = with_sliver(boxm(), 6);
    let d = m.triangles[3];
    m.triangles.push(d);
    m.triangles[11].swap(1, 2);
    m.triangles.remove(40);
    let small = box_mesh(2.0, 1.0, 1.0, 1, 1, 1).translated(Vector3::new(L, 0.5 * B + 0.5, D));
    let m = join(&[m, small]);
    let r = fix(&m);
    let rep = &r.report;
    assert_eq!(
        (
            rep.degenerate.len(),
            rep.duplicates.len(),
            rep.holes.len(),
            rep.pinches.len(),
            rep.flips.len()
        ),
        (1, 1, 1, 1, 1),
        "{rep}"
    );
    assert_volume(&r, V + 2.0);
    assert_changes_add_up(rep);
    let json = serde_json::to_value(rep).unwrap();
    for key in [
        "welds",
        "degenerate",
        "duplicates",
        "holes",
        "pinches",
        "flips",
    ] {
        assert!(json[key].is_array(), "{key}");
    }
}

#[test]
fn a_zero_or_tiny_tolerance_welds_only_identical_positions() {
    let mut m = boxm();
    // corner of triangle 0 given again at the same position, and another 1e-12 m away
    let v = m.triangles[0][0];
    let k = m.vertices.len() as u32;
    m.vertices.push(m.vertices[v as usize]);
    m.triangles[0][0] = k;
    for tol in [0.0, 1e-300] {
        let opts = RepairOptions {
            weld_tolerance_m: Some(tol),
            ..Default::default()
        };
        let r = repair(&m, &opts, &none()).unwrap();
        assert_eq!(r.report.welds.len(), 1, "{tol}");
        assert_eq!(r.report.welds[0].distance_m, 0.0);
        assert_volume(&r, V);
    }
    m.vertices[k as usize].x += 1e-12;
    let opts = RepairOptions {
        weld_tolerance_m: Some(0.0),
        ..Default::default()
    };
    assert!(repair(&m, &opts, &none()).is_err());
}
