//! Lateral windage for the wind heeling lever (IS Code 2008 Part A 2.3.2): the projected
//! area above the waterline, its centroid, and the reference point of the lever Z. The area
//! and centroid at a condition's waterline come from the ship (`ship::windage`).

use serde::Serialize;

pub use crate::ship::windage::WindageSource;

/// Where the lever Z is measured to (Part A 2.3.2: either is allowed; the report says which).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(tag = "to", rename_all = "snake_case")]
pub enum LeverReference {
    /// Approximation: a point at half the mean draft.
    HalfDraft,
    /// Centre of the underwater lateral area, `depth_below_wl_m` below the waterline.
    UnderwaterCentroid { depth_below_wl_m: f64 },
}

/// Windage at the condition's draft.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct WindageInput {
    /// Projected lateral area A above the waterline, ship and deck cargo (m²).
    pub area_m2: f64,
    /// Height of the centroid of A above the waterline (m).
    pub centroid_above_wl_m: f64,
    pub lever_reference: LeverReference,
    /// Where A and the centroid come from.
    pub source: WindageSource,
}

impl WindageInput {
    /// The lever Z (m) for a mean draft `draft_m`.
    pub fn lever_z_m(&self, draft_m: f64) -> f64 {
        self.centroid_above_wl_m
            + match self.lever_reference {
                LeverReference::HalfDraft => 0.5 * draft_m,
                LeverReference::UnderwaterCentroid { depth_below_wl_m } => depth_below_wl_m,
            }
    }

    /// Short name of the lever reference, for reports.
    pub fn reference_name(&self) -> &'static str {
        match self.lever_reference {
            LeverReference::HalfDraft => "half the mean draft",
            LeverReference::UnderwaterCentroid { .. } => "centre of the underwater lateral area",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lever_to_half_draft_or_underwater_centroid() {
        let w = WindageInput {
            area_m2: 500.0,
            centroid_above_wl_m: 2.5,
            lever_reference: LeverReference::HalfDraft,
            source: WindageSource::Given,
        };
        assert_eq!(w.lever_z_m(5.0), 5.0);
        let u = WindageInput {
            lever_reference: LeverReference::UnderwaterCentroid {
                depth_below_wl_m: 2.2,
            },
            ..w
        };
        assert!((u.lever_z_m(5.0) - 4.7).abs() < 1e-12);
    }
}
