//! `intact compare OLD.json NEW.json`: the criteria whose value or verdict changed, sorted by
//! margin change relative to the required value; exit 1 when a criterion went from pass to fail, 2 on bad input.

use super::opt;
use crate::cli::{Outcome, Status};
use crate::report::compare::{compare, read, Side};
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

pub fn run(old: &Path, new: &Path) -> anyhow::Result<Outcome> {
    let (a, b) = (read(old)?, read(new)?);
    let c = compare(
        &a,
        &b,
        &old.display().to_string(),
        &new.display().to_string(),
    )?;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "old: {} ({})\nnew: {} ({})",
        old.display(),
        c.old_ship,
        new.display(),
        c.new_ship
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
            if ch.newly_failed() {
                "  ← PASS → FAIL"
            } else {
                ""
            }
        );
    }
    let status = if c.any_newly_failed() {
        Status::CriterionFailed
    } else {
        Status::Success
    };
    Ok(Outcome {
        stdout: s,
        warnings: vec![],
        status,
    })
}
