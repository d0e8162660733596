//! Benchmarks of the hydrostatic engine: one free-trim GZ curve 0–90° in 1° steps.
//!
//! `cargo bench --bench engine`. The DTMB 5415 and DTC meshes are read from
//! `../shared/data/` (checking data, not part of the project) and skipped when absent.

use intact::geometry::primitives::wigley;
use intact::geometry::Mesh;
use intact::hydrostatics::gz::{gz_curve, GzOptions, Loading};
use intact::hydrostatics::model::HullModel;
use nalgebra::Point3;

fn main() {
    divan::main();
}

fn heels() -> Vec<f64> {
    (0..=90).map(|h| h as f64).collect()
}

fn curve(hull: &HullModel, loading: &Loading) -> f64 {
    let opts = GzOptions {
        heels_deg: heels(),
        free_trim: true,
        max_step_deg: 2.0,
        deck_points: vec![],
        openings: vec![],
        water: Default::default(),
    };
    gz_curve(hull, loading, &opts).unwrap().curve.max_gz_m
}

fn wigley_case(nx: usize, nz: usize) -> (HullModel, Loading, usize) {
    let mesh: Mesh = wigley(100.0, 10.0, 6.25, 10.0, nx, nz);
    let n = mesh.triangle_count();
    let hull = HullModel::new(&mesh, 100.0, 10.0, 10.0);
    let loading = Loading {
        displacement_t: 1.025 * 4.0 / 9.0 * 100.0 * 10.0 * 6.25,
        water_density_t_m3: 1.025,
        gravity: Point3::new(50.0, 0.0, 4.0),
    };
    (hull, loading, n)
}

/// Wigley hulls of increasing resolution: the cost should grow linearly with triangles.
#[divan::bench(args = [(25, 8), (50, 16), (100, 32), (200, 64)])]
fn gz_wigley(bencher: divan::Bencher, (nx, nz): (usize, usize)) {
    let (hull, loading, n) = wigley_case(nx, nz);
    eprintln!("wigley {nx}x{nz}: {n} triangles");
    bencher.bench(|| curve(&hull, &loading));
}
