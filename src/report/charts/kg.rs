//! Limiting KG against draft (SOLAS II-1/5-1), each point marked with the criterion that
//! governs there; rows without a limit are left out of the curve. Where lower KGs fail too,
//! the lowest passing KG is drawn dashed.

use super::frame::{nice_range, Axes};
use super::plot::{Chart, Dots, Plot, Stroke, BLUE, GREEN, INK, ORANGE, RED};
use crate::assessment::kg_limit::KgLimits;

pub fn kg_chart(k: &KgLimits, current: &[(String, f64, f64)]) -> Chart {
    let rows: Vec<_> = k
        .limits
        .iter()
        .filter_map(|r| r.kg_max_m.map(|kg| (r, kg)))
        .collect();
    let ds = k
        .limits
        .iter()
        .map(|r| r.draft_m)
        .chain(current.iter().map(|c| c.1));
    let (d0, d1) = ds.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
        (l.min(x), h.max(x))
    });
    let lows: Vec<(f64, f64)> = rows
        .iter()
        .filter_map(|(r, _)| r.kg_min_m.map(|lo| (r.draft_m, lo)))
        .collect();
    let kgs = rows
        .iter()
        .map(|(_, kg)| *kg)
        .chain(lows.iter().map(|l| l.1))
        .chain(current.iter().map(|c| c.2));
    let (k0, k1) = kgs.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
        (l.min(x), h.max(x))
    });
    let axes = Axes::new(nice_range(d0, d1, false), nice_range(k0, k1, false));
    let mut p = Plot::new(
        "kg-limit",
        &format!("Limiting KG — {}", k.rule_set),
        "draft at Lpp/2 [m]",
        "KG max, free-surface corrected [m]",
        axes,
    );
    p.line(
        "limiting KG",
        rows.iter().map(|(r, kg)| (r.draft_m, *kg)).collect(),
        INK,
        Stroke::Solid,
    );
    if !lows.is_empty() {
        p.line(
            "lowest passing KG (a criterion fails below)",
            lows,
            INK,
            Stroke::Dashed,
        );
    }
    let mut ids: Vec<&str> = rows
        .iter()
        .filter_map(|(r, _)| r.governing.as_deref())
        .collect();
    ids.dedup();
    ids.sort();
    ids.dedup();
    let colors = [BLUE, ORANGE, GREEN, RED];
    for (i, id) in ids.iter().enumerate() {
        let pts = rows
            .iter()
            .filter(|(r, _)| r.governing.as_deref() == Some(id))
            .map(|(r, kg)| (r.draft_m, *kg))
            .collect();
        p.dots.push(Dots {
            label: format!("governed by {id}"),
            points: pts,
            color: colors[i % 4],
            filled: i % 2 == 0,
        });
    }
    if !current.is_empty() {
        p.dots.push(Dots {
            label: "assessed conditions".into(),
            points: current.iter().map(|c| (c.1, c.2)).collect(),
            color: INK,
            filled: false,
        });
    }
    p.draw()
}
