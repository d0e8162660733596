//! Checked configuration: every command-line value is validated here, once.

use super::args::{CommandArgs, DampingArgs};
use crate::assessment::weather_sim::WeatherSimOptions;
use crate::dynamics::decay::AngleUnit;
use crate::rules::OutsideRangePolicy;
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
        count: usize,
        max: usize,
    },
    #[error("--{flag} must be a finite number{extra} (got {value})")]
    BadNumber {
        flag: &'static str,
        value: f64,
        extra: &'static str,
    },
    #[error("give one of --condition NAME, --draft T or --drafts FROM:TO:STEP")]
    HydrostaticsMode,
    #[error("--realisations must be a whole number from 1 to {max} (got {value})")]
    BadRealisations { value: i64, max: i64 },
    #[error("--unit {0:?}: expected rad or deg")]
    BadUnit(String),
    #[error("--crests {0}: expected 1 to 360 crest positions per wave length")]
    BadCrestCount(usize),
    #[error("give exactly one of --crest X or --crests N")]
    CrestMode,
    #[error("--periods {0}: expected 10 to 100000 encounter periods")]
    BadPeriods(usize),
    #[error("--outside-range {0:?}: expected one of fail, tables, simulated")]
    BadOutsideRange(String),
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
        heading: crate::paramroll::level2::Heading,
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
        /// `None`: the built-in rule file.
        rules: Option<PathBuf>,
        json: bool,
    },
    Assess {
        ship: PathBuf,
        rules: PathBuf,
        condition: Option<String>,
        json: bool,
        html: Option<PathBuf>,
        /// `None`: the rule file's.
        outside_range: Option<OutsideRangePolicy>,
    },
    Report {
        ship: PathBuf,
        rules: PathBuf,
        /// Empty: all conditions.
        conditions: Vec<String>,
        out: PathBuf,
        kg_drafts: KgDrafts,
        outside_range: Option<OutsideRangePolicy>,
    },
    Compare {
        old: PathBuf,
        new: PathBuf,
    },
    KgLimit {
        ship: PathBuf,
        rules: PathBuf,
        drafts_m: Vec<f64>,
        trim_m: f64,
        condition: Option<String>,
        json: bool,
        outside_range: Option<OutsideRangePolicy>,
    },
    WeatherSim {
        ship: PathBuf,
        rules: PathBuf,
        condition: String,
        options: WeatherSimOptions,
        timeseries: Option<PathBuf>,
        json: bool,
        outside_range: Option<OutsideRangePolicy>,
    },
    DampingFit {
        decay: PathBuf,
        time_column: String,
        phi_column: String,
        unit: AngleUnit,
        scale: f64,
        json: bool,
    },
}

/// Most irregular realisations accepted, and the longest realisation (s, one day).
const MAX_REALISATIONS: i64 = 10_000;
const MAX_DURATION_S: f64 = 86_400.0;
/// Drafts of the report's limiting-KG curve.
#[derive(Debug, Clone, PartialEq)]
pub enum KgDrafts {
    /// 0.6·d to min(1.1·d, D − 0.5) of the first reported condition.
    Auto,
    Given(Vec<f64>),
    Off,
}

/// The rule set used when none is named: the combined IS Code 2008 set shipped in `rules/`.
pub fn default_rules_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("rules/default.toml")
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
            CommandArgs::CheckHull { ship, json } => Command::CheckHull { ship, json },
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
                    (Some(x), None) => CrestChoice::At(finite("crest", x, false)?),
                    (None, Some(n)) if (1..=360).contains(&n) => CrestChoice::Sweep(n),
                    (None, Some(n)) => return Err(ConfigError::BadCrestCount(n)),
                    _ => return Err(ConfigError::CrestMode),
                };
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
                if let Some(v) = speeds_kn.iter().find(|v| **v < 0.0) {
                    return Err(ConfigError::BadNumber {
                        flag: "speed",
                        value: *v,
                        extra: " ≥ 0",
                    });
                }
                if !(10..=100_000).contains(&periods) {
                    return Err(ConfigError::BadPeriods(periods));
                }
                use crate::paramroll::level2::Heading;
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
                rules,
                json,
            },
            CommandArgs::Assess {
                ship,
                rules,
                condition,
                json,
                html,
                outside_range,
            } => Command::Assess {
                ship,
                rules: rules.unwrap_or_else(default_rules_path),
                condition,
                json,
                html,
                outside_range: policy(outside_range)?,
            },
            CommandArgs::Report {
                ship,
                rules,
                condition,
                out,
                kg_drafts,
                no_kg_limit,
                outside_range,
            } => Command::Report {
                outside_range: policy(outside_range)?,
                ship,
                rules: rules.unwrap_or_else(default_rules_path),
                conditions: condition.filter(|c| c != "all").into_iter().collect(),
                out,
                kg_drafts: match (kg_drafts, no_kg_limit) {
                    (_, true) => KgDrafts::Off,
                    (Some(r), false) => KgDrafts::Given(positive_range("kg-drafts", &r)?),
                    (None, false) => KgDrafts::Auto,
                },
            },
            CommandArgs::Compare { old, new } => Command::Compare { old, new },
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
                rules: rules.unwrap_or_else(default_rules_path),
                drafts_m: positive_range("drafts", &drafts)?,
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
                        extra: " of at most 86400 s",
                    });
                }
                Command::WeatherSim {
                    ship,
                    rules: rules.unwrap_or_else(default_rules_path),
                    condition,
                    options: WeatherSimOptions {
                        realisations: realisations as usize,
                        duration_s,
                        seed,
                    },
                    timeseries,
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
                        json,
                    },
            } => {
                let unit = match unit.as_str() {
                    "rad" => AngleUnit::Rad,
                    "deg" => AngleUnit::Deg,
                    _ => return Err(ConfigError::BadUnit(unit)),
                };
                if !(scale.is_finite() && scale >= 1.0) {
                    return Err(ConfigError::BadNumber {
                        flag: "scale",
                        value: scale,
                        extra: " of at least 1 (1 = full scale)",
                    });
                }
                Command::DampingFit {
                    decay,
                    time_column,
                    phi_column,
                    unit,
                    scale,
                    json,
                }
            }
        })
    }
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
        return Err(ConfigError::BadRange {
            flag: "heels",
            value: s.to_string(),
        });
    }
    Ok(v)
}

fn positive_range(flag: &'static str, s: &str) -> Result<Vec<f64>, ConfigError> {
    let v = range(flag, s, 10_000)?;
    if v.iter().any(|x| *x <= 0.0) {
        return Err(ConfigError::BadRange {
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
    let n = ((b - a) / st + 1e-9).floor() as usize + 1;
    if n > max {
        return Err(ConfigError::TooMany {
            flag,
            value: s.to_string(),
            count: n,
            max,
        });
    }
    let mut v: Vec<f64> = (0..n).map(|i| a + st * i as f64).collect();
    if (b - v[n - 1]).abs() > 1e-9 * st.max(1.0) {
        v.push(b);
    } else {
        v[n - 1] = b;
    }
    Ok(v)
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
}
