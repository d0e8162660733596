//! Test fixtures: the analytic box barge and constructed curves with closed-form integrals.

use crate::hydrostatics::GzCurve;
use crate::rules::input::AssessmentInput;

/// Box barge 100 × 20 × 10 m at 5 m draft, KG 6 m (wall-sided up to deck-edge immersion,
/// atan(5/10) = 26.57°).
pub struct BoxBarge {
    pub length_m: f64,
    pub breadth_m: f64,
    pub depth_m: f64,
    pub draft_m: f64,
    pub kg_m: f64,
}

pub const BOX: BoxBarge = BoxBarge {
    length_m: 100.0,
    breadth_m: 20.0,
    depth_m: 10.0,
    draft_m: 5.0,
    kg_m: 6.0,
};

impl BoxBarge {
    pub fn bm(&self) -> f64 {
        self.breadth_m * self.breadth_m / (12.0 * self.draft_m)
    }
    pub fn gm(&self) -> f64 {
        0.5 * self.draft_m + self.bm() - self.kg_m
    }
    pub fn displacement_t(&self) -> f64 {
        1.025 * self.length_m * self.breadth_m * self.draft_m
    }
    pub fn deck_edge_deg(&self) -> f64 {
        ((self.depth_m - self.draft_m) / (0.5 * self.breadth_m))
            .atan()
            .to_degrees()
    }
    /// Wall-sided GZ = sin φ (GM + ½ BM tan² φ).
    pub fn gz(&self, phi_deg: f64) -> f64 {
        let p = phi_deg.to_radians();
        p.sin() * (self.gm() + 0.5 * self.bm() * p.tan() * p.tan())
    }
}

/// Curve from a function sampled every `step` degrees on `[lo, hi]`.
pub fn curve_from(lo: f64, hi: f64, step: f64, gm: f64, f: impl Fn(f64) -> f64) -> GzCurve {
    let n = ((hi - lo) / step).round() as usize;
    let heel: Vec<f64> = (0..=n).map(|i| lo + step * i as f64).collect();
    let gz: Vec<f64> = heel.iter().map(|h| f(*h)).collect();
    GzCurve::from_samples(heel, gz, gm, BOX.kg_m, BOX.displacement_t()).unwrap()
}

/// The box barge's wall-sided curve on `[−max, max]`, 0.25° steps.
pub fn wall_sided_curve(max_deg: f64) -> GzCurve {
    curve_from(-max_deg, max_deg, 0.25, BOX.gm(), |h| BOX.gz(h))
}

/// GZ = a·sin 2φ on −60°..90° (GM = 2a), 0.5° steps.
pub fn sin2_curve(a: f64) -> GzCurve {
    curve_from(-60.0, 90.0, 0.5, 2.0 * a, |h| {
        a * (2.0 * h.to_radians()).sin()
    })
}

/// The box barge's particulars around a given curve.
pub fn input_for(curve: &GzCurve) -> AssessmentInput<'_> {
    AssessmentInput {
        name: "box barge",
        curve,
        displacement_t: BOX.displacement_t(),
        draft_m: BOX.draft_m,
        kg_fluid_m: BOX.kg_m,
        kg_solid_m: Some(BOX.kg_m),
        gm0_m: curve.gm_m,
        breadth_m: BOX.breadth_m,
        lwl_m: BOX.length_m,
        cb: 1.0,
        bilge_keel_area_m2: 0.0,
        bar_keel_area_m2: 0.0,
        sharp_bilge: true,
        windage: None,
        roll_period_s: None,
        deck_edge_immersion_deg: Some(BOX.deck_edge_deg()),
        downflooding_deg: None,
        service_speed_kn: None,
        passenger_crowding_moment_tm: None,
        simulated_rollback: None,
    }
}
