//! `intact compare OLD.json NEW.json`: the criteria whose value or verdict changed, sorted by
//! margin change relative to the required value; exit 1 when a criterion went from pass to
//! fail (or lost more margin than `--fail-on-margin-drop`), 2 on bad input.

use super::opt;
use crate::cli::json::{input_file, json_text_own_version};
use crate::cli::{Outcome, Status};
use intact::assessment::inputs::shown_path;
use intact::report::compare::{compare, read, Side};
use std::fmt::Write;
use std::path::Path;

fn result(s: &Option<Side>) -> String {
    match s {
        None => "(absent)".into(),
        Some(s) if s.pass => "✓ PASS".into(),
        Some(s) if s.status == "fail" => "✗ FAIL".into(),
        Some(s) => format!("? {}", s.status.to_uppercase()),
    }
}

pub fn run(
    old: &Path,
    new: &Path,
    margin_drop_limit: Option<f64>,
    json: bool,
) -> anyhow::Result<Outcome> {
    let (a, b) = (read(old)?, read(new)?);
    let c = compare(&a, &b, &shown_path(old), &shown_path(new))?;
    let mut warnings = c.warnings.clone();
    if let Some(x) = margin_drop_limit {
        for ch in c.changes.iter().filter(|ch| ch.unweighable_margin_drop()) {
            warnings.push(format!(
                "{} / {}: the margin fell by {} {} but the criterion has no nonzero required \
                 value, so --fail-on-margin-drop {x} cannot weigh the drop",
                ch.condition,
                ch.id,
                opt(ch.margin_change().map(f64::abs), 4),
                ch.unit
            ));
        }
    }
    let status = if c.regressed(margin_drop_limit) {
        Status::CriterionFailed
    } else {
        Status::Success
    };
    if json {
        let mut report = c.report(margin_drop_limit);
        report.warnings = &warnings;
        return Ok(Outcome {
            stdout: json_text_own_version(
                "compare",
                &[input_file("old result", old), input_file("new result", new)],
                &warnings,
                &report,
            )? + "\n",
            warnings,
            status,
        });
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "old: {} ({})\nnew: {} ({})",
        c.old.file, c.old_ship, c.new.file, c.new_ship
    );
    let _ = writeln!(
        s,
        "{} criteria changed, {} unchanged",
        c.changes.len(),
        c.unchanged
    );
    if !c.changes.is_empty() {
        let _ = writeln!(
            s,
            "{:<14} {:<18} {:>10} {:>10} {:>10} {:>10} {:>10} {:>9} {:<7} {:<10} {:<10}",
            "condition",
            "criterion",
            "old value",
            "new value",
            "old margin",
            "new margin",
            "Δ margin",
            "Δ/req",
            "unit",
            "old",
            "new"
        );
    }
    for ch in &c.changes {
        let v = |x: &Option<Side>, f: fn(&Side) -> Option<f64>| opt(x.as_ref().and_then(f), 4);
        let _ = writeln!(
            s,
            "{:<14} {:<18} {:>10} {:>10} {:>10} {:>10} {:>10} {:>9} {:<7} {:<10} {:<10}{}",
            ch.condition,
            ch.id,
            v(&ch.old, |s| s.value),
            v(&ch.new, |s| s.value),
            v(&ch.old, |s| s.margin),
            v(&ch.new, |s| s.margin),
            opt(ch.margin_change(), 4),
            opt(ch.relative_margin_change(), 3),
            ch.unit,
            result(&ch.old),
            result(&ch.new),
            mark(ch, margin_drop_limit)
        );
    }
    if let Some(x) = margin_drop_limit {
        let n = c
            .changes
            .iter()
            .filter(|ch| ch.margin_drop_exceeds(x))
            .count();
        let _ = writeln!(
            s,
            "{n} criteria lost more margin than {x} of their required value (--fail-on-margin-drop)"
        );
    }
    Ok(Outcome {
        stdout: s,
        warnings,
        status,
    })
}

/// The note after a row: a lost pass, or a margin drop beyond the limit.
fn mark(ch: &intact::report::compare::Change, limit: Option<f64>) -> String {
    if ch.newly_failed() {
        return "  ← PASS → FAIL".into();
    }
    match (limit, ch.relative_margin_drop()) {
        (Some(x), Some(d)) if d > x => format!("  ← margin drop {d:.3} of required > {x}"),
        _ => String::new(),
    }
}
