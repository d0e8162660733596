//! The assessment of a ship against a rule set as one serialisable value: `--json`, the
//! HTML report and `compare` all read it. Nothing here computes physics;
//! it resolves each condition, runs the engine once per condition and the rule engine on it.

pub mod assessed;
pub(crate) mod case;
pub mod dynamic;
pub mod evaluate;
pub mod findings;
pub mod held_poses;
pub mod inputs;
pub mod kg_limit;
pub(crate) mod rollback;
pub mod stages;
pub mod weather_sim;

use crate::hydrostatics::condition::ConditionError;
use crate::hydrostatics::gz::SolvedHeel;
use crate::hydrostatics::upright::Hydrostatics;
use crate::hydrostatics::GzCurve;
use crate::rules::windage::WindageInput;
use crate::rules::{CriterionResult, OutsideRange, RuleSet, SimulatedRollBack};
use crate::ship::Ship;
pub use case::{assessment_heels_deg, Case, CaseError, ShipModel};
pub use inputs::InputFile;
use serde::Serialize;

/// Version of the JSON layout; raised whenever a key appears, changes meaning or disappears
/// (2: the limiting-KG curve `kg_limits`).
pub const SCHEMA_VERSION: u32 = 2;

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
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
    /// The limiting-KG curve on the first condition's case, when computed ([`add_kg_limits`]);
    /// absent from the JSON otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kg_limits: Option<kg_limit::KgLimits>,
    pub warnings: Vec<String>,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct ToolInfo {
    pub name: &'static str,
    pub version: &'static str,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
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

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct RuleSetInfo {
    pub name: String,
    pub instrument: String,
    pub paragraphs: Vec<String>,
}

/// One condition: its hydrostatics, its GZ curve and its criteria.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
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
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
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

impl ShipModel<'_> {
    /// The named conditions resolved into cases (all when `names` is empty), in the ship
    /// file's order.
    pub fn cases(&self, names: &[String]) -> Result<Vec<Case>, ConditionError> {
        self.ship
            .conditions
            .iter()
            .filter(|c| names.is_empty() || names.contains(&c.name))
            .map(|c| self.case(c))
            .collect()
    }
}

/// Assesses the named conditions (all when `names` is empty).
pub fn assess_ship(
    ship: &Ship,
    rules: &RuleSet,
    names: &[String],
) -> Result<Assessment, ConditionError> {
    let model = ShipModel::new(ship);
    let cases = model.cases(names)?;
    Ok(assess_cases(&model, rules, &cases))
}

/// Assesses resolved cases of `model`'s ship against `rules`.
pub fn assess_cases(model: &ShipModel, rules: &RuleSet, cases: &[Case]) -> Assessment {
    let ship = model.ship;
    let conditions: Vec<ConditionResult> =
        cases.iter().map(|c| assess_condition(rules, c)).collect();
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
    Assessment {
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
        kg_limits: None,
        warnings,
    }
}

/// Adds the limiting-KG curve at `drafts_m` (even keel) on the first of `cases`, the cases `a`
/// was assessed on; no curve without a case. Its warnings stay in `kg_limits`.
pub fn add_kg_limits(
    model: &ShipModel,
    rules: &RuleSet,
    cases: &[Case],
    drafts_m: &[f64],
    a: &mut Assessment,
) -> Result<(), ConditionError> {
    add_kg_limits_observed(model, rules, cases, drafts_m, a, &crate::progress::Silent)
}

/// [`add_kg_limits`], telling `progress` of each draft done.
pub fn add_kg_limits_observed(
    model: &ShipModel,
    rules: &RuleSet,
    cases: &[Case],
    drafts_m: &[f64],
    a: &mut Assessment,
    progress: &dyn crate::progress::Progress,
) -> Result<(), ConditionError> {
    a.kg_limits = match cases.first() {
        Some(base) => Some(kg_limit::kg_limits_observed(
            model, rules, drafts_m, 0.0, base, progress,
        )?),
        None => None,
    };
    Ok(())
}

fn assess_condition(rules: &RuleSet, case: &Case) -> ConditionResult {
    let e = evaluate::evaluate_condition(rules, case);
    let a = e.assessment;
    let (rc, r, cond) = (&case.resolved, &case.gz, &case.condition);
    let limit = crate::hydrostatics::equilibrium::SolverSettings::for_length(case.hull.lpp_m)
        .max_iterations;
    ConditionResult {
        name: cond.name.clone(),
        pass: a.pass,
        displacement_t: rc.loading.displacement_t,
        kg_solid_m: rc.kg_solid_m,
        kg_fluid_m: rc.kg_fluid_m,
        lcg_m: cond.lcg_m,
        tcg_m: cond.tcg_m,
        hydrostatics: r.upright.clone(),
        solver: SolverRecord::from_points(&r.points, limit),
        gz: r.curve.clone(),
        windage: case.windage,
        criteria: a.criteria,
        simulated_rollback: e.simulated_rollback,
        weather_sim: None,
        weather_sim_status: dynamic::StageStatus::NotRequested,
        paramroll: None,
        paramroll_status: dynamic::StageStatus::NotRequested,
        warnings: case.warnings.clone(),
    }
}

/// Adds the simulated weather criterion and the parametric-roll screening to every condition
/// of `a` (the report shows them beside the classical results). A stage that cannot run for
/// a condition leaves its field empty and says why in the condition's warnings. `cases` are
/// the cases `a` was assessed on, in its order.
pub fn add_dynamics(model: &ShipModel, rules: &RuleSet, cases: &[Case], a: &mut Assessment) {
    add_dynamics_observed(model, rules, cases, a, &crate::progress::Silent);
}

/// [`add_dynamics`], telling `progress` of each condition's simulation and screening (their
/// own stages).
pub fn add_dynamics_observed(
    model: &ShipModel,
    rules: &RuleSet,
    cases: &[Case],
    a: &mut Assessment,
    progress: &dyn crate::progress::Progress,
) {
    let ship = model.ship;
    let pr_rules = crate::paramroll::rules::ParamRollRules::builtin();
    let opts = weather_sim::WeatherSimOptions::default();
    let td = crate::paramroll::screen::TimeDomainSettings::default();
    for (c, case) in a.conditions.iter_mut().zip(cases) {
        debug_assert_eq!(c.name, case.name());
        match weather_sim::weather_sim_observed(case, rules, &opts, progress) {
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
            Ok(r) => stages::screen_case_observed(model, case, r, &td, progress)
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
