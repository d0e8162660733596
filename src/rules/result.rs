//! What an assessment returns: one result per criterion and the condition's verdict.
//! Serialised as JSON `{id, title, kind, reference, value, required, unit, pass, verdict,
//! margin, details, outside_range, warnings}`.

use super::kinds::{
    angle_of_max_gz::AngleOfMaxGzDetails, area::AreaDetails, gz_at_or_beyond::GzAtOrBeyondDetails,
    heel_under_moment::HeelUnderMomentDetails, initial_gm::InitialGmDetails,
    steady_heel::SteadyHeelDetails,
};
use super::outside_range::PolicyUse;
use super::weather::WeatherDetails;
use serde::Serialize;

/// Outcome of one criterion. Only `Pass` counts as passing.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Verdict {
    /// Met.
    Pass,
    /// Failed; `reason` when the failure is not just `value` against `required`.
    Fail {
        #[serde(skip_serializing_if = "Option::is_none")]
        reason: Option<String>,
    },
    /// The criterion is met by the prescriptive formula but the ship lies outside the range
    /// the formula was fitted to (e.g. IS Code 2.3.5): the alternative assessment is required.
    NeedsAlternativeAssessment { reason: String },
    /// Could not be evaluated (missing input, curve too short, …).
    NotEvaluable { reason: String },
}

impl Verdict {
    /// True only for [`Verdict::Pass`].
    pub fn passed(&self) -> bool {
        matches!(self, Verdict::Pass)
    }

    /// A fail with `reason`.
    pub fn fail(reason: impl Into<String>) -> Self {
        Verdict::Fail {
            reason: Some(reason.into()),
        }
    }

    /// Not evaluable, because of `reason`.
    pub fn not_evaluable(reason: impl Into<String>) -> Self {
        Verdict::NotEvaluable {
            reason: reason.into(),
        }
    }

    /// Pass when `value ≥ required`, otherwise a plain fail.
    pub fn at_least(value: f64, required: f64) -> Self {
        if value >= required {
            Verdict::Pass
        } else {
            Verdict::Fail { reason: None }
        }
    }

    /// Pass when `value ≤ limit`, otherwise a plain fail.
    pub fn at_most(value: f64, limit: f64) -> Self {
        if value <= limit {
            Verdict::Pass
        } else {
            Verdict::Fail { reason: None }
        }
    }
}

/// What a criterion kind reports beside its value, one struct per kind. Serialised untagged:
/// the kind's own object, or `null` when the criterion stopped before computing any.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum CriterionDetails {
    /// Nothing computed (the criterion could not be evaluated).
    None,
    /// Area under the GZ curve (Part A 2.2.1).
    Area(AreaDetails),
    /// GZ at or beyond an angle (Part A 2.2.2).
    GzAtOrBeyond(GzAtOrBeyondDetails),
    /// Angle of maximum GZ (Part A 2.2.3).
    AngleOfMaxGz(AngleOfMaxGzDetails),
    /// Initial GM (Part A 2.2.4).
    InitialGm(InitialGmDetails),
    /// Severe wind and rolling (Part A 2.3).
    Weather(Box<WeatherDetails>),
    /// Heel under a heeling moment (Part A 3.1: passenger crowding, turning).
    HeelUnderMoment(HeelUnderMomentDetails),
    /// The condition's static heel at most a limit.
    SteadyHeel(SteadyHeelDetails),
}

impl CriterionDetails {
    /// The weather criterion's quantities (IS Code 2008 Part A 2.3), if these are they.
    pub fn weather(&self) -> Option<&WeatherDetails> {
        match self {
            Self::Weather(d) => Some(d),
            _ => None,
        }
    }

    /// An area criterion's limits (IS Code 2008 Part A 2.2.1), if these are they.
    pub fn area(&self) -> Option<&AreaDetails> {
        match self {
            Self::Area(d) => Some(d),
            _ => None,
        }
    }
}

/// What a criterion kind computes, before the rule's id and title are attached.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Outcome {
    /// The criterion's computed value (`None` when not evaluable).
    pub value: Option<f64>,
    /// The required minimum or the allowed maximum.
    pub required: Option<f64>,
    /// Unit of `value` and `required` (e.g. "m", "m·rad", "deg").
    pub unit: &'static str,
    /// The verdict.
    pub pass: Verdict,
    /// `value − required` for minimum limits, `required − value` for maximum limits: positive
    /// means met with room to spare.
    pub margin: Option<f64>,
    /// The kind's own quantities.
    pub details: CriterionDetails,
    /// How the outside-range policy bore on the verdict (kinds without a range: not applicable).
    pub outside_range: PolicyUse,
    /// What the evaluation assumed or could not do.
    pub warnings: Vec<String>,
}

impl Outcome {
    /// A criterion that could not be evaluated.
    pub fn not_evaluable(unit: &'static str, reason: impl Into<String>) -> Self {
        Self {
            value: None,
            required: None,
            unit,
            pass: Verdict::not_evaluable(reason),
            margin: None,
            details: CriterionDetails::None,
            outside_range: PolicyUse::NotApplicable,
            warnings: Vec::new(),
        }
    }

    /// `value ≥ required`.
    pub fn minimum(
        value: f64,
        required: f64,
        unit: &'static str,
        details: CriterionDetails,
    ) -> Self {
        Self {
            value: Some(value),
            required: Some(required),
            unit,
            pass: Verdict::at_least(value, required),
            margin: Some(value - required),
            details,
            outside_range: PolicyUse::NotApplicable,
            warnings: Vec::new(),
        }
    }

    /// `value ≤ limit`.
    pub fn maximum(value: f64, limit: f64, unit: &'static str, details: CriterionDetails) -> Self {
        Self {
            value: Some(value),
            required: Some(limit),
            unit,
            pass: Verdict::at_most(value, limit),
            margin: Some(limit - value),
            details,
            outside_range: PolicyUse::NotApplicable,
            warnings: Vec::new(),
        }
    }
}

/// One criterion of the rule set, evaluated.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct CriterionResult {
    /// The criterion's id in the rule set (e.g. "IS2008-A2.2.4").
    pub id: String,
    /// The criterion's title in the rule set.
    pub title: String,
    /// The criterion kind (e.g. "area", "initial_gm", "weather").
    pub kind: &'static str,
    /// The instrument and paragraph it implements.
    pub reference: String,
    /// The computed value (`None` when not evaluable).
    pub value: Option<f64>,
    /// The required minimum or the allowed maximum.
    pub required: Option<f64>,
    /// Unit of `value` and `required`.
    pub unit: &'static str,
    /// True only for [`Verdict::Pass`]; the full verdict and its reason are in `verdict`.
    pub pass: bool,
    /// Pass, fail, needs an alternative assessment, or not evaluable, with the reason.
    pub verdict: Verdict,
    /// `value − required` for minimum limits, `required − value` for maximum limits: positive means met with room to spare.
    pub margin: Option<f64>,
    /// The kind's own quantities (`null` when none were computed).
    pub details: CriterionDetails,
    /// Which outside-range policy set the verdict, and whether it decided it.
    pub outside_range: PolicyUse,
    /// What the evaluation assumed or could not do.
    pub warnings: Vec<String>,
}

/// A loading condition assessed against a rule set.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConditionAssessment {
    /// The condition's name.
    pub name: String,
    /// The rule set's name.
    pub rule_set: String,
    /// True only when every criterion passed.
    pub pass: bool,
    /// Every criterion of the rule set, in its order.
    pub criteria: Vec<CriterionResult>,
}
