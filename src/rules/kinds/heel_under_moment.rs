//! Kind `heel_under_moment`: heel under a heeling moment against a limit (IS Code 2008
//! Part A 3.1: passenger crowding, turning). The lever M/Δ, constant or × cos φ, is
//! intersected with GZ on both sides from the static heel; the larger heel is the value. The
//! GM-based heel atan(lever/GM0) is reported as a detail (IS Code 2008 Part A 3.1).

use super::eval_angle;
use crate::rules::angle::AngleExpr;
use crate::rules::crossing::{first_intercept_down, first_intercept_up, static_heel_deg};
use crate::rules::error::RuleError;
use crate::rules::input::AssessmentInput;
use crate::rules::result::{CriterionDetails, Outcome, Verdict};
use crate::rules::source::Params;
use serde::Serialize;

pub const KIND: &str = "heel_under_moment";
pub const KEYS: &[&str] = &[
    "moment",
    "lever_variation",
    "max_heel_deg",
    "turning_coefficient",
    "turning_moment_unit",
    "moment_tm",
];
const UNIT: &str = "deg";
/// Metres per second in one knot.
const KNOT_M_S: f64 = 1852.0 / 3600.0;

/// Where the heeling moment comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum MomentSource {
    /// `passenger_crowding_moment_tm` of the condition (t·m).
    PassengerCrowding,
    /// M_R = c · V0²/Lwl · Δ · (KG − d/2), V0 in m/s, in kN·m or t·m (Part A 3.1).
    Turning {
        coefficient: f64,
        moment_in_knm: bool,
    },
    /// A fixed moment written in the rule (t·m).
    Constant { moment_tm: f64 },
}

/// What the criterion reports beside the heel: the lever, the static heel it starts from, the
/// intercepts on each side (absent: none within the curve) and the GM-based heel atan(l0/GM).
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct HeelUnderMomentDetails {
    pub lever_upright_m: f64,
    /// `cos` or `constant`.
    pub lever_variation: &'static str,
    pub static_heel_deg: f64,
    pub heel_starboard_deg: Option<f64>,
    pub heel_port_deg: Option<f64>,
    pub gm_based_heel_deg: f64,
    pub limit_expr: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct HeelUnderMomentRule {
    pub moment: MomentSource,
    /// Lever × cos φ when true, constant otherwise.
    pub cos_variation: bool,
    pub max_heel_deg: AngleExpr,
}

impl HeelUnderMomentRule {
    pub(crate) fn parse(p: &Params) -> Result<Self, RuleError> {
        let source = p.choice("moment", &["passenger_crowding", "turning", "constant"])?;
        let only_for = |key: &str, which: &str| -> Result<(), RuleError> {
            if p.has(key) && source != which {
                return Err(RuleError::BadValue {
                    path: p.src.path.clone(),
                    line: p.line_of(key),
                    key: key.to_string(),
                    context: p.context.clone(),
                    message: format!("only used with moment = \"{which}\""),
                });
            }
            Ok(())
        };
        only_for("turning_coefficient", "turning")?;
        only_for("turning_moment_unit", "turning")?;
        only_for("moment_tm", "constant")?;
        let moment = match source {
            "passenger_crowding" => MomentSource::PassengerCrowding,
            "turning" => MomentSource::Turning {
                coefficient: p.positive("turning_coefficient")?,
                moment_in_knm: p.choice("turning_moment_unit", &["kN*m", "t*m"])? == "kN*m",
            },
            _ => MomentSource::Constant {
                moment_tm: p.f64("moment_tm")?,
            },
        };
        Ok(Self {
            moment,
            cos_variation: p.choice("lever_variation", &["constant", "cos"])? == "cos",
            max_heel_deg: p.angle("max_heel_deg")?,
        })
    }

    /// Heeling lever at upright (m), or why it cannot be formed.
    pub fn upright_lever_m(&self, input: &AssessmentInput) -> Result<f64, String> {
        let disp = input.displacement_t;
        if disp.is_nan() || disp <= 0.0 {
            return Err(format!("displacement {disp} t is not positive"));
        }
        Ok(match &self.moment {
            MomentSource::PassengerCrowding => {
                input
                    .passenger_crowding_moment_tm
                    .ok_or("the condition gives no passenger crowding moment")?
                    / disp
            }
            MomentSource::Constant { moment_tm } => moment_tm / disp,
            MomentSource::Turning {
                coefficient,
                moment_in_knm,
            } => {
                let v = input
                    .service_speed_kn
                    .ok_or("the ship gives no service speed")?
                    * KNOT_M_S;
                if input.lwl_m.is_nan() || input.lwl_m <= 0.0 {
                    return Err(format!("Lwl = {} m is not positive", input.lwl_m));
                }
                let m = coefficient * v * v / input.lwl_m
                    * disp
                    * (input.kg_fluid_m - 0.5 * input.draft_m);
                // kN·m / (g·Δ in kN) or t·m / (Δ in t)
                if *moment_in_knm {
                    m / (crate::G_M_S2 * disp)
                } else {
                    m / disp
                }
            }
        })
    }

    pub fn evaluate(&self, input: &AssessmentInput) -> Outcome {
        let limit = match eval_angle(&self.max_heel_deg, "max_heel_deg", input, UNIT) {
            Ok(v) => v,
            Err(o) => return *o,
        };
        let l0 = match self.upright_lever_m(input) {
            Ok(l) => l,
            Err(e) => return Outcome::not_evaluable(UNIT, e),
        };
        let Some(start) = static_heel_deg(input.curve) else {
            return Outcome::not_evaluable(UNIT, "no static equilibrium within the computed curve");
        };
        let cosv = self.cos_variation;
        let lever = move |h: f64| if cosv { l0 * h.to_radians().cos() } else { l0 };
        let up = first_intercept_up(input.curve, start, lever);
        let down = first_intercept_down(input.curve, start, |h| -lever(h));
        let (lo, hi) = input.curve_range_deg();
        let gm_heel = (l0 / input.gm0_m).atan().to_degrees();
        let details = CriterionDetails::HeelUnderMoment(HeelUnderMomentDetails {
            lever_upright_m: l0,
            lever_variation: if cosv { "cos" } else { "constant" },
            static_heel_deg: start,
            heel_starboard_deg: up,
            heel_port_deg: down,
            gm_based_heel_deg: gm_heel,
            limit_expr: self.max_heel_deg.text().to_string(),
        });
        // No intercept on a side: fails if the curve already reaches past the limit there.
        let side = |found: Option<f64>, end: f64| -> Result<f64, Verdict> {
            match found {
                Some(h) => Ok(h.abs()),
                None if end.abs() >= limit => Err(Verdict::fail(format!(
                    "GZ does not reach the heeling lever before {end}°, beyond the limit {limit:.3}°"
                ))),
                None => Err(Verdict::not_evaluable(format!(
                    "GZ does not reach the heeling lever within the computed curve (ends at {end}°)"
                ))),
            }
        };
        match (side(up, hi), side(down, lo)) {
            (Ok(a), Ok(b)) => Outcome::maximum(a.max(b), limit, UNIT, details),
            (Err(v), _) | (_, Err(v)) => Outcome {
                value: None,
                required: Some(limit),
                unit: UNIT,
                pass: v,
                margin: None,
                details,
                outside_range: crate::rules::PolicyUse::NotApplicable,
                warnings: Vec::new(),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::kinds::testing::{input_for, sin2_curve, wall_sided_curve, BOX};

    fn gm_based_heel_deg(o: &Outcome) -> f64 {
        match &o.details {
            CriterionDetails::HeelUnderMoment(d) => d.gm_based_heel_deg,
            d => panic!("{d:?}"),
        }
    }

    fn crowding(cos: bool, limit: f64) -> HeelUnderMomentRule {
        HeelUnderMomentRule {
            moment: MomentSource::PassengerCrowding,
            cos_variation: cos,
            max_heel_deg: AngleExpr::degrees(limit),
        }
    }

    #[test]
    fn cos_lever_on_sine_curve() {
        // a sin 2φ = l cos φ  →  sin φ = l / 2a
        let a = 0.5;
        let c = sin2_curve(a);
        let mut inp = input_for(&c);
        let l = 0.15;
        inp.passenger_crowding_moment_tm = Some(l * inp.displacement_t);
        let o = crowding(true, 10.0).evaluate(&inp);
        let exact = (l / (2.0 * a)).asin().to_degrees();
        assert!(
            (o.value.unwrap() - exact).abs() < 1e-5,
            "{:?} {exact}",
            o.value
        );
        assert!(o.pass.passed());
        assert!((gm_based_heel_deg(&o) - (l / (2.0 * a)).atan().to_degrees()).abs() < 1e-12);
        // constant lever: a sin 2φ = l → φ = ½ asin(l/a)
        let o = crowding(false, 8.0).evaluate(&inp);
        let exact = 0.5 * (l / a).asin().to_degrees();
        assert!((o.value.unwrap() - exact).abs() < 1e-5);
        assert!(!o.pass.passed(), "8.73° > 8°");
    }

    #[test]
    fn turning_moment_on_wall_sided_box() {
        // lever = 0.2 V²/(g Lwl) (KG − d/2); V = 15 kn
        let c = wall_sided_curve(26.0);
        let mut inp = input_for(&c);
        inp.service_speed_kn = Some(15.0);
        let r = HeelUnderMomentRule {
            moment: MomentSource::Turning {
                coefficient: 0.2,
                moment_in_knm: true,
            },
            cos_variation: false,
            max_heel_deg: AngleExpr::degrees(10.0),
        };
        let v = 15.0 * 1852.0 / 3600.0;
        let lever = 0.2 * v * v / (9.81 * 100.0) * (6.0 - 2.5);
        assert!((r.upright_lever_m(&inp).unwrap() - lever).abs() < 1e-12);
        let o = r.evaluate(&inp);
        let phi = o.value.unwrap();
        // check the intercept on the closed-form curve
        assert!((BOX.gz(phi) - lever).abs() < 1e-6, "{phi}");
        assert!(o.pass.passed());
    }

    #[test]
    fn missing_inputs_and_capsizing_moment() {
        let c = sin2_curve(0.5);
        let mut inp = input_for(&c);
        assert!(matches!(
            crowding(true, 10.0).evaluate(&inp).pass,
            Verdict::NotEvaluable { .. }
        ));
        // lever 0.6 m > max GZ 0.5 m → no intercept, curve reaches 90° > 10° → fail
        inp.passenger_crowding_moment_tm = Some(0.6 * inp.displacement_t);
        let o = crowding(false, 10.0).evaluate(&inp);
        assert!(
            matches!(o.pass, Verdict::Fail { reason: Some(_) }),
            "{:?}",
            o.pass
        );
    }
}
