//! What a criterion is evaluated on: the condition's GZ curve and the particulars the
//! criteria read (IS Code 2008 Part A 2.2, 2.3.4 symbols).

use super::angle::AngleContext;
use super::outside_range::SimulatedRollBack;
use super::windage::WindageInput;
use crate::hydrostatics::curve::VanishingStatus;
use crate::hydrostatics::GzCurve;

/// One loading condition as the criteria see it. All GM and KG are free-surface corrected
/// unless named otherwise; drafts are mean moulded drafts.
#[derive(Debug, Clone)]
pub struct AssessmentInput<'a> {
    /// Condition name (used in the assessment).
    pub name: &'a str,
    /// One curve over negative and positive heels (e.g. −40°..90°), GZ at negative heels
    /// computed by the engine (not mirrored) so a transverse G offset is honoured.
    pub curve: &'a GzCurve,
    pub displacement_t: f64,
    /// Mean moulded draft d (m).
    pub draft_m: f64,
    /// KG corrected for free surface (m above baseline).
    pub kg_fluid_m: f64,
    /// Solid KG, needed only when a rule asks for it (weather `og_kg = "solid"`).
    pub kg_solid_m: Option<f64>,
    /// Upright GM0 corrected for free surface (m).
    pub gm0_m: f64,
    /// Moulded breadth B (m).
    pub breadth_m: f64,
    /// Waterline length Lwl (m).
    pub lwl_m: f64,
    /// Block coefficient CB.
    pub cb: f64,
    /// Total bilge-keel area, both sides (m²).
    pub bilge_keel_area_m2: f64,
    /// Lateral projected area of a bar keel (m²).
    pub bar_keel_area_m2: f64,
    pub sharp_bilge: bool,
    /// Lateral windage above the waterline at this condition's draft.
    pub windage: Option<WindageInput>,
    /// Measured natural roll period; when `None` the IS Code 2.3.4 formula is used.
    pub roll_period_s: Option<f64>,
    pub deck_edge_immersion_deg: Option<f64>,
    /// `None` = the ship has no unprotected openings.
    pub downflooding_deg: Option<f64>,
    pub service_speed_kn: Option<f64>,
    /// Heeling moment of passengers crowding to one side (t·m).
    pub passenger_crowding_moment_tm: Option<f64>,
    /// The simulated roll-back angle, supplied by the assessment layer when a weather
    /// criterion's outside-range policy is `simulated` and the ship is outside the tables.
    pub simulated_rollback: Option<SimulatedRollBack>,
}

impl AssessmentInput<'_> {
    /// The named angles used by angle expressions.
    pub fn angle_context(&self) -> AngleContext {
        AngleContext {
            flooding_deg: self.downflooding_deg,
            deck_edge_deg: self.deck_edge_immersion_deg,
            // No positive GZ: no range of stability, the vanishing angle is 0 (not +∞).
            vanishing_deg: match self.curve.angle_vanishing_status {
                VanishingStatus::NoPositiveGz => Some(0.0),
                _ => self.curve.angle_vanishing_deg,
            },
            max_gz_deg: Some(self.curve.angle_max_gz_deg).filter(|a| a.is_finite()),
        }
    }

    /// Lowest and highest heel of the curve (deg).
    pub fn curve_range_deg(&self) -> (f64, f64) {
        let h = &self.curve.heel_deg;
        (h[0], h[h.len() - 1])
    }
}
