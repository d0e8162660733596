//! The limiting-KG curve has the property that defines it: at the returned KG every
//! criterion passes, and 1 cm above it at least one fails.

use intact::assessment::kg_limit::kg_limits;
use intact::assessment::{assessment_heels_deg, condition_windage, rule_input};
use intact::hydrostatics::condition::{condition_gz, hull_model, resolve};
use intact::rules::{assess, load_rule_set, Verdict};
use intact::ship::{load_ship, Loading};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Every criterion met (as the limiting curve counts it) at fluid KG `kg` for a row.
fn all_met(
    ship: &intact::ship::Ship,
    rules: &intact::rules::RuleSet,
    row: &intact::assessment::kg_limit::KgLimitRow,
    kg: f64,
) -> bool {
    let hull = hull_model(ship);
    let mut c = ship.conditions[0].clone();
    c.loading = Loading::Displacement {
        displacement_t: row.displacement_t,
    };
    c.lcg_m = row.lcg_m;
    c.roll_period_s = None;
    c.kg_m = kg - c.free_surface_moment_tm / row.displacement_t;
    let rc = resolve(ship, &hull, &c).unwrap();
    let (r, _) = condition_gz(&hull, &c, &rc, &assessment_heels_deg(), true).unwrap();
    let w = condition_windage(ship, &c, &r.upright);
    let a = assess(
        rules,
        &rule_input(ship, &c, &r.curve, &r.upright, rc.kg_fluid_m, w),
    );
    a.criteria.iter().all(|x| {
        x.pass
            || matches!(x.verdict, Verdict::NeedsAlternativeAssessment { .. })
                && x.margin.is_some_and(|m| m >= 0.0)
    })
}

#[test]
fn at_the_limit_everything_passes_and_one_centimetre_above_something_fails() {
    for (ship_file, drafts) in [
        ("ships/s175/ship.toml", vec![8.0, 9.5]),
        ("ships/box-barge/ship.toml", vec![4.0, 6.0]),
    ] {
        let ship = load_ship(&root().join(ship_file)).unwrap();
        let rules = load_rule_set(&root().join("rules/default.toml")).unwrap();
        let k = kg_limits(&ship, &rules, &drafts, 0.0, &ship.conditions[0]).unwrap();
        for row in &k.limits {
            let kg = row
                .kg_max_m
                .unwrap_or_else(|| panic!("{ship_file} {}: {:?}", row.draft_m, row.note));
            assert!(
                all_met(&ship, &rules, row, kg),
                "{ship_file} T {}: fails at KGmax {kg}",
                row.draft_m
            );
            assert!(
                !all_met(&ship, &rules, row, kg + 0.01),
                "{ship_file} T {}: still passes at KGmax + 1 cm",
                row.draft_m
            );
            assert!(row.governing.is_some());
        }
    }
}
