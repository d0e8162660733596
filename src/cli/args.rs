//! Command-line argument types. Checked into a [`super::config::Command`] in one place.

use clap::{Parser, Subcommand};
use std::path::PathBuf;

#[derive(Debug, Parser)]
#[command(
    name = "intact",
    version,
    about = "Ship intact-stability assessment",
    long_about = None,
    after_help = "Example:\n  intact assess ships/s175/ship.toml\n\nExit codes: 0 success (every criterion passes), 1 a criterion fails, 2 bad input or error."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: CommandArgs,
    /// No progress bars and no warnings on standard error (the JSON and the report still
    /// carry the warnings); errors are still printed.
    #[arg(long, short, global = true)]
    pub quiet: bool,
}

#[derive(Debug, Subcommand)]
pub enum CommandArgs {
    /// Hydrostatic particulars of a condition, a draft, or a table over drafts.
    #[command(
        after_help = "Example:\n  intact hydrostatics ships/s175/ship.toml --drafts 6:10:0.5"
    )]
    Hydrostatics {
        #[arg(help = SHIP_HELP)]
        ship: PathBuf,
        /// Loading condition whose equilibrium is computed.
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
        #[arg(long, help = JSON_HELP)]
        json: bool,
    },
    /// Righting-lever (GZ) curve of a loading condition.
    #[command(
        after_help = "Example:\n  intact gz ships/s175/ship.toml --condition design --heels 0:60:5"
    )]
    Gz {
        #[arg(help = SHIP_HELP)]
        ship: PathBuf,
        #[arg(long, help = CONDITION_HELP)]
        condition: String,
        /// Heel angles FROM:TO:STEP in degrees (negative = port down).
        #[arg(long, default_value = "0:90:1", allow_hyphen_values = true)]
        heels: String,
        /// Hold the upright trim instead of solving it at each heel.
        #[arg(long)]
        fixed_trim: bool,
        #[arg(long, help = JSON_HELP)]
        json: bool,
    },
    /// KN cross curves (G at the keel, free trim) over a range of displacements.
    #[command(
        after_help = "Example:\n  intact kn ships/s175/ship.toml --displacements 12000:30000:2000"
    )]
    Kn {
        #[arg(help = SHIP_HELP)]
        ship: PathBuf,
        /// Displacements FROM:TO:STEP in tonnes.
        #[arg(long, allow_hyphen_values = true)]
        displacements: String,
        /// Heel angles FROM:TO:STEP in degrees.
        #[arg(long, default_value = "0:90:5", allow_hyphen_values = true)]
        heels: String,
        /// LCG from AP, m (default: the even-keel LCB at each displacement).
        #[arg(long)]
        lcg: Option<f64>,
        /// Water density, t/m³ (default 1.025).
        #[arg(long)]
        density: Option<f64>,
        #[arg(long, help = JSON_HELP)]
        json: bool,
    },
    /// Assess loading conditions against a rule set (exit 1 when a criterion fails).
    #[command(
        after_help = "Examples:\n  intact assess ships/s175/ship.toml\n  intact assess ships/s175/ship.toml --json > s175.json"
    )]
    Assess {
        #[arg(help = SHIP_HELP)]
        ship: PathBuf,
        #[arg(long, value_name = "FILE|builtin:NAME", help = RULES_HELP)]
        rules: Option<PathBuf>,
        /// Condition to assess (default: all).
        #[arg(long)]
        condition: Option<String>,
        #[arg(long, help = JSON_HELP)]
        json: bool,
        /// Also write the HTML report (with the limiting-KG curve only when --kg-drafts
        /// is given) to FILE; `-`: to standard output, instead of the table.
        #[arg(long, value_name = "FILE")]
        html: Option<PathBuf>,
        /// Also compute the limiting-KG curve at drafts FROM:TO:STEP (m, even keel) on the
        /// first assessed condition, as `report --kg-drafts` does (at most 200 drafts);
        /// `--json` carries it as `kg_limits`.
        #[arg(long, value_name = "FROM:TO:STEP", allow_hyphen_values = true)]
        kg_drafts: Option<String>,
        /// Verdict of the weather criterion outside its tables' range (IS Code 2.3.5):
        /// fail (not assessed), tables (clamped tables) or simulated (Circ.1200 roll-back
        /// angle); overrides the rule file's `outside_range`.
        #[arg(long, value_name = "fail|tables|simulated")]
        outside_range: Option<String>,
    },
    /// Write the HTML compliance report (one self-contained file) of an assessment.
    #[command(
        after_help = "Example:\n  intact report ships/s175/ship.toml --out s175-report.html"
    )]
    Report {
        #[arg(help = SHIP_HELP)]
        ship: PathBuf,
        #[arg(long, value_name = "FILE|builtin:NAME", help = RULES_HELP)]
        rules: Option<PathBuf>,
        /// Condition to report, or `all` (default: all).
        #[arg(long)]
        condition: Option<String>,
        /// Output HTML file; `-`: standard output, instead of the table.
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
        /// Also print the report to this PDF file (A4) with headless Chromium (Debian's
        /// `chromium`); the HTML stays the primary output.
        #[arg(long, value_name = "FILE")]
        pdf: Option<PathBuf>,
        /// Also write every table of the report as CSV into this directory (created when
        /// missing), one `<table id>.csv` each, units in the header row.
        #[arg(long, value_name = "DIR")]
        csv: Option<PathBuf>,
        /// Verdict of the weather criterion outside its tables' range (IS Code 2.3.5):
        /// fail (not assessed), tables (clamped tables) or simulated (Circ.1200 roll-back
        /// angle); overrides the rule file's `outside_range`.
        #[arg(long, value_name = "fail|tables|simulated")]
        outside_range: Option<String>,
    },
    /// Criteria whose value or verdict changed between two `assess --json` results
    /// (exit 1 when a criterion went from pass to fail, or its margin fell by more than
    /// --fail-on-margin-drop).
    #[command(
        after_help = "Example:\n  intact compare rev-a.json rev-b.json --fail-on-margin-drop 0.1"
    )]
    Compare {
        /// The older `intact assess --json` result.
        old: PathBuf,
        /// The newer `intact assess --json` result.
        new: PathBuf,
        /// Exit 1 when a criterion's margin fell by more than X times its required value,
        /// (m_old − m_new)/|required| > X, even if it still passes (e.g. 0.1: by more than
        /// 10 % of the requirement).
        #[arg(long, value_name = "X", allow_negative_numbers = true)]
        fail_on_margin_drop: Option<f64>,
        #[arg(long, help = JSON_HELP)]
        json: bool,
    },
    /// Limiting KG (free-surface corrected) against draft, with the governing criterion.
    #[command(after_help = "Example:\n  intact kg-limit ships/s175/ship.toml --drafts 7:11:1")]
    KgLimit {
        #[arg(help = SHIP_HELP)]
        ship: PathBuf,
        #[arg(long, value_name = "FILE|builtin:NAME", help = RULES_HELP)]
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
        #[arg(long, help = JSON_HELP)]
        json: bool,
        /// Verdict of the weather criterion outside its tables' range (IS Code 2.3.5):
        /// fail (not assessed), tables (clamped tables) or simulated (Circ.1200 roll-back
        /// angle); overrides the rule file's `outside_range`.
        #[arg(long, value_name = "fail|tables|simulated")]
        outside_range: Option<String>,
    },
    /// GZ curve in a longitudinal regular wave (ship balanced in sinkage and trim), or GM over
    /// a sweep of crest positions.
    #[command(
        after_help = "Example:\n  intact gz-wave ships/s175/ship.toml --condition design --wave-length 175 --wave-height 5 --crests 10"
    )]
    GzWave {
        #[arg(help = SHIP_HELP)]
        ship: PathBuf,
        #[arg(long, help = CONDITION_HELP)]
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
        #[arg(long, help = JSON_HELP)]
        json: bool,
    },
    /// Parametric-roll screening (SGISC Level 1 and 2, time-domain onset, Mathieu chart).
    /// Exit 0 not vulnerable (at Level 1, or at Level 2 by C1 or C2), 1 vulnerable or not
    /// assessed (e.g. no service speed, or C2 resting on an assumed damping), 2 bad input.
    #[command(after_help = "Example:\n  intact paramroll ships/s175/ship.toml --condition design")]
    Paramroll {
        #[arg(help = SHIP_HELP)]
        ship: PathBuf,
        #[arg(long, help = CONDITION_HELP)]
        condition: String,
        /// Parametric-roll rule file (default: the built-in builtin:sgisc-parametric-roll).
        #[arg(long, value_name = "FILE|builtin:NAME")]
        rules: Option<PathBuf>,
        #[arg(long, help = JSON_HELP)]
        json: bool,
    },
    /// The direct 3-DOF (heave, roll, pitch) simulation in a regular head or following wave,
    /// loads integrated over the instantaneous wetted hull, beside the 1-DOF roll model
    /// (informative: exit 0 unless the input is bad).
    #[command(
        after_help = "Example:\n  intact roll3dof ships/s175/ship.toml --condition design --speed 0:10:5 --heading head --wave-height 4"
    )]
    Roll3dof {
        #[arg(help = SHIP_HELP)]
        ship: PathBuf,
        #[arg(long, help = CONDITION_HELP)]
        condition: String,
        /// Ship speed in knots, or a sweep FROM:TO:STEP (at most 41 speeds, run in parallel).
        #[arg(long, allow_hyphen_values = true)]
        speed: String,
        /// Wave heading: head or following seas.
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
        #[arg(long, help = JSON_HELP)]
        json: bool,
    },
    /// Check the hull mesh: closed, manifold, oriented, sized; report its defects.
    #[command(
        after_help = "Examples:\n  intact check-hull ships/wigley/ship.toml\n  intact check-hull ship.toml --repair --out fixed.stl"
    )]
    CheckHull {
        #[arg(help = SHIP_HELP)]
        ship: PathBuf,
        #[arg(long, help = JSON_HELP)]
        json: bool,
        /// Repair the mesh: weld near vertices, remove degenerate and duplicate triangles,
        /// fill small holes, split pinched vertices, re-orient; every change is listed.
        #[arg(long)]
        repair: bool,
        /// Write the repaired mesh to this STL file, in metres (ASCII unless --binary).
        #[arg(long, requires = "repair", value_name = "FILE")]
        out: Option<PathBuf>,
        /// Write binary STL (coordinates rounded to f32) instead of ASCII (exact).
        #[arg(long, requires = "out")]
        binary: bool,
        /// Weld vertices at most this far apart, m (default: 1e-6 × the bounding-box diagonal).
        #[arg(long, requires = "repair", value_name = "M")]
        weld_tolerance: Option<f64>,
        /// Fill holes of at most this many boundary edges; refuse larger ones.
        #[arg(long, requires = "repair", value_name = "N", default_value_t = intact::geometry::repair::DEFAULT_MAX_HOLE_EDGES)]
        max_hole_edges: usize,
    },
    /// Refine the hull mesh: split every edge longer than --max-edge (the surface and the
    /// volume are kept), and write it as STL.
    #[command(
        after_help = "Example:\n  intact refine ships/wigley/ship.toml --max-edge 2 --out fine.stl"
    )]
    Refine {
        #[arg(help = SHIP_HELP)]
        ship: PathBuf,
        /// Longest edge of the refined mesh, m.
        #[arg(long, value_name = "M")]
        max_edge: f64,
        /// The STL file to write, in metres (ASCII unless --binary).
        #[arg(long, value_name = "FILE")]
        out: PathBuf,
        /// Write binary STL (coordinates rounded to f32) instead of ASCII (exact).
        #[arg(long)]
        binary: bool,
        #[arg(long, help = JSON_HELP)]
        json: bool,
    },
    /// The weather criterion simulated in the time domain beside the classical one
    /// (informative: exit 0 unless the input is bad).
    #[command(
        after_help = "Example:\n  intact weather-sim ships/s175/ship.toml --condition design --realisations 5 --timeseries gust.csv"
    )]
    WeatherSim {
        #[arg(help = SHIP_HELP)]
        ship: PathBuf,
        #[arg(long, help = CONDITION_HELP)]
        condition: String,
        /// Rule set with a weather criterion, a file or builtin:NAME (default:
        /// builtin:default).
        #[arg(long, value_name = "FILE|builtin:NAME")]
        rules: Option<PathBuf>,
        #[arg(long, help = JSON_HELP)]
        json: bool,
        /// Write time, heel of the two gust scenarios to this CSV file; `-`: to standard
        /// output, instead of the table.
        #[arg(long, value_name = "FILE.csv")]
        timeseries: Option<PathBuf>,
        /// Irregular-sea realisations.
        #[arg(long, default_value_t = 20, allow_negative_numbers = true)]
        realisations: i64,
        /// Length of each irregular realisation, s.
        #[arg(long, default_value_t = 3600.0, allow_negative_numbers = true)]
        duration: f64,
        /// Seed of the irregular realisations (default 2008).
        #[arg(long, default_value_t = intact::assessment::weather_sim::DEFAULT_SEED)]
        seed: u64,
        /// Verdict of the weather criterion outside its tables' range (IS Code 2.3.5):
        /// fail (not assessed), tables (clamped tables) or simulated (Circ.1200 roll-back
        /// angle); overrides the rule file's `outside_range`.
        #[arg(long, value_name = "fail|tables|simulated")]
        outside_range: Option<String>,
    },
    /// Roll damping from records.
    #[command(after_help = "Example:\n  intact damping fit decay.csv --scale 68")]
    Damping {
        #[command(subcommand)]
        command: DampingArgs,
    },
    /// Tank capacity and sounding tables: volume, mass, centroid and free-surface moment at
    /// each sounding, exact for the tank's geometry, at even keel or a given trim.
    #[command(
        after_help = "Example:\n  intact tanks ships/s175/loading.toml --soundings 0:1.6:0.2 --trim 1.0"
    )]
    Tanks {
        #[arg(help = SHIP_HELP)]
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
        #[arg(long, help = JSON_HELP)]
        json: bool,
    },
    /// The built-in rule sets: list them, or print one to start a rule file of your own.
    #[command(
        after_help = "Examples:\n  intact rules list\n  intact rules show is2008-general > my-rules.toml"
    )]
    Rules {
        #[command(subcommand)]
        command: RulesCommandArgs,
    },
    /// Print the shell completion script for SHELL.
    #[command(
        after_help = "Example:\n  intact completions bash > ~/.local/share/bash-completion/completions/intact"
    )]
    Completions {
        /// The shell to complete in.
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Print the manual page (roff) of intact, or of one of its commands.
    #[command(
        after_help = "Examples:\n  intact man > intact.1 && man ./intact.1\n  intact man assess > intact-assess.1"
    )]
    Man {
        /// The command whose page to print, e.g. `assess` or `damping fit` (default: intact
        /// itself, which lists every command).
        command: Vec<String>,
    },
    /// Sweeps: plan many cases of one command, run them here or on a Slurm cluster, merge.
    #[command(
        after_help = "Example:\n  intact sweep plan SWEEP.toml --out plan.json --shards 4\n  intact sweep run plan.json --out results\n  intact sweep merge results --out result.json --csv result.csv"
    )]
    Sweep {
        #[command(subcommand)]
        command: SweepArgs,
    },
    /// Print the JSON Schema of a command's `--json` output (also in docs/schema/).
    #[command(
        after_help = "Examples:\n  intact schema assess > assess.schema.json\n  intact schema damping fit"
    )]
    Schema {
        /// The command, e.g. `assess`, `kg-limit` or `damping fit`.
        #[arg(required = true)]
        command: Vec<String>,
    },
    /// Run the assessment service: an HTTP API, a job queue and a store of every run.
    #[command(
        after_help = "Example:\n  intact serve --addr 127.0.0.1:8080 --data ./intact-data --token-file token.txt"
    )]
    Serve {
        /// Address to listen on (port 0: any free port, printed on start).
        #[arg(long, default_value = "127.0.0.1:8080")]
        addr: std::net::SocketAddr,
        /// Folder of the store (SQLite) and the uploaded files; created if missing.
        #[arg(long, default_value = "intact-data")]
        data: PathBuf,
        /// File whose first line is the bearer token every POST and DELETE must carry.
        #[arg(long)]
        token_file: PathBuf,
        /// Reads need the token too (always so when listening beyond loopback).
        #[arg(long)]
        protect_reads: bool,
        /// Threads that run the jobs.
        #[arg(long, default_value_t = 1)]
        workers: usize,
        /// Largest upload, MiB.
        #[arg(long, default_value_t = 200)]
        max_upload_mib: u64,
        /// Most files in a bundle.
        #[arg(long, default_value_t = 1000)]
        max_bundle_files: usize,
        /// Largest unpacked bundle, MiB.
        #[arg(long, default_value_t = 1024)]
        max_unpacked_mib: u64,
        /// Jobs queued or running at once (more are refused with 429).
        #[arg(long, default_value_t = 16)]
        queue: usize,
        /// Time limit of one job, s.
        #[arg(long, default_value_t = 3600)]
        job_time_limit: u64,
    },
}

#[derive(Debug, Clone, PartialEq, Subcommand)]
pub enum SweepArgs {
    /// The cases of a sweep file, each with its id and estimated cost, in balanced shards.
    #[command(after_help = "Example:\n  intact sweep plan SWEEP.toml --out plan.json --shards 4")]
    Plan {
        /// The sweep file (TOML); its paths are read relative to it.
        sweep: PathBuf,
        /// The plan file to write (JSON).
        #[arg(long)]
        out: PathBuf,
        /// Number of shards (job-array tasks) of balanced estimated cost.
        #[arg(long, default_value_t = 1)]
        shards: usize,
    },
    /// Run the cases of a plan (one shard, or all) into a results folder; cases whose result
    /// is there already are skipped.
    #[command(after_help = "Example:\n  intact sweep run plan.json --shard 0/4 --out results")]
    Run {
        /// The plan file written by `intact sweep plan`.
        plan: PathBuf,
        /// Shard I/N (I from 0); without it, SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX,
        /// else every case.
        #[arg(long)]
        shard: Option<String>,
        /// The results folder (made if missing).
        #[arg(long)]
        out: PathBuf,
    },
    /// Merge a results folder into one result (every case exactly once, in plan order).
    #[command(
        after_help = "Example:\n  intact sweep merge results --out result.json --csv result.csv"
    )]
    Merge {
        /// The results folder written by `intact sweep run`.
        dir: PathBuf,
        /// The merged result to write (JSON).
        #[arg(long)]
        out: PathBuf,
        /// Also write one row per case as CSV.
        #[arg(long)]
        csv: Option<PathBuf>,
    },
    /// Write the Slurm job-array script of a plan and its dependent merge job; --submit
    /// submits both.
    #[command(
        after_help = "Example:\n  intact sweep slurm plan.json --out results --time 01:00:00 --submit"
    )]
    Slurm {
        /// The plan file written by `intact sweep plan` (one array task per shard).
        plan: PathBuf,
        /// The results folder (also holds the scripts and the jobs' logs).
        #[arg(long)]
        out: PathBuf,
        /// Slurm partition.
        #[arg(long)]
        partition: Option<String>,
        /// Time limit of each task, HH:MM:SS.
        #[arg(long)]
        time: Option<String>,
        /// CPUs per task (the threads of each shard's run).
        #[arg(long)]
        cpus_per_task: Option<u32>,
        /// Submit with sbatch and print the job ids.
        #[arg(long)]
        submit: bool,
    },
}

#[derive(Debug, Subcommand)]
pub enum RulesCommandArgs {
    /// Name, instrument and paragraphs of every built-in rule set.
    #[command(after_help = "Example:\n  intact rules list")]
    List {
        #[arg(long, help = JSON_HELP)]
        json: bool,
    },
    /// Print a built-in rule set's TOML text.
    #[command(after_help = "Example:\n  intact rules show is2008-general > my-rules.toml")]
    Show {
        /// The built-in set's name, as `intact rules list` prints it (with or without
        /// `builtin:`).
        name: String,
    },
}

#[derive(Debug, Subcommand)]
pub enum DampingArgs {
    /// Period, ζ(φ), Bertin N(φ) and b1/b2 from a free roll-decay CSV record.
    #[command(
        after_help = "Example:\n  intact damping fit tests/data/kvlcc2/model_test_21337.csv --scale 68"
    )]
    Fit {
        /// The decay record, a CSV file with a time and a heel column.
        decay: PathBuf,
        /// Name of the time column, s.
        #[arg(long, default_value = "time")]
        time_column: String,
        /// Name of the heel column.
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
        #[arg(long, help = JSON_HELP)]
        json: bool,
    },
}

const SHIP_HELP: &str = "The ship file (TOML); its hull file is read relative to it";
const CONDITION_HELP: &str = "Name of the loading condition in the ship file";
const JSON_HELP: &str = "Print the result as JSON instead of text";
const RULES_HELP: &str = "Rule set: a TOML file (its includes relative to it) or a built-in \
                          set builtin:NAME (`intact rules list`); default: builtin:default, \
                          the combined IS Code 2008 set";

/// Wave heading relative to the ship.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum HeadingArg {
    Head,
    Following,
}

#[cfg(test)]
mod tests {
    use super::Cli;
    use clap::{CommandFactory, Parser};

    /// Every command below `intact`, with its path (`["damping", "fit"]`).
    fn commands(
        cmd: &clap::Command,
        path: Vec<String>,
        out: &mut Vec<(Vec<String>, clap::Command)>,
    ) {
        for sub in cmd.get_subcommands().filter(|s| s.get_name() != "help") {
            let mut p = path.clone();
            p.push(sub.get_name().to_string());
            out.push((p.clone(), sub.clone()));
            commands(sub, p, out);
        }
    }

    fn tree() -> Vec<(Vec<String>, clap::Command)> {
        let mut root = Cli::command();
        root.build();
        let mut all = vec![(vec![], root.clone())];
        commands(&root, vec![], &mut all);
        all
    }

    #[test]
    fn every_argument_has_a_help_line_and_every_command_an_about() {
        let mut missing = vec![];
        for (path, cmd) in tree() {
            if cmd.get_about().is_none() {
                missing.push(format!("intact {}: no about", path.join(" ")));
            }
            for a in cmd.get_arguments() {
                let builtin = matches!(a.get_id().as_str(), "help" | "version");
                if !builtin && a.get_help().is_none_or(|h| h.to_string().trim().is_empty()) {
                    missing.push(format!(
                        "intact {} {}: no help line",
                        path.join(" "),
                        a.get_id()
                    ));
                }
            }
        }
        assert!(missing.is_empty(), "{missing:#?}");
    }

    /// Each command shows an example in its help, and every example parses as written.
    #[test]
    fn every_command_has_an_example_that_parses() {
        let mut bad = vec![];
        for (path, cmd) in tree() {
            let help = cmd
                .get_after_help()
                .map(|h| h.to_string())
                .unwrap_or_default();
            let examples: Vec<&str> = help
                .lines()
                .map(str::trim)
                .filter(|l| l.starts_with("intact "))
                .collect();
            let name = format!("intact {}", path.join(" "));
            if !path.is_empty() && !examples.iter().any(|e| e.starts_with(name.trim_end())) {
                bad.push(format!("{name}: no example of itself in {help:?}"));
            }
            for e in examples {
                // the command line up to a redirection or a second command
                let words: Vec<&str> = e
                    .split_whitespace()
                    .take_while(|w| !matches!(*w, ">" | "&&" | "|"))
                    .collect();
                if let Err(err) = Cli::try_parse_from(&words) {
                    bad.push(format!("{name}: example {e:?} does not parse: {err}"));
                }
            }
        }
        assert!(bad.is_empty(), "{bad:#?}");
    }
}
