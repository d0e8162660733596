//! One assessment as `intact assess` makes it: the ship file read (tanks resolved), the
//! chosen conditions assessed, optionally the limiting-KG curve, and every warning given.
//! The command line and the service both call [`assessed`].

use super::{add_kg_limits_observed, assess_cases, Assessment, ShipModel};
use crate::hydrostatics::condition::ConditionError;
use crate::hydrostatics::tanks::{load_ship, LoadError};
use crate::progress::Progress;
use crate::rules::RuleSet;
use crate::ship::ShipError;
use std::path::Path;
use thiserror::Error;

/// An assessment with every warning it gave.
pub struct Assessed {
    pub assessment: Assessment,
    /// The rule set's warnings, then the assessment's, then the limiting-KG curve's.
    pub warnings: Vec<String>,
}

/// Why [`assessed`] gave no assessment.
#[derive(Debug, Error)]
pub enum AssessedError {
    #[error(transparent)]
    Load(#[from] LoadError),
    #[error(transparent)]
    Ship(#[from] ShipError),
    #[error(transparent)]
    Condition(#[from] ConditionError),
}

/// Assesses `condition` (default: every condition) of the ship at `ship_path` with `rules`
/// (whose own warnings are `rule_warnings`); with `kg_drafts_m`, also the limiting-KG curve
/// on the first assessed condition ([`add_kg_limits_observed`]).
pub fn assessed(
    ship_path: &Path,
    rules: &RuleSet,
    rule_warnings: Vec<String>,
    condition: Option<&str>,
    kg_drafts_m: Option<&[f64]>,
    progress: &dyn Progress,
) -> Result<Assessed, AssessedError> {
    let ship = load_ship(ship_path)?;
    let names: Vec<String> = match condition {
        Some(n) => vec![ship.condition(n)?.name.clone()],
        None => vec![],
    };
    let model = ShipModel::new(&ship);
    let cases = model.cases(&names)?;
    let mut a = assess_cases(&model, rules, &cases);
    if let Some(drafts) = kg_drafts_m {
        add_kg_limits_observed(&model, rules, &cases, drafts, &mut a, progress)?;
    }
    let warnings: Vec<String> = rule_warnings
        .into_iter()
        .chain(a.warnings.iter().cloned())
        .chain(a.kg_limits.iter().flat_map(|k| k.warnings.iter().cloned()))
        .collect();
    Ok(Assessed {
        assessment: a,
        warnings,
    })
}
