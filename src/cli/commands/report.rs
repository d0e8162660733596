//! `intact report` (and `assess --html`): the assessment, optionally the limiting-KG curve,
//! rendered to one self-contained HTML file; stdout gets the `assess` text table.

use super::assess;
use super::RulesArg;
use crate::cli::write::{write_atomically, Destination};
use crate::cli::{Outcome, Status};
use intact::assessment::inputs::shown_path;
use intact::assessment::Assessment;
use intact::progress::Progress;
use intact::report::booklet::{booklet, KgDrafts};
use intact::report::sections::contents_pages::dest_pages;
use intact::report::sections::ship_tables;
use intact::report::{date::report_date, render_booklet, render_paged, tables, Extras};
use std::path::Path;
use std::time::Instant;

/// Writes the report (and its CSV tables into `csv`); the note for the table, or the report
/// itself for standard output.
fn write_report(
    a: &Assessment,
    out: &Destination,
    pdf: Option<&Path>,
    csv: Option<&Path>,
    tables_of_ship: Option<ship_tables::ShipTables>,
) -> anyhow::Result<Written> {
    let x = Extras {
        date: report_date().map_err(anyhow::Error::msg)?,
    };
    let st = tables_of_ship.as_ref();
    let t = Instant::now();
    let mut html = render_booklet(a, &x, st)?;
    let ms = t.elapsed().as_secs_f64() * 1e3;
    let pdf_note = match pdf {
        Some(p) => {
            crate::cli::pdf::print_pdf(&html, p)?;
            // The contents list's page numbers from the first print, printed again until
            // they hold (the numbers do not move a page break; two rounds at most).
            let mut pages = dest_pages(&std::fs::read(p)?);
            for _ in 0..2 {
                if pages.is_empty() {
                    break;
                }
                html = render_paged(a, &x, st, &pages)?;
                crate::cli::pdf::print_pdf(&html, p)?;
                let again = dest_pages(&std::fs::read(p)?);
                if again == pages {
                    break;
                }
                pages = again;
            }
            format!("\nPDF: {}\n", shown_path(p))
        }
        None => String::new(),
    };
    let csv_note = match csv {
        Some(dir) => {
            let written = intact::report::csv::write_tables(dir, &tables(a, &x, st), &shown_path)?;
            format!("CSV: {} tables in {}\n", written.len(), shown_path(dir))
        }
        None => String::new(),
    };
    Ok(match out {
        Destination::Stdout => Written::Stdout(html),
        Destination::File(p) => {
            write_atomically(p, html.as_bytes(), "the report")?;
            Written::Note(format!(
                "\nreport: {} ({} kB, HTML rendered in {ms:.1} ms)\n{pdf_note}{csv_note}",
                shown_path(p),
                html.len() / 1024
            ))
        }
    })
}

/// Where the report went.
enum Written {
    /// To a file: the line that says so, after the table.
    Note(String),
    /// The report itself, for standard output (instead of the table).
    Stdout(String),
}

fn status(a: &Assessment) -> Status {
    if a.pass {
        Status::Success
    } else {
        Status::CriterionFailed
    }
}

pub fn run(
    ship_path: &Path,
    rules_arg: &RulesArg,
    names: &[String],
    out: &Destination,
    k: &KgDrafts,
    progress: &dyn Progress,
    also: Also,
) -> anyhow::Result<Outcome> {
    let Also { pdf, csv } = also;
    out.check("the report")?;
    if let Some(dir) = csv {
        check_csv_dir(dir)?;
    }
    if pdf.is_some() && crate::cli::pdf::find_chromium().is_none() {
        return Err(crate::cli::pdf::PdfError::NoChromium.into());
    }
    let (rules, rule_warnings) = rules_arg.load()?;
    let b = booklet(ship_path, &rules, rule_warnings, names, k, progress)?;
    let (a, warnings) = (b.assessed.assessment, b.assessed.warnings);
    let booklet_tables = b.tables;
    let stdout = match write_report(&a, out, pdf, csv, Some(booklet_tables))? {
        Written::Note(note) => assess::text(&a) + &note,
        Written::Stdout(html) => html,
    };
    Ok(Outcome {
        stdout,
        warnings,
        status: status(&a),
    })
}

/// `assess --html FILE`: the assess output, and the report written (with the limiting-KG
/// curve only when `kg_drafts_m` is given).
pub fn assess_with_html(
    ship_path: &Path,
    rules_arg: &RulesArg,
    condition: Option<&str>,
    kg_drafts_m: Option<&[f64]>,
    json: bool,
    out: &Destination,
    progress: &dyn Progress,
) -> anyhow::Result<Outcome> {
    out.check("the report")?;
    let assess::Assessed {
        assessment: a,
        warnings,
    } = assess::assessed(ship_path, rules_arg, condition, kg_drafts_m, progress)?;
    let stdout = match write_report(&a, out, None, None, None)? {
        Written::Stdout(html) => html,
        // the same JSON as `assess --json`
        Written::Note(_) if json => crate::cli::json::assess_json_text(&warnings, &a)?,
        Written::Note(note) => assess::text(&a) + &note,
    };
    Ok(Outcome {
        stdout,
        warnings,
        status: status(&a),
    })
}

/// What `report` writes besides the HTML.
#[derive(Debug, Clone, Copy, Default)]
pub struct Also<'a> {
    /// `--pdf FILE`.
    pub pdf: Option<&'a Path>,
    /// `--csv DIR`.
    pub csv: Option<&'a Path>,
}

/// `--csv DIR` takes a directory: not `-`, not an existing file.
fn check_csv_dir(dir: &Path) -> anyhow::Result<()> {
    if dir.as_os_str() == "-" {
        anyhow::bail!("--csv -: the CSV tables go into a directory (one file per table), not standard output; give a directory");
    }
    if dir.exists() && !dir.is_dir() {
        anyhow::bail!(
            "--csv {}: not a directory (the CSV tables go into a directory, one file per table)",
            shown_path(dir)
        );
    }
    Ok(())
}
