//! Kind `angle_of_max_gz`: the heel of maximum GZ is at least a minimum angle
//! (IS Code 2008 Part A 2.2.3).

use super::eval_angle;
use crate::rules::angle::AngleExpr;
use crate::rules::error::RuleError;
use crate::rules::input::AssessmentInput;
use crate::rules::result::{CriterionDetails, Outcome, Verdict};
use crate::rules::source::Params;
use serde::Serialize;

pub const KIND: &str = "angle_of_max_gz";
pub const KEYS: &[&str] = &["min_deg"];
const UNIT: &str = "deg";

/// What the criterion reports beside the angle: the largest GZ and the minimum's expression.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct AngleOfMaxGzDetails {
    pub max_gz_m: f64,
    pub min_expr: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct AngleOfMaxGzRule {
    pub min_deg: AngleExpr,
}

impl AngleOfMaxGzRule {
    pub(crate) fn parse(p: &Params) -> Result<Self, RuleError> {
        Ok(Self {
            min_deg: p.angle("min_deg")?,
        })
    }

    pub fn evaluate(&self, input: &AssessmentInput) -> Outcome {
        let min = match eval_angle(&self.min_deg, "min_deg", input, UNIT) {
            Ok(v) => v,
            Err(o) => return *o,
        };
        let c = input.curve;
        if !c.angle_max_gz_deg.is_finite() {
            return Outcome::not_evaluable(UNIT, "the curve has no positive heels");
        }
        let (_, end) = input.curve_range_deg();
        let details = CriterionDetails::AngleOfMaxGz(AngleOfMaxGzDetails {
            max_gz_m: c.max_gz_m,
            min_expr: self.min_deg.text().to_string(),
        });
        let mut o = Outcome::minimum(c.angle_max_gz_deg, min, UNIT, details);
        if !o.pass.passed() && (c.angle_max_gz_deg - end).abs() < 1e-6 {
            o.pass = Verdict::not_evaluable(format!(
                "GZ is largest at the end of the computed curve ({end}°)"
            ));
        }
        o
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::kinds::testing::{curve_from, input_for, sin2_curve, BOX};

    #[test]
    fn sine_curve_peaks_at_45() {
        let c = sin2_curve(0.5);
        let r = AngleOfMaxGzRule {
            min_deg: AngleExpr::degrees(25.0),
        };
        let o = r.evaluate(&input_for(&c));
        assert!((o.value.unwrap() - 45.0).abs() < 1e-2);
        assert!(o.pass.passed());
        // GZ = a sin 4φ peaks at 22.5° → fails 25°
        let c = curve_from(-30.0, 45.0, 0.5, 2.0, |h| {
            0.5 * (4.0 * h.to_radians()).sin()
        });
        let o = r.evaluate(&input_for(&c));
        assert!((o.value.unwrap() - 22.5).abs() < 1e-2);
        assert_eq!(o.pass, Verdict::Fail { reason: None });
    }

    #[test]
    fn wall_sided_box_rises_to_the_end_of_its_curve() {
        // the wall-sided GZ grows up to deck-edge immersion: its maximum is the curve's end
        let c = crate::rules::kinds::testing::wall_sided_curve(26.0);
        assert!(BOX.gz(26.0) > BOX.gz(25.9));
        let pass = AngleOfMaxGzRule {
            min_deg: AngleExpr::degrees(25.0),
        }
        .evaluate(&input_for(&c));
        assert!((pass.value.unwrap() - 26.0).abs() < 1e-6);
        assert!(pass.pass.passed());
        // asking for 30° cannot be decided from a curve that ends at 26° while rising
        let unknown = AngleOfMaxGzRule {
            min_deg: AngleExpr::degrees(30.0),
        }
        .evaluate(&input_for(&c));
        assert!(matches!(unknown.pass, Verdict::NotEvaluable { .. }));
    }
}
