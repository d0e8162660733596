//! `intact assess`: criteria tables per condition; exit 1 when any criterion fails.

use super::opt;
use super::weather_sim::findings_text;
use super::RulesArg;
use crate::cli::json::assess_json_text;
use crate::cli::{Outcome, Status};
use intact::assessment::dynamic::StageStatus;
use intact::assessment::findings::summary_line;
use intact::assessment::Assessment;
use intact::hydrostatics::curve::LollStatus;
use intact::progress::Progress;
use intact::rules::Verdict;
use std::fmt::Write;
use std::path::Path;

pub fn run(
    ship_path: &Path,
    rules_arg: &RulesArg,
    condition: Option<&str>,
    kg_drafts_m: Option<&[f64]>,
    json: bool,
    progress: &dyn Progress,
) -> anyhow::Result<Outcome> {
    let Assessed {
        assessment: a,
        warnings,
    } = assessed(ship_path, rules_arg, condition, kg_drafts_m, progress)?;
    let stdout = if json {
        assess_json_text(&warnings, &a)?
    } else {
        let curve = a.kg_limits.as_ref().map(|k| {
            let trim_m = k.limits.first().map_or(0.0, |r| r.trim_m);
            format!("\n{}", super::kg_limit::table(&a.ship.name, trim_m, k))
        });
        text(&a) + &curve.unwrap_or_default()
    };
    let status = if a.pass {
        Status::Success
    } else {
        Status::CriterionFailed
    };
    Ok(Outcome {
        stdout,
        warnings,
        status,
    })
}

pub(crate) use intact::assessment::assessed::Assessed;

/// [`intact::assessment::assessed::assessed`] with the rule set of `rules_arg`.
pub(crate) fn assessed(
    ship_path: &Path,
    rules_arg: &RulesArg,
    condition: Option<&str>,
    kg_drafts_m: Option<&[f64]>,
    progress: &dyn Progress,
) -> anyhow::Result<Assessed> {
    let (rules, rule_warnings) = rules_arg.load()?;
    Ok(intact::assessment::assessed::assessed(
        ship_path,
        &rules,
        rule_warnings,
        condition,
        kg_drafts_m,
        progress,
    )?)
}

/// Result word and symbol, readable without colour.
pub(crate) fn verdict_word(v: &Verdict) -> &'static str {
    match v {
        Verdict::Pass => "✓ PASS",
        Verdict::Fail { .. } => "✗ FAIL",
        Verdict::NeedsAlternativeAssessment { .. } => "✗ NOT ASSESSED",
        Verdict::NotEvaluable { .. } => "? NOT EVALUABLE",
    }
}

/// The text table of an assessment (rounded; the JSON carries full precision).
pub fn text(a: &Assessment) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{} — {} ({})",
        a.ship.name, a.rule_set.name, a.rule_set.instrument
    );
    if let Some(o) = &a.outside_range {
        let _ = writeln!(
            s,
            "if a condition lies outside the weather tables' range (IS Code 2.3.5): {}",
            o.label()
        );
    }
    for c in &a.conditions {
        let _ = writeln!(
            s,
            "\ncondition {:?}: Δ {:.1} t, draft {:.3} m, trim {:.3} m, KG fluid {:.3} m, GM {:.3} m — {}",
            c.name,
            c.displacement_t,
            c.hydrostatics.draft_m,
            c.hydrostatics.trim_m,
            c.kg_fluid_m,
            c.gz.gm_m,
            if c.pass { "✓ PASS" } else { "✗ FAIL" }
        );
        match (c.gz.loll_status, c.gz.angle_of_loll_deg) {
            (LollStatus::Loll, Some(a)) => {
                let _ = writeln!(
                    s,
                    "  GM {:.3} m ≤ 0: the ship lolls to {a:.2}°; the criteria are measured from the angle of loll",
                    c.gz.gm_m
                );
            }
            (LollStatus::CapsizesUpright, _) => {
                let _ = writeln!(
                    s,
                    "  GM {:.3} m ≤ 0 and GZ nowhere positive: the ship capsizes upright",
                    c.gz.gm_m
                );
            }
            _ => {}
        }
        let _ = writeln!(
            s,
            "  {:<22} {:<46} {:>10} {:>10} {:>10} {:<7} result",
            "criterion", "title", "value", "required", "margin", "unit"
        );
        for r in &c.criteria {
            let title: String = r.title.chars().take(46).collect();
            let _ = writeln!(
                s,
                "  {:<22} {:<46} {:>10} {:>10} {:>10} {:<7} {}",
                r.id,
                title,
                opt(r.value, 4),
                opt(r.required, 4),
                opt(r.margin, 4),
                r.unit,
                verdict_word(&r.verdict)
            );
            match &r.verdict {
                Verdict::Fail { reason: Some(why) }
                | Verdict::NeedsAlternativeAssessment { reason: why }
                | Verdict::NotEvaluable { reason: why } => {
                    let _ = writeln!(s, "  {:<22} reason: {why}", "");
                }
                _ => {}
            }
            if let (Some(st), false) = (
                r.outside_range.statement(),
                matches!(r.verdict, Verdict::NeedsAlternativeAssessment { .. }),
            ) {
                let _ = writeln!(s, "  {:<22} policy: {st}", "");
            }
        }
        if let Some(w) = &c.weather_sim {
            let _ = writeln!(
                s,
                "  simulated weather criterion (verdicts of their own; the rule verdict above stays the rule's):"
            );
            findings_text(&mut s, "  ", &w.findings);
        }
        if let StageStatus::Failed { reason } = &c.weather_sim_status {
            let _ = writeln!(
                s,
                "  simulated weather criterion: ? not simulated: {reason}"
            );
        }
        if let Some(p) = &c.paramroll {
            let _ = writeln!(
                s,
                "  parametric roll (MSC.1/Circ.1627 Level 1 and 2): {}",
                p.verdict.overall.words()
            );
        }
        if let StageStatus::Failed { reason } = &c.paramroll_status {
            let _ = writeln!(s, "  parametric roll: ? not screened: {reason}");
        }
    }
    let _ = writeln!(
        s,
        "\noverall: {}",
        if a.pass {
            "✓ PASS — every criterion of every condition"
        } else {
            "✗ FAIL"
        }
    );
    let sims: Vec<_> = a
        .conditions
        .iter()
        .filter_map(|c| c.weather_sim.as_ref())
        .collect();
    if !sims.is_empty() {
        let all: Vec<_> = sims
            .iter()
            .flat_map(|w| w.findings.iter().cloned())
            .collect();
        let _ = writeln!(
            s,
            "dynamic findings (simulated weather criterion): {}",
            summary_line(&all)
        );
    }
    s
}
