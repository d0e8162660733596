//! The parametric-roll stages on a resolved case: the case's hull, loading, upright
//! equilibrium and calm-water GZ curve handed to the screening and the direct 3-DOF route,
//! which lie below the assessment and do not resolve conditions themselves.

use super::case::{Case, ShipModel};
use crate::dynamics::in_waves::direct::{
    direct_sweep_observed, DirectCase, DirectComparison, DirectError, DirectInput,
};
use crate::paramroll::rules::ParamRollRules;
use crate::paramroll::screen::{screen_observed, ScreenError, ScreenInput, TimeDomainSettings};
use crate::paramroll::summary::ParamRollSummary;
use crate::progress::{Progress, Silent};

/// Screens `case` of `model`'s ship for parametric roll (Level 1, Level 2, time domain).
pub fn screen_case(
    model: &ShipModel,
    case: &Case,
    rules: &ParamRollRules,
    td: &TimeDomainSettings,
) -> Result<ParamRollSummary, ScreenError> {
    screen_case_observed(model, case, rules, td, &Silent)
}

/// [`screen_case`], telling `progress` how far the screening is.
pub fn screen_case_observed(
    model: &ShipModel,
    case: &Case,
    rules: &ParamRollRules,
    td: &TimeDomainSettings,
    progress: &dyn Progress,
) -> Result<ParamRollSummary, ScreenError> {
    let full = model.full_load_draft(case);
    screen_observed(
        &ScreenInput {
            hull: &case.hull,
            particulars: &case.particulars,
            condition: &case.condition,
            resolved: &case.resolved,
            upright: case.upright(),
            calm_gz: case.curve(),
            full_load_draft_m: full.draft_m,
            full_load_condition: &full.condition,
            roll: &case.roll,
            warnings: &case.warnings,
        },
        rules,
        td,
        progress,
    )
}

/// The direct 3-DOF model and the 1-DOF model in waves on `case`, for each run of `runs`
/// (in their order).
pub fn direct_runs(case: &Case, runs: &[DirectCase]) -> Result<Vec<DirectComparison>, DirectError> {
    direct_runs_observed(case, runs, &Silent)
}

/// [`direct_runs`], telling `progress` of each run done.
pub fn direct_runs_observed(
    case: &Case,
    runs: &[DirectCase],
    progress: &dyn Progress,
) -> Result<Vec<DirectComparison>, DirectError> {
    direct_sweep_observed(&direct_input(case), runs, progress)
}

/// What the direct route reads of `case`.
pub fn direct_input(case: &Case) -> DirectInput<'_> {
    DirectInput {
        hull: &case.hull,
        particulars: &case.particulars,
        condition: &case.condition,
        resolved: &case.resolved,
        roll: &case.roll,
        warnings: &case.warnings,
    }
}
