//! One condition through the rule engine, the same way for `assess`, `kg-limit`, `report`
//! and `weather-sim`'s verdict: resolve it, solve its GZ curve on both sides, and — when a
//! weather criterion's outside-range policy is `simulated` and the ship lies outside the
//! tables — simulate the roll-back angle and hand it to the rules as an input.

use super::rollback::simulated_rollback_for;
use super::{assessment_heels_deg, condition_windage, rule_input};
use crate::hydrostatics::condition::{condition_gz, resolve, ConditionError, ResolvedCondition};
use crate::hydrostatics::gz::GzResult;
use crate::hydrostatics::model::HullModel;
use crate::rules::windage::WindageInput;
use crate::rules::{assess, ConditionAssessment, RuleSet, SimulatedRollBack};
use crate::ship::{Condition, Ship};

/// A condition resolved, its curve solved and its criteria evaluated.
pub struct EvaluatedCondition {
    pub resolved: ResolvedCondition,
    pub gz: GzResult,
    pub windage: Option<WindageInput>,
    pub assessment: ConditionAssessment,
    /// The simulated roll-back angle handed to the rules, when the policy asked for it.
    pub simulated_rollback: Option<SimulatedRollBack>,
    pub warnings: Vec<String>,
}

/// Evaluates `cond` against `rules` (the path every command's verdict takes).
pub fn evaluate_condition(
    ship: &Ship,
    hull: &HullModel,
    rules: &RuleSet,
    cond: &Condition,
) -> Result<EvaluatedCondition, ConditionError> {
    let rc = resolve(ship, hull, cond)?;
    let (r, warnings) = condition_gz(hull, cond, &rc, &assessment_heels_deg(), true)?;
    let windage = condition_windage(ship, cond, &r.upright);
    let mut input = rule_input(ship, cond, &r.curve, &r.upright, rc.kg_fluid_m, windage);
    if rules.needs_simulated_rollback(&input) {
        input.simulated_rollback = Some(simulated_rollback_for(
            ship, cond, rules, &input, &r.upright,
        ));
    }
    let assessment = assess(rules, &input);
    let simulated_rollback = input.simulated_rollback.take();
    Ok(EvaluatedCondition {
        resolved: rc,
        gz: r,
        windage,
        assessment,
        simulated_rollback,
        warnings,
    })
}
