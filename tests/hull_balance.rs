//! The balance on real hulls (S175, Wigley, DTMB 5415 when the shared data is present) and on
//! the box against its 2-D section: fixed-trim GZ from 0° to 90°, KN cross curves from light
//! ship to the deepest draft, and the range of LCG the hull can balance upright.
//!
//! Expectations come from an independent 2-D reference (the box section clipped by the
//! waterline), from the minimum-energy principle (freeing the trim can only lower the
//! righting energy: ∫₀^φ GZ_free·cos θ dφ ≤ ∫₀^φ GZ_fixed·cos θ₀ dφ at every φ, with equality
//! of GM upright), from small-angle stability (KN = KMt·sin φ + O(φ³)) and from the
//! hydrostatic table (the booklet LCG is the even-keel LCB).

mod common;

use common::{box_section_centroid, box_section_gz, dtmb_ship, ship};
use intact::hydrostatics::condition::{condition_gz, hull_model, resolve};
use intact::hydrostatics::equilibrium::{EquilibriumError, Target};
use intact::hydrostatics::gz::GzResult;
use intact::hydrostatics::pose_check::{check_upright, deck_margin, end_drafts};
use intact::hydrostatics::reach::{lcg_reach, upright_in_hull};
use intact::hydrostatics::table::{hydrostatic_table, kn_cross_curves, LCG_DEFAULT_POLICY};
use intact::ship::load_ship;
use nalgebra::Point3;
use std::path::{Path, PathBuf};

fn curve(path: &Path, free_trim: bool) -> GzResult {
    let s = load_ship(path).unwrap();
    let hull = hull_model(&s);
    let c = s.conditions[0].clone();
    let rc = resolve(&s, &hull, &c).unwrap();
    let heels: Vec<f64> = (0..=90).map(f64::from).collect();
    condition_gz(&hull, &c, &rc, &heels, free_trim)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .0
}

fn real_hulls() -> Vec<PathBuf> {
    let mut v = vec![ship("s175"), ship("wigley")];
    v.extend(dtmb_ship("balance"));
    v
}

/// Fixed-trim GZ solves at every heel from 0° to 90° (it failed at 5° on the S175, 3° on the
/// DTMB and 40° on the Wigley), holds the upright trim, and never gives more righting
/// energy to the free-trim curve than to the fixed one.
#[test]
fn fixed_trim_gz_0_to_90_on_real_hulls() {
    for path in real_hulls() {
        let name = path.display().to_string();
        let fixed = curve(&path, false);
        let free = curve(&path, true);
        let t0 = fixed.upright.trim_m;
        for p in &fixed.points {
            assert!(
                (p.trim_m - t0).abs() < 1e-9,
                "{name} {}°: trim {}",
                p.heel_deg,
                p.trim_m
            );
            let v = fixed.upright.volume_m3;
            assert!(
                p.residual_volume_m3.abs() <= 1e-9 * v,
                "{name} {}°",
                p.heel_deg
            );
        }
        let (cf, cx) = (&free.curve, &fixed.curve);
        // Same upright state, hence the same initial slope.
        assert!((cf.gm_m - cx.gm_m).abs() < 1e-9, "{name}");
        let slope = |c: &intact::hydrostatics::GzCurve| c.gz_at_deg(1.0).unwrap();
        assert!((slope(cf) - slope(cx)).abs() < 1e-4, "{name}");
        // Energy: ∫ GZ·cos θ from 0 to φ, free ≤ fixed (cos θ from the solved trims).
        let lpp = load_ship(&path).unwrap().particulars.lpp_m;
        let energy = |r: &GzResult, upto: usize| -> f64 {
            let f: Vec<f64> = r
                .points
                .iter()
                .map(|p| p.gz_m * (p.trim_m / lpp).atan().cos())
                .collect();
            // Trapezoidal rule on the 1° grid, the same for both curves.
            (1..=upto)
                .map(|i| 0.5 * (f[i - 1] + f[i]) * 1f64.to_radians())
                .sum()
        };
        for upto in (5..=90).step_by(5) {
            let (ef, ex) = (energy(&free, upto), energy(&fixed, upto));
            assert!(
                ef <= ex + 1e-5 * ex.abs().max(1.0),
                "{name}: free-trim energy {ef} > fixed-trim {ex} up to {upto}°"
            );
        }
    }
}

/// The box loaded at mid-length floats level: at fixed trim its GZ is that of the 2-D
/// section at every heel, past deck-edge immersion and bilge emergence up to 90°.
#[test]
fn fixed_trim_box_matches_the_section_reference_0_to_90() {
    let r = curve(&ship("box-barge"), false);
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

/// KN cross curves from light ship to the deepest draft: every row is computed (the S175
/// failed from 12 000 t without `--lcg`, the DTMB at 8 000 t), the LCG is the even-keel LCB
/// of the hydrostatic table at the row's draft, and KN ≈ KMt·sin φ at small heel.
#[test]
fn kn_light_to_deepest_on_real_hulls() {
    let mut cases = vec![(
        ship("s175"),
        (4000..=44000).step_by(4000).collect::<Vec<_>>(),
    )];
    if let Some(p) = dtmb_ship("kn") {
        cases.push((p, (1000..=17000).step_by(1000).collect()));
    }
    // 0.2°: below deck-edge immersion even at the deepest draft (0.9° on the S175).
    let heels = [0.0, 0.2, 10.0, 30.0, 60.0, 90.0];
    for (path, disps) in cases {
        let s = load_ship(&path).unwrap();
        let hull = hull_model(&s);
        let d: Vec<f64> = disps.iter().map(|&x| f64::from(x)).collect();
        let t = kn_cross_curves(&hull, &d, &heels, 1.025, None)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert_eq!(t.lcg_basis, LCG_DEFAULT_POLICY);
        assert_eq!(t.rows.len(), d.len());
        for row in &t.rows {
            let h = &hydrostatic_table(&hull, &[row.draft_m], 0.0, 1.025, None).unwrap()[0];
            let tag = format!("{} {} t", path.display(), row.displacement_t);
            assert!(
                (h.displacement_t - row.displacement_t).abs() < 1e-6,
                "{tag}"
            );
            assert!(
                (h.lcb_m - row.lcg_m).abs() < 1e-6,
                "{tag}: LCB {} vs LCG {}",
                h.lcb_m,
                row.lcg_m
            );
            assert!(row.trim_m.abs() < 1e-6, "{tag}: trim {}", row.trim_m);
            assert!(row.kn_m[0].abs() < 1e-9, "{tag}");
            let km = row.kn_m[1] / 0.2f64.to_radians().sin();
            assert!(
                (km - h.kmt_m).abs() < 0.01 * h.kmt_m,
                "{tag}: KN(2°)/sin 2° {km} vs KMt {}",
                h.kmt_m
            );
            assert!(row.kn_m.iter().all(|k| k.is_finite()), "{tag}");
        }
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
    let src = std::fs::read_to_string(ship("s175")).unwrap();
    let offsets = ship("s175").with_file_name("offsets.csv");
    let base = src
        .replace(
            "offsets = \"offsets.csv\"",
            &format!("offsets = \"{}\"", offsets.display()),
        )
        .replacen("draft = 9.5 ", "draft = 9.5\ntrim = 14.0 ", 1);
    let dir = std::env::temp_dir().join(format!("intact-deck-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for allowed in [false, true] {
        let text = if allowed {
            base.replacen("kg = 9.55", "kg = 9.55\ndeck_immersion_allowed = true", 1)
        } else {
            base.clone()
        };
        let p = dir.join(format!("ship-{allowed}.toml"));
        std::fs::write(&p, text).unwrap();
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
