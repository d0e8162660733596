//! Benchmarks of the tanks: building and tabulating 30 S175 tanks, settling their liquid,
//! and the S175 GZ curve with them in `free_surface = "fsm"` and `"shift"` against the same
//! curve without tanks.
//!
//! `cargo bench --bench tanks --profile dev` (the test build's opt-level-2 tree).

use std::path::Path;

fn main() {
    divan::main();
}

/// 30 box tanks of the S175: the double bottom and the wing tanks above it, port and
/// starboard, in 10 m lengths from x = 30 m to 130 m (15 pairs), each cut from the hull.
fn s175_thirty_tanks() -> Vec<intact::geometry::Mesh> {
    use intact::geometry::{clip_to_box, AxisBox};
    let ship = intact::ship::load_ship(Path::new("ships/s175/ship.toml")).unwrap();
    let mut out = Vec::new();
    for k in 0..5 {
        let x = [30.0 + 20.0 * k as f64, 50.0 + 20.0 * k as f64];
        for (y, z) in [
            ([0.5, 14.0], [0.0, 1.6]),
            ([-14.0, -0.5], [0.0, 1.6]),
            ([10.5, 14.0], [1.6, 8.0]),
            ([-14.0, -10.5], [1.6, 8.0]),
            ([10.5, 14.0], [8.0, 15.4]),
            ([-14.0, -10.5], [8.0, 15.4]),
        ] {
            let b = AxisBox {
                min: [x[0], y[0], z[0]],
                max: [x[1], y[1], z[1]],
            };
            out.push(clip_to_box(&ship.hull.mesh, &b).unwrap());
        }
    }
    out
}

/// Building the 30 tanks of [`s175_thirty_tanks`]: six half-space cuts of the hull each, and
/// the mesh checks.
#[divan::bench(sample_count = 10)]
fn tanks_s175_30_build(bencher: divan::Bencher) {
    use intact::geometry::validate::{validate, ValidationHints};
    bencher.bench(|| {
        s175_thirty_tanks()
            .iter()
            .map(|m| validate(m, &ValidationHints::default()).unwrap().volume_m3)
            .sum::<f64>()
    });
}

/// Sounding tables of the 30 tanks (each from 0 to its top, about 20–40 rows), in parallel as
/// `intact tanks` does.
#[divan::bench(sample_count = 20)]
fn tanks_s175_30_sounding_tables(bencher: divan::Bencher) {
    use intact::hydrostatics::tanks::{default_soundings, sounding_table, Attitude, TankModel};
    use rayon::prelude::*;
    let models: Vec<TankModel> = s175_thirty_tanks()
        .iter()
        .enumerate()
        .map(|(i, m)| TankModel::new(&format!("T{i}"), m, 0.98, 1.025))
        .collect();
    let rows: usize = models
        .iter()
        .map(|t| default_soundings(t.height_m(&Attitude::even_keel())).len())
        .sum();
    eprintln!("30 S175 tanks: {rows} sounding rows");
    bencher.bench(|| {
        models
            .par_iter()
            .map(|t| {
                let s = default_soundings(t.height_m(&Attitude::even_keel()));
                sounding_table(t, 0.0, 175.0, &s).unwrap().rows.len()
            })
            .sum::<usize>()
    });
}

/// The liquid of the 30 tanks, half full, settled at each heel of a GZ curve 0–90° in 1°
/// steps (91 × 30 level solves): the work `free_surface = "shift"` adds per trim iterate.
#[divan::bench(sample_count = 10)]
fn tanks_s175_30_shift_91_heels(bencher: divan::Bencher) {
    use intact::hydrostatics::tanks::{Attitude, TankModel};
    let models: Vec<TankModel> = s175_thirty_tanks()
        .iter()
        .enumerate()
        .map(|(i, m)| TankModel::new(&format!("T{i}"), m, 0.98, 1.025))
        .collect();
    bencher.bench(|| {
        let mut s = 0.0;
        for h in 0..=90 {
            let att = Attitude {
                heel_rad: f64::from(h).to_radians(),
                trim_rad: 0.0,
            };
            for t in &models {
                s += t
                    .liquid_of_volume(&att, 0.5 * t.capacity_m3(), 1.025)
                    .unwrap()
                    .centroid_m
                    .unwrap()[1];
            }
        }
        s
    });
}

/// The S175 loading sample's hull with the 30 tanks of [`s175_thirty_tanks`] as `[[tank]]`
/// boxes, each half full, in one condition (`free_surface` as given; `"none"`: the tanks
/// empty, the condition being the lightship and the cargo): written to a temporary folder and
/// loaded as any ship file.
fn s175_thirty_tank_condition(free_surface: &str) -> intact::ship::Ship {
    let root = std::env::current_dir().unwrap();
    let text = std::fs::read_to_string("ships/s175/loading.toml").unwrap();
    let head = &text[..text.find("[[tank]]").unwrap()];
    let mut s = head.replace(
        "offsets = \"offsets.csv\"",
        &format!(
            "offsets = {:?}",
            root.join("ships/s175/offsets.csv").display().to_string()
        ),
    );
    let mut fills = Vec::new();
    for k in 0..5 {
        let x = [30.0 + 20.0 * k as f64, 50.0 + 20.0 * k as f64];
        for (j, (y, z)) in [
            ([0.5, 14.0], [0.0, 1.6]),
            ([-14.0, -0.5], [0.0, 1.6]),
            ([10.5, 14.0], [1.6, 8.0]),
            ([-14.0, -10.5], [1.6, 8.0]),
            ([10.5, 14.0], [8.0, 15.4]),
            ([-14.0, -10.5], [8.0, 15.4]),
        ]
        .iter()
        .enumerate()
        {
            let name = format!("T{k}{j}");
            s += &format!(
                "[[tank]]\nname = \"{name}\"\nbox = {{ x = {x:?}, y = {y:?}, z = {z:?} }}\n\
                 permeability = 0.98\ndensity = 1.025\n"
            );
            fills.push(format!("{{ name = \"{name}\", fill = 0.5 }}"));
        }
    }
    if free_surface == "none" {
        fills.clear();
    }
    let free_surface = if free_surface == "none" {
        "fsm"
    } else {
        free_surface
    };
    s += &format!(
        "[[condition]]\nname = \"thirty\"\nitems = [{{ name = \"cargo\", mass_t = 9000.0, lcg = \
         85.0, vcg = 7.0 }}]\ntanks = [{}]\nfree_surface = \"{free_surface}\"\n",
        fills.join(", ")
    );
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("ship.toml");
    std::fs::write(&p, s).unwrap();
    intact::hydrostatics::tanks::load_ship(&p).unwrap()
}

/// The condition's GZ curve 0–90° in 1° steps, resolved once.
fn condition_curve(ship: &intact::ship::Ship) -> impl Fn() -> f64 + '_ {
    use intact::hydrostatics::condition::{condition_gz, hull_model, resolve};
    let hull = hull_model(ship);
    let cond = ship.condition("thirty").unwrap();
    let rc = resolve(ship, &hull, cond).unwrap();
    let slack = rc.liquids.as_ref().map_or(0, |l| l.len());
    eprintln!("{slack} tanks move with the heel");
    let heels: Vec<f64> = (0..=90).map(f64::from).collect();
    move || {
        condition_gz(&hull, cond, &rc, &heels, true)
            .unwrap()
            .0
            .curve
            .max_gz_m
    }
}

/// The GZ curve 0–90° of the S175 lightship and cargo, its 30 tanks empty: the curve without
/// tanks.
#[divan::bench(sample_count = 20)]
fn gz_s175_no_tanks(bencher: divan::Bencher) {
    let ship = s175_thirty_tank_condition("none");
    bencher.bench(condition_curve(&ship));
}

/// The GZ curve 0–90° of the S175 with 30 half-full tanks, their free-surface moments in KG
/// (`free_surface = "fsm"`): the curve without moving liquid.
#[divan::bench(sample_count = 20)]
fn gz_s175_30_tanks_fsm(bencher: divan::Bencher) {
    let ship = s175_thirty_tank_condition("fsm");
    bencher.bench(condition_curve(&ship));
}

/// The same curve with the liquid of the 30 tanks settled at every heel and trim
/// (`free_surface = "shift"`).
#[divan::bench(sample_count = 20)]
fn gz_s175_30_tanks_shift(bencher: divan::Bencher) {
    let ship = s175_thirty_tank_condition("shift");
    bencher.bench(condition_curve(&ship));
}
