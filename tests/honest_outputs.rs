//! No number that was not computed: the curve commands on every sample (and on the box made
//! to loll and to capsize) print no `NaN` or `inf`, in text or JSON, and every JSON `null`
//! of a curve value has a status beside it saying why. Every sample (and the DTMB 5415 with
//! its published particulars, when the shared data is present) passes the extents check.

mod common;

use common::{box_with_kg, dtmb_ship, intact, json, non_finite_word, ship, stderr, stdout};
use intact::ship::load_ship;
use serde_json::Value;
use std::path::PathBuf;

fn samples() -> Vec<PathBuf> {
    let mut v = vec![
        ship("s175"),
        ship("wigley"),
        ship("box-barge"),
        box_with_kg(9.5, "honest-loll"),
        box_with_kg(13.0, "honest-capsize"),
    ];
    v.extend(dtmb_ship("honest"));
    v
}

/// Each curve value that may be null has its status key, and the status explains a null.
fn check_statuses(v: &Value, what: &str) {
    for (value, status, found) in [
        ("angle_vanishing_deg", "angle_vanishing_status", "found"),
        ("deck_edge_immersion_deg", "deck_edge_immersion_status", ""),
        ("downflooding_deg", "downflooding_status", ""),
        ("angle_of_loll_deg", "loll_status", "loll"),
        ("max_gz_m", "max_gz_status", ""),
    ] {
        let s = v[status]
            .as_str()
            .unwrap_or_else(|| panic!("{what}: no {status}"));
        if v[value].is_null() {
            assert!(
                s != found && s != "found",
                "{what}: {value} null with status {s}"
            );
        } else if !found.is_empty() {
            assert_eq!(s, found, "{what}: {value} = {} with status {s}", v[value]);
        }
    }
}

#[test]
fn curve_commands_print_no_number_that_was_not_computed() {
    for path in samples() {
        let p = path.to_str().unwrap();
        let runs: Vec<Vec<&str>> = vec![
            vec!["gz", p, "--condition", "design"],
            vec!["gz", p, "--condition", "design", "--json"],
            vec!["gz", p, "--condition", "design", "--fixed-trim", "--json"],
            vec!["gz", p, "--condition", "design", "--heels", "-30:-5:5"],
            vec![
                "gz",
                p,
                "--condition",
                "design",
                "--heels",
                "-30:-5:5",
                "--json",
            ],
            vec!["hydrostatics", p, "--condition", "design", "--json"],
            vec!["assess", p],
            vec!["assess", p, "--json"],
        ];
        for args in runs {
            let o = intact(&args);
            let (out, err) = (stdout(&o), stderr(&o));
            assert!(
                o.status.code().is_some_and(|c| c == 0 || c == 1),
                "{args:?}: {err}"
            );
            for (stream, t) in [("stdout", &out), ("stderr", &err)] {
                if let Some(w) = non_finite_word(t) {
                    panic!("{args:?}: {stream} contains {w:?}:\n{t}");
                }
            }
            if args[0] == "gz" && args.contains(&"--json") {
                check_statuses(&json(&o), &format!("{args:?}"));
            }
            if args[0] == "assess" && args.contains(&"--json") {
                for c in json(&o)["conditions"].as_array().unwrap() {
                    check_statuses(&c["gz"], &format!("{args:?}"));
                }
            }
        }
    }
    // KN over each sample's range.
    for (path, range) in [
        (ship("s175"), "4000:44000:8000"),
        (ship("wigley"), "500:3000:500"),
        (ship("box-barge"), "1000:19000:3000"),
    ] {
        for json_flag in [false, true] {
            let mut args = vec!["kn", path.to_str().unwrap(), "--displacements", range];
            if json_flag {
                args.push("--json");
            }
            let o = intact(&args);
            assert!(o.status.success(), "{args:?}: {}", stderr(&o));
            let t = stdout(&o);
            assert!(non_finite_word(&t).is_none(), "{args:?}: {t}");
            assert!(
                t.contains("LCG = the even-keel LCB at each displacement"),
                "{args:?}: the LCG policy is stated: {t}"
            );
        }
    }
}

/// A curve on the negative side only has no maximum at positive heels: the value is null
/// in JSON with the status `no_positive_heels`, and a dash with the reason in text.
#[test]
fn a_curve_without_positive_heels_says_so() {
    let p = ship("box-barge");
    let args = [
        "gz",
        p.to_str().unwrap(),
        "--condition",
        "design",
        "--heels",
        "-30:-5:5",
    ];
    let v = json(&intact(&[&args[..], &["--json"]].concat()));
    assert!(v["max_gz_m"].is_null());
    assert_eq!(v["max_gz_status"], "no_positive_heels");
    assert_eq!(v["angle_vanishing_status"], "no_positive_heels");
    let t = stdout(&intact(&args));
    assert!(
        t.contains("not computed: the curve has no heel ≥ 0°"),
        "{t}"
    );
}

/// The samples and the DTMB 5415 with honest particulars pass the extents check (overall
/// length beyond Lpp, flare beyond B_WL, sheer above D and the sonar dome below the baseline
/// are within the documented tolerances).
#[test]
fn real_hulls_with_honest_particulars_pass_the_extents_check() {
    let mut v = vec![ship("s175"), ship("wigley"), ship("box-barge")];
    v.extend(dtmb_ship("extents"));
    for p in v {
        let s = load_ship(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        assert!(s.hull.report.extent_warning.is_none());
    }
}
