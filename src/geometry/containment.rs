//! Whether one closed mesh lies inside another, or two overlap, beyond a tolerance.
//!
//! A point is inside a closed mesh when its winding number (the solid angle the mesh
//! subtends, over 4π; A. Van Oosterom and J. Strackee, IEEE Trans. Biomed. Eng. 30, 1983)
//! exceeds ½, and its depth is its distance to the mesh's surface. One surface reaches into
//! (or out of) another where a sample of it lies on the wrong side deeper than the tolerance:
//! its vertices, and the midpoints of its edges between the points where they cross the
//! other surface. Surfaces that touch (a tank on the hull's shell, two tanks sharing a
//! bulkhead) are within the tolerance and pass.

use nalgebra::Point3;
use serde::Serialize;

use super::error::Xyz;
use super::mesh::{Bounds, Mesh};

/// A point of one surface found on the wrong side of another.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Penetration {
    pub at: Xyz,
    /// Its distance to the other surface, m.
    pub depth_m: f64,
}

/// Which side of a closed surface is the wrong one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Wrong {
    Inside,
    Outside,
}

/// Winding number of the closed, outward-oriented `mesh` about `p`: 1 inside, 0 outside.
pub fn winding_number(mesh: &Mesh, p: &Point3<f64>) -> f64 {
    let mut omega = 0.0;
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| mesh.vertices[i as usize] - p);
        let (la, lb, lc) = (a.norm(), b.norm(), c.norm());
        let num = a.dot(&b.cross(&c));
        let den = la * lb * lc + a.dot(&b) * lc + a.dot(&c) * lb + b.dot(&c) * la;
        omega += 2.0 * num.atan2(den);
    }
    omega / (4.0 * std::f64::consts::PI)
}

/// Distance from `p` to the surface of `mesh`.
pub fn distance_to_surface(mesh: &Mesh, p: &Point3<f64>) -> f64 {
    (0..mesh.triangles.len())
        .map(|i| {
            let [a, b, c] = mesh.corners(i);
            (closest_on_triangle(p, &a, &b, &c) - p).norm()
        })
        .fold(f64::INFINITY, f64::min)
}

/// The point of triangle (a, b, c) closest to `p` (C. Ericson, Real-Time Collision Detection,
/// 2005, §5.1.5).
fn closest_on_triangle(
    p: &Point3<f64>,
    a: &Point3<f64>,
    b: &Point3<f64>,
    c: &Point3<f64>,
) -> Point3<f64> {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(&ap), ac.dot(&ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return *a;
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(&bp), ac.dot(&bp));
    if d3 >= 0.0 && d4 <= d3 {
        return *b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(&cp), ac.dot(&cp));
    if d6 >= 0.0 && d5 <= d6 {
        return *c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

/// Parameter `t ∈ (0, 1)` where the segment p + t (q − p) crosses triangle (a, b, c), if it
/// does (T. Möller and B. Trumbore, J. Graphics Tools 2, 1997); parallel segments do not.
fn segment_crosses(
    p: &Point3<f64>,
    q: &Point3<f64>,
    a: &Point3<f64>,
    b: &Point3<f64>,
    c: &Point3<f64>,
) -> Option<f64> {
    let dir = q - p;
    let (e1, e2) = (b - a, c - a);
    let h = dir.cross(&e2);
    let det = e1.dot(&h);
    let scale = e1.norm() * e2.norm() * dir.norm();
    if det.abs() <= 1e-12 * scale {
        return None;
    }
    let f = 1.0 / det;
    let s = p - a;
    let u = f * s.dot(&h);
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let qv = s.cross(&e1);
    let v = f * dir.dot(&qv);
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = f * e2.dot(&qv);
    (t > 0.0 && t < 1.0).then_some(t)
}

fn boxes_meet(a: &Bounds, b: &Bounds, margin: f64) -> bool {
    (0..3).all(|k| a.min[k] <= b.max[k] + margin && b.min[k] <= a.max[k] + margin)
}

fn triangle_bounds(m: &Mesh, i: usize) -> Bounds {
    let [a, b, c] = m.corners(i);
    Bounds {
        min: Point3::new(
            a.x.min(b.x).min(c.x),
            a.y.min(b.y).min(c.y),
            a.z.min(b.z).min(c.z),
        ),
        max: Point3::new(
            a.x.max(b.x).max(c.x),
            a.y.max(b.y).max(c.y),
            a.z.max(b.z).max(c.z),
        ),
    }
}

/// The first sample of `a`'s surface on the `wrong` side of `b` deeper than `tol`. Only the
/// part of `a` within `b`'s bounds (widened by `tol`) is sampled when `wrong` is inside.
fn sample_on_wrong_side(a: &Mesh, b: &Mesh, wrong: Wrong, tol: f64) -> Option<Penetration> {
    let bb = b.bounds()?;
    let near_b =
        |p: &Point3<f64>| (0..3).all(|k| p[k] >= bb.min[k] - tol && p[k] <= bb.max[k] + tol);
    let check = |p: Point3<f64>| -> Option<Penetration> {
        if wrong == Wrong::Inside && !near_b(&p) {
            return None;
        }
        if wrong == Wrong::Outside && !near_b(&p) {
            // Outside b's bounds by more than tol: certainly outside, and that deep at least.
            let d = (0..3)
                .map(|k| (bb.min[k] - p[k]).max(p[k] - bb.max[k]).max(0.0))
                .fold(0.0, f64::max);
            return Some(Penetration {
                at: p.into(),
                depth_m: d,
            });
        }
        let inside = winding_number(b, &p) > 0.5;
        if inside != (wrong == Wrong::Inside) {
            return None;
        }
        let depth_m = distance_to_surface(b, &p);
        (depth_m > tol).then_some(Penetration {
            at: p.into(),
            depth_m,
        })
    };
    for p in &a.vertices {
        if let Some(hit) = check(*p) {
            return Some(hit);
        }
    }
    let b_tris: Vec<(usize, Bounds)> = (0..b.triangles.len())
        .map(|i| (i, triangle_bounds(b, i)))
        .collect();
    let mut seen = std::collections::HashSet::new();
    let mut ts: Vec<f64> = Vec::new();
    for t in &a.triangles {
        for k in 0..3 {
            let (i, j) = (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]));
            if !seen.insert((i, j)) {
                continue;
            }
            let (p, q) = (a.vertices[i as usize], a.vertices[j as usize]);
            let eb = Bounds {
                min: Point3::new(p.x.min(q.x), p.y.min(q.y), p.z.min(q.z)),
                max: Point3::new(p.x.max(q.x), p.y.max(q.y), p.z.max(q.z)),
            };
            if wrong == Wrong::Inside && !boxes_meet(&eb, &bb, tol) {
                continue;
            }
            ts.clear();
            ts.push(0.0);
            for (bi, tb) in &b_tris {
                if !boxes_meet(&eb, tb, 0.0) {
                    continue;
                }
                let [ta, tb_, tc] = b.corners(*bi);
                if let Some(x) = segment_crosses(&p, &q, &ta, &tb_, &tc) {
                    ts.push(x);
                }
            }
            ts.push(1.0);
            ts.sort_by(f64::total_cmp);
            for w in ts.windows(2) {
                if w[1] - w[0] <= 1e-12 {
                    continue;
                }
                let m = p + (q - p) * (0.5 * (w[0] + w[1]));
                if let Some(hit) = check(m) {
                    return Some(hit);
                }
            }
        }
    }
    None
}

/// Where `inner` leaves the closed mesh `outer` by more than `tol`: a point of `inner`'s
/// surface outside `outer`, or of `outer`'s surface inside `inner`. `None` when it lies inside.
pub fn leaves(inner: &Mesh, outer: &Mesh, tol: f64) -> Option<Penetration> {
    sample_on_wrong_side(inner, outer, Wrong::Outside, tol)
        .or_else(|| sample_on_wrong_side(outer, inner, Wrong::Inside, tol))
}

/// Where the closed meshes `a` and `b` overlap by more than `tol`: a point of one's surface
/// inside the other. `None` when their interiors are apart (touching allowed).
pub fn overlap_point(a: &Mesh, b: &Mesh, tol: f64) -> Option<Penetration> {
    let (Some(ba), Some(bb)) = (a.bounds(), b.bounds()) else {
        return None;
    };
    if !boxes_meet(&ba, &bb, -tol) {
        return None;
    }
    sample_on_wrong_side(a, b, Wrong::Inside, tol)
        .or_else(|| sample_on_wrong_side(b, a, Wrong::Inside, tol))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::box_clip::{clip_to_box, AxisBox};
    use crate::geometry::primitives::{box_mesh, wigley};
    use nalgebra::Vector3;

    fn cube(side: f64, at: [f64; 3]) -> Mesh {
        box_mesh(side, side, side, 2, 2, 2).translated(Vector3::new(
            at[0],
            at[1] + side / 2.0,
            at[2],
        ))
    }

    #[test]
    fn winding_number_and_distance_of_a_box() {
        let m = box_mesh(10.0, 4.0, 2.0, 3, 2, 2);
        assert!((winding_number(&m, &Point3::new(5.0, 0.3, 1.0)) - 1.0).abs() < 1e-12);
        assert!(winding_number(&m, &Point3::new(15.0, 0.3, 1.0)).abs() < 1e-12);
        assert!((distance_to_surface(&m, &Point3::new(5.0, 0.3, 1.0)) - 1.0).abs() < 1e-12);
        assert!((distance_to_surface(&m, &Point3::new(13.0, 6.0, 1.0)) - 5.0).abs() < 1e-12);
    }

    #[test]
    fn a_box_cut_from_the_hull_is_inside_it_and_a_shifted_one_is_not() {
        let hull = wigley(100.0, 10.0, 6.25, 10.0, 40, 12);
        let bx = AxisBox {
            min: [20.0, -8.0, 0.0],
            max: [45.0, 8.0, 4.0],
        };
        let tank = clip_to_box(&hull, &bx).unwrap();
        assert_eq!(leaves(&tank, &hull, 1e-3), None);
        let out = leaves(&tank.translated(Vector3::new(0.0, 0.5, 0.0)), &hull, 1e-3).unwrap();
        assert!(out.depth_m > 0.1 && out.depth_m <= 0.5 + 1e-9, "{out:?}");
        // Lifted by half the tolerance: still taken as inside.
        assert_eq!(
            leaves(&tank.translated(Vector3::new(0.0, 0.0, 5e-4)), &hull, 1e-3),
            None
        );
    }

    #[test]
    fn a_dent_through_a_large_face_is_found() {
        // The inner box's vertices and edges all lie inside the outer one; only the outer's
        // surface reaching into the inner reveals it: a box whose top dips to a point 0.1 m
        // below the inner's top, away from the inner's top diagonal.
        let inner = box_mesh(10.0, 10.0, 2.0, 1, 1, 1); // x 0..10, y −5..5, z 0..2
        let mut b = crate::geometry::builder::MeshBuilder::default();
        let c: Vec<u32> = [
            [-1.0, -6.0, -1.0],
            [11.0, -6.0, -1.0],
            [11.0, 6.0, -1.0],
            [-1.0, 6.0, -1.0],
            [-1.0, -6.0, 3.0],
            [11.0, -6.0, 3.0],
            [11.0, 6.0, 3.0],
            [-1.0, 6.0, 3.0],
            [7.0, -2.0, 1.9],
        ]
        .iter()
        .map(|p| b.vertex(Point3::from(*p)))
        .collect();
        let centre = Point3::new(5.0, 0.0, 1.0);
        let face = |b: &mut crate::geometry::builder::MeshBuilder, i: usize, j: usize, k: usize| {
            let (p, q, r) = (b.point(c[i]), b.point(c[j]), b.point(c[k]));
            let out = ((p.coords + q.coords + r.coords) / 3.0) - centre.coords;
            b.triangle_outward(c[i], c[j], c[k], out);
        };
        for (i, j, k) in [
            (0, 1, 2),
            (0, 2, 3), // bottom
            (0, 1, 5),
            (0, 5, 4),
            (1, 2, 6),
            (1, 6, 5),
            (2, 3, 7),
            (2, 7, 6),
            (3, 0, 4),
            (3, 4, 7),
            (4, 5, 8),
            (5, 6, 8),
            (6, 7, 8),
            (7, 4, 8), // the dented top
        ] {
            face(&mut b, i, j, k);
        }
        let outer = b.finish();
        crate::geometry::validate::validate(&outer, &Default::default()).unwrap();
        let hit = leaves(&inner, &outer, 1e-3).unwrap();
        assert!((hit.depth_m - 0.1).abs() < 1e-9, "{hit:?}");
        assert_eq!(hit.at, Xyz([7.0, -2.0, 1.9]));
        // A shallower dent, above the inner's top, leaves it inside.
        let mut raised = outer.clone();
        for v in &mut raised.vertices {
            if v.z == 1.9 {
                v.z = 2.2;
            }
        }
        assert_eq!(leaves(&inner, &raised, 1e-3), None);
    }

    #[test]
    fn overlap_of_cubes() {
        let a = cube(2.0, [0.0, 0.0, 0.0]);
        // Sharing a face, and apart: no overlap; overlapping by 0.3: found.
        assert_eq!(overlap_point(&a, &cube(2.0, [2.0, 0.0, 0.0]), 1e-3), None);
        assert_eq!(overlap_point(&a, &cube(2.0, [5.0, 0.0, 0.0]), 1e-3), None);
        let hit = overlap_point(&a, &cube(2.0, [1.7, 0.5, 0.5]), 1e-3).unwrap();
        assert!(hit.depth_m > 1e-3 && hit.depth_m <= 0.3 + 1e-9, "{hit:?}");
        // One inside the other without touching surfaces.
        let hit = overlap_point(
            &cube(4.0, [0.0, 0.0, 0.0]),
            &cube(1.0, [1.0, 1.0, 1.0]),
            1e-3,
        );
        assert!(hit.is_some());
    }
}
