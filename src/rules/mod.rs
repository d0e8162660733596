//! Rule sets as data and the criterion kinds that evaluate them (IS Code 2008 Part A 2.2,
//! 2.3, 3.1). Kinds are code (`kinds/`, `weather.rs`); numbers, angle
//! limits and tables live in TOML rule files (`rules/*.toml`).

pub(crate) mod angle;
pub mod builtin;
mod crossing;
pub(crate) mod error;
pub(crate) mod evaluate;
pub(crate) mod input;
pub(crate) mod kinds;
pub(crate) mod outside_range;
pub(crate) mod result;
pub(crate) mod roll_period;
pub(crate) mod ruleset;
mod source;
pub(crate) mod tables;
pub(crate) mod weather;
pub(crate) mod windage;

pub use angle::{AngleContext, AngleExpr};
pub use error::RuleError;
pub use evaluate::assess;
pub use input::AssessmentInput;
pub use kinds::{CriterionKind, KINDS};
pub use outside_range::{
    OutsideRange, OutsideRangePolicy, PolicySource, PolicyUse, SimulatedRollBack,
};
pub use result::{ConditionAssessment, CriterionDetails, CriterionResult, Outcome, Verdict};
pub use roll_period::RollPeriodFormula;
pub use ruleset::{
    load_rule_set, parse_rule_set_str, parse_rule_set_with, Criterion, IncludeLoader, RuleSet,
};
pub use weather::{WeatherDetails, WeatherEvaluation, WeatherRule};
pub use windage::{LeverReference, WindageInput};
