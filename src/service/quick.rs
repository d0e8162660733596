//! The synchronous results: `assess` exactly as `intact assess --json` prints it, and the
//! rule set a request names.

use super::error::{chain_text, ApiError};
use crate::assessment::assessed::assessed;
use crate::progress::Silent;
use crate::rules::builtin::{self, BuiltinKind};
use crate::rules::RuleSet;
use serde::Deserialize;
use std::path::Path;

/// The body of `POST /api/v1/ships/{id}/assess`.
#[derive(Debug, Clone, Default, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AssessRequest {
    /// A built-in criteria rule set (`intact rules list`), e.g. `default`; none: the default.
    pub rules: Option<String>,
    /// One condition of the ship file; none: every condition.
    pub condition: Option<String>,
}

/// The built-in criteria rule set `name` (none: the default), as `--rules builtin:NAME`.
pub fn rule_set(name: Option<&str>) -> Result<RuleSet, ApiError> {
    let b = builtin::find(name.unwrap_or(builtin::DEFAULT)).map_err(|_| {
        ApiError::bad(format!(
            "rules {:?}: no built-in rule set of that name; built in: {}",
            name.unwrap_or_default(),
            builtin::names().join(", ")
        ))
    })?;
    if b.kind != BuiltinKind::Criteria {
        return Err(ApiError::bad(format!(
            "rules {:?}: not a criteria rule set",
            b.name
        )));
    }
    b.rule_set().map_err(|e| ApiError::internal(chain_text(&e)))
}

/// `intact assess --json [--rules builtin:R] [--condition C] ship.toml`'s standard output.
pub fn assess_json(ship_path: &Path, req: &AssessRequest) -> Result<String, ApiError> {
    let rules = rule_set(req.rules.as_deref())?;
    let a = assessed(
        ship_path,
        &rules,
        vec![],
        req.condition.as_deref(),
        None,
        &Silent,
    )
    .map_err(|e| ApiError::bad(chain_text(&e)))?;
    crate::report::json::assess_json_text(&a.warnings, &a.assessment).map_err(ApiError::internal)
}
