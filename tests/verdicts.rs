//! Verdicts that cannot pass silently, on the samples: the weather criterion's outside-range
//! policy (one policy, one simulated roll-back angle for `assess`, `weather-sim` and the
//! report), the simulation's findings as verdicts of their own beside the rule's, and every
//! value of `weather-sim` that can be absent with an explicit status, never `NaN`.

mod common;

use common::{
    dtmb_ship_with, intact, json, non_finite_word, root, ship, stderr, stdout, temp_dir,
    DTMB_NO_BILGE_KEELS, DTMB_WINDAGE_ASSUMED,
};
use intact::assessment::weather_sim::{weather_sim, WeatherSimOptions};
use intact::assessment::{assess_ship, ShipModel};
use intact::rules::{load_rule_set, OutsideRangePolicy, SimulatedRollBack, Verdict};
use intact::ship::load_ship;
use serde_json::Value;
use std::path::Path;

/// Paths (`a.b[].c`) of every JSON null.
fn nulls(v: &Value, path: &str, out: &mut Vec<String>) {
    match v {
        Value::Null => out.push(path.to_string()),
        Value::Object(m) => m
            .iter()
            .for_each(|(k, x)| nulls(x, &format!("{path}.{k}"), out)),
        Value::Array(a) => a.iter().for_each(|x| nulls(x, &format!("{path}[]"), out)),
        _ => {}
    }
}

#[test]
fn the_simulated_policy_takes_the_roll_back_angle_weather_sim_reports() {
    // S175 at KG 10.0 m: GM ≈ 0.54 m, T = 2CB/√GM ≈ 25 s ≥ 20 s, outside the tables.
    let mut s175 = load_ship(&ship("s175")).unwrap();
    s175.conditions[0].kg_m = 10.0;
    let mut rules = load_rule_set(&root().join("rules/default.toml")).unwrap();
    rules.set_outside_range(OutsideRangePolicy::Simulated);
    let a = assess_ship(&s175, &rules, &[]).unwrap();
    let c = &a.conditions[0];
    let w = c.criteria.iter().find(|x| x.kind == "weather").unwrap();
    let d = w.details.weather().unwrap();
    assert_eq!(d.phi1_source, Some("simulated"), "{d:?}");
    let phi1 = d.phi1_deg.unwrap();
    let Some(SimulatedRollBack::Computed { phi1_deg, .. }) = &c.simulated_rollback else {
        panic!("{:?}", c.simulated_rollback)
    };
    assert_eq!(*phi1_deg, phi1);
    let opt = WeatherSimOptions {
        realisations: 1,
        duration_s: 300.0,
        seed: 1,
    };
    let o = weather_sim(
        &ShipModel::new(&s175).case_named("design").unwrap(),
        &rules,
        &opt,
    )
    .unwrap();
    let b = o.summary.beam_sea.as_ref().unwrap();
    // One computation: the number the rule used is the one weather-sim shows.
    assert_eq!(b.rollback_deg, Some(phi1));
    assert_eq!(o.classical_verdict, w.verdict);
    assert_eq!(o.classical_outside_range, w.outside_range);
    // 0.7 × the refined peak is at least 0.7 × every steady amplitude computed.
    let listed = b
        .response
        .iter()
        .filter_map(|p| p.amplitude_deg)
        .fold(0.0, f64::max);
    assert!(phi1 >= 0.7 * listed - 1e-9, "{phi1} vs 0.7 × {listed}");
    // The scenarios start from the Code's φ1 whatever the policy.
    assert_eq!(o.classical.phi1_deg, d.phi1_tables_deg);

    rules.set_outside_range(OutsideRangePolicy::Fail);
    let a = assess_ship(&s175, &rules, &[]).unwrap();
    let w = a.conditions[0]
        .criteria
        .iter()
        .find(|x| x.kind == "weather")
        .unwrap();
    assert!(matches!(
        w.verdict,
        Verdict::NeedsAlternativeAssessment { .. }
    ));
    assert!(!a.pass && a.conditions[0].simulated_rollback.is_none());
}

#[test]
fn policy_from_the_rule_file_and_its_override_are_stated_everywhere() {
    let dir = temp_dir("verdicts-policy");
    let rules = dir.join("tables.toml");
    let inc = |f: &str| root().join("rules").join(f).display().to_string();
    let weather = std::fs::read_to_string(inc("is2008-weather.toml"))
        .unwrap()
        .replace("outside_range = \"fail\"", "outside_range = \"tables\"");
    std::fs::write(dir.join("weather-tables.toml"), weather).unwrap();
    std::fs::write(
        &rules,
        format!(
            "name = \"IS Code, tables outside their range\"\ninstrument = \"test\"\ninclude = [{:?}, \"weather-tables.toml\"]\n",
            inc("is2008-general.toml")
        ),
    )
    .unwrap();
    let box_ship = ship("box-barge");
    let (b, r) = (box_ship.to_str().unwrap(), rules.to_str().unwrap());
    // Rule file: tables → the box (B/d = 4) passes, and every criterion says which policy.
    let o = intact(&["assess", b, "--rules", r, "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["outside_range"]["policy"], "tables");
    assert_eq!(v["outside_range"]["set_by"], "rule_file");
    for c in v["conditions"].as_array().unwrap() {
        for cr in c["criteria"].as_array().unwrap() {
            let st = cr["outside_range"]["status"].as_str().unwrap();
            if cr["kind"] == "weather" {
                assert_eq!(st, "applied");
                assert_eq!(cr["outside_range"]["policy"], "tables");
                assert!(cr["outside_range"]["statement"]
                    .as_str()
                    .unwrap()
                    .contains("end rows"));
            } else {
                assert_eq!(st, "not_applicable");
            }
        }
    }
    let t = intact(&["assess", b, "--rules", r]);
    assert!(stdout(&t).contains("outside-range policy `tables`, set by the rule file"));
    // Command line overrides the rule file.
    let o = intact(&["assess", b, "--rules", r, "--outside-range", "fail"]);
    assert_eq!(o.status.code(), Some(1));
    let text = stdout(&o);
    assert!(text.contains("✗ NOT ASSESSED") && text.contains("set on the command line"));
    // kg-limit: every row says which policy set it, in JSON and text.
    let o = intact(&["kg-limit", b, "--rules", r, "--drafts", "4:6:2", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    for row in v["limits"].as_array().unwrap() {
        assert_eq!(row["outside_range"]["policy"], "tables");
        assert_eq!(row["outside_range"]["set_by"], "rule_file");
        assert!(row["status"].is_string());
    }
    let o = intact(&[
        "kg-limit",
        b,
        "--drafts",
        "4:6:2",
        "--outside-range",
        "simulated",
    ]);
    assert!(stdout(&o).contains("outside-range policy `simulated`, set on the command line"));
}

#[test]
fn the_report_states_dynamic_findings_beside_a_passing_rule_verdict() {
    // The box barge with the clamped tables passes the rule set, while the simulated weather
    // criterion capsizes in regular beam seas with an assumed damping ratio.
    let dir = temp_dir("verdicts-report");
    let out = dir.join("box.html");
    let o = intact(&[
        "report",
        ship("box-barge").to_str().unwrap(),
        "--outside-range",
        "tables",
        "--no-kg-limit",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "the rule verdict stays the rule's"
    );
    let text = stdout(&o);
    assert!(text.contains("overall: ✓ PASS"), "{text}");
    assert!(
        text.contains("dynamic findings (simulated weather criterion): ✗"),
        "{text}"
    );
    assert!(text.contains("✗ CRITICAL") && text.contains("~ ASSUMED INPUT"));
    assert!(non_finite_word(&text).is_none(), "{text}");
    let html = std::fs::read_to_string(&out).unwrap();
    let cover = &html[..html.find("</section>").unwrap()];
    assert!(cover.contains("id=\"overall\"") && cover.contains("✓ PASS"));
    let dynamic = &cover[cover
        .find("id=\"dynamic-overall\"")
        .expect("dynamic verdict")..];
    assert!(dynamic.contains("Simulated weather criterion") && dynamic.contains("critical"));
    let findings = &cover[cover.find("id=\"dynamic-findings\"").unwrap()..];
    assert!(findings.contains("capsized") && findings.contains("✗ CRITICAL"));
    assert!(findings.contains("roll damping: ASSUMED"));
    assert!(cover.contains("outside-range policy `tables`, set on the command line"));
    assert!(non_finite_word(&html.replace("infinite", "")).is_none());
}

/// `weather-sim` text and JSON of one ship: no `NaN`, and every null says why.
fn check_weather_sim(ship_file: &Path) -> Value {
    let s = ship_file.to_str().unwrap();
    let args = [
        "weather-sim",
        s,
        "--condition",
        "design",
        "--realisations",
        "4",
        "--duration",
        "900",
    ];
    let t = intact(&args);
    assert_eq!(t.status.code(), Some(0), "{s}: {}", stderr(&t));
    let text = stdout(&t);
    assert!(non_finite_word(&text).is_none(), "{s}: {text}");
    assert!(text.contains("dynamic findings:"), "{text}");
    let mut a = args.to_vec();
    a.push("--json");
    let v = json(&intact(&a));
    let mut ns = Vec::new();
    nulls(&v, "", &mut ns);
    for n in &ns {
        assert!(
            [
                ".classical.simulated_rollback",
                ".classical.phif_deg",
                ".classical.phic_deg",
                ".gust.capsize_time_s",
                ".sway_roll.capsize_time_s",
                ".beam_sea.response[].amplitude_deg",
            ]
            .contains(&n.as_str()),
            "{s}: unexplained null at {n}"
        );
    }
    // Each of those nulls has one meaning, stated beside it (`phif_deg`: no openings).
    if v["classical"]["phic_deg"].is_null() {
        assert_eq!(v["classical"]["phic_status"], "beyond_the_curve");
    }
    for g in ["gust", "sway_roll"] {
        let end = v[g]["end"]["status"].as_str().unwrap();
        assert_eq!(
            v[g]["capsize_time_s"].is_null(),
            end != "capsized",
            "{s} {g}"
        );
        assert_eq!(
            v[g]["classical_max_heel_deg"].is_null(),
            v[g]["classical_status"]["status"] == "not_computed"
        );
    }
    for p in v["beam_sea"]["response"].as_array().unwrap() {
        let st = p["status"]["status"].as_str().unwrap();
        assert_eq!(
            p["amplitude_deg"].is_null(),
            st == "capsized" || st == "left_gz_curve",
            "{s}: {p}"
        );
        if st == "capsized" || st == "left_gz_curve" {
            assert!(p["status"]["time_s"].as_f64().unwrap() > 0.0);
        }
    }
    let runs = v["irregular"]["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 4);
    let capsized = runs.iter().filter(|r| r["status"] == "capsized").count();
    assert_eq!(
        capsized as u64,
        v["irregular"]["capsizes"].as_u64().unwrap()
    );
    // Findings are typed: a severity, a kind and their numbers.
    for f in v["findings"].as_array().unwrap() {
        assert!(["critical", "warning", "assumed_input"].contains(&f["severity"].as_str().unwrap()));
        assert!(f["finding"].is_string() && f["message"].is_string(), "{f}");
    }
    let kinds: Vec<&str> = v["findings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["finding"].as_str().unwrap())
        .collect();
    assert_eq!(
        kinds.contains(&"damping_assumed"),
        v["damping"]["assumed"] == true,
        "{s}: {kinds:?}"
    );
    let beam_stops = v["beam_sea"]["response"]
        .as_array()
        .unwrap()
        .iter()
        .any(|p| p["amplitude_deg"].is_null());
    assert_eq!(kinds.contains(&"beam_sea_capsize"), beam_stops, "{s}");
    v
}

#[test]
fn weather_sim_never_prints_nan_and_says_why_a_value_is_absent() {
    let s175 = check_weather_sim(&ship("s175"));
    assert_eq!(s175["damping"]["source"], "simplified_ikeda");
    assert_eq!(s175["damping"]["assumed"], false);
    // The box (Cb = Cm = 1, outside the Ikeda box) capsizes at resonance with ζ = 0.05.
    let bx = check_weather_sim(&ship("box-barge"));
    assert_eq!(bx["damping"]["assumed"], true);
    assert!(bx["findings"]
        .as_array()
        .unwrap()
        .iter()
        .any(|f| f["finding"] == "beam_sea_capsize" && f["severity"] == "critical"));
    assert_eq!(
        bx["beam_sea"]["simulated_rollback"]["status"],
        "unavailable"
    );
    check_weather_sim(&ship("wigley"));
    let Some(f) = dtmb_ship_with("verdicts", 7.55, DTMB_NO_BILGE_KEELS, DTMB_WINDAGE_ASSUMED)
    else {
        return;
    };
    check_weather_sim(&f);
}
