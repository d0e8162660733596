//! Loll and capsize upright, on the box (analytic) and on the S175 with a raised KG.
//!
//! Wall-sided box: GZ = sin φ·(GM + ½·BM·tan²φ) while the waterline cuts both sides; with
//! GM = KM − KG < 0 its positive root is tan φ_L = √(2·(KG − KM)/BM). Beyond the wall-sided
//! range the reference is the 2-D section clipped by the waterline. The criteria of a lolling
//! ship are measured from φ_L (areas from φ_L to φ_L + 30°, the heel of maximum GZ counted
//! from φ_L), the GM criterion fails; a ship with no positive GZ capsizes upright and fails
//! every criterion, with that reason.

mod common;

use common::{box_section_gz, box_with_kg, intact, json, root, ship, stdout};
use intact::assessment::assess_ship;
use intact::hydrostatics::condition::{condition_gz, hull_model, resolve};
use intact::hydrostatics::curve::{LollStatus, VanishingStatus};
use intact::rules::{load_rule_set, Verdict};
use intact::ship::load_ship;

const B: f64 = 20.0;
const D: f64 = 10.0;
const T: f64 = 5.0;
const KG: f64 = 9.5;

fn bm() -> f64 {
    B * B / (12.0 * T)
}

fn km() -> f64 {
    T / 2.0 + bm()
}

/// Angle of loll of the wall-sided box, degrees.
fn loll_deg() -> f64 {
    (2.0 * (KG - km()) / bm()).sqrt().atan().to_degrees()
}

fn reference_gz(h_deg: f64) -> f64 {
    box_section_gz(B, D, B * T, KG, h_deg.to_radians())
}

/// Simpson's rule on the 2-D reference, m·rad.
fn reference_area(from_deg: f64, to_deg: f64) -> f64 {
    let n = 600;
    let h = (to_deg - from_deg) / f64::from(n);
    let mut s = reference_gz(from_deg) + reference_gz(to_deg);
    for i in 1..n {
        let w = if i % 2 == 1 { 4.0 } else { 2.0 };
        s += w * reference_gz(from_deg + h * f64::from(i));
    }
    (s * h / 3.0).to_radians()
}

#[test]
fn the_box_lolls_at_the_wall_sided_angle() {
    let path = box_with_kg(KG, "loll-angle");
    let s = load_ship(&path).unwrap();
    let hull = hull_model(&s);
    let c = s.condition("design").unwrap();
    let rc = resolve(&s, &hull, c).unwrap();
    let heels: Vec<f64> = (0..=90).map(f64::from).collect();
    let (r, _) = condition_gz(&hull, c, &rc, &heels, true).unwrap();
    let cv = &r.curve;
    assert!((cv.gm_m - (km() - KG)).abs() < 1e-9);
    assert_eq!(cv.loll_status, LollStatus::Loll);
    let phi = loll_deg();
    // Wall-sided up to deck-edge immersion and bilge emergence at atan(2T/B) = 26.57°.
    assert!(phi < (2.0 * T / B).atan().to_degrees());
    let got = cv.angle_of_loll_deg.unwrap();
    assert!((got - phi).abs() < 1e-5, "loll {got}° vs {phi}°");
    // The vanishing angle is the root beyond the maximum, not the loll angle.
    assert_eq!(cv.angle_vanishing_status, VanishingStatus::Found);
    assert!(cv.angle_vanishing_deg.unwrap() > cv.angle_max_gz_deg);
    // The text says so.
    let o = intact(&["gz", path.to_str().unwrap(), "--condition", "design"]);
    assert!(o.status.success());
    let t = stdout(&o);
    assert!(
        t.contains(&format!("angle of loll          {phi:.2}°")),
        "{t}"
    );
}

#[test]
fn the_lolling_box_is_assessed_from_its_loll_angle() {
    let path = box_with_kg(KG, "loll-assess");
    let s = load_ship(&path).unwrap();
    let rules = load_rule_set(&root().join("rules/default.toml")).unwrap();
    let a = assess_ship(&s, &rules, &["design".into()]).unwrap();
    let c = &a.conditions[0];
    assert!(!c.pass);
    let phi = loll_deg();
    let find = |id: &str| c.criteria.iter().find(|r| r.id == id).unwrap();
    // IS Code 2.2.1 a: the area "from 0° to 30°" is taken from φ_L to φ_L + 30°.
    let a30 = find("IS2008-A2.2.1-a");
    let want = reference_area(phi, phi + 30.0);
    assert!(
        (a30.value.unwrap() - want).abs() < 2e-4,
        "area {} vs {want}",
        a30.value.unwrap()
    );
    assert!(a30.warnings.iter().any(|w| w.contains("angle of loll")));
    // 2.2.3: the heel of maximum GZ counted from φ_L (golden section on the reference).
    let (mut lo, mut hi) = (phi, 60.0f64);
    for _ in 0..200 {
        let (m1, m2) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
        if reference_gz(m1) < reference_gz(m2) {
            lo = m1;
        } else {
            hi = m2;
        }
    }
    let amax = find("IS2008-A2.2.3");
    assert!(
        (amax.value.unwrap() - (lo - phi)).abs() < 0.02,
        "{} vs {}",
        amax.value.unwrap(),
        lo - phi
    );
    // 2.2.4: GM fails, saying why.
    let gm = find("IS2008-A2.2.4");
    match &gm.verdict {
        Verdict::Fail { reason: Some(r) } => assert!(r.contains("lolls"), "{r}"),
        v => panic!("{v:?}"),
    }
    // The JSON says loll beside the angle, and the criteria's curve is the absolute one.
    let v = json(&intact(&["assess", path.to_str().unwrap(), "--json"]));
    let g = &v["conditions"][0]["gz"];
    assert_eq!(g["loll_status"], "loll");
    assert!((g["angle_of_loll_deg"].as_f64().unwrap() - phi).abs() < 1e-5);
    assert_eq!(g["angles_from_deg"], 0.0);
}

#[test]
fn a_box_with_no_positive_gz_capsizes_upright() {
    let path = box_with_kg(13.0, "loll-capsize");
    let s = load_ship(&path).unwrap();
    let rules = load_rule_set(&root().join("rules/default.toml")).unwrap();
    let a = assess_ship(&s, &rules, &[]).unwrap();
    let c = &a.conditions[0];
    assert_eq!(c.gz.loll_status, LollStatus::CapsizesUpright);
    assert_eq!(c.gz.angle_vanishing_status, VanishingStatus::NoPositiveGz);
    assert!(c.gz.angle_vanishing_deg.is_none() && c.gz.angle_of_loll_deg.is_none());
    for r in &c.criteria {
        match &r.verdict {
            Verdict::Fail { reason: Some(w) } => assert!(w.contains("capsizes upright"), "{w}"),
            v => panic!("{}: {v:?}", r.id),
        }
    }
    let o = intact(&[
        "gz",
        path.to_str().unwrap(),
        "--condition",
        "design",
        "--json",
    ]);
    let v = json(&o);
    assert_eq!(v["loll_status"], "capsizes_upright");
    assert_eq!(v["angle_vanishing_status"], "no_positive_gz");
    assert!(v["angle_vanishing_deg"].is_null());
    let t = stdout(&intact(&["assess", path.to_str().unwrap()]));
    assert!(t.contains("the ship capsizes upright"), "{t}");
}

/// The S175 with KG 0.05 m above its design KM lolls: GZ is zero at the reported angle (an
/// independent solve at exactly that heel), negative just before it and positive after.
#[test]
fn the_s175_with_raised_kg_lolls() {
    let base = load_ship(&ship("s175")).unwrap();
    let hull = hull_model(&base);
    let mut c = base.condition("design").unwrap().clone();
    let rc0 = resolve(&base, &hull, &c).unwrap();
    let heels: Vec<f64> = (0..=90).map(f64::from).collect();
    let (r0, _) = condition_gz(&hull, &c, &rc0, &heels, true).unwrap();
    let km = rc0.kg_fluid_m + r0.curve.gm_m;
    c.kg_m = km + 0.05;
    let rc = resolve(&base, &hull, &c).unwrap();
    let (r, _) = condition_gz(&hull, &c, &rc, &heels, true).unwrap();
    // KM moves a little with the trim that the new KG brings.
    let gm = r.curve.gm_m;
    assert!((gm + 0.05).abs() < 0.01, "GM {gm}");
    assert_eq!(r.curve.loll_status, LollStatus::Loll);
    let phi = r.curve.angle_of_loll_deg.unwrap();
    let at = |h: &[f64]| condition_gz(&hull, &c, &rc, h, true).unwrap().0;
    let g = at(&[0.0, phi - 0.5, phi, phi + 0.5]);
    assert!(
        g.points[2].gz_m.abs() < 1e-5,
        "GZ at loll {}",
        g.points[2].gz_m
    );
    assert!(g.points[1].gz_m < 0.0 && g.points[3].gz_m > 0.0);
    // Near upright the S175 is close to wall-sided: tan φ_L ≈ √(2·(KG − KM)/BM).
    let bm = r.upright.bmt_m;
    let wall = (-2.0 * gm / bm).sqrt().atan().to_degrees();
    assert!(
        (phi - wall).abs() < 0.1 * wall,
        "loll {phi}° vs wall-sided {wall}°"
    );
}
