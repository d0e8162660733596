//! Kind `weather`: the severe wind and rolling criterion, classical form (IS Code 2008
//! Part A 2.3.1–2.3.5). Every number — P, the gust factor, the φ0 and
//! φ2 limits, the roll formula's constants, the four tables and the range of validity — comes
//! from the rule file. Every intermediate value is kept in [`WeatherDetails`]. Outside the
//! tables' range (2.3.5) the verdict follows the rule's [`OutsideRange`] policy.

use super::angle::AngleExpr;
use super::crossing::{first_intercept_up, static_heel_deg};
use super::error::RuleError;
use super::input::AssessmentInput;
use super::outside_range::{
    OutsideRange, OutsideRangePolicy, PolicySource, PolicyUse, SimulatedRollBack, POLICY_NAMES,
};
use super::result::{CriterionDetails, Outcome, Verdict};
use super::roll_period::RollPeriodFormula;
use super::source::Params;
use super::tables::{lookup, RollTables, TABLE_KEYS};
use serde::Serialize;

pub const KIND: &str = "weather";
pub const KEYS: &[&str] = &[
    "wind_pressure_pa",
    "gust_factor",
    "phi0_max_deg",
    "phi2_max_deg",
    "roll_constant",
    "r_constant",
    "r_og_coefficient",
    "og_kg",
    "roll_period_factor",
    "c_constant",
    "c_b_over_d_coefficient",
    "c_lwl_coefficient",
    "k_round_bilge",
    "k_sharp_bilge",
    TABLE_KEYS[0],
    TABLE_KEYS[1],
    TABLE_KEYS[2],
    TABLE_KEYS[3],
    "valid_b_over_d_below",
    "valid_kg_over_d_minus_1",
    "valid_roll_period_below_s",
    "outside_range",
];
const UNIT: &str = "m·rad";

/// The weather criterion's numbers, as read from the rule file.
#[derive(Debug, Clone, PartialEq)]
pub struct WeatherRule {
    /// P (Pa), 2.3.2.
    pub wind_pressure_pa: f64,
    /// lw2 / lw1 (1.5).
    pub gust_factor: f64,
    /// Upper limit of φ0, e.g. `min(16, 0.8 * deck_edge)` (2.3.1.2).
    pub phi0_max_deg: AngleExpr,
    /// Upper limit of φ2 apart from φc, e.g. `min(50, flooding)` (2.3.3).
    pub phi2_max_deg: AngleExpr,
    /// 109 in φ1 = 109·k·X1·X2·√(r·s).
    pub roll_constant: f64,
    /// r = r_constant + r_og_coefficient · OG/d (0.73, 0.6).
    pub r_constant: f64,
    pub r_og_coefficient: f64,
    /// OG = KG − d with the free-surface corrected (`fluid`) or the `solid` KG.
    pub og_uses_solid_kg: bool,
    /// T = roll_period_factor · C · B / √GM, C = c_constant + c_b_over_d_coefficient · B/d +
    /// c_lwl_coefficient · Lwl/100 (2, 0.373, 0.023, −0.043).
    pub roll_period: RollPeriodFormula,
    /// k for a round-bilged ship without bilge or bar keel (1.0), and with sharp bilges (0.7).
    pub k_round_bilge: f64,
    pub k_sharp_bilge: f64,
    pub tables: RollTables,
    /// Range the tables were fitted to (2.3.5): B/d below, KG/d − 1 within, T below.
    pub valid_b_over_d_below: f64,
    pub valid_kg_over_d_minus_1: [f64; 2],
    pub valid_roll_period_below_s: f64,
    /// What the verdict rests on outside that range (key `outside_range`, default `fail`).
    pub outside_range: OutsideRange,
}

/// Every quantity of one weather-criterion evaluation (angles in degrees, areas in m·rad).
/// Quantities not reached (evaluation stopped earlier) are `None`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, schemars::JsonSchema)]
pub struct WeatherDetails {
    /// Wind pressure P (2.3.2), Pa.
    pub wind_pressure_pa: f64,
    /// lw2/lw1 (1.5 in 2.3.2).
    pub gust_factor: f64,
    /// Projected lateral windage area A above the waterline, m².
    pub windage_area_m2: Option<f64>,
    /// Height of its centroid above the waterline, m.
    pub windage_centroid_above_wl_m: Option<f64>,
    /// Lever Z from the windage centroid to the reference point, m.
    pub lever_z_m: Option<f64>,
    /// The reference point of Z (e.g. half the draught).
    pub z_reference: Option<&'static str>,
    /// Where A and its centroid come from (given, assumed, profile, meshes).
    pub windage_source: Option<&'static str>,
    /// Displacement Δ, t.
    pub displacement_t: f64,
    /// Mean moulded draught d, m.
    pub draft_m: f64,
    /// Steady wind heeling lever lw1 = P·A·Z/(1000·g·Δ), m.
    pub lw1_m: Option<f64>,
    /// Gust wind heeling lever lw2 = gust_factor·lw1, m.
    pub lw2_m: Option<f64>,
    /// B/d, the argument of X1 (Table 2.3.4-1).
    pub b_over_d: Option<f64>,
    /// Block coefficient C_B, the argument of X2 (Table 2.3.4-2).
    pub cb: Option<f64>,
    /// KG the OG of r is measured from, m.
    pub kg_for_og_m: Option<f64>,
    /// OG = KG − d, m.
    pub og_m: Option<f64>,
    /// r = 0.73 + 0.6·OG/d (the rule file's constants).
    pub r: Option<f64>,
    /// X1 of Table 2.3.4-1.
    pub x1: Option<f64>,
    /// B/d lay outside the table (its end row used).
    pub x1_clamped: bool,
    /// X2 of Table 2.3.4-2.
    pub x2: Option<f64>,
    /// C_B lay outside the table (its end row used).
    pub x2_clamped: bool,
    /// Total area of bilge keels and bar keel A_k, m².
    pub ak_total_m2: Option<f64>,
    /// Ak·100/(Lwl·B).
    pub ak_ratio: Option<f64>,
    /// k of Table 2.3.4-3.
    pub k: Option<f64>,
    /// `sharp_bilge`, `round_bilge_no_keels` or `table`.
    pub k_source: Option<&'static str>,
    /// The area ratio lay outside the table (its end row used).
    pub k_clamped: bool,
    /// C of the roll period formula T = 2·C·B/√GM.
    pub c_coefficient: Option<f64>,
    /// Natural roll period T, s.
    pub roll_period_s: Option<f64>,
    /// `measured` or `formula`.
    pub roll_period_source: Option<&'static str>,
    /// s of Table 2.3.4-4 at T.
    pub s: Option<f64>,
    /// T lay outside the table (its end row used).
    pub s_clamped: bool,
    /// φ1 used by the criterion (the tables', or the simulated one under policy `simulated`).
    pub phi1_deg: Option<f64>,
    /// φ1 of the tables (2.3.4), whatever the policy.
    pub phi1_tables_deg: Option<f64>,
    /// `tables`, `tables_outside_range` or `simulated`.
    pub phi1_source: Option<&'static str>,
    /// The simulated roll-back angle handed in, when the policy used it.
    pub simulated_rollback: Option<SimulatedRollBack>,
    /// Static heel of the condition (GZ = 0 nearest upright), deg.
    pub phi_static_deg: Option<f64>,
    /// φ0, heel under the steady wind (lw1 on GZ), deg.
    pub phi0_deg: Option<f64>,
    /// The largest φ0 the rule allows, deg.
    pub phi0_limit_deg: Option<f64>,
    /// Roll-back angle φ0 − φ1, deg.
    pub phi_rollback_deg: Option<f64>,
    /// First intercept of lw2 with GZ, deg.
    pub phi_lw2_deg: Option<f64>,
    /// φc, the second lw2 intercept; `phic_status` says why it is absent.
    pub phic_deg: Option<f64>,
    /// Whether φc was found.
    pub phic_status: InterceptStatus,
    /// Downflooding angle φf, deg.
    pub phif_deg: Option<f64>,
    /// The rule's φ2 limit (the IS Code's: the least of 50° and φf), deg.
    pub phi2_limit_deg: Option<f64>,
    /// φ2, the end of area b: the lesser of the rule's φ2 limit and φc, deg.
    pub phi2_deg: Option<f64>,
    /// Area a, m·rad.
    pub area_a_mrad: Option<f64>,
    /// Area b, m·rad.
    pub area_b_mrad: Option<f64>,
    /// b/a, at least 1 to pass.
    pub b_over_a: Option<f64>,
    /// True when the ship lies outside the range the tables were fitted to (2.3.5).
    pub outside_empirical_range: bool,
    /// Which parameters lie outside that range.
    pub empirical_range_notes: Vec<String>,
}

/// Whether an intercept was looked for and found.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum InterceptStatus {
    /// The evaluation stopped before looking for it.
    #[default]
    NotReached,
    Found,
    /// GZ does not return to the lever within the computed curve.
    BeyondTheCurve,
}

/// Details and verdict of one evaluation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WeatherEvaluation {
    pub details: WeatherDetails,
    pub pass: Verdict,
    pub outside_range: PolicyUse,
}

/// The roll-amplitude block of 2.3.4 (also used by the dynamics stage).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollAmplitude {
    pub phi1_deg: f64,
    pub roll_period_s: f64,
}

impl WeatherRule {
    pub(crate) fn parse(p: &Params) -> Result<Self, RuleError> {
        Ok(Self {
            wind_pressure_pa: p.positive("wind_pressure_pa")?,
            gust_factor: p.positive("gust_factor")?,
            phi0_max_deg: p.angle("phi0_max_deg")?,
            phi2_max_deg: p.angle("phi2_max_deg")?,
            roll_constant: p.positive("roll_constant")?,
            r_constant: p.f64("r_constant")?,
            r_og_coefficient: p.f64("r_og_coefficient")?,
            og_uses_solid_kg: p.choice("og_kg", &["fluid", "solid"])? == "solid",
            roll_period: RollPeriodFormula {
                factor: p.positive("roll_period_factor")?,
                c_constant: p.f64("c_constant")?,
                c_b_over_d: p.f64("c_b_over_d_coefficient")?,
                c_lwl: p.f64("c_lwl_coefficient")?,
            },
            k_round_bilge: p.positive("k_round_bilge")?,
            k_sharp_bilge: p.positive("k_sharp_bilge")?,
            tables: RollTables::from_params(p)?,
            valid_b_over_d_below: p.positive("valid_b_over_d_below")?,
            valid_kg_over_d_minus_1: p.range("valid_kg_over_d_minus_1")?,
            valid_roll_period_below_s: p.positive("valid_roll_period_below_s")?,
            outside_range: if p.has("outside_range") {
                OutsideRange {
                    policy: OutsideRangePolicy::from_name(
                        p.choice("outside_range", &POLICY_NAMES)?,
                    )
                    .expect("a listed name"),
                    set_by: PolicySource::RuleFile,
                }
            } else {
                OutsideRange::default()
            },
        })
    }

    /// True when the policy is `simulated` and the ship lies outside the tables' range: the
    /// criterion then needs [`AssessmentInput::simulated_rollback`].
    pub fn needs_simulated_rollback(&self, input: &AssessmentInput) -> bool {
        let mut d = WeatherDetails::default();
        self.outside_range.policy == OutsideRangePolicy::Simulated
            && self.roll_amplitude(input, &mut d).is_ok()
            && d.outside_empirical_range
    }

    /// The criterion as a generic outcome: value = area b, required = area a.
    pub fn evaluate(&self, input: &AssessmentInput) -> Outcome {
        let e = self.evaluate_details(input);
        let d = &e.details;
        let mut warnings = d.empirical_range_notes.clone();
        warnings.extend(e.outside_range.statement().map(str::to_string));
        for (name, clamped) in [
            ("X1", d.x1_clamped),
            ("X2", d.x2_clamped),
            ("k", d.k_clamped),
            ("s", d.s_clamped),
        ] {
            if clamped {
                warnings.push(format!(
                    "table {name} read at its end row (argument outside the table)"
                ));
            }
        }
        Outcome {
            value: d.area_b_mrad,
            required: d.area_a_mrad,
            unit: UNIT,
            margin: d.area_b_mrad.zip(d.area_a_mrad).map(|(b, a)| b - a),
            details: CriterionDetails::Weather(Box::new(e.details)),
            pass: e.pass,
            outside_range: e.outside_range,
            warnings,
        }
    }

    /// φ1 and T (2.3.4), filling the roll quantities of `d`.
    pub fn roll_amplitude(
        &self,
        input: &AssessmentInput,
        d: &mut WeatherDetails,
    ) -> Result<RollAmplitude, String> {
        let draft = input.draft_m;
        let b_over_d = input.breadth_m / draft;
        d.b_over_d = Some(b_over_d);
        d.cb = Some(input.cb);
        let kg = if self.og_uses_solid_kg {
            input
                .kg_solid_m
                .ok_or("the rule uses the solid KG for OG but the condition gives none")?
        } else {
            input.kg_fluid_m
        };
        let og = kg - draft;
        let r = self.r_constant + self.r_og_coefficient * og / draft;
        d.kg_for_og_m = Some(kg);
        d.og_m = Some(og);
        d.r = Some(r);
        let x1 = lookup(&self.tables.x1, b_over_d);
        let x2 = lookup(&self.tables.x2, input.cb);
        (d.x1, d.x1_clamped, d.x2, d.x2_clamped) =
            (Some(x1.value), x1.clamped, Some(x2.value), x2.clamped);
        let ak = input.bilge_keel_area_m2 + input.bar_keel_area_m2;
        let ak_ratio = ak * 100.0 / (input.lwl_m * input.breadth_m);
        d.ak_total_m2 = Some(ak);
        d.ak_ratio = Some(ak_ratio);
        let (k, source) = if input.sharp_bilge {
            (self.k_sharp_bilge, "sharp_bilge")
        } else if ak > 0.0 {
            let l = lookup(&self.tables.k, ak_ratio);
            d.k_clamped = l.clamped;
            (l.value, "table")
        } else {
            (self.k_round_bilge, "round_bilge_no_keels")
        };
        d.k = Some(k);
        d.k_source = Some(source);
        let period = match input.roll_period_s {
            Some(t) if t > 0.0 => {
                d.roll_period_source = Some("measured");
                t
            }
            Some(t) => return Err(format!("the measured roll period {t} s is not positive")),
            None => {
                let c = self
                    .roll_period
                    .c_coefficient(input.breadth_m, draft, input.lwl_m);
                d.c_coefficient = Some(c);
                d.roll_period_source = Some("formula");
                self.roll_period
                    .period_s(c, input.breadth_m, input.gm0_m)
                    .ok_or_else(|| {
                        format!(
                            "GM0 = {:.3} m is not positive: the roll period formula needs GM > 0",
                            input.gm0_m
                        )
                    })?
            }
        };
        d.roll_period_s = Some(period);
        let s = lookup(&self.tables.s, period);
        d.s = Some(s.value);
        d.s_clamped = s.clamped;
        if (r * s.value).is_nan() || r * s.value <= 0.0 {
            return Err(format!("r·s = {} is not positive", r * s.value));
        }
        let phi1 = self.roll_constant * k * x1.value * x2.value * (r * s.value).sqrt();
        d.phi1_deg = Some(phi1);
        // range of validity, 2.3.5
        let kg_ratio = kg / draft - 1.0;
        let [lo, hi] = self.valid_kg_over_d_minus_1;
        if b_over_d >= self.valid_b_over_d_below {
            d.empirical_range_notes.push(format!(
                "B/d = {b_over_d:.3} is not below {}",
                self.valid_b_over_d_below
            ));
        }
        if kg_ratio < lo || kg_ratio > hi {
            d.empirical_range_notes
                .push(format!("KG/d − 1 = {kg_ratio:.3} is outside [{lo}, {hi}]"));
        }
        if period >= self.valid_roll_period_below_s {
            d.empirical_range_notes.push(format!(
                "roll period T = {period:.2} s is not below {} s",
                self.valid_roll_period_below_s
            ));
        }
        d.outside_empirical_range = !d.empirical_range_notes.is_empty();
        Ok(RollAmplitude {
            phi1_deg: phi1,
            roll_period_s: period,
        })
    }

    /// Evaluates the criterion keeping every intermediate value.
    pub fn evaluate_details(&self, input: &AssessmentInput) -> WeatherEvaluation {
        let mut d = WeatherDetails {
            wind_pressure_pa: self.wind_pressure_pa,
            gust_factor: self.gust_factor,
            displacement_t: input.displacement_t,
            draft_m: input.draft_m,
            phif_deg: input.downflooding_deg,
            ..Default::default()
        };
        let pass = match self.run(input, &mut d) {
            Ok(v) => v,
            Err(v) => v,
        };
        let outside_range = self.policy_use(&d);
        WeatherEvaluation {
            details: d,
            pass,
            outside_range,
        }
    }

    /// How the policy bore on an evaluation, from its details.
    fn policy_use(&self, d: &WeatherDetails) -> PolicyUse {
        let o = self.outside_range;
        let Some(tables) = d.phi1_tables_deg else {
            return PolicyUse::not_reached(o);
        };
        if !d.outside_empirical_range {
            return PolicyUse::inside(o);
        }
        let notes = d.empirical_range_notes.join("; ");
        let label = o.label();
        let statement = match (o.policy, &d.simulated_rollback) {
            (OutsideRangePolicy::Fail, _) => {
                format!("outside the tables' range ({notes}): not assessed by the tables ({label})")
            }
            (OutsideRangePolicy::Tables, _) => format!(
                "outside the tables' range ({notes}): φ1 = {tables:.2}° read from the tables \
                 held at their end rows ({label})"
            ),
            (
                OutsideRangePolicy::Simulated,
                Some(SimulatedRollBack::Computed {
                    phi1_deg,
                    phi1r_deg,
                    peak_omega_ratio,
                    damping,
                    damping_assumed,
                }),
            ) => format!(
                "outside the tables' range ({notes}): φ1 = {phi1_deg:.2}° from the tool's own \
                 MSC.1/Circ.1200 simulated roll-back angle 0.7·φ1r (φ1r = {phi1r_deg:.2}° at \
                 ω/ω0 = {peak_omega_ratio:.3}; damping {}{damping}) instead of the tables' \
                 {tables:.2}° ({label}): an alternative assessment that the Administration \
                 must accept",
                if *damping_assumed { "ASSUMED: " } else { "" }
            ),
            (OutsideRangePolicy::Simulated, Some(SimulatedRollBack::Unavailable { reason })) => {
                format!(
                    "outside the tables' range ({notes}): the simulated roll-back angle is not \
                     available ({reason}): not assessed ({label})"
                )
            }
            (OutsideRangePolicy::Simulated, None) => format!(
                "outside the tables' range ({notes}): the simulated roll-back angle was not \
                 supplied: not assessed ({label})"
            ),
        };
        PolicyUse::Applied {
            policy: o.policy,
            set_by: o.set_by,
            outside: d.empirical_range_notes.clone(),
            statement,
        }
    }

    /// φ1 as the policy has it (2.3.4 tables inside the range; see [`OutsideRange`]).
    fn phi1_under_policy(
        &self,
        input: &AssessmentInput,
        d: &mut WeatherDetails,
        tables_deg: f64,
    ) -> Result<f64, Verdict> {
        d.phi1_tables_deg = Some(tables_deg);
        if !d.outside_empirical_range {
            d.phi1_source = Some("tables");
            return Ok(tables_deg);
        }
        if self.outside_range.policy != OutsideRangePolicy::Simulated {
            d.phi1_source = Some("tables_outside_range");
            return Ok(tables_deg);
        }
        d.simulated_rollback = input.simulated_rollback.clone();
        let not_assessed = |why: String| Verdict::NeedsAlternativeAssessment {
            reason: format!(
                "the ship is outside the range of the roll formula's tables ({}); {}: {why}: \
                 not assessed",
                d.empirical_range_notes.join("; "),
                self.outside_range.label()
            ),
        };
        match &input.simulated_rollback {
            Some(SimulatedRollBack::Computed { phi1_deg, .. }) => {
                d.phi1_source = Some("simulated");
                d.phi1_deg = Some(*phi1_deg);
                Ok(*phi1_deg)
            }
            Some(SimulatedRollBack::Unavailable { reason }) => Err(not_assessed(format!(
                "the simulated roll-back angle is not available ({reason})"
            ))),
            None => Err(not_assessed(
                "the simulated roll-back angle was not supplied".into(),
            )),
        }
    }

    fn run(&self, input: &AssessmentInput, d: &mut WeatherDetails) -> Result<Verdict, Verdict> {
        fn ne(reason: impl Into<String>) -> Verdict {
            Verdict::not_evaluable(reason)
        }
        let Some(w) = input.windage else {
            return Err(ne(
                "the condition gives no windage (area and centroid above the waterline)",
            ));
        };
        if !(input.displacement_t > 0.0
            && input.draft_m > 0.0
            && input.breadth_m > 0.0
            && input.lwl_m > 0.0)
        {
            return Err(ne("displacement, draft, breadth and Lwl must be positive"));
        }
        // 2.3.2 levers
        let z = w.lever_z_m(input.draft_m);
        let lw1 =
            self.wind_pressure_pa * w.area_m2 * z / (1000.0 * crate::G_M_S2 * input.displacement_t);
        let lw2 = self.gust_factor * lw1;
        d.windage_area_m2 = Some(w.area_m2);
        d.windage_centroid_above_wl_m = Some(w.centroid_above_wl_m);
        d.lever_z_m = Some(z);
        d.z_reference = Some(w.reference_name());
        d.windage_source = Some(w.source.describe());
        d.lw1_m = Some(lw1);
        d.lw2_m = Some(lw2);
        // 2.3.4 roll amplitude
        let roll = self.roll_amplitude(input, d).map_err(ne)?;
        let phi1 = self.phi1_under_policy(input, d, roll.phi1_deg)?;
        // 2.3.1 steady heel φ0 and its limit
        let ctx = input.angle_context();
        let phi0_limit = self
            .phi0_max_deg
            .eval_deg(&ctx)
            .map_err(|e| ne(format!("phi0_max_deg = \"{}\": {e}", self.phi0_max_deg)))?;
        d.phi0_limit_deg = Some(phi0_limit);
        let curve = input.curve;
        let (lo, hi) = input.curve_range_deg();
        let phis = static_heel_deg(curve)
            .ok_or_else(|| ne("no static equilibrium (GZ = 0) within the computed curve"))?;
        d.phi_static_deg = Some(phis);
        let still_rising = curve.slope_per_rad(hi).is_some_and(|s| s > 0.0);
        let Some(phi0) = first_intercept_up(curve, phis, |_| lw1) else {
            return Err(if hi >= phi0_limit || !still_rising {
                Verdict::fail(format!(
                    "GZ never reaches the steady wind lever lw1 = {lw1:.4} m: no φ0"
                ))
            } else {
                ne(format!(
                    "GZ does not reach lw1 = {lw1:.4} m before the curve ends at {hi}°"
                ))
            });
        };
        d.phi0_deg = Some(phi0);
        let mut failures: Vec<String> = Vec::new();
        // Stopping early: a failure already found still decides the verdict.
        let stop = |failures: &[String], reason: String| {
            if failures.is_empty() {
                ne(reason)
            } else {
                Verdict::fail(format!("{}; then: {reason}", failures.join("; ")))
            }
        };
        if phi0 > phi0_limit {
            failures.push(format!(
                "φ0 = {phi0:.2}° exceeds the limit {phi0_limit:.2}° (\"{}\")",
                self.phi0_max_deg
            ));
        }
        // roll-back angle
        let phir = phi0 - phi1;
        d.phi_rollback_deg = Some(phir);
        if phir < lo {
            return Err(stop(
                &failures,
                format!(
                "the roll-back angle φ0 − φ1 = {phir:.2}° lies below the curve's first heel {lo}°: \
                 GZ at negative heel must be computed to at least that angle"
            ),
            ));
        }
        let phi2_limit = self.phi2_max_deg.eval_deg(&ctx).map_err(|e| {
            stop(
                &failures,
                format!("phi2_max_deg = \"{}\": {e}", self.phi2_max_deg),
            )
        })?;
        d.phi2_limit_deg = Some(phi2_limit);
        // gust lever intercepts
        let Some(phi_lw2) = first_intercept_up(curve, phi0, |_| lw2) else {
            return Err(if still_rising && hi < phi2_limit {
                stop(
                    &failures,
                    format!("GZ does not reach lw2 = {lw2:.4} m before the curve ends at {hi}°"),
                )
            } else {
                failures.push(format!(
                    "the gust lever lw2 = {lw2:.4} m never meets the GZ curve"
                ));
                Verdict::fail(failures.join("; "))
            });
        };
        d.phi_lw2_deg = Some(phi_lw2);
        // φc: where GZ falls back below lw2, searched from just past the first intercept
        let phic = first_intercept_up(curve, phi_lw2 + 1e-6, |_| lw2);
        d.phic_deg = phic;
        d.phic_status = if phic.is_some() {
            InterceptStatus::Found
        } else {
            InterceptStatus::BeyondTheCurve
        };
        let phi2 = phi2_limit.min(phic.unwrap_or(f64::INFINITY));
        if phi2 > hi {
            return Err(stop(
                &failures,
                format!(
                    "φ2 = min(\"{}\", φc) = {phi2:.2}° lies beyond the curve's last heel {hi}°",
                    self.phi2_max_deg
                ),
            ));
        }
        d.phi2_deg = Some(phi2);
        // 2.3.3 areas, bounded above by lw2
        let rad = |deg: f64| deg.to_radians();
        let gz_a = curve
            .area_mrad(phir, phi_lw2)
            .ok_or_else(|| stop(&failures, "area a outside the curve".into()))?;
        let area_a = lw2 * rad(phi_lw2 - phir) - gz_a;
        let area_b = if phi2 > phi_lw2 {
            curve
                .area_mrad(phi_lw2, phi2)
                .ok_or_else(|| stop(&failures, "area b outside the curve".into()))?
                - lw2 * rad(phi2 - phi_lw2)
        } else {
            failures.push(format!(
                "φ2 = {phi2:.2}° is not beyond the first lw2 intercept {phi_lw2:.2}°: area b is zero"
            ));
            0.0
        };
        d.area_a_mrad = Some(area_a);
        d.area_b_mrad = Some(area_b);
        d.b_over_a = (area_a > 0.0).then(|| area_b / area_a);
        if area_b < area_a {
            failures.push(format!(
                "area b = {area_b:.4} m·rad is less than area a = {area_a:.4} m·rad"
            ));
        }
        Ok(if !failures.is_empty() {
            Verdict::fail(failures.join("; "))
        } else if d.outside_empirical_range && self.outside_range.policy == OutsideRangePolicy::Fail
        {
            Verdict::NeedsAlternativeAssessment {
                reason: format!(
                    "b ≥ a by the tables, but the ship is outside the range of the roll \
                     formula's tables ({}): not assessed by the tables ({}); an alternative \
                     assessment (MSC.1/Circ.1200) is required",
                    d.empirical_range_notes.join("; "),
                    self.outside_range.label()
                ),
            }
        } else {
            Verdict::Pass
        })
    }
}

#[cfg(test)]
#[path = "weather_tests.rs"]
mod tests;

#[cfg(test)]
#[path = "weather_policy_tests.rs"]
mod policy_tests;
