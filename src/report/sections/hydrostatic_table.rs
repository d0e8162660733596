//! The `hydrostatic-table` section: the curves of form over the draft range (the
//! `hydrostatics --drafts` columns), upright at even keel, as computed by
//! [`crate::hydrostatics::table::hydrostatic_table`], with a chart of KB and KMt.

use super::ship_tables::{DRAFT_STEP_M, TABLE_DENSITY_T_M3};
use super::TableSection;
use crate::hydrostatics::upright::Hydrostatics;
use crate::report::charts::frame::{nice_range, Axes};
use crate::report::charts::plot::{Plot, Stroke, BLUE, INK};
use crate::report::table::{col, m3, Table};
use crate::report::view::{f, ChartView};

/// The table of `rows` (one per draft).
pub fn table(rows: &[Hydrostatics]) -> Table {
    let mut t = Table::new(
        "hydrostatic-table-rows",
        format!(
            "Hydrostatics upright at even keel, every {DRAFT_STEP_M} m of draft at Lpp/2, water {TABLE_DENSITY_T_M3} t/m³; LCB and LCF from AP"
        ),
        &[
            col("T", "m", "draft_m"),
            col("Δ", "t", "displacement_t"),
            col("∇", "m³", "volume_m3"),
            col("LCB", "m", "lcb_m"),
            col("KB", "m", "kb_m"),
            col("Aw", "m²", "waterplane_area_m2"),
            col("LCF", "m", "lcf_m"),
            col("BMt", "m", "bmt_m"),
            col("BMl", "m", "bml_m"),
            col("KMt", "m", "kmt_m"),
            col("TPC", "t/cm", "tpc_t_per_cm"),
            col("MCT", "t·m/cm", "mct_tm_per_cm"),
            col("CB", "", "cb"),
            col("CW", "", "cw"),
            col("CM", "", "cm"),
            col("S", "m²", "wetted_surface_m2"),
        ],
    );
    for h in rows {
        t.push(vec![
            m3(h.draft_m),
            f(Some(h.displacement_t), 1),
            f(Some(h.volume_m3), 1),
            m3(h.lcb_m),
            m3(h.kb_m),
            f(Some(h.waterplane_area_m2), 1),
            m3(h.lcf_m),
            m3(h.bmt_m),
            f(Some(h.bml_m), 1),
            m3(h.kmt_m),
            f(Some(h.tpc_t_per_cm), 2),
            f(Some(h.mct_tm_per_cm), 1),
            f(Some(h.cb), 4),
            f(Some(h.cw), 4),
            f(Some(h.cm), 4),
            f(Some(h.wetted_surface_m2), 1),
        ]);
    }
    t
}

fn chart(rows: &[Hydrostatics]) -> ChartView {
    let (d0, d1) = (rows[0].draft_m, rows[rows.len() - 1].draft_m);
    let hi = rows.iter().map(|h| h.kmt_m).fold(0.0, f64::max);
    let axes = Axes::new(nice_range(d0, d1, false), nice_range(0.0, hi, true));
    let mut p = Plot::new(
        "hydrostatic-chart",
        "Curves of form: KB and KMt",
        "draft at Lpp/2 [m]",
        "height above baseline [m]",
        axes,
    );
    p.line(
        "KMt",
        rows.iter().map(|h| (h.draft_m, h.kmt_m)).collect(),
        INK,
        Stroke::Solid,
    );
    p.line(
        "KB",
        rows.iter().map(|h| (h.draft_m, h.kb_m)).collect(),
        BLUE,
        Stroke::Dashed,
    );
    p.draw().into()
}

/// The section from the computed rows (`None`: no draft range; `Err`: the reason).
pub fn build(rows: Option<&Result<Vec<Hydrostatics>, String>>) -> TableSection {
    TableSection::of(
        rows,
        "Hydrostatic table",
        "no draft range (no condition floats upright)",
        |r| (!r.is_empty()).then(|| (table(r), chart(r))),
    )
}
