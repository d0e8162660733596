//! The weather criterion simulated beside the classical one (IS Code 2008 Part A 2.3;
//! MSC.1/Circ.1200 §4; Matusiak, Dynamics of a Rigid Ship, §11.3): Ship + condition → engine GZ
//! curve (both sides, computed) → classical [`WeatherDetails`] → 1-DOF roll model → four scenarios
//! → [`WeatherSimSummary`].
//!
//! Choices, all reported in the output:
//! * **Inertia** from the natural roll period T (the condition's `roll_period_s`, else the
//!   IS Code 2.3.4 T = 2CB/√GM the rule computed): I + a44 = Δ g GM (T/2π)².
//! * **Damping** by the one policy of `dynamics::damping_policy` (given ζ, measured
//!   `[damping]`, simplified Ikeda at zero speed fitted to b1 + b2 over 5–30°, else an
//!   ASSUMED ζ = 0.05 with a warning saying why), reduced with the model's inertia and ω0.
//! * **Sway–roll wind force**: the steady couple keeps the rule's moment,
//!   F (z_w − z_r) = Δ g lw2, with z_w = T + the windage centroid above the waterline and the
//!   water's reaction at z_r = 0.65 T [5.33–5.34]; so F = Δ g lw2 / (z_w − z_r). Before the
//!   gust the ship drifts steadily under the mean wind F/gust_factor; cross-flow drag
//!   coefficient 1.0 on L·T.
//! * **Beam seas**: Circ.1200 Table 4.5.1 steepness s(T), r from the rule (0.73 + 0.6 OG/d).
//!   Three-step φ1r with Bertin's N(φ) implied by the model's damping: for b1 φ̇ + b2 φ̇|φ̇|,
//!   the decrement per half cycle at amplitude φ is Δφ = π ζ1 φ + (4/3)(b2/I) φ², N = Δφ/φ²
//!   in 1/deg (damping.rs `bertin_n_per_deg`), tabulated every 2.5° up to 50°.
//! * **Irregular seas** (a choice, not a rule): JONSWAP, Hs = 9 m (WMO probable wave height
//!   of Beaufort 10, the force of the 26 m/s Circ.1200 wind), spectral peak at the natural
//!   roll frequency (T1 = 5.242/ω0), the rule's r; Davenport gusts about 26 m/s scaling the
//!   steady-wind moment Δ g lw1 with (U(t)/U)².

use super::case::Case;
use super::rollback::{beam_sea_rollback, condition_roll_model, RollModelError};
use crate::assessment::dynamic::{
    BeamSeaSummary, GustSummary, IrregularSummary, ResponsePoint, ResponseStatus, RunEnd,
    ValueStatus, WeatherSimSummary,
};
use crate::dynamics::damping::{bertin_n_per_deg, BertinPoint};
use crate::dynamics::damping_policy::{DampingSource, ResolvedDamping};
use crate::dynamics::history::TimeHistory;
use crate::dynamics::march::Stop;
use crate::dynamics::roll_setup::PeriodSource;
use crate::dynamics::scenarios::{
    dynamic_lever_angle, gust_from_rollback, gust_sway_roll, irregular_beam_sea_observed,
    three_step_rollback, GustResult, GustSpec, IrregularInput, Realisations, ScenarioError,
};
use crate::dynamics::sway_roll::{SwayRollError, SwayRollModel};
use crate::dynamics::waves::spectrum::WaveSpectrum;
use crate::hydrostatics::condition::ConditionError;
use crate::progress::{Progress, Silent};
use crate::rules::{OutsideRangePolicy, PolicyUse, RuleSet, Verdict, WeatherDetails, WeatherRule};
use serde::Serialize;
use std::f64::consts::PI;
use thiserror::Error;

/// Seed of the irregular realisations when none is given (the IS Code's year).
pub const DEFAULT_SEED: u64 = 2008;
/// Frequencies of Circ.1200 §4.5 (ω/ω0).
pub(crate) const OMEGA_RATIOS: [f64; 7] = [0.8, 0.9, 0.95, 0.975, 1.0, 1.05, 1.2];
/// Irregular sea: significant height (m) and mean wind (m/s), see the module doc.
pub(crate) const IRREGULAR_HS_M: f64 = 9.0;
pub(crate) const MEAN_WIND_M_S: f64 = 26.0;
/// Ramp of the irregular waves and gusts, s (Matusiak, Dynamics of a Rigid Ship, eq. (10.7): T_f ≈
/// 50 s full scale).
pub(crate) const IRREGULAR_RAMP_S: f64 = 50.0;
/// Roll cycles an irregular realisation must hold after its ramp: its largest heel is an
/// extreme over its cycles, and a record of fewer cycles (or one still in the ramp, where
/// the sea has not built up) would report "no exceedance" of a sea it never met.
pub(crate) const MIN_IRREGULAR_ROLL_CYCLES: f64 = 10.0;
/// Cross-flow drag coefficient of the sway–roll model (on L·T).
pub(crate) const SWAY_DRAG_COEFFICIENT: f64 = 1.0;

#[derive(Debug, Error)]
pub enum WeatherSimError {
    #[error(transparent)]
    Ship(#[from] crate::ship::ShipError),
    #[error(transparent)]
    Condition(#[from] ConditionError),
    #[error("the rule set has no weather criterion (kind = \"weather\")")]
    NoWeatherRule,
    #[error("condition {condition:?}: the classical weather criterion gives no {what}, which the simulation needs ({reason})")]
    Classical {
        condition: String,
        what: &'static str,
        reason: String,
    },
    #[error("condition {condition:?}: {source}")]
    RollModel {
        condition: String,
        source: RollModelError,
    },
    #[error(
        "condition {condition:?}: irregular realisations of {} s cannot hold the {IRREGULAR_RAMP_S} s \
         ramp of the sea and {MIN_IRREGULAR_ROLL_CYCLES} roll cycles of T_φ = {period_s:.2} s after it: \
         the duration must be at least {min_s:.0} s",
        seconds_text(*.duration_s)
    )]
    DurationTooShort {
        condition: String,
        duration_s: f64,
        period_s: f64,
        min_s: f64,
    },
    #[error("condition {condition:?}: sway–roll model: {source}")]
    SwayRoll {
        condition: String,
        source: SwayRollError,
    },
    #[error("condition {condition:?}: {scenario}: {source}")]
    Scenario {
        condition: String,
        scenario: &'static str,
        source: ScenarioError,
    },
}

/// Run options (checked by the caller).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeatherSimOptions {
    /// Number of irregular-sea realisations.
    pub realisations: usize,
    /// Length of each irregular realisation, s.
    pub duration_s: f64,
    /// Seed of the realisations (the same seed gives bit-identical output).
    pub seed: u64,
}

impl Default for WeatherSimOptions {
    fn default() -> Self {
        Self {
            realisations: 20,
            duration_s: 3600.0,
            seed: DEFAULT_SEED,
        }
    }
}

/// The roll model as built for this condition.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct RollModelInfo {
    /// Displacement the model is built on (the upright equilibrium), t.
    pub displacement_t: f64,
    /// GM of the restoring (the GZ curve), m.
    pub gm_m: f64,
    /// Free-surface-corrected KG, m.
    pub kg_fluid_m: f64,
    /// Mean moulded draught of the weather criterion, m.
    pub draft_m: f64,
    /// Natural roll period T_φ of the case's roll setup, s.
    pub natural_period_s: f64,
    /// `measured` (the condition's roll_period_s) or `formula` (IS Code 2.3.4).
    pub period_source: String,
    /// Roll inertia I + a44 = Δ·g·GM·(T_φ/2π)², kg·m².
    pub inertia_kgm2: f64,
    /// The damping policy's choice and where it came from (`assumed` when assumed).
    pub damping: ResolvedDamping,
    /// The damping as the model uses it: the policy's sentence and the reduced b1, b2.
    pub damping_text: String,
    /// Linear damping b1 of b1·φ̇ + b2·φ̇|φ̇|, N·m·s.
    pub b1_nms: f64,
    /// Quadratic damping b2, N·m·s².
    pub b2_nms2: f64,
    /// Equivalent linear ratio at 10° amplitude (b1 and b2 together).
    pub zeta_at_10_deg: f64,
    /// The engine's GZ curve the model uses (both sides computed).
    pub heel_deg: Vec<f64>,
    /// GZ at `heel_deg`, m.
    pub gz_m: Vec<f64>,
}

/// Extra numbers of the scenarios beyond the summary's keys.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct ScenarioDetails {
    /// Time step of the gust runs, T_φ/400, s.
    pub time_step_s: f64,
    /// Gust duration, 3·T_φ, s.
    pub gust_duration_s: f64,
    /// Gust wind force giving the lever lw2 about the reaction height, N.
    pub sway_force_n: f64,
    /// Height of the windage centroid above the keel, m.
    pub windage_centroid_above_keel_m: f64,
    /// Height of the lateral water reaction above the keel, 0.65·d, m.
    pub reaction_height_m: f64,
    /// Steady drift under the steady wind the sway–roll gust starts from, m/s.
    pub initial_drift_m_s: f64,
    /// Effective wave slope coefficient r of the beam-sea runs.
    pub beam_sea_r: Option<f64>,
    /// ω/ω0 of the resonant peak in regular beam seas.
    pub beam_sea_peak_omega_ratio: Option<f64>,
    /// ω/ω0 at which the ship capsized (or left the GZ curve) in regular beam seas: then
    /// φ1r has no steady value and the reported peak is over the other frequencies only.
    pub beam_sea_capsized_at_omega_ratios: Vec<f64>,
    /// Bertin's N at the three-step method's φ1r (Circ.1200 §4.6), 1/deg.
    pub three_step_n_per_deg: Option<f64>,
    /// The irregular sea and wind.
    pub irregular_spectrum: String,
    /// Heel the irregular realisations start from, deg.
    pub irregular_start_heel_deg: Option<f64>,
    /// Times of the capsizes in the irregular realisations, s.
    pub irregular_capsize_times_s: Vec<f64>,
}

/// Everything `weather-sim` reports: the classical details (`classical`, the Code's tables
/// whatever the policy: the scenarios start from them), the rule's verdict under its
/// outside-range policy, and the summary.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct WeatherSimOutput {
    /// The ship's name.
    pub ship: String,
    /// The condition's name.
    pub condition: String,
    /// The weather criterion by the Code's tables (the scenarios start from them).
    pub classical: WeatherDetails,
    /// The verdict `assess` gives the weather criterion (same policy, same simulated φ1).
    pub classical_verdict: Verdict,
    /// How the outside-range policy was applied.
    pub classical_outside_range: PolicyUse,
    /// The 1-DOF roll model the scenarios use.
    pub model: RollModelInfo,
    /// The scenarios' results.
    #[serde(flatten)]
    pub summary: WeatherSimSummary,
    /// Extra numbers of the scenarios.
    pub details: ScenarioDetails,
}

/// The classical evaluation (the Code's tables).
struct Classical {
    rule: WeatherRule,
    details: WeatherDetails,
    verdict: Verdict,
}

fn classical(case: &Case, rules: &RuleSet) -> Result<Classical, WeatherSimError> {
    let rule = rules.weather_rule().ok_or(WeatherSimError::NoWeatherRule)?;
    let input = case.rule_input();
    // The scenarios start from the Code's own numbers (φ1 of the tables), whatever the policy.
    let mut tables = rule.clone();
    tables.outside_range.policy = OutsideRangePolicy::Tables;
    let e = tables.evaluate_details(&input);
    Ok(Classical {
        rule: rule.clone(),
        details: e.details,
        verdict: e.pass,
    })
}

/// Seconds for a message: powers of ten when very small or large.
fn seconds_text(v: f64) -> String {
    if (1e-3..1e7).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

fn need(
    v: Option<f64>,
    cond: &str,
    what: &'static str,
    verdict: &Verdict,
) -> Result<f64, WeatherSimError> {
    v.ok_or_else(|| WeatherSimError::Classical {
        condition: cond.to_string(),
        what,
        reason: match verdict {
            Verdict::Fail { reason: Some(r) }
            | Verdict::NotEvaluable { reason: r }
            | Verdict::NeedsAlternativeAssessment { reason: r } => r.clone(),
            _ => "not computed".into(),
        },
    })
}

fn summary_of(
    g: &GustResult,
    classical: &Result<f64, String>,
    phi2: f64,
    start: f64,
    d: &str,
) -> GustSummary {
    let pass = g.capsized.is_none() && g.stop.is_none() && g.max_heel_deg < phi2;
    GustSummary {
        max_heel_deg: g.max_heel_deg,
        time_of_max_s: g.time_of_max_s,
        classical_max_heel_deg: classical.as_ref().ok().copied(),
        classical_status: match classical {
            Ok(_) => ValueStatus::Computed,
            Err(reason) => ValueStatus::NotComputed {
                reason: reason.clone(),
            },
        },
        phi2_deg: phi2,
        pass,
        capsize_time_s: g.capsized,
        end: RunEnd::from_stop(g.stop),
        start_heel_deg: start,
        damping: d.to_string(),
        history: TimeHistory {
            time_s: g.time_s.clone(),
            heel_deg: g.heel_deg.clone(),
        },
    }
}

fn stop_warning(name: &str, g: &GustResult) -> Option<String> {
    match g.stop {
        Some(Stop::Capsize { time_s, heel_deg }) => Some(format!(
            "{name}: capsize at t = {time_s:.2} s (heel {heel_deg:.1}° beyond the vanishing angle)"
        )),
        Some(Stop::OutOfRange { time_s, heel_deg }) => Some(format!(
            "{name}: stopped at t = {time_s:.2} s, heel {heel_deg:.1}° beyond the computed GZ curve"
        )),
        None => None,
    }
}

/// Runs the classical criterion and the four scenarios on `case`.
pub fn weather_sim(
    case: &Case,
    rules: &RuleSet,
    opt: &WeatherSimOptions,
) -> Result<WeatherSimOutput, WeatherSimError> {
    weather_sim_observed(case, rules, opt, &Silent)
}

/// [`weather_sim`], telling `progress` how far it is: one stage, a step for each of the
/// gust, sway–roll and beam-sea scenarios and one for each irregular realisation.
pub fn weather_sim_observed(
    case: &Case,
    rules: &RuleSet,
    opt: &WeatherSimOptions,
    progress: &dyn Progress,
) -> Result<WeatherSimOutput, WeatherSimError> {
    let cond = &case.condition;
    let c = classical(case, rules)?;
    let name = cond.name.as_str();
    let d = &c.details;
    let lw1 = need(d.lw1_m, name, "steady wind lever lw1", &c.verdict)?;
    let lw2 = need(d.lw2_m, name, "gust lever lw2", &c.verdict)?;
    let phir = need(
        d.phi_rollback_deg,
        name,
        "roll-back angle φ0 − φ1",
        &c.verdict,
    )?;
    let phi1_rule = need(d.phi1_deg, name, "roll angle φ1", &c.verdict)?;
    let phi2 = need(d.phi2_deg, name, "angle φ2", &c.verdict)?;
    // the case's period, which every roll model of the case uses
    let period = case
        .roll
        .as_ref()
        .map_err(|e| WeatherSimError::RollModel {
            condition: name.into(),
            source: e.clone().into(),
        })?
        .period_s();
    let r_coef = need(d.r, name, "effective wave slope coefficient r", &c.verdict)?;
    let centroid = need(
        d.windage_centroid_above_wl_m,
        name,
        "windage centroid",
        &c.verdict,
    )?;
    let min_s = IRREGULAR_RAMP_S + MIN_IRREGULAR_ROLL_CYCLES * period;
    if opt.duration_s.is_nan() || opt.duration_s < min_s {
        return Err(WeatherSimError::DurationTooShort {
            condition: name.into(),
            duration_s: opt.duration_s,
            period_s: period,
            min_s: min_s.ceil(),
        });
    }
    let mut warnings = case.warnings.clone();
    if let Some(t) = d
        .roll_period_s
        .filter(|t| (t - period).abs() > 1e-9 * period)
    {
        warnings.push(format!(
            "the weather criterion's roll period {t:.3} s (its rule file's constants) differs from the case's {period:.3} s (IS Code 2008 Part A 2.3.4), which the simulation uses"
        ));
    }
    progress.begin(
        &format!("weather simulation, condition {name:?}"),
        3 + opt.realisations as u64,
    );

    let crm = condition_roll_model(case).map_err(|source| WeatherSimError::RollModel {
        condition: name.into(),
        source,
    })?;
    let model = &crm.model;
    let damping = &crm.setup.damping;
    let gm = model.restoring.gm_m;
    if damping.assumed {
        warnings.push(format!("roll damping: {}", damping.text));
    }
    let lq = model.lin_quad;
    let damping_text = match &damping.source {
        DampingSource::SimplifiedIkeda { .. } | DampingSource::Measured { .. } => format!(
            "{}; as modelled: b1 = {:.4e} N·m·s, b2 = {:.4e} N·m·s²{}",
            damping.text,
            lq.b1,
            lq.b2,
            match damping.source {
                DampingSource::SimplifiedIkeda { .. } => " (zero speed, fitted over 5–30°)",
                _ => "",
            }
        ),
        _ => damping.text.clone(),
    };
    let scen = |scenario: &'static str| {
        move |source| WeatherSimError::Scenario {
            condition: name.to_string(),
            scenario,
            source,
        }
    };

    // Scenarios 1 and 2: the gust from the roll-back angle.
    let dt = period / 400.0;
    let gust_duration = 3.0 * period;
    let g1 = gust_from_rollback(model, phir, lw2, gust_duration, dt).map_err(scen("gust"))?;
    progress.step();
    let phi_dyn = dynamic_lever_angle(&model.restoring, phir, lw2).map_err(|e| {
        warnings.push(format!("classical dynamic-lever angle: {e}"));
        e.to_string()
    });
    let draft = d.draft_m;
    let z_w = draft + centroid;
    let z_r = 0.65 * draft;
    let force = model.weight_n() * lw2 / (z_w - z_r);
    let sway = SwayRollModel::new(
        model.clone(),
        case.resolved.kg_fluid_m,
        draft,
        case.particulars.lpp_m,
        cond.water_density_t_m3 * 1000.0,
        SWAY_DRAG_COEFFICIENT,
    )
    .map_err(|source| WeatherSimError::SwayRoll {
        condition: name.into(),
        source,
    })?;
    let v0 = sway.steady_drift_m_s(force / d.gust_factor);
    let g2 = gust_sway_roll(&sway, phir, force, z_w, v0, gust_duration, dt)
        .map_err(scen("sway–roll gust"))?;
    progress.step();
    warnings.extend(stop_warning("gust", &g1));
    warnings.extend(stop_warning("sway–roll gust", &g2));
    let gust = summary_of(&g1, &phi_dyn, phi2, phir, &damping_text);
    let sway_roll = summary_of(&g2, &phi_dyn, phi2, phir, &damping_text);

    // Scenario 3: resonant beam seas, the roll-back angle the `simulated` policy uses.
    let run = beam_sea_rollback(&crm, period, r_coef).map_err(scen("beam seas"))?;
    progress.step();
    let steepness = run.steepness;
    let mut beam_capsized = Vec::new();
    let (beam_sea, beam_sea_status, peak_ratio, n_three) = match &run.result {
        None => {
            let reason = match &run.rollback {
                crate::rules::SimulatedRollBack::Unavailable { reason } => reason.clone(),
                _ => "not run".into(),
            };
            warnings.push(format!(
                "beam seas: {reason}; the simulated roll-back angle is not evaluated"
            ));
            (None, ValueStatus::NotComputed { reason }, None, None)
        }
        Some(b) => {
            for p in b.response.iter().filter(|p| !p.converged) {
                warnings.push(match p.stop {
                    Some(Stop::Capsize { time_s, .. }) | Some(Stop::OutOfRange { time_s, .. }) => {
                        beam_capsized.push(p.omega_ratio);
                        format!(
                            "beam seas at ω/ω0 = {}: capsize or GZ range left at t = {time_s:.1} s",
                            p.omega_ratio
                        )
                    }
                    None => format!(
                        "beam seas at ω/ω0 = {}: no steady state within 4000 periods",
                        p.omega_ratio
                    ),
                });
            }
            let table: Vec<BertinPoint> = (1..=20)
                .map(|i| {
                    let a = 2.5 * i as f64;
                    BertinPoint {
                        amplitude_deg: a,
                        n_per_deg: bertin_n_per_deg(&lq, model.inertia_kgm2, model.omega0(), a),
                    }
                })
                .collect();
            let three = three_step_rollback(r_coef, steepness, &table);
            let three_step_status = match &three {
                Ok(t) if t.n_clamped => {
                    let why = format!(
                        "φ1r = {:.1}° lies beyond the N table (2.5–50°): N held at its end row",
                        t.phi1r_deg
                    );
                    warnings.push(format!("three-step: {why}"));
                    ValueStatus::Computed
                }
                Ok(_) => ValueStatus::Computed,
                Err(e) => {
                    warnings.push(format!("three-step roll-back angle: {e}"));
                    ValueStatus::NotComputed {
                        reason: e.to_string(),
                    }
                }
            };
            let summary = BeamSeaSummary {
                roll_amplitude_deg: b.peak.map(|p| p.amplitude_deg),
                rollback_deg: b.peak.map(|p| p.rollback_deg),
                peak_omega_ratio: b.peak.map(|p| p.omega_ratio),
                simulated_rollback: run.rollback.clone(),
                rule_rollback_deg: phi1_rule,
                three_step_rollback_deg: three.as_ref().ok().map(|t| t.phi1_deg),
                three_step_status,
                steepness,
                response: b.response.iter().map(response_point).collect(),
            };
            (
                Some(summary),
                ValueStatus::Computed,
                b.peak.map(|p| p.omega_ratio),
                three.ok().map(|t| t.n_per_deg),
            )
        }
    };

    // Scenario 4: irregular beam seas with gusty wind.
    let omega0 = model.omega0();
    let spectrum = WaveSpectrum::Jonswap {
        hs_m: IRREGULAR_HS_M,
        t1_s: (4.0 * 944.0 / 5.0f64).powf(0.25) / omega0,
    };
    let input = IrregularInput {
        spectrum,
        r: r_coef,
        n_components: 200,
        dt_s: (period / 80.0).min(0.1),
        ramp_s: IRREGULAR_RAMP_S,
    };
    let gust_spec = GustSpec {
        mean_wind_m_s: MEAN_WIND_M_S,
        mean_moment_nm: model.weight_n() * lw1,
        n_components: 200,
    };
    let irr = irregular_beam_sea_observed(
        model,
        &input,
        Some(&gust_spec),
        &Realisations {
            count: opt.realisations,
            duration_s: opt.duration_s,
            seed: opt.seed,
        },
        phi2,
        &|| progress.step(),
    )
    .map_err(scen("irregular beam seas"))?;
    if !irr.out_of_range.is_empty() {
        warnings.push(format!(
            "irregular seas: {} realisation(s) left the computed GZ curve",
            irr.out_of_range.len()
        ));
    }
    let WaveSpectrum::Jonswap { t1_s, .. } = spectrum else {
        unreachable!()
    };
    let mut runs = vec![RunEnd::Completed; irr.realisations];
    for e in &irr.capsizes {
        runs[e.realisation] = RunEnd::Capsized {
            time_s: e.time_s,
            heel_deg: e.heel_deg,
        };
    }
    for e in &irr.out_of_range {
        runs[e.realisation] = RunEnd::LeftGzCurve {
            time_s: e.time_s,
            heel_deg: e.heel_deg,
        };
    }
    let irregular = IrregularSummary {
        realisations: irr.realisations,
        duration_s: irr.duration_s,
        seed: irr.seed,
        max_heel_deg: irr.max_heel_deg.clone(),
        runs,
        exceedances: irr.exceedances,
        phi2_deg: phi2,
        capsizes: irr.capsizes.len(),
        left_gz_curve: irr.out_of_range.len(),
        hs_m: IRREGULAR_HS_M,
        t1_s,
        wind_speed_m_s: MEAN_WIND_M_S,
    };

    let mut comparison = comparison(&gust, &sway_roll, beam_sea.as_ref(), phi1_rule);
    if !beam_capsized.is_empty() {
        comparison.push_str(&format!(
            " In the Circ.1200 regular waves the ship capsized at ω/ω0 = {beam_capsized:?}: \
             φ1r has no steady value there and the simulated roll-back angle is only a lower bound."
        ));
    }

    // The rule's verdict under its outside-range policy, with the simulated φ1 just computed.
    let mut rule_in = case.rule_input();
    if c.rule.needs_simulated_rollback(&rule_in) {
        rule_in.simulated_rollback = Some(run.rollback.clone());
    }
    let verdict = c.rule.evaluate_details(&rule_in);

    let model_info = RollModelInfo {
        displacement_t: model.displacement_t,
        gm_m: gm,
        kg_fluid_m: case.resolved.kg_fluid_m,
        draft_m: draft,
        natural_period_s: period,
        period_source: match crm.setup.period.source {
            PeriodSource::Given => "measured",
            PeriodSource::Formula => "formula",
        }
        .to_string(),
        inertia_kgm2: model.inertia_kgm2,
        damping: damping.clone(),
        damping_text,
        b1_nms: lq.b1,
        b2_nms2: lq.b2,
        zeta_at_10_deg: lq.b1 / (2.0 * model.inertia_kgm2 * model.omega0())
            + 4.0 / (3.0 * PI) * lq.b2 / model.inertia_kgm2 * 10f64.to_radians(),
        heel_deg: case.curve().heel_deg.clone(),
        gz_m: case.curve().gz_m.clone(),
    };
    let mut summary = WeatherSimSummary {
        gust: Some(gust),
        sway_roll: Some(sway_roll),
        beam_sea,
        beam_sea_status,
        irregular: Some(irregular),
        damping: damping.clone(),
        findings: Vec::new(),
        comparison,
        warnings,
    };
    summary.findings = super::findings::findings(&summary);
    Ok(WeatherSimOutput {
        ship: case.ship_name.clone(),
        condition: name.to_string(),
        classical: c.details.clone(),
        classical_verdict: verdict.pass,
        classical_outside_range: verdict.outside_range,
        model: model_info,
        summary,
        details: ScenarioDetails {
            time_step_s: dt,
            gust_duration_s: gust_duration,
            sway_force_n: force,
            windage_centroid_above_keel_m: z_w,
            reaction_height_m: z_r,
            initial_drift_m_s: v0,
            beam_sea_r: Some(r_coef),
            beam_sea_peak_omega_ratio: peak_ratio,
            beam_sea_capsized_at_omega_ratios: beam_capsized.clone(),
            three_step_n_per_deg: n_three,
            irregular_spectrum: format!(
                "JONSWAP Hs {IRREGULAR_HS_M} m, T1 {t1_s:.2} s (peak at ω0); Davenport gusts about {MEAN_WIND_M_S} m/s"
            ),
            irregular_start_heel_deg: Some(irr.start_heel_deg),
            irregular_capsize_times_s: irr.capsizes.iter().map(|e| e.time_s).collect(),
        },
    })
}

fn response_point(p: &crate::dynamics::scenarios::ResponsePoint) -> ResponsePoint {
    ResponsePoint {
        omega_ratio: p.omega_ratio,
        amplitude_deg: p.amplitude_deg,
        status: match p.stop {
            Some(Stop::Capsize { time_s, heel_deg }) => {
                ResponseStatus::Capsized { time_s, heel_deg }
            }
            Some(Stop::OutOfRange { time_s, heel_deg }) => {
                ResponseStatus::LeftGzCurve { time_s, heel_deg }
            }
            None if p.converged => ResponseStatus::Steady,
            None => ResponseStatus::NotSteady,
        },
    }
}

/// The comparison sentence: classical dynamic angle against the simulated gust maxima, and the
/// simulated against the rule's roll-back angle.
fn comparison(
    gust: &GustSummary,
    sway: &GustSummary,
    beam: Option<&BeamSeaSummary>,
    phi1_rule: f64,
) -> String {
    let sim = |g: &GustSummary| match g.capsize_time_s {
        Some(t) => format!("capsizes at t = {t:.1} s"),
        None => format!("reaches {:.2}°", g.max_heel_deg),
    };
    let mut s = match (gust.classical_max_heel_deg, gust.capsize_time_s) {
        (Some(c), None) => {
            let diff = c - gust.max_heel_deg;
            let which = if diff >= 0.0 {
                format!("the classical dynamic-lever angle {c:.2}° is more conservative than the simulated gust maximum {:.2}° by {diff:.2}°", gust.max_heel_deg)
            } else {
                format!("the simulated gust maximum {:.2}° exceeds the classical dynamic-lever angle {c:.2}° by {:.2}°: the simulation is more conservative", gust.max_heel_deg, -diff)
            };
            format!("Gust from the roll-back angle: {which}")
        }
        (None, None) => format!(
            "Gust from the roll-back angle: the classical energy balance does not close (see warnings); the simulated gust {}",
            sim(gust)
        ),
        (c, Some(_)) => format!(
            "Gust from the roll-back angle: the simulated ship {}{}",
            sim(gust),
            c.map(|c| format!(" while the classical dynamic-lever angle is {c:.2}°: the simulation is more conservative")).unwrap_or_default()
        ),
    };
    s.push_str(&format!(
        "; with sway–roll the simulated ship {}",
        sim(sway)
    ));
    match beam.and_then(|b| b.rollback_deg) {
        Some(r) => s.push_str(&format!(
            ". Simulated roll-back angle 0.7·φ1r = {r:.2}° against the rule's φ1 = {phi1_rule:.2}° ({:+.2}°).",
            r - phi1_rule
        )),
        None if beam.is_some() => s.push_str(&format!(
            ". Simulated roll-back angle not evaluated (no frequency reached a steady state); the rule's φ1 = {phi1_rule:.2}°."
        )),
        None => s.push_str(&format!(
            ". Simulated roll-back angle not evaluated (undamped model); the rule's φ1 = {phi1_rule:.2}°."
        )),
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ship::{load_ship, Ship};

    fn ship(sample: &str) -> Ship {
        let p = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("ships")
            .join(sample)
            .join("ship.toml");
        load_ship(&p).unwrap()
    }

    fn sim(s: &Ship, rules: &RuleSet, opt: &WeatherSimOptions) -> WeatherSimOutput {
        let case = crate::assessment::ShipModel::new(s)
            .case_named("design")
            .unwrap();
        weather_sim(&case, rules, opt).unwrap()
    }

    fn gust(max: f64, classical: Option<f64>, capsize: Option<f64>) -> GustSummary {
        GustSummary {
            max_heel_deg: max,
            time_of_max_s: 1.0,
            classical_max_heel_deg: classical,
            classical_status: match classical {
                Some(_) => ValueStatus::Computed,
                None => ValueStatus::NotComputed {
                    reason: "test".into(),
                },
            },
            phi2_deg: 50.0,
            pass: capsize.is_none() && max < 50.0,
            capsize_time_s: capsize,
            end: match capsize {
                Some(t) => RunEnd::Capsized {
                    time_s: t,
                    heel_deg: 91.0,
                },
                None => RunEnd::Completed,
            },
            start_heel_deg: -10.0,
            damping: String::new(),
            history: TimeHistory::default(),
        }
    }

    #[test]
    fn comparison_names_the_more_conservative_side_and_the_margin() {
        let s = comparison(
            &gust(27.0, Some(30.0), None),
            &gust(25.0, None, None),
            None,
            15.0,
        );
        assert!(s.contains("classical dynamic-lever angle 30.00° is more conservative"));
        assert!(s.contains("by 3.00°") && s.contains("25.00°"), "{s}");
        let s = comparison(
            &gust(31.0, Some(30.0), None),
            &gust(29.0, None, None),
            None,
            15.0,
        );
        assert!(s.contains("the simulation is more conservative") && s.contains("by 1.00°"));
        let s = comparison(
            &gust(80.0, None, Some(12.5)),
            &gust(20.0, None, None),
            None,
            15.0,
        );
        assert!(s.contains("capsizes at t = 12.5 s"), "{s}");
    }

    /// The policy as the simulation resolves it: S175 by Ikeda (its b1, b2 the fit over
    /// 5–30°), the box (Cb = Cm = 1, outside the regression's box) ASSUMED and labelled so in
    /// the model, the gust summaries and the warnings.
    #[test]
    fn damping_follows_the_policy_and_is_labelled() {
        let rules = crate::rules::load_rule_set(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("rules/default.toml"),
        )
        .unwrap();
        let opt = WeatherSimOptions {
            realisations: 1,
            duration_s: 300.0,
            seed: 1,
        };
        let o = sim(&ship("s175"), &rules, &opt);
        let DampingSource::SimplifiedIkeda { fit, .. } = &o.model.damping.source else {
            panic!("{:?}", o.model.damping)
        };
        assert_eq!((fit.b1, fit.b2), (o.model.b1_nms, o.model.b2_nms2));
        assert!(!o.model.damping.assumed && o.summary.damping == o.model.damping);
        let o = sim(&ship("box-barge"), &rules, &opt);
        let d = &o.model.damping;
        assert!(
            d.assumed && d.text.contains("Cb = 1.000 outside"),
            "{}",
            d.text
        );
        assert_eq!(
            o.model.b1_nms,
            2.0 * 0.05 * o.model.inertia_kgm2 * 2.0 * PI / o.model.natural_period_s
        );
        assert!(o.summary.gust.unwrap().damping.starts_with("ASSUMED"));
        assert!(o
            .summary
            .warnings
            .iter()
            .any(|w| w.starts_with("roll damping: ASSUMED")));
    }

    /// Undamped box barge: the simulated gust closes the energy balance of the engine's curve
    /// (computed here with the curve's exact area and a bisection, not the scenario code).
    #[test]
    fn undamped_box_gust_meets_the_energy_balance() {
        let mut s = ship("box-barge");
        s.conditions[0].roll_damping_ratio = Some(0.0);
        let rules = crate::rules::load_rule_set(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("rules/default.toml"),
        )
        .unwrap();
        let opt = WeatherSimOptions {
            realisations: 1,
            duration_s: 300.0,
            seed: 1,
        };
        let o = sim(&s, &rules, &opt);
        let curve = crate::hydrostatics::GzCurve::from_samples(
            o.model.heel_deg.clone(),
            o.model.gz_m.clone(),
            o.model.gm_m,
            o.model.kg_fluid_m,
            o.model.displacement_t,
        )
        .unwrap();
        let (phir, lw2) = (
            o.classical.phi_rollback_deg.unwrap(),
            o.classical.lw2_m.unwrap(),
        );
        let e = |x: f64| curve.area_mrad(phir, x).unwrap() - lw2 * (x - phir).to_radians();
        let (mut lo, mut hi) = (0.0, 60.0);
        assert!(e(lo) < 0.0 && e(hi) > 0.0);
        for _ in 0..60 {
            let m = 0.5 * (lo + hi);
            if e(m) < 0.0 {
                lo = m
            } else {
                hi = m
            }
        }
        let g = o.summary.gust.unwrap();
        assert!(
            (g.max_heel_deg - lo).abs() < 0.05,
            "{} vs {lo}",
            g.max_heel_deg
        );
        assert!(g.pass && g.capsize_time_s.is_none());
        assert!(o.summary.beam_sea.is_none());
    }

    /// One stage with a step per scenario and per realisation, all of them ended; the output
    /// bit-identical to the unobserved run's.
    #[test]
    fn an_observer_sees_each_scenario_and_realisation_and_changes_nothing() {
        let rules = crate::rules::builtin::default_rule_set().unwrap();
        let opt = WeatherSimOptions {
            realisations: 3,
            duration_s: 300.0,
            seed: 7,
        };
        let s = ship("box-barge");
        let case = crate::assessment::ShipModel::new(&s)
            .case_named("design")
            .unwrap();
        let plain = weather_sim(&case, &rules, &opt).unwrap();
        let seen = crate::progress::counting::Counting::default();
        let observed = weather_sim_observed(&case, &rules, &opt, &seen).unwrap();
        assert_eq!(
            serde_json::to_string(&plain).unwrap(),
            serde_json::to_string(&observed).unwrap()
        );
        let stages = seen.stages.lock().unwrap();
        assert_eq!(
            *stages,
            vec![("weather simulation, condition \"design\"".to_string(), 6, 6)]
        );
    }
}
