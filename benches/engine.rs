//! Benchmarks of the hydrostatic engine and the assessment.
//!
//! `cargo bench --bench engine`. One free-trim GZ curve 0–90° in 1° steps on: Wigley hulls of
//! growing resolution (the growth with triangles), the S175 sample, and the DTMB 5415 and DTC meshes,
//! which are read from the shared data folder (`INTACT_SHARED_DATA`, else `../shared/data`;
//! checking data, not part of the project) and skipped when absent. Also `assess` (default IS Code set) on the S175;
//! the limiting-KG curve is in `benches/speed.rs`.

use intact::assessment::assess_ship;
use intact::geometry::primitives::wigley;
use intact::geometry::stl::read_stl;
use intact::geometry::Mesh;
use intact::hydrostatics::gz::{gz_curve, GzOptions, Loading};
use intact::hydrostatics::model::HullModel;
use intact::hydrostatics::pose::FloatingPosition;
use intact::rules::load_rule_set;
use intact::ship::load_ship;
use nalgebra::Point3;
use std::path::Path;

fn main() {
    divan::main();
}

/// A file of the shared reference data: `INTACT_SHARED_DATA`, else `../shared/data`.
fn shared(rel: &str) -> std::path::PathBuf {
    std::env::var_os("INTACT_SHARED_DATA")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| "../shared/data".into())
        .join(rel)
}

fn curve(hull: &HullModel, loading: &Loading) -> f64 {
    let opts = GzOptions {
        heels_deg: (0..=90).map(f64::from).collect(),
        free_trim: true,
        max_step_deg: 2.0,
        deck_points: vec![],
        openings: vec![],
        water: Default::default(),
    };
    gz_curve(hull, loading, &opts).unwrap().curve.max_gz_m
}

/// Loading that floats `mesh` at `draft` even keel (LCG = LCB there) with the given KG.
fn case(
    mesh: &Mesh,
    lpp: f64,
    breadth: f64,
    depth: f64,
    draft: f64,
    kg: f64,
    rho: f64,
) -> (HullModel, Loading) {
    let hull = HullModel::new(mesh, lpp, breadth, depth);
    let pos = FloatingPosition::upright(draft);
    let i = hull.prepared.integrate(&pos);
    let b = pos.placement(hull.reference()).to_body(&i.centroid());
    let loading = Loading {
        displacement_t: rho * i.volume_m3,
        water_density_t_m3: rho,
        gravity: Point3::new(b.x, 0.0, kg),
        deck_immersion_allowed: false,
    };
    (hull, loading)
}

/// Wigley hulls of increasing resolution (about 1 k, 5 k, 13 k, 21 k, 85 k and 117 k
/// triangles): with the hierarchy the cost grows with the waterline, not the triangle count.
#[divan::bench(args = [(25, 8), (50, 16), (80, 24), (100, 32), (200, 64), (250, 72)])]
fn gz_wigley(bencher: divan::Bencher, (nx, nz): (usize, usize)) {
    let mesh = wigley(100.0, 10.0, 6.25, 10.0, nx, nz);
    eprintln!("wigley {nx}x{nz}: {} triangles", mesh.triangle_count());
    let (hull, loading) = case(&mesh, 100.0, 10.0, 10.0, 6.25, 4.0, 1.025);
    bencher.bench(|| curve(&hull, &loading));
}

#[divan::bench]
fn gz_s175(bencher: divan::Bencher) {
    let ship = load_ship(Path::new("ships/s175/ship.toml")).unwrap();
    eprintln!("s175: {} triangles", ship.hull.mesh.triangle_count());
    let (hull, loading) = case(&ship.hull.mesh, 175.0, 25.4, 15.4, 9.5, 9.55, 1.025);
    bencher.bench(|| curve(&hull, &loading));
}

#[divan::bench]
fn gz_dtmb5415(bencher: divan::Bencher) {
    let p = shared("dtmb5415/dtmb5415.stl");
    if !p.exists() {
        eprintln!("skipped: {} not found", p.display());
        return;
    }
    let mesh = read_stl(&p).unwrap();
    eprintln!("dtmb5415: {} triangles", mesh.triangle_count());
    // Full scale: Lpp 142 m, B 19.06 m, design draft 6.15 m; KG assumed 7.5 m.
    let (hull, loading) = case(&mesh, 142.0, 19.06, 12.47, 6.15, 7.5, 1.025);
    bencher.bench(|| curve(&hull, &loading));
}

#[divan::bench]
fn gz_dtc(bencher: divan::Bencher) {
    let p = shared("dtc/DTC-scaled.stl.gz");
    if !p.exists() {
        eprintln!("skipped: {} not found", p.display());
        return;
    }
    let mesh = read_stl(&p).unwrap();
    eprintln!("dtc: {} triangles", mesh.triangle_count());
    // Model scale 1:59.407: Lpp 355/59.407 m, B 51/59.407 m, draft 14.5/59.407 m, fresh water.
    let s = 59.407;
    let (hull, loading) = case(&mesh, 355.0 / s, 51.0 / s, 0.572, 14.5 / s, 19.0 / s, 1.0);
    bencher.bench(|| curve(&hull, &loading));
}

#[divan::bench(sample_count = 20)]
fn assess_s175(bencher: divan::Bencher) {
    let ship = load_ship(Path::new("ships/s175/ship.toml")).unwrap();
    let rules = load_rule_set(Path::new("rules/default.toml")).unwrap();
    bencher.bench(|| assess_ship(&ship, &rules, &[]).unwrap().pass);
}

/// The 3-DOF heave–roll–pitch model on a Wigley hull of 5 394 triangles in a head wave
/// λ = L, H = 2 m: 1 000 RK4 steps of 0.1 s (100 s of ship time, 4 000 pressure integrations
/// over the instantaneous wetted mesh). Real-time factor = 100 s / the measured time.
#[divan::bench(sample_count = 5)]
fn direct_3dof_wigley_5k_100s(bencher: divan::Bencher) {
    use intact::dynamics::heave_roll_pitch::{
        HeaveRollPitch, MassProperties, Radiation, TravellingWave,
    };
    use intact::dynamics::roll_setup::RollDamping;
    use intact::hydrostatics::froude_krylov::FkPressure;
    use intact::hydrostatics::gz::upright_equilibrium;
    let mesh = wigley(100.0, 10.0, 6.25, 10.0, 50, 16);
    eprintln!("wigley 50x16: {} triangles", mesh.triangle_count());
    let (hull, loading) = case(&mesh, 100.0, 10.0, 10.0, 6.25, 4.0, 1.025);
    let m = 1000.0 * loading.displacement_t;
    let g = loading.gravity;
    let model = HeaveRollPitch {
        hull: &hull.prepared,
        mass: MassProperties {
            mass_kg: m,
            gravity_m: [g.x, g.y, g.z],
            roll_inertia_kg_m2: m * 4.0f64.powi(2),
            pitch_inertia_kg_m2: m * 25.0f64.powi(2),
            yaw_inertia_kg_m2: m * 25.0f64.powi(2),
        },
        radiation: Radiation {
            added_mass: [[m, 0.0], [0.0, m * 625.0]],
            damping: [[0.1 * m, 0.0], [0.0, 0.1 * m * 625.0]],
        },
        roll_damping: RollDamping {
            alpha_per_s: 0.02,
            gamma_s: 0.0,
        },
        rho_kg_m3: 1025.0,
        wave: Some(TravellingWave {
            length_m: 100.0,
            height_m: 2.0,
            crest_at_start_from_ap_m: 50.0,
            crest_velocity_m_s: -15.0,
            pressure: FkPressure::Hydrostatic,
        }),
    };
    let mut y0 = model.state_at(&upright_equilibrium(&hull, &loading).unwrap().position);
    y0[1] = 0.05;
    bencher.bench(|| model.run(y0, 0.1, 1000, |_, _| true).unwrap()[1]);
}
