//! The balance on the box against its 2-D section (fixed-trim GZ from 0° to 90°, KN at every
//! heel), and on the S175 the range of LCG the hull can balance upright and the deck
//! immersion a condition must allow. (Fixed-trim GZ and KN from light ship to the deepest
//! draft on every sample are in `properties.rs`.)
//!
//! Expectations come from an independent 2-D reference (the box section clipped by the
//! waterline) and from the geometry of the hull's ends and deck.

mod common;

use common::{box_section_centroid, box_section_gz, first_condition_curve, sample_copy, ship};
use intact::hydrostatics::condition::{condition_gz, hull_model, resolve};
use intact::hydrostatics::equilibrium::{EquilibriumError, Target};
use intact::hydrostatics::pose_check::{check_upright, deck_margin, end_drafts};
use intact::hydrostatics::reach::{lcg_reach, upright_in_hull};
use intact::hydrostatics::table::kn_cross_curves;
use intact::ship::load_ship;
use nalgebra::Point3;

/// The box loaded at mid-length floats level: at fixed trim its GZ is that of the 2-D
/// section at every heel, past deck-edge immersion and bilge emergence up to 90°.
#[test]
fn fixed_trim_box_matches_the_section_reference_0_to_90() {
    let r = first_condition_curve(&ship("box-barge"), false);
    // Design: 10 250 t in 1.025 t/m³ → 10 000 m³, area 100 m² per metre; KG 6 m.
    for p in &r.points {
        let expect = box_section_gz(20.0, 10.0, 100.0, 6.0, p.heel_deg.to_radians());
        assert!(
            (p.gz_m - expect).abs() < 1e-6,
            "{}°: {} vs {expect}",
            p.heel_deg,
            p.gz_m
        );
    }
}

/// Box KN with G at the keel against the 2-D section at every heel and displacement from
/// light to 0.95 of the capacity.
#[test]
fn box_kn_matches_the_section_reference() {
    let s = load_ship(&ship("box-barge")).unwrap();
    let hull = hull_model(&s);
    let disps: Vec<f64> = [1000.0, 4000.0, 10250.0, 16000.0, 19475.0].to_vec();
    let heels: Vec<f64> = (0..=18).map(|i| 5.0 * f64::from(i)).collect();
    let t = kn_cross_curves(&hull, &disps, &heels, 1.025, None).unwrap();
    for row in &t.rows {
        assert!((row.lcg_m - 50.0).abs() < 1e-9);
        let area = row.displacement_t / 1.025 / 100.0;
        for (h, kn) in t.heel_deg.iter().zip(&row.kn_m) {
            let (yb, _) = box_section_centroid(20.0, 10.0, area, h.to_radians());
            assert!(
                (kn + yb).abs() < 1e-6,
                "{} t, {h}°: {kn} vs {}",
                row.displacement_t,
                -yb
            );
        }
    }
}

/// The S175 at its design displacement and KG balances upright for LCGs in a range whose
/// ends put the waterline on the deck (or the keel) at a perpendicular: just inside, the
/// balance is found and touches that limit; just outside, it is refused with the distance.
#[test]
fn s175_lcg_reach_brackets_the_balance() {
    let s = load_ship(&ship("s175")).unwrap();
    let hull = hull_model(&s);
    let c = &s.conditions[0];
    let rc = resolve(&s, &hull, c).unwrap();
    let target = |lcg: f64| Target {
        volume_m3: rc.loading.displacement_t / rc.loading.water_density_t_m3,
        gravity: Point3::new(lcg, 0.0, rc.kg_fluid_m),
    };
    let r = lcg_reach(&hull, &target(c.lcg_m), false).unwrap();
    assert!(r.lcg_aft_m < c.lcg_m && c.lcg_m < r.lcg_fwd_m, "{r:?}");
    for (lcg, inside) in [
        (r.lcg_fwd_m - 0.01, true),
        (r.lcg_fwd_m + 0.01, false),
        (r.lcg_aft_m + 0.01, true),
        (r.lcg_aft_m - 0.01, false),
    ] {
        match upright_in_hull(&hull, &target(lcg), false) {
            Ok(e) => {
                assert!(inside, "LCG {lcg} balanced outside the reach");
                check_upright(&hull, &e.position, &e.integrals, false).unwrap();
                let (aft, fwd) = end_drafts(&hull, &e.position);
                // A limit is within a few centimetres (1 cm of LCG ≈ 1 cm·Δ/MCT of trim).
                let margin = [aft, fwd, deck_margin(&hull, &e.position).0]
                    .into_iter()
                    .fold(f64::INFINITY, f64::min);
                assert!(margin < 0.1, "LCG {lcg}: {aft} / {fwd}");
            }
            Err(EquilibriumError::LcgOutOfReach(o)) => {
                assert!(!inside, "LCG {lcg} refused inside the reach: {o}");
                let dist = (lcg - o.lcg_max_m).max(o.lcg_min_m - lcg);
                assert!((dist - 0.01).abs() < 1e-6);
            }
            Err(e) => panic!("LCG {lcg}: {e}"),
        }
    }
    // The defect of the issue: LCG 120 m is refused with its distance to the range.
    let e = upright_in_hull(&hull, &target(120.0), false).unwrap_err();
    let msg = e.to_string();
    let want = format!("{:.3} m forward of the LCB range", 120.0 - r.lcg_fwd_m);
    assert!(msg.contains(&want), "{msg}");
}

/// A condition given by a draft and trim that put the waterline above the deck at the FP is
/// refused, unless the ship file says that is intended (`deck_immersion_allowed = true`).
#[test]
fn deck_immersion_at_an_end_needs_the_condition_to_say_so() {
    for allowed in [false, true] {
        let p = sample_copy("s175", &format!("deck-{allowed}"), |t| {
            let t = t.replacen("draft = 9.5 ", "draft = 9.5\ntrim = 14.0 ", 1);
            if allowed {
                t.replacen("kg = 9.55", "kg = 9.55\ndeck_immersion_allowed = true", 1)
            } else {
                t
            }
        });
        let s = load_ship(&p).unwrap();
        let hull = hull_model(&s);
        let c = s.condition("design").unwrap();
        assert_eq!(c.deck_immersion_allowed, allowed);
        match resolve(&s, &hull, c) {
            Ok(rc) => {
                assert!(allowed);
                // The given draft and trim (16.5 m at the FP) fix the displacement; the
                // curve is then computed from the free-trim balance.
                condition_gz(&hull, c, &rc, &[0.0, 10.0, 20.0], true).unwrap();
            }
            Err(e) => {
                assert!(!allowed, "{e}");
                assert!(e.to_string().contains("above the top of the hull"), "{e}");
            }
        }
    }
}
