//! Kind `area`: area under the GZ curve between two angle expressions, at least a minimum
//! (IS Code 2008 Part A 2.2.1 a–c; φ in radians, m·rad). The minimum is either a number
//! (`min_mrad`) or a table against an angle (`min_mrad_table` read at `min_mrad_against_deg`),
//! e.g. 0.070 at 15° to 0.055 at 30° against `max_gz` (IS Code 2008 Part B 2.4, the
//! offshore supply vessel alternative).

use super::{check_in_curve, eval_angle};
use crate::numeric::LinearTable;
use crate::rules::angle::{AngleExpr, RULE_HEEL_RANGE_DEG};
use crate::rules::error::RuleError;
use crate::rules::input::AssessmentInput;
use crate::rules::result::{CriterionDetails, Outcome, Verdict};
use crate::rules::source::Params;
use crate::rules::tables::{lookup, TableLookup};
use serde::Serialize;

/// The required area.
#[derive(Debug, Clone, PartialEq)]
pub enum RequiredArea {
    Fixed(f64),
    /// Linear in an angle, end rows beyond the ends.
    Table {
        against_deg: AngleExpr,
        table: LinearTable,
    },
}

pub const KIND: &str = "area";
pub const KEYS: &[&str] = &[
    "from_deg",
    "to_deg",
    "min_mrad",
    "min_mrad_table",
    "min_mrad_against_deg",
];
const UNIT: &str = "m·rad";

/// What the criterion reports beside the area: its limits (evaluated and as written) and, for
/// a tabulated minimum, the look-up.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct AreaDetails {
    pub from_deg: f64,
    pub to_deg: f64,
    pub from_expr: String,
    pub to_expr: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub required_from_table: Option<TableLookup>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct AreaRule {
    pub from_deg: AngleExpr,
    pub to_deg: AngleExpr,
    pub min_mrad: RequiredArea,
}

impl AreaRule {
    pub(crate) fn parse(p: &Params) -> Result<Self, RuleError> {
        let rule = Self {
            from_deg: p.angle("from_deg")?,
            to_deg: p.angle("to_deg")?,
            min_mrad: if p.has("min_mrad") || !p.has("min_mrad_table") {
                for k in ["min_mrad_table", "min_mrad_against_deg"] {
                    if p.has(k) {
                        return Err(RuleError::BadValue {
                            path: p.src.path.clone(),
                            line: p.line_of(k),
                            key: k.into(),
                            context: p.context.clone(),
                            message: "give either `min_mrad` or `min_mrad_table` with \
                                      `min_mrad_against_deg`, not both"
                                .into(),
                        });
                    }
                }
                RequiredArea::Fixed(p.non_negative("min_mrad")?)
            } else {
                RequiredArea::Table {
                    against_deg: p.angle("min_mrad_against_deg")?,
                    table: p.table_within("min_mrad_table", RULE_HEEL_RANGE_DEG, 0.0)?,
                }
            },
        };
        p.check_order("from_deg", &rule.from_deg, "to_deg", &rule.to_deg, false)?;
        Ok(rule)
    }

    pub fn evaluate(&self, input: &AssessmentInput) -> Outcome {
        self.try_evaluate(input).unwrap_or_else(|b| *b)
    }

    fn try_evaluate(&self, input: &AssessmentInput) -> Result<Outcome, Box<Outcome>> {
        let from = eval_angle(&self.from_deg, "from_deg", input, UNIT)?;
        let to = eval_angle(&self.to_deg, "to_deg", input, UNIT)?;
        let mut details = AreaDetails {
            from_deg: from,
            to_deg: to,
            from_expr: self.from_deg.text().to_string(),
            to_expr: self.to_deg.text().to_string(),
            required_from_table: None,
        };
        let required = match &self.min_mrad {
            RequiredArea::Fixed(v) => *v,
            RequiredArea::Table { against_deg, table } => {
                let x = eval_angle(against_deg, "min_mrad_against_deg", input, UNIT)?;
                let l = lookup(table, x);
                details.required_from_table = Some(l);
                l.value
            }
        };
        let details = CriterionDetails::Area(details);
        if to < from {
            let mut o = Outcome::minimum(0.0, required, UNIT, details);
            o.value = None;
            o.margin = None;
            o.pass = Verdict::fail(format!(
                "upper limit {to:.3}° (\"{}\") is below the lower limit {from:.3}° (\"{}\")",
                self.to_deg, self.from_deg
            ));
            return Ok(o);
        }
        check_in_curve(input, from, to, UNIT)?;
        let area = input
            .curve
            .area_mrad(from, to)
            .ok_or_else(|| Box::new(Outcome::not_evaluable(UNIT, "area outside the curve")))?;
        Ok(Outcome::minimum(area, required, UNIT, details))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::kinds::testing::{input_for, sin2_curve, wall_sided_curve, BOX};

    fn rule(from: &str, to: &str, min: f64) -> AreaRule {
        AreaRule {
            from_deg: AngleExpr::parse(from).unwrap(),
            to_deg: AngleExpr::parse(to).unwrap(),
            min_mrad: RequiredArea::Fixed(min),
        }
    }

    /// ∫ sin φ (GM + ½ BM tan²φ) dφ = GM (1 − cos φ) + ½ BM (sec φ + cos φ − 2).
    fn wall_sided_area(phi_deg: f64) -> f64 {
        let p = phi_deg.to_radians();
        BOX.gm() * (1.0 - p.cos()) + 0.5 * BOX.bm() * (1.0 / p.cos() + p.cos() - 2.0)
    }

    #[test]
    fn wall_sided_box_area_in_closed_form() {
        let c = wall_sided_curve(26.0);
        let inp = input_for(&c);
        let o = rule("0", "20", 0.055).evaluate(&inp);
        let exact = wall_sided_area(20.0);
        assert!(
            (o.value.unwrap() - exact).abs() < 2e-6,
            "{:?} vs {exact}",
            o.value
        );
        assert_eq!(o.pass, Verdict::at_least(exact, 0.055));
        // 10° .. 25°
        let o = rule("10", "25", 0.0).evaluate(&inp);
        let exact = wall_sided_area(25.0) - wall_sided_area(10.0);
        assert!((o.value.unwrap() - exact).abs() < 2e-6);
    }

    #[test]
    fn flooding_angle_below_40_moves_the_upper_limit() {
        // GZ = a sin 2φ: ∫₀^φ = a (1 − cos 2φ)/2
        let a = 0.4;
        let c = sin2_curve(a);
        let mut inp = input_for(&c);
        let r = rule("30", "min(40, flooding)", 0.03);
        let area = |f: f64, t: f64| {
            a * ((2.0 * f.to_radians()).cos() - (2.0 * t.to_radians()).cos()) / 2.0
        };
        let o = r.evaluate(&inp);
        assert!((o.value.unwrap() - area(30.0, 40.0)).abs() < 1e-6);
        inp.downflooding_deg = Some(35.0);
        let o = r.evaluate(&inp);
        assert!((o.value.unwrap() - area(30.0, 35.0)).abs() < 1e-6);
        assert_eq!(o.details.area().unwrap().to_deg, 35.0);
        // a = 0.4: 30–35° area 0.0337 passes 0.03; at φf = 33° 0.0216 fails
        assert!(o.pass.passed());
        inp.downflooding_deg = Some(33.0);
        assert!(!r.evaluate(&inp).pass.passed());
        // φf below 30°: the 30°–φf interval does not exist → fail with a reason
        inp.downflooding_deg = Some(25.0);
        let o = r.evaluate(&inp);
        assert!(matches!(o.pass, Verdict::Fail { reason: Some(_) }));
    }

    #[test]
    fn required_area_from_a_table_against_max_gz_angle() {
        // GZ = a sin 4φ peaks at 22.5°: required 0.055 + 0.001 (30 − 22.5) = 0.0625 (§1.2),
        // area 0 → 22.5° = a/4 (1 − cos 90°) = a/4
        let a = 0.3;
        let c = crate::rules::kinds::testing::curve_from(-30.0, 45.0, 0.25, 4.0 * a, |h| {
            a * (4.0 * h.to_radians()).sin()
        });
        let r = AreaRule {
            from_deg: AngleExpr::degrees(0.0),
            to_deg: AngleExpr::parse("min(30, max_gz)").unwrap(),
            min_mrad: RequiredArea::Table {
                against_deg: AngleExpr::parse("max_gz").unwrap(),
                table: LinearTable::new(vec![15.0, 30.0], vec![0.070, 0.055]).unwrap(),
            },
        };
        let o = r.evaluate(&input_for(&c));
        assert!(
            (o.required.unwrap() - 0.0625).abs() < 1e-5,
            "{:?}",
            o.required
        );
        assert!((o.value.unwrap() - a / 4.0).abs() < 1e-5);
        assert!(o.pass.passed());
    }

    #[test]
    fn curve_too_short_is_not_evaluable() {
        let c = wall_sided_curve(26.0);
        let o = rule("0", "40", 0.09).evaluate(&input_for(&c));
        assert!(matches!(o.pass, Verdict::NotEvaluable { .. }));
        assert!(!o.pass.passed());
    }
}
