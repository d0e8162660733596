//! A rule set file (TOML): its name, the instrument and paragraphs it implements, optional
//! `include = [...]` of other rule files (paths relative to the including file), and
//! `[[criterion]]` tables `{ id, title, kind, reference, <the kind's keys> }`; an include
//! `builtin:NAME` is a rule file compiled in (`builtin.rs`). Unknown keys or
//! kinds, missing or ill-typed values are refused with the file and line; a rule set is
//! either read whole or not at all. Every file is read once: a file reached again through
//! another include (two rule sets that both include the general criteria) adds nothing the
//! second time; a file that includes itself, directly or not, is an error, and so is a chain
//! of includes deeper than [`MAX_INCLUDE_DEPTH`].
//!
//! ```toml
//! name = "My class rules"
//! instrument = "Class rules Pt 3 Ch 4"
//! paragraphs = ["3.4.1"]
//! include = ["is2008-general.toml"]      # optional
//!
//! [[criterion]]
//! id = "CLASS-3.4.1"
//! title = "Area 0° to 40° or φf"
//! kind = "area"
//! reference = "Class rules Pt 3 Ch 4 3.4.1"
//! from_deg = 0
//! to_deg = "min(40, flooding)"
//! min_mrad = 0.1
//! ```
//!
//! Angles (`*_deg`) are numbers of degrees or expressions (see `angle.rs`). Keys per kind:
//! * `area`: `from_deg`, `to_deg`, and `min_mrad` or (`min_mrad_table` rows
//!   `[[angle, m·rad], ...]` read at `min_mrad_against_deg`);
//! * `gz_at_or_beyond`: `from_deg`, optional `to_deg` (default: end of the curve), `min_m`;
//! * `angle_of_max_gz`: `min_deg`; `initial_gm`: `min_m`; `max_steady_heel`: `max_deg`;
//! * `heel_under_moment`: `moment` = `passenger_crowding` | `turning` (with
//!   `turning_coefficient`, `turning_moment_unit` = `kN*m` | `t*m`) | `constant` (with
//!   `moment_tm`), `lever_variation` = `constant` | `cos`, `max_heel_deg`;
//! * `weather`: see `weather.rs` (`KEYS`) and `rules/is2008-weather.toml`; optional
//!   `outside_range` = `fail` (default) | `tables` | `simulated` (see `outside_range.rs`).

use super::error::RuleError;
use super::kinds::{CriterionKind, KINDS};
use super::source::{read_source, Params, RawTable, Source};
use crate::snippet::bounded_message;
use serde::Deserialize;
use std::collections::HashSet;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// Where a criterion is written.
#[derive(Debug, Clone, PartialEq)]
pub struct SourceLocation {
    pub file: PathBuf,
    pub line: usize,
}

/// One criterion of a rule set.
#[derive(Debug, Clone, PartialEq)]
pub struct Criterion {
    /// e.g. `IS2008-A2.2.1-a`.
    pub id: String,
    pub title: String,
    /// Paragraph implemented, e.g. `IS Code 2008 Part A 2.2.1.1`.
    pub reference: String,
    pub kind: CriterionKind,
    pub location: SourceLocation,
}

/// A rule set read from one file and the files it includes.
#[derive(Debug, Clone, PartialEq)]
pub struct RuleSet {
    pub name: String,
    pub instrument: String,
    /// Paragraphs of this file followed by those of included files (no repeats).
    pub paragraphs: Vec<String>,
    /// Criteria of included files first (in `include` order), then this file's.
    pub criteria: Vec<Criterion>,
    /// Every file read, the top file first (for hashing into reports).
    pub source_files: Vec<PathBuf>,
}

impl RuleSet {
    /// The criterion with this id.
    pub fn criterion(&self, id: &str) -> Option<&Criterion> {
        self.criteria.iter().find(|c| c.id == id)
    }

    /// Sets the outside-range policy of every weather criterion (a command option).
    pub fn set_outside_range(&mut self, policy: super::OutsideRangePolicy) {
        for c in &mut self.criteria {
            if let CriterionKind::Weather(w) = &mut c.kind {
                w.outside_range = super::OutsideRange {
                    policy,
                    set_by: super::PolicySource::CommandLine,
                };
            }
        }
    }

    /// The outside-range policy of the first weather criterion (`None`: no weather criterion).
    pub fn outside_range(&self) -> Option<super::OutsideRange> {
        self.weather_rule().map(|w| w.outside_range)
    }

    /// True when some weather criterion needs the simulated roll-back angle for `input`.
    pub fn needs_simulated_rollback(&self, input: &super::AssessmentInput) -> bool {
        self.criteria.iter().any(|c| match &c.kind {
            CriterionKind::Weather(w) => w.needs_simulated_rollback(input),
            _ => false,
        })
    }

    /// The first weather criterion's numbers (for the dynamics stage), if the set has one.
    pub fn weather_rule(&self) -> Option<&super::weather::WeatherRule> {
        self.criteria.iter().find_map(|c| match &c.kind {
            CriterionKind::Weather(w) => Some(w.as_ref()),
            _ => None,
        })
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    name: String,
    instrument: String,
    #[serde(default)]
    paragraphs: Vec<String>,
    #[serde(default)]
    include: Vec<Spanned<String>>,
    #[serde(default)]
    criterion: Vec<Spanned<RawTable>>,
}

/// Deepest chain of included files below the top file.
pub const MAX_INCLUDE_DEPTH: usize = 16;

/// Reads an included file's text (the file system, or a stand-in for tests and fuzzing).
pub type IncludeLoader<'a> = &'a dyn Fn(&Path) -> std::io::Result<String>;

/// The state of one load: which files are being read, which are read whole.
struct Reading<'a> {
    /// Canonical paths of the files being read, the top file first.
    stack: Vec<PathBuf>,
    /// Canonical paths of the files read whole.
    done: HashSet<PathBuf>,
    load: IncludeLoader<'a>,
}

fn from_disk(path: &Path) -> std::io::Result<String> {
    if super::builtin::is_builtin_path(path) {
        return super::builtin::load_included(path);
    }
    read_source(path).map(|s| s.text).map_err(|e| match e {
        RuleError::Io { source, .. } => source,
        other => std::io::Error::other(other.to_string()),
    })
}

/// Reads a rule set file and everything it includes.
pub fn load_rule_set(path: &Path) -> Result<RuleSet, RuleError> {
    let src = read_source(path)?;
    read_set(src, &from_disk)
}

/// Parses rule-set text; `path_for_errors` names it in errors and anchors relative includes,
/// which are read from disk.
pub fn parse_rule_set_str(text: &str, path_for_errors: &Path) -> Result<RuleSet, RuleError> {
    parse_rule_set_with(text, path_for_errors, &from_disk)
}

/// As [`parse_rule_set_str`], included files read by `load` (given the included path joined
/// to the including file's folder).
pub fn parse_rule_set_with(
    text: &str,
    path_for_errors: &Path,
    load: IncludeLoader,
) -> Result<RuleSet, RuleError> {
    let src = Source {
        path: path_for_errors.to_path_buf(),
        text: text.to_string(),
    };
    read_set(src, load)
}

fn read_set(src: Source, load: IncludeLoader) -> Result<RuleSet, RuleError> {
    let path = src.path.clone();
    let mut reading = Reading {
        stack: Vec::new(),
        done: HashSet::new(),
        load,
    };
    let set = read(src, &mut reading)?;
    check_not_empty(set, &path)
}

fn check_not_empty(set: RuleSet, path: &Path) -> Result<RuleSet, RuleError> {
    if set.criteria.is_empty() {
        return Err(RuleError::NoCriteria {
            path: path.to_path_buf(),
        });
    }
    Ok(set)
}

/// The file's identity for the include checks; a built-in name is its own.
fn canonical(path: &Path) -> PathBuf {
    if super::builtin::is_builtin_path(path) {
        return path.to_path_buf();
    }
    std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
}

fn read(src: Source, reading: &mut Reading<'_>) -> Result<RuleSet, RuleError> {
    let raw: RawFile = toml::from_str(&src.text).map_err(|e| {
        let (line, column) = e.span().map(|s| src.line_col(s.start)).unwrap_or((1, 1));
        RuleError::Syntax {
            path: src.path.clone(),
            line,
            column,
            message: bounded_message(e.message()),
        }
    })?;
    let me = canonical(&src.path);
    reading.stack.push(me.clone());
    let mut set = RuleSet {
        name: raw.name,
        instrument: raw.instrument,
        paragraphs: raw.paragraphs,
        criteria: Vec::new(),
        source_files: vec![src.path.clone()],
    };
    let base = src.path.parent().unwrap_or(Path::new("")).to_path_buf();
    let mut listed: HashSet<PathBuf> = HashSet::new();
    for inc in &raw.include {
        let line = src.line(inc.span().start);
        // `builtin:NAME` is a built-in file; a built-in file's includes are built-in too.
        let inc_path = if super::builtin::is_builtin_path(Path::new(inc.get_ref())) {
            PathBuf::from(inc.get_ref())
        } else if super::builtin::is_builtin_path(&src.path) {
            super::builtin::include_path(inc.get_ref())
        } else {
            base.join(inc.get_ref())
        };
        let inc_canonical = canonical(&inc_path);
        if !listed.insert(inc_canonical.clone()) {
            return Err(RuleError::IncludedTwice {
                path: src.path.clone(),
                line,
                included: inc_path,
            });
        }
        if reading.stack.contains(&inc_canonical) {
            return Err(RuleError::IncludeCycle {
                path: src.path.clone(),
                line,
                included: inc_path,
            });
        }
        if reading.done.contains(&inc_canonical) {
            continue;
        }
        if reading.stack.len() > MAX_INCLUDE_DEPTH {
            return Err(RuleError::IncludeTooDeep {
                path: src.path.clone(),
                line,
                included: inc_path,
                depth: reading.stack.len(),
                max: MAX_INCLUDE_DEPTH,
            });
        }
        let text = (reading.load)(&inc_path).map_err(|source| RuleError::BadValue {
            path: src.path.clone(),
            line,
            key: "include".into(),
            context: "rule set".into(),
            message: format!("cannot read `{}`: {source}", inc_path.display()),
        })?;
        let inc_src = Source {
            path: inc_path.clone(),
            text,
        };
        let sub = read(inc_src, reading)?;
        for p in sub.paragraphs {
            if !set.paragraphs.contains(&p) {
                set.paragraphs.push(p);
            }
        }
        for c in sub.criteria {
            push_unique(&mut set.criteria, c)?;
        }
        set.source_files.extend(sub.source_files);
    }
    for table in &raw.criterion {
        push_unique(&mut set.criteria, criterion(&src, table)?)?;
    }
    reading.stack.pop();
    reading.done.insert(me);
    Ok(set)
}

fn push_unique(list: &mut Vec<Criterion>, c: Criterion) -> Result<(), RuleError> {
    if let Some(first) = list.iter().find(|x| x.id == c.id) {
        return Err(RuleError::DuplicateId {
            path: c.location.file.clone(),
            line: c.location.line,
            id: c.id,
            first_path: first.location.file.clone(),
            first_line: first.location.line,
        });
    }
    list.push(c);
    Ok(())
}

fn criterion(src: &Source, table: &Spanned<RawTable>) -> Result<Criterion, RuleError> {
    let line = src.line(table.span().start);
    let mut p = Params {
        src,
        table: table.get_ref(),
        line,
        context: format!("criterion at line {line}"),
    };
    let id = p.string("id")?;
    p.context = format!("criterion `{id}`");
    let kind_name = p.string("kind")?;
    p.context = format!("criterion `{id}` (kind `{kind_name}`)");
    let kind = CriterionKind::parse(&kind_name, &p)?.ok_or_else(|| RuleError::UnknownKind {
        path: src.path.clone(),
        line: p.line_of("kind"),
        kind: kind_name.clone(),
        known: KINDS.to_vec(),
    })?;
    Ok(Criterion {
        title: p.string("title")?,
        reference: p.string("reference")?,
        id,
        kind,
        location: SourceLocation {
            file: src.path.clone(),
            line,
        },
    })
}

#[cfg(test)]
#[path = "ruleset_tests.rs"]
mod tests;
