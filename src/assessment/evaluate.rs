//! One case through the rule engine, the same way for `assess`, `kg-limit`, `report` and
//! `weather-sim`'s verdict: the case's curve and hydrostatics to the rules and — when a
//! weather criterion's outside-range policy is `simulated` and the ship lies outside the
//! tables — the simulated roll-back angle handed to the rules as an input.

use super::case::Case;
use super::rollback::simulated_rollback_for;
use crate::rules::{assess, ConditionAssessment, RuleSet, SimulatedRollBack};

/// A case's criteria evaluated.
pub struct EvaluatedCondition {
    pub assessment: ConditionAssessment,
    /// The simulated roll-back angle handed to the rules, when the policy asked for it.
    pub simulated_rollback: Option<SimulatedRollBack>,
}

/// Evaluates `case` against `rules` (the path every command's verdict takes).
pub fn evaluate_condition(rules: &RuleSet, case: &Case) -> EvaluatedCondition {
    let mut input = case.rule_input();
    if rules.needs_simulated_rollback(&input) {
        input.simulated_rollback = Some(simulated_rollback_for(case, rules, &input));
    }
    let assessment = assess(rules, &input);
    let simulated_rollback = input.simulated_rollback.take();
    EvaluatedCondition {
        assessment,
        simulated_rollback,
    }
}
