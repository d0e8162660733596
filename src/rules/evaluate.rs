//! Assessing one loading condition against a rule set: every criterion is evaluated and
//! reported; the condition passes only when every criterion passes.
//!
//! A ship with GM ≤ 0 that lolls (GZ turns positive at the angle of loll φ_L) is assessed
//! about its loll angle, the position it actually floats at (the reading of IS Code 2008
//! Part A 2.2 attributed to the Code's explanatory notes, MSC.1/Circ.1281, whose paragraph
//! is still to be checked against the circular's text): every criterion
//! reads the curve re-based at φ_L ([`GzCurve::measured_from`]), so areas, the heel of
//! maximum GZ, "GZ at 30° or more" and the range are measured from φ_L, while the named
//! angles (flooding, deck edge, vanishing) keep their physical positions; the GM criterion
//! fails on the upright GM0 ≤ 0. A ship whose GZ is nowhere positive capsizes upright:
//! every criterion fails with that reason.
//!
//! [`GzCurve::measured_from`]: crate::hydrostatics::GzCurve::measured_from

use super::input::AssessmentInput;
use super::kinds::initial_gm;
use super::result::{ConditionAssessment, CriterionResult, Verdict};
use super::ruleset::RuleSet;
use crate::hydrostatics::curve::LollStatus;

/// Evaluates every criterion of `rules` on `input`, about the angle of loll when the ship
/// lolls and failing every criterion when it capsizes upright (module docs).
pub fn assess(rules: &RuleSet, input: &AssessmentInput) -> ConditionAssessment {
    let c = input.curve;
    match (c.loll_status, c.angle_of_loll_deg) {
        (LollStatus::Loll, Some(loll)) if c.angles_from_deg == 0.0 => {
            let rebased = c.measured_from(loll);
            let from = |a: Option<f64>| a.map(|a| (a - loll).max(0.0));
            let about_loll = AssessmentInput {
                curve: &rebased,
                deck_edge_immersion_deg: from(input.deck_edge_immersion_deg),
                downflooding_deg: from(input.downflooding_deg),
                ..input.clone()
            };
            let mut a = assess_as_given(rules, &about_loll);
            let note = format!(
                "GM0 {:.3} m ≤ 0: the ship lolls to {loll:.2}°; the angles of this criterion are \
                 measured from the angle of loll (MSC.1/Circ.1281)",
                input.gm0_m
            );
            for cr in &mut a.criteria {
                if cr.kind == initial_gm::KIND && cr.verdict == (Verdict::Fail { reason: None }) {
                    cr.verdict = Verdict::fail(format!(
                        "GM0 {:.3} m ≤ 0: the ship is unstable upright and lolls to {loll:.2}°",
                        input.gm0_m
                    ));
                } else {
                    cr.warnings.push(note.clone());
                }
            }
            a
        }
        (LollStatus::CapsizesUpright, _) => {
            let mut a = assess_as_given(rules, input);
            let why = format!(
                "the ship capsizes upright: GM0 {:.3} m ≤ 0 and GZ is nowhere positive",
                input.gm0_m
            );
            for cr in &mut a.criteria {
                cr.pass = false;
                cr.verdict = Verdict::fail(why.clone());
            }
            a.pass = false;
            a
        }
        _ => assess_as_given(rules, input),
    }
}

/// Evaluates every criterion of `rules` on `input` as it is.
fn assess_as_given(rules: &RuleSet, input: &AssessmentInput) -> ConditionAssessment {
    let criteria: Vec<CriterionResult> = rules
        .criteria
        .iter()
        .map(|c| {
            let o = c.kind.evaluate(input);
            CriterionResult {
                id: c.id.clone(),
                title: c.title.clone(),
                kind: c.kind.name(),
                reference: c.reference.clone(),
                value: o.value,
                required: o.required,
                unit: o.unit,
                pass: o.pass.passed(),
                verdict: o.pass,
                margin: o.margin,
                details: o.details,
                outside_range: o.outside_range,
                warnings: o.warnings,
            }
        })
        .collect();
    ConditionAssessment {
        name: input.name.to_string(),
        rule_set: rules.name.clone(),
        pass: !criteria.is_empty() && criteria.iter().all(|c| c.pass),
        criteria,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::kinds::testing::{input_for, sin2_curve};
    use crate::rules::result::Verdict;
    use crate::rules::ruleset::load_rule_set;
    use crate::rules::windage::{LeverReference, WindageInput};
    use std::path::Path;

    #[test]
    fn default_set_on_sine_curve() {
        let rules =
            load_rule_set(&Path::new(env!("CARGO_MANIFEST_DIR")).join("rules/default.toml"))
                .unwrap();
        // GZ = 0.5 sin 2φ: ∫₀^φ = 0.25 (1 − cos 2φ)
        let c = sin2_curve(0.5);
        let mut inp = input_for(&c);
        inp.windage = Some(WindageInput {
            area_m2: 500.0,
            centroid_above_wl_m: 2.5,
            lever_reference: LeverReference::HalfDraft,
            source: crate::rules::windage::WindageSource::Given,
        });
        let a = assess(&rules, &inp);
        let area =
            |f: f64, t: f64| 0.25 * ((2.0 * f.to_radians()).cos() - (2.0 * t.to_radians()).cos());
        let expect = [
            ("IS2008-A2.2.1-a", area(0.0, 30.0)),
            ("IS2008-A2.2.1-b", area(0.0, 40.0)),
            ("IS2008-A2.2.1-c", area(30.0, 40.0)),
            ("IS2008-A2.2.2", 0.5),
            ("IS2008-A2.2.3", 45.0),
            ("IS2008-A2.2.4", 1.0),
        ];
        for (id, v) in expect {
            let r = a.criteria.iter().find(|c| c.id == id).unwrap();
            assert!(
                (r.value.unwrap() - v).abs() < 1e-2 * v.abs().max(1e-3),
                "{id}: {:?} vs {v}",
                r.value
            );
            assert_eq!(r.verdict, Verdict::Pass, "{id}");
        }
        // the box barge has B/d = 4: the weather criterion cannot count as a pass
        let w = a.criteria.iter().find(|c| c.id == "IS2008-A2.3").unwrap();
        assert!(
            matches!(w.verdict, Verdict::NeedsAlternativeAssessment { .. }),
            "{:?}",
            w.pass
        );
        assert!(!a.pass);
        let json = serde_json::to_value(&a).unwrap();
        let first = &json["criteria"][0];
        for key in [
            "id", "title", "kind", "value", "required", "unit", "pass", "margin", "details",
        ] {
            assert!(first.get(key).is_some(), "{key}");
        }
        assert_eq!(first["pass"], true);
        assert_eq!(first["verdict"]["status"], "pass");
    }
}
