//! The criteria of a condition and the limiting-KG rows as [`Table`]s, for `report --csv`
//! (the HTML lays the same rounded values out with their reasons and policies).

use crate::assessment::kg_limit::{KgLimits, LimitStatus};
use crate::report::table::{col, m3, Table};
use crate::report::view::{anchor, f, CritRow};

/// `criteria-<name>`: id, value, required, margin, unit and result of every criterion.
pub fn criteria(name: &str, rows: &[CritRow]) -> Table {
    let mut t = Table::new(
        format!("criteria-{}", anchor(name)),
        format!("Criteria “{name}”"),
        &[
            col("criterion", "", "criterion"),
            col("reference", "", "reference"),
            col("value", "", "value"),
            col("required", "", "required"),
            col("margin", "", "margin"),
            col("unit", "", "unit"),
            col("result", "", "result"),
        ],
    );
    for r in rows {
        t.push(vec![
            r.id.clone(),
            r.reference.clone(),
            r.value.clone(),
            r.required.clone(),
            r.margin.clone(),
            r.unit.clone(),
            r.result
                .trim_start_matches(['✓', '✗', '?', ' '])
                .to_string(),
        ]);
    }
    t
}

/// `kg-limit-rows`: the limiting KG at each draft (empty cells where none passes).
pub fn kg_limit(k: &KgLimits) -> Table {
    let mut t = Table::new(
        "kg-limit-rows",
        format!("Limiting KG — {}", k.rule_set),
        &[
            col("draft", "m", "draft_m"),
            col("Δ", "t", "displacement_t"),
            col("KG max", "m", "kg_max_m"),
            col("lowest passing KG", "m", "kg_min_m"),
            col("GM at limit", "m", "gm_at_limit_m"),
            col("governing", "", "governing"),
            col("status", "", "status"),
        ],
    );
    for r in &k.limits {
        t.push(vec![
            m3(r.draft_m),
            f(Some(r.displacement_t), 1),
            f(r.kg_max_m, 3),
            f(r.kg_min_m, 3),
            f(r.gm_at_limit_m, 3),
            r.governing.clone().unwrap_or_default(),
            match r.status {
                LimitStatus::Limited => "limited",
                LimitStatus::PassesToKmt => "passes to KMt",
                LimitStatus::NoPassingKg => "none passes",
            }
            .into(),
        ]);
    }
    t
}
