//! The sweep file (`SWEEP.toml`): the ships, the command run for every case, the axes crossed
//! and the command's fixed options. Unknown keys, empty axes, repeated axis values and keys
//! the command does not take are refused with the file, the line and the key.

use super::error::SweepError;
use crate::read_limit::{read_text, MAX_TOML_BYTES};
use crate::ship::span::line_col;
use serde::Deserialize;
use std::ops::Range;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// The command of every case of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepCommand {
    Assess,
    Gz,
    KgLimit,
    WeatherSim,
    Paramroll,
}

impl SweepCommand {
    /// The command's name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            SweepCommand::Assess => "assess",
            SweepCommand::Gz => "gz",
            SweepCommand::KgLimit => "kg-limit",
            SweepCommand::WeatherSim => "weather-sim",
            SweepCommand::Paramroll => "paramroll",
        }
    }

    /// Every command a sweep runs today.
    pub const ALL: [SweepCommand; 5] = [
        SweepCommand::Assess,
        SweepCommand::Gz,
        SweepCommand::KgLimit,
        SweepCommand::WeatherSim,
        SweepCommand::Paramroll,
    ];

    fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }

    /// The optional keys this command takes (`command` and the ships are always there).
    fn keys(self) -> &'static [&'static str] {
        match self {
            SweepCommand::Assess => &["conditions", "rules", "outside_range"],
            SweepCommand::Gz => &["conditions", "heels", "fixed_trim"],
            SweepCommand::KgLimit => &[
                "conditions",
                "rules",
                "drafts_m",
                "trims_m",
                "outside_range",
            ],
            SweepCommand::WeatherSim => &[
                "conditions",
                "rules",
                "seeds",
                "realisations",
                "duration_s",
                "outside_range",
            ],
            SweepCommand::Paramroll => &["conditions", "rules"],
        }
    }
}

/// The sweep file as written (every key optional here; checked in [`read_sweep`]).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSweep {
    command: Option<Spanned<String>>,
    ships: Option<Spanned<Vec<String>>>,
    revisions: Option<Spanned<String>>,
    conditions: Option<Spanned<Vec<String>>>,
    rules: Option<Spanned<Vec<String>>>,
    drafts_m: Option<Spanned<Vec<f64>>>,
    trims_m: Option<Spanned<Vec<f64>>>,
    seeds: Option<Spanned<Vec<u64>>>,
    heels: Option<Spanned<String>>,
    fixed_trim: Option<Spanned<bool>>,
    realisations: Option<Spanned<u64>>,
    duration_s: Option<Spanned<f64>>,
    outside_range: Option<Spanned<String>>,
}

/// A checked sweep file. Paths are resolved against the sweep file's folder; `ship_labels`
/// are the ships as the sweep file names them (relative to its folder), part of each case's id.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepFile {
    pub path: PathBuf,
    pub command: SweepCommand,
    /// (label, resolved path) of every ship, in the file's order (a revisions folder: by name).
    pub ships: Vec<(String, PathBuf)>,
    /// `None`: every condition of each ship (for `kg-limit`: the command's own choice).
    pub conditions: Option<Vec<String>>,
    /// Each `builtin:NAME` as written, each file resolved against the sweep file's folder;
    /// `None`: the command's default rule set.
    pub rules: Option<Vec<RulesChoice>>,
    pub drafts_m: Option<Vec<f64>>,
    pub trims_m: Option<Vec<f64>>,
    pub seeds: Option<Vec<u64>>,
    pub heels: Option<String>,
    pub fixed_trim: bool,
    pub realisations: Option<u64>,
    pub duration_s: Option<f64>,
    pub outside_range: Option<String>,
    /// 1-based line of every key given, to name it in a later error.
    pub lines: Vec<(&'static str, usize)>,
}

/// A rule set of the `rules` axis.
#[derive(Debug, Clone, PartialEq)]
pub struct RulesChoice {
    /// As written in the sweep file.
    pub label: String,
    /// `builtin:NAME`, or the file resolved against the sweep file's folder.
    pub arg: String,
    pub is_builtin: bool,
}

impl SweepFile {
    /// The line of `key` in the sweep file, if it was given.
    pub fn line_of(&self, key: &str) -> Option<usize> {
        self.lines.iter().find(|(k, _)| *k == key).map(|(_, l)| *l)
    }

    /// An error at `key` (its line, else line 1).
    pub fn error_at(&self, key: &str, message: impl Into<String>) -> SweepError {
        SweepError::File {
            path: self.path.clone(),
            line: self.line_of(key).unwrap_or(1),
            key: key.to_string(),
            message: message.into(),
        }
    }
}

/// Reads and checks the sweep file at `path`.
pub fn read_sweep(path: &Path) -> Result<SweepFile, SweepError> {
    let text = read_text(path, MAX_TOML_BYTES).map_err(|source| SweepError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_sweep(path, &text)
}

/// Checks the text of a sweep file read from `path` (paths resolve against its folder).
pub fn parse_sweep(path: &Path, text: &str) -> Result<SweepFile, SweepError> {
    let raw: RawSweep = toml::from_str(text).map_err(|e| SweepError::Toml {
        path: path.to_path_buf(),
        line: e.span().map_or(1, |s| line_col(text, s.start).line),
        message: e.message().trim().to_string(),
    })?;
    let at = |span: Range<usize>| line_col(text, span.start).line;
    let err = |span: Range<usize>, key: &str, message: String| SweepError::File {
        path: path.to_path_buf(),
        line: at(span),
        key: key.to_string(),
        message,
    };
    let folder = path.parent().unwrap_or(Path::new(""));
    let mut lines: Vec<(&'static str, usize)> = Vec::new();

    let Some(cmd) = raw.command else {
        return Err(SweepError::File {
            path: path.to_path_buf(),
            line: 1,
            key: "command".into(),
            message: format!("missing: the command of every case, one of {}", names()),
        });
    };
    lines.push(("command", at(cmd.span())));
    let command = match SweepCommand::from_name(cmd.get_ref()) {
        Some(c) => c,
        None if matches!(cmd.get_ref().as_str(), "sgisc" | "dsa") => {
            return Err(err(
                cmd.span(),
                "command",
                format!(
                    "`{}` is not yet available in sweeps (the command does not exist yet); available: {}",
                    cmd.get_ref(),
                    names()
                ),
            ))
        }
        None => {
            return Err(err(
                cmd.span(),
                "command",
                format!("unknown command {:?}; one of {}", cmd.get_ref(), names()),
            ))
        }
    };

    // Keys the command does not take are refused, not ignored.
    let given: [(&'static str, Option<Range<usize>>); 11] = [
        ("conditions", raw.conditions.as_ref().map(|s| s.span())),
        ("rules", raw.rules.as_ref().map(|s| s.span())),
        ("drafts_m", raw.drafts_m.as_ref().map(|s| s.span())),
        ("trims_m", raw.trims_m.as_ref().map(|s| s.span())),
        ("seeds", raw.seeds.as_ref().map(|s| s.span())),
        ("heels", raw.heels.as_ref().map(|s| s.span())),
        ("fixed_trim", raw.fixed_trim.as_ref().map(|s| s.span())),
        ("realisations", raw.realisations.as_ref().map(|s| s.span())),
        ("duration_s", raw.duration_s.as_ref().map(|s| s.span())),
        (
            "outside_range",
            raw.outside_range.as_ref().map(|s| s.span()),
        ),
        ("revisions", raw.revisions.as_ref().map(|s| s.span())),
    ];
    for (key, span) in given.iter().cloned() {
        let Some(span) = span else { continue };
        lines.push((key, at(span.clone())));
        if key != "revisions" && !command.keys().contains(&key) {
            return Err(err(
                span,
                key,
                format!(
                    "`{}` does not take this key; it takes: {}",
                    command.name(),
                    command.keys().join(", ")
                ),
            ));
        }
    }

    let ships = match (raw.ships, raw.revisions) {
        (Some(_), Some(r)) => {
            return Err(err(
                r.span(),
                "revisions",
                "give either `ships` or `revisions`, not both".into(),
            ))
        }
        (None, None) => {
            return Err(SweepError::File {
                path: path.to_path_buf(),
                line: 1,
                key: "ships".into(),
                message: "missing: `ships = [\"ship.toml\", …]` or `revisions = \"FOLDER\"`".into(),
            })
        }
        (Some(s), None) => {
            lines.push(("ships", at(s.span())));
            let list = nonempty_unique(s.get_ref(), |a, b| a == b)
                .map_err(|m| err(s.span(), "ships", m))?;
            list.iter()
                .map(|l| (l.clone(), folder.join(l)))
                .collect::<Vec<_>>()
        }
        (None, Some(r)) => {
            let found =
                revisions(&folder.join(r.get_ref())).map_err(|m| err(r.span(), "revisions", m))?;
            found
                .into_iter()
                .map(|sub| {
                    let label = Path::new(r.get_ref()).join(&sub).join("ship.toml");
                    (label.display().to_string(), folder.join(&label))
                })
                .collect()
        }
    };

    macro_rules! axis {
        ($field:expr, $key:literal, $eq:expr) => {
            match $field {
                None => None,
                Some(s) => {
                    Some(nonempty_unique(s.get_ref(), $eq).map_err(|m| err(s.span(), $key, m))?)
                }
            }
        };
    }
    let conditions = axis!(&raw.conditions, "conditions", |a: &String, b: &String| a
        == b);
    let rules = axis!(&raw.rules, "rules", |a: &String, b: &String| a == b).map(|v| {
        v.into_iter()
            .map(|label| {
                let is_builtin = label.starts_with("builtin:");
                let arg = if is_builtin {
                    label.clone()
                } else {
                    folder.join(&label).display().to_string()
                };
                RulesChoice {
                    label,
                    arg,
                    is_builtin,
                }
            })
            .collect()
    });
    let drafts_m = axis!(&raw.drafts_m, "drafts_m", |a: &f64, b: &f64| a == b);
    if let (Some(d), Some(s)) = (&drafts_m, &raw.drafts_m) {
        if let Some(bad) = d.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
            return Err(err(
                s.span(),
                "drafts_m",
                format!("{bad}: a draft is a finite number above 0 m"),
            ));
        }
    }
    let trims_m = axis!(&raw.trims_m, "trims_m", |a: &f64, b: &f64| a == b);
    if let (Some(t), Some(s)) = (&trims_m, &raw.trims_m) {
        if let Some(bad) = t.iter().find(|x| !x.is_finite()) {
            return Err(err(
                s.span(),
                "trims_m",
                format!("{bad}: a trim is a finite number of metres"),
            ));
        }
    }
    let seeds = axis!(&raw.seeds, "seeds", |a: &u64, b: &u64| a == b);
    if command == SweepCommand::KgLimit && drafts_m.is_none() {
        return Err(SweepError::File {
            path: path.to_path_buf(),
            line: lines[0].1,
            key: "drafts_m".into(),
            message: "missing: `kg-limit` needs the drafts, e.g. `drafts_m = [4.0, 5.0, 6.0]`"
                .into(),
        });
    }
    if let Some(r) = &raw.realisations {
        if *r.get_ref() == 0 {
            return Err(err(
                r.span(),
                "realisations",
                "at least 1 realisation".into(),
            ));
        }
    }
    if let Some(d) = &raw.duration_s {
        if !(d.get_ref().is_finite() && *d.get_ref() > 0.0) {
            return Err(err(
                d.span(),
                "duration_s",
                format!("{}: a duration is a finite number above 0 s", d.get_ref()),
            ));
        }
    }
    Ok(SweepFile {
        path: path.to_path_buf(),
        command,
        ships,
        conditions,
        rules,
        drafts_m,
        trims_m,
        seeds,
        heels: raw.heels.map(Spanned::into_inner),
        fixed_trim: raw.fixed_trim.is_some_and(|f| f.into_inner()),
        realisations: raw.realisations.map(Spanned::into_inner),
        duration_s: raw.duration_s.map(Spanned::into_inner),
        outside_range: raw.outside_range.map(Spanned::into_inner),
        lines,
    })
}

fn names() -> String {
    SweepCommand::ALL.map(SweepCommand::name).join(", ")
}

/// The axis values, refused when empty or when a value repeats (it would repeat cases).
fn nonempty_unique<T: Clone + std::fmt::Debug>(
    values: &[T],
    eq: impl Fn(&T, &T) -> bool,
) -> Result<Vec<T>, String> {
    if values.is_empty() {
        return Err(
            "empty: an axis needs at least one value (leave the key out for the default)".into(),
        );
    }
    for (i, a) in values.iter().enumerate() {
        if values[..i].iter().any(|b| eq(a, b)) {
            return Err(format!("{a:?} is given twice (it would repeat cases)"));
        }
    }
    Ok(values.to_vec())
}

/// The sub-folders of `folder` holding a `ship.toml`, by name (byte order).
fn revisions(folder: &Path) -> Result<Vec<String>, String> {
    let entries = std::fs::read_dir(folder)
        .map_err(|e| format!("cannot read the folder {}: {e}", folder.display()))?;
    let mut found = Vec::new();
    for e in entries {
        let e = e.map_err(|e| format!("cannot read the folder {}: {e}", folder.display()))?;
        if e.path().join("ship.toml").is_file() {
            found.push(e.file_name().to_string_lossy().into_owned());
        }
    }
    found.sort();
    if found.is_empty() {
        return Err(format!(
            "no revision in {}: expected sub-folders each holding a ship.toml",
            folder.display()
        ));
    }
    Ok(found)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<SweepFile, SweepError> {
        parse_sweep(Path::new("d/SWEEP.toml"), text)
    }

    #[test]
    fn a_sweep_resolves_paths_against_its_folder() {
        let s = parse("command = \"kg-limit\"\nships = [\"a/ship.toml\"]\ndrafts_m = [4.0, 5.0]\nrules = [\"builtin:is2008\", \"r.toml\"]\n").unwrap();
        assert_eq!(s.command, SweepCommand::KgLimit);
        assert_eq!(
            s.ships,
            vec![("a/ship.toml".into(), PathBuf::from("d/a/ship.toml"))]
        );
        let r = s.rules.clone().unwrap();
        assert_eq!(r[0].arg, "builtin:is2008");
        assert_eq!(r[1].arg, "d/r.toml");
        assert_eq!(s.line_of("drafts_m"), Some(3));
    }

    #[test]
    fn defects_name_the_line_and_the_key() {
        let cases = [
            (
                "command = \"assess\"\nships = [\"s.toml\"]\ncolour = 1\n",
                "d/SWEEP.toml:3: unknown field `colour`",
            ),
            (
                "command = \"assess\"\nships = [\"s.toml\"]\nconditions = []\n",
                "d/SWEEP.toml:3: conditions: empty",
            ),
            (
                "command = \"sgisc\"\nships = [\"s.toml\"]\n",
                "d/SWEEP.toml:1: command: `sgisc` is not yet available",
            ),
            (
                "ships = [\"s.toml\"]\ncommand = \"dsa\"\n",
                "d/SWEEP.toml:2: command: `dsa` is not yet available",
            ),
            (
                "command = \"assess\"\nships = [\"s.toml\"]\nseeds = [1]\n",
                "d/SWEEP.toml:3: seeds: `assess` does not take this key",
            ),
            (
                "command = \"gz\"\nships = [\"s.toml\", \"s.toml\"]\n",
                "d/SWEEP.toml:2: ships: \"s.toml\" is given twice",
            ),
            (
                "command = \"kg-limit\"\nships = [\"s.toml\"]\n",
                "d/SWEEP.toml:1: drafts_m: missing",
            ),
            (
                "command = \"kg-limit\"\nships = [\"s.toml\"]\ndrafts_m = [5.0, -1.0]\n",
                "d/SWEEP.toml:3: drafts_m: -1",
            ),
            (
                "command = \"weather-sim\"\nships = [\"s.toml\"]\nseeds = [-1]\n",
                "d/SWEEP.toml:3:",
            ),
            ("command = \"assess\"\n", "d/SWEEP.toml:1: ships: missing"),
        ];
        for (text, expected) in cases {
            let e = parse(text).unwrap_err().to_string();
            assert!(e.starts_with(expected), "{text:?}: {e}");
        }
    }
}
