//! The criterion kinds the code implements; a rule file chooses one per criterion with
//! `kind = "..."` and gives its numbers. One file per kind.

pub(crate) mod angle_of_max_gz;
pub(crate) mod area;
pub(crate) mod gz_at_or_beyond;
pub(crate) mod heel_under_moment;
pub(crate) mod initial_gm;
pub(crate) mod steady_heel;

use super::angle::AngleExpr;
use super::error::RuleError;
use super::input::AssessmentInput;
use super::result::Outcome;
use super::source::Params;
use super::weather::WeatherRule;

/// Keys every criterion has.
pub const COMMON_KEYS: [&str; 4] = ["id", "title", "kind", "reference"];

/// Names accepted for `kind`.
pub const KINDS: [&str; 7] = [
    area::KIND,
    gz_at_or_beyond::KIND,
    angle_of_max_gz::KIND,
    initial_gm::KIND,
    super::weather::KIND,
    heel_under_moment::KIND,
    steady_heel::KIND,
];

/// A criterion kind with the numbers the rule file gave it.
#[derive(Debug, Clone, PartialEq)]
pub enum CriterionKind {
    Area(area::AreaRule),
    GzAtOrBeyond(gz_at_or_beyond::GzAtOrBeyondRule),
    AngleOfMaxGz(angle_of_max_gz::AngleOfMaxGzRule),
    InitialGm(initial_gm::InitialGmRule),
    Weather(Box<WeatherRule>),
    HeelUnderMoment(heel_under_moment::HeelUnderMomentRule),
    SteadyHeel(steady_heel::SteadyHeelRule),
}

fn known(extra: &[&'static str]) -> Vec<&'static str> {
    COMMON_KEYS.iter().chain(extra).copied().collect()
}

impl CriterionKind {
    pub fn name(&self) -> &'static str {
        match self {
            Self::Area(_) => area::KIND,
            Self::GzAtOrBeyond(_) => gz_at_or_beyond::KIND,
            Self::AngleOfMaxGz(_) => angle_of_max_gz::KIND,
            Self::InitialGm(_) => initial_gm::KIND,
            Self::Weather(_) => super::weather::KIND,
            Self::HeelUnderMoment(_) => heel_under_moment::KIND,
            Self::SteadyHeel(_) => steady_heel::KIND,
        }
    }

    /// Reads the kind's keys (refusing unknown ones). `Ok(None)` for an unknown kind name.
    pub(crate) fn parse(kind: &str, p: &Params) -> Result<Option<Self>, RuleError> {
        Ok(Some(match kind {
            area::KIND => {
                p.check_keys(&known(area::KEYS))?;
                Self::Area(area::AreaRule::parse(p)?)
            }
            gz_at_or_beyond::KIND => {
                p.check_keys(&known(gz_at_or_beyond::KEYS))?;
                Self::GzAtOrBeyond(gz_at_or_beyond::GzAtOrBeyondRule::parse(p)?)
            }
            angle_of_max_gz::KIND => {
                p.check_keys(&known(angle_of_max_gz::KEYS))?;
                Self::AngleOfMaxGz(angle_of_max_gz::AngleOfMaxGzRule::parse(p)?)
            }
            initial_gm::KIND => {
                p.check_keys(&known(initial_gm::KEYS))?;
                Self::InitialGm(initial_gm::InitialGmRule::parse(p)?)
            }
            super::weather::KIND => {
                p.check_keys(&known(super::weather::KEYS))?;
                Self::Weather(Box::new(WeatherRule::parse(p)?))
            }
            heel_under_moment::KIND => {
                p.check_keys(&known(heel_under_moment::KEYS))?;
                Self::HeelUnderMoment(heel_under_moment::HeelUnderMomentRule::parse(p)?)
            }
            steady_heel::KIND => {
                p.check_keys(&known(steady_heel::KEYS))?;
                Self::SteadyHeel(steady_heel::SteadyHeelRule::parse(p)?)
            }
            _ => return Ok(None),
        }))
    }

    /// Evaluates the criterion on one condition.
    pub fn evaluate(&self, input: &AssessmentInput) -> Outcome {
        match self {
            Self::Area(r) => r.evaluate(input),
            Self::GzAtOrBeyond(r) => r.evaluate(input),
            Self::AngleOfMaxGz(r) => r.evaluate(input),
            Self::InitialGm(r) => r.evaluate(input),
            Self::Weather(r) => r.evaluate(input),
            Self::HeelUnderMoment(r) => r.evaluate(input),
            Self::SteadyHeel(r) => r.evaluate(input),
        }
    }
}

/// Evaluates an angle expression for the condition, or the `NotEvaluable` outcome saying why.
pub(crate) fn eval_angle(
    expr: &AngleExpr,
    key: &str,
    input: &AssessmentInput,
    unit: &'static str,
) -> Result<f64, Box<Outcome>> {
    expr.eval_deg(&input.angle_context()).map_err(|e| {
        Box::new(Outcome::not_evaluable(
            unit,
            format!("{key} = \"{expr}\": {e}"),
        ))
    })
}

/// `NotEvaluable` unless `[from, to]` lies in the computed curve.
pub(crate) fn check_in_curve(
    input: &AssessmentInput,
    from_deg: f64,
    to_deg: f64,
    unit: &'static str,
) -> Result<(), Box<Outcome>> {
    let (lo, hi) = input.curve_range_deg();
    if from_deg < lo || to_deg > hi {
        return Err(Box::new(Outcome::not_evaluable(
            unit,
            format!(
                "needs GZ from {from_deg:.3}° to {to_deg:.3}° but the curve covers {lo}° to {hi}°"
            ),
        )));
    }
    Ok(())
}

#[cfg(test)]
pub(crate) mod testing;
