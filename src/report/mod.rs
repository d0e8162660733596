//! The compliance report: one self-contained HTML file (inline CSS and SVG, no script, nothing
//! fetched) drawn from an [`Assessment`]. `view` rounds every number and draws the charts;
//! `templates/report.html` lays them out.

pub mod charts;
pub mod compare;
pub mod date;
mod dynamic_view;
pub mod sections;
pub mod view;
mod warnings;

use crate::assessment::Assessment;
use askama::Template;

/// What the report shows beyond the assessment itself.
#[derive(Debug, Clone, Default)]
pub struct Extras {
    /// Date line of the cover, e.g. from [`date::report_date`].
    pub date: String,
}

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

/// The report as one HTML document.
pub fn render(a: &Assessment, x: &Extras) -> Result<String, ReportError> {
    let v = view::build(a, x);
    Ok(Page { v: &v }.render()?)
}
