//! Context for semantic checks: builds [`ShipError::Invalid`] with key, condition and line,
//! and checks numbers against a [`Rule`].

use super::error::ShipError;
use super::raw::S;
use super::span::span_line_col;
use std::ops::Range;
use std::path::Path;

/// What a number must satisfy.
#[derive(Debug, Clone, Copy)]
pub(super) enum Rule {
    Finite,
    Positive,
    NonNegative,
    /// Closed interval.
    Within(f64, f64),
}

/// File context for building errors.
pub(super) struct Ctx<'a> {
    pub path: &'a Path,
    pub text: &'a str,
}

impl Ctx<'_> {
    pub fn err(
        &self,
        key: &str,
        condition: Option<&str>,
        span: Option<Range<usize>>,
        reason: impl Into<String>,
    ) -> ShipError {
        ShipError::Invalid {
            path: self.path.to_path_buf(),
            key: key.to_string(),
            condition: condition.map(str::to_string),
            at: span_line_col(self.text, span),
            reason: reason.into(),
        }
    }

    /// The value, if it obeys `rule`.
    pub fn num(
        &self,
        key: &str,
        condition: Option<&str>,
        v: &S<f64>,
        rule: Rule,
    ) -> Result<f64, ShipError> {
        let x = *v.get_ref();
        let fail = |what: String| Err(self.err(key, condition, Some(v.span()), what));
        if !x.is_finite() {
            return fail(format!("must be a finite number, got {x}"));
        }
        match rule {
            Rule::Finite => Ok(x),
            Rule::Positive if x <= 0.0 => fail(format!("must be > 0, got {x}")),
            Rule::NonNegative if x < 0.0 => fail(format!("must be ≥ 0, got {x}")),
            Rule::Within(lo, hi) if !(lo..=hi).contains(&x) => {
                fail(format!("must be within {lo} … {hi}, got {x}"))
            }
            _ => Ok(x),
        }
    }

    pub fn opt(
        &self,
        key: &str,
        condition: Option<&str>,
        v: &Option<S<f64>>,
        rule: Rule,
    ) -> Result<Option<f64>, ShipError> {
        v.as_ref()
            .map(|v| self.num(key, condition, v, rule))
            .transpose()
    }
}
