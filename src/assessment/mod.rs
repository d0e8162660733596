//! The assessment of a ship against a rule set as one serialisable value: `--json`, the
//! HTML report and `compare` all read it. Nothing here computes physics;
//! it resolves each condition, runs the engine once per condition and the rule engine on it.

pub mod dynamic;
pub mod evaluate;
pub mod findings;
pub mod inputs;
pub mod kg_limit;
pub mod rollback;
pub mod weather_sim;

use crate::hydrostatics::condition::{hull_model, ConditionError};
use crate::hydrostatics::gz::SolvedHeel;
use crate::hydrostatics::model::HullModel;
use crate::hydrostatics::upright::Hydrostatics;
use crate::hydrostatics::GzCurve;
use crate::rules::windage::{LeverReference, WindageInput};
use crate::rules::{AssessmentInput, CriterionResult, OutsideRange, RuleSet, SimulatedRollBack};
use crate::ship::{Condition, Ship};
pub use inputs::InputFile;
use serde::Serialize;

/// Version of the JSON layout; raised whenever a key changes meaning or disappears.
pub const SCHEMA_VERSION: u32 = 1;

/// Heels of the curve every assessment uses: both sides, so the weather criterion's
/// roll-back angle lies on the computed curve (not on a mirrored one).
pub fn assessment_heels_deg() -> Vec<f64> {
    (-60..=90).map(f64::from).collect()
}

#[derive(Debug, Clone, Serialize)]
pub struct Assessment {
    pub schema_version: u32,
    pub tool: ToolInfo,
    pub ship: ShipInfo,
    pub rule_set: RuleSetInfo,
    /// The weather criterion's outside-range policy and who set it (`None`: the rule set has
    /// no weather criterion).
    pub outside_range: Option<OutsideRange>,
    pub inputs: Vec<InputFile>,
    /// True only when every criterion of every assessed condition passed.
    pub pass: bool,
    pub conditions: Vec<ConditionResult>,
    pub warnings: Vec<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct ToolInfo {
    pub name: &'static str,
    pub version: &'static str,
}

#[derive(Debug, Clone, Serialize)]
pub struct ShipInfo {
    pub name: String,
    pub file: String,
    pub lpp_m: f64,
    pub breadth_m: f64,
    pub depth_m: f64,
    pub triangles: usize,
    pub bilge_keel_area_m2: f64,
    pub sharp_bilge: bool,
    /// `[identity]` of the ship file (left out of the JSON when blank).
    #[serde(skip_serializing_if = "crate::ship::identity::Identity::is_blank")]
    pub identity: crate::ship::Identity,
    /// Ship-file keys marked as assumed.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub assumed: Vec<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct RuleSetInfo {
    pub name: String,
    pub instrument: String,
    pub paragraphs: Vec<String>,
}

/// One condition: its hydrostatics, its GZ curve and its criteria.
#[derive(Debug, Clone, Serialize)]
pub struct ConditionResult {
    pub name: String,
    pub pass: bool,
    pub displacement_t: f64,
    pub kg_solid_m: f64,
    pub kg_fluid_m: f64,
    pub lcg_m: f64,
    pub tcg_m: f64,
    pub hydrostatics: Hydrostatics,
    pub gz: GzCurve,
    pub solver: SolverRecord,
    pub windage: Option<WindageInput>,
    pub criteria: Vec<CriterionResult>,
    /// The simulated roll-back angle the weather criterion used (policy `simulated`, ship
    /// outside the tables); `None`: not asked for.
    pub simulated_rollback: Option<SimulatedRollBack>,
    /// The weather criterion simulated in the time domain, when it ran (`weather_sim_status`).
    pub weather_sim: Option<dynamic::WeatherSimSummary>,
    pub weather_sim_status: dynamic::StageStatus,
    /// Parametric-roll screening, when requested.
    pub paramroll: Option<crate::paramroll::summary::ParamRollSummary>,
    /// Whether the parametric-roll screening ran (`paramroll` holds it when it did).
    pub paramroll_status: dynamic::StageStatus,
    pub warnings: Vec<String>,
}

/// How hard the equilibrium solver worked on the curve.
#[derive(Debug, Clone, Serialize)]
pub struct SolverRecord {
    pub max_iterations_per_heel: usize,
    pub iteration_limit: usize,
    pub max_residual_volume_m3: f64,
    pub max_residual_lever_m: f64,
}

impl SolverRecord {
    fn from_points(points: &[SolvedHeel], limit: usize) -> Self {
        Self {
            max_iterations_per_heel: points.iter().map(|p| p.iterations).max().unwrap_or(0),
            iteration_limit: limit,
            max_residual_volume_m3: points
                .iter()
                .map(|p| p.residual_volume_m3.abs())
                .fold(0.0, f64::max),
            max_residual_lever_m: points
                .iter()
                .map(|p| p.residual_lever_m.abs())
                .fold(0.0, f64::max),
        }
    }
}

/// Assesses the named conditions (all when `names` is empty).
pub fn assess_ship(
    ship: &Ship,
    rules: &RuleSet,
    names: &[String],
) -> Result<Assessment, ConditionError> {
    let hull = hull_model(ship);
    let conds: Vec<&Condition> = if names.is_empty() {
        ship.conditions.iter().collect()
    } else {
        ship.conditions
            .iter()
            .filter(|c| names.contains(&c.name))
            .collect()
    };
    let conditions = conds
        .iter()
        .map(|c| assess_condition(ship, &hull, rules, c))
        .collect::<Result<Vec<_>, _>>()?;
    let mut warnings = ship.warnings.clone();
    for c in &conditions {
        warnings.extend(c.warnings.iter().cloned());
        for cr in &c.criteria {
            warnings.extend(
                cr.warnings
                    .iter()
                    .map(|w| format!("{} / {}: {w}", c.name, cr.id)),
            );
        }
    }
    let p = &ship.particulars;
    Ok(Assessment {
        schema_version: SCHEMA_VERSION,
        tool: ToolInfo {
            name: "intact",
            version: env!("CARGO_PKG_VERSION"),
        },
        ship: ShipInfo {
            name: ship.name.clone(),
            file: inputs::shown_path(&ship.path),
            lpp_m: p.lpp_m,
            breadth_m: p.breadth_m,
            depth_m: p.depth_m,
            triangles: ship.hull.mesh.triangle_count(),
            bilge_keel_area_m2: p.bilge_keel_area_m2,
            sharp_bilge: p.sharp_bilge,
            identity: ship.identity.clone(),
            assumed: ship.assumed.clone(),
        },
        rule_set: RuleSetInfo {
            name: rules.name.clone(),
            instrument: rules.instrument.clone(),
            paragraphs: rules.paragraphs.clone(),
        },
        outside_range: rules.outside_range(),
        inputs: inputs::input_files(ship, rules),
        pass: !conditions.is_empty() && conditions.iter().all(|c| c.pass),
        conditions,
        warnings,
    })
}

/// The rule engine's view of a condition whose curve and hydrostatics are known.
pub fn rule_input<'a>(
    ship: &Ship,
    cond: &'a Condition,
    curve: &'a GzCurve,
    up: &Hydrostatics,
    kg_fluid_m: f64,
    windage: Option<WindageInput>,
) -> AssessmentInput<'a> {
    let p = &ship.particulars;
    AssessmentInput {
        name: &cond.name,
        curve,
        displacement_t: up.displacement_t,
        draft_m: 0.5 * (up.draft_aft_m + up.draft_fwd_m),
        kg_fluid_m,
        kg_solid_m: Some(cond.kg_m),
        gm0_m: up.gmt_m.unwrap_or(f64::NAN),
        breadth_m: p.breadth_m,
        lwl_m: up.lwl_m,
        cb: up.cb,
        bilge_keel_area_m2: p.bilge_keel_area_m2,
        bar_keel_area_m2: p.bar_keel_area_m2,
        sharp_bilge: p.sharp_bilge,
        windage,
        roll_period_s: cond.roll_period_s,
        deck_edge_immersion_deg: curve.deck_edge_immersion_deg,
        downflooding_deg: curve.downflooding_deg,
        service_speed_kn: cond.service_speed_or(p.service_speed_kn),
        passenger_crowding_moment_tm: cond.passenger_crowding_moment_tm,
        simulated_rollback: None,
    }
}

/// Windage of a condition at its own waterline; the lever Z is taken to half the mean draft
/// (IS Code 2.3.2 allows this approximation).
pub fn condition_windage(ship: &Ship, cond: &Condition, up: &Hydrostatics) -> Option<WindageInput> {
    ship.windage_at(cond, up.draft_aft_m, up.draft_fwd_m)
        .map(|w| WindageInput {
            area_m2: w.area_m2,
            centroid_above_wl_m: w.centroid_above_wl_m,
            lever_reference: LeverReference::HalfDraft,
        })
}

fn assess_condition(
    ship: &Ship,
    hull: &HullModel,
    rules: &RuleSet,
    cond: &Condition,
) -> Result<ConditionResult, ConditionError> {
    let e = evaluate::evaluate_condition(ship, hull, rules, cond)?;
    let (rc, r, a, windage, warnings) = (e.resolved, e.gz, e.assessment, e.windage, e.warnings);
    let limit =
        crate::hydrostatics::equilibrium::SolverSettings::for_length(hull.lpp_m).max_iterations;
    Ok(ConditionResult {
        name: cond.name.clone(),
        pass: a.pass,
        displacement_t: rc.loading.displacement_t,
        kg_solid_m: rc.kg_solid_m,
        kg_fluid_m: rc.kg_fluid_m,
        lcg_m: cond.lcg_m,
        tcg_m: cond.tcg_m,
        hydrostatics: r.upright.clone(),
        solver: SolverRecord::from_points(&r.points, limit),
        gz: r.curve,
        windage,
        criteria: a.criteria,
        simulated_rollback: e.simulated_rollback,
        weather_sim: None,
        weather_sim_status: dynamic::StageStatus::NotRequested,
        paramroll: None,
        paramroll_status: dynamic::StageStatus::NotRequested,
        warnings,
    })
}

/// Adds the simulated weather criterion and the parametric-roll screening to every condition
/// of `a` (the report shows them beside the classical results). A stage that cannot run for
/// a condition leaves its field empty and says why in the condition's warnings.
pub fn add_dynamics(ship: &Ship, rules: &RuleSet, a: &mut Assessment) {
    add_dynamics_observed(ship, rules, a, &crate::progress::Silent);
}

/// [`add_dynamics`], telling `progress` of each condition's simulation and screening (their
/// own stages).
pub fn add_dynamics_observed(
    ship: &Ship,
    rules: &RuleSet,
    a: &mut Assessment,
    progress: &dyn crate::progress::Progress,
) {
    let pr_rules = crate::paramroll::rules::ParamRollRules::builtin();
    let opts = weather_sim::WeatherSimOptions::default();
    let td = crate::paramroll::screen::TimeDomainSettings::default();
    for c in &mut a.conditions {
        match weather_sim::weather_sim_observed(ship, rules, &c.name, &opts, progress) {
            Ok(o) => {
                c.weather_sim = Some(o.summary);
                c.weather_sim_status = dynamic::StageStatus::Run;
            }
            Err(e) => {
                c.weather_sim_status = dynamic::StageStatus::Failed {
                    reason: e.to_string(),
                };
                c.warnings
                    .push(format!("weather criterion not simulated: {e}"));
            }
        }
        let screened = match &pr_rules {
            Ok(r) => crate::paramroll::screen::screen_observed(ship, &c.name, r, &td, progress)
                .map_err(|e| e.to_string()),
            Err(e) => Err(format!("the rule data did not load: {e}")),
        };
        match screened {
            Ok(s) => {
                c.paramroll = Some(s);
                c.paramroll_status = dynamic::StageStatus::Run;
            }
            Err(reason) => {
                c.warnings
                    .push(format!("parametric roll not screened: {reason}"));
                c.paramroll_status = dynamic::StageStatus::Failed { reason };
            }
        }
    }
    a.warnings = ship.warnings.clone();
    for c in &a.conditions {
        a.warnings
            .extend(c.warnings.iter().map(|w| format!("{}: {w}", c.name)));
        for cr in &c.criteria {
            a.warnings.extend(
                cr.warnings
                    .iter()
                    .map(|w| format!("{} / {}: {w}", c.name, cr.id)),
            );
        }
    }
}
