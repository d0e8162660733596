//! Kind `initial_gm`: upright GM0, corrected for free surface, at least a minimum
//! (IS Code 2008 Part A 2.2.4).

use crate::rules::error::RuleError;
use crate::rules::input::AssessmentInput;
use crate::rules::result::{CriterionDetails, Outcome};
use crate::rules::source::Params;
use serde::Serialize;

pub const KIND: &str = "initial_gm";
pub const KEYS: &[&str] = &["min_m"];

/// What the criterion reports beside GM0: the free-surface corrected KG it rests on.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct InitialGmDetails {
    pub kg_fluid_m: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct InitialGmRule {
    pub min_m: f64,
}

impl InitialGmRule {
    pub(crate) fn parse(p: &Params) -> Result<Self, RuleError> {
        Ok(Self {
            min_m: p.non_negative("min_m")?,
        })
    }

    pub fn evaluate(&self, input: &AssessmentInput) -> Outcome {
        if !input.gm0_m.is_finite() {
            return Outcome::not_evaluable("m", "GM0 is not a finite number");
        }
        Outcome::minimum(
            input.gm0_m,
            self.min_m,
            "m",
            CriterionDetails::InitialGm(InitialGmDetails {
                kg_fluid_m: input.kg_fluid_m,
            }),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::kinds::testing::{input_for, wall_sided_curve, BOX};

    #[test]
    fn box_gm_is_kb_plus_bm_minus_kg() {
        let c = wall_sided_curve(20.0);
        let o = InitialGmRule { min_m: 0.15 }.evaluate(&input_for(&c));
        // KB 2.5 + BM 20²/(12·5) − KG 6 = 3.1667
        assert!((o.value.unwrap() - (2.5 + 400.0 / 60.0 - 6.0)).abs() < 1e-12);
        assert!((o.margin.unwrap() - (BOX.gm() - 0.15)).abs() < 1e-12);
        assert!(o.pass.passed());
        assert!(!InitialGmRule { min_m: 3.2 }
            .evaluate(&input_for(&c))
            .pass
            .passed());
    }
}
