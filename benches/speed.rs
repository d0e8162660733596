//! Benchmarks of the stages above the engine (the speed goals of the README's speed table).
//!
//! `cargo bench --bench speed --profile dev` (reuses the test build's opt-level-2 tree).
//! `kg_limit_s175_13_drafts`: the limiting-KG curve of the S175 at 13 drafts (7–10 m) to 1 mm.
//! `irregular_roll_one_hour`: one realisation of one hour of 1-DOF roll in irregular beam seas
//! (ITTC Hs 6 m, T1 10 s, 150 components) with a gusty wind (200 components), dt 0.05 s; the
//! synthesis alone (`irregular_synthesis_one_hour`: wave slope and gust speed at the 144 001
//! half-step samples) is timed beside it.

use intact::assessment::kg_limit::kg_limits;
use intact::dynamics::damping::Damping;
use intact::dynamics::restoring::Restoring;
use intact::dynamics::roll::RollModel;
use intact::dynamics::scenarios::{irregular_beam_sea, GustSpec, IrregularInput};
use intact::dynamics::waves::irregular::IrregularSea;
use intact::dynamics::waves::spectrum::WaveSpectrum;
use intact::dynamics::wind::Gust;
use intact::rules::load_rule_set;
use intact::ship::load_ship;
use std::path::Path;

fn main() {
    divan::main();
}

#[divan::bench(sample_count = 5)]
fn kg_limit_s175_13_drafts(bencher: divan::Bencher) {
    let ship = load_ship(Path::new("ships/s175/ship.toml")).unwrap();
    let rules = load_rule_set(Path::new("rules/default.toml")).unwrap();
    let drafts: Vec<f64> = (0..13).map(|i| 7.0 + 0.25 * i as f64).collect();
    let model = intact::assessment::ShipModel::new(&ship);
    let base = model.case(&ship.conditions[0]).unwrap();
    bencher.bench(|| {
        kg_limits(&model, &rules, &drafts, 0.0, &base)
            .unwrap()
            .limits
            .len()
    });
}

/// A 10 000 t ship, GM 1.5 m, T 12 s, GZ = GM sin φ (1 − (φ/70°)²), linear-quadratic damping.
fn roll_model() -> RollModel {
    let gm = 1.5;
    let r = Restoring::from_closure(
        move |x| gm * x.sin() * (1.0 - (x / 70f64.to_radians()).powi(2)),
        -80.0,
        80.0,
        gm,
    )
    .unwrap();
    let damping = Damping::LinearQuadratic {
        b1: 2.0e7,
        b2: 1.0e8,
    };
    RollModel::from_natural_period(10_000.0, 12.0, r, damping).unwrap()
}

const SEA: WaveSpectrum = WaveSpectrum::Ittc {
    hs_m: 6.0,
    t1_s: 10.0,
};

#[divan::bench(sample_count = 20)]
fn irregular_roll_one_hour(bencher: divan::Bencher) {
    let m = roll_model();
    let input = IrregularInput {
        spectrum: SEA,
        r: 0.8,
        n_components: 150,
        dt_s: 0.05,
        ramp_s: 50.0,
    };
    let gust = GustSpec {
        mean_wind_m_s: 26.0,
        mean_moment_nm: m.weight_n() * 0.05,
        n_components: 200,
    };
    bencher.bench(|| {
        irregular_beam_sea(&m, &input, Some(&gust), 1, 3600.0, 11, 50.0)
            .unwrap()
            .max_heel_deg[0]
    });
}

#[divan::bench(sample_count = 20)]
fn irregular_synthesis_one_hour(bencher: divan::Bencher) {
    let n = 2 * 72_000 + 1;
    bencher.bench(|| {
        let sea = IrregularSea::new(SEA, 150, 11, 0).unwrap();
        let gust = Gust::new(26.0, 200, 11, 1 << 63).unwrap();
        sea.sample_slope(0.025, n)[n - 1] + gust.sample_speed(0.025, n)[n - 1]
    });
}
