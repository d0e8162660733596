//! The `weather-inputs-<name>` section: every input and intermediate of the severe wind and
//! rolling criterion (IS Code 2008 Part A 2.3): A, Z, P, lw1, lw2, k, X1, X2, r, s, OG, T,
//! φ0 with its limit, φ1 with its source, φ2 with its cause, the areas a and b. Read from the
//! criterion's typed details.

use crate::assessment::ConditionResult;
use crate::report::table::{col, Table};
use crate::report::view::{anchor, f};

/// The cause of φ2 = min(φ2 limit, φf, φc), IS Code 2008 Part A 2.3.1.
fn phi2_cause(
    phi2: Option<f64>,
    limit: Option<f64>,
    phif: Option<f64>,
    phic: Option<f64>,
) -> &'static str {
    let is = |x: Option<f64>| matches!((phi2, x), (Some(a), Some(b)) if (a - b).abs() < 1e-9);
    if is(phif) {
        "the down-flooding angle φf"
    } else if is(phic) {
        "the second intercept φc of lw2 with GZ"
    } else if is(limit) {
        "the rule's limit"
    } else {
        "—"
    }
}

/// The weather-criterion inputs of condition `c`; `None` when the rule set has none.
pub fn build(c: &ConditionResult) -> Option<Table> {
    let cr = c.criteria.iter().find(|cr| cr.kind == "weather")?;
    let d = cr.details.weather()?;
    let s = |v: Option<&str>| v.unwrap_or("—").replace('_', " ");
    let mut t = Table::new(
        format!("weather-inputs-{}-rows", anchor(&c.name)),
        format!(
            "Weather criterion inputs (IS Code 2008 Part A 2.3) — {}",
            c.name
        ),
        &[
            col("quantity", "", "quantity"),
            col("symbol", "", "symbol"),
            col("value", "", "value"),
            col("unit", "", "unit"),
            col("note", "", "note"),
        ],
    );
    let mut row = |q: &str, sym: &str, v: String, unit: &str, note: String| {
        t.push(vec![q.into(), sym.into(), v, unit.into(), note]);
    };
    let clamped = |held: bool| {
        if held {
            "held at the table's end row".to_string()
        } else {
            String::new()
        }
    };
    row(
        "lateral windage area",
        "A",
        f(d.windage_area_m2, 1),
        "m²",
        d.windage_source
            .map(|s| format!("A and its centroid: {s}"))
            .unwrap_or_default(),
    );
    row(
        "windage lever, centroid to the lateral resistance point",
        "Z",
        f(d.lever_z_m, 3),
        "m",
        format!("reference: {}", s(d.z_reference)),
    );
    row(
        "wind pressure",
        "P",
        f(Some(d.wind_pressure_pa), 1),
        "Pa",
        String::new(),
    );
    row(
        "steady wind lever",
        "lw1",
        f(d.lw1_m, 3),
        "m",
        String::new(),
    );
    row(
        "gust wind lever",
        "lw2",
        f(d.lw2_m, 3),
        "m",
        format!("gust factor {}", f(Some(d.gust_factor), 2)),
    );
    row(
        "bilge-keel factor",
        "k",
        f(d.k, 3),
        "–",
        clamped(d.k_clamped),
    );
    row(
        "factor of B/d",
        "X1",
        f(d.x1, 3),
        "–",
        clamped(d.x1_clamped),
    );
    row("factor of CB", "X2", f(d.x2, 3), "–", clamped(d.x2_clamped));
    row("r = 0.73 + 0.6·OG/d", "r", f(d.r, 3), "–", String::new());
    row("factor of T", "s", f(d.s, 4), "–", clamped(d.s_clamped));
    row(
        "KG − d",
        "OG",
        f(d.og_m, 3),
        "m",
        format!("KG {} m", f(d.kg_for_og_m, 3)),
    );
    row(
        "roll period",
        "T",
        f(d.roll_period_s, 2),
        "s",
        format!("from the {}", s(d.roll_period_source)),
    );
    row(
        "steady heel under lw1",
        "φ0",
        f(d.phi0_deg, 1),
        "deg",
        format!("limit {}°", f(d.phi0_limit_deg, 1)),
    );
    row(
        "roll amplitude",
        "φ1",
        f(d.phi1_deg, 1),
        "deg",
        match d.phi1_source {
            Some("simulated") => format!(
                "from the simulated roll-back angle (outside-range policy `simulated`); tables: {}°",
                f(d.phi1_tables_deg, 1)
            ),
            Some("tables_outside_range") => {
                "from the tables, outside their range (held at their end rows)".into()
            }
            Some("tables") => "from the tables (IS Code 2008 Part A 2.3.4)".into(),
            _ => "not reached".into(),
        },
    );
    row(
        "angle limiting area b",
        "φ2",
        f(d.phi2_deg, 1),
        "deg",
        format!(
            "set by {}",
            phi2_cause(d.phi2_deg, d.phi2_limit_deg, d.phif_deg, d.phic_deg)
        ),
    );
    row(
        "area a (roll-back side)",
        "a",
        f(d.area_a_mrad, 4),
        "m·rad",
        String::new(),
    );
    row(
        "area b",
        "b",
        f(d.area_b_mrad, 4),
        "m·rad",
        "required b ≥ a".into(),
    );
    Some(t)
}
