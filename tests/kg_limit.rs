//! The limiting-KG curve agrees with `assess` on every row under every outside-range policy:
//! at KGmax every criterion passes, 1 cm above it something fails, each judged by the path
//! `assess` takes (`evaluate_condition`) on a condition built with that KG. Where the row
//! reports a lowest passing KG, 1 cm below it something fails too; where no KG passes,
//! `assess` fails at KB, at KMt and between.

mod common;

use common::{
    dtmb_ship_with, exited, intact, json, root, temp_dir, DTMB_NO_BILGE_KEELS, DTMB_WINDAGE_ASSUMED,
};
use intact::assessment::evaluate::evaluate_condition;
use intact::assessment::kg_limit::{kg_limits, KgLimitRow, LimitStatus};
use intact::assessment::{Case, ShipModel};
use intact::hydrostatics::condition::hull_model;
use intact::rules::{load_rule_set, OutsideRangePolicy, PolicySource, RuleSet};
use intact::ship::{load_ship, Loading, Ship};

fn rules(policy: OutsideRangePolicy) -> RuleSet {
    let mut r = load_rule_set(&root().join("rules/default.toml")).unwrap();
    r.set_outside_range(policy);
    r
}

/// `assess`'s verdict on the base condition loaded to the row's displacement and LCG with
/// fluid KG `kg`.
fn assess_passes(ship: &Ship, rules: &RuleSet, row: &KgLimitRow, kg: f64) -> bool {
    assess_passes_at(ship, rules, row.displacement_t, row.lcg_m, kg)
}

/// [`assess_passes`] at displacement `displacement_t` and LCG `lcg_m`.
fn assess_passes_at(
    ship: &Ship,
    rules: &RuleSet,
    displacement_t: f64,
    lcg_m: f64,
    kg: f64,
) -> bool {
    let hull = hull_model(ship);
    let mut c = ship.conditions[0].clone();
    c.loading = Loading::Displacement { displacement_t };
    c.lcg_m = lcg_m;
    c.roll_period_s = None;
    c.kg_m = kg - c.free_surface_moment_tm / displacement_t;
    let case = Case::resolve(ship, &std::sync::Arc::new(hull), &c).unwrap();
    let e = evaluate_condition(rules, &case);
    assert!((case.resolved.kg_fluid_m - kg).abs() < 1e-9);
    e.assessment.pass
}

/// Checks every row of the limiting-KG curve of `ship_file` (relative to the project, or
/// absolute) at `drafts` under `policy`.
fn check(ship_file: &str, drafts: &[f64], policy: OutsideRangePolicy) -> Vec<KgLimitRow> {
    let ship = load_ship(&root().join(ship_file)).unwrap();
    let rules = rules(policy);
    let model = ShipModel::new(&ship);
    let base = model.case(&ship.conditions[0]).unwrap();
    let k = kg_limits(&model, &rules, drafts, 0.0, &base).unwrap();
    assert_eq!(k.outside_range.unwrap().policy, policy);
    for row in &k.limits {
        let tag = format!("{ship_file} T {} {policy:?}", row.draft_m);
        let o = row.outside_range.unwrap();
        assert_eq!(
            (o.policy, o.set_by),
            (policy, PolicySource::CommandLine),
            "{tag}"
        );
        match row.status {
            LimitStatus::NoPassingKg => {
                assert!(row.kg_max_m.is_none(), "{tag}");
                let (kb, kmt) = (row.kb_m, row.kmt_m);
                for kg in [kb, 0.5 * (kb + kmt), kmt] {
                    assert!(
                        !assess_passes(&ship, &rules, row, kg),
                        "{tag}: passes at {kg}"
                    );
                }
                assert!(row.governing.is_some(), "{tag}");
            }
            LimitStatus::Limited | LimitStatus::PassesToKmt => {
                let kg = row.kg_max_m.unwrap();
                assert!(
                    assess_passes(&ship, &rules, row, kg),
                    "{tag}: fails at KGmax {kg}"
                );
                if row.status == LimitStatus::Limited {
                    assert!(
                        !assess_passes(&ship, &rules, row, kg + 0.01),
                        "{tag}: still passes at KGmax + 1 cm = {}",
                        kg + 0.01
                    );
                    assert!(row.governing.is_some(), "{tag}");
                }
                if let Some(lo) = row.kg_min_m {
                    assert!(
                        assess_passes(&ship, &rules, row, lo),
                        "{tag}: fails at KGmin {lo}"
                    );
                    assert!(
                        !assess_passes(&ship, &rules, row, lo - 0.01),
                        "{tag}: passes at KGmin − 1 cm"
                    );
                    assert!(row.governing_below.is_some(), "{tag}");
                }
                assert!(row.weather_at_limit.is_some(), "{tag}");
            }
        }
        eprintln!(
            "{tag}: {:?} KGmax {:?} KGmin {:?} governing {:?} ({} evaluations)",
            row.status, row.kg_max_m, row.kg_min_m, row.governing, row.evaluations
        );
    }
    k.limits
}

const POLICIES: [OutsideRangePolicy; 3] = [
    OutsideRangePolicy::Fail,
    OutsideRangePolicy::Tables,
    OutsideRangePolicy::Simulated,
];

#[test]
fn s175_rows_agree_with_assess_under_every_policy() {
    for p in POLICIES {
        let rows = check("ships/s175/ship.toml", &[7.0, 8.0, 9.5], p);
        if p == OutsideRangePolicy::Fail {
            // B/d = 25.4/7 = 3.63 ≥ 3.5: the tables never apply at 7 m, so nothing passes.
            assert_eq!(rows[0].status, LimitStatus::NoPassingKg);
            // At 9.5 m the tables end where T = 2CB/√GM reaches 20 s (GM ≈ 0.83 m), below
            // the 10.39 m the clamped tables would give; from below they start at
            // KG/d − 1 = −0.3, i.e. KG = 0.7 × 9.5 = 6.65 m.
            let r = &rows[2];
            assert!(r.kg_max_m.unwrap() < 9.75, "{r:?}");
            assert_eq!(r.governing.as_deref(), Some("IS2008-A2.3"));
            assert!((r.kg_min_m.unwrap() - 0.7 * 9.5).abs() < 2e-3, "{r:?}");
        }
    }
}

#[test]
fn box_and_wigley_rows_agree_with_assess_under_every_policy() {
    for p in POLICIES {
        let rows = check("ships/box-barge/ship.toml", &[4.0, 6.0], p);
        if p == OutsideRangePolicy::Fail {
            // B/d = 5 at 4 m: outside the tables at every KG.
            assert_eq!(rows[0].status, LimitStatus::NoPassingKg);
        }
        check("ships/wigley/ship.toml", &[5.0, 6.25], p);
    }
}

/// The DTMB 5415 of the shared data, with its windage ASSUMED (the weather criterion needs
/// one), at 5.5 m and at its published 6.15 m draft.
#[test]
fn dtmb_rows_agree_with_assess_under_every_policy() {
    let Some(path) = dtmb_ship_with("kg-limit", 7.55, DTMB_NO_BILGE_KEELS, DTMB_WINDAGE_ASSUMED)
    else {
        return;
    };
    for p in POLICIES {
        check(path.to_str().unwrap(), &[5.5, 6.15], p);
    }
}

/// `kg-limit --json` without its leading keys: the limiting-KG curve itself.
fn kg_limit_result(args: &[&str]) -> serde_json::Value {
    let mut v = json(&exited(intact(args), 0));
    let m = v.as_object_mut().unwrap();
    for k in [
        "schema_version",
        "tool",
        "command",
        "inputs",
        "all_warnings",
    ] {
        assert!(m.remove(k).is_some(), "kg-limit --json lacks {k}");
    }
    v
}

/// `assess --kg-drafts` carries the curve `kg-limit` prints for the same drafts, condition
/// and policy, key for key and bit for bit (one code path), with and without `--html`; at
/// every row the base condition at KGmax passes `assess` and 1 cm above it fails. Without
/// the option the key is absent.
#[test]
fn assess_with_kg_drafts_carries_the_kg_limit_curve() {
    let ship_file = "ships/box-barge/ship.toml";
    let ship = load_ship(&root().join(ship_file)).unwrap();
    let plain = json(&exited(intact(&["assess", ship_file, "--json"]), 1));
    assert!(plain.get("kg_limits").is_none());
    for (policy, name, code) in [
        (OutsideRangePolicy::Tables, "tables", 0),
        (OutsideRangePolicy::Fail, "fail", 1),
    ] {
        let a = json(&exited(
            intact(&[
                "assess",
                ship_file,
                "--kg-drafts",
                "4:6:1",
                "--outside-range",
                name,
                "--json",
            ]),
            code,
        ));
        let k = kg_limit_result(&[
            "kg-limit",
            ship_file,
            "--drafts",
            "4:6:1",
            "--outside-range",
            name,
            "--json",
        ]);
        assert_eq!(a["kg_limits"], k, "{name}");
        let dir = temp_dir("assess-kg-html");
        let html = dir.join("a.html");
        let h = json(&exited(
            intact(&[
                "assess",
                ship_file,
                "--kg-drafts",
                "4:6:1",
                "--outside-range",
                name,
                "--json",
                "--html",
                html.to_str().unwrap(),
            ]),
            code,
        ));
        assert_eq!(h, a, "{name}: --html changes the JSON");
        assert!(std::fs::read_to_string(&html)
            .unwrap()
            .contains("id=\"kg-limit\""));
        // the assessment beside the curve is the one without it
        let mut without = a.clone();
        without.as_object_mut().unwrap().remove("kg_limits");
        let mut all = json(&intact(&[
            "assess",
            ship_file,
            "--outside-range",
            name,
            "--json",
        ]));
        // the curve's own warnings are added to all_warnings, after the assessment's
        let kw: Vec<_> = k["warnings"].as_array().unwrap().clone();
        all["all_warnings"].as_array_mut().unwrap().extend(kw);
        assert_eq!(without, all, "{name}");
        let rules = rules(policy);
        let rows = a["kg_limits"]["limits"].as_array().unwrap();
        let drafts: Vec<f64> = rows
            .iter()
            .map(|r| r["draft_m"].as_f64().unwrap())
            .collect();
        assert_eq!(drafts, [4.0, 5.0, 6.0]);
        for r in rows {
            let (d, lcg) = (
                r["displacement_t"].as_f64().unwrap(),
                r["lcg_m"].as_f64().unwrap(),
            );
            let tag = format!("{name} T {}", r["draft_m"]);
            match r["status"].as_str().unwrap() {
                "limited" => {
                    let kg = r["kg_max_m"].as_f64().unwrap();
                    assert!(
                        assess_passes_at(&ship, &rules, d, lcg, kg),
                        "{tag}: fails at KGmax"
                    );
                    assert!(
                        !assess_passes_at(&ship, &rules, d, lcg, kg + 0.01),
                        "{tag}: passes at KGmax + 1 cm"
                    );
                }
                "no_passing_kg" => {
                    assert!(r["kg_max_m"].is_null(), "{tag}");
                    let (kb, kmt) = (r["kb_m"].as_f64().unwrap(), r["kmt_m"].as_f64().unwrap());
                    assert!(!assess_passes_at(&ship, &rules, d, lcg, kb), "{tag}");
                    assert!(!assess_passes_at(&ship, &rules, d, lcg, kmt), "{tag}");
                }
                other => panic!("{tag}: status {other} on the box barge"),
            }
        }
        if policy == OutsideRangePolicy::Tables {
            assert!(rows.iter().all(|r| r["status"] == "limited"));
        } else {
            // B/d = 5 at 4 m: outside the tables at every KG, so nothing passes.
            assert_eq!(rows[0]["status"], "no_passing_kg");
        }
    }
    // on a named condition the curve is based on that condition, as `kg-limit --condition`
    let a = json(&intact(&[
        "assess",
        ship_file,
        "--condition",
        "light",
        "--kg-drafts",
        "3:4:1",
        "--json",
    ]));
    let k = kg_limit_result(&[
        "kg-limit",
        ship_file,
        "--condition",
        "light",
        "--drafts",
        "3:4:1",
        "--json",
    ]);
    assert_eq!(k["based_on_condition"], "light");
    assert_eq!(a["kg_limits"], k);
}
