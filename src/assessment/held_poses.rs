//! A solved case moved to another KG with every pose held: the predictor the limiting-KG
//! search brackets with before it re-solves.
//!
//! At a held pose (heel φ, trim θ, sinkage) B does not move, and the transverse earth
//! coordinate of G is `cos φ·TCG − sin φ·KG` for `R = R_y(θ)·R_x(φ)` (the trim rotation leaves
//! it alone), so GZ(KG) = GZ(KG_ref) − (KG − KG_ref)·sin φ exactly at those poses: the KN
//! values stay, GM and the roll setup (period, damping, inertia) follow KG. With free trim the poses themselves move
//! with KG (G's height enters the pitch balance once heeled), so this is a predictor only:
//! every limit it brackets is confirmed on cases re-solved at their own KG.

use super::case::{case_roll_setup, Case};
use crate::hydrostatics::GzCurve;

/// `reference` with fluid KG `kg_fluid_m` (solid KG from the free-surface moment), its poses,
/// waterline, windage and characteristic heels of deck edge and openings held.
pub fn case_at_held_poses(reference: &Case, kg_fluid_m: f64) -> Case {
    let mut c = reference.clone();
    let displacement_t = reference.resolved.loading.displacement_t;
    c.condition.kg_m = kg_fluid_m - c.condition.free_surface_moment_tm / displacement_t;
    let kg_fluid_m = c.condition.kg_fluid_m(displacement_t);
    let dk = kg_fluid_m - reference.resolved.kg_fluid_m;
    c.resolved.kg_solid_m = c.condition.kg_m;
    c.resolved.kg_fluid_m = kg_fluid_m;
    c.resolved.loading.gravity.z = kg_fluid_m;
    c.gz.upright.gmt_m = reference.gz.upright.gmt_m.map(|g| g - dk);
    c.gz.upright.gml_m = reference.gz.upright.gml_m.map(|g| g - dk);
    let sin = |h: f64| h.to_radians().sin();
    for p in &mut c.gz.points {
        p.gz_m -= dk * sin(p.heel_deg);
    }
    c.gz.curve = shifted(&reference.gz.curve, dk);
    c.roll = case_roll_setup(&c.particulars, &c.condition, &c.resolved, &c.gz.upright);
    c
}

/// `curve` with KG raised by `dk` at its poses: GZ − dk·sin φ, KN unchanged, GM − dk, the
/// maximum, vanishing angle and areas read from the shifted points.
fn shifted(curve: &GzCurve, dk: f64) -> GzCurve {
    let gz = curve
        .heel_deg
        .iter()
        .zip(&curve.gz_m)
        .map(|(h, g)| g - dk * h.to_radians().sin())
        .collect();
    let Ok(mut c) = GzCurve::from_samples(
        curve.heel_deg.clone(),
        gz,
        curve.gm_m - dk,
        curve.kg_m + dk,
        curve.displacement_t,
    ) else {
        // The reference curve's heels built an interpolant; the same heels build one again.
        unreachable!("the reference curve's samples are valid")
    };
    c.kn_m.clone_from(&curve.kn_m);
    c.draft_m.clone_from(&curve.draft_m);
    c.trim_m.clone_from(&curve.trim_m);
    c.free_trim = curve.free_trim;
    c.deck_edge_immersion_deg = curve.deck_edge_immersion_deg;
    c.deck_edge_immersion_status = curve.deck_edge_immersion_status;
    c.downflooding_deg = curve.downflooding_deg;
    c.downflooding_status = curve.downflooding_status;
    c.downflooding_opening
        .clone_from(&curve.downflooding_opening);
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assessment::ShipModel;

    /// Box barge 100 × 20 × 10 m at T = 5 m with LCG at mid-length: fore-aft symmetric, so
    /// the free trim stays zero at every heel for every KG and the poses do not move with KG.
    /// Held and re-solved cases then agree at every heel, both sides, beyond the deck edge too:
    /// GZ and KN to the solver's tolerance, GM = KMt − KG, T = 2CB/√GM, the areas.
    #[test]
    fn on_a_symmetric_box_the_held_poses_are_the_solved_ones() {
        let path =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/box-barge/ship.toml");
        let ship = crate::ship::load_ship(&path).unwrap();
        let model = ShipModel::new(&ship);
        let mut cond = ship.conditions[0].clone();
        let reference = model.case(&cond).unwrap();
        let kg = 7.25;
        let held = case_at_held_poses(&reference, kg);
        cond.kg_m = kg;
        let solved = model.case(&cond).unwrap();
        assert_eq!(held.resolved.kg_fluid_m, kg);
        assert_eq!(held.condition.kg_m, kg);
        let (gh, gs) = (
            held.upright().gmt_m.unwrap(),
            solved.upright().gmt_m.unwrap(),
        );
        assert!((gh - gs).abs() < 1e-9, "GM {gh} vs {gs}");
        assert!((gh - (2.5 + 400.0 / 60.0 - kg)).abs() < 1e-9, "GM {gh}");
        let (th, ts) = (
            held.roll.as_ref().unwrap().period.period_s,
            solved.roll.as_ref().unwrap().period.period_s,
        );
        assert!((th - ts).abs() < 1e-9, "T {th} vs {ts}");
        let (h, s) = (held.curve(), solved.curve());
        assert_eq!(h.heel_deg, s.heel_deg);
        for i in 0..h.heel_deg.len() {
            assert!(
                (h.gz_m[i] - s.gz_m[i]).abs() < 1e-7,
                "heel {}: {} vs {}",
                h.heel_deg[i],
                h.gz_m[i],
                s.gz_m[i]
            );
            assert!((h.kn_m[i] - s.kn_m[i]).abs() < 1e-7);
            assert!((held.gz.points[i].gz_m - h.gz_m[i]).abs() < 1e-12);
        }
        for (a, b) in [
            (h.area_0_30_mrad, s.area_0_30_mrad),
            (h.area_0_40_mrad, s.area_0_40_mrad),
            (h.area_30_40_mrad, s.area_30_40_mrad),
        ] {
            assert!((a.unwrap() - b.unwrap()).abs() < 1e-7, "{a:?} vs {b:?}");
        }
        assert_eq!(
            h.deck_edge_immersion_deg,
            reference.curve().deck_edge_immersion_deg
        );
    }
}
