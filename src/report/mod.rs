//! The compliance report: one self-contained HTML file (inline CSS and SVG, no script, nothing
//! fetched) drawn from an [`Assessment`]. `view` rounds every number and draws the charts;
//! `templates/report.html` lays them out.

pub mod booklet;
pub mod charts;
pub mod compare;
pub mod csv;
pub mod date;
mod dynamic_view;
pub mod json;
pub mod negative_zero;
pub mod sections;
pub(crate) mod table;
pub(crate) mod view;
mod warnings;

use crate::assessment::Assessment;
use askama::Template;

/// What the report shows beyond the assessment itself.
#[derive(Debug, Clone, Default)]
pub struct Extras {
    /// Date line of the cover, e.g. from [`date::report_date`].
    pub date: String,
}

/// The ship-level tables of the booklet ([`sections::ship_tables::compute`]); `None`: the
/// hydrostatic, cross-curve, openings and tank sections are left out (e.g. `assess --html`).
pub(crate) type ShipTablesArg<'a> = Option<&'a sections::ship_tables::ShipTables>;

#[derive(Template)]
#[template(path = "report.html")]
struct Page<'a> {
    v: &'a view::ReportView,
}

#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("rendering the report template: {0}")]
    Template(#[from] askama::Error),
}

/// Every chart the report draws for `a` (without the limiting-KG curve), for checks of
/// the drawn SVGs.
pub fn charts_of(a: &Assessment) -> Vec<charts::Chart> {
    use charts::{gz, paramroll as pr, weather, weather_sim as ws};
    let mut out = vec![];
    for c in &a.conditions {
        let id = |k: &str| format!("{k}-{}", view::anchor(&c.name));
        out.push(gz::gz_chart(c));
        out.extend(weather::weather_chart(c));
        if let Some(s) = &c.weather_sim {
            if let Some(g) = &s.gust {
                out.push(ws::gust_chart(&id("gust"), "Gust roll history", g));
            }
            if let Some(b) = &s.beam_sea {
                out.push(ws::beam_sea_chart(
                    &id("beam-sea"),
                    "Beam-sea roll response",
                    b,
                ));
            }
            if let Some(r) = &s.irregular {
                out.push(ws::irregular_chart(
                    &id("irregular"),
                    "Irregular beam seas with gusty wind",
                    r,
                    Some(50.0),
                ));
            }
        }
        if let Some(p) = &c.paramroll {
            out.push(pr::gm_crest_chart(&id("gm-crest"), &p.gm_vs_crest));
            out.push(pr::ince_strutt_chart(&id("ince-strutt"), &p.ince_strutt));
            out.push(pr::onset_chart(&id("onset"), &p.onset_map));
            out.push(pr::roll_history_chart(
                &id("param-roll"),
                "Parametric roll time history",
                &p.roll_history,
            ));
        }
    }
    out
}

/// The report as one HTML document (without the ship-level tables).
pub fn render(a: &Assessment, x: &Extras) -> Result<String, ReportError> {
    render_booklet(a, x, None)
}

/// The report as one HTML document, with the ship-level tables `st` when given.
pub fn render_booklet(
    a: &Assessment,
    x: &Extras,
    st: ShipTablesArg,
) -> Result<String, ReportError> {
    render_paged(a, x, st, &Default::default())
}

/// The report with the contents list's page numbers `pages` (read from a first print by
/// [`sections::contents_pages::dest_pages`]).
pub fn render_paged(
    a: &Assessment,
    x: &Extras,
    st: ShipTablesArg,
    pages: &sections::contents_pages::ContentsPages,
) -> Result<String, ReportError> {
    let mut v = view::build_with(a, x, st);
    for e in &mut v.contents {
        e.page = pages.get(&e.id).map(|p| p.to_string()).unwrap_or_default();
    }
    Ok(Page { v: &v }.render()?)
}

/// Every table of the report that has a CSV form, in the report's order: openings, tool
/// defaults, hydrostatic table, cross curves, tanks, loading tables, then per condition the
/// GZ table, criteria and weather-criterion inputs, and the limiting KG.
pub fn tables(a: &Assessment, x: &Extras, st: ShipTablesArg) -> Vec<table::Table> {
    let v = view::build_with(a, x, st);
    let b = v.booklet;
    let mut out: Vec<table::Table> = vec![];
    out.extend(b.openings);
    out.push(b.defaults);
    out.extend(b.hydro.table);
    out.extend(b.kn.table);
    out.extend(b.tanks);
    out.extend(b.loading.into_iter().filter_map(|l| l.table));
    for c in v.conditions {
        out.push(c.gz_table);
        out.push(c.criteria_table);
        out.extend(c.weather_inputs);
    }
    out.extend(a.kg_limits.as_ref().map(sections::criteria::kg_limit));
    out.retain(|t| !t.keys.is_empty());
    out
}
