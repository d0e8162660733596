use super::*;
use crate::geometry::primitives::box_mesh;
use crate::hydrostatics::gz::{upright_equilibrium, Loading};
use crate::hydrostatics::model::HullModel;
use std::f64::consts::PI;

const L: f64 = 100.0;
const B: f64 = 20.0;
const D: f64 = 12.0;
const T: f64 = 5.0;
const KG: f64 = 6.0;
const RHO: f64 = 1025.0;

fn box_hull() -> HullModel {
    HullModel::new(&box_mesh(L, B, D, 40, 8, 6), L, B, D)
}

fn model(hull: &HullModel, roll_inertia: f64) -> HeaveRollPitch<'_> {
    let mass = RHO * L * B * T;
    HeaveRollPitch {
        hull: &hull.prepared,
        mass: MassProperties {
            mass_kg: mass,
            gravity_m: [0.5 * L, 0.0, KG],
            roll_inertia_kg_m2: roll_inertia,
            pitch_inertia_kg_m2: mass * (0.25 * L).powi(2),
            yaw_inertia_kg_m2: mass * (0.25 * L).powi(2),
        },
        radiation: Radiation {
            added_mass: [[0.3 * mass, 0.0], [0.0, 0.3 * mass * (0.25 * L).powi(2)]],
            damping: [[0.0; 2]; 2],
        },
        roll_damping: RollDamping::default(),
        rho_kg_m3: RHO,
        wave: None,
    }
}

fn rest(hull: &HullModel, m: &HeaveRollPitch) -> State3 {
    let loading = Loading {
        displacement_t: RHO * L * B * T / 1000.0,
        water_density_t_m3: RHO / 1000.0,
        gravity: Point3::new(0.5 * L, 0.0, KG),
        deck_immersion_allowed: false,
    };
    m.state_at(&upright_equilibrium(hull, &loading).unwrap().position)
}

/// Period of the oscillation of coordinate `k` from the mean spacing of its upward crossings
/// of the rest value.
fn period_of(m: &HeaveRollPitch, y0: State3, k: usize, rest_value: f64, dt: f64) -> f64 {
    let mut prev = y0[k] - rest_value;
    let mut crossings = Vec::new();
    m.run(y0, dt, 4000, |t, y| {
        let v = y[k] - rest_value;
        if prev < 0.0 && v >= 0.0 {
            crossings.push(t - dt * v / (v - prev));
        }
        prev = v;
        crossings.len() < 6
    })
    .unwrap();
    assert!(crossings.len() >= 3, "too few crossings {crossings:?}");
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

/// In calm water the ship at its hydrostatic equilibrium stays there.
#[test]
fn calm_water_equilibrium_stays_at_rest() {
    let hull = box_hull();
    let m = model(&hull, 1e9);
    let y0 = rest(&hull, &m);
    let mut worst = [0.0f64; 3];
    m.run(y0, 0.1, 3000, |_, y| {
        for k in 0..3 {
            worst[k] = worst[k].max((y[k] - y0[k]).abs());
        }
        true
    })
    .unwrap();
    assert!(worst[0] < 1e-7, "heave drift {worst:?}");
    assert!(worst[1] < 1e-12 && worst[2] < 1e-9, "angles {worst:?}");
}

/// Small free oscillations of the undamped box have the periods of the linear restoring
/// [7.16]: C₃₃ = ρgA_W, C₄₄ = ρg∇·GM, C₅₅ = ρg∇·GM_L, with GM = T/2 + B²/(12T) − KG and
/// GM_L = T/2 + L²/(12T) − KG (the pressure integration knows none of these formulas).
#[test]
fn small_oscillations_have_the_linear_restoring_periods() {
    let hull = box_hull();
    let mass = RHO * L * B * T;
    let gm = 0.5 * T + B * B / (12.0 * T) - KG;
    let gml = 0.5 * T + L * L / (12.0 * T) - KG;
    let i44 = mass * (0.4 * B).powi(2);
    let m = model(&hull, i44);
    let y0 = rest(&hull, &m);
    let a = m.radiation.added_mass;
    let expect = [
        2.0 * PI * ((mass + a[0][0]) / (RHO * G_M_S2 * L * B)).sqrt(),
        2.0 * PI * (i44 / (mass * G_M_S2 * gm)).sqrt(),
        2.0 * PI * ((m.mass.pitch_inertia_kg_m2 + a[1][1]) / (mass * G_M_S2 * gml)).sqrt(),
    ];
    for (k, amp) in [
        (0usize, 0.01),
        (1, 0.2f64.to_radians()),
        (2, 0.01f64.to_radians()),
    ] {
        let mut y = y0;
        y[k] += amp;
        let p = period_of(&m, y, k, y0[k], expect[k] / 200.0);
        assert!(
            (p - expect[k]).abs() < 2e-3 * expect[k],
            "coordinate {k}: period {p} s vs {} s",
            expect[k]
        );
    }
}

/// Linear roll damping α gives the decay ratio of a damped oscillator: successive positive
/// peaks shrink by exp(−2π·ζ/√(1 − ζ²)), ζ = α/ω₀.
#[test]
fn roll_damping_gives_the_damped_oscillator_decay() {
    let hull = box_hull();
    let mass = RHO * L * B * T;
    let gm = 0.5 * T + B * B / (12.0 * T) - KG;
    let i44 = mass * (0.4 * B).powi(2);
    let w0 = (mass * G_M_S2 * gm / i44).sqrt();
    let zeta = 0.05;
    let mut m = model(&hull, i44);
    m.roll_damping.alpha_per_s = zeta * w0;
    let mut y = rest(&hull, &m);
    y[1] = 0.5f64.to_radians();
    let mut peaks = Vec::new();
    let mut last = (0.0, 0.0);
    m.run(y, 2.0 * PI / w0 / 200.0, 2000, |_, s| {
        if last.1 > 0.0 && s[4] <= 0.0 {
            peaks.push(s[1]);
        }
        last = (s[1], s[4]);
        true
    })
    .unwrap();
    let ratio = peaks[2] / peaks[1];
    let expect = (-2.0 * PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
    assert!((ratio - expect).abs() < 2e-3, "ratio {ratio} vs {expect}");
}

#[test]
fn bad_inputs_are_errors() {
    let hull = box_hull();
    let mut m = model(&hull, 1e9);
    m.mass.mass_kg = -1.0;
    let y0 = State3::zeros();
    assert!(matches!(
        m.run(y0, 0.1, 1, |_, _| true),
        Err(ThreeDofError::BadInput {
            name: "mass_kg",
            ..
        })
    ));
    let m = model(&hull, 1e9);
    assert!(m.run(y0, 0.0, 1, |_, _| true).is_err());
}
