//! The limiting-KG curve agrees with `assess` on every row under every outside-range policy:
//! at KGmax every criterion passes, 1 cm above it something fails, each judged by the path
//! `assess` takes (`evaluate_condition`) on a condition built with that KG. Where the row
//! reports a lowest passing KG, 1 cm below it something fails too; where no KG passes,
//! `assess` fails at KB, at KMt and between.

mod common;

use common::{dtmb_ship_with, root, DTMB_NO_BILGE_KEELS, DTMB_WINDAGE_ASSUMED};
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
    let hull = hull_model(ship);
    let mut c = ship.conditions[0].clone();
    c.loading = Loading::Displacement {
        displacement_t: row.displacement_t,
    };
    c.lcg_m = row.lcg_m;
    c.roll_period_s = None;
    c.kg_m = kg - c.free_surface_moment_tm / row.displacement_t;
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
