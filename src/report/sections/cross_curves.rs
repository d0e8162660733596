//! The `cross-curves` section: KN (G at the keel) against displacement at the heels of
//! [`super::ship_tables::KN_HEELS_DEG`], free trim, as computed by
//! [`crate::hydrostatics::table::kn_cross_curves`]; the LCG policy is stated.

use super::ship_tables::TABLE_DENSITY_T_M3;
use super::TableSection;
use crate::hydrostatics::table::KnTable;
use crate::report::charts::frame::{nice_range, Axes};
use crate::report::charts::plot::{Plot, Stroke, BLUE, GREEN, INK, ORANGE, RED};
use crate::report::table::{m3, Row, Table};
use crate::report::view::{f, ChartView};

/// The KN table: one row per displacement, one column per heel.
pub fn table(k: &KnTable) -> Table {
    let mut head = vec![
        "Δ [t]".to_string(),
        "LCG [m]".into(),
        "T [m]".into(),
        "trim [m]".into(),
    ];
    let mut keys = vec![
        "displacement_t".to_string(),
        "lcg_m".into(),
        "draft_m".into(),
        "trim_m".into(),
    ];
    for h in &k.heel_deg {
        head.push(format!("KN {h}° [m]"));
        keys.push(format!("kn_{h}_deg_m"));
    }
    Table {
        id: "cross-curves-rows".into(),
        caption: format!(
            "KN cross curves [m], G at the keel (KG = {} m), water {TABLE_DENSITY_T_M3} t/m³; {}; trim at heel {}",
            f(Some(k.kg_m), 3),
            k.lcg_basis,
            k.trim_at_heel
        ),
        head,
        keys,
        rows: k
            .rows
            .iter()
            .map(|r| Row {
                cells: [
                    f(Some(r.displacement_t), 0),
                    m3(r.lcg_m),
                    m3(r.draft_m),
                    m3(r.trim_m),
                ]
                .into_iter()
                .chain(r.kn_m.iter().map(|x| m3(*x)))
                .collect(),
                class: "",
            })
            .collect(),
        total: String::new(),
        class: "compact",
    }
}

fn chart(k: &KnTable) -> ChartView {
    let xs = k.rows.iter().map(|r| r.displacement_t);
    let (x0, x1) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
        (l.min(x), h.max(x))
    });
    let hi = k
        .rows
        .iter()
        .flat_map(|r| r.kn_m.iter().copied())
        .fold(0.0, f64::max);
    let axes = Axes::new(nice_range(x0, x1, false), nice_range(0.0, hi, true));
    let mut p = Plot::new(
        "cross-curves-chart",
        "KN cross curves",
        "displacement Δ [t]",
        "KN [m]",
        axes,
    );
    let colors = [BLUE, ORANGE, GREEN, RED, INK];
    let strokes = [Stroke::Solid, Stroke::Dashed];
    for (i, h) in k.heel_deg.iter().enumerate() {
        p.line(
            &format!("{h}°"),
            k.rows
                .iter()
                .map(|r| (r.displacement_t, r.kn_m[i]))
                .collect(),
            colors[i % colors.len()],
            strokes[(i / colors.len()) % 2],
        );
    }
    p.draw().into()
}

/// The section from the computed table (`None`: no displacement range; `Err`: the reason).
pub fn build(k: Option<&Result<KnTable, String>>) -> TableSection {
    TableSection::of(
        k,
        "KN cross curves",
        "no displacement range (the hydrostatic table was not computed)",
        |k| (!k.rows.is_empty()).then(|| (table(k), chart(k))),
    )
}
