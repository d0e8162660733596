//! Kind `gz_at_or_beyond`: the largest GZ at heels from an angle on (to an optional upper
//! angle, else the end of the computed curve) is at least a minimum (IS Code 2008 Part A 2.2.2).

use super::{check_in_curve, eval_angle};
use crate::rules::angle::AngleExpr;
use crate::rules::crossing::max_on;
use crate::rules::error::RuleError;
use crate::rules::input::AssessmentInput;
use crate::rules::result::{CriterionDetails, Outcome, Verdict};
use crate::rules::source::Params;
use serde::Serialize;

pub const KIND: &str = "gz_at_or_beyond";
pub const KEYS: &[&str] = &["from_deg", "to_deg", "min_m"];
const UNIT: &str = "m";

/// What the criterion reports beside the largest GZ: the range searched and where it lies.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct GzAtOrBeyondDetails {
    pub from_deg: f64,
    pub to_deg: f64,
    pub at_deg: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct GzAtOrBeyondRule {
    pub from_deg: AngleExpr,
    /// `None`: up to the end of the computed curve.
    pub to_deg: Option<AngleExpr>,
    pub min_m: f64,
}

impl GzAtOrBeyondRule {
    pub(crate) fn parse(p: &Params) -> Result<Self, RuleError> {
        let rule = Self {
            from_deg: p.angle("from_deg")?,
            to_deg: p.opt_angle("to_deg")?,
            min_m: p.non_negative("min_m")?,
        };
        if let Some(to) = &rule.to_deg {
            p.check_order("from_deg", &rule.from_deg, "to_deg", to, true)?;
        }
        Ok(rule)
    }

    pub fn evaluate(&self, input: &AssessmentInput) -> Outcome {
        self.try_evaluate(input).unwrap_or_else(|b| *b)
    }

    fn try_evaluate(&self, input: &AssessmentInput) -> Result<Outcome, Box<Outcome>> {
        let (_, end) = input.curve_range_deg();
        let from = eval_angle(&self.from_deg, "from_deg", input, UNIT)?;
        let to = match &self.to_deg {
            Some(e) => eval_angle(e, "to_deg", input, UNIT)?.min(end),
            None => end,
        };
        if to < from {
            return Err(Box::new(Outcome::not_evaluable(
                UNIT,
                format!("no heels between {from:.3}° and {to:.3}° (curve ends at {end}°)"),
            )));
        }
        check_in_curve(input, from, to, UNIT)?;
        let m = max_on(input.curve, from, to)
            .ok_or_else(|| Box::new(Outcome::not_evaluable(UNIT, "GZ outside the curve")))?;
        let details = CriterionDetails::GzAtOrBeyond(GzAtOrBeyondDetails {
            from_deg: from,
            to_deg: to,
            at_deg: m.at_deg,
        });
        let mut o = Outcome::minimum(m.gz_m, self.min_m, UNIT, details);
        let still_rising = input.curve.slope_per_rad(to).is_some_and(|s| s > 0.0);
        if !o.pass.passed() && to >= end && (m.at_deg - end).abs() < 1e-6 && still_rising {
            o.pass = Verdict::not_evaluable(format!(
                "GZ is still rising where the computed curve ends ({end}°)"
            ));
        }
        Ok(o)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::kinds::testing::{input_for, sin2_curve, wall_sided_curve, BOX};

    #[test]
    fn largest_gz_beyond_30_on_sine_curve() {
        // a sin 2φ beyond 30° peaks at 45° with value a
        let c = sin2_curve(0.3);
        let r = GzAtOrBeyondRule {
            from_deg: AngleExpr::degrees(30.0),
            to_deg: None,
            min_m: 0.2,
        };
        let o = r.evaluate(&input_for(&c));
        assert!((o.value.unwrap() - 0.3).abs() < 1e-6);
        let CriterionDetails::GzAtOrBeyond(d) = &o.details else {
            panic!("{:?}", o.details)
        };
        assert!((d.at_deg - 45.0).abs() < 1e-2);
        assert!(o.pass.passed());
        // beyond 60° the largest is at 60°: 0.3 sin 120° = 0.2598
        let r = GzAtOrBeyondRule {
            from_deg: AngleExpr::degrees(60.0),
            to_deg: None,
            min_m: 0.26,
        };
        let o = r.evaluate(&input_for(&c));
        assert!((o.value.unwrap() - 0.3 * 120f64.to_radians().sin()).abs() < 1e-9);
        assert!(!o.pass.passed());
    }

    #[test]
    fn wall_sided_gz_at_20_and_rising_curve_end() {
        let c = wall_sided_curve(26.0);
        let r = GzAtOrBeyondRule {
            from_deg: AngleExpr::degrees(20.0),
            to_deg: Some(AngleExpr::degrees(22.0)),
            min_m: 1.0,
        };
        let o = r.evaluate(&input_for(&c));
        assert!((o.value.unwrap() - BOX.gz(22.0)).abs() < 1e-7);
        // asking more than the curve reaches while it still rises at its end
        let r = GzAtOrBeyondRule {
            from_deg: AngleExpr::degrees(20.0),
            to_deg: None,
            min_m: 5.0,
        };
        assert!(matches!(
            r.evaluate(&input_for(&c)).pass,
            Verdict::NotEvaluable { .. }
        ));
    }
}
