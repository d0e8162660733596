//! Sections of the report with a view and a template partial of their own
//! (`templates/sections/`), and the booklet's ship-level sections built from
//! [`ship_tables::ShipTables`].

pub(crate) mod assumptions;
pub mod contents_pages;
pub(crate) mod criteria;
pub(crate) mod cross_curves;
pub(crate) mod gz_table;
pub(crate) mod hydrostatic_table;
pub(crate) mod openings;
pub(crate) mod parametric_roll;
pub mod ship_tables;
pub(crate) mod tanks;
pub(crate) mod weather_inputs;

use crate::assessment::Assessment;
use crate::report::table::Table;

/// A ship-level table section: its table and chart, or why they are missing.
pub struct TableSection {
    pub table: Option<Table>,
    pub chart: Option<crate::report::view::ChartView>,
    pub note: String,
}

impl TableSection {
    /// The table and chart drawn from `data` when computed; else the reason, prefixed by `what`
    /// ("KN cross curves not computed: …"), or `none` when there was nothing to compute.
    pub fn of<T, E: std::fmt::Display>(
        data: Option<&Result<T, E>>,
        what: &str,
        none: &str,
        draw: impl FnOnce(&T) -> Option<(Table, crate::report::view::ChartView)>,
    ) -> Self {
        let missing = |note: String| Self {
            table: None,
            chart: None,
            note,
        };
        match data {
            Some(Ok(d)) => match draw(d) {
                Some((t, c)) => Self {
                    table: Some(t),
                    chart: Some(c),
                    note: String::new(),
                },
                None => missing(format!("{what} not computed: {none}.")),
            },
            Some(Err(e)) => missing(format!("{what} not computed: {e}.")),
            None => missing(format!("{what} not computed: {none}.")),
        }
    }
}

/// One entry of the cover's contents list.
pub struct ContentsEntry {
    pub id: String,
    pub title: String,
    /// Its page in print (empty until the booklet has been printed once).
    pub page: String,
}

/// A condition's loading table, or why it is missing.
pub struct LoadingSection {
    pub id: String,
    pub name: String,
    pub table: Option<Table>,
    pub note: String,
}

/// The ship-level sections of the booklet (before the conditions).
pub struct Booklet {
    pub openings: Option<Table>,
    pub defaults: Table,
    /// `false`: the report was rendered without the ship-level tables (e.g. `assess --html`).
    pub has_tables: bool,
    pub hydro: TableSection,
    pub kn: TableSection,
    /// Capacity table first, then a sounding table per tank (empty: no tanks).
    pub tanks: Vec<Table>,
    pub tanks_failed: Vec<String>,
    pub loading: Vec<LoadingSection>,
}

/// The ship-level sections from the tables computed for the report (`None`: not computed).
pub fn booklet(a: &Assessment, t: Option<&ship_tables::ShipTables>) -> Booklet {
    let empty = ship_tables::ShipTables::default();
    let st = t.unwrap_or(&empty);
    let (tanks, tanks_failed) = tanks::build(&st.tanks);
    Booklet {
        openings: openings::build(&st.openings),
        defaults: assumptions::tool_defaults(a),
        has_tables: t.is_some(),
        hydro: hydrostatic_table::build(st.hydrostatics.as_ref()),
        kn: cross_curves::build(st.kn.as_ref()),
        tanks,
        tanks_failed,
        loading: st
            .loading
            .iter()
            .map(|(name, l)| LoadingSection {
                id: format!("loading-{}", crate::report::view::anchor(name)),
                name: name.clone(),
                table: l.as_ref().ok().map(|l| tanks::loading(name, l)),
                note: match l {
                    Ok(_) => String::new(),
                    Err(e) => format!("Loading table not computed: {e}."),
                },
            })
            .collect(),
    }
}

/// The cover's contents list: every section of the report that is present, in order.
pub fn contents(v: &crate::report::view::ReportView) -> Vec<ContentsEntry> {
    let e = |id: &str, title: &str| ContentsEntry {
        id: id.into(),
        title: title.into(),
        page: String::new(),
    };
    let b = &v.booklet;
    let mut out = vec![e("particulars", "Particulars and input files")];
    if b.openings.is_some() {
        out.push(e("openings", "Down-flooding openings"));
    }
    out.push(e("assumptions", "Assumptions and defaults"));
    if b.has_tables {
        out.push(e("hydrostatic-table", "Hydrostatic table"));
        out.push(e("cross-curves", "KN cross curves"));
    }
    if !b.tanks.is_empty() || !b.tanks_failed.is_empty() {
        out.push(e("tanks", "Tanks: capacities and soundings"));
    }
    for l in &b.loading {
        out.push(e(&l.id, &format!("Loading “{}”", l.name)));
    }
    for c in &v.conditions {
        out.push(e(
            &format!("condition-{}", c.anchor),
            &format!("Condition “{}”: GZ, criteria, weather", c.name),
        ));
        if let Some(p) = &c.paramroll {
            out.push(e(&p.id, &format!("Parametric roll “{}”", c.name)));
        }
    }
    if v.kg.is_some() {
        out.push(e("kg-limit", "Limiting KG"));
    }
    out.push(e("warnings", "Warnings"));
    out
}
