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
        #[arg(long, allow_hyphen_values = true)]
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
        #[arg(long, allow_hyphen_values = true)]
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
        /// Verdict of the weather criterion outside its tables' range (IS Code 2.3.5):
        /// fail (not assessed), tables (clamped tables) or simulated (Circ.1200 roll-back
        /// angle); overrides the rule file's `outside_range`.
        #[arg(long, value_name = "fail|tables|simulated")]
        outside_range: Option<String>,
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
        #[arg(
            long,
            value_name = "FROM:TO:STEP",
            conflicts_with = "no_kg_limit",
            allow_hyphen_values = true
        )]
        kg_drafts: Option<String>,
        /// Leave the limiting-KG curve out.
        #[arg(long)]
        no_kg_limit: bool,
        /// Verdict of the weather criterion outside its tables' range (IS Code 2.3.5):
        /// fail (not assessed), tables (clamped tables) or simulated (Circ.1200 roll-back
        /// angle); overrides the rule file's `outside_range`.
        #[arg(long, value_name = "fail|tables|simulated")]
        outside_range: Option<String>,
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
        #[arg(long, allow_hyphen_values = true)]
        drafts: String,
        /// Trim in metres (T_fwd − T_aft); even keel by default.
        #[arg(long, allow_hyphen_values = true)]
        trim: Option<f64>,
        /// Condition giving density, free-surface moment, TCG and windage (default: the first).
        #[arg(long)]
        condition: Option<String>,
        #[arg(long)]
        json: bool,
        /// Verdict of the weather criterion outside its tables' range (IS Code 2.3.5):
        /// fail (not assessed), tables (clamped tables) or simulated (Circ.1200 roll-back
        /// angle); overrides the rule file's `outside_range`.
        #[arg(long, value_name = "fail|tables|simulated")]
        outside_range: Option<String>,
    },
    /// GZ curve in a longitudinal regular wave (ship balanced in sinkage and trim), or GM over
    /// a sweep of crest positions.
    GzWave {
        ship: PathBuf,
        #[arg(long)]
        condition: String,
        /// Wave length λ, m.
        #[arg(long)]
        wave_length: f64,
        /// Wave height H (crest to trough), m.
        #[arg(long)]
        wave_height: f64,
        /// Crest position from the AP, m: the GZ curve with the crest there.
        #[arg(
            long,
            allow_hyphen_values = true,
            conflicts_with = "crests",
            required_unless_present = "crests"
        )]
        crest: Option<f64>,
        /// Crest positions per wave length (from amidships): GM at each, mean and half range.
        #[arg(long)]
        crests: Option<usize>,
        /// Heel angles FROM:TO:STEP in degrees (with --crest).
        #[arg(long, default_value = "0:60:2", allow_hyphen_values = true)]
        heels: String,
        /// Linear wave pressure stretched to the surface (Smith effect) instead of
        /// hydrostatic pressure below the profile; GM is then the slope of GZ.
        #[arg(long)]
        smith: bool,
        #[arg(long)]
        json: bool,
    },
    /// Parametric-roll screening (SGISC Level 1 and 2, time-domain onset, Mathieu chart).
    /// Exit 0 not vulnerable (at Level 1, or at Level 2 by C1 or C2), 1 vulnerable or not
    /// assessed (e.g. no service speed, or C2 resting on an assumed damping), 2 bad input.
    Paramroll {
        ship: PathBuf,
        #[arg(long)]
        condition: String,
        /// Parametric-roll rule file (default: rules/sgisc-parametric-roll.toml).
        #[arg(long)]
        rules: Option<PathBuf>,
        #[arg(long)]
        json: bool,
    },
    /// The direct 3-DOF (heave, roll, pitch) simulation in a regular head or following wave,
    /// loads integrated over the instantaneous wetted hull, beside the 1-DOF roll model
    /// (informative: exit 0 unless the input is bad).
    Roll3dof {
        ship: PathBuf,
        #[arg(long)]
        condition: String,
        /// Ship speed in knots, or a sweep FROM:TO:STEP (at most 41 speeds, run in parallel).
        #[arg(long, allow_hyphen_values = true)]
        speed: String,
        #[arg(long, value_enum)]
        heading: HeadingArg,
        /// Wave height H (crest to trough), m.
        #[arg(long)]
        wave_height: f64,
        /// Wave length λ, m (default: Lpp).
        #[arg(long)]
        wave_length: Option<f64>,
        /// Encounter periods to simulate.
        #[arg(long, default_value_t = 100)]
        periods: usize,
        /// Froude–Krylov pressure with the Smith effect (linear wave pressure, stretched)
        /// instead of hydrostatic pressure below the wave profile.
        #[arg(long)]
        smith: bool,
        #[arg(long)]
        json: bool,
    },
    /// Check the hull mesh: closed, manifold, oriented, sized; report its defects.
    CheckHull {
        ship: PathBuf,
        #[arg(long)]
        json: bool,
    },
    /// The weather criterion simulated in the time domain beside the classical one
    /// (informative: exit 0 unless the input is bad).
    WeatherSim {
        ship: PathBuf,
        #[arg(long)]
        condition: String,
        /// Rule-set file with a weather criterion (default: rules/default.toml).
        #[arg(long)]
        rules: Option<PathBuf>,
        #[arg(long)]
        json: bool,
        /// Write time, heel of the two gust scenarios to this CSV file.
        #[arg(long, value_name = "FILE.csv")]
        timeseries: Option<PathBuf>,
        /// Irregular-sea realisations.
        #[arg(long, default_value_t = 20, allow_negative_numbers = true)]
        realisations: i64,
        /// Length of each irregular realisation, s.
        #[arg(long, default_value_t = 3600.0, allow_negative_numbers = true)]
        duration: f64,
        /// Seed of the irregular realisations (default 2008).
        #[arg(long, default_value_t = crate::assessment::weather_sim::DEFAULT_SEED)]
        seed: u64,
        /// Verdict of the weather criterion outside its tables' range (IS Code 2.3.5):
        /// fail (not assessed), tables (clamped tables) or simulated (Circ.1200 roll-back
        /// angle); overrides the rule file's `outside_range`.
        #[arg(long, value_name = "fail|tables|simulated")]
        outside_range: Option<String>,
    },
    /// Roll damping from records.
    Damping {
        #[command(subcommand)]
        command: DampingArgs,
    },
    /// Tank capacity and sounding tables: volume, mass, centroid and free-surface moment at
    /// each sounding, exact for the tank's geometry, at even keel or a given trim.
    Tanks {
        ship: PathBuf,
        /// Only this tank.
        #[arg(long)]
        tank: Option<String>,
        /// Soundings FROM:TO:STEP in metres (default: each tank from 0 to its top).
        #[arg(long, allow_hyphen_values = true)]
        soundings: Option<String>,
        /// Trim in metres (T_fwd − T_aft); even keel by default.
        #[arg(long, allow_hyphen_values = true)]
        trim: Option<f64>,
        #[arg(long)]
        json: bool,
    },
}

#[derive(Debug, Subcommand)]
pub enum DampingArgs {
    /// Period, ζ(φ), Bertin N(φ) and b1/b2 from a free roll-decay CSV record.
    Fit {
        decay: PathBuf,
        #[arg(long, default_value = "time")]
        time_column: String,
        #[arg(long, default_value = "phi")]
        phi_column: String,
        /// Unit of the heel column: rad or deg.
        #[arg(long, default_value = "rad")]
        unit: String,
        /// Model scale factor λ (1 = full scale); times scale with √λ.
        #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
        scale: f64,
        /// Start of the part of the record to analyse, s (record time).
        #[arg(long, allow_negative_numbers = true)]
        from: Option<f64>,
        /// End of the part of the record to analyse, s (record time).
        #[arg(long, allow_negative_numbers = true)]
        to: Option<f64>,
        /// Half-periods departing from the median by more than this fraction are not free
        /// decay and are left out.
        #[arg(long, default_value_t = 0.10, allow_negative_numbers = true)]
        half_period_tolerance: f64,
        #[arg(long)]
        json: bool,
    },
}

/// Wave heading relative to the ship.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum HeadingArg {
    Head,
    Following,
}
