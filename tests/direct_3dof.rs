//! The direct 3-DOF heave–roll–pitch simulation on the S175 sample ship.

mod common;

use common::{intact, num, roll3dof_json, ship};
use intact::assessment::stages::direct_input;
use intact::assessment::ShipModel;
use intact::dynamics::in_waves::direct::{DirectCase, DirectSetup};
use intact::dynamics::in_waves::onset::OnsetSettings;
use intact::dynamics::waves::Heading;
use intact::hydrostatics::froude_krylov::FkPressure;
use intact::hydrostatics::wave::LongitudinalWave;
use intact::ship::load_ship;
use intact::G_M_S2;
use intact::KNOT_M_S;
use std::f64::consts::PI;

fn s175() -> intact::ship::Ship {
    load_ship(&ship("s175")).unwrap()
}

/// A following wave λ = L, H = 0.0167·L overtaking the ship so slowly (encounter period
/// 2400 s) that heave and pitch follow it quasi-statically: the instantaneous GM of the 3-DOF
/// model, −∂Q_φ/∂φ/(mg) from the pressure integration at its own heave and pitch, must follow
/// the quasi-static balanced GM in the wave (KB + BM − KG from the Newton balance, another
/// code path) as the crest runs from amidships to the trough amidships.
#[test]
fn very_low_encounter_frequency_reproduces_the_quasi_static_gm_variation() {
    low_frequency_gm(FkPressure::Hydrostatic);
}

/// The same with the Smith effect: the quasi-static GM is then the slope of the balanced GZ.
#[test]
fn very_low_encounter_frequency_reproduces_the_quasi_static_gm_with_the_smith_effect() {
    low_frequency_gm(FkPressure::Linear);
}

fn low_frequency_gm(pressure: FkPressure) {
    let ship = s175();
    let l = ship.particulars.lpp_m;
    let (lam, h, te) = (l, 0.0167 * l, 2400.0);
    let c = (G_M_S2 * lam / (2.0 * PI)).sqrt();
    let case = DirectCase {
        speed_kn: (c - lam / te) / KNOT_M_S,
        heading: Heading::Following,
        wave_length_m: lam,
        wave_height_m: h,
        pressure,
        onset: OnsetSettings::default(),
        strips: 40,
    };
    let resolved = ShipModel::new(&ship).case_named("design").unwrap();
    let su = DirectSetup::new(&direct_input(&resolved), &case).unwrap();
    assert!((su.omega_e_rad_s - 2.0 * PI / te).abs() < 1e-9);
    let model = su.model();
    let hw = su.in_waves().unwrap();
    let y0 = model.state_at(&su.start);
    let dt = 0.5;
    let mut worst: f64 = 0.0;
    let (mut gmin, mut gmax) = (f64::MAX, f64::MIN);
    let mut samples = 0;
    model
        .run(y0, dt, (0.5 * te / dt) as usize, |t, y| {
            let i = (t / dt).round() as usize;
            if i % 240 == 0 {
                let crest = su.wave.crest_at_start_from_ap_m + su.wave.crest_velocity_m_s * t;
                let qs = hw
                    .gm(&LongitudinalWave::new(lam, h, crest).unwrap())
                    .unwrap()
                    .gm_m;
                let dynamic = model.upright_gm_m(y, t, 1e-3);
                println!("t {t:7.1} s crest {crest:8.2} m: GM 3-DOF {dynamic:.4} m, quasi-static {qs:.4} m");
                worst = worst.max((dynamic - qs).abs());
                gmin = gmin.min(qs);
                gmax = gmax.max(qs);
                samples += 1;
            }
            true
        })
        .unwrap();
    assert!(samples >= 6);
    assert!(gmax - gmin > 0.3, "the wave must vary GM: {gmin}..{gmax}");
    assert!(
        worst < 0.02 * (gmax - gmin),
        "largest difference {worst} m over a GM range {gmin}..{gmax} m"
    );
}

/// `roll3dof` at one speed: both models reported on the same case, with plausible heave and
/// pitch for λ = L head seas (wave amplitude 2.625 m, slope 5.4°) and strip-theory added mass
/// of the order of the ship's mass.
#[test]
fn roll3dof_reports_both_models_on_one_case() {
    let v = roll3dof_json(&ship("s175"), "40");
    let three = &v["three_dof"];
    let one = &v["one_dof"];
    assert_eq!(num(three, "triangles"), 1328.0);
    for r in [three, one] {
        assert!(num(r, "max_roll_deg") >= 0.5);
        assert!(num(r, "gm_mean_m") > 0.5 && num(r, "gm_half_range_m") > 0.1);
    }
    let heave = num(three, "heave_amplitude_m");
    let pitch = num(three, "pitch_amplitude_deg");
    assert!(heave > 0.5 && heave < 2.625 * 1.5, "heave {heave}");
    assert!(pitch > 1.0 && pitch < 5.4 * 1.5, "pitch {pitch}");
    let a33 = v["radiation"]["added_mass"][0][0].as_f64().unwrap();
    let m = num(&v["mass"], "mass_kg");
    assert!(a33 > 0.3 * m && a33 < 2.0 * m, "A33/m = {}", a33 / m);
    let (h3, h1) = (&v["history_3dof"], &v["history_1dof"]);
    assert_eq!(
        h3["time_s"].as_array().unwrap().len(),
        h1["time_s"].as_array().unwrap().len()
    );
}

/// A sweep runs in parallel and prints the same bytes every time.
#[test]
fn roll3dof_sweep_is_reproducible() {
    let s = ship("s175");
    let run = || {
        intact(&[
            "roll3dof",
            s.to_str().unwrap(),
            "--condition",
            "design",
            "--speed",
            "4:6:2",
            "--heading",
            "following",
            "--wave-height",
            "3",
            "--periods",
            "20",
        ])
    };
    let (a, b) = (run(), run());
    assert_eq!(
        a.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&a.stderr)
    );
    assert_eq!(a.stdout, b.stdout);
    let text = String::from_utf8_lossy(&a.stdout);
    assert!(
        text.contains("3-DOF amplitude")
            && text.contains("roll damping: simplified Ikeda")
            && text.lines().count() == 5,
        "{text}"
    );
}

#[test]
fn roll3dof_bad_input_is_exit_2() {
    let s = ship("s175");
    let s = s.to_str().unwrap();
    for (args, needle) in [
        (vec!["--speed", "8", "--periods", "5"], "--periods"),
        (vec!["--speed", "-1:4:1"], "--speed"),
        (vec!["--speed", "8", "--wave-height", "-2"], "--wave-height"),
        (vec!["--speed", "8", "--condition", "nope"], "nope"),
    ] {
        let mut all = vec!["roll3dof", s, "--heading", "head"];
        if !args.contains(&"--condition") {
            all.extend(["--condition", "design"]);
        }
        if !args.contains(&"--wave-height") {
            all.extend(["--wave-height", "3"]);
        }
        all.extend(args.iter().copied());
        let o = intact(&all);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{all:?}: {err}");
        assert!(err.contains(needle), "{all:?}: {err}");
        assert!(
            o.stdout.is_empty(),
            "{all:?} printed {}",
            String::from_utf8_lossy(&o.stdout)
        );
    }
}
