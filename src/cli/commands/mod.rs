//! One module per command; each returns an [`Outcome`](super::Outcome).

mod check_hull;
mod gz;
mod hydrostatics;
mod kn;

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
    }
}

/// Formats an optional number with `digits` decimals, or a dash.
pub(crate) fn opt(v: Option<f64>, digits: usize) -> String {
    match v {
        Some(x) => format!("{x:.digits$}"),
        None => "—".to_string(),
    }
}
