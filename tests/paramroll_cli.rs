//! `intact paramroll` and `intact gz-wave` end to end on the sample ships.

mod common;

use common::{
    dtmb_ship_with, intact, json, num, paramroll_json, sample_copy, ship, DTMB_BILGE_KEELS_ASSUMED,
};
use serde_json::Value;

/// S175 (flared containership) at its design condition: every contract key is present, the
/// GM in the wave is larger with the trough amidships than with the crest amidships (flare
/// gains waterplane breadth at the ends when the crests are there), and the numbers are
/// plausible.
#[test]
fn s175_screening_runs_and_is_plausible() {
    let (code, v, _) = paramroll_json(&ship("s175"));
    let l1 = &v["level1"];
    for k in ["delta_gm_m", "gm_m", "ratio", "r_pr"] {
        num(l1, k);
    }
    assert!(l1["method"].is_string() && l1["vulnerable"].is_boolean());
    let l2 = &v["level2"];
    for k in ["c1", "c2", "r_pr0", "r_pr1"] {
        num(l2, k);
    }
    // The typed verdict: with Ikeda damping (inside its box) both checks are assessed, and
    // the exit code follows the condition's verdict.
    let verdict = &v["verdict"];
    assert_eq!(verdict["damping"]["source"], "simplified_ikeda");
    assert_eq!(verdict["damping"]["assumed"], false);
    for c in ["c1", "c2"] {
        let st = verdict["level2"][c]["verdict"]["status"].as_str().unwrap();
        assert!(st == "vulnerable" || st == "not_vulnerable", "{c}: {st}");
    }
    let overall = verdict["overall"]["status"].as_str().unwrap();
    assert_eq!(
        code == 0,
        overall == "not_vulnerable",
        "exit {code}, {overall}"
    );
    assert_eq!(l2["c1_cases"].as_array().unwrap().len(), 16);
    assert_eq!(l2["c2_cases"].as_array().unwrap().len(), 7);
    assert!(c2_contributions_sum_to_each_case(l2) > 0);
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

/// Level 2 C2 = Σ Wᵢ·Cᵢ (MSC.1/Circ.1627): per C2 case the sea states kept in the JSON are
/// exactly those with Wᵢ·Cᵢ > 0 (Cᵢ = 1, roll beyond the 25° limit or unbounded), largest
/// first, and their Wᵢ·Cᵢ sum to the case's C2 to 1e-12 relative; the mean over the cases is
/// the headline C2. Returns how many sea states were kept over all cases.
fn c2_contributions_sum_to_each_case(l2: &Value) -> usize {
    let cases = l2["c2_cases"].as_array().unwrap();
    let mut kept = 0;
    let mut mean = 0.0;
    for case in cases {
        let c2 = num(case, "c2");
        let seas = case["sea_states"].as_array().unwrap();
        assert_eq!(
            seas.len() as f64,
            num(case, "exceeding_sea_states"),
            "{case}"
        );
        let mut sum = 0.0;
        let mut last = f64::INFINITY;
        for s in seas {
            let wc = num(s, "weighted_c");
            assert_eq!(num(s, "c"), 1.0, "{s}");
            assert_eq!(wc, num(s, "weight"), "{s}");
            assert!(wc > 0.0 && wc <= last, "not largest first: {s}");
            assert!(s["max_roll_deg"].as_f64().is_none_or(|a| a > 25.0), "{s}");
            last = wc;
            sum += wc;
        }
        if c2 == 0.0 {
            assert!(seas.is_empty(), "{case}");
        } else {
            assert!(((sum - c2) / c2).abs() <= 1e-12, "Σ Wᵢ·Cᵢ {sum} vs C2 {c2}");
        }
        kept += seas.len();
        mean += c2 / cases.len() as f64;
    }
    let c2 = num(l2, "c2");
    assert!(
        (mean - c2).abs() <= 1e-12 * c2.abs().max(1e-300),
        "{mean} vs {c2}"
    );
    kept
}

/// Wall-sided box barge: method (a) gives ΔGM1 = 0 exactly; it has no service speed, so
/// Level 2 and the time domain are reported as not evaluated, with a reason.
#[test]
fn box_barge_method_a_is_zero_and_missing_speed_is_reported() {
    let (code, v, _) = paramroll_json(&ship("box-barge"));
    assert_eq!(code, 0);
    assert_eq!(num(&v["level1"]["waterplane_inertia"], "delta_gm_m"), 0.0);
    assert_eq!(num(&v["level1"], "r_pr"), 1.87, "sharp bilge");
    assert_eq!(v["level2"]["evaluated"], Value::Bool(false));
    assert!(v["level2"]["reason"]
        .as_str()
        .unwrap()
        .contains("service speed"));
    assert_eq!(v["time_domain"]["evaluated"], Value::Bool(false));
    // Level 2 is not assessed (no speed), never "not vulnerable"; the condition passes by
    // Level 1, which decides it.
    let verdict = &v["verdict"];
    assert_eq!(verdict["level2"]["verdict"]["status"], "not_assessed");
    for c in ["c1", "c2"] {
        assert_eq!(verdict["level2"][c]["verdict"]["status"], "not_assessed");
        assert!(verdict["level2"][c]["value"].is_null());
    }
    assert_eq!(verdict["level1"]["status"], "not_vulnerable");
    assert_eq!(verdict["overall"]["status"], "not_vulnerable");
    assert_eq!(verdict["decided_by"], "level1");
    // Cb = Cm = 1 is outside the Ikeda box: the damping is assumed and says so.
    assert_eq!(verdict["damping"]["assumed"], true);
    assert!(verdict["damping"]["text"]
        .as_str()
        .unwrap()
        .starts_with("ASSUMED"));
}

/// The box with a service speed and a given ζ: Level 2 runs (the derived Cm = A_M/(B·T) of a
/// box is 1 up to round-off, which must not be refused as bad input). A wall-sided box keeps
/// its GM in waves to second order, so C1 = C2 = 0 (a derived check): not vulnerable.
#[test]
fn box_barge_with_speed_and_damping_is_assessed_not_vulnerable() {
    let path = sample_copy("box-barge", "pr-box-speed", |t| {
        t.replace(
            "sharp_bilge = true",
            "sharp_bilge = true\nservice_speed_kn = 12.0",
        )
        .replace("kg = 6.0", "kg = 6.0\nroll_damping_ratio = 0.04")
    });
    let (code, v, _) = paramroll_json(&path);
    assert_eq!(code, 0);
    let l2 = &v["verdict"]["level2"];
    assert_eq!(
        (num(&l2["c1"], "value"), num(&l2["c2"], "value")),
        (0.0, 0.0)
    );
    assert_eq!(l2["verdict"]["status"], "not_vulnerable");
    assert_eq!(v["verdict"]["damping"]["source"], "condition_ratio");
}

/// [`paramroll_json`] of the DTMB 5415 with bilge keels ASSUMED 2 × 34 m × 0.6 m, KG `kg_m`
/// and the design condition's `extra` lines; `None` without the shared data.
fn dtmb_paramroll(tag: &str, kg_m: f64, extra: &str) -> Option<(i32, Value, String)> {
    dtmb_ship_with(tag, kg_m, DTMB_BILGE_KEELS_ASSUMED, extra).map(|p| paramroll_json(&p))
}

/// DTMB 5415 at its published KG: Cm = 0.81 lies outside the simplified Ikeda box, so the
/// damping is ASSUMED — labelled so, C2 computed with it only for information (not
/// assessed) — and the service speed of the ship file is used (the time domain runs).
/// Level 1 passes, so the condition is not vulnerable (exit 0), decided by Level 1.
#[test]
fn dtmb_assumed_damping_never_gives_a_c2_verdict() {
    let Some((code, v, text)) = dtmb_paramroll("pr-design", 7.55, "") else {
        return;
    };
    let verdict = &v["verdict"];
    assert_eq!(verdict["damping"]["source"], "assumed");
    assert_eq!(verdict["damping"]["assumed"], true);
    assert!(verdict["damping"]["reason"]
        .as_str()
        .unwrap()
        .contains("Cm"));
    let c2 = &verdict["level2"]["c2"];
    assert_eq!(c2["verdict"]["status"], "not_assessed", "{c2}");
    assert!(c2["value"].is_number());
    assert!(c2_contributions_sum_to_each_case(&v["level2"]) > 0);
    assert_eq!(v["time_domain"]["evaluated"], true, "{}", v["time_domain"]);
    assert_eq!(v["time_domain"]["damping_assumed"], true);
    assert_eq!(verdict["level1"]["status"], "not_vulnerable");
    assert_eq!((code, &verdict["decided_by"]), (0, &Value::from("level1")));
    assert!(!text.contains("needs the service speed"), "{text}");
    assert!(
        text.contains("NOT ASSESSED") && text.contains("Roll damping: ASSUMED"),
        "{text}"
    );
}

/// DTMB 5415 with KG 9.2 m (GM ≈ 0.3 m): Level 1 and C1 find it vulnerable and C2 rests on an
/// assumed damping, so Level 2 is not assessed and the exit code is 1. With a measured ζ(φ)
/// table in the ship file C2 is assessed; more damping than the assumed ζ = 0.05 cannot
/// raise C2 (the averaging-method amplitude falls as damping grows).
#[test]
fn dtmb_not_assessed_exits_1_and_measured_damping_decides_c2() {
    let Some((code, v, text)) = dtmb_paramroll("pr-high-kg", 9.2, "") else {
        return;
    };
    let verdict = &v["verdict"];
    assert_eq!(verdict["level1"]["status"], "vulnerable");
    assert_eq!(verdict["level2"]["c1"]["verdict"]["status"], "vulnerable");
    assert_eq!(verdict["level2"]["verdict"]["status"], "not_assessed");
    assert_eq!(verdict["overall"]["status"], "not_assessed");
    assert_eq!(code, 1);
    assert!(text.contains("Verdict: NOT ASSESSED"), "{text}");
    let c2_assumed = num(&verdict["level2"]["c2"], "value");

    let table =
        "[condition.damping]\nzeta_table = [[5.0, 0.07], [25.0, 0.10]]\nsource = \"test table\"";
    let (code, v, _) = dtmb_paramroll("pr-measured", 9.2, table).unwrap();
    let verdict = &v["verdict"];
    assert_eq!(verdict["damping"]["source"], "measured");
    assert_eq!(verdict["damping"]["assumed"], false);
    let c2 = &verdict["level2"]["c2"];
    let status = c2["verdict"]["status"].as_str().unwrap();
    assert!(status == "vulnerable" || status == "not_vulnerable", "{c2}");
    let c2_measured = num(c2, "value");
    c2_contributions_sum_to_each_case(&v["level2"]);
    assert!(c2_measured <= c2_assumed, "{c2_measured} vs {c2_assumed}");
    assert_eq!(
        status == "not_vulnerable",
        c2_measured <= num(c2, "threshold")
    );
    assert_eq!(code == 0, verdict["overall"]["status"] == "not_vulnerable");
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
    // The wave cut clips every triangle, the calm integrals sum over a hierarchy: equal to
    // round-off.
    let (wave, calm) = (num(&v["in_wave"], "gm_m"), num(&v["calm"], "gm_m"));
    assert!((wave - calm).abs() <= 1e-12 * calm.abs(), "{wave} {calm}");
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
