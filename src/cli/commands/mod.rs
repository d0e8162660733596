//! One module per command; each returns an [`Outcome`](super::Outcome).

mod assess;
mod check_hull;
mod compare;
mod damping;
mod gz;
mod gz_wave;
mod hydrostatics;
mod kg_limit;
mod kn;
mod paramroll;
mod report;
mod roll3dof;
mod weather_sim;

use super::config::Command;
use super::Outcome;

pub fn run(cmd: Command) -> anyhow::Result<Outcome> {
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
        Command::CheckHull { ship, json } => check_hull::run(&ship, json),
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
        ),
        Command::Paramroll {
            ship,
            condition,
            rules,
            json,
        } => paramroll::run(&ship, &condition, rules.as_deref(), json),
        Command::Assess {
            ship,
            rules,
            condition,
            json,
            html: None,
        } => assess::run(&ship, &rules, condition.as_deref(), json),
        Command::Assess {
            ship,
            rules,
            condition,
            json,
            html: Some(out),
        } => report::assess_with_html(&ship, &rules, condition.as_deref(), json, &out),
        Command::Report {
            ship,
            rules,
            conditions,
            out,
            kg_drafts,
        } => report::run(&ship, &rules, &conditions, &out, &kg_drafts),
        Command::Compare { old, new } => compare::run(&old, &new),
        Command::KgLimit {
            ship,
            rules,
            drafts_m,
            trim_m,
            condition,
            json,
        } => kg_limit::run(&ship, &rules, &drafts_m, trim_m, condition.as_deref(), json),
        Command::WeatherSim {
            ship,
            rules,
            condition,
            options,
            timeseries,
            json,
        } => weather_sim::run(
            &ship,
            &rules,
            &condition,
            &options,
            timeseries.as_deref(),
            json,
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
    }
}

/// Formats an optional number with `digits` decimals, or a dash.
pub(crate) fn opt(v: Option<f64>, digits: usize) -> String {
    match v {
        Some(x) => format!("{x:.digits$}"),
        None => "—".to_string(),
    }
}
