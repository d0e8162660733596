//! A closed mesh cut by a half-space, returned closed: the part of every triangle inside
//! the half-space is kept (exactly, in the plane's own arithmetic), and the cut is closed by
//! a planar cap triangulated from the cut loops (several loops, holes, any nesting).
//!
//! Vertices within a relative 1e-11 of the plane are taken as on it. A triangle lying in the
//! plane is kept when it faces out of the half-space (it is then part of the new boundary)
//! and dropped otherwise. The kept surface's open edges all lie in the plane; reversed and
//! chained into loops, they bound the cap.

use nalgebra::{Point3, Vector3};

use super::builder::MeshBuilder;
use super::cap::{triangulate_loops, CapFailure};
use super::error::Xyz;
use super::fasthash::{fast_map, FastMap};
use super::mesh::Mesh;

/// The closed half-space `normal · p ≤ offset` (the normal points out of it; any length).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfSpace {
    pub normal: Vector3<f64>,
    pub offset: f64,
}

impl HalfSpace {
    /// The half-space bounded by the plane through `point` with outward `normal`.
    pub fn through(point: Point3<f64>, normal: Vector3<f64>) -> Self {
        Self {
            normal,
            offset: normal.dot(&point.coords),
        }
    }

    /// Signed distance of `p` from the plane, positive outside.
    pub fn distance(&self, p: &Point3<f64>) -> f64 {
        (self.normal.dot(&p.coords) - self.offset) / self.normal.norm()
    }
}

impl std::fmt::Display for HalfSpace {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let n = self.normal;
        write!(
            f,
            "{:.6}·x + {:.6}·y + {:.6}·z ≤ {:.6}",
            n.x, n.y, n.z, self.offset
        )
    }
}

/// Why a cut could not be closed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ClipError {
    #[error("the plane {plane} has a normal of zero length")]
    ZeroNormal { plane: String },
    #[error(
        "cutting by {plane}: the cut edges do not close into loops near {at} (the mesh is not \
         closed there)"
    )]
    OpenCut { plane: String, at: Xyz },
    #[error(
        "cutting by {plane}: the cut section near {at} {what}, so it cannot be closed (does \
         the mesh intersect itself?)"
    )]
    Cap {
        plane: String,
        at: Xyz,
        what: &'static str,
    },
}

/// Relative distance (to the mesh's size) within which a vertex counts as on the plane.
const ON_PLANE: f64 = 1e-11;

/// The part of the closed, outward-oriented `mesh` inside `keep`, closed by a cap in the
/// plane. An empty mesh when nothing is inside.
pub fn clip_half_space(mesh: &Mesh, keep: &HalfSpace) -> Result<Mesh, ClipError> {
    let plane = || keep.to_string();
    let norm = keep.normal.norm();
    if norm == 0.0 || !norm.is_finite() {
        return Err(ClipError::ZeroNormal { plane: plane() });
    }
    let n = keep.normal / norm;
    let d = keep.offset / norm;
    let Some(bounds) = mesh.bounds() else {
        return Ok(Mesh::default());
    };
    let tol = ON_PLANE * bounds.size().norm().max(d.abs());
    let s: Vec<f64> = mesh
        .vertices
        .iter()
        .map(|p| {
            let v = n.dot(&p.coords) - d;
            if v.abs() <= tol {
                0.0
            } else {
                v
            }
        })
        .collect();
    if s.iter().all(|&v| v < 0.0) {
        return Ok(mesh.clone());
    }
    if s.iter().all(|&v| v > 0.0) {
        return Ok(Mesh::default());
    }

    let mut b = MeshBuilder::with_capacity(mesh.vertices.len(), mesh.triangles.len());
    let mut kept_index: Vec<Option<u32>> = vec![None; mesh.vertices.len()];
    let mut vertex = |b: &mut MeshBuilder, i: u32| -> u32 {
        *kept_index[i as usize].get_or_insert_with(|| b.vertex(mesh.vertices[i as usize]))
    };
    let mut cut: FastMap<(u32, u32), u32> = fast_map(64);
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let sv = [s[tri[0] as usize], s[tri[1] as usize], s[tri[2] as usize]];
        let inside = sv.iter().all(|&v| v <= 0.0);
        let outside = sv.iter().all(|&v| v >= 0.0);
        if inside && outside {
            // In the plane: part of the new boundary only when it faces out of `keep`.
            if mesh.area_vector(t).dot(&n) > 0.0 {
                let [p, q, r] = tri.map(|i| vertex(&mut b, i));
                b.triangle(p, q, r);
            }
            continue;
        }
        if inside {
            let [p, q, r] = tri.map(|i| vertex(&mut b, i));
            b.triangle(p, q, r);
            continue;
        }
        if outside {
            continue;
        }
        // Straddles the plane: keep the polygon on the inside (3 or 4 corners).
        let mut poly = [0u32; 4];
        let mut m = 0;
        for k in 0..3 {
            let (i, j) = (tri[k], tri[(k + 1) % 3]);
            let (si, sj) = (sv[k], sv[(k + 1) % 3]);
            if si <= 0.0 {
                poly[m] = vertex(&mut b, i);
                m += 1;
            }
            if (si < 0.0 && sj > 0.0) || (si > 0.0 && sj < 0.0) {
                // Computed from the edge's lower-numbered end, so both triangles sharing the
                // edge get the same point.
                let (lo, hi) = (i.min(j), i.max(j));
                poly[m] = *cut.entry((lo, hi)).or_insert_with(|| {
                    let (a, c) = (mesh.vertices[lo as usize], mesh.vertices[hi as usize]);
                    let (sa, sc) = (s[lo as usize], s[hi as usize]);
                    b.vertex(a + (c - a) * (sa / (sa - sc)))
                });
                m += 1;
            }
        }
        b.triangle(poly[0], poly[1], poly[2]);
        if m == 4 {
            b.triangle(poly[0], poly[2], poly[3]);
        }
    }
    let mut kept = b.finish();
    close_with_cap(&mut kept, &n, &plane)?;
    Ok(kept)
}

/// Adds to `mesh` the cap closing its open edges, which lie in the plane with unit normal `n`
/// (the cap faces along `n`).
fn close_with_cap(
    mesh: &mut Mesh,
    n: &Vector3<f64>,
    plane: &dyn Fn() -> String,
) -> Result<(), ClipError> {
    let mut directed: FastMap<(u32, u32), u32> = fast_map(mesh.triangles.len() * 2);
    for t in &mesh.triangles {
        for k in 0..3 {
            *directed.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
        }
    }
    // Cap edges: the open edges reversed; a pair running both ways cancels (the kept surface
    // closes on itself there).
    let mut cap_edges: Vec<(u32, u32)> = directed
        .keys()
        .filter(|&&(a, b)| !directed.contains_key(&(b, a)))
        .map(|&(a, b)| (b, a))
        .collect();
    if cap_edges.is_empty() {
        return Ok(());
    }
    cap_edges.sort_unstable();
    let at = |i: u32| Xyz::from(mesh.vertices[i as usize]);
    // Plane coordinates with u × v = n, so a counter-clockwise cap faces along n.
    let a = if n.x.abs() <= n.y.abs() && n.x.abs() <= n.z.abs() {
        Vector3::x()
    } else if n.y.abs() <= n.z.abs() {
        Vector3::y()
    } else {
        Vector3::z()
    };
    let u = (a - n * n.dot(&a)).normalize();
    let v = n.cross(&u);
    let mut local: FastMap<u32, usize> = fast_map(cap_edges.len() * 2);
    let mut ids: Vec<u32> = Vec::new();
    for &(p, q) in &cap_edges {
        for i in [p, q] {
            local.entry(i).or_insert_with(|| {
                ids.push(i);
                ids.len() - 1
            });
        }
    }
    let pts2: Vec<[f64; 2]> = ids
        .iter()
        .map(|&i| {
            let p = mesh.vertices[i as usize].coords;
            [p.dot(&u), p.dot(&v)]
        })
        .collect();
    let mut out_edges: Vec<Vec<usize>> = vec![Vec::new(); ids.len()];
    for &(p, q) in &cap_edges {
        out_edges[local[&p]].push(local[&q]);
    }
    let mut loops: Vec<Vec<usize>> = Vec::new();
    let mut remaining = cap_edges.len();
    while remaining > 0 {
        let start = (0..ids.len())
            .find(|&i| !out_edges[i].is_empty())
            .expect("edges remain");
        let mut l = vec![start];
        let mut prev = start;
        let mut cur = take_edge(&mut out_edges, &pts2, None, start);
        remaining -= 1;
        while cur != start {
            if out_edges[cur].is_empty() {
                return Err(ClipError::OpenCut {
                    plane: plane(),
                    at: at(ids[cur]),
                });
            }
            l.push(cur);
            let next = take_edge(&mut out_edges, &pts2, Some(prev), cur);
            remaining -= 1;
            prev = cur;
            cur = next;
            if l.len() > cap_edges.len() {
                return Err(ClipError::OpenCut {
                    plane: plane(),
                    at: at(ids[cur]),
                });
            }
        }
        loops.push(l);
    }
    let tris = triangulate_loops(&pts2, &loops).map_err(|f| {
        let (i, what) = match f {
            CapFailure::Degenerate { at } => (at, "encloses no area"),
            CapFailure::HoleOutside { at } => (at, "has a hole outside its boundary"),
            CapFailure::NotSimple { at } => (at, "crosses itself"),
        };
        ClipError::Cap {
            plane: plane(),
            at: at(ids[i]),
            what,
        }
    })?;
    mesh.triangles
        .extend(tris.iter().map(|t| [ids[t[0]], ids[t[1]], ids[t[2]]]));
    Ok(())
}

/// Removes and returns the edge leaving `cur`: the only one, or, where loops touch at `cur`,
/// the one turning most to the left after arriving from `prev` (so that each loop stays
/// simple).
fn take_edge(
    out_edges: &mut [Vec<usize>],
    pts: &[[f64; 2]],
    prev: Option<usize>,
    cur: usize,
) -> usize {
    let edges = &mut out_edges[cur];
    let k = match (edges.len(), prev) {
        (1, _) | (_, None) => 0,
        (_, Some(p)) => {
            let c = pts[cur];
            let din = [c[0] - pts[p][0], c[1] - pts[p][1]];
            let turn = |w: usize| {
                let dout = [pts[w][0] - c[0], pts[w][1] - c[1]];
                let cr = din[0] * dout[1] - din[1] * dout[0];
                let dot = din[0] * dout[0] + din[1] * dout[1];
                cr.atan2(dot)
            };
            (0..edges.len())
                .max_by(|&a, &b| turn(edges[a]).total_cmp(&turn(edges[b])))
                .expect("non-empty")
        }
    };
    edges.swap_remove(k)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::{box_mesh, horizontal_cylinder, retriangulated};
    use crate::geometry::validate::{validate, ValidationHints};

    fn valid(m: &Mesh) -> f64 {
        validate(m, &ValidationHints::default())
            .unwrap_or_else(|e| panic!("{e}"))
            .volume_m3
    }

    fn plane(normal: [f64; 3], point: [f64; 3]) -> HalfSpace {
        HalfSpace::through(Point3::from(point), Vector3::from(normal))
    }

    #[test]
    fn a_box_cut_anywhere_is_a_closed_box_of_the_right_volume() {
        let m = box_mesh(10.0, 4.0, 2.0, 5, 2, 2);
        // Through vertices (x = 4), between them (x = 3.3), obliquely, and on a face.
        for (h, want) in [
            (plane([1.0, 0.0, 0.0], [4.0, 0.0, 0.0]), 4.0 * 8.0),
            (plane([-1.0, 0.0, 0.0], [3.3, 0.0, 0.0]), 6.7 * 8.0),
            (plane([0.0, 0.0, 1.0], [0.0, 0.0, 0.5]), 10.0 * 4.0 * 0.5),
            (plane([0.0, 1.0, 1.0], [0.0, 0.0, 1.0]), 0.0),
            (plane([0.0, 0.0, -1.0], [0.0, 0.0, 0.0]), 80.0),
            (plane([0.0, 0.0, 1.0], [0.0, 0.0, 2.0]), 80.0),
        ] {
            let c = clip_half_space(&m, &h).unwrap();
            if want == 0.0 {
                // y + z ≤ 1 over y ∈ [−2, 2], z ∈ [0, 2]: the section's area is
                // ∫ clamp(1 − y, 0, 2) dy = 2 (y ∈ [−2, −1]) + 2 (y ∈ [−1, 1]), × 10.
                assert!(
                    (valid(&c) - 10.0 * (2.0 + 2.0)).abs() < 1e-9,
                    "{}",
                    valid(&c)
                );
            } else {
                assert!((valid(&c) - want).abs() < 1e-9, "{h}: {}", valid(&c));
            }
        }
        // Nothing inside: empty; the face itself from outside: empty.
        let c = clip_half_space(&m, &plane([0.0, 0.0, 1.0], [0.0, 0.0, 0.0])).unwrap();
        assert!(c.triangles.is_empty());
        let c = clip_half_space(&m, &plane([1.0, 0.0, 0.0], [-1.0, 0.0, 0.0])).unwrap();
        assert!(c.triangles.is_empty());
    }

    #[test]
    fn two_disjoint_boxes_cut_together_give_two_cap_loops() {
        let a = box_mesh(2.0, 2.0, 2.0, 2, 2, 2);
        let b = a.translated(Vector3::new(5.0, 0.0, 0.0));
        let two = Mesh::new(
            a.vertices.iter().chain(&b.vertices).copied().collect(),
            a.triangles
                .iter()
                .copied()
                .chain(
                    b.triangles
                        .iter()
                        .map(|t| t.map(|i| i + a.vertices.len() as u32)),
                )
                .collect(),
        );
        let c = clip_half_space(&two, &plane([0.0, 0.0, 1.0], [0.0, 0.0, 0.7])).unwrap();
        assert!((valid(&c) - 2.0 * 4.0 * 0.7).abs() < 1e-12);
    }

    #[test]
    fn a_torus_like_ring_cut_across_its_axis_has_a_cap_with_a_hole() {
        let ring = square_ring(6.0, 2.0, 3.0);
        assert!((valid(&ring) - (36.0 - 4.0) * 3.0).abs() < 1e-9);
        let c = clip_half_space(&ring, &plane([0.0, 0.0, 1.0], [0.0, 0.0, 1.2])).unwrap();
        assert!((valid(&c) - 32.0 * 1.2).abs() < 1e-9, "{}", valid(&c));
        // Cut along the axis: two loops (the ring's two sides).
        let c = clip_half_space(&ring, &plane([1.0, 0.0, 0.0], [0.5, 0.0, 0.0])).unwrap();
        // x ≤ 0.5 of the ring centred at 0: x ∈ [−3, −1] full 6 wide, x ∈ [−1, 0.5] two 2-wide legs.
        assert!((valid(&c) - (2.0 * 6.0 + 1.5 * 4.0) * 3.0).abs() < 1e-9);
    }

    /// A square ring (outer side `outer`, inner hole side `inner`, height `h`) centred on the z
    /// axis, as one closed mesh: four boxes' outer faces welded along the corners.
    fn square_ring(outer: f64, inner: f64, h: f64) -> Mesh {
        let (o, i) = (outer / 2.0, inner / 2.0);
        let mut b = MeshBuilder::default();
        let ring_pts = |r: f64| [[r, r], [-r, r], [-r, -r], [r, -r]];
        let (po, pi) = (ring_pts(o), ring_pts(i));
        let v = |b: &mut MeshBuilder, p: [f64; 2], z: f64| b.vertex(Point3::new(p[0], p[1], z));
        for k in 0..4 {
            let k1 = (k + 1) % 4;
            let (a0, a1, b0, b1) = (po[k], po[k1], pi[k], pi[k1]);
            let (oa0, oa1, ob0, ob1) = (
                v(&mut b, a0, 0.0),
                v(&mut b, a1, 0.0),
                v(&mut b, b0, 0.0),
                v(&mut b, b1, 0.0),
            );
            let (ta0, ta1, tb0, tb1) = (
                v(&mut b, a0, h),
                v(&mut b, a1, h),
                v(&mut b, b0, h),
                v(&mut b, b1, h),
            );
            // Top (faces +z), bottom (−z), outer wall, inner wall.
            b.triangle_outward(ta0, ta1, tb1, Vector3::z());
            b.triangle_outward(ta0, tb1, tb0, Vector3::z());
            b.triangle_outward(oa0, oa1, ob1, -Vector3::z());
            b.triangle_outward(oa0, ob1, ob0, -Vector3::z());
            let mid = [0.5 * (a0[0] + a1[0]), 0.5 * (a0[1] + a1[1]), 0.0];
            let out = Vector3::new(mid[0], mid[1], 0.0);
            b.triangle_outward(oa0, oa1, ta1, out);
            b.triangle_outward(oa0, ta1, ta0, out);
            b.triangle_outward(ob0, ob1, tb1, -out);
            b.triangle_outward(ob0, tb1, tb0, -out);
        }
        b.finish()
    }

    #[test]
    fn a_cylinder_cut_obliquely_converges_to_the_analytic_wedge() {
        // Cylinder of radius R along x, axis at z = R, cut by the plane through the axis'
        // midpoint x = L/2 tilted: keep z − R ≤ tan α (x − L/2). The kept volume is half the
        // cylinder for any α with |tan α|·L/2 ≤ R … exactly πR²L/2 in the limit.
        let (l, r) = (10.0, 2.0);
        let mut last = f64::INFINITY;
        for n in [12, 24, 48, 96, 192] {
            let m = horizontal_cylinder(l, r, n, 8);
            let h = plane([-0.3, 0.0, 1.0], [l / 2.0, 0.0, r]);
            let c = clip_half_space(&m, &h).unwrap();
            let poly = 0.5 * n as f64 * r * r * (std::f64::consts::TAU / n as f64).sin() * l;
            // The polygonal cylinder is centrally symmetric about the axis midpoint for even n,
            // so the plane through it halves the polygonal volume exactly.
            assert!((valid(&c) - poly / 2.0).abs() < 1e-9 * poly, "n = {n}");
            let exact = std::f64::consts::PI * r * r * l / 2.0;
            let err = (valid(&c) - exact).abs() / exact;
            assert!(err < last);
            last = err;
        }
        assert!(last < 1e-3);
    }

    #[test]
    fn cutting_a_sphere_converges_to_the_spherical_cap() {
        let r = 3.0;
        let h = 1.2; // cap height kept: z ≤ −r + h
        let exact = std::f64::consts::PI * h * h * (3.0 * r - h) / 3.0;
        let mut errs = Vec::new();
        for n in [8, 16, 32, 64] {
            let s = uv_sphere(r, n);
            let c = clip_half_space(&s, &plane([0.0, 0.0, 1.0], [0.0, 0.0, -r + h])).unwrap();
            errs.push((valid(&c) - exact).abs() / exact);
        }
        for w in errs.windows(2) {
            assert!(w[1] < w[0] / 3.0, "{errs:?}");
        }
        assert!(errs[3] < 2e-3, "{errs:?}");
    }

    /// A latitude–longitude sphere of radius `r` about the origin, `n` bands, 2n meridians.
    pub(crate) fn uv_sphere(r: f64, n: usize) -> Mesh {
        let mut b = MeshBuilder::default();
        let p = |i: usize, j: usize| {
            let th = std::f64::consts::PI * i as f64 / n as f64;
            let ph = std::f64::consts::PI * (j % (2 * n)) as f64 / n as f64;
            if i == 0 || i == n {
                return Point3::new(0.0, 0.0, r * th.cos());
            }
            Point3::new(
                r * th.sin() * ph.cos(),
                r * th.sin() * ph.sin(),
                r * th.cos(),
            )
        };
        for i in 0..n {
            for j in 0..2 * n {
                let (a, bb, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
                let out = (a.coords + c.coords) * 0.5;
                let (ia, ib, ic, id) = (b.vertex(a), b.vertex(bb), b.vertex(c), b.vertex(d));
                b.triangle_outward(ia, ib, ic, out);
                b.triangle_outward(ia, ic, id, out);
            }
        }
        b.finish()
    }

    #[test]
    fn clipping_is_invariant_under_translation_and_retriangulation() {
        let m = horizontal_cylinder(10.0, 2.0, 24, 6);
        let h = plane([0.2, 1.0, 0.5], [3.0, 0.4, 1.5]);
        let v0 = valid(&clip_half_space(&m, &h).unwrap());
        let shift = Vector3::new(120.0, -7.0, 3.0);
        let moved = HalfSpace::through(Point3::new(3.0, 0.4, 1.5) + shift, h.normal);
        let v1 = valid(&clip_half_space(&m.translated(shift), &moved).unwrap());
        let v2 = valid(&clip_half_space(&retriangulated(&m), &h).unwrap());
        assert!((v1 - v0).abs() < 1e-9 * v0, "{v0} {v1}");
        assert!((v2 - v0).abs() < 1e-9 * v0, "{v0} {v2}");
    }
}
