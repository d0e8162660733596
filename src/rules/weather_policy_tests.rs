//! The outside-range policies of the weather criterion (IS Code 2008 Part A 2.3.5) on the
//! analytic box barge (B/d = 4, outside the tables) and on a mid-table ship (inside them).
//! Expected areas are the closed-form integrals of the wall-sided GZ, computed here.

use super::*;
use crate::rules::kinds::testing::{curve_from, input_for, BOX};
use crate::rules::ruleset::{load_rule_set, parse_rule_set_str};
use crate::rules::windage::{LeverReference, WindageInput};
use crate::rules::{CriterionKind, RuleError};
use std::path::Path;

fn weather_file() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("rules/is2008-weather.toml")
}

fn rule(policy: OutsideRangePolicy) -> WeatherRule {
    let mut w = match load_rule_set(&weather_file())
        .unwrap()
        .criteria
        .remove(0)
        .kind
    {
        CriterionKind::Weather(w) => *w,
        k => panic!("{k:?}"),
    };
    w.outside_range = OutsideRange {
        policy,
        set_by: PolicySource::RuleFile,
    };
    w
}

fn box_curve() -> crate::hydrostatics::GzCurve {
    curve_from(-60.0, 60.0, 0.25, BOX.gm(), |h| BOX.gz(h))
}

fn box_input(c: &crate::hydrostatics::GzCurve) -> AssessmentInput<'_> {
    let mut inp = input_for(c);
    inp.windage = Some(WindageInput {
        area_m2: 500.0,
        centroid_above_wl_m: 2.5,
        lever_reference: LeverReference::HalfDraft,
        source: crate::rules::windage::WindageSource::Given,
    });
    inp
}

/// ∫₀^φ GZ dφ of the wall-sided box (even in φ).
fn box_area(p_deg: f64) -> f64 {
    let p = p_deg.to_radians();
    BOX.gm() * (1.0 - p.cos()) + 0.5 * BOX.bm() * (1.0 / p.cos() + p.cos() - 2.0)
}

fn box_root(lever: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 26.0);
    for _ in 0..100 {
        let m = 0.5 * (lo + hi);
        if BOX.gz(m) < lever {
            lo = m
        } else {
            hi = m
        }
    }
    lo
}

#[test]
fn fail_is_not_assessed_and_says_which_policy() {
    let c = box_curve();
    let e = rule(OutsideRangePolicy::Fail).evaluate_details(&box_input(&c));
    match &e.pass {
        Verdict::NeedsAlternativeAssessment { reason } => {
            assert!(reason.contains("not assessed by the tables"), "{reason}");
            assert!(reason.contains("`fail`, set by the rule file"), "{reason}");
        }
        v => panic!("{v:?}"),
    }
    match &e.outside_range {
        PolicyUse::Applied {
            policy, outside, ..
        } => {
            assert_eq!(*policy, OutsideRangePolicy::Fail);
            assert!(outside[0].contains("B/d = 4.000"), "{outside:?}");
        }
        u => panic!("{u:?}"),
    }
    assert_eq!(e.details.phi1_source, Some("tables_outside_range"));
}

#[test]
fn tables_pass_on_the_same_numbers_and_state_the_clamp() {
    let c = box_curve();
    let inp = box_input(&c);
    let t = rule(OutsideRangePolicy::Tables).evaluate_details(&inp);
    let f = rule(OutsideRangePolicy::Fail).evaluate_details(&inp);
    assert_eq!(t.pass, Verdict::Pass);
    assert_eq!(t.details.area_a_mrad, f.details.area_a_mrad);
    assert_eq!(t.details.phi1_deg, t.details.phi1_tables_deg);
    let st = t.outside_range.statement().unwrap();
    assert!(
        st.contains("held at their end rows") && st.contains("`tables`"),
        "{st}"
    );
    // the generic outcome carries the statement among its warnings
    let o = rule(OutsideRangePolicy::Tables).evaluate(&inp);
    assert!(o.warnings.iter().any(|w| w == st));
}

#[test]
fn simulated_uses_the_roll_back_angle_handed_in() {
    let c = box_curve();
    let mut inp = box_input(&c);
    let r = rule(OutsideRangePolicy::Simulated);
    assert!(r.needs_simulated_rollback(&inp));
    assert!(!rule(OutsideRangePolicy::Fail).needs_simulated_rollback(&inp));
    // Not supplied, or not available: not assessed, never a pass.
    for (given, needle) in [
        (None, "not supplied"),
        (
            Some(SimulatedRollBack::Unavailable {
                reason: "capsized at ω/ω0 = 1".into(),
            }),
            "capsized at ω/ω0 = 1",
        ),
    ] {
        inp.simulated_rollback = given;
        let e = r.evaluate_details(&inp);
        match &e.pass {
            Verdict::NeedsAlternativeAssessment { reason } => {
                assert!(reason.contains(needle), "{reason}")
            }
            v => panic!("{v:?}"),
        }
        assert!(e.outside_range.statement().unwrap().contains(needle));
    }
    // Supplied: φ1 = 20° replaces the tables' φ1 in the roll-back angle and area a.
    inp.simulated_rollback = Some(SimulatedRollBack::Computed {
        phi1_deg: 20.0,
        phi1r_deg: 20.0 / 0.7,
        peak_omega_ratio: 0.98,
        damping: "linear ζ = 0.05".into(),
        damping_assumed: true,
    });
    let e = r.evaluate_details(&inp);
    let d = &e.details;
    let lw1 = 504.0 * 500.0 * 5.0 / (1000.0 * 9.81 * BOX.displacement_t());
    let lw2 = 1.5 * lw1;
    let (phi0, phi_lw2) = (box_root(lw1), box_root(lw2));
    let phir = phi0 - 20.0;
    let a = lw2 * (phi_lw2 - phir).to_radians() - (box_area(phi_lw2) - box_area(phir));
    let b = box_area(50.0) - box_area(phi_lw2) - lw2 * (50.0 - phi_lw2).to_radians();
    assert_eq!(d.phi1_deg, Some(20.0));
    assert_eq!(d.phi1_source, Some("simulated"));
    assert!(d.phi1_tables_deg.unwrap() < 20.0);
    assert!((d.phi_rollback_deg.unwrap() - phir).abs() < 1e-5);
    assert!(
        (d.area_a_mrad.unwrap() - a).abs() < 1e-5,
        "{:?} {a}",
        d.area_a_mrad
    );
    assert!((d.area_b_mrad.unwrap() - b).abs() < 1e-5);
    assert!(b > a);
    assert_eq!(e.pass, Verdict::Pass);
    let st = e.outside_range.statement().unwrap();
    assert!(
        st.contains("Administration must accept") && st.contains("ASSUMED"),
        "{st}"
    );
}

#[test]
fn inside_the_range_every_policy_is_the_code() {
    // Mid-table ship of weather_tests: GZ = 0.8 sin 2φ, B/d 2.55, T between 12 and 14 s.
    let c = curve_from(-60.0, 90.0, 0.25, 1.6, |h| {
        0.8 * (2.0 * h.to_radians()).sin()
    });
    let mut inp = input_for(&c);
    (inp.breadth_m, inp.draft_m, inp.kg_fluid_m, inp.cb) = (20.4, 8.0, 8.8, 0.575);
    inp.displacement_t = 1.025 * 120.0 * 20.4 * 8.0 * 0.575;
    (inp.lwl_m, inp.bilge_keel_area_m2, inp.sharp_bilge) = (120.0, 30.6, false);
    inp.windage = Some(WindageInput {
        area_m2: 1500.0,
        centroid_above_wl_m: 6.0,
        lever_reference: LeverReference::HalfDraft,
        source: crate::rules::windage::WindageSource::Given,
    });
    inp.deck_edge_immersion_deg = Some(20.0);
    let base = rule(OutsideRangePolicy::Fail).evaluate_details(&inp);
    assert!(!base.details.outside_empirical_range);
    for p in [OutsideRangePolicy::Tables, OutsideRangePolicy::Simulated] {
        let r = rule(p);
        assert!(!r.needs_simulated_rollback(&inp));
        let e = r.evaluate_details(&inp);
        assert_eq!(e.pass, base.pass);
        assert_eq!(e.details, base.details);
        assert_eq!(e.outside_range, PolicyUse::inside(r.outside_range));
    }
    assert_eq!(base.details.phi1_source, Some("tables"));
}

#[test]
fn the_rule_file_key_sets_the_policy_and_a_bad_value_is_refused() {
    let text = std::fs::read_to_string(weather_file()).unwrap();
    assert!(text.contains("outside_range = \"fail\""));
    let path = weather_file();
    let with = |v: &str| text.replace("outside_range = \"fail\"", v);
    let set = parse_rule_set_str(&with("outside_range = \"simulated\""), &path).unwrap();
    assert_eq!(
        set.outside_range(),
        Some(OutsideRange {
            policy: OutsideRangePolicy::Simulated,
            set_by: PolicySource::RuleFile
        })
    );
    let mut set = parse_rule_set_str(&with(""), &path).unwrap();
    assert_eq!(set.outside_range(), Some(OutsideRange::default()));
    set.set_outside_range(OutsideRangePolicy::Tables);
    assert_eq!(
        set.outside_range().unwrap().set_by,
        PolicySource::CommandLine
    );
    let bad = with("outside_range = \"sometimes\"");
    let line = bad.lines().position(|l| l.contains("sometimes")).unwrap() + 1;
    match parse_rule_set_str(&bad, &path) {
        Err(RuleError::BadValue {
            line: l,
            key,
            message,
            ..
        }) => {
            assert_eq!((l, key.as_str()), (line, "outside_range"));
            assert!(message.contains("fail, tables, simulated"), "{message}");
        }
        r => panic!("{r:?}"),
    }
    assert!(parse_rule_set_str(&with("outside_range = 1"), &path).is_err());
}
