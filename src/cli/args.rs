//! Command-line argument types. Checked into a [`super::config::Command`] in one place.

use clap::{Parser, Subcommand};
use std::path::PathBuf;

#[derive(Debug, Parser)]
#[command(name = "intact", version, about = "Ship intact-stability assessment", long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: CommandArgs,
}

#[derive(Debug, Subcommand)]
pub enum CommandArgs {
    /// Hydrostatic particulars of a condition, a draft, or a table over drafts.
    Hydrostatics {
        ship: PathBuf,
        #[arg(long, conflicts_with_all = ["draft", "drafts"])]
        condition: Option<String>,
        /// Draft at Lpp/2, m.
        #[arg(long, conflicts_with = "drafts")]
        draft: Option<f64>,
        /// Trim in metres (T_fwd − T_aft), with --draft or --drafts.
        #[arg(long, allow_hyphen_values = true)]
        trim: Option<f64>,
        /// Table over drafts, FROM:TO:STEP in metres.
        #[arg(long)]
        drafts: Option<String>,
        /// Water density, t/m³ (with --draft/--drafts; a condition gives its own).
        #[arg(long)]
        density: Option<f64>,
        #[arg(long)]
        json: bool,
    },
    /// Righting-lever (GZ) curve of a loading condition.
    Gz {
        ship: PathBuf,
        #[arg(long)]
        condition: String,
        /// Heel angles FROM:TO:STEP in degrees (negative = port down).
        #[arg(long, default_value = "0:90:1", allow_hyphen_values = true)]
        heels: String,
        /// Hold the upright trim instead of solving it at each heel.
        #[arg(long)]
        fixed_trim: bool,
        #[arg(long)]
        json: bool,
    },
    /// KN cross curves (G at the keel, free trim) over a range of displacements.
    Kn {
        ship: PathBuf,
        /// Displacements FROM:TO:STEP in tonnes.
        #[arg(long)]
        displacements: String,
        #[arg(long, default_value = "0:90:5", allow_hyphen_values = true)]
        heels: String,
        /// LCG from AP, m (default: the even-keel LCB at each displacement).
        #[arg(long)]
        lcg: Option<f64>,
        #[arg(long)]
        density: Option<f64>,
        #[arg(long)]
        json: bool,
    },
    /// Assess loading conditions against a rule set (exit 1 when a criterion fails).
    Assess {
        ship: PathBuf,
        /// Rule-set file (default: the combined IS Code 2008 set, rules/default.toml).
        #[arg(long)]
        rules: Option<PathBuf>,
        /// Condition to assess (default: all).
        #[arg(long)]
        condition: Option<String>,
        #[arg(long)]
        json: bool,
        /// Also write the HTML report (without the limiting-KG curve) to FILE.
        #[arg(long, value_name = "FILE")]
        html: Option<PathBuf>,
    },
    /// Write the HTML compliance report (one self-contained file) of an assessment.
    Report {
        ship: PathBuf,
        #[arg(long)]
        rules: Option<PathBuf>,
        /// Condition to report, or `all` (default: all).
        #[arg(long)]
        condition: Option<String>,
        /// Output HTML file.
        #[arg(long, value_name = "FILE")]
        out: PathBuf,
        /// Drafts FROM:TO:STEP (m) of the limiting-KG curve (default: 0.6·d to
        /// min(1.1·d, D − 0.5) of the first condition, 11 drafts).
        #[arg(long, value_name = "FROM:TO:STEP", conflicts_with = "no_kg_limit")]
        kg_drafts: Option<String>,
        /// Leave the limiting-KG curve out.
        #[arg(long)]
        no_kg_limit: bool,
    },
    /// Criteria whose value or verdict changed between two `assess --json` results
    /// (exit 1 when a criterion went from pass to fail).
    Compare { old: PathBuf, new: PathBuf },
    /// Limiting KG (free-surface corrected) against draft, with the governing criterion.
    KgLimit {
        ship: PathBuf,
        #[arg(long)]
        rules: Option<PathBuf>,
        /// Drafts FROM:TO:STEP at Lpp/2, m.
        #[arg(long)]
        drafts: String,
        /// Trim in metres (T_fwd − T_aft); even keel by default.
        #[arg(long, allow_hyphen_values = true)]
        trim: Option<f64>,
        /// Condition giving density, free-surface moment, TCG and windage (default: the first).
        #[arg(long)]
        condition: Option<String>,
        #[arg(long)]
        json: bool,
    },
    /// Check the hull mesh: closed, manifold, oriented, sized; report its defects.
    CheckHull {
        ship: PathBuf,
        #[arg(long)]
        json: bool,
    },
}
