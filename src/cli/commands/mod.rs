//! One module per command; each returns an [`Outcome`](super::Outcome).

mod assess;
mod check_hull;
mod check_hull_repair;
mod compare;
mod completions;
mod damping;
mod gz;
mod gz_wave;
mod hydrostatics;
mod kg_limit;
mod kn;
mod man;
mod paramroll;
mod refine;
mod report;
mod roll3dof;
mod rules;
pub(crate) mod schema;
mod serve;
mod sweep;
mod tanks;
mod weather_sim;

use super::config::{Command, RuleSource};
use super::Outcome;
use intact::progress::Progress;
use intact::rules::{load_rule_set, OutsideRangePolicy, RuleSet};

pub fn run(cmd: Command, progress: &dyn Progress) -> anyhow::Result<Outcome> {
    match cmd {
        Command::Hydrostatics { ship, mode, json } => hydrostatics::run(&ship, &mode, json),
        Command::Gz {
            ship,
            condition,
            heels_deg,
            free_trim,
            json,
        } => gz::run(&ship, &condition, &heels_deg, free_trim, json),
        Command::Kn {
            ship,
            displacements_t,
            heels_deg,
            lcg_m,
            density_t_m3,
            json,
        } => kn::run(
            &ship,
            &displacements_t,
            &heels_deg,
            lcg_m,
            density_t_m3,
            json,
        ),
        Command::CheckHull { ship, json, repair } => check_hull::run(&ship, json, repair.as_ref()),
        Command::Refine {
            ship,
            max_edge_m,
            out,
            binary,
            json,
        } => refine::run(&ship, max_edge_m, &out, binary, json),
        Command::GzWave {
            ship,
            condition,
            wave_length_m,
            wave_height_m,
            crest,
            heels_deg,
            smith,
            json,
        } => gz_wave::run(
            &ship,
            &condition,
            &gz_wave::WaveArgs {
                length_m: wave_length_m,
                height_m: wave_height_m,
                smith,
            },
            &crest,
            &heels_deg,
            json,
        ),
        Command::Roll3dof {
            ship,
            condition,
            speeds_kn,
            heading,
            wave_height_m,
            wave_length_m,
            periods,
            smith,
            json,
        } => roll3dof::run(
            &ship,
            &condition,
            roll3dof::Request {
                speeds_kn,
                heading,
                wave_height_m,
                wave_length_m,
                periods,
                smith,
            },
            json,
            progress,
        ),
        Command::Paramroll {
            ship,
            condition,
            rules,
            json,
        } => paramroll::run(&ship, &condition, &rules, json, progress),
        Command::Assess {
            ship,
            rules,
            condition,
            json,
            html: None,
            outside_range,
            kg_drafts_m,
        } => assess::run(
            &ship,
            &RulesArg::new(&rules, outside_range),
            condition.as_deref(),
            kg_drafts_m.as_deref(),
            json,
            progress,
        ),
        Command::Assess {
            ship,
            rules,
            condition,
            json,
            html: Some(out),
            outside_range,
            kg_drafts_m,
        } => report::assess_with_html(
            &ship,
            &RulesArg::new(&rules, outside_range),
            condition.as_deref(),
            kg_drafts_m.as_deref(),
            json,
            &out,
            progress,
        ),
        Command::Report {
            ship,
            rules,
            conditions,
            out,
            kg_drafts,
            outside_range,
            pdf,
            csv,
        } => report::run(
            &ship,
            &RulesArg::new(&rules, outside_range),
            &conditions,
            &out,
            &kg_drafts,
            progress,
            report::Also {
                pdf: pdf.as_deref(),
                csv: csv.as_deref(),
            },
        ),
        Command::Compare {
            old,
            new,
            fail_on_margin_drop,
            json,
        } => compare::run(&old, &new, fail_on_margin_drop, json),
        Command::KgLimit {
            ship,
            rules,
            drafts_m,
            trim_m,
            condition,
            json,
            outside_range,
        } => kg_limit::run(
            &ship,
            &RulesArg::new(&rules, outside_range),
            &drafts_m,
            trim_m,
            condition.as_deref(),
            json,
            progress,
        ),
        Command::WeatherSim {
            ship,
            rules,
            condition,
            options,
            timeseries,
            json,
            outside_range,
        } => weather_sim::run(
            &ship,
            &RulesArg::new(&rules, outside_range),
            &condition,
            &options,
            timeseries.as_ref(),
            json,
            progress,
        ),
        Command::DampingFit {
            decay,
            time_column,
            phi_column,
            unit,
            scale,
            options,
            json,
        } => damping::run(
            &decay,
            &time_column,
            &phi_column,
            unit,
            scale,
            &options,
            json,
        ),
        Command::Tanks {
            ship,
            tank,
            soundings_m,
            trim_m,
            json,
        } => tanks::run(&ship, tank.as_deref(), soundings_m.as_deref(), trim_m, json),
        Command::Rules(r) => rules::run(&r),
        Command::Sweep(s) => sweep::run(s),
        Command::Completions(shell) => Ok(completions::run(shell)),
        Command::Man(path) => man::run(&path),
        Command::Schema(path) => schema::run(&path),
        Command::Serve(config) => serve::run(&config.0),
    }
}

/// A rule set (built in or a file) and the `--outside-range` override.
pub(crate) struct RulesArg<'a> {
    pub source: &'a RuleSource,
    pub outside_range: Option<OutsideRangePolicy>,
}

impl<'a> RulesArg<'a> {
    fn new(source: &'a RuleSource, outside_range: Option<OutsideRangePolicy>) -> Self {
        Self {
            source,
            outside_range,
        }
    }

    /// Loads the rule set and applies the override; the warning says when it has no effect.
    pub fn load(&self) -> anyhow::Result<(RuleSet, Vec<String>)> {
        let mut rules = match self.source {
            RuleSource::Builtin(b) => b.rule_set()?,
            RuleSource::File(p) => load_rule_set(p)?,
        };
        let mut warnings = Vec::new();
        if let Some(p) = self.outside_range {
            if rules.weather_rule().is_none() {
                warnings.push(format!(
                    "--outside-range {}: the rule set has no weather criterion, so it has no effect",
                    p.name()
                ));
            }
            rules.set_outside_range(p);
        }
        Ok((rules, warnings))
    }
}

/// Formats an optional number with `digits` decimals, or a dash.
pub(crate) fn opt(v: Option<f64>, digits: usize) -> String {
    match v {
        Some(x) => format!("{x:.digits$}"),
        None => "—".to_string(),
    }
}
