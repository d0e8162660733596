//! The compliance report: one self-contained HTML file (inline CSS and SVG, no script, nothing
//! fetched) drawn from an [`Assessment`]. `view` rounds every number and draws the charts;
//! `templates/report.html` lays them out.

pub mod charts;
pub mod compare;
pub mod date;
pub mod demo;
mod dynamic_view;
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

/// The report as one HTML document.
pub fn render(a: &Assessment, x: &Extras) -> Result<String, ReportError> {
    let v = view::build(a, x);
    Ok(Page { v: &v }.render()?)
}
