//! The hierarchical integration (`PreparedHull::integrate`: wholly wet nodes added from their
//! stored body-frame sums, only cut leaves clipped) equals the exhaustive pass that clips every
//! triangle (`integrate_exhaustive`) to 1e-12 relative, on every sample hull and on a refined
//! Wigley hull of about 300 000 triangles, at heels 0–90°, trims and drafts from nearly dry to
//! nearly submerged. "Relative" is to the quantity's size for this hull: |value|, or the
//! magnitude it has for the hull (its volume, waterplane box, surface area), whichever is
//! larger, so that a moment that vanishes by symmetry is judged on the hull's scale.

mod common;

use common::{root, shared_data};
use intact::geometry::primitives::{box_mesh, wigley};
use intact::geometry::stl::read_stl;
use intact::geometry::Mesh;
use intact::hydrostatics::integrals::PreparedHull;
use intact::hydrostatics::{FloatingPosition, WettedIntegrals};
use intact::ship::load_ship;
use nalgebra::Point3;

const TOLERANCE: f64 = 1e-12;

/// Scales of the hull: volume, a length, waterplane box area, surface area.
struct Scales {
    volume: f64,
    length: f64,
    plane: f64,
    surface: f64,
}

fn scales(mesh: &Mesh) -> Scales {
    let b = mesh.bounds().unwrap();
    let e = b.max - b.min;
    Scales {
        volume: mesh.signed_volume().abs(),
        length: e.x.max(e.y).max(e.z),
        plane: e.x * e.y.max(e.z),
        surface: mesh.surface_area(),
    }
}

/// Largest error over the integrals of one pose, relative as the module says; panics with
/// the quantity beyond [`TOLERANCE`].
fn compare(tag: &str, s: &Scales, fast: &WettedIntegrals, slow: &WettedIntegrals) -> f64 {
    let l = s.length;
    let rows: Vec<(&str, f64, f64, f64)> = vec![
        ("volume", fast.volume_m3, slow.volume_m3, s.volume),
        (
            "∫X dV",
            fast.volume_moment[0],
            slow.volume_moment[0],
            s.volume * l,
        ),
        (
            "∫Y dV",
            fast.volume_moment[1],
            slow.volume_moment[1],
            s.volume * l,
        ),
        (
            "∫Z dV",
            fast.volume_moment[2],
            slow.volume_moment[2],
            s.volume * l,
        ),
        (
            "A_W",
            fast.waterplane_area_m2,
            slow.waterplane_area_m2,
            s.plane,
        ),
        (
            "∫X dA",
            fast.waterplane_moment[0],
            slow.waterplane_moment[0],
            s.plane * l,
        ),
        (
            "∫Y dA",
            fast.waterplane_moment[1],
            slow.waterplane_moment[1],
            s.plane * l,
        ),
        (
            "∫X² dA",
            fast.waterplane_second[0],
            slow.waterplane_second[0],
            s.plane * l * l,
        ),
        (
            "∫Y² dA",
            fast.waterplane_second[1],
            slow.waterplane_second[1],
            s.plane * l * l,
        ),
        (
            "∫XY dA",
            fast.waterplane_second[2],
            slow.waterplane_second[2],
            s.plane * l * l,
        ),
        (
            "wetted",
            fast.wetted_surface_m2,
            slow.wetted_surface_m2,
            s.surface,
        ),
    ];
    let mut worst = 0.0f64;
    for (name, a, b, scale) in rows {
        let rel = (a - b).abs() / b.abs().max(scale);
        assert!(
            rel <= TOLERANCE,
            "{tag}: {name} {a} against {b} (relative {rel:e})"
        );
        worst = worst.max(rel);
    }
    // Extremes of the cut points: the same cut leaves, the same clipping, the same numbers.
    for k in 0..4 {
        let (a, b) = (fast.waterline_extent[k], slow.waterline_extent[k]);
        assert!(
            a == b || (a.is_nan() && b.is_nan()),
            "{tag}: extent {k}: {a} {b}"
        );
    }
    worst
}

/// Poses from nearly dry to nearly submerged: heels `heels_deg`, trims −2°, 0, 1.5°, and the
/// reference point 5 %, 40 %, 75 % and 105 % of the hull's height below the water.
fn poses(heels_deg: &[f64], height: f64) -> Vec<FloatingPosition> {
    let mut out = Vec::new();
    for &h in heels_deg {
        for t in [-2.0f64, 0.0, 1.5] {
            for f in [0.05, 0.4, 0.75, 1.05] {
                out.push(FloatingPosition {
                    heel_rad: h.to_radians(),
                    trim_rad: t.to_radians(),
                    depth_m: f * height,
                });
            }
        }
    }
    out
}

/// Every pose on `mesh` prepared about (x_ref, 0, 0); returns the worst relative error.
fn check(tag: &str, mesh: &Mesh, x_ref: f64, heels_deg: &[f64]) -> f64 {
    let hull = PreparedHull::new(mesh, Point3::new(x_ref, 0.0, 0.0));
    let s = scales(mesh);
    let b = mesh.bounds().unwrap();
    let mut worst = 0.0f64;
    for pos in poses(heels_deg, b.max.z - b.min.z) {
        let t = format!("{tag} at {pos:?}");
        let (fast, slow) = (hull.integrate(&pos), hull.integrate_exhaustive(&pos));
        worst = worst.max(compare(&t, &s, &fast, &slow));
    }
    eprintln!(
        "{tag}: {} triangles, worst relative difference {worst:e}",
        mesh.triangle_count()
    );
    worst
}

fn every_degree_step(step: f64) -> Vec<f64> {
    (0..=(90.0 / step) as usize)
        .map(|i| i as f64 * step)
        .collect()
}

#[test]
fn box_barges_equal_the_exhaustive_pass() {
    // Coarse and fine, and a draft that puts the water exactly on a vertex row (z = 1.25·k).
    for (nx, ny, nz) in [(1, 1, 1), (10, 4, 4), (60, 12, 16)] {
        let mesh = box_mesh(60.0, 12.0, 5.0, nx, ny, nz);
        check(
            &format!("box {nx}x{ny}x{nz}"),
            &mesh,
            30.0,
            &every_degree_step(5.0),
        );
        let hull = PreparedHull::new(&mesh, Point3::new(30.0, 0.0, 0.0));
        let pos = FloatingPosition::upright(2.5);
        compare(
            "box on a vertex row",
            &scales(&mesh),
            &hull.integrate(&pos),
            &hull.integrate_exhaustive(&pos),
        );
    }
}

#[test]
fn wigley_and_s175_equal_the_exhaustive_pass() {
    let mesh = wigley(100.0, 10.0, 6.25, 10.0, 100, 32);
    check("wigley 100x32", &mesh, 50.0, &every_degree_step(2.5));
    let ship = load_ship(&root().join("ships/s175/ship.toml")).unwrap();
    check("S175", &ship.hull.mesh, 87.5, &every_degree_step(2.5));
    let ship = load_ship(&root().join("ships/wigley/ship.toml")).unwrap();
    check(
        "wigley sample",
        &ship.hull.mesh,
        50.0,
        &every_degree_step(5.0),
    );
}

#[test]
fn dtmb_5415_and_dtc_equal_the_exhaustive_pass() {
    let Some(dir) = shared_data() else { return };
    let dtmb = read_stl(&dir.join("dtmb5415/dtmb5415.stl")).unwrap();
    check("DTMB 5415", &dtmb, 71.0, &every_degree_step(2.5));
    let dtc = read_stl(&dir.join("dtc/DTC-scaled.stl.gz")).unwrap();
    check("DTC", &dtc, 0.5 * 355.0 / 59.407, &every_degree_step(10.0));
}

/// A Wigley hull refined to about 300 000 triangles (the exhaustive pass in parallel chunks).
#[test]
fn a_300k_triangle_hull_equals_the_exhaustive_pass() {
    let mesh = wigley(100.0, 10.0, 6.25, 10.0, 560, 84);
    assert!(
        (280_000..340_000).contains(&mesh.triangle_count()),
        "{} triangles",
        mesh.triangle_count()
    );
    check("wigley 560x84", &mesh, 50.0, &[0.0, 10.0, 30.0, 60.0, 90.0]);
}
