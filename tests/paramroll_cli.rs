//! `intact paramroll` and `intact gz-wave` end to end on the sample ships (issue 5).

mod common;

use common::{intact, json, num, ship};
use serde_json::Value;

/// S175 (flared containership) at its design condition: every contract key is present, the
/// GM in the wave is larger with the trough amidships than with the crest amidships (flare
/// gains waterplane breadth at the ends when the crests are there), and the numbers are
/// plausible.
#[test]
fn s175_screening_runs_and_is_plausible() {
    let s175 = ship("s175");
    let o = intact(&[
        "paramroll",
        s175.to_str().unwrap(),
        "--condition",
        "design",
        "--json",
    ]);
    let code = o.status.code().unwrap();
    assert!(
        code == 0 || code == 1,
        "exit {code}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v = json(&o);
    let l1 = &v["level1"];
    for k in ["delta_gm_m", "gm_m", "ratio", "r_pr"] {
        num(l1, k);
    }
    assert!(l1["method"].is_string() && l1["vulnerable"].is_boolean());
    let l2 = &v["level2"];
    for k in ["c1", "c2", "r_pr0", "r_pr1"] {
        num(l2, k);
    }
    assert!(l2["vulnerable"].is_boolean());
    assert_eq!(l2["c1_cases"].as_array().unwrap().len(), 16);
    assert_eq!(l2["c2_cases"].as_array().unwrap().len(), 7);
    let td = &v["time_domain"];
    for k in ["speed_kn", "wave_height_m", "roll_amplitude_deg"] {
        num(td, k);
    }
    assert!(td["heading"].is_string() && td.get("onset_periods").is_some());

    // Physics direction of the flared hull: trough amidships (crest at L/2 + λ/2 = 175 m)
    // gives a larger GM than the crest amidships (87.5 m).
    let crests = v["gm_vs_crest"].as_array().unwrap();
    assert_eq!(crests.len(), 10);
    let gm_at = |x: f64| {
        crests
            .iter()
            .find(|c| (num(c, "crest_from_ap_m") - x).abs() < 1e-6)
            .map(|c| num(c, "gm_m"))
            .unwrap()
    };
    let (crest, trough) = (gm_at(87.5), gm_at(175.0));
    assert!(trough > crest + 0.2, "trough {trough} vs crest {crest}");
    let gm = num(l1, "gm_m");
    let direct = &l1["direct_wave"];
    let ratio_b = num(direct, "ratio");
    assert!(
        (0.1..0.5).contains(&ratio_b),
        "ΔGM1/GM by the wave method {ratio_b}"
    );
    assert!((0.5..2.0).contains(&gm), "GM {gm}");
    // The output says the constants are this implementation's reading of the circular.
    let unconfirmed = v["unconfirmed"].as_array().unwrap();
    assert!(unconfirmed
        .iter()
        .any(|u| u.as_str().unwrap().contains("MSC.1/Circ.1627")));
    // Ince–Strutt: the principal region is near ω_e/ω_φ = 2 and operating points are there.
    let b = v["ince_strutt"]["boundary"].as_array().unwrap();
    let lowest = b
        .iter()
        .min_by(|p, q| p[1].as_f64().unwrap().total_cmp(&q[1].as_f64().unwrap()))
        .unwrap();
    assert!((lowest[0].as_f64().unwrap() - 2.0).abs() < 0.15, "{lowest}");
    assert_eq!(
        v["ince_strutt"]["operating_points"]
            .as_array()
            .unwrap()
            .len(),
        7
    );
}

/// Wall-sided box barge: method (a) gives ΔGM1 = 0 exactly; it has no service speed, so
/// Level 2 and the time domain are reported as not evaluated, with a reason.
#[test]
fn box_barge_method_a_is_zero_and_missing_speed_is_reported() {
    let b = ship("box-barge");
    let o = intact(&[
        "paramroll",
        b.to_str().unwrap(),
        "--condition",
        "design",
        "--json",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v = json(&o);
    assert_eq!(num(&v["level1"]["waterplane_inertia"], "delta_gm_m"), 0.0);
    assert_eq!(num(&v["level1"], "r_pr"), 1.87, "sharp bilge");
    assert_eq!(v["level2"]["evaluated"], Value::Bool(false));
    assert!(v["level2"]["reason"]
        .as_str()
        .unwrap()
        .contains("service speed"));
    assert_eq!(v["time_domain"]["evaluated"], Value::Bool(false));
}

#[test]
fn gz_wave_curve_and_sweep() {
    let s175 = ship("s175");
    let p = s175.to_str().unwrap();
    let o = intact(&[
        "gz-wave",
        p,
        "--condition",
        "design",
        "--wave-length",
        "175",
        "--wave-height",
        "2.9225",
        "--crests",
        "10",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0));
    let v = json(&o);
    assert_eq!(v["crests"].as_array().unwrap().len(), 10);
    assert!(num(&v, "gm_half_range_m") > 0.0);
    let o = intact(&[
        "gz-wave",
        p,
        "--condition",
        "design",
        "--wave-length",
        "175",
        "--wave-height",
        "2.9225",
        "--crest",
        "87.5",
        "--heels",
        "0:40:5",
        "--json",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v = json(&o);
    let gz = v["gz_m"].as_array().unwrap();
    assert_eq!(gz.len(), 9);
    assert!(gz[0].as_f64().unwrap().abs() < 1e-6);
    // Wave height 0 is calm water: GM equals the calm GM.
    let o = intact(&[
        "gz-wave",
        p,
        "--condition",
        "design",
        "--wave-length",
        "175",
        "--wave-height",
        "0",
        "--crest",
        "87.5",
        "--heels",
        "0:10:5",
        "--json",
    ]);
    let v = json(&o);
    assert_eq!(num(&v["in_wave"], "gm_m"), num(&v["calm"], "gm_m"));
}

#[test]
fn bad_input_exits_2() {
    let s175 = ship("s175");
    let p = s175.to_str().unwrap();
    for args in [
        vec![
            "gz-wave",
            p,
            "--condition",
            "design",
            "--wave-length",
            "-1",
            "--wave-height",
            "3",
            "--crest",
            "80",
        ],
        vec![
            "gz-wave",
            p,
            "--condition",
            "design",
            "--wave-length",
            "175",
            "--wave-height",
            "3",
        ],
        vec![
            "gz-wave",
            p,
            "--condition",
            "design",
            "--wave-length",
            "175",
            "--wave-height",
            "3",
            "--crests",
            "0",
        ],
        vec![
            "gz-wave",
            p,
            "--condition",
            "nope",
            "--wave-length",
            "175",
            "--wave-height",
            "3",
            "--crest",
            "80",
        ],
        vec!["paramroll", p, "--condition", "nope"],
        vec![
            "paramroll",
            p,
            "--condition",
            "design",
            "--rules",
            "/nonexistent/rules.toml",
        ],
    ] {
        let o = intact(&args);
        assert_eq!(
            o.status.code(),
            Some(2),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stdout)
        );
        assert!(!o.stderr.is_empty());
    }
}
