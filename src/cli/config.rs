//! Checked configuration: every command-line value is validated here, once.

use super::args::{CommandArgs, DampingArgs, RulesCommandArgs};
use super::write::Destination;
use intact::assessment::weather_sim::WeatherSimOptions;
use intact::dynamics::decay::{AngleUnit, DecayOptions};
use intact::rules::builtin::{self, BuiltinKind, BuiltinRuleFile};
use intact::rules::OutsideRangePolicy;
use std::path::PathBuf;
use thiserror::Error;

#[derive(Debug, Error, PartialEq)]
pub enum ConfigError {
    #[error("--{flag} {value:?}: expected FROM:TO:STEP (numbers, STEP > 0, TO ≥ FROM)")]
    BadRange { flag: &'static str, value: String },
    #[error("--{flag} {value:?}: the range has {count} values, more than the {max} allowed")]
    TooMany {
        flag: &'static str,
        value: String,
        /// The count as a whole number, or in powers of ten when it is very large.
        count: String,
        max: usize,
    },
    #[error("--{flag} {value:?}: STEP is too small for the numbers FROM and TO (consecutive values are equal)")]
    StepBelowResolution { flag: &'static str, value: String },
    #[error("--heels {value:?}: heels must lie within -180° to 180°")]
    HeelOutOfRange { value: String },
    #[error("--{flag} {value:?}: every value must be above zero")]
    NotPositive { flag: &'static str, value: String },
    #[error(
        "the wave steepness H/λ = {} (H = {} m, λ = {} m) is above 1/7, the steepest regular \
         wave (it would break)",
        number_text(*.steepness), number_text(*.height_m), number_text(*.length_m)
    )]
    TooSteep {
        height_m: f64,
        length_m: f64,
        steepness: f64,
    },
    #[error("--{flag} must be a finite number{extra} (got {})", number_text(*.value))]
    BadNumber {
        flag: &'static str,
        value: f64,
        extra: &'static str,
    },
    #[error("--from {from} s must be before --to {to} s")]
    WindowOrder { from: f64, to: f64 },
    #[error("give one of --condition NAME, --draft T or --drafts FROM:TO:STEP")]
    HydrostaticsMode,
    #[error("--realisations must be a whole number from 1 to {max} (got {value})")]
    BadRealisations { value: i64, max: i64 },
    #[error("--{flag} {value}: expected a whole number from 1 to {max}")]
    OutOfRange {
        flag: &'static str,
        value: u64,
        max: u64,
    },
    #[error("--unit {0:?}: expected rad or deg")]
    BadUnit(String),
    #[error("--crests {0}: expected 1 to 360 crest positions per wave length")]
    BadCrestCount(usize),
    #[error("give exactly one of --crest X or --crests N")]
    CrestMode,
    #[error(
        "--periods {0}: expected 10 to {max} encounter periods (the roll settles to its steady \
         amplitude within a few hundred; the 1-DOF screening runs 300)",
        max = MAX_PERIODS
    )]
    BadPeriods(usize),
    #[error("--{flag} {value:?}: at most {max} drafts (a draft every few centimetres over the whole depth needs fewer; each is a search over KG)")]
    TooManyKgDrafts {
        flag: &'static str,
        value: String,
        max: usize,
    },
    #[error("--outside-range {0:?}: expected one of fail, tables, simulated")]
    BadOutsideRange(String),
    #[error("--{flag} {value:?}: every value must be zero or above")]
    Negative { flag: &'static str, value: String },
    /// A `builtin:NAME` that is not built in, or of the wrong kind for the command.
    #[error("--rules {value}: {message}")]
    BadBuiltin { value: String, message: String },
    #[error("{0}")]
    NoSuchBuiltin(String),
    #[error("--out {0}: the mesh is written as STL: give a file name ending in .stl")]
    RepairOutNotStl(String),
    #[error("--max-hole-edges {0}: a hole has at least 3 edges")]
    BadHoleEdges(usize),
    #[error("--{flag} - and --json would both write to standard output: give --{flag} a file, or leave out --json")]
    TwoOnStdout { flag: &'static str },
}

/// Where a rule set comes from: built in, or a file on disk (its includes relative to it).
#[derive(Debug, Clone, PartialEq)]
pub enum RuleSource {
    Builtin(&'static BuiltinRuleFile),
    File(PathBuf),
}

impl RuleSource {
    /// The `--rules` value: `builtin:NAME` names a built-in file of `kind`, anything else a
    /// file; none: the built-in `default_name`.
    fn from_arg(
        value: Option<PathBuf>,
        kind: BuiltinKind,
        default_name: &str,
    ) -> Result<Self, ConfigError> {
        let Some(path) = value else {
            return Ok(RuleSource::Builtin(
                builtin::find(default_name).expect("the default rule set is built in"),
            ));
        };
        if !builtin::is_builtin_path(&path) {
            return Ok(RuleSource::File(path));
        }
        let text = path.display().to_string();
        let bad = |message: String| ConfigError::BadBuiltin {
            value: text.clone(),
            message,
        };
        let b = builtin::find(&text).map_err(|_| {
            bad(format!(
                "no built-in rule set of that name; built in: {} (`intact rules list`)",
                builtin::names().join(", ")
            ))
        })?;
        match (b.kind, kind) {
            (found, wanted) if found == wanted => Ok(RuleSource::Builtin(b)),
            (BuiltinKind::ParametricRoll, _) => Err(bad(
                "that is the parametric-roll rule data of `intact paramroll`, not a criteria \
                 rule set"
                    .into(),
            )),
            (BuiltinKind::Criteria, _) => Err(bad(format!(
                "that is a criteria rule set; `intact paramroll` reads parametric-roll rule \
                 data (builtin:{})",
                builtin::PARAMETRIC_ROLL
            ))),
        }
    }
}

/// What `intact rules` does.
#[derive(Debug, Clone, PartialEq)]
pub enum RulesCommand {
    List { json: bool },
    Show(&'static BuiltinRuleFile),
}

/// Where the crest of `gz-wave` sits.
#[derive(Debug, Clone, PartialEq)]
pub enum CrestChoice {
    /// Crest at x from the AP: the GZ curve.
    At(f64),
    /// N crest positions per wave length from amidships: GM at each.
    Sweep(usize),
}

/// How `hydrostatics` chooses its floating position(s).
#[derive(Debug, Clone, PartialEq)]
pub enum HydroMode {
    Condition(String),
    Draft {
        draft_m: f64,
        trim_m: f64,
        density_t_m3: f64,
    },
    Table {
        drafts_m: Vec<f64>,
        trim_m: f64,
        density_t_m3: f64,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    Hydrostatics {
        ship: PathBuf,
        mode: HydroMode,
        json: bool,
    },
    Gz {
        ship: PathBuf,
        condition: String,
        heels_deg: Vec<f64>,
        free_trim: bool,
        json: bool,
    },
    Kn {
        ship: PathBuf,
        displacements_t: Vec<f64>,
        heels_deg: Vec<f64>,
        lcg_m: Option<f64>,
        density_t_m3: f64,
        json: bool,
    },
    CheckHull {
        ship: PathBuf,
        json: bool,
        repair: Option<RepairRequest>,
    },
    Refine {
        ship: PathBuf,
        max_edge_m: f64,
        out: PathBuf,
        binary: bool,
        json: bool,
    },
    GzWave {
        ship: PathBuf,
        condition: String,
        wave_length_m: f64,
        wave_height_m: f64,
        crest: CrestChoice,
        heels_deg: Vec<f64>,
        smith: bool,
        json: bool,
    },
    Roll3dof {
        ship: PathBuf,
        condition: String,
        speeds_kn: Vec<f64>,
        heading: intact::dynamics::waves::Heading,
        wave_height_m: f64,
        /// `None`: Lpp.
        wave_length_m: Option<f64>,
        periods: usize,
        smith: bool,
        json: bool,
    },
    Paramroll {
        ship: PathBuf,
        condition: String,
        rules: RuleSource,
        json: bool,
    },
    Assess {
        ship: PathBuf,
        rules: RuleSource,
        condition: Option<String>,
        json: bool,
        html: Option<Destination>,
        /// `None`: the rule file's.
        outside_range: Option<OutsideRangePolicy>,
        /// Drafts of the limiting-KG curve (`None`: no curve).
        kg_drafts_m: Option<Vec<f64>>,
    },
    Report {
        ship: PathBuf,
        rules: RuleSource,
        /// Empty: all conditions.
        conditions: Vec<String>,
        out: Destination,
        kg_drafts: KgDrafts,
        outside_range: Option<OutsideRangePolicy>,
        /// Also print the report to this PDF.
        pdf: Option<PathBuf>,
        /// Also write the report's tables as CSV into this directory.
        csv: Option<PathBuf>,
    },
    Compare {
        old: PathBuf,
        new: PathBuf,
        /// Largest accepted margin drop as a fraction of the required value.
        fail_on_margin_drop: Option<f64>,
        json: bool,
    },
    KgLimit {
        ship: PathBuf,
        rules: RuleSource,
        drafts_m: Vec<f64>,
        trim_m: f64,
        condition: Option<String>,
        json: bool,
        outside_range: Option<OutsideRangePolicy>,
    },
    WeatherSim {
        ship: PathBuf,
        rules: RuleSource,
        condition: String,
        options: WeatherSimOptions,
        timeseries: Option<Destination>,
        json: bool,
        outside_range: Option<OutsideRangePolicy>,
    },
    DampingFit {
        decay: PathBuf,
        time_column: String,
        phi_column: String,
        unit: AngleUnit,
        scale: f64,
        options: DecayOptions,
        json: bool,
    },
    Tanks {
        ship: PathBuf,
        tank: Option<String>,
        /// `None`: each tank from 0 to its top.
        soundings_m: Option<Vec<f64>>,
        trim_m: f64,
        json: bool,
    },
    Rules(RulesCommand),
    Sweep(super::args::SweepArgs),
    Completions(clap_complete::Shell),
    /// The manual page of the command at this path below `intact` (empty: `intact`).
    Man(Vec<String>),
    /// The JSON Schema of the `--json` output of the command at this path.
    Schema(Vec<String>),
    Serve(Serve),
}

/// `intact serve`'s checked settings.
#[derive(Debug, Clone)]
pub struct Serve(pub intact::service::ServeConfig);

impl PartialEq for Serve {
    fn eq(&self, other: &Self) -> bool {
        let (a, b) = (&self.0, &other.0);
        (
            a.addr,
            &a.data_dir,
            &a.token_file,
            a.protect_reads,
            a.workers,
        ) == (
            b.addr,
            &b.data_dir,
            &b.token_file,
            b.protect_reads,
            b.workers,
        ) && (
            a.max_upload_bytes,
            a.limits,
            a.queue_capacity,
            a.job_time_limit,
        ) == (
            b.max_upload_bytes,
            b.limits,
            b.queue_capacity,
            b.job_time_limit,
        )
    }
}

impl Command {
    /// True when standard output carries a file's bytes (a report, a CSV, a completion script,
    /// a man page, a rule file), printed exactly as they are.
    pub fn prints_file(&self) -> bool {
        match self {
            Command::Report { out, .. } => out.is_stdout(),
            Command::Assess { html, .. }
            | Command::WeatherSim {
                timeseries: html, ..
            } => html.as_ref().is_some_and(Destination::is_stdout),
            Command::Rules(RulesCommand::Show(_))
            | Command::Completions(_)
            | Command::Man(_)
            | Command::Schema(_) => true,
            _ => false,
        }
    }
}

/// Most irregular realisations accepted, and the longest realisation: 3 h, the longest a
/// short-term sea state is taken as stationary (realisations of 1 h to 3 h, common practice for
/// MSC.1/Circ.1627 ch. 3). The shortest depends on the ship (the ramp and ten roll cycles, see
/// `weather_sim`).
const MAX_REALISATIONS: i64 = 10_000;
const MAX_DURATION_S: f64 = 10_800.0;
/// Most encounter periods of a `roll3dof` run.
const MAX_PERIODS: usize = 1_000;
/// Largest model scale factor λ of `damping fit`: beyond 1:1000 even a 400 m ship would be a
/// model under 0.4 m, smaller than any towing-tank model.
const MAX_MODEL_SCALE: f64 = 1_000.0;
/// Most drafts of a limiting-KG curve (`kg-limit --drafts`, `report --kg-drafts`).
const MAX_KG_DRAFTS: usize = 200;
/// Drafts of the report's limiting-KG curve.
pub use intact::report::booklet::KgDrafts;

fn criteria_rules(value: Option<PathBuf>) -> Result<RuleSource, ConfigError> {
    RuleSource::from_arg(value, BuiltinKind::Criteria, builtin::DEFAULT)
}

/// A destination that must not share standard output with `--json`.
fn destination(flag: &'static str, path: PathBuf, json: bool) -> Result<Destination, ConfigError> {
    let d = Destination::from_arg(path);
    if d.is_stdout() && json {
        return Err(ConfigError::TwoOnStdout { flag });
    }
    Ok(d)
}

/// `check-hull --repair`: what the repair may do and where the repaired mesh goes.
#[derive(Debug, Clone, PartialEq)]
pub struct RepairRequest {
    pub options: intact::geometry::repair::RepairOptions,
    /// An STL file (not standard output), written only if the repair succeeds.
    pub out: Option<PathBuf>,
    pub binary: bool,
}

/// An `--out` file that must be an STL (not standard output).
fn stl_out(p: PathBuf) -> Result<PathBuf, ConfigError> {
    let stl = p
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("stl"));
    if !stl {
        return Err(ConfigError::RepairOutNotStl(p.display().to_string()));
    }
    Ok(p)
}

fn repair_request(
    out: Option<PathBuf>,
    binary: bool,
    weld_tolerance: Option<f64>,
    max_hole_edges: usize,
) -> Result<RepairRequest, ConfigError> {
    if let Some(t) = weld_tolerance {
        if !t.is_finite() || t < 0.0 {
            return Err(ConfigError::BadNumber {
                flag: "weld-tolerance",
                value: t,
                extra: " of zero or above",
            });
        }
    }
    if max_hole_edges < 3 {
        return Err(ConfigError::BadHoleEdges(max_hole_edges));
    }
    let out = out.map(stl_out).transpose()?;
    Ok(RepairRequest {
        options: intact::geometry::repair::RepairOptions {
            weld_tolerance_m: weld_tolerance,
            max_hole_edges,
        },
        out,
        binary,
    })
}

const DEFAULT_DENSITY: f64 = 1.025;

impl Command {
    pub fn from_args(a: CommandArgs) -> Result<Self, ConfigError> {
        Ok(match a {
            CommandArgs::Hydrostatics {
                ship,
                condition,
                draft,
                trim,
                drafts,
                density,
                json,
            } => {
                let trim_m = finite("trim", trim.unwrap_or(0.0), false)?;
                let density_t_m3 = density_or_default(density)?;
                let mode = match (condition, draft, drafts) {
                    (Some(c), None, None) => HydroMode::Condition(c),
                    (None, Some(d), None) => HydroMode::Draft {
                        draft_m: finite("draft", d, true)?,
                        trim_m,
                        density_t_m3,
                    },
                    (None, None, Some(r)) => HydroMode::Table {
                        drafts_m: range("drafts", &r, 10_000)?,
                        trim_m,
                        density_t_m3,
                    },
                    _ => return Err(ConfigError::HydrostaticsMode),
                };
                Command::Hydrostatics { ship, mode, json }
            }
            CommandArgs::Gz {
                ship,
                condition,
                heels,
                fixed_trim,
                json,
            } => {
                let heels_deg = heel_range(&heels)?;
                Command::Gz {
                    ship,
                    condition,
                    heels_deg,
                    free_trim: !fixed_trim,
                    json,
                }
            }
            CommandArgs::Kn {
                ship,
                displacements,
                heels,
                lcg,
                density,
                json,
            } => Command::Kn {
                ship,
                displacements_t: positive_range("displacements", &displacements)?,
                heels_deg: heel_range(&heels)?,
                lcg_m: lcg.map(|v| finite("lcg", v, false)).transpose()?,
                density_t_m3: density_or_default(density)?,
                json,
            },
            CommandArgs::Refine {
                ship,
                max_edge,
                out,
                binary,
                json,
            } => Command::Refine {
                ship,
                max_edge_m: finite("max-edge", max_edge, true)?,
                out: stl_out(out)?,
                binary,
                json,
            },
            CommandArgs::CheckHull {
                ship,
                json,
                repair,
                out,
                binary,
                weld_tolerance,
                max_hole_edges,
            } => Command::CheckHull {
                ship,
                json,
                repair: repair
                    .then(|| repair_request(out, binary, weld_tolerance, max_hole_edges))
                    .transpose()?,
            },
            CommandArgs::GzWave {
                ship,
                condition,
                wave_length,
                wave_height,
                crest,
                crests,
                heels,
                smith,
                json,
            } => {
                let wave_length_m = finite("wave-length", wave_length, true)?;
                let wave_height_m = finite("wave-height", wave_height, false)?;
                if wave_height_m < 0.0 {
                    return Err(ConfigError::BadNumber {
                        flag: "wave-height",
                        value: wave_height_m,
                        extra: " ≥ 0",
                    });
                }
                let crest = match (crest, crests) {
                    (Some(x), None) if x.abs() <= MAX_CREST_FROM_AP_M => CrestChoice::At(x),
                    (Some(x), None) => {
                        return Err(ConfigError::BadNumber {
                            flag: "crest",
                            value: x,
                            extra: " within 10 km of the AP (the wave repeats every λ: give the \
                                    crest within one wave length of the hull)",
                        })
                    }
                    (None, Some(n)) if (1..=360).contains(&n) => CrestChoice::Sweep(n),
                    (None, Some(n)) => return Err(ConfigError::BadCrestCount(n)),
                    _ => return Err(ConfigError::CrestMode),
                };
                check_steepness(wave_height_m, wave_length_m)?;
                let heels_deg = heel_range(&heels)?;
                Command::GzWave {
                    ship,
                    condition,
                    wave_length_m,
                    wave_height_m,
                    crest,
                    heels_deg,
                    smith,
                    json,
                }
            }
            CommandArgs::Roll3dof {
                ship,
                condition,
                speed,
                heading,
                wave_height,
                wave_length,
                periods,
                smith,
                json,
            } => {
                let speeds_kn = range("speed", &speed, 41)?;
                if let Some(v) = speeds_kn
                    .iter()
                    .find(|v| !(0.0..=MAX_SPEED_KN).contains(*v))
                {
                    return Err(ConfigError::BadNumber {
                        flag: "speed",
                        value: *v,
                        extra: " from 0 to 100 kn",
                    });
                }
                if let Some(l) = wave_length {
                    check_steepness(
                        finite("wave-height", wave_height, true)?,
                        finite("wave-length", l, true)?,
                    )?;
                }
                if !(10..=MAX_PERIODS).contains(&periods) {
                    return Err(ConfigError::BadPeriods(periods));
                }
                use intact::dynamics::waves::Heading;
                Command::Roll3dof {
                    ship,
                    condition,
                    speeds_kn,
                    heading: match heading {
                        super::args::HeadingArg::Head => Heading::Head,
                        super::args::HeadingArg::Following => Heading::Following,
                    },
                    wave_height_m: finite("wave-height", wave_height, true)?,
                    wave_length_m: wave_length
                        .map(|l| finite("wave-length", l, true))
                        .transpose()?,
                    periods,
                    smith,
                    json,
                }
            }
            CommandArgs::Paramroll {
                ship,
                condition,
                rules,
                json,
            } => Command::Paramroll {
                ship,
                condition,
                rules: RuleSource::from_arg(
                    rules,
                    BuiltinKind::ParametricRoll,
                    builtin::PARAMETRIC_ROLL,
                )?,
                json,
            },
            CommandArgs::Assess {
                ship,
                rules,
                condition,
                json,
                html,
                outside_range,
                kg_drafts,
            } => Command::Assess {
                ship,
                rules: criteria_rules(rules)?,
                condition,
                json,
                html: html.map(|h| destination("html", h, json)).transpose()?,
                outside_range: policy(outside_range)?,
                kg_drafts_m: kg_drafts
                    .map(|r| kg_draft_range("kg-drafts", &r))
                    .transpose()?,
            },
            CommandArgs::Report {
                ship,
                rules,
                condition,
                out,
                kg_drafts,
                no_kg_limit,
                outside_range,
                pdf,
                csv,
            } => Command::Report {
                pdf,
                csv,
                outside_range: policy(outside_range)?,
                ship,
                rules: criteria_rules(rules)?,
                conditions: condition.filter(|c| c != "all").into_iter().collect(),
                out: Destination::from_arg(out),
                kg_drafts: match (kg_drafts, no_kg_limit) {
                    (_, true) => KgDrafts::Off,
                    (Some(r), false) => KgDrafts::Given(kg_draft_range("kg-drafts", &r)?),
                    (None, false) => KgDrafts::Auto,
                },
            },
            CommandArgs::Compare {
                old,
                new,
                fail_on_margin_drop,
                json,
            } => Command::Compare {
                old,
                new,
                fail_on_margin_drop: fail_on_margin_drop
                    .map(|x| {
                        if x.is_finite() && x >= 0.0 {
                            Ok(x)
                        } else {
                            Err(ConfigError::BadNumber {
                                flag: "fail-on-margin-drop",
                                value: x,
                                extra: " ≥ 0 (a fraction of the required value, e.g. 0.1)",
                            })
                        }
                    })
                    .transpose()?,
                json,
            },
            CommandArgs::KgLimit {
                ship,
                rules,
                drafts,
                trim,
                condition,
                json,
                outside_range,
            } => Command::KgLimit {
                outside_range: policy(outside_range)?,
                ship,
                rules: criteria_rules(rules)?,
                drafts_m: kg_draft_range("drafts", &drafts)?,
                trim_m: finite("trim", trim.unwrap_or(0.0), false)?,
                condition,
                json,
            },
            CommandArgs::WeatherSim {
                ship,
                condition,
                rules,
                json,
                timeseries,
                realisations,
                duration,
                seed,
                outside_range,
            } => {
                let outside_range = policy(outside_range)?;
                if !(1..=MAX_REALISATIONS).contains(&realisations) {
                    return Err(ConfigError::BadRealisations {
                        value: realisations,
                        max: MAX_REALISATIONS,
                    });
                }
                let duration_s = finite("duration", duration, true)?;
                if duration_s > MAX_DURATION_S {
                    return Err(ConfigError::BadNumber {
                        flag: "duration",
                        value: duration_s,
                        extra: " of at most 10800 s (3 h, the longest a sea state is stationary)",
                    });
                }
                Command::WeatherSim {
                    ship,
                    rules: criteria_rules(rules)?,
                    condition,
                    options: WeatherSimOptions {
                        realisations: realisations as usize,
                        duration_s,
                        seed,
                    },
                    timeseries: timeseries
                        .map(|t| destination("timeseries", t, json))
                        .transpose()?,
                    json,
                    outside_range,
                }
            }
            CommandArgs::Damping {
                command:
                    DampingArgs::Fit {
                        decay,
                        time_column,
                        phi_column,
                        unit,
                        scale,
                        from,
                        to,
                        half_period_tolerance,
                        json,
                    },
            } => {
                let unit = match unit.as_str() {
                    "rad" => AngleUnit::Rad,
                    "deg" => AngleUnit::Deg,
                    _ => return Err(ConfigError::BadUnit(unit)),
                };
                if !(scale.is_finite() && (1.0..=MAX_MODEL_SCALE).contains(&scale)) {
                    return Err(ConfigError::BadNumber {
                        flag: "scale",
                        value: scale,
                        extra: " from 1 (full scale) to 1000",
                    });
                }
                for (flag, v) in [("from", from), ("to", to)] {
                    if let Some(v) = v.filter(|v| !v.is_finite()) {
                        return Err(ConfigError::BadNumber {
                            flag,
                            value: v,
                            extra: " of seconds",
                        });
                    }
                }
                if let (Some(from), Some(to)) = (from, to) {
                    if from >= to {
                        return Err(ConfigError::WindowOrder { from, to });
                    }
                }
                if !(half_period_tolerance > 0.0 && half_period_tolerance < 1.0) {
                    return Err(ConfigError::BadNumber {
                        flag: "half-period-tolerance",
                        value: half_period_tolerance,
                        extra: " in (0, 1)",
                    });
                }
                Command::DampingFit {
                    decay,
                    time_column,
                    phi_column,
                    unit,
                    scale,
                    options: DecayOptions {
                        from_s: from,
                        to_s: to,
                        max_half_period_deviation: half_period_tolerance,
                        ..DecayOptions::default()
                    },
                    json,
                }
            }
            CommandArgs::Tanks {
                ship,
                tank,
                soundings,
                trim,
                json,
            } => Command::Tanks {
                ship,
                tank,
                soundings_m: soundings
                    .map(|s| non_negative_range("soundings", &s))
                    .transpose()?,
                trim_m: finite("trim", trim.unwrap_or(0.0), false)?,
                json,
            },
            CommandArgs::Rules { command } => Command::Rules(match command {
                RulesCommandArgs::List { json } => RulesCommand::List { json },
                RulesCommandArgs::Show { name } => RulesCommand::Show(
                    builtin::find(&name).map_err(|e| ConfigError::NoSuchBuiltin(e.to_string()))?,
                ),
            }),
            CommandArgs::Sweep { command } => Command::Sweep(command),
            CommandArgs::Completions { shell } => Command::Completions(shell),
            CommandArgs::Man { command } => Command::Man(command),
            CommandArgs::Schema { command } => Command::Schema(command),
            CommandArgs::Serve {
                addr,
                data,
                token_file,
                protect_reads,
                workers,
                max_upload_mib,
                max_bundle_files,
                max_unpacked_mib,
                queue,
                job_time_limit,
            } => {
                let whole = |flag: &'static str, v: u64, max: u64| {
                    if (1..=max).contains(&v) {
                        Ok(v)
                    } else {
                        Err(ConfigError::OutOfRange {
                            flag,
                            value: v,
                            max,
                        })
                    }
                };
                const MIB: u64 = 1 << 20;
                Command::Serve(Serve(intact::service::ServeConfig {
                    addr,
                    data_dir: data,
                    token_file,
                    protect_reads,
                    workers: whole("workers", workers as u64, 256)? as usize,
                    max_upload_bytes: (whole("max-upload-mib", max_upload_mib, 4096)? * MIB)
                        as usize,
                    limits: intact::service::bundle::BundleLimits {
                        max_entries: whole("max-bundle-files", max_bundle_files as u64, 1_000_000)?
                            as usize,
                        max_unpacked_bytes: whole("max-unpacked-mib", max_unpacked_mib, 65_536)?
                            * MIB,
                    },
                    queue_capacity: whole("queue", queue as u64, 100_000)? as usize,
                    job_time_limit: std::time::Duration::from_secs(whole(
                        "job-time-limit",
                        job_time_limit,
                        7 * 86_400,
                    )?),
                }))
            }
        })
    }
}

/// A number for a message: powers of ten when very large or small, words when not finite.
fn number_text(v: f64) -> String {
    if v.is_nan() {
        "not a number".into()
    } else if v.is_infinite() {
        "an infinite value".into()
    } else if v != 0.0 && !(1e-4..1e9).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Farthest crest position from the AP, m: beyond it the phase k·x is a typing error, and
/// far beyond it floating point no longer resolves where in the wave the hull is.
const MAX_CREST_FROM_AP_M: f64 = 10_000.0;

/// Fastest ship speed accepted, kn.
const MAX_SPEED_KN: f64 = 100.0;

/// A regular wave steeper than H/λ = 1/7 breaks (Michell's limit, H/λ ≈ 0.142).
fn check_steepness(height_m: f64, length_m: f64) -> Result<(), ConfigError> {
    let steepness = height_m / length_m;
    if steepness > 1.0 / 7.0 {
        return Err(ConfigError::TooSteep {
            height_m,
            length_m,
            steepness,
        });
    }
    Ok(())
}

/// The `--outside-range` value, checked.
fn policy(v: Option<String>) -> Result<Option<OutsideRangePolicy>, ConfigError> {
    v.map(|s| OutsideRangePolicy::from_name(s.trim()).ok_or(ConfigError::BadOutsideRange(s)))
        .transpose()
}

fn density_or_default(d: Option<f64>) -> Result<f64, ConfigError> {
    match d {
        None => Ok(DEFAULT_DENSITY),
        Some(v) if v.is_finite() && (0.9..=1.1).contains(&v) => Ok(v),
        Some(v) => Err(ConfigError::BadNumber {
            flag: "density",
            value: v,
            extra: " between 0.9 and 1.1 t/m³",
        }),
    }
}

fn finite(flag: &'static str, v: f64, positive: bool) -> Result<f64, ConfigError> {
    if !v.is_finite() || (positive && v <= 0.0) {
        return Err(ConfigError::BadNumber {
            flag,
            value: v,
            extra: if positive { " above zero" } else { "" },
        });
    }
    Ok(v)
}

fn heel_range(s: &str) -> Result<Vec<f64>, ConfigError> {
    let v = range("heels", s, 3601)?;
    if v.iter().any(|h| h.abs() > 180.0) {
        return Err(ConfigError::HeelOutOfRange {
            value: s.to_string(),
        });
    }
    Ok(v)
}

/// Drafts of a limiting-KG curve: positive, at most [`MAX_KG_DRAFTS`].
fn kg_draft_range(flag: &'static str, s: &str) -> Result<Vec<f64>, ConfigError> {
    let v = positive_range(flag, s)?;
    if v.len() > MAX_KG_DRAFTS {
        return Err(ConfigError::TooManyKgDrafts {
            flag,
            value: s.to_string(),
            max: MAX_KG_DRAFTS,
        });
    }
    Ok(v)
}

fn positive_range(flag: &'static str, s: &str) -> Result<Vec<f64>, ConfigError> {
    let v = range(flag, s, 10_000)?;
    if v.iter().any(|x| *x <= 0.0) {
        return Err(ConfigError::NotPositive {
            flag,
            value: s.to_string(),
        });
    }
    Ok(v)
}

fn non_negative_range(flag: &'static str, s: &str) -> Result<Vec<f64>, ConfigError> {
    let v = range(flag, s, 10_000)?;
    if v.iter().any(|x| *x < 0.0) {
        return Err(ConfigError::Negative {
            flag,
            value: s.to_string(),
        });
    }
    Ok(v)
}

/// Parses `FROM:TO:STEP` (or a single number) into the values FROM, FROM+STEP, …, TO.
pub fn range(flag: &'static str, s: &str, max: usize) -> Result<Vec<f64>, ConfigError> {
    let bad = || ConfigError::BadRange {
        flag,
        value: s.to_string(),
    };
    let parts: Vec<f64> = s
        .split(':')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| bad())?;
    let (a, b, st) = match parts.as_slice() {
        [a] => (*a, *a, 1.0),
        [a, b, st] => (*a, *b, *st),
        _ => return Err(bad()),
    };
    if !(a.is_finite() && b.is_finite() && st.is_finite()) || st <= 0.0 || b < a {
        return Err(bad());
    }
    // Counted in floating point: a tiny STEP gives a count beyond every integer type.
    let steps = ((b - a) / st + 1e-9).floor();
    if steps >= max as f64 {
        return Err(ConfigError::TooMany {
            flag,
            value: s.to_string(),
            count: count_text(steps + 1.0),
            max,
        });
    }
    let n = steps as usize + 1;
    let mut v: Vec<f64> = (0..n).map(|i| a + st * i as f64).collect();
    if (b - v[n - 1]).abs() > 1e-9 * st.max(1.0) {
        v.push(b);
    } else {
        v[n - 1] = b;
    }
    if v.len() > max {
        return Err(ConfigError::TooMany {
            flag,
            value: s.to_string(),
            count: v.len().to_string(),
            max,
        });
    }
    if v.windows(2).any(|w| w[1] <= w[0]) {
        return Err(ConfigError::StepBelowResolution {
            flag,
            value: s.to_string(),
        });
    }
    Ok(v)
}

/// A count for a message: whole below 10¹⁵, else in powers of ten (never "inf").
fn count_text(n: f64) -> String {
    if n < 1e15 {
        format!("{n:.0}")
    } else if n.is_finite() {
        format!("{n:.1e}")
    } else {
        "more than 10^308".into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_include_both_ends() {
        assert_eq!(
            range("heels", "0:90:30", 100).unwrap(),
            vec![0.0, 30.0, 60.0, 90.0]
        );
        assert_eq!(
            range("heels", "0:10:4", 100).unwrap(),
            vec![0.0, 4.0, 8.0, 10.0]
        );
        assert_eq!(range("heels", "-5:5:5", 100).unwrap(), vec![-5.0, 0.0, 5.0]);
        assert_eq!(range("heels", "7", 100).unwrap(), vec![7.0]);
    }

    #[test]
    fn bad_ranges_are_refused() {
        for s in ["", "1:2", "a:b:c", "0:10:0", "10:0:1", "0:1:-1", "0:inf:1"] {
            assert!(range("heels", s, 100).is_err(), "{s:?}");
        }
        assert!(matches!(
            range("heels", "0:1000:0.001", 100),
            Err(ConfigError::TooMany { .. })
        ));
    }

    #[test]
    fn steps_too_small_to_count_are_refused_without_overflow() {
        for s in [
            "0:90:1e-20",
            "0:1e308:1e-308",
            "-1e308:1e308:1e-300",
            "0:90:5e-324",
        ] {
            match range("heels", s, 3601) {
                Err(ConfigError::TooMany { count, .. }) => {
                    assert!(!count.contains("inf") && !count.contains("NaN"), "{count}")
                }
                other => panic!("{s}: {other:?}"),
            }
        }
        // exactly the limit is accepted, one more is not (TO is always included)
        assert_eq!(range("heels", "0:100:1", 101).unwrap().len(), 101);
        assert!(range("heels", "0:100.5:1", 101).is_err());
        assert!(matches!(
            range("heels", "1e16:1e16:1", 10),
            Ok(v) if v == vec![1e16]
        ));
        assert!(matches!(
            range("heels", "1e16:1.0000000000000004e16:1", 10),
            Err(ConfigError::StepBelowResolution { .. })
        ));
    }

    #[test]
    fn rule_sources_are_built_in_by_name_and_files_otherwise() {
        use std::path::Path;
        let crit = |v: Option<&str>| criteria_rules(v.map(PathBuf::from));
        assert!(matches!(crit(None), Ok(RuleSource::Builtin(b)) if b.name == "default"));
        assert!(matches!(
            crit(Some("builtin:is2008-passenger")),
            Ok(RuleSource::Builtin(b)) if b.name == "is2008-passenger"
        ));
        assert_eq!(
            crit(Some("my/builtin:x.toml")).unwrap(),
            RuleSource::File(PathBuf::from("my/builtin:x.toml"))
        );
        assert_eq!(
            crit(Some("rules/default.toml")).unwrap(),
            RuleSource::File(Path::new("rules/default.toml").into())
        );
        for bad in ["builtin:nope", "builtin:sgisc-parametric-roll"] {
            assert!(
                matches!(crit(Some(bad)), Err(ConfigError::BadBuiltin { .. })),
                "{bad}"
            );
        }
        let pr = |v: &str| {
            RuleSource::from_arg(
                Some(v.into()),
                BuiltinKind::ParametricRoll,
                builtin::PARAMETRIC_ROLL,
            )
        };
        assert!(pr("builtin:sgisc-parametric-roll").is_ok());
        assert!(pr("builtin:default").is_err());
    }

    #[test]
    fn a_dash_is_standard_output_and_cannot_share_it_with_json() {
        assert!(destination("html", "-".into(), false).unwrap().is_stdout());
        assert_eq!(
            destination("html", "r.html".into(), true).unwrap(),
            Destination::File("r.html".into())
        );
        assert_eq!(
            destination("timeseries", "-".into(), true),
            Err(ConfigError::TwoOnStdout { flag: "timeseries" })
        );
    }

    #[test]
    fn heels_positive_ranges_and_wave_steepness() {
        assert!(matches!(
            heel_range("0:200:1"),
            Err(ConfigError::HeelOutOfRange { .. })
        ));
        assert!(matches!(
            positive_range("drafts", "-1:5:1"),
            Err(ConfigError::NotPositive { .. })
        ));
        // H/λ = 1/7 is the limit itself; above it the wave breaks
        assert!(check_steepness(10.0, 70.0).is_ok());
        assert!(matches!(
            check_steepness(10.0, 69.9),
            Err(ConfigError::TooSteep { .. })
        ));
    }
}
