//! Parametric-roll rule data (MSC.1/Circ.1627 Levels 1–2, IACS Rec.34), read from
//! `rules/sgisc-parametric-roll.toml`. The numbers are data, never code constants: the file is
//! this implementation's (unconfirmed) reading of MSC.1/Circ.1627.

use crate::dynamics::waves::wave_length_from_tz_m;
use serde::{Deserialize, Serialize};
use std::path::Path;
use thiserror::Error;

/// The rule file shipped with the crate.
pub(crate) const BUILTIN_RULES_TOML: &str = crate::rules::builtin::PARAMETRIC_ROLL_TOML;
/// Name used in errors for the built-in file.
pub(crate) const BUILTIN_RULES_NAME: &str = "builtin:sgisc-parametric-roll";

#[derive(Debug, Error)]
pub enum RulesError {
    #[error("{file}: cannot read: {source}")]
    Io {
        file: String,
        source: std::io::Error,
    },
    #[error("{file}:{line}: {message}")]
    Parse {
        file: String,
        line: usize,
        message: String,
    },
    #[error("{file}: {key}: {message}")]
    Invalid {
        file: String,
        key: String,
        message: String,
    },
}

/// The whole rule file.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ParamRollRules {
    pub name: String,
    pub status: String,
    pub level1: Level1Rules,
    pub level2: Level2Rules,
    pub scatter: ScatterTable,
}

#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Level1Rules {
    /// S_W, the Level 1 wave steepness.
    pub wave_steepness: f64,
    pub low_draft_floor_fraction_of_full_load: f64,
    pub waterplane_method_min_ratio: f64,
    pub wave_length_over_ship_length: f64,
    pub crest_step_fraction_of_wave_length: f64,
    pub r_pr: RprTable,
}

/// R_PR table parameters (Level 1).
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RprTable {
    pub sharp_bilge: f64,
    pub base: f64,
    pub bilge_keel_ratio_cap: f64,
    pub cm_lower: f64,
    pub cm_upper: f64,
    pub coef_low: f64,
    pub coef_high: f64,
    pub band_slope: f64,
    pub band_intercept: f64,
}

/// A threshold with its configurable name (e.g. "R_PR1").
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct NamedThreshold {
    pub name: String,
    pub value: f64,
}

#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Level2Rules {
    pub c1_threshold: NamedThreshold,
    pub c2_threshold: NamedThreshold,
    pub speed_factors: Vec<f64>,
    pub roll_angle_limit_deg: f64,
    pub c2_wave_length_over_ship_length: f64,
    pub c2_wave_height_step_fraction_of_length: f64,
    pub c2_wave_height_count: usize,
    pub crest_step_fraction_of_wave_length: f64,
    pub gz_fit_order: usize,
    pub gz_fit_fix_linear_to_gm: bool,
    pub wave_cases: Vec<WaveCase>,
}

/// One C1 wave case (Level 2).
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct WaveCase {
    pub tz_s: f64,
    pub weight: f64,
    pub wave_length_m: f64,
    pub wave_height_m: f64,
    /// The value is recalled, not checked against the Circular's table.
    pub recalled_unverified: bool,
}

/// Rec.34 scatter table: `occurrences[hs_row][tz_col]` per `total` (IACS Rec.34 Rev.1, North
/// Atlantic).
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ScatterTable {
    pub source: String,
    pub total: f64,
    pub tz_s: Vec<f64>,
    pub hs_m: Vec<f64>,
    pub occurrences: Vec<Vec<f64>>,
}

impl ScatterTable {
    /// Sum of all cells.
    pub fn sum(&self) -> f64 {
        self.occurrences.iter().flatten().sum()
    }
    /// Sum of each Hs row.
    pub fn row_sums(&self) -> Vec<f64> {
        self.occurrences.iter().map(|r| r.iter().sum()).collect()
    }
    /// Sum of each Tz column.
    pub fn column_sums(&self) -> Vec<f64> {
        (0..self.tz_s.len())
            .map(|j| self.occurrences.iter().map(|r| r[j]).sum())
            .collect()
    }
}

impl ParamRollRules {
    /// The rule file shipped with the crate.
    pub fn builtin() -> Result<Self, RulesError> {
        Self::from_toml_str(BUILTIN_RULES_TOML, BUILTIN_RULES_NAME)
    }

    /// Reads and validates a rule file.
    pub fn load(path: &Path) -> Result<Self, RulesError> {
        let file = path.display().to_string();
        let text = crate::read_limit::read_text(path, crate::read_limit::MAX_TOML_BYTES).map_err(
            |source| RulesError::Io {
                file: file.clone(),
                source,
            },
        )?;
        Self::from_toml_str(&text, &file)
    }

    /// Parses and validates; `file` names the source in errors.
    pub(crate) fn from_toml_str(text: &str, file: &str) -> Result<Self, RulesError> {
        let rules: Self = toml::from_str(text).map_err(|e: toml::de::Error| {
            let line = e
                .span()
                .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1)
                .unwrap_or(0);
            RulesError::Parse {
                file: file.to_string(),
                line,
                message: e.message().to_string(),
            }
        })?;
        rules.validate(file)?;
        Ok(rules)
    }

    fn validate(&self, file: &str) -> Result<(), RulesError> {
        let bad = |key: &str, message: String| RulesError::Invalid {
            file: file.to_string(),
            key: key.to_string(),
            message,
        };
        let positive = |key: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(bad(key, format!("must be a positive number, got {v}")))
            }
        };
        let l1 = &self.level1;
        positive("level1.wave_steepness", l1.wave_steepness)?;
        positive(
            "level1.wave_length_over_ship_length",
            l1.wave_length_over_ship_length,
        )?;
        positive(
            "level1.crest_step_fraction_of_wave_length",
            l1.crest_step_fraction_of_wave_length,
        )?;
        positive(
            "level1.r_pr.bilge_keel_ratio_cap",
            l1.r_pr.bilge_keel_ratio_cap,
        )?;
        if l1.r_pr.cm_lower >= l1.r_pr.cm_upper {
            return Err(bad(
                "level1.r_pr.cm_lower",
                "must be below cm_upper".to_string(),
            ));
        }
        let l2 = &self.level2;
        positive(
            "level2.crest_step_fraction_of_wave_length",
            l2.crest_step_fraction_of_wave_length,
        )?;
        positive(
            "level2.c2_wave_length_over_ship_length",
            l2.c2_wave_length_over_ship_length,
        )?;
        positive(
            "level2.c2_wave_height_step_fraction_of_length",
            l2.c2_wave_height_step_fraction_of_length,
        )?;
        if l2.c2_wave_height_count < 2 {
            return Err(bad(
                "level2.c2_wave_height_count",
                "needs at least two heights".to_string(),
            ));
        }
        if l2.gz_fit_order < 3 || l2.gz_fit_order % 2 == 0 {
            return Err(bad(
                "level2.gz_fit_order",
                format!("must be an odd order ≥ 3, got {}", l2.gz_fit_order),
            ));
        }
        if l2.speed_factors.is_empty()
            || l2.speed_factors.iter().any(|k| !k.is_finite() || *k <= 0.0)
        {
            return Err(bad(
                "level2.speed_factors",
                "must be a non-empty list of positive factors".to_string(),
            ));
        }
        for (i, c) in l2.wave_cases.iter().enumerate() {
            let key = format!("level2.wave_cases[{i}]");
            positive(&key, c.wave_length_m)?;
            positive(&key, c.wave_height_m)?;
            if !c.weight.is_finite() || c.weight < 0.0 {
                return Err(bad(&key, format!("weight must be ≥ 0, got {}", c.weight)));
            }
        }
        let s = &self.scatter;
        if s.occurrences.len() != s.hs_m.len() {
            return Err(bad(
                "scatter.occurrences",
                format!(
                    "{} rows for {} Hs values",
                    s.occurrences.len(),
                    s.hs_m.len()
                ),
            ));
        }
        for (i, row) in s.occurrences.iter().enumerate() {
            if row.len() != s.tz_s.len() {
                return Err(bad(
                    &format!("scatter.occurrences[{i}]"),
                    format!("{} cells for {} Tz values", row.len(), s.tz_s.len()),
                ));
            }
            if row.iter().any(|v| !v.is_finite() || *v < 0.0) {
                return Err(bad(
                    &format!("scatter.occurrences[{i}]"),
                    "cells must be ≥ 0".to_string(),
                ));
            }
        }
        positive("scatter.total", s.total)?;
        Ok(())
    }

    /// Difference recalled λ − g(1.0864·Tz)²/2π for each wave case, m.
    pub fn wave_length_differences_m(&self) -> Vec<f64> {
        self.level2
            .wave_cases
            .iter()
            .map(|c| c.wave_length_m - wave_length_from_tz_m(c.tz_s))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rules() -> ParamRollRules {
        ParamRollRules::builtin().expect("built-in rules parse")
    }

    #[test]
    fn scatter_table_sums_to_its_total() {
        let r = rules();
        assert!(
            (r.scatter.sum() - 100_000.0).abs() <= 0.05,
            "{}",
            r.scatter.sum()
        );
    }

    /// W_i are given to 4 significant figures, so the column marginals must agree to half a unit
    /// in that 4th figure. (The reconstruction agrees to 0.012 % relative; case 8 is at 0.0124 %
    /// and is still inside its rounding.)
    #[test]
    fn tz_marginals_equal_wave_case_weights_within_rounding() {
        let r = rules();
        let cols = r.scatter.column_sums();
        assert_eq!(cols.len(), r.level2.wave_cases.len());
        for (j, (c, case)) in cols.iter().zip(&r.level2.wave_cases).enumerate() {
            assert_eq!(r.scatter.tz_s[j], case.tz_s);
            let w = case.weight;
            let half_unit = 0.5 * 10f64.powf(w.log10().floor() - 3.0);
            let diff = (c / r.scatter.total - w).abs();
            assert!(diff <= half_unit * 1.0001, "Tz {}: {c} vs {w}", case.tz_s);
            assert!(diff / w < 1.3e-4, "Tz {} relative {}", case.tz_s, diff / w);
        }
    }

    #[test]
    fn row_sums_match_published_marginal() {
        let published = [
            3050., 22575., 23810., 19128., 13289., 8328., 4806., 2586., 1309., 626., 285., 124.,
            51., 21., 8., 3., 1.,
        ];
        let rows = rules().scatter.row_sums();
        assert_eq!(rows.len(), published.len());
        for (r, p) in rows.iter().zip(published) {
            assert!((r - p).abs() <= 0.5 + 1e-9, "{r} vs {p}");
        }
    }

    /// Reports (does not fail on) the recalled λ against the formula; cases 1–5 must agree.
    #[test]
    fn wave_lengths_against_formula() {
        let r = rules();
        for (c, d) in r
            .level2
            .wave_cases
            .iter()
            .zip(r.wave_length_differences_m())
        {
            eprintln!(
                "Tz {:5.1} s: recalled λ {:8.3} m, formula {:8.3} m, diff {:+.3} m{}",
                c.tz_s,
                c.wave_length_m,
                wave_length_from_tz_m(c.tz_s),
                d,
                if c.recalled_unverified {
                    " (unverified)"
                } else {
                    ""
                }
            );
            if !c.recalled_unverified {
                assert!(d.abs() < 2e-3, "Tz {}: {d}", c.tz_s);
            }
        }
    }

    #[test]
    fn unknown_key_is_rejected_with_file_and_line() {
        let text = BUILTIN_RULES_TOML.replace(
            "wave_steepness = 0.0167",
            "wave_steepness = 0.0167\nwave_steepnes = 0.02",
        );
        let want_line = text
            .lines()
            .position(|l| l.starts_with("wave_steepnes "))
            .unwrap()
            + 1;
        match ParamRollRules::from_toml_str(&text, "x.toml") {
            Err(RulesError::Parse { file, line, .. }) => {
                assert_eq!(file, "x.toml");
                assert_eq!(line, want_line);
            }
            other => panic!("expected a parse error, got {other:?}"),
        }
    }

    #[test]
    fn ragged_scatter_row_is_rejected() {
        let text = BUILTIN_RULES_TOML.replacen("[1.3, 133.7, ", "[133.7, ", 1);
        let e = ParamRollRules::from_toml_str(&text, "x.toml").unwrap_err();
        assert!(e.to_string().contains("scatter.occurrences[0]"), "{e}");
    }
}
