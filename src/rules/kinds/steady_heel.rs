//! Kind `max_steady_heel`: the condition's static heel (GZ = 0 nearest upright, e.g. from a
//! transverse G offset or a heeling cargo shift already in the curve) at most a limit.

use super::eval_angle;
use crate::rules::angle::AngleExpr;
use crate::rules::crossing::static_heel_deg;
use crate::rules::error::RuleError;
use crate::rules::input::AssessmentInput;
use crate::rules::result::{CriterionDetails, Outcome};
use crate::rules::source::Params;
use serde::Serialize;

pub const KIND: &str = "max_steady_heel";
pub const KEYS: &[&str] = &["max_deg"];
const UNIT: &str = "deg";

/// What the criterion reports beside the heel: the signed static heel (negative: to port).
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct SteadyHeelDetails {
    pub static_heel_deg: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SteadyHeelRule {
    pub max_deg: AngleExpr,
}

impl SteadyHeelRule {
    pub(crate) fn parse(p: &Params) -> Result<Self, RuleError> {
        Ok(Self {
            max_deg: p.angle("max_deg")?,
        })
    }

    pub fn evaluate(&self, input: &AssessmentInput) -> Outcome {
        let limit = match eval_angle(&self.max_deg, "max_deg", input, UNIT) {
            Ok(v) => v,
            Err(o) => return *o,
        };
        match static_heel_deg(input.curve) {
            Some(h) => Outcome::maximum(
                h.abs(),
                limit,
                UNIT,
                CriterionDetails::SteadyHeel(SteadyHeelDetails { static_heel_deg: h }),
            ),
            None => Outcome::not_evaluable(
                UNIT,
                "GZ does not return to zero on the side of the list within the computed curve",
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::kinds::testing::{curve_from, input_for};

    #[test]
    fn listed_sine_curve() {
        // GZ = a sin 2φ − t cos φ (G off the centreplane by t to starboard): zero where
        // 2a sin φ = t → φ = asin(t/2a)
        let (a, t) = (0.5, 0.2);
        let c = curve_from(-60.0, 90.0, 0.5, 2.0 * a, |h| {
            let p = h.to_radians();
            a * (2.0 * p).sin() - t * p.cos()
        });
        let exact = (t / (2.0 * a)).asin().to_degrees();
        let r = SteadyHeelRule {
            max_deg: AngleExpr::degrees(12.0),
        };
        let o = r.evaluate(&input_for(&c));
        assert!(
            (o.value.unwrap() - exact).abs() < 1e-4,
            "{:?} {exact}",
            o.value
        );
        assert!(o.pass.passed());
        let r = SteadyHeelRule {
            max_deg: AngleExpr::degrees(11.0),
        };
        assert!(!r.evaluate(&input_for(&c)).pass.passed());
    }

    #[test]
    fn box_barge_with_transverse_g_offset() {
        // wall-sided box with G 0.3 m to starboard: GZ = GZ_ws(φ) − 0.3 cos φ; the list solves
        // tan φ (GM + ½ BM tan² φ) = 0.3, found here by bisection on the closed form
        use crate::rules::kinds::testing::BOX;
        let t = 0.3;
        let c = curve_from(-26.0, 26.0, 0.25, BOX.gm(), |h| {
            BOX.gz(h) - t * h.to_radians().cos()
        });
        let (mut lo, mut hi) = (0.0f64, 20.0f64);
        for _ in 0..100 {
            let m = 0.5 * (lo + hi);
            let p = m.to_radians();
            if p.tan() * (BOX.gm() + 0.5 * BOX.bm() * p.tan().powi(2)) < t {
                lo = m
            } else {
                hi = m
            }
        }
        let o = SteadyHeelRule {
            max_deg: AngleExpr::degrees(5.0),
        }
        .evaluate(&input_for(&c));
        assert!((o.value.unwrap() - lo).abs() < 1e-5, "{:?} {lo}", o.value);
        let CriterionDetails::SteadyHeel(d) = &o.details else {
            panic!("{:?}", o.details)
        };
        assert!(d.static_heel_deg > 0.0);
    }
}
