//! The `assumptions` section: the ship-file values marked `assumed`, and every default the
//! tool chose itself (heel steps, trim at heel, interpolation, outside-range policy, windage
//! lever reference, roll period source, damping, the ship-level tables' grids and LCG policy).

use super::ship_tables::{DRAFT_STEP_M, KN_HEELS_DEG, TABLE_DENSITY_T_M3};
use crate::assessment::Assessment;
use crate::hydrostatics::table::LCG_DEFAULT_POLICY;
use crate::report::table::{col, Table};
use crate::report::view::policy_text;

/// The tool's choices, one row each: what, the choice, where it applies.
pub fn tool_defaults(a: &Assessment) -> Table {
    let mut t = Table::new(
        "assumptions-defaults",
        "Defaults the tool chose (not given in the ship or rule file)",
        &[
            col("default", "", "default"),
            col("value", "", "value"),
            col("applies to", "", "applies_to"),
        ],
    );
    let mut row = |what: &str, v: String, to: &str| t.push(vec![what.into(), v, to.into()]);
    if let Some(c) = a.conditions.first() {
        let g = &c.gz;
        let (h0, h1) = (
            g.heel_deg.first().copied().unwrap_or(0.0),
            g.heel_deg.last().copied().unwrap_or(0.0),
        );
        row(
            "heel steps of the GZ curve",
            format!("{h0}° to {h1}° every 1°, refined where the curve bends (at most 2° apart)"),
            "GZ curve, criteria",
        );
        row(
            "trim at heel",
            (if g.free_trim {
                "free (solved at every heel)"
            } else {
                "fixed"
            })
            .into(),
            "GZ curve",
        );
        row(
            "GZ between the samples",
            g.interpolation.to_string(),
            "areas, angles",
        );
    }
    row(
        "outside-range policy",
        policy_text(a.outside_range.as_ref()),
        "weather criterion",
    );
    for c in &a.conditions {
        let Some(w) = c.criteria.iter().find(|cr| cr.kind == "weather") else {
            continue;
        };
        let Some(d) = w.details.weather() else {
            continue;
        };
        let s = |v: Option<&str>| v.map(|s| s.replace('_', " "));
        if let Some(z) = s(d.z_reference) {
            row(
                "windage lever Z reference",
                z,
                &format!("weather criterion, “{}”", c.name),
            );
        }
        if let Some(src) = s(d.roll_period_source) {
            row(
                "roll period T",
                src,
                &format!("weather criterion, “{}”", c.name),
            );
        }
    }
    for c in &a.conditions {
        if let Some(p) = &c.paramroll {
            row(
                "roll damping",
                format!(
                    "{}{}",
                    p.verdict.damping.text,
                    if p.verdict.damping.assumed {
                        " (ASSUMED)"
                    } else {
                        ""
                    }
                ),
                &format!("parametric roll, “{}”", c.name),
            );
        }
    }
    row(
        "hydrostatic table",
        format!("every {DRAFT_STEP_M} m from half the shallowest to 1.2 × the deepest condition draft, even keel, water {TABLE_DENSITY_T_M3} t/m³"),
        "hydrostatic table",
    );
    row(
        "KN cross curves",
        format!(
            "heels {}° to {}° every 10°, displacements at whole metres of draft (to 100 t); {LCG_DEFAULT_POLICY}",
            KN_HEELS_DEG[0],
            KN_HEELS_DEG[KN_HEELS_DEG.len() - 1]
        ),
        "cross curves",
    );
    t.class = "compact kvtable";
    t
}
