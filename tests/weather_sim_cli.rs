//! `intact weather-sim` and `intact damping fit` end to end, through the built binary.
//! Expectations come from the physics (energy balance on the engine's GZ curve, the record's
//! own zero crossings), never from earlier output of the simulator.

mod common;

use common::{exited, intact, paramroll_json, roll3dof_json, root, sample_copy};
use intact::hydrostatics::GzCurve;
use serde_json::Value;
use std::path::{Path, PathBuf};

/// A copy of a sample ship file for the test `test`, with `roll_damping_ratio` added to every
/// condition when given.
fn ship_copy(sample: &str, damping: Option<f64>, test: &str) -> PathBuf {
    let tag = format!(
        "wsim-{test}-{sample}-{}",
        damping.map_or("default".into(), |z| z.to_string())
    );
    sample_copy(sample, &tag, |text| match damping {
        Some(z) => text.replace(
            "[[condition]]\n",
            &format!("[[condition]]\nroll_damping_ratio = {z}\n"),
        ),
        None => text,
    })
}

fn sim_json(ship: &Path, extra: &[&str]) -> Value {
    let mut args = vec![
        "weather-sim",
        ship.to_str().unwrap(),
        "--condition",
        "design",
        "--json",
        "--realisations",
        "2",
        "--duration",
        "300",
    ];
    args.extend_from_slice(extra);
    common::json(&exited(intact(&args), 0))
}

fn f(v: &Value, path: &[&str]) -> f64 {
    let mut x = v;
    for p in path {
        x = &x[*p];
    }
    x.as_f64()
        .unwrap_or_else(|| panic!("{path:?} is not a number: {x}"))
}

/// The classical energy balance on the engine's curve, solved here by bisection:
/// E(φ) = ∫_{φr}^{φ} GZ dφ − lw2 (φ − φr) returns to zero above the lw2 intercept.
fn energy_balance_angle(v: &Value) -> f64 {
    let m = &v["model"];
    let heel: Vec<f64> = serde_json::from_value(m["heel_deg"].clone()).unwrap();
    let gz: Vec<f64> = serde_json::from_value(m["gz_m"].clone()).unwrap();
    let curve = GzCurve::from_samples(
        heel,
        gz,
        f(m, &["gm_m"]),
        f(m, &["kg_fluid_m"]),
        f(m, &["displacement_t"]),
    )
    .unwrap();
    let phir = f(v, &["classical", "phi_rollback_deg"]);
    let lw2 = f(v, &["classical", "lw2_m"]);
    let e = |x: f64| curve.area_mrad(phir, x).unwrap() - lw2 * (x - phir).to_radians();
    // Scan upward for the first sign change of E after it went negative.
    let mut lo = phir + 0.01;
    assert!(
        e(lo) < 0.0,
        "the gust must heel the ship from the roll-back angle"
    );
    let mut hi = lo;
    while e(hi) < 0.0 {
        lo = hi;
        hi += 0.05;
        assert!(hi < 89.0, "no energy balance within the curve");
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if e(mid) < 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn undamped_gust_equals_the_energy_balance_and_damping_lowers_it() {
    for sample in ["box-barge", "s175"] {
        let undamped = sim_json(&ship_copy(sample, Some(0.0), "gust"), &[]);
        let reference = energy_balance_angle(&undamped);
        let max0 = f(&undamped, &["gust", "max_heel_deg"]);
        eprintln!("{sample}: energy balance {reference:.4}°, undamped simulation {max0:.4}°");
        assert!(
            (max0 - reference).abs() < 0.05,
            "{sample}: {max0} vs {reference}"
        );
        assert!(
            (f(&undamped, &["gust", "classical_max_heel_deg"]) - reference).abs() < 0.01,
            "{sample}: the reported classical angle is the energy balance"
        );
        assert_eq!(undamped["model"]["damping"]["source"], "condition_ratio");
        assert!(
            undamped["beam_sea"].is_null(),
            "no steady resonance undamped"
        );

        let damped = sim_json(&ship_copy(sample, None, "gust"), &[]);
        let max1 = f(&damped, &["gust", "max_heel_deg"]);
        let sway = f(&damped, &["sway_roll", "max_heel_deg"]);
        eprintln!("{sample}: damped {max1:.3}°, sway–roll {sway:.3}°");
        assert!(
            max1 < reference - 0.5,
            "{sample}: damping must lower the heel"
        );
        assert_eq!(
            damped["gust"]["pass"],
            Value::Bool(max1 < f(&damped, &["gust", "phi2_deg"]))
        );
        // The force model keeps the rule's steady couple: F (z_w − 0.65 T) = Δ g lw2.
        let d = &damped["details"];
        let couple = f(d, &["sway_force_n"])
            * (f(d, &["windage_centroid_above_keel_m"]) - f(d, &["reaction_height_m"]));
        let rule = f(&damped, &["model", "displacement_t"])
            * 1000.0
            * 9.81
            * f(&damped, &["classical", "lw2_m"]);
        assert!((couple / rule - 1.0).abs() < 1e-9);
        assert!(
            (f(d, &["reaction_height_m"]) / f(&damped, &["model", "draft_m"]) - 0.65).abs() < 1e-12
        );
        if sample == "s175" {
            // Windage centroid high above G: at the gust's onset most of the wind force
            // accelerates the ship sideways at G instead of meeting the water's reaction
            // low on the hull, so the heeling moment builds up and the first swing is smaller.
            assert!(
                f(d, &["windage_centroid_above_keel_m"])
                    > f(&damped, &["model", "kg_fluid_m"]) + 3.0
            );
            assert!(sway < max1 - 0.05, "sway–roll {sway} vs 1-DOF {max1}");
            assert_eq!(damped["model"]["damping"]["source"], "simplified_ikeda");
            assert_eq!(damped["model"]["damping"]["assumed"], false);
        } else {
            // Cb = Cm = 1 lies outside the simplified Ikeda box: linear ζ = 0.05 ASSUMED, said
            // in the model, the summary's damping record and the warnings.
            assert_eq!(damped["model"]["damping"]["source"], "assumed");
            assert_eq!(damped["damping"]["assumed"], true);
            let w = damped["warnings"].to_string();
            assert!(
                w.contains("Cb") && w.contains("0.05") && w.contains("ASSUMED"),
                "{w}"
            );
        }
        for key in ["roll_amplitude_deg", "rollback_deg", "rule_rollback_deg"] {
            assert!(damped["beam_sea"][key].is_number(), "{key}");
        }
        assert!(damped["beam_sea"]["response"].as_array().unwrap().len() == 7);
        assert!(damped["comparison"].as_str().unwrap().contains("roll-back"));
    }
}

#[test]
fn irregular_results_repeat_for_a_seed_and_timeseries_is_written() {
    let dir = common::temp_dir("wsim-irr");
    let ship = root().join("ships/s175/ship.toml");
    let csv = dir.join("ts.csv");
    let extra = ["--seed", "7", "--timeseries", csv.to_str().unwrap()];
    let a = sim_json(&ship, &extra);
    let b = sim_json(&ship, &extra);
    let c = sim_json(&ship, &["--seed", "8"]);
    let irr = |v: &Value| v["irregular"]["max_heel_deg"].clone();
    assert_eq!(irr(&a).as_array().unwrap().len(), 2);
    // Bit-identical: the JSON text of the floats is the shortest round-trip representation.
    assert_eq!(irr(&a).to_string(), irr(&b).to_string());
    assert_ne!(irr(&a).to_string(), irr(&c).to_string());
    assert_eq!(a["irregular"]["seed"], 7);
    assert_eq!(f(&a, &["irregular", "duration_s"]), 300.0);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("time_s,gust_heel_deg,sway_roll_heel_deg")
    );
    let first: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(first[0], 0.0);
    assert!((first[1] - f(&a, &["classical", "phi_rollback_deg"])).abs() < 1e-5);
    assert!(text.lines().count() > 100);
}

/// Damped period of the raw record from its zero crossings (linear interpolation between
/// samples), counted after the release, without any of the fitting code.
fn record_period_s(csv: &Path) -> f64 {
    let text = std::fs::read_to_string(csv).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let (it, ip) = (
        head.iter().position(|h| *h == "time").unwrap(),
        head.iter().position(|h| *h == "phi").unwrap(),
    );
    let (mut t, mut p) = (Vec::new(), Vec::new());
    for l in lines {
        let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        t.push(v[it]);
        p.push(v[ip]);
    }
    let release = (0..p.len())
        .max_by(|&a, &b| p[a].abs().total_cmp(&p[b].abs()))
        .unwrap();
    let mean = p[release..].iter().sum::<f64>() / (p.len() - release) as f64;
    let mut crossings = Vec::new();
    for i in release..p.len() - 1 {
        let (a, b) = (p[i] - mean, p[i + 1] - mean);
        if a != 0.0 && a * b <= 0.0 {
            crossings.push(t[i] + (t[i + 1] - t[i]) * a / (a - b));
        }
        if crossings.len() == 21 {
            break;
        }
    }
    assert_eq!(crossings.len(), 21);
    // Noise could only add spurious crossings close together: refuse the record if so.
    let gaps: Vec<f64> = crossings.windows(2).map(|w| w[1] - w[0]).collect();
    let g_mean = gaps.iter().sum::<f64>() / gaps.len() as f64;
    assert!(
        gaps.iter().all(|g| (g / g_mean - 1.0).abs() < 0.2),
        "{gaps:?}"
    );
    (crossings[20] - crossings[0]) / 10.0
}

#[test]
fn damping_fit_gives_the_kvlcc2_record_period() {
    let csv = root().join("tests/data/kvlcc2/model_test_21337.csv");
    let o = exited(
        intact(&[
            "damping",
            "fit",
            csv.to_str().unwrap(),
            "--scale",
            "68",
            "--json",
        ]),
        0,
    );
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let model = record_period_s(&csv);
    let full = model * 68f64.sqrt();
    let fitted = f(&v, &["period_s"]);
    eprintln!(
        "KVLCC2: zero crossings {model:.4} s model = {full:.3} s full scale; fit {fitted:.3} s"
    );
    assert!((fitted / full - 1.0).abs() < 0.01);
    assert!((f(&v, &["period_model_s"]) / model - 1.0).abs() < 0.01);
    assert!(!v["bertin_n_vs_amplitude"].as_array().unwrap().is_empty());
    let t = intact(&["damping", "fit", csv.to_str().unwrap(), "--scale", "68"]);
    let text = String::from_utf8_lossy(&t.stdout);
    assert!(
        text.contains("full scale") && text.contains("N (1/deg)"),
        "{text}"
    );
}

/// A measured decay used everywhere: the `[damping]` table `damping fit` prints for the
/// KVLCC2 record, pasted into a ship file, is what `weather-sim`, `paramroll` and `roll3dof`
/// use, reported as measured. The dimensional b1, b2 of the roll model are the per-inertia
/// values times the model's inertia; paramroll's (α, γ) match ζ_eq(φ) = (b1/I)/(2ω) +
/// (4/(3π))(b2/I)φ at 10° and 25° (energy per cycle), computed here from the fit.
#[test]
fn the_fitted_damping_table_is_used_by_every_command() {
    let csv = root().join("tests/data/kvlcc2/model_test_21337.csv");
    let c = csv.to_str().unwrap();
    let t = intact(&["damping", "fit", c, "--scale", "68"]);
    assert_eq!(t.status.code(), Some(0));
    let text = String::from_utf8_lossy(&t.stdout).into_owned();
    let table = &text[text.find("\n[damping]\n").expect("a [damping] table") + 1..];
    let fit: Value =
        serde_json::from_slice(&intact(&["damping", "fit", c, "--scale", "68", "--json"]).stdout)
            .unwrap();
    let (b1i, b2i) = (
        f(&fit, &["b1_per_inertia_1_s"]),
        f(&fit, &["b2_per_inertia"]),
    );
    assert!(b1i > 0.0 && b2i > 0.0);
    let ship = ship_copy("s175", None, "measured");
    let mut s = std::fs::read_to_string(&ship).unwrap();
    s.push_str(table);
    std::fs::write(&ship, s).unwrap();

    let v = sim_json(&ship, &[]);
    let m = &v["model"];
    assert_eq!(m["damping"]["source"], "measured");
    assert_eq!(m["damping"]["measured"]["scope"], "ship");
    assert_eq!(m["damping"]["measured"]["form"], "linear_quadratic");
    assert_eq!(m["damping"]["assumed"], false);
    assert_eq!(v["damping"], m["damping"]);
    // The table carries 7 significant digits.
    let inertia = f(m, &["inertia_kgm2"]);
    assert!((f(m, &["b1_nms"]) / (b1i * inertia) - 1.0).abs() < 1e-6);
    assert!((f(m, &["b2_nms2"]) / (b2i * inertia) - 1.0).abs() < 1e-6);
    assert!(v["gust"]["damping"]
        .as_str()
        .unwrap()
        .starts_with("measured"));

    let (_, p, _) = paramroll_json(&ship);
    assert_eq!(p["verdict"]["damping"]["source"], "measured");
    let st = p["verdict"]["level2"]["c2"]["verdict"]["status"]
        .as_str()
        .unwrap();
    assert!(st == "vulnerable" || st == "not_vulnerable", "{st}");
    let w = 2.0 * std::f64::consts::PI / f(&p, &["level2", "roll_period_s"]);
    let zeta =
        |deg: f64| b1i / (2.0 * w) + 4.0 / (3.0 * std::f64::consts::PI) * b2i * deg.to_radians();
    let (p1, p2) = (10f64.to_radians(), 25f64.to_radians());
    let gamma = 2.0 * w * (zeta(25.0) - zeta(10.0)) / (0.75 * w * w * (p2 * p2 - p1 * p1));
    let alpha = w * zeta(10.0) - 0.375 * gamma * w * w * p1 * p1;
    for case in p["level2"]["c2_cases"].as_array().unwrap() {
        // Measured at zero speed: the same (α, γ) at every speed.
        assert!(
            (f(case, &["alpha_per_s"]) / alpha - 1.0).abs() < 1e-6,
            "{case}"
        );
        assert!((f(case, &["gamma_s"]) / gamma - 1.0).abs() < 1e-6, "{case}");
    }

    let r = roll3dof_json(&ship, "10");
    assert_eq!(r["damping_source"]["source"], "measured");
    assert!((f(&r, &["roll_damping", "alpha_per_s"]) / alpha - 1.0).abs() < 1e-6);
}

#[test]
fn bad_input_exits_2_with_a_clear_message() {
    let ship = root().join("ships/s175/ship.toml");
    let s = ship.to_str().unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["weather-sim", "no/such/ship.toml", "--condition", "design"],
            "no/such/ship.toml",
        ),
        (vec!["weather-sim", s, "--condition", "nope"], "nope"),
        (
            vec![
                "weather-sim",
                s,
                "--condition",
                "design",
                "--realisations",
                "-3",
            ],
            "--realisations",
        ),
        (
            vec!["weather-sim", s, "--condition", "design", "--duration", "0"],
            "--duration",
        ),
        (
            vec!["damping", "fit", "no/such/decay.csv"],
            "no/such/decay.csv",
        ),
        (vec!["damping", "fit", s, "--unit", "grad"], "--unit"),
    ];
    for (args, needle) in cases {
        let o = intact(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}
