//! Closed test hulls with known volumes: box, polygonal horizontal cylinder, Wigley hull,
//! and a 1→4 refinement for invariance tests.

use std::collections::HashMap;

use nalgebra::{Point3, Vector3};

use super::builder::MeshBuilder;
use super::mesh::Mesh;

/// Box x ∈ [0, L], y ∈ [−B/2, B/2], z ∈ [0, D]; each face an `n × m` grid of cells,
/// two triangles per cell, outward oriented. Volume L·B·D.
pub fn box_mesh(
    length_m: f64,
    breadth_m: f64,
    depth_m: f64,
    nx: usize,
    ny: usize,
    nz: usize,
) -> Mesh {
    let (nx, ny, nz) = (nx.max(1), ny.max(1), nz.max(1));
    let n = [nx, ny, nz];
    // Coordinates from lattice indices by one formula, so shared face edges weld exactly.
    let coord = |axis: usize, i: usize| -> f64 {
        let t = i as f64 / n[axis] as f64;
        match axis {
            0 => length_m * t,
            1 => breadth_m * (t - 0.5),
            _ => depth_m * t,
        }
    };
    let mut b = MeshBuilder::with_capacity(
        2 * (nx * ny + ny * nz + nx * nz) + 2,
        4 * (nx * ny + ny * nz + nx * nz),
    );
    for axis in 0..3 {
        let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
        for side in [0, n[axis]] {
            let mut outward = Vector3::zeros();
            outward[axis] = if side == 0 { -1.0 } else { 1.0 };
            for i in 0..n[u] {
                for j in 0..n[v] {
                    let mut corner = |di: usize, dj: usize| {
                        let mut p = Point3::origin();
                        p[axis] = coord(axis, side);
                        p[u] = coord(u, i + di);
                        p[v] = coord(v, j + dj);
                        b.vertex(p)
                    };
                    let (p00, p10, p11, p01) =
                        (corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1));
                    b.triangle_outward(p00, p10, p11, outward);
                    b.triangle_outward(p00, p11, p01, outward);
                }
            }
        }
    }
    b.finish()
}

/// Horizontal circular cylinder approximated by a regular `n_around`-gon (a vertex at the
/// bottom, y = 0, z = 0), axis along x at y = 0, z = R, x ∈ [0, L], `n_along` segments,
/// end caps fanned from the axis. Volume (n/2)·R²·sin(2π/n)·L.
pub fn horizontal_cylinder(length_m: f64, radius_m: f64, n_around: usize, n_along: usize) -> Mesh {
    let (n, m) = (n_around.max(3), n_along.max(1));
    let mut b = MeshBuilder::with_capacity(n * (m + 1) + 2, 2 * n * (m + 1));
    let ring_point = |i: usize, k: usize| {
        let phi = std::f64::consts::TAU * (k % n) as f64 / n as f64;
        Point3::new(
            length_m * i as f64 / m as f64,
            radius_m * phi.sin(),
            radius_m - radius_m * phi.cos(),
        )
    };
    for i in 0..m {
        for k in 0..n {
            let p00 = b.vertex(ring_point(i, k));
            let p10 = b.vertex(ring_point(i + 1, k));
            let p11 = b.vertex(ring_point(i + 1, k + 1));
            let p01 = b.vertex(ring_point(i, k + 1));
            let c = ring_point(i, k) + (ring_point(i + 1, k + 1) - ring_point(i, k)) * 0.5;
            let radial = Vector3::new(0.0, c.y, c.z - radius_m);
            b.triangle_outward(p00, p10, p11, radial);
            b.triangle_outward(p00, p11, p01, radial);
        }
    }
    for (i, outward) in [(0, -Vector3::x()), (m, Vector3::x())] {
        let centre = b.vertex(Point3::new(length_m * i as f64 / m as f64, 0.0, radius_m));
        for k in 0..n {
            let p0 = b.vertex(ring_point(i, k));
            let p1 = b.vertex(ring_point(i, k + 1));
            b.triangle_outward(centre, p0, p1, outward);
        }
    }
    b.finish()
}

/// Wigley hull: y = (B/2)(1−ξ²)(1−ζ²), ξ = (2x−L)/L, ζ = (T−z)/T for z ≤ T, vertical sides
/// y = (B/2)(1−ξ²) for T < z ≤ D, flat deck at D. `nx` station intervals, `nz` intervals
/// below the waterline (and proportionally many above). Pinched at the keel and both ends.
/// Enclosed volume (4/9)·L·B·T + (2/3)·L·B·(D−T) analytically.
pub fn wigley(
    length_m: f64,
    breadth_m: f64,
    draft_m: f64,
    depth_m: f64,
    nx: usize,
    nz: usize,
) -> Mesh {
    let (nx, nz) = (nx.max(2), nz.max(1));
    let n_above = if depth_m > draft_m {
        ((nz as f64 * (depth_m - draft_m) / draft_m).ceil() as usize).max(1)
    } else {
        0
    };
    let mut levels: Vec<f64> = (0..=nz).map(|k| draft_m * k as f64 / nz as f64).collect();
    levels.extend((1..=n_above).map(|k| draft_m + (depth_m - draft_m) * k as f64 / n_above as f64));
    let station = |i: usize| -> Vec<Point3<f64>> {
        let x = length_m * i as f64 / nx as f64;
        let xi = (2.0 * x - length_m) / length_m;
        let fx = 1.0 - xi * xi;
        let mut pts: Vec<Point3<f64>> = levels
            .iter()
            .map(|&z| {
                let fz = if z <= draft_m {
                    let zeta = (draft_m - z) / draft_m;
                    1.0 - zeta * zeta
                } else {
                    1.0
                };
                Point3::new(x, 0.5 * breadth_m * fx * fz, z)
            })
            .collect();
        pts.push(Point3::new(x, 0.0, depth_m));
        pts
    };
    let mut b =
        MeshBuilder::with_capacity((nx + 1) * (levels.len() + 1) * 2, 4 * nx * levels.len());
    let mut prev: Vec<u32> = station(0).into_iter().map(|p| b.vertex(p)).collect();
    for i in 1..=nx {
        let cur: Vec<u32> = station(i).into_iter().map(|p| b.vertex(p)).collect();
        for k in 0..cur.len() - 1 {
            // Outward on the port side for polylines running keel → deck (see offsets.rs).
            b.triangle(prev[k], prev[k + 1], cur[k]);
            b.triangle(prev[k + 1], cur[k + 1], cur[k]);
        }
        prev = cur;
    }
    b.mirror_port_to_starboard();
    b.finish()
}

/// Every triangle split into four at its edge midpoints (midpoints shared between
/// neighbours, so a closed mesh stays closed); same surface, four times the triangles.
pub fn retriangulated(mesh: &Mesh) -> Mesh {
    let mut vertices = mesh.vertices.clone();
    let mut mid: HashMap<(u32, u32), u32> = HashMap::with_capacity(mesh.triangles.len() * 2);
    let mut midpoint = |a: u32, b: u32, vertices: &mut Vec<Point3<f64>>| -> u32 {
        *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
            let p = nalgebra::center(&vertices[a as usize], &vertices[b as usize]);
            vertices.push(p);
            (vertices.len() - 1) as u32
        })
    };
    let mut triangles = Vec::with_capacity(mesh.triangles.len() * 4);
    for &[a, b, c] in &mesh.triangles {
        let ab = midpoint(a, b, &mut vertices);
        let bc = midpoint(b, c, &mut vertices);
        let ca = midpoint(c, a, &mut vertices);
        triangles.extend_from_slice(&[[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
    }
    Mesh::new(vertices, triangles)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::validate::{validate, ValidationHints};

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn box_is_valid_and_has_exact_volume() {
        let m = box_mesh(100.0, 20.0, 10.0, 20, 4, 4);
        let r = validate(&m, &ValidationHints::default()).unwrap();
        assert!(
            rel(r.volume_m3, 100.0 * 20.0 * 10.0) < 1e-12,
            "{}",
            r.volume_m3
        );
        // Surface grid: V − E + F = 2 for a sphere-like closed surface.
        assert_eq!(r.euler_characteristic, 2);
        let area = 2.0 * (100.0 * 20.0 + 100.0 * 10.0 + 20.0 * 10.0);
        assert!(rel(r.surface_area_m2, area) < 1e-12);
        assert_eq!(r.triangles, 4 * (20 * 4 + 4 * 4 + 20 * 4));
        let bb = m.bounds().unwrap();
        assert_eq!((bb.min.y, bb.max.y), (-10.0, 10.0));
    }

    #[test]
    fn cylinder_volume_is_the_polygon_formula_and_tends_to_pi_r2_l() {
        let (l, r) = (30.0, 4.0);
        let mut last_err = f64::INFINITY;
        for n in [6, 12, 24, 48, 96] {
            let m = horizontal_cylinder(l, r, n, 5);
            let rep = validate(&m, &ValidationHints::default()).unwrap();
            let poly = 0.5 * n as f64 * r * r * (std::f64::consts::TAU / n as f64).sin() * l;
            assert!(rel(rep.volume_m3, poly) < 1e-12, "n={n}");
            let err = rel(rep.volume_m3, std::f64::consts::PI * r * r * l);
            assert!(err < last_err);
            last_err = err;
        }
        assert!(last_err < 1e-3);
        let bb = horizontal_cylinder(l, r, 7, 1).bounds().unwrap();
        assert!(bb.min.z.abs() < 1e-15, "vertex at the bottom");
    }

    #[test]
    fn wigley_volume_converges_at_second_order() {
        let (l, b, t, d) = (100.0, 10.0, 6.25, 10.0);
        let exact = 4.0 / 9.0 * l * b * t + 2.0 / 3.0 * l * b * (d - t);
        let mut errs = Vec::new();
        for n in [8, 16, 32, 64] {
            let m = wigley(l, b, t, d, 2 * n, n);
            let r = validate(&m, &ValidationHints::default()).unwrap();
            assert_eq!(r.euler_characteristic, 2);
            errs.push((exact - r.volume_m3) / exact);
        }
        eprintln!("wigley relative volume errors {errs:?}");
        for w in errs.windows(2) {
            let ratio = w[0] / w[1];
            assert!((3.5..4.5).contains(&ratio), "errors {errs:?}");
        }
        assert!(errs[3].abs() < 1e-3, "{errs:?}");
    }

    #[test]
    fn wigley_is_pinched_without_duplicate_vertices() {
        let m = wigley(100.0, 10.0, 6.25, 10.0, 10, 5);
        let mut keys: Vec<[u64; 3]> = m
            .vertices
            .iter()
            .map(|p| [p.x.to_bits(), (p.y + 0.0).to_bits(), p.z.to_bits()])
            .collect();
        keys.sort_unstable();
        keys.dedup();
        assert_eq!(keys.len(), m.vertices.len());
        let bb = m.bounds().unwrap();
        assert!((bb.max.y - 5.0).abs() < 1e-12 && (bb.min.y + 5.0).abs() < 1e-12);
    }

    #[test]
    fn retriangulation_keeps_the_closed_surface() {
        let m = wigley(100.0, 10.0, 6.25, 10.0, 10, 5);
        let r0 = validate(&m, &ValidationHints::default()).unwrap();
        let r1 = validate(&retriangulated(&m), &ValidationHints::default()).unwrap();
        assert_eq!(r1.triangles, 4 * r0.triangles);
        assert!(rel(r1.volume_m3, r0.volume_m3) < 1e-12);
        assert!(rel(r1.surface_area_m2, r0.surface_area_m2) < 1e-12);
    }
}
