//! The `gz-table-<name>` section: the condition's computed free-trim GZ curve at every
//! [`GZ_TABLE_STEP_DEG`] from 0° to 90° — heel, GZ, KN, draft and trim at each computed heel
//! (the samples the criteria are evaluated on; nothing interpolated).

use crate::assessment::ConditionResult;
use crate::report::table::{col, deg1, m3, Table};
use crate::report::view::anchor;

/// Heel step of the booklet's GZ table, deg.
pub const GZ_TABLE_STEP_DEG: f64 = 10.0;

/// The GZ table of condition `c`; heels the curve does not reach are left out and named in
/// the caption.
pub fn build(c: &ConditionResult) -> Table {
    let g = &c.gz;
    let wanted: Vec<f64> = (0..)
        .map(|i| GZ_TABLE_STEP_DEG * i as f64)
        .take_while(|h| *h <= 90.0 + 1e-9)
        .collect();
    let mut missing = vec![];
    let mut t = Table::new(
        format!("gz-table-{}", anchor(&c.name)),
        "",
        &[
            col("heel φ", "deg", "heel_deg"),
            col("GZ", "m", "gz_m"),
            col("KN", "m", "kn_m"),
            col("draft at Lpp/2", "m", "draft_m"),
            col("trim (fwd − aft)", "m", "trim_m"),
        ],
    );
    for h in wanted {
        match g.heel_deg.iter().position(|x| (x - h).abs() < 1e-9) {
            Some(i) => t.push(vec![
                deg1(h),
                m3(g.gz_m[i]),
                m3(g.kn_m[i]),
                m3(g.draft_m[i]),
                m3(g.trim_m[i]),
            ]),
            None => missing.push(deg1(h)),
        }
    }
    t.caption = format!(
        "GZ curve “{}” every {GZ_TABLE_STEP_DEG}°, trim {} at heel, KG fluid {} m (KN = GZ + KG·sin φ)",
        c.name,
        if g.free_trim { "free" } else { "fixed" },
        m3(g.kg_m)
    );
    if !missing.is_empty() {
        t.caption.push_str(&format!(
            "; not computed at {}° (the curve ends before)",
            missing.join(", ")
        ));
    }
    t
}
