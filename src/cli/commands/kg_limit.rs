//! `intact kg-limit`: the limiting-KG curve.

use super::opt;
use super::RulesArg;
use crate::cli::json::json_text;
use crate::cli::Outcome;
use intact::assessment::inputs::input_files;
use intact::assessment::kg_limit::{kg_limits_observed, KgLimits, LimitStatus};
use intact::assessment::ShipModel;
use intact::hydrostatics::tanks::load_ship;
use intact::progress::Progress;
use std::fmt::Write;
use std::path::Path;

pub fn run(
    ship_path: &Path,
    rules_arg: &RulesArg,
    drafts_m: &[f64],
    trim_m: f64,
    condition: Option<&str>,
    json: bool,
    progress: &dyn Progress,
) -> anyhow::Result<Outcome> {
    let ship = load_ship(ship_path)?;
    let (rules, rule_warnings) = rules_arg.load()?;
    let base = match condition {
        Some(n) => ship.condition(n)?,
        None => &ship.conditions[0],
    };
    let model = ShipModel::new(&ship);
    let k = kg_limits_observed(
        &model,
        &rules,
        drafts_m,
        trim_m,
        &model.case(base)?,
        progress,
    )?;
    let mut warnings = rule_warnings;
    warnings.extend(ship.warnings.iter().cloned());
    warnings.extend(k.warnings.iter().cloned());
    let stdout = if json {
        json_text("kg-limit", &input_files(&ship, &rules), &warnings, &k)? + "\n"
    } else {
        table(&ship.name, trim_m, &k)
    };
    Ok(Outcome::success(stdout, warnings))
}

/// The text table of a limiting-KG curve (rounded; the JSON carries full precision).
pub(crate) fn table(ship_name: &str, trim_m: f64, k: &KgLimits) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{} — limiting KG (free-surface corrected), {}, trim {trim_m} m",
        ship_name, k.rule_set
    );
    let policy = k
        .outside_range
        .map_or("no weather criterion".to_string(), |o| o.label());
    let _ = writeln!(s, "weather criterion outside its tables' range: {policy}");
    let _ = writeln!(
        s,
        "{:>8} {:>11} {:>9} {:>10} {:>9} {:>5}  governing",
        "T [m]", "Δ [t]", "LCG [m]", "KGmax [m]", "GM [m]", "eval"
    );
    for r in &k.limits {
        let kg_max = match r.status {
            LimitStatus::NoPassingKg => "none".to_string(),
            _ => opt(r.kg_max_m, 3),
        };
        let _ = writeln!(
            s,
            "{:>8.3} {:>11.1} {:>9.3} {:>10} {:>9} {:>5}  {}{}",
            r.draft_m,
            r.displacement_t,
            r.lcg_m,
            kg_max,
            opt(r.gm_at_limit_m, 3),
            r.evaluations,
            r.governing.as_deref().unwrap_or("—"),
            r.note
                .as_ref()
                .map(|n| format!(" ({n})"))
                .unwrap_or_default()
        );
        if let Some(lo) = r.kg_min_m {
            let _ = writeln!(
                s,
                "{:>8} passes only from KG {lo:.3} m up ({} fails below)",
                "",
                r.governing_below.as_deref().unwrap_or("—")
            );
        }
    }
    let _ = writeln!(s, "  method: {}", k.method);
    s
}
