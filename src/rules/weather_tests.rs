//! Weather-criterion tests. Expected values are computed here by hand from the formulas and
//! tables of IS Code 2008 Part A 2.3, typed in this file, on curves
//! whose intercepts and areas are closed-form (or found by bisection on the closed form).

use super::*;
use crate::hydrostatics::GzCurve;
use crate::rules::kinds::testing::{curve_from, wall_sided_curve, BOX};
use crate::rules::ruleset::load_rule_set;
use crate::rules::windage::{LeverReference, WindageInput};
use crate::rules::CriterionKind;
use std::path::Path;

fn rule() -> WeatherRule {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("rules/is2008-weather.toml");
    match load_rule_set(&path).unwrap().criteria.remove(0).kind {
        CriterionKind::Weather(w) => *w,
        k => panic!("{k:?}"),
    }
}

const B: f64 = 20.4;
const D: f64 = 8.0;
const LWL: f64 = 120.0;
const CB: f64 = 0.575;
const KG: f64 = 8.8;
const AK: f64 = 30.6;
const AREA: f64 = 1500.0;
const ZC: f64 = 6.0;

fn disp() -> f64 {
    1.025 * LWL * B * D * CB
}

/// A ship with every table argument between rows: B/d 2.55, CB 0.575, Ak ratio 1.25.
fn ship(curve: &GzCurve) -> AssessmentInput<'_> {
    AssessmentInput {
        name: "mid-table ship",
        curve,
        displacement_t: disp(),
        draft_m: D,
        kg_fluid_m: KG,
        kg_solid_m: None,
        gm0_m: curve.gm_m,
        breadth_m: B,
        lwl_m: LWL,
        cb: CB,
        bilge_keel_area_m2: AK,
        bar_keel_area_m2: 0.0,
        sharp_bilge: false,
        windage: Some(WindageInput {
            area_m2: AREA,
            centroid_above_wl_m: ZC,
            lever_reference: LeverReference::HalfDraft,
            source: crate::rules::windage::WindageSource::Given,
        }),
        roll_period_s: None,
        deck_edge_immersion_deg: Some(20.0),
        downflooding_deg: None,
        service_speed_kn: None,
        passenger_crowding_moment_tm: None,
        simulated_rollback: None,
    }
}

/// GZ = a sin(nφ) on −60°..90°, GM = n·a.
fn sine(a: f64, n: f64) -> GzCurve {
    curve_from(-60.0, 90.0, 0.25, n * a, |h| a * (n * h.to_radians()).sin())
}

/// ∫ a sin(nφ) dφ from x to y (deg limits, φ in rad).
fn sine_area(a: f64, n: f64, x: f64, y: f64) -> f64 {
    a / n * ((n * x.to_radians()).cos() - (n * y.to_radians()).cos())
}

fn lerp(x: f64, x0: f64, y0: f64, x1: f64, y1: f64) -> f64 {
    y0 + (x - x0) / (x1 - x0) * (y1 - y0)
}

/// Hand calculation of lw1 and φ1 for `ship()` with GM = 1.6 m.
struct Hand {
    lw1: f64,
    phi1: f64,
    t: f64,
    s: f64,
}

fn hand() -> Hand {
    let lw1 = 504.0 * AREA * (ZC + D / 2.0) / (1000.0 * 9.81 * disp());
    let x1 = lerp(B / D, 2.5, 0.98, 2.6, 0.96);
    let x2 = lerp(CB, 0.55, 0.89, 0.60, 0.95);
    let k = lerp(AK * 100.0 / (LWL * B), 1.0, 0.98, 1.5, 0.95);
    let r = 0.73 + 0.6 * (KG - D) / D;
    let c = 0.373 + 0.023 * B / D - 0.043 * LWL / 100.0;
    let t = 2.0 * c * B / 1.6f64.sqrt();
    let s = lerp(t, 12.0, 0.065, 14.0, 0.053);
    assert!((12.0..14.0).contains(&t));
    Hand {
        lw1,
        phi1: 109.0 * k * x1 * x2 * (r * s).sqrt(),
        t,
        s,
    }
}

#[test]
fn hand_calculation_on_sine_curve() {
    let a = 0.8;
    let c = sine(a, 2.0);
    let e = rule().evaluate_details(&ship(&c));
    let d = &e.details;
    let h = hand();
    let lw2 = 1.5 * h.lw1;
    assert!((d.lw1_m.unwrap() - h.lw1).abs() < 1e-12);
    assert!((d.lw2_m.unwrap() - lw2).abs() < 1e-12);
    assert!((d.x1.unwrap() - 0.97).abs() < 1e-12);
    assert!((d.x2.unwrap() - 0.92).abs() < 1e-12);
    assert!((d.k.unwrap() - 0.965).abs() < 1e-12);
    assert!((d.r.unwrap() - 0.79).abs() < 1e-12);
    assert!((d.roll_period_s.unwrap() - h.t).abs() < 1e-9);
    assert!((d.s.unwrap() - h.s).abs() < 1e-12);
    assert!((d.phi1_deg.unwrap() - h.phi1).abs() < 1e-9);
    assert_eq!(d.k_source, Some("table"));
    assert!(!d.outside_empirical_range);
    let phi0 = 0.5 * (h.lw1 / a).asin().to_degrees();
    let phi_lw2 = 0.5 * (lw2 / a).asin().to_degrees();
    assert!((d.phi0_deg.unwrap() - phi0).abs() < 1e-4);
    assert_eq!(d.phi0_limit_deg, Some(16.0));
    assert!((d.phi_lw2_deg.unwrap() - phi_lw2).abs() < 1e-4);
    assert!((d.phic_deg.unwrap() - (90.0 - phi_lw2)).abs() < 1e-4);
    assert_eq!(d.phi2_deg, Some(50.0));
    let phir = phi0 - h.phi1;
    assert!((d.phi_rollback_deg.unwrap() - phir).abs() < 1e-4);
    let area_a = lw2 * (phi_lw2 - phir).to_radians() - sine_area(a, 2.0, phir, phi_lw2);
    let area_b = sine_area(a, 2.0, phi_lw2, 50.0) - lw2 * (50.0 - phi_lw2).to_radians();
    assert!(
        (d.area_a_mrad.unwrap() - area_a).abs() < 1e-6,
        "{:?} {area_a}",
        d.area_a_mrad
    );
    assert!((d.area_b_mrad.unwrap() - area_b).abs() < 1e-6);
    assert!(area_b > area_a);
    assert_eq!(e.pass, Verdict::Pass);
}

#[test]
fn second_intercept_limits_phi2() {
    // GZ = a sin 4φ: symmetric about 22.5°, so φc = 45° − φ_lw2 < 50°
    let a = 0.4;
    let c = sine(a, 4.0);
    let d = rule().evaluate_details(&ship(&c)).details;
    let lw2 = 1.5 * hand().lw1;
    let phi_lw2 = 0.25 * (lw2 / a).asin().to_degrees();
    assert!((d.phic_deg.unwrap() - (45.0 - phi_lw2)).abs() < 1e-4);
    assert!((d.phi2_deg.unwrap() - (45.0 - phi_lw2)).abs() < 1e-4);
    let b = sine_area(a, 4.0, phi_lw2, 45.0 - phi_lw2) - lw2 * (45.0 - 2.0 * phi_lw2).to_radians();
    assert!((d.area_b_mrad.unwrap() - b).abs() < 1e-6);
}

#[test]
fn flooding_angle_limits_phi2() {
    let a = 0.8;
    let c = sine(a, 2.0);
    let mut inp = ship(&c);
    inp.downflooding_deg = Some(30.0);
    let d = rule().evaluate_details(&inp).details;
    assert_eq!(d.phi2_deg, Some(30.0));
    let lw2 = 1.5 * hand().lw1;
    let phi_lw2 = 0.5 * (lw2 / a).asin().to_degrees();
    let b = sine_area(a, 2.0, phi_lw2, 30.0) - lw2 * (30.0 - phi_lw2).to_radians();
    assert!((d.area_b_mrad.unwrap() - b).abs() < 1e-6);
}

#[test]
fn phi0_above_its_limit_fails() {
    let c = sine(0.8, 2.0);
    let mut inp = ship(&c);
    // 80 % of a 2.5° deck-edge angle = 2.0° < φ0 ≈ 2.4°
    inp.deck_edge_immersion_deg = Some(2.5);
    let e = rule().evaluate_details(&inp);
    assert_eq!(e.details.phi0_limit_deg, Some(2.0));
    assert!(e.details.phi0_deg.unwrap() > 2.0);
    assert!(e.details.area_b_mrad.unwrap() > e.details.area_a_mrad.unwrap());
    match e.pass {
        Verdict::Fail { reason: Some(r) } => assert!(r.contains("φ0"), "{r}"),
        v => panic!("{v:?}"),
    }
    // a known failure still decides when the curve is too short to finish (ends at 40° < φ2)
    let short = curve_from(-60.0, 40.0, 0.25, 1.6, |h| {
        0.8 * (2.0 * h.to_radians()).sin()
    });
    let mut inp_short = ship(&short);
    inp_short.deck_edge_immersion_deg = Some(2.5);
    match rule().evaluate_details(&inp_short).pass {
        Verdict::Fail { reason: Some(r) } => assert!(r.contains("φ0") && r.contains("φ2"), "{r}"),
        v => panic!("{v:?}"),
    }
    inp_short.deck_edge_immersion_deg = Some(20.0);
    assert!(matches!(
        rule().evaluate_details(&inp_short).pass,
        Verdict::NotEvaluable { .. }
    ));
    // without a deck-edge angle the limit cannot be formed: not evaluable, not passed
    inp.deck_edge_immersion_deg = None;
    assert!(matches!(
        rule().evaluate_details(&inp).pass,
        Verdict::NotEvaluable { .. }
    ));
}

#[test]
fn gust_lever_never_meeting_gz_fails() {
    // max GZ 0.09 m lies between lw1 ≈ 0.0675 and lw2 ≈ 0.101
    let c = sine(0.09, 2.0);
    let mut inp = ship(&c);
    inp.roll_period_s = Some(10.0);
    let e = rule().evaluate_details(&inp);
    let lw1 = hand().lw1;
    assert!(lw1 < 0.09 && 1.5 * lw1 > 0.09);
    assert!((e.details.phi0_deg.unwrap() - 0.5 * (lw1 / 0.09).asin().to_degrees()).abs() < 1e-4);
    assert_eq!(e.details.phi_lw2_deg, None);
    assert_eq!(e.details.roll_period_source, Some("measured"));
    match e.pass {
        Verdict::Fail { reason: Some(r) } => assert!(r.contains("lw2"), "{r}"),
        v => panic!("{v:?}"),
    }
}

#[test]
fn box_barge_outside_empirical_range_is_flagged() {
    // B/d = 4 ≥ 3.5. Wall-sided GZ continued as a function to ±60°, sharp bilges (k = 0.7),
    // windage = the 5 m freeboard over 100 m, Z to half draft.
    let c = curve_from(-60.0, 60.0, 0.25, BOX.gm(), |h| BOX.gz(h));
    let mut inp = crate::rules::kinds::testing::input_for(&c);
    inp.windage = Some(WindageInput {
        area_m2: 500.0,
        centroid_above_wl_m: 2.5,
        lever_reference: LeverReference::HalfDraft,
        source: crate::rules::windage::WindageSource::Given,
    });
    let e = rule().evaluate_details(&inp);
    let d = &e.details;
    let lw1 = 504.0 * 500.0 * 5.0 / (1000.0 * 9.81 * BOX.displacement_t());
    let lw2 = 1.5 * lw1;
    let c_coef = 0.373 + 0.023 * 4.0 - 0.043;
    let t = 2.0 * c_coef * 20.0 / BOX.gm().sqrt();
    let s = lerp(t, 8.0, 0.093, 12.0, 0.065);
    let r = 0.73 + 0.6 * 1.0 / 5.0;
    let phi1 = 109.0 * 0.7 * 0.80 * 1.00 * (r * s).sqrt();
    assert!((d.phi1_deg.unwrap() - phi1).abs() < 1e-9);
    assert!(d.x1_clamped && d.x2_clamped);
    assert_eq!(d.k_source, Some("sharp_bilge"));
    // intercepts by bisection on the closed form
    let root = |l: f64| {
        let (mut lo, mut hi) = (0.0, 26.0);
        for _ in 0..100 {
            let m = 0.5 * (lo + hi);
            if BOX.gz(m) < l {
                lo = m
            } else {
                hi = m
            }
        }
        lo
    };
    let (phi0, phi_lw2) = (root(lw1), root(lw2));
    let f = |p: f64| {
        let p = p.to_radians();
        BOX.gm() * (1.0 - p.cos()) + 0.5 * BOX.bm() * (1.0 / p.cos() + p.cos() - 2.0)
    };
    let phir = phi0 - phi1;
    let a = lw2 * (phi_lw2 - phir).to_radians() - (f(phi_lw2) - f(phir));
    let b = f(50.0) - f(phi_lw2) - lw2 * (50.0 - phi_lw2).to_radians();
    assert!((d.phi0_deg.unwrap() - phi0).abs() < 1e-5);
    assert!(
        (d.area_a_mrad.unwrap() - a).abs() < 1e-5,
        "{:?} {a}",
        d.area_a_mrad
    );
    assert!((d.area_b_mrad.unwrap() - b).abs() < 1e-5);
    assert_eq!(d.phic_deg, None);
    assert!(d.outside_empirical_range);
    assert!(d.empirical_range_notes[0].contains("B/d"));
    assert!(matches!(e.pass, Verdict::NeedsAlternativeAssessment { .. }));
    assert!(!e.pass.passed());
}

#[test]
fn long_roll_period_and_kg_ratio_are_flagged() {
    let c = sine(0.8, 2.0);
    let mut inp = ship(&c);
    inp.roll_period_s = Some(22.0);
    inp.kg_fluid_m = D * 1.6; // KG/d − 1 = 0.6 > 0.5
    let o = rule().evaluate(&inp);
    let d = o.details.weather().unwrap();
    let notes = &d.empirical_range_notes;
    assert_eq!(notes.len(), 2, "{notes:?}");
    assert_eq!(d.s, Some(0.035));
    assert!(d.s_clamped);
    assert!(o.warnings.iter().any(|w| w.contains("table s")));
}

#[test]
fn negative_heel_is_read_from_the_curve_not_mirrored() {
    // G off the centreplane by t to starboard: GZ = a sin 2φ − t cos φ.
    let (a, t) = (0.8, 0.05);
    let gz = move |h: f64| {
        let p = h.to_radians();
        a * (2.0 * p).sin() - t * p.cos()
    };
    let c = curve_from(-60.0, 90.0, 0.25, 2.0 * a, gz);
    let e = rule().evaluate_details(&ship(&c));
    let d = &e.details;
    let g_int = |x: f64, y: f64| {
        let prim = |h: f64| -0.5 * a * (2.0 * h.to_radians()).cos() - t * h.to_radians().sin();
        prim(y) - prim(x)
    };
    let root = |l: f64, lo0: f64| {
        let (mut lo, mut hi) = (lo0, 40.0);
        for _ in 0..100 {
            let m = 0.5 * (lo + hi);
            if gz(m) < l {
                lo = m
            } else {
                hi = m
            }
        }
        lo
    };
    let h = hand();
    let lw2 = 1.5 * h.lw1;
    let phis = (t / (2.0 * a)).asin().to_degrees();
    assert!((d.phi_static_deg.unwrap() - phis).abs() < 1e-4);
    let phi0 = root(h.lw1, phis);
    let phi_lw2 = root(lw2, phi0);
    let phir = phi0 - h.phi1;
    let area_a = lw2 * (phi_lw2 - phir).to_radians() - g_int(phir, phi_lw2);
    assert!((d.phi0_deg.unwrap() - phi0).abs() < 1e-4);
    assert!((d.area_a_mrad.unwrap() - area_a).abs() < 1e-6);
    // mirroring the positive side (GZ(−φ) = −GZ(φ)) would give a visibly different area a
    let mirrored = lw2 * (phi_lw2 - phir).to_radians() - (g_int(0.0, phi_lw2) - g_int(0.0, -phir));
    assert!((mirrored - area_a).abs() > 1e-2, "{mirrored} {area_a}");
}

#[test]
fn k_factor_sources() {
    let c = sine(0.8, 2.0);
    let mut inp = ship(&c);
    inp.bilge_keel_area_m2 = 0.0;
    let d = rule().evaluate_details(&inp).details;
    assert_eq!((d.k, d.k_source), (Some(1.0), Some("round_bilge_no_keels")));
    inp.bar_keel_area_m2 = 200.0; // ratio 8.2 > 4 → end row 0.70
    let d = rule().evaluate_details(&inp).details;
    assert_eq!((d.k, d.k_clamped), (Some(0.70), true));
    inp.sharp_bilge = true;
    let d = rule().evaluate_details(&inp).details;
    assert_eq!((d.k, d.k_source), (Some(0.7), Some("sharp_bilge")));
}

#[test]
fn missing_inputs_are_not_evaluable() {
    let c = sine(0.8, 2.0);
    let mut inp = ship(&c);
    inp.windage = None;
    assert!(matches!(
        rule().evaluate(&inp).pass,
        Verdict::NotEvaluable { .. }
    ));
    // a curve that starts upright cannot give GZ at the roll-back angle
    let c0 = curve_from(0.0, 90.0, 0.5, 1.6, |h| 0.8 * (2.0 * h.to_radians()).sin());
    let e = rule().evaluate_details(&ship(&c0));
    match e.pass {
        Verdict::NotEvaluable { reason } => assert!(reason.contains("roll-back"), "{reason}"),
        v => panic!("{v:?}"),
    }
    // the wall-sided curve to 26° is too short for φ2 = 50°
    let short = wall_sided_curve(26.0);
    let mut inp = ship(&short);
    inp.roll_period_s = Some(10.0);
    assert!(matches!(
        rule().evaluate(&inp).pass,
        Verdict::NotEvaluable { .. }
    ));
}

#[test]
fn json_has_the_documented_detail_keys() {
    let c = sine(0.8, 2.0);
    let o = rule().evaluate(&ship(&c));
    let json = serde_json::to_value(&o.details).unwrap();
    for key in [
        "lw1_m",
        "lw2_m",
        "phi0_deg",
        "phi0_limit_deg",
        "phi1_deg",
        "k",
        "x1",
        "x2",
        "r",
        "s",
        "roll_period_s",
        "phi_rollback_deg",
        "phi_lw2_deg",
        "phic_deg",
        "phi2_deg",
        "area_a_mrad",
        "area_b_mrad",
        "outside_empirical_range",
    ] {
        assert!(json.get(key).is_some(), "missing {key}");
    }
    let d = o.details.weather().unwrap();
    assert_eq!(o.value, d.area_b_mrad);
    assert_eq!(o.required, d.area_a_mrad);
}
