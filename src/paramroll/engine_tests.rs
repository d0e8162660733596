//! Tests of the regulation on the hydrostatics engine and the roll models: Level 1 on a hull in
//! waves whose GM has a closed form, and the time-domain onset against the Floquet analysis of
//! the Mathieu equation.

use super::level1::{level1_direct_wave, level1_waterplane, HullForm, Level1Condition};
use super::mathieu::{floquet, MathieuPoint};
use super::rules::ParamRollRules;
use crate::dynamics::in_waves::onset::{onset_map, GzWaveTable, OnsetSettings, RollParameters};
use crate::dynamics::waves::Heading;
use crate::geometry::primitives::box_mesh;
use crate::hydrostatics::gz::Loading;
use crate::hydrostatics::in_waves::HullInWaves;
use crate::hydrostatics::model::HullModel;
use crate::hydrostatics::water::LongitudinalWave;
use nalgebra::Point3;
use std::f64::consts::PI;

const L: f64 = 100.0;
const B: f64 = 20.0;
const D: f64 = 10.0;
const T: f64 = 5.0;
const KG: f64 = 6.0;

fn box_loading() -> Loading {
    Loading {
        displacement_t: 1.025 * L * B * T,
        water_density_t_m3: 1.025,
        gravity: Point3::new(0.5 * L, 0.0, KG),
        deck_immersion_allowed: false,
    }
}

fn level1_condition(gm: f64) -> Level1Condition {
    Level1Condition {
        hull: HullForm {
            length_m: L,
            breadth_m: B,
            midship_coefficient: 1.0,
            bilge_keel_area_m2: 0.0,
            sharp_bilge: false,
        },
        depth_m: D,
        draft_m: T,
        full_load_draft_m: T,
        trim_m: 0.0,
        gm_m: gm,
    }
}

/// Wall-sided box: I_T = B³L/12 at every draft, so method (a) gives ΔGM1 = 0 exactly, and
/// in a wave λ = L only KB changes. Small-angle balance (columns T + θx + ζ, ∫ζ = 0,
/// ∫x(θx + ζ) = 0) gives KB = T/2 + [∫ζ² − (∫xζ)²/∫x²]/(2LT)
///    = T/2 + a²·(1/2 − (3/π²)·sin²(k·x_c))/(2T), x_c the crest from amidships,
/// so GM − GM_calm = a²/(4T) with the crest or the trough amidships (no trim: exact), and
/// the half range over crest positions is (3/π²)·a²/(4T).
#[test]
fn wall_sided_box_only_kb_changes_in_a_wave() {
    let hull = HullModel::new(&box_mesh(L, B, D, 100, 4, 4), L, B, D);
    let s = HullInWaves::new(&hull, box_loading()).unwrap();
    let calm = s.calm_gm();
    let gm0 = T / 2.0 + B * B / (12.0 * T) - KG;
    assert!((calm.gm_m - gm0).abs() < 1e-9);

    let rules = ParamRollRules::builtin().unwrap();
    let a_res = level1_waterplane(&level1_condition(calm.gm_m), &rules.level1, &s).unwrap();
    assert_eq!(a_res.delta_gm_m, 0.0);

    let h = rules.level1.wave_steepness * L;
    let a = 0.5 * h;
    let k = 2.0 * PI / L;
    for (crest, expect) in [(0.5 * L, a * a / (4.0 * T)), (L, a * a / (4.0 * T))] {
        let g = s.gm(&LongitudinalWave::new(L, h, crest).unwrap()).unwrap();
        assert!(
            (g.gm_m - calm.gm_m - expect).abs() < 2e-4,
            "crest {crest}: ΔGM {} vs {expect}",
            g.gm_m - calm.gm_m
        );
        assert!((g.bm_m - calm.bm_m).abs() < 1e-9, "BM is unchanged");
    }
    for i in 0..10 {
        let xc = 0.1 * L * i as f64;
        let g = s
            .gm(&LongitudinalWave::new(L, h, 0.5 * L + xc).unwrap())
            .unwrap();
        let expect = a * a * (0.5 - 3.0 / (PI * PI) * (k * xc).sin().powi(2)) / (2.0 * T);
        assert!(
            (g.gm_m - calm.gm_m - expect).abs() < 1.5e-3,
            "crest +{xc}: {} vs {expect}",
            g.gm_m - calm.gm_m
        );
    }
    let b_res = level1_direct_wave(&level1_condition(calm.gm_m), &rules.level1, &s).unwrap();
    let half = 3.0 / (PI * PI) * a * a / (4.0 * T);
    assert!(
        (b_res.delta_gm_m - half).abs() < 0.15 * half,
        "{} vs {half}",
        b_res.delta_gm_m
    );
    assert!(b_res.ratio < 0.01, "tiny compared with GM");
}

/// GZ = GM(1 + h cos 2π·phase)·φ, the Mathieu form.
fn mathieu_table(gm: f64, h: f64, lam: f64, crests: usize) -> GzWaveTable {
    let heels: Vec<f64> = (0..=18).map(|i| 5.0 * i as f64).collect();
    let gz = (0..crests)
        .map(|k| {
            let c = 1.0 + h * (2.0 * PI * k as f64 / crests as f64).cos();
            heels.iter().map(|d| gm * c * d.to_radians()).collect()
        })
        .collect();
    GzWaveTable::new(lam, 4.0, heels, gz).unwrap()
}

/// Onset (|φ| from 0.5° past 5° within 300 encounter periods) happens exactly where the
/// Floquet analysis says the upright state is unstable; points within 1 % of a unit
/// multiplier are skipped (growth too slow to decide in a finite run).
#[test]
fn onset_agrees_with_floquet_stability() {
    let (gm, h, zeta, lam) = (1.5, 0.3, 0.03, 200.0);
    let t_phi = 2.0 * PI / 0.25;
    let wphi = 2.0 * PI / t_phi;
    let table = mathieu_table(gm, h, lam, 72);
    let ship = RollParameters {
        gm_m: gm,
        roll_period_s: t_phi,
        alpha_per_s: zeta * wphi,
        gamma_s: 0.0,
    };
    let speeds: Vec<f64> = (0..12).map(|i| 0.5 * i as f64).collect();
    let map = onset_map(
        &[table],
        &ship,
        &speeds,
        Heading::Following,
        &OnsetSettings::default(),
    )
    .unwrap();
    let (mut n_unstable, mut n_stable) = (0, 0);
    for run in &map.cells[0] {
        let fq = floquet(
            &MathieuPoint {
                zeta,
                frequency_ratio: run.omega_e / wphi,
                h,
            },
            400,
        )
        .unwrap();
        if (fq.spectral_radius - 1.0).abs() < 0.01 {
            continue;
        }
        assert_eq!(
            run.onset_encounter_periods.is_some(),
            fq.unstable,
            "ratio {}: {run:?}",
            run.omega_e / wphi
        );
        if fq.unstable {
            n_unstable += 1;
            // linear growth: ln(5/0.5)/ln ρ periods, within the transient's slack
            let want = (10f64).ln() / fq.spectral_radius.ln();
            let got = run.onset_encounter_periods.unwrap();
            assert!((got - want).abs() < 0.3 * want + 3.0, "{got} vs {want}");
        } else {
            n_stable += 1;
            assert!(run.steady_amplitude_deg.unwrap() < 0.5);
        }
    }
    eprintln!("{n_unstable} unstable, {n_stable} stable points checked");
    assert!(n_unstable >= 2 && n_stable >= 2, "{n_unstable} {n_stable}");
}
